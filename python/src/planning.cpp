// SPDX-License-Identifier: BSD-3-Clause
// mrs.plan and mrs.check_plan: planning::plan (or plan_parallel) with moves as a numpy array, controller::form for
// a goal with fewer modules (the JSON is controller::fewer_json's, as `mrs plan` prints it), and the independent
// plan checker of proofs/ on a plan from mrs.plan, from plan JSON or from arrays.

#include <fmt/format.h>

#include <algorithm>

#include "common.hpp"
#include "mrs/controller/form.hpp"
#include "mrs/controller/form_json.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/configuration.hpp"
#include "mrs/planning/json.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/planning/schedule.hpp"
#include "mrs/proofs/plan_checker.hpp"
#include "mrs/proofs/step_checker.hpp"

namespace mrs::python {

namespace {

namespace planning = mrs::planning;

/// A plan with the configurations it goes between (its JSON names modules by their labels).
struct PlanAnswer {
  std::shared_ptr<const graph::Configuration> start;
  std::shared_ptr<const graph::Configuration> goal;
  planning::PlanResult result;
  std::string placement_method;
};

/// A plan into a goal with fewer modules (controller::form, then planning::plan_fewer), with the robot and target.
struct FewerAnswer {
  std::shared_ptr<const graph::Configuration> robot;
  std::shared_ptr<const graph::Configuration> target;
  controller::FormResult result;
  [[nodiscard]] const planning::FewerResult& fewer() const { return *result.fewer_result; }
};

// As `mrs plan` loads a file: cells required, and connected by faces (the move model keeps face contact).
std::shared_ptr<const graph::Configuration> configuration(const graph::Design& design, const std::string& role) {
  auto c = graph::Configuration::from_design(design, role);
  const auto faces = graph::Configuration::from_cells("faces", c.cells());
  if (c.module_count() > 0 && !graph::is_connected(faces.design())) {
    throw InputError(role, "modules",
                     fmt::format("expected a face-connected configuration, found {} components",
                                 graph::component_count(faces.design())));
  }
  return std::make_shared<const graph::Configuration>(std::move(c));
}

// The guard of `mrs plan` with the goal as given: every plan needs at least each start module's move distance to
// the goal's bounding box; above 10^6 moves the call is refused before any planner allocates.
constexpr std::size_t kMaxPlanMoves = 1'000'000;
void refuse_far_goal(const graph::Configuration& start, const graph::Configuration& goal) {
  if (goal.module_count() == 0) return;
  graph::Cell lo = goal.cells().front(), hi = lo;
  for (const graph::Cell c : goal.cells()) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
  }
  std::size_t bound = 0;
  for (const graph::Cell c : start.cells()) {
    const graph::Cell nearest{std::clamp(c.x, lo.x, hi.x), std::clamp(c.y, lo.y, hi.y), std::clamp(c.z, lo.z, hi.z)};
    bound += static_cast<std::size_t>(planning::move_distance(c, nearest));
  }
  if (bound > kMaxPlanMoves) {
    throw InputError("goal", "modules",
                     fmt::format("the goal is far from the start: every plan needs at least {} moves (each module's "
                                 "distance to the goal's bounding box), more than the {} this tool plans; move the "
                                 "goal nearer, or use placement='overlap'",
                                 bound, kMaxPlanMoves));
  }
}

// Columns of the moves array.
constexpr int kMoveColumns = 8;  // module, from x y z, to x y z, kind (0 slide, 1 convex)

py::array_t<std::int64_t> moves_array(const std::vector<planning::Move>& moves) {
  py::array_t<std::int64_t> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(moves.size()), kMoveColumns});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < moves.size(); ++k) {
    const auto& mv = moves[k];
    w(k, 0) = mv.module.value;
    w(k, 1) = mv.from.x;
    w(k, 2) = mv.from.y;
    w(k, 3) = mv.from.z;
    w(k, 4) = mv.to.x;
    w(k, 5) = mv.to.y;
    w(k, 6) = mv.to.z;
    w(k, 7) = mv.kind == planning::MoveKind::convex ? 1 : 0;
  }
  return out;
}

