#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the Debian packages mrs needs, only those missing; silent when all are present.
# Idempotent. Runs `apt-get update` once, only when something must be installed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  clang-14 libfuzzer-14-dev libclang-rt-14-dev clang-format-14  # clang-format-14: scripts/format_check.sh (CI)
  libboost-graph-dev libboost-filesystem-dev libboost-serialization-dev libboost-system-dev
  libompl-dev libode-dev libeigen3-dev
  libcadical-dev  # the embedding `sat` stage (cmake/FindCaDiCaL.cmake)
  nlohmann-json3-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev librapidcheck-dev libbenchmark-dev
  gnuplot-nox ccache time
  libopenmpi-dev openmpi-bin  # mrs sweep under mpirun (MRS_WITH_MPI, on when found)
  ompl-demos python3  # ompl_benchmark_statistics: OMPL benchmark logs to the Planner Arena database (tested)
  doxygen  # the API reference (scripts/docs_check.sh, docs/README.md)
  libjs-three chromium  # mrs view: three.js r111 embedded into the viewer page; headless Chromium tests the page
  pybind11-dev python3-pybind11 python3-dev python3-numpy  # the Python package mrs (MRS_BUILD_PYTHON, python/)
  python3-pip python3-venv python3-setuptools python3-wheel python3-pytest python3-hypothesis  # pip install ., its tests
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "mrs: installing missing Debian packages: ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
