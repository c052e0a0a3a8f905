// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "mrs/graph/io.hpp"
#include "tool_runner.hpp"

namespace mrs::testing {
namespace {

TEST(GenerateAndShow, APolycubeOf4000ModulesIsConnected) {
  const auto run = run_tool("generate polycube --modules 4000 --seed 1 | " + std::string(MRS_TOOL) + " show -");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("modules     4000"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("connected   yes (1 component)"), std::string::npos) << run.out;
}

TEST(GenerateAndShow, WritesTheFileAtomicallyAndShowsJson) {
  TempDir dir;
  const auto path = dir.file("tree.json");
  ASSERT_EQ(run_tool("generate tree --modules 50 --seed 4 -o " + path).exit_code, 0);
  EXPECT_EQ(graph::read_design(path).module_count(), 50u);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const auto run = run_tool("show --json " + path);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto summary = nlohmann::json::parse(run.out);
  EXPECT_EQ(summary["modules"], 50);
  EXPECT_EQ(summary["links"], 49);
  EXPECT_EQ(summary["tree"], true);
  EXPECT_EQ(summary["connected"], true);
}

TEST(GenerateAndShow, UnknownKindIsAUsageError) {
  const auto run = run_tool("generate sofa --modules 10");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("sofa"), std::string::npos) << run.err;
}

TEST(GenerateAndShow, DotExportNamesEveryLink) {
  const auto run = run_tool("generate chain --modules 3 | " + std::string(MRS_TOOL) + " show --dot -");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("m1 -- m2;"), std::string::npos) << run.out;
}

struct BadFile {
  const char* what;
  const char* contents;
  const char* message;
};

class ShowRejects : public ::testing::TestWithParam<BadFile> {};

// Every bad-input case of the design reader: one line on standard error naming the file and JSON path, exit code 2,
// nothing on standard output.
TEST_P(ShowRejects, BadInputWithOneMessageAndExitCode2) {
  TempDir dir;
  const auto path = dir.write("bad.json", GetParam().contents);
  const auto run = run_tool("show " + path);
  EXPECT_EQ(run.exit_code, 2) << GetParam().what;
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, "mrs: " + path + ": " + GetParam().message + "\n");
}

INSTANTIATE_TEST_SUITE_P(
    Tool, ShowRejects,
    ::testing::Values(
        BadFile{"malformed JSON", "{\"format\": ",
                "line 1, column 12: malformed JSON: syntax error while parsing value - unexpected end of input; "
                "expected '[', '{', or a literal"},
        BadFile{"unknown key", R"({"format": "mrs-design-1", "modules": [{"id": 0, "colour": 1}]})",
                "modules[0].colour: unknown key \"colour\" (expected one of: id, functions, cell, energy)"},
        BadFile{"wrong type", R"({"format": "mrs-design-1", "modules": [{"id": 0, "cell": "here"}]})",
                "modules[0].cell: expected an array, found a string"},
        BadFile{"missing id", R"({"format": "mrs-design-1", "modules": [{}]})",
                "modules[0]: missing required key \"id\""},
        BadFile{"duplicate id", R"({"format": "mrs-design-1", "modules": [{"id": 3}, {"id": 3}], "links": []})",
                "modules[1].id: duplicate module id 3 (also modules[0])"},
        BadFile{"duplicate cell",
                R"({"format": "mrs-design-1", "modules": [{"id": 0, "cell": [1,2,3]}, {"id": 1, "cell": [1,2,3]}]})",
                "modules[1].cell: duplicate cell [1, 2, 3] (also modules[0])"},
        BadFile{"link to unknown module",
                R"({"format": "mrs-design-1", "modules": [{"id": 0}, {"id": 1}], "links": [[0, "x"]]})",
                "links[0][1]: link to unknown module \"x\""},
        BadFile{"self-link", R"({"format": "mrs-design-1", "modules": [{"id": 0}, {"id": 1}], "links": [[0, 0]]})",
                "links[0]: self-link of module 0"},
        BadFile{"repeated link",
                R"({"format": "mrs-design-1", "modules": [{"id": 0}, {"id": 1}], "links": [[0, 1], [0, 1]]})",
                "links[1]: repeated link between 0 and 1"},
        BadFile{
            "link between cells that are not face-adjacent",
            R"({"format": "mrs-design-1", "modules": [{"id": 0, "cell": [0,0,0]}, {"id": 1, "cell": [0,0,2]}], "links": [[0, 1]]})",
            "links[0]: link between cells [0, 0, 0] and [0, 0, 2], which are not face-adjacent"},
        BadFile{"several modules with neither cells nor links",
                R"({"format": "mrs-design-1", "modules": [{"id": 0}, {"id": 1}]})",
                "modules[0]: module has no cell and the design has no \"links\": several modules need either a cell "
                "each (links are then the face-adjacent pairs) or explicit links"},
        BadFile{"negative energy", R"({"format": "mrs-design-1", "modules": [{"id": 0, "energy": -0.5}]})",
                "modules[0].energy: expected a non-negative energy, found -0.5"},
        BadFile{"non-finite energy", R"({"format": "mrs-design-1", "modules": [{"id": 0, "energy": -1e400}]})",
                "line 1, column 60: unreadable JSON: number overflow parsing '-1e400' (a number beyond the range of a "
                "double)"},
        BadFile{"duplicate key", R"({"format": "mrs-design-1", "modules": [{"id": 0, "id": 1}]})",
                "modules[0].id: duplicate key \"id\" (each key once per object)"}));

TEST(Tool, MissingFileIsAnInputError) {
  const auto run = run_tool("show /nonexistent/design.json");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("/nonexistent/design.json: cannot open the file"), std::string::npos) << run.err;
}

TEST(Tool, UnknownFlagIsAUsageError) { EXPECT_EQ(run_tool("show --frobnicate x.json").exit_code, 2); }

TEST(Tool, FailedWriteLeavesNoFileBehind) {
  TempDir dir;
  const auto run = run_tool("generate chain --modules 5 -o " + dir.file("missing-folder/out.json"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace mrs::testing
