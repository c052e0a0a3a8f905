// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// A message-level simulation of one reconfiguration transition for three protocols on one energy model:
/// RUN (thesis §4.4), VP (virtual-pheromone gradient routing, Le, Ngo et al. 2020) and a centralised planner
/// (standing in for OPF). Every packet is one transmission over one existing link; a broadcast to k neighbours
/// is k packets. Each protocol sends exactly the packets listed under its phases below (README.md says why).
///
/// RUN, setup (every transition: the configuration and the energies change):
/// - neighbour_discovery: every module sends a beacon (TTL n-1) to all neighbours; a module 1..n-2 hops from
///   the origin forwards the first copy to all neighbours except the one it came from (|M_i|, Eq. 4.1).
/// - clique_announcement (Algorithm 4): every clique announces itself to all neighbours; every other module,
///   once it knows its nearest clique, forwards that announcement once to all neighbours except its parent.
/// - root_election (inter tree): synchronous rounds; every clique floods (energy, label); a module forwards a
///   candidate (to all neighbours but the sender) only when it beats every candidate it has seen. The root's
///   flood builds the unit-cost Dijkstra tree.
/// - inter_join: every inter-tree member other than the root sends one join to its tree parent.
/// - intra_tree (Algorithm 5): every module sends its final Et once to its in-cluster neighbours except its
///   parent, and every non-clique sends one attach to its parent.
/// RUN, coordination:
/// - report: every non-clique sends one (aggregated) state report to its intra-tree parent.
/// - summary / schedule / done: every non-root inter-tree member sends one summary up, receives one schedule
///   packet from its parent, and sends one done up.
/// - command / ack: for each non-clique module with actions, commands from its clique down the intra tree and
///   acks back up (depth packets each; see Commands for how many).
/// Centralised: the sink knows the configuration and the plan (like OPF, offline); for each module other than
/// the sink with actions, commands unicast along a shortest path and acks back (command / ack).
/// VP: gradient (the sink floods a hop count: each module sends it once to all neighbours but its parent);
/// request (each module with actions, other than the sink, sends one request climbing the gradient); command
/// (along the reverse path of the request); ack (climbing the gradient).
/// Commands::per_module (default) sends one command carrying a module's whole move list and one ack when it is
/// done; Commands::per_action one command and one ack per action.
/// The sink of VP and of the centralised planner is the 1-median of the module graph (least total hop distance,
/// ties to the lower label), the best single place for a central controller.
///
/// The lists above are Accounting::protocol with Medium::links (the defaults; EnergyModel carries both).
/// VP in protocol mode also sends neighbour_discovery: every module one hello to each neighbour (VP's source
/// paper discovers neighbours before the gradient; it needs only one hop).
/// Accounting::thesis (docs/design/clustering.md): RUN sends no neighbour_discovery, clique_announcement or
/// root_election and no Et announcements; instead root_flood (the inter-cluster root floods once: every module sends it
/// once to all neighbours but its parent), then inter_join, the attaches (intra_tree: one per non-clique), then the
/// same coordination. VP sends no neighbour_discovery. The centralised planner has no setup in either mode.
/// Medium::broadcast: every "to all neighbours (but ...)" above, including the Et announcement to in-cluster
/// neighbours, is one transmission when it reaches k >= 1 modules (each still receives one packet); unicasts (joins,
/// attaches, reports, commands, acks, ...) are unchanged. So thesis <= protocol and broadcast <= links packets on the
/// same input (tested).

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mrs/clustering/energy.hpp"
#include "mrs/clustering/run.hpp"
#include "mrs/graph/design.hpp"

