#include "core/io/putter_model_json.h"

#include <Eigen/SVD>

#include <cmath>
#include <sstream>

#include "core/common/settings_schema.h"
#include "core/common/units.h"
#include "core/io/atomic_file.h"
#include "core/io/read_error.h"
#include "core/io/text.h"
#include "core/io_internal/json_document.h"

namespace puttkin::model {
namespace {

using io::json::Json;

// Hand-written matrices ("0.9397") are accepted to this tolerance and then made exact.
constexpr double kRotationReadTolerance = 1e-3;
// A model file is a few kB; refuse to read a large file given by mistake.
constexpr std::size_t kMaxModelFileBytes = std::size_t{16} << 20;

/// Key names of the DH values in the file, indexed by DhParameter.
const char* fileKey(DhParameter parameter) {
  switch (parameter) {
    case DhParameter::Theta: return "theta_deg";
    case DhParameter::D: return "d_m";
    case DhParameter::A: return "a_m";
    case DhParameter::Alpha: return "alpha_deg";
  }
  return "unknown";
}

/// File value (deg or m) to SI (rad or m) and back.
double toSi(DhParameter parameter, double fileValue) {
  return isAngle(parameter) ? fileValue / kRadToDeg : fileValue;
}
double toFile(DhParameter parameter, double siValue) {
  return isAngle(parameter) ? siValue * kRadToDeg : siValue;
}

/// Rounds to 10 decimals so that a saved file reads "90.0", not "90.00000000000001". Dividing
/// the rounded integer by the exact 1e10 gives the double nearest to the short decimal; adding
/// 0.0 turns -0.0 into 0.0.
double rounded(double value) {
  return std::round(value * 1e10) / 1e10 + 0.0;
}

/// Reads the JSON tree with a path for every value, so that each error names its key.
class ModelReader {
 public:
  explicit ModelReader(std::string fileName) : fileName_(std::move(fileName)) {}

  PutterModel read(const Json& document) const {
    if (!document.is_object()) fail("(top level)", "expected a JSON object");
    checkFormat(document);
    PutterModel model;
    if (document.contains("name")) model.name = text(document["name"], "name");
    const Json& rows = array(member(document, "rows", ""), "rows");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      model.rows.push_back(readRow(rows[i], "rows[" + std::to_string(i) + "]"));
    }
    const Json& sensors = array(member(document, "sensors", ""), "sensors");
    for (std::size_t i = 0; i < sensors.size(); ++i) {
      model.sensors.push_back(readSensor(sensors[i], "sensors[" + std::to_string(i) + "]"));
    }
    const Json& markers = array(member(document, "markers", ""), "markers");
    for (std::size_t i = 0; i < markers.size(); ++i) {
      model.markers.push_back(readMarker(markers[i], "markers[" + std::to_string(i) + "]"));
    }
    if (auto problem = findProblem(model)) throw io::ReadError::atLine(fileName_, 0, *problem);
    return model;
  }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& reason) const {
    throw io::ReadError::atLine(fileName_, 0, path + ": " + reason);
  }

