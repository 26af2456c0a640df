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


def best_first(query, rec=None):
    """Search from ``query.start`` until ``query.goal`` is expanded (or OPEN is empty).

    ``query`` is the search's :class:`~lecturekit.search.result.Query` (its
    start and goal are numbers of the space's move table, ``query.h`` the
    heuristic; h = 0 is Dijkstra); ``goal=None`` expands everything
    reachable.  ``rec`` is a :class:`~lecturekit.search.trace.Recorder`, told
    each step.  Returns ``(found, g, parent, expanded)``.
    """
    start, goal, h = query.start, query.goal, query.h
    table = query.table  # the moves out of number u: table.moves[table.kind[u]] (see MoveTable)
    g = {start: 0.0}
    parent = {start: None}
    closed = set()
    expanded = []
    tie = count()  # insertion order, the last tie-break
    open_heap = [(h(start), -0.0, next(tie), start)]  # (f, -g, insertion, node)
    if rec:
        rec.watch(g=g, parent=parent, closed=closed, expanded=expanded, open_heap=open_heap)
        rec.push(start, 0.0, h(start))
    found = False

    while open_heap:
        _, neg_g, _, u = heappop(open_heap)
        g_u = g[u]
        if -neg_g > g_u:  # an old entry: u was pushed again since, with a smaller g
            if rec:
                rec.skip(u, -neg_g, g_u)
            continue
        closed.add(u)
        expanded.append(u)
        if u == goal:  # the goal is tested when it is expanded: only then is its g final
            if rec:
                rec.expand(u)
            found = True
            break
        moves = table.moves[table.kind[u]]
        if rec:
            rec.expand(u, moves)
        for d, cost in moves:
            v = u + d  # (a move is an offset from u's number: see MoveTable)
            g_new = g_u + cost
            g_old = g.get(v, INF)
            if g_new < g_old * BETTER:  # a better way to v: record it, (re)insert v in OPEN
                g[v] = g_new
                parent[v] = u
                heappush(open_heap, (g_new + h(v), -g_new, next(tie), v))
                if v in closed:  # only with an inconsistent heuristic: reopen v
                    closed.discard(v)
                    if rec:
                        rec.reopen(v, g_new, h(v), u, g_old)
                elif rec:
                    if g_old == INF:  # the first way to v
                        rec.push(v, g_new, h(v), u)
                    else:
                        rec.update(v, g_new, h(v), u, g_old)

    if rec:
        rec.done(goal if found else None, g[goal] if found else None)
    return found, g, parent, expanded
