// SPDX-License-Identifier: BSD-3-Clause
// The control space of OMPL's planners on lattice module moves (ompl_planner.cpp's header comment says what each
// part is): the configuration state space, its sampler, projection and goal, the move sampler and the legal-move
// propagator, assembled into an oc::SimpleSetup by make_control_setup; OMPL's RNG seeding; control paths to and
// from labelled cell moves.
#include "ompl_control.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include <ompl/base/Goal.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SimpleDirectedControlSampler.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/spaces/DiscreteControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "lattice.hpp"
#include "mrs/core/assert.hpp"
#include "ompl_lattice.hpp"

namespace mrs::planning::detail {
namespace {

// ---------------------------------------------------------------------------------------------------------------
// The configuration state space.

class ConfigState : public ob::State {
 public:
  std::vector<Cell> cells;  // by start module
  bool valid = true;        // false: the result of an illegal control (never stored by a planner)
};

}  // namespace

const std::vector<Cell>& cells_of(const ob::State* s) { return s->as<ConfigState>()->cells; }
std::vector<Cell>& cells_of(ob::State* s) { return s->as<ConfigState>()->cells; }

namespace {

// A random walk of legal moves.
std::vector<Cell> walk(std::vector<Cell> cells, std::size_t steps, ompl::RNG& rng) {
  for (std::size_t s = 0; s < steps; ++s) {
    const std::vector<int> legal = legal_controls(cells);
    if (legal.empty()) break;
    const int c = legal[static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(legal.size()) - 1))];
    {
      const auto i = static_cast<std::size_t>(c / kMoveOffsets);
      cells[i] = cells[i] + move_offset(c % kMoveOffsets);
    }
  }
  return cells;
}

class ConfigSampler : public ob::StateSampler {
 public:
  ConfigSampler(const ob::StateSpace* space, std::shared_ptr<const Problem> problem)
      : ob::StateSampler(space), problem_(std::move(problem)) {}
  // Uniform over the walks of up to kWalk moves from the start or from the goal (under the initial assignment).
  void sampleUniform(ob::State* state) override {
    const std::vector<Cell>& from = rng_.uniformBool() ? problem_->start : problem_->target;
    set(state, walk(from, static_cast<std::size_t>(rng_.uniformInt(0, kWalk)), rng_));
  }
  // One move changes the distance by one, so `distance` moves stay within it.
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto steps = static_cast<std::size_t>(std::clamp(std::floor(distance), 0.0, static_cast<double>(kWalk)));
    set(state, walk(cells_of(near), static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(steps))), rng_));
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    sampleUniformNear(state, mean, std_dev);
  }

 private:
  static constexpr int kWalk = 12;
  static void set(ob::State* state, std::vector<Cell> cells) {
    cells_of(state) = std::move(cells);
    state->as<ConfigState>()->valid = true;
  }
  std::shared_ptr<const Problem> problem_;
};

// (labelled lower bound to the goal, modules off a goal cell of their colour): KPIECE1's and PDST's grid.
class ConfigProjection : public ob::ProjectionEvaluator {
 public:
  ConfigProjection(const ob::StateSpace* space, std::shared_ptr<const Problem> problem)
      : ob::ProjectionEvaluator(space), problem_(std::move(problem)) {
    // Stated bounds, so that a planner's setup (PDST's) does not estimate them by sampling random states (each a
    // random walk of legal moves): 0.25 s of a 100-module setup, before the search and its deadline.
    ob::RealVectorBounds bounds(2);
    const auto n = static_cast<double>(problem_->start.size());
    bounds.setLow(0.0);
    bounds.setHigh(0, 4.0 * static_cast<double>(problem_->bound(problem_->start)) + n + 1.0);
    bounds.setHigh(1, n + 1.0);
    setBounds(bounds);
  }
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override { cellSizes_ = {1.0, 1.0}; }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    projection[0] = static_cast<double>(problem_->bound(cells_of(state)));
    projection[1] = static_cast<double>(problem_->off_goal(cells_of(state)));
  }

 private:
  std::shared_ptr<const Problem> problem_;
};

