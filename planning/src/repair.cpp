// SPDX-License-Identifier: BSD-3-Clause
// Repairs on a shape that is (nearly) the target (repair.hpp; planning/README.md, "Endgame"). Three moves of
// increasing cost, each all or nothing (a snapshot of the token model is restored when an attempt fails, and its
// moves are dropped from the plan):
//  - on the surface: a module is parked on a free cell it can reach, another travels into its cell;
//  - walking a token: a module of the colour a hole wants, misplaced on a cell of another colour a few cells
//    away inside the shape, reaches the hole as in a sliding puzzle: the hole travels (its neighbours step into
//    it) through cells of the misplaced module's cell colour until the module can step in (a breadth-first
//    search over hole and module positions); the hole it leaves behind wants that colour and is filled later;
//  - walking a hole: the modules on a path of target cells each step one cell towards an enclosed hole, so the
//    hole comes out next to a module that can take it;
//  - bridging: a module that holds the shape together (on a thin arm, say) cannot leave its cell; modules
//    borrowed from the surface first join its parts around it, the transposition runs, they go home;
//  - digging: inside a compact shape a module may have no legal move at all (all six faces covered). Then the
//    modules of a path of target cells from the surface (or from a cell already dug) down to the cell are parked
//    outside the targets, mouth first (each slides out along the part already emptied), the module that is
//    wanted travels down the channel, and the channel is refilled, deepest first, each cell by a parked module of
//    the colour it wants.
#include "repair.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "lattice.hpp"

namespace mrs::planning::detail {
namespace {

using graph::Cell;

constexpr std::size_t kParkings = 6;      // parking cells tried per surface transposition
constexpr int kParkingGap = 3;            // dug modules are parked at least this far (Manhattan) from dug cells
constexpr std::size_t kChannels = 12;     // channels tried per dig (of each kind)
constexpr std::size_t kRelays = 8;        // relay modules tried per refilled cell
constexpr std::size_t kShiftLength = 12;  // longest walk of a hole towards a module (Manhattan), colours shifted
constexpr std::size_t kPasses = 16;       // passes over the cells (a cycle of colours closes on a later pass)
constexpr int kLoneFix = 4;               // a transposition that puts one cell right, not two: its extra price
constexpr std::size_t kThirds = 8;        // third cells tried for a transposition as three

bool listed(const std::vector<Cell>& list, Cell c) { return std::find(list.begin(), list.end(), c) != list.end(); }

}  // namespace

Repair::Repair(Reshaper& reshaper, const std::vector<Cell>& targets, std::vector<std::int32_t> colour,
               std::vector<std::int32_t> wanted)
    : r_(reshaper), cells_(targets), colour_(std::move(colour)), wanted_(std::move(wanted)) {
  for (std::size_t k = 0; k < cells_.size(); ++k) index_of_.emplace(cells_[k], k);
}

std::int32_t Repair::colour_at(std::size_t k) const { return colour_[static_cast<std::size_t>(r_.at(cells_[k]))]; }

bool Repair::all_right() const {
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    if (r_.at(cells_[k]) < 0 || colour_at(k) != wanted_[k]) return false;
  }
  return true;
}

bool Repair::counted(Way way, std::size_t moves_before) {
  ++way_count_[way];
  way_moves_[way] += r_.moves().size() - moves_before;
  return true;
}

std::string Repair::ways() const {
  static constexpr std::array<const char*, kWays> kNames{
      "routed",  "walked",   "wrong colour", "shifted", "shifted, colours moved", "dug", "opened and walked",
      "swapped", "as three", "bridged"};
  std::string text;
  for (std::size_t w = 0; w < kWays; ++w) {
    if (way_count_[w] == 0) continue;
    text += (text.empty() ? "" : ", ") + std::string(kNames[w]) + " " + std::to_string(way_count_[w]) + " (" +
            std::to_string(way_moves_[w]) + " moves)";
  }
  return text;
}

// ---- holes ------------------------------------------------------------------------------------------------

