// OMPL integration (SPEC §5): unlabelled lattice configurations as an OMPL state space, legal single-module
// moves as OMPL's motion validator, and our searches behind ompl::base::Planner so that OMPL's SimpleSetup and
// ompl::tools::Benchmark can run and compare them. OMPL types stay in this file.
#include <algorithm>
#include <memory>
#include <random>
#include <sstream>

#include <ompl/base/Planner.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "lattice.hpp"
#include "mrs/planning/ompl_benchmark.hpp"
#include "mrs/core/assert.hpp"
#include "search.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace mrs::planning::detail {
namespace {

// A state: the sorted occupied cells (modules are identical for the planner).
class LatticeState : public ob::State {
public:
  std::vector<Cell> cells;
};

const std::vector<Cell>& cells_of(const ob::State* s) { return static_cast<const LatticeState*>(s)->cells; }
std::vector<Cell>& cells_of(ob::State* s) { return static_cast<LatticeState*>(s)->cells; }

bool contains(const std::vector<Cell>& s, Cell c) { return std::binary_search(s.begin(), s.end(), c); }

// The unique single move turning a into b, if b differs from a by one module moved legally.
std::optional<CellMove> single_move(const std::vector<Cell>& a, const std::vector<Cell>& b) {
  if (a.size() != b.size()) return std::nullopt;
  std::vector<Cell> gone;
  std::vector<Cell> came;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(gone));
  std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(came));
  if (gone.size() != 1 || came.size() != 1) return std::nullopt;
  const Cell from = gone.front();
  std::optional<CellMove> found;
  const auto occ = [&](Cell c) { return c != from && contains(a, c); };
  for_each_move(from, occ, [&](Cell to, MoveKind kind) {
    if (to == came.front()) found = CellMove{from, to, kind};
  });
  return found;
}

bool connected_without(const std::vector<Cell>& s, std::optional<Cell> skip) {
  std::vector<Cell> rest;
  for (const Cell c : s) {
    if (!skip || c != *skip) rest.push_back(c);
  }
  if (rest.size() <= 1) return true;
  std::vector<char> seen(rest.size(), 0);
  std::vector<std::size_t> stack{0};
  seen.at(0) = 1;
  std::size_t count = 1;
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    for (const Cell d : kUnit) {
      const auto it = std::lower_bound(rest.begin(), rest.end(), rest[i] + d);
      if (it == rest.end() || *it != rest[i] + d) continue;
      const auto j = static_cast<std::size_t>(it - rest.begin());
      if (!seen[j]) {
        seen[j] = 1;
        ++count;
        stack.push_back(j);
      }
    }
  }
  return count == rest.size();
}

class LatticeSpace;

// Samples by random walks of legal moves: from the anchor configuration (uniform) or from `near`.
class LatticeSampler : public ob::StateSampler {
public:
  LatticeSampler(const ob::StateSpace* space, std::vector<Cell> anchor) : ob::StateSampler(space), anchor_(std::move(anchor)) {}
  void sampleUniform(ob::State* state) override { walk(anchor_, 8, state); }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    walk(cells_of(near), steps_for(distance), state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    walk(cells_of(mean), steps_for(std_dev), state);
  }

private:
  // One move changes the distance by at most one, so `distance` moves stay within it; capped because OMPL's
  // sanity checks ask for samples near the (huge) maximum extent.
  static std::size_t steps_for(double distance) {
    return static_cast<std::size_t>(std::clamp(distance, 1.0, static_cast<double>(kMaxWalk)));
  }
  static constexpr std::size_t kMaxWalk = 16;
  void walk(std::vector<Cell> cells, std::size_t steps, ob::State* out) {
    for (std::size_t k = 0; k < steps; ++k) {
      std::vector<std::pair<std::size_t, Cell>> options;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (!connected_without(cells, cells[i])) continue;
        const Cell from = cells[i];
        const auto occ = [&](Cell c) { return c != from && contains(cells, c); };
        for_each_move(from, occ, [&](Cell to, MoveKind) { options.emplace_back(i, to); });
      }
      if (options.empty()) break;
      const auto& [i, to] = options[rng_.uniformInt(0, static_cast<int>(options.size()) - 1)];
      cells[i] = to;
      std::sort(cells.begin(), cells.end());
    }
    cells_of(out) = std::move(cells);
  }
  std::vector<Cell> anchor_;
};

