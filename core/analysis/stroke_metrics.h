#pragma once
// What a coach reads from one putting stroke (docs/STROKE_METRICS.md):
// the times and tempo, the lengths, the head's speed and direction at impact, the face, loft,
// lie and shaft lean changes from address, and the consistency of each over a session's
// trials. Computed from the trajectories of the two IMUs (an estimate in the navigation
// frame, or the marker reference in the lab frame), the putter model that says where the
// face, the sole and the shaft are in the sensors' frames, and the phase segmentation's top
// and impact.
//
// Conventions. SI inside (s, m, m/s, rad); strokeMetricFields() says how to show each in
// deg, mm, s or m/s. The trajectories' frame must have z up; its heading is arbitrary: the
// target line is the head's face normal at address, projected on the ground. Angles about the
// vertical are positive towards the toe side of the target line (away from the golfer): face
// open, path in-to-out, for a right- or a left-handed golfer alike.
//
// Threads: pure functions of their arguments; call them from any thread.

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <vector>

#include "core/common/settings_schema.h"
#include "core/data/trajectory.h"
#include "core/estimation/phase_segmentation.h"
#include "core/model/putter_model.h"

namespace puttkin::analysis {

/// Where the head's reference directions are in the sensors' frames, from the putter model at
/// rest (the putter is rigid from link 3 on, so the joint angles do not matter). The head
/// frame is the model's last link (x out of the face, y heel to toe, z up from the sole: the
/// convention docs/PUTTER_MODEL.md and the simulator use); the shaft axis is the z axis of
/// the shaft sensor's link (the DH rows down the shaft translate along it), signed towards
/// link 0 (the grip top).
struct StrokeGeometry {
  std::size_t headSensor = 0;   ///< index in model.sensors of the sensor named "head"
  std::size_t shaftSensor = 0;  ///< index in model.sensors of the sensor named "shaft"
  Eigen::Vector3d faceNormal_head = Eigen::Vector3d::UnitX();  ///< unit, head sensor frame
  Eigen::Vector3d heelToToe_head = Eigen::Vector3d::UnitY();   ///< unit, head sensor frame
  Eigen::Vector3d soleUp_head = Eigen::Vector3d::UnitZ();      ///< unit, head sensor frame
  /// The head frame's origin (the head centre for the blade putter) in the head sensor frame,
  /// m: the point whose position and velocity the lengths, heights and speeds are of.
  Eigen::Vector3d headCentre_head_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d shaftUp_shaft = Eigen::Vector3d::UnitX();  ///< unit, shaft sensor frame
};

/// The geometry of `model`. Throws std::invalid_argument when the model is not valid
/// (model::findProblem) or has no sensor named "head" or "shaft".
StrokeGeometry strokeGeometry(const model::PutterModel& model);

/// How the takeaway, the finish and the state at impact are found: the "metrics" section of
/// the settings file. Each field's unit, range and meaning are declared once, in
/// strokeMetricsSettingsSchema(); docs/STROKE_METRICS.md ("Events") says how they are used and
/// why each default is what it is.
struct StrokeMetricsSettings {
  double restSpeed_m_s = 0.01;
  double movingSpeed_m_s = 0.04;
  double restNoiseMargin = 30.0;
  double quietRestSpeed_m_s = 0.001;
  std::size_t stopFitSamples = 5;
  double noisySpeedMargin = 3.0;
  double noisyDisplacementMargin = 5.0;
  double noisyRestDisplacement_m = 0.001;
  int impactLookback_samples = 1;
  int impactFitSamples = 0;
  /// impactLookback_samples and impactFitSamples for the marker reference's metrics
  /// (computeTrialMetrics(), trial_metrics.h).
  int referenceImpactLookback_samples = 2;
  int referenceImpactFitSamples = 10;
};

/// The descriptor of every field of StrokeMetricsSettings, in file order, with the checks
/// across fields (restSpeed_m_s < movingSpeed_m_s, impactFitSamples and
/// referenceImpactFitSamples 0 or >= 6).
const settings::Schema<StrokeMetricsSettings>& strokeMetricsSettingsSchema();

/// One stroke's metrics. SI units; angles in rad. The names in brackets are those SAM
/// PuttLab and Blast Motion show (docs/STROKE_METRICS.md lists them with their sources).
struct StrokeMetrics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  // Events, s on the trajectories' clock.
  /// The head leaves address: where its speed, extrapolated back as a square of the time
  /// from the crossings of restSpeed_m_s and movingSpeed_m_s, is zero; after a quiet rest, as
  /// the power of the time fitted near rest (StrokeMetricsSettings::restNoiseMargin).
  double takeaway_s = kNaN;
  double top_s = kNaN;     ///< top of the backswing: the phase segmentation's top
  double impact_s = kNaN;  ///< ball contact: the phase segmentation's impact sample time
  /// The head comes to rest after the follow-through, found as the takeaway mirrored.
  double finish_s = kNaN;

  // Times.
  /// Takeaway to top, s (SAM: backswing time; Blast: Back Stroke Time).
  double backswingTime_s = kNaN;
  /// Top to impact, s (SAM: forward swing time; Blast: Forward Stroke Time).
  double downswingTime_s = kNaN;
  /// Impact to finish, s (SAM: follow-through time).
  double followThroughTime_s = kNaN;
  /// Backswing time / downswing time, no unit (SAM: rhythm; Blast: Tempo).
  double tempoRatio = kNaN;

