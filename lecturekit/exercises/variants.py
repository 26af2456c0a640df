"""Per-student variants: each exercise's data (weights, heuristic values, obstacles, θ0/θf/tf) from a seed.

``variant(student_id)`` gives a :class:`Variant` with one method per
exercise; each returns the data that exercise works on, and the checkers
grade that data (they work the answer out from it with the library), so two
students get different numbers and the same checker is right for both::

    from lecturekit.exercises import variant
    v = variant()                         # LECTUREKIT_STUDENT, else JUPYTERHUB_USER, else the default
    ex = v.dijkstra_graph()               # exercises 02.1-02.3: A..F with one edge changed
    print(ex.note)                        # "B-D costs 1 instead of 3"
    t2 = dijkstra_table(ex.graph, ex.start, goal=ex.goal)
    check_boxed(t2, ex.boxed_row, answer)

* **The seed** is the SHA-256 of the student id (stripped, case-folded), so
  the same id gives the same variant on every machine and Python version
  (no :mod:`random`, no numpy generator: every pick is derived from the hash).
  Each exercise draws from its own stream, so adding an exercise never
  changes another's data.
* **No id** (neither argument nor environment) gives the *default variant*:
  the numbers the notebooks have always used for their exercises (B-D = 1,
  C-G = 7, 30° → −15° in 3 s, ...), so the committed notebooks and
  their checked outputs stay as they are.  Where those numbers were already
  on screen before the exercise (notebook 04's h(J) = 4 gave the lecture's
  own f(N) = 14 and path A-E-I-J-N; notebook 05's map was the one its table
  counts), the default is a changed edge (I-J = 5) or a map of its own.
  The lecture's own worked examples stay in :mod:`lecturekit.examples` and
  are never an exercise's data.
* **Grading**: nbgrader runs a submission with ``LECTUREKIT_STUDENT`` set to
  the submitting student's id (the shipped ``nbgrader_config.py`` does this),
  so the autograder grades the variant that student saw.
* ``python -m lecturekit.answers --student ID`` prints the answer key of a
  student's variant.

>>> variant("ada").cubic_move() == variant("ada").cubic_move()
True
>>> variant("ada").cubic_move() != variant("grace").cubic_move()
True
>>> variant(None, environ={}).cubic_move()
Move(theta0=30, thetaf=-15, tf=3)
"""

from __future__ import annotations

import hashlib
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np

from lecturekit import examples
from lecturekit._format import number as num
from lecturekit.graphs import Graph
from lecturekit.grids import GridMap

__all__ = ["variant", "Variant", "student_id", "ENVIRONMENT", "Move", "MoveAt", "ViaPoints", "Points",
           "GraphExercise", "GridExercise", "ReplanExercise", "RoadmapExercise", "WORKSPACE"]

#: The environment variables read for the student id, in this order.
ENVIRONMENT = ("LECTUREKIT_STUDENT", "JUPYTERHUB_USER")


class Move(NamedTuple):
    """A rest-to-rest joint move: ``check_cubic_coefficients(*move, answer)``."""

    theta0: float
    thetaf: float
    tf: float


class MoveAt(NamedTuple):
    """A move and a time: ``check_trajectory_values(*move_at, answer)``."""

    theta0: float
    thetaf: float
    tf: float
    t: float


class ViaPoints(NamedTuple):
    """Angles and times of a move through via points: ``check_via_velocities(*via, answer)``."""

    angles: list
    times: list


class Points(NamedTuple):
    """Two points with integer coordinates."""

    p: tuple
    q: tuple


@dataclass(frozen=True)
class GraphExercise:
    """A graph exercise: the graph (already changed), where to search, and what changed."""

    graph: Graph
    start: Any
    goal: Any
    note: str
    step: int | None = None             # the step an exercise asks about
    node: Any = None                    # the node it asks about
    heuristic: Mapping | None = None    # a heuristic table the exercise gives (else the graph's)
    boxed_row: Any = None               # notebook 02: the row whose boxed node is asked
    row: Any = None                     # notebook 02: the row to fill in


@dataclass(frozen=True)
class GridExercise:
    grid: GridMap
    start: tuple
    goal: tuple
    note: str


