"""Drawing graphs, grids and search states with matplotlib.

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
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from matplotlib.colors import to_rgba
from matplotlib.lines import Line2D
from matplotlib.markers import MarkerStyle
from matplotlib.patches import Patch
from matplotlib.patheffects import withStroke

from lecturekit._validate import boolean, choice, integer, is_real, items, shown
from lecturekit.errors import InvalidInputError

__all__ = [
    "STATUSES", "STATUS_STYLE", "GRID_COLORS", "node_status", "statuses_for",
    "draw_graph", "GraphArtists", "draw_grid", "GridArtists", "grid_rgba",
    "status_legend", "graph_layout", "MAX_NUMBERED_CELLS", "draw_replan", "ReplanArtists",
    "REPLAN_COLORS", "replan_flags", "replan_values",
]

#: The node states, from "nothing known" to "on the answer".
STATUSES = ("unvisited", "open", "closed", "current", "path")

#: How a graph node of each status is drawn (colour-blind and greyscale safe).
STATUS_STYLE: dict[str, dict[str, Any]] = {
    "unvisited": dict(face="#FFFFFF", edge="#707070", marker="o", linestyle="solid",
                      linewidth=1.0, size=520, text="#000000", label="unvisited"),
    "open": dict(face="#E69F00", edge="#000000", marker="s", linestyle="dashed",
                 linewidth=2.0, size=470, text="#000000", label="OPEN (frontier)"),
    "closed": dict(face="#A9DAF4", edge="#0072B2", marker="o", linestyle="solid",
                   linewidth=1.8, size=520, text="#000000", label="CLOSED (expanded)"),
    "current": dict(face="#D55E00", edge="#000000", marker="h", linestyle="solid",
                    linewidth=3.2, size=720, text="#FFFFFF", label="current (just expanded)"),
    "path": dict(face="#009E73", edge="#000000", marker="D", linestyle="solid",
                 linewidth=2.2, size=500, text="#FFFFFF", label="path"),
}

#: Cell colours of a grid drawing; lightness falls from free to wall, so the
#: states stay apart in greyscale too.
GRID_COLORS: dict[str, str] = {
    "free": "#FFFFFF", "unvisited": "#FFFFFF", "closed": "#A9DAF4", "open": "#E69F00",
    "current": "#D55E00", "path": "#009E73", "wall": "#303030",
}

#: Grids with more cells than this get no numbers written in their cells.
MAX_NUMBERED_CELLS = 400

_EDGE_STYLE = {
    "plain": dict(color="#9A9A9A", linewidth=1.2, zorder=1),
    "tree": dict(color="#303030", linewidth=2.0, zorder=2),
    "path": dict(color="#009E73", linewidth=4.5, zorder=3),
}


# ---------------------------------------------------------------------- checks at the door
def _check_axes(name: str, ax: Any, required: bool = False) -> Any:
    """``ax`` if it is a matplotlib Axes (or None when not ``required``), else an error."""
    from matplotlib.axes import Axes

    if ax is None and not required:
        return None
    if not isinstance(ax, Axes):
        default = "" if required else " (or None for a new figure)"
        raise InvalidInputError(
            f"{name} must be a matplotlib Axes{default}, got {shown(ax)}; "
            "pass e.g. the ax of fig, ax = plt.subplots()"
        )
    return ax


def _check_search_state(state: Any) -> Any:
    """``state`` if it is None or a :class:`~lecturekit.search.trace.SearchState`."""
    from lecturekit.search.trace import SearchState

    if state is not None and not isinstance(state, SearchState):
        raise InvalidInputError(
            f"state must be a SearchState (or None), got {shown(state)}; take it from "
            "result.trace.state_at(step) of a search run with trace=True"
        )
    return state


def _check_replan_state(state: Any, grid: Any = None) -> Any:
    """``state`` if it is a ReplanState (of a planner on ``grid``'s shape), else an error."""
    from lecturekit.search.replan import ReplanState

    if not isinstance(state, ReplanState):
        raise InvalidInputError(
            f"state must be a ReplanState, got {shown(state)}; take it from "
            "planner.trace.state_at(step) or planner.state() of a DStar or DStarLite planner"
        )
    if grid is not None and state.shape != grid.shape:
        where = "a Graph" if state.shape is None else f"a {state.shape[0]}x{state.shape[1]} grid"
        raise InvalidInputError(
            f"state comes from a planner on {where}, but this drawing is of a "
            f"{grid.shape[0]}x{grid.shape[1]} grid; draw the grid the planner searched"
        )
    return state


def _node_list(name: str, nodes: Any) -> list:
    """``nodes`` (None: none) as a list of hashable nodes, else an error."""
    if nodes is None:
        return []
    nodes = items(name, nodes, "give a list of nodes, e.g. result.path")
    for n in nodes:
        try:
            hash(n)
        except TypeError:
            raise InvalidInputError(
                f"{name} holds {shown(n)}, which cannot be a node (it is unhashable); give node "
                "names or (row, col) tuples"
            ) from None
    return nodes


def _graph_path(graph: Any, path: Any) -> list:
    """``path`` checked as nodes of ``graph``."""
    return [graph.require_node(n, "path node") for n in _node_list("path", path)]


def _cells(grid: Any, name: str, cells: Any) -> list:
    """``cells`` checked as (row, col) cells of ``grid`` (free or not)."""
    return [grid.require_cell(c, f"{name}: cell") for c in _node_list(name, cells)]


def _state_cells(grid: Any, name: str, cells: Any) -> None:
    """Refuse a state whose cells are not cells of ``grid`` (a state of another search)."""
    cells = list(cells)
    if not cells:
        return
    try:  # the usual case, all at once: (row, col) pairs of ints on the grid
        arr = np.array(cells)
        ok = (arr.ndim == 2 and arr.shape[1] == 2 and arr.dtype.kind in "iu"
              and bool((arr >= 0).all()) and bool((arr < np.array(grid.shape)).all()))
    except (TypeError, ValueError, OverflowError):
        ok = False
    if not ok:
        for c in cells:
            if not grid.in_bounds(c):
                rows, cols = grid.shape
                raise InvalidInputError(
                    f"the state's {name} holds {shown(c)}, which is not a cell of this "
                    f"{rows}x{cols} grid; draw the state of a search on this grid"
                )


# ---------------------------------------------------------------------- status
def node_status(state, node, path: Iterable = ()) -> str:
    """The status of ``node`` in a replayed search state (see the module table).

    ``state=None`` means before the search: every node is ``"unvisited"``.
    Precedence: path, current, open, closed, unvisited.

    >>> from lecturekit import examples
    >>> from lecturekit.search import dijkstra
    >>> t = dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True).trace
    >>> [node_status(t.state_at(1), n) for n in "ABCD"]
    ['current', 'open', 'open', 'unvisited']
    """
    return statuses_for([node], state, path)[node]


def statuses_for(nodes: Iterable, state, path: Iterable = ()) -> dict:
    """:func:`node_status` for many nodes at once: ``{node: status}``."""
    nodes = _node_list("nodes", nodes)
    state = _check_search_state(state)
    path = _node_list("path", path)
    out = dict.fromkeys(nodes, "unvisited")
    if state is not None:
        for n in state.closed:
            if n in out:
                out[n] = "closed"
        for e in state.open:
            if e.node in out:
                out[e.node] = "open"
        if state.current in out:
            out[state.current] = "current"
    for n in path or ():
        if n in out:
            out[n] = "path"
    return out


def _fmt(x) -> str:
    if x is None:
        return "–"
    if x == math.inf:
        return "∞"
    x = float(x)
    return f"{x:g}" if x.is_integer() else f"{x:.3g}"


def _marker_path(marker: str):
    ms = MarkerStyle(marker)
    return ms.get_path().transformed(ms.get_transform())


_MARKER_PATHS: dict[str, Any] = {}


def _style_node(coll, text, status: str) -> None:
    st = STATUS_STYLE[status]
    if st["marker"] not in _MARKER_PATHS:
        _MARKER_PATHS[st["marker"]] = _marker_path(st["marker"])
    coll.set_paths([_MARKER_PATHS[st["marker"]]])
    coll.set_sizes([st["size"]])
    coll.set_facecolor(st["face"])
    coll.set_edgecolor(st["edge"])
    coll.set_linewidth(st["linewidth"])
    coll.set_linestyle(st["linestyle"])
    if text is not None:
        text.set_color(st["text"])


# ---------------------------------------------------------------------- graphs
def graph_layout(graph, seed: int = 1) -> dict:
    """Drawing positions: the graph's own, else a seeded networkx spring layout.

    Nodes without a position are placed by the spring layout with the known
    ones held fixed, so the picture is the same on every run.  ``seed`` is a
    whole number from 0 to 2**32 - 1.
    """
    _check_graph("graph_layout", graph)
    seed = integer("seed", seed, "give a whole number, e.g. 1", minimum=0, maximum=2**32 - 1)
    pos = {n: tuple(map(float, p)) for n, p in graph.positions.items() if n in graph}
    missing = [n for n in graph.nodes if n not in pos]
    if missing:
        import networkx as nx

        G = graph.to_networkx()
        sp = nx.spring_layout(G, pos=pos or None, fixed=list(pos) or None, seed=seed)
        for n in missing:
            pos[n] = (float(sp[n][0]), float(sp[n][1]))
    return pos


def _check_graph(what: str, graph: Any) -> Any:
    from lecturekit.graphs import Graph

    if not isinstance(graph, Graph):
        raise InvalidInputError(
            f"{what} draws a lecturekit Graph, got {type(graph).__name__}; "
            "for a GridMap use draw_grid"
        )
    return graph


@dataclass
class GraphArtists:
    """What :func:`draw_graph` drew, keyed by node and edge, for restyling.

    Attributes
    ----------
    nodes : dict
        node -> the marker (a one-point ``PathCollection``).
    labels, h_texts, g_texts : dict
        node -> its name, its ``h = …`` note, its ``g = …`` note (empty text
        when the state does not know g).
    edges, edge_labels : dict
        ``(u, v)`` as in ``graph.edges()`` -> the line (or arrow) and its cost.
    status : dict
        node -> the status drawn now.
    """

    ax: Any
    graph: Any
    nodes: dict = field(default_factory=dict)
    labels: dict = field(default_factory=dict)
    h_texts: dict = field(default_factory=dict)
    g_texts: dict = field(default_factory=dict)
    edges: dict = field(default_factory=dict)
    edge_labels: dict = field(default_factory=dict)
    status: dict = field(default_factory=dict)
    edge_status: dict = field(default_factory=dict)

    def update(self, state=None, path: Iterable = ()) -> dict:
        """Restyle for ``state`` (and a final ``path``); return the new status dict.

        Only artists whose status changed are touched.  The result depends on
        ``state`` and ``path`` alone, never on what was drawn before.
        """
        state = _check_search_state(state)
        path = _graph_path(self.graph, path)
        new = statuses_for(self.graph.nodes, state, path)
        for n, s in new.items():
            if self.status.get(n) != s:
                _style_node(self.nodes[n], self.labels[n], s)
        self.status = new
        # g notes
        for n, t in self.g_texts.items():
            txt = ""
            if state is not None and n in state.g:
                txt = f"g={_fmt(state.g[n])}"
            if t.get_text() != txt:
                t.set_text(txt)
        # edges: the answer's path, the back-pointer tree (parent -> child), the rest
        path_pairs = set(zip(path, path[1:]))
        tree_pairs = set()
        if state is not None:
            tree_pairs = {(p, c) for c, p in state.parent.items() if p is not None}
        directed = self.graph.directed
        for (u, v), art in self.edges.items():
            def has(pairs, u=u, v=v):
                return (u, v) in pairs or (not directed and (v, u) in pairs)

            es = "path" if has(path_pairs) else "tree" if has(tree_pairs) else "plain"
            if self.edge_status.get((u, v)) != es:
                st = _EDGE_STYLE[es]
                art.set_color(st["color"])
                art.set_linewidth(st["linewidth"])
                art.set_zorder(st["zorder"])
                self.edge_status[(u, v)] = es
        return dict(new)


def draw_graph(graph, ax=None, state=None, path=None, show_h: bool = True,
               show_g: bool = True, legend: bool = False) -> GraphArtists:
    """Draw a :class:`~lecturekit.graphs.Graph`: nodes, edge costs, h at the nodes.

    Parameters
    ----------
    graph : Graph
    ax : matplotlib Axes, optional
        Drawn on a new pyplot figure when not given.
    state : SearchState, optional
        Colour the nodes by their status at this step (see the module table),
        write ``g`` under the nodes it knows and draw its back-pointer tree.
    path : list of nodes, optional
        The final path, drawn on top.
    show_h : bool
        Write ``h = …`` beside each node that has a heuristic value.
    show_g : bool
        Make room for ``g = …`` notes (filled from ``state``).
    legend : bool
        Add the status legend (:func:`status_legend`) below the drawing.

    Returns
    -------
    GraphArtists
        ``.nodes`` maps each node to its marker; ``.update(state, path)``
        restyles in place.
    """
    _check_graph("draw_graph", graph)
    ax = _check_axes("ax", ax)
    state = _check_search_state(state)
    path = _graph_path(graph, path)
    show_h = boolean("show_h", show_h)
    show_g = boolean("show_g", show_g)
    legend = boolean("legend", legend)
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(5, 3.6))
    pos = graph_layout(graph)
    xs = np.array([p[0] for p in pos.values()] or [0.0])
    ys = np.array([p[1] for p in pos.values()] or [0.0])
    span = max(float(xs.max() - xs.min()), float(ys.max() - ys.min()), 1.0)
    off = 0.075 * span
    art = GraphArtists(ax=ax, graph=graph)
    for u, v, w in graph.edges():
        (x0, y0), (x1, y1) = pos[u], pos[v]
        st = _EDGE_STYLE["plain"]
        if graph.directed:
            from matplotlib.patches import FancyArrowPatch

            line = FancyArrowPatch((x0, y0), (x1, y1), arrowstyle="-|>", mutation_scale=12,
                                   shrinkA=11, shrinkB=11, color=st["color"],
                                   linewidth=st["linewidth"], zorder=st["zorder"])
            ax.add_patch(line)
        else:
            (line,) = ax.plot([x0, x1], [y0, y1], color=st["color"],
                              linewidth=st["linewidth"], zorder=st["zorder"],
                              solid_capstyle="round")
        art.edges[(u, v)] = line
        art.edge_status[(u, v)] = "plain"
        art.edge_labels[(u, v)] = ax.text(
            (x0 + x1) / 2, (y0 + y1) / 2, _fmt(w), fontsize=8, ha="center", va="center",
            zorder=4, bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.9))
    for n in graph.nodes:
        x, y = pos[n]
        coll = ax.scatter([x], [y], zorder=5)
        label = ax.text(x, y, graph.node_label(n), ha="center", va="center", fontsize=9,
                        fontweight="bold", zorder=6)
        art.nodes[n], art.labels[n] = coll, label
        _style_node(coll, label, "unvisited")
        art.status[n] = "unvisited"
        if show_h and n in graph.heuristic:
            art.h_texts[n] = ax.text(x + off * 0.55, y + off * 0.95, f"h={_fmt(graph.heuristic[n])}",
                                     fontsize=7, color="#555555", ha="left", va="bottom", zorder=6)
        if show_g:
            art.g_texts[n] = ax.text(x, y - off * 1.05, "", fontsize=7, color="#000000",
                                     ha="center", va="top", zorder=6)
    pad = 0.1 * span
    ax.set_xlim(xs.min() - pad, xs.max() + pad)
    ax.set_ylim(ys.min() - pad * 1.5, ys.max() + pad * 1.4)  # room for the g and h notes
    ax.set_axis_off()
    art.update(state, path or ())
    if legend:
        status_legend(ax, kind="graph")
    return art


