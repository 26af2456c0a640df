"""Replay from checkpoints equals replay from the start, at random steps, forward and backward.

Every algorithm's trace (BFS, DFS, Dijkstra, A*, the wavefront, D*, D* Lite)
on random graphs and grids, with a small K (``checkpoint_every``) so that the
replays really start from checkpoints.  The reference for the searches'
traces is the replay as it was before checkpoints: every record decoded into
events at once, then every event of steps ``0..k`` replayed (kept here, and
only here, as the reference).
"""

import math

from hypothesis import given
from hypothesis import strategies as st
from strategies import graphs, grids

from lecturekit import Graph, GridMap
from lecturekit.search import DStar, DStarLite, astar, bfs, dfs, dijkstra, wavefront
from lecturekit.search.trace import Event, OpenEntry, SearchState

INF = math.inf
CHANGES = ("push", "update", "reopen")


# ---------------------------------------------------------------------- the reference
def reference_events(trace):
    """Every event of ``trace.raw`` decoded at once (the decoder before checkpoints)."""
    d, informed, raw = trace._decode, trace.algorithm.informed, trace.raw
    events, g, h, parent, depth = [], {}, {}, {}, {}

    def node(n):
        return None if n is None else d(n)

    i = 0
    while i < len(raw):
        rec = raw[i]
        kind, u = rec[0], rec[1]
        if kind == "expand":
            events.append(Event("expand", d(u), g.get(u), h.get(u), node(parent.get(u)),
                                None if informed else depth.get(u)))
        elif kind in CHANGES:
            _, u, g_u, h_u, p, old = rec
            if not informed:
                old = 0 if p is None else depth.get(p, -1) + 1
                if g_u is None and p is None:
                    g_u = 0.0
            elif kind == "push" and p is not None:
                old = INF
            g[u], h[u], parent[u], depth[u] = g_u, h_u, p, old
            events.append(Event(kind, d(u), g_u, h_u, node(p), old))
        else:
            _, u, g_u, h_u, p, old = rec
            if not informed and u is not None:
                g_u = g.get(u)
            events.append(Event(kind, node(u), g_u, h_u, node(p), old))
        i += 1
        if kind != "expand":
            continue
        g_u = g.get(u)
        for step, cost in rec[2]:
            v = u + step
            nxt = raw[i] if i < len(raw) else None
            if not informed and nxt == v and not isinstance(nxt, tuple):
                g[v] = None if g_u is None else g_u + cost
                parent[v], depth[v] = u, depth.get(u, 0) + 1
                events.append(Event("push", d(v), g[v], None, d(u), depth[v]))
            elif informed and isinstance(nxt, tuple) and nxt[0] in CHANGES and nxt[1] == v:
                k_v, _, g[v], h[v], _, old_v = nxt
                parent[v] = u
                events.append(Event(k_v, d(v), g[v], h[v], d(u), INF if k_v == "push" else old_v))
            else:
                keep = (g_u + cost, g.get(v, INF)) if informed else (None, None)
                events.append(Event("keep", d(v), keep[0], None, d(u), keep[1]))
                continue
            i += 1
        while not informed and i < len(raw) and not isinstance(raw[i], tuple):
            v = raw[i]
            parent[v], depth[v] = u, depth.get(u, 0) + 1
            g[v] = None
            events.append(Event("push", d(v), None, None, d(u), depth[v]))
            i += 1
    return events


def reference_bounds(events):
    b, have_expand = [0], False
    for i, ev in enumerate(events):
        if ev.kind in ("stale", "expand") and i > 0 and events[i - 1].kind != "stale":
            b.append(i)
            have_expand = False
        have_expand = have_expand or ev.kind == "expand"
    if len(b) > 1 and not have_expand:
        b.pop()
    return b + [len(events)]


def reference_state(trace, events, bounds, step):
    """Every event of steps ``0..step`` replayed from the start."""
    open_, closed, g, parent, depth, reopened = {}, {}, {}, {}, {}, []
    current, done, found, counter = None, False, False, 0
    informed = trace.algorithm.informed
    for ev in events[:bounds[step + 1]]:
        n = ev.node
        if ev.kind in CHANGES:
            open_.pop(n, None)
            open_[n] = (ev.g, ev.h, ev.parent, counter)
            counter += 1
            g[n], parent[n] = ev.g, ev.parent
            if not informed:
                depth[n] = ev.old
            if ev.kind == "reopen":
                closed.pop(n, None)
                reopened.append(n)
        elif ev.kind == "expand":
            open_.pop(n, None)
            closed[n] = None
            current = n
        elif ev.kind == "done":
            done, found = True, n is not None
    if informed:
        order = sorted(open_.items(), key=lambda kv: (kv[1][0] + kv[1][1], -kv[1][0], kv[1][3]))
        entries = [OpenEntry(n, a, b, a + b, p) for n, (a, b, p, _) in order]
    else:
        order = sorted(open_.items(), key=lambda kv: kv[1][3], reverse=trace.algorithm == "dfs")
        entries = [OpenEntry(n, a, None, None, p) for n, (a, b, p, _) in order]
    return SearchState(step, current, entries, list(closed), g, parent, depth,
                       events[bounds[step]:bounds[step + 1]], done, found, reopened)


def reference_sentence(trace, events, bounds, step):
    if step == 0:
        return trace.sentence(0)  # (no replay: the start)
    closed = set(reference_state(trace, events, bounds, step - 1).closed)
    parts = []
    for ev in events[bounds[step]:bounds[step + 1]]:
        if ev.kind == "expand":
            closed.add(ev.node)
        parts.append(trace.describe(ev, closed))
    return "; ".join(parts)


