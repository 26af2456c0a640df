"""Checkers for the graph-search exercises (notebooks 00-04, 08): orders, paths, tables, f, h.

Every checker takes the *library's* object (a graph, a
:class:`~lecturekit.search.result.SearchResult` with its trace, a
:class:`~lecturekit.search.dijkstra.DijkstraTable`) and the student's answer,
works out the right answer itself from that object, and returns a
:class:`~lecturekit.exercises.base.Feedback` that

- says "not answered yet" while the answer is still ``None`` or ``...``;
- turns an answer of the wrong form into advice on the form expected;
- names the first node, row, cell or value that differs and, where it can
  tell, the likely misconception (the goal tested when it is first seen, a
  value not carried down, f computed without g, a tie rule, ...);
- accepts the forms of :mod:`lecturekit.exercises.reader` (node names in any
  case, as a list, an array or a string with separators such as
  ``"A-C-D-F"``; numbers as ints, floats, numpy numbers or text; ``"inf"``,
  ``"∞"`` or ``math.inf``), and either node of a tie where the lecture allows either;
- never shows the right answer.

The grid checkers (wavefront numbers, distances, expansions, grid heuristics)
are in :mod:`lecturekit.exercises.grids`; ``check_wavefront`` and
``check_distance`` are still importable from here (for one release).

>>> from lecturekit import examples
>>> from lecturekit.search import dijkstra_table
>>> table = dijkstra_table(examples.dijkstra_af().graph, "A", goal="F")
>>> check_dijkstra_row(table, "B", None).status
'not answered'
>>> print(check_dijkstra_row(table, "B", {"A": 0, "B": 2, "C": 1, "D": 5, "E": 5, "F": 7}))
✘ Dijkstra table, row B: D: you wrote 5, the cost through B (2 + 3), but the row above already \
holds a smaller value for D. A value is carried down unless the new one is smaller: keep the smaller.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from lecturekit._format import number as num
from lecturekit.errors import InvalidInputError
from lecturekit.exercises.base import checker, correct, invalid, is_unanswered, not_answered, wrong
from lecturekit.exercises.grids import check_distance, check_wavefront
from lecturekit.exercises.leaks import attempt
from lecturekit.exercises.reader import (
    MISSING,
    TOO_LARGE,
    match_node,
    node_list,
    one_node,
    read_number,
    same,
    shown,
)
from lecturekit.search import bfs, check_heuristic, dfs, dijkstra

__all__ = [
    "check_bfs_order", "check_dfs_order", "check_path", "check_dijkstra_row", "check_boxed",
    "check_next_expansion", "check_f_value", "check_admissible", "check_wavefront",
    "check_distance",
]

INF = math.inf


# ---------------------------------------------------------------------- shared helpers
def _edge_cost(space, u, v):
    """Cost of the move u -> v, or None if there is none."""
    from lecturekit.graphs import Graph

    if isinstance(space, Graph):
        return space.cost(u, v) if space.has_edge(u, v) else None
    for cell, c in space.neighbors(u):
        if cell == v:
            return c
    return None


def _path_cost(space, path):
    total = 0.0
    for u, v in zip(path, path[1:]):
        c = _edge_cost(space, u, v)
        if c is None:
            return None, (u, v)
        total += c
    return total, None


def _value(x):
    """A number (inf included) from an answer, or MISSING."""
    value, _ = read_number(x)
    return MISSING if value is None else value


def _why_not_number(x) -> str:
    """Why ``x`` is not a number here, for a message ('' if it is one)."""
    value, why = read_number(x)
    if value is None and why == TOO_LARGE:
        return " (an int that large is too large to compute with; write math.inf or '∞' for ∞)"
    return ""


# ---------------------------------------------------------------------- BFS / DFS orders
def _check_order(graph, start, answer, goal, kind: str, exercise: str):
    run, other = (bfs, dfs) if kind == "bfs" else (dfs, bfs)
    result = run(graph, start, goal)
    nodes, fb = node_list(graph, answer, exercise, "the expansion order",
                          hint="Give the nodes in the order they are expanded, start first.")
    if fb is not None:
        return fb
    want = result.expanded
    if nodes == want:
        return correct(exercise, f"correct: that is the order {kind.upper()} expands the nodes.")
    L = graph.node_label
    seen = set()
    for i, n in enumerate(nodes):
        if n in seen:
            return wrong(exercise, f"{L(n)} appears twice (position {i + 1}): a node is expanded "
                                   "once; when it is met again it is skipped.")
        seen.add(n)
    if nodes[0] != want[0]:
        return wrong(exercise, f"the order starts at the start node {L(start)}, not at {L(nodes[0])}.")
    if nodes == other(graph, start, goal).expanded:
        if kind == "bfs":
            return wrong(exercise, "that is the depth-first order: you always went on from the "
                                   "newest node. BFS takes the node that has waited longest "
                                   "(first in, first out), one ring of neighbours after another.")
        return wrong(exercise, "that is the breadth-first order (ring by ring). DFS always goes on "
                               "from the newest node, as deep as it can, before backing up.")
    if goal is not None and result.found:
        # the goal tested when it is first seen (pushed) instead of when it is expanded
        pusher = result.parent[goal]
        early = want[:want.index(pusher) + 1] + [goal] if pusher is not None else [goal]
        if nodes == early and early != want:
            return wrong(exercise, f"you stopped as soon as {L(goal)} was first seen. The goal is "
                                   "tested when it is taken off the frontier (expanded), so the "
                                   "nodes waiting before it are expanded first.")
    k = next((i for i, (a, b) in enumerate(zip(nodes, want)) if a != b), None)
    if k is None:
        if len(nodes) < len(want):
            what = "the goal is reached" if goal is not None else "every reachable node is expanded"
            return wrong(exercise, f"the first {len(nodes)} nodes are right, but the search goes on "
                                   f"until {what}.")
        return wrong(exercise, f"the first {len(want)} nodes are right, but the search has already "
                               f"stopped there; {L(nodes[len(want)])} is never expanded.")
    n = nodes[k]
    msg = f"position {k + 1}: {L(n)} is not the node {kind.upper()} expands there"
    if n not in set(want):
        msg += (f"; {L(n)} is never expanded in this search (it is not reachable, or the search "
                "stops before it)")
        return wrong(exercise, msg + ".")
    if kind == "bfs":
        depth = {}
        for v in want:
            p = result.parent[v]
            depth[v] = 0 if p is None else depth[p] + 1
        if depth[n] == depth[want[k]]:
            msg += (f". It is at the right distance from {L(start)}, but within one ring BFS takes "
                    "nodes in the order they were added, and each node adds its neighbours in the "
                    "graph's neighbour order")
        elif depth[n] > depth[want[k]]:
            msg += (f"; you went deeper too early: every node {depth[want[k]]} edge(s) from "
                    f"{L(start)} is expanded before any node farther away")
        else:
            msg += "; check which nodes are waiting on the frontier at this point"
    else:
        msg += ("; DFS goes on from the node expanded last, taking its first unvisited neighbour "
                "(in the graph's neighbour order), and backs up only when there is none")
    return wrong(exercise, msg + ".")


@checker
def check_bfs_order(graph, start, answer, goal=None, *, exercise: str = "BFS order"):
    """Check the order in which breadth-first search expands the nodes.

    ``goal=None`` means the whole graph is swept.  The answer is a list of
    node names (or a string like ``"A, E, B"``), start first.

    >>> from lecturekit import Graph
    >>> g = Graph.from_edges([("A", "B"), ("A", "C"), ("B", "D"), ("C", "D")])
    >>> check_bfs_order(g, "A", "A B C D").correct
    True
    """
    return _check_order(graph, start, answer, goal, "bfs", exercise)


@checker
def check_dfs_order(graph, start, answer, goal=None, *, exercise: str = "DFS order"):
    """Check the order in which depth-first search expands the nodes (see :func:`check_bfs_order`)."""
    return _check_order(graph, start, answer, goal, "dfs", exercise)


# ---------------------------------------------------------------------- paths
@checker
def check_path(result, answer, *, exercise: str = "path"):
    """Check a path read off a search: start to goal, along edges, and cheapest.

    Another path of the same (cheapest) cost is accepted.

    >>> from lecturekit import examples
    >>> from lecturekit.search import dijkstra
    >>> r = dijkstra(examples.dijkstra_af().graph, "A", "F")
    >>> check_path(r, "A-C-B-D-E-F").message[:40]
    'that is the order the nodes were expande'
    """
    space = result.space
    nodes, fb = node_list(space, answer, exercise, "the path",
                          hint="Give the path from the start to the goal as a list of nodes.")
    if fb is not None:
        return fb
    L = space.node_label
    want = result.path
    if not result.found:
        return invalid(exercise, "this search did not reach its goal, so there is no path to give")
    if nodes == want:
        return correct(exercise, f"correct: the back-pointers from {L(result.goal)} give this path.")
    cost, missing = _path_cost(space, nodes)
    exp = result.expanded
    if nodes != want and (nodes == exp or (missing and len(nodes) >= len(exp) - 1
                                           and _is_subsequence(nodes, exp))):
        return wrong(exercise, "that is the order the nodes were expanded (boxed), not the path. "
                               f"Start at the goal {L(result.goal)} and follow each node's back-pointer "
                               "(the row or node its value came from) back to the start.")
    if nodes[::-1] == want or (nodes[0] == result.goal and nodes[-1] == result.start):
        return wrong(exercise, "you wrote it from the goal back to the start: back-tracking goes "
                               "that way, but give the path from start to goal.")
    if nodes[0] != result.start:
        return wrong(exercise, f"a path starts at the start node {L(result.start)}, not at {L(nodes[0])}.")
    if nodes[-1] != result.goal:
        return wrong(exercise, f"a path ends at the goal {L(result.goal)}, not at {L(nodes[-1])}.")
    if missing:
        u, v = missing
        return wrong(exercise, f"there is no edge {L(u)}-{L(v)}: consecutive nodes of a path must "
                               "be joined by an edge.")
    if len(set(nodes)) < len(nodes):
        return wrong(exercise, "your path visits a node twice; a cheapest path never needs a loop.")
    if same(cost, result.cost):
        return correct(exercise, "correct: this path is also a cheapest one (same total cost); "
                                 "the search's back-pointers happen to give another of that cost.")
    if len(nodes) == 2:
        return wrong(exercise, f"the direct edge costs {num(cost)}: it has the fewest edges, but "
                               "not the smallest total cost. There is a cheaper route.")
    return wrong(exercise, f"this path exists, but it costs {num(cost)}, and there is a cheaper "
                           "one. Follow the back-pointers from the goal: each node's best value "
                           "came from exactly one predecessor.")


def _is_subsequence(short, long) -> bool:
    it = iter(long)
    return all(any(x == y for y in it) for x in short)


# ---------------------------------------------------------------------- Dijkstra's table
def _row_of(table, row):
    """(index, TableRow) for a row given as an index or as the node it expands."""
    rows = table.rows
    if isinstance(row, (int, np.integer)) and not isinstance(row, bool):
        if not 0 <= int(row) < len(rows):
            raise InvalidInputError(f"row index {shown(row)} is out of range; this table has rows 0 "
                                    f"to {len(rows) - 1}")
        return int(row), rows[int(row)]
    node = match_node(table.result.space, row)
    for i, r in enumerate(rows):
        if r.expanded == node:
            return i, r
    names = ", ".join(table.result.space.node_label(r.expanded) for r in rows)
    raise InvalidInputError(f"row {shown(row)} is not a row of this table; its rows are {names}")


def _row_answer(table, answer, exercise: str):
    """The student's row as {node: value}, or a Feedback saying what form is expected."""
    space = table.result.space
    L = space.node_label
    cols = table.columns
    example = "{" + ", ".join(f"{L(n)!r}: ..." for n in cols[:3]) + ", ...}"
    if isinstance(answer, np.ndarray) and answer.ndim == 1:
        answer = answer.tolist()
    if isinstance(answer, (list, tuple)):
        if len(answer) != len(cols):
            return None, invalid(exercise, f"a row has {len(cols)} values, one per column "
                                           f"({', '.join(map(L, cols))}); yours has {len(answer)}. "
                                           f"A dict like {example} avoids mixing up the columns.")
        answer = dict(zip(cols, answer))
    if not isinstance(answer, Mapping):
        return None, invalid(exercise, f"give the row as a dict like {example}, with one value per "
                                       f"column (math.inf or '∞' where a node is not reached); "
                                       f"got {type(answer).__name__}")
    row = {}
    for k, v in answer.items():
        n = match_node(space, k)
        if n is MISSING or n not in cols:
            return None, invalid(exercise, f"{shown(k)} is not a column of this table; the columns are "
                                           f"{', '.join(map(L, cols))}")
        val = _value(v)
        if val is MISSING:
            return None, invalid(exercise, f"the value for {L(n)} is {shown(v)}{_why_not_number(v)}; "
                                           "give a number, or math.inf / '∞' for a node not "
                                           "reached yet")
        row[n] = val
    missing = [L(n) for n in cols if n not in row]
    if missing:
        return None, invalid(exercise, f"your row has no value for {', '.join(missing)}; give every "
                                       "column (math.inf or '∞' for a node not reached yet)")
    return row, None


