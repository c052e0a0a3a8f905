// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/core/atomic_file.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <random>
#include <set>
#include <streambuf>
#include <utility>

#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"
#include "mrs/core/temporary_files.hpp"

namespace mrs {
namespace {

namespace fs = std::filesystem;

// The regular files read in this process, by (device, inode), so that no output can replace one of them.
struct InputFiles {
  std::mutex mutex;
  std::set<std::pair<dev_t, ino_t>> files;
  std::string last_name;
};
InputFiles& input_files() {
  static InputFiles inputs;
  return inputs;
}

std::string errno_text(int error) { return error == 0 ? std::string("unknown error") : std::strerror(error); }

std::string fmt_wait(const std::string& what, double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", seconds);
  return what + " " + text + " s; start the other side first, or use a regular file";
}

// Writes all of `contents` to the open descriptor, retrying short writes; returns 0 or the errno of the failure.
int write_all(int fd, std::string_view contents) {
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

// The first error of a write to standard output, kept before later calls overwrite errno (0: none yet).
std::atomic<int> stdout_error{0};

// std::cout's buffer once capture_standard_output_errors() ran: the same unbuffered writes to stdout's FILE as the
// default synchronised buffer (so std::cout and fmt::print keep their order), but the errno of a failed write is
// kept for the message.
class StdoutBuffer : public std::streambuf {
 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    if (std::fputc(traits_type::to_char_type(c), stdout) == EOF) {
      keep(errno);
      return traits_type::eof();
    }
    return c;
  }
  std::streamsize xsputn(const char* data, std::streamsize n) override {
    const std::size_t written = std::fwrite(data, 1, static_cast<std::size_t>(n), stdout);
    if (written < static_cast<std::size_t>(n)) keep(errno);
    return static_cast<std::streamsize>(written);
  }
  int sync() override {
    if (std::fflush(stdout) != 0) {
      keep(errno);
      return -1;
    }
    return 0;
  }

 private:
  static void keep(int error) {
    int none = 0;
    if (error != 0) stdout_error.compare_exchange_strong(none, error);
  }
};

// Opens `path` (an existing FIFO, device or socket) for writing without blocking forever: a FIFO that no process
// reads is retried for kFifoWaitSeconds, then refused.
int open_special_for_writing(const std::string& path, int flags) {
  const auto started = std::chrono::steady_clock::now();
  for (;;) {
    const int fd = ::open(path.c_str(), flags | O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd >= 0) {
      ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);  // writes block as usual once a reader is there
      return fd;
    }
    if (errno != ENXIO) throw InputError(path, "", "cannot open the output for writing: " + errno_text(errno));
    if (std::chrono::steady_clock::now() - started > std::chrono::duration<double>(kFifoWaitSeconds)) {
      throw InputError(path, "", fmt_wait("no process opened the FIFO for reading within", kFifoWaitSeconds));
    }
    ::usleep(10'000);
  }
}

void refuse_if_input(const std::string& path, const struct stat& info) {
  auto& inputs = input_files();
  const std::lock_guard lock(inputs.mutex);
  if (inputs.files.contains({info.st_dev, info.st_ino})) {
    throw InputError(path, "", "refusing to overwrite a file this command reads as input; choose another output file");
  }
}

}  // namespace

std::string source_name(const std::string& path) { return path == "-" ? std::string("<stdin>") : path; }

void flush_standard_output() {
  std::cout.flush();
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  const int error = errno;
  if (!flushed || std::ferror(stdout) != 0 || !std::cout) {
    std::clearerr(stdout);
    std::cout.clear();
    const int kept = stdout_error.exchange(0);
    throw InputError("<stdout>", "", "cannot write the output: " + errno_text(!flushed && error != 0 ? error : kept));
  }
}

void capture_standard_output_errors() {
  // Never destroyed: std::cout is flushed once more after every static object is gone (ios_base::Init's
  // destructor, run from the last library unloaded), and a buffer with static storage would be dead by then
  // (AddressSanitizer: SEGV in ostream::flush at exit). Reachable from this pointer, so not a leak.
  static StdoutBuffer* const buffer = new StdoutBuffer;
  std::cout.rdbuf(buffer);
}

int open_output(const std::string& path, int flags, unsigned mode) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && S_ISFIFO(info.st_mode)) return open_special_for_writing(path, flags);
  const int fd = ::open(path.c_str(), flags | O_WRONLY | O_CLOEXEC, static_cast<mode_t>(mode));
  if (fd < 0) throw InputError(path, "", "cannot open the output for writing: " + errno_text(errno));
  return fd;
}

