// embedding/src/adjacency.hpp (private to embedding/): a design's neighbour lists as plain ints, the form the
// searches (exact, topological, exit condition) index by module.
#pragma once

#include <cstdint>
#include <vector>

#include "mrs/graph/design.hpp"

namespace mrs::embedding::detail {

using Adjacency = std::vector<std::vector<int>>;

inline Adjacency adjacency_of(const graph::Design& design) {
  Adjacency adj(design.module_count());
  for (std::size_t i = 0; i < design.module_count(); ++i) {
    for (const graph::ModuleId n : design.neighbours(graph::ModuleId{static_cast<std::uint32_t>(i)}))
      adj[i].push_back(static_cast<int>(n.value));
  }
  return adj;
}

}  // namespace mrs::embedding::detail
