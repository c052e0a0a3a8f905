// SPDX-License-Identifier: BSD-3-Clause
// The system controller's loop (docs/design/controller.md). Every step calls the layer that owns it; this file only
// sequences them, checks the certificates that no layer below has checked (RUN's clusters; embedding witnesses and
// plans are checked by the gates of decide() and plan()) and keeps the energy ledger.
#include "mrs/controller/mission.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "mrs/clustering/scenario.hpp"
#include "mrs/clustering/simulation.hpp"
#include "mrs/core/error.hpp"
#include "mrs/decision/io.hpp"
#include "mrs/decision/scenario.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/planning/fewer.hpp"
#include "mrs/proofs/plan_checker.hpp"

namespace mrs::controller {

namespace {

using graph::Configuration;
using graph::ModuleId;

Configuration shape(const std::string& name, std::size_t modules) {
  return Configuration::from_design(graph::make_design(name, modules));
}

void require_morphology(const std::string& name, std::size_t modules, const std::string& where) {
  const auto kind = graph::find_kind(name);
  if (!kind) throw InputError("mission", where, "\"" + name + "\" is not a catalogue morphology");
  if (modules < kind->min_modules || modules > kind->max_modules) {
    throw InputError("mission", "modules",
                     "\"" + name + "\" is built with " + std::to_string(kind->min_modules) + " to " +
                         std::to_string(kind->max_modules) + " modules, not " + std::to_string(modules));
  }
}

}  // namespace

std::size_t robot_modules_of(const Mission& mission) {
  return mission.robot_modules == 0 ? mission.modules : mission.robot_modules;
}

void validate_mission(const Mission& mission, const MissionParams& params) {
  if (mission.initial_morphology.empty()) throw InputError("mission", "initial_morphology", "a morphology name");
  if (mission.robot_modules != 0 && mission.robot_modules < mission.modules) {
    throw InputError("mission", "robot_modules",
                     "at least the morphologies' " + std::to_string(mission.modules) + " modules, not " +
                         std::to_string(mission.robot_modules));
  }
  require_morphology(mission.initial_morphology, robot_modules_of(mission), "initial_morphology");
  if (mission.sensing) {
    const SensingSource& s = *mission.sensing;
    if (const auto bad = decision::check_config(s.config)) throw InputError("mission", "sensing.config", *bad);
    std::vector<std::string> names;
    for (const auto& d : s.config.detectors) names.push_back(d.name);
    if (s.readings.detectors != names) {
      throw InputError(s.readings.source.empty() ? "mission" : s.readings.source, "line 1",
                       "the readings' columns must be the config's detectors in order (align_to_config)");
    }
    if (s.readings.slots() == 0) throw InputError("mission", "sensing.readings", "at least one reading");
    for (std::size_t i = 0; i < s.config.events.size(); ++i) {
      require_morphology(s.config.events[i].morphology, mission.modules,
                         "sensing.config.events[" + std::to_string(i) + "].morphology");
    }
  } else {
    if (mission.script.empty()) throw InputError("mission", "script", "a sensing source or a non-empty script");
    for (std::size_t i = 0; i < mission.script.size(); ++i) {
      require_morphology(mission.script[i], mission.modules, "script[" + std::to_string(i) + "]");
    }
  }
  if (!std::isfinite(params.module_energy) || params.module_energy < 0) {
    throw InputError("mission", "module_energy", "a finite energy >= 0");
  }
  for (const auto& [label, energy] : params.energy_overrides) {
    if (!std::isfinite(energy) || energy < 0) {
      throw InputError("mission", "energy_overrides." + label, "a finite energy >= 0");
    }
  }
}

namespace {
// The energy ledger keeps integer event counts per module and derives every energy from them in one expression
// (initial − cost(counts so far)), never by subtracting step by step, so that rounding cannot accumulate.
struct Ledger {
  std::vector<double> initial;
  std::vector<std::uint64_t> sent, received, actions;  // totals over the executed transitions
  std::vector<double> residual;
  std::vector<double> packet_energy;  // Ep_i of the previous transition
};

// Demands within this relative tolerance of the residual count as affordable (decimal budgets such as 20 units
// spent as 0.2·s + 0.8·a land a few ulps off in binary); the residual is then exactly 0, never below.
constexpr double kEnergyTolerance = 1e-9;

bool affordable(double initial, double total_cost) {
  return total_cost <= initial + kEnergyTolerance * std::max(1.0, initial);
}

double residual_after(double initial, double total_cost) { return std::max(0.0, initial - total_cost); }

}  // namespace

namespace {

// The transition of a morphology that already embeds: no move, every module stays, checked as a plan of zero
// steps (the configuration stays connected, nothing is charged for actions).
planning::PlanResult formed_in_place(const graph::Configuration& current) {
  planning::PlanResult pr;
  pr.plan.actions.assign(current.module_count(), 0);
  pr.plan.verified = proofs::check_plan(current, current, {}, pr.plan.actions).ok;
  pr.status = pr.plan.verified ? planning::Status::solved : planning::Status::failed;
  pr.assignment = planning::Assignment::embedding;
  pr.lower_bound = 0;
  pr.final_configuration = current;
  pr.answered_by = "embedding";
  pr.note = "the morphology embeds in the current configuration: formed without moving";
  return pr;
}

}  // namespace

planning::PlanResult plan_transition(const graph::Configuration& current, const graph::Configuration& raw_goal,
                                     planning::PlanParams params) {
  if (params.placement == planning::Placement::as_given) params.placement = planning::Placement::overlap;
  return planning::plan(current, raw_goal, params);
}

embedding::EmbedParams default_embed_params() {
  embedding::EmbedParams p;
  p.node_limit = 200'000;
  return p;
}

std::string to_string(MissionStatus status) {
  switch (status) {
    case MissionStatus::completed:
      return "completed";
    case MissionStatus::energy_exhausted:
      return "energy-exhausted";
    case MissionStatus::failed:
      return "failed";
  }
  return "failed";
}

namespace {

// One mission under way: what run_mission's steps share. Its steps below are run_mission's loop split at its
// seams, in the order the loop runs them.
struct MissionRun {
  const Mission& mission;
  const MissionParams& params;
  MissionResult result;
  Configuration current;
  std::string morphology;
  std::size_t n = 0;
  Ledger ledger;

