// SPDX-License-Identifier: BSD-3-Clause
// Goals with fewer modules (docs/design/planning.md): choose where the target goes, which n_b of the n_p modules play
// it and where the spare modules end, then hand the full n_p-cell goal to plan().
//
// Placements. For each of the 24 rotations, every (robot module, target module) pair whose functions are
// compatible votes for the translation that would put the target module on the robot module's cell (a dense
// array over the translation box, O(n_b·n_p) per rotation); the translation with the most votes is the rotation's
// candidate (ties: the one nearest the centroids' difference). The candidates with most overlap are scored
// exactly, best first, as long as the scoring budget lasts (always at least one).
//
// Score = a lower bound on the moves of any plan that ends with the target at that placement: every module that
// ends on a target cell moves at least its move_distance there, and every module that starts on a target cell but
// does not end on one moves at least once. So bound = |robot ∩ T| + min over assignments of target cells to
// distinct compatible modules of Σ (d(module, cell) − [module starts on T]), with T the placed target cells: a
// rectangular assignment problem (k rows, n_p columns), solved exactly by the shortest-augmenting-path Hungarian
// algorithm on costs d + 1 − [on T] >= 0. A target cell that already holds a module of exactly its functions is
// matched to it beforehand (the exchange argument of the full-size assignment carries over: move_distance is a
// metric), so k counts only the other cells.
//
// Spare cells. The full goal is T plus the robot's cells outside T (T ∪ S0 is connected: the robot is, and T is),
// less |S0| − (n_p − n_b) of them: first cells whose module leaves for the target, farthest from T first, each
// only when T ∪ S stays connected; if that is not enough, the cell farthest from T (a leaf of the breadth-first
// tree from T, so never a cut). The spare modules that stand outside T keep their cells; the modules displaced
// from T fill the cells vacated nearest to T.
#include "mrs/planning/fewer.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include "mrs/core/error.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/proofs/plan_checker.hpp"

#include "fewer_finish.hpp"
#include "fewer_spare.hpp"
#include "function_kinds.hpp"
#include "hungarian.hpp"
#include "search.hpp"
#include "shorten.hpp"

