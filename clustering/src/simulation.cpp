// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/clustering/simulation.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <utility>

#include "mrs/core/assert.hpp"

namespace mrs::clustering {

namespace {

constexpr std::uint32_t kUnreached = std::numeric_limits<std::uint32_t>::max();

// Every packet goes through here, so per-module and per-phase counts cannot disagree, and a packet over a
// missing link is caught in debug builds.
class Ledger {
 public:
  Ledger(const graph::Design& design, TransitionReport& report, Medium medium)
      : design_(design), report_(report), medium_(medium) {
    const std::size_t n = design.module_count();
    report_.sent.assign(n, 0);
    report_.received.assign(n, 0);
  }
  void send(ModuleId from, ModuleId to, Phase phase, std::uint64_t copies = 1) {
    MRS_ASSERT(design_.has_link(from, to), "packets travel over existing links only");
    report_.sent[from.index()] += copies;
    report_.received[to.index()] += copies;
    report_.sent_by_phase[static_cast<std::size_t>(phase)] += copies;
  }
  // One packet to every neighbour of `from` except `skip` (pass `from` itself to skip nobody).
  void broadcast(ModuleId from, ModuleId skip, Phase phase) {
    multicast(from, phase, [&](ModuleId to) { return to != skip; });
  }
  // One packet to every neighbour `to` of `from` with wanted(to): one packet per link on Medium::links, one
  // transmission in all (each recipient still receives one) on Medium::broadcast.
  template <class Wanted>
  void multicast(ModuleId from, Phase phase, Wanted wanted) {
    if (medium_ == Medium::links) {
      for (const ModuleId to : design_.neighbours(from)) {
        if (wanted(to)) send(from, to, phase);
      }
      return;
    }
    bool any = false;
    for (const ModuleId to : design_.neighbours(from)) {
      if (!wanted(to)) continue;
      ++report_.received[to.index()];
      any = true;
    }
    if (!any) return;
    ++report_.sent[from.index()];
    ++report_.sent_by_phase[static_cast<std::size_t>(phase)];
  }

 private:
  const graph::Design& design_;
  TransitionReport& report_;
  Medium medium_;
};

// BFS from a source; parent = the lowest-rank neighbour one hop closer (the first copy in a synchronous round
// when equally early copies are ordered by label). Stops expanding at depth `limit`. The per-module arrays are
// allocated once and reused across sources: a search stamps the modules it reaches with its own number and
// writes nothing else, so a search costs the size of the ball it explores, never O(n) (neighbour discovery runs
// one per module).
class LocalBfs {
 public:
  explicit LocalBfs(std::size_t n) : stamp_(n, 0), dist_(n, 0), parent_(n) {}

  void run(const graph::Design& design, ModuleId source, const std::vector<std::uint32_t>& rank,
           std::uint32_t limit = kUnreached) {
    if (++current_ == 0) {  // 2^32 searches: start the stamps again
      std::fill(stamp_.begin(), stamp_.end(), 0);
      current_ = 1;
    }
    order_.assign(1, source);
    reach(source, 0, source);
    for (std::size_t head = 0; head < order_.size(); ++head) {
      const ModuleId u = order_[head];
      const std::uint32_t du = dist_[u.index()];
      if (du == limit) continue;
      for (const ModuleId v : design.neighbours(u)) {
        const auto vi = v.index();
        if (stamp_[vi] != current_) {
          reach(v, du + 1, u);
          order_.push_back(v);
        } else if (dist_[vi] == du + 1 && rank[u.index()] < rank[parent_[vi].index()]) {
          parent_[vi] = u;
        }
      }
    }
  }
  /// The modules reached by the last search, in BFS order (parents before children).
  [[nodiscard]] const std::vector<ModuleId>& order() const { return order_; }
  /// Hop distance and parent of a module reached by the last search.
  [[nodiscard]] std::uint32_t dist(ModuleId v) const { return dist_[v.index()]; }
  [[nodiscard]] ModuleId parent(ModuleId v) const { return parent_[v.index()]; }
  /// Parents indexed by module, meaningful for the modules reached by the last search.
  [[nodiscard]] const std::vector<ModuleId>& parents() const { return parent_; }

