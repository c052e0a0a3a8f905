// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Classic small graphs as abstract designs (no cells, no functions, labels 0..n-1), for hand-written test cases.

#include <cstddef>
#include <string>
#include <vector>

#include "mrs/graph/design.hpp"

namespace mrs::test_support {

[[nodiscard]] graph::Design path_design(std::size_t n);                               ///< P_n: 0-1-...-(n-1)
[[nodiscard]] graph::Design cycle_design(std::size_t n);                              ///< C_n, n >= 3
[[nodiscard]] graph::Design complete_design(std::size_t n);                           ///< K_n
[[nodiscard]] graph::Design complete_bipartite_design(std::size_t a, std::size_t b);  ///< K_{a,b}, sides 0..a-1 and a..
[[nodiscard]] graph::Design grid_design(std::size_t width, std::size_t height);       ///< planar grid, id x + width*y
[[nodiscard]] graph::Design petersen_design();  ///< outer 0..4, inner 5..9, spokes i-(i+5)
/// A star K_{1,k}: centre 0, leaves 1..k.
[[nodiscard]] graph::Design star_design(std::size_t leaves);
/// The same design with functions[i] given to module i (missing entries: no functions).
[[nodiscard]] graph::Design with_functions(const graph::Design& design,
                                           const std::vector<std::vector<std::string>>& functions);

}  // namespace mrs::test_support
