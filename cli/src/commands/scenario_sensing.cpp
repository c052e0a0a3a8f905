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
#include <optional>
#include <string>
#include <vector>

#include "mrs/core/error.hpp"
#include "mrs/decision/pipeline.hpp"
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

// The stream a run reads: the built-in generator one period at a time, or the real extracts (883 slots, held).
// Each call runs the pipeline at one ε from the start and hands every period's report to `on_period` as it is
// made, so that a run of 10^6 periods holds one period (6 GB before, everything held).
class SensingSource {
 public:
  explicit SensingSource(const SensingOptions& o) : seed_(o.seed), periods_(o.periods) {
    if (!o.data.empty()) {
      extracts_ = dc::load_shared_extracts(o.data);
      data_ = fmt::format("real extracts in {} (Intel lab motes paired index by index with Argo profiles), {} slots",
                          o.data, extracts_->slots());
    } else {
      data_ = fmt::format("built-in generator, seed {}, {} slots", o.seed, o.periods * 100);
    }
  }
  [[nodiscard]] const std::string& data() const { return data_; }

  template <typename OnPeriod>
  void run(double epsilon, OnPeriod&& on_period) const {
    dc::SensingPipeline pipeline(dc::thesis_config(epsilon));
    if (extracts_) {
      for (const auto& report : dc::run_pipeline(*extracts_, pipeline.config())) on_period(report);
      return;
    }
    dc::SensingGenerator generator(seed_);
    std::vector<double> rows;
    constexpr std::size_t kPeriodsPerChunk = 100;  // 10^4 slots, 240 kB of readings at a time
    for (std::size_t done = 0; done < periods_; done += kPeriodsPerChunk) {
      rows.clear();
      generator.next(std::min(kPeriodsPerChunk, periods_ - done) * 100, rows);
      for (const auto& report : pipeline.push_rows(rows)) on_period(report);
    }
    if (auto last = pipeline.finish()) on_period(*last);
  }

 private:
  std::uint64_t seed_;
  std::size_t periods_;
  std::optional<dc::Readings> extracts_;
  std::string data_;
};

// `text` (a value dumped by nlohmann with indent 2) indented by `spaces` more after its first line, to sit inside
// the document that is printed piece by piece exactly as nlohmann would print it whole.
std::string nested(const nlohmann::json& value, std::size_t spaces) {
  const std::string text = value.dump(2);
  std::string out;
  for (const char c : text) {
    out += c;
    if (c == '\n') out.append(spaces, ' ');
  }
  return out;
}

// The JSON document, keys in nlohmann's (sorted) order, periods and decisions streamed.
void print_json(const SensingSource& source, double epsilon) {
  const dc::DecisionConfig config = dc::thesis_config(epsilon);
  nlohmann::json morphologies = nlohmann::json::array();
  for (const auto& e : config.events) morphologies.push_back(e.morphology);
  const nlohmann::json detectors = {"temperature", "salinity", "humidity"};
  std::string out = "{\n  \"data\": " + nlohmann::json(source.data()).dump() +
                    ",\n  \"detectors\": " + nested(detectors, 2) +
                    ",\n  \"epsilon\": " + nlohmann::json(epsilon).dump() + ",\n  \"epsilon_grid\": [";
  fmt::print("{}", out);
  dc::RunTotals main_totals;
  for (std::size_t g = 0; g < dc::kThesisEpsilons.size(); ++g) {
    const double e = dc::kThesisEpsilons[g];
    const dc::DecisionConfig c = dc::thesis_config(e);
    fmt::print("{}\n    {{\n      \"decisions\": [", g == 0 ? "" : ",");
    dc::RunTotals t;
    bool first = true;
    source.run(e, [&](const dc::PeriodReport& p) {
      fmt::print("{}\n        {}", first ? "" : ",", nlohmann::json(c.events[p.decision.event].morphology).dump());
      first = false;
      dc::add_period(t, p, c);
    });
    fmt::print("{}],\n      \"epsilon\": {},\n      \"totals\": {}\n    }}", first ? "" : "\n      ",
               nlohmann::json(e).dump(), nested(dc::totals_json(t, c), 6));
    if (e == epsilon) main_totals = t;
  }
  fmt::print("\n  ],\n  \"morphologies\": {},\n  \"period\": {},\n  \"periods\": [", nested(morphologies, 2),
             config.period);
  bool first = true;
  source.run(epsilon, [&](const dc::PeriodReport& p) {
    fmt::print("{}\n    {}", first ? "" : ",", nested(dc::period_json(p, config), 4));
    first = false;
  });
  fmt::print("{}],\n  \"scenario\": \"sensing\",\n  \"totals\": {}\n}}\n", first ? "" : "\n  ",
             nested(dc::totals_json(main_totals, config), 2));
}

