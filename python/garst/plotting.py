"""Pictures of a plan on matplotlib Axes, for a notebook (docs/python.md#plotting).

Each function draws what the evaluator scheduled, its flights (``Evaluation.legs``) and its tasks
(``Evaluation.schedule``), and recomputes neither (``areas`` asks the scenario's fire model for
the curves between them); each takes ``ax=`` (a new figure's Axes when
None) and returns the Axes. ``plan`` is a ``Result``, an ``Evaluation`` or routes (scored by
``garst.evaluate``). matplotlib is imported when a function is called, so ``import garst`` does
not need it.
"""

from __future__ import annotations

from typing import Any, Optional

from ._garst import Evaluation, Result, Scenario, evaluate

_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink",
            "tab:olive", "tab:cyan", "tab:gray"]


def _colour(uav: int) -> str:
    return _COLOURS[uav % len(_COLOURS)]


def _evaluation(plan: Any, scenario: Optional[Scenario]) -> Evaluation:
    if isinstance(plan, Result):
        return plan.evaluation
    if isinstance(plan, Evaluation):
        return plan
    if scenario is None:
        raise TypeError("routes need their scenario: plotting.gantt(plan, scenario=s)")
    return evaluate(scenario, plan)


def _axes(ax):
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    return plt.subplots()[1]


def routes(scenario: Scenario, plan: Any, ax=None):
    """The route map: fires (circles), UAV starts (triangles) and every flight as a segment from
    where the UAV was to the fire, one colour per UAV."""
    ax = _axes(ax)
    evaluation = _evaluation(plan, scenario)
    fires, uavs = scenario.fire_positions, scenario.uav_positions
    ax.scatter(fires[:, 0], fires[:, 1], marker="o", color="tab:red", label="fires", zorder=3)
    ax.scatter(uavs[:, 0], uavs[:, 1], marker="^", color="black", label="UAV starts", zorder=3)
    for leg in evaluation.legs:
        start = uavs[leg.uav] if leg.from_fire is None else fires[leg.from_fire]
        end = fires[leg.to_fire]
        ax.plot([start[0], end[0]], [start[1], end[1]], color=_colour(leg.uav), linewidth=1.5,
                gid=f"leg uav {leg.uav} to fire {leg.to_fire}")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x, m")
    ax.set_ylabel("y, m")
    return ax


def gantt(plan: Any, ax=None, scenario: Optional[Scenario] = None):
    """The schedule: a row per UAV, a bar per task it serves (from its start, for its quench
    time) and a thin line per flight (from its departure to its arrival)."""
    ax = _axes(ax)
    evaluation = _evaluation(plan, scenario)
    for task in evaluation.schedule:
        if task.feasible:
            ax.barh(task.uav, task.quench_s, left=task.start_s, height=0.6,
                    color=_colour(task.uav), gid=f"task uav {task.uav} fire {task.fire}")
    for leg in evaluation.legs:
        ax.plot([leg.depart_s, leg.arrive_s], [leg.uav, leg.uav], color="black", linewidth=1,
                gid=f"flight uav {leg.uav} to fire {leg.to_fire}")
    ax.set_xlabel("time, s")
    ax.set_ylabel("UAV")
    return ax


def areas(scenario: Scenario, plan: Any, ax=None, samples: int = 60):
    """Each fire's area over time: free growth from its report until its task starts, then the
    area under mitigation until it is out (Scenario.area_at, Scenario.area_under_mitigation,
    the one fire model); a fire left unserved grows to the plan's end."""
    import numpy as np

    ax = _axes(ax)
    evaluation = _evaluation(plan, scenario)
    served = {task.fire: task for task in evaluation.schedule if task.feasible}
    end = max([task.end_s for task in served.values()], default=0.0) or 1.0
    for fire, spec in enumerate(scenario.fires):
        appears = spec.appears_s or 0.0
        task = served.get(fire)
        grow_until = task.start_s if task else end
        times = np.linspace(appears, max(appears, grow_until), samples)
        values = [scenario.area_at(fire, t) for t in times]
        colour = _colour(task.uav) if task else "tab:red"
        ax.plot(times, values, color=colour, linestyle="-" if task else "--",
                gid=f"growth fire {fire}")
        if task:
            quench = np.linspace(task.start_s, task.end_s, samples)
            ax.plot(quench, [scenario.area_under_mitigation(task.uav, fire, task.start_area_m2,
                                                            t - task.start_s) for t in quench],
                    color=colour, linewidth=2, gid=f"quench fire {fire}")
    ax.set_xlabel("time, s")
    ax.set_ylabel("area, m²")
    return ax
