// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: planning::parse_plan on arbitrary bytes against a fixed start configuration. Any outcome other
// than a Plan or mrs::InputError (a crash, another exception, a sanitizer report) is a bug. A parsed plan is
// also handed to the checker, which must answer without crashing.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mrs/core/error.hpp"
#include "mrs/planning/plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using mrs::graph::Configuration;
  static const Configuration start = Configuration::from_cells("l", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  static const Configuration goal = Configuration::from_cells("g", {{0, 1, 0}, {1, 0, 0}, {1, 1, 0}});
  try {
    const auto plan =
        mrs::planning::parse_plan(std::string_view(reinterpret_cast<const char*>(data), size), start, "<fuzz>");
    (void)mrs::planning::verify(start, goal, plan);
  } catch (const mrs::InputError&) {
  }
  return 0;
}
