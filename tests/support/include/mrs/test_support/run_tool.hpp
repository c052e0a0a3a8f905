// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Runs a command-line tool (the built `mrs`) through /bin/sh and returns its exit code with standard output and
// standard error together, for tests that check what a user sees.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace mrs::test_support {

struct ToolOutcome {
  int code = -1;       ///< the exit code, or -1 if the tool did not exit normally
  std::string output;  ///< standard output and standard error together
};

inline ToolOutcome run_tool(const std::string& binary, const std::string& arguments) {
  const std::string command = binary + " " + arguments + " 2>&1";
  ToolOutcome outcome;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return outcome;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) outcome.output += buffer.data();
  const int status = pclose(pipe);
  outcome.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

}  // namespace mrs::test_support
