// SPDX-License-Identifier: BSD-3-Clause
// The complete search (embedding/src/exact_search) beside its peer Boost.Graph vf2_subgraph_mono, which decides
// the special case where every link maps to one link. Each benchmark iteration decides one fixed batch of pairs:
// polycube or sparse super-designs of N modules, sub-designs of up to 12 modules built as minors of them (half),
// or random sparse ones. Counters: yes answers per batch, search nodes. Run in Release on one core:
//   build/release/bench/mrs_embedding_peer_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "../embedding/src/exact_search.hpp"
#include "mrs/core/random.hpp"
#include "mrs/test_support/design_generators.hpp"
#include "mrs/test_support/vf2_peer.hpp"

namespace {

using mrs::graph::Design;
namespace ts = mrs::test_support;

constexpr int kBatch = 20;

std::vector<ts::DesignPair> batch(std::size_t n) {
  std::mt19937_64 rng(1000 + n);
  std::vector<ts::DesignPair> pairs;
  for (int i = 0; i < kBatch; ++i) {
    ts::DesignPair pair;
    const Design shape = i % 2 == 0 ? ts::random_polycube_design(rng, n) : ts::random_sparse_design(rng, n, n / 3);
    pair.super = ts::with_random_functions(shape, rng, 0.4);
    const std::size_t max_sub = std::min<std::size_t>(12, n);
    if (i % 4 < 2) {
      pair.sub = ts::random_minor_of(pair.super, rng, max_sub);
    } else {
      const std::size_t k = mrs::uniform_size(rng, 2, max_sub);
      pair.sub = ts::with_random_functions(ts::random_sparse_design(rng, k, k / 4), rng, 0.1);
    }
    pairs.push_back(std::move(pair));
  }
  return pairs;
}

void Vf2SubgraphMono(benchmark::State& state) {
  const auto pairs = batch(static_cast<std::size_t>(state.range(0)));
  std::vector<std::pair<ts::Vf2Graph, ts::Vf2Graph>> graphs;
  for (const auto& p : pairs) graphs.emplace_back(ts::to_vf2_graph(p.sub), ts::to_vf2_graph(p.super));
  int yes = 0;
  for (auto _ : state) {
    yes = 0;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      yes += ts::vf2_monomorphism_exists(pairs[i].sub, pairs[i].super, graphs[i].first, graphs[i].second) ? 1 : 0;
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
  state.counters["yes"] = yes;
}
BENCHMARK(Vf2SubgraphMono)->Arg(10)->Arg(20)->Arg(40)->Arg(80)->Unit(benchmark::kMillisecond);

void ExactSearch(benchmark::State& state) {
  const auto pairs = batch(static_cast<std::size_t>(state.range(0)));
  mrs::embedding::detail::StageLimits limits;
  limits.node_limit = 1'000'000;
  int yes = 0;
  int undecided = 0;
  std::uint64_t nodes = 0;
  for (auto _ : state) {
    yes = 0;
    undecided = 0;
    nodes = 0;
    for (const auto& p : pairs) {
      const auto out = mrs::embedding::detail::exact_search(p.sub, p.super, limits);
      yes += out.answer == mrs::embedding::Answer::yes ? 1 : 0;
      undecided += out.answer == mrs::embedding::Answer::undecided ? 1 : 0;
      nodes += out.stats.nodes;
    }
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
  state.counters["yes"] = yes;
  state.counters["undecided"] = undecided;
  state.counters["nodes"] = static_cast<double>(nodes);
}
BENCHMARK(ExactSearch)->Arg(10)->Arg(20)->Arg(40)->Arg(80)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
