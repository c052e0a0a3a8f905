// SPDX-License-Identifier: BSD-3-Clause
// The face-order condition: a complete no for pairs whose function modules sit on the rim of a planar super in
// an order the sub cannot be drawn in (M-TRAN's wall and stroller: sensors at the two top corners, grips between
// them, wheels along the bottom; a sub whose grips hang in the same branch as two of its wheels cannot be
// drawn with the grips between the sensors and the wheels on the other side).
//
// Claim. Let S2 be connected and planar, fix one planar drawing of it (Boyer–Myrvold), and let W be the boundary
// walk of one face f (a cyclic sequence of corners; a module may occur at several corners). Cut W into arcs:
// maximal runs of corners on which the same function classes of the sub can be placed (corners where no class
// can go are skipped). Suppose an embedding h of S1 exists, and for each function module u of S1 let a(u) be an
// arc with a corner at h(u), or "off" when h(u) is not on W. Then the graph S1 + gadget is planar, where the
// gadget has one new vertex z_i per arc i used by some a(u), joined in a cycle in the arcs' cyclic order, an apex
// joined to every z_i, and an edge z_{a(u)} u for every u not off.
// Proof. The image H of S1 (images plus paths) is a subdivision of S1 drawn inside the drawing of S2, so it
// avoids the open disc f. Put the gadget inside f: z_i next to arc i, its edges to the corners of the images
// assigned to it (those corners are consecutive along W among the assigned ones, since the arcs are disjoint
// runs), the cycle of z's and the apex inside f too. Nothing crosses; contracting H's paths back to links gives
// a planar drawing of S1 + gadget.
// The test. We do not know h, so every assignment a that respects capacities (no more modules of a class in an
// arc, or off, than that arc, or the rest of S2, has distinct modules for the class) is a case; if for some
// face every case gives a non-planar graph, no embedding exists. A case with fewer than three arcs used cannot
// be refuted this way, so it passes. Cases are bounded (kFaceOrderMaxCases in all); past the bound the test
// passes (says nothing), so it stays sound.
//
// Domains are the plain ones (functions ⊆, degree ≥). The tests check every no against the brute-force
// topological-minor oracle.

#include "face_order.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "mrs/graph/algorithms.hpp"

namespace mrs::embedding::detail {
namespace {

constexpr int kOff = -1;
constexpr std::uint64_t kEmbeddings = 8;  // planar embeddings of the super tried

struct Member {
  std::size_t module;
  std::size_t klass;
  std::vector<int> options;  // arcs (>= 0) and kOff
};

class FaceCase {
 public:
  FaceCase(const graph::Design& sub, std::vector<Member> members, std::vector<std::map<int, int>> capacity,
           std::size_t& budget)
      : sub_(sub),
        members_(std::move(members)),
        capacity_(std::move(capacity)),
        budget_(budget),
        choice_(members_.size(), kOff),
        used_(capacity_.size()) {}

  /// True when every case of this face is non-planar (a proof of no); false when one case is planar, or the
  /// budget ran out.
  bool refuted() {
    exhausted_ = false;
    const bool all_fail = !some_case_planar(0);
    return all_fail && !exhausted_;
  }

  /// Complete cases visited (all of them, after refuted() returned true).
  std::size_t cases() const { return cases_; }

 private:
  bool some_case_planar(std::size_t i) {
    if (exhausted_) return true;
    if (++nodes_ > kMaxNodes) {
      exhausted_ = true;
      return true;
    }
    if (i == members_.size()) {
      if (budget_ == 0) {
        exhausted_ = true;
        return true;
      }
      --budget_;
      ++cases_;
      return planar_with_gadget();
    }
    const Member& m = members_[i];
    for (const int arc : m.options) {
      int& taken = used_[m.klass][arc];
      if (taken >= capacity_[m.klass][arc]) continue;
      ++taken;
      choice_[i] = arc;
      const bool planar = some_case_planar(i + 1);
      --taken;
      if (planar) return true;
    }
    return false;
  }

