// SPDX-License-Identifier: BSD-3-Clause
// The `face-order` certificate (no_certificate.hpp): a face walk of a planar drawing of the super-design, on which
// every placement of the sub's function modules in the walk's order is non-planar. Written from the argument
// below, not from embedding/'s stage; the one piece of code it shares with that stage is graph's planarity test
// (graph::is_planar, Boyer–Myrvold from Boost), a layer below both.
//
// Why the walk is a face walk. Let W = (w_0 … w_{k−1}), k ≥ 3, and G' = S2 plus a wheel: rim vertices c_0 … c_{k−1}
// in a cycle, a hub joined to each, and a spoke c_i w_i. Take a planar drawing of G' (S2 connected). S2 avoids the
// wheel's vertices, so it lies in one face of the drawn wheel; a triangle (hub, c_i, c_{i+1}) would let its spokes
// reach two rim vertices only, so S2 lies on the side of the rim without the hub. The hub's side D of the rim, the
// rim and the open spokes form a connected set that misses S2's drawing: they lie in one face of it, and D is a
// disc that meets S2 nowhere and is joined to w_0 … w_{k−1}, in this cyclic order, by disjoint curves.
//
// Why every case non-planar refutes. An embedding's image H (images and paths) is part of S2's drawing, so it
// misses D and the spokes. For a function module u of S1 on a module h(u) = w_i of the walk, in arc a(u) holding
// corner i, draw the arc's vertex z_{a(u)} inside D next to its run of rim vertices, and the edge z_{a(u)} u along
// the rim vertex c_i and its spoke; arcs are disjoint runs of the rim, so these star edges do not cross; the cycle
// of the z's in the arcs' order and an apex go inside D too. Contracting H's paths gives a planar drawing of S1 plus
// the gadget: so if every case (every a within the capacities, modules with no corner "off") is non-planar, no
// embedding exists. A case with fewer than three arcs used would be planar whenever S1 is: the certificate is
// rejected then. Capacities: distinct images are distinct modules, so no arc (or "off") takes more modules of a
// class than it has distinct modules that class may use.

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "certificate_rules.hpp"
#include "mrs/graph/algorithms.hpp"

namespace mrs::proofs::detail {
namespace {

constexpr int kOff = -1;
// The checker's own bounds on the enumeration (the stage tries at most 4096 cases in all): a certificate that
// needs more is rejected rather than checked for hours.
constexpr std::size_t kMaxCases = 1'000'000;
constexpr std::size_t kMaxNodes = 50'000'000;
using Edges = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

struct Member {
  std::uint32_t module;
  std::size_t klass;
  std::vector<int> options;  // arcs, and kOff
};

class Cases {
 public:
  Cases(const Design& sub, std::vector<Member> members, std::vector<std::map<int, int>> capacity)
      : sub_(sub),
        members_(std::move(members)),
        capacity_(std::move(capacity)),
        choice_(members_.size(), kOff),
        used_(capacity_.size()) {
    for (const auto& l : sub.links()) base_.emplace_back(l.a.value, l.b.value);
  }

  /// Every complete assignment non-planar; counts them in `count`.
  bool all_non_planar(std::size_t i, std::size_t& count, std::string& why) {
    if (++nodes_ > kMaxNodes || count >= kMaxCases) {
      why = "face-order: more than " + std::to_string(kMaxCases) + " cases or " + std::to_string(kMaxNodes) +
            " partial cases, beyond what the checker enumerates";
      return false;
    }
    if (i == members_.size()) {
      ++count;
      return non_planar(why);
    }
    const Member& m = members_[i];
    for (const int arc : m.options) {
      int& taken = used_[m.klass][arc];
      if (taken >= capacity_[m.klass][arc]) continue;
      ++taken;
      choice_[i] = arc;
      const bool ok = all_non_planar(i + 1, count, why);
      --taken;
      if (!ok) return false;
    }
    return true;
  }

 private:
  bool non_planar(std::string& why) const {
    std::vector<int> arcs;
    for (const int a : choice_)
      if (a != kOff) arcs.push_back(a);
    std::sort(arcs.begin(), arcs.end());
    arcs.erase(std::unique(arcs.begin(), arcs.end()), arcs.end());
    std::string assignment;
    for (std::size_t i = 0; i < members_.size(); ++i) {
      assignment += (i ? ", " : "") + name(sub_, ModuleId{members_[i].module}) + " → " +
                    (choice_[i] == kOff ? std::string("off") : "arc " + std::to_string(choice_[i]));
    }
    if (arcs.size() < 3) {
      why = "face-order: the case (" + assignment + ") uses fewer than three arcs, which refutes nothing";
      return false;
    }
    Edges edges = base_;
    const auto n1 = static_cast<std::uint32_t>(sub_.module_count());
    std::map<int, std::uint32_t> z;
    for (std::size_t k = 0; k < arcs.size(); ++k) z[arcs[k]] = n1 + static_cast<std::uint32_t>(k);
    const std::uint32_t apex = n1 + static_cast<std::uint32_t>(arcs.size());
    for (std::size_t k = 0; k < arcs.size(); ++k) {
      edges.emplace_back(z[arcs[k]], z[arcs[(k + 1) % arcs.size()]]);
      edges.emplace_back(z[arcs[k]], apex);
    }
    for (std::size_t i = 0; i < members_.size(); ++i)
      if (choice_[i] != kOff) edges.emplace_back(members_[i].module, z.at(choice_[i]));
    if (graph::is_planar(apex + 1, edges)) {
      why = "face-order: the case (" + assignment + ") can be drawn, so an embedding may place the modules so";
      return false;
    }
    return true;
  }

