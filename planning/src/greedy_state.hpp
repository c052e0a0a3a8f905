// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The greedy planner's state (greedy.cpp: the rounds' driver; greedy_rounds.cpp: a round's candidates,
// floods and routes; greedy_unlock.cpp: evictions, rescues and hole pushes; greedy_pairs.cpp: pair travel).
//
// The scalable planner. Invariant: the structure is connected before and after every move. Each round picks a
// module that is not on a goal cell and is not an articulation point, and moves it along the surface of the
// others (breadth-first search over legal single-module moves with the others fixed) into the nearest empty
// goal cell. While it travels the others do not move, so they stay connected, and every move's target touches
// a support, so the whole stays connected too. Each such round fills one more goal cell, so there are at most
// as many rounds as start modules off the goal.
//
// When no such module can reach an empty goal cell (an empty goal cell enclosed by the structure, or every
// off-goal module holding the structure together), a module already on a goal cell that is not an articulation
// point moves into an empty goal cell instead, which moves the hole; it is taken only if a normal round is
// possible right after it, so the number of rounds stays bounded.
//
// Pair travel: one module alone crosses a flat face by slides only (a convex transition needs a pivot beside
// it), two moves per diagonal step. Two off-goal modules side by side can roll over each other instead, each
// convex transition using the partner as pivot, one move per diagonal step. After a round has picked its module,
// an off-goal neighbour is tried as partner: an A* over the pair's joint moves (the others fixed) to two empty
// goal cells, kept only when it needs fewer moves than the two modules' single trips.
//
// Labelled modules: every module has a colour (the function set of the goal module it is assigned to) and so does
// every goal cell (its goal module's function set). A module is on the goal only on a goal cell of its own colour
// and travels only to empty goal cells of its colour; since every module of a colour subsumes that colour's
// functions, any module of the colour may take any cell of the colour, and the final re-assignment stays
// function-compatible.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <queue>
#include <random>
#include <unordered_map>
#include "hungarian.hpp"
#include "lattice.hpp"
#include "search.hpp"

namespace mrs::planning::detail {

inline constexpr int kUnreached = std::numeric_limits<int>::max();

// 64-bit keys (never ~0) to 32-bit values: open addressing, linear probing, cleared in the time of its entries
// (pair_route()'s nodes: the search's std::unordered_map, its allocations and lookups, were a third of its time).
class FlatIndex {
 public:
  void clear() {
    for (const std::size_t s : used_) keys_[s] = kEmpty;
    used_.clear();
  }
  // The value of `key`, or -1.
  [[nodiscard]] std::int32_t find(std::uint64_t key) const {
    if (keys_.empty()) return -1;
    for (std::size_t s = slot(key);; s = (s + 1) & mask_) {
      if (keys_[s] == key) return values_[s];
      if (keys_[s] == kEmpty) return -1;
    }
  }
  void set(std::uint64_t key, std::int32_t value) {
    if ((used_.size() + 1) * 2 > keys_.size()) grow();
    std::size_t s = slot(key);
    while (keys_[s] != kEmpty && keys_[s] != key) s = (s + 1) & mask_;
    if (keys_[s] == kEmpty) {
      keys_[s] = key;
      used_.push_back(s);
    }
    values_[s] = value;
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  [[nodiscard]] std::size_t slot(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> shift_);
  }
  void grow() {
    std::vector<std::pair<std::uint64_t, std::int32_t>> entries;
    for (const std::size_t s : used_) entries.emplace_back(keys_[s], values_[s]);
    const std::size_t size = std::max<std::size_t>(std::size_t{1} << 12, keys_.size() * 2);
    keys_.assign(size, kEmpty);
    values_.assign(size, -1);
    used_.clear();
    mask_ = size - 1;
    shift_ = 64;
    for (std::size_t k = size; k > 1; k >>= 1) --shift_;
    for (const auto& [key, value] : entries) set(key, value);
  }
  std::vector<std::uint64_t> keys_;
  std::vector<std::int32_t> values_;
  std::vector<std::size_t> used_;
  std::size_t mask_ = 0;
  int shift_ = 64;
};

struct Found {
  std::size_t module = 0;
  std::vector<CellMove> path;
};

class Greedy {
 public:
  Greedy(const std::vector<Cell>& start, const std::vector<Cell>& goal, const Colours& colours, std::uint64_t seed,
         const GreedyOptions& options);

  [[nodiscard]] std::size_t off_goal() const { return off_goal_count_; }

  SearchOutcome run(const StopFn& stop);

