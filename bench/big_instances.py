#!/usr/bin/python3
"""Big instances against best-known solutions (issue 11, item 4).

The set: `garst generate --fires N --uavs N/5 --seed S --width W --height W` with
W = round(1000*sqrt(N/25)) m (the paper's 25 fires per km^2, n/m = 5), stored as
bench/instances/big/bN-sS.json. For each instance:

1. the equal-time study: `garst compare INSTANCE --solvers memetic,cbba,garst,greedy
   --time-limit T --threads 1 --seed 1` with T = N * --budget-per-fire (default N/20 s);
2. memetic on its own stop: `garst solve INSTANCE --solver memetic --seed 2 --threads 1
   --no-time-limit` (n <= --no-limit-upto; it stops after 300 children without a new best;
   cut by SIGINT after --no-limit-cap s, garst then writes its best plan), and one long memetic
   run to the clock: the same with `--time-limit N * --long-per-fire` (default n/5 s) and
   `--option stop_after=1000000000000 --option max_iterations=1000000000000`, so that it
   restarts instead of stopping; its stderr progress lines give the time-to-quality table;
3. the best known plan: the best by the objective (fewer unserved fires, then less total quench)
   of the stored best, the long run and every compare run; the stored bN-sS.best.json and
   best_known.csv are replaced only when a strictly better plan is found. A compare run's routes
   are turned into a solution file (with its `bound` certificate) by
   `garst solve INSTANCE --solver greedy --initial ROUTES`, which keeps the better of the two.

Runs one solver process at a time, under `nice -n 5`, and records each command's user CPU and
wall time (/usr/bin/time) and the load average. Prints the tables in markdown on stdout.

    /usr/bin/python3 bench/big_instances.py --garst /tmp/bigbench/garst --work /tmp/bigbench/work
    /usr/bin/python3 bench/big_instances.py --garst ... --work ... --sizes 100,200,500 --seeds 2
    /usr/bin/python3 bench/big_instances.py --garst ... --work /tmp/bigbench/work-n10 \
        --sizes 100,200,500,1000 --budget-per-fire 0.1 --compare-only

Only the standard library. See docs/big-instances.md for the figures.
"""

import argparse
import csv
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOLVERS = ["memetic", "cbba", "garst", "greedy"]
PROGRESS = re.compile(r"memetic: ([0-9.]+) s, best (\d+) unserved, ([0-9.eE+-]+) s quench")
CSV_FIELDS = ["instance", "n", "m", "best_unserved", "best_quench_s", "found_by",
              "bound_unserved_at_least", "bound_quench_s_at_least", "bound_method",
              "gap_to_bound_pct", "date",
              # the route bound of the best plan under a longer clock, by bench/bound_gaps.py
              # --update-csv (docs/bound.md); emptied here when a better plan replaces the row
              "route_bound_quench_s_at_least", "route_bound_method", "route_gap_to_bound_pct",
              "route_bound_time_limit_s"]


def width(n):
    return round(1000 * math.sqrt(n / 25))


def load():
    with open("/proc/loadavg", encoding="utf-8") as f:
        return " ".join(f.read().split()[:3])


def timed(cmd, stderr_path, cap=0):
    """Runs cmd under nice -n 5 and /usr/bin/time; returns (returncode, user_s, wall_s). With
    cap > 0, SIGINT after cap s of wall time (garst solve then writes its best plan, exit 130)."""
    tfile = stderr_path + ".time"
    full = ["nice", "-n", "5", "/usr/bin/time", "-f", "%U %e", "-o", tfile] + cmd
    print(f"$ {' '.join(cmd)}   [load {load()}]", file=sys.stderr, flush=True)
    with open(stderr_path, "w", encoding="utf-8") as err:
        proc = subprocess.Popen(full, stdout=subprocess.DEVNULL, stderr=err,
                                start_new_session=True)
        try:
            proc.wait(timeout=cap or None)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGINT)
            proc.wait()
        done = proc
    with open(tfile, encoding="utf-8") as f:
        last = f.read().strip().splitlines()[-1].split()
    user, wall = float(last[0]), float(last[1])
    if done.returncode not in (0, 130):
        text = open(stderr_path, encoding="utf-8").read() if stderr_path else ""
        sys.exit(f"failed ({done.returncode}): {' '.join(cmd)}\n{text[-2000:]}")
    return done.returncode, user, wall


