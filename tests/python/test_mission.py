"""simulate and replan from Python run the mission `garst simulate` and `garst replan` run (same
seed, same options: the same file, processor times aside), and what they return holds what a
mission must: a lost UAV starts nothing after its loss, a fire nothing before it is reported."""

import json

import pytest

import garst

BUDGET = 1500  # plans scored per re-plan: the same mission on every run and machine
OPTIONS = {"population": 8}


def without_cpu(doc):
    """A mission file without the processor times of its plans, the one field that varies."""
    for plan in doc["replans"]:
        assert plan.pop("cpu_s") >= 0
    return doc


@pytest.fixture(scope="module")
def mission_path(tmp_path_factory):
    s = garst.generate(fires=8, uavs=3, seed=5, late_fires=3, uav_losses=1)
    path = tmp_path_factory.mktemp("mission") / "dynamic.json"
    s.save(str(path))
    return path


def cli_simulate(cli, tmp_path, path, *flags):
    out = tmp_path / "cli.mission.json"
    cli("simulate", path, "-o", out, "--seed", 4, "--replan-evaluations", BUDGET,
        "--option", "population=8", *flags)
    return json.loads(out.read_text())


@pytest.mark.parametrize("policy", ["reoptimise", "insert", "none"])
def test_same_mission_as_cli(cli, tmp_path, mission_path, policy):
    doc = cli_simulate(cli, tmp_path, mission_path, "--replan", policy)
    m = garst.simulate(garst.load(str(mission_path)), replan=policy, seed=4,
                       replan_evaluations=BUDGET, options=OPTIONS)
    saved = tmp_path / "py.mission.json"
    m.save(str(saved))
    assert without_cpu(json.loads(saved.read_text())) == without_cpu(doc)
    # The typed fields say what the file says.
    assert m.replan == policy and m.solver == "memetic" and m.seed == 4
    assert m.routes == doc["routes"]
    assert m.fire_status == doc["fire_status"]
    assert m.metrics.to_dict() == doc["metrics"]
    assert m.clairvoyant.to_dict() == doc["clairvoyant"]
    assert [t.fire for t in m.tasks] == [t["fire"] for t in doc["tasks"]]
    assert [f.origin for f in m.flights] == [f["from"] for f in doc["flights"]]
    assert [r.trigger for r in m.replans] == [r["trigger"] for r in doc["replans"]]


def test_no_clairvoyant_as_cli(cli, tmp_path, mission_path):
    doc = cli_simulate(cli, tmp_path, mission_path, "--no-clairvoyant")
    m = garst.simulate(garst.load(str(mission_path)), seed=4, replan_evaluations=BUDGET,
                       options=OPTIONS, clairvoyant=False)
    assert m.clairvoyant is None and doc["clairvoyant"] is None
    assert without_cpu(m.to_dict()) == without_cpu(doc)


def test_the_mission_keeps_its_events(data):
    # dynamic-n15: fires 0-4 reported at 30, 60, 90, 120, 150 s; UAV 4 lost at 60 s.
    s = garst.load(str(data / "dynamic-n15.json"))
    m = garst.simulate(s, seed=2, replan_evaluations=800)
    lost = {u: s.uavs[u].lost_s for u in range(s.num_uavs) if s.uavs[u].lost_s is not None}
    assert lost == {4: 60}
    for t in m.tasks:
        assert t.start_s >= s.fires[t.fire].appears_s  # nothing before the report
        if t.uav in lost:
            assert t.start_s <= lost[t.uav]  # nothing started after the loss
            if t.end_s > lost[t.uav] - 1e-9 and not t.completed:
                assert t.end_s == lost[t.uav]  # a quench under way ends at the loss
    for f in m.flights:
        if f.uav in lost:
            assert f.depart_s <= lost[f.uav] and f.arrive_s <= lost[f.uav]
    # One plan at the start and one per event time (five reports, one loss at 60 s with one).
    assert [r.t_s for r in m.replans] == [0, 30, 60, 90, 120, 150]
    assert m.replans[2].trigger == "fire " + s.fires[1].id + " appears, uav " + s.uavs[4].id + " lost"
    # The executed routes are the completed tasks; a fire is out iff a completed task put it out.
    done = {t.fire for t in m.tasks if t.completed}
    assert sorted(f for r in m.routes for f in r) == sorted(done)
    assert [j for j, st in enumerate(m.fire_status) if st == "out"] == sorted(done)
    assert m.metrics.infeasible == s.num_fires - len(done)
    assert m.metrics.total_quench_time_s == pytest.approx(sum(t.quench_s for t in m.tasks))


