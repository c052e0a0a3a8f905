// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/decision/decisions.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "mrs/core/assert.hpp"

namespace mrs::decision {
namespace {

// exp(−d²) for the score distances d = 0..3 that Eq. 3.4 can meet.
const std::array<double, 4> kCloseness{1.0, std::exp(-1.0), std::exp(-4.0), std::exp(-9.0)};

template <class StoredVectors>
void count_weighted(const StoredVectors& stored, std::size_t count, const ScoreTable& table,
                    std::span<ScoreCounts> counts) {
  MRS_ASSERT(counts.size() == table.detectors(), "one count row per detector");
  for (std::size_t i = 0; i < count; ++i) {
    const auto [vector, weight] = stored(i);
    for (std::size_t k = 0; k < counts.size(); ++k)
      counts[k][static_cast<std::size_t>(table.score(k, vector[k]).magnitude())] += weight;
  }
}

}  // namespace

std::optional<std::string> check_events(std::span<const Event> events, std::size_t detectors) {
  if (events.empty()) return "expected at least one event";
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (events[i].scores.size() != detectors)
      return fmt::format("event {} ({}) has {} scores, expected {} (one per detector)", i, events[i].morphology,
                         events[i].scores.size(), detectors);
    for (auto s : events[i].scores)
      if (s > 3) return fmt::format("event {} ({}) has a score {} outside 0..3", i, events[i].morphology, s);
  }
  return std::nullopt;
}

EventDecision decide_event(std::span<const Score> scores, std::span<const Event> events) {
  MRS_ASSERT(!events.empty(), "Algorithm 2 needs at least one event");
  EventDecision best{0, UINT32_MAX};
  for (std::size_t i = 0; i < events.size(); ++i) {
    MRS_ASSERT(events[i].scores.size() == scores.size(), "an event has one score per detector");
    std::uint32_t d2 = 0;
    for (std::size_t k = 0; k < scores.size(); ++k) {
      const int d = scores[k].magnitude() - int{events[i].scores[k]};
      d2 += static_cast<std::uint32_t>(d * d);
    }
    if (d2 < best.squared_distance) best = {i, d2};  // strict: ties keep the lower index
  }
  return best;
}

void count_scores(const Reducer& reducer, const ScoreTable& table, std::span<ScoreCounts> counts) {
  MRS_ASSERT(reducer.detectors() == table.detectors(), "reducer and table must have the same detectors");
  count_weighted(
      [&](std::size_t i) {
        return std::pair{reducer.vector(i), reducer.weight(i)};
      },
      reducer.stored(), table, counts);
}

void count_scores(const Reduction& reduction, const ScoreTable& table, std::span<ScoreCounts> counts) {
  MRS_ASSERT(reduction.detectors == table.detectors(), "reduction and table must have the same detectors");
  count_weighted(
      [&](std::size_t i) {
        return std::pair{reduction.vector(i), reduction.weights[i]};
      },
      reduction.stored(), table, counts);
}

std::vector<Memberships> memberships(std::span<const ScoreCounts> counts) {
  std::vector<Memberships> out;
  out.reserve(counts.size());
  for (const auto& c : counts) {
    const std::uint64_t total = c[0] + c[1] + c[2] + c[3];
    MRS_ASSERT(total > 0, "memberships need at least one reading");
    Memberships m{};
    for (std::size_t j = 0; j < 4; ++j) m[j] = static_cast<double>(c[j]) / static_cast<double>(total);
    out.push_back(m);
  }
  return out;
}

double strength(std::span<const Memberships> memberships, const Event& event) {
  MRS_ASSERT(!memberships.empty() && event.scores.size() == memberships.size(), "one membership row per detector");
  double weakest = INFINITY;
  for (std::size_t k = 0; k < memberships.size(); ++k) {
    double best = 0;
    for (std::size_t j = 0; j < 4; ++j) {
      const auto distance = static_cast<std::size_t>(std::abs(static_cast<int>(j) - int{event.scores[k]}));
      best = std::max(best, memberships[k][j] * kCloseness[distance]);
    }
    weakest = std::min(weakest, best);
  }
  return weakest;
}

PeriodicDecision decide_periodic(std::span<const Memberships> memberships, std::span<const Event> events) {
  MRS_ASSERT(!events.empty(), "Algorithm 3 needs at least one event");
  PeriodicDecision out;
  out.strengths.reserve(events.size());
  for (const auto& e : events) out.strengths.push_back(strength(memberships, e));
  for (std::size_t i = 1; i < events.size(); ++i)
    if (out.strengths[i] > out.strengths[out.event]) out.event = i;  // strict: ties keep the lower index
  return out;
}

}  // namespace mrs::decision
