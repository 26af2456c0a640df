"""D* and D* Lite: every replan agrees with a fresh Dijkstra, replans are cheap, traces replay."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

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
from lecturekit.search import astar, dijkstra
from lecturekit.search.dstar import (
    DSTAR_EVENTS,
    DSTAR_LITE_EVENTS,
    DStar,
    DStarLite,
    DStarLiteState,
    DStarState,
)

PLANNERS = [DStar, DStarLite]


# ---------------------------------------------------------------------- helpers
def finite_copy(graph):
    """The graph without its blocked (infinite) edges: what Dijkstra accepts."""
    edges = [(u, v, c) for u, v, c in graph.edges() if c < math.inf]
    return Graph.from_edges(edges, nodes=graph.nodes, directed=graph.directed)


def reference(truth, robot, goal):
    space = finite_copy(truth) if isinstance(truth, Graph) else truth
    return dijkstra(space, robot, goal)


def assert_valid_path(truth, r, robot, goal):
    """A real path on the true map, robot to goal, through free cells, costs adding up."""
    if not r.found:
        assert r.path == [] and r.cost == math.inf
        return
    assert r.path[0] == robot and r.path[-1] == goal
    total = 0.0
    for a, b in zip(r.path, r.path[1:]):
        if isinstance(truth, GridMap):
            assert truth.is_free(a) and truth.is_free(b), f"{a}->{b} touches an obstacle"
            step = dict(truth.neighbors_of(a))
        else:
            step = dict(truth.neighbors(a))
        assert b in step and step[b] < math.inf, f"{a} -> {b} is not a possible move"
        total += step[b]
    assert math.isclose(total, r.cost, rel_tol=1e-12, abs_tol=1e-9)


def check_against_dijkstra(planner, truth, r):
    want = reference(truth, planner.robot, planner.goal)
    assert r.found == want.found
    if want.found:
        assert math.isclose(r.cost, want.cost, rel_tol=1e-9), (r.cost, want.cost)
    else:
        assert r.cost == math.inf
    assert r.start == planner.robot and r.goal == planner.goal
    assert_valid_path(truth, r, planner.robot, planner.goal)
    if isinstance(planner, DStarLite):  # the steps it kept from earlier calls are still right
        assert r.path == planner.state().path  # (state() reads the path afresh from g)


def pick(seq, i):
    return seq[i % len(seq)]


def run_grid_ops(planners, truth, ops, after=None):
    """Apply a sequence of (kind, numbers) operations to every planner and to the truth."""
    R, C = truth.shape
    cells = [(r, c) for r in range(R) for c in range(C)]
    for kind, nums in ops:
        robot, goal = planners[0].robot, planners[0].goal
        path = planners[0].result.path
        if kind == "move":
            if len(path) > 1:
                nxt = path[min(len(path) - 1, 1 + nums[0] % 3)]
                for p in planners:
                    p.move_to(nxt)
        else:
            if kind == "block_path":
                pool = [c for c in path if c not in (robot, goal)] or cells
            elif kind == "free":
                pool = [c for c in cells if not truth.is_free(c)] or cells
            else:
                pool = cells
            chosen = [pick(pool, n) for n in nums]
            if kind != "free":
                chosen = [c for c in chosen if c not in (robot, goal)]
            changed = truth.set_blocked(chosen, kind != "free")
            for p in planners:
                got = p.set_free(chosen) if kind == "free" else p.set_blocked(chosen)
                assert got == changed
        for p in planners:
            r = p.replan()
            check_against_dijkstra(p, truth, r)
            if after:
                after(p, r)


ops_strategy = st.lists(
    st.tuples(st.sampled_from(["block", "block_path", "free", "move"]),
              st.lists(st.integers(0, 10**6), min_size=1, max_size=4)),
    min_size=1, max_size=6,
)


@st.composite
def grid_scenarios(draw, min_side=8, max_side=15):
    rows = draw(st.integers(min_side, max_side))
    cols = draw(st.integers(min_side, max_side))
    conn = draw(st.sampled_from([4, 8]))
    density = draw(st.sampled_from([0.0, 0.1, 0.2, 0.3]))
    grid = GridMap.random(rows, cols, density, seed=draw(st.integers(0, 2**16)),
                          connectivity=conn, keep_free=[(0, 0)])
    free = grid.free_cells
    robot = draw(st.sampled_from(free))
    goal = draw(st.sampled_from(free))
    return grid, robot, goal, draw(ops_strategy)


# ---------------------------------------------------------------------- 1. correctness
@settings(max_examples=300, deadline=None)
@given(grid_scenarios())
def test_every_replan_on_a_grid_costs_what_a_fresh_dijkstra_finds(case):
    grid, robot, goal, ops = case
    before = grid.occupancy.copy()
    truth = grid.copy()
    planners = [P(grid, robot, goal) for P in PLANNERS]
    for p in planners:
        check_against_dijkstra(p, truth, p.plan())
    per_call = {id(p): [p.result.expansions] for p in planners}

    def count(p, r):
        per_call[id(p)].append(r.expansions)

    run_grid_ops(planners, truth, ops, after=count)
    for p in planners:
        assert sum(per_call[id(p)]) == p.expansions  # .expanded is each call's own work
        assert np.array_equal(p.map.occupancy, truth.occupancy)
    assert np.array_equal(grid.occupancy, before)  # the caller's map never changes


@st.composite
def graph_scenarios(draw):
    n = draw(st.integers(1, 9))
    directed = draw(st.booleans())
    names = [f"n{i}" for i in range(n)]
    pairs = [(a, b) for a in names for b in names if a != b and (directed or a < b)]
    chosen = draw(st.lists(st.sampled_from(pairs), unique=True, max_size=len(pairs))) if pairs else []
    cost = st.sampled_from([0.5, 1, 1.5, 2, 3, 5, math.sqrt(2)])
    edges = [(u, v, draw(cost)) for u, v in chosen]
    graph = Graph.from_edges(edges, nodes=names, directed=directed)
    ops = draw(st.lists(st.tuples(st.booleans(), st.integers(0, 10**6),
                                  st.sampled_from([0.5, 1, 2, 4, 10, math.inf])),
                        min_size=1, max_size=8))
    return graph, draw(st.sampled_from(names)), draw(st.sampled_from(names)), ops


@settings(max_examples=300, deadline=None)
@given(graph_scenarios())
def test_every_replan_on_a_graph_costs_what_a_fresh_dijkstra_finds(case):
    graph, robot, goal, ops = case
    truth = graph.copy()
    original = graph.edges()
    planners = [P(graph, robot, goal) for P in PLANNERS]
    for p in planners:
        check_against_dijkstra(p, truth, p.plan())
    edges = graph.edges()
    for is_cost, i, c in ops:
        if is_cost and edges:
            u, v, _ = pick(edges, i)
            truth.set_cost(u, v, c)
            for p in planners:
                p.change_cost(u, v, c)
        else:
            path = planners[0].result.path
            nxt = path[1] if len(path) > 1 else pick(graph.nodes, i)  # or anywhere at all
            for p in planners:
                p.move_to(nxt)
        for p in planners:
            check_against_dijkstra(p, truth, p.replan())
    assert graph.edges() == original


def test_robot_at_the_goal_and_a_goal_walled_in_and_opened_again():
    grid = GridMap.from_text("""
        S.#..
        ..#.G
        ..#..""")
    for P in PLANNERS:
        here = P(grid, (1, 4), (1, 4)).plan()
        assert here.path == [(1, 4)] and here.cost == 0 and here.found
        p = P(grid, grid.start, grid.goal)
        r = p.plan()
        assert not r.found and r.path == [] and r.cost == math.inf
        p.set_free([(1, 2)])
        r = p.replan()
        assert r.found and r.cost == 5 and (1, 2) in r.path
        p.set_blocked([(1, 2)])
        assert not p.replan().found


