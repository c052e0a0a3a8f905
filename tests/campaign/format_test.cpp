// SPDX-License-Identifier: BSD-3-Clause
// Campaign files: every error names the JSON path and what was expected; expansion gives stable ids.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "mrs/campaign/campaign.hpp"
#include "mrs/core/error.hpp"

namespace {

using mrs::campaign::parse_campaign;

// The position of the InputError that parsing `text` throws ("" if it does not throw).
std::string error_position(const std::string& text, std::string* message = nullptr) {
  try {
    (void)parse_campaign(text, "c.json");
  } catch (const mrs::InputError& e) {
    if (message != nullptr) *message = e.message();
    EXPECT_EQ(e.source(), "c.json");
    return e.position();
  }
  return "(no error)";
}

std::string with(const std::string& body) {
  return R"({"format": "mrs-campaign-1", "name": "t", "kind": "embed", )" + body + "}";
}

TEST(CampaignFormat, RejectsAWrongFormatString) {
  std::string msg;
  EXPECT_EQ(error_position(R"({"format": "mrs-design-1", "kind": "embed"})", &msg), "format");
  EXPECT_NE(msg.find("mrs-campaign-1"), std::string::npos);
}

TEST(CampaignFormat, RejectsUnknownKeysKindsAndParameters) {
  EXPECT_EQ(error_position(with(R"("grid": {"sub_modules": [1]}, "colour": 1)")), "colour");
  EXPECT_EQ(error_position(R"({"format": "mrs-campaign-1", "kind": "embedd"})"), "kind");
  std::string msg;
  EXPECT_EQ(error_position(with(R"("grid": {"sub_modulez": [1], "super_modules": [4]})"), &msg), "grid.sub_modulez");
  EXPECT_NE(msg.find("sub_modules"), std::string::npos) << msg;  // the message lists the known parameters
}

TEST(CampaignFormat, NamesTheOffendingAxisElement) {
  EXPECT_EQ(error_position(with(R"("grid": [{"sub_modules": [1], "super_modules": [4]},
                                            {"sub_modules": [1, "x"], "super_modules": [4]}])")),
            "grid[1].sub_modules[1]");
  EXPECT_EQ(error_position(with(R"("grid": {"sub_modules": [1], "super_modules": [4], "algorithm": ["set", "sett"]})")),
            "grid.algorithm[1]");
  EXPECT_EQ(error_position(with(R"("grid": {"sub_modules": [0], "super_modules": [4]})")), "grid.sub_modules[0]");
}

TEST(CampaignFormat, RejectsBadRangesEmptyAxesAndRepeats) {
  EXPECT_EQ(error_position(with(R"("grid": {"sub_modules": {"from": 5, "to": 1}, "super_modules": [4]})")),
            "grid.sub_modules");
  EXPECT_EQ(error_position(with(R"("grid": {"sub_modules": {"from": 1, "to": 5, "step": 0}, "super_modules": [4]})")),
            "grid.sub_modules.step");
  EXPECT_EQ(error_position(with(R"("grid": {"sub_modules": [], "super_modules": [4]})")), "grid.sub_modules");
  EXPECT_EQ(error_position(with(R"("grid": {"sub_modules": [3, 3], "super_modules": [4]})")), "grid.sub_modules");
  EXPECT_EQ(error_position(with(R"("grid": {"sub_modules": {"from": 1, "to": 2, "by": 1}, "super_modules": [4]})")),
            "grid.sub_modules.by");
}

TEST(CampaignFormat, RejectsMissingAndDoublyGivenParameters) {
  std::string msg;
  EXPECT_EQ(error_position(with(R"("grid": {"sub_modules": [3]})"), &msg), "grid");
  EXPECT_NE(msg.find("super_modules"), std::string::npos) << msg;
  EXPECT_EQ(
      error_position(with(R"("params": {"seed": 1}, "grid": {"seed": [2], "sub_modules": [1], "super_modules": [4]})")),
      "grid.seed");
  EXPECT_EQ(error_position(with(R"("params": {"sub": "chiar"}, "grid": {"sub_modules": [1], "super_modules": [4]})")),
            "params.sub");
  EXPECT_EQ(
      error_position(with(R"("params": {"super": "contraction"}, "grid": {"sub_modules": [1], "super_modules": [4]})")),
      "params.super");
  EXPECT_EQ(
      error_position(with(R"("params": {"sub": {"path": "x"}}, "grid": {"sub_modules": [1], "super_modules": [4]})")),
      "params.sub.path");
  EXPECT_EQ(error_position(
                with(R"("grid": {"sub_modules": [1], "super_modules": [4]}, "require": [["sub_modules", "=<", 3]])")),
            "require[0][1]");
}

TEST(CampaignFormat, ASyntaxErrorGivesLineAndColumn) {
  EXPECT_EQ(error_position("{\"format\": \"mrs-campaign-1\",\n \"kind\": }").rfind("line 2", 0), 0U);
}

TEST(CampaignExpansion, IsTheProductOfTheAxesFilteredByRequire) {
  const auto c = parse_campaign(with(R"("grid": [{"sub_modules": {"from": 100, "to": 300, "step": 100},
      "super_modules": [200, 500], "seed": {"from": 1, "to": 3}}, {"sub_modules": [7], "super_modules": [8]}],
      "require": [["sub_modules", "<=", "super_modules"]])"),
                                "c.json");
  // 3 x 2 x 3 = 18 minus sub 300 > super 200 (3 seeds) = 15, plus 1.
  EXPECT_EQ(c.jobs.size(), 16U);
  EXPECT_EQ(c.jobs.front().id, "embed:seed=1,sub_modules=100,super_modules=200");
  EXPECT_EQ(c.jobs.back().id, "embed:sub_modules=7,super_modules=8");
  std::set<std::string> ids;
  for (const auto& j : c.jobs) ids.insert(j.id);
  EXPECT_EQ(ids.size(), c.jobs.size());
}