 private:
  void apply(const Found& f) { place(f.module, f.path.back().to); }
  void undo(const Found& f, Cell from) { place(f.module, from); }
  // Every change of the grid goes through here, keeping state_ (a hash of who is where) current.
  void place(std::size_t m, Cell to) {
    state_ ^= position_hash(m, pos_[m]);
    grid_.set(pos_[m], -1);
    if (indexed_) padded_.set(pos_[m], -1);
    if (goal_.occupied(pos_[m])) add_empty_goal(pos_[m]);
    grid_.set(to, static_cast<std::int32_t>(m));
    if (indexed_) {
      padded_.set(to, static_cast<std::int32_t>(m));
      mark_in_masks(pos_index_[m], false);
      pos_index_[m] = padded_.index(to);
      mark_in_masks(pos_index_[m], true);
    }
    if (goal_.occupied(to)) remove_empty_goal(to);
    pos_[m] = to;
    state_ ^= position_hash(m, to);
    set_on_goal(m);
  }
  // Keeps on_goal_ and off_goal_count_ current for module m (place() and the constructor).
  void set_on_goal(std::size_t m) {
    const char now = goal_.at(pos_[m]) == colour_[m] ? 1 : 0;
    off_goal_count_ += static_cast<std::size_t>(on_goal_[m] - now);
    on_goal_[m] = now;
  }
  // The empty goal cells of each colour (the floods' seeds; their order does not matter: a flood's distances are
  // the same whatever order its seeds come in), kept by place(); empty_slot_ is each one's index in its list.
  void add_empty_goal(Cell c) {
    auto& cells = empty_goals_[static_cast<std::size_t>(goal_.at(c))];
    empty_slot_.set(c, static_cast<std::int32_t>(cells.size()));
    cells.push_back(c);
  }
  void remove_empty_goal(Cell c) {
    auto& cells = empty_goals_[static_cast<std::size_t>(goal_.at(c))];
    const auto slot = static_cast<std::size_t>(empty_slot_.at(c));
    cells[slot] = cells.back();
    empty_slot_.set(cells[slot], static_cast<std::int32_t>(slot));
    cells.pop_back();
    empty_slot_.set(c, -1);
  }
  std::uint64_t position_hash(std::size_t m, Cell c) const {
    std::uint64_t h = (static_cast<std::uint64_t>(m) + 1) * 0x9E3779B97F4A7C15ULL ^ graph::CellHash{}(c);
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ULL;
    return h ^ (h >> 29);
  }

  // Module m stands on a goal cell of its own colour.
  bool on_goal(std::size_t m) const { return on_goal_[m] != 0; }
  // c is an empty goal cell that a module of `colour` may take.
  bool empty_goal_for(Cell c, std::int32_t colour) const { return goal_.at(c) == colour && !grid_.occupied(c); }

  // Labelled runs: a module of the majority colour (the plain modules) does not take the last empty face neighbour
  // of an empty goal cell of a rarer colour, which would seal that cell before its functional module arrives
  // (what dead-ended labelled random pairs at 300-1000 modules: 2-10 functional cells enclosed at the end). A
  // round that finds nothing under this rule is tried again without it, so it never stops progress.
  // The pocket of empty cells so enclosed may hold more than the functional cell, and `vacated` (the mover's
  // cell) counts as empty (greedy_seals.cpp).
  bool seals(Cell c, std::int32_t colour, Cell vacated) const;

  // Articulation points of the module graph (face adjacency), computed once per state (a failed round and the
  // unlock that follows it, or a trial move and its undo, ask about the same state).
  const std::vector<char>& articulation();
  // Iterative Hopcroft–Tarjan.
  std::vector<char> compute_articulation() const;

  // Clears `dist` and sets 0 on every empty goal cell: the sources of a multi-source search, returned as its queue.
  std::deque<Cell> seed_empty_goals(ScratchGrid& dist) const;
  // An empty goal cell's price as a flood offset (0 without prices).
  [[nodiscard]] int offset_of(Cell c) const { return priced_ ? offset_.at(c) : 0; }

  // Move distance over the surface from every empty cell to the nearest empty goal cell of `colour`, all modules
  // in place (the moving module's own absence is ignored: this only ranks candidates; the exact search decides); with
  // prices, the least distance plus the goal cell's price (offset_of).
  //
  // Nearest-first rounds rank their candidates by this distance and try the nearest few, and a trip runs down
  // the flood's gradient from its mover: cells beyond the nearest candidates matter to no round. So, unless the
  // farthest trip goes first, the flood stops kFloodSlack levels after the level at which it has passed next to
  // kFloodCandidates modules of that colour off the goal (on large structures, most rounds then flood a small part
  // of the box); cells it did not reach rank as unreached, as the cells it cannot reach do. One flood per colour:
  // with a single flood from every empty goal cell, a functional module ranked by its distance to the nearest
  // plain hole, and its guided search to a cell of its own colour expanded the whole region nearer than that
  // (the labelled 4000-module pair ran into the expansion limit after 2121 rounds).
  //
  // Priced unlabelled runs above kFloodCandidatesPer * kFloodCandidates modules pass n / kFloodCandidatesPer candidates
  // instead (flood_candidates_): with prices a module ranks by its reduced cost, which a module the flood did not
  // reach does not have. On the 4000-module random pairs (polycube seeds 1/2, 3/4, 5/6) 125 candidates gave
  // 10 273 / 10 355 / 10 391 moves against 64's 10 399 / 10 485 / 10 601, 5 % more time (250: 10 262 / 10 292 /
  // 10 304, 29 % more); not truncating at all is worse, 10 628 on seeds 1/2. Labelled and unpriced runs keep
  // kFloodCandidates (nearest first ranks by the distance alone, and there 125 were worse: 11 555 -> 11 943).
  const ScratchGrid& flood(std::int32_t colour);