  // Lengths of the head centre, m, from its position at the takeaway.
  /// Along the target line at the top, + = away from the target (SAM: backswing length;
  /// Blast: Back Stroke Length).
  double backswingLength_m = kNaN;
  /// Along the target line at the finish, + = towards the target (SAM: follow-through length).
  double followThroughLength_m = kNaN;
  /// Highest head centre above its address height between takeaway and finish, m, >= 0.
  double maxHeadHeight_m = kNaN;

  // At impact: the head's state extrapolated to impact_s from the samples before the
  // contact's sample (velocity through three, orientation along the last rotation).
  /// Head centre speed, m/s (SAM: impact speed; Blast: Impact Stroke Speed).
  double impactHeadSpeed_m_s = kNaN;
  /// Horizontal direction of the head velocity from the target line, rad, + = in-to-out
  /// (towards the toe side) (SAM: path direction at impact).
  double pathAngle_rad = kNaN;
  /// Vertical direction of the head velocity above the horizontal, rad, + = ascending
  /// (SAM: rise angle).
  double riseAngle_rad = kNaN;
  /// Rotation of the face normal about the vertical from address, rad, + = open (turned
  /// towards the toe side) (SAM: face change / face angle at impact; Blast: Rotation Change).
  double faceAngleImpact_rad = kNaN;
  /// faceAngleImpact_rad - pathAngle_rad, rad, + = face open to the path (SAM: face to path).
  double faceToPath_rad = kNaN;
  /// Elevation of the face normal at impact less at address, rad, + = loft added (SAM:
  /// dynamic loft change; Blast: Loft Change).
  double loftChange_rad = kNaN;
  /// Elevation of the heel-to-toe line at impact less at address, rad, + = toe up (more
  /// upright) (SAM: lie change; Blast: Lie Change).
  double lieChange_rad = kNaN;
  /// Shaft lean at address: the shaft axis from the vertical in the vertical plane of the
  /// target line, rad, + = grip ahead of the head towards the target (SAM: shaft lean).
  double shaftLeanAddress_rad = kNaN;
  /// Shaft lean at impact less at address, rad, + = more forward lean (SAM: shaft lean
  /// change at impact).
  double shaftLeanChange_rad = kNaN;

  // At the top.
  /// Rotation of the face normal about the vertical at the top from address, rad, + = open
  /// (SAM: rotation at the top of the backswing; Blast: Back Stroke Rotation).
  double faceRotationTop_rad = kNaN;
};

/// The metrics of one stroke. `sensors` holds one trajectory per sensor of `model`, in the
/// model's order, all on the clock of `phases` with the same sample times and in one frame
/// with z up; the "head" and "shaft" trajectories are read. Samples are found by time, so
/// `phases` may come from the IMU recordings the trajectories were estimated from. Throws
/// std::invalid_argument with the reason when the model lacks a head or shaft sensor, the
/// trajectories are malformed (sizes, non-increasing times, an invalid or non-finite sample
/// where one is needed), the phases do not lie within the trajectories, the settings are out
/// of range, or the head never rests and moves as StrokeMetricsSettings describes.
StrokeMetrics computeStrokeMetrics(const model::PutterModel& model,
                                   const estimation::PhaseSegmentation& phases,
                                   const std::vector<Trajectory>& sensors,
                                   const StrokeMetricsSettings& settings);

/// One metric as the report and the CSV files show it.
struct StrokeMetricField {
  const char* column;       ///< CSV column with its display unit, e.g. "face_angle_impact_deg"
  const char* label;        ///< for people, e.g. "Face angle at impact"
  const char* displayUnit;  ///< "s", "mm", "m/s", "deg", or "" for a ratio
  double displayScale;      ///< displayed = SI value * displayScale (1000 for mm, 180/pi for deg)
  int displayDecimals;      ///< decimals shown in the report (a tenth of a typical spread)
  double StrokeMetrics::*member;  ///< the SI value

  double si(const StrokeMetrics& metrics) const { return metrics.*member; }
  double display(const StrokeMetrics& metrics) const { return si(metrics) * displayScale; }
};

/// Every metric of StrokeMetrics except the event times, in report order. The one list the
/// report, the CSV columns and strokeMetricStatistics() share.
const std::vector<StrokeMetricField>& strokeMetricFields();

/// Consistency of one metric over trials, in the metric's SI unit. NaN where undefined: all
/// fields with no finite value, the standard deviation with fewer than two.
struct MetricStatistics {
  double mean = StrokeMetrics::kNaN;
  double standardDeviation = StrokeMetrics::kNaN;  ///< sample (divides by count - 1)
  double min = StrokeMetrics::kNaN;
  double max = StrokeMetrics::kNaN;
  std::size_t count = 0;  ///< finite values the statistics are of
};

/// Statistics of the finite values in `values` (NaN and infinities are left out).
MetricStatistics metricStatistics(const std::vector<double>& values);

/// metricStatistics() of every field of strokeMetricFields(), in that order, over `trials`.
std::vector<MetricStatistics> strokeMetricStatistics(const std::vector<StrokeMetrics>& trials);

}  // namespace puttkin::analysis