py::dict placement_dict(const graph::Pose& p) {
  py::array_t<std::int64_t> rotation(std::vector<py::ssize_t>{3, 3});
  auto r = rotation.mutable_unchecked<2>();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = p.rotation.m[i][j];
  py::array_t<std::int64_t> translation(3);
  auto t = translation.mutable_unchecked<1>();
  t(0) = p.translation.x;
  t(1) = p.translation.y;
  t(2) = p.translation.z;
  py::dict out;
  out["rotation"] = rotation;
  out["translation"] = translation;
  return out;
}

template <class A>
std::vector<std::size_t> size_vector(const A& values) {
  return {values.begin(), values.end()};
}

nlohmann::ordered_json plan_json(const PlanAnswer& a) {
  return planning::to_json(a.result, *a.start, a.goal.get(), a.placement_method);
}

/// What mrs.check_plan says.
struct PlanVerdict {
  bool ok = false;
  std::string reason;
  std::optional<std::size_t> failed_step;
};

graph::Cell cell_at(const py::detail::unchecked_reference<std::int64_t, 2>& r, py::ssize_t row, int column,
                    py::ssize_t k) {
  const auto coordinate = [&](int c) {
    const std::int64_t v = r(row, c);
    if (v < -(std::int64_t{1} << 30) || v > (std::int64_t{1} << 30))
      throw InputError("<arrays>", fmt::format("moves[{}][{}]", k, c), "expected a coordinate within ±2^30");
    return static_cast<int>(v);
  };
  return {coordinate(column), coordinate(column + 1), coordinate(column + 2)};
}

std::vector<proofs::PlanStep> steps_from_array(const py::handle& value, std::size_t modules) {
  py::array a = py::array::ensure(value);
  if (!a || (a.size() > 0 && a.dtype().kind() != 'i' && a.dtype().kind() != 'u'))
    throw InputError("<arrays>", "moves", "expected an integer array of shape (k, 8)");
  std::vector<proofs::PlanStep> steps;
  if (a.size() == 0) return steps;
  if (a.ndim() != 2 || a.shape(1) != kMoveColumns)
    throw InputError("<arrays>", "moves",
                     "expected an integer array of shape (k, 8): module, from x y z, to x y z, kind");
  const auto rows = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  const auto r = rows.unchecked<2>();
  for (py::ssize_t k = 0; k < rows.shape(0); ++k) {
    if (r(k, 0) < 0 || static_cast<std::size_t>(r(k, 0)) >= modules)
      throw InputError("<arrays>", fmt::format("moves[{}][0]", k),
                       fmt::format("expected a module index in 0..{}", modules - 1));
    if (r(k, 7) != 0 && r(k, 7) != 1)
      throw InputError("<arrays>", fmt::format("moves[{}][7]", k), "expected 0 (slide) or 1 (convex)");
    steps.push_back({graph::ModuleId{static_cast<std::uint32_t>(r(k, 0))}, cell_at(r, k, 1, k), cell_at(r, k, 4, k),
                     r(k, 7) == 1 ? proofs::StepKind::convex : proofs::StepKind::slide});
  }
  return steps;
}

graph::Pose placement_from(const py::handle& value) {
  graph::Pose p;
  if (value.is_none()) return p;
  const py::dict d = py::reinterpret_borrow<py::dict>(value);
  const auto rotation = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(d["rotation"]);
  const auto translation =
      py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(d["translation"]);
  if (!rotation || rotation.ndim() != 2 || rotation.shape(0) != 3 || rotation.shape(1) != 3)
    throw InputError("<arrays>", "placement.rotation", "expected a 3x3 integer matrix");
  if (!translation || translation.ndim() != 1 || translation.shape(0) != 3)
    throw InputError("<arrays>", "placement.translation", "expected three integers");
  const auto r = rotation.unchecked<2>();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.rotation.m[i][j] = static_cast<int>(std::clamp<std::int64_t>(r(i, j), -2, 2));
  const auto t = translation.unchecked<1>();
  p.translation = {static_cast<int>(t(0)), static_cast<int>(t(1)), static_cast<int>(t(2))};
  return p;
}

