// SPDX-License-Identifier: BSD-3-Clause
// End-to-end tests of the system controller (docs/design/controller.md): a short mission whose recorded plans and
// witnesses are re-checked here by proofs/, the energy and storage invariants over whole missions, and the energy stop.
//
// plan() and decide() already gate every plan and witness through proofs/ on their own inputs; the re-checks here
// test what those gates cannot: that the controller recorded the plan and witness it acted on, against the start
// configuration it recorded, and that the end configuration and the actions it charged are that plan's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mrs/controller/mission.hpp"
#include "mrs/core/error.hpp"
#include "mrs/decision/scenario.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/planning/plan.hpp"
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

// The goal morphology as the catalogue builds it (unplaced): what plan() and decide() were given.
Configuration goal_shape(const std::string& name, std::size_t modules) {
  return Configuration::from_design(mrs::graph::make_design(name, modules));
}

// The transition's recorded plan takes its recorded start to its recorded end, is accepted by proofs::check_plan
// against the goal morphology, and its per-module moves are the actions charged.
void expect_plan_recorded(const controller::TransitionRecord& t, std::size_t modules) {
  const Configuration goal = goal_shape(t.to, modules);
  if (t.formed_by_embedding || t.fewer) {
    // No placed goal to reach cell for cell: the recorded witness embeds the morphology in the recorded end, and the
    // moves replayed on the start give that end.
    ASSERT_TRUE(t.target_witness.has_value()) << t.from << " -> " << t.to;
    const mrs::proofs::CheckResult w = mrs::proofs::check_embedding(goal.design(), t.end.design(), *t.target_witness);
    EXPECT_TRUE(w.ok) << t.from << " -> " << t.to << ": " << w.reason;
    const mrs::proofs::PlanCheckResult check =
        mrs::proofs::check_plan(t.start, t.end, mrs::planning::to_steps(t.plan), t.plan.actions);
    EXPECT_TRUE(check.ok) << t.from << " -> " << t.to << ": " << check.reason;
    if (t.formed_by_embedding) {
      EXPECT_TRUE(t.plan.moves.empty());
    }
    EXPECT_EQ(t.moves, t.plan.moves.size());
    return;
  }
  const mrs::proofs::PlanCheckResult check = mrs::proofs::check_plan(t.start, goal, t.plan.placement, t.plan.assignment,
                                                                     mrs::planning::to_steps(t.plan), t.plan.actions);
  EXPECT_TRUE(check.ok) << t.from << " -> " << t.to << ": " << check.reason;
  EXPECT_EQ(t.moves, t.plan.moves.size());
  ASSERT_EQ(t.module_actions.size(), t.plan.actions.size());
  for (std::size_t i = 0; i < t.plan.actions.size(); ++i) EXPECT_EQ(t.module_actions[i], t.plan.actions[i]) << i;
  // Replaying the moves on the recorded start gives the recorded end, module by module (labels kept).
  std::vector<mrs::graph::Cell> where = t.start.cells();
  for (const mrs::planning::Move& m : t.plan.moves) {
    ASSERT_EQ(where[m.module.index()], m.from);
    where[m.module.index()] = m.to;
  }
  ASSERT_EQ(t.end.module_count(), where.size());
  for (std::size_t i = 0; i < where.size(); ++i) {
    const mrs::graph::ModuleId id{static_cast<std::uint32_t>(i)};
    EXPECT_EQ(t.end.cell(id), where[i]) << "module " << i;
    EXPECT_EQ(t.end.design().module(id).label, t.start.design().module(id).label);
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
  std::size_t yes = 0;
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
    expect_plan_recorded(t, 30);
    if (t.embedding_answer == mrs::embedding::Answer::yes) {
      ++yes;
      EXPECT_TRUE(t.embedding_checked);
      ASSERT_TRUE(t.witness.has_value());
      EXPECT_TRUE(mrs::proofs::check_embedding(goal_shape(t.to, 30).design(), t.start.design(), *t.witness).ok);
    } else {
      EXPECT_FALSE(t.witness.has_value());
    }
  }
  EXPECT_EQ(transitions, 2U);
  // Each certificate counted once, at its first check: a plan and a cluster structure per transition, a witness
  // per yes.
  EXPECT_EQ(r.certificates_checked, 2 * transitions + yes);
  expect_energy_invariants(r, b.params);
}

