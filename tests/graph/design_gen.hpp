// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// rapidcheck generators of designs for the graph layer's properties.
#include <rapidcheck.h>

#include "mrs/graph/design.hpp"
#include "mrs/graph/generators.hpp"

namespace mrs::graph::testing {

/// A label: a small integer or a short string (possibly looking like a number, to test that "7" != 7).
inline rc::Gen<ModuleLabel> arbitrary_label() {
  return rc::gen::oneOf(
      rc::gen::map(rc::gen::inRange<std::uint64_t>(0, 1000), [](std::uint64_t v) { return ModuleLabel(v); }),
      rc::gen::map(rc::gen::nonEmpty(rc::gen::container<std::string>(rc::gen::elementOf(std::string("ab7-_")))),
                   [](std::string s) { return ModuleLabel(std::move(s)); }));
}

/// Relabels modules with unique labels and random functions/energies, keeping structure.
/// Draws values, so it may only be called inside rc::gen::exec or a property.
inline Design decorate(const Design& base) {
  {
    std::vector<Module> modules(base.modules().begin(), base.modules().end());
    std::vector<ModuleLabel> labels;
    while (labels.size() < modules.size()) {
      auto label = *arbitrary_label();
      if (std::find(labels.begin(), labels.end(), label) == labels.end()) labels.push_back(label);
    }
    const std::vector<std::string> pool{"grip", "sense", "wheel", "hinge"};
    for (std::size_t i = 0; i < modules.size(); ++i) {
      modules[i].label = labels[i];
      modules[i].functions = FunctionSet(*rc::gen::container<std::vector<std::string>>(
          *rc::gen::inRange<std::size_t>(0, 3), rc::gen::elementOf(pool)));
      if (*rc::gen::arbitrary<bool>()) modules[i].energy = *rc::gen::inRange(0, 100000) / 7.0;
    }
    if (base.links_are_face_adjacency()) return Design::with_face_links(base.name(), std::move(modules));
    return Design::with_links(base.name(), std::move(modules), {base.links().begin(), base.links().end()});
  }
}

// GCC 12 false positive: -Wmaybe-uninitialized inside libstdc++'s std::string when ModuleLabel's
// std::variant<std::uint64_t, std::string> move assignment is inlined here (see graph/src/generators.cpp).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
/// Small designs of every shape the format allows: polycubes, lattice trees, abstract trees, random abstract graphs.
inline rc::Gen<Design> arbitrary_design() {
  return rc::gen::exec([] {
    const auto n = *rc::gen::inRange<std::size_t>(1, 14);
    const auto kind = *rc::gen::inRange(0, 4);
    const auto seed = static_cast<std::uint64_t>(*rc::gen::inRange(0, 1 << 20));
    if (kind == 0) return decorate(random_polycube(n, seed));
    if (kind == 1) return decorate(random_polycube_tree(n, seed));
    if (kind == 2) return decorate(random_tree(n, 3, seed));
    // A random abstract graph: any subset of pairs.
    std::vector<Link> links;
    for (std::uint32_t a = 0; a < n; ++a)
      for (std::uint32_t b = a + 1; b < n; ++b)
        if (*rc::gen::inRange(0, 3) == 0) links.push_back({ModuleId{a}, ModuleId{b}});
    std::vector<Module> modules(n);
    for (std::size_t i = 0; i < n; ++i) modules[i].label = ModuleLabel(i);
    return decorate(Design::with_links("graph", std::move(modules), std::move(links)));
  });
}
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic pop
#endif

}  // namespace mrs::graph::testing
