// SPDX-License-Identifier: BSD-3-Clause
// The front planner alone on one pair (development aid): `mrs_planning_parallel_probe random N` (polycube seed 1 ->
// seed 2, as given) or `mrs_planning_parallel_probe FROM TO N` (catalogue, goal placed for overlap). Prints the
// makespan, moves, whether it completed, the bottleneck bound, the step check and the seconds.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>
#include <array>
#include <deque>
#include <unordered_map>
#include <unordered_set>
#include <algorithm>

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
  if (const char* e = std::getenv("MRS_PROBE_SHIFT")) {
    // The placement moved by "dx,dy,dz" (to see how the placement's depth in layers sets the makespan).
    int dx = 0, dy = 0, dz = 0;
    if (std::sscanf(e, "%d,%d,%d", &dx, &dy, &dz) == 3)
      placement.translation = placement.translation + mrs::graph::Cell{dx, dy, dz};
  }
  const int power = argc > (random ? 3 : 4) ? std::atoi(argv[random ? 3 : 4]) : 3;
  planning::FrontParams fp;
  fp.power = power;
  if (const char* e = std::getenv("MRS_PROBE_SEED")) fp.seed = std::strtoull(e, nullptr, 10);
  fp.through_holes = std::getenv("MRS_PROBE_THROUGH_HOLES") != nullptr;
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
  if (std::getenv("MRS_PROBE_TRACE") != nullptr) {
    // Moves per step, and per step the modules making their last move (when the plan's modules finish).
    std::vector<std::size_t> last(start.module_count(), 0), per_step;
    for (std::size_t k = 0; k < f->plan.steps->size(); ++k) {
      per_step.push_back((*f->plan.steps)[k].size());
      for (const std::size_t i : (*f->plan.steps)[k]) last[f->plan.moves[i].module.index()] = k + 1;
    }
    std::vector<std::size_t> finishing(f->plan.steps->size() + 1, 0);
    for (const std::size_t l : last) ++finishing[l];
    for (std::size_t k = 0; k < per_step.size(); ++k)
      std::printf("step %zu: %zu moves, %zu modules finish\n", k + 1, per_step[k], finishing[k + 1]);
    // The goal's depth in layers: breadth-first over the placed goal's face neighbours from the cells the start
    // already holds (a hole can be filled only once a neighbour is held, scaffolds aside).
    const Configuration placed = planning::apply_placement(goal, placement);
    std::unordered_map<mrs::graph::Cell, int, mrs::graph::CellHash> depth;
    const std::vector<mrs::graph::Cell> start_cells = start.cells();
    std::unordered_set<mrs::graph::Cell, mrs::graph::CellHash> held(start_cells.begin(), start_cells.end());
    std::deque<mrs::graph::Cell> queue;
    for (const auto c : placed.cells()) depth.emplace(c, -1);
    for (const auto c : placed.cells()) {
      if (held.contains(c)) {
        depth[c] = 0;
        queue.push_back(c);
      }
    }
    int deepest = 0;
    std::size_t holes = 0;
    while (!queue.empty()) {
      const auto c = queue.front();
      queue.pop_front();
      for (const auto d :
           std::array<mrs::graph::Cell, 6>{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}}) {
        const auto it = depth.find(c + d);
        if (it == depth.end() || it->second >= 0) continue;
        it->second = depth[c] + 1;
        deepest = std::max(deepest, it->second);
        ++holes;
        queue.push_back(c + d);
      }
    }
    std::printf("holes %zu, deepest layer %d\n", holes, deepest);
    if (const char* e = std::getenv("MRS_PROBE_FILLS"); e != nullptr && !back) {
      // The step at which each goal cell last receives a module, as "cell:step" for the holes.
      std::unordered_map<mrs::graph::Cell, std::size_t, mrs::graph::CellHash> filled_at;
      for (std::size_t k = 0; k < f->plan.steps->size(); ++k)
        for (const std::size_t i : (*f->plan.steps)[k]) filled_at[f->plan.moves[i].to] = k + 1;
      for (const auto c : placed.cells())
        if (!held.contains(c)) std::printf("(%d,%d,%d) depth %d filled %zu\n", c.x, c.y, c.z, depth[c], filled_at[c]);
    }
    if (std::getenv("MRS_PROBE_LATE") != nullptr) {
      // The modules still moving in the last tenth of the steps: where they started, when they first moved, and how
      // many moves they made.
      std::vector<std::size_t> first(start.module_count(), 0);
      for (std::size_t k = f->plan.steps->size(); k-- > 0;)
        for (const std::size_t i : (*f->plan.steps)[k]) first[f->plan.moves[i].module.index()] = k + 1;
      for (std::size_t m = 0; m < start.module_count(); ++m) {
        if (10 * last[m] < 9 * f->plan.steps->size()) continue;
        const auto c = start.cells()[m];
        std::size_t end_step = last[m];
        mrs::graph::Cell end{};
        for (const auto& mv : f->plan.moves)
          if (mv.module.index() == m) end = mv.to;
        std::printf("late module %zu from (%d,%d,%d) to (%d,%d,%d): moves %zu, first %zu, last %zu\n", m, c.x, c.y, c.z,
                    end.x, end.y, end.z, static_cast<std::size_t>(f->plan.actions[m]), first[m], end_step);
      }
    }
    std::size_t most = 0;
    for (const auto a : f->plan.actions) most = std::max<std::size_t>(most, a);
    std::printf("most moves of one module: %zu\n", most);
  }
  if (f->complete) {
    const Configuration from = back ? planning::apply_placement(goal, placement) : start;
    const auto t1 = Clock::now();
    const planning::ScheduleResult s = planning::schedule(from, f->plan);
    std::printf("re-packed: makespan %zu, chain %zu, restarts %zu%s, %.2f s\n", s.plan.steps->size(), s.critical_path,
                s.restarts, s.sequential ? " (one a step)" : "",
                std::chrono::duration<double>(Clock::now() - t1).count());
  }
  return 0;
}
