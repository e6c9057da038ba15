"""Ctrl-C during a long solve: KeyboardInterrupt reaches Python promptly, the interpreter lives
on, and the module still works. The signal is real (SIGINT to this process); the time is
measured but asserted generously, as the machine may be shared (never a tight timing)."""

import os
import signal
import threading
import time

import pytest

import garst


@pytest.mark.skipif(not hasattr(signal, "SIGINT"), reason="needs SIGINT")
def test_sigint_stops_a_long_memetic_solve():
    s = garst.generate(fires=60, uavs=6, seed=2)
    sent = {}

    def interrupt():
        sent["at"] = time.monotonic()
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(0.5, interrupt)
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        # Without the interrupt this runs for its whole time limit (no other stopping rule).
        garst.solve(s, solver="memetic", seed=1, time_limit=120,
                    options={"max_iterations": 10**12, "stop_after": 10**12})
    stopped = time.monotonic()
    timer.join()
    print(f"stopped {stopped - sent['at']:.3f} s after SIGINT")
    assert stopped - sent["at"] < 5.0
    # Still usable afterwards.
    assert garst.solve(s, solver="greedy").metrics.J > 0


def interrupt_soon(sent):
    def interrupt():
        sent["at"] = time.monotonic()
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(0.5, interrupt)
    timer.start()
    return timer


@pytest.mark.skipif(not hasattr(signal, "SIGINT"), reason="needs SIGINT")
def test_sigint_stops_a_long_simulation():
    # Each of the mission's plans would run for its whole 120 s budget.
    s = garst.generate(fires=40, uavs=5, seed=2, late_fires=3)
    sent = {}
    timer = interrupt_soon(sent)
    with pytest.raises(KeyboardInterrupt):
        garst.simulate(s, seed=1, replan_time_limit=120,
                       options={"max_iterations": 10**12, "stop_after": 10**12})
    stopped = time.monotonic()
    timer.join()
    assert stopped - sent["at"] < 5.0


@pytest.mark.skipif(not hasattr(signal, "SIGINT"), reason="needs SIGINT")
def test_sigint_stops_a_study_with_a_python_solver():
    calls = []

    def slow(scenario, seed):
        calls.append(seed)
        time.sleep(0.05)
        return garst.solve(scenario, solver="greedy").routes

    sent = {}
    timer = interrupt_soon(sent)
    with pytest.raises(KeyboardInterrupt):
        garst.montecarlo(fires=[6], uavs=2, runs=100000, solver=slow, threads=2)
    stopped = time.monotonic()
    timer.join()
    assert stopped - sent["at"] < 5.0
    assert 0 < len(calls) < 100000


@pytest.mark.skipif(not hasattr(signal, "SIGINT"), reason="needs SIGINT")
def test_sigint_stops_a_comparison_of_built_in_solvers():
    # Each memetic run would last its whole 120 s time limit; the GIL is released meanwhile.
    sent = {}
    timer = interrupt_soon(sent)
    with pytest.raises(KeyboardInterrupt):
        garst.compare_study(solvers=["greedy", "memetic"], instances=50, fires=40, uavs=5,
                            time_limit=120,
                            options={"memetic": {"max_iterations": 10**12, "stop_after": 10**12}})
    stopped = time.monotonic()
    timer.join()
    assert stopped - sent["at"] < 5.0


@pytest.mark.skipif(not hasattr(signal, "SIGINT"), reason="needs SIGINT")
def test_sigint_stops_a_calibration():
    sent = {}
    timer = interrupt_soon(sent)
    with pytest.raises(KeyboardInterrupt):
        garst.calibrate(from_=0.05, to=0.05, runs=1000, solver="memetic", fires=[25])
    stopped = time.monotonic()
    timer.join()
    assert stopped - sent["at"] < 5.0
