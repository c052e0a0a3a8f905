// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/necessary.hpp  (private to embedding/)
// The cheap necessary conditions of decide() (sizes, degree counts, cycle rank, components, a compatible matching,
// leaves of trees): each is implied by Def. 3, so a failure is a complete no with its certificate.
#pragma once

#include <optional>
#include <string>

#include "mrs/graph/design.hpp"
#include "mrs/proofs/no_certificate.hpp"
#include "stage.hpp"

namespace mrs::embedding::detail {

/// A failed necessary condition: why, in words, and its certificate (none only if the Hall set could not be
/// extracted, which would be a bug the checker would then report).
struct Refutation {
  std::string why;
  std::optional<proofs::NoCertificate> certificate;
};

/// The first failed necessary condition, or nothing (necessary.cpp lists them and why each is implied by Def. 3).
/// `both_trees` adds the leaf count of trees. Polynomial: a maximum flow on the classes of (functions, degree).
[[nodiscard]] std::optional<Refutation> failed_necessary_condition(const graph::Design& sub, const graph::Design& super,
                                                                   bool both_trees);

/// A complete no from a necessary condition that failed for `refutation.why`, with its certificate; without
/// one, `uncertified` says why. Stage::necessary.
[[nodiscard]] StageOutcome necessary_no(Refutation refutation, std::string uncertified = "");

}  // namespace mrs::embedding::detail
