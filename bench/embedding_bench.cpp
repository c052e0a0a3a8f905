// SPDX-License-Identifier: BSD-3-Clause
// The thesis' grid (docs/design/embedding.md, thesis 5.4): |M1| ∈ {100, 200, 300, 1000, 2000}, |M2| ∈ {500, 950, 2000,
// 4000}, Ts ∈ {5, 10, 15, 20}, on spanning trees of random polycubes. Two kinds of pairs per grid point:
//   yes    — the sub-tree is a contraction of a random connected piece of the super-tree (degree-2 modules
//            suppressed, leaves trimmed), relabelled: it embeds by construction;
//   random — an independent random polycube tree of |M1| modules: mostly no.
// Each benchmark decides one pair once per iteration and reports the cost model of docs/design/embedding.md as
// counters: iterations (rootings of S2), messages, energy, the answer (1 yes, 0 no, -1 undecided) and the sizes, so
// that scripts/embedding_figures.sh can build the table and the figures like Fig. 5.8–5.10 from the JSON output.
//
// Run (Release, one core):
//   mrs_embedding_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//     --benchmark_format=json > embedding.json
// The rooted variants (naive SET, FSET) can need up to |M2| passes; each decision has a time limit
// (MRS_EMBED_BENCH_LIMIT wall-clock seconds, default 20) after which it counts as undecided rather than running for
// hours.

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "mrs/core/random.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/graph/generators.hpp"

namespace {

using mrs::embedding::Algorithm;
using mrs::embedding::Answer;
using mrs::graph::Design;
using mrs::graph::ModuleId;

struct Pair {
  Design sub;
  Design super;
};

const Pair& pair_for(bool yes, std::size_t m1, std::size_t m2) {
  static std::map<std::tuple<bool, std::size_t, std::size_t>, Pair> cache;
  const auto key = std::make_tuple(yes, m1, m2);
  auto it = cache.find(key);
  if (it == cache.end()) {
    Design super = mrs::graph::random_polycube_tree(m2, 1000 + m2);
    Design sub =
        yes ? mrs::graph::random_contraction(super, m1, 7 * m1 + m2) : mrs::graph::random_polycube_tree(m1, 5000 + m1);
    it = cache.emplace(key, Pair{std::move(sub), std::move(super)}).first;
  }
  return it->second;
}

double time_limit() {
  const char* text = std::getenv("MRS_EMBED_BENCH_LIMIT");
  return text != nullptr ? std::atof(text) : 20.0;
}

void run_decision(benchmark::State& state, Algorithm algorithm, bool yes, std::size_t m1, std::size_t m2, double ts) {
  const Pair& pair = pair_for(yes, m1, m2);
  mrs::embedding::EmbedParams params;
  params.algorithm = algorithm;
  params.ts_percent = ts > 0 ? ts : 10.0;
  params.seed = 1;
  mrs::embedding::EmbedResult result;
  for (auto _ : state) {
    params.deadline = mrs::Deadline::after(time_limit());
    result = mrs::embedding::decide(pair.sub, pair.super, params);
    benchmark::DoNotOptimize(result);
  }
  state.counters["m1"] = static_cast<double>(pair.sub.module_count());
  state.counters["m2"] = static_cast<double>(m2);
  state.counters["ts"] = ts;
  state.counters["answer"] = result.answer == Answer::yes ? 1.0 : result.answer == Answer::no ? 0.0 : -1.0;
  state.counters["rootings"] = static_cast<double>(result.stats.iterations);
  state.counters["messages"] = static_cast<double>(result.stats.messages);
  state.counters["energy"] = result.stats.energy;
  if (const auto& f = result.stats.fset) {  // FSET's two stages, separately (docs/design/embedding.md)
    state.counters["stage1_messages"] = static_cast<double>(f->training_messages);
    state.counters["stage1_seconds"] = f->training_seconds;
    state.counters["stage1_candidates"] = static_cast<double>(f->candidates);
    state.counters["stage2_rootings"] = static_cast<double>(f->formation_iterations);
    state.counters["stage2_messages"] = static_cast<double>(f->formation_messages);
    state.counters["stage2_seconds"] = f->formation_seconds;
    state.counters["first_candidate_succeeded"] = f->first_candidate_succeeded ? 1.0 : 0.0;
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.SetLabel(mrs::embedding::to_string(result.answer));
  state.counters["peak_rss_mb"] = static_cast<double>(usage.ru_maxrss) / 1024.0;  // process-wide high-water mark
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(m1 * m2));
}

const std::vector<std::size_t> kSub{100, 200, 300, 1000, 2000};
const std::vector<std::size_t> kSuper{500, 950, 2000, 4000};
const std::vector<double> kTs{5, 10, 15, 20};

int register_grid() {
  for (const bool yes : {true, false}) {
    const std::string kind = yes ? "yes" : "random";
    for (const std::size_t m2 : kSuper) {
      for (const std::size_t m1 : kSub) {
        if (m1 > m2) continue;
        const std::string size = "/m1=" + std::to_string(m1) + "/m2=" + std::to_string(m2);
        const auto add = [&](Algorithm a, double ts) {
          const std::string name = "embed/" + mrs::embedding::to_string(a) + "/" + kind + size +
                                   "/ts=" + std::to_string(static_cast<int>(ts));
          benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& s) { run_decision(s, a, yes, m1, m2, ts); })
              ->Unit(benchmark::kMillisecond)
              ->Iterations(1)
              ->UseRealTime();
        };
        add(Algorithm::set, 0);
        add(Algorithm::set_naive, 0);
        for (const double ts : kTs) add(Algorithm::fset, ts);          // Algorithm 6
        for (const double ts : kTs) add(Algorithm::fset_uniform, ts);  // the earlier reading
        add(Algorithm::fset_ranked, 0);
      }
    }
  }
  return 0;
}

const int kRegistered = register_grid();

}  // namespace

BENCHMARK_MAIN();
