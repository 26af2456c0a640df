"""The measured claims the notebooks' prose makes, recomputed by the library.

nbval checks that a notebook's outputs stay what they were; these tests check that the
*sentences* around them stay true: each claim is computed here with the same maps, seeds
and calls as the notebook cell that shows it, and the direction (or range) the text states
is asserted.  A change in the library that turns a sentence false fails here, with the
notebook and the sentence named.
"""

import math
from functools import partial

import numpy as np
import pytest

from lecturekit import GridMap, examples
from lecturekit.examples import DStarScenario
from lecturekit.grids import HEURISTICS
from lecturekit.search import astar, bfs, check_heuristic, dfs, dijkstra
from lecturekit.widgets import drive


# ------------------------------------------------------------------ 02: Dijkstra on empty grids
@pytest.mark.parametrize("n", [10, 20, 40, 80])
def test_02_dijkstra_expands_every_cell_of_an_empty_grid(n):
    """02, section 4: "Dijkstra expands **every** cell" corner to corner; A* (Manhattan) needs 2n - 1."""
    empty = GridMap(np.zeros((n, n), dtype=bool))
    assert dijkstra(empty, (0, 0), (n - 1, n - 1)).expansions == n * n
    assert astar(empty, (0, 0), (n - 1, n - 1), heuristic="manhattan").expansions == 2 * n - 1


def test_05_exercise_3_empty_50_grid():
    """05, exercise 3: A* with Manhattan on an empty 50 x 50 grid expands 2 * 50 - 1 cells."""
    empty = GridMap(np.zeros((50, 50), dtype=bool))
    assert astar(empty, (0, 0), (49, 49), heuristic="manhattan").expansions == 99


# ------------------------------------------------------------------ 03: A* on A..F and h(D) = 2
def _af_runs():
    af = examples.dijkstra_af().graph
    h_exact = dijkstra(af, "F").g
    h_edges = {n: len(bfs(af, n, "F").path) - 1 for n in af.nodes}
    heuristics = {"zero": {n: 0 for n in af.nodes}, "edges": h_edges, "exact": h_exact}
    runs = {name: astar(af, "A", "F", heuristic=h, trace=True) for name, h in heuristics.items()}
    return af, heuristics, runs


def test_03_a_to_f_a_heuristic_saves_expansions():
    """03, section 2: 6 expansions (h = 0), 5 (edges to F), 4 (exact distance); same path, cost 5."""
    af, heuristics, runs = _af_runs()
    assert heuristics["exact"]["D"] == 1  # the lecture's one value: the distance from D to F
    assert [runs[k].expansions for k in ("zero", "edges", "exact")] == [6, 5, 4]
    assert runs["exact"].expanded == ["A", "C", "D", "F"]  # never leaves the answer
    assert runs["edges"].expanded[1] == "B"  # the B/C tie at f = 3 goes to the larger g
    for name, r in runs.items():
        assert (r.path, r.cost) == (["A", "C", "D", "F"], 5), name
        report = check_heuristic(af, "F", heuristics[name])
        assert report.admissible and report.consistent, name
    # exercise 4: f(D) after step 3 with h = edges to F
    st = runs["edges"].trace.state_at(3)
    assert {e.node: e.f for e in st.open}["D"] == 5


def test_03_admissible_h_of_d_same_expansions_not_same_open_order():
    """03, section 6: h(D) = 2 gives the same expansions and path; OPEN differs from step 3 on
    (D, f = 7 with g = 5, ahead of B, f = 7 with g = 3); with h(D) = 6, D is never expanded."""
    r = astar(examples.astar_sg().graph, "S", "G", trace=True)
    fixed = astar(examples.astar_sg(admissible=True).graph, "S", "G", trace=True)
    assert fixed.expanded == r.expanded == ["S", "A", "C", "G"] and fixed.path == r.path
    differ = [k for k in range(r.trace.n_steps + 1)
              if r.trace.state_at(k).open_nodes != fixed.trace.state_at(k).open_nodes]
    assert differ == [3, 4]
    assert [(e.node, e.g, e.f) for e in fixed.trace.state_at(3).open] == [
        ("G", 6, 6), ("D", 5, 7), ("B", 3, 7)]
    assert {e.node: e.f for e in r.trace.state_at(3).open}["D"] == 11


