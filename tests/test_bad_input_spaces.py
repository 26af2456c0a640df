"""Bad input to the spaces (Graph, GridMap) and the searches: a lecturekit error at the door.

The catalogue has one line per case: the call, the error it must raise and a phrase of the
message (which names the argument, shows the value and says the fix).  Then a few positive
tests for behaviours chosen here, and a "garbage" test: every public function of these
modules, given junk in each argument, works or raises a lecturekit error -- never a bare
TypeError, KeyError, IndexError, OverflowError ...
"""

import math
import warnings

import networkx as nx
import numpy as np
import pytest

from lecturekit import (
    BlockedCellError,
    EdgeCostError,
    Graph,
    GridMap,
    HeuristicError,
    InvalidInputError,
    LecturekitError,
    NodeNotFoundError,
    examples,
)
from lecturekit.search import (
    DijkstraTable,
    Trace,
    astar,
    bfs,
    check_heuristic,
    dfs,
    dijkstra,
    dijkstra_table,
    wavefront,
)

IE, NF, BC, EC, HE = InvalidInputError, NodeNotFoundError, BlockedCellError, EdgeCostError, HeuristicError
nan, inf = math.nan, math.inf
E = [("A", "B", 1)]
ADJ = {"A": [("B", 1)], "B": [("A", 1)]}
Z = np.zeros((2, 2), bool)


def sg():
    return examples.astar_sg().graph


def af():
    return examples.dijkstra_af().graph


def grid():
    """S . .  /  . # .  /  . . G  (4-connected)"""
    return GridMap.from_text("S..\n.#.\n..G")


def grid8():
    return GridMap(np.zeros((3, 3), bool), connectivity=8)


def htab(cell=None, value=0.0):
    """A full table for grid8() (0 everywhere), with ``value`` at ``cell``."""
    table = {c: 0.0 for c in grid8().free_cells}
    if cell is not None:
        table[cell] = value
    return table


def nxg(*edges, **node_attrs):
    """A networkx graph a-b (weight 1) or of ``edges`` (u, v, data); ``node_attrs`` go on 'a'."""
    G = nx.Graph()
    G.add_edges_from(edges or [("a", "b", {"weight": 1})])
    G.nodes["a"].update(node_attrs)
    return G


def tr():
    return dijkstra(af(), "A", "F", trace=True).trace


def tbl():
    return dijkstra_table(af(), "A", "F")


def res():
    return dijkstra(af(), "A", "F", trace=True)


def ev0():
    return tr().events[0]


BIG = [("A", "B", 1e308), ("B", "C", 1e308)]