  const Json& member(const Json& object, const char* key, const std::string& path) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(settings::joinKey(path, key), "missing");
    return *it;
  }

  const Json& object(const Json& value, const std::string& path) const {
    if (!value.is_object()) fail(path, "expected an object");
    return value;
  }

  const Json& array(const Json& value, const std::string& path) const {
    if (!value.is_array()) fail(path, "expected an array");
    return value;
  }

  std::string text(const Json& value, const std::string& path) const {
    if (!value.is_string()) fail(path, "expected a string");
    return value.get<std::string>();
  }

  double number(const Json& value, const std::string& path) const {
    if (!value.is_number()) fail(path, "expected a number");
    return value.get<double>();
  }

  Eigen::Vector3d vector3(const Json& value, const std::string& path) const {
    if (!value.is_array() || value.size() != 3) fail(path, "expected an array of 3 numbers");
    return {number(value[0], path + "[0]"), number(value[1], path + "[1]"),
            number(value[2], path + "[2]")};
  }

  std::size_t linkIndex(const Json& value, const std::string& path) const {
    if (!value.is_number_integer() || value.get<long long>() < 0) {
      fail(path, "expected a link index (an integer >= 0)");
    }
    return value.get<std::size_t>();
  }

  void checkFormat(const Json& document) const {
    const Json& format = member(document, "format", "");
    if (!format.is_string() || format.get<std::string>() != kPutterModelFormat) {
      fail("format", std::string("expected '") + kPutterModelFormat + "', found " + format.dump());
    }
  }

  DhRow readRow(const Json& value, const std::string& path) const {
    object(value, path);
    DhRow row;
    for (DhParameter parameter : kDhParameters) {
      const char* key = fileKey(parameter);
      row.values[parameter] =
          toSi(parameter, number(member(value, key, path), settings::joinKey(path, key)));
    }
    if (value.contains("revolute")) {
      const Json& revolute = value["revolute"];
      if (!revolute.is_boolean())
        fail(settings::joinKey(path, "revolute"), "expected true or false");
      row.revolute = revolute.get<bool>();
    }
    if (value.contains("label")) row.label = text(value["label"], settings::joinKey(path, "label"));
    if (value.contains("free")) {
      const std::string freePath = settings::joinKey(path, "free");
      const Json& names = array(value["free"], freePath);
      for (std::size_t i = 0; i < names.size(); ++i) {
        row.setFree(freeParameter(names[i], freePath + "[" + std::to_string(i) + "]"), true);
      }
    }
    return row;
  }

  DhParameter freeParameter(const Json& value, const std::string& path) const {
    const std::string name = text(value, path);
    for (DhParameter parameter : kDhParameters) {
      if (name == toString(parameter)) return parameter;
    }
    fail(path, "unknown parameter '" + name + "' (expected theta, d, a or alpha)");
  }

  Sensor readSensor(const Json& value, const std::string& path) const {
    object(value, path);
    Sensor sensor;
    sensor.name = text(member(value, "name", path), settings::joinKey(path, "name"));
    sensor.link = linkIndex(member(value, "link", path), settings::joinKey(path, "link"));
    sensor.position_m =
        vector3(member(value, "position_m", path), settings::joinKey(path, "position_m"));
    sensor.rotationSensorToLink = rotation(member(value, "rotation_sensor_to_link", path),
                                           settings::joinKey(path, "rotation_sensor_to_link"));
    return sensor;
  }

  /// A 3x3 matrix given as 3 rows, made exactly orthonormal (nearest rotation, by SVD).
  Eigen::Matrix3d rotation(const Json& value, const std::string& path) const {
    if (!value.is_array() || value.size() != 3) fail(path, "expected 3 rows of 3 numbers");
    Eigen::Matrix3d matrix;
    for (Eigen::Index r = 0; r < 3; ++r) {
      matrix.row(r) =
          vector3(value[static_cast<std::size_t>(r)], path + "[" + std::to_string(r) + "]")
              .transpose();
    }
    const double orthonormalityError =
        (matrix.transpose() * matrix - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (orthonormalityError > kRotationReadTolerance || matrix.determinant() <= 0.0) {
      std::ostringstream reason;
      reason << "not a rotation matrix (max |R^T R - I| = " << orthonormalityError
             << ", det = " << matrix.determinant() << ")";
      fail(path, reason.str());
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(matrix, Eigen::ComputeFullU | Eigen::ComputeFullV);
    return svd.matrixU() * svd.matrixV().transpose();
  }

  Marker readMarker(const Json& value, const std::string& path) const {
    object(value, path);
    Marker marker;
    marker.name = text(member(value, "name", path), settings::joinKey(path, "name"));
    marker.link = linkIndex(member(value, "link", path), settings::joinKey(path, "link"));
    marker.position_m =
        vector3(member(value, "position_m", path), settings::joinKey(path, "position_m"));
    return marker;
  }

  std::string fileName_;
};

Json vectorJson(const Eigen::Vector3d& vector) {
  return Json::array({rounded(vector.x()), rounded(vector.y()), rounded(vector.z())});
}

/// The element of `original` (an array of objects) whose "name" is `name`, or an empty object.
Json namedElement(const Json& original, const std::string& name) {
  if (original.is_array()) {
    for (const Json& element : original) {
      if (element.is_object() && element.value("name", std::string()) == name) return element;
    }
  }
  return Json::object();
}

Json rowJson(const DhRow& row, Json merged) {
  if (!merged.is_object()) merged = Json::object();
  if (row.label.empty()) {
    merged.erase("label");
  } else {
    merged["label"] = row.label;
  }
  // Only the non-default flags are written, so the nominal file stays short.
  if (row.revolute) {
    merged["revolute"] = true;
  } else {
    merged.erase("revolute");
  }
  for (DhParameter parameter : kDhParameters) {
    merged[fileKey(parameter)] = rounded(toFile(parameter, row.values[parameter]));
  }
  Json freeNames = Json::array();
  for (DhParameter parameter : kDhParameters) {
    if (row.isFree(parameter)) freeNames.push_back(toString(parameter));
  }
  if (freeNames.empty()) {
    merged.erase("free");
  } else {
    merged["free"] = freeNames;
  }
  return merged;
}

Json sensorJson(const Sensor& sensor, Json merged) {
  merged["name"] = sensor.name;
  merged["link"] = sensor.link;
  merged["position_m"] = vectorJson(sensor.position_m);
  Json rows = Json::array();
  for (Eigen::Index r = 0; r < 3; ++r) {
    rows.push_back(vectorJson(sensor.rotationSensorToLink.row(r).transpose()));
  }
  merged["rotation_sensor_to_link"] = rows;
  return merged;
}

Json markerJson(const Marker& marker, Json merged) {
  merged["name"] = marker.name;
  merged["link"] = marker.link;
  merged["position_m"] = vectorJson(marker.position_m);
  return merged;
}

/// One line for `value` with ", " and ": " separators (nlohmann's dump() has no spaces).
std::string inlineText(const Json& value) {
  std::string text;
  if (value.is_array() || value.is_object()) {
    const bool isObject = value.is_object();
    text += isObject ? "{" : "[";
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (it != value.begin()) text += ", ";
      if (isObject) text += Json(it.key()).dump() + ": ";
      text += inlineText(it.value());
    }
    return text + (isObject ? "}" : "]");
  }
  return value.dump();
}