TEST(Mission, AYesEmbeddingIsReportedWithACheckedWitness) {
  // The 30-module cane holds a Hamiltonian path whose functions cover the 30-module chain's, so the chain is a
  // spanning subgraph of the cane (every cane module the image of a chain module, every chain link a cane link):
  // the transition cane -> chain asks a question whose answer is yes.
  controller::BuiltinMission b = short_roombots();
  b.mission.script = {"cane", "chain"};
  b.mission.initial_morphology = "cane";
  const controller::MissionResult r = controller::run_mission(b.mission, b.params);
  ASSERT_EQ(r.periods.size(), 2U);
  ASSERT_TRUE(r.periods[1].transition.has_value());
  const controller::TransitionRecord& t = *r.periods[1].transition;
  EXPECT_TRUE(t.embedding_asked);
  ASSERT_EQ(t.embedding_answer, mrs::embedding::Answer::yes) << t.embedding_note;
  EXPECT_TRUE(t.embedding_checked);
  ASSERT_TRUE(t.witness.has_value());
  const mrs::graph::Design chain = goal_shape("chain", 30).design();
  const mrs::proofs::CheckResult check = mrs::proofs::check_embedding(chain, t.start.design(), *t.witness);
  EXPECT_TRUE(check.ok) << check.reason;
  EXPECT_EQ(t.witness->image.size(), chain.module_count());
  expect_plan_recorded(t, 30);
  EXPECT_TRUE(r.verified) << r.note;
  EXPECT_EQ(r.certificates_checked, 3U);  // the witness, the (empty) plan, the clusters
}

TEST(Mission, AMorphologyThatAlreadyEmbedsIsFormedWithoutMovingAndChargesOnlyCommunication) {
  controller::BuiltinMission b = short_roombots();
  b.mission.script = {"cane", "chain"};
  b.mission.initial_morphology = "cane";
  const controller::MissionResult r = controller::run_mission(b.mission, b.params);
  ASSERT_EQ(r.status, controller::MissionStatus::completed) << r.note;
  ASSERT_TRUE(r.periods[1].transition.has_value());
  const controller::TransitionRecord& t = *r.periods[1].transition;
  ASSERT_EQ(t.embedding_answer, mrs::embedding::Answer::yes) << t.embedding_note;
  EXPECT_TRUE(t.formed_by_embedding);
  EXPECT_TRUE(t.executed);
  EXPECT_EQ(t.moves, 0U);
  EXPECT_EQ(t.actions, 0U);
  EXPECT_EQ(t.assignment, "embedding");
  EXPECT_EQ(r.periods[1].morphology, "chain");
  // Only RUN's packets are paid for, and they are paid for.
  EXPECT_GT(t.packets, 0U);
  EXPECT_NEAR(t.energy_consumed, b.params.run.energy.packet_sent * static_cast<double>(t.packets), 1e-9);
  for (const std::uint64_t a : t.module_actions) EXPECT_EQ(a, 0U);
  EXPECT_EQ(t.end.cells(), t.start.cells());
  EXPECT_EQ(r.final_configuration.cells(), t.start.cells());
  EXPECT_EQ(controller::format_period(r.periods[1]).find("formed in place") == std::string::npos, false);
  expect_energy_invariants(r, b.params);
}

TEST(Mission, WithFormingOffAYesStillPlansTheMovesWithTheWitnessAsAssignment) {
  controller::BuiltinMission b = short_roombots();
  b.mission.script = {"cane", "chain"};
  b.mission.initial_morphology = "cane";
  b.params.form_when_embedded = false;
  b.params.plan.assignment = mrs::planning::Assignment::embedding;
  const controller::MissionResult r = controller::run_mission(b.mission, b.params);
  ASSERT_EQ(r.status, controller::MissionStatus::completed) << r.note;
  const controller::TransitionRecord& t = *r.periods[1].transition;
  EXPECT_FALSE(t.formed_by_embedding);
  EXPECT_EQ(t.assignment, "embedding");  // the witness reached plan() as data
  expect_plan_recorded(t, 30);
}