# ---------------------------------------------------------------------- grids
def grid_rgba(grid, state=None, path: Iterable = ()) -> np.ndarray:
    """The grid's colours as an ``(rows, cols, 4)`` float array (for ``imshow``/``set_data``).

    >>> from lecturekit import GridMap
    >>> grid_rgba(GridMap.from_text("S#G")).shape
    (1, 3, 4)
    """
    _check_grid("grid_rgba", grid)
    state = _check_search_state(state)
    path = _cells(grid, "path", path)
    if state is not None:
        _state_cells(grid, "closed", state.closed)
        _state_cells(grid, "open", [e.node for e in state.open])
        if state.current is not None:
            _state_cells(grid, "current", [state.current])
    occ = np.asarray(grid.occupancy)
    codes = np.zeros(occ.shape, dtype=np.uint8)  # 0 free/unvisited
    order = ("unvisited", "closed", "open", "current", "path", "wall")
    idx = {name: i for i, name in enumerate(order)}
    if state is not None:
        if state.closed:
            r, c = np.array(state.closed).T
            codes[r, c] = idx["closed"]
        if state.open:
            r, c = np.array([e.node for e in state.open]).T
            codes[r, c] = idx["open"]
        if state.current is not None:
            codes[state.current] = idx["current"]
    if path:
        r, c = np.array(path).T
        codes[r, c] = idx["path"]
    codes[occ] = idx["wall"]
    palette = np.array([to_rgba(GRID_COLORS[name]) for name in order])
    return palette[codes]


