// SPDX-License-Identifier: BSD-3-Clause
// OMPL's geometric planners on one module at a time (ompl_problem.hpp: make_surface_planner).
#include "ompl_problem.hpp"

namespace mrs::planning::detail {
namespace {

// ---------------------------------------------------------------------------------------------------------------
// One module routed over the surface of the others by an OMPL geometric planner.

class CellState : public ob::State {
 public:
  Cell cell;
};
Cell cell_of(const ob::State* s) { return s->as<CellState>()->cell; }

// The empty cells face-adjacent to the fixed modules `rest` (sorted): where the moving module can be.
class SurfaceSampler : public ob::StateSampler {
 public:
  SurfaceSampler(const ob::StateSpace* space, const std::vector<Cell>* cells)
      : ob::StateSampler(space), cells_(cells) {}
  void sampleUniform(ob::State* state) override {
    state->as<CellState>()->cell =
        (*cells_)[static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(cells_->size()) - 1))];
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    std::vector<Cell> close;
    for (const Cell c : *cells_) {
      if (move_distance(c, cell_of(near)) <= distance) close.push_back(c);
    }
    state->as<CellState>()->cell =
        close.empty() ? cell_of(near)
                      : close[static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(close.size()) - 1))];
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    sampleUniformNear(state, mean, std_dev);
  }

 private:
  const std::vector<Cell>* cells_;
};

class SurfaceSpace : public ob::StateSpace {
 public:
  explicit SurfaceSpace(std::vector<Cell> cells) : cells_(std::move(cells)) { setName("SurfaceCells"); }
  bool isDiscrete() const override { return true; }
  unsigned int getDimension() const override { return 3; }
  double getMaximumExtent() const override { return 4.0 * static_cast<double>(cells_.size()) + 1.0; }
  double getMeasure() const override { return static_cast<double>(cells_.size()); }
  void enforceBounds(ob::State*) const override {}
  bool satisfiesBounds(const ob::State*) const override { return true; }
  void copyState(ob::State* destination, const ob::State* source) const override {
    destination->as<CellState>()->cell = cell_of(source);
  }
  double distance(const ob::State* a, const ob::State* b) const override {
    return static_cast<double>(move_distance(cell_of(a), cell_of(b)));
  }
  bool equalStates(const ob::State* a, const ob::State* b) const override { return cell_of(a) == cell_of(b); }
  void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const override {
    copyState(state, t < 0.5 ? from : to);
  }
  ob::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<SurfaceSampler>(this, &cells_);
  }
  unsigned int getSerializationLength() const override { return 3 * sizeof(int); }
  void serialize(void* serialization, const ob::State* state) const override {
    auto* out = static_cast<int*>(serialization);
    const Cell c = cell_of(state);
    out[0] = c.x;
    out[1] = c.y;
    out[2] = c.z;
  }
  void deserialize(ob::State* state, const void* serialization) const override {
    const auto* in = static_cast<const int*>(serialization);
    state->as<CellState>()->cell = Cell{in[0], in[1], in[2]};
  }
  ob::State* allocState() const override { return new CellState; }
  void freeState(ob::State* state) const override { delete state->as<CellState>(); }

 private:
  std::vector<Cell> cells_;
};

// A motion of the moving module is valid when it is one legal sliding-cube move over the fixed modules.
class SurfaceMotionValidator : public ob::MotionValidator {
 public:
  SurfaceMotionValidator(const ob::SpaceInformationPtr& si, const std::vector<Cell>* rest)
      : ob::MotionValidator(si), rest_(rest) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const Cell from = cell_of(a);
    const Cell to = cell_of(b);
    bool ok = from == to;
    if (!ok) {
      const auto occ = [&](Cell c) { return contains(*rest_, c); };
      for_each_move(from, occ, [&](Cell target, MoveKind) { ok = ok || target == to; });
    }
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
  const std::vector<Cell>* rest_;
};

enum class Router { rrt_connect, prm };

