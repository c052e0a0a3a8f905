// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Private to embedding/: the trees and small tables of the tree algorithms (tree_set.cpp, fset.cpp): bit tables,
// the rooted sub-design, the super-design in CSR form and its rootings, the compatibility of modules and the small
// bipartite matcher of the children. The notation and layout are explained at the top of tree_set.cpp.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <memory>
#include <new>
#include <numeric>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "mrs/core/assert.hpp"
#include "mrs/core/random.hpp"
#include "stage.hpp"
#include "tree_set.hpp"

namespace mrs::embedding::detail::tree_tables {

using Clock = std::chrono::steady_clock;
constexpr std::uint32_t kNone = UINT32_MAX;

inline bool past(const StageLimits& limits) { return limits.past_deadline(); }

inline std::string mebibytes(std::uint64_t bytes) { return std::to_string((bytes + (1U << 20) - 1) >> 20) + " MiB"; }

/// A dense bit matrix, one row per sub module. The words come from calloc, whose large blocks are fresh zero
/// pages: nothing is touched before a row is written, so allocating 300 MB costs no time up front and a time
/// limit is kept from the first row on (a zeroing std::vector spent seconds in page faults before the first
/// deadline check).
class BitTable {
 public:
  BitTable(std::size_t rows, std::size_t cols)
      : stride_((cols + 63) / 64),
        words_(
            static_cast<std::uint64_t*>(std::calloc(std::max<std::size_t>(rows * stride_, 1), sizeof(std::uint64_t)))) {
    if (!words_) throw std::bad_alloc();
  }
  [[nodiscard]] bool get(std::size_t r, std::size_t c) const {
    return ((words_[r * stride_ + c / 64] >> (c % 64)) & 1U) != 0;
  }
  void set(std::size_t r, std::size_t c) { words_[r * stride_ + c / 64] |= std::uint64_t{1} << (c % 64); }
  void clear_row(std::size_t r) { std::fill_n(words_.get() + r * stride_, stride_, std::uint64_t{0}); }
  /// Sets every bit of row r (bits past the last column too; nobody reads them).
  void fill_row(std::size_t r) { std::fill_n(words_.get() + r * stride_, stride_, ~std::uint64_t{0}); }
  [[nodiscard]] static std::uint64_t bytes(std::size_t rows, std::size_t cols) {
    return static_cast<std::uint64_t>(rows) * ((cols + 63) / 64) * sizeof(std::uint64_t);
  }

 private:
  struct Free {
    void operator()(std::uint64_t* p) const { std::free(p); }
  };
  std::size_t stride_;
  std::unique_ptr<std::uint64_t[], Free> words_;
};

struct RootedSub {
  std::uint32_t root = 0;
  std::vector<std::uint32_t> parent;
  std::vector<std::uint32_t> child_off;
  std::vector<std::uint32_t> child_list;
  std::vector<std::uint32_t> post_order;
  std::vector<std::uint32_t> subtree_size;

  [[nodiscard]] std::span<const std::uint32_t> children(std::uint32_t u) const {
    return {child_list.data() + child_off[u], child_list.data() + child_off[u + 1]};
  }
};

/// A depth-first post-order (children before their parent) that enters the larger subtrees first (ties to the
/// earlier child). Any post-order fills the tables correctly; this one lets a no stop early: the passes stop at the
/// first module whose subtree embeds nowhere, and a failing subtree is more often a large one, which this order
/// finishes before it touches the rest (the tree no pair at (2000, 4000): 769 rows instead of the 1 990 of reverse
/// breadth-first order, which reaches any module near the root only after every deeper one).
inline std::vector<std::uint32_t> heavy_first_post_order(const RootedSub& s, std::uint32_t n) {
  std::vector<std::uint32_t> post;
  if (n == 0) return post;
  post.reserve(n);
  std::vector<std::uint32_t> sorted(s.child_list);
  for (std::uint32_t v = 0; v < n; ++v) {
    std::stable_sort(sorted.begin() + s.child_off[v], sorted.begin() + s.child_off[v + 1],
                     [&](std::uint32_t a, std::uint32_t b) { return s.subtree_size[a] > s.subtree_size[b]; });
  }
  // Frames (module, next child index); a module is emitted once all its children are.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{s.root, s.child_off[s.root]}};
  while (!stack.empty()) {
    auto& [v, next] = stack.back();
    if (next == s.child_off[v + 1]) {
      post.push_back(v);
      stack.pop_back();
      continue;
    }
    const std::uint32_t c = sorted[next++];
    stack.emplace_back(c, s.child_off[c]);
  }
  return post;
}

inline RootedSub root_sub(const graph::Design& sub, std::uint32_t r1) {
  const auto n = static_cast<std::uint32_t>(sub.module_count());
  RootedSub s;
  s.root = r1;
  s.parent.assign(n, kNone);
  std::vector<std::uint32_t> order{r1};
  std::vector<char> seen(n, 0);
  seen[r1] = 1;
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (const graph::ModuleId v : sub.neighbours(graph::ModuleId{order[i]})) {
      if (seen[v.value] == 0) {
        seen[v.value] = 1;
        s.parent[v.value] = order[i];
        order.push_back(v.value);
      }
    }
  }
  MRS_ASSERT(order.size() == n, "the sub-design must be connected");
  s.child_off.assign(n + 1, 0);
  for (std::uint32_t v = 0; v < n; ++v) {
    if (s.parent[v] != kNone) ++s.child_off[s.parent[v] + 1];
  }
  std::partial_sum(s.child_off.begin(), s.child_off.end(), s.child_off.begin());
  s.child_list.resize(n == 0 ? 0 : n - 1);
  std::vector<std::uint32_t> fill(s.child_off.begin(), s.child_off.end() - 1);
  for (const std::uint32_t v : order) {  // BFS order keeps children sorted by discovery
    if (s.parent[v] != kNone) s.child_list[fill[s.parent[v]]++] = v;
  }
  s.subtree_size.assign(n, 1);
  for (std::size_t i = order.size(); i-- > 1;) s.subtree_size[s.parent[order[i]]] += s.subtree_size[order[i]];
  s.post_order = heavy_first_post_order(s, n);
  return s;
}

