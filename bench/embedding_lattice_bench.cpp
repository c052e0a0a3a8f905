// SPDX-License-Identifier: BSD-3-Clause
// The lattice families (tests/support lattice_families.hpp): catalogue pairs, planted sub-shapes of random polycubes
// (placed and rotated), and no-instances by construction. One benchmark per family decides every pair once with
// `decide(auto)` (every yes checked by proofs::check_embedding inside decide) and once with Boost.Graph's
// vf2_subgraph_mono (labelled: function subsumption as the vertex predicate) in a forked child capped at MRS_VF2_LIMIT
// seconds (default 2; vf2 has no deadline of its own). Counters: yes / no / undecided, median and max seconds, the same
// for vf2, the ratio vf2 median / our median, and per stage the count and the median. After the run a markdown table
// (the one in embedding/README.md) is printed to stderr.
//
//   build/release/bench/mrs_embedding_lattice_bench --benchmark_counters_tabular=true
//   MRS_EMBED_LIMIT=1 (our time limit per pair, default 1 s), MRS_VF2_LIMIT=2,
//   MRS_EMBED_ALGORITHM=auto (any --algorithm name: e.g. monomorphism to time that stage alone), MRS_VF2=0 (skip vf2)
#include <benchmark/benchmark.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "mrs/embedding/embed.hpp"
#include "mrs/proofs/no_certificate.hpp"
#include "mrs/test_support/lattice_families.hpp"
#include "mrs/test_support/vf2_peer.hpp"

