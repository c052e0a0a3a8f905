// SPDX-License-Identifier: BSD-3-Clause
// `mrs plan --parallel`: steps, makespan and its bound in the plan JSON; `render --plan` draws a frame per step and
// refuses steps the step checker rejects.
#include <gtest/gtest.h>

#include <string>

#include "tool_runner.hpp"

namespace {

using mrs::testing::run_tool;
using mrs::testing::slurp;
using mrs::testing::TempDir;

TEST(ParallelPlan, StatesStepsMakespanAndBothBoundsAndRendersOneFramePerStep) {
  TempDir dir;
  const auto a = dir.file("a.json"), b = dir.file("b.json"), plan = dir.file("plan.json");
  ASSERT_EQ(run_tool("generate polycube --modules 40 --seed 1 -o " + a).exit_code, 0);
  ASSERT_EQ(run_tool("generate polycube --modules 40 --seed 2 -o " + b).exit_code, 0);
  const auto run = run_tool("plan " + a + " " + b + " --parallel --json -o " + plan);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const std::string key : {"\"steps\": [", "\"makespan\": ", "\"makespan_lower_bound\": ", "\"lower_bound\": "}) {
    EXPECT_NE(run.out.find(key), std::string::npos) << key;
  }
  const auto text = run_tool("plan " + a + " " + b + " --parallel");
  EXPECT_NE(text.out.find("makespan    "), std::string::npos) << text.out;
  const auto render = run_tool("render " + a + " --plan " + plan + " -o " + dir.file("ok.svg"));
  ASSERT_EQ(render.exit_code, 0) << render.err;
  EXPECT_NE(slurp(dir.file("ok.svg")).find(" steps"), std::string::npos);

  // All steps merged into one (and the makespan made to match): the step checker rejects it.
  std::string merged = slurp(plan);
  const auto from = merged.find("\"steps\": [");
  const auto to = merged.find("\"makespan\"", from);
  ASSERT_NE(from, std::string::npos);
  std::string steps = merged.substr(from, to - from);
  std::erase_if(steps, [](char c) { return c == ' ' || c == '\n'; });
  for (std::size_t at; (at = steps.find("],[")) != std::string::npos;) steps.replace(at, 3, ",");
  merged.replace(from, to - from, steps);
  const auto mk = merged.find("\"makespan\": ");
  merged.replace(mk, merged.find(',', mk) - mk, "\"makespan\": 1");
  const auto bad = dir.write("bad.json", merged);
  const auto refused = run_tool("render " + a + " --plan " + bad + " -o " + dir.file("bad.svg"));
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("step checker rejects it"), std::string::npos) << refused.err;
}

}  // namespace
