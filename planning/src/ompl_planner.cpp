// SPDX-License-Identifier: BSD-3-Clause
// OMPL's own planners on lattice module moves (docs/design/planning.md): the control space and our planners behind
// ob::Planner here; the move model in ompl_lattice.cpp, the problem and its ranked moves in ompl_problem.*, the
// geometric surface planner in ompl_surface.cpp. OMPL types stay in these files.
//
// The problem is an oc::SimpleSetup:
// - state space: labelled configurations (where each start module is), distance per colour the minimum-cost
//   matching of the two states' modules under move_distance (so the distance to a goal state is the goal distance);
// - control space: an oc::DiscreteControlSpace of 18·n values; value r names the r-th legal (module, offset) move
//   of the state it is applied in, the moves ranked by rank_moves (shortest surface routes of modules off the goal
//   first); applied for 1 to kMaxControlDuration steps, each step ranked anew;
// - propagator: applies a control only when it names a legal move (docs/design/moves.md: target empty, sliding-cube
// support or
//   pivot, not an articulation point, hence connected after); otherwise the result is marked invalid, so that
//   propagateWhileValid stops and no planner ever stores it;
// - control sampler: state-aware, draws among the legal moves only (70 % of the time among those that follow a
//   shortest surface route); state-free (SST's), mostly the top ranks;
// - goal: an ob::GoalSampleableRegion whose distance is the labelled lower bound (per colour, the minimum-cost
//   assignment under move_distance), zero exactly on the goal; its sample is the goal under the initial
//   assignment;
// - projection (KPIECE1, EST, PDST): (labelled lower bound to the goal, modules off a goal cell of their colour).
// OMPL's control-based planners (oc::RRT, oc::KPIECE1, oc::EST, oc::SST, oc::PDST) plan on it as they are. OMPL's
// geometric planners (og::RRTConnect, og::PRM) route one module at a time over the surface of the others (a state
// space of surface cells, motion validator = one legal move) inside a sequence planner. Our A* and greedy run
// behind the same ob::Planner API, so that ompl::tools::Benchmark compares them all on one setup.
#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <unordered_map>
#include <mutex>
#include <sstream>

#include <ompl/base/Goal.h>
#include <ompl/base/Planner.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SimpleDirectedControlSampler.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/DiscreteControlSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "lattice.hpp"
#include "planner_runs.hpp"
#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"
#include "mrs/planning/ompl_benchmark.hpp"
#include "ompl_lattice.hpp"
#include "search.hpp"
#include "ompl_problem.hpp"

namespace mrs::planning::detail {
namespace {

// ---------------------------------------------------------------------------------------------------------------
// The configuration state space.

class ConfigState : public ob::State {
 public:
  std::vector<Cell> cells;  // by start module
  bool valid = true;        // false: the result of an illegal control (never stored by a planner)
};

const std::vector<Cell>& cells_of(const ob::State* s) { return s->as<ConfigState>()->cells; }
std::vector<Cell>& cells_of(ob::State* s) { return s->as<ConfigState>()->cells; }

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

struct ControlSetup {
  std::shared_ptr<const Problem> problem;
  std::shared_ptr<const RankCache> ranks;
  std::shared_ptr<oc::SimpleSetup> ss;
  std::shared_ptr<MovePropagator> propagator;
};

void quiet_ompl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
}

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

// A control is applied for 1 to kMaxControlDuration steps, each step re-ranking the moves of the state it reached:
// rank 0 repeated follows the guidance for several moves in one tree edge.
constexpr unsigned int kMaxControlDuration = 5;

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
  out.propagator = std::make_shared<MovePropagator>(si.get(), out.ranks);
  out.ss->setStatePropagator(out.propagator);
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

}  // namespace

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

namespace {

// ---------------------------------------------------------------------------------------------------------------
// Our searches behind OMPL's Planner API (the problem's labels come with the planner).

class LatticePlanner : public LabelledPlanner {
 public:
  enum class Kind { astar, greedy };
  LatticePlanner(const oc::SpaceInformationPtr& si, Kind kind, const PlannerSettings& settings,
                 std::shared_ptr<const Problem> problem)
      : LabelledPlanner(si, kind == Kind::astar ? "LatticeAStar" : "LatticeGreedy", std::move(problem)),
        kind_(kind),
        seed_(settings.seed),
        node_limit_(settings.astar_node_limit) {}
  [[nodiscard]] std::uint64_t expanded() const { return expanded_; }
  static constexpr double kWeight = 2.0;

