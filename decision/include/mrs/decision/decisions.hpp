// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The two decisions of thesis section 3.5: the event-sensing decision of Algorithm 2 (per slot, nearest event
/// in Euclidean distance of scores) and the periodic decision of Algorithm 3 (per period, fuzzy memberships of
/// the scores and the strength G of every event; the strongest wins).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mrs/decision/reduction.hpp"
#include "mrs/decision/score_table.hpp"

namespace mrs::decision {

/// An event E_i: one expected score magnitude (0..3) per detector, tied to the morphology it calls for.
struct Event {
  std::string morphology;            ///< e.g. "boat"
  std::vector<std::uint8_t> scores;  ///< s_ik, one per detector, each 0..3
  friend bool operator==(const Event&, const Event&) = default;
};

/// Nothing if `events` is non-empty and every event has `detectors` scores in 0..3; else what is wrong.
[[nodiscard]] std::optional<std::string> check_events(std::span<const Event> events, std::size_t detectors);

/// Result of Algorithm 2.
struct EventDecision {
  std::size_t event = 0;               ///< index of the nearest event (ties: the lowest index)
  std::uint32_t squared_distance = 0;  ///< Σ_k (|s_k| − s_ik)², an integer, so ties are exact
};

/// Algorithm 2: the event nearest to the score vector in Euclidean distance (Eq. 3.2) of magnitudes;
/// ties go to the lowest index. Precondition: check_events passes for scores.size(). O(γ·β).
[[nodiscard]] EventDecision decide_event(std::span<const Score> scores, std::span<const Event> events);

/// Membership degrees m_kj (Eq. 3.3) of one detector over a period: the share of readings scoring j = 0..3.
using Memberships = std::array<double, 4>;

/// Per detector, counts of readings by score magnitude 0..3 over a period, counting each stored vector with
/// its weight (raw readings, not stored vectors).
using ScoreCounts = std::array<std::uint64_t, 4>;

/// Adds the scores of the stored vectors of `reduction` (each counted `weight` times) to `counts`
/// (one entry per detector). Precondition: table.detectors() == reduction.detectors == counts.size().
void count_scores(const Reducer& reducer, const ScoreTable& table, std::span<ScoreCounts> counts);
/// The same for a batch Reduction.
void count_scores(const Reduction& reduction, const ScoreTable& table, std::span<ScoreCounts> counts);

/// m_kj = counts_kj / Σ_j counts_kj (Eq. 3.3). Precondition: every detector has at least one reading.
[[nodiscard]] std::vector<Memberships> memberships(std::span<const ScoreCounts> counts);

/// Result of Algorithm 3.
struct PeriodicDecision {
  std::size_t event = 0;          ///< index of the strongest event (ties: the lowest index)
  std::vector<double> strengths;  ///< G(E_i) of every event, in event order (Fig. 3.7)
};

/// Strength of one event (Eq. 3.4): G(E_i) = min over detectors k of max over j of m_kj · exp(−(j − s_ik)²).
/// Precondition: event.scores.size() == memberships.size() ≥ 1. O(β).
[[nodiscard]] double strength(std::span<const Memberships> memberships, const Event& event);

/// Algorithm 3: every strength, and the strongest event. The thesis' listing keeps the minimum, a misprint
/// against its own text ("the strongest decision"); this keeps the maximum. O(γ·β).
[[nodiscard]] PeriodicDecision decide_periodic(std::span<const Memberships> memberships, std::span<const Event> events);

}  // namespace mrs::decision
