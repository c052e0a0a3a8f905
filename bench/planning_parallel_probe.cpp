// SPDX-License-Identifier: BSD-3-Clause
// The front planner alone on one pair (development aid): `mrs_planning_parallel_probe random N` (polycube seed 1 ->
// seed 2, as given) or `mrs_planning_parallel_probe FROM TO N` (catalogue, goal placed for overlap). Prints the
// makespan, moves, whether it completed, the bottleneck bound, the step check and the seconds. Power 0: nearest holes;
// below 0: claimed holes in -power rounds; MRS_SEARCHES=k connectivity searches a step; MRS_PROBE_STALL=w,s the stall
// stop.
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
#include <map>
#include <tuple>

#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/planning/schedule.hpp"
#include "mrs/proofs/plan_checker.hpp"
#include "mrs/proofs/step_checker.hpp"

namespace planning = mrs::planning;
using mrs::graph::Configuration;
using Clock = std::chrono::steady_clock;

// What limits the packed sequential plan of the random pair (`seq N`): a module's own moves run one a step, so the
// makespan is at least its move count; prints the most moves of one module, how many modules make many moves, and
// per module of the ten busiest its moves, its move distance start -> end, and the steps of its first and last move.
int sequential_profile(std::size_t n) {
  const Configuration start = Configuration::from_design(mrs::graph::random_polycube(n, 1));
  const Configuration goal = Configuration::from_design(mrs::graph::random_polycube(n, 2));
  const planning::PlanResult r = planning::plan(start, goal);
  if (r.status != planning::Status::solved) return 1;
  const planning::ScheduleResult s = planning::schedule(start, r.plan);
  const planning::Plan& p = s.plan;
  std::vector<std::size_t> first(n, SIZE_MAX), last(n, 0);
  std::vector<mrs::graph::Cell> end = start.cells();
  for (std::size_t k = 0; k < p.steps->size(); ++k) {
    for (const std::size_t i : (*p.steps)[k]) {
      const std::size_t m = p.moves[i].module.index();
      first[m] = std::min(first[m], k + 1);
      last[m] = k + 1;
      end[m] = p.moves[i].to;
    }
  }
  std::vector<std::size_t> order(n);
  for (std::size_t m = 0; m < n; ++m) order[m] = m;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.actions[a] > p.actions[b]; });
  std::size_t over[5] = {0, 0, 0, 0, 0};
  std::size_t total_d = 0, moved = 0;
  for (std::size_t m = 0; m < n; ++m) {
    const std::size_t a = p.actions[m];
    for (std::size_t t = 0; t < 5; ++t) over[t] += a >= 10 * (t + 1) ? 1 : 0;
    if (a > 0) {
      ++moved;
      total_d += planning::move_distance(start.cells()[m], end[m]);
    }
  }
  std::printf("makespan %zu, chain %zu, moves %zu, moved modules %zu (sum of their distances %zu)\n", p.steps->size(),
              s.critical_path, p.moves.size(), moved, total_d);
  std::printf("modules with >=10/20/30/40/50 moves: %zu/%zu/%zu/%zu/%zu\n", over[0], over[1], over[2], over[3],
              over[4]);
  for (std::size_t k = 0; k < 10 && k < n; ++k) {
    const std::size_t m = order[k];
    std::printf("module %zu: %zu moves, distance %zu, steps %zu..%zu\n", m, static_cast<std::size_t>(p.actions[m]),
                static_cast<std::size_t>(planning::move_distance(start.cells()[m], end[m])), first[m], last[m]);
  }
  // Per tenth of the steps: moves made, and modules moving.
  const std::size_t tenth = std::max<std::size_t>(1, p.steps->size() / 10);
  for (std::size_t k0 = 0; k0 < p.steps->size(); k0 += tenth) {
    std::size_t mv = 0;
    for (std::size_t k = k0; k < std::min(p.steps->size(), k0 + tenth); ++k) mv += (*p.steps)[k].size();
    std::printf("steps %zu..%zu: %zu moves\n", k0 + 1, std::min(p.steps->size(), k0 + tenth), mv);
  }
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s random N | %s FROM TO N\n", argv[0], argv[0]);
    return 2;
  }
  if (std::string(argv[1]) == "seq") return sequential_profile(std::strtoul(argv[2], nullptr, 10));
  const bool random = std::string(argv[1]) == "random";
  const std::size_t n = std::strtoul(argv[random ? 2 : 3], nullptr, 10);
  const Configuration start =
      Configuration::from_design(random ? mrs::graph::random_polycube(n, 1) : mrs::graph::make_design(argv[1], n));
  const Configuration goal =
      Configuration::from_design(random ? mrs::graph::random_polycube(n, 2) : mrs::graph::make_design(argv[2], n));
  mrs::graph::Pose placement;
  if (!random) placement = planning::choose_placement(start, goal, planning::Placement::overlap);
  if (const char* e = std::getenv("MRS_PROBE_RANK"); e != nullptr && !random) {
    // The k-th best-overlap translation (0: the overlap placement's; ties by the smallest L1, then lexicographic).
    std::map<std::tuple<int, int, int>, std::size_t> votes;
    for (const auto s : start.cells())
      for (const auto g : goal.cells()) ++votes[{s.x - g.x, s.y - g.y, s.z - g.z}];
    std::vector<std::pair<std::size_t, mrs::graph::Cell>> ranked;
    for (const auto& [t, v] : votes) ranked.push_back({v, {std::get<0>(t), std::get<1>(t), std::get<2>(t)}});
    std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) {
      if (a.first != b.first) return a.first > b.first;
      const int la = std::abs(a.second.x) + std::abs(a.second.y) + std::abs(a.second.z);
      const int lb = std::abs(b.second.x) + std::abs(b.second.y) + std::abs(b.second.z);
      if (la != lb) return la < lb;
      return std::tie(a.second.x, a.second.y, a.second.z) < std::tie(b.second.x, b.second.y, b.second.z);
    });
    const std::size_t k = std::min<std::size_t>(std::strtoul(e, nullptr, 10), ranked.size() - 1);
    placement.translation = ranked[k].second;
    std::printf("rank %zu: translation (%d,%d,%d), overlap %zu\n", k, ranked[k].second.x, ranked[k].second.y,
                ranked[k].second.z, ranked[k].first);
  }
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
  if (const char* e = std::getenv("MRS_SEARCHES")) fp.connectivity_searches = std::strtoul(e, nullptr, 10);
  if (const char* e = std::getenv("MRS_PROBE_STALL")) std::sscanf(e, "%zu,%zu", &fp.stall_window, &fp.stall_settled);
  if (power < 0) {
    // Claimed targets in -power rounds.
    fp.targets = planning::FrontParams::Targets::claimed;
    fp.claim_rounds = static_cast<std::size_t>(-power);
  }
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
