// SPDX-License-Identifier: BSD-3-Clause
// controller::form: the embedding is asked once, above planning, and its witness reaches planning as data.
#include "mrs/controller/form.hpp"
#include "mrs/controller/form_json.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "mrs/core/error.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/proofs/embedding_witness.hpp"

namespace {

namespace controller = mrs::controller;
namespace planning = mrs::planning;
using mrs::graph::Configuration;

Configuration shape(const std::string& name, std::size_t n) {
  return Configuration::from_design(mrs::graph::make_design(name, n));
}

controller::FormParams params() {
  controller::FormParams p;
  p.embed = controller::default_form_embed_params();
  return p;
}

TEST(Form, ASmallerTargetThatEmbedsIsFormedWithZeroMovesAndItsWitness) {
  // A 30-module chain is a path: it embeds in the 100-module cane (a long shaft).
  const Configuration robot = shape("cane", 100);
  const Configuration target = shape("chain", 30);
  const controller::FormResult r = controller::form(robot, target, params());
  ASSERT_TRUE(r.embedding.has_value());
  ASSERT_EQ(r.embedding->answer, mrs::embedding::Answer::yes) << r.embedding->note;
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  ASSERT_TRUE(r.fewer && r.fewer_result);
  EXPECT_TRUE(r.fewer_result->already_embedded);
  EXPECT_TRUE(r.plan.plan.moves.empty());
  ASSERT_TRUE(r.fewer_result->witness.has_value());
  EXPECT_EQ(*r.fewer_result->witness, *r.embedding->witness);  // the same witness, not a second question
  EXPECT_TRUE(mrs::proofs::check_embedding(target.design(), robot.design(), *r.fewer_result->witness).ok);
  EXPECT_EQ(*r.fewer_result->lower_bound, 0U);
}

TEST(Form, WithoutTheQuestionTheSameTargetIsPlannedAndItsFinalWitnessChecked) {
  const Configuration robot = shape("cane", 100);
  const Configuration target = shape("chain", 30);
  controller::FormParams p = params();
  p.ask_embedding = false;
  const controller::FormResult r = controller::form(robot, target, p);
  EXPECT_FALSE(r.embedding.has_value());
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_FALSE(r.fewer_result->already_embedded);
  ASSERT_TRUE(r.fewer_result->witness.has_value());
  EXPECT_TRUE(mrs::proofs::check_embedding(target.design(), r.fewer_result->final_configuration.design(),
                                           *r.fewer_result->witness)
                  .ok);
}

TEST(Form, AnEqualSizeGoalAsksOnlyWhenTheEmbeddingsRolesAreWanted) {
  const Configuration start = shape("cane", 30);
  const Configuration goal = shape("chain", 30);
  const controller::FormResult mincost = controller::form(start, goal, params());
  EXPECT_FALSE(mincost.embedding.has_value());
  EXPECT_EQ(mincost.plan.assignment, planning::Assignment::mincost);
  controller::FormParams p = params();
  p.plan.assignment = planning::Assignment::embedding;
  p.plan.placement = planning::Placement::overlap;
  const controller::FormResult roles = controller::form(start, goal, p);
  ASSERT_TRUE(roles.embedding.has_value());
  ASSERT_EQ(roles.embedding->answer, mrs::embedding::Answer::yes) << roles.embedding->note;
  ASSERT_EQ(roles.status, planning::Status::solved) << roles.note;
  EXPECT_EQ(roles.plan.assignment, planning::Assignment::embedding);
  EXPECT_FALSE(roles.fewer);
}

TEST(FormJson, AFewerModuleResultIsThePlanJsonWithTheTargetsWitnessByLabel) {
  const Configuration robot = shape("cane", 100);
  const Configuration target = shape("chain", 30);
  controller::FormParams p = params();
  p.ask_embedding = false;
  const controller::FormResult r = controller::form(robot, target, p);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  const nlohmann::ordered_json j = controller::fewer_json(r, robot, target);
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  // The tail the tool's plan JSON gets for a fewer-module goal, in its order.
  const std::vector<std::string> tail{"assignment", "lower_bound", "verified",      "ratio",
                                      "embedding",  "status",      "fewer_modules", "embedding_answer",
                                      "planner",    "seconds",     "note",          "answered_by"};
  ASSERT_GE(keys.size(), tail.size());
  EXPECT_EQ(std::vector<std::string>(keys.end() - static_cast<std::ptrdiff_t>(tail.size()), keys.end()), tail);
  EXPECT_EQ(j["moves"].size(), r.plan.plan.moves.size());
  EXPECT_EQ(j["assignment"].size(), 30U);
  EXPECT_EQ(j["embedding"]["mapping"].size(), 30U);
  EXPECT_TRUE(j["embedding"]["checked"].get<bool>());
  EXPECT_TRUE(j["verified"].get<bool>());
  EXPECT_TRUE(j["embedding_answer"].is_null());  // not asked
  EXPECT_EQ(j["fewer_modules"]["robot"], 100U);
  EXPECT_EQ(j["fewer_modules"]["target"], 30U);
  EXPECT_FALSE(j["fewer_modules"]["already_embedded"].get<bool>());
  EXPECT_EQ(j["lower_bound"], *r.fewer_result->lower_bound);
}

TEST(FormJson, AlreadyEmbeddedIsAnsweredByTheEmbeddingAndAnEqualSizeResultIsRefused) {
  const Configuration robot = shape("cane", 100);
  const Configuration target = shape("chain", 30);
  const controller::FormResult r = controller::form(robot, target, params());
  const nlohmann::ordered_json j = controller::fewer_json(r, robot, target);
  EXPECT_TRUE(j["moves"].empty());
  EXPECT_EQ(j["answered_by"], "embedding");
  EXPECT_EQ(j["embedding_answer"], "yes");
  EXPECT_EQ(j["lower_bound"], 0U);
  EXPECT_DOUBLE_EQ(j["ratio"].get<double>(), 1.0);
  const Configuration start = shape("cane", 30);
  const controller::FormResult equal = controller::form(start, shape("chain", 30), params());
  EXPECT_THROW((void)controller::fewer_json(equal, start, shape("chain", 30)), std::logic_error);
}

TEST(Form, ALargerGoalIsAnInputError) {
  EXPECT_THROW((void)controller::form(shape("chair", 30), shape("chair", 40), params()), mrs::InputError);
}

}  // namespace
