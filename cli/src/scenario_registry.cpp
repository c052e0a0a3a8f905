// SPDX-License-Identifier: BSD-3-Clause
#include "scenario_registry.hpp"

namespace mrs::cli {

std::vector<ScenarioMission>& scenario_missions() {
  static std::vector<ScenarioMission> all;  // a function-local static: safe from any static initialiser
  return all;
}

ScenarioRegistrar::ScenarioRegistrar(std::string name, int order, std::string description,
                                     std::function<Handler(CLI::App&)> setup) {
  scenario_missions().push_back({std::move(name), order, std::move(description), std::move(setup)});
}

}  // namespace mrs::cli
