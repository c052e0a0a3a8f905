// SPDX-License-Identifier: BSD-3-Clause
// Plans that end once the target is formed (fewer_finish.hpp); finishing a placed target in the token model of the
// complete fallback (reshaper.hpp).
#include "fewer_finish.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "mrs/graph/algorithms.hpp"
#include "mrs/proofs/plan_checker.hpp"

#include "reshaper.hpp"
#include "shorten.hpp"

namespace mrs::planning::detail {
namespace {

using graph::Cell;
using graph::ModuleId;

// The searches' limits: each route stops after node_limit cells, and after kFinishFailures failed routes the whole
// finishing gives up, so that its work is at most (kFinishFailures + the routes that succeed) · node_limit cells.
struct Budget {
  std::size_t node_limit;
  std::size_t failures = 0;
  [[nodiscard]] bool spent() const { return failures >= kFinishFailures; }
  template <class Accept>
  bool route(Reshaper& board, std::size_t m, const Accept& accept) {
    if (board.route(m, accept, node_limit)) return true;
    ++failures;
    return false;
  }
};

// Orders `modules` by their distance to `cell`, the nearest first (ties keep their order).
void sort_by_distance(const Reshaper& board, std::vector<std::size_t>& modules, Cell cell) {
  std::stable_sort(modules.begin(), modules.end(), [&](std::size_t a, std::size_t b) {
    return graph::manhattan(board.where(a), cell) < graph::manhattan(board.where(b), cell);
  });
}

// Routes module p (on a target cell) to the nearest empty cell off the target and not beside `clear` (the cells a
// dig opens, which a module parked beside could plug). When p holds the rest together, a
// bridge is built first: a module off the target (not p, not a cut itself; the kBridgeCandidates nearest tried) is
// routed to an empty cell off the target two steps from p's (kBridgeCells nearest tried), after which p may leave.
// False when no way was found (routes made on the way stay: the caller restores its snapshot).
inline constexpr std::size_t kBridgeCandidates = 4;
inline constexpr std::size_t kBridgeCells = 12;
bool vacate(Reshaper& board, std::size_t p, const std::unordered_set<Cell, graph::CellHash>& on_target, Budget& budget,
            const std::vector<Cell>& clear = {}) {
  const auto off_target = [&](Cell c) { return !on_target.contains(c) && board.in_box(c); };
  const auto parking = [&](Cell c) {
    return off_target(c) &&
           std::none_of(clear.begin(), clear.end(), [c](Cell k) { return graph::manhattan(c, k) <= 1; });
  };
  if (board.rest_connected_without(p)) return budget.route(board, p, parking);
  const Cell here = board.where(p);
  std::vector<Cell> cells;  // empty cells off the target, two face steps from p's cell
  for (const Cell a : kUnit) {
    for (const Cell b : kUnit) {
      const Cell c = here + a + b;
      if (c != here && board.at(c) < 0 && off_target(c) && std::find(cells.begin(), cells.end(), c) == cells.end())
        cells.push_back(c);
    }
  }
  if (cells.size() > kBridgeCells) cells.resize(kBridgeCells);
  std::vector<std::size_t> movers;
  for (std::size_t m = 0; m < board.size(); ++m)
    if (m != p && !on_target.contains(board.where(m))) movers.push_back(m);
  sort_by_distance(board, movers, here);
  for (const Cell e : cells) {
    std::size_t tried = 0;
    for (const std::size_t q : movers) {
      if (tried == kBridgeCandidates) break;
      if (!board.rest_connected_without(q)) continue;
      ++tried;
      const Reshaper::Snapshot before = board.snapshot();
      if (budget.spent()) return false;
      if (budget.route(board, q, [e](Cell c) { return c == e; }) && board.rest_connected_without(p) &&
          budget.route(board, p, off_target))
        return true;
      board.restore(before);
    }
  }
  return false;
}

// What a fill knows of the target: the cells and the functions each needs.
struct TargetMap {
  std::unordered_map<Cell, graph::FunctionSet, graph::CellHash> required;
  std::unordered_set<Cell, graph::CellHash> on_target;
};

// True when every face neighbour of c is occupied: its module has no move, and nothing can come in.
bool enclosed(const Reshaper& board, Cell c) {
  return std::all_of(kUnit.begin(), kUnit.end(), [&](Cell d) { return board.at(c + d) >= 0; });
}

// Vacates the target cell of module p (vacate); when p is enclosed, it digs first: a face neighbour on the target
// whose module lacks that cell's functions (it must leave anyway) is vacated, and p leaves through its cell.
bool vacate_or_dig(Reshaper& board, std::size_t p, const std::vector<graph::FunctionSet>& functions,
                   const TargetMap& map, Budget& budget) {
  const Cell here = board.where(p);
  if (!enclosed(board, here)) return vacate(board, p, map.on_target, budget);
  for (const Cell d : kUnit) {
    const Cell c = here + d;
    const std::int32_t q = board.at(c);
    const auto need = map.required.find(c);
    if (q < 0 || need == map.required.end() || need->second.subset_of(functions[static_cast<std::size_t>(q)])) continue;
    const Reshaper::Snapshot before = board.snapshot();
    if (budget.spent()) return false;
    if (vacate(board, static_cast<std::size_t>(q), map.on_target, budget, {here, c}) &&
        vacate(board, p, map.on_target, budget, {here, c}))
      return true;
    board.restore(before);
  }
  return false;
}

// One way to fill a target cell: a module and the moves its leaving will cost later (the refill of the target cell it
// stood on, estimated by the distance of the nearest module that could refill it; 0 for a module off the target).
struct FillOption {
  std::size_t module;
  std::size_t refill = 0;
};

// The modules that may fill `t`, the likeliest first: `first` when it stands off the target with the functions, the
// nearest such modules, the relays (a neighbour on the target with exactly its cell's functions, which steps in and
// leaves its cell to a later pass: how an enclosed cell is filled), and, last, modules with the functions that hold a
// target cell needing fewer of them (a `sense` module on a plain cell). `left[m]`: the cells m left by a relay, never
// entered again by one (no relay undoes another).
std::vector<FillOption> fill_options(const Reshaper& board, const std::vector<graph::FunctionSet>& functions,
                                     const TargetCell& t, std::size_t first, const TargetMap& map,
                                     const std::vector<std::vector<Cell>>& left) {
  const auto off_target_with = [&](const graph::FunctionSet& f, std::size_t m) {
    return m < board.size() && !map.on_target.contains(board.where(m)) && f.subset_of(functions[m]);
  };
  const auto refill_estimate = [&](Cell c) {
    const graph::FunctionSet& f = map.required.at(c);
    std::size_t best = 1;
    if (f.empty()) return best;
    best = std::numeric_limits<std::size_t>::max();
    for (std::size_t m = 0; m < board.size(); ++m)
      if (off_target_with(f, m)) best = std::min(best, static_cast<std::size_t>(graph::manhattan(board.where(m), c)));
    return best == std::numeric_limits<std::size_t>::max() ? 4 * board.size() : best;
  };
  const bool first_fills = off_target_with(t.functions, first);
  const auto nearest = [&](const auto& admits, std::size_t count) {
    std::vector<std::size_t> out;
    for (std::size_t m = 0; m < board.size(); ++m)
      if ((m != first || !first_fills) && admits(m)) out.push_back(m);
    sort_by_distance(board, out, t.cell);
    if (out.size() > count) out.resize(count);
    return out;
  };
  std::vector<FillOption> options;
  if (first_fills) options.push_back({first});
  for (const std::size_t m : nearest([&](std::size_t m) { return off_target_with(t.functions, m); }, kFinishCandidates))
    options.push_back({m});
  for (const Cell d : kUnit) {
    const Cell c = t.cell + d;
    const std::int32_t q = board.at(c);
    const auto need = map.required.find(c);
    if (q < 0 || need == map.required.end() || !(functions[static_cast<std::size_t>(q)] == need->second) ||
        !t.functions.subset_of(need->second))
      continue;
    const std::vector<Cell>& gone = left[static_cast<std::size_t>(q)];
    if (std::find(gone.begin(), gone.end(), t.cell) == gone.end())
      options.push_back({static_cast<std::size_t>(q), refill_estimate(c)});
  }
  const auto moves_up = [&](std::size_t m) {
    const auto at = map.required.find(board.where(m));
    return at != map.required.end() && t.functions.subset_of(functions[m]) && !(functions[m] == at->second);
  };
  for (const std::size_t m : nearest(moves_up, kFinishCandidates / 2))
    options.push_back({m, refill_estimate(board.where(m))});
  return options;
}

// Fills the target cell `t` (not held): its module, if any, leaves (vacate_or_dig), then the cheapest of the first
// kFinishTrials options that find a route comes in, by its route plus its refill estimate. False when no way was
// found (the caller restores its snapshot).
inline constexpr std::size_t kFinishTrials = 3;
bool fill(Reshaper& board, const std::vector<graph::FunctionSet>& functions, const TargetCell& t, std::size_t first,
          const TargetMap& map, std::vector<std::vector<Cell>>& left, Budget& budget) {
  const auto has_neighbour = [&](Cell c) {
    return std::any_of(kUnit.begin(), kUnit.end(), [&](Cell d) { return board.at(c + d) >= 0; });
  };
  // An empty cell with nothing beside it waits for a later pass (no module could stand there connected), and costs
  // no search now.
  if (board.at(t.cell) < 0 && !has_neighbour(t.cell)) return false;
  if (const std::int32_t p = board.at(t.cell); p >= 0) {
    if (!vacate_or_dig(board, static_cast<std::size_t>(p), functions, map, budget)) return false;
  }
  // Into an enclosed empty cell only a neighbour can step.
  const bool only_neighbours = enclosed(board, t.cell);
  const Reshaper::Snapshot start = board.snapshot();
  std::optional<FillOption> best;
  std::size_t best_cost = 0, successes = 0;
  for (const FillOption& o : fill_options(board, functions, t, first, map, left)) {
    if (budget.spent() || successes == kFinishTrials) break;
    if (only_neighbours && graph::manhattan(board.where(o.module), t.cell) != 1) continue;
    if (!board.rest_connected_without(o.module)) continue;
    if (!budget.route(board, o.module, [&](Cell c) { return c == t.cell; })) continue;
    ++successes;
    const std::size_t cost = board.moves().size() - start.moves + o.refill;
    if (!best || cost < best_cost) {
      best = o;
      best_cost = cost;
    }
    board.restore(start);
  }
  if (!best) return false;
  const Cell from = board.where(best->module);
  if (!board.route(
          best->module, [&](Cell c) { return c == t.cell; }, budget.node_limit))
    return false;
  if (map.required.contains(from)) left[best->module].push_back(from);
  return true;
}

}  // namespace

std::optional<std::vector<CellMove>> finish_target(const std::vector<Cell>& cells,
                                                   const std::vector<graph::FunctionSet>& functions,
                                                   const std::vector<TargetCell>& target, std::size_t node_limit,
                                                   const std::vector<std::size_t>& preferred) {
  if (cells.empty() || target.empty()) return std::vector<CellMove>{};
  std::vector<Cell> target_cells;
  TargetMap map;
  for (const TargetCell& t : target) {
    target_cells.push_back(t.cell);
    map.on_target.insert(t.cell);
    map.required.emplace(t.cell, t.functions);
  }
  Cell low = cells.front(), high = low;
  widen(low, high, cells);
  widen(low, high, target_cells);
  const Cell margin{2, 2, 2};
  Reshaper board(cells, low - margin, high + margin);
  Budget budget{node_limit};
  std::vector<std::vector<Cell>> left(cells.size());
  const auto held = [&](const TargetCell& t) {
    const std::int32_t m = board.at(t.cell);
    return m >= 0 && t.functions.subset_of(functions[static_cast<std::size_t>(m)]);
  };
  // The cells to fill, the enclosed ones first: their modules can only leave through a neighbour that must be
  // vacated anyway (vacate_or_dig), which a neighbour filled first would seal.
  const auto unheld = [&] {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < target.size(); ++i)
      if (!held(target[i])) out.push_back(i);
    std::stable_partition(out.begin(), out.end(), [&](std::size_t i) { return enclosed(board, target[i].cell); });
    return out;
  };
  std::vector<std::size_t> pending = unheld();
  for (std::size_t pass = 0; pass < kFinishPasses && !pending.empty(); ++pass) {
    std::size_t filled = 0;
    for (const std::size_t i : pending) {
      if (budget.spent()) return std::nullopt;
      if (held(target[i])) continue;
      const Reshaper::Snapshot before = board.snapshot();
      const std::size_t first = i < preferred.size() ? preferred[i] : board.size();
      if (fill(board, functions, target[i], first, map, left, budget)) {
        ++filled;
      } else {
        board.restore(before);
      }
    }
    if (filled == 0) break;  // no progress: another pass would do the same
    pending = unheld();      // a module moved up or relayed left its cell to fill
  }
  if (!unheld().empty()) return std::nullopt;
  return board.moves();
}

