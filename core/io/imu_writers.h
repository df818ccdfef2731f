#pragma once
// Writers of IMU recordings in the formats users bring (the simulator writes sessions with
// them). They return the file's text; write it with writeFileAtomically.

#include <cstdint>
#include <string>

#include "core/data/imu_recording.h"

namespace puttkin::io {

struct XsensExportSettings {
  std::string deviceId = "00B40000";
  std::string productCode = "MTW2-3A7G6";
  std::uint32_t firstPacketCounter = 0;  ///< wraps at 2^16 like the sensor's
};

/// An Xsens MT Manager 2019.2-style text export: the `//` header (no rate line, as MT
/// Manager 2019+ writes it), then tab-separated PacketCounter, SampleTimeFine (10 kHz
/// ticks, wrapping at 2^32), Acc_X..Z (m/s^2), Gyr_X..Z (rad/s) and Quat_q0..q3 when the
/// recording has an orientation; 6 decimals as MT Manager writes. SampleTimeFine comes from
/// `sampleTime_ticks` when the recording has it at 10 kHz, else from `time_s`. Rows marked
/// `interpolated` are left out, as packets the station never received.
/// Throws std::invalid_argument when the recording has no accelerometer and no gyroscope or
/// a time before 0.
std::string writeXsensMtManager(const ImuRecording& imu, const XsensExportSettings& settings = {});

}  // namespace puttkin::io
