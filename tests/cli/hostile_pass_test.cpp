// SPDX-License-Identifier: BSD-3-Clause
// The second hostile pass, through the built tool: each test failed before its fix (the comment says how).
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "tool_runner.hpp"

#include "mrs/test_support/sanitized.hpp"

namespace mrs::testing {
namespace {

namespace fs = std::filesystem;

bool one_line(const std::string& text) { return !text.empty() && text.find('\n') == text.size() - 1; }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::size_t hidden_temporaries(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += has(e.path().filename().string(), ".tmp-") ? 1 : 0;
  return n;
}

// A 2-module design at x = `x`.
std::string pair_at(const TempDir& dir, const std::string& name, long x) {
  return dir.write(name, R"({"format": "mrs-design-1", "name": ")" + name + R"(", "modules": [
    {"id": "a", "cell": [)" + std::to_string(x) +
                             R"(, 0, 0]}, {"id": "b", "cell": [)" + std::to_string(x + 1) + R"(, 0, 0]}]})");
}

// --- Crashes and blow-ups ------------------------------------------------------------------------------------------

// Before: exit 4 "internal failure: [json.exception.type_error.302]" and an empty folder left behind.
TEST(HostileReport, AResultLineOfTheWrongTypeExitsTwoWithLineAndPath) {
  TempDir dir;
  const auto results = dir.write("r.jsonl", R"({"id": "a", "kind": "embed", "params": {}, "status": 5})"
                                            "\n");
  const auto run = run_tool("sweep --report " + results + " -o " + dir.file("out"));
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_TRUE(one_line(run.err)) << run.err;
  EXPECT_TRUE(has(run.err, "r.jsonl: line 1: status: expected a string")) << run.err;
  EXPECT_FALSE(fs::exists(dir.file("out")));
  EXPECT_EQ(hidden_temporaries(dir.path()), 0U);
}

// Before: exit 4 "filesystem error" for each of these.
TEST(HostileReport, AnOutputThatIsNotAFolderExitsTwo) {
  TempDir dir;
  const auto results = dir.write("r.jsonl", R"({"id": "a", "kind": "embed", "params": {}})"
                                            "\n");
  const auto file = dir.write("file", "x");
  fs::create_symlink(dir.file("loop-b"), dir.file("loop-a"));
  fs::create_symlink(dir.file("loop-a"), dir.file("loop-b"));
  for (const std::string& out : {file, std::string("/dev/null"), dir.file("loop-a"), std::string("/proc/mrs-report")}) {
    const auto run = run_tool("sweep --report " + results + " -o " + out);
    EXPECT_EQ(run.exit_code, 2) << out << ": " << run.err;
    EXPECT_TRUE(one_line(run.err)) << run.err;
  }
  EXPECT_EQ(slurp(file), "x");
}

// Second pass: the report held every result line as JSON, 2.4 GB for the 10^6 lines of the largest campaign
// (490 MB here, and under 384 MiB an uncaught std::bad_alloc, exit 134); now what it needs of each (139 MB here).
TEST(HostileReport, ManyResultLinesAreReportedInBoundedMemory) {
  if (kSanitized) GTEST_SKIP() << "ulimit -v does not apply under ASan";
  TempDir dir;
  std::string lines;
  for (int i = 0; i < 200'000; ++i)
    lines += R"({"id":"decide:periods=1,seed=)" + std::to_string(i) +
             R"(","kind":"decide","params":{"periods":1,"seed":)" + std::to_string(i) +
             R"(},"status":"ok","answer":["wheel"],"counters":{"periods":1,"readings":100,)"
             R"("stored":60},"measured":{"seconds":0.0001,"peak_rss_kib":1000}})"
             "\n";
  const auto results = dir.write("r.jsonl", lines);
  const auto run = run_tool("sweep --report " + results + " -o " + dir.file("out"), "ulimit -v 393216; ");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string report = slurp(dir.file("out/report.md"));
  EXPECT_TRUE(has(report, "200000 result lines")) << report.substr(0, 300);
  EXPECT_TRUE(has(report, "| all | 200000 | ok 200000 | 1 | 100 | 60 | 0.0001 |")) << report;
}

// Before: every frame of the plan was built before --max-frames sampled them (9.5 GB for 18,232 moves on 1000
// modules, out of memory on 4000). Now only the shown frames are built, and frames × modules is bounded.
TEST(HostileRender, AStripOfAHugeFrameCountIsRefusedBeforeThePlanIsRead) {
  TempDir dir;
  const auto design = dir.file("chair.json");
  ASSERT_EQ(run_tool("generate chair --modules 4000 -o " + design).exit_code, 0);
  const auto plan = dir.write("plan.json", "{}");
  const auto run = run_tool("render " + design + " --plan " + plan + " --max-frames 100000 -o " + dir.file("o.svg"));
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_TRUE(has(run.err, "choose --max-frames 1000 or fewer")) << run.err;
}

// A rail of 3000 modules with one module on top sliding along it: 2999 moves, each frame 3001 modules. Before,
// every frame was built (out of memory within 1 GiB); now the 24 shown ones (41 MB peak).
TEST(HostileRender, ALongPlanIsDrawnInBoundedMemory) {
  TempDir dir;
  constexpr int kRail = 3000;
  const auto [rail, moves] = write_rail_slide(dir, kRail);
  const auto run = run_tool("render " + rail + " --plan " + moves + " -o " + dir.file("o.svg"),
                            kSanitized ? "" : "ulimit -v 1048576; ");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(has(slurp(dir.file("o.svg")), ">step 2999<"));
}

// Second pass: the 500 shown frames of 2001 modules were all held, with the whole SVG (339 MB peak; out of memory
// within 256 MiB); now they are streamed, two frames at a time, the SVG written as it is drawn (16 MB peak).
TEST(HostileRender, FrameMemoryDoesNotGrowWithMaxFrames) {
  TempDir dir;
  constexpr int kRail = 2000;
  const auto [rail, moves] = write_rail_slide(dir, kRail);
  const auto run = run_tool("render " + rail + " --plan " + moves + " --max-frames 500 -o " + dir.file("o.svg"),
                            kSanitized ? "" : "ulimit -v 262144; ");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string svg = slurp(dir.file("o.svg"));
  EXPECT_TRUE(has(svg, ">step 1999<"));
  EXPECT_TRUE(has(svg, "</svg>\n"));
  std::size_t frames = 0;
  for (std::size_t at = svg.find(">step "); at != std::string::npos; at = svg.find(">step ", at + 1)) ++frames;
  EXPECT_EQ(frames, 500U);
  EXPECT_EQ(hidden_temporaries(dir.path()), 0U);
}

TEST(HostileRender, APlanStripShowsTheSampledStepsOnly) {
  TempDir dir;
  const auto start = dir.file("s.json"), goal = dir.file("g.json"), plan = dir.file("p.json");
  ASSERT_EQ(run_tool("generate chair --modules 40 -o " + start).exit_code, 0);
  ASSERT_EQ(run_tool("generate table --modules 40 -o " + goal).exit_code, 0);
  ASSERT_EQ(run_tool("plan " + start + " " + goal + " --place overlap -o " + plan).exit_code, 0);
  const auto run = run_tool("render " + start + " --plan " + plan + " --max-frames 2 -o " + dir.file("o.svg"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string svg = slurp(dir.file("o.svg"));
  EXPECT_TRUE(has(svg, ">step 0<")) << svg.substr(0, 400);
  const std::string moves = slurp(plan);
  std::size_t count = 0;
  for (std::size_t at = moves.find("\"module\""); at != std::string::npos; at = moves.find("\"module\"", at + 1))
    ++count;
  EXPECT_TRUE(has(svg, ">step " + std::to_string(count) + "<")) << count;  // the last frame, after every move
}

// Before: 1.36 GB in 90 s, out of memory at 170 s. Now the bound refuses it at once.
TEST(HostilePlan, FarApartDesignsAreRefusedByTheirLowerBound) {
  TempDir dir;
  const auto near = pair_at(dir, "near.json", 0);
  const auto far = pair_at(dir, "far.json", (1 << 20) - 1);  // the last two cells of the range
  const auto run = run_tool("plan " + near + " " + far, kSanitized ? "" : "ulimit -v 1048576; ");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_TRUE(has(run.err, "every plan needs at least")) << run.err;
  EXPECT_LT(run.seconds, 10.0);
}

// Before: cells up to ±2^28 were read, so two inputs could be 2^29 cells apart.
TEST(HostilePlan, ACellBeyondTheCoordinateRangeIsRefused) {
  TempDir dir;
  const auto beyond = pair_at(dir, "beyond.json", (1 << 20) + 5);
  const auto run = run_tool("show " + beyond);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_TRUE(has(run.err, "modules[0].cell[0]")) << run.err;
}

// Second pass: 10^6 jobs, the most a campaign may hold, took 1 GB as a list of values, and under 384 MiB the
// tool died of an uncaught std::bad_alloc (exit 134). Now they are built on demand (74 MB peak): the run gets as
// far as its first result line, which /dev/full refuses.
TEST(HostileCampaign, AMillionJobsExpandInBoundedMemory) {
  if (kSanitized) GTEST_SKIP() << "ulimit -v does not apply under ASan";
  TempDir dir;
  const auto campaign = dir.write("big.json", R"({"format": "mrs-campaign-1", "name": "big", "kind": "embed",
    "params": {"sub": "contraction", "super": "polycube-tree", "sub_modules": 4, "super_modules": 8},
    "grid": {"seed": {"from": 1, "to": 1000000}}})");
  const auto run = run_tool("sweep " + campaign + " --jobs 1 -o /dev/full", "ulimit -v 393216; ");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_TRUE(has(run.err, "/dev/full: cannot write: No space left on device")) << run.err;
}

// Before: about 6 GB for the documented maximum of 10^6 periods (1.2 GB for the 2·10^5 here); now one period is
// held at a time (30 MB peak at 10^6 periods, measured with /usr/bin/time -v; that run takes minutes, so not here).
TEST(HostileSensing, ManyPeriodsRunInBoundedMemory) {
  if (kSanitized) GTEST_SKIP() << "2·10^7 slots take minutes under ASan";
  const auto run = run_tool("scenario sensing --periods 200000 > /dev/null; }", "ulimit -v 1048576; { ");
  EXPECT_EQ(run.exit_code, 0) << run.err;
}

// --- Hangs ---------------------------------------------------------------------------------------------------------

// Before: open(2) blocked forever on a FIFO with no writer, and on one with no reader.
TEST(HostileFifo, AReaderWithoutAWriterAndAWriterWithoutAReaderGiveUp) {
  TempDir dir;
  const auto fifo = dir.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto read = run_tool("show " + fifo, "timeout 60 ");
  EXPECT_EQ(read.exit_code, 2) << read.err;
  EXPECT_TRUE(has(read.err, "nothing was written to the FIFO within 5 s")) << read.err;
  const auto write = run_tool("generate chain --modules 3 -o " + fifo, "timeout 60 ");
  EXPECT_EQ(write.exit_code, 2) << write.err;
  EXPECT_TRUE(has(write.err, "no process opened the FIFO for reading within 5 s")) << write.err;
  // With the other side there, a FIFO works as before.
  const auto both = run_tool(
      "show " + fifo + " & " + std::string(MRS_TOOL) + " generate chain --modules 3 -o " + fifo + "; wait; }", "{ ");
  EXPECT_EQ(both.exit_code, 0) << both.err;
}

// --- Two writers ---------------------------------------------------------------------------------------------------

TEST(HostileSweep, ASecondWriterIsRefusedNamingTheHolder) {
  TempDir dir;
  const auto campaign = dir.write("c.json", R"({"format": "mrs-campaign-1", "name": "slow", "kind": "decide",
    "grid": {"periods": [100000], "seed": {"from": 1, "to": 40}}})");
  const auto results = dir.file("r.jsonl");
  const auto run =
      run_tool("sweep " + campaign + " --jobs 1 -o " + results + " & first=$!; sleep 1; " + std::string(MRS_TOOL) +
                   " sweep " + campaign + " --resume -o " + results + " ; echo \"second $?\" >&2; kill $first; wait; }",
               "{ ");
  EXPECT_TRUE(has(run.err, "is writing this results file")) << run.err;
  EXPECT_TRUE(has(run.err, "(pid ")) << run.err;
  EXPECT_TRUE(has(run.err, "second 2")) << run.err;
}

// Before: a full disk left a torn last line. A file size limit (SIGXFSZ ignored) stands in for the full disk.
TEST(HostileSweep, AFullDiskLeavesNoTornLastLine) {
  TempDir dir;
  const auto campaign = dir.write("c.json", R"({"format": "mrs-campaign-1", "name": "full", "kind": "decide",
    "grid": {"periods": [1], "seed": {"from": 1, "to": 30}}})");
  const auto results = dir.file("r.jsonl");
  const auto run = run_tool("sweep " + campaign + " --jobs 1 -o " + results, "trap '' XFSZ; ulimit -f 8; ");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  const std::string text = slurp(results);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "the last line is torn";
}

// Second pass: past a file size limit the write raised SIGXFSZ, which killed the tool (exit 153) and left the
// atomic write's temporary file; the sweep test above ignored the signal in its shell, as users do not.
TEST(HostileOutputs, AFileSizeLimitIsOneMessageAndLeavesNoTemporary) {
  TempDir dir;
  const auto design = dir.file("chair.json");
  ASSERT_EQ(run_tool("generate chair --modules 100 -o " + design).exit_code, 0);
  for (const std::string& command :
       {"render " + design + " -o " + dir.file("o.svg"), "generate chair --modules 4000 -o " + dir.file("g.json")}) {
    const auto run = run_tool(command, "ulimit -f 1; ");
    EXPECT_EQ(run.exit_code, 2) << command << ": " << run.err;
    EXPECT_TRUE(one_line(run.err)) << run.err;
    EXPECT_TRUE(has(run.err, "File too large")) << run.err;
  }
  EXPECT_EQ(hidden_temporaries(dir.path()), 0U);
  EXPECT_FALSE(fs::exists(dir.file("o.svg")));
}

// Second pass: `scenario roombots -o DIR` wrote its figures straight into DIR, so a full disk left the first
// figures and no roombots.md; now DIR appears whole or not at all.
TEST(HostileOutputs, ScenarioRoombotsFolderAppearsWholeOrNotAtAll) {
  TempDir dir;
  const auto folder = dir.file("rb");
  const auto refused = run_tool("scenario roombots --modules 10 -o " + folder, "ulimit -f 1; ");
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_TRUE(has(refused.err, "File too large")) << refused.err;
  EXPECT_FALSE(fs::exists(folder));
  for (const auto& e : fs::directory_iterator(dir.path())) ADD_FAILURE() << "left behind: " << e.path();
  const auto run = run_tool("scenario roombots --modules 10 -o " + dir.file("deeper/rb"));
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(fs::exists(dir.file("deeper/rb/roombots.md")));
}

// --- Half-written folders and temporary files ----------------------------------------------------------------------

TEST(HostileDemo, AnInterruptedDemoLeavesNoTemporaryFolder) {
  TempDir dir;
  const auto run =
      run_tool("demo --quick -o " + dir.file("report") + " & first=$!; sleep 2; kill -TERM $first; wait; }", "{ ");
  EXPECT_EQ(hidden_temporaries(dir.path()), 0U);
  EXPECT_FALSE(fs::exists(dir.file("report")));
}

// Before: the SVGs were moved in and the report.md refused; now nothing moves when one of them would be refused.
TEST(HostileReport, ARefusedReportMdMovesNoFigure) {
  TempDir dir;
  const auto results =
      dir.write("r.jsonl", R"({"kind": "plan", "params": {"modules": 4}, "status": "ok", "counters": {"moves": 3}})"
                           "\n"
                           R"({"kind": "plan", "params": {"modules": 8}, "status": "ok", "counters": {"moves": 5}})"
                           "\n");
  fs::create_directories(dir.path() / "out" / "report.md");
  const auto run = run_tool("sweep --report " + results + " -o " + dir.file("out"));
  EXPECT_EQ(run.exit_code, 2) << run.err;
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path() / "out")) ++entries;
  EXPECT_EQ(entries, 1U);  // only the folder named report.md that was there
  EXPECT_EQ(hidden_temporaries(dir.path()), 0U);
}

