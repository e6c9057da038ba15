"""compare_study from Python is the study `garst compare` runs (same instances, seeds, gaps, CSV
and JSON but for the wall and CPU times), and a solver written in Python runs inside it, scored
exactly as `garst evaluate` scores its routes."""

import csv
import io
import json

import pytest

import garst

STUDY = dict(instances=3, fires=8, uavs=3, seed=4)
FLAGS = ["--instances", 3, "--fires", 8, "--uavs", 3, "--seed", 4]
# Memetic with an evaluation limit is deterministic; its time limit would not be.
MEMETIC = dict(evaluation_limit=500, options={"memetic": {"population": 6}})
MEMETIC_FLAGS = ["--evaluation-limit", 500, "--option", "memetic.population=6"]

RUNTIME_COLUMNS = ("runtime_s", "cpu_s")


def without_runtimes_csv(text):
    """The CSV with its wall and CPU time columns emptied: the only fields two runs differ in."""
    rows = list(csv.reader(io.StringIO(text)))
    drop = [rows[0].index(c) for c in RUNTIME_COLUMNS]
    for row in rows[1:]:
        for k in drop:
            if row[k]:
                row[k] = "t"
    out = io.StringIO()
    csv.writer(out, lineterminator="\n").writerows(rows)
    return out.getvalue()


def without_runtimes_json(doc):
    for row in doc["rows"]:
        row.pop("median_runtime_s")
        row.pop("median_cpu_s")
    for run in doc["runs"]:
        for key in RUNTIME_COLUMNS:
            run.pop(key, None)
    return doc


def cli_study(cli, tmp_path, *flags):
    out_csv, out_json = tmp_path / "cli.csv", tmp_path / "cli.json"
    cli("compare", *FLAGS, "--csv", out_csv, "--json", out_json, *flags)
    return out_csv.read_text(), json.loads(out_json.read_text())


def assert_same_study(study, cli_csv, cli_doc):
    mine_csv = study.to_csv()
    assert mine_csv.splitlines()[0] == cli_csv.splitlines()[0]
    assert without_runtimes_csv(mine_csv) == without_runtimes_csv(cli_csv)
    assert without_runtimes_json(study.to_dict()) == without_runtimes_json(cli_doc)


def test_same_study_as_cli(cli, tmp_path):
    cli_csv, cli_doc = cli_study(cli, tmp_path, "--solvers", "greedy,memetic", *MEMETIC_FLAGS)
    study = garst.compare_study(solvers=["greedy", "memetic"], **STUDY, **MEMETIC)
    assert_same_study(study, cli_csv, cli_doc)
    assert [r.solver for r in study.rows] == ["greedy", "memetic"]
    assert len(study.runs) == 6
    assert study.instance_names == ["instance-0", "instance-1", "instance-2"]
    # The row's figures are the JSON's.
    assert study.rows[1].best_hits == cli_doc["rows"][1]["best_hits"]
    assert study.runs[0].routes == cli_doc["runs"][0]["routes"]


def test_solvers_as_text_and_threads(cli, tmp_path):
    cli_csv, cli_doc = cli_study(cli, tmp_path, "--solvers", "greedy,memetic", "--threads", 2,
                                 *MEMETIC_FLAGS)
    study = garst.compare_study(solvers="greedy,memetic", threads=2, **STUDY, **MEMETIC)
    assert_same_study(study, cli_csv, cli_doc)


def test_given_scenarios_as_cli_folder(cli, tmp_path):
    folder = tmp_path / "given"
    folder.mkdir()
    given = {}
    for k, n in enumerate([5, 7]):
        s = garst.generate(fires=n, uavs=2, seed=10 + k)
        s.save(str(folder / f"s{k}.json"))
        given[f"s{k}.json"] = s
    cli_csv, cli_doc = cli_study(cli, tmp_path, "--solvers", "greedy", "--scenarios", folder)
    study = garst.compare_study(solvers=["greedy"], scenarios=given, **STUDY)
    assert_same_study(study, cli_csv, cli_doc)
    assert study.instance_names == ["s0.json", "s1.json"]


def test_online_study_as_cli(cli, tmp_path):
    cli_csv, cli_doc = cli_study(cli, tmp_path, "--solvers", "greedy", "--online", "insert",
                                 "--late-fires", 2)
    study = garst.compare_study(solvers=["greedy"], online="insert", late_fires=2, **STUDY)
    assert_same_study(study, cli_csv, cli_doc)
    assert all(r.clairvoyant is not None for r in study.runs)
    assert study.rows[0].clairvoyant is not None


def greedy_in_python(scenario, seed):
    """A Python solver: greedy's routes, planned through garst.solve on the study's scenario."""
    return garst.solve(scenario, solver="greedy", seed=seed).routes


