// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/stage.hpp  (private to embedding/)
// The one contract of every stage of decide() (docs/design/embedding.md): the tree algorithms, placement, monomorphism,
// stretched placement, the topological search and the complete search each take StageLimits and return a StageOutcome,
// and decide() chains them without translating one stage's record into another's.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "mrs/core/deadline.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/proofs/no_certificate.hpp"

namespace mrs::embedding::detail {

/// What a stage may spend. Each field has a default that sets no limit; a stage reads the fields it has a use for
/// (its header says which) and ignores the others.
struct StageLimits {
  mrs::Deadline deadline;                        ///< undecided once expired; default: never
  std::uint64_t node_limit = UINT64_MAX;         ///< the stage's unit of work (its header names it) before undecided
  std::uint64_t seed = 1;                        ///< the stage's random choices (orders, samples, restarts)
  std::uint64_t table_bytes_limit = UINT64_MAX;  ///< tree algorithms: undecided, before allocating, above it

  /// True once the deadline has passed. Stages poll it in their set-up loops (domains, compatibility tables,
  /// root matchings) as well as per search node, so that no quadratic preparation runs past the limit.
  [[nodiscard]] bool past_deadline() const { return deadline.expired(); }
};

/// What a stage found, in decide()'s terms. `answer` is the stage's answer to its own question (each header says
/// when a no is a no for embedding); `witness` is present exactly when answer == yes and is not yet checked by
/// proofs/. `stats` holds the stage's work (iterations, messages, nodes, placement_trials, fset); energy and
/// seconds are decide()'s to fill.
struct StageOutcome {
  Answer answer = Answer::undecided;
  std::optional<proofs::EmbeddingWitness> witness;
  EmbedStats stats;
  std::string note;            ///< why undecided or no, or how the yes was found
  Stage stage = Stage::empty;  ///< the stage that answered (for undecided: the one that ran last)
  bool exact = true;           ///< false only for fset's no after the candidates alone (the thesis' trade-off)
  /// A no's refutation for proofs::check_no_embedding (docs/design/embedding.md, "Certificates of no"), not yet
  /// checked; when a no has none, `uncertified` says why.
  std::optional<proofs::NoCertificate> certificate;
  std::string uncertified;
};

/// The Luby sequence 1 1 2 1 1 2 4 1 1 2 ... (i >= 1): the restart budgets of the monomorphism and topological
/// searches, a multiple of luby(run) failures per run (Luby, Sinclair, Zuckerman 1993: within a log factor of the
/// best fixed restart strategy).
inline std::uint64_t luby(std::uint64_t i) {
  for (std::uint64_t k = 1;; ++k) {
    const std::uint64_t full = (std::uint64_t{1} << k) - 1;
    if (i == full) return std::uint64_t{1} << (k - 1);
    if (i < full) return luby(i - ((std::uint64_t{1} << (k - 1)) - 1));
  }
}

/// Adds the work counters of `from` (iterations, messages, nodes, placement trials) to `into`.
inline void add_work(EmbedStats& into, const EmbedStats& from) {
  into.iterations += from.iterations;
  into.messages += from.messages;
  into.nodes += from.nodes;
  into.placement_trials += from.placement_trials;
}

}  // namespace mrs::embedding::detail
