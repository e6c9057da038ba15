"""montecarlo from Python is the study `garst montecarlo` runs (same seeds, same CSV and JSON),
and a solver written in Python runs inside it, scored exactly as the built-in ones."""

import json

import pytest

import garst

STUDY = dict(fires=[6, 9], uavs=3, runs=3, seed=5)
FLAGS = ["--fires", "6,9", "--uavs", 3, "--runs", 3, "--seed", 5, "-q"]


def cli_study(cli, tmp_path, *flags):
    csv, doc = tmp_path / "cli.csv", tmp_path / "cli.json"
    cli("montecarlo", *FLAGS, "--csv", csv, "--json", doc, *flags)
    return csv.read_text(), json.loads(doc.read_text())


@pytest.mark.parametrize("solver, extra, flags", [
    ("greedy", {}, []),
    ("memetic", {"evaluation_limit": 400, "options": {"population": 6}, "threads": 2},
     ["--evaluation-limit", 400, "--option", "population=6", "--threads", 2]),
    ("garst", {"evaluation_limit": 300, "spread_rate": 0.05},
     ["--evaluation-limit", 300, "--spread-rate", 0.05]),
])
def test_same_study_as_cli(cli, tmp_path, solver, extra, flags):
    csv, doc = cli_study(cli, tmp_path, "--solver", solver, *flags)
    study = garst.montecarlo(solver=solver, **STUDY, **extra)
    assert study.to_csv() == csv
    assert study.to_dict() == doc
    assert [r.fires for r in study.rows] == [6, 9]
    assert len(study.runs) == 6


def test_online_dynamic_study_as_cli(cli, tmp_path):
    csv, _ = cli_study(cli, tmp_path, "--solver", "greedy", "--online", "insert",
                       "--late-fires", 2)
    study = garst.montecarlo(solver="greedy", online="insert", late_fires=2, **STUDY)
    assert study.to_csv() == csv
    assert all(r.clairvoyant is not None for r in study.runs)


def greedy_in_python(scenario, seed):
    """A Python solver: greedy's routes, planned through garst.solve on the study's scenario."""
    return garst.solve(scenario, solver="greedy", seed=seed).routes


@pytest.mark.parametrize("threads", [1, 2])
def test_python_solver_scored_like_the_built_in(cli, tmp_path, threads):
    # A Python solver returning greedy's routes must get greedy's rows and metrics exactly: it
    # sees the study's scenarios and is scored by the same evaluator. Seeds and metrics columns
    # of the CSV are those of `garst montecarlo --solver greedy`.
    csv, doc = cli_study(cli, tmp_path, "--solver", "greedy")
    study = garst.montecarlo(solver=greedy_in_python, threads=threads, **STUDY)
    assert study.solver == "greedy_in_python"
    assert study.to_csv() == csv
    mine = study.to_dict()
    assert mine["solver"] == "greedy_in_python"
    mine["solver"] = "greedy"
    assert mine == doc


def test_python_solver_checked_and_evaluated(cli, tmp_path):
    seen = []

    def first_uav_takes_all(scenario, seed):
        routes = [list(range(scenario.num_fires))] + [[] for _ in range(scenario.num_uavs - 1)]
        seen.append((scenario.to_dict(), routes, seed))
        return routes

    study = garst.montecarlo(solver=first_uav_takes_all, name="one", **STUDY)
    assert len(seen) == 6
    # Each run's metrics are what `garst evaluate` prints for its scenario and routes.
    for (doc, routes, _), run in zip(seen, study.runs):
        scenario, solution = tmp_path / "s.json", tmp_path / "sol.json"
        scenario.write_text(json.dumps(doc))
        solution.write_text(json.dumps({"routes": routes}))
        evaluated = json.loads(cli("evaluate", scenario, solution).stdout)
        assert run.metrics.to_dict() == evaluated
    # The same study seed gives the Python solver the same seeds.
    first_seeds = [k for _, _, k in seen]
    seen.clear()
    garst.montecarlo(solver=first_uav_takes_all, name="again", **STUDY)
    assert [k for _, _, k in seen] == first_seeds


def test_python_solver_bad_routes_raise():
    def twice(scenario, seed):
        return [[0, 0]] + [[] for _ in range(scenario.num_uavs - 1)]

    with pytest.raises(garst.InputError, match="names fire 0 twice in one route"):
        garst.montecarlo(solver=twice, **STUDY)


def test_python_solver_error_raises():
    def broken(scenario, seed):
        raise ZeroDivisionError("no plan")

    with pytest.raises(RuntimeError, match="solver broken raised ZeroDivisionError: no plan") as caught:
        garst.montecarlo(solver=broken, **STUDY)
    assert isinstance(caught.value.__cause__, ZeroDivisionError)  # raise ... from e
    # The next study's failure chains to its own cause, nothing left over from this one.
    with pytest.raises(RuntimeError) as again:
        garst.montecarlo(solver=lambda s, seed: garst.solve(s, solver="x"), **STUDY)
    assert isinstance(again.value.__cause__, garst.InputError)


def test_name_taken_by_a_built_in():
    with pytest.raises(garst.InputError, match='solver name "greedy" is taken'):
        garst.montecarlo(solver=greedy_in_python, name="greedy", **STUDY)


@pytest.mark.parametrize("kwargs, message", [
    ({"online": "later"}, 'online must be reoptimise, insert or none (got "later")'),
    ({"runs": 0}, "runs must be in [1, 1000000] (got 0)"),
    ({"fires": [0]}, "fires must be in [1, 10000] (got 0)"),
    ({"solver": "greedy", "options": {"bogus": 1}}, 'solver "greedy" has no option "bogus"'),
    ({"late_fires": 10**6}, "late_fires"),
])
def test_bad_options(kwargs, message):
    with pytest.raises(garst.InputError) as caught:
        garst.montecarlo(**{**STUDY, **kwargs})
    assert str(caught.value).startswith(message)
