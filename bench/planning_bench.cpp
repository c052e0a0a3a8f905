// SPDX-License-Identifier: BSD-3-Clause
// Planning benchmarks (docs/design/planning.md): moves, moves / lower bound, time and success per planner, on the
// catalogue transitions (goal translated onto the start for the best overlap) and on random polycube pairs. Counters:
// moves, lower_bound, ratio, success (1 solved, 0 failed). Every solved plan is verified by plan().
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/graph/hard_pairs.hpp"
#include "mrs/planning/ompl_benchmark.hpp"
#include "mrs/planning/plan.hpp"

#include "bench_main.hpp"

namespace {

using mrs::graph::Configuration;
namespace planning = mrs::planning;

void run(benchmark::State& state, const Configuration& start, const Configuration& goal_shape,
         planning::Planner planner) {
  const Configuration goal = planning::place_goal(start, goal_shape, planning::Placement::overlap);
  planning::PlanParams params;
  params.planner = planner;
  planning::PlanResult r;
  for (auto _ : state) {
    params.deadline = mrs::Deadline::after(60.0);
    r = planning::plan(start, goal, params);
    benchmark::DoNotOptimize(r.plan.moves.data());
  }
  const bool solved = r.status == planning::Status::solved;
  state.counters["success"] = solved ? 1.0 : 0.0;
  state.counters["moves"] = static_cast<double>(r.plan.moves.size());
  state.counters["lower_bound"] = static_cast<double>(planning::min_cost_assignment(start, goal).lower_bound);
  state.counters["ratio"] = solved && r.plan.lower_bound > 0
                                ? static_cast<double>(r.plan.moves.size()) / static_cast<double>(r.plan.lower_bound)
                                : 0.0;
  state.counters["modules"] = static_cast<double>(start.module_count());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * r.plan.moves.size()));
}

Configuration polycube(std::size_t n, std::uint64_t seed) {
  return Configuration::from_design(mrs::graph::random_polycube(n, seed));
}
Configuration shape(const std::string& name, std::size_t n) {
  return Configuration::from_design(mrs::graph::make_design(name, n));
}

void random_pair(benchmark::State& state, planning::Planner planner) {
  const auto n = static_cast<std::size_t>(state.range(0));
  run(state, polycube(n, 1), polycube(n, 2), planner);
}

// The issue-12 scale target exactly as `mrs plan a.json b.json` runs it: the 4000-module pair (seeds 1, 2), goal as
// given, planner auto (greedy at this size), no time limit. `priced` false is the ablation (`--rounds nearest`).
void scale_target(benchmark::State& state, bool priced) {
  const Configuration start = polycube(4000, 1);
  const Configuration goal = polycube(4000, 2);
  planning::PlanParams params;
  params.rounds = priced ? planning::Rounds::priced : planning::Rounds::nearest;
  planning::PlanResult r;
  for (auto _ : state) {
    r = planning::plan(start, goal, params);
    benchmark::DoNotOptimize(r.plan.moves.data());
  }
  const bool solved = r.status == planning::Status::solved;
  state.counters["success"] = solved ? 1.0 : 0.0;
  state.counters["moves"] = static_cast<double>(r.plan.moves.size());
  state.counters["lower_bound"] = static_cast<double>(r.plan.lower_bound);
  state.counters["ratio"] = solved && r.plan.lower_bound > 0
                                ? static_cast<double>(r.plan.moves.size()) / static_cast<double>(r.plan.lower_bound)
                                : 0.0;
}