  bool planar_with_gadget() const {
    std::vector<int> arcs;
    for (const int a : choice_)
      if (a != kOff) arcs.push_back(a);
    std::sort(arcs.begin(), arcs.end());
    arcs.erase(std::unique(arcs.begin(), arcs.end()), arcs.end());
    if (arcs.size() < 3) return true;  // nothing to refute with fewer than three arcs
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const auto& link : sub_.links()) edges.emplace_back(link.a.value, link.b.value);
    const auto n1 = static_cast<std::uint32_t>(sub_.module_count());
    std::map<int, std::uint32_t> z;
    for (std::size_t k = 0; k < arcs.size(); ++k) z[arcs[k]] = n1 + static_cast<std::uint32_t>(k);
    const std::uint32_t apex = n1 + static_cast<std::uint32_t>(arcs.size());
    for (std::size_t k = 0; k < arcs.size(); ++k) {
      edges.emplace_back(z[arcs[k]], z[arcs[(k + 1) % arcs.size()]]);
      edges.emplace_back(z[arcs[k]], apex);
    }
    for (std::size_t i = 0; i < members_.size(); ++i) {
      if (choice_[i] != kOff) edges.emplace_back(static_cast<std::uint32_t>(members_[i].module), z.at(choice_[i]));
    }
    return graph::is_planar(apex + 1, edges);
  }

  const graph::Design& sub_;
  std::vector<Member> members_;
  std::vector<std::map<int, int>> capacity_;  // per class: arc (or kOff) -> distinct super modules there
  std::size_t& budget_;
  std::vector<int> choice_;
  std::vector<std::map<int, int>> used_;
  bool exhausted_ = false;
  std::size_t nodes_ = 0;
  std::size_t cases_ = 0;
  static constexpr std::size_t kMaxNodes = 1'000'000;  // partial cases per face, a bound on the enumeration
};

// The modules left after peeling leaves again and again (the 2-core), marked 0 in `peeled`.
std::vector<char> peel_leaves(const graph::Design& super) {
  const std::size_t n = super.module_count();
  std::vector<std::size_t> degree(n);
  for (std::size_t v = 0; v < n; ++v)
    degree[v] = super.neighbours(graph::ModuleId{static_cast<std::uint32_t>(v)}).size();
  std::vector<char> peeled(n, 0);
  std::vector<std::size_t> stack;
  for (std::size_t v = 0; v < n; ++v)
    if (degree[v] <= 1) stack.push_back(v);
  while (!stack.empty()) {
    const std::size_t v = stack.back();
    stack.pop_back();
    if (peeled[v]) continue;
    peeled[v] = 1;
    for (const graph::ModuleId w : super.neighbours(graph::ModuleId{static_cast<std::uint32_t>(v)})) {
      if (!peeled[w.index()] && --degree[w.index()] <= 1) stack.push_back(w.index());
    }
  }
  return peeled;
}

// Pendant modules in preorder under their core root, per root.
std::vector<std::vector<graph::ModuleId>> pendant_trees(const graph::Design& super, const std::vector<char>& peeled,
                                                        const std::vector<graph::ModuleId>& core) {
  std::vector<std::vector<graph::ModuleId>> pendant(super.module_count());
  for (const graph::ModuleId root : core) {
    std::vector<std::pair<graph::ModuleId, graph::ModuleId>> todo;  // (module, parent)
    for (const graph::ModuleId w : super.neighbours(root))
      if (peeled[w.index()]) todo.emplace_back(w, root);
    std::reverse(todo.begin(), todo.end());
    while (!todo.empty()) {
      const auto [x, parent] = todo.back();
      todo.pop_back();
      pendant[root.index()].push_back(x);
      const auto nb = super.neighbours(x);
      for (auto it = nb.rbegin(); it != nb.rend(); ++it)
        if (*it != parent && peeled[it->index()]) todo.emplace_back(*it, x);
    }
  }
  return pendant;
}

// A maximal path of core-degree-2 modules between two other modules u != w.
struct Chain {
  std::uint32_t u, w;
  std::vector<graph::ModuleId> inner;  // from u to w
};

std::vector<Chain> chains_of(const graph::Design& core_design) {
  const std::size_t m = core_design.module_count();
  std::vector<std::size_t> core_degree(m);
  for (std::size_t x = 0; x < m; ++x)
    core_degree[x] = core_design.neighbours(graph::ModuleId{static_cast<std::uint32_t>(x)}).size();
  std::vector<Chain> chains;
  std::vector<char> in_chain(m, 0);
  for (std::size_t x = 0; x < m; ++x) {
    if (core_degree[x] != 2 || in_chain[x]) continue;
    // Walk to one end, then collect towards the other.
    std::uint32_t previous = static_cast<std::uint32_t>(x);
    std::uint32_t current = core_design.neighbours(graph::ModuleId{previous})[0].value;
    std::size_t steps = 0;
    while (core_degree[current] == 2 && current != x && steps++ <= m) {
      const auto nb = core_design.neighbours(graph::ModuleId{current});
      const std::uint32_t next = nb[0].value != previous ? nb[0].value : nb[1].value;
      previous = current;
      current = next;
    }
    if (current == x) {  // a cycle of degree-2 modules: no ends
      in_chain[x] = 1;
      continue;
    }
    Chain chain{current, 0, {}};
    std::uint32_t from = current;
    std::uint32_t at = previous;
    while (core_degree[at] == 2) {
      in_chain[at] = 1;
      chain.inner.push_back(graph::ModuleId{at});
      const auto nb = core_design.neighbours(graph::ModuleId{at});
      const std::uint32_t next = nb[0].value != from ? nb[0].value : nb[1].value;
      from = at;
      at = next;
    }
    chain.w = at;
    if (chain.u != chain.w) chains.push_back(std::move(chain));
  }
  return chains;
}

// Every chain not on the face walk whose ends are consecutive on it moved in beside that link.
void widen_by_chains(std::vector<graph::ModuleId>& walk, const std::vector<Chain>& chains, std::size_t m) {
  std::vector<char> on_walk(m, 0);
  for (const graph::ModuleId v : walk) on_walk[v.index()] = 1;
  std::vector<std::vector<graph::ModuleId>> after(walk.size());  // modules moved in after corner i
  std::vector<char> edge_used(walk.size(), 0);
  for (const Chain& chain : chains) {
    if (on_walk[chain.inner.front().index()]) continue;
    for (std::size_t i = 0; i < walk.size(); ++i) {
      const std::uint32_t a = walk[i].value;
      const std::uint32_t b = walk[(i + 1) % walk.size()].value;
      if (edge_used[i] || !((a == chain.u && b == chain.w) || (a == chain.w && b == chain.u))) continue;
      edge_used[i] = 1;
      if (a == chain.u) {
        after[i] = chain.inner;
      } else {
        after[i].assign(chain.inner.rbegin(), chain.inner.rend());
      }
      break;
    }
  }
  std::vector<graph::ModuleId> widened;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    widened.push_back(walk[i]);
    widened.insert(widened.end(), after[i].begin(), after[i].end());
  }
  walk = std::move(widened);
}

