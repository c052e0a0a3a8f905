// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/graph/algorithms.hpp"

#include <algorithm>
#include <boost/graph/biconnected_components.hpp>
#include <boost/graph/boyer_myrvold_planar_test.hpp>
#include <boost/graph/planar_face_traversal.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/graph/random_spanning_tree.hpp>
#include <deque>
#include <iterator>
#include <random>

#include "boost_view.hpp"
#include "mrs/core/assert.hpp"
#include "mrs/core/random.hpp"

namespace mrs::graph {

std::vector<std::uint32_t> component_labels(const Design& design) {
  const auto g = detail::to_boost(design);
  std::vector<std::uint32_t> labels(design.module_count(), 0);
  if (!labels.empty()) boost::connected_components(g, labels.data());
  return labels;
}

std::size_t component_count(const Design& design) {
  const auto labels = component_labels(design);
  return labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
}

namespace {

using IndexedGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                           boost::property<boost::edge_index_t, std::size_t>>;

struct FaceWalks : boost::planar_face_traversal_visitor {
  std::vector<std::vector<ModuleId>>* faces = nullptr;
  void begin_face() { faces->emplace_back(); }
  template <typename Vertex>
  void next_vertex(Vertex v) {
    faces->back().push_back(ModuleId{static_cast<std::uint32_t>(v)});
  }
};

}  // namespace

std::optional<std::vector<std::vector<ModuleId>>> planar_face_walks(const Design& design, std::uint64_t seed) {
  const std::size_t n = design.module_count();
  std::vector<std::size_t> order(n);  // order[i]: the module that is vertex i
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  if (seed != 0) {
    std::mt19937_64 rng(seed);  // Fisher–Yates on raw engine output: identical across standard libraries
    for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[static_cast<std::size_t>(rng() % i)]);
  }
  std::vector<std::size_t> vertex_of(n);
  for (std::size_t i = 0; i < n; ++i) vertex_of[order[i]] = i;
  IndexedGraph g(n);
  std::size_t index = 0;
  for (const auto& link : design.links())
    boost::add_edge(vertex_of[link.a.index()], vertex_of[link.b.index()], index++, g);
  using Edge = boost::graph_traits<IndexedGraph>::edge_descriptor;
  std::vector<std::vector<Edge>> embedding(design.module_count());
  if (!boost::boyer_myrvold_planarity_test(boost::boyer_myrvold_params::graph = g,
                                           boost::boyer_myrvold_params::embedding = embedding.data())) {
    return std::nullopt;
  }
  std::vector<std::vector<ModuleId>> faces;
  if (design.link_count() == 0) return faces;
  FaceWalks visitor;
  visitor.faces = &faces;
  boost::planar_face_traversal(g, embedding.data(), visitor);
  for (auto& walk : faces)
    for (auto& v : walk) v = ModuleId{static_cast<std::uint32_t>(order[v.index()])};
  return faces;
}

bool is_planar(std::size_t vertex_count, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges) {
  detail::BoostGraph g(vertex_count);
  for (const auto& [a, b] : edges) boost::add_edge(a, b, g);
  return boost::boyer_myrvold_planarity_test(g);
}

bool is_connected(const Design& design) { return component_count(design) == 1; }

bool is_tree(const Design& design) {
  return !design.empty() && design.link_count() == design.module_count() - 1 && is_connected(design);
}

