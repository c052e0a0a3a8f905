// SPDX-License-Identifier: BSD-3-Clause
// mrs.embed: embedding::decide with its answer, stage, mapping, paths, certificate and counters.

#include <fmt/format.h>

#include "common.hpp"
#include "mrs/core/error.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/embedding/json.hpp"
#include "mrs/proofs/answer_json.hpp"

namespace mrs::python {

void bind_embedding(py::module_& m) {
  py::class_<EmbedAnswer, std::shared_ptr<EmbedAnswer>>(m, "EmbedResult", "The answer of mrs.embed.")
      .def_property_readonly(
          "answer", [](const EmbedAnswer& a) { return embedding::to_string(a.result.answer); },
          "'yes', 'no' or 'undecided'.")
      .def_property_readonly(
          "embeds",
          [](const EmbedAnswer& a) -> py::object {
            if (a.result.answer == embedding::Answer::undecided) return py::none();
            return py::bool_(a.result.answer == embedding::Answer::yes);
          },
          "True, False, or None when undecided.")
      .def_property_readonly("algorithm", [](const EmbedAnswer& a) { return embedding::to_string(a.result.algorithm); })
      .def_property_readonly(
          "stage", [](const EmbedAnswer& a) { return embedding::to_string(a.result.stage); },
          "The stage that answered (for undecided: the last that ran).")
      .def_property_readonly(
          "mapping",
          [](const EmbedAnswer& a) -> py::object {
            if (!a.result.witness) return py::none();
            return ids_array(a.result.witness->image);
          },
          "For a yes: a numpy int64 array, mapping[i] = the super-design index of sub-design module i; else None.")
      .def_property_readonly(
          "paths",
          [](const EmbedAnswer& a) -> py::object {
            if (!a.result.witness) return py::none();
            py::list out;
            for (const auto& p : a.result.witness->paths)
              out.append(py::make_tuple(p.sub_a.value, p.sub_b.value, ids_array(p.path)));
            return out;
          },
          "For a yes: per sub-design link, (a, b, path) with the super-design indices of its path from mapping[a] to "
          "mapping[b]; else None.")
      .def_property_readonly(
          "verified", [](const EmbedAnswer& a) { return a.result.witness.has_value(); },
          "True for a yes: its witness was accepted by the independent checker before returning.")
      .def_property_readonly("exact", [](const EmbedAnswer& a) { return a.result.exact; })
      .def_property_readonly("note", [](const EmbedAnswer& a) { return a.result.note; })
      .def_property_readonly(
          "certificate",
          [](const EmbedAnswer& a) -> py::object {
            if (!a.result.certificate) return py::none();
            return to_python(proofs::to_json(*a.sub, *a.super, *a.result.certificate));
          },
          "For a no: its refutation as JSON (a dict), or None.")
      .def_property_readonly("certificate_missing", [](const EmbedAnswer& a) { return a.result.certificate_missing; })
      .def_property_readonly(
          "stats",
          [](const EmbedAnswer& a) { return to_python(embedding::to_json(*a.sub, *a.super, a.result)["stats"]); },
          "Counters: iterations, messages, energy, seconds, nodes, placement_trials (and fset's two stages).")
      .def_property_readonly("seconds", [](const EmbedAnswer& a) { return a.result.stats.seconds; })
      .def_property_readonly("sub", [](const EmbedAnswer& a) { return a.sub; })
      .def_property_readonly("super", [](const EmbedAnswer& a) { return a.super; })
      .def(
          "to_json", [](const EmbedAnswer& a) { return embedding::to_json(*a.sub, *a.super, a.result).dump(2); },
          "The JSON text `mrs embed --json` prints (modules named by their labels).")
      .def(
          "json", [](const EmbedAnswer& a) { return to_python(embedding::to_json(*a.sub, *a.super, a.result)); },
          "The same as a dict.")
      .def("__bool__", [](const EmbedAnswer& a) { return a.result.answer == embedding::Answer::yes; })
      .def("__repr__", [](const EmbedAnswer& a) {
        return fmt::format("<mrs.EmbedResult {} by {} ({:.3f} s)>", embedding::to_string(a.result.answer),
                           embedding::to_string(a.result.stage), a.result.stats.seconds);
      });

  m.def(
      "embed",
      [](const DesignPtr& sub, const DesignPtr& super, const std::string& algorithm, std::optional<double> time_limit,
         std::uint64_t seed, double ts, std::uint64_t node_limit, bool stop_after_candidates,
         bool necessary_conditions) {
        if (time_limit && !(*time_limit >= 0.0))
          throw InputError("embed", "time_limit", "the time limit must be a non-negative number of seconds");
        embedding::EmbedParams params;
        params.algorithm = named(embedding::kAlgorithms, algorithm, "embed", "algorithm", "algorithm");
        params.seed = seed;
        params.ts_percent = ts;
        params.node_limit = node_limit;
        params.fset_stop_after_candidates = stop_after_candidates;
        params.necessary_conditions = necessary_conditions;
        auto answer = std::make_shared<EmbedAnswer>();
        answer->sub = sub;
        answer->super = super;
        answer->result = run_with_deadline(time_limit, params, [sub, super](const embedding::EmbedParams& p) {
          return embedding::decide(*sub, *super, p);
        });
        return answer;
      },
      py::arg("sub"), py::arg("super"), py::arg("algorithm") = "auto", py::arg("time_limit") = py::none(),
      py::arg("seed") = 1, py::arg("ts") = 10.0, py::arg("node_limit") = embedding::EmbedParams{}.node_limit,
      py::arg("stop_after_candidates") = false, py::arg("necessary_conditions") = true,
      R"doc(Decides whether `sub` embeds in `super` (a labelled topological minor), as `mrs embed`. Every yes carries
a mapping and paths already checked by the independent checker; every no its certificate where one exists.
Runs without the GIL; Ctrl-C raises KeyboardInterrupt at once.)doc");
}

}  // namespace mrs::python
