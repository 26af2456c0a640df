"""Graph and GridMap: building, reading, interop."""

import math

import networkx as nx
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from strategies import graphs, grids

from lecturekit import Graph, GridMap
from lecturekit.search import astar, wavefront


def test_graph_insertion_order_and_direction():
    g = Graph.from_edges([("A", "C", 1), ("A", "B", 2)], heuristic={"A": 3, "B": 0, "C": 1},
                         positions={"A": (0, 0)})
    assert [v for v, _ in g.neighbors("A")] == ["C", "B"]
    assert g.cost("B", "A") == 2 and g.positions["A"] == (0.0, 0.0)
    d = Graph.from_edges([("A", "B", 2)], directed=True)
    assert d.has_edge("A", "B") and not d.has_edge("B", "A")
    assert list(d.predecessors("B")) == [("A", 2.0)]


def test_networkx_round_trip_keeps_costs_positions_and_heuristic():
    g = Graph.from_edges([("A", "B", 2), ("B", "C", 0.5)], heuristic={"A": 1, "B": 0.5, "C": 0},
                         positions={"A": (0, 0), "B": (1, 0), "C": (2, 0)}, directed=True)
    G = g.to_networkx()
    assert isinstance(G, nx.DiGraph) and G["B"]["C"]["weight"] == 0.5
    back = Graph.from_networkx(G)
    assert back.edges() == g.edges() and back.heuristic == g.heuristic
    assert back.positions == g.positions and back.directed


def test_from_adjacency_refuses_asymmetric_undirected_lists():
    with pytest.raises(ValueError, match="'A'->'B' with cost 1.0 but 'B'->'A' with 2"):
        Graph.from_adjacency({"A": [("B", 1)], "B": [("A", 2)]})


def test_text_map_parsing_and_rendering():
    grid = GridMap.from_text("""
        S.#
        ..#
        ..G""")
    assert grid.shape == (3, 3) and grid.start == (0, 0) and grid.goal == (2, 2)
    assert grid.occupancy.tolist() == [[False, False, True], [False, False, True],
                                       [False, False, False]]
    assert grid.to_text(path=[(1, 0), (2, 1)]) == "S.#\n*.#\n.*G"
    with pytest.raises(ValueError, match="unknown map character 'x' at row 0, column 1"):
        GridMap.from_text("Sx")
    with pytest.raises(ValueError, match="row 1 of the map has 2 characters but row 0 has 3"):
        GridMap.from_text("...\n..")


def test_diagonal_moves_cost_sqrt2_and_never_cut_a_corner():
    grid = GridMap.from_text("""
        ..
        #.""", connectivity=8)
    assert dict(grid.neighbors_of((0, 0))) == {(0, 1): 1.0}  # (1,1) would cut the corner of #
    open_ = GridMap(np.zeros((2, 2), bool), connectivity=8)
    assert dict(open_.neighbors_of((0, 0))) == {(0, 1): 1.0, (1, 0): 1.0, (1, 1): math.sqrt(2)}
    assert [c for c, _ in open_.neighbors_of((1, 1))] == [(0, 1), (1, 0), (0, 0)]  # N, W, NW


def test_grid_heuristics_by_name():
    grid = GridMap(np.zeros((5, 5), bool), connectivity=8)
    goal = (4, 4)
    values = {name: grid.heuristic_function(goal, name)(grid.index((1, 2)))
              for name in ("manhattan", "euclidean", "octile", "chebyshev", "zero")}
    assert values == pytest.approx({"manhattan": 5, "euclidean": math.hypot(3, 2),
                                    "octile": 3 + (math.sqrt(2) - 1) * 2, "chebyshev": 3,
                                    "zero": 0})
    assert grid.heuristic_warning("manhattan") and not grid.heuristic_warning("octile")
    assert grid.with_connectivity(4).heuristic_warning("manhattan") is None


@given(st.integers(1, 9), st.integers(1, 9), st.data())
def test_grid_heuristics_are_the_distances_from_every_cell_on_any_shape(rows, cols, data):
    grid = GridMap(np.zeros((rows, cols), bool), connectivity=8)
    goal = (data.draw(st.integers(0, rows - 1)), data.draw(st.integers(0, cols - 1)))
    h = {name: grid.heuristic_function(goal, name) for name in
         ("manhattan", "euclidean", "octile", "chebyshev")}
    for r in range(rows):
        for c in range(cols):
            dr, dc = abs(r - goal[0]), abs(c - goal[1])
            i = grid.index((r, c))
            assert h["manhattan"](i) == dr + dc
            assert h["chebyshev"](i) == max(dr, dc)
            assert h["euclidean"](i) == pytest.approx(math.hypot(dr, dc))
            assert h["octile"](i) == pytest.approx(max(dr, dc) + (math.sqrt(2) - 1) * min(dr, dc))


