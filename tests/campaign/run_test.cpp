// SPDX-License-Identifier: BSD-3-Clause
// Running campaigns: result lines, thread-count independence, resume after a kill, MPI against threads, oracle
// jobs, the report and the tool's messages.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "mrs/campaign/campaign.hpp"
#include "mrs/campaign/report.hpp"
#include "mrs/campaign/run.hpp"
#include "mrs/core/error.hpp"
#include "mrs/test_support/run_tool.hpp"

namespace {

namespace fs = std::filesystem;
namespace cp = mrs::campaign;

// A fresh folder for one test, removed when the test ends.
class Scratch {
 public:
  explicit Scratch(const std::string& name)
      : path_(fs::temp_directory_path() / ("mrs-campaign-test-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

Scratch scratch(const std::string& name) { return Scratch(name); }

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

std::multiset<std::string> comparable(const fs::path& file) {
  std::multiset<std::string> out;
  for (const auto& l : lines_of(file)) out.insert(cp::without_measured(l));
  return out;
}

std::string campaign_file(const std::string& name) {
  return std::string(MRS_SOURCE_DIR) + "/campaigns/" + name + ".json";
}

const std::string kTool = MRS_TOOL;

TEST(CampaignRun, WritesOneCompleteLinePerJobWithTheTimingFieldsApart) {
  const auto dir = scratch("lines");
  const auto c = cp::read_campaign(campaign_file("ci-small"));
  const auto s = cp::run_campaign(c, {(dir / "r.jsonl").string(), 2, false, "", {}});
  EXPECT_EQ(s.ran, c.jobs.size());
  EXPECT_EQ(s.failed, 0U);
  const auto lines = lines_of(dir / "r.jsonl");
  ASSERT_EQ(lines.size(), c.jobs.size());
  std::set<std::string> ids;
  for (const auto& l : lines) {
    const auto j = nlohmann::json::parse(l);
    ids.insert(j.at("id").get<std::string>());
    EXPECT_EQ(j.at("status"), "ok") << l;
    EXPECT_TRUE(j.at("measured").contains("seconds"));
    EXPECT_TRUE(j.at("measured").contains("peak_rss_kib"));
    // Contractions embed by construction; every yes carries a checked witness.
    if (j.at("params").at("sub") == "contraction" && j.at("params").at("algorithm") != "fset") {
      EXPECT_EQ(j.at("answer"), "yes") << l;
    }
    if (j.at("answer") == "yes") {
      EXPECT_EQ(j.at("counters").at("verified"), true) << l;
    }
    EXPECT_EQ(cp::without_measured(l).find("measured"), std::string::npos);
  }
  EXPECT_EQ(ids.size(), c.jobs.size());
}

TEST(CampaignRun, ResultsDoNotDependOnTheNumberOfThreads) {
  const auto dir = scratch("threads");
  const auto c = cp::read_campaign(campaign_file("oracle-embed-small"));
  (void)cp::run_campaign(c, {(dir / "one.jsonl").string(), 1, false, "", {}});
  (void)cp::run_campaign(c, {(dir / "three.jsonl").string(), 3, false, "", {}});
  const auto one = comparable(dir / "one.jsonl");
  EXPECT_EQ(one.size(), c.jobs.size());
  EXPECT_EQ(one, comparable(dir / "three.jsonl"));
}

TEST(CampaignRun, RefusesToOverwriteResultsWithoutResume) {
  const auto dir = scratch("refuse");
  const auto c = cp::read_campaign(campaign_file("decide-epsilon"));
  const std::string out = (dir / "r.jsonl").string();
  { std::ofstream(out) << "{\"id\": \"x\"}\n"; }
  try {
    (void)cp::run_campaign(c, {out, 1, false, "", {}});
    FAIL() << "an existing results file was accepted without --resume";
  } catch (const mrs::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
  }
  EXPECT_EQ(lines_of(out).size(), 1U);  // untouched
}

TEST(CampaignRun, ResumeCutsATornLastLineAndRunsOnlyWhatIsMissing) {
  const auto dir = scratch("torn");
  const auto c = cp::read_campaign(campaign_file("decide-epsilon"));
  const std::string out = (dir / "r.jsonl").string();
  // Two complete lines of real jobs, then half a line (a crash in the middle of a write).
  {
    std::ofstream f(out);
    f << cp::run_job(c, c.jobs[0], {}) << '\n' << cp::run_job(c, c.jobs[1], {}) << '\n' << R"({"id": "decide:eps)";
  }
  const auto s = cp::run_campaign(c, {out, 2, true, "", {}});
  EXPECT_EQ(s.skipped, 2U);
  EXPECT_EQ(s.ran, c.jobs.size() - 2);
  std::map<std::string, int> count;
  for (const auto& l : lines_of(out)) ++count[nlohmann::json::parse(l).at("id").get<std::string>()];
  EXPECT_EQ(count.size(), c.jobs.size());
  for (const auto& [id, n] : count) EXPECT_EQ(n, 1) << id;
}

TEST(CampaignRun, AResumedRunAfterAKillHasEveryJobExactlyOnce) {
  const auto dir = scratch("kill");
  const std::string out = (dir / "r.jsonl").string();
  // Long enough (a few seconds) that the kill lands in the middle.
  const std::string campaign = (dir / "c.json").string();
  {
    std::ofstream(campaign) << R"({"format": "mrs-campaign-1", "kind": "oracle-embed",
        "params": {"cases": 60, "sub_max": 6, "super_max": 7}, "grid": {"family": ["tree", "lattice"], "seed": {"from": 1, "to": 5}}})";
  }
  const auto c = cp::read_campaign(campaign);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::execl(kTool.c_str(), kTool.c_str(), "sweep", campaign.c_str(), "-o", out.c_str(), "--jobs", "2", "--quiet",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it once a few lines are in (or after 60 s, whatever it wrote by then).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && lines_of(out).size() < 3)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  const std::size_t before = lines_of(out).size();
  ASSERT_GE(before, 1U);
  ASSERT_LT(before, c.jobs.size()) << "the run finished before it could be killed; the test proves nothing";
  const auto r = mrs::test_support::run_tool(kTool, "sweep " + campaign + " -o " + out + " --resume --jobs 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find(std::to_string(before) + " already done"), std::string::npos) << r.output;
  std::map<std::string, int> count;
  for (const auto& l : lines_of(out)) ++count[nlohmann::json::parse(l).at("id").get<std::string>()];
  EXPECT_EQ(count.size(), c.jobs.size());
  for (const auto& [id, n] : count) EXPECT_EQ(n, 1) << id;
  // And the resumed file equals a fresh run's, line set for line set.
  (void)cp::run_campaign(c, {(dir / "fresh.jsonl").string(), 2, false, "", {}});
  EXPECT_EQ(comparable(out), comparable(dir / "fresh.jsonl"));
}

TEST(CampaignRun, MpiRunEqualsThreadRunLineSetForLineSet) {
  const std::string mpirun = MRS_MPIRUN;
  if (!cp::mpi_built()) GTEST_SKIP() << "MPI is not built (" << cp::mpi_instructions() << ")";
  if (mpirun.empty() || mpirun.find("NOTFOUND") != std::string::npos)
    GTEST_SKIP() << "MPI is built but CMake found no mpirun (install openmpi-bin: scripts/install-deps.sh)";
  const auto dir = scratch("mpi");
  const std::string campaign = campaign_file("ci-small");
  const auto threads =
      mrs::test_support::run_tool(kTool, "sweep " + campaign + " -o " + (dir / "threads.jsonl").string() + " --jobs 2");
  ASSERT_EQ(threads.code, 0) << threads.output;
  // Under the asan-ubsan preset, LeakSanitizer reports OpenMPI's allocations from MPI_Init at exit, in plugins it
  // has already unloaded (frames of "<unknown module>", which no suppression can name): leak checking is off for
  // the two ranks only (the thread runs above keep it on for the same jobs); address and UB checks stay on.
  // OpenMPI refuses root without both ALLOW variables; --oversubscribe lets 2 ranks start on any machine.
  const auto mpi = mrs::test_support::run_tool(
      "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 "
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 " +
          mpirun,
      "-np 2 --oversubscribe " + kTool + " sweep " + campaign + " -o " + (dir / "mpi.jsonl").string());
  ASSERT_EQ(mpi.code, 0) << mpi.output;
  EXPECT_NE(mpi.output.find("1 worker ranks"), std::string::npos) << mpi.output;
  const auto a = comparable(dir / "threads.jsonl");
  EXPECT_EQ(a.size(), cp::read_campaign(campaign).jobs.size());
  EXPECT_EQ(a, comparable(dir / "mpi.jsonl"));
}

TEST(CampaignRun, WithoutMpiAnMpiLaunchSaysHowToGetIt) {
  if (cp::mpi_built()) GTEST_SKIP() << "this build has MPI";
  const auto dir = scratch("nompi");
  const auto r = mrs::test_support::run_tool(
      "OMPI_COMM_WORLD_SIZE=2 " + kTool, "sweep " + campaign_file("ci-small") + " -o " + (dir / "r.jsonl").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("libopenmpi-dev"), std::string::npos) << r.output;
}

TEST(CampaignOracle, OracleEmbedAgreesOnEveryFamily) {
  for (const char* family : {"tree", "lattice", "graph"}) {
    const auto c = cp::parse_campaign(std::string(R"({"format": "mrs-campaign-1", "kind": "oracle-embed",
        "params": {"cases": 60, "family": ")") +
                                          family + R"("}, "grid": {"seed": [7]}})",
                                      "o.json");
    const auto j = nlohmann::json::parse(cp::run_job(c, c.jobs[0], {}));
    EXPECT_EQ(j.at("status"), "ok") << j.dump();
    EXPECT_EQ(j.at("counters").at("disagreements"), 0);
    EXPECT_EQ(j.at("counters").at("yes").get<int>() + j.at("counters").at("no").get<int>(), 60);
    EXPECT_GT(j.at("counters").at("yes").get<int>(), 0) << family;  // the cases are not all trivial
    EXPECT_GT(j.at("counters").at("no").get<int>(), 0) << family;
  }
}

