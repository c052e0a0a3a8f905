// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/graph/configuration.hpp"

#include "mrs/core/error.hpp"

namespace mrs::graph {

Configuration Configuration::from_design(Design design, const std::string& source) {
  for (std::size_t i = 0; i < design.module_count(); ++i)
    if (!design.modules()[i].cell)
      throw InputError(source, "modules[" + std::to_string(i) + "].cell",
                       "a configuration needs a cell on every module (module " + design.modules()[i].label.to_string() +
                           " has none)");
  return Configuration(std::move(design));
}

Configuration Configuration::from_cells(std::string name, const std::vector<Cell>& cells) {
  std::vector<Module> modules(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    modules[i].label = ModuleLabel(static_cast<std::uint64_t>(i));
    modules[i].cell = cells[i];
  }
  return Configuration(Design::with_face_links(std::move(name), std::move(modules)));
}

std::vector<Cell> Configuration::cells() const {
  std::vector<Cell> out;
  out.reserve(module_count());
  for (const auto& m : design_.modules()) out.push_back(*m.cell);
  return out;
}

}  // namespace mrs::graph
