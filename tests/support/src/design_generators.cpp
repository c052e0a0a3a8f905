// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/test_support/design_generators.hpp"

#include <algorithm>
#include <set>
#include <utility>

#include "mrs/core/assert.hpp"
#include "mrs/core/random.hpp"

namespace mrs::test_support {
namespace {

using graph::Cell;
using graph::Design;
using graph::Link;
using graph::Module;
using graph::ModuleId;

ModuleId id_of(std::size_t i) { return ModuleId{static_cast<std::uint32_t>(i)}; }

std::size_t uniform(Choices& c, std::size_t low, std::size_t high) { return c.uniform(low, high); }
bool coin(Choices& c, double p) { return c.coin(p); }

// GCC 12 false positive: -Wmaybe-uninitialized inside libstdc++'s std::string when ModuleLabel's
// std::variant<std::uint64_t, std::string> move assignment is inlined here (see graph/src/generators.cpp).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
std::vector<Module> plain_modules(std::size_t n) {
  std::vector<Module> modules(n);
  for (std::size_t i = 0; i < n; ++i) modules[i].label = graph::ModuleLabel(std::uint64_t{i});
  return modules;
}
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic pop
#endif

Design from_link_set(std::string name, std::vector<Module> modules,
                     const std::set<std::pair<std::size_t, std::size_t>>& links) {
  std::vector<Link> list;
  for (const auto& [a, b] : links) list.push_back(Link{id_of(a), id_of(b)});
  return Design::with_links(std::move(name), std::move(modules), std::move(list));
}

}  // namespace

std::size_t EngineChoices::uniform(std::size_t low, std::size_t high) { return mrs::uniform_size(rng_, low, high); }
bool EngineChoices::coin(double p) { return mrs::bernoulli(rng_, p); }

// Picks are made at rapidcheck's nominal size whatever the size of the current test: inRange scales its range
// with the size, which would keep every early test's designs tiny and every coin false below size 60. At the
// nominal size a pick is uniform over its whole range (the engine's distribution); shrinking is unchanged.
std::size_t RapidcheckChoices::uniform(std::size_t low, std::size_t high) {
  return *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(low, high + 1));
}
bool RapidcheckChoices::coin(double p) {
  // A pick in [0, 1000) shrinks towards 0, which is false unless p is (almost) 1.
  const int pick = *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(0, 1000));
  return static_cast<double>(pick) >= (1.0 - p) * 1000.0;
}

Design permuted(const Design& design, const std::vector<std::size_t>& permutation) {
  const std::size_t n = design.module_count();
  MRS_ASSERT(permutation.size() == n, "permutation size");
  std::vector<Module> modules(n);
  for (std::size_t i = 0; i < n; ++i) modules[permutation[i]] = design.modules()[i];
  std::vector<Link> links;
  for (const auto& l : design.links())
    links.push_back(Link{id_of(permutation[l.a.index()]), id_of(permutation[l.b.index()])});
  return Design::with_links(design.name(), std::move(modules), std::move(links));
}

