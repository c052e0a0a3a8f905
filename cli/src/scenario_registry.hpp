// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Missions of `mrs scenario MISSION ...` (docs/cli.md): each mission lives in its own file of cli/src/commands/ and
// registers itself here, the way commands register in registry.hpp; scenario.cpp turns them into subcommands.
//
//   static const mrs::cli::ScenarioRegistrar kSensing{"sensing", 30, "The sensing mission (thesis ch. 3)",
//       [](CLI::App& mission) {
//         auto json = std::make_shared<bool>(false);
//         mission.add_flag("--json", *json, "Machine-readable output");
//         return mrs::cli::Handler{[json] { ...; return 0; }};
//       }};
//
// `setup` receives the mission's own subcommand (`mrs scenario sensing`), adds its options there and returns the
// function that runs it (returning the exit code). Capture option storage in shared_ptrs, as for commands.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "registry.hpp"

namespace mrs::cli {

struct ScenarioMission {
  std::string name;         // e.g. "sensing"
  int order;                // position in `mrs scenario --help`
  std::string description;  // one line for --help
  std::function<Handler(CLI::App& mission)> setup;
};

/// Every registered mission, in registration order (scenario.cpp sorts them by `order`).
std::vector<ScenarioMission>& scenario_missions();

struct ScenarioRegistrar {
  ScenarioRegistrar(std::string name, int order, std::string description, std::function<Handler(CLI::App&)> setup);
};

}  // namespace mrs::cli
