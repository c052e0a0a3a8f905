// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/graph/design.hpp"

#include <algorithm>

#include "mrs/core/assert.hpp"

namespace mrs::graph {

Design Design::with_links(std::string name, std::vector<Module> modules, std::vector<Link> links) {
  Design d;
  d.name_ = std::move(name);
  d.modules_ = std::move(modules);
  for (auto& link : links) {
    MRS_ASSERT(link.a != link.b, "self-link");
    MRS_ASSERT(link.a.index() < d.modules_.size() && link.b.index() < d.modules_.size(), "link to unknown module");
    if (link.b < link.a) std::swap(link.a, link.b);
  }
  std::sort(links.begin(), links.end());
  MRS_ASSERT(std::adjacent_find(links.begin(), links.end()) == links.end(), "repeated link");
  d.links_ = std::move(links);
  d.index();
  return d;
}

Design Design::with_face_links(std::string name, std::vector<Module> modules) {
  Design d;
  d.name_ = std::move(name);
  d.modules_ = std::move(modules);
  std::unordered_map<Cell, ModuleId, CellHash> where;
  where.reserve(d.modules_.size() * 2);
  for (std::uint32_t i = 0; i < d.modules_.size(); ++i) {
    MRS_ASSERT(d.modules_[i].cell.has_value(), "with_face_links needs a cell on every module");
    where.emplace(*d.modules_[i].cell, ModuleId{i});
  }
  // Only the three positive directions, so that each pair is found once.
  for (std::uint32_t i = 0; i < d.modules_.size(); ++i) {
    for (int k = 0; k < 6; k += 2) {
      auto it = where.find(*d.modules_[i].cell + kDirections[static_cast<std::size_t>(k)]);
      if (it == where.end()) continue;
      const ModuleId a{i};
      const ModuleId b = it->second;
      d.links_.push_back(a < b ? Link{a, b} : Link{b, a});
    }
  }
  std::sort(d.links_.begin(), d.links_.end());
  d.index();
  return d;
}

void Design::index() {
  const std::size_t n = modules_.size();
  by_label_.clear();
  by_cell_.clear();
  by_label_.reserve(n * 2);
  cell_count_ = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const bool fresh = by_label_.emplace(modules_[i].label, ModuleId{i}).second;
    MRS_ASSERT(fresh, "duplicate module label");
    if (modules_[i].cell) {
      ++cell_count_;
      const bool free_cell = by_cell_.emplace(*modules_[i].cell, ModuleId{i}).second;
      MRS_ASSERT(free_cell, "two modules on one cell");
    }
  }
  std::vector<std::size_t> degree(n, 0);
  for (const auto& link : links_) {
    ++degree[link.a.index()];
    ++degree[link.b.index()];
  }
  offsets_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] = offsets_[i] + degree[i];
  adjacency_.assign(offsets_[n], ModuleId{});
  std::vector<std::size_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (const auto& link : links_) {
    adjacency_[fill[link.a.index()]++] = link.b;
    adjacency_[fill[link.b.index()]++] = link.a;
  }
  for (std::size_t i = 0; i < n; ++i)
    std::sort(adjacency_.begin() + static_cast<std::ptrdiff_t>(offsets_[i]),
              adjacency_.begin() + static_cast<std::ptrdiff_t>(offsets_[i + 1]));

  // Links are the face adjacency when all modules have cells, every link is face-adjacent and every
  // face-adjacent pair is a link. Since links are checked face-adjacent, comparing counts suffices.
  links_are_face_adjacency_ = false;
  if (has_cells()) {
    std::size_t face_pairs = 0;
    bool all_adjacent = true;
    for (const auto& m : modules_)
      for (int k = 0; k < 6; k += 2)
        if (by_cell_.count(*m.cell + kDirections[static_cast<std::size_t>(k)]) != 0) ++face_pairs;
    for (const auto& link : links_)
      all_adjacent = all_adjacent && face_adjacent(*modules_[link.a.index()].cell, *modules_[link.b.index()].cell);
    links_are_face_adjacency_ = all_adjacent && face_pairs == links_.size();
  }
}

std::vector<ModuleId> Design::ids() const {
  std::vector<ModuleId> out(modules_.size());
  for (std::uint32_t i = 0; i < out.size(); ++i) out[i] = ModuleId{i};
  return out;
}

bool Design::has_link(ModuleId a, ModuleId b) const {
  const auto range = neighbours(a);
  return std::binary_search(range.begin(), range.end(), b);
}

std::optional<ModuleId> Design::find(const ModuleLabel& label) const {
  auto it = by_label_.find(label);
  if (it == by_label_.end()) return std::nullopt;
  return it->second;
}

std::optional<ModuleId> Design::module_at(Cell cell) const {
  auto it = by_cell_.find(cell);
  if (it == by_cell_.end()) return std::nullopt;
  return it->second;
}

Design Design::renamed(std::string name) const {
  Design copy = *this;
  copy.name_ = std::move(name);
  return copy;
}

}  // namespace mrs::graph
