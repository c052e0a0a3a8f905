// SPDX-License-Identifier: BSD-3-Clause
// decide(): the checks every algorithm shares (Ts, trees for the tree algorithms, the empty design, the necessary
// conditions), the dispatch over the rows of MRS_EMBEDDING_ALGORITHMS (algorithm_runs.hpp) and the gates through
// proofs::check_embedding and proofs::check_no_embedding.

#include "mrs/embedding/embed.hpp"

#include <array>
#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>

#include "algorithm_runs.hpp"
#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/algorithms.hpp"
#include "necessary.hpp"
#include "stage.hpp"

namespace mrs::embedding {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kEnergyPerMessage = 0.2;
constexpr double kEnergyPerEmbeddedModule = 0.8;

using detail::StageOutcome;

/// The algorithm a result names: the one asked for, except that `exact` on two trees names SET, which it runs,
/// and `auto` names the algorithm of the stage that answered (its row of MRS_EMBEDDING_STAGES: "auto" itself for
/// the empty design, a necessary condition, a rooted tree variant and the topological search).
Algorithm answering_algorithm(Algorithm asked, Stage stage) {
  if (asked == Algorithm::exact && stage == Stage::set) return Algorithm::set;
  if (asked != Algorithm::automatic) return asked;
  constexpr std::array kStageAlgorithm = {
#define MRS_EMBEDDING_STAGE_ALGORITHM(value, name, help, algorithm) Algorithm::algorithm,
      MRS_EMBEDDING_STAGES(MRS_EMBEDDING_STAGE_ALGORITHM)
#undef MRS_EMBEDDING_STAGE_ALGORITHM
  };
  static_assert(kStageAlgorithm.size() == kStages.size(), "one algorithm per stage row");
  return kStageAlgorithm[static_cast<std::size_t>(stage)];
}

}  // namespace

EmbedResult decide(const graph::Design& sub, const graph::Design& super, const EmbedParams& params) {
  const Clock::time_point start = Clock::now();
  if (params.ts_percent <= 0.0 || params.ts_percent > 100.0) {
    throw InputError(
        "embed", "ts",
        "the training sample Ts must be a percentage in ]0, 100], not " + std::to_string(params.ts_percent));
  }

  const bool sub_tree = graph::is_tree(sub);
  const bool super_tree = graph::is_tree(super);
  if (detail::trees_only(params.algorithm) && !sub.empty()) {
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
  std::optional<detail::Refutation> condition;
  if (sub.empty()) {
    out.answer = Answer::yes;
    out.witness = proofs::EmbeddingWitness{};
    out.note = "the empty design embeds in every design";
  } else if (params.necessary_conditions &&
             (condition = detail::failed_necessary_condition(sub, super, sub_tree && super_tree))) {
    out = detail::necessary_no(std::move(*condition));
  } else {
    out = detail::run_algorithm(detail::AlgorithmRun{sub, super, params, sub_tree, super_tree});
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
