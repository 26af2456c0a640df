"""Replanning while the map changes: D* (Stentz 1994) and D* Lite (Koenig & Likhachev 2002).

A robot plans a path to the goal, starts to drive, and its sensors find that
some arc costs are not what the map said (a cell is blocked, or a blocked one
is free).  Both planners search **backwards, from the goal**, so every value
they keep is a cost *to the goal*; when costs change they repair only the part
of that search the change touches and read the new path off from the robot's
node.

``DStar``
    Stentz's D*.  ``h(X)`` is the cost from X to the goal ("not a heuristic"),
    ``b(X)`` the back-pointer (the next node towards the goal), ``t(X)`` the
    tag NEW, OPEN or CLOSED.  OPEN is sorted by ``k(X) = min(h_old, h_new)``:
    a state with ``k < h`` is a RAISE state (its cost went up), one with
    ``k = h`` a LOWER state.  PROCESS-STATE (:meth:`DStar.process_state`)
    and MODIFY-COST (:meth:`DStar.modify_cost`) are the paper's two
    functions.  This is the basic, unfocussed D*: the first plan is a
    Dijkstra sweep from the goal until the robot's node is CLOSED.
``DStarLite``
    Koenig & Likhachev's D* Lite, the optimised version of their Figure 4:
    ``g`` and ``rhs`` (the one-step look-ahead ``min c(s, s') + g(s')``), the
    queue ``U`` of locally inconsistent nodes keyed by
    ``[min(g, rhs) + h(s_start, s) + km; min(g, rhs)]``, and ``km`` for the
    moving robot (:meth:`DStarLite.calculate_key`,
    :meth:`DStarLite.update_vertex`, :meth:`DStarLite.compute_shortest_path`).

Both take a :class:`~lecturekit.GridMap` or a :class:`~lecturekit.Graph`
and work on their own copy of it (``planner.map``), so the caller's map never
changes.  On a grid, :meth:`set_blocked` / :meth:`set_free` change cells (and
with them the cost of every move into, out of, or diagonally past them); on a
graph, :meth:`change_cost` changes one edge (``math.inf`` blocks it).
Edge costs must be positive, as both papers assume (``inf`` is allowed).

Notation: ``c(X, Y)`` here is the cost of **moving from X to Y**.  (Stentz
writes ``c(X, Y)`` for the arc from Y to X; the code names its arguments in
travel order so directed graphs come out right.)

Ties: D*'s OPEN pops the smallest k, equal keys first-in first-out.  D* Lite
compares keys lexicographically ``[k1; k2]`` as the paper does (the second
component is part of the algorithm, so the package's usual "larger g first"
rule does not apply), then first-in first-out.  Keys are rounded to 9
decimals, so sums of √2 that are equal on paper are equal here too.  Path
extraction: D* follows back-pointers; D* Lite steps from the robot to the
successor minimising ``c + g``, the first in neighbour order on ties
(a grid's order is N, E, S, W, NE, SE, SW, NW).

Examples
--------
>>> from lecturekit import GridMap
>>> grid = GridMap.from_text('''
... S...
... ....
... ...G''')
>>> planner = DStarLite(grid, grid.start, grid.goal)
>>> planner.plan().cost
5.0
>>> planner.move_to((0, 1))
>>> planner.set_blocked([(1, 1), (1, 2)])
[(1, 1), (1, 2)]
>>> r = planner.replan()
>>> print(planner.map.to_text(r.path))
S***
.##*
...G
>>> r.cost, r.expansions < len(planner.map)
(4.0, True)
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from heapq import heappop, heappush
from itertools import count
from typing import Any, ClassVar

import numpy as np

from lecturekit.errors import (
    BlockedCellError,
    EdgeCostError,
    HeuristicError,
    InvalidInputError,
    NodeNotFoundError,
)
from lecturekit.graphs import Graph
from lecturekit.grids import GridMap
from lecturekit.search.result import SearchResult, prepare
from lecturekit.search.trace import Event, Trace

__all__ = [
    "DStar", "DStarLite", "ReplanTrace", "ReplanState", "DStarState", "DStarLiteState",
    "NEW", "OPEN", "CLOSED", "DSTAR_EVENTS", "DSTAR_LITE_EVENTS",
]

INF = math.inf
NEW, OPEN, CLOSED = "NEW", "OPEN", "CLOSED"
DIGITS = 9  # keys are compared at this many decimals
QUANTUM = 10.0 ** -DIGITS  # one step of that lattice
_SCALE = 10.0 ** DIGITS


def snap(x: float) -> float:
    """``x`` on the lattice of keys (``DIGITS`` decimals); ``inf`` stays ``inf``.

    Two sums of 1s and √2s that are equal on paper then compare equal, whatever
    order they were added in.  (``round(x * _SCALE) / _SCALE`` is ``round(x, DIGITS)``
    in 40 % of the time.)
    """
    return x if x == INF else round(x * _SCALE) / _SCALE

#: event kinds each planner records (see :class:`ReplanTrace`)
DSTAR_EVENTS = ("replan", "block", "free", "cost", "move", "insert", "expand", "raise",
                "improve", "lower", "done")
DSTAR_LITE_EVENTS = ("replan", "block", "free", "cost", "move", "update", "expand", "requeue",
                     "done")


# ---------------------------------------------------------------------- reading a path
def _follow_pointers(b: dict, start, goal, h: dict, limit: int) -> list:
    """D*: the path from ``start`` along back-pointers; ``[]`` if it does not reach ``goal``."""
    if h.get(start, INF) == INF:
        return []
    path = [start]
    seen = {start}
    while path[-1] != goal:
        nxt = b.get(path[-1])
        if nxt is None or nxt in seen or len(path) > limit:
            return []
        seen.add(nxt)
        path.append(nxt)
    return path


def _descend(succ: Callable, g: dict, start, goal, limit: int,
             known: dict | None = None) -> tuple[list, float]:
    """D* Lite: from ``start`` step to the successor minimising c + g (first on ties).

    The robot's own g may still be ∞ (the optimised D* Lite stops once
    rhs(s_start) <= g(s_start)); its successors' g values are what count.
    Returns the path and its cost (the sum of the steps' c); ``([], inf)`` if
    no successor has a finite c + g.

    ``known`` (a planner's, kept between calls) maps nodes to the step
    ``(next, c)`` worked out for them before and still right: the planner
    drops a node's step when the g of one of its successors or the cost of
    one of its moves changes.  Those steps are taken as they are, and the ones
    worked out here are added to it.
    """
    path = [start]
    cost = 0.0
    s = start
    while s != goal:
        step = known.get(s) if known is not None else None
        if step is None:
            best, nxt, c_best = INF, None, INF
            for v, c in succ(s):
                value = c + g.get(v, INF)
                if value < best:
                    best, nxt, c_best = value, v, c
            if nxt is None:
                return [], INF
            step = (nxt, c_best)
            if known is not None:
                known[s] = step
        if len(path) > limit:
            return [], INF
        s, c = step
        path.append(s)
        cost += c
    return path, cost


def _path_maps(path: list, to_goal: dict) -> tuple[dict, dict]:
    """A replanner's result maps: each path node's next node and its cost to the goal."""
    nxt = dict(zip(path, path[1:]))
    if path:
        nxt[path[-1]] = None
    return nxt, {n: to_goal.get(n, INF) for n in path}


def _path_cost(succ: Callable, path: list) -> float:
    total = 0.0
    for a, b in zip(path, path[1:]):
        total += next((c for v, c in succ(a) if v == b), INF)
    return total if path else INF


def _num(x) -> str:
    if x is None:
        return "?"
    if x == INF:
        return "∞"
    x = float(x)
    return f"{x:g}" if x.is_integer() else f"{x:.4g}"


def _key_text(key) -> str:
    return f"[{_num(key[0])}; {_num(key[1])}]"


# ---------------------------------------------------------------------- states
@dataclass
class ReplanState:
    """What a replanner held at one moment (a step of its trace, or ``planner.state()``).

    Attributes
    ----------
    step : int or None
        The trace step (``None`` for a live ``planner.state()``).
    calls : int
        How many ``plan()``/``replan()`` calls had begun.
    robot, goal : node
    path : list
        The current path from the robot to the goal read off the values held
        (``[]`` if they do not lead to the goal yet).  In the middle of a
        replan it may still be the old path.
    cost : float
        Its cost on the map as it is now (``inf``: no path, or it is blocked).
    current : node or None
        The node expanded in this step.
    done : bool
        The last ``plan()``/``replan()`` had finished.
    touched : list
        Nodes whose values changed since the last call finished (right after
        a call: in that call, with the cost changes that led to it).
    obstacles : set
        Grid cells that are obstacles now (empty for a Graph).
    changed_costs : dict
        ``(u, v) -> cost`` for every arc whose cost changed since the start.
    events : list of Event
        The events of this step.
    shape : tuple or None
        The grid's shape, for :meth:`array`.
    """

    step: int | None
    calls: int
    robot: Any
    goal: Any
    path: list
    cost: float
    current: Any
    done: bool
    touched: list
    obstacles: set
    changed_costs: dict
    events: list
    shape: tuple | None

    @property
    def found(self) -> bool:
        return bool(self.path) and self.cost < INF

    def array(self, name: str) -> np.ndarray:
        """A grid's per-cell values of ``name`` (e.g. ``"h"``, ``"k"``, ``"g"``, ``"rhs"``).

        Cells without a value are ``inf``.
        """
        if self.shape is None:
            raise InvalidInputError("array() draws a grid's values; this planner searches a Graph")
        if name not in self._value_names:
            raise InvalidInputError(
                f"{name!r} is not a per-node value of this state; use one of "
                f"{', '.join(self._value_names)}"
            )
        out = np.full(self.shape, INF)
        for (r, c), v in getattr(self, name).items():
            out[r, c] = v
        return out

    _value_names: ClassVar[tuple] = ()


@dataclass
class DStarState(ReplanState):
    """D*'s values: ``h`` (cost to the goal), ``k`` (OPEN key; the last key for
    CLOSED nodes), ``tag`` (``"OPEN"``/``"CLOSED"``; NEW nodes are absent),
    ``b`` (back-pointers), ``open`` (``(node, k, h)`` in the order PROCESS-STATE
    would take them) and ``k_min``."""

    h: dict
    k: dict
    tag: dict
    b: dict
    open: list
    k_min: float

    _value_names: ClassVar[tuple] = ("h", "k")

    def tag_of(self, node) -> str:
        return self.tag.get(node, NEW)

    @property
    def raise_states(self) -> list:
        """OPEN nodes with k < h: their cost went up."""
        return [n for n, k, h in self.open if k < h]

    @property
    def lower_states(self) -> list:
        """OPEN nodes with k = h."""
        return [n for n, k, h in self.open if k == h]


@dataclass
class DStarLiteState(ReplanState):
    """D* Lite's values: ``g``, ``rhs`` (finite values only; the rest are ∞),
    ``open`` (the queue U: ``(node, key)`` in pop order) and ``km``."""

    g: dict
    rhs: dict
    open: list
    km: float

    _value_names: ClassVar[tuple] = ("g", "rhs")

    @property
    def inconsistent(self) -> list:
        """The locally inconsistent nodes (g ≠ rhs): exactly the queue U."""
        return [n for n, _ in self.open]

    @property
    def keys(self) -> dict:
        return dict(self.open)


# ---------------------------------------------------------------------- the recorder
class ReplanTrace(Trace):
    """Every event of a replanner's life, and their replay.

    Events are 6-tuples ``(kind, node, a, b, other, old)``:

    ==========  ===============================  =========================================
    kind        fields                           meaning
    ==========  ===============================  =========================================
    replan      robot, cost now, -, -, call      a ``plan()`` (call 0) or ``replan()`` begins
    block/free  cell                             a grid cell became an obstacle / free
    cost        u, new, -, v, old                the arc u → v now costs ``new``
    move        robot, km, -, previous, old km   the robot moved (D* Lite: km grows)
    insert      X, k, h, b(X), old h             D*: INSERT(X, h) puts X on OPEN
    expand      X, k, h, b(X), -                 D*: PROCESS-STATE takes X off OPEN
    raise       X, k, h, b(X), -                 D*: X is a RAISE state (k < h)
    improve     X, h, -, Y, old h                D*: RAISE state X lowered via Y (h(Y) ≤ k)
    lower       X, k, h, b(X), -                 D*: X is (now) a LOWER state (k = h)
    update      u, g, rhs, -, key or None        D* Lite: UpdateVertex(u) (None: left U)
    expand      u, new g, rhs, -, old g          D* Lite: u expanded (g ← rhs, or g ← ∞)
    requeue     u, -, -, -, new key              D* Lite: u's key was out of date
    done        robot, cost, k_min/top k1, -, n  the call finished after n expansions
    ==========  ===============================  =========================================

    A *step* begins at every expansion, as in :class:`Trace`; in addition the
    events that follow a finished call (moves, cost changes and the repairs
    they start, the next ``replan``) open a step of their own, so the state of
    that step shows the changed world before the replan's first expansion.
    :attr:`replan_steps` lists these steps (the first is step 0).
    """

    def __init__(self, algorithm: str, space, start, goal) -> None:
        super().__init__(algorithm, space.node, space.node_label, start, goal)
        self.space = space.copy()  # the map as the planner first knew it
        self._events = []
        self._bounds_for = -1

    @property
    def events(self) -> list[Event]:
        d = self._decode
        if self._events is None:
            self._events = []
        for k, n, a, b, p, o in self.raw[len(self._events):]:
            self._events.append(Event(k, d(n), a, b, None if p is None else d(p), o))
        return self._events

    @property
    def bounds(self) -> list[int]:
        if self._bounds_for != len(self.raw) or self._bounds is None:
            b = [0]
            after_done = False
            for i, ev in enumerate(self.raw):
                if i > 0 and (ev[0] == "expand" or after_done):
                    b.append(i)
                after_done = ev[0] == "done"
            b.append(len(self.raw))
            self._bounds = b
            self._bounds_for = len(self.raw)
        return self._bounds

    @property
    def replan_steps(self) -> list[int]:
        """The step in which each ``plan()``/``replan()`` call begins (before it expands)."""
        b = self.bounds
        out = []
        step = 0
        for i, ev in enumerate(self.raw):
            while b[step + 1] <= i:
                step += 1
            if ev[0] == "replan":
                out.append(step)
        return out

    # ---------------------------------------------------------------- replay
    def _succ_now(self, changed: dict):
        """Arcs out of a node on the map as replayed: the first map plus the changed costs."""
        space = self.space
        if isinstance(space, GridMap):
            index, node = space.index, space.node

            def succ(u):
                return [(node(j), changed.get((u, node(j)), c)) for j, c in space.adjacent(index(u))]
        else:
            def succ(u):
                return [(v, changed.get((u, v), c)) for v, c in space.adjacent(u)]
        return succ

    def state_at(self, step: int) -> ReplanState:
        """Replay the events of steps ``0..step`` into the planner's values then."""
        self._check_step(step)
        events = self.events
        stop = self.bounds[step + 1]
        lite = self.algorithm == "dstar_lite"
        space = self.space
        grid = isinstance(space, GridMap)
        obstacles = set(_obstacles(space)) if grid else set()
        robot = self.start
        calls = 0
        done = False
        touched: dict = {}
        changed: dict = {}
        counter = count()
        h: dict = {}
        k: dict = {}
        tag: dict = {}
        b: dict = {}
        queue: dict = {}  # node -> (key, insertion)
        g: dict = {}
        rhs: dict = {}
        km = 0.0
        for ev in events[:stop]:
            kind, n = ev.kind, ev.node
            if done and kind != "done":  # the first event after a finished call
                done = False
                touched = {}
            if kind == "replan":
                calls += 1
            elif kind == "done":
                done = True
            elif kind == "block":
                obstacles.add(n)
            elif kind == "free":
                obstacles.discard(n)
            elif kind == "cost":
                changed[(n, ev.parent)] = ev.g
            elif kind == "move":
                robot = n
                if lite:
                    km = ev.g
            elif kind == "insert":
                old_key = queue.get(n)
                if tag.get(n) != OPEN or old_key is None or old_key[0] != ev.g:
                    queue[n] = (ev.g, next(counter))
                tag[n] = OPEN
                k[n] = ev.g
                h[n] = ev.h
                if ev.parent is not None:  # the goal has no back-pointer
                    b[n] = ev.parent
                touched[n] = None
            elif kind == "expand" and not lite:
                tag[n] = CLOSED
                queue.pop(n, None)
                touched[n] = None
            elif kind == "improve":
                h[n] = ev.g
                b[n] = ev.parent
                touched[n] = None
            elif kind == "update":
                if ev.h != rhs.get(n, INF):
                    touched[n] = None
                _set_finite(g, n, ev.g)
                _set_finite(rhs, n, ev.h)
                if ev.old is None:
                    queue.pop(n, None)
                elif n not in queue or queue[n][0] != ev.old:
                    queue[n] = (ev.old, next(counter))
            elif kind == "expand":  # D* Lite
                _set_finite(g, n, ev.g)
                if ev.g != INF:  # overconsistent: U.Remove(u); underconsistent u stays in U
                    queue.pop(n, None)
                touched[n] = None
            elif kind == "requeue":
                queue[n] = (ev.old, next(counter))
        here = self.step_events(step)
        current = next((ev.node for ev in here if ev.kind == "expand"), None)
        order = sorted(queue.items(), key=lambda kv: kv[1])
        succ = self._succ_now(changed)
        limit = len(space) + 1 if not grid else space.shape[0] * space.shape[1] + 1
        common = dict(
            step=step, calls=calls, robot=robot, goal=self.goal, current=current, done=done,
            touched=list(touched), obstacles=obstacles, changed_costs=changed,
            events=here, shape=space.shape if grid else None,
        )
        if lite:
            path, cost = _descend(succ, g, robot, self.goal, limit)
            return DStarLiteState(path=path, cost=cost, g=g, rhs=rhs,
                                  open=[(n, key) for n, (key, _) in order], km=km, **common)
        path = _follow_pointers(b, robot, self.goal, h, limit)
        open_ = [(n, k[n], h[n]) for n, _ in order]
        kmin = open_[0][1] if open_ else INF
        return DStarState(path=path, cost=_path_cost(succ, path), h=h, k=k, tag=tag, b=b,
                          open=open_, k_min=kmin, **common)

    # ---------------------------------------------------------------- words
    def describe(self, ev: Event, closed=frozenset()) -> str:
        """One event in words."""
        L, num = self.label, _num
        kind, n = ev.kind, ev.node
        if kind == "replan":
            if ev.old == 0:
                what = ("search backwards from the goal until the robot's node is CLOSED"
                        if self.algorithm == "dstar" else
                        "search backwards from the goal towards the robot")
                return f"plan: {what} (robot at {L(n)})"
            return f"replan #{ev.old} from {L(n)} (its cost to the goal was {num(ev.g)})"
        if kind == "block":
            return f"{L(n)} is blocked"
        if kind == "free":
            return f"{L(n)} is free again"
        if kind == "cost":
            return f"c({L(n)} → {L(ev.parent)}): {num(ev.old)} → {num(ev.g)}"
        if kind == "move":
            km = f" (km {num(ev.old)} → {num(ev.g)})" if self.algorithm == "dstar_lite" else ""
            return f"robot moves {L(ev.parent)} → {L(n)}{km}"
        if kind == "insert":
            state = "RAISE" if ev.g < ev.h else "LOWER"
            via = f", b = {L(ev.parent)}" if ev.parent is not None else ""
            old = "NEW" if ev.old is None else f"h {num(ev.old)}"
            return f"{L(n)} on OPEN ({old} → h = {num(ev.h)}, k = {num(ev.g)}: {state}{via})"
        if kind == "expand" and self.algorithm == "dstar":
            return f"take {L(n)} off OPEN (k = {num(ev.g)}, h = {num(ev.h)})"
        if kind == "raise":
            return f"{L(n)} is a RAISE state (k = {num(ev.g)} < h = {num(ev.h)}): its cost went up"
        if kind == "improve":
            return f"{L(n)}: h {num(ev.old)} → {num(ev.g)} through {L(ev.parent)}"
        if kind == "lower":
            return f"{L(n)} is a LOWER state (k = h = {num(ev.h)}): pass it on to the neighbours"
        if kind == "update":
            key = "consistent, not queued" if ev.old is None else f"key {_key_text(ev.old)}"
            return f"UpdateVertex({L(n)}): g = {num(ev.g)}, rhs = {num(ev.h)}, {key}"
        if kind == "expand":
            if ev.g == INF:
                return (f"expand {L(n)}: underconsistent (g = {num(ev.old)} < rhs = {num(ev.h)}): "
                        "g ← ∞")
            return f"expand {L(n)}: overconsistent (g = {num(ev.old)} > rhs): g ← {num(ev.g)}"
        if kind == "requeue":
            return f"{L(n)}: its key is out of date, queued again with {_key_text(ev.old)}"
        if kind == "done":
            if ev.g == INF:
                return f"done after {ev.old} expansions: the goal cannot be reached from {L(n)}"
            return f"done after {ev.old} expansions: path cost {num(ev.g)} from {L(n)}"
        return f"{kind} {L(n)}"

    def sentence(self, step: int) -> str:
        """The events of one step as one sentence."""
        return "; ".join(self.describe(ev) for ev in self.step_events(step))


def _obstacles(grid: GridMap) -> list:
    return [(int(r), int(c)) for r, c in zip(*np.nonzero(grid.occupancy))]


def _set_finite(d: dict, key, value) -> None:
    if value == INF:
        d.pop(key, None)
    else:
        d[key] = value


def _checked_cost(u, v, cost) -> float:
    if isinstance(cost, bool) or not isinstance(cost, (int, float, np.number)):
        raise EdgeCostError(
            f"edge {u!r}-{v!r}: cost {cost!r} is not a number; give a number > 0 "
            "(math.inf blocks the edge)"
        )
    c = float(cost)
    if math.isnan(c) or c <= 0:
        raise EdgeCostError(
            f"edge {u!r}-{v!r} has cost {cost!r}; D* and D* Lite need costs > 0 "
            "(math.inf blocks the edge; for 'free' use a small positive cost such as 1e-6)"
        )
    return c


# ---------------------------------------------------------------------- the shared frame
class _Replanner:
    """What D* and D* Lite share: input checks, the map copy, cost changes, moves, results."""

    algorithm = ""
    title = ""

    def __init__(self, space, start, goal, *, trace: bool = False) -> None:
        start, goal, s, t = prepare(space, start, goal, self.title, check_costs=False)
        if isinstance(space, Graph):
            for u, v, c in space.edges():
                _checked_cost(u, v, c)
        self._map = space.copy()
        self._grid = isinstance(space, GridMap)
        self._goal = t
        self._robot = s
        self._limit = (space.shape[0] * space.shape[1] if self._grid else len(space)) + 1
        self._blocked = {self._map.index(c) for c in _obstacles(space)} if self._grid else set()
        self._calls = 0
        self.expansions = 0
        self._work: list = []  # nodes expanded in the current call
        self._touched: dict = {}
        self._dirty = True  # something happened since the last call finished
        self._last_touched: dict = {}  # what the last call touched (decoded when read)
        self._changed: dict = {}  # (u, v) -> cost, every arc changed so far
        self.result: SearchResult | None = None
        self.trace = ReplanTrace(self.algorithm, self._map, start, goal) if trace else None
        self._emit = self.trace.emitter() if trace else None
        self._initialize()

    # ---------------------------------------------------------------- reading
    @property
    def robot(self):
        """The node the robot is at."""
        return self._map.node(self._robot)

    @property
    def goal(self):
        return self._map.node(self._goal)

    @property
    def touched(self) -> list:
        """The nodes whose values the last call changed (a grid's as ``(row, col)``)."""
        node = self._map.node
        return [node(n) for n in self._last_touched]

    @property
    def map(self):
        """The planner's own copy of the map, with every change applied."""
        return self._map

    def __repr__(self) -> str:
        L = self._map.node_label
        return (f"{type(self).__name__}(robot {L(self.robot)} → goal {L(self.goal)}, "
                f"{self._calls} calls, {self.expansions} expansions)")

    # ---------------------------------------------------------------- planning
    def plan(self) -> SearchResult:
        """Plan from the robot to the goal; later calls are the same as :meth:`replan`.

        Returns a :class:`~lecturekit.search.SearchResult` whose ``expanded``
        holds the nodes expanded in this call only.
        """
        call = self._calls
        self._calls += 1
        self._note_change()
        if self._emit:
            self._emit(("replan", self._robot, self._robot_cost(), None, None, call))
        self._work = []
        kmin = self._search(first=call == 0)
        expanded = self._work
        self.expansions += len(expanded)
        path, cost = self._read_path()
        if path and cost == INF:
            raise RuntimeError(f"{self.title} read a blocked path {path}: this is a bug")
        if self._emit:
            self._emit(("done", self._robot, cost, kmin, None, len(expanded)))
        self._last_touched, self._touched = self._touched, {}
        self._dirty = False
        parent, values = self._result_maps(path)
        self.result = SearchResult(
            self.algorithm, self._map, self.robot, self.goal, found=bool(path), path_idx=path,
            cost=cost, expanded_idx=expanded, parent_idx=parent, g_idx=values,
            trace=self.trace,
        )
        return self.result

    def replan(self) -> SearchResult:
        """Repair the plan after moves and cost changes; the path from the robot's node.

        ``expanded`` holds this call's work only (a first call plans from scratch).
        """
        return self.plan()

    # ---------------------------------------------------------------- the world changes
    def set_blocked(self, cells: Iterable) -> list:
        """Mark grid cells as obstacles; return those that changed.

        Every move into or out of them, or diagonally past their corner, now
        costs ``inf``.  The robot's and the goal's cells cannot be blocked.
        """
        return self._set_cells(cells, True, "set_blocked")

    def set_free(self, cells: Iterable) -> list:
        """Mark grid cells as free; return those that changed."""
        return self._set_cells(cells, False, "set_free")

    def change_cost(self, u, v, cost: float) -> None:
        """Set the cost of the Graph edge ``u -> v`` (both ways if undirected).

        ``math.inf`` blocks the edge; the cost must otherwise be > 0.
        """
        if self._grid:
            raise InvalidInputError(
                f"change_cost({u!r}, {v!r}, {cost!r}) changes an edge of a Graph; on a GridMap "
                "block or free cells instead: planner.set_blocked([cell]) or planner.set_free([cell])"
            )
        graph = self._map
        graph.require_node(u, "change_cost: node")
        graph.require_node(v, "change_cost: node")
        if not graph.has_edge(u, v):
            raise NodeNotFoundError(
                f"change_cost: there is no edge {u!r} -> {v!r} in this graph; "
                "D* changes the cost of edges that exist"
            )
        c = _checked_cost(u, v, cost)
        c_old = graph.cost(u, v)
        if c == c_old:
            return
        graph.set_cost(u, v, c)
        arcs = [(u, v)] if graph.directed else [(u, v), (v, u)]
        for a, b in arcs:
            self._arc_changed(a, b, c_old, c)

    def move_to(self, node) -> None:
        """The robot has moved to ``node`` (a free cell / a node of the graph)."""
        node = self._map.require_node(node, "move_to: the robot's new position")
        i = self._map.index(node)
        if i == self._robot:
            return
        old = self._robot
        km_old, km_new = self._on_move(old, i)
        self._note_change()
        self._robot = i
        if self._emit:
            self._emit(("move", i, km_new, None, old, km_old))

    def _set_cells(self, cells, blocked: bool, name: str) -> list:
        if not self._grid:
            raise InvalidInputError(
                f"{name}({cells!r}) changes cells of a GridMap; this planner searches a Graph: "
                "use planner.change_cost(u, v, math.inf) to block an edge"
            )
        grid = self._map
        if isinstance(cells, tuple) and len(cells) == 2 and all(
                isinstance(v, (int, np.integer)) for v in cells):
            raise InvalidInputError(
                f"{name}({cells!r}): pass a list of cells, e.g. {name}([{cells!r}])"
            )
        try:
            cells = list(cells)
        except TypeError:
            raise InvalidInputError(
                f"{name}({cells!r}): pass a list of (row, col) cells"
            ) from None
        checked = []
        for cell in cells:
            if not grid.in_bounds(cell):
                raise NodeNotFoundError(
                    f"{name}: {cell!r} is not a cell of this {grid.shape[0]}x{grid.shape[1]} grid; "
                    f"give (row, col) with 0 <= row < {grid.shape[0]} and 0 <= col < {grid.shape[1]}"
                )
            cell = (int(cell[0]), int(cell[1]))
            if blocked and cell in (self.robot, self.goal):
                who = "the robot's cell" if cell == self.robot else "the goal"
                raise BlockedCellError(
                    f"set_blocked: {cell} is {who}; it cannot become an obstacle"
                )
            checked.append(cell)
        index = grid.index
        affected: dict = {}
        for cell in checked:
            i = index(cell)
            affected[i] = None
            for j, _ in grid.adjacent(i):
                affected[j] = None
        before = {a: dict(grid.adjacent(a)) for a in affected}
        changed = grid.set_blocked(checked, blocked)
        if not changed:
            return changed
        self._note_change()
        for cell in changed:
            i = index(cell)
            if blocked:
                self._blocked.add(i)
            else:
                self._blocked.discard(i)
            if self._emit:
                self._emit(("block" if blocked else "free", i, None, None, None, None))
        for a in affected:  # scan for changed arc costs
            old = before[a]
            for bnode, c in grid.adjacent(a):
                if c != old[bnode]:
                    self._arc_changed(a, bnode, old[bnode], c)
        return changed

    def _arc_changed(self, u, v, c_old: float, c_new: float) -> None:
        self._note_change()
        self._changed[(u, v)] = c_new
        if self._emit:
            self._emit(("cost", u, c_new, None, v, c_old))
        self._update_arc(u, v, c_old, c_new)

    def _note_change(self) -> None:
        if not self._dirty:
            self._touched = {}
            self._dirty = True

    def _touch(self, n) -> None:
        self._touched[n] = None

    # ---------------------------------------------------------------- arcs
    def _succ_all(self, u):
        """``(v, c(u, v))`` for every arc out of ``u``, ``inf`` included."""
        return self._map.adjacent(u)

    def _common_state(self) -> dict:
        node = self._map.node
        return dict(
            step=None, calls=self._calls, robot=self.robot, goal=self.goal, current=None,
            done=not self._dirty,
            touched=[node(n) for n in self._touched] if self._dirty else list(self.touched),
            obstacles=set(_obstacles(self._map)) if self._grid else set(),
            changed_costs={(node(u), node(v)): c for (u, v), c in self._changed.items()},
            events=[], shape=self._map.shape if self._grid else None,
        )

    # subclasses: _initialize, _search, _read_path, _result_maps, _update_arc, _on_move,
    # _robot_cost, state


# ---------------------------------------------------------------------- D*
class DStar(_Replanner):
    """Stentz's D* (1994), basic and unfocussed.

    Parameters
    ----------
    space : GridMap or Graph
        Copied; the planner changes only its copy (``planner.map``).
    start, goal : node
        The robot's node and the goal.
    trace : bool
        Record every event of the planner's life in ``planner.trace``
        (a :class:`ReplanTrace`).

    Attributes
    ----------
    expansions : int
        PROCESS-STATE calls over the planner's life.
    touched : list
        Nodes whose h, k, tag or back-pointer the last call changed (with the
        MODIFY-COST work of the changes before it).
    result : SearchResult or None
        The last call's result.  Its ``g`` holds h (cost to the goal) and its
        ``parent`` the back-pointers (the next node towards the goal), for the
        nodes of the path only; :meth:`state` gives every node's values.

    Notes
    -----
    The first :meth:`plan` calls PROCESS-STATE until the robot's node is
    CLOSED; a :meth:`replan` until ``k_min >= h(robot)`` (the paper's two
    stopping rules; an empty OPEN has ``k_min = inf``, where the paper
    returns -1).  Arcs into obstacles cost ``inf``; states whose key is
    infinite carry no finite cost to pass on, so they wait on OPEN and the
    search stops when only they are left.

    Examples
    --------
    >>> from lecturekit import examples
    >>> sc = examples.dstar_grid()
    >>> planner = DStar(sc.grid, sc.start, sc.goal)
    >>> planner.plan().path
    [(1, 1), (1, 2), (1, 3), (1, 4), (1, 5), (1, 6)]
    >>> planner.move_to((1, 2))
    >>> planner.set_blocked([(0, 4), (1, 4), (2, 4)])
    [(0, 4), (1, 4), (2, 4)]
    >>> r = planner.replan()
    >>> round(r.cost, 3), r.path[-3:]
    (9.414, [(3, 6), (2, 6), (1, 6)])
    >>> planner.state().tag_of((1, 4)), planner.state().h[(1, 4)]
    ('CLOSED', inf)
    """

    algorithm = "dstar"
    title = "D*"

    def _initialize(self) -> None:
        self._t: dict = {}  # tag; NEW when absent
        self._h: dict = {}  # cost to the goal
        self._k: dict = {}  # key on OPEN = min(h_old, h_new)
        self._b: dict = {}  # back-pointer: the next node towards the goal
        self._open: list = []  # heap of (k, insertion, X)
        self._entry: dict = {}  # X -> insertion number of its live heap entry
        self._tie = count()
        self.insert(self._goal, 0.0)  # h(G) = 0, G on OPEN

    # ---------------------------------------------------------------- the paper's functions
    # X and Y are the planner's internal node ids: a Graph's nodes, a GridMap's flat indices.
    def min_state(self):
        """MIN-STATE: the OPEN state with the lowest k (None if OPEN is empty)."""
        heap = self._open
        while heap:
            _, n, X = heap[0]
            if self._t.get(X) == OPEN and self._entry[X] == n:
                return X
            heappop(heap)  # lazy deletion: an entry for a state since closed or re-keyed
        return None

    def get_kmin(self) -> float:
        """GET-KMIN: the lowest k on OPEN (``inf`` if OPEN is empty; the paper says -1)."""
        X = self.min_state()
        return INF if X is None else self._k[X]

    def delete(self, X) -> None:
        """DELETE: take X off OPEN; it is CLOSED (its heap entry is skipped later)."""
        self._t[X] = CLOSED

    def insert(self, X, h_new: float) -> None:
        """INSERT: put X on OPEN with h(X) = h_new and k(X) = min(h_old, h_new)."""
        t = self._t.get(X, NEW)
        if t == NEW:
            k = h_new
        elif t == OPEN:
            k = min(self._k[X], h_new)
        else:
            k = min(self._h[X], h_new)
        old_h = self._h.get(X)
        if t != OPEN or k != self._k[X]:  # a new place in the queue (same key: keep its place)
            n = next(self._tie)
            self._entry[X] = n
            heappush(self._open, (k, n, X))
        self._k[X] = k
        self._h[X] = h_new
        self._t[X] = OPEN
        self._touch(X)
        if self._emit:
            self._emit(("insert", X, k, h_new, self._b.get(X), old_h))

    def modify_cost(self, X, Y, cval: float) -> float:
        """MODIFY-COST: the arc X → Y now costs ``cval``; if Y is CLOSED, put it back on OPEN.

        The map already holds the new cost (a grid's costs follow from its
        cells).  Y is the arc's end nearer the goal: when it is processed it
        re-examines X, whose h may depend on this arc.
        """
        if self._t.get(Y) == CLOSED:
            self.insert(Y, self._h[Y])
        return self.get_kmin()

    def _around(self, X) -> list:
        """``(Y, c(Y, X), c(X, Y))`` for every neighbour Y of X, costs ``inf`` included."""
        space = self._map
        if self._grid or not space.directed:
            return [(Y, c, c) for Y, c in space.adjacent(X)]
        succ = dict(space.index_neighbors(X))
        pred = dict(space.index_predecessors(X))
        out = [(Y, pred.get(Y, INF), c) for Y, c in succ.items()]
        out += [(Y, c, INF) for Y, c in pred.items() if Y not in succ]
        return out

    def process_state(self) -> float:
        """PROCESS-STATE: take the lowest-k state X off OPEN and pass its change on.

        Returns the new k_min (``inf`` when OPEN is empty).
        """
        X = self.min_state()
        if X is None:
            return INF
        k_old = self.get_kmin()
        self.delete(X)
        self._work.append(X)
        self._touch(X)
        h, b, t, emit = self._h, self._b, self._t, self._emit
        if emit:
            emit(("expand", X, k_old, h[X], b.get(X), None))
        neighbours = self._around(X)
        if k_old < h[X]:
            # RAISE state: h(X) went up.  A neighbour whose h is no more than
            # k_old is already optimal: can X get a cheaper way through it?
            if emit:
                emit(("raise", X, k_old, h[X], b.get(X), None))
            for Y, _c_yx, c_xy in neighbours:
                h_Y = h.get(Y, INF)
                if h_Y <= k_old and h[X] > h_Y + c_xy:
                    old = h[X]
                    b[X] = Y
                    h[X] = h_Y + c_xy
                    self._touch(X)
                    if emit:
                        emit(("improve", X, h[X], None, Y, old))
        if k_old == h[X]:
            # LOWER state: h(X) is optimal.  Give every neighbour that is NEW,
            # points to X with an out-of-date cost, or would be cheaper through
            # X, its cost through X.
            if emit:
                emit(("lower", X, k_old, h[X], b.get(X), None))
            for Y, c_yx, _c_xy in neighbours:
                via_X = h[X] + c_yx
                if (t.get(Y, NEW) == NEW
                        or (b.get(Y) == X and h[Y] != via_X)
                        or (b.get(Y) != X and h[Y] > via_X)):
                    b[Y] = X
                    self.insert(Y, via_X)
        else:
            # still a RAISE state: pass the increase on to the states that point
            # to X; where X could lower a neighbour, or a CLOSED neighbour could
            # lower X, put that state on OPEN so it is handled as a LOWER state.
            for Y, c_yx, c_xy in neighbours:
                via_X = h[X] + c_yx
                t_Y = t.get(Y, NEW)
                if t_Y == NEW or (b.get(Y) == X and h[Y] != via_X):
                    b[Y] = X
                    self.insert(Y, via_X)
                elif b.get(Y) != X and h[Y] > via_X:
                    self.insert(X, h[X])
                elif (b.get(Y) != X and h[X] > h[Y] + c_xy and t_Y == CLOSED
                      and h[Y] > k_old):
                    self.insert(Y, h[Y])
        return self.get_kmin()

    # ---------------------------------------------------------------- the frame's hooks
    def _search(self, first: bool) -> float:
        R = self._robot
        if first:  # the initial plan: until the robot's state is CLOSED
            while self._t.get(R, NEW) != CLOSED and self.get_kmin() < INF:
                self.process_state()
        else:  # a replan: until k_min >= h(robot)
            while self.get_kmin() < self._h.get(R, INF):
                self.process_state()
        return self.get_kmin()

    def _update_arc(self, u, v, c_old: float, c_new: float) -> None:
        self.modify_cost(u, v, c_new)

    def _on_move(self, old, new) -> tuple:
        return None, None  # D* keeps no state about the robot's position

    def _robot_cost(self) -> float:
        return self._h.get(self._robot, INF)

    def _read_path(self) -> tuple[list, float]:
        path = _follow_pointers(self._b, self._robot, self._goal, self._h, self._limit)
        if not path and self._h.get(self._robot, INF) < INF:
            raise RuntimeError("D*'s back-pointers do not lead to the goal: this is a bug")
        return path, _path_cost(self._succ_all, path)

    def _result_maps(self, path) -> tuple:
        # only the path's entries: copying every h and back-pointer would cost
        # O(cells) per replan, more than the repair itself (planner.state() has them all)
        return _path_maps(path, self._h)

    def state(self) -> DStarState:
        """The values D* holds now, as a :class:`DStarState` (cells as ``(row, col)``)."""
        node = self._map.node
        live = [(k, n, X) for k, n, X in self._open if self._t.get(X) == OPEN
                and self._entry[X] == n]
        live.sort()
        path = _follow_pointers(self._b, self._robot, self._goal, self._h, self._limit)
        return DStarState(
            path=[node(n) for n in path], cost=_path_cost(self._succ_all, path),
            h={node(n): v for n, v in self._h.items()},
            k={node(n): v for n, v in self._k.items()},
            tag={node(n): v for n, v in self._t.items()},
            b={node(n): (None if v is None else node(v)) for n, v in self._b.items()},
            open=[(node(X), k, self._h[X]) for k, _, X in live],
            k_min=live[0][0] if live else INF, **self._common_state(),
        )


# ---------------------------------------------------------------------- D* Lite
class DStarLite(_Replanner):
    """Koenig & Likhachev's D* Lite (2002), the optimised version.

    Parameters
    ----------
    space : GridMap or Graph
        Copied; the planner changes only its copy (``planner.map``).
    start, goal : node
    heuristic : None, str or callable
        ``h(a, b)``, an estimate of the cost between any two nodes that never
        overestimates and is consistent.  D* Lite searches backwards from the
        goal, so it needs h from the **robot** to each node, not the usual
        table of estimates to the goal.  None: on a grid octile distance
        (8-connected) or Manhattan (4-connected); on a Graph h = 0 (a graph's
        heuristic table estimates the cost to the goal and cannot be used).
        On a grid also ``"octile"``, ``"euclidean"``, ``"chebyshev"``,
        ``"manhattan"`` (4-connected only) or ``"zero"``.
    trace : bool
        Record every event of the planner's life in ``planner.trace``.

    Attributes
    ----------
    km : float
        The key modifier: the sum of h over the robot's moves.
    h : callable
        ``h(s_start, ·)``: the heuristic from the robot's node, on internal ids.
    expansions : int
        Vertex expansions over the planner's life (re-queued keys not counted).
    touched : list
        Nodes whose g or rhs the last call changed (with the updates of the
        cost changes before it).
    result : SearchResult or None
        The last call's result; its ``g`` holds g (cost to the goal) and its
        ``parent`` the next node along the path, for the nodes of the path only
        (:meth:`state` gives every node's values).

    Notes
    -----
    The paper adds ``h(s_last, s_start)`` to km when it next sees a changed
    edge; here :meth:`move_to` adds it at once.

    The paper's argument needs every key in U to be a lower bound of the key
    its node would get now: after a move, ``h(s_last, s) <= h(s_last, s_start)
    + h(s_start, s)`` (the triangle inequality of a consistent h) makes it so.
    On paper that is often an equality (the robot moved straight towards s),
    and in floating point the two sides of an equality can come out a hair
    apart in either direction.  So km grows by ``h(s_last, s_start)`` plus one
    :data:`QUANTUM` (1e-9, the step of the key lattice): a key from before a
    move is then never above its new value, and the loop never stops on a
    queued key that is a hair too high.  The price is a ``requeue`` (never a
    wrong expansion) for a node whose key the move left equal on paper.  Keys
    are exact to their lattice for costs up to about 10^6.  Both keep every key in U a
    lower bound of its true key, and this way ``replan()`` after a move
    without cost changes is also correct.  The priority queue is a binary heap
    with lazy deletion: U maps each node to its live heap entry and entries
    that no longer match are skipped when they reach the top.

    Examples
    --------
    >>> from lecturekit import Graph
    >>> g = Graph.from_edges([("R", "A", 1), ("A", "G", 1), ("R", "B", 2), ("B", "G", 2)])
    >>> planner = DStarLite(g, "R", "G")
    >>> planner.plan().path
    ['R', 'A', 'G']
    >>> planner.change_cost("A", "G", math.inf)
    >>> r = planner.replan()
    >>> r.path, r.cost
    (['R', 'B', 'G'], 4.0)
    """

    algorithm = "dstar_lite"
    title = "D* Lite"

    def __init__(self, space, start, goal, *, heuristic=None, trace: bool = False) -> None:
        self._heuristic = self._check_heuristic(space, heuristic)
        super().__init__(space, start, goal, trace=trace)

    @staticmethod
    def _check_heuristic(space, heuristic):
        if heuristic is None or callable(heuristic):
            return heuristic
        if isinstance(heuristic, str):
            if isinstance(space, GridMap):
                space.heuristic_function((0, 0), heuristic)  # unknown names raise here
                warning = space.heuristic_warning(heuristic)
                if warning:
                    raise HeuristicError(f"heuristic {heuristic!r}: {warning}")
                return heuristic
            if heuristic == "zero":
                return None
            raise HeuristicError(
                f"heuristic {heuristic!r} is a grid heuristic; on a Graph pass a function "
                "h(a, b) or leave it out (h = 0)"
            )
        raise HeuristicError(
            f"heuristic {heuristic!r} is not a function h(a, b) or a grid heuristic name; "
            "D* Lite needs estimates between any two nodes (from the robot, which moves), "
            "so a table of estimates to the goal cannot be used"
        )

    def _make_h(self, robot) -> Callable:
        """h(s_start, ·) on internal ids, for the robot at ``robot``."""
        space, fn = self._map, self._heuristic
        if callable(fn):
            node = space.node
            a = node(robot)

            def h(i):
                value = fn(a, node(i))
                try:
                    value = float(value)
                except (TypeError, ValueError):
                    value = None
                if value is None or not value >= 0 or value == INF:
                    raise HeuristicError(
                        f"h({a!r}, {node(i)!r}) returned {fn(a, node(i))!r}; "
                        "the heuristic must return a finite number >= 0"
                    )
                return value

            return h
        if self._grid:
            return space.heuristic_function(space.node(robot), fn or "default")
        return lambda i: 0.0

    def _initialize(self) -> None:
        """Initialize(): U empty, km = 0, g = rhs = ∞ everywhere, rhs(goal) = 0, goal in U."""
        self._g: dict = {}  # ∞ when absent
        self._rhs: dict = {}
        self._U: dict = {}  # u -> its live heap entry (k1, k2, insertion, u)
        self._heap: list = []
        self._tie = count()
        self.km = 0.0
        self._s_last = self._robot
        self._steps: dict = {}  # node -> (next, c) along the path, while still right
        self.h = self._make_h(self._robot)
        self._set_rhs(self._goal, 0.0)
        self.update_vertex(self._goal)  # U.Insert(s_goal, [h(s_start, s_goal); 0])

    # ---------------------------------------------------------------- arcs
    def _succ(self, u):
        """``(s', c(u, s'))`` for the moves out of u that are possible now.

        (A grid lists no moves out of or into an obstacle.)
        """
        return self._map.index_neighbors(u)

    def _pred(self, u):
        """``(s, c(s, u))`` for the moves into u that are possible now."""
        return self._map.index_predecessors(u)  # (on a grid the same moves: they are symmetric)

    def _set_rhs(self, s, value: float) -> None:
        if value != self._rhs.get(s, INF):
            self._touch(s)
        self._rhs[s] = value

    def _min_succ(self, s) -> float:
        """min over s' in Succ(s) of c(s, s') + g(s')."""
        g = self._g
        return min((c + g.get(v, INF) for v, c in self._succ(s)), default=INF)

    # ---------------------------------------------------------------- the paper's procedures
    def calculate_key(self, s) -> tuple:
        """CalculateKey(s) = [min(g(s), rhs(s)) + h(s_start, s) + km; min(g(s), rhs(s))].

        Both parts are put on the lattice of :func:`snap`, so keys that are equal on
        paper compare equal.
        """
        m = min(self._g.get(s, INF), self._rhs.get(s, INF))
        return (snap(m + self.h(s) + self.km), snap(m))

    def _top(self):
        heap, U = self._heap, self._U
        while heap:
            entry = heap[0]
            if U.get(entry[3]) is entry:
                return entry
            heappop(heap)  # lazy deletion: a removed or re-keyed entry
        return None

    def top_key(self) -> tuple:
        """U.TopKey(): the smallest key in U (``[∞; ∞]`` if U is empty)."""
        entry = self._top()
        return (INF, INF) if entry is None else entry[:2]

    def _queue(self, u, key) -> None:
        entry = (key[0], key[1], next(self._tie), u)
        self._U[u] = entry
        heappush(self._heap, entry)

    def update_vertex(self, u) -> None:
        """UpdateVertex(u): u is in U exactly when it is locally inconsistent (g ≠ rhs)."""
        g, rhs = self._g.get(u, INF), self._rhs.get(u, INF)
        entry = self._U.get(u)
        key = None
        if g != rhs:
            key = self.calculate_key(u)
            if entry is None or entry[:2] != key:  # U.Insert or U.Update (same key: keep place)
                self._queue(u, key)
        elif entry is not None:
            del self._U[u]  # U.Remove(u)
        if self._emit:
            self._emit(("update", u, g, rhs, None, key))

    def compute_shortest_path(self) -> None:
        """ComputeShortestPath(): expand until no key in U is below the robot's key
        and rhs(s_start) <= g(s_start) (then rhs(s_start) is its cost to the goal)."""
        g, rhs, U, goal, emit = self._g, self._rhs, self._U, self._goal, self._emit
        pred = self._map.index_predecessors  # = self._pred, one call fewer per expansion
        s_start = self._robot
        while (self.top_key() < self.calculate_key(s_start)
               or rhs.get(s_start, INF) > g.get(s_start, INF)):
            entry = self._top()
            u = entry[3]
            k_old = entry[:2]
            k_new = self.calculate_key(u)
            if k_old < k_new:  # the key was computed before the robot moved
                self._queue(u, k_new)  # U.Update(u, k_new)
                if emit:
                    emit(("requeue", u, None, None, None, k_new))
            elif g.get(u, INF) > rhs[u]:
                # overconsistent: g(u) becomes rhs(u), as in Dijkstra/A*
                g_old = g.get(u, INF)
                g[u] = rhs[u]
                del U[u]  # U.Remove(u)
                self._work.append(u)
                self._touch(u)
                if emit:
                    emit(("expand", u, g[u], rhs[u], None, g_old))
                g_u = g[u]
                for s, c in pred(u):
                    if s != goal and c + g_u < rhs.get(s, INF):  # rhs(s) = min(rhs(s), c + g(u))
                        self._set_rhs(s, c + g_u)
                    self.update_vertex(s)
            else:
                # underconsistent: g(u) is too low (a cost went up); forget it
                g_old = g[u]
                g[u] = INF
                self._work.append(u)
                self._touch(u)
                if emit:
                    emit(("expand", u, INF, rhs.get(u, INF), None, g_old))
                for s, c in pred(u):
                    if rhs.get(s, INF) == c + g_old and s != goal:
                        self._set_rhs(s, self._min_succ(s))
                    self.update_vertex(s)
                self.update_vertex(u)  # u in Pred(u) ∪ {u}: rhs(u) never depends on g(u)

    # ---------------------------------------------------------------- the frame's hooks
    def _search(self, first: bool) -> float:
        self.compute_shortest_path()
        return self.top_key()[0]

    def _update_arc(self, u, v, c_old: float, c_new: float) -> None:
        """The paper's update of one changed edge (u, v) (Main, optimised version)."""
        self._steps.pop(u, None)  # u's step along the path may change (see _read_path)
        if u == self._goal:  # rhs(goal) stays 0
            return
        g = self._g
        if c_old > c_new:
            self._set_rhs(u, min(self._rhs.get(u, INF), c_new + g.get(v, INF)))
        elif self._rhs.get(u, INF) == c_old + g.get(v, INF):
            self._set_rhs(u, self._min_succ(u))
        self.update_vertex(u)

    def _on_move(self, old, new) -> tuple:
        km_old = self.km
        # km = km + h(s_last, s_start), and one QUANTUM more: with it every key queued
        # before the move stays a lower bound of its new key despite rounding (see Notes)
        self.km = self.km + self.h(new) + QUANTUM
        self._s_last = new
        self.h = self._make_h(new)  # h(s_start, ·) for the new s_start
        return km_old, self.km

    def _robot_cost(self) -> float:
        return self._rhs.get(self._robot, INF)  # rhs(s_start): its cost to the goal

    def _read_path(self) -> tuple[list, float]:
        # A node's step along the path depends on its successors' g and its moves'
        # costs: forget the steps of the nodes next to one this call expanded (its
        # g changed; the moves changed were dropped in _update_arc), keep the rest.
        steps, pred = self._steps, self._map.index_predecessors
        for u in self._work:
            for s, _ in pred(u):
                steps.pop(s, None)
        succ = self._map.index_neighbors  # = self._succ, one call fewer per step
        path, cost = _descend(succ, self._g, self._robot, self._goal, self._limit, steps)
        if not path and self._rhs.get(self._robot, INF) < INF:
            raise RuntimeError("D* Lite's g values do not lead to the goal: this is a bug")
        return path, cost

    def _result_maps(self, path) -> tuple:
        return _path_maps(path, self._g)  # the path's entries only, as in DStar

    def state(self) -> DStarLiteState:
        """The values D* Lite holds now, as a :class:`DStarLiteState`."""
        node = self._map.node
        live = sorted(self._U.values())
        path, cost = _descend(self._succ, self._g, self._robot, self._goal, self._limit)
        return DStarLiteState(
            path=[node(n) for n in path], cost=cost,
            g={node(n): v for n, v in self._g.items() if v < INF},
            rhs={node(n): v for n, v in self._rhs.items() if v < INF},
            open=[(node(e[3]), e[:2]) for e in live], km=self.km, **self._common_state(),
        )
