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
