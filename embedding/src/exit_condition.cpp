// SPDX-License-Identifier: BSD-3-Clause
// The exit condition: a complete no for pairs where a module has nowhere to send its links.
//
// Domains. D(u) ⊇ {h(u) : h an embedding} for every sub module u, starting from functions(u) ⊆ functions(v) and
// deg(v) ≥ deg(u), and only ever shrunk by the rules below, each of which removes a value that no embedding uses.
//
// Forced images. For a set U of sub modules, if |∪_{u∈U} D(u)| = |U|, then in every embedding h(U) = ∪ D(u)
// (h is injective and h(U) ⊆ ∪ D(u)): each of those super modules is an image of a module of U, so (a) it leaves
// the domain of every module outside U, and (b) it is never the interior of a path. We use U = the sub modules
// with one non-empty function set, and U = {u} when D(u) is a single module. F is the union of these forced sets.
//
// Exits. Let h(u) = v in an embedding. The deg(u) paths from v to the images of u's neighbours x are internally
// disjoint and share only v, so their second modules w_x are distinct neighbours of v (if w_x were the second
// module of two paths it would be inside one of them or the end of both, which the definition forbids). Either
// w_x = h(x), so w_x ∈ D(x); or w_x is interior, so w_x ∉ F, and the rest of the path runs from w_x through
// interior modules — none in F, none equal to v — to h(x) ∈ D(x) \ {v}. So with the components of S2 − F − v:
// w_x ∉ F lies in a component that contains a module of D(x), or is adjacent to a module of D(x) ∩ F. Hence
// there is a matching of N(u) into N(v) along "w usable for x"; if none saturates N(u), v leaves D(u).
//
// If a domain becomes empty, no embedding exists. The rules are applied in passes until nothing changes (at most
// kPasses). The tests check every no against the brute-force topological-minor oracle.

#include "exit_condition.hpp"
#include "adjacency.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <vector>

