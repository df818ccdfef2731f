#include "core/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace puttkin::io {
namespace {

namespace fs = std::filesystem;

/// A fresh, empty folder per test, removed afterwards.
class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() /
              ("puttkin_atomic_" + std::to_string(::getpid()) + "_" + test->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override {
    fs::permissions(folder_, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(folder_);
  }

  static std::string contentOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::size_t entriesInFolder() const {
    return static_cast<std::size_t>(
        std::distance(fs::directory_iterator(folder_), fs::directory_iterator()));
  }

  fs::path folder_;
};

TEST_F(AtomicFileTest, CreatesTheFileWithExactlyTheContent) {
  const fs::path target = folder_ / "result.csv";
  const std::string content = std::string("time_s,x_m\n0,1.5\n") + '\0' + "binary\xff";
  writeFileAtomically(target, content);
  EXPECT_EQ(contentOf(target), content);
  EXPECT_EQ(entriesInFolder(), 1u) << "no temporary file may be left behind";
}

TEST_F(AtomicFileTest, ReplacesAnExistingFileAndKeepsItsPermissions) {
  const fs::path target = folder_ / "result.csv";
  writeFileAtomically(target, "a much longer old content than the new one\n");
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  writeFileAtomically(target, "new\n");
  EXPECT_EQ(contentOf(target), "new\n");
  EXPECT_EQ(fs::status(target).permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(entriesInFolder(), 1u);
}

TEST_F(AtomicFileTest, EmptyContentGivesAnEmptyFile) {
  const fs::path target = folder_ / "empty.txt";
  writeFileAtomically(target, "");
  ASSERT_TRUE(fs::exists(target));
  EXPECT_EQ(fs::file_size(target), 0u);
}

TEST_F(AtomicFileTest, MissingFolderIsAWriteErrorNamingThePathAndTheReason) {
  const fs::path target = folder_ / "no_such_folder" / "result.csv";
  try {
    writeFileAtomically(target, "x");
    FAIL() << "expected WriteError";
  } catch (const WriteError& error) {
    EXPECT_EQ(error.path(), target);
    const std::string message = error.what();
    EXPECT_NE(message.find(target.string()), std::string::npos) << message;
    EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
  }
}

TEST_F(AtomicFileTest, WriteErrorIsARuntimeError) {
  EXPECT_THROW(writeFileAtomically(folder_ / "missing" / "x", "x"), std::runtime_error);
}

TEST_F(AtomicFileTest, TargetThatIsAFolderFailsAndLeavesNoTemporaryFile) {
  const fs::path target = folder_ / "occupied";
  fs::create_directories(target / "child");
  EXPECT_THROW(writeFileAtomically(target, "x"), WriteError);
  EXPECT_TRUE(fs::is_directory(target / "child")) << "the folder must be untouched";
  EXPECT_EQ(entriesInFolder(), 1u) << "the temporary file must be removed";
}

TEST_F(AtomicFileTest, FailureKeepsTheOldContent) {
  // A read-only folder refuses the temporary file; the existing file stays as it was.
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
  const fs::path target = folder_ / "result.csv";
  writeFileAtomically(target, "old\n");
  fs::permissions(folder_, fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THROW(writeFileAtomically(target, "new\n"), WriteError);
  fs::permissions(folder_, fs::perms::owner_all);
  EXPECT_EQ(contentOf(target), "old\n");
  EXPECT_EQ(entriesInFolder(), 1u);
}

TEST_F(AtomicFileTest, PathWithoutFileNameIsAWriteError) {
  EXPECT_THROW(writeFileAtomically(fs::path(), "x"), WriteError);
  EXPECT_THROW(writeFileAtomically(folder_ / "", "x"), WriteError);
}

TEST_F(AtomicFileTest, RelativePathInTheCurrentFolder) {
  const fs::path previous = fs::current_path();
  fs::current_path(folder_);
  writeFileAtomically("relative.txt", "here\n");
  fs::current_path(previous);
  EXPECT_EQ(contentOf(folder_ / "relative.txt"), "here\n");
}

}  // namespace
}  // namespace puttkin::io
