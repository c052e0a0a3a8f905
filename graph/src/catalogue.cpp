// SPDX-License-Identifier: BSD-3-Clause
// The built-in morphologies (docs/design/model.md). Each morphology is a parametric shape made of boxes, discs and
// paths:
//
// 1. A few *thickness* parameters (leg width, slab thickness, wheel radius, ...) follow from the asked count μ
//    through a rough size estimate, so that small robots are one module thick and large ones are solid.
// 2. The *free dimensions* (width, depth, heights, lengths) start from a proportional guess and grow one at a
//    time, always the one that lags its target proportion most, while the module count stays <= μ. A dimension
//    never runs more than 25 % ahead of the most lagging one, so the shape keeps its proportions.
// 3. The remainder (fewer modules than one more row of the most lagging dimension) is placed by a deterministic
//    growth: each extra module is the best-ranked empty cell next to the shape within a region chosen per shape
//    (the top row of the chair's backrest, the floor under a table top, the rim of a wheel, ...), so the result
//    stays connected and recognisable.
//
// Modules are labelled 0..n-1 in construction order and the cells are shifted so that the bounding box starts at
// (0, 0, 0). Axes: z is up; pictures look from (+x, +y, +z), so the "front" of a shape faces +x or +y.
#include "mrs/graph/catalogue.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <unordered_set>
#include <vector>

#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/generators.hpp"
#include "catalogue_functions.hpp"

namespace mrs::graph {
namespace {

constexpr std::size_t kMorphologyMin = 10;
constexpr std::size_t kMorphologyMax = 10'000;
constexpr std::size_t kGeneratorMax = 100'000;

// Distinct cells in insertion order, with the functions given to some of them.
class Shape {
 public:
  void add(Cell c, std::vector<std::string> functions = {}) {
    if (seen_.insert(c).second) {
      cells_.push_back(c);
      if (!functions.empty()) functions_[c] = std::move(functions);
    }
  }
  // The half-open box [x0, x1) x [y0, y1) x [z0, z1), bottom layer first.
  void box(int x0, int x1, int y0, int y1, int z0, int z1, const std::vector<std::string>& functions = {}) {
    for (int z = z0; z < z1; ++z)
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) add({x, y, z}, functions);
  }
  void set_functions(Cell c, std::vector<std::string> functions) {
    if (has(c)) functions_[c] = std::move(functions);
  }
  [[nodiscard]] bool has(Cell c) const { return seen_.count(c) != 0; }
  [[nodiscard]] std::size_t size() const { return cells_.size(); }
  [[nodiscard]] const std::vector<Cell>& cells() const { return cells_; }

  // The design: labels 0..n-1 in insertion order, cells shifted to start at the origin, face links.
  [[nodiscard]] Design to_design(std::string name) const {
    Cell low = cells_.empty() ? Cell{} : cells_.front();
    for (const Cell c : cells_) low = {std::min(low.x, c.x), std::min(low.y, c.y), std::min(low.z, c.z)};
    std::vector<Module> modules(cells_.size());
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      modules[i].label = ModuleLabel(static_cast<std::uint64_t>(i));
      modules[i].cell = cells_[i] - low;
      if (const auto it = functions_.find(cells_[i]); it != functions_.end()) {
        modules[i].functions = FunctionSet(it->second);
      }
    }
    return Design::with_face_links(std::move(name), std::move(modules));
  }

 private:
  std::vector<Cell> cells_;
  std::unordered_set<Cell, CellHash> seen_;
  std::map<Cell, std::vector<std::string>> functions_;
};

// Rank of an empty cell for the remainder growth (smaller first), or nullopt when the cell may not be used.
using GrowthKey = std::array<int, 4>;
using GrowthRule = std::function<std::optional<GrowthKey>(Cell)>;