def test_replan_without_changes_expands_nothing_and_a_moved_robot_keeps_its_path():
    grid = GridMap.random(12, 12, 0.2, seed=3, connectivity=8, keep_free=[(0, 0), (11, 11)])
    for P in PLANNERS:
        p = P(grid, (0, 0), (11, 11))
        first = p.plan()
        again = p.replan()
        assert again.expanded == [] and again.path == first.path
        p.move_to(first.path[2])
        moved = p.replan()
        assert math.isclose(moved.cost, dijkstra(grid, first.path[2], (11, 11)).cost)
        if P is DStar:  # back-pointers: the rest of the same path
            assert moved.path == first.path[2:] and moved.expanded == []


@pytest.mark.parametrize("heuristic", ["zero", "euclidean", "octile", "chebyshev",
                                       lambda a, b: math.dist(a, b)])
def test_dstar_lite_heuristics_on_a_grid_all_give_the_optimal_cost(heuristic):
    grid = GridMap.random(14, 14, 0.25, seed=5, connectivity=8, keep_free=[(0, 0), (13, 13)])
    p = DStarLite(grid, (0, 0), (13, 13), heuristic=heuristic)
    r = p.plan()
    assert math.isclose(r.cost, dijkstra(grid, (0, 0), (13, 13)).cost)
    p.move_to(r.path[3])
    p.set_blocked([c for c in r.path[5:7]])
    check_against_dijkstra(p, p.map, p.replan())


