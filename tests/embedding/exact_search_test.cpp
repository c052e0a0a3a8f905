// SPDX-License-Identifier: BSD-3-Clause
// Hand-made hard cases for the complete search on general graphs (docs/design/embedding.md "exact").
#include <gtest/gtest.h>

#include <chrono>

// exact_search is private to embedding/; the tests reach it through its header on purpose.
#include "exact_search.hpp"
#include "mrs/proofs/embedding_oracle.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/test_support/classic_designs.hpp"

namespace {

using mrs::embedding::Answer;
using mrs::embedding::detail::exact_search;
using mrs::embedding::detail::StageLimits;
using mrs::embedding::detail::StageOutcome;
using mrs::graph::Design;
namespace ts = mrs::test_support;
namespace proofs = mrs::proofs;

// Runs the search and, for a yes, checks the witness with proofs/ and with the oracle's validator.
StageOutcome solve(const Design& sub, const Design& super, StageLimits limits = {}) {
  StageOutcome out = exact_search(sub, super, limits);
  EXPECT_EQ(out.answer == Answer::yes, out.witness.has_value()) << out.note;
  if (out.witness) {
    const auto check = mrs::proofs::check_embedding(sub, super, *out.witness);
    EXPECT_TRUE(check.ok) << check.reason;
    EXPECT_EQ(proofs::embedding_violation(sub, super, proofs::plain_embedding(sub, *out.witness)), "");
    for (std::size_t k = 0; k < out.witness->paths.size(); ++k) {
      EXPECT_EQ(out.witness->paths[k].sub_a, sub.links()[k].a);
      EXPECT_EQ(out.witness->paths[k].sub_b, sub.links()[k].b);
    }
  }
  return out;
}

TEST(ExactSearch, FindsK33InsideThePetersenGraph) {
  EXPECT_EQ(solve(ts::complete_bipartite_design(3, 3), ts::petersen_design()).answer, Answer::yes);
}

TEST(ExactSearch, ProvesK5IsNotInsideThePetersenGraph) {
  EXPECT_EQ(solve(ts::complete_design(5), ts::petersen_design()).answer, Answer::no);
}

TEST(ExactSearch, FindsANineCycleInThePetersenGraph) {
  EXPECT_EQ(solve(ts::cycle_design(9), ts::petersen_design()).answer, Answer::yes);
}

TEST(ExactSearch, ProvesThePetersenGraphIsNotHamiltonian) {
  // C_n embeds in G iff G has a cycle of length >= n; the Petersen graph has no 10-cycle. Degrees and counts all
  // pass here, so only the exhaustive search can say no.
  const StageOutcome out = solve(ts::cycle_design(10), ts::petersen_design());
  EXPECT_EQ(out.answer, Answer::no) << out.note;
  EXPECT_GT(out.stats.nodes, 0U);
}

TEST(ExactSearch, FindsLongCyclesOnlyUpToTheLongestCycleOfAGrid) {
  // A 3x4 grid is Hamiltonian (12-cycle); a 3x3 grid is bipartite with 9 vertices, so its longest cycle has 8.
  EXPECT_EQ(solve(ts::cycle_design(12), ts::grid_design(3, 4)).answer, Answer::yes);
  EXPECT_EQ(solve(ts::cycle_design(8), ts::grid_design(3, 3)).answer, Answer::yes);
  EXPECT_EQ(solve(ts::cycle_design(9), ts::grid_design(3, 3)).answer, Answer::no);
}

TEST(ExactSearch, ProvesK33IsNotInsideAPlanarGrid) {
  // Kuratowski: a planar graph contains no subdivision of K3,3.
  EXPECT_EQ(solve(ts::complete_bipartite_design(3, 3), ts::grid_design(4, 4)).answer, Answer::no);
}

TEST(ExactSearch, FindsK4AsASubdivisionInAThreeByThreeGrid) {
  EXPECT_EQ(solve(ts::complete_design(4), ts::grid_design(3, 3)).answer, Answer::yes);
}

TEST(ExactSearch, EmbedsAStarInACompleteGraphButNotInItsSpanningPath) {
  EXPECT_EQ(solve(ts::star_design(3), ts::complete_design(4)).answer, Answer::yes);
  EXPECT_EQ(solve(ts::star_design(3), ts::path_design(4)).answer, Answer::no);
}

TEST(ExactSearch, RejectsATriangleInAPath) {
  EXPECT_EQ(solve(ts::cycle_design(3), ts::path_design(6)).answer, Answer::no);
}

TEST(ExactSearch, EmbedsThePathOfThreeInThePathOfThree) {
  EXPECT_EQ(solve(ts::path_design(3), ts::path_design(3)).answer, Answer::yes);
}

TEST(ExactSearch, PlacesFunctionsAtTheEndsOfPathsNotInside) {
  // A grip-grip link embeds along a path whose interior has no functions, but not when a grip module would have
  // to serve as an interior vertex of the only path.
  const Design sub = ts::with_functions(ts::path_design(2), {{"grip"}, {"grip"}});
  const Design ends = ts::with_functions(ts::path_design(5), {{"grip"}, {}, {}, {}, {"grip"}});
  const StageOutcome out = solve(sub, ends);
  ASSERT_EQ(out.answer, Answer::yes);
  EXPECT_EQ(out.witness->paths.front().path.size(), 5U);
  const Design star = ts::with_functions(ts::path_design(3), {{"grip"}, {"grip"}, {"grip"}});
  const Design middle = ts::with_functions(ts::path_design(3), {{"grip"}, {}, {"grip", "sense"}});
  EXPECT_EQ(solve(star, middle).answer, Answer::no);
}

TEST(ExactSearch, NeedsFunctionSubsumptionOnEveryModule) {
  const Design sub = ts::with_functions(ts::cycle_design(3), {{"wheel"}, {"grip", "sense"}, {}});
  const Design yes = ts::with_functions(ts::complete_design(4), {{}, {"grip", "sense", "wheel"}, {"wheel"}, {}});
  const Design no = ts::with_functions(ts::complete_design(4), {{"grip"}, {"sense"}, {"wheel"}, {}});
  EXPECT_EQ(solve(sub, yes).answer, Answer::yes);
  EXPECT_EQ(solve(sub, no).answer, Answer::no);
}

// GCC 12 false positive (asan-ubsan preset): -Wmaybe-uninitialized inside libstdc++'s std::string when
// ModuleLabel's std::variant<std::uint64_t, std::string> move assignment is inlined here, as in
// set_agreement_test.cpp.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
TEST(ExactSearch, EmbedsDisconnectedSubDesignsComponentByComponent) {
  Design two_triangles = ts::cycle_design(3);
  {
    std::vector<mrs::graph::Module> modules(6);
    for (std::uint64_t i = 0; i < 6; ++i) modules[i].label = mrs::graph::ModuleLabel(i);
    std::vector<mrs::graph::Link> links;
    for (std::uint32_t base : {0U, 3U}) {
      links.push_back({{base}, {base + 1}});
      links.push_back({{base + 1}, {base + 2}});
      links.push_back({{base}, {base + 2}});
    }
    two_triangles = Design::with_links("two triangles", std::move(modules), std::move(links));
  }
  // Triangles embed as any cycles: two disjoint 4-cycles of a grid, the two 5-cycles of the Petersen graph.
  EXPECT_EQ(solve(two_triangles, ts::grid_design(3, 4)).answer, Answer::yes);
  EXPECT_EQ(solve(two_triangles, ts::petersen_design()).answer, Answer::yes);
  // The wheel W5 has no two disjoint cycles: a cycle avoiding the hub is the whole rim.
  std::vector<mrs::graph::Module> modules(6);
  for (std::uint64_t i = 0; i < 6; ++i) modules[i].label = mrs::graph::ModuleLabel(i);
  std::vector<mrs::graph::Link> links;
  for (std::uint32_t i = 1; i <= 5; ++i) {
    links.push_back({{0}, {i}});
    links.push_back({{i}, {i % 5 + 1}});
  }
  const Design wheel = Design::with_links("wheel", std::move(modules), std::move(links));
  EXPECT_EQ(solve(two_triangles, wheel).answer, Answer::no);
}
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic pop
#endif

TEST(ExactSearch, EmbedsTheEmptyDesignEverywhereAndNothingInTheEmptyDesign) {
  EXPECT_EQ(solve(Design{}, ts::petersen_design()).answer, Answer::yes);
  EXPECT_EQ(solve(ts::path_design(1), Design{}).answer, Answer::no);
}

TEST(ExactSearch, AnswersUndecidedAtTheNodeLimitNeverAGuess) {
  StageLimits limits;
  limits.node_limit = 20;
  const StageOutcome out = solve(ts::cycle_design(10), ts::petersen_design(), limits);
  EXPECT_EQ(out.answer, Answer::undecided);
  EXPECT_FALSE(out.witness.has_value());
  EXPECT_NE(out.note.find("node limit"), std::string::npos);
}

TEST(ExactSearch, AnswersUndecidedAfterThePassedDeadline) {
  StageLimits limits;
  limits.deadline = mrs::Deadline::at(std::chrono::steady_clock::now() - std::chrono::seconds(1));
  const StageOutcome out = solve(ts::cycle_design(9), ts::grid_design(3, 3), limits);
  EXPECT_EQ(out.answer, Answer::undecided);
  EXPECT_NE(out.note.find("time limit"), std::string::npos);
}

TEST(ExactSearch, CanUseLongerPathsThanTheShortestOnes) {
  // C6 into the 2x3 grid needs the outer 6-cycle; the shortest routes through the middle rung would block it.
  EXPECT_EQ(solve(ts::cycle_design(6), ts::grid_design(3, 2)).answer, Answer::yes);
}

}  // namespace
