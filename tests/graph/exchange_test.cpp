// SPDX-License-Identifier: BSD-3-Clause
// The exchange formats (graph/exchange.hpp): the colour table both ways, round trips of random polycubes through
// CubeSlider, Pathfinder and .scen, the .scen reader's blocks, comments and checkpoints, and malformed inputs
// refused with their position.
#include "mrs/graph/exchange.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <string>
#include <vector>

#include "mrs/core/error.hpp"
#include "mrs/graph/generators.hpp"

namespace {

using mrs::graph::Design;
using mrs::graph::FunctionSet;

// The position of the InputError that `parse` throws ("" when it throws none).
template <typename Parse>
std::string refusal(Parse parse) {
  try {
    parse();
  } catch (const mrs::InputError& e) {
    return e.position() + ": " + e.message();
  }
  return "";
}

TEST(ExchangeColours, EveryTableRowAndAnyOtherColourComeBack) {
  for (const auto& row : mrs::graph::kFunctionColours) {
    const FunctionSet functions = mrs::graph::functions_of_colour(row.colour);
    EXPECT_EQ(mrs::graph::colour_of_functions(functions, "t", "p"), row.colour) << row.cubeslider_name;
  }
  EXPECT_EQ(mrs::graph::functions_of_colour({1, 2, 255}), FunctionSet({"colour-0102ff"}));
  EXPECT_EQ(mrs::graph::colour_of_functions(FunctionSet({"colour-0102ff"}), "t", "p"), (mrs::graph::Rgb{1, 2, 255}));
  EXPECT_TRUE(mrs::graph::functions_of_colour({230, 230, 230}).empty());
}

TEST(ExchangeColours, ASetNoColourSaysIsRefused) {
  EXPECT_THROW((void)mrs::graph::colour_of_functions(FunctionSet({"grip", "sense"}), "t", "p"), mrs::InputError);
  EXPECT_THROW((void)mrs::graph::colour_of_functions(FunctionSet({"camera"}), "t", "p"), mrs::InputError);
  EXPECT_THROW((void)mrs::graph::colour_of_functions(FunctionSet({"colour-0102fG"}), "t", "p"), mrs::InputError);
  EXPECT_THROW((void)mrs::graph::colour_of_functions(FunctionSet({"colour-0102ff0"}), "t", "p"), mrs::InputError);
}

// A random polycube whose modules carry functions of the table.
Design coloured_polycube(std::size_t n, std::uint64_t seed) {
  const Design plain = mrs::graph::random_polycube(n, seed);
  std::vector<mrs::graph::Module> modules(plain.modules().begin(), plain.modules().end());
  const std::vector<std::string> names{"", "grip", "sense", "wheel", "propel", "colour-123456"};
  for (std::size_t i = 0; i < modules.size(); ++i) {
    const std::string& f = names[(i * 7 + seed) % names.size()];
    modules[i].functions = f.empty() ? FunctionSet{} : FunctionSet({f});
  }
  return Design::with_face_links("poly", std::move(modules));
}

RC_GTEST_PROP(Exchange, RandomPolycubesRoundTripThroughEveryFormat, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 60);
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1000);
  const Design design = coloured_polycube(n, seed);
  RC_ASSERT(mrs::graph::parse_cubeslider(mrs::graph::format_cubeslider(design), "c", "poly") == design);
  RC_ASSERT(mrs::graph::parse_pathfinder(mrs::graph::format_pathfinder(design), "p", "other") == design);
  const auto scenario = mrs::graph::parse_scenario(mrs::graph::format_scenario(design, {}), "s");
  RC_ASSERT(scenario.design == design);
  RC_ASSERT(scenario.steps.empty());
}