bool Repair::fill_holes(const StopFn& stop) {
  for (std::size_t pass = 0; pass < kPasses; ++pass) {
    bool filled_one = false, holes = false;
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      const std::size_t k = in_order(i);
      if (r_.at(cells_[k]) >= 0) continue;
      if (stop && stop()) return false;
      const bool filled = fill_hole(k);
      filled_one = filled_one || filled;
      holes = holes || !filled;
    }
    // A walked token leaves a hole behind, perhaps on a cell this pass has passed.
    holes = holes || std::any_of(cells_.begin(), cells_.end(), [&](Cell c) { return r_.at(c) < 0; });
    if (!holes) return true;
    if (!filled_one) return false;
  }
  return false;
}

bool Repair::fill_hole(std::size_t k) {
  const Cell e = cells_[k];
  std::vector<std::pair<int, std::size_t>> movers;  // off the targets: the wanted colour first, nearest first
  for (std::size_t m = 0; m < r_.size(); ++m) {
    if (is_target(r_.where(m))) continue;
    movers.emplace_back((colour_[m] == wanted_[k] ? 0 : 1'000'000) + manhattan(r_.where(m), e), m);
  }
  std::sort(movers.begin(), movers.end());
  // The first kCandidates that can leave their cells (the rest of a dangling arm of off-goal modules cannot
  // before its tip has gone: such an arm held every nearest place on a 1000-module dead end).
  std::size_t kept = 0;
  for (std::size_t i = 0; i < movers.size() && kept < kCandidates; ++i) {
    if (r_.rest_connected_without(movers[i].second)) movers[kept++] = movers[i];
  }
  movers.resize(kept);
  const std::size_t moves_before = r_.moves().size();
  for (const auto& [score, m] : movers) {
    if (colour_[m] == wanted_[k] && r_.route_to(m, e)) return counted(routed, moves_before);
  }
  for (const Way way : {walked, wrong_colour, shifted, shifted_any, channelled}) {
    if (fill_by(way, k, movers)) return counted(way, moves_before);
  }
  return false;
}

// One of fill_hole's ways to fill the empty target cell k from `movers` (off the targets, nearest first).
bool Repair::fill_by(Way way, std::size_t k, const std::vector<std::pair<int, std::size_t>>& movers) {
  const Cell e = cells_[k];
  switch (way) {
    case walked:
      if (!walk_tokens_ || !walk_token_into(k, kFillReach, false)) return false;
      ++walks_;
      return true;
    case wrong_colour:
      return std::any_of(movers.begin(), movers.end(), [&](const auto& mover) {
        return colour_[mover.second] != wanted_[k] && r_.route_to(mover.second, e);
      });
    case shifted:
    case shifted_any:
      return std::any_of(movers.begin(), movers.end(),
                         [&](const auto& mover) { return shift_towards(e, mover.second, way == shifted); });
    default:
      break;
  }
  std::vector<Dug> channel;
  return dig(e, {e}, channel, false, [&] {
    for (const auto& [score, m] : movers) {
      const Reshaper::Snapshot before = r_.snapshot();
      if (!r_.route_to(m, e)) continue;
      std::vector<Cell> to_fill;
      for (std::size_t i = channel.size(); i-- > 0;) to_fill.push_back(channel[i].cell);
      if (refill(to_fill, channel, std::nullopt)) return true;
      r_.restore(before);
    }
    return false;
  });
}

std::size_t Repair::misplaced() const {
  std::size_t n = 0;
  for (std::size_t k = 0; k < cells_.size(); ++k) n += r_.at(cells_[k]) >= 0 && colour_at(k) != wanted_[k] ? 1 : 0;
  return n;
}

