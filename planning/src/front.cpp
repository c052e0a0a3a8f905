// SPDX-License-Identifier: BSD-3-Clause
// A native parallel planner (docs/design/planning.md, "Parallel steps"): whole fronts of modules flow along the surface
// at once.
//
// Method. A module is settled when it stands on a placed goal cell whose goal module has exactly its functions;
// the others must move, and the goal cells without a settled module (the holes) must be filled, kind by kind.
// Each step recomputes, per function kind, a distance field over the cells around the robot: the fewest legal
// moves from a cell to a hole of that kind with the robot as it stands (a reverse breadth-first search from the
// holes over slides and convex transitions). With assigned targets it also computes one such field per hole and
// matches the unsettled modules with the holes, per kind, by the Hungarian algorithm on distance^p + distance (a
// large p approaches the bottleneck assignment, which bounds the steps); through the holes, a hole's field also
// starts from the other empty goal cells of its kind, each with its distance to the hole through empty goal cells as
// a head start, so that a mid-air hole is approached through the holes that lead to it. With routed targets
// (front_routes.cpp) one matching is kept across steps, each module follows its own A* route, and placed modules step
// into the holes that come to meet far or buried modules. Then every unsettled module,
// farthest first, takes one move down its hole's field (else down its kind's) if the move is legal against the modules
// that stay, uses no cell another move of the step uses, moves no module another move leans on, and leaves the modules
// that stay connected (the local test, else a breadth-first search). A module that reaches a hole of its kind
// settles there. No settled module moves (but for the rising holes of routed targets), so this is incomplete: when a
// step finds no move (a front walled in) or the step cap is reached it gives up, and plan_parallel finishes or keeps
// the scheduled sequential plan. Every plan it returns is checked by the caller.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <unordered_map>
#include <vector>

#include "function_kinds.hpp"
#include "hungarian.hpp"
#include "mrs/planning/schedule.hpp"
#include "front_internal.hpp"
#include "step_lattice.hpp"

