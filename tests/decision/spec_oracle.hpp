// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Oracles for the decision layer written from docs/design/decision.md alone: they use the config's numbers and the
// readings, and call nothing of decision/ (no reduce, no ScoreTable, no decide_*), so a test comparing the pipeline
// with them compares two independent readings of the specification.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "mrs/decision/pipeline.hpp"

namespace mrs::decision::spec_oracle {

/// Algorithm 1: (stored vector, weight) pairs; each vector compared with the last stored one.
struct Stored {
  std::vector<double> vector;
  std::uint64_t weight = 0;
};

/// Sim(V, W) = 1 iff |r_k(V) - r_k(W)| <= ε_k for every k, a difference within a relative 1e-9 of ε_k counting
/// as equal.
inline bool similar(std::span<const double> v, std::span<const double> w, const std::vector<double>& epsilon) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (std::abs(v[k] - w[k]) > epsilon[k] * (1.0 + 1e-9)) return false;
  }
  return true;
}

inline std::vector<Stored> reduce(std::span<const double> rows, const std::vector<double>& epsilon) {
  const std::size_t beta = epsilon.size();
  std::vector<Stored> stored;
  for (std::size_t t = 0; t * beta < rows.size(); ++t) {
    const std::span<const double> v = rows.subspan(t * beta, beta);
    if (!stored.empty() && similar(v, stored.back().vector, epsilon)) {
      ++stored.back().weight;
    } else {
      stored.push_back({std::vector<double>(v.begin(), v.end()), 1});
    }
  }
  return stored;
}

/// The score magnitude of reading x against a detector's six band edges: 0 strictly inside ]e2, e3[; on or
/// beyond an edge the higher band (1, 2, 3 from e3 / e4 / e5 up, and from e2 / e1 / e0 down); an edge within a
/// relative 1e-9 of the reading counts as equal.
inline int score(double x, const std::array<double, 6>& e) {
  const auto at_or_above = [x](double edge) { return x >= edge - 1e-9 * std::abs(edge); };
  const auto at_or_below = [x](double edge) { return x <= edge + 1e-9 * std::abs(edge); };
  if (at_or_above(e[5])) return 3;
  if (at_or_above(e[4])) return 2;
  if (at_or_above(e[3])) return 1;
  if (at_or_below(e[0])) return 3;
  if (at_or_below(e[1])) return 2;
  if (at_or_below(e[2])) return 1;
  return 0;
}

/// Algorithm 2: the event at least Euclidean distance from the score vector, ties to the lowest index.
inline std::size_t nearest_event(const std::vector<int>& scores, const std::vector<Event>& events) {
  std::size_t best = 0;
  long best_distance = -1;
  for (std::size_t i = 0; i < events.size(); ++i) {
    long d = 0;  // squared distance: integers, so ties are exact
    for (std::size_t k = 0; k < scores.size(); ++k) {
      const long diff = scores[k] - static_cast<long>(events[i].scores[k]);
      d += diff * diff;
    }
    if (best_distance < 0 || d < best_distance) {
      best = i;
      best_distance = d;
    }
  }
  return best;
}

/// Algorithm 3 for one period: memberships m_kj = (readings with score j on detector k, counted by the stored
/// weights) / τ, strengths G(E_i) = min_k max_j m_kj · exp(-(j - s_ik)²).
struct Periodic {
  std::vector<std::array<double, 4>> memberships;
  std::vector<double> strengths;
};

inline Periodic periodic(const std::vector<Stored>& stored, const DecisionConfig& config) {
  const std::size_t beta = config.detectors.size();
  Periodic out;
  out.memberships.assign(beta, {0.0, 0.0, 0.0, 0.0});
  std::vector<std::array<std::uint64_t, 4>> counts(beta, {0, 0, 0, 0});
  for (const Stored& s : stored) {
    for (std::size_t k = 0; k < beta; ++k) {
      counts[k][static_cast<std::size_t>(score(s.vector[k], config.detectors[k].bands))] += s.weight;
    }
  }
  for (std::size_t k = 0; k < beta; ++k) {
    for (std::size_t j = 0; j < 4; ++j) {
      out.memberships[k][j] = static_cast<double>(counts[k][j]) / static_cast<double>(config.period);
    }
  }
  for (const Event& e : config.events) {
    double g = INFINITY;
    for (std::size_t k = 0; k < beta; ++k) {
      double best = 0.0;
      for (std::size_t j = 0; j < 4; ++j) {
        const double d = static_cast<double>(j) - static_cast<double>(e.scores[k]);
        best = std::max(best, out.memberships[k][j] * std::exp(-d * d));
      }
      g = std::min(g, best);
    }
    out.strengths.push_back(g);
  }
  return out;
}

/// The strongest event, ties to the lowest index; strengths within `tolerance` of the largest count as tied
/// (the implementation may round differently in the last bit).
inline std::size_t strongest(const std::vector<double>& strengths, double tolerance = 1e-12) {
  const double top = *std::max_element(strengths.begin(), strengths.end());
  for (std::size_t i = 0; i < strengths.size(); ++i) {
    if (strengths[i] >= top - tolerance) return i;
  }
  return 0;
}

}  // namespace mrs::decision::spec_oracle
