// SPDX-License-Identifier: BSD-3-Clause
// The registry is a fixed array of path buffers guarded by per-slot atomic flags, so that the signal handler reads
// it without locks or allocation. Folders are removed with openat/getdents64/unlinkat, which are system calls and
// so async-signal-safe (opendir and std::filesystem allocate).
#include "mrs/core/temporary_files.hpp"

#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <mutex>

namespace mrs {
namespace {

constexpr std::size_t kSlots = 64;
constexpr std::size_t kPathBytes = 4096;

struct Slot {
  std::atomic<bool> used{false};
  std::array<char, kPathBytes> path{};
};
std::array<Slot, kSlots> slots;
std::mutex registry_mutex;  // registration only; the handler never takes it

// Removes `name` under the directory `parent`: a file, or a folder with what it holds (at most `depth` levels).
void remove_tree(int parent, const char* name, int depth) {
  if (::unlinkat(parent, name, 0) == 0) return;
  if (depth <= 0) return;
  const int fd = ::openat(parent, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
#if defined(SYS_getdents64)
  struct Entry {
    std::uint64_t ino;
    std::int64_t off;
    unsigned short reclen;
    unsigned char type;
    char name[1];
  };
  alignas(8) char buffer[8192];
  // Entries removed while reading may shift the listing: read again from the start until only . and .. are left.
  for (int pass = 0; pass < 64; ++pass) {
    ::lseek(fd, 0, SEEK_SET);
    bool removed_any = false;
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
      if (n <= 0) break;
      for (long at = 0; at < n;) {
        const auto* entry = reinterpret_cast<const Entry*>(buffer + at);
        at += entry->reclen;
        if (std::strcmp(entry->name, ".") == 0 || std::strcmp(entry->name, "..") == 0) continue;
        remove_tree(fd, entry->name, depth - 1);
        removed_any = true;
      }
    }
    if (!removed_any) break;
  }
#endif
  ::close(fd);
  ::unlinkat(parent, name, AT_REMOVEDIR);
}

void remove_temporaries_and_reraise(int signal_number) {
  for (Slot& slot : slots)
    if (slot.used.load(std::memory_order_acquire)) remove_tree(AT_FDCWD, slot.path.data(), 8);
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

void install_handlers() {
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    ::sigaction(s, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;  // e.g. nohup: an ignored signal stays ignored
    struct sigaction action {};
    action.sa_handler = remove_temporaries_and_reraise;
    sigemptyset(&action.sa_mask);
    ::sigaction(s, &action, nullptr);
  }
}

}  // namespace

void register_temporary(const std::string& path) {
  if (path.empty() || path.size() >= kPathBytes) return;
  static std::once_flag installed;
  std::call_once(installed, install_handlers);
  const std::lock_guard lock(registry_mutex);
  for (Slot& slot : slots) {
    if (slot.used.load(std::memory_order_relaxed)) continue;
    std::memcpy(slot.path.data(), path.c_str(), path.size() + 1);
    slot.used.store(true, std::memory_order_release);
    return;
  }
}

void unregister_temporary(const std::string& path) {
  const std::lock_guard lock(registry_mutex);
  for (Slot& slot : slots) {
    if (slot.used.load(std::memory_order_relaxed) && path == slot.path.data()) {
      slot.used.store(false, std::memory_order_release);
      return;
    }
  }
}

}  // namespace mrs
