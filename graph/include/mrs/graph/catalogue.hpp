// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The built-in morphologies (docs/design/model.md): Roombots (chair, table, cane), M-TRAN (mtran-chair, wall,
/// stroller) and sensing (boat, wheel, snake) scenarios, plus the generator kinds (chain, tree, polycube,
/// polycube-tree). Every morphology is a connected lattice configuration with exactly the asked module count,
/// deterministic (the seed is ignored), for every count in 10..10000; modules are labelled 0..n-1, the design is named
/// after the kind, cells start at (0, 0, 0), z is up and the front faces +x / +y (the direction `mrs render` looks
/// from).
///
/// | kind        | shape                                                    | where its functions go                 |
/// |-------------|----------------------------------------------------------|----------------------------------------|
/// | chair       | four legs, a seat slab, a backrest on the y = 0 edge     | `sense`: the seat; `grip`: the backrest's
/// top | | table       | a top slab on four legs                                  | `sense`: the top's centre; `grip`:
/// its long edges | | cane        | a shaft, a handle arm with a crook hanging from its end  | `sense`: the tip;
/// `grip`: the handle    | | mtran-chair | the chair's geometry                                     | `wheel`: the
/// feet; `sense`: top of the backrest; `grip`: its top edge | | wall        | a vertical slab in the x-z plane |
/// `wheel`: the bottom row; `sense`: the top corners; `grip`: the top edge | | stroller    | a chassis on four wheel
/// discs, a basket, a handle        | `wheel`: the wheels; `grip`: the handle; `sense`: two front corners | | boat | an
/// open hull tapering to a bow at +x, a mast with a sail | `sense`: the bow; `propel`: the stern; `wheel`: the bottom |
/// | wheel       | a rim, four spokes and a hub in the x-z plane            | `sense`/`propel`: the hub; `wheel`: the
/// rim | | snake       | a body winding along +x, a head at the front             | `sense`: the head's front;
/// `propel`: the tail; `wheel`: the belly |
///
/// Functions are hardware (docs/design/model.md): the morphologies of one scenario at one count carry the same multiset
/// of functions, a budget that depends only on the scenario and the count (Roombots: sense 1, grip max(2, n/15);
/// M-TRAN: wheel 4·max(1, n/40), sense 2, grip max(2, n/25); sensing: sense max(1, n/100), propel max(1, n/50), wheel
/// max(4, n/5)), handed out to the cells each shape prefers, one function per module. Every morphology keeps its
/// proportions as the count grows (the ratio of its two longest sides stays within a factor 3 from 10 to 1000 modules;
/// the cane's shaft : arm is 3 : 1 at every count). Shapes are recognisable from about 30 modules (stroller and wheel
/// from about 50); thickness (legs, slabs, walls, wheel width) grows with the count, so large robots are solid rather
/// than one module thin.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "mrs/graph/design.hpp"

namespace mrs::graph {

/// What the catalogue knows of one kind.
struct CatalogueEntry {
  std::string_view name;         ///< as given to `mrs generate`
  std::string_view scenario;     ///< "roombots", "mtran", "sensing" or "generator"
  std::size_t min_modules;       ///< smallest supported count
  std::size_t max_modules;       ///< largest supported count
  bool seeded;                   ///< whether the seed changes the result
  std::string_view description;  ///< one line for --help and the README
};

/// Every kind, in a fixed order.
[[nodiscard]] std::span<const CatalogueEntry> catalogue();
/// The entry for `name`, if it exists.
[[nodiscard]] std::optional<CatalogueEntry> find_kind(std::string_view name);

/// Builds kind `name` with exactly `modules` modules. Throws mrs::InputError (source "generate", empty position)
/// for an unknown kind or a count outside the kind's range; the message lists every kind with its range.
/// Generator kinds: "chain" (cells along +x), "tree" (random_tree with max degree 4, no cells), "polycube",
/// "polycube-tree", 1..100000 modules, seeded. Complexity: O(n log n) for the morphologies (a few dozen trial
/// shapes of at most n cells are built while fitting the dimensions).
[[nodiscard]] Design make_design(std::string_view name, std::size_t modules, std::uint64_t seed = 1);

}  // namespace mrs::graph
