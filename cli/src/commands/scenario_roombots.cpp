// SPDX-License-Identifier: BSD-3-Clause
// The Roombots scenario of thesis §4.5 (`mrs scenario roombots [--modules N] [--json]`, and the "clustering" demo
// section): chair→table→chair→cane→chair→table→cane→table for μ = 30, 50, 100 with the energy budget and the N, T
// grids of Table 4.1. The study is controller::run_roombots (each transition planned as a mission's transition,
// then RUN, VP and the centralised baseline simulated by clustering::run_scenario over the N × T grid); this
// file only parses the options, calls it and formats the results.
#if defined(MRS_HAVE_CLUSTERING) && defined(MRS_HAVE_PLANNING) && defined(MRS_HAVE_CONTROLLER)

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "mrs/clustering/scenario.hpp"
#include "mrs/controller/roombots.hpp"
#include "mrs/controller/roombots_analysis.hpp"
#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/core/folder_output.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/configuration.hpp"
#include "mrs/render/chart.hpp"
#include "mrs/render/svg.hpp"
#include "options.hpp"
#include "registry.hpp"
#include "scenario_registry.hpp"

namespace mrs::cli {

namespace {

namespace cl = mrs::clustering;

// The study itself (plans, the N × T sweep, the packet modes) is controller::run_roombots; this file formats it.
using controller::RoombotsRun;
using Mode = controller::PacketMode;
std::string mode_name(const Mode& m) { return controller::to_string(m); }
using controller::clique_share;
using controller::clique_trends;
using controller::grid_share_range;
using controller::mode_packets;
using controller::packet_summary;
using controller::per_module;
using controller::protocol_means;
using controller::relative_change;
using controller::sum_of;
using controller::thesis_packets;

std::string percent(double x) { return std::isnan(x) ? std::string("n/a") : fmt::format("{:+.0f} %", 100.0 * x); }

nlohmann::ordered_json protocol_json(const cl::TransitionReport& r, std::size_t modules) {
  const auto s = packet_summary(r);
  nlohmann::ordered_json phases = nlohmann::ordered_json::object();
  for (std::size_t p = 0; p < cl::kPhaseCount; ++p) {
    if (r.sent_by_phase[p] > 0) phases[std::string(cl::phase_name(static_cast<cl::Phase>(p)))] = r.sent_by_phase[p];
  }
  return {{"packets_sent", r.total_sent},
          {"packets_per_module", per_module(s.total, modules)},
          {"setup_packets", s.setup},
          {"coordination_packets_per_module", per_module(s.total - s.setup, modules)},
          {"packets_by_phase", phases},
          {"actions", r.total_actions},
          {"energy_consumed", r.total_consumed},
          {"residual_energy_after", sum_of(r.energy_after)},
          {"overdraft", r.overdraft},
          {"depleted_modules", r.depleted_modules}};
}

// Actions per module per transition (thesis §4.4: 75 / 155 / 327 actions per transition at μ = 30 / 50 / 100,
// 2.5 / 3.1 / 3.3 per module) beside planning's lower bound, and the thesis' qualitative claim that transition 3
// needs the most actions and transition 2 the fewest, checked on our plans.
struct ActionsSummary {
  double per_module = 0.0;        ///< mean over the transitions of moves / μ
  double bound_per_module = 0.0;  ///< the same for planning's lower bound
  std::optional<double> thesis;   ///< the thesis' figure at this μ, when it has one
  std::size_t most = 0;           ///< 0-based transition with the most actions
  std::size_t fewest = 0;         ///< and with the fewest
  [[nodiscard]] bool thesis_claim_holds() const { return most == 2 && fewest == 1; }
};

ActionsSummary actions_summary(const RoombotsRun& run) {
  ActionsSummary a;
  double moves = 0, bound = 0;
  for (std::size_t t = 0; t < run.plans.size(); ++t) {
    moves += static_cast<double>(run.plans[t].moves);
    bound += static_cast<double>(run.plans[t].lower_bound);
    if (run.plans[t].moves > run.plans[a.most].moves) a.most = t;
    if (run.plans[t].moves < run.plans[a.fewest].moves) a.fewest = t;
  }
  const double k = static_cast<double>(std::max<std::size_t>(run.plans.size(), 1)) * static_cast<double>(run.modules);
  a.per_module = moves / k;
  a.bound_per_module = bound / k;
  for (std::size_t j = 0; j < cl::kRoombotsModules.size(); ++j) {
    if (cl::kRoombotsModules[j] == run.modules) {
      a.thesis = cl::kThesisNumbers.actions_per_transition[j] / static_cast<double>(run.modules);
    }
  }
  return a;
}

std::string transition_name(std::size_t t) {
  return fmt::format("{} ({}→{})", t + 1, cl::kRoombotsSequence[t], cl::kRoombotsSequence[t + 1]);
}

nlohmann::ordered_json run_json(const RoombotsRun& run) {
  nlohmann::ordered_json out;
  out["modules"] = run.modules;
  out["budget"] = {{"E", run.budget.total_energy},
                   {"E_Mi", run.budget.module_energy},
                   {"I", run.budget.energy_threshold},
                   {"from_table_4_1", run.budget.from_table}};
  out["params"] = {{"n", cl::kRoombotsHops},
                   {"N", 3},
                   {"T", 6},
                   {"packet_cost", 0.2},
                   {"receive_cost", 0.0},
                   {"action_cost", 0.8},
                   {"accounting", cl::accounting_name(run.mode.accounting)},
                   {"medium", cl::medium_name(run.mode.medium)}};
  auto rows = nlohmann::ordered_json::array();
  for (std::size_t t = 0; t < run.main.rows.size(); ++t) {
    const auto& row = run.main.rows[t];
    const auto& p = run.plans[t];
    rows.push_back({{"transition", row.index},
                    {"from", row.from},
                    {"to", row.to},
                    {"actions_source", p.planned ? "planning::plan (verified)" : "stand-in (not a plan)"},
                    {"planner", p.planner},
                    {"moves", p.moves},
                    {"lower_bound", p.lower_bound},
                    {"cliques", row.cliques},
                    {"clique_share", static_cast<double>(row.cliques) / static_cast<double>(run.modules)},
                    {"fallback", row.fallback},
                    {"RUN", protocol_json(row.run, run.modules)},
                    {"VP", protocol_json(row.vp, run.modules)},
                    {"centralised", protocol_json(row.centralised, run.modules)}});
  }
  out["transitions"] = rows;
  {
    const ActionsSummary a = actions_summary(run);
    out["actions_per_module_per_transition"] = {
        {"ours", a.per_module},
        {"lower_bound", a.bound_per_module},
        {"thesis", a.thesis ? nlohmann::ordered_json(*a.thesis) : nlohmann::ordered_json(nullptr)},
        {"most_actions_on", a.most + 1},
        {"fewest_actions_on", a.fewest + 1},
        {"thesis_claim", "most actions on transition 3, fewest on transition 2"},
        {"thesis_claim_holds", a.thesis_claim_holds()}};
  }
  auto grid = nlohmann::ordered_json::array();
  for (const auto& [key, value] : run.mean_cliques)
    grid.push_back({{"N", key.first}, {"T", key.second}, {"mean_cliques", value}});
  out["clique_grid"] = grid;
  {
    const auto share = clique_share(run.main, run.modules);
    const auto [lo, hi] = grid_share_range(run);
    out["clique_share"] = {{"statistic", "mean over the transitions of cliques / modules (thesis Fig. 4.3)"},
                           {"mean", share.mean},
                           {"min_transition", share.min},
                           {"max_transition", share.max},
                           {"grid_mean_low", lo},
                           {"grid_mean_high", hi},
                           {"thesis_low", cl::kThesisNumbers.clique_share_low},
                           {"thesis_high", cl::kThesisNumbers.clique_share_high}};
  }
  auto modes = nlohmann::ordered_json::array();
  using Member = const cl::TransitionReport cl::ScenarioRow::*;
  const std::array<std::pair<const char*, Member>, 3> protocols{
      {{"RUN", &cl::ScenarioRow::run}, {"VP", &cl::ScenarioRow::vp}, {"centralised", &cl::ScenarioRow::centralised}}};
  for (const auto& m : run.modes) {
    nlohmann::ordered_json entry;
    entry["accounting"] = cl::accounting_name(m.mode.accounting);
    entry["medium"] = cl::medium_name(m.mode.medium);
    const auto thesis = thesis_packets(run.modules);
    entry["thesis_packets_per_module"] = thesis ? nlohmann::ordered_json(*thesis) : nlohmann::ordered_json(nullptr);
    entry["mean_clique_share"] = clique_share(m.result, run.modules).mean;
    for (const auto& [name, member] : protocols) {
      const auto pk = mode_packets(m.result, member, run.modules);
      nlohmann::ordered_json phases = nlohmann::ordered_json::object();
      for (std::size_t p = 0; p < cl::kPhaseCount; ++p) {
        if (pk.by_phase[p] > 0) phases[std::string(cl::phase_name(static_cast<cl::Phase>(p)))] = pk.by_phase[p];
      }
      double residual = 0.0;
      if (!m.result.rows.empty()) residual = sum_of((m.result.rows.back().*member).energy_after);
      entry[name] = {{"packets_per_module", pk.total},
                     {"packets_per_module_by_phase", phases},
                     {"residual_energy_after_last", residual}};
    }
    modes.push_back(entry);
  }
  out["packets_per_module_per_transition"] = modes;
  out["seconds"] = run.seconds;
  return out;
}

void print_text(const RoombotsRun& run) {
  fmt::print("Roombots, μ = {}: E = {}, E_Mi = {}, I = {}{}; n = 3, N = 3, T = 6\n", run.modules,
             run.budget.total_energy, run.budget.module_energy, run.budget.energy_threshold,
             run.budget.from_table ? "" : " (E_Mi interpolated: μ is not in Table 4.1)");
  fmt::print("  {:<3} {:<14} {:>7} {:>8} {:>14} {:>8} {:>12} {:>7}  {:>20}\n", "#", "transition", "actions", "cliques",
             "RUN pkt/mod", "(coord)", "VP pkt/mod", "central", "residual RUN/VP/c");
  for (std::size_t t = 0; t < run.main.rows.size(); ++t) {
    const auto& row = run.main.rows[t];
    const auto r = packet_summary(row.run);
    fmt::print("  {:<3} {:<14} {:>7} {:>8} {:>14.2f} {:>8.2f} {:>12.2f} {:>7.2f}  {:>6.0f}/{:>6.0f}/{:>6.0f}{}\n",
               row.index, row.from + "→" + row.to, row.run.total_actions,
               fmt::format("{} ({:.0f}%)", row.cliques,
                           100.0 * static_cast<double>(row.cliques) / static_cast<double>(run.modules)),
               per_module(r.total, run.modules), per_module(r.total - r.setup, run.modules),
               per_module(row.vp.total_sent, run.modules), per_module(row.centralised.total_sent, run.modules),
               sum_of(row.run.energy_after), sum_of(row.vp.energy_after), sum_of(row.centralised.energy_after),
               run.plans[t].planned ? "" : "  [stand-in A_i]");
  }
  fmt::print("  mean cliques per transition over (N, T):");
  for (const auto& [key, value] : run.mean_cliques) fmt::print(" ({},{})={:.1f}", key.first, key.second, value);
  fmt::print("\n");
  const auto share = clique_share(run.main, run.modules);
  const auto [lo, hi] = grid_share_range(run);
  fmt::print(
      "  clique share (Fig. 4.3: mean over transitions of cliques/μ): {:.1f} % at N = 3, T = 6; {:.1f}–{:.1f} % "
      "over the N × T grid; thesis 13–36 %. Single transitions (N = 3, T = 6): min {:.1f} %, max {:.1f} %\n",
      100 * share.mean, 100 * lo, 100 * hi, 100 * share.min, 100 * share.max);
  const auto thesis = thesis_packets(run.modules);
  fmt::print("  packets per module per transition, means over the transitions (N = 3, T = 6; thesis RUN: {}):\n",
             thesis ? fmt::format("{}", *thesis) : std::string("– (μ not in Table 4.1)"));
  fmt::print("    {:<22} {:>7} {:>7} {:>8} {:>9}  {}\n", "accounting / medium", "RUN", "VP", "central", "cliques",
             "RUN residual after the last");
  for (const auto& m : run.modes) {
    const auto r = mode_packets(m.result, &cl::ScenarioRow::run, run.modules);
    const auto v = mode_packets(m.result, &cl::ScenarioRow::vp, run.modules);
    const auto c = mode_packets(m.result, &cl::ScenarioRow::centralised, run.modules);
    const double residual = m.result.rows.empty() ? 0.0 : sum_of(m.result.rows.back().run.energy_after);
    fmt::print("    {:<22} {:>7.2f} {:>7.2f} {:>8.2f} {:>8.1f}%  {:.0f}\n", mode_name(m.mode), r.total, v.total,
               c.total, 100 * clique_share(m.result, run.modules).mean, residual);
  }
  using Member = const cl::TransitionReport cl::ScenarioRow::*;
  const std::array<std::pair<const char*, Member>, 3> protocols{
      {{"RUN", &cl::ScenarioRow::run}, {"VP", &cl::ScenarioRow::vp}, {"centralised", &cl::ScenarioRow::centralised}}};
  fmt::print("    per phase (packets per module per transition):\n");
  for (const auto& m : run.modes) {
    for (const auto& [name, member] : protocols) {
      const auto pk = mode_packets(m.result, member, run.modules);
      std::string line;
      for (std::size_t p = 0; p < cl::kPhaseCount; ++p) {
        if (pk.by_phase[p] > 0)
          line += fmt::format(" {} {:.2f};", cl::phase_name(static_cast<cl::Phase>(p)), pk.by_phase[p]);
      }
      fmt::print("      {:<22} {:<12}{}\n", mode_name(m.mode), name, line);
    }
  }
}

void print_trends(const std::vector<RoombotsRun>& runs) {
  const auto t = clique_trends(runs);
  fmt::print("Fig. 4.3 trends (relative change of the mean clique share):\n");
  fmt::print("  N 3 → 7 (T = 6):  ");
  for (const auto& [mu, x] : t.neighbours) fmt::print(" μ = {}: {};", mu, percent(x));
  fmt::print("  thesis {}\n", percent(cl::kThesisNumbers.clique_trend_neighbours));
  fmt::print("  T 6 → 12 (N = 3): ");
  for (const auto& [mu, x] : t.actions) fmt::print(" μ = {}: {};", mu, percent(x));
  fmt::print("  thesis {}\n", percent(cl::kThesisNumbers.clique_trend_actions));
  if (t.modules_share) {
    fmt::print("  μ 30 → 100 (N = 3, T = 6): share {}, clique count {}; thesis {}\n", percent(*t.modules_share),
               percent(*t.modules_count), percent(cl::kThesisNumbers.clique_trend_modules));
  } else {
    fmt::print("  μ 30 → 100: needs both μ = 30 and μ = 100 (run without --modules)\n");
  }
}

std::string markdown(const std::vector<RoombotsRun>& runs) {
  std::string md = "## Clustering and communication: RUN on the Roombots scenario (thesis ch. 4)\n\n";
  md +=
      "Transitions chair→table→chair→cane→chair→table→cane→table, n = 3, energy budget of Table 4.1 "
      "(E_Mi = E/μ, I = E_Mi/2), 0.2 per packet sent (receiving not charged), 0.8 per action. Packets, actions and "
      "residual energy at N = 3, T = 6 (as in Fig. 4.4–4.6). A_i comes from the verified plan of each transition "
      "(`planning::plan`, goal translated onto the start); the same plan serves all three protocols.\n\n";
  bool any_stand_in = false;
  for (const auto& run : runs) {
    for (const auto& p : run.plans) any_stand_in = any_stand_in || !p.planned;
  }
  if (any_stand_in) {
    md +=
        "**Some transitions could not be planned; their A_i is a stand-in** (each module's move distance to its "
        "min-cost-assigned goal cell, a lower bound, not a plan). They are marked in the tables.\n\n";
  }
  md +=
      "| μ | cliques (% of modules, min–max over transitions) | thesis | RUN packets / module / transition (all; "
      "coordination only) | VP | centralised | thesis (RUN) | actions / transition | thesis (RUN) |\n";
  md += "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto& run = runs[k];
    double lo = 1.0, hi = 0.0;
    for (const auto& row : run.main.rows) {
      const double share = static_cast<double>(row.cliques) / static_cast<double>(run.modules);
      lo = std::min(lo, share);
      hi = std::max(hi, share);
    }
    const auto r = protocol_means(run, &cl::ScenarioRow::run);
    const auto v = protocol_means(run, &cl::ScenarioRow::vp);
    const auto c = protocol_means(run, &cl::ScenarioRow::centralised);
    std::string thesis_packets = "–", thesis_actions = "–";
    for (std::size_t j = 0; j < cl::kRoombotsModules.size(); ++j) {
      if (cl::kRoombotsModules[j] == run.modules) {
        thesis_packets = fmt::format("{}", cl::kThesisNumbers.packets_per_module[j]);
        thesis_actions = fmt::format("{}", cl::kThesisNumbers.actions_per_transition[j]);
      }
    }
    md += fmt::format(
        "| {} | {:.0f}–{:.0f} % | 13–36 % | {:.1f}; {:.1f} | {:.1f}; {:.1f} | {:.1f} | {} | {:.0f} | {} |\n",
        run.modules, 100 * lo, 100 * hi, r.packets, r.coordination, v.packets, v.coordination, c.packets,
        thesis_packets, r.actions, thesis_actions);
  }
  md +=
      "\nActions per module per transition (mean over the transitions), beside planning's lower bound and the "
      "thesis' figure; and the thesis' claim that transition 3 needs the most actions and transition 2 the "
      "fewest, checked on our plans:\n\n| μ | ours | lower bound | thesis | most actions on | fewest on | thesis' "
      "claim (most on 3, fewest on 2) |\n|---|---|---|---|---|---|---|\n";
  for (const auto& run : runs) {
    const ActionsSummary a = actions_summary(run);
    md += fmt::format("| {} | {:.1f} | {:.1f} | {} | {} | {} | {} |\n", run.modules, a.per_module, a.bound_per_module,
                      a.thesis ? fmt::format("{:.1f}", *a.thesis) : std::string("–"), transition_name(a.most),
                      transition_name(a.fewest),
                      a.thesis_claim_holds() ? "holds"
                                             : "does not hold: our plans follow the catalogue shapes' distances (the "
                                               "long cane costs most), and the thesis' shapes are not published");
  }
  md +=
      "\nPackets per module per transition under each packet accounting and medium (docs/design/clustering.md; "
      "N = 3, T = 6, each "
      "mode with its own energy trajectory), beside the thesis' RUN figure; the clique share is Fig. 4.3's "
      "statistic (mean over the transitions):\n\n| μ | accounting / medium | RUN | VP | centralised | thesis (RUN) | "
      "mean clique share |\n|---|---|---|---|---|---|---|\n";
  for (const auto& run : runs) {
    const auto thesis = thesis_packets(run.modules);
    for (const auto& m : run.modes) {
      md += fmt::format("| {} | {} | {:.2f} | {:.2f} | {:.2f} | {} | {:.1f} % |\n", run.modules, mode_name(m.mode),
                        mode_packets(m.result, &cl::ScenarioRow::run, run.modules).total,
                        mode_packets(m.result, &cl::ScenarioRow::vp, run.modules).total,
                        mode_packets(m.result, &cl::ScenarioRow::centralised, run.modules).total,
                        thesis ? fmt::format("{}", *thesis) : std::string("–"),
                        100 * clique_share(m.result, run.modules).mean);
    }
  }
  md +=
      "\nActions are identical for RUN, VP and centralised (thesis: RUN 33 % fewer than VP, 15 % fewer than OPF).\n\n";
  md +=
      "With one command and one ack per action (a coordinator sequencing every move) instead of one move list per "
      "module, packets per module per transition become:\n\n| μ | RUN (all; coordination) | VP | centralised |\n"
      "|---|---|---|---|\n";
  for (const auto& run : runs) {
    const auto r = protocol_means(run, &cl::ScenarioRow::run, true);
    const auto v = protocol_means(run, &cl::ScenarioRow::vp, true);
    const auto c = protocol_means(run, &cl::ScenarioRow::centralised, true);
    md += fmt::format("| {} | {:.1f}; {:.1f} | {:.1f} | {:.1f} |\n", run.modules, r.packets, r.coordination, v.packets,
                      c.packets);
  }
  md += "\n";
  for (const auto& run : runs) {
    md += fmt::format("### μ = {} (E = {}, E_Mi = {}, I = {})\n\n", run.modules, run.budget.total_energy,
                      run.budget.module_energy, run.budget.energy_threshold);
    md +=
        "| # | transition | A (plan) | lower bound | cliques | RUN pkt/module (setup + coordination) | VP | "
        "centralised | "
        "residual RUN / VP / centralised |\n|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t t = 0; t < run.main.rows.size(); ++t) {
      const auto& row = run.main.rows[t];
      const auto s = packet_summary(row.run);
      md += fmt::format(
          "| {} | {}→{} | {}{} | {} | {}{} | {:.1f} ({:.1f} + {:.1f}) | {:.1f} | {:.1f} | {:.0f} / {:.0f} / {:.0f} |\n",
          row.index, row.from, row.to, row.run.total_actions, run.plans[t].planned ? "" : " (stand-in)",
          run.plans[t].lower_bound, row.cliques, row.fallback ? " (fallback)" : "", per_module(s.total, run.modules),
          per_module(s.setup, run.modules), per_module(s.total - s.setup, run.modules),
          per_module(row.vp.total_sent, run.modules), per_module(row.centralised.total_sent, run.modules),
          sum_of(row.run.energy_after), sum_of(row.vp.energy_after), sum_of(row.centralised.energy_after));
    }
    md += "\nMean cliques per transition: ";
    for (const auto& [key, value] : run.mean_cliques)
      md += fmt::format("N={}, T={}: {:.1f}; ", key.first, key.second, value);
    md += "\n\n";
  }
  return md;
}

