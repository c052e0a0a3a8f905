// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/decision/score_table.hpp"

#include <cmath>
#include <fmt/format.h>

#include "mrs/core/assert.hpp"

namespace mrs::decision {

std::optional<std::string> check_normal_range(double r_l, double r_u, double delta) {
  if (!std::isfinite(r_l) || !std::isfinite(r_u)) return "the normal range bounds must be finite numbers";
  if (!std::isfinite(delta) || delta <= 0) return fmt::format("expected a step delta > 0, found {}", delta);
  if (!(r_l < r_u)) return fmt::format("expected a normal range r_l < r_u, found [{}, {}]", r_l, r_u);
  return check_band_edges(edges_from_normal_range(r_l, r_u, delta));
}

BandEdges edges_from_normal_range(double r_l, double r_u, double delta) {
  return {r_l - 2 * delta, r_l - delta, r_l, r_u, r_u + delta, r_u + 2 * delta};
}

std::optional<std::string> check_band_edges(const BandEdges& edges) {
  for (std::size_t i = 0; i < edges.size(); ++i)
    if (!std::isfinite(edges[i])) return fmt::format("band edge {} is not a finite number", i);
  for (std::size_t i = 1; i < edges.size(); ++i) {
    // Edges closer than the tolerance would make one reading fall on both: they must be clearly apart.
    const double gap = kRelativeTolerance * (std::abs(edges[i]) + std::abs(edges[i - 1]));
    if (!(edges[i] - edges[i - 1] > gap))
      return fmt::format("band edges must increase strictly: edge {} ({}) is not above edge {} ({})", i, edges[i],
                         i - 1, edges[i - 1]);
  }
  return std::nullopt;
}

ScoreTable::ScoreTable(std::vector<BandEdges> edges) : edges_(std::move(edges)) {
  thresholds_.reserve(edges_.size());
  for (const auto& e : edges_) {
    MRS_ASSERT(!check_band_edges(e), "score table edges must be finite and strictly increasing");
    BandEdges t{};
    for (std::size_t i = 0; i < 3; ++i) t[i] = e[i] + kRelativeTolerance * std::abs(e[i]);
    for (std::size_t i = 3; i < 6; ++i) t[i] = e[i] - kRelativeTolerance * std::abs(e[i]);
    thresholds_.push_back(t);
  }
}

void ScoreTable::score(std::span<const double> reading, std::span<Score> out) const noexcept {
  for (std::size_t k = 0; k < reading.size(); ++k) out[k] = score(k, reading[k]);
}

ScoreTable fig_3_3_score_table() {
  return ScoreTable({BandEdges{16.4, 18.0, 19.6, 21.2, 22.8, 24.4}, BandEdges{25.3, 28.6, 31.9, 35.2, 38.5, 41.8},
                     BandEdges{34.1, 34.3, 34.5, 34.6, 34.8, 34.9}});
}

}  // namespace mrs::decision
