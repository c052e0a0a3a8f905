// SPDX-License-Identifier: BSD-3-Clause
// `mrs scenario sensing [--epsilon E] [--seed S] [--periods P] [--data DIR] [--json]`: the thesis' sensing
// mission (section 3.6): temperature, humidity and salinity; boat, wheel and snake; Fig. 3.3; τ = 100; the ε grid
// {0.2, 0.5, 0.75, 1}. Reports the run at --epsilon period by period (stored vectors, bits of every method,
// decision, strengths) and the totals at every ε of the grid. Data: the built-in generator, or with --data the
// real extracts (Intel lab + Argo, paired index by index as the thesis does).
#if defined(MRS_HAVE_DECISION)

#include <fmt/format.h>

#include <cmath>

#include <algorithm>
#include <iostream>
#include <memory>

#include "mrs/core/error.hpp"
#include "mrs/decision/report.hpp"
#include "mrs/decision/scenario.hpp"
#include "options.hpp"
#include "scenario_registry.hpp"

namespace {

namespace dc = mrs::decision;

struct SensingOptions {
  double epsilon = 0.5;
  std::uint64_t seed = 1;
  std::size_t periods = 10;
  std::string data;
  bool json = false;
};

const dc::SensingRun& chosen_run(const dc::SensingScenario& s, double epsilon) {
  for (const auto& run : s.runs)
    if (run.epsilon == epsilon) return run;
  throw mrs::InputError("scenario sensing", "--epsilon", "expected one of the thesis' grid: 0.2, 0.5, 0.75, 1");
}

const mrs::cli::ScenarioRegistrar kSensing{
    "sensing", 30, "Sensing mission (thesis ch. 3): reduction, score table, event and periodic decisions vs LEC, "
                   "deadband and PMC-MR",
    [](CLI::App& mission) {
      auto options = std::make_shared<SensingOptions>();
      mission.add_option("--epsilon", options->epsilon, "The ε of the detailed run (one of 0.2, 0.5, 0.75, 1)")
          ->capture_default_str()
          ->check(mrs::cli::real_in(0, 1e9, true));
      mission.add_option("--seed", options->seed, "Seed of the built-in generator")->capture_default_str()->check(mrs::cli::integer_in(0, mrs::cli::kMaxSeed));
      mission.add_option("--periods", options->periods, "Periods of 100 slots to generate")
          ->check(mrs::cli::integer_in(1, 1'000'000))
          ->capture_default_str();
      mission.add_option("--data", options->data,
                         "Use the real extracts in this folder (intel-lab/, argo/) instead of the generator");
      mission.add_flag("--json", options->json, "Machine-readable output");
      return mrs::cli::Handler{[options] {
        if (std::find(dc::kThesisEpsilons.begin(), dc::kThesisEpsilons.end(), options->epsilon) ==
            dc::kThesisEpsilons.end())
          throw mrs::InputError("scenario sensing", "--epsilon", "expected one of the thesis' grid: 0.2, 0.5, 0.75, 1");
        const dc::SensingScenario s = dc::run_sensing_scenario({options->seed, options->periods, options->data});
        const dc::SensingRun& main = chosen_run(s, options->epsilon);
        if (options->json) {
          nlohmann::json out;
          out["scenario"] = "sensing";
          out["data"] = s.data;
          out["detectors"] = s.readings.detectors;
          nlohmann::json morphologies = nlohmann::json::array();
          for (const auto& e : main.config.events) morphologies.push_back(e.morphology);
          out["morphologies"] = morphologies;
          out["period"] = main.config.period;
          out["epsilon"] = main.epsilon;
          out["periods"] = nlohmann::json::array();
          for (const auto& p : main.reports) out["periods"].push_back(dc::period_json(p, main.config));
          out["totals"] = dc::totals_json(dc::totals(main.reports, main.config), main.config);
          out["epsilon_grid"] = nlohmann::json::array();
          for (const auto& run : s.runs) {
            nlohmann::json decisions = nlohmann::json::array();
            for (const auto& p : run.reports) decisions.push_back(run.config.events[p.decision.event].morphology);
            out["epsilon_grid"].push_back({{"epsilon", run.epsilon},
                                           {"totals", dc::totals_json(dc::totals(run.reports, run.config), run.config)},
                                           {"decisions", decisions}});
          }
          std::cout << out.dump(2) << '\n';
          return 0;
        }
        fmt::print("sensing mission (thesis ch. 3) on {}\n", s.data);
        std::string names;
        for (const auto& d : main.config.detectors) names += (names.empty() ? "" : ", ") + d.name;
        fmt::print("detectors {} (§3.6's order); events boat [1,2,1], wheel [1,0,1], snake [0,0,1]; "
                   "Fig. 3.3 score table; period 100 slots\n\n", names);
        fmt::print("epsilon = {}:\n{}\n", main.epsilon, dc::periods_table(main.reports, main.config));
        // Why each period decided as it did: per detector the memberships m_k0..m_k3 and the event's expected score;
        // the detector that attains the minimum of Eq. 3.4 limits the winner's strength.
        fmt::print("why (epsilon = {}): memberships m_k0..m_k3 per detector, the winner's expected score s_k in brackets; "
                   "'limits' marks the detector where G attains its minimum\n", main.epsilon);
        for (const auto& p : main.reports) {
          const auto& winner = main.config.events[p.decision.event];
          std::string line;
          std::size_t limiting = 0;
          double least = 2.0;
          for (std::size_t k = 0; k < p.memberships.size(); ++k) {
            double best = 0.0;
            for (std::size_t j = 0; j < 4; ++j) {
              const double d = static_cast<double>(j) - static_cast<double>(winner.scores[k]);
              best = std::max(best, p.memberships[k][j] * std::exp(-d * d));
            }
            if (best < least) {
              least = best;
              limiting = k;
            }
          }
          for (std::size_t k = 0; k < p.memberships.size(); ++k) {
            const auto& m = p.memberships[k];
            line += fmt::format("  {} {:.2f}/{:.2f}/{:.2f}/{:.2f} [{}]{}", main.config.detectors[k].name, m[0], m[1], m[2],
                                m[3], winner.scores[k], k == limiting ? " limits" : "");
          }
          fmt::print("  period {} → {} (G = {:.4f}):{}; from every raw reading (Algorithm 3 lines 2–6): {}\n", p.index,
                     winner.morphology, p.decision.strengths[p.decision.event], line,
                     main.config.events[p.raw_decision.event].morphology);
        }
        fmt::print("\n");
        fmt::print("{:>8} {:>8} {:>8} {:>9} {:>9} {:>9} {:>9}  decisions per period\n", "epsilon", "readings",
                   "stored", "thesis %", "LEC %", "deadband %", "PMC-MR %");
        for (const auto& run : s.runs) {
          const auto t = dc::totals(run.reports, run.config);
          auto share = [&](std::uint64_t bits) { return 100.0 * static_cast<double>(bits) / static_cast<double>(t.bits.raw); };
          std::string decisions;
          for (const auto& p : run.reports) decisions += (decisions.empty() ? "" : " ") + run.config.events[p.decision.event].morphology;
          fmt::print("{:>8} {:>8} {:>8} {:>9.1f} {:>9.1f} {:>9.1f} {:>9.1f}  {}\n", run.epsilon, t.readings, t.stored,
                     share(t.bits.thesis), share(t.bits.lec), share(t.bits.deadband), share(t.bits.pmc_mr), decisions);
        }
        return 0;
      }};
    }};

}  // namespace

#endif
