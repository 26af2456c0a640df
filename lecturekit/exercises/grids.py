"""Checkers for the grid exercises (notebooks 01, 05): wavefront numbers, distances, expansions, heuristics.

Each works the right answer out with the library (``wavefront``, ``astar``,
``check_heuristic``, the grid's own heuristics), reads the answer with
:mod:`lecturekit.exercises.reader`, and returns a
:class:`~lecturekit.exercises.base.Feedback` that never quotes the right
number (nor another exercise's: the count of cells A* expands with the
heuristic a student's function must beat is not shown either).

>>> from lecturekit import GridMap
>>> grid = GridMap.from_text("S...\\n.##.\\n...G")
>>> check_grid_expansions(grid, grid.start, grid.goal, 1).status
'wrong'
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from lecturekit._format import number as num
from lecturekit.errors import InvalidInputError
from lecturekit.exercises.base import Feedback, checker, correct, invalid, is_unanswered, not_answered, wrong
from lecturekit.exercises.leaks import hide_secrets
from lecturekit.exercises.reader import (
    MISSING,
    TOO_LARGE,
    grid_numbers,
    number,
    read_count,
    read_number,
    shown,
)
from lecturekit.exercises.safety import StudentCodeError, call_with_limit
from lecturekit.exercises.safety import time_limit as _time_limit
from lecturekit.search import wavefront

__all__ = ["check_wavefront", "check_distance", "check_grid_expansions",
           "check_heuristic_admissible_on_grid"]


# ---------------------------------------------------------------------- the wavefront grid
def _brushfire(grid) -> np.ndarray:
    """Numbers spreading outward from the obstacles (obstacles 1): the board's slip (G8)."""
    occ = grid.occupancy
    out = np.where(occ, 1, 0).astype(int)
    q = deque()
    for cell in grid.free_cells:
        r, c = cell
        near = False
        steps = [(-1, 0), (0, 1), (1, 0), (0, -1)]
        if grid.connectivity == 8:
            steps += [(-1, 1), (1, 1), (1, -1), (-1, -1)]
        for dr, dc in steps:
            rr, cc = r + dr, c + dc
            if 0 <= rr < occ.shape[0] and 0 <= cc < occ.shape[1] and occ[rr, cc]:
                near = True
        if near:
            out[cell] = 2
            q.append(cell)
    while q:
        u = q.popleft()
        for v, _ in grid.neighbors(u):
            if out[v] == 0:
                out[v] = out[u] + 1
                q.append(v)
    return out


