#pragma once
/// \file
/// Storage reduction, thesis Algorithm 1 with the Sim function of Eq. 3.1. Each new reading vector is compared
/// with the **last stored** vector (as in the thesis' worked example; Algorithm 1's "V_{t−1}" is a misprint):
/// similar vectors are merged into it by raising its weight, others are stored with weight 1. Invariants:
/// the weights sum to the number of readings offered, and every merged reading lies within ε (up to the
/// relative tolerance) of the vector that represents it.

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
  /// merged into the last stored vector. Precondition: reading.size() == detectors(). O(β).
  bool push(std::span<const double> reading) {
    const std::size_t beta = epsilon_.size();
    if (!weights_.empty()) {
      const double* last = values_.data() + values_.size() - beta;
      bool same = true;
      for (std::size_t k = 0; k < beta; ++k) {
        const double d = reading[k] - last[k];
        same &= (d <= epsilon_[k]) & (-d <= epsilon_[k]);
      }
      if (same) {
        ++weights_.back();
        return false;
      }
    }
    values_.insert(values_.end(), reading.begin(), reading.end());
    weights_.push_back(1);
    return true;
  }

  /// β.
  [[nodiscard]] std::size_t detectors() const noexcept { return epsilon_.size(); }
  /// Number of stored vectors.
  [[nodiscard]] std::size_t stored() const noexcept { return weights_.size(); }
  /// The i-th stored vector (β values). Precondition: i < stored().
  [[nodiscard]] std::span<const double> vector(std::size_t i) const {
    return {values_.data() + i * epsilon_.size(), epsilon_.size()};
  }
  /// Weight of the i-th stored vector: how many readings it stands for. Precondition: i < stored().
  [[nodiscard]] std::uint64_t weight(std::size_t i) const { return weights_[i]; }
  /// All weights, in storage order.
  [[nodiscard]] std::span<const std::uint64_t> weights() const noexcept { return weights_; }
  /// Allocates room for `vectors` stored vectors up front (e.g. τ), so that pushing allocates nothing more.
  void reserve(std::size_t vectors) {
    values_.reserve(vectors * epsilon_.size());
    weights_.reserve(vectors);
  }
  /// Forgets the stored vectors (a new period starts) but keeps the memory.
  void clear() noexcept {
    values_.clear();
    weights_.clear();
  }
  /// Bytes allocated for stored vectors and weights (what a memory bound is checked against).
  [[nodiscard]] std::size_t capacity_bytes() const noexcept {
    return values_.capacity() * sizeof(double) + weights_.capacity() * sizeof(std::uint64_t);
  }

private:
  std::vector<double> epsilon_;  // widened
  std::vector<double> values_;   // stored vectors, row-major
  std::vector<std::uint64_t> weights_;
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
