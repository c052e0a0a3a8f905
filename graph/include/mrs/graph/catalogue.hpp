#pragma once
/// \file
/// The built-in morphologies (SPEC §7): Roombots (chair, table, cane), M-TRAN (mtran-chair, wall, stroller) and
/// sensing (boat, wheel, snake) scenarios, plus the generator kinds (chain, tree, polycube, polycube-tree).
/// Every morphology is a connected lattice configuration with exactly the asked module count, deterministic.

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

/// Builds kind `name` with exactly `modules` modules. Throws mrs::InputError (source "generate") for an unknown
/// kind or a count outside the kind's range; the message lists what is accepted.
[[nodiscard]] Design make_design(std::string_view name, std::size_t modules, std::uint64_t seed = 1);

}  // namespace mrs::graph
