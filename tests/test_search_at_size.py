"""The library at size: check_heuristic on grids with numpy gives the report the
cell-by-cell check gave, and the Dijkstra table refuses what no screen shows."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from strategies import grids

from lecturekit import Graph, GridMap
from lecturekit.errors import InvalidInputError
from lecturekit.search import DijkstraTable, check_heuristic, dijkstra, dijkstra_table
from lecturekit.search.astar import _heuristic_for
from lecturekit.search.dijkstra import MAX_TABLE_NODES


def reference_grid_report(grid, goal, heuristic=None):
    """check_heuristic on a grid as it was: a Dijkstra, then every cell and move in Python."""
    h = _heuristic_for(grid, goal, heuristic)
    dist = dijkstra(grid, goal).g
    nodes = grid.free_cells
    edges = [(u, grid.node(j), w) for u in nodes for j, w in grid.index_neighbors(grid.index(u))]
    hv = {n: h(grid.index(n)) for n in nodes}
    true = {n: dist.get(n, math.inf) for n in nodes}
    over = [(n, hv[n], true[n]) for n in nodes if hv[n] > true[n] + 1e-9 and true[n] < math.inf]
    bad = [(u, v, w, hv[u], hv[v]) for u, v, w in edges if hv[u] > w + hv[v] + 1e-9]
    return hv, true, over, bad


def same_cost(a, b):
    return a == b or math.isclose(a, b, rel_tol=1e-12)


@given(grids(max_side=9), st.sampled_from([None, "manhattan", "euclidean", "octile",
                                            "chebyshev", "zero", "table", "function"]),
       st.integers(0, 2**16))
def test_numpy_check_heuristic_gives_the_report_of_the_cell_by_cell_check(case, name, seed):
    grid, _, _, goal = case
    rng = np.random.default_rng(seed)
    heuristic = name
    if name == "table":  # often overestimating and inconsistent
        heuristic = {c: float(rng.integers(0, 6)) for c in grid.free_cells}
    elif name == "function":
        heuristic = lambda c: abs(c[0] - goal[0]) * 1.5 + (c[1] % 2)  # noqa: E731
    hv, true, over, bad = reference_grid_report(grid, goal, heuristic)
    report = check_heuristic(grid, goal, heuristic)
    assert report.goal == goal
    assert report.h == hv and list(report.h) == list(hv)
    assert [type(v) for v in report.h.values()] == [type(v) for v in hv.values()]
    assert list(report.true_cost) == list(true)
    assert all(same_cost(report.true_cost[n], t) for n, t in true.items())
    assert [(n, h) for n, h, _ in report.overestimates] == [(n, h) for n, h, _ in over]
    assert all(same_cost(a[2], b[2]) for a, b in zip(report.overestimates, over))
    assert report.inconsistent == bad
    assert report.admissible == (not over) and report.consistent == (not bad)


def test_check_heuristic_on_a_grid_knows_every_cell_and_move():
    grid = GridMap.from_text("""
        S..#.
        .#.##
        ....G""", connectivity=8)
    report = check_heuristic(grid, grid.goal, {c: 9.0 for c in grid.free_cells})
    assert report.true_cost[(0, 4)] == math.inf  # walled off: ∞, and not an overestimate
    assert (0, 4) not in [n for n, _, _ in report.overestimates]
    assert report.h[grid.goal] == 9.0 and report.true_cost[grid.goal] == 0.0
    assert not report.admissible and report.consistent  # the same h everywhere is consistent


def test_the_dijkstra_table_refuses_what_no_screen_shows_and_names_the_way_out():
    big = Graph.from_edges([(i, i + 1, 1) for i in range(MAX_TABLE_NODES)])  # 61 nodes
    with pytest.raises(InvalidInputError, match=r"61 nodes; more than 60 .*trace=True"):
        dijkstra_table(big, 0)
    with pytest.raises(InvalidInputError, match=r"61 expansions; more than 60 .*stepper"):
        DijkstraTable(dijkstra(big, 0, trace=True), [0, 1])
    fits = Graph.from_edges([(i, i + 1, 1) for i in range(MAX_TABLE_NODES - 1)])
    table = dijkstra_table(fits, 0)
    assert len(table.rows) == len(table.columns) == MAX_TABLE_NODES
    assert table.rows[-1].values[MAX_TABLE_NODES - 1] == MAX_TABLE_NODES - 1


def test_a_grid_report_reads_like_the_dict_it_stands_for():
    grid = GridMap.from_text("S..#\n.#..\n...G", connectivity=4)
    report = check_heuristic(grid, grid.goal, "manhattan")
    as_dict = dict(report.h)
    assert report.h == as_dict and len(report.h) == len(grid.free_cells) == len(as_dict)
    assert list(report.h) == sorted(grid.free_cells) and report.h[(0, 0)] == 5
    assert isinstance(report.h[(0, 0)], int) and isinstance(report.true_cost[(0, 0)], float)
    assert report.true_cost[(2, 3)] == 0.0 and report.true_cost.get((0, 3), "none") == "none"
    for missing in [(0, 3), (9, 9), (-1, 0), "S", None]:  # a wall, outside, not a cell
        assert missing not in report.h
    table = {c: 2 * h for c, h in report.h.items()}  # a table keeps its own numbers
    assert check_heuristic(grid, grid.goal, table).h[(0, 0)] == 10
