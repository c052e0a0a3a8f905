// SPDX-License-Identifier: BSD-3-Clause
// The tree-table certificate's checker (docs/design/embedding.md, "tree-table"): SET's tables R and D re-derived from
// the leaves of S1 up to the refuted module by local rules and our own two-pass propagation over S2, taking on trust
// only the listed R entries, each after its Hall set is checked against the children's derived D. Sound because a
// derived false value is false in every embedding (functions, too few branches, a Hall violator, a branch with no
// place), and it never runs the embedding layer's matchings.

#include <algorithm>
#include <optional>
#include <vector>

#include "certificate_rules.hpp"

namespace mrs::proofs::detail {
namespace {

/// The tree-table replay: SET's tables re-derived from the leaves of S1 (rooted at the certificate's root) up to
/// the refuted module, with our own two-pass propagation of D over S2; the listed entries are the only R values
/// taken on trust, each after its Hall set is checked against the children's derived D.
class TreeTableReplay {
 public:
  TreeTableReplay(const Design& sub, const Design& super) : sub_(sub), super_(super) {}

  CheckResult run(const TreeTableCertificate& c) {
    if (!is_tree(sub_) || !is_tree(super_)) return fail("tree-table: both designs must be trees");
    if (!valid(sub_, c.root) || !valid(sub_, c.refuted)) {
      return fail("tree-table: the root or the refuted module is not in the sub-design");
    }
    root_sub(c.root);
    number_super();
    // The refuted module's subtree, in post-order (children before parents).
    std::vector<char> inside(sub_.module_count(), 0);
    std::vector<ModuleId> order{c.refuted};
    inside[c.refuted.index()] = 1;
    for (std::size_t head = 0; head < order.size(); ++head) {
      for (const ModuleId k : children_[order[head].index()]) {
        inside[k.index()] = 1;
        order.push_back(k);
      }
    }
    std::vector<std::vector<std::size_t>> listed(sub_.module_count());
    if (CheckResult r = group_entries(c, inside, listed); !r.ok) return r;
    d_true_.assign(sub_.module_count(), {});
    for (std::size_t i = order.size(); i-- > 0;) {
      const ModuleId u = order[i];
      // D(u, ·) is read only by the Hall sets of its parent's entries: without them u's tables are never consulted,
      // and only its ⊥ states matter (to the rule that nothing below the refuted module is refuted everywhere).
      const bool d_needed = u != c.refuted && !listed[parent_of_[u.index()].index()].empty();
      if (!listed[u.index()].empty() && u != c.refuted && !d_needed) {
        return fail("tree-table: the entries of " + name(sub_, u) +
                    " are used by nothing (its parent has no entry whose Hall set needs them)");
      }
      if (listed[u.index()].empty() && !d_needed) {
        if (CheckResult r = claim_by_local_rules(u, u == c.refuted); !r.ok) return r;
        for (const ModuleId k : children_[u.index()]) std::vector<char>().swap(d_true_[k.index()]);
        continue;
      }
      r_false_.assign(r_states_, 0);
      for (const std::size_t k : listed[u.index()]) {
        if (CheckResult r = listed_entry(c.entries[k]); !r.ok) {
          return fail("tree-table entry " + std::to_string(k) + ": " + r.reason);
        }
      }
      derive_r(u);
      const bool everywhere = refuted_everywhere();
      if (u == c.refuted && !everywhere) {
        for (std::size_t w = 0; w < super_.module_count(); ++w) {
          if (r_false_[base_[w]] == 0) {
            return fail("tree-table: R(" + name(sub_, u) + ", " + name(super_, id(w)) + " | ⊥) is not refuted");
          }
        }
      }
      if (u != c.refuted && everywhere) {
        return fail("tree-table: " + name(sub_, u) + ", below the refuted module, is already refuted everywhere");
      }
      if (d_needed) derive_d(u);
      for (const ModuleId k : children_[u.index()]) std::vector<char>().swap(d_true_[k.index()]);  // no longer needed
    }
    return pass();
  }

 private:
  static ModuleId id(std::size_t i) { return ModuleId{static_cast<std::uint32_t>(i)}; }