namespace mrs::embedding::detail {
namespace {

constexpr int kPasses = 4;

// Kuhn's augmenting paths: can every left vertex get its own right vertex along `allowed[l][r]`? When not, the
// left vertices of the failed search (the one left unmatched and the partners of every right vertex it reached
// by alternating paths) are returned: their allowed right vertices are one fewer than they are (a Hall set).
std::vector<std::size_t> hall_violator(const std::vector<std::vector<char>>& allowed, std::size_t right) {
  std::vector<int> match(right, -1);
  for (std::size_t l = 0; l < allowed.size(); ++l) {
    std::vector<char> seen(right, 0);
    const auto augment = [&](auto&& self, std::size_t left) -> bool {
      for (std::size_t r = 0; r < right; ++r) {
        if (!allowed[left][r] || seen[r]) continue;
        seen[r] = 1;
        if (match[r] < 0 || self(self, static_cast<std::size_t>(match[r]))) {
          match[r] = static_cast<int>(left);
          return true;
        }
      }
      return false;
    };
    if (!augment(augment, l)) {
      std::vector<std::size_t> hall{l};
      for (std::size_t r = 0; r < right; ++r) {
        if (seen[r]) hall.push_back(static_cast<std::size_t>(match[r]));
      }
      return hall;
    }
  }
  return {};
}

// The largest Hall-tight set of sub modules: with a maximum matching of sub modules into their domains, the sub
// modules that no alternating path from an unmatched super module reaches (super -> a sub whose domain holds it
// -> that sub's partner -> ...). Every domain value v of such an s is matched (else s is reached) to an s' that is
// not reached either (else s is, through v), so their domains together hold exactly their partners: as many super
// modules as members, a forced group. When the matching leaves a sub module unmatched, the set its failed search
// reached instead (fewer values than members: force_images reports it as a short group). Empty when nothing is
// tight.
std::vector<std::size_t> tight_set(const std::vector<std::vector<char>>& domain, std::size_t n2) {
  const std::size_t n1 = domain.size();
  std::vector<int> partner_of_super(n2, -1);
  std::vector<int> partner_of_sub(n1, -1);
  std::vector<std::uint32_t> seen(n2, 0);
  std::uint32_t stamp = 0;
  const auto augment = [&](auto&& self, std::size_t u) -> bool {
    for (std::size_t v = 0; v < n2; ++v) {
      if (!domain[u][v] || seen[v] == stamp) continue;
      seen[v] = stamp;
      if (partner_of_super[v] < 0 || self(self, static_cast<std::size_t>(partner_of_super[v]))) {
        partner_of_super[v] = static_cast<int>(u);
        partner_of_sub[u] = static_cast<int>(v);
        return true;
      }
    }
    return false;
  };
  for (std::size_t u = 0; u < n1; ++u) {
    ++stamp;
    if (!augment(augment, u)) {
      // u and the partners of every super module its failed search saw: their domains hold only those.
      std::vector<std::size_t> short_group{u};
      for (std::size_t v = 0; v < n2; ++v)
        if (seen[v] == stamp) short_group.push_back(static_cast<std::size_t>(partner_of_super[v]));
      return short_group;
    }
  }
  std::vector<char> reached(n1, 0);
  std::vector<std::size_t> queue;  // super modules
  std::vector<char> super_seen(n2, 0);
  for (std::size_t v = 0; v < n2; ++v) {
    if (partner_of_super[v] < 0) {
      super_seen[v] = 1;
      queue.push_back(v);
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t v = queue[head];
    for (std::size_t u = 0; u < n1; ++u) {
      if (reached[u] || !domain[u][v]) continue;
      reached[u] = 1;
      const auto w = static_cast<std::size_t>(partner_of_sub[u]);
      if (!super_seen[w]) {
        super_seen[w] = 1;
        queue.push_back(w);
      }
    }
  }
  std::vector<std::size_t> tight;
  for (std::size_t u = 0; u < n1; ++u)
    if (!reached[u]) tight.push_back(u);
  return tight;
}

graph::ModuleId id_of(std::size_t i) { return graph::ModuleId{static_cast<std::uint32_t>(i)}; }

// The rules' state: the domains and the log of every step that changed a domain or the forced set, for
// proofs::check_no_embedding to replay.
struct Exits {
  const graph::Design& sub;
  const graph::Design& super;
  std::size_t n1 = 0, n2 = 0;
  Adjacency adj1, adj2;
  std::vector<std::vector<char>> domain;
  proofs::ExitCertificate log;
  std::vector<char> forced_ever;

  ExitRefutation refuted(std::string why, proofs::ExitStep last) {
    log.steps.push_back(std::move(last));
    return ExitRefutation{std::move(why), proofs::NoCertificate{std::move(log)}};
  }
};

std::optional<ExitRefutation> empty_domain(Exits& e) {
  for (std::size_t u = 0; u < e.n1; ++u) {
    if (std::find(e.domain[u].begin(), e.domain[u].end(), 1) == e.domain[u].end()) {
      proofs::ExitStep last;
      last.kind = proofs::ExitStep::Kind::empty;
      last.sub = id_of(u);
      return e.refuted(
          "sub module " + e.sub.modules()[u].label.to_string() +
              " has no super module left that can hold it and route all its links (forced images and exits)",
          std::move(last));
    }
  }
  return std::nullopt;
}

// Forced images: function classes and single-value domains. Marks `forced`, removes the forced super modules
// from the domains outside their group (setting `changed`); a group with fewer candidate images than members
// refutes.
std::optional<ExitRefutation> force_images(Exits& e,
                                           const std::map<std::vector<std::string>, std::vector<std::size_t>>& classes,
                                           std::vector<char>& forced, bool& changed) {
  const std::size_t n1 = e.n1, n2 = e.n2;
  auto& domain = e.domain;
  std::vector<std::vector<std::size_t>> groups;
  for (const auto& [names, members] : classes) groups.push_back(members);
  for (std::size_t u = 0; u < n1; ++u) groups.push_back({u});
  if (std::vector<std::size_t> tight = tight_set(domain, n2); !tight.empty()) groups.push_back(std::move(tight));
  for (const auto& group : groups) {
    std::vector<char> in_group(n1, 0);
    for (const std::size_t u : group) in_group[u] = 1;
    std::vector<std::size_t> union_values;
    for (std::size_t v = 0; v < n2; ++v) {
      for (const std::size_t u : group) {
        if (domain[u][v]) {
          union_values.push_back(v);
          break;
        }
      }
    }
    proofs::ExitStep step;
    for (const std::size_t u : group) step.group.push_back(id_of(u));
    if (union_values.size() < group.size()) {
      step.kind = proofs::ExitStep::Kind::short_group;
      return e.refuted("a set of sub modules has fewer candidate images than members", std::move(step));
    }
    if (union_values.size() != group.size()) continue;
    bool news = false;
    for (const std::size_t v : union_values) {
      forced[v] = 1;
      news = news || e.forced_ever[v] == 0;
      e.forced_ever[v] = 1;
      for (std::size_t u = 0; u < n1; ++u) {
        if (!in_group[u] && domain[u][v]) {
          domain[u][v] = 0;
          changed = true;
          news = true;
        }
      }
    }
    if (news) e.log.steps.push_back(std::move(step));
  }
  return std::nullopt;
}

// Labels the components of S2 − F − v in comp (-1 for v and F); returns their number.
int components_without(const Adjacency& adj2, const std::vector<char>& forced, std::size_t v, std::vector<int>& comp,
                       std::vector<int>& queue) {
  const std::size_t n2 = adj2.size();
  std::fill(comp.begin(), comp.end(), -1);
  int label = 0;
  for (std::size_t s = 0; s < n2; ++s) {
    if (s == v || forced[s] || comp[s] >= 0) continue;
    comp[s] = label;
    queue.assign(1, static_cast<int>(s));
    for (std::size_t head = 0; head < queue.size(); ++head) {
      for (const int w : adj2[static_cast<std::size_t>(queue[head])]) {
        const auto wi = static_cast<std::size_t>(w);
        if (wi == v || forced[wi] || comp[wi] >= 0) continue;
        comp[wi] = label;
        queue.push_back(w);
      }
    }
    ++label;
  }
  return label;
}

// Exits at super module v: v leaves D(u) for every u whose neighbours cannot be matched into v's neighbours along
// "w usable for x" (comp: the components of S2 − F − v, `label` of them).
void exits_at(Exits& e, std::size_t v, const std::vector<int>& comp, int label, bool& changed) {
  const std::size_t n1 = e.n1, n2 = e.n2;
  auto& domain = e.domain;
  const Adjacency& adj1 = e.adj1;
  const Adjacency& adj2 = e.adj2;
  // touched[x][c]: component c holds or touches a possible image of x other than v. It depends on v and x
  // only, so it is computed once per x that some u with v in D(u) has as a neighbour.
  std::vector<std::vector<char>> touched(n1);
  const auto touched_of = [&](std::size_t x) -> const std::vector<char>& {
    auto& t_x = touched[x];
    if (!t_x.empty() || label == 0) return t_x;
    t_x.assign(static_cast<std::size_t>(label), 0);
    for (std::size_t t = 0; t < n2; ++t) {
      if (!domain[x][t] || t == v) continue;
      if (comp[t] >= 0) {
        t_x[static_cast<std::size_t>(comp[t])] = 1;
      } else {
        for (const int w : adj2[t])
          if (comp[static_cast<std::size_t>(w)] >= 0)
            t_x[static_cast<std::size_t>(comp[static_cast<std::size_t>(w)])] = 1;
      }
    }
    return t_x;
  };
  for (std::size_t u = 0; u < n1; ++u) {
    if (!domain[u][v]) continue;
    const auto& exits = adj2[v];
    std::vector<std::vector<char>> allowed(adj1[u].size(), std::vector<char>(exits.size(), 0));
    for (std::size_t i = 0; i < adj1[u].size(); ++i) {
      const auto x = static_cast<std::size_t>(adj1[u][i]);
      const std::vector<char>& touched_x = touched_of(x);
      for (std::size_t j = 0; j < exits.size(); ++j) {
        const auto w = static_cast<std::size_t>(exits[j]);
        allowed[i][j] = domain[x][w] || (comp[w] >= 0 && touched_x[static_cast<std::size_t>(comp[w])]);
      }
    }
    if (const std::vector<std::size_t> hall = hall_violator(allowed, exits.size()); !hall.empty()) {
      domain[u][v] = 0;
      changed = true;
      proofs::ExitStep step;
      step.kind = proofs::ExitStep::Kind::exit;
      step.sub = id_of(u);
      step.at = id_of(v);
      for (const std::size_t i : hall) step.hall.push_back(graph::ModuleId{static_cast<std::uint32_t>(adj1[u][i])});
      e.log.steps.push_back(std::move(step));
    }
  }
}

}  // namespace

ExitRefutation failed_exit_condition(const graph::Design& sub, const graph::Design& super,
                                     const mrs::Deadline& deadline) {
  const std::size_t n1 = sub.module_count();
  const std::size_t n2 = super.module_count();
  if (n1 == 0 || n1 > n2 || n1 * n2 > kExitConditionMaxPairs) return {};
  Exits e{sub, super, n1, n2, adjacency_of(sub), adjacency_of(super), {}, {}, std::vector<char>(n2, 0)};
  auto& domain = e.domain;
  domain.assign(n1, std::vector<char>(n2, 0));
  for (std::size_t u = 0; u < n1; ++u) {
    for (std::size_t v = 0; v < n2; ++v) {
      domain[u][v] =
          e.adj2[v].size() >= e.adj1[u].size() && sub.modules()[u].functions.subset_of(super.modules()[v].functions);
    }
  }
  std::map<std::vector<std::string>, std::vector<std::size_t>> classes;
  for (std::size_t u = 0; u < n1; ++u) {
    if (!sub.modules()[u].functions.empty()) classes[sub.modules()[u].functions.names()].push_back(u);
  }
  for (int pass = 0; pass < kPasses; ++pass) {
    bool changed = false;
    std::vector<char> forced(n2, 0);
    if (auto why = force_images(e, classes, forced, changed)) return std::move(*why);
    if (auto why = empty_domain(e)) return std::move(*why);
    // Exits.
    std::vector<int> comp(n2, -1);
    std::vector<int> queue;
    for (std::size_t v = 0; v < n2; ++v) {
      bool wanted = false;
      for (std::size_t u = 0; u < n1 && !wanted; ++u) wanted = domain[u][v] != 0;
      if (!wanted) continue;
      if (deadline.expired()) return {};
      const int label = components_without(e.adj2, forced, v, comp, queue);
      exits_at(e, v, comp, label, changed);
    }
    if (auto why = empty_domain(e)) return std::move(*why);
    if (!changed) break;
  }
  return {};
}

}  // namespace mrs::embedding::detail