CASES = [
    # ---------------------------------------------------------------- Graph(), from_edges
    (lambda: Graph(directed="no"), IE, "directed must be True or False, got 'no'"),
    (lambda: Graph(directed=1), IE, "directed must be True or False, got 1"),
    (lambda: Graph(None), IE, "directed must be True or False, got None"),
    (lambda: Graph.from_edges(None), IE, "edges must be a list, got None"),
    (lambda: Graph.from_edges("AB"), IE, "edges must be a list, got 'AB'"),
    (lambda: Graph.from_edges(5), IE, "edges must be a list, got 5"),
    (lambda: Graph.from_edges({"A": [("B", 1)]}), IE, "use Graph.from_adjacency"),
    (lambda: Graph.from_edges([("A",)]), IE, "edge ('A',) is not a pair or triple"),
    (lambda: Graph.from_edges(["AB"]), IE, "edge 'AB' is not a pair or triple"),
    (lambda: Graph.from_edges([("A", "B", 1, 2)]), IE, "is not a pair or triple"),
    (lambda: Graph.from_edges([None]), IE, "edge None is not a pair or triple"),
    (lambda: Graph.from_edges([("A", "B", "x")]), EC, "cost 'x', which is not a number"),
    (lambda: Graph.from_edges([("A", "B", None)]), EC, "cost None, which is not a number"),
    (lambda: Graph.from_edges([("A", "B", True)]), EC, "cost True, which is not a number"),
    (lambda: Graph.from_edges([("A", "B", 1j)]), EC, "which is not a number"),
    (lambda: Graph.from_edges([("A", "B", np.array([1, 2]))]), EC, "which is not a number"),
    (lambda: Graph.from_edges([("A", "B", nan)]), EC, "edge 'A'-'B' has cost nan"),
    (lambda: Graph.from_edges([("A", "B", -inf)]), EC, "has cost -inf; give a finite number"),
    (lambda: Graph.from_edges([("A", "B", 10**400)]), EC, "too large to compute with; scale"),
    (lambda: Graph.from_edges([("A", "A", 1)]), IE, "edge 'A'-'A' is a loop"),
    (lambda: Graph.from_edges([(None, "B")]), IE, "None cannot be a node"),
    (lambda: Graph.from_edges([(["A"], "B")]), IE, "unhashable (a list cannot be a node"),
    (lambda: Graph.from_edges([(True, "B")]), IE, "True cannot be a node"),
    (lambda: Graph.from_edges([(nan, "B")]), IE, "nan cannot be a node"),
    (lambda: Graph.from_edges([(np.zeros(2), "B")]), IE, "because it is unhashable"),
    (lambda: Graph.from_edges([("a", "b", 10), ("a", "b", 100)]), IE, "listed twice, with costs 10 and 100"),
    (lambda: Graph.from_edges([("a", "b", 10), ("b", "a", 9)]), IE, "edge 'b'-'a' is listed twice"),
    (lambda: Graph.from_edges(E, directed="no"), IE, "directed must be True or False"),
    (lambda: Graph.from_edges(E, nodes="AB"), IE, "nodes must be a list, got 'AB'"),
    (lambda: Graph.from_edges(E, nodes=5), IE, "nodes must be a list, got 5"),
    (lambda: Graph.from_edges(E, nodes=[None]), IE, "None cannot be a node"),
    (lambda: Graph.from_edges(E, heuristic=[1, 2]), HE, "the heuristic must be a dict, got [1, 2]"),
    (lambda: Graph.from_edges(E, heuristic=0), HE, "the heuristic must be a dict, got 0"),
    (lambda: Graph.from_edges(E, heuristic={"A": "3"}), HE, "h('A') = '3' is not a number"),
    (lambda: Graph.from_edges(E, heuristic={"A": True}), HE, "h('A') = True is not a number"),
    (lambda: Graph.from_edges(E, heuristic={"A": nan}), HE, "h('A') = nan; a heuristic value must be finite"),
    (lambda: Graph.from_edges(E, heuristic={"A": -1}), HE, "h('A') = -1; a heuristic value must be finite"),
    (lambda: Graph.from_edges(E, heuristic={"A": inf}), HE, "h('A') = inf"),
    (lambda: Graph.from_edges(E, heuristic={"A": 1e308}), HE, "h('A') = 1e+308 is too large"),
    (lambda: Graph.from_edges(E, heuristic={"A": 10**400}), HE, "is too large"),
    (lambda: Graph.from_edges(E, heuristic={"Z": 1}), NF, "the heuristic table's node 'Z' is not a node"),
    (lambda: Graph.from_edges(E, positions=[(0, 0)]), IE, "positions must be a dict"),
    (lambda: Graph.from_edges(E, positions={"A": "12"}), IE, "position of 'A' is '12'; give an (x, y)"),
    (lambda: Graph.from_edges(E, positions={"A": (0, nan)}), IE, "pair of finite numbers"),
    (lambda: Graph.from_edges(E, positions={"A": (0,)}), IE, "position of 'A' is (0,)"),
    (lambda: Graph.from_edges(E, positions={"A": (0, 10**400)}), IE, "pair of finite numbers"),
    (lambda: Graph.from_edges(E, positions={"A": (True, 0)}), IE, "position of 'A' is (True, 0)"),
    (lambda: Graph.from_edges(E, positions={"Z": (0, 0)}), NF, "the positions' node 'Z' is not a node"),
    # ---------------------------------------------------------------- from_adjacency
    (lambda: Graph.from_adjacency(None), IE, "adjacency must be a dict, got None"),
    (lambda: Graph.from_adjacency([("A", "B")]), IE, "adjacency must be a dict"),
    (lambda: Graph.from_adjacency({"A": "BC"}), IE, "the neighbours of 'A' must be a list, got 'BC'"),
    (lambda: Graph.from_adjacency({"A": {"B": 1}}), IE, "list(d.items())"),
    (lambda: Graph.from_adjacency({"A": 5}), IE, "the neighbours of 'A' must be a list, got 5"),
    (lambda: Graph.from_adjacency({"A": ["B"]}), IE, "include 'B', which is not a (neighbour, cost) pair"),
    (lambda: Graph.from_adjacency({"A": [("B", 1, 2)]}), IE, "not a (neighbour, cost) pair"),
    (lambda: Graph.from_adjacency({"A": [("A", 1)]}), IE, "edge 'A'-'A' is a loop"),
    (lambda: Graph.from_adjacency({"A": [("B", 1), ("B", 1)], "B": [("A", 1)]}), IE, "list 'B' twice"),
    (lambda: Graph.from_adjacency({"A": [("B", "x")]}), EC, "cost 'x', which is not a number"),
    (lambda: Graph.from_adjacency({"A": [("B", 1)]}), IE, "with cost 1.0 but not 'B'->'A'"),
    (lambda: Graph.from_adjacency({"A": [("B", 1)], "B": [("A", 2)]}), IE, "but 'B'->'A' with 2.0"),
    (lambda: Graph.from_adjacency({None: []}), IE, "None cannot be a node"),
    (lambda: Graph.from_adjacency({"A": [([1], 1)]}), IE, "unhashable"),
    (lambda: Graph.from_adjacency(ADJ, directed="yes"), IE, "directed must be True or False, got 'yes'"),
    (lambda: Graph.from_adjacency(ADJ, heuristic={"A": -1}), HE, "h('A') = -1"),
    (lambda: Graph.from_adjacency(ADJ, positions={"A": None}), IE, "position of 'A' is None"),
    # ---------------------------------------------------------------- from_networkx
    (lambda: Graph.from_networkx(None), IE, "from_networkx needs a networkx graph, got None"),
    (lambda: Graph.from_networkx({"a": {"b": {}}}), IE, "needs a networkx graph"),
    (lambda: Graph.from_networkx(nxg(), weight=5), IE, "weight must be the name of an edge attribute"),
    (lambda: Graph.from_networkx(nxg(), default="x"), IE, "default must be a single finite number"),
    (lambda: Graph.from_networkx(nxg(), default=nan), IE, "default must be a finite number, got nan"),
    (lambda: Graph.from_networkx(nxg(("a", "b", {"weight": "x"}))), EC, "cost 'x', which is not a number"),
    (lambda: Graph.from_networkx(nxg(("a", "b", {"weight": nan}))), EC, "has cost nan"),
    (lambda: Graph.from_networkx(nxg(("a", "a", {}))), IE, "edge 'a'-'a' is a loop"),
    (lambda: Graph.from_networkx(nxg(h=-1)), HE, "h('a') = -1"),
    (lambda: Graph.from_networkx(nxg(pos="x")), IE, "position of 'a' is 'x'"),
    # ---------------------------------------------------------------- building and reading a Graph
    (lambda: Graph().add_node(None), IE, "None cannot be a node"),
    (lambda: Graph().add_node([1, 2]), IE, "write the tuple (1, 2)"),
    (lambda: Graph().add_node(np.bool_(True)), IE, "cannot be a node (True and False"),
    (lambda: Graph().add_edge("A", "B", "x"), EC, "which is not a number"),
    (lambda: Graph().add_edge("A", "A"), IE, "is a loop"),
    (lambda: Graph().add_edge("A", {}, 1), IE, "unhashable"),
    (lambda: sg().set_cost("S", "Z", 1), NF, "there is no edge 'S' -> 'Z'"),
    (lambda: sg().set_cost("S", "A", nan), EC, "edge 'S'-'A' has cost nan"),
    (lambda: sg().set_cost("S", "A", "x"), EC, "cost 'x', which is not a number"),
    (lambda: sg().set_positions(None), IE, "positions must be a dict, got None"),
    (lambda: sg().set_heuristic("x"), HE, "the heuristic must be a dict, got 'x'"),
    (lambda: sg().set_heuristic({"S": nan}), HE, "h('S') = nan"),
    (lambda: sg().neighbors("Z"), NF, "node 'Z' is not a node of this graph; the nodes are 'S'"),
    (lambda: sg().neighbors(["S"]), NF, "node ['S'] is not a node"),
    (lambda: sg().predecessors(None), NF, "node None is not a node"),
    (lambda: sg().cost("S", "Z"), NF, "there is no edge 'S' -> 'Z'"),
    (lambda: sg().cost(["S"], "A"), NF, "there is no edge ['S'] -> 'A'"),
    (lambda: sg().adjacent("Z"), NF, "node 'Z' is not a node"),
    (lambda: sg().index_neighbors({}), NF, "node {} is not a node"),
    (lambda: Graph().require_node("A", "start"), NF, "which has no nodes yet"),
    (lambda: Graph.from_edges([((0, 0), (0, 1))]).require_node([0, 0], "s"), NF, "write the tuple (0, 0)"),
    (lambda: sg().heuristic_function("Z"), NF, "goal 'Z' is not a node"),
    (lambda: sg().heuristic_function("G", [1]), HE, "the heuristic must be a dict"),
    (lambda: sg().heuristic_function("G", {"S": 0}), HE, "the heuristic table has no value for 'A'"),
    # ---------------------------------------------------------------- GridMap()
    (lambda: GridMap([[0, 1], [0]]), IE, "rows have different lengths"),
    (lambda: GridMap(None), IE, "non-empty 2-D array, got shape ()"),
    (lambda: GridMap("S.#"), IE, "use GridMap.from_text"),
    (lambda: GridMap([]), IE, "got shape (0,)"),
    (lambda: GridMap(np.zeros((2, 2, 2))), IE, "got shape (2, 2, 2)"),
    (lambda: GridMap([[0, 2]]), IE, "only True/False (or 1/0); found the value 2"),
    (lambda: GridMap([[0, nan]]), IE, "only True/False (or 1/0); found the value"),
    (lambda: GridMap([["a", "b"]]), IE, "only True/False (or 1/0); found the value"),
    (lambda: GridMap([[None, 1]]), IE, "found the value None"),
    (lambda: GridMap(Z, connectivity=6), IE, "connectivity must be 4 or 8, got 6"),
    (lambda: GridMap(Z, connectivity=4.0), IE, "connectivity must be 4 or 8, got 4.0"),
    (lambda: GridMap(Z, connectivity="8"), IE, "connectivity must be 4 or 8, got '8'"),
    (lambda: GridMap(Z, connectivity=True), IE, "connectivity must be 4 or 8, got True"),
    (lambda: GridMap(Z, start=(-1, 0)), NF, "start (-1, 0) is not a cell of this 2x2 grid"),
    (lambda: GridMap(Z, goal=(0, 1.0)), NF, "goal (0, 1.0) is not a cell"),
    (lambda: GridMap(Z, start=[0, True]), NF, "start [0, True] is not a cell"),
    (lambda: GridMap([[1, 0]], start=(0, 0)), BC, "start (0, 0) is inside an obstacle"),
    # ---------------------------------------------------------------- GridMap.from_text
    (lambda: GridMap.from_text(None), IE, "from_text needs a string map, got NoneType"),
    (lambda: GridMap.from_text(["S.", ".G"]), IE, "got list"),
    (lambda: GridMap.from_text(""), IE, "the map is empty"),
    (lambda: GridMap.from_text("\n  \n"), IE, "the map is empty"),
    (lambda: GridMap.from_text("S..\n\n..G"), IE, "line 2 of the map text is blank (between rows 0 and 1"),
    (lambda: GridMap.from_text("\nS..\n   \n..G\n"), IE, "line 3 of the map text is blank"),
    (lambda: GridMap.from_text("Sx"), IE, "unknown map character 'x' at row 0, column 1"),
    (lambda: GridMap.from_text("...\n.."), IE, "row 1 of the map has 2 characters but row 0 has 3"),
    (lambda: GridMap.from_text("S.S"), IE, "more than one 'S'"),
    (lambda: GridMap.from_text("S.G", connectivity=5), IE, "connectivity must be 4 or 8, got 5"),
    # ---------------------------------------------------------------- GridMap.random
    (lambda: GridMap.random(-1, 3), IE, "rows must be >= 1, got -1"),
    (lambda: GridMap.random(0, 3), IE, "rows must be >= 1, got 0"),
    (lambda: GridMap.random(2.5, 3), IE, "rows must be a whole number, got 2.5"),
    (lambda: GridMap.random("3", 3), IE, "rows must be a whole number, got '3'"),
    (lambda: GridMap.random(3, None), IE, "cols must be a whole number, got None"),
    (lambda: GridMap.random(3, True), IE, "cols must be a whole number, got True"),
    (lambda: GridMap.random(10**400, 1), IE, "cells is more than GridMap.random makes"),
    (lambda: GridMap.random(3, 3, 1.5), IE, "density must be in [0, 1), got 1.5"),
    (lambda: GridMap.random(3, 3, -0.1), IE, "density must be in [0, 1), got -0.1"),
    (lambda: GridMap.random(3, 3, nan), IE, "density must be a finite number, got nan"),
    (lambda: GridMap.random(3, 3, "x"), IE, "density must be a single finite number, got 'x'"),
    (lambda: GridMap.random(3, 3, 0.2, seed=-1), IE, "seed must be >= 0, got -1"),
    (lambda: GridMap.random(3, 3, 0.2, seed=1.5), IE, "seed must be a whole number, got 1.5"),
    (lambda: GridMap.random(3, 3, 0.2, seed="x"), IE, "seed must be a whole number, got 'x'"),
    (lambda: GridMap.random(3, 3, 0.2, connectivity=6), IE, "connectivity must be 4 or 8, got 6"),
    (lambda: GridMap.random(3, 3, keep_free=[(-1, 0)]), NF, "keep_free: cell (-1, 0) is not a cell"),
    (lambda: GridMap.random(3, 3, keep_free=(0, 0)), IE, "pass a list of cells, e.g. keep_free=[(0, 0)]"),
    (lambda: GridMap.random(3, 3, keep_free=None), IE, "keep_free must be a list, got None"),
    # ---------------------------------------------------------------- cells of a GridMap
    (lambda: grid().set_blocked((1, 2)), IE, "pass a list of cells, e.g. set_blocked([(1, 2)])"),
    (lambda: grid().set_blocked(np.array([1, 2])), IE, "pass a list of cells, e.g. set_blocked([(1, 2)])"),
    (lambda: grid().set_blocked([(-1, 0)]), NF, "cells: cell (-1, 0) is not a cell of this 3x3 grid"),
    (lambda: grid().set_blocked([(9, 9)]), NF, "give (row, col) with 0 <= row < 3"),
    (lambda: grid().set_blocked([(0, 1.5)]), NF, "cell (0, 1.5) is not a cell"),
    (lambda: grid().set_blocked(None), IE, "cells must be a list, got None"),
    (lambda: grid().set_blocked("ab"), IE, "cells must be a list, got 'ab'"),
    (lambda: grid().set_blocked([(0, 1)], blocked="no"), IE, "blocked must be True or False, got 'no'"),
    (lambda: grid().require_free((-1, 0), "start"), NF, "start (-1, 0) is not a cell of this 3x3 grid"),
    (lambda: grid().require_free((0, 0, 0), "start"), NF, "start (0, 0, 0) is not a cell"),
    (lambda: grid().require_free("A", "start"), NF, "start 'A' is not a cell"),
    (lambda: grid().require_free((1, 1), "goal"), BC, "goal (1, 1) is inside an obstacle"),
    (lambda: grid().neighbors((-1, 0)), NF, "cell (-1, 0) is not a cell"),
    (lambda: grid().neighbors((1, 1)), BC, "cell (1, 1) is inside an obstacle"),
    (lambda: grid().heuristic_function((-1, 0), "octile"), NF, "goal (-1, 0) is not a cell"),
    (lambda: grid().heuristic_function((2, 2), "manhatan"), HE, "unknown grid heuristic 'manhatan'"),
    (lambda: grid().heuristic_function((2, 2), 5), HE, "heuristic 5 is not a name, table or function"),
    (lambda: grid().heuristic_function((2, 2), np.zeros(2)), HE, "is not a name, table or function"),
    (lambda: grid().heuristic_function((2, 2), lambda: 0), HE, "must be a function of one argument"),
    (lambda: grid().heuristic_warning("manhatan"), HE, "unknown grid heuristic 'manhatan'"),
    (lambda: grid().heuristic_warning(5), HE, "heuristic 5 is not a name, table or function"),
    (lambda: grid().to_text([(-1, 0)]), NF, "path: cell (-1, 0) is not a cell"),
    (lambda: grid().to_text((0, 1)), IE, "pass a list of cells, e.g. path=[(0, 1)]"),
    (lambda: grid().to_text(5), IE, "path must be a list, got 5"),
    (lambda: grid().to_text(marks=[(0, 0)]), IE, "marks must be a dict"),
    (lambda: grid().to_text(marks={(0, 0): "ab"}), IE, "mark a cell with one character"),
    (lambda: grid().to_text(marks={(-1, 0): "x"}), NF, "marks: cell (-1, 0) is not a cell"),
    (lambda: grid().with_connectivity(6), IE, "connectivity must be 4 or 8, got 6"),
    # ---------------------------------------------------------------- grid heuristics in A*
    (lambda: astar(grid8(), (0, 0), (2, 2), htab((1, 1), nan)), HE, "h((1, 1)) = nan; a heuristic value"),
    (lambda: astar(grid8(), (0, 0), (2, 2), htab((1, 1), -1)), HE, "h((1, 1)) = -1; a heuristic value"),
    (lambda: astar(grid8(), (0, 0), (2, 2), htab((1, 1), inf)), HE, "h((1, 1)) = inf; a heuristic value"),
    (lambda: astar(grid8(), (0, 0), (2, 2), htab((1, 1), "x")), HE, "h((1, 1)) = 'x' is not a number"),
    (lambda: astar(grid8(), (0, 0), (2, 2), htab((1, 1), 1e308)), HE, "h((1, 1)) = 1e+308 is too large"),
    (lambda: astar(grid8(), (0, 0), (2, 2), {(0, 0): 1}), HE, "the heuristic table has no value for (0, 1)"),
    (lambda: astar(grid8(), (0, 0), (2, 2), htab((-1, 0))), NF, "the heuristic table's cell (-1, 0)"),
    (lambda: astar(grid8(), (0, 0), (2, 2), lambda c: "far"), HE, "h((0, 0)) returned 'far'"),
    (lambda: astar(grid8(), (0, 0), (2, 2), lambda c: None), HE, "h((0, 0)) returned None"),
    (lambda: astar(grid8(), (0, 0), (2, 2), lambda c: -1), HE, "h((0, 0)) = -1; a heuristic value"),
    (lambda: astar(grid8(), (0, 0), (2, 2), lambda c: nan), HE, "h((0, 0)) = nan"),
    (lambda: astar(grid8(), (0, 0), (2, 2), lambda c: 10**400), HE, "is too large"),
    (lambda: astar(grid8(), (0, 0), (2, 2), lambda c: np.ones(2)), HE, "returned array([1., 1.])"),
    (lambda: astar(grid8(), (0, 0), (2, 2), lambda c: True), HE, "h((0, 0)) returned True"),
    (lambda: astar(grid8(), (0, 0), (2, 2), lambda a, b: 0), HE, "must be a function of one argument"),
    (lambda: astar(grid8(), (0, 0), (2, 2), [1]), HE, "heuristic [1] is not a name, table or function"),
    (lambda: astar(grid8(), (0, 0), (2, 2), "manhatan"), HE, "unknown grid heuristic 'manhatan'"),
    # ---------------------------------------------------------------- the searches' door
    (lambda: bfs(None, "A"), IE, "BFS searches a lecturekit Graph or GridMap, got NoneType"),
    (lambda: dfs({"A": {}}, "A"), IE, "got dict"),
    (lambda: dijkstra(nx.path_graph(2), 0), IE, "got networkx.Graph; convert a networkx graph"),
    (lambda: astar(np.zeros((3, 3)), (0, 0), (2, 2)), IE, "got numpy.ndarray; make an occupancy array"),
    (lambda: bfs(sg(), ["S"], "G"), NF, "start ['S'] is not a node"),
    (lambda: bfs(sg(), "S", {}), NF, "goal {} is not a node"),
    (lambda: dfs(sg(), "S", "Z"), NF, "goal 'Z' is not a node"),
    (lambda: bfs(sg(), "S", "G", trace="yes"), IE, "trace must be True or False, got 'yes'"),
    (lambda: dfs(sg(), "S", trace=1), IE, "trace must be True or False, got 1"),
    (lambda: dijkstra(sg(), "S", trace=None), IE, "trace must be True or False, got None"),
    (lambda: astar(sg(), "S", "G", trace="no"), IE, "trace must be True or False, got 'no'"),
    (lambda: astar(sg(), "S", "G", check="no"), IE, "check must be True or False, got 'no'"),
    (lambda: wavefront(sg(), "S", "G"), IE, "wavefront numbers the cells of a GridMap, got Graph"),
    (lambda: wavefront(grid(), (0, 0), None), IE, "wavefront needs a goal"),
    (lambda: wavefront(grid(), (0, 0), (2, 2), trace="x"), IE, "trace must be True or False"),
    (lambda: wavefront(grid(), (-1, 0), (2, 2)), NF, "start (-1, 0) is not a cell"),
    (lambda: bfs(grid(), (0, 0), (1, 1)), BC, "goal (1, 1) is inside an obstacle"),
    (lambda: dfs(grid(), np.array([0, 0, 0]), (2, 2)), NF, "start array([0, 0, 0]) is not a cell"),
    (lambda: dijkstra(Graph.from_edges([("A", "B", -1)]), "A"), EC, "edge 'A'-'B' has cost -1.0"),
    (lambda: dijkstra(Graph.from_edges(BIG), "A", "C"), EC, "could overflow to inf"),
    (lambda: astar(Graph.from_edges(BIG), "A", "C", "zero"), EC, "scale all the costs down"),
    (lambda: bfs(Graph.from_edges(BIG), "A", "C"), EC, "edge 'A'-'B' has cost 1e+308, so large"),
    (lambda: astar(sg(), "S", None), IE, "A* needs a goal"),
    (lambda: astar(sg(), "S", "G", heuristic="manhattan"), HE, "is a grid heuristic"),
    (lambda: astar(sg(), "S", "G", heuristic="foo"), HE, "unknown heuristic 'foo'"),
    (lambda: astar(sg(), "S", "G", heuristic=5), HE, "heuristic 5 is not a table or function"),
    (lambda: astar(sg(), "S", "G", heuristic=lambda a, b: 0), HE, "must be a function of one argument"),
    (lambda: astar(sg(), "S", "G", heuristic=lambda n: "x"), HE, "h('S') returned 'x'"),
    (lambda: astar(Graph.from_edges(E), "A", "B"), HE, "this graph has no heuristic table"),
    (lambda: astar(sg(), "S", "G", heuristic={"S": 0}), HE, "the heuristic table has no value for 'A'"),
    (lambda: dijkstra_table(grid(), (0, 0)), IE, "got GridMap"),
    (lambda: dijkstra_table(None, "A"), IE, "got NoneType"),
    (lambda: dijkstra_table(af(), "Z"), NF, "start 'Z' is not a node"),
    (lambda: check_heuristic(sg(), "Z"), NF, "goal 'Z' is not a node"),
    (lambda: check_heuristic(None, "G"), IE, "check_heuristic searches a lecturekit Graph"),
    (lambda: check_heuristic(sg(), "G", "manhattan"), HE, "is a grid heuristic"),
    (lambda: check_heuristic(grid(), (1, 1)), BC, "goal (1, 1) is inside an obstacle"),
    (lambda: check_heuristic(grid8(), (2, 2), htab((1, 1), nan)), HE, "h((1, 1)) = nan"),
    (lambda: check_heuristic(Graph.from_edges([("A", "B", inf)]), "B", "zero"), EC, "has cost inf"),
    # ---------------------------------------------------------------- Trace
    (lambda: tr().state_at(10**6), IE, "step 1000000 is out of range; this trace has steps 0 to 6"),
    (lambda: tr().state_at(-1), IE, "step -1 is out of range"),
    (lambda: tr().state_at(1.0), IE, "step must be a whole number, got 1.0"),
    (lambda: tr().state_at(True), IE, "step must be a whole number, got True"),
    (lambda: tr().state_at("1"), IE, "step must be a whole number, got '1'"),
    (lambda: tr().state_at(None), IE, "got None; pass a whole number from 0 to 6"),
    (lambda: tr().sentence(10**6), IE, "step 1000000 is out of range; this trace has steps 0 to 6"),
    (lambda: tr().sentence(0.0), IE, "step must be a whole number, got 0.0"),
    (lambda: tr().sentence(False), IE, "step must be a whole number, got False"),
    (lambda: tr().step_events(7), IE, "step 7 is out of range"),
    (lambda: tr().find_next(99, "update"), IE, "step 99 is out of range"),
    (lambda: tr().find_next(0, None), IE, "kinds must be an event kind or a list of them, got None"),
    (lambda: tr().find_next(0, [1]), IE, "kinds must be an event kind"),
    (lambda: tr().find_next(0, []), IE, "kinds must be an event kind"),
    (lambda: tr().describe("expand"), IE, "describe needs an Event"),
    (lambda: tr().describe(ev0(), closed=None), IE, "closed must be a set of nodes, got None"),
    (lambda: Trace(None), IE, "algorithm must be the search's name, got None"),
    (lambda: Trace("bfs", decode=5), IE, "decode must be a function, got 5"),
    (lambda: Trace("bfs", label=None), IE, "label must be a function, got None"),
    # ---------------------------------------------------------------- DijkstraTable
    (lambda: DijkstraTable(None, []), IE, "needs the result of dijkstra(..., trace=True)"),
    (lambda: DijkstraTable(dijkstra(af(), "A", "F"), ["A"]), IE, "needs the result of dijkstra"),
    (lambda: DijkstraTable(bfs(af(), "A", "F", trace=True), ["A"]), IE, "needs the result of dijkstra"),
    (lambda: DijkstraTable(res(), "AB"), IE, "columns must be a list, got 'AB'"),
    (lambda: DijkstraTable(res(), ["Z"]), NF, "column 'Z' is not a node"),
    (lambda: tbl().to_html(upto="x"), IE, "upto must be a whole number, got 'x'"),
    (lambda: tbl().to_html(upto=-1), IE, "upto must be >= 0, got -1"),
    (lambda: tbl().to_html(highlight="A"), IE, "highlight must be a list, got 'A'"),
    (lambda: tbl().to_html(highlight=[[0, "A"]]), IE, "highlight must hold (row index, node) pairs"),
    (lambda: tbl().cell_text(None, "A"), IE, "row must be one of table.rows"),
    (lambda: tbl().cell_text(tbl().rows[0], "Z"), NF, "node 'Z' is not a column of this table"),
    # ---------------------------------------------------------------- examples
    (lambda: examples.astar_sg("no"), IE, "admissible must be True or False, got 'no'"),
    (lambda: examples.astar_sg(1), IE, "admissible must be True or False, got 1"),
    (lambda: examples.dstar_grid(6), IE, "connectivity must be 4 or 8, got 6"),
    (lambda: examples.dstar_grid("8"), IE, "connectivity must be 4 or 8, got '8'"),
]


