#pragma once
// What the IMU text readers (Xsens MT Manager, Xsens DOT, numeric tables) share.
//
// 1. The time base. A reader hands over the clocks its file gives per row (Xsens
//    PacketCounter and SampleTimeFine, or a time column); this module unwraps the counters,
//    derives the rate, detects dropped packets, fills them by linear interpolation (with a
//    warning; the rows read keep their own times, so time is never shifted) and builds
//    time_s, 0 at the first sample.
// 2. The column table. A reader maps its header names to quantities (ImuTableHeader); this
//    module parses the data rows into SI values, checks them, and assembles acc, gyro and
//    orientation of the recording.
//
// Row-length policy (all readers): a row with more fields than the header is an error,
// except for trailing empty fields (a trailing delimiter). A row with fewer fields is an
// error naming its line, except the final line of a file that does not end with a line
// terminator: that line was cut off while writing, and is dropped with a warning.
//
// Every failure is a ReadError naming the file and, where one applies, the line.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "core/common/units.h"
#include "core/data/imu_recording.h"
#include "core/io/imu_readers.h"
#include "core/io/text.h"

namespace puttkin::io {

// ---------------------------------------------------------------------------------------
// Time base
// ---------------------------------------------------------------------------------------

inline constexpr unsigned kPacketCounterBits = 16;    ///< Xsens PacketCounter wraps at 2^16
inline constexpr unsigned kSampleTimeFineBits = 32;   ///< SampleTimeFine wraps at 2^32
inline constexpr double kMtManagerTickRate_hz = 1e4;  ///< MT Manager SampleTimeFine: 0.1 ms
inline constexpr double kDotTickRate_hz = 1e6;        ///< DOT SampleTimeFine: 1 us

/// Limits of gap filling. Beyond them the file is an error rather than an allocation of
/// gigabytes of made-up rows: one gap may not exceed kMaxPacketsPerGap packets nor
/// kMaxGap_s seconds, and all gaps together may not exceed the larger of kMaxFilledPackets
/// and the number of rows read.
inline constexpr std::size_t kMaxPacketsPerGap = 100000;
inline constexpr double kMaxGap_s = 10.0;
inline constexpr std::size_t kMaxFilledPackets = 100000;

/// Sample rates outside this range are not believed, whatever their source.
inline constexpr double kMinRate_hz = 1e-3;
inline constexpr double kMaxRate_hz = 1e6;

/// Unwraps a counter that wraps modulo 2^bits (bits in 1..32). Each step is the forward
/// difference modulo 2^bits, so the result starts at raw[0] and strictly increases; raw
/// values above the range are fine (only differences count). A step of 0 (a repeated value)
/// or of half the range or more (the counter went back) is non-monotonic time: ReadError at
/// that row's line (`lines[i]`), naming `counterName`.
std::vector<std::int64_t> unwrapCounter(const std::vector<std::uint32_t>& raw, unsigned bits,
                                        std::string_view counterName,
                                        const std::vector<std::size_t>& lines,
                                        const std::string& file);

/// Ticks per sample of unwrapped sample times: the median step, each step divided by the
/// PacketCounter step when `packets` (unwrapped, same length) is not empty, so dropped
/// packets do not bias it. The median is then refined by the mean of the steps within 5 % of
/// it (DOT steps alternate 16666/16667 us). Returns 0 for fewer than two samples.
double sampleTickStep(const std::vector<std::int64_t>& ticks,
                      const std::vector<std::int64_t>& packets);

/// Dropped packets from an unwrapped PacketCounter: a step of k > 1 means k - 1 packets
/// missing before that row. `beforeSample` is the row's index once the earlier gaps are
/// filled; `line` is the row's line.
std::vector<PacketGap> findCounterGaps(const std::vector<std::int64_t>& packets,
                                       const std::vector<std::size_t>& lines);

/// Dropped samples from unwrapped sample times when there is no packet counter: a step of
/// 1.5 `tickStep` or more means round(step / tickStep) - 1 samples missing. Throws ReadError
/// when a gap exceeds kMaxPacketsPerGap samples.
std::vector<PacketGap> findTickGaps(const std::vector<std::int64_t>& ticks, double tickStep,
                                    const std::vector<std::size_t>& lines, const std::string& file);

/// Throws ReadError (at the gap's line) when filling `gaps` at `rate_hz` would exceed the
/// limits above (kMaxPacketsPerGap, kMaxGap_s, kMaxFilledPackets or `rowsRead` in total).
void checkGapLimits(const std::vector<PacketGap>& gaps, double rate_hz, std::size_t rowsRead,
                    const std::string& file);

/// Inserts the rows of `gaps` (sorted, as found by findCounterGaps or findTickGaps) into
/// `recording`, whose per-row containers (time_s, sampleTime_ticks if not empty, acc_m_s2,
/// gyro_rad_s, orientation if not empty, interpolated) hold the rows read. Each new row is
/// interpolated linearly between the rows around its gap (orientation by slerp; NaN stays
/// NaN), marked in `interpolated`, and given the gap's line in `lines`. `recording.gaps`
/// receives `gaps`.
void fillGaps(ImuRecording& recording, std::vector<std::size_t>& lines,
              const std::vector<PacketGap>& gaps);

/// Throws ReadError at the line of the first sample whose time is not after the previous
/// one, or is not finite.
void requireIncreasingTime(const std::vector<double>& time_s, const std::vector<std::size_t>& lines,
                           const std::string& file);

/// A rate stated in a header, "100.0Hz", "60 Hz" or "60"; nullopt when it is not one.
std::optional<double> parseRateText(std::string_view text);

/// The clocks an Xsens file gives, one entry per row read; an empty vector means the file
/// has no usable such column.
struct SensorClock {
  std::vector<std::uint32_t> packetCounter;
  std::vector<std::uint32_t> sampleTimeFine;
  double sampleTimeTickRate_hz = kMtManagerTickRate_hz;
  std::optional<double> headerRate_hz;         ///< the rate stated in the file's header
  std::string headerRateName = "Update Rate";  ///< how that header line is called
};

/// Builds the time base of `recording`, whose acc/gyro/orientation hold the rows read at
/// `lines`. The rate comes from SampleTimeFine (median tick step; a header rate that
/// disagrees by more than 1 % is a warning), else the header rate, else options.rate_hz,
/// else it is a ReadError. Dropped packets (from PacketCounter, else from SampleTimeFine
/// jumps) are filled (see fillGaps) with a warning, or are a ReadError when
/// options.fillDroppedPackets is false. Sets time_s, rate_hz, rateSource,
/// sampleTime_ticks, sampleTimeTickRate_hz, gaps and interpolated.
void applySensorClock(ImuRecording& recording, std::vector<std::size_t> lines,
                      const SensorClock& clock, const ImuReadOptions& options);

/// Builds the time base of `recording` from a time column (seconds, one per row read at
/// `lines`): time_s is made 0-based, the rate is 1 / median step (RateSource::TimeColumn),
/// intervals over 1.5 times the median are reported in a warning but kept as they are.
/// A missing or non-increasing time is a ReadError at its line. An empty `time_s` (the
/// table has no time column) or a single row takes the rate from options.rate_hz
/// (RateSource::User, rows 1 / rate apart), and is a ReadError without it.
void applyTimeColumn(ImuRecording& recording, const std::vector<double>& time_s,
                     const std::vector<std::size_t>& lines, const ImuReadOptions& options);

// ---------------------------------------------------------------------------------------
// Column table
// ---------------------------------------------------------------------------------------

/// The quantities a reader takes from a table. Members of a group are consecutive.
/// (Formatted by hand: one line per group reads better than one line per enumerator.)
// clang-format off
enum class ImuColumn : std::size_t {
  PacketCounter,
  SampleTimeFine,
  Time,                                                           ///< seconds
  AccX, AccY, AccZ,                                               ///< m/s^2
  GyrX, GyrY, GyrZ,                                               ///< rad/s
  QuatW, QuatX, QuatY, QuatZ,                                     ///< sensor-to-global, w first
  Mat11, Mat12, Mat13, Mat21, Mat22, Mat23, Mat31, Mat32, Mat33,  ///< the same, row-major
  Roll, Pitch, Yaw,  ///< degrees, Xsens convention R = Rz(yaw) Ry(pitch) Rx(roll)
  Count
};
// clang-format on
inline constexpr std::size_t kImuColumnCount = static_cast<std::size_t>(ImuColumn::Count);
inline constexpr std::size_t columnIndex(ImuColumn column) {
  return static_cast<std::size_t>(column);
}

/// A table header mapped to quantities.
struct ImuTableHeader {
  std::size_t line = 0;  ///< line of the header row (of the first row for a headerless table)
  char delimiter = ',';
  bool collapseWhitespace = false;  ///< split at runs of spaces/tabs instead of `delimiter`
  std::size_t fieldCount = 0;       ///< fields of a row (trailing empty header fields dropped)
  std::array<std::optional<std::size_t>, kImuColumnCount> field{};  ///< 0-based field index
  std::array<double, kImuColumnCount> toSi{};  ///< factor from the file's unit to SI
  /// Header text of each column, or the name an absent one would have (for messages).
  std::array<std::string, kImuColumnCount> names{};

