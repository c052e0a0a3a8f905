// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// bench/bench_main.hpp: the main() of a benchmark program that registers its benchmarks at run time.
#include <benchmark/benchmark.h>

namespace mrs::bench {

/// What a program does with command-line arguments that Google Benchmark does not know.
enum class UnknownArguments { ignore, refuse };

/// Registers the benchmarks (`register_all`), runs those --benchmark_filter selects and returns main()'s exit code:
/// 1 when `unknown` is refuse and an argument is not Google Benchmark's (it says which), else 0.
inline int run_benchmarks(int argc, char** argv, void (*register_all)(), UnknownArguments unknown) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (unknown == UnknownArguments::refuse && benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace mrs::bench
