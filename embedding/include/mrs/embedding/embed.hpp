#pragma once
/// \file
/// Deciding whether one design embeds in another (thesis chapter 5, SPEC §2): S1 is a labelled topological
/// minor of S2. Every yes carries a witness that proofs::check_embedding has accepted before it is returned.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "mrs/graph/design.hpp"
#include "mrs/proofs/embedding_witness.hpp"

namespace mrs::embedding {

/// The three answers of every decision.
enum class Answer { yes, no, undecided };

/// Which method decides.
enum class Algorithm {
  automatic,    ///< trees: SET; sub a tree: SET on spanning trees of super, then exact; otherwise exact
  set,          ///< exact two-pass SET (trees only)
  set_naive,    ///< the thesis' baseline: bottom-up pass per rooting of super, random order (trees only)
  fset,         ///< the thesis' FSET: a Ts% training sample of roots first, then the rest (trees only)
  fset_ranked,  ///< FSET with roots ranked by necessary conditions (trees only)
  exact,        ///< complete search for general graphs under limits
  spanning,     ///< the thesis' method: SET on spanning trees of super; sound only for yes with a tree sub
};

/// Parameters; every field has a default.
struct EmbedParams {
  Algorithm algorithm = Algorithm::automatic;
  double ts_percent = 10.0;            ///< FSET training sample size Ts, percent of |M2|
  std::uint64_t seed = 1;              ///< random root order, samples, spanning trees
  std::optional<double> time_limit_seconds;  ///< none: no time limit
  std::uint64_t node_limit = 50'000'000;     ///< search nodes of the exact search before `undecided`
  std::size_t spanning_trees = 8;      ///< random spanning trees tried by `spanning` and `automatic`
  /// Cheap necessary conditions (sizes, degree counts, leaf counts of trees, a cycle into a forest) may answer
  /// no before any algorithm runs. Turn off to measure an algorithm's own work on such pairs.
  bool necessary_conditions = true;
};

/// Work counters (SPEC §2 cost model): a message is one table value sent along one directed link of S2;
/// energy = 0.2 per message + 0.8 per module of S1 when it embeds.
struct EmbedStats {
  std::uint64_t iterations = 0;  ///< rootings of S2 tried (SET: 1)
  std::uint64_t messages = 0;
  double energy = 0.0;
  double seconds = 0.0;
  std::uint64_t nodes = 0;       ///< search nodes (exact search)
};

struct EmbedResult {
  Answer answer = Answer::undecided;
  Algorithm algorithm = Algorithm::automatic;      ///< the method that gave the answer
  std::optional<proofs::EmbeddingWitness> witness; ///< present exactly when answer == yes, already checked
  EmbedStats stats;
  std::string note;                                ///< why undecided, or which route `automatic` took
};

/// Decides whether `sub` embeds in `super`. Preconditions: none on shapes; a tree-only algorithm on a non-tree
/// throws mrs::InputError (source "embed"). Never returns an unchecked yes.
[[nodiscard]] EmbedResult decide(const graph::Design& sub, const graph::Design& super, const EmbedParams& params = {});

/// Names for the command line and JSON: "auto", "set", "set-naive", "fset", "fset-ranked", "exact", "spanning".
[[nodiscard]] std::string to_string(Algorithm algorithm);
[[nodiscard]] std::optional<Algorithm> algorithm_from_string(const std::string& name);
[[nodiscard]] std::string to_string(Answer answer);

}  // namespace mrs::embedding
