// SPDX-License-Identifier: BSD-3-Clause
// The stretched placement (see stretch.hpp). Why a solution is an embedding (Def. 3): write X, Y, Z for the
// sorted coordinate values of the (turned) sub cells and fx, fy, fz for strictly increasing maps into the super's
// coordinates. h(m) = module at (fx(x), fy(y), fz(z)) is injective because the three maps are. A sub link joins
// cells that differ by one step along one axis, say x to x' (consecutive values of X) at (y, z); its path is the
// straight segment (t, fy(y), fz(z)) for fx(x) ≤ t ≤ fx(x'). Its interior has t strictly between two consecutive
// values of fx, so it is no image (every image has its first coordinate in fx(X)) and meets no interior of a
// segment along y or z (theirs have first coordinate in fx(X)); two x-segments either lie on different lines
// (y, z) or cover disjoint open intervals of t. So paths are simple, internally disjoint and avoid all images.
// The witness still goes through proofs::check_embedding in decide().
//
// Search. Per symmetry, the variables are fx(X[0]), fy(Y[0]), fz(Z[0]), fx(X[1]), ... (round robin over the
// axes, so the sub cells near the low corner become checkable first); each constraint (a sub cell: its super
// module exists and holds its functions; a sub link: every module and link of its segment exists) is checked as
// soon as its last variable is set. Values ascend from one more than the previous value of the axis, leaving
// room for the values still to come.
#include "stretch.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

#include "cell_index.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/rotation.hpp"

namespace mrs::embedding::detail {
namespace {

using Clock = std::chrono::steady_clock;
using graph::Cell;
using graph::ModuleId;

constexpr std::uint32_t kEmpty = kNoCell;

int coordinate(Cell c, int axis) { return axis == 0 ? c.x : axis == 1 ? c.y : c.z; }

class Search {
 public:
  Search(const graph::Design& sub, const graph::Design& super, const mrs::Deadline& deadline, std::uint64_t node_limit)
      : sub_(sub), super_(super), cells_(super), deadline_(deadline), node_limit_(node_limit) {
    low_ = cells_.box().low;
    high_ = cells_.box().high;
    face_links_ = super.links_are_face_adjacency();
  }

  StageOutcome run() {
    StageOutcome out;
    out.stage = Stage::stretch;
    for (const graph::Rotation& rotation : graph::lattice_rotations()) {
      for (const bool mirror : {false, true}) {
        if (try_orientation(rotation, mirror)) {
          out.answer = Answer::yes;
          out.witness = witness();
          out.stats.nodes = nodes_;
          out.note = "stretched placement after " + std::to_string(nodes_) + " coordinate values";
          return out;
        }
        if (stopped_) {
          out.stats.nodes = nodes_;
          out.note = "stretched placement stopped at a limit after " + std::to_string(nodes_) + " values";
          return out;
        }
      }
    }
    out.stats.nodes = nodes_;
    out.note = "no stretched placement (48 symmetries, " + std::to_string(nodes_) + " values)";
    return out;
  }

 private:
  struct Var {
    int axis;
    std::size_t index;
  };

  std::uint32_t at(Cell c) const { return cells_.at(c); }

  Cell image_cell(std::size_t u) const {
    const auto& [ix, iy, iz] = index_[u];
    return Cell{map_[0][ix], map_[1][iy], map_[2][iz]};
  }

