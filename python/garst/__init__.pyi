# Type stubs of the garst package (the compiled _garst re-exported, and the pure-Python helpers).
import datetime
import os
from typing import Any, Callable, Dict, Iterable, Iterator, List, Mapping, Optional, Sequence, Tuple, Union, overload

import numpy as np

__version__: str

class InputError(ValueError):
    """Bad input: the one-line message `garst` prints after "error: "."""

class RefusedError(InputError):
    """A valid instance that a solver or a study refuses (exact's reach, a study beyond a year)."""

class Uav:
    x: float
    y: float
    speed: Optional[float]
    quench_rate: Optional[float]
    id: str
    available_s: float
    lost_s: Optional[float]

class Fire:
    x: float
    y: float
    initial_area: float
    radius: Optional[float]
    spread_rate: Optional[float]
    wind_speed: Optional[float]
    wind_from_deg: Optional[float]
    id: str
    appears_s: float
    priority: Optional[float]

Row = Union[Sequence[float], Mapping[str, Any]]

class Scenario:
    @overload
    def __init__(self, doc: Mapping[str, Any]) -> None: ...
    @overload
    def __init__(self, *, fires: Union[Sequence[Row], np.ndarray], uavs: Union[Sequence[Row], np.ndarray],
                 speed: float = 20.0, quench_rate: float = 20.0, spread_rate: float = 0.07,
                 area: Optional[Union[Tuple[float, float], Mapping[str, float]]] = None,
                 name: str = "") -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def num_fires(self) -> int: ...
    @property
    def num_uavs(self) -> int: ...
    @property
    def fires(self) -> List[Fire]: ...
    @property
    def uavs(self) -> List[Uav]: ...
    @property
    def mission_speed(self) -> float: ...
    @property
    def mission_quench_rate(self) -> float: ...
    @property
    def mission_spread_rate(self) -> float: ...
    @property
    def area(self) -> Optional[Tuple[float, float]]: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def to_json(self) -> str: ...
    def save(self, path: str) -> None: ...
    def deadline(self, uav: int, fire: int) -> float: ...
    def critical_area(self, uav: int, fire: int) -> float: ...
    def flight_time_from_start(self, uav: int, fire: int) -> float: ...
    def distance(self, from_fire: int, to_fire: int) -> float: ...
    def area_at(self, fire: int, t: float) -> float: ...
    def area_under_mitigation(self, uav: int, fire: int, area: float, elapsed: float) -> float: ...
    @property
    def fire_positions(self) -> np.ndarray: ...
    @property
    def uav_positions(self) -> np.ndarray: ...
    @property
    def distance_matrix(self) -> np.ndarray: ...
    def fire_outline(self, fire: int, area: float) -> Dict[str, Any]: ...
    def equivalent_spread_rate(self, fire: int) -> float: ...

class Metrics:
    success: bool
    infeasible: int
    unserved_priority: float
    total_quench_time_s: float
    completion_time_s: float
    mean_fer: float
    J: float
    battery_excess_s: Optional[float]  # None without tanks, batteries or refill points
    def to_dict(self) -> Dict[str, Any]: ...

class Task:
    uav: int
    fire: int
    start_s: float
    start_area_m2: float
    quench_s: float
    end_s: float
    feasible: bool
    arrive_s: float
    tank_empty: bool  # the tank ran dry before the fire was out (docs/model.md#water-and-batteries)

class Schedule:
    def __len__(self) -> int: ...
    def __getitem__(self, k: int) -> Task: ...
    def __iter__(self) -> Iterator[Task]: ...
    def to_numpy(self) -> np.ndarray:
        """Structured array: uav, fire, start_s, start_area_m2, quench_s, end_s, feasible."""
    def to_dataframe(self) -> Any:
        """A pandas DataFrame with the columns of to_numpy() (needs pandas)."""

class Leg:
    """One flight: from a fire (None: the UAV's start or a refill point) to a fire or a refill
    point, as the evaluator scheduled it."""
    uav: int
    from_fire: Optional[int]
    to_fire: Optional[int]  # None for a stop
    to_point: Optional[int]  # the refill point of a stop
    depart_s: float
    arrive_s: float
    task: int
    stop: int  # the index in Evaluation.stops, or -1

class StopVisit:
    """A stop at a refill point (docs/model.md#water-and-batteries)."""
    uav: int
    point: int
    arrive_s: float
    end_s: float
    home: bool

class LevelPoint:
    """A UAV's tank and battery at one moment (docs/model.md#tank-and-battery-levels)."""
    uav: int
    t_s: float
    tank_s: float  # s of spraying left; inf without a tank
    battery_s: float  # s of flight left (below 0: past the endurance); inf without a limit