std::vector<std::string> write_figures(const std::vector<RoombotsRun>& runs, const std::filesystem::path& dir) {
  std::vector<std::string> written;
  const auto write = [&](const std::string& name, const std::string& svg) {
    const auto path = (dir / name).string();
    write_file_atomically(path, svg);
    written.push_back(path);
  };
  std::vector<std::string> transitions;
  if (!runs.empty()) {
    for (const auto& row : runs.front().main.rows) transitions.push_back(fmt::format("{}", row.index));
  }
  // Short category labels (the full names overlap); the axis label spells the sequence out.
  const std::string transition_axis =
      "transition (1 chair→table, 2 →chair, 3 →cane, 4 →chair, 5 →table, 6 →cane, 7 →table)";
  // Fig. 4.3 (a): cliques per transition; (b) against μ; (c) against N; (d) against T.
  {
    render::BarChart chart;
    chart.title = "Cliques per transition (N = 3, T = 6)";
    chart.x_label = transition_axis;
    chart.y_label = "cliques";
    chart.categories = transitions;
    for (const auto& run : runs) {
      render::BarSeries s{fmt::format("μ = {}", run.modules), {}};
      for (const auto& row : run.main.rows) s.values.push_back(static_cast<double>(row.cliques));
      chart.series.push_back(s);
    }
    write("roombots_cliques_per_transition.svg", render::bar_chart_svg(chart));
  }
  {
    render::LineChart chart;
    chart.title = "Mean cliques per transition against μ";
    chart.x_label = "modules μ";
    chart.y_label = "cliques";
    for (const long long t : cl::kRoombotsActionThresholds) {
      render::LineSeries s{fmt::format("N = 3, T = {}", t), {}};
      for (const auto& run : runs) s.points.emplace_back(static_cast<double>(run.modules), run.mean_cliques.at({3, t}));
      chart.series.push_back(s);
    }
    write("roombots_cliques_vs_modules.svg", render::line_chart_svg(chart));
  }
  for (const bool vary_n : {true, false}) {
    render::LineChart chart;
    chart.title = vary_n ? "Mean cliques against the neighbour threshold N (T = 6)"
                         : "Mean cliques against the action threshold T (N = 3)";
    chart.x_label = vary_n ? "N" : "T";
    chart.y_label = "cliques";
    for (const auto& run : runs) {
      render::LineSeries s{fmt::format("μ = {}", run.modules), {}};
      if (vary_n) {
        for (const int n : cl::kRoombotsNeighbourThresholds) s.points.emplace_back(n, run.mean_cliques.at({n, 6}));
      } else {
        for (const long long t : cl::kRoombotsActionThresholds) {
          s.points.emplace_back(static_cast<double>(t), run.mean_cliques.at({3, t}));
        }
      }
      chart.series.push_back(s);
    }
    write(vary_n ? "roombots_cliques_vs_N.svg" : "roombots_cliques_vs_T.svg", render::line_chart_svg(chart));
  }
  // The clusters of the first transition of the smallest μ, on the robot itself: one colour per cluster
  // (encoded as a function name so that the picture's legend names the clique).
  if (!runs.empty() && !runs.front().plans.empty()) {
    const auto& run = runs.front();
    const auto& start = run.plans.front().transition;
    cl::RunParams params;
    params.energy_threshold = run.budget.energy_threshold;
    const cl::ModuleState state{std::vector<double>(run.modules, run.budget.module_energy), start.actions, {}};
    const auto result = cl::run(start.start, params, state);
    std::vector<graph::Module> modules(start.start.modules().begin(), start.start.modules().end());
    for (std::size_t i = 0; i < modules.size(); ++i) {
      const auto clique = result.cliques[result.cluster_of[i]];
      modules[i].functions = graph::FunctionSet({"cluster of " + start.start.module(clique).label.to_string()});
    }
    const auto coloured = graph::Design::with_face_links(start.start.name(), std::move(modules));
    render::RenderOptions options;
    options.title = fmt::format("RUN clusters before transition 1 ({}→{}), μ = {}: {} cliques", start.from, start.to,
                                run.modules, result.cliques.size());
    write(fmt::format("roombots_clusters_mu{}.svg", run.modules), render::render_svg(coloured, options));
  }
  // Fig. 4.4–4.6 per μ: packets per module, actions, residual energy, for the three protocols.
  using Member = const cl::TransitionReport cl::ScenarioRow::*;
  const std::vector<std::pair<std::string, Member>> protocols{
      {"RUN", &cl::ScenarioRow::run}, {"VP", &cl::ScenarioRow::vp}, {"centralised", &cl::ScenarioRow::centralised}};
  for (const auto& run : runs) {
    render::BarChart pk, ac;
    pk.title = fmt::format("Packets sent per module per transition, μ = {} (N = 3, T = 6)", run.modules);
    ac.title = fmt::format("Actions per transition, μ = {} (one plan for every protocol)", run.modules);
    pk.x_label = ac.x_label = transition_axis;
    pk.y_label = "packets per module";
    ac.y_label = "actions";
    pk.categories = ac.categories = transitions;
    render::LineChart en;
    en.title = fmt::format("Residual energy of the robot after each transition, μ = {}", run.modules);
    en.x_label = transition_axis;
    en.y_label = "residual energy (units)";
    for (const auto& [name, member] : protocols) {
      render::BarSeries p{name, {}}, a{name, {}};
      render::LineSeries e{name, {{0.0, run.budget.module_energy * static_cast<double>(run.modules)}}};
      for (const auto& row : run.main.rows) {
        const auto& r = row.*member;
        p.values.push_back(per_module(r.total_sent, run.modules));
        a.values.push_back(static_cast<double>(r.total_actions));
        e.points.emplace_back(static_cast<double>(row.index), sum_of(r.energy_after));
      }
      pk.series.push_back(p);
      ac.series.push_back(a);
      en.series.push_back(e);
    }
    write(fmt::format("roombots_packets_mu{}.svg", run.modules), render::bar_chart_svg(pk));
    write(fmt::format("roombots_actions_mu{}.svg", run.modules), render::bar_chart_svg(ac));
    write(fmt::format("roombots_energy_mu{}.svg", run.modules), render::line_chart_svg(en));
  }
  return written;
}