 private:
  void reach(ModuleId v, std::uint32_t d, ModuleId parent) {
    stamp_[v.index()] = current_;
    dist_[v.index()] = d;
    parent_[v.index()] = parent;
  }
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint32_t> dist_;
  std::vector<ModuleId> parent_;
  std::vector<ModuleId> order_;
  std::uint32_t current_ = 0;
};

bool better_candidate(ModuleId a, ModuleId b, const std::vector<double>& energy,
                      const std::vector<std::uint32_t>& rank) {
  if (energy[a.index()] != energy[b.index()]) return energy[a.index()] > energy[b.index()];
  return rank[a.index()] < rank[b.index()];
}

void finish(const graph::Design& design, const EnergyModel& model, const ModuleState& state, TransitionReport& r) {
  const std::size_t n = design.module_count();
  r.actions.assign(state.actions.begin(), state.actions.end());
  r.energy_before = state.residual_energy;
  r.consumed.assign(n, 0.0);
  r.energy_after.assign(n, 0.0);
  r.total_sent = r.total_received = r.total_actions = 0;
  r.overdraft = 0.0;
  r.depleted_modules = 0;
  for (std::size_t i = 0; i < n; ++i) {
    r.consumed[i] = model.cost(r.sent[i], r.received[i], r.actions[i]);
    const double left = r.energy_before[i] - r.consumed[i];
    r.energy_after[i] = std::max(0.0, left);
    if (left < 0.0) {
      r.overdraft += -left;
      ++r.depleted_modules;
    }
    r.total_sent += r.sent[i];
    r.total_received += r.received[i];
    r.total_actions += r.actions[i];
  }
  r.total_consumed = model.cost(r.total_sent, r.total_received, r.total_actions);
}

// Packets that every module v of a tree sends (or receives) along its tree path to the head, weight(v) of them:
// the link (parent(x), x) carries the total weight of x's subtree. Calls link(x, load) for every link with a
// positive load, so the cost is the tree's size, not the sum of its path lengths. `order` lists the tree's
// modules, parents before children (the head first; the head's own weight is not used); `load` is a per-module
// scratch of zeros, left zero.
template <class Weight, class Link>
void path_loads(const std::vector<ModuleId>& order, const std::vector<ModuleId>& parent,
                std::vector<std::uint64_t>& load, Weight weight, Link link) {
  for (std::size_t k = order.size(); k-- > 1;) {
    const ModuleId x = order[k];
    const std::uint64_t total = load[x.index()] + weight(x);
    load[x.index()] = 0;
    if (total == 0) continue;
    link(x, total);
    load[parent[x.index()].index()] += total;
  }
  if (!order.empty()) load[order.front().index()] = 0;
}

// Commands from the head down each moving module's tree path and acks back: once per module, or once per action.
void commands_and_acks(Ledger& ledger, const std::vector<ModuleId>& order, const std::vector<ModuleId>& parent,
                       const ModuleState& state, Commands commands, std::vector<std::uint64_t>& load) {
  const auto copies = [&](ModuleId v) -> std::uint64_t {
    const std::uint64_t actions = state.actions[v.index()];
    return commands == Commands::per_action || actions == 0 ? actions : 1;
  };
  path_loads(order, parent, load, copies, [&](ModuleId x, std::uint64_t packets) {
    ledger.send(parent[x.index()], x, Phase::command, packets);
    ledger.send(x, parent[x.index()], Phase::ack, packets);
  });
}

}  // namespace

std::string_view protocol_name(Protocol protocol) {
  switch (protocol) {
    case Protocol::run:
      return "RUN";
    case Protocol::vp:
      return "VP";
    case Protocol::centralised:
      return "centralised";
  }
  return "?";
}

std::string_view phase_name(Phase phase) {
  switch (phase) {
    case Phase::neighbour_discovery:
      return "neighbour_discovery";
    case Phase::clique_announcement:
      return "clique_announcement";
    case Phase::root_election:
      return "root_election";
    case Phase::inter_join:
      return "inter_join";
    case Phase::intra_tree:
      return "intra_tree";
    case Phase::report:
      return "report";
    case Phase::summary:
      return "summary";
    case Phase::schedule:
      return "schedule";
    case Phase::command:
      return "command";
    case Phase::ack:
      return "ack";
    case Phase::done:
      return "done";
    case Phase::gradient:
      return "gradient";
    case Phase::request:
      return "request";
    case Phase::root_flood:
      return "root_flood";
  }
  return "?";
}

std::string_view accounting_name(Accounting accounting) {
  return accounting == Accounting::thesis ? "thesis" : "protocol";
}

std::string_view medium_name(Medium medium) { return medium == Medium::broadcast ? "broadcast" : "links"; }

bool is_setup_phase(Phase phase) {
  switch (phase) {
    case Phase::neighbour_discovery:
    case Phase::clique_announcement:
    case Phase::root_election:
    case Phase::inter_join:
    case Phase::intra_tree:
    case Phase::root_flood:
    case Phase::gradient:
      return true;
    default:
      return false;
  }
}

namespace {

// Lower bounds on every module's total hop distance to all others in a connected design, from the triangle
// inequality: d(v, w) >= |d(L, w) - d(L, v)| for a few landmarks L (each next one farthest from the previous), and,
// when every module has a cell, d(v, w) >= the Manhattan distance of their cells (a link joins face-adjacent
// cells). Returns no bounds when the design is not connected.
std::optional<std::vector<std::uint64_t>> total_distance_bounds(const graph::Design& design,
                                                                const std::vector<std::uint32_t>& rank) {
  constexpr int kLandmarks = 4;
  const std::size_t n = design.module_count();
  std::vector<std::uint64_t> bound(n, 0);
  LocalBfs bfs(n);
  ModuleId landmark{0};
  for (int l = 0; l < kLandmarks; ++l) {
    bfs.run(design, landmark, rank);
    if (bfs.order().size() != n) return std::nullopt;
    // Σ_w |d(L, w) - k| for every level k, from the level histogram.
    const std::uint32_t depth = bfs.dist(bfs.order().back());
    std::vector<std::uint64_t> count(depth + 1, 0);
    for (const ModuleId v : bfs.order()) ++count[bfs.dist(v)];
    std::vector<std::uint64_t> at_level(depth + 1, 0);
    std::uint64_t below = 0, below_sum = 0, above_sum = 0;
    for (std::uint32_t k = 0; k <= depth; ++k) above_sum += count[k] * k;
    for (std::uint32_t k = 0; k <= depth; ++k) {
      // below: modules at levels < k; above_sum: Σ levels of modules at levels >= k
      const std::uint64_t above = n - below;
      at_level[k] = (k * below - below_sum) + (above_sum - k * above);
      below += count[k];
      below_sum += count[k] * k;
      above_sum -= count[k] * k;
    }
    for (const ModuleId v : bfs.order()) bound[v.index()] = std::max(bound[v.index()], at_level[bfs.dist(v)]);
    landmark = bfs.order().back();
  }
  if (design.has_cells()) {
    std::vector<std::uint64_t> manhattan(n, 0);
    std::vector<std::pair<long long, std::uint32_t>> axis(n);
    for (int a = 0; a < 3; ++a) {
      for (std::uint32_t i = 0; i < n; ++i) {
        const graph::Cell c = *design.module(ModuleId{i}).cell;
        axis[i] = {a == 0 ? c.x : a == 1 ? c.y : c.z, i};
      }
      std::sort(axis.begin(), axis.end());
      long long total = 0;
      for (const auto& [x, i] : axis) total += x;
      long long before = 0;  // Σ coordinates of the modules sorted before
      for (std::size_t r = 0; r < n; ++r) {
        const auto [x, i] = axis[r];
        const auto lower = static_cast<long long>(r), upper = static_cast<long long>(n - r - 1);
        const long long after = total - before - x;
        manhattan[i] += static_cast<std::uint64_t>((x * lower - before) + (after - x * upper));
        before += x;
      }
    }
    for (std::size_t i = 0; i < n; ++i) bound[i] = std::max(bound[i], manhattan[i]);
  }
  return bound;
}

}  // namespace

// Every module's total distance, but searched in increasing order of a lower bound and each search abandoned once
// its own running bound (the distances found so far, plus one more level for every module not yet settled)
// cannot beat the best so far; the search stops when the next bound cannot. Exact: the same module as trying all.
ModuleId median_module(const graph::Design& design) {
  MRS_ASSERT(!design.empty(), "a median needs modules");
  const auto rank = label_ranks(design);
  const std::size_t n = design.module_count();
  const auto bounds = total_distance_bounds(design, rank);
  const bool prune = bounds.has_value();
  std::vector<ModuleId> candidates = design.ids();
  if (prune) {
    std::sort(candidates.begin(), candidates.end(), [&](ModuleId a, ModuleId b) {
      const auto ba = (*bounds)[a.index()], bb = (*bounds)[b.index()];
      return ba != bb ? ba < bb : rank[a.index()] < rank[b.index()];
    });
  }
  ModuleId best{0};
  std::uint64_t best_total = std::numeric_limits<std::uint64_t>::max();
  // A total of at least `lower` for module s cannot beat the best (ties go to the lower label).
  const auto hopeless = [&](std::uint64_t lower, ModuleId s) {
    return lower > best_total || (lower == best_total && rank[s.index()] > rank[best.index()]);
  };
  std::vector<std::uint32_t> stamp(n, 0);
  std::vector<std::uint32_t> dist(n, 0);
  std::vector<ModuleId> queue;
  queue.reserve(n);
  std::uint32_t search = 0;
  for (const ModuleId s : candidates) {
    if (prune && hopeless((*bounds)[s.index()], s)) break;  // the candidates' bounds only grow from here
    ++search;
    queue.assign(1, s);
    stamp[s.index()] = search;
    dist[s.index()] = 0;
    std::uint64_t total = 0;
    bool abandoned = false;
    std::size_t level_end = 1;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const ModuleId u = queue[head];
      total += dist[u.index()];
      for (const ModuleId v : design.neighbours(u)) {
        if (stamp[v.index()] == search) continue;
        stamp[v.index()] = search;
        dist[v.index()] = dist[u.index()] + 1;
        queue.push_back(v);
      }
      if (prune && head + 1 == level_end) {
        // Levels 0..d are settled; the modules found at d + 1 are there, all others at least at d + 2.
        const std::uint64_t d = dist[u.index()];
        const std::uint64_t next = queue.size() - level_end;
        const std::uint64_t lower = total + next * (d + 1) + (n - queue.size()) * (d + 2);
        if (hopeless(lower, s)) {
          abandoned = true;
          break;
        }
        level_end = queue.size();
      }
    }
    if (abandoned) continue;
    if (total < best_total || (total == best_total && rank[s.index()] < rank[best.index()])) {
      best = s;
      best_total = total;
    }
  }
  return best;
}

