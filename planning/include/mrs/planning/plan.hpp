// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Reconfiguration planning on the cubic lattice (docs/design/planning.md): turn a start configuration into a goal
/// configuration with the same module count by single-module moves of the sliding-cube model, keeping the structure
/// connected at every step. Every returned plan has passed proofs::check_plan.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mrs/core/deadline.hpp"
#include "mrs/core/name_table.hpp"
#include "mrs/graph/configuration.hpp"
#include "mrs/graph/rotation.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/proofs/plan_checker.hpp"

namespace mrs::planning {

/// Slide: the module at a goes to a + d along the faces of a + n and a + d + n. Convex: it rolls over the pivot
/// a + n to a + d + n (d ⊥ n unit vectors).
enum class MoveKind { slide, convex };

/// One action of one module.
struct Move {
  graph::ModuleId module;  ///< an id of the start configuration
  graph::Cell from;
  graph::Cell to;
  MoveKind kind = MoveKind::slide;
  friend bool operator==(const Move&, const Move&) = default;
};

/// A reconfiguration plan.
struct Plan {
  std::vector<Move> moves;
  /// Per module id of the start configuration: how many moves it makes (A_i, the input of clustering,
  /// docs/design/clustering.md).
  std::vector<std::size_t> actions;
  /// A true lower bound on the number of moves of any plan: the minimum-cost function-compatible assignment.
  std::size_t lower_bound = 0;
  /// Where the goal is built: goal cell c is placed at placement.apply(c) (identity when the goal is as given).
  graph::Pose placement;
  /// Per goal module id: the start module id that ends on its placed cell (functions subsume the goal's).
  std::vector<graph::ModuleId> assignment;
  /// True when proofs::check_plan accepted the plan.
  bool verified = false;
  /// Parallel steps (docs/design/planning.md, "Parallel steps"): each a list of indices into `moves` executed at once;
  /// none for a sequential plan. The makespan is steps->size(). See schedule.hpp.
  std::optional<std::vector<std::vector<std::size_t>>> steps;
  /// The bottleneck assignment, a lower bound on any plan's makespan (stated beside `steps`).
  std::optional<std::size_t> makespan_lower_bound;
  friend bool operator==(const Plan&, const Plan&) = default;
};

/// Every planner, one row each: X(value, "name", "help", runner). The Planner enum and kPlanners (to_string,
/// planner_from_string, `mrs plan --planner`'s choices and help, the campaign's `planner` parameter) are derived
/// from these rows, and so is plan()'s dispatch: `runner` names the function in planning/src that runs the planner
/// (declared and dispatched by planning/src/planner_runs.hpp, defined in the planner's own file). To add a planner,
/// add its row here and define its runner in its own file (planning/README.md, "Adding a planner"); nothing else
/// changes. Rows are in the order of the enum; the first is the default.
#define MRS_PLANNING_PLANNERS(X)                                                                               \
  X(automatic, "auto",                                                                                         \
    "the portfolio: A* up to 10 modules, the greedy's runs, other placements, then the complete fallback",     \
    run_automatic)                                                                                             \
  X(astar, "astar", "exact A* (optimal for the colouring), small instances", run_astar)                        \
  X(greedy, "greedy", "the scalable surface planner with its restarts, backwards and weighted A*", run_greedy) \
  X(ompl, "ompl", "OMPL's planners (--ompl-planner)", run_ompl)                                                \
  X(complete, "complete", "the complete fallback alone (canonical slab, permuted, goal's reshaping reversed)", \
    run_complete)                                                                                              \
  /* a new planner: one row above this line */

/// Which planner runs (one enumerator per row of MRS_PLANNING_PLANNERS, whose help says what each does).
enum class Planner {
#define MRS_PLANNING_PLANNER_VALUE(value, name, help, runner) value,
  MRS_PLANNING_PLANNERS(MRS_PLANNING_PLANNER_VALUE)
#undef MRS_PLANNING_PLANNER_VALUE
};

/// The one table of planners, derived from MRS_PLANNING_PLANNERS.
inline constexpr auto kPlanners = std::to_array<NameRow<Planner>>({
#define MRS_PLANNING_PLANNER_ROW(value, name, help, runner) {Planner::value, name, help},
    MRS_PLANNING_PLANNERS(MRS_PLANNING_PLANNER_ROW)
#undef MRS_PLANNING_PLANNER_ROW
});

/// How start modules are matched with goal modules (which module takes which role). Either way only
/// function-compatible pairs are matched (functions(goal module) ⊆ functions(start module)), and the planners
/// keep every module within the roles of its matched goal module's functions.
enum class Assignment {
  mincost,    ///< minimum-cost compatible matching under the single-module move distance
  embedding,  ///< the mapping of an embedding of the goal's design into the start's (docs/design/embedding.md), given
              ///< as PlanParams::witness: roles kept; falls back to mincost when there is none
};

/// The one table of assignments (`mrs plan --assignment`, JSON, campaign files): to_string and
/// assignment_from_string are derived from it. To add one, add its enumerator and a row.
inline constexpr auto kAssignments = std::to_array<NameRow<Assignment>>({
    {Assignment::mincost, "mincost", "the minimum-cost compatible matching under the single-module move distance"},
    {Assignment::embedding, "embedding", "the roles of an embedding witness (falls back to mincost when none)"},
});

/// How to place a goal shape relative to the start.
enum class Placement {
  as_given,  ///< use the goal's cells unchanged
  overlap,   ///< translate the goal so that it shares the most cells with the start (ties: the smallest
             ///< translation, then lexicographic); always overlaps by at least one cell
  best,      ///< the proper rotation (of 24) and translation with the smallest lower bound on moves
};

/// The one table of placements (`mrs plan --place`, JSON, campaign files): to_string and placement_from_string are
/// derived from it. To add one, add its enumerator and a row.
inline constexpr auto kPlacements = std::to_array<NameRow<Placement>>({
    {Placement::as_given, "as-given", "goal cells as in the file"},
    {Placement::overlap, "overlap", "translate the goal onto the start"},
    {Placement::best, "best", "the rotation (of 24) and translation with the smallest lower bound"},
});

/// How the greedy ranks its trips.
enum class Rounds {
  priced,   ///< by reduced cost under the optimal assignment's dual prices
  nearest,  ///< nearest trip first (the ablation: about 10 % more moves on random polycubes, see planning/README.md)
};

/// The one table of greedy rounds (`mrs plan --rounds`, the Python package): to_string and rounds_from_string are
/// derived from it. To add one, add its enumerator and a row.
inline constexpr auto kRounds = std::to_array<NameRow<Rounds>>({
    {Rounds::priced, "priced", "trips ranked by reduced cost under the optimal assignment's prices"},
    {Rounds::nearest, "nearest", "nearest trip first (the ablation)"},
});

/// The planners that Planner::ompl runs: ours behind OMPL's Planner API, OMPL's control-based planners over
/// (module, move) controls, and OMPL's geometric planners routing one module at a time over the surface.
enum class OmplPlanner { automatic, lattice_astar, lattice_greedy, rrt, kpiece1, est, sst, pdst, rrt_connect, prm };

/// The one table of OMPL planners (`mrs plan --ompl-planner`, campaign files, the Python package, the OMPL
/// benchmark): to_string and ompl_planner_from_string are derived from it. To add one, add its enumerator, a row and
/// its case in make_planner (planning/src/ompl_planner.cpp).
inline constexpr auto kOmplPlanners = std::to_array<NameRow<OmplPlanner>>({
    {OmplPlanner::automatic, "auto",
     "ours: LatticeAStar up to 10 modules (PlanParams::astar_max_modules), else LatticeGreedy"},
    {OmplPlanner::lattice_astar, "LatticeAStar", "our A* behind OMPL's Planner API"},
    {OmplPlanner::lattice_greedy, "LatticeGreedy", "our greedy behind OMPL's Planner API"},
    {OmplPlanner::rrt, "RRT", "OMPL's control-based RRT over (module, move) controls"},
    {OmplPlanner::kpiece1, "KPIECE1", "OMPL's control-based KPIECE1 over (module, move) controls"},
    {OmplPlanner::est, "EST", "OMPL's control-based EST over (module, move) controls"},
    {OmplPlanner::sst, "SST", "OMPL's control-based SST over (module, move) controls"},
    {OmplPlanner::pdst, "PDST", "OMPL's control-based PDST over (module, move) controls"},
    {OmplPlanner::rrt_connect, "RRTConnect", "OMPL's geometric RRTConnect, one module at a time over the surface"},
    {OmplPlanner::prm, "PRM", "OMPL's geometric PRM, one module at a time over the surface"},
});

/// Parameters; every field has a default.
struct PlanParams {
  Planner planner = Planner::automatic;
  Assignment assignment = Assignment::mincost;
  Placement placement = Placement::as_given;  ///< where the goal is built (see choose_placement())
  std::uint64_t seed = 1;                     ///< tie breaking of the greedy planner, OMPL's RNG
  /// When to give up (mrs/core/deadline.hpp: a time, a cancel flag, or neither). Never by default: astar and the
  /// greedy then run to their node limits, ompl gets 10 s.
  mrs::Deadline deadline;
  std::size_t astar_max_modules = 10;                 ///< automatic uses astar up to this many modules
  std::size_t astar_node_limit = 2'000'000;           ///< expanded states before astar gives up
  OmplPlanner ompl_planner = OmplPlanner::automatic;  ///< what Planner::ompl runs (kOmplPlanners)
  Rounds rounds = Rounds::priced;                     ///< how the greedy ranks its trips (kRounds)
  /// Roles decided above planning (the embedding layer reaches planning only as data, never as a call): an
  /// embedding witness of the goal's design into the start's (goal ids -> start ids), e.g. from
  /// embedding::decide in controller/. With Assignment::embedding and a goal of the start's size, plan() takes
  /// its mapping as the assignment when proofs::check_embedding accepts it (else mincost, said in the note);
  /// plan_fewer() (fewer.hpp) answers zero moves with it. None: Assignment::embedding falls back to mincost.
  std::optional<proofs::EmbeddingWitness> witness;
};

/// Outcome of planning.
enum class Status {
  solved,      ///< a verified plan reaching the goal
  failed,      ///< a limit was hit or the planner got stuck; `plan` is empty then
  infeasible,  ///< no function-compatible assignment exists (the note says which function is short, by how many)
};

struct PlanStats {
  double seconds = 0.0;
  std::uint64_t expanded = 0;  ///< states expanded (astar, ompl) or single-module searches run (greedy)
};

/// One attempt of plan()'s portfolio (planning/README.md, "Portfolio"): what was tried, in order.
struct PlanAttempt {
  std::string name;                 ///< e.g. "greedy farthest-first priced seed 1", "backwards", "complete"
  Status outcome = Status::failed;  ///< solved, failed (dead end or limit) or infeasible
  std::size_t moves = 0;            ///< the moves of its plan when solved
  double seconds = 0.0;             ///< wall time it took
  std::string note;                 ///< why it failed, or how it answered
  friend bool operator==(const PlanAttempt&, const PlanAttempt&) = default;
};

struct PlanResult {
  Status status = Status::failed;
  Planner planner = Planner::automatic;         ///< the planner that produced the answer
  Assignment assignment = Assignment::mincost;  ///< the assignment actually used (embedding may fall back)
  Plan plan;
  /// The lower bound, when it was computed (not when the assignment is infeasible).
  std::optional<std::size_t> lower_bound;
  /// assigned_cell[i]: the placed goal cell matched with start module i by the initial assignment. The plan may
  /// end with a consistent re-assignment among equally compatible modules: plan.assignment is the final one.
  std::vector<graph::Cell> assigned_cell;
  /// The checked final configuration: the start's modules (labels, functions, energies) on their final cells.
  graph::Configuration final_configuration;
  PlanStats stats;
  std::string note;  ///< why it failed, or which route automatic/embedding took
  /// Every attempt of the portfolio in the order tried; `answered_by` names the one whose plan was returned.
  std::vector<PlanAttempt> attempts;
  std::string answered_by;
};

/// Plans start -> goal, the goal placed by params.placement. Modules are labelled: every goal module's placed cell
/// ends holding a start module whose functions subsume the goal module's (Status::infeasible when no such
/// assignment exists). Throws mrs::InputError (source "plan") when the module counts differ, start or goal is
/// disconnected, or a design's explicit links are not its face adjacencies (the move model keeps face contact,
/// not given links). Never returns an unverified solved plan.
[[nodiscard]] PlanResult plan(const graph::Configuration& start, const graph::Configuration& goal,
                              const PlanParams& params = {});

/// In-place compaction of a configuration towards the low corner of its bounding box, into an xyz-monotone shape
/// (the task of Kostitsyna et al., SWAT 2024, "Optimal in-place compaction of sliding cubes"; planning/README.md
/// "Compaction"). `gather` (the default) is our implementation of that paper's method: local steps (single moves,
/// two-module chain moves, routes as a last resort) that each lower the paper's potential, height first, until the
/// shape is xyz-monotone. `descent` is the older plain potential descent (the highest movable module to the
/// nearest cell of lower x + y + z), kept for comparison. The plan is checked (proofs::check_plan against
/// `final_configuration`); `monotone` says whether the end is xyz-monotone; `note` what the method did.
enum class CompactionMethod { gather, descent };
struct Compaction {
  Plan plan;
  graph::Configuration final_configuration;
  bool monotone = false;
  std::string note;
};
[[nodiscard]] Compaction compact(const graph::Configuration& start, CompactionMethod method = CompactionMethod::gather);

/// Single-module move distance: the least number of moves one module needs from a to b when nothing is in its
/// way and every support it wants is present, max(‖b − a‖∞, ⌈‖b − a‖₁ / 2⌉) (a slide changes one coordinate by
/// one, a convex transition two coordinates by one each). A true lower bound of any module's own move count.
[[nodiscard]] int move_distance(graph::Cell a, graph::Cell b);

/// Result of the goal assignment.
struct AssignmentResult {
  std::vector<graph::Cell> assigned_cell;  ///< per start module id
  std::vector<std::size_t> goal_of;        ///< per start module id: the goal module (index) it is matched with
  std::size_t cost = 0;                    ///< total move distance of the assignment
  std::size_t lower_bound = 0;             ///< a true lower bound on the moves of any plan (== cost when exact)
  bool exact = false;                      ///< true when the matching is a proven minimum
  /// Set when no function-compatible assignment exists: which function is short and by how many.
  std::optional<std::string> shortage;
  /// True when the deadline stopped the computation: then nothing else is meaningful (no bound, no matching).
  bool stopped = false;
};

/// Largest number of differing cells the assignment solves exactly by default: every instance of up to 4000
/// modules (measured: 1646 differing cells of a random 4000-module pair in 1.1 s; O(k³) beyond).
inline constexpr std::size_t kExactAssignmentLimit = 4000;

/// Minimum-cost function-compatible matching of start modules to goal modules under move_distance (a start
/// module may take a goal module's place only when functions(goal) ⊆ functions(start)). A module standing on a
/// goal cell whose goal module has exactly its functions is matched there (optimal by an exchange argument); the
/// rest is solved exactly (Hungarian algorithm with forbidden pairs, O(k³) for k others) when k <= exact_limit,
/// else approximately (nearest free compatible goal cell in order) with lower_bound = max(Σ row minima,
/// Σ column minima) over compatible pairs. `shortage` is set when no compatible assignment exists.
[[nodiscard]] AssignmentResult min_cost_assignment(const graph::Configuration& start, const graph::Configuration& goal,
                                                   std::size_t exact_limit = kExactAssignmentLimit);
/// The same, giving up once `deadline` expires (polled between the Hungarian algorithm's rows): then `stopped` is
/// set.
[[nodiscard]] AssignmentResult min_cost_assignment(const graph::Configuration& start, const graph::Configuration& goal,
                                                   std::size_t exact_limit, const mrs::Deadline& deadline);

/// The rigid placement (rotation, then translation) of the goal chosen by `placement`: the identity for as_given;
/// the best-overlap translation for overlap (O(n² log n)); for best, each of the 24 rotations with its few
/// best-overlap translations and the translation matching the centroids are scored by the exact compatible
/// lower bound, and the smallest bound wins (ties: more overlap, then the rotation order).
[[nodiscard]] graph::Pose choose_placement(const graph::Configuration& start, const graph::Configuration& goal,
                                           Placement placement);
/// The goal with every cell c moved to placement.apply(c) (links kept).
[[nodiscard]] graph::Configuration apply_placement(const graph::Configuration& goal, const graph::Pose& placement);
/// apply_placement(goal, choose_placement(start, goal, placement)).
[[nodiscard]] graph::Configuration place_goal(const graph::Configuration& start, const graph::Configuration& goal,
                                              Placement placement);

/// The configurations before the plan and after each move: frames[0] = start, frames[k] = after k moves. For
/// `mrs render --plan`. Precondition: the plan is valid for start (e.g. verified).
[[nodiscard]] std::vector<graph::Configuration> frames(const graph::Configuration& start, const Plan& plan);

/// The plan JSON of docs/design/formats.md: {"moves": [{"module": id, "from": [x,y,z], "to": [x,y,z], "kind": ...},
/// ...], "actions": [[id, count], ...], "placement": {"rotation": 3x3, "translation": [x,y,z]}, "assignment":
/// [[goal_id, module_id], ...] (only when `goal` is given and the plan has an assignment), "lower_bound": n (only when
/// `with_bound`), "steps": [[move index, ...], ...] and "makespan": k (only when the plan has steps),
/// "makespan_lower_bound": b (when stated), "verified": bool}, modules named by the start's (and goal's) labels.
[[nodiscard]] std::string format_plan(const Plan& plan, const graph::Configuration& start,
                                      const graph::Configuration* goal = nullptr, bool with_bound = true);
/// Parses plan JSON against the start configuration (labels resolved to ids). Unknown keys, unknown module
/// labels, bad cells or kinds throw mrs::InputError naming `source` and the JSON path. `verified` is read as
/// stated; re-check with verify().
/// With `goal`, "assignment" pairs (goal label, start label) are read too.
[[nodiscard]] Plan parse_plan(std::string_view text, const graph::Configuration& start,
                              const std::string& source = "<string>", const graph::Configuration* goal = nullptr);

/// Runs proofs::check_plan on the unlabelled goal (cells only); returns its reason on failure, nothing on success.
/// The plan's moves as the independent checker's steps (module, from, to, kind), for callers that run
/// proofs::check_plan themselves and need its failed step. O(moves).
[[nodiscard]] std::vector<proofs::PlanStep> to_steps(const Plan& plan);

/// Runs the cells-only proofs::check_plan (`goal` already placed; functions not compared) and, when the plan has
/// steps, proofs::check_steps: nullopt when the plan holds, else the checker's reason.
[[nodiscard]] std::optional<std::string> verify(const graph::Configuration& start, const graph::Configuration& goal,
                                                const Plan& plan);
/// Runs the labelled proofs::check_plan: `goal` as given (unplaced), with plan.placement and plan.assignment; when
/// the plan has steps, proofs::check_steps too.
[[nodiscard]] std::optional<std::string> verify_labelled(const graph::Configuration& start,
                                                         const graph::Configuration& goal, const Plan& plan);

/// The names of the tables above; "slide", "convex" for a MoveKind.
[[nodiscard]] std::string to_string(Planner planner);
[[nodiscard]] std::optional<Planner> planner_from_string(const std::string& name);
[[nodiscard]] std::string to_string(Assignment assignment);
[[nodiscard]] std::optional<Assignment> assignment_from_string(const std::string& name);
[[nodiscard]] std::string to_string(MoveKind kind);
[[nodiscard]] std::string to_string(Placement placement);
[[nodiscard]] std::optional<Placement> placement_from_string(const std::string& name);
[[nodiscard]] std::string to_string(Rounds rounds);
[[nodiscard]] std::optional<Rounds> rounds_from_string(const std::string& name);
[[nodiscard]] std::string to_string(OmplPlanner planner);
[[nodiscard]] std::optional<OmplPlanner> ompl_planner_from_string(const std::string& name);
/// "solved", "failed", "infeasible".
[[nodiscard]] std::string to_string(Status status);

}  // namespace mrs::planning
