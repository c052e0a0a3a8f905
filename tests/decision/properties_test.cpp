// SPDX-License-Identifier: BSD-3-Clause
// Properties of docs/design/decision.md, docs/design/invariants.md over random inputs: weight-sum conservation and the
// ε bound of Algorithm 1, memberships summing to 1, scores monotone in deviation, decisions unchanged by permuting
// detectors, streaming equal to batch.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "mrs/decision/decisions.hpp"
#include "mrs/decision/pipeline.hpp"
#include "mrs/decision/reduction.hpp"
#include "mrs/decision/score_table.hpp"
#include "spec_oracle.hpp"

namespace mrs::decision {
namespace {

// "d0", "d1", ...: appended, because GCC 12 warns on "d" + std::to_string(k) (-Wrestrict, a false positive).
std::string numbered(const char* prefix, std::size_t k) {
  std::string out = prefix;
  out += std::to_string(k);
  return out;
}

// Readings on a coarse decimal grid, so that merges and edge hits are frequent.
rc::Gen<double> reading() {
  return rc::gen::map(rc::gen::inRange(-400, 400), [](int i) { return i / 10.0; });
}

// docs/design/decision.md's comparison of a reading with an edge: on it when within a relative 1e-9.
bool reaches_up(double x, double edge) { return x >= edge || std::abs(x - edge) <= 1e-9 * std::abs(edge); }
bool reaches_down(double x, double edge) { return x <= edge || std::abs(x - edge) <= 1e-9 * std::abs(edge); }

rc::Gen<std::vector<double>> epsilons(std::size_t beta) {
  return rc::gen::container<std::vector<double>>(beta,
                                                 rc::gen::map(rc::gen::inRange(0, 40), [](int i) { return i / 10.0; }));
}

rc::Gen<BandEdges> band_edges() {
  return rc::gen::map(rc::gen::container<std::vector<int>>(6, rc::gen::inRange(1, 30)), [](std::vector<int> steps) {
    BandEdges e{};
    double x = -10;
    for (std::size_t i = 0; i < 6; ++i) e[i] = x += steps[i] / 10.0;
    return e;
  });
}

RC_GTEST_PROP(ReductionProperty, WeightsSumToTheNumberOfReadingsAndMergedReadingsStayWithinEpsilon, ()) {
  const auto beta = *rc::gen::inRange<std::size_t>(1, 5);
  const auto slots = *rc::gen::inRange<std::size_t>(1, 200);
  const auto eps = *epsilons(beta);
  const auto rows = *rc::gen::container<std::vector<double>>(beta * slots, reading());
  Reducer reducer(eps);
  std::size_t representative = 0;
  for (std::size_t t = 0; t < slots; ++t) {
    const std::span<const double> v(rows.data() + t * beta, beta);
    if (reducer.push(v)) {
      representative = reducer.stored() - 1;
      RC_ASSERT(std::equal(v.begin(), v.end(), reducer.vector(representative).begin()));
    } else {
      for (std::size_t k = 0; k < beta; ++k)
        RC_ASSERT(std::abs(v[k] - reducer.vector(representative)[k]) <= eps[k] * (1 + kRelativeTolerance));
    }
  }
  const auto w = reducer.weights();
  RC_ASSERT(std::accumulate(w.begin(), w.end(), std::uint64_t{0}) == slots);
  RC_ASSERT(std::all_of(w.begin(), w.end(), [](std::uint64_t x) { return x >= 1; }));
  // Consecutive stored vectors are never similar: each was stored because Sim said 0.
  for (std::size_t i = 1; i < reducer.stored(); ++i) RC_ASSERT(!similar(reducer.vector(i - 1), reducer.vector(i), eps));
  // The batch API agrees with the streaming one.
  const Reduction batch = reduce(rows, eps);
  RC_ASSERT(std::equal(batch.weights.begin(), batch.weights.end(), w.begin(), w.end()));
}

RC_GTEST_PROP(ScoreProperty, ScoreMagnitudeNeverFallsAsTheDeviationGrows, ()) {
  const ScoreTable t({*band_edges()});
  const double a = *reading();
  const double b = *reading();
  const double lo = std::min(a, b);
  const double hi = std::max(a, b);
  const double l1 = t.edges(0)[2];
  const double u1 = t.edges(0)[3];
  // Further above the normal interval: higher or equal score; the same below.
  if (lo >= u1) RC_ASSERT(t.score(0, hi).magnitude() >= t.score(0, lo).magnitude());
  if (hi <= l1) RC_ASSERT(t.score(0, lo).magnitude() >= t.score(0, hi).magnitude());
  // The score is 0 exactly inside the open normal interval, and its sign tells the side.
  const Score s = t.score(0, a);
  RC_ASSERT((s.value == 0) == (!reaches_down(a, l1) && !reaches_up(a, u1)));
  RC_ASSERT(s.value >= 0 || reaches_down(a, l1));
  RC_ASSERT(s.value <= 0 || reaches_up(a, u1));
}

RC_GTEST_PROP(ScoreProperty, ScoreAgreesWithCountingEdgesReached, ()) {
  const BandEdges e = *band_edges();
  const ScoreTable t({e});
  const double x = *reading();
  int above = 0;
  int below = 0;
  for (std::size_t i = 0; i < 3; ++i) below += reaches_down(x, e[i]) ? 1 : 0;
  for (std::size_t i = 3; i < 6; ++i) above += reaches_up(x, e[i]) ? 1 : 0;
  RC_ASSERT(int{t.score(0, x).value} == above - below);
}

RC_GTEST_PROP(MembershipProperty, MembershipsOfEveryDetectorSumToOne, ()) {
  const auto beta = *rc::gen::inRange<std::size_t>(1, 5);
  const auto slots = *rc::gen::inRange<std::size_t>(1, 150);
  std::vector<BandEdges> edges;
  for (std::size_t k = 0; k < beta; ++k) edges.push_back(*band_edges());
  const ScoreTable table(edges);
  const Reduction r = reduce(*rc::gen::container<std::vector<double>>(beta * slots, reading()), *epsilons(beta));
  std::vector<ScoreCounts> counts(beta);
  count_scores(r, table, counts);
  for (const auto& m : memberships(counts)) {
    RC_ASSERT(std::abs(m[0] + m[1] + m[2] + m[3] - 1.0) < 1e-12);
    RC_ASSERT(std::all_of(m.begin(), m.end(), [](double x) { return x >= 0 && x <= 1; }));
  }
  for (const auto& c : counts) RC_ASSERT(c[0] + c[1] + c[2] + c[3] == slots);
}

RC_GTEST_PROP(DecisionProperty, PermutingDetectorsConsistentlyChangesNoDecision, ()) {
  const auto beta = *rc::gen::inRange<std::size_t>(1, 5);
  const auto slots = *rc::gen::inRange<std::size_t>(1, 250);
  const auto gamma = *rc::gen::inRange<std::size_t>(1, 5);
  DecisionConfig config;
  config.period = *rc::gen::inRange<std::size_t>(1, 120);
  const auto eps = *epsilons(beta);
  for (std::size_t k = 0; k < beta; ++k) config.detectors.push_back({numbered("d", k), eps[k], 0.1, *band_edges()});
  for (std::size_t i = 0; i < gamma; ++i) {
    Event e{numbered("m", i), {}};
    for (std::size_t k = 0; k < beta; ++k) e.scores.push_back(static_cast<std::uint8_t>(*rc::gen::inRange(0, 4)));
    config.events.push_back(e);
  }
  Readings readings;
  readings.source = "<property>";
  for (const auto& d : config.detectors) readings.detectors.push_back(d.name);
  readings.values = *rc::gen::container<std::vector<double>>(beta * slots, reading());

  std::vector<std::size_t> perm(beta);
  std::iota(perm.begin(), perm.end(), 0);
  const auto keys = *rc::gen::container<std::vector<int>>(beta, rc::gen::arbitrary<int>());
  std::stable_sort(perm.begin(), perm.end(), [&](std::size_t x, std::size_t y) { return keys[x] < keys[y]; });
  DecisionConfig permuted = config;
  for (std::size_t k = 0; k < beta; ++k) permuted.detectors[k] = config.detectors[perm[k]];
  for (std::size_t i = 0; i < gamma; ++i)
    for (std::size_t k = 0; k < beta; ++k) permuted.events[i].scores[k] = config.events[i].scores[perm[k]];
  // The same CSV, columns aligned to the permuted config.
  const auto a = run_pipeline(readings, config);
  const auto b = run_pipeline(align_to_config(readings, permuted), permuted);
  RC_ASSERT(a.size() == b.size());
  for (std::size_t p = 0; p < a.size(); ++p) {
    RC_ASSERT(a[p].decision.event == b[p].decision.event);
    RC_ASSERT(a[p].event_votes == b[p].event_votes);
    RC_ASSERT(a[p].stored == b[p].stored);
    RC_ASSERT(a[p].bits == b[p].bits);
    for (std::size_t i = 0; i < gamma; ++i) RC_ASSERT(a[p].decision.strengths[i] == b[p].decision.strengths[i]);
  }
}

RC_GTEST_PROP(DecisionProperty, PipelineVotesAndScoreCountsEqualDirectAlgorithm2, ()) {
  // The pipeline tabulates Algorithm 2 per magnitude code and counts scores from threshold tests; both must
  // equal decide_event and ScoreTable::score slot by slot.
  const auto beta = *rc::gen::inRange<std::size_t>(1, 4);
  const auto slots = *rc::gen::inRange<std::size_t>(1, 100);
  DecisionConfig config;
  config.period = slots;
  for (std::size_t k = 0; k < beta; ++k) config.detectors.push_back({numbered("d", k), 0.3, 0.1, *band_edges()});
  const auto gamma = *rc::gen::inRange<std::size_t>(1, 6);
  for (std::size_t i = 0; i < gamma; ++i) {
    Event e{numbered("m", i), {}};
    for (std::size_t k = 0; k < beta; ++k) e.scores.push_back(static_cast<std::uint8_t>(*rc::gen::inRange(0, 4)));
    config.events.push_back(e);
  }
  Readings readings;
  for (const auto& d : config.detectors) readings.detectors.push_back(d.name);
  readings.values = *rc::gen::container<std::vector<double>>(beta * slots, reading());
  const auto reports = run_pipeline(readings, config);
  RC_ASSERT(reports.size() == 1U);
  // The oracle scores and chooses from docs/design/decision.md (spec_oracle.hpp), without the decision layer's
  // ScoreTable or decide_event; the sign of a score is the side of the normal interval the reading is on.
  std::vector<std::uint64_t> votes(gamma, 0);
  std::vector<std::array<std::uint64_t, 7>> signed_scores(beta);
  std::vector<int> magnitudes(beta);
  for (std::size_t t = 0; t < slots; ++t) {
    const auto slot = readings.slot(t);
    for (std::size_t k = 0; k < beta; ++k) {
      const auto& edges = config.detectors[k].bands;
      magnitudes[k] = spec_oracle::score(slot[k], edges);
      const int sign = magnitudes[k] == 0 ? 0 : (slot[k] < (edges[2] + edges[3]) / 2 ? -1 : 1);
      ++signed_scores[k][static_cast<std::size_t>(sign * magnitudes[k] + 3)];
    }
    ++votes[spec_oracle::nearest_event(magnitudes, config.events)];
  }
  RC_ASSERT(reports[0].event_votes == votes);
  RC_ASSERT(reports[0].signed_scores == signed_scores);
}

}  // namespace
}  // namespace mrs::decision
