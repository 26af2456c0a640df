"""The problems a student's own search is run on, and the object it is given.

:func:`search_problems` lists, for one algorithm, the lecture's graphs first
(so that feedback speaks of the board) and then seeded *hidden* variants the
student never sees.  Each is a :class:`ProblemSpec`; :class:`SearchProblem`
is the object the student's function receives.

What the student's function sees
--------------------------------
``problem.start``, ``problem.goal``
    The nodes (graph problems: names such as ``"A"``; grid problems:
    ``(row, col)`` cells).
``problem.neighbors(u)``
    A new list of ``(v, cost)`` pairs, in the problem's fixed order (a
    graph's insertion order; on a grid north, east, south, west, then the
    diagonals NE, SE, SW, NW).  BFS and DFS problems have cost 1 on every
    graph edge.
``problem.h(u)``
    The heuristic (0 everywhere on BFS, DFS and Dijkstra problems).
``problem.expand(u)``
    Records "u is taken off OPEN and expanded now": the one call a student
    must make, once per expansion, *before* looking at u's neighbours.
``problem.push(v, g=None, parent=None)``
    May record "v is put on OPEN (the frontier) with cost g, reached from
    parent"; when the g values are given they are checked too.

**The recorder.**  Both calls go to the same recorder protocol the
library's loops use (:mod:`lecturekit.search.trace`): ``expand(u)`` calls
``problem.trace.expand(u)`` and ``push(v, g)`` calls
``problem.trace.push(v, g, h(v), parent)`` (``parent`` is ``None`` when the
student does not give it; an informed problem records a missing g as nan).
So ``problem.trace`` is a :class:`~lecturekit.search.trace.Trace` that
replays like the library's own: ``problem.trace.state_at(k)`` is what the
student's OPEN and CLOSED held after their k-th expansion.

A run that expands more than :attr:`SearchProblem.limit` nodes is stopped
with :class:`ExpansionLimit` (a ``BaseException``, so an ``except
Exception`` in the student's code does not swallow it): every correct search
stops well before.

>>> spec = search_problems("dijkstra")[0]
>>> spec.title
"the lecture's A–F graph (start A, goal F)"
>>> p = SearchProblem(spec)
>>> p.start, p.goal, p.neighbors("A"), p.h("A")
('A', 'F', [('B', 2.0), ('C', 1.0)], 0.0)
>>> p.push("A", 0); p.expand("A"); p.push("C", 1.0)
>>> p.trace.state_at(1).open_nodes, p.expanded
(['C'], ['A'])
"""

from __future__ import annotations

import math
import numbers
from collections import deque
from dataclasses import dataclass, field
from functools import cache
from heapq import heappop, heappush
from typing import Any

import numpy as np

from lecturekit._validate import shown
from lecturekit.errors import InvalidInputError
from lecturekit.graphs import Graph
from lecturekit.grids import GridMap
from lecturekit.search.trace import Trace

__all__ = ["SearchProblem", "ProblemSpec", "ExpansionLimit", "search_problems", "grid_problem",
           "ALGORITHMS", "reference_result"]

#: The searches a student can write, and how feedback names them.
ALGORITHMS = {"bfs": "BFS", "dfs": "DFS", "dijkstra": "Dijkstra", "astar": "A*"}
INF = math.inf
_LETTERS = "ABCDEFGHJKLMNPQRSTUVWXYZ"


class ExpansionLimit(BaseException):
    """Raised by :meth:`SearchProblem.expand` when a run expands far more nodes than any correct one."""


@dataclass(frozen=True, eq=False)
class ProblemSpec:
    """One problem: the space, where to go, and how feedback names it.

    ``adjacency`` maps every node to a tuple of ``(v, cost)`` pairs in the
    problem's order; ``heuristic`` has a value for every node.  ``space`` is
    the same problem as a :class:`~lecturekit.graphs.Graph` or
    :class:`~lecturekit.grids.GridMap`, for the library's reference search.
    """

    key: str
    title: str
    family: str
    algorithm: str
    adjacency: dict
    start: Any
    goal: Any
    heuristic: dict
    space: Any
    hidden: bool = False
    grid: bool = False
    index: dict = field(default_factory=dict)  # node -> position in the node order

    def label(self, n) -> str:
        """How a node is written: ``A``, or ``(2, 3)`` for a cell."""
        if self.grid and isinstance(n, tuple) and len(n) == 2:
            return f"({n[0]}, {n[1]})"
        return str(n)

    @property
    def nodes(self) -> list:
        return list(self.adjacency)

    @property
    def informed(self) -> bool:
        return self.algorithm in ("dijkstra", "astar")

    @property
    def limit(self) -> int:
        """The most expansions a run may make (a correct one makes at most one per node here)."""
        return 3 * len(self.adjacency) + 20

    def has_edge(self, u, v) -> bool:
        return any(w == v for w, _ in self.adjacency.get(u, ()))

    def cost(self, u, v) -> float:
        for w, c in self.adjacency.get(u, ()):
            if w == v:
                return c
        return INF


