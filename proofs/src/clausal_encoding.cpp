// SPDX-License-Identifier: BSD-3-Clause
// The embedding CNF of a clausal certificate (no_certificate.hpp, ClausalCertificate), built from the two designs
// by proofs/ alone, written from the definition in docs/design/embedding.md ("The SAT stage"), not from the
// embedding layer's encoder. The numbering is the contract with the proof's literals:
//   1. x(u, v), u then v ascending, for v compatible with u (functions ⊇, degree ≥);
//   2. per sub link a in link order, ends s < t: p(a, v) for each super module v of degree ≥ 2, v ascending; then
//      e(a, v, w) for v ascending and w among v's neighbours ascending, when x(s, v) or p(a, v) exists and x(t, w)
//      or p(a, w) exists;
//   3. counter variables of the at-most-one constraints (over more than 5 literals: Sinz's sequential counter,
//      k − 1 variables for k literals) in the order the constraints are listed:
//      (A) per u: its x literals, at least one and at most one;
//      (B) per v: at most one of x(·, v) for u ascending, then p(a, v) for a ascending;
//      (C) per link a, per v ascending: e out of v → x(s, v) ∨ p(a, v); e into v → x(t, v) ∨ p(a, v); the converse
//          implications (x(s, v) → some step out, p(a, v) → some step out, x(t, v) → some step in, p(a, v) → some
//          step in); at most one step out, then at most one step in (steps listed in neighbour order).
//      (D) per super link {v, w}, v ascending, w among v's neighbours ascending with w > v: a new variable l(v, w),
//          then e → l for each step crossing it (e(a, v, w) for a ascending, then e(a, w, v) for a ascending),
//          l → one of those steps, and at most one of them (its counters numbered here);
//      (E) per super module v of degree at most 6, its links L in neighbour order: for x(u, v) (u ascending) with
//          k = deg(u), then p(a, v) (a ascending) with k = 2: every subset of |L| − k + 1 links holds a used one,
//          and (k < |L|) no k + 1 links are all used; then each used link of v → one of those x and p literals.
// The order of clauses does not matter to the check; the order of counter variables does.
#include <cstdint>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "certificate_rules.hpp"

