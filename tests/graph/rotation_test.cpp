// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <set>

#include "mrs/graph/rotation.hpp"

namespace mrs::graph {
namespace {

// The oracle is written from the definition alone: a rotation maps the six unit directions onto themselves and
// keeps the handedness of the frame (x × y = z).
Cell cross(Cell a, Cell b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

TEST(LatticeRotations, AreTwentyFourDistinctProperRotationsWithTheIdentityFirst) {
  const auto rotations = lattice_rotations();
  EXPECT_TRUE(rotations[0].is_identity());
  std::set<std::array<std::array<int, 3>, 3>> distinct;
  for (const Rotation& r : rotations) {
    distinct.insert(r.m);
    const Cell ex = r.apply({1, 0, 0}), ey = r.apply({0, 1, 0}), ez = r.apply({0, 0, 1});
    EXPECT_EQ(manhattan(ex, {}), 1);
    EXPECT_EQ(manhattan(ey, {}), 1);
    EXPECT_EQ(cross(ex, ey), ez) << "a reflection slipped in";
  }
  EXPECT_EQ(distinct.size(), 24U);
}

TEST(LatticeRotations, AreClosedUnderComposition) {
  const auto rotations = lattice_rotations();
  std::set<std::array<std::array<int, 3>, 3>> all;
  for (const Rotation& r : rotations) all.insert(r.m);
  for (const Rotation& a : rotations)
    for (const Rotation& b : rotations) {
      Rotation ab;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          ab.m[i][j] = 0;
          for (int k = 0; k < 3; ++k) ab.m[i][j] += a.m[i][k] * b.m[k][j];
        }
      EXPECT_TRUE(all.contains(ab.m));
      EXPECT_EQ(ab.apply({1, 2, 3}), a.apply(b.apply({1, 2, 3})));
    }
}

TEST(Pose, RotatesThenTranslates) {
  const Rotation quarter_turn_about_z{{{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}}};
  const Pose p{quarter_turn_about_z, {10, 0, 0}};
  EXPECT_EQ(p.apply({1, 0, 0}), (Cell{10, 1, 0}));
  EXPECT_EQ(p.apply({0, 1, 5}), (Cell{9, 0, 5}));
}

}  // namespace
}  // namespace mrs::graph
