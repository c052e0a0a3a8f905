// SPDX-License-Identifier: BSD-3-Clause
// Goal assignment: which start module is matched with which goal cell, and the lower bound on moves it gives.
#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <tuple>
#include <unordered_set>
#include <vector>

#include "mrs/core/assert.hpp"
#include "function_kinds.hpp"
#include "hungarian.hpp"
#include "search.hpp"
#include "mrs/graph/rotation.hpp"
#include "mrs/planning/plan.hpp"

namespace mrs::planning {
namespace {

using graph::Cell;

}  // namespace

int move_distance(Cell a, Cell b) {
  const int dx = std::abs(a.x - b.x);
  const int dy = std::abs(a.y - b.y);
  const int dz = std::abs(a.z - b.z);
  const int linf = std::max({dx, dy, dz});
  const int l1 = dx + dy + dz;
  return std::max(linf, (l1 + 1) / 2);
}

std::string detail::function_shortage(const graph::Configuration& have, const graph::Configuration& need,
                                      std::string_view have_name, std::string_view need_name) {
  std::map<std::string, std::size_t> needed;
  std::map<std::string, std::size_t> had;
  for (const graph::Module& m : need.design().modules())
    for (const std::string& f : m.functions.names()) ++needed[f];
  for (const graph::Module& m : have.design().modules())
    for (const std::string& f : m.functions.names()) ++had[f];
  std::string text;
  for (const auto& [f, count] : needed) {
    const std::size_t got = had.contains(f) ? had.at(f) : 0;
    if (got >= count) continue;
    text += (text.empty() ? "" : "; ") + std::string("function '") + f + "' is short by " +
            std::to_string(count - got) + " (the " + std::string(need_name) + " needs " + std::to_string(count) +
            " modules with it, the " + std::string(have_name) + " has " + std::to_string(got) + ")";
  }
  return text;
}

namespace {

// Which function the goal needs more of than the start has, and by how many; or, when every function count
// suffices but the modules cannot be matched (a module with {a, b} cannot serve both an `a` and a `b` goal
// module), the goal function set that cannot be served.
std::string describe_shortage(const graph::Configuration& start, const graph::Configuration& goal,
                              const std::optional<graph::FunctionSet>& unserved) {
  std::string text = detail::function_shortage(start, goal, "start", "goal");
  if (!text.empty() || !unserved) return text;
  std::string set;
  for (const std::string& f : unserved->names()) set += (set.empty() ? "" : ", ") + f;
  return "no function-compatible assignment: the start's modules cannot serve every goal module with functions [" +
         set + "] at once";
}

}  // namespace

AssignmentResult min_cost_assignment(const graph::Configuration& start, const graph::Configuration& goal,
                                     std::size_t exact_limit) {
  return detail::min_cost_assignment_until(start, goal, exact_limit, {});
}

AssignmentResult min_cost_assignment(const graph::Configuration& start, const graph::Configuration& goal,
                                     std::size_t exact_limit, const mrs::Deadline& deadline) {
  return detail::min_cost_assignment_until(start, goal, exact_limit, detail::stop_of(deadline));
}

namespace {

// The modules left after the settled ones, rows (start modules) against columns (goal modules), with the
// compatibility of every pair through the distinct function sets (few), so that the cost is cheap.
struct Unmatched {
  const std::vector<Cell>& start_cells;
  const std::vector<Cell>& goal_cells;
  std::vector<std::size_t> rows;  // start modules not matched in place
  std::vector<std::size_t> cols;  // goal modules not taken
  std::vector<graph::FunctionSet> kinds;
  std::vector<std::size_t> row_kind, col_kind;
  std::vector<char> compatible;
  std::int64_t forbidden = 0;

