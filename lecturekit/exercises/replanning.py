"""Checkers for the replanning exercises (notebook 06): the cost after a repair and D*'s first RAISE state.

Each replays the scenario with the library (A* on the changed map, which D*
and D* Lite must agree with; :class:`~lecturekit.search.DStar` for its
states and keys), reads the answer with :mod:`lecturekit.exercises.reader`
(a number, ``math.inf``/``"inf"``/``"∞"`` for an unreachable goal, a cell
as ``(row, col)``), and never quotes the value asked for.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from lecturekit.exercises.base import Feedback, checker, correct, invalid, is_unanswered, not_answered, wrong
from lecturekit.exercises.leaks import hide_secrets
from lecturekit.exercises.reader import (
    MISSING,
    TOO_LARGE,
    angle_key,
    close,
    number,
    read_cell,
    read_number,
    shown,
    why_not,
)

__all__ = ["check_replan_cost", "check_dstar_raise", "dstar_replan_events"]


# ---------------------------------------------------------------------- replanning
@checker
def check_replan_cost(grid, robot, goal, blocked, answer, *, exercise: str = "replanned cost") -> Feedback:
    """Check the cost of the cheapest path from ``robot`` to ``goal`` once ``blocked`` cells are walls.

    ``grid`` is the map the robot knew before the discovery (it is not
    changed).  The right answer comes from A* on the updated map, which is
    what D* and D* Lite must return too.
    """
    from lecturekit.search import astar

    known = grid.copy()
    known.set_blocked(blocked)
    after = astar(known, robot, goal)
    if is_unanswered(answer):
        return not_answered(exercise, "Give the cost of the new path from the robot's cell (a number).")
    value, reason = read_number(answer)
    if value is None:
        why = ("an int too large to compute with" if reason == TOO_LARGE
               else "nan" if "nan" in reason else type(answer).__name__)
        return invalid(exercise, f"give one number (the path cost; math.inf if the goal cannot "
                                 f"be reached), got {why}")
    if close(value, after.cost):
        return correct(exercise, "correct: the replanned path is a cheapest path on the new map.")
    before = astar(grid, robot, goal)
    allowed = [value]
    if after.found and close(value, before.cost):
        msg = ("that is the cost before the discovery: the blocked cells raise the cost of every "
               "arc into them, so the old path is no longer available.")
    elif not after.found:
        msg = ("there is no path of that cost on the new map: check each gap the walls leave (a "
               "diagonal move may not cut an obstacle's corner); give math.inf if none is left.")
    elif grid.start is not None and tuple(robot) != tuple(grid.start) and (
            close(value, astar(known, grid.start, goal).cost)):
        msg = ("that is the cost from the original start; the robot has already moved, so D* "
               "replans from the cell where it stands.")
    elif grid.start is not None and close(value, astar(grid, grid.start, robot).cost + after.cost):
        msg = "that adds the part already driven; give the cost still to go from the robot's cell."
    elif close(value, len(after.path) - 1) and grid.connectivity == 8:
        msg = "that counts steps; a diagonal step costs √2, not 1."
    elif value < after.cost:
        msg = "too cheap: does your path pass through a blocked cell or cut an obstacle's corner?"
    else:
        msg = "there is a cheaper way round the new obstacle."
    return hide_secrets(wrong(exercise, msg), [after.cost], allowed)


def dstar_replan_events(scenario, discovery: int = 0):
    """Run D* through the scenario up to ``discovery``; ``(planner, events of that discovery's replan)``.

    The first ``raise`` event among them is what :func:`check_dstar_raise`
    asks for: its ``node`` and its key ``g`` (k = min(h_old, h_new)).
    """
    from lecturekit.search import DStar

    planner = DStar(scenario.grid, scenario.start, scenario.goal, trace=True)
    planner.plan()
    for i, d in enumerate(scenario.discoveries[:discovery + 1]):
        planner.move_to(tuple(d["at"]))
        planner.set_blocked([tuple(c) for c in d["blocked"]])
        if i < discovery:
            planner.replan()
    begin = len(planner.trace.raw)
    planner.replan()
    return planner, planner.trace.events[begin:]


@checker
def check_dstar_raise(scenario, answer, discovery: int = 0, *,
                      exercise: str = "first RAISE state") -> Feedback:
    """Check ``(cell, k)``: the first RAISE state D*'s replan takes off OPEN, and its key k.

    The scenario is replayed with :class:`~lecturekit.search.dstar.DStar`:
    plan, move to the discovery's cell, block its cells, replan; the answer is
    read from that replan's trace (its first ``raise`` event).
    """
    _, events = dstar_replan_events(scenario, discovery)
    raises = [ev for ev in events if ev.kind == "raise"]
    expanded = [ev for ev in events if ev.kind == "expand"]
    if is_unanswered(answer):
        return not_answered(exercise, "Give a pair (cell, k), e.g. ((row, col), k).")
    if isinstance(answer, Mapping):
        keys = {angle_key(key): value for key, value in answer.items()}
        answer = (next((keys[w] for w in ("cell", "state", "node", "x") if w in keys), None),
                  next((keys[w] for w in ("k", "key") if w in keys), None))
    if not isinstance(answer, (tuple, list)) or len(answer) != 2:
        return invalid(exercise, "give a pair (cell, k): the cell as (row, col) and its key k as a number")
    cell, k = read_cell(answer[0]), number(answer[1])
    if cell is None:
        return invalid(exercise, f"the cell {shown(answer[0])} is not a (row, col) pair of whole numbers")
    if k is MISSING:
        return invalid(exercise, f"{why_not('k', answer[1])} (∞ may be written math.inf)")
    if not raises:
        return invalid(exercise, "this discovery raises no state; the exercise needs another scenario")
    first = raises[0]
    allowed = [k, *cell]
    if cell == first.node:
        if close(k, first.g):
            return correct(exercise, "correct: its key is its old cost, k = min(h_old, h_new) < h = ∞.")
        if math.isinf(k) or close(k, first.h):
            msg = ("the state is right, but k is not its new h: OPEN holds a raised state with "
                   "k = min(h_old, h_new), the smaller of its cost before and after the change.")
        else:
            msg = "the state is right; its k is the smaller of its h before and after the change."
        return hide_secrets(wrong(exercise, msg), [first.g], allowed)
    if expanded and cell == expanded[0].node:
        msg = (f"{cell} is taken off OPEN first, but as a LOWER state (k = h): the changed arcs led "
               "into it, its own cost did not rise. It passes the change on to the states whose "
               "back-pointers point to it.")
    elif any(ev.node == cell for ev in raises):
        msg = (f"{cell} does become a RAISE state, but not the first one taken off OPEN: OPEN is "
               "sorted by k, smallest first.")
    elif any(ev.node == cell for ev in events if ev.kind == "lower"):
        msg = f"{cell} is processed only as a LOWER state (k = h) in this replan: its cost never rose."
    elif cell in {tuple(c) for c in scenario.discoveries[discovery]["blocked"]}:
        msg = (f"{cell} is blocked, but it is not the first RAISE state: which raised state has the "
               "smallest k?")
    else:
        msg = (f"{cell} never becomes a RAISE state in this replan. A RAISE state is one whose cost "
               "to the goal went up: look along the old back-pointers into the new wall.")
    return hide_secrets(wrong(exercise, msg), [first.g], allowed)
