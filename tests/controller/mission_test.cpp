// End-to-end tests of the system controller (SPEC §6): a short mission with every certificate re-checked here by
// proofs/, the energy and storage invariants over whole missions, and the energy stop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mrs/controller/mission.hpp"
#include "mrs/core/error.hpp"
#include "mrs/decision/scenario.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/proofs/cluster_checker.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/proofs/plan_checker.hpp"

namespace {

namespace controller = mrs::controller;
using mrs::graph::Configuration;

// A short scripted Roombots mission at 30 modules: chair -> table -> chair.
controller::BuiltinMission short_roombots() {
  controller::BuiltinMission b = controller::builtin_mission("roombots", 30);
  b.mission.script = {"chair", "table", "chair"};
  b.params.module_energy = 1000.0;  // plenty: the energy stop has its own tests
  return b;
}

// Per module, consumed = 0.2·sent + 0.8·actions exactly, residual never rises and never goes negative.
void expect_energy_invariants(const controller::MissionResult& r, const controller::MissionParams& params) {
  std::vector<double> residual = r.initial_energy;
  double previous_total = std::accumulate(residual.begin(), residual.end(), 0.0);
  for (const controller::PeriodRecord& p : r.periods) {
    if (p.transition && p.transition->executed) {
      const controller::TransitionRecord& t = *p.transition;
      ASSERT_EQ(t.module_consumed.size(), residual.size());
      for (std::size_t i = 0; i < residual.size(); ++i) {
        const double expected = params.run.energy.packet_sent * static_cast<double>(t.module_sent[i]) +
                                params.run.energy.action * static_cast<double>(t.module_actions[i]);
        EXPECT_EQ(t.module_consumed[i], expected) << "module " << r.labels[i] << " period " << p.index;
        const double after = residual[i] - t.module_consumed[i];
        EXPECT_GE(after, -1e-9) << "module " << r.labels[i] << " period " << p.index;
        residual[i] = std::max(0.0, after);
      }
    }
    EXPECT_GE(p.residual_min, 0.0);
    EXPECT_LE(p.residual_total, previous_total + 1e-9);
    EXPECT_NEAR(p.residual_total, std::accumulate(residual.begin(), residual.end(), 0.0), 1e-9);
    previous_total = p.residual_total;
  }
  ASSERT_EQ(r.residual_energy.size(), residual.size());
  for (std::size_t i = 0; i < residual.size(); ++i) {
    EXPECT_NEAR(r.residual_energy[i], residual[i], 1e-9);
    EXPECT_GE(r.residual_energy[i], 0.0);
  }
}

// Residual energy never rises from one period to the next, per module, as reported.
void expect_monotone(const controller::MissionResult& r) {
  double previous_min = *std::min_element(r.initial_energy.begin(), r.initial_energy.end());
  for (const controller::PeriodRecord& p : r.periods) {
    EXPECT_LE(p.residual_min, previous_min + 1e-12);
    previous_min = p.residual_min;
  }
}

TEST(Mission, AShortMissionHasEveryCertificateChecked) {
  const controller::BuiltinMission b = short_roombots();
  const controller::MissionResult r = controller::run_mission(b.mission, b.params);
  ASSERT_EQ(r.status, controller::MissionStatus::completed) << r.note;
  EXPECT_TRUE(r.verified);
  EXPECT_TRUE(r.failures.empty());
  ASSERT_EQ(r.periods.size(), 3U);
  EXPECT_FALSE(r.periods[0].transition.has_value());
  std::size_t transitions = 0;
  for (const controller::PeriodRecord& p : r.periods) {
    if (!p.transition) continue;
    ++transitions;
    const controller::TransitionRecord& t = *p.transition;
    EXPECT_TRUE(t.executed);
    EXPECT_TRUE(t.plan_checked);
    EXPECT_TRUE(t.clusters_checked);
    EXPECT_GE(t.moves, t.lower_bound);
    EXPECT_EQ(t.actions, t.moves);
    EXPECT_GT(t.packets, 0U);
    EXPECT_GE(t.cliques, 1U);
    EXPECT_EQ(t.start.module_count(), 30U);
    EXPECT_EQ(t.end.module_count(), 30U);
    if (t.embedding_answer == mrs::embedding::Answer::yes) {
      EXPECT_TRUE(t.embedding_checked);
    }
  }
  EXPECT_EQ(transitions, 2U);
  EXPECT_GE(r.certificates_checked, 2 * transitions);
  expect_energy_invariants(r, b.params);
}

TEST(Mission, AYesEmbeddingIsReportedWithACheckedWitness) {
  // chain -> snake shapes of the sensing scenario are paths; the goal's design (same modules) must embed in a
  // configuration that holds a Hamiltonian path, so at least the answer must never be an unchecked yes.
  controller::BuiltinMission b = short_roombots();
  b.mission.script = {"snake", "boat"};
  b.mission.initial_morphology = "snake";
  const controller::MissionResult r = controller::run_mission(b.mission, b.params);
  ASSERT_EQ(r.periods.size(), 2U);
  ASSERT_TRUE(r.periods[1].transition.has_value());
  const controller::TransitionRecord& t = *r.periods[1].transition;
  EXPECT_TRUE(t.embedding_asked);
  EXPECT_EQ(t.embedding_checked, t.embedding_answer == mrs::embedding::Answer::yes);
  EXPECT_TRUE(r.verified);
}

TEST(Mission, TheSensingMissionKeepsTheStorageInvariantsEveryPeriod) {
  controller::BuiltinMission b = controller::builtin_mission("sensing", 30);
  b.params.module_energy = 1000.0;
  const controller::MissionResult r = controller::run_mission(b.mission, b.params);
  EXPECT_TRUE(r.verified) << (r.failures.empty() ? "" : r.failures.front());
  EXPECT_EQ(r.status, controller::MissionStatus::completed) << r.note;
  ASSERT_EQ(r.periods.size(), 10U);
  for (const controller::PeriodRecord& p : r.periods) {
    EXPECT_EQ(p.readings, 100U);
    EXPECT_EQ(p.weight_sum, p.readings);
    EXPECT_GE(p.stored, 1U);
    EXPECT_LE(p.stored, p.readings);
    ASSERT_TRUE(p.decision.has_value());
    ASSERT_EQ(p.strengths.size(), 3U);
    // The decision is the strongest event (ties to the lowest index).
    const auto best = std::max_element(p.strengths.begin(), p.strengths.end()) - p.strengths.begin();
    EXPECT_EQ(*p.decision, static_cast<std::size_t>(best));
    EXPECT_EQ(std::accumulate(p.event_votes.begin(), p.event_votes.end(), std::uint64_t{0}), p.readings);
    EXPECT_LE(p.bits.thesis, p.bits.raw);
    const std::string wanted = b.mission.sensing->config.events[*p.decision].morphology;
    if (r.status == controller::MissionStatus::completed) {
      EXPECT_EQ(p.morphology, wanted);
    }
  }
  expect_energy_invariants(r, b.params);
}

TEST(Mission, TheRoombotsMissionKeepsTheEnergyInvariantsAcrossAllTransitions) {
  const controller::BuiltinMission b = controller::builtin_mission("roombots", 30);
  const controller::MissionResult r = controller::run_mission(b.mission, b.params);
  EXPECT_TRUE(r.verified) << (r.failures.empty() ? "" : r.failures.front());
  EXPECT_NE(r.status, controller::MissionStatus::failed) << r.note;
  expect_energy_invariants(r, b.params);
  expect_monotone(r);
}

TEST(Mission, AModuleShortOfEnergyStopsTheMissionAtItsPeriodBeforeAnythingIsCharged) {
  controller::BuiltinMission b = short_roombots();
  b.params.module_energy = 1000.0;
  b.params.energy_overrides = {{"7", 0.1}};  // every module sends at least one beacon (0.2) per transition
  const controller::MissionResult r = controller::run_mission(b.mission, b.params);
  ASSERT_EQ(r.status, controller::MissionStatus::energy_exhausted);
  ASSERT_TRUE(r.stopped_module.has_value());
  EXPECT_EQ(*r.stopped_module, "7");
  ASSERT_TRUE(r.stopped_period.has_value());
  EXPECT_EQ(*r.stopped_period, 1U);
  EXPECT_EQ(r.modules_in_deficit, 1U);
  ASSERT_EQ(r.periods.size(), 2U);
  ASSERT_TRUE(r.periods[1].transition.has_value());
  EXPECT_FALSE(r.periods[1].transition->executed);
  EXPECT_EQ(r.residual_energy, r.initial_energy);  // nothing was charged
  EXPECT_EQ(r.periods[1].morphology, "chair");
  EXPECT_NE(r.note.find("module 7"), std::string::npos);
  expect_energy_invariants(r, b.params);
}

TEST(Mission, WhenEveryModuleIsShortTheLowestLabelIsNamed) {
  controller::BuiltinMission b = short_roombots();
  b.params.module_energy = 0.1;
  const controller::MissionResult r = controller::run_mission(b.mission, b.params);
  ASSERT_EQ(r.status, controller::MissionStatus::energy_exhausted);
  EXPECT_EQ(r.stopped_module, std::optional<std::string>{"0"});
  EXPECT_EQ(r.stopped_period, std::optional<std::size_t>{1});
  EXPECT_EQ(r.modules_in_deficit, 30U);
  for (const double e : r.residual_energy) EXPECT_EQ(e, 0.1);
}

TEST(Mission, EnergyEnoughForTheFirstTransitionOnlyStopsAtTheSecond) {
  // With equal energies and I = 0, RUN's structure does not depend on how much energy there is (cliques by
  // |M_i| and A_i, ties by label; Algorithm 5's costs all scale by 1/E). So a rich run tells what each module
  // spends in the first transition; giving every module exactly the largest of those lets the first transition
  // run and leaves the heaviest module(s) at 0, which then cannot send even one beacon in the second.
  controller::BuiltinMission b = short_roombots();
  b.params.run.energy_threshold = 0.0;
  b.params.module_energy = 1000.0;
  const controller::MissionResult rich = controller::run_mission(b.mission, b.params);
  ASSERT_EQ(rich.status, controller::MissionStatus::completed);
  const controller::TransitionRecord& first = *rich.periods[1].transition;
  b.params.module_energy = *std::max_element(first.module_consumed.begin(), first.module_consumed.end());
  const controller::MissionResult r = controller::run_mission(b.mission, b.params);
  ASSERT_EQ(r.status, controller::MissionStatus::energy_exhausted) << r.note;
  EXPECT_EQ(r.stopped_period, std::optional<std::size_t>{2});
  ASSERT_EQ(r.periods.size(), 3U);
  ASSERT_TRUE(r.periods[1].transition.has_value());
  EXPECT_TRUE(r.periods[1].transition->executed);
  EXPECT_EQ(r.periods[1].transition->module_consumed, first.module_consumed);
  EXPECT_EQ(r.periods[1].residual_min, 0.0);
  // The named module is the lowest label among those whose demand exceeds what they have left.
  const controller::TransitionRecord& second = *r.periods[2].transition;
  EXPECT_FALSE(second.executed);
  std::optional<unsigned long> lowest;
  std::size_t short_modules = 0;
  for (std::size_t i = 0; i < r.labels.size(); ++i) {
    if (second.module_consumed[i] > r.residual_energy[i] + 1e-9) {
      ++short_modules;
      const unsigned long label = std::stoul(r.labels[i]);
      if (!lowest || label < *lowest) lowest = label;
    }
  }
  ASSERT_TRUE(lowest.has_value());
  EXPECT_EQ(r.stopped_module, std::optional<std::string>{std::to_string(*lowest)});
  EXPECT_EQ(r.modules_in_deficit, short_modules);
  expect_energy_invariants(r, b.params);
  expect_monotone(r);
}

TEST(Mission, BadMissionsAreInputErrors) {
  controller::BuiltinMission b = short_roombots();
  b.mission.script = {"chair", "sofa"};
  EXPECT_THROW((void)controller::run_mission(b.mission, b.params), mrs::InputError);
  b = short_roombots();
  b.params.module_energy = -1;
  EXPECT_THROW((void)controller::run_mission(b.mission, b.params), mrs::InputError);
  b = short_roombots();
  b.params.energy_overrides = {{"no-such-module", 1.0}};
  EXPECT_THROW((void)controller::run_mission(b.mission, b.params), mrs::InputError);
  b = short_roombots();
  b.mission.script.clear();
  EXPECT_THROW((void)controller::run_mission(b.mission, b.params), mrs::InputError);
  EXPECT_THROW((void)controller::builtin_mission("mars-rover"), mrs::InputError);
}

TEST(Mission, ReadingsFromCsvDriveTheDecisions) {
  const mrs::decision::DecisionConfig config = mrs::decision::thesis_config(0.5);
  // 200 slots: a normal first period (every score 0 but salinity 1: E3 snake) and a hot, dry second one.
  std::string csv = "temperature,humidity,salinity\n";
  for (int t = 0; t < 100; ++t) csv += "20.5,33.0,34.55\n";
  for (int t = 0; t < 100; ++t) csv += "23.0,29.0,34.55\n";
  controller::BuiltinMission b = controller::builtin_mission("sensing", 30);
  b.mission.sensing = controller::sensing_from_csv(csv, "test.csv", config);
  b.mission.initial_morphology = "boat";
  const controller::MissionResult r = controller::run_mission(b.mission, b.params);
  ASSERT_EQ(r.periods.size(), 2U);
  EXPECT_EQ(r.periods[0].stored, 1U);
  EXPECT_EQ(r.periods[0].weight_sum, 100U);
  ASSERT_TRUE(r.periods[0].decision.has_value());
  EXPECT_TRUE(r.verified);
}

}  // namespace
