// SPDX-License-Identifier: BSD-3-Clause
// The topological search's value order on abstract subdivisions (embedding/src/topological_signature.cpp and the
// stranding look-ahead of chain_path, topological_routes.cpp). The pairs are the lattice bench's (seeds as there).
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

// The stage is private to embedding/; the tests reach it through its headers on purpose.
#include "adjacency.hpp"
#include "topological.hpp"
#include "topological_signature.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/test_support/lattice_families.hpp"

namespace mrs::embedding {
namespace {

using graph::Design;

// The inputs of signature_mismatch as the search builds them: chain modules of the sub (plain, degree 2), plain
// degree-2 modules of the super, and the sub's function classes (distinct function sets) with the super modules
// having each.
struct SignatureInputs {
  detail::Adjacency adj1, adj2;
  std::vector<char> chain1, plain2;
  std::vector<int> class_of_sub;
  std::vector<std::vector<int>> classes_of_super;
  std::size_t classes = 0;
};

SignatureInputs inputs_of(const Design& sub, const Design& super) {
  SignatureInputs in{detail::adjacency_of(sub), detail::adjacency_of(super), {}, {}, {}, {}, 0};
  for (std::size_t u = 0; u < sub.module_count(); ++u)
    in.chain1.push_back(in.adj1[u].size() == 2 && sub.modules()[u].functions.empty() ? 1 : 0);
  for (std::size_t v = 0; v < super.module_count(); ++v)
    in.plain2.push_back(in.adj2[v].size() == 2 && super.modules()[v].functions.empty() ? 1 : 0);
  std::map<std::vector<std::string>, int> index;
  std::vector<const graph::FunctionSet*> sets;
  for (const auto& m : sub.modules()) {
    if (m.functions.empty()) {
      in.class_of_sub.push_back(-1);
      continue;
    }
    const auto [it, fresh] = index.try_emplace(m.functions.names(), static_cast<int>(sets.size()));
    if (fresh) sets.push_back(&m.functions);
    in.class_of_sub.push_back(it->second);
  }
  in.classes = sets.size();
  for (const auto& m : super.modules()) {
    in.classes_of_super.emplace_back();
    for (std::size_t c = 0; c < sets.size(); ++c) {
      if (sets[c]->subset_of(m.functions)) in.classes_of_super.back().push_back(static_cast<int>(c));
    }
  }
  return in;
}

TEST(TopologicalSignature, EveryCopyInAPlainSubdivisionMatchesItsModuleExactly) {
  // A subdivision without extra links keeps every distance counted in modules other than plain degree 2, so each
  // sub module's copy (the super module with its label) has mismatch 0; a module's lattice neighbour's copy, at other
  // distances from the wheels and sensors, does not, for some module of the wall.
  const Design sub = graph::make_design("wall", 50);
  const Design super = test_support::subdivision(sub, 10, 0.0);
  const SignatureInputs in = inputs_of(sub, super);
  const auto mismatch = detail::signature_mismatch(in.adj1, in.adj2, in.chain1, in.plain2, in.class_of_sub,
                                                   in.classes_of_super, in.classes, 4'000'000);
  ASSERT_EQ(mismatch.size(), sub.module_count() * super.module_count());
  std::size_t told_apart = 0;
  for (std::size_t u = 0; u < sub.module_count(); ++u) {
    const auto copy = super.find(sub.modules()[u].label);
    ASSERT_TRUE(copy) << u;
    EXPECT_EQ(mismatch[u * super.module_count() + copy->index()], 0) << u;
    for (const int x : in.adj1[u]) {
      const auto neighbour_copy = super.find(sub.modules()[static_cast<std::size_t>(x)].label);
      if (mismatch[u * super.module_count() + neighbour_copy->index()] > 0) ++told_apart;
    }
  }
  EXPECT_GT(told_apart, 0U);
  // Above the pair limit, or without functions, there is no table (the search then orders by its distances alone).
  EXPECT_TRUE(detail::signature_mismatch(in.adj1, in.adj2, in.chain1, in.plain2, in.class_of_sub, in.classes_of_super,
                                         in.classes, 100)
                  .empty());
}

TEST(TopologicalSignature, FindsTheTableThatWasUndecidedAfterTwoMillionNodes) {
  // The bench's subdivided-extra table 50 (seed 4): the direct arc 17-18 had a cheaper path (cost 4) through the one
  // module beside the copy of 49 than along its own chain (cost 5), 49's chain to 18 had no way left, and 48's copy
  // came eighth among its values. Undecided after 2 M nodes before; about 4 600 placements (3 restarts) now that
  // chain_path charges for stranded modules, the value order's distances pass other arcs at a price, and equal
  // values go by the signature mismatch (leaving any one of the three out still finds it within 2 M nodes).
  const Design sub = graph::make_design("table", 50);
  const Design super = test_support::subdivision(sub, 4, 0.1);
  const auto out = detail::find_topological_embedding(sub, super, {mrs::Deadline{}, 50'000, 1});
  ASSERT_TRUE(out.witness) << out.note;
  EXPECT_TRUE(proofs::check_embedding(sub, super, *out.witness).ok);
}

}  // namespace
}  // namespace mrs::embedding