// The modules on a path of target cells from the hole to a cell next to m each step one cell towards the hole,
// and m steps into the path's last cell. With keep_colours, only through cells holding and wanting the colour the
// hole wants, so no colour changes but on the last cell, which gets m's.
bool Repair::shift_towards(Cell hole, std::size_t m, bool keep_colours) {
  const Cell p = r_.where(m);
  const std::int32_t want = wanted_[index_of_.at(hole)];
  std::unordered_map<Cell, Cell, graph::CellHash> parent{{hole, hole}};
  std::vector<Cell> queue{hole};
  std::optional<Cell> end;
  for (std::size_t head = 0; head < queue.size() && !end; ++head) {
    for (const Cell d : kUnit) {
      const Cell n = queue[head] + d;
      if (!is_target(n) || r_.at(n) < 0 || parent.count(n)) continue;
      if (keep_colours && (wanted_[index_of_.at(n)] != want || colour_at(index_of_.at(n)) != want)) continue;
      parent.emplace(n, queue[head]);
      queue.push_back(n);
      if (manhattan(n, p) == 1) {
        end = n;
        break;
      }
    }
  }
  const int longest = static_cast<int>(keep_colours ? kKeptShiftLength : kShiftLength);
  if (end && manhattan(*end, hole) > longest) end.reset();
  // With keep_colours, the path may also end at a cell next to one that m can reach alone, nearest the hole
  // first: m travels there once the cell is empty (a module hanging off the shape, the tip of an arm of
  // modules off the goal, is next to no path of target cells).
  if (!end && keep_colours && r_.rest_connected_without(m)) {
    std::unordered_set<Cell, graph::CellHash> reach;
    (void)r_.route(m, [&](Cell c) {
      reach.insert(c);
      return false;
    });
    for (const Cell n : queue) {
      if (n == hole || manhattan(n, hole) > longest) continue;
      if (std::any_of(kUnit.begin(), kUnit.end(), [&](Cell d) { return reach.count(n + d) != 0; })) {
        end = n;
        break;
      }
    }
  }
  if (!end) return false;
  std::vector<Cell> path{*end};
  while (path.back() != hole) path.push_back(parent.at(path.back()));
  std::reverse(path.begin(), path.end());  // the hole first
  const Reshaper::Snapshot before = r_.snapshot();
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!r_.route_to(static_cast<std::size_t>(r_.at(path[i])), path[i - 1])) {
      r_.restore(before);
      return false;
    }
  }
  if (r_.route_to(m, path.back())) return true;
  r_.restore(before);
  return false;
}

// ---- colours ----------------------------------------------------------------------------------------------

bool Repair::put_colours_right(const StopFn& stop) {
  for (std::size_t pass = 0; pass < kPasses; ++pass) {
    if (all_right()) return true;
    const std::size_t before = transpositions_ + walks_;
    transposition_pass(stop);
    if (transpositions_ + walks_ == before || (stop && stop())) return all_right();
  }
  return all_right();
}

// For every cell k of the wrong colour: the modules of the wanted colour that are misplaced too, those whose cell
// wants k's colour first (a 2-cycle), then by distance; a walk into k opened for it, else the first exchange that
// succeeds (or, with cheapest_ways, the cheapest of them all: put_right_cheapest).
void Repair::transposition_pass(const StopFn& stop) {
  const std::size_t n = cells_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = in_order(i);
    if (colour_at(k) == wanted_[k]) continue;
    if (stop && stop()) return;
    Candidates candidates;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == k || colour_at(j) != wanted_[k] || colour_at(j) == wanted_[j]) continue;
      const int d = manhattan(cells_[j], cells_[k]);
      candidates.emplace_back(walk_tokens_ ? (wanted_[j] == colour_at(k) ? d : 2 * d + kLoneFix)
                                           : d + (wanted_[j] == colour_at(k) ? 0 : 1'000'000),
                              j);
    }
    std::sort(candidates.begin(), candidates.end());
    if (candidates.size() > kCandidates) candidates.resize(kCandidates);
    if (cheapest_) {
      put_right_cheapest(k, candidates);
    } else if (put_right(k, candidates, -1)) {
      continue;
    } else if (walk_tokens_) {
      // The labelled endgame: a direct transposition with any candidate before one as three (190 moves each on
      // the labelled 4000-module pair, against 85-96 for a direct one) or bridged.
      (void)in_stages(candidates, k);
    } else {
      for (std::size_t c = 0; c < candidates.size(); ++c) {
        if (put_right(k, candidates, static_cast<std::ptrdiff_t>(c))) break;
      }
    }
  }
}

