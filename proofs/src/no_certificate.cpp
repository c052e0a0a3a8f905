// SPDX-License-Identifier: BSD-3-Clause
// check_no_embedding: re-derives a certificate of no from the two designs alone. Written from SPEC §2 and the
// certificate's definition (no_certificate.hpp), never from the embedding layer's code: counts are counted again,
// compatible sets computed again, table entries and log steps replayed one at a time against what is already
// established, each by the plain rule that justifies it.

#include "mrs/proofs/no_certificate.hpp"

#include <algorithm>
#include <cstdint>
#include <set>
#include <unordered_map>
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

/// The tree-table replay: S1 rooted at the certificate's root, established false entries keyed by
/// (table, sub, at, from) with from = |M2| for ⊥.
class TreeTableReplay {
public:
  TreeTableReplay(const Design& sub, const Design& super) : sub_(sub), super_(super), parent_(sub.module_count()) {}

  CheckResult run(const TreeTableCertificate& c) {
    if (!is_tree(sub_) || !is_tree(super_)) return fail("tree-table: both designs must be trees");
    if (!valid(sub_, c.root) || !valid(sub_, c.refuted)) return fail("tree-table: the root or the refuted module is not in the sub-design");
    root_at(c.root);
    used_.assign(c.entries.size(), 0);
    for (std::size_t i = 0; i < c.entries.size(); ++i) {
      if (CheckResult r = entry(c.entries[i], i); !r.ok) return fail("tree-table entry " + std::to_string(i) + ": " + r.reason);
    }
    for (std::size_t w = 0; w < super_.module_count(); ++w) {
      const ModuleId at{static_cast<std::uint32_t>(w)};
      if (!use(key(false, c.refuted, at, std::nullopt))) {
        return fail("tree-table: R(" + name(sub_, c.refuted) + ", " + name(super_, at) + " | ⊥) is not refuted");
      }
    }
    for (std::size_t i = 0; i < used_.size(); ++i) {
      if (used_[i] == 0) return fail("tree-table entry " + std::to_string(i) + " is used by nothing");
    }
    return pass();
  }

private:
  void root_at(ModuleId r) {
    std::fill(parent_.begin(), parent_.end(), std::optional<ModuleId>{});
    std::vector<char> seen(sub_.module_count(), 0);
    std::vector<ModuleId> queue{r};
    seen[r.index()] = 1;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      for (const ModuleId n : sub_.neighbours(queue[head])) {
        if (seen[n.index()] == 0) {
          seen[n.index()] = 1;
          parent_[n.index()] = queue[head];
          queue.push_back(n);
        }
      }
    }
  }

  std::vector<ModuleId> children(ModuleId u) const {
    std::vector<ModuleId> out;
    for (const ModuleId n : sub_.neighbours(u)) {
      if (parent_[n.index()] == u) out.push_back(n);
    }
    return out;
  }

  std::uint64_t key(bool d_table, ModuleId u, ModuleId at, std::optional<ModuleId> from) const {
    const std::uint64_t n1 = sub_.module_count();
    const std::uint64_t n2 = super_.module_count();
    const std::uint64_t f = from ? from->value : n2;
    return (((d_table ? 1U : 0U) * n1 + u.value) * n2 + at.value) * (n2 + 1) + f;
  }

  /// Whether the entry is established; marks it used.
  bool use(std::uint64_t k) {
    const auto it = index_.find(k);
    if (it == index_.end()) return false;
    used_[it->second] = 1;
    return true;
  }

  std::string state(const char* table, ModuleId u, ModuleId at, std::optional<ModuleId> from) const {
    return std::string(table) + "(" + name(sub_, u) + ", " + name(super_, at) + " | " +
           (from ? name(super_, *from) : std::string("⊥")) + ")";
  }

  CheckResult entry(const TreeTableEntry& e, std::size_t index) {
    if (!valid(sub_, e.sub) || !valid(super_, e.at) || (e.from && !valid(super_, *e.from))) {
      return fail("a module is not in its design");
    }
    if (e.from && !super_.has_link(e.at, *e.from)) return fail("'from' is not a neighbour of 'at'");
    const bool d_table = e.table == TreeTableEntry::Table::d;
    const std::uint64_t k = key(d_table, e.sub, e.at, e.from);
    if (index_.count(k) != 0) return fail("listed twice");
    CheckResult r = d_table ? d_entry(e) : r_entry(e);
    if (!r.ok) return r;
    index_.emplace(k, index);
    return pass();
  }

  CheckResult d_entry(const TreeTableEntry& e) {
    if (!e.from) return fail("D needs the module it is reached from");
    if (e.functions_differ || !e.hall.empty() || !e.reach.empty()) return fail("a D entry has no Hall set");
    if (!use(key(false, e.sub, e.at, e.from))) return fail(state("D", e.sub, e.at, e.from) + " needs " + state("R", e.sub, e.at, e.from) + " refuted first");
    for (const ModuleId z : super_.neighbours(e.at)) {
      if (z == *e.from) continue;
      if (!use(key(true, e.sub, z, e.at))) {
        return fail(state("D", e.sub, e.at, e.from) + " needs " + state("D", e.sub, z, e.at) + " refuted first");
      }
    }
    return pass();
  }

  CheckResult r_entry(const TreeTableEntry& e) {
    if (e.functions_differ) {
      if (!e.hall.empty() || !e.reach.empty()) return fail("a functions entry has no Hall set");
      if (sub_.module(e.sub).functions.subset_of(super_.module(e.at).functions)) {
        return fail(state("R", e.sub, e.at, e.from) + ": the functions fit");
      }
      return pass();
    }
    std::string why;
    const std::vector<char> in_hall = members(sub_, e.hall, "Hall set", why);
    if (!why.empty()) return fail(why);
    const std::vector<char> in_reach = members(super_, e.reach, "reach", why);
    if (!why.empty()) return fail(why);
    if (e.hall.empty()) return fail("an R entry needs a Hall set or differing functions");
    if (e.reach.size() >= e.hall.size()) return fail("the Hall set is not larger than its reach");
    for (const ModuleId c : e.hall) {
      if (parent_[c.index()] != e.sub) return fail("Hall member " + name(sub_, c) + " is not a child of " + name(sub_, e.sub));
    }
    for (const ModuleId y : e.reach) {
      if (!super_.has_link(e.at, y) || (e.from && y == *e.from)) return fail("reach member " + name(super_, y) + " is no branch here");
    }
    // The branches each child may still use: those whose D is not refuted.
    const auto open_branches = [&](ModuleId c, bool mark) {
      std::vector<ModuleId> open;
      for (const ModuleId y : super_.neighbours(e.at)) {
        if (e.from && y == *e.from) continue;
        const std::uint64_t k = key(true, c, y, e.at);
        if (index_.count(k) == 0) {
          open.push_back(y);
        } else if (mark && in_reach[y.index()] == 0) {
          used_[index_.at(k)] = 1;
        }
      }
      return open;
    };
    std::vector<char> reached(super_.module_count(), 0);
    for (const ModuleId c : e.hall) {
      for (const ModuleId y : open_branches(c, true)) {
        if (in_reach[y.index()] == 0) {
          return fail(state("R", e.sub, e.at, e.from) + ": child " + name(sub_, c) + " may still go through " +
                      name(super_, y) + ", outside the reach");
        }
        reached[y.index()] = 1;
      }
    }
    for (const ModuleId y : e.reach) {
      if (reached[y.index()] == 0) return fail("reach member " + name(super_, y) + " is open to no Hall member");
    }
    for (const ModuleId c : children(e.sub)) {
      if (in_hall[c.index()] != 0) continue;
      const std::vector<ModuleId> open = open_branches(c, false);
      if (std::all_of(open.begin(), open.end(), [&](ModuleId y) { return in_reach[y.index()] != 0; })) {
        return fail("child " + name(sub_, c) + " reaches only the reach but is not in the Hall set");
      }
    }
    return pass();
  }

  const Design& sub_;
  const Design& super_;
  std::vector<std::optional<ModuleId>> parent_;
  std::unordered_map<std::uint64_t, std::size_t> index_;
  std::vector<char> used_;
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
