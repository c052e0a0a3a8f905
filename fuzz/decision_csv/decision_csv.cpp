// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the readings CSV reader. Any input either parses or throws mrs::InputError; a parsed table round-trips
// through write_readings_csv, and the pipeline runs on it (with one score table for every column) or rejects a reading
// with InputError. Anything else (a crash, another exception) is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "mrs/core/error.hpp"
#include "mrs/decision/io.hpp"
#include "mrs/decision/pipeline.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrs::decision;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Readings readings;
  try {
    readings = read_readings_csv(text, "fuzz.csv");
  } catch (const mrs::InputError&) {
    return 0;
  }
  if (readings.detectors.empty() || readings.slots() == 0 || readings.lines.size() != readings.slots()) std::abort();
  Readings again = read_readings_csv(write_readings_csv(readings), "fuzz.csv");
  again.lines = readings.lines;  // line numbers differ when the input had blank lines
  if (!(again == readings)) std::abort();
  if (readings.detectors.size() > 16) return 0;  // keeps the pipeline's work small
  DecisionConfig config;
  config.period = 7;
  for (const auto& name : readings.detectors) config.detectors.push_back({name, 0.5, 0.01, {-3, -2, -1, 1, 2, 3}});
  config.events = {{"a", std::vector<std::uint8_t>(readings.detectors.size(), 0)},
                   {"b", std::vector<std::uint8_t>(readings.detectors.size(), 2)}};
  try {
    const auto reports = run_pipeline(readings, config);
    std::size_t total = 0;
    for (const auto& p : reports) total += p.readings;
    if (total != readings.slots()) std::abort();
  } catch (const mrs::InputError&) {
  }
  return 0;
}
