"""Stentz's D* (1994), basic and unfocussed: PROCESS-STATE and MODIFY-COST."""

from __future__ import annotations

import math
from heapq import heappop, heappush
from itertools import count

from lecturekit.search.algorithms import Algorithm
from lecturekit.search.replan.frame import Replanner
from lecturekit.search.replan.paths import follow_pointers, path_cost, path_maps
from lecturekit.search.replan.states import CLOSED, NEW, OPEN, DStarState
from lecturekit.search.replan.trace import DStarTrace

__all__ = ["DStar", "DSTAR_EVENTS"]

INF = math.inf

#: the event kinds D* records (see :class:`~lecturekit.search.replan.ReplanTrace`)
DSTAR_EVENTS = ("replan", "block", "free", "cost", "move", "insert", "expand", "raise",
                "improve", "lower", "done")


class DStar(Replanner):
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

    algorithm = Algorithm.DSTAR
    title = "D*"
    trace_class = DStarTrace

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
        if self._rec:
            self._rec.insert(X, k, h_new, self._b.get(X), old_h)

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
        h, b, t, rec = self._h, self._b, self._t, self._rec
        if rec:
            rec.expand(X, k_old, h[X], b.get(X))
        neighbours = self._around(X)
        if k_old < h[X]:
            # RAISE state: h(X) went up.  A neighbour whose h is no more than
            # k_old is already optimal: can X get a cheaper way through it?
            if rec:
                rec.raise_state(X, k_old, h[X], b.get(X))
            for Y, _c_yx, c_xy in neighbours:
                h_Y = h.get(Y, INF)
                if h_Y <= k_old and h[X] > h_Y + c_xy:
                    old = h[X]
                    b[X] = Y
                    h[X] = h_Y + c_xy
                    self._touch(X)
                    if rec:
                        rec.improve(X, h[X], Y, old)
        if k_old == h[X]:
            # LOWER state: h(X) is optimal.  Give every neighbour that is NEW,
            # points to X with an out-of-date cost, or would be cheaper through
            # X, its cost through X.
            if rec:
                rec.lower_state(X, k_old, h[X], b.get(X))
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
        path = follow_pointers(self._b, self._robot, self._goal, self._h, self._limit)
        if not path and self._h.get(self._robot, INF) < INF:
            raise RuntimeError("D*'s back-pointers do not lead to the goal: this is a bug")
        return path, path_cost(self._succ_all, path)

    def _result_maps(self, path) -> tuple:
        # only the path's entries: copying every h and back-pointer would cost
        # O(cells) per replan, more than the repair itself (planner.state() has them all)
        return path_maps(path, self._h)

    def state(self) -> DStarState:
        """The values D* holds now, as a :class:`DStarState` (cells as ``(row, col)``)."""
        node = self._map.node
        live = [(k, n, X) for k, n, X in self._open if self._t.get(X) == OPEN
                and self._entry[X] == n]
        live.sort()
        path = follow_pointers(self._b, self._robot, self._goal, self._h, self._limit)
        return DStarState(
            path=[node(n) for n in path], cost=path_cost(self._succ_all, path),
            h={node(n): v for n, v in self._h.items()},
            k={node(n): v for n, v in self._k.items()},
            tag={node(n): v for n, v in self._t.items()},
            b={node(n): (None if v is None else node(v)) for n, v in self._b.items()},
            open=[(node(X), k, self._h[X]) for k, _, X in live],
            k_min=live[0][0] if live else INF, **self._common_state(),
        )
