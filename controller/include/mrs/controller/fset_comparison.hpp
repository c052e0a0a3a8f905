// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// An experiment harness for the thesis' FSET claim (§5.3.3, Fig. 5.8–5.10): FSET against the thesis' SET
/// baseline (naive SET: re-rooting in random order) on yes-instances built by construction. The sub-tree is the
/// first |M1| modules, in breadth-first order from module 0, of a random polycube spanning tree (a connected part
/// of a tree is a subtree, so it embeds). FSET is measured in both readings (Algorithm 6 and a uniform sample of
/// roots), ranked FSET beside them, and Algorithm 6 stopped after its candidates (the thesis' speed/error
/// trade-off) for its false-no rate. Used by the demo's missions section ("thesis reported vs ours").

#include <cstddef>
#include <cstdint>

namespace mrs::controller {

/// What the comparison runs; every field has a default (the full demo's sizes).
struct FsetComparisonParams {
  std::size_t pairs = 4;            ///< pairs, seeds 1..pairs (the tree's seed and the embedding seed)
  std::size_t sub_modules = 100;    ///< |M1|
  std::size_t super_modules = 500;  ///< |M2|
  double time_limit_seconds = 5.0;  ///< per decision; a pair where any method hits it is left out
  double ts_percent = 10.0;         ///< FSET's Ts
};

/// Work summed over the pairs that every method decided.
struct FsetWork {
  double seconds = 0;
  std::uint64_t iterations = 0;
  double energy = 0;
};

/// The comparison's sums and counts.
struct FsetComparison {
  std::size_t pairs = 0, sub = 0, super = 0;
  FsetWork naive, fset, uniform, ranked;  ///< naive SET, Algorithm 6, uniform root sample, ranked FSET
  std::size_t disagreements = 0;          ///< both decided, different answers (a bug if ever non-zero)
  std::size_t undecided = 0;              ///< pairs where any method hit the time limit (left out of the sums)
  std::size_t first_candidate = 0;        ///< Algorithm 6: the first candidate root succeeded
  std::size_t stopped_false_no = 0;       ///< Algorithm 6 stopped after the candidates said no on a yes-pair
};

/// Runs the comparison (necessary conditions off, so that the algorithms' own work is measured). Complexity:
/// five decisions per pair, each bounded by the time limit.
[[nodiscard]] FsetComparison compare_fset_with_set(const FsetComparisonParams& params = {});

}  // namespace mrs::controller