  // flood() and score() walk the box by cell (CellWalk, any box) or, when the box is dense, by box index over
  // padded_ (IndexWalk: no coordinate arithmetic nor bounds tests in the inner loops, which were most of the
  // greedy's time at 4000 modules); the same function of the state either way (greedy_rounds.cpp).
  struct CellWalk;
  struct IndexWalk;
  // Sets up padded_ and the index steps (the constructor), when the grown box is dense.
  void index_box();
  template <class Walk>
  void flood_by(const Walk& walk, ScratchGrid& dist, std::vector<std::vector<typename Walk::Key>>& levels,
                std::int32_t colour);
  template <class Walk, class Target>
  std::optional<std::vector<CellMove>> guided_route_by(const Walk& walk, const ScratchGrid& dist, std::size_t m,
                                                       const Target& target);
  template <class Walk>
  int score_by(const Walk& walk, const ScratchGrid& dist, std::size_t m) const;

  // Among equally near candidates the one farthest (L1) from the goal's centre goes first, so that the outskirts
  // of the start are pulled in while the modules near the goal still have short trips left; then seeded order.
  std::uint64_t tie_key(std::size_t m) const {
    if (!outskirts_first_) return tie_[m];
    const Cell p = pos_[m];
    const double d = std::abs(p.x - centre_[0]) + std::abs(p.y - centre_[1]) + std::abs(p.z - centre_[2]);
    const auto key = static_cast<std::uint64_t>(d * 16.0);
    return (((std::uint64_t{1} << 30) - key) << 32) | (tie_[m] & 0xffffffffULL);
  }

  int score(std::size_t m);

  // Labelled rounds go in three classes: first the blockers (modules on a goal cell of another colour, whose
  // cell another module needs), then the modules of the rarer colours (the functional modules, placed while
  // the structure is still open, before their cells can be enclosed), then the rest.
  int klass(std::size_t m) const {
    if (!functional_first_) return 0;
    if (goal_.occupied(pos_[m]) && !on_goal(m)) return 0;
    return colour_count_[static_cast<std::size_t>(colour_[m])] < majority_ ? 1 : 2;
  }

  // A module on a goal cell of another colour that is not an articulation point moves to the nearest empty cell
  // off the goal (and then travels on normally), preferring blockers of cells whose colour has an off-goal
  // module waiting.
  std::optional<Found> evict();

  // Labelled runs: a functional module off the goal with no empty face neighbour, buried among modules on their
  // own cells (which no round moves), stays there to the dead end, where the endgame's walks put it right at
  // about 25 moves a hole (planning/README.md, "Buried functional modules"). Dug out early instead: a face
  // neighbour steps out (at most kDigSteps moves, to an empty cell off the goal or an empty goal cell of its
  // colour) and the buried module takes its route to a cell of its colour through the opened face; kept only
  // when that route exists. Each buried module is tried kDigTries times, kDigRetry rounds apart
  // (greedy_unlock.cpp).
  std::optional<std::vector<CellMove>> excavate(std::size_t round);
  bool buried(std::size_t m) const {
    for (const Cell d : kUnit) {
      if (!grid_.occupied(pos_[m] + d)) return false;
    }
    return true;
  }
  static constexpr std::size_t kDigSteps = 3;
  static constexpr std::uint8_t kDigTries = 8;
  static constexpr std::size_t kDigRetry = 128;
  std::vector<std::size_t> rare_;        // the modules of the rarer colours (labelled runs with digging)
  std::vector<std::uint8_t> dig_tries_;  // per module of rare_: excavate()'s tries
  std::vector<std::size_t> dig_after_;   // and the round before which it is not tried again

  // A blocker that is an articulation point cannot step aside. Another movable module steps off the goal to a
  // cell touching some third module, when that makes a blocker movable (kept applied; the caller records it).
  std::optional<Found> rescue();

  // Module m alone over the others to the nearest empty goal cell of its colour. With a current flood (the
  // move distance to the nearest empty goal cell with every module in place) the search is an A* guided by it:
  // the mover's own absence changes that distance only near its start, so the search runs almost straight down
  // the flood's gradient instead of visiting every cell nearer than the goal (the breadth-first search over the
  // whole surface was most of the time at 4000 modules). Without a current flood: breadth-first.
  std::optional<std::vector<CellMove>> route(std::size_t m);

