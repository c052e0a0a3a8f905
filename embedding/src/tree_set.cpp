// SPDX-License-Identifier: BSD-3-Clause
// The tree algorithms of docs/design/embedding.md. Notation follows the spec: R(u, w | x) "subtree(u) embeds in B(w|x)
// with u ↦ w", D(c, y | w) "subtree(c) embeds somewhere in B(y|w), reached from w through y".
//
// Layout. S2 is kept in CSR form: the directed link w → nbr_j(w) has index off[w] + j, and D(c, nbr_j(w) | w) is
// bit off[w] + j of row c of table D (2|M2| - 2 bits per sub module). R(u, w | x) is bit base(w) + slot of row u
// of table R, base(w) = off[w] + w, slot 0 for x = ⊥ and 1 + j for x = nbr_j(w): 3|M2| - 2 bits per sub module.
// At (|M1|, |M2|) = (2000, 4000) both tables together are 40 M bits = 5 MB, so nothing is discarded and the
// witness is recovered by re-running the small matchings along the winning branch only.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <memory>
#include <new>
#include <numeric>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "mrs/core/assert.hpp"
#include "mrs/core/random.hpp"
#include "set_tables.hpp"

namespace mrs::embedding::detail {
namespace tree_tables {

/// The root of S1 for the ranked variant: highest degree (strongest filter on h(r1)), then most functions.
std::uint32_t ranked_sub_root(const graph::Design& sub) {
  std::uint32_t best = 0;
  for (std::uint32_t v = 1; v < sub.module_count(); ++v) {
    const graph::ModuleId a{v};
    const graph::ModuleId b{best};
    if (sub.degree(a) > sub.degree(b) ||
        (sub.degree(a) == sub.degree(b) && sub.module(a).functions.size() > sub.module(b).functions.size())) {
      best = v;
    }
  }
  return best;
}

/// Candidates w for h(r1) that pass every necessary condition: functions, degree, and branch sizes (the
/// subtrees hanging off r1 need distinct branches at w, each at least as large). Any embedding puts r1 on such
/// a w, and the rooting at w then finds it, so the other rootings can be skipped without losing exactness.
static std::vector<std::uint32_t> ranked_candidates(const SetTables& t, std::uint64_t seed) {
  const RootedSub& s1 = t.sub_tree();
  const SuperTree& s2 = t.super_tree();
  std::vector<std::uint32_t> need;
  for (const std::uint32_t c : s1.children(s1.root)) need.push_back(s1.subtree_size[c]);
  std::sort(need.rbegin(), need.rend());

  const SuperRooting rooting = root_super(s2, 0);
  std::vector<std::uint32_t> size(s2.n, 1);
  for (std::size_t i = rooting.order.size(); i-- > 1;) {
    const std::uint32_t y = rooting.order[i];
    size[s2.nbr[rooting.up_edge[y]]] += size[y];
  }
  std::vector<std::uint32_t> candidates;
  std::vector<std::uint32_t> have;
  for (std::uint32_t w = 0; w < s2.n; ++w) {
    if (!t.compat().ok(s1.root, w) || s2.degree(w) < need.size()) continue;
    have.clear();
    for (std::uint32_t e = s2.off[w]; e < s2.off[w + 1]; ++e) {
      const std::uint32_t v = s2.nbr[e];
      const bool v_is_child = rooting.up_edge[v] != kNone && s2.nbr[rooting.up_edge[v]] == w;
      have.push_back(v_is_child ? size[v] : s2.n - size[w]);
    }
    std::sort(have.rbegin(), have.rend());
    bool fits = true;
    for (std::size_t i = 0; i < need.size() && fits; ++i) fits = have[i] >= need[i];
    if (fits) candidates.push_back(w);
  }
  // Among candidates, higher degree first (more room for the children of r1); a seeded shuffle breaks ties.
  std::mt19937_64 rng(seed);
  mrs::shuffle(candidates.begin(), candidates.end(), rng);
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return s2.degree(a) > s2.degree(b); });
  return candidates;
}