// One way to put k right: a walk into k opened for it (option -1), or an exchange with candidates[option].
bool Repair::put_right(std::size_t k, const Candidates& candidates, std::ptrdiff_t option) {
  const std::size_t moves_before = r_.moves().size();
  if (option < 0) {
    if (!walk_tokens_ || !walk_into_opened(k)) return false;
    ++walks_;
    return counted(opened, moves_before);
  }
  return exchange(candidates[static_cast<std::size_t>(option)].second, k);
}

// Every way of put_right from the same state; the one of fewest moves per cell it puts right is replayed.
void Repair::put_right_cheapest(std::size_t k, const Candidates& candidates) {
  const Reshaper::Snapshot before = r_.snapshot();
  const Tally tally = tally_now();
  const std::size_t wrong = misplaced();
  std::optional<std::pair<double, std::ptrdiff_t>> best;
  for (std::ptrdiff_t option = -1; option < static_cast<std::ptrdiff_t>(candidates.size()); ++option) {
    if (!put_right(k, candidates, option)) continue;
    const std::size_t now = misplaced();
    if (now < wrong) {
      const double cost = static_cast<double>(r_.moves().size() - before.moves) / static_cast<double>(wrong - now);
      if (!best || cost < best->first) best = std::pair{cost, option};
    }
    r_.restore(before);
    restore_tally(tally);
  }
  if (best) (void)put_right(k, candidates, best->second);
}

// Each way of exchange (direct, as three, bridged) with every candidate before the next way.
bool Repair::in_stages(const Candidates& candidates, std::size_t k) {
  for (const Way way : {swapped, as_three, bridged}) {
    for (const auto& [score, j] : candidates) {
      if (exchange(j, k, way, way)) return true;
    }
  }
  return false;
}

Repair::Tally Repair::tally_now() const { return {way_count_, way_moves_, transpositions_, walks_}; }

void Repair::restore_tally(const Tally& t) {
  way_count_ = t.count;
  way_moves_ = t.moves;
  transpositions_ = t.transpositions;
  walks_ = t.walks;
}

// A transposition, directly or as three through a third cell c when the direct one finds no route (j and k
// both next to a corner: their two holes would cut the corner off; c = that corner works): (j c)(k c)(j c) = (j k).
bool Repair::exchange(std::size_t j, std::size_t k, Way first, Way last) {
  const std::size_t moves_before = r_.moves().size();
  if (first <= swapped && swapped <= last && transpose(j, k)) {
    ++transpositions_;
    return counted(swapped, moves_before);
  }
  if (first <= as_three && as_three <= last) {
    std::vector<std::size_t> thirds;
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      if (c != j && c != k) thirds.push_back(c);
    }
    const Cell mid = cells_[j] + cells_[k];
    const auto off_mid = [&](std::size_t c) { return manhattan(cells_[c] + cells_[c], mid); };
    const std::size_t tried = std::min(kThirds, thirds.size());
    std::partial_sort(
        thirds.begin(), thirds.begin() + static_cast<std::ptrdiff_t>(tried), thirds.end(),
        [&](std::size_t a, std::size_t b) { return off_mid(a) != off_mid(b) ? off_mid(a) < off_mid(b) : a < b; });
    thirds.resize(tried);
    for (const std::size_t c : thirds) {
      const Reshaper::Snapshot before = r_.snapshot();
      if (transpose(j, c) && transpose(k, c) && transpose(j, c)) {
        transpositions_ += 3;
        return counted(as_three, moves_before);
      }
      r_.restore(before);
    }
  }
  return first <= bridged && bridged <= last && bridged_exchange(j, k) && counted(bridged, moves_before);
}