TEST(Scenario, BlocksCommentsAndCheckpointsAreRead) {
  const std::string text =
      "name\r\ndescription\r\nCUBE\r\n\r\n"
      "0, 230,230,230, 95   // plain\r\n1, 248, 78, 94, 85\r\n\r\n"
      "10, 0, 0, 0, 0\r\n11, 0, 1, 0, 0\r\n12, 1, 0, 0, 1\r\n\r\n"
      "*12, -1, 1, 0, 0\r\n\r\n\r\n"
      "12, -1, 1, 0, -1   // two axes: a convex transition\r\n11, -1, 0, 1, 0\r\n";
  const auto scenario = mrs::graph::parse_scenario(text, "s.scen");
  EXPECT_EQ(scenario.design.name(), "name");
  EXPECT_EQ(scenario.description, "description");
  ASSERT_EQ(scenario.design.module_count(), 3u);
  EXPECT_EQ(scenario.design.modules()[2].label, mrs::graph::ModuleLabel(12));
  EXPECT_EQ(scenario.design.modules()[2].functions, FunctionSet({"sense"}));
  ASSERT_EQ(scenario.steps.size(), 2u);
  ASSERT_EQ(scenario.steps[1].size(), 2u);
  EXPECT_EQ(scenario.steps[0][0].to, (mrs::graph::Cell{1, 0, 1}));
  EXPECT_EQ(scenario.steps[1][0].from, (mrs::graph::Cell{1, 0, 1}));
  EXPECT_EQ(scenario.steps[1][0].to, (mrs::graph::Cell{2, 0, 0}));
  EXPECT_EQ(scenario.steps[1][0].line, 15u);
}

TEST(Scenario, MalformedLinesAreNamed) {
  const std::string head = "n\nd\nCUBE\n\n0, 1, 2, 3, 50\n\n0, 0, 0, 0, 0\n1, 0, 1, 0, 0\n";
  const auto parse = [](const std::string& text) {
    return refusal([&] { (void)mrs::graph::parse_scenario(text, "s.scen"); });
  };
  EXPECT_EQ(parse(head), "");
  EXPECT_NE(parse("n\nd\n").find("expected a scenario"), std::string::npos);
  EXPECT_NE(parse("n\nd\nCUBE\n").find("expected a block of group lines"), std::string::npos);
  EXPECT_NE(parse("n\nd\nCUBE\nx\n0,1,1,1,1\n\n0,0,0,0,0\n").find("line 4"), std::string::npos);
  EXPECT_NE(parse(head + "\n1, -1, 0, 0\n").find("line 10: expected a move"), std::string::npos);
  EXPECT_NE(parse(head + "\n1, -1, 0, 0, 0\n").find("line 10: expected a sliding-cube move"), std::string::npos);
  EXPECT_NE(parse(head + "\n1, -1, 1, 1, 1\n").find("line 10"), std::string::npos);
  EXPECT_NE(parse(head + "\n1, -1, -1, 0, 0\n").find("line 10: expected a free target cell"), std::string::npos);
  // Within one step a target must be free when the step starts: module 1 leaves (1, 0, 0) as module 0 enters it.
  EXPECT_NE(parse(head + "\n1, -1, 1, 0, 0\n0, -1, 1, 0, 0\n").find("line 11: expected a free target cell"),
            std::string::npos);
  EXPECT_NE(parse(head + "\n1, -1, 1, 0, 0\n1, -1, 1, 0, 0\n").find("line 11: expected each module to move once"),
            std::string::npos);
  EXPECT_NE(parse("n\nd\nCUBE\n\n0, 1, 2, 3, 50\n0, 1, 2, 3, 50\n\n0,0,0,0,0\n").find("line 6: expected a new group"),
            std::string::npos);
  EXPECT_NE(parse("n\nd\nCUBE\n\n0, 1, 2, 3, 0\n\n0,0,0,0,0\n").find("line 5: expected a group size"),
            std::string::npos);
  EXPECT_NE(parse("n\nd\nCUBE\n\n0, 1, 2, 256, 5\n\n0,0,0,0,0\n").find("line 5: expected colour"), std::string::npos);
  EXPECT_NE(parse("n\nd\nCUBE\n\n0,1,2,3,5\n\n0,0,0,0,0\n1,0,0,0,0\n").find("line 8: expected a free cell"),
            std::string::npos);
  EXPECT_NE(parse("n\nd\nCUBE\n\n0,1,2,3,5\n\n0,0,0,0,0\n0,0,1,0,0\n").find("line 8: expected a new module id"),
            std::string::npos);
  EXPECT_NE(parse("n\nd\nCUBE\n\n0,1,2,3,5\n\n-1,0,0,0,0\n").find("line 7: expected a non-negative"),
            std::string::npos);
  EXPECT_NE(parse("n\nd\nCUBE\n\n0,1,2,3,5\n\n0,0,99999999,0,0\n").find("line 7: expected values"), std::string::npos);
  EXPECT_NE(parse("n\nd\nCUBE\n\n0,1,2,3,5\n\n0,0,+1,0,0\n").find("line 7"), std::string::npos);
}

