// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The energy model shared by RUN, VP and the centralised baseline (docs/design/clustering.md, thesis Table 4.1).

#include <cstdint>

namespace mrs::clustering {

/// Which packets a simulation charges (docs/design/clustering.md "Packet accounting"; simulation.hpp lists the phases
/// of each).
enum class Accounting : std::uint8_t {
  /// Every packet a distributed implementation sends: neighbour discovery (RUN and VP), clique announcements,
  /// root election, tree building, then the transition's traffic. Today's default.
  protocol,
  /// What the thesis takes as given: cliques and clusters computed from the configuration (Eq. 4.1–4.3 and
  /// Algorithm 4 take it as input), so per transition only one flood from the inter-cluster root, the join and
  /// attach messages, then the transition's traffic; VP without its neighbour discovery.
  thesis,
};

/// How a broadcast is charged.
enum class Medium : std::uint8_t {
  links,      ///< a broadcast to k neighbours is k packets (one per link; today's default)
  broadcast,  ///< a broadcast to k >= 1 neighbours is one transmission (Roombots modules broadcast, thesis §5.2)
};

/// Energy units charged per event. Consumption is always computed from integer event counts in one expression
/// (`consumed = packet_sent·sent + packet_received·received + action·actions`), never accumulated step by step,
/// so that it equals the cost model exactly.
struct EnergyModel {
  double packet_sent = 0.2;      ///< per packet transmitted over one link (thesis: 0.2 per packet)
  double packet_received = 0.0;  ///< per packet received; the thesis charges only transmissions, so 0 by default
  double action = 0.8;           ///< per module action (one lattice move)
  Accounting accounting = Accounting::protocol;  ///< which packets are charged (protocol: today's numbers)
  Medium medium = Medium::links;                 ///< how a broadcast is counted (links: today's numbers)

  /// The energy for these counts.
  [[nodiscard]] double cost(unsigned long long sent, unsigned long long received, unsigned long long actions) const {
    return packet_sent * static_cast<double>(sent) + packet_received * static_cast<double>(received) +
           action * static_cast<double>(actions);
  }
};

}  // namespace mrs::clustering
