// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Private search routines of planning/, shared by the public planners and the OMPL planners (ompl_planner.cpp).

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mrs/graph/cell.hpp"
#include "mrs/graph/configuration.hpp"
#include "mrs/graph/rotation.hpp"
#include "mrs/planning/plan.hpp"

namespace mrs::planning::detail {

// A move of an unlabelled configuration: the module on `from` goes to `to`.
struct CellMove {
  graph::Cell from;
  graph::Cell to;
  MoveKind kind;
};

// Labelled modules as colours: start[i] is the colour of start module i, goal[j] that of goal cell j (a colour is
// the function set of a goal module, numbered). A module may end only on a goal cell of its colour; modules of one
// colour are interchangeable. Empty vectors: one colour (unlabelled).
struct Colours {
  std::vector<std::int32_t> start;
  std::vector<std::int32_t> goal;
};

// The colours of the minimum-cost compatible assignment of start to goal (one colour per distinct goal function
// set); unlabelled (empty) when no compatible assignment exists. plan.cpp.
Colours colours_of(const graph::Configuration& start, const graph::Configuration& goal);
// The colours of a given assignment: goal_of[i] is the goal module (index) start module i plays.
Colours colours_of(const graph::Configuration& goal, const std::vector<std::size_t>& goal_of);

// Returns true when the search must stop (time limit, OMPL's termination condition).
using StopFn = std::function<bool()>;

// The `count` best-overlap translations of the goal onto the start (identity rotation), best first; none once
// stop() says so (polled per start cell of the vote count: O(n²) votes, 16 M at 4000 modules).
std::vector<graph::Pose> overlap_placements(const graph::Configuration& start, const graph::Configuration& goal,
                                            std::size_t count, const StopFn& stop = {});

// The optimal assignment's dual prices: per start module (index) u >= 0, per goal module (index) v <= 0, with
// u[i] + v[j] <= move_distance(start i, goal j) for every compatible pair and equality on the matched pairs
// (0 for modules matched in place). The greedy ranks trips by their reduced cost d - u - v (greedy.cpp).
struct Prices {
  std::vector<std::int64_t> module;
  std::vector<std::int64_t> cell;
  [[nodiscard]] bool empty() const { return module.empty(); }
};

// min_cost_assignment, stopping when stop() says so between the Hungarian algorithm's rows (then `stopped`).
// With `prices`, also the dual prices when the assignment is exact (left empty otherwise).
AssignmentResult min_cost_assignment_until(const graph::Configuration& start, const graph::Configuration& goal,
                                           std::size_t exact_limit, const StopFn& stop, Prices* prices = nullptr);

// choose_placement, nothing when stop() said to give up (polled per rotation and inside each assignment).
std::optional<graph::Pose> choose_placement_until(const graph::Configuration& start, const graph::Configuration& goal,
                                                  Placement placement, const StopFn& stop);

struct SearchOutcome {
  std::optional<std::vector<CellMove>> moves;  // none: failed
  std::uint64_t expanded = 0;
  std::string note;
  std::string by;                 // the attempt whose moves these are (a portfolio's runs), empty for a single search
  std::vector<CellMove> partial;  // a failed greedy run: the legal moves it made before its dead end
};

// (Weighted) A* over coloured configurations (a state: per colour, the sorted cells of its modules), heuristic =
// per colour the minimum-cost assignment under move_distance (admissible and consistent: one move changes it by
// at most one). weight 1 gives plans optimal for the colouring.
SearchOutcome astar_search(const std::vector<graph::Cell>& start, const std::vector<graph::Cell>& goal,
                           const Colours& colours, double weight, std::uint64_t node_limit, const StopFn& stop);

// Variants of the scalable planner (greedy.cpp).
struct GreedyOptions {
  // Ties between equally near movers: the one farthest from the goal's centre first, else a seeded random order.
  bool outskirts_first = true;
  // Two neighbouring modules may travel together, rolling over each other: fewer moves across flat faces,
  // more search per round.
  bool pairs = false;
  // The mover whose trip is longest goes first (the shortest trip first when false). With pairs, long trips
  // first leave the long crossings to pairs while the structure is still large.
  bool farthest_first = false;
  // Labelled rounds: blockers first, then the rarer colours (functional modules), then the rest; off: one class.
  bool functional_first = true;
  // The optimal assignment's prices (min_cost_assignment_until): rounds rank movers by reduced cost and trips
  // stop at the target of least distance plus price. Null or empty: nearest first.
  const Prices* prices = nullptr;
};

// Pair travel costs search per round; up to this many modules it is switched on (plan(), LatticeGreedy).
inline constexpr std::size_t kPairTravelLimit = 1000;

// The scalable surface-moving planner.
SearchOutcome greedy_search(const std::vector<graph::Cell>& start, const std::vector<graph::Cell>& goal,
                            const Colours& colours, std::uint64_t seed, const StopFn& stop,
                            const GreedyOptions& options = {});

// True when the configuration's cells are face-connected (the move model's connectivity; links are not read).
bool face_connected(const graph::Configuration& c);

// Appends one attempt of the portfolio to `log` (may be null): its name, outcome and moves, and the seconds since
// `since`.
void record_attempt(std::vector<PlanAttempt>* log, std::string name, const SearchOutcome& outcome,
                    std::chrono::steady_clock::time_point since);

// The greedy as plan() runs it: several orders and seeds up to 200 modules (the fewest moves kept), random ties
// on a dead end, then backwards, then (with `nudge`, for goals as given) the start one cell over first, then
// weighted A* on small instances (portfolio.cpp). `prices` (may be null): the optimal assignment's, for priced
// runs. Every run is recorded in `log` (may be null). `bound`: the plan's lower bound, 0 when not known (labelled goals
// above 200 modules then always get their second order).
SearchOutcome greedy_with_restarts(const std::vector<graph::Cell>& start, const std::vector<graph::Cell>& goal,
                                   const Colours& colours, std::uint64_t seed, const StopFn& stop, const Prices* prices,
                                   std::vector<PlanAttempt>* log = nullptr, bool nudge = false, std::size_t bound = 0);

using Clock = std::chrono::steady_clock;

// What every phase polls (placement, assignment, the planners, the checker): params.deadline.expired(), or an
// empty function when the deadline can never expire.
StopFn stop_of(const mrs::Deadline& deadline);

// One placement of the goal, one planner (params.planner; automatic: A* when small, else the greedy with its
// restarts): assignment, search, and the labelled check of the plan (plan.cpp). Its attempts go to `log`.
PlanResult plan_placed(const graph::Configuration& start, const graph::Configuration& goal_as_given,
                       const PlanParams& params, const graph::Pose& placement, Clock::time_point t0,
                       std::vector<PlanAttempt>* log);

// Names the moving module of each move by replaying the moves on the start (plan.cpp).
std::vector<Move> label_moves(const graph::Configuration& start, const std::vector<CellMove>& cell_moves);
// The start's design with every module where `plan` leaves it, named `name`.
graph::Configuration final_of(const graph::Configuration& start, const Plan& plan, const std::string& name);

// Who stands on each of `goal_cells` after `moves` (a start module id; start.module_count() for nobody): a plan's
// assignment as its moves realise it (planners may swap equally compatible modules).
std::vector<graph::ModuleId> realised_assignment(const graph::Configuration& start, const std::vector<Move>& moves,
                                                 const std::vector<graph::Cell>& goal_cells);

// Lower bound of an unlabelled configuration against the goal (exact Hungarian; small inputs).
std::size_t assignment_bound(const std::vector<graph::Cell>& cells, const std::vector<graph::Cell>& goal);
// assignment_bound, or nothing once stop() says so (polled per row of the Hungarian matching).
std::optional<std::size_t> assignment_bound_until(const std::vector<graph::Cell>& cells,
                                                  const std::vector<graph::Cell>& goal, const StopFn& stop);

// What the planners behind OMPL's API take besides the problem: the seed (OMPL's RNG, LatticeGreedy's tie breaking)
// and LatticeAStar's expanded states (PlanParams::astar_node_limit).
struct PlannerSettings {
  std::uint64_t seed = 1;
  std::size_t astar_node_limit = 2'000'000;
};

// Through OMPL (ompl_planner.cpp): SimpleSetup with our lattice state space and `planner` (not automatic).
// `prices` (may be null) reach LatticeGreedy's priced runs.
SearchOutcome ompl_search(const std::vector<graph::Cell>& start, const std::vector<graph::Cell>& goal,
                          const Colours& colours, OmplPlanner planner, const mrs::Deadline& deadline,
                          const PlannerSettings& settings, const Prices* prices = nullptr);

}  // namespace mrs::planning::detail