def test_python_solver_beside_built_in(cli, tmp_path):
    # A Python solver returning greedy's routes gets greedy's figures: it sees the study's
    # instances and seeds and is scored by the same evaluator.
    _, cli_doc = cli_study(cli, tmp_path, "--solvers", "greedy")
    study = garst.compare_study(solvers=["greedy", greedy_in_python], **STUDY)
    assert [r.solver for r in study.rows] == ["greedy", "greedy_in_python"]
    greedy = [r for r in study.to_dict()["runs"] if r["solver"] == "greedy"]
    mine = [r for r in study.to_dict()["runs"] if r["solver"] == "greedy_in_python"]
    assert [r["metrics"] for r in mine] == [r["metrics"] for r in cli_doc["runs"]]
    assert [r["routes"] for r in mine] == [r["routes"] for r in greedy]
    assert study.rows[1].best_hits == 3


def test_python_solver_scored_as_cli_evaluate(cli, tmp_path):
    seen = []

    def first_uav_takes_all(scenario, seed):
        routes = [list(range(scenario.num_fires))] + [[] for _ in range(scenario.num_uavs - 1)]
        seen.append(scenario.to_dict())
        return routes

    study = garst.compare_study(solvers={"one": first_uav_takes_all, "greedy": "greedy"},
                                **STUDY)
    assert len(seen) == 3
    mine = [r for r in study.runs if r.solver == "one"]
    for doc, run in zip(seen, mine):
        scenario, solution = tmp_path / "s.json", tmp_path / "sol.json"
        scenario.write_text(json.dumps(doc))
        solution.write_text(json.dumps({"routes": run.routes}))
        evaluated = json.loads(cli("evaluate", scenario, solution).stdout)
        assert run.metrics.to_dict() == evaluated


def test_python_solver_error_raises():
    def broken(scenario, seed):
        raise ZeroDivisionError("no plan")

    with pytest.raises(RuntimeError, match="solver broken raised ZeroDivisionError: no plan") as caught:
        garst.compare_study(solvers=[broken], **STUDY)
    # The solver's own exception is the cause, with its traceback (raise ... from e).
    cause = caught.value.__cause__
    assert isinstance(cause, ZeroDivisionError) and str(cause) == "no plan"
    assert cause.__traceback__ is not None
    assert "\n" not in str(caught.value)


def test_python_solvers_invalid_routes_raise():
    """As in montecarlo and compare (docs/python.md): bad routes stop the study with InputError,
    they are not recorded as the solver refusing an instance."""
    def twice(scenario, seed):
        return [[0, 0]] + [[] for _ in range(scenario.num_uavs - 1)]

    with pytest.raises(garst.InputError, match=r"solver twice: routes\[0\]\[1\] names fire 0 twice in one route"):
        garst.compare_study(solvers=["greedy", twice], **STUDY)


def cli_error(cli, *flags):
    done = cli("compare", *FLAGS, *flags, check=False)
    assert done.returncode == 2, done.stderr
    return done.stderr


@pytest.mark.parametrize("kwargs, flags", [
    ({"solvers": ["greedy", "nope"]}, ["--solvers", "greedy,nope"]),
    ({"solvers": ["greedy"], "options": {"greedy": {"bogus": 1}}},
     ["--solvers", "greedy", "--option", "greedy.bogus=1"]),
    ({"solvers": ["greedy", "greedy"]}, ["--solvers", "greedy,greedy"]),
])
def test_bad_input_has_the_cli_message(cli, kwargs, flags):
    with pytest.raises(garst.InputError) as caught:
        garst.compare_study(**{**STUDY, **kwargs})
    assert str(caught.value) in cli_error(cli, *flags)


@pytest.mark.parametrize("kwargs, message", [
    ({"time_limit": float("nan")}, "time_limit must be a finite number in [0, 1e+09]"),
    ({"spread_rate": float("nan")}, "spread_rate must be a finite number"),
    ({"instances": 0}, "instances must be in [1, 100000] (got 0)"),
    ({"fires": 0}, "fires must be in [1, 10000] (got 0)"),
    ({"online": "later"}, 'online must be reoptimise, insert or none (got "later")'),
    ({"solvers": []}, "solvers must name at least one solver"),
    ({"options": {"memetic": {"population": 6}}}, 'options are given for solver "memetic"'),
])
def test_bad_options(kwargs, message):
    with pytest.raises(garst.InputError) as caught:
        garst.compare_study(**{**STUDY, "solvers": ["greedy"], **kwargs})
    assert str(caught.value).startswith(message)


def test_built_in_under_another_name():
    with pytest.raises(ValueError, match="reported under its own name"):
        garst.compare_study(solvers={"fast": "greedy"}, **STUDY)


def test_compare_loop_unchanged():
    # garst.compare stays the quick loop over one scenario (tests/python, examples/).
    s = garst.generate(fires=6, uavs=2, seed=1)
    runs = garst.compare(s, ["greedy"], seeds=[1, 2])
    assert [r.solver for r in runs] == ["greedy", "greedy"]
