// SPDX-License-Identifier: BSD-3-Clause
// The campaign's names come from the one tables: job kinds round-trip, and `mrs embed --algorithm` and a
// campaign's "algorithm" accept exactly the names of embedding::kAlgorithms (a campaign once refused
// "topological", which `mrs embed` took), and `mrs plan` and a plan campaign the names of planning's tables.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "mrs/campaign/campaign.hpp"
#include "mrs/core/error.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/test_support/run_tool.hpp"

namespace {

namespace cp = mrs::campaign;

const std::string kTool = MRS_TOOL;
const std::string kStar = std::string(MRS_SOURCE_DIR) + "/docs/examples/star.json";

std::string campaign_with(const std::string& kind, const std::string& algorithm) {
  const std::string sizes = kind == "embed" ? R"(, "grid": {"sub_modules": [5], "super_modules": [10]})" : "";
  return R"({"format": "mrs-campaign-1", "kind": ")" + kind + R"(", "params": {"algorithm": ")" + algorithm + R"("})" +
         sizes + "}";
}

TEST(CampaignNames, EveryJobKindRoundTrips) {
  ASSERT_EQ(cp::kJobKinds.size(), static_cast<std::size_t>(cp::JobKind::oracle_plan) + 1);
  for (const auto& row : cp::kJobKinds) {
    EXPECT_EQ(cp::to_string(row.value), row.name);
    EXPECT_EQ(cp::job_kind_from_string(row.name), row.value) << row.name;
  }
  EXPECT_FALSE(cp::job_kind_from_string("oracle_embed").has_value());
}

TEST(CampaignNames, AnUnknownKindIsRefusedWithEveryKindListed) {
  try {
    (void)cp::parse_campaign(R"({"format": "mrs-campaign-1", "kind": "embedd"})", "c.json");
    FAIL() << "an unknown kind was accepted";
  } catch (const mrs::InputError& e) {
    for (const auto& row : cp::kJobKinds) EXPECT_NE(e.message().find(row.name), std::string::npos) << e.message();
  }
}

TEST(CampaignNames, EmbedAndSweepAcceptTheSameAlgorithms) {
  for (const auto& row : mrs::embedding::kAlgorithms) {
    const std::string name(row.name);
    const auto r = mrs::test_support::run_tool(kTool, "embed --algorithm " + name + " " + kStar + " " + kStar);
    EXPECT_NE(r.code, 2) << "mrs embed refuses " << name << ": " << r.output;
    for (const std::string kind : {"embed", "oracle-embed"}) {
      EXPECT_NO_THROW((void)cp::parse_campaign(campaign_with(kind, name), "c.json")) << kind << " refuses " << name;
    }
  }
  // And both refuse a name without a row.
  EXPECT_EQ(mrs::test_support::run_tool(kTool, "embed --algorithm sett " + kStar + " " + kStar).code, 2);
  EXPECT_THROW((void)cp::parse_campaign(campaign_with("embed", "sett"), "c.json"), mrs::InputError);
}

TEST(CampaignNames, PlanAndSweepAcceptTheSamePlanners) {
  for (const auto& row : mrs::planning::kPlanners) {
    const std::string name(row.name);
    const std::string c =
        R"({"format": "mrs-campaign-1", "kind": "plan", "params": {"modules": 6, "planner": ")" + name + R"("}})";
    EXPECT_NO_THROW((void)cp::parse_campaign(c, "c.json")) << "a plan campaign refuses " << name;
    const auto r = mrs::test_support::run_tool(kTool, "plan --planner " + name + " --help");
    EXPECT_EQ(r.code, 0) << "mrs plan refuses " << name << ": " << r.output;
  }
  EXPECT_THROW((void)cp::parse_campaign(
                   R"({"format": "mrs-campaign-1", "kind": "plan", "params": {"modules": 6, "planner": "portfolio"}})",
                   "c.json"),
               mrs::InputError);
}

// Every choice of `mrs plan` beside the planner: the option and a plan campaign's parameter accept each row's name
// of its table, and both refuse a name without a row (the tool with one line naming the valid ones).
template <class E, std::size_t N>
void expect_plan_and_sweep_accept(const std::array<mrs::NameRow<E>, N>& table, const std::string& option,
                                  const std::string& param) {
  const auto campaign = [&](const std::string& name) {
    return R"({"format": "mrs-campaign-1", "kind": "plan", "params": {"modules": 6, ")" + param + R"(": ")" + name +
           R"("}})";
  };
  for (const auto& row : table) {
    const std::string name(row.name);
    EXPECT_NO_THROW((void)cp::parse_campaign(campaign(name), "c.json")) << param << " refuses " << name;
    const auto r = mrs::test_support::run_tool(kTool, "plan " + option + " " + name + " --help");
    EXPECT_EQ(r.code, 0) << "mrs plan " << option << " refuses " << name << ": " << r.output;
  }
  EXPECT_THROW((void)cp::parse_campaign(campaign("nope"), "c.json"), mrs::InputError) << param;
  const auto r = mrs::test_support::run_tool(kTool, "plan " + option + " nope " + kStar + " " + kStar);
  EXPECT_EQ(r.code, 2) << option << ": " << r.output;
  EXPECT_NE(r.output.find(std::string(table.back().name)), std::string::npos) << r.output;
}