// Through the surface: the module x on k is parked on a free cell it can reach, y travels from j to k, x to j.
bool Repair::surface_swap(std::size_t j, std::size_t k) {
  const Cell cj = cells_[j], ck = cells_[k];
  const auto x = static_cast<std::size_t>(r_.at(ck));
  const auto y = static_cast<std::size_t>(r_.at(cj));
  if (!r_.rest_connected_without(x)) return false;
  std::vector<Cell> tried;
  // When y holds its neighbours together, a parking cell touching two of them (the corner of an L through j)
  // bridges them while j is empty: those are tried first.
  std::vector<Cell> around_j;
  for (const Cell d : kUnit) {
    if (r_.at(cj + d) >= 0 && cj + d != ck) around_j.push_back(cj + d);
  }
  const auto bridges = [&](Cell c) {
    int touching = 0;
    for (const Cell a : around_j) touching += manhattan(a, c) == 1 ? 1 : 0;
    return touching >= 2;
  };
  const bool y_holds = !r_.rest_connected_without(y);
  const Reshaper::Snapshot before = r_.snapshot();
  for (std::size_t attempt = 0; attempt < kParkings; ++attempt) {
    const bool bridge = y_holds && attempt < kParkings / 2;
    // A parking cell away from both holes (next to one it could block the roll into it), not tried before.
    const bool parked = r_.route(x, [&](Cell c) {
      return manhattan(c, cj) > 1 && manhattan(c, ck) > 1 && (!bridge || bridges(c)) && !listed(tried, c);
    });
    if (!parked) {
      if (bridge) continue;
      return false;
    }
    tried.push_back(r_.where(x));
    if (r_.route_to(y, ck) && r_.route_to(x, cj)) return true;
    r_.restore(before);
  }
  return false;
}

// Through channels: one dug down to k (its module x parked last), y travels to k (straight, or through a second
// channel dug down to j), and the channels are refilled, j first with x.
bool Repair::dug_swap(std::size_t j, std::size_t k) {
  const Cell cj = cells_[j], ck = cells_[k];
  const auto y = static_cast<std::size_t>(r_.at(cj));
  const Reshaper::Snapshot before = r_.snapshot();
  std::vector<Dug> dug;
  if (!dig(ck, {cj}, dug, true, [] { return true; })) return false;
  const std::size_t x = dug.back().module;
  const std::size_t first_b = dug.size();
  const auto to_fill = [&] {  // j, the second channel's cells, the first's but k; deepest first
    std::vector<Cell> cells{cj};
    for (std::size_t i = dug.size(); i-- > first_b;) cells.push_back(dug[i].cell);
    for (std::size_t i = first_b; i-- > 0;) {
      if (dug[i].cell != ck) cells.push_back(dug[i].cell);
    }
    return cells;
  };
  // 1. y straight to k, then the refill (which fails when j is sealed once k is full: j under k, say).
  const Reshaper::Snapshot dug_a = r_.snapshot();
  if (r_.route_to(y, ck) && refill(to_fill(), dug, std::pair{cj, x})) return true;
  r_.restore(dug_a);
  // 2. Through a second channel down to j that does not open onto k (which y fills).
  const bool done = dig(cj, {ck}, dug, false, [&] {
    const Reshaper::Snapshot dug_b = r_.snapshot();
    if (r_.route_to(y, ck) && refill(to_fill(), dug, std::pair{cj, x})) return true;
    r_.restore(dug_b);
    return false;
  });
  if (done) return true;
  r_.restore(before);
  return false;
}

// ---- digging ----------------------------------------------------------------------------------------------