class FireOutcome:
    """One fire under a plan: its crew and out time, or why it is unserved (docs/model.md#crews)."""
    crew: List[int]
    served: bool
    first_spray_s: float
    out_s: float
    reason: Optional[str]  # None when served; out_of_reach, too_large, not_sent or out_of_water
    smallest_team: int
    spray_changes: List[Tuple[float, float, float]]  # crews: (t_s, area_m2, rate)

class Evaluation:
    metrics: Metrics
    legs: List[Leg]
    fires: List[FireOutcome]
    crews: bool
    stops: List[StopVisit]
    levels: List[LevelPoint]  # per UAV in time order, linear between points
    @property
    def schedule(self) -> Schedule: ...
    @property
    def objective(self) -> Tuple[int, float]: ...

class GenerationRecord:
    generation: int
    best_J: float
    mean_J: float
    feasible: int
    population: int

class SolveReport:
    stopped_by_time_limit: bool
    stopped_by_evaluation_limit: bool
    interrupted: bool
    proven_optimal: Optional[bool]
    iterations: Optional[int]
    evaluations: Optional[int]
    initial_population: Optional[GenerationRecord]
    final_population: Optional[GenerationRecord]
    @property
    def extra(self) -> Dict[str, Any]: ...
    def to_dict(self) -> Dict[str, Any]: ...

class PlanCertificate:
    """A plan's lower bounds and its gap to them (docs/bound.md)."""
    unserved_at_least: int
    quench_time_s_at_least: float
    gap: float
    method: str

class Result:
    solver: str
    seed: int
    runtime_s: float
    routes: List[List[Union[int, Dict[str, str]]]]  # stops as {"stop": ID}
    evaluation: Evaluation
    history: List[GenerationRecord]
    report: SolveReport
    scenario: Scenario
    certificate: PlanCertificate
    @property
    def bound(self) -> float: ...
    @property
    def gap(self) -> float: ...
    @property
    def timing(self) -> Dict[str, Any]: ...
    @property
    def metrics(self) -> Metrics: ...
    @property
    def schedule(self) -> Schedule: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def save(self, path: str) -> None: ...

class OptionInfo:
    name: str
    type: str
    min: float
    max: float
    default: str
    help: str

class SolverInfo:
    name: str
    summary: str
    options: List[OptionInfo]

# Fire indices, and stops {"stop": ID} where the scenario has refill points.
Routes = Sequence[Sequence[Union[int, Dict[str, str]]]]

def generate(*, fires: int, uavs: int, seed: int = 1, width: float = 1000.0, height: float = 1000.0,
             radius_min: float = 5.0, radius_max: float = 15.0, speed: float = 20.0,
             quench_rate: float = 20.0, spread_rate: float = 0.07, late_fires: int = 0,
             appear_window: float = 600.0, spot_distance: float = 200.0, uav_losses: int = 0,
             loss_window: float = 600.0) -> Scenario: ...
def load(path: str) -> Scenario: ...
def load_routes(path: str, scenario: Scenario) -> List[List[int]]: ...
def save(scenario: Scenario, path: str) -> None: ...
def evaluate(scenario: Scenario, routes: Routes, *, policy: str = "skip", kappa: float = 1e6) -> Evaluation: ...
def solve(scenario: Union[Scenario, Dict[str, Any], str, "os.PathLike[str]"], *,
          solver: Union[str, Callable[[Scenario, int], Routes]] = "memetic", seed: int = 1,
          time_limit: Optional[float] = None, threads: int = 1,
          options: Optional[Mapping[str, Union[int, float, bool]]] = None,
          initial_routes: Optional[Routes] = None, evaluation_limit: int = 0,
          policy: str = "skip", kappa: float = 1e6, progress: Union[bool, Callable[[str], Any]] = False) -> Result: ...
def solvers() -> List[SolverInfo]: ...

class Svg(str):
    def _repr_svg_(self) -> str: ...
    def save(self, path: str) -> None: ...

PlanLike = Union[Result, Evaluation, Routes]
def route_map(scenario: Scenario, plan: PlanLike, *, policy: str = "skip", kappa: float = 1e6) -> Svg: ...
def gantt(scenario: Scenario, plan: PlanLike, *, policy: str = "skip", kappa: float = 1e6) -> Svg: ...
def areas(scenario: Scenario, plan: PlanLike, *, policy: str = "skip", kappa: float = 1e6) -> Svg: ...
def convergence(result_or_history: Union[Result, Sequence[GenerationRecord]], title: str = "") -> Svg: ...

PythonSolver = Callable[[Scenario, int], Routes]