  // A* from module m's cell to the nearest cell with target(c), heuristic the flood distance (cells the flood
  // did not reach rank after every reached one). The heuristic is not exactly admissible for the mover (its
  // own cell is a support in the flood), so the path is near-shortest rather than shortest; it is legal either
  // way, each step generated by for_each_move with the mover absent. A mover that the flood does not reach
  // (typically in a cavity, or cut off from the empty goal cells) can still get out when its own absence opens
  // a way, which shows within a few cells of it: after kUnreachedBudget expansions that never met a flooded
  // cell the search gives up (the round takes another candidate or unlocks a hole).
  template <class Target>
  std::optional<std::vector<CellMove>> guided_route(std::size_t m, const Target& target);

  // The moves from a to c along route_'s search tree.
  std::vector<CellMove> path_to(Cell a, Cell c) const {
    std::vector<CellMove> path;
    for (Cell x = c; x != a;) {
      const std::int32_t code = route_.at(x);
      const Cell from = x - decode_step(code / 2);
      path.push_back({from, x, code % 2 == 0 ? MoveKind::slide : MoveKind::convex});
      x = from;
    }
    std::reverse(path.begin(), path.end());
    return path;
  }
  // The same to the nearest cell with target(c), at most `steps` moves away.
  template <class Target>
  std::optional<std::vector<CellMove>> route(std::size_t m, const Target& target,
                                             std::size_t steps = std::numeric_limits<std::size_t>::max()) {
    ++searches_;
    const Cell a = pos_[m];
    const auto occ = [&](Cell c) { return c != a && grid_.occupied(c); };
    // Search tree in a grid reused across searches: each reached cell stores the move that reached it.
    route_.clear();
    route_.set(a, kRouteRoot);
    std::deque<Cell> queue{a};
    std::size_t depth = 0, left_at_depth = 1;  // the queue holds the cells of `depth`, then those one move further
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      ++expansions_;
      if (c != a && target(c)) return path_to(a, c);
      if (depth < steps) {
        for_each_move(c, occ, [&](Cell to, MoveKind kind) {
          if (!grid_.inside(to) || route_.at(to) >= 0) return;
          route_.set(to, encode_step(to - c) * 2 + (kind == MoveKind::slide ? 0 : 1));
          queue.push_back(to);
        });
      }
      if (--left_at_depth == 0) {
        ++depth;
        left_at_depth = queue.size();
      }
    }
    return std::nullopt;
  }
  // A step of at most one in each coordinate as 0..26, and back.
  static std::int32_t encode_step(Cell d) { return (d.z + 1) * 9 + (d.y + 1) * 3 + (d.x + 1); }
  static Cell decode_step(std::int32_t code) { return {code % 3 - 1, code / 3 % 3 - 1, code / 9 - 1}; }
  static constexpr std::int32_t kRouteRoot = 2 * 27;

  // One round: the best-ranked movable module (off the goal, or on it when `from_goal`) that reaches an empty
  // goal cell.
  std::optional<Found> find_round(bool from_goal);

  // Module m is not an articulation point. Decided from the articulation pass when it is current; else locally:
  // when m's face neighbours are joined by modules inside the 3x3x3 block around m (not through m), the others
  // stay connected without it (every component of the rest holds a neighbour of m); else by a breadth-first
  // search without m; once those searches have expanded more modules than there are in one round (`work`, zero
  // at the round's start), by the full pass, O(n). Exact either way, so the rule moves time only: after a fixed 8
  // searches, the passes were a tenth of the 4000-module pair's time, most rounds' searches stopping after a
  // few modules each.
  bool movable(std::size_t m, std::size_t& work);

  bool neighbours_joined_locally(Cell v) const {
    return detail::neighbours_joined_locally(v, [this](Cell c) { return grid_.occupied(c); });
  }

  // Are the modules other than m connected (the whole is)? Every component of the rest holds a face neighbour of
  // m, so one breadth-first search per neighbour runs, interleaved one expansion at a time: searches that meet
  // join; the answer is yes when all have joined, no when a joined group runs out of cells first. Each search
  // stops at the smaller side: a dangling branch is exhausted after its own size, and neighbours joined by a
  // short cycle meet after a few cells, instead of a pass over all modules per question. With `also` (pair
  // travel): the modules other than m and `also`, from the face neighbours of both (every component of that rest
  // holds one); false when that rest is empty (a full pass per pair tried was 7 % of the 4000-module pair's time).
  bool others_connected_without(std::size_t m, std::size_t also = kNone);
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

  // A module on a goal cell moves into an empty goal cell, if a normal round is possible afterwards.
  std::optional<Found> unlock();

  // The empty cells connected to the box's corner through empty cells (the box has a margin of empty cells
  // around everything): the outside, as opposed to cavities enclosed by the structure.
  Grid outside_cells() const;

