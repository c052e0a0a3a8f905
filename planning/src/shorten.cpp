// SPDX-License-Identifier: BSD-3-Clause
// Plan shortening (planning/README.md, "Shortening"): a post-pass that cuts detours out of a valid plan.
//
// Method. The plans of the portfolio are sequences of single-module moves in which a module often walks further
// than it needs: it steps aside and comes back (A -> B -> A), circles a corner, or is sent round while the
// cells it needs are still filling. Path shortcutting, as sampling-based motion planners post-process their
// paths (replace a stretch of the path by a shorter connection when that connection is valid), applies to one
// module's trajectory inside the plan, with the other modules' moves as the moving obstacles and supports:
//  - a sweep replays the plan; at the move t of module m, which stands on s, it looks at m's next positions
//    p_a (after its a-th move from t on, a <= kHorizon, within kMaxWindow plan moves) and keeps those that m
//    reaches in more moves than the move distance (move_distance(s, p_a) < a): only there can a walk be shorter;
//  - with m lifted off the current configuration (the others fixed), a breadth-first search over m's own slides
//    and convex transitions (at most kMaxDepth deep, kSearchNodes cells) finds its shortest walk to each such
//    p_a; a loop (p_a = s) is the empty walk. The others stay connected without m (move t was legal, so m is
//    not an articulation point) and every walk move lands on a support, so the walk is valid;
//  - early cut: the candidate with the largest gain (its moves − walk length) replaces m's moves: m walks at
//    once and waits on the target. The other modules' moves up to m's last replaced one are replayed with m
//    there (each checked: origin, empty target, the kind's supports, the mover not a cut vertex, as proofs/
//    checks a step), the walks that earlier cuts inserted right after move t first (they follow m's walk in the
//    output and were checked with m's move t made); if one fails, the next candidate (kTries in all);
//  - waiting cut, when no early cut holds: on the candidate of most excess moves, m stays where it is as long as
//    the others' moves allow (up to the first that fails with it there, or the window's end), then walks in the
//    configuration of that moment and waits on the target to the window's end (the rest of the window replayed
//    with it there). The walk is inserted into the plan after the move before that moment;
//  - catching up, when that walk or the rest of the window fails: from the same search (m waited on its cell up
//    to that moment), m walks to where the input has it at that moment, if that is shorter than its own moves up
//    to there; the configuration after it is the input's, so nothing later is replayed.
// After the window the configuration is the input plan's, so the rest of the plan stays legal untouched.
// Passes repeat while they cut at least 1/kPassGain of the moves (kPasses at most): one cut can expose another.
//
// Bounds. Each pass visits every move once; per pass the walk searches reach at most max(kSearchFloor,
// kSearchFactor · L) cells (kSearchNodes each) and the replays play at most max(kReplayFloor, kReplayFactor · L)
// moves, each replayed move's connectivity test reaching at most kJoinCells modules (beyond, the cut is
// rejected: conservative). So the work is linear in the plan's length L with constant factors, whatever the
// deadline. stop() is polled every kPoll moves: then the moves not yet swept are kept as they are (the cuts made
// so far stand).
#include "shorten.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <deque>
#include <unordered_map>

#include "mrs/core/error.hpp"
#include "step_lattice.hpp"

