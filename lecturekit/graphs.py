"""A small weighted graph: the network of paths the lecture searches.

A :class:`Graph` stores, for every node, its neighbours in the order they were
added.  That order is the order every search in :mod:`lecturekit.search` looks
at them, and with it every run, table and widget is the same each time.

Examples
--------
>>> g = Graph.from_edges([("A", "B", 2), ("A", "C", 1), ("C", "D", 3)])
>>> list(g.neighbors("A"))
[('B', 2.0), ('C', 1.0)]
>>> g.cost("D", "C")          # undirected unless asked otherwise
3.0
>>> len(g), g.number_of_edges()
(4, 3)
"""

from __future__ import annotations

import math
import numbers
import sys
from collections.abc import Hashable, Iterable, Mapping
from typing import Any

import numpy as np

from lecturekit._validate import boolean, finite, is_real, items, mapping, shown
from lecturekit.errors import EdgeCostError, HeuristicError, InvalidInputError, NodeNotFoundError


class MoveTable:
    """Every move of a graph or grid, in the form the searches' inner loops read.

    The moves out of node number ``u`` are ``(u + d, cost) for d, cost in
    moves[kind[u]]``: each move is stored as an *offset* ``d`` from ``u``'s
    number.  On a grid the offset of "one row up" is the same for every cell,
    so one tuple of moves serves all cells with the same open moves and
    ``kind[u]`` is a byte saying which; a graph numbers its nodes 0, 1, 2, ...
    and keeps one tuple per node (``kind[u] = u``).  Reading the table is a
    lookup and an addition, where calling ``neighbors(u)`` would build a list
    per expansion -- the difference is most of a search's time on a big grid.

    A grid's numbers are its flat indices; a graph's are positions in
    ``names``.  ``number``/``index`` convert between the two, ``node(u)`` is
    the node a number stands for (a grid cell as ``(row, col)``).
    """

    __slots__ = ("kind", "moves", "node", "names", "_ids")

    def __init__(self, kind, moves, node, names: list | None = None) -> None:
        self.kind = kind
        self.moves = moves
        self.node = node
        self.names = names  # None: the numbers are the space's own indices
        self._ids = None if names is None else {n: k for k, n in enumerate(names)}

    def number(self, i):
        """The number of the space's index ``i``."""
        return i if self._ids is None else self._ids[i]

    def index(self, u):
        """The space's index of number ``u``."""
        return u if self.names is None else self.names[u]

    def cost(self, u, v) -> float:
        """The cost of the move ``u -> v`` (numbers)."""
        d = v - u
        return next(c for e, c in self.moves[self.kind[u]] if e == d)


__all__ = ["Graph"]

Node = Hashable

#: The largest cost of a path, and the largest heuristic value, a search accepts:
#: with g and h each at most half the largest float, g + h never overflows to inf.
LARGEST = sys.float_info.max / 2


def _as_cost(u: Node, v: Node, w: Any) -> float:
    """Return ``w`` as a float, refusing anything that is not a number, NaN or -inf."""
    if not is_real(w):
        raise EdgeCostError(
            f"edge {shown(u)}-{shown(v)} has cost {shown(w)}, which is not a number; "
            "give a number such as 1 or 2.5"
        )
    try:
        w = float(w)
    except OverflowError:  # an int beyond float range, e.g. 10**400
        raise EdgeCostError(
            f"edge {shown(u)}-{shown(v)} has cost {shown(w)}, too large to compute with; "
            "scale all the costs down (divide them by the same number)"
        ) from None
    if math.isnan(w):
        raise EdgeCostError(
            f"edge {shown(u)}-{shown(v)} has cost nan; give a real number such as 1 or 2.5"
        )
    if w == -math.inf:
        raise EdgeCostError(
            f"edge {shown(u)}-{shown(v)} has cost -inf; give a finite number "
            "(math.inf blocks an edge)"
        )
    return w