@pytest.mark.parametrize("call,error,phrase", CASES, ids=[f"case{k:03d}" for k in range(len(CASES))])
def test_bad_input_raises_a_lecturekit_error_that_names_the_value(call, error, phrase):
    with pytest.raises(error) as err:
        call()
    assert isinstance(err.value, LecturekitError)
    assert phrase in str(err.value), str(err.value)


def test_the_catalogue_is_long_enough():
    assert len(CASES) >= 130


# ---------------------------------------------------------------------- behaviours chosen here
@pytest.mark.parametrize("weights", [(10, 100), (100, 10)])
def test_a_multigraph_keeps_the_cheapest_parallel_edge(weights):
    M = nx.MultiGraph()
    for w in weights:
        M.add_edge("a", "b", weight=w)
    M.add_edge("b", "c", weight=1)
    g = Graph.from_networkx(M)
    assert g.cost("a", "b") == 10 and g.cost("b", "a") == 10 and g.number_of_edges() == 2
    assert dijkstra(g, "a", "c").cost == 11
    D = nx.MultiDiGraph([("a", "b", {"weight": 100}), ("a", "b", {"weight": 10}), ("b", "a", {"weight": 7})])
    d = Graph.from_networkx(D)
    assert d.directed and d.cost("a", "b") == 10 and d.cost("b", "a") == 7


