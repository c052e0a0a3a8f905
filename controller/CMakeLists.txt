# SPDX-License-Identifier: BSD-3-Clause
# mrs::controller: the system controller (docs/design/controller.md, the thesis' whole loop): sensing -> decisions ->
# embedding and assignment -> checked plan -> checked RUN clusters -> packets, actions and energy, period by period.
mrs_add_layer(NAME controller
              PUBLIC_DEPS mrs::decision mrs::embedding mrs::planning mrs::clustering mrs::proofs mrs::graph
              PRIVATE_DEPS mrs::core fmt::fmt nlohmann_json::nlohmann_json)