// Unlabelled lattice configurations of a fixed module count. Distance: the minimum-cost assignment under
// move_distance (a metric, and a lower bound on the moves between two states).
class LatticeSpace : public ob::StateSpace {
public:
  LatticeSpace(std::size_t modules, std::vector<Cell> anchor) : modules_(modules), anchor_(std::move(anchor)) {
    setName("LatticeConfigurations");
  }
  bool isDiscrete() const override { return true; }
  unsigned int getDimension() const override { return static_cast<unsigned int>(3 * modules_); }
  double getMaximumExtent() const override { return static_cast<double>(4 * modules_ * modules_ + 1); }
  double getMeasure() const override { return getMaximumExtent(); }
  void enforceBounds(ob::State*) const override {}
  bool satisfiesBounds(const ob::State* s) const override { return cells_of(s).size() == modules_; }
  void copyState(ob::State* destination, const ob::State* source) const override {
    cells_of(destination) = cells_of(source);
  }
  double distance(const ob::State* a, const ob::State* b) const override {
    return static_cast<double>(assignment_bound(cells_of(a), cells_of(b)));
  }
  bool equalStates(const ob::State* a, const ob::State* b) const override { return cells_of(a) == cells_of(b); }
  // Discrete states: the first half of a motion is its origin, the second its end.
  void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const override {
    cells_of(state) = t < 0.5 ? cells_of(from) : cells_of(to);
  }
  ob::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<LatticeSampler>(this, anchor_);
  }
  // Three ints per module, so that OMPL's serialization round trip (checked in SpaceInformation) holds.
  unsigned int getSerializationLength() const override {
    return static_cast<unsigned int>(3 * modules_ * sizeof(int));
  }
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
  }
  ob::State* allocState() const override { return new LatticeState; }
  void freeState(ob::State* state) const override { delete static_cast<LatticeState*>(state); }

private:
  std::size_t modules_;
  std::vector<Cell> anchor_;
};

// A motion is valid when it is one legal move of a module that is not an articulation point.
class LatticeMotionValidator : public ob::MotionValidator {
public:
  explicit LatticeMotionValidator(const ob::SpaceInformationPtr& si) : ob::MotionValidator(si) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const bool ok = a == b || cells_of(a) == cells_of(b) || valid(a, b);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    const bool ok = checkMotion(a, b);
    if (!ok) {
      if (last_valid.first != nullptr) si_->copyState(last_valid.first, a);
      last_valid.second = 0.0;
    }
    return ok;
  }

private:
  static bool valid(const ob::State* a, const ob::State* b) {
    const auto m = single_move(cells_of(a), cells_of(b));
    return m && connected_without(cells_of(a), m->from);
  }
};

// Our searches behind OMPL's Planner API: reads start and goal from the problem definition, honours the
// termination condition, and adds the path of configurations as the solution.
class LatticePlanner : public ob::Planner {
public:
  enum class Kind { astar, greedy };
  // `start` and `colours` label the modules (colours.start follows `start`'s order, colours.goal the goal's
  // order as given to make_setup).
  LatticePlanner(const ob::SpaceInformationPtr& si, Kind kind, std::uint64_t seed, std::vector<Cell> start,
                 std::vector<Cell> goal, Colours colours)
      : ob::Planner(si, kind == Kind::astar ? "LatticeAStar" : "LatticeGreedy"),
        kind_(kind),
        seed_(seed),
        start_(std::move(start)),
        goal_(std::move(goal)),
        colours_(std::move(colours)) {
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = kind == Kind::astar;
    specs_.directed = true;
  }
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    checkValidity();
    const ob::State* start = pis_.nextStart();
    const auto* goal = dynamic_cast<const ob::GoalState*>(pdef_->getGoal().get());
    if (start == nullptr || goal == nullptr) return ob::PlannerStatus::INVALID_GOAL;
    const std::vector<Cell>& s = cells_of(start);
    // The problem's states are unlabelled cell sets; the labels come with the planner (same cell sets).
    MRS_ASSERT(std::is_permutation(s.begin(), s.end(), start_.begin(), start_.end()), "planner labels for another start");
    (void)goal;
    const StopFn stop = [&ptc] { return static_cast<bool>(ptc); };
    GreedyOptions greedy;
    greedy.pairs = s.size() <= kPairTravelLimit;
    SearchOutcome out = kind_ == Kind::astar ? astar_search(start_, goal_, colours_, kWeight, 5'000'000, stop)
                                             : greedy_search(start_, goal_, colours_, seed_, stop, greedy);
    expanded_ = out.expanded;
    if (!out.moves) return ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
    auto path = std::make_shared<og::PathGeometric>(si_);
    ob::State* cur = si_->allocState();
    cells_of(cur) = s;
    path->append(cur);
    for (const CellMove& m : *out.moves) {
      std::vector<Cell>& c = cells_of(cur);
      *std::find(c.begin(), c.end(), m.from) = m.to;
      std::sort(c.begin(), c.end());
      path->append(cur);
    }
    si_->freeState(cur);
    pdef_->addSolutionPath(path, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
  [[nodiscard]] std::uint64_t expanded() const { return expanded_; }
  static constexpr double kWeight = 2.0;

private:
  Kind kind_;
  std::uint64_t seed_;
  std::vector<Cell> start_;
  std::vector<Cell> goal_;
  Colours colours_;
  std::uint64_t expanded_ = 0;
};

std::shared_ptr<og::SimpleSetup> make_setup(const std::vector<Cell>& start, const std::vector<Cell>& goal) {
  static const bool quiet = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    return true;
  }();
  (void)quiet;
  std::vector<Cell> s = start;
  std::vector<Cell> g = goal;
  std::sort(s.begin(), s.end());
  std::sort(g.begin(), g.end());
  auto space = std::make_shared<LatticeSpace>(s.size(), s);
  auto ss = std::make_shared<og::SimpleSetup>(space);
  ss->setStateValidityChecker([](const ob::State* st) { return connected_without(cells_of(st), std::nullopt); });
  ss->getSpaceInformation()->setMotionValidator(std::make_shared<LatticeMotionValidator>(ss->getSpaceInformation()));
  ob::ScopedState<> a(space);
  ob::ScopedState<> b(space);
  cells_of(a.get()) = s;
  cells_of(b.get()) = g;
  ss->setStartAndGoalStates(a, b, 0.5);
  return ss;
}

