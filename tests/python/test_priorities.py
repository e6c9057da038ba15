"""Priorities from Python (docs/model.md#priorities): a fire's priority as the scenario gives
it, the unserved priority of a plan by hand, solve weighing fires as the CLI does, and
import_firms taking the same assets file as `garst import-firms --assets`."""

import json
import pathlib
import pickle

import garst

# One UAV serves the town (fire 0) or fires a and b, not all three
# (tests/schedule/test_priorities.cpp works it out).
def town_or_two(priority):
    return {
        "speed": 20, "quench_rate": 20, "spread_rate": 0.07,
        "uavs": [{"x": 0, "y": 0}],
        "fires": [{"x": 1000, "y": 0, "radius": 35, "id": "town", "priority": priority},
                  {"x": -1000, "y": 0, "radius": 20, "id": "a"},
                  {"x": -1000, "y": 20, "radius": 20, "id": "b"}],
    }


def test_priorities_are_read_and_weigh_the_unserved_fires():
    s = garst.Scenario(town_or_two(1.9))
    assert s.fires[0].priority == 1.9 and s.fires[1].priority is None
    two = garst.evaluate(s, [[1, 2]])
    assert two.metrics.infeasible == 1 and two.metrics.unserved_priority == 1.9
    assert garst.evaluate(s, [[0]]).metrics.unserved_priority == 2.0
    assert pickle.loads(pickle.dumps(two.metrics)) == two.metrics
    assert two.metrics.to_dict()["unserved_priority"] == 1.9


def test_solve_takes_the_town_when_it_weighs_more_than_two_fires():
    assert garst.solve(garst.Scenario(town_or_two(1.9)), seed=1).routes == [[1, 2]]
    assert garst.solve(garst.Scenario(town_or_two(2.1)), seed=1).routes == [[0]]


def test_a_bad_priority_is_an_input_error():
    try:
        garst.Scenario(town_or_two(0))
    except garst.InputError as e:
        assert "fires[0].priority must be positive" in str(e)
    else:
        raise AssertionError("a priority of 0 was accepted")


def test_import_firms_takes_an_assets_file(tmp_path):
    assets = tmp_path / "assets.geojson"
    assets.write_text(json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-122.51, 38.441]},
         "properties": {"name": "here", "weight": 4, "radius": 100}}]}))
    csv = pathlib.Path(__file__).resolve().parents[1] / "data" / "tiny-firms.csv"
    s = garst.import_firms(csv, uavs=[(-122.5, 38.5)], assets=assets)
    # The first detection is on the asset; the next 0.6 km away, out of its 100 m.
    assert s.fires[0].priority == 5.0
    assert all(f.priority is None for f in s.fires[1:])