class SearchProblem:
    """What a student's search function is given (see the module's notes).

    Parameters
    ----------
    spec : ProblemSpec
    order : dict, optional
        ``{node: rank}``: list each node's neighbours by this rank (stable;
        nodes without one last).  The checker uses it to run its wrong
        variants in the order a student's run chose, never for the student.
    """

    def __init__(self, spec: ProblemSpec, order: dict | None = None) -> None:
        self._spec = spec
        self._adj = spec.adjacency
        if order is not None:
            last = len(order) + 1
            self._adj = {u: tuple(sorted(nbrs, key=lambda vc: order.get(vc[0], last)))
                         for u, nbrs in spec.adjacency.items()}
        self._h = spec.heuristic
        self._informed = spec.informed
        self.trace = Trace(spec.algorithm, label=spec.label, start=spec.start, goal=spec.goal)
        # the start is on OPEN before the search begins (as in every library trace)
        if self._informed:
            self.trace.push(spec.start, 0.0, spec.heuristic[spec.start])
        else:
            self.trace.push(spec.start)
        #: the nodes expanded, in order, as recorded
        self.expanded: list = []
        #: ``(k, v, g, parent)`` for each push: k = the number of expansions before it
        self.pushes: list = []
        self.limit = spec.limit

    @property
    def start(self):
        """Where the search starts."""
        return self._spec.start

    @property
    def goal(self):
        """The node to reach."""
        return self._spec.goal

    def __repr__(self) -> str:
        kind = "grid cells (row, col)" if self._spec.grid else "nodes"
        return (f"SearchProblem(start={self._spec.label(self.start)}, goal={self._spec.label(self.goal)}, "
                f"{len(self._adj)} {kind})")

    # ---------------------------------------------------------------- reading
    def neighbors(self, u) -> list:
        """``[(v, cost), ...]`` leaving ``u``, in the problem's fixed order (a new list each call)."""
        try:
            return list(self._adj[u])
        except (KeyError, TypeError):
            return list(self._adj[self._node(u, "neighbors")])

    def h(self, u) -> float:
        """The heuristic's estimate of the cost from ``u`` to the goal (0 on uninformed problems)."""
        try:
            return self._h[u]
        except (KeyError, TypeError):
            return self._h[self._node(u, "h")]

    # ---------------------------------------------------------------- recording
    def expand(self, u) -> None:
        """Record that ``u`` is taken off OPEN and expanded now (call it once per expansion)."""
        if not _known(u, self._adj):
            u = self._node(u, "expand")
        if len(self.expanded) >= self.limit:
            raise ExpansionLimit(
                f"more than {self.limit} expansions: far more than a correct search makes here")
        self.expanded.append(u)
        self.trace.expand(u)

    def push(self, v, g=None, parent=None) -> None:
        """Record that ``v`` is put on OPEN with cost ``g`` (optional), reached from ``parent`` (optional)."""
        if not _known(v, self._adj):
            v = self._node(v, "push")
        if parent is not None and not _known(parent, self._adj):
            parent = self._node(parent, "push's parent")
        if g is not None and not _is_number(g):
            raise InvalidInputError(
                f"push({self._spec.label(v)}, g): g must be a number, got {shown(g)}; pass the cost "
                "from the start, e.g. problem.push(v, g[v])")
        value = None if g is None else float(g)
        if len(self.pushes) > 50 * self.limit:
            raise ExpansionLimit(f"more than {50 * self.limit} pushes: far more than a correct search makes")
        self.pushes.append((len(self.expanded), v, value, parent))
        if not self.expanded and v == self.start and len(self.pushes) == 1:
            return  # the trace holds the start already
        if self._informed:
            self.trace.push(v, math.nan if value is None else value, self._h[v], parent)
        else:
            self.trace.push(v, value, None, parent)

    # ---------------------------------------------------------------- helpers
    def _node(self, u, where: str):
        """``u`` as a node of this problem (a cell given as a list or numpy pair becomes a tuple)."""
        spec = self._spec
        if spec.grid and isinstance(u, (list, tuple, np.ndarray)) and len(u) == 2 \
                and all(_is_whole(x) for x in u):
            cell = (int(u[0]), int(u[1]))
            if cell in self._adj:
                return cell
        if _hashable(u) and u in self._adj:
            return u
        what = ("a free cell of this grid, given as (row, col)" if spec.grid
                else "a node of this problem")
        fix = ("use the cells that problem.start and problem.neighbors give"
               if spec.grid else "use the nodes that problem.start and problem.neighbors give")
        raise InvalidInputError(f"{where}({shown(u)}): {shown(u)} is not {what}; {fix}")