  bool try_orientation(const graph::Rotation& rotation, bool mirror) {
    const std::size_t n = sub_.module_count();
    turned_.resize(n);
    for (std::size_t u = 0; u < n; ++u) {
      Cell c = rotation.apply(*sub_.modules()[u].cell);
      if (mirror) c.x = -c.x;
      turned_[u] = c;
    }
    for (int a = 0; a < 3; ++a) {
      values_[a].clear();
      for (const Cell& c : turned_) values_[a].push_back(coordinate(c, a));
      std::sort(values_[a].begin(), values_[a].end());
      values_[a].erase(std::unique(values_[a].begin(), values_[a].end()), values_[a].end());
      if (static_cast<int>(values_[a].size()) > coordinate(high_, a) - coordinate(low_, a) + 1) return false;
      map_[a].assign(values_[a].size(), 0);
    }
    index_.resize(n);
    for (std::size_t u = 0; u < n; ++u) {
      for (int a = 0; a < 3; ++a) {
        const auto& v = values_[a];
        index_[u][static_cast<std::size_t>(a)] =
            static_cast<std::size_t>(std::lower_bound(v.begin(), v.end(), coordinate(turned_[u], a)) - v.begin());
      }
    }
    // Two symmetries that give every sub module the same value indices pose the same problem (the masks and the
    // checks below depend only on the indices and the functions): a flat design meets each of its in-plane
    // placements twice (a half turn about an in-plane axis is a mirror in the plane), so skip the repeat.
    if (std::find(tried_.begin(), tried_.end(), index_) != tried_.end()) return false;
    tried_.push_back(index_);
    // Unary pruning: a coordinate value that holds a sub module with functions must be a coordinate of a super
    // module with those functions (its image has all three coordinates from the maps). Necessary, so no
    // solution is lost; it cuts the values of the axes that function modules pin down before any check runs.
    for (int a = 0; a < 3; ++a) {
      const int span = coordinate(high_, a) - coordinate(low_, a) + 1;
      allowed_[a].assign(values_[a].size(), std::vector<char>(static_cast<std::size_t>(span), 1));
    }
    for (std::size_t u = 0; u < n; ++u) {
      const auto& functions = sub_.modules()[u].functions;
      if (functions.empty()) continue;
      std::array<std::vector<char>, 3> seen;
      for (int a = 0; a < 3; ++a) seen[a].assign(allowed_[a].empty() ? 0 : allowed_[a][0].size(), 0);
      for (std::size_t v = 0; v < super_.module_count(); ++v) {
        if (!functions.subset_of(super_.modules()[v].functions)) continue;
        const Cell c = *super_.modules()[v].cell;
        for (int a = 0; a < 3; ++a) seen[a][static_cast<std::size_t>(coordinate(c, a) - coordinate(low_, a))] = 1;
      }
      for (int a = 0; a < 3; ++a) {
        auto& mask = allowed_[a][index_[u][static_cast<std::size_t>(a)]];
        for (std::size_t t = 0; t < mask.size(); ++t) mask[t] = mask[t] && seen[a][t];
      }
    }
    // Variable order and the step at which each variable is set.
    order_.clear();
    std::array<std::vector<std::size_t>, 3> step;
    for (std::size_t i = 0;; ++i) {
      bool any = false;
      for (int a = 0; a < 3; ++a) {
        if (i < values_[a].size()) {
          step[a].push_back(order_.size());
          order_.push_back({a, i});
          any = true;
        }
      }
      if (!any) break;
    }
    // Each constraint is checked at the step of its last variable: cells (kind 0) and links (kind 1).
    checks_.assign(order_.size(), {});
    for (std::size_t u = 0; u < n; ++u) {
      std::size_t last = 0;
      for (int a = 0; a < 3; ++a) last = std::max(last, step[a][index_[u][static_cast<std::size_t>(a)]]);
      checks_[last].push_back({0, u});
    }
    for (std::size_t k = 0; k < sub_.link_count(); ++k) {
      const graph::Link& l = sub_.links()[k];
      std::size_t last = 0;
      for (const ModuleId e : {l.a, l.b})
        for (int a = 0; a < 3; ++a) last = std::max(last, step[a][index_[e.index()][static_cast<std::size_t>(a)]]);
      checks_[last].push_back({1, k});
    }
    return descend(0);
  }