// A path of occupied target cells from a mouth to t, mouth first, through no cell of `avoid`, from no mouth of
// `banned`; empty when there is none. A mouth is next to a target cell already dug (not one of `avoid`), or
// (unless inner_only) to the outside: the empty cells reached from the box's corner (a cavity inside the targets
// is no way out).
std::vector<Cell> Repair::channel_to(Cell t, const std::vector<Cell>& avoid, const std::vector<Cell>& banned,
                                     bool inner_only) const {
  // The outside's dense marks are kept per state of the token model (a hash map rebuilt on every call was
  // three quarters of the endgame's time on wheel -> snake as given).
  if (!inner_only && outside_version_ != r_.version()) {
    outside_mark_.assign(r_.volume(), 0);
    std::vector<Cell> queue{r_.low()};
    outside_mark_[static_cast<std::size_t>(r_.index(r_.low()))] = 1;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      for (const Cell d : kUnit) {
        const Cell n = queue[head] + d;
        if (!r_.in_box(n) || r_.at(n) >= 0 || outside_mark_[static_cast<std::size_t>(r_.index(n))] != 0) continue;
        outside_mark_[static_cast<std::size_t>(r_.index(n))] = 1;
        queue.push_back(n);
      }
    }
    outside_version_ = r_.version();
  }
  const auto outside = [&](Cell c) {
    const std::int64_t i = r_.index(c);
    return !inner_only && i >= 0 && outside_mark_[static_cast<std::size_t>(i)] != 0;
  };
  std::unordered_map<Cell, Cell, graph::CellHash> parent{{t, t}};
  std::vector<Cell> queue{t};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell c = queue[head];
    bool mouth = false;
    for (const Cell d : kUnit) {
      const Cell n = c + d;
      mouth = mouth || (is_target(n) ? r_.at(n) < 0 && !listed(avoid, n) : outside(n));
    }
    if (mouth && !listed(banned, c)) {
      std::vector<Cell> path{c};
      while (path.back() != t) path.push_back(parent.at(path.back()));
      return path;
    }
    for (const Cell d : kUnit) {
      const Cell n = c + d;
      if (!is_target(n) || r_.at(n) < 0 || parent.count(n) || listed(avoid, n)) continue;
      parent.emplace(n, c);
      queue.push_back(n);
    }
  }
  return {};
}

// Empties a channel down to t (t itself only when with_t), appending to `dug`, each module parked off the targets
// away from every dug cell and from `clear_of`, then calls finish(); a channel whose digging or finish() fails is
// given up (the snapshot restored) and the next is tried: channels from dug cells first, then from the outside,
// kChannels of each. False, with nothing changed, when none works.
template <class Finish>
bool Repair::dig(Cell t, const std::vector<Cell>& clear_of, std::vector<Dug>& dug, bool with_t, const Finish& finish) {
  std::vector<Cell> banned;
  const std::size_t dug_before = dug.size();
  for (const bool inner_only : {true, false}) {
    for (std::size_t attempt = 0; attempt < kChannels; ++attempt) {
      const std::vector<Cell> channel = channel_to(t, clear_of, banned, inner_only);
      if (channel.empty()) break;
      banned.push_back(channel.front());
      const Reshaper::Snapshot before = r_.snapshot();
      const auto parking = [&](Cell p) {
        if (is_target(p)) return false;
        const auto near = [p](Cell c) { return manhattan(p, c) <= kParkingGap; };
        return std::none_of(dug.begin(), dug.end(), [&](const Dug& d) { return near(d.cell); }) &&
               std::none_of(clear_of.begin(), clear_of.end(), near) &&
               std::none_of(channel.begin(), channel.end(), near);
      };
      bool emptied = true;
      for (const Cell c : channel) {
        if (c == t && !with_t) break;
        const auto m = static_cast<std::size_t>(r_.at(c));
        if (!r_.rest_connected_without(m) || !r_.route(m, parking)) {
          emptied = false;
          break;
        }
        dug.push_back({c, m});
      }
      if (emptied && finish()) return true;
      r_.restore(before);
      dug.resize(dug_before);
    }
  }
  return false;
}