namespace mrs::planning {
namespace {

using detail::cut_at_formed;
using detail::formed_by_greedy;
using detail::formed_directly;
using detail::Planned;
using detail::shorten_formed;

using graph::Cell;
using graph::ModuleId;
using Clock = std::chrono::steady_clock;
using detail::full_goal_of;
using detail::SpareRule;

// Up to this many robot modules, every full goal scored gets the greedy's base orders while the best plan is above
// twice the bound (plan_cheapest).
constexpr std::size_t kEveryGoalModules = 200;
// Up to this many robot modules every plan found is shortened before the shortest is kept; above, only that one.
constexpr std::size_t kShortenEachModules = 1000;

constexpr std::int64_t kForbidden = std::int64_t{1} << 40;  // an incompatible pair: never in a finite optimum

bool face_connected(const std::vector<Cell>& cells) {
  return cells.empty() || graph::is_connected(graph::Configuration::from_cells("check", cells).design());
}

// Function sets as small integers, and which robot kinds can serve which target kinds.
struct Kinds {
  std::vector<std::size_t> target;        // per target module
  std::vector<std::size_t> robot;         // per robot module
  std::vector<std::vector<char>> serves;  // serves[robot kind][target kind]
  std::vector<std::vector<char>> same;    // same[robot kind][target kind]: equal function sets
};

Kinds kinds_of(const graph::Configuration& robot, const graph::Configuration& target) {
  std::vector<graph::FunctionSet> rk, tk;
  const auto index = [](std::vector<graph::FunctionSet>& list, const graph::FunctionSet& f) {
    const auto it = std::find(list.begin(), list.end(), f);
    if (it != list.end()) return static_cast<std::size_t>(it - list.begin());
    list.push_back(f);
    return list.size() - 1;
  };
  Kinds k;
  for (const graph::Module& m : target.design().modules()) k.target.push_back(index(tk, m.functions));
  for (const graph::Module& m : robot.design().modules()) k.robot.push_back(index(rk, m.functions));
  k.serves.assign(rk.size(), std::vector<char>(tk.size(), 0));
  k.same.assign(rk.size(), std::vector<char>(tk.size(), 0));
  for (std::size_t a = 0; a < rk.size(); ++a) {
    for (std::size_t b = 0; b < tk.size(); ++b) {
      k.serves[a][b] = tk[b].subset_of(rk[a]) ? 1 : 0;
      k.same[a][b] = tk[b] == rk[a] ? 1 : 0;
    }
  }
  return k;
}

struct Candidate {
  graph::Pose placement;
  std::size_t overlap = 0;  // compatible target cells on robot cells
  std::int64_t spread = 0;  // distance of the translation from the centroids' difference (ties)
};

// The bounding box of `cells` (not empty) and the sum of their coordinates.
struct Extent {
  Cell low, high;
  std::array<double, 3> sum{0, 0, 0};
};
Extent extent_of(const std::vector<Cell>& cells) {
  Extent e{cells.front(), cells.front()};
  for (const Cell c : cells) {
    e.low = {std::min(e.low.x, c.x), std::min(e.low.y, c.y), std::min(e.low.z, c.z)};
    e.high = {std::max(e.high.x, c.x), std::max(e.high.y, c.y), std::max(e.high.z, c.z)};
    e.sum[0] += c.x;
    e.sum[1] += c.y;
    e.sum[2] += c.z;
  }
  return e;
}

// The best-overlap translation of each rotation (see the file comment), most overlap first.
std::vector<Candidate> rank_placements(const graph::Configuration& robot, const graph::Configuration& target,
                                       const Kinds& kinds) {
  const std::vector<Cell> rc = robot.cells();
  const auto [rlo, rhi, rsum] = extent_of(rc);
  std::vector<Candidate> out;
  for (const graph::Rotation& rot : graph::lattice_rotations()) {
    std::vector<Cell> tc;
    for (const Cell c : target.cells()) tc.push_back(rot.apply(c));
    const auto [tlo, thi, tsum] = extent_of(tc);
    // Translations t with some robot cell = target cell + t: t in [rlo − thi, rhi − tlo].
    const Cell lo = rlo - thi;
    const Cell ext = (rhi - tlo) - lo + Cell{1, 1, 1};
    const std::size_t size = static_cast<std::size_t>(ext.x) * ext.y * ext.z;
    std::vector<std::uint32_t> votes(size, 0);
    for (std::size_t j = 0; j < rc.size(); ++j) {
      const auto& serves = kinds.serves[kinds.robot[j]];
      for (std::size_t i = 0; i < tc.size(); ++i) {
        if (!serves[kinds.target[i]]) continue;
        const Cell t = rc[j] - tc[i] - lo;
        ++votes[(static_cast<std::size_t>(t.z) * ext.y + t.y) * ext.x + t.x];
      }
    }
    const double n_r = static_cast<double>(rc.size()), n_t = static_cast<double>(tc.size());
    const Cell centre{static_cast<int>(std::lround(rsum[0] / n_r - tsum[0] / n_t)),
                      static_cast<int>(std::lround(rsum[1] / n_r - tsum[1] / n_t)),
                      static_cast<int>(std::lround(rsum[2] / n_r - tsum[2] / n_t))};
    Candidate best;
    best.placement = {rot, centre};
    best.spread = std::numeric_limits<std::int64_t>::max();
    bool any = false;
    for (int z = 0; z < ext.z; ++z) {
      for (int y = 0; y < ext.y; ++y) {
        for (int x = 0; x < ext.x; ++x) {
          const std::uint32_t n = votes[(static_cast<std::size_t>(z) * ext.y + y) * ext.x + x];
          if (n == 0) continue;
          const Cell t = Cell{x, y, z} + lo;
          const Cell d = t - centre;
          const std::int64_t spread = std::int64_t{d.x} * d.x + std::int64_t{d.y} * d.y + std::int64_t{d.z} * d.z;
          if (!any || n > best.overlap || (n == best.overlap && spread < best.spread)) {
            best = {{rot, t}, n, spread};
            any = true;
          }
        }
      }
    }
    if (!any) best.spread = 0;
    out.push_back(best);
  }
  std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    return a.overlap != b.overlap ? a.overlap > b.overlap : a.spread < b.spread;
  });
  return out;
}

