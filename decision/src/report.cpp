// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/decision/report.hpp"

#include <fmt/format.h>

#include <utility>

namespace mrs::decision {

void add_period(RunTotals& t, const PeriodReport& p, const DecisionConfig& config) {
  if (t.decisions.size() != config.events.size()) t.decisions.assign(config.events.size(), 0);
  t.readings += p.readings;
  t.stored += p.stored;
  t.bits += p.bits;
  ++t.decisions[p.decision.event];
  if (t.last_decision && p.decision.event != *t.last_decision) ++t.period_only_reconfigurations;
  t.last_decision = p.decision.event;
  t.event_driven_reconfigurations += p.event_driven_reconfigurations + (p.event_driven_corrected ? 1 : 0);
  t.event_driven_corrections += p.event_driven_corrected ? 1 : 0;
}

RunTotals totals(const std::vector<PeriodReport>& reports, const DecisionConfig& config) {
  RunTotals t;
  t.decisions.assign(config.events.size(), 0);
  for (const auto& p : reports) add_period(t, p, config);
  return t;
}

namespace {
nlohmann::json bits_json(const MethodBits& b) {
  return {{"raw", b.raw}, {"thesis", b.thesis}, {"lec", b.lec}, {"deadband", b.deadband}, {"pmc_mr", b.pmc_mr}};
}
}  // namespace

nlohmann::json period_json(const PeriodReport& p, const DecisionConfig& config) {
  nlohmann::json strengths = nlohmann::json::array();
  nlohmann::json votes = nlohmann::json::array();
  for (std::size_t i = 0; i < config.events.size(); ++i) {
    strengths.push_back({config.events[i].morphology, p.decision.strengths[i]});
    votes.push_back({config.events[i].morphology, p.event_votes[i]});
  }
  // Rows element by element: nlohmann's conversion of a whole std::array trips GCC 12's -Wnull-dereference.
  const auto rows = [](const auto& table) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& row : table) {
      nlohmann::json values = nlohmann::json::array();
      for (const auto x : row) values.push_back(x);
      out.push_back(std::move(values));
    }
    return out;
  };
  const nlohmann::json memberships = rows(p.memberships);
  const nlohmann::json scores = rows(p.signed_scores);
  nlohmann::json raw_strengths = nlohmann::json::array();
  for (std::size_t i = 0; i < config.events.size(); ++i)
    raw_strengths.push_back({config.events[i].morphology, p.raw_decision.strengths[i]});
  return {{"index", p.index},
          {"first_slot", p.first_slot},
          {"readings", p.readings},
          {"stored", p.stored},
          {"bits", bits_json(p.bits)},
          {"decision", config.events[p.decision.event].morphology},
          {"strengths", strengths},
          {"event_votes", votes},
          {"memberships", memberships},
          {"signed_scores", scores},
          // Algorithm 3 lines 2–6 as the thesis writes them: memberships from every raw reading.
          {"raw_readings",
           {{"decision", config.events[p.raw_decision.event].morphology},
            {"strengths", raw_strengths},
            {"memberships", rows(p.raw_memberships)}}},
          // Event-driven mode (§3.5.2–3.5.3): Algorithm 2 reconfigures per slot, Algorithm 3 corrects at the end.
          {"event_driven",
           {{"reconfigurations", p.event_driven_reconfigurations},
            {"before_correction", config.events[p.event_driven_before_correction].morphology},
            {"corrected", p.event_driven_corrected}}}};
}

nlohmann::json run_json(const std::string& source, const std::vector<std::string>& detectors,
                        const std::vector<PeriodReport>& reports, const DecisionConfig& config) {
  nlohmann::json out;
  out["source"] = source;
  out["detectors"] = detectors;
  nlohmann::json eps = nlohmann::json::array();
  for (const auto& d : config.detectors) eps.push_back(d.epsilon);
  out["epsilon"] = eps;
  out["period"] = config.period;
  out["periods"] = nlohmann::json::array();
  for (const auto& p : reports) out["periods"].push_back(period_json(p, config));
  out["totals"] = totals_json(totals(reports, config), config);
  return out;
}

