// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/exit_condition.hpp  (private to embedding/)
// A necessary condition of embedding with forced images and exit matchings (see exit_condition.cpp for the
// proof). It only ever proves no.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "mrs/core/deadline.hpp"
#include "mrs/graph/design.hpp"
#include "mrs/proofs/no_certificate.hpp"

namespace mrs::embedding::detail {

/// Largest |M1|·|M2| the condition is evaluated for (its cost is about |M2|·|M1|·d·|M2|·d per pass: 0.2 s on
/// chair 100 into table 300, which it refutes; the catalogue's 100-into-300 pairs are 30 000).
inline constexpr std::size_t kExitConditionMaxPairs = 40'000;

/// Why no embedding exists, with the log of the argument (proofs::ExitCertificate) that
/// proofs::check_no_embedding replays; `why` empty when the condition holds (or the pair is too large to check).
struct ExitRefutation {
  std::string why;
  std::optional<proofs::NoCertificate> certificate;
};

/// O(passes · |M2| · (|M2| + |L2| + |M1|·d²·|M2|)). Past `deadline` (polled per super module) it gives up: `why`
/// empty, as when the condition holds.
[[nodiscard]] ExitRefutation failed_exit_condition(const graph::Design& sub, const graph::Design& super,
                                                   const mrs::Deadline& deadline = {});

}  // namespace mrs::embedding::detail
