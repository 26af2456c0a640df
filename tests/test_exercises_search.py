"""The search checkers teach: right answers pass, typical mistakes are named, garbage gets advice.

Every wrong answer is also checked not to give the right answer away.
"""

import math

import numpy as np
import pytest

from lecturekit import Graph, GridMap, examples
from lecturekit.exercises.search import (
    check_admissible,
    check_bfs_order,
    check_boxed,
    check_dfs_order,
    check_dijkstra_row,
    check_distance,
    check_f_value,
    check_next_expansion,
    check_path,
    check_wavefront,
)
from lecturekit.search import astar, bfs, dfs, dijkstra, dijkstra_table, wavefront

GARBAGE = [42, 3.5, object(), {"x": 1}, b"AB"]


def is_wrong(fb, *words):
    assert fb.status == "wrong", fb
    for w in words:
        assert w.lower() in fb.message.lower(), (w, fb.message)


def hides(fb, *values):
    for v in values:
        assert str(v) not in fb.message, (v, fb.message)


@pytest.fixture(scope="module")
def af():
    ex = examples.dijkstra_af()
    return ex.graph, dijkstra_table(ex.graph, "A", goal="F"), dijkstra(ex.graph, "A", "F", trace=True)


@pytest.fixture(scope="module")
def sg():
    ex = examples.astar_sg()
    return ex.graph, astar(ex.graph, "S", "G", trace=True)


@pytest.fixture(scope="module")
def an():
    ex = examples.astar_an()
    return ex.graph, astar(ex.graph, "A", "N", trace=True)


# ---------------------------------------------------------------- not answered yet
def test_every_checker_says_not_answered_to_none_and_ellipsis(af, sg, an):
    g_af, table, r_af = af
    g_sg, r_sg = sg
    grid = GridMap.from_text("S.\n.G")
    calls = [
        lambda a: check_bfs_order(g_af, "A", a),
        lambda a: check_dfs_order(g_af, "A", a),
        lambda a: check_path(r_af, a),
        lambda a: check_dijkstra_row(table, "B", a),
        lambda a: check_boxed(table, "D", a),
        lambda a: check_next_expansion(r_sg, 2, a),
        lambda a: check_f_value(r_sg, 3, "D", a),
        lambda a: check_admissible(g_sg, "G", a),
        lambda a: check_wavefront(grid, grid.goal, a),
        lambda a: check_distance((0, 0), (3, 4), a),
    ]
    for call in calls:
        for placeholder in (None, ...):
            fb = call(placeholder)
            assert fb.status == "not answered", fb
            assert "not answered yet" in str(fb)
            assert not fb


# ---------------------------------------------------------------- BFS / DFS
def test_bfs_order_right_in_every_accepted_form(an):
    g, _ = an
    want = bfs(g, "A").expanded
    for answer in (want, tuple(want), np.array(want), ", ".join(want), "-".join(want),
                   " ".join(want).lower(), " → ".join(want)):
        assert check_bfs_order(g, "A", answer).correct, answer


def test_a_string_without_separators_is_one_name_not_letters(an):
    g, _ = an
    want = bfs(g, "A").expanded
    fb = check_bfs_order(g, "A", "".join(want))
    assert fb.status == "invalid" and "separate them" in fb.message, fb


def test_bfs_order_typical_mistakes(an):
    g, _ = an
    # the depth-first order
    is_wrong(check_bfs_order(g, "A", dfs(g, "A").expanded), "depth-first", "first in, first out")
    # the goal tested when it is first seen (N is pushed by J)
    fb = check_bfs_order(g, "A", "A E B H F I C L J N", goal="N")
    is_wrong(fb, "first seen", "expanded")
    # one ring right, the order inside it wrong (B before E)
    fb = check_bfs_order(g, "A", "A B E H F I C L J M D K G N")
    is_wrong(fb, "position 2", "right distance", "neighbour order")
    hides(fb, "'E'", " E ")
    # a node from the next ring too early
    is_wrong(check_bfs_order(g, "A", "A E B F H I C L J M D K G N"), "deeper too early")
    # repeated node, wrong start, too short
    is_wrong(check_bfs_order(g, "A", "A E E"), "twice")
    is_wrong(check_bfs_order(g, "A", "E A"), "starts at the start node")
    is_wrong(check_bfs_order(g, "A", "A E B"), "goes on")