namespace {

Design random_tree_design_from(Choices& rng, std::size_t n) {
  MRS_ASSERT(n >= 1, "a tree needs a module");
  std::set<std::pair<std::size_t, std::size_t>> links;
  for (std::size_t i = 1; i < n; ++i) links.emplace(uniform(rng, 0, i - 1), i);
  return from_link_set("tree", plain_modules(n), links);
}

Design random_sparse_design_from(Choices& rng, std::size_t n, std::size_t extra_links, bool connected) {
  MRS_ASSERT(n >= 1, "a design needs a module");
  std::set<std::pair<std::size_t, std::size_t>> links;
  for (std::size_t i = 1; i < n; ++i) {
    if (connected || coin(rng, 0.8)) links.emplace(uniform(rng, 0, i - 1), i);
  }
  const std::size_t room = n * (n - 1) / 2;
  for (std::size_t tries = 0; tries < 4 * extra_links && links.size() < room; ++tries) {
    const std::size_t a = uniform(rng, 0, n - 1);
    const std::size_t b = uniform(rng, 0, n - 1);
    if (a == b) continue;
    if (links.emplace(std::min(a, b), std::max(a, b)).second && --extra_links == 0) break;
  }
  return from_link_set("sparse", plain_modules(n), links);
}

Design random_polycube_design_from(Choices& rng, std::size_t n, bool planar) {
  MRS_ASSERT(n >= 1, "a polycube needs a cell");
  std::vector<Cell> cells{Cell{0, 0, 0}};
  std::set<Cell> taken{Cell{0, 0, 0}};
  const std::size_t directions = planar ? 4 : 6;
  // Each step picks one of the free (cell, direction) slots, so every pick adds a cell (a shrinking rapidcheck
  // run that sets picks to 0 still terminates).
  while (cells.size() < n) {
    std::vector<Cell> free;
    for (const Cell& from : cells) {
      for (std::size_t d = 0; d < directions; ++d) {
        const Cell to = from + graph::kDirections[d];
        if (taken.count(to) == 0) free.push_back(to);
      }
    }
    const Cell to = free[uniform(rng, 0, free.size() - 1)];
    taken.insert(to);
    cells.push_back(to);
  }
  auto modules = plain_modules(n);
  for (std::size_t i = 0; i < n; ++i) modules[i].cell = cells[i];
  return Design::with_face_links("polycube", std::move(modules));
}

Design with_random_functions_from(const Design& design, Choices& rng, double p) {
  std::vector<Module> modules(design.modules().begin(), design.modules().end());
  for (auto& m : modules) {
    std::vector<std::string> names;
    for (const auto& f : kTestFunctions) {
      if (coin(rng, p)) names.push_back(f);
    }
    m.functions = graph::FunctionSet(std::move(names));
  }
  std::vector<Link> links(design.links().begin(), design.links().end());
  return Design::with_links(design.name(), std::move(modules), std::move(links));
}

std::vector<std::size_t> random_permutation_from(Choices& rng, std::size_t n) {
  std::vector<std::size_t> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = i;
  for (std::size_t i = n; i > 1; --i) std::swap(p[i - 1], p[uniform(rng, 0, i - 1)]);  // Fisher–Yates
  return p;
}

Design random_minor_of_from(const Design& super, Choices& rng, std::size_t max_modules) {
  MRS_ASSERT(max_modules >= 1 && !super.empty(), "minor of an empty design");
  const std::size_t n = super.module_count();
  // Adjacency as sets; functions as name vectors. Vertices are removed by marking.
  std::vector<std::set<std::size_t>> adj(n);
  for (const auto& l : super.links()) {
    adj[l.a.index()].insert(l.b.index());
    adj[l.b.index()].insert(l.a.index());
  }
  std::vector<bool> alive(n, true);
  std::size_t alive_count = n;
  const auto remove = [&](std::size_t v) {
    for (const std::size_t w : adj[v]) adj[w].erase(v);
    adj[v].clear();
    alive[v] = false;
    --alive_count;
  };
  // Delete random modules down to a random target size.
  const std::size_t target = uniform(rng, 1, std::min(max_modules, n));
  while (alive_count > target) {
    std::size_t v = uniform(rng, 0, n - 1);
    while (!alive[v]) v = (v + 1) % n;
    remove(v);
  }
  // Delete some links.
  for (std::size_t v = 0; v < n; ++v) {
    for (const std::size_t w : std::vector<std::size_t>(adj[v].begin(), adj[v].end())) {
      if (v < w && coin(rng, 0.2)) {
        adj[v].erase(w);
        adj[w].erase(v);
      }
    }
  }
  // Suppress some degree-2 modules whose neighbours are not yet linked (a path of two links becomes one).
  for (std::size_t v = 0; v < n; ++v) {
    if (!alive[v] || adj[v].size() != 2 || alive_count <= 1 || !coin(rng, 0.4)) continue;
    const std::size_t a = *adj[v].begin();
    const std::size_t b = *adj[v].rbegin();
    if (adj[a].count(b) != 0) continue;
    remove(v);
    adj[a].insert(b);
    adj[b].insert(a);
  }
  std::vector<std::size_t> keep;
  std::vector<std::size_t> new_index(n, 0);
  for (std::size_t v = 0; v < n; ++v) {
    if (alive[v]) {
      new_index[v] = keep.size();
      keep.push_back(v);
    }
  }
  auto modules = plain_modules(keep.size());
  for (std::size_t i = 0; i < keep.size(); ++i) {
    std::vector<std::string> names;
    for (const auto& f : super.modules()[keep[i]].functions.names()) {
      if (coin(rng, 0.7)) names.push_back(f);
    }
    modules[i].functions = graph::FunctionSet(std::move(names));
  }
  std::set<std::pair<std::size_t, std::size_t>> links;
  for (const std::size_t v : keep) {
    for (const std::size_t w : adj[v]) {
      if (v < w) links.emplace(new_index[v], new_index[w]);
    }
  }
  const Design minor = from_link_set("minor", std::move(modules), links);
  return permuted(minor, random_permutation_from(rng, minor.module_count()));
}

DesignPair random_design_pair_from(Choices& rng, std::size_t max_sub, std::size_t max_super) {
  MRS_ASSERT(max_sub >= 1 && max_super >= 1, "pair sizes");
  const auto draw = [&](std::size_t max_n, std::size_t family) -> Design {
    const std::size_t n = uniform(rng, 1, max_n);
    switch (family) {
      case 0:
        return random_tree_design_from(rng, n);
      case 1:
        return random_polycube_design_from(rng, n, coin(rng, 0.5));
      default:
        return random_sparse_design_from(rng, n, uniform(rng, 0, n), coin(rng, 0.85));
    }
  };
  static const char* const kFamilies[] = {"tree", "polycube", "sparse"};
  const std::size_t family_super = uniform(rng, 0, 2);
  DesignPair pair;
  pair.super = with_random_functions_from(draw(max_super, family_super), rng, 0.4);
  if (coin(rng, 0.5)) {
    pair.sub = random_minor_of_from(pair.super, rng, max_sub);
    pair.family = std::string("minor of ") + kFamilies[family_super];
  } else {
    const std::size_t family_sub = uniform(rng, 0, 2);
    pair.sub = with_random_functions_from(draw(max_sub, family_sub), rng, 0.15);
    pair.family = std::string(kFamilies[family_sub]) + " in " + kFamilies[family_super];
  }
  return pair;
}

}  // namespace

