// `mrs scenario mtran [--modules N] [--json]`: the M-TRAN mission of the system controller (SPEC §6, §8): the
// chair becomes a stroller, then a wall, which becomes a stroller again. The thesis gives this scenario no
// sensing, so a script drives the transitions. Each transition reports the embedding answer of the stroller's
// (or wall's) design into the current configuration, the checked plan, RUN's checked clusters, packets, actions
// and energy. Exit code 0 when every certificate was checked and accepted, 4 otherwise.
#if defined(MRS_HAVE_CONTROLLER)

#include <fmt/format.h>

#include <memory>

#include "mrs/controller/mission.hpp"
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
      mission.add_option("--modules", o->modules, "Modules per morphology (>= 10)")->capture_default_str();
      mission.add_option("--energy", o->energy, "Every module's initial energy (default: Table 4.1's E/mu)");
      mission.add_flag("--json", o->json, "Machine-readable output");
      return mrs::cli::Handler{[o] {
        mrs::controller::BuiltinMission b = mrs::controller::builtin_mission("mtran", o->modules);
        if (o->energy >= 0) b.params.module_energy = o->energy;
        if (!o->json) {
          fmt::print("mission mtran ({} modules): {}\n", b.mission.modules, b.mission.description);
          b.params.on_period = [](const mrs::controller::PeriodRecord& p) {
            fmt::print("  {}\n", mrs::controller::format_period(p));
          };
        }
        const mrs::controller::MissionResult r = mrs::controller::run_mission(b.mission, b.params);
        if (o->json) {
          fmt::print("{}", mrs::controller::mission_json(r));
        } else {
          fmt::print("{}: {}; {} certificates checked, {}\n", mrs::controller::to_string(r.status), r.note,
                     r.certificates_checked, r.verified ? "all accepted" : "SOME REJECTED");
          for (const std::string& f : r.failures) fmt::print("  failure: {}\n", f);
        }
        return r.verified ? 0 : 4;
      }};
    }};

}  // namespace

#endif