// Adds `extra` cells, each the best-ranked allowed empty cell face-adjacent to the shape at that moment, so every
// added cell touches the shape and connectivity is kept. O((n + extra) log n).
void grow(Shape& shape, std::size_t extra, const GrowthRule& rule, const std::vector<std::string>& functions = {}) {
  std::set<std::pair<GrowthKey, Cell>> frontier;
  std::unordered_set<Cell, CellHash> queued;
  const auto consider = [&](Cell c) {
    for (const Cell d : kDirections) {
      const Cell next = c + d;
      if (shape.has(next) || queued.count(next) != 0) continue;
      if (const auto key = rule(next)) {
        frontier.emplace(*key, next);
        queued.insert(next);
      }
    }
  };
  for (const Cell c : shape.cells()) consider(c);
  for (std::size_t i = 0; i < extra; ++i) {
    MRS_ASSERT(!frontier.empty(), "the remainder region of a catalogue shape ran out of cells");
    const Cell c = frontier.begin()->second;
    frontier.erase(frontier.begin());
    shape.add(c, functions);
    consider(c);
  }
}

// One free dimension of a shape: its smallest value and its target proportion.
struct Dimension {
  int min;
  double weight;
};

using Values = std::vector<int>;

// Step 2 of the file comment: the free dimensions with the largest count <= target. `build_count` builds the
// shape and counts its modules; counts are memoised since the growth loop asks for the same values repeatedly.
Values fit_dimensions(std::size_t target, const std::vector<Dimension>& dims,
                      const std::function<std::size_t(const Values&)>& build_count) {
  std::map<Values, std::size_t> memo;
  const auto count = [&](const Values& v) {
    const auto it = memo.find(v);
    return it != memo.end() ? it->second : memo.emplace(v, build_count(v)).first->second;
  };
  const auto scaled = [&](double s) {
    Values v(dims.size());
    for (std::size_t i = 0; i < dims.size(); ++i) {
      v[i] = std::max(dims[i].min, static_cast<int>(std::lround(dims[i].weight * s)));
    }
    return v;
  };
  MRS_ASSERT(count(scaled(0.0)) <= target, "the smallest shape is larger than the target");
  // A proportional start: the largest scale whose shape fits, by doubling then bisection (to 1/8 of a step).
  double low = 0.0, high = 1.0;
  while (count(scaled(high)) <= target && high < 1e6) {
    low = high;
    high *= 2.0;
  }
  while (high - low > 0.125) {
    const double mid = (low + high) / 2.0;
    (count(scaled(mid)) <= target ? low : high) = mid;
  }
  Values v = scaled(low);
  // Then one dimension at a time, the most lagging first.
  for (;;) {
    // How far the most lagging dimension has come, counting its next step (so that a dimension still at 0
    // does not freeze all the others).
    double lag = 1e300;
    for (std::size_t i = 0; i < dims.size(); ++i) lag = std::min(lag, (v[i] + 1) / dims[i].weight);
    std::vector<std::size_t> order(dims.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return v[a] / dims[a].weight < v[b] / dims[b].weight; });
    const std::size_t now = count(v);
    bool grown = false;
    for (const std::size_t i : order) {
      if (v[i] + 1 > static_cast<int>(1.25 * dims[i].weight * lag) + 1) continue;  // keep proportions
      Values next = v;
      ++next[i];
      const std::size_t c = count(next);
      if (c > now && c <= target) {
        v = std::move(next);
        grown = true;
        break;
      }
    }
    if (!grown) return v;
  }
}

// Steps 1-3 for one shape: `build(thickness_scale, values)` makes the shape, `rule(values, shape)` ranks the
// remainder cells. The thickness scale starts at `estimate` and shrinks until the smallest shape fits.
using DimensionsAt = std::function<std::vector<Dimension>(double)>;

// Free dimensions that do not depend on the thickness scale.
DimensionsAt fixed(std::vector<Dimension> dims) {
  return [dims = std::move(dims)](double) { return dims; };
}

Design fitted(std::string name, std::size_t target, double estimate, const DimensionsAt& dims_at,
              const std::function<Shape(double, const Values&)>& build,
              const std::function<GrowthRule(double, const Values&, const Shape&)>& rule,
              const std::vector<std::string>& remainder_functions = {}) {
  const auto mins = [&](double scale) {
    const auto dims = dims_at(scale);
    Values v(dims.size());
    for (std::size_t i = 0; i < dims.size(); ++i) v[i] = dims[i].min;
    return v;
  };
  double scale = estimate;
  while (scale > 0.5 && build(scale, mins(scale)).size() > target) scale *= 0.85;
  if (scale <= 0.5) scale = 0.0;
  const Values values = fit_dimensions(target, dims_at(scale), [&](const Values& v) { return build(scale, v).size(); });
  Shape shape = build(scale, values);
  grow(shape, target - shape.size(), rule(scale, values, shape), remainder_functions);
  MRS_ASSERT(shape.size() == target, "a catalogue shape missed its module count");
  return shape.to_design(std::move(name));
}

