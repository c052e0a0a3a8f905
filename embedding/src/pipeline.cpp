// SPDX-License-Identifier: BSD-3-Clause
// The runner of `auto` (the row `automatic` of MRS_EMBEDDING_ALGORITHMS): exact SET on two trees, otherwise the
// pipeline of docs/design/embedding.md, "Lattice designs": the cheap complete stages first, each yes a certificate,
// then the topological search; one deadline for all. The pipeline is one ordered list of steps (kPipeline below):
// to let `auto` try a new stage, write its step and give it its row in that list.
#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <utility>

#include "algorithm_runs.hpp"
#include "exact_search.hpp"
#include "exit_condition.hpp"
#include "face_order.hpp"
#include "mrs/graph/algorithms.hpp"
#include "necessary.hpp"
#include "placement.hpp"
#include "sat_encoding.hpp"
#include "sat_stage.hpp"
#include "stretch.hpp"
#include "topological.hpp"

namespace mrs::embedding::detail {
namespace {

// Pairs with |M1|·|M2| up to this go to the complete search (with kTinyExactNodes) before the topological search.
constexpr std::size_t kTinyPair = 144;
constexpr std::uint64_t kTinyExactNodes = 200'000;
// The node limit of the topological probe that runs before the exit and face-order conditions.
constexpr std::uint64_t kProbeNodes = 4'000;
// The values of the quick stretch before that probe. The stretched copies of the catalogue are found within 30
// values (table 30 into 100: 26, wall 40 into 120: 24) while a failing stretch takes thousands (wall 30 into wall
// 100: 5 818, 30 % of the whole process's instructions, before the probe found it in 407 nodes); the stretch
// that a quick one left unfinished runs in full after the probe.
constexpr std::uint64_t kQuickStretchValues = 1'000;

// The SAT stage's conflict limit (its deterministic unit of work) and the largest encoding it builds (step
// variables, 2 |L1| |L2| at most): the cross-kind pairs of 30-40 modules into 100 that it decides take 2-4 s of
// CPU in all (embedding/README.md); four of the five cross-kind pairs of 100 into 300 have 176-224 k steps and are
// left to the search (snake 100 into boat 300, 99 k, is encoded and not decided).
constexpr std::uint64_t kSatConflicts = 400'000;
constexpr std::uint64_t kSatSteps = 120'000;
// The topological search's nodes before the SAT stage: the catalogue's yes pairs that need the search take up to
// 0.8 M (mtran-chair 40 into wall 120: 0.81 M, boat 40 into boat 120: 0.52 M), and a SAT stage before them would
// cost them its whole conflict limit (0.6 s became 3.6 s, 0.5 s became 6.2 s).
constexpr std::uint64_t kTopologicalBeforeSat = 1'500'000;

/// The pipeline's state: the pair, what each stage said so far (the answer's note lists it) and the work of every
/// stage that ran (summed into the answer's).
struct Pipeline {
  const AlgorithmRun& run;
  bool tiny = false;                ///< |M1|·|M2| <= kTinyPair
  bool stretch_unfinished = false;  ///< the quick stretch stopped at its value limit (the full one is still to run)
  std::string notes;
  EmbedStats work;

