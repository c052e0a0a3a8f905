// SPDX-License-Identifier: BSD-3-Clause
// FSET, the thesis' two-stage tree algorithm (docs/design/embedding.md): training trees of sampled modules pick
// candidate roots, then the rootings of the super-design are tried (SetTables and the rooting loop: set_tables.hpp).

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

using namespace tree_tables;

namespace {

/// `count` distinct indices of 0..n-1, drawn uniformly (a partial Fisher–Yates shuffle).
std::vector<std::uint32_t> draw_sample(std::uint32_t n, std::uint32_t count, std::mt19937_64& rng) {
  std::vector<std::uint32_t> all(n);
  std::iota(all.begin(), all.end(), 0U);
  for (std::uint32_t i = 0; i < count; ++i) {
    std::swap(all[i], all[mrs::uniform_size(rng, i, n - 1)]);
  }
  all.resize(count);
  return all;
}

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

TrainingTree training_tree(const graph::Design& tree, const std::vector<std::uint32_t>& sample) {
  const auto n = static_cast<std::uint32_t>(tree.module_count());
  std::vector<char> sampled(n, 0);
  for (const std::uint32_t v : sample) sampled[v] = 1;
  // Rooted at sample[0], a module lies on a path between two samples iff its subtree holds a sample.
  std::vector<std::uint32_t> parent(n, kNone);
  std::vector<std::uint32_t> order{sample.front()};
  std::vector<char> seen(n, 0);
  seen[sample.front()] = 1;
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (const graph::ModuleId m : tree.neighbours(graph::ModuleId{order[i]})) {
      if (seen[m.value] == 0) {
        seen[m.value] = 1;
        parent[m.value] = order[i];
        order.push_back(m.value);
      }
    }
  }
  std::vector<std::uint32_t> below(n, 0);
  std::vector<std::uint32_t> kept_children(n, 0);
  for (std::size_t i = order.size(); i-- > 0;) {
    const std::uint32_t v = order[i];
    below[v] += sampled[v];
    if (parent[v] != kNone && below[v] > 0) {
      below[parent[v]] += below[v];
      ++kept_children[parent[v]];
    }
  }
  // Kept: spans the samples and is sampled or not of degree 2 in the spanning subtree.
  std::vector<std::uint32_t> index(n, kNone);
  TrainingTree out;
  std::vector<graph::Module> modules;
  for (const std::uint32_t v : order) {
    if (below[v] == 0) continue;
    const std::uint32_t degree = kept_children[v] + (parent[v] == kNone ? 0 : 1);
    if (sampled[v] == 0 && degree == 2) continue;
    index[v] = static_cast<std::uint32_t>(modules.size());
    graph::Module m = tree.module(graph::ModuleId{v});
    m.cell.reset();
    modules.push_back(std::move(m));
    out.original.push_back(v);
  }
  std::vector<graph::Link> links;
  for (const std::uint32_t v : out.original) {
    if (parent[v] == kNone) continue;
    std::uint32_t up = parent[v];
    while (index[up] == kNone) up = parent[up];  // through suppressed modules, each walked once
    links.push_back(
        graph::Link{graph::ModuleId{std::min(index[v], index[up])}, graph::ModuleId{std::max(index[v], index[up])}});
  }
  out.design = graph::Design::with_links(tree.name() + " (training)", std::move(modules), std::move(links));
  return out;
}

