// SPDX-License-Identifier: BSD-3-Clause
// The campaign's names come from the one tables: job kinds round-trip, and `mrs embed --algorithm` and a
// campaign's "algorithm" accept exactly the names of embedding::kAlgorithms (a campaign once refused
// "topological", which `mrs embed` took).
#include <gtest/gtest.h>

#include <string>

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

}  // namespace