void bind_plan_result(py::module_& m) {
  py::class_<PlanAnswer, std::shared_ptr<PlanAnswer>>(m, "PlanResult", "The answer of mrs.plan.")
      .def_property_readonly(
          "status", [](const PlanAnswer& a) { return planning::to_string(a.result.status); },
          "'solved', 'failed' (a limit or a dead end) or 'infeasible' (no function-compatible "
          "assignment).")
      .def_property_readonly(
          "moves", [](const PlanAnswer& a) { return moves_array(a.result.plan.moves); },
          "A numpy int64 array (k, 8): module index, from x y z, to x y z, kind (0 slide, 1 convex).")
      .def_property_readonly(
          "actions",
          [](const PlanAnswer& a) {
            py::array_t<std::int64_t> out(static_cast<py::ssize_t>(a.result.plan.actions.size()));
            auto w = out.mutable_unchecked<1>();
            for (std::size_t i = 0; i < a.result.plan.actions.size(); ++i)
              w(i) = static_cast<std::int64_t>(a.result.plan.actions[i]);
            return out;
          },
          "Per start module, its number of moves (A_i).")
      .def_property_readonly(
          "placement", [](const PlanAnswer& a) { return placement_dict(a.result.plan.placement); },
          "Where the goal is built: {'rotation': 3x3, 'translation': 3}; goal cell c goes to R c + t.")
      .def_property_readonly(
          "assignment", [](const PlanAnswer& a) { return ids_array(a.result.plan.assignment); },
          "Per goal module, the start module index that ends on its placed cell.")
      .def_property_readonly(
          "bound",
          [](const PlanAnswer& a) -> py::object {
            if (!a.result.lower_bound) return py::none();
            return py::int_(*a.result.lower_bound);
          },
          "The lower bound on any plan's moves (the min-cost compatible assignment), or None.")
      .def_property_readonly("verified", [](const PlanAnswer& a) { return a.result.plan.verified; })
      .def_property_readonly(
          "steps",
          [](const PlanAnswer& a) -> py::object {
            if (!a.result.plan.steps) return py::none();
            py::list out;
            for (const auto& step : *a.result.plan.steps) {
              py::array_t<std::int64_t> s(static_cast<py::ssize_t>(step.size()));
              auto w = s.mutable_unchecked<1>();
              for (std::size_t i = 0; i < step.size(); ++i) w(i) = static_cast<std::int64_t>(step[i]);
              out.append(s);
            }
            return out;
          },
          "With parallel=True: each step's move indices; else None.")
      .def_property_readonly("makespan_bound",
                             [](const PlanAnswer& a) -> py::object {
                               if (!a.result.plan.makespan_lower_bound) return py::none();
                               return py::int_(*a.result.plan.makespan_lower_bound);
                             })
      .def_property_readonly("planner", [](const PlanAnswer& a) { return planning::to_string(a.result.planner); })
      .def_property_readonly("answered_by", [](const PlanAnswer& a) { return a.result.answered_by; })
      .def_property_readonly("note", [](const PlanAnswer& a) { return a.result.note; })
      .def_property_readonly("seconds", [](const PlanAnswer& a) { return a.result.stats.seconds; })
      .def_property_readonly("attempts", [](const PlanAnswer& a) { return to_python(plan_json(a)["attempts"]); })
      .def(
          "to_json", [](const PlanAnswer& a) { return plan_json(a).dump(2); },
          "The JSON text `mrs plan --json` prints (a plan file `mrs render --plan` and `mrs cluster --plan` read).")
      .def(
          "json", [](const PlanAnswer& a) { return to_python(plan_json(a)); }, "The same as a dict.")
      .def("__len__", [](const PlanAnswer& a) { return a.result.plan.moves.size(); })
      .def("__repr__", [](const PlanAnswer& a) {
        return fmt::format("<mrs.PlanResult {}: {} moves, bound {}>", planning::to_string(a.result.status),
                           a.result.plan.moves.size(),
                           a.result.lower_bound ? std::to_string(*a.result.lower_bound) : std::string("none"));
      });
}

// mrs.plan's choices as PlanParams, each refused with the tool's words when unknown.
planning::PlanParams plan_params(const std::string& planner, const std::string& placement,
                                 const std::string& assignment, std::uint64_t seed, std::optional<double> time_limit,
                                 const std::string& rounds, const std::string& ompl_planner) {
  if (time_limit && !(*time_limit >= 0.0))
    throw InputError("plan", "time_limit", "the time limit must be a non-negative number of seconds");
  planning::PlanParams params;
  params.planner = named(planning::kPlanners, planner, "plan", "planner", "planner");
  params.placement = named(planning::kPlacements, placement, "plan", "placement", "placement");
  params.assignment = named(planning::kAssignments, assignment, "plan", "assignment", "assignment");
  params.seed = seed;
  params.rounds = named(planning::kRounds, rounds, "plan", "rounds", "rounds");
  params.ompl_planner = named(planning::kOmplPlanners, ompl_planner, "plan", "ompl_planner", "OMPL planner");
  return params;
}