TEST(CampaignOracle, ADisagreementWritesAReproducibleDesignPair) {
  // The placement stage answers yes or undecided, never no: against the oracle every no-instance is a
  // disagreement, which is how a wrong algorithm would show.
  const auto dir = scratch("failures");
  const auto c = cp::parse_campaign(R"({"format": "mrs-campaign-1", "kind": "oracle-embed",
      "params": {"cases": 30, "family": "lattice", "algorithm": "placement"}, "grid": {"seed": [5]}})",
                                    "o.json");
  const auto j = nlohmann::json::parse(cp::run_job(c, c.jobs[0], {(dir / "failures").string()}));
  EXPECT_EQ(j.at("status"), "disagree") << j.dump();
  ASSERT_FALSE(j.at("counters").at("failing_cases").empty());
  const auto first = j.at("counters").at("failing_cases")[0].get<std::uint64_t>();
  const std::string stem = (dir / "failures").string() +
                           "/oracle-embed_algorithm_placement_cases_30_family_lattice_seed_5-case" +
                           std::to_string(first);
  ASSERT_TRUE(fs::exists(stem + "-sub.json")) << stem;
  ASSERT_TRUE(fs::exists(stem + "-super.json"));
  // The pair is an ordinary design pair: mrs embed decides it (0 yes, 1 no), and placement alone does not.
  const auto full = mrs::test_support::run_tool(kTool, "embed " + stem + "-sub.json " + stem + "-super.json");
  EXPECT_TRUE(full.code == 0 || full.code == 1) << full.output;
  const auto placement =
      mrs::test_support::run_tool(kTool, "embed --algorithm placement " + stem + "-sub.json " + stem + "-super.json");
  EXPECT_EQ(placement.code, 3) << placement.output;
}