@dataclass
class GridArtists:
    """What :func:`draw_grid` drew.

    Attributes
    ----------
    image : AxesImage
        The cells; ``image.set_data(grid_rgba(...))`` recolours them.
    path_line : Line2D
        A line through the centres of the path's cells.
    current : Line2D
        A hexagon on the current cell.
    start, goal : Text
        ``S`` and ``G`` on their cells.
    numbers : dict
        ``(row, col)`` -> the text written in that cell (small grids only).
    status : dict
        ``(row, col)`` -> status, for the cells not ``"unvisited"``.
    """

    ax: Any
    grid: Any
    image: Any
    path_line: Any
    current: Any
    start: Any
    goal: Any
    numbers: dict = field(default_factory=dict)
    status: dict = field(default_factory=dict)

    def update(self, state=None, numbers=None, path: Iterable = (), start=None,
               goal=None) -> dict:
        """Recolour for ``state``, write ``numbers``, draw ``path``; return the status dict."""
        path = _cells(self.grid, "path", path)
        numbers = _grid_numbers(self.grid, numbers)
        start = None if start is None else self.grid.require_cell(start, "start")
        goal = None if goal is None else self.grid.require_cell(goal, "goal")
        self.image.set_data(grid_rgba(self.grid, state, path))
        if path:
            self.path_line.set_data([c for _, c in path], [r for r, _ in path])
        else:
            self.path_line.set_data([], [])
        cur = None if state is None else state.current
        if cur is not None and cur not in set(path):
            self.current.set_data([cur[1]], [cur[0]])
        else:
            self.current.set_data([], [])
        for t, cell in ((self.start, start), (self.goal, goal)):
            if cell is not None:
                t.set_position((cell[1], cell[0]))
                t.set_visible(True)
        if self.numbers:
            arr = numbers
            for (r, c), t in self.numbers.items():
                txt = ""
                if arr is not None:
                    v = float(arr[r, c])
                    if math.isfinite(v) and v != 0:
                        txt = _fmt(v)
                if t.get_text() != txt:
                    t.set_text(txt)
        st: dict = {}
        if state is not None:
            st.update(dict.fromkeys(state.closed, "closed"))
            st.update(dict.fromkeys(state.open_nodes, "open"))
            if state.current is not None:
                st[state.current] = "current"
        st.update(dict.fromkeys(path, "path"))
        self.status = st
        return st

    def cell_status(self, cell) -> str:
        """``"wall"``, ``"unvisited"``, ``"open"``, ``"closed"``, ``"current"`` or ``"path"``."""
        cell = self.grid.require_cell(cell, "cell")
        if self.grid.occupancy[cell[0], cell[1]]:
            return "wall"
        return self.status.get(tuple(cell), "unvisited")


