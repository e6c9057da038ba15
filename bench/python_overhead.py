#!/usr/bin/env python3
"""The cost of calling garst from Python (docs/python.md#overhead):

1. garst.evaluate on n = 25, m = 5 (the scenario of bench_evaluator's BM_EvaluateFullSchedule:
   generate 25 fires, 5 UAVs, seed 1; 64 random plans of every fire), per call, to set against
       build/bench/bench_evaluator --benchmark_filter=BM_EvaluateFullSchedule
2. garst.solve against `garst solve` (a process: start, read, solve, write) on the same scenario.
Each figure is given as wall-clock and as processor time (this process's, or the CLI child's):
on a shared machine only the second compares the two sides fairly.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [build/garst]
"""

import json
import os
import random
import resource
import subprocess
import sys
import tempfile
import time

import garst


def random_plans(n, m, count, rng):
    plans = []
    for _ in range(count):
        order = list(range(n))
        rng.shuffle(order)
        cuts = sorted(rng.sample(range(1, n), m - 1))
        bounds = [0, *cuts, n]
        plans.append([order[bounds[k]:bounds[k + 1]] for k in range(m)])
    return plans


def cpu_seconds():
    """Processor time of this process and of its finished children: unlike the wall clock it
    hardly moves when other work shares the machine."""
    me = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + children.ru_utime + children.ru_stime


def per_call(fn, repeat):
    """(wall, cpu) seconds per call, each the best of 5 rounds (the machine may be shared)."""
    best_wall = best_cpu = float("inf")
    for _ in range(5):
        t0, c0 = time.perf_counter(), cpu_seconds()
        for k in range(repeat):
            fn(k)
        best_wall = min(best_wall, (time.perf_counter() - t0) / repeat)
        best_cpu = min(best_cpu, (cpu_seconds() - c0) / repeat)
    return best_wall, best_cpu


def main():
    cli = sys.argv[1] if len(sys.argv) > 1 else "build/garst"
    s = garst.generate(fires=25, uavs=5, seed=1)
    plans = random_plans(25, 5, 64, random.Random(2))
    wall, cpu = per_call(lambda k: garst.evaluate(s, plans[k & 63]), 20000)
    print(f"garst.evaluate n=25 m=5: {wall * 1e6:.2f} us per call (cpu {cpu * 1e6:.2f} us)")

    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "s.json")
        s.save(path)
        for solver, limit in (("greedy", 0), ("memetic", 20000)):
            args = ["--evaluation-limit", str(limit)] if limit else []
            kwargs = {"evaluation_limit": limit} if limit else {}
            in_python = per_call(lambda k: garst.solve(s, solver=solver, **kwargs), 3)
            out = os.path.join(folder, "o.json")
            command = [cli, "solve", path, "--solver", solver, "-q", "-o", out, *args]
            in_cli = per_call(lambda k: subprocess.run(command, check=True,
                                                       stderr=subprocess.DEVNULL), 3)
            solver_s = json.load(open(out))["runtime_s"]
            print(f"solve {solver:8} python {in_python[0] * 1e3:8.2f} ms (cpu "
                  f"{in_python[1] * 1e3:.2f})   cli process {in_cli[0] * 1e3:8.2f} ms (cpu "
                  f"{in_cli[1] * 1e3:.2f})   (solver itself {solver_s * 1e3:.2f} ms wall)")


if __name__ == "__main__":
    main()
