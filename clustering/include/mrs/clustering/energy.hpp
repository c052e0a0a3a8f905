#pragma once
/// \file
/// The energy model shared by RUN, VP and the centralised baseline (SPEC §4, thesis Table 4.1).

namespace mrs::clustering {

/// Energy units charged per event. Consumption is always computed from integer event counts in one expression
/// (`consumed = packet_sent·sent + packet_received·received + action·actions`), never accumulated step by step,
/// so that it equals the cost model exactly.
struct EnergyModel {
  double packet_sent = 0.2;      ///< per packet transmitted over one link (thesis: 0.2 per packet)
  double packet_received = 0.0;  ///< per packet received; the thesis charges only transmissions, so 0 by default
  double action = 0.8;           ///< per module action (one lattice move)

  /// The energy for these counts.
  [[nodiscard]] double cost(unsigned long long sent, unsigned long long received,
                            unsigned long long actions) const {
    return packet_sent * static_cast<double>(sent) + packet_received * static_cast<double>(received) +
           action * static_cast<double>(actions);
  }
};

}  // namespace mrs::clustering
