// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Plan shortening (planning/README.md, "Shortening"): a post-pass over a valid plan that cuts a module's detours
// (loops, a move undone later, a walk longer than needed) while every other move stays legal. Private to planning/.

#include <cstddef>
#include <string>
#include <vector>

#include "mrs/graph/configuration.hpp"
#include "mrs/planning/plan.hpp"
#include "search.hpp"

namespace mrs::planning::detail {

// What shorten_moves() did.
struct ShortenStats {
  std::size_t before = 0;     // moves in
  std::size_t after = 0;      // moves out (<= before)
  std::size_t cuts = 0;       // detours replaced: loops dropped and walks shortened
  std::size_t loops = 0;      // of which the module came back to a cell and its moves in between were dropped
  std::size_t caught_up = 0;  // of which the module waited and then walked to where the input has it (shorten.cpp)
  std::size_t passes = 0;     // sweeps over the plan
  std::size_t replayed = 0;   // moves replayed to validate candidates (bounded by kReplayFactor · moves per pass)
  std::size_t searched = 0;   // cells reached by walk searches (bounded by max(kSearchFloor, kSearchFactor · moves))
  bool stopped = false;       // stop() said to give up (what was cut until then is kept)
};

// Given moves that are valid from `start` (every move legal under the sliding-cube model, the structure
// connected at every step), returns moves that are never more, also valid from `start`, and leave every module
// on the cell the input leaves it on (so a plan's assignment and final configuration are unchanged). Work is
// O(passes · moves) replayed moves and searched cells (constant factors and caps in shorten.cpp), whatever the
// deadline; stop() is polled every few moves. Precondition: the moves are valid from `start` (MRS_ASSERT on the
// replay).
std::vector<Move> shorten_moves(const graph::Configuration& start, const std::vector<Move>& moves, const StopFn& stop,
                                ShortenStats* stats = nullptr);

// On a solved PlanResult: its moves shortened, the plan re-checked by proofs::check_plan (labelled) and kept only
// when the checker accepts it and it is shorter; recorded in `log` (may be null) as the attempt "shorten" and in
// the note. Anything else is returned unchanged. Runs only on plans above kShortenAbove times their bound; the
// pass and the re-check poll `deadline` (stopped: the input kept).
inline constexpr double kShortenAbove = 1.7;
void shorten_result(const graph::Configuration& start, const graph::Configuration& goal, PlanResult& result,
                    const mrs::Deadline& deadline, std::vector<PlanAttempt>* log);

}  // namespace mrs::planning::detail
