#pragma once
// The one error type of the readers. Error convention of core (see docs/ARCHITECTURE.md):
// a function that cannot do what it promises throws an exception derived from
// std::runtime_error; non-fatal findings are returned as data (ReadWarning). Readers
// throw ReadError and nothing else (std::bad_alloc aside).

#include <cstddef>
#include <stdexcept>
#include <string>

namespace puttkin::io {

class ReadError : public std::runtime_error {
 public:
  static constexpr std::size_t kNoOffset = static_cast<std::size_t>(-1);

  /// A text-format error at `line` (1-based; 0 when no line applies).
  static ReadError atLine(std::string file, std::size_t line, std::string reason);
  /// A binary-format error at `byteOffset` from the start of the file.
  static ReadError atOffset(std::string file, std::size_t byteOffset, std::string reason);

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
  std::size_t byteOffset() const { return byteOffset_; }
  const std::string& reason() const { return reason_; }

 private:
  ReadError(std::string file, std::size_t line, std::size_t byteOffset, std::string reason);

  std::string file_;
  std::size_t line_ = 0;
  std::size_t byteOffset_ = kNoOffset;
  std::string reason_;
};

}  // namespace puttkin::io
