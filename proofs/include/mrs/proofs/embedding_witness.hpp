// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The certificate of an embedding (docs/design/embedding.md) and its independent checker. The checker reads only the
/// two original designs and the witness; it shares no code with embedding/ (docs/style.md rule 8).

#include <string>
#include <vector>

#include "mrs/graph/design.hpp"

namespace mrs::proofs {

/// One link (a, b) of the sub-design and the simple path of the super-design that carries it.
struct LinkPath {
  graph::ModuleId sub_a;              ///< one end of the link, in the sub-design
  graph::ModuleId sub_b;              ///< the other end
  std::vector<graph::ModuleId> path;  ///< super-design ids from h(sub_a) to h(sub_b), both included
  friend bool operator==(const LinkPath&, const LinkPath&) = default;
};

/// The mapping h: M1 -> M2 (image[i] = h(module i of the sub-design)) and one path per link of the sub-design.
struct EmbeddingWitness {
  std::vector<graph::ModuleId> image;
  std::vector<LinkPath> paths;
  friend bool operator==(const EmbeddingWitness&, const EmbeddingWitness&) = default;
};

/// The checker's verdict: ok, or the first violated condition in words (for messages and tests).
struct CheckResult {
  bool ok = false;
  std::string reason;
  explicit operator bool() const { return ok; }
};

/// Checks Def. 3 of the thesis against the original designs: h is total and injective; functions(m) ⊆
/// functions(h(m)); every link of `sub` has exactly one path, which is a simple path of `super` from h(a) to
/// h(b) along existing links; no path interior contains any h(·); paths of different links share no vertex
/// except a common endpoint's image. O(|M1| + |M2| + total path length).
[[nodiscard]] CheckResult check_embedding(const graph::Design& sub, const graph::Design& super,
                                          const EmbeddingWitness& witness);

}  // namespace mrs::proofs
