// SPDX-License-Identifier: BSD-3-Clause
// `mrs plan FROM TO [--planner auto|astar|greedy|ompl|complete] [--ompl-planner NAME] [--assignment mincost|embedding]
//  [--place as-given|overlap|best] [--rounds priced|nearest] [--seed N] [--parallel] [--json] [-o PLAN]`: a checked,
//  labelled reconfiguration plan from one
// configuration to another (docs/design/planning.md); TO may have fewer modules (docs/design/planning.md "Goals with
// fewer modules": the plan ends with TO placed inside the robot, its embedding witness checked). Exit 0 solved, 1 no
// function-compatible assignment, 2 bad input, 3 the planner failed or hit its limit.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>

#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/io.hpp"
#include "mrs/planning/json.hpp"
#include "mrs/planning/plan.hpp"
#if defined(MRS_HAVE_CONTROLLER)
#include "mrs/controller/form.hpp"
#include "mrs/controller/form_json.hpp"
#endif
#include "mrs/planning/schedule.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace {

namespace planning = mrs::planning;

struct PlanOptions {
  std::string from;
  std::string to;
  std::string planner = "auto";
  std::string assignment = "mincost";
  std::string place = "as-given";
  std::string ompl_planner = "auto";
  std::string rounds = "priced";
  std::uint64_t seed = 1;
  double time_limit = 0.0;
  bool json = false;
  bool parallel = false;
  std::string output;
};

mrs::graph::Configuration load(const std::string& path) {
  auto c = mrs::graph::Configuration::from_design(mrs::graph::read_design(path), path);
  // Plans move modules by face contact, so connectivity is judged on face adjacency.
  const auto faces = mrs::graph::Configuration::from_cells("faces", c.cells());
  if (c.module_count() > 0 && !mrs::graph::is_connected(faces.design())) {
    throw mrs::InputError(path, "modules",
                          fmt::format("expected a face-connected configuration, found {} components",
                                      mrs::graph::component_count(faces.design())));
  }
  return c;
}

// The most moves a plan of this tool may need: a goal whose lower bound is above it is refused before any planner
// allocates (two 2-module designs 2^28 cells apart grew to 1.36 GB and ran out of memory). A plan of 10^6 moves is
// about 40 MB in memory and 170 MB as JSON.
constexpr std::size_t kMaxPlanMoves = 1'000'000;

// A lower bound of any plan's moves with the goal where it is, in O(n): each start module must at least reach the
// goal's bounding box, and move_distance to the nearest cell of the box is at most its distance to any goal cell.
std::size_t bounding_box_bound(const mrs::graph::Configuration& start, const mrs::graph::Configuration& goal) {
  if (goal.module_count() == 0) return 0;
  mrs::graph::Cell lo = goal.cells().front(), hi = lo;
  for (const mrs::graph::Cell c : goal.cells()) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
  }
  std::size_t bound = 0;
  for (const mrs::graph::Cell c : start.cells()) {
    const mrs::graph::Cell nearest{std::clamp(c.x, lo.x, hi.x), std::clamp(c.y, lo.y, hi.y),
                                   std::clamp(c.z, lo.z, hi.z)};
    bound += static_cast<std::size_t>(planning::move_distance(c, nearest));
  }
  return bound;
}

