// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The one place where a Design becomes a Boost.Graph graph. Private to graph/.
#include <boost/graph/adjacency_list.hpp>

#include "mrs/graph/design.hpp"

namespace mrs::graph::detail {

using BoostGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;

inline BoostGraph to_boost(const Design& design) {
  BoostGraph g(design.module_count());
  for (const auto& link : design.links()) boost::add_edge(link.a.index(), link.b.index(), g);
  return g;
}

}  // namespace mrs::graph::detail
