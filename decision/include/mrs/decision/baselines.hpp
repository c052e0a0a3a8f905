// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Storage baselines the thesis' reduction is measured against (docs/design/decision.md), and the bit accounting of
/// every method. Bit accounting, per period of τ slots and β detectors (documented in decision/README.md):
/// - raw: every reading as a 32-bit float: readings · β · 32;
/// - thesis (Algorithm 1): every stored vector as β 32-bit floats plus a weight of bit_width(τ) bits
///   (weights run 1..τ; 7 bits for τ = 100);
/// - LEC (Marcelloni & Vecchio 2008): each detector's readings are quantised to integers at the detector's
///   resolution, and each residual (sample minus the previous sample; the first sample of a period minus 0)
///   costs its prefix code plus its group's index bits; lossless at that resolution;
/// - deadband: per detector, a reading is kept when it differs from the last kept one by more than ε (the first
///   reading of a period is always kept); each kept value costs 32 bits plus a slot index of bit_width(τ − 1);
/// - PMC-MR (Lazaridis & Mehrotra 2003): per detector, maximal runs of readings with max − min ≤ 2ε, each stored
///   as its mid-range (32 bits) plus the slot index where it ends (bit_width(τ − 1) bits); every reading is
///   reconstructed within ε.
/// S-LEC (Liang & Li 2014), which the thesis compares with, has no public encoder and is not invented here.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace mrs::decision {

/// Bits of one 32-bit float per stored value.
inline constexpr std::uint64_t kValueBits = 32;

/// Largest |sample| that LEC accepts: 2^50 (residuals then need at most 52 index bits).
inline constexpr std::int64_t kLecMaxMagnitude = std::int64_t{1} << 50;
/// The widest group a residual of samples within ±kLecMaxMagnitude can have.
inline constexpr unsigned kLecMaxGroup = 52;

/// Bit length of |residual| (0 for 0): LEC's group n.
[[nodiscard]] constexpr unsigned lec_group(std::int64_t residual) noexcept {
  const auto magnitude = static_cast<std::uint64_t>(residual < 0 ? -residual : residual);
  return static_cast<unsigned>(std::bit_width(magnitude));
}

/// Length of the prefix code of group n: the JPEG DC table of Marcelloni & Vecchio's Table 1
/// (00, 010, 011, 100, 101, 110, 1110, 11110, …, 111111111110 for n = 0..14), extended past 14 by the same
/// rule (n − 3 ones and a zero) for the wider residuals of high-resolution readings.
[[nodiscard]] constexpr unsigned lec_prefix_length(unsigned group) noexcept {
  return group == 0 ? 2 : (group <= 5 ? 3 : group - 2);
}

/// Bits LEC spends on one residual: prefix plus index. O(1).
[[nodiscard]] constexpr std::uint64_t lec_residual_bits(std::int64_t residual) noexcept {
  const unsigned n = lec_group(residual);
  return lec_prefix_length(n) + n;
}

/// A growable bit string, most significant bit first within each appended field.
class BitStream {
 public:
  /// Appends the low `count` bits of `value` (count ≤ 64), most significant first.
  void append(std::uint64_t value, unsigned count);
  /// Bit i (0-based). Precondition: i < size().
  [[nodiscard]] bool bit(std::size_t i) const { return (words_[i / 64] >> (63 - i % 64)) & 1U; }
  /// Number of bits.
  [[nodiscard]] std::size_t size() const noexcept { return bits_; }
  /// The packed words (bit 0 is the top bit of word 0).
  [[nodiscard]] const std::vector<std::uint64_t>& words() const noexcept { return words_; }
  friend bool operator==(const BitStream&, const BitStream&) = default;

 private:
  std::vector<std::uint64_t> words_;
  std::size_t bits_ = 0;
};

/// LEC encoder: appends the codes of `samples` (residuals against the previous sample, the first against 0).
/// Precondition: |sample| ≤ kLecMaxMagnitude. Output size is the sum of lec_residual_bits. O(samples).
void lec_encode(std::span<const std::int64_t> samples, BitStream& out);

/// LEC decoder: reads `count` samples from the start of `in`. Bit-exact inverse of lec_encode. Throws
/// mrs::InputError (source "<lec>", position "bit N") if the stream ends early or holds an impossible code.
[[nodiscard]] std::vector<std::int64_t> lec_decode(const BitStream& in, std::size_t count);

/// Quantises a reading at a resolution: round(x / resolution), halves to even. Precondition: the result fits
/// kLecMaxMagnitude (lec_fits). O(1).
[[nodiscard]] inline std::int64_t lec_quantise(double x, double resolution) noexcept {
  // Adding and removing 1.5·2^52 rounds any |v| < 2^51 to the nearest integer, halves to even, without a call
  // into libm: this sits in the pipeline's per-reading loop.
  constexpr double kRound = 0x1.8p52;
  const double v = x / resolution;
  return static_cast<std::int64_t>((v + kRound) - kRound);
}
/// Whether x is finite and quantises within ±kLecMaxMagnitude at `resolution`.
[[nodiscard]] bool lec_fits(double x, double resolution) noexcept;

/// Deadband filter over one detector's readings: indices of the kept readings (the first always; then each
/// reading differing from the last kept one by more than ε, widened by the relative tolerance). O(n).
[[nodiscard]] std::vector<std::size_t> deadband(std::span<const double> readings, double epsilon);

/// One PMC-MR segment: readings [first, last] are represented by `value` = (max + min) / 2.
struct PmcSegment {
  std::size_t first = 0;
  std::size_t last = 0;
  double value = 0;
};

/// PMC-MR over one detector's readings: greedy maximal segments with max − min ≤ 2ε (widened). O(n).
[[nodiscard]] std::vector<PmcSegment> pmc_mr(std::span<const double> readings, double epsilon);

/// Bits of every method over one period (see the file comment for the accounting).
struct MethodBits {
  std::uint64_t raw = 0;
  std::uint64_t thesis = 0;
  std::uint64_t lec = 0;
  std::uint64_t deadband = 0;
  std::uint64_t pmc_mr = 0;
  MethodBits& operator+=(const MethodBits& o) noexcept {
    raw += o.raw, thesis += o.thesis, lec += o.lec, deadband += o.deadband, pmc_mr += o.pmc_mr;
    return *this;
  }
  friend bool operator==(const MethodBits&, const MethodBits&) = default;
};

/// Bits of a weight 1..τ: bit_width(τ).
[[nodiscard]] constexpr std::uint64_t weight_bits(std::size_t period) noexcept { return std::bit_width(period); }
/// Bits of a slot index 0..τ−1: bit_width(τ − 1).
[[nodiscard]] constexpr std::uint64_t index_bits(std::size_t period) noexcept {
  return period <= 1 ? 0 : std::bit_width(period - 1);
}

}  // namespace mrs::decision
