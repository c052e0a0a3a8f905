// SPDX-License-Identifier: BSD-3-Clause
// The scalable planner. Invariant: the structure is connected before and after every move. Each round picks a
// module that is not on a goal cell and is not an articulation point, and moves it along the surface of the
// others (breadth-first search over legal single-module moves with the others fixed) into the nearest empty
// goal cell. While it travels the others do not move, so they stay connected, and every move's target touches
// a support, so the whole stays connected too. Each such round fills one more goal cell, so there are at most
// as many rounds as start modules off the goal.
//
// When no such module can reach an empty goal cell (an empty goal cell enclosed by the structure, or every
// off-goal module holding the structure together), a module already on a goal cell that is not an articulation
// point moves into an empty goal cell instead, which moves the hole; it is taken only if a normal round is
// possible right after it, so the number of rounds stays bounded.
//
// Pair travel: one module alone crosses a flat face by slides only (a convex transition needs a pivot beside
// it), two moves per diagonal step. Two off-goal modules side by side can roll over each other instead, each
// convex transition using the partner as pivot, one move per diagonal step. After a round has picked its module,
// an off-goal neighbour is tried as partner: an A* over the pair's joint moves (the others fixed) to two empty
// goal cells, kept only when it needs fewer moves than the two modules' single trips.
//
// Labelled modules: every module has a colour (the function set of the goal module it is assigned to) and so does
// every goal cell (its goal module's function set). A module is on the goal only on a goal cell of its own colour
// and travels only to empty goal cells of its colour; since every module of a colour subsumes that colour's
// functions, any module of the colour may take any cell of the colour, and the final re-assignment stays
// function-compatible.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <queue>
#include <random>
#include <unordered_map>

#include "lattice.hpp"
#include "search.hpp"

namespace mrs::planning::detail {
namespace {

constexpr int kUnreached = std::numeric_limits<int>::max();

struct Found {
  std::size_t module = 0;
  std::vector<CellMove> path;
};

class Greedy {
public:
  Greedy(const std::vector<Cell>& start, const std::vector<Cell>& goal, const Colours& colours, std::uint64_t seed,
         const GreedyOptions& options)
      : pos_(start),
        outskirts_first_(options.outskirts_first),
        pairs_(options.pairs),
        farthest_first_(options.farthest_first),
        functional_first_(options.functional_first) {
    Cell low = start.front();
    Cell high = low;
    for (const auto* cells : {&start, &goal}) {
      for (const Cell c : *cells) {
        low = {std::min(low.x, c.x), std::min(low.y, c.y), std::min(low.z, c.z)};
        high = {std::max(high.x, c.x), std::max(high.y, c.y), std::max(high.z, c.z)};
      }
    }
    // Modules at rest sit on start or goal cells; a travelling one stays within two cells of the others.
    const Cell margin{3, 3, 3};
    grid_ = Grid(low - margin, high + margin);
    goal_ = Grid(low - margin, high + margin);
    route_ = ScratchGrid(low - margin, high + margin);
    cost_ = ScratchGrid(low - margin, high + margin);
    box_low_ = low - margin;
    box_high_ = high + margin;
    if (pairs_) free_ = ScratchGrid(box_low_, box_high_);
    for (std::size_t i = 0; i < pos_.size(); ++i) {
      grid_.set(pos_[i], static_cast<std::int32_t>(i));
      state_ ^= position_hash(i, pos_[i]);
    }
    colour_.assign(start.size(), 0);
    if (!colours.start.empty()) colour_ = colours.start;
    for (std::size_t j = 0; j < goal.size(); ++j) goal_.set(goal[j], colours.goal.empty() ? 0 : colours.goal[j]);
    goal_cells_ = goal;
    for (const std::int32_t c : colour_) {
      if (colour_count_.size() <= static_cast<std::size_t>(c)) colour_count_.resize(static_cast<std::size_t>(c) + 1, 0);
      ++colour_count_[static_cast<std::size_t>(c)];
    }
    for (const std::size_t k : colour_count_) majority_ = std::max(majority_, k);
    // One flood per colour (a module's trip is to the empty goal cells of its own colour), made on demand.
    std::size_t colours_used = colour_count_.size();
    for (const Cell c : goal) colours_used = std::max(colours_used, static_cast<std::size_t>(goal_.at(c)) + 1);
    dists_.assign(colours_used, ScratchGrid(low - margin, high + margin));
    flood_states_.assign(colours_used, std::nullopt);
    for (const Cell c : goal) {
      centre_[0] += c.x;
      centre_[1] += c.y;
      centre_[2] += c.z;
    }
    for (double& v : centre_) v /= static_cast<double>(goal.size());
    if (options.prices && !options.prices->empty() && options.prices->module.size() == pos_.size() &&
        options.prices->cell.size() == goal.size()) {
      // Prices: an empty goal cell e is seeded in the flood at -v[e] >= 0, so the flood holds, per cell, the
      // cheapest surface distance to an empty goal cell plus that cell's price; a mover m then ranks by its
      // reduced cost, flood - u[m] (greedy nearest-first alone realised a matching 1.3x the optimum's cost on
      // the 4000-module pair: it fills the near holes with whatever module is nearest).
      priced_ = true;
      offset_ = Grid(low - margin, high + margin);
      for (std::size_t j = 0; j < goal.size(); ++j) {
        offset_.set(goal[j], static_cast<std::int32_t>(std::clamp<std::int64_t>(-options.prices->cell[j], 0, 1 << 20)));
      }
      module_price_.resize(pos_.size());
      for (std::size_t m = 0; m < pos_.size(); ++m) {
        module_price_[m] = static_cast<int>(std::clamp<std::int64_t>(options.prices->module[m], 0, 1 << 20));
      }
    }
    std::mt19937_64 rng(seed);
    tie_.resize(pos_.size());
    for (auto& t : tie_) t = rng();
  }

  [[nodiscard]] std::size_t off_goal() const {
    std::size_t count = 0;
    for (std::size_t m = 0; m < pos_.size(); ++m) count += on_goal(m) ? 0 : 1;
    return count;
  }

