// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// A brute-force decision of labelled topological-minor containment (docs/design/embedding.md) on tiny designs, and a
/// plain validator of embeddings, for tests, fuzz targets and oracle campaigns (as plan_oracle.hpp is for plans). Both
/// are written from the definition alone and share no code with embedding/ or with check_embedding, so that the solvers
/// and the checker can each be compared against them.

#include <optional>
#include <string>
#include <vector>

#include "mrs/graph/design.hpp"
#include "mrs/proofs/embedding_witness.hpp"

namespace mrs::proofs {

/// An embedding in plain form: image[i] = h(module i of the sub-design); paths[k] is the super-design path of
/// sub.links()[k], from h(a) to h(b), both ends included.
struct OracleEmbedding {
  std::vector<graph::ModuleId> image;
  std::vector<std::vector<graph::ModuleId>> paths;
};

/// The largest designs the oracle accepts (enumeration grows like |M2|! / (|M2| - |M1|)! times path systems).
inline constexpr std::size_t kOracleMaxSub = 7;
inline constexpr std::size_t kOracleMaxSuper = 8;

/// Decides by enumeration: every injective map respecting functions, then every system of simple paths (one
/// per link, interiors avoiding all images and each other). Returns one embedding, or nullopt when none exists.
/// Preconditions: sub.module_count() <= kOracleMaxSub and super.module_count() <= kOracleMaxSuper.
[[nodiscard]] std::optional<OracleEmbedding> brute_force_embedding(const graph::Design& sub,
                                                                   const graph::Design& super);

/// Checks an embedding against Def. 3 directly. Returns an empty string when it is valid, otherwise the first
/// violated condition in words. O(|M1|·|M2| + total path length).
[[nodiscard]] std::string embedding_violation(const graph::Design& sub, const graph::Design& super,
                                              const OracleEmbedding& embedding);

/// The plain form of a witness: paths in the order of sub.links(), each from h(a) to h(b) (a path the witness
/// gives from the other end is reversed; a link without one gets an empty path, which embedding_violation
/// rejects). O(|links of sub| · |paths of witness| + total path length).
[[nodiscard]] OracleEmbedding plain_embedding(const graph::Design& sub, const EmbeddingWitness& witness);

/// The witness form of a plain embedding, path k carrying sub.links()[k]. Precondition: one path per link.
[[nodiscard]] EmbeddingWitness as_witness(const graph::Design& sub, const OracleEmbedding& embedding);

}  // namespace mrs::proofs
