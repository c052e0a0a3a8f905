// SPDX-License-Identifier: BSD-3-Clause
// The endgame of a greedy run that dead-ended (repair.hpp, finish_by_digging; planning/README.md, "Endgame"): the
// holes filled and the colours put right by the repairs of repair.cpp and repair_walks.cpp, in a few variants.
#include <algorithm>
#include <string>

#include "repair.hpp"

namespace mrs::planning::detail {

using graph::Cell;

namespace {

// One way of finishing by digging (finish_by_digging): whether misplaced modules walk into holes while the holes
// are filled and while the colours are put right, and whether put_colours_right takes each cell's cheapest way.
struct DiggingVariant {
  bool fill_walks;
  bool colour_walks;
  bool cheapest;
  bool reversed;
};

SearchOutcome dig_with(const std::vector<Cell>& cells, const std::vector<Cell>& goal, const Colours& colours,
                       const StopFn& stop, DiggingVariant v) {
  SearchOutcome out;
  const bool labelled = !colours.start.empty();
  Reshaper board = board_for(cells, goal);
  Repair repair(board, goal, labelled ? colours.start : std::vector<std::int32_t>(cells.size(), 0),
                labelled ? colours.goal : std::vector<std::int32_t>(goal.size(), 0));
  repair.walk_tokens(v.fill_walks);
  repair.reverse_order(v.reversed);
  if (!repair.fill_holes(stop)) {
    out.note = "digging: an empty goal cell found no module and no channel";
    return out;
  }
  const std::size_t filling = board.moves().size();
  const std::size_t walked = repair.walks();
  repair.walk_tokens(v.colour_walks);
  repair.cheapest_ways(v.cheapest);
  if (!repair.put_colours_right(stop)) {
    out.note = "digging: a transposition found no legal route (" + std::to_string(repair.transpositions()) + " made)";
    return out;
  }
  out.note = "the holes filled in " + std::to_string(filling) + " moves" +
             (v.fill_walks ? " (" + std::to_string(walked) + " modules walked into holes of their colour)" : "") +
             ", the colours put right by " + std::to_string(repair.transpositions()) + " transpositions" +
             (v.colour_walks ? " and " + std::to_string(repair.walks() - walked) + " walks" : "") + " (" +
             std::to_string(board.moves().size() - filling) + " moves; " + repair.ways() + ")";
  out.moves = board.moves();
  return out;
}

}  // namespace

SearchOutcome finish_by_digging(const std::vector<Cell>& cells, const std::vector<Cell>& goal, const Colours& colours,
                                const StopFn& stop) {
  const bool labelled = !colours.start.empty();
  // Labelled: first with misplaced modules walked into the holes of their colour (each walk saves a later
  // transposition); if that finds no way, the holes filled without walks and the colours put right with them
  // (the walks change which modules are left to fill the holes they leave: on a labelled 4000-module dead end, a
  // dangling arm of three off-goal modules that could not reach the last plain holes; transpositions alone then
  // cost 97 × 74 moves there); then without walks at all. Above kCompareHoles holes (below): on an older dead end
  // of the labelled 4000-module pair (87 holes) the walks while filling strand the last plain holes and fail after
  // 5-8 s, and the variant without them answers (17427 moves; the cells in reverse and each cell's cheapest way
  // found no way there, nor did digging for the wanted colour before a hole takes another colour); on the dead ends
  // since the seal guard sees pockets it is the other way round.
  std::size_t holes = 0;
  for (const Cell c : goal) holes += std::find(cells.begin(), cells.end(), c) == cells.end() ? 1 : 0;
  const bool compare = labelled && holes <= kCompareHoles;
  std::vector<DiggingVariant> variants{{false, false, false, false}};
  if (labelled) variants = {{true, true, false, false}, {false, true, false, false}, {false, false, false, false}};
  const bool one_colour =
      std::all_of(colours.goal.begin(), colours.goal.end(), [&](std::int32_t c) { return c == colours.goal.front(); });
  if (labelled && !compare && !one_colour) {
    // Many holes: the walks with each cell's cheapest way first, then without walks while filling, then the
    // walks alone. The labelled 4000-module pairs' dead ends since the seal guard sees pockets (greedy_seals.cpp:
    // seeds 1 and 3, 63 holes on seed 1): without walks while filling failed, the walks answered 15971 / 15673 moves,
    // with the cheapest ways 15615 / 15405; on the older 87-hole dead end the walks failed (above).
    variants = {{true, true, true, false}, {false, true, false, false}, {true, true, false, false}, variants.back()};
  }
  if (compare) {
    // Other orders of the first, cheap on few holes, the shortest kept: each cell's cheapest way to its colour
    // (labelled 1000 seed 5 -> 6: 514 -> 509 moves), the cells in reverse (seed 1 -> 2: 125 -> 97; 3 -> 4: 169 ->
    // 149). Both together never won on the four pairs, and the fallbacks without walks only when these fail.
    variants.insert(variants.begin() + 1, {{true, true, true, false}, {true, true, false, true}});
  }
  const std::size_t first_group = compare ? 3 : 1;
  SearchOutcome best;
  std::string tried;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    if ((stop && stop()) || (best.moves && i >= first_group)) break;
    SearchOutcome next = dig_with(cells, goal, colours, stop, variants[i]);
    tried += (tried.empty() ? "" : " / ") + (next.moves ? std::to_string(next.moves->size()) : std::string("-"));
    if (next.moves && (!best.moves || next.moves->size() < best.moves->size())) {
      best = std::move(next);
    } else if (!best.moves) {
      best.note = next.note;
    }
  }
  if (compare && best.moves) best.note += "; variants " + tried;
  return best;
}

}  // namespace mrs::planning::detail
