"""Checkers for the search exercises of notebooks 00-04.

Every checker takes the *library's* object (a graph, a grid, a
:class:`~lecturekit.search.result.SearchResult` with its trace, a
:class:`~lecturekit.search.dijkstra.DijkstraTable`) and the student's answer,
works out the right answer itself from that object, and returns a
:class:`~lecturekit.exercises.base.Feedback` that

- says "not answered yet" while the answer is still ``None`` or ``...``;
- turns an answer of the wrong form into advice on the form expected;
- names the first node, row, cell or value that differs and, where it can
  tell, the likely misconception (the goal tested when it is first seen, a
  value not carried down, f computed without g, a tie rule, ...);
- accepts equivalent answers: node names as a list or a string (``"ACDF"``,
  ``"A-C-D-F"``, ``"A, C, D, F"``), ints or floats, ``"inf"``, ``"∞"`` or
  ``math.inf``, and either node of a tie where the lecture allows either;
- never shows the right answer.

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
import re
from collections import deque
from collections.abc import Mapping

import numpy as np

from lecturekit.errors import InvalidInputError
from lecturekit.exercises.base import (
    TOO_LARGE,
    checker,
    correct,
    invalid,
    is_unanswered,
    not_answered,
    read_number,
    shown,
    whole_value,
    wrong,
)
from lecturekit.search import bfs, check_heuristic, dfs, dijkstra, wavefront

__all__ = [
    "check_bfs_order", "check_dfs_order", "check_path", "check_dijkstra_row", "check_boxed",
    "check_next_expansion", "check_f_value", "check_admissible", "check_wavefront",
    "check_distance",
]

INF = math.inf
_MISSING = object()
#: The longest list an answer may be (no search here expands more nodes).
_MAX_ITEMS = 10_000
_INF_WORDS = {"inf", "+inf", "infinity", "+infinity", "∞", "+∞", "oo"}


# ---------------------------------------------------------------------- shared helpers
def _label(space, n) -> str:
    return space.node_label(n)


def _space_nodes(space) -> list:
    from lecturekit.graphs import Graph

    return space.nodes if isinstance(space, Graph) else space.free_cells


def _match_node(space, x):
    """The node of ``space`` that ``x`` names, or ``_MISSING``.

    Accepts the node itself, its label (``"A"``, ``"(2,3)"``), a label in
    another case (``"a"``), and for grids a ``[row, col]`` list or numpy ints.
    """
    from lecturekit.graphs import Graph

    if isinstance(space, Graph):
        try:
            if x in space:
                return x
        except TypeError:
            pass
        if isinstance(x, str):
            s = x.strip()
            labels = {space.node_label(n): n for n in space.nodes}
            if s in labels:
                return labels[s]
            folded = {}
            for lab, n in labels.items():
                folded.setdefault(lab.casefold(), []).append(n)
            if len(folded.get(s.casefold(), [])) == 1:
                return folded[s.casefold()][0]
        elif isinstance(x, (int, np.integer)) and not isinstance(x, bool) and abs(int(x)) < 10**18:
            labels = {space.node_label(n): n for n in space.nodes}
            return labels.get(str(int(x)), _MISSING)
        return _MISSING
    # a grid: cells are (row, col)
    if isinstance(x, str):
        m = re.fullmatch(r"\s*\(?\s*(-?\d+)\s*,\s*(-?\d+)\s*\)?\s*", x)
        if not m:
            return _MISSING
        x = (int(m.group(1)), int(m.group(2)))
    if isinstance(x, (tuple, list, np.ndarray)) and np.ndim(x) == 1 and len(x) == 2:
        cell = (whole_value(x[0]), whole_value(x[1]))
        if None in cell:
            return _MISSING
        return cell if space.is_free(cell) else _MISSING
    return _MISSING


def _sequence_items(answer):
    """Split an answer given as a list or a string into its items (None: not a sequence)."""
    if isinstance(answer, str):
        s = answer.strip()
        if not s:
            return []
        if len(s) > _MAX_ITEMS * 4:
            return None
        if re.search(r"[,\s\-–>→;|]", s):
            return [p for p in re.split(r"\s*(?:->|→|[,;|\-–]|\s)\s*", s) if p]
        return list(s)  # "ACDF"
    if isinstance(answer, (list, tuple)):
        return list(answer) if len(answer) <= _MAX_ITEMS else None
    if isinstance(answer, np.ndarray) and answer.ndim >= 1 and answer.size <= 2 * _MAX_ITEMS:
        return [tuple(a) if np.ndim(a) else a.item() for a in answer]
    return None


def _node_list(space, answer, exercise: str, what: str):
    """``(nodes, None)`` if every item names a node, else ``(None, Feedback)``."""
    items = _sequence_items(answer)
    form = _list_form(space)
    if items is None:
        got = (f"a list of {len(answer)} items (more than any search here expands)"
               if isinstance(answer, (list, tuple, str)) or isinstance(answer, np.ndarray)
               and answer.ndim == 1 else type(answer).__name__)
        return None, invalid(exercise, f"give {what} as {form}; got {got}")
    if not items:
        return None, invalid(exercise, f"your list is empty; give {what} as {form}")
    out = []
    for i, x in enumerate(items):
        n = _match_node(space, x)
        if n is _MISSING:
            names = ", ".join(_label(space, m) for m in _space_nodes(space)[:14])
            more = ", ..." if len(_space_nodes(space)) > 14 else ""
            return None, invalid(exercise, f"item {i + 1}, {shown(x)}, is not a node of this graph "
                                           f"(the nodes are {names}{more})")
        out.append(n)
    return out, None


def _list_form(space) -> str:
    """How to write a list of nodes (with no real node in it: it could give the answer away)."""
    from lecturekit.graphs import Graph

    if isinstance(space, Graph):
        return ("a list of node names, e.g. ['P', 'Q', 'R'], or one string such as 'P-Q-R' "
                "or 'PQR'")
    return "a list of (row, col) cells, e.g. [(r0, c0), (r1, c1), ...]"


def _as_value(x):
    """A number (float, inf included) from an answer, or ``_MISSING``; never raises."""
    value, _ = read_number(x, words=_INF_WORDS)
    return _MISSING if value is None else value


def _why_not_number(x) -> str:
    """Why ``x`` is not a number here, for a message ('' if it is one)."""
    value, why = read_number(x, words=_INF_WORDS)
    if value is not None:
        return ""
    if why == TOO_LARGE:
        return " (an int that large is too large to compute with; write math.inf or '∞' for ∞)"
    return ""


def _same(a: float, b: float, tol: float = 1e-6) -> bool:
    if a == b:
        return True
    if math.isinf(a) or math.isinf(b):
        return False
    return math.isclose(a, b, rel_tol=tol, abs_tol=tol)


def _num(x: float) -> str:
    if x == INF:
        return "∞"
    return f"{x:g}" if float(x).is_integer() else f"{x:.3g}"


def _edge_cost(space, u, v):
    """Cost of the move u -> v, or None if there is none."""
    from lecturekit.graphs import Graph

    if isinstance(space, Graph):
        return space.cost(u, v) if space.has_edge(u, v) else None
    for cell, c in space.neighbors_of(u):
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


# ---------------------------------------------------------------------- BFS / DFS orders
def _check_order(graph, start, answer, goal, kind: str, exercise: str):
    run, other = (bfs, dfs) if kind == "bfs" else (dfs, bfs)
    result = run(graph, start, goal)
    if is_unanswered(answer):
        return not_answered(exercise, "Give the nodes in the order they are expanded, start first.")
    nodes, fb = _node_list(graph, answer, exercise, "the expansion order")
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
    >>> check_bfs_order(g, "A", "ABCD").correct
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
    space = result._space
    if is_unanswered(answer):
        return not_answered(exercise, "Give the path from the start to the goal as a list of nodes.")
    nodes, fb = _node_list(space, answer, exercise, "the path")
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
    if _same(cost, result.cost):
        return correct(exercise, "correct: this path is also a cheapest one (same total cost); "
                                 "the search's back-pointers happen to give another of that cost.")
    if len(nodes) == 2:
        return wrong(exercise, f"the direct edge costs {_num(cost)}: it has the fewest edges, but "
                               "not the smallest total cost. There is a cheaper route.")
    return wrong(exercise, f"this path exists, but it costs {_num(cost)}, and there is a cheaper "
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
    node = _match_node(table.result._space, row)
    for i, r in enumerate(rows):
        if r.expanded == node:
            return i, r
    names = ", ".join(table.result._space.node_label(r.expanded) for r in rows)
    raise InvalidInputError(f"row {shown(row)} is not a row of this table; its rows are {names}")


def _row_answer(table, answer, exercise: str):
    """The student's row as {node: value}, or a Feedback saying what form is expected."""
    space = table.result._space
    L = space.node_label
    cols = table.columns
    example = "{" + ", ".join(f"{L(n)!r}: ..." for n in cols[:3]) + ", ...}"
    if isinstance(answer, (list, tuple)) and not isinstance(answer, str):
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
        n = _match_node(space, k)
        if n is _MISSING or n not in cols:
            return None, invalid(exercise, f"{shown(k)} is not a column of this table; the columns are "
                                           f"{', '.join(map(L, cols))}")
        val = _as_value(v)
        if val is _MISSING:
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
    space = table.result._space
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
    if all(_same(got[n], want[n]) for n in table.columns):
        return correct(exercise, f"correct: row {L(exp)} is right.")
    n_changed = sum(not _same(want[n], prev[n]) for n in table.columns)
    if i > 0 and n_changed > 1 and all(_same(got[n], prev[n]) for n in table.columns):
        return wrong(exercise, f"you copied the row above unchanged, but expanding {L(exp)} gives "
                               "some nodes a smaller value. Look at each edge out of "
                               f"{L(exp)}.")
    g_exp = want[exp]
    for n in table.columns:
        v, w = got[n], want[n]
        if _same(v, w):
            continue
        if n in finished_before or n == exp:
            when = "in an earlier row" if n in finished_before else "to start this row"
            return wrong(exercise, f"{L(n)}: its column is finished (boxed {when}); a finished "
                                   "value never changes, it is just copied down.")
        c = _edge_cost(space, exp, n)
        if c is not None:
            through = g_exp + c
            if _same(v, through) and not through < prev[n]:
                return wrong(exercise, f"{L(n)}: you wrote {_num(v)}, the cost through {L(exp)} "
                                       f"({_num(g_exp)} + {_num(c)}), but the row above already "
                                       f"holds a smaller value for {L(n)}. A value is carried down "
                                       "unless the new one is smaller: keep the smaller.")
            if _same(v, c) and g_exp > 0:
                return wrong(exercise, f"{L(n)}: you wrote the cost of the edge {L(exp)}-{L(n)} "
                                       f"alone. The value is the whole path length: the cost of "
                                       f"reaching {L(exp)} plus that edge.")
            if _same(v, prev[n]) and through < prev[n]:
                return wrong(exercise, f"{L(n)}: you carried the old value down, but going through "
                                       f"{L(exp)} is cheaper now; compare with {L(exp)}'s value plus "
                                       f"the edge {L(exp)}-{L(n)}.")
            if v == INF:
                return wrong(exercise, f"{L(n)}: there is an edge {L(exp)}-{L(n)}, so {L(n)} can be "
                                       f"reached through {L(exp)} and has a finite value in this row.")
            return wrong(exercise, f"{L(n)}: the value in this row is the smaller of the value "
                                   f"above and ({L(exp)}'s value + the edge {L(exp)}-{L(n)}); "
                                   f"{_num(v)} is neither.")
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
    space = table.result._space
    L = space.node_label
    exercise = exercise or f"boxed in row {L(r.expanded)}"
    if is_unanswered(answer):
        return not_answered(exercise, "Give the name of the node whose value you box, as a string.")
    if r.boxed is None:
        raise InvalidInputError(f"nothing is boxed in row {L(r.expanded)}: the search stops there")
    n = _match_node(space, answer)
    if n is _MISSING or n not in table.columns:
        return invalid(exercise, f"give one node name, one of {', '.join(map(L, table.columns))}; "
                                 f"got {shown(answer)}")
    ok = {r.boxed, *r.tie_with}
    if n == r.boxed:
        extra = ""
        if r.tie_with:
            extra = (" It ties with another unfinished value; the lecture lets you take either. "
                     "lecturekit takes the one that got its value first.")
        return correct(exercise, "correct: the smallest unfinished value." + extra)
    if n in ok:
        return correct(exercise, "correct: it ties for the smallest unfinished value, and the "
                                 "lecture lets you take either. (lecturekit takes the node whose "
                                 "value was written first, so its table boxes the other one.)")
    if n in r.final:
        return wrong(exercise, f"{L(n)} is already finished (boxed earlier, or expanded in this "
                               "row); box the smallest value among the columns still open.")
    if r.values[n] == INF:
        return wrong(exercise, f"{L(n)} has not been reached yet (∞); it cannot be the smallest.")
    changed_here = [m for m in r.changed if m not in r.final]
    if n in changed_here and any(m not in r.changed and m not in r.final and r.values[m] < r.values[n]
                                 for m in table.columns):
        return wrong(exercise, f"{L(n)} has the smallest of the values written in this row, but a "
                               "value carried down from the row above is smaller still; carried "
                               "values count too.")
    return wrong(exercise, f"{L(n)}'s value is not the smallest among the unfinished columns; "
                           "compare every unfinished value in the row, carried-down ones included.")


