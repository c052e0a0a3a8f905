#include "mrs/clustering/simulation.hpp"

#include <algorithm>
#include <limits>

#include "mrs/core/assert.hpp"

namespace mrs::clustering {

namespace {

constexpr std::uint32_t kUnreached = std::numeric_limits<std::uint32_t>::max();

// Every packet goes through here, so per-module and per-phase counts cannot disagree, and a packet over a
// missing link is caught in debug builds.
class Ledger {
public:
  Ledger(const graph::Design& design, TransitionReport& report) : design_(design), report_(report) {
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
    for (const ModuleId to : design_.neighbours(from)) {
      if (to != skip) send(from, to, phase);
    }
  }

private:
  const graph::Design& design_;
  TransitionReport& report_;
};

// BFS from `source`; parent = the lowest-rank neighbour one hop closer (the first copy in a synchronous round
// when equally early copies are ordered by label). Stops expanding at depth `limit`.
struct BfsTree {
  std::vector<std::uint32_t> dist;
  std::vector<ModuleId> parent;
  std::vector<ModuleId> order;
};

BfsTree bfs_tree(const graph::Design& design, ModuleId source, const std::vector<std::uint32_t>& rank,
                 std::uint32_t limit = kUnreached) {
  BfsTree t;
  t.dist.assign(design.module_count(), kUnreached);
  t.parent.assign(design.module_count(), source);
  t.dist[source.index()] = 0;
  t.order.push_back(source);
  for (std::size_t head = 0; head < t.order.size(); ++head) {
    const ModuleId u = t.order[head];
    if (t.dist[u.index()] == limit) continue;
    for (const ModuleId v : design.neighbours(u)) {
      const auto vi = v.index();
      if (t.dist[vi] == kUnreached) {
        t.dist[vi] = t.dist[u.index()] + 1;
        t.parent[vi] = u;
        t.order.push_back(v);
      } else if (t.dist[vi] == t.dist[u.index()] + 1 && rank[u.index()] < rank[t.parent[vi].index()]) {
        t.parent[vi] = u;
      }
    }
  }
  return t;
}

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

// Commands from `head` down a tree path to `v` and acks back: once, or once per action of v.
void command_and_ack(Ledger& ledger, ModuleId v, ModuleId head, const std::vector<ModuleId>& parent,
                     std::uint64_t actions, Commands commands) {
  if (actions == 0) return;
  const std::uint64_t copies = commands == Commands::per_action ? actions : 1;
  for (ModuleId x = v; x != head; x = parent[x.index()]) {
    ledger.send(parent[x.index()], x, Phase::command, copies);
    ledger.send(x, parent[x.index()], Phase::ack, copies);
  }
}

}  // namespace

std::string_view protocol_name(Protocol protocol) {
  switch (protocol) {
    case Protocol::run: return "RUN";
    case Protocol::vp: return "VP";
    case Protocol::centralised: return "centralised";
  }
  return "?";
}

std::string_view phase_name(Phase phase) {
  switch (phase) {
    case Phase::neighbour_discovery: return "neighbour_discovery";
    case Phase::clique_announcement: return "clique_announcement";
    case Phase::root_election: return "root_election";
    case Phase::inter_join: return "inter_join";
    case Phase::intra_tree: return "intra_tree";
    case Phase::report: return "report";
    case Phase::summary: return "summary";
    case Phase::schedule: return "schedule";
    case Phase::command: return "command";
    case Phase::ack: return "ack";
    case Phase::done: return "done";
    case Phase::gradient: return "gradient";
    case Phase::request: return "request";
  }
  return "?";
}

bool is_setup_phase(Phase phase) {
  switch (phase) {
    case Phase::neighbour_discovery:
    case Phase::clique_announcement:
    case Phase::root_election:
    case Phase::inter_join:
    case Phase::intra_tree:
    case Phase::gradient: return true;
    default: return false;
  }
}

ModuleId median_module(const graph::Design& design) {
  MRS_ASSERT(!design.empty(), "a median needs modules");
  const auto rank = label_ranks(design);
  ModuleId best{0};
  std::uint64_t best_total = std::numeric_limits<std::uint64_t>::max();
  std::vector<std::uint32_t> dist(design.module_count());
  std::vector<ModuleId> queue;
  for (const ModuleId s : design.ids()) {
    std::fill(dist.begin(), dist.end(), kUnreached);
    queue.assign(1, s);
    dist[s.index()] = 0;
    std::uint64_t total = 0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const ModuleId u = queue[head];
      total += dist[u.index()];
      for (const ModuleId v : design.neighbours(u)) {
        if (dist[v.index()] != kUnreached) continue;
        dist[v.index()] = dist[u.index()] + 1;
        queue.push_back(v);
      }
    }
    if (total < best_total || (total == best_total && rank[s.index()] < rank[best.index()])) {
      best = s;
      best_total = total;
    }
  }
  return best;
}

