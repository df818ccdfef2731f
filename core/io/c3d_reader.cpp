// C3D reader (c3d.org "C3D file format user guide"). Reads the 3D point data only.
//
// Layout: 512-byte blocks. Block 1 is the header; byte 1 is the first parameter block and
// byte 2 the key 0x50. The parameter section starts with 4 bytes whose last one names the
// processor type, which fixes byte order and float format of everything, header included.
// Then a chain of group and parameter records. The data section holds, per frame, four
// words (X, Y, Z, residual) per point followed by the frame's analog words; words are int16
// (POINT:SCALE > 0, coordinate = word x scale) or float (scale < 0, already in units).
//
// Robustness: every read is bounds-checked against the actual file size before it happens,
// nothing is allocated from a claimed size, the parameter chain must move forward (so it
// ends), and multi-byte values are decoded byte by byte (no alignment assumptions).

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/io/c3d_format.h"
#include "core/io/marker_readers.h"
#include "core/io/read_error.h"

namespace puttkin::io {
namespace {

using c3d::kBlockBytes;
using c3d::Processor;

/// One parameter record: type (-1 char, 1 byte, 2 int16, 4 float), dimensions and a view
/// of its data inside the file.
struct Parameter {
  int type = 0;
  std::vector<std::size_t> dimensions;
  std::string_view data;
  std::size_t dataOffset = 0;  ///< file offset of `data`, for warnings
};
using Parameters = std::map<std::string, Parameter>;  ///< keyed "GROUP:NAME", upper case

std::string toUpperAscii(std::string_view text) {
  std::string result(text);
  for (char& c : result) c = (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
  return result;
}

/// 7 significant digits (C3D numbers are floats), independent of the C locale (Qt sets it).
std::string formatNumber(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value, std::chars_format::general, 7);
  return std::string(text, result.ptr);
}

/// Order of magnitude of a byte count for messages: "1-GB", "3-MB", "12-kB", "100-byte".
std::string roughSize(double bytes) {
  const char* units[] = {"byte", "kB", "MB", "GB", "TB"};
  int unit = 0;
  while (bytes >= 1000.0 && unit < 4) {
    bytes /= 1000.0;
    ++unit;
  }
  return std::to_string(static_cast<long long>(std::llround(bytes))) + "-" + units[unit];
}

/// The bytes being read, decoded in the file's processor format. Reads are only done at
/// offsets the caller has checked with `require`.
class C3dBytes {
 public:
  C3dBytes(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  std::size_t size() const { return bytes_.size(); }
  unsigned u8(std::size_t offset) const { return *at(offset); }
  int i8(std::size_t offset) const {
    const int value = static_cast<int>(u8(offset));
    return value >= 128 ? value - 256 : value;
  }
  std::size_t u16(std::size_t offset) const { return c3d::getUint16(at(offset), processor); }
  int i16(std::size_t offset) const { return c3d::getInt16(at(offset), processor); }
  float f32(std::size_t offset) const { return c3d::getFloat(at(offset), processor); }
  std::string_view view(std::size_t offset, std::size_t count) const {
    return bytes_.substr(offset, count);
  }

  [[noreturn]] void fail(std::size_t offset, std::string reason) const {
    throw ReadError::atOffset(source_, offset, std::move(reason));
  }
  /// Throws "<what> at byte B needs N bytes but the file ends at byte S" unless the range
  /// [offset, offset + count) lies inside the file. Overflow-safe.
  void require(std::size_t offset, std::uint64_t count, const std::string& what) const {
    if (offset <= size() && count <= size() - offset) return;
    fail(offset, what + " at byte " + std::to_string(offset) + " needs " + std::to_string(count) +
                     " bytes but the file ends at byte " + std::to_string(size()));
  }

  Processor processor = Processor::Intel;

 private:
  const unsigned char* at(std::size_t offset) const {
    return reinterpret_cast<const unsigned char*>(bytes_.data()) + offset;
  }
  std::string_view bytes_;
  const std::string& source_;
};

/// All parameters of the section starting at `sectionStart`. Walks the record chain until a
/// record with an empty name or a zero next-record offset. Throws when a record runs past the
/// end of the file or points backwards (the only way a chain can loop). Records of an
/// unknown type are skipped with a warning; parameters of an undeclared group are dropped.
Parameters readParameters(const C3dBytes& file, std::size_t sectionStart, Provenance& provenance) {
  struct Record {
    int group;
    std::string name;
    Parameter parameter;
  };
  std::map<int, std::string> groupNames;
  std::vector<Record> records;
  const std::string truncated = "parameter section is truncated:";
  // A conforming section has at most 255 blocks; the cap bounds memory on corrupt files.
  constexpr std::size_t kMaxRecords = 65536;
  std::size_t offset = sectionStart + 4;
  for (std::size_t walked = 0;; ++walked) {
    if (walked == kMaxRecords) file.fail(offset, "parameter chain has more than 65536 records");
    file.require(offset, 2, truncated + " record header");
    const std::size_t nameLength = static_cast<std::size_t>(std::abs(file.i8(offset)));
    const int group = file.i8(offset + 1);  // < 0: a group with id -group; > 0: its parameter
    if (nameLength == 0) break;             // end of the section (zero padding)
    file.require(offset + 2, nameLength + 2, truncated + " record name");
    std::string name = toUpperAscii(file.view(offset + 2, nameLength));
    const std::size_t linkOffset = offset + 2 + nameLength;
    const int next = file.i16(linkOffset);  // counted from linkOffset; 0 = last record
    if (group < 0) {
      groupNames.emplace(-group, name);
    } else if (group > 0) {
      std::size_t cursor = linkOffset + 2;
      file.require(cursor, 2, truncated + " type of parameter " + name);
      Parameter parameter;
      parameter.type = file.i8(cursor);
      const std::size_t dimensionCount = file.u8(cursor + 1);
      cursor += 2;
      file.require(cursor, dimensionCount, truncated + " dimensions of parameter " + name);
      std::uint64_t elements = 1;
      for (std::size_t i = 0; i < dimensionCount; ++i) {
        parameter.dimensions.push_back(file.u8(cursor + i));
        // Capped so the product cannot overflow; `require` below rejects anything this big.
        elements = std::min<std::uint64_t>(elements * parameter.dimensions.back(), file.size() + 1);
      }
      cursor += dimensionCount;
      const int type = parameter.type;
      if (type == -1 || type == 1 || type == 2 || type == 4) {
        const std::uint64_t dataBytes = elements * static_cast<std::uint64_t>(std::abs(type));
        file.require(cursor, dataBytes, truncated + " data of parameter " + name);
        parameter.data = file.view(cursor, static_cast<std::size_t>(dataBytes));
        parameter.dataOffset = cursor;
        records.push_back({group, std::move(name), std::move(parameter)});
      } else {
        provenance.warnAtOffset(
            "parameter " + name + " has unknown type " + std::to_string(type) + "; skipped",
            cursor - dimensionCount - 2);
      }
    }
    if (next == 0) break;
    if (next < 0) {
      file.fail(linkOffset, "parameter chain loops: the record after " + name + " would be " +
                                std::to_string(-next) + " bytes back");
    }
    offset = linkOffset + static_cast<std::size_t>(next);  // strictly forward: the walk ends
  }
  Parameters parameters;
  for (Record& record : records) {
    const auto groupName = groupNames.find(record.group);
    if (groupName == groupNames.end()) continue;
    parameters.emplace(groupName->second + ":" + record.name, std::move(record.parameter));
  }
  return parameters;
}

/// First element of a numeric parameter (int16 read as signed); nullopt when absent or empty.
std::optional<double> numberOf(const Parameters& parameters, const std::string& key,
                               const C3dBytes& file) {
  const auto found = parameters.find(key);
  if (found == parameters.end()) return std::nullopt;
  const Parameter& p = found->second;
  if (p.data.empty() || p.type == -1) return std::nullopt;
  if (p.type == 1) return file.u8(p.dataOffset);
  if (p.type == 2) return file.i16(p.dataOffset);
  return file.f32(p.dataOffset);
}

/// First element as a count. int16 is read as unsigned: writers store counts above 32767
/// that way. A float count must be a non-negative number below 2^31.
std::optional<std::size_t> countOf(const Parameters& parameters, const std::string& key,
                                   const C3dBytes& file) {
  const auto found = parameters.find(key);
  if (found == parameters.end() || found->second.data.empty()) return std::nullopt;
  const Parameter& p = found->second;
  if (p.type == 2) return file.u16(p.dataOffset);
  const std::optional<double> value = numberOf(parameters, key, file);
  if (!value || !(*value >= 0.0 && *value < 2147483648.0)) return std::nullopt;
  return static_cast<std::size_t>(*value);
}

/// The strings of a char parameter (first dimension = string length), trailing spaces and
/// NULs removed. Empty when absent or not of char type.
std::vector<std::string> stringsOf(const Parameters& parameters, const std::string& key) {
  const auto found = parameters.find(key);
  if (found == parameters.end() || found->second.type != -1) return {};
  const Parameter& p = found->second;
  const std::size_t length = p.dimensions.empty() ? p.data.size() : p.dimensions[0];
  std::vector<std::string> strings;
  for (std::size_t start = 0; length > 0 && start + length <= p.data.size(); start += length) {
    std::string_view text = p.data.substr(start, length);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\0')) text.remove_suffix(1);
    strings.emplace_back(text);
  }
  return strings;
}

/// An int16 coordinate word times the scale, rounded to float as C3D tools do when they
/// convert int data to float storage, so int and float files of the same data decode alike.
/// (The product is exact in double; values beyond float range are kept as they are.)
double scaledWord(int word, double scale) {
  const double product = word * scale;
  return std::abs(product) <= std::numeric_limits<float>::max() ? static_cast<float>(product)
                                                                : product;
}

bool isPositiveRate(double rate_hz) {
  return std::isfinite(rate_hz) && rate_hz > 0.0;
}

/// Metres per unit for POINT:UNITS; nullopt when not recognised.
std::optional<double> metresPerUnit(const std::string& units) {
  if (units == "mm") return 1e-3;
  if (units == "cm") return 1e-2;
  if (units == "m") return 1.0;
  return std::nullopt;
}

}  // namespace

MarkerRecording readC3d(std::string_view bytes, const std::string& source) {
  C3dBytes file(bytes, source);
  if (bytes.empty()) file.fail(0, "empty file: not a C3D file");
  if (bytes.size() < kBlockBytes) {
    file.fail(bytes.size(), "file is " + std::to_string(bytes.size()) +
                                " bytes, shorter than the 512-byte C3D header block");
  }
  if (file.u8(1) != c3d::kHeaderKey) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", file.u8(1));
    file.fail(1, std::string("not a C3D file: byte 1 is ") + hex + ", expected 0x50");
  }
  const std::size_t parameterBlock = file.u8(0);  // 1-based
  if (parameterBlock == 0) file.fail(0, "C3D parameter block pointer is 0 (blocks count from 1)");
  const std::size_t parameterStart = (parameterBlock - 1) * kBlockBytes;
  if (parameterStart + 4 > bytes.size()) {
    file.fail(0, "C3D parameter block points past end of file (block " +
                     std::to_string(parameterBlock) + ", file of " + std::to_string(bytes.size()) +
                     " bytes)");
  }
  const unsigned processorType = file.u8(parameterStart + 3);
  if (processorType < 84 || processorType > 86) {
    file.fail(parameterStart + 3, "unknown C3D processor type " + std::to_string(processorType) +
                                      " (expected 84 Intel, 85 DEC or 86 MIPS)");
  }
  file.processor = static_cast<Processor>(processorType);