 protected:
  ob::PlannerStatus plan_moves(const ob::State* start, const ob::PlannerTerminationCondition& ptc,
                               std::vector<std::pair<std::size_t, Cell>>& labelled) override {
    const Problem& pb = problem();
    MRS_ASSERT(cells_of(start) == pb.start, "planner labels for another start");
    const StopFn stop = [&ptc] { return static_cast<bool>(ptc); };
    const SearchOutcome out = kind_ == Kind::astar
                                  ? astar_search(pb.start, pb.goal, pb.colours, kWeight, node_limit_, stop)
                                  : greedy_with_restarts(pb.start, pb.goal, pb.colours, seed_, stop,
                                                         pb.prices.empty() ? nullptr : &pb.prices);
    expanded_ = out.expanded;
    if (!out.moves) return ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
    std::vector<Cell> cells = pb.start;
    for (const CellMove& m : *out.moves) {
      const auto i = static_cast<std::size_t>(std::find(cells.begin(), cells.end(), m.from) - cells.begin());
      MRS_ASSERT(i < cells.size(), "a planner moved a module from an empty cell");
      cells[i] = m.to;
      labelled.emplace_back(i, m.to);
    }
    return ob::PlannerStatus::EXACT_SOLUTION;
  }

 private:
  Kind kind_;
  std::uint64_t seed_;
  std::size_t node_limit_;
  std::uint64_t expanded_ = 0;
};

// One of OMPL's control planners with its goal bias (the share of samples drawn from the goal region).
template <class OmplPlanner>
ob::PlannerPtr with_goal_bias(const oc::SpaceInformationPtr& si, double bias) {
  auto p = std::make_shared<OmplPlanner>(si);
  p->setGoalBias(bias);
  return p;
}

ob::PlannerPtr make_planner(OmplPlanner planner, const ControlSetup& setup, const PlannerSettings& settings) {
  const oc::SpaceInformationPtr& si = setup.ss->getSpaceInformation();
  switch (planner) {
    case OmplPlanner::lattice_astar:
      return std::make_shared<LatticePlanner>(si, LatticePlanner::Kind::astar, settings, setup.problem);
    case OmplPlanner::lattice_greedy:
      return std::make_shared<LatticePlanner>(si, LatticePlanner::Kind::greedy, settings, setup.problem);
    case OmplPlanner::rrt:
      return with_goal_bias<oc::RRT>(si, 0.2);
    case OmplPlanner::kpiece1:
      return with_goal_bias<oc::KPIECE1>(si, 0.3);
    case OmplPlanner::est:
      return with_goal_bias<oc::EST>(si, 0.2);
    case OmplPlanner::sst:
      return with_goal_bias<oc::SST>(si, 0.5);
    case OmplPlanner::pdst:
      return with_goal_bias<oc::PDST>(si, 0.2);
    case OmplPlanner::rrt_connect:
      return make_surface_planner(si, true, setup.problem);
    case OmplPlanner::prm:
      return make_surface_planner(si, false, setup.problem);
    case OmplPlanner::automatic:
      break;  // resolved by run_ompl before any OMPL object is made
  }
  throw InputError("plan", "ompl_planner", "'auto' names no OMPL planner here: LatticeAStar or LatticeGreedy");
}

}  // namespace

SearchOutcome ompl_search(const std::vector<Cell>& start, const std::vector<Cell>& goal, const Colours& colours,
                          OmplPlanner planner_kind, const mrs::Deadline& deadline, const PlannerSettings& settings,
                          const Prices* prices) {
  const std::string planner_name = to_string(planner_kind);
  // Before any OMPL object exists, so that every RNG of this run descends from the seed.
  seed_ompl(settings.seed);
  SearchOutcome out;
  const ControlSetup setup = make_control_setup(start, goal, colours, prices);
  const ob::PlannerPtr planner = make_planner(planner_kind, setup, settings);
  setup.ss->setPlanner(planner);
  setup.ranks->rank_until(deadline);
  const ob::PlannerStatus status =
      setup.ss->solve(ob::PlannerTerminationCondition([&deadline] { return deadline.expired(); }));
  setup.ranks->rank_until(mrs::Deadline{});
  out.expanded = setup.propagator->propagations();
  if (const auto* ours = dynamic_cast<const LatticePlanner*>(planner.get())) out.expanded = ours->expanded();
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !setup.ss->haveExactSolutionPath()) {
    out.note = "ompl " + planner_name + ": " + status.asString();
    return out;
  }
  out.moves =
      moves_of(setup.ss->getSolutionPath(), setup.ss->getSpaceInformation()->getPropagationStepSize(), *setup.ranks);
  out.note = out.moves ? "ompl " + planner_name : "ompl " + planner_name + ": the solution replays an illegal control";
  return out;
}