@dataclass(frozen=True)
class ReplanExercise:
    """A replanning exercise: ``check_replan_cost(ex.grid, ex.robot, ex.goal, ex.blocked, answer)``."""

    scenario: examples.DStarScenario
    robot: tuple
    blocked: list
    note: str

    @property
    def grid(self) -> GridMap:
        return self.scenario.grid

    @property
    def goal(self) -> tuple:
        return self.scenario.goal


@dataclass(frozen=True)
class RoadmapExercise:
    obstacles: list
    start: tuple
    goal: tuple
    note: str
    box: list | None = None
    heuristic: dict | None = None
    graph: Graph | None = field(default=None, compare=False)


#: Notebook 08's workspace (not from the lecture): four obstacles, S and G.
WORKSPACE = {
    "obstacles": [
        [(2, 1), (4, 1.5), (3, 4)],                              # A: a triangle
        [(5, 0.5), (6.5, 0.5), (6.5, 3.5), (5, 3.5)],            # B: a rectangle
        [(4.5, 4.5), (6, 4.2), (7, 5.2), (6, 6.5), (4.5, 6)],    # C: a pentagon
        [(7.5, 2), (9, 2.5), (8.5, 4.5), (7.3, 4)],              # D: a quadrilateral
    ],
    "start": (0.5, 3.0),
    "goal": (9.8, 3.2),
}

#: Notebook 05's bracket map (its worked example; the variants are drawn around it).
BRACKET = dict(rows=15, cols=25, wall_col=14, top=3, bottom=11, arm=4, start=(7, 2), goal=(7, 22))
#: The default variant of exercises 05.1 and 05.2: not notebook 05's own map, whose table
#: already shows A*'s expansions with every heuristic.
DEFAULT_BRACKET = dict(BRACKET, wall_col=13, top=2, bottom=11, arm=5, start=(9, 2), goal=(5, 22))


def student_id(student=None, environ: Mapping | None = None) -> str | None:
    """The student id: ``student`` if given, else the first of :data:`ENVIRONMENT` that is set."""
    if student is not None and str(student).strip():
        return str(student).strip()
    env = os.environ if environ is None else environ
    for name in ENVIRONMENT:
        if env.get(name, "").strip():
            return env[name].strip()
    return None


def variant(student=None, *, environ: Mapping | None = None) -> Variant:
    """The variant of ``student`` (an id: a name, a number); without one, read from the environment.

    ``LECTUREKIT_STUDENT`` is read first (the autograder sets it), then the
    JupyterHub user name ``JUPYTERHUB_USER``; with neither, the default
    variant (the notebooks' own numbers).
    """
    return Variant(student_id(student, environ))


class _Dice:
    """Deterministic picks from SHA-256: the same seed and topic give the same picks everywhere."""

    def __init__(self, seed: str, topic: str) -> None:
        self._key, self._n = f"{seed}/{topic}", 0

    def below(self, n: int) -> int:
        digest = hashlib.sha256(f"{self._key}/{self._n}".encode()).digest()
        self._n += 1
        return int.from_bytes(digest[:8], "big") % n

    def choice(self, items):
        items = list(items)
        return items[self.below(len(items))]

    def shuffled(self, items) -> list:
        items = list(items)
        for i in range(len(items) - 1, 0, -1):
            j = self.below(i + 1)
            items[i], items[j] = items[j], items[i]
        return items

    def first(self, candidates, ok):
        """The first candidate, in a seeded order, for which ``ok(candidate)`` is truthy."""
        for c in self.shuffled(candidates):
            if ok(c):
                return c
        raise RuntimeError("no candidate fits")  # pragma: no cover - the candidate lists are checked


def _edge_change(graph: Graph, u, v, cost) -> Graph:
    g = graph.copy()
    g.set_cost(u, v, cost)
    return g


def _dash(u, v) -> str:
    return f"{u}-{v}"


