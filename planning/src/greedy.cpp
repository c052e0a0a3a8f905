// SPDX-License-Identifier: BSD-3-Clause
// The greedy planner's driver (greedy_state.hpp explains the method): the constructor and the rounds' loop.
#include "greedy_state.hpp"
#include "hungarian.hpp"

namespace mrs::planning::detail {

Greedy::Greedy(const std::vector<Cell>& start, const std::vector<Cell>& goal, const Colours& colours,
               std::uint64_t seed, const GreedyOptions& options)
    : pos_(start),
      outskirts_first_(options.outskirts_first),
      pairs_(options.pairs),
      farthest_first_(options.farthest_first),
      functional_first_(options.functional_first) {
  Cell low = start.front();
  Cell high = low;
  for (const auto* cells : {&start, &goal}) {
    for (const Cell c : *cells) {
      low = {std::min(low.x, c.x), std::min(low.y, c.y), std::min(low.z, c.z)};
      high = {std::max(high.x, c.x), std::max(high.y, c.y), std::max(high.z, c.z)};
    }
  }
  // Modules at rest sit on start or goal cells; a travelling one stays within two cells of the others.
  const Cell margin{3, 3, 3};
  grid_ = Grid(low - margin, high + margin);
  goal_ = Grid(low - margin, high + margin);
  box_low_ = low - margin;
  box_high_ = high + margin;
  if (pairs_) free_ = ScratchGrid(box_low_, box_high_);
  for (std::size_t i = 0; i < pos_.size(); ++i) {
    grid_.set(pos_[i], static_cast<std::int32_t>(i));
    state_ ^= position_hash(i, pos_[i]);
  }
  colour_.assign(start.size(), 0);
  if (!colours.start.empty()) colour_ = colours.start;
  for (std::size_t j = 0; j < goal.size(); ++j) goal_.set(goal[j], colours.goal.empty() ? 0 : colours.goal[j]);
  goal_cells_ = goal;
  for (const std::int32_t c : colour_) {
    if (colour_count_.size() <= static_cast<std::size_t>(c)) colour_count_.resize(static_cast<std::size_t>(c) + 1, 0);
    ++colour_count_[static_cast<std::size_t>(c)];
  }
  for (const std::size_t k : colour_count_) majority_ = std::max(majority_, k);
  if (colour_count_.size() > 1 && functional_first_) {  // labelled: excavate()'s candidates
    for (std::size_t m = 0; m < pos_.size(); ++m) {
      if (colour_count_[static_cast<std::size_t>(colour_[m])] < majority_) rare_.push_back(m);
    }
    dig_tries_.assign(rare_.size(), 0);
    dig_after_.assign(rare_.size(), 0);
  }
  // One flood per colour (a module's trip is to the empty goal cells of its own colour), made on demand.
  std::size_t colours_used = colour_count_.size();
  for (const Cell c : goal) colours_used = std::max(colours_used, static_cast<std::size_t>(goal_.at(c)) + 1);
  index_box();
  // With indexed_, the searches' grids share padded_'s box and so its indices.
  const Cell pad = indexed_ ? Cell{kPad, kPad, kPad} : Cell{0, 0, 0};
  route_ = ScratchGrid(box_low_ - pad, box_high_ + pad);
  cost_ = ScratchGrid(box_low_ - pad, box_high_ + pad);
  dists_.assign(colours_used, ScratchGrid(box_low_ - pad, box_high_ + pad));
  empty_goals_.assign(colours_used, {});
  empty_slot_ = Grid(low - margin, high + margin);
  for (const Cell c : goal) {
    if (!grid_.occupied(c)) add_empty_goal(c);
  }
  flood_states_.assign(colours_used, std::nullopt);
  spare_dists_ = dists_;
  spare_states_ = flood_states_;
  for (const Cell c : goal) {
    centre_[0] += c.x;
    centre_[1] += c.y;
    centre_[2] += c.z;
  }
  for (double& v : centre_) v /= static_cast<double>(goal.size());
  if (options.prices && !options.prices->empty() && options.prices->module.size() == pos_.size() &&
      options.prices->cell.size() == goal.size()) {
    // Prices: an empty goal cell e is seeded in the flood at -v[e] >= 0, so the flood holds, per cell, the
    // cheapest surface distance to an empty goal cell plus that cell's price; a mover m then ranks by its
    // reduced cost, flood - u[m] (greedy nearest-first alone realised a matching 1.3x the optimum's cost on
    // the 4000-module pair: it fills the near holes with whatever module is nearest).
    priced_ = true;
    offset_ = Grid(low - margin, high + margin);
    for (std::size_t j = 0; j < goal.size(); ++j) {
      offset_.set(goal[j], static_cast<std::int32_t>(std::clamp<std::int64_t>(-options.prices->cell[j], 0, 1 << 20)));
    }
    module_price_.resize(pos_.size());
    for (std::size_t m = 0; m < pos_.size(); ++m) {
      module_price_[m] = static_cast<int>(std::clamp<std::int64_t>(options.prices->module[m], 0, 1 << 20));
    }
  }
  if (priced_ && colour_count_.size() == 1) {
    flood_candidates_ = std::max(kFloodCandidates, pos_.size() / kFloodCandidatesPer);
    long_pairs_ = !pairs_ && pos_.size() > kLongPairsFrom;
    if (long_pairs_) {
      free_ = ScratchGrid(box_low_, box_high_);
      // The start's column potentials scaled to the trips' cost: kTripScale * move_distance is at most that cost,
      // so they are feasible for it (solve_trip_prices()'s warm start).
      trip_dual_ = Grid(low - margin, high + margin);
      for (const Cell c : goal) trip_dual_.set(c, kTripScale * offset_.at(c));
    }
  }
  on_goal_.assign(pos_.size(), 0);
  off_goal_count_ = pos_.size();
  for (std::size_t m = 0; m < pos_.size(); ++m) set_on_goal(m);
  std::mt19937_64 rng(seed);
  tie_.resize(pos_.size());
  for (auto& t : tie_) t = rng();
}

bool Greedy::long_trip(const Found& f) const { return f.path.size() >= kLongTrip && !on_goal(f.module); }

void Greedy::index_box() {
  const Cell pad{kPad, kPad, kPad};
  Grid padded(box_low_ - pad, box_high_ + pad);
  indexed_ = padded.dense();
  if (!indexed_) return;
  const auto in_box = [this](Cell c) {
    return c.x >= box_low_.x && c.y >= box_low_.y && c.z >= box_low_.z && c.x <= box_high_.x && c.y <= box_high_.y &&
           c.z <= box_high_.z;
  };
  for (int z = box_low_.z - kPad; z <= box_high_.z + kPad; ++z)
    for (int y = box_low_.y - kPad; y <= box_high_.y + kPad; ++y)
      for (int x = box_low_.x - kPad; x <= box_high_.x + kPad; ++x) {
        if (!in_box({x, y, z})) padded.set({x, y, z}, kOutside);
      }
  for (std::size_t m = 0; m < pos_.size(); ++m) padded.set(pos_[m], static_cast<std::int32_t>(m));
  padded_ = std::move(padded);
  pos_index_.resize(pos_.size());
  for (std::size_t m = 0; m < pos_.size(); ++m) pos_index_[m] = padded_.index(pos_[m]);
  const moves::Table& t = moves::kTable;
  for (std::size_t k = 0; k < t.cell.size(); ++k) gather_step_[k] = padded_.step_of(t.cell[k]);
  for (std::size_t i = 0; i < kUnit.size(); ++i) {
    face_step_[i] = padded_.step_of(kUnit[i]);
    for (std::size_t j = 0; j < 4; ++j) edge_step_[i][j] = padded_.step_of(t.perpendicular[i][j].step);
  }
  std::size_t b = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) block_step_[b++] = padded_.step_of({dx, dy, dz});
  masks_.assign(static_cast<std::size_t>(padded_.volume()), 0);
  for (const std::int64_t x : pos_index_) mark_in_masks(x, true);
}