# ------------------------------------------------------------------ 04: the data tells the run's story
def test_04_example_data_lists_open_in_the_runs_order():
    """04, step 1: H (g = 7) before B (g = 5) at f = 15, and the example's data says the same at
    every step (no re-sorting needed)."""
    ex = examples.astar_an()
    r = astar(ex.graph, "A", "N", trace=True)
    assert r.trace.state_at(1).open_nodes == ["E", "H", "B"]
    for ref in ex.expected["steps"]:
        st = r.trace.state_at(ref["step"])
        assert [[e.node, e.g, e.h, e.f] for e in st.open] == ref["open_after"], ref["step"]
    assert dijkstra(ex.graph, "A", "N").expansions == 14 and r.expansions == 6


# ------------------------------------------------------------------ 05: the bracket and trap maps
BRACKET = """
.........................
.........................
.........................
..........#####..........
..............#..........
..............#..........
..............#..........
..S...........#.......G..
..............#..........
..............#..........
..............#..........
..........#####..........
.........................
.........................
.........................
"""
TRAP = """
S..........#
....#.......
.##.##......
.#..###.....
....###..#..
....#.#..##.
##......##..
......#....G
"""


def test_05_heuristic_tables():
    """05, section 4: Manhattan best on 4-connected moves; on 8-connected moves octile is the best
    admissible one, Euclidean a little weaker, Chebyshev much weaker, zero the weakest; Manhattan is
    not admissible there but happens to find a cheapest path with the fewest expansions."""
    grid = GridMap.from_text(BRACKET, connectivity=4)
    s, t = grid.start, grid.goal
    four = {h: astar(grid, s, t, heuristic=h).expansions for h in HEURISTICS}
    assert four["manhattan"] == min(four.values()) and four["zero"] == max(four.values())
    assert four["zero"] == dijkstra(grid, s, t).expansions
    grid8 = grid.with_connectivity(8)
    best = dijkstra(grid8, s, t).cost
    eight = {h: astar(grid8, s, t, heuristic=h) for h in HEURISTICS}
    n8 = {h: r.expansions for h, r in eight.items()}
    assert n8["octile"] < n8["euclidean"] < n8["chebyshev"] < n8["zero"]
    assert n8["chebyshev"] - n8["euclidean"] > n8["euclidean"] - n8["octile"]  # "much" vs "a little"
    assert not check_heuristic(grid8, t, "manhattan").admissible
    assert n8["manhattan"] == min(n8.values()) and math.isclose(eight["manhattan"].cost, best)
    trap = GridMap.from_text(TRAP, connectivity=8)
    octile = astar(trap, trap.start, trap.goal, heuristic="octile")
    manhattan = astar(trap, trap.start, trap.goal, heuristic="manhattan")
    assert manhattan.cost > octile.cost and manhattan.expansions < octile.expansions


# ------------------------------------------------------------------ 05: growth on n x n maps
SIZES_05 = (8, 16, 32, 64, 128)
SEARCHES_05 = {"BFS": bfs, "DFS": dfs, "Dijkstra": dijkstra, "A*": partial(astar, heuristic="manhattan")}


def peak_frontier(result):
    """As in notebook 05: the most nodes waiting on OPEN at one moment, replayed from the trace."""
    waiting, peak = set(), 0
    for ev in result.trace.events:
        if ev.kind in ("push", "update", "reopen"):
            waiting.add(ev.node)
        elif ev.kind == "expand":
            waiting.discard(ev.node)
        peak = max(peak, len(waiting))
    return peak


def random_maps(size, count=4, density=0.2):
    """As in notebook 05, section 6 (seeds size * 1000, size * 1000 + 1, ...)."""
    maps, seed = [], size * 1000
    while len(maps) < count:
        occupancy = np.random.default_rng(seed).random((size, size)) < density
        occupancy[0, 0] = occupancy[-1, -1] = False
        m = GridMap(occupancy, 4, start=(0, 0), goal=(size - 1, size - 1))
        if dijkstra(m, m.start, m.goal).found:
            maps.append(m)
        seed += 1
    return maps


