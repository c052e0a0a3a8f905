// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Hopcroft–Karp maximum bipartite matching (bottleneck.cpp's bound, front_routes.cpp's targets).
#include <cstdint>
#include <deque>
#include <limits>
#include <vector>

namespace mrs::planning::detail {

inline constexpr std::uint32_t kUnmatched = std::numeric_limits<std::uint32_t>::max();

// Hopcroft–Karp on a bipartite graph in compressed rows (left vertex u: right vertices adj[start[u]..start[u+1])).
class Matching {
 public:
  Matching(std::size_t left, std::size_t right, const std::vector<std::size_t>& start,
           const std::vector<std::uint32_t>& adj)
      : start_(start),
        adj_(adj),
        match_left_(left, kUnmatched),
        match_right_(right, kUnmatched),
        level_(left),
        next_(left) {}

  [[nodiscard]] const std::vector<std::uint32_t>& left_matches() const { return match_left_; }

  std::size_t maximum() {
    std::size_t size = 0;
    // A greedy start, each left vertex its first free right one in its row's order: most edges of a near-identity
    // instance match at once (and with rows in ascending cost, most vertices keep a cheap partner).
    for (std::size_t u = 0; u < match_left_.size(); ++u) {
      for (std::size_t e = start_[u]; e < start_[u + 1]; ++e) {
        if (match_right_[adj_[e]] == kUnmatched) {
          match_right_[adj_[e]] = static_cast<std::uint32_t>(u);
          match_left_[u] = adj_[e];
          ++size;
          break;
        }
      }
    }
    while (layer()) {
      for (std::size_t u = 0; u < match_left_.size(); ++u) next_[u] = start_[u];
      for (std::size_t u = 0; u < match_left_.size(); ++u) {
        if (match_left_[u] == kUnmatched && augment(static_cast<std::uint32_t>(u))) ++size;
      }
    }
    return size;
  }

 private:
  bool layer() {
    std::deque<std::uint32_t> queue;
    for (std::size_t u = 0; u < match_left_.size(); ++u) {
      level_[u] = match_left_[u] == kUnmatched ? 0 : kUnmatched;
      if (level_[u] == 0) queue.push_back(static_cast<std::uint32_t>(u));
    }
    bool found = false;
    while (!queue.empty()) {
      const std::uint32_t u = queue.front();
      queue.pop_front();
      for (std::size_t e = start_[u]; e < start_[u + 1]; ++e) {
        const std::uint32_t w = match_right_[adj_[e]];
        if (w == kUnmatched) {
          found = true;
        } else if (level_[w] == kUnmatched) {
          level_[w] = level_[u] + 1;
          queue.push_back(w);
        }
      }
    }
    return found;
  }
  // Depth at most the number of left vertices (4000 in our largest instances).
  bool augment(std::uint32_t u) {
    for (std::size_t& e = next_[u]; e < start_[u + 1]; ++e) {
      const std::uint32_t v = adj_[e];
      const std::uint32_t w = match_right_[v];
      if (w == kUnmatched || (level_[w] == level_[u] + 1 && augment(w))) {
        match_left_[u] = v;
        match_right_[v] = u;
        ++e;
        return true;
      }
    }
    level_[u] = kUnmatched;
    return false;
  }
  const std::vector<std::size_t>& start_;
  const std::vector<std::uint32_t>& adj_;
  std::vector<std::uint32_t> match_left_, match_right_, level_;
  std::vector<std::size_t> next_;
};

}  // namespace mrs::planning::detail
