"""Seeded benchmark maps and the checks every returned path must pass.

Nothing here uses lecturekit: the reference fewest-moves search and the path
check are written out independently, so a bug in the library cannot hide
itself from the benchmark that measures it.

Move rules (the same as lecturekit's): 4-connected side moves cost 1;
8-connected diagonal moves cost √2 and need both side cells they pass
between to be free (no corner cutting).
"""

from __future__ import annotations

import gc
import math
import random
import statistics
import time
from collections import deque
from dataclasses import dataclass

import numpy as np

SQRT2 = math.sqrt(2.0)
DENSITY = 0.25
TOLERANCE = 1e-9

#: the map families: name -> (what it is, how it is made, its first seed)
FAMILIES = {
    "random25": ("uniform random, 25 % obstacles", "random", 0.25, 0),
    "random10": ("uniform random, 10 % obstacles", "random", 0.10, 1000),
    "random25b": ("uniform random, 25 % obstacles, other seeds", "random", 0.25, 2000),
    "random35": ("uniform random, 35 % obstacles", "random", 0.35, 3000),
    "maze": ("a maze: corridors one cell wide (recursive backtracker)", "maze", None, 4000),
    "rooms": ("rooms and doors: 25-cell rooms, walls one cell thick, a door 2-3 cells wide "
              "in each", "rooms", None, 5000),
}


class WrongPath(AssertionError):
    """A planner returned a path that is not a real, free, optimal path."""


@dataclass
class Scenario:
    """A square map of one family, start and goal in opposite corners."""

    size: int
    seed: int  # the seed actually used (the first one whose map was connected)
    tries: int  # how many seeds were tried
    occupancy: np.ndarray  # True = obstacle
    start: tuple[int, int]
    goal: tuple[int, int]
    moves4: int  # fewest side moves start -> goal (the independent reference)
    family: str = "random25"

    @property
    def label(self) -> str:
        return f"{self.size}x{self.size}"


def make_family(family: str, size: int, seed: int | None = None) -> Scenario:
    """The scenario of ``family`` (see :data:`FAMILIES`) on a ``size`` square map."""
    _, kind, density, first_seed = FAMILIES[family]
    seed = first_seed if seed is None else seed
    if kind == "random":
        sc = make_scenario(size, seed, density)
    else:
        occ, goal = (maze if kind == "maze" else rooms)(size, seed)
        moves = fewest_moves(occ, 4, (0, 0), goal)
        if moves is None:
            raise RuntimeError(f"the {family} map {size}x{size} (seed {seed}) is not connected")
        sc = Scenario(size, seed, 1, occ, (0, 0), goal, moves)
    sc.family = family
    return sc


def maze(size: int, seed: int) -> tuple[np.ndarray, tuple[int, int]]:
    """A perfect maze (one way between any two places), corridors and walls one cell wide.

    Recursive backtracking, seeded: the maze's cells are the cells with both
    coordinates even; a walk from (0, 0) knocks down the wall to a random
    unvisited neighbour cell, and backs up when there is none.  An even
    ``size`` leaves its last row and column as wall; the goal is the far
    corner cell of the maze.
    """
    m = size if size % 2 else size - 1
    cells = (m + 1) // 2
    occ = np.ones((size, size), dtype=bool)
    free = occ.tolist()  # (a list of lists is quicker to poke in a Python loop)
    seen = [[False] * cells for _ in range(cells)]
    rng = random.Random(seed)
    seen[0][0] = True
    free[0][0] = False
    stack = [(0, 0)]
    while stack:
        r, c = stack[-1]
        nbrs = [(r + dr, c + dc) for dr, dc in ((0, 1), (1, 0), (0, -1), (-1, 0))
                if 0 <= r + dr < cells and 0 <= c + dc < cells and not seen[r + dr][c + dc]]
        if not nbrs:
            stack.pop()
            continue
        nr, nc = rng.choice(nbrs)
        seen[nr][nc] = True
        free[2 * nr][2 * nc] = False
        free[r + nr][c + nc] = False  # the wall between the two cells
        stack.append((nr, nc))
    return np.array(free, dtype=bool), (m - 1, m - 1)


