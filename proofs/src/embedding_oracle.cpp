// SPDX-License-Identifier: BSD-3-Clause
// Deliberately plain: enumerate, then check. Nothing here is shared with the solvers or with check_embedding.
#include "mrs/proofs/embedding_oracle.hpp"

#include <algorithm>
#include <cstdint>

#include "mrs/core/assert.hpp"

namespace mrs::proofs {
namespace {

using graph::Design;
using graph::ModuleId;

ModuleId id_of(std::size_t i) { return ModuleId{static_cast<std::uint32_t>(i)}; }

class Enumerator {
 public:
  Enumerator(const Design& sub, const Design& super) : sub_(sub), super_(super) {}

  std::optional<OracleEmbedding> run() {
    image_.assign(sub_.module_count(), -1);
    used_.assign(super_.module_count(), false);
    if (map_from(0)) return result_;
    return std::nullopt;
  }

 private:
  // Step 1: injective maps respecting functions, module by module in index order.
  bool map_from(std::size_t i) {
    if (i == sub_.module_count()) return paths_for_map();
    for (std::size_t v = 0; v < super_.module_count(); ++v) {
      if (used_[v] || !sub_.modules()[i].functions.subset_of(super_.modules()[v].functions)) continue;
      used_[v] = true;
      image_[i] = static_cast<int>(v);
      if (map_from(i + 1)) return true;
      used_[v] = false;
      image_[i] = -1;
    }
    return false;
  }

  // Step 2: for a complete map, list every simple path of each link whose interior avoids all images, then look
  // for one path per link with pairwise disjoint interiors.
  bool paths_for_map() {
    const auto links = sub_.links();
    options_.assign(links.size(), {});
    for (std::size_t k = 0; k < links.size(); ++k) {
      std::vector<int> path{image_[links[k].a.index()]};
      std::vector<bool> on_path(super_.module_count(), false);
      on_path[static_cast<std::size_t>(path.front())] = true;
      all_paths(path, on_path, image_[links[k].b.index()], options_[k]);
      if (options_[k].empty()) return false;
    }
    interior_used_.assign(super_.module_count(), false);
    chosen_.assign(links.size(), 0);
    return choose_paths(0);
  }

  void all_paths(std::vector<int>& path, std::vector<bool>& on_path, int target, std::vector<std::vector<int>>& out) {
    for (const ModuleId w : super_.neighbours(id_of(static_cast<std::size_t>(path.back())))) {
      const auto wi = static_cast<int>(w.index());
      if (wi == target) {
        out.push_back(path);
        out.back().push_back(target);
        continue;
      }
      if (on_path[w.index()] || used_[w.index()]) continue;  // interiors avoid images
      on_path[w.index()] = true;
      path.push_back(wi);
      all_paths(path, on_path, target, out);
      path.pop_back();
      on_path[w.index()] = false;
    }
  }

  bool choose_paths(std::size_t k) {
    if (k == options_.size()) {
      result_.image.clear();
      for (const int v : image_) result_.image.push_back(id_of(static_cast<std::size_t>(v)));
      result_.paths.clear();
      for (std::size_t j = 0; j < options_.size(); ++j) {
        std::vector<ModuleId> p;
        for (const int v : options_[j][chosen_[j]]) p.push_back(id_of(static_cast<std::size_t>(v)));
        result_.paths.push_back(std::move(p));
      }
      return true;
    }
    for (std::size_t c = 0; c < options_[k].size(); ++c) {
      const auto& p = options_[k][c];
      bool clash = false;
      for (std::size_t j = 1; j + 1 < p.size(); ++j) clash = clash || interior_used_[static_cast<std::size_t>(p[j])];
      if (clash) continue;
      for (std::size_t j = 1; j + 1 < p.size(); ++j) interior_used_[static_cast<std::size_t>(p[j])] = true;
      chosen_[k] = c;
      if (choose_paths(k + 1)) return true;
      for (std::size_t j = 1; j + 1 < p.size(); ++j) interior_used_[static_cast<std::size_t>(p[j])] = false;
    }
    return false;
  }

