// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the reader of saved `mrs embed --json` answers (proofs::saved_answer_from_json, which reads yes
// witnesses and every kind of certificate of no) on arbitrary bytes against two fixed small designs, then the
// checkers on whatever it read. Any outcome other than a verdict or mrs::InputError (a crash, another exception,
// a sanitizer report) is a bug; the checkers must answer any certificate the reader accepts without crashing.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "mrs/core/error.hpp"
#include "mrs/core/json_reader.hpp"
#include "mrs/graph/design.hpp"
#include "mrs/proofs/answer_json.hpp"

namespace {

mrs::graph::Design design(const char* name, std::size_t n, std::vector<mrs::graph::Link> links) {
  std::vector<mrs::graph::Module> modules(n);
  for (std::size_t i = 0; i < n; ++i) modules[i].label = mrs::graph::ModuleLabel(static_cast<std::uint64_t>(i));
  modules[0].functions = mrs::graph::FunctionSet({"grip"});
  return mrs::graph::Design::with_links(name, std::move(modules), std::move(links));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using mrs::graph::ModuleId;
  // A star of three leaves into a tree of five (a path with a branch at 2), so the tree-table replay runs too.
  static const mrs::graph::Design sub =
      design("star", 4, {{ModuleId{0}, ModuleId{1}}, {ModuleId{0}, ModuleId{2}}, {ModuleId{0}, ModuleId{3}}});
  static const mrs::graph::Design super = design(
      "tree", 5,
      {{ModuleId{0}, ModuleId{1}}, {ModuleId{1}, ModuleId{2}}, {ModuleId{2}, ModuleId{3}}, {ModuleId{2}, ModuleId{4}}});
  try {
    const auto document = mrs::parse_json(std::string_view(reinterpret_cast<const char*>(data), size), "<fuzz>");
    const auto answer = mrs::proofs::saved_answer_from_json(mrs::JsonCursor(document, "<fuzz>"), sub, super);
    (void)mrs::proofs::check_saved_answer(sub, super, answer);
  } catch (const mrs::InputError&) {
  }
  return 0;
}
