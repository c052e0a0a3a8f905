// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/sat_encoding.hpp  (private to embedding/)
// The CNF whose models are the embeddings of a sub-design in a super-design (docs/design/embedding.md, "The SAT
// stage"), for the `sat` stage; proofs/ rebuilds the same CNF with its own code to check a clausal certificate, so
// the variable numbering below is a contract (proofs/include/mrs/proofs/no_certificate.hpp, ClausalCertificate).
//
// Variables, numbered from 1 in this order: x(u, v) for every sub module u and compatible super module v
// (functions ⊇, degree ≥), u then v ascending; then per sub link a (in the design's link order, oriented from its
// smaller end s to its larger end t): p(a, v) for every super module v of degree ≥ 2 (v is inside a's path), then
// e(a, v, v') for v ascending and v' in v's neighbour order, when v can start a step (x(s, v) or p(a, v) exists)
// and v' can end one (x(t, v') or p(a, v') exists); then the counters of the at-most-one constraints, in the order
// the clauses create them.
// Clauses: each u exactly one x(u, ·); each v at most one of {x(·, v), p(·, v)}; per link a and super module v the
// flow: the steps out of v are exactly one when x(s, v) or p(a, v), else none; the steps into v exactly one when
// x(t, v) or p(a, v), else none. A model's steps form a path from h(s) to h(t) plus perhaps cycles of p modules,
// which hold nothing else and are dropped, so every model is an embedding and every embedding a model.
// Then the link usage: (D) per super link {v, w} (v < w ascending, w in v's neighbour order) a variable l(v, w),
// created with its clauses: l true iff some step of some sub link crosses it either way, and at most one step does
// (steps from v to w for each link ascending, then from w to v); (E) per super module v of degree at most 6: if
// x(u, v), exactly deg(u) of v's links are used; if p(a, v), exactly 2; a used link needs an image or a path
// inside at v. (E) follows from the clauses above in every model without two-step cycles, and (D)'s at-most-one
// forbids only those cycles, which no embedding has: the models are still exactly the embeddings, and the counts
// let unit propagation see a full neighbourhood (wheel 30 into wheel 100: 17 s of CaDiCaL without them, 6.4 s
// with them).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mrs/graph/design.hpp"

namespace mrs::embedding::detail {

/// The CNF and where each x, p and e variable lies (0: no such variable).
struct SatEncoding {
  int variables = 0;
  std::vector<int> clauses;  ///< literals, each clause ended by 0
  std::size_t clause_count = 0;
  std::size_t sub_modules = 0;
  std::size_t super_modules = 0;
  std::vector<int> x;  ///< x[u * super_modules + v]
  /// Per sub link a: its ends and its step variables, step[a][offset(v) + k] for the k-th neighbour of v.
  struct Arc {
    graph::ModuleId s;
    graph::ModuleId t;
    std::vector<int> step;
  };
  std::vector<Arc> arcs;
  std::vector<std::size_t> offset;  ///< CSR offsets of the super's neighbour lists
};

/// The number of step variables the encoding would have (2 |L1| |L2| at most), to bound its size before building.
[[nodiscard]] std::size_t sat_step_bound(const graph::Design& sub, const graph::Design& super);

/// Builds the CNF above. O(|M1| |M2| + |L1| |L2|).
[[nodiscard]] SatEncoding encode_embedding(const graph::Design& sub, const graph::Design& super);

}  // namespace mrs::embedding::detail
