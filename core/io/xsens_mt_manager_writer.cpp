#include <charconv>
#include <cmath>
#include <stdexcept>

#include "core/io/imu_writers.h"

namespace puttkin::io {
namespace {

constexpr double kTickRate_hz = 1e4;

// Fixed 6 decimals with '.', whatever the locale; NaN as MT Manager writes it.
void appendFixed6(std::string& out, double value) {
  if (!std::isfinite(value)) {
    out += "NaN";
    return;
  }
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, 6);
  out.append(buffer, result.ptr);
}

void appendInteger(std::string& out, std::uint64_t value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

}  // namespace

std::string writeXsensMtManager(const ImuRecording& imu, const XsensExportSettings& settings) {
  if (!imu.hasAcc && !imu.hasGyro) {
    throw std::invalid_argument("IMU recording has neither accelerometer nor gyroscope data");
  }
  const bool useTicks =
      imu.sampleTime_ticks.size() == imu.size() && imu.sampleTimeTickRate_hz == kTickRate_hz;
  std::string out =
      "// General information:\n"
      "//  MT Manager version: 2019.2.0\n"
      "//  XDA version: 2019.2.0 build 3853 rev 94535 built on 2019-09-09\n"
      "// Device information:\n"
      "//  DeviceId: " +
      settings.deviceId +
      "\n"
      "//  ProductCode: " +
      settings.productCode +
      "\n"
      "//  Firmware Version: 4.3.5\n"
      "//  Hardware Version: 1.1.0\n"
      "// Device settings:\n"
      "//  Filter Profile: human(46.1)\n"
      "//  Option Flags: Orientation Smoother Disabled, AHS Disabled, ICC Disabled\n"
      "// Coordinate system: ENU\n"
      "PacketCounter\tSampleTimeFine";
  if (imu.hasAcc) out += "\tAcc_X\tAcc_Y\tAcc_Z";
  if (imu.hasGyro) out += "\tGyr_X\tGyr_Y\tGyr_Z";
  if (imu.hasOrientation) out += "\tQuat_q0\tQuat_q1\tQuat_q2\tQuat_q3";
  out += '\n';
  out.reserve(out.size() + imu.size() * 110);

  const auto sampleRows = static_cast<Eigen::Index>(imu.size());
  for (Eigen::Index row = 0; row < sampleRows; ++row) {
    const auto i = static_cast<std::size_t>(row);
    if (i < imu.interpolated.size() && imu.interpolated[i]) continue;
    if (imu.time_s[i] < 0.0) throw std::invalid_argument("IMU sample time before 0");
    // Counting packets by time keeps dropped rows visible as counter jumps.
    const auto packet = static_cast<std::uint64_t>(std::llround(imu.time_s[i] * imu.rate_hz));
    appendInteger(out, (settings.firstPacketCounter + packet) % 65536u);
    out += '\t';
    const std::uint64_t ticks =
        useTicks ? static_cast<std::uint64_t>(imu.sampleTime_ticks[i])
                 : static_cast<std::uint64_t>(std::llround(imu.time_s[i] * kTickRate_hz));
    appendInteger(out, ticks % (std::uint64_t{1} << 32));
    const auto appendTriplet = [&out, row](const Eigen::MatrixX3d& samples) {
      for (int axis = 0; axis < 3; ++axis) {
        out += '\t';
        appendFixed6(out, samples(row, axis));
      }
    };
    if (imu.hasAcc) appendTriplet(imu.acc_m_s2);
    if (imu.hasGyro) appendTriplet(imu.gyro_rad_s);
    if (imu.hasOrientation) {
      const Eigen::Quaterniond& q = imu.orientation[i];
      for (double component : {q.w(), q.x(), q.y(), q.z()}) {
        out += '\t';
        appendFixed6(out, component);
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace puttkin::io
