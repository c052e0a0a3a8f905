// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "design_gen.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/graph/io.hpp"

namespace mrs::graph {
namespace {

// The message of the InputError that parsing `text` throws, or "" if it parses.
std::string error_of(const std::string& text) {
  try {
    (void)parse_design(text, "in.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DesignFile, ReadsTheSpecExample) {
  const auto d = parse_design(R"({ "format": "mrs-design-1", "name": "chair",
    "modules": [ {"id": 0, "functions": ["grip"], "cell": [0, 0, 0], "energy": 20.0},
                 {"id": "hinge-a", "functions": []} ],
    "links": [[0, "hinge-a"]] })");
  EXPECT_EQ(d.name(), "chair");
  ASSERT_EQ(d.module_count(), 2u);
  EXPECT_EQ(d.link_count(), 1u);
  EXPECT_TRUE(d.module(ModuleId{0}).functions.contains("grip"));
  EXPECT_EQ(d.module(ModuleId{0}).energy, 20.0);
  EXPECT_EQ(d.module(ModuleId{1}).label, ModuleLabel(std::string("hinge-a")));
  EXPECT_FALSE(d.module(ModuleId{1}).cell.has_value());
}

TEST(DesignFile, DefaultsLinksToFaceAdjacency) {
  const auto d = parse_design(R"({"format": "mrs-design-1", "modules": [
    {"id": 0, "cell": [0,0,0]}, {"id": 1, "cell": [1,0,0]}, {"id": 2, "cell": [1,1,0]}, {"id": 3, "cell": [0,0,2]}]})");
  EXPECT_EQ(d.link_count(), 2u);
  EXPECT_TRUE(d.has_link(ModuleId{0}, ModuleId{1}));
  EXPECT_TRUE(d.has_link(ModuleId{1}, ModuleId{2}));
  EXPECT_FALSE(d.has_link(ModuleId{0}, ModuleId{3}));
  EXPECT_TRUE(d.links_are_face_adjacency());
}

TEST(DesignFile, IntegerAndStringIdsAreDifferent) {
  const auto d =
      parse_design(R"({"format": "mrs-design-1", "modules": [{"id": 7}, {"id": "7"}], "links": [[7, "7"]]})");
  EXPECT_EQ(d.module_count(), 2u);
  EXPECT_EQ(parse_design(format_design(d)), d);
}

struct BadInput {
  const char* what;
  const char* text;
  const char* expected_message;  // a part of the message, with the JSON path
};

class RejectsBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(RejectsBadInput, WithOneClearMessage) {
  const auto& param = GetParam();
  const std::string message = error_of(param.text);
  ASSERT_FALSE(message.empty()) << param.what << " was accepted";
  EXPECT_NE(message.find("in.json: "), std::string::npos) << message;
  EXPECT_NE(message.find(param.expected_message), std::string::npos) << "got: " << message;
}

INSTANTIATE_TEST_SUITE_P(
    DesignFile, RejectsBadInput,
    ::testing::Values(
        BadInput{"malformed JSON", R"({"format": "mrs-design-1", "modules": [)", "line 1, column 40: malformed JSON"},
        BadInput{"not an object", R"([1, 2])", "(top level): expected an object, found an array"},
        BadInput{"wrong format", R"({"format": "mrs-design-2", "modules": [{"id": 0}]})",
                 "format: expected \"mrs-design-1\""},
        BadInput{"missing format", R"({"modules": [{"id": 0}]})", "missing required key \"format\""},
        BadInput{"unknown top key", R"({"format": "mrs-design-1", "modules": [{"id": 0}], "colour": 1})",
                 "colour: unknown key \"colour\""},
        BadInput{"unknown module key", R"({"format": "mrs-design-1", "modules": [{"id": 0, "mass": 2}]})",
                 "modules[0].mass: unknown key \"mass\""},
        BadInput{"missing modules", R"({"format": "mrs-design-1"})", "missing required key \"modules\""},
        BadInput{"no modules", R"({"format": "mrs-design-1", "modules": []})", "modules: expected at least one module"},
        BadInput{"missing id", R"({"format": "mrs-design-1", "modules": [{"cell": [0,0,0]}]})",
                 "modules[0]: missing required key \"id\""},
        BadInput{"negative id", R"({"format": "mrs-design-1", "modules": [{"id": -1}]})",
                 "modules[0].id: expected a non-negative integer or a string"},
        BadInput{"id of wrong type", R"({"format": "mrs-design-1", "modules": [{"id": [1]}]})",
                 "modules[0].id: expected a non-negative integer or a string"},
        BadInput{"duplicate id",
                 R"({"format": "mrs-design-1", "modules": [{"id": 1, "cell": [0,0,0]}, {"id": 1, "cell": [1,0,0]}]})",
                 "modules[1].id: duplicate module id 1 (also modules[0])"},
        BadInput{"functions not strings", R"({"format": "mrs-design-1", "modules": [{"id": 0, "functions": [3]}]})",
                 "modules[0].functions[0]: expected a string"},
        BadInput{"cell of two numbers", R"({"format": "mrs-design-1", "modules": [{"id": 0, "cell": [0, 0]}]})",
                 "modules[0].cell: expected an array of 3 elements"},
        BadInput{"fractional cell", R"({"format": "mrs-design-1", "modules": [{"id": 0, "cell": [0, 0.5, 0]}]})",
                 "modules[0].cell[1]: expected an integer"},
        BadInput{"duplicate cell",
                 R"({"format": "mrs-design-1", "modules": [{"id": 0, "cell": [0,0,0]}, {"id": 1, "cell": [0,0,0]}]})",
                 "modules[1].cell: duplicate cell [0, 0, 0] (also modules[0])"},
        BadInput{"negative energy", R"({"format": "mrs-design-1", "modules": [{"id": 0, "energy": -2}]})",
                 "modules[0].energy: expected a non-negative energy"},
        BadInput{"non-finite energy", R"({"format": "mrs-design-1", "modules": [{"id": 0, "energy": 1e999}]})",
                 "unreadable JSON: number overflow parsing '1e999'"},
        BadInput{"energy as string", R"({"format": "mrs-design-1", "modules": [{"id": 0, "energy": "full"}]})",
                 "modules[0].energy: expected a number, found a string"},
        BadInput{"link to unknown module",
                 R"({"format": "mrs-design-1", "modules": [{"id": 0}, {"id": 1}], "links": [[0, 2]]})",
                 "links[0][1]: link to unknown module 2"},
        BadInput{"self-link", R"({"format": "mrs-design-1", "modules": [{"id": 0}, {"id": 1}], "links": [[1, 1]]})",
                 "links[0]: self-link of module 1"},
        BadInput{"repeated link",
                 R"({"format": "mrs-design-1", "modules": [{"id": 0}, {"id": "b"}], "links": [[0, "b"], ["b", 0]]})",
                 "links[1]: repeated link between \"b\" and 0"},
        BadInput{"link of three ends",
                 R"({"format": "mrs-design-1", "modules": [{"id": 0}, {"id": 1}], "links": [[0, 1, 1]]})",
                 "links[0]: expected an array of 2 elements"},
        BadInput{
            "link between distant cells",
            R"({"format": "mrs-design-1", "modules": [{"id": 0, "cell": [0,0,0]}, {"id": 1, "cell": [1,1,0]}], "links": [[0, 1]]})",
            "links[0]: link between cells [0, 0, 0] and [1, 1, 0], which are not face-adjacent"},
        BadInput{"several modules with neither cells nor links",
                 R"({"format": "mrs-design-1", "modules": [{"id": 0}, {"id": 1}]})",
                 "modules[0]: module has no cell and the design has no \"links\""}));

TEST(DesignFile, RejectsMoreThanAMillionModules) {
  std::string text = R"({"format": "mrs-design-1", "modules": [)";
  for (std::size_t i = 0; i <= kMaxModules; ++i) text += (i ? ",{\"id\":" : "{\"id\":") + std::to_string(i) + "}";
  text += "]}";
  EXPECT_NE(error_of(text).find("modules: expected at most 1000000 modules, found 1000001"), std::string::npos);
}

TEST(DesignFile, WritesLatticeDesignsWithoutLinks) {
  const auto text = format_design(random_polycube(20, 3));
  EXPECT_EQ(text.find("\"links\""), std::string::npos);
  const auto tree_text = format_design(random_polycube_tree(20, 3));
  EXPECT_NE(tree_text.find("\"links\""), std::string::npos);
}

TEST(DesignFile, DotNamesEveryModuleAndLink) {
  const auto dot = to_dot(chain(3));
  EXPECT_NE(dot.find("m0 -- m1;"), std::string::npos);
  EXPECT_NE(dot.find("m1 -- m2;"), std::string::npos);
  EXPECT_NE(dot.find("pos="), std::string::npos);
}

RC_GTEST_PROP(DesignFile, ParsingWhatWasWrittenGivesTheSameDesign, ()) {
  const auto design = *testing::arbitrary_design();
  RC_ASSERT(parse_design(format_design(design)) == design);
}

}  // namespace
}  // namespace mrs::graph