int at_least(int low, double value) { return std::max(low, static_cast<int>(std::lround(value))); }

// ---- Chair (Roombots and M-TRAN): four legs, a seat slab, a backrest on the far (y = 0) edge. ----------------

struct ChairParts {
  int leg, seat, back;  // leg side, seat thickness, backrest thickness
};

ChairParts chair_parts(double s) { return {at_least(1, s / 5.0), at_least(1, s / 8.0), at_least(1, s / 8.0)}; }

// v = {width W (x), depth D (y), leg height H, backrest height B}.
Shape chair_shape(double s, const Values& v, bool mtran) {
  const auto [l, ts, tb] = chair_parts(s);
  const int w = v[0], d = v[1], h = v[2], b = v[3];
  const int leg = std::min(l, std::max(1, std::min(w, d) / 2));
  Shape shape;
  const std::vector<std::string> feet = mtran ? std::vector<std::string>{"wheel"} : std::vector<std::string>{};
  for (const int x0 : {0, w - leg})
    for (const int y0 : {0, d - leg}) {
      shape.box(x0, x0 + leg, y0, y0 + leg, 0, 1, feet);
      shape.box(x0, x0 + leg, y0, y0 + leg, 1, h);
    }
  shape.box(0, w, 0, d, h, h + ts);
  shape.box(0, w, 0, std::min(tb, d), h + ts, h + ts + b);
  if (mtran) {
    shape.set_functions({w / 2, 0, h + ts + b - 1}, {"sense"});  // a camera on top of the backrest
  } else {
    shape.set_functions({w / 2, d / 2, h + ts - 1}, {"sense"});  // a seat sensor: someone is sitting
  }
  return shape;
}

GrowthRule chair_rule(double s, const Values& v) {
  const auto [l, ts, tb] = chair_parts(s);
  (void)l;
  const int w = v[0], d = v[1], h = v[2], top = h + ts + v[3];
  const int back = std::min(tb, d);
  return [=](Cell c) -> std::optional<GrowthKey> {
    if (c.x < 0 || c.x >= w || c.y < 0 || c.y >= d) return std::nullopt;
    if (c.z >= top && c.y < back) return GrowthKey{0, c.z, c.x, c.y};  // the backrest's next rows
    if (c.z < h && c.z >= 0) return GrowthKey{1, -c.z, c.y, c.x};      // a second seat layer below the seat
    return std::nullopt;
  };
}

Design make_chair(std::string name, std::size_t n, bool mtran) {
  const double estimate = std::cbrt(static_cast<double>(n) / 0.378);
  return fitted(
      std::move(name), n, estimate, fixed({{2, 1.0}, {2, 1.0}, {1, 0.8}, {1, 1.0}}),
      [=](double s, const Values& v) { return chair_shape(s, v, mtran); },
      [](double s, const Values& v, const Shape&) { return chair_rule(s, v); });
}

// ---- Table (Roombots): a top slab on four legs. -----------------------------------------------------------------

struct TableParts {
  int leg, top;
};
TableParts table_parts(double s) { return {at_least(1, s / 10.0), at_least(1, s / 12.0)}; }

// v = {width W (x), depth D (y), leg height H}.
Shape table_shape(double s, const Values& v) {
  const auto [l, t] = table_parts(s);
  const int w = v[0], d = v[1], h = v[2];
  const int leg = std::min(l, std::max(1, std::min(w, d) / 2));
  Shape shape;
  for (const int x0 : {0, w - leg})
    for (const int y0 : {0, d - leg}) shape.box(x0, x0 + leg, y0, y0 + leg, 0, h);
  shape.box(0, w, 0, d, h, h + t);
  shape.set_functions({w / 2, d / 2, h + t - 1}, {"sense"});  // reads what is put on the table
  return shape;
}

GrowthRule table_rule(const Values& v) {
  const int w = v[0], d = v[1], h = v[2];
  return [=](Cell c) -> std::optional<GrowthKey> {
    if (c.x < 0 || c.x >= w || c.y < 0 || c.y >= d || c.z < 0) return std::nullopt;
    if (c.z < h) return GrowthKey{0, -c.z, c.y, c.x};  // an apron layer under the top
    return GrowthKey{1, c.z, c.y, c.x};                // small tables: a second layer on top
  };
}