// The cells module `mover` visits from its cell to `target` with the others fixed, found by OMPL's planner.
std::optional<std::vector<Cell>> route(const std::vector<Cell>& cells, std::size_t mover, Cell target, Router router,
                                       const ob::PlannerTerminationCondition& ptc) {
  std::vector<Cell> rest;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i != mover) rest.push_back(cells[i]);
  }
  std::sort(rest.begin(), rest.end());
  std::vector<Cell> surface;
  for (const Cell c : rest) {
    for (const Cell d : kUnit) {
      if (!contains(rest, c + d)) surface.push_back(c + d);
    }
  }
  std::sort(surface.begin(), surface.end());
  surface.erase(std::unique(surface.begin(), surface.end()), surface.end());
  if (!contains(surface, target) || !contains(surface, cells[mover])) return std::nullopt;
  auto space = std::make_shared<SurfaceSpace>(surface);
  og::SimpleSetup ss(space);
  const ob::SpaceInformationPtr& si = ss.getSpaceInformation();
  ss.setStateValidityChecker([](const ob::State*) { return true; });
  si->setMotionValidator(std::make_shared<SurfaceMotionValidator>(si, &rest));
  ob::ScopedState<> a(space);
  ob::ScopedState<> b(space);
  a->as<CellState>()->cell = cells[mover];
  b->as<CellState>()->cell = target;
  ss.setStartAndGoalStates(a, b, 0.5);
  if (router == Router::rrt_connect) {
    auto p = std::make_shared<og::RRTConnect>(si);
    p->setRange(std::numeric_limits<double>::max());  // no interpolation between discrete cells
    ss.setPlanner(p);
  } else {
    ss.setPlanner(std::make_shared<og::PRM>(si));
  }
  const ob::PlannerStatus status =
      ss.solve(ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(1.0)));
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !ss.haveExactSolutionPath()) return std::nullopt;
  std::vector<Cell> out;
  const og::PathGeometric& path = ss.getSolutionPath();
  for (std::size_t k = 0; k < path.getStateCount(); ++k) {
    const Cell c = cell_of(path.getState(static_cast<unsigned int>(k)));
    if (out.empty() || out.back() != c) out.push_back(c);
  }
  return out;
}

// Sequence planner: while the goal is not reached, the nearest (module off goal, empty goal cell of its colour on
// the surface) pairs are tried, each routed by OMPL's geometric planner; when none routes, a few random legal
// moves shake the configuration; a plan grown past its cap restarts from the start.
class SurfacePlanner : public LabelledPlanner {
 public:
  SurfacePlanner(const oc::SpaceInformationPtr& si, Router router, std::shared_ptr<const Problem> problem)
      : LabelledPlanner(si, router == Router::rrt_connect ? "SurfaceRRTConnect" : "SurfacePRM", std::move(problem)),
        router_(router) {}

 protected:
  ob::PlannerStatus plan_moves(const ob::State* /*start*/, const ob::PlannerTerminationCondition& ptc,
                               std::vector<std::pair<std::size_t, Cell>>& moves) override {
    const Problem& pb = problem();
    const std::size_t n = pb.start.size();
    const std::size_t cap = 4 * pb.bound(pb.start) + 10 * n + 50;
    std::vector<Cell> cells = pb.start;
    while (!ptc) {
      if (pb.bound(cells) == 0) return ob::PlannerStatus::EXACT_SOLUTION;
      if (moves.size() > cap) {
        cells = pb.start;
        moves.clear();
      }
      const std::vector<Cell> sorted = sorted_copy(cells);
      struct Candidate {
        int distance;
        double tie;
        std::size_t module;
        Cell target;
      };
      std::vector<Candidate> candidates;
      for (std::size_t i = 0; i < n; ++i) {
        if (pb.settled(cells, i) || !connected_without(sorted, cells[i])) continue;
        for (const Cell g : pb.goal_by_colour[static_cast<std::size_t>(pb.colour[i])]) {
          if (!contains(sorted, g)) candidates.push_back({move_distance(cells[i], g), rng_.uniform01(), i, g});
        }
      }
      std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        return a.distance != b.distance ? a.distance < b.distance : a.tie < b.tie;
      });
      bool routed = false;
      for (std::size_t k = 0; k < candidates.size() && k < kTries && !ptc; ++k) {
        const Candidate& c = candidates[k];
        const auto path = route(cells, c.module, c.target, router_, ptc);
        if (!path) continue;
        for (std::size_t s = 1; s < path->size(); ++s) moves.emplace_back(c.module, (*path)[s]);
        cells[c.module] = c.target;
        routed = true;
        break;
      }
      if (routed) continue;
      // Stuck: a few random legal moves.
      const int shakes = rng_.uniformInt(1, 3);
      for (int s = 0; s < shakes; ++s) {
        const std::vector<int> legal = legal_controls(cells);
        if (legal.empty()) break;
        const int c = legal[static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(legal.size()) - 1))];
        const auto i = static_cast<std::size_t>(c / kMoveOffsets);
        cells[i] = cells[i] + move_offset(c % kMoveOffsets);
        moves.emplace_back(i, cells[i]);
      }
    }
    return ob::PlannerStatus::TIMEOUT;
  }

 private:
  static constexpr std::size_t kTries = 6;
  Router router_;
  ompl::RNG rng_;
};

}  // namespace

ob::PlannerPtr make_surface_planner(const oc::SpaceInformationPtr& si, bool rrt_connect,
                                    std::shared_ptr<const Problem> problem) {
  return std::make_shared<SurfacePlanner>(si, rrt_connect ? Router::rrt_connect : Router::prm, std::move(problem));
}

}  // namespace mrs::planning::detail
