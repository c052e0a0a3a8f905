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

}  // namespace mrs::embedding::detail
