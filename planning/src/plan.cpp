// plan(): input checks, goal assignment, planner dispatch, and the independent check of every plan.
#include "mrs/planning/plan.hpp"

#include <chrono>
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

std::vector<proofs::PlanStep> to_steps(const Plan& plan) {
  std::vector<proofs::PlanStep> steps;
  steps.reserve(plan.moves.size());
  for (const Move& m : plan.moves) {
    steps.push_back({m.module, m.from, m.to, m.kind == MoveKind::slide ? proofs::StepKind::slide : proofs::StepKind::convex});
  }
  return steps;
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

// The greedy planner's result depends on its move order and tie breaking. Up to kGreedyRestartLimit modules it
// runs kGreedyRestarts times, alternating farthest-first and nearest-first order over seeds seed, seed + 1, ...,
// and keeps the plan with the fewest moves; above, it runs once, nearest first (farthest first helps the
// catalogue's furniture shapes, where long trips cross flat faces, and costs moves on random polycubes). Up to
// kPairTravelLimit modules
// neighbouring modules may travel as pairs. If no run succeeds, the same seeds are tried nearest first with
// random ties (which can avoid a dead end).
constexpr std::size_t kGreedyRestarts = 4;
constexpr std::size_t kGreedyRestartLimit = 200;

detail::SearchOutcome run_greedy(const std::vector<Cell>& s, const std::vector<Cell>& g, std::uint64_t seed,
                                 const detail::StopFn& stop) {
  const std::size_t runs = s.size() <= kGreedyRestartLimit ? kGreedyRestarts : 1;
  detail::GreedyOptions options;
  options.pairs = s.size() <= detail::kPairTravelLimit;
  detail::SearchOutcome best;
  for (std::size_t k = 0; k < runs && !(stop && stop()); ++k) {
    options.farthest_first = runs > 1 && k % 2 == 0;
    detail::SearchOutcome next = detail::greedy_search(s, g, seed + k / 2, stop, options);
    next.expanded += best.expanded;
    if (next.moves && (!best.moves || next.moves->size() < best.moves->size())) {
      best = std::move(next);
    } else {
      best.expanded = next.expanded;
      if (!best.moves) best.note = next.note;
    }
  }
  options.outskirts_first = false;
  options.farthest_first = false;
  for (std::size_t k = 0; k < kGreedyRestarts && !best.moves && !(stop && stop()); ++k) {
    detail::SearchOutcome next = detail::greedy_search(s, g, seed + k, stop, options);
    next.expanded += best.expanded;
    best = std::move(next);
  }
  return best;
}

}  // namespace

std::optional<std::string> verify(const graph::Configuration& start, const graph::Configuration& goal,
                                  const Plan& plan) {
  const proofs::PlanCheckResult r = proofs::check_plan(start, goal, to_steps(plan), plan.actions);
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

PlanResult plan(const graph::Configuration& start, const graph::Configuration& goal, const PlanParams& params) {
  const auto t0 = Clock::now();
  if (start.module_count() != goal.module_count()) {
    throw InputError("plan", "", "start has " + std::to_string(start.module_count()) + " modules but goal has " +
                                     std::to_string(goal.module_count()) + "; a plan needs equal module counts");
  }
  if (start.module_count() == 0) throw InputError("plan", "", "start and goal have no modules");
  if (!face_connected(start)) throw InputError("plan", "start", "the start configuration is not face-connected");
  if (!face_connected(goal)) throw InputError("plan", "goal", "the goal configuration is not face-connected");

  PlanResult result;
  const AssignmentResult mincost = min_cost_assignment(start, goal);
  result.assigned_cell = mincost.assigned_cell;
  result.assignment = Assignment::mincost;
  if (params.assignment == Assignment::embedding) {
#if MRS_PLANNING_HAVE_EMBEDDING
    embedding::EmbedParams ep;
    ep.seed = params.seed;
    ep.time_limit_seconds = params.time_limit_seconds.value_or(10.0);
    const embedding::EmbedResult er = embedding::decide(goal.design(), start.design(), ep);
    if (er.answer == embedding::Answer::yes && er.witness) {
      // Goal module i is played by start module image[i], which is therefore sent to goal module i's cell.
      for (std::size_t i = 0; i < er.witness->image.size(); ++i) {
        result.assigned_cell[er.witness->image[i].index()] = goal.cell(graph::ModuleId{static_cast<std::uint32_t>(i)});
      }
      result.assignment = Assignment::embedding;
      result.note = "assignment: the goal's design embeds in the start's (" + embedding::to_string(er.algorithm) +
                    "); modules keep their roles";
    } else {
      result.note = "assignment: the goal does not embed in the start (answer " + embedding::to_string(er.answer) +
                    "), minimum-cost assignment used instead";
    }
#else
    result.note = "assignment: the embedding layer is not built, minimum-cost assignment used instead";
#endif
  }

  const std::vector<Cell> s = start.cells();
  const std::vector<Cell> g = goal.cells();
  const std::optional<Clock::time_point> deadline =
      params.time_limit_seconds
          ? std::optional{t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(*params.time_limit_seconds))}
          : std::nullopt;
  const detail::StopFn stop = [deadline] { return deadline && Clock::now() > *deadline; };
  const auto note = [&](const std::string& text) {
    if (text.empty()) return;
    result.note += (result.note.empty() ? "" : "; ") + text;
  };

  detail::SearchOutcome outcome;
  Planner used = params.planner;
  if (used == Planner::automatic) {
    if (start.module_count() <= params.astar_max_modules) {
      outcome = detail::astar_search(s, g, 1.0, params.astar_node_limit, stop);
      used = Planner::astar;
      if (!outcome.moves) {
        note(outcome.note + ", greedy used instead");
        used = Planner::greedy;
        outcome = run_greedy(s, g, params.seed, stop);
      }
    } else {
      used = Planner::greedy;
      outcome = run_greedy(s, g, params.seed, stop);
    }
  } else if (used == Planner::astar) {
    outcome = detail::astar_search(s, g, 1.0, params.astar_node_limit, stop);
  } else if (used == Planner::greedy) {
    outcome = run_greedy(s, g, params.seed, stop);
  } else {
    std::string name = params.ompl_planner;
    if (name == "auto") name = start.module_count() <= params.astar_max_modules ? "LatticeAStar" : "LatticeGreedy";
    outcome = detail::ompl_search(s, g, name, params.time_limit_seconds.value_or(10.0), params.seed);
  }
  result.planner = used;
  result.stats.expanded = outcome.expanded;
  if (!outcome.moves) {
    note(outcome.note);
    result.status = Status::failed;
    result.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  }
  if (outcome.moves && used != Planner::automatic) note(outcome.note);

  Plan p;
  p.moves = label_moves(start, *outcome.moves);
  p.actions.assign(start.module_count(), 0);
  for (const Move& m : p.moves) ++p.actions[m.module.index()];
  p.lower_bound = mincost.lower_bound;
  const std::optional<std::string> problem = verify(start, goal, p);
  if (problem) {
    // A planner bug: never hand out an unchecked plan.
    note("internal error: the plan checker rejected the plan: " + *problem);
    result.status = Status::failed;
    result.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  }
  p.verified = true;
  result.final_configuration = final_of(start, p, goal.design().name());
  result.plan = std::move(p);
  result.status = Status::solved;
  result.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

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

}  // namespace mrs::planning