std::vector<ModuleId> articulation_points(const Design& design) {
  const auto g = detail::to_boost(design);
  std::vector<std::size_t> found;
  boost::articulation_points(g, std::back_inserter(found));
  std::vector<ModuleId> out;
  out.reserve(found.size());
  for (auto v : found) out.push_back(ModuleId{static_cast<std::uint32_t>(v)});
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {
std::vector<Module> copy_modules(const Design& design) { return {design.modules().begin(), design.modules().end()}; }
}  // namespace

Design bfs_spanning_tree(const Design& design, ModuleId root) {
  MRS_ASSERT(root.index() < design.module_count(), "root out of range");
  std::vector<bool> seen(design.module_count(), false);
  std::vector<Link> links;
  links.reserve(design.module_count());
  std::deque<ModuleId> queue{root};
  seen[root.index()] = true;
  while (!queue.empty()) {
    const ModuleId u = queue.front();
    queue.pop_front();
    for (ModuleId v : design.neighbours(u)) {
      if (seen[v.index()]) continue;
      seen[v.index()] = true;
      links.push_back({u, v});
      queue.push_back(v);
    }
  }
  MRS_ASSERT(links.size() + 1 == design.module_count(), "bfs_spanning_tree needs a connected design");
  return Design::with_links(design.name() + "-bfs-tree", copy_modules(design), std::move(links));
}

Design random_spanning_tree(const Design& design, std::uint64_t seed) {
  MRS_ASSERT(is_connected(design), "random_spanning_tree needs a connected design");
  const auto g = detail::to_boost(design);
  std::mt19937_64 rng(seed);
  const std::size_t root = mrs::uniform_index(rng, design.module_count());
  std::vector<std::size_t> predecessor(design.module_count());
  // Wilson's algorithm: a uniformly random spanning tree, as predecessors towards the root. Boost draws its random
  // out-edges with Boost.Random's own uniform_int, which does not depend on the standard library.
  boost::random_spanning_tree(g, rng,
                              boost::root_vertex(root).predecessor_map(boost::make_iterator_property_map(
                                  predecessor.begin(), boost::get(boost::vertex_index, g))));
  std::vector<Link> links;
  links.reserve(design.module_count() - 1);
  for (std::size_t v = 0; v < design.module_count(); ++v) {
    if (v == root) continue;
    links.push_back({ModuleId{static_cast<std::uint32_t>(v)}, ModuleId{static_cast<std::uint32_t>(predecessor[v])}});
  }
  return Design::with_links(design.name() + "-tree-" + std::to_string(seed), copy_modules(design), std::move(links));
}

std::vector<int> hop_distances(const Design& design, ModuleId source) {
  std::vector<int> distance(design.module_count(), -1);
  std::deque<ModuleId> queue{source};
  distance[source.index()] = 0;
  while (!queue.empty()) {
    const ModuleId u = queue.front();
    queue.pop_front();
    for (ModuleId v : design.neighbours(u)) {
      if (distance[v.index()] >= 0) continue;
      distance[v.index()] = distance[u.index()] + 1;
      queue.push_back(v);
    }
  }
  return distance;
}

DegreeStats degree_stats(const Design& design) {
  DegreeStats stats;
  if (design.empty()) return stats;
  stats.min = design.module_count();
  std::size_t total = 0;
  for (ModuleId id : design.ids()) {
    const std::size_t d = design.degree(id);
    stats.min = std::min(stats.min, d);
    stats.max = std::max(stats.max, d);
    total += d;
    ++stats.histogram[d];
    if (d == 1) ++stats.leaves;
  }
  stats.mean = static_cast<double>(total) / static_cast<double>(design.module_count());
  return stats;
}

std::optional<BoundingBox> bounding_box(const Design& design) {
  if (design.empty() || !design.has_cells()) return std::nullopt;
  BoundingBox box{*design.modules()[0].cell, *design.modules()[0].cell};
  for (const auto& m : design.modules()) {
    box.low = {std::min(box.low.x, m.cell->x), std::min(box.low.y, m.cell->y), std::min(box.low.z, m.cell->z)};
    box.high = {std::max(box.high.x, m.cell->x), std::max(box.high.y, m.cell->y), std::max(box.high.z, m.cell->z)};
  }
  return box;
}

Design induced_subdesign(const Design& design, const std::vector<ModuleId>& keep) {
  std::vector<std::int64_t> position(design.module_count(), -1);
  std::vector<Module> modules;
  modules.reserve(keep.size());
  for (std::size_t i = 0; i < keep.size(); ++i) {
    MRS_ASSERT(position[keep[i].index()] < 0, "induced_subdesign: repeated module");
    position[keep[i].index()] = static_cast<std::int64_t>(i);
    modules.push_back(design.module(keep[i]));
  }
  std::vector<Link> links;
  for (const auto& link : design.links()) {
    const auto a = position[link.a.index()];
    const auto b = position[link.b.index()];
    if (a >= 0 && b >= 0)
      links.push_back({ModuleId{static_cast<std::uint32_t>(a)}, ModuleId{static_cast<std::uint32_t>(b)}});
  }
  return Design::with_links(design.name(), std::move(modules), std::move(links));
}

}  // namespace mrs::graph
