#!/usr/bin/env bash
# Installs hydrofit's dependencies from Debian's packages (idempotent; needs
# root or sudo) and builds it (Release, -j2) into build/. gnuplot-nox draws
# the plots of `hydrofit report`; hydrofit runs without it (no plots).
# clang and chromium serve the test suite only (fuzzing, the report's
# render); pybind11, python3-dev and python3-numpy build the Python module
# (docs/python.md), python3-pytest tests it; Open MPI runs `hydrofit batch`
# across the ranks of an MPI job (docs/batch.md; the suite runs mpirun -np 2).
set -euo pipefail
cd "$(dirname "$0")/.."

# clang and its libFuzzer runtime build the fuzz targets of the readers
# (fuzz/, scripts/fuzz.sh; the test suite runs them briefly); chromium
# renders report.html headlessly in the test suite
packages=(build-essential cmake libeigen3-dev libceres-dev libgoogle-glog-dev
          libgflags-dev libyaml-cpp-dev libgtest-dev libbenchmark-dev
          liblzma-dev libfftw3-dev libnetcdf-dev libhdf5-dev libcli11-dev
          nlohmann-json3-dev
          pybind11-dev python3-dev python3-numpy python3-pytest
          libopenmpi-dev openmpi-bin
          pkg-config
          gnuplot-nox
          clang libclang-rt-14-dev chromium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" \
    || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq \
    --no-install-recommends "${missing[@]}" >&2
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >&2
cmake --build build -j2 >&2
echo "setup: built build/hydrofit" >&2
# the fuzz targets, when clang is there (a machine without it skips them)
if command -v clang++ >/dev/null; then
  cmake -S fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo >&2
  cmake --build build/fuzz -j2 >&2
  echo "setup: built the fuzz targets in build/fuzz" >&2
fi