  SearchOutcome run(const StopFn& stop) {
    SearchOutcome out;
    std::vector<CellMove> moves;
    // Rounds fill goal cells, move holes, push them out or evict blockers; a run that cycles between those
    // (seen on shapes that do not overlap, e.g. wheel into snake at 100 modules) stops as stuck.
    // Likewise the cells its searches expand: the 4000-module random polycube pair needs 4.5 M, and a
    // 100-module wheel into a snake as overlapped went on past 3 M per attempt without progress.
    const std::size_t round_limit = 20 * pos_.size() + 1000;
    const std::uint64_t expansion_limit = 5000 * std::uint64_t{pos_.size()} + 2'000'000;
    std::size_t rounds = 0;
    while (off_goal() > 0) {
      if (++rounds > round_limit || expansions_ > expansion_limit) {
        out.note = "greedy: stuck with " + std::to_string(off_goal()) + " modules off the goal after " +
                   std::to_string(rounds - 1) + " rounds and " + std::to_string(expansions_) +
                   " search expansions without reaching it";
        out.expanded = searches_;
        out.partial = std::move(moves);
        return out;
      }
      if (stop && stop()) {
        out.note = "greedy: time limit reached with " + std::to_string(off_goal()) + " modules off the goal";
        out.expanded = searches_;
        return out;
      }
      std::optional<Found> found;
      if (next_round_ && next_round_->first == state_) found = std::move(next_round_->second);
      next_round_.reset();
      if (!found) found = find_round(/*from_goal=*/false);
      if (!found && seal_guard_ && colour_count_.size() > 1) {
        seal_guard_ = false;
        found = find_round(/*from_goal=*/false);
        seal_guard_ = true;
      }
      if (!found) found = unlock();
      if (!found) {
        // Push an enclosed hole outwards, then go on with the normal rounds.
        if (auto pushes = push_hole()) {
          moves.insert(moves.end(), pushes->begin(), pushes->end());
          continue;
        }
        // Labelled deadlock (a plain module on the sense cell, the sense module on a plain cell): the blocker
        // steps off the goal onto the surface, which frees its cell for the module of that cell's colour.
        if (evictions_ < kMaxEvictions * pos_.size()) {
          if (auto out_of_way = evict()) {
            ++evictions_;
            apply(*out_of_way);
            moves.insert(moves.end(), out_of_way->path.begin(), out_of_way->path.end());
            continue;
          }
          if (auto freed = rescue()) {
            ++evictions_;
            moves.insert(moves.end(), freed->path.begin(), freed->path.end());
            continue;
          }
        }
        out.note = "greedy: stuck with " + std::to_string(off_goal()) +
                   " modules off the goal (no movable module reaches an empty goal cell)";
        out.expanded = searches_;
        out.partial = std::move(moves);
        return out;
      }
      if (pairs_) {
        if (auto pair = pair_round(*found)) {
          moves.insert(moves.end(), pair->begin(), pair->end());
          continue;
        }
      }
      apply(*found);
      moves.insert(moves.end(), found->path.begin(), found->path.end());
    }
    out.moves = std::move(moves);
    out.expanded = searches_;
    return out;
  }

private:
  void apply(const Found& f) { place(f.module, f.path.back().to); }
  void undo(const Found& f, Cell from) { place(f.module, from); }
  // Every change of the grid goes through here, keeping state_ (a hash of who is where) current.
  void place(std::size_t m, Cell to) {
    state_ ^= position_hash(m, pos_[m]);
    grid_.set(pos_[m], -1);
    grid_.set(to, static_cast<std::int32_t>(m));
    pos_[m] = to;
    state_ ^= position_hash(m, to);
  }
  std::uint64_t position_hash(std::size_t m, Cell c) const {
    std::uint64_t h = (static_cast<std::uint64_t>(m) + 1) * 0x9E3779B97F4A7C15ULL ^ graph::CellHash{}(c);
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ULL;
    return h ^ (h >> 29);
  }

  // Module m stands on a goal cell of its own colour.
  bool on_goal(std::size_t m) const { return goal_.at(pos_[m]) == colour_[m]; }
  // c is an empty goal cell that a module of `colour` may take.
  bool empty_goal_for(Cell c, std::int32_t colour) const { return goal_.at(c) == colour && !grid_.occupied(c); }

  // Labelled runs: a module of the majority colour (the plain modules) does not take the last empty face neighbour
  // of an empty goal cell of a rarer colour, which would seal that cell before its functional module arrives
  // (what dead-ended labelled random pairs at 300-1000 modules: 2-10 functional cells enclosed at the end). A
  // round that finds nothing under this rule is tried again without it, so it never stops progress.
  bool seals(Cell c, std::int32_t colour) const {
    if (!seal_guard_ || colour_count_[static_cast<std::size_t>(colour)] < majority_) return false;
    for (const Cell d : kUnit) {
      const Cell e = c + d;
      const std::int32_t wanted = goal_.at(e);
      if (wanted < 0 || wanted == colour || grid_.occupied(e)) continue;
      if (colour_count_[static_cast<std::size_t>(wanted)] >= majority_) continue;
      bool open = false;
      for (const Cell d2 : kUnit) open = open || (e + d2 != c && !grid_.occupied(e + d2));
      if (!open) return true;
    }
    return false;
  }

  // Articulation points of the module graph (face adjacency), computed once per state (a failed round and the
  // unlock that follows it, or a trial move and its undo, ask about the same state).
  const std::vector<char>& articulation() {
    if (!articulation_state_ || *articulation_state_ != state_) {
      articulation_ = compute_articulation();
      articulation_state_ = state_;
    }
    return articulation_;
  }
  // Iterative Hopcroft–Tarjan.
  std::vector<char> compute_articulation() const {
    return articulation_points(pos_.size(), [this](std::size_t v, std::size_t k) -> std::int64_t {
      return grid_.at(pos_[v] + kUnit[k]);
    });
  }


