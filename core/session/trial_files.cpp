#include "core/session/trial_files.h"

#include <sstream>
#include <stdexcept>

#include "core/io/file_format.h"
#include "core/io/putter_model_json.h"
#include "core/model/calibration.h"

namespace puttkin::analysis {

PreparedModel prepareModel(const std::filesystem::path& modelFile,
                           const std::optional<std::filesystem::path>& staticCapture) {
  PreparedModel prepared;
  prepared.model = model::loadPutterModel(modelFile).model;
  if (!staticCapture) return prepared;
  const MarkerRecording capture = io::readMarkerFile(staticCapture->string());
  const model::CalibrationResult calibration = model::calibrate(prepared.model, capture);
  prepared.model = calibration.model;
  std::ostringstream note;
  note << "model calibrated from " << staticCapture->filename().string() << ": "
       << calibration.markers.size() << " markers, residual RMS "
       << calibration.residualRms_m * 1000.0 << " mm";
  prepared.notes.push_back(note.str());
  return prepared;
}

TrialRecordings readTrialRecordings(const model::PutterModel& model,
                                    const std::map<std::string, std::filesystem::path>& imuFiles,
                                    const std::optional<std::filesystem::path>& markerFile,
                                    const io::ImuReadOptions& options) {
  for (const auto& [name, file] : imuFiles) {
    bool known = false;
    for (const model::Sensor& sensor : model.sensors) known = known || sensor.name == name;
    if (!known) {
      throw std::invalid_argument("IMU file given for '" + name +
                                  "', which is not a sensor of the model");
    }
  }
  TrialRecordings recordings;
  for (const model::Sensor& sensor : model.sensors) {
    const auto file = imuFiles.find(sensor.name);
    if (file == imuFiles.end()) {
      throw std::invalid_argument("no IMU file for the model's sensor '" + sensor.name + "'");
    }
    recordings.imus.push_back(io::readImuFile(file->second.string(), options));
  }
  if (markerFile) recordings.markers = io::readMarkerFile(markerFile->string());
  return recordings;
}

}  // namespace puttkin::analysis
