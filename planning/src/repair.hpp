// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Repairs on a shape that is (nearly) the target (planning/README.md, "Endgame: digging and transpositions"):
// filling the last empty target cells, and putting colours (function sets) right by transpositions, on the
// surface or through channels dug into the shape. Used by the complete fallback inside its canonical slab and by
// the portfolio's endgame after a greedy run that dead-ended. Every step is a legal move of the token model
// (reshaper.hpp); every attempt is all or nothing (a failed one is dropped from the plan, moves and all).

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mrs/graph/cell.hpp"
#include "reshaper.hpp"
#include "search.hpp"

namespace mrs::planning::detail {

class Repair {
 public:
  // `targets` are the cells to fill and colour: wanted[k] is the colour cell targets[k] needs; colour[m] is
  // module m's. Both outlive the repair, as does the reshaper.
  Repair(Reshaper& reshaper, const std::vector<graph::Cell>& targets, std::vector<std::int32_t> colour,
         std::vector<std::int32_t> wanted);

  // Every empty target cell gets a module from off the targets, of the colour it wants where one is left:
  // straight there, by walking the hole to a module that cannot reach it, or down a channel dug to it. True
  // when no target cell is left empty.
  bool fill_holes(const StopFn& stop);
  // Every target cell occupied: transpositions until each holds its wanted colour. True when they all do.
  bool put_colours_right(const StopFn& stop);

  [[nodiscard]] std::size_t transpositions() const { return transpositions_; }
  // Whether misplaced modules may walk into holes of their colour, in fill_holes and instead of transpositions (off
  // by default: the complete fallback keeps its transpositions, whose success in a slab its tests rely on).
  void walk_tokens(bool on) { walk_tokens_ = on; }
  [[nodiscard]] std::size_t walks() const { return walks_; }
  // Whether put_colours_right compares its ways on each cell (a walk into the cell opened for it, an exchange with
  // each candidate) and takes the one of fewest moves per cell put right, instead of the first that works (off by
  // default, as walk_tokens).
  void cheapest_ways(bool on) { cheapest_ = on; }
  // Whether the cells are taken last first (another order of the same repairs: a variant).
  void reverse_order(bool on) { reversed_ = on; }
  // What each way of repairing cost, for the notes: "direct 12 (80 moves), dug 2 (130 moves), ...".
  [[nodiscard]] std::string ways() const;

 private:
  // channel_to's marks of the empty cells joined to the box's corner, for the token model's state
  // outside_version_ (none yet: the maximum).
  mutable std::vector<char> outside_mark_;
  mutable std::uint64_t outside_version_ = std::numeric_limits<std::uint64_t>::max();
  static constexpr std::size_t kCandidates = 6;        // modules of the wanted colour (or movers) tried per cell
  static constexpr std::size_t kKeptShiftLength = 36;  // longest walk of a hole through cells of its colour
  static constexpr int kFillReach = 14;  // farthest misplaced module walked into a hole of its colour (Manhattan)

  // The ways a hole is filled or a colour put right, counted with their moves (ways()).
  enum Way : std::size_t {
    routed,
    walked,
    wrong_colour,
    shifted,
    shifted_any,
    channelled,
    opened,
    swapped,
    as_three,
    bridged,
    kWays
  };
  std::array<std::size_t, kWays> way_count_{};
  std::array<std::size_t, kWays> way_moves_{};
  // The counters, to undo an attempt's (transposition_pass compares attempts).
  struct Tally {
    std::array<std::size_t, kWays> count;
    std::array<std::size_t, kWays> moves;
    std::size_t transpositions;
    std::size_t walks;
  };
  [[nodiscard]] Tally tally_now() const;
  void restore_tally(const Tally& t);
  // Counts a way that succeeded, its moves since `moves_before`; returns true.
  bool counted(Way way, std::size_t moves_before);

  struct Dug {
    graph::Cell cell;
    std::size_t module;
  };

  [[nodiscard]] std::int32_t colour_at(std::size_t k) const;
  [[nodiscard]] bool is_target(graph::Cell c) const { return index_of_.count(c) != 0; }
  [[nodiscard]] bool all_right() const;
  [[nodiscard]] std::size_t in_order(std::size_t i) const { return reversed_ ? cells_.size() - 1 - i : i; }