void Greedy::reprice() {
  // Per colour: the modules off the goal against the goal cells of that colour not held by a module of it (as
  // many: each module of the colour is on one of its cells or off the goal).
  std::vector<std::vector<std::size_t>> rows(colour_count_.size());
  for (std::size_t m = 0; m < pos_.size(); ++m) {
    if (!on_goal(m)) rows[static_cast<std::size_t>(colour_[m])].push_back(m);
  }
  std::vector<std::vector<Cell>> columns(colour_count_.size());
  for (const Cell c : goal_cells_) {
    const std::int32_t k = goal_.at(c);
    const std::int32_t w = grid_.at(c);
    if (w >= 0 && on_goal(static_cast<std::size_t>(w))) continue;
    if (static_cast<std::size_t>(k) < columns.size()) columns[static_cast<std::size_t>(k)].push_back(c);
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::vector<std::size_t>& r = rows[k];
    const std::vector<Cell>& col = columns[k];
    if (r.empty() || r.size() != col.size()) continue;
    Potentials potentials;
    std::int64_t scale = 1;
    if (long_pairs_) {
      if (!solve_trip_prices(r, col, potentials)) continue;
      scale = kTripScale;
    } else {
      const auto cost = [&](std::size_t i, std::size_t j) { return move_distance(pos_[r[i]], col[j]); };
      if (!rectangular_hungarian_until(
              r.size(), col.size(), cost, [] { return false; }, &potentials))
        continue;
    }
    for (std::size_t i = 0; i < r.size(); ++i) {
      module_price_[r[i]] = static_cast<int>(std::clamp<std::int64_t>(potentials.row[i] / scale, 0, 1 << 20));
    }
    for (std::size_t j = 0; j < col.size(); ++j) {
      offset_.set(col[j],
                  static_cast<std::int32_t>(std::clamp<std::int64_t>(-potentials.column[j] / scale, 0, 1 << 20)));
    }
  }
  for (auto& f : flood_states_) f.reset();  // the floods are seeded at the prices
  for (auto& f : spare_states_) f.reset();
  next_round_.reset();
}

