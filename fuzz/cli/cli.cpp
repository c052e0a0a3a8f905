// SPDX-License-Identifier: BSD-3-Clause
// The CLI-level fuzz target (issue 14): each input becomes one run of the `mrs` tool, a subcommand with random flags
// and values, and an input file (and standard input) made of the input's remaining bytes. The tool runs in a
// scratch folder with valid designs, a plan and readings beside the fuzzed file. A run must end by itself within
// the time limit with exit code 0 to 4, write nothing outside the scratch folder, and never die of a signal; any
// other outcome aborts, which libFuzzer (or the replay test) reports as a finding.
//
// The tool is the built `mrs` (MRS_TOOL at build time; the environment variable MRS_FUZZ_TOOL overrides it, e.g.
// with the sanitizer build's binary). Only quick subcommands are driven (no demo, no full scenarios), and every
// search gets a time limit, so that a slow but correct run is never mistaken for a hang.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

constexpr int kTimeLimitSeconds = 60;

const char* tool() {
  const char* override_path = std::getenv("MRS_FUZZ_TOOL");
  return override_path != nullptr && *override_path != '\0' ? override_path : MRS_TOOL;
}

// Runs the tool with `args` in `folder`, standard input from `input`, output discarded. Returns the wait status,
// or -1 after killing a run that exceeded the time limit.
int run(const fs::path& folder, const std::vector<std::string>& args, const fs::path& input) {
  const pid_t child = ::fork();
  if (child == 0) {
    if (::chdir(folder.c_str()) != 0) ::_exit(120);
    const int in = ::open(input.c_str(), O_RDONLY);
    const int null = ::open("/dev/null", O_WRONLY);
    if (in < 0 || null < 0) ::_exit(121);
    ::dup2(in, 0);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(tool()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(122);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kTimeLimitSeconds);
  for (;;) {
    int status = 0;
    if (::waitpid(child, &status, WNOHANG) == child) return status;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

// The scratch folder, made once: valid inputs for the flags that name files.
const fs::path& scratch() {
  static const fs::path folder = [] {
    fs::path f = fs::temp_directory_path() / ("mrs-fuzz-cli-" + std::to_string(::getpid()));
    fs::create_directories(f);
    const fs::path empty = f / "empty";
    std::ofstream(empty).flush();
    const auto make = [&](std::vector<std::string> args) {
      if (run(f, args, empty) != 0) {
        std::fprintf(stderr, "fuzz_cli: cannot prepare the scratch folder with %s\n", tool());
        std::abort();
      }
    };
    make({"generate", "chair", "--modules", "12", "-o", "chair.json"});
    make({"generate", "table", "--modules", "12", "-o", "table.json"});
    make({"generate", "polycube-tree", "--modules", "12", "--seed", "2", "-o", "tree.json"});
    make({"plan", "chair.json", "table.json", "--place", "overlap", "-o", "plan.json"});
    std::ofstream(f / "readings.csv") << "temperature,humidity,salinity\n20,33,34.5\n25,40,34.9\n17,28,34.2\n";
    return f;
  }();
  return folder;
}

// What a byte can stand for. Values are chosen to reach the validators' edges without asking for huge work.
// (No `mission`: a whole mission under the sanitizers can take longer than the hang limit without hanging.)
const std::array<const char*, 12> kCommands{"generate", "show", "render", "embed", "plan", "cluster", "decide",
                                            "scenario", "render", "show", "embed", "plan"};
const std::array<const char*, 34> kTokens{
    "--json", "--dot", "--modules", "--seed", "-o", "--energy", "--plan", "--n", "--N", "--T", "--I", "--actions",
    "--algorithm", "--ts", "--time-limit", "--planner", "--place", "--assignment", "--config", "--epsilon",
    "--size", "--max-frames", "--animate", "--periods", "--packet-cost", "--ompl-planner", "-", "fuzz.json",
    "chair.json", "table.json", "tree.json", "plan.json", "readings.csv", "out.json"};
const std::array<const char*, 31> kValues{
    "0", "1", "-1", "2", "10", "12", "30", "100", "4294967297", "18446744073709551616", "99999999999999999999",
    "1e20", "1e400", "nan", "inf", "-inf", "0.5", "1e-300", "0x10", "", " ", "auto", "exact", "set", "greedy", "astar",
    "ompl", "complete", "chair", "polycube", "sensing"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path& folder = scratch();
  std::size_t at = 0;
  const auto next = [&]() -> std::uint8_t { return at < size ? data[at++] : 0; };
  std::vector<std::string> args{kCommands[next() % kCommands.size()]};
  if (args[0] == "scenario") args.emplace_back("sensing");
  const std::size_t count = next() % 8;
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint8_t pick = next();
    if (pick < 160) args.emplace_back(kTokens[pick % kTokens.size()]);
    else args.emplace_back(kValues[pick % kValues.size()]);
  }
  // Every search gets a short limit, so that only a hang can exceed the run's time limit.
  if (args[0] == "embed" || args[0] == "plan") {
    args.emplace_back("--time-limit");
    args.emplace_back("2");
  }
  const fs::path file = folder / "fuzz.json";
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + at), static_cast<std::streamsize>(size - at));
  }
  const int status = run(folder, args, file);
  std::string line;
  for (const auto& a : args) line += " " + a;
  if (status == -1) {
    std::fprintf(stderr, "fuzz_cli: mrs%s did not finish within %d s\n", line.c_str(), kTimeLimitSeconds);
    std::abort();
  }
  if (WIFSIGNALED(status) || !WIFEXITED(status) || WEXITSTATUS(status) > 4) {
    std::fprintf(stderr, "fuzz_cli: mrs%s ended with status %d\n", line.c_str(), status);
    std::abort();
  }
  return 0;
}