// A goal with fewer modules: controller::form as `mrs plan ROBOT TARGET` runs it (the embedding question first,
// then planning::plan_fewer), its deadline carrying the cancel flag that Ctrl-C raises.
std::shared_ptr<FewerAnswer> plan_fewer_answer(std::shared_ptr<const graph::Configuration> robot,
                                               std::shared_ptr<const graph::Configuration> target,
                                               const planning::PlanParams& params, std::optional<double> time_limit) {
  auto answer = std::make_shared<FewerAnswer>();
  answer->robot = robot;
  answer->target = target;
  answer->result = run_with_deadline(time_limit, params, [robot, target](const planning::PlanParams& p) {
    return controller::form(*robot, *target, controller::form_params_for(p));
  });
  return answer;
}

py::object plan_call(const DesignPtr& start_design, const DesignPtr& goal_design, const std::string& planner,
                     const std::string& placement, const std::string& assignment, std::uint64_t seed,
                     std::optional<double> time_limit, bool parallel, const std::string& rounds,
                     const std::string& ompl_planner, const std::shared_ptr<EmbedAnswer>& witness) {
  auto start = configuration(*start_design, "start");
  auto goal = configuration(*goal_design, "goal");
  if (start->module_count() < goal->module_count() || goal->module_count() == 0) {
    throw InputError("goal", "",
                     fmt::format("expected 1 to {} modules (at most as many as the start), found {}",
                                 start->module_count(), goal->module_count()));
  }
  planning::PlanParams params = plan_params(planner, placement, assignment, seed, time_limit, rounds, ompl_planner);
  if (goal->module_count() < start->module_count()) {
    if (parallel) throw InputError("plan", "parallel", "parallel steps are not planned into a goal with fewer modules");
    if (witness)
      throw InputError("plan", "witness", "a goal with fewer modules asks the embedding itself; give no witness");
    return py::cast(plan_fewer_answer(start, goal, params, time_limit));
  }
  if (witness) {
    if (!witness->result.witness)
      throw InputError("plan", "witness", "expected an embedding whose answer is yes (it carries no mapping)");
    params.witness = witness->result.witness;
  }
  if (params.placement == planning::Placement::as_given) refuse_far_goal(*start, *goal);
  auto answer = std::make_shared<PlanAnswer>();
  answer->start = start;
  answer->goal = goal;
  answer->placement_method = placement;
  answer->result = run_with_deadline(time_limit, params, [start, goal, parallel](const planning::PlanParams& p) {
    return parallel ? planning::plan_parallel(*start, *goal, p) : planning::plan(*start, *goal, p);
  });
  return py::cast(answer);
}

void bind_plan(py::module_& m) {
  m.def("plan", &plan_call, py::arg("start"), py::arg("goal"), py::arg("planner") = "auto",
        py::arg("placement") = "as-given", py::arg("assignment") = "mincost", py::arg("seed") = 1,
        py::arg("time_limit") = py::none(), py::arg("parallel") = false, py::arg("rounds") = "priced",
        py::arg("ompl_planner") = "auto", py::arg("witness") = nullptr,
        R"doc(A checked, labelled sliding-cube plan from `start` to `goal`, as `mrs plan`.
Same module count: an mrs.PlanResult. placement: 'as-given', 'overlap' or 'best'; assignment: 'mincost', or
'embedding' with `witness`, an mrs.embed answer of the goal's design into the start's. Every solved plan has
passed the independent plan checker.
Fewer goal modules: an mrs.FewerPlanResult, the plan that forms `goal` inside the robot, the spare modules kept
connected (placement is chosen, not given; no parallel, no witness): the embedding is asked first, a yes is zero
moves, and the final configuration's witness is checked. Its json() is `mrs plan ROBOT TARGET --json`'s.
Runs without the GIL; Ctrl-C raises KeyboardInterrupt at once.)doc");
}

nlohmann::ordered_json fewer_json(const FewerAnswer& a) {
  return controller::fewer_json(a.result, *a.robot, *a.target);
}

