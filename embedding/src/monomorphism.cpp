// SPDX-License-Identifier: BSD-3-Clause
// Labelled subgraph monomorphism by constraint programming, in the manner of the Glasgow Subgraph Solver
// (McCreesh, Prosser, Trimble: "The Glasgow Subgraph Solver", ICGT 2020, and its papers on restarts); our own code.
//
// Model. One variable per sub module p, its domain a bitset over the super modules. h is a solution when it is
// injective, functions(p) ⊆ functions(h(p)), and every sub link (p, q) has h(p) ~ h(q) in the super-design.
//
// Initial filtering (each a necessary condition of h(p) = t, so no solution is lost): functions(p) ⊆
// functions(t); deg(t) ≥ deg(p) (the neighbours of p go to distinct neighbours of t); the neighbourhood degree
// sequence of t dominates that of p (sorted decreasingly, the i-th neighbour degree of t is ≥ the i-th of p, since
// the neighbours of p map injectively to neighbours of t with at least their degree).
//
// Propagation after h(p) = t: t leaves every other domain (injectivity); the domain of each sub neighbour of p is
// intersected with the super neighbours of t (adjacency); a domain of one value is assigned at once (unit
// propagation); then a cheap all-different check: the unassigned variables in order of domain size accumulate
// the union of their domains; fewer values than variables is a failure (Hall's condition), and when the union has
// exactly as many values as variables it is a Hall set whose values leave every later domain.
//
// Search. Depth first; the variable with the smallest domain, ties to the larger sub degree; the values of the
// first run in decreasing super degree (more room for the rest), of later runs in a seeded random order biased to
// high degree. Runs are cut after a Luby sequence of failures (× kLubyUnit) and restarted from the root; a run that
// ends without its cut is complete, so "none" is proved. Changes are recorded on a trail and undone on
// backtracking, so the domains are stored once.
#include "monomorphism.hpp"
#include "mrs/core/random.hpp"

#include <algorithm>
#include <bit>
#include <limits>
#include <map>
#include <random>
#include <vector>

namespace mrs::embedding::detail {
namespace {

using Clock = std::chrono::steady_clock;
using graph::ModuleId;
using Word = std::uint64_t;

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint64_t kLubyUnit = 100;

enum class Run { found, exhausted, restart, limit };

class Solver {
 public:
  Solver(const graph::Design& sub, const graph::Design& super, const StageLimits& limits)
      : sub_(sub),
        super_(super),
        limits_(limits),
        n_(sub.module_count()),
        big_n_(super.module_count()),
        words_((big_n_ + 63) / 64),
        rng_(limits.seed) {}

  StageOutcome solve() {
    StageOutcome out;
    out.stage = Stage::monomorphism;
    if (n_ > big_n_) {
      out.answer = Answer::no;
      out.note = "more sub modules than super modules";
      return out;
    }
    build_target_adjacency();
    const bool domains = initial_domains();
    if (set_up_stopped_) return stopped_at_set_up(out);
    if (!domains) {
      out.answer = Answer::no;
      out.note = "a sub module has no compatible super module (functions, degree, neighbour degrees)";
      return out;
    }
    assigned_.assign(n_, kNone);
    order_.resize(n_);
    position_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      order_[i] = static_cast<std::uint32_t>(i);
      position_[i] = i;
    }
    // Root propagation: units and the all-different check, before any decision.
    for (std::size_t p = 0; p < n_; ++p) {
      if (size_[p] == 1) units_.push_back(static_cast<std::uint32_t>(p));
    }
    const bool root = fixpoint(/*at_root=*/true);
    if (set_up_stopped_) return stopped_at_set_up(out);
    if (!root) {
      out.answer = Answer::no;
      out.note = "root propagation failed (all-different)";
      return out;
    }
    const std::size_t root_trail = trail_.size();
    const std::size_t root_assigned = assigned_count_;
    for (std::uint64_t run = 1;; ++run) {
      failure_budget_ = luby(run) * kLubyUnit;
      failures_ = 0;
      randomise_ = run > 1;
      const Run r = search();
      out.stats.nodes = nodes_;
      if (r == Run::found) {
        proofs::EmbeddingWitness w;
        w.image.reserve(n_);
        for (const std::uint32_t t : assigned_) w.image.push_back(ModuleId{t});
        for (const graph::Link& l : sub_.links()) {
          w.paths.push_back(proofs::LinkPath{l.a, l.b, {w.image[l.a.index()], w.image[l.b.index()]}});
        }
        out.answer = Answer::yes;
        out.witness = std::move(w);
        out.note = "monomorphism after " + std::to_string(nodes_) + " nodes, " + std::to_string(run - 1) + " restarts";
        return out;
      }
      if (r == Run::exhausted) {
        out.answer = Answer::no;
        out.note = "no monomorphism (search exhausted after " + std::to_string(nodes_) + " nodes)";
        return out;
      }
      if (r == Run::limit) {
        out.answer = Answer::undecided;
        out.note = "monomorphism search stopped at a limit after " + std::to_string(nodes_) + " nodes, " +
                   std::to_string(run - 1) + " restarts";
        return out;
      }
      undo(root_trail, root_assigned);
    }
  }

