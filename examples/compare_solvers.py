#!/usr/bin/env python3
"""Compares garst's solvers, and one written in Python, on generated scenarios; draws the
figure to compare_solvers.png (matplotlib, Agg backend: no display needed).

    PYTHONPATH=build/python /usr/bin/python3 examples/compare_solvers.py [--instances 5] [-o FILE]

Every plan is scored by the one evaluator (garst.evaluate), the Python solver's too.
"""

import argparse
import statistics

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the backend)

import garst  # noqa: E402


def nearest_start(scenario, seed):
    """A Python solver: each fire to the UAV that reaches it first from its start."""
    routes = [[] for _ in range(scenario.num_uavs)]
    for f in range(scenario.num_fires):
        times = [scenario.flight_time_from_start(u, f) for u in range(scenario.num_uavs)]
        routes[times.index(min(times))].append(f)
    # Within a route, the fire with the earliest deadline first.
    for u, route in enumerate(routes):
        route.sort(key=lambda f: scenario.deadline(u, f))
    return routes


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", type=int, default=5)
    parser.add_argument("--fires", type=int, default=20)
    parser.add_argument("--uavs", type=int, default=5)
    parser.add_argument("--evaluation-limit", type=int, default=20000,
                        help="budget of the searching solvers, in plans scored")
    parser.add_argument("-o", "--output", default="compare_solvers.png")
    args = parser.parse_args()

    solvers = {"memetic": "memetic", "garst": "garst", "cbba": "cbba", "greedy": "greedy",
               "random": "random", "nearest (Python)": nearest_start}
    quench = {name: [] for name in solvers}
    infeasible = {name: [] for name in solvers}
    for instance in range(1, args.instances + 1):
        s = garst.generate(fires=args.fires, uavs=args.uavs, seed=instance)
        for label, solver in solvers.items():
            if isinstance(solver, str):
                r = garst.solve(s, solver=solver, seed=1, evaluation_limit=args.evaluation_limit)
                m = r.metrics
            else:
                m = garst.evaluate(s, solver(s, 1)).metrics
            quench[label].append(m.total_quench_time_s)
            infeasible[label].append(m.infeasible)

    print(f"{'solver':18} {'mean quench s':>14} {'mean infeasible':>16}")
    for label in solvers:
        print(f"{label:18} {statistics.mean(quench[label]):14.1f} "
              f"{statistics.mean(infeasible[label]):16.2f}")

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    labels = list(solvers)
    left.boxplot([quench[k] for k in labels], labels=labels)
    left.set_ylabel("total quench time, s (feasible tasks)")
    right.bar(labels, [statistics.mean(infeasible[k]) for k in labels])
    right.set_ylabel("mean infeasible fires")
    for ax in (left, right):
        ax.tick_params(axis="x", rotation=30)
    fig.suptitle(f"{args.instances} scenarios, n={args.fires}, m={args.uavs}, "
                 f"budget {args.evaluation_limit} plans")
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"figure written to {args.output}")


if __name__ == "__main__":
    main()