  bool check(const std::pair<int, std::size_t>& constraint) {
    if (constraint.first == 0) {
      const std::uint32_t w = at(image_cell(constraint.second));
      return w != kEmpty && sub_.modules()[constraint.second].functions.subset_of(super_.modules()[w].functions);
    }
    const graph::Link& l = sub_.links()[constraint.second];
    const Cell from = image_cell(l.a.index());
    const Cell to = image_cell(l.b.index());
    const Cell d{(to.x > from.x) - (to.x < from.x), (to.y > from.y) - (to.y < from.y),
                 (to.z > from.z) - (to.z < from.z)};
    std::uint32_t previous = at(from);
    for (Cell c = from; c != to;) {
      c = c + d;
      const std::uint32_t w = at(c);
      if (w == kEmpty) return false;
      if (!face_links_ && !super_.has_link(ModuleId{previous}, ModuleId{w})) return false;
      previous = w;
    }
    return true;
  }

  bool descend(std::size_t position) {
    if (position == order_.size()) return true;
    const auto [axis, i] = order_[position];
    const int remaining = static_cast<int>(values_[axis].size() - 1 - i);
    const int first = i == 0 ? coordinate(low_, axis) : map_[axis][i - 1] + 1;
    const int last = coordinate(high_, axis) - remaining;
    for (int value = first; value <= last; ++value) {
      if (++nodes_ >= node_limit_ || ((nodes_ & 1023U) == 0 && deadline_.expired())) {
        stopped_ = true;
        return false;
      }
      if (!allowed_[axis][i][static_cast<std::size_t>(value - coordinate(low_, axis))]) continue;
      map_[axis][i] = value;
      bool ok = true;
      for (const auto& c : checks_[position]) {
        if (!check(c)) {
          ok = false;
          break;
        }
      }
      if (ok && descend(position + 1)) return true;
      if (stopped_) return false;
    }
    return false;
  }

  proofs::EmbeddingWitness witness() const {
    proofs::EmbeddingWitness w;
    for (std::size_t u = 0; u < sub_.module_count(); ++u) w.image.push_back(ModuleId{at(image_cell(u))});
    for (const graph::Link& l : sub_.links()) {
      proofs::LinkPath lp{l.a, l.b, {}};
      const Cell from = image_cell(l.a.index());
      const Cell to = image_cell(l.b.index());
      const Cell d{(to.x > from.x) - (to.x < from.x), (to.y > from.y) - (to.y < from.y),
                   (to.z > from.z) - (to.z < from.z)};
      lp.path.push_back(ModuleId{at(from)});
      for (Cell c = from; c != to;) {
        c = c + d;
        lp.path.push_back(ModuleId{at(c)});
      }
      w.paths.push_back(std::move(lp));
    }
    return w;
  }

  const graph::Design& sub_;
  const graph::Design& super_;
  CellIndex cells_;  // the super's modules by cell (a dense grid on small boxes)
  mrs::Deadline deadline_;
  std::uint64_t node_limit_;
  Cell low_;
  Cell high_;
  bool face_links_ = false;
  std::vector<Cell> turned_;
  std::array<std::vector<int>, 3> values_;
  std::array<std::vector<int>, 3> map_;
  std::array<std::vector<std::vector<char>>, 3> allowed_;  // per axis, per coordinate value: super values left
  std::vector<std::array<std::size_t, 3>> index_;
  std::vector<std::vector<std::array<std::size_t, 3>>> tried_;  // the index_ of every symmetry searched so far
  std::vector<Var> order_;
  std::vector<std::vector<std::pair<int, std::size_t>>> checks_;
  std::uint64_t nodes_ = 0;
  bool stopped_ = false;
};

}  // namespace

StageOutcome find_stretched_placement(const graph::Design& sub, const graph::Design& super, const StageLimits& limits) {
  if (sub.empty() || super.empty() || !sub.has_cells() || !super.has_cells()) {
    StageOutcome out;
    out.stage = Stage::stretch;
    out.note = "stretched placement needs a cell on every module of both designs";
    return out;
  }
  return Search(sub, super, limits.deadline, limits.node_limit).run();
}

}  // namespace mrs::embedding::detail
