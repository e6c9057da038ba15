#!/usr/bin/env bash
# Builds the whole project and its tests with AddressSanitizer and UndefinedBehaviorSanitizer in
# build-asan and runs every test. Any report stops the process (-fno-sanitize-recover=all), so a
# test, or a CLI run a test makes, fails on it. Uses the default compiler (GCC here); CXX=clang++
# works too. Warnings are not errors here: the normal build (scripts/test.sh) enforces them, and
# GCC 12 reports false -Wmaybe-uninitialized inside <regex> when instrumenting with ASan.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${GARST_JOBS:-$(nproc)}"
# -O1 -g1 (line tables only): reports keep file:line while the build stays about twice as quick
# as RelWithDebInfo, which matters within CI's 90 minutes on two cores.
flags="-O1 -g1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
# Without the Python module and MPI: an instrumented module cannot load into an uninstrumented
# /usr/bin/python3 (the sanitizer runtime must come first in the process), and Open MPI's own
# allocations would be reported as leaks of garst. Both are tested by the normal build; here the
# MPI tests report SKIPPED.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=None -DGARST_WERROR=OFF -DGARST_BENCH=OFF \
  -DGARST_PYTHON=OFF -DGARST_MPI=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build build-asan -j "$jobs"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build-asan --output-on-failure -j "$jobs"