  /// The entries' indices per sub module, after checking that each names modules of its designs, a real link and a
  /// module of the refuted subtree (`inside`).
  CheckResult group_entries(const TreeTableCertificate& c, const std::vector<char>& inside,
                            std::vector<std::vector<std::size_t>>& listed) const {
    for (std::size_t i = 0; i < c.entries.size(); ++i) {
      const TreeTableEntry& e = c.entries[i];
      if (!valid(sub_, e.sub) || !valid(super_, e.at) || (e.from && !valid(super_, *e.from))) {
        return fail("tree-table entry " + std::to_string(i) + ": a module is not in its design");
      }
      if (e.from && !super_.has_link(e.at, *e.from)) {
        return fail("tree-table entry " + std::to_string(i) + ": 'from' is not a neighbour of 'at'");
      }
      if (inside[e.sub.index()] == 0) {
        return fail("tree-table entry " + std::to_string(i) + ": " + name(sub_, e.sub) +
                    " is outside the refuted subtree, so the entry is used by nothing");
      }
      listed[e.sub.index()].push_back(i);
    }
    return pass();
  }

  /// The claim about u's ⊥ states when only the local rules refute them (u has no entries): the refuted module must
  /// be refuted everywhere, any other module of its subtree must not be.
  CheckResult claim_by_local_rules(ModuleId u, bool is_refuted) const {
    const std::size_t kids = children_[u.index()].size();
    const bool plain = sub_.module(u).functions.empty();
    bool everywhere = true;
    for (std::size_t w = 0; w < super_.module_count() && everywhere; ++w) {
      everywhere = kids > link_[w + 1] - link_[w] ||
                   (!plain && !sub_.module(u).functions.subset_of(super_.module(id(w)).functions));
    }
    if (is_refuted && !everywhere) return fail("tree-table: R(" + name(sub_, u) + ", · | ⊥) is not refuted everywhere");
    if (!is_refuted && everywhere) {
      return fail("tree-table: " + name(sub_, u) + ", below the refuted module, is already refuted everywhere");
    }
    return pass();
  }

  void root_sub(ModuleId r) {
    parent_of_.assign(sub_.module_count(), r);
    children_.assign(sub_.module_count(), {});
    std::vector<char> seen(sub_.module_count(), 0);
    std::vector<ModuleId> queue{r};
    seen[r.index()] = 1;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      for (const ModuleId n : sub_.neighbours(queue[head])) {
        if (seen[n.index()] == 0) {
          seen[n.index()] = 1;
          children_[queue[head].index()].push_back(n);
          parent_of_[n.index()] = queue[head];
          queue.push_back(n);
        }
      }
    }
  }

  // R(·, w | x) is state base_[w] + slot (slot 0 for ⊥, 1 + the index of x among w's sorted neighbours); the
  // directed link w → nbr_j(w) is link_[w] + j. S2 rooted at module 0 in breadth-first order for the D passes.
  void number_super() {
    const std::size_t n2 = super_.module_count();
    base_.assign(n2 + 1, 0);
    link_.assign(n2 + 1, 0);
    for (std::size_t w = 0; w < n2; ++w) {
      base_[w + 1] = base_[w] + 1 + super_.degree(id(w));
      link_[w + 1] = link_[w] + super_.degree(id(w));
    }
    r_states_ = base_[n2];
    // The directed links in CSR order, each with its reverse, and each module's link to its BFS parent.
    target_.clear();
    for (std::size_t w = 0; w < n2; ++w) {
      for (const ModuleId y : super_.neighbours(id(w))) target_.push_back(y);
    }
    reverse_.resize(target_.size());
    for (std::size_t w = 0; w < n2; ++w) {
      for (std::size_t e = link_[w]; e < link_[w + 1]; ++e) reverse_[e] = link(target_[e], id(w));
    }
    up_link_.assign(n2, SIZE_MAX);
    bfs_.assign(1, id(0));
    parent_.assign(n2, std::nullopt);
    std::vector<char> seen(n2, 0);
    seen[0] = 1;
    for (std::size_t head = 0; head < bfs_.size(); ++head) {
      for (const ModuleId n : super_.neighbours(bfs_[head])) {
        if (seen[n.index()] == 0) {
          seen[n.index()] = 1;
          parent_[n.index()] = bfs_[head];
          up_link_[n.index()] = link(n, bfs_[head]);
          bfs_.push_back(n);
        }
      }
    }
  }