def test_manhattan_with_diagonals_can_cost_optimality_octile_cannot():
    grid = GridMap(np.zeros((12, 12), bool), connectivity=8)
    grid.set_blocked([(r, 6) for r in range(1, 12)])
    best = astar(grid, (11, 0), (11, 11), heuristic="octile").cost
    assert math.isclose(astar(grid, (11, 0), (11, 11), heuristic="zero").cost, best)
    assert astar(grid, (11, 0), (11, 11), heuristic="manhattan").cost >= best


def test_wavefront_numbers_as_the_lecture_does():
    grid = GridMap.from_text("""
        S...
        .##.
        ...G""")
    r = wavefront(grid, grid.start, grid.goal, trace=True)
    assert r.numbers.tolist() == [[7, 6, 5, 4], [6, 1, 1, 3], [5, 4, 3, 2]]
    assert r.path[0] == (0, 0) and r.path[-1] == (2, 3) and r.cost == 5
    nums = [r.numbers[c] for c in r.path]
    assert nums == list(range(7, 1, -1))  # strictly down the numbers
    assert r.trace.state_at(1).current == (2, 3)  # the wave starts at the goal


def test_wavefront_unreachable_cells_stay_zero():
    grid = GridMap.from_text("""
        S#.
        ##G""")
    r = wavefront(grid, grid.start, grid.goal)
    assert not r.found and r.path == [] and r.cost == math.inf
    assert r.numbers.tolist() == [[0, 1, 3], [1, 1, 2]]


def test_set_blocked_and_copy_are_independent():
    grid = GridMap.from_text("S..\n..G")
    other = grid.copy()
    assert other.set_blocked([(0, 1)]) == [(0, 1)]
    assert grid.is_free((0, 1)) and not other.is_free((0, 1))
    assert other.set_blocked([(0, 1)]) == []  # already blocked: no change


# ---------------------------------------------------------------------- the move table
def table_moves(table, u):
    """The moves the searches read out of a MoveTable, as (node, cost) pairs."""
    return [(table.node(u + d), c) for d, c in table.moves[table.kind[u]]]


@given(graphs(integer=False))
def test_a_graphs_move_table_lists_its_edges_in_order(case):
    g = case[0]
    table = g.move_table()
    for u, name in enumerate(table.names):
        assert table.number(name) == u and table.index(u) == name
        assert table_moves(table, u) == list(g.neighbors(name))


def test_a_graphs_move_table_follows_cost_changes():
    g = Graph.from_edges([("A", "B", 1), ("B", "C", 2)])
    before = g.move_table()
    g.set_cost("B", "C", 5)
    g.add_edge("C", "D", 1)
    after = g.move_table()
    assert table_moves(after, after.number("B")) == [("A", 1.0), ("C", 5.0)]
    assert table_moves(after, after.number("D")) == [("C", 1.0)]
    assert table_moves(before, before.number("B")) == [("A", 1.0), ("C", 2.0)]  # a snapshot


@given(grids(max_side=7))
def test_a_grids_move_table_lists_every_cells_moves(case):
    grid = case[0]
    table = grid.move_table()
    rows, cols = grid.shape
    for r in range(rows):
        for c in range(cols):
            i = grid.index((r, c))
            want = grid.neighbors_of((r, c)) if grid.is_free((r, c)) else []  # an obstacle: none
            assert table_moves(table, i) == want


def test_a_grids_move_table_sees_later_changes():
    grid = GridMap.from_text("""
        ...
        ...
        ...""", connectivity=8)
    table = grid.move_table()
    centre = grid.index((1, 1))
    assert len(table_moves(table, centre)) == 8
    grid.set_blocked([(0, 1)])  # N is now an obstacle, and NE and NW pass its side
    assert [cell for cell, _ in table_moves(table, centre)] == [(1, 2), (2, 1), (1, 0), (2, 2), (2, 0)]
    assert table_moves(table, grid.index((0, 1))) == []