TransitionReport simulate_run(const graph::Design& design, const RunParams& params, const ModuleState& state,
                              RunResult* structure, Commands commands) {
  RunResult result = run(design, params, state);  // validates
  const auto rank = label_ranks(design);
  const std::size_t n = design.module_count();
  TransitionReport report;
  report.protocol = Protocol::run;
  report.sink = result.inter_tree.root;
  Ledger ledger(design, report);

  // neighbour_discovery: a beacon with TTL n-1 per origin.
  if (params.hops >= 2) {
    const auto forward_limit = static_cast<std::uint32_t>(params.hops - 2);
    for (const ModuleId origin : design.ids()) {
      const BfsTree t = bfs_tree(design, origin, rank, forward_limit + 1);
      for (const ModuleId u : t.order) {
        if (t.dist[u.index()] > forward_limit) continue;
        ledger.broadcast(u, u == origin ? origin : t.parent[u.index()], Phase::neighbour_discovery);
      }
    }
  }

  // clique_announcement: cliques announce; others forward their nearest clique's announcement once.
  std::vector<bool> is_clique(n, false);
  for (const ModuleId q : result.cliques) is_clique[q.index()] = true;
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

  // root_election: synchronous flooding of the best (energy, label) candidate seen so far.
  {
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
        for (const ModuleId w : design.neighbours(u)) {
          if (w == from[u.index()]) continue;
          ledger.send(u, w, Phase::root_election);
          inbox.push_back({w, best[u.index()], u});
        }
      }
      active.clear();
      for (const Delivery& d : inbox) {
        const auto wi = d.to.index();
        const ModuleId cand{d.candidate};
        const bool improves =
            best[wi] == kNone || better_candidate(cand, ModuleId{best[wi]}, state.residual_energy, rank);
        const bool earlier_sender = best[wi] == d.candidate && changed_in_round[wi] == round &&
                                    rank[d.sender.index()] < rank[from[wi].index()];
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

  // inter_join: members other than the root join their parent once.
  for (const ModuleId v : design.ids()) {
    if (result.on_inter_tree[v.index()] && v != result.inter_tree.root) {
      ledger.send(v, result.inter_parent[v.index()], Phase::inter_join);
    }
  }

  // intra_tree: each module announces its final Et to in-cluster neighbours but its parent; non-cliques attach.
  for (const ModuleId v : design.ids()) {
    const ModuleId parent = result.intra_parent[v.index()];
    for (const ModuleId w : design.neighbours(v)) {
      if (w != parent && result.cluster_of[w.index()] == result.cluster_of[v.index()]) {
        ledger.send(v, w, Phase::intra_tree);
      }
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
  for (const ModuleId v : design.ids()) {
    const ModuleId head = result.cliques[result.cluster_of[v.index()]];
    command_and_ack(ledger, v, head, result.intra_parent, state.actions[v.index()], commands);
  }
  for (const ModuleId v : design.ids()) {
    if (result.on_inter_tree[v.index()] && v != result.inter_tree.root) {
      ledger.send(v, result.inter_parent[v.index()], Phase::done);
    }
  }

  finish(design, params.energy, state, report);
  if (structure != nullptr) *structure = std::move(result);
  return report;
}

namespace {

TransitionReport simulate_sink_protocol(const graph::Design& design, const EnergyModel& model,
                                        const ModuleState& state, Protocol protocol, Commands commands) {
  RunParams params;
  params.energy = model;
  validate(design, params, state);
  const auto rank = label_ranks(design);
  TransitionReport report;
  report.protocol = protocol;
  report.sink = median_module(design);
  Ledger ledger(design, report);
  const ModuleId sink = report.sink;
  // The shortest-path tree from the sink: the centralised planner's unicast routes, and VP's gradient (a
  // module's next hop up the gradient is its lowest-label neighbour one hop closer to the sink).
  const BfsTree t = bfs_tree(design, sink, rank);
  if (protocol == Protocol::vp) {
    for (const ModuleId v : t.order) ledger.broadcast(v, v == sink ? sink : t.parent[v.index()], Phase::gradient);
    for (const ModuleId v : design.ids()) {
      if (v == sink || state.actions[v.index()] == 0) continue;
      for (ModuleId x = v; x != sink; x = t.parent[x.index()]) ledger.send(x, t.parent[x.index()], Phase::request);
    }
  }
  for (const ModuleId v : design.ids()) command_and_ack(ledger, v, sink, t.parent, state.actions[v.index()], commands);
  finish(design, model, state, report);
  return report;
}

}  // namespace

TransitionReport simulate_vp(const graph::Design& design, const EnergyModel& model, const ModuleState& state,
                             Commands commands) {
  return simulate_sink_protocol(design, model, state, Protocol::vp, commands);
}

TransitionReport simulate_centralised(const graph::Design& design, const EnergyModel& model,
                                      const ModuleState& state, Commands commands) {
  return simulate_sink_protocol(design, model, state, Protocol::centralised, commands);
}

}  // namespace mrs::clustering
