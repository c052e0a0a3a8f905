// SPDX-License-Identifier: BSD-3-Clause
// check_no_embedding: re-derives a certificate of no from the two designs alone. Written from SPEC §2 and the
// certificate's definition (no_certificate.hpp), never from the embedding layer's code: counts are counted again,
// compatible sets computed again, table entries and log steps replayed one at a time against what is already
// established, each by the plain rule that justifies it.

#include "mrs/proofs/no_certificate.hpp"

#include <algorithm>
#include <cstdint>
#include <set>
#include <vector>

namespace mrs::proofs {
namespace {

using graph::Design;
using graph::ModuleId;

CheckResult fail(std::string reason) { return {false, std::move(reason)}; }
CheckResult pass() { return {true, {}}; }

std::string name(const Design& d, ModuleId m) { return d.module(m).label.to_string(); }

bool valid(const Design& d, ModuleId m) { return m.index() < d.module_count(); }

/// Component label of every module (breadth-first search, our own: graph's helpers are not needed).
std::vector<std::size_t> components(const Design& d, std::size_t& count) {
  std::vector<std::size_t> label(d.module_count(), SIZE_MAX);
  count = 0;
  std::vector<ModuleId> queue;
  for (std::size_t s = 0; s < d.module_count(); ++s) {
    if (label[s] != SIZE_MAX) continue;
    label[s] = count;
    queue.assign(1, ModuleId{static_cast<std::uint32_t>(s)});
    for (std::size_t head = 0; head < queue.size(); ++head) {
      for (const ModuleId n : d.neighbours(queue[head])) {
        if (label[n.index()] == SIZE_MAX) {
          label[n.index()] = count;
          queue.push_back(n);
        }
      }
    }
    ++count;
  }
  return label;
}

bool is_tree(const Design& d) {
  std::size_t count = 0;
  (void)components(d, count);
  return d.module_count() > 0 && count == 1 && d.link_count() + 1 == d.module_count();
}

std::size_t count_of(const Design& d, CountedClass counted, std::size_t degree) {
  switch (counted) {
    case CountedClass::modules: return d.module_count();
    case CountedClass::links: return d.link_count();
    case CountedClass::degree_at_least: {
      std::size_t n = 0;
      for (std::size_t i = 0; i < d.module_count(); ++i) n += d.degree(ModuleId{static_cast<std::uint32_t>(i)}) >= degree;
      return n;
    }
    case CountedClass::cycle_rank: {
      std::size_t parts = 0;
      (void)components(d, parts);
      return d.link_count() + parts - d.module_count();
    }
    case CountedClass::largest_component: {
      std::size_t parts = 0;
      const std::vector<std::size_t> label = components(d, parts);
      std::vector<std::size_t> size(parts, 0);
      for (const std::size_t c : label) ++size[c];
      return size.empty() ? 0 : *std::max_element(size.begin(), size.end());
    }
    case CountedClass::leaves: {
      std::size_t n = 0;
      for (std::size_t i = 0; i < d.module_count(); ++i) n += d.degree(ModuleId{static_cast<std::uint32_t>(i)}) == 1;
      return n;
    }
  }
  return 0;
}

CheckResult check(const Design& sub, const Design& super, const CountingCertificate& c) {
  if ((c.counted == CountedClass::degree_at_least) != (c.degree > 0)) {
    return fail("a degree threshold belongs to the degree-at-least class only, and it needs one of at least 1");
  }
  if (c.counted == CountedClass::leaves && !(is_tree(sub) && is_tree(super) && sub.module_count() >= 2)) {
    return fail("the leaf count argues only between two trees of at least two sub modules");
  }
  const std::string what = to_string(c.counted) + (c.degree > 0 ? " " + std::to_string(c.degree) : "");
  const std::size_t s = count_of(sub, c.counted, c.degree);
  const std::size_t t = count_of(super, c.counted, c.degree);
  if (s != c.sub_count) {
    return fail("counting: the sub-design has " + std::to_string(s) + " (" + what + "), not " + std::to_string(c.sub_count));
  }
  if (t != c.super_count) {
    return fail("counting: the super-design has " + std::to_string(t) + " (" + what + "), not " +
                std::to_string(c.super_count));
  }
  if (s <= t) return fail("counting: the sub-design does not need more than the super-design has (" + what + ")");
  return pass();
}

bool compatible(const Design& sub, ModuleId u, const Design& super, ModuleId v) {
  return super.degree(v) >= sub.degree(u) && sub.module(u).functions.subset_of(super.module(v).functions);
}

/// Distinct valid ids, as a membership vector; empty on failure with `why` set.
std::vector<char> members(const Design& d, const std::vector<ModuleId>& ids, const char* what, std::string& why) {
  std::vector<char> in(d.module_count(), 0);
  for (const ModuleId m : ids) {
    if (!valid(d, m)) {
      why = std::string(what) + ": module index " + std::to_string(m.value) + " is not in the design";
      return {};
    }
    if (in[m.index()] != 0) {
      why = std::string(what) + ": module " + name(d, m) + " is listed twice";
      return {};
    }
    in[m.index()] = 1;
  }
  return in;
}

CheckResult check(const Design& sub, const Design& super, const HallCertificate& c) {
  std::string why;
  const std::vector<char> in_x = members(sub, c.sub, "hall set", why);
  if (!why.empty()) return fail(why);
  const std::vector<char> in_n = members(super, c.super, "hall neighbourhood", why);
  if (!why.empty()) return fail(why);
  if (c.sub.empty()) return fail("hall: the set is empty");
  if (c.super.size() >= c.sub.size()) {
    return fail("hall: " + std::to_string(c.sub.size()) + " sub modules with " + std::to_string(c.super.size()) +
                " compatible super modules is no violation");
  }
  // Compatibility depends on (functions, degree) only: group both sides so the work is classes × classes.
  std::vector<ModuleId> super_ids;
  for (std::size_t i = 0; i < super.module_count(); ++i) super_ids.push_back(ModuleId{static_cast<std::uint32_t>(i)});
  std::vector<char> reached(super.module_count(), 0);
  std::set<std::pair<std::vector<std::string>, std::size_t>> done;
  for (const ModuleId u : c.sub) {
    if (!done.emplace(sub.module(u).functions.names(), sub.degree(u)).second) continue;
    for (const ModuleId v : super_ids) {
      if (reached[v.index()] == 0 && compatible(sub, u, super, v)) {
        if (in_n[v.index()] == 0) {
          return fail("hall: super module " + name(super, v) + " can hold sub module " + name(sub, u) +
                      " but is not in the neighbourhood");
        }
        reached[v.index()] = 1;
      }
    }
  }
  for (const ModuleId v : c.super) {
    if (reached[v.index()] == 0) {
      return fail("hall: super module " + name(super, v) + " is in the neighbourhood but holds no member");
    }
  }
  // Closed: a sub module outside X whose compatible modules all lie in the neighbourhood belongs in X.
  for (std::size_t i = 0; i < sub.module_count(); ++i) {
    const ModuleId u{static_cast<std::uint32_t>(i)};
    if (in_x[i] != 0) continue;
    bool inside = true;
    for (const ModuleId v : super_ids) {
      if (in_n[v.index()] == 0 && compatible(sub, u, super, v)) {
        inside = false;
        break;
      }
    }
    if (inside) return fail("hall: sub module " + name(sub, u) + " fits only the neighbourhood but is not in the set");
  }
  return pass();
}

/// Whether a short list (a Hall set or a reach, at most a degree long) holds distinct valid ids; O(k²), no
/// allocation, since a certificate has a million such lists on a (2000, 4000) pair.
bool distinct_valid(const Design& d, const std::vector<ModuleId>& ids, const char* what, std::string& why) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (!valid(d, ids[i])) {
      why = std::string(what) + ": module index " + std::to_string(ids[i].value) + " is not in the design";
      return false;
    }
    if (std::find(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(i), ids[i]) != ids.begin() + static_cast<std::ptrdiff_t>(i)) {
      why = std::string(what) + ": module " + name(d, ids[i]) + " is listed twice";
      return false;
    }
  }
  return true;
}