def rooms(size: int, seed: int) -> tuple[np.ndarray, tuple[int, int]]:
    """Square rooms (25 cells a side; on a small map a quarter of it, at least 5) with
    walls one cell thick, and a door 2 or 3 cells wide at a random place in every
    wall between two rooms.  Seeded; start and goal are in the corner rooms."""
    rng = np.random.default_rng(seed)
    side = min(25, max(5, size // 4))
    lines = list(range(side, size - 1, side))  # wall rows and columns
    occ = np.zeros((size, size), dtype=bool)
    for p in lines:
        occ[p, :] = True
        occ[:, p] = True
    spans = list(zip([0] + [p + 1 for p in lines], lines + [size]))  # the rooms' extents
    for p in lines:
        for a, b in spans:
            for horizontal in (True, False):
                width = int(rng.integers(2, 4))
                lo = int(rng.integers(a, max(a + 1, b - width + 1)))
                if horizontal:
                    occ[p, lo:min(b, lo + width)] = False
                else:
                    occ[lo:min(b, lo + width), p] = False
    return occ, (size - 1, size - 1)


def make_scenario(size: int, seed: int, density: float = DENSITY) -> Scenario:
    """The first map, from ``seed`` upwards, whose corners are connected.

    Start ``(0, 0)`` and goal ``(size-1, size-1)`` are kept free.  A map on
    which they are not connected is thrown away and the next seed is tried.
    (Without corner cutting a diagonal move needs both side cells free, so
    4- and 8-connected maps have the same connected regions: one check serves
    both.)
    """
    start, goal = (0, 0), (size - 1, size - 1)
    for k in range(1000):
        rng = np.random.default_rng(seed + k)
        occ = rng.random((size, size)) < density
        occ[start] = occ[goal] = False
        moves = fewest_moves(occ, 4, start, goal)
        if moves is not None:
            return Scenario(size, seed + k, k + 1, occ, start, goal, moves)
    raise RuntimeError(f"no connected {size}x{size} map in 1000 seeds from {seed}")


def fewest_moves(occ: np.ndarray, connectivity: int, start, goal) -> int | None:
    """Breadth-first search on a padded flat array: the fewest moves, or None."""
    rows, cols = occ.shape
    w = cols + 2
    padded = np.zeros((rows + 2, w), dtype=np.uint8)
    padded[1:-1, 1:-1] = ~occ
    free = padded.ravel().tolist()
    steps = [(-w, ()), (1, ()), (w, ()), (-1, ())]
    if connectivity == 8:
        steps += [(-w + 1, (-w, 1)), (w + 1, (w, 1)), (w - 1, (w, -1)), (-w - 1, (-w, -1))]
    s = (start[0] + 1) * w + start[1] + 1
    t = (goal[0] + 1) * w + goal[1] + 1
    dist = {s: 0}
    queue = deque([s])
    while queue:
        u = queue.popleft()
        if u == t:
            return dist[u]
        for d, sides in steps:
            v = u + d
            if free[v] and v not in dist and all(free[u + a] for a in sides):
                dist[v] = dist[u] + 1
                queue.append(v)
    return None


def path_cost(occ: np.ndarray, connectivity: int, path, start, goal, who: str) -> float:
    """Check ``path`` cell by cell and return its cost; raise :class:`WrongPath` if it is not real."""
    rows, cols = occ.shape
    cells = [(int(r), int(c)) for r, c in path]
    if not cells:
        raise WrongPath(f"{who}: no path returned, but the goal is reachable")
    if cells[0] != tuple(start) or cells[-1] != tuple(goal):
        raise WrongPath(f"{who}: path runs {cells[0]} -> {cells[-1]}, not {start} -> {goal}")
    cost = 0.0
    for k, (r, c) in enumerate(cells):
        if not (0 <= r < rows and 0 <= c < cols) or occ[r, c]:
            raise WrongPath(f"{who}: step {k} enters {(r, c)}, which is off the map or an obstacle")
        if k == 0:
            continue
        pr, pc = cells[k - 1]
        dr, dc = r - pr, c - pc
        if abs(dr) + abs(dc) == 1:
            cost += 1.0
        elif connectivity == 8 and abs(dr) == 1 and abs(dc) == 1:
            if occ[pr, c] or occ[r, pc]:
                raise WrongPath(f"{who}: step {k} {(pr, pc)} -> {(r, c)} cuts an obstacle's corner")
            cost += SQRT2
        else:
            raise WrongPath(f"{who}: step {k} {(pr, pc)} -> {(r, c)} is not a "
                            f"{connectivity}-connected move")
    return cost


def require_equal(value: float, want: float, what: str) -> None:
    if not math.isclose(value, want, rel_tol=0.0, abs_tol=TOLERANCE):
        raise WrongPath(f"{what}: {value!r} but the optimum is {want!r} (tolerance {TOLERANCE})")


#: the clock every figure is taken with: CPU time of this process, so that other
#: programs running on the machine do not inflate the figures (``--clock wall``
#: in run.py switches to ``time.perf_counter``)
CLOCK = {"clock": time.process_time}


def now() -> float:
    return CLOCK["clock"]()


def timed(fn, repeats: int, min_total: float = 0.2):
    """Median time of ``fn()`` over ``repeats`` calls, and the last call's result.

    A call faster than ``min_total / repeats`` is repeated more often (up to
    ``20 * repeats`` calls or ``min_total`` seconds) so its median is not one
    tick of the clock.  The garbage of earlier work is collected first.
    """
    (median,), (result,) = timed_in_turns([fn], repeats, min_total)
    return median, result


def timed_pair(fn_a, fn_b, repeats: int, min_total: float = 0.2):
    """:func:`timed` for two calls to compare, run in turns (a, b, a, b, ...).

    Taking turns lets a slow spell of the machine fall on both, so their
    ratio is not one run's bad luck.  Returns both medians and both results.
    """
    (t_a, t_b), (r_a, r_b) = timed_in_turns([fn_a, fn_b], repeats, min_total)
    return t_a, t_b, r_a, r_b


def timed_in_turns(fns, repeats: int, min_total: float) -> tuple[list, list]:
    """Each ``fn()`` called in turn, round after round; their medians and last results."""
    clock = CLOCK["clock"]
    gc.collect()
    times: list[list] = [[] for _ in fns]
    results: list = [None] * len(fns)
    spent = 0.0  # per function, on average
    rounds = 0
    while rounds < max(1, repeats) or (spent < min_total and rounds < 20 * max(1, repeats)):
        for k, fn in enumerate(fns):
            results[k] = None  # (the last result is not kept alive while the next call runs)
            t0 = clock()
            results[k] = fn()
            times[k].append(clock() - t0)
            spent += times[k][-1] / len(fns)
        rounds += 1
    return [statistics.median(t) for t in times], results