def _check_node(n: Any) -> None:
    """Refuse what cannot be a node: None, a bool, NaN, anything unhashable."""
    if n is None:
        raise InvalidInputError("None cannot be a node; use a string, number or tuple")
    if isinstance(n, (bool, np.bool_)):
        raise InvalidInputError(
            f"{n!r} cannot be a node (True and False are equal to 1 and 0); "
            "use a string, number or tuple"
        )
    try:
        hash(n)
    except TypeError:
        hint = ""
        if isinstance(n, list):
            hint = f" (a list cannot be a node: write the tuple {shown(tuple(n))})"
        raise InvalidInputError(
            f"node {shown(n)} cannot be used as a node because it is unhashable{hint}; "
            "use a string, number or tuple"
        ) from None
    if isinstance(n, numbers.Real) and not isinstance(n, numbers.Integral) and math.isnan(n):
        raise InvalidInputError(
            "nan cannot be a node (it is not equal to itself, so it could never be found); "
            "use a string, number or tuple"
        )


def heuristic_value(node: Any, value: Any, *, returned: bool = False) -> float:
    """``value`` as a heuristic value (a float, 0 <= h <= :data:`LARGEST`), or a
    :class:`HeuristicError` that names the node and shows the value.

    ``returned=True`` words it for a value a heuristic *function* returned.
    """
    where = f"h({shown(node)})"
    if not is_real(value):
        if returned:
            raise HeuristicError(
                f"{where} returned {shown(value)}; the heuristic must return a number >= 0"
            )
        raise HeuristicError(f"{where} = {shown(value)} is not a number; give a number >= 0")
    try:
        h = float(value)
    except OverflowError:  # an int beyond float range, e.g. 10**400 (or below it)
        h = sys.float_info.max if value > 0 else -1.0
    if math.isnan(h) or h < 0 or h == math.inf:
        raise HeuristicError(
            f"{where} = {shown(value)}; a heuristic value must be finite and >= 0"
        )
    if h > LARGEST:
        raise HeuristicError(
            f"{where} = {shown(value)} is too large: g + h could overflow to inf; "
            "scale the heuristic (and the costs) down"
        )
    return h


def checked_heuristic(fn, decode) -> Any:
    """``h(i) = fn(decode(i))``, refusing anything but a number 0 <= h <= :data:`LARGEST`.

    The check is a type test and one comparison when ``fn`` returns a float or
    an int (the usual cases); anything else takes the slow path
    (:func:`heuristic_value`), which refuses it or converts it (numpy numbers).
    """

    def h(i):
        value = fn(decode(i))
        kind = value.__class__
        if kind is float and 0.0 <= value <= LARGEST:
            return value
        if kind is int and 0 <= value <= LARGEST:
            return float(value)
        return heuristic_value(decode(i), value, returned=True)

    return h