def test_dstar_lite_focuses_on_a_grid_and_takes_a_heuristic_function_on_a_graph():
    grid = GridMap.random(20, 20, 0.1, seed=1, connectivity=8, keep_free=[(0, 0), (19, 19)])
    octile = DStarLite(grid, (0, 0), (19, 19)).plan()
    blind = DStarLite(grid, (0, 0), (19, 19), heuristic="zero").plan()
    assert math.isclose(octile.cost, blind.cost) and octile.expansions < blind.expansions / 2
    ex = examples.astar_an()
    exact = {a: dijkstra(ex.graph, a).g for a in ex.graph.nodes}  # the true distances: consistent
    p = DStarLite(ex.graph, ex.start, ex.goal, heuristic=lambda a, b: exact[a][b])
    zero = DStarLite(ex.graph, ex.start, ex.goal)
    r = p.plan()
    assert r.path == dijkstra(ex.graph, ex.start, ex.goal).path and r.cost == 14
    assert r.expansions < zero.plan().expansions


# ---------------------------------------------------------------------- 2. a replan is cheap
@pytest.mark.parametrize("P", PLANNERS)
def test_a_replan_near_the_robot_costs_a_tenth_of_a_fresh_astar(P):
    grid = GridMap.random(100, 100, 0.2, seed=0, connectivity=8, keep_free=[(0, 0), (99, 99)])
    p = P(grid, (0, 0), (99, 99))
    first = p.plan()
    assert math.isclose(first.cost, dijkstra(grid, (0, 0), (99, 99)).cost)
    robot = first.path[10]
    p.move_to(robot)
    blocked = first.path[13:16]  # a few cells on the path, just ahead of the robot
    assert p.set_blocked(blocked) == blocked
    r = p.replan()
    fresh = astar(p.map, robot, (99, 99))
    assert math.isclose(r.cost, fresh.cost) and not set(blocked) & set(r.path)
    assert r.expansions * 10 <= fresh.expansions, (r.expansions, fresh.expansions)


# ---------------------------------------------------------------------- 3. the lecture example
@pytest.mark.parametrize("P", PLANNERS)
def test_lecture_scenario_the_robot_discovers_a_wall_and_goes_round_it(P):
    sc = examples.dstar_grid()
    p = P(sc.grid, sc.start, sc.goal, trace=True)
    first = p.plan()
    assert first.path == dijkstra(sc.grid, sc.start, sc.goal).path
    found = sc.discoveries[0]
    assert found["at"] in first.path
    p.move_to(found["at"])
    p.set_blocked(found["blocked"])
    r = p.replan()
    truth = sc.true_grid()
    assert not set(found["blocked"]) & set(r.path)
    assert math.isclose(r.cost, dijkstra(truth, found["at"], sc.goal).cost)
    assert_valid_path(truth, r, found["at"], sc.goal)
    trace = p.trace
    start_replan = trace.bounds[trace.replan_steps[1]]
    kinds = {ev.kind for ev in trace.events[start_replan:]}
    if P is DStar:
        assert {"raise", "lower"} <= kinds  # the wall raises costs, then a LOWER wave repairs
        raised = {ev.node for ev in trace.events[start_replan:] if ev.kind == "raise"}
        assert found["at"] in raised  # the robot's own cost went up
    else:
        assert {"update", "expand"} <= kinds
        assert any(ev.kind == "expand" and ev.g == math.inf for ev in trace.events[start_replan:])