class ConfigSpace : public ob::StateSpace {
 public:
  explicit ConfigSpace(std::shared_ptr<const Problem> problem)
      : modules_(problem->start.size()), problem_(std::move(problem)) {
    setName("LabelledLatticeConfigurations");
  }
  bool isDiscrete() const override { return true; }
  unsigned int getDimension() const override { return static_cast<unsigned int>(3 * modules_); }
  double getMaximumExtent() const override { return static_cast<double>(modules_ * (4 * modules_ + 64)); }
  double getMeasure() const override { return getMaximumExtent(); }
  void enforceBounds(ob::State*) const override {}
  bool satisfiesBounds(const ob::State* s) const override { return cells_of(s).size() == modules_; }
  void copyState(ob::State* destination, const ob::State* source) const override {
    destination->as<ConfigState>()->cells = cells_of(source);
    destination->as<ConfigState>()->valid = source->as<ConfigState>()->valid;
  }
  double distance(const ob::State* a, const ob::State* b) const override {
    return static_cast<double>(problem_->colour_distance(cells_of(a), cells_of(b)));
  }
  bool equalStates(const ob::State* a, const ob::State* b) const override { return cells_of(a) == cells_of(b); }
  // Discrete states: the first half of a motion is its origin, the second its end.
  void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const override {
    copyState(state, t < 0.5 ? from : to);
  }
  ob::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<ConfigSampler>(this, problem_);
  }
  void registerProjections() override { registerDefaultProjection(std::make_shared<ConfigProjection>(this, problem_)); }
  unsigned int getSerializationLength() const override { return static_cast<unsigned int>(3 * modules_ * sizeof(int)); }
  void serialize(void* serialization, const ob::State* state) const override {
    auto* out = static_cast<int*>(serialization);
    for (const Cell c : cells_of(state)) {
      *out++ = c.x;
      *out++ = c.y;
      *out++ = c.z;
    }
  }
  void deserialize(ob::State* state, const void* serialization) const override {
    const auto* in = static_cast<const int*>(serialization);
    std::vector<Cell>& cells = cells_of(state);
    cells.assign(modules_, Cell{});
    for (Cell& c : cells) {
      c.x = *in++;
      c.y = *in++;
      c.z = *in++;
    }
    state->as<ConfigState>()->valid = true;
  }
  ob::State* allocState() const override { return new ConfigState; }
  void freeState(ob::State* state) const override { delete state->as<ConfigState>(); }

 private:
  std::size_t modules_;
  std::shared_ptr<const Problem> problem_;
};

class ConfigGoal : public ob::GoalSampleableRegion {
 public:
  ConfigGoal(const ob::SpaceInformationPtr& si, std::shared_ptr<const Problem> problem)
      : ob::GoalSampleableRegion(si), problem_(std::move(problem)) {
    setThreshold(0.5);  // GoalRegion accepts distances strictly below the threshold; bounds are integers
  }
  double distanceGoal(const ob::State* st) const override { return static_cast<double>(problem_->bound(cells_of(st))); }
  bool isSatisfied(const ob::State* st) const override { return problem_->bound(cells_of(st)) == 0; }
  bool isSatisfied(const ob::State* st, double* distance) const override {
    const std::size_t b = problem_->bound(cells_of(st));
    if (distance != nullptr) *distance = static_cast<double>(b);
    return b == 0;
  }
  void sampleGoal(ob::State* st) const override {
    cells_of(st) = problem_->target;
    st->as<ConfigState>()->valid = true;
  }
  unsigned int maxSampleCount() const override { return 1; }

 private:
  std::shared_ptr<const Problem> problem_;
};

int control_value(const oc::Control* c) { return c->as<oc::DiscreteControlSpace::ControlType>()->value; }
void set_control(oc::Control* c, int value) { c->as<oc::DiscreteControlSpace::ControlType>()->value = value; }

