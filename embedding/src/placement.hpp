// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/placement.hpp  (private to embedding/)
// The placement stage for lattice designs (docs/design/embedding.md, "Lattice designs"): a rigid motion of the lattice
// that puts every sub cell on a super cell, every sub link on a super link, functions subsumed.
#pragma once

#include "mrs/graph/design.hpp"
#include "stage.hpp"

namespace mrs::embedding::detail {

/// True when placement applies: both designs have a cell on every module.
[[nodiscard]] bool placement_applies(const graph::Design& sub, const graph::Design& super);

/// Tries the 24 proper rotations and, per rotation, every translation that puts one anchor sub module (one of
/// the rarest function set) on a super module that subsumes its functions; stops at the first placement with
/// every sub module on a super module of larger-or-equal functions and every sub link on a super link.
/// Limits: deadline. Stage::placement: yes with a witness (one length-1 path per link; the note names the
/// rotation and translation), otherwise undecided, never no (also when !placement_applies(sub, super)).
/// stats.placement_trials counts the (rotation, anchor target) pairs tried. Cost O(24 · A · |M1|) hash look-ups
/// in the worst case, A the number of compatible anchor targets; most trials fail within a few cells.
[[nodiscard]] StageOutcome find_placement(const graph::Design& sub, const graph::Design& super,
                                          const StageLimits& limits);

}  // namespace mrs::embedding::detail