def test_dfs_order_right_and_wrong(an):
    g, _ = an
    assert check_dfs_order(g, "A", dfs(g, "A").expanded).correct
    is_wrong(check_dfs_order(g, "A", bfs(g, "A").expanded), "breadth-first")
    fb = check_dfs_order(g, "A", "A E B H")
    is_wrong(fb, "position 4", "expanded last")
    hides(fb, "C")


def test_order_garbage_gets_advice(an):
    g, _ = an
    for answer in GARBAGE + [["A", "Z"], ""]:
        fb = check_bfs_order(g, "A", answer)
        assert fb.status == "invalid", (answer, fb)
    assert "not a node" in check_bfs_order(g, "A", ["A", "Z"]).message
    assert "list of node names" in check_bfs_order(g, "A", 42).message


# ---------------------------------------------------------------- paths
def test_path_right(af, sg, an):
    _, _, r = af
    for answer in ("A-C-D-F", "A, C, D, F", ["A", "C", "D", "F"], "a c d f", np.array(["A", "C", "D", "F"])):
        assert check_path(r, answer).correct, answer
    assert check_path(r, "ACDF").status == "invalid"  # no separators: one (unknown) name
    assert check_path(sg[1], "S-A-C-G").correct
    assert check_path(an[1], "A E I J N").correct


def test_path_accepts_another_cheapest_path():
    g = Graph.from_edges([("S", "A", 1), ("S", "B", 1), ("A", "G", 1), ("B", "G", 1)])
    r = dijkstra(g, "S", "G")
    other = ["S", "B", "G"] if r.path == ["S", "A", "G"] else ["S", "A", "G"]
    fb = check_path(r, other)
    assert fb.correct and "also a cheapest" in fb.message


def test_path_typical_mistakes(af, sg, an):
    _, _, r = af
    # D1: the boxed order read as the path (with or without E)
    is_wrong(check_path(r, "A C B D E F"), "order the nodes were expanded")
    is_wrong(check_path(r, "A C B D F"), "order the nodes were expanded")
    is_wrong(check_path(r, "F D C A"), "from the goal back")
    fb = check_path(r, "A B F")
    is_wrong(fb, "costs 7", "cheaper")
    hides(fb, "5")
    # S-G: the direct edge is not the cheapest
    fb = check_path(sg[1], "S G")
    is_wrong(fb, "direct edge", "cheaper")
    hides(fb, "6")
    # A-N: through M is one more
    fb = check_path(an[1], "A E I M N")
    is_wrong(fb, "costs 15")
    hides(fb, "14")
    is_wrong(check_path(an[1], "A E N"), "no edge E-N")
    is_wrong(check_path(an[1], "E I J N"), "starts at the start")


def test_path_garbage(af):
    _, _, r = af
    for answer in GARBAGE + [["A", "Q"]]:
        assert check_path(r, answer).status == "invalid"


# ---------------------------------------------------------------- Dijkstra's table
ROW_B = {"A": 0, "B": 2, "C": 1, "D": 4, "E": 5, "F": 7}


def test_dijkstra_row_right_in_every_form(af):
    _, table, _ = af
    assert check_dijkstra_row(table, "B", ROW_B).correct
    assert check_dijkstra_row(table, 2, ROW_B).correct  # by index
    assert check_dijkstra_row(table, "B", [0, 2, 1, 4, 5, 7]).correct  # list in column order
    assert check_dijkstra_row(table, "B", {k: float(v) for k, v in ROW_B.items()}).correct
    for inf in (math.inf, "inf", "∞", float("inf"), "Infinity"):
        row_a = {"A": 0, "B": 2, "C": 1, "D": inf, "E": inf, "F": inf}
        assert check_dijkstra_row(table, "A", row_a).correct, inf
    assert check_dijkstra_row(table, "C", {"A": 0, "B": 2, "C": 1, "D": 4, "E": 5, "F": "∞"}).correct


