#include "core/io/imu_timebase.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <utility>

#include "core/io/read_error.h"

namespace puttkin::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMaxCounterValue = 4294967295.0;  // counters are unsigned 32-bit at most
constexpr double kRateTolerance = 0.01;            // rates within 1 % agree
constexpr double kRotationTolerance = 0.05;        // unit-norm / orthonormality slack

/// Locale-independent short text of a number for messages ("100", "0.0125", "1e+308").
std::string formatNumber(double value) {
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 6);
  return std::string(buffer, result.ptr);
}

bool ratesDisagree(double a, double b) {
  return std::abs(a - b) > kRateTolerance * std::max(std::abs(a), std::abs(b));
}

void requirePlausibleRate(double rate_hz, const std::string& source, const std::string& file) {
  if (!(rate_hz >= kMinRate_hz && rate_hz <= kMaxRate_hz)) {
    throw ReadError::atLine(file, 0,
                            "sample rate " + formatNumber(rate_hz) + " Hz (" + source +
                                ") is not plausible (expected 0.001 Hz to 1 MHz)");
  }
}

/// A user-given rate is only for files without a clock; say so when it is overridden.
void warnIfGivenRateUnused(ImuRecording& recording, const ImuReadOptions& options) {
  if (!options.rate_hz || recording.rateSource == RateSource::User) return;
  if (ratesDisagree(*options.rate_hz, recording.rate_hz)) {
    recording.provenance.warn("the given rate " + formatNumber(*options.rate_hz) +
                              " Hz is not used: the file's " + toString(recording.rateSource) +
                              " gives " + formatNumber(recording.rate_hz) + " Hz");
  }
}

double median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

Eigen::Quaterniond nanQuaternion() {
  return Eigen::Quaterniond(kNaN, kNaN, kNaN, kNaN);
}

Eigen::Quaterniond interpolateOrientation(const Eigen::Quaterniond& before,
                                          const Eigen::Quaterniond& after, double fraction) {
  if (!before.coeffs().allFinite() || !after.coeffs().allFinite()) return nanQuaternion();
  return before.slerp(fraction, after).normalized();
}

/// Time of each row read, before gap filling: from the sample ticks when there are any,
/// else from the packet counter (so rows after a gap keep their place), else row / rate.
std::vector<double> timesOfRowsRead(const std::vector<std::int64_t>& ticks, double tickRate_hz,
                                    const std::vector<std::int64_t>& packets, double rate_hz,
                                    std::size_t rowCount) {
  std::vector<double> time_s(rowCount);
  for (std::size_t i = 0; i < rowCount; ++i) {
    if (!ticks.empty()) {
      time_s[i] = static_cast<double>(ticks[i] - ticks[0]) / tickRate_hz;
    } else if (!packets.empty()) {
      time_s[i] = static_cast<double>(packets[i] - packets[0]) / rate_hz;
    } else {
      time_s[i] = static_cast<double>(i) / rate_hz;
    }
  }
  return time_s;
}

void warnIfClocksDisagree(const std::vector<std::int64_t>& ticks,
                          const std::vector<std::int64_t>& packets, double tickStep,
                          const std::vector<std::size_t>& lines, Provenance& provenance) {
  std::size_t disagreements = 0;
  std::size_t firstLine = 0;
  for (std::size_t i = 1; i < ticks.size(); ++i) {
    const double expected = static_cast<double>(packets[i] - packets[i - 1]) * tickStep;
    const double actual = static_cast<double>(ticks[i] - ticks[i - 1]);
    if (std::abs(actual - expected) > 0.5 * tickStep) {
      if (disagreements++ == 0) firstLine = lines[i];
    }
  }
  if (disagreements == 0) return;
  provenance.warn("SampleTimeFine and PacketCounter disagree on " + std::to_string(disagreements) +
                      " of " + std::to_string(ticks.size() - 1) + " steps (first at line " +
                      std::to_string(firstLine) + "): time follows SampleTimeFine",
                  firstLine);
}

void reportGaps(const std::vector<PacketGap>& gaps, Provenance& provenance) {
  std::size_t missing = 0;
  for (const PacketGap& gap : gaps) missing += gap.missingCount;
  provenance.warn(std::to_string(missing) + " dropped packets in " + std::to_string(gaps.size()) +
                      " gaps (first: " + std::to_string(gaps.front().missingCount) +
                      " before line " + std::to_string(gaps.front().line) +
                      "), filled by linear interpolation and marked as interpolated",
                  gaps.front().line);
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Time base
// ---------------------------------------------------------------------------------------

std::vector<std::int64_t> unwrapCounter(const std::vector<std::uint32_t>& raw, unsigned bits,
                                        std::string_view counterName,
                                        const std::vector<std::size_t>& lines,
                                        const std::string& file) {
  const std::uint64_t range = std::uint64_t{1} << bits;
  const std::uint64_t mask = range - 1;
  std::vector<std::int64_t> unwrapped;
  unwrapped.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (i == 0) {
      unwrapped.push_back(raw[0]);
      continue;
    }
    // Unsigned arithmetic wraps by definition; the mask makes it modulo 2^bits.
    const std::uint64_t step = (std::uint64_t{raw[i]} - raw[i - 1]) & mask;
    if (step == 0 || step >= range / 2) {
      const std::string what = step == 0 ? " repeats (" + std::to_string(raw[i]) + " twice)"
                                         : " goes back (from " + std::to_string(raw[i - 1]) +
                                               " to " + std::to_string(raw[i]) + ")";
      throw ReadError::atLine(file, lines[i],
                              std::string(counterName) + what + ": time must increase");
    }
    // Steps are below 2^31, so even 2^32 rows cannot overflow the 63-bit sum.
    unwrapped.push_back(unwrapped.back() + static_cast<std::int64_t>(step));
  }
  return unwrapped;
}