class Variant:
    """One student's exercise data; ``student`` None is the default variant (the notebooks' numbers)."""

    def __init__(self, student: str | None = None) -> None:
        self.student = student
        self.key = None if student is None else \
            hashlib.sha256(("lecturekit/" + student.casefold()).encode()).hexdigest()

    @property
    def is_default(self) -> bool:
        return self.student is None

    def __repr__(self) -> str:
        return "Variant(default)" if self.is_default else f"Variant(student={self.student!r})"

    def __eq__(self, other) -> bool:
        return isinstance(other, Variant) and other.key == self.key

    def __hash__(self) -> int:
        return hash(self.key)

    def _dice(self, topic: str) -> _Dice:
        return _Dice(self.key, topic)

    # ------------------------------------------------------------------ notebook 00
    def first_search(self) -> GraphExercise:
        """00.1: A* on S..G (the lecture's graph, one edge changed); the answer is the path."""
        g = examples.astar_sg().graph
        if self.is_default:
            return GraphExercise(g, "S", "G", "the lecture's S to G graph")
        d = self._dice("00.1")
        u, v, w = d.choice(g.edges())
        cost = d.choice([c for c in range(1, 10) if c != w])
        return GraphExercise(_edge_change(g, u, v, cost), "S", "G",
                             f"{_dash(u, v)} costs {cost} instead of {num(w)}")

    def stepper_step(self) -> int:
        """00.2: which node Dijkstra expands at this step of the A..F run (2 to 5)."""
        return 4 if self.is_default else self._dice("00.2").choice([2, 3, 5])

    # ------------------------------------------------------------------ notebook 01
    def _sweep(self, topic: str) -> GraphExercise:
        g = examples.dijkstra_af().graph
        start = "A" if self.is_default else self._dice(topic).choice(["B", "C", "D", "E", "F"])
        return GraphExercise(g, start, None, f"the A to F graph without its costs, from {start}")

    def bfs_sweep(self) -> GraphExercise:
        """01.1: the BFS order of the whole A..F graph from ``start``."""
        return self._sweep("01.1")

    def dfs_sweep(self) -> GraphExercise:
        """01.2: the DFS order of the whole A..F graph from ``start``."""
        return self._sweep("01.2")

    def wavefront_grid(self) -> GridMap:
        """01.3: a 4 x 5 map with S and G to number as the wavefront planner does."""
        if self.is_default:
            return GridMap.from_text("S....\n.##..\n...#.\n...#G")
        d = self._dice("01.3")

        def make(choice):
            corners, walls = choice
            rows = [["."] * 5 for _ in range(4)]
            for r, c in walls:
                rows[r][c] = "#"
            (sr, sc), (gr, gc) = corners
            rows[sr][sc], rows[gr][gc] = "S", "G"
            return GridMap.from_text("\n".join("".join(r) for r in rows))

        def ok(choice):
            from lecturekit.search import wavefront

            grid = make(choice)
            return bool(np.all(wavefront(grid, grid.goal, grid.goal).numbers[~grid.occupancy] > 0))

        inner = [(r, c) for r in range(4) for c in range(5) if (r, c) not in
                 ((0, 0), (0, 4), (3, 0), (3, 4))]
        corners = [((0, 0), (3, 4)), ((3, 0), (0, 4)), ((0, 4), (3, 0)), ((3, 4), (0, 0))]
        picks = [(corners[d.below(4)], sorted(d.shuffled(inner)[:3 + d.below(3)])) for _ in range(40)]
        return make(d.first(picks, ok))

    def distance_points(self) -> Points:
        """01.4: two points whose Euclidean distance is asked (it is never a whole number)."""
        if self.is_default:
            return Points((2, 1), (7, 3))
        d = self._dice("01.4")
        p = (d.below(6), d.below(6))
        dx, dy = d.first([(x, y) for x in range(1, 8) for y in range(1, 6)],
                         lambda s: not math.isqrt(s[0] ** 2 + s[1] ** 2) ** 2 == s[0] ** 2 + s[1] ** 2)
        return Points(p, (p[0] + dx, p[1] + dy))

    # ------------------------------------------------------------------ notebook 02
    def dijkstra_graph(self) -> GraphExercise:
        """02.1-02.3: A..F with one edge changed: the node boxed in ``boxed_row``, ``row``, the path."""
        from lecturekit.search import dijkstra_table

        g = examples.dijkstra_af().graph
        lecture = {r.expanded: r for r in dijkstra_table(g, "A", goal="F").rows}

        def table(change):
            return dijkstra_table(_edge_change(g, *change), "A", goal="F")

        def ok(change):
            rows = {r.expanded: r for r in table(change).rows}
            return ("B" in rows and "C" in rows and rows["C"].boxed is not None
                    and not rows["C"].tie_with and rows["B"].values != lecture["B"].values)

        if self.is_default:
            change = ("B", "D", 1)
        else:
            d = self._dice("02")
            change = d.first([(u, v, c) for u, v, w in g.edges() for c in range(1, 9) if c != w], ok)
        u, v, cost = change
        return GraphExercise(_edge_change(g, *change), "A", "F",
                             f"{_dash(u, v)} costs {cost} instead of {num(g.cost(u, v))}",
                             boxed_row="C", row="B")

    # ------------------------------------------------------------------ notebook 03
    def astar_sg_graph(self) -> GraphExercise:
        """03.1-03.2: S..G, h(D) = 2, one edge changed: f(``node``) after ``step``, the next node."""
        from lecturekit.search import astar

        g = examples.astar_sg(admissible=True).graph

        def f_after(graph):
            r = astar(graph, "S", "G", trace=True)
            if r.trace.n_steps <= 3:
                return None
            entry = {e.node: e for e in r.trace.state_at(3).open}.get("G")
            return None if entry is None else entry.f

        if self.is_default:
            change = ("C", "G", 7)
        else:
            old = f_after(g)
            change = self._dice("03.1").first(
                [(u, v, c) for u, v, w in g.edges() if "G" in (u, v) or "C" in (u, v)
                 for c in range(1, 11) if c != w],
                lambda ch: f_after(_edge_change(g, *ch)) not in (None, old))
        u, v, cost = change
        return GraphExercise(_edge_change(g, *change), "S", "G",
                             f"h(D) = 2, and {_dash(u, v)} costs {cost} instead of {num(g.cost(u, v))}",
                             step=3, node="G")

    def proposed_heuristic(self) -> GraphExercise:
        """03.3: a heuristic someone proposes for the lecture's S..G graph; which nodes overestimate."""
        from lecturekit.search import check_heuristic, dijkstra

        g = examples.astar_sg().graph
        if self.is_default:
            h = {"S": 6, "A": 5, "B": 6, "C": 5, "D": 1, "G": 0}
        else:
            true = dijkstra(g, "G").g
            d = self._dice("03.3")

            def make(seed):
                dd = _Dice(self.key, f"03.3/{seed}")
                return {n: (0 if n == "G" else max(0, int(true[n]) + dd.choice([-2, -1, 0, 1, 2])))
                        for n in g.nodes}

            def ok(h):
                over = {n for n, *_ in check_heuristic(g, "G", h).overestimates}
                return 1 <= len(over) <= 3 and over != {"D"}

            h = d.first([make(k) for k in range(30)], ok)
        return GraphExercise(g, "S", "G", "a proposed heuristic for the lecture's S to G graph",
                             heuristic=h)

    def af_f_value(self) -> GraphExercise:
        """03.4: A* on A..F with h = the number of edges to F; f(``node``) after ``step``."""
        from lecturekit.search import astar, bfs

        g = examples.dijkstra_af().graph
        h = {n: len(bfs(g, n, "F").path) - 1 for n in g.nodes}
        if self.is_default:
            step, node = 3, "D"
        else:
            r = astar(g, "A", "F", heuristic=h, trace=True)

            def updated(sn):
                s, n = sn
                reached = [ev for k in range(s + 1) for ev in r.trace.step_events(k)
                           if ev.node == n and ev.kind in ("push", "update", "reopen")]
                return len(reached) >= (2 if n != "F" else 1)

            step, node = self._dice("03.4").first(
                [(s, n) for s in range(2, r.trace.n_steps + 1) for n in g.nodes
                 if n != "A" and (s, n) != (3, "D")], updated)
        return GraphExercise(g, "A", "F", "A to F with h = the number of edges to F",
                             step=step, node=node, heuristic=h)

    # ------------------------------------------------------------------ notebook 04
    def astar_an_graph(self) -> GraphExercise:
        """04.1-04.3: A..N with one change; the node after step 3, f(N) after step 5, the path."""
        from lecturekit.search import astar, check_heuristic

        g = examples.astar_an().graph
        if self.is_default:  # the lecture's f(N) = 14 and A-E-I-J-N are on screen: not those
            return GraphExercise(_edge_change(g, "I", "J", 5), "A", "N", "I-J costs 5 instead of 3",
                                 step=5, node="N")
        lecture = astar(g, "A", "N")

        def ok(change):
            c = _edge_change(g, *change)
            if not check_heuristic(c, "N").admissible:
                return False
            r = astar(c, "A", "N", trace=True)
            reached = any(ev.node == "N" for k in range(min(5, r.trace.n_steps) + 1)
                          for ev in r.trace.step_events(k))
            return (r.trace.n_steps >= 5 and reached
                    and (r.path != lecture.path or r.cost != lecture.cost))

        u, v, cost = self._dice("04").first(
            [(u, v, w + dw) for u, v, w in g.edges() for dw in (-2, -1, 1, 2, 3) if w + dw >= 1], ok)
        return GraphExercise(_edge_change(g, u, v, cost), "A", "N",
                             f"{_dash(u, v)} costs {num(cost)} instead of {num(g.cost(u, v))}",
                             step=5, node="N")

    # ------------------------------------------------------------------ notebook 05
    def bracket_map(self) -> GridExercise:
        """05.1-05.2: an 8-connected map with a bracket-shaped wall; count A*'s work, beat Euclidean."""
        if self.is_default:
            return _bracket(**DEFAULT_BRACKET)
        from lecturekit.search import astar

        default = _bracket(**BRACKET)
        seen = astar(default.grid, default.start, default.goal, heuristic="euclidean").expansions

        def ok(params):
            ex = _bracket(**params)
            eu = astar(ex.grid, ex.start, ex.goal, heuristic="euclidean").expansions
            octile = astar(ex.grid, ex.start, ex.goal, heuristic="octile").expansions
            return eu != seen and octile < eu

        d = self._dice("05")
        picks = [dict(BRACKET, wall_col=12 + d.below(5), top=2 + d.below(3), bottom=10 + d.below(3),
                      arm=3 + d.below(3), start=(5 + d.below(5), 2), goal=(4 + d.below(7), 20 + d.below(4)))
                 for _ in range(20)]
        return _bracket(**d.first(picks, ok))

    def empty_grid(self) -> GridExercise:
        """05.3: an empty n x n 4-connected grid, corner to corner; how many cells A* (Manhattan) expands."""
        n = 50 if self.is_default else self._dice("05.3").choice([k for k in range(20, 61) if k != 50])
        return GridExercise(GridMap(np.zeros((n, n), dtype=bool)), (0, 0), (n - 1, n - 1),
                            f"an empty {n} x {n} grid, 4-connected, from (0, 0) to ({n - 1}, {n - 1})")

    # ------------------------------------------------------------------ notebook 06
    def _wall(self) -> list:
        if self.is_default:
            return [(0, 5), (1, 5), (2, 5), (3, 5)]
        sc = examples.dstar_grid()
        robot = (1, 2)

        def ok(wall):
            from lecturekit.search import astar

            if not all(sc.grid.is_free(c) for c in wall) or robot in wall or sc.goal in wall:
                return False
            after = sc.grid.copy()
            after.set_blocked(wall)
            return astar(after, robot, sc.goal).found and _raises(_scenario(wall))

        walls = [[(r, col) for r in range(a, b + 1)] for col in (3, 5) for a in (0, 1) for b in (1, 2, 3)
                 if a <= 1 <= b]
        return self._dice("06").first(walls, ok)

    def replan_practice(self) -> ReplanExercise:
        """06.1-06.2: the robot at (1, 2) senses a wall; the new cost, and D*'s first RAISE state."""
        wall = self._wall()
        return ReplanExercise(_scenario(wall), (1, 2), wall,
                              f"the robot at (1, 2) senses the wall {', '.join(map(str, wall))}")

    def replan_cut_off(self) -> ReplanExercise:
        """06.3: the same wall and one more cell; the replanned cost (math.inf if the goal is cut off)."""
        from lecturekit.search import astar

        wall = self._wall()
        sc = examples.dstar_grid()
        if self.is_default:
            extra = (4, 4)
        else:
            d = self._dice("06.3")
            known = sc.grid.copy()
            known.set_blocked(wall)
            base = astar(known, (1, 2), sc.goal).cost

            def kind(cell):  # "cut": the goal cut off; "longer": a longer way round; None: no change
                if not known.is_free(cell) or cell in ((1, 2), sc.goal):
                    return None
                after = known.copy()
                after.set_blocked([cell])
                cost = astar(after, (1, 2), sc.goal).cost
                return "cut" if math.isinf(cost) else "longer" if cost > base + 1e-9 else None

            cells = {c: kind(c) for c in ((r, col) for r in range(5) for col in range(8))}
            kinds = [k for k in d.shuffled(["cut", "longer"]) if k in cells.values()]
            extra = d.choice(sorted(c for c, k in cells.items() if k == kinds[0]))
        blocked = [*wall, extra]
        return ReplanExercise(_scenario(blocked), (1, 2), blocked,
                              f"the robot at (1, 2) senses the wall {', '.join(map(str, wall))} "
                              f"and also the cell {extra}")

    # ------------------------------------------------------------------ notebook 07
    def cubic_time(self) -> MoveAt:
        """07.1: θ, θ̇, θ̈ of a rest-to-rest move at time ``t``.

        Never the lecture's move 20° → 68° in 4 s: notebook 07 tabulates that one
        every half second and its explorer starts on it (so the default is not the
        old t = 3 s of that move either).
        """
        if self.is_default:
            return MoveAt(10, 55, 3, 1)
        d = self._dice("07.1")
        theta0 = d.choice(range(-30, 45, 5))
        delta = d.choice([k for k in range(-60, 65, 5) if abs(k) >= 20])
        tf = d.choice([2, 3, 5, 6])
        t = d.choice([x for x in (0.5, 1, 1.5, 2.5, 3, 4, 5) if x < tf])
        return MoveAt(theta0, theta0 + delta, tf, t)

    def cubic_move(self) -> Move:
        """07.2-07.3: a rest-to-rest move; its coefficients and its peak velocity."""
        if self.is_default:
            return Move(30, -15, 3)
        d = self._dice("07.2")
        theta0 = d.choice(range(-40, 65, 5))
        delta = d.choice([k for k in range(-80, 85, 5) if abs(k) >= 25])
        tf = d.choice([2, 2.5, 3, 5, 6])
        return Move(theta0, theta0 + delta, tf)

    def via_points(self) -> ViaPoints:
        """07.4: a move through two via points; the heuristic's velocities at them."""
        if self.is_default:
            return ViaPoints([10, 40, 100, 90], [0, 1, 3, 4])
        d = self._dice("07.4")
        a0 = d.choice(range(0, 35, 5))
        steps = [d.choice(range(15, 45, 5)), d.choice([k for k in range(-30, 70, 10) if k]),
                 d.choice([k for k in range(-20, 25, 5) if k])]
        gaps = [d.choice([1, 1.5, 2]) for _ in range(3)]
        angles = [a0, a0 + steps[0], a0 + steps[0] + steps[1], a0 + sum(steps)]
        times = [0, gaps[0], gaps[0] + gaps[1], sum(gaps)]
        return ViaPoints(angles, times)

    # ------------------------------------------------------------------ notebook 08
    def roadmap_box(self) -> RoadmapExercise:
        """08.2: a box put down across the shortest route; the new shortest path."""
        from lecturekit.roadmap import visibility_graph
        from lecturekit.search import astar

        obstacles, start, goal = WORKSPACE["obstacles"], WORKSPACE["start"], WORKSPACE["goal"]
        if self.is_default:
            box = [(7, 3.9), (8, 3.9), (8, 4.9), (7, 4.9)]
        else:
            g = visibility_graph(obstacles, start, goal)
            route = [g.positions[n] for n in astar(g, "S", "G").path]

            def ok(corner):
                x, y, size = corner
                centre = (x + size / 2, y + size / 2)
                if min(_gap(centre, a, b) for a, b in zip(route, route[1:])) > size:
                    return False  # far from the route: it cannot block it
                box = _box(*corner)
                if not _box_is_clear(box, obstacles, start, goal) or not _blocks(box, route):
                    return False
                return astar(visibility_graph(obstacles + [box], start, goal), "S", "G").found

            corners = [(x / 4, y / 4, size) for x in range(2, 38) for y in range(0, 26)
                       for size in (0.6, 0.8, 1.0)]
            box = _box(*self._dice("08.2").first(corners, ok))
        return RoadmapExercise(obstacles + [box], start, goal,
                               f"a box with corners {', '.join(map(str, box))} (obstacle E)", box=box)

    def roadmap_heuristic(self) -> RoadmapExercise:
        """08.3: k x the Manhattan distance to G on notebook 08's graph; which nodes overestimate."""
        from lecturekit.roadmap import visibility_graph
        from lecturekit.search import check_heuristic

        obstacles, start, goal = WORKSPACE["obstacles"], WORKSPACE["start"], WORKSPACE["goal"]
        g = visibility_graph(obstacles, start, goal)

        def table(k):
            return {n: k * (abs(x - goal[0]) + abs(y - goal[1])) for n, (x, y) in g.positions.items()}

        if self.is_default:
            k = 1
        else:
            plain = {n for n, *_ in check_heuristic(g, "G", table(1)).overestimates}

            def ok(k):
                over = {n for n, *_ in check_heuristic(g, "G", table(k)).overestimates}
                return over and over != plain and len(over) < len(g) - 1

            k = self._dice("08.3").first([0.75, 0.8, 0.85, 0.9, 0.95], ok)
        name = "the Manhattan distance to G" if k == 1 else f"{num(k)} x the Manhattan distance to G"
        return RoadmapExercise(obstacles, start, goal, name, heuristic=table(k), graph=g)


