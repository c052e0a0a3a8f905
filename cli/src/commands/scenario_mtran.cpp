// SPDX-License-Identifier: BSD-3-Clause
// `mrs scenario mtran [--modules N] [--json]`: the M-TRAN mission of the system controller (docs/design/controller.md,
// docs/cli.md): the chair becomes a stroller, then a wall, which becomes a stroller again. The thesis gives this
// scenario no sensing, so a script drives the transitions. Each transition reports the embedding answer of the
// stroller's (or wall's) design into the current configuration, the checked plan, RUN's checked clusters, packets,
// actions and energy. Exit code 0 when every certificate was checked and accepted, 4 otherwise.
#if defined(MRS_HAVE_CONTROLLER)

#include <fmt/format.h>

#include <memory>

#include "mrs/controller/mission.hpp"
#include "mission_output.hpp"
#include "options.hpp"
#include "scenario_registry.hpp"

namespace {

struct MtranOptions {
  std::size_t modules = 30;
  double energy = -1;  // < 0: Table 4.1's E_Mi for μ
  bool json = false;
};

const mrs::cli::ScenarioRegistrar kMtran{
    "mtran", 50, "M-TRAN: chair and wall into a stroller (embedding answers, checked plans, RUN)",
    [](CLI::App& mission) {
      auto o = std::make_shared<MtranOptions>();
      mission.add_option("--modules", o->modules, "Modules per morphology (>= 10)")
          ->capture_default_str()
          ->check(mrs::cli::integer_in(1, 10'000'000));
      mission.add_option("--energy", o->energy, "Every module's initial energy (default: Table 4.1's E/mu)")
          ->check(mrs::cli::real_in(0, mrs::cli::kLargeReal));
      mission.add_flag("--json", o->json, "Machine-readable output");
      return mrs::cli::Handler{[o] {
        mrs::controller::BuiltinMission b = mrs::controller::builtin_mission("mtran", o->modules);
        if (o->energy >= 0) b.params.module_energy = o->energy;
        const std::string heading =
            fmt::format("mission mtran ({} modules): {}", b.mission.modules, b.mission.description);
        return mrs::cli::run_and_print_mission(b, heading, o->json);
      }};
    }};

}  // namespace

#endif