Design make_table(std::size_t n) {
  const double estimate = std::cbrt(static_cast<double>(n) / 0.072);
  return fitted(
      "table", n, estimate, fixed({{2, 1.0}, {2, 0.6}, {1, 0.55}}),
      [](double s, const Values& v) { return table_shape(s, v); },
      [](double, const Values& v, const Shape&) { return table_rule(v); });
}

// ---- Cane (Roombots): a vertical shaft with a hooked handle (grip) and a sensing tip. -------------------------

int cane_side(double s) { return at_least(1, s); }

// v = {shaft height S, handle length A, crook drop C}.
Shape cane_shape(double s, const Values& v) {
  const int l = cane_side(s);
  // The arm reaches at least three sides out, so that the crook hangs clear of the shaft.
  const int shaft = v[0], arm = v[1], crook = std::min(v[2], shaft - 1);
  Shape shape;
  shape.box(0, l, 0, l, 0, 1, {"sense"});  // the tip feels the floor
  shape.box(0, l, 0, l, 1, shaft);
  shape.box(0, arm, 0, l, shaft, shaft + l, {"grip"});
  shape.box(arm - l, arm, 0, l, shaft - crook, shaft);
  return shape;
}

GrowthRule cane_rule(double s, const Values& v) {
  const int l = cane_side(s);
  const int shaft = v[0], arm = v[1], crook = std::min(v[2], shaft - 1);
  // A longer crook: whole layers below its end.
  return [=](Cell c) -> std::optional<GrowthKey> {
    if (c.x < arm - l || c.x >= arm || c.y < 0 || c.y >= l || c.z >= shaft - crook || c.z < 1) return std::nullopt;
    return GrowthKey{-c.z, c.y, c.x, 0};
  };
}

Design make_cane(std::size_t n) {
  // Shaft : arm : crook = 3 : 1 : 0.6 whatever the count (the arm reaches at least three sides out, so that the
  // crook hangs clear of the shaft); the side follows the count so that the cane stays a cane, not a pole.
  const double estimate = std::cbrt(static_cast<double>(n) / 10.0);
  return fitted(
      "cane", n, estimate,
      [](double s) {
        const int l = cane_side(s);
        return std::vector<Dimension>{{4 * l + 2, 3.0}, {2 * l + 1, 1.0}, {1, 0.6}};
      },
      [](double s, const Values& v) { return cane_shape(s, v); },
      [](double s, const Values& v, const Shape&) { return cane_rule(s, v); });
}

// ---- Wall (M-TRAN): a vertical slab with two sensing top corners. ----------------------------------------------

int wall_thickness(double s) { return at_least(1, s / 40.0); }

// v = {width W (x), height H (z)}.
Shape wall_shape(double s, const Values& v) {
  const int t = wall_thickness(s);
  const int w = v[0], h = v[1];
  Shape shape;
  shape.box(0, w, 0, t, 0, h);
  shape.set_functions({0, t - 1, h - 1}, {"sense"});
  shape.set_functions({w - 1, t - 1, h - 1}, {"sense"});
  return shape;
}

Design make_wall(std::size_t n) {
  const double estimate = std::sqrt(static_cast<double>(n) / 0.6);
  return fitted(
      "wall", n, estimate, fixed({{2, 1.0}, {1, 0.6}}), [](double s, const Values& v) { return wall_shape(s, v); },
      [](double s, const Values& v, const Shape&) -> GrowthRule {
        const int t = wall_thickness(s), w = v[0], h = v[1];
        return [=](Cell c) -> std::optional<GrowthKey> {  // the next rows on top
          if (c.x < 0 || c.x >= w || c.y < 0 || c.y >= t || c.z < h) return std::nullopt;
          return GrowthKey{c.z, c.x, c.y, 0};
        };
      });
}

// ---- Stroller (M-TRAN): a chassis on four wheels, a basket, and a handle with a grip bar at the back. ----------

struct StrollerParts {
  int radius, wall;  // wheel radius, thickness of walls, posts and wheels
};
StrollerParts stroller_parts(double s) {
  return {s < 1.0 ? 0 : static_cast<int>(std::lround(s / 6.0)), at_least(1, s / 12.0)};
}

