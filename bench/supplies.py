#!/usr/bin/python3
"""What planning the stops buys (docs/memetic.md#refill-stops-figures): three plans of the same
scenario with tanks and batteries, side by side in one run.

  - memetic: `garst solve --solver memetic` (the fires, then the refill rule and stop moves);
  - greedy's rule: `garst solve --solver greedy` (greedy's fires, then the refill rule);
  - cut: memetic's plan of the scenario without tanks, batteries or refill points, evaluated
    with them (`garst evaluate`): what a plan made without limits is worth once they apply.

Two sets of issue 22:

  1. The NorCal day (`garst import-firms` of data/firms/modis_usa_2020-09-30.csv, 164 fires, each
     reported at its first detection, planned statically) at the 3 bases with 1, 2 and 4 UAVs
     each, tank 120 s, endurance 40 min, refill 5 min: fires put out, and the battery excess
     (s flown past the endurance; a plan with any cannot be flown).
  2. The paper's protocol (`garst generate --fires 25 --uavs 5 --seed k`, k = 1..runs) with one
     base at the centre of the area (refill 60 s, a 60-minute battery) and tanks sized to 1, 2
     and 3 average fires (the mean quench time of memetic's plan without limits): success (every
     fire put out and the plan flyable), the mean number of fires unserved, and the mean total
     quench time of the successes.

  3. The NorCal day as a mission (`garst simulate`: each fire reported at its first detection, a
     re-plan at each overpass and each time a UAV that a re-plan saw spraying runs dry), with the
     limits of set 1, then with a 600 s tank and a 2-hour battery: fires put out by the memetic
     mission, the greedy mission (greedy's rule at every re-plan), and the cut mission: the
     routes the memetic mission without limits flew (its fires, in order), evaluated with the
     limits.

Every solve is `--seed 1 --threads 1` with the default budget.

usage: bench/supplies.py [--garst build/garst] [--runs 100] [--jobs 2] [--work DIR]
                        [--only norcal|paper|mission ...]
"""
import json
import os
import statistics
import subprocess

import bench_args

SOURCE = bench_args.SOURCE
BASES = ["-122.435,38.578", "-122.579,38.579", "-122.470,38.505"]


def run(cmd):
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def solve(garst, scenario, solver, out):
    run([garst, "solve", scenario, "--solver", solver, "--seed", "1", "--threads", "1", "-q",
         "-o", out])
    with open(out) as f:
        return json.load(f)


