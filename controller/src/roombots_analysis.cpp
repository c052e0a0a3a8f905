// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/controller/roombots_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mrs::controller {

PacketSummary packet_summary(const clustering::TransitionReport& r) {
  PacketSummary s;
  s.total = r.total_sent;
  for (std::size_t p = 0; p < clustering::kPhaseCount; ++p) {
    if (clustering::is_setup_phase(static_cast<clustering::Phase>(p))) s.setup += r.sent_by_phase[p];
  }
  return s;
}
double sum_of(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }
double per_module(std::uint64_t count, std::size_t modules) {
  return static_cast<double>(count) / static_cast<double>(modules);
}

ProtocolMeans protocol_means(const RoombotsRun& run,
                             const clustering::TransitionReport clustering::ScenarioRow::*member, bool per_action) {
  ProtocolMeans m;
  for (const auto& row : (per_action ? run.per_action : run.main).rows) {
    const auto& r = row.*member;
    const auto s = packet_summary(r);
    m.packets += per_module(s.total, run.modules);
    m.coordination += per_module(s.total - s.setup, run.modules);
    m.actions += static_cast<double>(r.total_actions);
    m.overdraft += r.overdraft;
  }
  const double k = static_cast<double>(run.main.rows.size());
  m.packets /= k;
  m.coordination /= k;
  m.actions /= k;
  return m;
}

ModePackets mode_packets(const clustering::ScenarioResult& result,
                         const clustering::TransitionReport clustering::ScenarioRow::*member, std::size_t modules) {
  ModePackets m;
  if (result.rows.empty()) return m;
  for (const auto& row : result.rows) {
    const auto& r = row.*member;
    m.total += per_module(r.total_sent, modules);
    for (std::size_t p = 0; p < clustering::kPhaseCount; ++p) {
      m.by_phase[p] += per_module(r.sent_by_phase[p], modules);
    }
  }
  const double k = static_cast<double>(result.rows.size());
  m.total /= k;
  for (double& v : m.by_phase) v /= k;
  return m;
}

std::optional<double> thesis_packets(std::size_t modules) {
  for (std::size_t j = 0; j < clustering::kRoombotsModules.size(); ++j) {
    if (clustering::kRoombotsModules[j] == modules) return clustering::kThesisNumbers.packets_per_module[j];
  }
  return std::nullopt;
}

CliqueShare clique_share(const clustering::ScenarioResult& result, std::size_t modules) {
  CliqueShare c;
  if (result.rows.empty()) return c;
  c.min = 1.0;
  for (const auto& row : result.rows) {
    const double share = static_cast<double>(row.cliques) / static_cast<double>(modules);
    c.mean += share;
    c.min = std::min(c.min, share);
    c.max = std::max(c.max, share);
  }
  c.mean /= static_cast<double>(result.rows.size());
  return c;
}
std::pair<double, double> grid_share_range(const RoombotsRun& run) {
  double lo = 1.0, hi = 0.0;
  for (const auto& [key, value] : run.mean_cliques) {
    const double share = value / static_cast<double>(run.modules);
    lo = std::min(lo, share);
    hi = std::max(hi, share);
  }
  return {lo, hi};
}
double relative_change(double from, double to) { return from == 0.0 ? std::nan("") : (to - from) / from; }

CliqueTrends clique_trends(const std::vector<RoombotsRun>& runs) {
  CliqueTrends t;
  const RoombotsRun* small = nullptr;
  const RoombotsRun* large = nullptr;
  for (const auto& run : runs) {
    const double base = run.mean_cliques.at({3, 6});
    t.neighbours.emplace_back(run.modules, relative_change(base, run.mean_cliques.at({7, 6})));
    t.actions.emplace_back(run.modules, relative_change(base, run.mean_cliques.at({3, 12})));
    if (run.modules == 30) small = &run;
    if (run.modules == 100) large = &run;
  }
  if (small != nullptr && large != nullptr) {
    const double c30 = small->mean_cliques.at({3, 6}), c100 = large->mean_cliques.at({3, 6});
    t.modules_count = relative_change(c30, c100);
    t.modules_share = relative_change(c30 / 30.0, c100 / 100.0);
  }
  return t;
}

}  // namespace mrs::controller
