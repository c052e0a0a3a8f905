// SPDX-License-Identifier: BSD-3-Clause
// mrs.cluster: RUN (cliques, clusters, the inter- and intra-cluster trees) on one design, checked by the
// independent cluster checker.

#include <fmt/format.h>

#include <stdexcept>

#include "common.hpp"
#include "mrs/clustering/run.hpp"
#include "mrs/clustering/scenario.hpp"
#include "mrs/core/error.hpp"

namespace mrs::python {

namespace {

namespace cl = mrs::clustering;

/// One RUN with the design it ran on.
struct ClusterAnswer {
  DesignPtr design;
  cl::RunResult result;
  std::string energy_note;
};

template <class T>
py::array_t<std::int64_t> int_array(const std::vector<T>& values) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(values.size()));
  auto w = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if constexpr (std::is_same_v<T, graph::ModuleId>)
      w(i) = values[i].value;
    else
      w(i) = static_cast<std::int64_t>(values[i]);
  }
  return out;
}

py::dict tree_dict(const cl::Tree& tree) {
  py::dict out;
  out["root"] = tree.root.value;
  out["members"] = int_array(tree.members);
  out["parent"] = int_array(tree.parent);
  out["depth"] = int_array(tree.depth);
  out["cost"] = py::array_t<double>(static_cast<py::ssize_t>(tree.cost.size()), tree.cost.data());
  return out;
}

// mrs.ClusterResult: the arrays and trees of one RUN, read-only.
void bind_cluster_result(py::module_& m) {
  py::class_<ClusterAnswer, std::shared_ptr<ClusterAnswer>>(m, "ClusterResult", "The answer of mrs.cluster.")
      .def_property_readonly(
          "cliques", [](const ClusterAnswer& a) { return int_array(a.result.cliques); },
          "The cluster heads (module indices, sorted).")
      .def_property_readonly(
          "cluster_of", [](const ClusterAnswer& a) { return int_array(a.result.cluster_of); },
          "Per module, the index into `cliques` of its cluster.")
      .def_property_readonly("hops_to_clique",
                             [](const ClusterAnswer& a) { return int_array(a.result.hops_to_clique); })
      .def_property_readonly(
          "neighbour_counts", [](const ClusterAnswer& a) { return int_array(a.result.neighbour_counts); },
          "|M_i| per module.")
      .def_property_readonly(
          "intra_parent", [](const ClusterAnswer& a) { return int_array(a.result.intra_parent); },
          "Per module, its parent in its intra-cluster tree (itself for a clique).")
      .def_property_readonly("intra_depth", [](const ClusterAnswer& a) { return int_array(a.result.intra_depth); })
      .def_property_readonly(
          "inter_parent", [](const ClusterAnswer& a) { return int_array(a.result.inter_parent); },
          "Per module, its parent in the inter-cluster tree (itself for the root and non-members).")
      .def_property_readonly("on_inter_tree",
                             [](const ClusterAnswer& a) {
                               py::array_t<bool> out(static_cast<py::ssize_t>(a.result.on_inter_tree.size()));
                               auto w = out.mutable_unchecked<1>();
                               for (std::size_t i = 0; i < a.result.on_inter_tree.size(); ++i)
                                 w(i) = a.result.on_inter_tree[i];
                               return out;
                             })
      .def_property_readonly("inter_tree", [](const ClusterAnswer& a) { return tree_dict(a.result.inter_tree); })
      .def_property_readonly("intra_trees",
                             [](const ClusterAnswer& a) {
                               py::list out;
                               for (const auto& t : a.result.intra_trees) out.append(tree_dict(t));
                               return out;
                             })
      .def_property_readonly(
          "fallback", [](const ClusterAnswer& a) { return a.result.fallback; },
          "True when no module met Eq. 4.1-4.3 and the most energetic module became the clique.")
      .def_property_readonly("note", [](const ClusterAnswer& a) { return a.result.note; })
      .def_property_readonly("energy_note", [](const ClusterAnswer& a) { return a.energy_note; })
      .def_property_readonly(
          "verified", [](const ClusterAnswer&) { return true; },
          "Always True: mrs.cluster returns only clusters the independent checker accepted.")
      .def("__repr__", [](const ClusterAnswer& a) {
        return fmt::format("<mrs.ClusterResult {} cliques over {} modules>", a.result.cliques.size(),
                           a.result.cluster_of.size());
      });
}

