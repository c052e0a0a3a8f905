// SPDX-License-Identifier: BSD-3-Clause
// The placement stage (docs/design/embedding.md, "Lattice designs"). A placement P (one of the 24 proper rotations,
// then a translation) is an embedding when every sub cell c lands on a super module P(c) whose functions contain the
// sub module's, and every sub link lands on a super link: then h(m) = module at P(cell(m)) is injective (P is a
// bijection of the lattice) and each link is carried by a path of length 1, so the three conditions of Def. 3 hold. The
// witness goes through proofs::check_embedding in decide() like any other.
//
// Enumeration. Any placement puts the anchor a (a sub module whose function set has the fewest compatible super
// modules) on some compatible super module v, and the rotation R then fixes the translation v − R·cell(a). So the
// trials are the 24 rotations × the compatible v, each checked cell by cell in breadth-first order from the
// anchor (a wrong trial usually fails within a few cells). A rotation whose rotated bounding box does not fit in
// the super's box is skipped, and so is a translation that pushes the box outside. Super cells are looked up in a
// dense grid over the super's box (or the design's hash map when the box is huge).
#include "placement.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <vector>

#include "cell_index.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/rotation.hpp"

namespace mrs::embedding::detail {
namespace {

using graph::Cell;
using graph::ModuleId;

constexpr std::uint32_t kEmpty = kNoCell;

/// The rotated box of `box` (the image of its two corners, sorted per axis).
Box rotated(const graph::Rotation& r, const Box& box) {
  const Cell a = r.apply(box.low);
  const Cell b = r.apply(box.high);
  return Box{{std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)},
             {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)}};
}

/// Sub modules in breadth-first order from `anchor`, then the other components in id order.
std::vector<ModuleId> bfs_order(const graph::Design& sub, ModuleId anchor) {
  std::vector<char> seen(sub.module_count(), 0);
  std::vector<ModuleId> order;
  order.reserve(sub.module_count());
  const auto grow = [&](ModuleId start) {
    seen[start.index()] = 1;
    std::size_t head = order.size();
    order.push_back(start);
    while (head < order.size()) {
      const ModuleId u = order[head++];
      for (const ModuleId w : sub.neighbours(u)) {
        if (seen[w.index()] == 0) {
          seen[w.index()] = 1;
          order.push_back(w);
        }
      }
    }
  };
  grow(anchor);
  for (const ModuleId m : sub.ids()) {
    if (seen[m.index()] == 0) grow(m);
  }
  return order;
}

}  // namespace

bool placement_applies(const graph::Design& sub, const graph::Design& super) {
  return !sub.empty() && !super.empty() && sub.has_cells() && super.has_cells();
}

StageOutcome find_placement(const graph::Design& sub, const graph::Design& super, const StageLimits& limits) {
  StageOutcome out;
  out.stage = Stage::placement;
  if (!placement_applies(sub, super)) {
    out.note = "placement needs a cell on every module of both designs";
    return out;
  }
  const auto& deadline = limits.deadline;
  std::uint64_t& trials = out.stats.placement_trials;
  const CellIndex index(super);
  const Box sub_box = box_of(sub);

  // The anchor: a sub module of the function set with the fewest compatible super modules (ties: lowest id).
  std::map<std::vector<std::string>, std::size_t> compatible_count;
  ModuleId anchor{0};
  std::size_t best = std::numeric_limits<std::size_t>::max();
  for (const ModuleId u : sub.ids()) {
    const graph::FunctionSet& f = sub.module(u).functions;
    auto [it, fresh] = compatible_count.try_emplace(f.names(), 0);
    if (fresh) {
      for (const auto& m : super.modules()) it->second += f.subset_of(m.functions) ? 1 : 0;
    }
    if (it->second < best) {
      best = it->second;
      anchor = u;
    }
  }
  if (best == 0) {
    out.note = "no super module can hold the functions of sub module " + sub.module(anchor).label.to_string();
    return out;
  }
  std::vector<ModuleId> targets;
  for (const ModuleId v : super.ids()) {
    if (sub.module(anchor).functions.subset_of(super.module(v).functions)) targets.push_back(v);
  }
  const std::vector<ModuleId> order = bfs_order(sub, anchor);
  const Cell anchor_cell = *sub.module(anchor).cell;
  const bool face_links = super.links_are_face_adjacency();
  std::vector<std::uint32_t> image(sub.module_count(), kEmpty);

  for (const graph::Rotation& rotation : graph::lattice_rotations()) {
    const Box turned = rotated(rotation, sub_box);
    if (turned.high.x - turned.low.x > index.box().high.x - index.box().low.x ||
        turned.high.y - turned.low.y > index.box().high.y - index.box().low.y ||
        turned.high.z - turned.low.z > index.box().high.z - index.box().low.z) {
      continue;
    }
    const Cell turned_anchor = rotation.apply(anchor_cell);
    for (const ModuleId v : targets) {
      if ((++trials & 63U) == 0 && deadline.expired()) {
        out.note = "time limit reached after " + std::to_string(trials) + " placement trials";
        return out;
      }
      const Cell translation = *super.module(v).cell - turned_anchor;
      if (!index.box().contains(turned.low + translation) || !index.box().contains(turned.high + translation)) {
        continue;
      }
      const graph::Pose placement{rotation, translation};
      bool fits = true;
      for (const ModuleId u : order) {
        const std::uint32_t w = index.at(placement.apply(*sub.module(u).cell));
        if (w == kEmpty || !sub.module(u).functions.subset_of(super.modules()[w].functions)) {
          fits = false;
          break;
        }
        image[u.index()] = w;
      }
      if (fits && !face_links) {
        for (const graph::Link& l : sub.links()) {
          if (!super.has_link(ModuleId{image[l.a.index()]}, ModuleId{image[l.b.index()]})) {
            fits = false;
            break;
          }
        }
      }
      if (!fits) continue;
      proofs::EmbeddingWitness witness;
      witness.image.reserve(sub.module_count());
      for (const std::uint32_t w : image) witness.image.push_back(ModuleId{w});
      for (const graph::Link& l : sub.links()) {
        witness.paths.push_back(
            proofs::LinkPath{l.a, l.b, {ModuleId{image[l.a.index()]}, ModuleId{image[l.b.index()]}}});
      }
      out.answer = Answer::yes;
      out.witness = std::move(witness);
      out.note = "placement: rotation " +
                 std::to_string(static_cast<std::size_t>(&rotation - graph::lattice_rotations().data())) +
                 " of 24, translation (" + std::to_string(translation.x) + ", " + std::to_string(translation.y) + ", " +
                 std::to_string(translation.z) + "), " + std::to_string(trials) + " trials";
      return out;
    }
  }
  out.note = "no rigid placement (24 rotations x " + std::to_string(targets.size()) + " anchor targets)";
  return out;
}

}  // namespace mrs::embedding::detail
