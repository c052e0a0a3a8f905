// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The whole sensing pipeline of thesis chapter 3, per period of τ slots: Algorithm 1 reduces the readings,
/// every reading is scored and gets its event decision (Algorithm 2), the stored vectors with their weights
/// give the memberships and the periodic decision (Algorithm 3), and every storage method's bits are counted.
/// Streaming (SensingPipeline::push, one slot at a time, memory bounded by one period's stored vectors) and
/// batch (run_pipeline over a Readings table) give identical reports.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mrs/decision/baselines.hpp"
#include "mrs/decision/decisions.hpp"
#include "mrs/decision/reduction.hpp"
#include "mrs/decision/score_table.hpp"

namespace mrs::decision {

/// One detector of a decision config.
struct DetectorConfig {
  std::string name;          ///< e.g. "temperature"; also the CSV column it reads
  double epsilon = 0.5;      ///< ε_k of Sim (and of the deadband and PMC-MR baselines), ≥ 0
  double resolution = 0.01;  ///< LEC's quantisation step, > 0
  BandEdges bands{};         ///< its row of the score table
  friend bool operator==(const DetectorConfig&, const DetectorConfig&) = default;
};

/// Everything a decision run needs: detectors (thresholds, score table rows), events, the period length τ.
struct DecisionConfig {
  std::vector<DetectorConfig> detectors;  ///< β ≥ 1, distinct names
  std::vector<Event> events;              ///< γ ≥ 1, each with β scores
  std::size_t period = 100;               ///< τ ≥ 1 slots
  friend bool operator==(const DecisionConfig&, const DecisionConfig&) = default;
};

/// Nothing if the config is usable, else a message naming what is wrong (for configs built in code; files go
/// through read_decision_config, which reports JSON paths).
[[nodiscard]] std::optional<std::string> check_config(const DecisionConfig& config);

/// The score table of a config.
[[nodiscard]] ScoreTable score_table(const DecisionConfig& config);

/// What one period produced.
struct PeriodReport {
  std::size_t index = 0;                   ///< 0-based period number
  std::size_t first_slot = 0;              ///< slot number of its first reading
  std::size_t readings = 0;                ///< slots in the period (τ, or fewer for a final partial period)
  std::size_t stored = 0;                  ///< vectors kept by Algorithm 1
  std::vector<std::size_t> deadband_kept;  ///< values kept by the deadband filter, per detector
  std::vector<std::size_t> pmc_segments;   ///< PMC-MR segments, per detector
  bool baselines = true;                   ///< whether LEC, deadband and PMC-MR ran (else their bits are 0)
  MethodBits bits;                         ///< storage of every method
  std::vector<Memberships> memberships;    ///< per detector, from the stored vectors and their weights
  PeriodicDecision decision;               ///< Algorithm 3: strongest event and every strength
  /// Algorithm 3 lines 2–6 as the thesis writes them: memberships from the score of every raw reading of the
  /// period (not of its stored representative), per detector; equal to `memberships` when ε is small against
  /// the band widths (no reading merged into a representative of another band).
  std::vector<Memberships> raw_memberships;
  PeriodicDecision raw_decision;           ///< Algorithm 3 on raw_memberships
  std::vector<std::uint64_t> event_votes;  ///< Algorithm 2 per slot: how many slots chose each event
  /// Event-driven mode (thesis §3.5.2–3.5.3): Algorithm 2's per-slot decision reconfigures the robot at once and
  /// Algorithm 3 corrects at the period's end. The robot's event carries over from period to period (the first
  /// slot of the run only sets it). Reconfigurations within the period, the event before the correction, and
  /// whether Algorithm 3 (on the stored vectors, `decision`) changed it.
  std::uint64_t event_driven_reconfigurations = 0;
  std::size_t event_driven_before_correction = 0;
  bool event_driven_corrected = false;
  /// Per detector, how many readings got each signed score −3..3 (index score + 3), for Fig. 3.8.
  std::vector<std::array<std::uint64_t, 7>> signed_scores;
};

/// The streaming pipeline. Memory: one period's stored vectors plus O(β + γ + 4^β) fixed state. Room for
/// min(τ, 65,536) stored vectors is allocated once; a longer period grows it with the vectors actually stored
/// (amortised doubling), so memory follows the readings, never τ alone (τ may be 10^9).
class SensingPipeline {
 public:
  /// Precondition: check_config(config) passes. With `baselines` false only the thesis' method runs (reduction,
  /// scores, both decisions): LEC, deadband and PMC-MR are neither run nor reported (their bits stay 0).
  explicit SensingPipeline(DecisionConfig config, bool baselines = true);

