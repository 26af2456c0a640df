"""What every search drawing shares: the node statuses and their styles, the legend, the checks."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.markers import MarkerStyle
from matplotlib.patches import Patch

from lecturekit._format import number
from lecturekit._validate import choice, integer, is_real, items, shown
from lecturekit.errors import InvalidInputError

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
def check_axes(name: str, ax: Any, required: bool = False) -> Any:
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
    return "–" if x is None else number(x)  # (a cell with no value: a dash)


def cell_lines(ax, rows: int, cols: int) -> None:
    """Thin lines between the cells of a grid drawing (up to 30 x 30), and no ticks."""
    if cols <= 30 and rows <= 30:
        ax.set_xticks(np.arange(-0.5, cols, 1), minor=True)
        ax.set_yticks(np.arange(-0.5, rows, 1), minor=True)
        ax.grid(which="minor", color="#C8C8C8", linewidth=0.6)
        ax.tick_params(which="minor", length=0)
    ax.set_xticks([])
    ax.set_yticks([])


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
    ax = check_axes("ax", ax, required=True)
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


def check_space(what: str, space: Any, kind: str) -> Any:
    """``space`` if it is a lecturekit ``kind`` (``"Graph"`` or ``"GridMap"``), else an
    error that names the drawing for what it is."""
    from lecturekit.graphs import Graph
    from lecturekit.grids import GridMap

    cls, other = {"Graph": (Graph, "for a GridMap use draw_grid"),
                  "GridMap": (GridMap, "for a Graph use draw_graph")}[kind]
    if not isinstance(space, cls):
        raise InvalidInputError(f"{what} draws a lecturekit {kind}, got {type(space).__name__}; {other}")
    return space
