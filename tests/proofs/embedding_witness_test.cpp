// SPDX-License-Identifier: BSD-3-Clause
// The independent checker on hand-made witnesses: each condition of Def. 3 accepted when it holds and rejected,
// with a reason, when it is broken.

#include <gtest/gtest.h>

#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/test_support/classic_designs.hpp"

namespace mrs::proofs {
namespace {

namespace ts = mrs::test_support;
using graph::ModuleId;

ModuleId m(std::uint32_t i) { return ModuleId{i}; }

// sub: path 0-1-2; super: path 0-1-2-3-4. h = (0, 2, 4), paths 0-1-2 and 2-3-4.
EmbeddingWitness path_witness() {
  return EmbeddingWitness{{m(0), m(2), m(4)}, {{m(0), m(1), {m(0), m(1), m(2)}}, {m(1), m(2), {m(2), m(3), m(4)}}}};
}

TEST(EmbeddingChecker, AcceptsAPathStretchedAlongALongerPath) {
  const CheckResult r = check_embedding(ts::path_design(3), ts::path_design(5), path_witness());
  EXPECT_TRUE(r.ok) << r.reason;
}

TEST(EmbeddingChecker, AcceptsAPathGivenFromEitherEndOfItsLink) {
  EmbeddingWitness w = path_witness();
  w.paths[1] = {m(2), m(1), {m(4), m(3), m(2)}};
  EXPECT_TRUE(check_embedding(ts::path_design(3), ts::path_design(5), w).ok);
}

TEST(EmbeddingChecker, RejectsAMappingOfTheWrongLength) {
  EmbeddingWitness w = path_witness();
  w.image.pop_back();
  EXPECT_FALSE(check_embedding(ts::path_design(3), ts::path_design(5), w));
}

TEST(EmbeddingChecker, RejectsTwoModulesOnOneImage) {
  const graph::Design sub = ts::path_design(2);
  const EmbeddingWitness w{{m(1), m(1)}, {{m(0), m(1), {m(1), m(1)}}}};
  const CheckResult r = check_embedding(sub, ts::path_design(3), w);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("injective"), std::string::npos) << r.reason;
}

TEST(EmbeddingChecker, RejectsAMissingFunction) {
  const graph::Design sub = ts::with_functions(ts::path_design(3), {{"grip"}, {}, {}});
  const graph::Design super = ts::with_functions(ts::path_design(5), {{}, {}, {}, {}, {"grip"}});
  EXPECT_FALSE(check_embedding(sub, super, path_witness()));
  const graph::Design super_ok = ts::with_functions(ts::path_design(5), {{"grip", "sense"}, {}, {}, {}, {}});
  EXPECT_TRUE(check_embedding(sub, super_ok, path_witness()).ok);
}

TEST(EmbeddingChecker, RejectsADroppedPath) {
  EmbeddingWitness w = path_witness();
  w.paths.pop_back();
  EXPECT_FALSE(check_embedding(ts::path_design(3), ts::path_design(5), w));
}

TEST(EmbeddingChecker, RejectsTwoPathsForOneLink) {
  EmbeddingWitness w = path_witness();
  w.paths[1] = w.paths[0];
  EXPECT_FALSE(check_embedding(ts::path_design(3), ts::path_design(5), w));
}

TEST(EmbeddingChecker, RejectsAPathAlongAMissingLink) {
  EmbeddingWitness w = path_witness();
  w.paths[0].path = {m(0), m(2)};
  EXPECT_FALSE(check_embedding(ts::path_design(3), ts::path_design(5), w));
}

TEST(EmbeddingChecker, RejectsAPathThatStartsElsewhere) {
  EmbeddingWitness w = path_witness();
  w.paths[1].path = {m(3), m(4)};
  EXPECT_FALSE(check_embedding(ts::path_design(3), ts::path_design(5), w));
}

TEST(EmbeddingChecker, RejectsAPathThroughTheImageOfAnotherModule) {
  // sub: path 0-1 plus isolated 2; h = (0, 2, 1): the path 0-1-2 runs through h(2) = 1.
  const graph::Design sub = graph::Design::with_links("p2+1",
                                                      {graph::Module{graph::ModuleLabel(std::uint64_t{0}), {}, {}, {}},
                                                       graph::Module{graph::ModuleLabel(std::uint64_t{1}), {}, {}, {}},
                                                       graph::Module{graph::ModuleLabel(std::uint64_t{2}), {}, {}, {}}},
                                                      {{m(0), m(1)}});
  const EmbeddingWitness w{{m(0), m(2), m(1)}, {{m(0), m(1), {m(0), m(1), m(2)}}}};
  const CheckResult r = check_embedding(sub, ts::path_design(3), w);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("image"), std::string::npos) << r.reason;
}

