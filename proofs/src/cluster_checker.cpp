// SPDX-License-Identifier: BSD-3-Clause
// The cluster checker: plain breadth-first searches over the design, written without looking at clustering/.
#include "mrs/proofs/cluster_checker.hpp"

#include <algorithm>
#include <deque>
#include <limits>
#include <sstream>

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

// Per-module scratch shared by the tree checks: parent (-2: not a member, -1: the root) and depth (-1: not a
// member) of the tree checked last. Each check resets only the modules the previous one touched, so checking K
// trees costs the sum of their sizes, not K·n.
struct TreeScratch {
  explicit TreeScratch(std::size_t n) : parent(n, -2), depth(n, -1) {}
  std::vector<long> parent;
  std::vector<long> depth;
  std::vector<std::size_t> touched;  // the modules whose parent is set
  std::vector<std::size_t> path;
};

// Checks that `tree` is a tree rooted at tree.root over existing links; leaves in s.depth the depth of every
// member (-1 for non-members). `what` names the tree in messages.
CheckResult check_tree(const graph::Design& design, const TreeCertificate& tree, const std::string& what,
                       TreeScratch& s) {
  const std::size_t n = design.module_count();
  for (const std::size_t v : s.touched) {
    s.parent[v] = -2;
    s.depth[v] = -1;
  }
  s.touched.clear();
  if (tree.root.index() >= n) return fail(what + ": root is not a module");
  std::vector<long>& parent = s.parent;
  std::vector<long>& depth = s.depth;
  parent[tree.root.index()] = -1;
  s.touched.push_back(tree.root.index());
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
    s.touched.push_back(child.index());
  }
  depth[tree.root.index()] = 0;
  // Resolve depths by walking up, members in increasing index; a walk longer than n steps, or one that leaves
  // the members, is a defect.
  std::sort(s.touched.begin(), s.touched.end());
  for (const std::size_t v : s.touched) {
    if (depth[v] >= 0) continue;
    std::vector<std::size_t>& path = s.path;
    path.clear();
    std::size_t x = v;
    while (depth[x] < 0) {
      if (path.size() > n)
        return fail(
            cat(what, ": a cycle through module ", name(design, graph::ModuleId{static_cast<std::uint32_t>(v)})));
      path.push_back(x);
      const long p = parent[x];
      if (p < 0) return fail(what + ": a member other than the root has no parent");
      if (parent[static_cast<std::size_t>(p)] == -2) {
        return fail(cat(what, ": the parent ", name(design, graph::ModuleId{static_cast<std::uint32_t>(p)}), " of ",
                        name(design, graph::ModuleId{static_cast<std::uint32_t>(x)}), " is not in the tree"));
      }
      x = static_cast<std::size_t>(p);
    }
    for (auto it = path.rbegin(); it != path.rend(); ++it)
      depth[*it] = depth[static_cast<std::size_t>(parent[*it])] + 1;
  }
  return CheckResult{true, ""};
}

// True when clique q beats clique mine under the tie rule (more energy, then lower label rank).
bool wins_tie(const ClusterCertificate& c, graph::ModuleId q, graph::ModuleId mine) {
  const double eq = (*c.energies)[q.index()];
  const double em = (*c.energies)[mine.index()];
  return eq > em || (eq == em && (*c.label_rank)[q.index()] < (*c.label_rank)[mine.index()]);
}

