// The Madgwick IMU filter against optical ground truth: BROAD (Laidig et al. 2021) trials,
// inclination RMSE per trial and beta, compared with the reference numbers computed with the
// published C code (madgwick-reference-vectors/broad_madgwick_reference_errors.json; its
// README gives the settings and the metric). Table: docs/MADGWICK_VALIDATION.md.
//
// HDF5 is read here, in the test, with the libhdf5 C API: core does not depend on it.

#include <hdf5.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/units.h"
#include "core/estimation/madgwick.h"
#include "tests/test_support.h"

namespace puttkin::estimation {
namespace {

/// Closes an HDF5 handle when it goes out of scope.
class Hdf5Handle {
 public:
  Hdf5Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw std::runtime_error("HDF5: cannot open " + what);
  }
  Hdf5Handle(const Hdf5Handle&) = delete;
  Hdf5Handle& operator=(const Hdf5Handle&) = delete;
  ~Hdf5Handle() { close_(id_); }
  hid_t id() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

/// One BROAD trial: the datasets the metric needs, rows as samples.
struct BroadTrial {
  Eigen::MatrixX3d gyro_rad_s;
  Eigen::MatrixX3d acc_m_s2;
  std::vector<Eigen::Quaterniond> optical;  ///< IMU-to-ENU from the markers; NaN when untracked
  std::vector<bool> movement;               ///< the samples the metric uses
  double samplingRate_hz = 0.0;
};

/// Reads an N x columns dataset (or an N vector when columns is 1), checking its shape.
template <typename Element>
std::vector<Element> readDataset(hid_t file, const std::string& name, hsize_t columns,
                                 hid_t memoryType) {
  const Hdf5Handle dataset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose, name);
  const Hdf5Handle space(H5Dget_space(dataset.id()), H5Sclose, name + " dataspace");
  const int rank = H5Sget_simple_extent_ndims(space.id());
  hsize_t dims[2] = {0, 1};
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.id(), dims, nullptr) < 0 ||
      dims[1] != columns) {
    throw std::runtime_error("HDF5: " + name + " does not have " + std::to_string(columns) +
                             " columns");
  }
  std::vector<Element> values(dims[0] * columns);
  if (H5Dread(dataset.id(), memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    throw std::runtime_error("HDF5: cannot read " + name);
  }
  return values;
}

Eigen::MatrixX3d rowsOfThree(const std::vector<double>& rowMajor) {
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
      rowMajor.data(), static_cast<Eigen::Index>(rowMajor.size() / 3), 3);
}

BroadTrial readBroadTrial(const std::string& path) {
  const Hdf5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, path);
  BroadTrial trial;
  trial.gyro_rad_s = rowsOfThree(readDataset<double>(file.id(), "imu_gyr", 3, H5T_NATIVE_DOUBLE));
  trial.acc_m_s2 = rowsOfThree(readDataset<double>(file.id(), "imu_acc", 3, H5T_NATIVE_DOUBLE));
  const std::vector<double> quat = readDataset<double>(file.id(), "opt_quat", 4, H5T_NATIVE_DOUBLE);
  for (std::size_t k = 0; k + 3 < quat.size(); k += 4) {
    trial.optical.emplace_back(quat[k], quat[k + 1], quat[k + 2], quat[k + 3]);  // w first
  }
  {
    // `movement` is an enum (FALSE 0, TRUE 1) on a 1-byte integer, as h5py writes bools:
    // read it in its own type, no conversion.
    const Hdf5Handle dataset(H5Dopen2(file.id(), "movement", H5P_DEFAULT), H5Dclose, "movement");
    const Hdf5Handle type(H5Dget_type(dataset.id()), H5Tclose, "movement type");
    if (H5Tget_size(type.id()) != 1) throw std::runtime_error("HDF5: movement is not 1 byte");
    const std::vector<std::uint8_t> movement =
        readDataset<std::uint8_t>(file.id(), "movement", 1, type.id());
    for (const std::uint8_t flag : movement) trial.movement.push_back(flag != 0);
  }
  const Hdf5Handle rate(H5Aopen(file.id(), "sampling_rate", H5P_DEFAULT), H5Aclose,
                        "sampling_rate");
  if (H5Aread(rate.id(), H5T_NATIVE_DOUBLE, &trial.samplingRate_hz) < 0) {
    throw std::runtime_error("HDF5: cannot read sampling_rate");
  }
  const auto rows = static_cast<std::size_t>(trial.gyro_rad_s.rows());
  if (static_cast<std::size_t>(trial.acc_m_s2.rows()) != rows || trial.optical.size() != rows ||
      trial.movement.size() != rows) {
    throw std::runtime_error("HDF5: datasets of " + path + " differ in length");
  }
  return trial;
}

