#include "mrs/decision/report.hpp"

#include <fmt/format.h>

#include <utility>

namespace mrs::decision {

RunTotals totals(const std::vector<PeriodReport>& reports, const DecisionConfig& config) {
  RunTotals t;
  t.decisions.assign(config.events.size(), 0);
  for (const auto& p : reports) {
    t.readings += p.readings;
    t.stored += p.stored;
    t.bits += p.bits;
    ++t.decisions[p.decision.event];
  }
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
  return {{"index", p.index},
          {"first_slot", p.first_slot},
          {"readings", p.readings},
          {"stored", p.stored},
          {"bits", bits_json(p.bits)},
          {"decision", config.events[p.decision.event].morphology},
          {"strengths", strengths},
          {"event_votes", votes},
          {"memberships", memberships},
          {"signed_scores", scores}};
}

nlohmann::json totals_json(const RunTotals& t, const DecisionConfig& config) {
  nlohmann::json decisions = nlohmann::json::array();
  for (std::size_t i = 0; i < config.events.size(); ++i)
    decisions.push_back({config.events[i].morphology, t.decisions[i]});
  return {{"readings", t.readings}, {"stored", t.stored}, {"bits", bits_json(t.bits)}, {"decisions", decisions}};
}

std::string periods_table(const std::vector<PeriodReport>& reports, const DecisionConfig& config) {
  std::string out = fmt::format("{:>6} {:>6} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9}  {:<10} {}\n", "period", "slots",
                                "stored", "raw", "thesis", "lec", "deadband", "pmc_mr", "decision", "strengths G");
  for (const auto& p : reports) {
    std::string strengths;
    for (std::size_t i = 0; i < config.events.size(); ++i)
      strengths += fmt::format("{}{} {:.4f}", i ? ", " : "", config.events[i].morphology, p.decision.strengths[i]);
    out += fmt::format("{:>6} {:>6} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9}  {:<10} {}\n", p.index, p.readings,
                       p.stored, p.bits.raw, p.bits.thesis, p.bits.lec, p.bits.deadband, p.bits.pmc_mr,
                       config.events[p.decision.event].morphology, strengths);
  }
  const RunTotals t = totals(reports, config);
  std::string decisions;
  for (std::size_t i = 0; i < config.events.size(); ++i)
    decisions += fmt::format("{}{} {}", i ? ", " : "", config.events[i].morphology, t.decisions[i]);
  out += fmt::format("{:>6} {:>6} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9}  periods won: {}\n", "total", t.readings,
                     t.stored, t.bits.raw, t.bits.thesis, t.bits.lec, t.bits.deadband, t.bits.pmc_mr, decisions);
  auto share = [&](std::uint64_t bits) { return t.bits.raw ? 100.0 * static_cast<double>(bits) / static_cast<double>(t.bits.raw) : 0.0; };
  out += fmt::format("bits kept (% of raw): thesis {:.1f} %, LEC {:.1f} %, deadband {:.1f} %, PMC-MR {:.1f} %\n",
                     share(t.bits.thesis), share(t.bits.lec), share(t.bits.deadband), share(t.bits.pmc_mr));
  return out;
}

}  // namespace mrs::decision