/// S2 in CSR form with the reverse index of every directed link.
struct SuperTree {
  std::uint32_t n = 0;
  std::vector<std::uint32_t> off;
  std::vector<std::uint32_t> nbr;
  std::vector<std::uint32_t> rev;

  [[nodiscard]] std::uint32_t degree(std::uint32_t y) const { return off[y + 1] - off[y]; }
  [[nodiscard]] std::size_t base(std::uint32_t y) const { return std::size_t{off[y]} + y; }
};

inline SuperTree make_super(const graph::Design& super) {
  SuperTree t;
  t.n = static_cast<std::uint32_t>(super.module_count());
  t.off.assign(t.n + 1, 0);
  for (std::uint32_t y = 0; y < t.n; ++y) {
    t.off[y + 1] = t.off[y] + static_cast<std::uint32_t>(super.degree(graph::ModuleId{y}));
  }
  t.nbr.reserve(t.off[t.n]);
  for (std::uint32_t y = 0; y < t.n; ++y) {
    for (const graph::ModuleId v : super.neighbours(graph::ModuleId{y})) t.nbr.push_back(v.value);
  }
  t.rev.resize(t.nbr.size());
  for (std::uint32_t y = 0; y < t.n; ++y) {
    for (std::uint32_t e = t.off[y]; e < t.off[y + 1]; ++e) {
      const std::uint32_t v = t.nbr[e];
      // neighbours are sorted by id, so the reverse link is found by binary search
      const auto first = t.nbr.begin() + t.off[v];
      const auto last = t.nbr.begin() + t.off[v + 1];
      t.rev[e] = static_cast<std::uint32_t>(std::lower_bound(first, last, y) - t.nbr.begin());
    }
  }
  return t;
}

/// S2 rooted at r2: a BFS order and, per module, the index of the directed link to its parent (kNone at r2).
struct SuperRooting {
  std::vector<std::uint32_t> order;
  std::vector<std::uint32_t> up_edge;
};

inline SuperRooting root_super(const SuperTree& t, std::uint32_t r2) {
  SuperRooting r;
  r.up_edge.assign(t.n, kNone);
  std::vector<char> seen(t.n, 0);
  r.order.reserve(t.n);
  r.order.push_back(r2);
  seen[r2] = 1;
  for (std::size_t i = 0; i < r.order.size(); ++i) {
    const std::uint32_t y = r.order[i];
    for (std::uint32_t e = t.off[y]; e < t.off[y + 1]; ++e) {
      const std::uint32_t v = t.nbr[e];
      if (seen[v] == 0) {
        seen[v] = 1;
        r.up_edge[v] = t.rev[e];
        r.order.push_back(v);
      }
    }
  }
  MRS_ASSERT(r.order.size() == t.n, "the super-design must be connected");
  return r;
}

/// compatible(u, w) = functions(u) ⊆ functions(w), computed once per distinct function set of S1.
class Compatibility {
 public:
  Compatibility(const graph::Design& sub, const graph::Design& super) : n2_(super.module_count()), table_(0, 0) {
    std::map<std::string, int> names;  // only the names S1 uses matter
    for (const graph::Module& m : sub.modules()) {
      for (const std::string& f : m.functions.names()) names.emplace(f, static_cast<int>(names.size()));
    }
    std::map<std::vector<int>, std::uint32_t> classes;
    std::vector<std::vector<int>> class_sets;
    class_of_.reserve(sub.module_count());
    for (const graph::Module& m : sub.modules()) {
      std::vector<int> ids;
      for (const std::string& f : m.functions.names()) ids.push_back(names.at(f));
      std::sort(ids.begin(), ids.end());
      const auto [it, inserted] = classes.emplace(ids, static_cast<std::uint32_t>(class_sets.size()));
      if (inserted) class_sets.push_back(ids);
      class_of_.push_back(it->second);
    }
    std::vector<std::vector<int>> super_sets(n2_);
    for (std::size_t w = 0; w < n2_; ++w) {
      for (const std::string& f : super.modules()[w].functions.names()) {
        if (const auto it = names.find(f); it != names.end()) super_sets[w].push_back(it->second);
      }
      std::sort(super_sets[w].begin(), super_sets[w].end());
    }
    table_ = BitTable(class_sets.size(), n2_);
    everywhere_.assign(class_sets.size(), 1);
    for (std::size_t c = 0; c < class_sets.size(); ++c) {
      for (std::size_t w = 0; w < n2_; ++w) {
        if (std::includes(super_sets[w].begin(), super_sets[w].end(), class_sets[c].begin(), class_sets[c].end())) {
          table_.set(c, w);
        } else {
          everywhere_[c] = 0;
        }
      }
    }
  }
  [[nodiscard]] bool ok(std::uint32_t u, std::uint32_t w) const { return table_.get(class_of_[u], w); }
  /// True when functions(u) ⊆ functions(w) for every w (e.g. a plain structural module).
  [[nodiscard]] bool everywhere(std::uint32_t u) const { return everywhere_[class_of_[u]] != 0; }

