// SPDX-License-Identifier: BSD-3-Clause
#include "registry.hpp"

namespace mrs::cli {

std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

CommandRegistrar::CommandRegistrar(std::string name, int order, std::function<Handler(CLI::App&)> setup) {
  commands().push_back({std::move(name), order, std::move(setup)});
}

std::vector<DemoSection>& demo_sections() {
  static std::vector<DemoSection> all;
  return all;
}

DemoRegistrar::DemoRegistrar(std::string name, int order, std::function<void(DemoContext&)> run) {
  demo_sections().push_back({std::move(name), order, std::move(run)});
}

}  // namespace mrs::cli
