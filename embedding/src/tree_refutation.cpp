// SPDX-License-Identifier: BSD-3-Clause
// The tree-table certificate of a no (docs/design/embedding.md, "tree-table"), read from SET's filled tables.
//
// The claim R(refuted, w | ⊥) = false for every w depends on other false values: a false D(c, y | w) on R(c, y | w)
// and on D(c, z | y) for every z ≠ w (all of the branch B(y | w)); a false R(u, w | x) that no local rule gives
// (functions, more children than branches) on the false D values its Hall set of children excludes. The entries are
// the false R values of that closure that need a Hall set. Every dependency of a sub module's values lies in the same
// row (D on D and R) or in a child's row (R on D), so the closure is taken one sub module at a time, top-down from
// the refuted module: first the D links the parent needs, closed outwards over S2 (which adds the R states they rest
// on), then one entry per needed R state. Each module's needs are a bitset of its own row, allocated only when a
// parent's entry needs something of it and freed once it is done (before: a depth-first walk over one bit per state
// of the whole table, 5 MB at (2000, 4000), bound by its cache misses and page faults).
//
// The entries are emitted bottom-up (a module's after its children's), the order the checker re-derives them in.

#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "mrs/core/assert.hpp"
#include "set_tables.hpp"

namespace mrs::embedding::detail::tree_tables {
namespace {

/// One bit per state of a row, set as the closure reaches it.
class RowBits {
 public:
  void size_to(std::size_t bits) { words_.assign((bits + 63) / 64, 0); }
  [[nodiscard]] bool empty() const { return words_.empty(); }
  [[nodiscard]] bool get(std::size_t i) const { return ((words_[i / 64] >> (i % 64)) & 1U) != 0; }
  /// Sets bit i; true when it was clear.
  bool set(std::size_t i) {
    const std::uint64_t mask = std::uint64_t{1} << (i % 64);
    if ((words_[i / 64] & mask) != 0) return false;
    words_[i / 64] |= mask;
    return true;
  }
  void release() { std::vector<std::uint64_t>().swap(words_); }
  [[nodiscard]] const std::vector<std::uint64_t>& words() const { return words_; }

 private:
  std::vector<std::uint64_t> words_;
};

class Refuter {
 public:
  explicit Refuter(const SetTables& t)
      : t_(t), s1_(t.sub_tree()), s2_(t.super_tree()), r_cols_(std::size_t{s2_.off[s2_.n]} + s2_.n) {}

  proofs::TreeTableCertificate run(std::uint32_t refuted) {
    proofs::TreeTableCertificate cert;
    cert.root = graph::ModuleId{s1_.root};
    cert.refuted = graph::ModuleId{refuted};
    need_d_.assign(s1_.parent.size(), {});
    std::vector<std::pair<std::size_t, std::size_t>> groups;  // per processed module: its entries [first, last)
    std::vector<proofs::TreeTableEntry> top_down;
    std::vector<std::uint32_t> order{refuted};
    for (std::size_t head = 0; head < order.size(); ++head) {
      const std::uint32_t u = order[head];
      need_r_.size_to(r_cols_);
      if (u == refuted) {
        for (std::uint32_t w = 0; w < s2_.n; ++w) need_r_.set(s2_.base(w));
      }
      close_d(u);
      const std::size_t first = top_down.size();
      entries_of(u, top_down);
      groups.emplace_back(first, top_down.size());
      for (const std::uint32_t c : s1_.children(u)) {
        if (!need_d_[c].empty()) order.push_back(c);
      }
    }
    cert.entries.reserve(top_down.size());
    for (std::size_t g = groups.size(); g-- > 0;) {
      for (std::size_t i = groups[g].first; i < groups[g].second; ++i) cert.entries.push_back(std::move(top_down[i]));
    }
    return cert;
  }

 private:
  /// The D links of u its parent's entries need, closed outwards: a false D(u, y | w) needs R(u, y | w) and every
  /// D(u, z | y), z ≠ w, false too. Marks the R states reached in need_r_ and frees u's D needs.
  void close_d(std::uint32_t u) {
    RowBits& need = need_d_[u];
    if (need.empty()) return;
    work_.clear();
    const std::vector<std::uint64_t>& words = need.words();
    for (std::size_t k = 0; k < words.size(); ++k) {
      for (std::uint64_t bits = words[k]; bits != 0; bits &= bits - 1) {
        work_.push_back(static_cast<std::uint32_t>(k * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))));
      }
    }
    while (!work_.empty()) {
      const std::uint32_t e = work_.back();  // the directed link w → y
      work_.pop_back();
      MRS_ASSERT(!t_.d_bit(u, e), "a tree-table certificate may only claim false D entries");
      const std::uint32_t y = s2_.nbr[e];
      const std::uint32_t back_j = s2_.rev[e] - s2_.off[y];
      need_r_.set(s2_.base(y) + 1 + back_j);
      for (std::uint32_t j = 0; j < s2_.degree(y); ++j) {
        if (j != back_j && need.set(s2_.off[y] + j)) work_.push_back(s2_.off[y] + j);
      }
    }
    need.release();
  }

  /// One entry per needed false R state of u that no local rule gives.
  void entries_of(std::uint32_t u, std::vector<proofs::TreeTableEntry>& out) {
    const std::vector<std::uint64_t>& words = need_r_.words();
    std::uint32_t w = 0;
    for (std::size_t k = 0; k < words.size(); ++k) {
      for (std::uint64_t bits = words[k]; bits != 0; bits &= bits - 1) {
        const std::size_t bit = k * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
        while (s2_.base(w) + s2_.degree(w) < bit) ++w;  // bits ascend, so does their module
        const std::uint32_t slot = static_cast<std::uint32_t>(bit - s2_.base(w));
        if (std::optional<proofs::TreeTableEntry> e = false_r_entry(u, w, slot == 0 ? kNone : slot - 1)) {
          out.push_back(std::move(*e));
        }
      }
    }
  }

