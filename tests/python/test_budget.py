"""time_limit in garst.solve: None is `garst solve`'s default budget (docs/solvers.md#default-budget),
math.inf no limit, and nothing else outside [0, 1e9] is taken."""

import math

import pytest

import garst


def test_no_limit_and_the_default_give_the_plan_of_a_run_that_ends_on_its_own():
    s = garst.generate(fires=15, uavs=3, seed=2)
    default = garst.solve(s, seed=4)
    unlimited = garst.solve(s, seed=4, time_limit=math.inf)
    assert unlimited.routes == default.routes
    assert not default.report.stopped_by_time_limit


def test_a_tiny_limit_cuts_the_run():
    s = garst.generate(fires=30, uavs=3, seed=2)
    assert garst.solve(s, solver="garst", time_limit=1e-9).report.stopped_by_time_limit


@pytest.mark.parametrize("bad", [-1.0, -math.inf, math.nan, 2e9])
def test_other_limits_are_refused(bad):
    with pytest.raises(ValueError, match="time_limit"):
        garst.solve(garst.generate(fires=5, uavs=2, seed=1), time_limit=bad)