  bool fill_hole(std::size_t k);
  bool fill_by(Way way, std::size_t k, const std::vector<std::pair<int, std::size_t>>& movers);
  [[nodiscard]] std::size_t misplaced() const;
  bool shift_towards(graph::Cell hole, std::size_t m, bool keep_colours);
  bool walk_token_into(std::size_t k, int reach, bool own_colour);
  bool walk_into_opened(std::size_t k);
  bool open_hole_at(std::size_t k);
  bool walk_token(std::size_t k, std::size_t j, bool own_colour);
  using Candidates = std::vector<std::pair<int, std::size_t>>;  // (rank, target cell) of exchange partners
  void transposition_pass(const StopFn& stop);
  bool put_right(std::size_t k, const Candidates& candidates, std::ptrdiff_t option);
  void put_right_cheapest(std::size_t k, const Candidates& candidates);
  // A transposition of j and k by the ways from `first` to `last` (swapped, as_three, bridged), in that order.
  bool exchange(std::size_t j, std::size_t k, Way first = swapped, Way last = bridged);
  bool in_stages(const Candidates& candidates, std::size_t k);
  bool bridged_exchange(std::size_t j, std::size_t k);
  bool bridge_around(std::size_t m, const std::vector<graph::Cell>& avoid,
                     std::vector<std::pair<std::size_t, graph::Cell>>& borrowed);
  bool transpose(std::size_t j, std::size_t k) { return surface_swap(j, k) || dug_swap(j, k); }
  bool surface_swap(std::size_t j, std::size_t k);
  bool dug_swap(std::size_t j, std::size_t k);

  [[nodiscard]] std::vector<graph::Cell> channel_to(graph::Cell t, const std::vector<graph::Cell>& avoid,
                                                    const std::vector<graph::Cell>& banned, bool inner_only) const;
  template <class Finish>
  bool dig(graph::Cell t, const std::vector<graph::Cell>& clear_of, std::vector<Dug>& dug, bool with_t,
           const Finish& finish);
  bool refill(const std::vector<graph::Cell>& to_fill, const std::vector<Dug>& dug,
              std::optional<std::pair<graph::Cell, std::size_t>> first_on);
  bool fill(graph::Cell c, std::optional<std::size_t> first, std::vector<std::size_t>& pool);

  Reshaper& r_;
  const std::vector<graph::Cell>& cells_;
  std::vector<std::int32_t> colour_;
  std::vector<std::int32_t> wanted_;
  std::unordered_map<graph::Cell, std::size_t, graph::CellHash> index_of_;
  std::size_t transpositions_ = 0;
  bool walk_tokens_ = false;
  bool cheapest_ = false;
  bool reversed_ = false;
  std::size_t walks_ = 0;
};

// The endgame of a labelled greedy run (portfolio.cpp, "greedy, then exchanges"): `cells` (per module) occupy
// exactly the goal's cells; transpositions until every goal cell j holds a module of colour colours.goal[j].
// Fails (no moves) when a transposition finds no legal route.
SearchOutcome repair_colours(const std::vector<graph::Cell>& cells, const std::vector<graph::Cell>& goal,
                             const Colours& colours, const StopFn& stop);

// The token model for a repair: the goal's box and the modules', with room around them for parking.
Reshaper board_for(const std::vector<graph::Cell>& cells, const std::vector<graph::Cell>& goal);

// The endgame of a greedy run that dead-ended (portfolio.cpp, "greedy, then digging"): the empty goal cells are
// filled (Repair::fill_holes), then the colours put right (repair_finish.cpp). Unlabelled when colours.start is empty.
// Fails (no moves) when a hole or a transposition finds no legal route. Labelled dead ends of at most kCompareHoles
// modules off the goal: every variant of the endgame is made and the shortest kept (one of them costs well under a
// second at 1000 modules); above, the first that works.
inline constexpr std::size_t kCompareHoles = 40;
SearchOutcome finish_by_digging(const std::vector<graph::Cell>& cells, const std::vector<graph::Cell>& goal,
                                const Colours& colours, const StopFn& stop);

}  // namespace mrs::planning::detail