// The message for a module whose clique is not a nearest one, or loses a tie: full distances from every clique,
// one at a time (only on failure, so the O(K·(n + m)) time is spent on rejected certificates only).
std::string nearest_clique_failure(const graph::Design& design, const ClusterCertificate& c, std::size_t v) {
  const auto vid = graph::ModuleId{static_cast<std::uint32_t>(v)};
  const std::size_t mine = c.cluster_of[v];
  const long dm = distances_from(design, c.cliques[mine])[v];
  if (dm == kFar) return cat("module ", name(design, vid), " cannot reach its clique");
  for (std::size_t q = 0; q < c.cliques.size(); ++q) {
    const long dq = distances_from(design, c.cliques[q])[v];
    if (dq < dm) {
      return cat("module ", name(design, vid), " is ", dm, " hops from its clique ", name(design, c.cliques[mine]),
                 " but ", dq, " from clique ", name(design, c.cliques[q]));
    }
    if (c.energies.has_value() && q != mine && dq == dm && wins_tie(c, c.cliques[q], c.cliques[mine])) {
      return cat("module ", name(design, vid), " is as near to clique ", name(design, c.cliques[q]), " as to ",
                 name(design, c.cliques[mine]), ", which wins the tie rule");
    }
  }
  return cat("module ", name(design, vid), ": inconsistent nearest-clique distances");  // unreachable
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
    if (c.cluster_of[v] >= k)
      return fail(cat("module ", name(design, graph::ModuleId{static_cast<std::uint32_t>(v)}), " is in no cluster"));
  }

  const bool tie_rule = c.energies.has_value();
  if (tie_rule && (c.energies->size() != n || !c.label_rank.has_value() || c.label_rank->size() != n)) {
    return fail("the tie rule needs one energy and one label rank per module");
  }

  // Nearest clique. One BFS from all cliques at once gives every module's distance to its nearest clique,
  // nearest[v]. Then one BFS per clique q that enters a module v only at distance nearest[v]: every module on a
  // shortest path from q to a module q is nearest to has q as a nearest clique too, so this BFS reaches exactly
  // the modules q is nearest to, at their distance from q, and the work is the number of (module, nearest clique)
  // pairs times the degree instead of K·(n + m).
  std::vector<long> nearest(n, kFar);
  std::vector<graph::ModuleId> queue;
  for (const auto q : c.cliques) {
    nearest[q.index()] = 0;
    queue.push_back(q);
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const graph::ModuleId u = queue[head];
    for (const graph::ModuleId v : design.neighbours(u)) {
      if (nearest[v.index()] != kFar) continue;
      nearest[v.index()] = nearest[u.index()] + 1;
      queue.push_back(v);
    }
  }
  std::vector<bool> mine_is_nearest(n, false);  // v's clique is at distance nearest[v]
  std::vector<bool> beaten(n, false);           // an equally near clique wins the tie rule against v's clique
  std::vector<std::size_t> reached_by(n, k);    // the clique whose BFS reached v last (k: none yet)
  std::vector<long> dist(n, 0);                 // distance from that clique
  for (std::size_t q = 0; q < k; ++q) {
    const auto source = c.cliques[q];
    queue.assign(1, source);
    reached_by[source.index()] = q;
    dist[source.index()] = 0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const graph::ModuleId u = queue[head];
      const std::size_t ui = u.index();
      if (c.cluster_of[ui] == q) {
        mine_is_nearest[ui] = true;
      } else if (tie_rule && wins_tie(c, source, c.cliques[c.cluster_of[ui]])) {
        beaten[ui] = true;
      }
      for (const graph::ModuleId v : design.neighbours(u)) {
        const std::size_t vi = v.index();
        if (reached_by[vi] == q || dist[ui] + 1 != nearest[vi]) continue;
        reached_by[vi] = q;
        dist[vi] = dist[ui] + 1;
        queue.push_back(v);
      }
    }
  }
  for (std::size_t v = 0; v < n; ++v) {
    if (!mine_is_nearest[v] || beaten[v]) return fail(nearest_clique_failure(design, c, v));
  }

  // Intra-cluster trees span exactly their clusters: every member is in the cluster, and the tree has as many
  // (distinct) members as the cluster has modules.
  std::vector<std::size_t> cluster_size(k, 0);
  for (std::size_t v = 0; v < n; ++v) ++cluster_size[c.cluster_of[v]];
  TreeScratch scratch(n);
  const std::vector<long>& depth = scratch.depth;
  for (std::size_t q = 0; q < k; ++q) {
    const std::string what = cat("intra-cluster tree of clique ", name(design, c.cliques[q]));
    if (c.intra_trees[q].root != c.cliques[q]) return fail(what + ": not rooted at its clique");
    if (auto r = check_tree(design, c.intra_trees[q], what, scratch); !r) return r;
    bool same = scratch.touched.size() == cluster_size[q];
    for (const std::size_t v : scratch.touched) same = same && c.cluster_of[v] == q;
    if (same) continue;
    for (std::size_t v = 0; v < n; ++v) {  // name the first module in one but not the other
      const bool member = depth[v] >= 0;
      if (member != (c.cluster_of[v] == q)) {
        return fail(cat(what, ": module ", name(design, graph::ModuleId{static_cast<std::uint32_t>(v)}), " is ",
                        member ? "in" : "not in", " the tree but ", member ? "not in" : "in", " the cluster"));
      }
    }
  }

  // Inter-cluster tree: rooted at a clique, reaches every clique, depths are hop distances from the root.
  const std::string what = "inter-cluster tree";
  if (c.inter_tree.root.index() >= n || !is_clique[c.inter_tree.root.index()])
    return fail(what + ": root is not a clique");
  if (auto r = check_tree(design, c.inter_tree, what, scratch); !r) return r;
  const auto root_dist = distances_from(design, c.inter_tree.root);
  for (std::size_t v = 0; v < n; ++v) {
    const auto vid = graph::ModuleId{static_cast<std::uint32_t>(v)};
    if (is_clique[v] && depth[v] < 0) return fail(cat(what, ": clique ", name(design, vid), " is not in the tree"));
    if (depth[v] >= 0 && depth[v] != root_dist[v]) {
      return fail(cat(what, ": module ", name(design, vid), " is at depth ", depth[v], " but ", root_dist[v],
                      " hops from the root"));
    }
  }
  return CheckResult{true, ""};
}

}  // namespace mrs::proofs