# ---------------------------------------------------------------------- A* steps
def _check_step(trace, step, *, need_next: bool):
    if not isinstance(step, (int, np.integer)) or isinstance(step, bool):
        raise InvalidInputError(f"step must be an int, got {shown(step)}")
    last = trace.n_steps - 1 if need_next else trace.n_steps
    if not 0 <= step <= last:
        raise InvalidInputError(f"step {step} is out of range; use 0 to {last} for this trace")
    return int(step)


@checker
def check_next_expansion(result, step, answer, *, exercise: str | None = None):
    """Predict the node expanded next, after ``step`` expansions (step 0: only the start on OPEN).

    For Dijkstra and A*, any node that ties for the smallest f is accepted
    (the lecture: "you can take any one").
    """
    trace = result.trace
    if trace is None:
        raise InvalidInputError("the result has no trace; run the search with trace=True")
    step = _check_step(trace, step, need_next=True)
    space = result._space
    L = space.node_label
    exercise = exercise or f"next expansion after step {step}"
    if is_unanswered(answer):
        return not_answered(exercise, "Give the name of the node expanded next, as a string.")
    n = _match_node(space, answer)
    if n is _MISSING:
        return invalid(exercise, f"give one node name (a string such as {_label(space, result.start)!r}); "
                                 f"{shown(answer)} is not a node of this graph")
    state = trace.state_at(step)
    truth = trace.state_at(step + 1).current
    informed = trace.algorithm not in ("bfs", "dfs", "wavefront")
    open_nodes = state.open_nodes
    best_f = state.open[0].f if informed else None
    ties = [e.node for e in state.open if informed and _same(e.f, best_f)]
    if n == truth:
        extra = " (It ties with another node on OPEN; either may be taken.)" if len(ties) > 1 else ""
        return correct(exercise, "correct." + extra)
    if n in ties:
        return correct(exercise, "correct: it ties for the smallest f on OPEN, and the lecture lets "
                                 "you take either. (lecturekit breaks ties by the larger g, then by "
                                 "which entered OPEN first, so it takes the other one.)")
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
        if _same(e.g, min_g) and not _same(e.f, best_f):
            return wrong(exercise, f"{L(n)} has the smallest g on OPEN (Dijkstra's rule), but A* "
                                   "ranks OPEN by f = g + h: add each node's heuristic.")
        if _same(e.h, min_h) and not _same(e.f, best_f):
            return wrong(exercise, f"{L(n)} has the smallest h on OPEN (greedy best-first), but A* "
                                   "ranks by f = g + h: the cost already travelled counts too.")
    if n in just_reached and len(just_reached) < len(open_nodes):
        best_new = min((entry[m].f for m in just_reached if m in entry), default=None)
        if best_new is not None and _same(e.f, best_new):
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
    trace = result.trace
    if trace is None:
        raise InvalidInputError("the result has no trace; run the search with trace=True")
    step = _check_step(trace, step, need_next=False)
    space = result._space
    L = space.node_label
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
    v = _as_value(answer)
    if v is _MISSING:
        return invalid(exercise, f"give f as one number (an int or a float); got {shown(answer)}")
    g, h = last.g, (last.h or 0.0)
    f = g + h
    if _same(v, f):
        return correct(exercise, f"correct: f({L(node)}) = g + h.")
    parent = last.parent
    c = _edge_cost(space, parent, node) if parent is not None else None
    if _same(v, h) and not _same(g, 0):
        return wrong(exercise, f"you gave h({L(node)}) alone: f = g + h also counts g, the length "
                               f"of the path from the start to {L(node)}.")
    if _same(v, g) and not _same(h, 0):
        return wrong(exercise, f"you gave g({L(node)}) alone, the path length so far; f adds the "
                               f"heuristic h({L(node)}).")
    if c is not None and _same(v, c + h) and not _same(c, g):
        return wrong(exercise, f"you used only the last edge {L(parent)}-{L(node)} as g. g is the "
                               f"whole path length from the start to {L(node)}: add the g of "
                               f"{L(parent)}.")
    for ev in keeps:
        if _same(v, ev.g + h):
            return wrong(exercise, f"that is f through {L(ev.parent)}, but that way is not cheaper, "
                                   f"so {L(node)} is not updated: it keeps its better g and "
                                   "back-pointer.")
    if old is not None and _same(v, old.g + (old.h or 0.0)):
        return wrong(exercise, f"that was f({L(node)}) before it was updated: a cheaper way to "
                               f"{L(node)} was found since, which lowered its g.")
    if c is not None and _same(v, g + c + h):
        return wrong(exercise, f"you counted the edge {L(parent)}-{L(node)} twice; g already "
                               "includes it.")
    return wrong(exercise, f"f({L(node)}) = g + h: g is the length of the best path found so far "
                           f"from the start to {L(node)}, h is its heuristic; {_num(v)} is not "
                           "their sum.")