// --- Smaller -------------------------------------------------------------------------------------------------------

// Before: exit 4 (fmt's system_error), and "unknown error" from other commands.
TEST(HostileSmaller, AFullStandardOutputExitsTwoSayingWhy) {
  for (const std::string command :
       {"scenario sensing", "generate chain --modules 3", "--help", "--version", "plan --help"}) {
    // In a group, so that the group's own redirection (run_tool's capture) does not replace /dev/full.
    const auto run = run_tool(command + " > /dev/full; }", "{ ");
    EXPECT_EQ(run.exit_code, 2) << command << ": " << run.err;
    EXPECT_TRUE(has(run.err, "No space left on device")) << command << ": " << run.err;
  }
}

// Before: the link was replaced by a regular file.
TEST(HostileSmaller, ADanglingLinkOrALinkLoopAsOutputIsRefusedAndKept) {
  TempDir dir;
  fs::create_symlink(dir.file("nowhere"), dir.file("dangling"));
  fs::create_symlink(dir.file("loop-b"), dir.file("loop-a"));
  fs::create_symlink(dir.file("loop-a"), dir.file("loop-b"));
  for (const std::string name : {"dangling", "loop-a"}) {
    const auto run = run_tool("generate chain --modules 3 -o " + dir.file(name));
    EXPECT_EQ(run.exit_code, 2) << name << ": " << run.err;
    EXPECT_TRUE(fs::is_symlink(dir.path() / name)) << name;
  }
}