# ---------------------------------------------------------------------- the searches
def search_traces(space, s, t, h_table):
    runs = [bfs(space, s, t, trace=True), dfs(space, s, t, trace=True),
            dijkstra(space, s, t, trace=True)]
    if isinstance(space, GridMap):
        runs += [astar(space, s, t, trace=True), wavefront(space, s, t, trace=True)]
    else:  # a table heuristic, often inconsistent: A* reopens nodes
        runs.append(astar(space, s, t, heuristic=h_table, trace=True))
    return [r.trace for r in runs]


def assert_replays_agree(trace, k_every, visits):
    events = reference_events(trace)
    bounds = reference_bounds(events)
    trace.checkpoint_every = k_every
    assert len(trace) == len(events) and list(trace.bounds) == bounds
    n = trace.n_steps
    steps = [x % (n + 1) for x in visits] + [n, 0, n // 2]  # forward and backward jumps
    cursor = trace.replay()
    for k in steps:
        want = reference_state(trace, events, bounds, k)
        assert trace.state_at(k) == want, k
        assert cursor.goto(k) == want, k
        assert trace.step_events(k) == want.events
        assert trace.sentence(k) == reference_sentence(trace, events, bounds, k)
    assert cursor.next().step == min(steps[-1] + 1, n) and cursor.prev().step <= steps[-1]
    assert list(trace.events) == events and trace.events[-1] == events[-1]
    assert trace.events[1:len(events) - 1] == events[1:-1]
    for kind in ("keep", "update", "reopen", "stale"):
        want_step = next((s for s in range(1, n + 1) if any(
            ev.kind == kind for ev in events[bounds[s]:bounds[s + 1]])), None)
        assert trace.find_next(0, kind) == want_step
    if len(events) > 4 * k_every:  # the checkpoints were really used
        assert len(trace._checkpoints.marks) > 1


visits = st.lists(st.integers(0, 10**6), min_size=1, max_size=10)


@given(graphs(integer=False), st.integers(1, 6), visits, st.lists(st.floats(0, 10), min_size=9,
                                                                    max_size=9))
def test_checkpointed_replay_equals_replay_from_the_start_on_graphs(case, k_every, steps, hs):
    g, _, s, t = case
    h_table = dict(zip(g.nodes, hs))
    for trace in search_traces(g, s, t, h_table):
        assert_replays_agree(trace, k_every, steps)


@given(grids(max_side=8), st.integers(1, 6), visits)
def test_checkpointed_replay_equals_replay_from_the_start_on_grids(case, k_every, steps):
    grid, _, s, t = case
    for trace in search_traces(grid, s, t, None):
        assert_replays_agree(trace, k_every, steps)


# ---------------------------------------------------------------------- the replanners
@st.composite
def replan_cases(draw):
    """A planner class, its space with start and goal, and changes to make (then replan)."""
    planner = draw(st.sampled_from([DStar, DStarLite]))
    if draw(st.booleans()):
        rows, cols = draw(st.integers(2, 7)), draw(st.integers(2, 7))
        space = GridMap.random(rows, cols, draw(st.sampled_from([0.0, 0.2, 0.3])),
                               seed=draw(st.integers(0, 999)),
                               connectivity=draw(st.sampled_from([4, 8])), keep_free=[(0, 0)])
        nodes = [(r, c) for r in range(rows) for c in range(cols)]
    else:  # (the replanners need costs > 0)
        nodes = [f"n{i}" for i in range(draw(st.integers(1, 8)))]
        directed = draw(st.booleans())
        pairs = [(a, b) for a in nodes for b in nodes if a != b and (directed or a < b)]
        chosen = draw(st.lists(st.sampled_from(pairs), unique=True)) if pairs else []
        cost = st.sampled_from([0.5, 1.0, 2.0, 3.0, math.sqrt(2)])
        space = Graph.from_edges([(u, v, draw(cost)) for u, v in chosen], nodes=nodes,
                                 directed=directed)
    free = space.free_cells if isinstance(space, GridMap) else nodes
    start, goal = draw(st.sampled_from(free)), draw(st.sampled_from(free))
    ops = draw(st.lists(st.tuples(st.sampled_from(["block", "free", "cost", "move"]),
                                  st.integers(0, 10**6)), max_size=5))
    return planner, space, nodes, start, goal, ops


def run_replanner(planner_class, space, nodes, start, goal, ops):
    p = planner_class(space, start, goal, trace=True)
    p.plan()
    for kind, x in ops:
        if isinstance(space, Graph) and kind in ("block", "free", "cost"):
            edges = space.edges()
            if edges:
                u, v, _ = edges[x % len(edges)]
                p.change_cost(u, v, [0.5, 1.0, 3.0, INF][x % 4])
        elif kind in ("block", "free"):
            cell = nodes[x % len(nodes)]
            if cell not in (p.robot, goal):
                (p.set_blocked if kind == "block" else p.set_free)([cell])
        else:
            path = p.result.path
            if len(path) > 1:
                p.move_to(path[1])
        p.replan()
    return p.trace


@given(replan_cases(), st.integers(1, 6), visits)
def test_checkpointed_replay_equals_replay_from_the_start_for_dstar_and_dstar_lite(
        case, k_every, steps):
    trace = run_replanner(*case)
    n = trace.n_steps
    order = [x % (n + 1) for x in steps] + [n, 0, n // 2]
    trace.checkpoint_every = 10**9  # the reference: every replay from the start
    want = {k: trace.replay().goto(k) for k in set(order)}
    assert len(trace._checkpoints.marks) == 1
    trace.checkpoint_every = k_every
    cursor = trace.replay()
    for k in order:
        assert trace.state_at(k) == want[k], k
        assert cursor.goto(k) == want[k], k
    if len(trace) > 4 * k_every:
        assert len(trace._checkpoints.marks) > 1
