// SPDX-License-Identifier: BSD-3-Clause
// Throughput of the sensing pipeline (thesis chapter 3) for β = 3 detectors. Items are slots (reading vectors
// of β values); the "values" counter counts single readings. Target: reduction plus scoring of at least 50 million
// readings per second on one core.
//   mrs_decision_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_format=json
#include <benchmark/benchmark.h>

#include <map>
#include <vector>

#include "mrs/decision/baselines.hpp"
#include "mrs/decision/pipeline.hpp"
#include "mrs/decision/reduction.hpp"
#include "mrs/decision/scenario.hpp"

namespace {

using namespace mrs::decision;

// A generated stream of `slots` slots (the thesis scenario's statistics).
const Readings& stream(std::size_t slots) {
  static std::map<std::size_t, Readings> cache;
  auto it = cache.find(slots);
  if (it == cache.end()) it = cache.emplace(slots, generate_sensing_stream({1, slots})).first;
  return it->second;
}

void report(benchmark::State& state, std::size_t slots, std::size_t beta) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * slots));
  state.counters["values"] =
      benchmark::Counter(static_cast<double>(state.iterations() * slots * beta), benchmark::Counter::kIsRate);
}

// Algorithm 1 and the score of every reading (what Algorithm 2 needs per slot), a period at a time, through
// the public Reducer and ScoreTable.
void BM_ReduceAndScore(benchmark::State& state) {
  const auto slots = static_cast<std::size_t>(state.range(0)) * 100;
  const Readings& r = stream(slots);
  const DecisionConfig config = thesis_config(0.5);
  const ScoreTable table = score_table(config);
  std::vector<double> eps;
  for (const auto& d : config.detectors) eps.push_back(d.epsilon);
  Reducer reducer(eps);
  reducer.reserve(config.period);
  const std::span<const double> all(r.values);
  for (auto _ : state) {
    std::uint64_t score_sum = 0;
    std::size_t stored = 0;
    for (std::size_t p = 0; p < slots / config.period; ++p) {
      const auto rows = all.subspan(p * config.period * 3, config.period * 3);
      reducer.push_rows(rows);
      for (std::size_t i = 0; i < rows.size(); i += 3)
        for (std::size_t k = 0; k < 3; ++k)
          score_sum += static_cast<std::uint64_t>(table.score(k, rows[i + k]).value + 3);
      stored += reducer.stored();
      reducer.clear();
    }
    benchmark::DoNotOptimize(score_sum);
    benchmark::DoNotOptimize(stored);
  }
  report(state, slots, 3);
}
BENCHMARK(BM_ReduceAndScore)->Arg(100)->Arg(1000);

// The whole streaming pipeline: Algorithm 1, scores, Algorithm 2 per slot, Algorithm 3 per period, and (third
// argument 1) the bits of LEC, deadband and PMC-MR; readings arrive in blocks of `block` slots (push_rows).
void BM_Pipeline(benchmark::State& state) {
  const auto slots = static_cast<std::size_t>(state.range(0)) * 100;
  const auto block = static_cast<std::size_t>(state.range(1));
  const Readings& r = stream(slots);
  SensingPipeline pipeline(thesis_config(0.5), state.range(2) != 0);
  const std::span<const double> all(r.values);
  for (auto _ : state) {
    std::size_t stored = 0;
    for (std::size_t t = 0; t < slots; t += block)
      for (const auto& p : pipeline.push_rows(all.subspan(t * 3, std::min(block, slots - t) * 3))) stored += p.stored;
    benchmark::DoNotOptimize(stored);
  }
  report(state, slots, 3);
}
BENCHMARK(BM_Pipeline)
    ->ArgNames({"periods", "block", "baselines"})
    ->Args({100, 1000, 0})
    ->Args({1000, 1000, 0})
    ->Args({1000, 100, 0})
    ->Args({100, 1000, 1})
    ->Args({1000, 1000, 1})
    ->Args({1000, 100, 1});

// The same pipeline fed one slot at a time (push).
void BM_PipelinePerSlot(benchmark::State& state) {
  const auto slots = static_cast<std::size_t>(state.range(0)) * 100;
  const Readings& r = stream(slots);
  SensingPipeline pipeline(thesis_config(0.5));
  for (auto _ : state) {
    std::size_t stored = 0;
    for (std::size_t t = 0; t < slots; ++t)
      if (auto p = pipeline.push(r.slot(t))) stored += p->stored;
    benchmark::DoNotOptimize(stored);
  }
  report(state, slots, 3);
}
BENCHMARK(BM_PipelinePerSlot)->Arg(100)->Arg(1000);

// Batch reduction alone, per period of 100 slots.
void BM_Reduce(benchmark::State& state) {
  const Readings& r = stream(100'000);
  const std::vector<double> eps(3, static_cast<double>(state.range(0)) / 100.0);
  for (auto _ : state) {
    std::size_t stored = 0;
    for (std::size_t p = 0; p < 1000; ++p)
      stored += reduce(std::span<const double>(r.values).subspan(p * 300, 300), eps).stored();
    benchmark::DoNotOptimize(stored);
  }
  report(state, 100'000, 3);
}
BENCHMARK(BM_Reduce)->Arg(20)->Arg(50)->Arg(75)->Arg(100);

// The LEC encoder on one detector's quantised readings.
void BM_LecEncode(benchmark::State& state) {
  const Readings& r = stream(100'000);
  std::vector<std::int64_t> samples;
  for (std::size_t t = 0; t < r.slots(); ++t) samples.push_back(lec_quantise(r.slot(t)[0], 0.01));
  for (auto _ : state) {
    BitStream s;
    lec_encode(samples, s);
    benchmark::DoNotOptimize(s.size());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * samples.size()));
}
BENCHMARK(BM_LecEncode);

}  // namespace

BENCHMARK_MAIN();
