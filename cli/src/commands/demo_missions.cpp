// SPDX-License-Identifier: BSD-3-Clause
// Demo section "missions" (order 60, docs/design/controller.md): the thesis' whole loop run by the system controller on
// its three missions (sensing; Roombots at μ = 30, 50, 100, or 30 with --quick; M-TRAN), a progress line per period,
// SVG figures (residual energy over periods, packets and actions per transition, decisions per period) and the table
// "thesis reported vs ours". Every number comes from mrs::controller, mrs::clustering or mrs::embedding; this file only
// sequences the runs, draws and writes.
#if defined(MRS_HAVE_CONTROLLER)

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "mrs/clustering/scenario.hpp"
#include "mrs/controller/fset_comparison.hpp"
#include "mrs/controller/mission.hpp"
#include "mrs/core/atomic_file.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/render/chart.hpp"
#include "registry.hpp"

namespace {

namespace ctl = mrs::controller;
namespace cl = mrs::clustering;

// When the Table 4.1 budget runs out, the mission is run again with this much energy per module so that every
// transition can be measured; the report says which budget each number comes from.
constexpr double kAmpleEnergy = 1000.0;

struct MissionRun {
  std::string key;    // file-name part, e.g. "roombots-30"
  std::string title;  // e.g. "roombots, μ = 30"
  ctl::BuiltinMission builtin;
  ctl::MissionResult thesis_budget;         // with Table 4.1's E/μ
  std::optional<ctl::MissionResult> ample;  // rerun with kAmpleEnergy if the thesis budget ran out
  [[nodiscard]] const ctl::MissionResult& shown() const { return ample ? *ample : thesis_budget; }
};

ctl::MissionResult run_with_progress(ctl::BuiltinMission b, const std::string& tag) {
  b.params.on_period = [tag](const ctl::PeriodRecord& p) { fmt::print("   {} {}\n", tag, ctl::format_period(p)); };
  ctl::MissionResult r = ctl::run_mission(b.mission, b.params);
  fmt::print("   {} {}: {} ({} certificates checked, {})\n", tag, ctl::to_string(r.status), r.note,
             r.certificates_checked, r.verified ? "all accepted" : "SOME REJECTED");
  std::fflush(stdout);
  return r;
}

MissionRun run_one(const std::string& name, std::size_t modules) {
  MissionRun run;
  run.key = name + "-" + std::to_string(modules);
  run.title = fmt::format("{}, μ = {}", name, modules);
  run.builtin = ctl::builtin_mission(name, modules);
  fmt::print("   mission {} ({} modules): {}\n", name, modules, run.builtin.mission.description);
  run.thesis_budget = run_with_progress(run.builtin, fmt::format("[E/μ = {:.0f}]", run.builtin.params.module_energy));
  if (run.thesis_budget.status == ctl::MissionStatus::energy_exhausted) {
    ctl::BuiltinMission ample = run.builtin;
    ample.params.module_energy = kAmpleEnergy;
    run.ample = run_with_progress(ample, fmt::format("[E/μ = {:.0f}]", kAmpleEnergy));
  }
  return run;
}

std::vector<const ctl::TransitionRecord*> executed(const ctl::MissionResult& r) {
  std::vector<const ctl::TransitionRecord*> out;
  for (const auto& p : r.periods) {
    if (p.transition && p.transition->executed) out.push_back(&*p.transition);
  }
  return out;
}

std::string pct(double x) { return fmt::format("{:.0f} %", 100.0 * x); }

void write_figure(mrs::cli::DemoContext& ctx, const std::string& file, const std::string& svg) {
  mrs::write_file_atomically((ctx.output_dir / file).string(), svg);
  fmt::print("   wrote {}\n", (ctx.shown_dir / file).string());
}

std::string period_table(const MissionRun& run) {
  const ctl::MissionResult& r = run.shown();
  std::string md =
      "| period | readings | stored | decision | morphology | transition | embedding | moves (lower bound) | cliques "
      "| packets | actions | energy | residual total / min |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& p : r.periods) {
    std::string decision = p.decision ? fmt::format("E{}", *p.decision + 1) : "script";
    std::string t = "–", e = "–", moves = "–", cliques = "–", packets = "–", actions = "–", energy = "–";
    if (p.transition) {
      const auto& tr = *p.transition;
      t = tr.from + " → " + tr.to + (tr.executed ? "" : " (not executed)");
      e = tr.embedding_asked ? mrs::embedding::to_string(tr.embedding_answer) : "not asked";
      moves = fmt::format("{} ({})", tr.moves, tr.lower_bound);
      cliques = std::to_string(tr.cliques);
      packets = std::to_string(tr.packets);
      actions = std::to_string(tr.actions);
      energy = fmt::format("{:.1f}", tr.energy_consumed);
    }
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.1f} / {:.2f} |\n", p.index,
                      p.readings == 0 ? "–" : std::to_string(p.readings),
                      p.readings == 0 ? "–" : std::to_string(p.stored), decision, p.morphology, t, e, moves, cliques,
                      packets, actions, energy, p.residual_total, p.residual_min);
  }
  return md;
}