std::vector<RoombotsRun> run_all(const std::vector<std::size_t>& sizes, Mode mode = {}) {
  std::vector<RoombotsRun> runs;
  for (const std::size_t mu : sizes) runs.push_back(controller::run_roombots(mu, mode));
  return runs;
}

nlohmann::ordered_json trends_json(const std::vector<RoombotsRun>& runs) {
  const auto t = clique_trends(runs);
  const auto number = [](double x) {
    return std::isnan(x) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(x);
  };
  auto n = nlohmann::ordered_json::array(), a = nlohmann::ordered_json::array();
  for (const auto& [mu, x] : t.neighbours) n.push_back({{"modules", mu}, {"change", number(x)}});
  for (const auto& [mu, x] : t.actions) a.push_back({{"modules", mu}, {"change", number(x)}});
  nlohmann::ordered_json out;
  out["statistic"] = "relative change of the mean clique share (mean over the transitions)";
  out["N_3_to_7"] = {{"at", "T = 6"}, {"ours", n}, {"thesis", cl::kThesisNumbers.clique_trend_neighbours}};
  out["T_6_to_12"] = {{"at", "N = 3"}, {"ours", a}, {"thesis", cl::kThesisNumbers.clique_trend_actions}};
  out["mu_30_to_100"] = {{"at", "N = 3, T = 6"},
                         {"share", t.modules_share ? number(*t.modules_share) : nlohmann::ordered_json(nullptr)},
                         {"count", t.modules_count ? number(*t.modules_count) : nlohmann::ordered_json(nullptr)},
                         {"thesis", cl::kThesisNumbers.clique_trend_modules}};
  return out;
}

}  // namespace

