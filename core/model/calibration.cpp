#include "core/model/calibration.h"

#include <ceres/ceres.h>
#include <ceres/covariance.h>
#include <ceres/dynamic_autodiff_cost_function.h>
#include <ceres/jet.h>
#include <ceres/manifold.h>

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>

#include "core/common/units.h"

namespace puttkin::model {
namespace {

constexpr double kMillimetresPerMetre = 1000.0;
// Base pose unknowns: 3 for the rotation (tangent space of the quaternion), 3 for the position.
constexpr std::size_t kBasePoseUnknowns = 6;
// Smallest singular value of the column-normalised Jacobian, relative to the largest, below
// which the capture is taken not to determine the parameters. The nominal blade putter's
// 16-marker capture sits near 0.04, a redundant parameter gives 1e-16; at 1e-6 the marker
// noise would be amplified a million times, so nothing useful is refused.
constexpr double kMinRelativeSingularValue = 1e-6;
// A singular vector component above this names its parameter in the refusal.
constexpr double kNamedComponent = 0.2;
// A marker that moves more than this (RMS) during the window makes its mean doubtful.
constexpr double kStillSpread_m = 0.002;

/// One marker of the model with what the capture says about it.
struct MeasuredMarker {
  std::size_t modelIndex = 0;
  std::string captureName;
  Eigen::Vector3d mean_m = Eigen::Vector3d::Zero();
  std::size_t framesUsed = 0;
  double spread_m = 0.0;
};

std::string millimetres(double length_m) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(2) << length_m * kMillimetresPerMetre << " mm";
  return text.str();
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) text += (i > 0 ? ", " : "") + names[i];
  return text;
}

/// Mean position and stillness of every model marker visible in the window; notes the rest.
std::vector<MeasuredMarker> measureMarkers(const PutterModel& model, const MarkerRecording& capture,
                                           std::size_t firstFrame, std::size_t frameCount,
                                           std::vector<std::string>& notes) {
  std::vector<std::optional<std::size_t>> captureIndexOfModel(model.markers.size());
  std::vector<std::string> ignored;
  for (std::size_t j = 0; j < capture.markerCount(); ++j) {
    const auto modelIndex = model.findMarker(markerNameInModel(capture.names[j]));
    if (!modelIndex) {
      ignored.push_back(capture.names[j]);
      continue;
    }
    if (captureIndexOfModel[*modelIndex]) {
      throw CalibrationError("capture markers '" +
                             capture.names[*captureIndexOfModel[*modelIndex]] + "' and '" +
                             capture.names[j] + "' both match the model's marker '" +
                             model.markers[*modelIndex].name + "'");
    }
    captureIndexOfModel[*modelIndex] = j;
  }
  if (!ignored.empty()) {
    notes.push_back("capture markers not in the model, ignored: " + joined(ignored));
  }

  std::vector<MeasuredMarker> measured;
  for (std::size_t m = 0; m < model.markers.size(); ++m) {
    const std::string& name = model.markers[m].name;
    if (!captureIndexOfModel[m]) {
      notes.push_back("marker '" + name + "' is not in the capture: dropped");
      continue;
    }
    MeasuredMarker marker;
    marker.modelIndex = m;
    marker.captureName = capture.names[*captureIndexOfModel[m]];
    std::vector<Eigen::Vector3d> visible;
    for (std::size_t f = firstFrame; f < firstFrame + frameCount; ++f) {
      const Eigen::Vector3d position = capture.position(f, *captureIndexOfModel[m]);
      if (position.allFinite()) visible.push_back(position);
    }
    if (visible.empty()) {
      notes.push_back("marker '" + name + "' is occluded in every frame of the window: dropped");
      continue;
    }
    for (const Eigen::Vector3d& position : visible) marker.mean_m += position;
    marker.mean_m /= static_cast<double>(visible.size());
    double squaredSpread = 0.0;
    for (const Eigen::Vector3d& position : visible) {
      squaredSpread += (position - marker.mean_m).squaredNorm();
    }
    marker.framesUsed = visible.size();
    marker.spread_m = std::sqrt(squaredSpread / static_cast<double>(visible.size()));
    if (marker.spread_m > kStillSpread_m) {
      notes.push_back("marker '" + name + "' moves by " + millimetres(marker.spread_m) +
                      " RMS in the window: is the capture static?");
    }
    measured.push_back(marker);
  }
  return measured;
}

