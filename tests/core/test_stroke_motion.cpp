#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/quintic.h"
#include "core/sim/stroke_motion.h"

namespace puttkin::sim {
namespace {

TEST(QuinticSegment, MeetsBothEndStates) {
  const MotionState start{0.1, -0.5, 2.0}, end{-0.3, 1.5, -4.0};
  const QuinticSegment segment(1.0, 1.7, start, end);
  const MotionState a = segment.at(1.0), b = segment.at(1.7);
  EXPECT_NEAR(a.position, 0.1, 1e-12);
  EXPECT_NEAR(a.velocity, -0.5, 1e-12);
  EXPECT_NEAR(a.acceleration, 2.0, 1e-12);
  EXPECT_NEAR(b.position, -0.3, 1e-12);
  EXPECT_NEAR(b.velocity, 1.5, 1e-11);
  EXPECT_NEAR(b.acceleration, -4.0, 1e-10);
  // Velocity is the derivative of position.
  const double h = 1e-6;
  EXPECT_NEAR((segment.at(1.3 + h).position - segment.at(1.3 - h).position) / (2 * h),
              segment.at(1.3).velocity, 1e-8);
}

// Over many random strokes: the realistic ranges of the brief hold, and the pendulum moves
// back, then forward, never reversing within a phase.
TEST(StrokeMotion, RandomStrokesAreRealisticAndMonotonic) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const StrokeProfile profile = randomStrokeProfile(seed);
    const StrokeMotion motion(profile, seed);
    const StrokePhases& p = motion.phases();
    SCOPED_TRACE(seed);
    EXPECT_GE(p.takeaway_s, 1.5);
    EXPECT_GE(p.end_s - p.finish_s, 1.5);
    const double backswing = p.top_s - p.takeaway_s, downswing = p.impact_s - p.top_s;
    EXPECT_GE(backswing, 0.5);
    EXPECT_LE(backswing, 1.0);
    EXPECT_GE(backswing / downswing, 1.7 - 1e-9);
    EXPECT_LE(backswing / downswing, 2.4 + 1e-9);
    const double dt = 1e-3;
    for (double t = p.takeaway_s + dt; t < p.finish_s - dt; t += dt) {
      const double rate = (motion.at(t + 1e-6).swing_rad - motion.at(t - 1e-6).swing_rad) / 2e-6;
      if (t < p.top_s - dt) ASSERT_LE(rate, 1e-9) << "t=" << t;
      if (t > p.top_s + dt) ASSERT_GE(rate, -1e-9) << "t=" << t;
    }
    const double impactRate =
        (motion.at(p.impact_s).swing_rad - motion.at(p.impact_s - 1e-6).swing_rad) / 1e-6;
    EXPECT_NEAR(impactRate * profile.pivotToHead_m, profile.impactHeadSpeed_m_s, 1e-3);
    EXPECT_GE(profile.impactHeadSpeed_m_s, 0.5);
    EXPECT_LE(profile.impactHeadSpeed_m_s, 2.0);
    EXPECT_NEAR(motion.at(p.top_s).swing_rad, -motion.backswingAngle_rad(), 1e-12);
    EXPECT_EQ(motion.at(p.end_s).swing_rad, motion.at(p.finish_s + 0.5).swing_rad);
  }
}

TEST(StrokeMotion, TremorStaysWithinStationarity) {
  const StrokeProfile profile = randomStrokeProfile(7);
  const StrokeMotion motion(profile, 7);
  double maxHeadSpeed = 0.0;
  for (double t = 0.0; t < motion.phases().takeaway_s; t += 1e-3) {
    const StrokeSample a = motion.at(t), b = motion.at(t + 1e-4);
    const Eigen::Vector3d head =
        profile.pivotToHead_m * (b.tremorRotation_rad - a.tremorRotation_rad) +
        (b.tremorShift_m - a.tremorShift_m);
    maxHeadSpeed = std::max(maxHeadSpeed, head.norm() / 1e-4);
  }
  EXPECT_GT(maxHeadSpeed, 0.2e-3);  // the putter is not frozen at address...
  EXPECT_LT(maxHeadSpeed, 5e-3);    // ...but stays within the thesis' 5 mm/s bound
}

}  // namespace
}  // namespace puttkin::sim
