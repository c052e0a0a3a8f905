// SPDX-License-Identifier: BSD-3-Clause
// Hard start/goal pairs for planners (hard_pairs.hpp).
#include "mrs/graph/hard_pairs.hpp"

#include <numeric>
#include <random>

#include "mrs/core/assert.hpp"
#include "mrs/core/random.hpp"
#include "mrs/graph/generators.hpp"

namespace mrs::graph {
namespace {

Configuration cells_of(const std::string& name, const std::vector<Cell>& cells) {
  return Configuration::from_cells(name, cells);
}

std::vector<Cell> line(int n, Cell step) {
  std::vector<Cell> cells;
  for (int i = 0; i < n; ++i) cells.push_back({step.x * i, step.y * i, step.z * i});
  return cells;
}

std::vector<Cell> box(int a, int b, int c, bool hollow) {
  std::vector<Cell> cells;
  for (int z = 0; z < c; ++z) {
    for (int y = 0; y < b; ++y) {
      for (int x = 0; x < a; ++x) {
        const bool inside = x > 0 && y > 0 && z > 0 && x < a - 1 && y < b - 1 && z < c - 1;
        if (!hollow || !inside) cells.push_back({x, y, z});
      }
    }
  }
  return cells;
}

// A square ring of side `side` in the plane z = 0: 4·(side − 1) modules.
std::vector<Cell> ring(int side) {
  std::vector<Cell> cells;
  for (int x = 0; x < side; ++x) {
    for (int y = 0; y < side; ++y) {
      if (x == 0 || y == 0 || x == side - 1 || y == side - 1) cells.push_back({x, y, 0});
    }
  }
  return cells;
}

// A spine of 12 along x with four branches of 6 along +y at x = 1, 4, 7, 10: 36 modules, a tree.
std::vector<Cell> branching_tree() {
  std::vector<Cell> cells = line(12, {1, 0, 0});
  for (const int x : {1, 4, 7, 10}) {
    for (int y = 1; y <= 6; ++y) cells.push_back({x, y, 0});
  }
  return cells;
}

// A spine of 15 along x with teeth of 4 at even x, along +y (side = 1) or -y (side = -1): 47 modules.
std::vector<Cell> comb(int side) {
  std::vector<Cell> cells = line(15, {1, 0, 0});
  for (int x = 0; x < 15; x += 2) {
    for (int y = 1; y <= 4; ++y) cells.push_back({x, side * y, 0});
  }
  return cells;
}

// The 3×3×3 block with corner k labelled f<perm[k]>.
Configuration labelled_block(const std::vector<int>& perm) {
  std::vector<Module> modules;
  int corner = 0;
  for (const Cell c : box(3, 3, 3, false)) {
    Module m;
    m.label = ModuleLabel(static_cast<std::uint64_t>(modules.size()));
    m.cell = c;
    const bool is_corner = (c.x == 0 || c.x == 2) && (c.y == 0 || c.y == 2) && (c.z == 0 || c.z == 2);
    if (is_corner) m.functions = FunctionSet({"f" + std::to_string(perm[static_cast<std::size_t>(corner++)])});
    modules.push_back(std::move(m));
  }
  return Configuration::from_design(Design::with_face_links("block-corners", std::move(modules)));
}

}  // namespace

Configuration with_functions(const Configuration& c, std::size_t each, std::uint64_t seed) {
  std::vector<Module> modules(c.design().modules().begin(), c.design().modules().end());
  MRS_ASSERT(2 * each <= modules.size(), "with_functions needs 2 * each <= modules");
  std::vector<std::size_t> order(modules.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::mt19937_64 rng(seed);
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[uniform_index(rng, i)]);
  for (Module& m : modules) m.functions = FunctionSet{};
  for (std::size_t k = 0; k < 2 * each; ++k) modules[order[k]].functions = FunctionSet({k < each ? "wheel" : "sense"});
  return Configuration::from_design(Design::with_face_links(c.design().name(), std::move(modules)));
}

std::vector<HardPair> hard_pairs() {
  std::vector<HardPair> pairs;
  pairs.push_back({"line_turned", cells_of("line", line(50, {1, 0, 0})), cells_of("line-turned", line(50, {0, 1, 0}))});
  pairs.push_back({"block_to_line", cells_of("block", box(5, 5, 5, false)), cells_of("line", line(125, {1, 0, 0}))});
  pairs.push_back({"shell_to_slab", cells_of("shell", box(5, 5, 5, true)), cells_of("slab", box(7, 7, 2, false))});
  pairs.push_back({"ring_to_tree", cells_of("ring", ring(10)), cells_of("tree", branching_tree())});
  pairs.push_back({"comb_mirrored", cells_of("comb", comb(1)), cells_of("comb-mirrored", comb(-1))});
  pairs.push_back(
      {"block_corners_permuted", labelled_block({0, 1, 2, 3, 4, 5, 6, 7}), labelled_block({7, 0, 1, 2, 3, 4, 5, 6})});
  for (const std::size_t percent : {5, 10, 20}) {
    const std::size_t each = 100 * percent / 200;
    const auto a = Configuration::from_design(random_polycube(100, percent));
    const auto b = Configuration::from_design(random_polycube(100, percent + 500));
    pairs.push_back({"random_labelled_" + std::to_string(percent) + "pct", with_functions(a, each, percent + 1),
                     with_functions(b, each, percent + 2)});
  }
  return pairs;
}

}  // namespace mrs::graph