 private:
  StageOutcome stopped_at_set_up(StageOutcome& out) const {
    out.answer = Answer::undecided;
    out.note = "monomorphism: time limit reached before the first search node";
    return out;
  }

  struct TrailEntry {
    std::uint32_t var;
    std::uint32_t word;
    Word old;
  };

  Word* domain(std::size_t p) { return domains_.data() + p * words_; }
  const Word* neighbours_of(std::size_t t) const { return target_adjacency_.data() + t * words_; }

  void build_target_adjacency() {
    target_adjacency_.assign(big_n_ * words_, 0);
    for (const graph::Link& l : super_.links()) {
      target_adjacency_[l.a.index() * words_ + l.b.index() / 64] |= Word{1} << (l.b.index() % 64);
      target_adjacency_[l.b.index() * words_ + l.a.index() / 64] |= Word{1} << (l.a.index() % 64);
    }
  }

  static std::vector<std::size_t> neighbour_degrees(const graph::Design& d, ModuleId m) {
    std::vector<std::size_t> out;
    for (const ModuleId w : d.neighbours(m)) out.push_back(d.degree(w));
    std::sort(out.begin(), out.end(), std::greater<>());
    return out;
  }

  bool initial_domains() {
    domains_.assign(n_ * words_, 0);
    size_.assign(n_, 0);
    std::vector<std::vector<std::size_t>> target_nds(big_n_);
    for (const ModuleId t : super_.ids()) target_nds[t.index()] = neighbour_degrees(super_, t);
    std::map<std::vector<std::string>, std::vector<char>> compatible;  // per sub function set
    for (const ModuleId p : sub_.ids()) {
      if (p.index() % 16 == 0 && limits_.past_deadline()) {
        set_up_stopped_ = true;
        return false;
      }
      const graph::FunctionSet& f = sub_.module(p).functions;
      auto [it, fresh] = compatible.try_emplace(f.names());
      if (fresh) {
        it->second.resize(big_n_);
        for (std::size_t t = 0; t < big_n_; ++t) it->second[t] = f.subset_of(super_.modules()[t].functions) ? 1 : 0;
      }
      const std::vector<std::size_t> nds = neighbour_degrees(sub_, p);
      Word* d = domain(p.index());
      std::size_t count = 0;
      for (std::size_t t = 0; t < big_n_; ++t) {
        if (it->second[t] == 0 || target_nds[t].size() < nds.size()) continue;
        bool dominated = true;
        for (std::size_t i = 0; i < nds.size() && dominated; ++i) dominated = target_nds[t][i] >= nds[i];
        if (!dominated) continue;
        d[t / 64] |= Word{1} << (t % 64);
        ++count;
      }
      if (count == 0) return false;
      size_[p.index()] = count;
    }
    return true;
  }

  /// Replaces word w of p's domain, recording the old word; queues p when it becomes a unit. False when empty.
  bool set_word(std::size_t p, std::size_t w, Word value) {
    Word& slot = domain(p)[w];
    if (slot == value) return true;
    trail_.push_back({static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(w), slot});
    size_[p] -= static_cast<std::size_t>(std::popcount(slot) - std::popcount(value));
    slot = value;
    if (size_[p] == 1) units_.push_back(static_cast<std::uint32_t>(p));
    return size_[p] != 0;
  }