  std::size_t kind_of(const graph::FunctionSet& f) {
    const auto it = std::find(kinds.begin(), kinds.end(), f);
    if (it != kinds.end()) return static_cast<std::size_t>(it - kinds.begin());
    kinds.push_back(f);
    return kinds.size() - 1;
  }
  [[nodiscard]] bool ok(std::size_t r, std::size_t c) const {
    return compatible[row_kind[r] * kinds.size() + col_kind[c]] != 0;
  }
  [[nodiscard]] std::int64_t cost(std::size_t r, std::size_t c) const {
    return ok(r, c) ? move_distance(start_cells[rows[r]], goal_cells[cols[c]]) : forbidden;
  }
  void take(AssignmentResult& result, std::size_t r, std::size_t c) const {
    result.assigned_cell[rows[r]] = goal_cells[cols[c]];
    result.goal_of[rows[r]] = cols[c];
    result.cost += static_cast<std::size_t>(cost(r, c));
  }
};

void classify(Unmatched& u, std::span<const graph::Module> smods, std::span<const graph::Module> gmods) {
  const std::size_t k = u.rows.size();
  u.row_kind.resize(k);
  u.col_kind.resize(k);
  for (std::size_t r = 0; r < k; ++r) u.row_kind[r] = u.kind_of(smods[u.rows[r]].functions);
  for (std::size_t c = 0; c < k; ++c) u.col_kind[c] = u.kind_of(gmods[u.cols[c]].functions);
  const auto& kinds = u.kinds;
  u.compatible.assign(kinds.size() * kinds.size(), 0);
  for (std::size_t a = 0; a < kinds.size(); ++a)
    for (std::size_t b = 0; b < kinds.size(); ++b)
      u.compatible[a * kinds.size() + b] = kinds[b].subset_of(kinds[a]) ? 1 : 0;
  // A forbidden pair costs more than any compatible matching can, so the optimum uses one only when no
  // compatible perfect matching exists.
  u.forbidden = static_cast<std::int64_t>(k + 1) * (1 << 22);
}

// The matrix in 16 bits when every entry fits (-1, forbidden, stays -1), else nothing.
std::optional<std::vector<std::int16_t>> narrow_costs(const std::int32_t* matrix, std::size_t size) {
  std::int32_t largest = 0;
  for (std::size_t i = 0; i < size; ++i) largest = std::max(largest, matrix[i]);
  if (largest > std::numeric_limits<std::int16_t>::max()) return std::nullopt;
  return std::vector<std::int16_t>(matrix, matrix + size);
}

// The exact optimum of the unmatched modules by the Hungarian method (and its prices when asked).
AssignmentResult assign_exactly(const graph::Configuration& start, const graph::Configuration& goal, const Unmatched& u,
                                AssignmentResult result, const detail::StopFn& stop, detail::Prices* prices) {
  const std::size_t n = start.module_count();
  const std::size_t k = u.rows.size();
  const auto& gmods = goal.design().modules();
  const auto ok = [&](std::size_t r, std::size_t c) { return u.ok(r, c); };
  const std::int64_t forbidden = u.forbidden;
  const std::vector<std::size_t>& rows = u.rows;
  const std::vector<std::size_t>& cols = u.cols;
  const std::vector<Cell>& start_cells = u.start_cells;
  const std::vector<Cell>& goal_cells = u.goal_cells;
  const auto take = [&](std::size_t r, std::size_t c) { u.take(result, r, c); };
  // The costs once in a dense matrix (k ≤ exact_limit, 64 MB at 4000): the algorithm reads each O(k) times per
  // row, and a lookup is several times cheaper than the distance and compatibility test (measured 2.2 s -> see
  // planning/README.md at 4000 modules). -1 marks a forbidden pair.
  // Not zero-filled: every entry is written below, row by row between deadline polls (filling 64 MB first
  // took longer than a 10 ms limit).
  const std::unique_ptr<std::int32_t[]> matrix(new std::int32_t[k * k]);
  bool any_forbidden = false;
  for (std::size_t r = 0; r < k; ++r) {
    if (r % 256 == 0 && stop && stop()) {
      result.stopped = true;
      return result;
    }
    for (std::size_t c = 0; c < k; ++c) {
      const bool compatible = ok(r, c);
      any_forbidden = any_forbidden || !compatible;
      matrix[r * k + c] = compatible ? move_distance(start_cells[rows[r]], goal_cells[cols[c]]) : -1;
    }
  }
  // In 32-bit arithmetic when the forbidden cost and the potentials fit (no pair forbidden: the unlabelled case),
  // else in 64 bits; the same matching and prices either way (hungarian.hpp).
  const std::int64_t barred = any_forbidden ? forbidden : 0;
  detail::Potentials potentials;
  const auto stopped = [&] { return stop && stop(); };
  bool overflow = false;
  // In 16-bit entries when they fit (every distance of a box under 32767 cells across): each step of the
  // searches reads a row of the matrix, and at 4000 modules the 32-bit matrix (11 MB) did not stay in the cache.
  std::optional<std::vector<std::size_t>> solved;
  if (const auto narrow = narrow_costs(matrix.get(), k * k)) {
    solved = detail::dense_hungarian_until<std::int32_t>(k, k, narrow->data(), barred, stopped,
                                                         prices ? &potentials : nullptr, &overflow);
  } else {
    solved = detail::dense_hungarian_until<std::int32_t>(k, k, matrix.get(), barred, stopped,
                                                         prices ? &potentials : nullptr, &overflow);
  }
  if (overflow) {
    solved = detail::dense_hungarian_until<std::int64_t>(k, k, matrix.get(), barred, stopped,
                                                         prices ? &potentials : nullptr, &overflow);
  }
  if (overflow) {  // (not met: entries below 2^28 and potentials bounded by k of them)
    const auto lookup = [&](std::size_t r, std::size_t c) -> std::int64_t {
      const std::int32_t v = matrix[r * k + c];
      return v < 0 ? forbidden : v;
    };
    solved = detail::hungarian_until(k, lookup, stopped, prices ? &potentials : nullptr);
  }
  if (!solved) {
    result.stopped = true;
    return result;
  }
  const std::vector<std::size_t>& match = *solved;
  for (std::size_t r = 0; r < k; ++r) {
    if (!ok(r, match[r])) {
      result.shortage = describe_shortage(start, goal, gmods[cols[match[r]]].functions);
      return result;
    }
  }
  for (std::size_t r = 0; r < k; ++r) take(r, match[r]);
  result.lower_bound = result.cost;
  result.exact = true;
  if (prices) {
    prices->module.assign(n, 0);
    prices->cell.assign(n, 0);
    for (std::size_t r = 0; r < k; ++r) prices->module[rows[r]] = potentials.row[r];
    for (std::size_t c = 0; c < k; ++c) prices->cell[cols[c]] = potentials.column[c];
  }
  return result;
}

// Approximation for large differences: each unmatched start module (most constrained first: more functions,
// then id order) takes its nearest free compatible goal cell. The bound is then the larger of the two
// relaxations "every start module to its nearest compatible goal cell" and "every goal cell from its nearest
// compatible start module", each a true lower bound of the optimum.
AssignmentResult assign_greedily(const graph::Configuration& start, const graph::Configuration& goal,
                                 const Unmatched& u, AssignmentResult result) {
  const std::size_t k = u.rows.size();
  const auto& smods = start.design().modules();
  const auto& kinds = u.kinds;
  const auto& row_kind = u.row_kind;
  const std::vector<std::size_t>& rows = u.rows;
  const auto ok = [&](std::size_t r, std::size_t c) { return u.ok(r, c); };
  const auto cost = [&](std::size_t r, std::size_t c) { return u.cost(r, c); };
  const auto take = [&](std::size_t r, std::size_t c) { u.take(result, r, c); };
  std::vector<std::size_t> order(k);
  for (std::size_t r = 0; r < k; ++r) order[r] = r;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return kinds[row_kind[a]].size() > kinds[row_kind[b]].size(); });
  std::vector<char> taken(k, 0);
  std::vector<std::int64_t> col_min(k, std::numeric_limits<std::int64_t>::max());
  std::int64_t row_min_sum = 0;
  for (const std::size_t r : order) {
    std::int64_t best = std::numeric_limits<std::int64_t>::max();
    std::int64_t row_min = best;
    std::size_t best_c = k;
    for (std::size_t c = 0; c < k; ++c) {
      if (!ok(r, c)) continue;
      const std::int64_t d = cost(r, c);
      row_min = std::min(row_min, d);
      col_min[c] = std::min(col_min[c], d);
      if (!taken[c] && d < best) {
        best = d;
        best_c = c;
      }
    }
    if (best_c == k) {
      result.shortage = describe_shortage(start, goal, smods[rows[r]].functions);
      return result;
    }
    taken[best_c] = 1;
    take(r, best_c);
    row_min_sum += row_min;
  }
  std::int64_t col_min_sum = 0;
  for (const std::int64_t d : col_min) col_min_sum += d;
  result.lower_bound = static_cast<std::size_t>(std::max(row_min_sum, col_min_sum));
  result.exact = false;
  return result;
}

}  // namespace