namespace {

// Each route of a target's finishing stops after this many cells.
std::size_t finish_node_limit(const graph::Configuration& robot) { return 16 * (robot.module_count() + 64); }

// A greedy dead end (`moves` from the robot) finished as a target, not as a full goal (fewer_finish.hpp): the
// finishing moves are appended when every target cell can be held so; else `moves` stays as it is.
void finish_dead_end(const graph::Configuration& robot, const graph::Configuration& target,
                     const graph::Pose& placement, std::vector<CellMove>& moves) {
  std::vector<Cell> cells = robot.cells();
  for (const Move& m : label_moves(robot, moves)) cells[m.module.index()] = m.to;
  std::vector<graph::FunctionSet> functions;
  for (const graph::Module& m : robot.design().modules()) functions.push_back(m.functions);
  std::vector<TargetCell> placed;
  for (const ModuleId id : target.design().ids())
    placed.push_back({placement.apply(target.cell(id)), target.design().module(id).functions});
  if (auto more = finish_target(cells, functions, placed, finish_node_limit(robot)))
    moves.insert(moves.end(), more->begin(), more->end());
}

}  // namespace

// The plan to the full goal may move spare modules after the target is formed: the first prefix after which every
// placed target cell holds a module with its functions ends there (the robot is connected after every move, and the
// spare modules may end anywhere). The full goal becomes the configuration actually reached (target cells first,
// then the spare modules' cells), with its assignment and its own bound, and the cut plan is checked by the
// independent checker against it; on any failure the plan stays whole. Returns the moves cut. With `must_form` (moves
// that may stop short of the full goal: a greedy run's dead end) the plan is rewritten even when the target forms
// only at its last move, and nullopt says it never formed or the check failed; without, such cases return 0.
std::optional<std::size_t> cut_at_formed(const graph::Configuration& robot, const graph::Configuration& target,
                                         const graph::Pose& placement, graph::Configuration& full_goal, PlanResult& pr,
                                         bool must_form) {
  const std::size_t nb = target.module_count(), np = robot.module_count();
  std::vector<Move>& moves = pr.plan.moves;
  std::unordered_map<Cell, std::size_t, graph::CellHash> target_at;
  std::vector<Cell> placed;
  for (std::size_t i = 0; i < nb; ++i) {
    placed.push_back(placement.apply(target.cell(ModuleId{static_cast<std::uint32_t>(i)})));
    target_at.emplace(placed.back(), i);
  }
  std::unordered_map<Cell, std::uint32_t, graph::CellHash> at;
  for (std::uint32_t j = 0; j < np; ++j) at.emplace(robot.cell(ModuleId{j}), j);
  const auto fits = [&](Cell c) {
    const auto t = target_at.find(c);
    const auto h = at.find(c);
    return t != target_at.end() && h != at.end() &&
           target.design()
               .module(ModuleId{static_cast<std::uint32_t>(t->second)})
               .functions.subset_of(robot.design().module(ModuleId{h->second}).functions);
  };
  std::size_t held = 0;
  for (const Cell c : placed) held += fits(c) ? 1 : 0;
  std::size_t formed = held == nb ? 0 : moves.size();
  for (std::size_t i = 0; i < moves.size() && formed == moves.size(); ++i) {
    const Move& m = moves[i];
    for (const Cell c : {m.from, m.to}) held -= fits(c) ? 1 : 0;
    at.erase(m.from);
    at[m.to] = static_cast<std::uint32_t>(m.module.index());
    for (const Cell c : {m.from, m.to}) held += fits(c) ? 1 : 0;
    if (held == nb) formed = i + 1;
  }
  if (formed == moves.size() && held != nb) return must_form ? std::nullopt : std::optional<std::size_t>{0};
  if (formed + 1 >= moves.size() && !must_form) return 0;  // formed only by the last move: nothing to cut
  std::vector<Cell> where = robot.cells();
  for (std::size_t i = 0; i < formed; ++i) where[moves[i].module.index()] = moves[i].to;
  // The reached configuration as a full goal: the target modules on their placed cells, then the spare cells.
  std::vector<graph::Module> modules;
  std::vector<ModuleId> assignment;
  std::vector<char> holds(np, 0);
  std::unordered_map<Cell, std::uint32_t, graph::CellHash> holder;
  for (std::uint32_t j = 0; j < np; ++j) holder.emplace(where[j], j);
  for (std::size_t i = 0; i < nb; ++i) {
    graph::Module m = target.design().module(ModuleId{static_cast<std::uint32_t>(i)});
    m.label = graph::ModuleLabel(static_cast<std::uint64_t>(i));
    m.cell = placed[i];
    m.energy.reset();
    modules.push_back(std::move(m));
    assignment.push_back(ModuleId{holder.at(placed[i])});
    holds[assignment.back().index()] = 1;
  }
  for (std::uint32_t j = 0; j < np; ++j) {
    if (holds[j]) continue;
    graph::Module m;
    m.label = graph::ModuleLabel(static_cast<std::uint64_t>(modules.size()));
    m.cell = where[j];
    modules.push_back(std::move(m));
    assignment.push_back(ModuleId{j});
  }
  graph::Configuration reached =
      graph::Configuration::from_design(graph::Design::with_face_links(full_goal.design().name(), std::move(modules)));
  Plan cut = pr.plan;
  cut.moves.resize(formed);
  cut.actions.assign(np, 0);
  for (const Move& m : cut.moves) ++cut.actions[m.module.index()];
  cut.assignment = assignment;
  cut.placement = {};
  const std::optional<std::size_t> unchanged = must_form ? std::nullopt : std::optional<std::size_t>{0};
  if (!proofs::check_plan(robot, reached, cut.placement, cut.assignment, to_steps(cut), cut.actions).ok)
    return unchanged;
  const AssignmentResult bound = min_cost_assignment(robot, reached);
  if (bound.shortage || bound.stopped) return unchanged;
  const std::size_t removed = moves.size() - formed;
  cut.lower_bound = bound.lower_bound;
  cut.verified = true;
  pr.plan = std::move(cut);
  pr.lower_bound = bound.lower_bound;
  std::vector<graph::Module> final_modules(robot.design().modules().begin(), robot.design().modules().end());
  for (std::size_t j = 0; j < np; ++j) final_modules[j].cell = where[j];
  pr.final_configuration = graph::Configuration::from_design(
      graph::Design::with_face_links(pr.final_configuration.design().name(), std::move(final_modules)));
  full_goal = std::move(reached);
  return removed;
}

