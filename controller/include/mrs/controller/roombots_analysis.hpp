// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The statistics of the Roombots study (docs/design/clustering.md, "The thesis' scenario"): packets per module per
/// transition, their means per protocol and per phase, the clique shares of Fig. 4.3 and their trends over N, T
/// and μ. `mrs scenario roombots` and the demo format them; the numbers are computed here.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "mrs/clustering/scenario.hpp"
#include "mrs/controller/roombots.hpp"

namespace mrs::controller {

/// Packets of one transition: in all, and in the set-up phases (clique formation, heads, trees).
struct PacketSummary {
  std::uint64_t total = 0;
  std::uint64_t setup = 0;
};
[[nodiscard]] PacketSummary packet_summary(const clustering::TransitionReport& r);

/// The sum of `v`.
[[nodiscard]] double sum_of(const std::vector<double>& v);
/// count / modules.
[[nodiscard]] double per_module(std::uint64_t count, std::size_t modules);

/// Means over the transitions of one protocol (packets and coordination packets per module, actions), and the
/// summed energy overdraft.
struct ProtocolMeans {
  double packets = 0, coordination = 0, actions = 0, overdraft = 0;
};
/// For one protocol (`member` points at its report in a ScenarioRow) of the main sweep, or of the per-action one.
[[nodiscard]] ProtocolMeans protocol_means(const RoombotsRun& run,
                                           const clustering::TransitionReport clustering::ScenarioRow::*member,
                                           bool per_action = false);

/// Packets per module per transition of one protocol, means over the transitions: in all and per phase.
struct ModePackets {
  double total = 0.0;
  std::array<double, clustering::kPhaseCount> by_phase{};
};
[[nodiscard]] ModePackets mode_packets(const clustering::ScenarioResult& result,
                                       const clustering::TransitionReport clustering::ScenarioRow::*member,
                                       std::size_t modules);

/// The thesis' packets per module per transition for this μ, if μ is one of Table 4.1's.
[[nodiscard]] std::optional<double> thesis_packets(std::size_t modules);

/// Fig. 4.3's statistic: the share of cliques per transition, averaged over the transitions; and, separately, the
/// least and the largest share of any single transition.
struct CliqueShare {
  double mean = 0.0, min = 0.0, max = 0.0;
};
[[nodiscard]] CliqueShare clique_share(const clustering::ScenarioResult& result, std::size_t modules);

/// The range of the mean clique share over the N × T grid of one μ.
[[nodiscard]] std::pair<double, double> grid_share_range(const RoombotsRun& run);

/// (to - from) / from; NaN when from is 0.
[[nodiscard]] double relative_change(double from, double to);

/// Fig. 4.3's trends as relative changes of the mean clique share (the mean over the transitions): N from 3 to 7
/// (T = 6) and T from 6 to 12 (N = 3) per μ; μ from 30 to 100 at N = 3, T = 6, of the share and of the count.
struct CliqueTrends {
  std::vector<std::pair<std::size_t, double>> neighbours, actions;  ///< per μ
  std::optional<double> modules_share, modules_count;               ///< when μ = 30 and μ = 100 were both run
};
[[nodiscard]] CliqueTrends clique_trends(const std::vector<RoombotsRun>& runs);

}  // namespace mrs::controller