#if defined(MRS_HAVE_CONTROLLER)
void print_fewer(const PlanOptions& o, const mrs::graph::Configuration& start, const mrs::graph::Configuration& target,
                 const mrs::controller::FormResult& fr, const nlohmann::ordered_json& out) {
  const planning::FewerResult& f = *fr.fewer_result;
  const bool solved = f.status == planning::Status::solved;
  fmt::print("plan        {} -> {} ({} modules form a {}-module target)\n", o.from, o.to, start.module_count(),
             target.module_count());
  fmt::print("status      {}\n",
             solved ? (f.already_embedded ? "solved: the target already embeds (witness checked), no move"
                                          : "solved, plan checked (labelled), target witness checked")
                    : planning::to_string(f.status));
  if (solved) {
    fmt::print("moves       {} (lower bound {}, {} placement(s) scored)\n", f.plan.plan.moves.size(), *f.lower_bound,
               f.placements_tried);
    const auto& rot = f.placement.rotation.m;
    const auto t = f.placement.translation;
    fmt::print("placement   rotation [[{},{},{}],[{},{},{}],[{},{},{}]], translation ({}, {}, {})\n", rot[0][0],
               rot[0][1], rot[0][2], rot[1][0], rot[1][1], rot[1][2], rot[2][0], rot[2][1], rot[2][2], t.x, t.y, t.z);
  }
  fmt::print("time        {:.3f} s\n", out["seconds"].get<double>());
  if (!fr.note.empty()) fmt::print("note        {}\n", fr.note);
}

// A goal with fewer modules: controller::form asks the embedding first, then planning::plan_fewer plans; the JSON
// is controller::fewer_json's (the plan JSON of the robot's moves with the target's placement, assignment, bound
// and witness).
int plan_fewer_command(const PlanOptions& o, const mrs::graph::Configuration& start,
                       const mrs::graph::Configuration& target, const planning::PlanParams& params) {
  const mrs::controller::FormResult fr = mrs::controller::form(start, target, mrs::controller::form_params_for(params));
  const planning::FewerResult& f = *fr.fewer_result;
  const bool solved = f.status == planning::Status::solved;
  const nlohmann::ordered_json out = mrs::controller::fewer_json(fr, start, target);
  if (!o.output.empty() && solved) mrs::write_file_atomically(o.output, out.dump(2) + "\n");
  if (o.json) {
    std::cout << out.dump(2) << '\n';
  } else {
    print_fewer(o, start, target, fr, out);
  }
  if (solved) return 0;
  return f.status == planning::Status::infeasible ? 1 : static_cast<int>(mrs::ExitCode::undecided);
}
#endif

// The options of `mrs plan` into `o`; returns -o's option (to tell an empty name from none).
CLI::Option* add_plan_options(CLI::App* sub, PlanOptions& o) {
  sub->add_option("from", o.from, "start configuration (mrs-design-1, cells required; - for standard input)")
      ->required();
  sub->add_option("to", o.to,
                  "goal configuration (same module count, or fewer: then the plan forms it inside the robot, the "
                  "spare modules kept connected, and --place is ignored)")
      ->required();
  sub->add_option("--planner", o.planner, "the planner (default auto):\n" + mrs::name_help(planning::kPlanners))
      ->check(CLI::IsMember(mrs::names_of(planning::kPlanners)));
  sub->add_option("--assignment", o.assignment,
                  "the goal's assignment (default mincost):\n" + mrs::name_help(planning::kAssignments))
      ->check(CLI::IsMember(mrs::names_of(planning::kAssignments)));
  sub->add_option("--place", o.place,
                  "the goal's placement (default as-given):\n" + mrs::name_help(planning::kPlacements))
      ->check(CLI::IsMember(mrs::names_of(planning::kPlacements)));
  sub->add_option("--ompl-planner", o.ompl_planner,
                  "with --planner ompl (default auto):\n" + mrs::name_help(planning::kOmplPlanners))
      ->check(CLI::IsMember(mrs::names_of(planning::kOmplPlanners)));
  sub->add_option("--rounds", o.rounds,
                  "how the greedy ranks its trips (default priced):\n" + mrs::name_help(planning::kRounds))
      ->check(CLI::IsMember(mrs::names_of(planning::kRounds)));
  sub->add_option("--seed", o.seed, "tie breaking of the greedy planner; with --planner ompl, OMPL's RNG seed")
      ->check(mrs::cli::integer_in(0, mrs::cli::kMaxSeed));
  sub->add_option("--time-limit", o.time_limit, "seconds (0: none; ompl defaults to 10)")
      ->check(mrs::cli::real_in(0, 1e9));
  sub->add_flag("--parallel", o.parallel,
                "Pack the plan into parallel steps (moves at once, checked by the step checker): adds steps, makespan "
                "and the makespan's lower bound (the bottleneck assignment)");
  sub->add_flag("--json", o.json,
                "Machine-readable output: the plan JSON of docs/design/formats.md plus ratio, planner, seconds");
  return sub->add_option("-o,--output", o.output, "also write the plan JSON to this file");
}