std::vector<std::uint32_t> root_order(const SetTables& t, RootOrder order, double ts_percent, std::uint64_t seed) {
  const std::uint32_t n2 = t.super_tree().n;
  std::vector<std::uint32_t> roots(n2);
  std::iota(roots.begin(), roots.end(), 0U);
  switch (order) {
    case RootOrder::random: {
      std::mt19937_64 rng(seed);
      mrs::shuffle(roots.begin(), roots.end(), rng);
      return roots;
    }
    case RootOrder::fset_sample: {
      // Root selection: Ns = ⌈Ts·|M2|/100⌉ training roots drawn uniformly without replacement (a partial
      // Fisher–Yates shuffle); morphology formation: the remaining rootings, in random order. A stream of its
      // own, so that FSET and naive SET with one seed are independent draws.
      std::mt19937_64 rng(seed ^ 0xF5E7'0000'0000'0001ULL);
      const auto sample =
          static_cast<std::uint32_t>(std::min<double>(n2, std::ceil(ts_percent * static_cast<double>(n2) / 100.0)));
      for (std::uint32_t i = 0; i < sample; ++i) {
        std::swap(roots[i], roots[mrs::uniform_size(rng, i, n2 - 1)]);
      }
      mrs::shuffle(roots.begin() + sample, roots.end(), rng);
      return roots;
    }
    case RootOrder::ranked:
      return ranked_candidates(t, seed);
  }
  return roots;
}

/// Undecided, before anything is allocated, when the tables would exceed the memory limit.
std::optional<StageOutcome> over_memory_limit(const graph::Design& sub, const graph::Design& super,
                                              const StageLimits& limits, Stage stage) {
  const std::uint64_t need = SetTables::table_bytes(sub, super);
  if (need <= limits.table_bytes_limit) return std::nullopt;
  StageOutcome out;
  out.stage = stage;
  out.note = "the SET tables would need " + mebibytes(need) + ", above the memory limit of " +
             mebibytes(limits.table_bytes_limit) + " (EmbedParams::table_memory_limit_bytes, --memory-limit)";
  return out;
}

/// Naive-SET rootings of S2 at `roots` in order, S1 rooted as `t` was built; the first success is a yes.
/// answer = no when every root failed (complete only when `roots` is every module of S2).
StageOutcome try_rootings(SetTables& t, std::span<const std::uint32_t> roots, const StageLimits& limits) {
  const std::uint32_t r1 = t.sub_tree().root;
  StageOutcome out;
  out.stage = Stage::set_rootings;
  for (const std::uint32_t r2 : roots) {
    if (past(limits)) {
      out.answer = Answer::undecided;
      out.note = "time limit reached after " + std::to_string(out.stats.iterations) + " rootings";
      out.stats.messages = t.messages();
      return out;
    }
    ++out.stats.iterations;
    const SuperRooting rooting = root_super(t.super_tree(), r2);
    bool alive = true;
    for (const std::uint32_t u : t.sub_tree().post_order) {
      // One rooting of a large pair can take seconds: the limit is checked per sub module, not per rooting.
      if (past(limits)) {
        out.answer = Answer::undecided;
        out.note = "time limit reached during rooting " + std::to_string(out.stats.iterations);
        out.stats.messages = t.messages();
        return out;
      }
      if (!t.fill_r_rooted(u, rooting)) {
        alive = false;  // this subtree fits nowhere under this rooting: try the next root
        break;
      }
      t.fill_d_downwards(u, rooting);
    }
    if (!alive) continue;
    for (std::uint32_t w = 0; w < t.super_tree().n; ++w) {
      const std::uint32_t parent_j = rooting.up_edge[w] == kNone ? kNone : rooting.up_edge[w] - t.super_tree().off[w];
      if (t.r_holds(r1, w, parent_j)) {
        out.answer = Answer::yes;
        out.stats.messages = t.messages();
        out.witness = t.recover(w, parent_j);
        return out;
      }
    }
  }
  out.answer = Answer::no;
  out.stats.messages = t.messages();
  return out;
}

}  // namespace tree_tables

using namespace tree_tables;

StageOutcome set_two_pass(const graph::Design& sub, const graph::Design& super, const StageLimits& limits) {
  if (auto refused = over_memory_limit(sub, super, limits, Stage::set)) return *refused;
  SetTables t(sub, super, 0);
  const SuperRooting rooting = root_super(t.super_tree(), 0);
  StageOutcome out;
  out.stage = Stage::set;
  out.stats.iterations = 1;
  for (const std::uint32_t u : t.sub_tree().post_order) {
    if (past(limits)) {
      out.answer = Answer::undecided;
      out.note = "time limit reached during the SET passes";
      out.stats.messages = t.messages();
      return out;
    }
    if (!t.fill_r_all_states(u)) {
      out.answer = Answer::no;
      out.note = "the subtree of module " + sub.module(graph::ModuleId{u}).label.to_string() +
                 " embeds nowhere in the super-design";
      out.stats.messages = t.messages();
      out.certificate = proofs::NoCertificate{tree_refutation(t, u)};
      return out;
    }
    t.fill_d_both_directions(u, rooting);
  }
  out.stats.messages = t.messages();
  const std::uint32_t r1 = t.sub_tree().root;
  for (std::uint32_t w = 0; w < t.super_tree().n; ++w) {
    if (t.r_holds(r1, w, kNone)) {
      out.answer = Answer::yes;
      out.witness = t.recover(w, kNone);
      return out;
    }
  }
  out.answer = Answer::no;
  out.note = "R(r1, w | ⊥) is false for every module w of the super-design";
  out.certificate = proofs::NoCertificate{tree_refutation(t, r1)};
  return out;
}

StageOutcome set_rootings(const graph::Design& sub, const graph::Design& super, RootOrder order, double ts_percent,
                          const StageLimits& limits) {
  if (auto refused = over_memory_limit(sub, super, limits, Stage::set_rootings)) return *refused;
  const std::uint32_t r1 = order == RootOrder::ranked ? ranked_sub_root(sub) : 0;
  SetTables t(sub, super, r1);
  const std::vector<std::uint32_t> roots = root_order(t, order, ts_percent, limits.seed);
  StageOutcome out = try_rootings(t, roots, limits);
  if (out.answer == Answer::no) {
    out.note = order == RootOrder::ranked
                   ? "no rooting at a module that passes the necessary conditions succeeds"
                   : "all " + std::to_string(roots.size()) + " rootings of the super-design fail";
  }
  return out;
}

}  // namespace mrs::embedding::detail