// SPDX-License-Identifier: BSD-3-Clause
// In-place compaction into an xyz-monotone shape (planning/README.md, "Compaction"). The method, after Kostitsyna
// et al. (SWAT 2024; in 2D "Compacting squares", SWAT 2022), as we understand it: the modules gather towards the
// low corner of the bounding box, never leaving it, by local steps that each lower a potential; the potential
// weighs height most (a module falls before it moves sideways), then depth, then width:
//   φ(x, y, z) = w · (x + 2y + 4z),  w = 5 above the second layer, 4 on it, 3 / 2 / 1 in the bottom layer by row,
// coordinates relative to the box's low corner. The sum of φ over the modules is proportional to the sum of their
// coordinates, and every step lowers it by at least one, so the number of steps is at most that sum: work
// proportional to the sum of coordinates, as the paper proves for its moves.
// A step is, for the module of highest φ that has one, the cheapest of:
//  1. a single move (a slide or convex transition, the rest connected without the mover) to a cell of lower φ in
//     the box, the lowest such cell;
//  2. a chain move: a face neighbour q of p, on a cell of lower φ, steps aside to a cell t of lower φ than p's
//     (q's own move legal), then p takes q's old cell (legal in the new configuration): two moves, the net change
//     φ(t) − φ(p) < 0. This is the paper's move of a pillar's foot under its neighbour, in general form: a module
//     that cannot leave (it holds the shape together, or nothing supports its way down) is replaced by one that can;
//  3. a route: the module travels alone (breadth-first over legal moves, the others fixed) to the nearest cell of
//     lower φ in the box (where the paper has long-range operations: a pillar shoved, a low component cleared).
// The gathering stops as soon as the shape is xyz-monotone. Should no step exist before that (about 4 % of random
// polycubes and trees up to 120 modules: our steps never raise the potential, the paper's pillar shoves do on
// the way), the plain descent of complete.cpp (towards the corner by x + y + z) finishes it, and the note says so.
#include "compaction.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

#include "complete.hpp"
#include "lattice.hpp"
#include "reshaper.hpp"

namespace mrs::planning::detail {
namespace {

constexpr std::int32_t kEmpty = -1;
const Cell kOne{1, 1, 1};

std::int64_t potential(Cell c, Cell low) {
  const std::int64_t x = c.x - low.x, y = c.y - low.y, z = c.z - low.z;
  const std::int64_t weight = z > 1 ? 5 : z == 1 ? 4 : y > 1 ? 3 : y == 1 ? 2 : 1;
  return weight * (x + 2 * y + 4 * z);
}

// Occupancy as a mover sees it: every module but the one on `mover`.
struct Others {
  const Grid* grid;
  Cell mover;
  bool operator()(Cell c) const { return c != mover && grid->occupied(c); }
};

constexpr std::int64_t kOff = std::numeric_limits<std::int64_t>::max();

// The modules on a dense grid over the box and one cell around it (routes may pass there; steps end inside, on
// cells of finite potential).
class Gatherer {
 public:
  // potential(c) for every cell c of the box [low, high]; a route from a cell of potential at least `enter` ends
  // below `enter` (the goal's cells, when the gathering has a goal), other routes below the mover's potential.
  template <class Potential>
  Gatherer(const std::vector<Cell>& cells, Cell low, Cell high, const Potential& potential, std::int64_t enter = kOff)
      : pos_(cells), grid_(low - kOne, high + kOne), scratch_(low - kOne, high + kOne), enter_(enter) {
    for (std::size_t i = 0; i < pos_.size(); ++i) grid_.set(pos_[i], static_cast<std::int32_t>(i));
    const Cell a = low - kOne, b = high + kOne;
    phi_.assign(static_cast<std::size_t>(b.x - a.x + 1) * static_cast<std::size_t>(b.y - a.y + 1) *
                    static_cast<std::size_t>(b.z - a.z + 1),
                kOff);
    for (int z = low.z; z <= high.z; ++z)
      for (int y = low.y; y <= high.y; ++y)
        for (int x = low.x; x <= high.x; ++x)
          phi_[static_cast<std::size_t>(grid_.index({x, y, z}))] = potential(Cell{x, y, z});
  }