@checker
def check_dijkstra_row(table, row, answer, *, exercise: str | None = None):
    """Check one row of Dijkstra's table method (the values written after expanding the row's node).

    ``row`` is the row's index in ``table.rows`` or the node it expands
    (``"B"`` for "row B").  The answer is a dict ``{node: value}`` (or a list
    in column order); ``math.inf``, ``"inf"`` and ``"∞"`` mean not reached.
    """
    i, r = _row_of(table, row)
    space = table.result.space
    L = space.node_label
    exp = r.expanded
    exercise = exercise or f"Dijkstra table, row {L(exp)}"
    if is_unanswered(answer):
        return not_answered(exercise, f"Give row {L(exp)} as a dict like "
                                      f"{{{L(table.columns[0])!r}: ..., {L(table.columns[1])!r}: ..., ...}}.")
    got, fb = _row_answer(table, answer, exercise)
    if fb is not None:
        return fb
    start = table.result.start
    if i == 0:
        prev = {n: (0.0 if n == start else INF) for n in table.columns}
        finished_before: set = set()
    else:
        prev = table.rows[i - 1].values
        finished_before = table.rows[i - 1].final
    want = r.values
    if all(same(got[n], want[n]) for n in table.columns):
        return correct(exercise, f"correct: row {L(exp)} is right.")
    n_changed = sum(not same(want[n], prev[n]) for n in table.columns)
    if i > 0 and n_changed > 1 and all(same(got[n], prev[n]) for n in table.columns):
        return wrong(exercise, f"you copied the row above unchanged, but expanding {L(exp)} gives "
                               "some nodes a smaller value. Look at each edge out of "
                               f"{L(exp)}.")
    g_exp = want[exp]
    for n in table.columns:
        v, w = got[n], want[n]
        if same(v, w):
            continue
        if n in finished_before or n == exp:
            when = "in an earlier row" if n in finished_before else "to start this row"
            return wrong(exercise, f"{L(n)}: its column is finished (boxed {when}); a finished "
                                   "value never changes, it is just copied down.")
        c = _edge_cost(space, exp, n)
        if c is not None:
            through = g_exp + c
            if same(v, through) and not through < prev[n]:
                return wrong(exercise, f"{L(n)}: you wrote {num(v)}, the cost through {L(exp)} "
                                       f"({num(g_exp)} + {num(c)}), but the row above already "
                                       f"holds a smaller value for {L(n)}. A value is carried down "
                                       "unless the new one is smaller: keep the smaller.")
            if same(v, c) and g_exp > 0:
                return wrong(exercise, f"{L(n)}: you wrote the cost of the edge {L(exp)}-{L(n)} "
                                       f"alone. The value is the whole path length: the cost of "
                                       f"reaching {L(exp)} plus that edge.")
            if same(v, prev[n]) and through < prev[n]:
                return wrong(exercise, f"{L(n)}: you carried the old value down, but going through "
                                       f"{L(exp)} is cheaper now; compare with {L(exp)}'s value plus "
                                       f"the edge {L(exp)}-{L(n)}.")
            if v == INF:
                return wrong(exercise, f"{L(n)}: there is an edge {L(exp)}-{L(n)}, so {L(n)} can be "
                                       f"reached through {L(exp)} and has a finite value in this row.")
            return wrong(exercise, f"{L(n)}: the value in this row is the smaller of the value "
                                   f"above and ({L(exp)}'s value + the edge {L(exp)}-{L(n)}); "
                                   f"{num(v)} is neither.")
        # no edge from the expanded node: the value is carried down unchanged
        if v == INF and prev[n] < INF:
            return wrong(exercise, f"{L(n)}: there is no edge {L(exp)}-{L(n)}, but {L(n)} already "
                                   "had a value in the row above. Carry it down: a value found "
                                   "earlier does not disappear.")
        if prev[n] == INF:
            return wrong(exercise, f"{L(n)}: there is no edge {L(exp)}-{L(n)}, so expanding "
                                   f"{L(exp)} cannot reach {L(n)}; it keeps what it had in the row "
                                   "above.")
        return wrong(exercise, f"{L(n)}: there is no edge {L(exp)}-{L(n)}, so {L(n)}'s value "
                               "cannot change in this row: carry down the value from the row above.")
    return wrong(exercise, "some value differs")  # pragma: no cover - the loop always returns