// The row `ompl` of MRS_PLANNING_PLANNERS (planner_runs.hpp): params.ompl_planner through OMPL ("auto": ours,
// LatticeAStar on small instances, else LatticeGreedy), under params.deadline.
SearchOutcome run_ompl(PlannerRun& run) {
  OmplPlanner planner = run.params.ompl_planner;
  if (planner == OmplPlanner::automatic) {
    planner =
        run.start.size() <= run.params.astar_max_modules ? OmplPlanner::lattice_astar : OmplPlanner::lattice_greedy;
  }
  return run.timed("ompl " + to_string(planner), [&] {
    return ompl_search(run.start, run.goal, run.colours, planner, run.params.deadline,
                       {run.params.seed, run.params.astar_node_limit}, run.priced);
  });
}

}  // namespace mrs::planning::detail

namespace mrs::planning {

namespace {

// The plan of labelled cell moves, its assignment read off the final cells, checked against the (placed) goal.
Plan checked_plan(const graph::Configuration& start, const graph::Configuration& goal,
                  const std::vector<detail::CellMove>& cell_moves) {
  Plan p;
  std::vector<graph::Cell> where = start.cells();
  for (const detail::CellMove& m : cell_moves) {
    const auto i = static_cast<std::size_t>(std::find(where.begin(), where.end(), m.from) - where.begin());
    if (i >= where.size()) return Plan{};
    where[i] = m.to;
    p.moves.push_back({graph::ModuleId{static_cast<std::uint32_t>(i)}, m.from, m.to, m.kind});
  }
  p.actions.assign(start.module_count(), 0);
  for (const Move& m : p.moves) ++p.actions[m.module.index()];
  for (const graph::Cell g : goal.cells()) {
    const auto i = static_cast<std::size_t>(std::find(where.begin(), where.end(), g) - where.begin());
    p.assignment.push_back(graph::ModuleId{static_cast<std::uint32_t>(i)});
  }
  p.verified = !verify_labelled(start, goal, p).has_value();
  return p;
}

}  // namespace

std::string run_ompl_benchmark(const graph::Configuration& start, const graph::Configuration& goal,
                               const OmplBenchmarkParams& params) {
  detail::seed_ompl(params.seed);
  detail::Prices prices;
  const AssignmentResult assignment =
      detail::min_cost_assignment_until(start, goal, kExactAssignmentLimit, {}, &prices);
  if (assignment.shortage) throw InputError("ompl benchmark", "goal", *assignment.shortage);
  const detail::Colours colours = detail::colours_of(goal, assignment.goal_of);
  const detail::ControlSetup setup = detail::make_control_setup(start.cells(), goal.cells(), colours, &prices);
  ompl::tools::Benchmark bench(*setup.ss, params.experiment);
  for (const OmplPlanner planner : params.planners)
    bench.addPlanner(detail::make_planner(planner, setup, {params.seed, params.astar_node_limit}));
  // Our counters in the log, read back by read_ompl_benchmark_log: the solution's moves, whether the independent
  // plan checker (labelled, with the function check) accepted it, and the instance's lower bound.
  const std::size_t bound = assignment.lower_bound;
  bench.setPostRunEvent(
      [&setup, &start, &goal, bound](const ob::PlannerPtr&, ompl::tools::Benchmark::RunProperties& run) {
        run["bound INTEGER"] = std::to_string(bound);
        run["moves INTEGER"] = "";
        run["checked BOOLEAN"] = "0";
        if (!setup.ss->haveExactSolutionPath()) return;
        const auto moves = detail::moves_of(setup.ss->getSolutionPath(),
                                            setup.ss->getSpaceInformation()->getPropagationStepSize(), *setup.ranks);
        if (!moves) return;
        const Plan p = checked_plan(start, goal, *moves);
        run["moves INTEGER"] = std::to_string(p.moves.size());
        run["checked BOOLEAN"] = p.verified ? "1" : "0";
      });
  ompl::tools::Benchmark::Request request(params.max_seconds, params.max_memory_mb, params.runs);
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  request.simplify = false;  // lattice paths have no shortcuts: a simplifier would interpolate between states
  bench.benchmark(request);
  std::ostringstream log;
  bench.saveResultsToStream(log);
  return log.str();
}

}  // namespace mrs::planning
