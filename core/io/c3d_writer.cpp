#include "core/io/c3d_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/io/c3d_format.h"

namespace puttkin::io {
namespace {

using c3d::kBlockBytes;
constexpr c3d::Processor kIntel = c3d::Processor::Intel;

char byteChar(int value) {
  return static_cast<char>(static_cast<unsigned char>(value & 0xFF));
}

std::string int16Bytes(int value) {
  unsigned char bytes[2];
  c3d::putInt16(bytes, static_cast<std::int16_t>(value), kIntel);
  return {byteChar(bytes[0]), byteChar(bytes[1])};
}

std::string floatBytes(float value) {
  unsigned char bytes[4];
  c3d::putFloat(bytes, value, kIntel);
  return {byteChar(bytes[0]), byteChar(bytes[1]), byteChar(bytes[2]), byteChar(bytes[3])};
}

/// Builds the chain of group and parameter records. Each record's next-offset word points
/// just past it; `finish` sets the last one to 0, which also marks the end of the section.
class ParameterSection {
 public:
  void group(int id, const std::string& name) { record(-id, name, std::string(1, '\0')); }

  /// A parameter of `group`; `type` -1 char, 2 int16, 4 float; data already encoded.
  void parameter(int group, const std::string& name, c3d::ParameterType type,
                 const std::vector<int>& dimensions, const std::string& data) {
    std::string body{byteChar(static_cast<int>(type)),
                     byteChar(static_cast<int>(dimensions.size()))};
    for (int dimension : dimensions) body += byteChar(dimension);
    body += data;
    body += '\0';  // empty description
    record(group, name, body);
  }

  std::string finish() {
    if (lastLink_ != std::string::npos) bytes_.replace(lastLink_, 2, int16Bytes(0));
    return bytes_;
  }

 private:
  void record(int group, const std::string& name, const std::string& body) {
    bytes_ += byteChar(static_cast<int>(name.size()));
    bytes_ += byteChar(group);
    bytes_ += name;
    lastLink_ = bytes_.size();
    bytes_ += int16Bytes(static_cast<int>(body.size() + 2));  // counted from the word itself
    bytes_ += body;
  }

  std::string bytes_;
  std::size_t lastLink_ = std::string::npos;
};

[[noreturn]] void fail(const std::string& reason) {
  throw std::runtime_error("cannot write C3D: " + reason);
}

}  // namespace

std::string writeC3d(const MarkerRecording& markers) {
  const std::size_t markerCount = markers.markerCount();
  const std::size_t frameCount = markers.frameCount();
  if (markerCount == 0) fail("no markers");
  if (markerCount > 32767) fail("more than 32767 markers (POINT:USED is int16)");
  if (static_cast<std::size_t>(markers.positions_m.cols()) != 3 * markerCount) {
    fail("positions_m has " + std::to_string(markers.positions_m.cols()) + " columns for " +
         std::to_string(markerCount) + " names");
  }
  if (!(markers.rate_hz > 0.0 && markers.rate_hz <= std::numeric_limits<float>::max())) {
    fail("rate is not a positive float");
  }
  if (markers.firstFrame < 0 || markers.firstFrame > 65535 ||
      static_cast<std::size_t>(markers.firstFrame) + frameCount > 65536) {
    fail("frame numbers must fit 0..65535 (16-bit header words)");
  }
  std::size_t labelLength = 1;
  for (const std::string& name : markers.names) labelLength = std::max(labelLength, name.size());
  if (labelLength > 255) fail("a marker name is longer than 255 bytes");

  // Millimetres as float; a sample that float cannot hold is a gap.
  const auto toMillimetres = [&](std::size_t frame, std::size_t marker, float* xyz_mm) {
    bool valid = true;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const double value_mm =
          1000.0 * markers.positions_m(static_cast<Eigen::Index>(frame),
                                       static_cast<Eigen::Index>(3 * marker + axis));
      valid = valid && std::abs(value_mm) <= std::numeric_limits<float>::max();
      xyz_mm[axis] = valid ? static_cast<float>(value_mm) : 0.0f;
    }
    return valid;
  };
  // The conventional scale would map the largest coordinate to about 32000 in int16.
  double maxAbs_mm = 0.0;
  for (std::size_t frame = 0; frame < frameCount; ++frame) {
    for (std::size_t marker = 0; marker < markerCount; ++marker) {
      float xyz_mm[3];
      if (!toMillimetres(frame, marker, xyz_mm)) continue;
      for (float value : xyz_mm) maxAbs_mm = std::max(maxAbs_mm, std::abs(double{value}));
    }
  }
  const float scale = -static_cast<float>(std::max(maxAbs_mm / 32000.0, 1e-3));  // < 0: float
  const auto rate_hz = static_cast<float>(markers.rate_hz);
  const int firstFrame = frameCount == 0 ? std::max(markers.firstFrame, 1) : markers.firstFrame;
  const int lastFrame = firstFrame + static_cast<int>(frameCount) - 1;

