"""Trace replay: at every step the replayed state is what the algorithm held."""

import math

import pytest
from hypothesis import given
from strategies import graphs, grids

from lecturekit import GridMap, examples
from lecturekit.search import Trace, astar, bfs, dfs, dijkstra
from lecturekit.search.astar import _heuristic_for
from lecturekit.search.bestfirst import best_first
from lecturekit.search.result import ask, tree_sums
from lecturekit.search.uninformed import uninformed


class SnapshotTrace(Trace):
    """A recorder that also copies the algorithm's live state at every step boundary."""

    def watch(self, **live):
        self.live = live
        self.snaps = []

    def _record(self, record):  # the algorithm records after changing its state: copy it then
        super()._record(record)
        self.snaps.append(self.snapshot())

    def snapshot(self):
        live = self.live
        closed = set(live["closed"])
        # (BFS and DFS keep no g: it is the tree's, as the result works it out)
        g = dict(live["g"]) if "g" in live else tree_sums(live["parent"], self.step_cost)
        if "open_heap" in live:
            entries = sorted(e for e in live["open_heap"] if -e[1] == g[e[3]] and e[3] not in closed)
            open_ = [(v, -ng, f + ng) for f, ng, _, v in entries]  # node, g, h
        else:
            order = list(live["frontier"])
            if self.algorithm == "dfs":
                order.reverse()
            seen, open_ = set(), []
            for v in order:
                if v not in closed and v not in seen:
                    seen.add(v)
                    open_.append((v, g[v], None))
        return {"g": g, "parent": dict(live["parent"]), "expanded": list(live["expanded"]),
                "closed": closed, "open": open_}


def assert_replay_matches(trace, space):
    node = space.move_table().node  # the live containers hold the move table's numbers
    bounds = trace.bounds
    source = trace._source  # the raw record each event came from (a keep: the one before)
    for k in range(trace.n_steps + 1):
        snap = trace.snaps[source[bounds[k + 1] - 1]]  # after the last event of step k
        st = trace.state_at(k)
        assert st.g == {node(i): v for i, v in snap["g"].items()}, k
        assert st.parent == {node(i): (None if p is None else node(p))
                             for i, p in snap["parent"].items()}, k
        assert set(st.closed) == {node(i) for i in snap["closed"]}, k
        got = [(e.node, e.g) for e in st.open]
        want = [(node(v), gv) for v, gv, _ in snap["open"]]
        assert got == want, k
        if st.open and st.open[0].h is not None:
            for e, (_, _, hv) in zip(st.open, snap["open"]):
                assert math.isclose(e.h, hv, abs_tol=1e-9)


def run_best_first(space, s, t, heuristic, algorithm):
    query = ask(algorithm, space, s, t, False)
    if heuristic is not None:
        query = query.with_heuristic(_heuristic_for(space, t, heuristic))
    rec = SnapshotTrace(algorithm, query.decode)
    found, g, parent, expanded = best_first(query, rec)
    return rec, found, g, expanded


@pytest.mark.parametrize("make,algorithm", [(examples.dijkstra_af, "dijkstra"),
                                            (examples.astar_sg, "astar"),
                                            (examples.astar_an, "astar")])
def test_replay_of_the_lecture_examples(make, algorithm):
    ex = make()
    heuristic = None if algorithm == "dijkstra" else ex.graph.heuristic
    rec, found, g, expanded = run_best_first(ex.graph, ex.start, ex.goal, heuristic, algorithm)
    assert found
    assert_replay_matches(rec, ex.graph)


@given(graphs(integer=False))
def test_replay_of_random_graph_searches(case):
    g, _, s, t = case
    for algorithm in ("dijkstra", "astar"):
        heur = None if algorithm == "dijkstra" else {n: 0.0 for n in g.nodes}
        rec, *_ = run_best_first(g, s, t, heur, algorithm)
        assert_replay_matches(rec, g)
    for lifo, name in ((False, "bfs"), (True, "dfs")):
        query = ask(name, g, s, t, False, costs="sums")
        rec = SnapshotTrace(name, query.decode)
        rec.step_cost = query.table.cost
        uninformed(query, lifo, rec)
        assert_replay_matches(rec, g)


@given(grids(max_side=7))
def test_replay_of_random_grid_searches(case):
    grid, _, s, t = case
    rec, *_ = run_best_first(grid, s, t, "euclidean", "astar")
    assert_replay_matches(rec, grid)


@given(graphs(integer=False))
def test_replayed_final_state_equals_the_result(case):
    g, _, s, t = case
    for r in (dijkstra(g, s, t, trace=True), astar(g, s, t, heuristic="zero", trace=True),
              bfs(g, s, t, trace=True), dfs(g, s, t, trace=True)):
        final = r.trace.state_at(r.trace.n_steps)
        assert final.g == r.g and final.parent == r.parent
        assert final.done and final.found == r.found
        expands = [e.node for e in r.trace.events if e.kind == "expand"]
        assert expands == r.expanded
        if r.found:
            assert final.path == r.path and final.current == t


