// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The one JSON form of a decision (docs/cli.md, `mrs embed --json`), used by the tool and by campaigns. Opt-in, as
/// graph/json.hpp: including it brings nlohmann/json in; embed.hpp does not need it.

#include <nlohmann/json.hpp>

#include "mrs/embedding/embed.hpp"
#include "mrs/graph/design.hpp"

namespace mrs::embedding {

/// `result` as a JSON object, keys in this order: "embeds" (true, false, or null when undecided), "algorithm",
/// "stage", "mapping" ([sub label, super label] per sub module), "paths" ([sub label, sub label, [super labels]]
/// per link), "verified", "stats" (iterations, messages, energy, seconds, nodes, placement_trials, stage, and
/// "fset" with its two stages when present), "exact", "note", and for a no "certificate" (proofs/answer_json.hpp's
/// form, or null with "certificate_missing" saying why there is none). Labels are written as the design files give them
/// (a number stays a number). Preconditions: `sub` and `super` are the designs `result` was decided on. O(|M1| + total
/// path length).
[[nodiscard]] nlohmann::ordered_json to_json(const graph::Design& sub, const graph::Design& super,
                                             const EmbedResult& result);

}  // namespace mrs::embedding
