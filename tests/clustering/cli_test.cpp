// SPDX-License-Identifier: BSD-3-Clause
// `mrs cluster` as a user runs it: exit code 0 with checked output, 2 with one clear message for bad parameters.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "mrs/test_support/run_tool.hpp"

namespace {

mrs::test_support::ToolOutcome run(const std::string& arguments) {
  return mrs::test_support::run_tool(MRS_CLI_BINARY, arguments);
}

// A 2x3 plate with energies, and the same plate with one negative energy.
std::string write_plate(const std::string& name, double energy_of_4) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream out(path);
  out << R"({"format": "mrs-design-1", "name": "plate", "modules": [)";
  for (int i = 0; i < 6; ++i) {
    out << (i ? "," : "") << R"({"id": )" << i << R"(, "cell": [)" << i % 3 << ", " << i / 3 << R"(, 0], "energy": )"
        << (i == 4 ? energy_of_4 : 10.0 + i) << "}";
  }
  out << "]}";
  return path;
}

TEST(ClusterCommand, PrintsCheckedClustersAsJson) {
  const auto plate = write_plate("plate.json", 14.0);
  const auto out = run("cluster " + plate + " --n 2 --N 3 --T 1 --actions 1 --json");
  ASSERT_EQ(out.code, 0) << out.output;
  EXPECT_NE(out.output.find("\"verified\": true"), std::string::npos) << out.output;
  // Modules 1 and 4 have three neighbours; 4 has more energy, so it roots the inter-cluster tree.
  EXPECT_NE(out.output.find("\"root\": 4"), std::string::npos) << out.output;
  EXPECT_NE(out.output.find("\"protocol\": \"centralised\""), std::string::npos) << out.output;
}

TEST(ClusterCommand, SaysSoWhenItFallsBack) {
  const auto plate = write_plate("plate_fallback.json", 14.0);
  const auto out = run("cluster " + plate + " --N 6");
  ASSERT_EQ(out.code, 0) << out.output;
  EXPECT_NE(out.output.find("fell back to module 5"), std::string::npos) << out.output;
}

TEST(ClusterCommand, RejectsBadParametersWithExitCode2) {
  const auto plate = write_plate("plate_bad.json", 14.0);
  const std::array<std::pair<const char*, const char*>, 6> cases{{
      {"--N 0", "mrs: --N: expected an integer from 1 to 1000000000, got 0"},
      {"--n 0", "mrs: --n: expected an integer from 1 to 1000000, got 0"},
      {"--T -1", "mrs: --T: expected an integer from 0 to 4294967295, got -1"},
      {"--I -2", "mrs: --I: expected a number from 0 to 1e+300, got -2"},
      {"--packet-cost -1", "mrs: --packet-cost: expected a number from 0 to 1e+06, got -1"},
      {"--actions -3", "mrs: --actions: expected an integer from 0 to 4294967295, got -3"},
  }};
  for (const auto& [flag, needle] : cases) {
    const auto out = run("cluster " + plate + " " + flag);
    EXPECT_EQ(out.code, 2) << flag << ": " << out.output;
    EXPECT_NE(out.output.find(needle), std::string::npos) << flag << ": " << out.output;
  }
}

