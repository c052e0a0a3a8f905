// SPDX-License-Identifier: BSD-3-Clause
// The reliability audit (docs/cli.md, docs/design/invariants.md): defects that had no test through the built tool, or a
// test of one case where the defect list named several (every reader, every writer, fresh and resumed sweeps, SIGINT as
// well as SIGTERM). Each comment says what the tool did before the fix.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "tool_runner.hpp"

#include "mrs/test_support/sanitized.hpp"

namespace mrs::testing {
namespace {

namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

bool one_line(const std::string& text) { return !text.empty() && text.find('\n') == text.size() - 1; }

std::vector<std::string> hidden_temporaries(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (has(e.path().filename().string(), ".tmp-")) found.push_back(e.path());
  return found;
}

const std::string kTool = MRS_TOOL;

// Runs a bash script in `dir`; its exit code.
int bash_in(const fs::path& dir, const std::string& script) {
  const std::string file = (dir / "script.sh").string();
  { std::ofstream(file) << "cd '" << dir.string() << "' || exit 120\n" << script << '\n'; }
  const int status = std::system(("bash " + file).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The valid inputs the hostile pass starts from (tests/cli/hostile_pass.py), in `dir`.
void prepare_inputs(const TempDir& dir) {
  const std::string m = kTool;
  ASSERT_EQ(bash_in(dir.path(), m + " generate chair --modules 12 -o chair.json && " + m +
                                    " generate table --modules 12 -o table.json && " + m +
                                    " generate polycube-tree --modules 12 --seed 2 -o tree.json && " + m +
                                    " plan chair.json table.json --place overlap -o plan.json > /dev/null && " + m +
                                    " embed tree.json chair.json --json > answer.json; [ -s answer.json ]"),
            0);
  (void)dir.write("readings.csv", "temperature,humidity,salinity\n20,33,34.5\n25,40,34.9\n");
  (void)dir.write("camp.json", R"({"format": "mrs-campaign-1", "name": "h", "kind": "decide",
                                    "grid": {"seed": [1, 2], "periods": [1]}})");
  ASSERT_EQ(bash_in(dir.path(), m + " sweep camp.json --jobs 1 --quiet -o results.jsonl"), 0);
}

// Runs every `commands[i]` (arguments of the tool, with {} for a FIFO of its own) at once, in `dir`; the exit code
// and standard error of each.
std::vector<std::pair<int, std::string>> run_on_fifos(const TempDir& dir, const std::vector<std::string>& commands) {
  std::string script;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const std::string fifo = "fifo" + std::to_string(i);
    std::string command = commands[i];
    command.replace(command.find("{}"), 2, fifo);
    script += "mkfifo " + fifo + "; ( timeout 60 " + kTool + " " + command + " > /dev/null 2> err" + std::to_string(i) +
              "; echo $? > code" + std::to_string(i) + " ) &\n";
  }
  script += "wait\n";
  EXPECT_EQ(bash_in(dir.path(), script), 0);
  std::vector<std::pair<int, std::string>> out;
  for (std::size_t i = 0; i < commands.size(); ++i)
    out.emplace_back(std::atoi(slurp(dir.path() / ("code" + std::to_string(i))).c_str()),
                     slurp(dir.path() / ("err" + std::to_string(i))));
  return out;
}

// --- Hangs: every reader and every writer, not only `show` and `generate` -------------------------------------------

// Before: every reader blocked forever in open(2) on a FIFO with no writer.
TEST(AuditFifo, EveryReaderGivesUpOnAFifoWithoutAWriter) {
  TempDir dir;
  prepare_inputs(dir);
  const std::vector<std::string> readers{"show {}",
                                         "render {} -o out.svg",
                                         "render chair.json --plan {} -o out.svg",
                                         "view {} -o out.html",
                                         "convert {} --to cubeslider -o out.json",
                                         "embed {} chair.json",
                                         "embed tree.json {}",
                                         "embed tree.json chair.json --verify {}",
                                         "plan {} table.json",
                                         "plan chair.json {}",
                                         "cluster {}",
                                         "cluster chair.json --plan {}",
                                         "decide {}",
                                         "decide readings.csv --config {}",
                                         "mission sensing --readings {}",
                                         "sweep {} -o r2.jsonl",
                                         "sweep --report {} -o rep"};
  const auto runs = run_on_fifos(dir, readers);
  for (std::size_t i = 0; i < readers.size(); ++i) {
    EXPECT_EQ(runs[i].first, 2) << readers[i] << ": " << runs[i].second;
    EXPECT_TRUE(has(runs[i].second, "nothing was written to the FIFO within 5 s"))
        << readers[i] << ": " << runs[i].second;
    EXPECT_TRUE(one_line(runs[i].second)) << readers[i] << ": " << runs[i].second;
  }
}

// Before: every `-o` writer blocked forever on a FIFO with no reader. A folder output onto a FIFO is refused at once.
TEST(AuditFifo, EveryWriterGivesUpOnAFifoWithoutAReader) {
  TempDir dir;
  prepare_inputs(dir);
  const std::vector<std::string> writers{"generate chair --modules 12 -o {}",
                                         "render chair.json -o {}",
                                         "plan chair.json table.json --place overlap -o {}",
                                         "sweep camp.json --jobs 1 -o {}",
                                         "view chair.json -o {}",
                                         "convert chair.json --to cubeslider -o {}"};
  const auto runs = run_on_fifos(dir, writers);
  for (std::size_t i = 0; i < writers.size(); ++i) {
    EXPECT_EQ(runs[i].first, 2) << writers[i] << ": " << runs[i].second;
    EXPECT_TRUE(has(runs[i].second, "no process opened the FIFO for reading within 5 s"))
        << writers[i] << ": " << runs[i].second;
  }
  const std::vector<std::string> folders{"sweep --report results.jsonl -o {}", "scenario roombots --modules 10 -o {}",
                                         "demo --quick --only fewer -o {}"};
  const auto refused = run_on_fifos(dir, folders);
  for (std::size_t i = 0; i < folders.size(); ++i) {
    EXPECT_EQ(refused[i].first, 2) << folders[i] << ": " << refused[i].second;
    EXPECT_TRUE(one_line(refused[i].second)) << folders[i] << ": " << refused[i].second;
  }
}

// --- Two writers: fresh as well as --resume ------------------------------------------------------------------------

// Before: two sweeps on one results file wrote every job twice, fresh or --resume (6 of 6 trials). The hostile-pass
// test covers a --resume second writer; here the second is fresh, and the first's file keeps each job once. The first
// has 60 jobs, so that it still holds the file while the second asks /proc/locks who does (6 jobs could end between
// the second's refused flock and its look-up, which then cannot name the holder).
TEST(AuditSweep, ASecondFreshWriterIsRefusedAndEveryJobIsWrittenOnce) {
  TempDir dir;
  (void)dir.write("slow.json", R"({"format": "mrs-campaign-1", "name": "s", "kind": "decide",
                                    "grid": {"seed": {"from": 1, "to": 60}, "periods": [300]}})");
  const int code =
      bash_in(dir.path(), kTool +
                              " sweep slow.json --jobs 1 --quiet -o w.jsonl & first=$!\n"
                              "while [ ! -s w.jsonl ] && kill -0 $first 2>/dev/null; do sleep 0.02; done\n" +
                              kTool +
                              " sweep slow.json --jobs 1 -o w.jsonl 2> second.err; echo $? > second.code\n"
                              "wait $first");
  EXPECT_EQ(code, 0);
  const std::string err = slurp(dir.path() / "second.err");
  EXPECT_EQ(slurp(dir.path() / "second.code"), "2\n") << err;
  EXPECT_TRUE(has(err, "is writing this results file")) << err;
  EXPECT_TRUE(has(err, "(pid ")) << err;
  EXPECT_TRUE(one_line(err)) << err;
  const std::string lines = slurp(dir.path() / "w.jsonl");
  std::size_t count = 0;
  for (const char ch : lines) count += ch == '\n' ? 1 : 0;
  EXPECT_EQ(count, 60U) << lines;
}

// --- Crashes: the report's second wrong type and the read-only place, through the tool ---------------------------

// Before: exit 4 "internal failure: [json.exception.type_error.302]" for a measured.seconds that is not a number.
TEST(AuditReport, MeasuredSecondsNotANumberExitsTwoWithLineAndPath) {
  TempDir dir;
  const auto results = dir.write(
      "r.jsonl", R"({"id": "a", "kind": "decide", "params": {}, "status": "ok", "measured": {"seconds": "x"}})"
                 "\n");
  const auto run = run_tool("sweep --report " + results + " -o " + dir.file("rep"));
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_TRUE(one_line(run.err)) << run.err;
  EXPECT_TRUE(has(run.err, "r.jsonl: line 1: measured.seconds: expected a number")) << run.err;
  EXPECT_FALSE(fs::exists(dir.file("rep")));
  EXPECT_TRUE(hidden_temporaries(dir.path()).empty());
}

// Before: `--report -o` onto a read-only place exited 4 "filesystem error". /proc/sys refuses new files even to root.
TEST(AuditReport, AReadOnlyPlaceIsAnInputError) {
  TempDir dir;
  const auto results = dir.write("r.jsonl", R"({"id": "a", "kind": "decide", "params": {}, "status": "ok"})"
                                            "\n");
  const auto run = run_tool("sweep --report " + results + " -o /proc/sys/mrs-audit-report");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_TRUE(one_line(run.err)) << run.err;
  EXPECT_FALSE(has(run.err, "internal failure")) << run.err;
}

// Before: report.md copied parameter strings raw, so a value could end a table cell, open code or HTML, or break a
// line. The campaign layer's test checks `|`; here a newline, `<`, a backtick and `*` through the tool.
TEST(AuditReport, ParameterStringsAreEscapedInReportMd) {
  TempDir dir;
  std::string lines;
  for (int m : {4, 8})
    lines += R"({"kind": "plan", "params": {"modules": )" + std::to_string(m) +
             R"(, "planner": "x\n<b>`y`*z", "seed": 1}, "status": "ok", "counters": {"moves": 3}, )"
             R"("measured": {"seconds": 0.1}})"
             "\n";
  const auto results = dir.write("r.jsonl", lines);
  const auto run = run_tool("sweep --report " + results + " -o " + dir.file("rep"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string md = slurp(dir.file("rep/report.md"));
  EXPECT_TRUE(has(md, "x \\<b\\>\\`y\\`\\*z")) << md;
  EXPECT_FALSE(has(md, "<b>")) << md;
  EXPECT_FALSE(has(md, "x\n")) << md;
}

// --- Half-written folders: a full disk for `sweep --report` and `demo` ----------------------------------------------

// Before: after a full disk, `sweep --report` and `demo` left SVGs and no report.md. A file size limit stands in for
// the full disk (as in hostile_pass_test.cpp): exit 2, and no folder, not even an empty one, and no temporary.
TEST(AuditFolders, AFullDiskLeavesNoReportFolderAndNoDemoFolder) {
  TempDir dir;
  std::string lines;
  for (int m : {4, 8, 12})
    lines += R"({"id": "plan:)" + std::to_string(m) + R"(", "kind": "plan", "params": {"modules": )" +
             std::to_string(m) +
             R"(}, "status": "ok", "counters": {"moves": 3}, "measured": {"seconds": 0.1}})"
             "\n";
  const auto results = dir.write("r.jsonl", lines);
  for (const std::string& command :
       {"sweep --report " + results + " -o " + dir.file("rep"), "demo --quick --only fewer -o " + dir.file("demo")}) {
    const auto run = run_tool(command, "ulimit -f 1; ");
    EXPECT_EQ(run.exit_code, 2) << command << ": " << run.err;
    EXPECT_TRUE(one_line(run.err)) << command << ": " << run.err;
    EXPECT_TRUE(has(run.err, "File too large")) << command << ": " << run.err;
  }
  EXPECT_FALSE(fs::exists(dir.file("rep")));
  EXPECT_FALSE(fs::exists(dir.file("demo")));
  EXPECT_TRUE(hidden_temporaries(dir.path()).empty());
  // Without the limit, both folders appear whole.
  EXPECT_EQ(run_tool("sweep --report " + results + " -o " + dir.file("rep")).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir.file("rep/report.md")));
}

// --- Temporary files: SIGINT and SIGHUP as well as SIGTERM, during a real atomic write ------------------------------

// Before: SIGINT or SIGTERM during an atomic write left a hidden temporary file of several MB. The render streams
// its SVG into the temporary file; the signal is sent once that file exists, while the tool is still writing it.
TEST(AuditSignals, ASignalDuringAnAtomicWriteLeavesNoTemporary) {
  TempDir dir;
  (void)write_rail_slide(dir, 1500);  // 200 frames of 1501 modules: a 26 MB SVG, seconds of writing
  for (const std::string signal : {"INT", "TERM", "HUP"}) {
    const fs::path sub = dir.path() / signal;
    fs::create_directories(sub);
    // `set -m`: a non-interactive shell starts background commands with SIGINT ignored, so without job control the
    // SIGINT case would test nothing (the render would finish and exit 0).
    // The shell's job notices ("Interrupt", "Hangup") go to /dev/null with the render's own standard error.
    const int code = bash_in(sub, "set -m\nexec 2>/dev/null\n" + kTool +
                                      " render ../rail.json --plan ../plan.json --max-frames 200 -o o.svg & p=$!\n"
                                      "while ! ls -a | grep -q 'tmp' && kill -0 $p 2>/dev/null; do sleep 0.005; done\n"
                                      "ls -a | grep -q tmp && echo seen > seen\n"
                                      "kill -" +
                                      signal + " $p; wait $p; echo $? > code");
    EXPECT_EQ(code, 0);
    if (!fs::exists(sub / "seen")) {
      ADD_FAILURE() << "SIG" << signal << ": the render ended before its temporary file was seen";
      continue;
    }
    EXPECT_NE(slurp(sub / "code"), "0\n") << "SIG" << signal << ": the render was not interrupted";
    EXPECT_TRUE(hidden_temporaries(sub).empty()) << "SIG" << signal << ": " << hidden_temporaries(sub).front();
    EXPECT_FALSE(fs::exists(sub / "o.svg")) << "SIG" << signal;
  }
}

// --- Smaller: every writer, not only `generate` ---------------------------------------------------------------------

// Before: `-o` onto a dangling symbolic link or a link loop replaced the link by a regular file.
TEST(AuditOutputs, EveryWriterRefusesADanglingLinkAndALinkLoopAndKeepsThem) {
  TempDir dir;
  prepare_inputs(dir);
  const std::vector<std::string> writers{"render chair.json -o {}",
                                         "plan chair.json table.json --place overlap -o {}",
                                         "sweep camp.json --jobs 1 -o {}",
                                         "view chair.json -o {}",
                                         "convert chair.json --to cubeslider -o {}",
                                         "sweep --report results.jsonl -o {}",
                                         "scenario roombots --modules 10 -o {}"};
  std::size_t n = 0;
  for (const auto& writer : writers) {
    for (const bool loop : {false, true}) {
      const std::string link = "link" + std::to_string(n++);
      if (loop) {
        fs::create_symlink(dir.path() / (link + "-b"), dir.path() / link);
        fs::create_symlink(dir.path() / link, dir.path() / (link + "-b"));
      } else {
        fs::create_symlink(dir.path() / "nowhere" / "x", dir.path() / link);
      }
      std::string command = writer;
      command.replace(command.find("{}"), 2, link);
      const auto run = run_tool(command, "cd " + dir.path().string() + " && ");
      EXPECT_EQ(run.exit_code, 2) << command << (loop ? " (loop)" : " (dangling)") << ": " << run.err;
      EXPECT_TRUE(one_line(run.err)) << command << ": " << run.err;
      EXPECT_TRUE(fs::is_symlink(dir.path() / link)) << command << (loop ? " (loop)" : " (dangling)");
    }
  }
}

// Before: `scenario sensing > /dev/full` exited 4 and the other commands' stdout errors said "unknown error" (errno
// lost). The hostile-pass test covers sensing, generate, --help and --version; here the commands whose answer is
// their standard output.
TEST(AuditStdout, AFullStandardOutputIsAnErrorNamingItsCauseForEveryAnswer) {
  TempDir dir;
  prepare_inputs(dir);
  for (const std::string command :
       {"show chair.json", "show chair.json --json", "embed tree.json chair.json",
        "plan chair.json table.json --place overlap", "decide readings.csv", "cluster chair.json",
        "scenario mtran --modules 10", "render chair.json -o -", "view chair.json -o -",
        "convert chair.json --to cubeslider -o -", "sweep camp.json --jobs 1 -o -"}) {
    // In a group, so that the group's own redirection (run_tool's capture) does not replace /dev/full.
    const auto run = run_tool(command + " > /dev/full; }", "cd " + dir.path().string() + " && { ");
    EXPECT_EQ(run.exit_code, 2) << command << ": " << run.err;
    EXPECT_TRUE(one_line(run.err)) << command << ": " << run.err;
    EXPECT_TRUE(has(run.err, "No space left on device")) << command << ": " << run.err;
  }
}

}  // namespace
}  // namespace mrs::testing
