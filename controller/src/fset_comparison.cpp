// SPDX-License-Identifier: BSD-3-Clause
// The FSET-against-SET experiment (fset_comparison.hpp): builds the pairs, decides each with every variant and
// sums their work.
#include "mrs/controller/fset_comparison.hpp"

#include <algorithm>
#include <vector>

#include "mrs/embedding/embed.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/generators.hpp"

namespace mrs::controller {

FsetComparison compare_fset_with_set(const FsetComparisonParams& params) {
  using embedding::Algorithm;
  using embedding::Answer;
  FsetComparison m;
  m.pairs = params.pairs;
  m.super = params.super_modules;
  m.sub = params.sub_modules;
  for (std::size_t s = 1; s <= m.pairs; ++s) {
    const graph::Design super = graph::random_polycube_tree(m.super, s);
    const std::vector<int> dist = graph::hop_distances(super, graph::ModuleId{0});
    std::vector<graph::ModuleId> order = super.ids();
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return dist[a.index()] < dist[b.index()]; });
    order.resize(m.sub);
    std::sort(order.begin(), order.end());
    const graph::Design sub = graph::induced_subdesign(super, order);
    embedding::EmbedParams p;
    p.seed = s;
    p.necessary_conditions = false;  // measure the algorithms' own work
    p.ts_percent = params.ts_percent;
    const auto run = [&](Algorithm a) {
      p.algorithm = a;
      p.deadline = mrs::Deadline::after(params.time_limit_seconds);  // per decision
      return embedding::decide(sub, super, p);
    };
    const auto naive = run(Algorithm::set_naive);
    const auto fset = run(Algorithm::fset);
    const auto uniform = run(Algorithm::fset_uniform);
    const auto ranked = run(Algorithm::fset_ranked);
    p.fset_stop_after_candidates = true;
    const auto stopped = run(Algorithm::fset);
    bool any_undecided = false;
    for (const auto* r : {&naive, &fset, &uniform, &ranked})
      any_undecided = any_undecided || r->answer == Answer::undecided;
    if (any_undecided) {
      ++m.undecided;
      continue;
    }
    for (const auto* r : {&fset, &uniform, &ranked}) m.disagreements += r->answer != naive.answer ? 1 : 0;
    const auto add = [](FsetWork& w, const embedding::EmbedResult& r) {
      w.seconds += r.stats.seconds;
      w.iterations += r.stats.iterations;
      w.energy += r.stats.energy;
    };
    add(m.naive, naive);
    add(m.fset, fset);
    add(m.uniform, uniform);
    add(m.ranked, ranked);
    if (fset.stats.fset && fset.stats.fset->first_candidate_succeeded) ++m.first_candidate;
    if (naive.answer == Answer::yes && stopped.answer == Answer::no) ++m.stopped_false_no;
  }
  return m;
}

}  // namespace mrs::controller