  ImuTableHeader() { toSi.fill(1.0); }
  bool has(ImuColumn column) const { return field[columnIndex(column)].has_value(); }
};

/// Maps field `fieldIndex` (0-based) named `name` to `column`. Throws ReadError at the
/// header line when `column` is already mapped ("column Acc_X appears twice (columns 5 and
/// 9)").
void assignColumn(ImuTableHeader& header, ImuColumn column, std::size_t fieldIndex,
                  std::string_view name, const std::string& file);

/// Throws ReadError at the header line when a group (acc, gyro, quaternion, matrix, Euler
/// angles) is only partly present: "column Gyr_Y missing".
void requireCompleteGroups(const ImuTableHeader& header, const std::string& file);

/// Number of fields of a header row, trailing empty fields not counted.
std::size_t headerFieldCount(const std::vector<std::string_view>& fields);

/// The fields of one line, split the way `header` says.
std::vector<std::string_view> splitRow(std::string_view text, const ImuTableHeader& header);

/// True for a line that holds only spaces and tabs.
bool isBlankLine(std::string_view text);

/// The data rows of a table, each mapped quantity in SI (NaN where the cell is missing).
struct ImuTableRows {
  std::vector<std::size_t> lines;                             ///< line of each row
  std::array<std::vector<double>, kImuColumnCount> values{};  ///< empty for unmapped columns
};

/// Parses the rows from `lines[firstRow]` on (blank lines skipped; see the row-length
/// policy above). Cells of mapped columns only are read: an invalid or infinite number is a
/// ReadError ("'abc' is not a number (column Acc_X)"), as is an implausible magnitude
/// (|acc| > 1e4 m/s^2, |gyro| > 1e3 rad/s, |quaternion or matrix element| > 1.5,
/// |angle| > 1e3 deg, |time| > 1e12 s) and a counter that is not an integer in
/// 0..4294967295. Missing cells of acc/gyro/orientation are counted in one warning. No data
/// row at all is a ReadError at the header line.
ImuTableRows parseTableRows(const std::vector<TextLine>& lines, std::size_t firstRow,
                            const ImuTableHeader& header, bool lastLineTerminated,
                            Provenance& provenance);

/// True when `content` ends with a line terminator (so its last line is complete).
bool endsWithLineTerminator(std::string_view content);

/// Fills acc_m_s2 and gyro_rad_s (N x 3, NaN when absent) and orientation (from the
/// quaternion, else the matrix, else the Euler angles; empty when none) of `recording`
/// from `rows`, with the has* flags, and a warning for absent accelerometer or gyroscope
/// columns (`freeAccPresent` adds why FreeAcc_* is not used). A quaternion whose norm is
/// not 1 +- 0.05, or a matrix that is not a rotation within 0.05, is a ReadError at its
/// line; a table with none of acc, gyro and orientation is a ReadError at the header line.
void assembleImuData(const ImuTableHeader& header, const ImuTableRows& rows, bool freeAccPresent,
                     ImuRecording& recording);

/// Sensor-to-global quaternion of a rotation matrix (normalised).
Eigen::Quaterniond quaternionFromRotationMatrix(const Eigen::Matrix3d& rotation);

/// Sensor-to-global quaternion of Xsens Euler angles in degrees: Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Quaterniond quaternionFromXsensEuler(double roll_deg, double pitch_deg, double yaw_deg);

/// How the two Xsens exports differ once their header row is found.
struct XsensFlavor {
  const char* formatId = "xsens-mt-manager";  ///< provenance.format
  double gyroToRad_s = 1.0;                   ///< MT Manager: rad/s; DOT: deg/s
  double sampleTimeTickRate_hz = kMtManagerTickRate_hz;
  const char* headerRateName = "Update Rate";  ///< header line stating the rate
};

/// Reads the table of an Xsens export whose header row is `lines[headerIndex]`, columns by
/// name (PacketCounter, SampleTimeFine, Acc_*, Gyr_*, Quat_q0..q3 or Quat_W..Z, Mat[r][c],
/// Roll/Pitch/Yaw or Euler_X..Z; others ignored), then builds the time base (see
/// applySensorClock). `recording` brings provenance.file and the metadata of the preamble.
ImuRecording readXsensTable(const std::vector<TextLine>& lines, std::size_t headerIndex,
                            char delimiter, bool lastLineTerminated, const XsensFlavor& flavor,
                            ImuRecording recording, std::optional<double> headerRate_hz,
                            const ImuReadOptions& options);

}  // namespace puttkin::io
