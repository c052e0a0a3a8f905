// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Random small designs for property tests and fuzzing: trees, polycube graphs, sparse general graphs, all with
/// optional functions, and pairs of designs for embedding tests. Plain functions of a std::mt19937_64 (for fixed-
/// seed loops and fuzzers; the choices go through core/random.hpp, so a seed means the same design with every
/// standard library) plus rapidcheck generators that make the same choices as rapidcheck picks (for properties:
/// a counterexample shrinks to fewer modules, a simpler family and fewer functions).

#include <cstdint>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include <rapidcheck.h>

#include "mrs/graph/design.hpp"

namespace mrs::test_support {

/// The function names used by the generators.
inline const std::vector<std::string> kTestFunctions{"grip", "sense", "wheel"};

/// A uniformly grown random tree on n >= 1 modules (module i > 0 joins a random earlier one), labelled 0..n-1.
[[nodiscard]] graph::Design random_tree_design(std::mt19937_64& rng, std::size_t n);

/// A random sparse graph on n >= 1 modules: a random forest-or-tree backbone plus `extra_links` random links
/// (fewer when the graph fills up). It may be disconnected when `connected` is false.
[[nodiscard]] graph::Design random_sparse_design(std::mt19937_64& rng, std::size_t n, std::size_t extra_links,
                                                 bool connected = true);

/// A random connected polycube of n >= 1 cells (Eden growth in 3D, or in the plane when `planar`), links = face
/// adjacency.
[[nodiscard]] graph::Design random_polycube_design(std::mt19937_64& rng, std::size_t n, bool planar = false);

/// The same design with each module given each function of kTestFunctions with probability p.
[[nodiscard]] graph::Design with_random_functions(const graph::Design& design, std::mt19937_64& rng, double p);

/// The same design with module i moved to position permutation[i] (labels move with their modules, so the
/// design is the same labelled graph with another internal order). Precondition: a permutation of 0..n-1.
[[nodiscard]] graph::Design permuted(const graph::Design& design, const std::vector<std::size_t>& permutation);

/// A uniformly random permutation of 0..n-1.
[[nodiscard]] std::vector<std::size_t> random_permutation(std::mt19937_64& rng, std::size_t n);

/// A design that embeds in `super` by construction (delete modules and links, suppress degree-2 modules,
/// drop functions), then permuted; at most max_modules modules (>= 1). Its answer still comes from solvers.
[[nodiscard]] graph::Design random_minor_of(const graph::Design& super, std::mt19937_64& rng, std::size_t max_modules);

/// A pair of designs for embedding tests.
struct DesignPair {
  graph::Design sub;
  graph::Design super;
  std::string family;  ///< which generator made it, for messages
};

/// A random small pair: sub <= max_sub and super <= max_super modules, drawn from trees, polycubes and sparse
/// graphs, about half of them with sub built as a minor of super (so both answers are frequent).
[[nodiscard]] DesignPair random_design_pair(std::mt19937_64& rng, std::size_t max_sub, std::size_t max_super);

/// Prints both designs (rapidcheck shows counterexamples with it).
std::ostream& operator<<(std::ostream& out, const DesignPair& pair);

/// A one-line description of a design (module count, functions, links) for failure messages.
[[nodiscard]] std::string describe(const graph::Design& design);

/// rapidcheck: a small design of 1..max_modules modules from any family, with functions.
[[nodiscard]] rc::Gen<graph::Design> gen_small_design(std::size_t max_modules);
/// rapidcheck: a pair as random_design_pair.
[[nodiscard]] rc::Gen<DesignPair> gen_design_pair(std::size_t max_sub, std::size_t max_super);

}  // namespace mrs::test_support