@checker
def check_wavefront(grid, goal, answer, start=None, *, exercise: str = "wavefront numbers"):
    """Check a numbered wavefront grid: obstacles 1, the goal 2, +1 per ring outward from the goal.

    Cells the wave cannot reach are 0.  ``start`` (default ``grid.start``)
    is only used to recognise a wave started at the wrong end.
    """
    goal = grid.require_free(goal, "goal")
    want = wavefront(grid, goal, goal).numbers
    if is_unanswered(answer):
        return not_answered(exercise, "Give the numbered grid as a list of rows.")
    got, fb = grid_numbers(grid, answer, exercise)
    if fb is not None:
        return fb
    if np.array_equal(got, want):
        return correct(exercise, "correct: this is the wavefront numbering.")
    occ = grid.occupancy
    bad_obst = [tuple(map(int, rc)) for rc in zip(*np.nonzero(occ & (got != 1)))]
    if bad_obst:
        return wrong(exercise, f"cell {bad_obst[0]} is an obstacle: in the lecture's numbering "
                               "obstacles are marked 1.")
    if np.array_equal(got, _brushfire(grid)):
        return wrong(exercise, "you numbered outward from the obstacles. That is the brushfire "
                               "algorithm (distance to the nearest obstacle), and it is the slip "
                               "on the board too. The wavefront planner starts its wave at the "
                               "goal.")
    start = grid.start if start is None else grid.require_free(start, "start")
    if start is not None and start != goal and np.array_equal(got, wavefront(grid, start, start).numbers):
        return wrong(exercise, "you started the wave at the start cell. The wavefront planner "
                               "starts it at the goal, so that from any cell the robot can walk "
                               "down the numbers to the goal.")
    other = grid.with_connectivity(12 - grid.connectivity)
    if np.array_equal(got, wavefront(other, goal, goal).numbers):
        if grid.connectivity == 4:
            return wrong(exercise, "you let the wave step diagonally. This grid is 4-connected: a "
                                   "cell's neighbours are only north, east, south and west.")
        return wrong(exercise, "you let the wave step only north, east, south and west. This grid "
                               "is 8-connected: diagonal neighbours are one ring further too.")
    free = ~occ
    reach = free & (want > 0)
    diff = got[reach] - want[reach]
    if diff.size and np.all(diff == diff[0]) and diff[0] != 0:
        return wrong(exercise, "every free cell is off by the same amount: you started the goal at "
                               "a different number. In the lecture's convention obstacles are 1 "
                               "and the goal gets the next number.")
    for (r, c), w in np.ndenumerate(want):
        if got[r, c] == w:
            continue
        cell = (r, c)
        if w == 0:
            return wrong(exercise, f"cell {cell}: the wave can never reach it (it is walled off), "
                                   "so it keeps 0.")
        if cell == goal:
            return wrong(exercise, f"cell {cell} is the goal: the wave starts there, with the "
                                   "number right after the obstacles' 1.")
        if got[r, c] == 0:
            return wrong(exercise, f"cell {cell} is left at 0, but the wave reaches it.")
        return wrong(exercise, f"cell {cell} differs. A cell's number is one more than the "
                               "smallest number among its neighbours (the ring the wave reached "
                               "just before).")
    return wrong(exercise, "some cell differs")  # pragma: no cover


# ---------------------------------------------------------------------- distances
@checker
def check_distance(p, q, answer, metric: str = "manhattan", *, exercise: str | None = None):
    """Check the Manhattan or Euclidean distance between two points ``p`` and ``q`` (integer coordinates).

    The right value comes from the grid heuristics of :class:`~lecturekit.GridMap`.
    Answers within 0.01 of it are accepted (so 3.61 for √13).
    """
    from lecturekit.grids import GridMap

    if metric not in ("manhattan", "euclidean"):
        raise InvalidInputError(f"metric must be 'manhattan' or 'euclidean', got {shown(metric)}")
    exercise = exercise or f"{metric} distance"
    (pr, pc), (qr, qc) = (int(p[0]), int(p[1])), (int(q[0]), int(q[1]))
    lo_r, lo_c = min(pr, qr), min(pc, qc)
    rows, cols = abs(pr - qr) + 1, abs(pc - qc) + 1
    grid = GridMap(np.zeros((rows, cols), dtype=bool))

    def dist(kind):
        h = grid.heuristic_function((qr - lo_r, qc - lo_c), kind)
        return float(h(grid.index((pr - lo_r, pc - lo_c))))

    if is_unanswered(answer):
        return not_answered(exercise, "Give the distance as a number.")
    v = number(answer)
    if v is MISSING or math.isinf(v):
        return invalid(exercise, f"give the distance as one number (an int or a float); got {shown(answer)}")
    want = dist(metric)
    tol = 0.01
    if abs(v - want) <= tol:
        return correct(exercise, "correct.")
    man, euc, cheb = dist("manhattan"), dist("euclidean"), dist("chebyshev")
    if metric == "manhattan" and abs(v - euc) <= tol:
        return wrong(exercise, "that is the straight-line (Euclidean) distance. The Manhattan "
                               "distance follows the grid: add the steps along each axis.")
    if metric == "euclidean" and abs(v - man) <= tol:
        return wrong(exercise, "that is the Manhattan distance (the steps along each axis added). "
                               "The Euclidean distance is the straight line: the square root of "
                               "the sum of the squared differences.")
    if metric == "euclidean" and abs(v - euc ** 2) <= tol:
        return wrong(exercise, "you forgot the square root: that is the squared distance.")
    if abs(v - cheb) <= tol and cheb != want:
        return wrong(exercise, "that is the larger of the two coordinate differences (the "
                               "Chebyshev distance); the "
                               + ("Manhattan distance adds both." if metric == "manhattan"
                                  else "Euclidean distance combines both by Pythagoras."))
    if v < 0:
        return wrong(exercise, "a distance is never negative: use the absolute differences.")
    return wrong(exercise, "not this value; "
                 + ("add |p1 - q1| and |p2 - q2|." if metric == "manhattan"
                    else "take √((p1 - q1)² + (p2 - q2)²)."))



