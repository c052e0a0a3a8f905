// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/decision/reduction.hpp"

#include <cmath>

#include "mrs/core/assert.hpp"
#include "mrs/decision/score_table.hpp"

namespace mrs::decision {

double widened_epsilon(double epsilon) noexcept { return epsilon * (1 + kRelativeTolerance); }

bool similar(std::span<const double> v, std::span<const double> w, std::span<const double> epsilon) {
  MRS_ASSERT(v.size() == w.size() && v.size() == epsilon.size(), "Sim needs vectors of β values and β thresholds");
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!(std::abs(v[k] - w[k]) <= widened_epsilon(epsilon[k]))) return false;
  return true;
}

Reducer::Reducer(std::vector<double> epsilon) : epsilon_(std::move(epsilon)) {
  MRS_ASSERT(!epsilon_.empty(), "a reducer needs at least one detector");
  for (double& e : epsilon_) {
    MRS_ASSERT(std::isfinite(e) && e >= 0, "ε must be finite and non-negative");
    e = widened_epsilon(e);
  }
}

Reduction reduce(std::span<const double> rows, std::span<const double> epsilon) {
  MRS_ASSERT(!epsilon.empty() && rows.size() % epsilon.size() == 0, "rows must hold whole reading vectors");
  Reducer reducer({epsilon.begin(), epsilon.end()});
  const std::size_t beta = epsilon.size();
  for (std::size_t t = 0; t * beta < rows.size(); ++t) reducer.push(rows.subspan(t * beta, beta));
  Reduction out;
  out.detectors = beta;
  out.weights.assign(reducer.weights().begin(), reducer.weights().end());
  out.values.reserve(reducer.stored() * beta);
  for (std::size_t i = 0; i < reducer.stored(); ++i) {
    const auto v = reducer.vector(i);
    out.values.insert(out.values.end(), v.begin(), v.end());
  }
  return out;
}

}  // namespace mrs::decision
