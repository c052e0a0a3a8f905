// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The system controller (docs/design/controller.md, the thesis' whole loop). One call, run_mission(), runs a mission
/// period by period:
///
///   readings -> storage reduction (Algorithm 1) -> event decisions per slot (Algorithm 2) and the periodic
///   decision (Algorithm 3) -> if the morphology changes: embedding of the new morphology's design into the
///   current configuration (reported, its witness checked) and the goal assignment -> a plan (checked by the
///   proofs plan checker) -> RUN clusters and trees (checked by the cluster checker) -> packets, actions and
///   energy charged per module -> next period.
///
/// A mission is driven either by sensing (a reading stream and a decision config: the periodic decision's event
/// names the morphology) or by a script (one morphology per period) where the thesis has no sensing for the
/// scenario (Roombots, M-TRAN). Energy is charged only for a transition that every module can afford: a module
/// whose residual energy would go below zero stops the mission cleanly before anything is charged, and the
/// result names that module (its label) and the period. Residual energy therefore never rises and is never
/// negative, and per module consumed = packet_sent·sent + action·actions exactly (0.2 and 0.8 by default;
/// receiving is not charged, as in the thesis).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mrs/clustering/run.hpp"
#include "mrs/decision/pipeline.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/graph/configuration.hpp"
#include "mrs/planning/plan.hpp"