// Draws control values (ranks, see rank_moves). With the state: mostly (1 - kUniformShare) among the moves that
// follow a shortest surface route of a module off the goal, else uniformly among the legal moves. Without it (OMPL
// 1.5's SST asks so): half of the time one of the top kTopRanks ranks, else uniformly over every value, of which
// those past the state's legal moves are illegal and rejected by the propagator.
class MoveSampler : public oc::ControlSampler {
 public:
  MoveSampler(const oc::ControlSpace* space, std::shared_ptr<const Problem> problem,
              std::shared_ptr<const RankCache> ranks)
      : oc::ControlSampler(space), problem_(std::move(problem)), ranks_(std::move(ranks)) {}
  void sample(oc::Control* control) override {
    if (rng_.uniformBool()) {
      set_control(control, rng_.uniformInt(0, kTopRanks - 1));
    } else {
      set_control(control, rng_.uniformInt(0, static_cast<int>(problem_->start.size()) * kMoveOffsets - 1));
    }
  }
  void sample(oc::Control* control, const ob::State* state) override {
    const RankedMoves& ranked = ranks_->of(cells_of(state));
    if (ranked.controls.empty()) {
      sample(control);
      return;
    }
    if (ranked.improving > 0 && rng_.uniform01() >= kUniformShare) {
      set_control(control, rng_.uniformInt(0, static_cast<int>(ranked.improving) - 1));
    } else {
      set_control(control, rng_.uniformInt(0, static_cast<int>(ranked.controls.size()) - 1));
    }
  }
  void sampleNext(oc::Control* control, const oc::Control*) override { sample(control); }
  void sampleNext(oc::Control* control, const oc::Control*, const ob::State* state) override { sample(control, state); }
  // The share of uniform draws among the legal moves; the rest follow a shortest surface route.
  static constexpr double kUniformShare = 0.3;
  static constexpr int kTopRanks = 3;

 private:
  std::shared_ptr<const Problem> problem_;
  std::shared_ptr<const RankCache> ranks_;
};

// Applies a control (a rank) when it names a legal move of the state; otherwise leaves an invalid state.
class MovePropagator : public oc::StatePropagator {
 public:
  MovePropagator(oc::SpaceInformation* si, std::shared_ptr<const RankCache> ranks)
      : oc::StatePropagator(si), ranks_(std::move(ranks)) {}
  void propagate(const ob::State* state, const oc::Control* control, double, ob::State* result) const override {
    std::vector<Cell> cells = cells_of(state);
    bool ok = state->as<ConfigState>()->valid;
    if (ok) {
      const std::optional<CellMove> m = ranks_->move(cells, control_value(control));
      if (m) {
        *std::find(cells.begin(), cells.end(), m->from) = m->to;
      } else {
        ok = false;
      }
    }
    cells_of(result) = std::move(cells);
    result->as<ConfigState>()->valid = ok;
    ++propagations_;
  }
  bool canPropagateBackward() const override { return false; }
  [[nodiscard]] std::uint64_t propagations() const { return propagations_; }

 private:
  std::shared_ptr<const RankCache> ranks_;
  mutable std::uint64_t propagations_ = 0;
};

void quiet_ompl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
}

// A control is applied for 1 to kMaxControlDuration steps, each step re-ranking the moves of the state it reached:
// rank 0 repeated follows the guidance for several moves in one tree edge.
constexpr unsigned int kMaxControlDuration = 5;

}  // namespace

// ompl::RNG's seed generator: reseeded before each planning problem so that the RNGs created after it (planners,
// samplers) draw the same numbers for the same seed. OMPL logs an error when seeds were drawn before (it still
// reseeds), which is expected here: silenced.
void seed_ompl(std::uint64_t seed) {
  quiet_ompl();
  auto s = static_cast<std::uint32_t>(seed ^ (seed >> 32));
  if (s == 0) s = 0x9e3779b9U;
  const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(s);
  ompl::msg::setLogLevel(level);
}

