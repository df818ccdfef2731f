#include "core/model/putter_model.h"

#include <algorithm>
#include <set>

namespace puttkin::model {
namespace {

/// "sensors[1]" / "markers[3]" style paths shared by the sensor and marker checks.
std::string elementPath(const char* list, std::size_t index) {
  return std::string(list) + "[" + std::to_string(index) + "]";
}

/// Problems common to sensors and markers: a usable name (unique among `seenNames`) and link.
template <typename Attached>
std::optional<std::string> findAttachmentProblem(const Attached& item, const std::string& path,
                                                 std::size_t lastLink,
                                                 std::set<std::string>& seenNames) {
  if (item.name.empty()) return path + ".name: must not be empty";
  // Captures name markers "Subject:marker"; a ':' in a model name could never be matched.
  if (item.name.find(':') != std::string::npos) {
    return path + ".name: '" + item.name + "' must not contain ':'";
  }
  if (!seenNames.insert(item.name).second) {
    return path + ".name: '" + item.name + "' is used twice";
  }
  if (item.link > lastLink) {
    return path + ".link: " + std::to_string(item.link) + " is past the last link (" +
           std::to_string(lastLink) + ")";
  }
  if (!item.position_m.allFinite()) return path + ".position_m: not a finite number";
  return std::nullopt;
}

}  // namespace

const char* toString(DhParameter parameter) {
  switch (parameter) {
    case DhParameter::Theta: return "theta";
    case DhParameter::D: return "d";
    case DhParameter::A: return "a";
    case DhParameter::Alpha: return "alpha";
  }
  return "unknown";
}

std::string DhParameterRef::name() const {
  return toString(parameter) + std::to_string(row + 1);
}

std::size_t PutterModel::revoluteCount() const {
  return static_cast<std::size_t>(
      std::count_if(rows.begin(), rows.end(), [](const DhRow& row) { return row.revolute; }));
}

std::vector<DhParameterRef> PutterModel::freeParameters() const {
  std::vector<DhParameterRef> parameters;
  for (std::size_t row = 0; row < rows.size(); ++row) {
    for (DhParameter parameter : kDhParameters) {
      if (rows[row].isFree(parameter)) parameters.push_back({row, parameter});
    }
  }
  return parameters;
}

std::optional<std::size_t> PutterModel::findSensor(const std::string& sensorName) const {
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    if (sensors[i].name == sensorName) return i;
  }
  return std::nullopt;
}

std::optional<std::size_t> PutterModel::findMarker(const std::string& markerName) const {
  for (std::size_t i = 0; i < markers.size(); ++i) {
    if (markers[i].name == markerName) return i;
  }
  return std::nullopt;
}

std::optional<std::string> findProblem(const PutterModel& model) {
  if (model.rows.empty()) return std::string("rows: the model has no rows");
  for (std::size_t i = 0; i < model.rows.size(); ++i) {
    for (DhParameter parameter : kDhParameters) {
      if (!std::isfinite(model.rows[i].values[parameter])) {
        return elementPath("rows", i) + ": " + toString(parameter) + " is not a finite number";
      }
    }
  }
  const std::size_t lastLink = model.rows.size();
  std::set<std::string> sensorNames;
  for (std::size_t i = 0; i < model.sensors.size(); ++i) {
    const Sensor& sensor = model.sensors[i];
    const std::string path = elementPath("sensors", i);
    if (auto problem = findAttachmentProblem(sensor, path, lastLink, sensorNames)) return problem;
    const Eigen::Matrix3d& rotation = sensor.rotationSensorToLink;
    constexpr double kRotationTolerance = 1e-9;
    if (!rotation.allFinite() ||
        (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() >
            kRotationTolerance ||
        rotation.determinant() < 0.0) {
      return path + ".rotation_sensor_to_link: not a rotation matrix";
    }
  }
  std::set<std::string> markerNames;
  for (std::size_t i = 0; i < model.markers.size(); ++i) {
    if (auto problem = findAttachmentProblem(model.markers[i], elementPath("markers", i), lastLink,
                                             markerNames)) {
      return problem;
    }
  }
  return std::nullopt;
}

void requireValid(const PutterModel& model) {
  if (auto problem = findProblem(model)) throw std::invalid_argument(*problem);
}

PutterPose zeroPose(const PutterModel& model) {
  PutterPose pose;
  pose.jointAngles_rad.assign(model.revoluteCount(), 0.0);
  return pose;
}

PutterFrames forwardKinematics(const PutterModel& model, const PutterPose& pose) {
  return forwardKinematics(model, model.rowValues<double>(), pose);
}

RelativePose relativeSensorPose(const PutterModel& model, const std::string& from,
                                const std::string& to) {
  const auto first = model.findSensor(from);
  const auto second = model.findSensor(to);
  if (!first || !second) {
    throw std::invalid_argument("relativeSensorPose: the model has no sensor '" +
                                (first ? to : from) + "'");
  }
  return relativeSensorPose(model, model.rowValues<double>(), *first, *second);
}

std::string markerNameInModel(const std::string& captureName) {
  const std::size_t colon = captureName.rfind(':');
  return colon == std::string::npos ? captureName : captureName.substr(colon + 1);
}

}  // namespace puttkin::model
