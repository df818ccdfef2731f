#pragma once
// Reading what one analysis needs from files: the putter model (calibrated from a static
// capture when one is given) and a trial's recordings in model sensor order. Shared by
// `puttkin-cli analyze`, `batch` and the workstation, so that all three read a trial alike.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/data/imu_recording.h"
#include "core/data/marker_recording.h"
#include "core/io/imu_readers.h"
#include "core/model/putter_model.h"

namespace puttkin::analysis {

struct PreparedModel {
  model::PutterModel model;
  std::vector<std::string> notes;  ///< e.g. the calibration's residual
};

/// The model of `modelFile`, calibrated from `staticCapture` when given (model::calibrate).
/// Throws io::ReadError for unreadable files, model::CalibrationError when the capture
/// cannot calibrate the model.
PreparedModel prepareModel(const std::filesystem::path& modelFile,
                           const std::optional<std::filesystem::path>& staticCapture);

struct TrialRecordings {
  std::vector<ImuRecording> imus;  ///< model sensor order
  std::optional<MarkerRecording> markers;
};

/// Reads the IMU file of every model sensor (`imuFiles`: sensor name -> file) and the marker
/// file when given. Throws std::invalid_argument naming the sensor when `imuFiles` misses a
/// model sensor or names one the model does not have; io::ReadError for unreadable files.
TrialRecordings readTrialRecordings(const model::PutterModel& model,
                                    const std::map<std::string, std::filesystem::path>& imuFiles,
                                    const std::optional<std::filesystem::path>& markerFile,
                                    const io::ImuReadOptions& options = {});

}  // namespace puttkin::analysis