  MarkerRecording recording;
  Provenance& provenance = recording.provenance;
  provenance.file = source;
  provenance.format = "c3d";
  const Parameters parameters = readParameters(file, parameterStart, provenance);

  // Header words (16-bit word w starts at byte 2 (w - 1)), in the processor's format.
  const std::size_t pointCount = file.u16(2);
  const std::size_t analogWordsPerFrame = file.u16(4);  // all channels x samples per frame
  const std::size_t firstFrame = file.u16(6);
  const std::size_t lastFrame = file.u16(8);
  const double headerScale = file.f32(12);
  const std::size_t headerDataStart = file.u16(16);
  const double headerRate_hz = file.f32(20);

  if (const auto used = countOf(parameters, "POINT:USED", file); used && *used != pointCount) {
    provenance.warnAtOffset("POINT:USED says " + std::to_string(*used) +
                                " points but the header says " + std::to_string(pointCount) +
                                "; the header's count is used",
                            2);
  }
  if (pointCount == 0) file.fail(2, "C3D file holds no 3D points (header word 2 is 0)");

  // The sign of the scale says how the data is stored, so it must be usable.
  double scale = headerScale;
  if (const auto pointScale = numberOf(parameters, "POINT:SCALE", file)) {
    if (std::isfinite(*pointScale) && *pointScale != 0.0) {
      if (std::abs(*pointScale - headerScale) > 1e-6 * std::abs(*pointScale)) {
        provenance.warnAtOffset("header scale " + formatNumber(headerScale) +
                                    " differs from POINT:SCALE " + formatNumber(*pointScale) +
                                    "; POINT:SCALE is used",
                                12);
      }
      scale = *pointScale;
    } else {
      provenance.warnAtOffset(
          "POINT:SCALE is " + formatNumber(*pointScale) + "; the header's scale is used", 12);
    }
  }
  if (!std::isfinite(scale) || scale == 0.0) {
    file.fail(12, "point scale factor is " + formatNumber(scale) + ": zero or not a number");
  }
  const bool floatData = scale < 0.0;