  // An empty goal cell that nothing reaches (typically enclosed): the modules on a shortest chain of goal cells
  // from it to a goal cell with an empty neighbour each slide one cell back into the hole, which so travels to
  // the surface. Kept only when every push is legal (mover not an articulation point) and a normal round is
  // possible afterwards.
  std::optional<std::vector<CellMove>> push_hole();

  // Pushes the hole q to `exit` along the parent chain, each module one cell back; kept when every push is legal
  // and (if `need_round`) a normal round is possible afterwards, else undone.
  std::optional<std::vector<CellMove>> push_along(Cell q, Cell exit,
                                                  const std::unordered_map<Cell, Cell, graph::CellHash>& parent,
                                                  bool need_round);

  // --- Pair travel -------------------------------------------------------------------------------------------

  // Free-space move distance (6 slides and 12 diagonal steps, obstacles ignored, i.e. move_distance) to the nearest
  // empty goal cell: an admissible, consistent heuristic for each module of a pair. free_flood() lists the empty
  // goal cells of the state; free_distance(c, from, budget) is the least move_distance from c to those within
  // budget + 1 of `from` (the pair's first module), memoised per cell for one (from, budget). Only those can give
  // a node of the pair's search an estimate below its budget (each node's cells are within its g of the pair's
  // start cells, which touch), and a node at or above the budget is never expanded (the search stops there), so
  // the search is the same as with every empty goal cell. It replaced a breadth-first flood of the whole box per
  // pair round: a quarter of the labelled 1000-module plan's time under perf, the same plans.
  void free_flood();
  int free_distance(Cell c, Cell from, std::size_t budget);
  static constexpr int kFar = 1'000'000;

  // The partner stays in the 26-neighbourhood of the first module: (a, b) packs as a's box index and b - a.
  [[nodiscard]] std::uint64_t pair_key(Cell a, Cell b) const {
    const Cell o = b - a;
    return static_cast<std::uint64_t>(grid_.index(a)) * 27 + static_cast<std::uint64_t>(encode_step(o));
  }

  // A* over the joint moves of modules a and b (all others fixed) until both stand on distinct empty goal cells,
  // with fewer than `budget` moves. The others R are connected without a and b (checked by the caller). A step
  // moves one module X of the pair, its partner Y staying: the move must be legal among R and Y; Y must touch R
  // (so R + Y, the configuration without X, is connected); X's target must touch R or Y (so all is connected).
  std::optional<std::vector<CellMove>> pair_route(std::size_t a, std::size_t b, std::size_t budget);

  // After a round picked `single` (module and path), tries its off-goal neighbours as travel partners: a pair
  // plan is taken when it fills two goal cells in fewer moves than `single` followed by the partner's own trip.
  std::optional<std::vector<CellMove>> pair_round(const Found& single);

