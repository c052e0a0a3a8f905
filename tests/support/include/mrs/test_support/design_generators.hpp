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
#include <utility>
#include <vector>

#include <rapidcheck.h>

#include "mrs/graph/design.hpp"

namespace mrs::test_support {

/// The function names used by the generators.
inline const std::vector<std::string> kTestFunctions{"grip", "sense", "wheel"};

/// Where a generator's random choices come from. Every generator below is written once over a Choices, and
/// runs either on a seeded engine (EngineChoices: fixed-seed loops and fuzzers) or on rapidcheck's own picks
/// (RapidcheckChoices: properties, so that a counterexample shrinks the structure itself rather than a seed
/// whose neighbours are unrelated inputs).
class Choices {
 public:
  virtual ~Choices() = default;
  /// A value in [low, high] (inclusive), low <= high; shrinks towards low.
  virtual std::size_t uniform(std::size_t low, std::size_t high) = 0;
  /// True with probability p; shrinks towards false.
  virtual bool coin(double p) = 0;
};

/// Choices drawn from a seeded engine through core/random.hpp (the same numbers with every standard library).
class EngineChoices final : public Choices {
 public:
  explicit EngineChoices(std::mt19937_64& rng) : rng_(rng) {}
  std::size_t uniform(std::size_t low, std::size_t high) override;
  bool coin(double p) override;

 private:
  std::mt19937_64& rng_;
};

/// Choices that are rapidcheck picks (rc::gen::inRange at the nominal size, so uniform over the whole range as
/// the engine's): usable only inside a property or rc::gen::exec, where each pick is a shrinkable value of the
/// generated case.
class RapidcheckChoices final : public Choices {
 public:
  std::size_t uniform(std::size_t low, std::size_t high) override;
  bool coin(double p) override;
};

/// A uniformly grown random tree on n >= 1 modules (module i > 0 joins a random earlier one), labelled 0..n-1.
[[nodiscard]] graph::Design random_tree_design(std::mt19937_64& rng, std::size_t n);
[[nodiscard]] graph::Design random_tree_design(Choices& choices, std::size_t n);  ///< the same over any Choices

/// A random sparse graph on n >= 1 modules: a random forest-or-tree backbone plus `extra_links` random links
/// (fewer when the graph fills up). It may be disconnected when `connected` is false.
[[nodiscard]] graph::Design random_sparse_design(std::mt19937_64& rng, std::size_t n, std::size_t extra_links,
                                                 bool connected = true);

/// A random connected polycube of n >= 1 cells (Eden growth in 3D, or in the plane when `planar`), links = face
/// adjacency.
[[nodiscard]] graph::Design random_polycube_design(std::mt19937_64& rng, std::size_t n, bool planar = false);
[[nodiscard]] graph::Design random_polycube_design(Choices& choices, std::size_t n, bool planar = false);

/// A random spanning tree of a connected design: Kruskal over its links in a random order (Fisher–Yates over
/// `choices`). Modules (cells, functions, labels) are kept; the links are a subset of the design's.
[[nodiscard]] graph::Design random_spanning_tree(const graph::Design& design, Choices& choices);

/// The same design with each module given each function of kTestFunctions with probability p.
[[nodiscard]] graph::Design with_random_functions(const graph::Design& design, std::mt19937_64& rng, double p);
[[nodiscard]] graph::Design with_random_functions(const graph::Design& design, Choices& choices, double p);

/// The same design with module i moved to position permutation[i] (labels move with their modules, so the
/// design is the same labelled graph with another internal order). Precondition: a permutation of 0..n-1.
[[nodiscard]] graph::Design permuted(const graph::Design& design, const std::vector<std::size_t>& permutation);

/// A uniformly random permutation of 0..n-1.
[[nodiscard]] std::vector<std::size_t> random_permutation(std::mt19937_64& rng, std::size_t n);
[[nodiscard]] std::vector<std::size_t> random_permutation(Choices& choices, std::size_t n);

/// A design that embeds in `super` by construction (delete modules and links, suppress degree-2 modules,
/// drop functions), then permuted; at most max_modules modules (>= 1). Its answer still comes from solvers.
[[nodiscard]] graph::Design random_minor_of(const graph::Design& super, std::mt19937_64& rng, std::size_t max_modules);
[[nodiscard]] graph::Design random_minor_of(const graph::Design& super, Choices& choices, std::size_t max_modules);

/// A pair of designs for embedding tests.
struct DesignPair {
  graph::Design sub;
  graph::Design super;
  std::string family;  ///< which generator made it, for messages
};

/// A random small pair: sub <= max_sub and super <= max_super modules, drawn from trees, polycubes and sparse
/// graphs, about half of them with sub built as a minor of super (so both answers are frequent).
[[nodiscard]] DesignPair random_design_pair(std::mt19937_64& rng, std::size_t max_sub, std::size_t max_super);
[[nodiscard]] DesignPair random_design_pair(Choices& choices, std::size_t max_sub, std::size_t max_super);

/// Prints both designs (rapidcheck shows counterexamples with it).
std::ostream& operator<<(std::ostream& out, const DesignPair& pair);

/// A one-line description of a design (module count, functions, links) for failure messages.
[[nodiscard]] std::string describe(const graph::Design& design);

/// rapidcheck: a small design of 1..max_modules modules from any family, with functions.
[[nodiscard]] rc::Gen<graph::Design> gen_small_design(std::size_t max_modules);
/// rapidcheck: a pair as random_design_pair.
[[nodiscard]] rc::Gen<DesignPair> gen_design_pair(std::size_t max_sub, std::size_t max_super);
/// rapidcheck: a polycube of exactly n >= 1 cells as random_polycube_design (each growth step a pick, so a
/// counterexample shrinks towards a straight bar).
[[nodiscard]] rc::Gen<graph::Design> gen_polycube_design(std::size_t n, bool planar = false);
/// rapidcheck: a permutation of 0..n-1 as random_permutation (Fisher–Yates over rapidcheck picks; a
/// counterexample shrinks towards the permutation whose every pick is 0).
[[nodiscard]] rc::Gen<std::vector<std::size_t>> gen_permutation(std::size_t n);
/// rapidcheck: `design` with its modules stored in a random order (permuted by gen_permutation), returned with
/// the permutation: module i of `design` is module permutation[i] of the result.
[[nodiscard]] rc::Gen<std::pair<graph::Design, std::vector<std::size_t>>> gen_permuted(graph::Design design);

}  // namespace mrs::test_support
