// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Storage reduction, thesis Algorithm 1 with the Sim function of Eq. 3.1. Each new reading vector is compared
/// with the **last stored** vector (as in the thesis' worked example; Algorithm 1's "V_{t−1}" is a misprint):
/// similar vectors are merged into it by raising its weight, others are stored with weight 1. Invariants:
/// the weights sum to the number of readings offered, and every merged reading lies within ε (up to the
/// relative tolerance) of the vector that represents it.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace mrs::decision {

/// ε widened by the relative tolerance kRelativeTolerance, so that decimal differences such as 1.1 − 0.9 = 0.2
/// count as equal to ε = 0.2 although in binary they come out 0.20000000000000007.
[[nodiscard]] double widened_epsilon(double epsilon) noexcept;

/// Sim(V, W) of Eq. 3.1: true iff |v_k − w_k| ≤ ε_k for every detector k (with ε_k widened as above).
/// Precondition: v, w and epsilon have the same size. Complexity O(β).
[[nodiscard]] bool similar(std::span<const double> v, std::span<const double> w, std::span<const double> epsilon);

/// Algorithm 1, streaming: one slot at a time. Memory is the stored vectors only (β doubles and a weight each),
/// and clear() keeps it allocated, so a long stream cut into periods allocates once.
class Reducer {
 public:
  /// \param epsilon the thresholds ε_k ≥ 0, one per detector (β = epsilon.size() ≥ 1).
  explicit Reducer(std::vector<double> epsilon);

  /// Offers the reading vector of the next slot. Returns true if it was stored (weight 1), false if it was
  /// merged into the last stored vector. Precondition: reading.size() == detectors(). Amortised O(β).
  bool push(std::span<const double> reading) { return push_rows(reading) == 1; }

  /// Offers the reading vectors of the next slots at once (row-major, β values per slot): the same as pushing
  /// them one by one, faster. Returns how many were stored. Precondition: rows.size() is a multiple of β.
  /// O(rows.size()).
  std::size_t push_rows(std::span<const double> rows) {
    // The hot loop of the pipeline: one copy compiled for each common small β.
    switch (epsilon_.size()) {
      case 1:
        return push_fixed<1>(rows.data(), rows.size());
      case 2:
        return push_fixed<2>(rows.data(), rows.size() / 2);
      case 3:
        return push_fixed<3>(rows.data(), rows.size() / 3);
      case 4:
        return push_fixed<4>(rows.data(), rows.size() / 4);
      default:
        return push_fixed<0>(rows.data(), rows.size() / epsilon_.size());
    }
  }

  /// β.
  [[nodiscard]] std::size_t detectors() const noexcept { return epsilon_.size(); }
  /// Number of stored vectors.
  [[nodiscard]] std::size_t stored() const noexcept { return stored_; }
  /// The i-th stored vector (β values). Precondition: i < stored().
  [[nodiscard]] std::span<const double> vector(std::size_t i) const {
    return {values_.data() + i * epsilon_.size(), epsilon_.size()};
  }
  /// Weight of the i-th stored vector: how many readings it stands for. Precondition: i < stored().
  [[nodiscard]] std::uint64_t weight(std::size_t i) const { return weights_[i]; }
  /// All weights, in storage order.
  [[nodiscard]] std::span<const std::uint64_t> weights() const noexcept { return {weights_.data(), stored_}; }
  /// Makes room for `vectors` stored vectors up front (e.g. τ), so that a period of at most that many readings
  /// allocates nothing.
  void reserve(std::size_t vectors) {
    if (vectors > capacity_) grow(vectors);
  }
  /// Forgets the stored vectors (a new period starts) but keeps the memory.
  void clear() noexcept { stored_ = 0; }
  /// Bytes allocated for stored vectors and weights (what a memory bound is checked against).
  [[nodiscard]] std::size_t capacity_bytes() const noexcept {
    return values_.capacity() * sizeof(double) + weights_.capacity() * sizeof(std::uint64_t);
  }

