# SPDX-License-Identifier: BSD-3-Clause
# mrs::render: SVG pictures of designs (isometric cubes, 2-D layouts, plan frames) and small line/bar charts.
mrs_add_layer(NAME render PUBLIC_DEPS mrs::graph PRIVATE_DEPS fmt::fmt)

# The 3-D viewer page (`mrs view`): viewer/viewer.html and Debian's three.js (libjs-three, r111) with its
# OrbitControls, embedded into the library at build time, so that the tool needs neither at run time. Without
# libjs-three at build time the tool still builds and `mrs view` says what is missing.
set(MRS_THREE_DIR "/usr/share/javascript/three" CACHE PATH "Where Debian's libjs-three installs three.js")
set(three_js "${MRS_THREE_DIR}/three.min.js")
set(orbit_js "${MRS_THREE_DIR}/examples/js/controls/OrbitControls.js")
if(NOT EXISTS "${three_js}" OR NOT EXISTS "${orbit_js}")
  message(WARNING "three.js not found in ${MRS_THREE_DIR} (Debian package libjs-three): `mrs view` will refuse to run")
endif()
set(three_dependencies "")
foreach(file IN ITEMS "${three_js}" "${orbit_js}")
  if(EXISTS "${file}")
    list(APPEND three_dependencies "${file}")
  endif()
endforeach()
set(viewer_assets "${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp")
set(viewer_template "${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.html")
add_custom_command(
  OUTPUT "${viewer_assets}"
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${viewer_assets}"
          "-DFILES=viewer_template=${viewer_template}|three_js=${three_js}|orbit_controls_js=${orbit_js}"
          -P "${PROJECT_SOURCE_DIR}/cmake/MrsEmbedText.cmake"
  DEPENDS "${viewer_template}" "${PROJECT_SOURCE_DIR}/cmake/MrsEmbedText.cmake" ${three_dependencies}
  COMMENT "Embedding the viewer page and three.js"
  VERBATIM)
target_sources(mrs_render PRIVATE "${viewer_assets}")