  double rate_hz = headerRate_hz;
  if (const auto pointRate = numberOf(parameters, "POINT:RATE", file)) {
    if (isPositiveRate(*pointRate)) {
      if (std::abs(*pointRate - headerRate_hz) > 1e-4 * *pointRate) {
        provenance.warnAtOffset("header rate " + formatNumber(headerRate_hz) +
                                    " Hz differs from POINT:RATE " + formatNumber(*pointRate) +
                                    " Hz; POINT:RATE is used",
                                20);
      }
      rate_hz = *pointRate;
    } else {
      provenance.warnAtOffset(
          "POINT:RATE is " + formatNumber(*pointRate) + " Hz; the header's rate is used", 20);
    }
  }
  if (!isPositiveRate(rate_hz)) {
    file.fail(20, "frame rate is " + formatNumber(rate_hz) +
                      " Hz (header and POINT:RATE): zero, negative or not a number");
  }
  recording.rate_hz = rate_hz;

  const std::vector<std::string> units = stringsOf(parameters, "POINT:UNITS");
  recording.sourceUnits = units.empty() ? "" : units[0];
  recording.sourceUnits.erase(0, recording.sourceUnits.find_first_not_of(' '));
  for (char& c : recording.sourceUnits) c = (c >= 'A' && c <= 'Z') ? static_cast<char>(c + 32) : c;
  std::optional<double> metres = metresPerUnit(recording.sourceUnits);
  if (!metres) {
    provenance.warn("POINT:UNITS '" + recording.sourceUnits + "' not recognised; assuming mm");
    recording.sourceUnits = "mm";
    metres = 1e-3;
  }