class Comparison:
    solver: str
    seed: int
    metrics: Metrics
    runtime_s: float
    routes: List[List[int]]

def compare(scenario: Scenario, solvers: Union[Mapping[str, Union[str, PythonSolver]], Iterable[str]], *,
            seeds: Iterable[int] = (1,), time_limit: Optional[float] = None,
            options: Optional[Mapping[str, Mapping[str, Any]]] = None, policy: str = "skip",
            kappa: float = 1e6) -> List[Comparison]: ...

# Missions that change while they run (docs/dynamic.md).
class ExecutedTask:
    uav: int
    fire: int
    start_s: float
    start_area_m2: float
    quench_s: float
    end_s: float
    completed: bool
    tank_empty: bool

class Flight:
    uav: int
    fire: int
    depart_s: float
    arrive_s: float
    origin: Tuple[float, float]
    """Where the leg began (the file's "from")."""
    to: Tuple[float, float]
    diverted: bool
    lost: bool
    point: int

class ReplanRecord:
    t_s: float
    trigger: str
    known_fires: int
    planned_fires: int
    cpu_s: float
    budget_cut: bool

class MissionState:
    def __init__(self, doc: Mapping[str, Any]) -> None: ...
    @property
    def t_s(self) -> float: ...
    @property
    def scenario(self) -> Scenario: ...
    @property
    def uavs(self) -> List[Dict[str, Any]]: ...
    @property
    def fires(self) -> List[Dict[str, Any]]: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def save(self, path: str) -> None: ...

class Mission:
    solver: str
    replan: str
    seed: int
    scenario: Scenario
    @property
    def tasks(self) -> List[ExecutedTask]: ...
    @property
    def flights(self) -> List[Flight]: ...
    @property
    def replans(self) -> List[ReplanRecord]: ...
    @property
    def stops(self) -> List[StopVisit]: ...
    @property
    def routes(self) -> List[List[Union[int, Dict[str, str]]]]: ...  # stops as {"stop": ID}
    @property
    def fire_status(self) -> List[str]: ...
    @property
    def metrics(self) -> Metrics: ...
    @property
    def clairvoyant(self) -> Optional[Metrics]: ...
    @property
    def state(self) -> Optional[MissionState]: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def save(self, path: str) -> None: ...

class Plan:
    solver: str
    seed: int
    @property
    def routes(self) -> List[List[Union[int, Dict[str, str]]]]: ...  # stops as {"stop": ID}
    @property
    def metrics(self) -> Metrics: ...
    @property
    def schedule(self) -> Schedule: ...
    @property
    def budget_cut(self) -> bool: ...
    @property
    def evaluations(self) -> int: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def save(self, path: str) -> None: ...

def simulate(scenario: Scenario, *, replan: str = "reoptimise", solver: str = "memetic",
             seed: int = 1, replan_time_limit: Optional[float] = None,
             replan_evaluations: Optional[int] = None, threads: int = 1, kappa: float = 1e6,
             options: Optional[Mapping[str, Union[int, float, bool]]] = None,
             clairvoyant: bool = True, state_at: Optional[float] = None,
             progress: Union[bool, Callable[[str], Any]] = False) -> Mission: ...
def replan(state: Union[MissionState, str, "os.PathLike[str]", Mapping[str, Any]], *,
           solver: str = "memetic", seed: int = 1, replan_time_limit: Optional[float] = None,
           replan_evaluations: Optional[int] = None, threads: int = 1, kappa: float = 1e6,
           options: Optional[Mapping[str, Union[int, float, bool]]] = None,
           progress: Union[bool, Callable[[str], Any]] = False) -> Plan: ...

# NASA FIRMS detections (docs/geo.md).
LonLat = Union[Tuple[float, float], Sequence[float], str]
def import_firms(path: Union[str, "os.PathLike[str]"], *, uavs: Sequence[LonLat],
                 bbox: Optional[Union[Sequence[float], str]] = None,
                 since: Optional[Union[str, "datetime.date"]] = None,
                 radius_from: Union[str, float] = "frp", cluster_distance: float = 0.0,
                 static: bool = False, t0: Optional[Union[str, "datetime.date"]] = None,
                 wind_speed: Optional[float] = None, wind_from: Optional[float] = None,
                 assets: Optional[Union[str, "os.PathLike[str]"]] = None,
                 output: Optional[str] = None) -> Scenario: ...

# The Monte-Carlo study of `garst montecarlo`.
class TableOneRow:
    J0_best_min: float
    J0_mean_min: float
    JN_best_min: float
    JN_mean_min: float
    initial_feasible: int
    final_feasible: int

