#pragma once
// The putter as a Denavit-Hartenberg chain (docs/PUTTER_MODEL.md): value types and forward
// kinematics. SI units inside (m, rad). The kinematics are templates on the scalar type so
// that ceres::Jet can run through them (calibration, later optimisers); with Jets include
// <ceres/jet.h> before using them.
//
// Frames: link 0 is frame 0 at the grip top; link i is the frame after row i, so a model with
// N rows has N + 1 links. A row's transform is the standard DH one,
//   A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i),
// and a revolute row's theta is its offset plus its joint variable. Sensors and markers are
// fixed in a link frame. Every pose maps child coordinates into parent coordinates:
// x_world = links[i] * x_link_i.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace puttkin::model {

template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;
/// A rigid transform. Use linear(), not rotation(): rotation() runs an SVD (no Jets).
template <typename T>
using Isometry3 = Eigen::Transform<T, 3, Eigen::Isometry>;

/// The four numbers of one DH row.
enum class DhParameter { Theta = 0, D = 1, A = 2, Alpha = 3 };
inline constexpr std::array<DhParameter, 4> kDhParameters = {DhParameter::Theta, DhParameter::D,
                                                             DhParameter::A, DhParameter::Alpha};

/// "theta", "d", "a" or "alpha" (the names used in the model file's "free" lists).
const char* toString(DhParameter parameter);
/// True for theta and alpha (radians inside, degrees in files), false for d and a (metres).
inline bool isAngle(DhParameter parameter) {
  return parameter == DhParameter::Theta || parameter == DhParameter::Alpha;
}

/// The values of one DH row in scalar type T. For a revolute row theta_rad is the offset
/// that the joint variable is added to.
template <typename T>
struct DhValues {
  T theta_rad{};
  T d_m{};
  T a_m{};
  T alpha_rad{};

  T& operator[](DhParameter parameter) {
    switch (parameter) {
      case DhParameter::Theta: return theta_rad;
      case DhParameter::D: return d_m;
      case DhParameter::A: return a_m;
      case DhParameter::Alpha: return alpha_rad;
    }
    throw std::invalid_argument("unknown DH parameter");
  }
  const T& operator[](DhParameter parameter) const {
    return const_cast<DhValues&>(*this)[parameter];  // NOLINT: one switch for both
  }
};

/// One row of the chain: its values, whether it is a joint, and which values are `free`
/// (unknown well enough by hand, to be calibrated).
struct DhRow {
  DhValues<double> values;
  bool revolute = false;
  std::array<bool, 4> free{};  ///< indexed by DhParameter
  std::string label;           ///< for people, e.g. "shaft (l_sh)"; may be empty

  bool isFree(DhParameter parameter) const { return free[static_cast<std::size_t>(parameter)]; }
  void setFree(DhParameter parameter, bool isFree) {
    free[static_cast<std::size_t>(parameter)] = isFree;
  }
};

/// An IMU fixed in a link: its origin in link coordinates and its orientation as the rotation
/// sensor-to-link (v_link = rotation * v_sensor).
struct Sensor {
  std::string name;  ///< e.g. "shaft", "head"
  std::size_t link = 0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotationSensorToLink = Eigen::Matrix3d::Identity();
};

/// An optical marker fixed in a link (its centre, in link coordinates).
struct Marker {
  std::string name;  ///< as captured after the subject prefix: "heel" for "Putter:heel"
  std::size_t link = 0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

/// One free DH value: which row (0-based) and which of its four numbers.
struct DhParameterRef {
  std::size_t row = 0;
  DhParameter parameter = DhParameter::Theta;

  /// DH symbol and 1-based row number as in the thesis' Table 3.1: "d5", "alpha6", "theta5".
  /// The value is the signed DH entry, so row 5's d5 is -l_sh.
  std::string name() const;
};

/// The whole putter. A value type: copy it, change it, validate it.
struct PutterModel {
  std::string name;
  std::vector<DhRow> rows;
  std::vector<Sensor> sensors;
  std::vector<Marker> markers;

