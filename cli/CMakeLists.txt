# SPDX-License-Identifier: BSD-3-Clause
# The `mrs` tool. No algorithm lives here: each command parses its flags, calls a layer and prints.
# Every cli/src/commands/*.cpp registers itself (see registry.hpp), so adding a command touches no other file.
#
# Two executables (src/front.hpp): `mrs-full` has every command and links every layer (OMPL, Open MPI, ... through
# planning and campaign); `mrs`, the one users and tests run, has only the commands listed in mrs_front_commands,
# linked to the layers they need, and hands every other command to mrs-full by execv. So `mrs embed` does not load
# the 22 shared libraries of the planners and the MPI runner (embedding/README.md, "Start-up").
include(GNUInstallDirs)
file(GLOB_RECURSE cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
list(REMOVE_ITEM cli_sources "${CMAKE_CURRENT_SOURCE_DIR}/src/front.cpp")
add_executable(mrs_full ${cli_sources})
set_target_properties(mrs_full PROPERTIES OUTPUT_NAME mrs-full)
set(mrs_cli_layers mrs::core mrs::graph mrs::render)
foreach(layer IN ITEMS proofs embedding decision planning clustering controller campaign)
  if(TARGET mrs::${layer})
    list(APPEND mrs_cli_layers mrs::${layer})
    string(TOUPPER ${layer} upper)
    target_compile_definitions(mrs_full PRIVATE MRS_HAVE_${upper}=1)
  endif()
endforeach()
target_include_directories(mrs_full PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mrs_full PRIVATE ${mrs_cli_layers} CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json mrs_warnings)

# The front: these commands' files compile into it as they are (each guards itself with MRS_HAVE_<LAYER>).
set(mrs_front_commands embed generate show)
set(mrs_front_sources src/main.cpp src/registry.cpp src/front.cpp)
foreach(command IN LISTS mrs_front_commands)
  list(APPEND mrs_front_sources src/commands/${command}.cpp)
endforeach()
add_executable(mrs ${mrs_front_sources})
target_include_directories(mrs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(mrs PRIVATE MRS_CLI_FRONT=1)
set(mrs_front_layers mrs::core mrs::graph)
foreach(layer IN ITEMS proofs embedding)
  if(TARGET mrs::${layer})
    list(APPEND mrs_front_layers mrs::${layer})
    string(TOUPPER ${layer} upper)
    target_compile_definitions(mrs PRIVATE MRS_HAVE_${upper}=1)
  endif()
endforeach()
target_link_libraries(mrs PRIVATE ${mrs_front_layers} CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json mrs_warnings)
# Building (or testing) mrs builds mrs-full beside it, which the front needs for every other command.
add_dependencies(mrs mrs_full)

install(TARGETS mrs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS mrs_full RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/mrs)