// FSET against the thesis' SET: the experiment is controller::compare_fset_with_set; the demo runs it smaller
// with --quick.
ctl::FsetComparison measure_fset(bool quick) {
  ctl::FsetComparisonParams params;
  if (quick) {
    params.pairs = 2;
    params.super_modules = 300;
    params.sub_modules = 60;
    params.time_limit_seconds = 1.0;
  }
  return ctl::compare_fset_with_set(params);
}

std::string less_by(double ours_new, double ours_old) {
  if (ours_old <= 0) return "–";
  const double d = 1.0 - ours_new / ours_old;
  return d >= 0 ? fmt::format("{:.0f} % less", 100 * d) : fmt::format("{:.0f} % more", -100 * d);
}

// Figure 1: residual energy over periods, as a share of the initial total (comparable across μ).
void draw_residual_energy(mrs::cli::DemoContext& ctx, const std::vector<MissionRun>& runs) {
  mrs::render::LineChart energy;
  energy.title = "Residual energy over the periods of each mission";
  energy.x_label = "period";
  energy.y_label = "residual energy, % of the initial total";
  const auto add_series = [&energy](const ctl::MissionResult& r, const std::string& name) {
    const double initial = std::accumulate(r.initial_energy.begin(), r.initial_energy.end(), 0.0);
    mrs::render::LineSeries s{name, {}};
    for (const auto& p : r.periods)
      s.points.emplace_back(static_cast<double>(p.index), 100.0 * p.residual_total / initial);
    energy.series.push_back(std::move(s));
  };
  for (const MissionRun& run : runs) {
    std::string name = fmt::format("{}, E/μ = {:.0f}", run.title, run.builtin.params.module_energy);
    if (run.thesis_budget.stopped_period) name += fmt::format(" (stops at {})", *run.thesis_budget.stopped_period);
    add_series(run.thesis_budget, name);
    if (run.ample) add_series(*run.ample, fmt::format("{}, E/μ = {:.0f}", run.title, kAmpleEnergy));
  }
  energy.width = 900;
  write_figure(ctx, "missions_residual_energy.svg", mrs::render::line_chart_svg(energy));
}

// Figure 2 (one per run): packets and actions per transition.
void draw_transitions(mrs::cli::DemoContext& ctx, const std::vector<MissionRun>& runs) {
  for (const MissionRun& run : runs) {
    const auto ts = executed(run.shown());
    if (ts.empty()) continue;
    mrs::render::BarChart bars;
    bars.title = "Packets and actions per transition: " + run.title;
    bars.x_label = "transition";
    bars.y_label = "count";
    bars.value_labels = true;
    bars.series = {{"packets sent", {}}, {"actions", {}}};
    for (std::size_t k = 0; k < ts.size(); ++k) {
      bars.categories.push_back(fmt::format("{} {}→{}", k + 1, ts[k]->from, ts[k]->to));
      bars.series[0].values.push_back(static_cast<double>(ts[k]->packets));
      bars.series[1].values.push_back(static_cast<double>(ts[k]->actions));
    }
    bars.width = 160 + 110 * static_cast<int>(ts.size());
    write_figure(ctx, "missions_transitions_" + run.key + ".svg", mrs::render::bar_chart_svg(bars));
  }
}

