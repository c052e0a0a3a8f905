// embedding/src/tree_set.hpp (private to embedding/): the tree algorithms of SPEC §2 — exact two-pass SET,
// the thesis' naive SET (one bottom-up pass per rooting of S2), FSET (Ts% training sample of roots first) and
// FSET with ranked roots. All of them are exact on trees; they differ only in the order and amount of work.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "mrs/embedding/embed.hpp"
#include "mrs/graph/design.hpp"
#include "mrs/proofs/embedding_witness.hpp"

namespace mrs::embedding::detail {

/// How the rooted (one-pass-per-rooting) variants order the rootings of S2.
enum class RootOrder {
  random,      ///< naive SET: a seeded random permutation of all modules of S2
  fset_sample, ///< FSET: ⌈Ts·|M2|/100⌉ sampled roots first (seeded), then the rest in random order
  ranked,      ///< roots that pass every necessary condition for h(r1), the others are provably useless
};

/// Limits shared by the tree algorithms.
struct TreeLimits {
  std::optional<std::chrono::steady_clock::time_point> deadline;  ///< undecided once passed
  std::uint64_t table_bytes_limit = UINT64_MAX;                   ///< undecided, before allocating, above it
};

/// What a tree algorithm found. `witness` is set exactly when answer == yes (not yet checked by proofs/).
struct TreeOutcome {
  Answer answer = Answer::undecided;
  std::optional<proofs::EmbeddingWitness> witness;
  std::uint64_t iterations = 0;  ///< rootings of S2 tried (two-pass SET: 1)
  std::uint64_t messages = 0;    ///< table values sent along directed links of S2
  std::string note;
};

/// Exact two-pass SET. Preconditions: both designs are trees (connected, n - 1 links), sub non-empty.
/// Time O(|M1|·|M2|·d³) with d the maximum degree (one small bipartite matching per state); memory
/// (|M1|·(5|M2| - 4)) bits for the tables R and D.
[[nodiscard]] TreeOutcome set_two_pass(const graph::Design& sub, const graph::Design& super, const TreeLimits& limits);

/// The rooted variants: naive SET, FSET and ranked FSET. Same preconditions. Worst case O(|M1|·|M2|²·d³).
/// `ts_percent` is used by RootOrder::fset_sample only; `seed` fixes every random choice.
[[nodiscard]] TreeOutcome set_rootings(const graph::Design& sub, const graph::Design& super, RootOrder order,
                                       double ts_percent, std::uint64_t seed, const TreeLimits& limits);

}  // namespace mrs::embedding::detail
