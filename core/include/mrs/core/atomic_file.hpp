// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Reading input files and writing output files safely: nothing half-written is ever left under the final name,
/// a device or FIFO is written in place (never replaced), a directory is refused, and no command overwrites a file
/// it read as input.

#include <cstddef>
#include <string>
#include <string_view>
#include <initializer_list>

namespace mrs {

/// The largest input mrs reads (1 GiB); a larger file or stream is refused with an InputError.
inline constexpr std::size_t kMaxInputBytes = std::size_t{1} << 30;

/// How long a reader waits for a FIFO's writer, and a writer for its reader, before refusing it (both blocked forever
/// in open(2)).
inline constexpr double kFifoWaitSeconds = 5.0;

/// Writes `contents` to `path`:
/// - a regular file (or a new name) is replaced atomically: written to a temporary file beside it, flushed, then
///   renamed over it (through a symbolic link, the file it points to is replaced and the link kept);
/// - an existing device, FIFO or socket (e.g. /dev/null, /dev/stdout) is written in place, never replaced (a FIFO
///   that no process opens for reading within kFifoWaitSeconds is refused);
/// - a symbolic link to nothing, or a loop of them, is refused (never replaced by a file);
/// - the temporary file is removed on SIGINT/SIGTERM/SIGHUP (temporary_files.hpp);
/// - a directory is refused; a regular file that this process read as input (see read_file) is refused;
/// - `-` writes to standard output and flushes it.
/// Every failure (including a full disk or a closed pipe) throws mrs::InputError naming `path` (`<stdout>` for `-`);
/// `path` is then either untouched or complete.
void write_file_atomically(const std::string& path, std::string_view contents);

/// write_file_atomically in pieces, for outputs too large to hold (`mrs render --plan`): the same rules for every kind
/// of `path`, checked when it is constructed; write() appends (to the temporary file, the device, or standard output),
/// commit() flushes and renames the temporary file into place. Destroyed without commit() (an exception on the way),
/// the temporary file is removed and `path` is untouched. Every failure throws mrs::InputError naming `path`. Memory:
/// none beyond the pieces given.
class AtomicOutput {
 public:
  explicit AtomicOutput(const std::string& path);
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  ~AtomicOutput();
  /// Appends `piece`. Precondition: commit() was not called.
  void write(std::string_view piece);
  /// Makes the output whole under its name (a regular file) or flushes it (standard output, a device).
  void commit();

 private:
  std::string path_;       // as given, for messages
  std::string target_;     // the regular file replaced (a symbolic link resolved)
  std::string temporary_;  // the hidden file beside it; empty when writing in place or to standard output
  int fd_ = -1;            // -1 for standard output
  bool committed_ = false;
};

/// Reads a whole text file (`-` reads standard input, named `<stdin>` in messages). Throws mrs::InputError naming
/// the file when it cannot be read, is a directory, holds a NUL byte (binary data: the position is given) or is
/// larger than kMaxInputBytes, and a FIFO to which nothing is written within kFifoWaitSeconds. Remembers a regular file
/// so that write_file_atomically will not overwrite it.
[[nodiscard]] std::string read_file(const std::string& path);

/// The name of `path` in messages: `<stdin>` for `-`, else the path as given.
[[nodiscard]] std::string source_name(const std::string& path);

/// Throws mrs::InputError when `output` names the same existing regular file as any of `inputs` (compared by
/// device and inode, so other spellings and hard links count). Commands call it before any work so that a clash is
/// reported before anything is printed; `-` and paths that do not exist yet never clash.
void refuse_output_onto_input(const std::string& output, std::initializer_list<std::string> inputs);

/// The name of the last input read_file() opened (`<stdin>` for `-`), empty before the first: the tool names it
/// when it runs out of memory.
[[nodiscard]] std::string last_input_name();

/// Opens `path` for writing with `flags` (O_APPEND, O_CREAT, ...) and `mode`; a FIFO without a reader is waited
/// for kFifoWaitSeconds, then refused. Throws mrs::InputError naming `path`.
[[nodiscard]] int open_output(const std::string& path, int flags, unsigned mode = 0644);

/// Routes std::cout through a buffer that keeps the errno of a failed write, so that flush_standard_output()
/// says why output was lost ("No space left on device", not "unknown error"). Called once at the start of main.
void capture_standard_output_errors();

/// Flushes standard output and throws mrs::InputError (`<stdout>`) if anything written to it was lost.
void flush_standard_output();

}  // namespace mrs
