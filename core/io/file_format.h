#pragma once
// Format detection from content (never from the file name) and reading by detected format.

#include <string>
#include <string_view>
#include <variant>

#include "core/data/imu_recording.h"
#include "core/data/marker_recording.h"
#include "core/io/imu_readers.h"

namespace puttkin::io {

enum class FileFormat {
  Unknown,
  XsensMtManager,  ///< "xsens-mt-manager"
  XsensDot,        ///< "xsens-dot-csv"
  NumericTable,    ///< "numeric-table" (N x 7 or CSV with named columns)
  ViconNexusCsv,   ///< "vicon-nexus-csv"
  C3d,             ///< "c3d"
};

/// Stable id of a format, as written in provenance and `inspect --json`.
const char* formatId(FileFormat format);
bool isImuFormat(FileFormat format);
bool isMarkerFormat(FileFormat format);

/// The format of a file from its first bytes (a few kB are enough).
FileFormat detectFormat(std::string_view content);

using Recording = std::variant<ImuRecording, MarkerRecording>;

/// Reads a file of any supported format. Throws ReadError when the format is not
/// recognised or the reader fails.
Recording readRecordingFile(const std::string& path, const ImuReadOptions& options = {});
Recording readRecording(std::string_view content, const std::string& source,
                        const ImuReadOptions& options = {});

/// Reads an IMU file; a marker file or unknown format is a ReadError.
ImuRecording readImuFile(const std::string& path, const ImuReadOptions& options = {});
/// Reads a marker file; an IMU file or unknown format is a ReadError.
MarkerRecording readMarkerFile(const std::string& path);

}  // namespace puttkin::io
