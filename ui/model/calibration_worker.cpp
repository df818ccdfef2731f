#include "ui/model/calibration_worker.h"

#include <QFileInfo>

#include <exception>
#include <limits>
#include <string>

#include "core/data/marker_recording.h"
#include "core/io/file_format.h"
#include "core/io/read_error.h"

namespace puttkin::ui {
namespace {

QString describeReadError(const io::ReadError& error) {
  // The reader labels errors with the path it was given; say it in full so that a user with
  // several captures of the same name knows which one.
  QString where = QString::fromStdString(error.file());
  if (error.line() > 0) {
    where += QStringLiteral(", line %1").arg(error.line());
  } else if (error.byteOffset() != io::ReadError::kNoOffset) {
    where += QStringLiteral(", byte %1").arg(error.byteOffset());
  }
  return QStringLiteral("Cannot read the static capture %1: %2")
      .arg(where, QString::fromStdString(error.reason()));
}

std::vector<double> residualsInModelOrder(const model::PutterModel& nominal,
                                          const model::CalibrationResult& result) {
  std::vector<double> residuals_m(nominal.markers.size(), std::numeric_limits<double>::quiet_NaN());
  for (const model::MarkerFit& fit : result.markers) {
    if (const auto index = nominal.findMarker(fit.name)) residuals_m[*index] = fit.residual_m;
  }
  return residuals_m;
}

}  // namespace

StaticCalibrationOutcome runStaticCalibration(const model::PutterModel& nominal,
                                              const QString& capturePath,
                                              const CalibrationProgress& progress) {
  StaticCalibrationOutcome outcome;
  outcome.capturePath = capturePath;
  const QString fileName = QFileInfo(capturePath).fileName();
  try {
    const MarkerRecording capture = io::readMarkerFile(capturePath.toStdString());
    if (progress && !progress(0)) {
      outcome.cancelled = true;  // asked to stop while the file was being read
      return outcome;
    }
    model::CalibrationOptions options;
    if (progress) {
      options.progress = [&progress](int iteration, double /*cost*/) {
        return progress(iteration);
      };
    }
    outcome.robustLossScale_m = options.robustLossScale_m;
    model::CalibrationResult result = model::calibrate(nominal, capture, options);
    if (result.cancelled) {
      outcome.cancelled = true;
      return outcome;
    }
    outcome.residualsInModelOrder_m = residualsInModelOrder(nominal, result);
    outcome.result = std::move(result);
  } catch (const io::ReadError& error) {
    outcome.error = describeReadError(error);
  } catch (const model::CalibrationError& error) {
    outcome.error = QStringLiteral("Calibration from %1 refused: %2")
                        .arg(fileName, QString::fromUtf8(error.what()));
  } catch (const std::exception& error) {
    outcome.error = QStringLiteral("Calibration from %1 failed: %2")
                        .arg(fileName, QString::fromUtf8(error.what()));
  } catch (...) {
    outcome.error = QStringLiteral("Calibration from %1 failed: unknown error").arg(fileName);
  }
  return outcome;
}

}  // namespace puttkin::ui
