#pragma once
// The "fused" pipeline: a batch smoother of the whole trial over all IMUs on one rigid putter,
// solved by Ceres (sparse normal Cholesky, Levenberg-Marquardt) from the proposed pipeline's
// result. docs/FUSED_SMOOTHER.md describes the method, its choices and what they were
// measured to do.
//
// States, one set per IMU sample k: the orientation q_k of the first model sensor (the
// reference, the shaft: sensor-to-navigation, Hamilton w-x-y-z, on ceres::QuaternionManifold),
// the position p_k, velocity v_k and gravity-free acceleration a_k of its origin (navigation
// frame). Per trial: every IMU's gyroscope and accelerometer bias (constant), and for every
// other sensor a small rotation d_s of its mount (R_1s' = R_1s Exp(d_s), sensor-s frame) and a
// change e_s of its lever arm (r_1s' = r_1s + e_s, reference frame; held at zero unless
// FusedSettings::leverArmPriorSigma_m > 0) with respect to the model. And the small rotations of
// every gyroscope's and every other accelerometer's axes within its housing (the datasheet's
// alignment error; the reference accelerometer's axes define its housing): two gyroscopes on
// one body measure the relative rotation of their axes precisely, and those sit up to 0.1 deg
// from the accelerometers'.
//
// Residuals (each divided by its sigma from FusedSettings):
//  - gyroscope of sensor s over [t_{k-1}, t_k]: (R_1s' G_s)^T Log(q_{k-1}^-1 q_k) / dt = the
//    measured rate (the mean of samples k-1 and k with GyroIntegration::IntervalMean: MTw
//    samples are interval means, docs/PIPELINES.md) - b_w,s;
//  - accelerometer of sensor s at sample k: f_k - b_a,s = (R_1s' A_s)^T (R_k^T (a_k - g) +
//    alpha_k x r_1s' + w_k x (w_k x r_1s')), w and alpha from the neighbouring orientations
//    (A_s = identity and r_1s = 0 for the reference, at every sample; the others at every
//    sample but the first and the last);
//  - kinematics (the trapezoid rule of strapdown.h): v_k - v_{k-1} = dt (a_{k-1} + a_k) / 2,
//    p_k - p_{k-1} = dt (v_{k-1} + v_k) / 2, stiff: they define the states, they measure nothing;
//  - zero velocity and zero angular rate of the reference sensor in both static windows;
//  - the swing height band (settings.swing.height_m, of settings.swing.sensor above its height
//    at the last sample of the first static window) as a one-sided penalty outside the band;
//  - priors: accelerometer biases, mount rotations, axes rotations (G_s, A_s) and lever-arm
//    changes about 0;
//  - a Huber loss on the accelerometer and gyroscope residuals from the impact for
//    FusedSettings::impactWindow_s: the head's ring is vibration of the mount, not motion.
//
// Gauge: the heading and the horizontal position are unobservable without a magnetometer or
// markers. The reference sensor's position at the first sample of the first static window is
// held at the start's (zero), and its heading there is held by a stiff prior at the start's,
// so the estimate is in the navigation frame of the other pipelines (pipeline.h). Nothing is
// fitted to a reference; nothing here reads markers or simulator truth.
//
// Threads: pure functions of their arguments; run them on any thread.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "core/common/rotation.h"
#include "core/common/run_control.h"
#include "core/estimation/pipeline.h"
#include "core/model/putter_model.h"