namespace mrs::planning::detail {
namespace {

using graph::Cell;

constexpr std::size_t kPasses = 4;
constexpr std::size_t kPassGain = 200;           // a pass must cut 0.5 % of the moves for another to follow
constexpr std::size_t kHorizon = 96;             // own moves of m looked ahead per candidate start
constexpr std::size_t kMaxWindow = 8192;         // plan moves one cut may span
constexpr int kMaxDepth = 32;                    // longest replacement walk
constexpr std::size_t kSearchNodes = 4000;       // cells one walk search may reach
constexpr std::size_t kTries = 3;                // candidates replayed per move
constexpr std::size_t kReplayFactor = 32;        // replayed moves per pass, per move of the plan
constexpr std::size_t kReplayFloor = 100'000;    // ... and at least this many (short plans)
constexpr std::size_t kSearchFactor = 64;        // cells reached by the walk searches per pass, per move of the plan
constexpr std::size_t kSearchFloor = 1'000'000;  // ... and at least this many (short plans)
constexpr std::size_t kJoinCells = 2048;         // modules one connectivity test may reach (else: not shown, no cut)
constexpr std::size_t kPoll = 32;

bool is_unit(Cell v) { return std::abs(v.x) + std::abs(v.y) + std::abs(v.z) == 1; }
bool orthogonal(Cell a, Cell b) { return a.x * b.x + a.y * b.y + a.z * b.z == 0; }

struct WalkStep {
  Cell from;
  Cell to;
  MoveKind kind;
};

// The configuration as the sweep replays it: who holds each cell, where each module is.
class Replay {
 public:
  Replay(const std::vector<Cell>& start, Cell low, Cell high)
      : lattice_(Holders(low - Cell{3, 3, 3}, high + Cell{3, 3, 3})),
        low_(low - Cell{1, 1, 1}),
        high_(high + Cell{1, 1, 1}),
        pos_(start) {
    lattice_.moving.assign(start.size(), 0);
    lattice_.seen.assign(start.size(), 0);
    for (std::size_t i = 0; i < start.size(); ++i) lattice_.at.set(start[i], static_cast<std::uint32_t>(i));
  }
  [[nodiscard]] Cell at(std::size_t m) const { return pos_[m]; }
  [[nodiscard]] bool occupied(Cell c) const { return lattice_.at.get(c) != Holders::kEmpty; }
  void put(std::size_t m, Cell c) {
    lattice_.at.set(c, static_cast<std::uint32_t>(m));
    pos_[m] = c;
  }
  void lift(std::size_t m) { lattice_.at.set(pos_[m], Holders::kEmpty); }
  void move(std::size_t m, Cell to) {
    lift(m);
    put(m, to);
  }
  // Whether module m (on `from`) may make this move now, as proofs/ checks a step.
  [[nodiscard]] bool legal(std::size_t m, Cell from, Cell to, MoveKind kind) {
    if (lattice_.at.get(from) != m || occupied(to) || !shape_allows(from, to, kind)) return false;
    return lattice_.joined_locally(from) || joined_near(from);
  }
  // Whether module m may leave its cell: the others stay connected without it.
  [[nodiscard]] bool legal_to_lift(std::size_t m) { return lattice_.joined_locally(pos_[m]) || joined_near(pos_[m]); }
  // Whether the face neighbours of v are joined without v by a breadth-first search that reaches at most kJoinCells
  // modules: true proves that the others stay connected without v (they are connected with it); false may be
  // wrong, which only rejects a cut (a search over every module cost a tenth of a 4000-module plan()).
  [[nodiscard]] bool joined_near(Cell v) {
    std::array<std::uint32_t, 6> wanted{};
    std::size_t count = 0;
    for (const Cell d : kUnitSteps) {
      const std::uint32_t m = lattice_.at.get(v + d);
      if (m != Holders::kEmpty) wanted[count++] = m;
    }
    if (count <= 1) return count == 1;
    const std::uint32_t mark = ++lattice_.generation;
    queue_.clear();
    queue_.push_back(pos_[wanted[0]]);
    lattice_.seen[wanted[0]] = mark;
    std::size_t met = 1;
    for (std::size_t head = 0; head < queue_.size() && queue_.size() < kJoinCells; ++head) {
      const Cell c = queue_[head];
      for (const Cell d : kUnitSteps) {
        const Cell o = c + d;
        const std::uint32_t m = o == v ? Holders::kEmpty : lattice_.at.get(o);
        if (m == Holders::kEmpty || lattice_.seen[m] == mark) continue;
        lattice_.seen[m] = mark;
        for (std::size_t k = 1; k < count; ++k) met += wanted[k] == m ? 1 : 0;
        if (met == count) return true;
        queue_.push_back(o);
      }
    }
    return false;
  }
  // The moves the kind's supports allow from `from` to `to` (the mover, on `from`, never supports itself: no
  // support cell is `from`).
  [[nodiscard]] bool shape_allows(Cell from, Cell to, MoveKind kind) const {
    if (kind == MoveKind::slide) {
      const Cell d = to - from;
      if (!is_unit(d)) return false;
      for (const Cell n : kUnitSteps) {
        if (orthogonal(d, n) && occupied(from + n) && occupied(to + n)) return true;
      }
      return false;
    }
    const Cell v = to - from;
    for (const Cell d : kUnitSteps) {
      const Cell n = v - d;
      if (is_unit(n) && orthogonal(d, n) && occupied(from + n) && !occupied(from + d)) return true;
    }
    return false;
  }
  // With module m lifted: the shortest walks of m alone from `source`, at most `depth` moves and kSearchNodes
  // cells, inside the plan's box grown by one (the holders' box has room for every look-up around it).
  // Per reached cell: the cell it came from and the kind of move, and its distance.
  struct Reached {
    Cell parent;
    MoveKind kind;
    int distance;
  };
  void walks(Cell source, int depth, std::size_t nodes,
             std::unordered_map<Cell, Reached, graph::CellHash>& reached) const {
    reached.clear();
    reached.emplace(source, Reached{source, MoveKind::slide, 0});
    std::deque<Cell> queue{source};
    const auto inside = [&](Cell c) {
      return c.x >= low_.x && c.y >= low_.y && c.z >= low_.z && c.x <= high_.x && c.y <= high_.y && c.z <= high_.z;
    };
    while (!queue.empty() && reached.size() < nodes) {
      const Cell c = queue.front();
      queue.pop_front();
      const int dist = reached.at(c).distance;
      if (dist >= depth) continue;
      const auto reach = [&](Cell to, MoveKind kind) {
        if (!inside(to) || reached.count(to) != 0) return;
        reached.emplace(to, Reached{c, kind, dist + 1});
        queue.push_back(to);
      };
      for (const Cell d : kUnitSteps) {
        const Cell next = c + d;
        if (occupied(next)) continue;
        for (const Cell n : kUnitSteps) {
          if (!orthogonal(d, n) || !occupied(c + n)) continue;
          if (occupied(next + n)) {
            reach(next, MoveKind::slide);
          } else {
            reach(next + n, MoveKind::convex);
          }
        }
      }
    }
  }