 private:
  std::size_t n2_;
  std::vector<std::uint32_t> class_of_;
  std::vector<char> everywhere_;
  BitTable table_;
};

/// Maximum bipartite matching of a few children (left) into a few neighbours (right), Kuhn's augmenting paths
/// after a greedy start. Buffers are reused across the millions of tiny instances.
class SmallMatcher {
 public:
  void reset(std::uint32_t left, std::uint32_t right) {
    left_ = left;
    right_ = right;
    fill_prefix(adj_, std::size_t{left} * right, char{0});
  }
  void add(std::uint32_t i, std::uint32_t j) { adj_[std::size_t{i} * right_ + j] = 1; }

  /// Size of a maximum matching; match_left()[i] is the right partner of i or kNone.
  std::uint32_t solve() {
    fill_prefix(match_left_, left_, kNone);
    fill_prefix(match_right_, right_, kNone);
    std::uint32_t size = 0;
    for (std::uint32_t i = 0; i < left_; ++i) {  // greedy start
      for (std::uint32_t j = 0; j < right_; ++j) {
        if (adj_[std::size_t{i} * right_ + j] != 0 && match_right_[j] == kNone) {
          match_left_[i] = j;
          match_right_[j] = i;
          ++size;
          break;
        }
      }
    }
    for (std::uint32_t i = 0; i < left_; ++i) {
      if (match_left_[i] != kNone) continue;
      fill_prefix(visited_, right_, char{0});
      if (augment(i)) {
        ++size;
      } else {
        return size;  // a child without partner: callers need all children matched, so stop early
      }
    }
    return size;
  }

  /// After solve() matched every left vertex: avoidable[j] = 1 iff some matching of all left vertices leaves
  /// right vertex j unused, i.e. j is free or reaches a free right vertex by an even alternating path.
  void avoidable(std::vector<char>& out) {
    fill_prefix(out, right_, char{0});
    queue_.clear();
    for (std::uint32_t j = 0; j < right_; ++j) {
      if (match_right_[j] == kNone) {
        out[j] = 1;
        queue_.push_back(j);
      }
    }
    for (std::size_t q = 0; q < queue_.size(); ++q) {
      const std::uint32_t free_j = queue_[q];
      for (std::uint32_t i = 0; i < left_; ++i) {
        if (adj_[std::size_t{i} * right_ + free_j] == 0) continue;
        const std::uint32_t partner = match_left_[i];  // i moves to free_j, releasing partner
        if (out[partner] == 0) {
          out[partner] = 1;
          queue_.push_back(partner);
        }
      }
    }
  }

  /// The right partner of every left vertex (only the first `left` entries are meaningful).
  [[nodiscard]] const std::vector<std::uint32_t>& match_left() const { return match_left_; }

 private:
  /// The first n entries of v set to `value`; v only grows. Millions of instances of a few vertices each: a plain
  /// loop the compiler inlines, where vector::assign was an out-of-line call costing 6 % of a (2000, 4000) yes.
  template <class T>
  static void fill_prefix(std::vector<T>& v, std::size_t n, T value) {
    if (v.size() < n) v.resize(n);
    std::fill_n(v.begin(), n, value);
  }

  bool augment(std::uint32_t i) {
    for (std::uint32_t j = 0; j < right_; ++j) {
      if (adj_[std::size_t{i} * right_ + j] == 0 || visited_[j] != 0) continue;
      visited_[j] = 1;
      if (match_right_[j] == kNone || augment(match_right_[j])) {
        match_left_[i] = j;
        match_right_[j] = i;
        return true;
      }
    }
    return false;
  }

  std::uint32_t left_ = 0;
  std::uint32_t right_ = 0;
  std::vector<char> adj_;
  std::vector<std::uint32_t> match_left_;
  std::vector<std::uint32_t> match_right_;
  std::vector<char> visited_;
  std::vector<std::uint32_t> queue_;
};

}  // namespace mrs::embedding::detail::tree_tables
