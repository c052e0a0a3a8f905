// SPDX-License-Identifier: BSD-3-Clause
// Parallel steps (docs/design/planning.md): makespan and moves beside both bounds, on random polycube pairs (seed 1 ->
// seed 2, goal as given, as `mrs plan a.json b.json --parallel` runs them) and on the catalogue transitions (goal
// translated for the best overlap). Counters: moves, lower_bound (moves), makespan, makespan_bound (the bottleneck
// assignment), makespan_ratio, moves_per_step, chain (the dependency graph's longest chain: no packing of these moves
// does better), restarts, and the seconds of each stage (plan, schedule, bound, checks); then what plan_parallel
// answers (the packed plan or the front planner's, fewer steps kept): answer_makespan, answer_moves, answer_ratio,
// fronts_kept, parallel_s (its whole time).
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/planning/schedule.hpp"
#include "mrs/proofs/step_checker.hpp"

#include "bench_main.hpp"

namespace {

using mrs::graph::Configuration;
using Clock = std::chrono::steady_clock;
namespace planning = mrs::planning;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void run(benchmark::State& state, const Configuration& start, const Configuration& goal,
         planning::Placement placement) {
  planning::PlanParams params;
  params.placement = placement;
  planning::PlanResult r;
  planning::ScheduleResult s;
  std::optional<std::size_t> bound;
  bool checked = false;
  double plan_s = 0, schedule_s = 0, bound_s = 0, check_s = 0;
  for (auto _ : state) {
    params.deadline = mrs::Deadline::after(120.0);
    auto t = Clock::now();
    r = planning::plan(start, goal, params);
    plan_s = since(t);
    if (r.status != planning::Status::solved) break;
    t = Clock::now();
    s = planning::schedule(start, r.plan);
    schedule_s = since(t);
    t = Clock::now();
    bound = planning::bottleneck_bound(start, goal, s.plan.placement);
    bound_s = since(t);
    t = Clock::now();
    checked = !planning::verify_labelled(start, goal, s.plan).has_value();
    check_s = since(t);
  }
  const bool solved = r.status == planning::Status::solved && checked;
  state.counters["success"] = solved ? 1.0 : 0.0;
  if (!solved) return;
  const double makespan = static_cast<double>(s.plan.steps->size());
  state.counters["modules"] = static_cast<double>(start.module_count());
  state.counters["moves"] = static_cast<double>(s.plan.moves.size());
  state.counters["lower_bound"] = static_cast<double>(r.plan.lower_bound);
  state.counters["makespan"] = makespan;
  state.counters["makespan_bound"] = bound ? static_cast<double>(*bound) : 0.0;
  state.counters["makespan_ratio"] = bound && *bound > 0 ? makespan / static_cast<double>(*bound) : 0.0;
  state.counters["moves_per_step"] = makespan > 0 ? static_cast<double>(s.plan.moves.size()) / makespan : 0.0;
  state.counters["chain"] = static_cast<double>(s.critical_path);
  state.counters["restarts"] = static_cast<double>(s.restarts);
  // What plan_parallel (`mrs plan --parallel`) answers: the packed plan or the front planner's, fewer steps kept.
  const auto t = Clock::now();
  planning::PlanResult both = planning::plan_parallel(start, goal, params);
  state.counters["parallel_s"] = since(t);
  if (both.status == planning::Status::solved && both.plan.steps) {
    state.counters["answer_makespan"] = static_cast<double>(both.plan.steps->size());
    state.counters["answer_moves"] = static_cast<double>(both.plan.moves.size());
    state.counters["answer_ratio"] =
        bound && *bound > 0 ? static_cast<double>(both.plan.steps->size()) / static_cast<double>(*bound) : 0.0;
    state.counters["fronts_kept"] = both.note.find(", kept") != std::string::npos ? 1.0 : 0.0;
  }
  state.counters["plan_s"] = plan_s;
  state.counters["schedule_s"] = schedule_s;
  state.counters["bound_s"] = bound_s;
  state.counters["check_s"] = check_s;
  state.counters["total_s"] = plan_s + schedule_s + bound_s + check_s;
}

Configuration polycube(std::size_t n, std::uint64_t seed) {
  return Configuration::from_design(mrs::graph::random_polycube(n, seed));
}
Configuration shape(const std::string& name, std::size_t n) {
  return Configuration::from_design(mrs::graph::make_design(name, n));
}

void register_all() {
  auto* random = benchmark::RegisterBenchmark("parallel/random", [](benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    run(s, polycube(n, 1), polycube(n, 2), planning::Placement::as_given);
  });
  for (const int n : {30, 100, 300, 1000, 2000, 4000}) random->Arg(n);
  random->Unit(benchmark::kMillisecond)->Iterations(1);
  const std::vector<std::pair<std::string, std::string>> transitions{
      {"chair", "table"}, {"table", "chair"}, {"chair", "cane"},           {"cane", "chair"},
      {"table", "cane"},  {"cane", "table"},  {"mtran-chair", "stroller"}, {"wall", "stroller"}};
  for (const auto& [from, to] : transitions) {
    benchmark::RegisterBenchmark(("parallel/catalogue/" + from + "-" + to).c_str(),
                                 [from = from, to = to](benchmark::State& s) {
                                   const auto n = static_cast<std::size_t>(s.range(0));
                                   run(s, shape(from, n), shape(to, n), planning::Placement::overlap);
                                 })
        ->Arg(100)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  return mrs::bench::run_benchmarks(argc, argv, &register_all, mrs::bench::UnknownArguments::refuse);
}
