"""Reading a path off a replanner's values: D*'s back-pointers, D* Lite's g."""

from __future__ import annotations

import math
from collections.abc import Callable

__all__ = ["follow_pointers", "descend", "path_maps", "path_cost"]

INF = math.inf


def follow_pointers(b: dict, start, goal, h: dict, limit: int) -> list:
    """D*: the path from ``start`` along back-pointers; ``[]`` if it does not reach ``goal``."""
    if h.get(start, INF) == INF:
        return []
    path = [start]
    seen = {start}
    while path[-1] != goal:
        nxt = b.get(path[-1])
        if nxt is None or nxt in seen or len(path) > limit:
            return []
        seen.add(nxt)
        path.append(nxt)
    return path


def descend(succ: Callable, g: dict, start, goal, limit: int,
             known: dict | None = None) -> tuple[list, float]:
    """D* Lite: from ``start`` step to the successor minimising c + g (first on ties).

    The robot's own g may still be ∞ (the optimised D* Lite stops once
    rhs(s_start) <= g(s_start)); its successors' g values are what count.
    Returns the path and its cost (the sum of the steps' c); ``([], inf)`` if
    no successor has a finite c + g.

    ``known`` (a planner's, kept between calls) maps nodes to the step
    ``(next, c)`` worked out for them before and still right: the planner
    drops a node's step when the g of one of its successors or the cost of
    one of its moves changes.  Those steps are taken as they are, and the ones
    worked out here are added to it.
    """
    path = [start]
    cost = 0.0
    s = start
    while s != goal:
        step = known.get(s) if known is not None else None
        if step is None:
            best, nxt, c_best = INF, None, INF
            for v, c in succ(s):
                value = c + g.get(v, INF)
                if value < best:
                    best, nxt, c_best = value, v, c
            if nxt is None:
                return [], INF
            step = (nxt, c_best)
            if known is not None:
                known[s] = step
        if len(path) > limit:
            return [], INF
        s, c = step
        path.append(s)
        cost += c
    return path, cost


def path_maps(path: list, to_goal: dict) -> tuple[dict, dict]:
    """A replanner's result maps: each path node's next node and its cost to the goal."""
    nxt = dict(zip(path, path[1:]))
    if path:
        nxt[path[-1]] = None
    return nxt, {n: to_goal.get(n, INF) for n in path}


def path_cost(succ: Callable, path: list) -> float:
    total = 0.0
    for a, b in zip(path, path[1:]):
        total += next((c for v, c in succ(a) if v == b), INF)
    return total if path else INF