  // Frame count: the header's range, unless it is empty and POINT:FRAMES is not.
  const std::size_t headerFrames = lastFrame >= firstFrame ? lastFrame - firstFrame + 1 : 0;
  std::size_t claimedFrames = headerFrames;
  if (const auto pointFrames = countOf(parameters, "POINT:FRAMES", file);
      pointFrames && *pointFrames != headerFrames) {
    if (headerFrames == 0) claimedFrames = *pointFrames;
    provenance.warnAtOffset("header says " + std::to_string(headerFrames) + " frames (" +
                                std::to_string(firstFrame) + " to " + std::to_string(lastFrame) +
                                ") but POINT:FRAMES says " + std::to_string(*pointFrames) +
                                "; using " + std::to_string(claimedFrames) +
                                " and what the file size allows",
                            8);
  }
  recording.firstFrame = static_cast<int>(firstFrame);

  // Data start: the header's block unless unusable (the data follows the parameters).
  const auto usableStart = [&](std::size_t block) {
    return block > parameterBlock && block - 1 <= bytes.size() / kBlockBytes;
  };
  std::size_t dataStart = headerDataStart;
  if (const auto pointStart = countOf(parameters, "POINT:DATA_START", file);
      pointStart && *pointStart != headerDataStart) {
    if (!usableStart(headerDataStart) && usableStart(*pointStart)) dataStart = *pointStart;
    provenance.warnAtOffset("header data start block " + std::to_string(headerDataStart) +
                                " but POINT:DATA_START " + std::to_string(*pointStart) +
                                "; using block " + std::to_string(dataStart),
                            16);
  }
  if (!usableStart(dataStart)) {
    file.fail(16, "data start block " + std::to_string(dataStart) +
                      " is not after the parameter block " + std::to_string(parameterBlock) +
                      " or lies past the end of the file");
  }

