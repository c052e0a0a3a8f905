// SPDX-License-Identifier: BSD-3-Clause
// The spare cells of a goal with fewer modules (fewer_spare.hpp; the rules in fewer.cpp's opening comment).
#include "fewer_spare.hpp"

#include <algorithm>
#include <deque>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "mrs/graph/cell.hpp"

namespace mrs::planning::detail {
namespace {

using graph::Cell;
using graph::ModuleId;

using CellSet = std::unordered_set<Cell, graph::CellHash>;

// Breadth-first distances from T over the kept cells (T ∪ kept is connected when every kept cell has one).
std::unordered_map<Cell, int, graph::CellHash> distances_from(const CellSet& t_cells, const CellSet& kept) {
  std::unordered_map<Cell, int, graph::CellHash> dist;
  std::deque<Cell> queue;
  for (const Cell c : t_cells) {
    dist.emplace(c, 0);
    queue.push_back(c);
  }
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (const Cell d : graph::kDirections) {
      const Cell n = c + d;
      if (!kept.contains(n) || dist.contains(n)) continue;
      dist.emplace(n, dist.at(c) + 1);
      queue.push_back(n);
    }
  }
  return dist;
}

// The leaving modules' cells given up, farthest from T first, where the rest stays connected: `drop` of them,
// or every one that can go with `grow`. Returns how many of the `drop` are still to go.
std::size_t give_up_leaving(const std::unordered_map<Cell, std::size_t, graph::CellHash>& spare_at,
                            const std::vector<char>& leaves, const CellSet& t_cells, CellSet& kept, std::size_t drop,
                            bool grow) {
  const auto dist = distances_from(t_cells, kept);
  std::vector<Cell> leaving;
  for (const auto& [c, j] : spare_at)
    if (leaves[j]) leaving.push_back(c);
  std::sort(leaving.begin(), leaving.end(), [&](Cell a, Cell b) {
    const int da = dist.at(a), db = dist.at(b);
    return da != db ? da > db : a < b;
  });
  for (const Cell c : leaving) {
    if (drop == 0 && !grow) break;
    kept.erase(c);
    if (distances_from(t_cells, kept).size() == t_cells.size() + kept.size()) {
      if (drop > 0) --drop;
    } else {
      kept.insert(c);
    }
  }
  return drop;
}

// `grow`'s second half: each module displaced from T (on a target cell, holding none) given the nearest free
// cell beside the structure, until there are `spare` kept cells.
void keep_beside_displaced(const graph::Configuration& robot, const std::vector<ModuleId>& holder,
                           const CellSet& t_cells, CellSet& kept, std::size_t spare) {
  const std::size_t np = robot.module_count();
  std::vector<char> holds(np, 0);
  for (const ModuleId h : holder) holds[h.index()] = 1;
  std::vector<Cell> displaced;
  for (std::size_t j = 0; j < np; ++j) {
    const Cell c = robot.cell(ModuleId{static_cast<std::uint32_t>(j)});
    if (t_cells.contains(c) && !holds[j]) displaced.push_back(c);
  }
  std::sort(displaced.begin(), displaced.end());
  const auto in_structure = [&](Cell c) { return t_cells.contains(c) || kept.contains(c); };
  for (const Cell from : displaced) {
    if (kept.size() >= spare) break;
    // Breadth-first over the lattice from the displaced module's cell to the nearest free cell beside the
    // structure (bounded: the structure's own boundary is never far).
    std::deque<Cell> queue{from};
    CellSet seen{from};
    std::optional<Cell> found;
    while (!queue.empty() && !found && seen.size() < 20'000) {
      const Cell c = queue.front();
      queue.pop_front();
      for (const Cell d : graph::kDirections) {
        const Cell n = c + d;
        if (!seen.insert(n).second) continue;
        if (!in_structure(n)) {
          bool beside = false;
          for (const Cell e : graph::kDirections) beside = beside || in_structure(n + e);
          if (beside) {
            found = n;
            break;
          }
        }
        queue.push_back(n);
      }
    }
    if (found) kept.insert(*found);
  }
}

// The kept cells in order of their breadth-first distance (over T and the kept cells) from `near`, nearest first.
std::vector<Cell> nearest_to(const std::vector<Cell>& near, const CellSet& t_cells, const CellSet& kept) {
  std::unordered_map<Cell, int, graph::CellHash> dist;
  std::deque<Cell> queue;
  std::vector<Cell> order;
  for (const Cell c : near) {
    if (dist.emplace(c, 0).second) queue.push_back(c);
  }
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    if (kept.contains(c)) order.push_back(c);
    for (const Cell d : graph::kDirections) {
      const Cell n = c + d;
      if ((!kept.contains(n) && !t_cells.contains(n)) || dist.contains(n)) continue;
      dist.emplace(n, dist.at(c) + 1);
      queue.push_back(n);
    }
  }
  return order;
}