AtomicOutput::AtomicOutput(const std::string& path) : path_(path) {
  if (path == "-") return;
  if (path.empty()) throw InputError("<output>", "", "expected an output file name, found an empty one");
  struct stat info {};
  fs::path target(path);
  if (::stat(path.c_str(), &info) == 0) {
    if (S_ISDIR(info.st_mode)) throw InputError(path, "", "expected a file to write, found a directory");
    if (!S_ISREG(info.st_mode)) {  // a device, FIFO or socket: written in place, never replaced
      fd_ = open_special_for_writing(path, 0);
      return;
    }
    refuse_if_input(path, info);
    // Through a symbolic link, replace the file it points to and keep the link.
    std::error_code ignored;
    if (fs::is_symlink(fs::symlink_status(target, ignored))) target = fs::canonical(target, ignored);
  } else if (errno == ELOOP) {
    throw InputError(path, "", "is a loop of symbolic links; remove it or choose another output file");
  } else if (struct stat link{}; ::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
    throw InputError(path, "", "is a symbolic link to nothing; remove it or choose another output file");
  }
  std::random_device entropy;
  const fs::path temporary =
      target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(entropy()));
  fd_ = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd_ < 0) throw InputError(path, "", "cannot create the output file: " + errno_text(errno));
  target_ = target.string();
  temporary_ = temporary.string();
  register_temporary(temporary_);
}

AtomicOutput::~AtomicOutput() {
  if (fd_ >= 0) ::close(fd_);
  if (!temporary_.empty() && !committed_) {
    ::unlink(temporary_.c_str());
    unregister_temporary(temporary_);
  }
}

void AtomicOutput::write(std::string_view piece) {
  MRS_ASSERT(!committed_, "AtomicOutput::write after commit");
  if (fd_ < 0) {
    std::cout.write(piece.data(), static_cast<std::streamsize>(piece.size()));
    return;
  }
  if (const int error = write_all(fd_, piece); error != 0) {
    throw InputError(
        path_, "",
        (temporary_.empty() ? "cannot write the output: " : "cannot write the output file: ") + errno_text(error));
  }
}

void AtomicOutput::commit() {
  MRS_ASSERT(!committed_, "AtomicOutput::commit twice");
  if (fd_ < 0) {
    committed_ = true;
    flush_standard_output();
    return;
  }
  const int fd = std::exchange(fd_, -1);
  if (temporary_.empty()) {  // written in place
    committed_ = true;
    if (::close(fd) != 0) throw InputError(path_, "", "cannot write the output: " + errno_text(errno));
    return;
  }
  int error = 0;
  if (::fsync(fd) != 0 && errno != EINVAL) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) throw InputError(path_, "", "cannot write the output file: " + errno_text(error));
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) {
    throw InputError(path_, "", "cannot move the output file into place: " + errno_text(errno));
  }
  committed_ = true;
  unregister_temporary(temporary_);
}

void write_file_atomically(const std::string& path, std::string_view contents) {
  AtomicOutput out(path);
  out.write(contents);
  out.commit();
}