namespace mrs::clustering {

/// Which protocol a report describes.
enum class Protocol : std::uint8_t { run, vp, centralised };
/// "RUN", "VP", "centralised".
[[nodiscard]] std::string_view protocol_name(Protocol protocol);

/// The phases of all three protocols (see the file comment for what each sends).
enum class Phase : std::uint8_t {
  neighbour_discovery,
  clique_announcement,
  root_election,
  inter_join,
  intra_tree,
  report,
  summary,
  schedule,
  command,
  ack,
  done,
  gradient,
  request,
  root_flood,  ///< thesis accounting: the one flood from the inter-cluster root
};
inline constexpr std::size_t kPhaseCount = 14;
/// snake_case name of a phase, as in JSON output.
[[nodiscard]] std::string_view phase_name(Phase phase);
/// True for the phases that build structure (RUN's first five, root_flood, VP's gradient) rather than move modules.
[[nodiscard]] bool is_setup_phase(Phase phase);

/// "protocol", "thesis"; "links", "broadcast" (as on the command line and in JSON).
[[nodiscard]] std::string_view accounting_name(Accounting accounting);
[[nodiscard]] std::string_view medium_name(Medium medium);

/// How moves reach the modules; the thesis does not say, so both are offered and reported.
enum class Commands : std::uint8_t {
  per_module,  ///< one command with the module's whole move list, one ack when it has finished
  per_action,  ///< one command and one ack per action: the coordinator sequences every single move
};

/// Everything one protocol did in one transition. Per-module vectors are indexed by ModuleId.
struct TransitionReport {
  Protocol protocol = Protocol::run;
  std::vector<std::uint64_t> sent;                         ///< packets transmitted by each module
  std::vector<std::uint64_t> received;                     ///< packets received by each module
  std::vector<std::uint64_t> actions;                      ///< actions performed by each module (A_i)
  std::array<std::uint64_t, kPhaseCount> sent_by_phase{};  ///< packets per phase (all modules)
  std::vector<double> energy_before;                       ///< Er_i at the start
  /// Energy the counts demand: model.cost(sent_i, received_i, actions_i), one expression per module.
  std::vector<double> consumed;
  /// max(0, before - consumed): residual energy never rises and never goes below zero.
  std::vector<double> energy_after;
  std::uint64_t total_sent = 0;
  std::uint64_t total_received = 0;
  std::uint64_t total_actions = 0;
  double total_consumed = 0.0;  ///< model.cost(total_sent, total_received, total_actions)
  /// Energy demanded beyond what modules had (sum of max(0, consumed - before)); modules with a deficit.
  double overdraft = 0.0;
  std::size_t depleted_modules = 0;
  ModuleId sink;  ///< RUN: the inter-tree root; VP and centralised: the 1-median
};

/// RUN on one transition: run(design, params, state) and then every packet above. `state.residual_energy` is
/// the energy before. Throws what run() throws. The RunResult is returned through `structure` when not null.
/// O(RUN + (n-1)-hop neighbourhoods · degree + root-election packets + n + m); memory O(n + m) (per-origin
/// searches reuse one stamped array, and commands and acks are counted per tree link, not walked per module).
[[nodiscard]] TransitionReport simulate_run(const graph::Design& design, const RunParams& params,
                                            const ModuleState& state, RunResult* structure = nullptr,
                                            Commands commands = Commands::per_module);

/// VP on one transition (uses state.residual_energy and state.actions only; params.energy for costs).
/// Throws what validate() throws. O(the 1-median + n + m).
[[nodiscard]] TransitionReport simulate_vp(const graph::Design& design, const EnergyModel& model,
                                           const ModuleState& state, Commands commands = Commands::per_module);

/// The centralised planner baseline on one transition. Same preconditions and cost as simulate_vp.
[[nodiscard]] TransitionReport simulate_centralised(const graph::Design& design, const EnergyModel& model,
                                                    const ModuleState& state, Commands commands = Commands::per_module);

/// The 1-median of a connected design: the module of least total hop distance to all others, ties to the
/// lower label. Exact. The searches run in increasing order of a lower bound on the total (distances from a few
/// landmark modules; the Manhattan distance of cells when every module has one), each abandoned once it cannot
/// win, and stop when the next bound cannot: about a dozen whole searches on polycubes of 4000 to 64,000 modules.
/// Worst case O(n·(n + m)) time; memory O(n).
[[nodiscard]] ModuleId median_module(const graph::Design& design);

}  // namespace mrs::clustering
