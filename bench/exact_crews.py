#!/usr/bin/python3
"""memetic with crews against the proven optimum with crews (docs/memetic.md#crews,
docs/exact.md#crews), issue 21's figure: on how many of 100 small instances memetic's plan is
optimal.

The instances: `garst generate --fires n --uavs m --seed k`, its fire radii then redrawn in
[10, 70] m (random.Random(k)), so that some fires are past one UAV's critical radius (45.5 m) and
need a crew, as in tests/solvers/test_memetic_crews.cpp. Half of them n = 4, m = 2, half n = 3,
m = 3 (the sizes that test brute-forces), k = 1..runs/2 each. Each is solved by

  garst solve S --solver exact --option crews=true            (the optimum, proven)
  garst solve S --solver exact                                 (one UAV per fire)
  garst solve S --solver memetic --option crews=true --seed 1 --threads 1

memetic's plan is optimal when its unserved priority equals the optimum's and its total quench
time is within 1e-6 relative. Prints the count, and on how many instances crews beat every
single-UAV plan; then what exact's proof costs at n = 4..6, m = 2 and n = 3..4, m = 3 (seeds 1
and 2, one solve at a time), and with EXACT_CREWS_N5M3=1 in the environment also at n = 5, m = 3
(past the default limit: --option max_crew_plans=40000000, minutes).

usage: bench/exact_crews.py [--garst build/garst] [--runs 100] [--jobs 2] [--work DIR]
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
    for fire in doc["fires"]:
        fire["radius"] = rng.uniform(10, 70)
        fire.pop("initial_area", None)
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


def solve(garst, path, solver, crews, out, extra=()):
    cmd = [garst, "solve", path, "--solver", solver, "-q", "-o", out, *extra]
    if solver == "memetic":
        cmd += ["--seed", "1", "--threads", "1"]
    if crews:
        cmd += ["--option", "crews=true"]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(out) as f:
        doc = json.load(f)
    metrics = doc["metrics"]
    unserved = metrics.get("unserved_priority", metrics["infeasible"])
    return unserved, metrics["total_quench_time_s"], doc.get("info", {})


def same(a, b):
    return a[0] == b[0] and abs(a[1] - b[1]) <= 1e-6 * max(1.0, b[1])


def better(a, b):
    return a[0] < b[0] or (a[0] == b[0] and a[1] < b[1] * (1 - 1e-9))


def main():
    args, work, pool = bench_args.side_by_side("garst-exact-crews-")
    jobs = []
    for n, m in ((4, 2), (3, 3)):
        for k in range(1, args.runs // 2 + 1):
            path = scenario(args.garst, n, m, k, os.path.join(work, f"n{n}-m{m}-{k}.json"))
            jobs.append(((n, m, k), [pool.submit(solve, args.garst, path, solver, crews,
                                                 f"{path}.{solver}-{crews}.out.json")
                                     for solver, crews in (("exact", True), ("exact", False),
                                                           ("memetic", True))]))
    optimal, crews_help, worse = 0, 0, []
    for (n, m, k), futures in jobs:
        best, single, memetic = (f.result() for f in futures)
        assert not better(memetic, best), f"memetic beat the proven optimum on {n}/{m}/{k}"
        assert best[2].get("proven_optimal", True), f"not proven on {n}/{m}/{k}"
        optimal += same(memetic, best)
        crews_help += better(best, single)
        if not same(memetic, best):
            worse.append(f"n{n}-m{m}-{k}: memetic {memetic[:2]}, optimum {best[:2]}")
    print(f"memetic with crews optimal on {optimal} of {len(jobs)} instances "
          f"(crews beat every single-UAV plan on {crews_help} of them)")
    for line in worse:
        print("  not optimal:", line)

    # What a proof costs as the instances grow (one solve at a time, wall time).
    print("\n| n | m | seed | plans scored | set choices cut / asked | wall s |")
    print("|---|---|---|---|---|---|")
    sizes = [(4, 2), (3, 3), (5, 2), (4, 3), (6, 2)]
    if os.environ.get("EXACT_CREWS_N5M3"):  # past the default limit: minutes
        sizes.append((5, 3))
    for n, m in sizes:
        for k in (1, 2):
            path = scenario(args.garst, n, m, k, os.path.join(work, f"t-n{n}-m{m}-{k}.json"))
            extra = ["--option", "max_crew_plans=40000000"] if (n, m) == (5, 3) else []
            start = time.monotonic()
            _, _, info = solve(args.garst, path, "exact", True, path + ".out.json", extra)
            wall = time.monotonic() - start
            assert info["proven_optimal"]
            print(f"| {n} | {m} | {k} | {info['plans']} | {info['pruned']} / {info['set_nodes']} | "
                  f"{wall:.1f} |", flush=True)


if __name__ == "__main__":
    main()
