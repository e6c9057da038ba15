#!/usr/bin/python3
"""Are the plans and files of two garst binaries the same? The check every refactor that must
not change plans runs (docs/solvers.md, "plans unchanged"): both binaries run the docs sets and
write the pictures, and the outputs are compared.

  - compare --json at n = 15 with all six solvers, n = 25 (memetic, garst) and a tight n = 20
    set where fires stay unserved (so the penalties, chains and route groups run);
  - solve + map, gantt, areas and html on paper-n15 and paper-n25; the NorCal GeoJSON plan;
  - a simulated dynamic mission with its map, areas and html.

JSON is compared without its time fields (cpu_s, runtime_s, ...), SVG and GeoJSON text byte for
byte (GeoJSON as JSON without time fields), HTML by the data it embeds (the page's script may
change). Exit 0 when everything is the same.

usage: bench/plans_unchanged.py BEFORE_GARST AFTER_GARST [--work DIR] [--quick] [--ignore KEY]
       [--no-run]

--ignore KEY leaves out the JSON objects' fields named KEY (e.g. `bound`, the certificate, which
the route bound of docs/bound.md changed and nothing else); --no-run compares the outputs already
in DIR.
"""
import argparse
import json
import os
import re
import subprocess
import sys

SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
TIME_FIELDS = {"cpu_s", "median_cpu_s", "runtime_s", "median_runtime_s", "setup_s", "solve_s",
               "wall_s", "elapsed_s"}


def commands(quick):
    data = os.path.join(SOURCE, "data")
    n15 = "5" if quick else "30"
    cmds = [
        ["compare", "--fires", "15", "--uavs", "5", "--instances", n15, "--seed", "1", "--solvers",
         "exact,memetic,garst,cbba,greedy,random", "--threads", "1", "--json", "c15.json"],
        ["compare", "--fires", "25", "--uavs", "5", "--instances", "3" if quick else "10", "--seed",
         "1", "--solvers", "memetic,garst", "--threads", "1", "--json", "c25.json"],
        ["compare", "--fires", "20", "--uavs", "5", "--instances", "5" if quick else "20", "--seed",
         "7", "--spread-rate", "0.11", "--solvers", "exact,memetic,greedy", "--threads", "1",
         "--json", "tight.json"],
    ]
    for s in ("paper-n15", "paper-n25"):
        scenario = os.path.join(data, s + ".json")
        cmds.append(["solve", scenario, "--solver", "memetic", "--seed", "3", "-q", "-o",
                     s + ".sol.json", "--svg", s + ".map.svg"])
        for view in ("gantt", "areas", "html"):
            cmds.append(["plot", scenario, s + ".sol.json", "--view", view, "-o",
                         s + "." + view + (".html" if view == "html" else ".svg")])
    cmds.append(["solve", os.path.join(data, "firms-norcal-2020-09-30.geojson"), "--solver",
                 "greedy", "-q", "-o", "norcal.sol.json", "--geojson", "norcal.plan.geojson",
                 "--svg", "norcal.map.svg"])
    cmds.append(["generate", "--dynamic", "--fires", "15", "--uavs", "5", "--uav-losses", "1",
                 "--seed", "4", "-o", "d.json"])
    cmds.append(["simulate", "d.json", "-o", "mission.json"])
    for view, ext in (("map", "svg"), ("areas", "svg"), ("html", "html")):
        cmds.append(["plot", "d.json", "mission.json", "--view", view, "-o", "mission." + ext
                     if view == "html" else "mission." + view + ".svg"])
    return cmds


def run_all(garst, work, quick):
    os.makedirs(work, exist_ok=True)
    for cmd in commands(quick):
        result = subprocess.run([garst] + cmd, cwd=work, capture_output=True, text=True)
        if result.returncode != 0:
            sys.exit("%s %s exited %d: %s" % (garst, " ".join(cmd), result.returncode,
                                              result.stderr.strip()))


IGNORED = set()


def without_time(value):
    if isinstance(value, dict):
        return {k: without_time(v) for k, v in value.items()
                if k not in TIME_FIELDS and k not in IGNORED}
    if isinstance(value, list):
        return [without_time(v) for v in value]
    return value


def embedded_data(page):
    m = re.search(r'<script type="application/json" id="garst-data">(.*?)</script>', page, re.S)
    return json.loads(m.group(1)) if m else page


def same(name, a, b):
    if name.endswith((".json", ".geojson")):
        return without_time(json.loads(a)) == without_time(json.loads(b))
    if name.endswith(".html"):
        return embedded_data(a) == embedded_data(b)
    return a == b


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--work", default="/tmp/garst-plans-unchanged")
    parser.add_argument("--quick", action="store_true", help="fewer instances (a smoke test)")
    parser.add_argument("--ignore", action="append", default=[],
                        help="leave out JSON fields with this name (repeatable)")
    parser.add_argument("--no-run", action="store_true", help="compare the outputs in --work")
    args = parser.parse_args()
    IGNORED.update(args.ignore)
    dirs = [os.path.join(args.work, "before"), os.path.join(args.work, "after")]
    if not args.no_run:
        for garst, work in zip((args.before, args.after), dirs):
            run_all(os.path.abspath(garst), work, args.quick)
    differ = 0
    for name in sorted(os.listdir(dirs[0])):
        a = open(os.path.join(dirs[0], name), encoding="utf-8").read()
        b = open(os.path.join(dirs[1], name), encoding="utf-8").read()
        ok = same(name, a, b)
        differ += not ok
        print(("same    " if ok else "DIFFERS ") + name)
    print("plans and files identical" if differ == 0 else "%d files differ" % differ)
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