def test_bfs_and_dfs_treat_an_infinite_edge_as_blocked():
    g = Graph.from_edges([("A", "B", 1), ("B", "C", inf)])
    for search in (bfs, dfs):
        r = search(g, "A", "C", trace=True)
        assert not r.found and r.path == [] and r.cost == inf
        assert "C" not in r.expanded and all(ev.node != "C" for ev in r.trace.events)
    detour = Graph.from_edges([("A", "B", 1), ("B", "C", inf), ("A", "D", 1), ("D", "E", 1), ("E", "C", 1)])
    for search in (bfs, dfs):
        r = search(detour, "A", "C")
        assert r.found and r.path == ["A", "D", "E", "C"] and r.cost == 3
    g = Graph.from_edges([("A", "B", 1), ("B", "C", 1)])
    g.set_cost("B", "C", inf)  # how a replanner blocks an edge
    assert not bfs(g, "A", "C").found
    g.set_cost("B", "C", 2)  # and opens it again
    assert bfs(g, "A", "C").cost == 3


def test_grid_heuristic_tables_and_functions_that_are_valid_still_work():
    table = htab()
    table.update({c: math.hypot(2 - c[0], 2 - c[1]) for c in table})
    r = astar(grid8(), (0, 0), (2, 2), table)
    assert math.isclose(r.cost, 2 * math.sqrt(2))
    assert check_heuristic(grid8(), (2, 2), table).admissible
    assert math.isclose(astar(grid8(), (0, 0), (2, 2), lambda c: np.float64(0)).cost, 2 * math.sqrt(2))
    assert math.isclose(astar(grid8(), (0, 0), (2, 2), lambda c: 0).cost, 2 * math.sqrt(2))