namespace mrs::planning {

namespace detail {
// The legal moves from `from` with the robot as it stands (the module on `from` does not lean on itself).
void options_from(const Lattice& lat, Cell from, std::vector<Option>& out) {
  const auto occupied = [&](Cell c) { return lat.at.get(c) != Holders::kEmpty; };
  out.clear();
  for (const Cell d : kUnitSteps) {
    const Cell to = from + d;
    if (occupied(to)) continue;
    for (const Cell nrm : kUnitSteps) {
      if (!perpendicular(d, nrm)) continue;
      if (occupied(from + nrm) && occupied(to + nrm)) {
        Option o{to, MoveKind::slide};
        o.leans = {from + nrm, to + nrm};
        o.lean_count = 2;
        out.push_back(o);
        break;
      }
    }
  }
  for (const Cell d : kUnitSteps) {
    for (const Cell m : kUnitSteps) {
      if (!perpendicular(d, m)) continue;
      // Pivot from + m, corner from + d, target from + d + m.
      const Cell pivot = from + m;
      const Cell corner = from + d;
      const Cell to = from + d + m;
      if (!occupied(pivot) || occupied(corner) || occupied(to)) continue;
      Option o{to, MoveKind::convex};
      o.leans = {pivot, pivot};
      o.lean_count = 1;
      o.corners[o.corner_count++] = corner;
      // The other decomposition's corner, from + m, is the pivot (occupied): it is never legal, never used.
      out.push_back(o);
    }
  }
}
}  // namespace detail

namespace {

using detail::Box;
using detail::Fronts;
using detail::Holders;
using detail::kUnitSteps;
using detail::Lattice;
using detail::Option;
using detail::options_from;
using detail::perpendicular;
using graph::Cell;
using Clock = std::chrono::steady_clock;

// A distance field: the fewest legal moves from a cell to one of the sources (empty cells) with the robot as it
// stands, plus that source's head start (a reverse breadth-first search, level by level, a source entering at the
// level of its head start).
// With `label`, each reached cell also gets the goal index of the source it was reached from.
void fill_field_from(const Fronts& fr, std::vector<std::pair<Cell, std::int32_t>> sources, std::vector<std::int32_t>& f,
                     std::vector<std::int32_t>* label = nullptr) {
  const Box& box = fr.box;
  const auto occupied = [&](Cell c) { return fr.occupied(c); };
  f.assign(box.volume(), -1);
  if (label != nullptr) label->assign(box.volume(), -1);
  std::sort(sources.begin(), sources.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  std::size_t next_source = 0;
  std::vector<Cell> level, following;
  for (std::int32_t dt = 0; next_source < sources.size() || !level.empty(); ++dt) {
    for (; next_source < sources.size() && sources[next_source].second <= dt; ++next_source) {
      const std::size_t i = static_cast<std::size_t>(box.index(sources[next_source].first));
      if (f[i] >= 0) continue;
      f[i] = dt;
      if (label != nullptr) (*label)[i] = static_cast<std::int32_t>(fr.goal_at.at(sources[next_source].first));
      level.push_back(sources[next_source].first);
    }
    following.clear();
    Cell from_cell{};
    const auto reach = [&](Cell c) {
      const std::int64_t i = box.index(c);
      if (i < 0 || f[static_cast<std::size_t>(i)] >= 0) return;
      f[static_cast<std::size_t>(i)] = dt + 1;
      if (label != nullptr)
        (*label)[static_cast<std::size_t>(i)] = (*label)[static_cast<std::size_t>(box.index(from_cell))];
      if (!occupied(c)) following.push_back(c);
    };
    for (const Cell t : level) {
      from_cell = t;
      for (const Cell d : kUnitSteps) {
        // Slides c -> t = c + d.
        const Cell c = t - d;
        for (const Cell nrm : kUnitSteps) {
          if (perpendicular(d, nrm) && occupied(c + nrm) && occupied(t + nrm)) {
            reach(c);
            break;
          }
        }
        // Convex c -> t = c + d + m with pivot c + m and corner c + d.
        for (const Cell m : kUnitSteps) {
          if (!perpendicular(d, m)) continue;
          const Cell cc = t - d - m;
          if (occupied(cc + m) && !occupied(cc + d)) reach(cc);
        }
      }
    }
    level.swap(following);
  }
}

// The way to hole h through the holes: every empty goal cell of h's kind, with its distance to h through empty goal
// cells as its head start (h itself 0). A hole in mid-air cannot be reached until a neighbour is filled; a module
// heading for it goes to the fillable hole of its kind nearest it along the goal, and filling that hole brings h
// one layer nearer.
std::vector<std::pair<Cell, std::int32_t>> way_to(const Fronts& fr, std::size_t h) {
  std::vector<std::pair<Cell, std::int32_t>> sources{{fr.placed[h], 0}};
  std::unordered_map<std::size_t, std::int32_t> dist{{h, 0}};
  std::deque<std::size_t> queue{h};
  while (!queue.empty()) {
    const std::size_t g = queue.front();
    queue.pop_front();
    for (const Cell d : kUnitSteps) {
      const auto it = fr.goal_at.find(fr.placed[g] + d);
      if (it == fr.goal_at.end() || fr.occupied(fr.placed[it->second]) || dist.contains(it->second)) continue;
      const std::int32_t dg = dist[g] + 1;
      dist.emplace(it->second, dg);
      queue.push_back(it->second);
      if (fr.goal_kind[it->second] == fr.goal_kind[h]) sources.emplace_back(fr.placed[it->second], dg);
    }
  }
  return sources;
}

// Kind k's distance field: to the nearest open hole of kind k.
void fill_field(const Fronts& fr, std::size_t k, std::vector<std::int32_t>& f) {
  std::vector<Cell> sources;
  for (std::size_t g = 0; g < fr.placed.size(); ++g) {
    if (!fr.filled[g] && fr.goal_kind[g] == k && !fr.occupied(fr.placed[g])) sources.push_back(fr.placed[g]);
  }
  std::vector<std::pair<Cell, std::int32_t>> at_once;
  for (const Cell c : sources) at_once.emplace_back(c, 0);
  fill_field_from(fr, std::move(at_once), f);
}

// Per kind, the unsettled modules matched one for one with the open holes by the Hungarian algorithm on
// cost = (surface distance to the hole)^power: a large power approaches the bottleneck assignment (the least largest
// distance, which bounds the steps), the sum breaking its ties. A hole a module cannot reach now costs as if it were
// far. field_of[m]: the field of m's hole (null when the hole is held by a module of another kind).
void assign_targets(const Fronts& fr, const std::vector<std::uint32_t>& unsettled, std::size_t kind_count,
                    const FrontParams& params, std::vector<std::vector<std::int32_t>>& hole_fields,
                    std::vector<const std::vector<std::int32_t>*>& field_of) {
  hole_fields.resize(fr.placed.size());
  for (std::size_t k = 0; k < kind_count; ++k) {
    std::vector<std::uint32_t> movers;
    for (const std::uint32_t m : unsettled) {
      if (fr.module_kind[m] == k) movers.push_back(m);
    }
    if (movers.empty()) continue;
    std::vector<std::size_t> holes;
    for (std::size_t g = 0; g < fr.placed.size(); ++g) {
      if (fr.filled[g] || fr.goal_kind[g] != k) continue;
      holes.push_back(g);
      if (fr.occupied(fr.placed[g])) {
        hole_fields[g].clear();
      } else {
        fill_field_from(
            fr, params.through_holes ? way_to(fr, g) : std::vector<std::pair<Cell, std::int32_t>>{{fr.placed[g], 0}},
            hole_fields[g]);
      }
    }
    if (holes.size() < movers.size()) continue;  // never: counts match one for one
    const auto cost = [&](std::size_t i, std::size_t j) -> std::int64_t {
      const std::vector<std::int32_t>& f = hole_fields[holes[j]];
      const Cell a = fr.where[movers[i]];
      std::int64_t d = f.empty() ? -1 : f[static_cast<std::size_t>(fr.box.index(a))];
      if (d < 0) {
        const Cell b = fr.placed[holes[j]];
        d = 100 + 4 * (std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z));
      }
      std::int64_t c = 1;
      for (int p = 0; p < std::clamp(params.power, 1, 6); ++p) c *= d;
      return c + d;
    };
    const std::vector<std::size_t> col =
        *detail::rectangular_hungarian_until(movers.size(), holes.size(), cost, [] { return false; });
    for (std::size_t i = 0; i < movers.size(); ++i) {
      const std::vector<std::int32_t>& f = hole_fields[holes[col[i]]];
      field_of[movers[i]] = f.empty() ? nullptr : &f;
    }
  }
}

// Per kind, the unsettled modules matched with the open holes greedily, nearest pair first, in rounds: each round
// fills the field of the holes still unclaimed (labelled by the hole each cell is nearest), and every such hole is
// claimed by the unclaimed module nearest it, which heads down that round's field (whose nearest source is that
// hole). The modules left after `rounds` rounds follow the last round's field. Unlike the nearest holes, two modules
// no longer chase one hole (at 4000 modules the nearest holes leave a third of the holes after 30 steps, and their
// modules chase one another round the few left); unlike the assignment, no field per hole and no O(n^3) matching.
void claim_targets(const Fronts& fr, const std::vector<std::uint32_t>& unsettled, std::size_t kind_count,
                   std::size_t rounds, std::vector<std::vector<std::int32_t>>& round_fields,
                   std::vector<const std::vector<std::int32_t>*>& field_of) {
  round_fields.resize(kind_count * rounds);
  std::vector<std::int32_t> label;
  for (std::size_t k = 0; k < kind_count; ++k) {
    std::vector<std::uint32_t> movers;
    for (const std::uint32_t m : unsettled) {
      if (fr.module_kind[m] == k) movers.push_back(m);
    }
    std::vector<std::pair<Cell, std::int32_t>> holes;
    for (std::size_t g = 0; g < fr.placed.size(); ++g) {
      if (!fr.filled[g] && fr.goal_kind[g] == k && !fr.occupied(fr.placed[g])) holes.emplace_back(fr.placed[g], 0);
    }
    for (std::size_t r = 0; r < rounds && !movers.empty() && !holes.empty(); ++r) {
      std::vector<std::int32_t>& f = round_fields[k * rounds + r];
      fill_field_from(fr, holes, f, &label);
      // Per hole, its nearest module (ties: the smaller id).
      std::unordered_map<std::int32_t, std::pair<std::int32_t, std::uint32_t>> nearest;
      for (const std::uint32_t m : movers) {
        const std::int64_t i = fr.box.index(fr.where[m]);
        if (i < 0 || f[static_cast<std::size_t>(i)] <= 0) continue;
        field_of[m] = &f;
        const std::pair<std::int32_t, std::uint32_t> here{f[static_cast<std::size_t>(i)], m};
        const auto [it, inserted] = nearest.emplace(label[static_cast<std::size_t>(i)], here);
        if (!inserted && here < it->second) it->second = here;
      }
      if (nearest.empty()) break;
      std::unordered_map<std::uint32_t, char> claimed;
      for (const auto& [g, dm] : nearest) claimed.emplace(dm.second, 1);
      std::erase_if(movers, [&](std::uint32_t m) { return claimed.contains(m); });
      std::erase_if(holes,
                    [&](const auto& h) { return nearest.contains(static_cast<std::int32_t>(fr.goal_at.at(h.first))); });
    }
  }
}

// One step's moves: every unsettled module, farthest first, takes one move down its field if the move is legal
// against the modules that stay, uses no cell another move uses, moves no module another move leans on, and
// leaves the modules that stay connected.
std::vector<std::pair<std::uint32_t, Option>> choose_moves(
    Fronts& fr, std::vector<std::uint32_t>& unsettled, const std::vector<const std::vector<std::int32_t>*>& field_of,
    const std::vector<const std::vector<std::int32_t>*>& fallback_of,
    std::unordered_map<Cell, char, graph::CellHash>& used, std::unordered_map<Cell, char, graph::CellHash>& leaned,
    std::uint64_t seed, std::size_t search_cap, detail::Routes* routes, std::size_t step_no) {
  const Box& box = fr.box;
  Lattice& lat = fr.lat;
  // Farthest first.
  const auto value = [&](std::uint32_t m) {
    // Routed: the longest way still to go first (a route's length, else the move distance to the hole).
    if (routes != nullptr && !routes->path[m].empty()) return static_cast<std::int32_t>(routes->path[m].size());
    if (routes != nullptr && routes->target_of[m] != detail::kUnmatched)
      return static_cast<std::int32_t>(move_distance(fr.where[m], fr.placed[routes->target_of[m]]));
    const std::int64_t i = box.index(fr.where[m]);
    return i < 0 || field_of[m] == nullptr ? -1 : (*field_of[m])[static_cast<std::size_t>(i)];
  };
  // Ties by module id, or by a hash of it and the seed (splitmix64's finaliser).
  const auto tie = [seed](std::uint32_t m) {
    std::uint64_t z = m + seed * 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return seed == 0 ? static_cast<std::uint64_t>(m) : z ^ (z >> 31);
  };
  std::sort(unsettled.begin(), unsettled.end(), [&](std::uint32_t a, std::uint32_t b) {
    const auto va = value(a), vb = value(b);
    return va != vb ? va > vb : tie(a) < tie(b);
  });
  used.clear();
  leaned.clear();
  std::vector<std::pair<std::uint32_t, Option>> chosen;
  std::size_t searches = 0;
  // Whether the step allows move o: its cells unused by the step's other moves, its supports staying.
  const auto allowed = [&](const Option& o) { return step_allows(o, used, lat); };
  // A move one level down field f from `from` that the step allows, if any.
  std::vector<Option> opts;
  const auto down = [&](const std::vector<std::int32_t>* f, Cell from) -> const Option* {
    if (f == nullptr) return nullptr;
    const std::int64_t at = box.index(from);
    const std::int32_t v = at < 0 ? -1 : (*f)[static_cast<std::size_t>(at)];
    if (v <= 0) return nullptr;  // unreachable (or already on a hole of another kind's field)
    for (const Option& o : opts) {
      const std::int64_t i = box.index(o.to);
      if (i < 0 || (*f)[static_cast<std::size_t>(i)] != v - 1) continue;
      if (allowed(o)) return &o;
    }
    return nullptr;
  };
  for (const std::uint32_t m : unsettled) {
    const Cell from = fr.where[m];
    if (leaned.contains(from) || used.contains(from)) continue;  // another move of this step leans on it or uses it
    options_from(lat, from, opts);
    const Option* pick = nullptr;
    // Routed: the next move of m's own route when the step allows it (else m waits); no route: the fields.
    const std::optional<Cell> next =
        routes == nullptr ? std::nullopt : detail::next_on_route(fr, *routes, m, opts, step_no);
    if (next) {
      for (const Option& o : opts) {
        if (o.to == *next && allowed(o)) {
          pick = &o;
          break;
        }
      }
    } else {
      pick = down(field_of[m], from);
      if (pick == nullptr && fallback_of[m] != field_of[m]) pick = down(fallback_of[m], from);
    }
    if (pick == nullptr) continue;
    bool keeps = lat.joined_locally(from);
    if (!keeps && searches < search_cap) {
      ++searches;
      keeps = lat.static_connected_without(from);
    }
    if (!keeps) continue;
    lat.moving[m] = 1;
    if (routes != nullptr) {
      if (next) {
        routes->path[m].pop_back();
      } else {
        routes->path[m].clear();
      }
    }
    used.emplace(from, 1);
    used.emplace(pick->to, 1);
    for (std::size_t k = 0; k < pick->corner_count; ++k) used.emplace(pick->corners[k], 1);
    for (std::size_t k = 0; k < pick->lean_count; ++k) leaned.emplace(pick->leans[k], 1);
    chosen.emplace_back(m, *pick);
  }
  if (routes != nullptr && routes->bubbles)
    detail::choose_bubbles(fr, *routes, used, leaned, chosen, step_no, searches, search_cap);
  return chosen;
}

// The step's moves made at once, as one parallel step of the plan; a module that reaches a hole of its kind
// settles there.
void make_moves(Fronts& fr, const std::vector<std::pair<std::uint32_t, Option>>& chosen, Plan& plan,
                detail::Routes* routes) {
  std::vector<std::size_t> indices;
  for (const auto& [m, o] : chosen) {
    fr.lat.at.set(fr.where[m], Holders::kEmpty);
    // A placed module stepping into a hole beside it (routed targets, bubbles): its goal cell becomes the hole.
    if (fr.settled[m]) {
      const std::size_t g = fr.goal_at.at(fr.where[m]);
      const std::size_t h = fr.goal_at.at(o.to);
      fr.filled[g] = 0;
      fr.filled[h] = 1;
      if (routes != nullptr) detail::bubble_routed(*routes, m, g, h);
    }
  }
  for (const auto& [m, o] : chosen) {
    indices.push_back(plan.moves.size());
    plan.moves.push_back({graph::ModuleId{m}, fr.where[m], o.to, o.kind});
    ++plan.actions[m];
    fr.where[m] = o.to;
    fr.lat.at.set(o.to, m);
    fr.lat.moving[m] = 0;
    const auto it = fr.goal_at.find(o.to);
    if (!fr.settled[m] && it != fr.goal_at.end() && !fr.filled[it->second] &&
        fr.goal_kind[it->second] == fr.module_kind[m]) {
      fr.settled[m] = 1;
      fr.filled[it->second] = 1;
      if (routes != nullptr) detail::settle_routed(*routes, m, it->second);
    }
  }
  plan.steps->push_back(std::move(indices));
}

// The start robot on a lattice over a box around both shapes, the modules already on a goal cell of their kind
// settled; nullopt when the kinds do not match one for one or the box is too large.
std::optional<Fronts> open_fronts(const graph::Configuration& start, const graph::Configuration& goal,
                                  const graph::Pose& placement, detail::FunctionKinds& kinds) {
  const std::size_t n = start.module_count();
  // Function kinds: exact function sets.
  const auto kind_of = [&](const graph::FunctionSet& f) { return kinds.of(f); };
  std::vector<std::size_t> module_kind, goal_kind;
  for (const graph::Module& m : start.design().modules()) module_kind.push_back(kind_of(m.functions));
  std::vector<Cell> placed;
  for (const graph::Module& m : goal.design().modules()) {
    goal_kind.push_back(kind_of(m.functions));
    placed.push_back(placement.apply(*m.cell));
  }
  {
    std::vector<std::size_t> a(kinds.size(), 0), b(kinds.size(), 0);
    for (const std::size_t k : module_kind) ++a[k];
    for (const std::size_t k : goal_kind) ++b[k];
    if (a != b) return std::nullopt;  // the kinds do not match one for one
  }
  std::vector<Cell> where = start.cells();
  Cell low = where.front();
  Cell high = low;
  const auto extend = [&](Cell c, int margin) {
    low = {std::min(low.x, c.x - margin), std::min(low.y, c.y - margin), std::min(low.z, c.z - margin)};
    high = {std::max(high.x, c.x + margin), std::max(high.y, c.y + margin), std::max(high.z, c.z + margin)};
  };
  for (const Cell c : where) extend(c, 3);
  for (const Cell c : placed) extend(c, 3);
  Box box{low, high.x - low.x + 1, high.y - low.y + 1, high.z - low.z + 1};
  if (box.volume() > (std::size_t{1} << 23)) return std::nullopt;
  std::optional<Fronts> out(std::in_place, Holders(low, high));
  Fronts& fr = *out;
  fr.box = box;
  Lattice& lat = fr.lat;
  lat.moving.assign(n, 0);
  lat.seen.assign(n, 0);
  for (std::size_t m = 0; m < n; ++m) lat.at.set(where[m], static_cast<std::uint32_t>(m));

  for (std::size_t g = 0; g < placed.size(); ++g) fr.goal_at.emplace(placed[g], g);
  fr.settled.assign(n, 0);
  fr.filled.assign(placed.size(), 0);
  for (std::size_t m = 0; m < n; ++m) {
    const auto it = fr.goal_at.find(where[m]);
    if (it != fr.goal_at.end() && goal_kind[it->second] == module_kind[m]) {
      fr.settled[m] = 1;
      fr.filled[it->second] = 1;
    }
  }
  fr.module_kind = std::move(module_kind);
  fr.goal_kind = std::move(goal_kind);
  fr.placed = std::move(placed);
  fr.where = std::move(where);
  return out;
}

// Whether the last `window` steps settled fewer than `least` modules together (never with window 0).
bool stalled(const std::vector<std::size_t>& unsettled_before, std::size_t unsettled, std::size_t window,
             std::size_t least) {
  if (window == 0 || unsettled_before.size() < window) return false;
  return unsettled_before[unsettled_before.size() - window] - unsettled < least;
}

}  // namespace

std::optional<FrontPlan> plan_fronts(const graph::Configuration& start, const graph::Configuration& goal,
                                     const graph::Pose& placement, const mrs::Deadline& deadline, std::size_t max_steps,
                                     const FrontParams& params) {
  const std::size_t n = start.module_count();
  if (n < 2 || n != goal.module_count()) return std::nullopt;
  detail::FunctionKinds kinds;
  std::optional<Fronts> opened = open_fronts(start, goal, placement, kinds);
  if (!opened) return std::nullopt;
  Fronts& fr = *opened;

  // Fields change every step, so modules could chase one another for ever: a cap whatever the caller asks.
  max_steps = std::min(max_steps, 200 + 8 * n);
  Plan plan;
  plan.placement = placement;
  plan.actions.assign(n, 0);
  plan.steps.emplace();
  std::vector<std::vector<std::int32_t>> fields(kinds.size());
  std::vector<std::vector<std::int32_t>> hole_fields;
  std::vector<const std::vector<std::int32_t>*> field_of(n, nullptr), fallback_of(n, nullptr);
  std::unordered_map<Cell, char, graph::CellHash> used;
  std::unordered_map<Cell, char, graph::CellHash> leaned;
  std::vector<std::size_t> unsettled_before;  // per step made, the modules unsettled before it
  std::optional<detail::Routes> routes;
  if (params.targets == FrontParams::Targets::routed) {
    routes.emplace();
    routes->expansions = params.route_expansions;
  }
  detail::Routes* const routed = routes ? &*routes : nullptr;
  for (std::size_t step_no = 0;; ++step_no) {
    std::vector<std::uint32_t> unsettled;
    for (std::size_t m = 0; m < n; ++m) {
      if (!fr.settled[m]) unsettled.push_back(static_cast<std::uint32_t>(m));
    }
    if (unsettled.empty()) break;
    if (step_no == max_steps || deadline.expired()) return std::nullopt;
    if (stalled(unsettled_before, unsettled.size(), params.stall_window, params.stall_settled)) {
      return FrontPlan{std::move(plan), false, unsettled.size()};
    }
    unsettled_before.push_back(unsettled.size());
    if (routed != nullptr && (step_no == 0 || (params.rematch_every > 0 && step_no % params.rematch_every == 0)))
      detail::assign_routes(fr, kinds.size(), *routed);
    // The fields of the kinds still moving (nearest open hole), and with assigned targets each module's own.
    std::vector<char> wanted(kinds.size(), 0);
    for (const std::uint32_t m : unsettled) wanted[fr.module_kind[m]] = 1;
    for (std::size_t k = 0; k < kinds.size(); ++k) {
      if (wanted[k]) fill_field(fr, k, fields[k]);
    }
    for (const std::uint32_t m : unsettled) field_of[m] = fallback_of[m] = &fields[fr.module_kind[m]];
    if (params.targets == FrontParams::Targets::assigned) {
      assign_targets(fr, unsettled, kinds.size(), params, hole_fields, field_of);
    } else if (params.targets == FrontParams::Targets::claimed) {
      claim_targets(fr, unsettled, kinds.size(), params.claim_rounds, hole_fields, field_of);
    }
    const auto chosen = choose_moves(fr, unsettled, field_of, fallback_of, used, leaned, params.seed,
                                     params.connectivity_searches, routed, step_no);
    if (chosen.empty()) {
      return FrontPlan{std::move(plan), false, unsettled.size()};
    }
    make_moves(fr, chosen, plan, routed);
  }
  plan.assignment.assign(fr.placed.size(), graph::ModuleId{0});
  for (std::size_t g = 0; g < fr.placed.size(); ++g) {
    const std::uint32_t m = fr.lat.at.get(fr.placed[g]);
    if (m == Holders::kEmpty) return std::nullopt;
    plan.assignment[g] = graph::ModuleId{m};
  }
  return FrontPlan{std::move(plan), true, 0};
}

}  // namespace mrs::planning
