"""The order of the calls never changes the answer.

A replanner is told about the world in whatever order the robot's loop finds
convenient: cells blocked before the robot moves or after, several moves and
changes between two replans.  Whatever the order, every replan must cost what
a fresh search from the robot's node finds.  And a search with a consistent
heuristic never reopens a node, even where two sums of 1 and √2 differ in the
last bit.

These properties failed before D* Lite's km grew by one quantum per move and
before best-first's "better way" test ignored last-bit differences (see the
module docs of ``lecturekit.search.dstar`` and ``lecturekit.search.bestfirst``).
"""

import math
import random

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from lecturekit import Graph, GridMap
from lecturekit.search import DStar, DStarLite, astar, dijkstra

PLANNERS = [DStar, DStarLite]


def fresh_cost(truth, robot, goal):
    """What a new search on the true map finds (blocked graph edges left out)."""
    if isinstance(truth, Graph):
        edges = [(u, v, c) for u, v, c in truth.edges() if c < math.inf]
        truth = Graph.from_edges(edges, nodes=truth.nodes, directed=truth.directed)
    return dijkstra(truth, robot, goal).cost


def assert_optimal(planner, truth):
    r = planner.replan()
    want = fresh_cost(truth, planner.robot, planner.goal)
    if want == math.inf:
        assert not r.found and r.cost == math.inf
    else:
        assert r.found and math.isclose(r.cost, want, rel_tol=1e-9, abs_tol=1e-12), (r.cost, want)
    return r


# ---------------------------------------------------------------------- grids
# Worlds are drawn from one seed with random.Random: a robot's script has too much
# structure (cells next to the planned path, steps along it) for hypothesis to find
# the rare float ties by itself, and a seed still replays and is reported.
def grid_world(seed):
    """A grid (open or cluttered, 4- or 8-connected), robot, goal and a script as a
    robot's loop would run it: "near" blocks cells next to the last plan (where the
    sensors find them), "block"/"free" any cells, "move" drives 1-3 steps along the
    last plan, "replan"; every script ends with a replan."""
    rng = random.Random(seed)
    rows, cols = rng.randint(3, 8), rng.randint(3, 8)
    grid = GridMap.random(rows, cols, rng.choice([0.0, 0.0, 0.0, 0.3]), seed=seed % 2**16,
                          connectivity=rng.choice([4, 8, 8, 8]))
    free = grid.free_cells
    if len(free) < 2:
        free = [(0, 0), (rows - 1, cols - 1)]
        grid.set_blocked(free, False)
    robot, goal = rng.choice(free), rng.choice(free)
    script = [("near", [(rng.randint(1, 10), rng.randint(-1, 1), rng.randint(-1, 1))]),
              ("move", 1), ("replan", None)]  # first the moment of the bug report: sensed, moved
    for _ in range(rng.randint(0, 6)):
        what = rng.choices(["near", "move", "block", "free", "replan"], [5, 5, 1, 1, 1])[0]
        if what == "near":
            arg = [(rng.randint(1, 10), rng.randint(-1, 1), rng.randint(-1, 1))
                   for _ in range(rng.randint(1, 2))]
        elif what == "move":
            arg = rng.randint(1, 3)
        elif what == "replan":
            arg = None
        else:
            arg = [(rng.randrange(rows), rng.randrange(cols)) for _ in range(rng.randint(1, 3))]
        script.append((what, arg))
    return grid, robot, goal, script


def along(planner, steps):
    """The cell ``steps`` further along the last plan than the robot (or None)."""
    path = planner.result.path
    if planner.robot not in path:
        return None
    i = path.index(planner.robot)
    return path[min(len(path) - 1, i + steps)]


def play_grid(kind, grid, robot, goal, script):
    truth = grid.copy()
    planner = kind(grid, robot, goal)
    planner.plan()
    rows, cols = grid.shape
    for what, arg in script:
        if what == "move":
            there = along(planner, arg)
            if there is not None and truth.is_free(there):
                planner.move_to(there)
        elif what == "replan":
            assert_optimal(planner, truth)
        else:
            if what == "near":
                path = planner.result.path or [planner.robot]
                arg = [(path[i % len(path)][0] + dr, path[i % len(path)][1] + dc) for i, dr, dc in arg]
                arg = [(r, c) for r, c in arg if 0 <= r < rows and 0 <= c < cols]
            cells = [c for c in arg if c not in (planner.robot, planner.goal)]
            truth.set_blocked(cells, what != "free")
            (planner.set_free if what == "free" else planner.set_blocked)(cells)
    return assert_optimal(planner, truth)


