// SPDX-License-Identifier: BSD-3-Clause
// The greedy planner's rounds (greedy_state.hpp): the per-colour floods, candidate scores, the articulation
// tests and the single-module routes that fill one more goal cell per round.
#include "greedy_state.hpp"

namespace mrs::planning::detail {

const std::vector<char>& Greedy::articulation() {
  if (!articulation_state_ || *articulation_state_ != state_) {
    articulation_ = compute_articulation();
    articulation_state_ = state_;
  }
  return articulation_;
}

std::vector<char> Greedy::compute_articulation() const {
  if (indexed_) {
    return articulation_points(pos_.size(), [this](std::size_t v, std::size_t k) -> std::int64_t {
      return padded_.at_index(pos_index_[v] + face_step_[k]);
    });
  }
  return articulation_points(
      pos_.size(), [this](std::size_t v, std::size_t k) -> std::int64_t { return grid_.at(pos_[v] + kUnit[k]); });
}

std::deque<Cell> Greedy::seed_empty_goals(ScratchGrid& dist) const {
  dist.clear();
  std::deque<Cell> queue;
  for (const Cell c : goal_cells_) {
    if (grid_.occupied(c)) continue;
    dist.set(c, 0);
    queue.push_back(c);
  }
  return queue;
}

const ScratchGrid& Greedy::flood(std::int32_t colour) {
  const auto k = static_cast<std::size_t>(colour);
  ScratchGrid& dist = dists_[k];
  std::optional<std::uint64_t>& flood_state = flood_states_[k];
  if (flood_state && *flood_state == state_) return dist;
  // The flood before is kept as the spare: a trial move and its undo (unlock(), pair_round()) come back to it.
  std::swap(dist, spare_dists_[k]);
  std::swap(flood_state, spare_states_[k]);
  if (flood_state && *flood_state == state_) return dist;
  flood_state = state_;
  dist.clear();
  if (indexed_) {
    flood_by(IndexWalk{*this}, dist, index_levels_, colour);
  } else {
    flood_by(CellWalk{*this}, dist, levels_, colour);
  }
  return dist;
}

template <class Walk>
void Greedy::flood_by(const Walk& walk, ScratchGrid& dist, std::vector<std::vector<typename Walk::Key>>& levels,
                      std::int32_t colour) {
  using Key = typename Walk::Key;
  // Levels in a bucket queue: with prices the seeds start at different levels.
  for (auto& level : levels) level.clear();
  const auto push = [&](Key c, int d) {
    if (levels.size() <= static_cast<std::size_t>(d)) levels.resize(static_cast<std::size_t>(d) + 1);
    levels[static_cast<std::size_t>(d)].push_back(c);
  };
  for (const Cell c : empty_goals_[static_cast<std::size_t>(colour)]) {
    Walk::write(dist, walk.key(c), offset_of(c));
    push(walk.key(c), offset_of(c));
  }
  const bool truncate = !farthest_first_;
  if (truncate && seen_near_.size() != pos_.size()) seen_near_.assign(pos_.size(), 0);
  ++near_stamp_;
  std::size_t near = 0;
  int last_level = kUnreached;
  // Levels up to last_level (set once flood_candidates_ off-goal modules have been passed), lowest first.
  for (std::size_t level = 0; level < levels.size() && static_cast<int>(level) <= last_level; ++level) {
    for (std::size_t qi = 0; qi < levels[level].size(); ++qi) {
      const Key c = levels[level][qi];
      const int d = Walk::read(dist, c);
      if (d != static_cast<int>(level)) continue;  // reached at a lower level since it was queued
      for_each_move_of_mask(walk.mask(c), [&](std::size_t i, int j) {
        const Key to = walk.target(c, i, j);
        if (!walk.usable(to)) return;
        const int known = Walk::read(dist, to);
        if (known >= 0 && known <= d + 1) return;
        Walk::write(dist, to, d + 1);
        push(to, d + 1);
      });
      if (!truncate || last_level != kUnreached) continue;
      // The modules that could step onto c (a move spans at most one cell per coordinate).
      std::size_t b = 0;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const std::int32_t w = walk.module_in_block(c, dx, dy, dz, b++);
            const auto mw = static_cast<std::size_t>(w);
            if (w < 0 || seen_near_[mw] == near_stamp_ || on_goal(mw) || colour_[mw] != colour) {
              continue;
            }
            seen_near_[static_cast<std::size_t>(w)] = near_stamp_;
            ++near;
          }
      if (near >= flood_candidates_) last_level = d + kFloodSlack;
    }
  }
}

