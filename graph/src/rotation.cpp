// SPDX-License-Identifier: BSD-3-Clause
// The 24 proper rotations, enumerated as the signed permutation matrices of determinant +1 (Eigen computes the
// determinant), sorted so that the identity comes first and the order never depends on the platform.
#include "mrs/graph/rotation.hpp"

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <vector>

namespace mrs::graph {
namespace {

std::array<Rotation, 24> enumerate_rotations() {
  std::vector<Rotation> found;
  std::array<int, 3> permutation{0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3i matrix = Eigen::Matrix3i::Zero();
      for (int row = 0; row < 3; ++row) matrix(row, permutation[row]) = (signs >> row & 1) != 0 ? -1 : 1;
      if (matrix.cast<double>().determinant() < 0.5) continue;
      Rotation rotation;
      for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) rotation.m[row][col] = matrix(row, col);
      found.push_back(rotation);
    }
  } while (std::next_permutation(permutation.begin(), permutation.end()));
  // Identity first, the rest in lexicographic order of their entries (descending, so +1 before -1).
  std::sort(found.begin(), found.end(), [](const Rotation& a, const Rotation& b) { return a.m > b.m; });
  std::array<Rotation, 24> rotations{};
  std::copy(found.begin(), found.end(), rotations.begin());
  return rotations;
}

}  // namespace

std::span<const Rotation, 24> lattice_rotations() {
  static const std::array<Rotation, 24> rotations = enumerate_rotations();
  return rotations;
}

}  // namespace mrs::graph
