// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Self-registration of subcommands and demo sections, so that each lives in one file of cli/src/commands/.
//
//   static const mrs::cli::CommandRegistrar kEmbed{"embed", 30, [](CLI::App& app) { ... return handler; }};
//
// `setup` adds a subcommand to the app and returns the function that runs it (returning the exit code).

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace mrs::cli {

using Handler = std::function<int()>;

struct Command {
  std::string name;
  int order;  // position in --help
  std::function<Handler(CLI::App&)> setup;
};

std::vector<Command>& commands();

struct CommandRegistrar {
  CommandRegistrar(std::string name, int order, std::function<Handler(CLI::App&)> setup);
};

/// What a demo section gets: where to write figures and the report, and a stream for the readable report.
struct DemoContext {
  std::filesystem::path output_dir;  // where sections write: a temporary folder, put in place when all are done
  std::filesystem::path shown_dir;   // the report folder as the user named it, for messages
  std::string report_markdown;       // each section appends its part of report.md
  bool quick = false;                // --quick: smaller instances, for tests
};

struct DemoSection {
  std::string name;
  int order;
  std::function<void(DemoContext&)> run;  // prints progress to stdout, writes figures, appends to the report
};

std::vector<DemoSection>& demo_sections();

struct DemoRegistrar {
  DemoRegistrar(std::string name, int order, std::function<void(DemoContext&)> run);
};

}  // namespace mrs::cli
