"""Uninformed (blind) search: BFS, DFS and the wavefront planner.

BFS and DFS are one search that differ only in which end of the frontier
they take the next node from: the oldest (first in, first out — BFS, a wave
spreading evenly) or the newest (last in, first out — DFS, one branch as
deep as it goes).  Neither looks at edge costs to decide; BFS finds the path
with the fewest edges, DFS just *a* path.

Neighbour order: the graph's (insertion order; for a grid N, E, S, W, then
NE, SE, SW, NW).  DFS pushes neighbours in reverse so that it *explores* them
in that same order.  The goal is tested when a node is expanded.

An edge of cost ``math.inf`` is a **blocked** edge (how a replanner, or
``set_cost(u, v, math.inf)``, closes one): BFS and DFS treat it as absent and
never cross it.  Other costs are not looked at while searching; the result's
``cost`` adds them up along the path found.
"""

from __future__ import annotations

from collections import deque
from dataclasses import replace

import numpy as np

from lecturekit.errors import InvalidInputError
from lecturekit.search.result import WavefrontResult, ask, tree_sums
from lecturekit.search.trace import Trace

__all__ = ["bfs", "dfs", "wavefront"]


def uninformed(query, lifo: bool, rec=None):
    """The shared loop of BFS (``lifo=False``) and DFS (``lifo=True``).

    ``query`` is the search's :class:`~lecturekit.search.result.Query` (start
    and goal are numbers of the space's move table), ``rec`` a
    :class:`~lecturekit.search.trace.Recorder`.  Returns ``(found, parent,
    expanded)``.  The search needs only the back-pointers; a node's cost and
    depth along the tree follow from them (:func:`tree_sums`, and the trace
    works them out the same way), so it keeps neither.
    """
    start, goal = query.start, query.goal
    table = query.table  # the moves out of number u: table.moves[table.kind[u]] (see MoveTable)
    frontier = deque([start])
    take = frontier.pop if lifo else frontier.popleft  # DFS: the newest; BFS: the oldest
    parent = {start: None}
    expanded = []
    closed = set() if lifo else expanded  # (BFS expands a node once: its expanded list is CLOSED)
    # BFS never puts a node on the frontier twice (a node with a parent has been
    # seen); DFS puts a waiting node on again (the newer entry, deeper in the
    # branch, is the one it will take), so it skips only the closed ones
    seen = closed if lifo else parent
    if rec:
        rec.watch(parent=parent, closed=closed, expanded=expanded, frontier=frontier)
        rec.push(start)
    found = False

    while frontier:
        u = take()
        if lifo:
            if u in closed:  # DFS: an older entry of a node already expanded
                if rec:
                    rec.skip(u)
                continue
            closed.add(u)
        expanded.append(u)
        if u == goal:  # the goal is tested when it is expanded
            if rec:
                rec.expand(u)
            found = True
            break
        moves = table.moves[table.kind[u]]  # (the costs are not used)
        if lifo:
            moves = moves[::-1]  # so that the first neighbour ends on top of the stack
        if rec:
            rec.expand(u, moves)
        for d, _ in moves:
            v = u + d  # (a move is an offset from u's number: see MoveTable)
            if v in seen:
                continue
            parent[v] = u
            frontier.append(v)
            if rec:
                rec.push(v, parent=u)

    if rec:
        rec.done(goal if found else None)
    return found, parent, expanded


def _run(name: str, space, start, goal, lifo: bool, trace: bool):
    query = ask(name, space, start, goal, trace, costs="sums")
    found, parent, expanded = uninformed(query, lifo, query.trace)
    return query.result(found, parent, expanded)


def bfs(space, start, goal=None, *, trace: bool = False):
    """Breadth-first search: the path with the fewest edges.

    Parameters
    ----------
    space : Graph or GridMap
        An edge of cost ``math.inf`` is blocked: BFS never crosses it.
    start, goal : node
        ``goal=None`` visits everything reachable.
    trace : bool
        Record every step (see :mod:`lecturekit.search.trace`).

    Examples
    --------
    >>> from lecturekit import Graph
    >>> g = Graph.from_edges([("A", "B"), ("A", "C"), ("B", "D"), ("C", "D"), ("D", "E")])
    >>> r = bfs(g, "A", "E")
    >>> r.path, r.expanded
    (['A', 'B', 'D', 'E'], ['A', 'B', 'C', 'D', 'E'])
    """
    return _run("bfs", space, start, goal, False, trace)


def dfs(space, start, goal=None, *, trace: bool = False):
    """Depth-first search: follow the first neighbour as deep as it goes, then back up.

    Finds *a* path, not the shortest.  An edge of cost ``math.inf`` is
    blocked: DFS never crosses it.

    >>> from lecturekit import Graph
    >>> g = Graph.from_edges([("A", "B"), ("A", "C"), ("B", "D"), ("C", "D"), ("D", "E")])
    >>> dfs(g, "A", "E").expanded
    ['A', 'B', 'D', 'C', 'E']
    """
    return _run("dfs", space, start, goal, True, trace)


def wavefront(grid, start, goal, *, trace: bool = False):
    """The wavefront planner: number the grid from the goal, then walk downhill.

    Obstacles are 1, the goal 2, and the numbers 3, 4, ... spread outward from
    the goal one ring at a time (4- or 8-connected, as the grid is) — BFS from
    the goal, with each cell's number = 2 + its BFS depth.  Free cells the wave
    never reaches stay 0.  From the start, the path steps each time to a
    neighbour whose number is one less (the first in neighbour order) until it
    reaches 2.

    Returns a :class:`~lecturekit.search.result.SearchResult` whose
    ``numbers`` attribute is the numbered grid (numpy int array).  Its trace is
    the BFS from the goal.

    >>> from lecturekit import GridMap
    >>> grid = GridMap.from_text('''
    ... S.#
    ... ..#
    ... ..G''')
    >>> r = wavefront(grid, grid.start, grid.goal)
    >>> print(r.numbers)
    [[6 5 1]
     [5 4 1]
     [4 3 2]]
    >>> r.path
    [(0, 0), (0, 1), (1, 1), (2, 1), (2, 2)]
    """
    from lecturekit.grids import GridMap

    if not isinstance(grid, GridMap):
        raise InvalidInputError(
            f"wavefront numbers the cells of a GridMap, got {type(grid).__name__}; "
            "use bfs for a Graph"
        )
    query = ask("wavefront", grid, start, goal, trace, costs="none")
    s, t = query.start, query.goal
    # the wave is a BFS from the goal (with no goal of its own: it numbers everything)
    wave = replace(query, start=t, goal=None, start_node=query.goal_node, goal_node=None,
                   trace=None if query.trace is None else Trace(
                       "wavefront", grid.node, grid.node_label, query.goal_node, None))
    _, parent, expanded = uninformed(wave, False, wave.trace)
    depth = tree_sums(parent, lambda u, v: 1, zero=0)
    numbers = np.where(grid.occupancy, 1, 0).astype(int)
    for i, d in depth.items():
        numbers[grid.node(i)] = d + 2
    # walk downhill from the start: each step to a neighbour one ring nearer the goal
    found = s in depth
    path = [s] if found else []
    back = {s: None}
    while found and path[-1] != t:
        here = path[-1]
        nxt = next(here + d for d, _ in query.moves(here) if depth.get(here + d) == depth[here] - 1)
        back[nxt] = here
        path.append(nxt)
    return WavefrontResult(replace(query, trace=wave.trace), path, expanded, back, numbers)
