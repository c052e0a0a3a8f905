# SPDX-License-Identifier: BSD-3-Clause
# mrs::core: what every layer shares and nothing else: the input-error type, MRS_ASSERT, atomic file writes, the
# JSON cursor, and the generated version header <mrs/version.hpp>.
mrs_add_layer(NAME core PUBLIC_DEPS nlohmann_json::nlohmann_json PRIVATE_DEPS fmt::fmt)
configure_file(version.hpp.in ${PROJECT_BINARY_DIR}/generated/include/mrs/version.hpp @ONLY)
target_include_directories(mrs_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>)
install(FILES ${PROJECT_BINARY_DIR}/generated/include/mrs/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mrs)
