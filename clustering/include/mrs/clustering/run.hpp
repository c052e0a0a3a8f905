// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// RUN, stage 1 and the structure of stage 2 (thesis §4.4, docs/design/clustering.md): neighbour counts |M_i|, clique
/// selection (Eq. 4.1–4.3), clusters (Algorithm 4), the inter-cluster shortest-path tree and the intra-cluster
/// energy-balanced trees (Algorithm 5).
///
/// Tie-breaking never uses the dense ModuleId: wherever the thesis leaves a choice open ("the lower id"), the
/// module whose *label* (the id as written in the file) sorts first wins. Reordering the modules of a design
/// therefore changes nothing but names (tested).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mrs/clustering/energy.hpp"
#include "mrs/graph/design.hpp"

namespace mrs::clustering {

using graph::ModuleId;

/// The four thresholds of the module clustering stage (thesis §4.4.1, Table 4.1).
struct RunParams {
  int hops = 3;                    ///< n: modules within fewer than n hops are neighbours (n >= 1)
  int neighbour_threshold = 3;     ///< N: a clique needs |M_i| >= N (Eq. 4.1; N >= 1)
  long long action_threshold = 6;  ///< T: a clique needs A_i <= T (Eq. 4.2; T >= 0)
  double energy_threshold = 0.0;   ///< I: a clique needs Er_i >= I (Eq. 4.3; I >= 0)
  EnergyModel energy;              ///< for Em_i = energy.action · A_i in Algorithm 5
};

/// What RUN knows of each module before a transition. All vectors are indexed by ModuleId.
struct ModuleState {
  std::vector<double> residual_energy;  ///< Er_i: finite, >= 0
  std::vector<std::uint32_t> actions;   ///< A_i: actions the plan gives module i in the coming transition
  /// Ep_i: energy module i spent on packets (sent and received) in the previous transition; empty means 0 for
  /// every module (the first transition). Finite, >= 0.
  std::vector<double> packet_energy;
};

/// A rooted tree over some modules of a design. `members[0]` is the root; `parent[k]` is the parent of
/// `members[k]` (`parent[0] == root`); `depth[k]` its depth in links; `cost[k]` the tree's own cost label
/// (hops for the inter-cluster tree, Et for an intra-cluster tree). Members are listed in the order they joined.
struct Tree {
  ModuleId root;
  std::vector<ModuleId> members;
  std::vector<ModuleId> parent;
  std::vector<std::uint32_t> depth;
  std::vector<double> cost;
};

/// The outcome of RUN on one configuration.
struct RunResult {
  std::vector<std::uint32_t> neighbour_counts;  ///< |M_i| per module
  std::vector<ModuleId> cliques;                ///< cluster heads, sorted by id; never empty
  /// True when no module met Eq. 4.1–4.3 and RUN fell back to the single module with most residual energy
  /// (ties: the lower label); `note` then says so in words.
  bool fallback = false;
  std::string note;
  std::vector<std::uint32_t> cluster_of;      ///< per module: index into `cliques` of its cluster
  std::vector<std::uint32_t> hops_to_clique;  ///< per module: hop distance to its clique
  Tree inter_tree;                            ///< rooted at the clique with most residual energy
  std::vector<Tree> intra_trees;              ///< intra_trees[k] spans cluster k, rooted at cliques[k]
  /// Per module: its parent in its intra-cluster tree (itself for a clique) and its depth there.
  std::vector<ModuleId> intra_parent;
  std::vector<std::uint32_t> intra_depth;
  /// Per module: its parent in the inter-cluster tree (itself for the root and for non-members), and whether it
  /// is a member (a clique or a relay on a root-to-clique path).
  std::vector<ModuleId> inter_parent;
  std::vector<bool> on_inter_tree;
};

/// Throws mrs::InputError (source `source`) when the parameters or the state cannot be used: n < 1, N < 1,
/// T < 0, I < 0 or not finite, energy costs negative or not finite, a state vector of the wrong size, a negative
/// or non-finite energy (position `modules[i].energy` / `modules[i].packet_energy`), an empty or disconnected
/// design. O(n + m).
void validate(const graph::Design& design, const RunParams& params, const ModuleState& state,
              const std::string& source = "parameters");

/// |M_i| for every module: the number of other modules at hop distance 1 .. hops-1 (hops >= 1).
/// O(sum of the neighbourhood sizes), at most O(n·(n + m)).
[[nodiscard]] std::vector<std::uint32_t> neighbour_counts(const graph::Design& design, int hops);

/// The rank of every module's label among all labels (0 = sorts first): the tie-breaker of every choice. O(n log n).
[[nodiscard]] std::vector<std::uint32_t> label_ranks(const graph::Design& design);

/// Runs stage 1 and builds both trees. Calls validate() first. O(n log n + m log m + sum of neighbourhoods).
/// - Cliques: modules with |M_i| >= N, A_i <= T and Er_i >= I; if none, the fallback above.
/// - Clusters (Algorithm 4): each module joins the clique at fewest hops; ties go to the clique with more
///   residual energy, then to the lower label. Computed by one level-by-level multi-source BFS.
/// - Inter-cluster tree: the unit-cost Dijkstra shortest-path tree from the root (computed as a BFS, which is
///   Dijkstra for unit costs; a module's parent is its lowest-label neighbour one hop closer), pruned to the
///   root-to-clique paths.
/// - Intra-cluster tree (Algorithm 5): from the clique, repeatedly add the out-of-tree cluster module j reached
///   by the in-cluster link (i, j) of least Ec_ij = Et_i + 1/W_ij, W_ij = Er_i / (Ep_i + Em_i),
///   Em_i = energy.action · A_i; then Et_j = Ec_ij. 1/W_ij is taken as 0 when Ep_i + Em_i = 0 (a module that
///   spends nothing relays for free) and as +infinity when Er_i = 0 < Ep_i + Em_i. Ties (the thesis is silent):
///   the link putting j fewer hops from the clique, then the lower label of j, then of i. Because W_ij depends on i
///   only, this Prim-style growth is Dijkstra with arc cost 1/W_i.
[[nodiscard]] RunResult run(const graph::Design& design, const RunParams& params, const ModuleState& state);

/// Checks `result` with the independent cluster checker of proofs/ (partition; every module at a nearest clique,
/// ties by energy then label; every tree spans its modules over existing links; inter-tree depths are hop
/// distances). Returns the checker's reason on failure, nothing on success. O(n log n + m + P·degree) for P
/// (module, nearest clique) pairs (at most K·n for K cliques, about n on lattice shapes); memory O(n + m).
[[nodiscard]] std::optional<std::string> verify(const graph::Design& design, const RunResult& result,
                                                const ModuleState& state);

}  // namespace mrs::clustering