def test_blank_lines_around_a_text_map_are_fine():
    grid = GridMap.from_text("""

        S..
        ..G

        """)
    assert grid.shape == (2, 3) and grid.start == (0, 0) and grid.goal == (1, 2)


def test_numpy_step_numbers_and_cells_are_accepted():
    trace = tr()
    assert trace.state_at(np.int64(1)).current == trace.state_at(1).current == "A"
    assert trace.sentence(np.int64(2)) == trace.sentence(2)
    assert trace.find_next(np.int32(0), ["update", "push"]) == 1
    g = grid()
    assert g.require_free(np.array([0, 2]), "start") == (0, 2)
    assert g.set_blocked(np.argwhere(np.eye(3, dtype=bool))[1:2]) == []  # (1, 1): already a wall
    assert bfs(g, (np.int64(0), np.int64(0)), (2, 2)).found
    assert Graph(directed=np.bool_(True)).directed is True


def test_set_blocked_checks_every_cell_before_changing_any():
    g = grid()
    with pytest.raises(NodeNotFoundError):
        g.set_blocked([(0, 1), (9, 9)])
    assert g.is_free((0, 1)) and bfs(g, (0, 0), (2, 2)).found


def test_an_edge_listed_twice_with_one_cost_is_fine():
    g = Graph.from_edges([("A", "B", 2), ("B", "A", 2), ("A", "B", 2)])
    assert g.edges() == [("A", "B", 2.0)]