/// The rigid transform that best maps `from` onto `to` (least squares, Kabsch). Throws
/// CalibrationError when the points are (nearly) collinear, which leaves a rotation free.
Eigen::Isometry3d rigidFit(const std::vector<Eigen::Vector3d>& from,
                           const std::vector<Eigen::Vector3d>& to) {
  Eigen::Vector3d fromCentre = Eigen::Vector3d::Zero(), toCentre = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    fromCentre += from[i];
    toCentre += to[i];
  }
  fromCentre /= static_cast<double>(from.size());
  toCentre /= static_cast<double>(to.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d fromScatter = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    covariance += (from[i] - fromCentre) * (to[i] - toCentre).transpose();
    fromScatter += (from[i] - fromCentre) * (from[i] - fromCentre).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> scatter(fromScatter);
  constexpr double kCollinear = 1e-10;  // second principal variance / first
  if (scatter.singularValues()(1) <= kCollinear * scatter.singularValues()(0)) {
    throw CalibrationError("the visible markers are collinear: the base pose is not determined");
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d reflectionFix = Eigen::Matrix3d::Identity();
  reflectionFix(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = svd.matrixV() * reflectionFix * svd.matrixU().transpose();
  transform.translation() = toCentre - transform.linear() * fromCentre;
  return transform;
}

/// Residual of one marker: modelled minus mean measured position (m). Parameter blocks: base
/// rotation quaternion (w, x, y, z), base position (m), and, when there are any, the free DH
/// values (SI) in freeParameters() order.
class MarkerResidual {
 public:
  MarkerResidual(const PutterModel& model, std::vector<DhParameterRef> freeParameters,
                 std::size_t markerIndex, const Eigen::Vector3d& measured_m)
      : model_(model),
        free_(std::move(freeParameters)),
        marker_(model.markers.at(markerIndex)),
        measured_m_(measured_m) {}

  template <typename T>
  bool operator()(T const* const* parameters, T* residual) const {
    const T* rotation = parameters[0];
    const T* position = parameters[1];
    BasicPutterPose<T> pose;
    // The quaternion manifold keeps the quaternion at unit norm.
    pose.base.linear() =
        Eigen::Quaternion<T>(rotation[0], rotation[1], rotation[2], rotation[3]).toRotationMatrix();
    pose.base.translation() << position[0], position[1], position[2];
    pose.jointAngles_rad.assign(model_.revoluteCount(), T(0));
    std::vector<DhValues<T>> rows = model_.rowValues<T>();
    for (std::size_t i = 0; i < free_.size(); ++i) {
      rows[free_[i].row][free_[i].parameter] = parameters[2][i];
    }
    const Vector3<T> modelled = markerPosition(marker_, linkPoses(model_, rows, pose));
    for (Eigen::Index c = 0; c < 3; ++c) residual[c] = modelled[c] - T(measured_m_[c]);
    return true;
  }

 private:
  const PutterModel& model_;
  std::vector<DhParameterRef> free_;
  Marker marker_;
  Eigen::Vector3d measured_m_;
};

/// Wires the caller's progress callback into Ceres; returning false from it aborts the solve.
class ProgressCallback : public ceres::IterationCallback {
 public:
  explicit ProgressCallback(const std::function<bool(int, double)>& progress)
      : progress_(progress) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    return progress_(summary.iteration, summary.cost) ? ceres::SOLVER_CONTINUE
                                                      : ceres::SOLVER_ABORT;
  }

 private:
  const std::function<bool(int, double)>& progress_;
};

std::unique_ptr<ceres::LossFunction> makeLoss(const CalibrationOptions& options) {
  switch (options.robustLoss) {
    case RobustLoss::None: return nullptr;
    case RobustLoss::Huber: return std::make_unique<ceres::HuberLoss>(options.robustLossScale_m);
    case RobustLoss::Cauchy: return std::make_unique<ceres::CauchyLoss>(options.robustLossScale_m);
  }
  return nullptr;
}

void checkOptions(const CalibrationOptions& options) {
  if (options.robustLoss != RobustLoss::None &&
      !(std::isfinite(options.robustLossScale_m) && options.robustLossScale_m > 0.0)) {
    throw CalibrationError("robustLossScale_m must be a positive length");
  }
  if (options.maxIterations < 1) throw CalibrationError("maxIterations must be at least 1");
  if (!(options.maxUsableRms_m > 0.0)) {
    throw CalibrationError("maxUsableRms_m must be a positive length");
  }
}

/// The window [first, first + count) of the capture, checked against its length.
std::size_t windowLength(const MarkerRecording& capture, const CalibrationOptions& options) {
  const std::size_t frames = capture.frameCount();
  if (capture.positions_m.cols() != static_cast<Eigen::Index>(3 * capture.markerCount())) {
    throw CalibrationError("the capture has " + std::to_string(capture.positions_m.cols()) +
                           " position columns for " + std::to_string(capture.markerCount()) +
                           " markers");
  }
  if (options.firstFrame >= frames) {
    throw CalibrationError("the window starts at frame " + std::to_string(options.firstFrame) +
                           " but the capture has " + std::to_string(frames) + " frames");
  }
  const std::size_t available = frames - options.firstFrame;
  if (options.frameCount > available) {
    throw CalibrationError("the window of " + std::to_string(options.frameCount) +
                           " frames from frame " + std::to_string(options.firstFrame) +
                           " runs past the capture's " + std::to_string(frames) + " frames");
  }
  return options.frameCount == 0 ? available : options.frameCount;
}

/// Refuses a problem whose Jacobian at the start point is rank-deficient, naming the
/// parameters along the direction that moves no visible marker. Columns are normalised first
/// so that metres and radians compare.
void requireFullRank(ceres::Problem& problem, const std::vector<DhParameterRef>& free) {
  ceres::CRSMatrix sparse;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &sparse);
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(sparse.num_rows, sparse.num_cols);
  for (int row = 0; row < sparse.num_rows; ++row) {
    for (int k = sparse.rows[static_cast<std::size_t>(row)];
         k < sparse.rows[static_cast<std::size_t>(row) + 1]; ++k) {
      jacobian(row, sparse.cols[static_cast<std::size_t>(k)]) =
          sparse.values[static_cast<std::size_t>(k)];
    }
  }
  std::vector<std::string> columnNames = {"base rotation", "base rotation", "base rotation",
                                          "base position", "base position", "base position"};
  for (const DhParameterRef& parameter : free) columnNames.push_back(parameter.name());

  const double largestColumn = jacobian.colwise().norm().maxCoeff();
  for (Eigen::Index c = 0; c < jacobian.cols(); ++c) {
    const double norm = jacobian.col(c).norm();
    // An exactly unobserved parameter has a zero column; keep it zero for the SVD to find.
    jacobian.col(c) /= norm > 1e-12 * largestColumn ? norm : largestColumn;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeThinV);
  const Eigen::VectorXd& singular = svd.singularValues();
  const Eigen::Index last = singular.size() - 1;
  if (singular(last) >= kMinRelativeSingularValue * singular(0)) return;

  std::vector<std::string> names;
  for (Eigen::Index c = 0; c < svd.matrixV().rows(); ++c) {
    const std::string& name = columnNames[static_cast<std::size_t>(c)];
    if (std::abs(svd.matrixV()(c, last)) > kNamedComponent &&
        std::find(names.begin(), names.end(), name) == names.end()) {
      names.push_back(name);
    }
  }
  throw CalibrationError("the capture cannot determine " + joined(names) +
                         (names.size() == 1
                              ? ": changing it moves no visible marker"
                              : ": only a combination of them moves the visible markers") +
                         " (add markers on the links these parameters move, or fix them)");
}