// Counters of a portfolio answer: moves, the labelled bound, their ratio, success, and the attempt that answered
// (the label) with the number of attempts tried.
void report(benchmark::State& state, const planning::PlanResult& r, std::size_t n) {
  const bool solved = r.status == planning::Status::solved;
  state.counters["success"] = solved ? 1.0 : 0.0;
  state.counters["moves"] = static_cast<double>(r.plan.moves.size());
  state.counters["lower_bound"] = static_cast<double>(r.lower_bound.value_or(0));
  state.counters["ratio"] = solved && r.plan.lower_bound > 0
                                ? static_cast<double>(r.plan.moves.size()) / static_cast<double>(r.plan.lower_bound)
                                : 0.0;
  state.counters["moves_per_n2"] = static_cast<double>(r.plan.moves.size()) / static_cast<double>(n * n);
  state.counters["attempts"] = static_cast<double>(r.attempts.size());
  state.SetLabel(r.answered_by.empty() ? planning::to_string(r.status) : r.answered_by);
}

// Labelled random pairs as a new user makes them: `mrs generate polycube --modules N --seed 1|2`, 5 % of the
// modules given 'wheel' and 5 % 'sense' at random in start and goal, `mrs plan start goal` (as given, auto).
// With `forced`, the complete fallback alone (`--planner complete`).
void labelled_pair(benchmark::State& state, bool forced) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::size_t each = std::max<std::size_t>(1, n / 20);
  const Configuration start = mrs::graph::with_functions(polycube(n, 1), each, 11);
  const Configuration goal = mrs::graph::with_functions(polycube(n, 2), each, 12);
  planning::PlanParams params;
  if (forced) params.planner = planning::Planner::complete;
  planning::PlanResult r;
  for (auto _ : state) {
    r = planning::plan(start, goal, params);
    benchmark::DoNotOptimize(r.plan.moves.data());
  }
  report(state, r, n);
}

// The hard shapes (mrs/graph/hard_pairs.hpp), as given, through the portfolio.
void hard_pair(benchmark::State& state, std::size_t index) {
  const mrs::graph::HardPair pair = mrs::graph::hard_pairs()[index];
  planning::PlanResult r;
  for (auto _ : state) {
    r = planning::plan(pair.start, pair.goal);
    benchmark::DoNotOptimize(r.plan.moves.data());
  }
  report(state, r, pair.start.module_count());
}

// The SWAT 2024 task: a random polycube compacted in place into an xyz-monotone shape. `compaction_moves` is our
// implementation of the method (planning::compact, CompactionMethod::gather); `moves` is the portfolio's plan from
// the same start to the method's compacted shape (as given), `lower_bound` its bound, and the label names the attempt
// that answered (from 300 modules the portfolio's gathering into the goal, planning/README.md). With `portfolio` false
// (`compaction/method-only`), the method against the older plain descent (`descent_moves`), no portfolio.
// Arguments: modules, polycube seed.
void compaction(benchmark::State& state, bool portfolio) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const Configuration start = polycube(n, static_cast<std::uint64_t>(state.range(1)));
  planning::Compaction c, old;
  planning::PlanResult r;
  for (auto _ : state) {
    c = planning::compact(start);
    if (portfolio) {
      r = planning::plan(start, c.final_configuration);
    } else {
      old = planning::compact(start, planning::CompactionMethod::descent);
    }
    benchmark::DoNotOptimize(c.plan.moves.data());
  }
  if (portfolio) report(state, r, n);
  state.counters["compaction_moves"] = static_cast<double>(c.plan.moves.size());
  state.counters["monotone"] = c.monotone ? 1.0 : 0.0;
  if (!portfolio) {
    state.counters["descent_moves"] = static_cast<double>(old.plan.moves.size());
    state.counters["descent_monotone"] = old.monotone ? 1.0 : 0.0;
    state.SetLabel(c.note);
  }
}

void catalogue(benchmark::State& state, const std::string& from, const std::string& to, planning::Planner planner) {
  const auto n = static_cast<std::size_t>(state.range(0));
  run(state, shape(from, n), shape(to, n), planner);
}