@checker
def check_boxed(table, row, answer, *, exercise: str | None = None):
    """Check which node is boxed in a row (the smallest unfinished value: expanded next).

    Where two unfinished values tie (row D of the lecture: E and F at 5),
    either node is accepted, as the lecture allows.
    """
    i, r = _row_of(table, row)
    space = table.result.space
    L = space.node_label
    exercise = exercise or f"boxed in row {L(r.expanded)}"
    if is_unanswered(answer):
        return not_answered(exercise, "Give the name of the node whose value you box, as a string.")
    if r.boxed is None:
        raise InvalidInputError(f"nothing is boxed in row {L(r.expanded)}: the search stops there")
    n, fb = one_node(space, answer, exercise, choices=table.columns)
    if fb is not None:
        return fb
    verdict = _tie_verdict(exercise, n, r.boxed, r.tie_with, "the smallest unfinished value",
                           "takes the node whose value was written first")
    if verdict is not None:
        return verdict
    if n in r.final:
        return wrong(exercise, f"{L(n)} is already finished (boxed earlier, or expanded in this "
                               "row); box the smallest value among the columns still open.")
    if r.values[n] == INF:
        return wrong(exercise, f"{L(n)} has not been reached yet (∞); it cannot be the smallest.")
    written = [r.values[m] for m in r.changed if m not in r.final]
    carried = [r.values[m] for m in table.columns if m not in r.changed and m not in r.final]
    if n in r.changed and same(r.values[n], min(written)) and carried and min(carried) < r.values[n]:
        return wrong(exercise, f"{L(n)} has the smallest of the values written in this row, but a "
                               "value carried down from the row above is smaller still; carried "
                               "values count too.")
    if n in r.changed and not same(r.values[n], min(written)):
        return wrong(exercise, f"{L(n)}'s value was written in this row, but it is not even the "
                               "smallest of those; compare every unfinished value in the row, "
                               "carried-down ones included.")
    return wrong(exercise, f"{L(n)}'s value is not the smallest among the unfinished columns; "
                           "compare every unfinished value in the row, carried-down ones included.")