// Before: `plan -o ""` planned and wrote nothing, silently; generate wrote to standard output.
TEST(HostileSmaller, AnEmptyOutputNameIsRefused) {
  TempDir dir;
  const auto a = pair_at(dir, "a.json", 0);
  for (const std::string& command :
       {"plan " + a + " " + a + " -o ''", std::string("generate chain --modules 3 -o ''")}) {
    const auto run = run_tool(command);
    EXPECT_EQ(run.exit_code, 2) << command << ": " << run.err;
    EXPECT_TRUE(has(run.err, "expected an output file name, found an empty one")) << run.err;
  }
}

// Before: a valid number written with more than 64 characters was refused as out of range.
TEST(HostileSmaller, ALongButValidRealFlagIsAccepted) {
  const auto run = run_tool("scenario sensing --periods 1 --epsilon 0.5" + std::string(70, '0'));
  EXPECT_EQ(run.exit_code, 0) << run.err;
}

// Before: the config took standard input, and the readings failed with a JSON message about the wrong file.
TEST(HostileSmaller, StandardInputForBothDecideInputsIsRefusedPlainly) {
  const auto run = run_tool("decide - --config - < /dev/null");
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_TRUE(has(run.err, "standard input can be read only once")) << run.err;
}

// Before: -0 was refused as a negative id while -0.0 was accepted.
TEST(HostileSmaller, IdMinusZeroIsTheIdZeroAsMinusZeroPointZeroIs) {
  TempDir dir;
  const auto design = dir.write("z.json", R"({"format": "mrs-design-1", "name": "z", "modules": [
    {"id": -0, "cell": [0, 0, 0]}, {"id": 1, "cell": [1, 0, 0]}]})");
  EXPECT_EQ(run_tool("show " + design).exit_code, 0);
  const auto twice = dir.write("zz.json", R"({"format": "mrs-design-1", "name": "z", "modules": [
    {"id": -0, "cell": [0, 0, 0]}, {"id": -0.0, "cell": [1, 0, 0]}]})");
  const auto run = run_tool("show " + twice);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(has(run.err, "duplicate module id")) << run.err;
}

