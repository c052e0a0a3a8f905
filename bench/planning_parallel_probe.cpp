// SPDX-License-Identifier: BSD-3-Clause
// The front planner alone on one pair (development aid): `mrs_planning_parallel_probe random N` (polycube seed 1 ->
// seed 2, as given) or `mrs_planning_parallel_probe FROM TO N` (catalogue, goal placed for overlap). Prints the
// makespan, moves, whether it completed, the bottleneck bound, the step check and the seconds.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/planning/schedule.hpp"
#include "mrs/proofs/plan_checker.hpp"
#include "mrs/proofs/step_checker.hpp"

namespace planning = mrs::planning;
using mrs::graph::Configuration;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s random N | %s FROM TO N\n", argv[0], argv[0]);
    return 2;
  }
  const bool random = std::string(argv[1]) == "random";
  const std::size_t n = std::strtoul(argv[random ? 2 : 3], nullptr, 10);
  const Configuration start =
      Configuration::from_design(random ? mrs::graph::random_polycube(n, 1) : mrs::graph::make_design(argv[1], n));
  const Configuration goal =
      Configuration::from_design(random ? mrs::graph::random_polycube(n, 2) : mrs::graph::make_design(argv[2], n));
  mrs::graph::Pose placement;
  if (!random) placement = planning::choose_placement(start, goal, planning::Placement::overlap);
  const int power = argc > (random ? 3 : 4) ? std::atoi(argv[random ? 3 : 4]) : 3;
  planning::FrontParams fp;
  fp.power = power;
  if (const char* e = std::getenv("MRS_PROBE_SEED")) fp.seed = std::strtoull(e, nullptr, 10);
  if (power == 0) fp.targets = planning::FrontParams::Targets::nearest;
  const auto t0 = Clock::now();
  const bool back = std::getenv("MRS_PROBE_BACKWARDS") != nullptr;
  const auto f = back ? planning::plan_fronts(planning::apply_placement(goal, placement), start, {}, {}, SIZE_MAX, fp)
                      : planning::plan_fronts(start, goal, placement, {}, SIZE_MAX, fp);
  const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
  const auto bound = planning::bottleneck_bound(start, goal, placement);
  if (!f) {
    std::printf("fronts: nothing (%.2f s), bound %zu\n", secs, bound.value_or(0));
    return 1;
  }
  const auto st = mrs::proofs::check_steps(back ? planning::apply_placement(goal, placement) : start,
                                           planning::to_steps(f->plan), *f->plan.steps);
  bool plan_ok = false;
  if (f->complete && !back) {
    plan_ok = mrs::proofs::check_plan(start, goal, f->plan.placement, f->plan.assignment, planning::to_steps(f->plan),
                                      f->plan.actions)
                  .ok;
  }
  std::printf("fronts: %s, makespan %zu, moves %zu, unsettled %zu, bound %zu, ratio %.1f, steps %s, plan %s, %.2f s\n",
              f->complete ? "complete" : "walled in", f->plan.steps->size(), f->plan.moves.size(), f->unsettled,
              bound.value_or(0), bound && *bound ? double(f->plan.steps->size()) / double(*bound) : 0.0,
              st.ok ? "ok" : st.reason.c_str(), plan_ok ? "ok" : "-", secs);
  return 0;
}
