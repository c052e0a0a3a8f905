// SPDX-License-Identifier: BSD-3-Clause
// The whole pipeline: per-period bits of every method agree with the stand-alone baselines, streaming equals
// batch, memory stays bounded over 10^7 slots, and the generator resembles the real extracts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <set>
#include <span>

#include "mrs/decision/io.hpp"
#include "mrs/decision/pipeline.hpp"
#include "mrs/decision/report.hpp"
#include "mrs/decision/scenario.hpp"
#include "spec_oracle.hpp"

namespace mrs::decision {
namespace {

std::vector<double> column(const Readings& r, std::size_t k, std::size_t first, std::size_t count) {
  std::vector<double> out;
  for (std::size_t t = first; t < first + count; ++t) out.push_back(r.slot(t)[k]);
  return out;
}

TEST(Pipeline, BitsOfEveryMethodFollowTheDocumentedAccounting) {
  const DecisionConfig c = thesis_config(0.5);
  const Readings r = generate_sensing_stream({7, 1050});
  const auto reports = run_pipeline(r, c);
  ASSERT_EQ(reports.size(), 11U);  // ten full periods and a partial one of 50 slots
  EXPECT_EQ(reports.back().readings, 50U);
  for (const auto& p : reports) {
    EXPECT_EQ(p.bits.raw, p.readings * 3 * 32);
    EXPECT_EQ(p.bits.thesis, p.stored * (3 * 32 + 7));
    std::uint64_t lec = 0;
    std::uint64_t deadband_bits = 0;
    std::uint64_t pmc_bits = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const auto values = column(r, k, p.first_slot, p.readings);
      std::vector<std::int64_t> samples;
      for (double x : values) samples.push_back(lec_quantise(x, c.detectors[k].resolution));
      BitStream s;
      lec_encode(samples, s);
      EXPECT_EQ(lec_decode(s, samples.size()), samples);
      lec += s.size();
      const auto kept = deadband(values, c.detectors[k].epsilon);
      EXPECT_EQ(p.deadband_kept[k], kept.size());
      deadband_bits += kept.size() * (32 + 7);
      const auto segments = pmc_mr(values, c.detectors[k].epsilon);
      EXPECT_EQ(p.pmc_segments[k], segments.size());
      pmc_bits += segments.size() * (32 + 7);
    }
    EXPECT_EQ(p.bits.lec, lec);
    EXPECT_EQ(p.bits.deadband, deadband_bits);
    EXPECT_EQ(p.bits.pmc_mr, pmc_bits);
    // Votes and signed score counts cover every slot.
    EXPECT_EQ(std::accumulate(p.event_votes.begin(), p.event_votes.end(), std::uint64_t{0}), p.readings);
    for (const auto& s : p.signed_scores) EXPECT_EQ(std::accumulate(s.begin(), s.end(), std::uint64_t{0}), p.readings);
  }
}

TEST(Pipeline, PeriodicDecisionUsesTheStoredVectorsOfItsPeriod) {
  // The oracle (spec_oracle.hpp) reduces, scores and decides from docs/design/decision.md's definitions without calling
  // the decision layer.
  const DecisionConfig c = thesis_config(0.75);
  const Readings r = generate_sensing_stream({3, 300});
  const auto reports = run_pipeline(r, c);
  ASSERT_EQ(reports.size(), 3U);
  std::vector<double> eps;
  for (const auto& d : c.detectors) eps.push_back(d.epsilon);
  for (const auto& p : reports) {
    const std::span<const double> rows(r.values.data() + p.first_slot * 3, p.readings * 3);
    const auto stored = spec_oracle::reduce(rows, eps);
    EXPECT_EQ(stored.size(), p.stored);
    const spec_oracle::Periodic expected = spec_oracle::periodic(stored, c);
    ASSERT_EQ(p.memberships.size(), expected.memberships.size());
    for (std::size_t k = 0; k < expected.memberships.size(); ++k) {
      for (std::size_t j = 0; j < 4; ++j) {
        EXPECT_DOUBLE_EQ(p.memberships[k][j], expected.memberships[k][j]) << "period " << p.index << " k " << k;
      }
    }
    ASSERT_EQ(p.decision.strengths.size(), expected.strengths.size());
    for (std::size_t i = 0; i < expected.strengths.size(); ++i) {
      EXPECT_NEAR(p.decision.strengths[i], expected.strengths[i], 1e-12) << "period " << p.index << " event " << i;
    }
    EXPECT_EQ(p.decision.event, spec_oracle::strongest(expected.strengths)) << "period " << p.index;
  }
}

TEST(Pipeline, RawReadingMembershipsScoreEveryReadingNotItsRepresentative) {
  // One detector on Fig. 3.3's temperature row (normal ]19.6, 21.2[, score 1 from 21.2 to 22.8), ε = 1, τ = 3:
  // 21.3 and 21.4 merge into the representative 21.1 (score 0), but score 1 themselves.
  DecisionConfig c;
  c.period = 3;
  c.detectors = {{"temperature", 1.0, 0.01, fig_3_3_score_table().edges(0)}};
  c.events = {{"calm", {0}}, {"warm", {1}}};
  Readings r;
  r.source = "hand";
  r.detectors = {"temperature"};
  r.values = {21.1, 21.3, 21.4};
  const auto reports = run_pipeline(r, c);
  ASSERT_EQ(reports.size(), 1U);
  const PeriodReport& p = reports.front();
  EXPECT_EQ(p.stored, 1U);
  EXPECT_EQ(p.memberships[0], (Memberships{1.0, 0.0, 0.0, 0.0}));  // weighted representatives
  EXPECT_EQ(p.decision.event, 0U);
  EXPECT_DOUBLE_EQ(p.raw_memberships[0][0], 1.0 / 3);  // every raw reading (Algorithm 3 lines 2–6)
  EXPECT_DOUBLE_EQ(p.raw_memberships[0][1], 2.0 / 3);
  EXPECT_EQ(p.raw_decision.event, 1U);
  // With ε = 0 nothing merges across bands: the two modes agree.
  c.detectors[0].epsilon = 0.0;
  const auto exact = run_pipeline(r, c).front();
  EXPECT_EQ(exact.memberships, exact.raw_memberships);
  EXPECT_EQ(exact.decision.event, exact.raw_decision.event);
}

// The event-driven mode (§3.5.2–3.5.3), by hand: per-slot events calm, calm, hot, calm | hot, hot, hot, calm.
TEST(Pipeline, EventDrivenModeReconfiguresPerSlotAndAlgorithmThreeCorrectsAtThePeriodsEnd) {
  DecisionConfig c;
  c.period = 4;
  c.detectors = {{"temperature", 0.01, 0.01, fig_3_3_score_table().edges(0)}};
  c.events = {{"calm", {0}}, {"hot", {2}}};  // 20.0 scores 0, 23.0 scores 2 (22.8 ≤ 23 < 24.4)
  Readings r;
  r.source = "hand";
  r.detectors = {"temperature"};
  r.values = {20.0, 20.0, 23.0, 20.0, 23.0, 23.0, 23.0, 20.0};
  const auto reports = run_pipeline(r, c);
  ASSERT_EQ(reports.size(), 2U);
  // Period 0: calm → hot → calm is two reconfigurations; Algorithm 3 (3/4 of the readings score 0) says calm,
  // which the robot already is.
  EXPECT_EQ(reports[0].event_driven_reconfigurations, 2U);
  EXPECT_EQ(reports[0].event_driven_before_correction, 0U);
  EXPECT_FALSE(reports[0].event_driven_corrected);
  EXPECT_EQ(reports[0].decision.event, 0U);
  // Period 1 starts in calm: → hot, then → calm at the last slot; Algorithm 3 says hot and corrects.
  EXPECT_EQ(reports[1].event_driven_reconfigurations, 2U);
  EXPECT_EQ(reports[1].event_driven_before_correction, 0U);
  EXPECT_TRUE(reports[1].event_driven_corrected);
  EXPECT_EQ(reports[1].decision.event, 1U);
  const RunTotals t = totals(reports, c);
  EXPECT_EQ(t.period_only_reconfigurations, 1U);
  EXPECT_EQ(t.event_driven_reconfigurations, 5U);  // 2 + 2 per slot, and one correction
  EXPECT_EQ(t.event_driven_corrections, 1U);
  // The JSON carries both modes and the raw-reading decision.
  const auto json = period_json(reports[1], c);
  EXPECT_EQ(json["event_driven"]["reconfigurations"], 2);
  EXPECT_EQ(json["event_driven"]["before_correction"], "calm");
  EXPECT_EQ(json["event_driven"]["corrected"], true);
  EXPECT_EQ(json["raw_readings"]["decision"], "hot");
  EXPECT_EQ(json["raw_readings"]["memberships"][0][2], 0.75);
}

TEST(Pipeline, StreamingOverTenMillionSlotsKeepsMemoryBoundedByOnePeriod) {
  const DecisionConfig c = thesis_config(0.2);
  SensingPipeline pipeline(c);
  // A deterministic stream that changes every slot by more than ε, so that every reading is stored: the worst
  // case for memory. A generated period is reused to keep the test fast.
  std::vector<double> period;
  for (std::size_t t = 0; t < c.period; ++t) {
    const double step = static_cast<double>(t % 2);
    period.insert(period.end(), {20.0 + step, 33.0 + step, 34.5 + step});
  }
  std::size_t capacity_after_first = 0;
  std::size_t reports = 0;
  std::uint64_t readings = 0;
  std::uint64_t stored = 0;
  constexpr std::size_t kSlots = 10'000'000;
  // Blocks of 64 slots, which cut across period boundaries (push_rows, the fast streaming entry).
  std::vector<double> block;
  for (std::size_t t = 0; t < 64; ++t)
    block.insert(block.end(), period.begin() + static_cast<std::ptrdiff_t>((t % c.period) * 3),
                 period.begin() + static_cast<std::ptrdiff_t>((t % c.period) * 3 + 3));
  std::size_t pushed = 0;
  while (pushed < kSlots) {
    for (const auto& report : pipeline.push_rows(block)) {
      ++reports;
      readings += report.readings;
      stored += report.stored;
      if (reports == 1) capacity_after_first = pipeline.stored_capacity_bytes();
      ASSERT_EQ(pipeline.stored_capacity_bytes(), capacity_after_first) << "period " << report.index;
    }
    pushed += 64;
  }
  if (auto last = pipeline.finish()) {
    readings += last->readings;
    stored += last->stored;
  }
  EXPECT_EQ(reports, pushed / c.period);
  EXPECT_GE(pushed, kSlots);
  EXPECT_EQ(readings, pushed);
  EXPECT_EQ(stored, pushed);  // every reading was stored, and still nothing grew
  EXPECT_EQ(pipeline.peak_stored(), c.period);
  EXPECT_LE(capacity_after_first, c.period * (3 + 1) * sizeof(double));
}

TEST(Pipeline, StreamingAndBatchGiveTheSameReports) {
  const DecisionConfig c = thesis_config(1.0);
  const Readings r = generate_sensing_stream({11, 420});
  const auto batch = run_pipeline(r, c);
  SensingPipeline pipeline(c);
  std::vector<PeriodReport> streamed;
  for (std::size_t t = 0; t < r.slots(); ++t)
    if (auto p = pipeline.push(r.slot(t))) streamed.push_back(*p);
  if (auto p = pipeline.finish()) streamed.push_back(*p);
  ASSERT_EQ(streamed.size(), batch.size());
  for (std::size_t i = 0; i < batch.size(); ++i) {
    EXPECT_EQ(streamed[i].stored, batch[i].stored);
    EXPECT_EQ(streamed[i].bits, batch[i].bits);
    EXPECT_EQ(streamed[i].decision.strengths, batch[i].decision.strengths);
  }
  EXPECT_FALSE(pipeline.finish());
}

// Memory follows the readings, not the config's period. With τ = 10^9 (the largest accepted) the pipeline used to
// reserve τ stored vectors up front (tens of GB; 10^8 took 2.5 GB for 250 rows).
TEST(Pipeline, APeriodLongerThanTheStreamHoldsOnlyWhatWasRead) {
  DecisionConfig c = thesis_config(0.2);
  c.period = 1'000'000'000;
  const Readings r = generate_sensing_stream({5, 250});
  SensingPipeline pipeline(c);
  EXPECT_TRUE(pipeline.push_rows(r.values).empty());
  EXPECT_LE(pipeline.stored_capacity_bytes(), std::size_t{4} << 20);  // bounded whatever τ is
  const auto last = pipeline.finish();
  ASSERT_TRUE(last);
  EXPECT_EQ(last->readings, 250U);
  // The same stream with a period of exactly its length decides the same; only the bits that code a slot index
  // or a weight (their width follows τ) differ.
  DecisionConfig exact = c;
  exact.period = 250;
  const auto reference = run_pipeline(r, exact);
  ASSERT_EQ(reference.size(), 1U);
  const PeriodReport& e = reference.front();
  EXPECT_EQ(last->stored, e.stored);
  EXPECT_EQ(last->memberships, e.memberships);
  EXPECT_EQ(last->decision.event, e.decision.event);
  EXPECT_EQ(last->decision.strengths, e.decision.strengths);
  EXPECT_EQ(last->event_votes, e.event_votes);
  EXPECT_EQ(last->signed_scores, e.signed_scores);
  EXPECT_EQ(last->deadband_kept, e.deadband_kept);
  EXPECT_EQ(last->pmc_segments, e.pmc_segments);
  EXPECT_EQ(last->bits.raw, e.bits.raw);
  EXPECT_EQ(last->bits.lec, e.bits.lec);
  EXPECT_EQ(last->bits.thesis, e.stored * (3 * 32 + 30));  // a weight of up to 10^9 takes 30 bits
  // The batch entry point (what `mrs decide` runs) gives the same single report.
  const auto batch = run_pipeline(r, c);
  ASSERT_EQ(batch.size(), 1U);
  EXPECT_EQ(batch.front().bits, last->bits);
  EXPECT_EQ(batch.front().memberships, last->memberships);
}

// Long periods are processed in chunks of slots; one batch of 30,000 slots in periods of 10,007 (across chunk
// boundaries) reports the same as pushing slot by slot.
TEST(Pipeline, PeriodsLongerThanAChunkGiveTheSameReportsInBatchAndSlotBySlot) {
  DecisionConfig c = thesis_config(0.5);
  c.period = 10'007;
  const Readings r = generate_sensing_stream({9, 30'000});
  const auto batch = run_pipeline(r, c);
  SensingPipeline pipeline(c);
  std::vector<PeriodReport> streamed;
  for (std::size_t t = 0; t < r.slots(); ++t)
    if (auto p = pipeline.push(r.slot(t))) streamed.push_back(*p);
  if (auto p = pipeline.finish()) streamed.push_back(*p);
  ASSERT_EQ(batch.size(), 3U);
  ASSERT_EQ(streamed.size(), batch.size());
  for (std::size_t i = 0; i < batch.size(); ++i) {
    EXPECT_EQ(streamed[i].readings, batch[i].readings);
    EXPECT_EQ(streamed[i].stored, batch[i].stored);
    EXPECT_EQ(streamed[i].bits, batch[i].bits);
    EXPECT_EQ(streamed[i].memberships, batch[i].memberships);
    EXPECT_EQ(streamed[i].event_votes, batch[i].event_votes);
    EXPECT_EQ(streamed[i].signed_scores, batch[i].signed_scores);
    EXPECT_EQ(streamed[i].decision.strengths, batch[i].decision.strengths);
  }
  std::size_t most = 0;
  for (const auto& p : batch) most = std::max(most, p.stored);
  EXPECT_EQ(pipeline.peak_stored(), most);
}

TEST(Pipeline, LargerEpsilonNeverStoresMoreOnTheSameStream) {
  const Readings r = generate_sensing_stream({5, 1000});
  std::size_t previous = SIZE_MAX;
  for (double eps : kThesisEpsilons) {
    std::size_t stored = 0;
    for (const auto& p : run_pipeline(r, thesis_config(eps))) stored += p.stored;
    EXPECT_LE(stored, previous) << "epsilon " << eps;
    previous = stored;
  }
}

struct Stats {
  double mean = 0, sd = 0, diff_sd = 0, small_change_share = 0;
};

Stats stats(const Readings& r, std::size_t k, double small) {
  Stats s;
  const std::size_t n = r.slots();
  for (std::size_t t = 0; t < n; ++t) s.mean += r.slot(t)[k] / static_cast<double>(n);
  for (std::size_t t = 0; t < n; ++t) s.sd += std::pow(r.slot(t)[k] - s.mean, 2) / static_cast<double>(n);
  s.sd = std::sqrt(s.sd);
  for (std::size_t t = 1; t < n; ++t) {
    const double d = r.slot(t)[k] - r.slot(t - 1)[k];
    s.diff_sd += d * d / static_cast<double>(n - 1);
    s.small_change_share += std::abs(d) <= small ? 1.0 / static_cast<double>(n - 1) : 0;
  }
  s.diff_sd = std::sqrt(s.diff_sd);
  return s;
}

TEST(Generator, SameSeedSameStreamOtherSeedOtherStream) {
  EXPECT_EQ(generate_sensing_stream({42, 500}), generate_sensing_stream({42, 500}));
  EXPECT_NE(generate_sensing_stream({42, 500}).values, generate_sensing_stream({43, 500}).values);
}

// `scenario sensing` streams the generator period by period; chunks must give the whole stream's values.
TEST(Generator, ChunksOfTheStreamingGeneratorGiveTheWholeStream) {
  const Readings whole = generate_sensing_stream({42, 1234});
  SensingGenerator generator(42);
  std::vector<double> rows;
  for (const std::size_t chunk : {1, 99, 100, 500, 534}) generator.next(chunk, rows);
  EXPECT_EQ(rows, whole.values);
}

// Totals added one period at a time equal totals() over the held reports.
TEST(Totals, AddedOnePeriodAtATimeEqualTheTotalsOfTheRun) {
  const DecisionConfig c = thesis_config(0.5);
  const auto reports = run_pipeline(generate_sensing_stream({3, 2500}), c);
  RunTotals running;
  for (const auto& p : reports) add_period(running, p, c);
  const RunTotals whole = totals(reports, c);
  EXPECT_EQ(running.readings, whole.readings);
  EXPECT_EQ(running.stored, whole.stored);
  EXPECT_EQ(running.decisions, whole.decisions);
  EXPECT_EQ(running.period_only_reconfigurations, whole.period_only_reconfigurations);
  EXPECT_EQ(running.event_driven_reconfigurations, whole.event_driven_reconfigurations);
  EXPECT_EQ(periods_table(reports, c), [&] {
    std::string out = periods_table_header();
    for (const auto& p : reports) out += periods_table_row(p, c);
    return out + periods_table_footer(running, c);
  }());
}

TEST(Generator, SlotToSlotChangesResembleTheIntelMotesAndArgoProfiles) {
  // Targets measured on the extracts (intel-lab: lag-1 change sd 0.99 °C and 1.6 %RH, 78 % / 65 % of changes
  // within 0.5; argo: lag-1 salinity change sd 0.010–0.018 PSU). Checked on a long stream within loose factors.
  const Readings r = generate_sensing_stream({1, 20000});
  // Columns in §3.6's order: temperature, salinity, humidity.
  const Stats t = stats(r, 0, 0.5);
  const Stats s = stats(r, 1, 0.01);
  const Stats h = stats(r, 2, 0.5);
  EXPECT_GT(t.diff_sd, 0.5);
  EXPECT_LT(t.diff_sd, 2.0);
  EXPECT_GT(t.small_change_share, 0.6);
  EXPECT_LT(t.small_change_share, 0.9);
  EXPECT_GT(h.diff_sd, 0.8);
  EXPECT_LT(h.diff_sd, 3.2);
  EXPECT_GT(h.small_change_share, 0.45);
  EXPECT_LT(h.small_change_share, 0.85);
  EXPECT_GT(s.diff_sd, 0.005);
  EXPECT_LT(s.diff_sd, 0.036);
  EXPECT_GT(t.sd, 1.0);
  EXPECT_LT(t.sd, 7.0);
  EXPECT_GT(h.sd, 2.0);
  EXPECT_LT(h.sd, 14.0);
}

TEST(Generator, ThesisScenarioOnGeneratedDataChoosesMoreThanOneMorphology) {
  const auto reports = run_pipeline(generate_sensing_stream({1, 1000}), thesis_config(0.5));
  ASSERT_EQ(reports.size(), 10U);
  std::set<std::size_t> chosen;
  for (const auto& p : reports) chosen.insert(p.decision.event);
  EXPECT_GE(chosen.size(), 2U);
}

std::filesystem::path shared_data() { return MRS_SHARED_DATA_DIR; }

TEST(RealData, GeneratorStatisticsAreComparableToTheExtracts) {
  if (!std::filesystem::exists(shared_data() / "intel-lab"))
    GTEST_SKIP() << "real extracts not found at " << shared_data() << " (MRS_SHARED_DATA_DIR); skipping";
  const Readings real = load_shared_extracts(shared_data().string());
  const Readings generated = generate_sensing_stream({1, real.slots()});
  for (std::size_t k = 0; k < 3; ++k) {
    const double small = real.detectors[k] == "salinity" ? 0.01 : 0.5;
    const Stats a = stats(real, k, small);
    const Stats b = stats(generated, k, small);
    EXPECT_GT(b.diff_sd, a.diff_sd / 3) << real.detectors[k];
    EXPECT_LT(b.diff_sd, a.diff_sd * 3) << real.detectors[k];
    EXPECT_NEAR(b.small_change_share, a.small_change_share, 0.25) << real.detectors[k];
  }
}

TEST(RealData, ThesisPipelineRunsOnTheExtractsAndSalinityAlwaysScoresThree) {
  if (!std::filesystem::exists(shared_data() / "argo"))
    GTEST_SKIP() << "real extracts not found at " << shared_data() << " (MRS_SHARED_DATA_DIR); skipping";
  const Readings real = load_shared_extracts(shared_data().string());
  EXPECT_EQ(real.slots(), 883U);  // 548 + 335 Argo levels, the shorter source
  const auto reports = run_pipeline(real, thesis_config(0.5));
  ASSERT_EQ(reports.size(), 9U);
  for (const auto& p : reports) {
    // The extracts' salinity (35.4–36.6 PSU) is above Fig. 3.3's top edge: every reading scores +3.
    EXPECT_EQ(p.signed_scores[1][6], p.readings);  // salinity is the second detector (§3.6's order)
    EXPECT_LE(p.stored, p.readings);
    EXPECT_LT(p.bits.thesis, p.bits.raw);
  }
}

}  // namespace
}  // namespace mrs::decision
