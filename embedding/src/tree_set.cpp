// SPDX-License-Identifier: BSD-3-Clause
// The tree algorithms of docs/design/embedding.md. Notation follows the spec: R(u, w | x) "subtree(u) embeds in B(w|x)
// with u ↦ w", D(c, y | w) "subtree(c) embeds somewhere in B(y|w), reached from w through y".
//
// Layout. S2 is kept in CSR form: the directed link w → nbr_j(w) has index off[w] + j, and D(c, nbr_j(w) | w) is
// bit off[w] + j of row c of table D (2|M2| - 2 bits per sub module). R(u, w | x) is bit base(w) + slot of row u
// of table R, base(w) = off[w] + w, slot 0 for x = ⊥ and 1 + j for x = nbr_j(w): 3|M2| - 2 bits per sub module.
// At (|M1|, |M2|) = (2000, 4000) both tables together are 40 M bits = 5 MB, so nothing is discarded and the
// witness is recovered by re-running the small matchings along the winning branch only.

#include "tree_set.hpp"
#include "mrs/core/random.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>
#include <map>
#include <numeric>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "mrs/core/assert.hpp"

namespace mrs::embedding::detail {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::uint32_t kNone = UINT32_MAX;

bool past(const StageLimits& limits) { return limits.deadline && Clock::now() >= *limits.deadline; }

std::string mebibytes(std::uint64_t bytes) {
  return std::to_string((bytes + (1U << 20) - 1) >> 20) + " MiB";
}

/// A dense bit matrix, one row per sub module. The words come from calloc, whose large blocks are fresh zero
/// pages: nothing is touched before a row is written, so allocating 300 MB costs no time up front and a time
/// limit is kept from the first row on (a zeroing std::vector spent seconds in page faults before the first
/// deadline check).
class BitTable {
public:
  BitTable(std::size_t rows, std::size_t cols)
      : stride_((cols + 63) / 64),
        words_(static_cast<std::uint64_t*>(std::calloc(std::max<std::size_t>(rows * stride_, 1), sizeof(std::uint64_t)))) {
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

RootedSub root_sub(const graph::Design& sub, std::uint32_t r1) {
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
  s.post_order.assign(order.rbegin(), order.rend());
  s.subtree_size.assign(n, 1);
  for (const std::uint32_t v : s.post_order) {
    if (s.parent[v] != kNone) s.subtree_size[s.parent[v]] += s.subtree_size[v];
  }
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

SuperTree make_super(const graph::Design& super) {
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

SuperRooting root_super(const SuperTree& t, std::uint32_t r2) {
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
  Compatibility(const graph::Design& sub, const graph::Design& super)
      : n2_(super.module_count()), table_(0, 0) {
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
    adj_.assign(std::size_t{left} * right, 0);
  }
  void add(std::uint32_t i, std::uint32_t j) { adj_[std::size_t{i} * right_ + j] = 1; }

  /// Size of a maximum matching; match_left()[i] is the right partner of i or kNone.
  std::uint32_t solve() {
    match_left_.assign(left_, kNone);
    match_right_.assign(right_, kNone);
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
      visited_.assign(right_, 0);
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
    out.assign(right_, 0);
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

  [[nodiscard]] const std::vector<std::uint32_t>& match_left() const { return match_left_; }

private:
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

/// The tables R and D with the passes that fill them and the witness recovery that reads them.
class SetTables {
public:
  /// Bytes of R and D for these designs, known before anything is allocated.
  [[nodiscard]] static std::uint64_t table_bytes(const graph::Design& sub, const graph::Design& super) {
    const std::uint64_t n2 = super.module_count();
    const std::uint64_t directed = 2 * super.link_count();
    return BitTable::bytes(sub.module_count(), directed + n2) + BitTable::bytes(sub.module_count(), directed);
  }

  SetTables(const graph::Design& sub, const graph::Design& super, std::uint32_t r1)
      : s1_(root_sub(sub, r1)),
        s2_(make_super(super)),
        compat_(sub, super),
        r_(sub.module_count(), s2_.off[s2_.n] + s2_.n),
        d_(sub.module_count(), s2_.off[s2_.n]),
        full_(sub.module_count(), 0) {}

  [[nodiscard]] const RootedSub& sub_tree() const { return s1_; }
  [[nodiscard]] const SuperTree& super_tree() const { return s2_; }
  [[nodiscard]] const Compatibility& compat() const { return compat_; }
  [[nodiscard]] std::uint64_t messages() const { return messages_; }

  /// R(u, y | x) for every state; true when any state holds. Needs D of u's children.
  bool fill_r_all_states(std::uint32_t u) {
    const auto kids = s1_.children(u);
    const auto k = static_cast<std::uint32_t>(kids.size());
    full_[u] = k == 0 && compat_.everywhere(u);
    if (full_[u]) {  // a plain leaf fits in every state: fill whole words
      r_.fill_row(u);
      return s2_.n > 0;
    }
    r_.clear_row(u);
    bool any = false;
    for (std::uint32_t y = 0; y < s2_.n; ++y) {
      if (!compat_.ok(u, y)) continue;
      const std::uint32_t deg = s2_.degree(y);
      const std::size_t base = s2_.base(y);
      if (k == 0) {  // a leaf of S1 fits wherever its functions do, whatever x is
        for (std::uint32_t s = 0; s <= deg; ++s) r_.set(u, base + s);
        any = true;
        continue;
      }
      if (k > deg) continue;
      if (k == 1) {  // one child (most modules of a lattice tree): a matching is just a true D, no search
        std::uint32_t count = 0;
        for (std::uint32_t j = 0; j < deg; ++j) count += d_.get(kids[0], s2_.off[y] + j) ? 1 : 0;
        if (count == 0) continue;
        r_.set(u, base);
        any = true;
        for (std::uint32_t j = 0; j < deg; ++j) {
          if (count > (d_.get(kids[0], s2_.off[y] + j) ? 1U : 0U)) r_.set(u, base + 1 + j);
        }
        continue;
      }
      if (!load_matching(kids, y, kNone)) continue;
      r_.set(u, base);
      any = true;
      matcher_.avoidable(avoidable_);
      for (std::uint32_t j = 0; j < deg; ++j) {
        if (avoidable_[j] != 0) r_.set(u, base + 1 + j);
      }
    }
    return any;
  }

  /// D(c, · | ·) on every directed link: bottom-up over S2 rooted at 0 for links towards the leaves, then
  /// top-down for links towards the root. Both directions count as messages.
  void fill_d_both_directions(std::uint32_t c, const SuperRooting& rooting) {
    messages_ += 2ULL * (s2_.n - 1);
    if (full_[c]) {  // R true everywhere makes D true on every directed link
      d_.fill_row(c);
      return;
    }
    d_.clear_row(c);
    for (std::size_t i = rooting.order.size(); i-- > 1;) {
      const std::uint32_t y = rooting.order[i];
      down_message(c, y, rooting.up_edge[y] - s2_.off[y]);
    }
    for (const std::uint32_t y : rooting.order) {
      const std::uint32_t deg = s2_.degree(y);
      const std::uint32_t parent_j = rooting.up_edge[y] == kNone ? kNone : rooting.up_edge[y] - s2_.off[y];
      std::uint32_t count = 0;
      for (std::uint32_t j = 0; j < deg; ++j) count += d_.get(c, s2_.off[y] + j) ? 1 : 0;
      for (std::uint32_t j = 0; j < deg; ++j) {
        if (j == parent_j) continue;
        const bool own = d_.get(c, s2_.off[y] + j);
        // D(c, y | w) for the child w = nbr_j(y): c maps to y itself, or lies beyond any other neighbour
        if (r_.get(c, s2_.base(y) + 1 + j) || count - (own ? 1 : 0) > 0) d_.set(c, s2_.rev[s2_.off[y] + j]);
      }
    }
  }

  /// R(u, y | parent(y)) for S2 rooted as given; true when any holds.
  bool fill_r_rooted(std::uint32_t u, const SuperRooting& rooting) {
    r_.clear_row(u);
    const auto kids = s1_.children(u);
    const auto k = static_cast<std::uint32_t>(kids.size());
    bool any = false;
    for (std::uint32_t y = 0; y < s2_.n; ++y) {
      if (!compat_.ok(u, y)) continue;
      const std::uint32_t parent_j = rooting.up_edge[y] == kNone ? kNone : rooting.up_edge[y] - s2_.off[y];
      const std::size_t slot = s2_.base(y) + (parent_j == kNone ? 0 : 1 + parent_j);
      const std::uint32_t available = s2_.degree(y) - (parent_j == kNone ? 0 : 1);
      if (k > available) continue;
      if (k == 0 || load_matching(kids, y, parent_j)) {
        r_.set(u, slot);
        any = true;
      }
    }
    return any;
  }

  /// D(c, y | parent(y)) on the links towards the leaves only (the thesis' bottom-up pass).
  void fill_d_downwards(std::uint32_t c, const SuperRooting& rooting) {
    d_.clear_row(c);
    for (std::size_t i = rooting.order.size(); i-- > 1;) {
      const std::uint32_t y = rooting.order[i];
      down_message(c, y, rooting.up_edge[y] - s2_.off[y]);
    }
    messages_ += s2_.n - 1;
  }

  /// Whether R(r1, w | x) holds; x_j = kNone for ⊥, else the index of x in N(w).
  [[nodiscard]] bool r_holds(std::uint32_t u, std::uint32_t w, std::uint32_t x_j) const {
    return r_.get(u, s2_.base(w) + (x_j == kNone ? 0 : 1 + x_j));
  }

  /// The witness behind a true R(r1, w | x): re-runs the matching of each state on the winning branch and
  /// follows true D values down to the module each child maps to.
  proofs::EmbeddingWitness recover(std::uint32_t w0, std::uint32_t x0_j) {
    const std::size_t n1 = s1_.parent.size();
    proofs::EmbeddingWitness witness;
    witness.image.assign(n1, graph::ModuleId{});
    witness.paths.reserve(n1 == 0 ? 0 : n1 - 1);
    struct State {
      std::uint32_t u, w, x_j;
    };
    std::vector<State> stack{{s1_.root, w0, x0_j}};
    witness.image[s1_.root] = graph::ModuleId{w0};
    while (!stack.empty()) {
      const State st = stack.back();
      stack.pop_back();
      MRS_ASSERT(r_holds(st.u, st.w, st.x_j), "witness recovery reached a false state");
      const auto kids = s1_.children(st.u);
      if (kids.empty()) continue;
      const bool matched = load_matching(kids, st.w, st.x_j);
      MRS_ASSERT(matched, "a true state must have a matching of its children");
      (void)matched;
      const std::vector<std::uint32_t> partner = matcher_.match_left();
      for (std::size_t i = 0; i < kids.size(); ++i) {
        const std::uint32_t c = kids[i];
        proofs::LinkPath lp{graph::ModuleId{st.u}, graph::ModuleId{c}, {graph::ModuleId{st.w}}};
        std::uint32_t e = s2_.off[st.w] + partner[i];  // the directed link the path leaves w by
        while (true) {
          const std::uint32_t cur = s2_.nbr[e];
          const std::uint32_t back_j = s2_.rev[e] - s2_.off[cur];  // where we came from, in N(cur)
          lp.path.push_back(graph::ModuleId{cur});
          if (r_holds(c, cur, back_j)) {
            witness.image[c] = graph::ModuleId{cur};
            stack.push_back({c, cur, back_j});
            break;
          }
          std::uint32_t next = kNone;
          for (std::uint32_t j = 0; j < s2_.degree(cur); ++j) {
            if (j != back_j && d_.get(c, s2_.off[cur] + j)) {
              next = s2_.off[cur] + j;
              break;
            }
          }
          MRS_ASSERT(next != kNone, "a true D value must come from R or from a further D");
          e = next;
        }
        witness.paths.push_back(std::move(lp));
      }
    }
    return witness;
  }

  /// The certificate of a no (docs/design/embedding.md, "tree-table"): R(refuted, w | ⊥) is false for every w. A
  /// depth-first walk from that claim over what each false value depends on (a false D on R and the D further out; a
  /// false R on the D its Hall set excludes), read from the filled tables, emits the false R values that the checker
  /// cannot re-derive by a local rule (functions, more children than branches), each with the Hall set of children that
  /// refutes its matching, in dependency order. Precondition: the rows of `refuted` and of every module below it are
  /// filled, and R(refuted, · | ⊥) is false everywhere. O(states visited · d²).
  proofs::TreeTableCertificate refutation(std::uint32_t refuted) {
    proofs::TreeTableCertificate cert;
    cert.root = graph::ModuleId{s1_.root};
    cert.refuted = graph::ModuleId{refuted};
    const std::uint64_t r_cols = std::uint64_t{s2_.off[s2_.n]} + s2_.n;
    const std::uint64_t d_cols = s2_.off[s2_.n];
    const auto r_key = [&](std::uint32_t u, std::size_t bit) { return u * (r_cols + d_cols) + bit; };
    const auto d_key = [&](std::uint32_t c, std::uint32_t e) { return c * (r_cols + d_cols) + r_cols + e; };
    // Frames: a state not yet expanded (entry == kNoEntry), or expanded with its entry waiting in `pool` until
    // every dependency above it on the stack is emitted. `emitted` is one bit per state, as the tables are.
    constexpr std::size_t kNoEntry = SIZE_MAX;
    constexpr std::size_t kDerived = SIZE_MAX - 1;  // the checker derives it: nothing to emit
    struct Frame {
      std::uint64_t key;
      std::size_t entry;
    };
    std::vector<Frame> stack;
    std::vector<std::uint64_t> emitted((sub_tree().parent.size() * (r_cols + d_cols) + 63) / 64, 0);
    const auto is_emitted = [&](std::uint64_t k) { return ((emitted[k / 64] >> (k % 64)) & 1U) != 0; };
    std::vector<proofs::TreeTableEntry> pool;
    for (std::uint32_t w = s2_.n; w-- > 0;) stack.push_back({r_key(refuted, s2_.base(w)), kNoEntry});
    std::vector<std::uint64_t> deps;
    while (!stack.empty()) {
      const Frame top = stack.back();
      if (is_emitted(top.key)) {
        stack.pop_back();
        continue;
      }
      if (top.entry != kNoEntry) {
        stack.pop_back();
        if (top.entry != kDerived) cert.entries.push_back(std::move(pool[top.entry]));
        emitted[top.key / 64] |= std::uint64_t{1} << (top.key % 64);
        continue;
      }
      deps.clear();
      const std::uint32_t u = static_cast<std::uint32_t>(top.key / (r_cols + d_cols));
      const std::uint64_t bit = top.key % (r_cols + d_cols);
      if (bit >= r_cols) {
        false_d_dependencies(u, static_cast<std::uint32_t>(bit - r_cols), r_key, d_key, deps);
        stack.back().entry = kDerived;
      } else if (std::optional<proofs::TreeTableEntry> e = false_r_entry(u, static_cast<std::size_t>(bit), d_key, deps)) {
        stack.back().entry = pool.size();
        pool.push_back(std::move(*e));
      } else {
        stack.back().entry = kDerived;
      }
      for (const std::uint64_t k : deps) {
        if (!is_emitted(k)) stack.push_back({k, kNoEntry});
      }
    }
    return cert;
  }

private:
  // The module w whose R bits include `bit`, and the slot (0 for ⊥, 1 + j for x = nbr_j(w)).
  [[nodiscard]] std::pair<std::uint32_t, std::uint32_t> r_state(std::size_t bit) const {
    // base(w) = off[w] + w is increasing in w: the last w with base(w) ≤ bit.
    std::uint32_t lo = 0;
    std::uint32_t hi = s2_.n - 1;
    while (lo < hi) {
      const std::uint32_t mid = lo + (hi - lo + 1) / 2;
      if (s2_.base(mid) <= bit) {
        lo = mid;
      } else {
        hi = mid - 1;
      }
    }
    return {lo, static_cast<std::uint32_t>(bit - s2_.base(lo))};
  }

  // A false R(u, w | x): nothing when a local rule refutes it (functions, more children than branches), else
  // the entry with its Hall set; pushes the keys of the false D values the Hall set needs.
  template <class DKey>
  std::optional<proofs::TreeTableEntry> false_r_entry(std::uint32_t u, std::size_t bit, const DKey& d_key,
                                                      std::vector<std::uint64_t>& deps) {
    MRS_ASSERT(!r_.get(u, bit), "a tree-table certificate may only claim false R entries");
    // Plain variables, not a structured binding: clang 14 cannot capture those in the lambda below.
    const std::pair<std::uint32_t, std::uint32_t> state = r_state(bit);
    const std::uint32_t w = state.first;
    const std::uint32_t x_j = state.second == 0 ? kNone : state.second - 1;
    const auto kids = s1_.children(u);
    const std::uint32_t deg = s2_.degree(w);
    if (!compat_.ok(u, w) || kids.size() + (x_j == kNone ? 0U : 1U) > deg) return std::nullopt;
    MRS_ASSERT(!kids.empty(), "a compatible leaf holds in every state");
    proofs::TreeTableEntry e;
    e.sub = graph::ModuleId{u};
    e.at = graph::ModuleId{w};
    if (x_j != kNone) e.from = graph::ModuleId{s2_.nbr[s2_.off[w] + x_j]};
    const auto open = [&](std::uint32_t c, std::uint32_t j) { return j != x_j && d_.get(c, s2_.off[w] + j); };
    // Maximum matching of children into branches, then the children reachable by alternating paths from an
    // unmatched one: their open branches are all matched to them, one fewer than they are (König).
    std::vector<std::uint32_t> match_kid(kids.size(), kNone);
    std::vector<std::uint32_t> match_branch(deg, kNone);
    std::vector<char> seen;
    const auto augment = [&](auto&& self, std::uint32_t i) -> bool {
      for (std::uint32_t j = 0; j < deg; ++j) {
        if (!open(kids[i], j) || seen[j] != 0) continue;
        seen[j] = 1;
        if (match_branch[j] == kNone || self(self, match_branch[j])) {
          match_kid[i] = j;
          match_branch[j] = i;
          return true;
        }
      }
      return false;
    };
    std::uint32_t unmatched = kNone;
    for (std::uint32_t i = 0; i < kids.size(); ++i) {
      seen.assign(deg, 0);
      if (!augment(augment, i)) {
        unmatched = i;
        break;
      }
    }
    MRS_ASSERT(unmatched != kNone, "a false R entry with fitting functions has no matching of its children");
    std::vector<char> in_hall(kids.size(), 0);
    std::vector<char> in_reach(deg, 0);
    std::vector<std::uint32_t> queue{unmatched};
    in_hall[unmatched] = 1;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      for (std::uint32_t j = 0; j < deg; ++j) {
        if (!open(kids[queue[head]], j) || in_reach[j] != 0) continue;
        in_reach[j] = 1;
        const std::uint32_t partner = match_branch[j];
        if (partner != kNone && in_hall[partner] == 0) {
          in_hall[partner] = 1;
          queue.push_back(partner);
        }
      }
    }
    // Closed: every child whose open branches all lie in the reach joins (the checker requires it).
    for (std::uint32_t i = 0; i < kids.size(); ++i) {
      bool inside = true;
      for (std::uint32_t j = 0; j < deg && inside; ++j) inside = !open(kids[i], j) || in_reach[j] != 0;
      if (inside) in_hall[i] = 1;
    }
    for (std::uint32_t i = 0; i < kids.size(); ++i) {
      if (in_hall[i] == 0) continue;
      e.hall.push_back(graph::ModuleId{kids[i]});
      for (std::uint32_t j = 0; j < deg; ++j) {
        if (j != x_j && in_reach[j] == 0) deps.push_back(d_key(kids[i], s2_.off[w] + j));
      }
    }
    for (std::uint32_t j = 0; j < deg; ++j) {
      if (in_reach[j] != 0) e.reach.push_back(graph::ModuleId{s2_.nbr[s2_.off[w] + j]});
    }
    return e;
  }

  // A false D(c, y | w) for the directed link e: w → y (the checker derives it); pushes R(c, y | w) and
  // D(c, z | y) for z ≠ w.
  template <class RKey, class DKey>
  void false_d_dependencies(std::uint32_t c, std::uint32_t e, const RKey& r_key, const DKey& d_key,
                            std::vector<std::uint64_t>& deps) {
    MRS_ASSERT(!d_.get(c, e), "a tree-table certificate may only claim false D entries");
    const std::uint32_t y = s2_.nbr[e];
    const std::uint32_t back = s2_.rev[e];  // y → w
    const std::uint32_t back_j = back - s2_.off[y];
    deps.push_back(r_key(c, s2_.base(y) + 1 + back_j));
    for (std::uint32_t j = 0; j < s2_.degree(y); ++j) {
      if (j != back_j) deps.push_back(d_key(c, s2_.off[y] + j));
    }
  }

  // D(c, y | p) for p = nbr_{parent_j}(y): c maps to y with p excluded, or lies beyond a child of y.
  void down_message(std::uint32_t c, std::uint32_t y, std::uint32_t parent_j) {
    bool value = r_.get(c, s2_.base(y) + 1 + parent_j);
    for (std::uint32_t j = 0; !value && j < s2_.degree(y); ++j) {
      value = j != parent_j && d_.get(c, s2_.off[y] + j);
    }
    if (value) d_.set(c, s2_.rev[s2_.off[y] + parent_j]);
  }

  // Loads children × (N(y) \ {x}) with the true D(c, n | y) and solves; true when every child is matched.
  bool load_matching(std::span<const std::uint32_t> kids, std::uint32_t y, std::uint32_t x_j) {
    const std::uint32_t deg = s2_.degree(y);
    const auto k = static_cast<std::uint32_t>(kids.size());
    matcher_.reset(k, deg);
    for (std::uint32_t i = 0; i < k; ++i) {
      bool some = false;
      for (std::uint32_t j = 0; j < deg; ++j) {
        if (j != x_j && d_.get(kids[i], s2_.off[y] + j)) {
          matcher_.add(i, j);
          some = true;
        }
      }
      if (!some) return false;  // this child fits into no branch at all
    }
    return matcher_.solve() == k;
  }

  RootedSub s1_;
  SuperTree s2_;
  Compatibility compat_;
  BitTable r_;
  BitTable d_;
  std::vector<char> full_;  // R row of u set in every state (two-pass only)
  SmallMatcher matcher_;
  std::vector<char> avoidable_;
  std::uint64_t messages_ = 0;
};

/// The root of S1 for the ranked variant: highest degree (strongest filter on h(r1)), then most functions.
std::uint32_t ranked_sub_root(const graph::Design& sub) {
  std::uint32_t best = 0;
  for (std::uint32_t v = 1; v < sub.module_count(); ++v) {
    const graph::ModuleId a{v};
    const graph::ModuleId b{best};
    if (sub.degree(a) > sub.degree(b) ||
        (sub.degree(a) == sub.degree(b) && sub.module(a).functions.size() > sub.module(b).functions.size())) {
      best = v;
    }
  }
  return best;
}

/// Candidates w for h(r1) that pass every necessary condition: functions, degree, and branch sizes (the
/// subtrees hanging off r1 need distinct branches at w, each at least as large). Any embedding puts r1 on such
/// a w, and the rooting at w then finds it, so the other rootings can be skipped without losing exactness.
std::vector<std::uint32_t> ranked_candidates(const SetTables& t, std::uint64_t seed) {
  const RootedSub& s1 = t.sub_tree();
  const SuperTree& s2 = t.super_tree();
  std::vector<std::uint32_t> need;
  for (const std::uint32_t c : s1.children(s1.root)) need.push_back(s1.subtree_size[c]);
  std::sort(need.rbegin(), need.rend());

  const SuperRooting rooting = root_super(s2, 0);
  std::vector<std::uint32_t> size(s2.n, 1);
  for (std::size_t i = rooting.order.size(); i-- > 1;) {
    const std::uint32_t y = rooting.order[i];
    size[s2.nbr[rooting.up_edge[y]]] += size[y];
  }
  std::vector<std::uint32_t> candidates;
  std::vector<std::uint32_t> have;
  for (std::uint32_t w = 0; w < s2.n; ++w) {
    if (!t.compat().ok(s1.root, w) || s2.degree(w) < need.size()) continue;
    have.clear();
    for (std::uint32_t e = s2.off[w]; e < s2.off[w + 1]; ++e) {
      const std::uint32_t v = s2.nbr[e];
      const bool v_is_child = rooting.up_edge[v] != kNone && s2.nbr[rooting.up_edge[v]] == w;
      have.push_back(v_is_child ? size[v] : s2.n - size[w]);
    }
    std::sort(have.rbegin(), have.rend());
    bool fits = true;
    for (std::size_t i = 0; i < need.size() && fits; ++i) fits = have[i] >= need[i];
    if (fits) candidates.push_back(w);
  }
  // Among candidates, higher degree first (more room for the children of r1); a seeded shuffle breaks ties.
  std::mt19937_64 rng(seed);
  mrs::shuffle(candidates.begin(), candidates.end(), rng);
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return s2.degree(a) > s2.degree(b); });
  return candidates;
}

std::vector<std::uint32_t> root_order(const SetTables& t, RootOrder order, double ts_percent, std::uint64_t seed) {
  const std::uint32_t n2 = t.super_tree().n;
  std::vector<std::uint32_t> roots(n2);
  std::iota(roots.begin(), roots.end(), 0U);
  switch (order) {
    case RootOrder::random: {
      std::mt19937_64 rng(seed);
      mrs::shuffle(roots.begin(), roots.end(), rng);
      return roots;
    }
    case RootOrder::fset_sample: {
      // Root selection: Ns = ⌈Ts·|M2|/100⌉ training roots drawn uniformly without replacement (a partial
      // Fisher–Yates shuffle); morphology formation: the remaining rootings, in random order. A stream of its
      // own, so that FSET and naive SET with one seed are independent draws.
      std::mt19937_64 rng(seed ^ 0xF5E7'0000'0000'0001ULL);
      const auto sample = static_cast<std::uint32_t>(
          std::min<double>(n2, std::ceil(ts_percent * static_cast<double>(n2) / 100.0)));
      for (std::uint32_t i = 0; i < sample; ++i) {
        std::swap(roots[i], roots[mrs::uniform_size(rng, i, n2 - 1)]);
      }
      mrs::shuffle(roots.begin() + sample, roots.end(), rng);
      return roots;
    }
    case RootOrder::ranked:
      return ranked_candidates(t, seed);
  }
  return roots;
}

/// Undecided, before anything is allocated, when the tables would exceed the memory limit.
std::optional<StageOutcome> over_memory_limit(const graph::Design& sub, const graph::Design& super,
                                              const StageLimits& limits, Stage stage) {
  const std::uint64_t need = SetTables::table_bytes(sub, super);
  if (need <= limits.table_bytes_limit) return std::nullopt;
  StageOutcome out;
  out.stage = stage;
  out.note = "the SET tables would need " + mebibytes(need) + ", above the memory limit of " +
             mebibytes(limits.table_bytes_limit) + " (EmbedParams::table_memory_limit_bytes, --memory-limit)";
  return out;
}

}  // namespace

StageOutcome set_two_pass(const graph::Design& sub, const graph::Design& super, const StageLimits& limits) {
  if (auto refused = over_memory_limit(sub, super, limits, Stage::set)) return *refused;
  SetTables t(sub, super, 0);
  const SuperRooting rooting = root_super(t.super_tree(), 0);
  StageOutcome out;
  out.stage = Stage::set;
  out.stats.iterations = 1;
  for (const std::uint32_t u : t.sub_tree().post_order) {
    if (past(limits)) {
      out.answer = Answer::undecided;
      out.note = "time limit reached during the SET passes";
      out.stats.messages = t.messages();
      return out;
    }
    if (!t.fill_r_all_states(u)) {
      out.answer = Answer::no;
      out.note = "the subtree of module " + sub.module(graph::ModuleId{u}).label.to_string() +
                 " embeds nowhere in the super-design";
      out.stats.messages = t.messages();
      out.certificate = proofs::NoCertificate{t.refutation(u)};
      return out;
    }
    t.fill_d_both_directions(u, rooting);
  }
  out.stats.messages = t.messages();
  const std::uint32_t r1 = t.sub_tree().root;
  for (std::uint32_t w = 0; w < t.super_tree().n; ++w) {
    if (t.r_holds(r1, w, kNone)) {
      out.answer = Answer::yes;
      out.witness = t.recover(w, kNone);
      return out;
    }
  }
  out.answer = Answer::no;
  out.note = "R(r1, w | ⊥) is false for every module w of the super-design";
  out.certificate = proofs::NoCertificate{t.refutation(r1)};
  return out;
}

namespace {

/// Naive-SET rootings of S2 at `roots` in order, S1 rooted as `t` was built; the first success is a yes.
/// answer = no when every root failed (complete only when `roots` is every module of S2).
StageOutcome try_rootings(SetTables& t, std::span<const std::uint32_t> roots, const StageLimits& limits) {
  const std::uint32_t r1 = t.sub_tree().root;
  StageOutcome out;
  out.stage = Stage::set_rootings;
  for (const std::uint32_t r2 : roots) {
    if (past(limits)) {
      out.answer = Answer::undecided;
      out.note = "time limit reached after " + std::to_string(out.stats.iterations) + " rootings";
      out.stats.messages = t.messages();
      return out;
    }
    ++out.stats.iterations;
    const SuperRooting rooting = root_super(t.super_tree(), r2);
    bool alive = true;
    for (const std::uint32_t u : t.sub_tree().post_order) {
      // One rooting of a large pair can take seconds: the limit is checked per sub module, not per rooting.
      if (past(limits)) {
        out.answer = Answer::undecided;
        out.note = "time limit reached during rooting " + std::to_string(out.stats.iterations);
        out.stats.messages = t.messages();
        return out;
      }
      if (!t.fill_r_rooted(u, rooting)) {
        alive = false;  // this subtree fits nowhere under this rooting: try the next root
        break;
      }
      t.fill_d_downwards(u, rooting);
    }
    if (!alive) continue;
    for (std::uint32_t w = 0; w < t.super_tree().n; ++w) {
      const std::uint32_t parent_j =
          rooting.up_edge[w] == kNone ? kNone : rooting.up_edge[w] - t.super_tree().off[w];
      if (t.r_holds(r1, w, parent_j)) {
        out.answer = Answer::yes;
        out.stats.messages = t.messages();
        out.witness = t.recover(w, parent_j);
        return out;
      }
    }
  }
  out.answer = Answer::no;
  out.stats.messages = t.messages();
  return out;
}

/// `count` distinct indices of 0..n-1, drawn uniformly (a partial Fisher–Yates shuffle).
std::vector<std::uint32_t> draw_sample(std::uint32_t n, std::uint32_t count, std::mt19937_64& rng) {
  std::vector<std::uint32_t> all(n);
  std::iota(all.begin(), all.end(), 0U);
  for (std::uint32_t i = 0; i < count; ++i) {
    std::swap(all[i], all[mrs::uniform_size(rng, i, n - 1)]);
  }
  all.resize(count);
  return all;
}

}  // namespace

TrainingTree training_tree(const graph::Design& tree, const std::vector<std::uint32_t>& sample) {
  const auto n = static_cast<std::uint32_t>(tree.module_count());
  std::vector<char> sampled(n, 0);
  for (const std::uint32_t v : sample) sampled[v] = 1;
  // Rooted at sample[0], a module lies on a path between two samples iff its subtree holds a sample.
  std::vector<std::uint32_t> parent(n, kNone);
  std::vector<std::uint32_t> order{sample.front()};
  std::vector<char> seen(n, 0);
  seen[sample.front()] = 1;
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (const graph::ModuleId m : tree.neighbours(graph::ModuleId{order[i]})) {
      if (seen[m.value] == 0) {
        seen[m.value] = 1;
        parent[m.value] = order[i];
        order.push_back(m.value);
      }
    }
  }
  std::vector<std::uint32_t> below(n, 0);
  std::vector<std::uint32_t> kept_children(n, 0);
  for (std::size_t i = order.size(); i-- > 0;) {
    const std::uint32_t v = order[i];
    below[v] += sampled[v];
    if (parent[v] != kNone && below[v] > 0) {
      below[parent[v]] += below[v];
      ++kept_children[parent[v]];
    }
  }
  // Kept: spans the samples and is sampled or not of degree 2 in the spanning subtree.
  std::vector<std::uint32_t> index(n, kNone);
  TrainingTree out;
  std::vector<graph::Module> modules;
  for (const std::uint32_t v : order) {
    if (below[v] == 0) continue;
    const std::uint32_t degree = kept_children[v] + (parent[v] == kNone ? 0 : 1);
    if (sampled[v] == 0 && degree == 2) continue;
    index[v] = static_cast<std::uint32_t>(modules.size());
    graph::Module m = tree.module(graph::ModuleId{v});
    m.cell.reset();
    modules.push_back(std::move(m));
    out.original.push_back(v);
  }
  std::vector<graph::Link> links;
  for (const std::uint32_t v : out.original) {
    if (parent[v] == kNone) continue;
    std::uint32_t up = parent[v];
    while (index[up] == kNone) up = parent[up];  // through suppressed modules, each walked once
    links.push_back(graph::Link{graph::ModuleId{std::min(index[v], index[up])}, graph::ModuleId{std::max(index[v], index[up])}});
  }
  out.design = graph::Design::with_links(tree.name() + " (training)", std::move(modules), std::move(links));
  return out;
}

namespace {

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

StageOutcome fset_two_stage(const graph::Design& sub, const graph::Design& super, double ts_percent,
                            bool stop_after_candidates, const StageLimits& limits) {
  if (auto refused = over_memory_limit(sub, super, limits, Stage::set_rootings)) return *refused;
  const auto n1 = static_cast<std::uint32_t>(sub.module_count());
  const auto n2 = static_cast<std::uint32_t>(super.module_count());
  FsetStageStats stages;
  // Stage 1, root selection: N_s = ⌈Ts·k/100⌉ with k = |M1| (Algorithm 6, line 2), the same count from each tree.
  const Clock::time_point training_start = Clock::now();
  const auto wanted = static_cast<std::uint32_t>(std::ceil(ts_percent * static_cast<double>(n1) / 100.0));
  const std::uint32_t sample = std::clamp<std::uint32_t>(wanted, 1, n1);
  stages.sample = sample;
  std::mt19937_64 rng(limits.seed ^ 0xA16'0000'0000'0006ULL);
  const TrainingTree s1t = training_tree(sub, draw_sample(n1, sample, rng));
  const TrainingTree s2t = training_tree(super, draw_sample(n2, std::min(sample, n2), rng));
  stages.training_sub_modules = s1t.design.module_count();
  stages.training_super_modules = s2t.design.module_count();
  std::vector<std::uint32_t> candidates;
  {
    SetTables training(s1t.design, s2t.design, 0);
    const SuperRooting rooting = root_super(training.super_tree(), 0);
    bool alive = true;
    for (const std::uint32_t u : training.sub_tree().post_order) {
      if (past(limits)) {
        StageOutcome out;
        out.stage = Stage::set_rootings;
        out.note = "time limit reached in FSET's stage 1 (the training trees)";
        out.stats.messages = training.messages();
        stages.training_messages = training.messages();
        stages.training_seconds = seconds_since(training_start);
        out.stats.fset = stages;
        return out;
      }
      if (!training.fill_r_all_states(u)) {
        alive = false;  // the training sub-tree embeds nowhere: no candidates
        break;
      }
      training.fill_d_both_directions(u, rooting);
    }
    stages.training_messages = training.messages();
    if (alive) {
      // Candidates: every w with R(r1', w | ⊥), ranked by how many of its states R(r1', w | x) hold (room around
      // w), then by degree in S2; ties keep the ids' order.
      std::vector<std::pair<std::uint32_t, std::uint32_t>> ranked;  // (states held, w)
      for (std::uint32_t w = 0; w < training.super_tree().n; ++w) {
        if (!training.r_holds(0, w, kNone)) continue;
        std::uint32_t held = 0;
        for (std::uint32_t j = 0; j < training.super_tree().degree(w); ++j) held += training.r_holds(0, w, j) ? 1 : 0;
        ranked.emplace_back(held, w);
      }
      std::stable_sort(ranked.begin(), ranked.end(), [&](const auto& a, const auto& b) {
        if (a.first != b.first) return a.first > b.first;
        return super.degree(graph::ModuleId{s2t.original[a.second]}) > super.degree(graph::ModuleId{s2t.original[b.second]});
      });
      for (const auto& [held, w] : ranked) candidates.push_back(s2t.original[w]);
    }
  }
  stages.candidates = candidates.size();
  stages.training_seconds = seconds_since(training_start);

  // Stage 2, morphology formation: S1 rooted at r1' (sample[0]), S2 at the candidates, then the rest.
  const Clock::time_point formation_start = Clock::now();
  SetTables t(sub, super, s1t.original.front());
  std::vector<std::uint32_t> roots = candidates;
  if (!stop_after_candidates) {
    std::vector<char> listed(n2, 0);
    for (const std::uint32_t r : candidates) listed[r] = 1;
    std::vector<std::uint32_t> rest;
    for (std::uint32_t r = 0; r < n2; ++r) {
      if (listed[r] == 0) rest.push_back(r);
    }
    mrs::shuffle(rest.begin(), rest.end(), rng);
    roots.insert(roots.end(), rest.begin(), rest.end());
  }
  StageOutcome out = try_rootings(t, roots, limits);
  stages.formation_iterations = out.stats.iterations;
  stages.formation_messages = out.stats.messages;
  stages.formation_seconds = seconds_since(formation_start);
  stages.first_candidate_succeeded = out.answer == Answer::yes && !candidates.empty() && out.stats.iterations == 1;
  out.stats.iterations += 1;  // stage 1's two-pass on the training trees counts as one iteration
  out.stats.messages += stages.training_messages;
  if (out.answer == Answer::no) {
    if (stop_after_candidates) {
      out.exact = false;
      out.note = "no rooting at the " + std::to_string(candidates.size()) +
                 " candidates of stage 1 succeeds; stopped there (the thesis' trade-off), so this no is not exact";
    } else {
      out.note = "all " + std::to_string(n2) + " rootings of the super-design fail";
    }
  }
  out.stats.fset = stages;
  return out;
}

StageOutcome set_rootings(const graph::Design& sub, const graph::Design& super, RootOrder order, double ts_percent,
                          const StageLimits& limits) {
  if (auto refused = over_memory_limit(sub, super, limits, Stage::set_rootings)) return *refused;
  const std::uint32_t r1 = order == RootOrder::ranked ? ranked_sub_root(sub) : 0;
  SetTables t(sub, super, r1);
  const std::vector<std::uint32_t> roots = root_order(t, order, ts_percent, limits.seed);
  StageOutcome out = try_rootings(t, roots, limits);
  if (out.answer == Answer::no) {
    out.note = order == RootOrder::ranked ? "no rooting at a module that passes the necessary conditions succeeds"
                                          : "all " + std::to_string(roots.size()) + " rootings of the super-design fail";
  }
  return out;
}

}  // namespace mrs::embedding::detail
