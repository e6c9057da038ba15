#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/fuzz_*.cpp) in build-asan, the sanitizer build of
# scripts/sanitize.sh (clang, ASan+UBSan, GARST_FUZZ=ON), and runs each for SECONDS (default 60),
# as many at a time as there are cores (GARST_JOBS). Seeds: data/, tests/data/ and
# fuzz/seeds/<target>/ (read only; new inputs go to build-asan/corpus/<target>/). A crash,
# sanitizer report, leak or hang (> 10 s on one input) is written to fuzz/crashes/<target>/ and
# makes the script fail once every target has run.
# Copy such an input into tests/data/regressions/ so that garst_tests replays it forever.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
parallel="${GARST_JOBS:-$(nproc)}"

bash scripts/sanitize.sh --configure-only  # a no-op after scripts/sanitize.sh, as in CI
cmake --build build-asan --target fuzz_all -j "$parallel"

run_target() {  # $1: target; its log is build-asan/<target>.log, its exit status <target>.status
  local target=$1 status=0
  local corpus="build-asan/corpus/$target" crashes="fuzz/crashes/$target"
  local seeds=(data tests/data)
  [ -d "fuzz/seeds/$target" ] && seeds+=("fuzz/seeds/$target")  # inputs of its own format (argv)
  mkdir -p "$corpus" "$crashes"
  "build-asan/fuzz/$target" "$corpus" "${seeds[@]}" \
    -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=65536 \
    -artifact_prefix="$crashes/" -print_final_stats=1 2>"build-asan/$target.log" || status=$?
  echo "$status" >"build-asan/$target.status"
}

targets=()
for source in fuzz/fuzz_*.cpp; do targets+=("$(basename "$source" .cpp)"); done
for target in "${targets[@]}"; do
  while (($(jobs -rp | wc -l) >= parallel)); do wait -n || true; done
  echo "== $target: ${seconds}s" >&2
  rm -f "build-asan/$target.status"
  run_target "$target" &
done
wait

failed=()
for target in "${targets[@]}"; do
  if [ "$(cat "build-asan/$target.status" 2>/dev/null || echo missing)" != 0 ]; then
    failed+=("$target")
    echo "== $target failed:" >&2
    tail -n 40 "build-asan/$target.log" >&2
  else
    echo "== $target:" >&2
    grep -E "^stat::number_of_executed_units|^stat::new_units_added" "build-asan/$target.log" >&2 || true
  fi
done
if ((${#failed[@]})); then
  echo "fuzz: failures in ${failed[*]}; inputs in fuzz/crashes/" >&2
  exit 1
fi
echo "fuzz: no crash in ${#targets[@]} targets" >&2
