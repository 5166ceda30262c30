#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer, with
# float-cast-overflow (GCC's -fsanitize=undefined leaves it out; the
# overflowing sizes of issue 17 were exactly that), every report fatal.
# Builds into build-sanitize/ (-O1, line tables only) and runs ctest there.
# Usage: scripts/sanitize.sh [ctest arguments, e.g. -R Fit]
# Compiles with clang when it is installed (scripts/setup.sh installs it):
# GCC with ASan and the core's raised inlining budgets (CMakeLists.txt, GCC
# only) takes over 25 minutes per Jet instantiation, clang 35 s. Not part of
# the README's test command; docs/physics.md "Validation tests" gives its time.
set -euo pipefail
cd "$(dirname "$0")/.."
COMPILER=()
if command -v clang++ >/dev/null 2>&1; then
  COMPILER=(-DCMAKE_CXX_COMPILER=clang++)
fi
FLAGS="-O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Sanitize "${COMPILER[@]}" \
  -DCMAKE_CXX_FLAGS="$FLAGS" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined,float-cast-overflow" \
  -DHYDROFIT_BUILD_BENCH=OFF -DHYDROFIT_TEST_TIMEOUT=3600 \
  -DHYDROFIT_BUILD_PYTHON=OFF -DHYDROFIT_TEST_INSTALL=OFF \
  -DHYDROFIT_WITH_MPI=OFF
# (no Python module: a sanitized module cannot be loaded by an unsanitized
# python3; no installed-package test: its consumer is built without the
# sanitizers' flags; no MPI: Open MPI's libraries are not built with the
# sanitizers, and the batch's logic is the same with threads, which
# batch_test runs here)
cmake --build build-sanitize -j "$(nproc)"
# leaks are not checked here (detect_leaks=0): memory errors and undefined
# behaviour are
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd build-sanitize
ctest -j "$(nproc)" --timeout 3600 --output-on-failure "$@"
