// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/decision/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <memory>
#include <numbers>
#include <random>

#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/decision/io.hpp"

namespace mrs::decision {

DecisionConfig thesis_config(double epsilon) {
  const ScoreTable fig = fig_3_3_score_table();
  DecisionConfig c;
  c.period = 100;
  // §3.6's detector order 𝒟 = {temperature, salinity, humidity}: the event matrix's columns follow it, so boat =
  // (T1, S2, H1). Fig. 3.3 lists its rows as temperature, humidity, salinity.
  c.detectors = {{"temperature", epsilon, 0.01, fig.edges(0)},
                 {"salinity", epsilon, 0.001, fig.edges(2)},
                 {"humidity", epsilon, 0.01, fig.edges(1)}};
  c.events = {{"boat", {1, 2, 1}}, {"wheel", {1, 0, 1}}, {"snake", {0, 0, 1}}};
  return c;
}

namespace {

// Uniform and normal variates from raw 64-bit draws, so that a seed gives the same stream with any standard
// library (std::normal_distribution's algorithm is left to the implementation).
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53; }
  double normal(double sigma) {
    const double u = uniform();
    const double v = uniform();
    return sigma * std::sqrt(-2 * std::log(u)) * std::cos(2 * std::numbers::pi * v);
  }
  /// Heavy-tailed change: mostly small, sometimes a jump (the shape of the Intel motes' slot-to-slot changes).
  double change(double small, double jump, double jump_share) {
    return uniform() < jump_share ? normal(jump) : normal(small);
  }

 private:
  std::mt19937_64 engine_;
};

struct Environment {
  double temperature, humidity, salinity;
};

// Levels of the three environments the robot meets (flat land, water, tunnel), in the units of Fig. 3.3.
// With §3.6's detector order the events read boat = (T1, S2, H1), wheel = (T1, S0, H1), snake = (T0, S0, H1):
// flat land sits in wheel's bands, water in boat's (salinity score 2), the tunnel in snake's.
constexpr std::array<Environment, 3> kEnvironments{{{22.2, 36.6, 34.55}, {22.0, 36.8, 34.85}, {20.4, 36.6, 34.55}}};

double round_to(double x, double step) { return std::nearbyint(x / step) * step; }

}  // namespace

struct SensingGenerator::State {
  explicit State(std::uint64_t seed) : random(seed) {
    next_switch = 150 + static_cast<std::size_t>(random.uniform() * 250);
    phase = random.uniform() * 2 * std::numbers::pi;
  }
  Random random;
  std::size_t environment = 0;  // the robot starts on flat land
  std::size_t next_switch = 0;
  Environment level = kEnvironments[0];
  double temperature_noise = 0;  // AR(1) deviations around the levels
  double humidity_noise = 0;
  double salinity_noise = 0;
  double phase = 0;
  std::size_t t = 0;
};

SensingGenerator::SensingGenerator(std::uint64_t seed) : state_(std::make_unique<State>(seed)) {}
SensingGenerator::~SensingGenerator() = default;
SensingGenerator::SensingGenerator(SensingGenerator&&) noexcept = default;
SensingGenerator& SensingGenerator::operator=(SensingGenerator&&) noexcept = default;