 private:
  std::vector<double> epsilon_;  // widened
  std::vector<double> values_;   // capacity_ rows of β values; the first stored_ rows are the stored vectors
  std::vector<std::uint64_t> weights_;
  std::size_t stored_ = 0;
  std::size_t capacity_ = 0;

  // push_rows for β = B (B = 0: any β). Each reading is written into the next free row and Sim's answer only
  // decides whether that row is kept, so there is no branch on it to mispredict; for a fixed B the last stored
  // vector also stays in registers.
  template <std::size_t B>
  std::size_t push_fixed(const double* rows, std::size_t slots) {
    const std::size_t beta = B == 0 ? epsilon_.size() : B;
    if (slots == 0) return 0;
    std::size_t n = stored_;  // a local: stores through weights_ could otherwise alias it
    if (n + slots > capacity_) grow(std::max({n + slots, 2 * capacity_, std::size_t{16}}));
    double* values = values_.data();
    std::uint64_t* weights = weights_.data();
    const double* eps = epsilon_.data();
    std::size_t t = 0;
    if (n == 0) {
      for (std::size_t k = 0; k < beta; ++k) values[k] = rows[k];
      weights[0] = 1;
      n = 1;
      t = 1;
    }
    const std::size_t before = n;
    if constexpr (B > 0) {
      std::array<double, B> last{};
      std::array<double, B> e{};
      for (std::size_t k = 0; k < B; ++k) last[k] = values[(n - 1) * B + k], e[k] = eps[k];
      for (; t < slots; ++t) {
        const double* x = rows + t * B;
        double* candidate = values + n * B;
        unsigned same = 1;  // an unsigned, combined with &, so that Sim compiles without branches
        for (std::size_t k = 0; k < B; ++k) {
          candidate[k] = x[k];
          same &= unsigned{std::abs(x[k] - last[k]) <= e[k]};
        }
        for (std::size_t k = 0; k < B; ++k) last[k] = same ? last[k] : x[k];
        weights[n] = 1;
        weights[n - 1] += same ? 1 : 0;
        n += same ? 0 : 1;
      }
    } else {
      for (; t < slots; ++t) {
        const double* x = rows + t * beta;
        double* candidate = values + n * beta;
        const double* last = candidate - beta;
        unsigned same = 1;
        for (std::size_t k = 0; k < beta; ++k) same &= unsigned{std::abs(x[k] - last[k]) <= eps[k]};
        for (std::size_t k = 0; k < beta; ++k) candidate[k] = x[k];
        weights[n] = 1;
        weights[n - 1] += same ? 1 : 0;
        n += same ? 0 : 1;
      }
    }
    const std::size_t added = n - before + (stored_ == 0 ? 1 : 0);
    stored_ = n;
    return added;
  }

  void grow(std::size_t rows) {
    values_.resize(rows * epsilon_.size());
    weights_.resize(rows);
    capacity_ = rows;
  }
};

/// The result of batch reduction: the stored vectors and their weights.
struct Reduction {
  std::size_t detectors = 0;           ///< β
  std::vector<double> values;          ///< stored vectors, row-major (stored × β)
  std::vector<std::uint64_t> weights;  ///< one per stored vector; they sum to the number of readings

  /// Number of stored vectors.
  [[nodiscard]] std::size_t stored() const noexcept { return weights.size(); }
  /// The i-th stored vector.
  [[nodiscard]] std::span<const double> vector(std::size_t i) const {
    return {values.data() + i * detectors, detectors};
  }
};

/// Algorithm 1 over a whole block of readings (row-major, one row of β values per slot), as one period.
/// Precondition: rows.size() is a multiple of epsilon.size() ≥ 1. Complexity O(rows.size()).
[[nodiscard]] Reduction reduce(std::span<const double> rows, std::span<const double> epsilon);

}  // namespace mrs::decision
