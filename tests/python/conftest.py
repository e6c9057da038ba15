"""Shared fixtures of the Python tests: the built CLI (to compare against) and the data folder.

ctest sets GARST_CLI and GARST_DATA and PYTHONPATH=build/python (python/CMakeLists.txt); run by
hand:  PYTHONPATH=build/python GARST_CLI=build/garst /usr/bin/python3 -m pytest tests/python
"""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("GARST_CLI", str(ROOT / "build" / "garst"))
    if not os.path.exists(path):
        pytest.skip(f"no garst binary at {path} (set GARST_CLI)")

    def run(*args, check=True):
        """Runs `garst ARGS`; returns the CompletedProcess (text)."""
        done = subprocess.run([path, *map(str, args)], capture_output=True, text=True)
        if check and done.returncode != 0:
            raise AssertionError(f"garst {' '.join(map(str, args))} failed: {done.stderr}")
        return done

    return run


@pytest.fixture(scope="session")
def data():
    return pathlib.Path(os.environ.get("GARST_DATA", str(ROOT / "data")))


def write_json(path, doc):
    path.write_text(json.dumps(doc))
    return path
