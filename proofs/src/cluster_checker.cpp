// The cluster checker: plain breadth-first searches over the design, written without looking at clustering/.
#include "mrs/proofs/cluster_checker.hpp"

#include <deque>
#include <sstream>
#include <limits>

namespace mrs::proofs {

namespace {

constexpr long kFar = std::numeric_limits<long>::max();

std::vector<long> distances_from(const graph::Design& design, graph::ModuleId source) {
  std::vector<long> dist(design.module_count(), kFar);
  std::deque<graph::ModuleId> queue{source};
  dist[source.index()] = 0;
  while (!queue.empty()) {
    const graph::ModuleId u = queue.front();
    queue.pop_front();
    for (const graph::ModuleId v : design.neighbours(u)) {
      if (dist[v.index()] != kFar) continue;
      dist[v.index()] = dist[u.index()] + 1;
      queue.push_back(v);
    }
  }
  return dist;
}

template <class... Parts>
std::string cat(const Parts&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

std::string name(const graph::Design& design, graph::ModuleId id) { return design.module(id).label.to_string(); }

CheckResult fail(std::string reason) { return CheckResult{false, std::move(reason)}; }

// Checks that `tree` is a tree rooted at tree.root over existing links; fills the depth of every member
// (-1 for non-members). `what` names the tree in messages.
CheckResult check_tree(const graph::Design& design, const TreeCertificate& tree, const std::string& what,
                       std::vector<long>& depth) {
  const std::size_t n = design.module_count();
  depth.assign(n, -1);
  if (tree.root.index() >= n) return fail(what + ": root is not a module");
  std::vector<long> parent(n, -2);  // -2: not a member
  parent[tree.root.index()] = -1;
  for (const auto& [child, par] : tree.child_parent) {
    if (child.index() >= n || par.index() >= n) return fail(what + ": a link names a module that does not exist");
    if (child == tree.root) return fail(cat(what, ": the root ", name(design, child), " has a parent"));
    if (parent[child.index()] != -2) {
      return fail(cat(what, ": module ", name(design, child), " has two parents"));
    }
    if (!design.has_link(child, par)) {
      return fail(cat(what, ": ", name(design, child), " - ", name(design, par), " is not a link of the design"));
    }
    parent[child.index()] = static_cast<long>(par.index());
  }
  depth[tree.root.index()] = 0;
  // Resolve depths by walking up; a walk longer than n steps, or one that leaves the members, is a defect.
  for (std::size_t v = 0; v < n; ++v) {
    if (parent[v] == -2 || depth[v] >= 0) continue;
    std::vector<std::size_t> path;
    std::size_t x = v;
    while (depth[x] < 0) {
      if (path.size() > n) return fail(cat(what, ": a cycle through module ", name(design, graph::ModuleId{static_cast<std::uint32_t>(v)})));
      path.push_back(x);
      const long p = parent[x];
      if (p < 0) return fail(what + ": a member other than the root has no parent");
      if (parent[static_cast<std::size_t>(p)] == -2) {
        return fail(cat(what, ": the parent ", name(design, graph::ModuleId{static_cast<std::uint32_t>(p)}), " of ", name(design, graph::ModuleId{static_cast<std::uint32_t>(x)}), " is not in the tree"));
      }
      x = static_cast<std::size_t>(p);
    }
    for (auto it = path.rbegin(); it != path.rend(); ++it) depth[*it] = depth[static_cast<std::size_t>(parent[*it])] + 1;
  }
  return CheckResult{true, ""};
}

}  // namespace

CheckResult check_clusters(const graph::Design& design, const ClusterCertificate& c) {
  const std::size_t n = design.module_count();
  const std::size_t k = c.cliques.size();
  if (k == 0) return fail("there are no cliques");
  if (c.cluster_of.size() != n) {
    return fail(cat("cluster_of has ", c.cluster_of.size(), " entries for ", n, " modules"));
  }
  if (c.intra_trees.size() != k) return fail(cat(c.intra_trees.size(), " intra-cluster trees for ", k, " cliques"));
  std::vector<bool> is_clique(n, false);
  for (std::size_t q = 0; q < k; ++q) {
    const auto id = c.cliques[q];
    if (id.index() >= n) return fail("a clique is not a module");
    if (is_clique[id.index()]) return fail(cat("clique ", name(design, id), " is listed twice"));
    is_clique[id.index()] = true;
    if (c.cluster_of[id.index()] != q) return fail(cat("clique ", name(design, id), " is not in its own cluster"));
  }
  for (std::size_t v = 0; v < n; ++v) {
    if (c.cluster_of[v] >= k) return fail(cat("module ", name(design, graph::ModuleId{static_cast<std::uint32_t>(v)}), " is in no cluster"));
  }

  // Nearest clique, by one independent BFS per clique.
  std::vector<std::vector<long>> dist(k);
  for (std::size_t q = 0; q < k; ++q) dist[q] = distances_from(design, c.cliques[q]);
  const bool tie_rule = c.energies.has_value();
  if (tie_rule && (c.energies->size() != n || !c.label_rank.has_value() || c.label_rank->size() != n)) {
    return fail("the tie rule needs one energy and one label rank per module");
  }
  for (std::size_t v = 0; v < n; ++v) {
    const auto vid = graph::ModuleId{static_cast<std::uint32_t>(v)};
    const std::size_t mine = c.cluster_of[v];
    if (dist[mine][v] == kFar) return fail(cat("module ", name(design, vid), " cannot reach its clique"));
    for (std::size_t q = 0; q < k; ++q) {
      if (dist[q][v] < dist[mine][v]) {
        return fail(cat("module ", name(design, vid), " is ", dist[mine][v], " hops from its clique ", name(design, c.cliques[mine]), " but ", dist[q][v], " from clique ", name(design, c.cliques[q])));
      }
      if (tie_rule && q != mine && dist[q][v] == dist[mine][v]) {
        const double eq = (*c.energies)[c.cliques[q].index()];
        const double em = (*c.energies)[c.cliques[mine].index()];
        const bool other_wins = eq > em || (eq == em && (*c.label_rank)[c.cliques[q].index()] <
                                                             (*c.label_rank)[c.cliques[mine].index()]);
        if (other_wins) {
          return fail(cat("module ", name(design, vid), " is as near to clique ", name(design, c.cliques[q]), " as to ", name(design, c.cliques[mine]), ", which wins the tie rule"));
        }
      }
    }
  }

  // Intra-cluster trees span exactly their clusters.
  std::vector<long> depth;
  for (std::size_t q = 0; q < k; ++q) {
    const std::string what = cat("intra-cluster tree of clique ", name(design, c.cliques[q]));
    if (c.intra_trees[q].root != c.cliques[q]) return fail(what + ": not rooted at its clique");
    if (auto r = check_tree(design, c.intra_trees[q], what, depth); !r) return r;
    for (std::size_t v = 0; v < n; ++v) {
      const bool member = depth[v] >= 0;
      if (member != (c.cluster_of[v] == q)) {
        return fail(cat(what, ": module ", name(design, graph::ModuleId{static_cast<std::uint32_t>(v)}), " is ", member ? "in" : "not in", " the tree but ", member ? "not in" : "in", " the cluster"));
      }
    }
  }

  // Inter-cluster tree: rooted at a clique, reaches every clique, depths are hop distances from the root.
  const std::string what = "inter-cluster tree";
  if (c.inter_tree.root.index() >= n || !is_clique[c.inter_tree.root.index()]) return fail(what + ": root is not a clique");
  if (auto r = check_tree(design, c.inter_tree, what, depth); !r) return r;
  const auto root_dist = distances_from(design, c.inter_tree.root);
  for (std::size_t v = 0; v < n; ++v) {
    const auto vid = graph::ModuleId{static_cast<std::uint32_t>(v)};
    if (is_clique[v] && depth[v] < 0) return fail(cat(what, ": clique ", name(design, vid), " is not in the tree"));
    if (depth[v] >= 0 && depth[v] != root_dist[v]) {
      return fail(cat(what, ": module ", name(design, vid), " is at depth ", depth[v], " but ", root_dist[v], " hops from the root"));
    }
  }
  return CheckResult{true, ""};
}

}  // namespace mrs::proofs