bool in_disc(int dx, int dz, int r) { return dx * dx + dz * dz <= r * r + 0.8 * r; }

// v = {length Lx (x), width Wy (y), basket height Hb, handle height Hh}; the front faces +x. Lx >= 4r + 3 and
// Wy >= 2p (see make_stroller).
Shape stroller_shape(double s, const Values& v) {
  const auto [r, p] = stroller_parts(s);
  const int lx = v[0], wy = v[1], hb = v[2], hh = v[3];
  const int base = 2 * r + 1;  // chassis layer, just above the wheels
  Shape shape;
  for (const int cx : {r, lx - 1 - r})
    for (const int y0 : {0, wy - p})
      for (int dz = -r; dz <= r; ++dz)
        for (int dx = -r; dx <= r; ++dx)
          if (in_disc(dx, dz, r)) shape.box(cx + dx, cx + dx + 1, y0, y0 + p, r + dz, r + dz + 1, {"wheel"});
  shape.box(0, lx, 0, wy, base, base + 1);
  for (int z = base + 1; z < base + 1 + hb; ++z)
    for (int y = 0; y < wy; ++y)
      for (int x = 0; x < lx; ++x)
        if (x < p || x >= lx - p || y < p || y >= wy - p) shape.add({x, y, z});
  // The handle: two posts at the back corners, a grip bar across their tops.
  for (const int y0 : {0, wy - p}) shape.box(0, p, y0, y0 + p, base + 1, base + 1 + hh);
  if (hh > 0) shape.box(0, p, 0, wy, base + 1 + hh, base + 1 + hh + p, {"grip"});
  // Two sensors at the front corners of the basket rim (or of the chassis, without a basket).
  const int rim = base + hb;
  shape.set_functions({lx - 1, 0, rim}, {"sense"});
  shape.set_functions({lx - 1, wy - 1, rim}, {"sense"});
  return shape;
}

Design make_stroller(std::size_t n) {
  const double estimate = std::cbrt(static_cast<double>(n) / 0.13);
  return fitted(
      "stroller", n, estimate,
      [](double s) {
        // The smallest chassis holds two wheels a side with a gap between them (4r + 3 by 2p + 1); the tiniest
        // strollers (one-cell wheels) may close the gap across.
        const auto [r, p] = stroller_parts(s);
        return std::vector<Dimension>{{4 * r + 3, 1.0}, {r == 0 ? 2 * p : 2 * p + 1, 0.6}, {0, 0.2}, {0, 0.9}};
      },
      [](double s, const Values& v) { return stroller_shape(s, v); },
      [](double s, const Values& v, const Shape&) -> GrowthRule {
        // Plain variables, not a structured binding: clang 14 cannot capture bindings in the lambda below.
        const StrollerParts parts = stroller_parts(s);
        const int r = parts.radius, p = parts.wall;
        const int lx = v[0], wy = v[1], base = 2 * r + 1;
        // Higher basket walls, lowest row first.
        return [=](Cell c) -> std::optional<GrowthKey> {
          if (c.x < 0 || c.x >= lx || c.y < 0 || c.y >= wy || c.z <= base) return std::nullopt;
          if (!(c.x < p || c.x >= lx - p || c.y < p || c.y >= wy - p)) return std::nullopt;
          return GrowthKey{c.z, c.x, c.y, 0};
        };
      });
}

// ---- Boat (sensing): an open hull tapering to a bow at +x, a mast with a sail. --------------------------------

// v = {length Lb (x), beam Bb (y), depth Dh (z), mast height M}.
struct BoatGeometry {
  int length, beam, depth;
  // Whether (x, y, z) is inside the solid hull: the planform narrows to the bow, the cross-section to the keel.
  [[nodiscard]] bool solid(Cell c) const {
    if (c.x < 0 || c.x >= length || c.z < 0 || c.z >= depth || c.y < 0 || c.y >= beam) return false;
    const double centre = (beam - 1) / 2.0;
    const int bow = std::max(1, std::min(length - 1, beam));
    const double plan = c.x >= length - bow ? (length - c.x) / static_cast<double>(bow + 1) : 1.0;
    const double section = depth == 1 ? 1.0 : 0.45 + 0.55 * c.z / static_cast<double>(depth - 1);
    // The centre line (one or two cells) is always inside, so the keel runs the whole length.
    return std::abs(c.y - centre) <= std::max(0.5, (beam / 2.0) * plan * section) + 0.01;
  }
};

