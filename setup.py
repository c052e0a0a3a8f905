# SPDX-License-Identifier: BSD-3-Clause
"""Builds the extension module mrs._mrs with CMake (pybind11 from Debian) for `pip install --no-build-isolation .`.

The CMake build tree is the one named by MRS_PYTHON_BUILD_DIR, else build/release when it exists (the tree of
scripts/build.sh release: its objects are shared, so after the tests an install only copies the module), else
build/python, configured with the tool, the tests and the benchmarks left out (and kept, so that a second install
only relinks). Only the module and the layers it links are built. MRS_PYTHON_CMAKE_ARGS adds CMake arguments to a
new tree.
"""

import os
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        default = ROOT / "build" / "release"
        if not (default / "CMakeCache.txt").exists():
            default = ROOT / "build" / "python"
        build = Path(os.environ.get("MRS_PYTHON_BUILD_DIR", default))
        if not build.is_absolute():
            build = ROOT / build
        env = dict(os.environ, CCACHE_BASEDIR=str(ROOT), CCACHE_NOHASHDIR="true")
        if not (build / "CMakeCache.txt").exists():
            args = ["cmake", "-S", str(ROOT), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                    "-DMRS_BUILD_TOOL=OFF", "-DMRS_BUILD_TESTS=OFF", "-DMRS_BUILD_BENCH=OFF"]
            args += ["-DMRS_BUILD_PYTHON=ON", f"-DPYTHON_EXECUTABLE={os.path.realpath(sys.executable)}"]
            subprocess.run(args + shlex.split(os.environ.get("MRS_PYTHON_CMAKE_ARGS", "")), check=True, env=env)
        # The interpreter that runs pip is the one the module is for: the venv's base interpreter (a venv is
        # removed after its tests, and the build tree must not keep a path into it).
        python = os.path.realpath(sys.executable)
        cache = (build / "CMakeCache.txt").read_text()
        cached = [line.split("=", 1)[1] for line in cache.splitlines() if line.startswith("PYTHON_EXECUTABLE:")]
        enabled = "MRS_BUILD_PYTHON:BOOL=ON" in cache
        if not enabled or not cached or os.path.realpath(cached[0]) != python:
            subprocess.run(["cmake", str(build), "-DMRS_BUILD_PYTHON=ON", f"-DPYTHON_EXECUTABLE={python}"],
                           check=True, env=env, stdout=subprocess.DEVNULL)
        subprocess.run(["cmake", "--build", str(build), "--target", "mrs_python", "--parallel",
                        os.environ.get("MRS_PYTHON_JOBS", "2")], check=True, env=env)
        built = list((build / "python" / "mrs").glob("_mrs*.so"))
        if len(built) != 1:
            raise RuntimeError(f"expected one extension module in {build / 'python' / 'mrs'}, found {built}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


setup(ext_modules=[CMakeExtension("mrs._mrs")], cmdclass={"build_ext": CMakeBuild})
