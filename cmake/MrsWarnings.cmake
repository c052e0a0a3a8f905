# SPDX-License-Identifier: BSD-3-Clause
# Warnings go through a private interface target so that they never leak to consumers.
add_library(mrs_warnings INTERFACE)
target_compile_options(mrs_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough)
# GCC 12 reports -Wnull-dereference and -Wrestrict inside libstdc++'s std::string and nlohmann::json when they are
# inlined into our code at -O2/-O3 (GCC bugs 105329, 105651): false positives in code we do not own, so they are
# off for GCC 12 only. Other compilers (clang in the fuzz preset) keep them.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(mrs_warnings INTERFACE -Wno-null-dereference -Wno-restrict)
endif()
