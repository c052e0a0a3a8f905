// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The 24 proper rotations of the cubic lattice (signed permutation matrices of determinant +1) and placements
/// (a rotation, then a translation) that map cells of one configuration onto another. Used by the embedding's
/// placement stage and by the planner's goal placement (docs/design/embedding.md, docs/design/planning.md).

#include <array>
#include <span>

#include "mrs/graph/cell.hpp"

namespace mrs::graph {

/// A proper rotation of the lattice: a 3×3 integer matrix with one ±1 per row and column and determinant +1.
struct Rotation {
  std::array<std::array<int, 3>, 3> m{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

  /// The rotated cell R·c.
  [[nodiscard]] constexpr Cell apply(Cell c) const {
    return {m[0][0] * c.x + m[0][1] * c.y + m[0][2] * c.z, m[1][0] * c.x + m[1][1] * c.y + m[1][2] * c.z,
            m[2][0] * c.x + m[2][1] * c.y + m[2][2] * c.z};
  }
  [[nodiscard]] constexpr bool is_identity() const { return *this == Rotation{}; }
  friend constexpr bool operator==(const Rotation&, const Rotation&) = default;
};

/// The 24 proper lattice rotations, the identity first, in a fixed order (the same on every platform).
[[nodiscard]] std::span<const Rotation, 24> lattice_rotations();

/// A pose of a shape on the lattice, a rigid motion: cell c goes to rotation·c + translation. (How planning places
/// a goal, as given, by overlap or best, is planning::Placement; the pose it chooses is one of these.)
struct Pose {
  Rotation rotation;
  Cell translation;

  [[nodiscard]] constexpr Cell apply(Cell c) const { return rotation.apply(c) + translation; }
  friend constexpr bool operator==(const Pose&, const Pose&) = default;
};

}  // namespace mrs::graph
