"""Water and batteries from Python (docs/model.md#water-and-batteries): a scenario with a base,
tanks and batteries is solved with stops written {"stop": ID}, as in solution files; the
evaluation's stops, dry visits and battery excess are those of `garst evaluate`, and pickle."""

import json
import pickle

import garst

SCENARIO = {
    "speed": 20, "quench_rate": 20, "spread_rate": 0.07,
    "bases": [{"id": "home", "x": 0, "y": 0, "refill_s": 30}],
    "water_points": [{"id": "lake", "x": 300, "y": 0, "refill_s": 10}],
    "uavs": [{"base": "home", "tank_s": 15, "endurance_s": 1200}],
    "fires": [{"x": 200, "y": 0, "radius": 6, "id": "a"},
              {"x": 400, "y": 0, "radius": 6, "id": "b"}],
}


def test_a_solve_places_a_stop_and_the_plan_evaluates_the_same():
    s = garst.Scenario(SCENARIO)
    result = garst.solve(s, solver="memetic", seed=1)
    route = result.routes[0]
    assert any(isinstance(item, dict) and item["stop"] in ("home", "lake") for item in route)
    e = garst.evaluate(s, result.routes)
    assert e.metrics.infeasible == 0
    assert e.metrics.battery_excess_s == 0
    assert e.stops and e.stops[-1].home  # the flight home after the last fire
    assert pickle.loads(pickle.dumps(e)) == e


def test_a_dry_visit_is_marked_and_matches_the_cli(cli, tmp_path):
    s = garst.Scenario(SCENARIO)
    e = garst.evaluate(s, [[0, 1]])  # 8 s and 11 s of spraying with 15 s in the tank
    assert e.schedule[1].tank_empty and not e.schedule[0].tank_empty
    assert e.fires[1].reason == "out_of_water"
    path = tmp_path / "s.json"
    path.write_text(json.dumps(SCENARIO))
    solution = tmp_path / "sol.json"
    solution.write_text(json.dumps({"routes": [[0, 1]]}))
    out = json.loads(cli("evaluate", path, solution).stdout)
    assert out["battery_excess_s"] == e.metrics.battery_excess_s
    assert out["total_quench_time_s"] == e.metrics.total_quench_time_s


def test_without_supplies_the_metrics_have_no_battery_excess():
    plain = {k: v for k, v in SCENARIO.items() if k not in ("bases", "water_points")}
    plain["uavs"] = [{"x": 0, "y": 0}]
    assert garst.evaluate(garst.Scenario(plain), [[0, 1]]).metrics.battery_excess_s is None


def test_levels_follow_the_schedule_and_match_the_cli(cli, tmp_path):
    s = garst.Scenario(SCENARIO)
    routes = [[0, {"stop": "lake"}, 1]]
    e = garst.evaluate(s, routes)
    levels = e.levels
    assert levels[0].t_s == 0 and levels[0].tank_s == 15 and levels[0].battery_s == 1200
    # By hand from the schedule: the tank drops by each spray, and is full after the refill.
    first, second = e.schedule[0], e.schedule[1]
    after_first = [p for p in levels if p.t_s == first.end_s]
    assert after_first[-1].tank_s == 15 - first.quench_s
    refilled = [p for p in levels if p.t_s == e.stops[0].end_s]
    assert refilled[-1].tank_s == 15
    assert levels[-1].tank_s == 15 - second.quench_s
    # No base on the way: one sortie from t = 0 to the flight home.
    assert abs(levels[-1].battery_s - (1200 - e.stops[-1].arrive_s)) < 1e-9
    assert pickle.loads(pickle.dumps(levels[1])) == levels[1]
    path = tmp_path / "s.json"
    path.write_text(json.dumps(SCENARIO))
    solution = tmp_path / "sol.json"
    solution.write_text(json.dumps({"routes": routes}))
    out = json.loads(cli("evaluate", path, solution, "--schedule").stdout)
    assert [(p["t_s"], p["tank_s"], p["battery_s"]) for p in out["levels"]] == [
        (p.t_s, p.tank_s, p.battery_s) for p in levels]


def test_a_replan_starts_from_the_levels_of_the_state():
    def plan_with(tank_s):
        state = {"scenario": SCENARIO, "t_s": 100,
                 "uavs": [{"status": "idle", "x": 200, "y": 0, "tank_s": tank_s, "battery_s": 600}],
                 "fires": [{"status": "out"}, {"status": "burning", "area_m2": 150}]}
        return garst.replan(state, seed=1)
    assert plan_with(15).routes == [[1]]  # a full tank goes straight to fire b
    dry = plan_with(1)  # 1 s of water: a refill at the lake on the way
    assert dry.routes == [[{"stop": "lake"}, 1]]
    assert dry.metrics.infeasible == 0
    assert dry.to_dict()["levels"][0]["tank_s"] == 1


def test_a_simulated_mission_flies_its_stops_as_the_cli_writes_them(cli, tmp_path):
    s = garst.Scenario(SCENARIO)
    m = garst.simulate(s, seed=3, clairvoyant=False)
    assert m.fire_status == ["out", "out"]
    assert m.stops and any(not v.home for v in m.stops)  # a refill between the two fires
    assert any(isinstance(item, dict) for item in m.routes[0])
    to_stops = [f for f in m.flights if f.point >= 0]
    assert len(to_stops) == len(m.stops) and all(f.fire == -1 for f in to_stops)
    assert all(t.tank_empty == (not t.completed) for t in m.tasks)
    path = tmp_path / "s.json"
    path.write_text(json.dumps(SCENARIO))
    cli("simulate", path, "--seed", "3", "--no-clairvoyant", "-o", tmp_path / "m.json")
    written = json.loads((tmp_path / "m.json").read_text())
    mine = m.to_dict()
    for key in ("routes", "stops", "tasks", "flights", "metrics"):
        assert mine[key] == written[key], key


def test_exact_proves_the_optimum_over_its_family_and_says_so():
    """docs/exact.md#tanks-batteries-and-stops: the lake's refill (10 s) between the fires, not
    the base's (30 s); the claim's scope in the report, as in the CLI's info."""
    r = garst.solve(garst.Scenario(SCENARIO), solver="exact")
    assert r.routes == [[0, {"stop": "lake"}, 1]]
    assert r.report.proven_optimal
    assert "at most 2 times" in r.report.extra["proven_over"]
    with_limit = garst.solve(garst.Scenario(SCENARIO), solver="exact",
                             options={"max_visits": 1})
    assert "once at most" in with_limit.report.extra["proven_over"]