def _check_grid(what: str, grid: Any) -> Any:
    from lecturekit.grids import GridMap

    if not isinstance(grid, GridMap):
        raise InvalidInputError(
            f"{what} draws a lecturekit GridMap, got {type(grid).__name__}; "
            "for a Graph use draw_graph"
        )
    return grid


def _grid_numbers(grid: Any, numbers: Any) -> Any:
    """``numbers`` (None or an array of numbers shaped like the grid) as a float array."""
    if numbers is None:
        return None
    try:
        arr = np.asarray(numbers)
    except (TypeError, ValueError, OverflowError):
        arr = None
    if arr is None or arr.dtype.kind not in "iuf" or arr.shape != tuple(grid.shape):
        numeric = arr is not None and arr.dtype.kind in "iuf"
        got = f"shape {arr.shape}" if numeric else shown(numbers)
        raise InvalidInputError(
            f"numbers must be an array of numbers shaped like the grid, {tuple(grid.shape)}, "
            f"got {got}; e.g. wavefront(grid, start, goal).numbers"
        )
    return arr.astype(float)


def draw_grid(grid, ax=None, state=None, numbers=None, path=None, *, start=None, goal=None,
              legend: bool = False) -> GridArtists:
    """Draw a :class:`~lecturekit.grids.GridMap` and, optionally, a search on it.

    Parameters
    ----------
    grid : GridMap
    ax : matplotlib Axes, optional
    state : SearchState, optional
        Colour cells by status (see the module table).
    numbers : array, optional
        Numbers to write in the cells (the wavefront's), shape ``grid.shape``;
        zeros are left blank.  Only grids of at most ``MAX_NUMBERED_CELLS``
        cells get numbers: on bigger ones they would be unreadable.
    path : list of cells, optional
        Drawn as green cells with a line through them.
    start, goal : (row, col), optional
        Marked ``S`` and ``G``; default ``grid.start`` / ``grid.goal``.
    legend : bool
        Add the status legend below the grid.

    Returns
    -------
    GridArtists

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> from lecturekit import GridMap
    >>> from lecturekit.search import wavefront
    >>> grid = GridMap.from_text("S.#\\n..#\\n..G")
    >>> r = wavefront(grid, grid.start, grid.goal)
    >>> art = draw_grid(grid, ax=Figure().add_subplot(), numbers=r.numbers, path=r.path)
    >>> art.numbers[(0, 0)].get_text(), art.cell_status((0, 2)), art.cell_status((1, 1))
    ('6', 'wall', 'path')
    """
    _check_grid("draw_grid", grid)
    ax = _check_axes("ax", ax)
    state = _check_search_state(state)
    numbers = _grid_numbers(grid, numbers)
    path = _cells(grid, "path", path)
    start = grid.start if start is None else grid.require_cell(start, "start")
    goal = grid.goal if goal is None else grid.require_cell(goal, "goal")
    legend = boolean("legend", legend)
    grid_rgba(grid, state, path)  # checks the state's cells before anything is drawn
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(4.5, 4.5))
    rows, cols = grid.shape
    image = ax.imshow(grid_rgba(grid), interpolation="nearest", origin="upper",
                      extent=(-0.5, cols - 0.5, rows - 0.5, -0.5))
    fig = ax.figure
    # marker and font sizes follow the cell size on screen
    bbox = ax.get_position()
    cell_pt = min(fig.get_figwidth() * bbox.width / cols, fig.get_figheight() * bbox.height / rows) * 72
    (path_line,) = ax.plot([], [], color="#000000", linewidth=max(0.8, min(2.0, cell_pt / 8)),
                           marker="o", markersize=max(1.5, min(5.0, cell_pt / 5)), zorder=3)
    (current,) = ax.plot([], [], linestyle="none", marker="h",
                         markersize=max(3.0, min(16.0, cell_pt * 0.8)),
                         markerfacecolor="none", markeredgecolor="#000000",
                         markeredgewidth=1.5, zorder=4)
    fs = max(4.0, min(12.0, cell_pt * 0.55))
    stroke = [withStroke(linewidth=2.5, foreground="white")]
    marks = []
    for letter, cell in (("S", start), ("G", goal)):
        t = ax.text(0, 0, letter, ha="center", va="center", fontsize=fs * 1.15,
                    fontweight="bold", zorder=5, path_effects=stroke)
        if cell is None:
            t.set_visible(False)
        else:
            t.set_position((cell[1], cell[0]))
        marks.append(t)
    art = GridArtists(ax, grid, image, path_line, current, marks[0], marks[1])
    if rows * cols <= MAX_NUMBERED_CELLS:
        nfs = max(4.0, min(9.0, cell_pt * 0.38))
        for r in range(rows):
            for c in range(cols):
                color = "#BBBBBB" if grid.occupancy[r, c] else "#000000"
                art.numbers[(r, c)] = ax.text(c, r + 0.28, "", ha="center", va="center",
                                              fontsize=nfs, color=color, zorder=2)
    if cols <= 30 and rows <= 30:
        ax.set_xticks(np.arange(-0.5, cols, 1), minor=True)
        ax.set_yticks(np.arange(-0.5, rows, 1), minor=True)
        ax.grid(which="minor", color="#C8C8C8", linewidth=0.6)
        ax.tick_params(which="minor", length=0)
    ax.set_xticks([])
    ax.set_yticks([])
    for s in ax.spines.values():
        s.set_color("#888888")
    art.update(state, numbers, path or ())
    if legend:
        status_legend(ax, kind="grid")
    return art


