// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/core/folder_output.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <utility>
#include <random>
#include <system_error>
#include <vector>

#include "mrs/core/error.hpp"
#include "mrs/core/temporary_files.hpp"

namespace mrs {
namespace {

namespace fs = std::filesystem;

std::string kind_of(const struct stat& info) {
  if (S_ISREG(info.st_mode)) return "a file";
  if (S_ISCHR(info.st_mode) || S_ISBLK(info.st_mode)) return "a device";
  if (S_ISFIFO(info.st_mode)) return "a FIFO";
  if (S_ISSOCK(info.st_mode)) return "a socket";
  return "something that is not a folder";
}

// Every (temporary folder, target) this process made, kept after the FolderOutput is gone: the error that unwound
// it is printed afterwards. A process makes a handful.
std::mutex& made_mutex() {
  static std::mutex m;
  return m;
}
std::vector<std::pair<std::string, std::string>>& made() {
  static std::vector<std::pair<std::string, std::string>> folders;
  return folders;
}

}  // namespace

std::string as_published(std::string text) {
  const std::lock_guard<std::mutex> lock(made_mutex());
  for (const auto& [temporary, target] : made()) {
    for (std::size_t at = text.find(temporary); at != std::string::npos;
         at = text.find(temporary, at + target.size())) {
      text.replace(at, temporary.size(), target);
    }
  }
  return text;
}

FolderOutput::FolderOutput(const std::string& target) : target_(target) {
  if (target.empty()) throw InputError("<output>", "", "expected an output folder name, found an empty one");
  struct stat info {};
  if (::stat(target.c_str(), &info) == 0) {
    if (!S_ISDIR(info.st_mode)) throw InputError(target, "", "expected a folder to write into, found " + kind_of(info));
  } else if (errno != ENOENT) {
    throw InputError(target, "", std::string("cannot use the output folder: ") + std::strerror(errno));
  } else {
    struct stat link {};
    if (::lstat(target.c_str(), &link) == 0) {  // a dangling symbolic link: writing through it would surprise
      throw InputError(target, "", "expected a folder to write into, found a symbolic link to nothing");
    }
  }
  fs::path where(target);
  if (where.filename().empty()) where = where.parent_path();  // "out/" names the folder "out"
  std::random_device entropy;
  temporary_ = where.parent_path() / ("." + where.filename().string() + ".tmp-" + std::to_string(entropy()));
  if (::mkdir(temporary_.c_str(), 0777) != 0) {
    throw InputError(target, "", std::string("cannot create the output folder beside it: ") + std::strerror(errno));
  }
  register_temporary(temporary_.string());
  fs::path shown(target);
  if (shown.filename().empty()) shown = shown.parent_path();
  const std::lock_guard<std::mutex> lock(made_mutex());
  made().emplace_back(temporary_.string(), shown.string());
}

FolderOutput::~FolderOutput() {
  if (published_) return;
  std::error_code ignored;
  fs::remove_all(temporary_, ignored);
  unregister_temporary(temporary_.string());
}

void FolderOutput::publish(const std::string& last) {
  const auto fail = [&](const std::string& what, std::error_code error) {
    throw InputError(target_, "", what + ": " + error.message());
  };
  std::error_code error;
  if (!fs::exists(target_, error)) {
    if (::rename(temporary_.c_str(), target_.c_str()) != 0)
      fail("cannot move the output folder into place", std::error_code(errno, std::generic_category()));
  } else {
    std::vector<fs::path> entries;
    for (const auto& entry : fs::directory_iterator(temporary_, error)) entries.push_back(entry.path());
    if (error) fail("cannot list the temporary folder", error);
    std::stable_partition(entries.begin(), entries.end(), [&](const fs::path& p) { return p.filename() != last; });
    // Everything that could refuse a rename is checked before the first one, so that a refusal moves nothing.
    for (const fs::path& from : entries) {
      const fs::path to = fs::path(target_) / from.filename();
      if (fs::is_directory(to, error) && !fs::is_directory(from, error))
        throw InputError(target_, "", "cannot replace the folder " + from.filename().string() + " in it by a file");
    }
    for (const fs::path& from : entries) {
      const fs::path to = fs::path(target_) / from.filename();
      if (fs::is_directory(from) && fs::is_directory(to)) fs::remove_all(to, error);
      if (::rename(from.c_str(), to.c_str()) != 0)
        fail("cannot move " + from.filename().string() + " into place",
             std::error_code(errno, std::generic_category()));
    }
    fs::remove_all(temporary_, error);
  }
  published_ = true;
  unregister_temporary(temporary_.string());
}

}  // namespace mrs