 private:
  Lattice lattice_;
  std::vector<Cell> queue_;
  Cell low_;
  Cell high_;
  std::vector<Cell> pos_;
};

struct Candidate {
  std::size_t gain;
  std::size_t last;  // index into the module's own moves: the last one replaced
  Cell target;
};

// One sweep over `in` (valid from `start`); cuts detours as the header of this file says.
class Sweep {
 public:
  Sweep(const std::vector<Cell>& start, Cell low, Cell high, const std::vector<Move>& in, const StopFn& stop,
        ShortenStats& stats)
      : in_(in),
        stop_(stop),
        stats_(stats),
        state_(start, low, high),
        own_(start.size()),
        ordinal_(in.size()),
        dropped_(in.size(), 0),
        budget_(std::max(kReplayFloor, kReplayFactor * in.size())),
        search_budget_(std::max(kSearchFloor, kSearchFactor * in.size())) {
    for (std::size_t t = 0; t < in_.size(); ++t) {
      auto& list = own_[in_[t].module.index()];
      ordinal_[t] = list.size();
      list.push_back(t);
    }
  }

  // The swept moves; `cut` tells whether anything was cut.
  std::vector<Move> run(bool& cut) {
    std::vector<Move> out;
    out.reserve(in_.size());
    for (std::size_t t = 0; t < in_.size(); ++t) {
      if (t % kPoll == 0 && stop_ && stop_()) {
        stats_.stopped = true;
        for (std::size_t k = t; k < in_.size(); ++k) emit(k, out, false);
        break;
      }
      if (!dropped_[t] && replayed_ < budget_ && (cut_early(t, out) || cut_waiting(t))) {
        cut = true;
        ++stats_.cuts;
        emit_inserts(t, out, true);
        continue;
      }
      emit(t, out, true);
    }
    stats_.replayed += replayed_;
    stats_.searched += searched_;
    return out;
  }