  std::size_t index_of(ModuleId w, ModuleId n) const {
    const auto nbrs = super_.neighbours(w);
    return static_cast<std::size_t>(std::lower_bound(nbrs.begin(), nbrs.end(), n) - nbrs.begin());
  }
  std::size_t slot(ModuleId w, std::optional<ModuleId> x) const {
    return base_[w.index()] + (x ? 1 + index_of(w, *x) : 0);
  }
  std::size_t link(ModuleId w, ModuleId y) const { return link_[w.index()] + index_of(w, y); }

  /// Whether R(u, w | x) fails by a local rule: functions, or more children than branches.
  bool locally_false(ModuleId u, ModuleId w, bool with_x) const {
    if (!sub_.module(u).functions.subset_of(super_.module(w).functions)) return true;
    return children_[u.index()].size() + (with_x ? 1 : 0) > super_.degree(w);
  }

  /// The branches y ≠ x of w through which child c may still go (D(c, y | w) not derived false).
  /// Reuses one buffer (a certificate has up to a few hundred thousand Hall members): valid until the next call.
  const std::vector<ModuleId>& open_branches(ModuleId c, ModuleId w, std::optional<ModuleId> x) {
    open_.clear();
    const std::vector<char>& d = d_true_[c.index()];
    const auto nbrs = super_.neighbours(w);
    for (std::size_t j = 0; j < nbrs.size(); ++j) {
      if (x && nbrs[j] == *x) continue;
      if (d[link_[w.index()] + j] != 0) open_.push_back(nbrs[j]);
    }
    return open_;
  }

  std::string state(const TreeTableEntry& e) const {
    return "R(" + name(sub_, e.sub) + ", " + name(super_, e.at) + " | " +
           (e.from ? name(super_, *e.from) : std::string("⊥")) + ")";
  }

  CheckResult listed_entry(const TreeTableEntry& e) {
    const std::size_t s = slot(e.at, e.from);
    if (r_false_[s] != 0) return fail(state(e) + " is listed twice");
    if (locally_false(e.sub, e.at, e.from.has_value()))
      return fail(state(e) + " needs no entry: a local rule refutes it");
    std::string why;
    if (!distinct_valid(sub_, e.hall, "Hall set", why) || !distinct_valid(super_, e.reach, "reach", why))
      return fail(why);
    if (e.hall.empty()) return fail(state(e) + " needs a Hall set");
    if (e.reach.size() >= e.hall.size()) return fail(state(e) + ": the Hall set is not larger than its reach");
    const std::vector<ModuleId>& kids = children_[e.sub.index()];
    for (const ModuleId c : e.hall) {
      if (!contains(kids, c)) return fail(state(e) + ": Hall member " + name(sub_, c) + " is not a child");
    }
    for (const ModuleId y : e.reach) {
      if (!super_.has_link(e.at, y) || (e.from && y == *e.from))
        return fail(state(e) + ": reach member " + name(super_, y) + " is no branch");
    }
    std::vector<ModuleId>& reached = reached_;
    reached.clear();
    for (const ModuleId c : e.hall) {
      for (const ModuleId y : open_branches(c, e.at, e.from)) {
        if (!contains(e.reach, y)) {
          return fail(state(e) + ": child " + name(sub_, c) + " may still go through " + name(super_, y) +
                      ", outside the reach");
        }
        reached.push_back(y);
      }
    }
    for (const ModuleId y : e.reach) {
      if (!contains(reached, y))
        return fail(state(e) + ": reach member " + name(super_, y) + " is open to no Hall member");
    }
    for (const ModuleId c : kids) {
      if (contains(e.hall, c)) continue;
      const std::vector<ModuleId>& open = open_branches(c, e.at, e.from);
      if (std::all_of(open.begin(), open.end(), [&](ModuleId y) { return contains(e.reach, y); })) {
        return fail(state(e) + ": child " + name(sub_, c) + " reaches only the reach but is not in the Hall set");
      }
    }
    r_false_[s] = 1;
    return pass();
  }