// The exact bound of one placement and the holders that attain it.
struct Scored {
  bool feasible = false;
  bool stopped = false;
  std::size_t bound = 0;
  std::vector<ModuleId> holder;  // per target module
  // The holders of the same matching with each move into T by a module that holds the robot together (an
  // articulation point outside T) priced one more: its cell must be refilled, or the target filled from
  // elsewhere. Not a bound, a better guess of the cheaper full goal; empty when no such module was matched.
  std::vector<ModuleId> holder_avoiding_cuts;
};

Scored score_placement(const graph::Configuration& robot, const graph::Configuration& target, const Kinds& kinds,
                       const std::vector<char>& cut, const graph::Pose& placement, const std::function<bool()>& stop) {
  Scored s;
  const std::size_t nb = target.module_count(), np = robot.module_count();
  std::vector<Cell> placed(nb);
  std::unordered_map<Cell, std::size_t, graph::CellHash> target_at;
  for (std::size_t i = 0; i < nb; ++i) {
    placed[i] = placement.apply(target.cell(ModuleId{static_cast<std::uint32_t>(i)}));
    target_at.emplace(placed[i], i);
  }
  std::vector<char> on_target(np, 0);
  std::size_t on_t = 0;
  std::vector<std::size_t> fixed_row(nb, np);  // the robot module fixed to each target module, np when none
  std::vector<char> fixed_col(np, 0);
  for (std::size_t j = 0; j < np; ++j) {
    const auto it = target_at.find(robot.cell(ModuleId{static_cast<std::uint32_t>(j)}));
    if (it == target_at.end()) continue;
    on_target[j] = 1;
    ++on_t;
    if (kinds.same[kinds.robot[j]][kinds.target[it->second]]) {
      fixed_row[it->second] = j;
      fixed_col[j] = 1;
    }
  }
  std::vector<std::size_t> rows, cols;
  for (std::size_t i = 0; i < nb; ++i)
    if (fixed_row[i] == np) rows.push_back(i);
  for (std::size_t j = 0; j < np; ++j)
    if (!fixed_col[j]) cols.push_back(j);
  const std::size_t k = rows.size(), m = cols.size();
  std::vector<std::int64_t> cost(k * m);
  for (std::size_t r = 0; r < k; ++r) {
    const std::size_t i = rows[r];
    for (std::size_t c = 0; c < m; ++c) {
      const std::size_t j = cols[c];
      cost[r * m + c] =
          kinds.serves[kinds.robot[j]][kinds.target[i]]
              ? move_distance(robot.cell(ModuleId{static_cast<std::uint32_t>(j)}), placed[i]) + 1 - on_target[j]
              : kForbidden;
    }
  }
  const auto match = detail::rectangular_hungarian_until(
      k, m, [&](std::size_t r, std::size_t c) { return cost[r * m + c]; }, stop);
  if (!match) {
    s.stopped = true;
    return s;
  }
  // bound = |robot ∩ T| + Σ (d − [on T]) over the matched pairs (fixed pairs: 0 − 1 each).
  std::int64_t total = static_cast<std::int64_t>(on_t) - static_cast<std::int64_t>(nb - k);
  s.holder.assign(nb, ModuleId{0});
  for (std::size_t i = 0; i < nb; ++i)
    if (fixed_row[i] != np) s.holder[i] = ModuleId{static_cast<std::uint32_t>(fixed_row[i])};
  for (std::size_t r = 0; r < k; ++r) {
    const std::int64_t c = cost[r * m + (*match)[r]];
    if (c >= kForbidden) return s;  // no compatible assignment at this placement
    total += c - 1;
    s.holder[rows[r]] = ModuleId{static_cast<std::uint32_t>(cols[(*match)[r]])};
  }
  s.feasible = true;
  s.bound = static_cast<std::size_t>(std::max<std::int64_t>(0, total));
  bool cut_matched = false;
  for (std::size_t r = 0; r < k; ++r)
    cut_matched = cut_matched || (cut[cols[(*match)[r]]] && !on_target[cols[(*match)[r]]]);
  if (!cut_matched) return s;
  const auto taxed = detail::rectangular_hungarian_until(
      k, m,
      [&](std::size_t r, std::size_t c) {
        const std::int64_t base = cost[r * m + c];
        return base >= kForbidden ? base : base + (cut[cols[c]] && !on_target[cols[c]] ? 1 : 0);
      },
      stop);
  if (!taxed) return s;
  s.holder_avoiding_cuts = s.holder;
  for (std::size_t r = 0; r < k; ++r)
    s.holder_avoiding_cuts[rows[r]] = ModuleId{static_cast<std::uint32_t>(cols[(*taxed)[r]])};
  return s;
}

}  // namespace