  void undo(std::size_t trail_mark, std::size_t assigned_mark) {
    while (trail_.size() > trail_mark) {
      const TrailEntry e = trail_.back();
      trail_.pop_back();
      Word& slot = domain(e.var)[e.word];
      size_[e.var] += static_cast<std::size_t>(std::popcount(e.old) - std::popcount(slot));
      slot = e.old;
    }
    while (assigned_count_ > assigned_mark) {
      --assigned_count_;
      assigned_[order_[assigned_count_]] = kNone;
    }
    units_.clear();
  }

  /// h(p) = t and its direct consequences (injectivity, adjacency). False on a wipe-out.
  bool assign(std::size_t p, std::size_t t) {
    assigned_[p] = static_cast<std::uint32_t>(t);
    const std::size_t at = position_[p];
    const std::uint32_t other = order_[assigned_count_];
    std::swap(order_[at], order_[assigned_count_]);
    position_[other] = at;
    position_[p] = assigned_count_;
    ++assigned_count_;
    const std::size_t tw = t / 64;
    const Word tbit = Word{1} << (t % 64);
    for (std::size_t i = assigned_count_; i < n_; ++i) {
      const std::size_t q = order_[i];
      const Word word = domain(q)[tw];
      if ((word & tbit) != 0 && !set_word(q, tw, word & ~tbit)) return false;
    }
    const Word* adjacent = neighbours_of(t);
    for (const ModuleId q : sub_.neighbours(ModuleId{static_cast<std::uint32_t>(p)})) {
      if (assigned_[q.index()] != kNone) continue;
      Word* d = domain(q.index());
      for (std::size_t w = 0; w < words_; ++w) {
        if ((d[w] & ~adjacent[w]) != 0 && !set_word(q.index(), w, d[w] & adjacent[w])) return false;
      }
    }
    return true;
  }

  /// Unit propagation and the all-different check until nothing changes. False on a failure.
  bool fixpoint(bool at_root = false) {
    for (;;) {
      if (at_root && limits_.past_deadline()) {  // below the root, search() polls per node
        set_up_stopped_ = true;
        return false;
      }
      while (!units_.empty()) {
        const std::size_t q = units_.back();
        units_.pop_back();
        if (assigned_[q] != kNone) continue;
        if (size_[q] == 0) return false;
        const Word* d = domain(q);
        std::size_t w = 0;
        while (d[w] == 0) ++w;
        if (!assign(q, w * 64 + static_cast<std::size_t>(std::countr_zero(d[w])))) return false;
      }
      const std::size_t before = trail_.size();
      if (!all_different()) return false;
      if (trail_.size() == before && units_.empty()) return true;
    }
  }

  bool all_different() {
    scratch_vars_.assign(order_.begin() + static_cast<std::ptrdiff_t>(assigned_count_), order_.end());
    std::sort(scratch_vars_.begin(), scratch_vars_.end(), [this](std::uint32_t a, std::uint32_t b) {
      return size_[a] < size_[b] || (size_[a] == size_[b] && a < b);
    });
    union_.assign(words_, 0);
    hall_.assign(words_, 0);
    bool any_hall = false;
    std::size_t vars = 0;
    for (const std::uint32_t q : scratch_vars_) {
      Word* d = domain(q);
      if (any_hall) {
        for (std::size_t w = 0; w < words_; ++w) {
          if ((d[w] & hall_[w]) != 0 && !set_word(q, w, d[w] & ~hall_[w])) return false;
        }
      }
      std::size_t values = 0;
      for (std::size_t w = 0; w < words_; ++w) {
        union_[w] |= d[w];
        values += static_cast<std::size_t>(std::popcount(union_[w]));
      }
      ++vars;
      if (values < vars) return false;
      if (values == vars) {
        for (std::size_t w = 0; w < words_; ++w) hall_[w] |= union_[w];
        std::fill(union_.begin(), union_.end(), 0);
        vars = 0;
        any_hall = true;
      }
    }
    return true;
  }