  const auto buildParameters = [&](int dataStartBlock) {
    using c3d::ParameterType;
    ParameterSection section;
    section.group(1, "POINT");
    section.parameter(1, "USED", ParameterType::Int16, {},
                      int16Bytes(static_cast<int>(markerCount)));
    section.parameter(1, "SCALE", ParameterType::Float, {}, floatBytes(scale));
    section.parameter(1, "RATE", ParameterType::Float, {}, floatBytes(rate_hz));
    // int16 bit pattern; readers take counts as unsigned.
    section.parameter(1, "FRAMES", ParameterType::Int16, {},
                      int16Bytes(static_cast<int>(frameCount)));
    section.parameter(1, "DATA_START", ParameterType::Int16, {}, int16Bytes(dataStartBlock));
    section.parameter(1, "UNITS", ParameterType::Char, {2}, "mm");
    // At most 255 labels per parameter (a dimension is a byte) and < 32 kB (the link word).
    const std::size_t perPart = std::min<std::size_t>(255, 32000 / labelLength);
    for (std::size_t first = 0, part = 1; first < markerCount; first += perPart, ++part) {
      const std::size_t count = std::min(perPart, markerCount - first);
      std::string text;
      for (std::size_t i = first; i < first + count; ++i) {
        text += markers.names[i] + std::string(labelLength - markers.names[i].size(), ' ');
      }
      section.parameter(1, part == 1 ? "LABELS" : "LABELS" + std::to_string(part),
                        ParameterType::Char,
                        {static_cast<int>(labelLength), static_cast<int>(count)}, text);
    }
    section.group(2, "ANALOG");  // no analog data; the group is there for tools that expect it
    section.parameter(2, "USED", ParameterType::Int16, {}, int16Bytes(0));
    section.parameter(2, "RATE", ParameterType::Float, {}, floatBytes(rate_hz));
    return section.finish();
  };
  // Blocks for the 4-byte section header, the records and a zero end byte pair.
  const std::size_t parameterBlocks =
      (4 + buildParameters(0).size() + 2 + kBlockBytes - 1) / kBlockBytes;
  if (parameterBlocks > 255) fail("parameter section longer than 255 blocks (too many labels)");
  const int dataStartBlock = 2 + static_cast<int>(parameterBlocks);

  const std::size_t dataBytes = frameCount * markerCount * 16;
  const std::size_t dataBlocks = (dataBytes + kBlockBytes - 1) / kBlockBytes;
  std::string file((1 + parameterBlocks + dataBlocks) * kBlockBytes, '\0');
  const auto at = [&](std::size_t offset) {
    return reinterpret_cast<unsigned char*>(&file[offset]);
  };

  // Header block (16-bit word w at byte 2 (w - 1)).
  file[0] = 2;  // parameter section in block 2
  file[1] = static_cast<char>(c3d::kHeaderKey);
  c3d::putUint16(at(2), static_cast<std::uint16_t>(markerCount), kIntel);
  c3d::putUint16(at(4), 0, kIntel);  // analog words per frame
  c3d::putUint16(at(6), static_cast<std::uint16_t>(firstFrame), kIntel);
  c3d::putUint16(at(8), static_cast<std::uint16_t>(std::max(lastFrame, 0)), kIntel);
  c3d::putUint16(at(10), 0, kIntel);  // maximum interpolation gap
  c3d::putFloat(at(12), scale, kIntel);
  c3d::putUint16(at(16), static_cast<std::uint16_t>(dataStartBlock), kIntel);
  c3d::putUint16(at(18), 0, kIntel);  // analog samples per frame
  c3d::putFloat(at(20), rate_hz, kIntel);

  // Parameter section header: first parameter block, key, block count, processor type.
  const std::size_t parameterStart = kBlockBytes;
  file[parameterStart] = 1;
  file[parameterStart + 1] = static_cast<char>(c3d::kHeaderKey);
  file[parameterStart + 2] = byteChar(static_cast<int>(parameterBlocks));
  file[parameterStart + 3] = byteChar(static_cast<int>(c3d::Processor::Intel));
  const std::string parameters = buildParameters(dataStartBlock);
  file.replace(parameterStart + 4, parameters.size(), parameters);

  // Data: X, Y, Z, residual per marker; a gap is residual -1 with zero coordinates.
  std::size_t offset = static_cast<std::size_t>(dataStartBlock - 1) * kBlockBytes;
  for (std::size_t frame = 0; frame < frameCount; ++frame) {
    for (std::size_t marker = 0; marker < markerCount; ++marker, offset += 16) {
      float xyz_mm[3];
      const bool valid = toMillimetres(frame, marker, xyz_mm);
      for (std::size_t axis = 0; axis < 3; ++axis) {
        c3d::putFloat(at(offset + 4 * axis), valid ? xyz_mm[axis] : 0.0f, kIntel);
      }
      c3d::putFloat(at(offset + 12), valid ? 0.0f : -1.0f, kIntel);
    }
  }
  return file;
}

}  // namespace puttkin::io
