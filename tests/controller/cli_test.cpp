// SPDX-License-Identifier: BSD-3-Clause
// The controller through the tool: `mrs scenario mtran --json`, `mrs mission`, and mission_json's content.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "mrs/controller/mission.hpp"
#include "mrs/test_support/run_tool.hpp"

namespace {

TEST(MissionJson, NamesEveryPeriodTransitionAndModuleEnergy) {
  mrs::controller::BuiltinMission b = mrs::controller::builtin_mission("mtran", 30);
  b.mission.script = {"mtran-chair", "stroller"};
  b.params.module_energy = 1000.0;
  const mrs::controller::MissionResult r = mrs::controller::run_mission(b.mission, b.params);
  const nlohmann::json j = nlohmann::json::parse(mrs::controller::mission_json(r));
  EXPECT_EQ(j.at("mission"), "mtran");
  EXPECT_EQ(j.at("status"), "completed");
  EXPECT_EQ(j.at("verified"), true);
  ASSERT_EQ(j.at("periods").size(), 2U);
  EXPECT_TRUE(j.at("periods")[0].at("transition").is_null());
  const auto& t = j.at("periods")[1].at("transition");
  EXPECT_EQ(t.at("from"), "mtran-chair");
  EXPECT_EQ(t.at("to"), "stroller");
  EXPECT_EQ(t.at("plan_checked"), true);
  EXPECT_EQ(t.at("clusters_checked"), true);
  EXPECT_EQ(t.at("modules").size(), 30U);
  EXPECT_EQ(j.at("energy").size(), 30U);
  EXPECT_TRUE(j.at("stopped_module").is_null());
}

#ifdef MRS_CLI_BINARY
using Outcome = mrs::test_support::ToolOutcome;

Outcome run_tool(const std::string& arguments) { return mrs::test_support::run_tool(MRS_CLI_BINARY, arguments); }

TEST(MissionCli, ScenarioMtranPrintsACheckedMissionAsJson) {
  const Outcome o = run_tool("scenario mtran --energy 1000 --json");
  ASSERT_EQ(o.code, 0) << o.output;
  const nlohmann::json j = nlohmann::json::parse(o.output);
  EXPECT_EQ(j.at("mission"), "mtran");
  EXPECT_EQ(j.at("verified"), true);
  EXPECT_EQ(j.at("periods").size(), 4U);
}

TEST(MissionCli, TheTableBudgetStopsTheMtranMissionNamingAModule) {
  // Table 4.1 gives a 30-module robot 20 units per module; the checked M-TRAN plans need more than that over the
  // mission's three transitions (README, "How the thesis' claims compare"), so the mission must stop.
  const Outcome o = run_tool("scenario mtran --json");
  ASSERT_EQ(o.code, 0) << o.output;
  const nlohmann::json j = nlohmann::json::parse(o.output);
  ASSERT_EQ(j.at("status"), "energy-exhausted") << j.at("note");
  const std::string module = j.at("stopped_module").get<std::string>();
  const std::size_t period = j.at("stopped_period").get<std::size_t>();
  // The named module is one of the robot's, the stopping period is the last one run, its transition was not
  // carried out, and the named module is among those that could not pay for it.
  ASSERT_GE(period, 1U);
  ASSERT_EQ(j.at("periods").size(), period + 1);
  const auto& t = j.at("periods")[period].at("transition");
  EXPECT_EQ(t.at("executed"), false);
  bool named_is_short = false;
  for (const auto& m : t.at("modules")) {
    if (m.at("module") != module) continue;
    for (const auto& e : j.at("energy")) {
      if (e.at("module") == module) named_is_short = m.at("consumed").get<double>() > e.at("residual").get<double>();
    }
  }
  EXPECT_TRUE(named_is_short) << "module " << module;
  EXPECT_NE(j.at("note").get<std::string>().find("module " + module), std::string::npos) << j.at("note");
  for (const auto& m : j.at("energy")) EXPECT_GE(m.at("residual").get<double>(), 0.0);
}

TEST(MissionCli, AnUnknownMissionIsAUsageError) {
  const Outcome o = run_tool("mission mars-rover");
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("unknown mission"), std::string::npos) << o.output;
}

TEST(MissionCli, ReadingsAreOnlyForTheSensingMission) {
  const Outcome o = run_tool("mission roombots --readings /nonexistent.csv");
  EXPECT_EQ(o.code, 2) << o.output;
}
#endif

}  // namespace