# ---------------------------------------------------------------------- admissibility
@checker
def check_admissible(graph, goal, answer, heuristic=None, *, start=None,
                     exercise: str = "admissibility"):
    """Check which nodes' heuristic overestimates the true cost to ``goal``.

    The answer is the collection of overestimating nodes (a list, set or
    string of names; empty if the heuristic is admissible), or a bool for
    "is it admissible?".  ``start`` (optional) lets the checker recognise h
    compared with the distance from the start instead of to the goal.
    """
    report = check_heuristic(graph, goal, heuristic)
    L = graph.node_label
    if is_unanswered(answer):
        return not_answered(exercise, "Give the nodes whose h overestimates, e.g. ['X'] "
                                      "(an empty list [] if none does).")
    if isinstance(answer, (bool, np.bool_)):
        if bool(answer) == report.admissible:
            return correct(exercise, "correct." + ("" if report.admissible else
                                                   " Now name the nodes that overestimate."))
        if answer:
            return wrong(exercise, "at least one node's h is larger than its cheapest cost to the "
                                   "goal. Compute the true costs (dijkstra from the goal) and "
                                   "compare node by node.")
        if not report.consistent:
            return wrong(exercise, "no h exceeds its node's cheapest cost to the goal. What you "
                                   "may have seen is h(u) > c(u, v) + h(v) on an edge: that breaks "
                                   "consistency, a stronger property, not admissibility.")
        return wrong(exercise, "no h exceeds its node's cheapest cost to the goal.")
    if isinstance(answer, str) and answer.strip().casefold() in ("", "none", "[]", "{}"):
        items = []
    else:
        items = _sequence_items(list(answer) if isinstance(answer, (set, frozenset)) else answer)
    if items is None:
        return invalid(exercise, "give the overestimating nodes as a list like ['X', 'Y'] "
                                 f"(or [] for none); got {type(answer).__name__}")
    chosen = set()
    for x in items:
        n = _match_node(graph, x)
        if n is _MISSING:
            return invalid(exercise, f"{shown(x)} is not a node of this graph (the nodes are "
                                     f"{', '.join(map(L, graph.nodes))})")
        chosen.add(n)
    over = {n for n, _, _ in report.overestimates}
    if chosen == over:
        if not over:
            return correct(exercise, "correct: no h exceeds the true cost, so h is admissible.")
        return correct(exercise, "correct: these are exactly the nodes whose h overestimates.")
    extra = [n for n in graph.nodes if n in chosen - over]
    if extra:
        n = extra[0]
        bad_edges = [(u, v) for u, v, *_ in report.inconsistent if u == n]
        if bad_edges:
            v = bad_edges[0][1]
            return wrong(exercise, f"h({L(n)}) is not above {L(n)}'s cheapest cost to the goal. "
                                   f"h({L(n)}) > c({L(n)},{L(v)}) + h({L(v)}) along an edge is an "
                                   "inconsistency, which is a different (stronger) property.")
        if start is not None and report.h[n] > dijkstra(graph, start).g.get(n, INF) + 1e-9:
            return wrong(exercise, f"h({L(n)}) is not above the cost from {L(n)} to the goal; maybe "
                                   "you compared it with the distance from the start? h estimates "
                                   "the cost still to go.")
        return wrong(exercise, f"h({L(n)}) does not exceed {L(n)}'s cheapest cost to the goal, so "
                               f"{L(n)} does not overestimate.")
    # something is missing (never named)
    missing = over - chosen
    direct = [m for m in missing if graph.has_edge(m, goal) and report.h[m] <= graph.cost(m, goal)]
    if direct:
        return wrong(exercise, "a node is missing: its h is no more than its direct edge to the "
                               "goal, but the cheapest route to the goal is not always the direct "
                               "edge. Compare each h with the cheapest cost (dijkstra from the goal).")
    count = "a node is" if len(missing) == 1 else f"{len(missing)} nodes are"
    return wrong(exercise, f"{count} missing: compare every node's h with its cheapest cost to the "
                           "goal (dijkstra from the goal gives those costs).")