TEST(Mission, ARobotLargerThanItsMorphologiesFormsEachInsideItself) {
  controller::BuiltinMission b = short_roombots();
  b.mission.robot_modules = 100;
  b.mission.script = {"chair", "table", "cane"};
  const controller::MissionResult r = controller::run_mission(b.mission, b.params);
  ASSERT_EQ(r.status, controller::MissionStatus::completed) << r.note;
  EXPECT_TRUE(r.verified) << (r.failures.empty() ? "" : r.failures.front());
  EXPECT_EQ(r.final_configuration.module_count(), 100U);
  std::size_t transitions = 0;
  for (const controller::PeriodRecord& p : r.periods) {
    if (!p.transition) continue;
    ++transitions;
    const controller::TransitionRecord& t = *p.transition;
    EXPECT_TRUE(t.fewer || t.formed_by_embedding);
    EXPECT_TRUE(t.executed);
    EXPECT_EQ(t.start.module_count(), 100U);
    EXPECT_EQ(t.end.module_count(), 100U);
    EXPECT_GE(t.moves, t.lower_bound);
    EXPECT_EQ(t.actions, t.moves);
    expect_plan_recorded(t, 30);
  }
  EXPECT_EQ(transitions, 2U);
  expect_energy_invariants(r, b.params);
}

TEST(Mission, ARobotSmallerThanItsMorphologiesIsAnInputError) {
  controller::BuiltinMission b = short_roombots();
  b.mission.robot_modules = 20;
  EXPECT_THROW((void)controller::run_mission(b.mission, b.params), mrs::InputError);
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
  // The expected decisions follow from docs/design/decision.md alone. Fig. 3.3's edges: temperature 16.4 18.0 19.6 |
  // 21.2 22.8 24.4, humidity 25.3 28.6 31.9 | 35.2 38.5 41.8, salinity 34.1 34.3 34.5 | 34.6 34.8 34.9 (normal between
  // the middle edges; one band further out scores 1, the next 2). Events in the detector order (temperature, salinity,
  // humidity): boat [1,2,1], wheel [1,0,1], snake [0,0,1]. Period 0: (20.5, 29.0, 34.55) scores temperature 0, humidity
  // 1 (28.6..31.9), salinity 0: every reading the same, so each membership is 1 on one score and G(E) = min_k exp(-(s_k
  // - E_k)²): boat e^-4, wheel e^-1, snake 1 -> snake. Period 1: (21.5, 29.0, 34.85) scores temperature 1 (21.2..22.8),
  // humidity 1, salinity 2 (34.8..34.9): boat 1, wheel e^-4, snake e^-4 -> boat.
  const mrs::decision::DecisionConfig config = mrs::decision::thesis_config(0.5);
  std::string csv = "temperature,humidity,salinity\n";
  for (int t = 0; t < 100; ++t) csv += "20.5,29.0,34.55\n";
  for (int t = 0; t < 100; ++t) csv += "21.5,29.0,34.85\n";
  controller::BuiltinMission b = controller::builtin_mission("sensing", 30);
  b.mission.sensing = controller::sensing_from_csv(csv, "test.csv", config);
  b.mission.initial_morphology = "wheel";
  b.params.module_energy = 1000.0;
  const controller::MissionResult r = controller::run_mission(b.mission, b.params);
  ASSERT_EQ(r.periods.size(), 2U);
  EXPECT_EQ(r.periods[0].stored, 1U);
  EXPECT_EQ(r.periods[0].weight_sum, 100U);
  const double e1 = std::exp(-1.0);
  const double e4 = std::exp(-4.0);
  ASSERT_TRUE(r.periods[0].decision.has_value());
  EXPECT_EQ(*r.periods[0].decision, 2U);
  ASSERT_EQ(r.periods[0].strengths.size(), 3U);
  EXPECT_NEAR(r.periods[0].strengths[0], e4, 1e-12);
  EXPECT_NEAR(r.periods[0].strengths[1], e1, 1e-12);
  EXPECT_NEAR(r.periods[0].strengths[2], 1.0, 1e-12);
  ASSERT_TRUE(r.periods[1].decision.has_value());
  EXPECT_EQ(*r.periods[1].decision, 0U);
  ASSERT_EQ(r.periods[1].strengths.size(), 3U);
  EXPECT_NEAR(r.periods[1].strengths[0], 1.0, 1e-12);
  EXPECT_NEAR(r.periods[1].strengths[1], e4, 1e-12);
  EXPECT_NEAR(r.periods[1].strengths[2], e4, 1e-12);
  // The decisions drive the robot: wheel -> snake -> boat.
  ASSERT_EQ(r.status, controller::MissionStatus::completed) << r.note;
  EXPECT_EQ(r.periods[0].morphology, "snake");
  EXPECT_EQ(r.periods[1].morphology, "boat");
  ASSERT_TRUE(r.periods[0].transition.has_value());
  EXPECT_EQ(r.periods[0].transition->to, "snake");
  EXPECT_TRUE(r.verified);
}

}  // namespace
