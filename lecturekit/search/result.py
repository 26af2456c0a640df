"""What a search returns, and the input checks every search shares."""

from __future__ import annotations

import math
from typing import Any

from lecturekit._validate import boolean
from lecturekit.errors import InvalidInputError
from lecturekit.search.trace import Trace

__all__ = ["SearchResult", "prepare"]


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
    """

    def __init__(self, algorithm: str, space, start, goal, *, found: bool, path_idx: list,
                 cost: float, expanded_idx: list, parent_idx: dict, g_idx: dict,
                 trace: Trace | None = None, extra: dict | None = None) -> None:
        self.algorithm = algorithm
        self.start = start
        self.goal = goal
        self.found = found
        self.cost = cost
        self.trace = trace
        self._space = space
        self._path_idx = path_idx
        self._expanded_idx = expanded_idx
        self._parent_idx = parent_idx
        self._g_idx = g_idx
        self._cache: dict[str, Any] = {}
        for k, v in (extra or {}).items():
            setattr(self, k, v)

    # Grids search on flat indices; these turn them back into (row, col) on first use.
    def _decoded(self, name: str, make):
        if name not in self._cache:
            self._cache[name] = make()
        return self._cache[name]

    @property
    def path(self) -> list:
        node = self._space.node
        return self._decoded("path", lambda: [node(i) for i in self._path_idx])

    @property
    def expanded(self) -> list:
        node = self._space.node
        return self._decoded("expanded", lambda: [node(i) for i in self._expanded_idx])

    @property
    def expansions(self) -> int:
        """How many expansions the search made (``len(expanded)``)."""
        return len(self._expanded_idx)

    @property
    def parent(self) -> dict:
        node = self._space.node

        def make():
            return {node(k): (None if v is None else node(v)) for k, v in self._parent_idx.items()}

        return self._decoded("parent", make)

    @property
    def g(self) -> dict:
        node = self._space.node

        def make():
            g_idx = self._g_idx() if callable(self._g_idx) else self._g_idx  # BFS/DFS: work it out
            return {node(k): v for k, v in g_idx.items()}

        return self._decoded("g", make)

    def __repr__(self) -> str:
        label = self._space.node_label
        if self.found:
            route = "-".join(label(n) for n in self.path)
            body = f"path {route}, cost {self.cost:g}"
        else:
            body = "goal not reachable" if self.goal is not None else "no goal (full sweep)"
        return (f"SearchResult({self.algorithm} {label(self.start)} → "
                f"{'' if self.goal is None else label(self.goal)}: {body}, "
                f"{self.expansions} expansions)")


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


def numbered(space, s, t):
    """The space's move table, and ``s``/``t`` (space indices) as its numbers."""
    table = space.move_table()
    return table, table.number(s), (None if t is None else table.number(t))


def numbered_h(table, h):
    """``h`` (a function of the space's indices) as a function of the table's numbers."""
    if h is None or table.names is None:
        return h
    names = table.names
    return lambda u: h(names[u])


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


def finish(algorithm: str, space, table, start, goal, s, t, found, g, parent, expanded,
           trace, extra=None) -> SearchResult:
    """Package the bookkeeping of a search as a :class:`SearchResult`.

    ``s``, ``t`` and the keys of ``g``/``parent`` are numbers of ``table``
    (the space's :class:`~lecturekit.graphs.MoveTable`); ``g=None`` (BFS,
    DFS) means each node's g is the cost of its tree path, worked out only
    if asked for.
    """
    if found:
        path = walk_back(parent, t)
        cost = g[t] if g is not None else _path_cost(table, path)
    else:
        path, cost = [], math.inf
    if g is None:
        def g(tree=parent):
            return _renumber(table, tree_sums(tree, table.cost))
    else:
        g = _renumber(table, g)
    if table.names is not None:  # a graph: back from numbers to its nodes
        names = table.names
        path = [names[u] for u in path]
        expanded = [names[u] for u in expanded]
        parent = {names[v]: (None if p is None else names[p]) for v, p in parent.items()}
    return SearchResult(algorithm, space, start, goal, found=found, path_idx=path, cost=cost,
                        expanded_idx=expanded, parent_idx=parent, g_idx=g, trace=trace,
                        extra=extra)


def _path_cost(table, path: list) -> float:
    cost = 0.0
    for u, v in zip(path, path[1:]):
        cost += table.cost(u, v)
    return cost


def _renumber(table, values: dict) -> dict:
    if table.names is None:
        return values
    names = table.names
    return {names[u]: x for u, x in values.items()}