# ---------------------------------------------------------------------- the wavefront grid
def _brushfire(grid) -> np.ndarray:
    """Numbers spreading outward from the obstacles (obstacles 1): the board's slip (G8)."""
    occ = grid.occupancy
    out = np.where(occ, 1, 0).astype(int)
    q = deque()
    for cell in grid.free_cells:
        r, c = cell
        near = False
        steps = [(-1, 0), (0, 1), (1, 0), (0, -1)]
        if grid.connectivity == 8:
            steps += [(-1, 1), (1, 1), (1, -1), (-1, -1)]
        for dr, dc in steps:
            rr, cc = r + dr, c + dc
            if 0 <= rr < occ.shape[0] and 0 <= cc < occ.shape[1] and occ[rr, cc]:
                near = True
        if near:
            out[cell] = 2
            q.append(cell)
    while q:
        u = q.popleft()
        for v, _ in grid.neighbors_of(u):
            if out[v] == 0:
                out[v] = out[u] + 1
                q.append(v)
    return out


def _grid_answer(grid, answer, exercise: str):
    rows, cols = grid.shape
    form = (f"give the numbers as a {rows}x{cols} list of rows of ints (or a numpy array), like "
            f"[[...], [...]] with {rows} rows of {cols}")
    if isinstance(answer, (str, bytes, Mapping)) or not isinstance(answer, (list, tuple, np.ndarray)) \
            or (isinstance(answer, np.ndarray) and answer.ndim == 0):
        return None, invalid(exercise, form + f"; got {type(answer).__name__}")
    if len(answer) != rows or any(not isinstance(row, (list, tuple, np.ndarray))
                                  or (isinstance(row, np.ndarray) and row.ndim != 1)
                                  or len(row) != cols for row in answer):
        got = (f"{len(answer)} rows" if len(answer) != rows else
               "rows that are not all lists of the same length")
        return None, invalid(exercise, form + f"; yours has {got}")
    out = np.zeros((rows, cols), dtype=int)
    for r, row in enumerate(answer):
        for c, v in enumerate(row):
            val = whole_value(v)
            if val is None:
                return None, invalid(exercise, f"cell ({r}, {c}) holds {shown(v)}; every cell needs "
                                               "a whole number (1 for obstacles, 0 for a cell the "
                                               "wave never reaches)")
            out[r, c] = val
    return out, None