std::vector<CellMove> moves_of(const og::PathGeometric& path) {
  std::vector<CellMove> moves;
  for (unsigned int i = 1; i < path.getStateCount(); ++i) {
    const auto m = single_move(cells_of(path.getState(i - 1)), cells_of(path.getState(i)));
    if (m) moves.push_back(*m);
  }
  return moves;
}

}  // namespace

SearchOutcome ompl_search(const std::vector<Cell>& start, const std::vector<Cell>& goal, const Colours& colours,
                          const std::string& planner_name, double seconds, std::uint64_t seed) {
  SearchOutcome out;
  if (planner_name != "LatticeAStar" && planner_name != "LatticeGreedy") {
    out.note = "ompl: unknown planner " + planner_name + " (expected LatticeAStar or LatticeGreedy)";
    return out;
  }
  auto ss = make_setup(start, goal);
  auto planner = std::make_shared<LatticePlanner>(
      ss->getSpaceInformation(), planner_name == "LatticeAStar" ? LatticePlanner::Kind::astar : LatticePlanner::Kind::greedy,
      seed, start, goal, colours);
  ss->setPlanner(planner);
  const ob::PlannerStatus status = ss->solve(seconds);
  out.expanded = planner->expanded();
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !ss->haveExactSolutionPath()) {
    out.note = "ompl " + planner_name + ": " + status.asString();
    return out;
  }
  out.moves = moves_of(ss->getSolutionPath());
  out.note = "ompl " + planner_name;
  return out;
}

}  // namespace mrs::planning::detail

namespace mrs::planning {

std::string run_ompl_benchmark(const graph::Configuration& start, const graph::Configuration& goal,
                               const OmplBenchmarkParams& params) {
  using detail::LatticePlanner;
  auto ss = detail::make_setup(start.cells(), goal.cells());
  ompl::tools::Benchmark bench(*ss, params.experiment);
  const detail::Colours colours = detail::colours_of(start, goal);
  for (const std::string& name : params.planners) {
    const auto kind = name == "LatticeAStar" ? LatticePlanner::Kind::astar : LatticePlanner::Kind::greedy;
    bench.addPlanner(std::make_shared<LatticePlanner>(ss->getSpaceInformation(), kind, params.seed, start.cells(),
                                                      goal.cells(), colours));
  }
  // Our own counter in the log: the number of moves of the solution, read back by read_ompl_benchmark_log.
  bench.setPostRunEvent([ss](const ob::PlannerPtr&, ompl::tools::Benchmark::RunProperties& run) {
    run["moves INTEGER"] = ss->haveExactSolutionPath() ? std::to_string(ss->getSolutionPath().getStateCount() - 1) : "";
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
