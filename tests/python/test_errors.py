"""Bad input from Python raises garst.InputError (a ValueError) with the one-line message the
command line prints after "error: ", the file name replaced by what took its place."""

import json
import math

import numpy as np
import pytest

import garst
from conftest import write_json

GOOD_UAVS = [(0, 0), (100, 100)]


def cli_error(cli, *args):
    done = cli(*args, check=False)
    assert done.returncode == 2, done
    line = done.stderr.strip().splitlines()[-1]
    assert line.startswith("error: ")
    return line[len("error: "):]


def test_input_error_is_value_error():
    assert issubclass(garst.InputError, ValueError)


def test_a_refused_instance_is_a_refusal_and_an_input_error(cli, tmp_path):
    """The kinds of error (docs/python.md#errors): exact refuses 30 fires as the CLI does, whose
    exit status for a refusal is 3, not bad input's 2."""
    assert issubclass(garst.RefusedError, garst.InputError)
    big = garst.generate(fires=30, uavs=2, seed=4)
    with pytest.raises(garst.RefusedError) as caught:
        garst.solve(big, solver="exact")
    assert str(caught.value).startswith("exact: instance out of reach (30 fires (at most 26))")
    big.save(str(tmp_path / "big.json"))
    done = cli("solve", tmp_path / "big.json", "--solver", "exact", "-q", "-o",
               tmp_path / "out.json", check=False)
    assert done.returncode == 3, done
    assert done.stderr.strip() == "error: " + str(caught.value)


def test_bad_input_is_not_a_refusal():
    with pytest.raises(garst.InputError) as caught:
        garst.solve(garst.generate(fires=3, uavs=1), threads=0)
    assert not isinstance(caught.value, garst.RefusedError)


@pytest.mark.parametrize("radius", [math.nan, math.inf, np.float64("nan")])
def test_non_finite_radius(radius):
    with pytest.raises(garst.InputError) as caught:
        garst.Scenario(fires=[(10, 10, 5), (20, 20, radius)], uavs=GOOD_UAVS)
    shown = {"nan": "NaN", "inf": "inf"}[str(float(radius))]
    assert str(caught.value) == f"scenario: fires[1].radius must be finite (got {shown})"


def test_nan_in_a_numpy_array():
    fires = np.array([[10.0, 10.0, 5.0], [20.0, 20.0, np.nan]])
    with pytest.raises(garst.InputError, match=r"^scenario: fires\[1\]\.radius must be finite"):
        garst.Scenario(fires=fires, uavs=np.array(GOOD_UAVS, dtype=float))


def test_same_message_as_the_file_reader(cli, tmp_path):
    # A negative radius: the file reader's message, after the file name, is the Python one.
    doc = {"speed": 20, "quench_rate": 20, "spread_rate": 0.07,
           "uavs": [{"x": 0, "y": 0}], "fires": [{"x": 1, "y": 2, "radius": -2}]}
    path = write_json(tmp_path / "bad.json", doc)
    from_cli = cli_error(cli, "solve", path, "-q", "-o", tmp_path / "out.json")
    with pytest.raises(garst.InputError) as caught:
        garst.Scenario(doc)
    assert from_cli == f"{path}: " + str(caught.value)[len("scenario: "):]
    with pytest.raises(garst.InputError) as loaded:
        garst.load(str(path))
    assert str(loaded.value) == from_cli
    assert not (tmp_path / "out.json").exists()


def test_fire_twice_in_routes(cli, tmp_path, data):
    path = data / "paper-n15.json"
    s = garst.load(str(path))
    routes = [[0, 1], [2, 3, 2]] + [[] for _ in range(s.num_uavs - 2)]
    solution = write_json(tmp_path / "sol.json", {"routes": routes})
    from_cli = cli_error(cli, "evaluate", path, solution)
    with pytest.raises(garst.InputError) as caught:
        garst.evaluate(s, routes)
    assert str(caught.value) == "evaluate: routes[1][2] names fire 2 twice in one route"
    assert from_cli == f"{solution}: routes[1][2] names fire 2 twice in one route"
    # In two routes it is a crew (docs/model.md#crews).
    crew = [[0, 1], [2, 0]] + [[] for _ in range(s.num_uavs - 2)]
    assert garst.evaluate(s, crew).crews