// Refusals before any file is read (unknown names are refused by the options' checks): an empty -o, -o onto an
// input.
void check_plan_options(const PlanOptions& o, const CLI::Option* output) {
  if (output->count() > 0 && o.output.empty())
    throw mrs::InputError("plan", "-o", "expected an output file name, found an empty one");
  mrs::refuse_output_onto_input(o.output, {o.from, o.to});
}

// Refusals of the loaded pair: module counts (fewer goal modules only with the controller), and with the goal as
// given, far-apart inputs by their bound before planning (overlap and best translate the goal onto the start, which
// brings the bound down to the shapes' difference).
void check_plan_pair(const PlanOptions& o, const mrs::graph::Configuration& start,
                     const mrs::graph::Configuration& goal) {
#if defined(MRS_HAVE_CONTROLLER)
  if (start.module_count() < goal.module_count() || goal.module_count() == 0) {
    throw mrs::InputError(o.to, "",
                          fmt::format("expected 1 to {} modules (at most as many as {}), found {}",
                                      start.module_count(), o.from, goal.module_count()));
  }
#else
  if (start.module_count() != goal.module_count()) {
    throw mrs::InputError(
        o.to, "",
        fmt::format("expected {} modules like {}, found {}", start.module_count(), o.from, goal.module_count()));
  }
#endif
  const bool fewer = goal.module_count() < start.module_count();
  if (o.place == "as-given" && !fewer) {
    if (const std::size_t bound = bounding_box_bound(start, goal); bound > kMaxPlanMoves) {
      throw mrs::InputError(o.to, "modules",
                            fmt::format("the goal is far from the start: every plan needs at least {} moves (each "
                                        "module's distance to the goal's bounding box), more than the {} this tool "
                                        "plans; move the goal nearer, or use --place overlap",
                                        bound, kMaxPlanMoves));
    }
  }
}

planning::PlanParams plan_params(const PlanOptions& o, const mrs::Deadline& deadline) {
  planning::PlanParams params;
  params.placement = *planning::placement_from_string(o.place);
  params.planner = *planning::planner_from_string(o.planner);
  params.assignment = *planning::assignment_from_string(o.assignment);
  params.ompl_planner = *planning::ompl_planner_from_string(o.ompl_planner);
  params.seed = o.seed;
  params.rounds = *planning::rounds_from_string(o.rounds);
  params.deadline = deadline;  // what reading the designs took is spent
  return params;
}

// An equal-size plan: --assignment embedding asks the embedding above planning (controller::form) and hands it
// over as data; --parallel packs the plan into steps.
planning::PlanResult plan_equal(const PlanOptions& o, const mrs::graph::Configuration& start,
                                const mrs::graph::Configuration& goal, const planning::PlanParams& params) {
#if defined(MRS_HAVE_CONTROLLER)
  if (params.assignment == planning::Assignment::embedding) {
    const mrs::controller::FormResult formed =
        mrs::controller::form(start, goal, mrs::controller::form_params_for(params));
    planning::PlanResult r = formed.plan;
    if (o.parallel && r.status == planning::Status::solved) {
      // Planned again with the same witness, then packed into steps.
      planning::PlanParams with_roles = params;
      if (formed.embedding && formed.embedding->answer == mrs::embedding::Answer::yes) {
        with_roles.witness = formed.embedding->witness;
      }
      r = planning::plan_parallel(start, goal, with_roles);
    }
    return r;
  }
#endif
  return o.parallel ? planning::plan_parallel(start, goal, params) : planning::plan(start, goal, params);
}

