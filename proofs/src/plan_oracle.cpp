// SPDX-License-Identifier: BSD-3-Clause
// Breadth-first search over unlabelled configurations (see plan_oracle.hpp). Moved here from the planning tests
// so that oracle campaigns (campaign/, kind oracle-plan) use the same oracle.
#include "mrs/proofs/plan_oracle.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <set>

namespace mrs::proofs {

using graph::Cell;

std::optional<std::size_t> optimal_moves(std::vector<Cell> start, std::vector<Cell> goal, std::size_t state_limit) {
  std::sort(start.begin(), start.end());
  std::sort(goal.begin(), goal.end());
  const std::vector<Cell> dirs{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const auto has = [](const std::vector<Cell>& s, Cell c) { return std::binary_search(s.begin(), s.end(), c); };
  const auto connected = [&](const std::vector<Cell>& s) {
    std::set<Cell> seen{s.front()};
    std::deque<Cell> q{s.front()};
    while (!q.empty()) {
      const Cell c = q.front();
      q.pop_front();
      for (const Cell d : dirs) {
        if (has(s, c + d) && seen.insert(c + d).second) q.push_back(c + d);
      }
    }
    return seen.size() == s.size();
  };
  std::map<std::vector<Cell>, std::size_t> dist{{start, 0}};
  std::deque<std::vector<Cell>> q{start};
  while (!q.empty()) {
    const auto s = q.front();
    q.pop_front();
    const std::size_t d = dist[s];
    if (s == goal) return d;
    if (dist.size() > state_limit) return std::nullopt;
    for (std::size_t i = 0; i < s.size(); ++i) {
      std::vector<Cell> rest = s;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
      if (!rest.empty() && !connected(rest)) continue;
      const Cell a = s[i];
      std::set<Cell> targets;
      for (const Cell dd : dirs) {
        for (const Cell n : dirs) {
          if (dd.x * n.x + dd.y * n.y + dd.z * n.z != 0) continue;
          // A slide into the empty a + dd along the face of a + n, supported by a + dd + n.
          if (!has(rest, a + dd) && has(rest, a + n) && has(rest, a + dd + n)) targets.insert(a + dd);
          // A convex move around the corner of a + n, through the empty a + dd.
          if (has(rest, a + n) && !has(rest, a + dd) && !has(rest, a + dd + n)) targets.insert(a + dd + n);
        }
      }
      for (const Cell t : targets) {
        std::vector<Cell> next = rest;
        next.push_back(t);
        std::sort(next.begin(), next.end());
        if (dist.emplace(next, d + 1).second) q.push_back(next);
      }
    }
  }
  return std::nullopt;
}

}  // namespace mrs::proofs
