// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target for the mrs-design-1 reader: any input either parses into a design that survives a write/read round
// trip unchanged, or is rejected with mrs::InputError. Anything else (a crash, another exception, a failed round
// trip) is a finding.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "mrs/core/error.hpp"
#include "mrs/graph/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  mrs::graph::Design design;
  try {
    design = mrs::graph::parse_design(text, "fuzz.json");
  } catch (const mrs::InputError&) {
    return 0;
  }
  const auto again = mrs::graph::parse_design(mrs::graph::format_design(design), "round-trip.json");
  if (!(again == design)) std::abort();
  return 0;
}