namespace {

using Ranks = std::vector<std::uint32_t>;

// neighbour_discovery: a beacon with TTL n-1 per origin.
void neighbour_discovery(Ledger& ledger, const graph::Design& design, const RunParams& params, const Ranks& rank) {
  const std::size_t n = design.module_count();
  if (params.hops >= 2) {
    const auto forward_limit = static_cast<std::uint32_t>(params.hops - 2);
    LocalBfs bfs(n);
    for (const ModuleId origin : design.ids()) {
      bfs.run(design, origin, rank, forward_limit + 1);
      for (const ModuleId u : bfs.order()) {
        if (bfs.dist(u) > forward_limit) continue;
        ledger.broadcast(u, u == origin ? origin : bfs.parent(u), Phase::neighbour_discovery);
      }
    }
  }
}

// clique_announcement: cliques announce; others forward their nearest clique's announcement once.
void clique_announcement(Ledger& ledger, const graph::Design& design, const RunResult& result,
                         const std::vector<bool>& is_clique, const Ranks& rank) {
  for (const ModuleId v : design.ids()) {
    if (is_clique[v.index()]) {
      ledger.broadcast(v, v, Phase::clique_announcement);
      continue;
    }
    ModuleId parent = v;
    for (const ModuleId u : design.neighbours(v)) {
      if (result.hops_to_clique[u.index()] + 1 != result.hops_to_clique[v.index()] ||
          result.cluster_of[u.index()] != result.cluster_of[v.index()]) {
        continue;
      }
      if (parent == v || rank[u.index()] < rank[parent.index()]) parent = u;
    }
    MRS_ASSERT(parent != v, "a module's nearest clique is reached through a neighbour of the same cluster");
    ledger.broadcast(v, parent, Phase::clique_announcement);
  }
}

// root_election: synchronous flooding of the best (energy, label) candidate seen so far.
void root_election(Ledger& ledger, const graph::Design& design, const RunResult& result, const ModuleState& state,
                   const Ranks& rank) {
  const std::size_t n = design.module_count();
  constexpr std::uint32_t kNone = kUnreached;
  std::vector<std::uint32_t> best(n, kNone);
  std::vector<ModuleId> from(n);
  std::vector<std::uint32_t> changed_in_round(n, kNone);
  std::vector<ModuleId> active;
  for (const ModuleId q : result.cliques) {
    best[q.index()] = q.value;
    from[q.index()] = q;
    active.push_back(q);
  }
  struct Delivery {
    ModuleId to;
    std::uint32_t candidate;
    ModuleId sender;
  };
  std::vector<Delivery> inbox;
  for (std::uint32_t round = 0; !active.empty(); ++round) {
    inbox.clear();
    for (const ModuleId u : active) {
      ledger.broadcast(u, from[u.index()], Phase::root_election);
      for (const ModuleId w : design.neighbours(u)) {
        if (w != from[u.index()]) inbox.push_back({w, best[u.index()], u});
      }
    }
    active.clear();
    for (const Delivery& d : inbox) {
      const auto wi = d.to.index();
      const ModuleId cand{d.candidate};
      const bool improves =
          best[wi] == kNone || better_candidate(cand, ModuleId{best[wi]}, state.residual_energy, rank);
      const bool earlier_sender =
          best[wi] == d.candidate && changed_in_round[wi] == round && rank[d.sender.index()] < rank[from[wi].index()];
      if (improves || earlier_sender) {
        if (changed_in_round[wi] != round) active.push_back(d.to);
        best[wi] = d.candidate;
        from[wi] = d.sender;
        changed_in_round[wi] = round;
      }
    }
  }
  for (const ModuleId v : design.ids()) {
    MRS_ASSERT(best[v.index()] == result.inter_tree.root.value, "the flood elects the inter-tree root");
    MRS_ASSERT(!result.on_inter_tree[v.index()] || v == result.inter_tree.root ||
                   from[v.index()] == result.inter_parent[v.index()],
               "the root's flood is the unit-cost Dijkstra tree");
  }
}

// root_flood (thesis accounting): the structure is computed from the configuration; the inter-cluster root
// floods once so that every module learns the transition has begun (each sends it once, to all but its parent).
void root_flood(Ledger& ledger, const graph::Design& design, const RunResult& result, const Ranks& rank) {
  const std::size_t n = design.module_count();
  LocalBfs bfs(n);
  bfs.run(design, result.inter_tree.root, rank);
  for (const ModuleId u : bfs.order()) {
    ledger.broadcast(u, u == result.inter_tree.root ? u : bfs.parent(u), Phase::root_flood);
  }
}

// The trees joined (inter_join, intra_tree) and the transition coordinated over them (report, summary, schedule,
// commands and acknowledgements, done).
void join_and_coordinate(Ledger& ledger, const graph::Design& design, const RunResult& result,
                         const std::vector<bool>& is_clique, bool protocol, const ModuleState& state,
                         Commands commands) {
  const std::size_t n = design.module_count();
  // inter_join: members other than the root join their parent once.
  for (const ModuleId v : design.ids()) {
    if (result.on_inter_tree[v.index()] && v != result.inter_tree.root) {
      ledger.send(v, result.inter_parent[v.index()], Phase::inter_join);
    }
  }

  // intra_tree: each module announces its final Et to in-cluster neighbours but its parent; non-cliques attach.
  // Thesis accounting: the attaches only (Et comes from the configuration and the energies).
  for (const ModuleId v : design.ids()) {
    const ModuleId parent = result.intra_parent[v.index()];
    if (protocol) {
      ledger.multicast(v, Phase::intra_tree, [&](ModuleId w) {
        return w != parent && result.cluster_of[w.index()] == result.cluster_of[v.index()];
      });
    }
    if (!is_clique[v.index()]) ledger.send(v, parent, Phase::intra_tree);
  }

  // Coordination.
  for (const ModuleId v : design.ids()) {
    if (!is_clique[v.index()]) ledger.send(v, result.intra_parent[v.index()], Phase::report);
  }
  for (const ModuleId v : design.ids()) {
    if (!result.on_inter_tree[v.index()] || v == result.inter_tree.root) continue;
    const ModuleId parent = result.inter_parent[v.index()];
    ledger.send(v, parent, Phase::summary);
    ledger.send(parent, v, Phase::schedule);
  }
  {
    std::vector<std::uint64_t> load(n, 0);
    for (const Tree& tree : result.intra_trees) {
      commands_and_acks(ledger, tree.members, result.intra_parent, state, commands, load);
    }
  }
  for (const ModuleId v : design.ids()) {
    if (result.on_inter_tree[v.index()] && v != result.inter_tree.root) {
      ledger.send(v, result.inter_parent[v.index()], Phase::done);
    }
  }
}

}  // namespace