def _known(u, adjacency) -> bool:
    """True if ``u`` is a node of ``adjacency`` as it is (a tuple of numpy ints counts)."""
    try:
        return u in adjacency
    except TypeError:  # unhashable: a list, an array
        return False


def _hashable(x) -> bool:
    try:
        hash(x)
    except TypeError:
        return False
    return True


def _is_whole(x) -> bool:
    return isinstance(x, (numbers.Integral, np.integer)) and not isinstance(x, (bool, np.bool_))


def _is_number(x) -> bool:
    if isinstance(x, (bool, np.bool_)):
        return False
    if not isinstance(x, (numbers.Real, np.integer, np.floating)):
        return False
    try:
        return not math.isnan(float(x))
    except (TypeError, ValueError, OverflowError):
        return False


# ---------------------------------------------------------------------- building problems
def _spec_from_graph(key, title, family, algorithm, graph: Graph, start, goal, heuristic=None,
                     hidden=False, unit=False) -> ProblemSpec:
    adjacency = {u: tuple((v, 1.0 if unit else float(c)) for v, c in graph.neighbors(u))
                 for u in graph.nodes}
    if unit:
        graph = Graph.from_adjacency({u: list(nbrs) for u, nbrs in adjacency.items()},
                                     directed=graph.directed)
    h = {u: 0.0 for u in adjacency}
    if algorithm == "astar":
        table = heuristic if heuristic is not None else graph.heuristic
        h.update({u: float(table.get(u, 0.0)) for u in adjacency})
        graph = graph.copy()
        graph.set_heuristic(h)
    return ProblemSpec(key, title, family, algorithm, adjacency, start, goal, h, graph, hidden,
                       False, {u: k for k, u in enumerate(adjacency)})


def _spec_from_grid(key, title, family, algorithm, grid: GridMap, start, goal, hidden=True) -> ProblemSpec:
    adjacency = {cell: tuple((v, float(c)) for v, c in grid.neighbors(cell)) for cell in grid.free_cells}
    h = {u: 0.0 for u in adjacency}
    if algorithm == "astar":
        hf = grid.heuristic_function(goal)
        h = {u: float(hf(grid.index(u))) for u in adjacency}
    return ProblemSpec(key, title, family, algorithm, adjacency, start, goal, h, grid, hidden, True,
                       {u: k for k, u in enumerate(adjacency)})


def _lecture(algorithm: str) -> list[ProblemSpec]:
    from lecturekit import examples

    unit = algorithm in ("bfs", "dfs")
    af, sg, an = examples.dijkstra_af(), examples.astar_sg(), examples.astar_an()
    boards = [("A–F", af), ("S–G", sg), ("A–N", an)]
    if algorithm == "astar":
        boards = boards[1:]
    out = []
    for name, ex in boards:
        title = f"the lecture's {name} graph (start {ex.start}, goal {ex.goal})"
        if algorithm == "dijkstra" and name != "A–F":
            title = (f"the lecture's {name} graph searched without its heuristic "
                     f"(start {ex.start}, goal {ex.goal})")
        out.append(_spec_from_graph(f"lecture {name}", title, "lecture", algorithm, ex.graph,
                                    ex.start, ex.goal, hidden=False, unit=unit))
    return out


def _random_graph(rng, n: int, extra: int, costs, names: list) -> dict:
    """An undirected connected graph: a random tree plus ``extra`` edges, costs drawn from ``costs``."""
    edges = []
    have = set()
    for i in range(1, n):
        j = int(rng.integers(max(0, i - 3), i))  # a tree with long branches
        edges.append((i, j))
        have.add(frozenset((i, j)))
    tries = 0
    while len(edges) < n - 1 + extra and tries < 1000:
        tries += 1
        i, j = (int(x) for x in rng.integers(0, n, size=2))
        if i == j or frozenset((i, j)) in have:
            continue
        edges.append((i, j))
        have.add(frozenset((i, j)))
    order = rng.permutation(len(edges))
    adjacency: dict = {names[k]: [] for k in range(n)}
    for e in order:
        i, j = edges[int(e)]
        c = float(costs[int(rng.integers(0, len(costs)))])
        adjacency[names[i]].append((names[j], c))
        adjacency[names[j]].append((names[i], c))
    return adjacency