proofs::EmbeddingWitness placement_witness(const graph::Configuration& target, const std::vector<ModuleId>& holder) {
  proofs::EmbeddingWitness w;
  w.image = holder;
  for (const graph::Link& l : target.design().links()) {
    w.paths.push_back({l.a, l.b, {holder[l.a.index()], holder[l.b.index()]}});
  }
  return w;
}

namespace {

void add_note(FewerResult& out, const std::string& text) {
  if (!text.empty()) out.note += (out.note.empty() ? "" : "; ") + text;
}

// Throws InputError unless the target is at most as large as the robot, both are face-connected and the
// target's links join face-adjacent cells.
void check_fewer_input(const graph::Configuration& robot, const graph::Configuration& target) {
  const std::size_t nb = target.module_count(), np = robot.module_count();
  if (nb > np) {
    throw InputError("plan", "target",
                     "expected at most " + std::to_string(np) + " modules (the robot's), found " + std::to_string(nb));
  }
  if (nb == 0) throw InputError("plan", "target", "expected a target with at least one module");
  if (!face_connected(robot.cells())) throw InputError("plan", "robot", "expected a face-connected configuration");
  if (!face_connected(target.cells())) throw InputError("plan", "target", "expected a face-connected configuration");
  for (const graph::Link& l : target.design().links()) {
    const Cell d = target.cell(l.a) - target.cell(l.b);
    if (std::abs(d.x) + std::abs(d.y) + std::abs(d.z) != 1) {
      throw InputError("plan", "target.links",
                       "expected links between face-adjacent cells (a plan keeps face contact, not given links)");
    }
  }
}

// Already embedded: the witness from above says which modules play the target, and nothing moves. Returns
// whether the witness given was accepted (then `out` is the zero-move answer).
bool form_by_witness(const graph::Configuration& robot, const graph::Configuration& target, const PlanParams& params,
                     FewerResult& out) {
  if (const proofs::CheckResult ok = proofs::check_embedding(target.design(), robot.design(), *params.witness)) {
    out.already_embedded = true;
    out.witness = params.witness;
    out.witness_checked = true;
    out.target_assignment = params.witness->image;
    out.lower_bound = 0;
    out.final_configuration = robot;
    out.full_goal = robot;
    out.plan.status = Status::solved;
    out.plan.plan.actions.assign(robot.module_count(), 0);
    out.plan.plan.verified = true;
    out.plan.lower_bound = 0;
    out.plan.final_configuration = robot;
    out.plan.answered_by = "embedding";
    add_note(out, "the target already embeds in the robot (the witness given, checked): zero moves");
    return true;
  } else {
    add_note(out, "the embedding witness given is rejected (" + ok.reason + "); planning instead");
    return false;
  }
}

// A scored placement's full goal and what reaching it costs.
struct Choice {
  std::size_t at = 0;
  std::size_t bound = 0;
  std::size_t full_cost = 0;
  graph::Configuration full_goal;
  std::vector<ModuleId> holder;  // the robot module the placement's assignment gave each target module
};

// Each scored placement gets its full goal; the one whose full goal is cheapest to reach (plan()'s own bound,
// the spare cells included) is planned, ties to the smaller target bound. The stated bound is the least target
// bound over all scored placements, whichever is planned: it holds for any plan that forms the target there.
std::vector<Choice> score_choices(const graph::Configuration& robot, const graph::Configuration& target,
                                  const PlanParams& params, const std::vector<Candidate>& ranked, const Kinds& kinds,
                                  const mrs::Deadline& score_until, std::optional<std::size_t>& least,
                                  FewerResult& out) {
  const std::size_t np = robot.module_count();
  // How many placements are scored: a fixed count without a time limit (so that answers do not depend on the
  // machine's load): 12, or 6 above 1000 robot modules, where one scoring (a 300 × 4000 assignment and two full
  // goals' assignments) takes a few tenths of a second; with a limit, as many as a fifth of it allows.
  const std::size_t max_scored = np > 1000 ? 6 : 12;
  std::vector<Choice> choices;
  const std::function<bool()> stop = [&] { return params.deadline.expired(); };
  std::vector<char> cut(np, 0);
  for (const ModuleId a : graph::articulation_points(robot.design())) cut[a.index()] = 1;
  for (std::size_t c = 0; c < ranked.size() && c < max_scored; ++c) {
    if (c > 0 && score_until.expired()) break;
    Scored s = score_placement(robot, target, kinds, cut, ranked[c].placement, stop);
    if (s.stopped) break;
    ++out.placements_tried;
    if (!s.feasible) continue;
    least = least ? std::min(*least, s.bound) : s.bound;
    bool stopped = false;
    std::vector<std::pair<const std::vector<ModuleId>*, SpareRule>> ways;
    if (!s.holder_avoiding_cuts.empty()) ways.emplace_back(&s.holder_avoiding_cuts, SpareRule::peel_near);
    for (const SpareRule rule : {SpareRule::peel, SpareRule::grow, SpareRule::peel_near})
      ways.emplace_back(&s.holder, rule);
    for (const auto& [holder, rule] : ways) {
      graph::Configuration full = full_goal_of(robot, target, ranked[c].placement, *holder, rule);
      std::vector<Cell> cells = full.cells();
      std::sort(cells.begin(), cells.end());
      const bool repeated = std::any_of(choices.begin(), choices.end(), [&](const Choice& other) {
        std::vector<Cell> o = other.full_goal.cells();
        std::sort(o.begin(), o.end());
        return o == cells;
      });
      if (repeated) continue;  // a symmetry of the target, or both ways agree: the same full goal again
      const AssignmentResult a = params.deadline.bounded()
                                     ? min_cost_assignment(robot, full, kExactAssignmentLimit, params.deadline)
                                     : min_cost_assignment(robot, full);
      if (a.stopped) {
        stopped = true;
        break;
      }
      if (a.shortage) continue;
      choices.push_back({c, s.bound, a.cost, std::move(full), *holder});
    }
    if (stopped) break;
  }
  return choices;
}

// The planner's moves exceed a full goal's bound by a margin that differs from goal to goal: the few cheapest
// full goals are planned, each plan ended once the target is formed, beside the greedy's runs that form the target
// on the way (formed_by_greedy), and the shortest plan kept (the first goal always; the others while the counts or
// the time allow). Returns it, or nullopt with the last failure's note.
std::optional<Planned> plan_cheapest(const graph::Configuration& robot, const graph::Configuration& target,
                                     const PlanParams& params, const std::vector<Candidate>& ranked,
                                     const std::vector<Choice>& choices, std::size_t least,
                                     const mrs::Deadline& half_of_limit, std::string& last_failure) {
  const std::size_t np = robot.module_count();
  const std::size_t planned_max = np > 1000 ? 2 : 4;
  // The first full goal is planned under the caller's limit (none: plan()'s portfolio ends with its complete
  // fallback). With a time limit each further one runs inside half of it. Without one the work is bounded by
  // counts, not by the clock, so that the answer does not depend on the machine's load: each further goal gets the
  // greedy alone (its own node limits, no complete fallback), above 1000 modules one at most, and once the best plan
  // is within twice the bound two more up to 1000 modules, none above (three more at most).
  const std::size_t further_when_good = np > 1000 ? 0 : 2;
  std::optional<Planned> best;
  const detail::StopFn stop = [&] { return params.deadline.expired(); };
  const auto keep = [&](Planned p) {
    if (np <= kShortenEachModules) shorten_formed(robot, p, stop);
    if (!best || p.plan.plan.moves.size() < best->plan.plan.moves.size()) best = std::move(p);
  };
  std::size_t further = 0;
  // The target filled directly, once per placement and assignment (the full goals of one placement share them).
  for (std::size_t c = 0; c < choices.size(); ++c) {
    const auto same = [&](const Choice& o) { return o.at == choices[c].at && o.holder == choices[c].holder; };
    if (std::any_of(choices.begin(), choices.begin() + static_cast<std::ptrdiff_t>(c), same)) continue;
    if (std::optional<Planned> direct =
            formed_directly(robot, target, ranked[choices[c].at].placement, choices[c].holder, choices[c].full_goal)) {
      direct->choice = c;
      keep(std::move(*direct));
    }
  }
  for (std::size_t c = 0; c < choices.size() && c < planned_max; ++c) {
    if (best && best->plan.plan.moves.size() <= least) break;  // optimal already
    PlanParams pp = params;
    pp.placement = Placement::as_given;
    pp.assignment = Assignment::mincost;
    pp.witness.reset();
    if (c > 0) {
      const bool good = best && best->plan.plan.moves.size() <= 2 * least;
      if (good && further >= further_when_good) break;
      ++further;
      if (params.deadline.timed()) {
        pp.deadline = half_of_limit;
        if (pp.deadline.seconds_left(0.0) < 0.05 || pp.deadline.expired()) break;
      } else {
        pp.planner = Planner::greedy;
      }
    }
    const graph::Pose& placement = ranked[choices[c].at].placement;
    if (std::optional<Planned> formed = formed_by_greedy(robot, target, placement, choices[c].full_goal, stop)) {
      formed->choice = c;
      keep(std::move(*formed));
    }
    Planned p{c, plan(robot, choices[c].full_goal, pp), choices[c].full_goal};
    if (p.plan.status != Status::solved) {
      last_failure = p.plan.note;
      continue;
    }
    p.cut = cut_at_formed(robot, target, placement, p.full_goal, p.plan).value_or(0);
    keep(std::move(p));
  }
  // Small robots, still above twice the bound: the greedy's base orders on every other full goal scored (up to 4 per
  // placement), since which goal the greedy reaches cheaply is not the order of their bounds (table 100 -> cane 30,
  // before dead ends were finished as targets: 124 moves from a full goal whose bound is 99, where every run toward
  // the cheapest, 61, stopped 2 modules short).
  for (std::size_t c = planned_max; c < choices.size() && np <= kEveryGoalModules; ++c) {
    if (best && best->plan.plan.moves.size() <= 2 * least) break;
    if (std::optional<Planned> formed =
            formed_by_greedy(robot, target, ranked[choices[c].at].placement, choices[c].full_goal, stop)) {
      formed->choice = c;
      keep(std::move(*formed));
    }
  }
  if (best && np > kShortenEachModules) shorten_formed(robot, *best, stop);
  return best;
}

}  // namespace