  // Clears `dist` and sets 0 on every empty goal cell: the sources of a multi-source search, returned as its queue.
  std::deque<Cell> seed_empty_goals(ScratchGrid& dist) const {
    dist.clear();
    std::deque<Cell> queue;
    for (const Cell c : goal_cells_) {
      if (grid_.occupied(c)) continue;
      dist.set(c, 0);
      queue.push_back(c);
    }
    return queue;
  }
  // An empty goal cell's price as a flood offset (0 without prices).
  [[nodiscard]] int offset_of(Cell c) const { return priced_ ? offset_.at(c) : 0; }

  // Move distance over the surface from every empty cell to the nearest empty goal cell of `colour`, all modules in place
  // (the moving module's own absence is ignored: this only ranks candidates; the exact search decides); with
  // prices, the least distance plus the goal cell's price (offset_of).
  //
  // Nearest-first rounds rank their candidates by this distance and try the nearest few, and a trip runs down
  // the flood's gradient from its mover: cells beyond the nearest candidates matter to no round. So, unless the
  // farthest trip goes first, the flood stops kFloodSlack levels after the level at which it has passed next to
  // kFloodCandidates modules of that colour off the goal (on large structures, most rounds then flood a small part
  // of the box); cells it did not reach rank as unreached, as the cells it cannot reach do. One flood per colour:
  // with a single flood from every empty goal cell, a functional module ranked by its distance to the nearest
  // plain hole, and its guided search to a cell of its own colour expanded the whole region nearer than that
  // (the labelled 4000-module pair ran into the expansion limit after 2121 rounds).
  const ScratchGrid& flood(std::int32_t colour) {
    ScratchGrid& dist_ = dists_[static_cast<std::size_t>(colour)];
    std::optional<std::uint64_t>& flood_state_ = flood_states_[static_cast<std::size_t>(colour)];
    if (flood_state_ && *flood_state_ == state_) return dist_;
    flood_state_ = state_;
    // Levels in a bucket queue: with prices the seeds start at different levels.
    dist_.clear();
    for (auto& level : levels_) level.clear();
    const auto push = [&](Cell c, int d) {
      if (levels_.size() <= static_cast<std::size_t>(d)) levels_.resize(static_cast<std::size_t>(d) + 1);
      levels_[static_cast<std::size_t>(d)].push_back(c);
    };
    for (const Cell c : goal_cells_) {
      if (grid_.occupied(c) || goal_.at(c) != colour) continue;
      dist_.set(c, offset_of(c));
      push(c, offset_of(c));
    }
    const auto occ = [&](Cell c) { return grid_.occupied(c); };
    const bool truncate = !farthest_first_;
    if (truncate && seen_near_.size() != pos_.size()) seen_near_.assign(pos_.size(), 0);
    ++near_stamp_;
    std::size_t near = 0;
    int last_level = kUnreached;
    // Levels up to last_level (set once kFloodCandidates off-goal modules have been passed), lowest first.
    for (std::size_t level = 0; level < levels_.size() && static_cast<int>(level) <= last_level; ++level) {
      for (std::size_t qi = 0; qi < levels_[level].size(); ++qi) {
        const Cell c = levels_[level][qi];
        const int d = dist_.at(c);
        if (d != static_cast<int>(level)) continue;  // reached at a lower level since it was queued
        for_each_move(c, occ, [&](Cell to, MoveKind) {
          if (!dist_.inside(to)) return;
          const int known = dist_.at(to);
          if (known >= 0 && known <= d + 1) return;
          dist_.set(to, d + 1);
          push(to, d + 1);
        });
        if (!truncate || last_level != kUnreached) continue;
        // The modules that could step onto c (a move spans at most one cell per coordinate).
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const std::int32_t w = grid_.at(c + Cell{dx, dy, dz});
              if (w < 0 || seen_near_[static_cast<std::size_t>(w)] == near_stamp_ || on_goal(static_cast<std::size_t>(w)) ||
                  colour_[static_cast<std::size_t>(w)] != colour) {
                continue;
              }
              seen_near_[static_cast<std::size_t>(w)] = near_stamp_;
              ++near;
            }
        if (near >= kFloodCandidates) last_level = d + kFloodSlack;
      }
    }
    return dist_;
  }

  // Among equally near candidates the one farthest (L1) from the goal's centre goes first, so that the outskirts
  // of the start are pulled in while the modules near the goal still have short trips left; then seeded order.
  std::uint64_t tie_key(std::size_t m) const {
    if (!outskirts_first_) return tie_[m];
    const Cell p = pos_[m];
    const double d = std::abs(p.x - centre_[0]) + std::abs(p.y - centre_[1]) + std::abs(p.z - centre_[2]);
    const auto key = static_cast<std::uint64_t>(d * 16.0);
    return (((std::uint64_t{1} << 30) - key) << 32) | (tie_[m] & 0xffffffffULL);
  }

  int score(std::size_t m) {
    const ScratchGrid& dist_ = flood(colour_[m]);
    const Cell a = pos_[m];
    const auto occ = [&](Cell c) { return c != a && grid_.occupied(c); };
    int best = kUnreached;
    for_each_move(a, occ, [&](Cell to, MoveKind) {
      const int d = dist_.at(to);
      if (d >= 0) best = std::min(best, d + 1);
    });
    return best;
  }

  // Labelled rounds go in three classes: first the blockers (modules on a goal cell of another colour, whose
  // cell another module needs), then the modules of the rarer colours (the functional modules, placed while
  // the structure is still open, before their cells can be enclosed), then the rest.
  int klass(std::size_t m) const {
    if (!functional_first_) return 0;
    if (goal_.occupied(pos_[m]) && !on_goal(m)) return 0;
    return colour_count_[static_cast<std::size_t>(colour_[m])] < majority_ ? 1 : 2;
  }

