// SPDX-License-Identifier: BSD-3-Clause
// `mrs convert IN --to mrs|mrs-design-1|cubeslider|pathfinder|scen -o OUT [--plan PLAN] [--plan-output PLAN]`: a
// configuration (and a plan) between our formats and CubeSlider's and Pathfinder's (graph/exchange.hpp). IN's format is
// recognised from its content. A plan going out is checked first (plan_input.hpp); a .scen coming in has its moves
// checked by proofs::check_plan (and the step checker when a block moves several modules), so that a plan we write
// is one our checker accepts. Outputs are built whole, then written atomically.
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/exchange.hpp"
#include "mrs/graph/io.hpp"
#include "options.hpp"
#include "registry.hpp"

#if MRS_HAVE_PLANNING
#include "mrs/graph/configuration.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/proofs/plan_checker.hpp"
#include "mrs/proofs/step_checker.hpp"
#include "plan_input.hpp"
#endif

namespace {

using mrs::graph::ExchangeFormat;

struct ConvertOptions {
  std::string input;
  std::string to;
  std::string output;
  std::string plan;
  std::string plan_output;
};

std::string stem_of(const std::string& path) {
  const std::string stem = std::filesystem::path(path).stem().string();
  return path == "-" || stem.empty() ? std::string("converted") : stem;
}

#if MRS_HAVE_PLANNING
// A scenario's moves as our plan, checked: every move by proofs::check_plan (a failure names the move's line), the
// blocks that move several modules at once by the step checker.
mrs::planning::Plan plan_of_scenario(const mrs::graph::Scenario& scenario, const std::string& source) {
  const auto start = mrs::graph::Configuration::from_design(scenario.design, source);
  mrs::planning::Plan plan;
  std::vector<std::size_t> lines;
  bool parallel = false;
  std::vector<std::vector<std::size_t>> steps;
  for (const auto& block : scenario.steps) {
    steps.emplace_back();
    parallel = parallel || block.size() > 1;
    for (const auto& move : block) {
      steps.back().push_back(plan.moves.size());
      const bool convex = mrs::graph::manhattan(move.from, move.to) == 2;
      plan.moves.push_back(
          {move.module, move.from, move.to, convex ? mrs::planning::MoveKind::convex : mrs::planning::MoveKind::slide});
      lines.push_back(move.line);
    }
  }
  plan.actions.assign(start.module_count(), 0);
  for (const auto& move : plan.moves) ++plan.actions[move.module.index()];
  std::vector<mrs::graph::Cell> cells = start.cells();
  for (const auto& move : plan.moves) cells[move.module.index()] = move.to;
  const auto end = mrs::graph::Configuration::from_cells("end", cells);
  if (start.module_count() > 0 && !mrs::graph::is_connected(start.design())) {
    throw mrs::InputError(source, "modules",
                          "expected a connected configuration (the sliding-cube model keeps the robot connected)");
  }
  // Checked move by move (a parallel block's moves in its order), as the sliding-cube model of our checker: an
  // illegal move names its line.
  const auto verdict = mrs::proofs::check_plan(start, end, mrs::planning::to_steps(plan), plan.actions);
  if (!verdict.ok && !verdict.failed_step && !mrs::graph::is_connected(end.design())) {
    // The checker judged the end before the moves: name the first move that disconnects the robot.
    const auto step = mrs::cli::first_disconnecting_move(start, plan);
    throw mrs::InputError(source, step ? fmt::format("line {}", lines[*step]) : std::string("moves"),
                          "expected a legal sliding-cube move: it disconnects the configuration");
  }
  if (!verdict.ok) {
    const std::string where =
        verdict.failed_step ? fmt::format("line {}", lines[*verdict.failed_step]) : std::string("moves");
    throw mrs::InputError(source, where,
                          "expected a legal sliding-cube move (slide or convex transition): " + verdict.reason);
  }
  if (parallel) {
    const auto checked = mrs::proofs::check_steps(start, mrs::planning::to_steps(plan), steps);
    if (!checked.ok) {
      const std::string where = checked.failed_step && !steps[*checked.failed_step].empty()
                                    ? fmt::format("line {}", lines[steps[*checked.failed_step].front()])
                                    : std::string("moves");
      throw mrs::InputError(source, where, "expected moves that can happen at once: " + checked.reason);
    }
    plan.steps = steps;
  }
  plan.verified = true;
  return plan;
}
#endif

// The input as a scenario: its configuration, and its moves when it is a .scen.
mrs::graph::Scenario read_scenario(const std::string& text, const std::string& source, ExchangeFormat from,
                                   const std::string& input) {
  mrs::graph::Scenario scenario;
  switch (from) {
    case ExchangeFormat::mrs:
      scenario.design = mrs::graph::parse_design(text, source);
      break;
    case ExchangeFormat::cubeslider:
      scenario.design = mrs::graph::parse_cubeslider(text, source, stem_of(input));
      break;
    case ExchangeFormat::pathfinder:
      scenario.design = mrs::graph::parse_pathfinder(text, source, stem_of(input));
      break;
    case ExchangeFormat::scenario:
      scenario = mrs::graph::parse_scenario(text, source);
      break;
  }
  return scenario;
}

#if MRS_HAVE_PLANNING
// --plan: the checked plan's moves as the scenario's steps (one step per parallel step, else one per move);
// returns their number.
std::size_t steps_of_plan(const ConvertOptions& o, const std::string& source, mrs::graph::Scenario& scenario) {
  const auto start = mrs::graph::Configuration::from_design(scenario.design, source);
  const auto plan = mrs::cli::read_checked_plan(o.plan, start, o.input);
  scenario.steps.clear();
  const auto add = [&](std::size_t index, std::vector<mrs::graph::ScenarioMove>& step) {
    const auto& m = plan.moves[index];
    step.push_back({m.module, m.from, m.to, 0});
  };
  if (plan.steps) {
    for (const auto& indices : *plan.steps) {
      scenario.steps.emplace_back();
      for (const std::size_t index : indices) add(index, scenario.steps.back());
    }
  } else {
    for (std::size_t i = 0; i < plan.moves.size(); ++i) add(i, scenario.steps.emplace_back());
  }
  return plan.moves.size();
}
#endif

// --to mrs: our design; a .scen's moves become our checked plan, in plan_written.
std::string to_ours(const ConvertOptions& o, const mrs::graph::Scenario& scenario, const std::string& source,
                    std::size_t move_count, std::string& plan_written) {
  const mrs::graph::Design& design = scenario.design;
  if (!o.plan.empty())
    throw mrs::InputError("convert", "--plan", "expected --to pathfinder or scen with --plan (a plan is already ours)");
  std::string written = mrs::graph::format_design(design);
  if (move_count > 0) {
#if MRS_HAVE_PLANNING
    if (o.plan_output.empty()) {
      throw mrs::InputError(
          source, "", fmt::format("the scenario holds {} moves; give --plan-output PLAN.json for them", move_count));
    }
    const auto plan = plan_of_scenario(scenario, source);
    plan_written =
        mrs::planning::format_plan(plan, mrs::graph::Configuration::from_design(design, source), nullptr, false);
#else
    (void)plan_written;
#endif
  } else if (!o.plan_output.empty()) {
    throw mrs::InputError("convert", "--plan-output", "expected a .scen input with moves");
  }
  return written;
}

// --to cubeslider, pathfinder or scen: their format, with the scenario's moves or those of --plan.
std::string to_theirs(const ConvertOptions& o, mrs::graph::Scenario& scenario, const std::string& source,
                      std::size_t move_count) {
  const mrs::graph::Design& design = scenario.design;
  if (!o.plan_output.empty()) throw mrs::InputError("convert", "--plan-output", "expected --to mrs with --plan-output");
#if MRS_HAVE_PLANNING
  if (move_count > 0)
    (void)plan_of_scenario(scenario, source);  // their moves go out only when our checker accepts them
  if (!o.plan.empty()) move_count = steps_of_plan(o, source, scenario);
#endif
  if (o.to == "cubeslider") {
    if (move_count > 0) {
      throw mrs::InputError(source, "",
                            "a CubeSlider world holds a configuration, not moves; use --to pathfinder "
                            "(a .scen) to keep them");
    }
    return mrs::graph::format_cubeslider(design, source);
  }
  if (o.to == "pathfinder" && move_count == 0) return mrs::graph::format_pathfinder(design, source);
  return mrs::graph::format_scenario(design, scenario.steps,
                                     scenario.description.empty() ? "written by mrs" : scenario.description, source);
}

int convert(ConvertOptions& o) {
  mrs::refuse_output_onto_input(o.output, {o.input, o.plan});
  if (!o.plan_output.empty()) mrs::refuse_output_onto_input(o.plan_output, {o.input, o.plan});
  if (!o.plan_output.empty() && o.plan_output == o.output && o.output != "-") {
    throw mrs::InputError("convert", "--plan-output", "expected another file than --output");
  }
  if (o.to == "mrs-design-1") o.to = "mrs";
  const std::string source = mrs::source_name(o.input);
  const std::string text = mrs::read_file(o.input);
  const ExchangeFormat from = mrs::graph::detect_exchange_format(text, source);
  mrs::graph::Scenario scenario = read_scenario(text, source, from, o.input);
  const mrs::graph::Design& design = scenario.design;
  if (o.to != "mrs" && !design.has_cells()) {
    throw mrs::InputError(
        source, "modules",
        "expected a configuration (every module with a cell): the other formats hold cubes on a lattice");
  }
  std::size_t move_count = 0;
  for (const auto& step : scenario.steps) move_count += step.size();
  if (!o.plan.empty()) {
    if (from != ExchangeFormat::mrs)
      throw mrs::InputError("convert", "--plan", "expected an mrs-design-1 input with --plan");
    mrs::cli::refuse_stdin_twice({o.input, o.plan});
  }
  std::string plan_written;    // --plan-output
  const std::string written =  // OUT
      o.to == "mrs" ? to_ours(o, scenario, source, move_count, plan_written)
                    : to_theirs(o, scenario, source, move_count);
  mrs::write_file_atomically(o.output, written);
  if (!plan_written.empty()) mrs::write_file_atomically(o.plan_output, plan_written);
  return 0;
}

// The subcommand `convert` and its options into `o`.
CLI::App* add_convert_command(CLI::App& app, ConvertOptions& o) {
  auto* sub = app.add_subcommand("convert",
                                 "Convert a configuration (and a plan) between mrs-design-1 and CubeSlider's or "
                                 "Pathfinder's formats (the input's format is recognised from its content)");
  sub->add_option("input", o.input,
                  "mrs-design-1, CubeSlider world (.json), Pathfinder configuration (.json) or scenario (.scen); - "
                  "for standard input")
      ->required();
  sub->add_option("--to", o.to,
                  "mrs or mrs-design-1 (ours), cubeslider, pathfinder (configuration JSON; with a plan: a .scen), scen")
      ->required()
      ->check(CLI::IsMember({"mrs", "mrs-design-1", "cubeslider", "pathfinder", "scen"}));
  sub->add_option("-o,--output", o.output, "File to write (atomically), - for standard output")->required();
#if MRS_HAVE_PLANNING
  sub->add_option("--plan", o.plan, "With an mrs-design-1 input: its plan (`mrs plan --json`), written into the .scen");
  sub->add_option("--plan-output", o.plan_output,
                  "With a .scen input that has moves and --to mrs: where to write them as our plan JSON (checked)");
#endif
  return sub;
}

const mrs::cli::CommandRegistrar kConvert{"convert", 27, [](CLI::App& app) {
                                            auto options = std::make_shared<ConvertOptions>();
                                            add_convert_command(app, *options);
                                            return mrs::cli::Handler{[options] { return convert(*options); }};
                                          }};

}  // namespace
