#pragma once
/// \file
/// Reconfiguration planning on the cubic lattice (SPEC §5): turn a start configuration into a goal
/// configuration with the same module count by single-module moves of the sliding-cube model, keeping the
/// structure connected at every step. Every returned plan has passed proofs::check_plan.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mrs/graph/configuration.hpp"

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
  /// Per module id of the start configuration: how many moves it makes (A_i, the input of clustering, SPEC §4).
  std::vector<std::size_t> actions;
  /// A true lower bound on the number of moves of any plan (see lower_bound()).
  std::size_t lower_bound = 0;
  /// True when proofs::check_plan accepted the plan.
  bool verified = false;
  friend bool operator==(const Plan&, const Plan&) = default;
};

/// Which planner runs.
enum class Planner {
  automatic,  ///< astar when the instance is small (<= PlanParams::astar_max_modules moving modules), else greedy
  astar,      ///< exact A* over unlabelled configurations: optimal move counts, small instances only
  greedy,     ///< scalable: move non-articulation modules along the surface into goal cells, nearest first
  ompl,       ///< the lattice planner run through OMPL's Planner API (ompl::base::Planner subclass)
};

/// How start modules are matched with goal cells (for the lower bound and the reported assignment).
enum class Assignment {
  mincost,    ///< minimum-cost bipartite matching under the single-module move distance
  embedding,  ///< an embedding of the goal's design into the start's (SPEC §2); falls back to mincost when none
};

/// Parameters; every field has a default.
struct PlanParams {
  Planner planner = Planner::automatic;
  Assignment assignment = Assignment::mincost;
  std::uint64_t seed = 1;                     ///< tie breaking of the greedy planner, OMPL's RNG
  std::optional<double> time_limit_seconds;   ///< none: astar/greedy unbounded, ompl 10 s
  std::size_t astar_max_modules = 10;         ///< automatic uses astar up to this many modules
  std::size_t astar_node_limit = 2'000'000;   ///< expanded states before astar gives up
  /// OMPL planner for Planner::ompl: "LatticeAStar" (weighted A*, weight 2), "LatticeGreedy", or "auto"
  /// (LatticeAStar up to astar_max_modules modules, else LatticeGreedy).
  std::string ompl_planner = "auto";
};

/// Outcome of planning.
enum class Status {
  solved,   ///< a verified plan reaching the goal
  failed,   ///< a limit was hit or the planner got stuck; `plan` is empty then
};

struct PlanStats {
  double seconds = 0.0;
  std::uint64_t expanded = 0;  ///< states expanded (astar, ompl) or single-module searches run (greedy)
};

struct PlanResult {
  Status status = Status::failed;
  Planner planner = Planner::automatic;   ///< the planner that produced the answer
  Assignment assignment = Assignment::mincost;  ///< the assignment actually used (embedding may fall back)
  Plan plan;
  /// assigned_cell[i]: the goal cell matched with start module i by the assignment (not necessarily where the
  /// plan puts it: modules are identical for the planners, the final cells equal the goal's as a set).
  std::vector<graph::Cell> assigned_cell;
  /// The checked final configuration: the start's modules (labels, functions, energies) on their final cells.
  graph::Configuration final_configuration;
  PlanStats stats;
  std::string note;  ///< why it failed, or which route automatic/embedding took
};

/// Plans start -> goal (goal cells used as they are; see place_goal()). Throws mrs::InputError (source "plan")
/// when the module counts differ or start or goal is disconnected. Never returns an unverified solved plan.
[[nodiscard]] PlanResult plan(const graph::Configuration& start, const graph::Configuration& goal,
                              const PlanParams& params = {});

/// Single-module move distance: the least number of moves one module needs from a to b when nothing is in its
/// way and every support it wants is present, max(‖b − a‖∞, ⌈‖b − a‖₁ / 2⌉) (a slide changes one coordinate by
/// one, a convex transition two coordinates by one each). A true lower bound of any module's own move count.
[[nodiscard]] int move_distance(graph::Cell a, graph::Cell b);

/// Result of the goal assignment.
struct AssignmentResult {
  std::vector<graph::Cell> assigned_cell;  ///< per start module id
  std::size_t cost = 0;                    ///< total move distance of the assignment
  std::size_t lower_bound = 0;             ///< a true lower bound on the moves of any plan (== cost when exact)
  bool exact = false;                      ///< true when the matching is a proven minimum
};

/// Largest number of differing cells the assignment solves exactly by default: every instance of up to 4000
/// modules (measured: 1646 differing cells of a random 4000-module pair in 1.1 s; O(k³) beyond).
inline constexpr std::size_t kExactAssignmentLimit = 4000;

/// Minimum-cost matching of start cells to goal cells under move_distance. Cells common to both are matched to
/// themselves (optimal for a metric cost); the rest is solved exactly (Hungarian algorithm, O(k³) for k
/// differing cells) when k <= exact_limit, else approximately (nearest free goal cell in order) with
/// lower_bound = max(Σ row minima, Σ column minima).
[[nodiscard]] AssignmentResult min_cost_assignment(const graph::Configuration& start,
                                                   const graph::Configuration& goal,
                                                   std::size_t exact_limit = kExactAssignmentLimit);

/// How to place a goal shape relative to the start.
enum class Placement {
  as_given,  ///< use the goal's cells unchanged
  overlap,   ///< translate the goal so that it shares the most cells with the start (ties: the smallest
             ///< translation, then lexicographic); always overlaps by at least one cell
};

/// The goal translated according to `placement`. O(n²) for overlap.
[[nodiscard]] graph::Configuration place_goal(const graph::Configuration& start, const graph::Configuration& goal,
                                              Placement placement);

/// The configurations before the plan and after each move: frames[0] = start, frames[k] = after k moves. For
/// `mrs render --plan`. Precondition: the plan is valid for start (e.g. verified).
[[nodiscard]] std::vector<graph::Configuration> frames(const graph::Configuration& start, const Plan& plan);

/// The plan JSON of SPEC §5: {"moves": [{"module": id, "from": [x,y,z], "to": [x,y,z], "kind": ...}, ...],
/// "actions": [[id, count], ...], "lower_bound": n, "verified": bool}, modules named by the start's labels.
[[nodiscard]] std::string format_plan(const Plan& plan, const graph::Configuration& start);
/// Parses plan JSON against the start configuration (labels resolved to ids). Unknown keys, unknown module
/// labels, bad cells or kinds throw mrs::InputError naming `source` and the JSON path. `verified` is read as
/// stated; re-check with verify().
[[nodiscard]] Plan parse_plan(std::string_view text, const graph::Configuration& start,
                              const std::string& source = "<string>");

/// Runs proofs::check_plan; returns its reason on failure, nothing on success.
[[nodiscard]] std::optional<std::string> verify(const graph::Configuration& start, const graph::Configuration& goal,
                                                const Plan& plan);

/// "auto", "astar", "greedy", "ompl" / "mincost", "embedding" / "slide", "convex".
[[nodiscard]] std::string to_string(Planner planner);
[[nodiscard]] std::optional<Planner> planner_from_string(const std::string& name);
[[nodiscard]] std::string to_string(Assignment assignment);
[[nodiscard]] std::optional<Assignment> assignment_from_string(const std::string& name);
[[nodiscard]] std::string to_string(MoveKind kind);

}  // namespace mrs::planning
