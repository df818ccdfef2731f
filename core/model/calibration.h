#pragma once
// Calibration of a putter model's free DH parameters from a static marker capture (Ceres).
// Method and outputs: docs/PUTTER_MODEL.md, "Calibration".
//
// Each marker's position is averaged over the static frames (gaps skipped); the fit
// minimises the robustified distances between the modelled and these mean positions over
// the free DH values and the base pose. The joint angles are held at zero: with the base
// rotation free they would only re-express the same rotation (the two are redundant), and a
// quaternion base rotation has no Euler-angle singularity. The result's pose says so.
//
// Not thread-affine: calibrate() may run on a worker thread; the progress callback is called
// on that thread.

#include <cstddef>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/data/marker_recording.h"
#include "core/model/putter_model.h"

namespace puttkin::model {

/// Thrown when the capture cannot determine the free parameters (too few markers, a free
/// parameter no visible marker observes, parameters only a combination of which is seen),
/// or when the model, the capture or the options are unusable. what() gives the reason.
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class RobustLoss { None, Huber, Cauchy };

struct CalibrationOptions {
  /// The static window: frames [firstFrame, firstFrame + frameCount) of the capture (0-based
  /// rows); frameCount 0 means to the end of the capture.
  std::size_t firstFrame = 0;
  std::size_t frameCount = 0;
  /// A marker whose mean lies further than the scale from the model is down-weighted (a marker
  /// that was moved, a wrong label) instead of pulling every parameter, and gets a note.
  /// Huber (the default, convex) bounds such a marker's pull; Cauchy nearly ignores it.
  RobustLoss robustLoss = RobustLoss::Huber;
  double robustLossScale_m = 0.003;
  int maxIterations = 100;
  /// A converged fit is usable when the RMS of the marker residuals is at most this.
  double maxUsableRms_m = 0.002;
  /// Called after every solver iteration (a few dozen per run) with the iteration number and
  /// the cost (0.5 * sum of squared robustified residuals, m^2). Return false to cancel:
  /// the solver stops and calibrate() returns a result marked cancelled and not usable.
  std::function<bool(int iteration, double cost)> progress;
};

/// One free parameter: its value before and after, SI units (m or rad).
struct ParameterEstimate {
  DhParameterRef parameter;
  double nominal = 0.0;
  double estimate = 0.0;
  /// From ceres::Covariance, scaled by the residual variance of the fit (so an outlier marker
  /// inflates it); NaN when the fit was cancelled.
  double standardDeviation = std::numeric_limits<double>::quiet_NaN();
};

/// How well one marker of the model fits the capture.
struct MarkerFit {
  std::string name;            ///< the model's marker name
  std::string captureName;     ///< as in the capture, e.g. "Putter:heel"
  std::size_t framesUsed = 0;  ///< frames of the window in which it was visible
  double residual_m = 0.0;     ///< distance between the model and the mean measured position
  double spread_m = 0.0;       ///< RMS distance of its frames from their mean (stillness)
};

struct CalibrationResult {
  PutterModel model;  ///< the input model with the free values replaced by the estimates
  PutterPose pose;    ///< base pose during the capture; joint angles zero (see above)
  std::vector<ParameterEstimate> parameters;  ///< in model.freeParameters() order
  std::vector<MarkerFit> markers;             ///< the markers used, in model order
  double residualRms_m = 0.0;                 ///< RMS over the used markers of residual_m
  std::size_t framesUsed = 0;                 ///< frames in the window

  std::string solverStatus;   ///< Ceres termination type: "CONVERGENCE", "NO_CONVERGENCE", ...
  std::string solverMessage;  ///< Ceres' own explanation
  int iterations = 0;
  bool cancelled = false;
  /// Converged, the covariance was computed and residualRms_m <= maxUsableRms_m.
  bool usable = false;
  /// Things people should know: dropped or ignored markers, markers that moved, why the
  /// result is not usable.
  std::vector<std::string> notes;
};

/// Fits `model`'s free parameters and the base pose to the static window of `capture`.
/// Capture names are matched to model names after the last ':' ("Putter:heel" -> "heel");
/// capture markers not in the model are ignored, model markers absent from the capture or
/// occluded in every frame are dropped, each with a note. All checks run before Ceres solves
/// (its CHECKs would abort the process). Throws CalibrationError when the model is invalid,
/// the window or options are out of range, two capture markers match one model marker, fewer
/// markers are visible than the free parameters and the base pose need (3 coordinates per
/// marker against 6 + free unknowns, plus one), the visible markers are collinear, the
/// Jacobian at the start is rank-deficient (naming the parameters it cannot tell apart), or
/// the covariance cannot be computed after the fit. A fit that does not converge or is
/// cancelled is returned (not usable), not thrown.
CalibrationResult calibrate(const PutterModel& model, const MarkerRecording& capture,
                            const CalibrationOptions& options = {});

/// A value of `parameter` in the units people read: mm for d and a, degrees for theta and alpha.
double toDisplayUnits(DhParameter parameter, double siValue);
/// "mm" or "deg", the unit of toDisplayUnits().
const char* displayUnit(DhParameter parameter);

/// A plain-text report for people: status, each free parameter (nominal, estimate, change and
/// standard deviation in mm or deg, with the row's label), each marker's residual and spread
/// in mm, and the notes.
std::string formatCalibrationReport(const CalibrationResult& result);

}  // namespace puttkin::model
