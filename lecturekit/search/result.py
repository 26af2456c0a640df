"""What a search returns, and the input checks every search shares."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

from lecturekit._validate import boolean
from lecturekit.errors import InvalidInputError
from lecturekit.search.algorithms import Algorithm
from lecturekit.search.trace import Trace

__all__ = ["SearchResult", "TreeSearchResult", "WavefrontResult", "Query", "ask", "prepare"]


class SearchResult:
    """The outcome of one search; its bookkeeping *is* the result.

    Attributes
    ----------
    path : list
        Start to goal; ``[]`` when the goal is unreachable.
    cost : float
        Sum of the edge costs along ``path``; ``math.inf`` when unreachable.
    found : bool
    expanded : list
        Nodes in the order they were expanded, the goal included.
    parent, g : dict
        Back-pointers and costs-from-start of every node the search reached.
    trace : Trace or None
        The recorded steps (``trace=True``).
    space : Graph or GridMap
        The space searched.
    algorithm, start, goal
        What was asked.

    The search keeps its bookkeeping in its own numbering (a grid's flat
    indices, a graph's insertion positions); the result turns it into nodes
    the first time each attribute is read.
    """

    def __init__(self, query: Query, path: list, cost: float, expanded: list, parent: dict,
                 g: dict) -> None:
        self.algorithm = query.algorithm
        self.space = query.space
        self.start = query.start_node
        self.goal = query.goal_node
        self.found = bool(path)
        self.cost = cost
        self.trace = query.trace
        self._decode = query.decode
        self._raw = {"path": path, "expanded": expanded, "parent": parent, "g": g}
        self._cache: dict[str, Any] = {}

    @property
    def _space(self):  # the name before 0.2 (read by code outside the package); kept for one release
        return self.space

    def _decoded(self, name: str):
        if name not in self._cache:
            node, raw = self._decode, self._raw[name]
            if name in ("path", "expanded"):
                value = [node(i) for i in raw]
            elif name == "parent":
                value = {node(k): (None if v is None else node(v)) for k, v in raw.items()}
            else:
                value = {node(k): v for k, v in self._g_numbers().items()}
            self._cache[name] = value
        return self._cache[name]

    def _g_numbers(self) -> dict:
        return self._raw["g"]

    @property
    def path(self) -> list:
        return self._decoded("path")

    @property
    def expanded(self) -> list:
        return self._decoded("expanded")

    @property
    def expansions(self) -> int:
        """How many expansions the search made (``len(expanded)``)."""
        return len(self._raw["expanded"])

    @property
    def parent(self) -> dict:
        return self._decoded("parent")

    @property
    def g(self) -> dict:
        return self._decoded("g")

    def __repr__(self) -> str:
        label = self.space.node_label
        if self.found:
            route = "-".join(label(n) for n in self.path)
            body = f"path {route}, cost {self.cost:g}"
        else:
            body = "goal not reachable" if self.goal is not None else "no goal (full sweep)"
        return (f"SearchResult({self.algorithm} {label(self.start)} → "
                f"{'' if self.goal is None else label(self.goal)}: {body}, "
                f"{self.expansions} expansions)")


class TreeSearchResult(SearchResult):
    """A BFS or DFS result: the search keeps no g, so each node's g (the cost of
    its tree path) is worked out from the back-pointers when first read."""

    def _g_numbers(self) -> dict:
        return tree_sums(self._raw["parent"], self._cost_of)

    def __init__(self, query: Query, path: list, cost: float, expanded: list, parent: dict) -> None:
        super().__init__(query, path, cost, expanded, parent, {})
        self._cost_of = query.table.cost


class WavefrontResult(SearchResult):
    """A wavefront result; ``numbers`` is the numbered grid (obstacles 1, the goal 2).

    Its ``parent`` and ``g`` hold the path walked downhill from the start.
    """

    def __init__(self, query: Query, path: list, expanded: list, parent: dict, numbers) -> None:
        g = {path[0]: 0.0} if path else {}
        for a, b in zip(path, path[1:]):
            g[b] = g[a] + query.table.cost(a, b)
        super().__init__(query, path, g[path[-1]] if path else math.inf, expanded, parent, g)
        self.numbers = numbers


def _zero(u) -> float:
    return 0.0


@dataclass(frozen=True)
class Query:
    """One search's question, checked once: what the cores take and what builds the result.

    ``start`` and ``goal`` are numbers of the space's move table (the cores'
    numbering; ``goal=None``: search everything reachable), ``start_node`` and
    ``goal_node`` the nodes as the caller named them, ``h`` the heuristic as a
    function of the numbers (h = 0 unless given), ``decode`` a number's node,
    ``trace`` the recorder (None: not recording).
    """

    algorithm: str
    space: Any
    table: Any
    start_node: Any
    goal_node: Any
    start: Any
    goal: Any
    h: Callable[[Any], float] = _zero
    trace: Any = None
    decode: Callable[[Any], Any] = None  # None: the table's own (table.node)

    def __post_init__(self) -> None:
        if self.decode is None:
            object.__setattr__(self, "decode", self.table.node)

    def moves(self, u) -> tuple:
        """The moves out of number ``u``: ``(d, cost)``, to ``u + d`` (see MoveTable)."""
        return self.table.moves[self.table.kind[u]]

    def with_heuristic(self, h_of_index: Callable[[Any], float]) -> Query:
        """This query with ``h`` (a function of the space's indices) as its heuristic."""
        names = self.table.names
        h = h_of_index if names is None else (lambda u: h_of_index(names[u]))
        return replace(self, h=h)

    def result(self, found: bool, parent: dict, expanded: list, g: dict | None = None):
        """The :class:`SearchResult` of a search that kept ``parent`` (and ``g``, unless BFS/DFS)."""
        path = walk_back(parent, self.goal) if found else []
        if g is None:
            cost = _path_cost(self.table, path) if found else math.inf
            return TreeSearchResult(self, path, cost, expanded, parent)
        return SearchResult(self, path, g[self.goal] if found else math.inf, expanded, parent, g)


def ask(algorithm: str, space, start, goal, trace, costs: str = "finite") -> Query:
    """Check a search's arguments before any work and number them: its :class:`Query`.

    ``costs``: ``"finite"`` refuses negative, infinite and overflowing edge costs
    (Dijkstra, A*); ``"sums"`` (BFS, DFS) only costs so large that a path's cost
    could overflow.  A* and the wavefront need a goal; the others search
    everything reachable when ``goal`` is None.
    """
    trace = check_trace(trace)
    algorithm = Algorithm(algorithm)
    start, goal, s, t = prepare(space, start, goal, algorithm.title,
                                need_goal=algorithm in (Algorithm.ASTAR, Algorithm.WAVEFRONT),
                                check_costs=costs == "finite", check_sums=costs == "sums")
    table = space.move_table()
    rec = Trace(algorithm, table.node, space.node_label, start, goal) if trace else None
    return Query(algorithm, space, table, start, goal, table.number(s),
                 None if t is None else table.number(t), trace=rec)




def walk_back(parent: dict, goal) -> list:
    """Follow back-pointers from ``goal`` to the start; the path start→goal."""
    path = [goal]
    while parent[path[-1]] is not None:
        path.append(parent[path[-1]])
    path.reverse()
    return path


def check_space(space, algorithm: str) -> None:
    """Refuse anything but a lecturekit Graph or GridMap as the space to search."""
    from lecturekit.graphs import Graph
    from lecturekit.grids import GridMap

    if not isinstance(space, (Graph, GridMap)):
        kind = type(space)
        package = kind.__module__.split(".")[0]
        name = kind.__qualname__ if package == "builtins" else f"{package}.{kind.__qualname__}"
        fix = "build one with Graph.from_edges(...) or GridMap.from_text(...)"
        if package == "networkx":
            fix = "convert a networkx graph with Graph.from_networkx(G)"
        elif package == "numpy":
            fix = "make an occupancy array a grid with GridMap(array)"
        raise InvalidInputError(f"{algorithm} searches a lecturekit Graph or GridMap, got {name}; {fix}")


def check_trace(trace) -> bool:
    """``trace=`` as a bool (only True or False)."""
    return boolean("trace", trace, "pass trace=True to record every step, or False (the default)")


def prepare(space, start, goal, algorithm: str, *, need_goal: bool = True,
            check_costs: bool = True, check_sums: bool = False):
    """Check a search's arguments before any work; return internal start and goal.

    ``check_costs``: refuse negative, infinite and overflowing edge costs
    (Dijkstra, A*); ``check_sums`` (BFS, DFS): refuse only costs so large that
    the path's cost could overflow.
    """
    check_space(space, algorithm)
    start = space.require_node(start, "start")
    if goal is None:
        if need_goal:
            raise InvalidInputError(f"{algorithm} needs a goal; pass goal=...")
    else:
        goal = space.require_node(goal, "goal")
    if check_costs:
        space.check_costs(algorithm)
    elif check_sums:
        space.check_costs(algorithm, sums_only=True)
    s = space.index(start)
    t = None if goal is None else space.index(goal)
    return start, goal, s, t


def tree_sums(parent: dict, step, zero=0.0) -> dict:
    """For every node of a search tree, the sum of ``step(p, v)`` over the
    tree's edges from the root to it (with ``step`` = edge cost: its g; with
    ``step`` = 1 and ``zero=0``: its depth)."""
    total: dict = {}
    for v, p in parent.items():
        chain = []
        while v not in total:  # climb to a node whose sum is known (or the root)
            if p is None:
                total[v] = zero
                break
            chain.append(v)
            v, p = p, parent[p]
        for x in reversed(chain):
            total[x] = total[parent[x]] + step(parent[x], x)
    return total


def _path_cost(table, path: list) -> float:
    cost = 0.0
    for u, v in zip(path, path[1:]):
        cost += table.cost(u, v)
    return cost