// The plan's detours cut (shorten.hpp): every module ends where it did, so the full goal and the assignment stand; the
// shorter plan is checked again by the independent checker and kept only when accepted.
void shorten_formed(const graph::Configuration& robot, Planned& p, const StopFn& stop) {
  if (p.plan.status != Status::solved || p.plan.plan.moves.size() < 2) return;
  Plan shorter = p.plan.plan;
  shorter.moves = shorten_moves(robot, p.plan.plan.moves, stop);
  if (shorter.moves.size() >= p.plan.plan.moves.size()) return;
  shorter.actions.assign(robot.module_count(), 0);
  for (const Move& m : shorter.moves) ++shorter.actions[m.module.index()];
  if (!proofs::check_plan(robot, p.full_goal, shorter.placement, shorter.assignment, to_steps(shorter), shorter.actions)
           .ok)
    return;
  p.plan.plan = std::move(shorter);
}

// The target formed directly, without a full goal (fewer_finish.hpp): from the robot as it stands, each target cell
// not held is vacated and filled, the placement's assigned holder first. Checked as every plan is (cut_at_formed).
std::optional<Planned> formed_directly(const graph::Configuration& robot, const graph::Configuration& target,
                                       const graph::Pose& placement, const std::vector<graph::ModuleId>& holder,
                                       const graph::Configuration& full_goal) {
  std::vector<graph::FunctionSet> functions;
  for (const graph::Module& m : robot.design().modules()) functions.push_back(m.functions);
  std::vector<TargetCell> placed;
  std::vector<std::size_t> preferred;
  for (const ModuleId id : target.design().ids()) {
    placed.push_back({placement.apply(target.cell(id)), target.design().module(id).functions});
    preferred.push_back(holder[id.index()].index());
  }
  const std::optional<std::vector<CellMove>> moves =
      finish_target(robot.cells(), functions, placed, finish_node_limit(robot), preferred);
  if (!moves) return std::nullopt;
  Planned p{0, {}, full_goal};
  p.plan.status = Status::solved;
  p.plan.planner = Planner::greedy;
  p.plan.answered_by = "target filled cell by cell";
  p.plan.plan.moves = label_moves(robot, *moves);
  if (!cut_at_formed(robot, target, placement, p.full_goal, p.plan, true)) return std::nullopt;
  return p;
}