  std::size_t linkCount() const { return rows.size() + 1; }
  std::size_t revoluteCount() const;
  /// The free parameters in row order, within a row in DhParameter order.
  std::vector<DhParameterRef> freeParameters() const;
  std::optional<std::size_t> findSensor(const std::string& sensorName) const;
  std::optional<std::size_t> findMarker(const std::string& markerName) const;
  /// The DH values of every row, converted to T (Jets get zero derivatives).
  template <typename T>
  std::vector<DhValues<T>> rowValues() const;
};

/// The first problem that makes `model` unusable, as "path: reason" with the path spelled as in
/// the model file ("sensors[1].link: 12 is past the last link (10)"), or nothing when valid.
/// Checks: at least one row; finite numbers; links in range; sensor and marker names non-empty,
/// unique and without ':' (captures use it for the subject prefix); rotations orthonormal with
/// determinant +1 (to 1e-9).
/// The model marker name a capture uses for it: the part after the last ':' (Vicon labels
/// carry a subject prefix, "Putter:heel" -> "heel"). Model marker names never hold ':'.
std::string markerNameInModel(const std::string& captureName);

std::optional<std::string> findProblem(const PutterModel& model);
/// Throws std::invalid_argument with findProblem()'s text when the model is not valid.
void requireValid(const PutterModel& model);

/// Where the putter is: frame 0 in the world (x_world = base * x_0) and the joint variables
/// (rad), one per revolute row in row order.
template <typename T>
struct BasicPutterPose {
  Isometry3<T> base = Isometry3<T>::Identity();
  std::vector<T> jointAngles_rad;
};
using PutterPose = BasicPutterPose<double>;

/// A pose with the base at the world origin and every joint variable zero.
PutterPose zeroPose(const PutterModel& model);

/// Everything forward kinematics gives for one pose, in world coordinates.
template <typename T>
struct BasicPutterFrames {
  std::vector<Isometry3<T>> links;    ///< link i to world, i = 0 .. rows.size()
  std::vector<Isometry3<T>> sensors;  ///< sensor to world, in model.sensors order
  std::vector<Vector3<T>> markers_m;  ///< marker centres, in model.markers order
};
using PutterFrames = BasicPutterFrames<double>;

/// Relative pose of sensor 2 seen from sensor 1, fixed for a rigid putter:
/// rotation R_12 = R_1^T R_2 (sensor 2 to sensor 1, so R_2 = R_1 R_12 with R_i sensor-to-world)
/// and lever arm r_12 = R_1^T (p_2 - p_1), sensor 2's origin in sensor 1's frame (m).
template <typename T>
struct BasicRelativePose {
  Matrix3<T> rotation;
  Vector3<T> leverArm_m;
};
using RelativePose = BasicRelativePose<double>;

/// The 4x4 transform of one DH row, A = Rz(theta) Tz(d) Tx(a) Rx(alpha) (thesis Eq. 3.1).
template <typename T>
Isometry3<T> dhTransform(const T& theta_rad, const T& d_m, const T& a_m, const T& alpha_rad) {
  using std::cos;
  using std::sin;
  const T cosTheta = cos(theta_rad), sinTheta = sin(theta_rad);
  const T cosAlpha = cos(alpha_rad), sinAlpha = sin(alpha_rad);
  Isometry3<T> transform = Isometry3<T>::Identity();
  transform.linear() << cosTheta, -sinTheta * cosAlpha, sinTheta * sinAlpha,  //
      sinTheta, cosTheta * cosAlpha, -cosTheta * sinAlpha,                    //
      T(0), sinAlpha, cosAlpha;
  transform.translation() << a_m * cosTheta, a_m * sinTheta, d_m;
  return transform;
}

/// Pose of every link (link i to world, i = 0 .. rows.size()) for the given row values (as from
/// model.rowValues<T>(), possibly with free values replaced) and pose. Only the revolute flags
/// of `model` are read. Throws std::invalid_argument when `rows` or the joint angles do not
/// match the model's row and joint counts.
template <typename T>
std::vector<Isometry3<T>> linkPoses(const PutterModel& model, const std::vector<DhValues<T>>& rows,
                                    const BasicPutterPose<T>& pose) {
  if (rows.size() != model.rows.size()) {
    throw std::invalid_argument("linkPoses: " + std::to_string(rows.size()) +
                                " row values for a model of " + std::to_string(model.rows.size()) +
                                " rows");
  }
  if (pose.jointAngles_rad.size() != model.revoluteCount()) {
    throw std::invalid_argument("linkPoses: " + std::to_string(pose.jointAngles_rad.size()) +
                                " joint angles for a model of " +
                                std::to_string(model.revoluteCount()) + " revolute rows");
  }
  std::vector<Isometry3<T>> links;
  links.reserve(rows.size() + 1);
  links.push_back(pose.base);
  std::size_t joint = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const T theta_rad = model.rows[i].revolute ? rows[i].theta_rad + pose.jointAngles_rad[joint++]
                                               : rows[i].theta_rad;
    links.push_back(links.back() *
                    dhTransform(theta_rad, rows[i].d_m, rows[i].a_m, rows[i].alpha_rad));
  }
  return links;
}