double sampleTickStep(const std::vector<std::int64_t>& ticks,
                      const std::vector<std::int64_t>& packets) {
  if (ticks.size() < 2) return 0.0;
  std::vector<double> steps(ticks.size() - 1);
  for (std::size_t i = 1; i < ticks.size(); ++i) {
    const double packetStep =
        packets.empty() ? 1.0 : static_cast<double>(packets[i] - packets[i - 1]);
    steps[i - 1] = static_cast<double>(ticks[i] - ticks[i - 1]) / packetStep;
  }
  const double typical = median(steps);
  double sum = 0.0;
  std::size_t count = 0;
  for (double step : steps) {
    if (std::abs(step - typical) <= 0.05 * typical) {
      sum += step;
      ++count;
    }
  }
  return sum / static_cast<double>(count);  // count >= 1: the median itself is in range
}

std::vector<PacketGap> findCounterGaps(const std::vector<std::int64_t>& packets,
                                       const std::vector<std::size_t>& lines) {
  std::vector<PacketGap> gaps;
  std::size_t filledBefore = 0;
  for (std::size_t i = 1; i < packets.size(); ++i) {
    const auto step = static_cast<std::size_t>(packets[i] - packets[i - 1]);
    if (step <= 1) continue;
    gaps.push_back({i + filledBefore, step - 1, lines[i]});
    filledBefore += step - 1;
  }
  return gaps;
}

std::vector<PacketGap> findTickGaps(const std::vector<std::int64_t>& ticks, double tickStep,
                                    const std::vector<std::size_t>& lines,
                                    const std::string& file) {
  std::vector<PacketGap> gaps;
  std::size_t filledBefore = 0;
  for (std::size_t i = 1; i < ticks.size(); ++i) {
    const double samples = static_cast<double>(ticks[i] - ticks[i - 1]) / tickStep;
    if (samples < 1.5) continue;
    if (samples > static_cast<double>(kMaxPacketsPerGap) + 1.0) {
      throw ReadError::atLine(file, lines[i],
                              "SampleTimeFine jumps by " + formatNumber(samples) +
                                  " sample intervals before this line: too many missing "
                                  "samples to fill (limit " +
                                  std::to_string(kMaxPacketsPerGap) + ")");
    }
    const auto missing = static_cast<std::size_t>(std::llround(samples)) - 1;
    gaps.push_back({i + filledBefore, missing, lines[i]});
    filledBefore += missing;
  }
  return gaps;
}

void checkGapLimits(const std::vector<PacketGap>& gaps, double rate_hz, std::size_t rowsRead,
                    const std::string& file) {
  const std::size_t budget = std::max(kMaxFilledPackets, rowsRead);
  std::size_t total = 0;
  for (const PacketGap& gap : gaps) {
    const double seconds = static_cast<double>(gap.missingCount) / rate_hz;
    if (gap.missingCount > kMaxPacketsPerGap || seconds > kMaxGap_s) {
      throw ReadError::atLine(
          file, gap.line,
          std::to_string(gap.missingCount) + " packets (" + formatNumber(seconds) +
              " s) missing before this line: too many to fill (limits " +
              std::to_string(kMaxPacketsPerGap) + " packets, " + formatNumber(kMaxGap_s) + " s)");
    }
    total += gap.missingCount;
    if (total > budget) {
      throw ReadError::atLine(file, gap.line,
                              "dropped packets up to this line total " + std::to_string(total) +
                                  ", more than can be filled (limit " + std::to_string(budget) +
                                  ")");
    }
  }
}

