"""Replanning while the map changes: D* (Stentz 1994) and D* Lite (Koenig & Likhachev 2002).

A robot plans a path to the goal, starts to drive, and its sensors find that
some arc costs are not what the map said (a cell is blocked, or a blocked one
is free).  Both planners search **backwards, from the goal**, so every value
they keep is a cost *to the goal*; when costs change they repair only the part
of that search the change touches and read the new path off from the robot's
node.

``DStar``
    Stentz's D*.  ``h(X)`` is the cost from X to the goal ("not a heuristic"),
    ``b(X)`` the back-pointer (the next node towards the goal), ``t(X)`` the
    tag NEW, OPEN or CLOSED.  OPEN is sorted by ``k(X) = min(h_old, h_new)``:
    a state with ``k < h`` is a RAISE state (its cost went up), one with
    ``k = h`` a LOWER state.  PROCESS-STATE (:meth:`DStar.process_state`)
    and MODIFY-COST (:meth:`DStar.modify_cost`) are the paper's two
    functions.  This is the basic, unfocussed D*: the first plan is a
    Dijkstra sweep from the goal until the robot's node is CLOSED.
``DStarLite``
    Koenig & Likhachev's D* Lite, the optimised version of their Figure 4:
    ``g`` and ``rhs`` (the one-step look-ahead ``min c(s, s') + g(s')``), the
    queue ``U`` of locally inconsistent nodes keyed by
    ``[min(g, rhs) + h(s_start, s) + km; min(g, rhs)]``, and ``km`` for the
    moving robot (:meth:`DStarLite.calculate_key`,
    :meth:`DStarLite.update_vertex`, :meth:`DStarLite.compute_shortest_path`).

Both take a :class:`~lecturekit.GridMap` or a :class:`~lecturekit.Graph`
and work on their own copy of it (``planner.map``), so the caller's map never
changes.  On a grid, :meth:`set_blocked` / :meth:`set_free` change cells (and
with them the cost of every move into, out of, or diagonally past them); on a
graph, :meth:`change_cost` changes one edge (``math.inf`` blocks it).
Edge costs must be positive, as both papers assume (``inf`` is allowed).

Notation: ``c(X, Y)`` here is the cost of **moving from X to Y**.  (Stentz
writes ``c(X, Y)`` for the arc from Y to X; the code names its arguments in
travel order so directed graphs come out right.)

Ties: D*'s OPEN pops the smallest k, equal keys first-in first-out.  D* Lite
compares keys lexicographically ``[k1; k2]`` as the paper does (the second
component is part of the algorithm, so the package's usual "larger g first"
rule does not apply), then first-in first-out.  Keys are rounded to 9
decimals, so sums of √2 that are equal on paper are equal here too.  Path
extraction: D* follows back-pointers; D* Lite steps from the robot to the
successor minimising ``c + g``, the first in neighbour order on ties
(a grid's order is N, E, S, W, NE, SE, SW, NW).

The package's rooms: :mod:`~lecturekit.search.replan.frame` (what both share),
:mod:`~lecturekit.search.replan.dstar`, :mod:`~lecturekit.search.replan.dstar_lite`,
:mod:`~lecturekit.search.replan.trace` (their recorder, one replay per planner),
:mod:`~lecturekit.search.replan.states` and :mod:`~lecturekit.search.replan.paths`.

Examples
--------
>>> from lecturekit import GridMap
>>> grid = GridMap.from_text('''
... S...
... ....
... ...G''')
>>> planner = DStarLite(grid, grid.start, grid.goal)
>>> planner.plan().cost
5.0
>>> planner.move_to((0, 1))
>>> planner.set_blocked([(1, 1), (1, 2)])
[(1, 1), (1, 2)]
>>> r = planner.replan()
>>> print(planner.map.to_text(r.path))
S***
.##*
...G
>>> r.cost, r.expansions < len(planner.map)
(4.0, True)
"""

from lecturekit.search.replan.dstar import DSTAR_EVENTS, DStar
from lecturekit.search.replan.dstar_lite import DSTAR_LITE_EVENTS, DStarLite
from lecturekit.search.replan.frame import Replanner
from lecturekit.search.replan.states import (
    CLOSED,
    NEW,
    OPEN,
    DStarLiteState,
    DStarState,
    ReplanState,
)
from lecturekit.search.replan.trace import DStarLiteTrace, DStarTrace, ReplanTrace

__all__ = [
    "DStar", "DStarLite", "Replanner", "ReplanTrace", "DStarTrace", "DStarLiteTrace",
    "ReplanState", "DStarState", "DStarLiteState", "NEW", "OPEN", "CLOSED",
    "DSTAR_EVENTS", "DSTAR_LITE_EVENTS",
]
