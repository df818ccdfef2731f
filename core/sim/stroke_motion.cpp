#include "core/sim/stroke_motion.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/common/units.h"
#include "core/sim/simulator_degrees.h"

namespace puttkin::sim {
namespace {

// 0 -> 1 with zero velocity and acceleration at both ends (C2), for blends.
double smoothStep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

double uniform(std::mt19937_64& random, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(random);
}

}  // namespace

StrokeProfile randomStrokeProfile(std::uint64_t seed) {
  std::mt19937_64 random(seed);
  StrokeProfile profile;
  profile.address_s = uniform(random, 1.8, 2.6);
  profile.backswing_s = uniform(random, 0.5, 1.0);
  profile.tempoRatio = uniform(random, 1.7, 2.4);
  profile.impactHeadSpeed_m_s = uniform(random, 0.5, 2.0);
  profile.impactToMeanSpeed = uniform(random, 1.55, 1.8);
  profile.followThroughRatio = uniform(random, 1.0, 1.4);
  profile.finish_s = uniform(random, 1.8, 2.6);
  profile.impactSpeedLoss = uniform(random, 0.02, 0.06);
  profile.faceRotationPerRad = uniform(random, 0.05, 0.2);
  profile.faceAtImpact_rad = simulatorRadians(uniform(random, -1.5, 1.5));
  profile.pathAngle_rad = simulatorRadians(uniform(random, -2.0, 2.0));
  profile.sway_m = uniform(random, 0.0, 0.008);
  profile.tremorHeadSpeed_m_s = uniform(random, 0.0008, 0.0025);
  profile.pivotToHead_m = uniform(random, 1.15, 1.35);
  // The follow-through's mean speed is a fraction of the speed after impact, so that the
  // putter decelerates without reversing.
  const double impactRate = profile.impactHeadSpeed_m_s / profile.pivotToHead_m;
  const double downswing_s = profile.backswing_s / profile.tempoRatio;
  const double backswingAngle = impactRate * downswing_s / profile.impactToMeanSpeed;
  profile.followThrough_s =
      profile.followThroughRatio * backswingAngle / (impactRate * uniform(random, 0.4, 0.5));
  return profile;
}

StrokeMotion::StrokeMotion(const StrokeProfile& profile, std::uint64_t seed) : profile_(profile) {
  const double impactRate = profile.impactHeadSpeed_m_s / profile.pivotToHead_m;
  const double downswing_s = profile.backswing_s / profile.tempoRatio;
  backswingAngle_rad_ = impactRate * downswing_s / profile.impactToMeanSpeed;

  phases_.takeaway_s = profile.address_s;
  phases_.top_s = phases_.takeaway_s + profile.backswing_s;
  phases_.impact_s = phases_.top_s + downswing_s;
  const double contactEnd_s = phases_.impact_s + profile.impactDuration_s;
  phases_.finish_s = contactEnd_s + profile.followThrough_s;
  phases_.end_s = phases_.finish_s + profile.finish_s;

  // The reversal at the top already accelerates towards the ball.
  const MotionState top{-backswingAngle_rad_, 0.0,
                        3.0 * backswingAngle_rad_ / (downswing_s * downswing_s)};
  const MotionState impact{0.0, impactRate, 0.0};
  const double rateAfter = impactRate * (1.0 - profile.impactSpeedLoss);
  const MotionState afterContact{0.5 * (impactRate + rateAfter) * profile.impactDuration_s,
                                 rateAfter, 0.0};
  const MotionState finish{profile.followThroughRatio * backswingAngle_rad_, 0.0, 0.0};
  swing_ = {QuinticSegment(phases_.takeaway_s, phases_.top_s, {}, top),
            QuinticSegment(phases_.top_s, phases_.impact_s, top, impact),
            QuinticSegment(phases_.impact_s, contactEnd_s, impact, afterContact),
            QuinticSegment(contactEnd_s, phases_.finish_s, afterContact, finish)};

  std::mt19937_64 random(seed ^ 0x9E3779B97F4A7C15ULL);
  const double headSpeed = profile.tremorHeadSpeed_m_s;
  for (int axis = 0; axis < 6; ++axis) {
    for (int k = 0; k < 3; ++k) {
      const double frequency_hz = uniform(random, 3.0, 10.0);
      // Rotations carry most of the tremor (the pivot is the hands); translations less.
      const double speedShare = axis < 3 ? 0.3 : 0.15;
      double amplitude = speedShare * headSpeed / (2.0 * kPi * frequency_hz);
      if (axis < 3) amplitude /= profile.pivotToHead_m;
      tremor_[axis].push_back({amplitude, frequency_hz, uniform(random, 0.0, 2.0 * kPi)});
    }
  }
}

double StrokeMotion::swingAngleAt(double t_s) const {
  if (t_s <= swing_.front().start_s()) return 0.0;
  for (const QuinticSegment& segment : swing_) {
    if (t_s <= segment.end_s()) return segment.at(t_s).position;
  }
  return swing_.back().at(swing_.back().end_s()).position;
}

StrokeSample StrokeMotion::at(double t_s) const {
  StrokeSample sample;
  sample.swing_rad = swingAngleAt(t_s);
  const double squareUp = smoothStep((t_s - phases_.top_s) / (phases_.impact_s - phases_.top_s));
  sample.face_rad =
      -profile_.faceRotationPerRad * sample.swing_rad + profile_.faceAtImpact_rad * squareUp;
  sample.sway_m = profile_.sway_m *
                  smoothStep((t_s - phases_.takeaway_s) / (phases_.finish_s - phases_.takeaway_s));
  for (int axis = 0; axis < 6; ++axis) {
    double value = 0.0;
    for (const Tremor& wave : tremor_[axis]) {
      value += wave.amplitude * std::sin(2.0 * kPi * wave.frequency_hz * t_s + wave.phase_rad);
    }
    (axis < 3 ? sample.tremorRotation_rad[axis] : sample.tremorShift_m[axis - 3]) = value;
  }
  return sample;
}

}  // namespace puttkin::sim
