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

import numpy as np

from lecturekit.grids import SQRT2

__all__ = ["grid_distances", "grid_heuristic", "grid_checks"]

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


def grid_heuristic(grid, goal, heuristic, h, flat: np.ndarray) -> tuple[np.ndarray, list]:
    """``h`` of each padded flat index in ``flat`` as the search computes it: as an
    array, and as the list of the numbers themselves (whole numbers stay ints)."""
    if heuristic is None or isinstance(heuristic, str):
        name = heuristic
        if name is None or name == "default":
            name = "manhattan" if grid.connectivity == 4 else "octile"
        w = grid.shape[1] + 2
        dr = np.abs(flat // w - 1 - goal[0])
        dc = np.abs(flat % w - 1 - goal[1])
        if name == "manhattan":
            values = dr + dc  # (whole numbers, as the search's)
        elif name == "chebyshev":
            values = np.maximum(dr, dc)
        elif name == "euclidean":  # a correctly rounded root of a whole number: = math.hypot
            values = np.sqrt((dr * dr + dc * dc).astype(float))
        elif name == "octile":
            k = SQRT2 - 1.0
            values = np.where(dr > dc, dr + k * dc, dc + k * dr)
        else:  # "zero"
            values = np.zeros(flat.size)
        return values.astype(float), values.tolist()
    numbers = [h(i) for i in flat.tolist()]  # a table or a function: cell by cell
    return np.array(numbers, dtype=float), numbers


def grid_checks(grid, goal, heuristic, h):
    """``(h, true_cost, overestimates, inconsistent)`` as :class:`HeuristicReport` holds them."""
    flat, bits = _padded(grid)
    w = grid.shape[1] + 2
    cells = list(zip((flat // w - 1).tolist(), (flat % w - 1).tolist()))
    hv, h_list = grid_heuristic(grid, goal, heuristic, h, flat)
    dist = grid_distances(grid, goal)
    true = dist[flat]
    true_list = true.tolist()
    over = np.flatnonzero((hv > true + 1e-9) & (true < INF)).tolist()
    overestimates = [(cells[i], h_list[i], true_list[i]) for i in over]
    # every open move u -> v with h(u) > c(u, v) + h(v), in the order of u, then of its moves
    h_pad = np.zeros(bits.size)
    h_pad[flat] = hv
    position = np.full(bits.size, -1)
    position[flat] = np.arange(flat.size)
    moves = _moves(grid)
    bad = np.zeros((flat.size, len(moves)), dtype=bool)
    open_moves = bits[flat]
    for k, (bit, offset, cost) in enumerate(moves):
        bad[:, k] = ((open_moves & bit) != 0) & (hv > (cost + h_pad[flat + offset]) + 1e-9)
    inconsistent = []
    for i, k in zip(*(a.tolist() for a in np.nonzero(bad))):
        _, offset, cost = moves[k]
        j = position[flat[i] + offset]
        inconsistent.append((cells[i], cells[j], cost, h_list[i], h_list[j]))
    return dict(zip(cells, h_list)), dict(zip(cells, true_list)), overestimates, inconsistent
