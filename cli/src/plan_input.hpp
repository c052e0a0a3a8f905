// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Reading a plan file for a command that uses one (`render --plan`, `cluster --plan`): the plan is parsed against
// the start configuration and then replayed by the independent checker, so that no command draws or charges a
// plan with an illegal move (a disconnecting move, a slide without support, a convex move labelled slide, a move
// that does not start where its module is, a no-op, another design's plan) or with action counts that contradict
// its moves. A plan that says `"verified": false` is refused too.
#if defined(MRS_HAVE_PLANNING)

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/configuration.hpp"
#include "mrs/graph/rotation.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/proofs/plan_checker.hpp"
#include "mrs/proofs/step_checker.hpp"

namespace mrs::cli {

// The first step after which the configuration is not face-connected, replaying the moves; nothing when that
// would take more than 10^8 module visits (then the message names "moves" without an index).
inline std::optional<std::size_t> first_disconnecting_move(const graph::Configuration& start,
                                                           const planning::Plan& plan) {
  if (plan.moves.size() * std::max<std::size_t>(start.module_count(), 1) > 100'000'000) return std::nullopt;
  std::vector<graph::Cell> cells = start.cells();
  for (std::size_t k = 0; k < plan.moves.size(); ++k) {
    cells[plan.moves[k].module.index()] = plan.moves[k].to;
    if (!graph::is_connected(graph::Configuration::from_cells("step", cells).design())) return k;
  }
  return std::nullopt;
}

/// `start_source` names the start's file in messages about the start itself (a disconnected start is the
/// design's fault, not the plan's).
inline planning::Plan read_checked_plan(const std::string& path, const graph::Configuration& start,
                                        const std::string& start_source = "") {
  const std::string source = source_name(path);
  if (start.module_count() > 0 && !graph::is_connected(start.design())) {
    throw InputError(start_source.empty() ? std::string("<start>") : source_name(start_source), "modules",
                     "expected a connected start configuration for the plan, found " +
                         std::to_string(graph::component_count(start.design())) + " components");
  }
  planning::Plan plan = planning::parse_plan(read_file(path), start, source);
  if (!plan.verified) throw InputError(source, "verified", "expected a plan the checker accepted (\"verified\": true)");
  // A placement is a proper lattice rotation (a signed permutation of determinant +1) and a translation.
  const auto& rotations = graph::lattice_rotations();
  if (std::find(rotations.begin(), rotations.end(), plan.placement.rotation) == rotations.end()) {
    throw InputError(source, "placement.rotation",
                     "expected one of the 24 lattice rotations (one ±1 in each row and column, determinant +1)");
  }
  // The plan's own end state is its goal: the checker then judges every step and the stated action counts.
  std::vector<graph::Cell> cells = start.cells();
  for (const planning::Move& m : plan.moves) cells[m.module.index()] = m.to;
  const auto end = graph::Configuration::from_cells("end of plan", cells);
  const proofs::PlanCheckResult verdict = proofs::check_plan(start, end, planning::to_steps(plan), plan.actions);
  if (!verdict.ok) {
    std::optional<std::size_t> step = verdict.failed_step;
    std::string where = step ? fmt::format("moves[{}]", *step) : std::string("actions");
    if (!step && !graph::is_connected(end.design())) {  // the checker judged the end before the steps
      step = first_disconnecting_move(start, plan);
      where = step ? fmt::format("moves[{}]", *step) : std::string("moves");
      throw InputError(source, where, "the plan checker rejects it: a move disconnects the configuration");
    }
    throw InputError(source, where, "the plan checker rejects it: " + verdict.reason);
  }
  // Parallel steps are judged by the step checker (docs/design/planning.md, "Parallel steps").
  if (plan.steps) {
    const proofs::StepCheckResult steps = proofs::check_steps(start, planning::to_steps(plan), *plan.steps);
    if (!steps.ok) {
      const std::string where = steps.failed_step ? fmt::format("steps[{}]", *steps.failed_step) : std::string("steps");
      throw InputError(source, where, "the step checker rejects it: " + steps.reason);
    }
  }
  return plan;
}

}  // namespace mrs::cli

#endif
