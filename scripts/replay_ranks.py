#!/usr/bin/env python3
"""What N processes would give a study, replayed from its per-run times (docs/cluster.md).

Reads a `garst compare --json` file and replays its runs, in run order, the way distribute_runs
hands them out: each run to the first process that is free. Prints, for each N, the makespan and
the speed-up over one process. Communication is not counted (a run's result is a few kB), so this
is an upper bound on the speed-up of N processes that each have a core of their own.

    python3 scripts/replay_ranks.py study.json [--time cpu_s|runtime_s] [--ranks 1,2,4,8,16,32]
"""
import argparse
import heapq
import json


def makespan(times, ranks):
    free = [0.0] * ranks  # when each process is next free
    heapq.heapify(free)
    for t in times:
        heapq.heappush(free, heapq.heappop(free) + t)
    return max(free)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study")
    parser.add_argument("--time", default="cpu_s", choices=["cpu_s", "runtime_s"])
    parser.add_argument("--ranks", default="1,2,4,8,16,32")
    args = parser.parse_args()
    with open(args.study) as f:
        runs = json.load(f)["runs"]
    times = [r.get(args.time, 0.0) for r in runs]  # a refused run takes no time
    one = sum(times)
    print(f"{len(times)} runs, {one:.2f} s in one process; longest run {max(times):.2f} s")
    print(f"{'ranks':>5} {'makespan_s':>11} {'speed-up':>9}")
    for n in (int(x) for x in args.ranks.split(",")):
        span = makespan(times, n)
        print(f"{n:>5} {span:>11.2f} {one / span:>9.2f}")


if __name__ == "__main__":
    main()