@checker
def check_wavefront(grid, goal, answer, start=None, *, exercise: str = "wavefront numbers"):
    """Check a numbered wavefront grid: obstacles 1, the goal 2, +1 per ring outward from the goal.

    Cells the wave cannot reach are 0.  ``start`` (default ``grid.start``)
    is only used to recognise a wave started at the wrong end.
    """
    goal = grid.require_free(goal, "goal")
    want = wavefront(grid, goal, goal).numbers
    if is_unanswered(answer):
        return not_answered(exercise, "Give the numbered grid as a list of rows.")
    got, fb = _grid_answer(grid, answer, exercise)
    if fb is not None:
        return fb
    if np.array_equal(got, want):
        return correct(exercise, "correct: this is the wavefront numbering.")
    occ = grid.occupancy
    bad_obst = [tuple(map(int, rc)) for rc in zip(*np.nonzero(occ & (got != 1)))]
    if bad_obst:
        return wrong(exercise, f"cell {bad_obst[0]} is an obstacle: in the lecture's numbering "
                               "obstacles are marked 1.")
    if np.array_equal(got, _brushfire(grid)):
        return wrong(exercise, "you numbered outward from the obstacles. That is the brushfire "
                               "algorithm (distance to the nearest obstacle), and it is the slip "
                               "on the board too. The wavefront planner starts its wave at the "
                               "goal.")
    start = grid.start if start is None else grid.require_free(start, "start")
    if start is not None and start != goal and np.array_equal(got, wavefront(grid, start, start).numbers):
        return wrong(exercise, "you started the wave at the start cell. The wavefront planner "
                               "starts it at the goal, so that from any cell the robot can walk "
                               "down the numbers to the goal.")
    other = grid.with_connectivity(12 - grid.connectivity)
    if np.array_equal(got, wavefront(other, goal, goal).numbers):
        if grid.connectivity == 4:
            return wrong(exercise, "you let the wave step diagonally. This grid is 4-connected: a "
                                   "cell's neighbours are only north, east, south and west.")
        return wrong(exercise, "you let the wave step only north, east, south and west. This grid "
                               "is 8-connected: diagonal neighbours are one ring further too.")
    free = ~occ
    reach = free & (want > 0)
    diff = got[reach] - want[reach]
    if diff.size and np.all(diff == diff[0]) and diff[0] != 0:
        return wrong(exercise, "every free cell is off by the same amount: you started the goal at "
                               "a different number. In the lecture's convention obstacles are 1 "
                               "and the goal gets the next number.")
    for (r, c), w in np.ndenumerate(want):
        if got[r, c] == w:
            continue
        cell = (r, c)
        if w == 0:
            return wrong(exercise, f"cell {cell}: the wave can never reach it (it is walled off), "
                                   "so it keeps 0.")
        if cell == goal:
            return wrong(exercise, f"cell {cell} is the goal: the wave starts there, with the "
                                   "number right after the obstacles' 1.")
        if got[r, c] == 0:
            return wrong(exercise, f"cell {cell} is left at 0, but the wave reaches it.")
        return wrong(exercise, f"cell {cell} differs. A cell's number is one more than the "
                               "smallest number among its neighbours (the ring the wave reached "
                               "just before).")
    return wrong(exercise, "some cell differs")  # pragma: no cover