# ---------------------------------------------------------------------- legend
def status_legend(ax, kind: str = "graph", statuses: Iterable[str] | None = None,
                  loc: str = "upper center", ncol: int | None = None, fontsize: float = 7,
                  labels: Mapping[str, str] | None = None):
    """A legend of the node states, drawn with the same shapes and colours.

    Parameters
    ----------
    ax : Axes
    kind : {"graph", "grid"}
        Graph markers, or grid cell squares (with walls).
    statuses : list of str, optional
        Which to show (default: all of :data:`STATUSES`, plus ``"wall"`` for a grid).

    loc : str
        A matplotlib legend location, e.g. ``"upper center"`` (below the axes) or ``"best"``.
    ncol : int, optional
        Columns, 1 to 20 (default: up to 3).
    fontsize : float or str
        Points (> 0, at most 100) or a size name such as ``"small"``.
    labels : dict, optional
        Status -> the text to show instead of the default.

    Returns
    -------
    matplotlib.legend.Legend
    """
    ax = _check_axes("ax", ax, required=True)
    kind = choice("kind", kind, ("graph", "grid"))
    if statuses is None:
        names = list(STATUSES) + (["wall"] if kind == "grid" else [])
    else:
        fix = f"give a list of statuses, e.g. {list(STATUSES[:3])}"
        names = items("statuses", statuses, fix)
        if not names:
            raise InvalidInputError(f"statuses is empty; {fix} (or None for all)")
    allowed = list(STATUSES) + (["wall"] if kind == "grid" else [])
    for s in names:
        if not isinstance(s, str) or s not in allowed:
            raise InvalidInputError(f"unknown status {shown(s)}; use one of {', '.join(allowed)}")
    loc = choice("loc", loc, _LEGEND_LOCS)
    if ncol is not None:
        ncol = integer("ncol", ncol, "give the number of columns, e.g. 3", minimum=1, maximum=20)
    fontsize = _font_size(fontsize)
    if labels is not None and (not isinstance(labels, Mapping) or not all(
            isinstance(k, str) and isinstance(v, str) for k, v in labels.items())):
        raise InvalidInputError(
            f"labels must be a dict from status to text, got {shown(labels)}; "
            "e.g. {'open': 'frontier'}"
        )
    handles = []
    for s in names:
        text = (labels or {}).get(s) or (STATUS_STYLE[s]["label"] if s in STATUS_STYLE else "wall")
        if kind == "graph":
            st = STATUS_STYLE[s]
            handles.append(Line2D([], [], linestyle="none", marker=st["marker"], markersize=9,
                                  markerfacecolor=st["face"], markeredgecolor=st["edge"],
                                  markeredgewidth=min(st["linewidth"], 2.0), label=text))
        elif s == "current":
            handles.append(Line2D([], [], linestyle="none", marker="h", markersize=9,
                                  markerfacecolor=GRID_COLORS["current"],
                                  markeredgecolor="#000000", label=text))
        elif s == "path":
            handles.append(Line2D([], [], color="#000000", marker="s", markersize=9,
                                  markerfacecolor=GRID_COLORS["path"], markeredgecolor="#000000",
                                  linewidth=1.2, label=text))
        else:
            handles.append(Patch(facecolor=GRID_COLORS[s], edgecolor="#666666", label=text))
    return ax.legend(handles=handles, loc=loc, bbox_to_anchor=(0.5, 0.0) if loc == "upper center"
                     else None, ncol=ncol or min(3, len(handles)), fontsize=fontsize,
                     frameon=False, handletextpad=0.4, columnspacing=1.0)


