// SPDX-License-Identifier: BSD-3-Clause
#include "front.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

#include "registry.hpp"

namespace mrs::cli {

namespace {

// mrs-full beside the front (the build tree: build/<preset>/cli/) or in ../libexec/mrs/ (an installed prefix).
std::filesystem::path full_tool() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  for (const auto& candidate : {self.parent_path() / "mrs-full", self.parent_path() / "../libexec/mrs/mrs-full"})
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  return {};
}

}  // namespace

void forward_unless_local(int argc, char** argv) {
  if (argc >= 2) {
    const std::string first = argv[1];
    for (const auto& command : commands())
      if (command.name == first) return;
  }
  const std::filesystem::path full = full_tool();
  if (full.empty()) {
    std::cerr << "mrs: cannot find mrs-full (the commands other than embed, generate and show) beside "
                 "this executable or in ../libexec/mrs/\n";
    std::exit(2);
  }
  ::execv(full.c_str(), argv);
  std::cerr << "mrs: cannot run " << full.string() << ": " << std::strerror(errno) << '\n';
  std::exit(2);
}

}  // namespace mrs::cli