// Figure 3: the sensing mission's decisions per period (Fig. 3.7: every event's strength G).
void draw_sensing_decisions(mrs::cli::DemoContext& ctx, const MissionRun& sensing) {
  mrs::render::BarChart g;
  g.title = "Periodic decision per period: strength G of each event (sensing mission)";
  g.x_label = "period (decided morphology)";
  g.y_label = "G(E_i)";
  const auto& events = sensing.builtin.mission.sensing->config.events;
  for (std::size_t i = 0; i < events.size(); ++i)
    g.series.push_back({fmt::format("E{} {}", i + 1, events[i].morphology), {}});
  for (const auto& p : sensing.shown().periods) {
    g.categories.push_back(fmt::format("{} ({})", p.index, events[p.decision.value_or(0)].morphology));
    for (std::size_t i = 0; i < events.size(); ++i) g.series[i].values.push_back(p.strengths.at(i));
  }
  g.width = 900;
  write_figure(ctx, "missions_sensing_decisions.svg", mrs::render::bar_chart_svg(g));
}

// The report's first part: what the loop does, one row per mission, the figures and every run's periods.
void report_missions(std::string& md, const std::vector<MissionRun>& runs) {
  md +=
      "## Missions: the whole loop (system controller)\n\n"
      "Each period: readings → storage reduction (Algorithm 1) → event decisions per slot (Algorithm 2) and the "
      "periodic decision (Algorithm 3) → on a morphology change: the embedding question (the new morphology's "
      "design into the current configuration, witness checked by `proofs`), the goal assignment and a plan "
      "checked step by step by the proofs plan checker → RUN's clusters and trees, checked by the cluster checker "
      "→ packets and actions simulated and charged per module (0.2 per packet sent, 0.8 per action) → next "
      "period. Roombots and M-TRAN have no sensing in the thesis, so a script drives their transitions. A "
      "module that cannot afford a transition stops the mission before anything is charged. Each mission is first "
      "run with Table 4.1's budget E/μ; when that runs out it is run again with E/μ = 1000 so every transition "
      "can be measured, and the tables below show that second run.\n\n";
  md +=
      "| mission | μ | drive | periods | transitions | with Table 4.1's E/μ | certificates checked | verified |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const MissionRun& run : runs) {
    const ctl::MissionResult& r = run.shown();
    std::string budget = ctl::to_string(run.thesis_budget.status);
    if (run.thesis_budget.stopped_module) {
      budget += fmt::format(" at period {} (module {}, {} module(s) short)", *run.thesis_budget.stopped_period,
                            *run.thesis_budget.stopped_module, run.thesis_budget.modules_in_deficit);
    }
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", run.builtin.mission.name, r.modules,
                      run.builtin.mission.sensing ? "sensing" : "script", r.periods.size(), executed(r).size(), budget,
                      r.certificates_checked + run.thesis_budget.certificates_checked,
                      (r.verified && run.thesis_budget.verified) ? "yes" : "**no**");
  }
  md += "\n![Residual energy over periods](missions_residual_energy.svg)\n\n";
  md += "![Decisions per period](missions_sensing_decisions.svg)\n\n";
  for (const MissionRun& run : runs) {
    md += fmt::format("### {}{}\n\n", run.title, run.ample ? " (E/μ = 1000)" : "");
    md += run.builtin.mission.description + ".\n\n" + period_table(run) + "\n";
    if (!executed(run.shown()).empty()) {
      md += fmt::format("![Packets and actions per transition](missions_transitions_{}.svg)\n\n", run.key);
    }
  }
}

// The Roombots runs' numbers for the comparison with the thesis, each list one entry per μ.
struct RoombotsNumbers {
  double clique_low = 1, clique_high = 0;
  std::vector<std::string> packets_ours, actions_ours, vs_baselines;
  std::vector<std::string> packets_thesis_mode, cliques_thesis_mode;  // the same transitions, --accounting thesis
};

