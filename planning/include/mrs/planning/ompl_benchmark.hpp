#pragma once
/// \file
/// Running the lattice planners through ompl::tools::Benchmark and reading its log back. No OMPL type appears
/// here: the log is OMPL's text format, parsed by read_ompl_benchmark_log.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mrs/graph/configuration.hpp"

namespace mrs::planning {

/// What the OMPL benchmark runs.
struct OmplBenchmarkParams {
  std::vector<std::string> planners{"LatticeAStar", "LatticeGreedy"};  ///< OMPL planner names of planning/
  unsigned int runs = 5;          ///< runs per planner
  double max_seconds = 10.0;      ///< per run
  double max_memory_mb = 4096.0;  ///< per run
  std::string experiment = "mrs-lattice";
  std::uint64_t seed = 1;
};

/// Runs ompl::tools::Benchmark on start -> goal and returns OMPL's log text (saveResultsToStream). Each run also
/// records "moves INTEGER", the number of moves of its solution.
[[nodiscard]] std::string run_ompl_benchmark(const graph::Configuration& start, const graph::Configuration& goal,
                                             const OmplBenchmarkParams& params = {});

/// One planner's results in an OMPL benchmark log.
struct OmplPlannerRuns {
  std::string planner;             ///< as logged, e.g. "geometric_LatticeGreedy"
  std::vector<double> times;       ///< "time REAL" per run, seconds
  std::vector<bool> solved;        ///< "solved BOOLEAN" per run
  std::vector<double> moves;       ///< "moves INTEGER" of the solved runs (or "solution segments INTEGER")
  [[nodiscard]] double success_rate() const;
  [[nodiscard]] double median_time() const;
};

/// Parses the text log written by ompl::tools::Benchmark::saveResultsToStream. Throws mrs::InputError naming
/// `source` and the line when the text is not such a log.
[[nodiscard]] std::vector<OmplPlannerRuns> read_ompl_benchmark_log(std::string_view text,
                                                                   const std::string& source = "<ompl log>");

}  // namespace mrs::planning
