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
from collections.abc import Hashable, Iterable, Mapping
from typing import Any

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


def _as_cost(u: Node, v: Node, w: Any) -> float:
    """Return ``w`` as a float, refusing anything that is not a number or is NaN."""
    if isinstance(w, bool) or not isinstance(w, (int, float)) and not hasattr(w, "__float__"):
        raise EdgeCostError(
            f"edge {u!r}-{v!r} has cost {w!r}, which is not a number; give a number such as 1 or 2.5"
        )
    w = float(w)
    if math.isnan(w):
        raise EdgeCostError(f"edge {u!r}-{v!r} has cost nan; give a real number such as 1 or 2.5")
    return w


class Graph:
    """A weighted graph, undirected unless ``directed=True``.

    Parameters
    ----------
    directed : bool
        If False (the default) every edge can be travelled both ways at the same cost.

    Notes
    -----
    Neighbours are kept in insertion order; searches look at them in that order.
    Optional data travels with the graph: ``positions`` (node -> (x, y), for
    drawing) and ``heuristic`` (node -> estimated cost to the goal, for A*).
    """

    def __init__(self, directed: bool = False) -> None:
        self.directed = bool(directed)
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

        >>> g = Graph.from_edges([("S", "A", 1)], heuristic={"S": 1, "A": 0}, directed=True)
        >>> g.directed, g.heuristic["S"], list(g.neighbors("A"))
        (True, 1.0, [])
        """
        g = cls(directed=directed)
        for n in nodes or ():
            g.add_node(n)
        for e in edges:
            if not isinstance(e, (tuple, list)) or len(e) not in (2, 3):
                raise InvalidInputError(
                    f"edge {e!r} is not a pair or triple; write edges as (u, v) or (u, v, cost)"
                )
            g.add_edge(*e)
        if positions:
            g.set_positions(positions)
        if heuristic:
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

        >>> g = Graph.from_adjacency({"A": [("C", 1), ("B", 2)], "B": [("A", 2)], "C": [("A", 1)]})
        >>> [v for v, _ in g.neighbors("A")]
        ['C', 'B']
        """
        g = cls(directed=directed)
        for u in adjacency:
            g.add_node(u)
        for u, nbrs in adjacency.items():
            for v, w in nbrs:
                g.add_node(v)
                w = _as_cost(u, v, w)
                g._succ[u][v] = w
                g._pred[v][u] = w
        if not directed:
            for u, nbrs in g._succ.items():
                for v, w in nbrs.items():
                    if g._succ[v].get(u) != w:
                        raise InvalidInputError(
                            f"undirected adjacency lists {u!r}->{v!r} with cost {w} but "
                            f"{v!r}->{u!r} with {g._succ[v].get(u)}; list each edge from both "
                            "ends with the same cost, or pass directed=True"
                        )
        if positions:
            g.set_positions(positions)
        if heuristic:
            g.set_heuristic(heuristic)
        return g

    def add_node(self, n: Node) -> None:
        """Add node ``n`` (nothing happens if it is already there)."""
        try:
            hash(n)
        except TypeError:
            raise InvalidInputError(
                f"node {n!r} cannot be used as a node because it is unhashable; "
                "use a string, number or tuple"
            ) from None
        if n is None:
            raise InvalidInputError("None cannot be a node; use a string, number or tuple")
        if n not in self._succ:
            self._succ[n] = {}
            self._pred[n] = {}
            self._table = None

    def add_edge(self, u: Node, v: Node, cost: float = 1.0) -> None:
        """Add the edge ``u -> v`` (and ``v -> u`` when undirected) with ``cost``.

        Adding an edge that exists replaces its cost.  Negative or infinite
        costs are stored (a search that cannot use them says so); NaN is refused.
        """
        w = _as_cost(u, v, cost)
        if u == v:
            raise InvalidInputError(f"edge {u!r}-{v!r} is a loop; an edge must join two nodes")
        self.add_node(u)
        self.add_node(v)
        self._succ[u][v] = w
        self._pred[v][u] = w
        if not self.directed:
            self._succ[v][u] = w
            self._pred[u][v] = w
        self._table = None

    def set_positions(self, positions: Mapping[Node, tuple[float, float]]) -> None:
        """Attach drawing positions ``node -> (x, y)``."""
        for n, p in positions.items():
            self._require(n, "positions")
            try:
                x, y = (float(c) for c in p)
            except (TypeError, ValueError):
                raise InvalidInputError(
                    f"position of {n!r} is {p!r}; give an (x, y) pair of numbers"
                ) from None
            self.positions[n] = (x, y)

    def set_heuristic(self, heuristic: Mapping[Node, float]) -> None:
        """Attach a heuristic table ``node -> estimated cost to the goal``."""
        self.heuristic.update(self._checked_table(heuristic))

    def _checked_table(self, heuristic: Mapping[Node, float]) -> dict[Node, float]:
        table = {}
        for n, h in heuristic.items():
            self._require(n, "the heuristic")
            try:
                hv = float(h)
            except (TypeError, ValueError):
                raise HeuristicError(f"h({n!r}) = {h!r} is not a number; give a number >= 0") from None
            if not math.isfinite(hv) or hv < 0:
                raise HeuristicError(f"h({n!r}) = {h!r}; a heuristic value must be finite and >= 0")
            table[n] = hv
        return table

    # ------------------------------------------------------------------ reading
    def neighbors(self, u: Node):
        """The ``(v, cost)`` pairs leaving ``u``, in insertion order."""
        return self._succ[self._require(u, "node")].items()

    def predecessors(self, v: Node):
        """The ``(u, cost)`` pairs entering ``v`` (the same as neighbours when undirected)."""
        return self._pred[self._require(v, "node")].items()

    # the searches' fast path: on a Graph a node is its own internal number (no checks)
    def index_neighbors(self, u: Node):
        return self._succ[u].items()

    def index_predecessors(self, v: Node):
        return self._pred[v].items()

    def cost(self, u: Node, v: Node) -> float:
        """The cost of the edge ``u -> v``; :class:`NodeNotFoundError` if there is none."""
        try:
            return self._succ[u][v]
        except KeyError:
            raise NodeNotFoundError(
                f"there is no edge {u!r} -> {v!r} in this graph; check the edge list"
            ) from None

    def has_edge(self, u: Node, v: Node) -> bool:
        return u in self._succ and v in self._succ[u]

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
        """The graph's edges as a :class:`MoveTable` (numbered in insertion order)."""
        if self._table is None:
            names = list(self._succ)
            ids = {n: k for k, n in enumerate(names)}
            moves = [tuple((ids[v] - k, w) for v, w in self._succ[n].items())
                     for k, n in enumerate(names)]
            self._table = MoveTable(range(len(names)), moves, names.__getitem__, names)
        return self._table

    def adjacent(self, u: Node):
        """Edges out of ``u`` with their current cost, ``inf`` included (for replanners)."""
        return list(self._succ[u].items())

    def node_label(self, n: Node) -> str:
        """How a node is written in sentences and tables."""
        return str(n)

    def require_node(self, n: Node, role: str) -> Node:
        """Return ``n`` if it is a node, else raise an error naming it and the nodes there are."""
        return self._require(n, role)

    def _require(self, n: Node, role: str) -> Node:
        if n not in self:
            names = ", ".join(map(repr, list(self._succ)[:12]))
            more = ", ..." if len(self) > 12 else ""
            raise NodeNotFoundError(
                f"{role} {n!r} is not a node of this graph; the nodes are {names}{more}"
            )
        return n

    def check_costs(self, algorithm: str) -> None:
        """Raise :class:`EdgeCostError` if any edge cost is negative or infinite."""
        for u, nbrs in self._succ.items():
            for v, w in nbrs.items():
                if w < 0 or math.isinf(w):
                    raise EdgeCostError(
                        f"edge {u!r}-{v!r} has cost {w}; {algorithm} needs finite costs >= 0 "
                        "(remove the edge instead of giving it an infinite cost)"
                    )

    def heuristic_function(self, goal: Node, table: Mapping[Node, float] | None = None):
        """``h(node)`` from ``table`` (default: the graph's own); every node needs a value."""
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

        >>> import networkx as nx
        >>> G = nx.path_graph(3)
        >>> Graph.from_networkx(G).cost(1, 2)
        1.0
        """
        if G.is_multigraph():
            raise InvalidInputError(
                "multigraphs are not supported; convert with networkx.Graph(G) (keeps one edge per pair)"
            )
        g = cls(directed=G.is_directed())
        for n in G.nodes:
            g.add_node(n)
        for u, v, data in G.edges(data=True):
            g.add_edge(u, v, data.get(weight, default))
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