def test_bad_routes_shapes(data):
    s = garst.load(str(data / "paper-n15.json"))
    with pytest.raises(garst.InputError, match="one list per UAV"):
        garst.evaluate(s, [[0]])
    with pytest.raises(garst.InputError, match=r"routes\[0\]\[0\] must be a fire index in \[0, 15\)"):
        garst.evaluate(s, [[99]] + [[] for _ in range(s.num_uavs - 1)])
    for entry in (1.5, 1.0, np.float64(2.0)):  # a float is no index, even a whole one
        with pytest.raises(garst.InputError,
                           match=r"^evaluate: routes\[0\]\[0\] must be an integer, a fire index"):
            garst.evaluate(s, [[entry]] + [[] for _ in range(s.num_uavs - 1)])
    assert garst.evaluate(s, [[np.int64(2)]] + [[] for _ in range(s.num_uavs - 1)]).metrics


def test_unknown_solver_option(cli, tmp_path, data):
    path = data / "paper-n15.json"
    s = garst.load(str(path))
    from_cli = cli_error(cli, "solve", path, "--option", "bogus=1", "-o", tmp_path / "o.json")
    with pytest.raises(garst.InputError) as caught:
        garst.solve(s, options={"bogus": 1})
    assert str(caught.value) == from_cli
    # A value out of range, and a solver that does not exist.
    from_cli = cli_error(cli, "solve", path, "--option", "population=0", "-o", tmp_path / "o.json")
    with pytest.raises(garst.InputError) as caught:
        garst.solve(s, options={"population": 0})
    assert str(caught.value) == from_cli
    from_cli = cli_error(cli, "solve", path, "--solver", "nope", "-o", tmp_path / "o.json")
    with pytest.raises(garst.InputError) as caught:
        garst.solve(s, solver="nope")
    assert str(caught.value) in from_cli


def test_other_bad_arguments(data):
    s = garst.load(str(data / "paper-n15.json"))
    with pytest.raises(garst.InputError, match="policy must be skip or visit"):
        garst.evaluate(s, [[] for _ in range(s.num_uavs)], policy="maybe")
    with pytest.raises(garst.InputError, match="time_limit"):
        garst.solve(s, time_limit=math.nan)
    with pytest.raises(garst.InputError, match="fires must be a count"):
        garst.generate(fires=0, uavs=2)
    with pytest.raises(garst.InputError, match=r"uavs\[0\] must be \(x, y\)"):
        garst.Scenario(fires=[(1, 2, 3)], uavs=[(1, 2, 3)])
    with pytest.raises(garst.InputError, match="no-such-file"):
        garst.load("no-such-file.json")
    with pytest.raises(IndexError):
        s.deadline(99, 0)
    with pytest.raises(TypeError):
        garst.Scenario(fires=[(1, 2, object())], uavs=GOOD_UAVS)


@pytest.mark.parametrize("call, name", [
    (lambda s: garst.solve(s, seed="x"), "solve"),
    (lambda s: garst.evaluate(3, [[0]]), "evaluate"),
    (lambda s: garst.simulate(s, threads="two"), "simulate"),
    (lambda s: s.deadline("a", 0), "deadline"),
    (lambda s: s.area_at(0, "soon"), "area_at"),
])
def test_arguments_of_the_wrong_type_are_one_line(call, name):
    """pybind11's TypeError lists every signature on many lines; garst's is one line that says
    what was given and what the function takes."""
    s = garst.generate(fires=3, uavs=1)
    with pytest.raises(TypeError) as caught:
        call(s)
    text = str(caught.value)
    assert "\n" not in text
    assert text.startswith(f"{name}(): incompatible function arguments: invoked with "), text
    assert f"; it takes {name}(" in text
    # Other TypeErrors are left as they are.
    with pytest.raises(TypeError, match="^solver must be a registry name or a callable"):
        garst.solve(s, solver=3)
