# SPDX-License-Identifier: BSD-3-Clause
# mrs::planning_internal: some tests reach private parts of the layer (planning/src: repair.hpp, shorten.hpp, ...).
mrs_add_test_suite(planning LIBS mrs::planning mrs::planning_internal mrs::proofs mrs::graph mrs::core)

# Planner Arena: Debian's converter (ompl-demos) turns an OMPL benchmark log of mrs into its SQLite database.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME planning.ompl_plannerarena_conversion
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/ompl_arena_test.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/ompl_polycube6.log)
  set_tests_properties(planning.ompl_plannerarena_conversion PROPERTIES LABELS planning SKIP_RETURN_CODE 77)
endif()
