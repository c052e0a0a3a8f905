// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/monomorphism.hpp  (private to embedding/)
// The labelled subgraph-monomorphism stage (SPEC §2, "Lattice designs"): an injective h with functions(m) ⊆
// functions(h(m)) and every sub link on a super link. A monomorphism is an embedding (every path has length 1);
// "no monomorphism" is not a no for embedding (a link may need a longer path).
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "mrs/graph/design.hpp"
#include "mrs/proofs/embedding_witness.hpp"

namespace mrs::embedding::detail {

struct MonomorphismLimits {
  std::optional<std::chrono::steady_clock::time_point> deadline;
  std::uint64_t node_limit = 5'000'000;  ///< search nodes (value assignments tried) before giving up
  std::uint64_t seed = 1;                ///< value order after the first restart
};

/// found: witness present. none: the search was exhausted, no monomorphism exists. limit: a limit was hit.
enum class MonomorphismResult { found, none, limit };

struct MonomorphismOutcome {
  MonomorphismResult result = MonomorphismResult::limit;
  std::optional<proofs::EmbeddingWitness> witness;  ///< mapping and one length-1 path per link
  std::uint64_t nodes = 0;
  std::uint64_t restarts = 0;
  std::string note;
};

/// The largest super-design the stage takes (its bitsets need |M1|·|M2|/64 + |M2|²/64 words).
inline constexpr std::size_t kMonomorphismMaxSuper = 16384;

/// A constraint-programming search for a labelled subgraph monomorphism of `sub` into `super` in the manner of
/// the Glasgow Subgraph Solver (bitset domains filtered by functions, degree and neighbourhood degree sequences;
/// adjacency and all-different propagation; smallest domain first; Luby restarts with a seeded value order).
/// Deterministic for a seed. Complete: `none` only after an exhausted run. Worst case exponential.
[[nodiscard]] MonomorphismOutcome find_monomorphism(const graph::Design& sub, const graph::Design& super,
                                                    const MonomorphismLimits& limits);

}  // namespace mrs::embedding::detail
