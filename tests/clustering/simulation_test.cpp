// SPDX-License-Identifier: BSD-3-Clause
// The message-level simulation: hand-counted packets, the energy ledger, relabelling and the scenario runner.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>

#include "instances.hpp"
#include "mrs/clustering/scenario.hpp"
#include "mrs/clustering/simulation.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/test_support/design_generators.hpp"

namespace {

using mrs::clustering::ModuleState;
using mrs::clustering::Phase;
using mrs::clustering::RunParams;
using mrs::clustering::TransitionReport;
using mrs::graph::ModuleId;

std::uint64_t phase(const TransitionReport& r, Phase p) { return r.sent_by_phase[static_cast<std::size_t>(p)]; }

TEST(Simulation, CentralisedUnicastsEveryMoveFromTheMedianAndBack) {
  const auto chain = mrs::graph::chain(5);  // 0-1-2-3-4: the median is 2
  ModuleState state{std::vector<double>(5, 10.0), {1, 0, 0, 0, 2}, {}};
  const auto r = mrs::clustering::simulate_centralised(chain, {}, state, mrs::clustering::Commands::per_action);
  EXPECT_EQ(r.sink, ModuleId{2});
  // Module 0: one move, 2 hops each way; module 4: two moves, 2 hops each way.
  EXPECT_EQ(phase(r, Phase::command), 6U);
  EXPECT_EQ(phase(r, Phase::ack), 6U);
  EXPECT_EQ(r.total_sent, 12U);
  EXPECT_EQ(r.sent, (std::vector<std::uint64_t>{1, 2, 3, 4, 2}));
  EXPECT_EQ(r.received, (std::vector<std::uint64_t>{1, 2, 3, 4, 2}));
  EXPECT_EQ(r.consumed[2], 0.2 * 3);
  EXPECT_EQ(r.consumed[4], 0.2 * 2 + 0.8 * 2);
}

TEST(Simulation, VpAddsTheGradientFloodAndOneRequestPerMovingModule) {
  const auto chain = mrs::graph::chain(5);
  ModuleState state{std::vector<double>(5, 10.0), {1, 0, 0, 0, 2}, {}};
  const auto r = mrs::clustering::simulate_vp(chain, {}, state, mrs::clustering::Commands::per_action);
  EXPECT_EQ(phase(r, Phase::neighbour_discovery), 8U);  // protocol accounting: one hello per module per neighbour
  EXPECT_EQ(phase(r, Phase::gradient), 4U);             // every module forwards once, to all neighbours but its parent
  EXPECT_EQ(phase(r, Phase::request), 4U);              // modules 0 and 4, 2 hops each
  EXPECT_EQ(phase(r, Phase::command), 6U);
  EXPECT_EQ(phase(r, Phase::ack), 6U);
  EXPECT_EQ(r.total_sent, 28U);
  // One command with the whole move list and one ack per moving module instead: modules 0 and 4, 2 hops each.
  const auto batched = mrs::clustering::simulate_vp(chain, {}, state, mrs::clustering::Commands::per_module);
  EXPECT_EQ(phase(batched, Phase::command), 4U);
  EXPECT_EQ(phase(batched, Phase::ack), 4U);
  EXPECT_EQ(batched.total_sent, 24U);
}

TEST(Simulation, RunCountsEveryPhaseOnAChain) {
  // Chain 0-1-2-3-4, n = 2 (|M_i| = degree), N = 2, T = 6: cliques 1, 2, 3 (A = 0 there).
  const auto chain = mrs::graph::chain(5);
  RunParams params;
  params.hops = 2;
  params.neighbour_threshold = 2;
  ModuleState state{{10, 10, 12, 10, 10}, {3, 0, 0, 0, 1}, {}};
  mrs::clustering::RunResult s;
  const auto r = mrs::clustering::simulate_run(chain, params, state, &s, mrs::clustering::Commands::per_action);
  ASSERT_EQ(s.cliques, (std::vector<ModuleId>{ModuleId{1}, ModuleId{2}, ModuleId{3}}));
  EXPECT_EQ(r.sink, ModuleId{2});                       // most energy
  EXPECT_EQ(phase(r, Phase::neighbour_discovery), 8U);  // TTL 1: every module beacons its neighbours (sum of degrees)
  EXPECT_EQ(phase(r, Phase::clique_announcement), 6U);  // cliques: 2+2+2; modules 0 and 4: degree 1 minus parent
  // Root election: round 0, the cliques send 6 packets; 1 and 3 adopt 2 (better) and forward to 0 and 4 (not
  // back to 2); 0 and 4 adopt 1 and 3 in round 0 and then 2 in round 1, forwarding nothing (no other neighbour).
  EXPECT_EQ(phase(r, Phase::root_election), 8U);
  EXPECT_EQ(phase(r, Phase::inter_join), 2U);
  // Cliques 1 and 3 announce Et to 0 and 4, which attach back; clique 2 has no in-cluster neighbour.
  EXPECT_EQ(phase(r, Phase::intra_tree), 4U);
  EXPECT_EQ(phase(r, Phase::report), 2U);
  EXPECT_EQ(phase(r, Phase::summary), 2U);
  EXPECT_EQ(phase(r, Phase::schedule), 2U);
  EXPECT_EQ(phase(r, Phase::command), 4U);  // 3 moves of 0 (1 hop from clique 1), 1 of 4
  EXPECT_EQ(phase(r, Phase::ack), 4U);
  EXPECT_EQ(phase(r, Phase::done), 2U);
  EXPECT_EQ(r.total_sent, 44U);
}

mrs::clustering::EnergyModel model_of(mrs::clustering::Accounting a, mrs::clustering::Medium m) {
  mrs::clustering::EnergyModel model;
  model.accounting = a;
  model.medium = m;
  return model;
}
using mrs::clustering::Accounting;
using mrs::clustering::Medium;

TEST(PacketAccounting, RunOnAChainUnderEachAccountingAndMedium) {
  // The chain of RunCountsEveryPhaseOnAChain: 0-1-2-3-4, n = 2, N = 2, cliques 1, 2, 3, inter root 2, clusters
  // {0,1}, {2}, {3,4}; modules 0 and 4 move (3 and 1 actions), one command and one ack per action.
  const auto chain = mrs::graph::chain(5);
  RunParams params;
  params.hops = 2;
  params.neighbour_threshold = 2;
  ModuleState state{{10, 10, 12, 10, 10}, {3, 0, 0, 0, 1}, {}};
  const auto sim = [&](Accounting a, Medium m) {
    params.energy = model_of(a, m);
    return mrs::clustering::simulate_run(chain, params, state, nullptr, mrs::clustering::Commands::per_action);
  };
  // Traffic common to every mode (all unicasts): joins 2, reports 2, summaries 2, schedules 2, commands 4, acks 4,
  // dones 2 = 18.
  const auto expect_traffic = [](const TransitionReport& r) {
    EXPECT_EQ(phase(r, Phase::inter_join), 2U);
    EXPECT_EQ(phase(r, Phase::report), 2U);
    EXPECT_EQ(phase(r, Phase::summary), 2U);
    EXPECT_EQ(phase(r, Phase::schedule), 2U);
    EXPECT_EQ(phase(r, Phase::command), 4U);
    EXPECT_EQ(phase(r, Phase::ack), 4U);
    EXPECT_EQ(phase(r, Phase::done), 2U);
  };
  {
    // Thesis accounting, links: root 2 floods to 1 and 3, which forward to 0 and 4 (2 + 1 + 1 = 4); attaches of 0
    // and 4 (2); no discovery, announcement, election or Et announcement.
    const auto r = sim(Accounting::thesis, Medium::links);
    expect_traffic(r);
    EXPECT_EQ(phase(r, Phase::root_flood), 4U);
    EXPECT_EQ(phase(r, Phase::intra_tree), 2U);
    EXPECT_EQ(phase(r, Phase::neighbour_discovery), 0U);
    EXPECT_EQ(phase(r, Phase::clique_announcement), 0U);
    EXPECT_EQ(phase(r, Phase::root_election), 0U);
    EXPECT_EQ(r.total_sent, 4U + 2U + 18U);
    // 0: attach, report, 3 acks; 1: flood, join, summary, done, 3 commands; 2: flood ×2, schedule ×2;
    // 3: flood, join, summary, done, 1 command; 4: attach, report, 1 ack.
    EXPECT_EQ(r.sent, (std::vector<std::uint64_t>{5, 7, 4, 5, 3}));
  }
  {
    // Thesis accounting, broadcast: the flood is three transmissions (by 2, 1 and 3).
    const auto r = sim(Accounting::thesis, Medium::broadcast);
    expect_traffic(r);
    EXPECT_EQ(phase(r, Phase::root_flood), 3U);
    EXPECT_EQ(r.total_sent, 3U + 2U + 18U);
    EXPECT_EQ(r.total_received, 4U + 2U + 18U);  // each neighbour still hears the flood once
  }
  {
    // Protocol accounting, broadcast: discovery 5 (one beacon per module); announcements 3 (the cliques; 0 and 4
    // have no neighbour but their parent); election: round 0 three cliques, round 1 modules 1 and 3 forward 2's
    // candidate (5); Et announcements 1→0 and 3→4 plus two attaches (4).
    const auto r = sim(Accounting::protocol, Medium::broadcast);
    expect_traffic(r);
    EXPECT_EQ(phase(r, Phase::neighbour_discovery), 5U);
    EXPECT_EQ(phase(r, Phase::clique_announcement), 3U);
    EXPECT_EQ(phase(r, Phase::root_election), 5U);
    EXPECT_EQ(phase(r, Phase::intra_tree), 4U);
    EXPECT_EQ(phase(r, Phase::root_flood), 0U);
    EXPECT_EQ(r.total_sent, 5U + 3U + 5U + 4U + 18U);
  }
  // Protocol accounting, links: today's numbers (RunCountsEveryPhaseOnAChain).
  EXPECT_EQ(sim(Accounting::protocol, Medium::links).total_sent, 44U);
}

TEST(PacketAccounting, VpAndCentralisedOnAChainUnderEachAccountingAndMedium) {
  const auto chain = mrs::graph::chain(5);  // sink 2; modules 0 (1 action) and 4 (2 actions) move
  ModuleState state{std::vector<double>(5, 10.0), {1, 0, 0, 0, 2}, {}};
  const auto vp = [&](Accounting a, Medium m) {
    return mrs::clustering::simulate_vp(chain, model_of(a, m), state, mrs::clustering::Commands::per_action);
  };
  // requests 4, commands 6, acks 6 = 16 in every mode; gradient 4 on links, 3 transmissions on broadcast
  // (by 2, 1 and 3); neighbour discovery in protocol accounting only: 8 on links, 5 on broadcast.
  EXPECT_EQ(vp(Accounting::protocol, Medium::links).total_sent, 8U + 4U + 16U);
  EXPECT_EQ(vp(Accounting::protocol, Medium::broadcast).total_sent, 5U + 3U + 16U);
  EXPECT_EQ(vp(Accounting::thesis, Medium::links).total_sent, 4U + 16U);
  EXPECT_EQ(vp(Accounting::thesis, Medium::broadcast).total_sent, 3U + 16U);
  EXPECT_EQ(phase(vp(Accounting::thesis, Medium::links), Phase::neighbour_discovery), 0U);
  // The centralised planner has no setup and only unicasts: 12 in every mode.
  for (const auto a : {Accounting::protocol, Accounting::thesis}) {
    for (const auto m : {Medium::links, Medium::broadcast}) {
      EXPECT_EQ(
          mrs::clustering::simulate_centralised(chain, model_of(a, m), state, mrs::clustering::Commands::per_action)
              .total_sent,
          12U);
    }
  }
}

// Every mode: consumed = 0.2·packets sent + 0.8·actions exactly, and each packet sent reaches at least one module
// (exactly one on links).
void expect_mode_ledger(const TransitionReport& r, const ModuleState& state, const mrs::clustering::EnergyModel& m) {
  std::uint64_t by_phase = 0;
  for (auto count : r.sent_by_phase) by_phase += count;
  RC_ASSERT(by_phase == r.total_sent);
  if (m.medium == Medium::links) RC_ASSERT(r.total_sent == r.total_received);
  RC_ASSERT(r.total_received >= r.total_sent);
  for (std::size_t i = 0; i < r.sent.size(); ++i) {
    RC_ASSERT(r.consumed[i] == 0.2 * static_cast<double>(r.sent[i]) + 0.8 * static_cast<double>(state.actions[i]));
    RC_ASSERT(r.energy_after[i] <= r.energy_before[i]);
  }
  RC_ASSERT(r.total_consumed == 0.2 * static_cast<double>(r.total_sent) + 0.8 * static_cast<double>(r.total_actions));
}

RC_GTEST_PROP(PacketAccountingProperties, ThesisSendsNoMoreThanProtocolAndBroadcastNoMoreThanLinks, ()) {
  const auto in = *mrs::clustering::testing::arbitrary_instance(40);
  const auto commands = *rc::gen::element(mrs::clustering::Commands::per_module, mrs::clustering::Commands::per_action);
  std::map<std::pair<int, int>, std::array<TransitionReport, 3>> by_mode;
  for (const auto a : {Accounting::protocol, Accounting::thesis}) {
    for (const auto m : {Medium::links, Medium::broadcast}) {
      RunParams params = in.params;
      params.energy = model_of(a, m);
      auto run = mrs::clustering::simulate_run(in.design, params, in.state, nullptr, commands);
      auto vp = mrs::clustering::simulate_vp(in.design, params.energy, in.state, commands);
      auto c = mrs::clustering::simulate_centralised(in.design, params.energy, in.state, commands);
      for (const auto* r : {&run, &vp, &c}) expect_mode_ledger(*r, in.state, params.energy);
      by_mode[{static_cast<int>(a), static_cast<int>(m)}] = {run, vp, c};
    }
  }
  const auto total = [&](Accounting a, Medium m, std::size_t p) {
    return by_mode.at({static_cast<int>(a), static_cast<int>(m)})[p].total_sent;
  };
  for (std::size_t p = 0; p < 3; ++p) {
    for (const auto m : {Medium::links, Medium::broadcast}) {
      RC_ASSERT(total(Accounting::thesis, m, p) <= total(Accounting::protocol, m, p));
    }
    for (const auto a : {Accounting::protocol, Accounting::thesis}) {
      RC_ASSERT(total(a, Medium::broadcast, p) <= total(a, Medium::links, p));
    }
    // Only the setup differs between the modes: the coordination traffic is the same.
    RC_ASSERT(by_mode.at({0, 0})[p].sent_by_phase[static_cast<std::size_t>(Phase::command)] ==
              by_mode.at({1, 1})[p].sent_by_phase[static_cast<std::size_t>(Phase::command)]);
  }
  // The centralised planner has no setup: every mode sends the same.
  RC_ASSERT(total(Accounting::thesis, Medium::broadcast, 2) == total(Accounting::protocol, Medium::links, 2));
}

void expect_ledger_exact(const TransitionReport& r, const ModuleState& state, const mrs::clustering::EnergyModel& m) {
  std::uint64_t by_phase = 0;
  for (auto count : r.sent_by_phase) by_phase += count;
  RC_ASSERT(by_phase == r.total_sent);
  RC_ASSERT(r.total_sent == r.total_received);  // every packet has one receiver
  RC_ASSERT(std::accumulate(r.sent.begin(), r.sent.end(), std::uint64_t{0}) == r.total_sent);
  for (std::size_t i = 0; i < r.sent.size(); ++i) {
    RC_ASSERT(r.actions[i] == state.actions[i]);
    RC_ASSERT(r.energy_before[i] == state.residual_energy[i]);
    // Exactly the cost model, from integer counts:
    RC_ASSERT(r.consumed[i] == m.packet_sent * static_cast<double>(r.sent[i]) +
                                   m.packet_received * static_cast<double>(r.received[i]) +
                                   m.action * static_cast<double>(r.actions[i]));
    RC_ASSERT(r.energy_after[i] <= r.energy_before[i]);  // residual energy never rises
    RC_ASSERT(r.energy_after[i] == std::max(0.0, r.energy_before[i] - r.consumed[i]));
  }
  RC_ASSERT(r.total_consumed == m.packet_sent * static_cast<double>(r.total_sent) +
                                    m.packet_received * static_cast<double>(r.total_received) +
                                    m.action * static_cast<double>(r.total_actions));
}

RC_GTEST_PROP(SimulationProperties, EnergyIsChargedExactlyByTheCostModelAndNeverRises, ()) {
  const auto in = *mrs::clustering::testing::arbitrary_instance(40);
  const auto commands = *rc::gen::element(mrs::clustering::Commands::per_module, mrs::clustering::Commands::per_action);
  expect_ledger_exact(mrs::clustering::simulate_run(in.design, in.params, in.state, nullptr, commands), in.state,
                      in.params.energy);
  expect_ledger_exact(mrs::clustering::simulate_vp(in.design, in.params.energy, in.state, commands), in.state,
                      in.params.energy);
  expect_ledger_exact(mrs::clustering::simulate_centralised(in.design, in.params.energy, in.state, commands), in.state,
                      in.params.energy);
}

RC_GTEST_PROP(SimulationProperties, VpSendsAtLeastWhatTheCentralisedPlannerSends, ()) {
  const auto in = *mrs::clustering::testing::arbitrary_instance(40);
  const auto vp = mrs::clustering::simulate_vp(in.design, in.params.energy, in.state);
  const auto c = mrs::clustering::simulate_centralised(in.design, in.params.energy, in.state);
  RC_ASSERT(vp.sink == c.sink);
  RC_ASSERT(phase(vp, Phase::command) == phase(c, Phase::command));
  RC_ASSERT(vp.total_sent >= c.total_sent);
}

// Hop distances from one module by a plain BFS: the oracle of the two properties below.
std::vector<std::uint32_t> hops_from(const mrs::graph::Design& d, ModuleId source) {
  std::vector<std::uint32_t> dist(d.module_count(), UINT32_MAX);
  std::vector<ModuleId> queue{source};
  dist[source.index()] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    for (const ModuleId v : d.neighbours(queue[head])) {
      if (dist[v.index()] != UINT32_MAX) continue;
      dist[v.index()] = dist[queue[head].index()] + 1;
      queue.push_back(v);
    }
  }
  return dist;
}

