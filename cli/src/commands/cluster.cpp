// SPDX-License-Identifier: BSD-3-Clause
// `mrs cluster CONFIG [--n 3 --N 3 --T 6 --I 0 ...] [--json]` (docs/design/clustering.md, docs/cli.md): RUN on one
// configuration — cliques, clusters, both trees (checked by proofs::check_clusters) — and one simulated transition for
// RUN, VP and the centralised baseline. Energies come from the file's module energies (or --energy), action counts from
// a plan file (--plan) or one count for every module (--actions).
#if defined(MRS_HAVE_CLUSTERING)

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "mrs/clustering/run.hpp"
#include "mrs/clustering/scenario.hpp"
#include "mrs/clustering/simulation.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/io.hpp"
#include "mrs/graph/json.hpp"
#include "options.hpp"
#include "registry.hpp"
#if defined(MRS_HAVE_PLANNING)
#include "mrs/core/atomic_file.hpp"
#include "mrs/graph/configuration.hpp"
#include "mrs/planning/plan.hpp"
#include "plan_input.hpp"
#endif

namespace {

namespace cl = mrs::clustering;

struct ClusterOptions {
  std::string config;
  int hops = 3;
  int neighbours = 3;
  long long actions_threshold = 6;
  double energy_threshold = 0.0;
  std::optional<double> energy;
  long long actions = 0;
  std::string plan;
  double packet_cost = 0.2;
  double receive_cost = 0.0;
  double action_cost = 0.8;
  std::string accounting = "protocol";
  std::string medium = "links";
  bool json = false;
};

// Residual energy per module: the file's, else --energy, else Table 4.1's E/μ for this μ (said in `note`, so that
// a generated design, which carries no energy, clusters as the README shows).
cl::ModuleState read_state(const mrs::graph::Design& design, const ClusterOptions& o, std::string& note) {
  cl::ModuleState state;
  const double table_energy = cl::roombots_budget(std::max<std::size_t>(design.module_count(), 1)).module_energy;
  std::size_t defaulted = 0;
  for (std::size_t i = 0; i < design.module_count(); ++i) {
    const auto& module = design.modules()[i];
    if (module.energy) {
      state.residual_energy.push_back(*module.energy);
    } else if (o.energy) {
      state.residual_energy.push_back(*o.energy);
    } else {
      state.residual_energy.push_back(table_energy);
      ++defaulted;
    }
  }
  if (defaulted > 0) {
    note = fmt::format(
        "{} module{} without energy start with {:g} units (Table 4.1's E/mu for mu = {}); pass --energy "
        "to choose",
        defaulted, defaulted == 1 ? "" : "s", table_energy, design.module_count());
  }
  state.actions.assign(design.module_count(), static_cast<std::uint32_t>(o.actions));
  if (!o.plan.empty()) {
#if defined(MRS_HAVE_PLANNING)
    const auto start = mrs::graph::Configuration::from_design(design, o.config);
    const auto plan = mrs::cli::read_checked_plan(o.plan, start, o.config);
    for (std::size_t i = 0; i < plan.actions.size() && i < state.actions.size(); ++i) {
      state.actions[i] = static_cast<std::uint32_t>(plan.actions[i]);
    }
#else
    throw mrs::InputError(o.plan, "", "this build of mrs has no planning layer to read plans");
#endif
  }
  return state;
}

nlohmann::ordered_json label(const mrs::graph::Design& d, cl::ModuleId id) {
  return mrs::graph::to_json(d.module(id).label);
}

nlohmann::ordered_json tree_links(const mrs::graph::Design& d, const cl::Tree& tree) {
  auto links = nlohmann::ordered_json::array();
  for (std::size_t k = 1; k < tree.members.size(); ++k)
    links.push_back({label(d, tree.members[k]), label(d, tree.parent[k])});
  return links;
}

nlohmann::ordered_json protocol_json(const cl::TransitionReport& r, std::size_t modules) {
  nlohmann::ordered_json out;
  out["protocol"] = cl::protocol_name(r.protocol);
  out["packets_sent"] = r.total_sent;
  out["packets_received"] = r.total_received;
  out["packets_per_module"] = static_cast<double>(r.total_sent) / static_cast<double>(modules);
  std::uint64_t setup = 0;
  nlohmann::ordered_json phases = nlohmann::ordered_json::object();
  for (std::size_t p = 0; p < cl::kPhaseCount; ++p) {
    const auto phase = static_cast<cl::Phase>(p);
    if (r.sent_by_phase[p] == 0) continue;
    phases[std::string(cl::phase_name(phase))] = r.sent_by_phase[p];
    if (cl::is_setup_phase(phase)) setup += r.sent_by_phase[p];
  }
  out["setup_packets"] = setup;
  out["coordination_packets"] = r.total_sent - setup;
  out["packets_by_phase"] = phases;
  out["actions"] = r.total_actions;
  out["energy_consumed"] = r.total_consumed;
  double before = 0, after = 0;
  for (std::size_t i = 0; i < r.energy_before.size(); ++i) {
    before += r.energy_before[i];
    after += r.energy_after[i];
  }
  out["energy_before"] = before;
  out["energy_after"] = after;
  out["overdraft"] = r.overdraft;
  out["depleted_modules"] = r.depleted_modules;
  return out;
}

// The command line of `mrs cluster` into `o`.
void add_cluster_options(CLI::App* sub, ClusterOptions& o) {
  sub->add_option("config", o.config, "the configuration (mrs-design-1 file, - for standard input)")->required();
  sub->add_option("--n", o.hops, "spatial correlation: modules within fewer than n hops are neighbours (>= 1)")
      ->capture_default_str()
      ->check(mrs::cli::integer_in(1, 1'000'000));
  sub->add_option("--N", o.neighbours, "neighbour threshold: a clique has |M_i| >= N (>= 1)")
      ->capture_default_str()
      ->check(mrs::cli::integer_in(1, 1'000'000'000));
  sub->add_option("--T", o.actions_threshold, "action threshold: a clique has A_i <= T (>= 0)")
      ->capture_default_str()
      ->check(mrs::cli::integer_in(0, 4'294'967'295));
  sub->add_option("--I", o.energy_threshold, "energy threshold: a clique has Er_i >= I (>= 0)")
      ->capture_default_str()
      ->check(mrs::cli::real_in(0, mrs::cli::kLargeReal));
  sub->add_option("--energy", o.energy, "residual energy of modules whose file entry has none")
      ->check(mrs::cli::real_in(0, mrs::cli::kLargeReal));
  sub->add_option("--actions", o.actions, "A_i of every module when no --plan is given")
      ->capture_default_str()
      ->check(mrs::cli::integer_in(0, 4'294'967'295));
  sub->add_option("--plan", o.plan,
                  "a plan JSON file for CONFIG (docs/design/formats.md) whose per-module actions give A_i");
  sub->add_option("--packet-cost", o.packet_cost, "energy per packet sent")
      ->capture_default_str()
      ->check(mrs::cli::real_in(0, 1e6));
  sub->add_option("--receive-cost", o.receive_cost, "energy per packet received")
      ->capture_default_str()
      ->check(mrs::cli::real_in(0, 1e6));
  sub->add_option("--action-cost", o.action_cost, "energy per action")
      ->capture_default_str()
      ->check(mrs::cli::real_in(0, 1e6));
  sub->add_option("--accounting", o.accounting,
                  "which packets are charged: protocol (every packet of a distributed implementation) or thesis "
                  "(cliques and clusters from the configuration: one root flood, joins, attaches, then the traffic)")
      ->capture_default_str()
      ->check(CLI::IsMember({"protocol", "thesis"}));
  sub->add_option("--medium", o.medium,
                  "links (a broadcast to k neighbours is k packets) or broadcast (one transmission)")
      ->capture_default_str()
      ->check(CLI::IsMember({"links", "broadcast"}));
  sub->add_flag("--json", o.json, "machine-readable output");
}

cl::RunParams run_params(const ClusterOptions& o) {
  cl::RunParams params;
  params.hops = o.hops;
  params.neighbour_threshold = o.neighbours;
  params.action_threshold = o.actions_threshold;
  params.energy_threshold = o.energy_threshold;
  params.energy.packet_sent = o.packet_cost;
  params.energy.packet_received = o.receive_cost;
  params.energy.action = o.action_cost;
  params.energy.accounting = o.accounting == "thesis" ? cl::Accounting::thesis : cl::Accounting::protocol;
  params.energy.medium = o.medium == "broadcast" ? cl::Medium::broadcast : cl::Medium::links;
  return params;
}

// One RUN on a configuration (checked) and one simulated transition for RUN, VP and the centralised baseline.
struct ClusterReport {
  cl::RunParams params;
  std::string energy_note;
  cl::RunResult result;
  cl::TransitionReport run;
  cl::TransitionReport vp;
  cl::TransitionReport central;
};

ClusterReport run_cluster(const mrs::graph::Design& design, const ClusterOptions& o) {
  ClusterReport report;
  report.params = run_params(o);
  const cl::RunParams& params = report.params;
  cl::validate(
      design, params,
      {std::vector<double>(design.module_count(), 0.0), std::vector<std::uint32_t>(design.module_count(), 0), {}},
      mrs::source_name(o.config));
  const cl::ModuleState state = read_state(design, o, report.energy_note);
  cl::validate(design, params, state, mrs::source_name(o.config));
  report.run = cl::simulate_run(design, params, state, &report.result);
  const auto problem = cl::verify(design, report.result, state);
  if (problem) throw std::logic_error("RUN produced clusters the checker rejects: " + *problem);
  report.vp = cl::simulate_vp(design, params.energy, state);
  report.central = cl::simulate_centralised(design, params.energy, state);
  return report;
}

// What `--json` prints.
nlohmann::ordered_json report_json(const mrs::graph::Design& design, const ClusterReport& report) {
  const std::size_t n = design.module_count();
  const cl::RunParams& params = report.params;
  const cl::RunResult& result = report.result;
  nlohmann::ordered_json out;
  out["name"] = design.name();
  out["modules"] = n;
  out["params"] = {{"n", params.hops},
                   {"N", params.neighbour_threshold},
                   {"T", params.action_threshold},
                   {"I", params.energy_threshold},
                   {"packet_cost", params.energy.packet_sent},
                   {"receive_cost", params.energy.packet_received},
                   {"action_cost", params.energy.action},
                   {"accounting", cl::accounting_name(params.energy.accounting)},
                   {"medium", cl::medium_name(params.energy.medium)}};
  auto cliques = nlohmann::ordered_json::array();
  for (const auto q : result.cliques) cliques.push_back(label(design, q));
  out["cliques"] = cliques;
  out["fallback"] = result.fallback;
  out["note"] = result.note;
  out["energy_note"] = report.energy_note;
  auto clusters = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < result.cliques.size(); ++k) {
    auto members = nlohmann::ordered_json::array();
    for (const auto m : result.intra_trees[k].members) members.push_back(label(design, m));
    clusters.push_back({{"clique", label(design, result.cliques[k])},
                        {"modules", members},
                        {"tree", tree_links(design, result.intra_trees[k])}});
  }
  out["clusters"] = clusters;
  out["inter_tree"] = {{"root", label(design, result.inter_tree.root)},
                       {"links", tree_links(design, result.inter_tree)}};
  auto counts = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < n; ++i)
    counts.push_back({label(design, cl::ModuleId{static_cast<std::uint32_t>(i)}), result.neighbour_counts[i]});
  out["neighbour_counts"] = counts;
  out["verified"] = true;  // checked above by proofs::check_clusters
  out["transition"] = {protocol_json(report.run, n), protocol_json(report.vp, n), protocol_json(report.central, n)};
  return out;
}

// The text view: the clusters (the first few) and one line per protocol.
void print_report(const mrs::graph::Design& design, const ClusterReport& report) {
  const std::size_t n = design.module_count();
  const cl::RunParams& params = report.params;
  const cl::RunResult& result = report.result;
  fmt::print("RUN on '{}' ({} modules, {} links): n = {}, N = {}, T = {}, I = {}\n", design.name(), n,
             design.link_count(), params.hops, params.neighbour_threshold, params.action_threshold,
             params.energy_threshold);
  if (!report.energy_note.empty()) fmt::print("energy      {}\n", report.energy_note);
  if (result.fallback) fmt::print("note        {}\n", result.note);
  fmt::print("cliques     {} ({:.1f} % of the modules)\n", result.cliques.size(),
             100.0 * static_cast<double>(result.cliques.size()) / static_cast<double>(n));
  constexpr std::size_t kShown = 20;  // the text view stays readable on large designs; --json has everything
  for (std::size_t k = 0; k < result.cliques.size() && k < kShown; ++k) {
    std::string members;
    for (const auto m : result.intra_trees[k].members)
      members += (members.empty() ? "" : " ") + design.module(m).label.to_string();
    fmt::print("  clique {:<6} cluster of {:>4}: {}\n", design.module(result.cliques[k]).label.to_string(),
               result.intra_trees[k].members.size(), members);
  }
  if (result.cliques.size() > kShown)
    fmt::print("  ... {} more clusters (see --json)\n", result.cliques.size() - kShown);
  fmt::print("inter tree  root {}, {} members (cliques and relays)\n",
             design.module(result.inter_tree.root).label.to_string(), result.inter_tree.members.size());
  fmt::print("verified    yes (proofs::check_clusters: partition, nearest clique, spanning trees, hop depths)\n");
  fmt::print("one transition ({} actions in total; accounting {}, medium {}):\n", report.run.total_actions,
             cl::accounting_name(params.energy.accounting), cl::medium_name(params.energy.medium));
  fmt::print("  {:<12} {:>9} {:>10} {:>9} {:>12} {:>12}\n", "protocol", "packets", "per module", "setup", "consumed",
             "residual");
  for (const auto* r : {&report.run, &report.vp, &report.central}) {
    const auto j = protocol_json(*r, n);
    fmt::print("  {:<12} {:>9} {:>10.2f} {:>9} {:>12.1f} {:>12.1f}\n", std::string(cl::protocol_name(r->protocol)),
               r->total_sent, j["packets_per_module"].get<double>(), j["setup_packets"].get<std::uint64_t>(),
               r->total_consumed, j["energy_after"].get<double>());
  }
}

const mrs::cli::CommandRegistrar kCluster{
    "cluster", 60, [](CLI::App& app) {
      auto o = std::make_shared<ClusterOptions>();
      auto* sub =
          app.add_subcommand("cluster",
                             "RUN (thesis ch. 4): cliques, clusters, inter- and intra-cluster trees of a "
                             "configuration, and one simulated transition for RUN, VP and a centralised planner");
      add_cluster_options(sub, *o);
      return mrs::cli::Handler{[o] {
        const mrs::graph::Design design = mrs::graph::read_design(o->config);
        const ClusterReport report = run_cluster(design, *o);
        if (o->json) {
          std::cout << report_json(design, report).dump(2) << '\n';
          return 0;
        }
        print_report(design, report);
        return 0;
      }};
    }};

}  // namespace

#endif  // MRS_HAVE_CLUSTERING
