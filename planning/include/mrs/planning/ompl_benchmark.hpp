// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Running the lattice planners through ompl::tools::Benchmark and reading its log back. No OMPL type appears
/// here: the log is OMPL's text format, parsed by read_ompl_benchmark_log.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mrs/graph/configuration.hpp"
#include "mrs/planning/plan.hpp"

namespace mrs::planning {

/// What the OMPL benchmark runs.
struct OmplBenchmarkParams {
  /// Rows of kOmplPlanners (not automatic): ours (LatticeAStar, LatticeGreedy), OMPL's control-based planners
  /// (RRT, KPIECE1, EST, SST, PDST) and OMPL's geometric ones routing one module at a time (RRTConnect, PRM).
  std::vector<OmplPlanner> planners{OmplPlanner::lattice_astar, OmplPlanner::lattice_greedy};
  unsigned int runs = 5;          ///< runs per planner
  double max_seconds = 10.0;      ///< per run
  double max_memory_mb = 4096.0;  ///< per run
  std::string experiment = "mrs-lattice";
  std::uint64_t seed = 1;                    ///< reaches ompl::RNG::setSeed before any OMPL object is made
  std::size_t astar_node_limit = 2'000'000;  ///< LatticeAStar's expanded states (as PlanParams::astar_node_limit)
};

/// Runs ompl::tools::Benchmark on start -> goal (the goal already placed; modules labelled, the assignment the
/// minimum-cost compatible one) and returns OMPL's log text (saveResultsToStream). Each run also records
/// "moves INTEGER" (its solution's moves), "checked BOOLEAN" (proofs::check_plan, labelled, accepted the plan) and
/// "bound INTEGER" (the instance's labelled lower bound). Throws mrs::InputError when no compatible assignment
/// exists or a planner is OmplPlanner::automatic.
[[nodiscard]] std::string run_ompl_benchmark(const graph::Configuration& start, const graph::Configuration& goal,
                                             const OmplBenchmarkParams& params = {});

/// One planner's results in an OMPL benchmark log.
struct OmplPlannerRuns {
  std::string planner;          ///< as logged, e.g. "geometric_LatticeGreedy"
  std::vector<double> times;    ///< "time REAL" per run, seconds
  std::vector<bool> solved;     ///< "solved BOOLEAN" per run
  std::vector<double> moves;    ///< "moves INTEGER" of the solved runs (or "solution segments INTEGER")
  std::vector<bool> checked;    ///< "checked BOOLEAN" per run, when logged: the plan checker accepted it
  std::optional<double> bound;  ///< "bound INTEGER" of the instance, when logged
  [[nodiscard]] double success_rate() const;
  /// The share of runs that are solved and, when logged, checked.
  [[nodiscard]] double checked_rate() const;
  [[nodiscard]] double median_time() const;
};

/// Parses the text log written by ompl::tools::Benchmark::saveResultsToStream. Throws mrs::InputError naming
/// `source` and the line when the text is not such a log.
[[nodiscard]] std::vector<OmplPlannerRuns> read_ompl_benchmark_log(std::string_view text,
                                                                   const std::string& source = "<ompl log>");

}  // namespace mrs::planning