Design random_tree_design(std::mt19937_64& rng, std::size_t n) {
  EngineChoices c(rng);
  return random_tree_design_from(c, n);
}

Design random_sparse_design(std::mt19937_64& rng, std::size_t n, std::size_t extra_links, bool connected) {
  EngineChoices c(rng);
  return random_sparse_design_from(c, n, extra_links, connected);
}

Design random_polycube_design(std::mt19937_64& rng, std::size_t n, bool planar) {
  EngineChoices c(rng);
  return random_polycube_design_from(c, n, planar);
}

Design with_random_functions(const Design& design, std::mt19937_64& rng, double p) {
  EngineChoices c(rng);
  return with_random_functions_from(design, c, p);
}

std::vector<std::size_t> random_permutation(std::mt19937_64& rng, std::size_t n) {
  EngineChoices c(rng);
  return random_permutation_from(c, n);
}

Design random_minor_of(const Design& super, std::mt19937_64& rng, std::size_t max_modules) {
  EngineChoices c(rng);
  return random_minor_of_from(super, c, max_modules);
}

DesignPair random_design_pair(std::mt19937_64& rng, std::size_t max_sub, std::size_t max_super) {
  EngineChoices c(rng);
  return random_design_pair_from(c, max_sub, max_super);
}

Design random_tree_design(Choices& choices, std::size_t n) { return random_tree_design_from(choices, n); }
Design random_polycube_design(Choices& choices, std::size_t n, bool planar) {
  return random_polycube_design_from(choices, n, planar);
}

