// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The thesis' sensing scenario (section 3.6): detectors in §3.6's order temperature, salinity, humidity (the
/// event matrix's columns); morphologies boat, wheel, snake with events E1 = [1,2,1] (boat = T1, S2, H1),
/// E2 = [1,0,1], E3 = [0,0,1]; the Fig. 3.3 score table; τ = 100;
/// the ε grid {0.2, 0.5, 0.75, 1} (one ε for all detectors per run, as in the thesis). Data come either from the
/// built-in seeded generator or from the real extracts (Intel Berkeley Lab motes paired index by index with
/// Argo profiles, as the thesis does; the two sources share no time base).

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mrs/decision/pipeline.hpp"

namespace mrs::decision {

/// The thesis' ε grid.
inline constexpr std::array<double, 4> kThesisEpsilons{0.2, 0.5, 0.75, 1.0};

/// The thesis' scenario config with one ε for all detectors, detectors temperature, salinity, humidity (§3.6).
/// Resolutions (LEC): 0.01 °C, 0.001 PSU, 0.01 %RH.
[[nodiscard]] DecisionConfig thesis_config(double epsilon);

/// Parameters of the built-in generator.
struct GeneratorParams {
  std::uint64_t seed = 1;    ///< same seed, same stream (no std:: distributions, whose output varies by library)
  std::size_t slots = 1000;  ///< number of slots (10 periods of τ = 100 by default)
};

/// A three-detector stream (columns temperature, salinity, humidity, as thesis_config) whose statistics resemble the
/// real extracts: half-hourly slots with a daily cycle, humidity moving against temperature, heavy-tailed slot-to-slot
/// changes (most below the sensor's step, a few jumps of a degree or more), readings rounded to 0.1 °C / 0.1 %RH like
/// the Intel extract and to 0.001 PSU like Argo; salinity is smooth with a lag-1 spread of about 0.01 PSU.
/// The environment switches, at seeded random times (every 1.5 to 4 periods), between flat land, water and a
/// tunnel, whose levels sit in the bands of wheel (T1, S0, H1), boat (T1, S2, H1) and snake (T0, S0, H1). One
/// difference from the real data is deliberate: the Argo extracts' salinity (35.4–36.6 PSU) lies wholly above
/// Fig. 3.3's top edge 34.9, where every reading scores 3, which makes boat (salinity 2, the nearest) win every
/// period; the generator keeps Argo's variability but centres salinity on Fig. 3.3's bands (34.5–34.9). O(slots).
[[nodiscard]] Readings generate_sensing_stream(const GeneratorParams& params);

/// The built-in generator as a stream (`scenario sensing --periods 10^6` held 10^8 slots): next() appends the readings
/// of the next `slots` slots (row-major, three values a slot), so that chunks of any sizes give exactly the values of
/// generate_sensing_stream with the same seed. O(slots) per call, O(1) state.
class SensingGenerator {
 public:
  explicit SensingGenerator(std::uint64_t seed);
  ~SensingGenerator();
  SensingGenerator(SensingGenerator&&) noexcept;
  SensingGenerator& operator=(SensingGenerator&&) noexcept;
  void next(std::size_t slots, std::vector<double>& rows);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// The real extracts from `data_dir` (the folder described by its README), columns temperature, salinity,
/// humidity: Intel lab temperature and humidity
/// (motes in file order, slots in order) paired index by index with Argo salinity (profile SD5903586_001 then
/// SR2902204_131), as long as both last (883 slots). Throws mrs::InputError if a file is missing or malformed.
[[nodiscard]] Readings load_shared_extracts(const std::string& data_dir);

/// What to run the thesis' scenario on.
struct SensingScenarioParams {
  std::uint64_t seed = 1;    ///< generator seed
  std::size_t periods = 10;  ///< periods of τ = 100 slots to generate
  std::string data_dir;      ///< if not empty: the real extracts from this folder instead of the generator
};

/// One run of the pipeline at one ε of the grid.
struct SensingRun {
  double epsilon = 0;
  DecisionConfig config;
  std::vector<PeriodReport> reports;
};

/// The scenario over the whole ε grid, on one stream.
struct SensingScenario {
  std::string data;              ///< where the readings came from, for reports
  Readings readings;             ///< the stream (temperature, salinity, humidity)
  std::vector<SensingRun> runs;  ///< one per ε of kThesisEpsilons, in that order
};

/// Runs the thesis' scenario at every ε of the grid. Throws mrs::InputError if data_dir is given but unreadable.
/// O(|grid| · slots).
[[nodiscard]] SensingScenario run_sensing_scenario(const SensingScenarioParams& params);

}  // namespace mrs::decision