void fillGaps(ImuRecording& recording, std::vector<std::size_t>& lines,
              const std::vector<PacketGap>& gaps) {
  recording.gaps = gaps;
  if (gaps.empty()) return;
  std::size_t added = 0;
  for (const PacketGap& gap : gaps) added += gap.missingCount;
  const std::size_t rowsRead = lines.size();
  const std::size_t total = rowsRead + added;
  const bool hasTicks = !recording.sampleTime_ticks.empty();
  const bool hasOrientation = !recording.orientation.empty();

  std::vector<double> time_s(total);
  std::vector<std::int64_t> ticks(hasTicks ? total : 0);
  Eigen::MatrixX3d acc(static_cast<Eigen::Index>(total), 3);
  Eigen::MatrixX3d gyro(static_cast<Eigen::Index>(total), 3);
  std::vector<Eigen::Quaterniond> orientation(hasOrientation ? total : 0);
  std::vector<bool> interpolated(total, false);
  std::vector<std::size_t> filledLines(total);

  const ImuRecording& in = recording;
  std::size_t out = 0;
  auto copyRow = [&](std::size_t row) {
    const auto from = static_cast<Eigen::Index>(row);
    const auto to = static_cast<Eigen::Index>(out);
    time_s[out] = in.time_s[row];
    if (hasTicks) ticks[out] = in.sampleTime_ticks[row];
    acc.row(to) = in.acc_m_s2.row(from);
    gyro.row(to) = in.gyro_rad_s.row(from);
    if (hasOrientation) orientation[out] = in.orientation[row];
    interpolated[out] = in.interpolated[row];
    filledLines[out] = lines[row];
    ++out;
  };
  auto interpolateRow = [&](std::size_t before, std::size_t after, double f, std::size_t line) {
    const auto a = static_cast<Eigen::Index>(before);
    const auto b = static_cast<Eigen::Index>(after);
    const auto to = static_cast<Eigen::Index>(out);
    time_s[out] = in.time_s[before] + f * (in.time_s[after] - in.time_s[before]);
    if (hasTicks) {
      const std::int64_t span = in.sampleTime_ticks[after] - in.sampleTime_ticks[before];
      ticks[out] = in.sampleTime_ticks[before] + std::llround(f * static_cast<double>(span));
    }
    acc.row(to) = (1.0 - f) * in.acc_m_s2.row(a) + f * in.acc_m_s2.row(b);
    gyro.row(to) = (1.0 - f) * in.gyro_rad_s.row(a) + f * in.gyro_rad_s.row(b);
    if (hasOrientation) {
      orientation[out] = interpolateOrientation(in.orientation[before], in.orientation[after], f);
    }
    interpolated[out] = true;
    filledLines[out] = line;
    ++out;
  };

  std::size_t nextGap = 0;
  for (std::size_t row = 0; row < rowsRead; ++row) {
    if (row > 0 && nextGap < gaps.size() && gaps[nextGap].beforeSample == out) {
      const PacketGap& gap = gaps[nextGap++];
      const double steps = static_cast<double>(gap.missingCount + 1);
      for (std::size_t k = 1; k <= gap.missingCount; ++k) {
        interpolateRow(row - 1, row, static_cast<double>(k) / steps, gap.line);
      }
    }
    copyRow(row);
  }

  recording.time_s = std::move(time_s);
  recording.sampleTime_ticks = std::move(ticks);
  recording.acc_m_s2 = std::move(acc);
  recording.gyro_rad_s = std::move(gyro);
  recording.orientation = std::move(orientation);
  recording.interpolated = std::move(interpolated);
  lines = std::move(filledLines);
}

void requireIncreasingTime(const std::vector<double>& time_s, const std::vector<std::size_t>& lines,
                           const std::string& file) {
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    if (!std::isfinite(time_s[i])) {
      throw ReadError::atLine(file, lines[i], "time is missing or not finite");
    }
    if (i > 0 && !(time_s[i] > time_s[i - 1])) {
      throw ReadError::atLine(file, lines[i],
                              "time does not increase (" + formatNumber(time_s[i]) + " s after " +
                                  formatNumber(time_s[i - 1]) + " s)");
    }
  }
}

std::optional<double> parseRateText(std::string_view text) {
  text = trimCell(text);
  double rate = 0.0;
  const auto [end, error] =
      std::from_chars(text.data(), text.data() + text.size(), rate, std::chars_format::fixed);
  if (error != std::errc() || !std::isfinite(rate) || rate <= 0.0) return std::nullopt;
  const std::string_view unit = trimCell(text.substr(static_cast<std::size_t>(end - text.data())));
  if (!unit.empty() && unit != "Hz" && unit != "hz" && unit != "HZ") return std::nullopt;
  return rate;
}

