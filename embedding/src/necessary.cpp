// SPDX-License-Identifier: BSD-3-Clause
// The necessary conditions of decide() (necessary.hpp), each with its certificate of no for proofs/.
#include "necessary.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mrs/graph/algorithms.hpp"

namespace mrs::embedding::detail {
namespace {

bool is_forest(const graph::Design& d) { return d.link_count() + graph::component_count(d) == d.module_count(); }

/// Modules grouped by (functions, degree), with their counts: the classes of the capacity matching below.
struct ModuleClass {
  const graph::FunctionSet* functions;
  std::size_t degree;
  std::size_t count;
};

/// The classes of `d`, and in `class_of` each module's class.
std::vector<ModuleClass> module_classes(const graph::Design& d, std::vector<std::size_t>& class_of) {
  std::map<std::pair<std::vector<std::string>, std::size_t>, std::size_t> index;
  std::vector<ModuleClass> classes;
  class_of.clear();
  for (const graph::ModuleId m : d.ids()) {
    const auto key = std::make_pair(d.module(m).functions.names(), d.degree(m));
    const auto [it, fresh] = index.try_emplace(key, classes.size());
    if (fresh) classes.push_back({&d.module(m).functions, d.degree(m), 0});
    ++classes[it->second].count;
    class_of.push_back(it->second);
  }
  return classes;
}

/// The largest number of sub modules that can be given distinct super modules with functions(u) ⊆ functions(v)
/// and deg(v) ≥ deg(u), and when that is fewer than all of them a Hall set that shows it.
struct CompatibleMatching {
  std::size_t size = 0;
  std::optional<proofs::HallCertificate> hall;
};

/// A maximum flow from sub classes to super classes (augmenting paths on the class graph, which has a few dozen
/// nodes on robot designs however many modules they have). When it does not saturate M1, the classes the last
/// search reached from spare sub classes are a Hall violator (König): the reached super classes are exactly their
/// compatible classes, all saturated by flow from them, so they hold fewer modules than the reached sub classes.
CompatibleMatching compatible_matching(const graph::Design& sub, const graph::Design& super) {
  std::vector<std::size_t> left_of;
  std::vector<std::size_t> right_of;
  const std::vector<ModuleClass> left = module_classes(sub, left_of);
  const std::vector<ModuleClass> right = module_classes(super, right_of);
  const std::size_t nl = left.size();
  const std::size_t nr = right.size();
  std::vector<std::vector<std::size_t>> edges(nl);
  for (std::size_t i = 0; i < nl; ++i) {
    for (std::size_t j = 0; j < nr; ++j) {
      if (right[j].degree >= left[i].degree && left[i].functions->subset_of(*right[j].functions)) edges[i].push_back(j);
    }
  }
  std::vector<std::size_t> left_free(nl);
  std::vector<std::size_t> right_free(nr);
  for (std::size_t i = 0; i < nl; ++i) left_free[i] = left[i].count;
  for (std::size_t j = 0; j < nr; ++j) right_free[j] = right[j].count;
  std::vector<std::vector<std::size_t>> flow(nl, std::vector<std::size_t>(nr, 0));
  std::size_t total = 0;
  constexpr std::size_t kUnseen = std::numeric_limits<std::size_t>::max();
  // Breadth-first augmenting paths: source -> left class (spare count) -> right class -> (back along flow) ...
  // -> right class with spare count -> sink. Nodes: left 0..nl-1, right nl..nl+nr-1.
  for (;;) {
    std::vector<std::size_t> parent(nl + nr, kUnseen);
    std::vector<std::size_t> queue;
    for (std::size_t i = 0; i < nl; ++i) {
      if (left_free[i] > 0) {
        parent[i] = i;
        queue.push_back(i);
      }
    }
    std::size_t end = kUnseen;
    for (std::size_t head = 0; head < queue.size() && end == kUnseen; ++head) {
      const std::size_t node = queue[head];
      if (node < nl) {
        for (const std::size_t j : edges[node]) {
          if (parent[nl + j] != kUnseen) continue;
          parent[nl + j] = node;
          if (right_free[j] > 0) {
            end = nl + j;
            break;
          }
          queue.push_back(nl + j);
        }
      } else {
        const std::size_t j = node - nl;
        for (std::size_t i = 0; i < nl; ++i) {
          if (flow[i][j] > 0 && parent[i] == kUnseen) {
            parent[i] = node;
            queue.push_back(i);
          }
        }
      }
    }
    if (end == kUnseen) {
      CompatibleMatching out;
      out.size = total;
      if (total < sub.module_count()) {
        // Closed, as the certificate asks: every sub class whose compatible classes were all reached.
        std::vector<char> left_in(nl, 0);
        for (std::size_t i = 0; i < nl; ++i) {
          left_in[i] =
              std::all_of(edges[i].begin(), edges[i].end(), [&](std::size_t j) { return parent[nl + j] != kUnseen; });
        }
        proofs::HallCertificate hall;
        for (const graph::ModuleId m : sub.ids()) {
          if (left_in[left_of[m.index()]] != 0) hall.sub.push_back(m);
        }
        std::vector<char> right_in(nr, 0);
        for (std::size_t i = 0; i < nl; ++i) {
          if (left_in[i] == 0) continue;
          for (const std::size_t j : edges[i]) right_in[j] = 1;
        }
        for (const graph::ModuleId m : super.ids()) {
          if (right_in[right_of[m.index()]] != 0) hall.super.push_back(m);
        }
        if (hall.super.size() < hall.sub.size()) out.hall = std::move(hall);
      }
      return out;
    }
    // Bottleneck along the path, then push.
    std::size_t amount = right_free[end - nl];
    for (std::size_t node = end;;) {
      const std::size_t prev = parent[node];
      if (node >= nl) {
        // prev is a left class, forward edge of unbounded capacity
      } else if (prev == node) {
        amount = std::min(amount, left_free[node]);
        break;
      } else {
        amount = std::min(amount, flow[node][prev - nl]);  // backward along flow
      }
      node = prev;
    }
    right_free[end - nl] -= amount;
    for (std::size_t node = end;;) {
      const std::size_t prev = parent[node];
      if (node >= nl) {
        flow[prev][node - nl] += amount;
      } else if (prev == node) {
        left_free[node] -= amount;
        break;
      } else {
        flow[node][prev - nl] -= amount;
      }
      node = prev;
    }
    total += amount;
  }
}

/// Cycle rank |L| − |M| + components: the number of independent cycles.
std::size_t cycle_rank(const graph::Design& d) { return d.link_count() + graph::component_count(d) - d.module_count(); }

std::size_t largest_component(const graph::Design& d) {
  std::vector<std::size_t> sizes(graph::component_count(d), 0);
  for (const std::uint32_t c : graph::component_labels(d)) ++sizes[c];
  return sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());
}

Refutation counted(std::string why, proofs::CountedClass c, std::size_t sub_count, std::size_t super_count,
                   std::size_t degree = 0) {
  return {std::move(why), proofs::NoCertificate{proofs::CountingCertificate{c, degree, sub_count, super_count}}};
}

}  // namespace

