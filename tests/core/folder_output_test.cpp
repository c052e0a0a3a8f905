// SPDX-License-Identifier: BSD-3-Clause
// Folder outputs appear whole or not at all, and temporary files do not outlive SIGTERM.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/core/folder_output.hpp"
#include "mrs/core/json_reader.hpp"
#include "mrs/core/temporary_files.hpp"

namespace mrs {
namespace {

namespace fs = std::filesystem;

struct Folder {
  fs::path path = fs::temp_directory_path() / ("mrs-folder-test-" + std::to_string(::getpid()) + "-" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Folder() { fs::create_directories(path); }
  ~Folder() { fs::remove_all(path); }
};

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(FolderOutput, NothingAppearsUntilPublishAndAllAppearsThen) {
  Folder f;
  const std::string target = (f.path / "report").string();
  {
    FolderOutput out(target);
    write_file_atomically((out.path() / "a.svg").string(), "a");
    write_file_atomically((out.path() / "report.md").string(), "r");
    EXPECT_FALSE(fs::exists(target));
    out.publish();
  }
  EXPECT_TRUE(fs::exists(f.path / "report" / "a.svg"));
  EXPECT_TRUE(fs::exists(f.path / "report" / "report.md"));
  EXPECT_EQ(entries(f.path), 1U);  // no temporary folder left
}

TEST(FolderOutput, AnAbandonedOutputLeavesNothing) {
  Folder f;
  {
    FolderOutput out((f.path / "report").string());
    write_file_atomically((out.path() / "a.svg").string(), "a");
  }
  EXPECT_EQ(entries(f.path), 0U);
}

TEST(FolderOutput, IntoAnExistingFolderOtherFilesAreKept) {
  Folder f;
  fs::create_directories(f.path / "report");
  std::ofstream(f.path / "report" / "mine.txt") << "keep";
  FolderOutput out((f.path / "report").string());
  write_file_atomically((out.path() / "report.md").string(), "r");
  out.publish();
  EXPECT_TRUE(fs::exists(f.path / "report" / "mine.txt"));
  EXPECT_TRUE(fs::exists(f.path / "report" / "report.md"));
}

TEST(FolderOutput, AnErrorWhileWritingNamesTheFolderAskedForNotTheTemporaryOne) {
  Folder f;
  const std::string target = (f.path / "report").string();
  std::string message;
  try {
    FolderOutput out(target + "/");
    throw InputError((out.path() / "figure.svg").string(), "", "cannot write the output file: No space left on device");
  } catch (const InputError& e) {
    message = as_published(e.what());
  }
  EXPECT_EQ(message.find(".report.tmp-"), std::string::npos) << message;
  EXPECT_NE(message.find(target + "/figure.svg: cannot write"), std::string::npos) << message;
  EXPECT_EQ(as_published("nothing to replace"), "nothing to replace");
}

TEST(FolderOutput, AFileADeviceAndALinkLoopAreRefused) {
  Folder f;
  std::ofstream(f.path / "file") << "x";
  fs::create_symlink(f.path / "b", f.path / "a");
  fs::create_symlink(f.path / "a", f.path / "b");
  for (const fs::path& p : {f.path / "file", fs::path("/dev/null"), f.path / "a"})
    EXPECT_THROW(FolderOutput{p.string()}, InputError) << p;
}

// Before: SIGTERM during an atomic write left a hidden temporary file of several MB beside the target.
TEST(TemporaryFiles, SigtermRemovesRegisteredFilesAndFolders) {
  Folder f;
  const fs::path file = f.path / ".out.tmp-1";
  const fs::path dir = f.path / ".report.tmp-2";
  const pid_t child = ::fork();
  if (child == 0) {
    std::ofstream(file) << "partial";
    fs::create_directories(dir / "sub");
    std::ofstream(dir / "sub" / "a.svg") << "a";
    register_temporary(file.string());
    register_temporary(dir.string());
    ::raise(SIGTERM);
    ::_exit(0);  // not reached: the handler ends the process by the signal
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(dir));
}

// Before: nlohmann's parser skipped a second mark silently.
TEST(ByteOrderMark, OneIsAcceptedTwoAreRefused) {
  EXPECT_NO_THROW((void)parse_json("\xEF\xBB\xBF{}", "f.json"));
  EXPECT_THROW((void)parse_json("\xEF\xBB\xBF\xEF\xBB\xBF{}", "f.json"), InputError);
}

}  // namespace
}  // namespace mrs