  // A module on a goal cell of another colour that is not an articulation point moves to the nearest empty cell
  // off the goal (and then travels on normally), preferring blockers of cells whose colour has an off-goal
  // module waiting.
  std::optional<Found> evict() {
    const std::vector<char> ap = articulation();
    std::vector<char> waiting;  // per colour: some module of it is off the goal
    for (std::size_t m = 0; m < pos_.size(); ++m) {
      const auto c = static_cast<std::size_t>(colour_[m]);
      if (waiting.size() <= c) waiting.resize(c + 1, 0);
      if (!on_goal(m)) waiting[c] = 1;
    }
    std::vector<std::pair<int, std::size_t>> blockers;
    for (std::size_t m = 0; m < pos_.size(); ++m) {
      if (ap[m] || on_goal(m) || !goal_.occupied(pos_[m])) continue;
      const auto cell_colour = static_cast<std::size_t>(goal_.at(pos_[m]));
      blockers.emplace_back(cell_colour < waiting.size() && waiting[cell_colour] ? 0 : 1, m);
    }
    std::sort(blockers.begin(), blockers.end());
    for (const auto& [ignored, m] : blockers) {
      auto path = route(m, [this](Cell c) { return !goal_.occupied(c) && !grid_.occupied(c); });
      if (path) return Found{m, std::move(*path)};
    }
    return std::nullopt;
  }

  // A blocker that is an articulation point cannot step aside. Another movable module steps off the goal to a
  // cell touching some third module, when that makes a blocker movable (kept applied; the caller records it).
  std::optional<Found> rescue() {
    std::vector<char> ap = articulation();
    std::vector<std::size_t> blockers;
    for (std::size_t m = 0; m < pos_.size(); ++m) {
      if (ap[m] && !on_goal(m) && goal_.occupied(pos_[m])) blockers.push_back(m);
    }
    if (blockers.empty()) return std::nullopt;
    for (const std::size_t x : blockers) {
      // Movers: the modules next to the blocker first (what hangs on it), off-goal ones first.
      std::vector<std::pair<int, std::size_t>> movers;
      for (const Cell d : kUnit) {
        const std::int32_t w = grid_.at(pos_[x] + d);
        if (w < 0 || ap[static_cast<std::size_t>(w)]) continue;
        movers.emplace_back(on_goal(static_cast<std::size_t>(w)) ? 1 : 0, static_cast<std::size_t>(w));
      }
      std::sort(movers.begin(), movers.end());
      for (const auto& mover : movers) {
        const auto y = mover.second;  // not a structured binding: clang 14 cannot capture one in the lambda below
        const auto target = [&](Cell c) {
          if (goal_.occupied(c) || grid_.occupied(c)) return false;
          for (const Cell d : kUnit) {
            const std::int32_t w = grid_.at(c + d);
            if (w >= 0 && static_cast<std::size_t>(w) != x && static_cast<std::size_t>(w) != y) return true;
          }
          return false;
        };
        auto path = route(y, target);
        if (!path) continue;
        Found f{y, std::move(*path)};
        const Cell from = pos_[y];
        apply(f);
        if (!articulation()[x]) return f;
        undo(f, from);
      }
    }
    return std::nullopt;
  }

  // Module m alone over the others to the nearest empty goal cell of its colour. With a current flood (the
  // move distance to the nearest empty goal cell with every module in place) the search is an A* guided by it:
  // the mover's own absence changes that distance only near its start, so the search runs almost straight down
  // the flood's gradient instead of visiting every cell nearer than the goal (the breadth-first search over the
  // whole surface was most of the time at 4000 modules). Without a current flood: breadth-first.
  std::optional<std::vector<CellMove>> route(std::size_t m) {
    const auto target = [this, m](Cell c) { return empty_goal_for(c, colour_[m]) && !seals(c, colour_[m]); };
    return guided_route(m, target);
  }

  // A* from module m's cell to the nearest cell with target(c), heuristic the flood distance (cells the flood
  // did not reach rank after every reached one). The heuristic is not exactly admissible for the mover (its
  // own cell is a support in the flood), so the path is near-shortest rather than shortest; it is legal either
  // way, each step generated by for_each_move with the mover absent. A mover that the flood does not reach
  // (typically in a cavity, or cut off from the empty goal cells) can still get out when its own absence opens
  // a way, which shows within a few cells of it: after kUnreachedBudget expansions that never met a flooded
  // cell the search gives up (the round takes another candidate or unlocks a hole).
  template <class Target>
  std::optional<std::vector<CellMove>> guided_route(std::size_t m, const Target& target) {
    ++searches_;
    const ScratchGrid& dist_ = flood(colour_[m]);
    const Cell a = pos_[m];
    const auto occ = [&](Cell c) { return c != a && grid_.occupied(c); };
    const auto h = [&](Cell c) {
      const int d = dist_.at(c);
      return d >= 0 ? d : kUnreachedEstimate;
    };
    route_.clear();
    cost_.clear();
    route_.set(a, kRouteRoot);
    cost_.set(a, 0);
    struct Open {
      int f;
      int g;
      Cell c;
      bool arrived;  // with prices: at target c, its price paid (f = g + offset)
      bool operator>(const Open& o) const { return f != o.f ? f > o.f : g < o.g; }
    };
    std::priority_queue<Open, std::vector<Open>, std::greater<>> open;
    open.push({h(a), 0, a, false});
    std::size_t unflooded = 0;
    while (!open.empty()) {
      const Open top = open.top();
      open.pop();
      if (cost_.at(top.c) != top.g) continue;  // a stale entry
      const Cell c = top.c;
      if (top.arrived) return path_to(a, c);
      ++expansions_;
      if (top.f >= kUnreachedEstimate && ++unflooded > kUnreachedBudget) break;
      if (c != a && target(c)) {
        // Without prices the nearest target; with them the one of least distance plus price: arriving costs the
        // target's offset, which the flood heuristic (at most the offset on a target) never overestimates.
        if (!priced_ || offset_of(c) == 0) return path_to(a, c);
        open.push({top.g + offset_of(c), top.g, c, true});  // and on through it: a pricier-to-stop cell
      }
      for_each_move(c, occ, [&](Cell to, MoveKind kind) {
        if (!grid_.inside(to)) return;
        const int g = top.g + 1;
        const std::int32_t known = cost_.at(to);
        if (known >= 0 && known <= g) return;
        cost_.set(to, g);
        route_.set(to, encode_step(to - c) * 2 + (kind == MoveKind::slide ? 0 : 1));
        open.push({g + h(to), g, to, false});
      });
    }
    return std::nullopt;
  }

