// SPDX-License-Identifier: BSD-3-Clause
// ompl::tools::Benchmark over OMPL's planners and ours: catalogue and random polycube instances, labelled (the
// catalogue's functions; random polycubes get a grip and a sense module), goals placed for the best overlap. Writes one
// OMPL log per instance (for Planner Arena: scripts/plannerarena.sh) and prints the table planner × (success with a
// checked plan, moves / bound, median time).
//
//   mrs_planning_ompl_bench [--sizes 6,8,10,12] [--seeds 2] [--catalogue 10,12|none] [--runs 1] [--time 10]
//                           [--planners RRT,KPIECE1,...] [--logs DIR] [--seed N]
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/planning/ompl_benchmark.hpp"
#include "mrs/planning/plan.hpp"

namespace {

using mrs::graph::Configuration;
namespace planning = mrs::planning;

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// --planners NAME,NAME,...: rows of planning::kOmplPlanners; an unknown name ends the run with the valid ones.
std::vector<planning::OmplPlanner> ompl_planners(const std::vector<std::string>& names) {
  std::vector<planning::OmplPlanner> out;
  for (const std::string& name : names) {
    const auto planner = planning::ompl_planner_from_string(name);
    if (!planner || *planner == planning::OmplPlanner::automatic) {
      throw std::invalid_argument("--planners: unknown OMPL planner '" + name + "'; expected names of " +
                                  mrs::name_list(planning::kOmplPlanners) + " but auto");
    }
    out.push_back(*planner);
  }
  return out;
}

Configuration functional_polycube(std::size_t n, std::uint64_t seed, std::size_t shift) {
  const Configuration plain = Configuration::from_design(mrs::graph::random_polycube(n, seed));
  std::vector<mrs::graph::Module> modules(plain.design().modules().begin(), plain.design().modules().end());
  modules[shift % n].functions = mrs::graph::FunctionSet(std::vector<std::string>{"grip"});
  modules[(shift + 1) % n].functions = mrs::graph::FunctionSet(std::vector<std::string>{"sense"});
  return Configuration::from_design(mrs::graph::Design::with_face_links("polycube", std::move(modules)));
}

struct Instance {
  std::string name;
  std::size_t modules;
  Configuration start;
  Configuration goal;  // placed
};

struct Tally {
  std::size_t runs = 0;
  std::size_t solved = 0;      // solved with a checked plan
  std::size_t small_runs = 0;  // 6-12 modules
  std::size_t small_solved = 0;
  std::vector<double> ratios;  // moves / bound of the checked plans
  std::vector<double> times;   // of the checked plans
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 == 1 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2.0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> sizes{"6", "8", "10", "12"};
  std::vector<std::string> catalogue{"10", "12"};
  std::size_t seeds = 2;
  planning::OmplBenchmarkParams params;
  params.runs = 1;
  params.max_seconds = 10.0;
  params.planners.clear();
  for (const auto& row : planning::kOmplPlanners) {
    if (row.value != planning::OmplPlanner::automatic) params.planners.push_back(row.value);
  }
  std::string logs = "ompl-bench-logs";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const std::string value = argv[i + 1];
    if (key == "--sizes")
      sizes = split(value);
    else if (key == "--catalogue")
      catalogue = value == "none" ? std::vector<std::string>{} : split(value);
    else if (key == "--seeds")
      seeds = std::stoul(value);
    else if (key == "--runs")
      params.runs = static_cast<unsigned int>(std::stoul(value));
    else if (key == "--time")
      params.max_seconds = std::stod(value);
    else if (key == "--planners")
      params.planners = ompl_planners(split(value));
    else if (key == "--logs")
      logs = value;
    else if (key == "--seed")
      params.seed = std::stoull(value);
    else {
      std::cerr << "unknown option " << key << "\n";
      return 2;
    }
  }
  if (argc % 2 == 0) {
    std::cerr << "usage: mrs_planning_ompl_bench [--sizes 6,8] [--seeds N] [--catalogue 10,12] [--runs N] [--time S] "
                 "[--planners A,B] [--logs DIR] [--seed N]\n";
    return 2;
  }
  std::vector<Instance> instances;
  for (const std::string& s : sizes) {
    const std::size_t n = std::stoul(s);
    for (std::uint64_t k = 0; k < seeds; ++k) {
      const Configuration start = functional_polycube(n, 100 + 2 * k, 0);
      const Configuration goal =
          planning::place_goal(start, functional_polycube(n, 101 + 2 * k, n / 2), planning::Placement::overlap);
      instances.push_back({fmt::format("polycube{}-s{}", n, k), n, start, goal});
    }
  }
  const std::vector<std::pair<std::string, std::string>> pairs{{"chair", "table"}, {"table", "cane"}};
  for (const std::string& s : catalogue) {
    const std::size_t n = std::stoul(s);
    for (const auto& [a, b] : pairs) {
      const Configuration start = Configuration::from_design(mrs::graph::make_design(a, n));
      const Configuration goal = planning::place_goal(start, Configuration::from_design(mrs::graph::make_design(b, n)),
                                                      planning::Placement::overlap);
      instances.push_back({fmt::format("{}-{}{}", a, b, n), n, start, goal});
    }
  }
  std::filesystem::create_directories(logs);
  std::map<std::string, Tally> tally;
  for (const Instance& inst : instances) {
    planning::OmplBenchmarkParams p = params;
    p.experiment = "mrs-" + inst.name;
    const std::string log = planning::run_ompl_benchmark(inst.start, inst.goal, p);
    std::ofstream(std::filesystem::path(logs) / (inst.name + ".log")) << log;
    for (const auto& r : planning::read_ompl_benchmark_log(log, inst.name)) {
      Tally& t = tally[r.planner];
      std::size_t moves_seen = 0;
      for (std::size_t k = 0; k < r.solved.size(); ++k) {
        const bool ok = r.solved[k] && (r.checked.size() != r.solved.size() || r.checked[k]);
        ++t.runs;
        const bool small = inst.modules >= 6 && inst.modules <= 12;
        t.small_runs += small ? 1 : 0;
        if (r.solved[k]) ++moves_seen;
        if (!ok) continue;
        ++t.solved;
        t.small_solved += small ? 1 : 0;
        t.times.push_back(r.times[k]);
        if (r.bound && *r.bound > 0 && moves_seen - 1 < r.moves.size())
          t.ratios.push_back(r.moves[moves_seen - 1] / *r.bound);
      }
      fmt::print(stderr, "{:<18} {:<28} {}/{} solved and checked\n", inst.name, r.planner,
                 static_cast<std::size_t>(r.checked_rate() * static_cast<double>(r.solved.size()) + 0.5),
                 r.solved.size());
    }
  }
  fmt::print("| planner | solved (checked) | solved 6–12 modules | median moves / bound | median time (s) |\n");
  fmt::print("|---|---|---|---|---|\n");
  for (const auto& [name, t] : tally) {
    fmt::print(
        "| {} | {}/{} | {}/{} ({:.0f} %) | {:.2f} | {:.3f} |\n", name, t.solved, t.runs, t.small_solved, t.small_runs,
        t.small_runs == 0 ? 0.0 : 100.0 * static_cast<double>(t.small_solved) / static_cast<double>(t.small_runs),
        median(t.ratios), median(t.times));
  }
  fmt::print("\n{} instances, {} run(s) each, {:.0f} s limit per run, logs in {}/\n", instances.size(), params.runs,
             params.max_seconds, logs);
  return 0;
}