namespace detail {

AssignmentResult min_cost_assignment_until(const graph::Configuration& start, const graph::Configuration& goal,
                                           std::size_t exact_limit, const StopFn& stop, Prices* prices) {
  MRS_ASSERT(start.module_count() == goal.module_count(), "assignment needs equal module counts");
  const std::size_t n = start.module_count();
  AssignmentResult result;
  result.assigned_cell.resize(n);
  result.goal_of.assign(n, 0);
  if (const std::string s = describe_shortage(start, goal, std::nullopt); !s.empty()) {
    result.shortage = s;
    return result;
  }
  const std::vector<Cell> start_cells = start.cells();
  const std::vector<Cell> goal_cells = goal.cells();
  const auto& smods = start.design().modules();
  const auto& gmods = goal.design().modules();
  std::unordered_map<Cell, std::size_t, graph::CellHash> goal_at;
  for (std::size_t j = 0; j < n; ++j) goal_at.emplace(goal_cells[j], j);
  // A module on a goal cell whose goal module has exactly its functions stays matched there: with a metric cost
  // some optimal compatible matching does so (exchange: if s -> g' and s' -> g, then s' can serve g' because
  // functions(g') ⊆ functions(s) = functions(g) ⊆ functions(s'), and d(s', g') <= d(s', g) + d(s, g')).
  Unmatched u{start_cells, goal_cells, {}, {}, {}, {}, {}, {}, 0};
  std::vector<char> goal_taken(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto it = goal_at.find(start_cells[i]);
    if (it != goal_at.end() && gmods[it->second].functions == smods[i].functions) {
      result.assigned_cell[i] = start_cells[i];
      result.goal_of[i] = it->second;
      goal_taken[it->second] = 1;
    } else {
      u.rows.push_back(i);
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (!goal_taken[j]) u.cols.push_back(j);
  }
  MRS_ASSERT(u.rows.size() == u.cols.size(), "equal counts leave equally many unmatched modules");
  classify(u, smods, gmods);
  if (u.rows.size() <= exact_limit) return assign_exactly(start, goal, u, std::move(result), stop, prices);
  return assign_greedily(start, goal, u, std::move(result));
}

}  // namespace detail

namespace {

std::int64_t pack(Cell t) {
  constexpr std::int64_t kOff = 1 << 20;
  return ((static_cast<std::int64_t>(t.x) + kOff) << 42) | ((static_cast<std::int64_t>(t.y) + kOff) << 21) |
         (static_cast<std::int64_t>(t.z) + kOff);
}
Cell unpack(std::int64_t p) {
  constexpr std::int64_t kOff = 1 << 20;
  constexpr std::int64_t kMask = (std::int64_t{1} << 21) - 1;
  return Cell{static_cast<int>(((p >> 42) & kMask) - kOff), static_cast<int>(((p >> 21) & kMask) - kOff),
              static_cast<int>((p & kMask) - kOff)};
}

// At most `limit` cells, evenly strided (deterministic), for the translation votes of large shapes.
std::vector<Cell> thin(const std::vector<Cell>& cells, std::size_t limit) {
  if (cells.size() <= limit) return cells;
  std::vector<Cell> out;
  for (std::size_t i = 0; i < limit; ++i) out.push_back(cells[i * cells.size() / limit]);
  return out;
}

// The translations that put the most goal cells on start cells, best first (ties: the smallest translation, then
// lexicographic), with their overlap counts. Every translation putting some goal cell on some start cell gets a
// vote; packed into one integer so that a sort counts the votes (O(n² log n), no hashing of n² entries).
// Stopped by `stop` (polled per start cell): nothing.
std::vector<std::pair<Cell, std::size_t>> best_translations(const std::vector<Cell>& s, const std::vector<Cell>& g,
                                                            std::size_t keep, const detail::StopFn& stop = {}) {
  const auto better = [](const std::pair<Cell, std::size_t>& a, const std::pair<Cell, std::size_t>& b) {
    if (a.second != b.second) return a.second > b.second;
    const Cell t = a.first;
    const Cell o = b.first;
    const int lt = std::abs(t.x) + std::abs(t.y) + std::abs(t.z);
    const int lo = std::abs(o.x) + std::abs(o.y) + std::abs(o.z);
    if (lt != lo) return lt < lo;
    return std::tie(t.x, t.y, t.z) < std::tie(o.x, o.y, o.z);
  };
  // The translations span the box [min s - max g, max s - min g]: when that box is modest, the votes are counted
  // in a dense array, O(|s|·|g| + volume) (a sort of the |s|·|g| votes took 4 s at 4000 modules).
  {
    Cell slo = s.front(), shi = s.front(), glo = g.front(), ghi = g.front();
    for (const Cell c : s) {
      slo = {std::min(slo.x, c.x), std::min(slo.y, c.y), std::min(slo.z, c.z)};
      shi = {std::max(shi.x, c.x), std::max(shi.y, c.y), std::max(shi.z, c.z)};
    }
    for (const Cell c : g) {
      glo = {std::min(glo.x, c.x), std::min(glo.y, c.y), std::min(glo.z, c.z)};
      ghi = {std::max(ghi.x, c.x), std::max(ghi.y, c.y), std::max(ghi.z, c.z)};
    }
    const Cell lo = slo - ghi;
    const Cell hi = shi - glo;
    const std::int64_t sx = std::int64_t{hi.x} - lo.x + 1, sy = std::int64_t{hi.y} - lo.y + 1,
                       sz = std::int64_t{hi.z} - lo.z + 1;
    if (sx * sy * sz <= (std::int64_t{1} << 24)) {
      std::vector<std::uint32_t> count(static_cast<std::size_t>(sx * sy * sz), 0);
      for (const Cell a : s) {
        if (stop && stop()) return {};
        for (const Cell b : g) {
          const Cell t = a - b;
          ++count[static_cast<std::size_t>(((t.z - lo.z) * sy + (t.y - lo.y)) * sx + (t.x - lo.x))];
        }
      }
      std::vector<std::pair<Cell, std::size_t>> all;
      for (std::size_t i = 0; i < count.size(); ++i) {
        if (count[i] == 0) continue;
        const auto ii = static_cast<std::int64_t>(i);
        all.emplace_back(Cell{static_cast<int>(lo.x + ii % sx), static_cast<int>(lo.y + ii / sx % sy),
                              static_cast<int>(lo.z + ii / (sx * sy))},
                         count[i]);
      }
      keep = std::min(keep, all.size());
      std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(keep), all.end(), better);
      all.resize(keep);
      return all;
    }
  }
  std::vector<std::int64_t> votes;
  votes.reserve(s.size() * g.size());
  for (const Cell a : s) {
    if (stop && stop()) return {};
    for (const Cell b : g) votes.push_back(pack(a - b));
  }
  std::sort(votes.begin(), votes.end());
  std::vector<std::pair<Cell, std::size_t>> all;
  for (std::size_t i = 0; i < votes.size();) {
    std::size_t j = i;
    while (j < votes.size() && votes[j] == votes[i]) ++j;
    all.emplace_back(unpack(votes[i]), j - i);
    i = j;
  }
  keep = std::min(keep, all.size());
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(keep), all.end(), better);
  all.resize(keep);
  return all;
}

}  // namespace

