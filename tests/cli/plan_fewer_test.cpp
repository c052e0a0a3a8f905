// SPDX-License-Identifier: BSD-3-Clause
// `mrs plan ROBOT TARGET` with fewer modules in TARGET, through the built tool: exit codes, one clear message for bad
// input, and a plan file that the other commands read back and re-check.
#include <gtest/gtest.h>

#include <string>

#include "tool_runner.hpp"

namespace mrs::testing {
namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

bool one_line(const std::string& text) { return !text.empty() && text.find('\n') == text.size() - 1; }

TEST(PlanFewer, TheIssuesTableOfFortyFormsAChairOfThirty) {
  TempDir dir;
  const std::string t40 = dir.file("t40.json"), c30 = dir.file("c30.json"), plan = dir.file("p.json");
  ASSERT_EQ(run_tool("generate table --modules 40 -o " + t40).exit_code, 0);
  ASSERT_EQ(run_tool("generate chair --modules 30 -o " + c30).exit_code, 0);
  const ToolRun run = run_tool("plan " + t40 + " " + c30 + " --json -o " + plan);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(has(run.out, "\"verified\": true")) << run.out;
  EXPECT_TRUE(has(run.out, "\"embedding\"")) << run.out;
  EXPECT_TRUE(has(run.out, "\"checked\": true")) << run.out;
  EXPECT_TRUE(has(run.out, "\"lower_bound\"")) << run.out;
  // The plan file reads back: render re-checks every move with the independent checker.
  const ToolRun render = run_tool("render " + t40 + " --plan " + plan + " -o " + dir.file("p.svg"));
  EXPECT_EQ(render.exit_code, 0) << render.err;
}

TEST(PlanFewer, ATargetThatIsAPathOfTheRobotTakesNoMove) {
  TempDir dir;
  const std::string cane = dir.file("cane.json"), chain = dir.file("chain.json");
  ASSERT_EQ(run_tool("generate cane --modules 100 -o " + cane).exit_code, 0);
  ASSERT_EQ(run_tool("generate chain --modules 30 -o " + chain).exit_code, 0);
  const ToolRun run = run_tool("plan " + cane + " " + chain);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(has(run.out, "already embeds")) << run.out;
  EXPECT_TRUE(has(run.out, "moves       0")) << run.out;
}

TEST(PlanFewer, ATargetLargerThanTheRobotIsExitTwoWithOneMessage) {
  TempDir dir;
  const std::string small = dir.file("s.json"), big = dir.file("b.json");
  ASSERT_EQ(run_tool("generate chair --modules 30 -o " + small).exit_code, 0);
  ASSERT_EQ(run_tool("generate table --modules 40 -o " + big).exit_code, 0);
  const ToolRun run = run_tool("plan " + small + " " + big);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(one_line(run.err)) << run.err;
  EXPECT_TRUE(has(run.err, "expected 1 to 30 modules")) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
}

TEST(PlanFewer, ADisconnectedTargetIsExitTwoWithOneMessage) {
  TempDir dir;
  const std::string robot = dir.file("r.json");
  ASSERT_EQ(run_tool("generate chair --modules 30 -o " + robot).exit_code, 0);
  const std::string apart = dir.write("apart.json", R"({"format": "mrs-design-1", "name": "apart", "modules": [
    {"id": 0, "cell": [0, 0, 0]}, {"id": 1, "cell": [5, 0, 0]}]})");
  const ToolRun run = run_tool("plan " + robot + " " + apart);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(one_line(run.err)) << run.err;
  EXPECT_TRUE(has(run.err, "face-connected")) << run.err;
}

TEST(PlanFewer, AFunctionTheRobotLacksIsExitOneNamingIt) {
  TempDir dir;
  const std::string robot = dir.file("r.json"), target = dir.file("t.json");
  ASSERT_EQ(run_tool("generate polycube --modules 60 -o " + robot).exit_code, 0);
  ASSERT_EQ(run_tool("generate chair --modules 30 -o " + target).exit_code, 0);
  const ToolRun run = run_tool("plan " + robot + " " + target);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_TRUE(has(run.out, "short by")) << run.out;
}

}  // namespace
}  // namespace mrs::testing
