// SPDX-License-Identifier: BSD-3-Clause
// mrs.decide: the sensing pipeline of decision/ (storage reduction, scores, periodic decisions), as `mrs decide
// --json`.

#include <fmt/format.h>

#include "common.hpp"
#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/decision/io.hpp"
#include "mrs/decision/report.hpp"
#include "mrs/decision/scenario.hpp"

namespace mrs::python {

namespace {

namespace dc = mrs::decision;

// Readings from a CSV file path, or from a dict {detector name: values} with one value per slot.
dc::Readings readings_from(const py::object& value) {
  if (py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__")) {
    const std::string path = py::str(py::module_::import("os").attr("fspath")(value)).cast<std::string>();
    return dc::read_readings_csv(read_file(path), path == "-" ? "<stdin>" : path);
  }
  if (!py::isinstance<py::dict>(value))
    throw InputError("<readings>", "", "expected a CSV file name or a dict {detector name: one value per slot}");
  dc::Readings r;
  r.source = "<readings>";
  std::vector<std::vector<double>> columns;
  for (const auto& [name, column] : py::reinterpret_borrow<py::dict>(value)) {
    r.detectors.push_back(py::str(name).cast<std::string>());
    columns.push_back(
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(column).cast<std::vector<double>>());
  }
  if (columns.empty()) throw InputError("<readings>", "", "expected at least one detector");
  const std::size_t slots = columns.front().size();
  if (slots == 0) throw InputError("<readings>", r.detectors.front(), "expected at least one reading");
  for (std::size_t d = 0; d < columns.size(); ++d) {
    if (columns[d].size() != slots)
      throw InputError(
          "<readings>", r.detectors[d],
          fmt::format("expected {} readings like '{}', found {}", slots, r.detectors.front(), columns[d].size()));
  }
  for (std::size_t t = 0; t < slots; ++t)
    for (const auto& c : columns) r.values.push_back(c[t]);
  return r;
}

}  // namespace

void bind_decision(py::module_& m) {
  m.def(
      "decide",
      [](const py::object& readings, const py::object& config, std::optional<double> epsilon) {
        dc::DecisionConfig cfg;
        if (!config.is_none()) {
          if (epsilon) throw InputError("config", "epsilon", "give epsilon in the config, not with epsilon=");
          if (py::isinstance<py::dict>(config)) {
            cfg = dc::read_decision_config(json_text(config), "<config>");
          } else {
            const std::string path = py::str(py::module_::import("os").attr("fspath")(config)).cast<std::string>();
            cfg = dc::read_decision_config(read_file(path), path);
          }
        } else {
          if (epsilon && !(*epsilon >= 0.0)) throw InputError("decide", "epsilon", "expected a non-negative epsilon");
          cfg = dc::thesis_config(epsilon.value_or(0.5));
        }
        const dc::Readings aligned = dc::align_to_config(readings_from(readings), cfg);
        const auto answer = run_interruptible([aligned, cfg] {
          return dc::run_json(aligned.source, aligned.detectors, dc::run_pipeline(aligned, cfg), cfg);
        });
        return to_python(answer);
      },
      py::arg("readings"), py::arg("config") = py::none(), py::arg("epsilon") = py::none(),
      R"doc(The sensing pipeline, as `mrs decide --json`: storage reduction (Algorithm 1), scores and a morphology
decision per period (Algorithms 2 and 3), with the bits of every storage method. `readings` is a CSV file name
or a dict {detector name: values}; `config` an mrs-decision-1 file name or dict (default: the thesis' scenario
with `epsilon`, 0.5 unless given). Returns the JSON as a dict.)doc");
}

}  // namespace mrs::python