def _tie_verdict(exercise, n, first, tied, what: str, rule: str):
    """"correct" for the library's choice ``first`` or a node ``tied`` with it, else None."""
    if n == first:
        extra = " It ties with another node; the lecture lets you take either." if tied else ""
        return correct(exercise, f"correct: {what}.{extra}")
    if n in tied:
        return correct(exercise, f"correct: it ties for {what}, and the lecture lets you take either. "
                                 f"(lecturekit {rule}, so it takes the other one.)")
    return None


# ---------------------------------------------------------------------- A* steps
def _traced_step(result, step, *, need_next: bool):
    """``(trace, step)`` for a result's trace and a step in range, or the notebook author's error."""
    trace = result.trace
    if trace is None:
        raise InvalidInputError("the result has no trace; run the search with trace=True")
    if not isinstance(step, (int, np.integer)) or isinstance(step, bool):
        raise InvalidInputError(f"step must be an int, got {shown(step)}")
    last = trace.n_steps - 1 if need_next else trace.n_steps
    if not 0 <= step <= last:
        raise InvalidInputError(f"step {step} is out of range; use 0 to {last} for this trace")
    return trace, int(step)


@checker
def check_next_expansion(result, step, answer, *, exercise: str | None = None):
    """Predict the node expanded next, after ``step`` expansions (step 0: only the start on OPEN).

    For Dijkstra and A*, any node that ties for the smallest f is accepted
    (the lecture: "you can take any one").
    """
    trace, step = _traced_step(result, step, need_next=True)
    space, L = result.space, result.space.node_label
    exercise = exercise or f"next expansion after step {step}"
    if is_unanswered(answer):
        return not_answered(exercise, "Give the name of the node expanded next, as a string.")
    n = match_node(space, answer) if not isinstance(answer, (list, set, dict)) else MISSING
    if n is MISSING:
        return invalid(exercise, f"give one node name (a string such as {space.node_label(result.start)!r}); "
                                 f"{shown(answer)} is not a node of this graph")
    state = trace.state_at(step)
    truth = trace.state_at(step + 1).current
    informed = trace.algorithm not in ("bfs", "dfs", "wavefront")
    open_nodes = state.open_nodes
    best_f = state.open[0].f if informed else None
    ties = [e.node for e in state.open if informed and same(e.f, best_f) and e.node != truth]
    verdict = _tie_verdict(exercise, n, truth, ties,
                           "the smallest f on OPEN" if informed else "the node the frontier gives next",
                           "breaks ties by the larger g, then by which entered OPEN first")
    if verdict is not None:
        return verdict
    if n in state.closed:
        return wrong(exercise, f"{L(n)} is already expanded (on CLOSED); only nodes on OPEN can "
                               "be expanded next.")
    if n not in open_nodes:
        return wrong(exercise, f"{L(n)} is not on OPEN yet: no expanded node has reached it so far.")
    if not informed:
        if trace.algorithm == "dfs":
            return wrong(exercise, f"{L(n)} is on the frontier, but DFS takes the node added most "
                                   "recently (last in, first out).")
        return wrong(exercise, f"{L(n)} is on the frontier, but BFS takes the node that has "
                               "waited longest (first in, first out).")
    entry = {e.node: e for e in state.open}
    e = entry[n]
    just_reached = [ev.node for ev in state.events if ev.kind in ("push", "update", "reopen")]
    if trace.algorithm == "astar":
        min_g = min(x.g for x in state.open)
        min_h = min(x.h for x in state.open)
        if same(e.g, min_g) and not same(e.f, best_f):
            return wrong(exercise, f"{L(n)} has the smallest g on OPEN (Dijkstra's rule), but A* "
                                   "ranks OPEN by f = g + h: add each node's heuristic.")
        if same(e.h, min_h) and not same(e.f, best_f):
            return wrong(exercise, f"{L(n)} has the smallest h on OPEN (greedy best-first), but A* "
                                   "ranks by f = g + h: the cost already travelled counts too.")
    if n in just_reached and len(just_reached) < len(open_nodes):
        best_new = min((entry[m].f for m in just_reached if m in entry), default=None)
        if best_new is not None and same(e.f, best_new):
            return wrong(exercise, f"{L(n)} is the best of the nodes just reached from "
                                   f"{L(state.current)}, but the choice is made over the whole OPEN "
                                   "list: nodes waiting from earlier steps count too.")
    return wrong(exercise, f"{L(n)} is on OPEN, but its f = g + h is not the smallest there; "
                           "compute f for every node on OPEN.")