  const Design& sub_;
  std::vector<Member> members_;
  std::vector<std::map<int, int>> capacity_;
  std::vector<int> choice_;
  std::vector<std::map<int, int>> used_;
  Edges base_;
  std::size_t nodes_ = 0;
};

}  // namespace

CheckResult replay_face_order(const Design& sub, const Design& super, const FaceOrderCertificate& c) {
  const std::size_t n1 = sub.module_count();
  const std::size_t n2 = super.module_count();
  const std::size_t k = c.walk.size();
  if (k < 3) return fail("face-order: a face walk needs at least three corners");
  for (const ModuleId v : c.walk) {
    if (!valid(super, v))
      return fail("face-order: module index " + std::to_string(v.value) + " is not in the super-design");
  }
  std::size_t parts = 0;
  (void)components(super, parts);
  if (parts != 1) return fail("face-order: the argument needs a connected super-design");
  // The walk: S2 plus a wheel on its corners must be planar.
  {
    Edges edges;
    for (const auto& l : super.links()) edges.emplace_back(l.a.value, l.b.value);
    const auto rim = static_cast<std::uint32_t>(n2);
    const auto hub = static_cast<std::uint32_t>(n2 + k);
    for (std::size_t i = 0; i < k; ++i) {
      const auto ci = rim + static_cast<std::uint32_t>(i);
      edges.emplace_back(ci, rim + static_cast<std::uint32_t>((i + 1) % k));
      edges.emplace_back(ci, hub);
      edges.emplace_back(ci, c.walk[i].value);
    }
    if (!graph::is_planar(n2 + k + 1, edges)) {
      return fail(
          "face-order: the walk is no face walk of a planar drawing of the super-design (the super with a "
          "wheel on its corners is not planar)");
    }
  }
  // Function classes of the sub, and the super modules each class may use.
  std::map<std::vector<std::string>, std::size_t> class_index;
  std::vector<std::uint32_t> labelled;
  std::vector<std::size_t> class_of(n1, 0);
  for (std::size_t u = 0; u < n1; ++u) {
    const auto& f = sub.modules()[u].functions;
    if (f.empty()) continue;
    class_of[u] = class_index.try_emplace(f.names(), class_index.size()).first->second;
    labelled.push_back(static_cast<std::uint32_t>(u));
  }
  if (labelled.empty()) return fail("face-order: the sub-design has no function module");
  const std::size_t classes = class_index.size();
  std::vector<std::vector<char>> usable(classes, std::vector<char>(n2, 0));
  std::vector<std::vector<std::uint32_t>> domain(n1);
  for (const std::uint32_t u : labelled) {
    for (std::size_t v = 0; v < n2; ++v) {
      if (compatible(sub, ModuleId{u}, super, ModuleId{static_cast<std::uint32_t>(v)})) {
        domain[u].push_back(static_cast<std::uint32_t>(v));
        usable[class_of[u]][v] = 1;
      }
    }
  }
  // Corner labels (the classes that may use the corner's module) and arcs: maximal cyclic runs of equal labels.
  std::vector<std::vector<char>> label(k, std::vector<char>(classes, 0));
  std::vector<std::size_t> corners;
  for (std::size_t i = 0; i < k; ++i) {
    bool any = false;
    for (std::size_t cl = 0; cl < classes; ++cl) {
      label[i][cl] = usable[cl][c.walk[i].index()];
      any = any || label[i][cl];
    }
    if (any) corners.push_back(i);
  }
  std::size_t first = corners.size();
  for (std::size_t j = 0; j < corners.size(); ++j) {
    if (label[corners[(j + corners.size() - 1) % corners.size()]] != label[corners[j]]) {
      first = j;
      break;
    }
  }
  if (first == corners.size()) return fail("face-order: the walk's corners form one arc at most, which orders nothing");
  std::vector<int> arc_of(k, kOff);
  int arcs = 0;
  for (std::size_t j = 0; j < corners.size(); ++j) {
    const std::size_t i = corners[(first + j) % corners.size()];
    const std::size_t previous = corners[(first + j + corners.size() - 1) % corners.size()];
    if (j == 0 || label[i] != label[previous]) ++arcs;
    arc_of[i] = arcs - 1;
  }
  if (arcs < 3) return fail("face-order: the walk has " + std::to_string(arcs) + " arcs, fewer than three");
  std::map<std::size_t, std::set<int>> arcs_at;
  for (const std::size_t i : corners) arcs_at[c.walk[i].index()].insert(arc_of[i]);
  std::vector<std::map<int, int>> capacity(classes);
  for (std::size_t cl = 0; cl < classes; ++cl) {
    int on_walk = 0;
    int total = 0;
    for (std::size_t v = 0; v < n2; ++v) total += usable[cl][v];
    for (const auto& [v, at] : arcs_at) {
      if (!usable[cl][v]) continue;
      ++on_walk;
      for (const int a : at) ++capacity[cl][a];
    }
    capacity[cl][kOff] = total - on_walk;
  }
  std::vector<Member> members;
  for (const std::uint32_t u : labelled) {
    std::set<int> options;
    bool off = false;
    for (const std::uint32_t v : domain[u]) {
      const auto it = arcs_at.find(v);
      if (it == arcs_at.end()) {
        off = true;
      } else {
        options.insert(it->second.begin(), it->second.end());
      }
    }
    Member m{u, class_of[u], {options.begin(), options.end()}};
    if (off) m.options.push_back(kOff);
    members.push_back(std::move(m));
  }
  Cases cases(sub, std::move(members), std::move(capacity));
  std::size_t count = 0;
  std::string why;
  if (!cases.all_non_planar(0, count, why)) return fail(why);
  if (count != c.cases) {
    return fail("face-order: the walk gives " + std::to_string(count) + " cases, not " + std::to_string(c.cases));
  }
  return pass();
}

}  // namespace mrs::proofs::detail