// The pruned 1-median (lower bounds from landmarks and cells, abandoned searches) against trying every module:
// lattice shapes (Manhattan bounds), lattice trees (cells, but distances far above Manhattan) and abstract trees.
RC_GTEST_PROP(SimulationProperties, TheMedianIsTheModuleOfLeastTotalDistanceTiesToTheLowerLabel, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 250);
  const auto seed = static_cast<std::uint64_t>(*rc::gen::inRange(0, 1 << 20));
  const auto kind = *rc::gen::inRange(0, 4);
  const auto design = kind == 0   ? mrs::graph::random_polycube(n, seed)
                      : kind == 1 ? mrs::graph::random_polycube_tree(n, seed)
                      : kind == 2 ? mrs::graph::random_tree(n, 4, seed)
                                  : mrs::graph::chain(n);
  const auto rank = mrs::clustering::label_ranks(design);
  ModuleId best{0};
  std::uint64_t best_total = UINT64_MAX;
  for (const ModuleId s : design.ids()) {
    const auto dist = hops_from(design, s);
    const std::uint64_t total = std::accumulate(dist.begin(), dist.end(), std::uint64_t{0});
    if (total < best_total || (total == best_total && rank[s.index()] < rank[best.index()])) {
      best = s;
      best_total = total;
    }
  }
  RC_ASSERT(mrs::clustering::median_module(design) == best);
}

