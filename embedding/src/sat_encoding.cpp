// SPDX-License-Identifier: BSD-3-Clause
// The CNF of sat_encoding.hpp. proofs/src/clausal_encoding.cpp builds the same one independently; a change here
// must be made there too (the clausal certificate's check fails otherwise, it never passes wrongly).
#include "sat_encoding.hpp"

#include <cstdint>
#include <vector>

namespace mrs::embedding::detail {
namespace {

using graph::Design;
using graph::ModuleId;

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
  std::vector<int> src, dst, outs, ins, clause;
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
    for (const int o : outs) {
      clause.assign(1, -o);
      clause.insert(clause.end(), src.begin(), src.end());
      b.clause(clause);
    }
    for (const int i : ins) {
      clause.assign(1, -i);
      clause.insert(clause.end(), dst.begin(), dst.end());
      b.clause(clause);
    }
    for (const int s : src) {
      clause.assign(1, -s);
      clause.insert(clause.end(), outs.begin(), outs.end());
      b.clause(clause);
    }
    for (const int d : dst) {
      clause.assign(1, -d);
      clause.insert(clause.end(), ins.begin(), ins.end());
      b.clause(clause);
    }
    b.at_most_one(outs);
    b.at_most_one(ins);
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
  return cnf;
}

}  // namespace mrs::embedding::detail