  // The moves from a to c along route_'s search tree.
  std::vector<CellMove> path_to(Cell a, Cell c) const {
    std::vector<CellMove> path;
    for (Cell x = c; x != a;) {
      const std::int32_t code = route_.at(x);
      const Cell from = x - decode_step(code / 2);
      path.push_back({from, x, code % 2 == 0 ? MoveKind::slide : MoveKind::convex});
      x = from;
    }
    std::reverse(path.begin(), path.end());
    return path;
  }
  // The same to the nearest cell with target(c).
  template <class Target>
  std::optional<std::vector<CellMove>> route(std::size_t m, const Target& target) {
    ++searches_;
    const Cell a = pos_[m];
    const auto occ = [&](Cell c) { return c != a && grid_.occupied(c); };
    // Search tree in a grid reused across searches: each reached cell stores the move that reached it.
    route_.clear();
    route_.set(a, kRouteRoot);
    std::deque<Cell> queue{a};
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      ++expansions_;
      if (c != a && target(c)) return path_to(a, c);
      for_each_move(c, occ, [&](Cell to, MoveKind kind) {
        if (!grid_.inside(to) || route_.at(to) >= 0) return;
        route_.set(to, encode_step(to - c) * 2 + (kind == MoveKind::slide ? 0 : 1));
        queue.push_back(to);
      });
    }
    return std::nullopt;
  }
  // A step of at most one in each coordinate as 0..26, and back.
  static std::int32_t encode_step(Cell d) { return (d.z + 1) * 9 + (d.y + 1) * 3 + (d.x + 1); }
  static Cell decode_step(std::int32_t code) { return {code % 3 - 1, code / 3 % 3 - 1, code / 9 - 1}; }
  static constexpr std::int32_t kRouteRoot = 2 * 27;

  // One round: the best-ranked movable module (off the goal, or on it when `from_goal`) that reaches an empty
  // goal cell.
  std::optional<Found> find_round(bool from_goal) {
    struct Candidate {
      int klass;
      int score;
      std::uint64_t tie;
      std::size_t module;
      int reduced;  // with prices: score - u, the trip's cost beyond the optimal assignment's prices
    };
    std::vector<Candidate> candidates;
    // Articulation points are ruled out lazily, in rank order (movable()): the same candidates in the same order
    // as filtering first, without a pass over the whole structure in most rounds.
    for (std::size_t m = 0; m < pos_.size(); ++m) {
      if (on_goal(m) != from_goal) continue;
      const int sc = score(m);
      const int reduced = priced_ && sc != kUnreached ? sc - module_price_[m] : 0;
      candidates.push_back({klass(m), sc, tie_key(m), m, reduced});
    }
    std::sort(candidates.begin(), candidates.end(), [this](const Candidate& x, const Candidate& y) {
      if (x.klass != y.klass) return x.klass < y.klass;
      if (x.reduced != y.reduced && !farthest_first_) return x.reduced < y.reduced;
      if (x.score != y.score && farthest_first_ && x.score != kUnreached && y.score != kUnreached) {
        return x.score > y.score;
      }
      return x.score != y.score ? x.score < y.score : x.tie < y.tie;
    });
    std::size_t tried_reached = 0;
    std::size_t tried_unreached = 0;
    std::size_t searches = 0;
    // The tries are counted per class: functional modules whose cells are still out of reach (a snake's far end)
    // must not use up the round before a plain module is tried.
    int klass_now = candidates.empty() ? 0 : candidates.front().klass;
    for (const Candidate& c : candidates) {
      if (c.klass != klass_now) {
        klass_now = c.klass;
        tried_reached = 0;
        tried_unreached = 0;
      }
      if (c.score == kUnreached ? tried_unreached >= kUnreachedTries : tried_reached >= kReachedTries) continue;
      if (!movable(c.module, searches)) continue;
      ++(c.score == kUnreached ? tried_unreached : tried_reached);
      if (auto path = route(c.module)) return Found{c.module, std::move(*path)};
    }
    return std::nullopt;
  }

  // Module m is not an articulation point. Decided from the articulation pass when it is current; else locally:
  // when m's face neighbours are joined by modules inside the 3x3x3 block around m (not through m), the others
  // stay connected without it (every component of the rest holds a neighbour of m); else by a breadth-first
  // search without m, and after kLocalSearches of those in one round by the full pass. Exact either way.
  bool movable(std::size_t m, std::size_t& searches) {
    if (articulation_state_ && *articulation_state_ == state_) return articulation_[m] == 0;
    if (neighbours_joined_locally(pos_[m])) return true;
    if (++searches > kLocalSearches) return articulation()[m] == 0;
    return others_connected_without(m);
  }

  bool neighbours_joined_locally(Cell v) const {
    return detail::neighbours_joined_locally(v, [this](Cell c) { return grid_.occupied(c); });
  }

