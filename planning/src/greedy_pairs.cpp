// SPDX-License-Identifier: BSD-3-Clause
// Pair travel (greedy_state.hpp): two neighbouring off-goal modules rolling over each other, one move per
// diagonal step, kept when cheaper than their two single trips.
#include "greedy_state.hpp"

namespace mrs::planning::detail {

void Greedy::free_flood() {
  free_budget_ = std::numeric_limits<std::size_t>::max();  // free_distance()'s memo is stale
  near_goals_.clear();
  for (const std::vector<Cell>& cells : empty_goals_) near_goals_.insert(near_goals_.end(), cells.begin(), cells.end());
}

int Greedy::free_distance(Cell c, Cell from, std::size_t budget) {
  if (free_from_ != from || free_budget_ != budget) {
    free_.clear();
    free_from_ = from;
    free_budget_ = budget;
    in_reach_.clear();
    for (const Cell e : near_goals_) {
      const int key = move_distance(from, e) + pair_price(e);
      if (static_cast<std::size_t>(key) <= budget + 1) in_reach_.emplace_back(key, e);
    }
    std::sort(in_reach_.begin(), in_reach_.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  }
  const int known = free_.at(c);
  if (known >= 0) return known;
  // move_distance is a metric: from c, e's estimate is at least its key (from `from`) less r, so the goals in key
  // order stop mattering once that reaches the best (the same least value as a pass over all of them, which was
  // 9 % of the 4000-module pair's time).
  const int r = move_distance(from, c);
  int best = kFar;
  for (const auto& [key, e] : in_reach_) {
    if (key - r >= best) break;
    best = std::min(best, move_distance(c, e) + pair_price(e));
  }
  free_.set(c, best);
  return best;
}

std::optional<std::vector<CellMove>> Greedy::pair_route(std::size_t a, std::size_t b, std::size_t budget) {
  ++searches_;
  const Cell a0 = pos_[a];
  const Cell b0 = pos_[b];
  const auto in_rest = [&](Cell c) { return c != a0 && c != b0 && grid_.occupied(c); };
  // The block bit of offset o, when o is one of the 26 around a cell.
  const auto near_bit = [](Cell o) {
    const bool near = std::max({std::abs(o.x), std::abs(o.y), std::abs(o.z)}) <= 1;
    return near ? std::uint32_t{1} << moves::block_bit(o) : std::uint32_t{0};
  };
  // The others R around c as occupied_mask() reads them: from masks_ (one read; a and b cleared) when indexed_.
  const auto rest_mask = [&](Cell c) {
    if (!indexed_) return occupied_mask(c, in_rest);
    return masks_[static_cast<std::size_t>(padded_.index(c))] & ~near_bit(a0 - c) & ~near_bit(b0 - c);
  };
  std::uint32_t face_bits = 0;
  for (const int bit : moves::kTable.face) face_bits |= std::uint32_t{1} << bit;
  const auto touches_rest = [&](Cell c) { return (rest_mask(c) & face_bits) != 0; };
  const auto h = [&](Cell c) { return free_distance(c, a0, budget); };
  struct Node {
    std::int32_t parent;  // index in nodes
    CellMove move;
    int g;
    Cell a;
    Cell b;
    int ha;  // h(a), h(b)
    int hb;
  };
  struct Open {
    int f;
    int g;
    std::int32_t node;
    bool arrived;  // long pairs: both on empty goal cells, their prices paid (f = g + prices)
    bool operator>(const Open& o) const { return f != o.f ? f > o.f : g < o.g; }
  };
  std::vector<Node> nodes;
  pair_index_.clear();
  std::priority_queue<Open, std::vector<Open>, std::greater<>> open;
  nodes.push_back(Node{-1, CellMove{a0, a0, MoveKind::slide}, 0, a0, b0, h(a0), h(b0)});
  pair_index_.set(pair_key(a0, b0), 0);
  open.push({nodes[0].ha + nodes[0].hb, 0, 0, false});
  std::size_t expanded = 0;
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    if (static_cast<std::size_t>(top.f) >= budget) return std::nullopt;
    const Node node = nodes[static_cast<std::size_t>(top.node)];
    if (node.g != top.g) continue;  // a stale entry
    const bool at_goal = node.a != node.b && empty_goal_for(node.a, colour_[a]) && empty_goal_for(node.b, colour_[b]);
    const int prices = at_goal ? pair_price(node.a) + pair_price(node.b) : 0;
    if (at_goal && prices > 0 && !top.arrived) {
      // Arriving costs the two cells' prices (as a priced single trip's A*): and on through them.
      open.push({top.g + prices, top.g, top.node, true});
    }
    if (at_goal && (prices == 0 || top.arrived)) {
      std::vector<CellMove> path;
      for (std::int32_t k = top.node; k != 0;) {
        const Node& n = nodes[static_cast<std::size_t>(k)];
        path.push_back(n.move);
        k = n.parent;
      }
      std::reverse(path.begin(), path.end());
      return path;
    }
    if (top.arrived) continue;  // its node was expanded when it was first popped
    if (++expanded > (long_pairs_ ? kLongPairExpansions : kPairExpansions)) return std::nullopt;
    for (int which = 0; which < 2; ++which) {
      const Cell x = which == 0 ? node.a : node.b;
      const Cell y = which == 0 ? node.b : node.a;
      if (!touches_rest(y)) continue;
      // (As for_each_move() with R and y occupied, in the same order.)
      for_each_move_of_mask(rest_mask(x) | near_bit(y - x), [&](std::size_t i, int j) {
        const Cell to = j < 0 ? x + kUnit[i] : x + moves::kTable.perpendicular[i][static_cast<std::size_t>(j)].step;
        const MoveKind kind = j < 0 ? MoveKind::slide : MoveKind::convex;
        if (grid_.index(to) < 0) return;
        const Cell o = to - y;
        if (std::max({std::abs(o.x), std::abs(o.y), std::abs(o.z)}) > 1) return;
        if (!touches_rest(to) && std::abs(o.x) + std::abs(o.y) + std::abs(o.z) != 1) return;
        const Cell na = which == 0 ? to : node.a;
        const Cell nb = which == 0 ? node.b : to;
        const std::uint64_t key = pair_key(na, nb);
        const int g = node.g + 1;
        std::int32_t at = pair_index_.find(key);
        if (at >= 0 && nodes[static_cast<std::size_t>(at)].g <= g) return;
        const int h_to = h(to);  // (the partner's stays)
        const Node reached{
            top.node, CellMove{x, to, kind}, g, na, nb, which == 0 ? h_to : node.ha, which == 0 ? node.hb : h_to};
        if (at >= 0) {
          nodes[static_cast<std::size_t>(at)] = reached;
        } else {
          at = static_cast<std::int32_t>(nodes.size());
          nodes.push_back(reached);
          pair_index_.set(key, at);
        }
        open.push({g + reached.ha + reached.hb, g, at, false});
      });
    }
  }
  return std::nullopt;
}

std::optional<std::vector<CellMove>> Greedy::pair_round(const Found& single) {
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
        if (long_pairs_) {
          // Long pairs: the neighbour nearest the first's target, which the two can travel towards together.
          partners.emplace_back(move_distance(pos_[b], single.path.back().to), b);
          continue;
        }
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
    if (tried >= (long_pairs_ ? kLongPairPartners : kPairPartners)) break;
    if (!others_connected_without(a, b)) continue;
    ++tried;
    // The two single trips: a's, then b's with a in place (b must then be movable).
    const Cell from = pos_[a];
    apply(single);
    std::optional<std::vector<CellMove>> second;
    // (b movable: by the local search, not the full articulation pass, 7 % of the 4000-module pair's time.)
    if (others_connected_without(b)) second = route(b);
    undo(single, from);
    const std::size_t single_cost = single.path.size() + static_cast<std::size_t>(pair_price(single.path.back().to));
    const std::size_t budget =
        single_cost + (second ? second->size() + static_cast<std::size_t>(pair_price(second->back().to))
                              : single.path.size() * 2 + 8);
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

}  // namespace mrs::planning::detail
