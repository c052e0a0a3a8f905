// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Random RUN instances for the clustering properties: a connected polycube, energies, action counts, parameters.
#include <rapidcheck.h>

#include "mrs/clustering/run.hpp"
#include "mrs/test_support/design_generators.hpp"

namespace mrs::clustering::testing {

struct Instance {
  graph::Design design;
  RunParams params;
  ModuleState state;
};

inline rc::Gen<Instance> arbitrary_instance(std::size_t max_modules = 60) {
  return rc::gen::exec([max_modules] {
    Instance in;
    const auto n = *rc::gen::inRange<std::size_t>(1, max_modules + 1);
    // The polycube's cells and the tree's links are rapidcheck picks, so a counterexample shrinks the shape.
    test_support::RapidcheckChoices c;
    const bool tree = *rc::gen::inRange(0, 3) == 0;
    in.design = test_support::random_polycube_design(c, n);
    if (tree) in.design = test_support::random_spanning_tree(in.design, c);
    in.params.hops = *rc::gen::inRange(1, 5);
    in.params.neighbour_threshold = *rc::gen::inRange(1, 9);
    in.params.action_threshold = *rc::gen::inRange(0, 13);
    in.params.energy_threshold = *rc::gen::inRange(0, 30);
    in.params.energy.packet_received = *rc::gen::element(0.0, 0.0, 0.05);
    // Energies on a coarse grid so that ties between equally charged cliques really happen.
    for (std::size_t i = 0; i < n; ++i) {
      in.state.residual_energy.push_back(*rc::gen::inRange(0, 12) * 2.5);
      in.state.actions.push_back(static_cast<std::uint32_t>(*rc::gen::inRange(0, 16)));
    }
    if (*rc::gen::arbitrary<bool>()) {
      for (std::size_t i = 0; i < n; ++i) in.state.packet_energy.push_back(*rc::gen::inRange(0, 20) * 0.2);
    }
    return in;
  });
}

}  // namespace mrs::clustering::testing
