// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Configurations: designs whose modules all sit on distinct lattice cells (docs/design/model.md).

#include <string>
#include <vector>

#include "mrs/graph/design.hpp"

namespace mrs::graph {

/// A design in which every module has a cell. The links are the face-adjacent pairs unless the design gave
/// them explicitly (a spanning tree of a configuration keeps its cells but has fewer links).
class Configuration {
 public:
  Configuration() = default;
  /// Throws mrs::InputError (source `source`, path `modules[i].cell`) if some module has no cell.
  [[nodiscard]] static Configuration from_design(Design design, const std::string& source = "<design>");
  /// A configuration of structural modules labelled 0..n-1 on `cells` (distinct), with face links.
  [[nodiscard]] static Configuration from_cells(std::string name, const std::vector<Cell>& cells);

  [[nodiscard]] const Design& design() const { return design_; }
  [[nodiscard]] std::size_t module_count() const { return design_.module_count(); }
  [[nodiscard]] Cell cell(ModuleId id) const { return *design_.module(id).cell; }
  /// The cells in id order.
  [[nodiscard]] std::vector<Cell> cells() const;
  [[nodiscard]] bool occupied(Cell c) const { return design_.module_at(c).has_value(); }
  [[nodiscard]] std::optional<ModuleId> module_at(Cell c) const { return design_.module_at(c); }

  friend bool operator==(const Configuration&, const Configuration&) = default;

 private:
  explicit Configuration(Design design) : design_(std::move(design)) {}
  Design design_;
};

}  // namespace mrs::graph
