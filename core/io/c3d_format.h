#pragma once
// C3D (c3d.org) constants and the byte-level number codecs shared by the C3D reader, the
// writer and their tests. Internal to core/io: not part of the public reader API.
//
// A C3D number is stored in the byte order and float format of the "processor type" named
// in byte 4 of the parameter section. All functions here work on unaligned byte pointers
// (no reinterpret_cast to wider types), so any offset into a file is safe to decode.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace puttkin::io::c3d {

constexpr std::size_t kBlockBytes = 512;    ///< every section starts on a 512-byte block
constexpr unsigned char kHeaderKey = 0x50;  ///< byte 2 of the header block (1-based)

/// Processor type byte of the parameter section header (byte 4).
enum class Processor : unsigned char {
  Intel = 84,  ///< little-endian, IEEE floats
  Dec = 85,    ///< little-endian integers, VAX F-floats
  Mips = 86,   ///< big-endian (MIPS/SGI), IEEE floats
};

/// Parameter data types (the type byte of a parameter record; |type| is the element size).
enum class ParameterType : signed char { Char = -1, Byte = 1, Int16 = 2, Float = 4 };

inline std::uint16_t getUint16(const unsigned char* bytes, Processor processor) {
  const unsigned high = processor == Processor::Mips ? bytes[0] : bytes[1];
  const unsigned low = processor == Processor::Mips ? bytes[1] : bytes[0];
  return static_cast<std::uint16_t>((high << 8) | low);
}

/// Two's-complement int16 without relying on implementation-defined narrowing.
inline std::int16_t getInt16(const unsigned char* bytes, Processor processor) {
  const int value = getUint16(bytes, processor);
  return static_cast<std::int16_t>(value >= 0x8000 ? value - 0x10000 : value);
}

/// A 32-bit float in the processor's format. DEC files hold VAX F-floats: the two 16-bit
/// halves are swapped relative to IEEE little-endian and the exponent bias is 2 higher
/// (value = IEEE reading / 4). VAX exponent 0 is zero (sign clear) or a "reserved operand"
/// (sign set), returned as NaN; VAX has no infinities, so exponent 255 is an ordinary number.
inline float getFloat(const unsigned char* bytes, Processor processor) {
  std::uint32_t bits = 0;
  if (processor == Processor::Mips) {
    for (int i = 0; i < 4; ++i) bits = (bits << 8) | bytes[i];
  } else if (processor == Processor::Intel) {
    for (int i = 3; i >= 0; --i) bits = (bits << 8) | bytes[i];
  } else {
    bits = (std::uint32_t{getUint16(bytes, processor)} << 16) | getUint16(bytes + 2, processor);
    const int exponent = static_cast<int>((bits >> 23) & 0xFFu);
    const bool negative = (bits >> 31) != 0;
    if (exponent == 0) return negative ? std::numeric_limits<float>::quiet_NaN() : 0.0f;
    // 24-bit significand with the hidden bit, scaled to 0.1f x 2^(exponent - 128).
    const float magnitude =
        std::ldexp(static_cast<float>((bits & 0x7FFFFFu) | 0x800000u), exponent - 128 - 24);
    return negative ? -magnitude : magnitude;
  }
  float value = 0.0f;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

inline void putUint16(unsigned char* out, std::uint16_t value, Processor processor) {
  const auto high = static_cast<unsigned char>(value >> 8);
  const auto low = static_cast<unsigned char>(value & 0xFFu);
  out[0] = processor == Processor::Mips ? high : low;
  out[1] = processor == Processor::Mips ? low : high;
}

inline void putInt16(unsigned char* out, std::int16_t value, Processor processor) {
  putUint16(out, static_cast<std::uint16_t>(value < 0 ? value + 0x10000 : value), processor);
}

/// Inverse of getFloat. For DEC, values whose VAX form is not representable (|value| below
/// 2^-128 or above about 1.7e38, infinities, NaN) are written as VAX zero.
inline void putFloat(unsigned char* out, float value, Processor processor) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  if (processor == Processor::Dec) {
    const float scaled = value * 4.0f;  // VAX bias is 2 higher than IEEE
    std::memcpy(&bits, &scaled, sizeof bits);
    const std::uint32_t exponent = (bits >> 23) & 0xFFu;
    if (exponent == 0 || exponent == 0xFFu) bits = 0;
    putUint16(out, static_cast<std::uint16_t>(bits >> 16), processor);
    putUint16(out + 2, static_cast<std::uint16_t>(bits & 0xFFFFu), processor);
    return;
  }
  for (int i = 0; i < 4; ++i) {
    const int shift = processor == Processor::Mips ? 24 - 8 * i : 8 * i;
    out[i] = static_cast<unsigned char>((bits >> shift) & 0xFFu);
  }
}

}  // namespace puttkin::io::c3d
