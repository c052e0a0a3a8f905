// SPDX-License-Identifier: BSD-3-Clause
// `mrs view FILE [--plan PLAN] [--embedding ANSWER --sub SUB] -o OUT.html`: one self-contained 3-D viewer page
// (render/viewer.hpp) of a configuration, of a plan applied to it (a step slider, play/pause, the moving module or
// step highlighted) or of an embedding of SUB into it (images and path interiors coloured apart). A plan is
// replayed by the checkers before it is shown (plan_input.hpp), an embedding answer is read and checked by proofs/
// alone; OUT is written atomically.
#include <fmt/format.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/core/json_reader.hpp"
#include "mrs/graph/io.hpp"
#include "mrs/render/viewer.hpp"
#include "options.hpp"
#include "registry.hpp"

#if MRS_HAVE_PLANNING
#include "mrs/graph/configuration.hpp"
#include "mrs/planning/plan.hpp"
#include "plan_input.hpp"
#endif
#include "mrs/proofs/answer_json.hpp"

namespace {

struct ViewOptions {
  std::string file;
  std::string output;
  std::string plan;
  std::string embedding;
  std::string sub;
  std::string title;
};

// The roles of an embedding's witness on the viewed (super) design: images, and the interiors of the paths.
void add_embedding(mrs::render::ViewerInput& input, const mrs::graph::Design& sub, const mrs::graph::Design& super,
                   const std::string& path) {
  const std::string source = mrs::source_name(path);
  const nlohmann::json document = mrs::parse_json(mrs::read_file(path), source);
  const mrs::proofs::SavedAnswer answer =
      mrs::proofs::saved_answer_from_json(mrs::JsonCursor(document, source), sub, super);
  if (!answer.embeds || !*answer.embeds || !answer.witness) {
    throw mrs::InputError(source, "embeds", "expected a yes answer with its witness (the viewer shows a mapping)");
  }
  if (const auto check = mrs::proofs::check_saved_answer(sub, super, answer); !check.ok) {
    throw mrs::InputError(source, "mapping", "the embedding checker rejects it: " + check.reason);
  }
  const std::size_t n = super.module_count();
  input.roles.assign(n, mrs::render::ViewerRole::none);
  input.image_of.assign(n, "");
  for (const auto& link : answer.witness->paths) {
    for (std::size_t k = 1; k + 1 < link.path.size(); ++k)
      input.roles[link.path[k].index()] = mrs::render::ViewerRole::path_interior;
    input.paths.push_back(link.path);
  }
  for (std::size_t i = 0; i < answer.witness->image.size(); ++i) {
    const auto image = answer.witness->image[i];
    input.roles[image.index()] = mrs::render::ViewerRole::image;
    input.image_of[image.index()] = sub.module(mrs::graph::ModuleId{static_cast<std::uint32_t>(i)}).label.to_string();
  }
}

const mrs::cli::CommandRegistrar kView{
    "view", 26, [](CLI::App& app) {
      auto options = std::make_shared<ViewOptions>();
      auto* sub = app.add_subcommand(
          "view",
          "Write a self-contained 3-D viewer page (HTML, three.js inlined, no network): a configuration, a plan "
          "with a step slider, or an embedding");
      sub->add_option("file", options->file,
                      "mrs-design-1 configuration (every module has a cell), or - for standard input")
          ->required();
      sub->add_option("-o,--output", options->output, "HTML file to write (atomically)")->required();
#if MRS_HAVE_PLANNING
      sub->add_option("--plan", options->plan,
                      "Plan JSON (as written by `mrs plan --json`) of FILE: played step by step, checked first");
#endif
      sub->add_option("--embedding", options->embedding,
                      "An `mrs embed SUB FILE --json` yes answer: its images and path interiors in FILE (needs --sub)");
      sub->add_option("--sub", options->sub, "With --embedding: the embedded design SUB, to check the answer");
      sub->add_option("--title", options->title, "Title of the page (default: name and module count)");
      return mrs::cli::Handler{[options] {
        mrs::refuse_output_onto_input(options->output,
                                      {options->file, options->plan, options->embedding, options->sub});
        if (!options->embedding.empty() && options->sub.empty()) {
          throw mrs::InputError("view", "--embedding",
                                "expected --sub SUB.json too: the answer is checked against both designs");
        }
        if (options->embedding.empty() && !options->sub.empty()) {
          throw mrs::InputError("view", "--sub", "expected --embedding ANSWER.json with it");
        }
        if (!options->plan.empty() && !options->embedding.empty()) {
          throw mrs::InputError("view", "--embedding", "expected either --plan or --embedding, not both");
        }
        if (!mrs::render::viewer_available()) {
          throw mrs::InputError("view", "",
                                "this mrs was built without three.js (Debian package libjs-three); install "
                                "it and rebuild to write viewer pages");
        }
        const auto design = mrs::graph::read_design(options->file);
        if (!design.has_cells()) {
          throw mrs::InputError(
              mrs::source_name(options->file), "modules",
              "expected a configuration (every module with a cell); `mrs render` draws designs without cells");
        }
        mrs::render::ViewerInput input;
        input.design = &design;
        input.title = options->title;
#if MRS_HAVE_PLANNING
        if (!options->plan.empty()) {
          mrs::cli::refuse_stdin_twice({options->file, options->plan});
          const auto start = mrs::graph::Configuration::from_design(design, options->file);
          const auto plan = mrs::cli::read_checked_plan(options->plan, start, options->file);
          const auto add = [&](std::size_t index) {
            const auto& move = plan.moves[index];
            input.moves.push_back({move.module, move.to, move.kind == mrs::planning::MoveKind::convex});
          };
          if (plan.steps) {
            for (const auto& step : *plan.steps) {
              for (const std::size_t index : step) add(index);
              input.step_ends.push_back(input.moves.size());
            }
          } else {
            for (std::size_t i = 0; i < plan.moves.size(); ++i) add(i);
          }
          if (input.title.empty()) {
            input.title = plan.steps ? fmt::format("{} — {} modules, plan of {} moves in {} steps", design.name(),
                                                   design.module_count(), plan.moves.size(), plan.steps->size())
                                     : fmt::format("{} — {} modules, plan of {} moves", design.name(),
                                                   design.module_count(), plan.moves.size());
          }
        }
#endif
        std::optional<mrs::graph::Design> sub_design;
        if (!options->embedding.empty()) {
          mrs::cli::refuse_stdin_twice({options->file, options->sub, options->embedding});
          sub_design = mrs::graph::read_design(options->sub);
          add_embedding(input, *sub_design, design, options->embedding);
          if (input.title.empty()) {
            input.title = fmt::format("'{}' ({} modules) embedded in '{}' ({} modules)", sub_design->name(),
                                      sub_design->module_count(), design.name(), design.module_count());
          }
        }
        mrs::write_file_atomically(options->output, mrs::render::viewer_html(input));
        return 0;
      }};
    }};

}  // namespace
