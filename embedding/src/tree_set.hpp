// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/tree_set.hpp (private to embedding/): the tree algorithms of docs/design/embedding.md — exact two-pass
// SET, the thesis' naive SET (one bottom-up pass per rooting of S2), FSET (Ts% training sample of roots first) and FSET
// with ranked roots. All of them are exact on trees; they differ only in the order and amount of work.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mrs/embedding/embed.hpp"
#include "mrs/graph/design.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "stage.hpp"

namespace mrs::embedding::detail {

/// How the rooted (one-pass-per-rooting) variants order the rootings of S2.
enum class RootOrder {
  random,       ///< naive SET: a seeded random permutation of all modules of S2
  fset_sample,  ///< FSET: ⌈Ts·|M2|/100⌉ sampled roots first (seeded), then the rest in random order
  ranked,       ///< roots that pass every necessary condition for h(r1), the others are provably useless
};

// Every tree algorithm takes StageLimits (deadline; table_bytes_limit: undecided, before allocating, above it;
// seed for the variants with random choices) and returns a StageOutcome with iterations (rootings of S2 tried;
// two-pass SET: 1) and messages (table values sent along directed links of S2), fset for FSET's two stages, and
// exact = false only for fset's no after the candidates alone. Its witness is not yet checked by proofs/.

/// Exact two-pass SET. Preconditions: both designs are trees (connected, n - 1 links), sub non-empty.
/// Time O(|M1|·|M2|·d³) with d the maximum degree (one small bipartite matching per state); memory
/// (|M1|·(5|M2| - 4)) bits for the tables R and D. Stage::set.
[[nodiscard]] StageOutcome set_two_pass(const graph::Design& sub, const graph::Design& super,
                                        const StageLimits& limits);

/// A training tree (Algorithm 6, stage 1): the subtree of `tree` spanning `sample` (the union of the paths
/// between sampled modules), with its unsampled modules of degree 2 suppressed, so that it is a topological
/// minor of `tree` (its unsampled modules have degree ≥ 3; its leaves are sampled). Module 0 is sample[0];
/// `original[i]` is module i's id in `tree`. No cells (suppressing joins modules that are not face-adjacent).
/// Preconditions: `tree` is a tree, `sample` non-empty with distinct ids. O(|tree|).
struct TrainingTree {
  graph::Design design;
  std::vector<std::uint32_t> original;
};
[[nodiscard]] TrainingTree training_tree(const graph::Design& tree, const std::vector<std::uint32_t>& sample);

/// FSET as the thesis' Algorithm 6 (docs/design/embedding.md), in our reading. Stage 1 (root selection): seeded samples
/// of N_s = ⌈Ts·|M1|/100⌉ modules of each tree, the training trees spanning them (unsampled degree-2 modules
/// suppressed), two-pass SET of the training sub-tree into the training super-tree; its candidates are the super
/// modules w with R(r1', w | ⊥) true, ranked by how many states R(r1', w | x) hold. Stage 2 (morphology formation):
/// naive-SET rootings of the full trees with S1 rooted at r1', S2 at the candidates first, then every other module in
/// seeded random order: exact. With `stop_after_candidates` (the thesis' speed/error trade-off, §5.3.3) stage 2 ends
/// after the candidates, and a no is then not exact (`exact = false`). limits.seed draws the samples and the order of
/// the remaining roots. Stage::set_rootings.
[[nodiscard]] StageOutcome fset_two_stage(const graph::Design& sub, const graph::Design& super, double ts_percent,
                                          bool stop_after_candidates, const StageLimits& limits);

/// The rooted variants: naive SET, FSET and ranked FSET. Same preconditions. Worst case O(|M1|·|M2|²·d³).
/// `ts_percent` is used by RootOrder::fset_sample only; limits.seed fixes every random choice. Stage::set_rootings.
[[nodiscard]] StageOutcome set_rootings(const graph::Design& sub, const graph::Design& super, RootOrder order,
                                        double ts_percent, const StageLimits& limits);

}  // namespace mrs::embedding::detail
