"""garst.plotting draws the evaluator's flights and tasks on matplotlib Axes: every segment and
bar is checked against positions and times taken from the scenario's document and the schedule,
not from the drawing code."""

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import garst  # noqa: E402
from garst import plotting  # noqa: E402


@pytest.fixture
def solved():
    s = garst.generate(fires=9, uavs=3, seed=21)
    return s, garst.solve(s, solver="exact")


def test_numpy_views_are_the_documents_numbers(solved):
    s, _ = solved
    doc = s.to_dict()
    assert s.fire_positions.shape == (9, 2) and s.uav_positions.shape == (3, 2)
    assert s.fire_positions.tolist() == [[f["x"], f["y"]] for f in doc["fires"]]
    assert s.uav_positions.tolist() == [[u["x"], u["y"]] for u in doc["uavs"]]
    d = s.distance_matrix
    a, b = doc["fires"][2], doc["fires"][7]
    assert d[2, 7] == pytest.approx(math.hypot(a["x"] - b["x"], a["y"] - b["y"]), rel=1e-12)
    assert np.allclose(d, d.T) and np.all(np.diag(d) == 0)


def test_legs_follow_the_routes(solved):
    s, r = solved
    legs = r.evaluation.legs
    served = [t for t in r.schedule if t.feasible]
    assert len(legs) == len(served)  # skip: one flight per served task
    for route_uav, route in enumerate(r.routes):
        mine = [leg for leg in legs if leg.uav == route_uav]
        assert [leg.to_fire for leg in mine] == [f for f in route
                                               if any(t.fire == f and t.feasible for t in served)]
        if mine:
            assert mine[0].from_fire is None
            for before, after in zip(mine, mine[1:]):
                assert after.from_fire == before.to_fire and after.depart_s >= before.arrive_s


def test_route_map_draws_every_flight_from_where_the_uav_was(solved):
    s, r = solved
    doc = s.to_dict()
    fig, ax = plt.subplots()
    assert plotting.routes(s, r, ax=ax) is ax
    lines = [line for line in ax.get_lines() if (line.get_gid() or "").startswith("leg ")]
    assert len(lines) == len(r.evaluation.legs)
    for line, leg in zip(lines, r.evaluation.legs):
        start = doc["uavs"][leg.uav] if leg.from_fire is None else doc["fires"][leg.from_fire]
        end = doc["fires"][leg.to_fire]
        assert list(line.get_xdata()) == [start["x"], end["x"]]
        assert list(line.get_ydata()) == [start["y"], end["y"]]
    plt.close(fig)


def test_gantt_draws_a_bar_per_served_task_and_a_line_per_flight(solved):
    s, r = solved
    ax = plotting.gantt(r)
    bars = [p for p in ax.patches if (p.get_gid() or "").startswith("task ")]
    served = [t for t in r.schedule if t.feasible]
    assert len(bars) == len(served)
    for bar, task in zip(bars, served):
        assert bar.get_x() == pytest.approx(task.start_s)
        assert bar.get_width() == pytest.approx(task.quench_s)
        assert bar.get_y() + bar.get_height() / 2 == pytest.approx(task.uav)
    flights = [line for line in ax.get_lines() if (line.get_gid() or "").startswith("flight ")]
    assert [list(f.get_xdata()) for f in flights] == [[leg.depart_s, leg.arrive_s]
                                                      for leg in r.evaluation.legs]
    # Routes are scored first when given bare; they need their scenario.
    assert len(plotting.gantt(r.routes, scenario=s).patches) == len(served)
    with pytest.raises(TypeError, match="scenario"):
        plotting.gantt(r.routes)
    plt.close("all")


def test_schedule_as_a_dataframe(solved, monkeypatch):
    pandas = pytest.importorskip("pandas")
    s, r = solved
    table = r.schedule.to_dataframe()
    assert isinstance(table, pandas.DataFrame) and len(table) == len(r.schedule)
    assert table["start_s"].tolist() == [t.start_s for t in r.schedule]
    monkeypatch.setitem(__import__("sys").modules, "pandas", None)  # as if it were missing
    with pytest.raises(ImportError, match="to_dataframe needs pandas"):
        r.schedule.to_dataframe()


def test_areas_follow_the_fire_physics(solved):
    """Growth until the task starts, then mitigation until the fire is out: checked against the
    circle's equation dA/dt = 2·sqrt(pi·A)·phi_s - phi_q, by finite differences of the drawn
    curve, and against the schedule's start area."""
    s, r = solved
    ax = plotting.areas(s, r)
    lines = {line.get_gid(): line for line in ax.get_lines()}
    phi_s = s.mission_spread_rate
    for task in (t for t in r.schedule if t.feasible):
        grow = lines[f"growth fire {task.fire}"]
        assert grow.get_ydata()[-1] == pytest.approx(task.start_area_m2, rel=1e-9)
        quench = lines[f"quench fire {task.fire}"]
        t, a = np.asarray(quench.get_xdata()), np.asarray(quench.get_ydata())
        assert a[0] == pytest.approx(task.start_area_m2) and a[-1] == pytest.approx(0, abs=1e-6)
        phi_q = s.uavs[task.uav].quench_rate or s.mission_quench_rate
        k = len(t) // 3
        slope = (a[k + 1] - a[k - 1]) / (t[k + 1] - t[k - 1])
        expected = 2 * math.sqrt(math.pi * a[k]) * phi_s - phi_q
        assert slope == pytest.approx(expected, rel=2e-2, abs=1e-3)
    plt.close("all")