class Graph:
    """A weighted graph, undirected unless ``directed=True``.

    Parameters
    ----------
    directed : bool
        If False (the default) every edge can be travelled both ways at the same cost.
        Only True or False (numpy's too): ``directed="no"`` is refused, not read as True.

    Notes
    -----
    Neighbours are kept in insertion order; searches look at them in that order.
    An edge of cost ``math.inf`` is blocked: BFS and DFS never cross it, and
    Dijkstra and A* refuse the graph (remove the edge instead).
    Optional data travels with the graph: ``positions`` (node -> (x, y), for
    drawing) and ``heuristic`` (node -> estimated cost to the goal, for A*).
    """

    def __init__(self, directed: bool = False) -> None:
        self.directed = boolean(
            "directed", directed,
            "pass directed=True for one-way edges, or False (the default) for two-way ones")
        self._succ: dict[Node, dict[Node, float]] = {}
        self._pred: dict[Node, dict[Node, float]] = {}
        self.positions: dict[Node, tuple[float, float]] = {}
        self.heuristic: dict[Node, float] = {}
        self._table: MoveTable | None = None  # made on first search; edits reset it

    # ------------------------------------------------------------------ building
    @classmethod
    def from_edges(
        cls,
        edges: Iterable[tuple],
        *,
        heuristic: Mapping[Node, float] | None = None,
        positions: Mapping[Node, tuple[float, float]] | None = None,
        directed: bool = False,
        nodes: Iterable[Node] | None = None,
    ) -> Graph:
        """Build a graph from ``(u, v, cost)`` triples (``(u, v)`` means cost 1).

        ``nodes`` adds nodes first (isolated ones too) and fixes their order.
        An edge listed twice must have the same cost both times (an error says
        which edge otherwise).

        >>> g = Graph.from_edges([("S", "A", 1)], heuristic={"S": 1, "A": 0}, directed=True)
        >>> g.directed, g.heuristic["S"], list(g.neighbors("A"))
        (True, 1.0, [])
        """
        g = cls(directed=directed)
        if nodes is not None:
            for n in items("nodes", nodes, "pass a list of nodes, e.g. nodes=['A', 'B']"):
                g.add_node(n)
        edges = items("edges", edges, "pass a list of (u, v) or (u, v, cost) tuples, e.g. "
                      "[('A', 'B', 2)] (for a dict of neighbour lists use Graph.from_adjacency)")
        for e in edges:
            if not isinstance(e, (tuple, list)) or len(e) not in (2, 3):
                raise InvalidInputError(
                    f"edge {shown(e)} is not a pair or triple; write edges as (u, v) or (u, v, cost)"
                )
            u, v = e[0], e[1]
            w = _as_cost(u, v, e[2]) if len(e) == 3 else 1.0
            if g.has_edge(u, v) and g._succ[u][v] != w:
                raise InvalidInputError(
                    f"edge {shown(u)}-{shown(v)} is listed twice, with costs {g._succ[u][v]:g} "
                    f"and {w:g}; list each edge once, with the cost you mean"
                )
            g.add_edge(u, v, w)
        if positions is not None:
            g.set_positions(positions)
        if heuristic is not None:
            g.set_heuristic(heuristic)
        return g

    @classmethod
    def from_adjacency(
        cls,
        adjacency: Mapping[Node, Iterable[tuple[Node, float]]],
        *,
        heuristic: Mapping[Node, float] | None = None,
        positions: Mapping[Node, tuple[float, float]] | None = None,
        directed: bool = False,
    ) -> Graph:
        """Build a graph from ``{u: [(v, cost), ...]}`` keeping each list's order exactly.

        Use this when the neighbour order matters (it fixes the order of ties).
        Undirected adjacency must list every edge from both ends with one cost.
        Each list is of ``(neighbour, cost)`` pairs, each neighbour once.

        >>> g = Graph.from_adjacency({"A": [("C", 1), ("B", 2)], "B": [("A", 2)], "C": [("A", 1)]})
        >>> [v for v, _ in g.neighbors("A")]
        ['C', 'B']
        """
        g = cls(directed=directed)
        mapping("adjacency", adjacency,
                "pass {node: [(neighbour, cost), ...]}, e.g. {'A': [('B', 2)], 'B': [('A', 2)]}")
        for u in adjacency:
            g.add_node(u)
        for u, nbrs in adjacency.items():
            if isinstance(nbrs, Mapping):
                fix = "pass the list of (neighbour, cost) pairs, list(d.items()) for a dict d"
            else:
                fix = f"give a list of (neighbour, cost) pairs, e.g. {{{shown(u)}: [('B', 1)]}}"
            nbrs = items(f"the neighbours of {shown(u)}", nbrs, fix)
            for entry in nbrs:
                if not isinstance(entry, (tuple, list)) or len(entry) != 2:
                    raise InvalidInputError(
                        f"the neighbours of {shown(u)} include {shown(entry)}, which is not a "
                        "(neighbour, cost) pair; write each as (v, cost), e.g. ('B', 2)"
                    )
                v, w = entry
                g.add_node(v)
                w = _as_cost(u, v, w)
                if v == u:
                    raise InvalidInputError(
                        f"edge {shown(u)}-{shown(v)} is a loop; an edge must join two nodes"
                    )
                if v in g._succ[u]:
                    raise InvalidInputError(
                        f"the neighbours of {shown(u)} list {shown(v)} twice; "
                        "list each neighbour once, with its cost"
                    )
                g._succ[u][v] = w
                g._pred[v][u] = w
        if not directed:
            for u, nbrs in g._succ.items():
                for v, w in nbrs.items():
                    if g._succ[v].get(u) != w:
                        raise InvalidInputError(
                            f"undirected adjacency lists {u!r}->{v!r} with cost {w} but "
                            + (f"{v!r}->{u!r} with {g._succ[v][u]}" if u in g._succ[v]
                               else f"not {v!r}->{u!r}")
                            + "; list each edge from both ends with the same cost, "
                            "or pass directed=True"
                        )
        if positions is not None:
            g.set_positions(positions)
        if heuristic is not None:
            g.set_heuristic(heuristic)
        return g

    def add_node(self, n: Node) -> None:
        """Add node ``n`` (nothing happens if it is already there).

        A node is any hashable value but None, a bool or NaN: a string, number or tuple.
        """
        _check_node(n)
        if n not in self._succ:
            self._succ[n] = {}
            self._pred[n] = {}
            self._table = None

    def add_edge(self, u: Node, v: Node, cost: float = 1.0) -> None:
        """Add the edge ``u -> v`` (and ``v -> u`` when undirected) with ``cost``.

        Adding an edge that exists replaces its cost.  Negative costs and
        ``math.inf`` (a blocked edge) are stored (a search that cannot use them
        says so); NaN and ``-inf`` are refused.
        """
        w = _as_cost(u, v, cost)
        _check_node(u)
        _check_node(v)
        if u == v:
            raise InvalidInputError(f"edge {shown(u)}-{shown(v)} is a loop; an edge must join two nodes")
        self.add_node(u)
        self.add_node(v)
        self._succ[u][v] = w
        self._pred[v][u] = w
        if not self.directed:
            self._succ[v][u] = w
            self._pred[u][v] = w
        self._table = None

    def set_positions(self, positions: Mapping[Node, tuple[float, float]]) -> None:
        """Attach drawing positions ``node -> (x, y)`` (finite numbers)."""
        mapping("positions", positions, "pass {node: (x, y), ...}, e.g. {'A': (0, 0)}")
        checked = {}
        for n, p in positions.items():
            self._require(n, "the positions' node")
            ok = (isinstance(p, (tuple, list, np.ndarray)) and np.ndim(p) == 1 and len(p) == 2
                  and all(is_real(c) for c in p))
            if ok:
                try:
                    x, y = float(p[0]), float(p[1])
                except OverflowError:
                    ok = False
                else:
                    ok = math.isfinite(x) and math.isfinite(y)
            if not ok:
                raise InvalidInputError(
                    f"position of {shown(n)} is {shown(p)}; give an (x, y) pair of finite numbers"
                )
            checked[n] = (x, y)
        self.positions.update(checked)

    def set_heuristic(self, heuristic: Mapping[Node, float]) -> None:
        """Attach a heuristic table ``node -> estimated cost to the goal``."""
        self.heuristic.update(self._checked_table(heuristic))

    def _checked_table(self, heuristic: Mapping[Node, float]) -> dict[Node, float]:
        mapping("the heuristic", heuristic,
                "pass a table {node: estimated cost to the goal}, e.g. {'A': 3, 'G': 0}",
                error=HeuristicError)
        table = {}
        for n, h in heuristic.items():
            self._require(n, "the heuristic table's node")
            table[n] = heuristic_value(n, h)
        return table

    # ------------------------------------------------------------------ reading
    def neighbors(self, u: Node):
        """The ``(v, cost)`` pairs leaving ``u``, in insertion order."""
        return self._succ[self._require(u, "node")].items()

    def predecessors(self, v: Node):
        """The ``(u, cost)`` pairs entering ``v`` (the same as neighbours when undirected)."""
        return self._pred[self._require(v, "node")].items()

    # the searches' fast path: on a Graph a node is its own internal number
    # (no checks on the way in; an unknown node still gets the library's error)
    def index_neighbors(self, u: Node):
        try:
            return self._succ[u].items()
        except (KeyError, TypeError):
            raise self._missing(u, "node") from None

    def index_predecessors(self, v: Node):
        try:
            return self._pred[v].items()
        except (KeyError, TypeError):
            raise self._missing(v, "node") from None

    def cost(self, u: Node, v: Node) -> float:
        """The cost of the edge ``u -> v``; :class:`NodeNotFoundError` if there is none."""
        try:
            return self._succ[u][v]
        except (KeyError, TypeError):
            raise NodeNotFoundError(
                f"there is no edge {shown(u)} -> {shown(v)} in this graph; check the edge list"
            ) from None

    def has_edge(self, u: Node, v: Node) -> bool:
        try:
            return u in self._succ and v in self._succ[u]
        except TypeError:  # unhashable: not a node, so no edge
            return False

    @property
    def nodes(self) -> list[Node]:
        """The nodes in insertion order."""
        return list(self._succ)

    def edges(self) -> list[tuple[Node, Node, float]]:
        """Each edge once, as ``(u, v, cost)``, in insertion order."""
        seen = set()
        out = []
        for u, nbrs in self._succ.items():
            for v, w in nbrs.items():
                if not self.directed:
                    key = frozenset((u, v))
                    if key in seen:
                        continue
                    seen.add(key)
                out.append((u, v, w))
        return out

    def number_of_edges(self) -> int:
        return len(self.edges())

    def __contains__(self, n: object) -> bool:
        try:
            return n in self._succ
        except TypeError:
            return False

    def __len__(self) -> int:
        return len(self._succ)

    def __iter__(self):
        return iter(self._succ)

    def __repr__(self) -> str:
        kind = "directed" if self.directed else "undirected"
        return f"Graph({kind}, {len(self)} nodes, {self.number_of_edges()} edges)"

    # ------------------------------------------------------------------ for the searches
    # Searches work on "indices"; for a Graph a node is its own index (a GridMap
    # uses flat integers instead).  These two make both look the same to them.
    def index(self, n: Node) -> Node:
        return n

    def node(self, i: Node) -> Node:
        return i

    def move_table(self) -> MoveTable:
        """The graph's edges as a :class:`MoveTable` (numbered in insertion order).

        An edge of cost ``math.inf`` is blocked: it is left out, so BFS and DFS
        (which read no costs) never cross it; Dijkstra and A* refuse such a graph.
        """
        if self._table is None:
            names = list(self._succ)
            ids = {n: k for k, n in enumerate(names)}
            moves = [tuple((ids[v] - k, w) for v, w in self._succ[n].items() if w != math.inf)
                     for k, n in enumerate(names)]
            self._table = MoveTable(range(len(names)), moves, names.__getitem__, names)
        return self._table

    def adjacent(self, u: Node):
        """Edges out of ``u`` with their current cost, ``inf`` included (for replanners)."""
        try:
            return list(self._succ[u].items())
        except (KeyError, TypeError):
            raise self._missing(u, "node") from None

    def node_label(self, n: Node) -> str:
        """How a node is written in sentences and tables."""
        return str(n)

    def require_node(self, n: Node, role: str) -> Node:
        """Return ``n`` if it is a node, else raise an error naming it and the nodes there are."""
        return self._require(n, role)

    def _require(self, n: Node, role: str) -> Node:
        if n not in self:
            raise self._missing(n, role)
        return n

    def _missing(self, n: Node, role: str) -> NodeNotFoundError:
        """The error for ``n``, which is not a node (the nodes there are, and a hint)."""
        if not self._succ:
            return NodeNotFoundError(
                f"{role} {shown(n)} is not a node of this graph, which has no nodes yet; "
                "add edges first, e.g. Graph.from_edges([('A', 'B', 1)])"
            )
        names = ", ".join(map(shown, list(self._succ)[:12]))
        more = ", ..." if len(self) > 12 else ""
        hint = ""
        if isinstance(n, list) and tuple(n) in self:
            hint = f" (a list is never a node: write the tuple {shown(tuple(n))})"
        return NodeNotFoundError(
            f"{role} {shown(n)} is not a node of this graph{hint}; the nodes are {names}{more}"
        )

    def check_costs(self, algorithm: str, *, sums_only: bool = False) -> None:
        """Raise :class:`EdgeCostError` if any edge cost is negative or infinite, or so
        large that the cost of a path could overflow to inf.

        ``sums_only=True`` (BFS, DFS, which only add the costs up along the path
        they find) refuses only the last: finite costs so large that a sum of
        ``len(graph) - 1`` of them could pass :data:`LARGEST`.
        """
        n = max(len(self), 1)
        limit = LARGEST / n  # a path has at most n - 1 edges: its cost stays <= LARGEST
        for u, nbrs in self._succ.items():
            for v, w in nbrs.items():
                if sums_only:
                    if w == math.inf or -limit <= w <= limit:
                        continue
                elif 0 <= w <= limit:
                    continue
                elif w < 0 or w == math.inf:
                    raise EdgeCostError(
                        f"edge {shown(u)}-{shown(v)} has cost {w}; {algorithm} needs finite costs >= 0 "
                        "(remove the edge instead of giving it an infinite cost)"
                    )
                raise EdgeCostError(
                    f"edge {shown(u)}-{shown(v)} has cost {w:g}, so large that the cost of a path "
                    f"through this graph's {n} nodes could overflow to inf (the largest float is "
                    f"{sys.float_info.max:.4g}); scale all the costs down (divide every cost by the "
                    "same number: the cheapest path stays the same)"
                )

    def heuristic_function(self, goal: Node, table: Mapping[Node, float] | None = None):
        """``h(node)`` from ``table`` (default: the graph's own); every node needs a value."""
        self._require(goal, "goal")
        table = self.heuristic if table is None else self._checked_table(table)
        missing = [n for n in self._succ if n not in table]
        if missing:
            raise HeuristicError(
                f"the heuristic table has no value for {', '.join(map(repr, missing[:8]))}; "
                "give h for every node (0 for the goal), or pass heuristic=... to astar"
            )
        return table.__getitem__

    # ------------------------------------------------------------------ networkx
    def to_networkx(self):
        """A networkx ``Graph``/``DiGraph`` with ``weight``, ``pos`` and ``h`` attributes.

        >>> Graph.from_edges([("A", "B", 2)]).to_networkx()["A"]["B"]["weight"]
        2.0
        """
        import networkx as nx

        G = nx.DiGraph() if self.directed else nx.Graph()
        for n in self._succ:
            attrs = {}
            if n in self.positions:
                attrs["pos"] = self.positions[n]
            if n in self.heuristic:
                attrs["h"] = self.heuristic[n]
            G.add_node(n, **attrs)
        for u, v, w in self.edges():
            G.add_edge(u, v, weight=w)
        return G

    @classmethod
    def from_networkx(cls, G, weight: str = "weight", default: float = 1.0) -> Graph:
        """Build a :class:`Graph` from a networkx graph.

        Edge costs come from the ``weight`` attribute (``default`` if absent);
        node attributes ``pos`` and ``h`` become positions and heuristic.
        A multigraph (``MultiGraph``, ``MultiDiGraph``) keeps, of each set of
        parallel edges, the **cheapest**: the only one a cheapest path can use.

        >>> import networkx as nx
        >>> G = nx.path_graph(3)
        >>> Graph.from_networkx(G).cost(1, 2)
        1.0
        >>> M = nx.MultiGraph([("a", "b", {"weight": 10}), ("a", "b", {"weight": 100})])
        >>> Graph.from_networkx(M).cost("a", "b")
        10.0
        """
        import networkx as nx

        if not isinstance(G, nx.Graph):
            raise InvalidInputError(
                f"from_networkx needs a networkx graph, got {shown(G)}; pass e.g. networkx.Graph() "
                "with edges added, or build the graph with Graph.from_edges([...])"
            )
        if not isinstance(weight, str):
            raise InvalidInputError(
                f"weight must be the name of an edge attribute, got {shown(weight)}; "
                "pass a string such as weight='weight'"
            )
        default = finite("default", default,
                         "give the cost of an edge that has no weight attribute, e.g. default=1")
        g = cls(directed=G.is_directed())
        for n in G.nodes:
            g.add_node(n)
        multi = G.is_multigraph()
        for u, v, data in G.edges(data=True):
            w = _as_cost(u, v, data.get(weight, default))
            if multi and g.has_edge(u, v) and g._succ[u][v] <= w:
                continue  # a parallel edge no cheaper than the one kept
            g.add_edge(u, v, w)
        pos = {n: d["pos"] for n, d in G.nodes(data=True) if "pos" in d}
        h = {n: d["h"] for n, d in G.nodes(data=True) if "h" in d}
        if pos:
            g.set_positions(pos)
        if h:
            g.set_heuristic(h)
        return g

    def copy(self) -> Graph:
        """An independent copy (planners that change costs work on one)."""
        g = Graph(directed=self.directed)
        g._succ = {u: dict(n) for u, n in self._succ.items()}
        g._pred = {u: dict(n) for u, n in self._pred.items()}
        g.positions = dict(self.positions)
        g.heuristic = dict(self.heuristic)
        return g

    def set_cost(self, u: Node, v: Node, cost: float) -> None:
        """Change the cost of an existing edge (both directions when undirected).

        ``math.inf`` blocks the edge; this is how planners learn of an obstacle.
        """
        self.cost(u, v)  # raises if absent
        self.add_edge(u, v, cost)
