// SPDX-License-Identifier: BSD-3-Clause
// The campaign layer under hostile use: ranges counted before they are built, one writer per results file, a refused
// --resume that leaves the file alone, and report lines checked member by member.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <vector>
#include <string>

#include "mrs/campaign/campaign.hpp"
#include "mrs/campaign/report.hpp"
#include "mrs/campaign/run.hpp"
#include "mrs/core/error.hpp"

namespace {

namespace fs = std::filesystem;
namespace cp = mrs::campaign;

std::string with(const std::string& body) {
  return R"({"format": "mrs-campaign-1", "name": "t", "kind": "embed", )" + body + "}";
}

std::string error_of(const std::string& text) {
  try {
    (void)cp::parse_campaign(text, "c.json");
  } catch (const mrs::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path fresh(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("mrs-campaign-reliab-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Before: (b - a) / step = 0 passed the check, then values a + k·1e-300 (all equal to 0.5) were made without end.
TEST(CampaignRanges, ATinyStepOnAOnePointRangeIsRefusedBeforeAnyValueIsBuilt) {
  const std::string e = error_of(with(R"("params": {"super_modules": 4, "sub_modules": 2},
                                         "grid": {"ts": {"from": 0.5, "to": 0.5, "step": 1e-300}})"));
  EXPECT_NE(e.find("grid.ts: expected at most 10^6 values in a range"), std::string::npos) << e;
}

// Before: 10^8 + 1 values passed a check that compared (b - a) / step with 10^8.
TEST(CampaignRanges, OneValueMoreThanTheLimitIsRefused) {
  const std::string over = error_of(with(R"("params": {"super_modules": 4, "sub_modules": 2},
                                            "grid": {"seed": {"from": 0, "to": 1000000}})"));
  EXPECT_NE(over.find("found 1000001"), std::string::npos) << over;
  const auto c = cp::parse_campaign(with(R"("params": {"super_modules": 4, "sub_modules": 2},
                                            "grid": {"seed": {"from": 1, "to": 1000, "step": 1}})"),
                                    "c.json");
  EXPECT_EQ(c.jobs.size(), 1000U);
}

// The job list is built on demand (10^6 jobs held as values took 1 GB); it reads like the vector it replaced: the same
// jobs by index, by iteration and at().
TEST(CampaignJobs, AreBuiltOnDemandInExpansionOrder) {
  const auto c = cp::parse_campaign(with(R"("params": {"super_modules": 4},
      "grid": [{"sub_modules": [2, 3], "seed": {"from": 1, "to": 3}}, {"sub_modules": [1], "ts": [10, 20]}],
      "require": [["seed", "!=", 2]])"),
                                    "c.json");
  std::vector<std::string> ids;
  for (const cp::Job& job : c.jobs) ids.push_back(job.id);
  const std::vector<std::string> expected = {
      "embed:seed=1,sub_modules=2,super_modules=4",  "embed:seed=1,sub_modules=3,super_modules=4",  // axes by name,
      "embed:seed=3,sub_modules=2,super_modules=4",  "embed:seed=3,sub_modules=3,super_modules=4",  // the last fastest
      "embed:sub_modules=1,super_modules=4,ts=10.0", "embed:sub_modules=1,super_modules=4,ts=20.0"};
  EXPECT_EQ(ids, expected);
  ASSERT_EQ(c.jobs.size(), expected.size());
  for (std::size_t i = 0; i < c.jobs.size(); ++i) EXPECT_EQ(c.jobs[i].id, expected[i]);
  EXPECT_EQ(c.jobs.at(5).params.at("ts"), 20);
  EXPECT_EQ(c.jobs.back().weight, 4.0);  // sub_modules × super_modules
  EXPECT_THROW((void)c.jobs.at(6), std::out_of_range);
  const cp::Campaign copy = c;  // copies share the expansion
  EXPECT_EQ(copy.jobs.front().id, expected.front());
}

// Duplicates are found through hashes of the ids, then compared exactly: the first repeated job in expansion order
// is named, at its grid.
TEST(CampaignJobs, TheFirstRepeatedJobIsReportedAtItsGrid) {
  const std::string e = error_of(with(R"("params": {"super_modules": 4},
      "grid": [{"sub_modules": [1, 2, 3]}, {"sub_modules": [7], "seed": [5]}, {"sub_modules": [3, 2]}])"));
  EXPECT_NE(e.find("grid[2]: two jobs have the same parameters (embed:sub_modules=3,super_modules=4)"),
            std::string::npos)
      << e;
}

TEST(CampaignRanges, ANumberRangeHoldsItsEndPoint) {
  const auto c = cp::parse_campaign(with(R"("params": {"super_modules": 4, "sub_modules": 2},
                                            "grid": {"ts": {"from": 0.1, "to": 0.3, "step": 0.1}})"),
                                    "c.json");
  EXPECT_EQ(c.jobs.size(), 3U);
}

const char* kCampaign = R"({"format": "mrs-campaign-1", "name": "t", "kind": "decide",
                             "grid": {"seed": [1, 2], "epsilon": [0.5]}})";

// Before: two runs on one file wrote every job twice.
TEST(ResultsLock, ASecondWriterIsRefusedWhileTheFirstHoldsTheFile) {
  const auto dir = fresh("lock");
  const std::string out = (dir / "r.jsonl").string();
  const auto c = cp::parse_campaign(kCampaign, "c.json");
  std::string message;
  cp::RunOptions first{out, 1, false, "", {}};
  // The first run's progress callback runs while it holds the lock: start the second run from there.
  first.on_progress = [&](const cp::Progress& p) {
    if (p.done != 1) return;
    try {
      (void)cp::run_campaign(c, {out, 1, true, "", {}});
    } catch (const mrs::InputError& e) {
      message = e.what();
    }
  };
  (void)cp::run_campaign(c, first);
  EXPECT_NE(message.find("is writing this results file"), std::string::npos) << message;
  std::size_t lines = 0;
  for (const char ch : slurp(out)) lines += ch == '\n' ? 1 : 0;
  EXPECT_EQ(lines, 2U);
  fs::remove_all(dir);
}

// Before: the unfinished last line was cut off before a bad complete line refused the resume.
TEST(ResultsResume, ARefusedResumeLeavesTheFileAsItWas) {
  const auto dir = fresh("resume");
  const std::string out = (dir / "r.jsonl").string();
  const std::string text = "not a result line\n{\"id\": \"decide:ep";
  { std::ofstream(out) << text; }
  const auto c = cp::parse_campaign(kCampaign, "c.json");
  EXPECT_THROW((void)cp::run_campaign(c, {out, 1, true, "", {}}), mrs::InputError);
  EXPECT_EQ(slurp(out), text);
  fs::remove_all(dir);
}

std::string report_error(const std::string& line, const fs::path& dir) {
  { std::ofstream(dir / "r.jsonl") << line << '\n'; }
  try {
    (void)cp::write_report((dir / "r.jsonl").string(), (dir / "out").string());
  } catch (const mrs::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// Before: nlohmann's type_error escaped as an internal failure (exit 4) and left an empty folder.
TEST(ReportLines, AMemberOfTheWrongTypeIsAnInputErrorWithLineAndPath) {
  const auto dir = fresh("report");
  EXPECT_NE(
      report_error(R"({"kind": "embed", "params": {}, "status": 5})", dir).find("line 1: status: expected a string"),
      std::string::npos);
  EXPECT_NE(
      report_error(R"({"kind": "embed", "params": {"super_modules": 3}, "status": "ok", "measured": {"seconds": "x"}})",
                   dir)
          .find("line 1: measured.seconds: expected a number"),
      std::string::npos);
  EXPECT_NE(report_error(R"({"kind": "embed", "params": {"sub": {"file": 3}}})", dir).find("line 1: params.sub"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(ReportFolder, IsPutInPlaceWholeAndTheTemporaryFolderIsGone) {
  const auto dir = fresh("whole");
  {
    std::ofstream f(dir / "r.jsonl");
    for (int m : {4, 8})
      f << R"({"kind": "plan", "params": {"modules": )" << m
        << R"(, "planner": "a\"b"}, "status": "ok", "counters": {"moves": 3}, "measured": {"seconds": 0.1}})" << '\n'
        << R"({"kind": "plan", "params": {"modules": )" << m
        << R"(, "planner": "a b"}, "status": "ok", "counters": {"moves": 5}, "measured": {"seconds": 0.2}})" << '\n'
        << R"({"kind": "plan", "params": {"modules": )" << m
        << R"(, "planner": "x|y"}, "status": "ok", "counters": {"moves": 5}, "measured": {"seconds": 0.2}})" << '\n';
  }
  const auto summary = cp::write_report((dir / "r.jsonl").string(), (dir / "out").string());
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.path().filename().string().rfind(".out.tmp-", 0) == 0;
  EXPECT_EQ(entries, 0U);
  ASSERT_TRUE(fs::exists(dir / "out" / "report.md"));
  const std::string md = slurp(dir / "out" / "report.md");
  EXPECT_NE(md.find("x\\|y"), std::string::npos) << md;  // a `|` in a value would end the table cell
  for (const auto& f : summary.files) EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  fs::remove_all(dir);
}

// Before: panel values `a"b` and `a b` gave one file name, the second figure overwriting the first.
TEST(ReportFolder, FigureNamesOfDifferentValuesDoNotCollide) {
  const auto dir = fresh("collide");
  {
    std::ofstream f(dir / "r.jsonl");
    for (const char* sub : {R"("a\"b")", R"("a b")"})
      for (int m : {4, 8})
        f << R"({"kind": "embed", "params": {"super_modules": )" << m << R"(, "sub_modules": )" << sub
          << R"(}, "status": "ok", "counters": {"iterations": 3}, "measured": {"seconds": 0.1}})" << '\n';
  }
  const auto summary = cp::write_report((dir / "r.jsonl").string(), (dir / "out").string());
  const std::set<std::string> distinct(summary.files.begin(), summary.files.end());
  EXPECT_EQ(distinct.size(), summary.files.size());
  EXPECT_EQ(summary.files.size(), 5U);  // report.md, seconds and iterations for each of the two panels
  fs::remove_all(dir);
}

// Before: the report of a file, a device or a symbolic link loop failed with a filesystem_error (exit 4).
TEST(ReportFolder, AnOutputThatIsNotAFolderIsAnInputError) {
  const auto dir = fresh("notdir");
  { std::ofstream(dir / "r.jsonl") << R"({"kind": "embed", "params": {}})" << '\n'; }
  { std::ofstream(dir / "file") << "x"; }
  fs::create_symlink(dir / "loop-a", dir / "loop-b");
  fs::create_symlink(dir / "loop-b", dir / "loop-a");
  for (const std::string& target : {(dir / "file").string(), std::string("/dev/null"), (dir / "loop-a").string()})
    EXPECT_THROW((void)cp::write_report((dir / "r.jsonl").string(), target), mrs::InputError) << target;
  fs::remove_all(dir);
}

}  // namespace
