"""Drawing graphs, grids and search states with matplotlib: the old home, kept for one release.

The drawings live in :mod:`lecturekit.plotting.graph`, :mod:`~lecturekit.plotting.grid`,
:mod:`~lecturekit.plotting.replan` and :mod:`~lecturekit.plotting.style`;
``from lecturekit.plotting.search import draw_grid`` still works, new code
imports from :mod:`lecturekit.plotting`.

Nothing here searches: every function draws what it is given — a graph or a
grid, and optionally a :class:`~lecturekit.search.trace.SearchState` replayed
from a trace, a path, wavefront numbers.  Every function takes ``ax=None``
(a new pyplot figure is made only when no axes are given), returns the
artists it made, and never calls ``plt.show()``.

Node status
-----------
Each node (or grid cell) is in one of five states.  They differ in colour
(the Okabe–Ito palette, safe for the common colour-vision deficiencies), in
lightness (so they survive greyscale printing) **and** in shape or outline,
so no student has to rely on colour alone:

==========  ================  ==============================================
status      colour            graph marker / grid overlay
==========  ================  ==============================================
unvisited   white             circle, thin grey outline
open        orange            square, thick dashed outline
closed      light sky blue    circle, solid outline
current     vermillion        hexagon, very thick outline (grid: hexagon)
path        bluish green      diamond, thick outline (grid: a line along it)
==========  ================  ==============================================

The returned :class:`GraphArtists` / :class:`GridArtists` keep a dict from
node to artist and an ``update(state, path)`` method that restyles only the
artists whose status changed, so a widget recolours a drawing without
redrawing the world.

Examples
--------
>>> from matplotlib.figure import Figure
>>> from lecturekit import examples
>>> from lecturekit.search import dijkstra
>>> ex = examples.dijkstra_af()
>>> r = dijkstra(ex.graph, "A", "F", trace=True)
>>> ax = Figure().add_subplot()
>>> art = draw_graph(ex.graph, ax=ax, state=r.trace.state_at(2))
>>> art.status["A"], art.status["C"], art.status["D"], art.status["F"]
('closed', 'current', 'open', 'unvisited')
>>> art.update(r.trace.state_at(6), path=r.path)["F"]
'path'

Its rooms: :mod:`~lecturekit.plotting.style` (statuses, styles, the legend),
:mod:`~lecturekit.plotting.graph`, :mod:`~lecturekit.plotting.grid` and
:mod:`~lecturekit.plotting.replan`; this module gathers them.
"""

from __future__ import annotations

from lecturekit.plotting.graph import GraphArtists, draw_graph, graph_layout
from lecturekit.plotting.grid import GridArtists, draw_grid, grid_rgba
from lecturekit.plotting.replan import REPLAN_COLORS, ReplanArtists, draw_replan, replan_flags, replan_values
from lecturekit.plotting.style import (
    GRID_COLORS,
    MAX_NUMBERED_CELLS,
    STATUS_STYLE,
    STATUSES,
    node_status,
    status_legend,
    statuses_for,
)

__all__ = [
    "STATUSES", "STATUS_STYLE", "GRID_COLORS", "node_status", "statuses_for",
    "draw_graph", "GraphArtists", "draw_grid", "GridArtists", "grid_rgba",
    "status_legend", "graph_layout", "MAX_NUMBERED_CELLS", "draw_replan", "ReplanArtists",
    "REPLAN_COLORS", "replan_flags", "replan_values",
]