bool Greedy::solve_trip_prices(const std::vector<std::size_t>& r, const std::vector<Cell>& col,
                               Potentials& potentials) {
  const std::size_t m = col.size();
  // Entries of at most (3 + 3) times the box's longest side: 16 bits hold them below 5461 cells across (else the
  // prices stay as they are).
  const Cell side = box_high_ - box_low_;
  if (std::max({side.x, side.y, side.z}) >= 5461) return false;
  std::vector<std::int16_t> matrix(r.size() * m);
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Cell a = pos_[r[i]];
    for (std::size_t j = 0; j < m; ++j) {
      const Cell d = col[j] - a;
      const int dx = std::abs(d.x);
      const int dy = std::abs(d.y);
      const int dz = std::abs(d.z);
      const int l1 = dx + dy + dz;
      const int md = std::max({dx, dy, dz, (l1 + 1) / 2});  // move_distance
      matrix[i * m + j] = static_cast<std::int16_t>(kTripMd * md + kTripL1 * l1);
    }
  }
  // Warm: from the column potentials of the last solve (the start's, scaled, the first time), which still fit the
  // cells left (the modules still off the goal mostly stand where they stood).
  std::vector<std::int64_t> start(m);
  for (std::size_t j = 0; j < m; ++j) start[j] = -std::int64_t{trip_dual_.at(col[j])};
  bool overflow = false;
  if (!dense_hungarian_until<std::int32_t>(
          r.size(), m, matrix.data(), 0, [] { return false; }, &potentials, &overflow, &start))
    return false;
  for (std::size_t j = 0; j < m; ++j) {
    trip_dual_.set(col[j], static_cast<std::int32_t>(std::clamp<std::int64_t>(-potentials.column[j], 0, 1 << 28)));
  }
  return true;
}

