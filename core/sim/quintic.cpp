#include "core/sim/quintic.h"

namespace puttkin::sim {

QuinticSegment::QuinticSegment(double t0_s, double t1_s, const MotionState& start,
                               const MotionState& end)
    : t0_s_(t0_s), duration_s_(t1_s - t0_s) {
  const double T = duration_s_, T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  c_[0] = start.position;
  c_[1] = start.velocity;
  c_[2] = 0.5 * start.acceleration;
  // Remaining three coefficients from the end conditions (closed form of the 3x3 solve).
  const double dp = end.position - (c_[0] + c_[1] * T + c_[2] * T2);
  const double dv = end.velocity - (c_[1] + 2.0 * c_[2] * T);
  const double da = end.acceleration - 2.0 * c_[2];
  c_[3] = (10.0 * dp - 4.0 * dv * T + 0.5 * da * T2) / T3;
  c_[4] = (-15.0 * dp + 7.0 * dv * T - da * T2) / T4;
  c_[5] = (6.0 * dp - 3.0 * dv * T + 0.5 * da * T2) / T5;
}

MotionState QuinticSegment::at(double t_s) const {
  const double u = t_s - t0_s_;
  MotionState state;
  state.position = c_[0] + u * (c_[1] + u * (c_[2] + u * (c_[3] + u * (c_[4] + u * c_[5]))));
  state.velocity =
      c_[1] + u * (2.0 * c_[2] + u * (3.0 * c_[3] + u * (4.0 * c_[4] + u * 5.0 * c_[5])));
  state.acceleration = 2.0 * c_[2] + u * (6.0 * c_[3] + u * (12.0 * c_[4] + u * 20.0 * c_[5]));
  return state;
}

}  // namespace puttkin::sim
