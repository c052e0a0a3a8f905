// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the two readers of a results file, on arbitrary bytes written to a scratch file: campaign::completed_ids
// (what --resume reads) and campaign::write_report (what --report reads, into a scratch folder). Any outcome other than
// a result or mrs::InputError (a crash, nlohmann's type_error escaping as before, a sanitizer report) is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "mrs/campaign/report.hpp"
#include "mrs/campaign/run.hpp"
#include "mrs/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  static const fs::path folder = [] {
    fs::path f = fs::temp_directory_path() / ("mrs-fuzz-results-" + std::to_string(::getpid()));
    fs::create_directories(f);
    return f;
  }();
  const fs::path results = folder / "r.jsonl";
  {
    std::ofstream out(results, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)mrs::campaign::completed_ids(results.string(), false);
  } catch (const mrs::InputError&) {
  }
  try {
    (void)mrs::campaign::write_report(results.string(), (folder / "report").string());
  } catch (const mrs::InputError&) {
  }
  std::error_code ignored;
  fs::remove_all(folder / "report", ignored);
  return 0;
}
