"""The lecture's search algorithms, each written once.

=================  ============================================================
``bfs``, ``dfs``   uninformed search (one loop; FIFO or LIFO frontier)
``wavefront``      the wavefront planner on a grid (BFS from the goal)
``dijkstra``       cheapest path, f = g (the best-first core with h = 0)
``dijkstra_table`` the lecture's table method, built from Dijkstra's trace
``astar``          f = g + h (the same best-first core)
``check_heuristic`` which nodes overestimate, which edges are inconsistent
``Trace``          a search's recorded steps; ``trace.replay()`` is a :class:`Replay`
                   cursor (``goto(k)``, ``next()``, ``prev()``) for steppers
``DStar``          Stentz's D* (1994): replanning as arc costs change
``DStarLite``      Koenig & Likhachev's D* Lite (2002)
``Algorithm``      the algorithms' names, one enum (``Algorithm.ASTAR == "astar"``)
=================  ============================================================
"""

from lecturekit.search.algorithms import Algorithm
from lecturekit.search.astar import HeuristicReport, HeuristicWarning, astar, check_heuristic
from lecturekit.search.dijkstra import DijkstraTable, dijkstra, dijkstra_table
from lecturekit.search.replan import DStar, DStarLite, ReplanTrace
from lecturekit.search.result import SearchResult
from lecturekit.search.trace import Event, Replay, SearchState, Trace
from lecturekit.search.uninformed import bfs, dfs, wavefront

__all__ = [
    "bfs", "dfs", "wavefront", "dijkstra", "dijkstra_table", "DijkstraTable", "astar",
    "check_heuristic", "HeuristicReport", "HeuristicWarning", "SearchResult", "Trace",
    "SearchState", "Event", "Replay", "DStar", "DStarLite", "ReplanTrace", "Algorithm",
]