TEST(CampaignExpansion, IdsAreStableWhenTheGridGrows) {
  const auto small =
      parse_campaign(with(R"("grid": {"sub_modules": [10, 20], "super_modules": [40], "algorithm": ["set"]})"), "a");
  const auto big = parse_campaign(
      with(R"("grid": {"sub_modules": [5, 10, 20], "super_modules": [40, 80], "algorithm": ["fset", "set"]})"), "b");
  std::set<std::string> ids;
  for (const auto& j : big.jobs) ids.insert(j.id);
  ASSERT_EQ(small.jobs.size(), 2U);
  for (const auto& j : small.jobs) EXPECT_EQ(ids.count(j.id), 1U) << j.id;
}

TEST(CampaignExpansion, RejectsTwoJobsWithTheSameParameters) {
  std::string msg;
  EXPECT_EQ(
      error_position(
          with(R"("grid": [{"sub_modules": [1], "super_modules": [4]}, {"sub_modules": [1], "super_modules": [4]}])"),
          &msg),
      "grid[1]");
  EXPECT_NE(msg.find("same parameters"), std::string::npos);
}

TEST(CampaignExpansion, ShippedCampaignsParse) {
  for (const char* name : {"ci-small", "thesis-ch5-embedding", "thesis-ch4-run", "oracle-embed-1e6",
                           "oracle-embed-small", "oracle-plan", "missions", "decide-epsilon", "plan-catalogue"}) {
    const auto c = mrs::campaign::read_campaign(std::string(MRS_SOURCE_DIR) + "/campaigns/" + name + ".json");
    EXPECT_GT(c.jobs.size(), 0U) << name;
    const std::string n = name;
    if (n == "thesis-ch5-embedding") {
      EXPECT_EQ(c.jobs.size(), 16U * 2 + 16U * 4);  // n_b <= n_p: 16 pairs
    }
    if (n == "thesis-ch4-run") {
      EXPECT_EQ(c.jobs.size(), 54U);
    }
    if (n == "oracle-embed-1e6") {
      EXPECT_EQ(c.jobs.size() * 1000, 1'000'000U);
    }
  }
}

}  // namespace