def test_state_and_replan_as_cli(cli, tmp_path, data):
    path = data / "dynamic-n15.json"
    state_file, plan_file = tmp_path / "cli.state.json", tmp_path / "cli.plan.json"
    cli_simulate(cli, tmp_path, path, "--state-at", 75, "--state", state_file)
    m = garst.simulate(garst.load(str(path)), seed=4, replan_evaluations=BUDGET,
                       options=OPTIONS, state_at=75)
    assert m.state.to_dict() == json.loads(state_file.read_text())
    assert m.state.t_s == 75
    cli("replan", state_file, "-o", plan_file, "--seed", 2, "--replan-evaluations", 1000)
    expected = json.loads(plan_file.read_text())
    for state in (m.state, str(state_file), state_file, m.state.to_dict()):
        plan = garst.replan(state, seed=2, replan_evaluations=1000)
        assert plan.to_dict() == expected
    assert plan.routes == expected["routes"]
    assert [(t.uav, t.fire) for t in plan.schedule] == [
        (t["uav"], t["fire"]) for t in expected["schedule"]]
    # The plan serves every burning fire of the state once, and no lost UAV.
    burning = [j for j, f in enumerate(m.state.fires) if f["status"] == "burning"]
    assert sorted(f for r in plan.routes for f in r) == burning
    for u, status in enumerate(m.state.uavs):
        if status["status"] == "lost":
            assert plan.routes[u] == []
    saved = tmp_path / "py.plan.json"
    plan.save(str(saved))
    assert json.loads(saved.read_text()) == expected


def test_no_state_without_state_at(mission_path):
    m = garst.simulate(garst.load(str(mission_path)), replan="insert", replan_evaluations=100)
    assert m.state is None


@pytest.mark.parametrize("kwargs, message", [
    ({"replan": "later"}, 'replan must be reoptimise, insert or none (got "later")'),
    ({"replan_evaluations": 0}, "replan_evaluations must be in [1, 1125899906842624] (got 0)"),
    ({"replan_time_limit": -1.0}, "replan_time_limit must be a finite number in [0, 1e+09] (got -1.0)"),
    ({"threads": 0}, "threads must be in [1, 256] (got 0)"),
    ({"solver": "nope"}, 'unknown solver "nope"'),
    ({"options": {"bogus": 1}}, 'solver "memetic" has no option "bogus"'),
])
def test_bad_options(mission_path, kwargs, message):
    with pytest.raises(garst.InputError) as caught:
        garst.simulate(garst.load(str(mission_path)), **kwargs)
    assert str(caught.value).startswith(message)


def test_bad_state_names_the_field(tmp_path, data):
    m = garst.simulate(garst.load(str(data / "dynamic-n15.json")), replan="insert", state_at=75)
    doc = m.state.to_dict()
    doc["t_s"] = -5
    with pytest.raises(garst.InputError, match=r"^state: t_s"):
        garst.replan(doc)


def test_a_mission_with_crews_shares_its_quenches(tmp_path):
    # "big" is too large for one UAV: with crews both spray it, and the state at 100 s (both at
    # it) says the mission plans crews, with the fire's area; a re-plan keeps both on it.
    path = tmp_path / "pair.json"
    path.write_text(json.dumps({
        "speed": 10, "quench_rate": 20, "spread_rate": 0.07,
        "uavs": [{"x": 0, "y": 0, "id": "north"}, {"x": -600, "y": 0, "id": "south"}],
        "fires": [{"x": 200, "y": 0, "radius": 60, "id": "big"}]}))
    s = garst.load(str(path))
    m = garst.simulate(s, seed=1, replan_evaluations=2000, options={"crews": True}, state_at=100)
    assert m.metrics.infeasible == 0
    assert sorted(t.uav for t in m.tasks if t.fire == 0) == [0, 1]
    assert m.state.crews
    assert m.state.to_dict()["crews"] is True
    assert [u["status"] for u in m.state.uavs] == ["quenching", "quenching"]
    assert m.state.fires[0]["area_m2"] > 0
    plan = garst.replan(m.state, seed=2, replan_evaluations=1000, options={"crews": True})
    assert plan.routes == [[0], [0]]
    without = garst.simulate(s, seed=1, replan_evaluations=2000)
    assert without.metrics.infeasible == 1
    assert not garst.simulate(s, seed=1, replan_evaluations=2000, state_at=100).state.crews
