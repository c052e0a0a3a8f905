// SPDX-License-Identifier: BSD-3-Clause
// The chains of the topological search: which sub modules are routed rather than placed, and the arcs they form
// (topological_arcs.hpp).

#include "topological_arcs.hpp"

namespace mrs::embedding::detail {

LinkIndex link_index_of(const graph::Design& sub) {
  LinkIndex index(sub.module_count());
  for (std::size_t i = 0; i < sub.links().size(); ++i) {
    const auto& link = sub.links()[i];
    index[link.a.index()].emplace_back(static_cast<int>(link.b.value), static_cast<int>(i));
    index[link.b.index()].emplace_back(static_cast<int>(link.a.value), static_cast<int>(i));
  }
  return index;
}

ChainArcs build_arcs(const graph::Design& sub, const Adjacency& adj, const LinkIndex& links) {
  const std::size_t n1 = sub.module_count();
  ChainArcs out;
  out.chain.assign(n1, 0);
  for (std::size_t u = 0; u < n1; ++u) out.chain[u] = sub.modules()[u].functions.empty() && adj[u].size() == 2 ? 1 : 0;
  for (;;) {
    out.arcs.clear();
    out.arcs_of.assign(n1, {});
    std::vector<char> link_done(sub.links().size(), 0);
    std::vector<char> covered(n1, 0);
    int demote = -1;
    for (std::size_t a = 0; a < n1 && demote < 0; ++a) {
      if (out.chain[a]) continue;
      for (const auto& [first, first_link] : links[a]) {
        if (link_done[static_cast<std::size_t>(first_link)]) continue;
        ChainArc arc;
        arc.a = static_cast<int>(a);
        arc.links.push_back(first_link);
        int prev = static_cast<int>(a);
        int cur = first;
        while (out.chain[static_cast<std::size_t>(cur)]) {
          arc.inner.push_back(cur);
          covered[static_cast<std::size_t>(cur)] = 1;
          const auto& nb = links[static_cast<std::size_t>(cur)];
          const auto& step = nb[0].first != prev ? nb[0] : nb[1];
          arc.links.push_back(step.second);
          prev = cur;
          cur = step.first;
        }
        arc.b = cur;
        if (arc.b == arc.a) {
          demote = arc.inner.front();
          break;
        }
        for (const int l : arc.links) link_done[static_cast<std::size_t>(l)] = 1;
        out.arcs_of[a].emplace_back(arc.b, static_cast<int>(out.arcs.size()));
        out.arcs_of[static_cast<std::size_t>(arc.b)].emplace_back(arc.a, static_cast<int>(out.arcs.size()));
        out.arcs.push_back(std::move(arc));
      }
    }
    for (std::size_t u = 0; u < n1 && demote < 0; ++u) {
      if (out.chain[u] && !covered[u]) demote = static_cast<int>(u);  // a cycle of chain modules only
    }
    if (demote < 0) return out;
    out.chain[static_cast<std::size_t>(demote)] = 0;
  }
}

proofs::EmbeddingWitness witness_of_arcs(const graph::Design& sub, const std::vector<int>& image_of_branches,
                                         const std::vector<ChainArc>& arcs,
                                         const std::vector<std::vector<int>>& paths) {
  std::vector<int> image = image_of_branches;
  std::vector<std::vector<int>> pieces(sub.links().size());
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    const ChainArc& arc = arcs[i];
    std::vector<int> p = paths[i];
    if (p.front() != image_of_branches[static_cast<std::size_t>(arc.a)]) std::reverse(p.begin(), p.end());
    for (std::size_t k = 0; k < arc.inner.size(); ++k) image[static_cast<std::size_t>(arc.inner[k])] = p[k + 1];
    const std::size_t k = arc.inner.size();
    for (std::size_t j = 0; j < arc.links.size(); ++j) {
      auto& piece = pieces[static_cast<std::size_t>(arc.links[j])];
      if (j < k) {
        piece = {p[j], p[j + 1]};
      } else {
        piece.assign(p.begin() + static_cast<std::ptrdiff_t>(k), p.end());
      }
    }
  }
  return witness_from(sub, image, pieces);
}

std::vector<std::array<double, 3>> stretched_targets(const std::vector<graph::Cell>& sub_cells,
                                                     const std::vector<graph::Cell>& super_cells,
                                                     const graph::Rotation& rotation) {
  std::array<double, 3> lo1{1e18, 1e18, 1e18}, hi1{-1e18, -1e18, -1e18};
  std::array<double, 3> lo2{1e18, 1e18, 1e18}, hi2{-1e18, -1e18, -1e18};
  const auto coords = [](graph::Cell c) {
    return std::array<double, 3>{static_cast<double>(c.x), static_cast<double>(c.y), static_cast<double>(c.z)};
  };
  std::vector<std::array<double, 3>> turned;
  for (const graph::Cell c : sub_cells) turned.push_back(coords(rotation.apply(c)));
  for (const auto& t : turned)
    for (std::size_t i = 0; i < 3; ++i) lo1[i] = std::min(lo1[i], t[i]), hi1[i] = std::max(hi1[i], t[i]);
  for (const graph::Cell c : super_cells) {
    const auto t = coords(c);
    for (std::size_t i = 0; i < 3; ++i) lo2[i] = std::min(lo2[i], t[i]), hi2[i] = std::max(hi2[i], t[i]);
  }
  std::vector<std::array<double, 3>> targets;
  for (const auto& t : turned) {
    std::array<double, 3> target{};
    for (std::size_t i = 0; i < 3; ++i) {
      const double span1 = hi1[i] - lo1[i];
      target[i] = span1 > 0 ? lo2[i] + (t[i] - lo1[i]) * (hi2[i] - lo2[i]) / span1 : lo2[i];
    }
    targets.push_back(target);
  }
  return targets;
}

}  // namespace mrs::embedding::detail
