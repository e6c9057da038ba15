#!/usr/bin/env bash
# The install of docs/python.md#install, as a user does it, with nothing fetched (--no-index):
#   1. `pip install .` into a venv made by Debian's python with --system-site-packages (numpy from
#      python3-numpy), then `import garst` from elsewhere and a solve, the example and every
#      Python test (the notebook's too) with that garst;
#   2. a wheel from `python3 -m build --no-isolation`, installed into a second venv;
#   3. a user install (`pip install --user`, into a temporary PYTHONUSERBASE);
#   4. in a venv without numpy, `import garst` fails with the message that names numpy.
# GARST_BUILD_DIR (the ctest build) is reused, so nothing is compiled again.
#
# usage: tests/python/install_test.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
source_dir=$(realpath "$1")
export GARST_BUILD_DIR=$(realpath "$2")
work=$3
python=/usr/bin/python3
for module in venv pip build setuptools wheel; do
  if ! "$python" -c "import $module" 2>/dev/null; then
    echo "SKIP: $python has no $module (scripts/install-deps.sh installs python3-$module)"
    exit 77
  fi
done
rm -rf "$work" && mkdir -p "$work"
cd "$work"  # importing from here cannot find the source tree's python/garst by accident

check_import() {  # $1: python, $2: the folder garst must be imported from
  "$1" - "$2" <<'PY'
import sys
import garst
assert garst.__file__.startswith(sys.argv[1]), (garst.__file__, sys.argv[1])
s = garst.generate(fires=6, uavs=2, seed=3)
r = garst.solve(s, solver="exact")
assert r.report.proven_optimal and len(r.routes) == 2, r.report
print("import garst", garst.__version__, "from", garst.__file__)
PY
}
pip_install() {  # pip ARGS... with nothing fetched and the build tools of Debian
  "$@" --no-index --no-build-isolation --quiet --disable-pip-version-check
}

echo "== pip install . into a venv"
"$python" -m venv --system-site-packages venv
pip_install venv/bin/python -m pip install "$source_dir"
check_import venv/bin/python "$work/venv/"
echo "== the example and every Python test, with the venv's garst (no PYTHONPATH)"
venv/bin/python "$source_dir/examples/compare_solvers.py" --instances 2 -o "$work/compare.png" >/dev/null
test -s "$work/compare.png"
GARST_CLI="$GARST_BUILD_DIR/garst" GARST_DATA="$source_dir/data" venv/bin/python -m pytest -q \
  -p no:cacheprovider "$source_dir/tests/python"

echo "== a wheel by python3 -m build, installed into another venv"
(cd "$source_dir" && "$python" -m build --no-isolation --wheel --outdir "$work/dist" >"$work/build.log")
wheel=$(ls dist/garst-*.whl)
"$python" -m venv --system-site-packages wheel-venv
pip_install wheel-venv/bin/python -m pip install "$wheel"
check_import wheel-venv/bin/python "$work/wheel-venv/"

echo "== a user install"
# Debian marks its python "externally managed" (PEP 668): a user install needs the flag.
PYTHONUSERBASE="$work/user" pip_install "$python" -m pip install --user --break-system-packages \
  "$source_dir"
PYTHONUSERBASE="$work/user" check_import "$python" "$work/user/"

echo "== without numpy"
"$python" -m venv bare-venv
pip_install bare-venv/bin/python -m pip install --no-deps "$wheel"
if bare-venv/bin/python -c "import garst" 2>error.txt; then
  echo "FAIL: garst imported without numpy" >&2
  exit 1
fi
grep -q "ImportError: garst needs numpy" error.txt || {
  cat error.txt >&2
  echo "FAIL: the error does not name numpy" >&2
  exit 1
}
echo "install: all four ways work"
