// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/clustering/run.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numeric>
#include <queue>
#include <tuple>

#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/proofs/cluster_checker.hpp"

namespace mrs::clustering {

namespace {

constexpr std::uint32_t kUnreached = std::numeric_limits<std::uint32_t>::max();

void check_energy_vector(const graph::Design& design, const std::vector<double>& values, bool may_be_empty,
                         const std::string& source, const char* field) {
  if (values.empty() && may_be_empty) return;
  if (values.size() != design.module_count()) {
    throw InputError(source, field,
                     fmt::format("expected one value per module ({}), got {}", design.module_count(), values.size()));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]) || values[i] < 0.0) {
      throw InputError(source, fmt::format("modules[{}].{}", i, field),
                       fmt::format("expected a finite non-negative energy, got {}", values[i]));
    }
  }
}

// The clique order of Algorithm 4's tie rule: more residual energy first, then the lower label.
bool better_clique(ModuleId a, ModuleId b, const std::vector<double>& energy, const std::vector<std::uint32_t>& rank) {
  if (energy[a.index()] != energy[b.index()]) return energy[a.index()] > energy[b.index()];
  return rank[a.index()] < rank[b.index()];
}

std::vector<ModuleId> select(const graph::Design& design, const RunParams& params, const ModuleState& state,
                             const std::vector<std::uint32_t>& counts, const std::vector<std::uint32_t>& rank,
                             bool& fallback, std::string& note) {
  std::vector<ModuleId> cliques;
  for (const ModuleId id : design.ids()) {
    const auto i = id.index();
    if (counts[i] >= static_cast<std::uint32_t>(params.neighbour_threshold) &&
        static_cast<long long>(state.actions[i]) <= params.action_threshold &&
        state.residual_energy[i] >= params.energy_threshold) {
      cliques.push_back(id);
    }
  }
  fallback = cliques.empty();
  if (fallback) {
    ModuleId best = design.ids().front();
    for (const ModuleId id : design.ids()) {
      if (better_clique(id, best, state.residual_energy, rank)) best = id;
    }
    cliques.push_back(best);
    note = fmt::format(
        "no module meets |M_i| >= {}, A_i <= {} and Er_i >= {}: fell back to module {} (most residual energy, {})",
        params.neighbour_threshold, params.action_threshold, params.energy_threshold,
        design.module(best).label.to_string(), state.residual_energy[best.index()]);
  }
  return cliques;
}

// Algorithm 4 as one multi-source BFS, level by level. A module at distance d+1 from the clique set has, as its
// nearest cliques, exactly the union of the nearest cliques of its neighbours at distance d; so its best clique
// under the tie rule is the best of those neighbours' best cliques.
void assign_clusters(const graph::Design& design, const std::vector<ModuleId>& cliques,
                     const std::vector<double>& energy, const std::vector<std::uint32_t>& rank, RunResult& result) {
  const std::size_t n = design.module_count();
  result.cluster_of.assign(n, kUnreached);
  result.hops_to_clique.assign(n, kUnreached);
  std::vector<ModuleId> level;
  for (std::uint32_t k = 0; k < cliques.size(); ++k) {
    result.cluster_of[cliques[k].index()] = k;
    result.hops_to_clique[cliques[k].index()] = 0;
    level.push_back(cliques[k]);
  }
  std::uint32_t depth = 0;
  std::vector<ModuleId> next;
  while (!level.empty()) {
    next.clear();
    for (const ModuleId u : level) {
      for (const ModuleId v : design.neighbours(u)) {
        const auto vi = v.index();
        if (result.hops_to_clique[vi] == kUnreached) {
          result.hops_to_clique[vi] = depth + 1;
          result.cluster_of[vi] = result.cluster_of[u.index()];
          next.push_back(v);
        } else if (result.hops_to_clique[vi] == depth + 1 &&
                   better_clique(cliques[result.cluster_of[u.index()]], cliques[result.cluster_of[vi]], energy, rank)) {
          result.cluster_of[vi] = result.cluster_of[u.index()];
        }
      }
    }
    level.swap(next);
    ++depth;
  }
  for (std::size_t i = 0; i < n; ++i) MRS_ASSERT(result.cluster_of[i] != kUnreached, "design must be connected");
}