  [[nodiscard]] const std::vector<CellMove>& moves() const { return moves_; }
  [[nodiscard]] const std::vector<Cell>& cells() const { return pos_; }
  [[nodiscard]] std::int64_t phi(Cell c) const {
    const std::int64_t i = grid_.index(c);
    return i < 0 ? kOff : phi_[static_cast<std::size_t>(i)];
  }
  [[nodiscard]] std::int64_t total() const {
    std::int64_t sum = 0;
    for (const Cell c : pos_) sum += phi(c);
    return sum;
  }

  // xyz-monotone relative to the shape's own low corner (as xyz_monotone() in complete.cpp).
  [[nodiscard]] bool monotone() const {
    Cell low = pos_.front();
    for (const Cell c : pos_) low = {std::min(low.x, c.x), std::min(low.y, c.y), std::min(low.z, c.z)};
    return std::all_of(pos_.begin(), pos_.end(), [&](Cell c) {
      return (c.x == low.x || grid_.occupied(c - Cell{1, 0, 0})) &&
             (c.y == low.y || grid_.occupied(c - Cell{0, 1, 0})) && (c.z == low.z || grid_.occupied(c - Cell{0, 0, 1}));
    });
  }

  // The modules by falling φ (ties by index): the paper's order, the highest module first.
  [[nodiscard]] std::vector<std::size_t> order() const {
    std::vector<std::size_t> order(pos_.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const std::int64_t pa = phi(pos_[a]), pb = phi(pos_[b]);
      return pa != pb ? pa > pb : a < b;
    });
    return order;
  }

  [[nodiscard]] Others others(Cell mover) const { return {&grid_, mover}; }

  [[nodiscard]] std::vector<char> articulation() const {
    return articulation_points(
        pos_.size(), [&](std::size_t v, std::size_t k) -> std::int64_t { return grid_.at(pos_[v] + kUnit[k]); });
  }

  // The first module in `order` (not an articulation point) with a single move to a cell of lower potential
  // moves there, to the lowest such cell; with `falls`, only moves that lower the module (z) count.
  bool single(const std::vector<std::size_t>& order, const std::vector<char>& ap, bool falls = false) {
    for (const std::size_t m : order) {
      if (ap[m]) continue;
      const Cell from = pos_[m];
      std::int64_t best = phi(from);
      Cell target = from;
      MoveKind how = MoveKind::slide;
      for_each_move(from, others(from), [&](Cell to, MoveKind kind) {
        if ((!falls || to.z < from.z) && in_box(to) && phi(to) < best) {
          best = phi(to);
          target = to;
          how = kind;
        }
      });
      if (target != from) {
        apply(m, target, how);
        return true;
      }
    }
    return false;
  }

  bool chain(const std::vector<std::size_t>& order, const std::vector<char>& ap) {
    for (const std::size_t p : order) {
      const Cell head = pos_[p];
      const std::int64_t own = phi(head);
      for (const Cell d : kUnit) {
        const Cell s = head + d;
        const std::int32_t q = grid_.at(s);
        if (q < 0 || ap[static_cast<std::size_t>(q)] || phi(s) >= own) continue;
        if (chain_through(p, static_cast<std::size_t>(q), own)) return true;
      }
    }
    return false;
  }

  bool route(const std::vector<std::size_t>& order, const std::vector<char>& ap) {
    for (const std::size_t m : order) {
      if (!ap[m] && phi(pos_[m]) > 0 && route_lower(m)) return true;
    }
    return false;
  }

 private:
  [[nodiscard]] bool in_box(Cell c) const { return phi(c) != kOff; }
  [[nodiscard]] bool in_grid(Cell c) const { return grid_.index(c) >= 0; }

  void apply(std::size_t m, Cell to, MoveKind kind) {
    moves_.push_back({pos_[m], to, kind});
    grid_.set(pos_[m], kEmpty);
    grid_.set(to, static_cast<std::int32_t>(m));
    pos_[m] = to;
  }
  void undo_last(std::size_t m) {
    const CellMove last = moves_.back();
    moves_.pop_back();
    grid_.set(last.to, kEmpty);
    grid_.set(last.from, static_cast<std::int32_t>(m));
    pos_[m] = last.from;
  }

