"""garst: routes and schedules for firefighting UAVs, from Python.

The compiled library (``_garst``) does the work; this package re-exports it and adds a few
pure-Python helpers: SVG views that show inline in Jupyter, and ``compare``, a quick loop over
solvers (built-in or written in Python) on one scenario. The studies of the command line
(``montecarlo``, ``compare_study``, ``calibrate``) are its C++ study code. See docs/python.md.

    import garst
    s = garst.generate(fires=20, uavs=5, seed=3)
    r = garst.solve(s, solver="memetic", seed=1, time_limit=2.0)
    r.metrics.success, r.metrics.total_quench_time_s, r.schedule.to_numpy()
"""

from __future__ import annotations

import datetime as _datetime
import os as _os
import time as _time
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Union

try:  # the compiled module needs numpy at import; say so rather than "initialization failed"
    import numpy as _numpy  # noqa: F401
except ImportError as _missing:
    raise ImportError(
        "garst needs numpy: on Debian `apt-get install python3-numpy`, and in a venv make it "
        "with --system-site-packages to use that one (docs/python.md#install), or "
        "`pip install numpy`") from _missing

from . import _garst


def _one_line_type_error(message: str) -> Optional[str]:
    """pybind11's answer to arguments of the wrong type lists every signature on many lines; the
    same on one line, as garst's other errors are (docs/python.md#errors). None for any other
    TypeError."""
    lines = message.splitlines()
    if not lines or not lines[0].endswith(("(): incompatible function arguments. The following "
                                           "argument types are supported:",
                                           "(): incompatible constructor arguments. The following "
                                           "argument types are supported:")):
        return None
    name = lines[0].split("(")[0]
    signatures = [line.split(". ", 1)[1].rsplit(" -> ", 1)[0] for line in lines[1:]
                  if line.startswith("    ") and ". (" in line]
    invoked = next((line[len("Invoked with: "):] for line in lines
                    if line.startswith("Invoked with: ")), "?")
    kind = "constructor" if "constructor arguments" in lines[0] else "function"
    return (f"{name}(): incompatible {kind} arguments: invoked with {invoked}; it takes "
            + " or ".join(f"{name}{signature}" for signature in signatures))


def _with_one_line_type_errors(function):
    import functools

    @functools.wraps(function)
    def call(*args, **kwargs):
        try:
            return function(*args, **kwargs)
        except TypeError as error:
            line = _one_line_type_error(str(error))
            if line is None:
                raise
            raise TypeError(line) from None

    return call


# Every function of the compiled module, before the names below are bound to them, and every
# method of its classes (Scenario.deadline("a", 0) too).
for _name in dir(_garst):
    _member = getattr(_garst, _name)
    if type(_member).__name__ == "builtin_function_or_method":
        setattr(_garst, _name, _with_one_line_type_errors(_member))
    elif isinstance(_member, type):
        for _method_name, _method in list(vars(_member).items()):
            if type(_method).__name__ == "instancemethod" and (
                    not _method_name.startswith("__") or _method_name == "__init__"):
                setattr(_member, _method_name, _with_one_line_type_errors(_method))

from ._garst import (  # noqa: F401,E402  (re-exported)
    Calibration,
    CalibrationPoint,
    ClairvoyantRow,
    CompareClairvoyantRow,
    CompareRow,
    CompareRun,
    CompareStudy,
    Evaluation,
    ExecutedTask,
    Fire,
    FireOutcome,
    Flight,
    GenerationRecord,
    InputError,
    Leg,
    Metrics,
    Mission,
    MissionState,
    MonteCarlo,
    MonteCarloRow,
    MonteCarloRun,
    OptionInfo,
    Plan,
    PlanCertificate,
    RefusedError,
    ReplanRecord,
    Result,
    Scenario,
    Schedule,
    SolveReport,
    SolverInfo,
    TableOneRow,
    Task,
    Uav,
    __version__,
    evaluate,
    generate,
    load,
    load_routes,
    replan,
    simulate,
    solve,
    solvers,
)
from . import _garst