  void fail(std::string why) {
    result.failures.push_back(std::move(why));
    result.status = MissionStatus::failed;
  }
};

// Every module's initial energy (the default, then the overrides by label).
Ledger open_ledger(const MissionParams& params, const std::vector<std::string>& labels, std::size_t n,
                   const std::string& morphology) {
  Ledger ledger;
  ledger.residual.assign(n, params.module_energy);
  ledger.packet_energy.assign(n, 0.0);
  ledger.sent.assign(n, 0);
  ledger.received.assign(n, 0);
  ledger.actions.assign(n, 0);
  for (const auto& [label, energy] : params.energy_overrides) {
    const auto it = std::find(labels.begin(), labels.end(), label);
    if (it == labels.end()) {
      throw InputError("mission", "energy_overrides." + label, "a module label of the " + morphology);
    }
    ledger.residual[static_cast<std::size_t>(it - labels.begin())] = energy;
  }
  ledger.initial = ledger.residual;
  return ledger;
}

// A sensing period's record and the morphology its decision wants.
std::string sensed_morphology(MissionRun& run, std::size_t p, const decision::PeriodReport& report,
                              const std::vector<double>& epsilon, PeriodRecord& record) {
  const decision::Readings& readings = run.mission.sensing->readings;
  record.readings = report.readings;
  record.stored = report.stored;
  record.bits = report.bits;
  record.decision = report.decision.event;
  record.strengths = report.decision.strengths;
  record.event_votes = report.event_votes;
  // Storage invariants, checked on an independent batch reduction of the same slots: the weights sum to the
  // readings, and the batch and streaming reducers keep the same number of vectors.
  const std::size_t beta = readings.detectors.size();
  const std::span<const double> rows(readings.values.data() + report.first_slot * beta, report.readings * beta);
  const decision::Reduction reduction = decision::reduce(rows, epsilon);
  record.weight_sum = std::accumulate(reduction.weights.begin(), reduction.weights.end(), std::uint64_t{0});
  if (record.weight_sum != record.readings) {
    run.fail("period " + std::to_string(p) + ": stored weights sum to " + std::to_string(record.weight_sum) +
             ", not to the " + std::to_string(record.readings) + " readings");
  }
  if (reduction.stored() != report.stored) {
    run.fail("period " + std::to_string(p) + ": the pipeline stored " + std::to_string(report.stored) +
             " vectors, the batch reduction " + std::to_string(reduction.stored()));
  }
  return run.mission.sensing->config.events[report.decision.event].morphology;
}

// The transition's one embedding question: the goal's design into the current one.
void ask_embedding(MissionRun& run, std::size_t p, const Configuration& raw_goal, TransitionRecord& t) {
  t.embedding_asked = true;
  // The design alone is asked about (a placement moves cells, not links): the one question of the transition.
  embedding::EmbedParams ep = run.params.embed;
  ep.deadline = run.params.embed.deadline.capped(run.params.embed_seconds);
  const embedding::EmbedResult er = embedding::decide(raw_goal.design(), run.current.design(), ep);
  t.embedding_answer = er.answer;
  t.embedding_algorithm = embedding::to_string(er.algorithm);
  t.embedding_note = er.note;
  t.embedding_stats = er.stats;
  if (er.answer == embedding::Answer::yes) {
    // decide() gates every yes through proofs::check_embedding on these same two designs and answers
    // undecided when the check fails, so a yes here is a witness already checked once: counted, not
    // re-checked (a second run of the same checker on the same input could not disagree).
    ++run.result.certificates_checked;
    t.embedding_checked = er.witness.has_value();
    t.witness = er.witness;
    if (!er.witness) run.fail("period " + std::to_string(p) + ": an embedding yes without a witness");
  }
}

// The transition's plan: formed in place after a yes, planned with fewer modules, or planned to the placed goal.
planning::PlanResult transition_plan(MissionRun& run, const Configuration& raw_goal, TransitionRecord& t,
                                     std::optional<std::size_t>& fewer_bound) {
  // The embedding is the backend: a yes's witness says which modules play which role, so the robot takes the
  // morphology without moving (thesis ch. 5) and the transition charges only RUN's communication. Otherwise
  // the witness reaches planning as data, never by a second question.
  planning::PlanResult pr;
  if (t.witness && run.params.form_when_embedded) {
    pr = formed_in_place(run.current);
    t.formed_by_embedding = true;
    t.target_witness = t.witness;
  } else if (t.fewer) {
    planning::PlanParams pp = run.params.plan;
    pp.witness.reset();  // a yes would have formed the morphology above; here only planning is asked
    planning::FewerResult fr = planning::plan_fewer(run.current, raw_goal, pp);
    pr = std::move(fr.plan);
    pr.status = fr.status;
    pr.note = fr.note;
    fewer_bound = fr.lower_bound;
    if (fr.witness_checked) t.target_witness = fr.witness;
  } else {
    planning::PlanParams pp = run.params.plan;
    pp.witness = t.witness;
    // plan_transition places the goal (best overlap unless asked otherwise) inside plan(), so that plan() may
    // try the next translations when one dead-ends; the plan states the placement it used.
    pr = plan_transition(run.current, raw_goal, pp);
  }
  return pr;
}

// RUN's clustering and communication for a solved plan, its clusters checked.
clustering::TransitionReport simulate_transition(MissionRun& run, std::size_t p, const planning::PlanResult& pr,
                                                 TransitionRecord& t) {
  clustering::ModuleState state;
  state.residual_energy = run.ledger.residual;
  state.actions.resize(run.n);
  for (std::size_t i = 0; i < run.n; ++i) state.actions[i] = static_cast<std::uint32_t>(pr.plan.actions[i]);
  state.packet_energy = run.ledger.packet_energy;
  clustering::RunResult structure;
  const clustering::TransitionReport report =
      clustering::simulate_run(run.current.design(), run.params.run, state, &structure);
  t.cliques = structure.cliques.size();
  t.clique_fallback = structure.fallback;
  ++run.result.certificates_checked;
  const auto cluster_failure = clustering::verify(run.current.design(), structure, state);
  t.clusters_checked = !cluster_failure.has_value();
  if (cluster_failure) run.fail("period " + std::to_string(p) + ": clusters rejected: " + *cluster_failure);
  return report;
}

// Every module's demand recomputed from its counts and checked against the simulation's; the modules that
// could not pay it.
std::vector<std::size_t> modules_short(MissionRun& run, std::size_t p, const clustering::TransitionReport& report,
                                       const planning::PlanResult& pr, TransitionRecord& t) {
  const MissionParams& params = run.params;
  const Ledger& ledger = run.ledger;
  t.module_sent = report.sent;
  t.module_actions = report.actions;
  t.module_consumed.resize(run.n);
  std::vector<std::size_t> deficit;
  for (std::size_t i = 0; i < run.n; ++i) {
    if (report.actions[i] != pr.plan.actions[i]) {
      run.fail("period " + std::to_string(p) + ": module " + run.result.labels[i] + " acted " +
               std::to_string(report.actions[i]) + " times, the plan says " + std::to_string(pr.plan.actions[i]));
    }
    const double demand = params.run.energy.cost(report.sent[i], report.received[i], report.actions[i]);
    if (demand != report.consumed[i]) {
      run.fail("period " + std::to_string(p) + ": module " + run.result.labels[i] + " consumed " +
               std::to_string(report.consumed[i]) + ", the cost model says " + std::to_string(demand));
    }
    t.module_consumed[i] = demand;
    t.packets += report.sent[i];
    t.actions += report.actions[i];
    const double total =
        params.run.energy.cost(ledger.sent[i] + report.sent[i], ledger.received[i] + report.received[i],
                               ledger.actions[i] + report.actions[i]);
    if (!affordable(ledger.initial[i], total)) deficit.push_back(i);
  }
  return deficit;
}

// The mission stops before charging: the first module short (by label) is named.
void stop_for_energy(MissionRun& run, std::size_t p, const std::vector<std::size_t>& deficit,
                     const TransitionRecord& t) {
  MissionResult& result = run.result;
  const auto& mods = run.current.design().modules();
  const std::size_t first = *std::min_element(
      deficit.begin(), deficit.end(), [&](std::size_t a, std::size_t b) { return mods[a].label < mods[b].label; });
  result.status = MissionStatus::energy_exhausted;
  result.stopped_module = result.labels[first];
  result.stopped_period = p;
  result.modules_in_deficit = deficit.size();
  result.note = "period " + std::to_string(p) + ": module " + result.labels[first] + " needs " +
                std::to_string(t.module_consumed[first]) + " units for " + t.from + " -> " + t.to + " but has " +
                std::to_string(run.ledger.residual[first]) + " (" + std::to_string(deficit.size()) +
                " module(s) short); the mission stops before charging";
}

// Every module pays the transition; the robot takes the planner's final configuration.
void charge_and_execute(MissionRun& run, std::size_t p, const clustering::TransitionReport& report,
                        const planning::PlanResult& pr, TransitionRecord& t) {
  const MissionParams& params = run.params;
  Ledger& ledger = run.ledger;
  for (std::size_t i = 0; i < run.n; ++i) {
    ledger.sent[i] += report.sent[i];
    ledger.received[i] += report.received[i];
    ledger.actions[i] += report.actions[i];
    ledger.residual[i] = residual_after(ledger.initial[i],
                                        params.run.energy.cost(ledger.sent[i], ledger.received[i], ledger.actions[i]));
    ledger.packet_energy[i] = params.run.energy.packet_sent * static_cast<double>(report.sent[i]) +
                              params.run.energy.packet_received * static_cast<double>(report.received[i]);
    t.energy_consumed += t.module_consumed[i];
  }
  t.executed = true;
  t.end = pr.final_configuration;
  for (std::size_t i = 0; i < run.n; ++i) {
    if (t.end.design().module(ModuleId{static_cast<std::uint32_t>(i)}).label.to_string() != run.result.labels[i]) {
      run.fail("period " + std::to_string(p) + ": the planner's final configuration renumbered the modules");
      break;
    }
  }
  run.current = pr.final_configuration;
}

// One change of morphology: asked, planned, simulated, charged. Returns whether the mission stops here.
bool transition(MissionRun& run, std::size_t p, const std::string& wanted, PeriodRecord& record) {
  bool stop = false;
  TransitionRecord t;
  t.from = run.morphology;
  t.to = wanted;
  t.start = run.current;
  const Configuration raw_goal = shape(wanted, run.mission.modules);
  t.fewer = raw_goal.module_count() < run.current.module_count();

  if (run.params.embed_on_transition) ask_embedding(run, p, raw_goal, t);

  std::optional<std::size_t> fewer_bound;
  const planning::PlanResult pr = transition_plan(run, raw_goal, t, fewer_bound);
  t.assignment = t.formed_by_embedding ? "embedding" : planning::to_string(pr.assignment);
  t.planner = t.formed_by_embedding ? "none" : planning::to_string(pr.planner);
  if (pr.status != planning::Status::solved) {
    run.fail("period " + std::to_string(p) + ": no plan " + t.from + " -> " + t.to + ": " + pr.note);
    record.transition = std::move(t);
    record.morphology = run.morphology;
    return true;
  }
  t.moves = pr.plan.moves.size();
  // A fewer-module goal's bound is over every way to hold the target, not the one full goal planned.
  t.lower_bound = fewer_bound ? *fewer_bound : pr.plan.lower_bound;
  // plan() gates every solved plan through proofs::check_plan on (current, raw_goal) with the placement and
  // assignment it states, and fails rather than return one the checker rejects: one check, counted here.
  ++run.result.certificates_checked;
  t.plan_checked = pr.plan.verified;
  if (!pr.plan.verified) run.fail("period " + std::to_string(p) + ": a solved plan that plan() did not verify");
  t.plan = pr.plan;

  const clustering::TransitionReport report = simulate_transition(run, p, pr, t);
  // The ledger: recompute every module's demand from its counts, check it against the simulation's, and
  // charge nothing unless every module can pay.
  const std::vector<std::size_t> deficit = modules_short(run, p, report, pr, t);
  if (!deficit.empty()) {
    stop_for_energy(run, p, deficit, t);
    record.morphology = run.morphology;
    stop = true;
  } else {
    charge_and_execute(run, p, report, pr, t);
    run.morphology = wanted;
    record.morphology = run.morphology;
  }
  record.transition = std::move(t);
  return stop;
}

}  // namespace

MissionResult run_mission(const Mission& mission, const MissionParams& params) {
  validate_mission(mission, params);

  MissionRun run{
      mission, params, {}, shape(mission.initial_morphology, robot_modules_of(mission)), mission.initial_morphology,
      0,       {}};
  MissionResult& result = run.result;
  result.mission = mission.name;
  result.modules = mission.modules;
  run.n = run.current.module_count();
  const std::size_t n = run.n;
  for (const graph::Module& m : run.current.design().modules()) result.labels.push_back(m.label.to_string());

  run.ledger = open_ledger(params, result.labels, n, run.morphology);
  result.initial_energy = run.ledger.residual;
  const Ledger& ledger = run.ledger;

  // The sensing side: one batch run of the decision pipeline (it validates every reading first, so a bad
  // reading is an InputError before the robot moves at all).
  std::vector<decision::PeriodReport> reports;
  std::vector<double> epsilon;
  if (mission.sensing) {
    reports = decision::run_pipeline(mission.sensing->readings, mission.sensing->config);
    for (const auto& d : mission.sensing->config.detectors) epsilon.push_back(d.epsilon);
  }
  const std::size_t periods = mission.sensing ? reports.size() : mission.script.size();

  bool stop = false;
  for (std::size_t p = 0; p < periods && !stop; ++p) {
    PeriodRecord record;
    record.index = p;
    const std::string wanted =
        mission.sensing ? sensed_morphology(run, p, reports[p], epsilon, record) : mission.script[p];

    if (wanted != run.morphology && result.status != MissionStatus::failed) {
      stop = transition(run, p, wanted, record);
    } else {
      record.morphology = run.morphology;
    }

    record.residual_total = std::accumulate(ledger.residual.begin(), ledger.residual.end(), 0.0);
    record.residual_min = n == 0 ? 0.0 : *std::min_element(ledger.residual.begin(), ledger.residual.end());
    if (params.on_period) params.on_period(record);
    result.periods.push_back(std::move(record));
    if (result.status == MissionStatus::failed) stop = true;
  }

  result.residual_energy = ledger.residual;
  result.final_configuration = run.current;
  result.verified = result.failures.empty();
  if (result.status == MissionStatus::completed) {
    result.note = "completed " + std::to_string(result.periods.size()) + " periods";
  } else if (result.status == MissionStatus::failed) {
    result.note = result.failures.front();
  }
  return std::move(result);
}

std::span<const std::string_view> builtin_mission_names() {
  static constexpr std::array<std::string_view, 3> kNames{"sensing", "roombots", "mtran"};
  return kNames;
}

BuiltinMission builtin_mission(std::string_view name, std::size_t modules, std::uint64_t seed) {
  const std::size_t mu = modules == 0 ? 30 : modules;
  BuiltinMission b;
  b.mission.name = std::string(name);
  b.mission.modules = mu;

  // Table 4.1: the energy budget for μ, and (N, T) paired with μ = 30 / 50 / 100; other μ take the pair of the
  // nearest tabulated μ.
  const clustering::RoombotsBudget budget = clustering::roombots_budget(mu);
  std::size_t row = 0;
  for (std::size_t i = 1; i < clustering::kRoombotsModules.size(); ++i) {
    const auto d = [&](std::size_t k) {
      return mu > clustering::kRoombotsModules[k] ? mu - clustering::kRoombotsModules[k]
                                                  : clustering::kRoombotsModules[k] - mu;
    };
    if (d(i) < d(row)) row = i;
  }
  b.params.run.hops = clustering::kRoombotsHops;
  b.params.run.neighbour_threshold = clustering::kRoombotsNeighbourThresholds[row];
  b.params.run.action_threshold = clustering::kRoombotsActionThresholds[row];
  b.params.run.energy_threshold = budget.energy_threshold;
  b.params.module_energy = budget.module_energy;
  b.params.plan.seed = seed;
  b.params.embed.seed = seed;

  if (name == "sensing") {
    b.mission.description =
        "thesis sensing scenario (ch. 3): temperature, salinity, humidity; boat / wheel / snake; 10 periods of "
        "tau = 100 from the decision layer's seeded generator";
    SensingSource s;
    s.config = decision::thesis_config(0.5);
    s.readings = decision::align_to_config(decision::generate_sensing_stream({seed, 10 * s.config.period}), s.config);
    b.mission.sensing = std::move(s);
    b.mission.initial_morphology = "boat";
  } else if (name == "roombots") {
    b.mission.description =
        "Roombots (ch. 4): chair -> table -> chair -> cane -> chair -> table -> cane -> table, scripted (the thesis "
        "gives this scenario no sensing)";
    for (const std::string_view m : clustering::kRoombotsSequence) b.mission.script.emplace_back(m);
    b.mission.initial_morphology = b.mission.script.front();
  } else if (name == "mtran") {
    b.mission.description =
        "M-TRAN (ch. 5): the chair becomes a stroller, then a wall, which becomes a stroller again; scripted (no "
        "sensing in the thesis' M-TRAN scenario)";
    b.mission.script = {"mtran-chair", "stroller", "wall", "stroller"};
    b.mission.initial_morphology = b.mission.script.front();
  } else {
    throw InputError("mission", "", "unknown mission \"" + std::string(name) + "\"; known: sensing, roombots, mtran");
  }
  return b;
}

SensingSource sensing_from_csv(std::string_view csv, const std::string& source, decision::DecisionConfig config) {
  SensingSource s;
  s.readings = decision::align_to_config(decision::read_readings_csv(csv, source), config);
  s.config = std::move(config);
  return s;
}

}  // namespace mrs::controller
