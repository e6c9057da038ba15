#!/usr/bin/python3
"""The two lower bounds of docs/bound.md side by side (issue 23, item 1): today's slot bound and
the route bound (column generation over routes), each as the gap it certifies to one plan.

Sets (each a scenario and the plan certified):
  paper   data/paper-n25.json and `garst generate --fires 25 --uavs 5 --seed S` (S = 1..20 by
          default, the paper's protocol as docs/exact.md measures it), each with exact's proven
          optimum;
  big     bench/instances/big/bN-sS.json with its best known plan bN-sS.best.json
          (docs/big-instances.md), n = 100 .. 2000.

For each it runs `bench_bound SCENARIO PLAN SECONDS` (bench/bench_bound.cpp) and prints one
markdown table row, then the median gap of each group. SECONDS is the route bound's clock:
by default the share of `garst solve`'s default budget it gets (docs/bound.md#budget),
0.1 * max(60, n/20) s.

  /usr/bin/python3 bench/bound_gaps.py --build build --work /tmp/bound-gaps
  /usr/bin/python3 bench/bound_gaps.py --build build --work /tmp/bound-gaps --sets big --sizes 100,200
  /usr/bin/python3 bench/bound_gaps.py --build build --sets big --seconds 120 --update-csv

--update-csv writes the route bound of each big instance's best plan into
bench/instances/big/best_known.csv (columns route_bound_quench_s_at_least, route_bound_method,
route_gap_to_bound_pct, route_bound_time_limit_s; the other columns stay as they are).

Only the standard library.
"""
import argparse
import csv
import json
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
FIELD = re.compile(r"(\w+)=(\S+)")


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit("%s exited %d: %s" % (" ".join(cmd), r.returncode, r.stderr.strip()))
    return r.stdout


def bound_line(bench, scenario, plan, seconds, ng):
    cmd = [bench, scenario, plan, str(seconds)] + ([str(ng)] if ng else [])
    return dict(FIELD.findall(run(cmd)))


def paper_cases(garst, work, seeds):
    os.makedirs(work, exist_ok=True)
    cases = [("paper-n25", os.path.join(ROOT, "data", "paper-n25.json"))]
    for seed in range(1, seeds + 1):
        path = os.path.join(work, "p25-s%d.json" % seed)
        if not os.path.exists(path):
            run([garst, "generate", "--fires", "25", "--uavs", "5", "--seed", str(seed), "-o", path])
        cases.append(("n25-s%d" % seed, path))
    out = []
    for name, scenario in cases:
        plan = os.path.join(work, name + ".exact.json")
        if not os.path.exists(plan):
            run([garst, "solve", scenario, "--solver", "exact", "-q", "-o", plan])
        out.append(("paper n=25", name, scenario, plan))
    return out


def big_cases(sizes):
    big = os.path.join(HERE, "instances", "big")
    out = []
    for n in sizes:
        for seed in (1, 2):
            name = "b%d-s%d" % (n, seed)
            out.append(("big n=%d" % n, name, os.path.join(big, name + ".json"),
                        os.path.join(big, name + ".best.json")))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default="build", help="build folder (garst, bench/bench_bound)")
    parser.add_argument("--work", default="/tmp/bound-gaps")
    parser.add_argument("--sets", default="paper,big")
    parser.add_argument("--sizes", default="100,200,500,1000,2000")
    parser.add_argument("--paper-seeds", type=int, default=20, help="n = 25 seeds 1..S")
    parser.add_argument("--seconds", type=float, default=None,
                        help="the route bound's clock (default: its share of the default budget)")
    parser.add_argument("--ng", type=int, default=0, help="ng-neighbourhood size (0: default)")
    parser.add_argument("--update-csv", action="store_true",
                        help="write the big instances' route bounds into best_known.csv")
    args = parser.parse_args()
    garst = os.path.abspath(os.path.join(args.build, "garst"))
    bench = os.path.abspath(os.path.join(args.build, "bench", "bench_bound"))
    cases = []
    if "paper" in args.sets.split(","):
        cases += paper_cases(garst, os.path.join(args.work, "paper"), args.paper_seeds)
    if "big" in args.sets.split(","):
        cases += big_cases([int(n) for n in args.sizes.split(",")])
    print("| set | instance | n | m | unserved | plan quench (s) | slot bound (s) | slot gap | "
          "route bound (s) | route gap | route bound: converged / rounds / labels | "
          "route bound time (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    gaps, found = {}, {}
    for group, name, scenario, plan in cases:
        with open(scenario, encoding="utf-8") as f:
            n = len(json.load(f)["fires"])
        seconds = args.seconds if args.seconds is not None else 0.1 * max(60.0, n / 20.0)
        line = bound_line(bench, scenario, plan, seconds, args.ng)
        sg, rg = float(line["slots_gap"]), float(line["routes_gap"])
        gaps.setdefault(group, []).append((sg, rg))
        if group.startswith("big"):
            method = "routes" if line["converged"] == "1" else (
                "routes (stopped by its %s limit)" % line["stopped_by"]
                if line["available"] == "1" else "none (no exact round in time)")
            found[name] = {"route_bound_quench_s_at_least": "%.6f" % float(line["routes"]),
                           "route_bound_method": method,
                           "route_gap_to_bound_pct": "%.3f" % (100 * rg),
                           "route_bound_time_limit_s": "%g" % seconds}
        print("| %s | %s | %s | %s | %s | %.1f | %.1f | %.2f %% | %.1f | %.2f %% | %s / %s / %s | %s |"
              % (group, name, line["n"], line["m"], line["unserved"], float(line["quench"]),
                 float(line["slots"]), 100 * sg, float(line["routes"]), 100 * rg,
                 "yes" if line["converged"] == "1" else "no (" + line["stopped_by"] + ")",
                 line["rounds"], line["labels"], line["routes_s"]))
        sys.stdout.flush()
    print()
    print("| set | instances | median slot gap | median route gap |")
    print("|---|---|---|---|")
    for group, g in gaps.items():
        print("| %s | %d | %.2f %% | %.2f %% |" % (group, len(g), 100 * statistics.median(x for x, _ in g),
                                                 100 * statistics.median(y for _, y in g)))
    if args.update_csv:
        update_csv(found)


def update_csv(found):
    path = os.path.join(HERE, "instances", "big", "best_known.csv")
    with open(path, encoding="utf-8") as f:
        reader = csv.DictReader(f)
        fields = list(reader.fieldnames)
        rows = list(reader)
    for extra in ("route_bound_quench_s_at_least", "route_bound_method", "route_gap_to_bound_pct",
                  "route_bound_time_limit_s"):
        if extra not in fields:
            fields.append(extra)
    for r in rows:
        r.update(found.get(r["instance"], {}))
    with open(path, "w", encoding="utf-8", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=fields)
        wr.writeheader()
        for r in rows:
            wr.writerow({k: r.get(k, "") for k in fields})


if __name__ == "__main__":
    main()