  /// Processes the reading vector of the next slot. Returns the period's report when this slot completes it.
  /// Precondition: reading.size() == β, every value finite and lec_fits at its detector's resolution.
  std::optional<PeriodReport> push(std::span<const double> reading);
  /// Processes the reading vectors of the next slots at once (row-major, β values per slot): the same as
  /// pushing them one by one, faster. Returns the reports of the periods they complete. Same preconditions.
  std::vector<PeriodReport> push_rows(std::span<const double> rows);
  /// Reports the partial period in progress, if it has any reading, and starts a new one.
  std::optional<PeriodReport> finish();

  /// The config in use.
  [[nodiscard]] const DecisionConfig& config() const noexcept { return config_; }
  /// Largest number of vectors stored at once so far (never above τ).
  [[nodiscard]] std::size_t peak_stored() const noexcept { return peak_stored_; }
  /// Bytes currently allocated for stored vectors: τ · (β + 1) · 8 when τ ≤ 65,536; for longer periods at most
  /// about twice the most vectors a period stored so far, times (β + 1) · 8.
  [[nodiscard]] std::size_t stored_capacity_bytes() const noexcept { return reducer_.capacity_bytes(); }

 private:
  PeriodReport close_period();
  // Runs `slots` slots that stay within the current period.
  void process(const double* rows, std::size_t slots);

  DecisionConfig config_;
  bool baselines_ = true;
  ScoreTable table_;
  Reducer reducer_;
  std::vector<double> epsilon_;  // widened, for the baselines
  std::vector<double> resolution_;
  std::vector<std::uint8_t> nearest_;  // Algorithm 2's answer for every magnitude code Σ |s_k|·4^k (β ≤ 8)
  std::vector<Score> scratch_;         // scores of one slot, when Algorithm 2 is not tabulated
  std::vector<std::uint16_t> codes_;   // magnitude code of every slot of the block being processed
  std::size_t period_index_ = 0;
  std::size_t slot_ = 0;       // slots seen in total
  std::size_t in_period_ = 0;  // slots of the current period
  std::size_t peak_stored_ = 0;
  std::uint64_t lec_bits_ = 0;
  // Event-driven mode: the robot's current event (none before the first slot) and this period's switches.
  std::optional<std::size_t> current_event_;
  std::uint64_t event_switches_ = 0;
  // Per detector state of the baselines within the current period.
  std::vector<std::int64_t> lec_previous_;
  std::vector<double> deadband_last_;
  std::vector<std::size_t> deadband_kept_;
  std::vector<double> pmc_min_;
  std::vector<double> pmc_max_;
  std::vector<std::size_t> pmc_segments_;
  std::vector<std::uint64_t> event_votes_;
  // Per detector, how many readings reached each of the six thresholds this period (the signed score counts
  // follow from them, since reaching an outer edge implies reaching the inner ones).
  std::vector<std::array<std::uint64_t, 6>> reached_;
};

/// A table of readings: detector names and one row of β values per slot, as read from CSV.
struct Readings {
  std::string source;                  ///< file name for messages ("<generated>" for generated data)
  std::vector<std::string> detectors;  ///< column names, in column order
  std::vector<double> values;          ///< row-major, slots × β
  std::vector<std::size_t> lines;      ///< 1-based source line of every row (empty for generated data)

  /// Number of slots.
  [[nodiscard]] std::size_t slots() const noexcept { return detectors.empty() ? 0 : values.size() / detectors.size(); }
  /// The reading vector of slot t.
  [[nodiscard]] std::span<const double> slot(std::size_t t) const {
    return {values.data() + t * detectors.size(), detectors.size()};
  }
  friend bool operator==(const Readings&, const Readings&) = default;
};

/// Reorders the columns of `readings` into the order of the config's detectors. Throws mrs::InputError
/// (readings.source, line 1) if a detector has no column or a column names no detector.
[[nodiscard]] Readings align_to_config(const Readings& readings, const DecisionConfig& config);

/// Batch run: all periods of `readings` (columns in config order, e.g. after align_to_config), the last one
/// partial if the slots are not a multiple of τ. Every reading is checked first (finite, within LEC's range at
/// its resolution): a bad one throws mrs::InputError naming its line and column, and nothing is reported.
[[nodiscard]] std::vector<PeriodReport> run_pipeline(const Readings& readings, const DecisionConfig& config);

}  // namespace mrs::decision