RoombotsNumbers measure_roombots(const std::vector<MissionRun>& runs) {
  RoombotsNumbers rb;
  for (const MissionRun& run : runs) {
    if (run.builtin.mission.name != "roombots") continue;
    const auto ts = executed(run.shown());
    if (ts.empty()) continue;
    double packets = 0, actions = 0, least = 1e300, most = 0;
    std::vector<cl::ScenarioTransition> scenario;
    for (const auto* t : ts) {
      const double share = static_cast<double>(t->cliques) / static_cast<double>(run.shown().modules);
      rb.clique_low = std::min(rb.clique_low, share);
      rb.clique_high = std::max(rb.clique_high, share);
      packets += static_cast<double>(t->packets) / static_cast<double>(run.shown().modules);
      actions += static_cast<double>(t->actions);
      least = std::min(least, static_cast<double>(t->actions));
      most = std::max(most, static_cast<double>(t->actions));
      std::vector<std::uint32_t> a(t->module_actions.begin(), t->module_actions.end());
      scenario.push_back({t->from, t->to, t->start.design(), std::move(a)});
    }
    const double k = static_cast<double>(ts.size());
    rb.packets_ours.push_back(fmt::format("{:.1f} (μ = {})", packets / k, run.shown().modules));
    rb.actions_ours.push_back(
        fmt::format("{:.0f} (μ = {}; {:.0f}–{:.0f})", actions / k, run.shown().modules, least, most));
    cl::ScenarioParams sp;
    sp.run = run.builtin.params.run;
    sp.module_energy = run.ample ? kAmpleEnergy : run.builtin.params.module_energy;
    const cl::ScenarioResult baselines = cl::run_scenario(scenario, sp);
    // Thesis mode (docs/design/clustering.md): the packets the thesis describes only, cliques from its own energy
    // trajectory.
    cl::ScenarioParams thesis_sp = sp;
    thesis_sp.run.energy.accounting = cl::Accounting::thesis;
    const cl::ScenarioResult thesis_mode = cl::run_scenario(scenario, thesis_sp);
    double thesis_packets = 0, thesis_share = 0;
    for (const auto& row : thesis_mode.rows) {
      thesis_packets += static_cast<double>(row.run.total_sent) / static_cast<double>(run.shown().modules);
      thesis_share += static_cast<double>(row.cliques) / static_cast<double>(run.shown().modules);
    }
    const double rows = static_cast<double>(std::max<std::size_t>(thesis_mode.rows.size(), 1));
    rb.packets_thesis_mode.push_back(fmt::format("{:.1f} (μ = {})", thesis_packets / rows, run.shown().modules));
    rb.cliques_thesis_mode.push_back(fmt::format("{} (μ = {})", pct(thesis_share / rows), run.shown().modules));
    std::uint64_t run_packets = 0, vp_packets = 0, c_packets = 0, run_actions = 0, vp_actions = 0;
    for (const auto& row : baselines.rows) {
      run_packets += row.run.total_sent, vp_packets += row.vp.total_sent, c_packets += row.centralised.total_sent;
      run_actions += row.run.total_actions, vp_actions += row.vp.total_actions;
    }
    rb.vs_baselines.push_back(
        fmt::format("μ = {}: actions RUN {} = VP {}; packets RUN {} vs VP {} ({}), centralised {} ({})",
                    run.shown().modules, run_actions, vp_actions, run_packets, vp_packets,
                    less_by(static_cast<double>(run_packets), static_cast<double>(vp_packets)), c_packets,
                    less_by(static_cast<double>(run_packets), static_cast<double>(c_packets))));
  }
  return rb;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "; " : "") + v[i];
  return s.empty() ? std::string("–") : s;
}

