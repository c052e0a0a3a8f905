// SPDX-License-Identifier: BSD-3-Clause
// The exit certificate's checker (docs/design/embedding.md, "exit"): the exit condition's log replayed on domains that
// start as the compatible super modules and a forced set that starts empty; each forced group, removal and final
// contradiction re-derived by its rule (no_certificate.hpp says why each is sound), with our own components and counts.

#include <algorithm>
#include <vector>

#include "certificate_rules.hpp"

namespace mrs::proofs::detail {
namespace {

/// The exit condition's replay: domains, the forced set, and each step's rule.
class ExitReplay {
 public:
  ExitReplay(const Design& sub, const Design& super)
      : sub_(sub),
        super_(super),
        domain_(sub.module_count(), std::vector<char>(super.module_count(), 0)),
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
      if (contradiction != last)
        return fail("exit step " + std::to_string(i) + ": only the last step is a contradiction");
      if (CheckResult r = step(s); !r.ok) return fail("exit step " + std::to_string(i) + ": " + r.reason);
    }
    return pass();
  }

 private:
  static ModuleId id(std::size_t i) { return ModuleId{static_cast<std::uint32_t>(i)}; }

  CheckResult step(const ExitStep& s) {
    switch (s.kind) {
      case ExitStep::Kind::forced:
      case ExitStep::Kind::short_group:
        return group_step(s);
      case ExitStep::Kind::empty:
        if (!valid(sub_, s.sub)) return fail("the module is not in the sub-design");
        if (std::find(domain_[s.sub.index()].begin(), domain_[s.sub.index()].end(), 1) !=
            domain_[s.sub.index()].end()) {
          return fail("sub module " + name(sub_, s.sub) + " still has candidate images");
        }
        return pass();
      case ExitStep::Kind::exit:
        return exit_step(s);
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
    if (domain_[s.sub.index()][s.at.index()] == 0)
      return fail(name(super_, s.at) + " is no longer a candidate of " + name(sub_, s.sub));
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
        const bool ok =
            domain_[x.index()][w.index()] != 0 || (comp[w.index()] != SIZE_MAX && touched[comp[w.index()]] != 0);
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

CheckResult replay_exit_log(const Design& sub, const Design& super, const ExitCertificate& c) {
  return ExitReplay(sub, super).run(c);
}

}  // namespace mrs::proofs::detail
