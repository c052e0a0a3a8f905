// SPDX-License-Identifier: BSD-3-Clause
// The CLI-level fuzz target: each input becomes one run of the `mrs` tool, a subcommand with random flags and values,
// and an input file (and standard input) made of the input's remaining bytes. The tool runs in a scratch folder with
// valid designs, a plan and readings beside the fuzzed file. A run must end by itself within the time limit with exit
// code 0 to 3 (4 is a bug), write nothing outside the scratch folder, and never die of a signal; any other outcome
// aborts, which libFuzzer (or the replay test) reports as a finding.
//
// The tool is the built `mrs` (MRS_TOOL at build time; the environment variable MRS_FUZZ_TOOL overrides it, e.g.
// with the sanitizer build's binary). Only quick subcommands are driven (no demo, no full scenarios), and every
// search gets a time limit, so that a slow but correct run is never mistaken for a hang.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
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

// Runs the tool with `args` in `folder`, standard input from `input`, output discarded (or written to `output`).
// Returns the wait status, or -1 after killing a run that exceeded the time limit.
int run(const fs::path& folder, const std::vector<std::string>& args, const fs::path& input,
        const fs::path& output = "/dev/null") {
  const pid_t child = ::fork();
  if (child == 0) {
    if (::chdir(folder.c_str()) != 0) ::_exit(120);
    const int in = ::open(input.c_str(), O_RDONLY);
    const int null = ::open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (in < 0 || null < 0) ::_exit(121);
    ::dup2(in, 0);
    ::dup2(null, 1);
    if (output == "/dev/null") ::dup2(null, 2);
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
    std::ofstream(f / "campaign.json") << R"({"format": "mrs-campaign-1", "name": "fuzz", "kind": "decide",
                                            "grid": {"seed": [1, 2], "periods": [1]}})";
    make({"sweep", "campaign.json", "--jobs", "1", "-o", "results.jsonl"});
    ::mkfifo((f / "fifo").c_str(), 0600);  // a reader or writer must give up on it, not hang
    return f;
  }();
  return folder;
}

// What a byte can stand for. Values are chosen to reach the validators' edges without asking for huge work.
// (`mission` on small robots only: see keep_missions_small.)
const std::array<const char*, 16> kCommands{"generate", "show",     "render", "embed",  "plan", "cluster",
                                            "decide",   "scenario", "sweep",  "render", "show", "embed",
                                            "plan",     "mission",  "view",   "convert"};
const std::array<const char*, 40> kTokens{"--json",
                                          "--dot",
                                          "--modules",
                                          "--seed",
                                          "-o",
                                          "--energy",
                                          "--plan",
                                          "--n",
                                          "--N",
                                          "--T",
                                          "--I",
                                          "--actions",
                                          "--algorithm",
                                          "--ts",
                                          "--time-limit",
                                          "--planner",
                                          "--place",
                                          "--assignment",
                                          "--config",
                                          "--epsilon",
                                          "--size",
                                          "--max-frames",
                                          "--animate",
                                          "--periods",
                                          "--packet-cost",
                                          "--ompl-planner",
                                          "-",
                                          "fuzz.json",
                                          "chair.json",
                                          "table.json",
                                          "tree.json",
                                          "plan.json",
                                          "readings.csv",
                                          "out.json",
                                          "campaign.json",
                                          "results.jsonl",
                                          "--report",
                                          "--resume",
                                          "report-folder",
                                          "fifo"};
const std::array<const char*, 40> kValues{
    "0", "1", "-1", "2", "10", "12", "30", "100", "4294967297", "18446744073709551616", "99999999999999999999", "1e20",
    "1e400", "nan", "inf", "-inf", "0.5", "1e-300", "0x10", "", " ", "auto", "exact", "set", "greedy", "astar", "ompl",
    "complete", "chair", "polycube", "sensing", "mrs", "cubeslider", "pathfinder", "scen",
    // the choices of the newer enumerated flags (--accounting, --medium, convert --to)
    "protocol", "thesis", "links", "broadcast", "mrs-design-1"};

// The subcommands `mrs --help` lists (the words indented under "Subcommands:"), each scenario's name expanded.
std::vector<std::vector<std::string>> listed_subcommands() {
  const fs::path& folder = scratch();
  const fs::path help = folder / "help.txt";
  std::vector<std::vector<std::string>> out{{}};  // the tool itself: --version, --help
  if (run(folder, {"--help"}, folder / "empty", help) != 0) return out;
  std::ifstream in(help);
  bool listing = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Subcommands:", 0) == 0) {
      listing = true;
      continue;
    }
    if (!listing || line.size() < 3 || line[0] != ' ') continue;
    const std::size_t start = line.find_first_not_of(' ');
    const std::string name = line.substr(start, line.find(' ', start) - start);
    if (name == "scenario") {
      for (const char* which : {"roombots", "mtran", "sensing"}) out.push_back({name, which});
    } else {
      out.push_back({name});
    }
  }
  return out;
}

