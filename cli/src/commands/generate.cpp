// SPDX-License-Identifier: BSD-3-Clause
// `mrs generate KIND --modules N [--seed S] [-o FILE]`: a catalogue morphology or a seeded generator, as
// mrs-design-1 on standard output or written atomically to FILE.
#include <fmt/format.h>

#include "mrs/core/atomic_file.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/io.hpp"
#include "options.hpp"
#include "mrs/core/error.hpp"
#include "registry.hpp"

namespace {

struct GenerateOptions {
  std::string kind;
  std::size_t modules = 0;
  std::uint64_t seed = 1;
  std::string output = "-";
};

std::string kinds_help() {
  std::string text = "Kinds:\n";
  for (const auto& entry : mrs::graph::catalogue())
    text += fmt::format("  {:<14} {:>4}..{:<8} {}{}\n", entry.name, entry.min_modules, entry.max_modules,
                        entry.description, entry.seeded ? " (seeded)" : "");
  return text;
}

const mrs::cli::CommandRegistrar kGenerate{
    "generate", 10, [](CLI::App& app) {
      auto options = std::make_shared<GenerateOptions>();
      auto* sub = app.add_subcommand("generate", "Write a built-in morphology or a generated design (mrs-design-1)");
      sub->add_option("kind", options->kind, "Morphology or generator kind (see below)")->required();
      sub->add_option("--modules,-n", options->modules, "Exact number of modules")
          ->required()
          ->check(mrs::cli::integer_in(1, 10'000'000));
      sub->add_option("--seed", options->seed, "Seed of the seeded kinds")
          ->capture_default_str()
          ->check(mrs::cli::integer_in(0, mrs::cli::kMaxSeed));
      auto* output = sub->add_option("-o,--output", options->output, "Output file (default: standard output)");
      sub->footer(kinds_help());
      return mrs::cli::Handler{[options, output] {
        if (output->count() > 0 && options->output.empty())
          throw mrs::InputError("generate", "-o", "expected an output file name, found an empty one");
        const auto design = mrs::graph::make_design(options->kind, options->modules, options->seed);
        mrs::graph::write_design(design, options->output);
        return 0;
      }};
    }};

}  // namespace