namespace {

using mrs::embedding::Answer;
using mrs::graph::Design;
namespace ts = mrs::test_support;
using Clock = std::chrono::steady_clock;

double env_seconds(const char* name, double fallback) {
  const char* text = std::getenv(name);
  return text != nullptr ? std::atof(text) : fallback;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 == 1 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

struct Vf2Run {
  int answer = -1;  // 1 yes, 0 no, -1 timeout
  double seconds = 0.0;
};

/// vf2_subgraph_mono in a forked child (it cannot be stopped from inside), killed after `limit` seconds.
Vf2Run vf2_capped(const Design& sub, const Design& super, double limit) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  const pid_t child = fork();
  if (child == 0) {
    close(fds[0]);
    alarm(static_cast<unsigned>(std::max(1.0, limit)));
    const auto start = Clock::now();
    const bool found = mrs::test_support::vf2_monomorphism_exists(sub, super);
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    const double message[2] = {found ? 1.0 : 0.0, seconds};
    const ssize_t written = write(fds[1], message, sizeof message);
    _exit(written == static_cast<ssize_t>(sizeof message) ? 0 : 1);
  }
  close(fds[1]);
  double message[2] = {-1.0, limit};
  Vf2Run run;
  run.seconds = limit;
  if (read(fds[0], message, sizeof message) == static_cast<ssize_t>(sizeof message)) {
    run.answer = message[0] > 0.5 ? 1 : 0;
    run.seconds = message[1];
  }
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  return run;
}

struct Row {
  std::string family;
  std::size_t pairs = 0;
  int yes = 0, no = 0, undecided = 0, wrong = 0;
  int certified = 0;            ///< noes with a certificate proofs::check_no_embedding accepts
  std::vector<double> check_s;  ///< the checker's time on each certified no, measured again here
  double median_s = 0, max_s = 0;
  int vf2_yes = 0, vf2_no = 0, vf2_timeout = 0;
  double vf2_median_s = 0;
  std::map<std::string, std::vector<double>> by_stage;
};

std::vector<Row>& rows() {
  static std::vector<Row> all;
  return all;
}

void Family(benchmark::State& state, const std::string& name) {
  const std::vector<ts::LatticePair> pairs = ts::lattice_family(name);
  const double limit = env_seconds("MRS_EMBED_LIMIT", 1.0);
  const double vf2_limit = env_seconds("MRS_VF2_LIMIT", 2.0);
  const char* algorithm_name = std::getenv("MRS_EMBED_ALGORITHM");
  const auto algorithm = mrs::embedding::algorithm_from_string(algorithm_name != nullptr ? algorithm_name : "auto");
  const bool run_vf2 = env_seconds("MRS_VF2", 1.0) != 0.0;
  if (!algorithm) {
    state.SkipWithError("unknown MRS_EMBED_ALGORITHM");
    return;
  }
  Row row;
  for (auto _ : state) {
    row = Row{};
    row.family = name;
    row.pairs = pairs.size();
    std::vector<double> ours;
    std::vector<double> theirs;
    for (const auto& p : pairs) {
      mrs::embedding::EmbedParams params;
      params.deadline = mrs::Deadline::after(limit);
      params.algorithm = *algorithm;
      const auto r = mrs::embedding::decide(p.sub, p.super, params);
      ours.push_back(r.stats.seconds);
      row.max_s = std::max(row.max_s, r.stats.seconds);
      row.by_stage[mrs::embedding::to_string(r.stage)].push_back(r.stats.seconds);
      if (r.answer == Answer::yes) ++row.yes;
      if (r.answer == Answer::no) {
        ++row.no;
        if (r.certificate) {
          const auto start = std::chrono::steady_clock::now();
          const bool ok = mrs::proofs::check_no_embedding(p.sub, p.super, *r.certificate).ok;
          row.check_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
          row.certified += ok ? 1 : 0;
        }
      }
      if (r.answer == Answer::undecided) ++row.undecided;
      if (!p.expected.empty() && r.answer != Answer::undecided && mrs::embedding::to_string(r.answer) != p.expected) {
        ++row.wrong;
      }
      if (run_vf2) {
        const Vf2Run v = vf2_capped(p.sub, p.super, vf2_limit);
        theirs.push_back(v.seconds);
        (v.answer == 1 ? row.vf2_yes : v.answer == 0 ? row.vf2_no : row.vf2_timeout) += 1;
      }
    }
    row.median_s = median(ours);
    row.vf2_median_s = median(theirs);
  }
  state.counters["pairs"] = static_cast<double>(row.pairs);
  state.counters["yes"] = row.yes;
  state.counters["no"] = row.no;
  state.counters["undecided"] = row.undecided;
  state.counters["wrong"] = row.wrong;
  state.counters["certified"] = row.certified;
  state.counters["check_median_ms"] = median(row.check_s) * 1e3;
  state.counters["median_ms"] = row.median_s * 1e3;
  state.counters["max_ms"] = row.max_s * 1e3;
  state.counters["vf2_yes"] = row.vf2_yes;
  state.counters["vf2_no"] = row.vf2_no;
  state.counters["vf2_timeout"] = row.vf2_timeout;
  state.counters["vf2_median_ms"] = row.vf2_median_s * 1e3;
  state.counters["vf2_over_ours"] = row.median_s > 0 ? row.vf2_median_s / row.median_s : 0.0;
  for (const auto& [stage, times] : row.by_stage) {
    state.counters["n_" + stage] = static_cast<double>(times.size());
    state.counters["ms_" + stage] = median(times) * 1e3;
  }
  rows().push_back(row);
}

int register_families() {
  for (const std::string& name : ts::lattice_family_names()) {
    benchmark::RegisterBenchmark(("embed_lattice/" + name).c_str(), [name](benchmark::State& s) { Family(s, name); })
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  return 0;
}

const int kRegistered = register_families();

void print_table() {
  std::fprintf(
      stderr,
      "\n| family | pairs | yes | no | certified noes | check median s | undecided | median s | max s | by stage "
      "(count × median s) | vf2 yes/no/timeout | vf2 median s | vf2 / ours |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows()) {
    std::string stages;
    for (const auto& [stage, times] : r.by_stage) {
      char part[96];
      std::snprintf(part, sizeof part, "%s%s %zu × %.4f", stages.empty() ? "" : ", ", stage.c_str(), times.size(),
                    median(times));
      stages += part;
    }
    std::fprintf(stderr, "| %s | %zu | %d | %d | %d | %.4f | %d | %.4f | %.4f | %s | %d/%d/%d | %.4f | %.1f |%s\n",
                 r.family.c_str(), r.pairs, r.yes, r.no, r.certified, median(r.check_s), r.undecided, r.median_s,
                 r.max_s, stages.c_str(), r.vf2_yes, r.vf2_no, r.vf2_timeout, r.vf2_median_s,
                 r.median_s > 0 ? r.vf2_median_s / r.median_s : 0.0, r.wrong > 0 ? " WRONG ANSWERS" : "");
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_table();
  (void)kRegistered;
  return 0;
}
