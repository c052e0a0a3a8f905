// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Score tables (thesis Fig. 3.2 and 3.3): per detector a normal open interval ]r_l, r_u[ and two bands of
/// width δ on each side. A reading inside the interval scores 0; outside it scores 1, 2 or 3 by band, on the
/// side (below or above) where it lies. Readings are compared with precomputed band edges, never divided by δ:
/// in binary floating point 24.4 − 21.2 = 3.1999…, so ⌊e/δ⌋ would put a reading of exactly 24.4 one band low.

#include <array>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace mrs::decision {

/// Relative tolerance of every comparison of a reading with a threshold (band edges, ε): a reading within
/// 1e-9 · |threshold| of the threshold counts as equal to it, so that decimal inputs such as 24.4 land where
/// their decimal value says.
inline constexpr double kRelativeTolerance = 1e-9;

/// Where a reading lies relative to the normal interval.
enum class Side : std::int8_t { below = -1, normal = 0, above = 1 };

/// A reading's score with its side: `value` in −3..3, negative below the normal interval, positive above.
/// Decisions use `magnitude()`; the sign is kept for display (Fig. 3.8 shows both sides).
struct Score {
  std::int8_t value = 0;  ///< signed score, −3..3

  /// The criticality 0..3 that the decisions use.
  [[nodiscard]] constexpr int magnitude() const noexcept { return value < 0 ? -value : value; }
  /// Below, inside or above the normal interval.
  [[nodiscard]] constexpr Side side() const noexcept {
    return value < 0 ? Side::below : (value > 0 ? Side::above : Side::normal);
  }
  friend constexpr bool operator==(Score, Score) = default;
};

/// The six band edges of one detector, increasing:
/// [r_l − 2δ, r_l − δ, r_l, r_u, r_u + δ, r_u + 2δ] for a table given by (r_l, r_u, δ), or any six strictly
/// increasing values for an explicit table (Fig. 3.3's salinity row is not evenly spaced).
/// A reading x scores 3 below when x ≤ edges[0], 2 when x ≤ edges[1], 1 when x ≤ edges[2], 0 strictly between
/// edges[2] and edges[3], and 1 / 2 / 3 above when x ≥ edges[3] / edges[4] / edges[5]: a reading on an edge takes
/// the higher score (the normal interval is open, the outer bands closed, as in Fig. 3.3).
using BandEdges = std::array<double, 6>;

/// The band edges of ]r_l, r_u[ with step δ, or a message saying what is wrong (r_l ≥ r_u, δ ≤ 0, non-finite).
[[nodiscard]] std::optional<std::string> check_normal_range(double r_l, double r_u, double delta);
/// Edges computed once: r_l − 2δ, r_l − δ, r_l, r_u, r_u + δ, r_u + 2δ. Precondition: check_normal_range passes.
[[nodiscard]] BandEdges edges_from_normal_range(double r_l, double r_u, double delta);
/// Nothing if `edges` are finite and strictly increasing beyond the tolerance, else a message naming the
/// first offending edge (0-based).
[[nodiscard]] std::optional<std::string> check_band_edges(const BandEdges& edges);

/// A score table: one BandEdges per detector, with the tolerance folded into per-edge thresholds so that
/// scoring is six comparisons and no division.
class ScoreTable {
 public:
  ScoreTable() = default;
  /// Precondition: every entry passes check_band_edges. Complexity O(β).
  explicit ScoreTable(std::vector<BandEdges> edges);

  /// Number of detectors β.
  [[nodiscard]] std::size_t detectors() const noexcept { return edges_.size(); }
  /// The edges of detector k as given.
  [[nodiscard]] const BandEdges& edges(std::size_t k) const { return edges_[k]; }

  /// The edges of detector k with the tolerance applied (lower three raised, upper three lowered by
  /// 1e-9·|edge|): x scores (x >= t[3]) + (x >= t[4]) + (x >= t[5]) − (x <= t[0]) − (x <= t[1]) − (x <= t[2]).
  [[nodiscard]] const BandEdges& thresholds(std::size_t k) const { return thresholds_[k]; }

  /// The score of reading x of detector k. O(1), branch-free.
  [[nodiscard]] Score score(std::size_t k, double x) const noexcept {
    const auto& t = thresholds_[k];
    const int above = int{x >= t[3]} + int{x >= t[4]} + int{x >= t[5]};
    const int below = int{x <= t[0]} + int{x <= t[1]} + int{x <= t[2]};
    return Score{static_cast<std::int8_t>(above - below)};
  }
  /// Scores a whole reading vector. Precondition: reading.size() == out.size() == detectors().
  void score(std::span<const double> reading, std::span<Score> out) const noexcept;

  friend bool operator==(const ScoreTable& a, const ScoreTable& b) { return a.edges_ == b.edges_; }

 private:
  std::vector<BandEdges> edges_;
  // edges_ moved by the tolerance towards the normal interval: lower edges up, upper edges down, so that a
  // reading within 1e-9·|edge| of an edge compares as on it.
  std::vector<BandEdges> thresholds_;
};

/// Fig. 3.3 of the thesis, built in: temperature 16.4 / 18.0 / 19.6 / 21.2 / 22.8 / 24.4,
/// humidity 25.3 / 28.6 / 31.9 / 35.2 / 38.5 / 41.8, salinity 34.1 / 34.3 / 34.5 / 34.6 / 34.8 / 34.9.
[[nodiscard]] ScoreTable fig_3_3_score_table();

}  // namespace mrs::decision