def _distances(adjacency: dict, source) -> dict:
    """Cheapest cost from ``source`` to every node (undirected graphs: also the cost to it)."""
    dist = {source: 0.0}
    heap = [(0.0, 0, source)]
    n = 1
    while heap:
        d, _, u = heappop(heap)
        if d > dist[u]:
            continue
        for v, c in adjacency[u]:
            if d + c < dist.get(v, INF):
                dist[v] = d + c
                heappush(heap, (d + c, n, v))
                n += 1
    return dist


def _hops(adjacency: dict, source) -> dict:
    depth = {source: 0}
    queue = deque([source])
    while queue:
        u = queue.popleft()
        for v, _ in adjacency[u]:
            if v not in depth:
                depth[v] = depth[u] + 1
                queue.append(v)
    return depth


#: The hidden families' base seeds (``search_problems(..., seed=s)`` adds s).
SEEDS = {"ties": 11, "spread": 41, "zero": 23, "unreachable": 37, "grid4": 5, "grid8": 8,
         "cycles": 13, "tree": 29}

_FAMILY_WORDS = {
    "ties": "a graph with many ties",
    "cycles": "a graph with many cycles",
    "tree": "a graph with long branches and few cycles",
    "spread": "a graph with very different edge costs",
    "zero": "a graph with zero-cost edges",
    "unreachable": "a graph whose goal cannot be reached",
    "grid4": "a 4-connected grid; nodes are (row, col) cells",
    "grid8": "an 8-connected grid; nodes are (row, col) cells",
}


def _hidden_graph(family: str, algorithm: str, seed: int, number: int, total: int) -> ProblemSpec:
    rng = np.random.default_rng(seed)
    unit = algorithm in ("bfs", "dfs")
    names = [str(x) for x in rng.permutation(list(_LETTERS))]
    if family == "ties":
        n, extra, costs = 10, 8, (1, 2)
    elif family == "cycles":
        n, extra, costs = 11, 10, (1,)
    elif family == "tree":
        n, extra, costs = 12, 2, (1,)
    elif family == "spread":
        n, extra, costs = 10, 9, (1, 2, 4, 7, 9)
    elif family == "zero":
        n, extra, costs = 9, 7, (0, 0, 1, 2, 3)
    else:  # unreachable: two parts, the goal in the smaller
        n, extra, costs = 10, 7, (1, 2, 3)
    adjacency = _random_graph(rng, n, extra, costs, names)
    start = names[0]
    hops = _hops(adjacency, start)
    far = max(hops.values())
    goal = next(u for u in adjacency if hops[u] == far)
    if family == "unreachable":
        # cut the goal's side off: every edge between the 3 nodes nearest the goal and the rest
        near = sorted(adjacency, key=lambda u: (_hops(adjacency, goal)[u], names.index(u)))[:3]
        if start in near:
            near.remove(start)
        side = set(near)
    dist = _distances(adjacency, goal)
    alpha = 1.0 if family == "ties" else 0.5  # the exact cost to go makes every optimal path a tie
    h = {u: alpha * dist.get(u, 0.0) for u in adjacency}  # a fraction of the true cost: consistent
    if family == "unreachable":
        adjacency = {u: [(v, c) for v, c in nbrs if (u in side) == (v in side)]
                     for u, nbrs in adjacency.items()}
    if unit:
        adjacency = {u: [(v, 1.0) for v, _ in nbrs] for u, nbrs in adjacency.items()}
    graph = Graph.from_adjacency(adjacency)
    title = f"hidden problem {number} of {total} ({_FAMILY_WORDS[family]})"
    return _spec_from_graph(f"hidden {family}", title, family, algorithm, graph, start, goal,
                            heuristic=h, hidden=True)


def _tells_lowering_apart(spec: ProblemSpec) -> bool:
    """True if on ``spec`` a g never lowered changes the expansion order *and* the first
    back-pointer gives a dearer path (so those two mistakes are told apart)."""
    from lecturekit.exercises.mutants import g_never_lowered, path_from_first_parent

    ref = reference_result(spec)
    lazy = SearchProblem(spec)
    g_never_lowered(lazy)
    first = SearchProblem(spec)
    path = path_from_first_parent(first)
    dearer = path is not None and sum(spec.cost(a, b) for a, b in zip(path, path[1:])) > ref.cost + 1e-9
    return ref.found and lazy.expanded != ref.expanded and dearer


