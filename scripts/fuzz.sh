#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/fuzz_*.cpp) with clang in build-fuzz and runs each for
# SECONDS (default 60). Seeds: data/, tests/data/ and fuzz/seeds/<target>/ (read only; new
# inputs go to build-fuzz/corpus/<target>/). A crash, sanitizer report, leak or hang (> 10 s on one input) is
# written to fuzz/crashes/<target>/ and makes the script fail once every target has run.
# Copy such an input into tests/data/regressions/ so that garst_tests replays it forever.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
cxx="${GARST_FUZZ_CXX:-$(command -v clang++ || command -v clang++-14)}"
jobs="${GARST_JOBS:-2}"

cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O1 -DCMAKE_CXX_COMPILER="$cxx" \
  -DGARST_FUZZ=ON -DGARST_TESTS=OFF -DGARST_BENCH=OFF -DGARST_WERROR=ON >/dev/null
cmake --build build-fuzz --target fuzz_all -j "$jobs"

failed=()
for source in fuzz/fuzz_*.cpp; do
  target="$(basename "$source" .cpp)"
  corpus="build-fuzz/corpus/$target"
  crashes="fuzz/crashes/$target"
  mkdir -p "$corpus" "$crashes"
  echo "== $target: ${seconds}s" >&2
  seeds=(data tests/data)
  [ -d "fuzz/seeds/$target" ] && seeds+=("fuzz/seeds/$target")  # inputs of its own format (argv)
  if ! "build-fuzz/fuzz/$target" "$corpus" "${seeds[@]}" \
      -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=65536 \
      -artifact_prefix="$crashes/" -print_final_stats=1 2>"build-fuzz/$target.log"; then
    failed+=("$target")
    tail -n 40 "build-fuzz/$target.log" >&2
  else
    grep -E "^stat::number_of_executed_units|^stat::new_units_added" "build-fuzz/$target.log" >&2 || true
  fi
done
if ((${#failed[@]})); then
  echo "fuzz: failures in ${failed[*]}; inputs in fuzz/crashes/" >&2
  exit 1
fi
echo "fuzz: no crash in $(ls fuzz/fuzz_*.cpp | wc -l) targets" >&2
