#!/usr/bin/python3
"""Memetic against the proved optimum on tight-deadline instances (issue 11, item 1).

Builds a set of generated scenarios with fast-spreading fires (n = 10-18 fires, m = 2-5 UAVs,
spread rate 0.08-0.12 m/s, so deadlines are tight and some fires cannot be served), solves each
with `exact` (the oracle) and with a solver under test (memetic at its defaults unless told
otherwise), and prints how often the solver is right on the first objective (the number of
unserved fires) and exactly optimal (also the total quench time, to 1e-6 relative).

Every instance is fixed by its index: instance i has n, m and the spread rate below and
`garst generate --seed 1000+i`; exact's optima are cached in the work folder, so a second run
with other solver options only runs the solver. Runs one solve at a time (`--threads 1`).

    /usr/bin/python3 bench/tight_deadlines.py --garst build/garst --instances 150 \
        --work /tmp/tight --evaluation-limit 5000
    # the same with another setting, e.g. the paper's spread rate:
    /usr/bin/python3 bench/tight_deadlines.py --garst build/garst --spread 0.07 0.07 ...

See docs/solvers.md ("Tight deadlines") for the figures.
"""

import argparse
import json
import os
import subprocess
import sys
import time


def instance_shape(i, spread_low, spread_high, fires_low, fires_high):
    """n, m and spread rate of instance i: n and m cycle through their ranges, the spread rate
    steps through its range in 5 levels (no RNG: the set is the same on every machine)."""
    fires_span = fires_high - fires_low + 1
    n = fires_low + i % fires_span
    m = 2 + (i // fires_span) % 4
    level = (i * 7) % 5
    rate = spread_low + (spread_high - spread_low) * level / 4
    return n, m, round(rate, 6)


def run(cmd):
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          check=False)
    if done.returncode != 0:
        sys.exit(f"failed ({done.returncode}): {' '.join(cmd)}\n{done.stderr}")


def metrics(path):
    with open(path, encoding="utf-8") as f:
        sol = json.load(f)
    return sol["metrics"]["infeasible"], sol["metrics"]["total_quench_time_s"], sol


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--garst", default="build/garst")
    ap.add_argument("--work", default="/tmp/garst-tight")
    ap.add_argument("--instances", type=int, default=150)
    ap.add_argument("--first", type=int, default=0, help="index of the first instance")
    ap.add_argument("--spread", type=float, nargs=2, default=[0.08, 0.12], metavar=("LO", "HI"))
    ap.add_argument("--fires", type=int, nargs=2, default=[10, 18], metavar=("LO", "HI"))
    ap.add_argument("--solver", default="memetic")
    ap.add_argument("--seed", type=int, default=1, help="solver seed")
    ap.add_argument("--evaluation-limit", type=int, default=0)
    ap.add_argument("--time-limit", type=float, default=0)
    ap.add_argument("--option", action="append", default=[], help="solver option NAME=VALUE")
    ap.add_argument("--tag", default="run", help="name of this run's solution files")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args()

    os.makedirs(args.work, exist_ok=True)
    right = optimal = 0
    misses = []
    solver_s = []
    for i in range(args.first, args.first + args.instances):
        n, m, rate = instance_shape(i, *args.spread, *args.fires)
        stem = os.path.join(args.work, f"i{i}-n{n}-m{m}-r{rate}")
        scenario = stem + ".json"
        if not os.path.exists(scenario):
            run([args.garst, "generate", "--fires", str(n), "--uavs", str(m), "--spread-rate",
                 str(rate), "--seed", str(1000 + i), "-o", scenario])
        opt_file = stem + ".exact.json"
        if not os.path.exists(opt_file):
            run([args.garst, "solve", scenario, "--solver", "exact", "--threads", "1", "-q", "-o",
                 opt_file])
        out = f"{stem}.{args.tag}.json"
        cmd = [args.garst, "solve", scenario, "--solver", args.solver, "--seed", str(args.seed),
               "--threads", "1", "-q", "-o", out]
        if args.evaluation_limit:
            cmd += ["--evaluation-limit", str(args.evaluation_limit)]
        if args.time_limit:
            cmd += ["--time-limit", str(args.time_limit)]
        for opt in args.option:
            cmd += ["--option", opt]
        begin = time.monotonic()
        run(cmd)
        solver_s.append(time.monotonic() - begin)
        opt_inf, opt_q, _ = metrics(opt_file)
        inf, q, sol = metrics(out)
        is_right = inf == opt_inf
        is_optimal = is_right and abs(q - opt_q) <= 1e-6 * max(1.0, opt_q)
        right += is_right
        optimal += is_optimal
        if not is_optimal:
            misses.append((i, n, m, rate, opt_inf, inf, opt_q, q, sol["info"].get("evaluations")))
        if not args.quiet:
            print(f"{i:4d} n={n:2d} m={m} r={rate:.3f} exact {opt_inf} / {opt_q:8.1f}  "
                  f"{args.solver} {inf} / {q:8.1f}{'' if is_optimal else '  MISS'}",
                  file=sys.stderr)
    total = args.instances
    print(f"instances {total}: right on unserved fires {right}/{total} "
          f"({100.0 * right / total:.1f} %), exactly optimal {optimal}/{total} "
          f"({100.0 * optimal / total:.1f} %); median solve wall "
          f"{sorted(solver_s)[len(solver_s) // 2]:.2f} s, max {max(solver_s):.2f} s")
    for i, n, m, rate, opt_inf, inf, opt_q, q, evals in misses:
        kind = "count" if inf != opt_inf else f"quench +{100 * (q - opt_q) / opt_q:.3f} %"
        print(f"  miss i{i} n={n} m={m} r={rate}: exact {opt_inf} unserved / {opt_q:.1f} s, "
              f"{args.solver} {inf} / {q:.1f} s ({kind}; {evals} evaluations)")


if __name__ == "__main__":
    main()