__all__ = [
    "Calibration", "CalibrationPoint", "ClairvoyantRow", "CompareClairvoyantRow", "CompareRow",
    "CompareRun", "CompareStudy", "calibrate", "compare_study", "Evaluation", "ExecutedTask", "Fire", "FireOutcome", "Flight", "GenerationRecord",
    "InputError", "Leg", "Metrics", "Mission", "MissionState", "MonteCarlo", "MonteCarloRow",
    "MonteCarloRun", "OptionInfo", "Plan", "PlanCertificate", "RefusedError", "ReplanRecord", "Result", "Scenario", "Schedule",
    "SolveReport", "SolverInfo", "Svg", "TableOneRow", "Task", "Uav", "Comparison", "compare",
    "evaluate", "generate", "import_firms", "load", "load_routes", "montecarlo", "replan",
    "save", "simulate", "solve", "solvers", "route_map", "gantt", "areas", "convergence",
]


def _schedule_to_dataframe(schedule: Schedule):
    """The schedule as a pandas DataFrame, one row per task (the columns of to_numpy())."""
    try:
        import pandas
    except ImportError as missing:
        raise ImportError("Schedule.to_dataframe needs pandas: on Debian `apt-get install "
                          "python3-pandas`, or `pip install pandas`") from missing
    return pandas.DataFrame(schedule.to_numpy())


Schedule.to_dataframe = _schedule_to_dataframe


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
    options. Built in Python on top of solve() and evaluate(): a Python solver's routes are
    checked and scored by evaluate(), exactly as `garst evaluate` scores a solution file. For
    the study of `garst compare` (generated instances, gaps to the best known, its CSV and
    JSON), see compare_study().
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


def _numbers_text(value) -> str:
    """A sequence of numbers as the command line's comma-separated text; a str as given."""
    if isinstance(value, str):
        return value
    return ",".join(repr(float(v)) for v in value)


def _time_text(value) -> Optional[str]:
    """A datetime (naive = UTC) as YYYY-MM-DDThh:mm; a str as given; None as None."""
    if value is None or isinstance(value, str):
        return value
    if isinstance(value, _datetime.datetime):
        if value.tzinfo is not None:
            value = value.astimezone(_datetime.timezone.utc)
        return value.strftime("%Y-%m-%dT%H:%M")
    if isinstance(value, _datetime.date):
        return value.strftime("%Y-%m-%d")
    raise TypeError("a time must be a str YYYY-MM-DD[Thh:mm], a datetime or a date")


def import_firms(path, *, uavs, bbox=None, since=None, radius_from: Union[str, float] = "frp",
                 cluster_distance: float = 0.0, static: bool = False, t0=None,
                 wind_speed: Optional[float] = None, wind_from: Optional[float] = None,
                 assets: Optional[str] = None, output: Optional[str] = None) -> Scenario:
    """NASA FIRMS active-fire detections (CSV, MODIS or VIIRS) as a scenario, as
    `garst import-firms` makes it (docs/geo.md), with the same options:

    uavs: UAV bases, (lon, lat) pairs or "LON,LAT" texts (--uav, at least one);
    bbox: (W, S, E, N) or "W,S,E,N" (--bbox); since, t0: "YYYY-MM-DD[Thh:mm]" UTC, or a
    datetime (naive = UTC) or date (--since, --t0); radius_from: "frp", "fixed:R", or a number
    R for fixed:R (--radius-from); cluster_distance: m (--cluster-distance); static: every fire
    at t = 0 (--static); wind_speed: the day's mid-flame wind in m/s, given to every fire, and
    wind_from: the bearing it blows from, degrees clockwise from north (--wind-speed,
    --wind-from; docs/model.md#wind-driven-fires); assets: a GeoJSON file of points with a
    weight and a radius, raising the priority of the fires near them (--assets;
    docs/geo.md#assets). output: also write the .geojson file `import-firms -o` writes.
    """
    if not isinstance(radius_from, str):
        radius_from = f"fixed:{float(radius_from)!r}"
    return _garst._import_firms(
        _os.fspath(path), bbox=None if bbox is None else _numbers_text(bbox),
        since=_time_text(since), uavs=[_numbers_text(u) for u in uavs], radius_from=radius_from,
        cluster_distance=cluster_distance, static=static, t0=_time_text(t0),
        wind_speed=wind_speed, wind_from=wind_from,
        assets=None if assets is None else _os.fspath(assets),
        output=None if output is None else _os.fspath(output))


