// SPDX-License-Identifier: BSD-3-Clause
// Demo section "fewer" (order 65): missions whose robot is larger than its morphologies, at the sizes of the thesis'
// chapter 5 (a design of n_b = 100–300 modules formed from a robot of n_p = 500–4000). Each transition asks the
// embedding first (a yes forms the morphology without moving), else plans a fewer-module goal (planning::plan_fewer):
// the morphology placed inside the robot, the spare modules kept connected, the witness of the morphology in the end
// configuration checked. Every number comes from mrs::controller; this file only runs and prints.
#if defined(MRS_HAVE_CONTROLLER)

#include <fmt/format.h>

#include <chrono>
#include <string>
#include <vector>

#include "mrs/controller/mission.hpp"
#include "registry.hpp"

namespace {

namespace ctl = mrs::controller;

struct Size {
  std::string mission;
  std::size_t morphology;
  std::size_t robot;
};

const mrs::cli::DemoRegistrar kFewer{
    "fewer", 65, [](mrs::cli::DemoContext& ctx) {
      // --quick keeps the smallest pair; the full demo adds 100 in 500 and 300 in 2000.
      std::vector<Size> sizes{{"roombots", 30, 100}};
      if (!ctx.quick) {
        sizes.push_back({"mtran", 100, 500});
        sizes.push_back({"mtran", 300, 2000});
      }
      std::string md =
          "## Robots larger than their morphologies (thesis chapter 5 sizes)\n\n"
          "The robot is built as the mission's first morphology with n_p modules; every later morphology (n_b "
          "modules) is formed inside it. The embedding is asked first: a yes forms the morphology without a move "
          "(only RUN's communication is charged); otherwise the morphology is placed inside the robot (the placement "
          "with the least function-compatible assignment of its cells to any n_b modules), the spare modules keep "
          "their cells where the robot stays connected, and the plan is checked step by step; the witness of the "
          "morphology in the end configuration is checked by `proofs::check_embedding`. *Bound*: the least "
          "assignment cost over the placements tried (each module that ends on a target cell moves at least its "
          "distance, each module that leaves one at least once). Energy: 1000 units per module, so that every "
          "transition runs.\n\n"
          "| mission | n_b in n_p | transition | embedding | formed | moves | bound | ratio | packets | seconds |\n"
          "|---|---|---|---|---|---|---|---|---|---|\n";
      for (const Size& s : sizes) {
        ctl::BuiltinMission b = ctl::builtin_mission(s.mission, s.morphology);
        b.mission.robot_modules = s.robot;
        b.params.module_energy = 1000.0;
        fmt::print("   mission {}: morphologies of {} modules in a robot of {}\n", s.mission, s.morphology, s.robot);
        auto last = std::chrono::steady_clock::now();
        std::vector<double> seconds;
        b.params.on_period = [&](const ctl::PeriodRecord& p) {
          const auto now = std::chrono::steady_clock::now();
          seconds.push_back(std::chrono::duration<double>(now - last).count());
          last = now;
          fmt::print("   [{} in {}] {}\n", s.morphology, s.robot, ctl::format_period(p));
          std::fflush(stdout);
        };
        const ctl::MissionResult r = ctl::run_mission(b.mission, b.params);
        fmt::print("   [{} in {}] {}: {} ({} certificates checked, {})\n", s.morphology, s.robot,
                   ctl::to_string(r.status), r.note, r.certificates_checked,
                   r.verified ? "all accepted" : "SOME REJECTED");
        for (std::size_t k = 0; k < r.periods.size(); ++k) {
          const ctl::PeriodRecord& p = r.periods[k];
          if (!p.transition) continue;
          const ctl::TransitionRecord& t = *p.transition;
          const std::string ratio =
              t.lower_bound == 0
                  ? (t.moves == 0 ? "1.00" : "–")
                  : fmt::format("{:.2f}", static_cast<double>(t.moves) / static_cast<double>(t.lower_bound));
          md += fmt::format("| {} | {} in {} | {} → {} | {} | {} | {} | {} | {} | {} | {:.2f} |\n", s.mission,
                            s.morphology, s.robot, t.from, t.to,
                            t.embedding_asked ? mrs::embedding::to_string(t.embedding_answer) : "not asked",
                            t.formed_by_embedding ? "in place" : (t.target_witness ? "planned, witness checked" : "no"),
                            t.moves, t.lower_bound, ratio, t.packets, k < seconds.size() ? seconds[k] : 0.0);
        }
        md += fmt::format("\nMission {} ({} in {}): {}, {} certificates checked, {}.\n\n", s.mission, s.morphology,
                          s.robot, ctl::to_string(r.status), r.certificates_checked,
                          r.verified ? "all accepted" : "some rejected");
      }
      ctx.report_markdown += md;
    }};

}  // namespace

#endif