/// Indented text that keeps small values (a position, a marker, a row) on one line when that
/// line (with its comma) fits in the 100 columns people read the file in. `column` is where `value`
/// starts.
std::string prettyText(const Json& value, std::size_t indent, std::size_t column) {
  constexpr std::size_t kColumns = 100;
  const std::string oneLine = inlineText(value);
  const bool isContainer = value.is_array() || value.is_object();
  if (!isContainer || value.empty() || (indent > 0 && column + oneLine.size() < kColumns)) {
    return oneLine;
  }
  const bool isObject = value.is_object();
  const std::string inner(indent + 2, ' ');
  std::string text = isObject ? "{\n" : "[\n";
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (it != value.begin()) text += ",\n";
    const std::string key = isObject ? Json(it.key()).dump() + ": " : std::string();
    text += inner + key + prettyText(it.value(), inner.size(), inner.size() + key.size());
  }
  return text + "\n" + std::string(indent, ' ') + (isObject ? "}" : "]");
}

/// `source[key]` when it is an array, otherwise an empty array (merging then adds nothing).
Json sourceArray(const Json& source, const char* key) {
  const auto it = source.find(key);
  return it != source.end() && it->is_array() ? *it : Json::array();
}

}  // namespace

PutterModelDocument parsePutterModel(std::string_view text, const std::string& fileName) {
  PutterModelDocument document;
  document.model = ModelReader(fileName).read(io::json::parseObject(text, fileName));
  document.source = std::string(text);
  return document;
}

PutterModelDocument loadPutterModel(const std::filesystem::path& path) {
  return parsePutterModel(io::readFileBytes(path.string(), kMaxModelFileBytes), path.string());
}

std::string formatPutterModel(const PutterModelDocument& document) {
  const PutterModel& model = document.model;
  requireValid(model);
  // The source was read by parsePutterModel(): valid JSON; anything else is left out.
  Json merged = Json::parse(document.source, nullptr, false);
  if (!merged.is_object()) merged = Json::object();
  merged["format"] = kPutterModelFormat;
  if (model.name.empty()) {
    merged.erase("name");
  } else {
    merged["name"] = model.name;
  }

  const Json sourceRows = sourceArray(merged, "rows");
  Json rows = Json::array();
  for (std::size_t i = 0; i < model.rows.size(); ++i) {
    rows.push_back(rowJson(model.rows[i], i < sourceRows.size() ? sourceRows[i] : Json::object()));
  }
  merged["rows"] = rows;

  const Json sourceSensors = sourceArray(merged, "sensors");
  Json sensors = Json::array();
  for (const Sensor& sensor : model.sensors) {
    sensors.push_back(sensorJson(sensor, namedElement(sourceSensors, sensor.name)));
  }
  merged["sensors"] = sensors;

  const Json sourceMarkers = sourceArray(merged, "markers");
  Json markers = Json::array();
  for (const Marker& marker : model.markers) {
    markers.push_back(markerJson(marker, namedElement(sourceMarkers, marker.name)));
  }
  merged["markers"] = markers;
  return prettyText(merged, 0, 0) + "\n";
}

void savePutterModel(const std::filesystem::path& path, const PutterModelDocument& document) {
  io::writeFileAtomically(path, formatPutterModel(document));
}

}  // namespace puttkin::model