/// BROAD's inclination RMSE, deg: q_e = q_imu (x) conj(q_opt) in the earth frame, inclination
/// 2 acos(sqrt(w_e^2 + z_e^2)), over the movement samples with a tracked optical quaternion.
double inclinationRmse_deg(const std::vector<Eigen::Quaterniond>& estimate,
                           const BroadTrial& trial) {
  double sumOfSquares = 0.0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < estimate.size(); ++k) {
    if (!trial.movement[k] || !trial.optical[k].coeffs().allFinite()) continue;
    const Eigen::Quaterniond error =
        estimate[k].normalized() * trial.optical[k].normalized().conjugate();
    const double cosine = std::min(1.0, std::sqrt(error.w() * error.w() + error.z() * error.z()));
    const double inclination_rad = 2.0 * std::acos(cosine);
    sumOfSquares += inclination_rad * inclination_rad;
    ++count;
  }
  return std::sqrt(sumOfSquares / static_cast<double>(count)) * kRadToDeg;
}

/// The reference's settings (README): x-io update (LatestSample), native rate, initial tilt
/// from the mean of the first 100 accelerometer samples. The reference took the shortest arc
/// there, we take yaw 0: the two differ by a heading, to which the filter and the
/// inclination metric are both blind.
double ourInclinationRmse_deg(const BroadTrial& trial, double beta_rad_s,
                              GyroIntegration integration) {
  MadgwickParams<double> params;
  params.beta_rad_s = beta_rad_s;
  params.samplePeriod_s = 1.0 / trial.samplingRate_hz;
  params.gyroIntegration = integration;
  MadgwickImuFilter<double> filter(params);
  filter.setState({tiltFromStaticWindow(trial.acc_m_s2, 0, 100), std::nullopt});
  return inclinationRmse_deg(filter.updateBatch(trial.gyro_rad_s, trial.acc_m_s2), trial);
}

TEST(MadgwickBroad, InclinationErrorsReproduceTheReferenceImplementationPerTrialAndBeta) {
  const auto referencePath =
      test::externalData("madgwick-reference-vectors/broad_madgwick_reference_errors.json");
  PUTTKIN_REQUIRE_EXTERNAL(referencePath);
  const nlohmann::json reference = nlohmann::json::parse(
      std::ifstream(referencePath))["madgwick_6d_imu_inclination_rmse_deg"]["values"];
  std::size_t compared = 0;
  double worstDifference_deg = 0.0;
  std::cout
      << "trial | beta | ours (latest sample) | reference | difference | ours (interval mean)\n";
  for (const auto& [trialName, perBeta] : reference.items()) {
    const auto trialPath = test::externalData("broad/" + trialName + ".hdf5");
    if (!std::filesystem::exists(trialPath)) continue;
    const BroadTrial trial = readBroadTrial(trialPath.string());
    for (const auto& [betaText, referenceRmse] : perBeta.items()) {
      const double beta_rad_s = std::stod(betaText);
      const double ours_deg =
          ourInclinationRmse_deg(trial, beta_rad_s, GyroIntegration::LatestSample);
      const double intervalMean_deg =
          ourInclinationRmse_deg(trial, beta_rad_s, GyroIntegration::IntervalMean);
      const double difference_deg = ours_deg - referenceRmse.get<double>();
      std::cout << std::fixed << std::setprecision(4) << trialName << " | " << betaText << " | "
                << ours_deg << " | " << referenceRmse.get<double>() << " | " << difference_deg
                << " | " << intervalMean_deg << "\n";
      EXPECT_NEAR(ours_deg, referenceRmse.get<double>(), 0.01) << trialName << " beta " << betaText;
      worstDifference_deg = std::max(worstDifference_deg, std::abs(difference_deg));
      ++compared;
    }
  }
  if (compared == 0) GTEST_SKIP() << "no BROAD trial file present";
  std::cout << "max |ours - reference| over " << compared << " cases: " << worstDifference_deg
            << " deg\n";
}

}  // namespace
}  // namespace puttkin::estimation