// Commands, acks and requests are counted per tree link from subtree loads; the totals equal walking every moving
// module's path (intra-tree depth for RUN, hop distance to the sink for VP), once or once per action.
RC_GTEST_PROP(SimulationProperties, CommandsAcksAndRequestsCrossEveryLinkOfTheirPath, ()) {
  const auto in = *mrs::clustering::testing::arbitrary_instance(60);
  const auto commands = *rc::gen::element(mrs::clustering::Commands::per_module, mrs::clustering::Commands::per_action);
  const auto copies = [&](std::size_t i) -> std::uint64_t {
    const std::uint64_t a = in.state.actions[i];
    return commands == mrs::clustering::Commands::per_action || a == 0 ? a : 1;
  };
  mrs::clustering::RunResult structure;
  const auto run = mrs::clustering::simulate_run(in.design, in.params, in.state, &structure, commands);
  std::uint64_t expected = 0;
  for (std::size_t i = 0; i < in.design.module_count(); ++i) expected += copies(i) * structure.intra_depth[i];
  RC_ASSERT(phase(run, Phase::command) == expected);
  RC_ASSERT(phase(run, Phase::ack) == expected);
  const auto vp = mrs::clustering::simulate_vp(in.design, in.params.energy, in.state, commands);
  const auto dist = hops_from(in.design, vp.sink);
  std::uint64_t command_hops = 0, request_hops = 0;
  for (std::size_t i = 0; i < in.design.module_count(); ++i) {
    command_hops += copies(i) * dist[i];
    request_hops += in.state.actions[i] == 0 ? 0 : dist[i];
  }
  RC_ASSERT(phase(vp, Phase::command) == command_hops);
  RC_ASSERT(phase(vp, Phase::ack) == command_hops);
  RC_ASSERT(phase(vp, Phase::request) == request_hops);
}

