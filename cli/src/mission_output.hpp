// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Runs a built-in mission of the system controller and prints it: one progress line per period and a closing
// line, or the whole result as JSON. Shared by `mrs mission` and `mrs scenario mtran`.
// Returns the exit code: 0 when every certificate was checked and accepted, 4 otherwise.
#if defined(MRS_HAVE_CONTROLLER)

#include <fmt/format.h>

#include <string>

#include "mrs/controller/mission.hpp"

namespace mrs::cli {

inline int run_and_print_mission(mrs::controller::BuiltinMission& built, const std::string& heading, bool json) {
  mrs::controller::validate_mission(built.mission, built.params);  // nothing is printed for a mission that cannot run
  if (!json) {
    fmt::print("{}\n", heading);
    built.params.on_period = [](const mrs::controller::PeriodRecord& p) {
      fmt::print("  {}\n", mrs::controller::format_period(p));
    };
  }
  const mrs::controller::MissionResult r = mrs::controller::run_mission(built.mission, built.params);
  if (json) {
    fmt::print("{}", mrs::controller::mission_json(r));
  } else {
    fmt::print("{}: {}; {} certificates checked, {}\n", mrs::controller::to_string(r.status), r.note,
               r.certificates_checked, r.verified ? "all accepted" : "SOME REJECTED");
    for (const std::string& f : r.failures) fmt::print("  failure: {}\n", f);
  }
  return r.verified ? 0 : 4;
}

}  // namespace mrs::cli

#endif
