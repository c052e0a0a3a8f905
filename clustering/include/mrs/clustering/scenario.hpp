// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The thesis' Roombots scenario (thesis §4.5, Table 4.1, docs/design/clustering.md): a sequence of morphology
/// transitions, each simulated with RUN, VP and the centralised baseline, every protocol carrying its own residual
/// energies from one transition to the next. The transitions (start configuration and per-module action counts) come
/// from a planner outside this layer, so that clustering depends on graph only.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mrs/clustering/run.hpp"
#include "mrs/clustering/simulation.hpp"
#include "mrs/graph/design.hpp"

namespace mrs::clustering {

/// One transition of a scenario.
struct ScenarioTransition {
  std::string from;                    ///< morphology before
  std::string to;                      ///< morphology after
  graph::Design start;                 ///< the configuration before; module i is the same module throughout
  std::vector<std::uint32_t> actions;  ///< A_i of the plan of this transition
};

/// The parameters of a scenario run.
struct ScenarioParams {
  RunParams run;               ///< n, N, T, I and the energy model (with its packet accounting and medium)
  double module_energy = 0.0;  ///< E_Mi: every module's energy before the first transition (finite, >= 0)
  Commands commands = Commands::per_module;  ///< how moves reach the modules, for all three protocols
};

/// One transition as simulated by the three protocols.
struct ScenarioRow {
  std::size_t index = 0;  ///< 1-based, as the thesis numbers its transitions
  std::string from;
  std::string to;
  std::size_t cliques = 0;
  bool fallback = false;
  TransitionReport run;
  TransitionReport vp;
  TransitionReport centralised;
};

/// A whole scenario.
struct ScenarioResult {
  std::size_t modules = 0;
  ScenarioParams params;
  std::vector<ScenarioRow> rows;
};

/// Simulates every transition in order. RUN sees, before transition t, the residual energies RUN left after
/// t-1 and, as Ep_i, the packet energy each module spent in t-1 (0 before the first). VP and the centralised
/// baseline carry their own residual energies. Throws mrs::InputError for bad parameters or transitions whose
/// module count differs from the first. O(transitions · simulation).
[[nodiscard]] ScenarioResult run_scenario(std::span<const ScenarioTransition> transitions,
                                          const ScenarioParams& params);

/// The energy budget of Table 4.1 for μ modules.
struct RoombotsBudget {
  double total_energy = 0.0;      ///< E
  double module_energy = 0.0;     ///< E_Mi = E / μ
  double energy_threshold = 0.0;  ///< I = E_Mi / 2
  bool from_table = false;        ///< μ is one of 30, 50, 100 (otherwise E_Mi is interpolated, see .cpp)
};
/// E = 600 / 1200 / 2800 for μ = 30 / 50 / 100. Other μ: E_Mi is interpolated linearly between the table's
/// values (20, 24, 28 units) and held constant outside [30, 100]. Precondition μ >= 1.
[[nodiscard]] RoombotsBudget roombots_budget(std::size_t modules);

/// The transition sequence of thesis §4.5: chair→table→chair→cane→chair→table→cane→table.
inline constexpr std::array<std::string_view, 8> kRoombotsSequence{"chair", "table", "chair", "cane",
                                                                   "chair", "table", "cane",  "table"};
/// Table 4.1's grids.
inline constexpr std::array<std::size_t, 3> kRoombotsModules{30, 50, 100};
inline constexpr std::array<int, 3> kRoombotsNeighbourThresholds{3, 5, 7};
inline constexpr std::array<long long, 3> kRoombotsActionThresholds{6, 9, 12};
inline constexpr int kRoombotsHops = 3;

/// What the thesis reports (§4.5), for the comparison table.
struct ThesisNumbers {
  double clique_share_low = 0.13;                              ///< cliques are 13 % ...
  double clique_share_high = 0.36;                             ///< ... to 36 % of the modules
  std::array<double, 3> packets_per_module{3.0, 4.5, 5.2};     ///< relayed per module per transition, μ = 30/50/100
  std::array<double, 3> actions_per_transition{75, 155, 327};  ///< μ = 30/50/100
  double fewer_actions_than_vp = 0.33;
  double fewer_actions_than_opf = 0.15;
  /// Fig. 4.3 trends of the cliques: N from 3 to 7, T from 6 to 12, μ from 30 to 100 (relative changes).
  double clique_trend_neighbours = -0.33;
  double clique_trend_actions = 0.83;
  double clique_trend_modules = 2.0;
};
inline constexpr ThesisNumbers kThesisNumbers{};

}  // namespace mrs::clustering
