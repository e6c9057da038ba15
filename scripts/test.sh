#!/usr/bin/env bash
# Builds garst with warnings as errors and runs every test. The README's second command; CI runs it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# In CI (CI=true) each stage says its load on entry and its time (docs/contributing.md#ci-stages).
stage() {
  if [ "${CI:-}" = "true" ]; then
    echo "== $1 (load average $(cut -d' ' -f1-3 /proc/loadavg))" >&2
    shift
    time "$@"
  else
    shift
    "$@"
  fi
}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DGARST_WERROR=ON >/dev/null
stage "Release build" cmake --build build -j "$(nproc)"
stage "Release tests" ctest --test-dir build --output-on-failure -j "$(nproc)"
# CI also runs the style and static checks (docs/contributing.md), the sanitizer build and its
# tests, and every fuzz target for 40 s from that same build (docs/fuzzing.md).
if [ "${CI:-}" = "true" ]; then
  stage lint bash scripts/lint.sh build
  stage "sanitizer build and tests" bash scripts/sanitize.sh
  stage fuzz bash scripts/fuzz.sh 40
fi
