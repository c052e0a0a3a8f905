// SPDX-License-Identifier: BSD-3-Clause
// The CNF of sat_encoding.hpp. proofs/src/clausal_encoding.cpp builds the same one independently; a change here
// must be made there too (the clausal certificate's check fails otherwise, it never passes wrongly).
#include "sat_encoding.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace mrs::embedding::detail {
namespace {

using graph::Design;
using graph::ModuleId;

// Super modules up to this degree get the used-link counts (E): C(6, 3) = 20 clauses per count at most.
constexpr std::size_t kMaxCountedDegree = 6;

ModuleId id(std::size_t i) { return ModuleId{static_cast<std::uint32_t>(i)}; }

bool compatible(const Design& sub, ModuleId u, const Design& super, ModuleId v) {
  return super.degree(v) >= sub.degree(u) && sub.module(u).functions.subset_of(super.module(v).functions);
}

struct Builder {
  SatEncoding& cnf;
  int fresh() { return ++cnf.variables; }
  void clause(const std::vector<int>& lits) {
    cnf.clauses.insert(cnf.clauses.end(), lits.begin(), lits.end());
    cnf.clauses.push_back(0);
    ++cnf.clause_count;
  }
  void clause2(int a, int b) { clause({a, b}); }
  /// lhs → one of rhs.
  void clause_implies(int lhs, const std::vector<int>& rhs) {
    cnf.clauses.push_back(-lhs);
    cnf.clauses.insert(cnf.clauses.end(), rhs.begin(), rhs.end());
    cnf.clauses.push_back(0);
    ++cnf.clause_count;
  }
  /// At most one of `lits`: pairwise up to 5 literals, else a sequential counter (Sinz 2005) of |lits| − 1
  /// new variables.
  void at_most_one(const std::vector<int>& lits) {
    const std::size_t k = lits.size();
    if (k <= 1) return;
    if (k <= 5) {
      for (std::size_t i = 0; i < k; ++i)
        for (std::size_t j = i + 1; j < k; ++j) clause2(-lits[i], -lits[j]);
      return;
    }
    const int first = cnf.variables + 1;
    for (std::size_t i = 0; i + 1 < k; ++i) (void)fresh();
    for (std::size_t i = 0; i < k; ++i) {
      const int s = first + static_cast<int>(i);
      if (i + 1 < k) clause2(-lits[i], s);
      if (i > 0) {
        clause2(-(s - 1), -lits[i]);
        if (i + 1 < k) clause2(-(s - 1), s);
      }
    }
  }
};

/// The at most two literals that let `v` play role x(end, v) or p(a, v).
void either(std::vector<int>& out, int x, int p) {
  out.clear();
  if (x != 0) out.push_back(x);
  if (p != 0) out.push_back(p);
}

void flow_clauses(Builder& b, const Design& super, const SatEncoding::Arc& arc, const std::vector<int>& p) {
  const SatEncoding& cnf = b.cnf;
  const std::size_t n2 = cnf.super_modules;
  std::vector<int> src, dst, outs, ins;
  for (std::size_t v = 0; v < n2; ++v) {
    either(src, cnf.x[arc.s.index() * n2 + v], p[v]);
    either(dst, cnf.x[arc.t.index() * n2 + v], p[v]);
    outs.clear();
    ins.clear();
    const auto nb = super.neighbours(id(v));
    for (std::size_t k = 0; k < nb.size(); ++k) {
      if (const int e = arc.step[cnf.offset[v] + k]; e != 0) outs.push_back(e);
      const std::size_t w = nb[k].index();
      const auto wn = super.neighbours(nb[k]);
      for (std::size_t j = 0; j < wn.size(); ++j) {
        if (wn[j].index() == v && arc.step[cnf.offset[w] + j] != 0) ins.push_back(arc.step[cnf.offset[w] + j]);
      }
    }
    for (const int o : outs) b.clause_implies(o, src);
    for (const int i : ins) b.clause_implies(i, dst);
    for (const int s : src) b.clause_implies(s, outs);
    for (const int d : dst) b.clause_implies(d, ins);
    b.at_most_one(outs);
    b.at_most_one(ins);
  }
}

/// The step variable e(a, from → to), 0 if none.
int step_of(const Design& super, const SatEncoding& cnf, const SatEncoding::Arc& arc, std::size_t from,
            std::size_t to) {
  const auto nb = super.neighbours(id(from));
  for (std::size_t k = 0; k < nb.size(); ++k)
    if (nb[k].index() == to) return arc.step[cnf.offset[from] + k];
  return 0;
}

/// Calls f on every subset of `lits` of size k (in lexicographic order of positions).
template <typename F>
void each_subset(const std::vector<int>& lits, std::size_t k, std::vector<int>& chosen, std::size_t from, F&& f) {
  if (chosen.size() == k) {
    f(chosen);
    return;
  }
  for (std::size_t i = from; i + (k - chosen.size()) <= lits.size(); ++i) {
    chosen.push_back(lits[i]);
    each_subset(lits, k, chosen, i + 1, f);
    chosen.pop_back();
  }
}

/// (D) and (E) of sat_encoding.hpp: the link-usage variables and the counts of used links per super module.
void link_usage_clauses(Builder& b, const Design& sub, const Design& super, const std::vector<std::vector<int>>& p) {
  SatEncoding& cnf = b.cnf;
  const std::size_t n2 = cnf.super_modules;
  std::vector<int> used(cnf.offset[n2], 0);  // used[offset(v) + k]: the link from v to its k-th neighbour
  std::vector<int> es, clause;
  for (std::size_t v = 0; v < n2; ++v) {
    const auto nb = super.neighbours(id(v));
    for (std::size_t k = 0; k < nb.size(); ++k) {
      const std::size_t w = nb[k].index();
      if (w <= v) continue;
      es.clear();
      for (const SatEncoding::Arc& arc : cnf.arcs)
        if (const int e = arc.step[cnf.offset[v] + k]; e != 0) es.push_back(e);
      for (const SatEncoding::Arc& arc : cnf.arcs)
        if (const int e = step_of(super, cnf, arc, w, v); e != 0) es.push_back(e);
      const int l = b.fresh();
      used[cnf.offset[v] + k] = l;
      const auto wn = super.neighbours(nb[k]);
      for (std::size_t j = 0; j < wn.size(); ++j)
        if (wn[j].index() == v) used[cnf.offset[w] + j] = l;
      for (const int e : es) b.clause2(-e, l);
      b.clause_implies(l, es);
      b.at_most_one(es);
    }
  }
  std::vector<int> links, chosen;
  for (std::size_t v = 0; v < n2; ++v) {
    if (super.degree(id(v)) > kMaxCountedDegree) continue;
    links.assign(used.begin() + static_cast<std::ptrdiff_t>(cnf.offset[v]),
                 used.begin() + static_cast<std::ptrdiff_t>(cnf.offset[v + 1]));
    std::vector<std::pair<int, std::size_t>> things;
    for (std::size_t u = 0; u < cnf.sub_modules; ++u)
      if (cnf.x[u * n2 + v] != 0) things.emplace_back(cnf.x[u * n2 + v], sub.degree(id(u)));
    for (std::size_t a = 0; a < p.size(); ++a)
      if (p[a][v] != 0) things.emplace_back(p[a][v], 2);
    for (const auto& held : things) {
      // Named copies, not a structured binding: clang 14 (the fuzz build) cannot capture bindings in lambdas.
      const int lit = held.first;
      const std::size_t k = held.second;
      if (k <= links.size()) {
        each_subset(links, links.size() - k + 1, chosen, 0,
                    [&](const std::vector<int>& set) { b.clause_implies(lit, set); });
      }
      if (k < links.size()) {
        each_subset(links, k + 1, chosen, 0, [&](const std::vector<int>& set) {
          clause.assign(1, -lit);
          for (const int q : set) clause.push_back(-q);
          b.clause(clause);
        });
      }
    }
    std::vector<int> holders;
    for (const auto& thing : things) holders.push_back(thing.first);
    for (const int q : links) b.clause_implies(q, holders);
  }
}

}  // namespace

