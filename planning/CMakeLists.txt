# SPDX-License-Identifier: BSD-3-Clause
# mrs::planning: reconfiguration plans on the cubic lattice (docs/design/planning.md). OMPL stays private (planning/src
# only). The embedding layer is not a dependency: its witnesses reach planning as data (PlanParams::witness), and what
# asks the embedding first lives above both (controller/).
find_package(ompl REQUIRED)
mrs_add_layer(NAME planning PUBLIC_DEPS mrs::graph mrs::proofs
              PRIVATE_DEPS mrs::core nlohmann_json::nlohmann_json ${OMPL_LIBRARIES})
target_include_directories(mrs_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
