// SPDX-License-Identifier: BSD-3-Clause
// Demo section "catalogue": builds every built-in morphology at the scenario sizes, checks that each is connected with
// exactly the asked count, and renders it.
#include <fmt/format.h>

#include "mrs/core/atomic_file.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/render/svg.hpp"
#include "registry.hpp"

namespace {

const mrs::cli::DemoRegistrar kCatalogue{
    "catalogue", 0, [](mrs::cli::DemoContext& context) {
      using namespace mrs::graph;
      std::string table =
          "## Catalogue\n\nEvery built-in morphology, built, checked (connected, exact module count, "
          "distinct cells) and rendered.\n\n| kind | scenario | modules | links | connected | picture |\n"
          "|---|---|---|---|---|---|\n";
      std::size_t failures = 0;
      for (const auto& entry : catalogue()) {
        if (entry.scenario == "generator") continue;
        const std::vector<std::size_t> sizes =
            context.quick ? std::vector<std::size_t>{30} : std::vector<std::size_t>{30, 100, 1000};
        for (std::size_t modules : sizes) {
          const auto design = make_design(entry.name, modules);
          const bool connected = is_connected(design);
          const bool exact = design.module_count() == modules && design.has_cells();
          if (!connected || !exact) ++failures;
          const std::string file = fmt::format("catalogue-{}-{}.svg", entry.name, modules);
          mrs::write_file_atomically((context.output_dir / file).string(), mrs::render::render_svg(design));
          fmt::print("   {:<12} {:>5} modules  {:>5} links  {}\n", entry.name, design.module_count(),
                     design.link_count(), connected && exact ? "connected, exact count" : "FAILED CHECK");
          table +=
              fmt::format("| {} | {} | {} | {} | {} | ![{}]({}) |\n", entry.name, entry.scenario, design.module_count(),
                          design.link_count(), connected ? "yes" : "**no**", entry.name, file);
        }
      }
      context.report_markdown += table + "\n";
      if (failures != 0)
        throw std::runtime_error(fmt::format("{} catalogue morphologies failed their check", failures));
    }};

}  // namespace
