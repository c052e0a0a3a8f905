// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Reading a plan file for a command that uses one (`render --plan`, `cluster --plan`): the plan is parsed against
// the start configuration and then replayed by the independent checker, so that no command draws or charges a
// plan with an illegal move (a disconnecting move, a slide without support, a convex move labelled slide, a move
// that does not start where its module is, a no-op, another design's plan) or with action counts that contradict
// its moves. A plan that says `"verified": false` is refused too.
#if defined(MRS_HAVE_PLANNING)

#include <fmt/format.h>

#include <string>
#include <vector>

#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/configuration.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/proofs/plan_checker.hpp"

namespace mrs::cli {

inline planning::Plan read_checked_plan(const std::string& path, const graph::Configuration& start) {
  const std::string source = source_name(path);
  planning::Plan plan = planning::parse_plan(read_file(path), start, source);
  if (!plan.verified) throw InputError(source, "verified", "expected a plan the checker accepted (\"verified\": true)");
  // The plan's own end state is its goal: the checker then judges every step and the stated action counts.
  std::vector<graph::Cell> cells = start.cells();
  for (const planning::Move& m : plan.moves) cells[m.module.index()] = m.to;
  const auto end = graph::Configuration::from_cells("end of plan", cells);
  const proofs::PlanCheckResult verdict = proofs::check_plan(start, end, planning::to_steps(plan), plan.actions);
  if (!verdict.ok) {
    throw InputError(source, verdict.failed_step ? fmt::format("moves[{}]", *verdict.failed_step) : std::string("actions"),
                     "the plan checker rejects it: " + verdict.reason);
  }
  return plan;
}

}  // namespace mrs::cli

#endif
