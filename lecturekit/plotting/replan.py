"""Drawing a replanner's state on its grid: D* and D* Lite (:func:`draw_replan`)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from matplotlib.colors import to_rgba
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.patheffects import withStroke

from lecturekit._validate import boolean, choice, shown
from lecturekit.errors import InvalidInputError
from lecturekit.plotting.style import (
    MAX_NUMBERED_CELLS,
    _cells,
    _check_replan_state,
    _fmt,
    _state_cells,
    cell_lines,
    check_axes,
)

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
    ax = check_axes("ax", ax)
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
    cell_lines(ax, rows, cols)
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