bool contains(const std::vector<ModuleId>& ids, ModuleId m) { return std::find(ids.begin(), ids.end(), m) != ids.end(); }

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
    d_true_.assign(sub_.module_count(), {});
    for (std::size_t i = order.size(); i-- > 0;) {
      const ModuleId u = order[i];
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
      derive_d(u);
      for (const ModuleId k : children_[u.index()]) std::vector<char>().swap(d_true_[k.index()]);  // no longer needed
    }
    return pass();
  }

private:
  static ModuleId id(std::size_t i) { return ModuleId{static_cast<std::uint32_t>(i)}; }

  void root_sub(ModuleId r) {
    children_.assign(sub_.module_count(), {});
    std::vector<char> seen(sub_.module_count(), 0);
    std::vector<ModuleId> queue{r};
    seen[r.index()] = 1;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      for (const ModuleId n : sub_.neighbours(queue[head])) {
        if (seen[n.index()] == 0) {
          seen[n.index()] = 1;
          children_[queue[head].index()].push_back(n);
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
  std::size_t slot(ModuleId w, std::optional<ModuleId> x) const { return base_[w.index()] + (x ? 1 + index_of(w, *x) : 0); }
  std::size_t link(ModuleId w, ModuleId y) const { return link_[w.index()] + index_of(w, y); }

  /// Whether R(u, w | x) fails by a local rule: functions, or more children than branches.
  bool locally_false(ModuleId u, ModuleId w, bool with_x) const {
    if (!sub_.module(u).functions.subset_of(super_.module(w).functions)) return true;
    return children_[u.index()].size() + (with_x ? 1 : 0) > super_.degree(w);
  }

  /// The branches y ≠ x of w through which child c may still go (D(c, y | w) not derived false).
  std::vector<ModuleId> open_branches(ModuleId c, ModuleId w, std::optional<ModuleId> x) const {
    std::vector<ModuleId> open;
    const std::vector<char>& d = d_true_[c.index()];
    for (const ModuleId y : super_.neighbours(w)) {
      if (x && y == *x) continue;
      if (d[link(w, y)] != 0) open.push_back(y);
    }
    return open;
  }

  std::string state(const TreeTableEntry& e) const {
    return "R(" + name(sub_, e.sub) + ", " + name(super_, e.at) + " | " + (e.from ? name(super_, *e.from) : std::string("⊥")) + ")";
  }

  CheckResult listed_entry(const TreeTableEntry& e) {
    const std::size_t s = slot(e.at, e.from);
    if (r_false_[s] != 0) return fail(state(e) + " is listed twice");
    if (locally_false(e.sub, e.at, e.from.has_value())) return fail(state(e) + " needs no entry: a local rule refutes it");
    std::string why;
    if (!distinct_valid(sub_, e.hall, "Hall set", why) || !distinct_valid(super_, e.reach, "reach", why)) return fail(why);
    if (e.hall.empty()) return fail(state(e) + " needs a Hall set");
    if (e.reach.size() >= e.hall.size()) return fail(state(e) + ": the Hall set is not larger than its reach");
    const std::vector<ModuleId>& kids = children_[e.sub.index()];
    for (const ModuleId c : e.hall) {
      if (!contains(kids, c)) return fail(state(e) + ": Hall member " + name(sub_, c) + " is not a child");
    }
    for (const ModuleId y : e.reach) {
      if (!super_.has_link(e.at, y) || (e.from && y == *e.from)) return fail(state(e) + ": reach member " + name(super_, y) + " is no branch");
    }
    std::vector<ModuleId> reached;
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
      if (!contains(reached, y)) return fail(state(e) + ": reach member " + name(super_, y) + " is open to no Hall member");
    }
    for (const ModuleId c : kids) {
      if (contains(e.hall, c)) continue;
      const std::vector<ModuleId> open = open_branches(c, e.at, e.from);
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
  std::vector<std::size_t> base_;
  std::vector<std::size_t> link_;
  std::size_t r_states_ = 0;
  std::vector<ModuleId> target_;     // target of each directed link
  std::vector<std::size_t> reverse_;  // the link back
  std::vector<std::size_t> up_link_;  // each module's link to its BFS parent (none at the root)
  std::vector<ModuleId> bfs_;
  std::vector<std::optional<ModuleId>> parent_;
  std::vector<char> r_false_;                 // the current sub module's R states
  std::vector<std::vector<char>> d_true_;     // per sub module whose parent is not done yet, per directed link
};

/// The exit condition's replay: domains, the forced set, and each step's rule.
class ExitReplay {
public:
  ExitReplay(const Design& sub, const Design& super)
      : sub_(sub), super_(super), domain_(sub.module_count(), std::vector<char>(super.module_count(), 0)),
        forced_(super.module_count(), 0) {
    for (std::size_t u = 0; u < sub.module_count(); ++u) {
      for (std::size_t v = 0; v < super.module_count(); ++v) {
        domain_[u][v] = compatible(sub, id(u), super, id(v)) ? 1 : 0;
      }
    }
  }

  CheckResult run(const ExitCertificate& c) {
    if (c.steps.empty()) return fail("exit: the log is empty");
    for (std::size_t i = 0; i < c.steps.size(); ++i) {
      const ExitStep& s = c.steps[i];
      const bool last = i + 1 == c.steps.size();
      const bool contradiction = s.kind == ExitStep::Kind::empty || s.kind == ExitStep::Kind::short_group;
      if (contradiction != last) return fail("exit step " + std::to_string(i) + ": only the last step is a contradiction");
      if (CheckResult r = step(s); !r.ok) return fail("exit step " + std::to_string(i) + ": " + r.reason);
    }
    return pass();
  }

private:
  static ModuleId id(std::size_t i) { return ModuleId{static_cast<std::uint32_t>(i)}; }

  CheckResult step(const ExitStep& s) {
    switch (s.kind) {
      case ExitStep::Kind::forced:
      case ExitStep::Kind::short_group: return group_step(s);
      case ExitStep::Kind::empty:
        if (!valid(sub_, s.sub)) return fail("the module is not in the sub-design");
        if (std::find(domain_[s.sub.index()].begin(), domain_[s.sub.index()].end(), 1) != domain_[s.sub.index()].end()) {
          return fail("sub module " + name(sub_, s.sub) + " still has candidate images");
        }
        return pass();
      case ExitStep::Kind::exit: return exit_step(s);
    }
    return fail("unknown step");
  }

  CheckResult group_step(const ExitStep& s) {
    std::string why;
    const std::vector<char> in_group = members(sub_, s.group, "group", why);
    if (!why.empty()) return fail(why);
    if (s.group.empty()) return fail("the group is empty");
    std::vector<std::size_t> values;
    for (std::size_t v = 0; v < super_.module_count(); ++v) {
      if (std::any_of(s.group.begin(), s.group.end(), [&](ModuleId u) { return domain_[u.index()][v] != 0; })) {
        values.push_back(v);
      }
    }
    if (s.kind == ExitStep::Kind::short_group) {
      if (values.size() >= s.group.size()) return fail("the group has enough candidate images");
      return pass();
    }
    if (values.size() != s.group.size()) {
      return fail("the group of " + std::to_string(s.group.size()) + " has " + std::to_string(values.size()) +
                  " candidate images, not as many");
    }
    // Canonical: a forced step must force a new module or take a candidate from some domain.
    bool changes = false;
    for (const std::size_t v : values) {
      changes = changes || forced_[v] == 0;
      forced_[v] = 1;
      for (std::size_t u = 0; u < sub_.module_count(); ++u) {
        if (in_group[u] == 0 && domain_[u][v] != 0) {
          domain_[u][v] = 0;
          changes = true;
        }
      }
    }
    if (!changes) return fail("the forced step changes nothing");
    return pass();
  }

  CheckResult exit_step(const ExitStep& s) {
    if (!valid(sub_, s.sub) || !valid(super_, s.at)) return fail("a module is not in its design");
    if (domain_[s.sub.index()][s.at.index()] == 0) return fail(name(super_, s.at) + " is no longer a candidate of " + name(sub_, s.sub));
    std::string why;
    (void)members(sub_, s.hall, "exit Hall set", why);
    if (!why.empty()) return fail(why);
    if (s.hall.empty()) return fail("the exit Hall set is empty");
    for (const ModuleId x : s.hall) {
      if (!sub_.has_link(s.sub, x)) return fail(name(sub_, x) + " is not a neighbour of " + name(sub_, s.sub));
    }
    // Components of S2 − F − at.
    const std::size_t n2 = super_.module_count();
    std::vector<std::size_t> comp(n2, SIZE_MAX);
    std::size_t parts = 0;
    std::vector<ModuleId> queue;
    for (std::size_t start = 0; start < n2; ++start) {
      if (start == s.at.index() || forced_[start] != 0 || comp[start] != SIZE_MAX) continue;
      comp[start] = parts;
      queue.assign(1, id(start));
      for (std::size_t head = 0; head < queue.size(); ++head) {
        for (const ModuleId w : super_.neighbours(queue[head])) {
          if (w == s.at || forced_[w.index()] != 0 || comp[w.index()] != SIZE_MAX) continue;
          comp[w.index()] = parts;
          queue.push_back(w);
        }
      }
      ++parts;
    }
    std::vector<char> usable(n2, 0);
    std::size_t usable_count = 0;
    for (const ModuleId x : s.hall) {
      // The components holding or touching a candidate image of x other than `at`.
      std::vector<char> touched(parts, 0);
      for (std::size_t t = 0; t < n2; ++t) {
        if (domain_[x.index()][t] == 0 || t == s.at.index()) continue;
        if (comp[t] != SIZE_MAX) {
          touched[comp[t]] = 1;  // a path ending at t runs inside t's component
          continue;
        }
        // t is forced: the path's last interior module is a neighbour of t
        for (const ModuleId w : super_.neighbours(id(t))) {
          if (comp[w.index()] != SIZE_MAX) touched[comp[w.index()]] = 1;
        }
      }
      for (const ModuleId w : super_.neighbours(s.at)) {
        const bool ok = domain_[x.index()][w.index()] != 0 || (comp[w.index()] != SIZE_MAX && touched[comp[w.index()]] != 0);
        if (ok && usable[w.index()] == 0) {
          usable[w.index()] = 1;
          ++usable_count;
        }
      }
    }
    if (usable_count >= s.hall.size()) {
      return fail(std::to_string(s.hall.size()) + " neighbours of " + name(sub_, s.sub) + " have " +
                  std::to_string(usable_count) + " usable exits at " + name(super_, s.at));
    }
    domain_[s.sub.index()][s.at.index()] = 0;
    return pass();
  }

  const Design& sub_;
  const Design& super_;
  std::vector<std::vector<char>> domain_;
  std::vector<char> forced_;
};

}  // namespace

std::string to_string(CountedClass counted) { return name_of(kCountedClasses, counted); }

std::string kind_name(const NoCertificate& certificate) {
  switch (certificate.argument.index()) {
    case 0: return "counting";
    case 1: return "hall";
    case 2: return "tree-table";
    default: return "exit";
  }
}

CheckResult check_no_embedding(const Design& sub, const Design& super, const NoCertificate& certificate) {
  if (const auto* c = std::get_if<CountingCertificate>(&certificate.argument)) return check(sub, super, *c);
  if (const auto* c = std::get_if<HallCertificate>(&certificate.argument)) return check(sub, super, *c);
  if (const auto* c = std::get_if<TreeTableCertificate>(&certificate.argument)) return TreeTableReplay(sub, super).run(*c);
  return ExitReplay(sub, super).run(std::get<ExitCertificate>(certificate.argument));
}

}  // namespace mrs::proofs
