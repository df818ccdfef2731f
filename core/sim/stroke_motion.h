#pragma once
// The motion of one simulated putting stroke as smooth scalar functions of time: the
// pendulum angle of the putter about a pivot above the hands, the face rotation about the
// shaft, the body sway and the hand tremor. Poses are built from these by the simulator.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "core/sim/quintic.h"

namespace puttkin::sim {

/// One stroke's timing and size (SI). Defaults are a mid-range tour-like putt.
struct StrokeProfile {
  double address_s = 2.0;            ///< still at address before the takeaway (>= 1.5)
  double backswing_s = 0.65;         ///< takeaway to the top (0.5-1.0)
  double tempoRatio = 2.0;           ///< backswing time / downswing time (1.7-2.4)
  double impactHeadSpeed_m_s = 1.2;  ///< head speed at impact (0.5-2)
  /// Impact angular speed over the mean downswing angular speed: sets the backswing length
  /// for a given speed and tempo (a quintic from rest reaches 1.875 at most).
  double impactToMeanSpeed = 1.7;
  double followThroughRatio = 1.15;    ///< follow-through angle / backswing angle
  double followThrough_s = 0.55;       ///< impact to the finish position
  double finish_s = 2.0;               ///< still at the finish (>= 1.5)
  double impactSpeedLoss = 0.04;       ///< fraction of head speed lost at impact
  double impactDuration_s = 0.003;     ///< ball contact time over which the speed drops
  double faceRotationPerRad = 0.12;    ///< face opening about the shaft per rad of swing back
  double faceAtImpact_rad = 0.0;       ///< face angle change at impact from address (+ open)
  double pathAngle_rad = 0.0;          ///< yaw of the swing plane from the target line
  double sway_m = 0.004;               ///< pivot shift towards the target over the swing
  double tremorHeadSpeed_m_s = 0.002;  ///< typical head speed of the hand tremor
  double pivotToHead_m = 1.25;         ///< pendulum radius from the pivot to the head
};

/// Draws a realistic random profile (uniform in the ranges documented on the fields).
StrokeProfile randomStrokeProfile(std::uint64_t seed);

/// Times of the stroke's events (s from the start of the motion).
struct StrokePhases {
  double takeaway_s = 0.0;  ///< end of the address (static) phase
  double top_s = 0.0;       ///< top of the backswing (pendulum angle extreme)
  double impact_s = 0.0;    ///< ball contact starts
  double finish_s = 0.0;    ///< follow-through ends, the finish (static) phase starts
  double end_s = 0.0;       ///< end of the motion
};

/// Everything the pose builder needs at one instant.
struct StrokeSample {
  double swing_rad = 0.0;  ///< pendulum angle, negative going back
  double face_rad = 0.0;   ///< face rotation about the shaft from address (+ open)
  double sway_m = 0.0;     ///< pivot shift along the target line
  Eigen::Vector3d tremorRotation_rad = Eigen::Vector3d::Zero();  ///< small rotation vector
  Eigen::Vector3d tremorShift_m = Eigen::Vector3d::Zero();
};

class StrokeMotion {
 public:
  /// `seed` draws the tremor's phases and frequencies.
  StrokeMotion(const StrokeProfile& profile, std::uint64_t seed);

  const StrokeProfile& profile() const { return profile_; }
  const StrokePhases& phases() const { return phases_; }
  /// Backswing length in pendulum angle (rad, positive).
  double backswingAngle_rad() const { return backswingAngle_rad_; }

  /// The motion at t_s. Defined for every t: still (with tremor) before 0 and after the end,
  /// so that interval means and derivatives at the ends need no special case.
  StrokeSample at(double t_s) const;

 private:
  double swingAngleAt(double t_s) const;

  struct Tremor {
    double amplitude, frequency_hz, phase_rad;
  };

  StrokeProfile profile_;
  StrokePhases phases_;
  double backswingAngle_rad_ = 0.0;
  std::vector<QuinticSegment> swing_;  ///< backswing, downswing, impact, follow-through
  std::vector<Tremor> tremor_[6];      ///< per axis: 3 rotations, 3 translations
};

}  // namespace puttkin::sim
