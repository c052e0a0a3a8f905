// SPDX-License-Identifier: BSD-3-Clause
// Through the built tool: the demo's comparison with the thesis has a thesis-mode column beside ours, and thesis mode
// really is a different measurement (fewer packets charged than protocol accounting).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tool_runner.hpp"

namespace mrs::testing {
namespace {

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream in(row);
  std::string cell;
  while (std::getline(in, cell, '|')) out.push_back(cell);
  return out;
}

std::string row_starting(const std::string& text, const std::string& start) {
  const auto at = text.find("\n" + start);
  if (at == std::string::npos) return {};
  return text.substr(at + 1, text.find('\n', at + 1) - at - 1);
}

TEST(DemoReport, ComparesTheThesisWithThesisModeAndOurs) {
  TempDir dir;
  const auto run = run_tool("demo --quick --only missions -o " + dir.file("report"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string md = slurp(dir.path() / "report" / "report.md");
  EXPECT_NE(md.find("| claim (thesis) | thesis reported | thesis mode | ours | why they differ |"), std::string::npos);
  // Packets per module per transition: thesis accounting charges coordination only, so fewer than protocol's.
  const auto packets = cells(row_starting(md, "| packets per module per transition"));
  ASSERT_GE(packets.size(), 5U) << md.substr(0, 2000);
  const double thesis_mode = std::stod(packets[3]);
  const double ours = std::stod(packets[4]);
  EXPECT_GT(thesis_mode, 0.0);
  EXPECT_LT(thesis_mode, ours);
  // FSET's thesis-mode cell is Algorithm 6.
  const auto fset = cells(row_starting(md, "| FSET vs SET: iterations"));
  ASSERT_GE(fset.size(), 5U);
  EXPECT_NE(fset[3].find("FSET (Algorithm 6)"), std::string::npos) << fset[3];
  EXPECT_NE(fset[4].find("ranked FSET"), std::string::npos) << fset[4];
}

// The demo's chapter 5 section runs the grid as a campaign and draws its figures from the results file with the report
// writer.
TEST(DemoReport, DrawsTheChapterFiveGridFromACampaign) {
  TempDir dir;
  const auto run = run_tool("demo --quick --only campaign -o " + dir.file("report"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string md = slurp(dir.path() / "report" / "report.md");
  EXPECT_NE(md.find("## Campaign: the thesis' chapter 5 grid"), std::string::npos) << md.substr(0, 1000);
  const std::string results = slurp(dir.path() / "report" / "campaign-ch5.jsonl");
  std::size_t lines = 0;
  std::size_t yes = 0;
  std::stringstream in(results);
  for (std::string line; std::getline(in, line);) {
    ++lines;
    EXPECT_NE(line.find("\"status\":\"ok\""), std::string::npos) << line;
    yes += line.find("\"answer\":\"yes\"") != std::string::npos ? 1 : 0;
  }
  // --quick: sub 100, 200 x super 500, 950 x (SET, ranked FSET, FSET at four Ts); contractions embed, so every
  // exact answer is yes (FSET stopped after its candidates may say no).
  EXPECT_EQ(lines, 24U);
  EXPECT_GE(yes, 8U);
  // Each figure the report links exists.
  for (const char* figure : {"embed-seconds-sub-modules-100.svg", "embed-iterations-sub-modules-200.svg",
                             "embed-energy-sub-modules-100.svg"}) {
    EXPECT_NE(md.find(std::string("campaign-ch5/") + figure), std::string::npos) << figure;
    EXPECT_FALSE(slurp(dir.path() / "report" / "campaign-ch5" / figure).empty()) << figure;
  }
}

}  // namespace
}  // namespace mrs::testing
