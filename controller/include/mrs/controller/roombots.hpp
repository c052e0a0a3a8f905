// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The Roombots study of thesis §4.5 (`mrs scenario roombots`, the demo's clustering section): the transitions
/// chair→table→chair→cane→chair→table→cane→table for μ modules, each planned like a mission's transition
/// (plan_transition() of mission.hpp: goal placed to overlap the current configuration, plan() checked by its gate),
/// then RUN, VP and the centralised baseline simulated on those plans by clustering::run_scenario over Table 4.1's N ×
/// T grid and under every packet accounting and medium. The tool only formats the result.

#include <cstddef>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "mrs/clustering/scenario.hpp"
#include "mrs/controller/mission.hpp"
#include "mrs/graph/configuration.hpp"
#include "mrs/planning/plan.hpp"

namespace mrs::controller {

/// A packet accounting and a medium (docs/design/clustering.md).
struct PacketMode {
  clustering::Accounting accounting = clustering::Accounting::protocol;
  clustering::Medium medium = clustering::Medium::links;
};

/// "protocol / links", "thesis / broadcast", ...
[[nodiscard]] std::string to_string(const PacketMode& mode);

/// The four modes: protocol / links, protocol / broadcast, thesis / links, thesis / broadcast.
[[nodiscard]] std::span<const PacketMode> packet_modes();

/// One planned transition of the study and where its action counts came from.
struct PlannedTransition {
  clustering::ScenarioTransition transition;
  bool planned = false;         ///< true: A_i from a verified planning::plan; false: the documented stand-in
  std::string planner;          ///< the planner that produced the plan, or "stand-in"
  std::size_t moves = 0;        ///< sum of A_i
  std::size_t lower_bound = 0;  ///< planning's lower bound on the moves of any plan
  double seconds = 0.0;
  std::string note;
};

/// The main setting (N = 3, T = 6) under one mode: its own energy trajectory, so its own cliques.
struct ModeRun {
  PacketMode mode;
  clustering::ScenarioResult result;
};

/// Everything the study computes for one μ.
struct RoombotsRun {
  PacketMode mode;  ///< the mode of `main`, `per_action` and the clique grid
  std::size_t modules = 0;
  clustering::RoombotsBudget budget;
  std::vector<PlannedTransition> plans;
  clustering::ScenarioResult main;        ///< N = 3, T = 6 (the setting of the thesis' Fig. 4.4–4.6)
  clustering::ScenarioResult per_action;  ///< the same with one command and one ack per action
  /// Mean cliques per transition for every (N, T) of Table 4.1.
  std::map<std::pair<int, long long>, double> mean_cliques;
  /// N = 3, T = 6 under each of packet_modes().
  std::vector<ModeRun> modes;
  double seconds = 0.0;
};

/// Plans the seven transitions of clustering::kRoombotsSequence for `modules` modules, each from where the last
/// one ended. When a transition cannot be planned, A_i falls back to each module's single-module move distance
/// to its min-cost-assigned goal cell (a lower bound, not a plan: `planned` is false and `note` says so) and the
/// modules are put on those cells. Precondition: the catalogue builds the Roombots shapes with `modules`.
[[nodiscard]] std::vector<PlannedTransition> plan_roombots_transitions(std::size_t modules);

/// The whole study for one μ: the plans, then RUN / VP / centralised over Table 4.1's N × T grid in `mode`,
/// N = 3, T = 6 with one command per action, and N = 3, T = 6 under every packet mode. Complexity: seven plans
/// plus (|N| · |T| + 1 + 4) scenario runs of seven transitions each.
[[nodiscard]] RoombotsRun run_roombots(std::size_t modules, PacketMode mode = {});

}  // namespace mrs::controller