Shape boat_shape(const Values& v) {
  const BoatGeometry g{v[0], v[1], v[2]};
  const int mast = v[3];
  Shape shape;
  // The hull's shell: the bottom layer and every cell with an empty neighbour beside (diagonals too) or below it.
  for (int z = 0; z < g.depth; ++z)
    for (int y = 0; y < g.beam; ++y)
      for (int x = 0; x < g.length; ++x) {
        const Cell c{x, y, z};
        if (!g.solid(c)) continue;
        // Diagonal neighbours count too: along the tapering bow the boundary steps diagonally, and only this keeps
        // the shell face-connected.
        bool shell = z == 0 || !g.solid({x, y, z - 1});
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) shell = shell || !g.solid({x + dx, y + dy, z});
        if (shell) shape.add(c);
      }
  const int cy = (g.beam - 1) / 2;
  const int mx = std::max(0, (g.length - std::max(1, std::min(g.length - 1, g.beam))) / 2);
  // The stern's propeller, the bow's sonar (the foremost bottom cell on the centre line).
  shape.set_functions({0, cy, 0}, {"propel"});
  for (int x = g.length - 1; x >= 0; --x)
    if (shape.has({x, cy, 0})) {
      shape.set_functions({x, cy, 0}, {"sense"});
      break;
    }
  // Mast from the keel up, a triangular sail behind it.
  shape.box(mx, mx + 1, cy, cy + 1, 1, g.depth + mast);
  for (int k = 1; k < mast; ++k) {
    const int reach = (mast - k) * std::max(1, mx) / std::max(1, mast);
    for (int dx = 1; dx <= reach; ++dx) shape.add({mx - dx, cy, g.depth + k - 1});
  }
  return shape;
}

Design make_boat(std::size_t n) {
  return fitted(
      "boat", n, 0.0, fixed({{3, 1.0}, {1, 0.4}, {1, 0.2}, {0, 0.6}}),
      [](double, const Values& v) { return boat_shape(v); },
      [](double, const Values& v, const Shape&) -> GrowthRule {
        const BoatGeometry g{v[0], v[1], v[2]};
        const int cy = (g.beam - 1) / 2;
        const int mx = std::max(0, (g.length - std::max(1, std::min(g.length - 1, g.beam))) / 2);
        // Ballast inside the hull from the keel up, then a taller mast.
        return [=](Cell c) -> std::optional<GrowthKey> {
          if (g.solid(c)) return GrowthKey{0, c.z, c.x, c.y};
          if (c.x == mx && c.y == cy && c.z >= g.depth) return GrowthKey{1, c.z, 0, 0};
          return std::nullopt;
        };
      });
}

// ---- Wheel (sensing): a rim, four spokes and a hub, standing in the x-z plane. ---------------------------------

int wheel_thickness(double s) { return at_least(1, s / 5.0); }

// The rim is the 4-connected band of cells whose centre lies within [inner, outer] of the wheel's centre.
bool in_rim(int dx, int dz, int outer, int inner) {
  const double d = std::sqrt(static_cast<double>(dx * dx + dz * dz));
  return d <= outer + 0.5 && d > inner + 0.5;
}

