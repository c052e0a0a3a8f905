// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/monomorphism.hpp  (private to embedding/)
// The labelled subgraph-monomorphism stage (docs/design/embedding.md, "Lattice designs"): an injective h with
// functions(m) ⊆ functions(h(m)) and every sub link on a super link. A monomorphism is an embedding (every path has
// length 1); "no monomorphism" is not a no for embedding (a link may need a longer path).
#pragma once

#include <cstddef>

#include "mrs/graph/design.hpp"
#include "stage.hpp"

namespace mrs::embedding::detail {

/// The largest super-design the stage takes (its bitsets need |M1|·|M2|/64 + |M2|²/64 words).
inline constexpr std::size_t kMonomorphismMaxSuper = 16384;

/// A constraint-programming search for a labelled subgraph monomorphism of `sub` into `super` in the manner of
/// the Glasgow Subgraph Solver (bitset domains filtered by functions, degree and neighbourhood degree sequences;
/// adjacency and all-different propagation; smallest domain first; Luby restarts with a seeded value order).
/// Deterministic for a seed. Limits: deadline, node_limit (value assignments tried), seed (the value order after
/// the first restart). Answers its own question, Stage::monomorphism: yes with a witness (one length-1 path per
/// link); no only after an exhausted run (no monomorphism exists, which is a no for embedding only when both
/// designs have as many modules); undecided at a limit. Worst case exponential.
[[nodiscard]] StageOutcome find_monomorphism(const graph::Design& sub, const graph::Design& super,
                                             const StageLimits& limits);

}  // namespace mrs::embedding::detail
