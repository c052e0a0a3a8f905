# SPDX-License-Identifier: BSD-3-Clause
# The `mrs` tool. No algorithm lives here: each command parses its flags, calls a layer and prints.
# Every cli/src/commands/*.cpp registers itself (see registry.hpp), so adding a command touches no other file.
file(GLOB_RECURSE cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_executable(mrs ${cli_sources})
target_include_directories(mrs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set(mrs_cli_layers mrs::core mrs::graph mrs::render)
foreach(layer IN ITEMS proofs embedding decision planning clustering controller campaign)
  if(TARGET mrs::${layer})
    list(APPEND mrs_cli_layers mrs::${layer})
    string(TOUPPER ${layer} upper)
    target_compile_definitions(mrs PRIVATE MRS_HAVE_${upper}=1)
  endif()
endforeach()
target_link_libraries(mrs PRIVATE ${mrs_cli_layers} CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json mrs_warnings)