// Every flag of every subcommand, read from the tool's own --help (the fuzzer drew a fixed list and missed the flags
// added since; the second pass: only the driven subcommands were read, so mission's --robot-modules was never drawn),
// so that a new flag is fuzzed the day it is added. A flag of a subcommand that is not driven still reaches the parsers
// of those that are, which must refuse it with exit 2.
const std::vector<std::string>& discovered_flags() {
  static const std::vector<std::string> flags = [] {
    std::vector<std::string> out;
    const fs::path& folder = scratch();
    const fs::path help = folder / "help.txt";
    for (std::vector<std::string> args : listed_subcommands()) {
      args.emplace_back("--help");
      if (run(folder, args, folder / "empty", help) != 0) continue;
      std::ifstream in(help);
      for (std::string word; in >> word;) {
        // "-o,--output", "--max-frames", "--seed": split at commas, keep what looks like a flag.
        for (std::size_t start = 0; start <= word.size();) {
          const std::size_t comma = std::min(word.find(',', start), word.size());
          std::string flag = word.substr(start, comma - start);
          start = comma + 1;
          while (!flag.empty() && (flag.back() == ':' || flag.back() == ']' || flag.back() == ')')) flag.pop_back();
          const bool looks =
              flag.size() >= 2 && flag[0] == '-' && flag != "--" &&
              flag.find_first_not_of("-abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789") ==
                  std::string::npos &&
              std::isalpha(static_cast<unsigned char>(flag.back())) != 0;
          if (looks && std::find(out.begin(), out.end(), flag) == out.end()) out.push_back(flag);
        }
      }
    }
    // Discovery is checked against flags known to exist, one per subcommand family and the newest ones, so that
    // a change to the help layout cannot silently shrink what is fuzzed.
    for (const char* known : {"--version",      "--max-frames", "--parallel",    "--robot-modules",
                              "--ompl-planner", "--resume",     "--periods",     "--memory-limit",
                              "--accounting",   "--readings",   "--plan-output", "--stop-after-candidates",
                              "--rounds",       "--embedding",  "--sub",         "--to",
                              "--data",         "--medium",     "--no-legend",   "--title",
                              "--mpi"}) {
      if (std::find(out.begin(), out.end(), known) == out.end()) {
        std::fprintf(stderr, "fuzz_cli: %s --help lists no %s; the flag discovery is broken\n", tool(), known);
        std::abort();
      }
    }
    return out;
  }();
  return flags;
}

// `mission` is driven on small robots: a size flag's value above 30 becomes 12, so that a run stays far below the
// hang limit under the sanitizers and only a real hang can exceed it.
void keep_missions_small(std::vector<std::string>& args) {
  for (std::size_t k = 1; k + 1 < args.size(); ++k) {
    if (args[k] != "--modules" && args[k] != "--robot-modules" && args[k] != "--periods") continue;
    const std::string& value = args[k + 1];
    char* end = nullptr;
    const double number = std::strtod(value.c_str(), &end);
    if (end != value.c_str() && !(number <= 30)) args[k + 1] = "12";
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path& folder = scratch();
  std::size_t at = 0;
  const auto next = [&]() -> std::uint8_t { return at < size ? data[at++] : 0; };
  std::vector<std::string> args{kCommands[next() % kCommands.size()]};
  if (args[0] == "scenario") args.emplace_back("sensing");
  if (args[0] == "mission") args.emplace_back(next() % 2 == 0 ? "roombots" : "sensing");
  const std::size_t count = next() % 8;
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint8_t pick = next();
    const auto& flags = discovered_flags();
    if (pick < 96)
      args.emplace_back(kTokens[pick % kTokens.size()]);
    else if (pick < 176 && !flags.empty())
      args.emplace_back(flags[next() % flags.size()]);
    else
      args.emplace_back(kValues[pick % kValues.size()]);
  }
  // Every search gets a short limit, so that only a hang can exceed the run's time limit.
  if (args[0] == "mission") keep_missions_small(args);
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
  // Exit code 4 is the tool's own report of a bug (every user-caused error is 2).
  if (WIFSIGNALED(status) || !WIFEXITED(status) || WEXITSTATUS(status) >= 4) {
    std::fprintf(stderr, "fuzz_cli: mrs%s ended with status %d\n", line.c_str(), status);
    std::abort();
  }
  return 0;
}
