#!/usr/bin/env bash
# Style and static checks (docs/contributing.md#style-and-checks); CI runs it from scripts/test.sh.
#   clang-format (.clang-format) over every C++ file in include/ src/ tests/ bench/ fuzz/;
#   clang-tidy (.clang-tidy) over src/ and, through its HeaderFilterRegex, the headers src/ uses,
#   with the compile_commands.json of an existing build folder (CMake writes one at configure).
# Exits non-zero on any finding.
#
# usage: scripts/lint.sh [--tidy-only | --format-only | --fix] [BUILD_DIR]   (default: build)
#   --fix  reformats every C++ file in place (clang-format -i) and runs no check.
# Both tools are version 14 (Debian bookworm): another clang-format version formats differently.
set -euo pipefail
cd "$(dirname "$0")/.."

mode=all
build=build
for arg in "$@"; do
  case "$arg" in
    --tidy-only) mode=tidy ;;
    --format-only) mode=format ;;
    --fix) mode=fix ;;
    -*)
      echo "usage: scripts/lint.sh [--tidy-only | --format-only | --fix] [BUILD_DIR]" >&2
      exit 2
      ;;
    *) build=$arg ;;
  esac
done

tool() {  # the version-14 binary if installed under its versioned name, else the plain one
  command -v "$1-14" || command -v "$1" || {
    echo "lint: $1 not found (scripts/install-deps.sh installs it)" >&2
    exit 2
  }
}

mapfile -t cxx_files < <(find include src tests bench fuzz -name '*.cpp' -o -name '*.hpp' | sort)
status=0

if [ "$mode" = fix ]; then
  clang_format=$(tool clang-format)
  echo "lint: formatting ${#cxx_files[@]} files in place with $("$clang_format" --version)"
  "$clang_format" -i "${cxx_files[@]}"
  exit 0
fi

if [ "$mode" != tidy ]; then
  clang_format=$(tool clang-format)
  echo "lint: clang-format --dry-run -Werror on ${#cxx_files[@]} C++ files"
  if ! "$clang_format" --dry-run -Werror "${cxx_files[@]}"; then
    echo "lint: clang-format: files differ from .clang-format (scripts/lint.sh --fix reformats)" >&2
    status=1
  fi
fi

if [ "$mode" != format ]; then
  if [ ! -f "$build/compile_commands.json" ]; then
    echo "lint: no $build/compile_commands.json: configure a build first (cmake -S . -B $build)" >&2
    exit 2
  fi
  clang_tidy=$(tool clang-tidy)
  run_clang_tidy=$(tool run-clang-tidy)
  sources=$(grep -c "\"file\": \"$PWD/src/" "$build/compile_commands.json" || true)
  echo "lint: clang-tidy on $sources files of src/ (and the include/ and src/ headers they use)"
  # The compile commands are GCC's: clang does not know some of its warning flags, and the
  # compiler's own warnings are the build's business (-DGARST_WERROR=ON), not clang-tidy's.
  # run-clang-tidy 14 always colours its output: the log keeps the text only.
  if ! "$run_clang_tidy" -quiet -j "$(nproc)" -p "$build" -clang-tidy-binary "$clang_tidy" \
      -extra-arg=-Wno-unknown-warning-option -extra-arg=-Wno-error \
      "^$PWD/src/" 2>&1 | sed 's/\x1b\[[0-9;]*m//g' > "$build/clang-tidy.log"; then
    grep -E '(warning|error): ' "$build/clang-tidy.log" | sort -u >&2 || true
    echo "lint: clang-tidy found the problems above (full output in $build/clang-tidy.log)" >&2
    status=1
  fi
fi

[ "$status" -eq 0 ] && echo "lint: clean"
exit "$status"