namespace puttkin::estimation {

/// Runs the fused smoother (pipeline "fused") from `proposed`, the proposed pipeline's result
/// on the same input and settings (pipelineRegistry() hands it over; runPipeline("fused", ...)
/// runs it first; the runner names the result and every progress report "fused"). Progress:
/// one report per Ceres iteration, fraction iteration / FusedSettings::maxIterations,
/// RunProgress::evaluation the iteration, objective Ceres' cost. A cancel request stops it within
/// one iteration (tens of milliseconds) with status Cancelled and the last iterate.
/// result.evaluations is the smoother's iteration count, result.objective_deg2 the squared angle
/// (deg^2) of the estimated relative mount from the model's (J of pipeline.h for a rigid body),
/// result.mountCorrections one entry per sensor after the first. The trajectories are the putter's
/// pose at the model's sensor frames (the model's mounts and lever arms), like every other
/// pipeline's and like a marker reference built from the model; sensor s's own frame is its
/// trajectory turned by its correction, R Exp(d), its origin moved by the lever-arm change. So a
/// sensor taped off its model mount does not show up as an orientation error, and the stroke
/// metrics read the putter, not the tape. Status: Ok on convergence, MaxEvaluations when
/// FusedSettings::maxIterations ran out, Failed (with the proposed start kept) when Ceres fails; a
/// cancelled or failed `proposed` comes back as it is, its message prefixed. Expects input and
/// settings checked as runPipelines() does; throws std::invalid_argument for a non-finite recording
/// or a swing sensor the model lacks.
PipelineResult runFusedSmoother(const EstimationInput& input, const PipelineSettings& settings,
                                const PipelineResult& proposed, const RunControl& control = {});

/// `model` with the corrections applied: each named sensor's rotation turned by its rotation
/// vector (R_sensorToLink' = R_sensorToLink Exp(d), the sensor's frame) and its origin moved by
/// the lever-arm change (given in the first model sensor's frame; the pose does not matter, the
/// putter being rigid). The calibrated model the other pipelines can use. Throws
/// std::invalid_argument naming a sensor the model does not have.
model::PutterModel applyMountCorrections(const model::PutterModel& model,
                                         const std::vector<MountCorrection>& corrections);

/// One correction per sensor pooled over several trials' corrections (a session's fused
/// results): the component-wise median of the rotation vectors and of the lever-arm changes
/// over the trials that correct that sensor (an even count averages the middle two), sensors
/// in the order they first appear. Mount errors of a degree or two compose almost additively,
/// and a median keeps a trial whose solve went astray, or whose tape was knocked, from moving
/// the session's model. No trials, no corrections.
std::vector<MountCorrection> pooledMountCorrections(
    const std::vector<std::vector<MountCorrection>>& trials);

// ---------------------------------------------------------------------------------------
// The residuals, in generic math (T is double or ceres::Jet; include <ceres/jet.h> first for
// Jets). Orientation blocks are 4 numbers w, x, y, z (ceres::QuaternionManifold's order);
// vectors are 3 numbers. Public so that the tests can check their Jacobians.
// ---------------------------------------------------------------------------------------

namespace fused {

template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;

/// The quaternion stored at `wxyz`.
template <typename T>
Eigen::Quaternion<T> quaternionAt(const T* wxyz) {
  return Eigen::Quaternion<T>(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

/// The body rate (reference frame, rad/s) that turns q_{k-1} into q_k in `dt_s`.
template <typename T>
Vector3<T> bodyRate(const T* previous, const T* current, double dt_s) {
  return rotationVector<T>(quaternionAt(previous).conjugate() * quaternionAt(current)) / T(dt_s);
}

/// A sensor's mount relative to the reference sensor: the model's rotation R_1s turned by the
/// correction vector d (rad, sensor-s frame).
template <typename T>
Eigen::Quaternion<T> correctedMount(const Eigen::Quaterniond& modelMount, const T* correction) {
  return modelMount.cast<T>() *
         quaternionFromRotationVector<T>(Vector3<T>(correction[0], correction[1], correction[2]));
}

/// Gyroscope of one sensor over one interval. Blocks: q_{k-1} (4), q_k (4), gyro bias (3),
/// mount correction (3), gyro axes rotation (3). Residuals: 3.
struct GyroResidual {
  Eigen::Vector3d measured_rad_s;  ///< the rate over the interval, as measured
  Eigen::Quaterniond modelMount;   ///< R_1s of the model (identity for the reference)
  double dt_s;
  double sigma_rad_s;

  template <typename T>
  bool operator()(const T* previous, const T* current, const T* bias, const T* mount, const T* axes,
                  T* residual) const {
    const Eigen::Quaternion<T> gyroToReference =
        correctedMount(modelMount, mount) *
        quaternionFromRotationVector<T>(Vector3<T>(axes[0], axes[1], axes[2]));
    const Vector3<T> rate = gyroToReference.conjugate() * bodyRate(previous, current, dt_s);
    for (int i = 0; i < 3; ++i) {
      residual[i] = (T(measured_rad_s[i]) - bias[i] - rate[i]) / T(sigma_rad_s);
    }
    return true;
  }
};

/// Accelerometer of the reference sensor at one sample. Blocks: q_k (4), a_k (3), acc bias (3).
/// Residuals: 3.
struct ReferenceForceResidual {
  Eigen::Vector3d measured_m_s2;
  double gravity_m_s2;
  double sigma_m_s2;

  template <typename T>
  bool operator()(const T* orientation, const T* acceleration, const T* bias, T* residual) const {
    const Vector3<T> nav(acceleration[0], acceleration[1], acceleration[2] + T(gravity_m_s2));
    const Vector3<T> force = quaternionAt(orientation).conjugate() * nav;
    for (int i = 0; i < 3; ++i) {
      residual[i] = (T(measured_m_s2[i]) - bias[i] - force[i]) / T(sigma_m_s2);
    }
    return true;
  }
};

/// Accelerometer of another sensor at an interior sample k, the rigid-body specific force at
/// its origin. Blocks: q_{k-1}, q_k, q_{k+1} (4 each), a_k (3), acc bias (3), mount
/// correction (3), accelerometer axes rotation (3), lever-arm change (3). Residuals: 3.
struct MountedForceResidual {
  Eigen::Vector3d measured_m_s2;
  Eigen::Quaterniond modelMount;    ///< R_1s of the model
  Eigen::Vector3d modelLeverArm_m;  ///< r_1s of the model, reference frame
  double gravity_m_s2;
  double dt_s;
  double sigma_m_s2;

  template <typename T>
  bool operator()(const T* previous, const T* current, const T* next, const T* acceleration,
                  const T* bias, const T* mount, const T* axes, const T* leverArmChange,
                  T* residual) const {
    const Vector3<T> before = bodyRate(previous, current, dt_s);
    const Vector3<T> after = bodyRate(current, next, dt_s);
    const Vector3<T> rate = T(0.5) * (before + after);
    const Vector3<T> angularAcceleration = (after - before) / T(dt_s);
    const Vector3<T> lever = modelLeverArm_m.cast<T>() +
                             Vector3<T>(leverArmChange[0], leverArmChange[1], leverArmChange[2]);
    const Vector3<T> nav(acceleration[0], acceleration[1], acceleration[2] + T(gravity_m_s2));
    const Vector3<T> inReference = quaternionAt(current).conjugate() * nav +
                                   angularAcceleration.cross(lever) + rate.cross(rate.cross(lever));
    const Eigen::Quaternion<T> accToReference =
        correctedMount(modelMount, mount) *
        quaternionFromRotationVector<T>(Vector3<T>(axes[0], axes[1], axes[2]));
    const Vector3<T> force = accToReference.conjugate() * inReference;
    for (int i = 0; i < 3; ++i) {
      residual[i] = (T(measured_m_s2[i]) - bias[i] - force[i]) / T(sigma_m_s2);
    }
    return true;
  }
};

/// The trapezoid rule between samples k-1 and k. Blocks: p_{k-1}, v_{k-1}, a_{k-1}, p_k, v_k,
/// a_k (3 each). Residuals: 6 (velocity, then position).
struct KinematicResidual {
  double dt_s;
  double sigmaVelocity_m_s;
  double sigmaPosition_m;

  template <typename T>
  bool operator()(const T* p0, const T* v0, const T* a0, const T* p1, const T* v1, const T* a1,
                  T* residual) const {
    const T half(0.5 * dt_s);
    for (int i = 0; i < 3; ++i) {
      residual[i] = (v1[i] - v0[i] - half * (a0[i] + a1[i])) / T(sigmaVelocity_m_s);
      residual[3 + i] = (p1[i] - p0[i] - half * (v0[i] + v1[i])) / T(sigmaPosition_m);
    }
    return true;
  }
};

/// The reference sensor at rest over one interval of a static window: zero body rate and
/// zero velocity at sample k. Blocks: q_{k-1}, q_k (4 each), v_k (3). Residuals: 6.
struct StillResidual {
  double dt_s;
  double sigmaRate_rad_s;
  double sigmaVelocity_m_s;

  template <typename T>
  bool operator()(const T* previous, const T* current, const T* velocity, T* residual) const {
    const Vector3<T> rate = bodyRate(previous, current, dt_s);
    for (int i = 0; i < 3; ++i) {
      residual[i] = rate[i] / T(sigmaRate_rad_s);
      residual[3 + i] = velocity[i] / T(sigmaVelocity_m_s);
    }
    return true;
  }
};

/// The height band of one swing sample: the height of a sensor (origin p + R (r + e)) above
/// its height at the reference sample, penalised only outside [lower, upper]. Blocks: q_k,
/// p_k, q_ref, p_ref, lever-arm change (4, 3, 4, 3, 3). Residuals: 1.
struct HeightBandResidual {
  Eigen::Vector3d modelLeverArm_m;  ///< zero for the reference sensor
  double lower_m;
  double upper_m;
  double sigma_m;

  template <typename T>
  bool operator()(const T* orientation, const T* position, const T* referenceOrientation,
                  const T* referencePosition, const T* leverArmChange, T* residual) const {
    const Vector3<T> lever = modelLeverArm_m.cast<T>() +
                             Vector3<T>(leverArmChange[0], leverArmChange[1], leverArmChange[2]);
    const T height = position[2] + (quaternionAt(orientation) * lever).z();
    const T start = referencePosition[2] + (quaternionAt(referenceOrientation) * lever).z();
    const T rise = height - start;
    residual[0] = T(0);
    if (rise > T(upper_m)) residual[0] = (rise - T(upper_m)) / T(sigma_m);
    if (rise < T(lower_m)) residual[0] = (rise - T(lower_m)) / T(sigma_m);
    return true;
  }
};

/// A Gaussian prior on a 3-vector block about `mean`. Residuals: 3.
struct VectorPrior {
  Eigen::Vector3d mean;
  double sigma;

  template <typename T>
  bool operator()(const T* value, T* residual) const {
    for (int i = 0; i < 3; ++i) residual[i] = (value[i] - T(mean[i])) / T(sigma);
    return true;
  }
};

/// Holds the heading (rotation about navigation z) of one orientation at that of `held`.
/// Blocks: q (4). Residuals: 1.
struct HeadingPrior {
  Eigen::Quaterniond held;
  double sigma_rad;

  template <typename T>
  bool operator()(const T* orientation, T* residual) const {
    // The navigation-frame rotation from the held orientation to this one, about z.
    const Vector3<T> turn =
        rotationVector<T>(quaternionAt(orientation) * held.conjugate().cast<T>());
    residual[0] = turn.z() / T(sigma_rad);
    return true;
  }
};

}  // namespace fused
}  // namespace puttkin::estimation
