#pragma once
// What a person wants to know about a file before importing it: the detected format, rate,
// size, duration, columns or markers, gaps, dropped packets and the reader's warnings.
// Shared by `puttkin-cli inspect` and the workstation's import dialog.

#include <cstddef>
#include <string>
#include <vector>

#include "core/io/file_format.h"

namespace puttkin::io {

struct RecordingSummary {
  std::string file;
  std::string format;  ///< formatId() of the detected format
  std::string kind;    ///< "imu" or "markers"
  double rate_hz = 0.0;
  std::string rateSource;       ///< IMU only: where the rate came from
  std::size_t sampleCount = 0;  ///< IMU samples or marker frames
  double duration_s = 0.0;
  std::vector<std::string> channels;  ///< IMU: quantities present; markers: marker names
  std::vector<std::string> missing;   ///< IMU: accelerometer or gyroscope if the file lacks it
  std::size_t gapCount = 0;           ///< markers: occluded marker-frames; IMU: NaN samples
  std::size_t droppedPackets = 0;     ///< IMU: packets missing, filled by interpolation
  std::string units;                  ///< markers: the file's length unit
  std::vector<std::string> warnings;  ///< "line 12: ..." or "byte 1024: ..."
};

RecordingSummary summarize(const Recording& recording);

/// The summary as a JSON object (keys as the struct members, units in the key names:
/// "rate_hz", "duration_s"); stable for scripts, versioned by "schema": "puttkin-inspect/1".
std::string toJson(const RecordingSummary& summary);

/// The summary as aligned "key: value" lines for people.
std::string toText(const RecordingSummary& summary);

}  // namespace puttkin::io
