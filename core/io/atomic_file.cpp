#include "core/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <system_error>

namespace puttkin::io {
namespace {

std::string describe(const std::filesystem::path& path, const std::string& reason) {
  return (path.empty() ? std::string("<output>") : path.string()) + ": " + reason;
}

std::string osReason(const char* step, int error) {
  return std::string(step) + ": " + std::generic_category().message(error);
}

std::filesystem::path folderOf(const std::filesystem::path& file) {
  return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
}

/// Owns a file descriptor and the temporary file's name until the rename succeeds, so
/// that every early exit (throw) closes the descriptor and removes the temporary file.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::filesystem::path& target) : target_(target) {}
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!name_.empty()) ::unlink(name_.c_str());
  }

  /// Creates the temporary file next to the target (a member, not the constructor, so that
  /// the destructor cleans up whatever step fails).
  void create() {
    // The same permission bits as the file being replaced; otherwise those of a new file.
    struct stat existing {};
    const bool keepMode = ::stat(target_.c_str(), &existing) == 0 && S_ISREG(existing.st_mode);
    const mode_t mode = keepMode ? (existing.st_mode & 07777) : 0666;

    // The name must be unique even across processes and threads; O_EXCL guarantees that we
    // never open someone else's file, the counter and clock make collisions unlikely.
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path folder = folderOf(target_);
    constexpr int kAttempts = 100;
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
      const auto tick = std::chrono::steady_clock::now().time_since_epoch().count();
      const std::string candidate =
          (folder / ("." + target_.filename().string() + ".tmp." + std::to_string(::getpid()) +
                     "." + std::to_string(counter++) + "." + std::to_string(tick % 1000000)))
              .string();
      fd_ = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
      if (fd_ >= 0) {
        name_ = candidate;
        // open() applies the umask; an existing file's bits are restored exactly.
        if (keepMode && ::fchmod(fd_, mode) != 0) fail("fchmod");
        return;
      }
      if (errno != EEXIST) fail("cannot create a temporary file in the folder");
    }
    throw WriteError(target_,
                     "cannot create a temporary file in the folder: too many "
                     "name collisions");
  }

  /// Writes all of `content`, retrying after short writes and interrupted calls.
  void write(std::string_view content) {
    const char* data = content.data();
    std::size_t left = content.size();
    while (left > 0) {
      const ssize_t written = ::write(fd_, data, left);
      if (written < 0) {
        if (errno == EINTR) continue;
        fail("write");
      }
      data += written;
      left -= static_cast<std::size_t>(written);
    }
  }

  /// Flushes to disk, closes, and renames over the target; the file is then no longer ours.
  void commit() {
    if (::fsync(fd_) != 0) fail("fsync");
    const int fd = fd_;
    fd_ = -1;
    // close() can report a delayed write error (NFS): it must not be ignored.
    if (::close(fd) != 0) fail("close");
    if (std::rename(name_.c_str(), target_.c_str()) != 0) fail("rename");
    name_.clear();
    syncFolder();
  }

 private:
  /// Makes the rename itself durable. Some file systems refuse fsync on a folder; the data
  /// is already safe then, so that failure is not reported.
  void syncFolder() const {
    const int fd = ::open(folderOf(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
  }

  [[noreturn]] void fail(const char* step) const {
    throw WriteError(target_, osReason(step, errno));
  }

  std::filesystem::path target_;
  std::string name_;
  int fd_ = -1;
};

}  // namespace

WriteError::WriteError(std::filesystem::path path, std::string reason)
    : std::runtime_error(describe(path, reason)),
      path_(std::move(path)),
      reason_(std::move(reason)) {}

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  if (path.empty() || !path.has_filename()) {
    throw WriteError(path, "not a file name");
  }
  TemporaryFile file(path);
  file.create();
  file.write(content);
  file.commit();
}

}  // namespace puttkin::io
