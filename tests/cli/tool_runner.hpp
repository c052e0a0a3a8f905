// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Runs the `mrs` tool with a shell command line and captures its exit code, standard output and standard error.
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <sys/wait.h>

namespace mrs::testing {

struct ToolRun {
  int exit_code = -1;
  std::string out;
  std::string err;
  double seconds = 0.0;  ///< wall time of the whole command
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Runs `MRS_TOOL <arguments>` through /bin/sh (so pipes and redirections in `arguments` work).
inline ToolRun run_tool(const std::string& arguments, const std::string& before = "") {
  const auto dir = std::filesystem::temp_directory_path();
  const auto out_file = dir / ("mrs-test-out-" + std::to_string(::getpid()));
  const auto err_file = dir / ("mrs-test-err-" + std::to_string(::getpid()));
  const std::string command =
      before + std::string(MRS_TOOL) + " " + arguments + " >" + out_file.string() + " 2>" + err_file.string();
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  ToolRun run;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = slurp(out_file);
  run.err = slurp(err_file);
  std::filesystem::remove(out_file);
  std::filesystem::remove(err_file);
  return run;
}

/// A file in a fresh temporary folder, removed with the folder at the end of the test.
class TempDir {
 public:
  TempDir()
      : path_(std::filesystem::temp_directory_path() /
              ("mrs-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++))) {
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  [[nodiscard]] std::string write(const std::string& name, const std::string& contents) const {
    std::ofstream(path_ / name) << contents;
    return (path_ / name).string();
  }
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  static int& counter() {
    static int n = 0;
    return n;
  }
  std::filesystem::path path_;
};

// A rail of `length` modules along x with one module on top at its start, and the plan that slides that module
// to the far end (length - 1 moves, each frame length + 1 modules): the design's and the plan's paths in dir
// (rail.json, plan.json). Long plans for the render memory tests and the signal test.
inline std::pair<std::string, std::string> write_rail_slide(const TempDir& dir, int length) {
  std::string design = R"({"format": "mrs-design-1", "name": "rail", "modules": [)";
  for (int i = 0; i < length; ++i)
    design += "{\"id\": " + std::to_string(i) + ", \"cell\": [" + std::to_string(i) + ", 0, 0]},";
  design += "{\"id\": " + std::to_string(length) + ", \"cell\": [0, 1, 0]}]}";
  std::string plan = R"({"moves": [)";
  for (int k = 0; k + 1 < length; ++k)
    plan += std::string(k ? "," : "") + "{\"module\": " + std::to_string(length) + ", \"from\": [" + std::to_string(k) +
            ", 1, 0], \"to\": [" + std::to_string(k + 1) + ", 1, 0], \"kind\": \"slide\"}";
  plan += "], \"actions\": [";
  for (int i = 0; i < length; ++i) plan += "[" + std::to_string(i) + ", 0],";
  plan += "[" + std::to_string(length) + ", " + std::to_string(length - 1) +
          "]], \"placement\": {\"rotation\": [[1, 0, 0], "
          "[0, 1, 0], [0, 0, 1]], \"translation\": [0, 0, 0]}, \"verified\": true}";
  return {dir.write("rail.json", design), dir.write("plan.json", plan)};
}

}  // namespace mrs::testing