// The OMPL route: ompl::tools::Benchmark runs the lattice planners, and the log it writes is read back.
void ompl_tools_benchmark(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const Configuration start = polycube(n, 1);
  const Configuration goal = planning::place_goal(start, polycube(n, 2), planning::Placement::overlap);
  planning::OmplBenchmarkParams params;
  params.runs = 3;
  params.planners = {planning::OmplPlanner::lattice_greedy};
  std::vector<planning::OmplPlannerRuns> runs;
  for (auto _ : state) runs = planning::read_ompl_benchmark_log(planning::run_ompl_benchmark(start, goal, params));
  if (!runs.empty()) {
    state.counters["success"] = runs.front().success_rate();
    state.counters["median_time"] = runs.front().median_time();
    state.counters["moves"] = runs.front().moves.empty() ? 0.0 : runs.front().moves.front();
  }
}

void register_all() {
  const std::vector<std::pair<std::string, planning::Planner>> planners{{"greedy", planning::Planner::greedy},
                                                                        {"ompl", planning::Planner::ompl}};
  for (const auto& [name, p] : planners) {
    auto* b =
        benchmark::RegisterBenchmark(("random/" + name).c_str(), [p = p](benchmark::State& s) { random_pair(s, p); });
    for (const int n : {10, 30, 100, 200, 500, 1000}) b->Arg(n);
    if (p == planning::Planner::greedy) b->Arg(2000)->Arg(4000);  // the scalable planner's whole range
    b->Unit(benchmark::kMillisecond)->Iterations(1);
  }
  benchmark::RegisterBenchmark("random/astar", [](benchmark::State& s) { random_pair(s, planning::Planner::astar); })
      ->Arg(6)
      ->Arg(8)
      ->Arg(10)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1);
  const std::vector<std::pair<std::string, std::string>> transitions{
      {"chair", "table"}, {"table", "chair"}, {"chair", "cane"},           {"cane", "chair"},
      {"table", "cane"},  {"cane", "table"},  {"mtran-chair", "stroller"}, {"wall", "stroller"}};
  for (const auto& [from, to] : transitions) {
    auto* b = benchmark::RegisterBenchmark(
        ("catalogue/" + from + "-" + to).c_str(),
        [from = from, to = to](benchmark::State& s) { catalogue(s, from, to, planning::Planner::greedy); });
    for (const int n : {30, 50, 100}) b->Arg(n);
    b->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("scale/polycube4000-seed1-seed2/as-given",
                               [](benchmark::State& s) { scale_target(s, true); })
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1);
  benchmark::RegisterBenchmark("scale/polycube4000-seed1-seed2/as-given/nearest-first",
                               [](benchmark::State& s) { scale_target(s, false); })
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1);
  for (const bool forced : {false, true}) {
    auto* b = benchmark::RegisterBenchmark(forced ? "labelled/complete-alone" : "labelled/portfolio",
                                           [forced](benchmark::State& s) { labelled_pair(s, forced); });
    for (const int n : {100, 300, 1000, 4000}) b->Arg(n);
    b->Unit(benchmark::kMillisecond)->Iterations(1);
  }
  for (const bool portfolio : {true, false}) {
    benchmark::RegisterBenchmark(portfolio ? "compaction/swat2024-task" : "compaction/method-only",
                                 [portfolio](benchmark::State& s) { compaction(s, portfolio); })
        ->Args({50, 1})
        ->Args({100, 1})
        ->Args({300, 1})
        ->Args({300, 2})
        ->Args({300, 3})
        ->Args({1000, 1})
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
  const std::vector<mrs::graph::HardPair> hard = mrs::graph::hard_pairs();
  for (std::size_t i = 0; i < hard.size(); ++i) {
    benchmark::RegisterBenchmark(("hard/" + hard[i].name).c_str(), [i](benchmark::State& s) { hard_pair(s, i); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
  benchmark::RegisterBenchmark("ompl_tools_benchmark/greedy", ompl_tools_benchmark)
      ->Arg(30)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1);
}

}  // namespace

int main(int argc, char** argv) {
  return mrs::bench::run_benchmarks(argc, argv, &register_all, mrs::bench::UnknownArguments::ignore);
}