  [[nodiscard]] StageLimits limits(const mrs::Deadline& deadline, std::uint64_t node_limit) const {
    return limits_of(run.params, deadline, node_limit);
  }
  /// Keeps the work and the note of a stage that did not answer.
  void remember(const StageOutcome& r, const char* what) {
    add_work(work, r.stats);
    notes += std::string(what) + ": " + r.note + "; ";
  }
  /// `r` when `answered`; otherwise its work and note are kept (as `what`) and the pipeline goes on.
  std::optional<StageOutcome> answer_or_go_on(StageOutcome&& r, bool answered, const char* what) {
    if (answered) return std::move(r);
    remember(r, what);
    return std::nullopt;
  }
  /// The answer: `r` with the work and notes of the stages before it.
  StageOutcome finish(StageOutcome&& r) const {
    add_work(r.stats, work);
    r.note = notes + r.note;
    return std::move(r);
  }
};

/// One step of the pipeline: the answer, or nothing to go on to the next step.
using Step = std::optional<StageOutcome> (*)(Pipeline&);

std::optional<StageOutcome> placement_step(Pipeline& pipe) {
  const AlgorithmRun& run = pipe.run;
  if (!placement_applies(run.sub, run.super)) return std::nullopt;
  StageOutcome placed = find_placement(run.sub, run.super, pipe.limits(run.params.deadline, run.params.node_limit));
  return pipe.answer_or_go_on(std::move(placed), placed.answer == Answer::yes, "placement");
}

std::optional<StageOutcome> spanning_step(Pipeline& pipe) {
  const AlgorithmRun& run = pipe.run;
  if (!run.sub_tree || !graph::is_connected(run.super)) return std::nullopt;
  StageOutcome spanning = spanning_stage(run, run.params.deadline);
  return pipe.answer_or_go_on(std::move(spanning), spanning.answer == Answer::yes, "spanning");
}

std::optional<StageOutcome> monomorphism_step(Pipeline& pipe) {
  const AlgorithmRun& run = pipe.run;
  // A third of the remaining time at most, so that the later stages keep their share.
  StageOutcome mono = monomorphism_stage(
      run.sub, run.super, pipe.limits(run.params.deadline.share(1.0 / 3.0), run.params.monomorphism_node_limit));
  return pipe.answer_or_go_on(std::move(mono), mono.answer != Answer::undecided, "monomorphism");
}

std::optional<StageOutcome> quick_stretch_step(Pipeline& pipe) {
  const AlgorithmRun& run = pipe.run;
  if (!placement_applies(run.sub, run.super)) return std::nullopt;
  const std::uint64_t values = std::min(run.params.stretch_node_limit, kQuickStretchValues);
  StageOutcome stretched =
      find_stretched_placement(run.sub, run.super, pipe.limits(run.params.deadline.share(0.5), values));
  if (stretched.answer == Answer::yes) return stretched;
  pipe.stretch_unfinished = stretched.stats.nodes >= values && values < run.params.stretch_node_limit;
  // An unfinished stretch leaves only its work: the full one below starts afresh and says why it failed.
  if (pipe.stretch_unfinished)
    pipe.work.nodes += stretched.stats.nodes;
  else
    pipe.remember(stretched, "stretch");
  return std::nullopt;
}

std::optional<StageOutcome> stretch_step(Pipeline& pipe) {
  const AlgorithmRun& run = pipe.run;
  if (!pipe.stretch_unfinished) return std::nullopt;
  StageOutcome stretched = find_stretched_placement(
      run.sub, run.super, pipe.limits(run.params.deadline.share(0.5), run.params.stretch_node_limit));
  return pipe.answer_or_go_on(std::move(stretched), stretched.answer == Answer::yes, "stretch");
}

std::optional<StageOutcome> topological_probe_step(Pipeline& pipe) {
  const AlgorithmRun& run = pipe.run;
  if (pipe.tiny) return std::nullopt;
  // A short topological probe before the exit and face-order conditions, which take 5-15 ms of CPU on a pair of
  // 30 and 100 modules: the small lattice yes pairs need fewer nodes (chair 30 into chair 100: 2 806, wall 30
  // into wall 100: 407), and a no pays at most kProbeNodes nodes for it (the full search below starts afresh).
  StageOutcome probe = find_topological_embedding(
      run.sub, run.super,
      pipe.limits(run.params.deadline.share(0.25), std::min(run.params.topological_node_limit, kProbeNodes)));
  if (probe.answer == Answer::yes) return probe;
  pipe.work.nodes += probe.stats.nodes;
  return std::nullopt;
}

std::optional<StageOutcome> exit_condition_step(Pipeline& pipe) {
  // Forced images and exit matchings (exit_condition.cpp proves it), a complete no: a module whose every
  // candidate image lacks room to send each link towards a possible image of its neighbour. Small pairs only
  // (its cost is cubic), and only here, after the cheap stages: it costs milliseconds that a yes need not pay.
  ExitRefutation exit = failed_exit_condition(pipe.run.sub, pipe.run.super, pipe.run.params.deadline);
  if (exit.why.empty()) return std::nullopt;
  return necessary_no(Refutation{std::move(exit.why), std::move(exit.certificate)});
}

std::optional<StageOutcome> face_order_step(Pipeline& pipe) {
  // Function modules on the rim of a planar super in an order the sub cannot be drawn in (face_order.cpp).
  FaceOrderRefutation face = failed_face_order(pipe.run.sub, pipe.run.super);
  if (face.why.empty()) return std::nullopt;
  return necessary_no(Refutation{std::move(face.why), std::move(face.certificate)});
}

std::optional<StageOutcome> tiny_exact_step(Pipeline& pipe) {
  if (!pipe.tiny) return std::nullopt;
  // Tiny pairs: the complete search decides them in a few thousand nodes, where the topological search, which
  // cannot say no, would spend its whole node limit on a no (0.5 s on a 6-into-7 pair, 20 s under the fuzzer).
  StageOutcome e = exact_search(pipe.run.sub, pipe.run.super, pipe.limits(pipe.run.params.deadline, kTinyExactNodes));
  if (e.answer != Answer::undecided) return e;
  pipe.work.nodes += e.stats.nodes;  // undecided at its node limit: only its work is kept
  return std::nullopt;
}

std::optional<StageOutcome> topological_before_sat_step(Pipeline& pipe) {
  const AlgorithmRun& run = pipe.run;
  if (pipe.tiny || sat_step_bound(run.sub, run.super) > kSatSteps) return std::nullopt;
  StageOutcome topo = find_topological_embedding(
      run.sub, run.super,
      pipe.limits(run.params.deadline.share(0.3), std::min(run.params.topological_node_limit, kTopologicalBeforeSat)));
  if (topo.answer == Answer::yes) return topo;
  pipe.work.nodes += topo.stats.nodes;  // the full search below starts afresh
  return std::nullopt;
}

std::optional<StageOutcome> sat_step(Pipeline& pipe) {
  const AlgorithmRun& run = pipe.run;
  if (pipe.tiny || sat_step_bound(run.sub, run.super) > kSatSteps) return std::nullopt;
  // Before the full topological search, which cannot say no: the CNF of every embedding, refuted with a DRAT proof
  // or satisfied by a model; a yes here is checked like any other.
  StageOutcome sat =
      sat_stage(run.sub, run.super, pipe.limits(run.params.deadline.share(0.6), 0), kSatConflicts, kSatSteps);
  return pipe.answer_or_go_on(std::move(sat), sat.answer != Answer::undecided, "sat");
}

std::optional<StageOutcome> topological_step(Pipeline& pipe) {
  const AlgorithmRun& run = pipe.run;
  // Nine tenths of the time left: the complete search after it mainly refutes small pairs quickly.
  StageOutcome topo = find_topological_embedding(
      run.sub, run.super, pipe.limits(run.params.deadline.share(0.9), run.params.topological_node_limit));
  return pipe.answer_or_go_on(std::move(topo), topo.answer == Answer::yes, "topological");
}

/// The last step: the complete search under the whole node limit always answers (undecided at a limit).
std::optional<StageOutcome> exact_step(Pipeline& pipe) {
  return exact_search(pipe.run.sub, pipe.run.super, pipe.limits(pipe.run.params.deadline, pipe.run.params.node_limit));
}

/// The pipeline of `auto`, one row per step in the order tried; the last one always answers.
constexpr std::array kPipeline = {
    Step{&placement_step},
    Step{&spanning_step},
    Step{&monomorphism_step},
    Step{&quick_stretch_step},
    Step{&topological_probe_step},
    Step{&stretch_step},
    Step{&exit_condition_step},
    Step{&face_order_step},
    Step{&tiny_exact_step},
    Step{&topological_before_sat_step},
    Step{&sat_step},
    Step{&topological_step},
    Step{&exact_step},
};

}  // namespace

StageOutcome run_automatic(const AlgorithmRun& run) {
  if (run.sub_tree && run.super_tree) {
    return with_note(exact_set(run.sub, run.super, run.limits()), "both designs are trees: exact SET");
  }
  Pipeline pipe{run, run.sub.module_count() * run.super.module_count() <= kTinyPair, false, {}, {}};
  for (const Step step : kPipeline) {
    if (std::optional<StageOutcome> answer = step(pipe)) return pipe.finish(std::move(*answer));
  }
  return pipe.finish(StageOutcome{});  // not reached: exact_step always answers
}

}  // namespace mrs::embedding::detail
