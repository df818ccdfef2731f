#pragma once
// A quintic polynomial segment that joins two (position, velocity, acceleration) states:
// the building block of smooth (C2) simulated motion.

namespace puttkin::sim {

struct MotionState {
  double position = 0.0;
  double velocity = 0.0;
  double acceleration = 0.0;
};

class QuinticSegment {
 public:
  QuinticSegment() = default;
  /// The unique quintic with `start` at t0_s and `end` at t1_s (t1_s > t0_s).
  QuinticSegment(double t0_s, double t1_s, const MotionState& start, const MotionState& end);

  double start_s() const { return t0_s_; }
  double end_s() const { return t0_s_ + duration_s_; }
  /// Position, velocity and acceleration at t_s (extrapolated outside the segment).
  MotionState at(double t_s) const;

 private:
  double t0_s_ = 0.0;
  double duration_s_ = 1.0;
  double c_[6] = {0, 0, 0, 0, 0, 0};  // coefficients in the local time u = t - t0
};

}  // namespace puttkin::sim
