// SPDX-License-Identifier: BSD-3-Clause
// Every command line shown in README.md and the layer READMEs runs: lines of fenced code blocks that start with `mrs `
// or `$ mrs ` are run in order, in one temporary folder per README, so that a file one line writes is there for the
// next. A line succeeds when it exits 0, or 1 for a question answered no (embed). `mrs demo` runs with --quick (the
// full demo is the README's main job, not a test).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tool_runner.hpp"

namespace mrs::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> command_lines(const fs::path& readme) {
  std::ifstream in(readme);
  std::vector<std::string> lines;
  bool in_block = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) {
      in_block = !in_block;
      continue;
    }
    if (!in_block) continue;
    if (line.rfind("$ ", 0) == 0) line = line.substr(2);
    if (line.rfind("mrs ", 0) != 0) continue;
    // A trailing comment is prose; `# ...` after the command is cut (none of our commands has a '#').
    if (const auto hash = line.find(" #"); hash != std::string::npos) line = line.substr(0, hash);
    lines.push_back(line);
  }
  return lines;
}

// Runs `line` with every `mrs` word replaced by the built tool, docs/ paths pointing into the source tree.
ToolRun run_line(std::string line, const fs::path& folder) {
  std::string command;
  std::istringstream words(line);
  for (std::string word; words >> word;) {
    if (word == "mrs") word = MRS_TOOL;
    if (word.rfind("docs/", 0) == 0) word = std::string(MRS_SOURCE_DIR) + "/" + word;
    command += (command.empty() ? "" : " ") + word;
  }
  if (command.find(" demo") != std::string::npos) command += " --quick";
  ToolRun run;
  // A brace group, so that a redirection the line makes itself (`> plan.json`) still applies to it.
  const std::string shell = "cd " + folder.string() + " && { " + command + " ; } >out.txt 2>err.txt";
  const int status = std::system(shell.c_str());
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = slurp(folder / "out.txt");
  run.err = slurp(folder / "err.txt");
  return run;
}

// README.md and every layer's README (any folder's README.md beside a CMakeLists.txt).
std::vector<fs::path> readmes() {
  std::vector<fs::path> found{fs::path(MRS_SOURCE_DIR) / "README.md"};
  for (const auto& entry : fs::directory_iterator(MRS_SOURCE_DIR)) {
    if (entry.is_directory() && fs::exists(entry.path() / "README.md") && fs::exists(entry.path() / "CMakeLists.txt"))
      found.push_back(entry.path() / "README.md");
  }
  return found;
}

TEST(ReadmeCommands, EveryShownCommandLineRuns) {
  std::size_t ran = 0;
  for (const fs::path& readme : readmes()) {
    const auto lines = command_lines(readme);
    TempDir dir;
    for (const std::string& line : lines) {
      const ToolRun run = run_line(line, dir.path());
      ++ran;
      const bool answered = run.exit_code == 0 || (run.exit_code == 1 && line.find("mrs embed") == 0);
      EXPECT_TRUE(answered) << readme << ": `" << line << "` exited " << run.exit_code << ": " << run.err;
    }
  }
  EXPECT_GE(ran, 15U) << "the READMEs show fewer command lines than expected: is the block syntax still ```?";
}

}  // namespace
}  // namespace mrs::testing
