// SPDX-License-Identifier: BSD-3-Clause
// The labelled greedy's seal guard (greedy_state.hpp, Greedy::seals): a plain module does not take a goal cell
// whose filling would enclose an empty goal cell of a rarer colour (a functional cell) in a pocket of empty cells.
#include "greedy_state.hpp"

namespace mrs::planning::detail {

namespace {
// Pockets of up to this many empty cells are seen as enclosed; a flood that passes it is taken as open (8 was worse
// on the pair below, 128 gave the same plan). On the labelled 4000-module pair (polycube seed 1 into 2, 5 % wheel,
// 5 % sense) 104 of the first run's 114 seals of a functional cell were made by plain modules filling a plain cell,
// many by a plain blocker stepping out of a functional cell into its only exit (the cell it vacates: the one-cell
// rule tested the target with the mover still in place), some by closing pockets of two to eight cells.
constexpr std::size_t kSealPocket = 32;
}  // namespace

bool Greedy::seals(Cell c, std::int32_t colour, Cell vacated) const {
  if (!seal_guard_ || colour_count_[static_cast<std::size_t>(colour)] < majority_) return false;
  std::vector<Cell>& pocket = seal_pocket_;
  // The mover's own cell is empty once it has left: a blocker that steps out of a functional cell into the cell's
  // only exit seals it (the first seals of that 4000-module run).
  const auto filled = [&](Cell y) { return y != vacated && grid_.occupied(y); };
  const auto rarer_colour = [&](std::int32_t k) {
    return k >= 0 && k != colour && colour_count_[static_cast<std::size_t>(k)] < majority_;
  };
  for (const Cell d : kUnit) {
    const Cell e = c + d;
    if (filled(e)) continue;
    // The empty cells reached from e with c filled, up to kSealPocket of them.
    pocket.assign(1, e);
    bool rarer = false;
    bool open = false;
    for (std::size_t head = 0; head < pocket.size() && !open; ++head) {
      const Cell x = pocket[head];
      const std::int32_t wanted = goal_.at(x);
      rarer = rarer || rarer_colour(wanted);
      for (const Cell d2 : kUnit) {
        const Cell y = x + d2;
        if (y == c || filled(y) || std::find(pocket.begin(), pocket.end(), y) != pocket.end()) continue;
        if (pocket.size() >= kSealPocket) {
          open = true;
          break;
        }
        pocket.push_back(y);
      }
    }
    if (!open && rarer) return true;
  }
  return false;
}

}  // namespace mrs::planning::detail