// mrs.cluster: RUN on one design, energies and action counts as `mrs cluster` takes them, checked before it returns.
void bind_cluster(py::module_& m) {
  m.def(
      "cluster",
      [](const DesignPtr& design, int n, int N, long long T, double I, std::optional<double> energy,
         const py::object& actions, double packet_cost, double receive_cost, double action_cost,
         const std::string& accounting, const std::string& medium) {
        cl::RunParams params;
        params.hops = n;
        params.neighbour_threshold = N;
        params.action_threshold = T;
        params.energy_threshold = I;
        params.energy.packet_sent = packet_cost;
        params.energy.packet_received = receive_cost;
        params.energy.action = action_cost;
        if (accounting != "protocol" && accounting != "thesis")
          throw InputError("cluster", "accounting",
                           fmt::format("unknown accounting '{}'; expected protocol or thesis", accounting));
        if (medium != "links" && medium != "broadcast")
          throw InputError("cluster", "medium",
                           fmt::format("unknown medium '{}'; expected links or broadcast", medium));
        params.energy.accounting = accounting == "thesis" ? cl::Accounting::thesis : cl::Accounting::protocol;
        params.energy.medium = medium == "broadcast" ? cl::Medium::broadcast : cl::Medium::links;
        const std::size_t count = design->module_count();
        // As `mrs cluster`: the file's energies, else `energy`, else Table 4.1's E/mu for this mu (said in
        // energy_note).
        auto answer = std::make_shared<ClusterAnswer>();
        cl::ModuleState state;
        const double table_energy = cl::roombots_budget(std::max<std::size_t>(count, 1)).module_energy;
        std::size_t defaulted = 0;
        for (const auto& module : design->modules()) {
          if (module.energy)
            state.residual_energy.push_back(*module.energy);
          else if (energy)
            state.residual_energy.push_back(*energy);
          else {
            state.residual_energy.push_back(table_energy);
            ++defaulted;
          }
        }
        if (defaulted > 0) {
          answer->energy_note = fmt::format(
              "{} module{} without energy start with {:g} units (Table 4.1's E/mu for mu = {}); "
              "pass energy= to choose",
              defaulted, defaulted == 1 ? "" : "s", table_energy, count);
        }
        if (py::isinstance<py::int_>(actions)) {
          const auto a = actions.cast<long long>();
          if (a < 0 || a > 4'294'967'295LL) throw InputError("cluster", "actions", "expected a count in 0..4294967295");
          state.actions.assign(count, static_cast<std::uint32_t>(a));
        } else {
          for (const py::handle a : actions) {
            const auto v = a.cast<long long>();
            if (v < 0 || v > 4'294'967'295LL)
              throw InputError("cluster", "actions", "expected counts in 0..4294967295");
            state.actions.push_back(static_cast<std::uint32_t>(v));
          }
        }
        cl::validate(*design, params, state, "cluster");
        answer->design = design;
        answer->result = run_interruptible([design, params, state] {
          cl::RunResult r = cl::run(*design, params, state);
          if (const auto problem = cl::verify(*design, r, state))
            throw std::logic_error("RUN produced clusters the checker rejects: " + *problem);
          return r;
        });
        return answer;
      },
      py::arg("design"), py::arg("n") = 3, py::arg("N") = 3, py::arg("T") = 6, py::arg("I") = 0.0,
      py::arg("energy") = py::none(), py::arg("actions") = 0, py::arg("packet_cost") = 0.2,
      py::arg("receive_cost") = 0.0, py::arg("action_cost") = 0.8, py::arg("accounting") = "protocol",
      py::arg("medium") = "links",
      R"doc(RUN on one design, as `mrs cluster`: cliques by Eq. 4.1-4.3 (n hops, N neighbours, T actions, I energy),
clusters, the inter-cluster tree and one energy-balanced tree per cluster, checked by the independent cluster
checker. `actions` is one count for every module or one per module (e.g. mrs.plan(...).actions).)doc");
}

}  // namespace

void bind_clustering(py::module_& m) {
  bind_cluster_result(m);
  bind_cluster(m);
}

}  // namespace mrs::python