// v = {outer radius Ro, rim width Rw, hub radius Rh}.
Shape wheel_shape(double s, const Values& v) {
  const int t = wheel_thickness(s);
  const int outer = v[0], inner = std::max(0, v[0] - v[1]), hub = std::min(v[2], inner);
  Shape shape;
  const auto column = [&](int dx, int dz, const std::vector<std::string>& f) {
    shape.box(dx, dx + 1, 0, t, dz, dz + 1, f);
  };
  column(0, 0, {"sense"});  // the hub's centre: an inertial sensor
  for (int dz = -outer; dz <= outer; ++dz)
    for (int dx = -outer; dx <= outer; ++dx) {
      if (in_rim(dx, dz, outer, inner)) {
        column(dx, dz, {"wheel"});
        // Close diagonal gaps so the rim stays face-connected: where the band steps diagonally, fill the corner.
        for (const int sx : {-1, 1})
          for (const int sz : {-1, 1})
            if (in_rim(dx + sx, dz + sz, outer, inner) && !in_rim(dx + sx, dz, outer, inner) &&
                !in_rim(dx, dz + sz, outer, inner)) {
              const bool outward = (dx + sx) * (dx + sx) + dz * dz >= dx * dx + (dz + sz) * (dz + sz);
              column(outward ? dx : dx + sx, outward ? dz + sz : dz, {"wheel"});
            }
      } else if (dx * dx + dz * dz <= hub * hub + hub) {
        column(dx, dz, {});
      }
    }
  // Spokes from the hub to the rim along the four axes.
  for (int k = 1; k <= inner; ++k) {
    column(k, 0, {});
    column(-k, 0, {});
    column(0, k, {});
    column(0, -k, {});
  }
  return shape;
}

Design make_wheel(std::size_t n) {
  const double estimate = std::cbrt(static_cast<double>(n) / 0.217);
  return fitted(
      "wheel", n, estimate, fixed({{1, 1.0}, {1, 0.18}, {0, 0.2}}),
      [](double s, const Values& v) { return wheel_shape(s, v); },
      [](double s, const Values& v, const Shape&) -> GrowthRule {
        const int t = wheel_thickness(s), outer = v[0];
        // A tread around the rim, laid around the circle from the bottom.
        return [=](Cell c) -> std::optional<GrowthKey> {
          if (c.y < 0 || c.y >= t) return std::nullopt;
          const double d = std::sqrt(static_cast<double>(c.x * c.x + c.z * c.z));
          if (d <= outer + 0.5) return std::nullopt;
          const int angle =
              static_cast<int>(std::lround(std::atan2(static_cast<double>(c.x), -static_cast<double>(c.z)) * 1000.0));
          return GrowthKey{static_cast<int>(std::ceil(d - outer - 0.5)), angle < 0 ? angle + 7000 : angle, c.y, 0};
        };
      },
      {"wheel"});
}

// ---- Snake (sensing): a body winding along +x on the ground, a raised head with sensors at the front. ---------

int snake_side(double s) { return at_least(1, s); }

// v = {body length L (x), amplitude A (y)}.
Shape snake_shape(double s, const Values& v, bool big_head) {
  const int p = snake_side(s);
  const int length = v[0], amplitude = v[1];
  const double period = std::max(8.0, 14.0 * p);
  Shape shape;
  const auto body = [&](int x, int y) { shape.box(x, x + p, y, y + p, 0, p); };
  int previous = 0;
  for (int x = 0; x < length; ++x) {
    const int y = static_cast<int>(std::lround(amplitude * std::sin(2.0 * 3.14159265358979 * x / period)));
    // Step sideways one cell at a time so consecutive body cross-sections share faces.
    for (int step = previous; step != y; step += (y > previous ? 1 : -1)) body(x, step);
    body(x, y);
    previous = y;
  }
  const int grow = big_head ? std::max(1, p / 2) : 0;
  const int hx = length, hl = p + 1;
  shape.box(hx, hx + hl, previous - grow, previous + p + grow, 0, p + grow);
  for (int z = 0; z < p + grow; ++z)
    for (int y = previous - grow; y < previous + p + grow; ++y)
      if (z == p + grow - 1 || y == previous - grow || y == previous + p + grow - 1)
        shape.set_functions({hx + hl - 1, y, z}, {"sense"});
  return shape;
}

Design make_snake(std::size_t n) {
  const double estimate = std::cbrt(static_cast<double>(n) / 40.0);
  const bool big_head = n >= 30;
  return fitted(
      "snake", n, estimate, fixed({{1, 1.0}, {0, 0.08}}),
      [=](double s, const Values& v) { return snake_shape(s, v, big_head); },
      [](double s, const Values&, const Shape&) -> GrowthRule {
        const int p = snake_side(s);
        // A longer tail: whole cross-sections behind the first one.
        return [=](Cell c) -> std::optional<GrowthKey> {
          if (c.x >= 0 || c.y < 0 || c.y >= p || c.z < 0 || c.z >= p) return std::nullopt;
          return GrowthKey{-c.x, c.z, c.y, 0};
        };
      });
}