_LEGEND_LOCS = ("best", "upper right", "upper left", "lower left", "lower right", "right",
                "center left", "center right", "lower center", "upper center", "center")


def _font_size(size: Any) -> Any:
    from matplotlib.font_manager import font_scalings

    if isinstance(size, str):
        return choice("fontsize", size, tuple(k for k in font_scalings if k is not None))
    if not is_real(size) or not 0 < size <= 100:
        raise InvalidInputError(
            f"fontsize must be a number of points above 0 and at most 100, or a size name such "
            f"as 'small', got {shown(size)}; e.g. fontsize=7"
        )
    return float(size)


# ---------------------------------------------------------------------- replanning (D*, D* Lite)
#: Cell colours of a replanning drawing.
REPLAN_COLORS: dict[str, str] = {
    "free": "#FFFFFF", "touched": "#A9DAF4", "open": "#E69F00", "current": "#D55E00",
    "path": "#009E73", "wall": "#303030", "unknown": "#C4C4C4",
}


def replan_flags(state) -> dict:
    """OPEN cells of a D* / D* Lite state flagged ``"raise"`` or ``"lower"``.

    D*: RAISE when k < h (the cell's cost went up), LOWER when k = h.
    D* Lite: underconsistent (g < rhs: the cost went up) is drawn like RAISE,
    overconsistent (g > rhs) like LOWER.
    """
    state = _check_replan_state(state)
    out = {}
    if hasattr(state, "k_min"):  # D*
        for n, k, h in state.open:
            out[n] = "raise" if k < h else "lower"
    else:
        inf = math.inf
        for n, _key in state.open:
            g, rhs = state.g.get(n, inf), state.rhs.get(n, inf)
            out[n] = "raise" if g < rhs else "lower"
    return out


def replan_values(state) -> tuple[str, str, dict, dict]:
    """The two per-cell values a replanner keeps: ``("h", "k", h, k)`` or ``("g", "rhs", g, rhs)``."""
    state = _check_replan_state(state)
    if hasattr(state, "k_min"):
        return "h", "k", state.h, state.k
    return "g", "rhs", state.g, state.rhs


