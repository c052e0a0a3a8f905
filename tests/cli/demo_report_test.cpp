// Issue 13 item 6 through the built tool: the demo's comparison with the thesis has a thesis-mode column beside
// ours, and thesis mode really is a different measurement (fewer packets charged than protocol accounting).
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

}  // namespace
}  // namespace mrs::testing
