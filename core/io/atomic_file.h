#pragma once
// Writing files so that a reader (or a crash) never sees a half-written one, and the one
// error type of the writers.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace puttkin::io {

/// The error of every writer: the file (empty when the failure is about the content, before
/// any file is touched) and a plain reason, e.g. "No space left on device".
class WriteError : public std::runtime_error {
 public:
  WriteError(std::filesystem::path path, std::string reason);

  const std::filesystem::path& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::filesystem::path path_;
  std::string reason_;
};

/// Replaces the file at `path` by `content`, atomically: the bytes go to a new temporary
/// file in the same folder, are flushed to disk (fsync), and the temporary file is renamed
/// over `path`. After a crash at any point `path` holds either its old content or the new
/// content, never a mix. An existing file keeps its permission bits; a new one gets the
/// usual 0666 & ~umask. A symbolic link at `path` is replaced by a regular file.
/// Throws WriteError naming `path` and the operating system's reason on any failure, after
/// removing the temporary file.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace puttkin::io