  // True when the modules other than m are face-connected (a local test first, then a flood).
  [[nodiscard]] bool connected_without(std::size_t m) const {
    if (neighbours_joined_locally(pos_[m], others(pos_[m]))) return true;
    const std::vector<char> seen = modules_reached_without(pos_, grid_, m, m == 0 ? 1 : 0);
    return static_cast<std::size_t>(std::count(seen.begin(), seen.end(), char{1})) + 1 == pos_.size();
  }

  // Module q (beside p, not an articulation point) steps to a cell of lower φ than p's, then p takes q's cell.
  bool chain_through(std::size_t p, std::size_t q, std::int64_t own) {
    const Cell s = pos_[q];
    std::vector<std::pair<Cell, MoveKind>> aside;
    for_each_move(s, others(s), [&](Cell to, MoveKind kind) {
      if (in_box(to) && phi(to) < own) aside.emplace_back(to, kind);
    });
    std::stable_sort(aside.begin(), aside.end(),
                     [&](const auto& a, const auto& b) { return phi(a.first) < phi(b.first); });
    for (const auto& [t, kind] : aside) {
      apply(q, t, kind);
      std::optional<MoveKind> in;
      for_each_move(pos_[p], others(pos_[p]), [&](Cell to, MoveKind k) {
        if (to == s) in = k;
      });
      if (in && connected_without(p)) {
        apply(p, s, *in);
        return true;
      }
      undo_last(q);
    }
    return false;
  }

  // Module m (not an articulation point) travels to the nearest cell (in moves) of lower φ in the box.
  bool route_lower(std::size_t m) {
    const Cell from = pos_[m];
    const std::int64_t own = phi(from);
    const std::int64_t below = own >= enter_ ? enter_ : own;
    const std::optional<std::vector<CellMove>> path = shortest_route(
        from, others(from), scratch_, [&](Cell c) { return in_grid(c); },
        [&](Cell c) { return in_box(c) && phi(c) < below; });
    if (!path) return false;
    for (const CellMove& step : *path) apply(m, step.to, step.kind);
    return true;
  }

  std::vector<Cell> pos_;
  Grid grid_;
  ScratchGrid scratch_;
  std::vector<std::int64_t> phi_;
  std::int64_t enter_ = kOff;
  std::vector<CellMove> moves_;
};

// One step of a gathering, counted: the highest module's single move (with `falls_first`, one that lowers it before
// any level move), else a chain move, else a route; false when no step lowers the potential.
bool take_step(Gatherer& g, GatherCounts& count, bool falls_first) {
  const std::vector<std::size_t> order = g.order();
  const std::vector<char> ap = g.articulation();
  if ((falls_first && g.single(order, ap, true)) || g.single(order, ap)) {
    ++count.single;
  } else if (g.chain(order, ap)) {
    ++count.chain;
  } else if (g.route(order, ap)) {
    ++count.routed;
  } else {
    return false;
  }
  return true;
}

}  // namespace

SearchOutcome compact_gather(const std::vector<Cell>& cells, const StopFn& stop, GatherCounts* counts) {
  SearchOutcome out;
  GatherCounts local;
  GatherCounts& count = counts ? *counts : local;
  count = {};
  if (cells.size() < 2) {
    out.moves = std::vector<CellMove>{};
    out.note = "xyz-monotone";
    return out;
  }
  Cell low = cells.front(), high = low;
  widen(low, high, cells);
  Gatherer g(cells, low, high, [low](Cell c) { return potential(c, low); });
  // Every step lowers the total by at least one: a bound on the steps by construction.
  const std::int64_t steps = g.total() + 1;
  for (std::int64_t step = 0; step < steps && !g.monotone(); ++step) {
    if (stop && stop()) {
      out.note = "compaction: time limit reached";
      return out;
    }
    if (!take_step(g, count, false)) break;
  }
  std::vector<CellMove> moves = g.moves();
  if (!g.monotone()) {
    // Stuck off monotone (no step lowers φ): the plain descent (towards the same corner) finishes it.
    const SearchOutcome rest = compact_monotone(g.cells(), stop);
    if (!rest.moves) {
      out.note = rest.note;
      return out;
    }
    count.descent = rest.moves->size();
    moves.insert(moves.end(), rest.moves->begin(), rest.moves->end());
  }
  const std::vector<Cell> end = replay(cells, moves);
  out.note = std::string(xyz_monotone(end) ? "xyz-monotone" : "not xyz-monotone (no module could go lower)") + ": " +
             std::to_string(count.single) + " single moves, " + std::to_string(count.chain) + " chain moves, " +
             std::to_string(count.routed) + " routes, " + std::to_string(count.descent) + " moves of the descent";
  out.moves = std::move(moves);
  return out;
}