  /// Every R state of u: false when listed (already marked) or by a local rule.
  void derive_r(ModuleId u) {
    const bool plain = sub_.module(u).functions.empty();
    const std::size_t kids = children_[u.index()].size();
    for (std::size_t w = 0; w < super_.module_count(); ++w) {
      const std::size_t deg = link_[w + 1] - link_[w];
      if (!plain && !sub_.module(u).functions.subset_of(super_.module(id(w)).functions)) {
        std::fill(r_false_.begin() + static_cast<std::ptrdiff_t>(base_[w]),
                  r_false_.begin() + static_cast<std::ptrdiff_t>(base_[w + 1]), 1);
        continue;
      }
      if (kids > deg) r_false_[base_[w]] = 1;
      if (kids + 1 > deg) {
        for (std::size_t j = 0; j < deg; ++j) r_false_[base_[w] + 1 + j] = 1;
      }
    }
  }

  bool refuted_everywhere() const {
    for (std::size_t w = 0; w < super_.module_count(); ++w) {
      if (r_false_[base_[w]] == 0) return false;
    }
    return true;
  }

  /// D(u, y | w) on every directed link w → y: true iff R(u, y | w) is not false or some D(u, z | y), z ≠ w, is
  /// true. Towards the leaves of S2 first (each link's value needs only links further out), then towards the root.
  void derive_d(ModuleId u) {
    std::vector<char>& d = d_true_[u.index()];
    d.assign(link_.back(), 0);
    for (std::size_t i = bfs_.size(); i-- > 1;) {
      const std::size_t y = bfs_[i].index();
      const std::size_t up = up_link_[y];  // y → parent(y)
      // the link parent(y) → y: u maps to y (parent excluded), or lies beyond a branch of y other than the parent
      bool value = r_false_[base_[y] + 1 + (up - link_[y])] == 0;
      for (std::size_t e = link_[y]; e < link_[y + 1] && !value; ++e) value = e != up && d[e] != 0;
      d[reverse_[up]] = value ? 1 : 0;
    }
    for (const ModuleId pm : bfs_) {
      const std::size_t p = pm.index();
      std::size_t count = 0;
      for (std::size_t e = link_[p]; e < link_[p + 1]; ++e) count += static_cast<std::size_t>(d[e]);
      for (std::size_t e = link_[p]; e < link_[p + 1]; ++e) {
        if (e == up_link_[p]) continue;
        // the link y → p for the child y = target(e): u maps to p (y excluded), or beyond a branch of p other than y
        const bool value = r_false_[base_[p] + 1 + (e - link_[p])] == 0 || count - static_cast<std::size_t>(d[e]) > 0;
        d[reverse_[e]] = value ? 1 : 0;
      }
    }
  }

  const Design& sub_;
  const Design& super_;
  std::vector<std::vector<ModuleId>> children_;
  std::vector<ModuleId> parent_of_;  // in S1 rooted at the certificate's root (the root's is itself)
  std::vector<std::size_t> base_;
  std::vector<std::size_t> link_;
  std::size_t r_states_ = 0;
  std::vector<ModuleId> target_;      // target of each directed link
  std::vector<std::size_t> reverse_;  // the link back
  std::vector<std::size_t> up_link_;  // each module's link to its BFS parent (none at the root)
  std::vector<ModuleId> bfs_;
  std::vector<std::optional<ModuleId>> parent_;
  std::vector<ModuleId> open_;             // open_branches' result
  std::vector<ModuleId> reached_;          // listed_entry's branches open to its Hall set
  std::vector<char> r_false_;              // the current sub module's R states
  std::vector<std::vector<char>> d_true_;  // per sub module whose parent is not done yet, per directed link
};

}  // namespace

CheckResult replay_tree_table(const Design& sub, const Design& super, const TreeTableCertificate& c) {
  return TreeTableReplay(sub, super).run(c);
}

}  // namespace mrs::proofs::detail
