# SPDX-License-Identifier: BSD-3-Clause
# mrs::campaign — campaign files, grid expansion, the job kinds, the thread and MPI runners and the report.
# It uses every layer below the tool, and the brute-force embedding oracle of tests/support through the library
# target fuzz/embed defines for it (mrs_fuzz_embed_oracle; one source file, compiled once per build tree).
# Not installed: the oracle is a build-tree library, and MPI is an optional private dependency.
file(GLOB campaign_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(mrs_campaign STATIC ${campaign_sources})
add_library(mrs::campaign ALIAS mrs_campaign)
target_include_directories(mrs_campaign PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(mrs_campaign PUBLIC cxx_std_20)
target_link_libraries(mrs_campaign
  PUBLIC mrs::core nlohmann_json::nlohmann_json
  PRIVATE mrs::graph mrs::proofs mrs::embedding mrs::planning mrs::clustering mrs::decision mrs::controller mrs::render
          mrs_fuzz_embed_oracle fmt::fmt mrs_warnings)
if(MRS_WITH_MPI)
  target_link_libraries(mrs_campaign PRIVATE MPI::MPI_CXX)
  target_compile_definitions(mrs_campaign PRIVATE MRS_WITH_MPI=1)
endif()
