// Demo section "planning" (issue 4): the Roombots transition sequence planned, checked and measured against the
// lower bound, and a figure of moves and lower bounds per transition.
#include <fmt/format.h>

#include <stdexcept>

#include "mrs/core/atomic_file.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/render/chart.hpp"
#include "registry.hpp"

namespace {

namespace planning = mrs::planning;

const mrs::cli::DemoRegistrar kPlanningDemo{"planning", 40, [](mrs::cli::DemoContext& context) {
  using mrs::graph::Configuration;
  const std::vector<std::string> order{"chair", "table", "chair", "cane", "chair", "table", "cane", "table"};
  const std::vector<std::size_t> sizes = context.quick ? std::vector<std::size_t>{30} : std::vector<std::size_t>{30, 50, 100};
  std::string md = "## Planning\n\nThe Roombots sequence chair→table→chair→cane→chair→table→cane→table, each goal "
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
      const double ratio = r.plan.lower_bound == 0 ? 1.0
                                                   : static_cast<double>(r.plan.moves.size()) /
                                                         static_cast<double>(r.plan.lower_bound);
      fmt::print("   {:>4} {:<14} {:>5} moves  bound {:>5}  ratio {:.2f}  verified\n", n, name, r.plan.moves.size(),
                 r.plan.lower_bound, ratio);
      md += fmt::format("| {} | {} | {} | {} | {:.2f} | {} | {:.3f} |\n", n, name, r.plan.moves.size(),
                        r.plan.lower_bound, ratio, moving, r.stats.seconds);
      chart.categories.push_back(fmt::format("{} {}", n, name));
      moves.values.push_back(static_cast<double>(r.plan.moves.size()));
      bounds.values.push_back(static_cast<double>(r.plan.lower_bound));
      current = r.final_configuration;
    }
  }
  chart.series = {moves, bounds};
  chart.width = 960;
  mrs::write_file_atomically((context.output_dir / "planning-moves.svg").string(), mrs::render::bar_chart_svg(chart));
  md += "\n![moves and lower bound](planning-moves.svg)\n\n";
  context.report_markdown += md;
  if (failures != 0) throw std::runtime_error(fmt::format("{} planning transitions failed", failures));
}};

}  // namespace
