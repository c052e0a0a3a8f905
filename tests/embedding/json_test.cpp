// SPDX-License-Identifier: BSD-3-Clause
// embedding::to_json, the one JSON form of a decision that `mrs embed --json` prints and campaigns read: keys in
// their documented order, labels as the designs spell them, null for undecided, FSET's stages only for fset.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mrs/embedding/embed.hpp"
#include "mrs/embedding/json.hpp"
#include "mrs/graph/design.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/test_support/classic_designs.hpp"

namespace mrs::embedding {
namespace {

using graph::Design;
using graph::ModuleId;
using graph::ModuleLabel;
namespace ts = mrs::test_support;

std::vector<std::string> keys_of(const nlohmann::ordered_json& object) {
  std::vector<std::string> keys;
  for (const auto& item : object.items()) keys.push_back(item.key());
  return keys;
}

// Two modules labelled "a" and "b" on one link, into a path of three modules labelled 10, 11, 12.
Design labelled_link() {
  std::vector<graph::Module> mods(2);
  mods[0].label = ModuleLabel(std::string("a"));
  mods[1].label = ModuleLabel(std::string("b"));
  return Design::with_links("link", std::move(mods), {{ModuleId{0}, ModuleId{1}}});
}

Design numbered_path() {
  std::vector<graph::Module> mods(3);
  for (std::uint64_t i = 0; i < 3; ++i) mods[i].label = ModuleLabel(10 + i);
  return Design::with_links("path", std::move(mods), {{ModuleId{0}, ModuleId{1}}, {ModuleId{1}, ModuleId{2}}});
}

TEST(Json, AYesNamesModulesByTheirLabelsInTheDocumentedKeyOrder) {
  const Design sub = labelled_link();
  const Design super = numbered_path();
  const EmbedResult r = decide(sub, super);
  ASSERT_EQ(r.answer, Answer::yes) << r.note;
  const auto j = to_json(sub, super, r);
  EXPECT_EQ(keys_of(j), (std::vector<std::string>{"embeds", "algorithm", "stage", "mapping", "paths", "verified",
                                                  "stats", "exact", "note"}));
  EXPECT_EQ(j["embeds"], true);
  EXPECT_EQ(j["algorithm"], to_string(r.algorithm));
  EXPECT_EQ(j["verified"], true);
  ASSERT_EQ(j["mapping"].size(), 2U);
  EXPECT_EQ(j["mapping"][0][0], "a");
  EXPECT_TRUE(j["mapping"][0][1].is_number_unsigned());
  EXPECT_EQ(j["mapping"][0][1], 10 + r.witness->image[0].value);
  ASSERT_EQ(j["paths"].size(), 1U);
  EXPECT_EQ(j["paths"][0][0], "a");
  EXPECT_EQ(j["paths"][0][1], "b");
  EXPECT_EQ(j["paths"][0][2].size(), r.witness->paths[0].path.size());
  EXPECT_EQ(keys_of(j["stats"]), (std::vector<std::string>{"iterations", "messages", "energy", "seconds", "nodes",
                                                           "placement_trials", "stage"}));
  EXPECT_EQ(j["stats"]["energy"], r.stats.energy);
}

TEST(Json, ANoHasFalseAndAnEmptyMapping) {
  const EmbedResult r = decide(ts::path_design(5), ts::path_design(3));
  ASSERT_EQ(r.answer, Answer::no);
  const auto j = to_json(ts::path_design(5), ts::path_design(3), r);
  EXPECT_EQ(j["embeds"], false);
  EXPECT_EQ(j["stage"], "necessary");
  EXPECT_TRUE(j["mapping"].empty());
  EXPECT_TRUE(j["paths"].empty());
  EXPECT_EQ(j["verified"], false);
  EXPECT_EQ(j["note"], r.note);
}

TEST(Json, AnUndecidedAnswerIsNull) {
  // The placement stage needs cells; without them it says nothing.
  EmbedParams p;
  p.algorithm = Algorithm::placement;
  const EmbedResult r = decide(ts::cycle_design(4), ts::grid_design(3, 3), p);
  ASSERT_EQ(r.answer, Answer::undecided);
  EXPECT_TRUE(to_json(ts::cycle_design(4), ts::grid_design(3, 3), r)["embeds"].is_null());
}

TEST(Json, OnlyFsetReportsItsTwoStages) {
  EmbedParams p;
  p.algorithm = Algorithm::fset;
  const Design sub = ts::path_design(4);
  const Design super = graph::chain(9);
  const auto with = to_json(sub, super, decide(sub, super, p));
  ASSERT_TRUE(with["stats"].contains("fset"));
  EXPECT_EQ(with["stats"]["fset"].size(), 10U);
  EXPECT_EQ(with["stats"]["fset"]["sample"], 1);
  p.algorithm = Algorithm::set;
  EXPECT_FALSE(to_json(sub, super, decide(sub, super, p))["stats"].contains("fset"));
}

}  // namespace
}  // namespace mrs::embedding
