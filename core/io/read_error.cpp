#include "core/io/read_error.h"

namespace puttkin::io {
namespace {

std::string describe(const std::string& file, std::size_t line, std::size_t byteOffset,
                     const std::string& reason) {
  std::string text = file.empty() ? std::string("<input>") : file;
  if (line > 0) text += ":" + std::to_string(line);
  if (byteOffset != ReadError::kNoOffset) text += ": byte " + std::to_string(byteOffset);
  return text + ": " + reason;
}

}  // namespace

ReadError::ReadError(std::string file, std::size_t line, std::size_t byteOffset, std::string reason)
    : std::runtime_error(describe(file, line, byteOffset, reason)),
      file_(std::move(file)),
      line_(line),
      byteOffset_(byteOffset),
      reason_(std::move(reason)) {}

ReadError ReadError::atLine(std::string file, std::size_t line, std::string reason) {
  return ReadError(std::move(file), line, kNoOffset, std::move(reason));
}

ReadError ReadError::atOffset(std::string file, std::size_t byteOffset, std::string reason) {
  return ReadError(std::move(file), 0, byteOffset, std::move(reason));
}

}  // namespace puttkin::io