/// `mrs scenario roombots`: runs μ = `modules` (or 30, 50 and 100), prints text or JSON, and writes the figures
/// and a markdown report into `output` when it is not empty. Returns the exit code.
int run_roombots_scenario(std::optional<std::size_t> modules, bool json, const std::string& output,
                          const std::string& accounting, const std::string& medium) {
  if (modules && *modules < 10) {
    throw InputError("parameters", "--modules",
                     fmt::format("the Roombots morphologies need at least 10 modules, got {}", *modules));
  }
  std::vector<std::size_t> sizes;
  if (modules) {
    sizes.push_back(*modules);
  } else {
    sizes.assign(cl::kRoombotsModules.begin(), cl::kRoombotsModules.end());
  }
  // Everything is checked before any output: the folder is checked (its missing parents made) first, so that a
  // bad -o never comes after a printed report. Its files are written into a temporary folder beside it and put in
  // place whole, roombots.md last (a full disk left the first figures and no roombots.md).
  std::optional<FolderOutput> folder;
  if (!output.empty()) {
    const std::filesystem::path parent = std::filesystem::path(output).parent_path();
    std::error_code error;
    if (!parent.empty() && !std::filesystem::exists(parent, error)) std::filesystem::create_directories(parent, error);
    if (error) throw InputError(output, "", "cannot create the folder's parent: " + error.message());
    folder.emplace(output);
  }
  Mode mode;
  mode.accounting = accounting == "thesis" ? cl::Accounting::thesis : cl::Accounting::protocol;
  mode.medium = medium == "broadcast" ? cl::Medium::broadcast : cl::Medium::links;
  const auto runs = run_all(sizes, mode);
  if (json) {
    nlohmann::ordered_json out;
    out["scenario"] = "roombots";
    out["sequence"] = cl::kRoombotsSequence;
    auto all = nlohmann::ordered_json::array();
    for (const auto& run : runs) all.push_back(run_json(run));
    out["runs"] = all;
    out["clique_trends"] = trends_json(runs);
    std::cout << out.dump(2) << '\n';
  } else {
    for (const auto& run : runs) print_text(run);
    print_trends(runs);
  }
  if (folder) {
    const auto files = write_figures(runs, folder->path().string());
    write_file_atomically((folder->path() / "roombots.md").string(), markdown(runs));
    folder->publish("roombots.md");
    if (!json) fmt::print("wrote {} figures and roombots.md into {}\n", files.size(), output);
  }
  return 0;
}