int Greedy::score(std::size_t m) {
  const ScratchGrid& dist = flood(colour_[m]);
  if (indexed_) return score_by(IndexWalk{*this}, dist, m);
  return score_by(CellWalk{*this}, dist, m);
}

template <class Walk>
int Greedy::score_by(const Walk& walk, const ScratchGrid& dist, std::size_t m) const {
  using Key = typename Walk::Key;
  const Key a = walk.key(pos_[m]);
  // Every move's target is a face or edge cell of the 3x3x3 block around a: when the flood reached none of them
  // (most modules, the flood stopping near the nearest candidates), the score is unreached without generating the
  // moves.
  bool near = false;
  for (std::size_t k = 0; k < moves::kTable.cell.size() && !near; ++k)
    near = Walk::read(dist, walk.gathered(a, k)) >= 0;
  if (!near) return kUnreached;
  // (The mask never holds a itself, so the mover reads as absent.)
  int best = kUnreached;
  for_each_move_of_mask(walk.mask(a), [&](std::size_t i, int j) {
    const int d = Walk::read(dist, walk.target(a, i, j));
    if (d >= 0) best = std::min(best, d + 1);
  });
  return best;
}

std::optional<std::vector<CellMove>> Greedy::route(std::size_t m) {
  // (One colour: nothing is rarer, so seals() is false; its pocket floods were 1.8 % of the unlabelled 4000-module
  // pair's time.)
  const bool guarded = colour_count_.size() > 1;
  const auto target = [this, m, guarded](Cell c) {
    return empty_goal_for(c, colour_[m]) && !(guarded && seals(c, colour_[m], pos_[m]));
  };
  return guided_route(m, target);
}

std::optional<Found> Greedy::find_round(bool from_goal) {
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
  std::size_t work = 0;  // movable()'s connectivity searches this round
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
    if (!movable(c.module, work)) continue;
    ++(c.score == kUnreached ? tried_unreached : tried_reached);
    if (auto path = route(c.module)) return Found{c.module, std::move(*path)};
  }
  return std::nullopt;
}

bool Greedy::movable(std::size_t m, std::size_t& work) {
  if (articulation_state_ && *articulation_state_ == state_) return articulation_[m] == 0;
  if (neighbours_joined_locally(pos_[m])) return true;
  if (work > pos_.size()) return articulation()[m] == 0;
  const std::uint64_t before = connectivity_cells_;
  const bool connected = others_connected_without(m);
  work += static_cast<std::size_t>(connectivity_cells_ - before) + 1;
  return connected;
}

bool Greedy::others_connected_without(std::size_t m, std::size_t also) {
  // Up to 12 searches (the face neighbours of m and of `also`), their index in a label's low 4 bits; kRemoved
  // marks m and `also`.
  constexpr std::uint32_t kRemoved = 15;
  std::array<std::size_t, 12> group{};  // union-find over the searches
  std::array<std::vector<std::size_t>, 12>& queue = bfs_queues_;
  std::array<std::size_t, 12> head{};
  std::size_t k = 0;
  if (label_.size() != pos_.size()) label_.assign(pos_.size(), 0);
  if (++label_stamp_ >= (std::numeric_limits<std::uint32_t>::max() >> 4)) {
    std::fill(label_.begin(), label_.end(), 0);
    label_stamp_ = 1;
  }
  const std::uint32_t base = label_stamp_ << 4;
  const bool pair = also < pos_.size();
  label_[m] = base | kRemoved;
  if (pair) label_[also] = base | kRemoved;
  for (const std::size_t r : {m, also}) {
    if (r >= pos_.size()) continue;
    for (const Cell d : kUnit) {
      const std::int32_t w = grid_.at(pos_[r] + d);
      if (w < 0 || label_[static_cast<std::size_t>(w)] >> 4 == label_stamp_) continue;
      queue[k].clear();
      queue[k].push_back(static_cast<std::size_t>(w));
      label_[static_cast<std::size_t>(w)] = base | static_cast<std::uint32_t>(k);
      group[k] = k;
      ++k;
    }
  }
  if (k == 0) return !pair && pos_.size() == 1;  // (a pair's rest must not be empty)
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
      ++connectivity_cells_;
      for (const Cell d : kUnit) {
        const std::int32_t w = grid_.at(pos_[x] + d);
        if (w < 0) continue;
        const auto wi = static_cast<std::size_t>(w);
        const std::uint32_t l = label_[wi];
        if ((l >> 4) != label_stamp_) {
          label_[wi] = base | static_cast<std::uint32_t>(q);
          queue[q].push_back(wi);
        } else if ((l & 15) != kRemoved) {
          const std::size_t a = find(q);
          const std::size_t b = find(l & 15);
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

}  // namespace mrs::planning::detail
