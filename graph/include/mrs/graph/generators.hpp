// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Seeded generators of designs for tests and benchmarks (docs/design/model.md), 2 to 4000 modules and beyond. Every
/// generator is deterministic for its arguments and returns exactly the asked module count.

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

/// A tree with exactly `m1` modules that embeds in `super` by construction (a yes-instance of
/// docs/design/embedding.md): a random connected piece of about 1.3·m1 modules grown along super's links (a tree),
/// random degree-2 modules suppressed (a path of two links becomes one: a topological minor), leaves trimmed until m1
/// remain, ids shuffled. Abstract (no cells), name "contraction". Precondition super connected; throws mrs::InputError
/// (source "contraction", key "sub_modules") when the piece grown has fewer than m1 modules.
[[nodiscard]] Design random_contraction(const Design& super, std::size_t m1, std::uint64_t seed);

}  // namespace mrs::graph