# ---------------------------------------------------------------------- expansions
@checker
def check_grid_expansions(grid, start, goal, answer, heuristic="default", *,
                          exercise: str = "expansions") -> Feedback:
    """Check how many cells A* (``heuristic="zero"``: Dijkstra) expands, the goal included.

    The answer is a whole number ≥ 0 (an int, ``7.0``, ``"7"`` or a numpy int).
    """
    from lecturekit.search import astar, dijkstra

    result = astar(grid, start, goal, heuristic=heuristic)
    n = result.expansions
    if is_unanswered(answer):
        return not_answered(exercise, "Give the number of expanded cells (an int).")
    value, why = read_count(answer)
    if value is None:
        if read_number(answer)[0] is None and "is not a number" in why:
            return invalid(exercise, f"give one whole number (the count of expanded cells), got "
                                     f"{type(answer).__name__}; e.g. answer = r.expansions")
        if "too large" in why:
            return invalid(exercise, f"{why}; a count of expanded cells is a whole number no larger "
                                     "than the grid")
        return invalid(exercise, f"{why}; a number of cells is a whole number ≥ 0")
    if value == n:
        return correct(exercise, "correct.")
    allowed = [value]
    if heuristic not in ("zero",) and value == dijkstra(grid, start, goal).expansions:
        msg = ("that is how many cells Dijkstra expands (h = 0): the heuristic should have "
               "steered the search towards the goal.")
    elif value == len(grid):
        msg = "that is every free cell: the search stops as soon as the goal is expanded."
    elif value == len(result.path) or value == len(result.path) - 1:
        msg = ("that counts the cells on the path; the search also expands cells it later "
               "abandons (look at the blue CLOSED cells in the picture).")
    elif abs(value - n) == 1:
        # no direction: "one too many" would give the answer away
        msg = ("close, but not the count: count each cell once as it is taken off OPEN, from the "
               "start (the first) to the goal (the last, and it counts); a cell that is reached but "
               "never taken off OPEN does not count.")
    else:
        msg = "read it from the result: len(r.expanded), or r.expansions."
    return hide_secrets(wrong(exercise, msg), [n], allowed)


# ---------------------------------------------------------------------- a heuristic of one's own
def _is_library_heuristic(fn) -> bool:
    """True for one of lecturekit's own grid heuristics (the exercise is to write one)."""
    module = getattr(getattr(fn, "func", fn), "__module__", "") or ""
    return module.startswith(("lecturekit.grids", "lecturekit.search", "lecturekit.graphs"))


