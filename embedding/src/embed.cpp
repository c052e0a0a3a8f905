// decide(): dispatch over the algorithms of SPEC §2 and the gate through proofs::check_embedding. The soundness
// rules of the spanning method live here: a yes from SET on a spanning tree of S2 is a yes for S2 (its paths use
// links of S2), a no is never taken as a no, and with a cyclic S1 the spanning method says nothing.

#include "mrs/embedding/embed.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include "exact_search.hpp"
#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/algorithms.hpp"
#include "tree_set.hpp"

namespace mrs::embedding {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kEnergyPerMessage = 0.2;
constexpr double kEnergyPerEmbeddedModule = 0.8;

bool tree_only(Algorithm a) {
  return a == Algorithm::set || a == Algorithm::set_naive || a == Algorithm::fset || a == Algorithm::fset_ranked;
}

bool is_forest(const graph::Design& d) { return d.link_count() + graph::component_count(d) == d.module_count(); }

/// The first failed necessary condition, or an empty string. Each is implied by Def. 3: h is injective, every
/// path leaves h(m) through its own link (so deg(h(m)) ≥ deg(m)), paths are edge-disjoint (|L1| ≤ |L2|), a
/// subdivision of a cycle is a cycle, and the union of the paths in a tree S2 is a subtree with as many leaves as
/// S1, each of which extends to its own leaf of S2.
std::string failed_necessary_condition(const graph::Design& sub, const graph::Design& super, bool both_trees) {
  if (sub.module_count() > super.module_count()) return "the sub-design has more modules than the super-design";
  if (sub.link_count() > super.link_count()) return "the sub-design has more links than the super-design";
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
    if (count_sub > count_super) {
      return std::to_string(count_sub) + " modules of the sub-design have degree at least " +
             std::to_string(it->first) + ", only " + std::to_string(count_super) + " of the super-design";
    }
  }
  if (is_forest(super) && !is_forest(sub)) return "the sub-design has a cycle and the super-design has none";
  if (both_trees && sub.module_count() >= 2) {
    const std::size_t leaves_sub = graph::degree_stats(sub).leaves;
    const std::size_t leaves_super = graph::degree_stats(super).leaves;
    if (leaves_sub > leaves_super) {
      return "the sub-tree has " + std::to_string(leaves_sub) + " leaves, the super-tree only " +
             std::to_string(leaves_super);
    }
  }
  return {};
}

struct Route {
  Answer answer = Answer::undecided;
  Algorithm algorithm = Algorithm::automatic;
  std::optional<proofs::EmbeddingWitness> witness;
  std::uint64_t iterations = 0;
  std::uint64_t messages = 0;
  std::uint64_t nodes = 0;
  std::string note;
};

Route from_tree(detail::TreeOutcome&& t, Algorithm algorithm) {
  return Route{t.answer, algorithm, std::move(t.witness), t.iterations, t.messages, 0, std::move(t.note)};
}

Route run_tree(const graph::Design& sub, const graph::Design& super, Algorithm algorithm, const EmbedParams& p,
               const detail::TreeLimits& limits) {
  switch (algorithm) {
    case Algorithm::set_naive:
      return from_tree(detail::set_rootings(sub, super, detail::RootOrder::random, p.ts_percent, p.seed, limits),
                       algorithm);
    case Algorithm::fset:
      return from_tree(
          detail::set_rootings(sub, super, detail::RootOrder::fset_sample, p.ts_percent, p.seed, limits), algorithm);
    case Algorithm::fset_ranked:
      return from_tree(detail::set_rootings(sub, super, detail::RootOrder::ranked, p.ts_percent, p.seed, limits),
                       algorithm);
    default:
      return from_tree(detail::set_two_pass(sub, super, limits), Algorithm::set);
  }
}

Route run_exact(const graph::Design& sub, const graph::Design& super, const EmbedParams& p,
                std::optional<Clock::time_point> deadline) {
  detail::ExactOutcome e = detail::exact_search(sub, super, detail::ExactLimits{deadline, p.node_limit});
  return Route{e.answer, Algorithm::exact, std::move(e.witness), 0, 0, e.nodes, std::move(e.note)};
}

/// SET on up to `spanning_trees` random spanning trees of a connected, cyclic S2. Only a yes is kept; otherwise
/// the route is undecided (a no on a spanning tree says nothing about S2). Work is summed over the trees.
Route run_spanning(const graph::Design& sub, const graph::Design& super, const EmbedParams& p,
                   std::optional<Clock::time_point> deadline) {
  Route route;
  route.algorithm = Algorithm::spanning;
  for (std::size_t i = 0; i < p.spanning_trees; ++i) {
    if (deadline && Clock::now() >= *deadline) {
      route.note = "time limit reached after " + std::to_string(i) + " spanning trees";
      return route;
    }
    const graph::Design tree = graph::random_spanning_tree(super, p.seed + i);
    detail::TreeOutcome t = detail::set_two_pass(sub, tree, detail::TreeLimits{deadline});
    route.iterations += t.iterations;
    route.messages += t.messages;
    if (t.answer == Answer::yes) {
      route.answer = Answer::yes;
      route.witness = std::move(t.witness);
      route.note = "SET found an embedding into random spanning tree " + std::to_string(i + 1) + " of " +
                   std::to_string(p.spanning_trees);
      return route;
    }
  }
  route.note = "no embedding into " + std::to_string(p.spanning_trees) +
               " random spanning trees; a no on a spanning tree is not a no for the super-design";
  return route;
}

}  // namespace