TEST(CampaignNames, PlanAndSweepAcceptTheSameAssignmentsPlacementsOmplPlannersAndRounds) {
  expect_plan_and_sweep_accept(mrs::planning::kAssignments, "--assignment", "assignment");
  expect_plan_and_sweep_accept(mrs::planning::kPlacements, "--place", "placement");
  expect_plan_and_sweep_accept(mrs::planning::kOmplPlanners, "--ompl-planner", "ompl_planner");
  expect_plan_and_sweep_accept(mrs::planning::kRounds, "--rounds", "rounds");
}

// The docs' choice lists (`--place as-given|overlap|best` in docs/ and the READMEs) name exactly the rows of the
// option's table: every listed name is a row, and every row but "auto" is listed.
std::vector<std::string> documented_lists(const std::string& option) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files{fs::path(MRS_SOURCE_DIR) / "README.md"};
  for (const auto& e : fs::recursive_directory_iterator(fs::path(MRS_SOURCE_DIR) / "docs")) {
    if (e.path().extension() == ".md") files.push_back(e.path());
  }
  for (const auto& e : fs::directory_iterator(MRS_SOURCE_DIR)) {
    if (fs::exists(e.path() / "README.md") && e.path().filename() != "build") files.push_back(e.path() / "README.md");
  }
  const std::regex list("--" + option + R"( ([A-Za-z-]+(?:\\?\|[A-Za-z-]+)+))");
  std::vector<std::string> lists;
  for (const auto& f : files) {
    std::ifstream in(f);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::sregex_iterator it(text.begin(), text.end(), list), end; it != end; ++it) lists.push_back((*it)[1]);
  }
  return lists;
}

template <class E, std::size_t N>
void expect_documented_as_in(const std::array<mrs::NameRow<E>, N>& table, const std::string& option) {
  const std::vector<std::string> names = mrs::names_of(table);
  for (const std::string& text : documented_lists(option)) {
    std::set<std::string> listed;
    std::stringstream in(std::regex_replace(text, std::regex(R"(\\)"), ""));
    for (std::string name; std::getline(in, name, '|');) {
      listed.insert(name);
      EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << "--" << option << " " << text;
    }
    for (const std::string& name : names) {
      if (name != "auto") {
        EXPECT_EQ(listed.count(name), 1U) << "--" << option << " " << text << " lacks " << name;
      }
    }
  }
}

TEST(CampaignNames, TheDocsListTheChoicesOfTheTables) {
  EXPECT_FALSE(documented_lists("place").empty());
  expect_documented_as_in(mrs::planning::kPlacements, "place");
  expect_documented_as_in(mrs::planning::kAssignments, "assignment");
  expect_documented_as_in(mrs::planning::kRounds, "rounds");
  expect_documented_as_in(mrs::planning::kPlanners, "planner");
  expect_documented_as_in(mrs::planning::kOmplPlanners, "ompl-planner");
  expect_documented_as_in(mrs::embedding::kAlgorithms, "algorithm");
}

}  // namespace
