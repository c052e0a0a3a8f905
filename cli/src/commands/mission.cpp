// SPDX-License-Identifier: BSD-3-Clause
// `mrs mission NAME [--modules N] [--robot-modules N] [--energy E] [--accounting protocol|thesis] [--medium
// links|broadcast] [--readings CSV [--config FILE]] [--json]`: runs a built-in mission of the system controller
// (sensing, roombots, mtran) and prints one line per period, or the whole result as JSON. With --readings (sensing
// only) the periods come from a readings CSV instead of the generator, decided with the thesis config or --config. Exit
// code 0 when every certificate was checked and accepted.
#if defined(MRS_HAVE_CONTROLLER)

#include <fmt/format.h>

#include <memory>

#include "mrs/controller/mission.hpp"
#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/decision/io.hpp"
#include "mission_output.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace {

struct MissionOptions {
  std::string name;
  std::size_t modules = 30;
  std::size_t robot_modules = 0;
  double energy = -1;
  std::string readings;
  std::string config;
  std::uint64_t seed = 1;
  std::string accounting = "protocol";
  std::string medium = "links";
  bool json = false;
};

const mrs::cli::CommandRegistrar kMission{
    "mission", 75, [](CLI::App& app) {
      auto o = std::make_shared<MissionOptions>();
      auto* sub = app.add_subcommand("mission", "Run a whole mission of the system controller (the thesis' loop)");
      sub->add_option("name", o->name, "sensing | roombots | mtran")->required();
      sub->add_option("--modules", o->modules, "Modules per morphology (>= 10)")
          ->capture_default_str()
          ->check(mrs::cli::integer_in(1, 10'000'000));
      sub->add_option("--robot-modules", o->robot_modules,
                      "The robot's modules when it is larger than its morphologies (0: --modules); each morphology is "
                      "formed inside it, the spare modules kept connected")
          ->check(mrs::cli::integer_in(0, 10'000'000));
      sub->add_option("--energy", o->energy, "Every module's initial energy (default: Table 4.1's E/mu)")
          ->check(mrs::cli::real_in(0, mrs::cli::kLargeReal));
      sub->add_option("--readings", o->readings, "Readings CSV for the sensing mission (header of detector names)");
      sub->add_option("--config", o->config, "Decision config (mrs-decision-1) for --readings");
      sub->add_option("--seed", o->seed, "Seed of the generator, planner and embedding")
          ->capture_default_str()
          ->check(mrs::cli::integer_in(0, mrs::cli::kMaxSeed));
      sub->add_option("--accounting", o->accounting,
                      "RUN packets charged: protocol or thesis (docs/design/clustering.md)")
          ->capture_default_str()
          ->check(CLI::IsMember({"protocol", "thesis"}));
      sub->add_option("--medium", o->medium, "links (a broadcast to k neighbours is k packets) or broadcast (one)")
          ->capture_default_str()
          ->check(CLI::IsMember({"links", "broadcast"}));
      sub->add_flag("--json", o->json, "Machine-readable output");
      return mrs::cli::Handler{[o] {
        mrs::controller::BuiltinMission b = mrs::controller::builtin_mission(o->name, o->modules, o->seed);
        b.mission.robot_modules = o->robot_modules;
        if (o->energy >= 0) b.params.module_energy = o->energy;
        b.params.run.energy.accounting =
            o->accounting == "thesis" ? mrs::clustering::Accounting::thesis : mrs::clustering::Accounting::protocol;
        b.params.run.energy.medium =
            o->medium == "broadcast" ? mrs::clustering::Medium::broadcast : mrs::clustering::Medium::links;
        if (!o->config.empty() && o->readings.empty()) throw mrs::InputError("mission", "--config", "needs --readings");
        if (!o->readings.empty()) {
          if (!b.mission.sensing)
            throw mrs::InputError("mission", "--readings", "only the sensing mission reads readings");
          mrs::decision::DecisionConfig config = b.mission.sensing->config;
          if (!o->config.empty()) config = mrs::decision::read_decision_config(mrs::read_file(o->config), o->config);
          b.mission.sensing = mrs::controller::sensing_from_csv(mrs::read_file(o->readings), o->readings, config);
        }
        const std::string heading =
            fmt::format("mission {} ({} modules): {}", b.mission.name, b.mission.modules, b.mission.description);
        return mrs::cli::run_and_print_mission(b, heading, o->json);
      }};
    }};

}  // namespace

#endif
