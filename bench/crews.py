#!/usr/bin/python3
"""What crews buy (docs/memetic.md#crews-figures): memetic with and without crews, side by side
in one run, on the two sets of issue 21.

  1. The NorCal day (data/firms-norcal-2020-09-30.geojson, 164 fires, 3 bases) as a static plan,
     with 1, 2 and 4 UAVs per base (3, 6 and 12 UAVs): fires put out.
  2. The same day as a mission (`garst import-firms` of data/firms/modis_usa_2020-09-30.csv,
     each fire reported at its first detection; `garst simulate --replan reoptimise
     --no-clairvoyant`), with 3, 6 and 12 UAVs: fires put out.
  3. The paper's protocol (`garst generate`, m = 5) at n/m = 6, 8 and 10: success rate (every
     fire put out), mean fires unserved and mean total quench time over the instances.

Every solve is `garst solve --solver memetic --seed 1 --threads 1` with the default budget, with
`--option crews=true` or not; the instances are `garst generate --seed k`, k = 1..runs.

usage: bench/crews.py [--garst build/garst] [--runs 100] [--jobs 2] [--work DIR]
                     [--only static|mission|paper ...]
"""
import json
import os
import statistics
import subprocess

import bench_args

SOURCE = bench_args.SOURCE
NORCAL = os.path.join(SOURCE, "data", "firms-norcal-2020-09-30.geojson")


def solve(garst, scenario, crews, out):
    cmd = [garst, "solve", scenario, "--solver", "memetic", "--seed", "1", "--threads", "1",
           "-o", out]
    if crews:
        cmd += ["--option", "crews=true"]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(out) as f:
        doc = json.load(f)
    crewed = sum(1 for f in doc.get("fires", []) if len(f["crew"]) > 1)
    return doc["metrics"], doc["runtime_s"], crewed


BASES = ["-122.435,38.578", "-122.579,38.579", "-122.470,38.505"]


def norcal_day(garst, uavs_per_base, work):
    """The FIRMS file imported as docs/dynamic.md does, with `uavs_per_base` UAVs at each base."""
    scenario = os.path.join(work, f"norcal-day-{uavs_per_base}.geojson")
    uavs = [f"--uav={b}" for b in BASES for _ in range(uavs_per_base)]
    subprocess.run([garst, "import-firms",
                    os.path.join(SOURCE, "data", "firms", "modis_usa_2020-09-30.csv"),
                    "--bbox=-123,38,-122,39", *uavs, "-o", scenario], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return scenario


def mission(garst, scenario, crews):
    """Fires put out by the day replayed as a mission, and how many a crew put out."""
    out = f"{scenario}.{'on' if crews else 'off'}.mission.json"
    cmd = [garst, "simulate", scenario, "--solver", "memetic", "--seed", "1", "--threads", "1",
           "--replan", "reoptimise", "--no-clairvoyant", "-o", out]
    if crews:
        cmd += ["--option", "crews=true"]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(out) as f:
        doc = json.load(f)
    by_fire = {}
    for t in doc["tasks"]:
        if t["completed"]:
            by_fire.setdefault(t["fire"], set()).add(t["uav"])
    crewed = sum(1 for uavs in by_fire.values() if len(uavs) > 1)
    return len(doc["fire_status"]) - doc["metrics"]["infeasible"], crewed


def norcal_with(uavs_per_base, path):
    with open(NORCAL) as f:
        doc = json.load(f)
    features = []
    for feature in doc["features"]:
        if feature["properties"].get("role") != "uav":
            features.append(feature)
            continue
        for k in range(uavs_per_base):
            copy = json.loads(json.dumps(feature))
            copy["properties"]["id"] = f"{feature['properties']['id']}-{k}"
            features.append(copy)
    doc["features"] = features
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


def main():
    args, work, pool = bench_args.side_by_side("garst-crews-", ("static", "mission", "paper"))
    if "static" in args.only:
        static_norcal(args, work, pool)
    if "mission" in args.only:
        mission_norcal(args, work, pool)
    if "paper" in args.only:
        paper_protocol(args, work, pool)


def static_norcal(args, work, pool):
    print("NorCal day, static plan (164 fires, 3 bases)\n")
    print("| UAVs | fires put out, crews off | crews on | fires with a crew | runtime off / on, s |")
    print("|---|---|---|---|---|")
    for per_base in (1, 2, 4):
        scenario = norcal_with(per_base, os.path.join(work, f"norcal-{per_base}.geojson"))
        off = pool.submit(solve, args.garst, scenario, False, scenario + ".off.json")
        on = pool.submit(solve, args.garst, scenario, True, scenario + ".on.json")
        (m_off, t_off, _), (m_on, t_on, crewed) = off.result(), on.result()
        print(f"| {3 * per_base} | {164 - m_off['infeasible']} | {164 - m_on['infeasible']} | "
              f"{crewed} | {t_off:.1f} / {t_on:.1f} |", flush=True)


def mission_norcal(args, work, pool):
    print("\nNorCal day as a mission (fires reported at their first detection, re-planned at each "
          "overpass)\n")
    print("| UAVs | fires put out, crews off | crews on | fires put out by a crew |")
    print("|---|---|---|---|")
    for per_base in (1, 2, 4):
        scenario = norcal_day(args.garst, per_base, work)
        off = pool.submit(mission, args.garst, scenario, False)
        on = pool.submit(mission, args.garst, scenario, True)
        (out_off, _), (out_on, crewed) = off.result(), on.result()
        print(f"| {3 * per_base} | {out_off} | {out_on} | {crewed} |", flush=True)


def paper_protocol(args, work, pool):
    print(f"\nPaper protocol, m = 5, {args.runs} instances per row (garst generate --seed k)\n")
    print("| n/m | success off | success on | unserved off | unserved on | quench off, min | "
          "quench on, min | fires with a crew |")
    print("|---|---|---|---|---|---|---|---|")
    for ratio in (6, 8, 10):
        n = 5 * ratio
        jobs = []
        for k in range(1, args.runs + 1):
            scenario = os.path.join(work, f"paper-n{n}-{k}.json")
            subprocess.run([args.garst, "generate", "--fires", str(n), "--uavs", "5", "--seed",
                            str(k), "-o", scenario], check=True, stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL)
            jobs.append((pool.submit(solve, args.garst, scenario, False, scenario + ".off.json"),
                         pool.submit(solve, args.garst, scenario, True, scenario + ".on.json")))
        rows = [(off.result(), on.result()) for off, on in jobs]
        success = [sum(r[i][0]["success"] for r in rows) for i in (0, 1)]
        unserved = [statistics.mean(r[i][0]["infeasible"] for r in rows) for i in (0, 1)]
        quench = [statistics.mean(r[i][0]["total_quench_time_s"] for r in rows) / 60 for i in (0, 1)]
        crewed = statistics.mean(r[1][2] for r in rows)
        print(f"| {ratio} | {success[0]}/{args.runs} | {success[1]}/{args.runs} | "
              f"{unserved[0]:.2f} | {unserved[1]:.2f} | {quench[0]:.1f} | {quench[1]:.1f} | "
              f"{crewed:.1f} |", flush=True)


if __name__ == "__main__":
    main()
