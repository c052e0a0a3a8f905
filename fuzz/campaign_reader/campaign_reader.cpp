// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: campaign::parse_campaign on arbitrary bytes. Any outcome other than a Campaign or mrs::InputError (a
// crash, another exception, a sanitizer report, memory beyond libFuzzer's limit: a range expanded before it was
// counted) is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mrs/campaign/campaign.hpp"
#include "mrs/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto campaign =
        mrs::campaign::parse_campaign(std::string_view(reinterpret_cast<const char*>(data), size), "<fuzz>");
    (void)campaign.jobs.size();
  } catch (const mrs::InputError&) {
  }
  return 0;
}
