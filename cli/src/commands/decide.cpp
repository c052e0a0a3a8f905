// SPDX-License-Identifier: BSD-3-Clause
// `mrs decide READINGS.csv [--config FILE] [--json]` (docs/cli.md, thesis chapter 3): reads a CSV of readings (a header
// of detector names, one row per slot), runs the sensing pipeline period by period and reports, per period, the stored
// vectors, the bits of every storage method, the decision and every strength. Without --config the thesis' scenario is
// used (temperature, salinity, humidity as in §3.6; Fig. 3.3; boat / wheel / snake).
#if defined(MRS_HAVE_DECISION)

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>

#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/decision/io.hpp"
#include "mrs/decision/report.hpp"
#include "mrs/decision/scenario.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace {

namespace dc = mrs::decision;

struct DecideOptions {
  std::string readings;
  std::string config;
  std::optional<double> epsilon;
  bool json = false;
};

const mrs::cli::CommandRegistrar kDecide{
    "decide", 40, [](CLI::App& app) {
      auto options = std::make_shared<DecideOptions>();
      auto* sub = app.add_subcommand("decide",
                                     "Reduce sensor readings (Algorithm 1) and decide the morphology per period "
                                     "(Algorithms 2 and 3), with the bits of every storage method");
      sub->add_option("readings", options->readings,
                      "Readings CSV: a header of detector names, one row per slot ('-' for "
                      "standard input)")
          ->required();
      sub->add_option(
          "--config", options->config,
          "Decision config JSON (mrs-decision-1: detectors with epsilon, resolution and score bands; events "
          "and their morphologies; period). Default: the thesis' scenario");
      sub->add_option("--epsilon", options->epsilon,
                      "Without --config: the thesis' epsilon for all detectors (default 0.5)")
          ->check(mrs::cli::real_in(0, 1e300, true));
      sub->add_flag("--json", options->json, "Machine-readable output");
      sub->footer("Exit codes: 0 success, 2 bad input (the message names the file, line and column or JSON path).");
      return mrs::cli::Handler{[options] {
        dc::DecisionConfig config;
        // Said before either is read: reading the config from standard input first left nothing for the readings,
        // which then failed with a JSON message about the wrong file.
        mrs::cli::refuse_stdin_twice({options->config, options->readings});
        if (!options->config.empty()) {
          if (options->epsilon)
            throw mrs::InputError(options->config, "--epsilon", "give epsilon in the config file, not with --epsilon");
          config = dc::read_decision_config(mrs::read_file(options->config), options->config);
        } else {
          config = dc::thesis_config(options->epsilon.value_or(0.5));
        }
        const std::string source = options->readings == "-" ? "<stdin>" : options->readings;
        const dc::Readings readings =
            dc::align_to_config(dc::read_readings_csv(mrs::read_file(options->readings), source), config);
        const auto reports = dc::run_pipeline(readings, config);
        if (options->json) {
          std::cout << dc::run_json(source, readings.detectors, reports, config).dump(2) << '\n';
        } else {
          std::string names;
          for (const auto& d : config.detectors) names += (names.empty() ? "" : ", ") + d.name;
          fmt::print("{}: {} slots of {} detectors ({}), period {} slots\n", source, readings.slots(),
                     config.detectors.size(), names, config.period);
          fmt::print("{}", dc::periods_table(reports, config));
        }
        return 0;
      }};
    }};

}  // namespace

#endif
