#pragma once
// The work behind the model panel's "Calibrate from static capture": read the capture and fit
// the model's free DH values to it (core/model/calibration.h), turning every failure into a
// sentence for people. Free of widgets so that it can run on a worker thread.

#include <QString>

#include <functional>
#include <optional>
#include <vector>

#include "core/model/calibration.h"
#include "core/model/putter_model.h"

namespace puttkin::ui {

/// What one calibration run hands back to the GUI thread. Exactly one of: a result, a
/// cancellation, an error.
struct StaticCalibrationOutcome {
  QString capturePath;
  std::optional<model::CalibrationResult> result;  ///< set when the fit ran to its end
  bool cancelled = false;                          ///< stopped on request; no result
  /// Why there is no result, naming the file and the reason, e.g. "Cannot read
  /// /data/static.csv, line 4: expected 3 columns per marker"; empty otherwise.
  QString error;
  /// The residual of every marker of the nominal model, in model.markers order (m); NaN for a
  /// marker the fit did not use (absent or occluded). Empty without a result.
  std::vector<double> residualsInModelOrder_m;
  /// The robust-loss scale the fit used (m): residuals above it were down-weighted.
  double robustLossScale_m = 0.0;
};

/// Called after every solver iteration on the calibrating thread; return false to stop.
using CalibrationProgress = std::function<bool(int iteration)>;

/// Reads the marker file at `capturePath` (any supported format, detected from its content)
/// and calibrates `nominal` from it with the default options (whole capture, Huber loss).
/// `progress` may be empty. Runs on any thread; `nominal` is only read, and must stay alive
/// for the call (the panel hands the worker its own copy). Never throws: io::ReadError,
/// model::CalibrationError and any other exception come back as `error`.
StaticCalibrationOutcome runStaticCalibration(const model::PutterModel& nominal,
                                              const QString& capturePath,
                                              const CalibrationProgress& progress);

}  // namespace puttkin::ui
