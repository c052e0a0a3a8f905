// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Goals with fewer modules (docs/design/planning.md): the robot has n_p modules, the target design n_b <= n_p. The
/// plan ends in a connected configuration of all n_p modules that contains the target placed (a proper lattice rotation
/// and a translation), each target cell held by a module whose functions subsume the target module's; the n_p − n_b
/// spare modules end anywhere that keeps the robot connected. The answer carries an embedding witness of the target
/// into the final configuration, checked by proofs::check_embedding, and a lower bound on the moves.
///
/// Method (planning/README.md, "Goals with fewer modules"): a few placements of the target are scored by the
/// least-cost function-compatible assignment of its cells to any n_b of the n_p modules (a rectangular Hungarian
/// algorithm); for the best one the spare modules keep their cells where they can: the full goal is the placed
/// target plus the robot's cells outside it, peeled, cells of modules that leave for the target first, until it
/// has n_p cells and stays connected. Then plan() plans robot -> full goal, and its checked final configuration
/// gives the witness. The embedding layer reaches this file only as data (PlanParams::witness): when the caller
/// has a witness of the target into the robot itself (a topological minor, docs/design/embedding.md), the answer is
/// zero moves.

#include <optional>
#include <string>
#include <vector>

#include "mrs/graph/configuration.hpp"
#include "mrs/graph/rotation.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/proofs/embedding_witness.hpp"

namespace mrs::planning {

/// What plan_fewer() did and found.
struct FewerResult {
  Status status = Status::failed;
  /// The plan robot -> full_goal as plan() returned it (checked by proofs::check_plan), ended at the first move after
  /// which the target is formed (then checked again against the configuration reached); empty on zero moves.
  PlanResult plan;
  /// Where the target is built: target cell c is at placement.apply(c). The identity when the target was found
  /// already embedded (then the embedding is topological, not rigid: see `witness`).
  graph::Pose placement;
  /// Per target module id: the robot module that plays it at the end (its cell is the placed target cell, unless
  /// `already_embedded`).
  std::vector<graph::ModuleId> target_assignment;
  /// An embedding of the target's design into final_configuration's (target ids -> robot ids), accepted by
  /// proofs::check_embedding (`witness_checked`). Present when solved.
  std::optional<proofs::EmbeddingWitness> witness;
  bool witness_checked = false;
  /// True when the target embedded in the robot as it stands (PlanParams::witness checked): zero moves.
  bool already_embedded = false;
  /// The least-cost function-compatible assignment of target cells to n_b of the n_p modules under
  /// move_distance, minimised over the placements tried (0 when already embedded; absent when not computed).
  std::optional<std::size_t> lower_bound;
  std::size_t placements_tried = 0;
  /// The n_p-cell goal handed to plan(), or the configuration reached when the plan was ended early: target modules
  /// first (ids 0..n_b-1, the target's functions), then the spare cells (no functions).
  graph::Configuration full_goal;
  /// The robot's modules (labels, functions, energies) on their final cells.
  graph::Configuration final_configuration;
  double seconds = 0.0;
  std::string note;
};

/// Plans `robot` into a configuration that contains `target` placed (see the file comment). Uses params.planner,
/// seed, time limit and the other planner fields for the plan to the full goal; params.placement is ignored
/// (placements are chosen here); params.witness, when given, is read as an embedding of the target's design into
/// the robot's: if proofs::check_embedding accepts it, the answer is zero moves with that witness. With n_b ==
/// n_p the full goal is the placed target itself. Status::infeasible when no placement tried has a
/// function-compatible assignment (the note says which function is short). Throws mrs::InputError (source "plan")
/// when the target has more modules than the robot, either is not face-connected, or a target link joins cells
/// that are not face-adjacent. Complexity: O(24·n_b·n_p) to rank placements, O(k²·n_p) per scored placement (k the
/// target cells not already held by a module of exactly their functions), then plan()'s.
[[nodiscard]] FewerResult plan_fewer(const graph::Configuration& robot, const graph::Configuration& target,
                                     const PlanParams& params = {});

/// The witness a rigid placement gives: target module i -> holder[i], each target link (a, b) -> the one-link
/// path [holder[a], holder[b]]. Meaningful when every holder stands on its placed target cell.
[[nodiscard]] proofs::EmbeddingWitness placement_witness(const graph::Configuration& target,
                                                         const std::vector<graph::ModuleId>& holder);

}  // namespace mrs::planning
