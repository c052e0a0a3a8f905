// SPDX-License-Identifier: BSD-3-Clause
// One job into one result line. Each kind calls the library's own entry point (embedding::decide, planning::plan,
// clustering::run_scenario, decision::run_pipeline, controller::run_mission) and the independent checkers; the
// oracle kinds compare with the brute-force oracles of proofs/ (embedding_oracle.hpp, plan_oracle.hpp).
#include <sys/resource.h>

#include <chrono>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <new>
#include <random>
#include <set>

#include "mrs/campaign/run.hpp"
#include "mrs/clustering/scenario.hpp"
#include "mrs/controller/form.hpp"
#include "mrs/controller/mission.hpp"
#include "mrs/core/error.hpp"
#include "mrs/core/random.hpp"
#include "mrs/decision/pipeline.hpp"
#include "mrs/decision/scenario.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/embedding/json.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/configuration.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/graph/io.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/proofs/embedding_oracle.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/proofs/plan_oracle.hpp"

namespace mrs::campaign {
namespace {

using graph::Design;
using graph::ModuleId;
using nlohmann::ordered_json;

// SplitMix64: independent seeds for case k of a job from the job's seed, so that each case reproduces alone.
std::uint64_t mix(std::uint64_t seed, std::uint64_t k) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (k + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double peak_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss);  // KiB on Linux
}

Design make_design_spec(const nlohmann::json& spec, std::size_t modules, std::uint64_t seed) {
  if (spec.is_object()) return graph::read_design(spec.at("file").get<std::string>());
  return graph::make_design(spec.get<std::string>(), modules, seed);
}

template <class T>
T get(const Job& job, JobKind kind, std::string_view name) {
  return param(job, kind, name).get<T>();
}

ordered_json answer_json(embedding::Answer a) { return embedding::to_string(a); }

struct Outcome {
  std::string status = "ok";
  ordered_json answer;
  ordered_json counters = ordered_json::object();
  std::string error;
};

Outcome run_embed(const Job& job) {
  constexpr JobKind k = JobKind::embed;
  const auto seed = get<std::uint64_t>(job, k, "seed");
  const auto super_modules = static_cast<std::size_t>(param(job, k, "super_modules").get<std::int64_t>());
  const auto sub_modules = static_cast<std::size_t>(param(job, k, "sub_modules").get<std::int64_t>());
  const Design super = make_design_spec(param(job, k, "super"), super_modules, seed);
  const auto sub_spec = param(job, k, "sub");
  const Design sub = sub_spec == "contraction" ? graph::random_contraction(super, sub_modules, mix(seed, 1))
                                               : make_design_spec(sub_spec, sub_modules, mix(seed, 2));
  embedding::EmbedParams p;
  p.algorithm = *embedding::algorithm_from_string(get<std::string>(job, k, "algorithm"));
  p.ts_percent = get<double>(job, k, "ts");
  p.seed = seed;
  p.node_limit = get<std::uint64_t>(job, k, "node_limit");
  if (const auto t = param(job, k, "time_limit"); !t.is_null()) p.deadline = mrs::Deadline::after(t.get<double>());
  p.fset_stop_after_candidates = get<bool>(job, k, "stop_after_candidates");
  p.necessary_conditions = get<bool>(job, k, "necessary_conditions");
  const embedding::EmbedResult r = embedding::decide(sub, super, p);
  // The counters are fields of the library's one JSON form of a result (embedding/json.hpp), flattened; the
  // witness is checked again here, independently of decide()'s own gate.
  const ordered_json doc = embedding::to_json(sub, super, r);
  const ordered_json& stats = doc.at("stats");
  Outcome o;
  o.answer = answer_json(r.answer);
  o.counters["sub_modules"] = sub.module_count();
  o.counters["super_modules"] = super.module_count();
  for (const char* key : {"algorithm", "stage"}) o.counters[key] = doc.at(key);
  for (const char* key : {"iterations", "messages", "energy", "nodes"}) o.counters[key] = stats.at(key);
  o.counters["exact"] = doc.at("exact");
  const bool verified = r.witness && proofs::check_embedding(sub, super, *r.witness).ok;
  o.counters["verified"] = verified;
  if (stats.contains("fset")) {
    for (const char* key : {"candidates", "first_candidate_succeeded", "training_messages", "formation_iterations"})
      o.counters[key] = stats.at("fset").at(key);
  }
  if (r.answer == embedding::Answer::yes && !verified) o.status = "error", o.error = "a witness the checker rejects";
  return o;
}

Outcome run_plan(const Job& job) {
  constexpr JobKind k = JobKind::plan;
  const auto seed = get<std::uint64_t>(job, k, "seed");
  const auto modules = static_cast<std::size_t>(param(job, k, "modules").get<std::int64_t>());
  const auto start = graph::Configuration::from_design(make_design_spec(param(job, k, "start"), modules, seed));
  const auto goal = graph::Configuration::from_design(make_design_spec(param(job, k, "goal"), modules, mix(seed, 1)));
  planning::PlanParams p;
  p.planner = *planning::planner_from_string(get<std::string>(job, k, "planner"));
  p.placement = *planning::placement_from_string(get<std::string>(job, k, "placement"));
  p.assignment = *planning::assignment_from_string(get<std::string>(job, k, "assignment"));
  p.ompl_planner = *planning::ompl_planner_from_string(get<std::string>(job, k, "ompl_planner"));
  p.rounds = *planning::rounds_from_string(get<std::string>(job, k, "rounds"));
  p.seed = seed;
  if (const auto t = param(job, k, "time_limit"); !t.is_null()) p.deadline = mrs::Deadline::after(t.get<double>());
  // The embedding assignment asks the embedding above planning (controller::form), which hands its witness down.
  controller::FormParams fp;
  fp.embed = controller::default_form_embed_params();
  fp.embed.seed = seed;
  fp.plan = p;
  const planning::PlanResult r = p.assignment == planning::Assignment::embedding
                                     ? controller::form(start, goal, fp).plan
                                     : planning::plan(start, goal, p);
  Outcome o;
  o.answer = planning::to_string(r.status);
  o.counters["planner"] = planning::to_string(r.planner);
  o.counters["moves"] = r.plan.moves.size();
  if (r.lower_bound) o.counters["lower_bound"] = *r.lower_bound;
  o.counters["expanded"] = r.stats.expanded;
  bool verified = false;
  if (r.status == planning::Status::solved) verified = !planning::verify_labelled(start, goal, r.plan).has_value();
  o.counters["verified"] = verified;
  if (r.status == planning::Status::solved && !verified) o.status = "error", o.error = "a plan the checker rejects";
  return o;
}

// The Roombots sequence planned once per (μ, seed) and process: every N × T × accounting job of a grid shares it.
// The plans are a function of (μ, seed) alone, so sharing changes no result line.
struct PlannedSequence {
  std::vector<clustering::ScenarioTransition> transitions;
  std::uint64_t moves = 0;
  std::optional<std::pair<std::size_t, std::string>> failure;  // transition index and the planner's note
};

std::shared_ptr<const PlannedSequence> roombots_sequence(std::size_t modules, std::uint64_t seed) {
  static std::mutex lock;
  static std::map<std::pair<std::size_t, std::uint64_t>, std::shared_ptr<const PlannedSequence>> cache;
  {
    const std::lock_guard<std::mutex> guard(lock);
    if (auto it = cache.find({modules, seed}); it != cache.end()) return it->second;
  }
  auto out = std::make_shared<PlannedSequence>();
  auto current = graph::Configuration::from_design(graph::make_design(clustering::kRoombotsSequence[0], modules));
  for (std::size_t t = 1; t < clustering::kRoombotsSequence.size(); ++t) {
    const auto goal = graph::Configuration::from_design(graph::make_design(clustering::kRoombotsSequence[t], modules));
    planning::PlanParams pp;
    pp.placement = planning::Placement::overlap;
    pp.seed = seed;
    const planning::PlanResult r = planning::plan(current, goal, pp);
    if (r.status != planning::Status::solved || !r.plan.verified) {
      out->failure = std::make_pair(t, r.note);
      break;
    }
    clustering::ScenarioTransition st;
    st.from = std::string(clustering::kRoombotsSequence[t - 1]);
    st.to = std::string(clustering::kRoombotsSequence[t]);
    st.start = current.design();
    for (const std::size_t a : r.plan.actions) st.actions.push_back(static_cast<std::uint32_t>(a));
    out->moves += r.plan.moves.size();
    out->transitions.push_back(std::move(st));
    current = r.final_configuration;
  }
  const std::lock_guard<std::mutex> guard(lock);
  if (cache.size() > 64) cache.clear();  // bounded: a grid has a few μ values
  return cache.emplace(std::make_pair(modules, seed), std::move(out)).first->second;
}

Outcome run_cluster(const Job& job) {
  constexpr JobKind k = JobKind::cluster;
  const auto modules = static_cast<std::size_t>(param(job, k, "modules").get<std::int64_t>());
  const auto planned = roombots_sequence(modules, get<std::uint64_t>(job, k, "seed"));
  if (planned->failure) {
    Outcome o;
    o.status = "failed";
    o.answer = "plan-failed";
    o.counters["transition"] = planned->failure->first;
    o.counters["note"] = planned->failure->second;
    return o;
  }
  const auto& transitions = planned->transitions;
  const std::uint64_t moves = planned->moves;
  const auto budget = clustering::roombots_budget(modules);
  clustering::ScenarioParams sp;
  sp.run.hops = static_cast<int>(get<std::int64_t>(job, k, "n"));
  sp.run.neighbour_threshold = static_cast<int>(get<std::int64_t>(job, k, "N"));
  sp.run.action_threshold = get<long long>(job, k, "T");
  sp.run.energy_threshold = budget.energy_threshold;
  sp.run.energy.accounting = get<std::string>(job, k, "accounting") == "thesis" ? clustering::Accounting::thesis
                                                                                : clustering::Accounting::protocol;
  sp.run.energy.medium =
      get<std::string>(job, k, "medium") == "broadcast" ? clustering::Medium::broadcast : clustering::Medium::links;
  sp.module_energy = budget.module_energy;
  const clustering::ScenarioResult res = clustering::run_scenario(transitions, sp);
  Outcome o;
  o.answer = "simulated";
  const double rows = static_cast<double>(res.rows.size());
  const double mu = static_cast<double>(modules);
  double share = 0;
  std::uint64_t fallbacks = 0;
  std::uint64_t packets[3] = {0, 0, 0}, actions[3] = {0, 0, 0};
  double consumed[3] = {0, 0, 0};
  for (const auto& row : res.rows) {
    share += static_cast<double>(row.cliques) / mu;
    fallbacks += row.fallback ? 1 : 0;
    const clustering::TransitionReport* reports[3] = {&row.run, &row.vp, &row.centralised};
    for (int p = 0; p < 3; ++p) {
      packets[p] += reports[p]->total_sent;
      actions[p] += reports[p]->total_actions;
      consumed[p] += reports[p]->total_consumed;
    }
  }
  o.counters["transitions"] = res.rows.size();
  o.counters["moves"] = moves;
  o.counters["clique_share"] = share / rows;
  o.counters["fallbacks"] = fallbacks;
  const char* names[3] = {"run", "vp", "centralised"};
  for (int p = 0; p < 3; ++p) {
    const std::string n = names[p];
    o.counters[n + "_packets_per_module"] = static_cast<double>(packets[p]) / (mu * rows);
    o.counters[n + "_actions_per_transition"] = static_cast<double>(actions[p]) / rows;
    o.counters[n + "_energy"] = consumed[p];
  }
  return o;
}

Outcome run_decide(const Job& job) {
  constexpr JobKind k = JobKind::decide;
  decision::GeneratorParams g;
  g.seed = get<std::uint64_t>(job, k, "seed");
  g.slots = static_cast<std::size_t>(get<std::int64_t>(job, k, "periods")) * 100;
  const decision::DecisionConfig config = decision::thesis_config(get<double>(job, k, "epsilon"));
  const decision::Readings readings = decision::generate_sensing_stream(g);
  const auto reports = decision::run_pipeline(decision::align_to_config(readings, config), config);
  Outcome o;
  ordered_json decisions = ordered_json::array();
  std::uint64_t readings_n = 0, stored = 0, reconfigurations = 0;
  decision::MethodBits bits;
  for (const auto& r : reports) {
    decisions.push_back(config.events[r.decision.event].morphology);
    readings_n += r.readings;
    stored += r.stored;
    bits += r.bits;
    reconfigurations += r.event_driven_reconfigurations;
  }
  o.answer = decisions;
  o.counters["periods"] = reports.size();
  o.counters["readings"] = readings_n;
  o.counters["stored"] = stored;
  o.counters["bits_raw"] = bits.raw;
  o.counters["bits_thesis"] = bits.thesis;
  o.counters["bits_lec"] = bits.lec;
  o.counters["event_driven_reconfigurations"] = reconfigurations;
  return o;
}

Outcome run_mission(const Job& job) {
  constexpr JobKind k = JobKind::mission;
  auto built = controller::builtin_mission(get<std::string>(job, k, "mission"),
                                           static_cast<std::size_t>(get<std::int64_t>(job, k, "modules")),
                                           get<std::uint64_t>(job, k, "seed"));
  // Limits are node counts, not clocks, unless a time_limit is given: answers must not depend on the machine.
  built.params.embed_seconds = std::numeric_limits<double>::infinity();
  if (const auto t = param(job, k, "time_limit"); !t.is_null()) built.params.embed_seconds = t.get<double>();
  if (const auto e = param(job, k, "module_energy"); !e.is_null()) built.params.module_energy = e.get<double>();
  const controller::MissionResult r = controller::run_mission(built.mission, built.params);
  Outcome o;
  o.answer = controller::to_string(r.status);
  std::uint64_t transitions = 0, packets = 0, actions = 0;
  double consumed = 0;
  for (const auto& p : r.periods) {
    if (!p.transition) continue;
    ++transitions;
    packets += p.transition->packets;
    actions += p.transition->actions;
    consumed += p.transition->energy_consumed;
  }
  o.counters["periods"] = r.periods.size();
  o.counters["transitions"] = transitions;
  o.counters["packets"] = packets;
  o.counters["actions"] = actions;
  o.counters["energy"] = consumed;
  o.counters["verified"] = r.verified;
  o.counters["certificates_checked"] = r.certificates_checked;
  if (!r.failures.empty()) o.status = "error", o.error = r.failures.front();
  return o;
}

// --- oracle campaigns ---
// Every draw goes through core/random.hpp (rejection, not a biased modulo), so a seed means the same cases on
// every standard library.

const char* const kFunctionNames[] = {"grip", "sense", "wheel"};

Design with_random_functions(const Design& d, std::mt19937_64& rng, std::size_t functions, const char* name) {
  std::vector<graph::Module> mods(d.modules().begin(), d.modules().end());
  for (auto& m : mods) {
    std::vector<std::string> names;
    for (std::size_t f = 0; f < functions; ++f)
      if (uniform_index(rng, 4) == 0) names.emplace_back(kFunctionNames[f]);
    m.functions = graph::FunctionSet(std::move(names));
  }
  std::vector<graph::Link> links(d.links().begin(), d.links().end());
  return Design::with_links(name, std::move(mods), std::move(links));
}

Design random_graph(std::size_t n, std::mt19937_64& rng) {
  std::vector<graph::Module> mods(n);
  for (std::size_t i = 0; i < n; ++i) mods[i].label = graph::ModuleLabel(std::uint64_t{i});
  std::vector<graph::Link> links;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      if (uniform_index(rng, 5) < 2) links.push_back({{i}, {j}});
  return Design::with_links("graph", std::move(mods), std::move(links));
}

Design random_member(const std::string& family, std::size_t n, std::size_t max_degree, std::mt19937_64& rng) {
  if (family == "tree") return graph::random_tree(n, n <= 2 ? 2 : max_degree, rng());
  if (family == "lattice") return graph::random_polycube(n, rng());
  return random_graph(n, rng);
}

std::string slug(const std::string& id) {
  std::string s;
  for (const char c : id)
    s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return s;
}

void write_pair(const JobContext& ctx, const Job& job, std::uint64_t index, const Design& a, const Design& b,
                const char* na, const char* nb) {
  if (ctx.failures_dir.empty()) return;
  std::filesystem::create_directories(ctx.failures_dir);
  const std::string stem = ctx.failures_dir + "/" + slug(job.id) + "-case" + std::to_string(index);
  graph::write_design(a, stem + "-" + na + ".json");
  graph::write_design(b, stem + "-" + nb + ".json");
}

// The cases of an oracle job on which the library and the oracle disagree: how many, the first ten (their case
// numbers), and each pair written for replay (write_pair).
struct Disagreements {
  std::uint64_t count = 0;
  ordered_json failing = ordered_json::array();

