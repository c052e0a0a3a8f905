// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// embedding/src/algorithm_runs.hpp (private to embedding/): what decide() hands an algorithm, and the dispatch from
// Algorithm to its runner, both derived from the rows of MRS_EMBEDDING_ALGORITHMS (embed.hpp). The runners of the
// existing stages are adapters in algorithm_runs.cpp (auto's in pipeline.cpp); a new algorithm's runner lives in
// its own file.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "mrs/embedding/embed.hpp"
#include "stage.hpp"

namespace mrs::embedding::detail {

/// The limits of one stage: `deadline` (decide()'s or a share of it), the stage's node limit, the seed and the tree
/// algorithms' memory limit.
inline StageLimits limits_of(const EmbedParams& p, const mrs::Deadline& deadline, std::uint64_t node_limit) {
  return StageLimits{deadline, node_limit, p.seed, p.table_memory_limit_bytes};
}

/// One run of one algorithm on a non-empty sub that passed the necessary conditions.
struct AlgorithmRun {
  const graph::Design& sub;
  const graph::Design& super;
  const EmbedParams& params;
  bool sub_tree = false;
  bool super_tree = false;

  /// params.deadline and params.node_limit, the limits of an algorithm run alone.
  [[nodiscard]] StageLimits limits() const { return limits_of(params, params.deadline, params.node_limit); }
};

// One runner per row of MRS_EMBEDDING_ALGORITHMS, e.g. StageOutcome run_set(const AlgorithmRun&).
#define MRS_EMBEDDING_ALGORITHM_RUNNER(value, name, help, runner, trees_only) \
  StageOutcome runner(const AlgorithmRun& run);
MRS_EMBEDDING_ALGORITHMS(MRS_EMBEDDING_ALGORITHM_RUNNER)
#undef MRS_EMBEDDING_ALGORITHM_RUNNER

using AlgorithmFn = StageOutcome (*)(const AlgorithmRun&);

// The runners in the order of the rows, hence of the enum: kAlgorithmRunners[algorithm] runs `algorithm`.
inline constexpr std::array kAlgorithmRunners = {
#define MRS_EMBEDDING_ALGORITHM_DISPATCH(value, name, help, runner, trees_only) AlgorithmFn{&runner},
    MRS_EMBEDDING_ALGORITHMS(MRS_EMBEDDING_ALGORITHM_DISPATCH)
#undef MRS_EMBEDDING_ALGORITHM_DISPATCH
};
static_assert(kAlgorithmRunners.size() == kAlgorithms.size(), "one runner per algorithm row");

// Whether each algorithm needs two trees, in the order of the rows.
inline constexpr std::array kTreesOnly = {
#define MRS_EMBEDDING_ALGORITHM_TREES(value, name, help, runner, trees_only) bool{trees_only},
    MRS_EMBEDDING_ALGORITHMS(MRS_EMBEDDING_ALGORITHM_TREES)
#undef MRS_EMBEDDING_ALGORITHM_TREES
};

/// Runs params.algorithm through its row's runner.
inline StageOutcome run_algorithm(const AlgorithmRun& run) {
  return kAlgorithmRunners[static_cast<std::size_t>(run.params.algorithm)](run);
}

/// Whether `algorithm` needs two trees (its row's `trees_only`).
inline bool trees_only(Algorithm algorithm) { return kTreesOnly[static_cast<std::size_t>(algorithm)]; }

/// Two-pass SET (exact on two trees) with its certificate of no.
[[nodiscard]] StageOutcome exact_set(const graph::Design& sub, const graph::Design& super, const StageLimits& limits);

/// `out` with `note` before its own note ("note; out.note").
[[nodiscard]] StageOutcome with_note(StageOutcome&& out, const std::string& note);

/// The monomorphism stage in embedding's terms: yes with a witness, or undecided ("no monomorphism" is not a no
/// for embedding, except when both designs have as many modules).
[[nodiscard]] StageOutcome monomorphism_stage(const graph::Design& sub, const graph::Design& super,
                                              const StageLimits& limits);

/// SET on up to params.spanning_trees random spanning trees of a connected, cyclic S2. Only a yes is kept;
/// otherwise the outcome is undecided (a no on a spanning tree says nothing about S2). Work is summed over the trees.
[[nodiscard]] StageOutcome spanning_stage(const AlgorithmRun& run, const mrs::Deadline& deadline);

}  // namespace mrs::embedding::detail