// The face walks of embeddings chosen per face: the 2-core of S2 (what is left after peeling leaves again and
// again) gets one planar embedding; for each of its faces f, the pendant trees hanging from the modules of f are
// drawn inside f, at the first corner of their root. Each walk is a valid face walk of some planar drawing of
// S2 (pendant trees can be drawn in any face at their root), listing each pendant module once, in preorder, right
// after its root's corner; a walk that keeps at least one corner of each module is enough for the claim above
// (the arcs of the kept corners are disjoint runs of the full walk). Legs of wheels, which a single embedding
// may hide in a face of their own, then share the face of the sensors and grips.
std::optional<std::vector<std::vector<graph::ModuleId>>> face_walks_with_pendant_trees(const graph::Design& super,
                                                                                       std::uint64_t seed) {
  const std::size_t n = super.module_count();
  const std::vector<char> peeled = peel_leaves(super);
  std::vector<graph::ModuleId> core;
  for (std::size_t v = 0; v < n; ++v)
    if (!peeled[v]) core.push_back(graph::ModuleId{static_cast<std::uint32_t>(v)});
  if (core.size() < 3) return graph::planar_face_walks(super, seed);  // a tree (or nearly): one face is all of it
  const std::vector<std::vector<graph::ModuleId>> pendant = pendant_trees(super, peeled, core);
  const graph::Design core_design = graph::induced_subdesign(super, core);
  auto faces = graph::planar_face_walks(core_design, seed);
  if (!faces) return std::nullopt;
  // Chains of the core (maximal paths of core-degree-2 modules between two other modules u != w) can be drawn
  // in any face next to a link u–w of that face: for each face, every chain that is not on it and whose ends
  // are consecutive on it is moved in (a drawing of S2 where it runs beside that link). M-TRAN's chair has such
  // a bump (two modules on top of its backrest, a sensor among them) that an embedding may tuck inside.
  const std::vector<Chain> chains = chains_of(core_design);
  for (auto& walk : *faces) widen_by_chains(walk, chains, core.size());
  for (auto& walk : *faces) {
    std::vector<graph::ModuleId> full;
    std::vector<char> done(n, 0);
    for (const graph::ModuleId local : walk) {
      const graph::ModuleId v = core[local.index()];
      full.push_back(v);
      if (done[v.index()]) continue;
      done[v.index()] = 1;
      full.insert(full.end(), pendant[v.index()].begin(), pendant[v.index()].end());
    }
    walk = std::move(full);
  }
  return faces;
}