  void add(const JobContext& ctx, const Job& job, std::uint64_t c, const Design& a, const Design& b, const char* na,
           const char* nb) {
    ++count;
    if (failing.size() < 10) failing.push_back(c);
    write_pair(ctx, job, c, a, b, na, nb);
  }
  // The job's outcome: ok and agree when no case disagreed; `counters` first, then disagreements, failing_cases.
  [[nodiscard]] Outcome outcome(ordered_json counters) const {
    Outcome o;
    o.status = count == 0 ? "ok" : "disagree";
    o.answer = count == 0 ? "agree" : "disagree";
    o.counters = std::move(counters);
    o.counters["disagreements"] = count;
    o.counters["failing_cases"] = failing;
    return o;
  }
};

Outcome run_oracle_embed(const Job& job, const JobContext& ctx) {
  constexpr JobKind k = JobKind::oracle_embed;
  const auto seed = get<std::uint64_t>(job, k, "seed");
  const auto cases = get<std::uint64_t>(job, k, "cases");
  const auto sub_max = static_cast<std::size_t>(get<std::int64_t>(job, k, "sub_max"));
  const auto super_max = static_cast<std::size_t>(get<std::int64_t>(job, k, "super_max"));
  const auto functions = static_cast<std::size_t>(get<std::int64_t>(job, k, "functions"));
  const std::string family = get<std::string>(job, k, "family");
  embedding::EmbedParams p;
  p.algorithm = *embedding::algorithm_from_string(get<std::string>(job, k, "algorithm"));
  std::uint64_t yes = 0, no = 0;
  Disagreements disagreements;
  for (std::uint64_t c = 0; c < cases; ++c) {
    std::mt19937_64 rng(mix(seed, c));
    const std::size_t n1 = 1 + uniform_index(rng, sub_max);
    const std::size_t n2 = 1 + uniform_index(rng, super_max);
    const Design sub = with_random_functions(random_member(family, n1, 3, rng), rng, functions, "sub");
    const Design super = with_random_functions(random_member(family, n2, 4, rng), rng, functions, "super");
    p.seed = mix(seed, c) >> 1;
    const embedding::EmbedResult r = embedding::decide(sub, super, p);
    const auto oracle = proofs::brute_force_embedding(sub, super);
    bool agree = r.answer != embedding::Answer::undecided && (r.answer == embedding::Answer::yes) == oracle.has_value();
    if (r.witness && !proofs::embedding_violation(sub, super, proofs::plain_embedding(sub, *r.witness)).empty())
      agree = false;
    if (oracle.has_value())
      ++yes;
    else
      ++no;
    if (!agree) disagreements.add(ctx, job, c, sub, super, "sub", "super");
  }
  return disagreements.outcome({{"cases", cases}, {"yes", yes}, {"no", no}});
}

Outcome run_oracle_plan(const Job& job, const JobContext& ctx) {
  constexpr JobKind k = JobKind::oracle_plan;
  const auto seed = get<std::uint64_t>(job, k, "seed");
  const auto cases = get<std::uint64_t>(job, k, "cases");
  const auto modules = static_cast<std::size_t>(get<std::int64_t>(job, k, "modules"));
  planning::PlanParams p;
  p.planner = *planning::planner_from_string(get<std::string>(job, k, "planner"));
  p.placement = planning::Placement::overlap;
  std::uint64_t solved = 0, failed = 0, infeasible = 0, moves = 0, bound = 0, compared = 0;
  Disagreements disagreements;
  constexpr std::size_t kOracleModules = 6;  // the breadth-first oracle's reach (states grow fast)
  constexpr std::size_t kOracleStates = 200'000;
  for (std::uint64_t c = 0; c < cases; ++c) {
    std::mt19937_64 rng(mix(seed, c));
    const Design a = graph::random_polycube(modules, rng());
    const Design b = graph::random_polycube(modules, rng());
    const auto start = graph::Configuration::from_design(a);
    const auto goal = graph::Configuration::from_design(b);
    p.seed = rng() >> 1;
    const planning::PlanResult r = planning::plan(start, goal, p);
    bool ok = true;
    if (r.status == planning::Status::solved) {
      ++solved;
      moves += r.plan.moves.size();
      bound += r.plan.lower_bound;
      // The independent checker (proofs::check_plan, labelled) on the original designs, and the bound.
      ok = !planning::verify_labelled(start, goal, r.plan).has_value() && r.plan.moves.size() >= r.plan.lower_bound;
      // The brute-force optimum (proofs::optimal_moves, breadth-first over configurations) onto the placed goal,
      // on pairs small enough for it: exact A* must equal it, any other planner can only need more.
      if (modules <= kOracleModules) {
        std::vector<graph::Cell> placed;
        for (const graph::Cell cell : goal.cells()) placed.push_back(r.plan.placement.apply(cell));
        if (const auto optimum = proofs::optimal_moves(start.cells(), placed, kOracleStates)) {
          ++compared;
          const bool exact = p.planner == planning::Planner::astar;
          ok = ok && (exact ? r.plan.moves.size() == *optimum : r.plan.moves.size() >= *optimum);
        }
      }
    } else if (r.status == planning::Status::failed) {
      ++failed;
    } else {
      ++infeasible;  // impossible without functions: every assignment is compatible
      ok = false;
    }
    if (!ok) disagreements.add(ctx, job, c, a, b, "start", "goal");
  }
  return disagreements.outcome({{"cases", cases},
                                {"solved", solved},
                                {"failed", failed},
                                {"infeasible", infeasible},
                                {"moves", moves},
                                {"lower_bound", bound},
                                {"oracle_compared", compared}});
}

}  // namespace