def montecarlo(*, fires: Sequence[int] = (15, 20, 25), uavs: int = 5, runs: int = 100,
               solver: Union[str, PythonSolver] = "garst", name: Optional[str] = None,
               seed: int = 1, threads: int = 1, spread_rate: float = 0.07,
               time_limit: Optional[float] = None, evaluation_limit: int = 0,
               width: float = 1000.0, height: float = 1000.0, policy: str = "skip",
               kappa: float = 1e6, options: Optional[Mapping[str, Any]] = None,
               dynamic: bool = False, late_fires: Optional[int] = None,
               appear_window: Optional[float] = None, spot_distance: Optional[float] = None,
               uav_losses: Optional[int] = None, loss_window: Optional[float] = None,
               online: Optional[str] = None, progress: Union[bool, Callable[[str], Any]] = False) -> MonteCarlo:
    """The paper's Monte-Carlo study, as `garst montecarlo` runs it (the same study code, seeds
    and parallel loop): the same arguments give the rows and runs of `garst montecarlo` with the
    same flags (--fires, --uavs, --runs, --solver, --seed, --threads, --spread-rate,
    --time-limit, --evaluation-limit, --width, --height, --policy, --kappa, --option, --dynamic
    and its options, --online). MonteCarlo.to_csv() / to_dict() are its --csv / --json.

    `solver` may be a Python solver, a callable f(scenario, seed) -> routes, reported under
    `name` (default: its __name__): it runs in the study beside the built-in ones, its routes
    checked like a solution file's and scored by the same evaluator. Its `seed` is drawn from
    the run's solver seed. Python solvers run one at a time (each call takes the GIL), whatever
    `threads`; built-in ones run in parallel with the GIL released. Ctrl-C raises
    KeyboardInterrupt.
    """
    d = _dynamic(dynamic, late_fires, appear_window, spot_distance, uav_losses, loss_window)
    return _garst._montecarlo(
        fires=list(fires), uavs=uavs, runs=runs, solver=solver, name=name, seed=seed,
        threads=threads, spread_rate=spread_rate, time_limit=time_limit,
        evaluation_limit=evaluation_limit, width=width, height=height, policy=policy,
        kappa=kappa, options=options, dynamic=d, online=online, progress=progress)


def _dynamic(dynamic, late_fires, appear_window, spot_distance, uav_losses, loss_window):
    """The dynamic flags (--dynamic, --late-fires, ...) for the compiled studies."""
    d = _garst._Dynamic()
    d.flag, d.late_fires, d.uav_losses = dynamic, late_fires, uav_losses
    d.appear_window, d.spot_distance, d.loss_window = appear_window, spot_distance, loss_window
    return d


def _solver_list(solvers) -> List[tuple]:
    """(solver, name) pairs: a str is a registry name, a callable is named by its __name__;
    a Mapping names its callables (a built-in solver keeps its registry name, its key)."""
    if isinstance(solvers, str):
        solvers = [s for s in solvers.split(",") if s]  # as --solvers reads its list
    if not isinstance(solvers, Mapping):
        return [(s, None) for s in solvers]
    for name, s in solvers.items():
        if isinstance(s, str) and s != name:
            raise ValueError(f"solvers: built-in solver {s!r} is reported under its own name, "
                             f"not {name!r}")
    return [(s, None if isinstance(s, str) else name) for name, s in solvers.items()]