FewerResult plan_fewer(const graph::Configuration& robot, const graph::Configuration& target,
                       const PlanParams& params) {
  const auto t0 = Clock::now();
  // Placements are scored for at most a fifth of a time limit; the full goals planned after the first get half.
  const mrs::Deadline score_until = params.deadline.share(0.2);
  const mrs::Deadline half_of_limit = params.deadline.share(0.5);
  FewerResult out;
  const auto note = [&](const std::string& text) { add_note(out, text); };
  const auto finish = [&](Status status) {
    out.status = status;
    out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return out;
  };
  const std::size_t nb = target.module_count();
  check_fewer_input(robot, target);

  if (params.witness && form_by_witness(robot, target, params, out)) return finish(Status::solved);

  const Kinds kinds = kinds_of(robot, target);
  const std::vector<Candidate> ranked = rank_placements(robot, target, kinds);
  std::optional<std::size_t> least;
  std::vector<Choice> choices = score_choices(robot, target, params, ranked, kinds, score_until, least, out);
  if (choices.empty()) {
    if (out.placements_tried == 0) {
      note("time limit reached while scoring the first placement (no lower bound computed)");
      return finish(Status::failed);
    }
    const std::string shortage = detail::function_shortage(robot, target, "robot", "target");
    note(shortage.empty() ? "no function-compatible assignment of the target's cells at the " +
                                std::to_string(out.placements_tried) + " placements tried"
                          : shortage);
    return finish(Status::infeasible);
  }
  out.lower_bound = *least;
  std::stable_sort(choices.begin(), choices.end(), [](const Choice& x, const Choice& y) {
    return x.full_cost != y.full_cost ? x.full_cost < y.full_cost : x.bound < y.bound;
  });

  std::string last_failure;
  std::optional<Planned> planned =
      plan_cheapest(robot, target, params, ranked, choices, *least, half_of_limit, last_failure);
  if (!planned) {
    note("the plan to the full goal: " + last_failure);
    return finish(Status::failed);
  }
  const Choice& chosen = choices[planned->choice];
  out.placement = ranked[chosen.at].placement;
  out.plan = std::move(planned->plan);
  out.full_goal = std::move(planned->full_goal);
  note("placement " + std::to_string(chosen.at + 1) + " of " + std::to_string(out.placements_tried) +
       " scored (compatible overlap " + std::to_string(ranked[chosen.at].overlap) + " of " + std::to_string(nb) +
       " cells, target bound " + std::to_string(chosen.bound) + "), least target bound " + std::to_string(*least) +
       "; its full goal (spare cells included) needs at least " + std::to_string(chosen.full_cost) +
       " moves, planned in " + std::to_string(out.plan.plan.moves.size()));
  if (planned->cut > 0) {
    note("the target was formed " + std::to_string(planned->cut) + " moves before the full goal: the plan ends there");
  }
  out.final_configuration = out.plan.final_configuration;
  out.target_assignment.assign(out.plan.plan.assignment.begin(), out.plan.plan.assignment.begin() + nb);
  // The witness of the target into the final configuration, checked by the independent checker.
  proofs::EmbeddingWitness w = placement_witness(target, out.target_assignment);
  const proofs::CheckResult ok = proofs::check_embedding(target.design(), out.final_configuration.design(), w);
  if (!ok) {
    note("internal error: the embedding checker rejected the final witness: " + ok.reason);
    return finish(Status::failed);
  }
  out.witness = std::move(w);
  out.witness_checked = true;
  return finish(Status::solved);
}

}  // namespace mrs::planning
