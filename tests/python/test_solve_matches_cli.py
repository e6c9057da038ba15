"""Every solver through Python plans the same routes as `garst solve` with the same seed and
options: the bindings add no rule of their own (same registry, same RNG, same evaluator)."""

import json

import pytest

import garst
from conftest import write_json

# Budgets in plans scored, not seconds, so that both runs stop at the same point.
LIMIT = 3000
# One option per solver where it takes one that changes the search, set the same way on both
# sides (`--option NAME=VALUE` / options={NAME: VALUE}).
OPTIONS = {"memetic": {"population": 8}, "garst": {"population": 12}}


def fixed_scenarios(tmp_path_factory, data):
    small = garst.generate(fires=7, uavs=3, seed=11)  # small enough for the exact solver
    folder = tmp_path_factory.mktemp("scenarios")
    small.save(str(folder / "small.json"))
    heterogeneous = garst.Scenario({
        "speed": 15, "quench_rate": 25, "spread_rate": 0.05,
        "uavs": [{"x": 0, "y": 0, "speed": 30}, {"x": 500, "y": 500, "available_s": 20}],
        "fires": [{"x": 100, "y": 50, "radius": 6}, {"x": 300, "y": 400, "area": 200,
                                                      "appears_s": 30},
                  {"x": 700, "y": 100, "radius": 12, "spread_rate": 0.1},
                  {"x": 650, "y": 800, "radius": 4}, {"x": 50, "y": 900, "radius": 9}]})
    heterogeneous.save(str(folder / "heterogeneous.json"))
    return [folder / "small.json", folder / "heterogeneous.json"]


@pytest.fixture(scope="module")
def scenarios(tmp_path_factory, data):
    return fixed_scenarios(tmp_path_factory, data)


def cli_routes(cli, tmp_path, scenario, solver, seed, options):
    out = tmp_path / f"{solver}.solution.json"
    args = ["solve", scenario, "--solver", solver, "--seed", seed, "-o", out, "-q",
            "--evaluation-limit", LIMIT]
    for name, value in options.items():
        args += ["--option", f"{name}={json.dumps(value)}"]
    cli(*args)
    return json.loads(out.read_text())


def without_clock(doc):
    """A solution document without the clock's readings (its runtime and timing's seconds)."""
    doc = dict(doc)
    doc.pop("runtime_s")
    doc["timing"] = {k: v for k, v in doc["timing"].items() if k not in ("setup_s", "solve_s")}
    return doc


@pytest.mark.parametrize("solver", [s.name for s in garst.solvers()])
@pytest.mark.parametrize("seed", [1, 7])
def test_same_routes_as_cli(cli, tmp_path, scenarios, solver, seed):
    options = OPTIONS.get(solver, {})
    for path in scenarios:
        s = garst.load(str(path))
        r = garst.solve(s, solver=solver, seed=seed, options=options, evaluation_limit=LIMIT)
        doc = cli_routes(cli, tmp_path, path, solver, seed, options)
        assert r.routes == doc["routes"], (path.name, solver, seed)
        assert r.metrics.to_dict() == doc["metrics"]
        # save() writes the file `garst solve -o` writes, bound and timing included; only the
        # clock's readings differ.
        saved = tmp_path / "py.solution.json"
        r.save(str(saved))
        assert without_clock(json.loads(saved.read_text())) == without_clock(doc), path.name
        assert r.bound == doc["bound"]["quench_time_s_at_least"]
        assert r.gap == doc["bound"]["gap"] and r.certificate.method == doc["bound"]["method"]


def test_paper_scenario_with_options(cli, tmp_path, data):
    path = data / "paper-n15.json"
    options = {"population": 6, "generation": 4}
    r = garst.solve(garst.load(str(path)), solver="memetic", seed=3, options=options,
                    evaluation_limit=LIMIT)
    doc = cli_routes(cli, tmp_path, path, "memetic", 3, options)
    assert r.routes == doc["routes"]
    # The Python result writes the same solution file, runtime aside.
    saved = tmp_path / "py.solution.json"
    r.save(str(saved))
    mine = json.loads(saved.read_text())
    for field in ("routes", "metrics", "schedule", "solver", "seed"):
        assert mine[field] == doc[field], field


def test_geojson_scenario_loads_like_cli(cli, tmp_path, data):
    path = data / "firms-norcal-2020-09-30.geojson"
    r = garst.solve(garst.load(str(path)), solver="greedy", seed=1)
    doc = cli_routes(cli, tmp_path, path, "greedy", 1, {})
    assert r.routes == doc["routes"]