// Gives up `drop` kept cells, nearest to `near` first, each only where T and the rest stay connected. Returns how
// many are still to go.
std::size_t give_up_near(const std::vector<Cell>& near, const CellSet& t_cells, CellSet& kept, std::size_t drop) {
  for (const Cell c : nearest_to(near, t_cells, kept)) {
    if (drop == 0) break;
    if (std::find(near.begin(), near.end(), c) != near.end()) continue;
    kept.erase(c);
    if (distances_from(t_cells, kept).size() == t_cells.size() + kept.size()) {
      --drop;
    } else {
      kept.insert(c);
    }
  }
  return drop;
}

// Exactly `spare` kept cells: the nearest free cells beside the structure added while some are missing (never,
// by the counts, unless a search was cut short), then the farthest from T dropped while there are too many.
void settle_spare_count(const CellSet& t_cells, CellSet& kept, std::size_t spare) {
  while (kept.size() < spare) {
    std::optional<Cell> found;
    for (const Cell c : t_cells) {
      for (const Cell d : graph::kDirections) {
        if (!t_cells.contains(c + d) && !kept.contains(c + d)) found = c + d;
      }
      if (found) break;
    }
    if (!found) {
      for (const Cell c : kept) {
        for (const Cell d : graph::kDirections) {
          if (!t_cells.contains(c + d) && !kept.contains(c + d)) found = c + d;
        }
        if (found) break;
      }
    }
    kept.insert(*found);
  }
  std::size_t drop = kept.size() - spare;
  while (drop > 0) {
    const auto dist = distances_from(t_cells, kept);
    Cell far{};
    int best = -1;
    for (const Cell c : kept) {
      const int d = dist.at(c);
      if (d > best || (d == best && c < far)) {
        best = d;
        far = c;
      }
    }
    kept.erase(far);
    --drop;
  }
}

}  // namespace

// The full goal: T plus the robot's cells outside T, peeled down to n_p cells (see the file comment).
// `grow`: the second way, every leaving module's cell given up where the robot stays connected, and the modules
// displaced from T each given the nearest free cell beside the structure instead (a cell next to it, usually).
graph::Configuration full_goal_of(const graph::Configuration& robot, const graph::Configuration& target,
                                  const graph::Pose& placement, const std::vector<ModuleId>& holder, SpareRule rule) {
  const bool grow = rule == SpareRule::grow;
  const std::size_t nb = target.module_count(), np = robot.module_count();
  CellSet t_cells;
  std::vector<graph::Module> modules;
  for (std::size_t i = 0; i < nb; ++i) {
    graph::Module m = target.design().module(ModuleId{static_cast<std::uint32_t>(i)});
    m.label = graph::ModuleLabel(static_cast<std::uint64_t>(i));
    m.cell = placement.apply(*m.cell);
    m.energy.reset();
    t_cells.insert(*m.cell);
    modules.push_back(std::move(m));
  }
  std::vector<char> leaves(np, 0);
  for (const ModuleId h : holder) leaves[h.index()] = 1;
  // S0 and whose cells they are.
  std::unordered_map<Cell, std::size_t, graph::CellHash> spare_at;  // cell -> robot module
  for (std::size_t j = 0; j < np; ++j) {
    const Cell c = robot.cell(ModuleId{static_cast<std::uint32_t>(j)});
    if (!t_cells.contains(c)) spare_at.emplace(c, j);
  }
  std::size_t drop = spare_at.size() - (np - nb);
  CellSet kept;
  for (const auto& [c, j] : spare_at) kept.insert(c);
  if (drop > 0 || grow) drop = give_up_leaving(spare_at, leaves, t_cells, kept, drop, grow);
  if (drop > 0 && rule == SpareRule::peel_near) {
    std::vector<Cell> stayed;  // the leaving modules' cells that had to stay
    for (const auto& [c, j] : spare_at)
      if (leaves[j] && kept.contains(c)) stayed.push_back(c);
    std::sort(stayed.begin(), stayed.end());
    if (!stayed.empty()) give_up_near(stayed, t_cells, kept, drop);
  }
  if (grow && kept.size() < np - nb) keep_beside_displaced(robot, holder, t_cells, kept, np - nb);
  settle_spare_count(t_cells, kept, np - nb);
  std::vector<Cell> spare(kept.begin(), kept.end());
  std::sort(spare.begin(), spare.end());
  for (const Cell c : spare) {
    graph::Module m;
    m.label = graph::ModuleLabel(static_cast<std::uint64_t>(modules.size()));
    m.cell = c;
    modules.push_back(std::move(m));
  }
  return graph::Configuration::from_design(
      graph::Design::with_face_links(target.design().name() + "+spare", std::move(modules)));
}

}  // namespace mrs::planning::detail
