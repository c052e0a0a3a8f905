// SPDX-License-Identifier: BSD-3-Clause
// The extension module mrs._mrs behind the Python package mrs (python/mrs/__init__.py re-exports it). Bad input
// raises mrs.InputError, a ValueError whose message is the tool's (`mrs: ` aside).

#include "common.hpp"
#include "mrs/core/error.hpp"
#include "mrs/version.hpp"

PYBIND11_MODULE(_mrs, m) {
  namespace mp = mrs::python;
  m.doc() = "mrs: self-reconfigurable modular robots (embedding, planning, clustering, decision), checked";
  static mp::py::exception<mrs::InputError> input_error(m, "InputError", PyExc_ValueError);
  mp::py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const mrs::InputError& e) {
      mp::py::object error = mp::py::reinterpret_borrow<mp::py::object>(input_error.ptr())(e.what());
      // The parts of the message, for programs: the file, the position in it and what was expected.
      error.attr("source") = e.source();
      error.attr("position") = e.position();
      error.attr("expected") = e.message();
      PyErr_SetObject(input_error.ptr(), error.ptr());
    }
  });
  m.attr("__version__") = mrs::kVersion;
  mp::bind_graph(m);
  mp::bind_embedding(m);
  mp::bind_planning(m);
  mp::bind_proofs(m);
  mp::bind_clustering(m);
  mp::bind_decision(m);
  mp::bind_campaign(m);
}
