#!/usr/bin/python3
"""memetic with tanks, batteries and stops against exact's optimum with them
(docs/exact.md#tanks-batteries-and-stops, docs/memetic.md#refill-stops), issue 22's figure: on how
many of 100 small instances memetic's plan is optimal.

The instances: `garst generate --fires n --uavs m --seed k` (the paper's generator: radii 5-15 m,
1 km square), with a base at the centre (refill 60 s) where every UAV starts, a water point at a
random place (refill 10-30 s) and, drawn by random.Random(k): each UAV's tank 3-15 s (a fire of
these sizes needs 2-20 s of spraying) and, for half of them, a battery of 5-20 minutes. Half of
them n = 4, half n = 5, all with m = 2, k = 1..runs/2 each. (A different set from the tests',
tests/solvers/test_memetic_supplies.cpp, which draws its own.) Each is solved by

  garst solve S --solver exact                                   (the optimum over its family)
  garst solve S --solver memetic --seed 1 --threads 1 --evaluation-limit 20000

memetic's plan is optimal when its battery excess and unserved priority equal the optimum's and
its total quench time is within 1e-6 relative. Prints the count, then what exact's proof costs at
n = 4..6, m = 2 and n = 3..4, m = 3 (seeds 1 and 2, one solve at a time).

usage: bench/exact_supplies.py [--garst build/garst] [--runs 100] [--jobs 2] [--work DIR]
                              [--only optimal|cost]
"""
import json
import os
import random
import subprocess
import time

import bench_args


def scenario(garst, n, m, k, path):
    doc = bench_args.generated(garst, n, m, k, path)
    rng = random.Random(k)
    doc["bases"] = [{"id": "base", "x": 500, "y": 500, "refill_s": 60}]
    doc["water_points"] = [{"id": "lake", "x": rng.uniform(0, 1000), "y": rng.uniform(0, 1000),
                            "refill_s": rng.uniform(10, 30)}]
    for uav in doc["uavs"]:
        uav["base"] = "base"
        uav.pop("x"), uav.pop("y")  # at its base
        uav["tank_s"] = rng.uniform(3, 15)
        if rng.random() < 0.5:
            uav["endurance_s"] = rng.uniform(300, 1200)
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


def solve(garst, path, solver, out):
    cmd = [garst, "solve", path, "--solver", solver, "-q", "-o", out]
    if solver == "memetic":
        cmd += ["--seed", "1", "--threads", "1", "--evaluation-limit", "20000"]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(out) as f:
        doc = json.load(f)
    metrics = doc["metrics"]
    unserved = metrics.get("unserved_priority", metrics["infeasible"])
    return (metrics.get("battery_excess_s", 0.0), unserved, metrics["total_quench_time_s"],
            doc.get("info", {}), sum(isinstance(item, dict) for r in doc["routes"] for item in r))


def same(a, b):
    return a[0] == b[0] and a[1] == b[1] and abs(a[2] - b[2]) <= 1e-6 * max(1.0, b[2])


def better(a, b):
    if a[0] != b[0]:
        return a[0] < b[0]
    return a[1] < b[1] or (a[1] == b[1] and a[2] < b[2] * (1 - 1e-9))


def main():
    args, work, pool = bench_args.side_by_side("garst-exact-supplies-", ("optimal", "cost"))
    if "optimal" in args.only:
        memetic_against_exact(args, work, pool)
    if "cost" in args.only:
        cost_of_the_proof(args, work)


def memetic_against_exact(args, work, pool):
    jobs = []
    for n in (4, 5):
        for k in range(1, args.runs // 2 + 1):
            path = scenario(args.garst, n, 2, k, os.path.join(work, f"n{n}-m2-{k}.json"))
            jobs.append(((n, 2, k), [pool.submit(solve, args.garst, path, solver,
                                                 f"{path}.{solver}.out.json")
                                     for solver in ("exact", "memetic")]))
    optimal, with_stops, worse = 0, 0, []
    for (n, m, k), futures in jobs:
        best, memetic = (f.result() for f in futures)
        assert not better(memetic, best), f"memetic beat exact on {n}/{m}/{k}"
        assert best[3]["proven_optimal"], f"not proven on {n}/{m}/{k}"
        optimal += same(memetic, best)
        with_stops += best[4] > 0
        if not same(memetic, best):
            worse.append(f"n{n}-m{m}-{k}: memetic {memetic[:3]}, optimum {best[:3]}")
    print(f"memetic optimal on {optimal} of {len(jobs)} instances with tanks and stops "
          f"(the optimum stops to refill on {with_stops} of them)")
    for line in worse:
        print("  not optimal:", line)



def cost_of_the_proof(args, work):
    print("\n| n | m | seed | routes walked | cut by the battery | wall s |")
    print("|---|---|---|---|---|---|")
    for n, m in ((4, 2), (5, 2), (6, 2), (3, 3), (4, 3)):
        for k in (1, 2):
            path = scenario(args.garst, n, m, k, os.path.join(work, f"t-n{n}-m{m}-{k}.json"))
            start = time.monotonic()
            info = solve(args.garst, path, "exact", path + ".out.json")[3]
            wall = time.monotonic() - start
            assert info["proven_optimal"]
            print(f"| {n} | {m} | {k} | {info['routes_walked']} | {info['pruned']} | {wall:.1f} |",
                  flush=True)


if __name__ == "__main__":
    main()