def test_reopen_is_recorded_with_an_inconsistent_heuristic():
    from lecturekit import Graph

    # h(B) is far too low compared with h(A): B is closed through the long edge first
    g = Graph.from_edges([("S", "A", 1), ("S", "B", 4), ("A", "B", 1), ("B", "G", 5)])
    h = {"S": 0, "A": 5, "B": 0, "G": 0}
    r = astar(g, "S", "G", heuristic=h, trace=True)
    assert r.cost == 7 and r.path == ["S", "A", "B", "G"]
    reopens = [e for e in r.trace.events if e.kind == "reopen"]
    assert [(e.node, e.old, e.g) for e in reopens] == [("B", 4, 2)]
    assert r.expanded.count("B") == 2
    step = r.trace.find_next(0, "reopen")
    assert "reopened" in r.trace.sentence(step)


def test_stale_entries_are_skipped_and_recorded():
    grid = GridMap.from_text("""
        S...
        .##.
        ...G""", connectivity=8)
    r = dijkstra(grid, grid.start, grid.goal, trace=True)
    kinds = {e.kind for e in r.trace.events}
    assert {"push", "expand", "keep", "done"} <= kinds
    r2 = dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True)
    stale = [e for e in r2.trace.events if e.kind == "stale"]
    assert stale == []  # F's old entry (7) is never popped before F's 5 ends the search
    r3 = dijkstra(examples.dijkstra_af().graph, "A", trace=True)
    assert [(e.node, e.g, e.old) for e in r3.trace.events if e.kind == "stale"] == [("F", 7, 5)]


def test_trace_is_not_recorded_unless_asked_and_grows_with_events():
    ex = examples.astar_an()
    assert astar(ex.graph, "A", "N").trace is None
    grid = GridMap.random(30, 30, 0.2, seed=3, keep_free=[(0, 0), (29, 29)])
    r = astar(grid, (0, 0), (29, 29), trace=True)
    assert len(r.trace.raw) <= 10 * r.expansions  # events, not steps x cells


def test_sentences_read_like_the_board():
    tr = dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True).trace
    assert tr.sentence(2) == ("expand C (g=1); A: closed, skip; D: g ∞ → 4 via C; "
                              "E: g ∞ → 5 via C")
    tr = astar(examples.astar_sg().graph, "S", "G", trace=True).trace
    assert tr.sentence(3).startswith("expand C (f=4)")
    assert "G: g 12 → 6 via C" in tr.sentence(3)
    with pytest.raises(ValueError, match="step 9 is out of range"):
        tr.state_at(9)


def test_last_sentence_says_why_the_search_stopped():
    from lecturekit import Graph
    from lecturekit.search import wavefront

    g = Graph.from_edges([("A", "B", 1)], nodes=["C"])
    assert dijkstra(g, "A", "C", trace=True).trace.sentence(2).endswith("the goal cannot be reached")
    assert dijkstra(g, "A", trace=True).trace.sentence(2).endswith("every node that can be reached "
                                                                   "has been expanded")
    grid = GridMap.from_text("S.G")
    tr = wavefront(grid, grid.start, grid.goal, trace=True).trace
    assert tr.sentence(tr.n_steps).endswith("the wave has numbered every cell it can reach")


def _moves_of(space, node):
    """``(neighbour, cost)`` of every move out of ``node``, in neighbour order."""
    if isinstance(space, GridMap):
        return space.neighbors_of(node)
    return list(space.neighbors(node))


def assert_every_move_is_an_event(r, space):
    """Each expansion is followed by one event per move it looked at, in the search's
    order: what it changed as recorded, the rest as keeps written in on reading."""
    tr = r.trace
    for k in range(1, tr.n_steps + 1):
        evs = [e for e in tr.step_events(k) if e.kind not in ("stale", "done")]
        exp = evs[0]
        assert exp.kind == "expand"
        moves = [] if exp.node == r.goal else _moves_of(space, exp.node)
        if r.algorithm == "dfs":
            moves.reverse()
        assert [e.node for e in evs[1:]] == [v for v, _ in moves], k
        for e, (_, cost) in zip(evs[1:], moves):
            assert e.parent == exp.node
            if r.algorithm in ("bfs", "dfs"):
                assert e.kind in ("push", "keep")
                continue
            assert e.g == exp.g + cost  # the g through the expanded node, kept or not
            if e.kind == "keep":
                assert e.old <= e.g  # no better than the g the node had
            else:
                assert e.old > e.g


@given(graphs(integer=False))
def test_keeps_written_in_are_the_moves_that_changed_nothing_on_graphs(case):
    g, _, s, t = case
    for r in (bfs(g, s, t, trace=True), dfs(g, s, t, trace=True),
              dijkstra(g, s, t, trace=True), astar(g, s, t, heuristic="zero", trace=True)):
        assert_every_move_is_an_event(r, g)
        assert len(r.trace.raw) <= len(r.trace)


@given(grids(max_side=7))
def test_keeps_written_in_are_the_moves_that_changed_nothing_on_grids(case):
    grid, _, s, t = case
    for r in (bfs(grid, s, t, trace=True), dfs(grid, s, t, trace=True),
              astar(grid, s, t, trace=True)):
        assert_every_move_is_an_event(r, grid)