@pytest.fixture(scope="module")
def growth():
    out = {name: {"expansions": [], "frontier": [], "ratio": [], "share": [], "found": True}
           for name in SEARCHES_05}
    for size in SIZES_05:
        maps = random_maps(size)
        cheapest = [dijkstra(m, m.start, m.goal).cost for m in maps]
        reachable = [dijkstra(m, m.start).expansions for m in maps]
        for name, search in SEARCHES_05.items():
            runs = [search(m, m.start, m.goal, trace=True) for m in maps]
            d = out[name]
            d["found"] &= all(r.found for r in runs)
            d["expansions"].append(np.mean([r.expansions for r in runs]))
            d["frontier"].append(np.mean([peak_frontier(r) for r in runs]))
            d["ratio"].append(np.mean([r.cost / c for r, c in zip(runs, cheapest)]))
            d["share"].append(np.mean([r.expansions / q for r, q in zip(runs, reachable)]))
    return out


def _slope(values):
    return np.polyfit(np.log(SIZES_05), np.log(values), 1)[0]


def test_05_growth_complete_and_optimal(growth):
    """05, section 6: every search finds a path on every map; BFS, Dijkstra and A* are optimal;
    DFS is not, more than three times the cheapest on the two largest sizes."""
    for name, d in growth.items():
        assert d["found"], name
    for name in ("BFS", "Dijkstra", "A*"):
        assert np.allclose(growth[name]["ratio"], 1.0), name
    dfs_ratio = growth["DFS"]["ratio"]
    assert all(r > 1.5 for r in dfs_ratio[1:]) and dfs_ratio[-1] > 3 and dfs_ratio[-2] > 3


def test_05_growth_time(growth):
    """05, section 6: BFS and Dijkstra expand practically every reachable cell, as many as each
    other, growing like n^2; A*'s share falls from about a third to about a tenth; DFS expands fewer
    cells than BFS."""
    bfs_, dij, a, d = (growth[k] for k in ("BFS", "Dijkstra", "A*", "DFS"))
    assert bfs_["expansions"] == dij["expansions"]
    assert min(bfs_["share"]) >= 0.95
    assert 1.9 <= _slope(bfs_["expansions"]) <= 2.1
    assert 0.25 < a["share"][0] < 0.45 and a["share"][-1] < 0.15
    assert _slope(a["expansions"]) < 1.8
    assert all(x < y for x, y in zip(a["expansions"], bfs_["expansions"]))
    assert all(x < y for x, y in zip(d["expansions"], bfs_["expansions"]))


def test_05_growth_space(growth):
    """05, section 6: the frontier grows about like n for BFS and Dijkstra, a little faster for DFS
    and A*, and in every case more slowly than the expansions."""
    assert 0.9 <= _slope(growth["BFS"]["frontier"]) <= 1.2
    assert 0.9 <= _slope(growth["Dijkstra"]["frontier"]) <= 1.2
    for name in ("DFS", "A*"):
        assert _slope(growth["BFS"]["frontier"]) < _slope(growth[name]["frontier"]) <= 1.5, name
    for name, d in growth.items():
        assert _slope(d["frontier"]) < _slope(d["expansions"]), name


