// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/exact_search.hpp  (private to embedding/)
#pragma once
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include "mrs/embedding/embed.hpp"
namespace mrs::embedding::detail {
struct ExactLimits { std::optional<std::chrono::steady_clock::time_point> deadline; std::uint64_t node_limit = 50'000'000; };
struct ExactOutcome { Answer answer = Answer::undecided; std::optional<proofs::EmbeddingWitness> witness; std::uint64_t nodes = 0; std::string note; };
/// Complete search: yes with a witness, no (proved), or undecided when a limit is hit — never a guess.
ExactOutcome exact_search(const graph::Design& sub, const graph::Design& super, const ExactLimits& limits);
}
