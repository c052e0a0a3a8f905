// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/graph/module.hpp"

#include <algorithm>

namespace mrs::graph {

FunctionSet::FunctionSet(std::vector<std::string> names) : names_(std::move(names)) {
  std::sort(names_.begin(), names_.end());
  names_.erase(std::unique(names_.begin(), names_.end()), names_.end());
}

bool FunctionSet::contains(const std::string& name) const {
  return std::binary_search(names_.begin(), names_.end(), name);
}

bool FunctionSet::subset_of(const FunctionSet& other) const {
  return std::includes(other.names_.begin(), other.names_.end(), names_.begin(), names_.end());
}

}  // namespace mrs::graph
