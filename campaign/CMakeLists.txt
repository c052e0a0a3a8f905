# SPDX-License-Identifier: BSD-3-Clause
# mrs::campaign — campaign files, grid expansion, the job kinds, the thread and MPI runners and the report.
# It uses every layer below the tool (the oracle kinds the brute-force oracles of mrs::proofs) and MPI when found;
# it is installed and exported like the other layers (mrsConfig.cmake finds MPI when this build used it).
mrs_add_layer(NAME campaign
              PUBLIC_DEPS mrs::core nlohmann_json::nlohmann_json
              PRIVATE_DEPS mrs::graph mrs::proofs mrs::embedding mrs::planning mrs::clustering mrs::decision
                           mrs::controller mrs::render fmt::fmt)
if(MRS_WITH_MPI)
  target_link_libraries(mrs_campaign PRIVATE MPI::MPI_CXX)
  target_compile_definitions(mrs_campaign PRIVATE MRS_WITH_MPI=1)
endif()