# ---------------------------------------------------------------------- builders
def _bracket(rows, cols, wall_col, top, bottom, arm, start, goal) -> GridExercise:
    """A map with a ']'-shaped wall between S and G (notebook 05's map for the default numbers)."""
    cells = [["."] * cols for _ in range(rows)]
    for r in range(top, bottom + 1):
        cells[r][wall_col] = "#"
    for c in range(wall_col - arm, wall_col + 1):
        cells[top][c] = cells[bottom][c] = "#"
    cells[start[0]][start[1]], cells[goal[0]][goal[1]] = "S", "G"
    grid = GridMap.from_text("\n".join("".join(r) for r in cells), connectivity=8)
    return GridExercise(grid, grid.start, grid.goal,
                        f"the bracket map: wall in column {wall_col}, rows {top} to {bottom}; "
                        f"S at {grid.start}, G at {grid.goal}; 8-connected")


def _scenario(blocked) -> examples.DStarScenario:
    sc = examples.dstar_grid()
    return examples.DStarScenario(grid=sc.grid, start=sc.start, goal=sc.goal,
                                  discoveries=[{"at": (1, 2), "blocked": list(blocked)}],
                                  note="practice: " + ", ".join(map(str, blocked)))


def _raises(scenario) -> bool:
    from lecturekit.search import DStar

    planner = DStar(scenario.grid, scenario.start, scenario.goal, trace=True)
    planner.plan()
    planner.move_to((1, 2))
    planner.set_blocked(scenario.discoveries[0]["blocked"])
    begin = len(planner.trace.raw)
    planner.replan()
    return any(ev.kind == "raise" for ev in planner.trace.events[begin:])


