// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target for the exchange-format readers (graph/exchange.hpp: CubeSlider and Pathfinder JSON, .scen): any
// input is recognised and either parses into a design (and moves) that survive a write/read round trip unchanged,
// or is rejected with mrs::InputError. Anything else (a crash, another exception, a failed round trip) is a finding.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "mrs/core/error.hpp"
#include "mrs/graph/exchange.hpp"
#include "mrs/graph/io.hpp"

namespace {

bool same_modules(const mrs::graph::Design& a, const mrs::graph::Design& b) {
  if (a.module_count() != b.module_count()) return false;
  for (std::size_t i = 0; i < a.module_count(); ++i)
    if (!(a.modules()[i] == b.modules()[i])) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using mrs::graph::ExchangeFormat;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    switch (mrs::graph::detect_exchange_format(text, "fuzz")) {
      case ExchangeFormat::mrs:
        break;  // fuzz/design_reader's business
      case ExchangeFormat::cubeslider: {
        const auto design = mrs::graph::parse_cubeslider(text, "fuzz.json", "fuzz");
        const auto again = mrs::graph::parse_cubeslider(mrs::graph::format_cubeslider(design), "again.json", "fuzz");
        if (!(again == design)) std::abort();
        break;
      }
      case ExchangeFormat::pathfinder: {
        const auto design = mrs::graph::parse_pathfinder(text, "fuzz.json", "fuzz");
        const auto again = mrs::graph::parse_pathfinder(mrs::graph::format_pathfinder(design), "again.json", "other");
        if (!(again == design)) std::abort();
        break;
      }
      case ExchangeFormat::scenario: {
        const auto scenario = mrs::graph::parse_scenario(text, "fuzz.scen");
        const auto again = mrs::graph::parse_scenario(
            mrs::graph::format_scenario(scenario.design, scenario.steps, scenario.description), "again.scen");
        if (!same_modules(again.design, scenario.design) || again.steps.size() != scenario.steps.size()) std::abort();
        for (std::size_t s = 0; s < again.steps.size(); ++s) {
          if (again.steps[s].size() != scenario.steps[s].size()) std::abort();
          for (std::size_t k = 0; k < again.steps[s].size(); ++k) {
            const auto& x = again.steps[s][k];
            const auto& y = scenario.steps[s][k];
            if (!(x.module == y.module && x.from == y.from && x.to == y.to)) std::abort();
          }
        }
        break;
      }
    }
  } catch (const mrs::InputError&) {
    return 0;
  }
  return 0;
}