// The same design with its modules stored in another order (same labels, cells and links).
struct Shuffled {
  mrs::graph::Design design;
  std::vector<std::uint32_t> new_of_old;
};

// old_of_new: module k of the result is module old_of_new[k] of `design` (a permutation of 0..n-1).
Shuffled shuffle(const mrs::graph::Design& design, const std::vector<std::size_t>& old_of_new) {
  const std::size_t n = design.module_count();
  Shuffled s;
  s.new_of_old.assign(n, 0);
  std::vector<mrs::graph::Module> modules;
  for (std::uint32_t k = 0; k < n; ++k) {
    s.new_of_old[old_of_new[k]] = k;
    modules.push_back(design.module(ModuleId{static_cast<std::uint32_t>(old_of_new[k])}));
  }
  std::vector<mrs::graph::Link> links;
  for (const auto& l : design.links()) {
    auto a = ModuleId{s.new_of_old[l.a.index()]}, b = ModuleId{s.new_of_old[l.b.index()]};
    links.push_back({std::min(a, b), std::max(a, b)});
  }
  s.design = mrs::graph::Design::with_links(design.name(), std::move(modules), std::move(links));
  return s;
}

RC_GTEST_PROP(SimulationProperties, ReorderingModulesChangesNothingButNames, ()) {
  const auto in = *mrs::clustering::testing::arbitrary_instance(40);
  // The order is a rapidcheck pick (Fisher–Yates swaps), so a counterexample shrinks with the instance.
  const auto s = shuffle(in.design, *mrs::test_support::gen_permutation(in.design.module_count()));
  const std::size_t n = in.design.module_count();
  ModuleState state2 = in.state;
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = s.new_of_old[i];
    state2.residual_energy[k] = in.state.residual_energy[i];
    state2.actions[k] = in.state.actions[i];
    if (!in.state.packet_energy.empty()) state2.packet_energy[k] = in.state.packet_energy[i];
  }
  mrs::clustering::RunResult a, b;
  const auto ra = mrs::clustering::simulate_run(in.design, in.params, in.state, &a);
  const auto rb = mrs::clustering::simulate_run(s.design, in.params, state2, &b);
  const auto map = [&](ModuleId id) { return ModuleId{s.new_of_old[id.index()]}; };
  std::vector<ModuleId> mapped;
  for (const auto q : a.cliques) mapped.push_back(map(q));
  std::sort(mapped.begin(), mapped.end());
  RC_ASSERT(mapped == b.cliques);
  RC_ASSERT(map(a.inter_tree.root) == b.inter_tree.root);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = s.new_of_old[i];
    RC_ASSERT(map(a.cliques[a.cluster_of[i]]) == b.cliques[b.cluster_of[k]]);
    RC_ASSERT(map(a.intra_parent[i]) == b.intra_parent[k]);
    RC_ASSERT(a.on_inter_tree[i] == b.on_inter_tree[k]);
    RC_ASSERT(ra.sent[i] == rb.sent[k]);
    RC_ASSERT(ra.received[i] == rb.received[k]);
  }
  RC_ASSERT(ra.sent_by_phase == rb.sent_by_phase);
  const auto va = mrs::clustering::simulate_vp(in.design, in.params.energy, in.state);
  const auto vb = mrs::clustering::simulate_vp(s.design, in.params.energy, state2);
  RC_ASSERT(map(va.sink) == vb.sink);
  for (std::size_t i = 0; i < n; ++i) RC_ASSERT(va.received[i] == vb.received[s.new_of_old[i]]);
}

