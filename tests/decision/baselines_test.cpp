// SPDX-License-Identifier: BSD-3-Clause
// LEC (encoder, decoder, prefix table), deadband, PMC-MR and the bit accounting of every method.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <vector>

#include "mrs/core/error.hpp"
#include "mrs/decision/baselines.hpp"

namespace mrs::decision {
namespace {

std::string bits_of(const BitStream& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) out += s.bit(i) ? '1' : '0';
  return out;
}

TEST(Lec, PrefixCodesFollowMarcelloniAndVecchiosTable) {
  // Table 1 of Marcelloni & Vecchio (2008), groups 0..14.
  const std::vector<std::string> table{"00",       "010",       "011",        "100",         "101",
                                       "110",      "1110",      "11110",      "111110",      "1111110",
                                       "11111110", "111111110", "1111111110", "11111111110", "111111111110"};
  for (unsigned n = 0; n < table.size(); ++n) {
    // A residual of group n with the top index bit set: 2^n − 1 (or 0 for n = 0).
    const std::int64_t d = n == 0 ? 0 : (std::int64_t{1} << n) - 1;
    BitStream s;
    lec_encode(std::vector<std::int64_t>{d}, s);
    EXPECT_EQ(bits_of(s).substr(0, table[n].size()), table[n]) << "group " << n;
    EXPECT_EQ(s.size(), table[n].size() + n) << "group " << n;
    EXPECT_EQ(lec_residual_bits(d), s.size());
  }
}

TEST(Lec, NegativeResidualsAreSentAsTheOnesComplementOfTheirMagnitude) {
  BitStream s;
  lec_encode(std::vector<std::int64_t>{0, 3, 0}, s);  // residuals 0, +3, −3
  EXPECT_EQ(bits_of(s),
            "00"
            "011"
            "11"
            "011"
            "00");
  EXPECT_EQ(lec_decode(s, 3), (std::vector<std::int64_t>{0, 3, 0}));
}

TEST(Lec, DecoderRejectsATruncatedStream) {
  BitStream s;
  lec_encode(std::vector<std::int64_t>{1000, 1001}, s);
  BitStream cut;
  for (std::size_t i = 0; i + 3 < s.size(); ++i) cut.append(s.bit(i) ? 1 : 0, 1);
  EXPECT_THROW((void)lec_decode(cut, 2), InputError);
  EXPECT_THROW((void)lec_decode(s, 3), InputError);
}

RC_GTEST_PROP(LecProperty, DecodingAnEncodedStreamGivesBackEverySampleBitExactly, ()) {
  const auto scale = *rc::gen::element<std::int64_t>(1, 100, 10'000, kLecMaxMagnitude);
  const auto samples =
      *rc::gen::container<std::vector<std::int64_t>>(rc::gen::inRange<std::int64_t>(-scale, scale + 1));
  BitStream s;
  lec_encode(samples, s);
  std::uint64_t expected_bits = 0;
  std::int64_t previous = 0;
  for (auto x : samples) {
    expected_bits += lec_residual_bits(x - previous);
    previous = x;
  }
  RC_ASSERT(s.size() == expected_bits);
  RC_ASSERT(lec_decode(s, samples.size()) == samples);
  // Re-encoding the decoded samples gives the same bits.
  BitStream again;
  lec_encode(lec_decode(s, samples.size()), again);
  RC_ASSERT(again == s);
}

TEST(Lec, ExtremeSamplesRoundTrip) {
  const std::vector<std::int64_t> samples{kLecMaxMagnitude, -kLecMaxMagnitude, kLecMaxMagnitude, 0, -1, 1};
  BitStream s;
  lec_encode(samples, s);
  EXPECT_EQ(lec_decode(s, samples.size()), samples);
}

TEST(Lec, QuantisationRoundsToTheResolution) {
  EXPECT_EQ(lec_quantise(20.37, 0.01), 2037);
  EXPECT_EQ(lec_quantise(-1.25, 0.1), -12);  // halves to even
  EXPECT_TRUE(lec_fits(1e10, 0.01));
  EXPECT_FALSE(lec_fits(1e300, 0.01));
  EXPECT_FALSE(lec_fits(NAN, 0.01));
}

TEST(Deadband, KeepsTheFirstReadingAndEveryChangeBeyondEpsilon) {
  const std::vector<double> r{10, 10.4, 10.5, 10.6, 11.2, 11.0};
  EXPECT_EQ(deadband(r, 0.5), (std::vector<std::size_t>{0, 3, 4}));
}

RC_GTEST_PROP(BaselineProperty, DeadbandAndPmcMrReconstructEveryReadingWithinEpsilon, ()) {
  const auto readings = *rc::gen::nonEmpty(rc::gen::container<std::vector<double>>(
      rc::gen::map(rc::gen::inRange(-300, 300), [](int i) { return i / 10.0; })));
  const double eps = *rc::gen::map(rc::gen::inRange(0, 30), [](int i) { return i / 10.0; });
  const double bound = eps * (1 + 1e-9);
  const auto kept = deadband(readings, eps);
  RC_ASSERT(kept.front() == 0U);
  std::size_t j = 0;
  for (std::size_t i = 0; i < readings.size(); ++i) {
    while (j + 1 < kept.size() && kept[j + 1] <= i) ++j;
    RC_ASSERT(std::abs(readings[i] - readings[kept[j]]) <= bound);
  }
  const auto segments = pmc_mr(readings, eps);
  RC_ASSERT(segments.front().first == 0U);
  RC_ASSERT(segments.back().last == readings.size() - 1);
  for (std::size_t s = 0; s < segments.size(); ++s) {
    if (s > 0) RC_ASSERT(segments[s].first == segments[s - 1].last + 1);
    for (std::size_t i = segments[s].first; i <= segments[s].last; ++i)
      RC_ASSERT(std::abs(readings[i] - segments[s].value) <= bound + 1e-12);
    // Maximal: the next reading would break the 2ε width.
    if (s + 1 < segments.size()) {
      double lo = readings[segments[s].first];
      double hi = lo;
      for (std::size_t i = segments[s].first; i <= segments[s].last + 1; ++i) {
        lo = std::min(lo, readings[i]);
        hi = std::max(hi, readings[i]);
      }
      RC_ASSERT(hi - lo > 2 * bound);
    }
  }
}

TEST(PmcMr, MergesRunsNarrowerThanTwoEpsilon) {
  const std::vector<double> r{1.0, 1.8, 1.2, 3.0, 3.1};
  const auto s = pmc_mr(r, 0.5);
  ASSERT_EQ(s.size(), 2U);
  EXPECT_EQ(s[0].last, 2U);
  EXPECT_DOUBLE_EQ(s[0].value, 1.4);
  EXPECT_DOUBLE_EQ(s[1].value, 3.05);
}

TEST(BitAccounting, WeightAndIndexWidthsFollowThePeriod) {
  EXPECT_EQ(weight_bits(100), 7U);  // weights 1..100
  EXPECT_EQ(index_bits(100), 7U);   // slots 0..99
  EXPECT_EQ(weight_bits(128), 8U);
  EXPECT_EQ(index_bits(128), 7U);
  EXPECT_EQ(index_bits(1), 0U);
}

}  // namespace
}  // namespace mrs::decision