def _hidden_grid(family: str, algorithm: str, seed: int, number: int, total: int) -> ProblemSpec:
    connectivity = 4 if family == "grid4" else 8
    rows, cols = (7, 9) if connectivity == 4 else (8, 8)
    start, goal = (0, 0), (rows - 1, cols - 1)
    for k in range(100):  # the first seeded map whose goal can be reached
        grid = GridMap.random(rows, cols, density=0.3, seed=seed + 101 * k, connectivity=connectivity,
                              keep_free=[start, goal])
        if goal in _hops({c: [(v, 1) for v, _ in grid.neighbors(c)] for c in grid.free_cells}, start):
            break
    title = f"hidden problem {number} of {total} ({_FAMILY_WORDS[family]})"
    return _spec_from_grid(f"hidden {family}", title, family, algorithm, grid, start, goal)


def _families(algorithm: str) -> list[str]:
    if algorithm in ("bfs", "dfs"):
        return ["cycles", "tree", "unreachable", "grid4", "grid8"]
    return ["ties", "spread", "zero", "unreachable", "grid4", "grid8"]


@cache
def _problems(algorithm: str, seed: int) -> tuple[ProblemSpec, ...]:
    lecture = _lecture(algorithm)
    families = _families(algorithm)
    hidden = []
    for k, family in enumerate(families, start=1):
        s = SEEDS[family] + seed
        make = _hidden_grid if family.startswith("grid") else _hidden_graph
        spec = make(family, algorithm, s, k, len(families))
        if family == "spread":  # the family where lowering a g must matter
            for attempt in range(1, 200):
                if _tells_lowering_apart(spec):
                    break
                spec = make(family, algorithm, s + 1000 * attempt, k, len(families))
        hidden.append(spec)
    return tuple(lecture + hidden)


def search_problems(algorithm: str, seed: int = 0) -> list[ProblemSpec]:
    """The problems a student's ``algorithm`` is checked on: the lecture's, then hidden variants.

    ``seed`` shifts the hidden variants' seeds (the same seed, the same problems).

    >>> [p.key for p in search_problems("astar")]  # doctest: +NORMALIZE_WHITESPACE
    ['lecture S–G', 'lecture A–N', 'hidden ties', 'hidden spread', 'hidden zero', 'hidden unreachable',
     'hidden grid4', 'hidden grid8']
    """
    if algorithm not in ALGORITHMS:
        names = ", ".join(repr(a) for a in ALGORITHMS)
        raise InvalidInputError(f"algorithm must be one of {names}, got {shown(algorithm)}")
    return list(_problems(algorithm, int(seed)))


def grid_problem(grid, start=None, goal=None, algorithm: str = "astar",
                 title: str | None = None) -> ProblemSpec:
    """A problem on a grid the student can see, for ``check_search(..., problems=[...])``.

    ``start`` and ``goal`` default to the grid's own (``S`` and ``G`` of a text
    map).  Its heuristic is the grid's (Manhattan when 4-connected, octile when
    8-connected; 0 unless ``algorithm="astar"``).  It is not hidden: the
    student has the map, so feedback may quote its values.

    >>> from lecturekit import GridMap
    >>> spec = grid_problem(GridMap.from_text("S.#\\n..G", connectivity=8))
    >>> spec.start, spec.goal, spec.grid, spec.hidden, round(spec.heuristic[(0, 0)], 3)
    ((0, 0), (1, 2), True, False, 2.414)
    """
    if not isinstance(grid, GridMap):
        raise InvalidInputError(f"grid_problem needs a GridMap, got {shown(grid)}; "
                                "make one with GridMap.from_text(...) or GridMap(occupancy)")
    if algorithm not in ALGORITHMS:
        names = ", ".join(repr(a) for a in ALGORITHMS)
        raise InvalidInputError(f"algorithm must be one of {names}, got {shown(algorithm)}")
    start = grid.require_free(grid.start if start is None else start, "start")
    goal = grid.require_free(grid.goal if goal is None else goal, "goal")
    rows, cols = grid.shape
    title = title or (f"your {rows} x {cols} map ({grid.connectivity}-connected, start {start}, "
                      f"goal {goal})")
    return _spec_from_grid(f"visible grid {rows}x{cols}", title, f"grid{grid.connectivity}", algorithm,
                           grid, start, goal, hidden=False)


def reference_result(spec: ProblemSpec):
    """The library's own search on ``spec`` (a :class:`~lecturekit.search.result.SearchResult`)."""
    from lecturekit.search import astar, bfs, dfs, dijkstra

    run = {"bfs": bfs, "dfs": dfs, "dijkstra": dijkstra, "astar": astar}[spec.algorithm]
    return run(spec.space, spec.start, spec.goal, trace=True)
