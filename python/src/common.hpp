// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared by every binding file: designs held by shared pointers, long calls run with the GIL released and
// stopped by Ctrl-C, JSON values turned into Python objects, and the registration function of each layer.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "mrs/core/deadline.hpp"
#include "mrs/core/error.hpp"
#include "mrs/core/name_table.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/graph/design.hpp"

namespace mrs::python {

namespace py = pybind11;

// The value of `table` named `name`, or an InputError at `command`'s `field`: "unknown WHAT 'name'; expected one of
// a, b or c" (every argument of the package that names a choice is checked against its one table).
template <class E, std::size_t N>
E named(const std::array<NameRow<E>, N>& table, const std::string& name, const char* command, const char* field,
        const char* what) {
  if (const auto value = value_named(table, name)) return *value;
  throw InputError(command, field,
                   std::string("unknown ") + what + " '" + name + "'; expected one of " + name_list(table));
}

/// Designs are immutable; Python objects share them, and so does a call still running after Ctrl-C.
using DesignPtr = std::shared_ptr<graph::Design>;

/// One decision of mrs.embed with the designs it was made on (its JSON names modules by their labels).
struct EmbedAnswer {
  DesignPtr sub;
  DesignPtr super;
  embedding::EmbedResult result;
};

/// Runs `work` (a callable owning everything it reads) on its own thread while this thread, without the GIL,
/// waits for it and, every 20 ms, takes the GIL back to run Python's signal handlers (PyErr_CheckSignals). When a
/// handler raises (Ctrl-C: KeyboardInterrupt), the exception goes to the caller at once; the abandoned call runs
/// on in the background until it ends, on data it owns, and its result is dropped. For calls that take no
/// deadline (clustering, campaigns); the others use run_cancellable. Exceptions of `work` (mrs::InputError) are
/// rethrown here, under the GIL, where pybind11 translates them.
template <class Work>
auto run_interruptible(Work work) -> std::invoke_result_t<Work&> {
  using Result = std::invoke_result_t<Work&>;
  auto task = std::make_shared<std::packaged_task<Result()>>(std::move(work));
  std::future<Result> done = task->get_future();
  {
    py::gil_scoped_release release;
    std::thread([task] { (*task)(); }).detach();
    while (done.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
  }
  return done.get();
}

/// The same for calls that take an mrs::Deadline: `work(deadline)` gets `time_limit` seconds from now (none:
/// no time) with a cancel flag that Ctrl-C raises. Then this waits (up to a second) for the call to see the
/// flag and return, so that the computation stops with the KeyboardInterrupt instead of running on.
template <class Work>
auto run_cancellable(std::optional<double> time_limit, Work work) -> std::invoke_result_t<Work&, const Deadline&> {
  using Result = std::invoke_result_t<Work&, const Deadline&>;
  auto cancel = std::make_shared<std::atomic<bool>>(false);
  const Deadline deadline = (time_limit ? Deadline::after(*time_limit) : Deadline{}).cancelled_by(cancel);
  auto task = std::make_shared<std::packaged_task<Result()>>(
      [work = std::move(work), deadline]() mutable { return work(deadline); });
  std::future<Result> done = task->get_future();
  {
    py::gil_scoped_release release;
    std::thread([task] { (*task)(); }).detach();
    while (done.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        cancel->store(true);
        {
          py::gil_scoped_release wait;
          done.wait_for(std::chrono::seconds(1));
        }
        throw py::error_already_set();
      }
    }
  }
  return done.get();
}

/// run_cancellable for a layer's entry point over Params: `solve(p)` on a copy `p` of `params` whose deadline is
/// the one run_cancellable builds from `time_limit`.
template <class Params, class Solve>
auto run_with_deadline(std::optional<double> time_limit, const Params& params, Solve solve) {
  return run_cancellable(time_limit, [params, solve = std::move(solve)](const Deadline& deadline) {
    Params p = params;
    p.deadline = deadline;
    return solve(p);
  });
}

/// A JSON value as the Python object json.loads would give (objects keep their key order).
template <class Json>
py::object to_python(const Json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(value.template get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(value.template get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(value.template get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(value.template get<double>());
    case nlohmann::json::value_t::string:
      return py::str(value.template get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const auto& item : value) list.append(to_python(item));
      return list;
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (auto it = value.begin(); it != value.end(); ++it) dict[py::str(it.key())] = to_python(it.value());
      return dict;
    }
    default:
      return py::none();  // binary and discarded values never occur in mrs's JSON
  }
}

/// Module indices as a numpy int64 array.
inline py::array_t<std::int64_t> ids_array(const std::vector<graph::ModuleId>& ids) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(ids.size()));
  auto w = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < ids.size(); ++i) w(i) = ids[i].value;
  return out;
}

/// JSON text of a Python value: a str is taken as the text itself, anything else goes through json.dumps.
std::string json_text(const py::handle& value);

void bind_graph(py::module_& m);
void bind_embedding(py::module_& m);
void bind_planning(py::module_& m);
void bind_proofs(py::module_& m);
void bind_clustering(py::module_& m);
void bind_decision(py::module_& m);
void bind_campaign(py::module_& m);

}  // namespace mrs::python
