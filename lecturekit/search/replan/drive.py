"""A robot drives a replanning scenario: plan, move, sense, replan, until it reaches the goal.

:func:`drive` is the simulation the replanning widget replays and the
notebooks' comparisons count: it runs a planner (D* or D* Lite) once over a
scenario (such as :func:`lecturekit.examples.dstar_grid`) and returns the
planner, whose ``trace`` holds every event of the run, and one record per
``plan()``/``replan()`` call.  It lives beside the planners because it is
their lifecycle (the "world changed, replan" loop), not a drawing: a widget
only replays what it recorded.

>>> from lecturekit import examples
>>> planner, calls = drive(examples.dstar_grid(), "dstar_lite")
>>> planner.robot == planner.goal, calls[1]["sensed"]
(True, [(0, 4), (1, 4), (2, 4)])
>>> calls[1]["expansions"] < calls[1]["fresh_astar"]
True
"""

from __future__ import annotations

from lecturekit._validate import shown
from lecturekit.errors import InvalidInputError

__all__ = ["drive", "planner_name", "check_scenario", "PLANNER_NAMES"]

#: How a planner may be named (any case): the planner's ``algorithm``.
PLANNER_NAMES = {"dstar": "dstar", "d*": "dstar", "dstarlite": "dstar_lite",
                 "dstar_lite": "dstar_lite", "dstar lite": "dstar_lite", "d* lite": "dstar_lite",
                 "d*lite": "dstar_lite"}


def planner_name(planner) -> str:
    """``"dstar"`` or ``"dstar_lite"`` for a planner's name (or class); else an InvalidInputError.

    >>> planner_name("D* Lite"), planner_name("dstar")
    ('dstar_lite', 'dstar')
    """
    from lecturekit.search.replan.dstar import DStar
    from lecturekit.search.replan.dstar_lite import DStarLite

    if isinstance(planner, type) and issubclass(planner, (DStar, DStarLite)):
        return planner.algorithm.value
    key = planner.lower().strip() if isinstance(planner, str) else None
    if key not in PLANNER_NAMES:
        raise InvalidInputError(
            f"unknown planner {shown(planner)}; use 'dstar' (Stentz's D*) or 'dstarlite' (D* Lite)")
    return PLANNER_NAMES[key]


def check_scenario(scenario, who: str = "ReplanStepper") -> None:
    """Refuse anything that is not a scenario (grid, start, goal, discoveries, true_grid)."""
    for attr in ("grid", "start", "goal", "discoveries", "true_grid"):
        if not hasattr(scenario, attr):
            raise InvalidInputError(
                f"{who} needs a scenario with grid, start, goal and discoveries "
                f"(e.g. examples.dstar_grid()), got {type(scenario).__name__}")


def drive(scenario, planner: str = "dstar_lite"):
    """Run a replanning scenario once: plan, walk, sense, replan; return what happened.

    The robot plans, then moves one cell along its path at a time and calls
    ``replan()`` after every move (with nothing changed that costs D*/D* Lite
    no expansions).  It senses a discovery when it stands on the discovery's
    ``at`` cell, or just before it would drive into an obstacle it does not
    know of.  After each call a fresh :func:`~lecturekit.search.astar` from
    the robot on the map the planner knows then gives the work a planner
    without memory would do.

    Parameters
    ----------
    scenario : DStarScenario
        ``grid`` (the map the robot knows at the start), ``start``, ``goal``,
        ``discoveries`` (``[{"at": cell, "blocked": [cells]}, ...]``) and
        ``true_grid()``; e.g. :func:`lecturekit.examples.dstar_grid`.
    planner : {"dstar_lite", "dstar"} or the class

    Returns
    -------
    planner : DStar or DStarLite
        With ``trace`` holding every event of the run.
    calls : list of dict
        One per ``plan()``/``replan()``: ``robot``, ``expansions``,
        ``fresh_astar`` (A*'s expansions from scratch), ``changed`` (the map
        changed just before), ``sensed`` (cells that became obstacles),
        ``cost``, ``found``.
    """
    from lecturekit.search.astar import astar
    from lecturekit.search.replan.dstar import DStar
    from lecturekit.search.replan.dstar_lite import DStarLite

    name = planner_name(planner)
    check_scenario(scenario, "drive")
    cls = DStar if name == "dstar" else DStarLite
    true = scenario.true_grid()
    p = cls(scenario.grid, scenario.start, scenario.goal, trace=True)
    calls = []

    def record(result, changed, sensed):
        fresh = astar(p.map, p.robot, p.goal)
        calls.append(dict(robot=p.robot, expansions=result.expansions,
                          fresh_astar=fresh.expansions, changed=changed, sensed=sensed,
                          cost=result.cost, found=result.found))
        return result

    pending = list(range(len(scenario.discoveries)))

    def sense(robot, next_cell=None) -> list:
        hit = []
        for i in list(pending):
            d = scenario.discoveries[i]
            if tuple(d["at"]) == robot or (next_cell is not None and next_cell in
                                           {tuple(c) for c in d["blocked"]}):
                pending.remove(i)
                hit += p.set_blocked([tuple(c) for c in d["blocked"]])
        if next_cell is not None and true.occupancy[next_cell] and not p.map.occupancy[next_cell]:
            hit += p.set_blocked([next_cell])  # bumped into an obstacle nobody announced
        return hit

    sensed = sense(p.robot)
    result = record(p.plan(), bool(sensed), sensed)
    limit = 4 * true.shape[0] * true.shape[1]
    while result.found and p.robot != p.goal and len(calls) < limit:
        nxt = result.path[1]
        sensed = sense(p.robot, nxt)
        if sensed:  # the next cell (or one on the way) is blocked: replan before moving
            result = record(p.replan(), True, sensed)
            continue
        p.move_to(nxt)
        sensed = sense(p.robot)
        result = record(p.replan(), bool(sensed), sensed)
    return p, calls