std::size_t sat_step_bound(const Design& sub, const Design& super) { return 2 * sub.link_count() * super.link_count(); }

SatEncoding encode_embedding(const Design& sub, const Design& super) {
  SatEncoding cnf;
  Builder b{cnf};
  const std::size_t n1 = sub.module_count();
  const std::size_t n2 = super.module_count();
  cnf.sub_modules = n1;
  cnf.super_modules = n2;
  cnf.x.assign(n1 * n2, 0);
  for (std::size_t u = 0; u < n1; ++u)
    for (std::size_t v = 0; v < n2; ++v)
      if (compatible(sub, id(u), super, id(v))) cnf.x[u * n2 + v] = b.fresh();
  cnf.offset.assign(n2 + 1, 0);
  for (std::size_t v = 0; v < n2; ++v) cnf.offset[v + 1] = cnf.offset[v] + super.degree(id(v));
  std::vector<std::vector<int>> p(sub.link_count(), std::vector<int>(n2, 0));
  for (std::size_t a = 0; a < sub.link_count(); ++a) {
    const graph::Link link = sub.links()[a];
    SatEncoding::Arc arc{link.a.index() < link.b.index() ? link.a : link.b,
                         link.a.index() < link.b.index() ? link.b : link.a, std::vector<int>(cnf.offset[n2], 0)};
    for (std::size_t v = 0; v < n2; ++v)
      if (super.degree(id(v)) >= 2) p[a][v] = b.fresh();
    for (std::size_t v = 0; v < n2; ++v) {
      if (cnf.x[arc.s.index() * n2 + v] == 0 && p[a][v] == 0) continue;
      const auto nb = super.neighbours(id(v));
      for (std::size_t k = 0; k < nb.size(); ++k) {
        if (cnf.x[arc.t.index() * n2 + nb[k].index()] != 0 || p[a][nb[k].index()] != 0)
          arc.step[cnf.offset[v] + k] = b.fresh();
      }
    }
    cnf.arcs.push_back(std::move(arc));
  }
  std::vector<int> lits;
  for (std::size_t u = 0; u < n1; ++u) {
    lits.clear();
    for (std::size_t v = 0; v < n2; ++v)
      if (cnf.x[u * n2 + v] != 0) lits.push_back(cnf.x[u * n2 + v]);
    b.clause(lits);
    b.at_most_one(lits);
  }
  for (std::size_t v = 0; v < n2; ++v) {
    lits.clear();
    for (std::size_t u = 0; u < n1; ++u)
      if (cnf.x[u * n2 + v] != 0) lits.push_back(cnf.x[u * n2 + v]);
    for (std::size_t a = 0; a < sub.link_count(); ++a)
      if (p[a][v] != 0) lits.push_back(p[a][v]);
    b.at_most_one(lits);
  }
  for (std::size_t a = 0; a < sub.link_count(); ++a) flow_clauses(b, super, cnf.arcs[a], p[a]);
  link_usage_clauses(b, sub, super, p);
  return cnf;
}

}  // namespace mrs::embedding::detail