// Refills `to_fill` (deepest first) from the parked modules of `dug` (first_on: that module first on that cell).
bool Repair::refill(const std::vector<Cell>& to_fill, const std::vector<Dug>& dug,
                    std::optional<std::pair<Cell, std::size_t>> first_on) {
  std::vector<std::size_t> pool;
  for (const Dug& d : dug) pool.push_back(d.module);
  const Reshaper::Snapshot before = r_.snapshot();
  for (const Cell c : to_fill) {
    if (!fill(c, first_on && c == first_on->first ? std::optional<std::size_t>(first_on->second) : std::nullopt,
              pool)) {
      r_.restore(before);
      return false;
    }
  }
  return true;
}

// Fills the empty target cell c with a parked module of the colour it wants (`first` first among them); failing
// that, a module of that colour standing on its own cell moves to c (the nearest first) and a parked one takes
// its place; failing that, any parked module (its colour then wrong on c, for a later transposition).
bool Repair::fill(Cell c, std::optional<std::size_t> first, std::vector<std::size_t>& pool) {
  const std::int32_t want = wanted_[index_of_.at(c)];
  const auto from_pool = [&](std::size_t m, Cell to) {
    if (!r_.route_to(m, to)) return false;
    pool.erase(std::find(pool.begin(), pool.end(), m));
    return true;
  };
  std::vector<std::size_t> order;
  if (first && colour_[*first] == want) order.push_back(*first);
  for (const std::size_t m : pool) {
    if (colour_[m] == want && m != first) order.push_back(m);
  }
  for (const std::size_t m : order) {
    if (from_pool(m, c)) return true;
  }
  std::vector<std::size_t> relays;
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    const std::int32_t at = r_.at(cells_[k]);
    if (at >= 0 && colour_[static_cast<std::size_t>(at)] == want && wanted_[k] == want) relays.push_back(k);
  }
  const std::size_t tried = std::min(kRelays, relays.size());
  std::partial_sort(relays.begin(), relays.begin() + static_cast<std::ptrdiff_t>(tried), relays.end(),
                    [&](std::size_t a, std::size_t b) {
                      const int da = manhattan(cells_[a], c), db = manhattan(cells_[b], c);
                      return da != db ? da < db : a < b;
                    });
  for (std::size_t i = 0; i < tried && !order.empty(); ++i) {
    const Cell h = cells_[relays[i]];
    const Reshaper::Snapshot before = r_.snapshot();
    if (!r_.route_to(static_cast<std::size_t>(r_.at(h)), c)) continue;
    for (const std::size_t p : order) {
      if (from_pool(p, h)) return true;
    }
    r_.restore(before);
  }
  for (const std::size_t m : std::vector<std::size_t>(pool)) {
    if (colour_[m] != want && from_pool(m, c)) return true;
  }
  return false;
}

// ---- entry points -----------------------------------------------------------------------------------------

Reshaper board_for(const std::vector<Cell>& cells, const std::vector<Cell>& goal) {
  Cell low = goal.front(), high = low;
  widen(low, high, cells);
  widen(low, high, goal);
  const Cell margin{2, 2, 2};
  return Reshaper(cells, low - margin, high + margin);
}

SearchOutcome repair_colours(const std::vector<Cell>& cells, const std::vector<Cell>& goal, const Colours& colours,
                             const StopFn& stop) {
  SearchOutcome out;
  for (const Cell c : goal) {
    if (std::find(cells.begin(), cells.end(), c) == cells.end()) {
      out.note = "colour repair: a goal cell is empty";
      return out;
    }
  }
  // With walks into opened cells first, then, if that finds no way, by transpositions alone.
  for (const bool walks : {true, false}) {
    Reshaper board = board_for(cells, goal);
    Repair repair(board, goal, colours.start, colours.goal);
    repair.walk_tokens(walks);
    if (repair.put_colours_right(stop)) {
      out.note = std::to_string(repair.transpositions()) + " transpositions" +
                 (walks ? " and " + std::to_string(repair.walks()) + " walks" : "") + " (" + repair.ways() + ")";
      out.moves = board.moves();
      return out;
    }
    out.note =
        "colour repair: a transposition found no legal route (" + std::to_string(repair.transpositions()) + " made)";
    if (stop && stop()) break;
  }
  return out;
}

}  // namespace mrs::planning::detail
