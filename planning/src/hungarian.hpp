// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Private: the Hungarian algorithm, shared by the goal assignment and the A* heuristic.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

namespace mrs::planning::detail {

// Hungarian algorithm (Kuhn–Munkres with potentials, the O(k²·k) shortest-augmenting-path form) on a k×k cost
// matrix given by a function; returns the column matched to each row, or nothing when stop() (asked before each
// row's augmenting search, O(k²) apart at most) says to give up. With `potentials`, also the optimal dual: row
// potentials u >= 0 and column potentials v <= 0 with u[r] + v[c] <= cost(r, c) everywhere, equality on the
// matched pairs (so cost(r, c) - u[r] - v[c] is how much pairing r with c costs beyond the optimum's prices).
struct Potentials {
  std::vector<std::int64_t> row;
  std::vector<std::int64_t> column;
};

// The end of both Hungarian forms below: each row's column, read off the columns' rows p (1-based, 0 for a free
// column), and with `potentials` the optimal dual u, v (1-based too).
template <class T>
inline std::vector<std::size_t> matching_of(const std::vector<std::size_t>& p, std::size_t k, const std::vector<T>& u,
                                            const std::vector<T>& v, Potentials* potentials) {
  std::vector<std::size_t> row_to_col(k);
  for (std::size_t j = 1; j < p.size(); ++j) {
    if (p[j] != 0) row_to_col[p[j] - 1] = j - 1;
  }
  if (potentials) {
    potentials->row.assign(u.begin() + 1, u.end());
    potentials->column.assign(v.begin() + 1, v.end());
  }
  return row_to_col;
}

// Rectangular: k rows and m >= k columns (every row matched to its own column, m - k columns left over), O(k²·m);
// the goal assignment is the square case.
template <class Cost, class Stop>
inline std::optional<std::vector<std::size_t>> rectangular_hungarian_until(std::size_t k, std::size_t m,
                                                                           const Cost& cost, const Stop& stop,
                                                                           Potentials* potentials = nullptr) {
  constexpr std::int64_t kInf = std::numeric_limits<std::int64_t>::max() / 4;
  // 1-based, row 0 / column 0 are the virtual start of each augmenting search.
  std::vector<std::int64_t> u(k + 1, 0), v(m + 1, 0), minv(m + 1);
  std::vector<std::size_t> p(m + 1, 0), way(m + 1, 0);
  std::vector<char> used(m + 1);
  // Start (as Jonker–Volgenant do) from row-minimum potentials and every row matched greedily to a free column at
  // its minimum: the potentials are feasible and the matched pairs tight, which is all the augmenting searches
  // below assume, and only the unmatched rows need one. On the 4000-module assignment most rows match here.
  std::vector<char> matched(k + 1, 0);
  for (std::size_t i = 1; i <= k; ++i) {
    if (stop()) return std::nullopt;
    std::int64_t low = kInf;
    for (std::size_t j = 1; j <= m; ++j) low = std::min(low, static_cast<std::int64_t>(cost(i - 1, j - 1)));
    u[i] = low;
    for (std::size_t j = 1; j <= m; ++j) {
      if (p[j] == 0 && static_cast<std::int64_t>(cost(i - 1, j - 1)) == low) {
        p[j] = i;
        matched[i] = 1;
        break;
      }
    }
  }
  // Each augmenting search is Dijkstra's over the columns with lazy potentials: `total` is the sum of the search's
  // deltas so far; an unscanned column keeps minv + total (so one pass per step reads and updates it, instead of a
  // second pass subtracting each delta), and a scanned column remembers `total` when it was scanned, its column's
  // and row's potentials settled once at the end. The same comparisons as the eager form, so the same matching
  // and potentials (a third of the 4000-module assignment's time was the second pass). Taking a free column first
  // among the tied nearest ones would end searches sooner (on the 4000-module pair 99 507 steps instead of
  // 278 781) but picks another optimal matching, whose prices changed a fewer-module plan from 457 to 711 moves
  // (polycube 1000 into 300, the same bound): not done.
  std::vector<std::int64_t> since(m + 1, 0);
  std::vector<std::size_t> scanned;
  for (std::size_t i = 1; i <= k; ++i) {
    if (matched[i]) continue;
    if (stop()) return std::nullopt;
    p[0] = i;
    std::size_t j0 = 0;
    std::fill(minv.begin(), minv.end(), kInf);
    std::fill(used.begin(), used.end(), 0);
    scanned.clear();
    std::int64_t total = 0;
    std::size_t steps = 0;
    do {
      if (++steps % 64 == 0 && stop()) return std::nullopt;
      used[j0] = 1;
      since[j0] = total;
      scanned.push_back(j0);
      const std::size_t i0 = p[j0];
      const std::int64_t u0 = u[i0];  // row i0's potential is current: its column was scanned just now
      std::int64_t best = kInf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const std::int64_t cur = cost(i0 - 1, j - 1) - u0 - v[j];
        if (cur < minv[j] - total) {
          minv[j] = cur + total;
          way[j] = j0;
        }
        if (minv[j] < best) {
          best = minv[j];
          j1 = j;
        }
      }
      total = best;  // total += delta, with delta = best - total
      j0 = j1;
    } while (p[j0] != 0);
    for (const std::size_t j : scanned) {
      const std::int64_t d = total - since[j];
      u[p[j]] += d;
      v[j] -= d;
    }
    do {
      const std::size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  return matching_of(p, k, u, v, potentials);
}

// One step of an augmenting search over columns 1..m (dense_hungarian_until below): every unscanned column whose
// path through the row just scanned is shorter takes it (minv, way); returns the least minv over the unscanned
// columns. Branch-free over flat arrays, which the compiler vectorises. `used` is 0 or -1 (a mask).
template <class T, class R>
inline T relax_columns(std::size_t m, const R* __restrict row, T barred, T shift, T step, T* __restrict mv,
                       T* __restrict wy, const T* __restrict vv, const T* __restrict us) {
  constexpr T kInf = std::is_same_v<T, std::int32_t> ? T{1} << 30 : std::numeric_limits<T>::max() / 4;
  T best = kInf;
  for (std::size_t j = 1; j <= m; ++j) {
    const T raw = row[j];
    const T cur = (raw < 0 ? barred : raw) - vv[j] + shift;  // the lazy form: cost - u - v + total
    const T old = mv[j];
    const T better = -static_cast<T>(cur < old) & ~us[j];  // all ones where an unscanned column improves
    const T now = (cur & better) | (old & ~better);
    mv[j] = now;
    wy[j] = (step & better) | (wy[j] & ~better);
    best = std::min(best, (now & ~us[j]) | (kInf & us[j]));
  }
  return best;
}
// The first column j in 1..m with minv[j] == best that is not scanned (used[j] == 0), 0 if none: blocks of
// kMinimumBlock columns are tested branch-free (vectorised), and only the block that holds it column by column
// (a scan that stopped at the first match was as long as the relaxation itself at 4000 modules).
template <class T>
inline std::size_t first_at_minimum(std::size_t m, T best, const T* __restrict mv, const T* __restrict us) {
  constexpr std::size_t kMinimumBlock = 32;
  for (std::size_t from = 1; from <= m; from += kMinimumBlock) {
    const std::size_t to = std::min(m + 1, from + kMinimumBlock);
    T any = 0;
    for (std::size_t j = from; j < to; ++j) any |= -static_cast<T>(mv[j] == best) & ~us[j];
    if (any == 0) continue;
    for (std::size_t j = from; j < to; ++j) {
      if (us[j] == 0 && mv[j] == best) return j;
    }
  }
  return 0;
}

// The 32-bit form, compiled for AVX2 too and chosen at load time on processors that have it (hungarian.cpp).
std::int32_t relax_columns_int32(std::size_t m, const std::int32_t* row, std::int32_t barred, std::int32_t shift,
                                 std::int32_t step, std::int32_t* mv, std::int32_t* wy, const std::int32_t* vv,
                                 const std::int32_t* us);
// The same on a matrix of 16-bit entries (narrow_costs()): half the memory that each step reads.
std::int32_t relax_columns_int32(std::size_t m, const std::int16_t* row, std::int32_t barred, std::int32_t shift,
                                 std::int32_t step, std::int32_t* mv, std::int32_t* wy, const std::int32_t* vv,
                                 const std::int32_t* us);

// The same algorithm on a dense row-major k×m matrix of entries in [0, 2^28), -1 marking a pair that costs
// `forbidden`, computed in T (std::int32_t or std::int64_t): the same comparisons in the same order, so the same
// matching and potentials as rectangular_hungarian_until() on cost(r, c) = matrix[r * m + c] (or forbidden). Its
// inner loop is branch-free over flat arrays, which the compiler vectorises (a lookup through a function and
// 64-bit arithmetic were the 4000-module assignment's time). With T = std::int32_t the potentials must stay well
// inside its range: the search gives up (std::nullopt, `overflow` set) when `forbidden` does not fit or the sum of
// the searches' path lengths, which bounds every potential, passes 2^28; the caller then runs the 64-bit form.
//
// With `start` (m column potentials, 0-based, e.g. an earlier solve's on a similar problem): a warm start. The rows'
// potentials start at u[i] = min over j of cost(i, j) - start[j], which makes every pair feasible whatever `start`
// is, and each row is matched greedily to a free column where that minimum is met; the closer `start` is to this
// problem's optimal dual, the more rows match there and the fewer augmenting searches are left (re-solving what
// is left of an assignment after some of its rows and columns are gone).
template <class T, class R, class Stop>
inline std::optional<std::vector<std::size_t>> dense_hungarian_until(std::size_t k, std::size_t m, const R* matrix,
                                                                     std::int64_t forbidden, const Stop& stop,
                                                                     Potentials* potentials, bool* overflow,
                                                                     const std::vector<std::int64_t>* start = nullptr) {
  constexpr bool narrow = std::is_same_v<T, std::int32_t>;
  constexpr T kInf = narrow ? T{1} << 30 : std::numeric_limits<T>::max() / 4;
  constexpr T kLimit = narrow ? T{1} << 28 : kInf;
  *overflow = forbidden >= kLimit;
  T bound = 0;  // the largest |potential| at the start plus the searches' totals so far: bounds |u| and |v|
  std::vector<T> u(k + 1, 0), v(m + 1, 0), minv(m + 1);
  for (std::size_t j = 1; start && j <= m; ++j) {
    const std::int64_t s = (*start)[j - 1];
    *overflow = *overflow || s <= -kLimit || s >= kLimit;
    v[j] = static_cast<T>(s);
    bound = std::max(bound, static_cast<T>(s < 0 ? -s : s));
  }
  if (*overflow) return std::nullopt;
  const T barred = static_cast<T>(forbidden);
  std::vector<T> way(m + 1, 0), used(m + 1);  // used: 0 or -1 (a mask)
  std::vector<std::size_t> p(m + 1, 0);
  std::vector<char> matched(k + 1, 0);
  for (std::size_t i = 1; i <= k; ++i) {
    if (stop()) return std::nullopt;
    const R* row = matrix + (i - 1) * m;
    T low = kInf;
    for (std::size_t j = 0; j < m; ++j) low = std::min(low, (row[j] < 0 ? barred : T{row[j]}) - v[j + 1]);
    u[i] = low;
    for (std::size_t j = 1; j <= m; ++j) {
      if (p[j] == 0 && (row[j - 1] < 0 ? barred : T{row[j - 1]}) - v[j] == low) {
        p[j] = i;
        matched[i] = 1;
        break;
      }
    }
  }
  std::vector<T> since(m + 1, 0);
  std::vector<std::size_t> scanned;
  for (std::size_t i = 1; i <= k; ++i) bound = std::max(bound, u[i] < 0 ? -u[i] : u[i]);
  for (std::size_t i = 1; i <= k; ++i) {
    if (matched[i]) continue;
    if (stop()) return std::nullopt;
    p[0] = i;
    std::size_t j0 = 0;
    std::fill(minv.begin(), minv.end(), kInf);
    std::fill(used.begin(), used.end(), T{0});
    scanned.clear();
    T total = 0;
    std::size_t steps = 0;
    do {
      if (++steps % 64 == 0 && stop()) return std::nullopt;
      used[j0] = T{-1};
      since[j0] = total;
      scanned.push_back(j0);
      const R* row = matrix + (p[j0] - 1) * m - 1;  // row[j], j = 1..m
      const T shift = total - u[p[j0]];             // row p[j0]'s potential is current: its column was scanned just now
      T best;
      if constexpr (narrow) {
        best = relax_columns_int32(m, row, barred, shift, static_cast<T>(j0), minv.data(), way.data(), v.data(),
                                   used.data());
      } else {
        best = relax_columns(m, row, barred, shift, static_cast<T>(j0), minv.data(), way.data(), v.data(), used.data());
      }
      // The first unscanned column at the minimum, as the scalar form's strict comparison.
      const std::size_t j1 = first_at_minimum(m, best, minv.data(), used.data());
      total = best;
      j0 = j1;
      if (j0 == 0 || total >= kLimit - bound) {  // (j0 == 0, every column scanned, cannot happen for m >= k)
        *overflow = true;
        return std::nullopt;
      }
    } while (p[j0] != 0);
    bound += total;
    for (const std::size_t j : scanned) {
      const T d = total - since[j];
      u[p[j]] += d;
      v[j] -= d;
    }
    do {
      const auto j1 = static_cast<std::size_t>(way[j0]);
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  return matching_of(p, k, u, v, potentials);
}

template <class Cost, class Stop>
inline std::optional<std::vector<std::size_t>> hungarian_until(std::size_t k, const Cost& cost, const Stop& stop,
                                                               Potentials* potentials = nullptr) {
  return rectangular_hungarian_until(k, k, cost, stop, potentials);
}

template <class Cost>
inline std::vector<std::size_t> hungarian(std::size_t k, const Cost& cost) {
  return *hungarian_until(k, cost, [] { return false; });
}

}  // namespace mrs::planning::detail