// Unit-cost Dijkstra is a BFS; the parent of a module is its lowest-label neighbour one hop closer to the root.
// The tree is then pruned to the root-to-clique paths, which is what "connecting all cliques" needs.
void build_inter_tree(const graph::Design& design, ModuleId root, const std::vector<ModuleId>& cliques,
                      const std::vector<std::uint32_t>& rank, RunResult& result) {
  const std::size_t n = design.module_count();
  std::vector<std::uint32_t> dist(n, kUnreached);
  std::vector<ModuleId> parent(n, root);
  std::vector<ModuleId> order{root};
  dist[root.index()] = 0;
  for (std::size_t head = 0; head < order.size(); ++head) {
    const ModuleId u = order[head];
    for (const ModuleId v : design.neighbours(u)) {
      const auto vi = v.index();
      if (dist[vi] == kUnreached) {
        dist[vi] = dist[u.index()] + 1;
        parent[vi] = u;
        order.push_back(v);
      } else if (dist[vi] == dist[u.index()] + 1 && rank[u.index()] < rank[parent[vi].index()]) {
        parent[vi] = u;
      }
    }
  }
  result.on_inter_tree.assign(n, false);
  result.on_inter_tree[root.index()] = true;
  for (const ModuleId q : cliques) {
    for (ModuleId v = q; !result.on_inter_tree[v.index()]; v = parent[v.index()])
      result.on_inter_tree[v.index()] = true;
  }
  result.inter_parent.assign(n, ModuleId{});
  for (std::size_t i = 0; i < n; ++i) result.inter_parent[i] = ModuleId{static_cast<std::uint32_t>(i)};
  Tree& tree = result.inter_tree;
  tree = Tree{};
  tree.root = root;
  for (const ModuleId v : order) {  // BFS order: parents precede children
    if (!result.on_inter_tree[v.index()]) continue;
    tree.members.push_back(v);
    tree.parent.push_back(parent[v.index()]);
    tree.depth.push_back(dist[v.index()]);
    tree.cost.push_back(static_cast<double>(dist[v.index()]));
    if (v != root) result.inter_parent[v.index()] = parent[v.index()];
  }
}

// 1/W_i of Eq. 4.4 with the conventions documented in run.hpp.
double inverse_weight(double residual, double spent) {
  if (spent == 0.0) return 0.0;
  if (residual == 0.0) return std::numeric_limits<double>::infinity();
  return spent / residual;
}

// Algorithm 5: Prim-style growth over the cluster's links with a lazy priority queue of frontier links.
void build_intra_trees(const graph::Design& design, const RunParams& params, const ModuleState& state,
                       const std::vector<std::uint32_t>& rank, RunResult& result) {
  const std::size_t n = design.module_count();
  std::vector<double> inv_w(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double ep = state.packet_energy.empty() ? 0.0 : state.packet_energy[i];
    const double em = params.energy.action * static_cast<double>(state.actions[i]);
    inv_w[i] = inverse_weight(state.residual_energy[i], ep + em);
  }
  result.intra_parent.assign(n, ModuleId{});
  result.intra_depth.assign(n, 0);
  std::vector<bool> in_tree(n, false);
  std::vector<double> et(n, 0.0);
  // (Ec, depth of j, rank of j, rank of i, j, i): the least Ec wins; among equal costs the link that puts j
  // fewer hops from the clique (fewer relays for every later packet), then the lower label of j, then of i.
  using Entry = std::tuple<double, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t>;
  result.intra_trees.assign(result.cliques.size(), Tree{});
  for (std::uint32_t k = 0; k < result.cliques.size(); ++k) {
    const ModuleId q = result.cliques[k];
    Tree& tree = result.intra_trees[k];
    tree.root = q;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> frontier;
    const auto add = [&](ModuleId j, ModuleId parent, double cost) {
      in_tree[j.index()] = true;
      et[j.index()] = cost;
      result.intra_parent[j.index()] = parent;
      result.intra_depth[j.index()] = j == parent ? 0 : result.intra_depth[parent.index()] + 1;
      tree.members.push_back(j);
      tree.parent.push_back(parent);
      tree.depth.push_back(result.intra_depth[j.index()]);
      tree.cost.push_back(cost);
      for (const ModuleId v : design.neighbours(j)) {
        if (in_tree[v.index()] || result.cluster_of[v.index()] != k) continue;
        frontier.emplace(cost + inv_w[j.index()], result.intra_depth[j.index()] + 1, rank[v.index()], rank[j.index()],
                         v.value, j.value);
      }
    };
    add(q, q, 0.0);
    while (!frontier.empty()) {
      const auto [cost, depth, rj, ri, j, i] = frontier.top();
      frontier.pop();
      if (in_tree[j]) continue;
      add(ModuleId{j}, ModuleId{i}, cost);
    }
  }
  for (std::size_t i = 0; i < n; ++i) MRS_ASSERT(in_tree[i], "every cluster is connected through its own modules");
}

}  // namespace