Design random_spanning_tree(const Design& design, Choices& choices) {
  std::vector<Link> order(design.links().begin(), design.links().end());
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[choices.uniform(0, i - 1)]);
  std::vector<std::size_t> root(design.module_count());
  for (std::size_t i = 0; i < root.size(); ++i) root[i] = i;
  const auto top = [&root](std::size_t v) {
    while (root[v] != v) v = root[v] = root[root[v]];
    return v;
  };
  std::vector<Link> tree;
  for (const Link& l : order) {
    const std::size_t a = top(l.a.index());
    const std::size_t b = top(l.b.index());
    if (a == b) continue;
    root[a] = b;
    tree.push_back(l);
  }
  std::vector<Module> modules(design.modules().begin(), design.modules().end());
  return Design::with_links(design.name() + "-tree", std::move(modules), std::move(tree));
}
Design with_random_functions(const Design& design, Choices& choices, double p) {
  return with_random_functions_from(design, choices, p);
}
std::vector<std::size_t> random_permutation(Choices& choices, std::size_t n) {
  return random_permutation_from(choices, n);
}
Design random_minor_of(const Design& super, Choices& choices, std::size_t max_modules) {
  return random_minor_of_from(super, choices, max_modules);
}
DesignPair random_design_pair(Choices& choices, std::size_t max_sub, std::size_t max_super) {
  return random_design_pair_from(choices, max_sub, max_super);
}

std::string describe(const Design& design) {
  std::string out = std::to_string(design.module_count()) + " modules";
  bool any = false;
  for (std::size_t i = 0; i < design.module_count(); ++i) {
    const auto& names = design.modules()[i].functions.names();
    if (names.empty()) continue;
    out += any ? ", " : " {";
    any = true;
    out += std::to_string(i) + ":";
    for (std::size_t k = 0; k < names.size(); ++k) out += (k ? "+" : "") + names[k];
  }
  out += any ? "}" : "";
  out += " links";
  for (const auto& l : design.links()) out += " " + std::to_string(l.a.value) + "-" + std::to_string(l.b.value);
  return out;
}

std::ostream& operator<<(std::ostream& out, const DesignPair& pair) {
  return out << pair.family << ": sub " << describe(pair.sub) << " / super " << describe(pair.super);
}

// The rapidcheck generators make every choice a rapidcheck pick (RapidcheckChoices), so counterexamples shrink.
rc::Gen<Design> gen_small_design(std::size_t max_modules) {
  return rc::gen::exec([max_modules] {
    RapidcheckChoices c;
    return random_design_pair_from(c, max_modules, max_modules).super;
  });
}

rc::Gen<DesignPair> gen_design_pair(std::size_t max_sub, std::size_t max_super) {
  return rc::gen::exec([max_sub, max_super] {
    RapidcheckChoices c;
    return random_design_pair_from(c, max_sub, max_super);
  });
}

rc::Gen<Design> gen_polycube_design(std::size_t n, bool planar) {
  return rc::gen::exec([n, planar] {
    RapidcheckChoices c;
    return random_polycube_design_from(c, n, planar);
  });
}

rc::Gen<std::vector<std::size_t>> gen_permutation(std::size_t n) {
  return rc::gen::exec([n] {
    RapidcheckChoices c;
    return random_permutation_from(c, n);
  });
}

rc::Gen<std::pair<Design, std::vector<std::size_t>>> gen_permuted(Design design) {
  return rc::gen::exec([design = std::move(design)] {
    RapidcheckChoices c;
    std::vector<std::size_t> permutation = random_permutation_from(c, design.module_count());
    Design moved = permuted(design, permutation);
    return std::pair<Design, std::vector<std::size_t>>(std::move(moved), std::move(permutation));
  });
}

}  // namespace mrs::test_support
