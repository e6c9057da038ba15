"""The Python-side API: generation like `garst generate`, scenarios from lists, dicts and numpy
arrays, save/load round trips, the solver catalogue, results and views."""

import json
import math

import numpy as np
import pytest

import garst


def test_generate_is_garst_generate(cli):
    made = garst.generate(fires=12, uavs=4, seed=9)
    doc = json.loads(cli("generate", "--fires", 12, "--uavs", 4, "--seed", 9).stdout)
    assert made.to_dict() == doc
    dynamic = garst.generate(fires=6, uavs=3, seed=4, late_fires=3, uav_losses=1)
    doc = json.loads(cli("generate", "--fires", 6, "--uavs", 3, "--seed", 4, "--late-fires", 3,
                         "--uav-losses", 1).stdout)
    assert dynamic.to_dict() == doc


def test_rows_dicts_and_arrays_agree():
    fires = [(100.0, 200.0, 5.0), (300.0, 50.0, 8.0)]
    uavs = [(0.0, 0.0), (500.0, 500.0)]
    from_rows = garst.Scenario(fires=fires, uavs=uavs, area=(1000, 1000), name="t")
    from_arrays = garst.Scenario(fires=np.array(fires), uavs=np.array(uavs), area=(1000, 1000),
                                 name="t")
    from_doc = garst.Scenario({
        "name": "t", "area": {"width": 1000, "height": 1000}, "speed": 20, "quench_rate": 20,
        "spread_rate": 0.07, "fires": [{"x": x, "y": y, "radius": r} for x, y, r in fires],
        "uavs": [{"x": x, "y": y} for x, y in uavs]})
    assert from_rows.to_dict() == from_arrays.to_dict() == from_doc.to_dict()
    assert from_rows.num_fires == 2 and from_rows.num_uavs == 2
    assert from_rows.fires[1].initial_area == pytest.approx(math.pi * 64)
    assert [u.id for u in from_rows.uavs] == ["uav-0", "uav-1"]
    assert from_rows.area == (1000, 1000)


def test_physics_by_hand():
    # One UAV at the origin, one fire 200 m away: flight 10 s at 20 m/s; the fire's area after t s
    # is pi·(r + φs·t)² (docs/model.md).
    s = garst.Scenario(fires=[(200, 0, 5)], uavs=[(0, 0)])
    assert s.flight_time_from_start(0, 0) == pytest.approx(10.0)
    assert s.area_at(0, 100.0) == pytest.approx(math.pi * (5 + 0.07 * 100) ** 2)
    # A_c = (φq / (K·φs))² with K = 2·sqrt(pi) (include/garst/model/physics.hpp).
    assert s.critical_area(0, 0) == pytest.approx((20 / (2 * math.sqrt(math.pi) * 0.07)) ** 2)


def test_wind_driven_fire_by_hand():
    # A 10 mph (4.4704 m/s) wind from the west on fire 0: LW = 3.5, the head runs east, and the
    # fire grows as a circle spreading at φe = (R + R_b)/(2·sqrt(LW)) (docs/model.md).
    doc = {"speed": 20, "quench_rate": 20, "spread_rate": 0.1, "uavs": [{"x": 0, "y": 0}],
           "fires": [{"x": 200, "y": 0, "radius": 5, "wind_speed": 4.4704, "wind_from_deg": 270},
                     {"x": 0, "y": 300, "radius": 5}]}
    s = garst.Scenario(doc)
    assert s.fires[0].wind_speed == 4.4704 and s.fires[0].wind_from_deg == 270
    assert s.fires[1].wind_speed is None
    lw = 3.5
    e = math.sqrt(lw * lw - 1) / lw
    back = 0.1 * (1 - e) / (1 + e)
    phi_e = (0.1 + back) / (2 * math.sqrt(lw))
    assert s.equivalent_spread_rate(0) == pytest.approx(phi_e, rel=1e-12)
    assert s.equivalent_spread_rate(1) == 0.1
    assert s.area_at(0, 100.0) == pytest.approx(math.pi * (5 + phi_e * 100) ** 2, rel=1e-12)
    outline = s.fire_outline(0, 1000.0)
    a = math.sqrt(1000 * lw / math.pi)
    assert outline["semi_major"] == pytest.approx(a) and outline["semi_minor"] == pytest.approx(a / lw)
    assert outline["heading"] == pytest.approx((1, 0), abs=1e-12)
    assert outline["centre"] == pytest.approx((200 + e * a, 0), abs=1e-9)
    assert s.to_dict()["fires"][0]["wind_speed"] == 4.4704
    assert "wind_speed" not in s.to_dict()["fires"][1]
    with pytest.raises(garst.InputError, match=r"fires\[0\]\.wind_speed must be in \[0, 100\]"):
        garst.Scenario(dict(doc, fires=[dict(doc["fires"][0], wind_speed=101)]))


