// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"

namespace mrs {
namespace {

namespace fs = std::filesystem;

struct Folder {
  fs::path path = fs::temp_directory_path() / ("mrs-core-test-" + std::to_string(::getpid()) + "-" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Folder() { fs::create_directories(path); }
  ~Folder() { fs::remove_all(path); }
  [[nodiscard]] std::string file(const std::string& name) const { return (path / name).string(); }
};

std::string contents(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string error_of(const auto& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// For render --plan, which streams its SVG: pieces appended, nothing under the name until commit, and an output
// abandoned on the way (an exception) leaves the old file and no temporary. First in the file: the inputs other tests
// read are remembered by inode, and a later file may get a freed one.
TEST(AtomicOutput, PutsThePiecesInPlaceOnlyOnCommit) {
  Folder folder;
  const auto path = folder.file("out.txt");
  write_file_atomically(path, "old");
  {
    AtomicOutput out(path);
    out.write("new ");
    out.write("text");
    EXPECT_EQ(contents(path), "old");
  }
  EXPECT_EQ(contents(path), "old");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder.path)) ++entries;
  EXPECT_EQ(entries, 1U);
  AtomicOutput out(path);
  out.write("new ");
  out.write("text");
  out.commit();
  EXPECT_EQ(contents(path), "new text");
}

TEST(AtomicOutput, AFullDeviceIsAnErrorNamingIt) {
  if (!fs::exists("/dev/full")) GTEST_SKIP();
  const std::string error = error_of([] {
    AtomicOutput out("/dev/full");
    out.write(std::string(1 << 16, 'x'));
    out.commit();
  });
  EXPECT_NE(error.find("/dev/full"), std::string::npos) << error;
  EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
}

TEST(WriteFileAtomically, ReplacesARegularFileAndLeavesNoTemporary) {
  Folder folder;
  const auto path = folder.file("out.txt");
  write_file_atomically(path, "first");
  write_file_atomically(path, "second");
  EXPECT_EQ(contents(path), "second");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder.path)) ++entries;
  EXPECT_EQ(entries, 1U);
}

TEST(WriteFileAtomically, RefusesADirectory) {
  Folder folder;
  EXPECT_EQ(error_of([&] { write_file_atomically(folder.path.string(), "x"); }),
            folder.path.string() + ": expected a file to write, found a directory");
}

TEST(WriteFileAtomically, WritesAFifoInPlace) {
  Folder folder;
  const auto fifo = folder.file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A reader on the other end (opened non-blocking first, so that the writer's open does not wait forever).
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  write_file_atomically(fifo, "through the pipe");
  char buffer[64] = {};
  const auto n = ::read(reader, buffer, sizeof buffer);
  ::close(reader);
  EXPECT_EQ(std::string(buffer, static_cast<std::size_t>(n > 0 ? n : 0)), "through the pipe");
  struct stat info {};
  ASSERT_EQ(::lstat(fifo.c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode)) << "the FIFO was replaced";
}

TEST(WriteFileAtomically, AFullDeviceIsAnError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP();
  EXPECT_EQ(error_of([] { write_file_atomically("/dev/full", "x"); }),
            "/dev/full: cannot write the output: No space left on device");
}

TEST(WriteFileAtomically, RefusesToReplaceAFileThatWasReadAsInput) {
  Folder folder;
  const auto path = folder.file("input.json");
  write_file_atomically(path, "{}");
  (void)read_file(path);
  EXPECT_NE(error_of([&] { write_file_atomically(path, "gone"); }).find("refusing to overwrite"), std::string::npos);
  EXPECT_EQ(contents(path), "{}");
}

TEST(ReadFile, RefusesADirectoryAndBinaryData) {
  Folder folder;
  EXPECT_EQ(error_of([&] { (void)read_file(folder.path.string()); }),
            folder.path.string() + ": expected a file to read, found a directory");
  const auto binary = folder.file("binary");
  write_file_atomically(binary, std::string("ab\ncd\0ef", 8));
  EXPECT_EQ(error_of([&] { (void)read_file(binary); }),
            binary + ": line 2, column 3: expected text, found a NUL byte (binary data)");
  EXPECT_EQ(error_of([] { (void)read_file("/dev/zero"); }),
            "/dev/zero: line 1, column 1: expected text, found a NUL byte (binary data)");
}

TEST(RefuseOutputOntoInput, ComparesFilesNotSpellings) {
  Folder folder;
  const auto path = folder.file("a.json");
  write_file_atomically(path, "{}");
  EXPECT_NE(error_of([&] { refuse_output_onto_input(folder.path.string() + "/./a.json", {"-", path}); }), "(no error)");
  EXPECT_EQ(error_of([&] { refuse_output_onto_input(folder.file("b.json"), {path}); }), "(no error)");
  EXPECT_EQ(error_of([&] { refuse_output_onto_input("-", {path}); }), "(no error)");
}

}  // namespace
}  // namespace mrs
