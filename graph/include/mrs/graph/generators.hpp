#pragma once
/// \file
/// Seeded generators of designs for tests and benchmarks (SPEC §7), 2 to 4000 modules and beyond.
/// Every generator is deterministic for its arguments and returns exactly the asked module count.

#include <cstdint>

#include "mrs/graph/design.hpp"

namespace mrs::graph {

/// A path of `modules` modules along +x (cells (0,0,0) .. (n-1,0,0)), labelled 0..n-1. Precondition n >= 1.
[[nodiscard]] Design chain(std::size_t modules);

/// A uniformly grown random tree: module i > 0 attaches to a random earlier module whose degree is still below
/// `max_degree`. Abstract (no cells), labelled 0..n-1. Preconditions: n >= 1, max_degree >= 2 (or n <= 2).
[[nodiscard]] Design random_tree(std::size_t modules, std::size_t max_degree, std::uint64_t seed);

/// A random connected polycube: starts at the origin and repeatedly fills a uniformly chosen empty cell
/// face-adjacent to the shape (Eden growth), links = face adjacency. O(n) expected. Precondition n >= 1.
[[nodiscard]] Design random_polycube(std::size_t modules, std::uint64_t seed);

/// A random spanning tree of a random polycube: a lattice-based tree (cells kept, explicit links).
[[nodiscard]] Design random_polycube_tree(std::size_t modules, std::uint64_t seed);

}  // namespace mrs::graph