// The function classes of the sub (distinct non-empty function sets) and where their members can go.
struct SubClasses {
  std::vector<std::size_t> labelled;             // the sub's function modules
  std::vector<std::size_t> class_of;             // per sub module, its class (labelled modules only)
  std::size_t classes = 0;                       // how many
  std::vector<std::vector<std::size_t>> domain;  // per labelled module: the super modules it may map to
  std::vector<std::vector<char>> usable;         // per class and super module: some member may map there
  std::vector<int> usable_count;                 // per class: how many super modules it may use
};

// The classes and their members' domains (functions ⊆, degree ≥), or nothing when the test has nothing to say
// (no function module, or an empty domain, which the necessary conditions refute more plainly).
std::optional<SubClasses> function_classes(const graph::Design& sub, const graph::Design& super) {
  const std::size_t n1 = sub.module_count();
  const std::size_t n2 = super.module_count();
  SubClasses out;
  std::map<std::vector<std::string>, std::size_t> class_index;
  out.class_of.assign(n1, 0);
  for (std::size_t u = 0; u < n1; ++u) {
    const auto& f = sub.modules()[u].functions;
    if (f.empty()) continue;
    const auto [it, fresh] = class_index.try_emplace(f.names(), class_index.size());
    (void)fresh;
    out.class_of[u] = it->second;
    out.labelled.push_back(u);
  }
  if (out.labelled.empty()) return std::nullopt;
  out.classes = class_index.size();
  const auto degree1 = [&](std::size_t u) {
    return sub.neighbours(graph::ModuleId{static_cast<std::uint32_t>(u)}).size();
  };
  const auto degree2 = [&](std::size_t v) {
    return super.neighbours(graph::ModuleId{static_cast<std::uint32_t>(v)}).size();
  };
  out.domain.assign(n1, {});  // labelled modules only
  for (const std::size_t u : out.labelled) {
    for (std::size_t v = 0; v < n2; ++v) {
      if (degree2(v) >= degree1(u) && sub.modules()[u].functions.subset_of(super.modules()[v].functions))
        out.domain[u].push_back(v);
    }
    if (out.domain[u].empty()) return std::nullopt;  // the necessary conditions say no more plainly
  }
  // Which classes can use each super module.
  out.usable.assign(out.classes, std::vector<char>(n2, 0));
  for (const std::size_t u : out.labelled)
    for (const std::size_t v : out.domain[u]) out.usable[out.class_of[u]][v] = 1;
  out.usable_count.assign(out.classes, 0);
  for (std::size_t c = 0; c < out.classes; ++c)
    out.usable_count[c] = static_cast<int>(std::count(out.usable[c].begin(), out.usable[c].end(), 1));
  return out;
}

// A face walk cut into arcs: maximal runs of corners with equal non-empty class sets.
struct FaceArcs {
  std::vector<std::size_t> corners;  // corners with a non-empty class set
  std::vector<int> arc_of;           // per corner, its arc (kOff for a corner no class can use)
  int arcs = 0;
};