# ---------------------------------------------------------------------- distances
@checker
def check_distance(p, q, answer, metric: str = "manhattan", *, exercise: str | None = None):
    """Check the Manhattan or Euclidean distance between two points ``p`` and ``q`` (integer coordinates).

    The right value comes from the grid heuristics of :class:`~lecturekit.GridMap`.
    Answers within 0.01 of it are accepted (so 3.61 for √13).
    """
    from lecturekit.grids import GridMap

    if metric not in ("manhattan", "euclidean"):
        raise InvalidInputError(f"metric must be 'manhattan' or 'euclidean', got {shown(metric)}")
    exercise = exercise or f"{metric} distance"
    (pr, pc), (qr, qc) = (int(p[0]), int(p[1])), (int(q[0]), int(q[1]))
    lo_r, lo_c = min(pr, qr), min(pc, qc)
    rows, cols = abs(pr - qr) + 1, abs(pc - qc) + 1
    grid = GridMap(np.zeros((rows, cols), dtype=bool))

    def dist(kind):
        h = grid.heuristic_function((qr - lo_r, qc - lo_c), kind)
        return float(h(grid.index((pr - lo_r, pc - lo_c))))

    if is_unanswered(answer):
        return not_answered(exercise, "Give the distance as a number.")
    v = _as_value(answer)
    if v is _MISSING or math.isinf(v):
        return invalid(exercise, f"give the distance as one number (an int or a float); got {shown(answer)}")
    want = dist(metric)
    tol = 0.01
    if abs(v - want) <= tol:
        return correct(exercise, "correct.")
    man, euc, cheb = dist("manhattan"), dist("euclidean"), dist("chebyshev")
    if metric == "manhattan" and abs(v - euc) <= tol:
        return wrong(exercise, "that is the straight-line (Euclidean) distance. The Manhattan "
                               "distance follows the grid: add the steps along each axis.")
    if metric == "euclidean" and abs(v - man) <= tol:
        return wrong(exercise, "that is the Manhattan distance (the steps along each axis added). "
                               "The Euclidean distance is the straight line: the square root of "
                               "the sum of the squared differences.")
    if metric == "euclidean" and abs(v - euc ** 2) <= tol:
        return wrong(exercise, "you forgot the square root: that is the squared distance.")
    if abs(v - cheb) <= tol and cheb != want:
        return wrong(exercise, "that is the larger of the two coordinate differences (the "
                               "Chebyshev distance); the "
                               + ("Manhattan distance adds both." if metric == "manhattan"
                                  else "Euclidean distance combines both by Pythagoras."))
    if v < 0:
        return wrong(exercise, "a distance is never negative: use the absolute differences.")
    return wrong(exercise, "not this value; "
                 + ("add |p1 - q1| and |p2 - q2|." if metric == "manhattan"
                    else "take √((p1 - q1)² + (p2 - q2)²)."))

