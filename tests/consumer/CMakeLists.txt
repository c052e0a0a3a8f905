# SPDX-License-Identifier: BSD-3-Clause
# A project outside the mrs tree that uses the installed package, as a library user would. It is not part of the mrs
# build: scripts/consumer_test.sh installs mrs into a temporary prefix, then configures, builds and runs this project
# against it.
cmake_minimum_required(VERSION 3.25)
project(mrs_consumer LANGUAGES CXX)
find_package(mrs 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mrs::embedding mrs::campaign)
