// SPDX-License-Identifier: BSD-3-Clause
// The thesis' own worked examples and built-in tables (docs/design/decision.md), checked number by number.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mrs/decision/decisions.hpp"
#include "mrs/decision/reduction.hpp"
#include "mrs/decision/scenario.hpp"
#include "mrs/decision/score_table.hpp"

namespace mrs::decision {
namespace {

TEST(Reduction, WorkedExampleStoresV1WithWeightThreeAndV4WithWeightTwo) {
  const std::vector<double> rows{20, 35, 120, 20.3, 34.5, 121, 20.5, 34, 122, 21, 33, 130, 21, 32, 132};
  const std::vector<double> epsilon{0.5, 1, 2};
  const Reduction r = reduce(rows, epsilon);
  ASSERT_EQ(r.stored(), 2U);
  EXPECT_EQ(std::vector<double>(r.vector(0).begin(), r.vector(0).end()), (std::vector<double>{20, 35, 120}));
  EXPECT_EQ(std::vector<double>(r.vector(1).begin(), r.vector(1).end()), (std::vector<double>{21, 33, 130}));
  EXPECT_EQ(r.weights, (std::vector<std::uint64_t>{3, 2}));
}

TEST(Reduction, ComparesWithTheLastStoredVectorNotThePreviousReading) {
  // Each reading is within ε of its predecessor, but the drift from the stored vector grows past ε:
  // comparing with V_{t−1} (Algorithm 1's misprint) would store only the first vector.
  const std::vector<double> rows{0.0, 0.4, 0.8, 1.2};
  const Reduction r = reduce(rows, std::vector<double>{0.5});
  ASSERT_EQ(r.stored(), 2U);
  EXPECT_EQ(r.vector(1)[0], 0.8);
  EXPECT_EQ(r.weights, (std::vector<std::uint64_t>{2, 2}));
}

TEST(ScoreTable, Fig33BuiltInHasTheThesisEdges) {
  const ScoreTable t = fig_3_3_score_table();
  ASSERT_EQ(t.detectors(), 3U);
  EXPECT_EQ(t.edges(0), (BandEdges{16.4, 18.0, 19.6, 21.2, 22.8, 24.4}));
  EXPECT_EQ(t.edges(1), (BandEdges{25.3, 28.6, 31.9, 35.2, 38.5, 41.8}));
  EXPECT_EQ(t.edges(2), (BandEdges{34.1, 34.3, 34.5, 34.6, 34.8, 34.9}));
}

TEST(ScoreTable, ReadingsOnAnEdgeOfFig33TakeTheHigherScoreOnTheirSide) {
  const ScoreTable t = fig_3_3_score_table();
  // Expected signed scores on the six edges of each row: −3, −2, −1 below, +1, +2, +3 above.
  const std::array<int, 6> on_edge{-3, -2, -1, 1, 2, 3};
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t i = 0; i < 6; ++i)
      EXPECT_EQ(t.score(k, t.edges(k)[i]).value, on_edge[i]) << "detector " << k << " edge " << t.edges(k)[i];
  EXPECT_EQ(t.score(0, 24.4).magnitude(), 3);
  EXPECT_EQ(t.score(0, 22.8).magnitude(), 2);
  EXPECT_EQ(t.score(0, 21.2).magnitude(), 1);
}

TEST(ScoreTable, ReadingsBetweenEdgesOfFig33ScoreByBand) {
  const ScoreTable t = fig_3_3_score_table();
  const std::vector<std::pair<double, int>> temperature{{10, -3},   {16.41, -2}, {17.99, -2}, {18.01, -1}, {19.59, -1},
                                                        {19.61, 0}, {20.4, 0},   {21.19, 0},  {21.21, 1},  {22.79, 1},
                                                        {22.81, 2}, {24.39, 2},  {24.41, 3},  {40, 3}};
  for (const auto& [x, s] : temperature) EXPECT_EQ(t.score(0, x).value, s) << x;
  EXPECT_EQ(t.score(2, 34.55).value, 0);
  EXPECT_EQ(t.score(2, 34.85).value, 2);
  EXPECT_EQ(t.score(2, 36.0).value, 3);
}

TEST(ScoreTable, TableFromNormalRangeAndStepPutsDecimalEdgesInTheirBand) {
  // 24.4 − 21.2 is 3.1999… in binary: ⌊e/δ⌋ with δ = 1.6 would give band 1 + 1 = 2 instead of 3.
  ASSERT_LT(std::floor((24.4 - 21.2) / 1.6), 2.0);
  const ScoreTable t({edges_from_normal_range(19.6, 21.2, 1.6), edges_from_normal_range(31.9, 35.2, 3.3)});
  EXPECT_EQ(t.score(0, 24.4).value, 3);
  EXPECT_EQ(t.score(0, 22.8).value, 2);
  EXPECT_EQ(t.score(0, 16.4).value, -3);
  EXPECT_EQ(t.score(0, 18.0).value, -2);
  EXPECT_EQ(t.score(1, 41.8).value, 3);
  EXPECT_EQ(t.score(1, 25.3).value, -3);
  EXPECT_EQ(t.score(1, 28.6).value, -2);
  // The computed temperature and humidity rows agree with Fig. 3.3's printed ones to within the tolerance.
  const ScoreTable fig = fig_3_3_score_table();
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(t.edges(k)[i], fig.edges(k)[i], 1e-12);
}

TEST(ScoreTable, ScoresKeepTheirSide) {
  const ScoreTable t = fig_3_3_score_table();
  EXPECT_EQ(t.score(0, 17.0).side(), Side::below);
  EXPECT_EQ(t.score(0, 23.0).side(), Side::above);
  EXPECT_EQ(t.score(0, 20.0).side(), Side::normal);
  EXPECT_EQ(t.score(0, 17.0).magnitude(), t.score(0, 23.0).magnitude());
}

TEST(Memberships, WorkedExampleGivesPointThreePointFourPointTwoPointOne) {
  const ScoreTable t({BandEdges{-3, -2, -1, 1, 2, 3}});
  // Readings chosen to score [1,0,0,1,1,2,2,3,1,0], each stored alone (ε = 0).
  const std::vector<double> readings{1.5, 0, 0.5, -1.5, 1.2, 2.5, -2.5, 3.5, 1.9, 0};
  const Reduction r = reduce(readings, std::vector<double>{0});
  std::vector<ScoreCounts> counts(1);
  count_scores(r, t, counts);
  const auto m = memberships(counts);
  ASSERT_EQ(m.size(), 1U);
  EXPECT_DOUBLE_EQ(m[0][0], 0.3);
  EXPECT_DOUBLE_EQ(m[0][1], 0.4);
  EXPECT_DOUBLE_EQ(m[0][2], 0.2);
  EXPECT_DOUBLE_EQ(m[0][3], 0.1);
}

TEST(Memberships, CountRawReadingsThroughWeightsNotStoredVectors) {
  const ScoreTable t({BandEdges{-3, -2, -1, 1, 2, 3}});
  // Nine readings merge into one stored vector scoring 0; the tenth is stored and scores 2.
  std::vector<double> readings(9, 0.0);
  readings.push_back(2.5);
  const Reduction r = reduce(readings, std::vector<double>{0.1});
  ASSERT_EQ(r.stored(), 2U);
  std::vector<ScoreCounts> counts(1);
  count_scores(r, t, counts);
  const auto m = memberships(counts);
  EXPECT_DOUBLE_EQ(m[0][0], 0.9);
  EXPECT_DOUBLE_EQ(m[0][2], 0.1);
}

TEST(PeriodicDecision, StrengthFollowsEquationThreePointFour) {
  const std::vector<Memberships> m{{0.3, 0.4, 0.2, 0.1}, {0.0, 0.0, 1.0, 0.0}};
  const Event e{"x", {1, 2}};
  // detector 0: max(0.3·e^-1, 0.4, 0.2·e^-1, 0.1·e^-4) = 0.4; detector 1: 1.0; min = 0.4.
  EXPECT_DOUBLE_EQ(strength(m, e), 0.4);
  const Event f{"y", {3, 0}};
  // detector 0: max(0.3·e^-9, 0.4·e^-4, 0.2·e^-1, 0.1) = 0.1; detector 1: 1.0·e^-4.
  EXPECT_DOUBLE_EQ(strength(m, f), std::exp(-4.0));
}

TEST(PeriodicDecision, TheStrongestEventWinsNotTheWeakest) {
  const std::vector<Memberships> m{{0.9, 0.1, 0, 0}};
  const std::vector<Event> events{{"far", {3}}, {"near", {0}}, {"middle", {1}}};
  const auto d = decide_periodic(m, events);
  EXPECT_EQ(d.event, 1U);
  ASSERT_EQ(d.strengths.size(), 3U);
  EXPECT_GT(d.strengths[1], d.strengths[2]);
  EXPECT_GT(d.strengths[2], d.strengths[0]);
}

TEST(PeriodicDecision, TiesGoToTheLowestIndex) {
  const std::vector<Memberships> m{{0.5, 0, 0.5, 0}};
  const std::vector<Event> events{{"a", {3}}, {"b", {0}}, {"c", {2}}};
  EXPECT_EQ(decide_periodic(m, events).event, 1U);
}

TEST(EventDecision, NearestEventWinsAndTiesGoToTheLowestIndex) {
  const std::vector<Event> events = thesis_config(0.5).events;  // boat [1,2,1], wheel [1,0,1], snake [0,0,1]
  auto scores = [](int a, int b, int c) {
    return std::vector<Score>{Score{static_cast<std::int8_t>(a)}, Score{static_cast<std::int8_t>(b)},
                              Score{static_cast<std::int8_t>(c)}};
  };
  EXPECT_EQ(decide_event(scores(1, 2, 1), events).event, 0U);
  EXPECT_EQ(decide_event(scores(-1, 0, 1), events).event, 1U);  // magnitudes decide, not sides
  EXPECT_EQ(decide_event(scores(0, 0, -1), events).event, 2U);
  // [1,1,1] is at distance 1 from boat and from wheel: boat, the lower index.
  const auto tie = decide_event(scores(1, 1, 1), events);
  EXPECT_EQ(tie.event, 0U);
  EXPECT_EQ(tie.squared_distance, 1U);
}

TEST(ThesisScenario, UsesThePrintedEventsMorphologiesAndFig33) {
  const DecisionConfig c = thesis_config(0.75);
  ASSERT_EQ(c.detectors.size(), 3U);
  EXPECT_EQ(c.detectors[0].name, "temperature");
  EXPECT_EQ(c.detectors[1].name, "salinity");  // §3.6's order, so that boat = (T1, S2, H1)
  EXPECT_EQ(c.detectors[2].name, "humidity");
  EXPECT_EQ(c.period, 100U);
  ASSERT_EQ(c.events.size(), 3U);
  EXPECT_EQ(c.events[0], (Event{"boat", {1, 2, 1}}));
  EXPECT_EQ(c.events[1], (Event{"wheel", {1, 0, 1}}));
  EXPECT_EQ(c.events[2], (Event{"snake", {0, 0, 1}}));
  // Fig. 3.3's rows (temperature, humidity, salinity) in the config's order.
  const ScoreTable fig = fig_3_3_score_table();
  EXPECT_EQ(score_table(c).edges(0), fig.edges(0));
  EXPECT_EQ(score_table(c).edges(1), fig.edges(2));
  EXPECT_EQ(score_table(c).edges(2), fig.edges(1));
  for (const auto& d : c.detectors) EXPECT_EQ(d.epsilon, 0.75);
}

}  // namespace
}  // namespace mrs::decision