nlohmann::json totals_json(const RunTotals& t, const DecisionConfig& config) {
  nlohmann::json decisions = nlohmann::json::array();
  for (std::size_t i = 0; i < config.events.size(); ++i)
    decisions.push_back({config.events[i].morphology, t.decisions[i]});
  return {{"readings", t.readings},
          {"stored", t.stored},
          {"bits", bits_json(t.bits)},
          {"decisions", decisions},
          {"reconfigurations",
           {{"period_only", t.period_only_reconfigurations},
            {"event_driven", t.event_driven_reconfigurations},
            {"event_driven_corrections", t.event_driven_corrections}}}};
}

std::string periods_table_header() {
  return fmt::format("{:>6} {:>6} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9}  {:<10} {:<10} {:>8}  {}\n", "period", "slots",
                     "stored", "raw", "thesis", "lec", "deadband", "pmc_mr", "decision", "from raw", "ev.recfg",
                     "strengths G");
}

std::string periods_table_row(const PeriodReport& p, const DecisionConfig& config) {
  std::string strengths;
  for (std::size_t i = 0; i < config.events.size(); ++i)
    strengths += fmt::format("{}{} {:.4f}", i ? ", " : "", config.events[i].morphology, p.decision.strengths[i]);
  const std::string event_driven =
      fmt::format("{}{}", p.event_driven_reconfigurations, p.event_driven_corrected ? "+c" : "");
  return fmt::format("{:>6} {:>6} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9}  {:<10} {:<10} {:>8}  {}\n", p.index, p.readings,
                     p.stored, p.bits.raw, p.bits.thesis, p.bits.lec, p.bits.deadband, p.bits.pmc_mr,
                     config.events[p.decision.event].morphology, config.events[p.raw_decision.event].morphology,
                     event_driven, strengths);
}

std::string periods_table_footer(const RunTotals& t, const DecisionConfig& config) {
  std::string out;
  std::string decisions;
  for (std::size_t i = 0; i < config.events.size(); ++i)
    decisions +=
        fmt::format("{}{} {}", i ? ", " : "", config.events[i].morphology, i < t.decisions.size() ? t.decisions[i] : 0);
  out += fmt::format("{:>6} {:>6} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9}  periods won: {}\n", "total", t.readings,
                     t.stored, t.bits.raw, t.bits.thesis, t.bits.lec, t.bits.deadband, t.bits.pmc_mr, decisions);
  out += fmt::format(
      "reconfigurations: period-only mode {}, event-driven mode {} ({} of them Algorithm 3's "
      "corrections at a period's end)\n",
      t.period_only_reconfigurations, t.event_driven_reconfigurations, t.event_driven_corrections);
  out +=
      "decision: Algorithm 3 on the stored vectors, weighted; from raw: Algorithm 3 on every raw reading (lines "
      "2-6); ev.recfg: event-driven mode, Algorithm 2's reconfigurations in the period (+c: Algorithm 3 corrected "
      "the morphology at its end)\n";
  auto share = [&](std::uint64_t bits) {
    return t.bits.raw ? 100.0 * static_cast<double>(bits) / static_cast<double>(t.bits.raw) : 0.0;
  };
  out += fmt::format("bits kept (% of raw): thesis {:.1f} %, LEC {:.1f} %, deadband {:.1f} %, PMC-MR {:.1f} %\n",
                     share(t.bits.thesis), share(t.bits.lec), share(t.bits.deadband), share(t.bits.pmc_mr));
  return out;
}

std::string periods_table(const std::vector<PeriodReport>& reports, const DecisionConfig& config) {
  std::string out = periods_table_header();
  for (const auto& p : reports) out += periods_table_row(p, config);
  return out + periods_table_footer(totals(reports, config), config);
}

}  // namespace mrs::decision
