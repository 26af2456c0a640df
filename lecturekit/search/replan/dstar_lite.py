"""Koenig & Likhachev's D* Lite (2002), the optimised version of their Figure 4."""

from __future__ import annotations

import math
from collections.abc import Callable
from heapq import heappop, heappush
from itertools import count

from lecturekit._validate import accepts, shown
from lecturekit.errors import HeuristicError
from lecturekit.graphs import heuristic_value
from lecturekit.grids import GridMap
from lecturekit.search.algorithms import Algorithm
from lecturekit.search.replan.frame import Replanner
from lecturekit.search.replan.paths import descend, path_maps
from lecturekit.search.replan.states import DStarLiteState
from lecturekit.search.replan.trace import DStarLiteTrace

__all__ = ["DStarLite", "DSTAR_LITE_EVENTS", "snap", "DIGITS", "QUANTUM"]

INF = math.inf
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


#: the event kinds D* Lite records (see :class:`~lecturekit.search.replan.ReplanTrace`)
DSTAR_LITE_EVENTS = ("replan", "block", "free", "cost", "move", "update", "expand", "requeue",
                     "done")


class DStarLite(Replanner):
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

    algorithm = Algorithm.DSTAR_LITE
    title = "D* Lite"
    trace_class = DStarLiteTrace

    def __init__(self, space, start, goal, *, heuristic=None, trace: bool = False) -> None:
        self._heuristic = self._check_heuristic(space, heuristic)
        super().__init__(space, start, goal, trace=trace)

    @staticmethod
    def _check_heuristic(space, heuristic):
        if heuristic is None:
            return heuristic
        if callable(heuristic):
            return accepts("the heuristic", heuristic, 2, "write it as def h(a, b): return ...",
                           error=HeuristicError)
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
                    return heuristic_value(node(i), value, returned=True)
                except HeuristicError:
                    raise HeuristicError(
                        f"h({a!r}, {node(i)!r}) returned {shown(value)}; the heuristic must "
                        "return a finite number >= 0"
                    ) from None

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
        if self._rec:
            self._rec.update(u, g, rhs, key)

    def compute_shortest_path(self) -> None:
        """ComputeShortestPath(): expand until no key in U is below the robot's key
        and rhs(s_start) <= g(s_start) (then rhs(s_start) is its cost to the goal)."""
        g, rhs, U, goal, rec = self._g, self._rhs, self._U, self._goal, self._rec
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
                if rec:
                    rec.requeue(u, k_new)
            elif g.get(u, INF) > rhs[u]:
                # overconsistent: g(u) becomes rhs(u), as in Dijkstra/A*
                g_old = g.get(u, INF)
                g[u] = rhs[u]
                del U[u]  # U.Remove(u)
                self._work.append(u)
                self._touch(u)
                if rec:
                    rec.expand(u, g[u], rhs[u], g_old)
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
                if rec:
                    rec.expand(u, INF, rhs.get(u, INF), g_old)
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
        path, cost = descend(succ, self._g, self._robot, self._goal, self._limit, steps)
        if not path and self._rhs.get(self._robot, INF) < INF:
            raise RuntimeError("D* Lite's g values do not lead to the goal: this is a bug")
        return path, cost

    def _result_maps(self, path) -> tuple:
        return path_maps(path, self._g)  # the path's entries only, as in DStar

    def state(self) -> DStarLiteState:
        """The values D* Lite holds now, as a :class:`DStarLiteState`."""
        node = self._map.node
        live = sorted(self._U.values())
        path, cost = descend(self._succ, self._g, self._robot, self._goal, self._limit)
        return DStarLiteState(
            path=[node(n) for n in path], cost=cost,
            g={node(n): v for n, v in self._g.items() if v < INF},
            rhs={node(n): v for n, v in self._rhs.items() if v < INF},
            open=[(node(e[3]), e[:2]) for e in live], km=self.km, **self._common_state(),
        )
