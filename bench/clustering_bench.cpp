// SPDX-License-Identifier: BSD-3-Clause
// RUN (selection, clusters, both trees) and one simulated transition of RUN, VP and the centralised baseline, on
// the Roombots chair and on random polycubes of 30 to 4000 modules, and RUN with its simulation (and the rest of `mrs
// cluster`) on polycubes of 4000 to 64,000 modules. Target: RUN on 4000 modules within 100 ms. Run in Release on one
// core:
//   build/release/bench/mrs_clustering_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//     --benchmark_format=json
// scripts/clustering_figures.sh fits the exponent of time and packets against μ (log-log least squares).
//
// The action counts A_i here are synthetic (uniform in 0..12, seeded): planning a 4000-module transition is the
// planning benchmark's job, and RUN's cost does not depend on where A_i comes from. Energies: E_Mi = 28 (Table
// 4.1 at μ = 100), I = 14, n = 3, N = 3, T = 6.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "mrs/core/random.hpp"
#include "mrs/clustering/run.hpp"
#include "mrs/clustering/simulation.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/generators.hpp"

namespace {

namespace cl = mrs::clustering;

struct Instance {
  mrs::graph::Design design;
  cl::ModuleState state;
  cl::RunParams params;
};

Instance make_instance(bool chair, std::size_t modules) {
  Instance in;
  in.design = chair ? mrs::graph::make_design("chair", modules) : mrs::graph::random_polycube(modules, 7);
  std::mt19937_64 rng(modules);
  for (std::size_t i = 0; i < modules; ++i) {  // mrs::uniform_int: the same instance with every standard library
    in.state.actions.push_back(static_cast<std::uint32_t>(mrs::uniform_int(rng, 0, 12)));
    in.state.residual_energy.push_back(18.0 + static_cast<double>(mrs::uniform_int(rng, 0, 20)) * 0.5);  // 18..28
  }
  in.params.energy_threshold = 14.0;
  return in;
}

void run_structure(benchmark::State& state, bool chair) {
  const auto in = make_instance(chair, static_cast<std::size_t>(state.range(0)));
  std::size_t cliques = 0;
  for (auto _ : state) {
    auto result = cl::run(in.design, in.params, in.state);
    cliques = result.cliques.size();
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetComplexityN(state.range(0));
  state.counters["cliques"] = static_cast<double>(cliques);
  state.counters["modules"] = static_cast<double>(state.range(0));
}
void RunChair(benchmark::State& state) { run_structure(state, true); }
void RunPolycube(benchmark::State& state) { run_structure(state, false); }
BENCHMARK(RunChair)
    ->ArgsProduct({{30, 50, 100, 250, 500, 1000, 2000, 4000}})
    ->Unit(benchmark::kMillisecond)
    ->Complexity();
BENCHMARK(RunPolycube)->ArgsProduct({{30, 100, 500, 1000, 2000, 4000}})->Unit(benchmark::kMillisecond)->Complexity();

void simulate(benchmark::State& state, cl::Protocol protocol) {
  const auto in = make_instance(true, static_cast<std::size_t>(state.range(0)));
  cl::TransitionReport report;
  for (auto _ : state) {
    switch (protocol) {
      case cl::Protocol::run:
        report = cl::simulate_run(in.design, in.params, in.state);
        break;
      case cl::Protocol::vp:
        report = cl::simulate_vp(in.design, in.params.energy, in.state);
        break;
      case cl::Protocol::centralised:
        report = cl::simulate_centralised(in.design, in.params.energy, in.state);
        break;
    }
    benchmark::DoNotOptimize(report);
  }
  const double n = static_cast<double>(state.range(0));
  state.SetComplexityN(state.range(0));
  state.counters["packets"] = static_cast<double>(report.total_sent);
  state.counters["packets_per_module"] = static_cast<double>(report.total_sent) / n;
  state.counters["modules"] = n;
}
void SimulateRun(benchmark::State& state) { simulate(state, cl::Protocol::run); }
void SimulateVp(benchmark::State& state) { simulate(state, cl::Protocol::vp); }
void SimulateCentralised(benchmark::State& state) { simulate(state, cl::Protocol::centralised); }
// The sizes of the simulated transitions on the chair.
const std::vector<std::vector<std::int64_t>> kTransitionSizes{{30, 50, 100, 250, 500, 1000, 2000}};
BENCHMARK(SimulateRun)->ArgsProduct(kTransitionSizes)->Unit(benchmark::kMillisecond);
BENCHMARK(SimulateVp)->ArgsProduct(kTransitionSizes)->Unit(benchmark::kMillisecond);
BENCHMARK(SimulateCentralised)->ArgsProduct(kTransitionSizes)->Unit(benchmark::kMillisecond);

// What `mrs cluster` computes, on random polycubes of 4000 to 64,000 modules: RUN and its packet simulation, then the
// checker, VP and the centralised baseline. Each part is near-linear for bounded degree and bounded n; the sink's
// 1-median is exact, with pruned searches (see simulation.cpp).
void simulate_large(benchmark::State& state, bool whole_command) {
  const auto in = make_instance(false, static_cast<std::size_t>(state.range(0)));
  cl::TransitionReport report;
  std::uint64_t packets = 0;
  for (auto _ : state) {
    cl::RunResult structure;
    report = cl::simulate_run(in.design, in.params, in.state, &structure);
    packets = report.total_sent;
    if (whole_command) {
      if (cl::verify(in.design, structure, in.state)) state.SkipWithError("the checker rejects RUN's clusters");
      packets += cl::simulate_vp(in.design, in.params.energy, in.state).total_sent;
      packets += cl::simulate_centralised(in.design, in.params.energy, in.state).total_sent;
    }
    benchmark::DoNotOptimize(structure);
  }
  const double n = static_cast<double>(state.range(0));
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetComplexityN(state.range(0));
  state.counters["packets"] = static_cast<double>(packets);
  state.counters["packets_per_module"] = static_cast<double>(packets) / n;
  state.counters["modules"] = n;
}
void SimulateRunPolycube(benchmark::State& state) { simulate_large(state, false); }
void ClusterCommandPolycube(benchmark::State& state) { simulate_large(state, true); }
BENCHMARK(SimulateRunPolycube)
    ->ArgsProduct({{4000, 16000, 64000}})
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);
BENCHMARK(ClusterCommandPolycube)
    ->ArgsProduct({{4000, 16000, 64000}})
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

}  // namespace

BENCHMARK_MAIN();
