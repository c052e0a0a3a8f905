// SPDX-License-Identifier: BSD-3-Clause
// `mrs scenario MISSION [options]`: runs one of the thesis' missions end to end on built-in data (docs/cli.md). The
// missions (roombots, mtran, sensing, ...) register themselves through scenario_registry.hpp, each in its own file;
// this one only makes each a subcommand and dispatches to it.
#include <algorithm>
#include <map>
#include <memory>

#include "registry.hpp"
#include "scenario_registry.hpp"

namespace {

const mrs::cli::CommandRegistrar kScenario{
    "scenario", 80, [](CLI::App& app) {
      auto* sub = app.add_subcommand("scenario", "Run one of the thesis' missions end to end on built-in data");
      sub->require_subcommand(1);
      auto missions = mrs::cli::scenario_missions();
      std::sort(missions.begin(), missions.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
      auto handlers = std::make_shared<std::map<std::string, mrs::cli::Handler>>();
      for (const auto& mission : missions) {
        auto* m = sub->add_subcommand(mission.name, mission.description);
        (*handlers)[mission.name] = mission.setup(*m);
      }
      return mrs::cli::Handler{[sub, handlers] {
        for (auto* chosen : sub->get_subcommands()) return handlers->at(chosen->get_name())();
        return 2;  // unreachable: CLI11 requires one mission
      }};
    }};

}  // namespace
