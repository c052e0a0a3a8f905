// SPDX-License-Identifier: BSD-3-Clause
// decide(): dispatch over the algorithms of docs/design/embedding.md and the gate through proofs::check_embedding. The
// soundness rules of the spanning method live here: a yes from SET on a spanning tree of S2 is a yes for S2 (its paths
// use links of S2), a no is never taken as a no, and with a cyclic S1 the spanning method says nothing.

#include "mrs/embedding/embed.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <vector>
#include <string>
#include <utility>

#include "exact_search.hpp"
#include "exit_condition.hpp"
#include "face_order.hpp"
#include "monomorphism.hpp"
#include "placement.hpp"
#include "stretch.hpp"
#include "topological.hpp"
#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/algorithms.hpp"
#include "stage.hpp"
#include "tree_set.hpp"

namespace mrs::embedding {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kEnergyPerMessage = 0.2;
constexpr double kEnergyPerEmbeddedModule = 0.8;

bool tree_only(Algorithm a) {
  return a == Algorithm::set || a == Algorithm::set_naive || a == Algorithm::fset || a == Algorithm::fset_uniform ||
         a == Algorithm::fset_ranked;
}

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

/// The first failed necessary condition, or nothing. Each is implied by Def. 3, so a failure is a
/// complete no: h is injective, functions(m) ⊆ functions(h(m)) and every path leaves h(m) through its own link
/// (so deg(h(m)) ≥ deg(m)): a matching of sub modules to distinct such super modules saturates M1 (this implies
/// the function counts and, for every k, the counts of modules of degree ≥ k, branch vertices included); paths
/// are edge-disjoint (|L1| ≤ |L2|); the union of the paths is a subdivision of S1 inside S2, and subdividing keeps
/// the cycle rank while a subgraph cannot have more, so rank(S1) ≤ rank(S2) (a cycle into a forest is the case
/// rank 0); a connected component of S1 lies in one component of S2; and the union of the paths in a tree S2 is a
/// subtree with as many leaves as S1, each of which extends to its own leaf of S2.
/// A failed necessary condition: why, in words, and its certificate (none only if the Hall set could not be
/// extracted, which would be a bug the checker would then report).
struct Refutation {
  std::string why;
  std::optional<proofs::NoCertificate> certificate;
};

Refutation counted(std::string why, proofs::CountedClass c, std::size_t sub_count, std::size_t super_count,
                   std::size_t degree = 0) {
  return {std::move(why), proofs::NoCertificate{proofs::CountingCertificate{c, degree, sub_count, super_count}}};
}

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

using detail::StageLimits;
using detail::StageOutcome;

/// The limits of one stage: decide()'s deadline (or a share of it), the stage's node limit, the seed and the tree
/// algorithms' memory limit.
StageLimits limits_of(const EmbedParams& p, const mrs::Deadline& deadline, std::uint64_t node_limit) {
  return StageLimits{deadline, node_limit, p.seed, p.table_memory_limit_bytes};
}

/// The algorithm a result names: the one asked for, except that `exact` on two trees names SET, which it runs,
/// and `auto` names the stage of its pipeline that answered ("auto" itself for the empty design, a necessary
/// condition, a rooted tree variant and the topological search).
Algorithm answering_algorithm(Algorithm asked, Stage stage) {
  if (asked == Algorithm::exact && stage == Stage::set) return Algorithm::set;
  if (asked != Algorithm::automatic) return asked;
  switch (stage) {
    case Stage::set:
      return Algorithm::set;
    case Stage::spanning:
      return Algorithm::spanning;
    case Stage::placement:
      return Algorithm::placement;
    case Stage::monomorphism:
      return Algorithm::monomorphism;
    case Stage::stretch:
      return Algorithm::stretch;
    case Stage::exact:
      return Algorithm::exact;
    case Stage::empty:
    case Stage::necessary:
    case Stage::set_rootings:
    case Stage::topological:
      return Algorithm::automatic;
  }
  return Algorithm::automatic;
}

StageOutcome run_tree_algorithm(const graph::Design& sub, const graph::Design& super, Algorithm algorithm,
                                const EmbedParams& p, const StageLimits& limits) {
  switch (algorithm) {
    case Algorithm::set_naive:
      return detail::set_rootings(sub, super, detail::RootOrder::random, p.ts_percent, limits);
    case Algorithm::fset:
      return detail::fset_two_stage(sub, super, p.ts_percent, p.fset_stop_after_candidates, limits);
    case Algorithm::fset_uniform:
      return detail::set_rootings(sub, super, detail::RootOrder::fset_sample, p.ts_percent, limits);
    case Algorithm::fset_ranked:
      return detail::set_rootings(sub, super, detail::RootOrder::ranked, p.ts_percent, limits);
    default:
      return detail::set_two_pass(sub, super, limits);
  }
}

/// A tree algorithm; a no of a rooted variant (naive SET, the FSETs) gets the certificate of a two-pass SET run
/// (one more pass over the tables, cheaper than the rootings), since their rootings keep no tables.
StageOutcome run_tree(const graph::Design& sub, const graph::Design& super, Algorithm algorithm, const EmbedParams& p,
                      const StageLimits& limits) {
  StageOutcome out = run_tree_algorithm(sub, super, algorithm, p, limits);
  if (out.answer != Answer::no || out.certificate) return out;
  if (!out.exact) {
    out.uncertified = "a no after the candidates alone is not exact, so it has no certificate";
    return out;
  }
  StageOutcome set = detail::set_two_pass(sub, super, limits);
  if (set.answer == Answer::no && set.certificate) {
    out.certificate = std::move(set.certificate);
  } else {
    out.uncertified = "the two-pass SET run for its tree table did not finish: " + set.note;
  }
  return out;
}

/// The monomorphism stage in embedding's terms: yes with a witness, or undecided ("no monomorphism" is not a no
/// for embedding, except when both designs have as many modules).
StageOutcome run_monomorphism(const graph::Design& sub, const graph::Design& super, const StageLimits& limits) {
  StageOutcome out = detail::find_monomorphism(sub, super, limits);
  if (out.answer != Answer::no) return out;
  if (sub.module_count() == super.module_count()) {
    // h is then a bijection: every super module is an image, no path has an interior, so every link maps to
    // one link and an embedding is exactly a monomorphism. Its absence is a complete no.
    out.note += "; with as many sub as super modules every path has length 1, so this is a no";
    // The monomorphism search keeps no proof log. The exit condition's log certifies the no when it refutes the
    // pair too (cheap at the sizes it takes: snake 100 into wheel 100); else the complete search, which logs its
    // tree, when it refutes the pair within the same limits (every super module is an image: it routes links only).
    if (detail::ExitRefutation exit = detail::failed_exit_condition(sub, super); exit.certificate) {
      out.note += "; " + exit.why;
      out.certificate = std::move(exit.certificate);
      return out;
    }
    StageOutcome logged = detail::exact_search(sub, super, limits);
    detail::add_work(out.stats, logged.stats);
    if (logged.answer == Answer::no && logged.certificate) {
      out.certificate = std::move(logged.certificate);
    } else {
      out.uncertified = "the monomorphism search keeps no proof log, and the complete search run for one " +
                        std::string(logged.answer == Answer::undecided ? "did not finish: " + logged.note
                                                                       : "gave none: " + logged.uncertified);
    }
    MRS_ASSERT(logged.answer != Answer::yes, "the complete search found an embedding where no monomorphism exists");
  } else {
    out.answer = Answer::undecided;
    out.note += "; a link may still map to a longer path, so this is not a no";
  }
  return out;
}

/// SET on up to `spanning_trees` random spanning trees of a connected, cyclic S2. Only a yes is kept; otherwise
/// the outcome is undecided (a no on a spanning tree says nothing about S2). Work is summed over the trees.
StageOutcome run_spanning(const graph::Design& sub, const graph::Design& super, const EmbedParams& p,
                          const mrs::Deadline& deadline) {
  StageOutcome out;
  out.stage = Stage::spanning;
  for (std::size_t i = 0; i < p.spanning_trees; ++i) {
    if (deadline.expired()) {
      out.note = "time limit reached after " + std::to_string(i) + " spanning trees";
      return out;
    }
    const graph::Design tree = graph::random_spanning_tree(super, p.seed + i);
    StageOutcome t = detail::set_two_pass(sub, tree, limits_of(p, deadline, p.node_limit));
    detail::add_work(out.stats, t.stats);
    if (t.answer == Answer::yes) {
      out.answer = Answer::yes;
      out.witness = std::move(t.witness);
      out.note = "SET found an embedding into random spanning tree " + std::to_string(i + 1) + " of " +
                 std::to_string(p.spanning_trees);
      return out;
    }
  }
  out.note = "no embedding into " + std::to_string(p.spanning_trees) +
             " random spanning trees; a no on a spanning tree is not a no for the super-design";
  return out;
}

/// A complete no from a necessary condition that failed for `refutation.why`, with its certificate; without
/// one, `uncertified` says why.
StageOutcome necessary_no(Refutation refutation, std::string uncertified = "") {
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

// Pairs with |M1|·|M2| up to this go to the complete search (with kTinyExactNodes) before the topological search.
constexpr std::size_t kTinyPair = 144;
constexpr std::uint64_t kTinyExactNodes = 200'000;
// The node limit of the topological probe that runs before the exit and face-order conditions.
constexpr std::uint64_t kProbeNodes = 4'000;

/// `automatic` on a pair that is not two trees (docs/design/embedding.md, "Lattice designs"): the cheap complete stages
/// first, each yes a certificate, then the topological search; one deadline for all. The note lists what each stage
/// said, and the work of every stage that ran is summed into the answer's.
StageOutcome run_pipeline(const graph::Design& sub, const graph::Design& super, bool sub_tree, const EmbedParams& p,
                          const mrs::Deadline& deadline) {
  std::string notes;
  EmbedStats work;
  const auto finish = [&](StageOutcome&& r) {
    detail::add_work(r.stats, work);
    r.note = notes + r.note;
    return std::move(r);
  };
  const auto remember = [&](const StageOutcome& r, const char* what) {
    detail::add_work(work, r.stats);
    notes += std::string(what) + ": " + r.note + "; ";
  };
  if (detail::placement_applies(sub, super)) {
    StageOutcome placed = detail::find_placement(sub, super, limits_of(p, deadline, p.node_limit));
    if (placed.answer == Answer::yes) return finish(std::move(placed));
    remember(placed, "placement");
  }
  if (sub_tree && graph::is_connected(super)) {
    StageOutcome spanning = run_spanning(sub, super, p, deadline);
    if (spanning.answer == Answer::yes) return finish(std::move(spanning));
    remember(spanning, "spanning");
  }
  {
    // A third of the remaining time at most, so that the later stages keep their share.
    StageOutcome mono =
        run_monomorphism(sub, super, limits_of(p, deadline.share(1.0 / 3.0), p.monomorphism_node_limit));
    if (mono.answer != Answer::undecided) return finish(std::move(mono));
    remember(mono, "monomorphism");
  }
  if (detail::placement_applies(sub, super)) {
    StageOutcome stretched =
        detail::find_stretched_placement(sub, super, limits_of(p, deadline.share(0.5), p.stretch_node_limit));
    if (stretched.answer == Answer::yes) return finish(std::move(stretched));
    remember(stretched, "stretch");
  }
  const bool tiny = sub.module_count() * super.module_count() <= kTinyPair;
  if (!tiny) {
    // A short topological probe before the exit and face-order conditions, which take 5-15 ms of CPU on a pair of
    // 30 and 100 modules: the small lattice yes pairs need fewer nodes (chair 30 into chair 100: 2 806, wall 30
    // into wall 100: 407), and a no pays at most kProbeNodes nodes for it (the full search below starts afresh).
    StageOutcome probe = detail::find_topological_embedding(
        sub, super, limits_of(p, deadline.share(0.25), std::min(p.topological_node_limit, kProbeNodes)));
    if (probe.answer == Answer::yes) return finish(std::move(probe));
    work.nodes += probe.stats.nodes;
  }
  {
    // Forced images and exit matchings (exit_condition.cpp proves it), a complete no: a module whose every
    // candidate image lacks room to send each link towards a possible image of its neighbour. Small pairs only
    // (its cost is cubic), and only here, after the cheap stages: it costs milliseconds that a yes need not pay.
    if (detail::ExitRefutation exit = detail::failed_exit_condition(sub, super, deadline); !exit.why.empty()) {
      return finish(necessary_no(Refutation{std::move(exit.why), std::move(exit.certificate)}));
    }
  }
  {
    // Function modules on the rim of a planar super in an order the sub cannot be drawn in (face_order.cpp).
    if (detail::FaceOrderRefutation face = detail::failed_face_order(sub, super); !face.why.empty()) {
      return finish(necessary_no(Refutation{std::move(face.why), std::move(face.certificate)}));
    }
  }
  if (tiny) {
    // Tiny pairs: the complete search decides them in a few thousand nodes, where the topological search, which
    // cannot say no, would spend its whole node limit on a no (0.5 s on a 6-into-7 pair, 20 s under the fuzzer).
    StageOutcome e = detail::exact_search(sub, super, limits_of(p, deadline, kTinyExactNodes));
    if (e.answer != Answer::undecided) return finish(std::move(e));
    work.nodes += e.stats.nodes;  // undecided at its node limit: only its work is kept
  }
  {
    // Nine tenths of the time left: the complete search after it mainly refutes small pairs quickly.
    StageOutcome topo =
        detail::find_topological_embedding(sub, super, limits_of(p, deadline.share(0.9), p.topological_node_limit));
    if (topo.answer == Answer::yes) return finish(std::move(topo));
    remember(topo, "topological");
  }
  return finish(detail::exact_search(sub, super, limits_of(p, deadline, p.node_limit)));
}

/// `--algorithm spanning`: sound only with a tree sub (docs/design/embedding.md), exact when the super is a tree too.
StageOutcome run_spanning_algorithm(const graph::Design& sub, const graph::Design& super, const EmbedParams& p,
                                    const mrs::Deadline& deadline, bool sub_tree, bool super_tree) {
  if (sub_tree && super_tree) {
    StageOutcome out = run_tree(sub, super, Algorithm::set, p, limits_of(p, deadline, p.node_limit));
    out.note = "the super-design is its own spanning tree, so SET's answer is exact";
    return out;
  }
  if (sub_tree && graph::is_connected(super)) return run_spanning(sub, super, p, deadline);
  StageOutcome out;
  out.stage = Stage::spanning;
  out.note = !sub_tree ? "the sub-design is not a tree, so no answer on spanning trees of the super-design is sound"
                       : "the super-design is not connected and has no spanning tree";
  return out;
}

/// The algorithm asked for, on a non-empty sub that passed the necessary conditions.
StageOutcome run_algorithm(const graph::Design& sub, const graph::Design& super, const EmbedParams& p,
                           const mrs::Deadline& deadline, bool sub_tree, bool super_tree) {
  const StageLimits limits = limits_of(p, deadline, p.node_limit);
  const auto with_note = [](StageOutcome&& out, const std::string& note) {
    out.note = note + (out.note.empty() ? "" : "; " + out.note);
    return std::move(out);
  };
  switch (p.algorithm) {
    case Algorithm::set:
    case Algorithm::set_naive:
    case Algorithm::fset:
    case Algorithm::fset_uniform:
    case Algorithm::fset_ranked:
      return run_tree(sub, super, p.algorithm, p, limits);
    case Algorithm::exact:
      // The general search is exponential where SET is polynomial and exact on trees: same question, so SET.
      if (sub_tree && super_tree) {
        return with_note(run_tree(sub, super, Algorithm::set, p, limits),
                         "--algorithm exact on two trees: routed to exact SET (same answer, polynomial)");
      }
      return detail::exact_search(sub, super, limits);
    case Algorithm::placement:
      return detail::find_placement(sub, super, limits);
    case Algorithm::monomorphism:
      return run_monomorphism(sub, super, limits);
    case Algorithm::stretch:
      return detail::find_stretched_placement(sub, super, limits);
    case Algorithm::topological:
      return detail::find_topological_embedding(sub, super, limits_of(p, deadline, p.topological_node_limit));
    case Algorithm::spanning:
      return run_spanning_algorithm(sub, super, p, deadline, sub_tree, super_tree);
    case Algorithm::automatic:
      if (sub_tree && super_tree) {
        return with_note(run_tree(sub, super, Algorithm::set, p, limits), "both designs are trees: exact SET");
      }
      return run_pipeline(sub, super, sub_tree, p, deadline);
  }
  return {};
}

}  // namespace

EmbedResult decide(const graph::Design& sub, const graph::Design& super, const EmbedParams& params) {
  const Clock::time_point start = Clock::now();
  if (params.ts_percent <= 0.0 || params.ts_percent > 100.0) {
    throw InputError(
        "embed", "ts",
        "the training sample Ts must be a percentage in ]0, 100], not " + std::to_string(params.ts_percent));
  }
  const mrs::Deadline& deadline = params.deadline;

  const bool sub_tree = graph::is_tree(sub);
  const bool super_tree = graph::is_tree(super);
  if (tree_only(params.algorithm) && !sub.empty()) {
    for (const auto* d : {&sub, &super}) {
      if (!graph::is_tree(*d)) {
        throw InputError("embed", "",
                         "algorithm " + to_string(params.algorithm) + " needs two trees; the " +
                             (d == &sub ? "sub" : "super") + "-design '" + d->name() +
                             "' is not a tree (use exact, spanning or auto)");
      }
    }
  }

  StageOutcome out;
  std::optional<Refutation> condition;
  if (sub.empty()) {
    out.answer = Answer::yes;
    out.witness = proofs::EmbeddingWitness{};
    out.note = "the empty design embeds in every design";
  } else if (params.necessary_conditions &&
             (condition = failed_necessary_condition(sub, super, sub_tree && super_tree))) {
    out = necessary_no(std::move(*condition));
  } else {
    out = run_algorithm(sub, super, params, deadline, sub_tree, super_tree);
  }

  if (out.answer == Answer::no && !out.certificate && out.uncertified.empty()) {
    out.uncertified = "the " + to_string(out.stage) + " stage gives no certificate yet";
  }

  EmbedResult result;
  result.answer = out.answer;
  result.algorithm = answering_algorithm(params.algorithm, out.stage);
  result.stage = out.stage;
  result.note = std::move(out.note);
  result.stats = std::move(out.stats);
  result.exact = out.exact;
  if (out.answer == Answer::yes) {
    // The gate: no yes leaves the library unless the independent checker accepts it on the original designs.
    MRS_ASSERT(out.witness.has_value(), "a yes must carry a witness");
    const proofs::CheckResult check =
        out.witness ? proofs::check_embedding(sub, super, *out.witness) : proofs::CheckResult{false, "no witness"};
    MRS_ASSERT(check.ok, "an embedding witness failed proofs::check_embedding");
    if (check.ok) {
      result.witness = std::move(out.witness);
    } else {
      result.answer = Answer::undecided;
      result.note = "internal error: the witness of " + to_string(result.algorithm) + " was rejected by the checker (" +
                    check.reason + "), so no answer is given";
    }
  }
  if (out.answer == Answer::no && out.certificate) {
    // The same gate for a no: its certificate must convince the independent checker on the original designs.
    const proofs::CheckResult check = proofs::check_no_embedding(sub, super, *out.certificate);
    MRS_ASSERT(check.ok, "a certificate of no failed proofs::check_no_embedding");
    if (check.ok) {
      result.certificate = std::move(out.certificate);
    } else {
      result.answer = Answer::undecided;
      result.note = "internal error: the " + proofs::kind_name(*out.certificate) + " certificate of " +
                    to_string(result.algorithm) + " was rejected by the checker (" + check.reason +
                    "), so no answer is given";
    }
  } else if (out.answer == Answer::no) {
    result.certificate_missing = std::move(out.uncertified);
  }
  result.stats.energy =
      kEnergyPerMessage * static_cast<double>(result.stats.messages) +
      (result.answer == Answer::yes ? kEnergyPerEmbeddedModule * static_cast<double>(sub.module_count()) : 0.0);
  result.stats.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

std::string to_string(Algorithm algorithm) { return name_of(kAlgorithms, algorithm); }

std::optional<Algorithm> algorithm_from_string(const std::string& name) { return value_named(kAlgorithms, name); }

std::string to_string(Answer answer) {
  switch (answer) {
    case Answer::yes:
      return "yes";
    case Answer::no:
      return "no";
    case Answer::undecided:
      return "undecided";
  }
  return "undecided";
}

std::string to_string(Stage stage) { return name_of(kStages, stage); }

std::optional<Stage> stage_from_string(const std::string& name) { return value_named(kStages, name); }

}  // namespace mrs::embedding