TEST(Scenario, CarriesEachProtocolsEnergyFromOneTransitionToTheNext) {
  std::vector<mrs::clustering::ScenarioTransition> transitions;
  for (std::uint64_t t = 0; t < 3; ++t) {
    auto design = mrs::graph::random_polycube(20, t + 1);
    std::vector<std::uint32_t> actions(20);
    for (std::size_t i = 0; i < 20; ++i) actions[i] = static_cast<std::uint32_t>((i * 7 + t) % 5);
    transitions.push_back({"a", "b", std::move(design), std::move(actions)});
  }
  mrs::clustering::ScenarioParams params;
  params.module_energy = 20.0;
  params.run.energy_threshold = 10.0;
  const auto result = mrs::clustering::run_scenario(transitions, params);
  ASSERT_EQ(result.rows.size(), 3U);
  EXPECT_EQ(result.rows[0].run.energy_before, std::vector<double>(20, 20.0));
  for (std::size_t t = 1; t < 3; ++t) {
    EXPECT_EQ(result.rows[t].run.energy_before, result.rows[t - 1].run.energy_after);
    EXPECT_EQ(result.rows[t].vp.energy_before, result.rows[t - 1].vp.energy_after);
    EXPECT_EQ(result.rows[t].centralised.energy_before, result.rows[t - 1].centralised.energy_after);
    EXPECT_EQ(result.rows[t].run.total_actions, result.rows[t].vp.total_actions);  // one plan for all
  }
}

