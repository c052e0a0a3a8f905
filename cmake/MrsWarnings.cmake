# Warnings go through a private interface target so that they never leak to consumers.
add_library(mrs_warnings INTERFACE)
target_compile_options(mrs_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough)
