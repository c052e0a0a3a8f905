// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/graph/generators.hpp"

#include <random>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"
#include "mrs/core/random.hpp"
#include "mrs/graph/algorithms.hpp"

namespace mrs::graph {
namespace {

// GCC 12 at -O1 (the asan-ubsan preset) reports -Wmaybe-uninitialized inside libstdc++'s std::string when the
// move assignment of ModuleLabel's std::variant<std::uint64_t, std::string> is inlined into this loop: a false
// positive (the string alternative is neither held nor read). Off for this one function and GCC 12 only; every
// other function, and every other compiler, keeps the warning. (Building each module with its label instead
// moves the same false positive to -O3.) The tests that build modules the same way do the same.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
std::vector<Module> numbered_modules(std::size_t n) {
  std::vector<Module> modules(n);
  for (std::size_t i = 0; i < n; ++i) modules[i].label = ModuleLabel(static_cast<std::uint64_t>(i));
  return modules;
}
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic pop
#endif

// Random choices go through mrs::uniform_index (core/random.hpp): generated designs must not depend on the
// standard library, and std::uniform_int_distribution is not specified bit-for-bit.

}  // namespace

Design chain(std::size_t modules) {
  MRS_ASSERT(modules >= 1, "a chain needs at least one module");
  auto list = numbered_modules(modules);
  for (std::size_t i = 0; i < modules; ++i) list[i].cell = Cell{static_cast<int>(i), 0, 0};
  return Design::with_face_links("chain", std::move(list));
}

Design random_tree(std::size_t modules, std::size_t max_degree, std::uint64_t seed) {
  MRS_ASSERT(modules >= 1, "a tree needs at least one module");
  MRS_ASSERT(max_degree >= 2 || modules <= 2, "a degree bound below 2 allows only two modules");
  std::mt19937_64 rng(seed);
  std::vector<std::size_t> degree(modules, 0);
  std::vector<std::size_t> open{0};  // modules that may still take a child
  std::vector<Link> links;
  links.reserve(modules);
  for (std::size_t i = 1; i < modules; ++i) {
    const std::size_t pick = mrs::uniform_index(rng, open.size());
    const std::size_t parent = open[pick];
    links.push_back({ModuleId{static_cast<std::uint32_t>(parent)}, ModuleId{static_cast<std::uint32_t>(i)}});
    if (++degree[parent] >= max_degree) {
      open[pick] = open.back();
      open.pop_back();
    }
    if (++degree[i] < max_degree) open.push_back(i);
  }
  return Design::with_links("tree", numbered_modules(modules), std::move(links));
}

Design random_polycube(std::size_t modules, std::uint64_t seed) {
  MRS_ASSERT(modules >= 1, "a polycube needs at least one module");
  std::mt19937_64 rng(seed);
  std::unordered_set<Cell, CellHash> filled;
  std::vector<Cell> frontier;                                   // empty cells next to the shape
  std::unordered_map<Cell, std::size_t, CellHash> in_frontier;  // cell -> position in frontier
  filled.reserve(modules * 2);
  std::vector<Cell> cells;
  cells.reserve(modules);
  auto add = [&](Cell c) {
    filled.insert(c);
    cells.push_back(c);
    for (Cell d : kDirections) {
      const Cell next = c + d;
      if (filled.count(next) == 0 && in_frontier.emplace(next, frontier.size()).second) frontier.push_back(next);
    }
  };
  add(Cell{0, 0, 0});
  in_frontier.erase(Cell{0, 0, 0});
  while (cells.size() < modules) {
    const std::size_t pick = mrs::uniform_index(rng, frontier.size());
    const Cell chosen = frontier[pick];
    frontier[pick] = frontier.back();
    in_frontier[frontier[pick]] = pick;
    frontier.pop_back();
    in_frontier.erase(chosen);
    add(chosen);
  }
  auto list = numbered_modules(modules);
  for (std::size_t i = 0; i < modules; ++i) list[i].cell = cells[i];
  return Design::with_face_links("polycube", std::move(list));
}

Design random_polycube_tree(std::size_t modules, std::uint64_t seed) {
  return random_spanning_tree(random_polycube(modules, seed), seed).renamed("polycube-tree");
}

Design random_contraction(const Design& super, std::size_t m1, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::size_t n = super.module_count();
  const std::size_t grow = std::min(n, m1 + (m1 * 3) / 10);
  std::vector<std::set<std::size_t>> adj(n);
  std::vector<char> kept(n, 0);
  std::vector<std::pair<std::size_t, std::size_t>> frontier;
  const std::size_t start = uniform_index(rng, n);
  std::vector<std::size_t> members{start};
  kept[start] = 1;
  const auto open = [&](std::size_t v) {
    for (const ModuleId w : super.neighbours(ModuleId{static_cast<std::uint32_t>(v)})) {
      if (kept[w.index()] == 0) frontier.emplace_back(v, w.index());
    }
  };
  open(start);
  while (members.size() < grow && !frontier.empty()) {
    const std::size_t pick = uniform_index(rng, frontier.size());
    const auto [from, to] = frontier[pick];
    frontier[pick] = frontier.back();
    frontier.pop_back();
    if (kept[to] != 0) continue;
    kept[to] = 1;
    members.push_back(to);
    adj[from].insert(to);
    adj[to].insert(from);
    open(to);
  }
  if (members.size() < m1)
    throw InputError("contraction", "sub_modules", "the super-design has fewer modules than sub_modules");
  std::size_t alive = members.size();
  mrs::shuffle(members.begin(), members.end(), rng);
  for (const std::size_t v : members) {  // suppress degree-2 modules
    if (alive <= m1) break;
    if (adj[v].size() != 2) continue;
    const std::size_t a = *adj[v].begin();
    const std::size_t b = *adj[v].rbegin();
    adj[a].erase(v);
    adj[b].erase(v);
    adj[a].insert(b);
    adj[b].insert(a);
    adj[v].clear();
    kept[v] = 0;
    --alive;
  }
  while (alive > m1) {  // trim leaves
    for (const std::size_t v : members) {
      if (alive <= m1) break;
      if (kept[v] == 0 || adj[v].size() > 1 || alive == 1) continue;
      for (const std::size_t w : adj[v]) adj[w].erase(v);
      adj[v].clear();
      kept[v] = 0;
      --alive;
    }
  }
  std::vector<std::size_t> order;
  for (const std::size_t v : members) {
    if (kept[v] != 0) order.push_back(v);
  }
  mrs::shuffle(order.begin(), order.end(), rng);
  std::vector<std::uint32_t> index(n, 0);
  std::vector<mrs::graph::Module> modules;
  for (const std::size_t v : order) {
    index[v] = static_cast<std::uint32_t>(modules.size());
    mrs::graph::Module m;
    m.label = mrs::graph::ModuleLabel(std::uint64_t{modules.size()});
    modules.push_back(m);
  }
  std::vector<mrs::graph::Link> links;
  for (const std::size_t v : order) {
    for (const std::size_t w : adj[v]) {
      if (index[v] < index[w]) links.push_back({ModuleId{index[v]}, ModuleId{index[w]}});
    }
  }
  return Design::with_links("contraction", std::move(modules), std::move(links));
}

}  // namespace mrs::graph