# ---------------------------------------------------------------------- 4. trace replay
def comparable(state):
    """The fields a replayed state and the live planner must agree on."""
    out = dict(robot=state.robot, goal=state.goal, path=state.path, cost=state.cost,
               calls=state.calls, done=state.done, touched=state.touched,
               obstacles=state.obstacles, changed=state.changed_costs, open=state.open)
    if isinstance(state, DStarState):
        out.update(h=state.h, k=state.k, tag=state.tag, b=state.b, k_min=state.k_min)
    else:
        out.update(g=state.g, rhs=state.rhs, km=state.km)
    return out


def assert_replay_matches(p, r=None):
    replayed = p.trace.state_at(p.trace.n_steps)
    assert comparable(replayed) == comparable(p.state())
    if r is not None:
        assert replayed.done and replayed.path == r.path
        assert replayed.found == r.found


@settings(max_examples=150, deadline=None)
@given(grid_scenarios(min_side=3, max_side=8))
def test_replaying_the_trace_gives_the_planners_values_after_every_call(case):
    grid, robot, goal, ops = case
    truth = grid.copy()
    planners = [P(grid, robot, goal, trace=True) for P in PLANNERS]
    for p in planners:
        assert_replay_matches(p)  # before any plan: just Initialize()
        assert_replay_matches(p, p.plan())
    run_grid_ops(planners, truth, ops, after=assert_replay_matches)
    for p in planners:
        trace = p.trace
        steps = trace.replan_steps
        assert len(steps) == p.state().calls and steps[0] == 0
        expand_steps = sum(ev[0] == "expand" for ev in trace.raw)
        assert expand_steps == p.expansions
        assert trace.n_steps == p.expansions + len(steps) - 1  # + one "world changed" step each
        for s in steps[1:]:
            st_ = trace.state_at(s)
            assert st_.current is None  # the world changed; nothing expanded yet
            assert st_.done == any(ev.kind == "done" for ev in st_.events)  # a call with no work
            assert st_.calls == steps.index(s) + 1


@settings(max_examples=150, deadline=None)
@given(graph_scenarios())
def test_replaying_a_graph_trace_gives_the_planners_values(case):
    graph, robot, goal, ops = case
    for P in PLANNERS:
        p = P(graph, robot, goal, trace=True)
        assert_replay_matches(p, p.plan())
        edges = graph.edges()
        for is_cost, i, c in ops:
            if is_cost and edges:
                u, v, _ = pick(edges, i)
                p.change_cost(u, v, c)
            else:
                p.move_to(pick(graph.nodes, i))
            assert_replay_matches(p)
            assert_replay_matches(p, p.replan())


def scenario_traces(P):
    """Small scenarios that between them produce every event kind."""
    traces = []
    sc = examples.dstar_grid()
    p = P(sc.grid, sc.start, sc.goal, trace=True)
    r = p.plan()
    p.move_to(sc.discoveries[0]["at"])
    p.set_blocked(sc.discoveries[0]["blocked"])
    r = p.replan()
    p.move_to(r.path[1])
    p.set_free([(1, 4)])
    p.replan()
    traces.append(p)
    # a RAISE state that finds a cheaper neighbour at once (D*: "improve")
    g = GridMap.from_text("""
        ..##..
        .....#
        .#....
        ..##..
        ......
        ..#...""")
    p = P(g, (0, 0), (5, 5), trace=True)
    p.plan()
    p.move_to((0, 1))
    p.set_blocked([(1, 1)])
    p.replan()
    traces.append(p)
    # keys computed before the robot moved are out of date (D* Lite: "requeue")
    g = GridMap.from_text("""
        ..#....
        ..#....
        ..#....
        .......
        ...#...""", connectivity=8)
    p = P(g, (0, 0), (4, 6), trace=True)
    p.plan()
    p.move_to((1, 0))
    p.set_blocked([(2, 0)])
    p.replan()
    traces.append(p)
    return traces


