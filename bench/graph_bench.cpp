// SPDX-License-Identifier: BSD-3-Clause
// Parsing, writing and generating designs of 100 to 4000 modules. Run in Release on one core:
//   build/release/bench/mrs_graph_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/graph/io.hpp"

namespace {

using namespace mrs::graph;

void GeneratePolycube(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(random_polycube(n, seed++));
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(GeneratePolycube)->RangeMultiplier(2)->Range(100, 4000)->Complexity(benchmark::oN);

void GeneratePolycubeTree(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(random_polycube_tree(n, seed++));
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(GeneratePolycubeTree)->RangeMultiplier(2)->Range(100, 4000)->Complexity(benchmark::oN);

void WriteDesign(benchmark::State& state) {
  const auto design = random_polycube_tree(static_cast<std::size_t>(state.range(0)), 1);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const auto text = format_design(design);
    bytes += text.size();
    benchmark::DoNotOptimize(text);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(WriteDesign)->RangeMultiplier(2)->Range(100, 4000)->Complexity(benchmark::oN);

void ParseDesign(benchmark::State& state) {
  const auto text = format_design(random_polycube_tree(static_cast<std::size_t>(state.range(0)), 1));
  for (auto _ : state) benchmark::DoNotOptimize(parse_design(text, "bench.json"));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(ParseDesign)->RangeMultiplier(2)->Range(100, 4000)->Complexity(benchmark::oN);

void ArticulationPoints(benchmark::State& state) {
  const auto design = random_polycube(static_cast<std::size_t>(state.range(0)), 1);
  for (auto _ : state) benchmark::DoNotOptimize(articulation_points(design));
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(ArticulationPoints)->RangeMultiplier(2)->Range(100, 4000)->Complexity(benchmark::oN);

}  // namespace

BENCHMARK_MAIN();
