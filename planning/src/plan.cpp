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
#include "search.hpp"
#if MRS_PLANNING_HAVE_EMBEDDING
#include "mrs/embedding/embed.hpp"
#endif

namespace mrs::planning {
namespace {

using graph::Cell;
using Clock = std::chrono::steady_clock;

bool face_connected(const graph::Configuration& c) {
  return graph::is_connected(graph::Configuration::from_cells("check", c.cells()).design());
}

// Names the moving module of each unlabelled move by replaying the moves on the start.
std::vector<Move> label_moves(const graph::Configuration& start, const std::vector<detail::CellMove>& cell_moves) {
  std::unordered_map<Cell, graph::ModuleId, graph::CellHash> at;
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

}  // namespace

std::vector<proofs::PlanStep> to_steps(const Plan& plan) {
  std::vector<proofs::PlanStep> steps;
  steps.reserve(plan.moves.size());
  for (const Move& m : plan.moves) {
    steps.push_back({m.module, m.from, m.to, m.kind == MoveKind::slide ? proofs::StepKind::slide : proofs::StepKind::convex});
  }
  return steps;
}

std::optional<std::string> verify(const graph::Configuration& start, const graph::Configuration& goal,
                                  const Plan& plan) {
  const proofs::PlanCheckResult r = proofs::check_plan(start, goal, to_steps(plan), plan.actions);
  if (r.ok) return std::nullopt;
  return r.reason;
}

std::optional<std::string> verify_labelled(const graph::Configuration& start, const graph::Configuration& goal,
                                           const Plan& plan) {
  const proofs::PlanCheckResult r =
      proofs::check_plan(start, goal, plan.placement, plan.assignment, to_steps(plan), plan.actions);
  if (r.ok) return std::nullopt;
  return r.reason;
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

namespace {

void refuse_explicit_links(const graph::Configuration& c, const std::string& which) {
  if (c.design().links_are_face_adjacency()) return;
  throw InputError("plan", which,
                   "the " + which + " design states links that are not exactly its face adjacencies; the sliding-cube "
                   "planner keeps every face contact as a link (SPEC §1), so it cannot honour a strict subset of "
                   "them: drop the links (face adjacency) or plan another way");
}

}  // namespace

namespace {

// The deadline of a plan() call that started at t0, if it has a time limit.
std::optional<Clock::time_point> deadline_of(const PlanParams& params, Clock::time_point t0) {
  if (!params.time_limit_seconds) return std::nullopt;
  return t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(*params.time_limit_seconds));
}
// Every phase polls this: placement, assignment, the planners, the checker.
detail::StopFn stop_at(const PlanParams& params, Clock::time_point t0) {
  const std::optional<Clock::time_point> deadline = deadline_of(params, t0);
  if (!deadline) return {};
  return [deadline] { return Clock::now() > *deadline; };
}
// Seconds left before the deadline (at least a millisecond, for planners that take a duration), or `otherwise`.
double seconds_left(const PlanParams& params, Clock::time_point t0, double otherwise) {
  const std::optional<Clock::time_point> deadline = deadline_of(params, t0);
  if (!deadline) return otherwise;
  return std::max(1e-3, std::chrono::duration<double>(*deadline - Clock::now()).count());
}

PlanResult plan_placed(const graph::Configuration& start, const graph::Configuration& goal_as_given,
                       const PlanParams& params, const graph::Placement& placement, Clock::time_point t0);

// A goal as given that the greedy cannot reach from the start (typically shapes that do not touch) is reached
// in legs, each a plan from the previous leg's final configuration, and the concatenated plan is checked as one
// against the goal as given. With t the translation that lays the goal best over the start (overlap), and legs
// of at most half the marching shape's extent per axis (so that consecutive positions overlap):
//  - reshape first: the goal shape is built in place (the goal translated by t), then marched to the goal;
//  - march first, tried when that fails: the start shape is marched by -t (each leg the start's own shape one
//    step further), then reshaped into the goal as given. A thin goal (a one-module-thick snake) barely
//    overlaps itself after half its extent, a compact start does.
// `failed` is the as-given attempt's result (its bound is the true one).
std::optional<PlanResult> march(const graph::Configuration& start, const graph::Configuration& goal,
                                const PlanParams& params, const PlanResult& failed, Clock::time_point t0) {
  if (!failed.lower_bound) return std::nullopt;
  const std::vector<graph::Placement> first = detail::overlap_placements(start, goal, 1);
  if (first.empty()) return std::nullopt;
  const Cell t1 = first.front().translation;
  const auto legs_over = [&](const graph::Configuration& shape, Cell shift) {
    Cell low = shape.cells().front();
    Cell high = low;
    for (const Cell c : shape.cells()) {
      low = {std::min(low.x, c.x), std::min(low.y, c.y), std::min(low.z, c.z)};
      high = {std::max(high.x, c.x), std::max(high.y, c.y), std::max(high.z, c.z)};
    }
    const auto legs_for = [](int by, int extent) { return (2 * std::abs(by) + extent) / std::max(1, extent); };
    return std::max({1, legs_for(shift.x, high.x - low.x + 1), legs_for(shift.y, high.y - low.y + 1),
                     legs_for(shift.z, high.z - low.z + 1)});
  };
  const auto out_of_time = [&] {
    return params.time_limit_seconds &&
           std::chrono::duration<double>(Clock::now() - t0).count() > *params.time_limit_seconds;
  };
  // A leg: plan from `current` to `target` placed by translation `shift`; the moves are appended.
  struct Legs {
    graph::Configuration current;
    std::vector<Move> moves;
    PlanResult last;
  };
  const auto leg = [&](Legs& run, const graph::Configuration& target, Cell shift) {
    if (out_of_time()) return false;
    run.last = plan_placed(run.current, target, params, graph::Placement{graph::Rotation{}, shift}, t0);
    if (run.last.status != Status::solved) return false;
    run.moves.insert(run.moves.end(), run.last.plan.moves.begin(), run.last.plan.moves.end());
    run.current = run.last.final_configuration;
    return true;
  };
  const auto part = [](Cell v, int i, int legs) {
    const auto f = [&](int x) { return static_cast<int>(std::lround(x * static_cast<double>(i) / legs)); };
    return Cell{f(v.x), f(v.y), f(v.z)};
  };
  std::optional<Legs> done;
  std::string how;
  {
    // Reshape first: legs to the goal translated by t1 (i = legs: in place) down to t1 * 0 (as given).
    const int legs = legs_over(goal, t1);
    Legs run{start, {}, {}};
    bool ok = true;
    for (int i = legs; i >= 0 && ok; --i) ok = leg(run, goal, part(t1, i, legs));
    if (ok) {
      done = std::move(run);
      how = "reshaped in place, then marched in " + std::to_string(legs) + " legs";
    }
  }
  if (!done) {
    // March first: the start's own shape to the start translated by -t (legs from where it is), then into the
    // goal; when that reshape dead-ends, on to the next best-overlap translation (at most 10; a labelled reshape
    // can dead-end at one translation and not at its neighbour).
    Legs run{start, {}, {}};
    Cell at{0, 0, 0};
    int legs_total = 0;
    for (const graph::Placement& candidate : detail::overlap_placements(start, goal, 10)) {
      const Cell to{-candidate.translation.x, -candidate.translation.y, -candidate.translation.z};
      const Cell shift = to - at;
      const int legs = shift == Cell{0, 0, 0} ? 0 : legs_over(start, shift);
      bool ok = true;
      for (int i = 1; i <= legs && ok; ++i) ok = leg(run, start, at + part(shift, i, legs));
      if (!ok) break;
      at = to;
      legs_total += legs;
      if (leg(run, goal, Cell{0, 0, 0})) {
        done = std::move(run);
        how = "marched in " + std::to_string(legs_total) + " legs, then reshaped";
        break;
      }
    }
  }
  if (!done) return std::nullopt;
  PlanResult result = done->last;
  Plan& p = result.plan;
  p.moves = std::move(done->moves);
  p.actions.assign(start.module_count(), 0);
  for (const Move& m : p.moves) ++p.actions[m.module.index()];
  p.lower_bound = *failed.lower_bound;
  p.placement = graph::Placement{};
  p.verified = false;
  result.lower_bound = failed.lower_bound;
  result.assigned_cell = failed.assigned_cell;
  if (const std::optional<std::string> problem = verify_labelled(start, goal, p)) {
    result = failed;
    result.note += "; marching the shape to the goal failed the check: " + *problem;
    return result;
  }
  p.verified = true;
  result.note = "the goal as given was out of reach (" + failed.note + "): " + how;
  result.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace

PlanResult plan(const graph::Configuration& start, const graph::Configuration& goal_as_given, const PlanParams& given) {
  const auto t0 = Clock::now();
  // OMPL's planners run until their limit: without one, the whole call (placement retries included) gets OMPL's
  // 10 s, not 10 s per retry.
  PlanParams params = given;
  if (params.planner == Planner::ompl && !params.time_limit_seconds) params.time_limit_seconds = 10.0;
  if (start.module_count() != goal_as_given.module_count()) {
    throw InputError("plan", "", "start has " + std::to_string(start.module_count()) + " modules but goal has " +
                                     std::to_string(goal_as_given.module_count()) + "; a plan needs equal module counts");
  }
  if (start.module_count() == 0) throw InputError("plan", "", "start and goal have no modules");
  if (!face_connected(start)) throw InputError("plan", "start", "the start configuration is not face-connected");
  if (!face_connected(goal_as_given)) throw InputError("plan", "goal", "the goal configuration is not face-connected");
  refuse_explicit_links(start, "start");
  refuse_explicit_links(goal_as_given, "goal");
  if (params.planner == Planner::ompl) {
    const auto& names = ompl_planner_names();
    if (std::find(names.begin(), names.end(), params.ompl_planner) == names.end()) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      throw InputError("plan", "ompl_planner", "unknown OMPL planner '" + params.ompl_planner + "'; expected one of " + list);
    }
  }

  const detail::StopFn stop = stop_at(params, t0);
  const std::optional<graph::Placement> chosen = detail::choose_placement_until(start, goal_as_given, params.placement, stop);
  if (!chosen) {
    PlanResult stopped;
    stopped.note = "time limit reached while choosing the goal's placement";
    stopped.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return stopped;
  }
  const graph::Placement placement = *chosen;
  PlanResult result = plan_placed(start, goal_as_given, params, placement, t0);
  if (result.status != Status::failed) return result;
  // Out of time: no retries (their overlap votes alone take O(n² log n), over a second at 4000 modules).
  if (stop && stop()) return result;
  if (params.placement == Placement::as_given) {
    if (std::optional<PlanResult> marched = march(start, goal_as_given, params, result, t0)) return *marched;
    return result;
  }
  // A labelled greedy run can dead-end on one placement and not on another equally good one: the next best
  // overlap translations are tried (each plan is still checked against the placement it states). Each greedy run
  // is bounded by its rounds and search expansions (greedy.cpp), so the retries are bounded without a time
  // budget, which would make answers depend on the machine's speed.
  for (const graph::Placement& other : detail::overlap_placements(start, goal_as_given, 10)) {
    if (other == placement) continue;
    if (params.time_limit_seconds &&
        std::chrono::duration<double>(Clock::now() - t0).count() > *params.time_limit_seconds) {
      break;
    }
    PlanResult again = plan_placed(start, goal_as_given, params, other, t0);
    if (again.status == Status::solved) {
      again.note += std::string(again.note.empty() ? "" : "; ") + "placed at another overlap translation (" +
                    result.note + " at the first)";
      return again;
    }
  }
  return result;
}

namespace {

PlanResult plan_placed(const graph::Configuration& start, const graph::Configuration& goal_as_given,
                       const PlanParams& params, const graph::Placement& placement, Clock::time_point t0) {
  PlanResult result;
  const auto finish = [&](Status status) {
    result.status = status;
    result.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  };
  const auto note = [&](const std::string& text) {
    if (text.empty()) return;
    result.note += (result.note.empty() ? "" : "; ") + text;
  };
  const graph::Configuration goal =
      placement == graph::Placement{} ? goal_as_given : apply_placement(goal_as_given, placement);
  result.plan.placement = placement;
  const detail::StopFn stop = stop_at(params, t0);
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
  if (params.assignment == Assignment::embedding) {
#if MRS_PLANNING_HAVE_EMBEDDING
    embedding::EmbedParams ep;
    ep.seed = params.seed;
    ep.time_limit_seconds = seconds_left(params, t0, 10.0);
    const embedding::EmbedResult er = embedding::decide(goal.design(), start.design(), ep);
    if (er.answer == embedding::Answer::yes && er.witness && er.witness->image.size() == goal.module_count()) {
      // Goal module i is played by start module image[i] (an injection between equal counts: a bijection).
      for (std::size_t i = 0; i < er.witness->image.size(); ++i) {
        goal_of[er.witness->image[i].index()] = i;
        result.assigned_cell[er.witness->image[i].index()] = goal.cell(graph::ModuleId{static_cast<std::uint32_t>(i)});
      }
      result.assignment = Assignment::embedding;
      prices = {};  // they price the minimum-cost assignment, not the witness's
      note("assignment: the goal's design embeds in the start's (" + embedding::to_string(er.algorithm) +
           "); modules keep the roles of the witness");
    } else {
      note("assignment: the goal does not embed in the start (answer " + embedding::to_string(er.answer) +
           "), minimum-cost assignment used instead");
    }
#else
    note("assignment: the embedding layer is not built, minimum-cost assignment used instead");
#endif
  }
  const detail::Colours colours = detail::colours_of(goal, goal_of);

  const std::vector<Cell> s = start.cells();
  const std::vector<Cell> g = goal.cells();

  detail::SearchOutcome outcome;
  Planner used = params.planner;
  if (used == Planner::automatic) {
    if (start.module_count() <= params.astar_max_modules) {
      outcome = detail::astar_search(s, g, colours, 1.0, params.astar_node_limit, stop);
      used = Planner::astar;
      if (!outcome.moves) {
        note(outcome.note + ", greedy used instead");
        used = Planner::greedy;
        outcome = detail::greedy_with_restarts(s, g, colours, params.seed, stop, params.priced_rounds ? &prices : nullptr);
      }
    } else {
      used = Planner::greedy;
      outcome = detail::greedy_with_restarts(s, g, colours, params.seed, stop, params.priced_rounds ? &prices : nullptr);
    }
  } else if (used == Planner::astar) {
    outcome = detail::astar_search(s, g, colours, 1.0, params.astar_node_limit, stop);
  } else if (used == Planner::greedy) {
    outcome = detail::greedy_with_restarts(s, g, colours, params.seed, stop, params.priced_rounds ? &prices : nullptr);
  } else {
    std::string name = params.ompl_planner;
    if (name == "auto") name = start.module_count() <= params.astar_max_modules ? "LatticeAStar" : "LatticeGreedy";
    outcome = detail::ompl_search(s, g, colours, name, seconds_left(params, t0, 10.0), params.seed,
                                  params.priced_rounds ? &prices : nullptr);
  }
  result.planner = used;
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
  {
    std::unordered_map<Cell, graph::ModuleId, graph::CellHash> at;
    std::vector<Cell> where = s;
    for (const Move& m : p.moves) where[m.module.index()] = m.to;
    for (std::size_t i = 0; i < where.size(); ++i) at.emplace(where[i], graph::ModuleId{static_cast<std::uint32_t>(i)});
    p.assignment.clear();
    for (std::size_t j = 0; j < g.size(); ++j) {
      const auto it = at.find(g[j]);
      p.assignment.push_back(it == at.end() ? graph::ModuleId{static_cast<std::uint32_t>(start.module_count())}
                                            : it->second);
    }
  }
  std::optional<std::string> problem;
  if (const std::optional<Clock::time_point> deadline = deadline_of(params, t0)) {
    const proofs::PlanCheckResult r =
        proofs::check_plan(start, goal_as_given, p.placement, p.assignment, to_steps(p), p.actions, *deadline);
    if (r.stopped) {
      note("time limit reached while checking the plan of " + std::to_string(p.moves.size()) + " moves");
      result.plan = Plan{};
      result.plan.placement = placement;
      return finish(Status::failed);
    }
    if (!r.ok) problem = r.reason;
  } else {
    problem = verify_labelled(start, goal_as_given, p);
  }
  if (problem) {
    // A planner bug: never hand out an unchecked plan.
    note("internal error: the plan checker rejected the plan: " + *problem);
    result.plan = Plan{};
    result.plan.placement = placement;
    return finish(Status::failed);
  }
  p.verified = true;
  result.final_configuration = final_of(start, p, goal.design().name());
  return finish(Status::solved);
}

}  // namespace

std::string to_string(Planner planner) {
  switch (planner) {
    case Planner::automatic: return "auto";
    case Planner::astar: return "astar";
    case Planner::greedy: return "greedy";
    case Planner::ompl: return "ompl";
  }
  return "auto";
}

std::optional<Planner> planner_from_string(const std::string& name) {
  for (const Planner p : {Planner::automatic, Planner::astar, Planner::greedy, Planner::ompl}) {
    if (to_string(p) == name) return p;
  }
  return std::nullopt;
}

std::string to_string(Assignment assignment) {
  return assignment == Assignment::mincost ? "mincost" : "embedding";
}

std::optional<Assignment> assignment_from_string(const std::string& name) {
  if (name == "mincost") return Assignment::mincost;
  if (name == "embedding") return Assignment::embedding;
  return std::nullopt;
}

std::string to_string(MoveKind kind) { return kind == MoveKind::slide ? "slide" : "convex"; }

std::string to_string(Placement placement) {
  switch (placement) {
    case Placement::as_given: return "as-given";
    case Placement::overlap: return "overlap";
    case Placement::best: return "best";
  }
  return "as-given";
}

std::optional<Placement> placement_from_string(const std::string& name) {
  for (const Placement p : {Placement::as_given, Placement::overlap, Placement::best}) {
    if (to_string(p) == name) return p;
  }
  return std::nullopt;
}

std::string to_string(Status status) {
  switch (status) {
    case Status::solved: return "solved";
    case Status::failed: return "failed";
    case Status::infeasible: return "infeasible";
  }
  return "failed";
}

// ompl_planner_names() lives in ompl_planner.cpp, beside the planners it names.

}  // namespace mrs::planning