std::string run_job(const Campaign& campaign, const Job& job, const JobContext& context) {
  const auto begin = std::chrono::steady_clock::now();
  Outcome o;
  try {
    switch (campaign.kind) {
      case JobKind::embed:
        o = run_embed(job);
        break;
      case JobKind::plan:
        o = run_plan(job);
        break;
      case JobKind::cluster:
        o = run_cluster(job);
        break;
      case JobKind::decide:
        o = run_decide(job);
        break;
      case JobKind::mission:
        o = run_mission(job);
        break;
      case JobKind::oracle_embed:
        o = run_oracle_embed(job, context);
        break;
      case JobKind::oracle_plan:
        o = run_oracle_plan(job, context);
        break;
    }
  } catch (const std::bad_alloc&) {
    o = Outcome{"error", nullptr, ordered_json::object(), "out of memory"};
  } catch (const std::exception& e) {
    o = Outcome{"error", nullptr, ordered_json::object(), e.what()};
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  ordered_json line;
  line["id"] = job.id;
  line["kind"] = to_string(campaign.kind);
  line["params"] = job.params;
  line["status"] = o.status;
  line["answer"] = o.answer;
  line["counters"] = o.counters;
  if (!o.error.empty()) line["error"] = o.error;
  line["measured"] = {{"seconds", seconds}, {"peak_rss_kib", peak_rss_kib()}};
  return line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string without_measured(const std::string& line) {
  auto j = nlohmann::ordered_json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError("<results>", "", "expected a JSON result line");
  j.erase("measured");
  return j.dump();
}

}  // namespace mrs::campaign