  /// A false R(u, w | x): nothing when a local rule refutes it, else the entry with its Hall set (closed, as the
  /// checker requires); marks the false D values of the children the Hall set excludes as needed.
  std::optional<proofs::TreeTableEntry> false_r_entry(std::uint32_t u, std::uint32_t w, std::uint32_t x_j) {
    MRS_ASSERT(!t_.r_holds(u, w, x_j), "a tree-table certificate may only claim false R entries");
    const auto kids = s1_.children(u);
    const std::uint32_t deg = s2_.degree(w);
    if (!t_.compat().ok(u, w) || kids.size() + (x_j == kNone ? 0U : 1U) > deg) return std::nullopt;
    MRS_ASSERT(!kids.empty(), "a compatible leaf holds in every state");
    load_open(kids, w, x_j);
    const std::uint32_t unmatched = first_unmatched(kids.size(), deg);
    MRS_ASSERT(unmatched != kNone, "a false R entry with fitting functions has no matching of its children");
    hall_set(unmatched, kids.size(), deg);
    proofs::TreeTableEntry e;
    e.sub = graph::ModuleId{u};
    e.at = graph::ModuleId{w};
    if (x_j != kNone) e.from = graph::ModuleId{s2_.nbr[s2_.off[w] + x_j]};
    for (std::uint32_t i = 0; i < kids.size(); ++i) {
      if (in_hall_[i] == 0) continue;
      e.hall.push_back(graph::ModuleId{kids[i]});
      for (std::uint32_t j = 0; j < deg; ++j) {
        if (j != x_j && in_reach_[j] == 0) need_d(kids[i]).set(s2_.off[w] + j);
      }
    }
    for (std::uint32_t j = 0; j < deg; ++j) {
      if (in_reach_[j] != 0) e.reach.push_back(graph::ModuleId{s2_.nbr[s2_.off[w] + j]});
    }
    return e;
  }

  RowBits& need_d(std::uint32_t c) {
    RowBits& row = need_d_[c];
    if (row.empty()) row.size_to(s2_.off[s2_.n]);
    return row;
  }

  /// open_[i·deg + j]: child i may go through branch j (j ≠ x and D(child, nbr_j(w) | w) true).
  void load_open(std::span<const std::uint32_t> kids, std::uint32_t w, std::uint32_t x_j) {
    const std::uint32_t deg = s2_.degree(w);
    open_.assign(kids.size() * deg, 0);
    for (std::size_t i = 0; i < kids.size(); ++i) {
      for (std::uint32_t j = 0; j < deg; ++j) {
        open_[i * deg + j] = j != x_j && t_.d_bit(kids[i], s2_.off[w] + j) ? 1 : 0;
      }
    }
  }

  /// A maximum matching of children into branches (Kuhn); the first child left unmatched, or kNone.
  std::uint32_t first_unmatched(std::size_t kids, std::uint32_t deg) {
    match_kid_.assign(kids, kNone);
    match_branch_.assign(deg, kNone);
    for (std::uint32_t i = 0; i < kids; ++i) {
      seen_.assign(deg, 0);
      if (!augment(i, deg)) return i;
    }
    return kNone;
  }

  bool augment(std::uint32_t i, std::uint32_t deg) {
    for (std::uint32_t j = 0; j < deg; ++j) {
      if (open_[i * deg + j] == 0 || seen_[j] != 0) continue;
      seen_[j] = 1;
      if (match_branch_[j] == kNone || augment(match_branch_[j], deg)) {
        match_kid_[i] = j;
        match_branch_[j] = i;
        return true;
      }
    }
    return false;
  }

  /// The children alternating paths from `unmatched` reach, and their open branches, all matched to them (König);
  /// then closed: every child whose open branches all lie in the reach joins.
  void hall_set(std::uint32_t unmatched, std::size_t kids, std::uint32_t deg) {
    in_hall_.assign(kids, 0);
    in_reach_.assign(deg, 0);
    queue_.assign(1, unmatched);
    in_hall_[unmatched] = 1;
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      for (std::uint32_t j = 0; j < deg; ++j) {
        if (open_[queue_[head] * deg + j] == 0 || in_reach_[j] != 0) continue;
        in_reach_[j] = 1;
        const std::uint32_t partner = match_branch_[j];
        if (partner != kNone && in_hall_[partner] == 0) {
          in_hall_[partner] = 1;
          queue_.push_back(partner);
        }
      }
    }
    for (std::size_t i = 0; i < kids; ++i) {
      bool inside = true;
      for (std::uint32_t j = 0; j < deg && inside; ++j) inside = open_[i * deg + j] == 0 || in_reach_[j] != 0;
      if (inside) in_hall_[i] = 1;
    }
  }

  const SetTables& t_;
  const RootedSub& s1_;
  const SuperTree& s2_;
  std::size_t r_cols_;
  RowBits need_r_;               // the current module's needed R states
  std::vector<RowBits> need_d_;  // per sub module, its D links needed by its parent's entries (empty: none yet)
  std::vector<std::uint32_t> work_;
  std::vector<char> open_;
  std::vector<std::uint32_t> match_kid_;
  std::vector<std::uint32_t> match_branch_;
  std::vector<char> seen_;
  std::vector<char> in_hall_;
  std::vector<char> in_reach_;
  std::vector<std::uint32_t> queue_;
};

}  // namespace

proofs::TreeTableCertificate tree_refutation(const SetTables& t, std::uint32_t refuted) {
  return Refuter(t).run(refuted);
}

}  // namespace mrs::embedding::detail::tree_tables
