// SPDX-License-Identifier: BSD-3-Clause
// `mrs embed --json` gives every no a certificate (or says why not), and `mrs embed SUB SUPER --verify ANSWER.json`
// re-checks a saved answer with proofs/ alone: 0 when it holds, 1 with the reason on one line when it does not, 2
// with the file and JSON path for bad input (docs/design/embedding.md, docs/cli.md).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tool_runner.hpp"

namespace mrs::testing {
namespace {

struct Files {
  TempDir dir;
  std::string generate(const std::string& kind, int modules, int seed) const {
    const std::string path = dir.file(kind + std::to_string(modules) + "-" + std::to_string(seed) + ".json");
    const auto run = run_tool("generate " + kind + " --modules " + std::to_string(modules) + " --seed " +
                              std::to_string(seed) + " -o " + path);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return path;
  }
};

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(EmbedVerify, ASavedYesAndASavedTreeTableNoBothHold) {
  Files f;
  const std::string small = f.generate("tree", 30, 30);
  const std::string medium = f.generate("tree", 100, 100);
  const std::string large = f.generate("tree", 300, 300);
  const auto yes = run_tool("embed " + small + " " + medium + " --json");
  ASSERT_EQ(yes.exit_code, 0) << yes.err;
  const auto no = run_tool("embed " + medium + " " + large + " --json");
  ASSERT_EQ(no.exit_code, 1) << no.err;
  const auto answer = nlohmann::json::parse(no.out);
  ASSERT_EQ(answer.at("certificate").at("kind"), "tree-table");
  const auto yes_check = run_tool("embed " + small + " " + medium + " --verify " + f.dir.write("yes.json", yes.out));
  EXPECT_EQ(yes_check.exit_code, 0) << yes_check.out << yes_check.err;
  EXPECT_EQ(yes_check.out.rfind("holds: the yes witness", 0), 0u) << yes_check.out;
  const auto no_check = run_tool("embed " + medium + " " + large + " --verify " + f.dir.write("no.json", no.out));
  EXPECT_EQ(no_check.exit_code, 0) << no_check.out << no_check.err;
  EXPECT_NE(no_check.out.find("tree-table"), std::string::npos) << no_check.out;
  // The same answer against other designs does not hold: the witness names modules the super lacks, or fails.
  const auto swapped = run_tool("embed " + small + " " + large + " --verify " + f.dir.file("yes.json"));
  EXPECT_NE(swapped.exit_code, 0) << swapped.out;
}

TEST(EmbedVerify, ATamperedCountDoesNotHoldAndSaysWhyOnOneLine) {
  Files f;
  const std::string big = f.generate("chair", 120, 1);
  const std::string small = f.generate("table", 40, 1);
  const auto no = run_tool("embed " + big + " " + small + " --json");
  ASSERT_EQ(no.exit_code, 1) << no.err;
  auto answer = nlohmann::json::parse(no.out);
  ASSERT_EQ(answer.at("certificate").at("kind"), "counting");
  EXPECT_EQ(run_tool("embed " + big + " " + small + " --verify " + f.dir.write("a.json", no.out)).exit_code, 0);
  answer["certificate"]["super"] = answer["certificate"]["super"].get<int>() + 1;
  const auto run = run_tool("embed " + big + " " + small + " --verify " + f.dir.write("b.json", answer.dump()));
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_EQ(run.out.rfind("does not hold: the counting certificate does not hold", 0), 0u) << run.out;
  EXPECT_EQ(lines(run.out), 1u) << run.out;
}

TEST(EmbedVerify, ANoWithoutCertificateIsSaidSoAndDoesNotHold) {
  Files f;
  const std::string wall = f.generate("wall", 40, 1);
  const std::string stroller = f.generate("stroller", 120, 1);
  const auto no = run_tool("embed " + wall + " " + stroller + " --json --time-limit 10");
  ASSERT_EQ(no.exit_code, 1) << no.err;
  const auto answer = nlohmann::json::parse(no.out);
  if (answer.at("certificate").is_null()) {
    EXPECT_FALSE(answer.at("certificate_missing").get<std::string>().empty());
    const auto run = run_tool("embed " + wall + " " + stroller + " --verify " + f.dir.write("a.json", no.out));
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.out.find("no certificate"), std::string::npos) << run.out;
  } else {
    EXPECT_EQ(run_tool("embed " + wall + " " + stroller + " --verify " + f.dir.write("a.json", no.out)).exit_code, 0);
  }
}

TEST(EmbedVerify, BadAnswerFilesAreInputErrorsNamingFileAndJsonPath) {
  Files f;
  const std::string sub = f.generate("tree", 30, 30);
  const std::string super = f.generate("tree", 100, 100);
  const auto garbage = run_tool("embed " + sub + " " + super + " --verify " + f.dir.write("g.json", "{\"embeds\": "));
  EXPECT_EQ(garbage.exit_code, 2);
  EXPECT_NE(garbage.err.find("g.json"), std::string::npos) << garbage.err;
  const auto member = run_tool(
      "embed " + sub + " " + super + " --verify " +
      f.dir.write("m.json", R"({"embeds": false, "certificate": {"kind": "hall", "sub": [0, "nope"], "super": []}})"));
  EXPECT_EQ(member.exit_code, 2);
  EXPECT_NE(member.err.find("m.json: certificate.sub[1]"), std::string::npos) << member.err;
  const auto kind = run_tool("embed " + sub + " " + super + " --verify " +
                             f.dir.write("k.json", R"({"embeds": false, "certificate": {"kind": "hunch"}})"));
  EXPECT_EQ(kind.exit_code, 2);
  EXPECT_NE(kind.err.find("certificate.kind"), std::string::npos) << kind.err;
  const auto missing = run_tool("embed " + sub + " " + super + " --verify " + f.dir.file("absent.json"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("absent.json"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace mrs::testing