def _box(x, y, size=1.0) -> list:
    return [(x, y), (x + size, y), (x + size, y + size), (x, y + size)]


def _gap(p, a, b) -> float:
    """The distance from the point ``p`` to the segment a-b."""
    (px, py), (ax, ay), (bx, by) = p, a, b
    dx, dy = bx - ax, by - ay
    if dx == dy == 0:
        return math.hypot(px - ax, py - ay)
    t = max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)))
    return math.hypot(px - ax - t * dx, py - ay - t * dy)


def _box_is_clear(box, obstacles, start, goal, margin: float = 0.2) -> bool:
    """``box`` keeps ``margin`` away from every obstacle, S and G (a clean, separate obstacle)."""
    sides = list(zip(box, box[1:] + box[:1]))
    for poly in [*obstacles, [start], [goal]]:
        edges = list(zip(poly, poly[1:] + poly[:1]))
        if any(_gap(v, a, b) < margin for v in poly for a, b in sides) or \
                any(_gap(c, a, b) < margin for c in box for a, b in edges):
            return False
        if len(poly) > 2:
            from lecturekit.roadmap import point_in_polygon

            if point_in_polygon(box[0], poly) or point_in_polygon(poly[0], box):
                return False
    return True


def _blocks(box, route) -> bool:
    """True if the route (a list of points) crosses the box."""
    from lecturekit.roadmap import segments_cross

    sides = list(zip(box, box[1:] + box[:1]))
    return any(segments_cross(p, q, a, b) for p, q in zip(route, route[1:]) for a, b in sides)
