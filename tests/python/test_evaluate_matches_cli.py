"""garst.evaluate scores routes exactly as `garst evaluate` scores a solution file holding
them: random route sets (with fires left out) on fixed scenarios, both policies; and a solver
written in Python, through garst.compare."""

import json
import random

import pytest

import garst
from conftest import write_json


def random_routes(rng, fires, uavs):
    """A random plan: a random subset of the fires, shuffled, cut into one route per UAV."""
    chosen = [f for f in range(fires) if rng.random() < 0.85]
    rng.shuffle(chosen)
    cuts = sorted(rng.randint(0, len(chosen)) for _ in range(uavs - 1))
    bounds = [0, *cuts, len(chosen)]
    return [chosen[bounds[k]:bounds[k + 1]] for k in range(uavs)]


def cli_evaluate(cli, tmp_path, scenario_path, routes, *extra):
    solution = write_json(tmp_path / "routes.json", {"routes": routes})
    return json.loads(cli("evaluate", scenario_path, solution, "--schedule", *extra).stdout)


def schedule_dicts(evaluation):
    return [{"uav": t.uav, "fire": t.fire, "start_s": t.start_s,
             "start_area_m2": t.start_area_m2, "quench_s": t.quench_s, "end_s": t.end_s,
             "feasible": t.feasible} for t in evaluation.schedule]


@pytest.mark.parametrize("name", ["paper-n15.json", "paper-n25.json", "dynamic-n15.json"])
@pytest.mark.parametrize("policy", ["skip", "visit"])
def test_random_route_sets(cli, tmp_path, data, name, policy):
    path = data / name
    s = garst.load(str(path))
    rng = random.Random(f"{name}-{policy}")
    for _ in range(8):
        routes = random_routes(rng, s.num_fires, s.num_uavs)
        e = garst.evaluate(s, routes, policy=policy, kappa=5e5)
        doc = cli_evaluate(cli, tmp_path, path, routes, "--policy", policy, "--kappa", "5e5")
        assert e.metrics.to_dict() == doc["metrics"]
        keys = ("uav", "fire", "start_s", "start_area_m2", "quench_s", "end_s", "feasible")
        assert schedule_dicts(e) == [{k: t[k] for k in keys} for t in doc["schedule"]]


def nearest_first(scenario, seed):
    """A solver written in Python: each fire, in index order, to the UAV whose start is nearest,
    ties broken by the seed."""
    rng = random.Random(seed)
    routes = [[] for _ in range(scenario.num_uavs)]
    for f in range(scenario.num_fires):
        times = [scenario.flight_time_from_start(u, f) + 1e-9 * rng.random()
                 for u in range(scenario.num_uavs)]
        routes[times.index(min(times))].append(f)
    return routes


def test_python_solver_scored_like_cli(cli, tmp_path, data):
    path = data / "paper-n20.json"
    s = garst.load(str(path))
    runs = garst.compare(s, {"nearest": nearest_first, "greedy": "greedy"}, seeds=[1, 2])
    assert [(c.solver, c.seed) for c in runs] == [("nearest", 1), ("nearest", 2),
                                                  ("greedy", 1), ("greedy", 2)]
    for c in runs:
        doc = cli_evaluate(cli, tmp_path, path, c.routes)
        assert c.metrics.to_dict() == doc["metrics"], c.solver
    greedy = garst.solve(s, solver="greedy", seed=1)
    assert runs[2].routes == greedy.routes


def test_to_numpy_matches_records(data):
    s = garst.load(str(data / "paper-n15.json"))
    r = garst.solve(s, solver="greedy")
    table = r.schedule.to_numpy()
    assert list(table.dtype.names) == ["uav", "fire", "start_s", "start_area_m2", "quench_s",
                                       "end_s", "feasible"]
    assert len(table) == len(r.schedule) == sum(len(route) for route in r.routes)
    for row, task in zip(table, r.schedule):
        assert (int(row["uav"]), int(row["fire"]), float(row["end_s"]), bool(row["feasible"])) \
            == (task.uav, task.fire, task.end_s, task.feasible)
    # Independent check of one rule: a feasible task ends its quench time after it starts.
    assert all(abs(t.end_s - (t.start_s + t.quench_s)) < 1e-9 for t in r.schedule)