namespace mrs::proofs::detail {
namespace {

struct Formula {
  ClausalFormula& f;
  void add(std::initializer_list<int> lits) {
    f.literals.insert(f.literals.end(), lits);
    f.literals.push_back(0);
  }
  void add(const std::vector<int>& lits) {
    f.literals.insert(f.literals.end(), lits.begin(), lits.end());
    f.literals.push_back(0);
  }
  void implies_some(int lhs, const std::vector<int>& rhs) {
    f.literals.push_back(-lhs);
    f.literals.insert(f.literals.end(), rhs.begin(), rhs.end());
    f.literals.push_back(0);
  }
  void at_most_one(const std::vector<int>& lits) {
    const std::size_t k = lits.size();
    if (k < 2) return;
    if (k <= 5) {
      for (std::size_t i = 0; i + 1 < k; ++i)
        for (std::size_t j = i + 1; j < k; ++j) add({-lits[i], -lits[j]});
      return;
    }
    // s_i: one of lits[0..i] is true.
    std::vector<int> s(k - 1);
    for (int& v : s) v = ++f.variables;
    for (std::size_t i = 0; i + 1 < k; ++i) add({-lits[i], s[i]});
    for (std::size_t i = 1; i < k; ++i) {
      add({-s[i - 1], -lits[i]});
      if (i + 1 < k) add({-s[i - 1], s[i]});
    }
  }
};

ModuleId mid(std::size_t i) { return ModuleId{static_cast<std::uint32_t>(i)}; }

struct StepVar {
  std::size_t tail;
  std::size_t head;
  int var;
};

/// Every choice of `size` members of `pool`, passed to `emit` (positions increasing).
void choose(const std::vector<int>& pool, std::size_t size, std::size_t first, std::vector<int>& picked,
            const std::function<void(const std::vector<int>&)>& emit) {
  if (picked.size() == size) {
    emit(picked);
    return;
  }
  for (std::size_t i = first; i < pool.size() && pool.size() - i >= size - picked.size(); ++i) {
    picked.push_back(pool[i]);
    choose(pool, size, i + 1, picked, emit);
    picked.pop_back();
  }
}

/// (D) and (E) above.
void link_counts(Formula& cnf, const Design& sub, const Design& super, const std::vector<std::vector<int>>& x,
                 const std::vector<std::vector<int>>& p, const std::vector<std::vector<StepVar>>& steps) {
  const std::size_t n2 = super.module_count();
  std::vector<std::map<std::pair<std::size_t, std::size_t>, int>> step_at(steps.size());
  for (std::size_t a = 0; a < steps.size(); ++a)
    for (const StepVar& st : steps[a]) step_at[a][{st.tail, st.head}] = st.var;
  std::map<std::pair<std::size_t, std::size_t>, int> used;  // (min, max) -> l
  for (std::size_t v = 0; v < n2; ++v) {
    for (const ModuleId wid : super.neighbours(mid(v))) {
      const std::size_t w = wid.index();
      if (w <= v) continue;
      std::vector<int> crossing;
      for (const auto& at : step_at)
        if (const auto it = at.find({v, w}); it != at.end()) crossing.push_back(it->second);
      for (const auto& at : step_at)
        if (const auto it = at.find({w, v}); it != at.end()) crossing.push_back(it->second);
      const int l = ++cnf.f.variables;
      used[{v, w}] = l;
      for (const int e : crossing) cnf.add({-e, l});
      cnf.implies_some(l, crossing);
      cnf.at_most_one(crossing);
    }
  }
  std::vector<int> picked;
  for (std::size_t v = 0; v < n2; ++v) {
    if (super.degree(mid(v)) > 6) continue;
    std::vector<int> links;
    for (const ModuleId wid : super.neighbours(mid(v)))
      links.push_back(used.at({std::min(v, wid.index()), std::max(v, wid.index())}));
    std::vector<std::pair<int, std::size_t>> holders;
    for (std::size_t u = 0; u < x.size(); ++u)
      if (x[u][v] != 0) holders.emplace_back(x[u][v], sub.degree(mid(u)));
    for (std::size_t a = 0; a < p.size(); ++a)
      if (p[a][v] != 0) holders.emplace_back(p[a][v], 2);
    std::vector<int> holder_lits;
    for (const auto& held : holders) {
      // Named copies, not a structured binding: clang 14 (the fuzz build) cannot capture bindings in lambdas.
      const int lit = held.first;
      const std::size_t k = held.second;
      holder_lits.push_back(lit);
      if (k <= links.size())
        choose(links, links.size() - k + 1, 0, picked, [&](const std::vector<int>& s) { cnf.implies_some(lit, s); });
      if (k < links.size())
        choose(links, k + 1, 0, picked, [&](const std::vector<int>& s) {
          std::vector<int> c{-lit};
          for (const int q : s) c.push_back(-q);
          cnf.add(c);
        });
    }
    for (const int q : links) cnf.implies_some(q, holder_lits);
  }
}

}  // namespace

ClausalFormula embedding_formula(const Design& sub, const Design& super) {
  ClausalFormula out;
  Formula cnf{out};
  const std::size_t n1 = sub.module_count();
  const std::size_t n2 = super.module_count();
  const std::size_t links = sub.link_count();
  // x[u][v]
  std::vector<std::vector<int>> x(n1, std::vector<int>(n2, 0));
  for (std::size_t u = 0; u < n1; ++u)
    for (std::size_t v = 0; v < n2; ++v)
      if (compatible(sub, mid(u), super, mid(v))) x[u][v] = ++out.variables;
  // p[a][v], and the steps as (tail, head, variable) triples per link.
  std::vector<std::vector<int>> p(links, std::vector<int>(n2, 0));
  std::vector<std::vector<StepVar>> steps(links);
  std::vector<std::size_t> s_end(links), t_end(links);
  for (std::size_t a = 0; a < links; ++a) {
    const graph::Link l = sub.links()[a];
    s_end[a] = std::min(l.a.index(), l.b.index());
    t_end[a] = std::max(l.a.index(), l.b.index());
    for (std::size_t v = 0; v < n2; ++v)
      if (super.degree(mid(v)) >= 2) p[a][v] = ++out.variables;
    for (std::size_t v = 0; v < n2; ++v) {
      if (x[s_end[a]][v] == 0 && p[a][v] == 0) continue;
      for (const ModuleId w : super.neighbours(mid(v))) {
        if (x[t_end[a]][w.index()] != 0 || p[a][w.index()] != 0) steps[a].push_back({v, w.index(), ++out.variables});
      }
    }
  }
  std::vector<int> lits;
  for (std::size_t u = 0; u < n1; ++u) {  // (A)
    lits.clear();
    for (std::size_t v = 0; v < n2; ++v)
      if (x[u][v] != 0) lits.push_back(x[u][v]);
    cnf.add(lits);
    cnf.at_most_one(lits);
  }
  for (std::size_t v = 0; v < n2; ++v) {  // (B)
    lits.clear();
    for (std::size_t u = 0; u < n1; ++u)
      if (x[u][v] != 0) lits.push_back(x[u][v]);
    for (std::size_t a = 0; a < links; ++a)
      if (p[a][v] != 0) lits.push_back(p[a][v]);
    cnf.at_most_one(lits);
  }
  std::vector<std::vector<int>> out_of(n2), into(n2);
  for (std::size_t a = 0; a < links; ++a) {  // (C)
    for (auto& o : out_of) o.clear();
    for (auto& i : into) i.clear();
    // Steps are listed by tail then head ascending: out_of[v] is in v's neighbour order, and so is into[v]
    // (tails ascending).
    for (const StepVar& st : steps[a]) {
      out_of[st.tail].push_back(st.var);
      into[st.head].push_back(st.var);
    }
    for (std::size_t v = 0; v < n2; ++v) {
      std::vector<int> start, end;
      if (x[s_end[a]][v] != 0) start.push_back(x[s_end[a]][v]);
      if (p[a][v] != 0) start.push_back(p[a][v]);
      if (x[t_end[a]][v] != 0) end.push_back(x[t_end[a]][v]);
      if (p[a][v] != 0) end.push_back(p[a][v]);
      for (const int e : out_of[v]) cnf.implies_some(e, start);
      for (const int e : into[v]) cnf.implies_some(e, end);
      for (const int s : start) cnf.implies_some(s, out_of[v]);
      for (const int t : end) cnf.implies_some(t, into[v]);
      cnf.at_most_one(out_of[v]);
      cnf.at_most_one(into[v]);
    }
  }
  link_counts(cnf, sub, super, x, p, steps);
  return out;
}

}  // namespace mrs::proofs::detail
