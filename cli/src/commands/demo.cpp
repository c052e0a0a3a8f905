// SPDX-License-Identifier: BSD-3-Clause
// `mrs demo`: the main job. Runs every registered demo section in order (catalogue, sensing, embedding, planning,
// clustering, ...), each printing progress and writing its figures, then writes the report folder's report.md.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fmt/format.h>

#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/core/folder_output.hpp"
#include "registry.hpp"

namespace {

struct DemoOptions {
  std::string output = "mrs-report";
  bool quick = false;
  std::vector<std::string> only;
};

const mrs::cli::CommandRegistrar kDemo{
    "demo", 0, [](CLI::App& app) {
      auto options = std::make_shared<DemoOptions>();
      auto* sub =
          app.add_subcommand("demo", "The main job: run the thesis' missions on built-in data and write a report");
      sub->add_option("-o,--output", options->output, "Report folder")->capture_default_str();
      sub->add_flag("--quick", options->quick, "Smaller instances (seconds, for tests)");
      sub->add_option("--only", options->only, "Run only these sections");
      return mrs::cli::Handler{[options] {
        auto sections = mrs::cli::demo_sections();
        std::sort(sections.begin(), sections.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
        for (const auto& name : options->only) {
          const bool known =
              std::any_of(sections.begin(), sections.end(), [&](const auto& s) { return s.name == name; });
          if (!known) throw mrs::InputError("demo", "--only", "unknown section \"" + name + "\"");
        }
        // Built whole in a temporary folder beside the report folder and put in place at the end (a full disk or a
        // refused report.md left figures without their report).
        mrs::FolderOutput folder(options->output);

        mrs::cli::DemoContext context;
        context.output_dir = folder.path();
        context.shown_dir = options->output;
        context.quick = options->quick;
        context.report_markdown = "# mrs demo report\n\nWritten by `mrs demo`" +
                                  std::string(options->quick ? " --quick" : "") +
                                  ". Every figure is an SVG file beside this report.\n\n";
        for (const auto& section : sections) {
          if (!options->only.empty() &&
              std::find(options->only.begin(), options->only.end(), section.name) == options->only.end())
            continue;
          fmt::print("== {} ==\n", section.name);
          std::fflush(stdout);
          const auto start = std::chrono::steady_clock::now();
          section.run(context);
          const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          fmt::print("   {} done in {:.2f} s\n", section.name, seconds);
        }
        mrs::write_file_atomically((folder.path() / "report.md").string(), context.report_markdown);
        folder.publish("report.md");
        fmt::print("report: {}\n", (std::filesystem::path(options->output) / "report.md").string());
        return 0;
      }};
    }};

}  // namespace
