"""An occupancy grid searched as an implicit graph.

Cells are ``(row, col)`` with row 0 at the top, as a numpy array prints.  A cell
is an obstacle where the occupancy array is True.  Moves go to the 4 side
neighbours (cost 1) or, 8-connected, also to the 4 diagonal ones (cost √2).  A
diagonal move may not cut the corner of an obstacle: both side cells it passes
between must be free.

**Neighbour order** (the order every search looks at them): north, east,
south, west, then north-east, south-east, south-west, north-west.

Inside, a cell is a flat index into a copy of the grid padded with a border of
obstacles, so a neighbour is one addition away and never needs a bounds check.
Searches use these indices; results and traces give cells back as
``(row, col)``.

Examples
--------
>>> grid = GridMap.from_text('''
... S..#
... .#..
... ...G''')
>>> grid.shape, grid.start, grid.goal
((3, 4), (0, 0), (2, 3))
>>> grid.is_free((1, 1))
False
>>> sorted(grid.neighbors((0, 0)))
[((0, 1), 1.0), ((1, 0), 1.0)]
"""

from __future__ import annotations

import functools
import math
import numbers
import textwrap
from collections.abc import Callable, Iterable, Mapping, Sequence

import numpy as np

from lecturekit._validate import accepts, boolean, finite, integer, is_real, items, shown
from lecturekit.errors import BlockedCellError, HeuristicError, InvalidInputError, NodeNotFoundError
from lecturekit.graphs import MoveTable, checked_heuristic, heuristic_value

__all__ = ["GridMap", "HEURISTICS", "SQRT2"]

SQRT2 = math.sqrt(2.0)

Cell = tuple[int, int]

HEURISTICS = ("manhattan", "euclidean", "octile", "chebyshev", "zero")

#: the most cells GridMap.random makes (a larger map would not fit a student's memory)
MAX_RANDOM_CELLS = 10**7


def _as_cell(cell) -> Cell | None:
    """``cell`` as ``(row, col)`` ints if it is a pair of whole numbers, else None.

    A tuple, a list or a numpy array of two integers (numpy's too); never bools
    or floats.  (Whether it lies on the grid is for the caller to check.)
    """
    if isinstance(cell, np.ndarray):
        if cell.shape != (2,) or cell.dtype.kind not in "iu":
            return None
        return (int(cell[0]), int(cell[1]))
    if not isinstance(cell, (tuple, list)) or len(cell) != 2:
        return None
    r, c = cell
    if r.__class__ is int and c.__class__ is int:  # the usual case, one test
        return (r, c)
    for v in (r, c):
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, (numbers.Integral, np.integer)):
            return None
    return (int(r), int(c))


def _zero_or_one(x) -> bool:
    """True for True/False and for the numbers 0 and 1 (never a string)."""
    return isinstance(x, (bool, np.bool_)) or is_real(x) and (x == 0 or x == 1)


def _check_connectivity(connectivity) -> int:
    if (isinstance(connectivity, (bool, np.bool_))
            or not isinstance(connectivity, (numbers.Integral, np.integer))
            or connectivity not in (4, 8)):
        raise InvalidInputError(
            f"connectivity must be 4 or 8, got {shown(connectivity)}; "
            "4: side moves only, 8: diagonal moves too"
        )
    return int(connectivity)


