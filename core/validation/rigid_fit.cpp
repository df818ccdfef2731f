#include "core/validation/rigid_fit.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace puttkin::validation {
namespace {

constexpr std::size_t kMinPoints = 3;
// Second principal spread (standard deviation across the main line) relative to the first,
// below which the points are a line. With 30 mm marker posts on a 0.5 m shaft the ratio is
// about 0.05; 1e-5 would amplify 0.3 mm of noise into radians.
constexpr double kMinRelativeSpread = 1e-5;
// Below this spread (m) all points coincide.
constexpr double kMinSpread_m = 1e-9;

}  // namespace

const char* toString(RigidFitStatus status) {
  switch (status) {
    case RigidFitStatus::Ok: return "ok";
    case RigidFitStatus::TooFewPoints: return "too few points";
    case RigidFitStatus::Collinear: return "collinear";
  }
  return "unknown";
}

RigidFitResult fitRigid(const Eigen::Matrix3Xd& body_m, const Eigen::Matrix3Xd& measured_m) {
  if (body_m.cols() != measured_m.cols()) {
    throw std::invalid_argument("fitRigid: " + std::to_string(body_m.cols()) + " body points but " +
                                std::to_string(measured_m.cols()) + " measured points");
  }
  RigidFitResult result;
  Eigen::Matrix3Xd body(3, body_m.cols()), measured(3, body_m.cols());
  Eigen::Index used = 0;
  for (Eigen::Index i = 0; i < body_m.cols(); ++i) {
    if (!body_m.col(i).allFinite() || !measured_m.col(i).allFinite()) continue;
    body.col(used) = body_m.col(i);
    measured.col(used) = measured_m.col(i);
    ++used;
  }
  body.conservativeResize(3, used);
  measured.conservativeResize(3, used);
  result.pointsUsed = static_cast<std::size_t>(used);
  if (result.pointsUsed < kMinPoints) return result;

  const Eigen::Vector3d bodyCentre = body.rowwise().mean();
  const Eigen::Matrix3Xd bodyCentred = body.colwise() - bodyCentre;
  // Eigenvalues in increasing order: [2] is the main direction, [1] the spread across it.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> scatter(bodyCentred *
                                                               bodyCentred.transpose());
  const double mainSpread_m = std::sqrt(std::max(scatter.eigenvalues()(2), 0.0));
  const double crossSpread_m = std::sqrt(std::max(scatter.eigenvalues()(1), 0.0));
  if (mainSpread_m < kMinSpread_m || crossSpread_m < kMinRelativeSpread * mainSpread_m) {
    result.status = RigidFitStatus::Collinear;
    return result;
  }

  // Eigen's Umeyama without scaling is Kabsch with the reflection guard.
  result.bodyToWorld.matrix() = Eigen::umeyama(body, measured, false);
  result.rms_m = std::sqrt(((result.bodyToWorld * body) - measured).colwise().squaredNorm().mean());
  result.status = RigidFitStatus::Ok;
  return result;
}

}  // namespace puttkin::validation
