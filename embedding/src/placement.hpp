// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/placement.hpp  (private to embedding/)
// The placement stage for lattice designs (SPEC §2, "Lattice designs"): a rigid motion of the lattice that puts
// every sub cell on a super cell, every sub link on a super link, functions subsumed.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "mrs/graph/design.hpp"
#include "mrs/graph/rotation.hpp"
#include "mrs/proofs/embedding_witness.hpp"

namespace mrs::embedding::detail {

struct PlacementOutcome {
  std::optional<graph::Placement> placement;        ///< the first placement found, if any
  std::optional<proofs::EmbeddingWitness> witness;  ///< its witness: the mapping and one length-1 path per link
  std::uint64_t trials = 0;                         ///< (rotation, anchor target) pairs tried
  bool complete = true;                             ///< false when the deadline stopped the enumeration
  std::string note;
};

/// True when placement applies: both designs have a cell on every module.
[[nodiscard]] bool placement_applies(const graph::Design& sub, const graph::Design& super);

/// Tries the 24 proper rotations and, per rotation, every translation that puts one anchor sub module (one of
/// the rarest function set) on a super module that subsumes its functions; stops at the first placement with
/// every sub module on a super module of larger-or-equal functions and every sub link on a super link.
/// Precondition: placement_applies(sub, super). Cost O(24 · A · |M1|) hash look-ups in the worst case, A the
/// number of compatible anchor targets; most trials fail within a few cells.
[[nodiscard]] PlacementOutcome find_placement(const graph::Design& sub, const graph::Design& super,
                                              std::optional<std::chrono::steady_clock::time_point> deadline);

}  // namespace mrs::embedding::detail