# ---------------------------------------------------------------------- garbage anywhere
GARBAGE = [None, "x", "no", "", -1, 0, 1.5, nan, inf, -inf, 10**400, [], {}, (), [[1]], (1, 2), (-1, 0),
           [(0, 0)], np.array([1, 2]), np.zeros((2, 2)), np.int64(1), np.float64(2.5), np.array(3),
           True, False, object(), lambda *a: 0, {"A": "BC"}, set(), b"x", 1j, [("A", "B")]]

EXAMPLES = {
    "Graph": (Graph, [False]),
    "Graph.from_edges": (
        lambda e, h, p, d, n: Graph.from_edges(e, heuristic=h, positions=p, directed=d, nodes=n),
        [[("A", "B", 1)], {"A": 0, "B": 0}, {"A": (0, 0)}, False, ["A"]]),
    "Graph.from_adjacency": (lambda a, h, p, d: Graph.from_adjacency(a, heuristic=h, positions=p, directed=d),
                             [dict(ADJ), None, None, False]),
    "Graph.from_networkx": (Graph.from_networkx, [nx.path_graph(3), "weight", 1.0]),
    "Graph.add_node": (lambda n: Graph().add_node(n), ["A"]),
    "Graph.add_edge": (lambda u, v, c: Graph().add_edge(u, v, c), ["A", "B", 1]),
    "Graph.set_positions": (lambda p: sg().set_positions(p), [{"S": (0, 0)}]),
    "Graph.set_heuristic": (lambda h: sg().set_heuristic(h), [{"S": 0}]),
    "Graph.set_cost": (lambda u, v, c: sg().set_cost(u, v, c), ["S", "A", 2]),
    "Graph.neighbors": (lambda u: list(sg().neighbors(u)), ["S"]),
    "Graph.predecessors": (lambda u: list(sg().predecessors(u)), ["S"]),
    "Graph.cost": (lambda u, v: sg().cost(u, v), ["S", "A"]),
    "Graph.has_edge": (lambda u, v: sg().has_edge(u, v), ["S", "A"]),
    "Graph.__contains__": (lambda u: u in sg(), ["S"]),
    "Graph.require_node": (lambda n: sg().require_node(n, "start"), ["S"]),
    "Graph.heuristic_function": (lambda goal, t: sg().heuristic_function(goal, t), ["G", None]),
    "Graph.adjacent": (lambda u: sg().adjacent(u), ["S"]),
    "Graph.index_neighbors": (lambda u: sg().index_neighbors(u), ["S"]),
    "Graph.node_label": (lambda u: sg().node_label(u), ["S"]),
    "Graph.check_costs": (lambda a: sg().check_costs(a), ["dijkstra"]),
    "GridMap": (lambda o, c, s, t: GridMap(o, c, start=s, goal=t), [Z, 4, (0, 0), (1, 1)]),
    "GridMap.from_text": (GridMap.from_text, ["S.\n.G", 4]),
    "GridMap.random": (GridMap.random, [5, 5, 0.2, 0, 4, [(0, 0)]]),
    "GridMap.with_connectivity": (lambda c: grid().with_connectivity(c), [4]),
    "GridMap.in_bounds": (lambda c: grid().in_bounds(c), [(0, 0)]),
    "GridMap.is_free": (lambda c: grid().is_free(c), [(0, 0)]),
    "GridMap.__contains__": (lambda c: c in grid(), [(0, 0)]),
    "GridMap.require_free": (lambda c: grid().require_free(c, "start"), [(0, 0)]),
    "GridMap.require_cell": (lambda c: grid().require_cell(c, "cell"), [(1, 1)]),
    "GridMap.neighbors": (lambda c: grid().neighbors(c), [(0, 0)]),
    "GridMap.set_blocked": (lambda c, b: grid().set_blocked(c, b), [[(0, 1)], True]),
    "GridMap.heuristic_function": (lambda goal, h: grid().heuristic_function(goal, h), [(2, 2), "octile"]),
    "GridMap.heuristic_warning": (lambda h: grid().heuristic_warning(h), ["manhattan"]),
    "GridMap.to_text": (lambda p, m: grid().to_text(p, m), [[(0, 1)], {(0, 2): "x"}]),
    "bfs": (lambda sp, s, t, trace: bfs(sp, s, t, trace=trace), [sg(), "S", "G", False]),
    "dfs": (lambda sp, s, t, trace: dfs(sp, s, t, trace=trace), [grid(), (0, 0), (2, 2), False]),
    "wavefront": (lambda sp, s, t, trace: wavefront(sp, s, t, trace=trace), [grid(), (0, 0), (2, 2), False]),
    "dijkstra": (lambda sp, s, t, trace: dijkstra(sp, s, t, trace=trace), [sg(), "S", "G", False]),
    "dijkstra on a grid": (lambda s, t: dijkstra(grid(), s, t), [(0, 0), (2, 2)]),
    "dijkstra_table": (dijkstra_table, [af(), "A", "F"]),
    "astar": (lambda sp, s, t, h, trace, check: astar(sp, s, t, h, trace=trace, check=check),
              [sg(), "S", "G", None, False, False]),
    "astar on a grid": (lambda s, t, h: astar(grid8(), s, t, h), [(0, 0), (2, 2), "octile"]),
    "check_heuristic": (check_heuristic, [sg(), "G", None]),
    "check_heuristic on a grid": (lambda goal, h: check_heuristic(grid(), goal, h), [(2, 2), None]),
    "Trace": (Trace, ["bfs", lambda n: n, str, None, None]),
    "Trace.state_at": (lambda k: tr().state_at(k), [1]),
    "Trace.step_events": (lambda k: tr().step_events(k), [1]),
    "Trace.sentence": (lambda k: tr().sentence(k), [1]),
    "Trace.find_next": (lambda k, kinds: tr().find_next(k, kinds), [0, "update"]),
    "Trace.describe": (lambda ev, closed: tr().describe(ev, closed), [ev0(), frozenset()]),
    "DijkstraTable": (DijkstraTable, [res(), ["A", "B"]]),
    "DijkstraTable.cell_text": (lambda r, n: tbl().cell_text(r, n), [tbl().rows[0], "A"]),
    "DijkstraTable._repr_html_": (lambda u, hl: tbl().to_html(u, hl), [2, {(0, "A")}]),
    "examples.astar_sg": (examples.astar_sg, [False]),
    "examples.dstar_grid": (examples.dstar_grid, [8]),
}


@pytest.mark.parametrize("name", list(EXAMPLES))
def test_garbage_in_any_argument_works_or_raises_a_lecturekit_error(name):
    fn, args = EXAMPLES[name]
    fn(*args)  # the example call itself works
    wrong = []
    for position in range(len(args)):
        for junk in GARBAGE:
            call = list(args)
            call[position] = junk
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")  # astar(check=True) may warn: not an error
                    fn(*call)
            except LecturekitError:
                pass
            except Exception as err:  # anything else is the bug this test looks for
                wrong.append(f"argument {position} = {junk!r:.40}: {type(err).__name__}: {err}")
    assert not wrong, "\n".join(wrong)