  // Are the modules other than m connected (the whole is)? Every component of the rest holds a face neighbour of
  // m, so one breadth-first search per neighbour runs, interleaved one expansion at a time: searches that meet
  // join; the answer is yes when all have joined, no when a joined group runs out of cells first. Each search
  // stops at the smaller side: a dangling branch is exhausted after its own size, and neighbours joined by a
  // short cycle meet after a few cells, instead of a pass over all modules per question.
  bool others_connected_without(std::size_t m) {
    std::array<std::size_t, 6> group{};  // union-find over the searches
    std::array<std::vector<std::size_t>, 6>& queue = bfs_queues_;
    std::array<std::size_t, 6> head{};
    std::size_t k = 0;
    if (label_.size() != pos_.size()) label_.assign(pos_.size(), 0);
    if (++label_stamp_ >= (std::numeric_limits<std::uint32_t>::max() >> 3)) {
      std::fill(label_.begin(), label_.end(), 0);
      label_stamp_ = 1;
    }
    const std::uint32_t base = label_stamp_ << 3;
    label_[m] = base | 7;
    for (const Cell d : kUnit) {
      const std::int32_t w = grid_.at(pos_[m] + d);
      if (w < 0) continue;
      queue[k].clear();
      queue[k].push_back(static_cast<std::size_t>(w));
      label_[static_cast<std::size_t>(w)] = base | static_cast<std::uint32_t>(k);
      group[k] = k;
      ++k;
    }
    if (k == 0) return pos_.size() == 1;
    const auto find = [&](std::size_t x) {
      while (group[x] != x) x = group[x] = group[group[x]];
      return x;
    };
    std::size_t groups = k;
    while (groups > 1) {
      for (std::size_t q = 0; q < k && groups > 1; ++q) {
        if (head[q] == queue[q].size()) {
          // Search q is done: its group is a component of the rest unless another search of it goes on.
          const std::size_t root = find(q);
          bool alive = false;
          for (std::size_t r = 0; r < k && !alive; ++r) alive = find(r) == root && head[r] < queue[r].size();
          if (!alive) return false;
          continue;
        }
        const std::size_t x = queue[q][head[q]++];
        for (const Cell d : kUnit) {
          const std::int32_t w = grid_.at(pos_[x] + d);
          if (w < 0) continue;
          const auto wi = static_cast<std::size_t>(w);
          const std::uint32_t l = label_[wi];
          if ((l >> 3) != label_stamp_) {
            label_[wi] = base | static_cast<std::uint32_t>(q);
            queue[q].push_back(wi);
          } else if ((l & 7) != 7) {
            const std::size_t a = find(q);
            const std::size_t b = find(l & 7);
            if (a != b) {
              group[a] = b;
              --groups;
            }
          }
        }
      }
    }
    return true;
  }

  // A module on a goal cell moves into an empty goal cell, if a normal round is possible afterwards.
  std::optional<Found> unlock() {
    std::vector<std::pair<int, std::size_t>> order;
    for (std::size_t m = 0; m < pos_.size(); ++m) {
      if (on_goal(m)) order.emplace_back(score(m), m);
    }
    std::sort(order.begin(), order.end());
    // The first kUnlockTries movable ones (articulation points ruled out lazily, as in find_round).
    std::size_t searches = 0;
    std::vector<std::size_t> movers;
    for (const auto& [ignored, m] : order) {
      if (movers.size() >= kUnlockTries) break;
      if (movable(m, searches)) movers.push_back(m);
    }
    for (const std::size_t m : movers) {
      auto path = route(m);
      if (!path) continue;
      const Found f{m, std::move(*path)};
      const Cell from = pos_[m];
      apply(f);
      std::optional<Found> next = find_round(false);
      if (next) next_round_ = std::pair{state_, std::move(*next)};
      undo(f, from);
      if (next_round_) return f;
    }
    return std::nullopt;
  }