def _named_scenarios(scenarios) -> List[tuple]:
    """(name, Scenario) pairs: a Mapping as given, a sequence named scenario-K."""
    if scenarios is None:
        return []
    if isinstance(scenarios, Mapping):
        return [(str(name), s) for name, s in scenarios.items()]
    return [(f"scenario-{k}", s) for k, s in enumerate(scenarios)]


def compare_study(*, solvers=("garst", "greedy"), scenarios=None, instances: int = 30,
                  fires: int = 15, uavs: int = 5, seed: int = 1, spread_rate: float = 0.07,
                  width: float = 1000.0, height: float = 1000.0,
                  time_limit: Optional[float] = None, evaluation_limit: int = 0,
                  threads: int = 1, policy: str = "skip", kappa: float = 1e6,
                  options: Optional[Mapping[str, Mapping[str, Any]]] = None,
                  dynamic: bool = False, late_fires: Optional[int] = None,
                  appear_window: Optional[float] = None, spot_distance: Optional[float] = None,
                  uav_losses: Optional[int] = None, loss_window: Optional[float] = None,
                  online: Optional[str] = None, progress: Union[bool, Callable[[str], Any]] = False) -> CompareStudy:
    """The study of `garst compare` (the same study code, seeds and gaps to the best known):
    the same arguments give the rows and runs of `garst compare` with the same flags
    (--solvers, --instances, --fires, --uavs, --seed, --spread-rate, --width, --height,
    --time-limit, --evaluation-limit, --threads, --policy, --kappa, --option, --dynamic and its
    options, --online). CompareStudy.to_csv() / to_dict() are its --csv / --json.

    solvers: registry names ("greedy,memetic" or a list), Python solvers (callables
    f(scenario, seed) -> routes, named by their __name__) among them, or a dict name -> solver
    to name the Python ones. They run in the study beside the built-in ones, their routes
    checked like a solution file's and scored by the same evaluator; one at a time (each call
    takes the GIL), while built-in ones run with the GIL released. Ctrl-C raises
    KeyboardInterrupt.
    scenarios: the instances instead of generated ones, a dict name -> Scenario (reported under
    its names, as --scenarios reports file names) or a list of Scenario (scenario-0, ...).
    options: {solver: {option: value}}, as --option SOLVER.NAME=VALUE.
    """
    return _garst._compare_study(
        solvers=_solver_list(solvers), scenarios=_named_scenarios(scenarios),
        instances=instances, fires=fires, uavs=uavs, seed=seed, spread_rate=spread_rate,
        width=width, height=height, time_limit=time_limit, evaluation_limit=evaluation_limit,
        threads=threads, policy=policy, kappa=kappa, options=options,
        dynamic=_dynamic(dynamic, late_fires, appear_window, spot_distance, uav_losses,
                         loss_window),
        online=online, progress=progress)


def calibrate(*, from_: float = 0.03, to: float = 0.15, step: float = 0.01,
              seeds: Sequence[int] = (1,), fires: Sequence[int] = (15, 20, 25), uavs: int = 5,
              runs: int = 100, solver: Union[str, PythonSolver] = "garst",
              name: Optional[str] = None, threads: int = 1, policy: str = "skip",
              kappa: float = 1e6, progress: Union[bool, Callable[[str], Any]] = False) -> Calibration:
    """The spread-rate sweep of `garst calibrate` (the same study code): the Monte-Carlo study
    for every φs of from_, from_ + step, ..., to, pooled over `seeds`, scored against the
    paper's Table II, with the same arguments as its flags (--from, --to, --step, --seeds,
    --fires, --uavs, --runs, --solver, --threads, --policy, --kappa). Calibration.to_dict() is
    its --json. `solver` may be a Python solver, as in montecarlo().
    """
    return _garst._calibrate(
        from_=from_, to=to, step=step, seeds=list(seeds), fires=list(fires), uavs=uavs,
        runs=runs, solver=solver, name=name, threads=threads, policy=policy, kappa=kappa,
        progress=progress)
