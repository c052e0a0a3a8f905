// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The lattice embedding families (docs/design/embedding.md, "Lattice designs"), deterministic, for the benchmark
/// (bench/embedding_lattice_bench.cpp) and the tests:
///
/// | family            | pairs | sub                                                   | super                  |
/// answer |
/// |-------------------|-------|-------------------------------------------------------|------------------------|--------|
/// | catalogue         | 24    | chair, table, cane, mtran-chair, wall, stroller at 30, 40 | the same kind at 100, 120
/// | decided by the solvers | | planted-N placed  | 6     | a random connected piece (20–60 %) of the super, same
/// cells, ids shuffled | random polycube of N = 100, 300, 1000 modules with functions | yes | | planted-N rotated | 6
/// | the same, rotated by a random proper rotation and translated | as above | yes | | no-function-N     | 3     | a
/// planted piece in which one function occurs once more than in the super | as above | no | | no-degree-N       | 3 | a
/// planted piece whose hub gets leaves up to one more than the super's largest degree (no cells) | as above | no |

#include <cstdint>
#include <string>
#include <vector>

#include "mrs/graph/design.hpp"

namespace mrs::test_support {

/// One pair of a family; `expected` is "yes", "no" or "" (not known by construction).
struct LatticePair {
  std::string family;
  std::string name;
  graph::Design sub;
  graph::Design super;
  std::string expected;
};

/// The family names, in a fixed order: "catalogue", then for N in 100, 300, 1000: "planted-N-placed",
/// "planted-N-rotated", "no-function-N", "no-degree-N".
[[nodiscard]] std::vector<std::string> lattice_family_names();

/// The pairs of one family (see the table above). Deterministic; throws std::invalid_argument for an unknown name.
[[nodiscard]] std::vector<LatticePair> lattice_family(const std::string& name);

/// `design` with each link replaced by a path of 1-3 new plain modules (seeded), ids shuffled, plus `extra` of the
/// link count as new links between random non-adjacent modules; no cells (an abstract design). The design embeds in
/// it: each module on its copy, each link along its path. The bench's `subdivided` (extra 0) and `subdivided-extra`
/// (extra 0.1) families, and the tests that rebuild their pairs by seed.
[[nodiscard]] graph::Design subdivision(const graph::Design& design, std::uint64_t seed, double extra);

}  // namespace mrs::test_support