// The arcs of `walk`, or nothing when there are fewer than three (nothing to order).
std::optional<FaceArcs> arcs_of_walk(const std::vector<graph::ModuleId>& walk, const SubClasses& sc) {
  // Class set per corner, and arcs as maximal runs of equal non-empty class sets.
  FaceArcs out;
  std::vector<std::vector<char>> label(walk.size(), std::vector<char>(sc.classes, 0));
  std::vector<std::size_t>& corners = out.corners;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    bool any = false;
    for (std::size_t c = 0; c < sc.classes; ++c) {
      label[i][c] = sc.usable[c][walk[i].index()];
      any = any || label[i][c];
    }
    if (any) corners.push_back(i);
  }
  if (corners.size() < 3) return std::nullopt;
  std::size_t first = corners.size();
  for (std::size_t j = 0; j < corners.size(); ++j) {
    if (label[corners[(j + corners.size() - 1) % corners.size()]] != label[corners[j]]) {
      first = j;
      break;
    }
  }
  if (first == corners.size()) return std::nullopt;  // one arc: nothing to order
  out.arc_of.assign(walk.size(), kOff);
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const std::size_t i = corners[(first + k) % corners.size()];
    const std::size_t previous = corners[(first + k + corners.size() - 1) % corners.size()];
    if (k == 0 || label[i] != label[previous]) ++out.arcs;
    out.arc_of[i] = out.arcs - 1;
  }
  if (out.arcs < 3) return std::nullopt;
  return out;
}

// The cases of one face: per class its capacities (distinct modules of the class with a corner in each arc, or
// off the walk), per function module its options (the arcs its domain reaches, and kOff).
FaceCase face_case(const graph::Design& sub, const std::vector<graph::ModuleId>& walk, const SubClasses& sc,
                   const FaceArcs& fa, std::size_t& budget) {
  // Arcs of each super module on the walk (a module may have corners in several).
  std::map<std::size_t, std::set<int>> arcs_at;
  for (const std::size_t i : fa.corners) arcs_at[walk[i].index()].insert(fa.arc_of[i]);
  std::vector<std::map<int, int>> capacity(sc.classes);
  for (std::size_t c = 0; c < sc.classes; ++c) {
    int on_walk = 0;
    for (const auto& [v, at] : arcs_at) {
      if (!sc.usable[c][v]) continue;
      ++on_walk;
      for (const int a : at) ++capacity[c][a];
    }
    capacity[c][kOff] = sc.usable_count[c] - on_walk;
  }
  std::vector<Member> members;
  for (const std::size_t u : sc.labelled) {
    std::set<int> options;
    bool off = false;
    for (const std::size_t v : sc.domain[u]) {
      const auto it = arcs_at.find(v);
      if (it == arcs_at.end()) {
        off = true;
      } else {
        options.insert(it->second.begin(), it->second.end());
      }
    }
    Member m{u, sc.class_of[u], {options.begin(), options.end()}};
    if (off) m.options.push_back(kOff);
    members.push_back(std::move(m));
  }
  return FaceCase(sub, std::move(members), std::move(capacity), budget);
}

}  // namespace

FaceOrderRefutation failed_face_order(const graph::Design& sub, const graph::Design& super) {
  const std::size_t n1 = sub.module_count();
  const std::size_t n2 = super.module_count();
  if (n1 == 0 || n1 > n2 || !graph::is_connected(super)) return {};
  const std::optional<SubClasses> classes = function_classes(sub, super);
  if (!classes) return {};

  std::size_t budget = kFaceOrderMaxCases;
  // Several embeddings (seed 0 is Boyer–Myrvold's on the given numbering): each is a fixed drawing, so a face
  // of any of them that refutes every case is a proof; they differ where the super has 2-separations.
  for (std::uint64_t seed = 0; seed < kEmbeddings && budget > 0; ++seed) {
    const auto faces = face_walks_with_pendant_trees(super, seed);
    if (!faces) return {};
    for (std::size_t f = 0; f < faces->size() && budget > 0; ++f) {
      const auto& walk = (*faces)[f];
      if (walk.size() < 3) continue;
      const std::optional<FaceArcs> arcs = arcs_of_walk(walk, *classes);
      if (!arcs) continue;
      FaceCase face = face_case(sub, walk, *classes, *arcs, budget);
      if (face.refuted()) {
        FaceOrderRefutation r;
        r.certificate = proofs::NoCertificate{proofs::FaceOrderCertificate{walk, face.cases()}};
        r.why = "no planar drawing of the sub puts its function modules on face " + std::to_string(f) +
                " of the super (" + std::to_string(walk.size()) + " corners, " + std::to_string(arcs->arcs) +
                " arcs of function classes, embedding " + std::to_string(seed) +
                ") in that face's order (face-order condition)";
        return r;
      }
    }
  }
  return {};
}

}  // namespace mrs::embedding::detail