constexpr std::array<CatalogueEntry, 13> kCatalogue{{
    {"chair", "roombots", kMorphologyMin, kMorphologyMax, false,
     "Roombots chair: four legs, a seat, a backrest; a sense module at the seat's centre"},
    {"table", "roombots", kMorphologyMin, kMorphologyMax, false,
     "Roombots table: a top on four legs; a sense module at the top's centre"},
    {"cane", "roombots", kMorphologyMin, kMorphologyMax, false,
     "Roombots cane: a shaft with a hooked handle; grip modules on the handle, a sense module at the tip"},
    {"mtran-chair", "mtran", kMorphologyMin, kMorphologyMax, false,
     "M-TRAN chair: four legs on wheel modules, a seat, a backrest with a sense module on top"},
    {"wall", "mtran", kMorphologyMin, kMorphologyMax, false,
     "M-TRAN wall: a vertical slab; sense modules at its two top corners"},
    {"stroller", "mtran", kMorphologyMin, kMorphologyMax, false,
     "M-TRAN stroller: a chassis on four wheels (wheel), a basket, a handle with a grip bar, two front sensors"},
    {"boat", "sensing", kMorphologyMin, kMorphologyMax, false,
     "boat: an open hull with a mast and sail; a propel module at the stern, a sense module at the bow"},
    {"wheel", "sensing", kMorphologyMin, kMorphologyMax, false,
     "wheel: a rim of wheel modules, four spokes, a hub with a sense module"},
    {"snake", "sensing", kMorphologyMin, kMorphologyMax, false,
     "snake: a long winding body with a raised head whose front carries sense modules"},
    {"chain", "generator", 1, kGeneratorMax, false, "a straight chain of modules along +x"},
    {"tree", "generator", 1, kGeneratorMax, true, "a random tree (no cells) with maximum degree 4"},
    {"polycube", "generator", 1, kGeneratorMax, true, "a random connected polycube grown cell by cell (Eden growth)"},
    {"polycube-tree", "generator", 1, kGeneratorMax, true,
     "a random spanning tree of a random polycube: lattice cells, tree links"},
}};

std::string accepted_kinds() {
  std::string text;
  for (const auto& entry : kCatalogue) {
    if (!text.empty()) text += ", ";
    text += std::string(entry.name) + " (" + std::to_string(entry.min_modules) + ".." +
            std::to_string(entry.max_modules) + ")";
  }
  return text;
}

}  // namespace

std::span<const CatalogueEntry> catalogue() { return kCatalogue; }

std::optional<CatalogueEntry> find_kind(std::string_view name) {
  for (const auto& entry : kCatalogue)
    if (entry.name == name) return entry;
  return std::nullopt;
}

Design make_design(std::string_view name, std::size_t modules, std::uint64_t seed) {
  const auto entry = find_kind(name);
  if (!entry) {
    throw InputError("generate", "", "unknown kind '" + std::string(name) + "'; expected one of: " + accepted_kinds());
  }
  if (modules < entry->min_modules || modules > entry->max_modules) {
    throw InputError("generate", "",
                     "kind '" + std::string(name) + "' takes " + std::to_string(entry->min_modules) + ".." +
                         std::to_string(entry->max_modules) + " modules, not " + std::to_string(modules) +
                         "; accepted kinds: " + accepted_kinds());
  }
  const auto morphology = [&](Design shape) { return detail::with_scenario_functions(shape, entry->scenario, name); };
  if (name == "chair") return morphology(make_chair("chair", modules, false));
  if (name == "mtran-chair") return morphology(make_chair("mtran-chair", modules, true));
  if (name == "table") return morphology(make_table(modules));
  if (name == "cane") return morphology(make_cane(modules));
  if (name == "wall") return morphology(make_wall(modules));
  if (name == "stroller") return morphology(make_stroller(modules));
  if (name == "boat") return morphology(make_boat(modules));
  if (name == "wheel") return morphology(make_wheel(modules));
  if (name == "snake") return morphology(make_snake(modules));
  if (name == "chain") return chain(modules).renamed("chain");
  if (name == "tree") return random_tree(modules, 4, seed).renamed("tree");
  if (name == "polycube") return random_polycube(modules, seed).renamed("polycube");
  return random_polycube_tree(modules, seed).renamed("polycube-tree");
}

}  // namespace mrs::graph
