// SPDX-License-Identifier: BSD-3-Clause
// Benchmarks of the system controller: whole missions end to end (sensing, planning, RUN, checks), per μ.
// Counters: periods, transitions, actions and packets per mission. Real runs: Release, one core,
// --benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_format=json; report medians.
#include <benchmark/benchmark.h>

#include "mrs/controller/mission.hpp"

namespace {

void run(benchmark::State& state, const char* name) {
  mrs::controller::BuiltinMission b = mrs::controller::builtin_mission(name, static_cast<std::size_t>(state.range(0)));
  b.params.module_energy = 1000.0;  // every transition runs (Table 4.1's budget stops after one or two)
  double transitions = 0, actions = 0, packets = 0, periods = 0;
  for (auto _ : state) {
    const mrs::controller::MissionResult r = mrs::controller::run_mission(b.mission, b.params);
    benchmark::DoNotOptimize(r.verified);
    if (!r.verified) state.SkipWithError("a certificate was rejected");
    periods = static_cast<double>(r.periods.size());
    transitions = actions = packets = 0;
    for (const auto& p : r.periods) {
      if (!p.transition || !p.transition->executed) continue;
      ++transitions;
      actions += static_cast<double>(p.transition->actions);
      packets += static_cast<double>(p.transition->packets);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(periods));
  state.counters["periods"] = periods;
  state.counters["transitions"] = transitions;
  state.counters["actions"] = actions;
  state.counters["packets"] = packets;
}

void Roombots(benchmark::State& state) { run(state, "roombots"); }
void Mtran(benchmark::State& state) { run(state, "mtran"); }
void Sensing(benchmark::State& state) { run(state, "sensing"); }

BENCHMARK(Roombots)->Arg(30)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(Mtran)->Arg(30)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(Sensing)->Arg(30)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
