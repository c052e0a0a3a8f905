// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// An independent checker of RUN's clusters and trees (docs/design/clustering.md). It reads only the design and the
/// certificate below, recomputes hop distances with its own breadth-first searches, and shares no code with
/// clustering/.

#include <optional>
#include <vector>

#include "mrs/graph/design.hpp"
#include "mrs/proofs/embedding_witness.hpp"  // CheckResult

namespace mrs::proofs {

/// A rooted tree given by its root and one (child, parent) link per non-root member.
struct TreeCertificate {
  graph::ModuleId root;
  std::vector<std::pair<graph::ModuleId, graph::ModuleId>> child_parent;
};

/// What RUN claims: the cluster heads, each module's cluster, the inter-cluster tree and one intra-cluster tree
/// per clique.
struct ClusterCertificate {
  std::vector<graph::ModuleId> cliques;      ///< distinct, non-empty
  std::vector<std::size_t> cluster_of;       ///< per module: index into `cliques`
  TreeCertificate inter_tree;                ///< rooted at a clique, reaching every clique
  std::vector<TreeCertificate> intra_trees;  ///< intra_trees[k] rooted at cliques[k]
  /// When given (one per module), the checker also verifies the tie rule among equally near cliques: the
  /// chosen clique has the most residual energy, then the lowest rank (`label_rank`, also required then).
  std::optional<std::vector<double>> energies;
  std::optional<std::vector<std::uint32_t>> label_rank;
};

/// Checks, against `design`: cliques distinct and existing, each clique in its own cluster; cluster_of covers
/// every module exactly once (a partition); every module's clique is at the least hop distance of any clique
/// (one BFS from all cliques, then per clique a BFS that enters only the modules it is nearest to) and, if
/// energies are given, wins the tie rule; every intra tree is rooted at its clique,
/// uses only existing links, has no cycle and spans exactly its cluster; the inter tree is rooted at a clique,
/// uses existing links, has no cycle, contains every clique, and every member's depth equals its hop distance
/// from the root. O(n log n + m + P·degree) for P (module, nearest clique) pairs (at most K·n for K cliques);
/// memory O(n + m). Naming the module of a rejected nearest-clique claim costs one BFS per clique.
[[nodiscard]] CheckResult check_clusters(const graph::Design& design, const ClusterCertificate& certificate);

}  // namespace mrs::proofs
