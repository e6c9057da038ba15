#!/usr/bin/python3
"""What priorities buy (docs/solvers.md#priorities-figures): plans made with the fires'
priorities against plans made as if every fire weighed 1, both scored with the priorities, side
by side in one run.

  1. The NorCal day (data/firms/modis_usa_2020-09-30.csv imported as data/firms-norcal-2020-09-30.
     geojson is, with the towns of data/norcal-assets.geojson as assets; 164 fires, 3 bases), as
     a static plan with 3 and 12 UAVs: the priority put out (of the total), the fires near a town
     put out, and all fires put out; memetic with and without priorities, greedy with them, and
     memetic with crews and priorities.
  2. The paper's protocol (`garst generate --spread-rate 0.1`, n = 25, m = 5; tight: most
     instances leave fires unserved), one fire in five given priority 5 (the rest 1), by the
     instance's seed: mean unserved priority and the share of the priority-5 fires put out.

Every solve is `garst solve --seed 1 --threads 1 --evaluation-limit N` (N = 200 000 for memetic
and its crews, a budget that does not depend on the machine); the instances are `garst generate
--seed k`, k = 1..runs.

usage: bench/priorities.py [--garst build/garst] [--runs 100] [--jobs 2] [--work DIR]
"""
import json
import os
import subprocess

import bench_args

SOURCE = bench_args.SOURCE
CSV = os.path.join(SOURCE, "data", "firms", "modis_usa_2020-09-30.csv")
ASSETS = os.path.join(SOURCE, "data", "norcal-assets.geojson")
BASES = ["--uav=-122.435,38.578", "--uav=-122.579,38.579", "--uav=-122.470,38.505"]
EVALUATIONS = "200000"


def run(cmd):
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def solve(garst, scenario, out, solver="memetic", crews=False):
    cmd = [garst, "solve", scenario, "--solver", solver, "--seed", "1", "--threads", "1", "-o",
           out]
    if solver == "memetic":
        cmd += ["--evaluation-limit", EVALUATIONS]
    if crews:
        cmd += ["--option", "crews=true"]
    run(cmd)
    return out


def scored(garst, scenario, solution):
    """The plan's fires put out under `scenario`'s priorities: (served priority, served fires,
    served per fire index)."""
    done = subprocess.run([garst, "evaluate", scenario, solution, "--fires"], check=True,
                          capture_output=True, text=True)
    return [f["served"] for f in json.loads(done.stdout)["fires"]]


def priorities_of(scenario):
    with open(scenario) as f:
        doc = json.load(f)
    if doc.get("type") == "FeatureCollection":
        fires = [x["properties"] for x in doc["features"] if x["properties"].get("role") == "fire"]
    else:
        fires = doc["fires"]
    return [f.get("priority", 1.0) for f in fires]


def without_priorities(scenario, path):
    with open(scenario) as f:
        doc = json.load(f)
    items = ([x["properties"] for x in doc["features"]] if doc.get("type") == "FeatureCollection"
             else doc["fires"])
    for item in items:
        item.pop("priority", None)
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


def norcal(garst, work, uavs_per_base):
    bases = [b for b in BASES for _ in range(uavs_per_base)]
    path = os.path.join(work, f"norcal-{uavs_per_base}.geojson")
    run([garst, "import-firms", CSV, "--bbox=-123,38,-122,39", *bases, "--static", "--assets",
         ASSETS, "-o", path])
    return path


def norcal_row(garst, pool, work, per_base):
    scenario = norcal(garst, work, per_base)
    plain = without_priorities(scenario, scenario + ".plain.geojson")
    weights = priorities_of(scenario)
    plans = {
        "memetic, priorities": pool.submit(solve, garst, scenario, scenario + ".m.json"),
        "memetic, every fire 1": pool.submit(solve, garst, plain, scenario + ".u.json"),
        "greedy, priorities": pool.submit(solve, garst, scenario, scenario + ".g.json", "greedy"),
        "memetic + crews, priorities": pool.submit(solve, garst, scenario, scenario + ".c.json",
                                                   "memetic", True),
    }
    rows = []
    for name, plan in plans.items():
        served = scored(garst, scenario, plan.result())
        priority = sum(w for w, s in zip(weights, served) if s)
        near = sum(1 for w, s in zip(weights, served) if s and w > 1)
        rows.append((name, priority, near, sum(served)))
    return sum(weights), sum(1 for w in weights if w > 1), rows


def paper_instance(garst, work, seed):
    path = os.path.join(work, f"p{seed}.json")
    run([garst, "generate", "--fires", "25", "--uavs", "5", "--spread-rate", "0.1", "--seed",
         str(seed), "-o", path])
    with open(path) as f:
        doc = json.load(f)
    for k, fire in enumerate(doc["fires"]):
        if (k * 7 + seed) % 5 == 0:  # one fire in five, which ones by the seed
            fire["priority"] = 5
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


def paper_run(garst, work, seed):
    scenario = paper_instance(garst, work, seed)
    plain = without_priorities(scenario, scenario + ".plain.json")
    weights = priorities_of(scenario)
    out = {}
    for name, s in (("with", scenario), ("without", plain)):
        served = scored(garst, scenario, solve(garst, s, f"{scenario}.{name}.sol.json"))
        out[name] = (sum(w for w, ok in zip(weights, served) if not ok),
                     sum(1 for w, ok in zip(weights, served) if ok and w > 1),
                     sum(1 for w in weights if w > 1), sum(1 for ok in served if not ok))
    return out


def main():
    args, work, pool = bench_args.side_by_side("garst-priorities-")

    print("NorCal day, static plan, towns of data/norcal-assets.geojson as assets\n")
    print("| UAVs | plan | priority put out | fires near a town put out | fires put out |")
    print("|---|---|---|---|---|")
    for per_base in (1, 4):
        total, near, rows = norcal_row(args.garst, pool, work, per_base)
        for name, priority, near_served, served in rows:
            print(f"| {3 * per_base} | {name} | {priority:g} of {total:g} | {near_served} of "
                  f"{near} | {served} of 164 |", flush=True)

    print(f"\nPaper protocol, n = 25, m = 5, φs = 0.1, one fire in five of priority 5, "
          f"{args.runs} instances\n")
    runs = list(pool.map(lambda k: paper_run(args.garst, work, k), range(1, args.runs + 1)))
    print("| plan | mean unserved priority | priority-5 fires put out | mean fires unserved |")
    print("|---|---|---|---|")
    for name, label in (("with", "memetic, priorities"), ("without", "memetic, every fire 1")):
        unserved = sum(r[name][0] for r in runs) / len(runs)
        high = sum(r[name][1] for r in runs)
        high_total = sum(r[name][2] for r in runs)
        fires = sum(r[name][3] for r in runs) / len(runs)
        print(f"| {label} | {unserved:.2f} | {high} of {high_total} "
              f"({100 * high / high_total:.1f} %) | {fires:.2f} |")


if __name__ == "__main__":
    main()