def test_dijkstra_row_value_not_carried_down(af):
    _, table, _ = af
    # the lecture's own warning: D through B is 2 + 3 = 5, but 4 is above
    fb = check_dijkstra_row(table, "B", {**ROW_B, "D": 5})
    is_wrong(fb, "D:", "carried down", "smaller")
    hides(fb, "4")
    # E has no edge from B: its 5 must come down (D4)
    fb = check_dijkstra_row(table, "B", {**ROW_B, "E": math.inf})
    is_wrong(fb, "E:", "no edge B-E", "carry it down")
    hides(fb, "5")


def test_dijkstra_row_other_mistakes(af):
    _, table, _ = af
    # edge cost alone (F = 5 = c(B,F) instead of 2 + 5)
    fb = check_dijkstra_row(table, "B", {**ROW_B, "F": 5})
    is_wrong(fb, "F:", "edge B-F alone")
    hides(fb, "7")
    # D2: the board's "from C you can go to F"
    row_c = {"A": 0, "B": 2, "C": 1, "D": 4, "E": 5, "F": math.inf}
    is_wrong(check_dijkstra_row(table, "C", {**row_c, "F": 6}), "no edge C-F")
    # D3: B forgotten in row C
    is_wrong(check_dijkstra_row(table, "C", {**row_c, "B": math.inf}), "no edge C-B", "carry")
    # row D: the old F kept although D-F is cheaper
    row_d = {"A": 0, "B": 2, "C": 1, "D": 4, "E": 5, "F": 5}
    fb = check_dijkstra_row(table, "D", {**row_d, "F": 7})
    is_wrong(fb, "old value", "cheaper")
    # a finished value changed
    is_wrong(check_dijkstra_row(table, "D", {**row_d, "C": 0}), "finished")
    # the row above copied unchanged (row C: D and E both change)
    row_a = {"A": 0, "B": 2, "C": 1, "D": math.inf, "E": math.inf, "F": math.inf}
    is_wrong(check_dijkstra_row(table, "C", row_a), "copied the row above")


def test_dijkstra_row_garbage(af):
    _, table, _ = af
    for answer in ("x", 3, [1, 2], {"A": 0}, {**ROW_B, "Z": 1}, {**ROW_B, "D": "four"},
                   {**ROW_B, "D": None}, {**ROW_B, "D": True}):
        fb = check_dijkstra_row(table, "B", answer)
        assert fb.status == "invalid", (answer, fb)
    assert "dict like" in check_dijkstra_row(table, "B", "x").message
    assert "no value for" in check_dijkstra_row(table, "B", {"A": 0}).message
    with pytest.raises(ValueError):
        check_dijkstra_row(table, "Q", ROW_B)
    with pytest.raises(ValueError):
        check_dijkstra_row(table, 17, ROW_B)


def test_boxed_with_the_lectures_tie(af):
    _, table, _ = af
    assert check_boxed(table, "C", "B").correct
    # row D: E and F tie at 5, the lecture takes either
    fe, ff = check_boxed(table, "D", "E"), check_boxed(table, "D", "f")
    assert fe.correct and ff.correct and "either" in ff.message
    # carried-down values count (row C: B's 2 carried, D 4 new)
    fb = check_boxed(table, "C", "D")
    is_wrong(fb, "carried")
    hides(fb, "B")
    is_wrong(check_boxed(table, "D", "D"), "already finished")
    is_wrong(check_boxed(table, "A", "D"), "not been reached")
    for answer in GARBAGE + ["Z"]:
        assert check_boxed(table, "C", answer).status == "invalid"


# ---------------------------------------------------------------- A* steps
def test_next_expansion_right(sg, an):
    _, r = sg
    assert check_next_expansion(r, 0, "S").correct
    assert check_next_expansion(r, 1, "A").correct
    assert check_next_expansion(r, 2, "c").correct
    assert check_next_expansion(r, 3, "G").correct
    # A..N after I: J and M tie at f = 12 and either is right
    _, ra = an
    assert check_next_expansion(ra, 3, "J").correct
    fm = check_next_expansion(ra, 3, "M")
    assert fm.correct and "either" in fm.message


