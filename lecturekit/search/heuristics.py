"""``check_heuristic`` on a grid, with numpy: every cell at once.

The true cost from each cell to the goal is one Dijkstra from the goal (grid
moves are symmetric), run in *buckets*: every move costs at least 1, so all
cells whose cost lies in ``[b, b + 1)`` are final once the buckets before
``b`` are done (none can be reached from another in the same bucket), and a
bucket is relaxed all at once, as arrays.  The costs are exact (a sum of 1s
and √2s along a cheapest path; they may differ from the one-at-a-time
search's in the last bit, where two paths cost the same on paper).

A named heuristic is worked out for every cell as an array, with the same
arithmetic as ``GridMap.heuristic_function`` (so the same numbers); a table
or a function is asked cell by cell.  Then overestimates and inconsistent
moves are array comparisons.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from lecturekit.grids import SQRT2

__all__ = ["grid_distances", "grid_heuristic", "grid_checks", "CellValues"]

INF = math.inf


def _moves(grid) -> list[tuple[int, int, float]]:
    """``(bit, offset, cost)`` of each move of the grid's move table, in neighbour order."""
    table = grid.move_table()
    k = 4 if grid.connectivity == 4 else 8
    return [(1 << b, *table.moves[1 << b][0]) for b in range(k)]


def _padded(grid) -> tuple[np.ndarray, np.ndarray]:
    """The padded flat index of every free cell (row-major), and each cell's open moves."""
    rows, cols = grid.shape
    free = np.zeros((rows + 2, cols + 2), dtype=bool)
    free[1:-1, 1:-1] = ~grid.occupancy
    bits = np.frombuffer(bytes(grid.move_table().kind), dtype=np.uint8)
    return np.flatnonzero(free), bits


def grid_distances(grid, goal) -> np.ndarray:
    """The cheapest cost from every padded flat index to ``goal`` (``inf``: unreachable)."""
    _, bits = _padded(grid)
    moves = _moves(grid)
    move_bits = np.array([bit for bit, _, _ in moves], dtype=np.uint8)
    offsets = np.array([offset for _, offset, _ in moves])
    costs = np.array([cost for _, _, cost in moves])
    dist = np.full(bits.size, INF)
    settled = np.zeros(bits.size, dtype=bool)
    slot = np.zeros(bits.size, dtype=np.int64)  # (for keeping one copy of each cell)
    start = grid.index(goal)
    dist[start] = 0.0
    frontier = np.array([start])
    bucket = 0.0
    while frontier.size:
        d = dist[frontier]
        now = d < bucket + 1.0
        if not now.any():  # an empty bucket: go on to the next that holds a cell
            bucket = math.floor(d.min())
            continue
        cells = frontier[now]  # each cell once (one lowered twice was put here twice):
        order = np.arange(cells.size)
        slot[cells] = order
        cells = cells[slot[cells] == order]
        settled[cells] = True  # final: every cell that could lower them came before
        # every open move out of the bucket at once: (cell, move) pairs
        can = (bits[cells][:, None] & move_bits) != 0
        to = (cells[:, None] + offsets)[can]
        d_new = (dist[cells][:, None] + costs)[can]
        better = d_new < dist[to]
        to, d_new = to[better], d_new[better]
        np.minimum.at(dist, to, d_new)  # (a cell reached by two moves keeps the cheaper)
        frontier = np.concatenate((frontier[~now], to))
        frontier = frontier[~settled[frontier]]
        bucket += 1.0
    return dist