void applySensorClock(ImuRecording& recording, std::vector<std::size_t> lines,
                      const SensorClock& clock, const ImuReadOptions& options) {
  const std::string& file = recording.provenance.file;
  const std::vector<std::int64_t> packets =
      clock.packetCounter.empty()
          ? std::vector<std::int64_t>{}
          : unwrapCounter(clock.packetCounter, kPacketCounterBits, "PacketCounter", lines, file);
  const std::vector<std::int64_t> ticks =
      clock.sampleTimeFine.empty()
          ? std::vector<std::int64_t>{}
          : unwrapCounter(clock.sampleTimeFine, kSampleTimeFineBits, "SampleTimeFine", lines, file);

  const double tickStep = sampleTickStep(ticks, packets);
  if (tickStep > 0.0) {
    recording.rate_hz = clock.sampleTimeTickRate_hz / tickStep;
    recording.rateSource = RateSource::SampleTimeFine;
    if (clock.headerRate_hz && ratesDisagree(*clock.headerRate_hz, recording.rate_hz)) {
      recording.provenance.warn("the header's " + clock.headerRateName + " (" +
                                formatNumber(*clock.headerRate_hz) +
                                " Hz) disagrees with SampleTimeFine (" +
                                formatNumber(recording.rate_hz) + " Hz): SampleTimeFine is used");
    }
  } else if (clock.headerRate_hz) {
    recording.rate_hz = *clock.headerRate_hz;
    recording.rateSource = RateSource::FileHeader;
  } else if (options.rate_hz) {
    recording.rate_hz = *options.rate_hz;
    recording.rateSource = RateSource::User;
  } else {
    throw ReadError::atLine(file, 0,
                            "no sample rate in the file (no SampleTimeFine, no " +
                                clock.headerRateName + " line): give the rate (--rate)");
  }
  requirePlausibleRate(recording.rate_hz, toString(recording.rateSource), file);
  warnIfGivenRateUnused(recording, options);

  std::vector<PacketGap> gaps;
  if (!packets.empty()) {
    gaps = findCounterGaps(packets, lines);
    if (tickStep > 0.0) warnIfClocksDisagree(ticks, packets, tickStep, lines, recording.provenance);
  } else if (tickStep > 0.0) {
    gaps = findTickGaps(ticks, tickStep, lines, file);
  } else {
    recording.provenance.warn(
        "no PacketCounter or SampleTimeFine: dropped packets cannot be detected, and time "
        "assumes a constant rate");
  }

  recording.time_s =
      timesOfRowsRead(ticks, clock.sampleTimeTickRate_hz, packets, recording.rate_hz, lines.size());
  recording.sampleTime_ticks = ticks;
  recording.sampleTimeTickRate_hz = ticks.empty() ? 0.0 : clock.sampleTimeTickRate_hz;
  recording.interpolated.assign(lines.size(), false);
  if (!gaps.empty()) {
    checkGapLimits(gaps, recording.rate_hz, lines.size(), file);
    if (!options.fillDroppedPackets) {
      throw ReadError::atLine(file, gaps.front().line,
                              std::to_string(gaps.front().missingCount) +
                                  " packets dropped before this line, and filling dropped "
                                  "packets is off");
    }
    fillGaps(recording, lines, gaps);
    reportGaps(gaps, recording.provenance);
  }
  // Guards the promise of strictly increasing time against rounding in absurd clocks.
  requireIncreasingTime(recording.time_s, lines, file);
}

void applyTimeColumn(ImuRecording& recording, const std::vector<double>& time_s,
                     const std::vector<std::size_t>& lines, const ImuReadOptions& options) {
  const std::string& file = recording.provenance.file;
  const std::size_t rowCount = lines.size();
  recording.sampleTime_ticks.clear();
  recording.sampleTimeTickRate_hz = 0.0;
  recording.gaps.clear();
  recording.interpolated.assign(rowCount, false);

  if (time_s.size() < 2) {
    if (!options.rate_hz) {
      throw ReadError::atLine(file, time_s.empty() ? 0 : lines[0],
                              time_s.empty() ? "no time column (time, t or time_s) and no rate "
                                               "given: give the rate (--rate)"
                                             : "a single sample gives no rate from the time "
                                               "column: give the rate (--rate)");
    }
    recording.rate_hz = *options.rate_hz;
    recording.rateSource = RateSource::User;
    requirePlausibleRate(recording.rate_hz, toString(recording.rateSource), file);
    recording.time_s.resize(rowCount);
    for (std::size_t i = 0; i < rowCount; ++i) {
      recording.time_s[i] = static_cast<double>(i) / recording.rate_hz;
    }
    return;
  }

  requireIncreasingTime(time_s, lines, file);
  recording.time_s.resize(rowCount);
  for (std::size_t i = 0; i < rowCount; ++i) recording.time_s[i] = time_s[i] - time_s[0];
  requireIncreasingTime(recording.time_s, lines, file);  // 0-based values may round together

  std::vector<double> steps(rowCount - 1);
  for (std::size_t i = 1; i < rowCount; ++i) steps[i - 1] = time_s[i] - time_s[i - 1];
  const double typicalStep = median(steps);
  recording.rate_hz = 1.0 / typicalStep;
  recording.rateSource = RateSource::TimeColumn;
  requirePlausibleRate(recording.rate_hz, toString(recording.rateSource), file);
  warnIfGivenRateUnused(recording, options);

  std::size_t longSteps = 0;
  std::size_t longest = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (steps[i] > 1.5 * typicalStep) ++longSteps;
    if (steps[i] > steps[longest]) longest = i;
  }
  if (longSteps > 0) {
    const std::size_t line = lines[longest + 1];
    recording.provenance.warn(std::to_string(longSteps) +
                                  " sample intervals are longer than 1.5 times the median (" +
                                  formatNumber(typicalStep * 1e3) + " ms); the longest is " +
                                  formatNumber(steps[longest] * 1e3) + " ms, before line " +
                                  std::to_string(line) + ": times are kept as in the file",
                              line);
  }
}