def test_next_expansion_typical_mistakes(sg, an):
    _, r = sg
    # after C: G (f 6) next; B has the smallest g, D/G the wrong rules
    fb = check_next_expansion(r, 3, "B")
    is_wrong(fb, "smallest g", "f = g + h")
    fb = check_next_expansion(r, 2, "G")
    is_wrong(fb, "smallest h", "greedy")
    hides(fb, "C")
    is_wrong(check_next_expansion(r, 2, "S"), "already expanded")
    is_wrong(check_next_expansion(r, 2, "D"), "not on OPEN")
    _, ra = an
    # after E: among E's new successors I is best, and I is indeed next -> pick a non-best
    fb = check_next_expansion(ra, 2, "F")
    is_wrong(fb, "not the smallest")
    hides(fb, "I")


def test_next_expansion_only_successors_compared():
    # A has two successors; the best new one is worse than an older OPEN entry (B)
    g = Graph.from_edges([("S", "A", 1), ("S", "B", 2), ("A", "C", 5), ("A", "D", 6),
                          ("B", "G", 1), ("C", "G", 1), ("D", "G", 1)])
    r = dijkstra(g, "S", "G", trace=True)
    assert r.expanded[:2] == ["S", "A"]
    fb = check_next_expansion(r, 2, "C")
    is_wrong(fb, "just reached", "whole OPEN list")


def test_next_expansion_bfs_and_garbage(an):
    g, _ = an
    r = bfs(g, "A", "N", trace=True)
    assert check_next_expansion(r, 1, "E").correct
    is_wrong(check_next_expansion(r, 1, "H"), "first in, first out")
    rd = dfs(g, "A", "N", trace=True)
    is_wrong(check_next_expansion(rd, 1, "H"), "last in, first out")
    _, ra = an
    for answer in GARBAGE + ["Q", ["A", "B"]]:
        assert check_next_expansion(ra, 1, answer).status == "invalid"
    with pytest.raises(ValueError):
        check_next_expansion(ra, 6, "N")  # the search has stopped
    with pytest.raises(ValueError):
        check_next_expansion(dijkstra(g, "A", "N"), 1, "E")  # no trace


def test_f_value(sg, an):
    _, r = sg
    # after C is expanded: D has g = 5, h = 6
    for answer in (11, 11.0, "11", np.int64(11)):
        assert check_f_value(r, 3, "D", answer).correct
    fb = check_f_value(r, 3, "D", 6)
    is_wrong(fb, "h(D) alone", "counts g")
    hides(fb, "11")
    is_wrong(check_f_value(r, 3, "D", 5), "g(D) alone")
    is_wrong(check_f_value(r, 3, "D", 9), "only the last edge")
    # the S1 slip: B (not D) after A: g = 3, h = 4
    assert check_f_value(r, 2, "B", 7).correct
    is_wrong(check_f_value(r, 2, "B", 6), "last edge")
    # G before and after its update via C
    is_wrong(check_f_value(r, 3, "G", 12), "before it was updated")
    # A..N: N via M would be 15, not updated
    _, ra = an
    is_wrong(check_f_value(ra, 5, "N", 15), "not updated")
    for answer in ("eleven", [11], True, {}):
        assert check_f_value(r, 3, "D", answer).status == "invalid"
    with pytest.raises(ValueError):
        check_f_value(r, 1, "D", 11)  # D not reached yet


# ---------------------------------------------------------------- admissibility
def test_admissible(sg, an):
    g, _ = sg
    for answer in (["D"], "D", {"D"}, ("d",), np.array(["D"]), "d"):
        assert check_admissible(g, "G", answer).correct, answer
    fb = check_admissible(g, "G", [])
    is_wrong(fb, "at least one node overestimates")
    hides(fb, "D")
    # the exercise asks which nodes: True/False is no answer, never "correct"
    for answer in (True, False):
        assert check_admissible(g, "G", answer).status == "invalid"
    # S and D are inconsistent along an edge: listing exactly those is consistency, not admissibility
    is_wrong(check_admissible(g, "G", ["D", "S"]), "consistency")
    # h compared with the distance from S: S 5 > 0, A 3 > 1, B 4 > 3, D 6 > 5
    is_wrong(check_admissible(g, "G", ["S", "A", "B", "D"], start="S"), "distance from the start")
    is_wrong(check_admissible(g, "G", ["C", "D"]), "not this set")
    # the admissible A..N table, and the h(D) = 2 fix of S..G
    ga, _ = an
    assert check_admissible(ga, "N", []).correct
    assert check_admissible(ga, "N", "none").correct
    is_wrong(check_admissible(ga, "N", ["A"]), "consistency")
    assert check_admissible(examples.astar_sg(admissible=True).graph, "G", []).correct
    for answer in (42, ["Q"], 3.0, {"D": True}):
        assert check_admissible(g, "G", answer).status == "invalid"