TEST(ExchangeJson, MalformedFilesAreNamedByTheirPath) {
  const auto cubes = [](const std::string& text) {
    return refusal([&] { (void)mrs::graph::parse_cubeslider(text, "c.json", "c"); });
  };
  EXPECT_EQ(cubes(R"({"_version": 1, "cubes": []})"), "");
  EXPECT_NE(cubes(R"({"_version": 2, "cubes": []})").find("_version"), std::string::npos);
  EXPECT_NE(cubes(R"({"_version": 1})").find("expected one list of cubes"), std::string::npos);
  EXPECT_NE(cubes(R"({"cubes": [{"x": 0, "y": 0}]})").find("cubes[0]"), std::string::npos);
  EXPECT_NE(cubes(R"({"cubes": [{"x": 0.5, "y": 0, "z": 0}]})").find("cubes[0].x"), std::string::npos);
  EXPECT_NE(cubes(R"({"cubes": [{"x": 0, "y": 0, "z": 0, "colour": 1}]})").find("cubes[0].colour"), std::string::npos);
  EXPECT_NE(cubes(R"({"cubes": [{"x": 0, "y": 0, "z": 0, "color": [1, 2]}]})").find("cubes[0].color"),
            std::string::npos);
  EXPECT_NE(cubes(R"({"cubes": )").find("line 1"), std::string::npos);
  const auto pathfinder = [](const std::string& text) {
    return refusal([&] { (void)mrs::graph::parse_pathfinder(text, "p.json", "p"); });
  };
  EXPECT_EQ(pathfinder(R"({"order": 3, "modules": []})"), "");
  EXPECT_NE(pathfinder(R"({"order": 4, "modules": []})").find("order"), std::string::npos);
  EXPECT_NE(pathfinder(R"({"order": 3, "modules": [{"position": [0, 0]}]})").find("modules[0].position"),
            std::string::npos);
  EXPECT_NE(pathfinder(R"({"order": 3, "modules": [{"position": [0, 0, 0], "static": 1}]})").find("modules[0].static"),
            std::string::npos);
  EXPECT_NE(pathfinder(R"({"order": 3, "modules": [{"position": [0, 0, 0], "properties": {"mass": {}}}]})")
                .find("modules[0].properties.mass"),
            std::string::npos);
  EXPECT_NE(pathfinder(R"({"order": 3, "modules": [{"position": [0,0,0]}, {"position": [0,0,0]}]})")
                .find("modules[1].position: expected a cell no other module has"),
            std::string::npos);
  EXPECT_THROW((void)mrs::graph::detect_exchange_format(R"({"robots": 1})", "x.json"), mrs::InputError);
  EXPECT_EQ(mrs::graph::detect_exchange_format("  {\"cubes\": []}", "x"), mrs::graph::ExchangeFormat::cubeslider);
  EXPECT_EQ(mrs::graph::detect_exchange_format("n\nd\nCUBE\n", "x"), mrs::graph::ExchangeFormat::scenario);
}

}  // namespace
