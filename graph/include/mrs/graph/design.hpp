// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Designs: labelled undirected simple graphs of modules and links (thesis Def. 2, docs/design/model.md).

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mrs/graph/cell.hpp"
#include "mrs/graph/module.hpp"

namespace mrs::graph {

/// An undirected link, stored with a < b.
struct Link {
  ModuleId a;
  ModuleId b;
  friend constexpr auto operator<=>(const Link&, const Link&) = default;
};

/// A design G(M, L): modules with dense ids 0..n-1 and a simple undirected link set. Immutable once built, so
/// every query is a plain read. Designs are either abstract (links given, cells optional) or lattice-based (every
/// module has a cell; the links are then the face-adjacent pairs unless given).
///
/// Invariants (checked by the constructors with MRS_ASSERT; the file reader reports them as InputError first):
/// labels are unique; cells, where present, are distinct; links join two different existing modules, appear once,
/// and join face-adjacent cells when both ends have cells.
class Design {
 public:
  Design() = default;

  /// A design with explicit links. Complexity O(n + m log m).
  [[nodiscard]] static Design with_links(std::string name, std::vector<Module> modules, std::vector<Link> links);
  /// A lattice design whose links are exactly the face-adjacent pairs. Every module must have a cell. O(n).
  [[nodiscard]] static Design with_face_links(std::string name, std::vector<Module> modules);

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] std::size_t module_count() const { return modules_.size(); }
  [[nodiscard]] std::size_t link_count() const { return links_.size(); }
  [[nodiscard]] bool empty() const { return modules_.empty(); }

  [[nodiscard]] const Module& module(ModuleId id) const { return modules_[id.index()]; }
  [[nodiscard]] std::span<const Module> modules() const { return modules_; }
  /// All ids 0..n-1 in order, for range-for.
  [[nodiscard]] std::vector<ModuleId> ids() const;
  /// The links, sorted, each with a < b.
  [[nodiscard]] std::span<const Link> links() const { return links_; }
  /// The neighbours of `id`, sorted by id.
  [[nodiscard]] std::span<const ModuleId> neighbours(ModuleId id) const {
    return {adjacency_.data() + offsets_[id.index()], adjacency_.data() + offsets_[id.index() + 1]};
  }
  [[nodiscard]] std::size_t degree(ModuleId id) const { return offsets_[id.index() + 1] - offsets_[id.index()]; }
  /// O(log degree).
  [[nodiscard]] bool has_link(ModuleId a, ModuleId b) const;

  /// The module with this label, if any. O(1) expected.
  [[nodiscard]] std::optional<ModuleId> find(const ModuleLabel& label) const;
  /// True when every module has a cell (the design is a configuration).
  [[nodiscard]] bool has_cells() const { return cell_count_ == modules_.size(); }
  /// The module on `cell`, if any. O(1) expected.
  [[nodiscard]] std::optional<ModuleId> module_at(Cell cell) const;
  /// True when all modules have cells and the links are exactly the face-adjacent pairs (the file then needs no
  /// "links" key).
  [[nodiscard]] bool links_are_face_adjacency() const { return links_are_face_adjacency_; }

  /// A copy with another name.
  [[nodiscard]] Design renamed(std::string name) const;

  /// Same name, same modules in the same order, same links.
  friend bool operator==(const Design& a, const Design& b) {
    return a.name_ == b.name_ && a.modules_ == b.modules_ && a.links_ == b.links_;
  }

 private:
  void index();

  std::string name_;
  std::vector<Module> modules_;
  std::vector<Link> links_;
  std::vector<std::size_t> offsets_{0};  // CSR: neighbours of i are adjacency_[offsets_[i] .. offsets_[i+1])
  std::vector<ModuleId> adjacency_;
  std::unordered_map<ModuleLabel, ModuleId, ModuleLabelHash> by_label_;
  std::unordered_map<Cell, ModuleId, CellHash> by_cell_;
  std::size_t cell_count_ = 0;
  bool links_are_face_adjacency_ = false;
};

}  // namespace mrs::graph