graph::Configuration apply_placement(const graph::Configuration& goal, const graph::Pose& placement) {
  std::vector<graph::Module> modules(goal.design().modules().begin(), goal.design().modules().end());
  for (graph::Module& m : modules) m.cell = placement.apply(*m.cell);
  if (goal.design().links_are_face_adjacency()) {
    return graph::Configuration::from_design(graph::Design::with_face_links(goal.design().name(), std::move(modules)));
  }
  std::vector<graph::Link> links(goal.design().links().begin(), goal.design().links().end());
  return graph::Configuration::from_design(
      graph::Design::with_links(goal.design().name(), std::move(modules), std::move(links)));
}

graph::Pose choose_placement(const graph::Configuration& start, const graph::Configuration& goal, Placement placement) {
  return *detail::choose_placement_until(start, goal, placement, {});
}

namespace detail {

std::optional<graph::Pose> choose_placement_until(const graph::Configuration& start, const graph::Configuration& goal,
                                                  Placement placement, const StopFn& stop) {
  if (placement == Placement::as_given || start.module_count() == 0 || goal.module_count() == 0) {
    return graph::Pose{};
  }
  const std::vector<Cell> s = start.cells();
  const std::vector<Cell> g = goal.cells();
  if (placement == Placement::overlap) {
    const auto best = best_translations(s, g, 1, stop);
    if (best.empty()) return std::nullopt;
    return graph::Pose{graph::Rotation{}, best.front().first};
  }
  // Best: per rotation, the few translations with the most overlap (votes on at most kVoteCells cells of each
  // shape) and the one that matches the centroids, each scored by the exact compatible lower bound.
  constexpr std::size_t kVoteCells = 400;
  constexpr std::size_t kPerRotation = 3;
  const std::vector<Cell> s_votes = thin(s, kVoteCells);
  double cx = 0, cy = 0, cz = 0;
  for (const Cell c : s) {
    cx += c.x;
    cy += c.y;
    cz += c.z;
  }
  const double n = static_cast<double>(s.size());
  graph::Pose best;
  std::size_t best_bound = std::numeric_limits<std::size_t>::max();
  std::size_t best_overlap = 0;
  const std::unordered_set<Cell, graph::CellHash> start_set(s.begin(), s.end());
  for (const graph::Rotation& r : graph::lattice_rotations()) {
    if (stop && stop()) return std::nullopt;
    std::vector<Cell> rotated;
    rotated.reserve(g.size());
    double gx = 0, gy = 0, gz = 0;
    for (const Cell c : g) {
      const Cell q = r.apply(c);
      rotated.push_back(q);
      gx += q.x;
      gy += q.y;
      gz += q.z;
    }
    std::vector<Cell> candidates;
    for (const auto& [t, votes] : best_translations(s_votes, thin(rotated, kVoteCells), kPerRotation, stop)) {
      candidates.push_back(t);
    }
    const Cell centroid{static_cast<int>(std::lround((cx - gx) / n)), static_cast<int>(std::lround((cy - gy) / n)),
                        static_cast<int>(std::lround((cz - gz) / n))};
    if (std::find(candidates.begin(), candidates.end(), centroid) == candidates.end()) candidates.push_back(centroid);
    for (const Cell t : candidates) {
      const graph::Pose p{r, t};
      const graph::Configuration placed = apply_placement(goal, p);
      const AssignmentResult a = min_cost_assignment_until(start, placed, kExactAssignmentLimit, stop);
      if (a.stopped) return std::nullopt;
      if (a.shortage) continue;
      std::size_t overlap = 0;
      for (const Cell c : rotated) overlap += start_set.contains(c + t) ? 1 : 0;
      if (a.lower_bound < best_bound || (a.lower_bound == best_bound && overlap > best_overlap)) {
        best = p;
        best_bound = a.lower_bound;
        best_overlap = overlap;
      }
    }
  }
  return best;
}

std::vector<graph::Pose> overlap_placements(const graph::Configuration& start, const graph::Configuration& goal,
                                            std::size_t count, const StopFn& stop) {
  std::vector<graph::Pose> out;
  for (const auto& [t, votes] : best_translations(start.cells(), goal.cells(), count, stop)) {
    out.push_back(graph::Pose{graph::Rotation{}, t});
  }
  return out;
}

}  // namespace detail

graph::Configuration place_goal(const graph::Configuration& start, const graph::Configuration& goal,
                                Placement placement) {
  if (placement == Placement::as_given) return goal;
  return apply_placement(goal, choose_placement(start, goal, placement));
}

}  // namespace mrs::planning