def quiet(cmd):
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          check=False)
    if done.returncode != 0:
        sys.exit(f"failed ({done.returncode}): {' '.join(cmd)}\n{done.stderr}")
    return done.stdout


def key(infeasible, quench):
    return (infeasible, quench)


def read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def sol_key(sol):
    return key(sol["metrics"]["infeasible"], sol["metrics"]["total_quench_time_s"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--garst", default="build/garst")
    ap.add_argument("--work", default="/tmp/garst-big")
    ap.add_argument("--set", default=os.path.join(HERE, "instances", "big"),
                    help="folder of the stored instances and best-known files")
    ap.add_argument("--sizes", default="100,200,500,1000,2000")
    ap.add_argument("--seeds", default="1", help="instance seeds, e.g. 1,2")
    ap.add_argument("--budget-per-fire", type=float, default=0.05,
                    help="compare's --time-limit per fire, s (0.05: n/20 s)")
    ap.add_argument("--long-per-fire", type=float, default=0.2,
                    help="the long memetic run's --time-limit per fire, s (n/5 s)")
    ap.add_argument("--no-limit-upto", type=int, default=1000,
                    help="up to this n memetic also runs once with --no-time-limit")
    ap.add_argument("--no-limit-cap", type=float, default=300,
                    help="wall cap of a --no-time-limit run, s: SIGINT, garst writes its best plan")
    ap.add_argument("--no-compare", action="store_true", help="reuse the work folder's compare")
    ap.add_argument("--no-long", action="store_true", help="reuse the work folder's long runs")
    ap.add_argument("--compare-only", action="store_true",
                    help="only the equal-time study (e.g. at another budget, in another --work)")
    ap.add_argument("--checkpoints", default="10,30,60,100,200,300,400")
    args = ap.parse_args()

    os.makedirs(args.work, exist_ok=True)
    os.makedirs(args.set, exist_ok=True)
    sizes = [int(x) for x in args.sizes.split(",")]
    seeds = [int(x) for x in args.seeds.split(",")]
    csv_path = os.path.join(args.set, "best_known.csv")
    best_rows = {}
    if os.path.exists(csv_path):
        with open(csv_path, encoding="utf-8") as f:
            best_rows = {r["instance"]: r for r in csv.DictReader(f)}
    loads = [load()]
    results = {}   # name -> dict
    for n in sizes:
        for s in seeds:
            m = n // 5
            w = width(n)
            name = f"b{n}-s{s}"
            inst = os.path.join(args.set, name + ".json")
            gen = os.path.join(args.work, name + ".generated.json")
            quiet([args.garst, "generate", "--fires", str(n), "--uavs", str(m), "--seed", str(s),
                   "--width", str(w), "--height", str(w), "-o", gen])
            if os.path.exists(inst):
                if open(gen, "rb").read() != open(inst, "rb").read():
                    sys.exit(f"{inst} differs from what `garst generate` writes now")
            else:
                shutil.copyfile(gen, inst)
            res = {"n": n, "m": m, "runs": {}, "long": None}
            results[name] = res
            budget = n * args.budget_per_fire

            # 1. equal-time study
            cj = os.path.join(args.work, f"{name}.compare.json")
            ccsv = os.path.join(args.work, f"{name}.compare.csv")
            folder = os.path.join(args.work, "scenarios-" + name)
            os.makedirs(folder, exist_ok=True)
            shutil.copyfile(inst, os.path.join(folder, name + ".json"))
            if not args.no_compare or not os.path.exists(cj):
                _, user, wall = timed(
                    [args.garst, "compare", "--scenarios", folder, "--solvers", ",".join(SOLVERS),
                     "--time-limit", f"{budget:g}", "--threads", "1", "--seed", "1",
                     "--json", cj, "--csv", ccsv],
                    os.path.join(args.work, f"{name}.compare.log"))
                loads.append(load())
            study = read_json(cj)
            for run in study["runs"]:
                if run.get("ran"):
                    res["runs"][run["solver"]] = run

            # 2. memetic on its own stop (--no-time-limit), and a long run to the clock with
            #    the stall stops lifted (it restarts until --time-limit)
            runs = {}
            long_limit = n * args.long_per_fire
            plan = [("long", ["--time-limit", f"{long_limit:g}", "--option",
                              "stop_after=1000000000000", "--option",
                              "max_iterations=1000000000000"], 0,
                     f"memetic solve --seed 2 --time-limit {long_limit:g} stop_after=1e12")]
            if args.compare_only:
                plan = []
            elif n <= args.no_limit_upto:
                plan.insert(0, ("own", ["--no-time-limit"], args.no_limit_cap,
                                "memetic solve --seed 2 --no-time-limit"))
            for tag, limit, cap, label in plan:
                lj = os.path.join(args.work, f"{name}.{tag}.json")
                llog = os.path.join(args.work, f"{name}.{tag}.log")
                if not args.no_long or not os.path.exists(lj + ".cpu"):
                    rc, user, wall = timed(
                        [args.garst, "solve", inst, "--solver", "memetic", "--seed", "2",
                         "--threads", "1", "-q", "-o", lj] + limit, llog, cap)
                    with open(lj + ".cpu", "w", encoding="utf-8") as f:
                        f.write(f"{user} {wall} {rc}\n")
                    loads.append(load())
                user, wall, rc = open(lj + ".cpu", encoding="utf-8").read().split()
                progress = []
                for line in open(llog, encoding="utf-8"):
                    mm = PROGRESS.search(line)
                    if mm:
                        progress.append((float(mm.group(1)), int(mm.group(2)),
                                         float(mm.group(3))))
                if rc == "130":
                    label += f" (cut by SIGINT at {cap:g} s)"
                runs[tag] = {"sol": read_json(lj), "file": lj, "cpu": float(user),
                             "wall": float(wall), "progress": progress, "budget": label}
            res["long"] = runs

            # 3. best known
            best_file = os.path.join(args.set, name + ".best.json")
            cands = [(sol_key(r["sol"]), r["budget"], r["file"]) for r in runs.values()]
            for solver, run in res["runs"].items():
                k = key(run["metrics"]["infeasible"], run["metrics"]["total_quench_time_s"])
                cands.append((k, f"{solver} compare --seed 1 --time-limit {budget:g}", run))
            cands.sort(key=lambda c: c[0])
            top_key, top_by, top = cands[0]
            old_key = sol_key(read_json(best_file)) if os.path.exists(best_file) else None
            if old_key is None or top_key < old_key:
                if isinstance(top, str):
                    shutil.copyfile(top, best_file)
                else:
                    routes = os.path.join(args.work, f"{name}.routes.json")
                    with open(routes, "w", encoding="utf-8") as f:
                        json.dump({"routes": top["routes"]}, f)
                    quiet([args.garst, "solve", inst, "--solver", "greedy", "--initial", routes,
                           "--threads", "1", "-q", "-o", best_file])
                best = read_json(best_file)
                b = best["bound"]
                q = best["metrics"]["total_quench_time_s"]
                best_rows[name] = {
                    "instance": name, "n": n, "m": m,
                    "best_unserved": best["metrics"]["infeasible"], "best_quench_s": f"{q:.6f}",
                    "found_by": top_by,
                    "bound_unserved_at_least": b["unserved_at_least"],
                    "bound_quench_s_at_least": f"{b['quench_time_s_at_least']:.6f}",
                    "bound_method": b["method"], "gap_to_bound_pct": f"{100 * b['gap']:.3f}",
                    "date": time.strftime("%Y-%m-%d", time.gmtime())}
            res["best"] = read_json(best_file)
            res["budget"] = budget

    rows = sorted(best_rows.values(), key=lambda r: (int(r["n"]), r["instance"]))
    with open(csv_path, "w", encoding="utf-8", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=CSV_FIELDS)
        wr.writeheader()
        for r in rows:
            wr.writerow({k: r.get(k, "") for k in CSV_FIELDS})
    loads.append(load())
    report(results, best_rows, loads, [float(x) for x in args.checkpoints.split(",")])


def gap_text(inf, q, best_inf, best_q):
    if inf != best_inf:
        return f"n/a (+{inf - best_inf} unserved)"
    pct = 100 * (q - best_q) / best_q
    return f"{0.0 if abs(pct) < 0.005 else pct:.2f}"  # progress lines round quench to 0.1 s


def report(results, best_rows, loads, checkpoints):
    print(f"load averages (1, 5, 15 min) sampled before/after the runs: {'; '.join(loads)}\n")
    print("### Best known\n")
    print("| instance | n | m | unserved | total quench s | found by | bound: unserved >= |"
          " bound: quench s >= | gap to bound % |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, res in results.items():
        r = best_rows[name]
        print(f"| {name} | {r['n']} | {r['m']} | {r['best_unserved']} | "
              f"{float(r['best_quench_s']):.1f} | {r['found_by']} | "
              f"{r['bound_unserved_at_least']} | {float(r['bound_quench_s_at_least']):.1f} | "
              f"{r['gap_to_bound_pct']} |")
    print("\n### Equal time, one line per instance (infeasible / total quench s / gap to best "
          "known % / CPU s)\n")
    print("| instance | budget s | " + " | ".join(SOLVERS) + " | memetic ahead of cbba |")
    print("|---|---|" + "---|" * (len(SOLVERS) + 1))
    for name, res in results.items():
        bm = res["best"]["metrics"]
        bi, bq = bm["infeasible"], bm["total_quench_time_s"]
        cells = []
        for solver in SOLVERS:
            run = res["runs"].get(solver)
            if run is None:
                cells.append("not run")
                continue
            inf = run["metrics"]["infeasible"]
            q = run["metrics"]["total_quench_time_s"]
            cells.append(f"{inf} / {q:.0f} / {gap_text(inf, q, bi, bq)} / {run['cpu_s']:.1f}")
        mem, cb = res["runs"].get("memetic"), res["runs"].get("cbba")
        ahead = "?"
        if mem and cb:
            km = key(mem["metrics"]["infeasible"], mem["metrics"]["total_quench_time_s"])
            kc = key(cb["metrics"]["infeasible"], cb["metrics"]["total_quench_time_s"])
            ahead = "yes" if km < kc else ("tie" if km == kc else "NO")
        print(f"| {name} | {res['budget']:g} | " + " | ".join(cells) + f" | {ahead} |")
    print("\n### Equal time, per instance\n")
    for name, res in results.items():
        bm = res["best"]["metrics"]
        bi, bq = bm["infeasible"], bm["total_quench_time_s"]
        print(f"{name} (n = {res['n']}, m = {res['m']}), --time-limit {res['budget']:g} s per "
              f"run; best known {bi} unserved / {bq:.1f} s\n")
        print("| solver | infeasible | total quench s | gap to best known % | CPU s | wall s |")
        print("|---|---|---|---|---|---|")
        for solver in SOLVERS:
            run = res["runs"].get(solver)
            if run is None:
                print(f"| {solver} | not run | | | | |")
                continue
            inf = run["metrics"]["infeasible"]
            q = run["metrics"]["total_quench_time_s"]
            print(f"| {solver} | {inf} | {q:.1f} | {gap_text(inf, q, bi, bq)} | "
                  f"{run['cpu_s']:.1f} | {run['runtime_s']:.1f} |")
        for lg in res["long"].values():
            lm = lg["sol"]["metrics"]
            print(f"| {lg['budget']} | {lm['infeasible']} | "
                  f"{lm['total_quench_time_s']:.1f} | "
                  f"{gap_text(lm['infeasible'], lm['total_quench_time_s'], bi, bq)} | "
                  f"{lg['cpu']:.1f} (command) | {lg['wall']:.1f} (command) |")
        print()
    print("### Time to quality (long memetic run: its last progress line at or before each mark)\n")
    for name, res in results.items():
        if "long" not in res["long"]:
            continue
        prog = res["long"]["long"]["progress"]
        if not prog:
            continue
        bm = res["best"]["metrics"]
        bi, bq = bm["infeasible"], bm["total_quench_time_s"]
        print(f"{name}: best known {bi} unserved / {bq:.1f} s\n")
        print("| elapsed s | unserved | total quench s | above best known % |")
        print("|---|---|---|---|")
        marks = [c for c in checkpoints if c <= prog[-1][0]] + [prog[-1][0]]
        for c in marks:
            at = [p for p in prog if p[0] <= c]
            if not at:
                continue
            e, u, q = at[-1]
            print(f"| {e:.1f} | {u} | {q:.1f} | {gap_text(u, q, bi, bq)} |")
        cb = res["runs"].get("cbba")
        if cb:  # cbba prints rounds only: its final point, from the compare run
            u, q = cb["metrics"]["infeasible"], cb["metrics"]["total_quench_time_s"]
            print(f"| cbba, final ({cb['runtime_s']:.1f} s, stops on its own) | {u} | {q:.1f} | "
                  f"{gap_text(u, q, bi, bq)} |")
        print()


if __name__ == "__main__":
    main()
