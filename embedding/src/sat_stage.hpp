// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/sat_stage.hpp  (private to embedding/)
#pragma once

#include <cstdint>

#include "stage.hpp"

namespace mrs::embedding::detail {

/// The SAT stage (docs/design/embedding.md, "The SAT stage"): the CNF of sat_encoding.hpp solved by CaDiCaL. Yes
/// with the model decoded to a witness; no with a clausal certificate (CaDiCaL's binary DRAT proof, which
/// proofs/ checks against its own rebuild of the CNF); undecided at `conflict_limit` conflicts, at the deadline
/// (CaDiCaL's terminator polls it), or when the encoding would have more than `step_limit` step variables.
/// limits.node_limit is not used: the conflict limit is the stage's deterministic unit of work. Stage::sat.
StageOutcome sat_stage(const graph::Design& sub, const graph::Design& super, const StageLimits& limits,
                       std::uint64_t conflict_limit, std::uint64_t step_limit);

}  // namespace mrs::embedding::detail