void validate(const graph::Design& design, const RunParams& params, const ModuleState& state,
              const std::string& source) {
  if (params.hops < 1) {
    throw InputError(source, "n",
                     fmt::format("the spatial correlation threshold n must be at least 1, got {}", params.hops));
  }
  if (params.neighbour_threshold < 1) {
    throw InputError(source, "N",
                     fmt::format("the neighbour threshold N must be at least 1, got {}", params.neighbour_threshold));
  }
  if (params.action_threshold < 0) {
    throw InputError(source, "T",
                     fmt::format("the action threshold T must be non-negative, got {}", params.action_threshold));
  }
  if (!std::isfinite(params.energy_threshold) || params.energy_threshold < 0.0) {
    throw InputError(
        source, "I",
        fmt::format("the energy threshold I must be finite and non-negative, got {}", params.energy_threshold));
  }
  const EnergyModel& e = params.energy;
  for (const auto& [name, value] : {std::pair{"packet-cost", e.packet_sent},
                                    std::pair{"receive-cost", e.packet_received}, std::pair{"action-cost", e.action}}) {
    if (!std::isfinite(value) || value < 0.0) {
      throw InputError(source, name, fmt::format("expected a finite non-negative energy cost, got {}", value));
    }
  }
  if (design.empty()) throw InputError(source, "modules", "RUN needs at least one module");
  check_energy_vector(design, state.residual_energy, false, source, "energy");
  check_energy_vector(design, state.packet_energy, true, source, "packet_energy");
  if (state.actions.size() != design.module_count()) {
    throw InputError(
        source, "actions",
        fmt::format("expected one action count per module ({}), got {}", design.module_count(), state.actions.size()));
  }
  if (!graph::is_connected(design)) {
    throw InputError(
        source, "links",
        fmt::format("RUN needs a connected configuration; this one has {} components", graph::component_count(design)));
  }
}

std::vector<std::uint32_t> neighbour_counts(const graph::Design& design, int hops) {
  MRS_ASSERT(hops >= 1, "n >= 1");
  const std::size_t n = design.module_count();
  std::vector<std::uint32_t> counts(n, 0);
  if (hops == 1) return counts;
  // One truncated BFS per module; `seen` holds the origin's index + 1 so it never needs clearing.
  std::vector<std::uint32_t> seen(n, 0);
  std::vector<std::uint32_t> dist(n, 0);
  std::vector<ModuleId> queue;
  queue.reserve(n);
  const auto limit = static_cast<std::uint32_t>(hops - 1);
  for (std::uint32_t origin = 0; origin < n; ++origin) {
    queue.clear();
    queue.push_back(ModuleId{origin});
    seen[origin] = origin + 1;
    dist[origin] = 0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const ModuleId u = queue[head];
      if (dist[u.index()] == limit) continue;
      for (const ModuleId v : design.neighbours(u)) {
        if (seen[v.index()] == origin + 1) continue;
        seen[v.index()] = origin + 1;
        dist[v.index()] = dist[u.index()] + 1;
        queue.push_back(v);
      }
    }
    counts[origin] = static_cast<std::uint32_t>(queue.size() - 1);
  }
  return counts;
}

std::vector<std::uint32_t> label_ranks(const graph::Design& design) {
  std::vector<ModuleId> order = design.ids();
  std::sort(order.begin(), order.end(),
            [&](ModuleId a, ModuleId b) { return design.module(a).label < design.module(b).label; });
  std::vector<std::uint32_t> rank(design.module_count());
  for (std::uint32_t r = 0; r < order.size(); ++r) rank[order[r].index()] = r;
  return rank;
}

RunResult run(const graph::Design& design, const RunParams& params, const ModuleState& state) {
  validate(design, params, state);
  RunResult result;
  const auto rank = label_ranks(design);
  result.neighbour_counts = neighbour_counts(design, params.hops);
  result.cliques = select(design, params, state, result.neighbour_counts, rank, result.fallback, result.note);
  assign_clusters(design, result.cliques, state.residual_energy, rank, result);
  ModuleId root = result.cliques.front();
  for (const ModuleId q : result.cliques) {
    if (better_clique(q, root, state.residual_energy, rank)) root = q;
  }
  build_inter_tree(design, root, result.cliques, rank, result);
  build_intra_trees(design, params, state, rank, result);
  return result;
}

std::optional<std::string> verify(const graph::Design& design, const RunResult& result, const ModuleState& state) {
  proofs::ClusterCertificate c;
  c.cliques = result.cliques;
  c.cluster_of.assign(result.cluster_of.begin(), result.cluster_of.end());
  const auto to_certificate = [](const Tree& tree) {
    proofs::TreeCertificate t;
    t.root = tree.root;
    for (std::size_t k = 1; k < tree.members.size(); ++k) t.child_parent.emplace_back(tree.members[k], tree.parent[k]);
    return t;
  };
  c.inter_tree = to_certificate(result.inter_tree);
  for (const Tree& tree : result.intra_trees) c.intra_trees.push_back(to_certificate(tree));
  c.energies = state.residual_energy;
  c.label_rank = label_ranks(design);
  const auto check = proofs::check_clusters(design, c);
  if (check.ok) return std::nullopt;
  return check.reason;
}

}  // namespace mrs::clustering
