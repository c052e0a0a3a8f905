// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Private to graph/: the functions of the catalogue's morphologies (catalogue_functions.cpp), handed out per
// scenario to the cells each morphology prefers for them.

#include <string_view>

#include "mrs/graph/design.hpp"

namespace mrs::graph::detail {

/// `shape` with its functions replaced by the scenario's budget at its module count, placed by the preferences of
/// the morphology `kind` (chair, table, ..., snake).
Design with_scenario_functions(const Design& shape, std::string_view scenario, std::string_view kind);

}  // namespace mrs::graph::detail
