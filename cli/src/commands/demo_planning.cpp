// SPDX-License-Identifier: BSD-3-Clause
// Demo section "planning": the Roombots transition sequence planned, checked and measured against the lower bound, a
// figure of moves and lower bounds per transition, and OMPL's planners beside ours.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "mrs/core/atomic_file.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/render/chart.hpp"
#include "mrs/render/viewer.hpp"
#include "registry.hpp"

namespace {

namespace planning = mrs::planning;

// OMPL's planners beside ours on a few small labelled instances with a short limit, every plan through plan()'s checker
// gate. The full comparison is bench/planning_ompl_bench.cpp (scripts/plannerarena.sh).
std::string ompl_comparison(bool quick) {
  using mrs::graph::Configuration;
  const auto functional = [](std::size_t n, std::uint64_t seed, std::size_t shift) {
    const Configuration plain = Configuration::from_design(mrs::graph::random_polycube(n, seed));
    std::vector<mrs::graph::Module> modules(plain.design().modules().begin(), plain.design().modules().end());
    modules[shift % n].functions = mrs::graph::FunctionSet(std::vector<std::string>{"grip"});
    modules[(shift + 1) % n].functions = mrs::graph::FunctionSet(std::vector<std::string>{"sense"});
    return Configuration::from_design(mrs::graph::Design::with_face_links("polycube", std::move(modules)));
  };
  std::vector<std::pair<Configuration, Configuration>> instances{{functional(6, 100, 0), functional(6, 101, 3)},
                                                                 {functional(8, 102, 0), functional(8, 103, 4)}};
  if (!quick) {
    instances.emplace_back(functional(10, 104, 0), functional(10, 105, 5));
    instances.emplace_back(Configuration::from_design(mrs::graph::make_design("chair", 12)),
                           Configuration::from_design(mrs::graph::make_design("table", 12)));
  }
  const double limit = quick ? 1.0 : 3.0;
  std::string md = fmt::format(
      "\n### OMPL's planners\n\nOMPL's control-based planners (RRT, KPIECE1, EST, SST, PDST) over discrete controls "
      "that name a state's legal (module, move) pairs by rank (shortest surface routes of modules off the goal "
      "first), each applied for 1–5 steps by a legal-move propagator, OMPL's geometric planners (RRTConnect, PRM) "
      "routing one module at a "
      "time over the surface, and ours behind OMPL's Planner API, on {} small labelled instances (6–{} modules, goal "
      "placed for the best overlap), {:.0f} s each, seed 1; every plan checked (labelled). Full benchmark: "
      "`scripts/plannerarena.sh`.\n\n| planner | solved | median moves / bound | median seconds |\n|---|---|---|---|\n",
      instances.size(), quick ? 8 : 12, limit);
  for (const auto& row : planning::kOmplPlanners) {
    if (row.value == planning::OmplPlanner::automatic) continue;
    const std::string name(row.name);
    std::size_t solved = 0;
    std::vector<double> ratios;
    std::vector<double> seconds;
    for (const auto& [start, goal] : instances) {
      planning::PlanParams params;
      params.planner = planning::Planner::ompl;
      params.ompl_planner = row.value;
      params.placement = planning::Placement::overlap;
      params.deadline = mrs::Deadline::after(limit);
      const planning::PlanResult r = planning::plan(start, goal, params);
      if (r.status != planning::Status::solved || !r.plan.verified) continue;
      ++solved;
      seconds.push_back(r.stats.seconds);
      if (r.plan.lower_bound > 0) {
        ratios.push_back(static_cast<double>(r.plan.moves.size()) / static_cast<double>(r.plan.lower_bound));
      }
    }
    const auto median = [](std::vector<double> v) {
      if (v.empty()) return 0.0;
      std::sort(v.begin(), v.end());
      return v.size() % 2 == 1 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2.0;
    };
    fmt::print("   ompl {:<14} {}/{} solved, median moves/bound {:.2f}, median {:.3f} s\n", name, solved,
               instances.size(), median(ratios), median(seconds));
    md += fmt::format("| {} | {}/{} | {:.2f} | {:.3f} |\n", name, solved, instances.size(), median(ratios),
                      median(seconds));
  }
  return md + "\n";
}

// One 3-D viewer page (`mrs view`) of a checked plan, in the report's viewers/ folder; returns its file name.
std::string write_viewer(const mrs::cli::DemoContext& context, const mrs::graph::Configuration& start,
                         const planning::Plan& plan, const std::string& file, const std::string& title) {
  mrs::render::ViewerInput input;
  input.design = &start.design();
  input.title = title;
  for (const planning::Move& move : plan.moves)
    input.moves.push_back({move.module, move.to, move.kind == planning::MoveKind::convex});
  std::filesystem::create_directories(context.output_dir / "viewers");
  mrs::write_file_atomically((context.output_dir / "viewers" / file).string(), mrs::render::viewer_html(input));
  return "viewers/" + file;
}

const mrs::cli::DemoRegistrar kPlanningDemo{
    "planning", 40, [](mrs::cli::DemoContext& context) {
      using mrs::graph::Configuration;
      const std::vector<std::string> order{"chair", "table", "chair", "cane", "chair", "table", "cane", "table"};
      const std::vector<std::size_t> sizes =
          context.quick ? std::vector<std::size_t>{30} : std::vector<std::size_t>{30, 50, 100};
      std::string md =
          "## Planning\n\nThe Roombots sequence chair→table→chair→cane→chair→table→cane→table, each goal "
          "translated onto the current configuration for the best overlap, planned by the greedy surface "
          "planner and verified move by move by the independent plan checker.\n\n"
          "| modules | transition | moves | lower bound | ratio | modules moving | seconds |\n"
          "|---|---|---|---|---|---|---|\n";
      mrs::render::BarChart chart;
      chart.title = "Moves and lower bound per transition";
      chart.y_label = "moves";
      mrs::render::BarSeries moves{"moves", {}};
      mrs::render::BarSeries bounds{"lower bound", {}};
      std::size_t failures = 0;
      std::string viewers;  // links to the viewer pages, for the report
      for (const std::size_t n : sizes) {
        Configuration current = Configuration::from_design(mrs::graph::make_design(order.front(), n));
        for (std::size_t i = 1; i < order.size(); ++i) {
          const Configuration shape = Configuration::from_design(mrs::graph::make_design(order[i], n));
          // plan() places the goal (best overlap) itself, so that it can try the next translations on a dead end.
          planning::PlanParams params;
          params.placement = planning::Placement::overlap;
          const planning::PlanResult r = planning::plan(current, shape, params);
          const std::string name = order[i - 1] + "→" + order[i];
          if (r.status != planning::Status::solved) {
            ++failures;
            fmt::print("   {:>4} {:<14} FAILED: {}\n", n, name, r.note);
            continue;
          }
          std::size_t moving = 0;
          for (const std::size_t a : r.plan.actions) moving += a > 0 ? 1 : 0;
          const double ratio = r.plan.lower_bound == 0
                                   ? 1.0
                                   : static_cast<double>(r.plan.moves.size()) / static_cast<double>(r.plan.lower_bound);
          fmt::print("   {:>4} {:<14} {:>5} moves  bound {:>5}  ratio {:.2f}  verified\n", n, name, r.plan.moves.size(),
                     r.plan.lower_bound, ratio);
          md += fmt::format("| {} | {} | {} | {} | {:.2f} | {} | {:.3f} |\n", n, name, r.plan.moves.size(),
                            r.plan.lower_bound, ratio, moving, r.stats.seconds);
          chart.categories.push_back(fmt::format("{} {}", n, name));
          moves.values.push_back(static_cast<double>(r.plan.moves.size()));
          bounds.values.push_back(static_cast<double>(r.plan.lower_bound));
          if (mrs::render::viewer_available()) {
            const std::string page = write_viewer(context, current, r.plan,
                                                  fmt::format("plan-{}-{}-{}-to-{}.html", n, i, order[i - 1], order[i]),
                                                  fmt::format("{} modules, {}: {} checked moves (lower bound {})", n,
                                                              name, r.plan.moves.size(), r.plan.lower_bound));
            viewers += fmt::format("{}[{} {}]({})", viewers.empty() ? "" : ", ", n, name, page);
          }
          current = r.final_configuration;
        }
      }
      chart.series = {moves, bounds};
      chart.width = 960;
      mrs::write_file_atomically((context.output_dir / "planning-moves.svg").string(),
                                 mrs::render::bar_chart_svg(chart));
      md += "\n![moves and lower bound](planning-moves.svg)\n\n";
      if (!viewers.empty()) {
        md += "Each plan in 3-D (open in a browser: step slider, play, the moving module highlighted; `mrs view`): " +
              viewers + ".\n\n";
      }
      md += ompl_comparison(context.quick);
      context.report_markdown += md;
      if (failures != 0) throw std::runtime_error(fmt::format("{} planning transitions failed", failures));
    }};

}  // namespace