void SensingGenerator::next(std::size_t slots, std::vector<double>& out) {
  State& g = *state_;
  auto& random = g.random;
  auto& environment = g.environment;
  auto& next_switch = g.next_switch;
  auto& level = g.level;
  auto& temperature_noise = g.temperature_noise;
  auto& humidity_noise = g.humidity_noise;
  auto& salinity_noise = g.salinity_noise;
  const double phase = g.phase;
  for (std::size_t end = g.t + slots; g.t < end; ++g.t) {
    const std::size_t t = g.t;
    if (t == next_switch) {
      // Land leads to water or a tunnel; water and tunnels lead back to land, or (rarely) to each other.
      const double u = random.uniform();
      environment = environment == 0 ? (u < 0.6 ? 1 : 2) : (u < 0.75 ? 0 : 3 - environment);
      next_switch = t + 150 + static_cast<std::size_t>(random.uniform() * 250);
    }
    // Levels follow the environment with a time constant of about 12 slots (six hours).
    const Environment& target = kEnvironments[environment];
    level.temperature += (target.temperature - level.temperature) / 12;
    level.humidity += (target.humidity - level.humidity) / 12;
    level.salinity += (target.salinity - level.salinity) / 12;

    temperature_noise = 0.8 * temperature_noise + random.change(0.25, 1.8, 0.25);
    humidity_noise = 0.8 * humidity_noise + random.normal(0.3);
    salinity_noise = 0.98 * salinity_noise + random.change(0.004, 0.03, 0.1);
    // Half-hourly slots: one day is 48 slots; the afternoon is warm and dry.
    const double daily = 1.0 * std::sin(2 * std::numbers::pi * static_cast<double>(t) / 48 + phase);
    const double warm = daily + temperature_noise;
    out.push_back(round_to(level.temperature + warm, 0.1));
    out.push_back(round_to(level.salinity + salinity_noise, 0.001));
    out.push_back(round_to(level.humidity - 1.4 * warm + humidity_noise, 0.1));
  }
}

Readings generate_sensing_stream(const GeneratorParams& params) {
  Readings out;
  out.source = fmt::format("<generated, seed {}>", params.seed);
  out.detectors = {"temperature", "salinity", "humidity"};
  out.values.reserve(params.slots * 3);
  SensingGenerator generator(params.seed);
  generator.next(params.slots, out.values);
  return out;
}

namespace {

Readings read_csv_file(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw InputError(path.string(), "", "file not found");
  return read_readings_csv(read_file(path.string()), path.string());
}

std::size_t column(const Readings& r, const std::string& name) {
  const auto it = std::find(r.detectors.begin(), r.detectors.end(), name);
  if (it == r.detectors.end()) throw InputError(r.source, "line 1", fmt::format("expected a column '{}'", name));
  return static_cast<std::size_t>(it - r.detectors.begin());
}

}  // namespace

Readings load_shared_extracts(const std::string& data_dir) {
  const std::filesystem::path dir(data_dir);
  const Readings intel = read_csv_file(dir / "intel-lab" / "motes-half-hourly.csv");
  std::vector<double> salinity;
  for (const char* profile : {"SD5903586_001.csv", "SR2902204_131.csv"}) {
    const Readings argo = read_csv_file(dir / "argo" / profile);
    const std::size_t s = column(argo, "salinity_psu");
    for (std::size_t t = 0; t < argo.slots(); ++t) salinity.push_back(argo.slot(t)[s]);
  }
  const std::size_t temperature = column(intel, "temperature");
  const std::size_t humidity = column(intel, "humidity");
  Readings out;
  out.source = (dir / "intel-lab+argo").string();
  out.detectors = {"temperature", "salinity", "humidity"};
  const std::size_t slots = std::min(intel.slots(), salinity.size());
  for (std::size_t t = 0; t < slots; ++t) {
    out.values.push_back(intel.slot(t)[temperature]);
    out.values.push_back(salinity[t]);
    out.values.push_back(intel.slot(t)[humidity]);
  }
  return out;
}

SensingScenario run_sensing_scenario(const SensingScenarioParams& params) {
  SensingScenario out;
  if (params.data_dir.empty()) {
    out.readings = generate_sensing_stream({params.seed, params.periods * 100});
    out.data = fmt::format("built-in generator, seed {}, {} slots", params.seed, out.readings.slots());
  } else {
    out.readings = load_shared_extracts(params.data_dir);
    out.data = fmt::format("real extracts in {} (Intel lab motes paired index by index with Argo profiles), {} slots",
                           params.data_dir, out.readings.slots());
  }
  for (double epsilon : kThesisEpsilons) {
    SensingRun run;
    run.epsilon = epsilon;
    run.config = thesis_config(epsilon);
    run.reports = run_pipeline(out.readings, run.config);
    out.runs.push_back(std::move(run));
  }
  return out;
}

}  // namespace mrs::decision