TEST(ClusterCommand, ChargesPacketsUnderTheChosenAccountingAndMedium) {
  const auto plate = write_plate("plate_modes.json", 14.0);
  const auto protocol = run("cluster " + plate + " --n 2 --N 3 --T 1 --actions 1 --json");
  const auto thesis =
      run("cluster " + plate + " --n 2 --N 3 --T 1 --actions 1 --accounting thesis --medium broadcast --json");
  ASSERT_EQ(protocol.code, 0) << protocol.output;
  ASSERT_EQ(thesis.code, 0) << thesis.output;
  EXPECT_NE(protocol.output.find("\"accounting\": \"protocol\""), std::string::npos) << protocol.output;
  EXPECT_NE(thesis.output.find("\"accounting\": \"thesis\""), std::string::npos) << thesis.output;
  EXPECT_NE(thesis.output.find("\"medium\": \"broadcast\""), std::string::npos) << thesis.output;
  EXPECT_NE(thesis.output.find("\"root_flood\""), std::string::npos) << thesis.output;
  EXPECT_EQ(thesis.output.find("\"neighbour_discovery\""), std::string::npos) << thesis.output;
  EXPECT_NE(protocol.output.find("\"neighbour_discovery\""), std::string::npos) << protocol.output;
  for (const char* bad : {"--accounting exact", "--medium radio", "--accounting"}) {
    const auto out = run("cluster " + plate + " " + bad);
    EXPECT_EQ(out.code, 2) << bad << ": " << out.output;
  }
  EXPECT_EQ(run("scenario roombots --modules 30 --medium radio").code, 2);
  EXPECT_EQ(run("mission roombots --accounting exact").code, 2);
}

TEST(ClusterCommand, RejectsNegativeEnergiesAndDefaultsMissingOnesSayingSo) {
  const auto negative = run("cluster " + write_plate("plate_negative.json", -1.0));
  EXPECT_EQ(negative.code, 2) << negative.output;
  EXPECT_NE(negative.output.find("modules[4].energy"), std::string::npos) << negative.output;
  const std::string bare = ::testing::TempDir() + "bare.json";
  std::ofstream(bare) << R"({"format": "mrs-design-1", "name": "pair", "modules": [{"id": 0, "cell": [0,0,0]},
                           {"id": 1, "cell": [1,0,0]}]})";
  // A design without energies (as `mrs generate` writes them) clusters with Table 4.1's E/mu, and says so.
  const auto missing = run("cluster " + bare);
  EXPECT_EQ(missing.code, 0) << missing.output;
  EXPECT_NE(missing.output.find("2 modules without energy start with 20 units"), std::string::npos) << missing.output;
  EXPECT_EQ(run("cluster " + bare + " --energy -4").code, 2);
  EXPECT_EQ(run("cluster " + bare + " --energy 4").code, 0);
}

}  // namespace

namespace {

TEST(ScenarioRoombots, RunsTheThirtyModuleScenarioAsJson) {
  const auto out = run("scenario roombots --modules 30 --json");
  ASSERT_EQ(out.code, 0) << out.output;
  EXPECT_NE(out.output.find("\"to\": \"table\""), std::string::npos);
  EXPECT_NE(out.output.find("\"centralised\""), std::string::npos);
  EXPECT_NE(out.output.find("\"clique_grid\""), std::string::npos);
  // Packets per module per transition under each mode beside the thesis' 3, and Fig. 4.3's statistic and trends.
  EXPECT_NE(out.output.find("\"packets_per_module_per_transition\""), std::string::npos);
  EXPECT_NE(out.output.find("\"thesis_packets_per_module\": 3.0"), std::string::npos) << out.output.substr(0, 400);
  EXPECT_NE(out.output.find("\"accounting\": \"thesis\""), std::string::npos);
  EXPECT_NE(out.output.find("\"medium\": \"broadcast\""), std::string::npos);
  EXPECT_NE(out.output.find("\"clique_share\""), std::string::npos);
  EXPECT_NE(out.output.find("\"clique_trends\""), std::string::npos);
  // Actions per module per transition beside the thesis' 2.5 (75 actions / 30 modules) and its claim, checked.
  EXPECT_NE(out.output.find("\"actions_per_module_per_transition\""), std::string::npos);
  EXPECT_NE(out.output.find("\"thesis\": 2.5"), std::string::npos);
  EXPECT_NE(out.output.find("\"thesis_claim_holds\""), std::string::npos);
}

TEST(ScenarioRoombots, RejectsTooFewModulesWithExitCode2) {
  const auto out = run("scenario roombots --modules 5");
  EXPECT_EQ(out.code, 2) << out.output;
  EXPECT_NE(out.output.find("at least 10 modules"), std::string::npos) << out.output;
}

}  // namespace
