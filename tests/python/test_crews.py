"""Crews from Python (docs/model.md#crews): a fire in two routes is a crew, Evaluation.fires says
who put each fire out or why nobody did, the same records as `garst evaluate --fires`, and they
pickle."""

import json
import math
import pickle

import garst

SCENARIO = {
    "speed": 10, "quench_rate": 20, "spread_rate": 0.07,
    "uavs": [{"x": 0, "y": 0, "id": "north"}, {"x": -600, "y": 0, "id": "south"}],
    "fires": [{"x": 200, "y": 0, "radius": 60, "id": "big"},
              {"x": 0, "y": 300, "radius": 5, "id": "small"}],
}


def test_a_crew_puts_out_what_one_uav_cannot():
    s = garst.Scenario(SCENARIO)
    alone = garst.evaluate(s, [[1, 0], []])
    assert not alone.crews
    assert not alone.fires[0].served and alone.fires[0].reason == "too_large"
    assert alone.fires[0].smallest_team == 2
    crew = garst.evaluate(s, [[1, 0], [0]])
    assert crew.crews
    big = crew.fires[0]
    assert big.served and big.reason is None and big.crew == [0, 1]
    # South flies 800 m at 10 m/s: it starts spraying at 80 s; the record ends at 0 when out.
    assert math.isclose(crew.schedule[2].start_s, 80)
    assert big.spray_changes[-1] == (big.out_s, 0.0, 0.0)
    assert math.isclose(big.spray_changes[-2][2], 40)  # both UAVs' rates
    assert pickle.loads(pickle.dumps(crew)) == crew


def test_fires_are_the_cli_records(cli, tmp_path):
    path = tmp_path / "s.json"
    path.write_text(json.dumps(SCENARIO))
    solution = tmp_path / "sol.json"
    solution.write_text(json.dumps({"routes": [[1, 0], [0]]}))
    from_cli = json.loads(cli("evaluate", path, solution, "--fires").stdout)["fires"]
    e = garst.evaluate(garst.load(str(path)), [[1, 0], [0]])
    for record, fire in zip(from_cli, e.fires):
        assert record["served"] == fire.served
        assert record["crew"] == fire.crew
        assert record["smallest_team"] == fire.smallest_team
        if fire.served:
            assert record["out_s"] == fire.out_s