@pytest.mark.parametrize("P,kinds", [(DStar, DSTAR_EVENTS), (DStarLite, DSTAR_LITE_EVENTS)])
def test_every_event_kind_appears_replays_and_reads_as_a_sentence(P, kinds):
    seen = set()
    for p in scenario_traces(P):
        trace = p.trace
        seen |= {ev.kind for ev in trace.events}
        assert_replay_matches(p, p.result)
        for step in range(trace.n_steps + 1):
            text = trace.sentence(step)
            assert text and "?" not in text
            state = trace.state_at(step)
            assert isinstance(state, DStarState if P is DStar else DStarLiteState)
        assert trace.find_next(0, "replan") == trace.replan_steps[1]
    assert seen == set(kinds)


def test_a_trace_state_reads_like_the_lecture():
    sc = examples.dstar_grid()
    p = DStar(sc.grid, sc.start, sc.goal, trace=True)
    p.plan()
    p.move_to((1, 2))
    p.set_blocked(sc.discoveries[0]["blocked"])
    trace = p.trace
    changed = trace.state_at(trace.n_steps)  # the world changed; no replan yet
    assert changed.obstacles >= {(0, 4), (1, 4), (2, 4)} and changed.robot == (1, 2)
    assert changed.path[:3] == [(1, 2), (1, 3), (1, 4)]  # the old path, through the wall
    assert changed.cost == math.inf
    assert all(changed.tag_of(c) == "OPEN" for c in [(1, 3), (1, 5)])
    assert "c((1,3) → (1,4)): 1 → ∞" in trace.sentence(trace.n_steps)
    r = p.replan()
    assert trace.sentence(trace.n_steps).endswith(f"path cost {r.cost:.4g} from (1,2)")
    replan = range(trace.replan_steps[1], trace.n_steps + 1)
    assert any("is a RAISE state" in trace.sentence(s) for s in replan)
    assert trace.state_at(trace.replan_steps[1] + 1).current == (1, 5)  # k = h = 1: lowest
    state = p.state()
    h = state.array("h")
    assert h.shape == sc.grid.shape and h[1, 4] == math.inf
    assert math.isclose(h[1, 2], r.cost) and state.raise_states == [] and state.done
    assert set(p.touched) >= {(1, 3), (1, 2)}
    lite = DStarLite(sc.grid, sc.start, sc.goal, trace=True)
    lite.plan()
    s = lite.trace.state_at(1)
    assert s.current == sc.goal and s.g[sc.goal] == 0
    assert "overconsistent" in lite.trace.sentence(1)
    assert lite.state().array("rhs")[sc.start] == 5
    with pytest.raises(InvalidInputError, match="'tag' is not a per-node value"):
        lite.state().array("tag")


# ---------------------------------------------------------------------- 5. bad input
@pytest.mark.parametrize("P", PLANNERS)
def test_bad_start_goal_and_costs_are_refused_with_the_value_named(P):
    g = examples.astar_sg().graph
    with pytest.raises(NodeNotFoundError, match="start 'X' is not a node of this graph"):
        P(g, "X", "G")
    with pytest.raises(NodeNotFoundError, match="goal 'Z' is not a node"):
        P(g, "S", "Z")
    grid = GridMap.from_text("S#.\n..G")
    with pytest.raises(BlockedCellError, match=r"goal \(0, 1\) is inside an obstacle"):
        P(grid, (0, 0), (0, 1))
    with pytest.raises(NodeNotFoundError, match=r"start \(5, 0\) is not a cell of this 2x3 grid"):
        P(grid, (5, 0), (1, 2))
    with pytest.raises(EdgeCostError, match="'A'-'B' has cost -1.0"):
        P(Graph.from_edges([("A", "B", -1)]), "A", "B")
    with pytest.raises(EdgeCostError, match="'A'-'B' has cost 0.0; D. and D. Lite need costs > 0"):
        P(Graph.from_edges([("A", "B", 0)]), "A", "B")
    with pytest.raises(InvalidInputError, match="got str"):
        P("S..G", (0, 0), (0, 3))