def test_admissible_missing_with_a_direct_edge():
    g = Graph.from_edges([("S", "A", 1), ("A", "G", 1), ("S", "G", 5)],
                         heuristic={"S": 4, "A": 0, "G": 0})
    fb = check_admissible(g, "G", [])
    is_wrong(fb, "direct edge")
    hides(fb, "S")


# ---------------------------------------------------------------- wavefront
GRID = """
S....
.##..
...#.
...#G"""


def test_wavefront_right_and_typical_mistakes():
    grid = GridMap.from_text(GRID)
    want = wavefront(grid, grid.start, grid.goal).numbers
    assert check_wavefront(grid, grid.goal, want).correct
    assert check_wavefront(grid, grid.goal, want.tolist()).correct
    assert check_wavefront(grid, grid.goal, want.astype(float)).correct
    # G8: numbered outward from the obstacles (brushfire)
    brush = [[3, 2, 2, 3, 4], [2, 1, 1, 2, 3], [3, 2, 2, 1, 2], [4, 3, 2, 1, 2]]
    is_wrong(check_wavefront(grid, grid.goal, brush), "brushfire", "goal")
    # started at the start
    is_wrong(check_wavefront(grid, grid.goal, wavefront(grid, grid.start, grid.start).numbers),
             "start cell")
    # diagonal steps on a 4-connected grid
    eight = wavefront(grid.with_connectivity(8), grid.goal, grid.goal).numbers
    is_wrong(check_wavefront(grid, grid.goal, eight), "diagonally")
    # the goal numbered 0 (everything shifted)
    shifted = np.where(want > 1, want - 2, want)
    is_wrong(check_wavefront(grid, grid.goal, shifted), "same amount")
    # an obstacle not marked 1
    bad = want.copy()
    bad[1, 1] = 0
    is_wrong(check_wavefront(grid, grid.goal, bad), "(1, 1)", "obstacle")
    # one cell off: named, value not shown
    bad = want.copy()
    bad[0, 0] += 1
    fb = check_wavefront(grid, grid.goal, bad)
    is_wrong(fb, "(0, 0)")
    hides(fb, str(want[0, 0]))


def test_wavefront_unreachable_cells_and_garbage():
    grid = GridMap.from_text("""
        S.#.
        ..#.
        ..#G""")
    want = wavefront(grid, grid.goal, grid.goal).numbers
    assert want[0, 0] == 0
    bad = want.copy()
    bad[0, 0] = 9
    is_wrong(check_wavefront(grid, grid.goal, bad), "walled off")
    for answer in ("grid", 5, [[1, 2], [3, 4]], {"a": 1}, [["x"] * 4] * 3, [[1.5] * 4] * 3):
        assert check_wavefront(grid, grid.goal, answer).status == "invalid", answer
    assert "3x4" in check_wavefront(grid, grid.goal, 5).message


# ---------------------------------------------------------------- distances
def test_distance():
    assert check_distance((0, 0), (3, 4), 7).correct
    assert check_distance((0, 0), (3, 4), 5.0, "euclidean").correct
    assert check_distance((1, 1), (3, 4), 3.61, "euclidean").correct
    fb = check_distance((1, 1), (3, 4), 3.61)
    is_wrong(fb, "Euclidean")
    hides(fb, "5")
    is_wrong(check_distance((1, 1), (3, 4), 5, "euclidean"), "Manhattan")
    is_wrong(check_distance((1, 1), (3, 4), 13, "euclidean"), "square root")
    is_wrong(check_distance((1, 1), (3, 4), 3), "Chebyshev")
    for answer in ("far", [7], math.inf, True):
        assert check_distance((0, 0), (3, 4), answer).status == "invalid"
    with pytest.raises(ValueError):
        check_distance((0, 0), (1, 1), 2, "taxicab")
