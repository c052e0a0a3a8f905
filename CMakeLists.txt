# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.25)
project(mrs VERSION 0.1.0 DESCRIPTION "Self-reconfigurable modular robots: embedding, planning, clustering, decision" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MRS_BUILD_TOOL "Build the mrs command-line tool" ON)
option(MRS_BUILD_TESTS "Build the unit and property tests (needs the tool, GoogleTest and rapidcheck)" ON)
option(MRS_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MRS_BUILD_FUZZ "Build the fuzz targets with libFuzzer (clang); without it they build as corpus replay tests" OFF)
set(MRS_SKIP_LAYERS "" CACHE STRING "Layers to leave out of this build tree (a developer's partial build)")
option(MRS_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# ccache, when installed (scripts/install-deps.sh installs it), makes rebuilds of the three CI presets cheap.
find_program(MRS_CCACHE ccache)
if(MRS_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${MRS_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(MrsWarnings)   # mrs_warnings: a private, never exported interface target
include(MrsLayer)      # mrs_add_layer(): one library per layer folder, installed and exported

find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
if(MRS_BUILD_TOOL)
  find_package(CLI11 REQUIRED)
endif()
if(MRS_BUILD_TESTS AND NOT MRS_BUILD_TOOL)
  message(FATAL_ERROR "MRS_BUILD_TESTS needs MRS_BUILD_TOOL (the CLI tests run the tool)")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# `mrs sweep` under mpirun (docs/design/campaigns.md): on by default where OpenMPI is found (scripts/install-deps.sh
# installs it).
find_package(MPI COMPONENTS CXX QUIET)
option(MRS_WITH_MPI "Build mrs sweep's MPI runner (needs OpenMPI: libopenmpi-dev)" ${MPI_CXX_FOUND})
if(MRS_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "MRS_WITH_MPI is ON but no MPI was found: install libopenmpi-dev openmpi-bin (scripts/install-deps.sh)")
endif()

# The Python package mrs (python/): on where Debian's pybind11 is found. Its extension module links the static
# layers, so they are built position-independent then. The module is for Debian's /usr/bin/python3 unless
# PYTHON_EXECUTABLE says otherwise (pip passes its own; a pyenv shim first on PATH is not what pip runs).
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the package mrs is built for")
endif()
if(NOT DEFINED MRS_BUILD_PYTHON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
option(MRS_BUILD_PYTHON "Build the Python package mrs (needs pybind11-dev and python3-dev)" ${pybind11_FOUND})
if(MRS_BUILD_PYTHON)
  find_package(pybind11 2.6 CONFIG REQUIRED)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

if(MRS_SANITIZE)
  # Sanitizers must reach every object, the libraries' too, so this one flag is global on purpose.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(core)
add_subdirectory(graph)
add_subdirectory(render)
foreach(layer IN ITEMS proofs embedding decision planning clustering controller)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt" AND NOT layer IN_LIST MRS_SKIP_LAYERS)
    add_subdirectory(${layer})
  endif()
endforeach()
# campaign/ (mrs sweep) uses every layer below the tool.
set(mrs_campaign_ok ON)
foreach(layer IN ITEMS proofs embedding decision planning clustering controller campaign)
  if(NOT EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt" OR layer IN_LIST MRS_SKIP_LAYERS)
    set(mrs_campaign_ok OFF)
  endif()
endforeach()
if(mrs_campaign_ok)
  add_subdirectory(campaign)
endif()
if(MRS_BUILD_PYTHON)
  if(NOT mrs_campaign_ok)
    message(FATAL_ERROR "MRS_BUILD_PYTHON needs every layer (MRS_SKIP_LAYERS is '${MRS_SKIP_LAYERS}')")
  endif()
  add_subdirectory(python)
endif()
if(MRS_BUILD_TOOL)
  add_subdirectory(cli)
endif()
include(MrsInstall)

if(MRS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  add_subdirectory(tests)
endif()

add_subdirectory(fuzz)

if(MRS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