TEST(CampaignOracle, OraclePlanChecksEverySolvedPlan) {
  const auto c = cp::parse_campaign(R"({"format": "mrs-campaign-1", "kind": "oracle-plan",
      "params": {"cases": 10, "modules": 4}, "grid": {"planner": ["astar", "greedy"]}})",
                                    "o.json");
  for (const auto& job : c.jobs) {
    const auto j = nlohmann::json::parse(cp::run_job(c, job, {}));
    EXPECT_EQ(j.at("status"), "ok") << j.dump();
    EXPECT_GT(j.at("counters").at("solved").get<int>(), 0) << j.dump();
    EXPECT_GE(j.at("counters").at("moves").get<int>(), j.at("counters").at("lower_bound").get<int>());
    // Four modules are within the breadth-first oracle's reach: every solved plan is compared with the optimum
    // (A* must equal it, greedy must not beat it; a disagreement makes the status "disagree").
    EXPECT_EQ(j.at("counters").at("oracle_compared"), j.at("counters").at("solved")) << j.dump();
  }
}

TEST(CampaignOracle, AJobThatThrowsIsAResultLineWithItsStatus) {
  // A tree-only algorithm on general graphs: embedding::decide throws InputError inside the job.
  const auto c = cp::parse_campaign(R"({"format": "mrs-campaign-1", "kind": "oracle-embed",
      "params": {"cases": 5, "family": "graph", "algorithm": "set", "sub_max": 5}, "grid": {"seed": [3]}})",
                                    "o.json");
  const auto j = nlohmann::json::parse(cp::run_job(c, c.jobs[0], {}));
  EXPECT_EQ(j.at("status"), "error") << j.dump();
  EXPECT_FALSE(j.at("error").get<std::string>().empty());
  EXPECT_EQ(j.at("id"), c.jobs[0].id);
}

