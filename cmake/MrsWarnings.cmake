# SPDX-License-Identifier: BSD-3-Clause
# Warnings go through a private interface target so that they never leak to consumers.
add_library(mrs_warnings INTERFACE)
target_compile_options(mrs_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough)
# GCC 12 at -O2/-O3 reports both inside libstdc++ 12's own headers once they are inlined into our code, false
# positives in code we do not own (measured on the release preset, every translation unit compiled with both on:
# 76 warnings in 16 files of core, proofs, campaign, cli, test support and the tests, none in our own lines):
# - -Wrestrict at bits/char_traits.h:431, the __builtin_memcpy of std::string's _M_replace reached from
#   `"literal" + std::string` (e.g. core/src/atomic_file.cpp): GCC bugs 105329 and 105651;
# - -Wnull-dereference at streambuf:490/493 (gptr/egptr), std::string built from std::istreambuf_iterator when
#   a file is read whole (e.g. campaign/src/runner.cpp), the GCC 12 false positive also met by nlohmann/json
# (nlohmann/json#3525) and SFML (SFML/SFML#2100). So they are off for GCC 12 only, project-wide (per target would be
# nearly every target). Other compilers (clang in the fuzz preset) keep them.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(mrs_warnings INTERFACE -Wno-null-dereference -Wno-restrict)
endif()