void refuse_output_onto_input(const std::string& output, std::initializer_list<std::string> inputs) {
  struct stat out {};
  if (output.empty() || output == "-" || ::stat(output.c_str(), &out) != 0 || !S_ISREG(out.st_mode)) return;
  for (const std::string& input : inputs) {
    struct stat in {};
    if (input.empty() || input == "-" || ::stat(input.c_str(), &in) != 0) continue;
    if (in.st_dev == out.st_dev && in.st_ino == out.st_ino) {
      throw InputError(output, "", "refusing to overwrite the input " + input + "; choose another output file");
    }
  }
}

std::string last_input_name() {
  auto& inputs = input_files();
  const std::lock_guard lock(inputs.mutex);
  return inputs.last_name;
}

std::string read_file(const std::string& path) {
  const std::string name = source_name(path);
  {
    auto& inputs = input_files();
    const std::lock_guard lock(inputs.mutex);
    inputs.last_name = name;
  }
  int fd = STDIN_FILENO;
  if (path == "-") {
    static std::atomic<bool> stdin_read{false};
    if (stdin_read.exchange(true)) {
      throw InputError(name, "", "standard input can be read only once; give a file for the other input");
    }
  } else {
    // Non-blocking, so that a FIFO with no writer does not block open(2) forever; see wait_for_writer.
    fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw InputError(name, "", "cannot open the file: " + errno_text(errno));
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  }
  struct stat info {};
  if (::fstat(fd, &info) == 0) {
    if (S_ISDIR(info.st_mode)) {
      if (fd != STDIN_FILENO) ::close(fd);
      throw InputError(name, "", "expected a file to read, found a directory");
    }
    if (S_ISFIFO(info.st_mode) && fd != STDIN_FILENO) {
      // Until a writer opens the FIFO, poll(2) reports nothing; a writer's data or its close ends the wait.
      struct pollfd wait {
        fd, POLLIN, 0
      };
      int ready = 0;
      do ready = ::poll(&wait, 1, static_cast<int>(kFifoWaitSeconds * 1000));
      while (ready < 0 && errno == EINTR);
      if (ready == 0) {
        ::close(fd);
        throw InputError(name, "", fmt_wait("nothing was written to the FIFO within", kFifoWaitSeconds));
      }
    }
    if (S_ISREG(info.st_mode) && fd != STDIN_FILENO) {
      auto& inputs = input_files();
      const std::lock_guard lock(inputs.mutex);
      inputs.files.insert({info.st_dev, info.st_ino});
    }
  }
  std::string text;
  std::size_t line = 1;
  std::size_t line_start = 0;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      if (fd != STDIN_FILENO) ::close(fd);
      throw InputError(name, "", "cannot read the file: " + errno_text(error));
    }
    if (n == 0) break;
    const std::string_view chunk(buffer, static_cast<std::size_t>(n));
    // Our formats are text: a NUL byte means binary data (an executable, /dev/zero), reported where it is.
    if (const auto nul = chunk.find('\0'); nul != std::string_view::npos) {
      const std::string_view before = chunk.substr(0, nul);
      const auto newlines = static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
      const std::size_t last_newline = before.rfind('\n');
      const std::size_t column =
          last_newline == std::string_view::npos ? text.size() + nul - line_start + 1 : nul - last_newline;
      if (fd != STDIN_FILENO) ::close(fd);
      throw InputError(name, "line " + std::to_string(line + newlines) + ", column " + std::to_string(column),
                       "expected text, found a NUL byte (binary data)");
    }
    for (std::size_t i = 0; i < chunk.size(); ++i)
      if (chunk[i] == '\n') {
        ++line;
        line_start = text.size() + i + 1;
      }
    if (text.size() + chunk.size() > kMaxInputBytes) {
      if (fd != STDIN_FILENO) ::close(fd);
      throw InputError(name, "", "larger than the input limit of 1 GiB");
    }
    text.append(chunk);
  }
  if (fd != STDIN_FILENO) ::close(fd);
  return text;
}

}  // namespace mrs