// Before: two byte-order marks were read as one.
TEST(HostileSmaller, TwoByteOrderMarksAreRefused) {
  TempDir dir;
  const auto design = dir.write("bom.json",
                                "\xEF\xBB\xBF\xEF\xBB\xBF"
                                R"({"format": "mrs-design-1", "name": "b",
    "modules": [{"id": 0, "cell": [0, 0, 0]}]})");
  const auto run = run_tool("show " + design);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(has(run.err, "byte order mark")) << run.err;
}

// Before: a disconnected start was reported against the plan file.
TEST(HostileSmaller, ADisconnectedStartIsBlamedOnTheDesign) {
  TempDir dir;
  const auto design = dir.write("apart.json", R"({"format": "mrs-design-1", "name": "apart", "modules": [
    {"id": 0, "cell": [0, 0, 0]}, {"id": 1, "cell": [5, 0, 0]}]})");
  const auto plan = dir.write("plan.json", "{}");
  const auto run = run_tool("render " + design + " --plan " + plan + " -o " + dir.file("o.svg"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(has(run.err, "apart.json: modules: expected a connected start")) << run.err;
}

// Before: "actions: the plan checker rejects it: the goal configuration is disconnected".
TEST(HostileSmaller, ADisconnectingMoveIsReportedAtThatMove) {
  TempDir dir;
  const auto line = dir.write("line.json", R"({"format": "mrs-design-1", "name": "line", "modules": [
    {"id": 0, "cell": [0, 0, 0]}, {"id": 1, "cell": [1, 0, 0]}, {"id": 2, "cell": [2, 0, 0]}]})");
  const auto plan =
      dir.write("plan.json", R"({"moves": [{"module": 2, "from": [2, 0, 0], "to": [2, 1, 0], "kind": "slide"}],
    "actions": [[0, 0], [1, 0], [2, 1]], "placement": {"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "translation": [0, 0, 0]},
    "verified": true})");
  const auto run = run_tool("render " + line + " --plan " + plan + " -o " + dir.file("o.svg"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(has(run.err, "plan.json: moves[0]: the plan checker rejects it: a move disconnects")) << run.err;
}

// Before: a placement whose matrix is not a rotation was accepted.
TEST(HostileSmaller, APlacementThatIsNotARotationIsRefused) {
  TempDir dir;
  const auto start = dir.file("s.json"), goal = dir.file("g.json"), plan = dir.file("p.json");
  ASSERT_EQ(run_tool("generate chair --modules 12 -o " + start).exit_code, 0);
  ASSERT_EQ(run_tool("generate table --modules 12 -o " + goal).exit_code, 0);
  ASSERT_EQ(run_tool("plan " + start + " " + goal + " --place overlap -o " + plan).exit_code, 0);
  std::string text = slurp(plan);
  const std::size_t at = text.find("\"rotation\"");
  ASSERT_NE(at, std::string::npos);
  const std::size_t zero = text.find('0', at);
  text[zero] = '1';  // [[1, 1, 0], [0, 1, 0], [0, 0, 1]]: entries in range, not a rotation
  const auto bad = dir.write("bad.json", text);
  const auto run = run_tool("render " + start + " --plan " + bad + " -o " + dir.file("o.svg"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(has(run.err, "placement.rotation")) << run.err;
}

}  // namespace
}  // namespace mrs::testing
