// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Deciding whether one design embeds in another (thesis chapter 5, docs/design/embedding.md): S1 is a labelled
/// topological minor of S2. Every yes carries a witness that proofs::check_embedding has accepted before it is
/// returned.

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "mrs/core/deadline.hpp"
#include "mrs/core/name_table.hpp"
#include "mrs/graph/design.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/proofs/no_certificate.hpp"

namespace mrs::embedding {

/// The three answers of every decision.
enum class Answer { yes, no, undecided };

/// Every algorithm, one row each: X(value, "name", "help", runner, trees_only). The Algorithm enum and kAlgorithms
/// (to_string, algorithm_from_string, `mrs embed --algorithm`'s choices and help, the campaign's parameter checks)
/// are derived from these rows, and so is decide()'s dispatch: `runner` names the function in embedding/src that
/// runs the algorithm (declared and dispatched by embedding/src/algorithm_runs.hpp, defined in its own file or in
/// algorithm_runs.cpp for the adapters of existing stages); `trees_only` makes decide() refuse a pair that is not
/// two trees. To add an algorithm, add its row here and define its runner (docs/architecture.md, "How to add an
/// embedding stage"); nothing else changes. Rows are in the order of the enum; the first is the default.
#define MRS_EMBEDDING_ALGORITHMS(X)                                                                                   \
  X(automatic, "auto",                                                                                                \
    "trees: SET; otherwise necessary conditions, placement (lattice designs), spanning trees (a tree sub), "          \
    "monomorphism, stretched placement, the topological search, then exact, sharing one deadline",                    \
    run_automatic, false)                                                                                             \
  X(set, "set", "exact two-pass SET (trees only)", run_set, true)                                                     \
  X(set_naive, "set-naive",                                                                                           \
    "the thesis' baseline: a bottom-up pass per rooting of the super-design, random order (trees only)",              \
    run_set_naive, true)                                                                                              \
  X(fset, "fset", "the thesis' FSET, Algorithm 6: training trees pick root candidates, then rootings (trees only)",   \
    run_fset, true)                                                                                                   \
  X(fset_uniform, "fset-uniform",                                                                                     \
    "the earlier reading of FSET: a uniform Ts% sample of super roots first, then the rest (trees only)",             \
    run_fset_uniform, true)                                                                                           \
  X(fset_ranked, "fset-ranked", "FSET with roots ranked by necessary conditions (trees only)", run_fset_ranked, true) \
  X(exact, "exact", "complete search for general graphs under limits", run_exact, false)                              \
  X(spanning, "spanning",                                                                                             \
    "the thesis' method: SET on spanning trees of the super-design; sound only for a yes with a tree sub",            \
    run_spanning_algorithm, false)                                                                                    \
  X(placement, "placement", "lattice designs: one of the 24 rotations and a translation; yes or undecided, never no", \
    run_placement, false)                                                                                             \
  X(monomorphism, "monomorphism", "labelled subgraph monomorphism (paths of length 1); yes or undecided, never no",   \
    run_monomorphism_algorithm, false)                                                                                \
  X(stretch, "stretch",                                                                                               \
    "lattice designs: a placement with each axis stretched, links as straight segments; yes or undecided",            \
    run_stretch, false)                                                                                               \
  X(topological, "topological", "the topological search of auto alone (links as paths, restarts); yes or undecided",  \
    run_topological, false)                                                                                           \
  /* a new algorithm: one row above this comment, */                                                                  \
  /* X(value, "name", "help", its runner, whether it needs two trees) */

/// Which method decides (one enumerator per row of MRS_EMBEDDING_ALGORITHMS, whose help says what each does).
enum class Algorithm {
#define MRS_EMBEDDING_ALGORITHM_VALUE(value, name, help, runner, trees_only) value,
  MRS_EMBEDDING_ALGORITHMS(MRS_EMBEDDING_ALGORITHM_VALUE)
#undef MRS_EMBEDDING_ALGORITHM_VALUE
};

/// The one table of algorithms (`mrs embed --algorithm`, JSON, campaign files), derived from
/// MRS_EMBEDDING_ALGORITHMS.
inline constexpr auto kAlgorithms = std::to_array<NameRow<Algorithm>>({
#define MRS_EMBEDDING_ALGORITHM_ROW(value, name, help, runner, trees_only) {Algorithm::value, name, help},
    MRS_EMBEDDING_ALGORITHMS(MRS_EMBEDDING_ALGORITHM_ROW)
#undef MRS_EMBEDDING_ALGORITHM_ROW
});

/// Every stage, one row each: X(value, "name", "help", algorithm). A stage is what a result names as the one that
/// answered (for an undecided answer: the last one that ran); `algorithm` is the Algorithm that `auto` reports when
/// this stage answered (`automatic` for a stage that is not an algorithm of its own). The Stage enum, kStages
/// (to_string, stage_from_string) and that mapping are derived from these rows. To add a stage, add its row here
/// and write it in its own file (docs/architecture.md, "How to add an embedding stage"); where `auto` runs it is
/// one row of embedding/src/pipeline.cpp's list, and running it alone is one row of MRS_EMBEDDING_ALGORITHMS.
#define MRS_EMBEDDING_STAGES(X)                                                                          \
  X(empty, "empty", "the sub-design is empty", automatic)                                                \
  X(necessary, "necessary", "a necessary condition failed: a complete no", automatic)                    \
  X(set, "set", "two-pass SET on two trees", set)                                                        \
  X(set_rootings, "set-rootings", "naive SET or an FSET variant", automatic)                             \
  X(spanning, "spanning", "SET on a spanning tree of the super-design", spanning)                        \
  X(placement, "placement", "a rigid lattice placement", placement)                                      \
  X(monomorphism, "monomorphism", "a labelled subgraph monomorphism", monomorphism)                      \
  X(stretch, "stretch", "a stretched lattice placement (links as straight segments)", stretch)           \
  X(topological, "topological",                                                                          \
    "the topological search: every module placed, links direct where possible, else detours", automatic) \
  X(exact, "exact", "the complete topological search", exact)                                            \
  X(sat, "sat", "the embedding CNF solved by CaDiCaL (yes: a model; no: a DRAT proof)", automatic)       \
  /* a new stage: one row above this line */

/// The stage of a decision that gave the answer (one enumerator per row of MRS_EMBEDDING_STAGES).
enum class Stage {
#define MRS_EMBEDDING_STAGE_VALUE(value, name, help, algorithm) value,
  MRS_EMBEDDING_STAGES(MRS_EMBEDDING_STAGE_VALUE)
#undef MRS_EMBEDDING_STAGE_VALUE
};

/// The one table of stages (JSON, text output), derived from MRS_EMBEDDING_STAGES.
inline constexpr auto kStages = std::to_array<NameRow<Stage>>({
#define MRS_EMBEDDING_STAGE_ROW(value, name, help, algorithm) {Stage::value, name, help},
    MRS_EMBEDDING_STAGES(MRS_EMBEDDING_STAGE_ROW)
#undef MRS_EMBEDDING_STAGE_ROW
});

/// Parameters; every field has a default.
struct EmbedParams {
  Algorithm algorithm = Algorithm::automatic;
  double ts_percent = 10.0;  ///< FSET's Ts: percent of |M1| sampled (fset), of |M2| (fset-uniform)
  /// fset only: stop after stage 1's candidates (the thesis' speed/error trade-off, §5.3.3); a no is then not
  /// exact and EmbedResult::exact says so.
  bool fset_stop_after_candidates = false;
  std::uint64_t seed = 1;                 ///< random root order, samples, spanning trees
  mrs::Deadline deadline;                 ///< when to give up: undecided then (mrs/core/deadline.hpp; default never)
  std::uint64_t node_limit = 50'000'000;  ///< search nodes of the exact search before `undecided`
  std::size_t spanning_trees = 8;         ///< random spanning trees tried by `spanning` and `automatic`
  /// Search nodes the monomorphism stage may use inside `automatic` before the topological search takes over
  /// (it also gets at most half of the remaining time when there is a time limit).
  std::uint64_t monomorphism_node_limit = 2'000'000;
  /// Coordinate values the stretched-placement stage may try inside `automatic` (at most half of the time left).
  std::uint64_t stretch_node_limit = 500'000;
  /// Bytes the tree algorithms' tables R and D may take (|M1|·(5|M2| - 4) bits): above it they answer undecided
  /// before allocating anything. 1 GiB holds 10^4 sub modules against 1.7·10^5 super modules.
  std::uint64_t table_memory_limit_bytes = std::uint64_t{1} << 30;
  /// Placements the topological search may try inside `automatic` (over all its restarts; with a time limit it
  /// also gets at most nine tenths of the time left) before the complete search takes over.
  std::uint64_t topological_node_limit = 2'000'000;
  /// Cheap necessary conditions (sizes, degree counts, leaf counts of trees, a cycle into a forest) may answer
  /// no before any algorithm runs. Turn off to measure an algorithm's own work on such pairs.
  bool necessary_conditions = true;
};

/// The two stages of FSET (Algorithm 6), reported separately (docs/design/embedding.md).
struct FsetStageStats {
  std::size_t sample = 0;                ///< N_s modules sampled from each tree
  std::size_t training_sub_modules = 0;  ///< modules of the training trees S1' and S2'
  std::size_t training_super_modules = 0;
  std::uint64_t training_messages = 0;  ///< stage 1: the two-pass table on the training trees (one iteration)
  double training_seconds = 0.0;
  std::size_t candidates = 0;  ///< candidate roots r2 from stage 1
  bool first_candidate_succeeded = false;
  std::uint64_t formation_iterations = 0;  ///< stage 2: rootings of the full S2 tried
  std::uint64_t formation_messages = 0;
  double formation_seconds = 0.0;
};

/// Work counters (docs/design/embedding.md cost model): a message is one table value sent along one directed link of
/// S2; energy = 0.2 per message + 0.8 per module of S1 when it embeds.
struct EmbedStats {
  std::uint64_t iterations = 0;  ///< rootings of S2 tried (SET: 1)
  std::uint64_t messages = 0;
  double energy = 0.0;
  double seconds = 0.0;
  std::uint64_t nodes = 0;             ///< search nodes (exact search and monomorphism stage, summed)
  std::uint64_t placement_trials = 0;  ///< (rotation, anchor target) pairs the placement stage tried
  std::optional<FsetStageStats> fset;  ///< fset only: stage 1 and stage 2 separately
};

struct EmbedResult {
  Answer answer = Answer::undecided;
  Algorithm algorithm = Algorithm::automatic;       ///< the method that gave the answer
  Stage stage = Stage::empty;                       ///< the stage that gave the answer (or ran last)
  std::optional<proofs::EmbeddingWitness> witness;  ///< present exactly when answer == yes, already checked
  EmbedStats stats;
  std::string note;   ///< why undecided, or which route `automatic` took
  bool exact = true;  ///< false only for a no of fset with fset_stop_after_candidates (the thesis' trade-off)
  /// For a no: its refutation, already accepted by proofs::check_no_embedding on the original designs
  /// (docs/design/embedding.md, "Certificates of no"). Absent when the stage that said no cannot yet give one;
  /// `certificate_missing` then says which argument it was and why there is no certificate.
  std::optional<proofs::NoCertificate> certificate;
  std::string certificate_missing;
};

/// Decides whether `sub` embeds in `super`. Preconditions: none on shapes; a tree-only algorithm on a non-tree
/// throws mrs::InputError (source "embed"). Never returns an unchecked yes.
[[nodiscard]] EmbedResult decide(const graph::Design& sub, const graph::Design& super, const EmbedParams& params = {});

/// An algorithm's name in kAlgorithms, and back (nullopt for a name without a row).
[[nodiscard]] std::string to_string(Algorithm algorithm);
[[nodiscard]] std::optional<Algorithm> algorithm_from_string(const std::string& name);
/// "yes", "no", "undecided".
[[nodiscard]] std::string to_string(Answer answer);
/// A stage's name in kStages, and back (nullopt for a name without a row).
[[nodiscard]] std::string to_string(Stage stage);
[[nodiscard]] std::optional<Stage> stage_from_string(const std::string& name);

}  // namespace mrs::embedding