// The first failed necessary condition, or nothing. Each is implied by Def. 3, so a failure is a
// complete no: h is injective, functions(m) ⊆ functions(h(m)) and every path leaves h(m) through its own link
// (so deg(h(m)) ≥ deg(m)): a matching of sub modules to distinct such super modules saturates M1 (this implies
// the function counts and, for every k, the counts of modules of degree ≥ k, branch vertices included); paths
// are edge-disjoint (|L1| ≤ |L2|); the union of the paths is a subdivision of S1 inside S2, and subdividing keeps
// the cycle rank while a subgraph cannot have more, so rank(S1) ≤ rank(S2) (a cycle into a forest is the case
// rank 0); a connected component of S1 lies in one component of S2; and the union of the paths in a tree S2 is a
// subtree with as many leaves as S1, each of which extends to its own leaf of S2.
std::optional<Refutation> failed_necessary_condition(const graph::Design& sub, const graph::Design& super,
                                                     bool both_trees) {
  using proofs::CountedClass;
  if (sub.module_count() > super.module_count()) {
    return counted("the sub-design has more modules than the super-design", CountedClass::modules, sub.module_count(),
                   super.module_count());
  }
  if (sub.link_count() > super.link_count()) {
    return counted("the sub-design has more links than the super-design", CountedClass::links, sub.link_count(),
                   super.link_count());
  }
  std::map<std::size_t, std::size_t> at_least_sub;
  std::map<std::size_t, std::size_t> at_least_super;
  for (const graph::ModuleId m : sub.ids()) ++at_least_sub[sub.degree(m)];
  for (const graph::ModuleId m : super.ids()) ++at_least_super[super.degree(m)];
  // Count modules of degree ≥ k for each k, from the top down.
  std::size_t count_sub = 0;
  for (auto it = at_least_sub.rbegin(); it != at_least_sub.rend(); ++it) {
    count_sub += it->second;
    std::size_t count_super = 0;
    for (auto jt = at_least_super.rbegin(); jt != at_least_super.rend() && jt->first >= it->first; ++jt) {
      count_super += jt->second;
    }
    if (count_sub > count_super && it->first > 0) {
      return counted(std::to_string(count_sub) + " modules of the sub-design have degree at least " +
                         std::to_string(it->first) + ", only " + std::to_string(count_super) + " of the super-design",
                     CountedClass::degree_at_least, count_sub, count_super, it->first);
    }
  }
  if (const std::size_t r1 = cycle_rank(sub), r2 = cycle_rank(super); r1 > r2) {
    const std::string why =
        is_forest(super) && !is_forest(sub)
            ? "the sub-design has a cycle and the super-design has none"
            : "the sub-design has cycle rank " + std::to_string(r1) + ", the super-design only " + std::to_string(r2);
    return counted(why, CountedClass::cycle_rank, r1, r2);
  }
  if (const std::size_t c1 = largest_component(sub), c2 = largest_component(super); c1 > c2) {
    return counted("a connected part of the sub-design has " + std::to_string(c1) +
                       " modules, the largest of the super-design only " + std::to_string(c2),
                   CountedClass::largest_component, c1, c2);
  }
  if (CompatibleMatching matched = compatible_matching(sub, super); matched.size < sub.module_count()) {
    Refutation r;
    r.why = "only " + std::to_string(matched.size) + " of the " + std::to_string(sub.module_count()) +
            " sub modules can be given distinct super modules with their functions and at least their degree";
    if (matched.hall) {
      r.why += " (" + std::to_string(matched.hall->sub.size()) + " of them fit only " +
               std::to_string(matched.hall->super.size()) + " super modules)";
      r.certificate = proofs::NoCertificate{std::move(*matched.hall)};
    }
    return r;
  }
  if (both_trees && sub.module_count() >= 2) {
    const std::size_t leaves_sub = graph::degree_stats(sub).leaves;
    const std::size_t leaves_super = graph::degree_stats(super).leaves;
    if (leaves_sub > leaves_super) {
      return counted("the sub-tree has " + std::to_string(leaves_sub) + " leaves, the super-tree only " +
                         std::to_string(leaves_super),
                     CountedClass::leaves, leaves_sub, leaves_super);
    }
  }
  return std::nullopt;
}

/// A complete no from a necessary condition that failed for `refutation.why`, with its certificate; without
/// one, `uncertified` says why.
StageOutcome necessary_no(Refutation refutation, std::string uncertified) {
  StageOutcome out;
  out.answer = Answer::no;
  out.stage = Stage::necessary;
  out.note = "necessary condition failed: " + refutation.why;
  out.certificate = std::move(refutation.certificate);
  if (!out.certificate) {
    out.uncertified = uncertified.empty() ? "the necessary condition gave no certificate" : std::move(uncertified);
  }
  return out;
}

}  // namespace mrs::embedding::detail
