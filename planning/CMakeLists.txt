# SPDX-License-Identifier: BSD-3-Clause
# mrs::planning: reconfiguration plans on the cubic lattice (SPEC §5). OMPL stays private (planning/src only).
find_package(ompl REQUIRED)
set(mrs_planning_public mrs::graph mrs::proofs)
if(TARGET mrs::embedding)
  list(APPEND mrs_planning_public mrs::embedding)
endif()
mrs_add_layer(NAME planning PUBLIC_DEPS ${mrs_planning_public}
              PRIVATE_DEPS mrs::core nlohmann_json::nlohmann_json ${OMPL_LIBRARIES})
target_include_directories(mrs_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
if(TARGET mrs::embedding)
  target_compile_definitions(mrs_planning PRIVATE MRS_PLANNING_HAVE_EMBEDDING=1)
endif()