namespace mrs::controller {

/// Sensing input of a mission: a decision config and its reading stream (columns in the config's detector
/// order, e.g. after decision::align_to_config). Each event of the config names a catalogue morphology.
struct SensingSource {
  decision::DecisionConfig config;
  decision::Readings readings;
};

/// What a mission is: the robot, how many modules, where it starts and what drives its transitions.
struct Mission {
  std::string name;          ///< e.g. "sensing"
  std::string description;   ///< one line for reports
  std::size_t modules = 30;  ///< μ: module count of every morphology (catalogue range, >= 10)
  /// The robot's module count when it is larger than its morphologies (thesis ch. 5: n_b = 100–300 formed from
  /// n_p = 500–4000): the robot is built as initial_morphology with this many modules, and every later
  /// morphology (μ modules) is formed inside it, the spare modules kept connected (planning::plan_fewer). 0: μ.
  std::size_t robot_modules = 0;
  std::string initial_morphology;  ///< catalogue kind the robot is built as before period 0
  /// Sensing drive: when present, period p consists of slots [p·τ, (p+1)·τ) of the readings (the last period
  /// may be partial) and the periodic decision picks the morphology.
  std::optional<SensingSource> sensing;
  /// Script drive (used when `sensing` is empty): the morphology of each period, one entry per period.
  std::vector<std::string> script;
};

struct PeriodRecord;

/// Embedding limits that keep one transition of a 30–100 module robot well under a second: 200,000 search nodes
/// (and MissionParams::embed_seconds).
[[nodiscard]] embedding::EmbedParams default_embed_params();

/// How a mission is run; every field has a default.
struct MissionParams {
  /// RUN's thresholds n, N, T, I and the energy model (0.2 per packet sent, 0.8 per action; its packet
  /// accounting, protocol or thesis, and medium, links or broadcast: `mrs mission --accounting/--medium`).
  clustering::RunParams run{};
  /// Every module's residual energy before period 0 (E_Mi), finite and >= 0.
  double module_energy = 20.0;
  /// Per-module overrides of the initial energy, by label as printed (ModuleLabel::to_string()).
  std::vector<std::pair<std::string, double>> energy_overrides;
  /// The embedding question asked at each transition (goal design into the current configuration). Limits
  /// are arguments: an undecided answer is reported as such and the minimum-cost assignment is used.
  embedding::EmbedParams embed = default_embed_params();
  /// The embedding question's time at each transition: embed.deadline capped at this many seconds from the ask.
  double embed_seconds = 0.5;
  /// Skip the embedding question (then the assignment is always the minimum-cost one).
  bool embed_on_transition = true;
  /// A yes forms the morphology without moving (thesis ch. 5: the embedding decides whether the new morphology
  /// can be formed from the existing structure; its witness says which module plays which role): the transition
  /// makes no move and charges only RUN's communication. Off: a yes's witness becomes the plan's assignment when
  /// plan.assignment is Assignment::embedding.
  bool form_when_embedded = true;
  /// The planner (the goal shape is translated to overlap the current configuration best first).
  planning::PlanParams plan{};
  /// Called after each period with its record (progress lines); may be empty.
  std::function<void(const PeriodRecord&)> on_period;
};

/// One morphology change: everything the loop did for it.
struct TransitionRecord {
  std::string from;  ///< morphology before
  std::string to;    ///< morphology after
  /// The embedding of `to`'s design into the current configuration: its answer, method, note and work.
  bool embedding_asked = false;
  embedding::Answer embedding_answer = embedding::Answer::undecided;
  std::string embedding_algorithm;
  std::string embedding_note;
  embedding::EmbedStats embedding_stats;
  bool embedding_checked = false;  ///< a yes's witness passed proofs::check_embedding (false for no/undecided)
  /// A yes's witness (goal module ids -> current configuration ids), as decide() checked it.
  std::optional<proofs::EmbeddingWitness> witness;
  /// The morphology was formed by the embedding's yes, without a move (MissionParams::form_when_embedded).
  bool formed_by_embedding = false;
  /// The goal morphology has fewer modules than the robot (Mission::robot_modules): planned by plan_fewer().
  bool fewer = false;
  /// An embedding of `to`'s design into `end` (checked by proofs::check_embedding): the yes's witness when formed
  /// in place, else, for a fewer-module goal, the witness of the target placed in the final configuration.
  std::optional<proofs::EmbeddingWitness> target_witness;
  std::string assignment;       ///< "mincost" or "embedding", as planning used it
  std::string planner;          ///< the planner that produced the plan
  std::size_t moves = 0;        ///< plan length (= total actions)
  std::size_t lower_bound = 0;  ///< planning's lower bound on the moves
  bool plan_checked = false;    ///< proofs::check_plan accepted the plan and its action counts
  /// The plan, as plan() checked it (empty when no plan was found): from `start` to the goal morphology placed
  /// by plan.placement, goal module j on the cell of start module plan.assignment[j].
  planning::Plan plan;
  std::size_t cliques = 0;        ///< RUN's cluster heads
  bool clique_fallback = false;   ///< no module met Eq. 4.1–4.3
  bool clusters_checked = false;  ///< proofs' cluster checker accepted RUN's clusters and trees
  std::uint64_t packets = 0;      ///< packets sent by all modules
  std::uint64_t actions = 0;      ///< actions of all modules
  double energy_consumed = 0.0;   ///< Σ per-module consumption (0 when not executed)
  /// Per module (ModuleId order): packets sent, actions, energy demanded.
  std::vector<std::uint64_t> module_sent;
  std::vector<std::uint64_t> module_actions;
  std::vector<double> module_consumed;
  /// Whether the transition was carried out (false: some module could not afford it; nothing was charged).
  bool executed = false;
  /// The configuration before the transition and the configuration after it (the goal cells, checked).
  graph::Configuration start;
  graph::Configuration end;
};

/// One period of a mission.
struct PeriodRecord {
  std::size_t index = 0;                   ///< 0-based
  std::size_t readings = 0;                ///< reading vectors of the period (0 for a scripted mission)
  std::size_t stored = 0;                  ///< vectors kept by Algorithm 1
  std::uint64_t weight_sum = 0;            ///< Σ weights of the stored vectors (== readings: weight-sum conservation)
  decision::MethodBits bits;               ///< storage of every method
  std::optional<std::size_t> decision;     ///< Algorithm 3's event index (sensing missions)
  std::vector<double> strengths;           ///< G(E_i) of every event
  std::vector<std::uint64_t> event_votes;  ///< Algorithm 2: slots that chose each event
  std::string morphology;                  ///< the morphology the robot has at the end of the period
  std::optional<TransitionRecord> transition;  ///< when the morphology changed (or was to change)
  double residual_total = 0.0;                 ///< Σ residual energy at the end of the period
  double residual_min = 0.0;                   ///< min residual energy at the end of the period
};

/// How a mission ended.
enum class MissionStatus {
  completed,         ///< every period ran
  energy_exhausted,  ///< a module could not afford a transition; the mission stopped before charging it
  failed,            ///< a planner gave up or a certificate was rejected (see `failures`)
};

/// "completed", "energy-exhausted", "failed".
[[nodiscard]] std::string to_string(MissionStatus status);

/// Everything a mission did.
struct MissionResult {
  std::string mission;
  std::size_t modules = 0;
  MissionStatus status = MissionStatus::completed;
  std::vector<PeriodRecord> periods;  ///< the periods run, the stopping one included
  /// When status is energy_exhausted: the module that could not afford the transition (the lowest label
  /// among those in deficit), the period, and how many modules were in deficit.
  std::optional<std::string> stopped_module;
  std::optional<std::size_t> stopped_period;
  std::size_t modules_in_deficit = 0;
  std::string note;  ///< one line: why it stopped, or "completed"
  /// True when every certificate produced (plans, clusters, embedding witnesses of yes answers) was checked
  /// and accepted, and every storage invariant held.
  bool verified = false;
  std::size_t certificates_checked = 0;
  std::vector<std::string> failures;    ///< rejected certificates or broken invariants, in words
  std::vector<std::string> labels;      ///< module labels, ModuleId order
  std::vector<double> initial_energy;   ///< per module
  std::vector<double> residual_energy;  ///< per module at the end
  graph::Configuration final_configuration;
};

/// Runs a mission (see the file comment). Throws mrs::InputError for an unusable mission: unknown morphology
/// names, a module count outside the catalogue's range, a sensing config that fails decision::check_config,
/// readings whose detectors differ from the config's, an event naming an unknown morphology, an empty script,
/// an energy that is negative or not finite, an override naming no module. Complexity: per period O(τ·β) for
/// sensing, plus per transition one embedding decision (bounded by its limits), one plan, one RUN simulation
/// and the checks.
[[nodiscard]] MissionResult run_mission(const Mission& mission, const MissionParams& params);

/// The robot's module count: Mission::robot_modules, or μ when that is 0.
[[nodiscard]] std::size_t robot_modules_of(const Mission& mission);

/// Throws mrs::InputError for everything run_mission() would reject, before any work: a caller that prints
/// progress calls it first, so that nothing is printed for a mission that cannot run.
void validate_mission(const Mission& mission, const MissionParams& params);

/// The planning step of every transition, for missions and the Roombots study alike: planning::plan from
/// `current` to the goal shape `raw_goal` (unplaced), with the goal placed to overlap `current` best unless
/// `params` asks for another placement (plan() then tries the next overlap translations when one dead-ends).
/// A solved result has passed plan()'s gate (proofs::check_plan). Throws what planning::plan throws.
[[nodiscard]] planning::PlanResult plan_transition(const graph::Configuration& current,
                                                   const graph::Configuration& raw_goal, planning::PlanParams params);

/// A built-in mission with the parameters the thesis gives it.
struct BuiltinMission {
  Mission mission;
  MissionParams params;
};

/// The names of the built-in missions: "sensing", "roombots", "mtran".
[[nodiscard]] std::span<const std::string_view> builtin_mission_names();

/// Builds a built-in mission for `modules` modules (0: the default, 30):
/// - "sensing": the thesis' sensing scenario (decision::thesis_config(ε = 0.5): temperature, humidity,
///   salinity; events boat [1,2,1], wheel [1,0,1], snake [0,0,1]; τ = 100; the Fig. 3.3 table, δ = {1.6, 3.3,
///   0.16}), 10 periods of the decision layer's seeded generator (`seed`), starting as a boat;
/// - "roombots": scripted chair→table→chair→cane→chair→table→cane→table (8 periods, 7 transitions), Table 4.1
///   energy (roombots_budget) and N, T paired with μ = 30/50/100 as (3, 6), (5, 9), (7, 12);
/// - "mtran": scripted mtran-chair→stroller→wall→stroller (the M-TRAN chair and wall each become a stroller),
///   with the Table 4.1 budget.
/// Throws mrs::InputError (source "mission") for an unknown name, listing the known ones.
[[nodiscard]] BuiltinMission builtin_mission(std::string_view name, std::size_t modules = 0, std::uint64_t seed = 1);

/// A sensing source from readings CSV text (decision::read_readings_csv, columns aligned to the config).
/// Throws what those throw.
[[nodiscard]] SensingSource sensing_from_csv(std::string_view csv, const std::string& source,
                                             decision::DecisionConfig config);

/// One readable progress line for a period, e.g.
/// `period 3: 100 readings, 41 stored, decision wheel (G 0.31 0.52 0.12), boat -> wheel: 37 moves (lb 20), ...`.
[[nodiscard]] std::string format_period(const PeriodRecord& period);

/// The mission result as JSON (periods, transitions, energies, verification), modules named by label.
[[nodiscard]] std::string mission_json(const MissionResult& result);

}  // namespace mrs::controller
