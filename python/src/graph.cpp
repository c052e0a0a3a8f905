// SPDX-License-Identifier: BSD-3-Clause
// mrs.Design and mrs.generate: designs from files, JSON text or numpy arrays, and back; the catalogue.

#include <fmt/format.h>

#include <cstdint>
#include <string>
#include <vector>

#include "common.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/graph/io.hpp"

namespace mrs::python {

std::string json_text(const py::handle& value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  return py::module_::import("json").attr("dumps")(value).cast<std::string>();
}

namespace {

constexpr const char* kArrays = "<arrays>";

// An integer numpy array of shape (rows, width), or an InputError naming the argument.
py::array_t<std::int64_t> integer_rows(const py::handle& value, py::ssize_t width, const char* what) {
  py::array a = py::array::ensure(value);
  if (!a) throw InputError(kArrays, what, "expected an array of integers");
  const char kind = a.dtype().kind();
  if (a.size() > 0 && kind != 'i' && kind != 'u')
    throw InputError(kArrays, what, fmt::format("expected integers, found numpy dtype kind '{}'", kind));
  if (a.size() == 0) a = py::array_t<std::int64_t>(std::vector<py::ssize_t>{0, width});
  if (a.ndim() != 2 || a.shape(1) != width)
    throw InputError(kArrays, what, fmt::format("expected an array of shape (n, {})", width));
  return py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
}

// Builds the mrs-design-1 text of the arrays and parses it, so that every invariant is checked by the file reader
// and reported with its JSON path, exactly as for a file.
DesignPtr design_from_arrays(const py::object& cells, const py::object& functions, const py::object& links,
                             const py::object& labels, const py::object& energies, const std::string& name,
                             const py::object& modules) {
  std::optional<py::array_t<std::int64_t>> cell_rows;
  std::size_t n = 0;
  bool counted = false;
  const auto count = [&](std::size_t k, const char* what) {
    if (counted && k != n)
      throw InputError(kArrays, what, fmt::format("expected {} entries, one per module, found {}", n, k));
    n = k;
    counted = true;
  };
  if (!cells.is_none()) {
    cell_rows = integer_rows(cells, 3, "cells");
    count(static_cast<std::size_t>(cell_rows->shape(0)), "cells");
  }
  if (!modules.is_none()) count(modules.cast<std::size_t>(), "modules");
  if (!labels.is_none()) count(py::len(labels), "labels");
  if (!functions.is_none()) count(py::len(functions), "functions");
  if (!energies.is_none()) count(py::len(energies), "energies");
  if (!counted) throw InputError(kArrays, "", "give cells, or a module count with links");

  nlohmann::ordered_json doc;
  doc["format"] = "mrs-design-1";
  doc["name"] = name;
  std::vector<nlohmann::json> label_of(n);
  py::list label_list = labels.is_none() ? py::list() : py::list(labels);
  py::list function_list = functions.is_none() ? py::list() : py::list(functions);
  py::list energy_list = energies.is_none() ? py::list() : py::list(energies);
  auto list = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < n; ++i) {
    nlohmann::ordered_json module;
    if (labels.is_none()) {
      label_of[i] = i;
    } else {
      const py::handle l = label_list[i];
      if (py::isinstance<py::bool_>(l))
        throw InputError(kArrays, fmt::format("labels[{}]", i), "expected a non-negative integer or a string");
      if (py::isinstance<py::int_>(l)) {
        const auto v = l.cast<long long>();
        if (v < 0)
          throw InputError(kArrays, fmt::format("labels[{}]", i), "expected a non-negative integer or a string");
        label_of[i] = static_cast<std::uint64_t>(v);
      } else if (py::isinstance<py::str>(l)) {
        label_of[i] = l.cast<std::string>();
      } else {
        throw InputError(kArrays, fmt::format("labels[{}]", i), "expected a non-negative integer or a string");
      }
    }
    module["id"] = label_of[i];
    if (!functions.is_none()) {
      const py::handle f = function_list[i];
      if (py::isinstance<py::str>(f)) {
        module["functions"] = {f.cast<std::string>()};  // one function given as a plain string
      } else {
        auto names = nlohmann::json::array();
        for (const py::handle name_of : f) names.push_back(py::str(name_of).cast<std::string>());
        if (!names.empty()) module["functions"] = names;
      }
    }
    if (cell_rows) {
      const auto r = cell_rows->unchecked<2>();
      module["cell"] = {r(i, 0), r(i, 1), r(i, 2)};
    }
    if (!energies.is_none() && !energy_list[i].is_none()) module["energy"] = energy_list[i].cast<double>();
    list.push_back(std::move(module));
  }
  doc["modules"] = std::move(list);
  if (!links.is_none()) {
    const auto rows = integer_rows(links, 2, "links");
    const auto r = rows.unchecked<2>();
    auto out = nlohmann::ordered_json::array();
    for (py::ssize_t k = 0; k < rows.shape(0); ++k) {
      for (int e = 0; e < 2; ++e) {
        if (r(k, e) < 0 || static_cast<std::size_t>(r(k, e)) >= n)
          throw InputError(kArrays, fmt::format("links[{}][{}]", k, e),
                           fmt::format("expected a module index in 0..{}, found {}", n - 1, r(k, e)));
      }
      out.push_back({label_of[static_cast<std::size_t>(r(k, 0))], label_of[static_cast<std::size_t>(r(k, 1))]});
    }
    doc["links"] = std::move(out);
  }
  return std::make_shared<graph::Design>(graph::parse_design(doc.dump(), kArrays));
}

py::object label_object(const graph::ModuleLabel& label) {
  if (label.is_number()) return py::int_(label.number());
  return py::str(label.text());
}

using DesignClass = py::class_<graph::Design, DesignPtr>;

// Construction and serialisation: from arrays, files and JSON text, and back.
void bind_design_io(DesignClass& design) {
  design
      .def(py::init(&design_from_arrays), py::arg("cells") = py::none(), py::arg("functions") = py::none(),
           py::arg("links") = py::none(), py::arg("labels") = py::none(), py::arg("energies") = py::none(),
           py::arg("name") = "design", py::arg("modules") = py::none(),
           R"doc(A design from arrays: cells (n, 3) integers; functions, one list of names (or one name) per module;
links (m, 2) module indices (default: the face adjacency of the cells); labels (default 0..n-1); energies; for an
abstract design without cells give modules=n and links. Checked like a file: bad input raises mrs.InputError.)doc")
      .def_static(
          "from_file",
          [](const std::string& path) { return std::make_shared<graph::Design>(graph::read_design(path)); },
          py::arg("path"), "Reads an mrs-design-1 file ('-' is standard input).")
      .def_static(
          "from_json",
          [](const py::object& text, const std::string& source) {
            return std::make_shared<graph::Design>(graph::parse_design(json_text(text), source));
          },
          py::arg("text"), py::arg("source") = "<string>",
          "Parses mrs-design-1 JSON text (or a dict of that form); `source` names it in messages.")
      .def("to_json", &graph::format_design, "The mrs-design-1 text (what `mrs generate` writes).")
      .def(
          "to_file", [](const graph::Design& d, const std::string& path) { graph::write_design(d, path); },
          py::arg("path"), "Writes the mrs-design-1 file atomically.")
      .def("to_dot", &graph::to_dot, "Graphviz DOT text.")
      .def(
          "renamed",
          [](const graph::Design& d, std::string name) {
            return std::make_shared<graph::Design>(d.renamed(std::move(name)));
          },
          py::arg("name"));
}

// The design's contents as properties: sizes, shape predicates and per-module numpy arrays and lists.
void bind_design_properties(DesignClass& design) {
  design.def_property_readonly("name", &graph::Design::name)
      .def_property_readonly("module_count", &graph::Design::module_count)
      .def_property_readonly("link_count", &graph::Design::link_count)
      .def_property_readonly("has_cells", &graph::Design::has_cells, "True when every module has a cell.")
      .def_property_readonly("is_connected", [](const graph::Design& d) { return graph::is_connected(d); })
      .def_property_readonly("is_tree", [](const graph::Design& d) { return graph::is_tree(d); })
      .def_property_readonly(
          "cells",
          [](const graph::Design& d) -> py::object {
            if (!d.has_cells()) return py::none();
            py::array_t<std::int64_t> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(d.module_count()), 3});
            auto w = out.mutable_unchecked<2>();
            for (std::size_t i = 0; i < d.module_count(); ++i) {
              const graph::Cell c = *d.modules()[i].cell;
              w(i, 0) = c.x;
              w(i, 1) = c.y;
              w(i, 2) = c.z;
            }
            return out;
          },
          "The cells as a numpy (n, 3) int64 array, row i for module i; None when some module has no cell.")
      .def_property_readonly(
          "links",
          [](const graph::Design& d) {
            py::array_t<std::int64_t> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(d.link_count()), 2});
            auto w = out.mutable_unchecked<2>();
            for (std::size_t k = 0; k < d.link_count(); ++k) {
              w(k, 0) = d.links()[k].a.value;
              w(k, 1) = d.links()[k].b.value;
            }
            return out;
          },
          "The links as a numpy (m, 2) int64 array of module indices, each row a < b, sorted.")
      .def_property_readonly(
          "functions",
          [](const graph::Design& d) {
            py::list out;
            for (const auto& module : d.modules()) out.append(py::cast(module.functions.names()));
            return out;
          },
          "Per module, its sorted function names.")
      .def_property_readonly(
          "labels",
          [](const graph::Design& d) {
            py::list out;
            for (const auto& module : d.modules()) out.append(label_object(module.label));
            return out;
          },
          "Per module, its label as the file gives it (an int or a str).")
      .def_property_readonly(
          "energies",
          [](const graph::Design& d) {
            py::list out;
            for (const auto& module : d.modules())
              out.append(module.energy ? py::object(py::float_(*module.energy)) : py::object(py::none()));
            return out;
          },
          "Per module, its residual energy or None.");
}