void bind_fewer_result(py::module_& m) {
  py::class_<FewerAnswer, std::shared_ptr<FewerAnswer>>(m, "FewerPlanResult",
                                                        "The answer of mrs.plan into a goal with fewer modules.")
      .def_property_readonly(
          "status", [](const FewerAnswer& a) { return planning::to_string(a.fewer().status); },
          "'solved', 'failed' (a limit or a dead end) or 'infeasible' (no function-compatible "
          "assignment for any placement tried).")
      .def_property_readonly(
          "moves", [](const FewerAnswer& a) { return moves_array(a.fewer().plan.plan.moves); },
          "A numpy int64 array (k, 8) of the robot's moves, as PlanResult.moves (empty when "
          "already embedded).")
      .def_property_readonly(
          "placement", [](const FewerAnswer& a) { return placement_dict(a.fewer().placement); },
          "Where the target is built: target cell c goes to R c + t (the identity when already "
          "embedded).")
      .def_property_readonly(
          "assignment", [](const FewerAnswer& a) { return ids_array(a.fewer().target_assignment); },
          "Per target module, the robot module that plays it at the end.")
      .def_property_readonly(
          "mapping",
          [](const FewerAnswer& a) -> py::object {
            if (!a.fewer().witness) return py::none();
            return ids_array(a.fewer().witness->image);
          },
          "When solved: the checked witness into the final configuration, mapping[i] = the robot module of target "
          "module i; else None.")
      .def_property_readonly(
          "paths",
          [](const FewerAnswer& a) -> py::object {
            if (!a.fewer().witness) return py::none();
            py::list out;
            for (const auto& p : a.fewer().witness->paths)
              out.append(py::make_tuple(p.sub_a.value, p.sub_b.value, ids_array(p.path)));
            return out;
          },
          "When solved: per target link, (a, b, path) with the robot modules of its path in the final configuration.")
      .def_property_readonly(
          "bound",
          [](const FewerAnswer& a) -> py::object {
            if (!a.fewer().lower_bound) return py::none();
            return py::int_(*a.fewer().lower_bound);
          },
          "The lower bound on any plan's moves over the placements tried (0 when already embedded), or None.")
      .def_property_readonly(
          "already_embedded", [](const FewerAnswer& a) { return a.fewer().already_embedded; },
          "True when the target embeds in the robot as it stands: zero moves.")
      .def_property_readonly("placements_tried", [](const FewerAnswer& a) { return a.fewer().placements_tried; })
      .def_property_readonly(
          "embedding_answer",
          [](const FewerAnswer& a) -> py::object {
            if (!a.result.embedding) return py::none();
            return py::str(embedding::to_string(a.result.embedding->answer));
          },
          "The answer of the embedding question asked first ('yes', 'no', 'unknown').")
      .def_property_readonly(
          "final",
          [](const FewerAnswer& a) { return std::make_shared<graph::Design>(a.fewer().final_configuration.design()); },
          "The robot on its final cells, as an mrs.Design (the target embeds in it).")
      .def_property_readonly(
          "verified",
          [](const FewerAnswer& a) {
            const auto& f = a.fewer();
            return f.status == planning::Status::solved && f.plan.plan.verified && f.witness_checked;
          },
          "The plan passed the plan checker and the witness the embedding checker.")
      .def_property_readonly("planner",
                             [](const FewerAnswer& a) { return planning::to_string(a.fewer().plan.planner); })
      .def_property_readonly("note", [](const FewerAnswer& a) { return a.result.note; })
      .def_property_readonly("seconds", [](const FewerAnswer& a) { return fewer_json(a)["seconds"].get<double>(); })
      .def(
          "to_json", [](const FewerAnswer& a) { return fewer_json(a).dump(2); },
          "The JSON text `mrs plan ROBOT TARGET --json` prints.")
      .def(
          "json", [](const FewerAnswer& a) { return to_python(fewer_json(a)); }, "The same as a dict.")
      .def("__len__", [](const FewerAnswer& a) { return a.fewer().plan.plan.moves.size(); })
      .def("__repr__", [](const FewerAnswer& a) {
        const auto& f = a.fewer();
        return fmt::format("<mrs.FewerPlanResult {}: {} moves, bound {}{}>", planning::to_string(f.status),
                           f.plan.plan.moves.size(),
                           f.lower_bound ? std::to_string(*f.lower_bound) : std::string("none"),
                           f.already_embedded ? ", already embedded" : "");
      });
}