class GridMap:
    """A 2-D occupancy grid (True = obstacle) as a graph of free cells.

    Parameters
    ----------
    occupancy : array_like of bool, shape (rows, cols)
        True where a cell is an obstacle.
    connectivity : {4, 8}
        4: side moves only (cost 1).  8: also diagonal moves (cost √2) that do
        not cut an obstacle's corner.
    start, goal : (row, col), optional
        Remembered for convenience (``from_text`` fills them from ``S``/``G``).
    """

    def __init__(
        self,
        occupancy,
        connectivity: int = 4,
        *,
        start: Cell | None = None,
        goal: Cell | None = None,
    ) -> None:
        if isinstance(occupancy, str):
            raise InvalidInputError(
                f"occupancy must be a 2-D array, got the string {shown(occupancy)}; "
                "for a text map use GridMap.from_text(...)"
            )
        try:
            occ = np.asarray(occupancy)
        except (ValueError, TypeError):  # ragged rows: numpy cannot make an array of them
            raise InvalidInputError(
                f"occupancy must be a rectangular 2-D array, got {shown(occupancy)}, whose rows "
                "have different lengths; give every row the same number of cells"
            ) from None
        if occ.ndim != 2 or occ.size == 0:
            raise InvalidInputError(
                f"occupancy must be a non-empty 2-D array, got shape {occ.shape}; "
                "give rows of True (obstacle) / False (free)"
            )
        if occ.dtype != bool:
            if occ.dtype.kind not in "iuf":  # strings, objects: look at each value
                bad = [x for x in occ.flat if not _zero_or_one(x)][:1]
                if bad:
                    bad = bad[0].item() if isinstance(bad[0], np.generic) else bad[0]
                    raise InvalidInputError(
                        f"occupancy must hold only True/False (or 1/0); found the value {shown(bad)}"
                    )
            elif not np.isin(occ, (0, 1)).all():
                raise InvalidInputError(
                    "occupancy must hold only True/False (or 1/0); "
                    f"found the value {shown(occ[~np.isin(occ, (0, 1))].flat[0].item())}"
                )
            occ = occ.astype(bool)
        self.connectivity = _check_connectivity(connectivity)
        self._occ = occ.copy()
        self._occ.flags.writeable = False
        rows, cols = occ.shape
        self.shape: tuple[int, int] = (int(rows), int(cols))
        self._w = w = cols + 2
        # padded free map: border cells are obstacles, so no bounds checks are needed
        padded = np.zeros((rows + 2, w), dtype=np.uint8)
        padded[1:-1, 1:-1] = ~occ
        self._free = bytearray(padded.tobytes())
        self._orth = (-w, 1, w, -1)  # N, E, S, W
        # NE, SE, SW, NW, each with the two side cells it passes between
        self._diag = ((-w + 1, -w, 1), (w + 1, w, 1), (w - 1, w, -1), (-w - 1, -w, -1))
        # Speed: every cell's open moves, worked out once for the whole grid with
        # numpy (_moves_mask); neighbors() then only looks them up.
        self._mask = _moves_mask(padded, self.connectivity)
        self._movers = _movers(w, self.connectivity)
        self.start = None if start is None else self.require_free(start, "start")
        self.goal = None if goal is None else self.require_free(goal, "goal")

    # ------------------------------------------------------------------ building
    @classmethod
    def from_text(cls, text: str, connectivity: int = 4) -> GridMap:
        """Parse a small text map: ``#`` wall, ``.`` free, ``S`` start, ``G`` goal.

        Blank lines before and after the map (those of a triple-quoted string)
        and common indentation are ignored; a blank line *between* rows is an
        error (it would silently drop a row).
        """
        if not isinstance(text, str):
            raise InvalidInputError(f"from_text needs a string map, got {type(text).__name__}")
        connectivity = _check_connectivity(connectivity)
        lines = [ln.rstrip() for ln in textwrap.dedent(text).splitlines()]
        first = 0
        while first < len(lines) and not lines[first].strip():
            first += 1
        last = len(lines)
        while last > first and not lines[last - 1].strip():
            last -= 1
        for k in range(first, last):
            if not lines[k].strip():
                raise InvalidInputError(
                    f"line {k + 1} of the map text is blank (between rows {k - first - 1} and "
                    f"{k - first} of the map); remove the blank line, or fill the row with "
                    "'.' (free) and '#' (wall)"
                )
        lines = lines[first:last]
        if not lines:
            raise InvalidInputError("the map is empty; write rows of '#' (wall) and '.' (free)")
        width = len(lines[0])
        start = goal = None
        occ = np.zeros((len(lines), width), dtype=bool)
        for r, line in enumerate(lines):
            if len(line) != width:
                raise InvalidInputError(
                    f"row {r} of the map has {len(line)} characters but row 0 has {width}; "
                    "make every row the same length"
                )
            for c, ch in enumerate(line):
                if ch == "#":
                    occ[r, c] = True
                elif ch in "SG":
                    if (start if ch == "S" else goal) is not None:
                        raise InvalidInputError(f"the map has more than one {ch!r}; mark one cell {ch}")
                    if ch == "S":
                        start = (r, c)
                    else:
                        goal = (r, c)
                elif ch != ".":
                    raise InvalidInputError(
                        f"unknown map character {ch!r} at row {r}, column {c}; "
                        "use '#' wall, '.' free, 'S' start, 'G' goal"
                    )
        return cls(occ, connectivity, start=start, goal=goal)

    @classmethod
    def random(cls, rows: int, cols: int, density: float = 0.25, seed: int = 0,
               connectivity: int = 4, keep_free: Iterable[Cell] = ()) -> GridMap:
        """A seeded random map with about ``density`` of the cells blocked.

        ``rows``, ``cols`` : whole numbers >= 1 (at most :data:`MAX_RANDOM_CELLS`
        cells); ``density`` in [0, 1); ``seed`` a whole number >= 0 (the same
        seed gives the same map); ``keep_free`` a list of cells left free.
        """
        rows = integer("rows", rows, "give the number of rows, e.g. 10", minimum=1)
        cols = integer("cols", cols, "give the number of columns, e.g. 10", minimum=1)
        if rows * cols > MAX_RANDOM_CELLS:
            raise InvalidInputError(
                f"rows * cols = {rows * cols} cells is more than GridMap.random makes "
                f"({MAX_RANDOM_CELLS}); choose a smaller map"
            )
        density = finite("density", density, "give the share of blocked cells, e.g. 0.25")
        if not 0 <= density < 1:
            raise InvalidInputError(
                f"density must be in [0, 1), got {density!r}; give the share of blocked cells, e.g. 0.25"
            )
        seed = integer("seed", seed, "give a whole number such as seed=0 (the same seed gives "
                       "the same map)", minimum=0)
        connectivity = _check_connectivity(connectivity)
        keep = _cell_list("keep_free", keep_free, (rows, cols))
        rng = np.random.default_rng(seed)
        occ = rng.random((rows, cols)) < density
        for r, c in keep:
            occ[r, c] = False
        return cls(occ, connectivity)

    def copy(self) -> GridMap:
        """An independent copy with the same cells, connectivity, start and goal."""
        g = GridMap.__new__(GridMap)
        g.__dict__.update(self.__dict__)
        g._free = bytearray(self._free)
        g._mask = bytearray(self._mask)
        g._occ = self._occ.copy()
        g._occ.flags.writeable = False
        return g

    def with_connectivity(self, connectivity: int) -> GridMap:
        return GridMap(self._occ, connectivity, start=self.start, goal=self.goal)

    # ------------------------------------------------------------------ cells
    @property
    def occupancy(self) -> np.ndarray:
        """The occupancy array (read-only; True = obstacle)."""
        return self._occ

    def index(self, cell: Cell) -> int:
        """Flat index of ``(row, col)`` in the padded grid.

        No checks (the searches' fast path): give it cells that
        :meth:`require_free` or :meth:`in_bounds` accepted.
        """
        return (cell[0] + 1) * self._w + cell[1] + 1

    def node(self, i: int) -> Cell:
        """``(row, col)`` of flat index ``i``."""
        r, c = divmod(i, self._w)
        return (r - 1, c - 1)

    def in_bounds(self, cell) -> bool:
        """True if ``cell`` is a ``(row, col)`` pair of whole numbers on the grid
        (negative numbers are off the grid: they never count from the end)."""
        cell = _as_cell(cell)
        return (cell is not None
                and 0 <= cell[0] < self.shape[0] and 0 <= cell[1] < self.shape[1])

    def is_free(self, cell: Cell) -> bool:
        """True if ``cell`` is on the grid and not an obstacle."""
        cell = _as_cell(cell)
        return (cell is not None and 0 <= cell[0] < self.shape[0] and 0 <= cell[1] < self.shape[1]
                and not self._occ[cell])

    def require_node(self, cell, role: str) -> Cell:
        """Return ``cell`` as a tuple if it is a free cell of the grid, else raise."""
        return self.require_free(cell, role)

    def require_cell(self, cell, role: str) -> Cell:
        """Return ``cell`` as a ``(row, col)`` tuple if it is on the grid (free or not), else raise."""
        checked = _as_cell(cell)
        if checked is None or not self.in_bounds(checked):
            raise NodeNotFoundError(_not_a_cell(role, cell, self.shape))
        return checked

    def require_free(self, cell, role: str) -> Cell:
        """Return ``cell`` as a ``(row, col)`` tuple if it is a free cell, else raise."""
        cell = self.require_cell(cell, role)
        if self._occ[cell]:
            raise BlockedCellError(
                f"{role} {cell} is inside an obstacle; choose a free cell ('.' in the map)"
            )
        return cell

    def node_label(self, cell: Cell) -> str:
        return f"({cell[0]},{cell[1]})"

    @property
    def free_cells(self) -> list[Cell]:
        return [(int(r), int(c)) for r, c in zip(*np.nonzero(~self._occ))]

    def __contains__(self, cell) -> bool:
        return self.is_free(cell)

    def __len__(self) -> int:
        return int((~self._occ).sum())

    def __repr__(self) -> str:
        return (f"GridMap({self.shape[0]}x{self.shape[1]}, {self.connectivity}-connected, "
                f"{int(self._occ.sum())} obstacle cells)")

    # ------------------------------------------------------------------ the implicit graph
    def index_neighbors(self, i: int) -> Sequence[tuple[int, float]]:
        """``(j, cost)`` for every move out of flat index ``i`` (order: see module doc).

        The searches' fast path, on internal numbers; :meth:`neighbors` takes a cell.

        The moves open to ``i`` are one bit each in ``_mask[i]`` (see
        :meth:`_mask_at`, the definition), worked out once for the whole grid;
        the pairs are ``(i + d, cost)`` for the ``(d, cost)`` of each open move
        (``_movers`` keeps one small function per bit pattern).
        """
        return self._movers[self._mask[i]](i)

    index_predecessors = index_neighbors  # moves are symmetric

    def move_table(self) -> MoveTable:
        """The grid's moves as a :class:`~lecturekit.graphs.MoveTable`.

        A cell's number is its flat index; ``kind[i]`` is its bit pattern of
        open moves (``_mask``), and ``moves[bits]`` the ``(offset, cost)``
        pairs of that pattern -- 16 (or 256) tuples shared by every grid of
        this width.  Nothing is copied: the table sees later ``set_blocked``.
        """
        return MoveTable(self._mask, _move_table(self._w, self.connectivity), self.node)

    def _mask_at(self, i: int) -> int:
        """The moves open to flat index ``i`` as bits, N E S W NE SE SW NW = 1, 2, 4, ... 128.

        A side move is open when the cell it enters is free; a diagonal one when
        that cell and both side cells it passes between are free.  An obstacle
        has no moves.  (The grid works this out for all cells at once, with
        numpy, in ``_moves_mask``.)
        """
        free = self._free
        if not free[i]:
            return 0
        bits = 0
        for k, d in enumerate(self._orth):
            if free[i + d]:
                bits |= 1 << k
        if self.connectivity == 8:
            for k, (d, a, b) in enumerate(self._diag, start=4):
                if free[i + d] and free[i + a] and free[i + b]:
                    bits |= 1 << k
        return bits

    def neighbors(self, cell: Cell) -> list[tuple[Cell, float]]:
        """``((row, col), cost)`` for every move out of the free ``cell``, in the module's order."""
        cell = self.require_free(cell, "cell")
        return [(self.node(j), c) for j, c in self.index_neighbors(self.index(cell))]

    predecessors = neighbors  # moves are symmetric
    neighbors_of = neighbors  # the name before 0.2; kept for one release

    def adjacent(self, i: int) -> Sequence[tuple[int, float]]:
        """Every in-bounds geometric neighbour of ``i`` with its current move cost.

        Unlike :meth:`neighbors` this includes moves that are impossible now,
        with cost ``inf`` (into or out of an obstacle, or cutting a corner):
        a replanner needs those edges to notice when they open or close.
        """
        free = self._free
        w = self._w
        r, c = divmod(i, w)
        rows, cols = self.shape
        here = free[i]
        if 1 < r < rows and 1 < c < cols:  # not on the map's edge: every direction exists
            # speed: as in neighbors, one small function per pattern of open moves
            # (_mask[i]), here listing the closed moves too, with cost inf
            return _movers(w, self.connectivity, math.inf)[self._mask[i] if here else 0](i)
        out = []
        for d in self._orth:
            j = i + d
            jr, jc = divmod(j, w)
            if 1 <= jr <= rows and 1 <= jc <= cols:
                out.append((j, 1.0 if here and free[j] else math.inf))
        if self.connectivity == 8:
            for d, a, b in self._diag:
                j = i + d
                jr, jc = divmod(j, w)
                if 1 <= jr <= rows and 1 <= jc <= cols:
                    ok = here and free[j] and free[i + a] and free[i + b]
                    out.append((j, SQRT2 if ok else math.inf))
        return out

    def set_blocked(self, cells: Iterable[Cell], blocked: bool = True) -> list[Cell]:
        """Mark cells as obstacles (or free them); return those whose state changed.

        ``cells`` is a list of ``(row, col)`` cells (a numpy array of shape
        ``(k, 2)`` too); every cell is checked before any changes.
        """
        blocked = boolean("blocked", blocked,
                          "pass blocked=True to make the cells obstacles, False to free them")
        cells = _cell_list("cells", cells, self.shape, "set_blocked")
        changed = []
        occ = self._occ.copy()
        for cell in cells:
            if bool(occ[cell]) != blocked:
                occ[cell] = blocked
                self._free[self.index(cell)] = 0 if blocked else 1
                changed.append(cell)
        occ.flags.writeable = False
        self._occ = occ
        # the moves of the changed cells' neighbours (and their own) may have changed
        rows, cols = self.shape
        w = self._w
        for r, c in changed:
            for rr in range(max(r - 1, 0), min(r + 2, rows)):
                for cc in range(max(c - 1, 0), min(c + 2, cols)):
                    i = (rr + 1) * w + cc + 1
                    self._mask[i] = self._mask_at(i)
        return changed

    def check_costs(self, algorithm: str, *, sums_only: bool = False) -> None:
        """Grid costs are always 1 or √2: nothing to check."""

    def heuristic_function(self, goal: Cell, heuristic="default") -> Callable[[int], float]:
        """``h(flat index)`` for ``goal``: a name, a callable on cells, or a table of cells.

        A table ``{(row, col): h}`` needs a value for every free cell; every
        value (a table's, or what a function returns) must be a finite number >= 0.
        """
        goal = self.require_cell(goal, "goal")
        gi = self.index(goal)
        gr, gc = divmod(gi, self._w)
        w = self._w
        if heuristic is None or isinstance(heuristic, str) and heuristic == "default":
            heuristic = "manhattan" if self.connectivity == 4 else "octile"
        if isinstance(heuristic, str):
            if heuristic not in HEURISTICS:
                raise HeuristicError(
                    f"unknown grid heuristic {shown(heuristic)}; choose one of {', '.join(HEURISTICS)} "
                    "or pass a function of a (row, col) cell"
                )
        elif isinstance(heuristic, Mapping):
            return self._heuristic_table(heuristic).__getitem__
        elif callable(heuristic):
            accepts("the heuristic", heuristic, 1,
                    "write it as def h(cell): r, c = cell; return ...", error=HeuristicError)
            return checked_heuristic(heuristic, self.node)
        else:
            raise HeuristicError(
                f"heuristic {shown(heuristic)} is not a name, table or function; use one of "
                f"{', '.join(HEURISTICS)}, a table {{(row, col): h}} or a function h((row, col))"
            )
        if heuristic == "zero":
            return lambda i: 0.0
        # Speed: |row - goal row| and |col - goal col| looked up in two short tables
        # (one entry per row, per column) instead of computed at every call; both
        # are slices of one shared table (a replanner makes them at every move).
        n = max(self.shape[0] + 2, w)
        away = _away(n)
        rows_away = away[n - gr:n - gr + self.shape[0] + 2]
        cols_away = away[n - gc:n - gc + w]
        if heuristic == "manhattan":
            return lambda i: rows_away[i // w] + cols_away[i % w]
        if heuristic == "chebyshev":
            return lambda i: max(rows_away[i // w], cols_away[i % w])
        if heuristic == "euclidean":
            return lambda i: math.hypot(rows_away[i // w], cols_away[i % w])
        if heuristic == "octile":
            k = SQRT2 - 1.0

            def octile(i: int) -> float:
                dr = rows_away[i // w]
                dc = cols_away[i % w]
                # max(dr, dc) + k * min(dr, dc), without the two calls
                return dr + k * dc if dr > dc else dc + k * dr

            return octile
        raise AssertionError(heuristic)  # every name is handled above

    def _heuristic_table(self, table: Mapping) -> dict:
        """A table ``{(row, col): h}`` checked and keyed by flat index."""
        out = {}
        for cell, value in table.items():
            cell = self.require_cell(cell, "the heuristic table's cell")
            out[self.index(cell)] = heuristic_value(cell, value)
        missing = [c for c in self.free_cells if self.index(c) not in out]
        if missing:
            more = f" and {len(missing) - 8} more" if len(missing) > 8 else ""
            raise HeuristicError(
                f"the heuristic table has no value for {', '.join(map(str, missing[:8]))}{more}; "
                "give h for every free cell (0 for the goal), or use a name such as 'octile' "
                "or a function h((row, col))"
            )
        return out

    def heuristic_warning(self, heuristic) -> str | None:
        """Why ``heuristic`` may overestimate with these moves, or None if it never does.

        Only a name can be judged here; for a function or a table (which only a
        search can judge: :func:`~lecturekit.search.check_heuristic`) this is None.
        """
        if isinstance(heuristic, str):
            if heuristic != "default" and heuristic not in HEURISTICS:
                raise HeuristicError(
                    f"unknown grid heuristic {shown(heuristic)}; choose one of {', '.join(HEURISTICS)}"
                )
        elif not (heuristic is None or callable(heuristic) or isinstance(heuristic, Mapping)):
            raise HeuristicError(
                f"heuristic {shown(heuristic)} is not a name, table or function; use one of "
                f"{', '.join(HEURISTICS)}"
            )
        if heuristic == "manhattan" and self.connectivity == 8:
            return ("Manhattan distance overestimates when diagonal moves are allowed "
                    "(one diagonal step costs √2 < 2): it is not admissible with 8-connected "
                    "moves, so A* may return a longer path. Use octile for 8-connected grids.")
        return None

    # ------------------------------------------------------------------ text and interop
    def to_text(self, path: Iterable[Cell] = (), marks: dict | None = None) -> str:
        """The map as text (``#``, ``.``, ``S``, ``G``), with ``*`` on ``path`` cells.

        ``marks`` is ``{(row, col): character}``, one character each.
        """
        path = [] if path is None else _cell_list("path", path, self.shape)
        if marks is None:
            marks = {}
        if not isinstance(marks, Mapping):
            raise InvalidInputError(
                f"marks must be a dict {{(row, col): character}}, got {shown(marks)}; e.g. {{(0, 1): 'x'}}"
            )
        checked = {}
        for cell, ch in marks.items():
            cell = self.require_cell(cell, "marks: cell")
            if not isinstance(ch, str) or len(ch) != 1:
                raise InvalidInputError(
                    f"marks[{cell}] = {shown(ch)}; mark a cell with one character, e.g. 'x'"
                )
            checked[cell] = ch
        rows = [["#" if b else "." for b in row] for row in self._occ]
        for r, c in path:
            rows[r][c] = "*"
        for cell, ch in checked.items():
            rows[cell[0]][cell[1]] = ch
        if self.start is not None:
            rows[self.start[0]][self.start[1]] = "S"
        if self.goal is not None:
            rows[self.goal[0]][self.goal[1]] = "G"
        return "\n".join("".join(r) for r in rows)

    def to_networkx(self):
        """The free cells as a networkx graph with ``weight`` 1 or √2."""
        import networkx as nx

        G = nx.Graph()
        for cell in self.free_cells:
            G.add_node(cell)
            for j, c in self.index_neighbors(self.index(cell)):
                G.add_edge(cell, self.node(j), weight=c)
        return G


def _not_a_cell(role: str, cell, shape) -> str:
    rows, cols = shape
    return (f"{role} {shown(cell)} is not a cell of this {rows}x{cols} grid; "
            f"give (row, col) with 0 <= row < {rows} and 0 <= col < {cols}")


def _cell_list(name: str, cells, shape, method: str | None = None) -> list[Cell]:
    """``cells`` checked as a list of ``(row, col)`` cells on a grid of ``shape``."""
    one = _as_cell(cells)
    if one is not None:  # a single cell where a list of them is wanted
        call = f"{method}([{one}])" if method else f"{name}=[{one}]"
        raise InvalidInputError(
            f"{name} must be a list of cells, got the single cell {shown(cells)}; "
            f"pass a list of cells, e.g. {call}"
        )
    cells = items(name, cells, "pass a list of (row, col) cells, e.g. [(1, 2), (1, 3)]")
    out = []
    for cell in cells:
        checked = _as_cell(cell)
        if checked is None or not (0 <= checked[0] < shape[0] and 0 <= checked[1] < shape[1]):
            raise NodeNotFoundError(_not_a_cell(f"{name}: cell", cell, shape))
        out.append(checked)
    return out


# ---------------------------------------------------------------------- speed-ups
@functools.lru_cache(maxsize=16)
def _away(n: int) -> list:
    """``abs(k - n)`` for ``k = 0 .. 2n``: ``_away(n)[n - g + r]`` is ``abs(r - g)``."""
    return [abs(k - n) for k in range(2 * n + 1)]


@functools.lru_cache(maxsize=64)
def _move_table(w: int, connectivity: int, closed: float | None = None) -> tuple:
    """For each bit pattern of open moves (see ``GridMap._mask_at``), its
    ``(offset, cost)`` pairs in neighbour order: N, E, S, W, NE, SE, SW, NW.

    ``w`` is the padded width.  ``closed=None`` leaves the closed moves out;
    otherwise they are listed too, with this cost.
    """
    moves = [(-w, 1.0), (1, 1.0), (w, 1.0), (-1, 1.0)]
    if connectivity == 8:
        moves += [(-w + 1, SQRT2), (w + 1, SQRT2), (w - 1, SQRT2), (-w - 1, SQRT2)]
    return tuple(
        tuple((d, c) if bits >> k & 1 else (d, closed)
              for k, (d, c) in enumerate(moves) if closed is not None or bits >> k & 1)
        for bits in range(1 << len(moves))
    )


@functools.lru_cache(maxsize=64)
def _movers(w: int, connectivity: int, closed: float | None = None) -> tuple:
    """For each bit pattern of open moves, a function ``i -> [(i + d, cost), ...]``.

    Made once per (padded width, connectivity, closed) and shared by every
    grid of that width; ``closed`` as in :func:`_move_table`.
    """
    return tuple(_mover(moves) for moves in _move_table(w, connectivity, closed))


def _mover(moves: tuple) -> Callable[[int], list]:
    def neighbors(i: int) -> list:
        return [(i + d, cost) for d, cost in moves]

    return neighbors


def _moves_mask(padded: np.ndarray, connectivity: int) -> bytearray:
    """``GridMap._mask_at`` for every cell of the padded free map at once.

    ``padded`` is 1 where a cell is free, with a border of 0s; border cells get
    no moves (no search ever stands on one).
    """
    free = padded.astype(bool)
    mask = np.zeros(padded.shape, dtype=np.uint8)
    n, e, s, w = (free[:-2, 1:-1], free[1:-1, 2:], free[2:, 1:-1], free[1:-1, :-2])
    sides = [n, e, s, w]
    if connectivity == 8:
        sides += [free[:-2, 2:] & n & e, free[2:, 2:] & s & e,  # NE, SE
                  free[2:, :-2] & s & w, free[:-2, :-2] & n & w]  # SW, NW
    inner = mask[1:-1, 1:-1]
    for k, open_ in enumerate(sides):
        inner |= open_.astype(np.uint8) << k
    inner *= free[1:-1, 1:-1]  # an obstacle has no moves
    return bytearray(mask.tobytes())