// A failed plan states no ratio, and a bound only when it was computed.
void print_equal(const PlanOptions& o, const mrs::graph::Configuration& start, const planning::PlanResult& r) {
  const bool solved = r.status == planning::Status::solved;
  fmt::print("plan        {} -> {} ({} modules)\n", o.from, o.to, start.module_count());
  fmt::print("status      {}\n",
             solved ? "solved, verified by the plan checker (labelled)" : planning::to_string(r.status));
  fmt::print("planner     {}, assignment {}\n", planning::to_string(r.planner), planning::to_string(r.assignment));
  if (!r.answered_by.empty()) fmt::print("answered by {} ({} attempts)\n", r.answered_by, r.attempts.size());
  if (solved) {
    std::size_t moving = 0;
    for (const std::size_t a : r.plan.actions) moving += a > 0 ? 1 : 0;
    fmt::print("moves       {} (lower bound {}, ratio {:.2f})\n", r.plan.moves.size(), r.plan.lower_bound,
               planning::plan_ratio(r));
    if (r.plan.steps) {
      fmt::print("makespan    {} steps (lower bound {}, {:.1f} moves a step)\n", r.plan.steps->size(),
                 r.plan.makespan_lower_bound ? std::to_string(*r.plan.makespan_lower_bound) : std::string("none"),
                 r.plan.steps->empty()
                     ? 0.0
                     : static_cast<double>(r.plan.moves.size()) / static_cast<double>(r.plan.steps->size()));
    }
    const auto& rot = r.plan.placement.rotation.m;
    const auto t = r.plan.placement.translation;
    fmt::print("placement   rotation [[{},{},{}],[{},{},{}],[{},{},{}]], translation ({}, {}, {})\n", rot[0][0],
               rot[0][1], rot[0][2], rot[1][0], rot[1][1], rot[1][2], rot[2][0], rot[2][1], rot[2][2], t.x, t.y, t.z);
    fmt::print("modules     {} of {} move\n", moving, start.module_count());
  }
  fmt::print("time        {:.3f} s\n", r.stats.seconds);
  if (!r.note.empty()) fmt::print("note        {}\n", r.note);
}

int run_plan_command(const PlanOptions& o, const CLI::Option* output) {
  const mrs::Deadline deadline =
      mrs::cli::command_deadline(o.time_limit > 0 ? std::optional<double>(o.time_limit) : std::nullopt);
  check_plan_options(o, output);
  const auto start = load(o.from);
  const auto goal = load(o.to);
  check_plan_pair(o, start, goal);
  const planning::PlanParams params = plan_params(o, deadline);
#if defined(MRS_HAVE_CONTROLLER)
  if (goal.module_count() < start.module_count()) return plan_fewer_command(o, start, goal, params);
#endif
  const planning::PlanResult r = plan_equal(o, start, goal, params);
  const bool solved = r.status == planning::Status::solved;
  const nlohmann::ordered_json out = planning::to_json(r, start, &goal, o.place);
  if (!o.output.empty() && solved) mrs::write_file_atomically(o.output, out.dump(2) + "\n");
  if (o.json) {
    std::cout << out.dump(2) << '\n';
  } else {
    print_equal(o, start, r);
  }
  if (solved) return 0;
  return r.status == planning::Status::infeasible ? 1 : static_cast<int>(mrs::ExitCode::undecided);
}

const mrs::cli::CommandRegistrar kPlan{"plan", 50, [](CLI::App& app) {
                                         auto o = std::make_shared<PlanOptions>();
                                         auto* sub = app.add_subcommand(
                                             "plan", "Plan a checked reconfiguration FROM -> TO by sliding-cube moves");
                                         auto* output = add_plan_options(sub, *o);
                                         return mrs::cli::Handler{[o, output] { return run_plan_command(*o, output); }};
                                       }};

}  // namespace