// ---------------------------------------------------------------------------------------
// Column table
// ---------------------------------------------------------------------------------------

namespace {

struct ColumnGroup {
  ImuColumn first;
  std::size_t size;
};
constexpr ColumnGroup kColumnGroups[] = {
    {ImuColumn::AccX, 3},  {ImuColumn::GyrX, 3}, {ImuColumn::QuatW, 4},
    {ImuColumn::Mat11, 9}, {ImuColumn::Roll, 3},
};

bool inGroup(ImuColumn column, ImuColumn first, std::size_t size) {
  return columnIndex(column) >= columnIndex(first) &&
         columnIndex(column) < columnIndex(first) + size;
}

bool isCounter(ImuColumn column) {
  return column == ImuColumn::PacketCounter || column == ImuColumn::SampleTimeFine;
}

/// Acc, gyro and orientation: the columns whose missing cells are worth a warning.
bool isDataColumn(ImuColumn column) {
  return columnIndex(column) >= columnIndex(ImuColumn::AccX);
}

struct Plausibility {
  double maxAbs;
  const char* unit;
};
/// Bounds well beyond any real sensor, so that 1e308 cannot pass as a measurement.
Plausibility plausibilityOf(ImuColumn column) {
  if (column == ImuColumn::Time) return {1e12, "s"};
  if (inGroup(column, ImuColumn::AccX, 3)) return {1e4, "m/s^2"};
  if (inGroup(column, ImuColumn::GyrX, 3)) return {1e3, "rad/s"};
  if (inGroup(column, ImuColumn::Roll, 3)) return {1e3, "deg"};
  return {1.5, ""};  // quaternion and rotation-matrix elements
}

/// A mapped column as the row loop needs it.
struct UsedColumn {
  std::size_t column;
  std::size_t field;
  double toSi;
  bool counter;
  bool data;
  Plausibility plausibility;
};

Eigen::MatrixX3d takeTriplet(const ImuTableRows& rows, ImuColumn first, std::size_t rowCount) {
  Eigen::MatrixX3d values =
      Eigen::MatrixX3d::Constant(static_cast<Eigen::Index>(rowCount), 3, kNaN);
  if (rows.values[columnIndex(first)].empty()) return values;
  for (Eigen::Index axis = 0; axis < 3; ++axis) {
    const auto& column = rows.values[columnIndex(first) + static_cast<std::size_t>(axis)];
    for (std::size_t i = 0; i < rowCount; ++i)
      values(static_cast<Eigen::Index>(i), axis) = column[i];
  }
  return values;
}

std::string groupNames(const ImuTableHeader& header, ImuColumn first, std::size_t size) {
  std::string names;
  for (std::size_t k = 0; k < size; ++k) {
    names += (k == 0 ? "" : ", ") + header.names[columnIndex(first) + k];
  }
  return names;
}

std::vector<Eigen::Quaterniond> orientationFromQuaternions(const ImuTableHeader& header,
                                                           const ImuTableRows& rows,
                                                           const std::string& file) {
  const std::size_t w = columnIndex(ImuColumn::QuatW);
  std::vector<Eigen::Quaterniond> orientation(rows.lines.size());
  for (std::size_t i = 0; i < rows.lines.size(); ++i) {
    const Eigen::Quaterniond q(rows.values[w][i], rows.values[w + 1][i], rows.values[w + 2][i],
                               rows.values[w + 3][i]);
    if (!q.coeffs().allFinite()) {
      orientation[i] = nanQuaternion();
      continue;
    }
    const double norm = q.norm();
    if (std::abs(norm - 1.0) > kRotationTolerance) {
      throw ReadError::atLine(file, rows.lines[i],
                              "quaternion (" + groupNames(header, ImuColumn::QuatW, 4) +
                                  ") has norm " + formatNumber(norm) + ", not 1");
    }
    orientation[i] = q.normalized();
  }
  return orientation;
}

std::vector<Eigen::Quaterniond> orientationFromMatrices(const ImuTableHeader& header,
                                                        const ImuTableRows& rows,
                                                        const std::string& file) {
  const std::size_t first = columnIndex(ImuColumn::Mat11);
  std::vector<Eigen::Quaterniond> orientation(rows.lines.size());
  for (std::size_t i = 0; i < rows.lines.size(); ++i) {
    Eigen::Matrix3d rotation;
    for (std::size_t k = 0; k < 9; ++k) {
      rotation(static_cast<Eigen::Index>(k / 3), static_cast<Eigen::Index>(k % 3)) =
          rows.values[first + k][i];
    }
    if (!rotation.allFinite()) {
      orientation[i] = nanQuaternion();
      continue;
    }
    const double error =
        (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (error > kRotationTolerance || rotation.determinant() < 0.0) {
      throw ReadError::atLine(file, rows.lines[i],
                              "rotation matrix (" + header.names[first] + " .. " +
                                  header.names[first + 8] + ") is not a rotation");
    }
    orientation[i] = quaternionFromRotationMatrix(rotation);
  }
  return orientation;
}

std::vector<Eigen::Quaterniond> orientationFromEulerAngles(const ImuTableRows& rows) {
  const std::size_t roll = columnIndex(ImuColumn::Roll);
  std::vector<Eigen::Quaterniond> orientation(rows.lines.size());
  for (std::size_t i = 0; i < rows.lines.size(); ++i) {
    const double r = rows.values[roll][i];
    const double p = rows.values[roll + 1][i];
    const double y = rows.values[roll + 2][i];
    orientation[i] = std::isfinite(r) && std::isfinite(p) && std::isfinite(y)
                         ? quaternionFromXsensEuler(r, p, y)
                         : nanQuaternion();
  }
  return orientation;
}

}  // namespace

void assignColumn(ImuTableHeader& header, ImuColumn column, std::size_t fieldIndex,
                  std::string_view name, const std::string& file) {
  std::optional<std::size_t>& slot = header.field[columnIndex(column)];
  std::string& slotName = header.names[columnIndex(column)];
  if (slot) {
    const std::string where =
        "(columns " + std::to_string(*slot + 1) + " and " + std::to_string(fieldIndex + 1) + ")";
    throw ReadError::atLine(file, header.line,
                            slotName == name ? "column " + slotName + " appears twice " + where
                                             : "columns " + slotName + " and " + std::string(name) +
                                                   " hold the same quantity " + where);
  }
  slot = fieldIndex;
  slotName = std::string(name);
}

void requireCompleteGroups(const ImuTableHeader& header, const std::string& file) {
  for (const ColumnGroup& group : kColumnGroups) {
    const std::size_t first = columnIndex(group.first);
    std::size_t present = 0;
    for (std::size_t k = 0; k < group.size; ++k) present += header.field[first + k] ? 1 : 0;
    if (present == 0 || present == group.size) continue;
    for (std::size_t k = 0; k < group.size; ++k) {
      if (!header.field[first + k]) {
        throw ReadError::atLine(file, header.line,
                                "column " + header.names[first + k] + " missing");
      }
    }
  }
}

std::size_t headerFieldCount(const std::vector<std::string_view>& fields) {
  std::size_t count = fields.size();
  while (count > 0 && trimCell(fields[count - 1]).empty()) --count;
  return count;
}

std::vector<std::string_view> splitRow(std::string_view text, const ImuTableHeader& header) {
  return header.collapseWhitespace ? splitWhitespace(text) : splitFields(text, header.delimiter);
}

bool isBlankLine(std::string_view text) {
  return text.find_first_not_of(" \t") == std::string_view::npos;
}

bool endsWithLineTerminator(std::string_view content) {
  return !content.empty() && (content.back() == '\n' || content.back() == '\r');
}

ImuTableRows parseTableRows(const std::vector<TextLine>& lines, std::size_t firstRow,
                            const ImuTableHeader& header, bool lastLineTerminated,
                            Provenance& provenance) {
  const std::string& file = provenance.file;
  std::vector<UsedColumn> used;
  ImuTableRows rows;
  const std::size_t capacity = lines.size() > firstRow ? lines.size() - firstRow : 0;
  for (std::size_t c = 0; c < kImuColumnCount; ++c) {
    if (!header.field[c]) continue;
    const auto column = static_cast<ImuColumn>(c);
    used.push_back({c, *header.field[c], header.toSi[c], isCounter(column), isDataColumn(column),
                    plausibilityOf(column)});
    rows.values[c].reserve(capacity);
  }
  rows.lines.reserve(capacity);

  std::size_t missingCells = 0;
  std::size_t firstMissingLine = 0;
  std::size_t firstMissingColumn = 0;
  for (std::size_t i = firstRow; i < lines.size(); ++i) {
    const TextLine& line = lines[i];
    if (isBlankLine(line.text)) continue;
    const std::vector<std::string_view> fields = splitRow(line.text, header);
    std::size_t count = fields.size();
    while (count > header.fieldCount && trimCell(fields[count - 1]).empty()) --count;
    if (count != header.fieldCount) {
      const bool cutOff = count < header.fieldCount && i + 1 == lines.size() && !lastLineTerminated;
      if (cutOff) {
        provenance.warn("the last line is cut off (" + std::to_string(count) + " of " +
                            std::to_string(header.fieldCount) + " fields): dropped",
                        line.number);
        break;
      }
      throw ReadError::atLine(file, line.number,
                              std::to_string(count) + " fields where the table has " +
                                  std::to_string(header.fieldCount));
    }
    for (const UsedColumn& column : used) {
      const std::string_view cellText = fields[column.field];
      const Cell cell = parseCell(cellText);
      const std::string& name = header.names[column.column];
      double value = kNaN;
      if (cell.kind == CellKind::Invalid) {
        throw ReadError::atLine(
            file, line.number,
            quoteCell(trimCell(cellText)) + " is not a number (column " + name + ")");
      }
      if (cell.kind == CellKind::Missing) {
        if (column.data && missingCells++ == 0) {
          firstMissingLine = line.number;
          firstMissingColumn = column.column;
        }
      } else if (column.counter) {
        if (!(cell.value >= 0.0 && cell.value <= kMaxCounterValue &&
              cell.value == std::floor(cell.value))) {
          throw ReadError::atLine(file, line.number,
                                  quoteCell(trimCell(cellText)) + " is not a valid " + name +
                                      " (an integer 0..4294967295)");
        }
        value = cell.value;
      } else {
        value = cell.value * column.toSi;
        if (!(std::abs(value) <= column.plausibility.maxAbs)) {
          throw ReadError::atLine(
              file, line.number,
              name + " value " + quoteCell(trimCell(cellText)) + " is implausible: more than " +
                  formatNumber(column.plausibility.maxAbs) + " " + column.plausibility.unit);
        }
      }
      rows.values[column.column].push_back(value);
    }
    rows.lines.push_back(line.number);
  }
  if (rows.lines.empty()) throw ReadError::atLine(file, header.line, "no data rows");
  if (missingCells > 0) {
    provenance.warn(std::to_string(missingCells) + " empty or NaN cells (first at line " +
                        std::to_string(firstMissingLine) + ", column " +
                        header.names[firstMissingColumn] + "): kept as NaN",
                    firstMissingLine);
  }
  return rows;
}

void assembleImuData(const ImuTableHeader& header, const ImuTableRows& rows, bool freeAccPresent,
                     ImuRecording& recording) {
  const std::string& file = recording.provenance.file;
  const std::size_t rowCount = rows.lines.size();
  recording.hasAcc = header.has(ImuColumn::AccX);
  recording.hasGyro = header.has(ImuColumn::GyrX);
  recording.acc_m_s2 = takeTriplet(rows, ImuColumn::AccX, rowCount);
  recording.gyro_rad_s = takeTriplet(rows, ImuColumn::GyrX, rowCount);
  if (header.has(ImuColumn::QuatW)) {
    recording.orientation = orientationFromQuaternions(header, rows, file);
  } else if (header.has(ImuColumn::Mat11)) {
    recording.orientation = orientationFromMatrices(header, rows, file);
  } else if (header.has(ImuColumn::Roll)) {
    recording.orientation = orientationFromEulerAngles(rows);
  } else {
    recording.orientation.clear();
  }
  recording.hasOrientation = !recording.orientation.empty();

  if (!recording.hasAcc && !recording.hasGyro && !recording.hasOrientation) {
    throw ReadError::atLine(file, header.line,
                            "no IMU data columns (accelerometer, gyroscope or orientation) "
                            "in the header");
  }
  if (!recording.hasAcc) {
    recording.provenance.warn(
        "no accelerometer columns (" + groupNames(header, ImuColumn::AccX, 3) +
            "): acceleration is NaN" +
            (freeAccPresent ? " (FreeAcc_* has gravity removed and is in the global frame, "
                              "so it is not accelerometer data)"
                            : ""),
        header.line);
  }
  if (!recording.hasGyro) {
    recording.provenance.warn("no gyroscope columns (" + groupNames(header, ImuColumn::GyrX, 3) +
                                  "): angular rate is NaN",
                              header.line);
  }
}

Eigen::Quaterniond quaternionFromRotationMatrix(const Eigen::Matrix3d& rotation) {
  return Eigen::Quaterniond(rotation).normalized();
}

Eigen::Quaterniond quaternionFromXsensEuler(double roll_deg, double pitch_deg, double yaw_deg) {
  return (Eigen::AngleAxisd(yaw_deg * kDegToRad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_deg * kDegToRad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_deg * kDegToRad, Eigen::Vector3d::UnitX()))
      .normalized();
}

// ---------------------------------------------------------------------------------------
// Xsens tables
// ---------------------------------------------------------------------------------------

namespace {

/// One spelling of a column group in Xsens exports. Where two spellings exist (MT Manager
/// and DOT), the first one is the name used in messages about an absent group.
struct XsensSpelling {
  ImuColumn first;
  std::size_t size;
  std::array<std::string_view, 9> names;
};
constexpr XsensSpelling kXsensSpellings[] = {
    {ImuColumn::PacketCounter, 1, {"PacketCounter"}},
    {ImuColumn::SampleTimeFine, 1, {"SampleTimeFine"}},
    {ImuColumn::AccX, 3, {"Acc_X", "Acc_Y", "Acc_Z"}},
    {ImuColumn::GyrX, 3, {"Gyr_X", "Gyr_Y", "Gyr_Z"}},
    {ImuColumn::QuatW, 4, {"Quat_q0", "Quat_q1", "Quat_q2", "Quat_q3"}},
    {ImuColumn::QuatW, 4, {"Quat_W", "Quat_X", "Quat_Y", "Quat_Z"}},
    {ImuColumn::Mat11,
     9,
     {"Mat[1][1]", "Mat[1][2]", "Mat[1][3]", "Mat[2][1]", "Mat[2][2]", "Mat[2][3]", "Mat[3][1]",
      "Mat[3][2]", "Mat[3][3]"}},
    {ImuColumn::Roll, 3, {"Roll", "Pitch", "Yaw"}},
    {ImuColumn::Roll, 3, {"Euler_X", "Euler_Y", "Euler_Z"}},
};

ImuColumn offset(ImuColumn first, std::size_t k) {
  return static_cast<ImuColumn>(columnIndex(first) + k);
}

ImuTableHeader mapXsensHeader(const TextLine& line, char delimiter, const XsensFlavor& flavor,
                              const std::string& file, bool& freeAccPresent) {
  ImuTableHeader header;
  header.line = line.number;
  header.delimiter = delimiter;
  const std::vector<std::string_view> fields = splitFields(line.text, delimiter);
  header.fieldCount = headerFieldCount(fields);

  // Which spelling each mapped column used, so that an absent sibling is named alike.
  std::array<const XsensSpelling*, kImuColumnCount> spelledBy{};
  for (std::size_t j = 0; j < header.fieldCount; ++j) {
    const std::string_view name = trimCell(fields[j]);
    if (name.substr(0, 8) == "FreeAcc_") freeAccPresent = true;
    for (const XsensSpelling& spelling : kXsensSpellings) {
      for (std::size_t k = 0; k < spelling.size; ++k) {
        if (spelling.names[k] != name) continue;
        assignColumn(header, offset(spelling.first, k), j, name, file);
        spelledBy[columnIndex(spelling.first)] = &spelling;
      }
    }
  }
  for (const XsensSpelling& spelling : kXsensSpellings) {
    const XsensSpelling* used = spelledBy[columnIndex(spelling.first)];
    if (used != nullptr && used != &spelling) continue;
    for (std::size_t k = 0; k < spelling.size; ++k) {
      std::string& name = header.names[columnIndex(spelling.first) + k];
      if (name.empty()) name = std::string(spelling.names[k]);
    }
  }
  for (std::size_t k = 0; k < 3; ++k) {
    header.toSi[columnIndex(ImuColumn::GyrX) + k] = flavor.gyroToRad_s;
  }
  requireCompleteGroups(header, file);
  return header;
}

/// A clock column, if every row has it. Real exports leave SampleTimeFine empty on every
/// row, which just means "no such clock"; a column empty on some rows only is not trusted.
std::vector<std::uint32_t> takeClockColumn(const ImuTableHeader& header, const ImuTableRows& rows,
                                           ImuColumn column, Provenance& provenance) {
  if (!header.has(column)) return {};
  const std::vector<double>& values = rows.values[columnIndex(column)];
  std::size_t missing = 0;
  std::size_t firstMissingLine = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isnan(values[i]) && missing++ == 0) firstMissingLine = rows.lines[i];
  }
  if (missing == values.size()) return {};
  const std::string& name = header.names[columnIndex(column)];
  if (missing > 0) {
    provenance.warn(name + " is empty on " + std::to_string(missing) + " of " +
                        std::to_string(values.size()) + " rows (first at line " +
                        std::to_string(firstMissingLine) + "): not used as a clock",
                    firstMissingLine);
    return {};
  }
  std::vector<std::uint32_t> clock(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    clock[i] = static_cast<std::uint32_t>(values[i]);  // checked: integer in 0..2^32-1
  }
  return clock;
}

}  // namespace

