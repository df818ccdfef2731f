#include "core/validation/frame_alignment.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/common/units.h"

namespace puttkin::validation {
namespace {

constexpr double kMaxTimeMismatch_s = 1e-6;
// Each sample adds a vector of length 1 + cos(tilt between the two frames' verticals) to the
// heading sum: below this mean the heading is lost in cancellation (tilt beyond 120 deg).
constexpr double kMinMeanHeadingWeight = 0.5;

void checkCommonTimeBase(const SensorTrajectories& sensor) {
  requireConsistentShape(sensor.estimate, "frame alignment: the estimate");
  requireConsistentShape(sensor.reference, "frame alignment: the reference");
  if (sensor.estimate.size() != sensor.reference.size())
    throw std::invalid_argument(
        "frame alignment: the estimate and the reference have different sample counts");
  for (std::size_t k = 0; k < sensor.estimate.size(); ++k)
    if (!(std::abs(sensor.estimate.time_s[k] - sensor.reference.time_s[k]) <= kMaxTimeMismatch_s))
      throw std::invalid_argument(
          "frame alignment: the estimate and the reference are not on a common time base");
}

bool usable(const Trajectory& trajectory, std::size_t k) {
  return trajectory.isValid(k) && trajectory.orientation[k].coeffs().allFinite() &&
         trajectory.position_m.row(static_cast<Eigen::Index>(k)).allFinite();
}

// The closest rotation about z to labFromNav_k = R_ref R_est^T, as (cos, sin) times a weight
// of 1 + cos(tilt).
Eigen::Vector2d headingVector(const Eigen::Quaterniond& estimate,
                              const Eigen::Quaterniond& reference) {
  const Eigen::Matrix3d labFromNav = (reference * estimate.conjugate()).toRotationMatrix();
  return {labFromNav(0, 0) + labFromNav(1, 1), labFromNav(1, 0) - labFromNav(0, 1)};
}

double wrapAngle(double angle_rad) {
  return std::remainder(angle_rad, 2.0 * kPi);
}

// Calls visit(sensor, k) for every usable sample of the window.
template <typename Visit>
void forEachWindowSample(const std::vector<SensorTrajectories>& sensors, const StaticWindow& window,
                         const Visit& visit) {
  for (const SensorTrajectories& sensor : sensors) {
    for (std::size_t k = 0; k < sensor.estimate.size(); ++k) {
      const double t_s = sensor.estimate.time_s[k];
      if (t_s < window.start_s) continue;
      if (t_s > window.end_s) break;  // times increase: the stroke is never read
      if (usable(sensor.estimate, k) && usable(sensor.reference, k)) visit(sensor, k);
    }
  }
}

Eigen::Vector3d positionAt(const Trajectory& trajectory, std::size_t k) {
  return trajectory.position_m.row(static_cast<Eigen::Index>(k)).transpose();
}

}  // namespace

const char* toString(FrameAlignmentStatus status) {
  switch (status) {
    case FrameAlignmentStatus::Ok: return "ok";
    case FrameAlignmentStatus::NoSamples: return "no samples";
    case FrameAlignmentStatus::HeadingUndefined: return "heading undefined";
  }
  return "unknown";
}

FrameAlignment alignFrames(const std::vector<SensorTrajectories>& sensors,
                           const StaticWindow& window) {
  if (sensors.empty()) throw std::invalid_argument("frame alignment: no sensors");
  for (const SensorTrajectories& sensor : sensors) checkCommonTimeBase(sensor);

  FrameAlignment alignment;
  Eigen::Vector2d headingSum = Eigen::Vector2d::Zero();
  Eigen::Vector3d estimatePositionSum_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d referencePositionSum_m = Eigen::Vector3d::Zero();
  forEachWindowSample(sensors, window, [&](const SensorTrajectories& sensor, std::size_t k) {
    ++alignment.samplesUsed;
    headingSum += headingVector(sensor.estimate.orientation[k], sensor.reference.orientation[k]);
    estimatePositionSum_m += positionAt(sensor.estimate, k);
    referencePositionSum_m += positionAt(sensor.reference, k);
  });
  if (alignment.samplesUsed == 0) return alignment;
  const auto count = static_cast<double>(alignment.samplesUsed);
  if (headingSum.norm() < kMinMeanHeadingWeight * count) {
    alignment.status = FrameAlignmentStatus::HeadingUndefined;
    return alignment;
  }

  alignment.status = FrameAlignmentStatus::Ok;
  alignment.yaw_rad = std::atan2(headingSum.y(), headingSum.x());
  const Eigen::Matrix3d labFromNavRotation =
      Eigen::AngleAxisd(alignment.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  alignment.labFromNav.linear() = labFromNavRotation;
  alignment.labFromNav.translation() =
      (referencePositionSum_m - labFromNavRotation * estimatePositionSum_m) / count;

  double headingSquares = 0.0, positionSquares = 0.0;
  forEachWindowSample(sensors, window, [&](const SensorTrajectories& sensor, std::size_t k) {
    const Eigen::Vector2d heading =
        headingVector(sensor.estimate.orientation[k], sensor.reference.orientation[k]);
    const double headingError_rad =
        wrapAngle(std::atan2(heading.y(), heading.x()) - alignment.yaw_rad);
    headingSquares += headingError_rad * headingError_rad;
    positionSquares +=
        (positionAt(sensor.reference, k) - alignment.labFromNav * positionAt(sensor.estimate, k))
            .squaredNorm();
  });
  alignment.headingResidualRms_rad = std::sqrt(headingSquares / count);
  alignment.positionResidualRms_m = std::sqrt(positionSquares / count);
  return alignment;
}

FrameAlignment alignFrames(const Trajectory& estimate, const Trajectory& reference,
                           const StaticWindow& window) {
  return alignFrames({SensorTrajectories{estimate, reference}}, window);
}

Trajectory toLabFrame(const Trajectory& trajectory, const Eigen::Isometry3d& labFromNav) {
  requireConsistentShape(trajectory, "frame alignment: the trajectory");
  const Eigen::Matrix3d rotation = labFromNav.rotation();
  const Eigen::Quaterniond rotationQuaternion(rotation);
  Trajectory lab = trajectory;
  for (Eigen::Quaterniond& orientation : lab.orientation)
    orientation = rotationQuaternion * orientation;
  // Rows are points: x_lab^T = x_nav^T R^T + t^T.
  lab.position_m = (trajectory.position_m * rotation.transpose()).rowwise() +
                   labFromNav.translation().transpose();
  lab.velocity_m_s = trajectory.velocity_m_s * rotation.transpose();
  return lab;
}

}  // namespace puttkin::validation