/// Sensor to world, given the link poses from linkPoses(). Throws std::out_of_range for a link
/// index past `links` (a model that failed findProblem()).
template <typename T>
Isometry3<T> sensorPose(const Sensor& sensor, const std::vector<Isometry3<T>>& links) {
  Isometry3<T> inLink = Isometry3<T>::Identity();
  inLink.linear() = sensor.rotationSensorToLink.cast<T>();
  inLink.translation() = sensor.position_m.cast<T>();
  return links.at(sensor.link) * inLink;
}

/// Marker centre in the world, given the link poses from linkPoses(). Throws std::out_of_range
/// for a link index past `links`.
template <typename T>
Vector3<T> markerPosition(const Marker& marker, const std::vector<Isometry3<T>>& links) {
  return links.at(marker.link) * marker.position_m.cast<T>();
}

/// Every link, sensor and marker in the world. Same preconditions as linkPoses().
template <typename T>
BasicPutterFrames<T> forwardKinematics(const PutterModel& model,
                                       const std::vector<DhValues<T>>& rows,
                                       const BasicPutterPose<T>& pose) {
  BasicPutterFrames<T> frames;
  frames.links = linkPoses(model, rows, pose);
  for (const Sensor& sensor : model.sensors)
    frames.sensors.push_back(sensorPose(sensor, frames.links));
  for (const Marker& marker : model.markers) {
    frames.markers_m.push_back(markerPosition(marker, frames.links));
  }
  return frames;
}

/// The same with the model's own row values.
PutterFrames forwardKinematics(const PutterModel& model, const PutterPose& pose);

/// Relative pose between sensors `from` (1) and `to` (2), see BasicRelativePose, for the given
/// row values. It does not depend on the base pose or the joint angles. Throws
/// std::out_of_range for a sensor index past model.sensors.
template <typename T>
BasicRelativePose<T> relativeSensorPose(const PutterModel& model,
                                        const std::vector<DhValues<T>>& rows, std::size_t from,
                                        std::size_t to) {
  BasicPutterPose<T> pose;
  pose.jointAngles_rad.assign(model.revoluteCount(), T(0));
  const std::vector<Isometry3<T>> links = linkPoses(model, rows, pose);
  const Isometry3<T> first = sensorPose(model.sensors.at(from), links);
  const Isometry3<T> second = sensorPose(model.sensors.at(to), links);
  const Matrix3<T> firstToWorldTransposed = first.linear().transpose();
  return {firstToWorldTransposed * second.linear(),
          firstToWorldTransposed * (second.translation() - first.translation())};
}

/// The same by sensor name with the model's own row values, e.g. ("shaft", "head") for R_12.
/// Throws std::invalid_argument naming a sensor the model does not have.
RelativePose relativeSensorPose(const PutterModel& model, const std::string& from,
                                const std::string& to);

template <typename T>
std::vector<DhValues<T>> PutterModel::rowValues() const {
  std::vector<DhValues<T>> values;
  values.reserve(rows.size());
  for (const DhRow& row : rows) {
    values.push_back(
        {T(row.values.theta_rad), T(row.values.d_m), T(row.values.a_m), T(row.values.alpha_rad)});
  }
  return values;
}

}  // namespace puttkin::model