 private:
  // Move t (unless dropped) and the walk inserted after it, appended to `out` and, when `apply`, played.
  void emit(std::size_t t, std::vector<Move>& out, bool apply) {
    if (!dropped_[t]) {
      const Move& mv = in_[t];
      MRS_ASSERT(!apply || state_.at(mv.module.index()) == mv.from,
                 "shorten_moves() needs moves that are valid from the start");
      if (apply) state_.move(mv.module.index(), mv.to);
      out.push_back(mv);
    }
    emit_inserts(t, out, apply);
  }
  void emit_inserts(std::size_t t, std::vector<Move>& out, bool apply) {
    const auto it = inserts_.find(t);
    if (it == inserts_.end()) return;
    for (const Move& w : it->second) {
      if (apply) state_.move(w.module.index(), w.to);
      out.push_back(w);
    }
    inserts_.erase(it);
  }

  // Plays the moves after `from` up to and including `to` (not dropped, not module `skip`, with the walks
  // inserted there), each checked, on top of what undo() will take back. Returns kPlayed when all were legal,
  // else the index of the first illegal move (everything before it played), or kInsertFailed when an inserted
  // walk was.
  static constexpr std::size_t kPlayed = static_cast<std::size_t>(-1);
  static constexpr std::size_t kInsertFailed = static_cast<std::size_t>(-2);
  std::size_t replay(std::size_t from, std::size_t to, std::size_t skip) {
    for (std::size_t k = from + 1; k <= to; ++k) {
      if (!dropped_[k] && in_[k].module.index() != skip && !play(in_[k])) return k;
      if (!play_inserts(k)) return kInsertFailed;
    }
    return kPlayed;
  }
  // Plays the walks inserted after move k, each checked, on top of what undo() will take back; false at the first
  // illegal one. A cut at move t plays those after t first: they come after its own walk (or its waiting start)
  // in the output, and were checked with m's move t made, not with m where the cut puts it.
  bool play_inserts(std::size_t k) {
    const auto it = inserts_.find(k);
    if (it == inserts_.end()) return true;
    return std::all_of(it->second.begin(), it->second.end(), [&](const Move& w) { return play(w); });
  }
  bool play(const Move& o) {
    ++replayed_;
    if (!state_.legal(o.module.index(), o.from, o.to, o.kind)) return false;
    state_.move(o.module.index(), o.to);
    undo_.push_back(o);
    return true;
  }
  void undo() {
    for (auto it = undo_.rbegin(); it != undo_.rend(); ++it) state_.move(it->module.index(), it->from);
    undo_.clear();
  }

