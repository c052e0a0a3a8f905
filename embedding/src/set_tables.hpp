// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Private to embedding/: SetTables, the tables R and D of the tree algorithms with the passes that fill them, the
// witness recovery and the refutation of a no; and the root orders and rooting loop that SET and FSET share
// (defined in tree_set.cpp).

#include "tree_shapes.hpp"

namespace mrs::embedding::detail::tree_tables {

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

  /// Bit `bit` of R's row u (base(w) + slot) and bit e of D's row c (the directed link e), for the refutation.
  [[nodiscard]] bool r_bit(std::uint32_t u, std::size_t bit) const { return r_.get(u, bit); }
  [[nodiscard]] bool d_bit(std::uint32_t c, std::size_t e) const { return d_.get(c, e); }

 private:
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

/// The certificate of a no (docs/design/embedding.md, "tree-table"; tree_refutation.cpp): R(refuted, w | ⊥) is false
/// for every w. Precondition: the rows of `refuted` and of every module below it are filled, and R(refuted, · | ⊥) is
/// false everywhere.
proofs::TreeTableCertificate tree_refutation(const SetTables& t, std::uint32_t refuted);

/// The root of S1 for the ranked variant: highest degree (strongest filter on h(r1)), then most functions.
std::uint32_t ranked_sub_root(const graph::Design& sub);

/// The order in which the rootings of S2 are tried.
std::vector<std::uint32_t> root_order(const SetTables& t, RootOrder order, double ts_percent, std::uint64_t seed);

/// Undecided, before anything is allocated, when the tables would exceed the memory limit.
std::optional<StageOutcome> over_memory_limit(const graph::Design& sub, const graph::Design& super,
                                              const StageLimits& limits, Stage stage);

/// Naive-SET rootings of S2 at `roots` in order, S1 rooted as `t` was built; the first success is a yes.
/// answer = no when every root failed (complete only when `roots` is every module of S2).
StageOutcome try_rootings(SetTables& t, std::span<const std::uint32_t> roots, const StageLimits& limits);

}  // namespace mrs::embedding::detail::tree_tables