ImuRecording readXsensTable(const std::vector<TextLine>& lines, std::size_t headerIndex,
                            char delimiter, bool lastLineTerminated, const XsensFlavor& flavor,
                            ImuRecording recording, std::optional<double> headerRate_hz,
                            const ImuReadOptions& options) {
  recording.provenance.format = flavor.formatId;
  const std::string& file = recording.provenance.file;
  bool freeAccPresent = false;
  const ImuTableHeader header =
      mapXsensHeader(lines[headerIndex], delimiter, flavor, file, freeAccPresent);
  ImuTableRows rows =
      parseTableRows(lines, headerIndex + 1, header, lastLineTerminated, recording.provenance);
  assembleImuData(header, rows, freeAccPresent, recording);

  SensorClock clock;
  clock.packetCounter =
      takeClockColumn(header, rows, ImuColumn::PacketCounter, recording.provenance);
  clock.sampleTimeFine =
      takeClockColumn(header, rows, ImuColumn::SampleTimeFine, recording.provenance);
  clock.sampleTimeTickRate_hz = flavor.sampleTimeTickRate_hz;
  clock.headerRate_hz = headerRate_hz;
  clock.headerRateName = flavor.headerRateName;
  applySensorClock(recording, std::move(rows.lines), clock, options);
  return recording;
}

}  // namespace puttkin::io