const mrs::cli::ScenarioRegistrar kSensing{
    "sensing", 30,
    "Sensing mission (thesis ch. 3): reduction, score table, event and periodic decisions vs LEC, "
    "deadband and PMC-MR",
    [](CLI::App& mission) {
      auto options = std::make_shared<SensingOptions>();
      mission.add_option("--epsilon", options->epsilon, "The ε of the detailed run (one of 0.2, 0.5, 0.75, 1)")
          ->capture_default_str()
          ->check(mrs::cli::real_in(0, 1e9, true));
      mission.add_option("--seed", options->seed, "Seed of the built-in generator")
          ->capture_default_str()
          ->check(mrs::cli::integer_in(0, mrs::cli::kMaxSeed));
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
        const SensingSource source(*options);
        if (options->json) {
          print_json(source, options->epsilon);
          return 0;
        }
        const dc::DecisionConfig config = dc::thesis_config(options->epsilon);
        fmt::print("sensing mission (thesis ch. 3) on {}\n", source.data());
        std::string names;
        for (const auto& d : config.detectors) names += (names.empty() ? "" : ", ") + d.name;
        fmt::print(
            "detectors {} (§3.6's order); events boat [1,2,1], wheel [1,0,1], snake [0,0,1]; "
            "Fig. 3.3 score table; period 100 slots\n\n",
            names);
        // Three passes over the same seeded stream, each holding one period: the table, the reasons, the grid.
        fmt::print("epsilon = {}:\n{}", options->epsilon, dc::periods_table_header());
        dc::RunTotals main_totals;
        source.run(options->epsilon, [&](const dc::PeriodReport& p) {
          fmt::print("{}", dc::periods_table_row(p, config));
          dc::add_period(main_totals, p, config);
        });
        fmt::print("{}\n", dc::periods_table_footer(main_totals, config));
        // Why each period decided as it did: per detector the memberships m_k0..m_k3 and the event's expected score;
        // the detector that attains the minimum of Eq. 3.4 limits the winner's strength.
        fmt::print(
            "why (epsilon = {}): memberships m_k0..m_k3 per detector, the winner's expected score s_k in brackets; "
            "'limits' marks the detector where G attains its minimum\n",
            options->epsilon);
        source.run(options->epsilon, [&](const dc::PeriodReport& p) {
          const auto& winner = config.events[p.decision.event];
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
            line += fmt::format("  {} {:.2f}/{:.2f}/{:.2f}/{:.2f} [{}]{}", config.detectors[k].name, m[0], m[1], m[2],
                                m[3], winner.scores[k], k == limiting ? " limits" : "");
          }
          fmt::print("  period {} → {} (G = {:.4f}):{}; from every raw reading (Algorithm 3 lines 2–6): {}\n", p.index,
                     winner.morphology, p.decision.strengths[p.decision.event], line,
                     config.events[p.raw_decision.event].morphology);
        });
        fmt::print("\n");
        fmt::print("{:>8} {:>8} {:>8} {:>9} {:>9} {:>9} {:>9}  decisions per period\n", "epsilon", "readings", "stored",
                   "thesis %", "LEC %", "deadband %", "PMC-MR %");
        for (const double epsilon : dc::kThesisEpsilons) {
          const dc::DecisionConfig c = dc::thesis_config(epsilon);
          dc::RunTotals t;
          std::string decisions;  // one word a period: 6 MB at 10^6 periods
          source.run(epsilon, [&](const dc::PeriodReport& p) {
            decisions += (decisions.empty() ? "" : " ") + c.events[p.decision.event].morphology;
            dc::add_period(t, p, c);
          });
          auto share = [&](std::uint64_t bits) {
            return 100.0 * static_cast<double>(bits) / static_cast<double>(t.bits.raw);
          };
          fmt::print("{:>8} {:>8} {:>8} {:>9.1f} {:>9.1f} {:>9.1f} {:>9.1f}  {}\n", epsilon, t.readings, t.stored,
                     share(t.bits.thesis), share(t.bits.lec), share(t.bits.deadband), share(t.bits.pmc_mr), decisions);
        }
        return 0;
      }};
    }};

}  // namespace

#endif
