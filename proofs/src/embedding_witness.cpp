// SPDX-License-Identifier: BSD-3-Clause
// The independent checker of embedding witnesses (thesis Def. 3, docs/design/embedding.md). It reads only the two
// original designs and the witness, and deliberately shares nothing with embedding/: it walks the witness as given and
// tests each condition directly, so a bug in a solver cannot be mirrored by the same bug here.

#include "mrs/proofs/embedding_witness.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mrs::proofs {
namespace {

CheckResult fail(std::string reason) { return CheckResult{false, std::move(reason)}; }

std::string name_of(const graph::Design& design, graph::ModuleId id) { return design.module(id).label.to_string(); }

std::string link_name(const graph::Design& sub, graph::ModuleId a, graph::ModuleId b) {
  return "(" + name_of(sub, a) + ", " + name_of(sub, b) + ")";
}

}  // namespace

CheckResult check_embedding(const graph::Design& sub, const graph::Design& super, const EmbeddingWitness& witness) {
  const std::size_t n1 = sub.module_count();
  const std::size_t n2 = super.module_count();

  // h is total, lands in super, and is injective.
  if (witness.image.size() != n1) {
    return fail("the mapping has " + std::to_string(witness.image.size()) + " entries, the sub-design has " +
                std::to_string(n1) + " modules");
  }
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> preimage(n2, kNone);  // super index -> sub index mapped onto it
  for (std::size_t i = 0; i < n1; ++i) {
    const graph::ModuleId target = witness.image[i];
    if (target.index() >= n2) {
      return fail("module " + name_of(sub, graph::ModuleId{static_cast<std::uint32_t>(i)}) +
                  " maps outside the super-design");
    }
    if (preimage[target.index()] != kNone) {
      return fail("h is not injective: modules " + name_of(sub, graph::ModuleId{preimage[target.index()]}) + " and " +
                  name_of(sub, graph::ModuleId{static_cast<std::uint32_t>(i)}) + " both map to " +
                  name_of(super, target));
    }
    preimage[target.index()] = static_cast<std::uint32_t>(i);
  }

  // Functionality subsumption.
  for (std::size_t i = 0; i < n1; ++i) {
    const graph::ModuleId m{static_cast<std::uint32_t>(i)};
    if (!sub.module(m).functions.subset_of(super.module(witness.image[i]).functions)) {
      return fail("functions of " + name_of(sub, m) + " are not a subset of those of " +
                  name_of(super, witness.image[i]));
    }
  }

  // Exactly one path per link of sub: sort the links the witness claims and compare with sub's link list.
  if (witness.paths.size() != sub.link_count()) {
    return fail("the witness has " + std::to_string(witness.paths.size()) + " paths, the sub-design has " +
                std::to_string(sub.link_count()) + " links");
  }
  std::vector<std::pair<graph::Link, std::size_t>> claimed;  // normalised link -> path index
  claimed.reserve(witness.paths.size());
  for (std::size_t p = 0; p < witness.paths.size(); ++p) {
    const LinkPath& lp = witness.paths[p];
    if (lp.sub_a.index() >= n1 || lp.sub_b.index() >= n1) {
      return fail("path " + std::to_string(p) + " names a module outside the sub-design");
    }
    if (!sub.has_link(lp.sub_a, lp.sub_b)) {
      return fail("path " + std::to_string(p) + " carries " + link_name(sub, lp.sub_a, lp.sub_b) +
                  ", which is not a link of the sub-design");
    }
    const graph::Link link = lp.sub_a < lp.sub_b ? graph::Link{lp.sub_a, lp.sub_b} : graph::Link{lp.sub_b, lp.sub_a};
    claimed.emplace_back(link, p);
  }
  std::sort(claimed.begin(), claimed.end());
  for (std::size_t k = 1; k < claimed.size(); ++k) {
    if (claimed[k].first == claimed[k - 1].first) {
      return fail("link " + link_name(sub, claimed[k].first.a, claimed[k].first.b) + " has two paths");
    }
  }
  // Same count, all distinct, all links of sub: so every link of sub has exactly one path.

  // Each path: a simple path of super along existing links from h(a) to h(b); its interior avoids every image
  // and every other path's interior. Endpoints are images, so with injectivity this is exactly condition 3.
  std::vector<std::uint32_t> interior_owner(n2, kNone);  // super index -> path index using it as interior
  for (std::size_t p = 0; p < witness.paths.size(); ++p) {
    const LinkPath& lp = witness.paths[p];
    const auto& path = lp.path;
    const std::string what = "the path of link " + link_name(sub, lp.sub_a, lp.sub_b);
    if (path.size() < 2) return fail(what + " has fewer than two modules");
    for (const graph::ModuleId v : path) {
      if (v.index() >= n2) return fail(what + " names a module outside the super-design");
    }
    if (path.front() != witness.image[lp.sub_a.index()]) {
      return fail(what + " does not start at h(" + name_of(sub, lp.sub_a) + ")");
    }
    if (path.back() != witness.image[lp.sub_b.index()]) {
      return fail(what + " does not end at h(" + name_of(sub, lp.sub_b) + ")");
    }
    for (std::size_t k = 1; k < path.size(); ++k) {
      if (!super.has_link(path[k - 1], path[k])) {
        return fail(what + " uses " + name_of(super, path[k - 1]) + " - " + name_of(super, path[k]) +
                    ", which is not a link of the super-design");
      }
    }
    for (std::size_t k = 1; k + 1 < path.size(); ++k) {
      const graph::ModuleId v = path[k];
      if (preimage[v.index()] != kNone) {
        return fail(what + " passes through " + name_of(super, v) + ", the image of module " +
                    name_of(sub, graph::ModuleId{preimage[v.index()]}));
      }
      if (interior_owner[v.index()] != kNone) {
        if (interior_owner[v.index()] == p) return fail(what + " visits " + name_of(super, v) + " twice");
        const LinkPath& other = witness.paths[interior_owner[v.index()]];
        return fail(what + " and the path of link " + link_name(sub, other.sub_a, other.sub_b) + " share " +
                    name_of(super, v));
      }
      interior_owner[v.index()] = static_cast<std::uint32_t>(p);
    }
  }
  return CheckResult{true, {}};
}

}  // namespace mrs::proofs