/// The "clustering" demo section's Roombots part: μ = 30 only when quick.
void run_roombots_demo(DemoContext& context) {
  std::vector<std::size_t> sizes{30};
  if (!context.quick) sizes = {cl::kRoombotsModules.begin(), cl::kRoombotsModules.end()};
  const auto runs = run_all(sizes);
  for (const auto& run : runs) {
    fmt::print("   roombots μ = {}: {} transitions in {:.2f} s\n", run.modules, run.main.rows.size(), run.seconds);
  }
  const auto files = write_figures(runs, context.output_dir);
  fmt::print("   wrote {} figures\n", files.size());
  context.report_markdown += markdown(runs);
}

}  // namespace mrs::cli

namespace {

struct RoombotsOptions {
  std::optional<std::size_t> modules;
  bool json = false;
  std::string output;
  std::string accounting = "protocol";
  std::string medium = "links";
};

const mrs::cli::ScenarioRegistrar kRoombots{
    "roombots", 40, "Roombots (thesis ch. 4): chair→table→chair→cane→chair→table→cane→table; RUN vs VP vs centralised",
    [](CLI::App& mission) {
      auto o = std::make_shared<RoombotsOptions>();
      mission.add_option("--modules", o->modules, "μ, modules per morphology (>= 10; default: 30, 50 and 100)")
          ->check(mrs::cli::integer_in(1, 10'000'000));
      mission.add_flag("--json", o->json, "Machine-readable output");
      mission
          .add_option("--accounting", o->accounting,
                      "packets charged: protocol (every packet of a distributed implementation) or thesis (one "
                      "root flood, joins, attaches, then the traffic); the table shows all four modes")
          ->capture_default_str()
          ->check(CLI::IsMember({"protocol", "thesis"}));
      mission.add_option("--medium", o->medium, "links (a broadcast to k neighbours is k packets) or broadcast (one)")
          ->capture_default_str()
          ->check(CLI::IsMember({"links", "broadcast"}));
      auto* output =
          mission.add_option("-o,--output", o->output, "Also write the figures (SVG) and roombots.md into this folder");
      return mrs::cli::Handler{[o, output] {
        if (output->count() > 0 && o->output.empty())
          throw mrs::InputError("scenario roombots", "-o", "expected an output folder name, found an empty one");
        return mrs::cli::run_roombots_scenario(o->modules, o->json, o->output, o->accounting, o->medium);
      }};
    }};

}  // namespace

#endif