  // Priced labelled runs (above kRepriceFrom and up to kRepriceModules modules) re-solve the assignment each time the
  // modules off the goal have fallen to kRepriceShare / 8 of their number at the last solve: per colour, the modules
  // off the goal against the goal cells not held by a module of their colour, under move_distance from where the
  // modules stand now (the Hungarian algorithm of hungarian.hpp); its prices replace u and the floods' offsets. The
  // start's prices go stale as the structure changes under the rounds (planning/README.md, "Priced rounds"). Up to
  // kRepriceFrom modules the portfolio runs eight orders instead, and there it dead-ended the priced runs of the
  // overlapped 100-module wheel into snake (tests/planning/labelled_test.cpp).
  //
  // Priced unlabelled runs above kLongPairsFrom modules (long_pairs_) re-solve too, from the start and then at each
  // kLongRepriceShare / 8 of the modules off the goal, kLongReprices times, under the trips' cost (kTripMd *
  // move_distance + kTripL1 * L1) / kTripScale instead of move_distance alone (solve_trip_prices()): a lone module
  // on a flat face pays two moves per diagonal step, so a trip costs between its move distance and its L1
  // distance, and priced by move distance alone the rounds sent the modules on the long diagonal trips that the
  // optimum's pairing prefers (planning/README.md, "Priced rounds"). On the 4000-module pairs (seeds 1/2, 3/4,
  // 5/6), with kLongPairExpansions 3000: 10 106 / 10 119 / 10 151 -> see planning/README.md.
  void reprice();
  // The Hungarian algorithm on the trips' cost (dense, 16-bit, hungarian.hpp), warm from trip_dual_; keeps its
  // column potentials there (at kTripScale).
  bool solve_trip_prices(const std::vector<std::size_t>& r, const std::vector<Cell>& col, Potentials& potentials);
  static constexpr int kTripMd = 3;
  static constexpr int kTripL1 = 1;
  static constexpr int kTripScale = kTripMd + kTripL1;
  static constexpr std::size_t kLongRepriceShare = 6;
  static constexpr std::size_t kLongReprices = 8;
  static constexpr std::size_t kRepriceShare = 6;
  static constexpr std::size_t kRepriceMinimum = 8;
  static constexpr std::size_t kRepriceModules = 2000;
  static constexpr std::size_t kRepriceFrom = 200;
  static constexpr std::size_t kStallRounds = 64;                   // plus n / 16: run()'s stall limit
  static constexpr std::uint64_t kStallExpansionsPerModule = 1000;  // plus kStallExpansions: its expansions' limit
  static constexpr std::uint64_t kStallExpansions = 500'000;
  static constexpr int kUnreachedEstimate = 1 << 20;
  static constexpr std::size_t kUnreachedBudget = 512;
  static constexpr std::size_t kMaxEvictions = 4;  // per module, over the whole run
  static constexpr std::size_t kReachedTries = 8;
  static constexpr std::size_t kFloodCandidates = 64;
  static constexpr std::size_t kFloodCandidatesPer = 32;
  static constexpr int kFloodSlack = 2;  // per round, before the full articulation pass
  static constexpr std::size_t kUnreachedTries = 2;
  static constexpr std::size_t kUnlockTries = 24;
  static constexpr std::size_t kHoleExits = 16;
  static constexpr std::size_t kHoleSearch = 4096;
  // Long pairs (priced unlabelled runs above kLongPairsFrom modules, where pair travel is otherwise off): pair travel
  // is tried only after a round whose off-goal mover's trip has at least kLongTrip moves (a lone module crossing a
  // flat face pays two moves per diagonal step, planning/README.md "Priced rounds"), with its kLongPairPartners
  // off-goal neighbours nearest (move_distance) to the mover's target, kLongPairExpansions nodes each. The
  // pair's search pays the two cells' prices on arrival, as a priced single trip does, and is compared with the
  // two single trips' moves plus prices: unpriced, the pairs filled the near holes the optimum leaves to the
  // modules beside them (the 4000-module pair 10273 -> 10687 moves at kLongTrip 6; priced 10220). Ranked by the
  // flood (the partner's own nearest hole plus price), one partner, trips ending off the mover's cell along two or
  // three axes only: 9898 / 9648 / 9667 moves on the pairs (seeds 1/2, 3/4, 5/6); as now 9727 / 9598 / 9654
  // (a partner near the target travels the same way: under the old ranking, 466 of the 590 failed pair searches on
  // seeds 1/2 stopped at the budget, not cheaper than the two single trips, the other 124 at the node limit).
  [[nodiscard]] bool long_trip(const Found& f) const;
  [[nodiscard]] int pair_price(Cell c) const { return long_pairs_ ? offset_of(c) : 0; }
  static constexpr std::size_t kLongPairsFrom = 2048;
  static constexpr std::size_t kLongTrip = 3;
  static constexpr std::size_t kLongPairPartners = 2;
  static constexpr std::size_t kLongPairExpansions = 3000;
  static constexpr std::size_t kPairPartners = 4;
  static constexpr std::size_t kPairExpansions = 50'000;

