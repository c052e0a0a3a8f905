// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Period reports as JSON (the shape used by `mrs decide` and `mrs scenario sensing`) and as a readable table, plus
/// totals over a run.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mrs/decision/pipeline.hpp"

namespace mrs::decision {

/// Sums over the periods of a run.
struct RunTotals {
  std::uint64_t readings = 0;
  std::uint64_t stored = 0;
  MethodBits bits;
  std::vector<std::uint64_t> decisions;  ///< periods won by each event
  /// Reconfigurations of the two modes: period-only (Algorithm 3's decision changes between consecutive periods)
  /// and event-driven (Algorithm 2 per slot, plus Algorithm 3's corrections at the periods' ends).
  std::uint64_t period_only_reconfigurations = 0;
  std::uint64_t event_driven_reconfigurations = 0;
  std::uint64_t event_driven_corrections = 0;
  std::optional<std::size_t> last_decision;  ///< the last period's event (for the period-only count)
};

/// Adds one period to running totals (periods in order): totals() of a run, one period at a time, for runs too
/// long to hold their reports.
void add_period(RunTotals& totals, const PeriodReport& report, const DecisionConfig& config);

/// Totals of `reports` (made with `config`).
[[nodiscard]] RunTotals totals(const std::vector<PeriodReport>& reports, const DecisionConfig& config);

/// One period as JSON: `{"index", "first_slot", "readings", "stored", "bits": {"raw", "thesis", "lec",
/// "deadband", "pmc_mr"}, "decision", "strengths": [[morphology, G], …], "event_votes": [[morphology, slots], …],
/// "memberships": [[m0, m1, m2, m3] per detector], "signed_scores": [[count of −3 … +3] per detector],
/// "raw_readings": {"decision", "strengths", "memberships"} (Algorithm 3 on every raw reading),
/// "event_driven": {"reconfigurations", "before_correction", "corrected"}}`.
[[nodiscard]] nlohmann::json period_json(const PeriodReport& report, const DecisionConfig& config);

/// `{"readings", "stored", "bits": {…}, "decisions": [[morphology, periods], …]}`.
[[nodiscard]] nlohmann::json totals_json(const RunTotals& totals, const DecisionConfig& config);

/// A whole run as `mrs decide --json` writes it: `{"source", "detectors", "epsilon": [per detector], "period",
/// "periods": [period_json …], "totals": totals_json}` (the tool and the Python package both give this).
[[nodiscard]] nlohmann::json run_json(const std::string& source, const std::vector<std::string>& detectors,
                                      const std::vector<PeriodReport>& reports, const DecisionConfig& config);

/// A fixed-width table: one line per period (slots, stored vectors, bits of every method, decision, strengths)
/// and a total line.
[[nodiscard]] std::string periods_table(const std::vector<PeriodReport>& reports, const DecisionConfig& config);
/// periods_table in three parts, for a run printed one period at a time: the header line, one period's line, and
/// the total lines and legend.
[[nodiscard]] std::string periods_table_header();
[[nodiscard]] std::string periods_table_row(const PeriodReport& report, const DecisionConfig& config);
[[nodiscard]] std::string periods_table_footer(const RunTotals& totals, const DecisionConfig& config);

}  // namespace mrs::decision