  // The empty cells connected to the box's corner through empty cells (the box has a margin of empty cells
  // around everything): the outside, as opposed to cavities enclosed by the structure.
  Grid outside_cells() const {
    Grid outside(box_low_, box_high_);
    std::deque<Cell> queue{box_low_};
    outside.set(box_low_, 1);
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      for (const Cell d : kUnit) {
        const Cell next = c + d;
        if (grid_.index(next) < 0 || grid_.occupied(next) || outside.occupied(next)) continue;
        outside.set(next, 1);
        queue.push_back(next);
      }
    }
    return outside;
  }

  // An empty goal cell that nothing reaches (typically enclosed): the modules on a shortest chain of goal cells
  // from it to a goal cell with an empty neighbour each slide one cell back into the hole, which so travels to
  // the surface. Kept only when every push is legal (mover not an articulation point) and a normal round is
  // possible afterwards.
  std::optional<std::vector<CellMove>> push_hole() {
    const Grid outside = outside_cells();
    for (const Cell q : goal_cells_) {
      if (grid_.occupied(q)) continue;
      // Cells reachable from q through occupied goal cells, nearest first. A drain is an off-goal module met on
      // the way: pushing the chain up to it fills q and empties its cell, one goal cell more. An exit is a goal
      // cell touching the outside: pushing the hole there lets others reach it.
      // Only modules of q's colour take part: each moves onto a goal cell of that colour.
      const std::int32_t colour = goal_.at(q);
      std::unordered_map<Cell, Cell, graph::CellHash> parent{{q, q}};
      std::deque<Cell> queue{q};
      std::vector<Cell> drains;
      std::vector<Cell> exits;
      while (!queue.empty() && drains.size() < kHoleExits && parent.size() < kHoleSearch) {
        const Cell c = queue.front();
        queue.pop_front();
        bool exit = false;
        for (const Cell d : kUnit) {
          const Cell next = c + d;
          if (c != q && next != q && outside.occupied(next)) exit = true;
          if (!grid_.occupied(next) || parent.contains(next)) continue;
          const auto w = static_cast<std::size_t>(grid_.at(next));
          if (colour_[w] != colour) continue;
          parent.emplace(next, c);
          if (on_goal(w)) {
            queue.push_back(next);
          } else {
            drains.push_back(next);
          }
        }
        if (exit && exits.size() < kHoleExits) exits.push_back(c);
      }
      for (const Cell drain : drains) {
        if (auto moves = push_along(q, drain, parent, /*need_round=*/false)) return moves;
      }
      for (const Cell exit : exits) {
        if (auto moves = push_along(q, exit, parent, /*need_round=*/true)) return moves;
      }
    }
    return std::nullopt;
  }

  // Pushes the hole q to `exit` along the parent chain, each module one cell back; kept when every push is legal
  // and (if `need_round`) a normal round is possible afterwards, else undone.
  std::optional<std::vector<CellMove>> push_along(Cell q, Cell exit,
                                                  const std::unordered_map<Cell, Cell, graph::CellHash>& parent,
                                                  bool need_round) {
    std::vector<Cell> chain;  // q, c1, ..., exit
    for (Cell c = exit; c != q; c = parent.at(c)) chain.push_back(c);
    chain.push_back(q);
    std::reverse(chain.begin(), chain.end());
    std::vector<std::pair<Found, Cell>> done;
    bool ok = true;
    for (std::size_t i = 1; i < chain.size() && ok; ++i) {
      const Cell from = chain[i];
      const Cell to = chain[i - 1];
      const auto m = static_cast<std::size_t>(grid_.at(from));
      std::optional<MoveKind> kind;
      const auto occ = [&](Cell c) { return c != from && grid_.occupied(c); };
      for_each_move(from, occ, [&](Cell t, MoveKind k) {
        if (t == to) kind = k;
      });
      std::size_t searches = 0;
      if (!kind || !movable(m, searches)) {
        ok = false;
        break;
      }
      Found f{m, {CellMove{from, to, *kind}}};
      apply(f);
      done.emplace_back(std::move(f), from);
    }
    if (ok && (!need_round || find_round(false))) {
      std::vector<CellMove> moves;
      for (const auto& [f, from] : done) moves.push_back(f.path.front());
      return moves;
    }
    for (auto it = done.rbegin(); it != done.rend(); ++it) undo(it->first, it->second);
    return std::nullopt;
  }

  // --- Pair travel -------------------------------------------------------------------------------------------

  // Is the configuration without modules a and b connected (and not empty)?
  bool connected_without(std::size_t a, std::size_t b) const {
    std::size_t first = pos_.size();
    for (std::size_t m = 0; m < pos_.size() && first == pos_.size(); ++m) {
      if (m != a && m != b) first = m;
    }
    if (first == pos_.size()) return false;
    std::vector<char> seen(pos_.size(), 0);
    std::vector<std::size_t> stack{first};
    seen[first] = 1;
    std::size_t count = 1;
    while (!stack.empty()) {
      const Cell c = pos_[stack.back()];
      stack.pop_back();
      for (const Cell d : kUnit) {
        const std::int32_t w = grid_.at(c + d);
        if (w < 0) continue;
        const auto wi = static_cast<std::size_t>(w);
        if (wi == a || wi == b || seen[wi]) continue;
        seen[wi] = 1;
        ++count;
        stack.push_back(wi);
      }
    }
    return count + 2 == pos_.size();
  }

  // Free-space move distance (6 slides and 12 diagonal steps, obstacles ignored) from every cell of the box to
  // the nearest empty goal cell: an admissible, consistent heuristic for each module of a pair.
  void free_flood() {
    std::deque<Cell> queue = seed_empty_goals(free_);
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      const int d = free_.at(c);
      const auto visit = [&](Cell to) {
        if (free_.index(to) < 0 || free_.at(to) >= 0) return;
        free_.set(to, d + 1);
        queue.push_back(to);
      };
      for (const Cell u : kUnit) {
        visit(c + u);
        for (const Cell v : kUnit) {
          if (perpendicular(u, v)) visit(c + u + v);
        }
      }
    }
  }

  // The partner stays in the 26-neighbourhood of the first module: (a, b) packs as a's box index and b - a.
  [[nodiscard]] std::uint64_t pair_key(Cell a, Cell b) const {
    const Cell o = b - a;
    return static_cast<std::uint64_t>(grid_.index(a)) * 27 + static_cast<std::uint64_t>(encode_step(o));
  }

  // A* over the joint moves of modules a and b (all others fixed) until both stand on distinct empty goal cells,
  // with fewer than `budget` moves. The others R are connected without a and b (checked by the caller). A step
  // moves one module X of the pair, its partner Y staying: the move must be legal among R and Y; Y must touch R
  // (so R + Y, the configuration without X, is connected); X's target must touch R or Y (so all is connected).
  std::optional<std::vector<CellMove>> pair_route(std::size_t a, std::size_t b, std::size_t budget) {
    ++searches_;
    const Cell a0 = pos_[a];
    const Cell b0 = pos_[b];
    const auto in_rest = [&](Cell c) { return c != a0 && c != b0 && grid_.occupied(c); };
    const auto touches_rest = [&](Cell c) {
      for (const Cell d : kUnit) {
        if (in_rest(c + d)) return true;
      }
      return false;
    };
    const auto h = [&](Cell c) {
      const int v = free_.at(c);
      return v < 0 ? 1'000'000 : v;
    };
    struct Node {
      std::uint64_t parent;
      CellMove move;
      int g;
      Cell a;
      Cell b;
    };
    struct Open {
      int f;
      int g;
      std::uint64_t key;
      bool operator>(const Open& o) const { return f != o.f ? f > o.f : g < o.g; }
    };
    std::unordered_map<std::uint64_t, Node> nodes;
    std::priority_queue<Open, std::vector<Open>, std::greater<>> open;
    const std::uint64_t root = pair_key(a0, b0);
    nodes.emplace(root, Node{root, CellMove{a0, a0, MoveKind::slide}, 0, a0, b0});
    open.push({h(a0) + h(b0), 0, root});
    std::size_t expanded = 0;
    while (!open.empty()) {
      const Open top = open.top();
      open.pop();
      if (static_cast<std::size_t>(top.f) >= budget) return std::nullopt;
      const Node node = nodes.at(top.key);
      if (node.g != top.g) continue;  // a stale entry
      if (node.a != node.b && empty_goal_for(node.a, colour_[a]) && empty_goal_for(node.b, colour_[b])) {
        std::vector<CellMove> path;
        for (std::uint64_t k = top.key; k != root;) {
          const Node& n = nodes.at(k);
          path.push_back(n.move);
          k = n.parent;
        }
        std::reverse(path.begin(), path.end());
        return path;
      }
      if (++expanded > kPairExpansions) return std::nullopt;
      for (int which = 0; which < 2; ++which) {
        const Cell x = which == 0 ? node.a : node.b;
        const Cell y = which == 0 ? node.b : node.a;
        if (!touches_rest(y)) continue;
        const auto occ = [&](Cell c) { return c == y || in_rest(c); };
        for_each_move(x, occ, [&](Cell to, MoveKind kind) {
          if (grid_.index(to) < 0) return;
          const Cell o = to - y;
          if (std::max({std::abs(o.x), std::abs(o.y), std::abs(o.z)}) > 1) return;
          if (!touches_rest(to) && std::abs(o.x) + std::abs(o.y) + std::abs(o.z) != 1) return;
          const Cell na = which == 0 ? to : node.a;
          const Cell nb = which == 0 ? node.b : to;
          const std::uint64_t key = pair_key(na, nb);
          const int g = node.g + 1;
          const auto it = nodes.find(key);
          if (it != nodes.end() && it->second.g <= g) return;
          nodes.insert_or_assign(key, Node{top.key, CellMove{x, to, kind}, g, na, nb});
          open.push({g + h(na) + h(nb), g, key});
        });
      }
    }
    return std::nullopt;
  }

  // After a round picked `single` (module and path), tries its off-goal neighbours as travel partners: a pair
  // plan is taken when it fills two goal cells in fewer moves than `single` followed by the partner's own trip.
  std::optional<std::vector<CellMove>> pair_round(const Found& single) {
    const std::size_t a = single.module;
    const Cell a0 = pos_[a];
    std::vector<std::pair<int, std::size_t>> partners;
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const std::int32_t w = grid_.at(a0 + Cell{dx, dy, dz});
          if (w < 0 || static_cast<std::size_t>(w) == a) continue;
          const auto b = static_cast<std::size_t>(w);
          if (on_goal(b)) continue;
          const int d = flood(colour_[b]).at(pos_[b]);
          partners.emplace_back(d < 0 ? kUnreached : d, b);
        }
      }
    }
    if (partners.empty()) return std::nullopt;
    std::sort(partners.begin(), partners.end());
    bool flooded = false;
    std::size_t tried = 0;
    for (const auto& [ignored, b] : partners) {
      if (tried >= kPairPartners) break;
      if (!connected_without(a, b)) continue;
      ++tried;
      // The two single trips: a's, then b's with a in place (b must then be movable).
      const Cell from = pos_[a];
      apply(single);
      std::optional<std::vector<CellMove>> second;
      if (!articulation()[b]) second = route(b);
      undo(single, from);
      const std::size_t budget = single.path.size() + (second ? second->size() : single.path.size() * 2 + 8);
      if (!flooded) {
        free_flood();
        flooded = true;
      }
      auto path = pair_route(a, b, budget);
      if (!path) continue;
      const Cell fa = pos_[a];
      const Cell fb = pos_[b];
      Cell ea = fa;
      Cell eb = fb;
      for (const CellMove& m : *path) (m.from == ea ? ea : eb) = m.to;
      // Through a free cell: ea may be b's cell and eb a's.
      const Cell parked = box_low_;
      place(a, parked);
      place(b, eb);
      place(a, ea);
      return path;
    }
    return std::nullopt;
  }

  static constexpr int kUnreachedEstimate = 1 << 20;
  static constexpr std::size_t kUnreachedBudget = 512;
  static constexpr std::size_t kMaxEvictions = 4;  // per module, over the whole run
  static constexpr std::size_t kReachedTries = 8;
  static constexpr std::size_t kLocalSearches = 8;
  static constexpr std::size_t kFloodCandidates = 64;
  static constexpr int kFloodSlack = 2;  // per round, before the full articulation pass
  static constexpr std::size_t kUnreachedTries = 2;
  static constexpr std::size_t kUnlockTries = 24;
  static constexpr std::size_t kHoleExits = 16;
  static constexpr std::size_t kHoleSearch = 4096;
  static constexpr std::size_t kPairPartners = 4;
  static constexpr std::size_t kPairExpansions = 50'000;

  std::vector<Cell> pos_;
  std::vector<std::int32_t> colour_;  // per module
  std::vector<std::size_t> colour_count_;  // modules per colour
  std::size_t majority_ = 0;               // the largest colour's count
  bool seal_guard_ = true;                 // seals() holds plain modules back (off for one retried round)
  std::vector<Cell> goal_cells_;
  Grid grid_;
  Grid goal_;
  std::vector<ScratchGrid> dists_;  // per colour: flood(colour)'s distances
  std::vector<std::uint64_t> tie_;
  bool outskirts_first_ = true;
  bool pairs_ = false;
  bool farthest_first_ = false;
  bool functional_first_ = true;
  ScratchGrid route_;  // route()'s search tree
  ScratchGrid cost_;   // guided_route()'s path costs
  std::uint64_t state_ = 0;                          // XOR of position_hash over all modules
  std::vector<std::optional<std::uint64_t>> flood_states_;  // per colour: the state its flood belongs to
  std::optional<std::uint64_t> articulation_state_;  // the state articulation_ belongs to
  std::vector<char> articulation_;
  std::optional<std::pair<std::uint64_t, Found>> next_round_;  // a round found by unlock(), for its state
  ScratchGrid free_;   // free_flood()'s distances (pair travel only)
  std::vector<std::vector<Cell>> levels_;  // flood()'s bucket queue
  bool priced_ = false;                    // the optimal assignment's prices guide the rounds
  Grid offset_;                            // per goal cell: -v, its price as a flood offset
  std::vector<int> module_price_;          // per module: u
  Cell box_low_;
  Cell box_high_;
  std::array<double, 3> centre_{0.0, 0.0, 0.0};
  std::uint64_t searches_ = 0;
  std::uint64_t expansions_ = 0;  // cells expanded by the single-module searches, over the run
  std::size_t evictions_ = 0;
  std::vector<std::uint32_t> label_;  // others_connected_without(): search per module, by stamp
  std::uint32_t label_stamp_ = 0;
  std::array<std::vector<std::size_t>, 6> bfs_queues_;
  std::vector<std::uint32_t> seen_near_;  // flood(): modules off the goal passed, by stamp
  std::uint32_t near_stamp_ = 0;
};

}  // namespace

SearchOutcome greedy_search(const std::vector<Cell>& start, const std::vector<Cell>& goal, const Colours& colours,
                            std::uint64_t seed, const StopFn& stop, const GreedyOptions& options) {
  if (start.empty()) return SearchOutcome{std::vector<CellMove>{}, 0, "", "", {}};
  Greedy greedy(start, goal, colours, seed, options);
  return greedy.run(stop);
}

}  // namespace mrs::planning::detail