/// Standard deviations of the free values: ceres::Covariance (unit residual variance) scaled
/// by the residual variance of the fit, 2 cost / (residuals - unknowns).
std::vector<double> standardDeviations(ceres::Problem& problem, double* freeValues,
                                       std::size_t freeCount, double finalCost,
                                       std::size_t residualCount) {
  ceres::Covariance::Options covarianceOptions;
  covarianceOptions.algorithm_type = ceres::DENSE_SVD;
  covarianceOptions.num_threads = 1;
  ceres::Covariance covariance(covarianceOptions);
  const std::vector<std::pair<const double*, const double*>> blocks = {{freeValues, freeValues}};
  if (!covariance.Compute(blocks, &problem)) {
    throw CalibrationError(
        "the covariance of the free parameters cannot be computed: the capture does not "
        "determine them");
  }
  Eigen::MatrixXd block(freeCount, freeCount);
  covariance.GetCovarianceBlock(freeValues, freeValues, block.data());  // symmetric: any order
  const double residualVariance =
      2.0 * finalCost / static_cast<double>(residualCount - freeCount - kBasePoseUnknowns);
  std::vector<double> deviations;
  for (Eigen::Index i = 0; i < block.rows(); ++i) {
    deviations.push_back(std::sqrt(std::max(0.0, block(i, i)) * residualVariance));
  }
  return deviations;
}

}  // namespace

