// SPDX-License-Identifier: BSD-3-Clause
// `mrs render FILE [--plan PLAN] -o OUT.svg`: an SVG picture of a design (isometric cubes for configurations, a
// layered node-link drawing otherwise), or with --plan the frames of a plan applied to FILE, the moved modules
// highlighted. FILE `-` reads standard input; OUT is written atomically.
#include <fmt/format.h>

#include <algorithm>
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

// The most module pictures (frames × modules) one strip holds: 4·10^6, about 160 MB of SVG (the frames themselves
// are streamed: two are held at a time).
constexpr std::size_t kMaxModulePictures = 4'000'000;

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

const mrs::cli::CommandRegistrar kRender{
    "render", 25, [](CLI::App& app) {
      auto options = std::make_shared<RenderCommandOptions>();
      auto* sub = app.add_subcommand("render",
                                     "Draw a design as SVG: isometric cubes coloured by function, or a node-link "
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
          mrs::cli::refuse_stdin_twice({options->file, options->plan});
          // The SVG takes about 40 bytes a module picture: frames × modules is bounded before the plan is read, so that
          // --max-frames 100000 on 4000 modules (16 GB of SVG) is refused rather than tried.
          const std::size_t frames_held = std::min<std::size_t>(options->max_frames, 100'000);
          if (frames_held * std::max<std::size_t>(design.module_count(), 1) > kMaxModulePictures) {
            throw mrs::InputError(
                "render", "--max-frames",
                fmt::format(
                    "{} frames of {} modules are more than {} module pictures; choose "
                    "--max-frames {} or fewer",
                    frames_held, design.module_count(), kMaxModulePictures,
                    std::max<std::size_t>(2, kMaxModulePictures / std::max<std::size_t>(design.module_count(), 1))));
          }
          const auto start = mrs::graph::Configuration::from_design(design, options->file);
          const auto plan = mrs::cli::read_checked_plan(options->plan, start, options->file);
          // Only the frames the strip shows are built, replaying the moves on one list of modules (building every frame
          // first took 1.23 GB for a 2448-move plan even with --max-frames 2). A plan with parallel steps draws one
          // frame per step: the moves in step order, a frame after each step.
          std::vector<std::size_t> order;  // move indices in execution order
          std::vector<std::size_t> after;  // after[k]: moves done after k frames' worth (k moves, or k steps)
          if (plan.steps) {
            after.push_back(0);
            for (const std::vector<std::size_t>& step : *plan.steps) {
              order.insert(order.end(), step.begin(), step.end());
              after.push_back(order.size());
            }
          } else {
            for (std::size_t i = 0; i <= plan.moves.size(); ++i) {
              if (i < plan.moves.size()) order.push_back(i);
              after.push_back(i);
            }
          }
          const std::vector<std::size_t> shown = mrs::render::sampled_frames(after.size(), options->max_frames);
          mrs::render::FramesOptions strip;
          strip.frame = render;
          if (strip.frame.title.empty()) {
            strip.frame.title = plan.steps ? fmt::format("{} — plan of {} moves in {} steps", design.name(),
                                                         plan.moves.size(), plan.steps->size())
                                           : fmt::format("{} — plan of {} moves", design.name(), plan.moves.size());
          }
          strip.max_frames = options->max_frames;
          strip.steps = shown;
          strip.animate = options->animate;
          // The shown frames are built one at a time, replaying the moves on one list of modules, and the SVG is
          // written as it is drawn (holding 1000 frames of 4000 modules and their SVG took 1.3 GB).
          const auto frames = [&](const mrs::render::FrameVisitor& visit) {
            std::vector<mrs::graph::Module> modules(start.design().modules().begin(), start.design().modules().end());
            std::size_t applied = 0;
            for (const std::size_t k : shown) {
              for (; applied < after[k]; ++applied) {
                const auto& move = plan.moves[order[applied]];
                modules[move.module.index()].cell = move.to;
              }
              if (k == 0) {
                visit(start.design());
              } else {
                visit(mrs::graph::Design::with_face_links(start.design().name() + "-" + std::to_string(k), modules));
              }
            }
          };
          mrs::AtomicOutput out(options->output);
          mrs::render::write_frames_svg(frames, strip, [&](std::string_view piece) { out.write(piece); });
          out.commit();
          return 0;
#endif
        }
        mrs::write_file_atomically(options->output, svg);
        return 0;
      }};
    }};

}  // namespace