@checker
def check_f_value(result, step, node, answer, *, exercise: str | None = None):
    """Check f(node) = g(node) + h(node) as the search holds it after ``step`` expansions.

    ``node`` must have been reached by then (it is on OPEN or CLOSED).
    """
    trace, step = _traced_step(result, step, need_next=False)
    space, L = result.space, result.space.node_label
    node = space.require_node(node, "node")
    exercise = exercise or f"f({L(node)}) after step {step}"
    last = old = None
    keeps = []
    for k in range(step + 1):
        for ev in trace.step_events(k):
            if ev.node != node:
                continue
            if ev.kind in ("push", "update", "reopen"):
                old, last = last, ev
            elif ev.kind == "keep":
                keeps.append(ev)
    if last is None:
        raise InvalidInputError(f"{L(node)} has not been reached by step {step}")
    if is_unanswered(answer):
        return not_answered(exercise, "Give f as a number.")
    v = _value(answer)
    if v is MISSING:
        return invalid(exercise, f"give f as one number (an int or a float); got {shown(answer)}")
    g, h = last.g, (last.h or 0.0)
    f = g + h
    if same(v, f):
        return correct(exercise, f"correct: f({L(node)}) = g + h.")
    parent = last.parent
    c = _edge_cost(space, parent, node) if parent is not None else None
    if same(v, h) and not same(g, 0):
        return wrong(exercise, f"you gave h({L(node)}) alone: f = g + h also counts g, the length "
                               f"of the path from the start to {L(node)}.")
    if same(v, g) and not same(h, 0):
        return wrong(exercise, f"you gave g({L(node)}) alone, the path length so far; f adds the "
                               f"heuristic h({L(node)}).")
    if c is not None and same(v, c + h) and not same(c, g):
        return wrong(exercise, f"you used only the last edge {L(parent)}-{L(node)} as g. g is the "
                               f"whole path length from the start to {L(node)}: add the g of "
                               f"{L(parent)}.")
    for ev in keeps:
        if same(v, ev.g + h):
            return wrong(exercise, f"that is f through {L(ev.parent)}, but that way is not cheaper, "
                                   f"so {L(node)} is not updated: it keeps its better g and "
                                   "back-pointer.")
    if old is not None and same(v, old.g + (old.h or 0.0)):
        return wrong(exercise, f"that was f({L(node)}) before it was updated: a cheaper way to "
                               f"{L(node)} was found since, which lowered its g.")
    if c is not None and same(v, g + c + h):
        return wrong(exercise, f"you counted the edge {L(parent)}-{L(node)} twice; g already "
                               "includes it.")
    return wrong(exercise, f"f({L(node)}) = g + h: g is the length of the best path found so far "
                           f"from the start to {L(node)}, h is its heuristic; {num(v)} is not "
                           "their sum.")


