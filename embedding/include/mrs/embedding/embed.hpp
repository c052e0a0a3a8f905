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

/// Which method decides; kAlgorithms names and describes each one.
enum class Algorithm {
  automatic,
  set,
  set_naive,
  fset,
  fset_uniform,
  fset_ranked,
  exact,
  spanning,
  placement,
  monomorphism,
  stretch,
  topological,
};

/// Every algorithm with its name (`mrs embed --algorithm`, JSON, campaign files) and what it does. To add an
/// algorithm, add its enumerator and a row here; to_string, algorithm_from_string, the command line's choices and
/// help and the campaign's parameter checks follow.
inline constexpr auto kAlgorithms = std::to_array<NameRow<Algorithm>>({
    {Algorithm::automatic, "auto",
     "trees: SET; otherwise necessary conditions, placement (lattice designs), spanning trees (a tree sub), "
     "monomorphism, stretched placement, the topological search, then exact, sharing one deadline"},
    {Algorithm::set, "set", "exact two-pass SET (trees only)"},
    {Algorithm::set_naive, "set-naive",
     "the thesis' baseline: a bottom-up pass per rooting of the super-design, random order (trees only)"},
    {Algorithm::fset, "fset",
     "the thesis' FSET, Algorithm 6: training trees pick root candidates, then rootings (trees only)"},
    {Algorithm::fset_uniform, "fset-uniform",
     "the earlier reading of FSET: a uniform Ts% sample of super roots first, then the rest (trees only)"},
    {Algorithm::fset_ranked, "fset-ranked", "FSET with roots ranked by necessary conditions (trees only)"},
    {Algorithm::exact, "exact", "complete search for general graphs under limits"},
    {Algorithm::spanning, "spanning",
     "the thesis' method: SET on spanning trees of the super-design; sound only for a yes with a tree sub"},
    {Algorithm::placement, "placement",
     "lattice designs: one of the 24 rotations and a translation; yes or undecided, never no"},
    {Algorithm::monomorphism, "monomorphism",
     "labelled subgraph monomorphism (paths of length 1); yes or undecided, never no"},
    {Algorithm::stretch, "stretch",
     "lattice designs: a placement with each axis stretched, links as straight segments; yes or undecided"},
    {Algorithm::topological, "topological",
     "the topological search of auto alone (links as paths, restarts); yes or undecided"},
});

/// The stage of a decision that gave the answer (for an undecided answer: the last stage that ran); kStages
/// names and describes each one.
enum class Stage {
  empty,
  necessary,
  set,
  set_rootings,
  spanning,
  placement,
  monomorphism,
  stretch,
  topological,
  exact
};

/// Every stage with its name (JSON, text output) and what it is. To add a stage, add its enumerator and a row.
inline constexpr auto kStages = std::to_array<NameRow<Stage>>({
    {Stage::empty, "empty", "the sub-design is empty"},
    {Stage::necessary, "necessary", "a necessary condition failed: a complete no"},
    {Stage::set, "set", "two-pass SET on two trees"},
    {Stage::set_rootings, "set-rootings", "naive SET or an FSET variant"},
    {Stage::spanning, "spanning", "SET on a spanning tree of the super-design"},
    {Stage::placement, "placement", "a rigid lattice placement"},
    {Stage::monomorphism, "monomorphism", "a labelled subgraph monomorphism"},
    {Stage::stretch, "stretch", "a stretched lattice placement (links as straight segments)"},
    {Stage::topological, "topological",
     "the topological search: every module placed, links direct where possible, else detours"},
    {Stage::exact, "exact", "the complete topological search"},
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
