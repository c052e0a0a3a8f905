// SPDX-License-Identifier: BSD-3-Clause
// The "sensing" section of `mrs demo` (order 10): the thesis' sensing mission (chapter 3) on the built-in
// generator, at every ε of the grid, with figures like the thesis' Fig. 3.4–3.8 (SVG) and a report part.
#if defined(MRS_HAVE_DECISION)

#include <fmt/format.h>

#include <filesystem>
#include <string>
#include <utility>

#include "mrs/core/atomic_file.hpp"
#include "mrs/decision/report.hpp"
#include "mrs/decision/scenario.hpp"
#include "mrs/render/chart.hpp"
#include "registry.hpp"

namespace {

namespace dc = mrs::decision;
namespace rd = mrs::render;

double percent(std::uint64_t part, std::uint64_t whole) {
  return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
}

std::string eps_label(double e) { return fmt::format("ε = {}", e); }

void write_figure(mrs::cli::DemoContext& ctx, const std::string& file, const std::string& svg,
                  const std::string& caption) {
  mrs::write_file_atomically((ctx.output_dir / file).string(), svg);
  ctx.report_markdown += fmt::format("![{}]({})\n\n*{}*\n\n", caption, file, caption);
  fmt::print("   wrote {}\n", (ctx.shown_dir / file).string());
}

// A line chart over the periods (x: period 1, 2, ...).
rd::LineChart period_chart(std::string title, std::string y_label) {
  rd::LineChart chart;
  chart.title = std::move(title);
  chart.x_label = "period";
  chart.y_label = std::move(y_label);
  return chart;
}

// One line of a period chart: value(report) at each period of `reports`.
template <class Reports, class Value>
rd::LineSeries period_series(std::string label, const Reports& reports, const Value& value) {
  rd::LineSeries line{std::move(label), {}};
  for (const auto& p : reports) line.points.emplace_back(static_cast<double>(p.index + 1), value(p));
  return line;
}

// Every run's share of the raw bits that each method keeps, in %.
struct StorageShares {
  std::vector<double> thesis, lec, deadband, pmc;
};

// Fig. 3.4: share of the raw bits that each method keeps, per ε.
rd::BarChart storage_chart(const dc::SensingScenario& s, StorageShares& shares) {
  rd::BarChart fig34;
  fig34.title = "Bits kept, % of raw (Fig. 3.4)";
  fig34.x_label = "threshold ε (all detectors)";
  fig34.y_label = "% of raw bits";
  fig34.value_labels = false;  // the four bars of a group are too narrow for labels
  auto& [thesis, lec, deadband, pmc] = shares;
  for (const auto& run : s.runs) {
    const auto t = dc::totals(run.reports, run.config);
    fig34.categories.push_back(eps_label(run.epsilon));
    thesis.push_back(percent(t.bits.thesis, t.bits.raw));
    lec.push_back(percent(t.bits.lec, t.bits.raw));
    deadband.push_back(percent(t.bits.deadband, t.bits.raw));
    pmc.push_back(percent(t.bits.pmc_mr, t.bits.raw));
  }
  fig34.series = {{"thesis (Algorithm 1)", thesis}, {"LEC (lossless)", lec}, {"deadband", deadband}, {"PMC-MR", pmc}};
  return fig34;
}

// Fig. 3.5: bits kept per period, thesis at every ε against LEC (which does not depend on ε).
rd::LineChart storage_per_period_chart(const dc::SensingScenario& s) {
  rd::LineChart fig35 = period_chart("Bits kept per period (Fig. 3.5)", "% of raw bits");
  const auto thesis = [](const auto& p) { return percent(p.bits.thesis, p.bits.raw); };
  for (const auto& run : s.runs)
    fig35.series.push_back(period_series("thesis, " + eps_label(run.epsilon), run.reports, thesis));
  fig35.series.push_back(
      period_series("LEC", s.runs.front().reports, [](const auto& p) { return percent(p.bits.lec, p.bits.raw); }));
  return fig35;
}

// Fig. 3.6: the morphology chosen each period (Algorithm 3), per ε.
rd::LineChart morphology_chart(const dc::SensingScenario& s) {
  rd::LineChart fig36 = period_chart("Morphology per period (Fig. 3.6)", "0 = boat, 1 = wheel, 2 = snake");
  const auto event = [](const auto& p) { return static_cast<double>(p.decision.event); };
  for (const auto& run : s.runs) fig36.series.push_back(period_series(eps_label(run.epsilon), run.reports, event));
  return fig36;
}

// Fig. 3.7 at ε = 0.5: every strength G per period.
rd::LineChart strength_chart(const dc::SensingRun& main, const std::vector<dc::Event>& events) {
  rd::LineChart fig37 = period_chart("Strength G per period (Fig. 3.7), ε = 0.5", "strength G");
  for (std::size_t i = 0; i < events.size(); ++i) {
    fig37.series.push_back(
        period_series(events[i].morphology, main.reports, [i](const auto& p) { return p.decision.strengths[i]; }));
  }
  return fig37;
}

// Fig. 3.8 at ε = 0.5: the criticality (score magnitudes) per period.
rd::BarChart criticality_chart(const dc::SensingRun& main) {
  rd::BarChart fig38;
  fig38.title = "Criticality per period (Fig. 3.8), ε = 0.5";
  fig38.x_label = "period";
  fig38.y_label = "% of readings (all detectors)";
  std::array<std::vector<double>, 4> by_score;
  for (const auto& p : main.reports) {
    fig38.categories.push_back(std::to_string(p.index + 1));
    std::array<std::uint64_t, 4> n{};
    for (const auto& s7 : p.signed_scores)
      for (int v = -3; v <= 3; ++v) n[static_cast<std::size_t>(v < 0 ? -v : v)] += s7[static_cast<std::size_t>(v + 3)];
    const std::uint64_t all = n[0] + n[1] + n[2] + n[3];
    for (std::size_t j = 0; j < 4; ++j) by_score[j].push_back(percent(n[j], all));
  }
  fig38.series = {
      {"score 0 (normal)", by_score[0]}, {"score 1", by_score[1]}, {"score 2", by_score[2]}, {"score 3", by_score[3]}};
  return fig38;
}

void run_sensing_demo(mrs::cli::DemoContext& ctx) {
  const dc::SensingScenario s = dc::run_sensing_scenario({1, 10, ""});
  fmt::print("   sensing mission on {}\n", s.data);
  const auto& events = s.runs.front().config.events;
  StorageShares shares;
  const rd::BarChart fig34 = storage_chart(s, shares);
  const auto& [thesis, lec, deadband, pmc] = shares;
  const rd::LineChart fig35 = storage_per_period_chart(s);
  const rd::LineChart fig36 = morphology_chart(s);
  const dc::SensingRun& main = s.runs[1];
  const rd::LineChart fig37 = strength_chart(main, events);
  const rd::BarChart fig38 = criticality_chart(main);

  ctx.report_markdown +=
      "## Sensing: storage reduction and morphology decisions (thesis chapter 3)\n\n"
      "Data: " +
      s.data +
      ". Detectors temperature, salinity, humidity (§3.6); events boat [1,2,1], wheel [1,0,1], snake [0,0,1] "
      "(the thesis' printed matrix); the Fig. 3.3 score table; periods of 100 slots; one ε for all detectors. "
      "Bits: raw = 32 per reading; thesis = 32 per stored value plus a 7-bit weight per stored vector; LEC = "
      "Marcelloni & Vecchio's prefix + index code of each residual at 0.01 °C / 0.01 %RH / 0.001 PSU (lossless); "
      "deadband and PMC-MR = 32 bits plus a 7-bit slot index per kept value or segment (both within ε). "
      "S-LEC, the thesis' comparison, has no public encoder and is not reproduced.\n\n"
      "| ε | stored vectors | thesis % | LEC % | deadband % | PMC-MR % | decisions per period |\n"
      "|---|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < s.runs.size(); ++r) {
    const auto& run = s.runs[r];
    const auto t = dc::totals(run.reports, run.config);
    std::string decisions;
    for (const auto& p : run.reports) decisions += (decisions.empty() ? "" : " ") + events[p.decision.event].morphology;
    ctx.report_markdown += fmt::format("| {} | {} / {} | {:.1f} | {:.1f} | {:.1f} | {:.1f} | {} |\n", run.epsilon,
                                       t.stored, t.readings, thesis[r], lec[r], deadband[r], pmc[r], decisions);
    fmt::print("   ε = {}: {} of {} vectors stored, {:.1f} % of raw bits (LEC {:.1f} %), decisions {}\n", run.epsilon,
               t.stored, t.readings, thesis[r], lec[r], decisions);
  }
  std::string below_lec;
  for (std::size_t r = 0; r < s.runs.size(); ++r)
    if (thesis[r] < lec[r]) below_lec += (below_lec.empty() ? "" : ", ") + fmt::format("{}", s.runs[r].epsilon);
  ctx.report_markdown +=
      "\nThe thesis reports that its reduction keeps less than S-LEC except at ε = 0.2, and wheel for the first three "
      "periods, then boat, then wheel again (Fig. 3.6). Here, against lossless LEC, the thesis' method keeps fewer "
      "bits " +
      (below_lec.empty() ? std::string("at no ε of the grid") : "at ε = " + below_lec) +
      " (it stores whole 32-bit vectors, while LEC codes small integer residuals). On the real extracts (`mrs scenario "
      "sensing --data DIR`) "
      "salinity (35.4–36.6 PSU) lies above Fig. 3.3's top edge, so every salinity reading scores 3; in §3.6's "
      "detector order boat expects salinity 2 and wheel and snake 0, so boat wins every period; the generator "
      "therefore centres salinity on Fig. 3.3's bands while keeping the extracts' variability.\n\n";
  write_figure(ctx, "sensing_fig3_4_storage.svg", rd::bar_chart_svg(fig34),
               "Fig. 3.4: bits kept by each method, per ε");
  write_figure(ctx, "sensing_fig3_5_storage_per_period.svg", rd::line_chart_svg(fig35),
               "Fig. 3.5: bits kept per period, thesis at each ε against LEC");
  write_figure(ctx, "sensing_fig3_6_morphology.svg", rd::line_chart_svg(fig36),
               "Fig. 3.6: morphology chosen per period (Algorithm 3)");
  write_figure(ctx, "sensing_fig3_7_strength.svg", rd::line_chart_svg(fig37),
               "Fig. 3.7: strength G of every event per period, ε = 0.5");
  write_figure(ctx, "sensing_fig3_8_criticality.svg", rd::bar_chart_svg(fig38),
               "Fig. 3.8: share of readings by score per period, ε = 0.5");
  ctx.report_markdown +=
      "Period by period at ε = 0.5:\n\n```\n" + dc::periods_table(main.reports, main.config) + "```\n\n";
}

const mrs::cli::DemoRegistrar kSensingDemo{"sensing", 10, [](mrs::cli::DemoContext& ctx) { run_sensing_demo(ctx); }};

}  // namespace

#endif
