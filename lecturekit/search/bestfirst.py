"""The one best-first search that Dijkstra and A* share.

Dijkstra is this search with h = 0 (f = g); A* is it with a heuristic
(f = g + h).  Written once, so a fix here fixes both.

OPEN is a binary heap of entries ``(f, -g, n, node)``: the smallest f comes out
first; among equal f the **larger g** (the deeper node, nearer the goal),
then the one inserted first (``n`` counts insertions).  Nodes themselves are
never compared.  When a node's g improves, a new entry is pushed and the old
one is left in the heap and skipped when popped ("lazy deletion": cheaper than
searching the heap for it).  The goal is tested when it is *popped*, not when
it is first seen: only then is its g final.

**A better way** to a node is one whose g is lower by more than rounding:
``g_new < g_old * BETTER`` with ``BETTER = 1 - 1e-9``.  Two sums of 1 and √2
that are equal on paper (right-then-diagonal, diagonal-then-right) can differ
in their last bit; taking that for an improvement would "update" a node to
the same g, or reopen a closed node under a consistent heuristic, and tell a
student something false.  So a new g within a relative 1e-9 of the old one
is a *keep*, in the search, its trace and every table alike.  (The price: a
path may cost up to a relative 1e-9 more than the true optimum.)
"""

from __future__ import annotations

import math
from heapq import heappop, heappush
from itertools import count

INF = math.inf
BETTER = 1 - 1e-9  # g_new is an improvement when g_new < g_old * BETTER (see above)


def best_first(table, start, goal, h=None, trace=None):
    """Search from ``start`` until ``goal`` is expanded (or OPEN is empty).

    ``table`` is the space's :class:`~lecturekit.graphs.MoveTable`,
    ``start``/``goal`` its numbers and ``h`` a function of one (``None``: h = 0,
    Dijkstra); ``goal=None`` expands everything reachable.  Returns
    ``(found, g, parent, expanded)``.
    """
    kind, moves = table.kind, table.moves
    push, pop = heappush, heappop  # (local names are found faster in the loop)
    g = {start: 0.0}
    parent = {start: None}
    closed: set = set()
    expanded: list = []
    tie = count()
    h_start = h(start) if h else 0.0
    open_heap = [(h_start, -0.0, next(tie), start)]
    emit = None
    if trace is not None:
        emit = trace.emitter()
        trace.attach(g=g, parent=parent, closed=closed, expanded=expanded, open_heap=open_heap)
        emit(("push", start, 0.0, h_start, None, None))
    found = False

    while open_heap:
        _, neg_g, _, u = pop(open_heap)
        g_u = g[u]
        if -neg_g > g_u:  # superseded by a cheaper entry pushed later
            if emit:
                emit(("stale", u, -neg_g, None, None, g_u))
            continue
        closed.add(u)
        expanded.append(u)
        out = moves[kind[u]]  # u's moves: to u + d, at this cost (see MoveTable)
        if emit:  # (with the moves it looks at: those that improve nothing are keeps)
            emit(("expand", u, g_u, h(u) if h else 0.0, parent[u], None,
                  () if u == goal else out))
        if u == goal:
            found = True
            break
        for d, cost in out:
            v = u + d
            g_new = g_u + cost
            g_old = g.get(v, INF)
            if g_new < g_old * BETTER:  # a better way to v: record it, (re)insert v in OPEN
                g[v] = g_new
                parent[v] = u
                h_v = h(v) if h else 0.0
                push(open_heap, (g_new + h_v, -g_new, next(tie), v))
                if v in closed:  # only with an inconsistent heuristic: reopen v
                    closed.discard(v)
                    if emit:
                        emit(("reopen", v, g_new, h_v, u, g_old))
                elif emit:
                    emit(("push" if g_old == INF else "update", v, g_new, h_v, u, g_old))

    if emit:
        emit(("done", goal if found else None, g[goal] if found else None, None, None, None))
    return found, g, parent, expanded
