"""Drawing a grid, a search state and wavefront numbers on it (:func:`draw_grid`)."""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from matplotlib.colors import to_rgba
from matplotlib.patheffects import withStroke

from lecturekit._validate import boolean, shown
from lecturekit.errors import InvalidInputError
from lecturekit.plotting.style import (
    GRID_COLORS,
    MAX_NUMBERED_CELLS,
    _cells,
    _check_search_state,
    _fmt,
    _state_cells,
    cell_lines,
    check_axes,
    check_space,
    status_legend,
)


# ---------------------------------------------------------------------- grids
def grid_rgba(grid, state=None, path: Iterable = ()) -> np.ndarray:
    """The grid's colours as an ``(rows, cols, 4)`` float array (for ``imshow``/``set_data``).

    >>> from lecturekit import GridMap
    >>> grid_rgba(GridMap.from_text("S#G")).shape
    (1, 3, 4)
    """
    check_space("grid_rgba", grid, "GridMap")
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
    check_space("draw_grid", grid, "GridMap")
    ax = check_axes("ax", ax)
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
    cell_lines(ax, rows, cols)
    for s in ax.spines.values():
        s.set_color("#888888")
    art.update(state, numbers, path or ())
    if legend:
        status_legend(ax, kind="grid")
    return art