CalibrationResult calibrate(const PutterModel& model, const MarkerRecording& capture,
                            const CalibrationOptions& options) {
  if (auto problem = findProblem(model)) throw CalibrationError("invalid model: " + *problem);
  checkOptions(options);
  CalibrationResult result;
  result.framesUsed = windowLength(capture, options);
  const std::vector<MeasuredMarker> measured =
      measureMarkers(model, capture, options.firstFrame, result.framesUsed, result.notes);

  const std::vector<DhParameterRef> free = model.freeParameters();
  const std::size_t unknowns = free.size() + kBasePoseUnknowns;
  // Three coordinates per marker; one more than the unknowns leaves a residual variance.
  const std::size_t markersNeeded = std::max<std::size_t>(3, unknowns / 3 + 1);
  if (measured.size() < markersNeeded) {
    throw CalibrationError(std::to_string(measured.size()) + " markers are visible; at least " +
                           std::to_string(markersNeeded) + " are needed to determine " +
                           std::to_string(free.size()) + " free parameters and the base pose");
  }

  // Start from the nominal model placed on the measured markers by a rigid fit.
  const PutterFrames nominal = forwardKinematics(model, zeroPose(model));
  std::vector<Eigen::Vector3d> modelled, means;
  for (const MeasuredMarker& marker : measured) {
    modelled.push_back(nominal.markers_m[marker.modelIndex]);
    means.push_back(marker.mean_m);
  }
  const Eigen::Isometry3d start = rigidFit(modelled, means);
  const Eigen::Quaterniond startRotation(start.linear());
  double rotation[4] = {startRotation.w(), startRotation.x(), startRotation.y(), startRotation.z()};
  double position[3] = {start.translation().x(), start.translation().y(), start.translation().z()};
  std::vector<double> freeValues;
  for (const DhParameterRef& parameter : free) {
    freeValues.push_back(model.rows[parameter.row].values[parameter.parameter]);
  }

  ceres::Problem::Options problemOptions;
  problemOptions.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problemOptions.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problemOptions);
  const std::unique_ptr<ceres::LossFunction> loss = makeLoss(options);
  ceres::QuaternionManifold quaternionManifold;
  for (const MeasuredMarker& marker : measured) {
    auto* cost = new ceres::DynamicAutoDiffCostFunction<MarkerResidual>(
        new MarkerResidual(model, free, marker.modelIndex, marker.mean_m));
    cost->AddParameterBlock(4);
    cost->AddParameterBlock(3);
    std::vector<double*> blocks = {rotation, position};
    if (!free.empty()) {
      cost->AddParameterBlock(static_cast<int>(free.size()));
      blocks.push_back(freeValues.data());
    }
    cost->SetNumResiduals(3);
    problem.AddResidualBlock(cost, loss.get(), blocks);
  }
  problem.SetManifold(rotation, &quaternionManifold);
  requireFullRank(problem, free);

  ceres::Solver::Options solverOptions;
  solverOptions.linear_solver_type = ceres::DENSE_QR;
  solverOptions.max_num_iterations = options.maxIterations;
  solverOptions.function_tolerance = 1e-14;
  solverOptions.parameter_tolerance = 1e-12;
  solverOptions.gradient_tolerance = 1e-16;
  solverOptions.num_threads = 1;
  solverOptions.logging_type = ceres::SILENT;
  std::unique_ptr<ProgressCallback> progress;
  if (options.progress) {
    progress = std::make_unique<ProgressCallback>(options.progress);
    solverOptions.callbacks.push_back(progress.get());
  }
  ceres::Solver::Summary summary;
  ceres::Solve(solverOptions, &problem, &summary);
  result.solverStatus = ceres::TerminationTypeToString(summary.termination_type);
  result.solverMessage = summary.message;
  result.iterations = static_cast<int>(summary.iterations.size());
  result.cancelled = summary.termination_type == ceres::USER_FAILURE;

  std::vector<double> deviations(free.size(), std::numeric_limits<double>::quiet_NaN());
  if (!result.cancelled && !free.empty()) {
    deviations = standardDeviations(problem, freeValues.data(), free.size(), summary.final_cost,
                                    3 * measured.size());
  }

  result.model = model;
  for (std::size_t i = 0; i < free.size(); ++i) {
    result.model.rows[free[i].row].values[free[i].parameter] = freeValues[i];
    result.parameters.push_back(
        {free[i], model.rows[free[i].row].values[free[i].parameter], freeValues[i], deviations[i]});
  }
  result.pose = zeroPose(model);
  result.pose.base.linear() = Eigen::Quaterniond(rotation[0], rotation[1], rotation[2], rotation[3])
                                  .normalized()
                                  .toRotationMatrix();
  result.pose.base.translation() = Eigen::Vector3d(position[0], position[1], position[2]);

  const PutterFrames fitted = forwardKinematics(result.model, result.pose);
  double squaredResiduals = 0.0;
  for (const MeasuredMarker& marker : measured) {
    const double residual_m = (fitted.markers_m[marker.modelIndex] - marker.mean_m).norm();
    squaredResiduals += residual_m * residual_m;
    result.markers.push_back({model.markers[marker.modelIndex].name, marker.captureName,
                              marker.framesUsed, residual_m, marker.spread_m});
    if (residual_m > options.robustLossScale_m) {
      result.notes.push_back("marker '" + result.markers.back().name + "' lies " +
                             millimetres(residual_m) +
                             " from the model, beyond the robust-loss scale: moved or "
                             "mislabelled?");
    }
  }
  result.residualRms_m = std::sqrt(squaredResiduals / static_cast<double>(measured.size()));

  result.usable = false;
  if (result.cancelled) {
    result.notes.push_back("cancelled after " + std::to_string(result.iterations) +
                           " iterations: not usable");
  } else if (summary.termination_type != ceres::CONVERGENCE) {
    result.notes.push_back("the solver did not converge (" + result.solverStatus + ": " +
                           summary.message + "): not usable");
  } else if (result.residualRms_m > options.maxUsableRms_m) {
    result.notes.push_back("residual RMS " + millimetres(result.residualRms_m) + " exceeds " +
                           millimetres(options.maxUsableRms_m) + ": not usable");
  } else {
    result.usable = true;
  }
  return result;
}