TransitionReport simulate_run(const graph::Design& design, const RunParams& params, const ModuleState& state,
                              RunResult* structure, Commands commands) {
  RunResult result = run(design, params, state);  // validates
  const auto rank = label_ranks(design);
  const std::size_t n = design.module_count();
  TransitionReport report;
  report.protocol = Protocol::run;
  report.sink = result.inter_tree.root;
  Ledger ledger(design, report, params.energy.medium);
  const bool protocol = params.energy.accounting == Accounting::protocol;
  std::vector<bool> is_clique(n, false);
  for (const ModuleId q : result.cliques) is_clique[q.index()] = true;

  if (protocol) {
    neighbour_discovery(ledger, design, params, rank);
    clique_announcement(ledger, design, result, is_clique, rank);
    root_election(ledger, design, result, state, rank);
  } else {
    root_flood(ledger, design, result, rank);
  }
  join_and_coordinate(ledger, design, result, is_clique, protocol, state, commands);

  finish(design, params.energy, state, report);
  if (structure != nullptr) *structure = std::move(result);
  return report;
}

namespace {

TransitionReport simulate_sink_protocol(const graph::Design& design, const EnergyModel& model, const ModuleState& state,
                                        Protocol protocol, Commands commands) {
  RunParams params;
  params.energy = model;
  validate(design, params, state);
  const auto rank = label_ranks(design);
  TransitionReport report;
  report.protocol = protocol;
  report.sink = median_module(design);
  Ledger ledger(design, report, model.medium);
  const ModuleId sink = report.sink;
  // VP's neighbour discovery (protocol accounting): one hello from every module to its neighbours.
  if (protocol == Protocol::vp && model.accounting == Accounting::protocol) {
    for (const ModuleId v : design.ids()) ledger.broadcast(v, v, Phase::neighbour_discovery);
  }
  // The shortest-path tree from the sink: the centralised planner's unicast routes, and VP's gradient (a
  // module's next hop up the gradient is its lowest-label neighbour one hop closer to the sink).
  LocalBfs t(design.module_count());
  t.run(design, sink, rank);
  const std::vector<ModuleId>& parent = t.parents();
  std::vector<std::uint64_t> load(design.module_count(), 0);
  if (protocol == Protocol::vp) {
    for (const ModuleId v : t.order()) ledger.broadcast(v, v == sink ? sink : parent[v.index()], Phase::gradient);
    // Each moving module's request climbs the gradient to the sink.
    const auto moving = [&](ModuleId v) -> std::uint64_t { return state.actions[v.index()] == 0 ? 0 : 1; };
    path_loads(t.order(), parent, load, moving,
               [&](ModuleId x, std::uint64_t packets) { ledger.send(x, parent[x.index()], Phase::request, packets); });
  }
  commands_and_acks(ledger, t.order(), parent, state, commands, load);
  finish(design, model, state, report);
  return report;
}

}  // namespace

TransitionReport simulate_vp(const graph::Design& design, const EnergyModel& model, const ModuleState& state,
                             Commands commands) {
  return simulate_sink_protocol(design, model, state, Protocol::vp, commands);
}

TransitionReport simulate_centralised(const graph::Design& design, const EnergyModel& model, const ModuleState& state,
                                      Commands commands) {
  return simulate_sink_protocol(design, model, state, Protocol::centralised, commands);
}

}  // namespace mrs::clustering