# ------------------------------------------------------------------ 06: one change, small and 30 x 45
def world(rows, cols, seed):
    """As in notebook 06, section 8 (world(30, 45, 1) is section 7's map)."""
    rng = np.random.default_rng(seed)
    start, goal = (rows // 2, 1), (rows // 2, cols - 2)
    known = rng.random((rows, cols)) < 0.12
    unknown = (rng.random((rows, cols)) < 0.12) & ~known
    known[start] = known[goal] = unknown[start] = unknown[goal] = False
    return DStarScenario(
        grid=GridMap(known, 8, start=start, goal=goal), start=start, goal=goal,
        discoveries=[{"at": (int(r), int(c)), "blocked": [(int(r), int(c))]}
                     for r, c in zip(*np.nonzero(unknown))],
        note=f"random {rows} x {cols} world, seed {seed}")


def _work(scenario):
    out = {}
    for name in ("dstar", "dstar_lite"):
        calls = drive(scenario, name)[1]
        changed = [c for c in calls[1:] if c["changed"]]
        out[name] = dict(first=calls[0]["expansions"], first_astar=calls[0]["fresh_astar"],
                         replans=sum(c["expansions"] for c in changed),
                         replans_astar=sum(c["fresh_astar"] for c in changed),
                         plain=sum(c["expansions"] for c in calls[1:] if not c["changed"]),
                         reached=calls[-1]["robot"] == scenario.goal)
    return out


def test_06_section_7_one_change_at_a_time():
    """06, section 7: after a plain move D* and D* Lite do no work; on the 30 x 45 map D* Lite's
    repairs take about half of a fresh A*'s expansions and its first plan is cheaper than A*'s;
    D*'s first plan costs far more and its repairs about as much as A*'s."""
    for scenario in (examples.dstar_grid(), world(30, 45, 1)):
        work = _work(scenario)
        for name, w in work.items():
            assert w["plain"] == 0 and w["reached"], name
    work = _work(world(30, 45, 1))
    lite, star = work["dstar_lite"], work["dstar"]
    assert 0.4 <= lite["replans"] / lite["replans_astar"] <= 0.65
    assert lite["first"] < lite["first_astar"]
    assert star["first"] > 5 * star["first_astar"]
    assert 0.8 <= star["replans"] / star["replans_astar"] <= 1.25


# ------------------------------------------------------------------ 06: section 8, whole drives
SIZES_06 = [(10, 15), (20, 30), (30, 45), (40, 60), (60, 90)]


def worlds(rows, cols, count=4):
    found, seed = [], 0
    while len(found) < count:
        seed += 1
        w = world(rows, cols, seed)
        if astar(w.true_grid(), w.start, w.goal).found:
            found.append(w)
    return found


@pytest.fixture(scope="module")
def drives():
    return {size: [(w, {name: drive(w, name)[1] for name in ("dstar", "dstar_lite")})
                   for w in worlds(*size)] for size in SIZES_06}


def test_06_benefits_optimal_equivalent_complete(drives):
    """06, section 8: 40 drives; every call's path is as cheap as a fresh A*'s on the map the robot
    knew then; every drive reaches the goal."""
    n = 0
    for runs in drives.values():
        for w, by in runs:
            for name, calls in by.items():
                n += 1
                assert calls[-1]["robot"] == w.goal, (w.note, name)
                known = w.grid.copy()
                for call in calls:
                    known.set_blocked(call["sensed"])
                    fresh = astar(known, call["robot"], w.goal)
                    assert math.isclose(call["cost"], fresh.cost), (w.note, name)
    assert n == 40


def test_06_benefits_a_walled_in_goal_is_reported():
    """06, section 8 and exercise 3: a goal that cannot be reached gives found False and cost inf."""
    sc = examples.dstar_grid()
    ring = [(r, c) for r in range(3) for c in range(5, 8) if (r, c) != sc.goal]
    walled = DStarScenario(grid=sc.grid, start=sc.start, goal=sc.goal,
                           discoveries=[{"at": (1, 2), "blocked": ring}], note="walled")
    for name in ("dstar", "dstar_lite"):
        last = drive(walled, name)[1][-1]
        assert last["robot"] == (1, 2) and not last["found"] and last["cost"] == math.inf
    known = sc.grid.copy()
    known.set_blocked([(0, 5), (1, 5), (2, 5), (3, 5), (4, 4)])
    assert not astar(known, (1, 2), sc.goal).found


def test_06_benefits_no_backtracking(drives):
    """06, section 8: calls after a plain move cost nothing; a replan after a change processes a
    smaller share of the map than an A* from scratch."""
    for name in ("dstar", "dstar_lite"):
        after = [(c, len(w.grid)) for runs in drives.values() for w, by in runs for c in by[name][1:]]
        assert sum(c["expansions"] for c, _ in after if not c["changed"]) == 0
        changed = [(c["expansions"] / f, c["fresh_astar"] / f) for c, f in after if c["changed"]]
        assert np.median([p for p, _ in changed]) < np.median([a for _, a in changed])


def test_06_benefits_the_gain_grows_with_the_map(drives):
    """06, section 8: against A* after every move both planners win at every size and by more the
    larger the map (D* Lite: a few times on the smallest, more than twenty on the largest); against
    A* after changes only, D* Lite is about even on the smallest maps and ahead on the larger ones
    (more than three times on the largest), basic D* behind at every size."""
    ratios = {}
    for runs in drives.values():
        for name in ("dstar", "dstar_lite"):
            own = sum(sum(c["expansions"] for c in by[name]) for _, by in runs)
            every = sum(sum(c["fresh_astar"] for c in by[name]) for _, by in runs)
            changes = sum(by[name][0]["fresh_astar"]
                          + sum(c["fresh_astar"] for c in by[name][1:] if c["changed"]) for _, by in runs)
            ratios.setdefault(name, []).append((every / own, changes / own))
    for name in ("dstar", "dstar_lite"):
        every = [e for e, _ in ratios[name]]
        assert all(e > 1 for e in every), name
        assert all(a < b for a, b in zip(every, every[1:])), (name, every)
    lite_every = [e for e, _ in ratios["dstar_lite"]]
    assert lite_every[0] < 10 and lite_every[-1] > 20
    lite_changes = [c for _, c in ratios["dstar_lite"]]
    assert 0.8 <= lite_changes[0] <= 1.25 and all(c > 1 for c in lite_changes[1:]) and lite_changes[-1] > 3
    assert all(c < 1 for _, c in ratios["dstar"])


# ------------------------------------------------------------------ 06: section 9, one change at a time
def _wall_world(seed, n=60, density=0.10):
    rng = np.random.default_rng(seed)
    occupancy = rng.random((n, n)) < density
    robot, goal = (n // 2, 1), (n // 2, n - 2)
    occupancy[robot] = occupancy[goal] = False
    return GridMap(occupancy, 4), robot, goal


def _wall_across(grid, path, d, k):
    (r0, c0), (r, c) = path[d - 1], path[d]
    across = (c - c0, r - r0)
    cells = [(r + i * across[0], c + i * across[1]) for i in range(-(k // 2), k - k // 2)]
    return [cell for cell in cells if grid.in_bounds(cell) and cell not in (path[0], path[-1])]


def _one_change(seed, d, k):
    from lecturekit.search import DStarLite

    grid, robot, goal = _wall_world(seed)
    lite = DStarLite(grid, robot, goal)
    path = lite.plan().path
    lite.set_blocked(_wall_across(grid, path, d, k))
    repair = lite.replan()
    fresh = astar(lite.map, robot, goal)
    assert math.isclose(repair.cost, fresh.cost), (seed, d, k)
    return repair.expansions, fresh.expansions


def test_06_section_9_where_the_change_happens():
    """06, section 9: a k-cell wall d steps ahead of the robot on six 60 x 60 maps. One blocked cell
    costs D* Lite less than a fresh A* at every distance; for the 21-cell wall A*'s work grows steadily
    with d, D* Lite's is largest right in front of the robot (more than four times A*'s at d = 2) and
    less than A*'s next to the goal (d = 55); the 7-cell wall also costs D* Lite more than A* at d = 2."""
    distances, walls = (2, 10, 20, 30, 40, 55), (1, 7, 21)
    work = {(d, k): np.sum([_one_change(seed, d, k) for seed in range(1, 7)], axis=0)
            for k in walls for d in distances}
    ratio = {key: lite / fresh for key, (lite, fresh) in work.items()}
    assert all(ratio[d, 1] < 1 for d in distances), [ratio[d, 1] for d in distances]
    big_astar = [work[d, 21][1] for d in distances]
    assert all(a < b for a, b in zip(big_astar, big_astar[1:])), big_astar
    big_lite = [work[d, 21][0] for d in distances]
    assert max(big_lite) == big_lite[0], big_lite
    assert ratio[2, 21] > 4 and ratio[55, 21] < 1
    assert ratio[2, 7] > 1


# ------------------------------------------------------- 07: the exercises' moves are not on screen
def test_07_exercise_moves_are_not_the_ones_the_notebook_shows():
    """07: the exercises work on moves the notebook does not show: never the lecture's 20° → 68° in
    4 s (tabulated every 0.5 s in section 5, the TrajectoryExplorer's first move) nor section 8's via
    points 20, 50, 68 at 0, 2, 4 s (the explorer's via-point boxes)."""
    from lecturekit.exercises import variant

    lecture = (20, 68, 4)
    for student in [None] + [f"student{i}" for i in range(60)]:
        v = variant(student, environ={})
        m = v.cubic_time()
        assert tuple(m[:3]) != lecture and 0 < m.t < m.tf, (student, m)
        assert tuple(v.cubic_move()) != lecture, student
        via = v.via_points()
        assert (list(via.angles), list(via.times)) != ([20, 50, 68], [0, 2, 4]), student
