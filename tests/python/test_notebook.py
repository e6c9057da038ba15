"""examples/notebook.ipynb runs: its code cells, in order, as one script (the plain export of a
notebook; nbclient is not needed), with matplotlib's Agg backend in a temporary folder. It must
draw its figure and show the schedule as a DataFrame."""

import json
import os
import pathlib

import matplotlib
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_the_example_notebook_runs_and_draws(tmp_path, monkeypatch):
    pytest.importorskip("pandas")
    matplotlib.use("Agg")
    notebook = json.loads((ROOT / "examples" / "notebook.ipynb").read_text())
    code = "\n\n".join("".join(cell["source"]) for cell in notebook["cells"]
                       if cell["cell_type"] == "code")
    monkeypatch.chdir(tmp_path)
    scope = {}
    exec(compile(code, "notebook.ipynb", "exec"), scope)
    assert os.path.getsize(tmp_path / "notebook-plan.png") > 10_000
    assert scope["results"]["exact"].report.proven_optimal
    assert list(scope["table"].columns) == ["uav", "fire", "start_s", "start_area_m2", "quench_s",
                                            "end_s", "feasible"]
    assert len(scope["table"]) == len(scope["best"].schedule)