def test_save_load_round_trip(tmp_path):
    s = garst.generate(fires=5, uavs=2, seed=1)
    path = tmp_path / "s.json"
    garst.save(s, str(path))
    assert garst.load(str(path)).to_dict() == s.to_dict()
    with pytest.raises(garst.InputError, match="JSON only"):
        s.save(str(tmp_path / "s.geojson"))


def test_scenarios_pickle_copy_and_compare():
    """pickle (so multiprocessing and joblib), copy.deepcopy and == (docs/python.md)."""
    import copy
    import pickle

    s = garst.generate(fires=7, uavs=3, seed=5)
    for twin in (pickle.loads(pickle.dumps(s)), copy.deepcopy(s), copy.copy(s)):
        assert twin == s and twin is not s and hash(twin) == hash(s)
        assert twin.to_dict() == s.to_dict()
        assert [s.deadline(u, f) for u in range(3) for f in range(7)] == \
            [twin.deadline(u, f) for u in range(3) for f in range(7)]
        assert garst.solve(twin, solver="exact").routes == garst.solve(s, solver="exact").routes
    assert s != garst.generate(fires=7, uavs=3, seed=6)
    assert s != "a scenario"
    assert len({s, pickle.loads(pickle.dumps(s))}) == 1


@pytest.mark.parametrize("t", [math.nan, math.inf, -math.inf])
def test_area_at_refuses_a_time_that_is_not_finite(t):
    s = garst.generate(fires=2, uavs=1, seed=1)
    with pytest.raises(garst.InputError, match=r"^t must be a finite number \(got "):
        s.area_at(0, t)


def test_catalogue_is_garst_solvers(cli):
    listed = json.loads(cli("solvers", "--json").stdout)
    mine = [{"name": s.name, "summary": s.summary,
             "options": [{"name": o.name, "type": o.type, "min": o.min, "max": o.max,
                          "default": o.default, "help": o.help} for o in s.options]}
            for s in garst.solvers()]
    assert mine == listed


def test_result_is_typed(data, tmp_path):
    s = garst.load(str(data / "paper-n15.json"))
    r = garst.solve(s, solver="memetic", seed=1, evaluation_limit=2000)
    assert isinstance(r.metrics.success, bool)
    assert isinstance(r.metrics.total_quench_time_s, float)
    assert isinstance(r.report.evaluations, int) and r.report.evaluations > 0
    assert not r.report.stopped_by_time_limit
    assert r.history and isinstance(r.history[0], garst.GenerationRecord)
    assert "memetic" in repr(r) and "J=" in repr(r)
    # The metrics are the evaluator's for these routes, and the solution file reads back.
    assert garst.evaluate(s, r.routes).metrics == r.metrics
    r.save(str(tmp_path / "sol.json"))
    assert garst.load_routes(str(tmp_path / "sol.json"), s) == r.routes


def test_time_limit_reported(data):
    s = garst.load(str(data / "paper-n25.json"))
    r = garst.solve(s, solver="memetic", seed=1, time_limit=0.2)
    assert r.report.stopped_by_time_limit


def test_warm_start_is_never_worse(data):
    s = garst.load(str(data / "paper-n15.json"))
    start = garst.solve(s, solver="greedy")
    r = garst.solve(s, solver="random", seed=2, evaluation_limit=50, initial_routes=start.routes)
    assert r.evaluation.objective <= start.evaluation.objective


def test_svg_views(data):
    s = garst.load(str(data / "paper-n15.json"))
    r = garst.solve(s, solver="memetic", seed=1, evaluation_limit=500)
    for view in (garst.route_map(s, r), garst.gantt(s, r.routes), garst.areas(s, r.evaluation),
                 garst.convergence(r)):
        assert isinstance(view, str) and "<svg" in view and view._repr_svg_() == view


def test_solve_takes_a_path_a_pathlib_path_and_a_dict(tmp_path):
    s = garst.generate(fires=6, uavs=2, seed=8)
    s.save(str(tmp_path / "s.json"))
    expected = garst.solve(s, solver="exact").routes
    for given in (str(tmp_path / "s.json"), tmp_path / "s.json", s.to_dict()):
        r = garst.solve(given, solver="exact")
        assert r.routes == expected and r.scenario == s, type(given)
    with pytest.raises(TypeError):
        garst.solve(42, solver="greedy")
    with pytest.raises(garst.InputError, match="no-such.json"):
        garst.solve(tmp_path / "no-such.json", solver="greedy")