// A greedy run toward a full goal may dead-end with only spare cells empty, or pass through a configuration that
// holds the target long before its end; its moves up to the target's forming are then a plan as good as any (the
// spare modules may end anywhere). plan() keeps only runs that reach the full goal, so the two base orders run here
// too (seed 1, unpriced, pair travel as plan() has it), their dead ends included: two greedy runs, bounded by the
// greedy's own node limits. The shorter plan that forms the target, ended there and checked, or nullopt.
std::optional<Planned> formed_by_greedy(const graph::Configuration& robot, const graph::Configuration& target,
                                        const graph::Pose& placement, const graph::Configuration& full_goal,
                                        const StopFn& stop) {
  const std::vector<Cell> s = robot.cells(), g = full_goal.cells();
  const Colours colours = colours_of(robot, full_goal);
  std::optional<Planned> best;
  for (const bool farthest : {true, false}) {
    GreedyOptions options;
    options.farthest_first = farthest;
    options.pairs = s.size() <= kPairTravelLimit;
    const SearchOutcome run = greedy_search(s, g, colours, 1, stop, options);
    std::vector<CellMove> cell_moves = run.moves ? *run.moves : run.partial;
    if (!run.moves) finish_dead_end(robot, target, placement, cell_moves);
    if (cell_moves.empty()) continue;
    Planned p{0, {}, full_goal};
    p.plan.status = Status::solved;
    p.plan.planner = Planner::greedy;
    p.plan.answered_by = std::string("greedy ") + (farthest ? "farthest-first" : "nearest-first") +
                         (run.moves ? "" : ", its dead end") + " (target formed)";
    p.plan.plan.moves = label_moves(robot, cell_moves);
    if (!cut_at_formed(robot, target, placement, p.full_goal, p.plan, true)) continue;
    if (!best || p.plan.plan.moves.size() < best->plan.plan.moves.size()) best = std::move(p);
  }
  return best;
}

}  // namespace mrs::planning::detail
