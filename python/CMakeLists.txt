# SPDX-License-Identifier: BSD-3-Clause
# The Python package mrs: the extension module mrs._mrs (pybind11, from Debian's pybind11-dev) over the static
# layers, and the pure-Python package python/mrs/. Built by `pip install --no-build-isolation .` (setup.py drives
# this file) or by any build tree with MRS_BUILD_PYTHON=ON; `cmake --install` puts the package into
# <prefix>/${MRS_PYTHON_INSTALL_DIR} (a venv's site-packages when the prefix is the venv).
pybind11_add_module(mrs_python MODULE NO_EXTRAS
  src/module.cpp src/graph.cpp src/embedding.cpp src/planning.cpp src/proofs.cpp src/clustering.cpp
  src/decision.cpp src/campaign.cpp)
set_target_properties(mrs_python PROPERTIES OUTPUT_NAME _mrs LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/mrs)
target_link_libraries(mrs_python PRIVATE mrs::graph mrs::proofs mrs::embedding mrs::planning mrs::controller mrs::clustering
                                         mrs::decision mrs::campaign fmt::fmt mrs_warnings)

# The package folder in the build tree, importable with PYTHONPATH=<build>/python.
configure_file(mrs/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/mrs/__init__.py COPYONLY)

set(MRS_PYTHON_INSTALL_DIR "lib/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/site-packages" CACHE STRING
    "Where cmake --install puts the package mrs, relative to the prefix (the layout of a venv)")
install(TARGETS mrs_python LIBRARY DESTINATION ${MRS_PYTHON_INSTALL_DIR}/mrs COMPONENT python)
install(FILES mrs/__init__.py DESTINATION ${MRS_PYTHON_INSTALL_DIR}/mrs COMPONENT python)