def test_solve_takes_a_python_solver():
    """f(scenario, seed) -> routes, scored as a registry solver's routes are (the evaluator,
    the bound); its seed follows `seed`, and what it raises comes back as itself."""
    s = garst.generate(fires=6, uavs=2, seed=8)
    seen = []

    def all_to_first(scenario, seed):
        seen.append((scenario, seed))
        return [list(range(scenario.num_fires))] + [[] for _ in range(scenario.num_uavs - 1)]

    r = garst.solve(s, solver=all_to_first, seed=5)
    assert r.solver == "all_to_first" and r.routes == [[0, 1, 2, 3, 4, 5], []]
    assert r.metrics.to_dict() == garst.evaluate(s, r.routes).metrics.to_dict()
    assert seen[0][0] is s
    garst.solve(s, solver=all_to_first, seed=5)
    garst.solve(s, solver=all_to_first, seed=6)
    assert seen[1][1] == seen[0][1] != seen[2][1]  # the seed follows `seed`, and only it
    assert 0 <= r.gap <= 1 and r.bound <= r.metrics.total_quench_time_s + 1e-9

    class Mine(Exception):
        pass

    def broken(scenario, seed):
        raise Mine("no plan")

    with pytest.raises(Mine, match="no plan"):
        garst.solve(s, solver=broken)
    with pytest.raises(garst.InputError, match=r"^solver twice: routes\[0\]\[1\] names fire 0 twice in one route"):
        garst.solve(s, solver=twice)
    with pytest.raises(garst.InputError, match="options and initial_routes are for the registry"):
        garst.solve(s, solver=all_to_first, options={"population": 4})


def twice(scenario, seed):
    return [[0, 0]] + [[] for _ in range(scenario.num_uavs - 1)]


def _solve_in_a_worker(scenario):
    return garst.solve(scenario, solver="memetic", seed=2, evaluation_limit=300)


def test_results_pickle_copy_and_compare():
    """Result, Evaluation, Metrics, SolveReport and the certificate pickle and deepcopy to equal
    values, so that multiprocessing hands results back; == tells different plans apart."""
    import copy
    import multiprocessing
    import pickle

    s = garst.generate(fires=9, uavs=3, seed=4)
    r = _solve_in_a_worker(s)
    for twin in (pickle.loads(pickle.dumps(r)), copy.deepcopy(r)):
        assert twin == r and twin is not r
        assert twin.to_dict() == r.to_dict()  # the solution file, bit for bit
        assert twin.evaluation == r.evaluation and twin.metrics == r.metrics
        assert twin.report == r.report and twin.certificate == r.certificate
        assert [leg.depart_s for leg in twin.evaluation.legs] == \
            [leg.depart_s for leg in r.evaluation.legs]
    other = garst.solve(s, solver="greedy")
    assert other != r and other.evaluation != r.evaluation
    assert garst.evaluate(s, r.routes) == r.evaluation  # the same routes score the same
    with multiprocessing.get_context("fork").Pool(2) as pool:
        back = pool.map(_solve_in_a_worker, [s, s])
    # The same plan from the workers; only the clock's readings (runtime_s) differ.
    assert [b.routes for b in back] == [r.routes, r.routes]
    assert all(b.evaluation == r.evaluation and b.report == r.report for b in back)
    with pytest.raises(TypeError):
        hash(r.metrics)


def test_progress_goes_to_pythons_stderr_or_a_callable(capsys, monkeypatch):
    """progress=True writes through Python's sys.stderr, which Jupyter shows (the process's
    stderr it does not); a callable gets each line; one that raises does not stop the work."""
    lines = []
    m = garst.montecarlo(fires=[5], uavs=2, runs=3, solver="greedy", progress=lines.append)
    assert lines and lines[-1] == "montecarlo: 3/3 runs done" and m.rows
    d = garst.generate(fires=6, uavs=2, seed=2, late_fires=2, uav_losses=1)
    garst.simulate(d, solver="greedy", progress=True)
    err = capsys.readouterr().err
    assert "t = " in err and "fire" in err, err

    def broken(line):
        raise ValueError("a bad progress bar")

    import sys

    unraisable = []
    monkeypatch.setattr(sys, "unraisablehook", unraisable.append)
    r = garst.simulate(d, solver="greedy", progress=broken)
    assert r.metrics is not None  # the mission went on
    assert unraisable and isinstance(unraisable[0].exc_value, ValueError)
    with pytest.raises(TypeError, match="progress must be True, False or a callable"):
        garst.solve(d, solver="greedy", progress="yes")