@dataclass
class ReplanArtists:
    """What :func:`draw_replan` drew; ``update(...)`` redraws for another state."""

    ax: Any
    grid: Any
    image: Any
    path_line: Any
    trail_line: Any
    robot: Any
    goal: Any
    current: Any
    raise_marks: Any
    lower_marks: Any
    unknown_marks: Any
    values: dict = field(default_factory=dict)
    status: dict = field(default_factory=dict)

    def update(self, state, true_grid=None, trail=(), show_values: bool = False) -> dict:
        """Recolour for a :class:`~lecturekit.search.dstar.ReplanState`; return cell -> status."""
        state = _check_replan_state(state, self.grid)
        true_grid = _true_grid(self.grid, true_grid)
        trail = _cells(self.grid, "trail", trail)
        show_values = boolean("show_values", show_values)
        _replan_cells(self.grid, state)
        rows, cols = self.grid.shape
        order = ("free", "touched", "open", "current", "path", "unknown", "wall")
        idx = {n: i for i, n in enumerate(order)}
        codes = np.zeros((rows, cols), dtype=np.uint8)
        status: dict = {}

        def paint(cells, name):
            cells = [c for c in cells if c is not None]
            if cells:
                r, c = np.array(cells).T
                codes[r, c] = idx[name]
                status.update(dict.fromkeys(cells, name))

        paint(state.touched, "touched")
        open_nodes = [e[0] for e in state.open]
        paint(open_nodes, "open")
        paint([state.current], "current")
        paint(state.path, "path")
        known = set(state.obstacles)
        unknown = []
        if true_grid is not None:
            occ = np.asarray(true_grid.occupancy)
            unknown = [(int(r), int(c)) for r, c in zip(*np.nonzero(occ)) if (r, c) not in known]
        paint(unknown, "unknown")
        paint(sorted(known), "wall")
        palette = np.array([to_rgba(REPLAN_COLORS[n]) for n in order])
        self.image.set_data(palette[codes])
        self.status = status
        # lines and markers
        path = list(state.path)
        self.path_line.set_data([c for _, c in path], [r for r, _ in path])
        self.trail_line.set_data([c for _, c in trail], [r for r, _ in trail])
        self.robot.set_data([state.robot[1]], [state.robot[0]])
        self.goal.set_position((state.goal[1], state.goal[0]))
        cur = state.current
        if cur is not None and status.get(cur) == "current":
            self.current.set_data([cur[1]], [cur[0]])
        else:
            self.current.set_data([], [])
        flags = replan_flags(state)
        up = [n for n, f in flags.items() if f == "raise"]
        down = [n for n, f in flags.items() if f == "lower"]
        self.raise_marks.set_data([c for _, c in up], [r for r, _ in up])
        self.lower_marks.set_data([c for _, c in down], [r for r, _ in down])
        self.unknown_marks.set_data([c for _, c in unknown], [r for r, _ in unknown])
        if self.values:
            _, _, a, b = replan_values(state)
            for cell, t in self.values.items():
                txt = ""
                if show_values and cell not in known:
                    va, vb = a.get(cell, math.inf), b.get(cell, math.inf)
                    if va != math.inf or vb != math.inf or cell in flags:
                        txt = f"{_fmt(va)}\n{_fmt(vb)}"
                if t.get_text() != txt:
                    t.set_text(txt)
        return status


def _true_grid(grid: Any, true_grid: Any) -> Any:
    """``true_grid``: None or a GridMap of ``grid``'s shape."""
    from lecturekit.grids import GridMap

    if true_grid is None:
        return None
    if not isinstance(true_grid, GridMap) or true_grid.shape != grid.shape:
        got = (f"a {true_grid.shape[0]}x{true_grid.shape[1]} GridMap"
               if isinstance(true_grid, GridMap) else shown(true_grid))
        raise InvalidInputError(
            f"true_grid must be a GridMap of the drawing's shape, {grid.shape[0]}x{grid.shape[1]}, "
            f"got {got}; give the world as it really is (or None)"
        )
    return true_grid


def _replan_cells(grid: Any, state: Any) -> None:
    """Refuse a replanning state whose cells are not cells of ``grid``."""
    for name, cells in (("robot", [state.robot]), ("goal", [state.goal]),
                        ("touched", state.touched), ("path", state.path),
                        ("open", [e[0] for e in state.open]), ("obstacles", state.obstacles)):
        _state_cells(grid, name, cells)
    if state.current is not None:
        _state_cells(grid, "current", [state.current])