  // Module m's positions after its own moves a+1.. that it reaches in more moves than their distance from its
  // cell now: the candidates (gain: its moves up to there, walk length still to subtract).
  void candidates_of(std::size_t t, std::vector<Candidate>& out) const {
    out.clear();
    const std::size_t m = in_[t].module.index();
    const std::vector<std::size_t>& mine = own_[m];
    const std::size_t a = ordinal_[t];
    for (std::size_t j = a + 1; j < mine.size() && j - a < kHorizon; ++j) {
      if (mine[j] - t > kMaxWindow) break;
      const Cell p = in_[mine[j]].to;
      const std::size_t moves = j - a + 1;
      if (static_cast<std::size_t>(move_distance(in_[t].from, p)) >= moves) continue;
      out.push_back({moves, j, p});
    }
  }
  static int depth_for(const std::vector<Candidate>& cs) {
    int depth = 0;
    for (const Candidate& c : cs) depth = std::max(depth, std::min(kMaxDepth, static_cast<int>(c.gain) - 1));
    return depth;
  }
  // Keeps the candidates whose target the last walks() reached in fewer moves, gain net of the walk, best first.
  void rank(std::vector<Candidate>& cs) const {
    std::erase_if(cs, [&](Candidate& c) {
      const auto it = reached_.find(c.target);
      if (it == reached_.end() || static_cast<std::size_t>(it->second.distance) >= c.gain) return true;
      c.gain -= static_cast<std::size_t>(it->second.distance);
      return false;
    });
    std::stable_sort(cs.begin(), cs.end(), [](const Candidate& x, const Candidate& y) { return x.gain > y.gain; });
    if (cs.size() > kTries) cs.resize(kTries);
  }
  std::vector<Move> walk_to(graph::ModuleId m, Cell source, Cell target) const {
    std::vector<Move> walk;
    for (Cell at = target; at != source;) {
      const Replay::Reached& r = reached_.at(at);
      walk.push_back({m, r.parent, at, r.kind});
      at = r.parent;
    }
    std::reverse(walk.begin(), walk.end());
    return walk;
  }
  // The walk search from `source` (its module lifted), within the pass's search budget; false when spent.
  bool walks(Cell source, int depth) {
    if (searched_ >= search_budget_) return false;
    state_.walks(source, depth, std::min(kSearchNodes, search_budget_ - searched_), reached_);
    searched_ += reached_.size();
    return true;
  }
  void drop(std::size_t m, std::size_t a, std::size_t last) {
    for (std::size_t j = a; j <= last; ++j) dropped_[own_[m][j]] = 1;
  }

  // Early: m walks now (the configuration as it is) and waits on the target while the others move.
  bool cut_early(std::size_t t, std::vector<Move>& out) {
    candidates_of(t, candidates_);
    if (candidates_.empty()) return false;
    const Move& mv = in_[t];
    const std::size_t m = mv.module.index();
    state_.lift(m);
    if (!walks(mv.from, depth_for(candidates_))) {
      state_.put(m, mv.from);
      return false;
    }
    rank(candidates_);
    for (const Candidate& c : candidates_) {
      state_.put(m, c.target);
      const bool ok = play_inserts(t) && replay(t, own_[m][c.last], m) == kPlayed;
      undo();
      if (ok) {
        const std::vector<Move> walk = walk_to(mv.module, mv.from, c.target);
        out.insert(out.end(), walk.begin(), walk.end());
        drop(m, ordinal_[t], c.last);
        stats_.loops += walk.empty() ? 1 : 0;
        return true;
      }
      state_.lift(m);
      if (replayed_ >= budget_) break;
    }
    state_.put(m, mv.from);
    return false;
  }