StageOutcome fset_two_stage(const graph::Design& sub, const graph::Design& super, double ts_percent,
                            bool stop_after_candidates, const StageLimits& limits) {
  if (auto refused = over_memory_limit(sub, super, limits, Stage::set_rootings)) return *refused;
  const auto n1 = static_cast<std::uint32_t>(sub.module_count());
  const auto n2 = static_cast<std::uint32_t>(super.module_count());
  FsetStageStats stages;
  // Stage 1, root selection: N_s = ⌈Ts·k/100⌉ with k = |M1| (Algorithm 6, line 2), the same count from each tree.
  const Clock::time_point training_start = Clock::now();
  const auto wanted = static_cast<std::uint32_t>(std::ceil(ts_percent * static_cast<double>(n1) / 100.0));
  const std::uint32_t sample = std::clamp<std::uint32_t>(wanted, 1, n1);
  stages.sample = sample;
  std::mt19937_64 rng(limits.seed ^ 0xA16'0000'0000'0006ULL);
  const TrainingTree s1t = training_tree(sub, draw_sample(n1, sample, rng));
  const TrainingTree s2t = training_tree(super, draw_sample(n2, std::min(sample, n2), rng));
  stages.training_sub_modules = s1t.design.module_count();
  stages.training_super_modules = s2t.design.module_count();
  std::vector<std::uint32_t> candidates;
  {
    SetTables training(s1t.design, s2t.design, 0);
    const SuperRooting rooting = root_super(training.super_tree(), 0);
    bool alive = true;
    for (const std::uint32_t u : training.sub_tree().post_order) {
      if (past(limits)) {
        StageOutcome out;
        out.stage = Stage::set_rootings;
        out.note = "time limit reached in FSET's stage 1 (the training trees)";
        out.stats.messages = training.messages();
        stages.training_messages = training.messages();
        stages.training_seconds = seconds_since(training_start);
        out.stats.fset = stages;
        return out;
      }
      if (!training.fill_r_all_states(u)) {
        alive = false;  // the training sub-tree embeds nowhere: no candidates
        break;
      }
      training.fill_d_both_directions(u, rooting);
    }
    stages.training_messages = training.messages();
    if (alive) {
      // Candidates: every w with R(r1', w | ⊥), ranked by how many of its states R(r1', w | x) hold (room around
      // w), then by degree in S2; ties keep the ids' order.
      std::vector<std::pair<std::uint32_t, std::uint32_t>> ranked;  // (states held, w)
      for (std::uint32_t w = 0; w < training.super_tree().n; ++w) {
        if (!training.r_holds(0, w, kNone)) continue;
        std::uint32_t held = 0;
        for (std::uint32_t j = 0; j < training.super_tree().degree(w); ++j) held += training.r_holds(0, w, j) ? 1 : 0;
        ranked.emplace_back(held, w);
      }
      std::stable_sort(ranked.begin(), ranked.end(), [&](const auto& a, const auto& b) {
        if (a.first != b.first) return a.first > b.first;
        return super.degree(graph::ModuleId{s2t.original[a.second]}) >
               super.degree(graph::ModuleId{s2t.original[b.second]});
      });
      for (const auto& [held, w] : ranked) candidates.push_back(s2t.original[w]);
    }
  }
  stages.candidates = candidates.size();
  stages.training_seconds = seconds_since(training_start);

  // Stage 2, morphology formation: S1 rooted at r1' (sample[0]), S2 at the candidates, then the rest.
  const Clock::time_point formation_start = Clock::now();
  SetTables t(sub, super, s1t.original.front());
  std::vector<std::uint32_t> roots = candidates;
  if (!stop_after_candidates) {
    std::vector<char> listed(n2, 0);
    for (const std::uint32_t r : candidates) listed[r] = 1;
    std::vector<std::uint32_t> rest;
    for (std::uint32_t r = 0; r < n2; ++r) {
      if (listed[r] == 0) rest.push_back(r);
    }
    mrs::shuffle(rest.begin(), rest.end(), rng);
    roots.insert(roots.end(), rest.begin(), rest.end());
  }
  StageOutcome out = try_rootings(t, roots, limits);
  stages.formation_iterations = out.stats.iterations;
  stages.formation_messages = out.stats.messages;
  stages.formation_seconds = seconds_since(formation_start);
  stages.first_candidate_succeeded = out.answer == Answer::yes && !candidates.empty() && out.stats.iterations == 1;
  out.stats.iterations += 1;  // stage 1's two-pass on the training trees counts as one iteration
  out.stats.messages += stages.training_messages;
  if (out.answer == Answer::no) {
    if (stop_after_candidates) {
      out.exact = false;
      out.note = "no rooting at the " + std::to_string(candidates.size()) +
                 " candidates of stage 1 succeeds; stopped there (the thesis' trade-off), so this no is not exact";
    } else {
      out.note = "all " + std::to_string(n2) + " rootings of the super-design fail";
    }
  }
  out.stats.fset = stages;
  return out;
}

}  // namespace mrs::embedding::detail