def cut(garst, scenario, plain_solution):
    """The plan made without limits, evaluated with them."""
    out = subprocess.run([garst, "evaluate", scenario, plain_solution, "--fires"], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def served(doc):
    return sum(1 for f in doc["fires"] if f["served"])


def norcal(garst, per_base, work, supplies, tank_s=120, endurance_s=2400):
    path = os.path.join(
        work, f"norcal-{per_base}{f'-limits-{tank_s}' if supplies else ''}.geojson")
    cmd = [garst, "import-firms", os.path.join(SOURCE, "data", "firms", "modis_usa_2020-09-30.csv"),
           "--bbox=-123,38,-122,39", *[f"--uav={b}" for b in BASES for _ in range(per_base)],
           "-o", path]
    if supplies:
        cmd += [*[f"--base={b}" for b in BASES], "--tank-s", str(tank_s), "--endurance-s",
                str(endurance_s), "--refill-s", "300"]
    run(cmd)
    return path


def three_plans(garst, limited, plain, pool):
    """memetic, greedy's rule and the cut plan of `limited` (`plain`: it without supplies)."""
    memetic = pool.submit(solve, garst, limited, "memetic", limited + ".memetic.json")
    greedy = pool.submit(solve, garst, limited, "greedy", limited + ".greedy.json")
    free = pool.submit(solve, garst, plain, "memetic", plain + ".free.json")
    free.result()
    return memetic.result(), greedy.result(), cut(garst, limited, plain + ".free.json")


def norcal_sizes(args, work, title, columns, tank_s=120, endurance_s=2400):
    """Prints the table's head; yields (UAVs per base, the NorCal day with the limits, without)
    for 1, 2 and 4 UAVs at each base."""
    print(f"{title}, 164 fires at 3 bases: tank {tank_s} s, endurance {endurance_s // 60} min, "
          "refill 5 min\n")
    print("| UAVs | memetic | greedy's rule | cut | without limits | " + " | ".join(columns) + " |")
    print("|---" * (5 + len(columns)) + "|")
    for per_base in (1, 2, 4):
        yield (per_base, norcal(args.garst, per_base, work, True, tank_s, endurance_s),
               norcal(args.garst, per_base, work, False))


def norcal_section(args, work, pool):
    for per_base, limited, plain in norcal_sizes(
            args, work, "NorCal day",
            ["battery excess, s: memetic / rule / cut", "stops: memetic / rule"]):
        m, g, c = three_plans(args.garst, limited, plain, pool)
        with open(plain + ".free.json") as f:
            free = json.load(f)
        free_served = len(free["schedule"]) - sum(1 for t in free["schedule"] if not t["feasible"])
        stops = [sum(1 for s in d["stops"] if not s.get("home")) for d in (m, g)]
        excess = [d["metrics"]["battery_excess_s"] for d in (m, g, c)]
        print(f"| {3 * per_base} | {served(m)} | {served(g)} | {served(c)} | {free_served} | "
              f"{excess[0]:.0f} / {excess[1]:.0f} / {excess[2]:.0f} | {stops[0]} / {stops[1]} |",
              flush=True)


def with_supplies(scenario, out, tank_s):
    with open(scenario) as f:
        doc = json.load(f)
    doc["bases"] = [{"id": "centre", "x": 500, "y": 500, "refill_s": 60}]
    for u in doc["uavs"]:
        u["tank_s"] = tank_s
        u["endurance_s"] = 3600
    with open(out, "w") as f:
        json.dump(doc, f)
    return out


def paper_section(args, work, pool):
    print(f"\nPaper protocol, n = 25, m = 5, {args.runs} instances per row; one base at the "
          "centre (refill 60 s, 60-minute battery)\n")
    print("| tank | success: memetic / rule / cut | mean unserved: memetic / rule / cut | "
          "mean quench of the successes, min: memetic / rule / cut |")
    print("|---|---|---|---|")
    plains = []
    for k in range(1, args.runs + 1):
        plain = os.path.join(work, f"paper-{k}.json")
        run([args.garst, "generate", "--fires", "25", "--uavs", "5", "--seed", str(k), "-o",
             plain])
        plains.append((plain, pool.submit(solve, args.garst, plain, "memetic",
                                          plain + ".free.json")))
    average = {}
    for plain, job in plains:
        doc = job.result()
        quenches = [t["quench_s"] for t in doc["schedule"] if t["feasible"]]
        average[plain] = statistics.mean(quenches) if quenches else 60.0
    for fires_per_tank in (1, 2, 3):
        jobs = []
        for plain, _ in plains:
            limited = with_supplies(plain, f"{plain}.tank{fires_per_tank}.json",
                                    fires_per_tank * average[plain])
            jobs.append((pool.submit(solve, args.garst, limited, "memetic",
                                     limited + ".memetic.json"),
                         pool.submit(solve, args.garst, limited, "greedy",
                                     limited + ".greedy.json"),
                         pool.submit(cut, args.garst, limited, plain + ".free.json")))
        rows = [tuple(j.result() for j in row) for row in jobs]
        ok = [[r[i] for r in rows if r[i]["metrics"]["success"]] for i in range(3)]
        quench = [statistics.mean(d["metrics"]["total_quench_time_s"] for d in o) / 60 if o
                  else float("nan") for o in ok]
        unserved = [statistics.mean(r[i]["metrics"]["infeasible"] for r in rows) for i in range(3)]
        print(f"| {fires_per_tank} average fire{'s' if fires_per_tank > 1 else ''} | "
              f"{len(ok[0])} / {len(ok[1])} / {len(ok[2])} of {args.runs} | "
              f"{unserved[0]:.2f} / {unserved[1]:.2f} / {unserved[2]:.2f} | "
              f"{quench[0]:.1f} / {quench[1]:.1f} / {quench[2]:.1f} |", flush=True)


def simulate(garst, scenario, solver, out):
    run([garst, "simulate", scenario, "--solver", solver, "--seed", "1", "--threads", "1",
         "--no-clairvoyant", "-q", "-o", out])
    with open(out) as f:
        return json.load(f)


def put_out(mission):
    return sum(1 for s in mission["fire_status"] if s == "out")


def mission_cut(garst, limited, free_mission, out):
    """The fires the mission without limits put out, in its order, flown with the limits."""
    with open(out, "w") as f:
        json.dump({"routes": free_mission["routes"]}, f)
    return cut(garst, limited, out)


def mission_section(args, work, pool):
    # The limits, then a tank five times as large and a 2-hour battery: fires reached
    # minutes after their report need more than 120 s of water.
    for tank_s, endurance_s in ((120, 2400), (600, 7200)):
        print()
        mission_table(args, work, pool, tank_s, endurance_s)


def mission_table(args, work, pool, tank_s, endurance_s):
    for per_base, limited, plain in norcal_sizes(
            args, work, "NorCal day as a mission",
            ["stops: memetic / rule", "re-plans: memetic (of which a UAV ran dry)"], tank_s,
            endurance_s):
        jobs = [pool.submit(simulate, args.garst, path, solver, f"{path}.{solver}.mission.json")
                for path, solver in ((limited, "memetic"), (limited, "greedy"), (plain, "memetic"))]
        m, g, free = (j.result() for j in jobs)
        c = mission_cut(args.garst, limited, free, plain + ".free.routes.json")
        stops = [sum(1 for s in d["stops"] if not s.get("home")) for d in (m, g)]
        dry = sum(1 for r in m["replans"] if "runs dry" in r["trigger"])
        print(f"| {3 * per_base} | {put_out(m)} | {put_out(g)} | {served(c)} | {put_out(free)} | "
              f"{stops[0]} / {stops[1]} | {len(m['replans'])} ({dry}) |", flush=True)


def main():
    args, work, pool = bench_args.side_by_side("garst-supplies-", ("norcal", "paper", "mission"))
    if "norcal" in args.only:
        norcal_section(args, work, pool)
    if "paper" in args.only:
        paper_section(args, work, pool)
    if "mission" in args.only:
        mission_section(args, work, pool)


if __name__ == "__main__":
    main()