TEST(CampaignReport, DrawsATableAndFiguresFromResults) {
  const auto dir = scratch("report");
  const auto c = cp::read_campaign(campaign_file("ci-small"));
  (void)cp::run_campaign(c, {(dir / "r.jsonl").string(), 2, false, "", {}});
  const auto r = mrs::test_support::run_tool(
      kTool, "sweep --report " + (dir / "r.jsonl").string() + " -o " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream md(dir / "out" / "report.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| parameters | jobs | answers |"), std::string::npos) << text;
  EXPECT_NE(text.find("algorithm=set"), std::string::npos) << text;
  // Time, iterations, energy and messages per |M1| (2 values) = 8 figures.
  std::size_t svgs = 0;
  for (const auto& e : fs::directory_iterator(dir / "out")) svgs += e.path().extension() == ".svg" ? 1 : 0;
  EXPECT_EQ(svgs, 8U);
  EXPECT_TRUE(fs::exists(dir / "out" / "embed-iterations-sub-modules-10.svg"));
  // A results file with a broken line is an input error naming the line.
  { std::ofstream(dir / "bad.jsonl") << "{\"id\": 1, \"kind\": \"embed\", \"params\": {}}\nnot json\n"; }
  const auto bad = mrs::test_support::run_tool(
      kTool, "sweep --report " + (dir / "bad.jsonl").string() + " -o " + (dir / "o2").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("line 2"), std::string::npos) << bad.output;
}

TEST(CampaignTool, ABadCampaignExitsTwoNamingTheJsonPath) {
  const auto dir = scratch("tool");
  {
    std::ofstream(dir / "c.json")
        << R"({"format": "mrs-campaign-1", "kind": "embed", "grid": {"sub_modules": [1, -4], "super_modules": [3]}})";
  }
  const auto r =
      mrs::test_support::run_tool(kTool, "sweep " + (dir / "c.json").string() + " -o " + (dir / "r.jsonl").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("grid.sub_modules[1]"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "r.jsonl"));
  const auto onto =
      mrs::test_support::run_tool(kTool, "sweep " + campaign_file("ci-small") + " -o " + campaign_file("ci-small"));
  EXPECT_EQ(onto.code, 2) << onto.output;
}

}  // namespace
