// SPDX-License-Identifier: BSD-3-Clause
// `mrs render FILE [--plan PLAN] -o OUT.svg`: an SVG picture of a design (isometric cubes for configurations, a
// layered node-link drawing otherwise), or with --plan the frames of a plan applied to FILE, the moved modules
// highlighted. FILE `-` reads standard input; OUT is written atomically.
#include <fmt/format.h>

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/io.hpp"
#include "mrs/render/svg.hpp"
#include "options.hpp"
#include "registry.hpp"

#if MRS_HAVE_PLANNING
#include "mrs/graph/configuration.hpp"
#include "mrs/planning/plan.hpp"
#include "plan_input.hpp"
#endif

namespace {

struct RenderCommandOptions {
  std::string file;
  std::string output;
  std::string plan;
  std::string title;
  int pixels = 800;
  std::size_t max_frames = 24;
  bool animate = false;
  bool no_legend = false;
};


const mrs::cli::CommandRegistrar kRender{"render", 25, [](CLI::App& app) {
  auto options = std::make_shared<RenderCommandOptions>();
  auto* sub = app.add_subcommand("render", "Draw a design as SVG: isometric cubes coloured by function, or a node-link "
                                           "drawing for designs without cells");
  sub->add_option("file", options->file, "mrs-design-1 file, or - for standard input")->required();
  sub->add_option("-o,--output", options->output, "SVG file to write (atomically)")->required();
#if MRS_HAVE_PLANNING
  sub->add_option("--plan", options->plan,
                  "Plan JSON (as written by `mrs plan --json`) to apply to FILE: draws the frames, moved modules "
                  "highlighted");
  sub->add_option("--max-frames", options->max_frames, "With --plan: at most this many frames, sampled evenly")
      ->capture_default_str()
      ->check(mrs::cli::integer_in(1, 100'000));
  sub->add_flag("--animate", options->animate, "With --plan: one SMIL-animated picture instead of a strip");
#endif
  sub->add_option("--size", options->pixels, "Longer side of the picture in pixels")
      ->capture_default_str()
      ->check(mrs::cli::integer_in(50, 20000));
  sub->add_option("--title", options->title, "Title above the picture (default: name and module count)");
  sub->add_flag("--no-legend", options->no_legend, "Leave out the colour legend");
  return mrs::cli::Handler{[options] {
    mrs::refuse_output_onto_input(options->output, {options->file, options->plan});
    const auto design = mrs::graph::read_design(options->file);
    mrs::render::RenderOptions render;
    render.title = options->title;
    render.max_pixels = options->pixels;
    render.legend = !options->no_legend;
    std::string svg;
    if (options->plan.empty()) {
      svg = mrs::render::render_svg(design, render);
    } else {
#if MRS_HAVE_PLANNING
      if (options->file == "-" && options->plan == "-") {
        throw mrs::InputError("<stdin>", "", "standard input can be read only once; give a file for the other input");
      }
      const auto start = mrs::graph::Configuration::from_design(design, options->file);
      const auto plan = mrs::cli::read_checked_plan(options->plan, start);
      std::vector<mrs::graph::Design> frames;
      for (const auto& frame : mrs::planning::frames(start, plan)) frames.push_back(frame.design());
      mrs::render::FramesOptions strip;
      strip.frame = render;
      if (strip.frame.title.empty()) {
        strip.frame.title = fmt::format("{} — plan of {} moves", design.name(), plan.moves.size());
      }
      strip.max_frames = options->max_frames;
      strip.animate = options->animate;
      svg = mrs::render::render_frames_svg(frames, strip);
#endif
    }
    mrs::write_file_atomically(options->output, svg);
    return 0;
  }};
}};

}  // namespace
