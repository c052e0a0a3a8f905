// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The robot as the front planner moves it (front.cpp, front_routes.cpp): a dense box over both shapes, the candidate
// moves of a module with the robot as it stands, and which goal cells are filled.
#include <array>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "mrs/planning/plan.hpp"
#include "hopcroft_karp.hpp"
#include "step_lattice.hpp"

namespace mrs::planning::detail {

inline bool perpendicular(Cell a, Cell b) { return a.x * b.x + a.y * b.y + a.z * b.z == 0; }

// A dense index over a box.
struct Box {
  Cell low;
  std::int64_t sx = 0, sy = 0, sz = 0;
  [[nodiscard]] std::int64_t index(Cell c) const {
    const std::int64_t x = static_cast<std::int64_t>(c.x) - low.x;
    const std::int64_t y = static_cast<std::int64_t>(c.y) - low.y;
    const std::int64_t z = static_cast<std::int64_t>(c.z) - low.z;
    if (x < 0 || y < 0 || z < 0 || x >= sx || y >= sy || z >= sz) return -1;
    return (z * sy + y) * sx + x;
  }
  [[nodiscard]] std::size_t volume() const { return static_cast<std::size_t>(sx * sy * sz); }
};

// One candidate move from `from`: target, kind, the cells it writes (target, empty corners) and leans on.
struct Option {
  Cell to;
  MoveKind kind = MoveKind::slide;
  std::array<Cell, 2> corners{};
  std::size_t corner_count = 0;
  std::array<Cell, 2> leans{};
  std::size_t lean_count = 0;
};

// The legal moves from `from` with the robot as it stands (the module on `from` does not lean on itself), into `out`
// (cleared first; a buffer the caller reuses, the A* searches make millions of these calls).
void options_from(const Lattice& lat, Cell from, std::vector<Option>& out);

// Whether a step whose moves so far use the cells in `used` allows move o: its target and corners unused, every
// module it leans on staying in this step.
[[nodiscard]] inline bool step_allows(const Option& o, const std::unordered_map<Cell, char, graph::CellHash>& used,
                                      const Lattice& lat) {
  if (used.contains(o.to)) return false;
  for (std::size_t k = 0; k < o.corner_count; ++k)
    if (used.contains(o.corners[k])) return false;
  for (std::size_t k = 0; k < o.lean_count; ++k)
    if (!lat.is_static(o.leans[k])) return false;
  return true;
}

// The robot as the fronts move it: every module's kind and cell, the placed goal and which of it is filled.
struct Fronts {
  explicit Fronts(Holders h) : lat(std::move(h)) {}
  std::vector<std::size_t> module_kind, goal_kind;
  std::vector<Cell> placed;
  std::vector<Cell> where;
  Box box;
  Lattice lat;
  std::unordered_map<Cell, std::size_t, graph::CellHash> goal_at;
  std::vector<char> settled;
  std::vector<char> filled;

  [[nodiscard]] bool occupied(Cell c) const { return lat.at.get(c) != Holders::kEmpty; }
};

// Routed targets (front_routes.cpp): a matching of the unsettled modules with the holes made once and kept, each
// module's way to its hole by a bounded A* search, kept while its next move stays legal.
struct Routes {
  std::vector<std::uint32_t> target_of;  ///< per module: the goal index of its hole, kUnmatched when settled
  std::vector<std::uint32_t> owner_of;   ///< per goal index: the module heading for it, or that settled on it
  std::vector<std::vector<Cell>> path;   ///< per module: the cells still to enter, the next at the back
  std::vector<std::size_t> retry_at;     ///< per module: the step from which to search again after a failed search
  std::size_t expansions = 0;            ///< the A* search's bound, in cells expanded
  bool bubbles = true;                   ///< placed modules step into the holes no module can reach
  // The search's marks over the box, by generation.
  std::vector<std::int32_t> g;
  std::vector<std::int64_t> parent;
  std::vector<std::uint32_t> stamp;
  std::uint32_t generation = 0;
  std::vector<Option> options;  // options_from's buffer
};
/// Steps a module whose search failed follows its kind's field before searching again.
inline constexpr std::size_t kRetryAfter = 4;
/// Per kind, the unsettled modules matched with the open holes for the least largest move distance (each in turn
/// its nearest free hole within it, then augmenting paths); a module whose hole changes forgets its route.
void assign_routes(const Fronts& fr, std::size_t kind_count, Routes& r);
/// The fewest legal moves from `from` to `target` with the robot as it stands (the module on `from` lifted), by A*
/// under move_distance (a move changes it by at most one: never an overestimate), at most `r.expansions` cells
/// expanded: the cells to enter, the next at the back; empty when none found.
std::vector<Cell> route(Fronts& fr, Routes& r, Cell from, Cell target);
/// The next cell on module m's route (searched again when the route's next move is no longer in `opts`, m's legal
/// moves now); nullopt when m has no hole or no route (then it follows its kind's field).
std::optional<Cell> next_on_route(Fronts& fr, Routes& r, std::uint32_t m, const std::vector<Option>& opts,
                                  std::size_t step_no);
/// Module m settled on goal g: when g was another module's hole, that module takes m's.
void settle_routed(Routes& r, std::uint32_t m, std::size_t g);
/// Placed module p stepped from goal cell g into hole h: h's module now heads for g.
void bubble_routed(Routes& r, std::uint32_t p, std::size_t g, std::size_t h);
/// Per hole whose module has no route (its search failed), a placed module beside it of the hole's kind steps in
/// when the step allows it, the one nearest the hole's module (and nearer it than the hole): the hole rises through
/// the placed modules towards a module that can reach it. Appended to `chosen`, with the step's cells marked.
void choose_bubbles(Fronts& fr, Routes& r, std::unordered_map<Cell, char, graph::CellHash>& used,
                    std::unordered_map<Cell, char, graph::CellHash>& leaned,
                    std::vector<std::pair<std::uint32_t, Option>>& chosen, std::size_t step_no, std::size_t& searches,
                    std::size_t search_cap);

}  // namespace mrs::planning::detail