void bind_check_plan(py::module_& m) {
  py::class_<PlanVerdict>(m, "PlanCheck", "The verdict of mrs.check_plan.")
      .def_readonly("ok", &PlanVerdict::ok)
      .def_readonly("reason", &PlanVerdict::reason, "The first violated condition, in words ('' when ok).")
      .def_readonly("failed_step", &PlanVerdict::failed_step, "The 0-based index of the offending move, or None.")
      .def("__bool__", [](const PlanVerdict& v) { return v.ok; })
      .def("__repr__", [](const PlanVerdict& v) {
        return v.ok ? std::string("<mrs.PlanCheck ok>") : fmt::format("<mrs.PlanCheck refused: {}>", v.reason);
      });

  m.def(
      "check_plan",
      [](const DesignPtr& start_design, const DesignPtr& goal_design, const py::object& plan,
         const py::object& placement, const py::object& assignment, const py::object& actions,
         const py::object& steps) {
        auto start = configuration(*start_design, "start");
        auto goal = configuration(*goal_design, "goal");
        std::vector<proofs::PlanStep> moves;
        graph::Pose where;
        std::vector<graph::ModuleId> roles;
        std::optional<std::vector<std::size_t>> stated;
        std::optional<std::vector<std::vector<std::size_t>>> parallel;
        if (py::isinstance<PlanAnswer>(plan)) {
          const auto& p = plan.cast<const PlanAnswer&>().result.plan;
          moves = planning::to_steps(p);
          where = p.placement;
          roles = p.assignment;
          stated = p.actions;
          parallel = p.steps;
        } else if (py::isinstance<py::str>(plan) || py::isinstance<py::dict>(plan)) {
          const planning::Plan p = planning::parse_plan(json_text(plan), *start, "<plan>", goal.get());
          moves = planning::to_steps(p);
          where = p.placement;
          roles = p.assignment;
          stated = p.actions;
          parallel = p.steps;
        } else {
          moves = steps_from_array(plan, start->module_count());
          where = placement_from(placement);
          if (!assignment.is_none()) {
            for (const py::handle id : assignment) {
              const auto v = id.cast<long long>();
              if (v < 0 || static_cast<std::size_t>(v) >= start->module_count())
                throw InputError("<arrays>", "assignment", "expected start module indices");
              roles.push_back(graph::ModuleId{static_cast<std::uint32_t>(v)});
            }
          }
          if (!actions.is_none()) stated = actions.cast<std::vector<std::size_t>>();
          if (!steps.is_none()) {
            parallel.emplace();
            for (const py::handle s : steps) parallel->push_back(s.cast<std::vector<std::size_t>>());
          }
        }
        return run_interruptible([start, goal, moves, where, roles, stated, parallel] {
          PlanVerdict v;
          // Without roles only the cells are judged: against the goal's cells moved by the placement.
          proofs::PlanCheckResult r;
          if (roles.empty()) {
            std::vector<graph::Cell> cells;
            for (const graph::Cell c : goal->cells()) cells.push_back(where.apply(c));
            r = proofs::check_plan(*start, graph::Configuration::from_cells("goal", cells), moves, stated);
          } else {
            r = proofs::check_plan(*start, *goal, where, roles, moves, stated);
          }
          v.ok = r.ok;
          v.reason = r.reason;
          v.failed_step = r.failed_step;
          if (v.ok && parallel) {
            const auto s = proofs::check_steps(*start, moves, *parallel);
            v.ok = s.ok;
            v.reason = s.reason;
          }
          return v;
        });
      },
      py::arg("start"), py::arg("goal"), py::arg("plan"), py::arg("placement") = py::none(),
      py::arg("assignment") = py::none(), py::arg("actions") = py::none(), py::arg("steps") = py::none(),
      R"doc(Checks a plan with the independent checker of proofs/ (it shares no code with the planners): every move a
legal slide or convex transition, the robot connected at every step, the goal reached, and with an assignment
every goal module's placed cell held by its assigned module with the functions it needs. `plan` is an
mrs.plan answer, plan JSON (text or dict), or a moves array (k, 8) with optional placement, assignment
(per goal module a start index), actions and parallel steps. Without an assignment and with the identity
placement, only the cells are checked (which module ends where is free).)doc");
}

}  // namespace

void bind_planning(py::module_& m) {
  bind_plan_result(m);
  bind_fewer_result(m);
  bind_plan(m);
  bind_check_plan(m);
}

}  // namespace mrs::python
