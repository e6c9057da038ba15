"""calibrate from Python is the sweep `garst calibrate` runs: the same points, scores and JSON."""

import json

import pytest

import garst

SWEEP = dict(from_=0.05, to=0.07, step=0.01, seeds=[1, 2], fires=[15], uavs=5, runs=2,
             solver="greedy")
SWEEP_FLAGS = ["--from", 0.05, "--to", 0.07, "--step", 0.01, "--seeds", "1,2", "--fires", 15,
               "--uavs", 5, "--runs", 2, "-q"]
FLAGS = [*SWEEP_FLAGS, "--solver", "greedy"]


def cli_sweep(cli, tmp_path, *flags):
    out = tmp_path / "cli.json"
    cli("calibrate", *FLAGS, "--json", out, *flags)
    return json.loads(out.read_text())


@pytest.mark.parametrize("extra, flags", [({}, []), ({"threads": 2}, ["--threads", 2])])
def test_same_sweep_as_cli(cli, tmp_path, extra, flags):
    doc = cli_sweep(cli, tmp_path, *flags)
    sweep = garst.calibrate(**SWEEP, **extra)
    assert sweep.to_dict() == doc
    assert [p.spread_rate for p in sweep.points] == [0.05, 0.06, 0.07]
    assert sweep.best.score == min(p.score for p in sweep.points)
    assert sweep.points[0].rows[0].runs == 4  # 2 runs, pooled over 2 seeds


def test_python_solver_in_the_sweep(cli, tmp_path):
    def greedy_in_python(scenario, seed):
        return garst.solve(scenario, solver="greedy", seed=seed).routes

    doc = cli_sweep(cli, tmp_path)
    sweep = garst.calibrate(**{**SWEEP, "solver": greedy_in_python})
    assert sweep.to_dict() == doc


@pytest.mark.parametrize("kwargs, message", [
    ({"fires": [16]}, "fires: the paper's Table II has no row for 16 fires"),
    ({"step": float("nan")}, "step must be a finite number in [1e-06, 1000]"),
    ({"from_": 0.2}, "calibrate: the grid needs 0 < from <= to and step > 0"),
    ({"runs": 0}, "runs must be in [1, 1000000] (got 0)"),
    ({"solver": "nope"}, "unknown solver"),
])
def test_bad_options(kwargs, message):
    with pytest.raises(garst.InputError) as caught:
        garst.calibrate(**{**SWEEP, **kwargs})
    assert message in str(caught.value)


def test_unknown_solver_has_the_cli_message(cli):
    with pytest.raises(garst.InputError) as caught:
        garst.calibrate(**{**SWEEP, "solver": "nope"})
    done = cli("calibrate", *SWEEP_FLAGS, "--solver", "nope", check=False)
    assert done.returncode == 2
    assert str(caught.value) in done.stderr
