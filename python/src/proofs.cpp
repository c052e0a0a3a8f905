// SPDX-License-Identifier: BSD-3-Clause
// mrs.check_embedding: the independent embedding checker of proofs/ on a mapping and paths, an mrs.embed answer,
// or a saved `mrs embed --json` answer (a yes witness or a no certificate).

#include <fmt/format.h>

#include "common.hpp"
#include "mrs/core/error.hpp"
#include "mrs/core/json_reader.hpp"
#include "mrs/embedding/json.hpp"
#include "mrs/proofs/answer_json.hpp"
#include "mrs/proofs/embedding_witness.hpp"

namespace mrs::python {

namespace {

std::vector<graph::ModuleId> indices(const py::handle& values, std::size_t modules, const std::string& where) {
  std::vector<graph::ModuleId> out;
  std::size_t k = 0;
  for (const py::handle v : values) {
    if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::int_>(v) || py::hasattr(v, "__index__")))
      throw InputError("<arrays>", fmt::format("{}[{}]", where, k), "expected a module index");
    const auto i = py::int_(py::reinterpret_borrow<py::object>(v)).cast<long long>();
    if (i < 0 || static_cast<std::size_t>(i) >= modules)
      throw InputError("<arrays>", fmt::format("{}[{}]", where, k),
                       fmt::format("expected a module index in 0..{}, found {}", modules == 0 ? 0 : modules - 1, i));
    out.push_back(graph::ModuleId{static_cast<std::uint32_t>(i)});
    ++k;
  }
  return out;
}

}  // namespace

void bind_proofs(py::module_& m) {
  py::class_<proofs::CheckResult>(m, "Check", "The verdict of an independent checker.")
      .def_readonly("ok", &proofs::CheckResult::ok)
      .def_readonly("reason", &proofs::CheckResult::reason, "The first violated condition, in words ('' when ok).")
      .def("__bool__", [](const proofs::CheckResult& c) { return c.ok; })
      .def("__repr__", [](const proofs::CheckResult& c) {
        return c.ok ? std::string("<mrs.Check ok>") : fmt::format("<mrs.Check refused: {}>", c.reason);
      });

  m.def(
      "check_embedding",
      [](const DesignPtr& sub, const DesignPtr& super, const py::object& answer, const py::object& paths) {
        if (py::isinstance<EmbedAnswer>(answer)) {
          const auto& a = answer.cast<const EmbedAnswer&>();
          if (a.result.witness) {
            const auto witness = *a.result.witness;
            return run_interruptible([sub, super, witness] { return proofs::check_embedding(*sub, *super, witness); });
          }
          const auto saved = proofs::saved_answer_from_json(
              JsonCursor(nlohmann::json::parse(embedding::to_json(*a.sub, *a.super, a.result).dump()), "<answer>"),
              *sub, *super);
          return run_interruptible([sub, super, saved] { return proofs::check_saved_answer(*sub, *super, saved); });
        }
        if (py::isinstance<py::str>(answer) || py::isinstance<py::dict>(answer)) {
          const std::string text = json_text(answer);
          nlohmann::json doc;
          try {
            doc = nlohmann::json::parse(text);
          } catch (const nlohmann::json::parse_error& e) {
            throw InputError("<answer>", "", fmt::format("expected JSON: {}", e.what()));
          }
          const auto saved = proofs::saved_answer_from_json(JsonCursor(doc, "<answer>"), *sub, *super);
          return run_interruptible([sub, super, saved] { return proofs::check_saved_answer(*sub, *super, saved); });
        }
        if (paths.is_none())
          throw InputError("<arrays>", "paths", "give the paths with the mapping (one per sub-design link)");
        proofs::EmbeddingWitness witness;
        witness.image = indices(answer, super->module_count(), "mapping");
        std::size_t k = 0;
        for (const py::handle p : paths) {
          const py::sequence triple = py::reinterpret_borrow<py::sequence>(p);
          if (py::len(triple) != 3) throw InputError("<arrays>", fmt::format("paths[{}]", k), "expected (a, b, path)");
          const auto ends =
              indices(py::make_tuple(triple[0], triple[1]), sub->module_count(), fmt::format("paths[{}]", k));
          witness.paths.push_back(
              {ends[0], ends[1], indices(triple[2], super->module_count(), fmt::format("paths[{}][2]", k))});
          ++k;
        }
        return run_interruptible([sub, super, witness] { return proofs::check_embedding(*sub, *super, witness); });
      },
      py::arg("sub"), py::arg("super"), py::arg("answer"), py::arg("paths") = py::none(),
      R"doc(Checks an embedding with the independent checker of proofs/ (it shares no code with the algorithms): the
mapping is total, injective and keeps functions, every sub-design link has one simple path of the super-design
between the images, and paths meet only at common ends. `answer` is a mapping (sub index -> super index) with
`paths` [(a, b, path of super indices)], an mrs.embed answer, or a saved `mrs embed --json` answer (text or
dict, modules named by labels; a no is checked through its certificate).)doc");
}

}  // namespace mrs::python
