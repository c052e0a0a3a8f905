// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/exact_search.hpp  (private to embedding/)
#pragma once
#include "stage.hpp"
namespace mrs::embedding::detail {
/// Complete search: yes with a witness, no (proved), or undecided when a limit is hit — never a guess.
/// Limits: deadline, node_limit (search nodes). Stage::exact.
StageOutcome exact_search(const graph::Design& sub, const graph::Design& super, const StageLimits& limits);
}  // namespace mrs::embedding::detail
