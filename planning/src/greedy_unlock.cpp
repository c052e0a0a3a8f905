// SPDX-License-Identifier: BSD-3-Clause
// When no round is found (greedy_state.hpp): an off-goal module evicted from a wrong-colour cell, a blocked
// module rescued, a round unlocked by moving a hole, an enclosed hole pushed outwards.
#include "greedy_state.hpp"

namespace mrs::planning::detail {

std::optional<Found> Greedy::evict() {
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

std::optional<std::vector<CellMove>> Greedy::excavate(std::size_t round) {
  for (std::size_t k = 0; k < rare_.size(); ++k) {
    const std::size_t w = rare_[k];
    if (on_goal(w) || dig_tries_[k] >= kDigTries || dig_after_[k] > round || !buried(w)) continue;
    ++dig_tries_[k];
    dig_after_[k] = round + kDigRetry;
    std::size_t work = 0;
    for (const Cell d : kUnit) {
      const auto p = static_cast<std::size_t>(grid_.at(pos_[w] + d));
      if (colour_count_[static_cast<std::size_t>(colour_[p])] < majority_ || !movable(p, work)) continue;
      const std::int32_t colour = colour_[p];
      const Cell from = pos_[p];
      const auto target = [&](Cell c) {
        if (grid_.occupied(c)) return false;
        return !goal_.occupied(c) || (goal_.at(c) == colour && !seals(c, colour, from));
      };
      auto step_out = route(p, target, kDigSteps);
      if (!step_out) continue;
      const Found out{p, std::move(*step_out)};
      apply(out);
      std::size_t work_after = 0;
      if (movable(w, work_after)) {
        if (auto trip = route(w)) {
          std::vector<CellMove> moves = out.path;
          moves.insert(moves.end(), trip->begin(), trip->end());
          apply(Found{w, std::move(*trip)});
          return moves;
        }
      }
      undo(out, from);
    }
  }
  return std::nullopt;
}

std::optional<Found> Greedy::rescue() {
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

std::optional<Found> Greedy::unlock() {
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

Grid Greedy::outside_cells() const {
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

std::optional<std::vector<CellMove>> Greedy::push_hole() {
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

std::optional<std::vector<CellMove>> Greedy::push_along(Cell q, Cell exit,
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

}  // namespace mrs::planning::detail
