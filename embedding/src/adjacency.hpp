// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/adjacency.hpp (private to embedding/): a design's neighbour lists as plain ints, the form the
// searches (exact, topological, exit condition) index by module, and the witness those searches return.
#pragma once

#include <cstdint>
#include <vector>

#include <algorithm>

#include "mrs/graph/design.hpp"
#include "mrs/proofs/embedding_witness.hpp"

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

/// The witness of a search that works on int ids: `image[u]` for each sub module, `paths[i]` for sub link i in
/// either direction (turned so that it runs from h(a) to h(b)).
inline proofs::EmbeddingWitness witness_from(const graph::Design& sub, const std::vector<int>& image,
                                             const std::vector<std::vector<int>>& paths) {
  proofs::EmbeddingWitness w;
  for (const int v : image) w.image.push_back(graph::ModuleId{static_cast<std::uint32_t>(v)});
  for (std::size_t i = 0; i < sub.links().size(); ++i) {
    const auto& link = sub.links()[i];
    std::vector<graph::ModuleId> path;
    for (const int v : paths[i]) path.push_back(graph::ModuleId{static_cast<std::uint32_t>(v)});
    if (!path.empty() && path.front().index() != static_cast<std::size_t>(image[link.a.index()]))
      std::reverse(path.begin(), path.end());
    w.paths.push_back(proofs::LinkPath{link.a, link.b, std::move(path)});
  }
  return w;
}

}  // namespace mrs::embedding::detail