double toDisplayUnits(DhParameter parameter, double siValue) {
  return siValue * (isAngle(parameter) ? kRadToDeg : kMillimetresPerMetre);
}

const char* displayUnit(DhParameter parameter) {
  return isAngle(parameter) ? "deg" : "mm";
}

std::string formatCalibrationReport(const CalibrationResult& result) {
  std::ostringstream text;
  text << std::fixed;
  text << "Calibration of '" << result.model.name << "': " << result.solverStatus << " after "
       << result.iterations << " iterations, " << (result.usable ? "usable" : "NOT usable") << "\n"
       << result.markers.size() << " markers, " << result.framesUsed << " frames, residual RMS "
       << millimetres(result.residualRms_m) << "\n\n"
       << "parameter   nominal    estimate   change     std dev    unit  row\n";
  for (const ParameterEstimate& estimate : result.parameters) {
    const DhParameter parameter = estimate.parameter.parameter;
    const double nominal = toDisplayUnits(parameter, estimate.nominal);
    const double value = toDisplayUnits(parameter, estimate.estimate);
    text << std::left << std::setw(10) << estimate.parameter.name() << std::right
         << std::setprecision(3) << std::setw(10) << nominal << " " << std::setw(10) << value << " "
         << std::setw(10) << value - nominal << " " << std::setw(10)
         << toDisplayUnits(parameter, estimate.standardDeviation) << "  " << std::left
         << std::setw(5) << displayUnit(parameter) << " "
         << result.model.rows[estimate.parameter.row].label << std::right << "\n";
  }
  text << "\nmarker            residual     spread   frames  capture name\n";
  for (const MarkerFit& marker : result.markers) {
    text << std::left << std::setw(16) << marker.name << std::right << std::setw(11)
         << millimetres(marker.residual_m) << std::setw(11) << millimetres(marker.spread_m)
         << std::setw(9) << marker.framesUsed << "  " << marker.captureName << "\n";
  }
  if (!result.notes.empty()) text << "\nnotes:\n";
  for (const std::string& note : result.notes) text << "- " << note << "\n";
  return text.str();
}

}  // namespace puttkin::model