SearchOutcome Greedy::run(const StopFn& stop) {
  SearchOutcome out;
  std::vector<CellMove> moves;
  // Rounds fill goal cells, move holes, push them out or evict blockers; a run that cycles between those
  // (seen on shapes that do not overlap, e.g. wheel into snake at 100 modules) stops as stuck.
  // Likewise the cells its searches expand: the 4000-module random polycube pair needs 4.5 M, and a
  // 100-module wheel into a snake as overlapped went on past 3 M per attempt without progress.
  const std::size_t round_limit = 20 * pos_.size() + 1000;
  const std::uint64_t expansion_limit = 5000 * std::uint64_t{pos_.size()} + 2'000'000;
  std::size_t rounds = 0;
  // A dead end's moves end where the fewest modules were off the goal: what the rounds did after that (unlocks,
  // evictions and pushes that never got below it) the endgame does not need. A run that has not got below that
  // count for kStallRounds + n / 16 rounds stops there (a labelled 1000-module run went on to its expansion
  // limit, 1470 rounds and 1470 moves past its best, 16 s of the plan's 22).
  std::size_t fewest_off = off_goal();
  std::size_t fewest_at = 0;  // moves made when fewest_off was first reached
  std::size_t fewest_round = 0;
  std::uint64_t fewest_expansions = 0;
  const std::size_t stall_limit = kStallRounds + pos_.size() / 16;
  // Likewise for the cells its searches expand since then: near a dead end the rounds' searches fail after long
  // expansions (a labelled 1000-module run spent 5.8 M past its fewest, 12 s, in 60 rounds, none below it).
  const std::uint64_t stall_expansions = kStallExpansionsPerModule * std::uint64_t{pos_.size()} + kStallExpansions;
  const auto dead_end = [&] {
    if (fewest_at > 0) moves.resize(fewest_at);  // (a run that never got below the start keeps its moves)
    return std::move(moves);
  };
  const bool repricing = long_pairs_ || (priced_ && colour_count_.size() > 1 && pos_.size() > kRepriceFrom &&
                                         pos_.size() <= kRepriceModules);
  const std::size_t share = long_pairs_ ? kLongRepriceShare : kRepriceShare;
  std::size_t reprices_left = long_pairs_ ? kLongReprices : std::numeric_limits<std::size_t>::max();
  if (long_pairs_) reprice();  // the trips' prices (reprice()) from the start
  std::size_t reprice_at = repricing ? off_goal() * share / 8 : 0;
  while (off_goal() > 0) {
    if (const std::size_t off = off_goal(); off < fewest_off) {
      fewest_off = off;
      fewest_at = moves.size();
      fewest_round = rounds;
      fewest_expansions = expansions_;
    }
    if (rounds - fewest_round > stall_limit || expansions_ - fewest_expansions > stall_expansions) {
      out.note = "greedy: stuck with " + std::to_string(fewest_off) + " modules off the goal after " +
                 std::to_string(rounds) + " rounds, none of the last " + std::to_string(rounds - fewest_round) + " (" +
                 std::to_string(expansions_ - fewest_expansions) + " search expansions) below that";
      out.expanded = searches_;
      out.partial = dead_end();
      return out;
    }
    if (repricing && reprices_left > 0 && off_goal() <= reprice_at && off_goal() >= kRepriceMinimum) {
      reprice();
      --reprices_left;
      reprice_at = off_goal() * share / 8;
    }
    if (++rounds > round_limit || expansions_ > expansion_limit) {
      out.note = "greedy: stuck with " + std::to_string(off_goal()) + " modules off the goal after " +
                 std::to_string(rounds - 1) + " rounds and " + std::to_string(expansions_) +
                 " search expansions without reaching it";
      out.expanded = searches_;
      out.partial = dead_end();
      return out;
    }
    if (stop && stop()) {
      out.note = "greedy: time limit reached with " + std::to_string(off_goal()) + " modules off the goal";
      out.expanded = searches_;
      return out;
    }
    if (auto dug = excavate(rounds)) {  // (labelled runs only: rare_ is empty otherwise)
      moves.insert(moves.end(), dug->begin(), dug->end());
      continue;
    }
    std::optional<Found> found;
    if (next_round_ && next_round_->first == state_) found = std::move(next_round_->second);
    next_round_.reset();
    if (!found) found = find_round(/*from_goal=*/false);
    if (!found && seal_guard_ && colour_count_.size() > 1) {
      seal_guard_ = false;
      found = find_round(/*from_goal=*/false);
      seal_guard_ = true;
    }
    if (!found) found = unlock();
    if (!found) {
      // Push an enclosed hole outwards, then go on with the normal rounds.
      if (auto pushes = push_hole()) {
        moves.insert(moves.end(), pushes->begin(), pushes->end());
        continue;
      }
      // Labelled deadlock (a plain module on the sense cell, the sense module on a plain cell): the blocker
      // steps off the goal onto the surface, which frees its cell for the module of that cell's colour.
      if (evictions_ < kMaxEvictions * pos_.size()) {
        if (auto out_of_way = evict()) {
          ++evictions_;
          apply(*out_of_way);
          moves.insert(moves.end(), out_of_way->path.begin(), out_of_way->path.end());
          continue;
        }
        if (auto freed = rescue()) {
          ++evictions_;
          moves.insert(moves.end(), freed->path.begin(), freed->path.end());
          continue;
        }
      }
      out.note = "greedy: stuck with " + std::to_string(off_goal()) +
                 " modules off the goal (no movable module reaches an empty goal cell)";
      out.expanded = searches_;
      out.partial = dead_end();
      return out;
    }
    if (pairs_ || (long_pairs_ && long_trip(*found))) {
      if (auto pair = pair_round(*found)) {
        moves.insert(moves.end(), pair->begin(), pair->end());
        continue;
      }
    }
    apply(*found);
    moves.insert(moves.end(), found->path.begin(), found->path.end());
  }
  out.moves = std::move(moves);
  out.expanded = searches_;
  return out;
}

SearchOutcome greedy_search(const std::vector<Cell>& start, const std::vector<Cell>& goal, const Colours& colours,
                            std::uint64_t seed, const StopFn& stop, const GreedyOptions& options) {
  if (start.empty()) return SearchOutcome{std::vector<CellMove>{}, 0, "", "", {}};
  Greedy greedy(start, goal, colours, seed, options);
  return greedy.run(stop);
}

}  // namespace mrs::planning::detail