def _named(grid, goal, heuristic, flat: np.ndarray) -> np.ndarray:
    """A named heuristic of each padded flat index in ``flat``, as the search computes it (the
    same arithmetic as ``GridMap.heuristic_function``; Manhattan and Chebyshev stay whole numbers)."""
    name = heuristic
    if name is None or name == "default":
        name = "manhattan" if grid.connectivity == 4 else "octile"
    w = grid.shape[1] + 2
    dr = np.abs(flat // w - 1 - goal[0])
    dc = np.abs(flat % w - 1 - goal[1])
    if name == "manhattan":
        return dr + dc
    if name == "chebyshev":
        return np.maximum(dr, dc)
    if name == "euclidean":  # a correctly rounded root of a whole number: = math.hypot
        return np.sqrt((dr * dr + dc * dc).astype(float))
    if name == "octile":
        k = SQRT2 - 1.0
        return np.where(dr > dc, dr + k * dc, dc + k * dr)
    return np.zeros(flat.size)  # "zero"


def grid_heuristic(grid, goal, heuristic, h, flat: np.ndarray, as_list: bool = True):
    """``h`` of each padded flat index in ``flat`` as the search computes it: as a float
    array, and (``as_list``) as the list of the numbers themselves (whole numbers stay ints)."""
    if heuristic is None or isinstance(heuristic, str):
        values = _named(grid, goal, heuristic, flat)
        return values.astype(float), (values.tolist() if as_list else None)
    numbers = [h(i) for i in flat.tolist()]  # a table or a function: cell by cell
    return np.array(numbers, dtype=float), (numbers if as_list else None)


def _number(x):
    """A numpy scalar as the Python number it holds (anything else as it is)."""
    return x.item() if isinstance(x, np.generic) else x


class CellValues(Mapping):
    """``{(row, col): value}`` over a grid's free cells, read from arrays when asked.

    What ``check_heuristic`` returns as ``report.h`` and ``report.true_cost``
    on a grid: a read-only mapping that compares equal to the dict it stands
    for, without building that dict (on a 1000² map its 750 000 entries cost
    more than the whole check).  Values come out as Python numbers (whole
    numbers stay ints where the heuristic gave ints).
    """

    __slots__ = ("_flat", "_values", "_position", "_shape")

    def __init__(self, flat: np.ndarray, values, position: np.ndarray, shape) -> None:
        self._flat, self._values, self._position, self._shape = flat, values, position, shape

    def _at(self, i: int) -> tuple[int, int]:
        w = self._shape[1] + 2
        return int(self._flat[i] // w - 1), int(self._flat[i] % w - 1)

    def __getitem__(self, cell):
        try:
            r, c = cell
            inside = 0 <= r < self._shape[0] and 0 <= c < self._shape[1]
        except (TypeError, ValueError):
            raise KeyError(cell) from None
        i = self._position[(int(r) + 1) * (self._shape[1] + 2) + int(c) + 1] if inside else -1
        if i < 0:
            raise KeyError(cell)
        return _number(self._values[i])

    def __iter__(self):
        w = self._shape[1] + 2
        return zip((self._flat // w - 1).tolist(), (self._flat % w - 1).tolist())

    def __len__(self) -> int:
        return int(self._flat.size)

    def __repr__(self) -> str:
        return f"<{len(self)} cells: {{(row, col): value}}>"


def grid_checks(grid, goal, heuristic, h):
    """``(h, true_cost, overestimates, inconsistent)`` as :class:`HeuristicReport` holds them."""
    flat, bits = _padded(grid)
    position = np.full(bits.size, -1)
    position[flat] = np.arange(flat.size)
    named = heuristic is None or isinstance(heuristic, str)
    hv, numbers = grid_heuristic(grid, goal, heuristic, h, flat, as_list=not named)
    raw_h = _named(grid, goal, heuristic, flat) if named else numbers  # the numbers as h gave them
    dist = grid_distances(grid, goal)
    true = dist[flat]
    h_map = CellValues(flat, raw_h, position, grid.shape)
    true_map = CellValues(flat, true, position, grid.shape)
    cell = h_map._at
    over = np.flatnonzero((hv > true + 1e-9) & (true < INF)).tolist()
    overestimates = [(cell(i), _number(raw_h[i]), true[i].item()) for i in over]
    # every open move u -> v with h(u) > c(u, v) + h(v), in the order of u, then of its moves
    h_pad = np.zeros(bits.size)
    h_pad[flat] = hv
    moves = _moves(grid)
    bad = np.zeros((flat.size, len(moves)), dtype=bool)
    open_moves = bits[flat]
    for k, (bit, offset, cost) in enumerate(moves):
        bad[:, k] = ((open_moves & bit) != 0) & (hv > (cost + h_pad[flat + offset]) + 1e-9)
    inconsistent = []
    for i, k in zip(*(a.tolist() for a in np.nonzero(bad))):
        _, offset, cost = moves[k]
        j = position[flat[i] + offset]
        inconsistent.append((cell(i), cell(j), cost, _number(raw_h[i]), _number(raw_h[j])))
    return h_map, true_map, overestimates, inconsistent
