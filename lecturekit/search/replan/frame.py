"""The frame D* and D* Lite share: the map copy, moves, cost changes, calls and results.

A planner subclasses :class:`Replanner` and fills in its hooks: ``_initialize``,
``_search``, ``_read_path``, ``_result_maps``, ``_update_arc``, ``_on_move``,
``_robot_cost`` and ``state``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np

from lecturekit._validate import is_real, shown
from lecturekit.errors import BlockedCellError, EdgeCostError, InvalidInputError, NodeNotFoundError
from lecturekit.graphs import LARGEST, Graph
from lecturekit.grids import GridMap
from lecturekit.search.replan.states import obstacles_of
from lecturekit.search.replan.trace import ReplanTrace
from lecturekit.search.result import Query, SearchResult, check_trace, prepare

__all__ = ["Replanner", "checked_cost"]

INF = math.inf


def checked_cost(u, v, cost, nodes: int = 1) -> float:
    """A replanner's edge cost: a number > 0, ``inf`` to block the edge, and small
    enough that a path of ``nodes`` edges cannot overflow."""
    if not is_real(cost):
        raise EdgeCostError(
            f"edge {u!r}-{v!r}: cost {shown(cost)} is not a number; give a number > 0 "
            "(math.inf blocks the edge)"
        )
    try:
        c = float(cost)
    except OverflowError:  # an int beyond float range
        c = math.nan if cost < 0 else LARGEST * 2
    if c != INF and c > LARGEST / max(nodes, 1):
        raise EdgeCostError(
            f"edge {u!r}-{v!r} has cost {shown(cost)}: a path's cost could overflow to inf; "
            "scale the costs down"
        )
    if math.isnan(c) or c <= 0:
        raise EdgeCostError(
            f"edge {u!r}-{v!r} has cost {cost!r}; D* and D* Lite need costs > 0 "
            "(math.inf blocks the edge; for 'free' use a small positive cost such as 1e-6)"
        )
    return c


class Replanner:
    """What D* and D* Lite share: input checks, the map copy, cost changes, moves, results."""

    algorithm = ""
    title = ""
    trace_class: type = ReplanTrace  # each planner records into its own kind of trace

    def __init__(self, space, start, goal, *, trace: bool = False) -> None:
        start, goal, s, t = prepare(space, start, goal, self.title, check_costs=False)
        trace = check_trace(trace)
        if isinstance(space, Graph):
            for u, v, c in space.edges():
                checked_cost(u, v, c, len(space))
        self._map = space.copy()
        self._grid = isinstance(space, GridMap)
        self._goal = t
        self._robot = s
        self._limit = (space.shape[0] * space.shape[1] if self._grid else len(space)) + 1
        self._blocked = {self._map.index(c) for c in obstacles_of(space)} if self._grid else set()
        self._calls = 0
        self.expansions = 0
        self._work: list = []  # nodes expanded in the current call
        self._touched: dict = {}
        self._dirty = True  # something happened since the last call finished
        self._last_touched: dict = {}  # what the last call touched (decoded when read)
        self._changed: dict = {}  # (u, v) -> cost, every arc changed so far
        self.result: SearchResult | None = None
        self.trace = self.trace_class(self.algorithm, self._map, start, goal) if trace else None
        self._rec = self.trace  # the recorder (None: not recording)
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
        if self._rec:
            self._rec.replan(self._robot, self._robot_cost(), call)
        self._work = []
        kmin = self._search(first=call == 0)
        expanded = self._work
        self.expansions += len(expanded)
        path, cost = self._read_path()
        if path and cost == INF:
            raise RuntimeError(f"{self.title} read a blocked path {path}: this is a bug")
        if self._rec:
            self._rec.done(self._robot, cost, kmin, len(expanded))
        self._last_touched, self._touched = self._touched, {}
        self._dirty = False
        parent, values = self._result_maps(path)
        query = Query(self.algorithm, self._map, None, self.robot, self.goal, self._robot,
                      self._goal, trace=self.trace, decode=self._map.node)
        self.result = SearchResult(query, path, cost, expanded, parent, values)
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
        c = checked_cost(u, v, cost, len(graph))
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
        if self._rec:
            self._rec.move(i, old, km_new, km_old)

    def _set_cells(self, cells, blocked: bool, name: str) -> list:
        if not self._grid:
            raise InvalidInputError(
                f"{name}({cells!r}) changes cells of a GridMap; this planner searches a Graph: "
                "use planner.change_cost(u, v, math.inf) to block an edge"
            )
        grid = self._map
        if isinstance(cells, tuple) and len(cells) == 2 and all(
                isinstance(v, (int, np.integer)) and not isinstance(v, bool) for v in cells):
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
            if self._rec:
                (self._rec.block if blocked else self._rec.free)(i)
        for a in affected:  # scan for changed arc costs
            old = before[a]
            for bnode, c in grid.adjacent(a):
                if c != old[bnode]:
                    self._arc_changed(a, bnode, old[bnode], c)
        return changed

    def _arc_changed(self, u, v, c_old: float, c_new: float) -> None:
        self._note_change()
        self._changed[(u, v)] = c_new
        if self._rec:
            self._rec.cost_change(u, v, c_new, c_old)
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
            obstacles=set(obstacles_of(self._map)) if self._grid else set(),
            changed_costs={(node(u), node(v)): c for (u, v), c in self._changed.items()},
            events=[], shape=self._map.shape if self._grid else None,
        )

    # subclasses: _initialize, _search, _read_path, _result_maps, _update_arc, _on_move,
    # _robot_cost, state