  std::vector<Cell> pos_;
  std::vector<std::int32_t> colour_;       // per module
  std::vector<std::size_t> colour_count_;  // modules per colour
  std::size_t majority_ = 0;               // the largest colour's count
  bool seal_guard_ = true;                 // seals() holds plain modules back (off for one retried round)
  mutable std::vector<Cell> seal_pocket_;  // seals()'s scratch: a pocket's empty cells (greedy_seals.cpp)
  std::vector<Cell> goal_cells_;
  std::vector<std::vector<Cell>> empty_goals_;  // per colour: its empty goal cells (place())
  Grid empty_slot_;                             // per empty goal cell: its index in empty_goals_
  Grid grid_;
  Grid goal_;
  std::vector<ScratchGrid> dists_;  // per colour: flood(colour)'s distances (over padded_'s box when indexed_)
  // The occupancy again over the box grown by kPad, the cells outside the box marked kOutside, so that a walk by
  // index from any cell of the box reads its 3x3x3 block and the blocks of its move targets without bounds tests
  // (only when that box is dense: indexed_). The index steps of the block's cells (IndexWalk).
  static constexpr int kPad = 2;
  static constexpr std::int32_t kOutside = -2;
  bool indexed_ = false;
  Grid padded_;
  std::array<std::int64_t, 18> gather_step_{};              // moves::kTable.cell
  std::array<std::int64_t, 6> face_step_{};                 // kUnit
  std::array<std::array<std::int64_t, 4>, 6> edge_step_{};  // moves::kTable.perpendicular[i][j].step
  std::array<std::int64_t, 27> block_step_{};               // the 3x3x3 block, z slowest, x fastest
  std::vector<std::vector<std::int64_t>> index_levels_;     // flood()'s bucket queue by index
  std::vector<std::int64_t> pos_index_;                     // per module: its cell's index in padded_
  // Per cell of padded_'s box: occupied_mask() of the cell, kept by place() (one read instead of 18 per cell that
  // a flood, a score or a route expands).
  std::vector<std::uint32_t> masks_;
  // The module at box index x came (`held`) or left: the bit of x in the masks of the cells that read it.
  void mark_in_masks(std::int64_t x, bool held) {
    const moves::Table& t = moves::kTable;
    for (std::size_t k = 0; k < t.cell.size(); ++k) {
      std::uint32_t& mask = masks_[static_cast<std::size_t>(x - gather_step_[k])];
      const std::uint32_t bit = std::uint32_t{1} << t.bit[k];
      mask = held ? mask | bit : mask & ~bit;
    }
  }
  std::vector<char> on_goal_;  // per module: on_goal(m), kept by place()
  std::size_t off_goal_count_ = 0;
  std::size_t flood_candidates_ = kFloodCandidates;  // flood()'s truncation (the constructor)
  std::vector<std::uint64_t> tie_;
  bool outskirts_first_ = true;
  bool pairs_ = false;
  bool long_pairs_ = false;  // pair travel on long trips only (long_trip())
  bool farthest_first_ = false;
  bool functional_first_ = true;
  ScratchGrid route_;                                       // route()'s search tree
  ScratchGrid cost_;                                        // guided_route()'s path costs
  std::uint64_t state_ = 0;                                 // XOR of position_hash over all modules
  std::vector<std::optional<std::uint64_t>> flood_states_;  // per colour: the state its flood belongs to
  std::vector<ScratchGrid> spare_dists_;                    // per colour: the flood before (flood())
  std::vector<std::optional<std::uint64_t>> spare_states_;  // and its state
  std::optional<std::uint64_t> articulation_state_;         // the state articulation_ belongs to
  std::vector<char> articulation_;
  std::optional<std::pair<std::uint64_t, Found>> next_round_;  // a round found by unlock(), for its state
  ScratchGrid free_;                                           // free_distance()'s memo (pair travel only)
  FlatIndex pair_index_;                                       // pair_route(): node index by pair_key
  std::vector<Cell> near_goals_;                               // free_flood(): the empty goal cells
  std::vector<std::pair<int, Cell>> in_reach_;  // those within the budget of free_from_, by their estimate from it
  Cell free_from_{0, 0, 0};
  std::size_t free_budget_ = 0;
  std::vector<std::vector<Cell>> levels_;  // flood()'s bucket queue
  bool priced_ = false;                    // the optimal assignment's prices guide the rounds
  Grid offset_;                            // per goal cell: -v, its price as a flood offset
  Grid trip_dual_;                         // per goal cell: -v of the last solve_trip_prices() (at kTripScale)
  std::vector<int> module_price_;          // per module: u
  Cell box_low_;
  Cell box_high_;
  std::array<double, 3> centre_{0.0, 0.0, 0.0};
  std::uint64_t searches_ = 0;
  std::uint64_t expansions_ = 0;          // cells expanded by the single-module searches, over the run
  std::uint64_t connectivity_cells_ = 0;  // modules expanded by others_connected_without(), over the run
  std::size_t evictions_ = 0;
  std::vector<std::uint32_t> label_;  // others_connected_without(): search per module, by stamp
  std::uint32_t label_stamp_ = 0;
  std::array<std::vector<std::size_t>, 12> bfs_queues_;
  std::vector<std::uint32_t> seen_near_;  // flood(): modules off the goal passed, by stamp
  std::uint32_t near_stamp_ = 0;
};

// The greedy's walks (flood(), score(), guided_route()): by cell, any box.
struct Greedy::CellWalk {
  using Key = Cell;
  const Greedy& greedy;

  [[nodiscard]] Key key(Cell c) const { return c; }
  // The cells a move from c reads that hold a module, as occupied_mask().
  [[nodiscard]] std::uint32_t mask(Key c) const {
    return occupied_mask(c, [this](Cell x) { return greedy.grid_.occupied(x); });
  }
  // The target of for_each_move_of_mask()'s move (i, j) from c.
  [[nodiscard]] static Key target(Key c, std::size_t i, int j) { return c + step(i, j); }
  [[nodiscard]] static Cell step(std::size_t i, int j) {
    return j < 0 ? kUnit[i] : moves::kTable.perpendicular[i][static_cast<std::size_t>(j)].step;
  }
  [[nodiscard]] bool usable(Key to) const { return greedy.grid_.inside(to); }
  // Cell k of moves::kTable.cell around c, and cell b (z slowest, x fastest) of the 3x3x3 block, d its offset.
  [[nodiscard]] static Key gathered(Key c, std::size_t k) { return c + moves::kTable.cell[k]; }
  [[nodiscard]] std::int32_t module_in_block(Key c, int dx, int dy, int dz, std::size_t /*b*/) const {
    return greedy.grid_.at(c + Cell{dx, dy, dz});
  }
  [[nodiscard]] static std::int32_t read(const ScratchGrid& g, Key c) { return g.at(c); }
  static void write(ScratchGrid& g, Key c, std::int32_t v) { g.set(c, v); }
};

