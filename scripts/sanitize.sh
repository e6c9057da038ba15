#!/usr/bin/env bash
# Builds the whole project, its tests and the libFuzzer targets with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer in build-asan, and runs every test but those labelled `slow` (the
# search-quality tests) or `long` (large repeats of paths quicker tests cover), which the normal
# build runs (scripts/test.sh; tests/slow.cmake says which and why). Any report stops the
# process (-fno-sanitize-recover=all), so a test, or a CLI run a test makes, fails on it.
# The same build dir serves scripts/fuzz.sh: everything is also compiled with
# -fsanitize=fuzzer-no-link (coverage for libFuzzer, inert without it) and GARST_FUZZ=ON adds the
# fuzz/ targets, so CI compiles the project once for both (docs/fuzzing.md).
#
# usage: scripts/sanitize.sh [--configure-only]
#   GARST_JOBS (default nproc) build and test jobs; GARST_SANITIZE_CXX the clang++ to use;
#   GARST_CTEST_ARGS extra ctest arguments (e.g. "-L slow" runs only the slow tests,
#   "-LE nothing" every test).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${GARST_JOBS:-$(nproc)}"
cxx="${GARST_SANITIZE_CXX:-${GARST_FUZZ_CXX:-$(command -v clang++ || command -v clang++-14)}}"
# -O1 -g1 (line tables only): reports keep file:line while the build stays about twice as quick
# as RelWithDebInfo.
flags="-O1 -g1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
# Without the Python module and MPI: an instrumented module cannot load into an uninstrumented
# /usr/bin/python3 (the sanitizer runtime must come first in the process), and Open MPI's own
# allocations would be reported as leaks of garst. Both are tested by the normal build; here the
# MPI tests report SKIPPED. Without the benchmarks, which the normal build compiles.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER="$cxx" \
  -DGARST_WERROR=ON -DGARST_BENCH=OFF -DGARST_PYTHON=OFF -DGARST_MPI=OFF -DGARST_FUZZ=ON \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
[ "${1:-}" = --configure-only ] && exit 0
cmake --build build-asan -j "$jobs"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# shellcheck disable=SC2086  # GARST_CTEST_ARGS is a list of words
ctest --test-dir build-asan --output-on-failure -j "$jobs" ${GARST_CTEST_ARGS:--LE "slow|long"}