def draw_replan(grid, ax=None, state=None, *, true_grid=None, trail=(), show_values=False,
                legend: bool = True, algorithm: str = "dstar") -> ReplanArtists:
    """Draw a D* / D* Lite state on its grid.

    Cells: white free, light blue *touched* (values this (re)plan changed),
    orange OPEN (D* Lite: the queue U, exactly the inconsistent cells),
    vermillion the cell just expanded, green the planned path, dark the known
    obstacles and light grey with ``×`` the obstacles the robot has not sensed
    yet (from ``true_grid``).  Markers: ``▲`` RAISE (D*: k < h; D* Lite:
    g < rhs), ``▼`` LOWER (k = h; g > rhs), a black disc for the robot with a
    dotted trail of where it went.  ``show_values`` writes the two values per
    cell (D*: h over k; D* Lite: g over rhs) on grids of at most
    ``MAX_NUMBERED_CELLS`` cells.

    Parameters
    ----------
    grid : GridMap
        The map the planner started with (its shape and first obstacles).
    state : ReplanState, optional
        From ``planner.trace.state_at(k)`` or ``planner.state()``.
    true_grid : GridMap, optional
        The world as it really is.
    trail : list of cells
        Where the robot has been.
    algorithm : {"dstar", "dstar_lite"}
        Only changes the legend's words (``"dstarlite"`` is taken for ``"dstar_lite"``).

    Returns
    -------
    ReplanArtists
    """
    from lecturekit.grids import GridMap

    if not isinstance(grid, GridMap):
        raise InvalidInputError(
            f"draw_replan draws a replanner on a GridMap, got {type(grid).__name__}; "
            "give the GridMap the planner searched")
    ax = _check_axes("ax", ax)
    algorithm = choice("algorithm", algorithm, ("dstar", "dstar_lite", "dstarlite"))
    legend = boolean("legend", legend)
    if state is not None:
        _replan_cells(grid, _check_replan_state(state, grid))
    _true_grid(grid, true_grid)
    _cells(grid, "trail", trail)
    boolean("show_values", show_values)
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(4.8, 3.4))
    rows, cols = grid.shape
    image = ax.imshow(np.ones((rows, cols, 4)), interpolation="nearest", origin="upper",
                      extent=(-0.5, cols - 0.5, rows - 0.5, -0.5))
    fig = ax.figure
    bbox = ax.get_position()
    cell_pt = min(fig.get_figwidth() * bbox.width / cols,
                  fig.get_figheight() * bbox.height / rows) * 72
    ms = max(3.0, min(16.0, cell_pt * 0.55))
    (path_line,) = ax.plot([], [], color="#000000", linewidth=max(0.8, min(2.0, cell_pt / 10)),
                           zorder=3)
    (trail_line,) = ax.plot([], [], color="#000000", linestyle=":", linewidth=1.6,
                            marker=".", markersize=ms * 0.35, zorder=3)
    (current,) = ax.plot([], [], linestyle="none", marker="h", markersize=ms * 1.3,
                         markerfacecolor="none", markeredgecolor="#000000", markeredgewidth=1.5,
                         zorder=4)
    (raise_marks,) = ax.plot([], [], linestyle="none", marker="^", markersize=ms * 0.6,
                             markerfacecolor="#000000", markeredgecolor="#FFFFFF",
                             markeredgewidth=1.0, zorder=5)
    (lower_marks,) = ax.plot([], [], linestyle="none", marker="v", markersize=ms * 0.55,
                             markerfacecolor="#FFFFFF", markeredgecolor="#000000", zorder=5)
    (unknown_marks,) = ax.plot([], [], linestyle="none", marker="x", markersize=ms * 0.7,
                               color="#555555", markeredgewidth=1.2, zorder=2)
    (robot,) = ax.plot([], [], linestyle="none", marker="o", markersize=ms,
                       markerfacecolor="#000000", markeredgecolor="#FFFFFF",
                       markeredgewidth=1.5, zorder=6)
    goal = ax.text(0, 0, "G", ha="center", va="center", fontsize=max(5.0, min(13.0, cell_pt * 0.6)),
                   fontweight="bold", zorder=6, path_effects=[withStroke(linewidth=2.5,
                                                                         foreground="white")])
    art = ReplanArtists(ax, grid, image, path_line, trail_line, robot, goal, current,
                        raise_marks, lower_marks, unknown_marks)
    if rows * cols <= MAX_NUMBERED_CELLS:
        fs = max(4.0, min(7.5, cell_pt * 0.24))
        for r in range(rows):
            for c in range(cols):
                art.values[(r, c)] = ax.text(c + 0.42, r - 0.42, "", ha="right", va="top",
                                             fontsize=fs, zorder=7, linespacing=1.0,
                                             family="monospace")
    if cols <= 30 and rows <= 30:
        ax.set_xticks(np.arange(-0.5, cols, 1), minor=True)
        ax.set_yticks(np.arange(-0.5, rows, 1), minor=True)
        ax.grid(which="minor", color="#C8C8C8", linewidth=0.6)
        ax.tick_params(which="minor", length=0)
    ax.set_xticks([])
    ax.set_yticks([])
    if state is not None:
        art.update(state, true_grid, trail, show_values)
    if legend:
        lite = algorithm in ("dstar_lite", "dstarlite")
        words = {"touched": "changed by this (re)plan",
                 "open": "in U (inconsistent)" if lite else "OPEN",
                 "raise": "g < rhs (under-consistent)" if lite else "RAISE (k < h)",
                 "lower": "g > rhs (over-consistent)" if lite else "LOWER (k = h)"}
        handles = [
            Patch(facecolor=REPLAN_COLORS["touched"], edgecolor="#666666", label=words["touched"]),
            Patch(facecolor=REPLAN_COLORS["open"], edgecolor="#666666", label=words["open"]),
            Line2D([], [], color="#000000", marker="s", markersize=8,
                   markerfacecolor=REPLAN_COLORS["path"], linewidth=1.2, label="planned path"),
            Line2D([], [], linestyle="none", marker="^", markerfacecolor="#000000",
                   markeredgecolor="#000000", label=words["raise"]),
            Line2D([], [], linestyle="none", marker="v", markerfacecolor="#FFFFFF",
                   markeredgecolor="#000000", label=words["lower"]),
            Line2D([], [], linestyle="none", marker="o", markerfacecolor="#000000",
                   markeredgecolor="#FFFFFF", markersize=8, label="robot"),
            Patch(facecolor=REPLAN_COLORS["wall"], label="obstacle (known)"),
            Line2D([], [], linestyle="none", marker="x", color="#555555", markersize=7,
                   markerfacecolor=REPLAN_COLORS["unknown"], label="obstacle not sensed yet"),
        ]
        ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=3,
                  fontsize=6, frameon=False, handletextpad=0.4, columnspacing=0.9)
    return art