// The table "thesis reported vs thesis mode vs ours".
void report_thesis_comparison(std::string& md, const MissionRun& sensing, const RoombotsNumbers& rb,
                              const ctl::FsetComparison& f) {
  // The sensing mission's storage, over every period.
  const ctl::MissionResult& sr = sensing.shown();
  std::uint64_t readings = 0, stored = 0;
  mrs::decision::MethodBits bits;
  for (const auto& p : sr.periods) readings += p.readings, stored += p.stored, bits += p.bits;

  md +=
      "### Thesis reported vs thesis mode vs ours\n\nThesis mode runs the method as the thesis describes it "
      "(Algorithm 1 storage, `--accounting thesis` packets and its clique statistic, FSET as Algorithm 6); ours "
      "are our models.\n\n| claim (thesis) | thesis reported | thesis mode | ours | why they differ |\n"
      "|---|---|---|---|---|\n";
  md += fmt::format(
      "| storage reduction (Fig. 3.4) | 85–90 % less stored data than S-LEC | Algorithm 1 keeps {} of {} reading "
      "vectors ({}); {} of raw bits | lossless LEC {} of raw bits (ε = 0.5, generated stream, {} periods) | S-LEC has "
      "no public "
      "encoder, so we compare with raw storage and with LEC, on the decision layer's generated stream rather than "
      "the thesis' data{}. |\n",
      stored, readings, pct(static_cast<double>(stored) / static_cast<double>(std::max<std::uint64_t>(readings, 1))),
      pct(static_cast<double>(bits.thesis) / static_cast<double>(std::max<std::uint64_t>(bits.raw, 1))),
      pct(static_cast<double>(bits.lec) / static_cast<double>(std::max<std::uint64_t>(bits.raw, 1))), sr.periods.size(),
      bits.thesis > bits.lec ? "; here lossless LEC needs fewer bits than Algorithm 1, because each stored vector "
                               "costs β full 32-bit floats while LEC codes small integer residuals"
                             : "");
  md += fmt::format(
      "| cliques (Eq. 4.1–4.3, Fig. 4.3) | 13–36 % of modules | mean share per transition {} | {}–{} of modules "
      "from one Roombots transition to another (protocol accounting) | {} |\n",
      join(rb.cliques_thesis_mode), pct(rb.clique_low), pct(rb.clique_high),
      "the share follows our catalogue shapes (compact polycubes, where most modules have N neighbours within "
      "n − 1 hops) and the per-module action counts of each plan (Eq. 4.2: A_i ≤ T), so it varies much more from "
      "transition to transition than the thesis reports; the thesis' shapes and plans are not published.");
  md += fmt::format(
      "| packets per module per transition (Fig. 4.4) | ≈ 3 / 4.5 / 5.2 (μ = 30 / 50 / 100) | {} | {} | protocol "
      "accounting counts every packet RUN sends, setup floods (neighbour discovery, clique announcements, root "
      "election) included, every transition; the thesis counts packets relayed for coordination only. |\n",
      join(rb.packets_thesis_mode), join(rb.packets_ours));
  md += fmt::format(
      "| actions per transition (§4.4) | 75 / 155 / 327 (μ = 30 / 50 / 100) | – (chapter 4 has no planner: Eq. 4.2 "
      "takes A_i as input) | {} | our actions are the moves of a "
      "plan checked step by step in the sliding-cube model between our catalogue shapes; the thesis' shapes and "
      "move model are not published; chair ↔ table transitions are near the thesis' numbers, those to and from the "
      "cane (a long thin shape) need several times more moves and raise our mean. |\n",
      join(rb.actions_ours));
  md += fmt::format(
      "| RUN vs VP / OPF (§4.4) | 33 % / 15 % fewer actions | equal actions: one checked plan serves every "
      "protocol | {} | every protocol executes the same checked plan here, so "
      "actions are equal by construction; the protocols differ only in packets, where RUN's setup floods "
      "(rebuilt every transition) cost more than VP's single gradient or the centralised planner's unicasts (which "
      "stands in for OPF, whose public code is limited to about 8 modules). |\n",
      join(rb.vs_baselines));
  const std::size_t decided = f.pairs - f.undecided;
  md += fmt::format(
      "| FSET vs SET: iterations (Fig. 5.9) | ≥ 30 % fewer | FSET (Algorithm 6) {1} vs naive SET {0} rootings ({2}) | "
      "FSET with a uniform root sample {3} ({4}); ranked FSET {5} ({6}); over {7} yes-pairs ({8} → {9} "
      "modules){10}{11} | Algorithm 6 "
      "as we read it (docs/design/embedding.md: training trees on Ts = 10 % of |M1| sampled modules choose "
      "candidate roots); its "
      "first candidate succeeded on {12} of {7} pairs. Stopped after the candidates (the thesis' trade-off), it "
      "wrongly said no on {13} of {7} yes-pairs: the two samples are drawn independently, so the training super-tree "
      "rarely "
      "holds the images of the training sub-tree and its candidates are weak; ranked FSET (ours) prunes roots by "
      "necessary conditions instead. |\n",
      f.naive.iterations, f.fset.iterations,
      less_by(static_cast<double>(f.fset.iterations), static_cast<double>(f.naive.iterations)), f.uniform.iterations,
      less_by(static_cast<double>(f.uniform.iterations), static_cast<double>(f.naive.iterations)), f.ranked.iterations,
      less_by(static_cast<double>(f.ranked.iterations), static_cast<double>(f.naive.iterations)), decided, f.sub,
      f.super, f.disagreements == 0 ? "" : fmt::format(", {} answers differ", f.disagreements),
      f.undecided == 0 ? "" : fmt::format("; {} pair(s) hit the time limit and are left out", f.undecided),
      f.first_candidate, f.stopped_false_no);
  md += fmt::format(
      "| FSET vs SET: time (Fig. 5.8) | 10–37 % faster | FSET (Algorithm 6) {1:.3f} s vs naive SET {0:.3f} s ({2}) | "
      "uniform sample {3:.3f} s ({4}); ranked {5:.3f} s ({6}) | measured once per pair in this demo (the embedding "
      "benchmark `mrs_embedding_bench` has medians on the thesis' grid); the time follows the rootings tried. |\n",
      f.naive.seconds, f.fset.seconds, less_by(f.fset.seconds, f.naive.seconds), f.uniform.seconds,
      less_by(f.uniform.seconds, f.naive.seconds), f.ranked.seconds, less_by(f.ranked.seconds, f.naive.seconds));
  md += fmt::format(
      "| FSET vs SET: energy (Fig. 5.10) | up to 68 % less | FSET (Algorithm 6) {1:.0f} vs naive SET {0:.0f} units "
      "({2}) | "
      "uniform sample {3:.0f} ({4}); ranked {5:.0f} ({6}) units | energy is the cost model of "
      "docs/design/embedding.md (0.2 per message, "
      "0.8 per embedded module), so it follows the messages, i.e. the rootings tried (Algorithm 6's stage 1 "
      "included). |\n\n",
      f.naive.energy, f.fset.energy, less_by(f.fset.energy, f.naive.energy), f.uniform.energy,
      less_by(f.uniform.energy, f.naive.energy), f.ranked.energy, less_by(f.ranked.energy, f.naive.energy));
}

void run_missions(mrs::cli::DemoContext& ctx) {
  std::vector<MissionRun> runs;
  runs.push_back(run_one("sensing", 30));
  const std::vector<std::size_t> mus = ctx.quick ? std::vector<std::size_t>{30} : std::vector<std::size_t>{30, 50, 100};
  for (const std::size_t mu : mus) runs.push_back(run_one("roombots", mu));
  runs.push_back(run_one("mtran", 30));

  draw_residual_energy(ctx, runs);
  draw_transitions(ctx, runs);
  const MissionRun& sensing = runs.front();
  draw_sensing_decisions(ctx, sensing);
  report_missions(ctx.report_markdown, runs);
  // Numbers for the comparison with the thesis.
  const RoombotsNumbers roombots = measure_roombots(runs);

  fmt::print("   measuring naive SET vs FSET on tree pairs...\n");
  std::fflush(stdout);
  const ctl::FsetComparison f = measure_fset(ctx.quick);
  report_thesis_comparison(ctx.report_markdown, sensing, roombots, f);
}

const mrs::cli::DemoRegistrar kMissions{"missions", 60, [](mrs::cli::DemoContext& ctx) { run_missions(ctx); }};

}  // namespace

#endif
