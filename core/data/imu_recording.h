#pragma once
// One IMU's recording in SI units: accelerometer specific force (m/s^2), gyroscope rate
// (rad/s), optional orientation, on one time base.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/data/provenance.h"

namespace puttkin {

/// How the sample rate of a recording was established.
enum class RateSource {
  SampleTimeFine,  ///< derived from the sensor's own sample time stamps
  TimeColumn,      ///< derived from a time column in seconds
  FileHeader,      ///< stated by the file (e.g. "// Update Rate: 100.0Hz")
  User,            ///< given by the user (--rate); the file had no usable clock
};
const char* toString(RateSource source);

/// A run of packets missing from the file, detected from the packet counter or the
/// sample time stamps. `beforeSample` is the index (in the filled recording) of the first
/// sample that was missing from the file.
struct PacketGap {
  std::size_t beforeSample = 0;
  std::size_t missingCount = 0;
  std::size_t line = 0;  ///< line of the file where the gap was noticed
};

/// One IMU recording. Rows are samples; every per-sample container has `size()` rows.
/// Missing cells are NaN. Orientation is sensor-to-world (Hamilton, w-x-y-z) when present.
struct ImuRecording {
  std::vector<double> time_s;   ///< sample times, 0 at the first sample, strictly increasing
  Eigen::MatrixX3d acc_m_s2;    ///< specific force; at rest +9.81 along up
  Eigen::MatrixX3d gyro_rad_s;  ///< angular rate in the sensor frame
  std::vector<Eigen::Quaterniond> orientation;  ///< empty unless the file holds one

  bool hasAcc = false;
  bool hasGyro = false;
  bool hasOrientation = false;

  double rate_hz = 0.0;
  RateSource rateSource = RateSource::User;

  /// Sensor clock of each sample (unwrapped), in ticks of `sampleTimeTickRate_hz`;
  /// empty when the file has no such clock. Two IMUs of one recording share it.
  std::vector<std::int64_t> sampleTime_ticks;
  double sampleTimeTickRate_hz = 0.0;

  std::vector<PacketGap> gaps;                  ///< dropped packets, filled by interpolation
  std::vector<bool> interpolated;               ///< true for rows made up to fill a gap
  std::map<std::string, std::string> metadata;  ///< device id, firmware, header lines...
  Provenance provenance;

  std::size_t size() const { return time_s.size(); }
  double duration_s() const { return time_s.empty() ? 0.0 : time_s.back() - time_s.front(); }
  std::size_t interpolatedCount() const;
};

}  // namespace puttkin
