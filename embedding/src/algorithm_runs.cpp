// SPDX-License-Identifier: BSD-3-Clause
// The runners of MRS_EMBEDDING_ALGORITHMS (algorithm_runs.hpp) for the existing stages, each an adapter from the
// stage's function to decide()'s terms (auto's runner is in pipeline.cpp). The soundness rules of the spanning
// method live here: a yes from SET on a spanning tree of S2 is a yes for S2 (its paths use links of S2), a no is
// never taken as a no, and with a cyclic S1 the spanning method says nothing.
#include "algorithm_runs.hpp"

#include <string>
#include <utility>

#include "exact_search.hpp"
#include "exit_condition.hpp"
#include "monomorphism.hpp"
#include "mrs/core/assert.hpp"
#include "mrs/graph/algorithms.hpp"
#include "placement.hpp"
#include "stretch.hpp"
#include "topological.hpp"
#include "tree_set.hpp"

namespace mrs::embedding::detail {
namespace {

/// A tree algorithm's outcome; a no of a rooted variant (naive SET, the FSETs) gets the certificate of a two-pass
/// SET run (one more pass over the tables, cheaper than the rootings), since their rootings keep no tables.
StageOutcome certified_tree(const graph::Design& sub, const graph::Design& super, const StageLimits& limits,
                            StageOutcome out) {
  if (out.answer != Answer::no || out.certificate) return out;
  if (!out.exact) {
    out.uncertified = "a no after the candidates alone is not exact, so it has no certificate";
    return out;
  }
  StageOutcome set = set_two_pass(sub, super, limits);
  if (set.answer == Answer::no && set.certificate) {
    out.certificate = std::move(set.certificate);
  } else {
    out.uncertified = "the two-pass SET run for its tree table did not finish: " + set.note;
  }
  return out;
}

/// A rooted tree variant (naive SET, FSET uniform or ranked) with its certificate of no.
StageOutcome rootings(const AlgorithmRun& run, RootOrder order) {
  const StageLimits limits = run.limits();
  return certified_tree(run.sub, run.super, limits,
                        set_rootings(run.sub, run.super, order, run.params.ts_percent, limits));
}

}  // namespace

StageOutcome exact_set(const graph::Design& sub, const graph::Design& super, const StageLimits& limits) {
  return certified_tree(sub, super, limits, set_two_pass(sub, super, limits));
}

StageOutcome with_note(StageOutcome&& out, const std::string& note) {
  out.note = note + (out.note.empty() ? "" : "; " + out.note);
  return std::move(out);
}

StageOutcome monomorphism_stage(const graph::Design& sub, const graph::Design& super, const StageLimits& limits) {
  StageOutcome out = find_monomorphism(sub, super, limits);
  if (out.answer != Answer::no) return out;
  if (sub.module_count() == super.module_count()) {
    // h is then a bijection: every super module is an image, no path has an interior, so every link maps to
    // one link and an embedding is exactly a monomorphism. Its absence is a complete no.
    out.note += "; with as many sub as super modules every path has length 1, so this is a no";
    // The monomorphism search keeps no proof log. The exit condition's log certifies the no when it refutes the
    // pair too (cheap at the sizes it takes: snake 100 into wheel 100); else the complete search, which logs its
    // tree, when it refutes the pair within the same limits (every super module is an image: it routes links only).
    if (ExitRefutation exit = failed_exit_condition(sub, super); exit.certificate) {
      out.note += "; " + exit.why;
      out.certificate = std::move(exit.certificate);
      return out;
    }
    StageOutcome logged = exact_search(sub, super, limits);
    add_work(out.stats, logged.stats);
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

StageOutcome spanning_stage(const AlgorithmRun& run, const mrs::Deadline& deadline) {
  const EmbedParams& p = run.params;
  StageOutcome out;
  out.stage = Stage::spanning;
  for (std::size_t i = 0; i < p.spanning_trees; ++i) {
    if (deadline.expired()) {
      out.note = "time limit reached after " + std::to_string(i) + " spanning trees";
      return out;
    }
    const graph::Design tree = graph::random_spanning_tree(run.super, p.seed + i);
    StageOutcome t = set_two_pass(run.sub, tree, limits_of(p, deadline, p.node_limit));
    add_work(out.stats, t.stats);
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

StageOutcome run_set(const AlgorithmRun& run) { return exact_set(run.sub, run.super, run.limits()); }

StageOutcome run_set_naive(const AlgorithmRun& run) { return rootings(run, RootOrder::random); }

StageOutcome run_fset(const AlgorithmRun& run) {
  const StageLimits limits = run.limits();
  const EmbedParams& p = run.params;
  return certified_tree(run.sub, run.super, limits,
                        fset_two_stage(run.sub, run.super, p.ts_percent, p.fset_stop_after_candidates, limits));
}

StageOutcome run_fset_uniform(const AlgorithmRun& run) { return rootings(run, RootOrder::fset_sample); }

StageOutcome run_fset_ranked(const AlgorithmRun& run) { return rootings(run, RootOrder::ranked); }

StageOutcome run_exact(const AlgorithmRun& run) {
  // The general search is exponential where SET is polynomial and exact on trees: same question, so SET.
  if (run.sub_tree && run.super_tree) {
    return with_note(exact_set(run.sub, run.super, run.limits()),
                     "--algorithm exact on two trees: routed to exact SET (same answer, polynomial)");
  }
  return exact_search(run.sub, run.super, run.limits());
}

// `--algorithm spanning`: sound only with a tree sub (docs/design/embedding.md), exact when the super is a tree too.
StageOutcome run_spanning_algorithm(const AlgorithmRun& run) {
  if (run.sub_tree && run.super_tree) {
    StageOutcome out = exact_set(run.sub, run.super, run.limits());
    out.note = "the super-design is its own spanning tree, so SET's answer is exact";
    return out;
  }
  if (run.sub_tree && graph::is_connected(run.super)) return spanning_stage(run, run.params.deadline);
  StageOutcome out;
  out.stage = Stage::spanning;
  out.note = !run.sub_tree ? "the sub-design is not a tree, so no answer on spanning trees of the super-design is sound"
                           : "the super-design is not connected and has no spanning tree";
  return out;
}

StageOutcome run_placement(const AlgorithmRun& run) { return find_placement(run.sub, run.super, run.limits()); }

StageOutcome run_monomorphism_algorithm(const AlgorithmRun& run) {
  return monomorphism_stage(run.sub, run.super, run.limits());
}

StageOutcome run_stretch(const AlgorithmRun& run) { return find_stretched_placement(run.sub, run.super, run.limits()); }

StageOutcome run_topological(const AlgorithmRun& run) {
  const EmbedParams& p = run.params;
  return find_topological_embedding(run.sub, run.super, limits_of(p, p.deadline, p.topological_node_limit));
}

}  // namespace mrs::embedding::detail