@settings(max_examples=1000)  # cheap, and the float ties it looks for are rare
@given(st.integers(0, 2**32))
def test_dstar_lite_on_grids_is_optimal_whatever_the_order_of_calls(seed):
    play_grid(DStarLite, *grid_world(seed))


@given(st.integers(0, 2**32))
def test_dstar_on_grids_is_optimal_whatever_the_order_of_calls(seed):
    play_grid(DStar, *grid_world(seed))


def robot_scenario(seed):
    """A robot's moment, from one seed: an open or cluttered grid, a plan, cells sensed
    next to the planned path, and the next one or two steps along it."""
    rng = random.Random(seed)
    rows, cols = rng.randint(3, 8), rng.randint(3, 8)
    grid = GridMap.random(rows, cols, rng.choice([0.0, 0.0, 0.2]), seed=seed,
                          connectivity=rng.choice([4, 8, 8]))
    free = grid.free_cells
    if len(free) < 2:
        return None
    robot, goal = rng.choice(free), rng.choice(free)
    path = DStarLite(grid, robot, goal).plan().path
    if len(path) < 3:
        return None
    there = path[rng.randint(1, min(2, len(path) - 2))]
    cells = []
    for _ in range(rng.randint(1, 3)):
        r, c = path[rng.randint(1, len(path) - 1)]
        r, c = r + rng.randint(-1, 1), c + rng.randint(-1, 1)
        if 0 <= r < rows and 0 <= c < cols and (r, c) not in (robot, goal, there):
            cells.append((r, c))
    return grid, robot, goal, there, cells


@given(st.integers(0, 2**32))
def test_block_then_move_and_move_then_block_give_the_same_answer(seed):
    scenario = robot_scenario(seed)
    if scenario is None:
        return
    grid, robot, goal, there, cells = scenario
    truth = grid.copy()
    truth.set_blocked(cells)
    want = fresh_cost(truth, there, goal)
    for kind in PLANNERS:
        costs = []
        for order in ("block first", "move first"):
            p = kind(grid, robot, goal)
            p.plan()
            if order == "block first":
                p.set_blocked(cells)
                p.move_to(there)
            else:
                p.move_to(there)
                p.set_blocked(cells)
            costs.append(p.replan().cost)
        assert all(c == want or math.isclose(c, want, rel_tol=1e-9) for c in costs), (kind, costs, want)


def test_the_two_reproducers_of_issue_12():
    p = DStarLite(GridMap(np.zeros((3, 6), bool), 8), (0, 5), (2, 2))
    p.plan()
    p.set_blocked([(1, 2)])
    p.move_to((1, 4))
    assert math.isclose(p.replan().cost, 1 + math.sqrt(2))  # was 3.0
    p = DStarLite(GridMap(np.zeros((4, 3), bool), 8), (0, 0), (3, 2))
    p.plan()
    p.set_blocked([(2, 2)])
    p.move_to((1, 1))
    assert p.replan().cost == 3.0  # raised "g values do not lead to the goal"


# ---------------------------------------------------------------------- graphs with float costs
def graph_world(seed):
    """A lattice graph with some edges missing: either 8-neighbour moves costing 1 and √2
    with an octile h(a, b), or nodes spaced 0.1 by 0.3 with Euclidean costs and h (sums
    that round).  Both h are consistent; the script changes edges on or next to the last
    plan (cost x1.5, x2, back to their length, or inf), moves along it and replans."""
    rng = random.Random(seed)
    nodes = [(x, y) for x in range(rng.randint(3, 8)) for y in range(rng.randint(3, 8))]
    if rng.random() < 0.7:
        def h(a, b):
            dx, dy = abs(a[0] - b[0]), abs(a[1] - b[1])
            return max(dx, dy) + (math.sqrt(2) - 1) * min(dx, dy)
    else:
        def h(a, b):
            return math.hypot((a[0] - b[0]) * 0.1, (a[1] - b[1]) * 0.3)
    pairs = [(a, b) for i, a in enumerate(nodes) for b in nodes[i + 1:]
             if max(abs(a[0] - b[0]), abs(a[1] - b[1])) == 1]
    keep = rng.choice([1.0, 1.0, 0.85])  # most lattices whole: their sums tie on paper
    edges = [(a, b, h(a, b)) for a, b in pairs if rng.random() < keep]
    graph = Graph.from_edges(edges, nodes=nodes)
    robot, goal = rng.choice(nodes), rng.choice(nodes)
    script = [("block", (rng.randint(1, 10), rng.randint(-1, 1), rng.randint(-1, 1))),
              ("move", 1), ("replan", None)]  # first the moment of the bug report: sensed, moved
    for _ in range(rng.randint(0, 6)):
        what = rng.choices(["cost", "block", "move", "replan"], [2, 4, 5, 1])[0]
        arg = {"cost": (rng.randint(0, 10**6), rng.choice([math.inf, 1.0, 1.5, 2.0])),
               "block": (rng.randint(1, 10), rng.randint(-1, 1), rng.randint(-1, 1)),
               "move": rng.randint(1, 3), "replan": None}[what]
        script.append((what, arg))
    return graph, robot, goal, h, script


