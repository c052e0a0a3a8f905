// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/clustering/scenario.hpp"

#include <cmath>
#include <fmt/format.h>

#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"

namespace mrs::clustering {

ScenarioResult run_scenario(std::span<const ScenarioTransition> transitions, const ScenarioParams& params) {
  ScenarioResult result;
  result.params = params;
  if (transitions.empty()) return result;
  if (!std::isfinite(params.module_energy) || params.module_energy < 0.0) {
    throw InputError("scenario", "module_energy",
                     fmt::format("expected a finite non-negative energy, got {}", params.module_energy));
  }
  const std::size_t n = transitions.front().start.module_count();
  result.modules = n;
  std::vector<double> run_energy(n, params.module_energy);
  std::vector<double> vp_energy = run_energy;
  std::vector<double> central_energy = run_energy;
  std::vector<double> packet_energy;  // empty: Ep_i = 0 before the first transition
  for (std::size_t t = 0; t < transitions.size(); ++t) {
    const ScenarioTransition& tr = transitions[t];
    if (tr.start.module_count() != n) {
      throw InputError("scenario", fmt::format("transitions[{}]", t),
                       fmt::format("expected {} modules, got {}", n, tr.start.module_count()));
    }
    ScenarioRow row;
    row.index = t + 1;
    row.from = tr.from;
    row.to = tr.to;
    RunResult structure;
    row.run = simulate_run(tr.start, params.run, {run_energy, tr.actions, packet_energy}, &structure, params.commands);
    row.cliques = structure.cliques.size();
    row.fallback = structure.fallback;
    row.vp = simulate_vp(tr.start, params.run.energy, {vp_energy, tr.actions, {}}, params.commands);
    row.centralised =
        simulate_centralised(tr.start, params.run.energy, {central_energy, tr.actions, {}}, params.commands);
    run_energy = row.run.energy_after;
    vp_energy = row.vp.energy_after;
    central_energy = row.centralised.energy_after;
    packet_energy.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      packet_energy[i] = params.run.energy.cost(row.run.sent[i], row.run.received[i], 0);
    }
    result.rows.push_back(std::move(row));
  }
  return result;
}

RoombotsBudget roombots_budget(std::size_t modules) {
  MRS_ASSERT(modules >= 1, "at least one module");
  RoombotsBudget b;
  const double mu = static_cast<double>(modules);
  if (modules == 30 || modules == 50 || modules == 100) {
    b.total_energy = modules == 30 ? 600.0 : modules == 50 ? 1200.0 : 2800.0;
    b.module_energy = b.total_energy / mu;
    b.from_table = true;
  } else {
    // Between the table's points E_Mi is linear in μ (20 at 30, 24 at 50, 28 at 100); outside, the nearest.
    if (mu <= 30.0) {
      b.module_energy = 20.0;
    } else if (mu <= 50.0) {
      b.module_energy = 20.0 + (mu - 30.0) * 4.0 / 20.0;
    } else if (mu <= 100.0) {
      b.module_energy = 24.0 + (mu - 50.0) * 4.0 / 50.0;
    } else {
      b.module_energy = 28.0;
    }
    b.total_energy = b.module_energy * mu;
  }
  b.energy_threshold = b.module_energy / 2.0;
  return b;
}

}  // namespace mrs::clustering