# ---------------------------------------------------------------------- admissibility
#: After this many wrong tries at one admissibility exercise, the feedback adds a worked example.
WORKED_EXAMPLE_AFTER = 3


def _misconceptions(graph, goal, report, start):
    """The sets of nodes a typical wrong method would list, with what to say about each.

    Each is compared with the *whole* answer, so the feedback never says
    whether one node is in or out (the set cannot be found by elimination).
    """
    h, true = report.h, report.true_cost
    over = {n for n, _, _ in report.overestimates}
    nodes = [n for n in graph.nodes if n != goal]
    out = []
    if start is not None:
        from_start = dijkstra(graph, start).g
        wrong_way = {n for n in nodes if h[n] > from_start.get(n, INF) + 1e-9}
        out.append((wrong_way, "you compared h with the distance from the start. h estimates the "
                               "cost still to go: compare each h(n) with n's cheapest cost to the "
                               "goal."))
    inconsistent = {u for u, *_ in report.inconsistent}
    out.append((inconsistent, "you listed the nodes where h(u) > c(u, v) + h(v) along an edge: that "
                              "breaks consistency, a stronger property. Admissibility only asks "
                              "whether h(n) exceeds n's cheapest cost to the goal."))
    out.append((over | inconsistent, "you also listed nodes whose h is only inconsistent along an "
                                     "edge (h(u) > c(u, v) + h(v)); admissibility asks only whether "
                                     "h(n) exceeds n's cheapest cost to the goal."))
    direct = {n for n in nodes if graph.has_edge(n, goal) and h[n] > graph.cost(n, goal) + 1e-9}
    if over - direct:
        out.append((direct, "you compared h with the direct edge to the goal only. The cheapest "
                            "route to the goal is not always the direct edge: compare each h with "
                            "the cheapest cost (dijkstra from the goal)."))
    out.append(({n for n in nodes if h[n] >= true.get(n, INF) - 1e-9 and h[n] > 0},
                "h(n) equal to the cheapest cost is allowed: only h(n) > cost is an overestimate."))
    out.append(({n for n in nodes if h[n] < true.get(n, INF) - 1e-9},
                "those are the nodes whose h is *below* the cheapest cost: the question is the "
                "other way round, which h is above it."))
    out.append((set(nodes), "not every node overestimates: compare each h(n) with n's cheapest "
                            "cost to the goal."))
    return [(s, msg) for s, msg in out if s != over]