namespace {

// Move distance (slides and convex transitions, obstacles ignored) from every cell of [low, high] to the nearest
// of `goal`: breadth-first over the 18 offsets of one move (the 6 faces, the 12 edges), whose path lengths are
// exactly move_distance (each step changes at most two coordinates by one).
ScratchGrid distance_to(const std::vector<Cell>& goal, Cell low, Cell high) {
  ScratchGrid dist(low, high);
  std::vector<Cell> queue;
  for (const Cell c : goal) {
    if (dist.at(c) >= 0) continue;
    dist.set(c, 0);
    queue.push_back(c);
  }
  std::vector<Cell> offsets;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int l1 = std::abs(dx) + std::abs(dy) + std::abs(dz);
        if (l1 == 1 || l1 == 2) offsets.push_back({dx, dy, dz});
      }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell c = queue[head];
    for (const Cell d : offsets) {
      const Cell o = c + d;
      if (dist.index(o) < 0 || dist.at(o) >= 0) continue;
      dist.set(o, dist.at(c) + 1);
      queue.push_back(o);
    }
  }
  return dist;
}

}  // namespace

SearchOutcome gather_into(const std::vector<Cell>& cells, const std::vector<Cell>& goal, const StopFn& stop,
                          std::size_t max_moves, GatherCounts* counts) {
  SearchOutcome out;
  out.by = "gather";
  GatherCounts local;
  GatherCounts& count = counts ? *counts : local;
  count = {};
  Cell low = cells.front(), high = low;
  widen(low, high, cells);
  widen(low, high, goal);
  const auto volume = static_cast<std::size_t>(high.x - low.x + 1) * static_cast<std::size_t>(high.y - low.y + 1) *
                      static_cast<std::size_t>(high.z - low.z + 1);
  if (volume > kGatherVolume) {
    out.note = "gather: the pair's box holds " + std::to_string(volume) + " cells (more than " +
               std::to_string(kGatherVolume) + ")";
    return out;
  }
  Grid in_goal(low, high);
  for (const Cell c : goal) in_goal.set(c, 0);
  // The goal's cells below every other: potential() there; elsewhere above the goal's highest, by the move
  // distance to the goal first, then potential().
  std::int64_t top = 0;
  for (const Cell c : goal) top = std::max(top, potential(c, low));
  const std::int64_t span = potential(high, low) + 1;
  const ScratchGrid dist = distance_to(goal, low, high);
  const std::int64_t enter = top + 1;
  Gatherer g(
      cells, low, high,
      [&](Cell c) { return in_goal.occupied(c) ? potential(c, low) : enter + dist.at(c) * span + potential(c, low); },
      enter);
  std::size_t off = 0;
  const auto placed = [&] {
    off = static_cast<std::size_t>(
        std::count_if(g.cells().begin(), g.cells().end(), [&](Cell c) { return !in_goal.occupied(c); }));
    return off == 0;
  };
  const std::int64_t steps = g.total() + 1;
  for (std::int64_t step = 0; step < steps && !placed() && g.moves().size() < max_moves; ++step) {
    if (stop && stop()) {
      out.note = "gather: time limit reached";
      return out;
    }
    if (!take_step(g, count, true)) break;
  }
  out.note = std::to_string(count.single) + " single moves, " + std::to_string(count.chain) + " chain moves, " +
             std::to_string(count.routed) + " routes";
  if (off > 0) {
    out.note = "gather: " + std::to_string(off) + " modules off the goal after " + std::to_string(g.moves().size()) +
               " moves (" + (g.moves().size() >= max_moves ? "the move cap" : "no step lowers the potential") + "; " +
               out.note + ")";
    out.partial = g.moves();
    return out;
  }
  out.moves = g.moves();
  return out;
}

}  // namespace mrs::planning::detail
