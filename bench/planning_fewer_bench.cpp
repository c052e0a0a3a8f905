// SPDX-License-Identifier: BSD-3-Clause
// Goals with fewer modules: planning::plan_fewer on a robot of n_p modules and a target of n_b, at the pairs 30/100,
// 100/500, 300/4000, for random polycubes (robot and target independent, no functions) and for catalogue designs (the
// robot one morphology at n_p, the target another at n_b: its functions must be found among the robot's). Counters:
// moves, lower_bound (the least function-compatible assignment of the target's cells to any n_b modules, over the
// placements tried), ratio = moves / lower_bound, full_bound (the bound of the full goal actually planned, spare cells
// included), placements, success (1 solved with the final witness checked by proofs::check_embedding, 0 otherwise). The
// embedding question is not asked here (controller::form asks it). Run: build/release/bench/mrs_planning_fewer_bench
// --benchmark_out=fewer.json --benchmark_out_format=json
#include <benchmark/benchmark.h>

#include <string>

#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/planning/fewer.hpp"

namespace {

using mrs::graph::Configuration;
namespace planning = mrs::planning;

void run(benchmark::State& state, const Configuration& robot, const Configuration& target) {
  planning::FewerResult r;
  for (auto _ : state) {
    r = planning::plan_fewer(robot, target);
    benchmark::DoNotOptimize(r.plan.plan.moves.data());
  }
  const bool solved = r.status == planning::Status::solved && r.witness_checked;
  const double moves = static_cast<double>(r.plan.plan.moves.size());
  const double bound = r.lower_bound ? static_cast<double>(*r.lower_bound) : 0.0;
  state.counters["success"] = solved ? 1.0 : 0.0;
  state.counters["moves"] = moves;
  state.counters["lower_bound"] = bound;
  state.counters["ratio"] = solved && bound > 0 ? moves / bound : (solved && moves == 0 ? 1.0 : 0.0);
  state.counters["full_bound"] = r.plan.lower_bound ? static_cast<double>(*r.plan.lower_bound) : 0.0;
  state.counters["placements"] = static_cast<double>(r.placements_tried);
  state.counters["robot"] = static_cast<double>(robot.module_count());
  state.counters["target"] = static_cast<double>(target.module_count());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(moves));
}

Configuration polycube(std::size_t n, std::uint64_t seed) {
  return Configuration::from_design(mrs::graph::random_polycube(n, seed));
}
Configuration shape(const std::string& name, std::size_t n) {
  return Configuration::from_design(mrs::graph::make_design(name, n));
}

// range(0) = n_b, range(1) = n_p, range(2) = seed.
void random_polycubes(benchmark::State& state) {
  const auto nb = static_cast<std::size_t>(state.range(0));
  const auto np = static_cast<std::size_t>(state.range(1));
  const auto seed = static_cast<std::uint64_t>(state.range(2));
  run(state, polycube(np, seed), polycube(nb, seed + 100));
}

void catalogue(benchmark::State& state, const std::string& robot, const std::string& target) {
  const auto nb = static_cast<std::size_t>(state.range(0));
  const auto np = static_cast<std::size_t>(state.range(1));
  run(state, shape(robot, np), shape(target, nb));
}

void pairs(benchmark::internal::Benchmark* b) {
  for (const auto& [nb, np] : {std::pair{30, 100}, {100, 500}, {300, 4000}}) b->Args({nb, np});
}

void seeded_pairs(benchmark::internal::Benchmark* b) {
  for (const auto& [nb, np] : {std::pair{30, 100}, {100, 500}, {300, 4000}}) {
    for (int seed = 1; seed <= 3; ++seed) b->Args({nb, np, seed});
  }
}

}  // namespace

BENCHMARK(random_polycubes)->Name("fewer/polycube")->Apply(seeded_pairs)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(catalogue, chair_table, "chair", "table")
    ->Name("fewer/chair-table")
    ->Apply(pairs)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(catalogue, table_cane, "table", "cane")
    ->Name("fewer/table-cane")
    ->Apply(pairs)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(catalogue, mtran_chair_stroller, "mtran-chair", "stroller")
    ->Name("fewer/mtran-chair-stroller")
    ->Apply(pairs)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

BENCHMARK_MAIN();