  // Waiting: m stays where it is while the others move, as long as they can (up to the first move that fails with
  // it there, or the end of the window), then walks to the target in the configuration of that moment and waits
  // there to the window's end. Tried on the candidate of most excess moves when the early cut failed; the walk is
  // inserted after the move before that moment.
  bool cut_waiting(std::size_t t) {
    candidates_of(t, candidates_);
    if (candidates_.empty()) return false;
    const Move& mv = in_[t];
    const std::size_t m = mv.module.index();
    const auto excess = [&](const Candidate& c) {
      return c.gain - static_cast<std::size_t>(move_distance(mv.from, c.target));
    };
    const Candidate best =
        *std::max_element(candidates_.begin(), candidates_.end(),
                          [&](const Candidate& x, const Candidate& y) { return excess(x) < excess(y); });
    const std::size_t end = own_[m][best.last];
    undo_.clear();
    const std::size_t failed = play_inserts(t) ? replay(t, end, m) : kInsertFailed;
    // The walk goes after move `at` (m's own move t when the very first move failed).
    const std::size_t at = failed == kPlayed ? end : failed - 1;
    bool found = false;
    const bool free = failed != kInsertFailed && state_.legal_to_lift(m);
    state_.lift(m);
    const bool searched = free && walks(mv.from, std::min(kMaxDepth, static_cast<int>(best.gain) - 1));
    if (searched) {
      const auto it = reached_.find(best.target);
      found = it != reached_.end() && static_cast<std::size_t>(it->second.distance) < best.gain;
      if (found && failed != kPlayed) {
        // The rest of the window with m on the target.
        state_.put(m, best.target);
        found = replay(at, end, m) == kPlayed;
        state_.lift(m);
      }
    }
    Candidate chosen = best;
    if (!found && searched && failed != kPlayed) {
      chosen = catch_up(m, at, found);
      stats_.caught_up += found ? 1 : 0;
    }
    if (found) walk_ = walk_to(mv.module, mv.from, chosen.target);
    // m is off the lattice while the others go back to time t (one of them may have stood on m's cells since),
    // then back on its cell.
    undo();
    state_.put(m, mv.from);
    if (!found) return false;
    // A walk already inserted after `at` (by a module whose window ended there) comes first, as in the replay.
    std::vector<Move>& slot = inserts_[at];
    slot.insert(slot.end(), walk_.begin(), walk_.end());
    drop(m, ordinal_[t], chosen.last);
    stats_.loops += walk_.empty() ? 1 : 0;
    return true;
  }

  // Catching up, when the waiting cut's walk to its candidate fails: m waited on its cell up to move `at` (the
  // others' moves up to there legal with it there, the last walk search made from there at that moment); it walks
  // now to where the input has it at that moment (after its last own move up to `at`), when that walk is shorter
  // than its own moves to there. The configuration after it is the input's, so nothing later needs replaying.
  // Sets `found` and returns that candidate.
  Candidate catch_up(std::size_t m, std::size_t at, bool& found) const {
    const Candidate* last = nullptr;
    for (const Candidate& c : candidates_) {
      if (own_[m][c.last] <= at && (!last || c.last > last->last)) last = &c;
    }
    // Only the candidate of m's last own move up to `at`: a later own move before `at` would come out of order.
    if (!last || (last->last + 1 < own_[m].size() && own_[m][last->last + 1] <= at)) return Candidate{};
    const auto it = reached_.find(last->target);
    found = it != reached_.end() && static_cast<std::size_t>(it->second.distance) < last->gain;
    return *last;
  }

