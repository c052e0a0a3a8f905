# SPDX-License-Identifier: BSD-3-Clause
# mrs::campaign and `mrs sweep`: format errors, expansion ids, resume after a kill, thread-count and MPI
# independence (mpirun -np 2, when MPI is built), oracle jobs and the report. Label: campaign.
if(TARGET mrs::campaign)
  mrs_add_test_suite(campaign LIBS mrs::campaign mrs::embedding mrs::planning mrs::core)
  find_program(MRS_MPIRUN NAMES mpirun mpiexec)
  target_compile_definitions(mrs_campaign_tests PRIVATE MRS_TOOL="$<TARGET_FILE:mrs>"
    MRS_MPIRUN="$<IF:$<BOOL:${MRS_WITH_MPI}>,${MRS_MPIRUN},>")
  add_dependencies(mrs_campaign_tests mrs)
endif()
