#!/usr/bin/env bash
# Builds garst with warnings as errors and runs every test. The README's second command; CI runs it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DGARST_WERROR=ON >/dev/null
cmake --build build -j "$(nproc)"
ctest --test-dir build --output-on-failure -j "$(nproc)"
# CI (CI=true) also runs the style and static checks (docs/contributing.md), the sanitizer build
# and every fuzz target for 60 s (docs/fuzzing.md).
if [ "${CI:-}" = "true" ]; then
  time bash scripts/lint.sh build
  time bash scripts/sanitize.sh
  time bash scripts/fuzz.sh 60
fi