  // Frames the file really holds; nothing is allocated before this check.
  const std::size_t wordBytes = floatData ? 4 : 2;
  const std::size_t pointBytes = 4 * wordBytes;
  const std::size_t frameBytes = pointCount * pointBytes + analogWordsPerFrame * wordBytes;
  const std::size_t dataOffset = (dataStart - 1) * kBlockBytes;
  const std::size_t framesInFile = (bytes.size() - dataOffset) / frameBytes;
  std::size_t frameCount = claimedFrames;
  if (framesInFile < claimedFrames) {
    const double claimedBytes =
        static_cast<double>(claimedFrames) * static_cast<double>(frameBytes);
    const std::string claim = std::to_string(claimedFrames) + " frames x " +
                              std::to_string(pointCount) + " points (a " + roughSize(claimedBytes) +
                              " data section)";
    if (framesInFile == 0) {
      file.fail(dataOffset, "header claims " + claim + " but the file holds " +
                                std::to_string(bytes.size()) + " bytes");
    }
    provenance.warnAtOffset("header claims " + claim + " but the file holds only " +
                                std::to_string(framesInFile) + " complete frames; reading those",
                            dataOffset + framesInFile * frameBytes);
    frameCount = framesInFile;
  }
  if (frameCount == 0) provenance.warnAtOffset("the file holds no frames", 8);

  // Decode: a negative residual marks an occluded sample; non-finite numbers too.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  recording.positions_m.resize(static_cast<Eigen::Index>(frameCount),
                               static_cast<Eigen::Index>(3 * pointCount));
  for (std::size_t frame = 0; frame < frameCount; ++frame) {
    for (std::size_t point = 0; point < pointCount; ++point) {
      const std::size_t sample = dataOffset + frame * frameBytes + point * pointBytes;
      double xyz[3];
      bool valid = true;
      for (std::size_t axis = 0; axis < 3; ++axis) {
        const std::size_t at = sample + axis * wordBytes;
        xyz[axis] = floatData ? file.f32(at) : scaledWord(file.i16(at), scale);
        valid = valid && std::isfinite(xyz[axis]);
      }
      const std::size_t residualAt = sample + 3 * wordBytes;
      valid = valid && (floatData ? file.f32(residualAt) >= 0.0f : file.i16(residualAt) >= 0);
      for (std::size_t axis = 0; axis < 3; ++axis) {
        recording.positions_m(static_cast<Eigen::Index>(frame),
                              static_cast<Eigen::Index>(3 * point + axis)) =
            valid ? xyz[axis] * *metres : nan;
      }
    }
  }

  // Names: POINT:LABELS, continued by LABELS2, LABELS3... when a file has more than 255.
  std::vector<std::string> labels = stringsOf(parameters, "POINT:LABELS");
  for (int part = 2; labels.size() < pointCount && part < 1000; ++part) {
    const std::vector<std::string> more =
        stringsOf(parameters, "POINT:LABELS" + std::to_string(part));
    if (more.empty()) break;
    labels.insert(labels.end(), more.begin(), more.end());
  }
  std::size_t unnamed = 0;
  std::set<std::string> seen;
  std::string duplicate;
  for (std::size_t point = 0; point < pointCount; ++point) {
    std::string name = point < labels.size() ? labels[point] : std::string();
    if (name.empty()) {
      name = "Point" + std::to_string(point + 1);
      ++unnamed;
    }
    if (!seen.insert(name).second && duplicate.empty()) duplicate = name;
    recording.names.push_back(std::move(name));
  }
  if (unnamed > 0) {
    provenance.warn(std::to_string(unnamed) + " of " + std::to_string(pointCount) +
                    " points have no label in POINT:LABELS; they are named PointN (N from 1)");
  }
  if (!duplicate.empty()) {
    provenance.warn("label '" + duplicate + "' is used by more than one point");
  }
  return recording;
}

}  // namespace puttkin::io