@checker
def check_admissible(graph, goal, answer, heuristic=None, *, start=None,
                     exercise: str = "admissibility"):
    """Check which nodes' heuristic overestimates the true cost to ``goal``.

    The answer is the collection of overestimating nodes: a list, set, array
    or a string of names with separators (``[]``, ``""`` or ``"none"`` if the
    heuristic is admissible).  ``True``/``False`` is not an answer: the
    exercise asks *which* nodes.  ``start`` (optional) lets the checker
    recognise h compared with the distance from the start instead of to the goal.

    A wrong set is never answered node by node (that would let the set be
    found by elimination): the feedback names a misconception that explains
    the whole answer, or says how to work it out; after
    :data:`WORKED_EXAMPLE_AFTER` wrong tries it adds one worked example, always
    the same node (the first that is neither start nor goal, whatever the
    answer), so it reveals nothing more per try.
    """
    report = check_heuristic(graph, goal, heuristic)
    L = graph.node_label
    if is_unanswered(answer):
        return not_answered(exercise, "Give the nodes whose h overestimates, e.g. ['X'] "
                                      "(an empty list [] if none does).")
    if isinstance(answer, (bool, np.bool_)):
        return invalid(exercise, "the exercise asks which nodes overestimate, not whether h is "
                                 "admissible: give a list of node names like ['X', 'Y'] (or [] "
                                 "for none)")
    if isinstance(answer, Mapping):
        return invalid(exercise, "give the overestimating nodes as a list like ['X', 'Y'] "
                                 f"(or [] for none); got {type(answer).__name__}")
    chosen, fb = node_list(graph, answer, exercise, "the overestimating nodes", ordered=False)
    if fb is not None:
        return fb
    chosen = set(chosen)
    over = {n for n, _, _ in report.overestimates}
    if chosen == over:
        if not over:
            return correct(exercise, "correct: no h exceeds the true cost, so h is admissible.")
        return correct(exercise, "correct: these are exactly the nodes whose h overestimates.")
    tries = attempt(("admissible", exercise, _fingerprint(graph, goal, report.h)))
    if not over:
        message = ("no h exceeds its node's cheapest cost to the goal here."
                   + (" What you may have seen is h(u) > c(u, v) + h(v) on an edge: that breaks "
                      "consistency, a stronger property, not admissibility." if not report.consistent
                      else ""))
        return wrong(exercise, message)
    for pattern, message in _misconceptions(graph, goal, report, start):
        if chosen == pattern:
            return wrong(exercise, message)
    message = ("not this set. For every node n, compare h(n) with n's cheapest cost to the goal "
               "(dijkstra from the goal gives all of them); n overestimates when h(n) is larger.")
    if not chosen:
        message = "at least one node overestimates. " + message[len("not this set. "):]
    if tries >= WORKED_EXAMPLE_AFTER:
        n = next((m for m in graph.nodes if m not in (goal, start)), None)
        if n is None:
            return wrong(exercise, message)
        verdict = ("overestimates" if n in over else
                   "does not overestimate (equal is allowed)" if same(report.h[n], report.true_cost[n])
                   else "does not overestimate")
        message += (f" A worked example: h({L(n)}) = {num(report.h[n])} and the cheapest cost "
                    f"from {L(n)} to the goal is {num(report.true_cost[n])}, so {L(n)} {verdict}.")
    return wrong(exercise, message)


def _fingerprint(graph, goal, h) -> tuple:
    """What identifies one admissibility exercise (graph, goal and heuristic), for counting tries."""
    return (repr(goal), tuple(sorted(map(repr, graph.edges()))), tuple(sorted(map(repr, h.items()))))