ControlSetup make_control_setup(const std::vector<Cell>& start, const std::vector<Cell>& goal, const Colours& colours,
                                const Prices* prices) {
  ControlSetup out;
  auto problem_with_prices = std::make_shared<Problem>(start, goal, colours);
  if (prices) problem_with_prices->prices = *prices;
  out.problem = std::move(problem_with_prices);
  auto space = std::make_shared<ConfigSpace>(out.problem);
  const int controls = static_cast<int>(start.size()) * kMoveOffsets;
  // Ranks 0 .. controls - 1, then the same count of raw (module, offset) values (RankCache::raw_base).
  auto cspace = std::make_shared<oc::DiscreteControlSpace>(space, 0, 2 * controls - 1);
  auto problem = out.problem;
  out.ranks = std::make_shared<RankCache>(out.problem);
  auto ranks = out.ranks;
  cspace->setControlSamplerAllocator([problem, ranks](const oc::ControlSpace* cs) -> oc::ControlSamplerPtr {
    return std::make_shared<MoveSampler>(cs, problem, ranks);
  });
  out.ss = std::make_shared<oc::SimpleSetup>(cspace);
  const oc::SpaceInformationPtr& si = out.ss->getSpaceInformation();
  auto propagator = std::make_shared<MovePropagator>(si.get(), out.ranks);
  out.propagations = [propagator] { return propagator->propagations(); };
  out.ss->setStatePropagator(propagator);
  out.ss->setStateValidityChecker([](const ob::State* st) { return st->as<ConfigState>()->valid; });
  si->setPropagationStepSize(1.0);
  si->setMinMaxControlDuration(1, kMaxControlDuration);
  // RRT steers with the best of a few sampled legal moves towards its random target.
  si->setDirectedControlSamplerAllocator([](const oc::SpaceInformation* s) -> oc::DirectedControlSamplerPtr {
    return std::make_shared<oc::SimpleDirectedControlSampler>(s, 8);
  });
  ob::ScopedState<> a(space);
  cells_of(a.get()) = start;
  out.ss->setStartState(a);
  out.ss->setGoal(std::make_shared<ConfigGoal>(si, out.problem));
  // Any solution will do (SST, an optimizing planner, stops at its first one instead of running to the limit).
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(objective->infiniteCost());
  out.ss->getProblemDefinition()->setOptimizationObjective(objective);
  return out;
}

// The labelled cell moves of a control path, replayed from its first state; nothing when a control is illegal
// (a planner bug: plan() would reject the plan anyway).
std::optional<std::vector<CellMove>> moves_of(const oc::PathControl& path, double step, const RankCache& ranks) {
  std::vector<CellMove> moves;
  if (path.getStateCount() == 0) return moves;
  std::vector<Cell> cells = cells_of(path.getState(0));
  for (std::size_t j = 0; j < path.getControlCount(); ++j) {
    const int c = control_value(path.getControl(static_cast<unsigned int>(j)));
    const auto steps = std::max<long>(1, std::lround(path.getControlDuration(static_cast<unsigned int>(j)) / step));
    for (long s = 0; s < steps; ++s) {
      const std::optional<CellMove> m = ranks.move(cells, c);
      if (!m) return std::nullopt;
      *std::find(cells.begin(), cells.end(), m->from) = m->to;
      moves.push_back(*m);
    }
  }
  return moves;
}

// A control path of labelled moves (module, to) from `start`.
std::shared_ptr<oc::PathControl> path_of(const oc::SpaceInformationPtr& si, const std::vector<Cell>& start,
                                         const std::vector<std::pair<std::size_t, Cell>>& moves,
                                         const RankCache& ranks) {
  auto path = std::make_shared<oc::PathControl>(si);
  ob::State* cur = si->allocState();
  oc::Control* control = si->allocControl();
  cells_of(cur) = start;
  path->append(cur);
  for (const auto& [i, to] : moves) {
    set_control(control, ranks.raw_control(cells_of(cur), i, to));
    cells_of(cur)[i] = to;
    path->append(cur, control, si->getPropagationStepSize());
  }
  si->freeControl(control);
  si->freeState(cur);
  return path;
}

}  // namespace mrs::planning::detail
