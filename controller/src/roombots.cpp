// SPDX-License-Identifier: BSD-3-Clause
// The Roombots study: the transitions are planned by the same plan_transition() as a mission's, then the
// clustering layer's scenario simulation runs the protocols on them. See roombots.hpp.
#include "mrs/controller/roombots.hpp"

#include <array>
#include <chrono>
#include <utility>

#include "mrs/graph/catalogue.hpp"

namespace mrs::controller {

namespace {

namespace cl = mrs::clustering;

constexpr std::array<PacketMode, 4> kModes{{{cl::Accounting::protocol, cl::Medium::links},
                                            {cl::Accounting::protocol, cl::Medium::broadcast},
                                            {cl::Accounting::thesis, cl::Medium::links},
                                            {cl::Accounting::thesis, cl::Medium::broadcast}}};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// When planning fails on a transition, A_i falls back to each module's single-module move distance to its
// min-cost-assigned goal cell (planning's own lower-bound assignment), and the modules are placed on those cells.
// This is a lower bound, not a plan, and every output says so.
PlannedTransition stand_in(const graph::Configuration& current, const graph::Configuration& goal,
                           graph::Configuration& next, const std::string& why) {
  PlannedTransition p;
  const auto assignment = planning::min_cost_assignment(current, goal);
  std::vector<graph::Module> modules(current.design().modules().begin(), current.design().modules().end());
  p.transition.actions.resize(modules.size());
  for (std::size_t i = 0; i < modules.size(); ++i) {
    const int d = planning::move_distance(*modules[i].cell, assignment.assigned_cell[i]);
    p.transition.actions[i] = static_cast<std::uint32_t>(d);
    p.moves += static_cast<std::size_t>(d);
    modules[i].cell = assignment.assigned_cell[i];
  }
  next = graph::Configuration::from_design(graph::Design::with_face_links(goal.design().name(), std::move(modules)));
  p.planner = "stand-in";
  p.lower_bound = assignment.lower_bound;
  p.note = "planning failed (" + why + "): A_i = move distance to the min-cost-assigned goal cell, not a plan";
  return p;
}

cl::ScenarioParams scenario_params(const RoombotsRun& run, int n_threshold, long long t_threshold, PacketMode mode) {
  cl::ScenarioParams params;
  params.run.hops = cl::kRoombotsHops;
  params.run.neighbour_threshold = n_threshold;
  params.run.action_threshold = t_threshold;
  params.run.energy_threshold = run.budget.energy_threshold;
  params.run.energy.accounting = mode.accounting;
  params.run.energy.medium = mode.medium;
  params.module_energy = run.budget.module_energy;
  return params;
}

}  // namespace

std::string to_string(const PacketMode& mode) {
  return std::string(cl::accounting_name(mode.accounting)) + " / " + std::string(cl::medium_name(mode.medium));
}

std::span<const PacketMode> packet_modes() { return kModes; }

std::vector<PlannedTransition> plan_roombots_transitions(std::size_t modules) {
  std::vector<PlannedTransition> out;
  auto current = graph::Configuration::from_design(graph::make_design(cl::kRoombotsSequence[0], modules));
  for (std::size_t k = 1; k < cl::kRoombotsSequence.size(); ++k) {
    const auto raw = graph::Configuration::from_design(graph::make_design(cl::kRoombotsSequence[k], modules));
    // The robot reshapes in place, as in a mission: the goal translated onto the start (most shared cells).
    const auto start = std::chrono::steady_clock::now();
    const planning::PlanResult r = plan_transition(current, raw, planning::PlanParams{});
    graph::Configuration next;
    PlannedTransition p;
    if (r.status == planning::Status::solved && r.plan.verified) {
      p.planned = true;
      p.planner = planning::to_string(r.planner);
      p.transition.actions.resize(modules);
      for (std::size_t i = 0; i < modules; ++i) p.transition.actions[i] = static_cast<std::uint32_t>(r.plan.actions[i]);
      p.moves = r.plan.moves.size();
      p.lower_bound = r.plan.lower_bound;
      p.note = r.note;
      next = r.final_configuration;
    } else {
      const auto goal = planning::place_goal(current, raw, planning::Placement::overlap);
      p = stand_in(current, goal, next, r.note.empty() ? "no verified plan" : r.note);
    }
    p.seconds = seconds_since(start);
    p.transition.from = std::string(cl::kRoombotsSequence[k - 1]);
    p.transition.to = std::string(cl::kRoombotsSequence[k]);
    p.transition.start = current.design();
    out.push_back(std::move(p));
    current = std::move(next);
  }
  return out;
}

RoombotsRun run_roombots(std::size_t modules, PacketMode mode) {
  const auto start = std::chrono::steady_clock::now();
  RoombotsRun run;
  run.mode = mode;
  run.modules = modules;
  run.budget = cl::roombots_budget(modules);
  run.plans = plan_roombots_transitions(modules);
  std::vector<cl::ScenarioTransition> transitions;
  for (const auto& p : run.plans) transitions.push_back(p.transition);
  for (const int n_threshold : cl::kRoombotsNeighbourThresholds) {
    for (const long long t_threshold : cl::kRoombotsActionThresholds) {
      cl::ScenarioParams params = scenario_params(run, n_threshold, t_threshold, mode);
      auto result = cl::run_scenario(transitions, params);
      double cliques = 0;
      for (const auto& row : result.rows) cliques += static_cast<double>(row.cliques);
      run.mean_cliques[{n_threshold, t_threshold}] = cliques / static_cast<double>(result.rows.size());
      if (n_threshold == 3 && t_threshold == 6) {
        run.main = std::move(result);
        params.commands = cl::Commands::per_action;
        run.per_action = cl::run_scenario(transitions, params);
      }
    }
  }
  for (const PacketMode& m : kModes)
    run.modes.push_back({m, cl::run_scenario(transitions, scenario_params(run, 3, 6, m))});
  run.seconds = seconds_since(start);
  return run;
}

}  // namespace mrs::controller