EmbedResult decide(const graph::Design& sub, const graph::Design& super, const EmbedParams& params) {
  const Clock::time_point start = Clock::now();
  if (params.ts_percent <= 0.0 || params.ts_percent > 100.0) {
    throw InputError("embed", "ts", "the training sample Ts must be a percentage in ]0, 100], not " +
                                        std::to_string(params.ts_percent));
  }
  if (params.time_limit_seconds && !(*params.time_limit_seconds >= 0.0)) {
    throw InputError("embed", "time-limit", "the time limit must be a non-negative number of seconds");
  }
  std::optional<Clock::time_point> deadline;
  if (params.time_limit_seconds) {
    deadline = start + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(std::min(*params.time_limit_seconds, 1e9)));
  }

  const bool sub_tree = graph::is_tree(sub);
  const bool super_tree = graph::is_tree(super);
  if (tree_only(params.algorithm) && !sub.empty()) {
    for (const auto* d : {&sub, &super}) {
      if (!graph::is_tree(*d)) {
        throw InputError("embed", "", "algorithm " + to_string(params.algorithm) + " needs two trees; the " +
                                          (d == &sub ? "sub" : "super") + "-design '" + d->name() +
                                          "' is not a tree (use exact, spanning or auto)");
      }
    }
  }

  Route route;
  route.algorithm = params.algorithm;
  std::string condition;
  if (sub.empty()) {
    route.answer = Answer::yes;
    route.witness = proofs::EmbeddingWitness{};
    route.note = "the empty design embeds in every design";
  } else if (params.necessary_conditions &&
             !(condition = failed_necessary_condition(sub, super, sub_tree && super_tree)).empty()) {
    route.answer = Answer::no;
    route.note = "necessary condition failed: " + condition;
  } else {
    switch (params.algorithm) {
      case Algorithm::set:
      case Algorithm::set_naive:
      case Algorithm::fset:
      case Algorithm::fset_ranked:
        route = run_tree(sub, super, params.algorithm, params, detail::TreeLimits{deadline});
        break;
      case Algorithm::exact:
        route = run_exact(sub, super, params, deadline);
        break;
      case Algorithm::spanning:
        if (!sub_tree) {
          route.algorithm = Algorithm::spanning;
          route.note = "the sub-design is not a tree, so no answer on spanning trees of the super-design is sound";
        } else if (super_tree) {
          route = run_tree(sub, super, Algorithm::set, params, detail::TreeLimits{deadline});
          route.algorithm = Algorithm::spanning;
          route.note = "the super-design is its own spanning tree, so SET's answer is exact";
        } else if (!graph::is_connected(super)) {
          route.algorithm = Algorithm::spanning;
          route.note = "the super-design is not connected and has no spanning tree";
        } else {
          route = run_spanning(sub, super, params, deadline);
        }
        break;
      case Algorithm::automatic:
        if (sub_tree && super_tree) {
          route = run_tree(sub, super, Algorithm::set, params, detail::TreeLimits{deadline});
          route.note = "both designs are trees: exact SET" + (route.note.empty() ? "" : "; " + route.note);
        } else if (sub_tree && graph::is_connected(super)) {
          Route spanning = run_spanning(sub, super, params, deadline);
          if (spanning.answer == Answer::yes) {
            route = std::move(spanning);
          } else {
            route = run_exact(sub, super, params, deadline);
            route.iterations += spanning.iterations;
            route.messages += spanning.messages;
            route.note = "SET on spanning trees found nothing, so exact search: " + route.note;
          }
        } else {
          route = run_exact(sub, super, params, deadline);
        }
        break;
    }
  }

  EmbedResult result;
  result.answer = route.answer;
  result.algorithm = route.algorithm;
  result.note = std::move(route.note);
  result.stats.iterations = route.iterations;
  result.stats.messages = route.messages;
  result.stats.nodes = route.nodes;
  if (route.answer == Answer::yes) {
    // The gate: no yes leaves the library unless the independent checker accepts it on the original designs.
    MRS_ASSERT(route.witness.has_value(), "a yes must carry a witness");
    const proofs::CheckResult check =
        route.witness ? proofs::check_embedding(sub, super, *route.witness) : proofs::CheckResult{false, "no witness"};
    MRS_ASSERT(check.ok, "an embedding witness failed proofs::check_embedding");
    if (check.ok) {
      result.witness = std::move(route.witness);
    } else {
      result.answer = Answer::undecided;
      result.note = "internal error: the witness of " + to_string(route.algorithm) +
                    " was rejected by the checker (" + check.reason + "), so no answer is given";
    }
  }
  result.stats.energy = kEnergyPerMessage * static_cast<double>(result.stats.messages) +
                        (result.answer == Answer::yes ? kEnergyPerEmbeddedModule * static_cast<double>(sub.module_count())
                                                      : 0.0);
  result.stats.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

std::string to_string(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::automatic: return "auto";
    case Algorithm::set: return "set";
    case Algorithm::set_naive: return "set-naive";
    case Algorithm::fset: return "fset";
    case Algorithm::fset_ranked: return "fset-ranked";
    case Algorithm::exact: return "exact";
    case Algorithm::spanning: return "spanning";
  }
  return "auto";
}

std::optional<Algorithm> algorithm_from_string(const std::string& name) {
  for (const Algorithm a : {Algorithm::automatic, Algorithm::set, Algorithm::set_naive, Algorithm::fset,
                            Algorithm::fset_ranked, Algorithm::exact, Algorithm::spanning}) {
    if (to_string(a) == name) return a;
  }
  return std::nullopt;
}

std::string to_string(Answer answer) {
  switch (answer) {
    case Answer::yes: return "yes";
    case Answer::no: return "no";
    case Answer::undecided: return "undecided";
  }
  return "undecided";
}

}  // namespace mrs::embedding