@pytest.mark.parametrize("P", PLANNERS)
def test_bad_changes_and_moves_are_refused_with_the_value_named(P):
    grid = GridMap.from_text("S#.\n..G")
    p = P(grid, (0, 0), (1, 2))
    with pytest.raises(InvalidInputError, match=r"change_cost\(\(0, 0\), \(1, 0\), 5\).*set_blocked"):
        p.change_cost((0, 0), (1, 0), 5)
    with pytest.raises(NodeNotFoundError, match=r"\(9, 9\) is not a cell of this 2x3 grid"):
        p.set_blocked([(9, 9)])
    with pytest.raises(BlockedCellError, match=r"\(1, 2\) is the goal"):
        p.set_blocked([(1, 1), (1, 2)])
    with pytest.raises(BlockedCellError, match=r"\(0, 0\) is the robot's cell"):
        p.set_blocked([(0, 0)])
    with pytest.raises(InvalidInputError, match=r"pass a list of cells, e.g. set_free\(\[\(0, 1\)\]\)"):
        p.set_free((0, 1))
    with pytest.raises(BlockedCellError, match=r"position \(0, 1\) is inside an obstacle"):
        p.move_to((0, 1))
    with pytest.raises(NodeNotFoundError, match=r"position \(2, 0\) is not a cell"):
        p.move_to((2, 0))
    assert p.map.is_free((1, 1)) and p.robot == (0, 0)  # nothing half-done
    graph = Graph.from_edges([("A", "B", 1), ("B", "C", 2)])
    q = P(graph, "A", "C")
    with pytest.raises(InvalidInputError, match=r"set_blocked\(\['B'\]\).*change_cost"):
        q.set_blocked(["B"])
    with pytest.raises(EdgeCostError, match="'A'-'B' has cost -2"):
        q.change_cost("A", "B", -2)
    with pytest.raises(EdgeCostError, match="'A'-'B' has cost nan"):
        q.change_cost("A", "B", float("nan"))
    with pytest.raises(EdgeCostError, match="cost 'x' is not a number"):
        q.change_cost("A", "B", "x")
    with pytest.raises(NodeNotFoundError, match="no edge 'A' -> 'C'"):
        q.change_cost("A", "C", 1)
    with pytest.raises(NodeNotFoundError, match="'Q' is not a node"):
        q.change_cost("Q", "A", 1)
    with pytest.raises(NodeNotFoundError, match="position 'Q' is not a node of this graph") as err:
        q.move_to("Q")
    assert isinstance(err.value, KeyError) and isinstance(err.value, LecturekitError)
    assert graph.cost("A", "B") == 1 and q.plan().cost == 3


def test_dstar_lite_refuses_heuristics_it_cannot_use():
    grid = GridMap.from_text("S..\n..G", connectivity=8)
    with pytest.raises(HeuristicError, match="Manhattan distance overestimates"):
        DStarLite(grid, (0, 0), (1, 2), heuristic="manhattan")
    with pytest.raises(HeuristicError, match="unknown grid heuristic 'taxi'"):
        DStarLite(grid, (0, 0), (1, 2), heuristic="taxi")
    g = examples.astar_sg().graph
    with pytest.raises(HeuristicError, match=r"heuristic \{'S': 0\} is not a function h\(a, b\)"):
        DStarLite(g, "S", "G", heuristic={"S": 0})
    with pytest.raises(HeuristicError, match="'octile' is a grid heuristic"):
        DStarLite(g, "S", "G", heuristic="octile")
    with pytest.raises(HeuristicError, match=r"h\('S', 'G'\) returned -1"):
        DStarLite(g, "S", "G", heuristic=lambda a, b: -1)


def test_trace_steps_out_of_range_are_refused():
    p = DStar(GridMap.from_text("S.G"), (0, 0), (0, 2), trace=True)
    p.plan()
    with pytest.raises(InvalidInputError, match=f"step 99 is out of range; this trace has steps 0 to "
                                                f"{p.trace.n_steps}"):
        p.trace.state_at(99)