// By box index over padded_ (dense boxes): every cell a walk reaches lies in the box (each target is checked
// against kOutside), so its block, and the blocks of its targets, lie in padded_'s box.
struct Greedy::IndexWalk {
  using Key = std::int64_t;
  const Greedy& greedy;

  [[nodiscard]] Key key(Cell c) const { return greedy.padded_.index(c); }
  [[nodiscard]] std::uint32_t mask(Key c) const { return greedy.masks_[static_cast<std::size_t>(c)]; }
  [[nodiscard]] Key target(Key c, std::size_t i, int j) const {
    return j < 0 ? c + greedy.face_step_[i] : c + greedy.edge_step_[i][static_cast<std::size_t>(j)];
  }
  [[nodiscard]] static Cell step(std::size_t i, int j) { return CellWalk::step(i, j); }
  [[nodiscard]] bool usable(Key to) const { return greedy.padded_.at_index(to) != kOutside; }
  [[nodiscard]] Key gathered(Key c, std::size_t k) const { return c + greedy.gather_step_[k]; }
  [[nodiscard]] std::int32_t module_in_block(Key c, int, int, int, std::size_t b) const {
    return greedy.padded_.at_index(c + greedy.block_step_[b]);
  }
  [[nodiscard]] static std::int32_t read(const ScratchGrid& g, Key i) { return g.at_index(i); }
  static void write(ScratchGrid& g, Key i, std::int32_t v) { g.set_index(i, v); }
};

template <class Target>
std::optional<std::vector<CellMove>> Greedy::guided_route(std::size_t m, const Target& target) {
  ++searches_;
  const ScratchGrid& dist = flood(colour_[m]);
  if (indexed_) return guided_route_by(IndexWalk{*this}, dist, m, target);
  return guided_route_by(CellWalk{*this}, dist, m, target);
}

template <class Walk, class Target>
std::optional<std::vector<CellMove>> Greedy::guided_route_by(const Walk& walk, const ScratchGrid& dist, std::size_t m,
                                                             const Target& target) {
  using Key = typename Walk::Key;
  const Cell a = pos_[m];
  const Key ak = walk.key(a);
  const auto h = [&](Key c) {
    const int d = Walk::read(dist, c);
    return d >= 0 ? d : kUnreachedEstimate;
  };
  route_.clear();
  cost_.clear();
  Walk::write(route_, ak, kRouteRoot);
  Walk::write(cost_, ak, 0);
  struct Open {
    int f;
    int g;
    Cell c;
    Key key;
    bool arrived;  // with prices: at target c, its price paid (f = g + offset)
    bool operator>(const Open& o) const { return f != o.f ? f > o.f : g < o.g; }
  };
  std::priority_queue<Open, std::vector<Open>, std::greater<>> open;
  open.push({h(ak), 0, a, ak, false});
  std::size_t unflooded = 0;
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    if (Walk::read(cost_, top.key) != top.g) continue;  // a stale entry
    const Cell c = top.c;
    if (top.arrived) return path_to(a, c);
    ++expansions_;
    if (top.f >= kUnreachedEstimate && ++unflooded > kUnreachedBudget) break;
    if (c != a && target(c)) {
      // Without prices the nearest target; with them the one of least distance plus price: arriving costs the
      // target's offset, which the flood heuristic (at most the offset on a target) never overestimates.
      if (!priced_ || offset_of(c) == 0) return path_to(a, c);
      open.push({top.g + offset_of(c), top.g, c, top.key, true});  // and on through it: a pricier-to-stop cell
    }
    // The mover reads as absent: its cell's bit cleared when it is in the block around c.
    const Cell o = a - c;
    const bool beside = std::max({std::abs(o.x), std::abs(o.y), std::abs(o.z)}) <= 1;
    const std::uint32_t mover_bit = beside ? std::uint32_t{1} << moves::block_bit(o) : 0;
    for_each_move_of_mask(walk.mask(top.key) & ~mover_bit, [&](std::size_t i, int j) {
      const Key to = walk.target(top.key, i, j);
      if (!walk.usable(to)) return;
      const int g = top.g + 1;
      const std::int32_t known = Walk::read(cost_, to);
      if (known >= 0 && known <= g) return;
      Walk::write(cost_, to, g);
      const Cell step = Walk::step(i, j);
      Walk::write(route_, to, encode_step(step) * 2 + (j < 0 ? 0 : 1));
      open.push({g + h(to), g, c + step, to, false});
    });
  }
  return std::nullopt;
}

}  // namespace mrs::planning::detail