TEST(Scenario, EachAccountingRunsItsOwnEnergyTrajectory) {
  std::vector<mrs::clustering::ScenarioTransition> transitions;
  for (std::uint64_t t = 0; t < 3; ++t) {
    auto design = mrs::graph::random_polycube(20, t + 1);
    std::vector<std::uint32_t> actions(20);
    for (std::size_t i = 0; i < 20; ++i) actions[i] = static_cast<std::uint32_t>((i * 7 + t) % 5);
    transitions.push_back({"a", "b", std::move(design), std::move(actions)});
  }
  mrs::clustering::ScenarioParams params;
  params.module_energy = 20.0;
  params.run.energy_threshold = 10.0;
  const auto protocol = mrs::clustering::run_scenario(transitions, params);
  params.run.energy.accounting = Accounting::thesis;
  params.run.energy.medium = Medium::broadcast;
  const auto thesis = mrs::clustering::run_scenario(transitions, params);
  ASSERT_EQ(thesis.rows.size(), 3U);
  // Same start, same cliques; fewer packets, so more energy left, which the next transition starts from.
  EXPECT_EQ(thesis.rows[0].cliques, protocol.rows[0].cliques);
  EXPECT_LT(thesis.rows[0].run.total_sent, protocol.rows[0].run.total_sent);
  EXPECT_LT(thesis.rows[0].vp.total_sent, protocol.rows[0].vp.total_sent);
  EXPECT_EQ(thesis.rows[0].centralised.total_sent, protocol.rows[0].centralised.total_sent);
  EXPECT_EQ(thesis.rows[1].run.energy_before, thesis.rows[0].run.energy_after);
  EXPECT_NE(thesis.rows[1].run.energy_before, protocol.rows[1].run.energy_before);
  EXPECT_EQ(thesis.rows[0].run.total_consumed, 0.2 * static_cast<double>(thesis.rows[0].run.total_sent) +
                                                   0.8 * static_cast<double>(thesis.rows[0].run.total_actions));
}

TEST(Scenario, UsesTheEnergyBudgetOfTable41) {
  EXPECT_EQ(mrs::clustering::roombots_budget(30).total_energy, 600.0);
  EXPECT_EQ(mrs::clustering::roombots_budget(50).module_energy, 24.0);
  EXPECT_EQ(mrs::clustering::roombots_budget(100).energy_threshold, 14.0);
  EXPECT_TRUE(mrs::clustering::roombots_budget(100).from_table);
  EXPECT_FALSE(mrs::clustering::roombots_budget(40).from_table);
  EXPECT_EQ(mrs::clustering::roombots_budget(40).module_energy, 22.0);
}

}  // namespace