// Looking modules up by label, and the Python protocol (len, ==, repr).
void bind_design_lookup(DesignClass& design) {
  design
      .def(
          "index_of",
          [](const graph::Design& d, const py::object& label) -> py::object {
            std::optional<graph::ModuleId> id;
            if (py::isinstance<py::int_>(label) && !py::isinstance<py::bool_>(label) && label.cast<long long>() >= 0)
              id = d.find(graph::ModuleLabel(label.cast<std::uint64_t>()));
            else if (py::isinstance<py::str>(label))
              id = d.find(graph::ModuleLabel(label.cast<std::string>()));
            if (!id) return py::none();
            return py::int_(id->value);
          },
          py::arg("label"), "The index of the module with this label, or None.")
      .def("__len__", &graph::Design::module_count)
      .def(
          "__eq__", [](const graph::Design& a, const graph::Design& b) { return a == b; }, py::is_operator())
      .def("__repr__", [](const graph::Design& d) {
        return fmt::format("<mrs.Design '{}': {} modules, {} links{}>", d.name(), d.module_count(), d.link_count(),
                           d.has_cells() ? ", lattice" : "");
      });
}

// Module-level functions that make designs: the catalogue and random contractions.
void bind_generators(py::module_& m) {
  m.def(
      "generate",
      [](const std::string& kind, std::size_t modules, std::uint64_t seed) {
        return std::make_shared<graph::Design>(graph::make_design(kind, modules, seed));
      },
      py::arg("kind"), py::arg("modules"), py::arg("seed") = 1,
      "A catalogue morphology or a seeded generator, as `mrs generate KIND --modules N --seed S`.");
  m.def(
      "kinds",
      [] {
        py::list out;
        for (const auto& e : graph::catalogue()) {
          py::dict row;
          row["name"] = std::string(e.name);
          row["scenario"] = std::string(e.scenario);
          row["min_modules"] = e.min_modules;
          row["max_modules"] = e.max_modules;
          row["seeded"] = e.seeded;
          row["description"] = std::string(e.description);
          out.append(row);
        }
        return out;
      },
      "Every kind mrs.generate knows, with its module range.");
  m.def(
      "random_contraction",
      [](const DesignPtr& super, std::size_t modules, std::uint64_t seed) {
        if (super->empty() || !graph::is_connected(*super))
          throw InputError("contraction", "super", "expected a connected super-design");
        return std::make_shared<graph::Design>(graph::random_contraction(*super, modules, seed));
      },
      py::arg("super"), py::arg("modules"), py::arg("seed") = 1,
      "A tree of exactly `modules` modules that embeds in the connected design `super` by construction.");
}

}  // namespace

void bind_graph(py::module_& m) {
  DesignClass design(m, "Design", R"doc(
A design: modules (dense indices 0..n-1, each with a label, functions and optionally a lattice cell and an
energy) and undirected links. Immutable. Build one from a file, from mrs-design-1 JSON text, from numpy
arrays or with mrs.generate.
)doc");
  bind_design_io(design);
  bind_design_properties(design);
  bind_design_lookup(design);
  bind_generators(m);
}

}  // namespace mrs::python