class ClairvoyantRow:
    success_rate: float
    mean_quench_min: float
    mean_infeasible: float

class MonteCarloRow:
    fires: int
    uavs: int
    runs: int
    success_rate: float
    mean_completion_min: float
    mean_quench_min: float
    mean_fer: float
    mean_infeasible: float
    table1: Optional[TableOneRow]
    clairvoyant: Optional[ClairvoyantRow]

class MonteCarloRun:
    fires: int
    run: int
    layout_seed: int
    scenario_seed: int
    solver_seed: int
    metrics: Metrics
    report: SolveReport
    clairvoyant: Optional[Metrics]

class MonteCarlo:
    solver: str
    seed: int
    @property
    def rows(self) -> List[MonteCarloRow]: ...
    @property
    def runs(self) -> List[MonteCarloRun]: ...
    @property
    def layouts(self) -> List[Scenario]: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def to_csv(self) -> str: ...

def montecarlo(*, fires: Sequence[int] = (15, 20, 25), uavs: int = 5, runs: int = 100,
               solver: Union[str, PythonSolver] = "garst", name: Optional[str] = None,
               seed: int = 1, threads: int = 1, spread_rate: float = 0.07,
               time_limit: Optional[float] = None, evaluation_limit: int = 0,
               width: float = 1000.0, height: float = 1000.0, policy: str = "skip",
               kappa: float = 1e6, options: Optional[Mapping[str, Any]] = None,
               dynamic: bool = False, late_fires: Optional[int] = None,
               appear_window: Optional[float] = None, spot_distance: Optional[float] = None,
               uav_losses: Optional[int] = None, loss_window: Optional[float] = None,
               online: Optional[str] = None, progress: Union[bool, Callable[[str], Any]] = False) -> MonteCarlo: ...

class CompareClairvoyantRow:
    successes: int
    mean_infeasible: float
    mean_quench_s: float

class CompareRow:
    solver: str
    ran: int
    successes: int
    mean_infeasible: float
    mean_quench_s: float
    gap_defined: int
    mean_gap_pct: float
    best_hits: int
    median_runtime_s: float
    median_cpu_s: float
    clairvoyant: Optional[CompareClairvoyantRow]

class CompareRun:
    instance: int
    solver: str
    seed: int
    ran: bool
    refusal: str
    metrics: Metrics
    clairvoyant: Optional[Metrics]
    runtime_s: float
    cpu_s: float
    routes: List[List[int]]
    report: SolveReport

class CompareStudy:
    @property
    def instance_names(self) -> List[str]: ...
    @property
    def best_known(self) -> List[Tuple[int, float]]: ...
    @property
    def best_proven(self) -> List[bool]: ...
    @property
    def rows(self) -> List[CompareRow]: ...
    @property
    def runs(self) -> List[CompareRun]: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def to_csv(self) -> str: ...

def compare_study(*, solvers: Union[str, Sequence[Union[str, PythonSolver]],
                                    Mapping[str, Union[str, PythonSolver]]] = ("garst", "greedy"),
                  scenarios: Union[None, Mapping[str, Scenario], Sequence[Scenario]] = None,
                  instances: int = 30, fires: int = 15, uavs: int = 5, seed: int = 1,
                  spread_rate: float = 0.07, width: float = 1000.0, height: float = 1000.0,
                  time_limit: Optional[float] = None, evaluation_limit: int = 0,
                  threads: int = 1, policy: str = "skip", kappa: float = 1e6,
                  options: Optional[Mapping[str, Mapping[str, Any]]] = None,
                  dynamic: bool = False, late_fires: Optional[int] = None,
                  appear_window: Optional[float] = None, spot_distance: Optional[float] = None,
                  uav_losses: Optional[int] = None, loss_window: Optional[float] = None,
                  online: Optional[str] = None, progress: Union[bool, Callable[[str], Any]] = False) -> CompareStudy: ...

class CalibrationPoint:
    spread_rate: float
    rows: List[MonteCarloRow]
    score: float

class Calibration:
    @property
    def points(self) -> List[CalibrationPoint]: ...
    @property
    def best(self) -> CalibrationPoint: ...
    def to_dict(self) -> Dict[str, Any]: ...

def calibrate(*, from_: float = 0.03, to: float = 0.15, step: float = 0.01,
              seeds: Sequence[int] = (1,), fires: Sequence[int] = (15, 20, 25), uavs: int = 5,
              runs: int = 100, solver: Union[str, PythonSolver] = "garst",
              name: Optional[str] = None, threads: int = 1, policy: str = "skip",
              kappa: float = 1e6, progress: Union[bool, Callable[[str], Any]] = False) -> Calibration: ...