TEST(EmbeddingChecker, RejectsTwoPathsSharingAnInteriorModule) {
  // sub: star K1,2 plus a separate link; super: a "plus" shape where two paths would need the same centre.
  // Simplest: sub = two disjoint links (0-1, 2-3); super = star with centre 4 and leaves 0..3.
  std::vector<graph::Module> modules(4);
  for (std::uint32_t i = 0; i < 4; ++i) modules[i].label = graph::ModuleLabel(std::uint64_t{i});
  const graph::Design sub = graph::Design::with_links("2K2", modules, {{m(0), m(1)}, {m(2), m(3)}});
  const graph::Design super = ts::star_design(4);  // centre 0, leaves 1..4
  const EmbeddingWitness w{{m(1), m(2), m(3), m(4)},
                           {{m(0), m(1), {m(1), m(0), m(2)}}, {m(2), m(3), {m(3), m(0), m(4)}}}};
  const CheckResult r = check_embedding(sub, super, w);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("share"), std::string::npos) << r.reason;
}

TEST(EmbeddingChecker, RejectsAPathThatVisitsAModuleTwice) {
  const graph::Design sub = ts::path_design(2);
  const graph::Design super = ts::cycle_design(4);
  const EmbeddingWitness w{{m(0), m(1)}, {{m(0), m(1), {m(0), m(3), m(2), m(3), m(2), m(1)}}}};
  EXPECT_FALSE(check_embedding(sub, super, w));
}

TEST(EmbeddingChecker, AcceptsAFourCycleInTheCubeOnlyWhenItsPathsAreDisjoint) {
  // Not a subgraph: the cycle's links become paths of length two in the cube Q3 (corners 0..7, bits as axes).
  std::vector<graph::Module> cube(8);
  std::vector<graph::Link> links;
  for (std::uint32_t v = 0; v < 8; ++v) {
    cube[v].label = graph::ModuleLabel(std::uint64_t{v});
    for (std::uint32_t bit = 1; bit < 8; bit <<= 1) {
      if (v < (v ^ bit)) links.push_back({m(v), m(v ^ bit)});
    }
  }
  const graph::Design q3 = graph::Design::with_links("cube", cube, links);
  const graph::Design c4 = ts::cycle_design(4);  // 0-1-2-3-0
  // h = 0, 3, 6, 5 (even corners); the middle corners of the paths are odd.
  EmbeddingWitness w{{m(0), m(3), m(6), m(5)},
                     {{m(0), m(1), {m(0), m(2), m(3)}},
                      {m(1), m(2), {m(3), m(7), m(6)}},
                      {m(2), m(3), {m(6), m(4), m(5)}},
                      {m(0), m(3), {m(0), m(4), m(5)}}}};
  const CheckResult shared = check_embedding(c4, q3, w);
  EXPECT_FALSE(shared.ok) << "corner 4 is the middle of two paths";
  w.paths[3].path = {m(0), m(1), m(5)};
  const CheckResult ok = check_embedding(c4, q3, w);
  EXPECT_TRUE(ok.ok) << ok.reason;
}

}  // namespace
}  // namespace mrs::proofs
