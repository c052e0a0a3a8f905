// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Graph algorithms over designs: connectivity, components, articulation points, spanning trees, distances and
/// degree statistics. Boost.Graph does the work inside graph/src; these signatures use plain types only.

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "mrs/graph/design.hpp"

namespace mrs::graph {

/// True when the design has at least one module and one component. O(n + m).
[[nodiscard]] bool is_connected(const Design& design);

/// Component number (0-based, in order of first module) of every module. O(n + m).
[[nodiscard]] std::vector<std::uint32_t> component_labels(const Design& design);
[[nodiscard]] std::size_t component_count(const Design& design);

/// True when connected with exactly n - 1 links.
[[nodiscard]] bool is_tree(const Design& design);

/// Modules whose removal disconnects their component, sorted. O(n + m) (Boost's Hopcroft–Tarjan).
[[nodiscard]] std::vector<ModuleId> articulation_points(const Design& design);

/// The boundary walks of the faces of one planar embedding of the design (Boost's Boyer–Myrvold embedding and
/// planar face traversal), each a cyclic sequence of modules in which a module may occur more than once (a
/// bridge is walked on both sides); nullopt when the design is not planar. A non-zero `seed` renumbers the
/// modules (seeded, the same on every platform) before embedding, which gives another of the design's planar
/// embeddings when it has several (2-separations flip). O(n + m).
[[nodiscard]] std::optional<std::vector<std::vector<ModuleId>>> planar_face_walks(const Design& design,
                                                                                  std::uint64_t seed = 0);

/// Whether the simple graph with vertices 0..vertex_count-1 and these edges is planar (Boyer–Myrvold). O(n + m).
[[nodiscard]] bool is_planar(std::size_t vertex_count,
                             const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges);

/// A breadth-first spanning tree from `root`: same modules (cells, functions, energies kept), n - 1 links,
/// name `<name>-bfs-tree`. Precondition: connected.
[[nodiscard]] Design bfs_spanning_tree(const Design& design, ModuleId root);

/// A uniformly random spanning tree (Wilson's algorithm, Boost's random_spanning_tree), deterministic for a
/// seed. Name `<name>-tree-<seed>`. Precondition: connected.
[[nodiscard]] Design random_spanning_tree(const Design& design, std::uint64_t seed);

/// Hop distances from `source`; -1 for unreachable modules. O(n + m).
[[nodiscard]] std::vector<int> hop_distances(const Design& design, ModuleId source);

/// Degree statistics of a design.
struct DegreeStats {
  std::size_t min = 0;
  std::size_t max = 0;
  double mean = 0.0;
  std::map<std::size_t, std::size_t> histogram;  ///< degree -> number of modules of that degree
  std::size_t leaves = 0;                        ///< modules of degree 1
};
[[nodiscard]] DegreeStats degree_stats(const Design& design);

/// The smallest box holding every cell, if all modules have cells.
struct BoundingBox {
  Cell low;
  Cell high;
};
[[nodiscard]] std::optional<BoundingBox> bounding_box(const Design& design);

/// The design restricted to `keep` (in that order), relabelled ids 0..k-1, links between kept modules kept.
[[nodiscard]] Design induced_subdesign(const Design& design, const std::vector<ModuleId>& keep);

}  // namespace mrs::graph
