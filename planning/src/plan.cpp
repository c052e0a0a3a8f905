// SPDX-License-Identifier: BSD-3-Clause
// plan(): input checks, goal assignment, planner dispatch, and the independent check of every plan.
#include "mrs/planning/plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_map>

#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/proofs/plan_checker.hpp"
#include "mrs/proofs/step_checker.hpp"
#include "complete.hpp"
#include "planner_runs.hpp"
#include "search.hpp"
#include "mrs/proofs/embedding_witness.hpp"

namespace mrs::planning {
namespace detail {

// Names the moving module of each unlabelled move by replaying the moves on the start.
std::vector<Move> label_moves(const graph::Configuration& start, const std::vector<detail::CellMove>& cell_moves) {
  std::unordered_map<graph::Cell, graph::ModuleId, graph::CellHash> at;
  for (const graph::ModuleId id : start.design().ids()) at.emplace(start.cell(id), id);
  std::vector<Move> moves;
  moves.reserve(cell_moves.size());
  for (const detail::CellMove& m : cell_moves) {
    const auto it = at.find(m.from);
    MRS_ASSERT(it != at.end(), "a planner moved a module from an empty cell");
    if (it == at.end()) break;  // without asserts: stop here; plan()'s check rejects the truncated plan
    const graph::ModuleId id = it->second;
    at.erase(it);
    at.emplace(m.to, id);
    moves.push_back({id, m.from, m.to, m.kind});
  }
  return moves;
}

graph::Configuration final_of(const graph::Configuration& start, const Plan& plan, const std::string& name) {
  std::vector<graph::Module> modules(start.design().modules().begin(), start.design().modules().end());
  for (const Move& m : plan.moves) modules[m.module.index()].cell = m.to;
  return graph::Configuration::from_design(graph::Design::with_face_links(name, std::move(modules)));
}

std::vector<graph::ModuleId> realised_assignment(const graph::Configuration& start, const std::vector<Move>& moves,
                                                 const std::vector<graph::Cell>& goal_cells) {
  std::vector<graph::Cell> where = start.cells();
  for (const Move& m : moves) where[m.module.index()] = m.to;
  std::unordered_map<graph::Cell, graph::ModuleId, graph::CellHash> at;
  for (std::size_t i = 0; i < where.size(); ++i) at.emplace(where[i], graph::ModuleId{static_cast<std::uint32_t>(i)});
  std::vector<graph::ModuleId> assignment;
  assignment.reserve(goal_cells.size());
  for (const graph::Cell c : goal_cells) {
    const auto it = at.find(c);
    assignment.push_back(it == at.end() ? graph::ModuleId{static_cast<std::uint32_t>(start.module_count())}
                                        : it->second);
  }
  return assignment;
}

}  // namespace detail
namespace {

using graph::Cell;
using Clock = std::chrono::steady_clock;
using detail::final_of;
using detail::label_moves;

}  // namespace

std::vector<proofs::PlanStep> to_steps(const Plan& plan) {
  std::vector<proofs::PlanStep> steps;
  steps.reserve(plan.moves.size());
  for (const Move& m : plan.moves) {
    steps.push_back(
        {m.module, m.from, m.to, m.kind == MoveKind::slide ? proofs::StepKind::slide : proofs::StepKind::convex});
  }
  return steps;
}

std::optional<std::string> verify(const graph::Configuration& start, const graph::Configuration& goal,
                                  const Plan& plan) {
  const proofs::PlanCheckResult r = proofs::check_plan(start, goal, to_steps(plan), plan.actions);
  if (!r.ok) return r.reason;
  if (plan.steps) {
    const proofs::StepCheckResult s = proofs::check_steps(start, to_steps(plan), *plan.steps);
    if (!s.ok) return "parallel steps: " + s.reason;
  }
  return std::nullopt;
}

std::optional<std::string> verify_labelled(const graph::Configuration& start, const graph::Configuration& goal,
                                           const Plan& plan) {
  const proofs::PlanCheckResult r =
      proofs::check_plan(start, goal, plan.placement, plan.assignment, to_steps(plan), plan.actions);
  if (!r.ok) return r.reason;
  if (plan.steps) {
    const proofs::StepCheckResult s = proofs::check_steps(start, to_steps(plan), *plan.steps);
    if (!s.ok) return "parallel steps: " + s.reason;
  }
  return std::nullopt;
}

std::vector<graph::Configuration> frames(const graph::Configuration& start, const Plan& plan) {
  std::vector<graph::Configuration> out{start};
  std::vector<graph::Module> modules(start.design().modules().begin(), start.design().modules().end());
  for (std::size_t k = 0; k < plan.moves.size(); ++k) {
    const Move& m = plan.moves[k];
    MRS_ASSERT(m.module.index() < modules.size() && modules[m.module.index()].cell == m.from,
               "frames() needs a plan that is valid for the start");
    modules[m.module.index()].cell = m.to;
    out.push_back(graph::Configuration::from_design(
        graph::Design::with_face_links(start.design().name() + "-" + std::to_string(k + 1), modules)));
  }
  return out;
}

namespace detail {

Colours colours_of(const graph::Configuration& goal, const std::vector<std::size_t>& goal_of) {
  Colours colours;
  std::vector<graph::FunctionSet> kinds;
  const auto kind_of = [&](const graph::FunctionSet& f) {
    const auto it = std::find(kinds.begin(), kinds.end(), f);
    if (it != kinds.end()) return static_cast<std::int32_t>(it - kinds.begin());
    kinds.push_back(f);
    return static_cast<std::int32_t>(kinds.size() - 1);
  };
  const auto& gmods = goal.design().modules();
  for (const graph::Module& m : gmods) colours.goal.push_back(kind_of(m.functions));
  for (const std::size_t j : goal_of) colours.start.push_back(colours.goal[j]);
  return colours;
}

Colours colours_of(const graph::Configuration& start, const graph::Configuration& goal) {
  const AssignmentResult a = min_cost_assignment(start, goal);
  if (a.shortage) return {};
  return colours_of(goal, a.goal_of);
}

}  // namespace detail

namespace detail {

StopFn stop_of(const mrs::Deadline& deadline) {
  if (!deadline.bounded()) return {};
  return [deadline] { return deadline.expired(); };
}

bool face_connected(const graph::Configuration& c) {
  return graph::is_connected(graph::Configuration::from_cells("check", c.cells()).design());
}

void record_attempt(std::vector<PlanAttempt>* log, std::string name, const SearchOutcome& outcome,
                    Clock::time_point since) {
  if (!log) return;
  log->push_back({std::move(name), outcome.moves ? Status::solved : Status::failed,
                  outcome.moves ? outcome.moves->size() : 0,
                  std::chrono::duration<double>(Clock::now() - since).count(), outcome.note});
}

namespace {

void append_note(PlanResult& result, const std::string& text) {
  if (text.empty()) return;
  result.note += (result.note.empty() ? "" : "; ") + text;
}

// Assignment::embedding: the witness from above (controller/ asks the embedding layer) becomes the roles when it
// maps every goal module and proofs::check_embedding accepts it (O(n)); otherwise the minimum-cost assignment
// stays, and the note says why. The prices are dropped with it (they price the minimum-cost assignment).
void take_witness_roles(const graph::Configuration& start, const graph::Configuration& goal, const PlanParams& params,
                        PlanResult& result, std::vector<std::size_t>& goal_of, Prices& prices) {
  if (!params.witness) {
    append_note(result, "assignment: no embedding witness given, minimum-cost assignment used instead");
  } else if (params.witness->image.size() != goal.module_count()) {
    append_note(result, "assignment: the embedding witness maps " + std::to_string(params.witness->image.size()) +
                            " of the " + std::to_string(goal.module_count()) +
                            " goal modules, minimum-cost assignment used instead");
  } else if (const proofs::CheckResult ok = proofs::check_embedding(goal.design(), start.design(), *params.witness);
             !ok) {
    append_note(result, "assignment: the embedding witness is rejected (" + ok.reason +
                            "), minimum-cost assignment used instead");
  } else {
    // Goal module i is played by start module image[i] (an injection between equal counts: a bijection).
    const proofs::EmbeddingWitness& w = *params.witness;
    for (std::size_t i = 0; i < w.image.size(); ++i) {
      goal_of[w.image[i].index()] = i;
      result.assigned_cell[w.image[i].index()] = goal.cell(graph::ModuleId{static_cast<std::uint32_t>(i)});
    }
    result.assignment = Assignment::embedding;
    prices = {};
    append_note(result,
                "assignment: the goal's design embeds in the start's (the witness given); modules keep its roles");
  }
}

// The labelled check of a plan, under the deadline when there is one: the checker's reason, "" when it holds, or
// nothing when the deadline passed first.
std::optional<std::string> check_placed(const graph::Configuration& start, const graph::Configuration& goal_as_given,
                                        const Plan& p, const mrs::Deadline& deadline) {
  if (!deadline.bounded()) return verify_labelled(start, goal_as_given, p).value_or("");
  const proofs::PlanCheckResult r =
      proofs::check_plan(start, goal_as_given, p.placement, p.assignment, to_steps(p), p.actions, deadline);
  if (r.stopped) return std::nullopt;
  return r.ok ? std::string() : r.reason;
}

}  // namespace

PlanResult plan_placed(const graph::Configuration& start, const graph::Configuration& goal_as_given,
                       const PlanParams& params, const graph::Pose& placement, Clock::time_point t0,
                       std::vector<PlanAttempt>* log) {
  PlanResult result;
  const auto finish = [&](Status status) {
    result.status = status;
    result.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  };
  const auto note = [&](const std::string& text) { append_note(result, text); };
  const graph::Configuration goal =
      placement == graph::Pose{} ? goal_as_given : apply_placement(goal_as_given, placement);
  result.plan.placement = placement;
  const detail::StopFn stop = stop_of(params.deadline);
  detail::Prices prices;
  const AssignmentResult mincost = detail::min_cost_assignment_until(start, goal, kExactAssignmentLimit, stop, &prices);
  result.assignment = Assignment::mincost;
  if (mincost.stopped) {
    note("time limit reached during the goal assignment (no lower bound computed)");
    return finish(Status::failed);
  }
  if (mincost.shortage) {
    note(*mincost.shortage);
    return finish(Status::infeasible);
  }
  result.lower_bound = mincost.lower_bound;
  result.assigned_cell = mincost.assigned_cell;
  std::vector<std::size_t> goal_of = mincost.goal_of;
  if (params.assignment == Assignment::embedding) take_witness_roles(start, goal, params, result, goal_of, prices);
  const detail::Colours colours = detail::colours_of(goal, goal_of);

  const std::vector<Cell> s = start.cells();
  const std::vector<Cell> g = goal.cells();
  // params.planner through its row of MRS_PLANNING_PLANNERS (planner_runs.hpp); `used` becomes the one that answered.
  PlannerRun run{s, g, colours, params, stop, params.rounds == Rounds::priced ? &prices : nullptr, log, params.planner,
                 {}};
  run.bound = mincost.lower_bound;
  const detail::SearchOutcome outcome = run_planner(run);
  note(run.note);
  const Planner used = run.used;
  // The weighted A* that finishes the greedy's small dead ends is an A*: the answer says so.
  result.planner = outcome.by == "weighted astar" ? Planner::astar : used;
  result.answered_by = outcome.by;
  result.stats.expanded = outcome.expanded;
  if (!outcome.moves) {
    note(outcome.note);
    return finish(Status::failed);
  }
  if (used != Planner::automatic) note(outcome.note);

  Plan& p = result.plan;
  p.moves = label_moves(start, *outcome.moves);
  p.actions.assign(start.module_count(), 0);
  for (const Move& m : p.moves) ++p.actions[m.module.index()];
  p.lower_bound = mincost.lower_bound;
  // The final assignment: who stands on each goal module's placed cell (the planners may swap equally
  // compatible modules; the checker verifies subsumption).
  p.assignment = realised_assignment(start, p.moves, g);
  const std::optional<std::string> problem = check_placed(start, goal_as_given, p, params.deadline);
  if (!problem || !problem->empty()) {
    // Out of time, or a planner bug: never hand out an unchecked plan.
    note(problem ? "internal error: the plan checker rejected the plan: " + *problem
                 : "time limit reached while checking the plan of " + std::to_string(p.moves.size()) + " moves");
    result.plan = Plan{};
    result.plan.placement = placement;
    return finish(Status::failed);
  }
  p.verified = true;
  result.final_configuration = final_of(start, p, goal.design().name());
  return finish(Status::solved);
}

}  // namespace detail

Compaction compact(const graph::Configuration& start, CompactionMethod method) {
  if (!detail::face_connected(start)) throw InputError("compact", "start", "the configuration is not face-connected");
  Compaction out;
  const detail::SearchOutcome o = method == CompactionMethod::gather ? detail::compact_gather(start.cells(), {})
                                                                     : detail::compact_monotone(start.cells(), {});
  MRS_ASSERT(o.moves.has_value(), "the compaction found no moves");
  out.note = o.note;
  out.plan.moves = label_moves(start, *o.moves);
  out.plan.actions.assign(start.module_count(), 0);
  for (const Move& m : out.plan.moves) ++out.plan.actions[m.module.index()];
  out.final_configuration = final_of(start, out.plan, start.design().name() + "-compacted");
  out.plan.verified = !verify(start, out.final_configuration, out.plan);
  MRS_ASSERT(out.plan.verified, "the compaction's plan failed the checker");
  out.monotone = detail::xyz_monotone(out.final_configuration.cells());
  return out;
}

std::string to_string(Planner planner) { return name_of(kPlanners, planner); }

std::optional<Planner> planner_from_string(const std::string& name) { return value_named(kPlanners, name); }

std::string to_string(Assignment assignment) { return name_of(kAssignments, assignment); }

std::optional<Assignment> assignment_from_string(const std::string& name) { return value_named(kAssignments, name); }

std::string to_string(MoveKind kind) { return kind == MoveKind::slide ? "slide" : "convex"; }

std::string to_string(Placement placement) { return name_of(kPlacements, placement); }

std::optional<Placement> placement_from_string(const std::string& name) { return value_named(kPlacements, name); }

std::string to_string(Rounds rounds) { return name_of(kRounds, rounds); }

std::optional<Rounds> rounds_from_string(const std::string& name) { return value_named(kRounds, name); }

std::string to_string(OmplPlanner planner) { return name_of(kOmplPlanners, planner); }

std::optional<OmplPlanner> ompl_planner_from_string(const std::string& name) {
  return value_named(kOmplPlanners, name);
}

std::string to_string(Status status) {
  switch (status) {
    case Status::solved:
      return "solved";
    case Status::failed:
      return "failed";
    case Status::infeasible:
      return "infeasible";
  }
  return "failed";
}

}  // namespace mrs::planning