  std::size_t choose_variable() const {
    std::size_t best = kNone;
    for (std::size_t i = assigned_count_; i < n_; ++i) {
      const std::size_t q = order_[i];
      if (best == kNone || size_[q] < size_[best] ||
          (size_[q] == size_[best] && sub_.degree(ModuleId{static_cast<std::uint32_t>(q)}) >
                                          sub_.degree(ModuleId{static_cast<std::uint32_t>(best)}))) {
        best = q;
      }
    }
    return best;
  }

  std::vector<std::uint32_t> values_of(std::size_t p) {
    std::vector<std::uint32_t> values;
    values.reserve(size_[p]);
    const Word* d = domain(p);
    for (std::size_t w = 0; w < words_; ++w) {
      for (Word bits = d[w]; bits != 0; bits &= bits - 1) {
        values.push_back(static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits))));
      }
    }
    std::vector<std::pair<double, std::uint32_t>> keyed;
    keyed.reserve(values.size());
    for (const std::uint32_t t : values) {
      const double degree = static_cast<double>(super_.degree(ModuleId{t}));
      keyed.emplace_back(-(degree + (randomise_ ? 2.0 * mrs::uniform_unit(rng_) : 0.0)), t);
    }
    std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t i = 0; i < keyed.size(); ++i) values[i] = keyed[i].second;
    return values;
  }

  bool out_of_limits() {
    if (nodes_ >= limits_.node_limit) return true;
    if ((nodes_ & 31U) == 0 && limits_.past_deadline()) return true;
    return false;
  }

  Run search() {
    if (assigned_count_ == n_) return Run::found;
    const std::size_t p = choose_variable();
    const std::vector<std::uint32_t> values = values_of(p);
    const std::size_t trail_mark = trail_.size();
    const std::size_t assigned_mark = assigned_count_;
    for (const std::uint32_t t : values) {
      ++nodes_;
      if (out_of_limits()) return Run::limit;
      if (assign(p, t) && fixpoint()) {
        const Run r = search();
        if (r != Run::exhausted) return r;
      }
      undo(trail_mark, assigned_mark);
      if (++failures_ > failure_budget_) return Run::restart;
    }
    return Run::exhausted;
  }

  const graph::Design& sub_;
  const graph::Design& super_;
  StageLimits limits_;
  std::size_t n_;
  std::size_t big_n_;
  std::size_t words_;
  std::mt19937_64 rng_;
  bool set_up_stopped_ = false;  // the deadline passed in initial_domains() or the root's fixpoint()
  std::vector<Word> target_adjacency_;
  std::vector<Word> domains_;
  std::vector<std::size_t> size_;
  std::vector<std::uint32_t> assigned_;
  std::vector<std::uint32_t> order_;   // assigned variables first, in assignment order, then the unassigned
  std::vector<std::size_t> position_;  // position of each variable in order_
  std::size_t assigned_count_ = 0;
  std::vector<TrailEntry> trail_;
  std::vector<std::uint32_t> units_;
  std::vector<std::uint32_t> scratch_vars_;
  std::vector<Word> union_;
  std::vector<Word> hall_;
  std::uint64_t nodes_ = 0;
  std::uint64_t failures_ = 0;
  std::uint64_t failure_budget_ = 0;
  bool randomise_ = false;
};

}  // namespace

StageOutcome find_monomorphism(const graph::Design& sub, const graph::Design& super, const StageLimits& limits) {
  if (sub.empty()) {
    StageOutcome out;
    out.stage = Stage::monomorphism;
    out.answer = Answer::yes;
    out.witness = proofs::EmbeddingWitness{};
    return out;
  }
  if (super.module_count() > kMonomorphismMaxSuper) {
    StageOutcome out;
    out.stage = Stage::monomorphism;
    out.note = "the super-design is larger than the monomorphism stage takes (" +
               std::to_string(kMonomorphismMaxSuper) + " modules)";
    return out;
  }
  return Solver(sub, super, limits).solve();
}

}  // namespace mrs::embedding::detail
