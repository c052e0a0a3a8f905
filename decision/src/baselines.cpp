// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/decision/baselines.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"
#include "mrs/decision/reduction.hpp"

namespace mrs::decision {
namespace {

// Prefix code of group n (its bits, lec_prefix_length(n) of them): Marcelloni & Vecchio's Table 1.
std::uint64_t lec_prefix(unsigned group) {
  static constexpr std::array<std::uint64_t, 6> kShort{0b00, 0b010, 0b011, 0b100, 0b101, 0b110};
  if (group <= 5) return kShort[group];
  const unsigned ones = group - 3;  // 1110 for n = 6, 11110 for n = 7, …
  return ((std::uint64_t{1} << ones) - 1) << 1;
}

}  // namespace

void BitStream::append(std::uint64_t value, unsigned count) {
  MRS_ASSERT(count <= 64, "at most 64 bits at a time");
  for (unsigned i = count; i-- > 0;) {
    if (bits_ % 64 == 0) words_.push_back(0);
    if ((value >> i) & 1U) words_.back() |= std::uint64_t{1} << (63 - bits_ % 64);
    ++bits_;
  }
}

void lec_encode(std::span<const std::int64_t> samples, BitStream& out) {
  std::int64_t previous = 0;
  for (std::int64_t sample : samples) {
    MRS_ASSERT(sample >= -kLecMaxMagnitude && sample <= kLecMaxMagnitude, "LEC sample out of range");
    const std::int64_t d = sample - previous;
    previous = sample;
    const unsigned n = lec_group(d);
    out.append(lec_prefix(n), lec_prefix_length(n));
    if (n == 0) continue;
    // Positive residuals are sent as their n low bits; negative ones as the n low bits of d − 1 (the one's
    // complement of |d|), so the top index bit tells the sign.
    const auto index = static_cast<std::uint64_t>(d > 0 ? d : d - 1) & ((std::uint64_t{1} << n) - 1);
    out.append(index, n);
  }
}

std::vector<std::int64_t> lec_decode(const BitStream& in, std::size_t count) {
  std::vector<std::int64_t> out;
  out.reserve(count);
  std::size_t at = 0;
  auto need = [&](std::size_t bits) {
    if (in.size() - at < bits)
      throw InputError("<lec>", fmt::format("bit {}", at), fmt::format("the stream ends before sample {}", out.size()));
  };
  auto read = [&](unsigned bits) {
    need(bits);
    std::uint64_t v = 0;
    for (unsigned i = 0; i < bits; ++i) v = (v << 1) | std::uint64_t{in.bit(at++)};
    return v;
  };
  std::int64_t previous = 0;
  while (out.size() < count) {
    const std::size_t start = at;
    // Prefix: 00, 010, 011, 100, 101, 110 are the short codes; otherwise a run of ones ended by a zero.
    unsigned group = 0;
    const auto first_two = read(2);
    if (first_two == 0b00) {
      group = 0;
    } else {
      const auto third = read(1);
      const auto three = (first_two << 1) | third;
      if (three != 0b111) {
        group = static_cast<unsigned>(three) - 1;  // 010 → 1, …, 110 → 5
      } else {
        unsigned ones = 3;
        while (read(1) == 1) {
          ++ones;
          // Samples within ±2^50 have residuals of at most kLecMaxGroup bits.
          if (ones + 3 > kLecMaxGroup)
            throw InputError("<lec>", fmt::format("bit {}", start), "prefix longer than any group");
        }
        group = ones + 3;
      }
    }
    std::int64_t d = 0;
    if (group > 0) {
      const std::uint64_t index = read(group);
      const bool positive = (index >> (group - 1)) & 1U;
      d = positive ? static_cast<std::int64_t>(index)
                   : static_cast<std::int64_t>(index) - static_cast<std::int64_t>((std::uint64_t{1} << group) - 1);
    }
    const std::int64_t sample = previous + d;
    if (sample < -kLecMaxMagnitude || sample > kLecMaxMagnitude)
      throw InputError("<lec>", fmt::format("bit {}", start), "sample outside LEC's range");
    out.push_back(sample);
    previous = sample;
  }
  return out;
}

bool lec_fits(double x, double resolution) noexcept {
  if (!std::isfinite(x) || !(resolution > 0)) return false;
  return std::abs(x / resolution) <= static_cast<double>(kLecMaxMagnitude);
}

std::vector<std::size_t> deadband(std::span<const double> readings, double epsilon) {
  std::vector<std::size_t> kept;
  const double e = widened_epsilon(epsilon);
  for (std::size_t i = 0; i < readings.size(); ++i)
    if (kept.empty() || !(std::abs(readings[i] - readings[kept.back()]) <= e)) kept.push_back(i);
  return kept;
}

std::vector<PmcSegment> pmc_mr(std::span<const double> readings, double epsilon) {
  std::vector<PmcSegment> out;
  const double width = 2 * widened_epsilon(epsilon);
  double lo = 0;
  double hi = 0;
  for (std::size_t i = 0; i < readings.size(); ++i) {
    const double x = readings[i];
    if (!out.empty() && std::max(hi, x) - std::min(lo, x) <= width) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
      out.back().last = i;
    } else {
      out.push_back({i, i, 0});
      lo = hi = x;
    }
    out.back().value = (lo + hi) / 2;
  }
  return out;
}

}  // namespace mrs::decision
