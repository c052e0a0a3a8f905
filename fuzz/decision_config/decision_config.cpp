// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the decision config reader. Any input either parses into a config that passes check_config and
// round-trips through write_decision_config, or throws mrs::InputError. Anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "mrs/core/error.hpp"
#include "mrs/decision/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mrs::decision;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  DecisionConfig config;
  try {
    config = read_decision_config(text, "fuzz.json");
  } catch (const mrs::InputError&) {
    return 0;
  }
  if (check_config(config)) std::abort();
  if (!(read_decision_config(write_decision_config(config), "fuzz.json") == config)) std::abort();
  return 0;
}
