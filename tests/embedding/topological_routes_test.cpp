// SPDX-License-Identifier: BSD-3-Clause
// The topological search on abstract subdivisions (embedding/src/topological_routes.cpp): long chains routed off their
// own first half, and every yes still a checked embedding. The pairs are built as the lattice bench builds its
// subdivided families (test_support::subdivision, lattice_families.hpp), so the seeds name the bench's pairs.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

// The stage is private to embedding/; the tests reach it through its header on purpose.
#include "topological.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/test_support/lattice_families.hpp"

namespace mrs::embedding {
namespace {

using graph::Design;

TEST(TopologicalRoutes, RoutesTheCanesLongChainsAlongTheSubdividedShaft) {
  // The bench's subdivided-extra cane 50 (seed 6): a path of 50 modules whose chains need 31 and 15 interior
  // modules. Its long arc's two cheapest halves meet; the second half searched off the first runs along the shaft.
  // It took more than 2 M nodes before (undecided in the bench), 5 placements now.
  const Design sub = graph::make_design("cane", 50);
  const Design super = test_support::subdivision(sub, 6, 0.1);
  const auto out = detail::find_topological_embedding(sub, super, {mrs::Deadline{}, 20'000, 1});
  ASSERT_TRUE(out.witness) << out.note;
  EXPECT_TRUE(proofs::check_embedding(sub, super, *out.witness).ok);
}

TEST(TopologicalRoutes, FindsEveryPlainSubdivisionAndChecksEveryYes) {
  // Without extra links every subdivision of a catalogue kind is found quickly; with them (rip-up and reroute,
  // values that rip an arc up) every yes found is still an embedding by the checker.
  std::uint64_t seed = 100;
  for (const char* kind : {"chair", "table", "cane", "mtran-chair", "wall", "stroller", "boat", "wheel", "snake"}) {
    const Design sub = graph::make_design(kind, 40);
    const Design plain = test_support::subdivision(sub, seed++, 0.0);
    const auto found = detail::find_topological_embedding(sub, plain, {mrs::Deadline{}, 50'000, 1});
    ASSERT_TRUE(found.witness) << kind << ": " << found.note;
    EXPECT_TRUE(proofs::check_embedding(sub, plain, *found.witness).ok) << kind;
    const Design extra = test_support::subdivision(sub, seed++, 0.1);
    const auto out = detail::find_topological_embedding(sub, extra, {mrs::Deadline{}, 5'000, 1});
    if (out.witness) {
      EXPECT_TRUE(proofs::check_embedding(sub, extra, *out.witness).ok) << kind;
    }
  }
}

}  // namespace
}  // namespace mrs::embedding
