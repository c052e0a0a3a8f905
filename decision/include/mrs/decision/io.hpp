// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Input and output of the decision layer: readings as CSV (a header of detector names, one row per slot)
/// and the decision config as JSON (`"format": "mrs-decision-1"`). Every reader either returns a complete
/// value or throws mrs::InputError naming the file and the line and column (CSV) or JSON path (config) and
/// what was expected; there is no partial result.
///
/// Config format:
///
///     { "format": "mrs-decision-1", "period": 100,
///       "detectors": [ {"name": "temperature", "epsilon": 0.5, "resolution": 0.01,
///                       "normal": [19.6, 21.2], "delta": 1.6},
///                      {"name": "salinity", "epsilon": 0.5, "resolution": 0.001,
///                       "bands": [34.1, 34.3, 34.5, 34.6, 34.8, 34.9]} ],
///       "events": [ {"morphology": "boat", "scores": [1, 2]} ] }
///
/// A detector gives either `normal` + `delta` (the thesis' r_l, r_u, δ) or `bands` (six increasing edges);
/// `epsilon` defaults to 0.5 and `resolution` to 0.01; `period` defaults to 100; `format` is optional.

#include <string>
#include <string_view>

#include "mrs/decision/pipeline.hpp"

namespace mrs::decision {

/// Parses readings CSV. Fields are separated by commas and may be surrounded by blanks; header names may be
/// double-quoted; blank lines are skipped; CRLF line ends are accepted. Throws InputError for an empty file, a
/// header without names or with an empty or repeated name, no rows, a missing or extra field, a field that is
/// not a number, NaN, infinity or out of the range of double. O(size of text).
[[nodiscard]] Readings read_readings_csv(std::string_view text, const std::string& source);

/// Writes readings as CSV that read_readings_csv reads back to the same values (shortest round-trip form).
[[nodiscard]] std::string write_readings_csv(const Readings& readings);

/// Parses a decision config (format above). Throws InputError with the JSON path for syntax errors, unknown
/// keys, wrong types, a missing or duplicated detector name, δ ≤ 0, r_l ≥ r_u, unsorted bands, both or neither
/// of `normal` and `bands`, ε < 0, resolution ≤ 0, τ < 1, no events, an event of the wrong length or a score
/// outside 0..3.
[[nodiscard]] DecisionConfig read_decision_config(std::string_view text, const std::string& source);

/// Writes a config as JSON (detectors with explicit `bands`) that read_decision_config reads back equal.
[[nodiscard]] std::string write_decision_config(const DecisionConfig& config);

}  // namespace mrs::decision