def play_graph(kind, graph, robot, goal, h, script):
    truth = graph.copy()
    extra = {"heuristic": h} if kind is DStarLite else {}
    planner = kind(graph, robot, goal, **extra)
    planner.plan()
    for what, arg in script:
        if what == "move":
            there = along(planner, arg)
            if there is not None:
                planner.move_to(there)
        elif what == "replan":
            assert_optimal(planner, truth)
        elif what == "block":  # a node next to the plan is found blocked: every edge to it is
            path = planner.result.path or [planner.robot]
            x, y = path[arg[0] % len(path)]
            node = (x + arg[1], y + arg[2])
            if node in graph and node not in (planner.robot, planner.goal):
                for v, _ in graph.neighbors(node):
                    truth.set_cost(node, v, math.inf)
                    planner.change_cost(node, v, math.inf)
        else:
            path = planner.result.path or [planner.robot]
            u = path[arg[0] % len(path)]
            out = list(graph.neighbors(u))
            v, length = out[arg[0] % len(out)] if out else (None, None)
            if v is not None:
                cost = math.inf if arg[1] == math.inf else length * arg[1]  # never below h
                truth.set_cost(u, v, cost)
                planner.change_cost(u, v, cost)
    assert_optimal(planner, truth)


@settings(max_examples=2000)  # cheap, and the float ties it looks for are rare
@given(st.integers(0, 2**32))
def test_dstar_lite_with_a_callable_h_on_a_float_graph_is_optimal_in_any_order(seed):
    play_graph(DStarLite, *graph_world(seed))


@given(st.integers(0, 2**32))
def test_dstar_on_a_float_graph_is_optimal_in_any_order(seed):
    play_graph(DStar, *graph_world(seed))


# ---------------------------------------------------------------------- A* never reopens
@st.composite
def eight_connected(draw):
    rows, cols = draw(st.integers(2, 12)), draw(st.integers(2, 12))
    grid = GridMap.random(rows, cols, draw(st.sampled_from([0.0, 0.1, 0.25])),
                          seed=draw(st.integers(0, 2**16)), connectivity=8)
    free = grid.free_cells
    if len(free) < 2:
        free = [(0, 0), (rows - 1, cols - 1)]
        grid.set_blocked(free, False)
    return grid, draw(st.sampled_from(free)), draw(st.sampled_from(free)), draw(
        st.sampled_from(["octile", "euclidean", "chebyshev", "zero"]))


@given(eight_connected())
def test_a_consistent_heuristic_never_reopens_a_node(case):
    grid, start, goal, h = case
    r = astar(grid, start, goal, heuristic=h, trace=True)
    assert len(r.expanded) == len(set(r.expanded)), "a node was expanded twice"
    assert not any(ev.kind == "reopen" for ev in r.trace.events)
    assert math.isclose(r.cost, dijkstra(grid, start, goal).cost, rel_tol=1e-9) or r.cost == math.inf


def test_the_reopen_reproducer_of_issue_12():
    grid = GridMap.from_text(".#...\n.....\n.....\n.....", connectivity=8)
    r = astar(grid, (3, 4), (0, 0), trace=True)
    assert len(r.expanded) == len(set(r.expanded)) == 8  # was 9 expansions of 8 cells
    assert "reopened" not in " ".join(r.trace.sentence(k) for k in range(r.trace.n_steps + 1))
