// SPDX-License-Identifier: BSD-3-Clause
// `mrs convert` and `mrs view` as a user runs them: round trips through CubeSlider's and Pathfinder's formats (on
// fixtures written from their documented formats, tests/cli/exchange/), our plans exported as .scen and read back
// as checked plans, their plans imported and refused when a move is not a legal sliding-cube move, and one message
// with exit code 2 (nothing written) for every malformed input. The viewer page in a browser: tests/browser.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tool_runner.hpp"

namespace {

using mrs::testing::run_tool;
using mrs::testing::slurp;
using mrs::testing::TempDir;

std::string fixture(const std::string& name) { return std::string(MRS_SOURCE_DIR) + "/tests/cli/exchange/" + name; }

nlohmann::json json_of(const std::string& path) { return nlohmann::json::parse(slurp(path)); }

// The modules of a design file without its name: what survives every exchange format.
nlohmann::json modules_of(const std::string& path) { return json_of(path).at("modules"); }

// (module, from, to, kind) of every move, and the steps when there are some.
nlohmann::json moves_of(const std::string& plan_path) {
  const nlohmann::json plan = json_of(plan_path);
  nlohmann::json out = {{"moves", plan.at("moves")}};
  if (plan.contains("steps")) out["steps"] = plan.at("steps");
  return out;
}

TEST(Convert, CubeSliderWorldRoundTripsThroughOurFormat) {
  TempDir dir;
  const auto design = dir.file("world.json"), back = dir.file("back.json");
  const auto in = run_tool("convert " + fixture("world.cubeslider.json") + " --to mrs -o " + design);
  ASSERT_EQ(in.exit_code, 0) << in.err;
  const nlohmann::json modules = modules_of(design);
  ASSERT_EQ(modules.size(), 4u);
  EXPECT_FALSE(modules[0].contains("functions"));  // grey: no function
  EXPECT_EQ(modules[1].at("functions"), nlohmann::json::array({"grip"}));
  EXPECT_EQ(modules[2].at("functions"), nlohmann::json::array({"sense"}));
  EXPECT_EQ(modules[3].at("functions"), nlohmann::json::array({"colour-010203"}));
  EXPECT_EQ(modules[3].at("cell"), nlohmann::json::array({1, 1, 1}));
  const auto out = run_tool("convert " + design + " --to cubeslider -o " + back);
  ASSERT_EQ(out.exit_code, 0) << out.err;
  EXPECT_EQ(json_of(back), json_of(fixture("world.cubeslider.json")));
}

TEST(Convert, PathfinderConfigurationRoundTripsThroughOurFormat) {
  TempDir dir;
  const auto design = dir.file("tromino.json"), back = dir.file("back.json");
  ASSERT_EQ(run_tool("convert " + fixture("tromino.pathfinder.json") + " --to mrs -o " + design).exit_code, 0);
  const nlohmann::json document = json_of(design);
  EXPECT_EQ(document.at("name"), "L tromino");
  EXPECT_EQ(document.at("modules")[0].at("functions"), nlohmann::json::array({"wheel"}));
  EXPECT_EQ(document.at("modules")[2].at("functions"), nlohmann::json::array({"propel"}));
  ASSERT_EQ(run_tool("convert " + design + " --to pathfinder -o " + back).exit_code, 0);
  const nlohmann::json original = json_of(fixture("tromino.pathfinder.json")), again = json_of(back);
  EXPECT_EQ(again.at("order"), 3);
  EXPECT_EQ(again.at("axisSize"), original.at("axisSize").get<int>() - 1);  // extent 1 + 2, as their tools write it
  ASSERT_EQ(again.at("modules").size(), original.at("modules").size());
  for (std::size_t i = 0; i < original.at("modules").size(); ++i) {
    EXPECT_EQ(again.at("modules")[i].at("position"), original.at("modules")[i].at("position"));
    EXPECT_EQ(again.at("modules")[i].at("properties"), original.at("modules")[i].at("properties"));
  }
  // And the same design read back from our own output.
  const auto twice = dir.file("twice.json");
  ASSERT_EQ(run_tool("convert " + back + " --to mrs -o " + twice).exit_code, 0);
  EXPECT_EQ(json_of(twice), document);
}

TEST(Convert, TheirScenarioBecomesACheckedPlanThatViewsAndGoesBack) {
  TempDir dir;
  const auto design = dir.file("walk.json"), plan = dir.file("walk-plan.json"), page = dir.file("walk.html");
  const auto in = run_tool("convert " + fixture("walk.scen") + " --to mrs -o " + design + " --plan-output " + plan);
  ASSERT_EQ(in.exit_code, 0) << in.err;
  const nlohmann::json moves = json_of(plan).at("moves");
  ASSERT_EQ(moves.size(), 3u);
  EXPECT_EQ(moves[0].at("kind"), "slide");
  EXPECT_EQ(moves[2].at("kind"), "convex");
  EXPECT_EQ(moves[2].at("to"), nlohmann::json::array({3, 0, 0}));
  EXPECT_EQ(json_of(plan).at("verified"), true);
  EXPECT_EQ(modules_of(design)[6].at("functions"), nlohmann::json::array({"sense"}));
  EXPECT_EQ(modules_of(design)[3].at("functions"), nlohmann::json::array({"colour-0a141e"}));
  // The imported plan is one our tools accept (render and view replay it through the checkers).
  const auto view = run_tool("view " + design + " --plan " + plan + " -o " + page);
  EXPECT_EQ(view.exit_code, 0) << view.err;
  // Back to a .scen and in again: the same design and moves.
  const auto scen = dir.file("again.scen"), design2 = dir.file("again.json"), plan2 = dir.file("again-plan.json");
  ASSERT_EQ(run_tool("convert " + design + " --plan " + plan + " --to pathfinder -o " + scen).exit_code, 0);
  const std::string text = slurp(scen);
  EXPECT_NE(text.find("\nCUBE\n\n"), std::string::npos);
  EXPECT_NE(text.find("*7, -1, 1, 0, -1"), std::string::npos) << text;  // the convex move: first leg along x
  ASSERT_EQ(run_tool("convert " + scen + " --to mrs -o " + design2 + " --plan-output " + plan2).exit_code, 0);
  EXPECT_EQ(modules_of(design2), modules_of(design));
  EXPECT_EQ(moves_of(plan2), moves_of(plan));
}

TEST(Convert, OurPlansGoOutAsScenariosAndComeBackUnchanged) {
  TempDir dir;
  const auto chair = dir.file("chair.json"), table = dir.file("table.json");
  ASSERT_EQ(run_tool("generate chair --modules 30 -o " + chair).exit_code, 0);
  ASSERT_EQ(run_tool("generate table --modules 30 -o " + table).exit_code, 0);
  for (const std::string mode : {"", " --parallel"}) {
    SCOPED_TRACE(mode.empty() ? "sequential" : "parallel");
    const auto plan = dir.file("plan.json"), scen = dir.file("plan.scen");
    const auto design2 = dir.file("back.json"), plan2 = dir.file("back-plan.json");
    ASSERT_EQ(run_tool("plan " + chair + " " + table + " --place overlap" + mode + " -o " + plan).exit_code, 0);
    const auto out = run_tool("convert " + chair + " --plan " + plan + " --to scen -o " + scen);
    ASSERT_EQ(out.exit_code, 0) << out.err;
    const auto in = run_tool("convert " + scen + " --to mrs -o " + design2 + " --plan-output " + plan2);
    ASSERT_EQ(in.exit_code, 0) << in.err;
    EXPECT_EQ(modules_of(design2), modules_of(chair));
    EXPECT_EQ(moves_of(plan2), moves_of(plan));
    EXPECT_EQ(json_of(plan2).contains("steps"), !mode.empty());
  }
}

// Every malformed input: exit 2, one line naming the file and where, and no output file.
void expect_refused(const std::string& arguments, const std::string& output, const std::string& expected) {
  const auto run = run_tool(arguments);
  EXPECT_EQ(run.exit_code, 2) << arguments << "\n" << run.err;
  EXPECT_NE(run.err.find(expected), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(std::filesystem::exists(output)) << output;
}

TEST(Convert, MalformedInputsAreRefusedWithTheirPosition) {
  TempDir dir;
  const auto out = dir.file("out.json");
  const std::string header = "s\nd\nCUBE\n\n0, 230, 230, 230, 95\n\n0, 0, 0, 0, 0\n1, 0, 1, 0, 0\n";
  const auto scen = [&](const std::string& name, const std::string& text) { return dir.write(name, text); };
  expect_refused("convert " + scen("long.scen", header + "\n1, -1, 2, 0, 0\n") + " --to mrs -o " + out +
                     " --plan-output " + dir.file("p.json"),
                 out, "long.scen: line 10: expected a sliding-cube move");
  expect_refused("convert " + scen("illegal.scen", header + "\n1, -1, 0, 1, 0\n") + " --to mrs -o " + out +
                     " --plan-output " + dir.file("p.json"),
                 out, "illegal.scen: line 10: expected a legal sliding-cube move");
  // Connected all along (it ends beside module 4), but a slide needs two supports on one side: there are none.
  const std::string hook =
      "s\nd\nCUBE\n\n0, 230, 230, 230, 95\n\n0, 0, 0, 0, 0\n1, 0, 1, 0, 0\n2, 0, 1, 0, 1\n"
      "3, 0, 1, 1, 1\n4, 0, 0, 1, 1\n";
  expect_refused("convert " + scen("unsupported.scen", hook + "\n0, -1, 0, 1, 0\n") + " --to mrs -o " + out +
                     " --plan-output " + dir.file("p.json"),
                 out, "unsupported.scen: line 13: expected a legal sliding-cube move");
  expect_refused("convert " + scen("unknown.scen", header + "\n9, -1, 0, 1, 0\n") + " --to mrs -o " + out +
                     " --plan-output " + dir.file("p.json"),
                 out, "unknown.scen: line 10: expected a defined module id");
  expect_refused("convert " + scen("moves.scen", header + "\n1, -1, 0, 0, 1\n") + " --to mrs -o " + out, out,
                 "give --plan-output");
  expect_refused("convert " + scen("rd.scen", "s\nd\nRHOMBIC_DODECAHEDRON\n\n0, 1, 1, 1, 1\n\n0, 0, 0, 0, 0\n") +
                     " --to mrs -o " + out,
                 out, "rd.scen: line 3: expected the module type CUBE");
  expect_refused(
      "convert " + scen("group.scen", "s\nd\nCUBE\n\n0, 1, 1, 1, 1\n\n0, 5, 0, 0, 0\n") + " --to mrs -o " + out, out,
      "group.scen: line 7: expected a defined group");
  expect_refused(
      "convert " + scen("number.scen", "s\nd\nCUBE\n\n0, 1, 1, x, 1\n\n0, 0, 0, 0, 0\n") + " --to mrs -o " + out, out,
      "number.scen: line 5: expected a group");
  expect_refused(
      "convert " +
          scen("twice.json", R"({"_version": 1, "cubes": [{"x": 0, "y": 0, "z": 0}, {"x": 0, "y": 0, "z": 0}]})") +
          " --to mrs -o " + out,
      out, "twice.json: cubes[1]: expected a cell no other module has");
  expect_refused(
      "convert " +
          scen("colour.json", R"({"_version": 1, "cubes": [{"x": 0, "y": 0, "z": 0, "color": [1, 2, 300]}]})") +
          " --to mrs -o " + out,
      out, "colour.json: cubes[0].color[2]");
  expect_refused(
      "convert " + scen("key.json", R"({"order": 3, "axisSize": 2, "modules": [{"position": [0, 0, 0], "mass": 1}]})") +
          " --to mrs -o " + out,
      out, "key.json: modules[0].mass");
  expect_refused("convert " + scen("neither.json", R"({"robots": []})") + " --to mrs -o " + out, out,
                 "neither.json: expected an mrs-design-1 design");
  // A module with two functions has no one colour.
  const auto two = scen(
      "two.json",
      R"({"format": "mrs-design-1", "name": "t", "modules": [{"id": 0, "functions": ["grip", "sense"], "cell": [0, 0, 0]}]})");
  expect_refused("convert " + two + " --to cubeslider -o " + out, out, "two.json: modules[0].functions");
  // A plan cannot go into a CubeSlider world.
  const auto chair = dir.file("chair.json"), table = dir.file("table.json"), plan = dir.file("plan.json");
  ASSERT_EQ(run_tool("generate chair --modules 10 -o " + chair).exit_code, 0);
  ASSERT_EQ(run_tool("generate table --modules 10 -o " + table).exit_code, 0);
  ASSERT_EQ(run_tool("plan " + chair + " " + table + " --place overlap -o " + plan).exit_code, 0);
  expect_refused("convert " + chair + " --plan " + plan + " --to cubeslider -o " + out, out,
                 "holds a configuration, not moves");
}

TEST(View, WritesOneSelfContainedPage) {
  TempDir dir;
  const auto chair = dir.file("chair.json"), page = dir.file("chair.html");
  ASSERT_EQ(run_tool("generate chair --modules 30 -o " + chair).exit_code, 0);
  const auto run = run_tool("view " + chair + " -o " + page);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string html = slurp(page);
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_NE(html.find("REVISION=\"111\""), std::string::npos);  // three.js inlined
  EXPECT_NE(html.find("OrbitControls"), std::string::npos);
  EXPECT_NE(html.find("\"modules\":30,"), std::string::npos);
  // Deterministic: the same input gives the same bytes.
  const auto again = dir.file("again.html");
  ASSERT_EQ(run_tool("view " + chair + " -o " + again).exit_code, 0);
  EXPECT_EQ(slurp(again), html);
}

TEST(View, TheDemoWritesOneViewerPerPlanningTransition) {
  TempDir dir;
  const auto report = dir.file("report");
  const auto run = run_tool("demo --quick --only planning -o " + report);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::size_t pages = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(report) / "viewers")) {
    ++pages;
    const std::string html = slurp(entry.path());
    EXPECT_NE(html.find("\"moves\":"), std::string::npos);
    EXPECT_EQ(html.find("\"moves\":0,"), std::string::npos) << entry.path();
  }
  EXPECT_EQ(pages, 7u);  // chair -> table -> chair -> cane -> chair -> table -> cane -> table at 30 modules
  EXPECT_NE(slurp(std::filesystem::path(report) / "report.md").find("(viewers/plan-30-1-chair-to-table.html)"),
            std::string::npos);
}

TEST(View, RefusesWhatItCannotShow) {
  TempDir dir;
  const auto out = dir.file("out.html");
  const auto abstract =
      dir.write("abstract.json",
                R"({"format": "mrs-design-1", "name": "a", "modules": [{"id": 0}, {"id": 1}], "links": [[0, 1]]})");
  expect_refused("view " + abstract + " -o " + out, out, "abstract.json: modules: expected a configuration");
  const auto chair = dir.file("chair.json");
  ASSERT_EQ(run_tool("generate chair --modules 10 -o " + chair).exit_code, 0);
  const auto bad_plan =
      dir.write("bad.json",
                R"({"moves": [{"module": 0, "from": [0, 0, 0], "to": [5, 5, 5], "kind": "slide"}], "verified": true})");
  const auto refused = run_tool("view " + chair + " --plan " + bad_plan + " -o " + out);
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("bad.json"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  expect_refused("view " + chair + " --embedding " + chair + " -o " + out, out, "expected --sub SUB.json too");
}

}  // namespace
