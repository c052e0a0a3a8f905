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
//   MRS_EMBED_NODES=N: a count limit instead of the time limit, so that the answers do not move with the load: no
//   deadline, and N nodes each for the topological search and for the complete search after it (their
//   EmbedParams topological_node_limit and node_limit; the other stages keep their own count limits).
#include <benchmark/benchmark.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "mrs/embedding/embed.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/io.hpp"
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

const std::vector<std::vector<const char*>>& scenario_kinds() {
  static const std::vector<std::vector<const char*>> kinds{
      {"chair", "table", "cane"}, {"mtran-chair", "wall", "stroller"}, {"boat", "wheel", "snake"}};
  return kinds;
}

/// The bench's own families (see the file comment); empty for another name.
std::vector<ts::LatticePair> bench_family(const std::string& name) {
  std::vector<ts::LatticePair> pairs;
  if (name == "cross-300") {
    for (const auto& kinds : scenario_kinds()) {
      for (const char* small : kinds) {
        for (const char* large : kinds) {
          pairs.push_back({name, std::string(small) + " 100 in " + large + " 300", mrs::graph::make_design(small, 100),
                           mrs::graph::make_design(large, 300), ""});
        }
      }
    }
  } else if (name == "subdivided" || name == "subdivided-extra") {
    const double extra = name == "subdivided" ? 0.0 : 0.1;
    std::uint64_t seed = 1;
    for (const auto& kinds : scenario_kinds()) {
      for (const char* kind : kinds) {
        for (const std::size_t n : {40, 50}) {
          const Design sub = mrs::graph::make_design(kind, n);
          Design super = mrs::test_support::subdivision(sub, seed++, extra);
          pairs.push_back({name, std::string(kind) + " " + std::to_string(n), sub, std::move(super), "yes"});
        }
      }
    }
  }
  return pairs;
}

/// MRS_DUMP_DIR=DIR writes each pair as DIR/<family>-<name>-{sub,super}.json (spaces as '-'), so that one pair can be
/// run alone with `mrs embed` (the subdivisions exist only here).
void dump_pair(const ts::LatticePair& p) {
  const char* dir = std::getenv("MRS_DUMP_DIR");
  if (dir == nullptr || *dir == 0) return;
  std::string stem = p.family + "-" + p.name;
  std::replace(stem.begin(), stem.end(), ' ', '-');
  mrs::graph::write_design(p.sub, std::string(dir) + "/" + stem + "-sub.json");
  mrs::graph::write_design(p.super, std::string(dir) + "/" + stem + "-super.json");
}

std::vector<std::string> family_names() {
  std::vector<std::string> names = ts::lattice_family_names();
  for (const char* own : {"cross-300", "subdivided", "subdivided-extra"}) names.emplace_back(own);
  const char* only = std::getenv("MRS_FAMILIES");
  if (only == nullptr || *only == 0) return names;
  std::vector<std::string> kept;
  std::stringstream list(only);
  for (std::string item; std::getline(list, item, ',');) {
    if (std::find(names.begin(), names.end(), item) != names.end()) kept.push_back(item);
  }
  return kept;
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
  int certified = 0;              ///< noes with a certificate proofs::check_no_embedding accepts
  std::vector<double> check_s;    ///< the checker's time on each certified no, measured again here
  std::vector<double> no_s;       ///< the answer's time (decide(), its own gate check included) on each certified no
  std::vector<std::string> open;  ///< the pairs left undecided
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
  std::vector<ts::LatticePair> pairs = bench_family(name);
  if (pairs.empty()) pairs = ts::lattice_family(name);
  const double limit = env_seconds("MRS_EMBED_LIMIT", 1.0);
  const double vf2_limit = env_seconds("MRS_VF2_LIMIT", 2.0);
  const auto node_budget = static_cast<std::uint64_t>(env_seconds("MRS_EMBED_NODES", 0.0));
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
      dump_pair(p);
      mrs::embedding::EmbedParams params;
      if (node_budget > 0) {
        params.topological_node_limit = node_budget;
        params.node_limit = node_budget;
      } else {
        params.deadline = mrs::Deadline::after(limit);
      }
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
          row.no_s.push_back(r.stats.seconds);
        }
      }
      if (r.answer == Answer::undecided) {
        ++row.undecided;
        row.open.push_back(p.name);
      }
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
  state.counters["certified_share"] = row.no > 0 ? static_cast<double>(row.certified) / row.no : 1.0;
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
  for (const std::string& name : family_names()) {
    benchmark::RegisterBenchmark(("embed_lattice/" + name).c_str(), [name](benchmark::State& s) { Family(s, name); })
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  return 0;
}

const int kRegistered = register_families();

double total(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

void print_table() {
  std::fprintf(
      stderr,
      "\n| family | pairs | yes | no | certified noes (share) | check median s | check / answer time | undecided | "
      "median s | max s | by stage (count × median s) | vf2 yes/no/timeout | vf2 median s | vf2 / ours |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows()) {
    std::string stages;
    for (const auto& [stage, times] : r.by_stage) {
      char part[96];
      std::snprintf(part, sizeof part, "%s%s %zu × %.4f", stages.empty() ? "" : ", ", stage.c_str(), times.size(),
                    median(times));
      stages += part;
    }
    const double share = r.no > 0 ? 100.0 * r.certified / r.no : 100.0;
    const double check_ratio = total(r.no_s) > 0 ? total(r.check_s) / total(r.no_s) : 0.0;
    std::fprintf(
        stderr,
        "| %s | %zu | %d | %d | %d (%.0f %%) | %.4f | %.2f | %d | %.4f | %.4f | %s | %d/%d/%d | %.4f | %.1f |%s\n",
        r.family.c_str(), r.pairs, r.yes, r.no, r.certified, share, median(r.check_s), check_ratio, r.undecided,
        r.median_s, r.max_s, stages.c_str(), r.vf2_yes, r.vf2_no, r.vf2_timeout, r.vf2_median_s,
        r.median_s > 0 ? r.vf2_median_s / r.median_s : 0.0, r.wrong > 0 ? " WRONG ANSWERS" : "");
  }
  for (const Row& r : rows()) {
    for (const std::string& name : r.open) std::fprintf(stderr, "undecided: %s: %s\n", r.family.c_str(), name.c_str());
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
