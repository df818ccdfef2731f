#pragma once
// Readers of IMU recordings. Each takes the whole file content (so tests and fuzzers need no
// files) plus the name to use in messages. All throw ReadError (file, line, reason) on input
// they cannot read, and return warnings in the recording's provenance otherwise.

#include <optional>
#include <string>
#include <string_view>

#include "core/data/imu_recording.h"

namespace puttkin::io {

struct ImuReadOptions {
  /// Sample rate to use when the file has no clock of its own (no SampleTimeFine, no rate
  /// line, no time column). Without it such a file is an error, never a silent default.
  std::optional<double> rate_hz;
  /// Fill dropped packets by linear interpolation (with a warning). When false, a file
  /// with dropped packets is an error.
  bool fillDroppedPackets = true;
};

/// Xsens MT Manager text export, 4.x ("// Update Rate" header) and 2019.2+ headers; tab,
/// comma, semicolon or space delimited; columns by name.
ImuRecording readXsensMtManager(std::string_view content, const std::string& source,
                                const ImuReadOptions& options = {});

/// Xsens/Movella DOT CSV export ("sep=," line, "Key:,value" lines, SampleTimeFine in us,
/// gyroscope in deg/s).
ImuRecording readXsensDot(std::string_view content, const std::string& source,
                          const ImuReadOptions& options = {});

/// Plain numeric table: either N x 7 numbers (time s, acc xyz m/s^2, gyro xyz rad/s) or a
/// CSV whose header names the columns, with units honoured ("gyr_x[deg/s]").
ImuRecording readNumericImuTable(std::string_view content, const std::string& source,
                                 const ImuReadOptions& options = {});

}  // namespace puttkin::io