  const std::vector<Move>& in_;
  const StopFn& stop_;
  ShortenStats& stats_;
  Replay state_;
  std::vector<std::vector<std::size_t>> own_;
  std::vector<std::size_t> ordinal_;
  std::vector<char> dropped_;
  std::unordered_map<std::size_t, std::vector<Move>> inserts_;
  std::size_t budget_;
  std::size_t search_budget_;
  std::size_t replayed_ = 0;
  std::size_t searched_ = 0;
  std::unordered_map<Cell, Replay::Reached, graph::CellHash> reached_;
  std::vector<Candidate> candidates_;
  std::vector<Move> undo_;
  std::vector<Move> walk_;
};

}  // namespace

std::vector<Move> shorten_moves(const graph::Configuration& start, const std::vector<Move>& moves, const StopFn& stop,
                                ShortenStats* stats) {
  ShortenStats local;
  ShortenStats& st = stats ? *stats : local;
  st = ShortenStats{};
  st.before = moves.size();
  std::vector<Move> best = moves;
  if (start.module_count() >= 2 && !moves.empty()) {
    const std::vector<Cell> cells = start.cells();
    Cell low = cells.front();
    Cell high = low;
    const auto grow = [&](Cell c) {
      low = {std::min(low.x, c.x), std::min(low.y, c.y), std::min(low.z, c.z)};
      high = {std::max(high.x, c.x), std::max(high.y, c.y), std::max(high.z, c.z)};
    };
    for (const Cell c : cells) grow(c);
    for (const Move& m : moves) grow(m.to);
    for (std::size_t pass = 0; pass < kPasses && !st.stopped; ++pass) {
      bool cut = false;
      std::vector<Move> next = Sweep(cells, low, high, best, stop, st).run(cut);
      ++st.passes;
      MRS_ASSERT(next.size() <= best.size(), "a shortening pass never adds moves");
      // Another pass only when this one cut at least 1/kPassGain of the moves: later passes find the cuts that
      // earlier ones exposed, a fraction of the first's (on 4000-module random pairs both passes together cut
      // 0.2 % for 2 s).
      const bool worth = (best.size() - next.size()) * kPassGain >= best.size();
      best = std::move(next);
      if (!cut || !worth) break;
    }
  }
  st.after = best.size();
  return best;
}

void shorten_result(const graph::Configuration& start, const graph::Configuration& goal, PlanResult& result,
                    const mrs::Deadline& deadline, std::vector<PlanAttempt>* log) {
  const StopFn stop = stop_of(deadline);
  if (result.status != Status::solved || result.plan.steps || result.plan.moves.size() < 3 || (stop && stop())) return;
  // Plans near their bound have little to cut (measured: 0.2 % of the 4000-module pair's 10,399 moves, at 1.60×
  // its bound, for 1.9 s; 2–7 % of plans at 1.7–2.7×): the pass runs above kShortenAbove times the bound.
  if (result.plan.lower_bound > 0 &&
      static_cast<double>(result.plan.moves.size()) <= kShortenAbove * static_cast<double>(result.plan.lower_bound)) {
    return;
  }
  const auto since = std::chrono::steady_clock::now();
  ShortenStats st;
  std::vector<Move> moves = shorten_moves(start, result.plan.moves, stop, &st);
  const double sweep_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
  PlanAttempt attempt{"shorten", Status::solved, result.plan.moves.size(), 0.0, ""};
  attempt.note = std::to_string(st.before) + " -> " + std::to_string(st.after) + " moves: " + std::to_string(st.cuts) +
                 " detours cut (" + std::to_string(st.loops) + " loops, " + std::to_string(st.caught_up) +
                 " caught up) in " + std::to_string(st.passes) + " passes (" + std::to_string(st.replayed) +
                 " moves replayed, " + std::to_string(st.searched) + " cells searched, " +
                 std::to_string(sweep_seconds) + " s)" + (st.stopped ? ", stopped by the deadline" : "");
  if (moves.size() < result.plan.moves.size()) {
    // Every module ends where it ended: the assignment, placement and final configuration stay; the checker
    // decides all the same.
    Plan p = result.plan;
    p.moves = std::move(moves);
    p.actions.assign(start.module_count(), 0);
    for (const Move& m : p.moves) ++p.actions[m.module.index()];
    p.verified = false;
    std::optional<std::string> problem;
    if (deadline.bounded()) {
      const proofs::PlanCheckResult r =
          proofs::check_plan(start, goal, p.placement, p.assignment, to_steps(p), p.actions, deadline);
      if (r.stopped) {
        attempt.outcome = Status::failed;
        attempt.note += "; the deadline passed while checking the shortened plan (kept the input)";
        attempt.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
        if (log) log->push_back(std::move(attempt));
        return;
      }
      if (!r.ok) problem = r.reason;
    } else {
      problem = verify_labelled(start, goal, p);
    }
    if (problem) {
      attempt.outcome = Status::failed;
      attempt.note += "; the checker rejected the shortened plan (kept the input): " + *problem;
    } else {
      p.verified = true;
      result.plan = std::move(p);
      attempt.moves = result.plan.moves.size();
    }
  }
  attempt.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
  if (log) log->push_back(std::move(attempt));
}

}  // namespace mrs::planning::detail
