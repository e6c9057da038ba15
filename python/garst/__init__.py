"""garst: routes and schedules for firefighting UAVs, from Python.

The compiled library (``_garst``) does the work; this package re-exports it and adds a few
pure-Python helpers: SVG views that show inline in Jupyter, and ``compare`` for solvers written
in Python beside the built-in ones. See docs/python.md.

    import garst
    s = garst.generate(fires=20, uavs=5, seed=3)
    r = garst.solve(s, solver="memetic", seed=1, time_limit=2.0)
    r.metrics.success, r.metrics.total_quench_time_s, r.schedule.to_numpy()
"""

from __future__ import annotations

import time as _time
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Union

from ._garst import (  # noqa: F401  (re-exported)
    Evaluation,
    Fire,
    GenerationRecord,
    InputError,
    Metrics,
    OptionInfo,
    Result,
    Scenario,
    Schedule,
    SolveReport,
    SolverInfo,
    Task,
    Uav,
    __version__,
    evaluate,
    generate,
    load,
    load_routes,
    solve,
    solvers,
)
from . import _garst

__all__ = [
    "Evaluation", "Fire", "GenerationRecord", "InputError", "Metrics", "OptionInfo", "Result",
    "Scenario", "Schedule", "SolveReport", "SolverInfo", "Svg", "Task", "Uav", "Comparison",
    "compare", "evaluate", "generate", "load", "load_routes", "save", "solve", "solvers",
    "route_map", "gantt", "areas", "convergence",
]


def save(scenario: Scenario, path: str) -> None:
    """Write `scenario` as a scenario JSON file (whole or not at all)."""
    scenario.save(path)


class Svg(str):
    """An SVG document (a str) that Jupyter draws inline."""

    def _repr_svg_(self) -> str:
        return str(self)

    def save(self, path: str) -> None:
        with open(path, "w", encoding="utf-8") as out:
            out.write(self)


def _evaluation_of(scenario: Scenario, plan: Union[Result, Evaluation, Sequence[Sequence[int]]],
                   policy: str, kappa: float) -> Evaluation:
    if isinstance(plan, Result):
        return plan.evaluation
    if isinstance(plan, Evaluation):
        return plan
    return evaluate(scenario, plan, policy=policy, kappa=kappa)


def route_map(scenario: Scenario, plan, *, policy: str = "skip", kappa: float = 1e6) -> Svg:
    """The route map of `garst plot` (a Result, an Evaluation or routes)."""
    e = _evaluation_of(scenario, plan, policy, kappa)
    return Svg(_garst._route_map_svg(scenario, e, policy, kappa))


def gantt(scenario: Scenario, plan, *, policy: str = "skip", kappa: float = 1e6) -> Svg:
    """The Gantt chart of `garst plot --view gantt`."""
    e = _evaluation_of(scenario, plan, policy, kappa)
    return Svg(_garst._gantt_svg(scenario, e, policy, kappa))


def areas(scenario: Scenario, plan, *, policy: str = "skip", kappa: float = 1e6) -> Svg:
    """Every fire's area over time under the plan, with A_c."""
    e = _evaluation_of(scenario, plan, policy, kappa)
    return Svg(_garst._areas_svg(scenario, e, policy, kappa))


def convergence(result_or_history, title: str = "") -> Svg:
    """Best and mean J per generation of a population solver's Result (or its history)."""
    history = getattr(result_or_history, "history", result_or_history)
    return Svg(_garst._convergence_svg(list(history), title))


# A solver written in Python: called as f(scenario, seed) and returning routes (one list of fire
# indices per UAV). It is scored by the same evaluator as the built-in ones.
PythonSolver = Callable[[Scenario, int], Sequence[Sequence[int]]]


class Comparison:
    """One run of `compare`: solver name, seed, metrics, runtime and routes."""

    __slots__ = ("solver", "seed", "metrics", "runtime_s", "routes")

    def __init__(self, solver: str, seed: int, metrics: Metrics, runtime_s: float,
                 routes: List[List[int]]):
        self.solver, self.seed, self.metrics = solver, seed, metrics
        self.runtime_s, self.routes = runtime_s, routes

    def __repr__(self) -> str:
        return (f"Comparison(solver={self.solver!r}, seed={self.seed}, "
                f"J={self.metrics.J:.6g}, infeasible={self.metrics.infeasible}, "
                f"runtime_s={self.runtime_s:.3g})")


def compare(scenario: Scenario, solvers: Mapping[str, Union[str, PythonSolver]] | Iterable[str],
            *, seeds: Iterable[int] = (1,), time_limit: Optional[float] = None,
            options: Optional[Mapping[str, Mapping[str, Any]]] = None, policy: str = "skip",
            kappa: float = 1e6) -> List[Comparison]:
    """Run several solvers on one scenario over seeds, every plan scored by the one evaluator.

    `solvers` is a list of registry names, or a dict of label -> registry name or Python
    solver (a callable f(scenario, seed) -> routes). `options` maps a registry name to its
    options. Built in Python on top of solve() and evaluate() (the study code of
    `garst compare` takes no Python solver); a Python solver's routes are checked and scored by
    evaluate(), exactly as `garst evaluate` scores a solution file.
    """
    if not isinstance(solvers, Mapping):
        solvers = {name: name for name in solvers}
    options = dict(options or {})
    out: List[Comparison] = []
    for label, solver in solvers.items():
        for seed in seeds:
            if isinstance(solver, str):
                r = solve(scenario, solver=solver, seed=seed, time_limit=time_limit,
                          options=options.get(solver), policy=policy, kappa=kappa)
                out.append(Comparison(label, seed, r.metrics, r.runtime_s, r.routes))
            else:
                t0 = _time.perf_counter()
                routes = [list(route) for route in solver(scenario, seed)]
                runtime = _time.perf_counter() - t0
                e = evaluate(scenario, routes, policy=policy, kappa=kappa)
                out.append(Comparison(label, seed, e.metrics, runtime, routes))
    return out