  const Design& sub_;
  const Design& super_;
  std::vector<int> image_;
  std::vector<bool> used_;
  std::vector<std::vector<std::vector<int>>> options_;
  std::vector<bool> interior_used_;
  std::vector<std::size_t> chosen_;
  OracleEmbedding result_;
};

}  // namespace

std::optional<OracleEmbedding> brute_force_embedding(const Design& sub, const Design& super) {
  MRS_ASSERT(sub.module_count() <= kOracleMaxSub, "oracle: sub-design too large");
  MRS_ASSERT(super.module_count() <= kOracleMaxSuper, "oracle: super-design too large");
  return Enumerator(sub, super).run();
}

std::string embedding_violation(const Design& sub, const Design& super, const OracleEmbedding& embedding) {
  const std::size_t n1 = sub.module_count();
  const std::size_t n2 = super.module_count();
  if (embedding.image.size() != n1) return "the mapping does not cover every sub module";
  std::vector<int> preimage(n2, -1);
  for (std::size_t i = 0; i < n1; ++i) {
    const std::size_t v = embedding.image[i].index();
    if (v >= n2) return "module " + std::to_string(i) + " maps outside the super-design";
    if (preimage[v] >= 0)
      return "modules " + std::to_string(preimage[v]) + " and " + std::to_string(i) + " share an image";
    preimage[v] = static_cast<int>(i);
    if (!sub.modules()[i].functions.subset_of(super.modules()[v].functions))
      return "module " + std::to_string(i) + " has a function its image lacks";
  }
  const auto links = sub.links();
  if (embedding.paths.size() != links.size()) return "not exactly one path per link";
  std::vector<int> interior_of(n2, -1);  // which link's path passes through a vertex as an interior vertex
  for (std::size_t k = 0; k < links.size(); ++k) {
    const auto& p = embedding.paths[k];
    const std::string which = "path of link " + std::to_string(k);
    if (p.size() < 2) return which + " is too short";
    if (p.front() != embedding.image[links[k].a.index()] || p.back() != embedding.image[links[k].b.index()])
      return which + " does not join the images of its ends";
    for (std::size_t j = 0; j + 1 < p.size(); ++j) {
      if (p[j].index() >= n2 || p[j + 1].index() >= n2) return which + " leaves the super-design";
      if (!super.has_link(p[j], p[j + 1])) return which + " uses a missing link";
    }
    for (std::size_t j = 1; j + 1 < p.size(); ++j) {
      const std::size_t v = p[j].index();
      if (preimage[v] >= 0) return which + " passes through an image";
      if (interior_of[v] >= 0) return which + " crosses another path or itself";
      interior_of[v] = static_cast<int>(k);
    }
  }
  return {};
}

OracleEmbedding plain_embedding(const Design& sub, const EmbeddingWitness& witness) {
  OracleEmbedding e{witness.image, {}};
  for (const auto& link : sub.links()) {
    std::vector<ModuleId> found;
    for (const auto& p : witness.paths) {
      if (p.sub_a == link.a && p.sub_b == link.b) found = p.path;
      if (p.sub_a == link.b && p.sub_b == link.a) found.assign(p.path.rbegin(), p.path.rend());
    }
    e.paths.push_back(std::move(found));
  }
  return e;
}

EmbeddingWitness as_witness(const Design& sub, const OracleEmbedding& embedding) {
  const auto links = sub.links();
  MRS_ASSERT(embedding.paths.size() == links.size(), "as_witness: one path per link");
  EmbeddingWitness w;
  w.image = embedding.image;
  for (std::size_t k = 0; k < links.size(); ++k) w.paths.push_back({links[k].a, links[k].b, embedding.paths[k]});
  return w;
}

}  // namespace mrs::proofs