@checker
def check_heuristic_admissible_on_grid(grid, goal, answer, *, better_than: str | None = None,
                                       start=None, exercise: str = "admissible heuristic",
                                       time_limit: float | None = None) -> Feedback:
    """Check a student's heuristic ``h(cell)`` for ``grid``: a function of a (row, col) cell.

    It must never overestimate the cheapest cost to ``goal``
    (:func:`~lecturekit.search.check_heuristic`).  With ``better_than`` (a
    heuristic name) and ``start`` it must also make A* expand fewer cells than
    that one; the feedback then never quotes that heuristic's count (another
    exercise may ask for it).  A heuristic's *name* (``"octile"``) is not an
    answer: the exercise asks for a function written by the student.

    The function is called once per free cell, all calls together under
    ``time_limit`` seconds (default
    :data:`lecturekit.exercises.safety.DEFAULT_SECONDS`): one that loops
    forever, raises or returns something that is not a number ≥ 0 gets
    feedback that says so (and the line of the student's code), never an
    exception or a hung kernel.
    """
    from lecturekit.errors import HeuristicError
    from lecturekit.search import astar, check_heuristic

    seconds = _time_limit(time_limit)
    if is_unanswered(answer):
        return not_answered(exercise, "Give a function h(cell) -> number: def h(cell): ...; answer = h")
    if isinstance(answer, str):
        return invalid(exercise, f"{shown(answer)} is the name of a heuristic, not a function: write "
                                 "your own, def h(cell): r, c = cell; ...; answer = h")
    if not callable(answer) or isinstance(answer, type):
        return invalid(exercise, f"give a function of a cell, def h(cell): r, c = cell; ...; "
                                 f"answer = h (got a {type(answer).__name__})")
    if _is_library_heuristic(answer):
        return invalid(exercise, "that function is lecturekit's own; write the heuristic yourself, "
                                 "def h(cell): ...")
    cells = grid.free_cells
    try:
        values = call_with_limit(_evaluate_each, answer, cells, seconds=seconds)
    except StudentCodeError as err:
        return invalid(exercise, f"{err}. Your heuristic is called with one (row, col) tuple "
                                 "and must return a number ≥ 0.")
    heuristic = {}
    for cell, value in zip(cells, values):
        h, why = read_number(value)
        if h is None or not math.isfinite(h) or h < 0:
            what = ("too large to compute with" if why == TOO_LARGE else
                    "negative" if h is not None and h < 0 else
                    "not finite" if h is not None else why)
            return invalid(exercise, f"your heuristic returned {shown(value)} for the cell "
                                     f"{cell} ({what}); h must return a finite number ≥ 0 "
                                     "for every cell")
        heuristic[cell] = h
    try:
        report = check_heuristic(grid, goal, heuristic)
    except HeuristicError as err:
        return invalid(exercise, str(err))
    if report.overestimates:
        cell, h, true = report.overestimates[0]
        manhattan = all(
            abs(report.h[c] - (abs(c[0] - goal[0]) + abs(c[1] - goal[1]))) < 1e-9 for c in report.h)
        if manhattan and grid.connectivity == 8:
            return wrong(exercise, "this is the Manhattan distance, which overestimates once diagonal "
                                   f"moves are allowed: at {cell} it says {num(h)}, but the cheapest "
                                   f"way to the goal costs {num(true)}. One diagonal step (√2) covers "
                                   "a row and a column, which Manhattan counts as 2.")
        return wrong(exercise, f"not admissible: at {cell} h = {num(h)}, but the cheapest way to the "
                               f"goal costs only {num(true)}; A* may then return a longer path.")
    if better_than is not None and start is not None:
        mine = astar(grid, start, goal, heuristic=heuristic).expansions
        theirs = astar(grid, start, goal, heuristic=better_than).expansions
        if mine >= theirs:
            return wrong(exercise, f"admissible, but A* expands at least as many cells with it as "
                                   f"with {better_than}: make h larger where you can without ever "
                                   "exceeding the true cost.")
        return correct(exercise, f"correct: admissible, and A* expands fewer cells with it than "
                                 f"with {better_than} ({mine} with yours).")
    return correct(exercise, "correct: h never overestimates, so A* returns a cheapest path.")


def _evaluate_each(h, cells) -> list:
    """``[h(cell) for cell in cells]`` (what the time limit runs: only the student's code inside)."""
    return [h(cell) for cell in cells]
