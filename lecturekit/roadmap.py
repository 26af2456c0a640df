"""A visibility graph: the roadmap the lecture starts from, ready for A*.

The lecture opens with a map of polygon obstacles, a start and a goal, and
joins "each of these vertices by straight lines": every pair of points that
can *see* each other (the straight segment between them does not pass
through an obstacle) is joined by an edge as long as the segment.  The
shortest way round polygon obstacles runs along such segments, so searching
this graph with A* (Euclidean distance to the goal as the heuristic) gives
the shortest collision-free path.

Two points see each other when the segment between them

1. does not *cross* an edge of any obstacle (:func:`segments_cross`: the two
   segments pass through each other, each one's ends on opposite sides of the
   other), and
2. does not run *inside* an obstacle: split the segment at every obstacle
   vertex it touches and test the middle of each piece
   (:func:`point_in_polygon`).  This catches a diagonal through a polygon
   and a segment that enters an obstacle exactly at a corner.

Sliding along an obstacle's edge or touching its corner is allowed: the
robot is a point and obstacles are closed sets it may graze.

Nodes are named ``"S"`` and ``"G"`` and, for the k-th polygon, ``"A1"``,
``"A2"``, … (``"B1"``, … for the next one) in the order its vertices are given.

Examples
--------
>>> square = [(1, -1), (3, -1), (3, 1), (1, 1)]
>>> g = visibility_graph([square], start=(0, 0), goal=(4, 0))
>>> g.nodes
['S', 'A1', 'A2', 'A3', 'A4', 'G']
>>> g.has_edge("S", "G")          # the segment S-G runs through the square
False
>>> from lecturekit.search import astar
>>> r = astar(g, "S", "G")
>>> r.path, round(r.cost, 4)
(['S', 'A1', 'A2', 'G'], 4.8284)
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from string import ascii_uppercase
from typing import Any

import numpy as np

from lecturekit._validate import boolean, integer, is_real, shown
from lecturekit.errors import BlockedCellError, InvalidInputError
from lecturekit.graphs import Graph

__all__ = [
    "visibility_graph",
    "visible",
    "segments_cross",
    "point_in_polygon",
    "orientation",
    "polygon_names",
    "plot_roadmap",
]

Point = tuple[float, float]

#: Two numbers closer than this (relative to the map's size) count as equal.
_EPS = 1e-9
#: Coordinates are at most this large: products of two of them must not overflow.
_MAX_COORDINATE = 1e100
#: Points whose coordinates are all smaller than this (and not all 0) are refused by the
#: tests that compare with a tolerance: its square would underflow.
_MIN_SCALE = 1e-100
#: Most polygons :func:`polygon_names` names.
_MAX_POLYGONS = 100_000


# ---------------------------------------------------------------------- checks at the door
def _check_point(value: Any, what: str) -> Point:
    """``value`` as an ``(x, y)`` pair of floats, or an error that names it."""
    pair = value.tolist() if isinstance(value, np.ndarray) and value.shape == (2,) else value
    if not isinstance(pair, (tuple, list)) or len(pair) != 2 or not all(map(is_real, pair)):
        raise InvalidInputError(f"{what} is {shown(value)}; give an (x, y) pair of numbers")
    try:
        x, y = float(pair[0]), float(pair[1])
    except OverflowError:  # an int beyond float range
        raise InvalidInputError(
            f"{what} is {shown(value)}; its coordinates are too large to compute with: give "
            f"numbers of at most {_MAX_COORDINATE:g} in size"
        ) from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise InvalidInputError(
            f"{what} is {shown(value)}; its coordinates must be finite numbers"
        )
    if max(abs(x), abs(y)) > _MAX_COORDINATE:
        raise InvalidInputError(
            f"{what} is {shown(value)}; its coordinates must be at most {_MAX_COORDINATE:g} in "
            "size (beyond that their products overflow): choose a unit that keeps them near 1"
        )
    return (x, y)


def _point(value: Any, what: str) -> Point:
    """:func:`_check_point`, fast for a point that has been checked (a tuple of two floats)."""
    if value.__class__ is tuple and len(value) == 2:
        x, y = value
        if (x.__class__ is float and y.__class__ is float
                and -_MAX_COORDINATE <= x <= _MAX_COORDINATE
                and -_MAX_COORDINATE <= y <= _MAX_COORDINATE):
            return value
    return _check_point(value, what)


class _Polygon(list):
    """A polygon's corners that passed :func:`_polygon` (so they are not checked again)."""


class _Polygons(list):
    """Polygons that passed :func:`_polygons`."""


def _scale(points: Sequence[Point]) -> float:
    """The size of a set of points: their largest coordinate in magnitude."""
    return max(abs(c) for pt in points for c in pt)


def _check_scale(points: Sequence[Point], what: str) -> float:
    scale = _scale(points)
    if 0 < scale < _MIN_SCALE:
        raise InvalidInputError(
            f"{what} are all within {scale:.3g} of (0, 0), too small to compare with a "
            f"tolerance (the smallest size lecturekit computes with is {_MIN_SCALE:g}); "
            "choose a unit that makes the coordinates larger"
        )
    return scale


def _polygon(poly: Any, what: str = "polygon") -> _Polygon:
    """A polygon checked: at least 3 distinct corners, an area, edges that do not cross."""
    if isinstance(poly, _Polygon):
        return poly
    if isinstance(poly, np.ndarray) and poly.ndim == 2:
        poly = list(poly)
    fix = "give at least 3 (x, y) corners in order round the polygon"
    if isinstance(poly, (str, bytes, Mapping)) or not isinstance(poly, Sequence) or len(poly) < 3:
        raise InvalidInputError(f"{what} is {shown(poly)}; {fix}")
    pts = [_point(v, f"corner {i} of {what}") for i, v in enumerate(poly)]
    n = len(pts)
    for i in range(n):
        j = (i + 1) % n
        if pts[i] == pts[j]:
            raise InvalidInputError(
                f"corner {j} of {what} repeats corner {i}, {pts[i]}; give each corner once "
                "(do not repeat the first corner at the end)"
            )
    scale = _check_scale(pts, f"the corners of {what}")
    for i in range(n):  # an edge must not run back along the one before it
        a, b, c = pts[i - 1], pts[i], pts[(i + 1) % n]
        folds = (_side(orientation(a, b, c), scale) == 0
                 and (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]) < 0)
        if folds and n > 3:
            raise InvalidInputError(
                f"{what} doubles back on itself at corner {i}, {b}: the edges before and after "
                "it run along one line in opposite directions; leave that corner out"
            )
    for i in range(n):  # two edges that do not share a corner must not meet
        for j in range(i + 2, n):
            if i == 0 and j == n - 1:
                continue
            a, b, c, d = pts[i], pts[i + 1], pts[j], pts[(j + 1) % n]
            if (segments_cross(a, b, c, d) or _on_segment(a, c, d, scale)
                    or _on_segment(b, c, d, scale) or _on_segment(c, a, b, scale)
                    or _on_segment(d, a, b, scale)):
                raise InvalidInputError(
                    f"{what} is not a simple polygon: its edge from corner {i} to corner {i + 1} "
                    f"meets the edge from corner {j} to corner {(j + 1) % n}; list the corners "
                    "in order round the obstacle, so that its edges never cross"
                )
    area2 = sum(orientation(pts[0], pts[i], pts[i + 1]) for i in range(1, n - 1))
    if abs(area2) <= _EPS * scale * scale:
        raise InvalidInputError(
            f"{what} has no area (its corners lie on one line, or so nearly that twice its "
            f"area, {area2:.3g}, is within rounding of 0); give the corners of a real obstacle"
        )
    return _Polygon(pts)


def _polygons(polygons: Any) -> _Polygons:
    if isinstance(polygons, _Polygons):
        return polygons
    if isinstance(polygons, np.ndarray) and polygons.ndim == 3:
        polygons = list(polygons)
    fix = "each a list of (x, y) corners"
    if isinstance(polygons, (str, bytes, Mapping)) or not isinstance(polygons, Sequence):
        raise InvalidInputError(
            f"polygons must be a list of polygons, {fix}, got {shown(polygons)}"
        )
    if polygons and all(
        isinstance(v, (tuple, list)) and len(v) == 2 and all(map(is_real, v)) for v in polygons
    ):
        raise InvalidInputError(
            f"polygons must be a list of polygons, {fix}, got what looks like one polygon, "
            f"{shown(polygons)}; wrap it in a list: [polygon]"
        )
    return _Polygons(_polygon(poly, f"polygon {k}") for k, poly in enumerate(polygons))


# ---------------------------------------------------------------------- the geometry
def orientation(a: Point, b: Point, c: Point) -> float:
    """Twice the signed area of the triangle a, b, c.

    > 0: c lies to the left of the line a→b (counter-clockwise turn),
    < 0: to the right, 0: on the line.

    >>> orientation((0, 0), (1, 0), (0, 1)), orientation((0, 0), (1, 0), (2, 0))
    (1.0, 0.0)
    """
    a, b, c = _point(a, "a"), _point(b, "b"), _point(c, "c")
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def _side(value: float, scale: float) -> int:
    """The sign of an orientation, with values within rounding of 0 counted as 0.

    ``scale`` is the size of the points (a length); an orientation is an area.
    """
    if abs(value) <= _EPS * scale * scale:
        return 0
    return 1 if value > 0 else -1


def segments_cross(p: Point, q: Point, a: Point, b: Point) -> bool:
    """True when segment p–q and segment a–b pass through each other.

    "Through" means a proper crossing: p and q lie strictly on opposite sides
    of the line a–b, *and* a and b strictly on opposite sides of the line p–q.
    Segments that only touch (an end on the other segment) or overlap along a
    line do not cross; :func:`visible` deals with those by its inside test.

    >>> segments_cross((0, 0), (2, 2), (0, 2), (2, 0))   # an X
    True
    >>> segments_cross((0, 0), (1, 1), (1, 1), (2, 0))   # a V: they only touch
    False
    >>> segments_cross((0, 0), (2, 0), (1, 0), (3, 0))   # overlapping on one line
    False
    """
    p, q, a, b = _point(p, "p"), _point(q, "q"), _point(a, "a"), _point(b, "b")
    scale = _check_scale((p, q, a, b), "the points p, q, a, b")
    d1 = _side(orientation(a, b, p), scale)
    d2 = _side(orientation(a, b, q), scale)
    d3 = _side(orientation(p, q, a), scale)
    d4 = _side(orientation(p, q, b), scale)
    return d1 * d2 < 0 and d3 * d4 < 0


def _on_segment(x: Point, a: Point, b: Point, scale: float) -> bool:
    """True when point x lies on the closed segment a–b (points of size ``scale``)."""
    if _side(orientation(a, b, x), scale) != 0:
        return False
    return (min(a[0], b[0]) - _EPS * scale <= x[0] <= max(a[0], b[0]) + _EPS * scale
            and min(a[1], b[1]) - _EPS * scale <= x[1] <= max(a[1], b[1]) + _EPS * scale)


def point_in_polygon(x: Point, polygon: Sequence[Point]) -> bool:
    """True when x lies strictly inside the polygon (a point on its boundary is not inside).

    Ray casting: count how often a ray from x to the right crosses the
    polygon's edges; an odd count means inside.

    >>> square = [(0, 0), (2, 0), (2, 2), (0, 2)]
    >>> point_in_polygon((1, 1), square), point_in_polygon((2, 1), square), point_in_polygon((3, 1), square)
    (True, False, False)
    """
    x, polygon = _point(x, "x"), _polygon(polygon)
    scale = max(abs(x[0]), abs(x[1]), _scale(polygon))
    n = len(polygon)
    inside = False
    for i in range(n):
        a, b = polygon[i], polygon[(i + 1) % n]
        if _on_segment(x, a, b, scale):
            return False
        if (a[1] > x[1]) != (b[1] > x[1]):  # this edge spans the ray's height
            x_cross = a[0] + (x[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
            if x_cross > x[0]:
                inside = not inside
    return inside


def visible(p: Point, q: Point, polygons: Sequence[Sequence[Point]]) -> bool:
    """True when the straight segment p–q stays out of every obstacle's interior.

    >>> square = [(1, -1), (3, -1), (3, 1), (1, 1)]
    >>> visible((0, 0), (4, 0), [square]), visible((0, 0), (1, 1), [square])
    (False, True)
    >>> visible((1, -1), (3, 1), [square])    # a diagonal of the square itself
    False
    """
    p, q, polygons = _point(p, "p"), _point(q, "q"), _polygons(polygons)
    # 1. a proper crossing with any obstacle edge blocks the view
    for poly in polygons:
        n = len(poly)
        for i in range(n):
            if segments_cross(p, q, poly[i], poly[(i + 1) % n]):
                return False
    # 2. no crossings left: the segment can only enter an obstacle at a vertex it touches.
    #    Split it there and test the middle of each piece.
    scale = _scale((p, q))
    length2 = (q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2
    cuts = [0.0, 1.0]
    for poly in polygons:
        for v in poly:
            if length2 > 0 and _on_segment(v, p, q, max(scale, abs(v[0]), abs(v[1]))):
                cuts.append(((v[0] - p[0]) * (q[0] - p[0]) + (v[1] - p[1]) * (q[1] - p[1])) / length2)
    cuts.sort()
    for s0, s1 in zip(cuts, cuts[1:]):
        if s1 - s0 <= _EPS:
            continue
        s = (s0 + s1) / 2
        middle = (p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1]))
        if any(point_in_polygon(middle, poly) for poly in polygons):
            return False
    return True


# ---------------------------------------------------------------------- building the graph
def polygon_names(count: int) -> list[str]:
    """Vertex-name prefixes: ``"A"``, ``"B"``, … then ``"P27."``, ``"P28."``, …

    ``count`` is a whole number from 0 to 100,000.
    """
    count = integer("count", count, "give the number of polygons", minimum=0,
                    maximum=_MAX_POLYGONS)
    return [ascii_uppercase[k] if k < 26 else f"P{k + 1}." for k in range(count)]


def visibility_graph(polygons, start, goal) -> Graph:
    """The visibility graph of polygon obstacles, with the start and the goal.

    Parameters
    ----------
    polygons : list of lists of (x, y)
        Each obstacle's corners in order round it (either direction).
        Polygons should not overlap; a corner inside another obstacle is left out.
    start, goal : (x, y)
        Must not lie inside an obstacle (on its boundary is fine).

    Returns
    -------
    Graph
        Undirected.  Nodes ``"S"``, the corners (``"A1"``, …) and ``"G"``;
        an edge joins every pair of nodes that see each other, with its
        Euclidean length as cost; ``positions`` holds every node's (x, y) and
        ``heuristic`` its straight-line distance to the goal (admissible: no
        path is shorter than the straight line).

    Raises
    ------
    InvalidInputError
        A polygon with fewer than 3 corners, a repeated corner, no area or
        edges that cross; a point that is not an (x, y) pair of finite
        numbers of at most 1e100 in size; a polygon whose corners all lie
        within 1e-100 of the origin.
    BlockedCellError
        The start or the goal lies inside an obstacle.
    """
    polys = _polygons(polygons)
    start = _point(start, "start")
    goal = _point(goal, "goal")
    for role, pt in (("start", start), ("goal", goal)):
        for k, poly in enumerate(polys):
            if point_in_polygon(pt, poly):
                raise BlockedCellError(
                    f"{role} {pt} lies inside polygon {k}; move it outside every obstacle"
                )

    positions: dict[str, Point] = {"S": start}
    for prefix, poly in zip(polygon_names(len(polys)), polys):
        for i, v in enumerate(poly, start=1):
            if not any(point_in_polygon(v, other) for other in polys if other is not poly):
                positions[f"{prefix}{i}"] = v
    positions["G"] = goal

    names = list(positions)
    edges = []
    for i, u in enumerate(names):
        for v in names[i + 1:]:
            p, q = positions[u], positions[v]
            if p != q and visible(p, q, polys):
                edges.append((u, v, math.dist(p, q)))
    heuristic = {n: math.dist(xy, goal) for n, xy in positions.items()}
    return Graph.from_edges(edges, nodes=names, positions=positions, heuristic=heuristic)


# ---------------------------------------------------------------------- drawing
def plot_roadmap(polygons, graph: Graph | None = None, path: Sequence = (), ax=None,
                 labels: bool = True):
    """Draw the obstacles, the graph's edges (thin grey) and a path (thick), on ``ax``.

    Parameters
    ----------
    polygons : list of lists of (x, y)
        The obstacles, as for :func:`visibility_graph`.
    graph : Graph, optional
        A graph whose every node has a position, e.g. from :func:`visibility_graph`.
    path : list of nodes, optional
        Nodes of ``graph`` (so it needs the graph), e.g. ``astar(graph, "S", "G").path``.
    ax : matplotlib Axes, optional
        Where to draw; a new pyplot figure if omitted.
    labels : bool
        Write each node's name beside it.

    Returns the axes.  Does not call ``plt.show()``.
    """
    from lecturekit.plotting.style import check_axes as _check_axes

    polys = _polygons(polygons)
    if graph is not None:
        if not isinstance(graph, Graph):
            raise InvalidInputError(
                f"graph must be a lecturekit Graph (or None), got {shown(graph)}; "
                "build it with visibility_graph(polygons, start, goal)"
            )
        unplaced = [n for n in graph.nodes if n not in graph.positions]
        if unplaced:
            raise InvalidInputError(
                f"graph has no position for node {unplaced[0]!r}; draw a graph whose nodes all "
                "have positions, e.g. from visibility_graph()"
            )
    if path is None:
        path = ()
    if isinstance(path, (str, bytes, Mapping)) or not isinstance(path, Sequence):
        raise InvalidInputError(
            f"path must be a list of node names, got {shown(path)}; e.g. astar(graph, 'S', 'G').path"
        )
    if path and graph is None:
        raise InvalidInputError(
            f"path {shown(path)} needs the graph it runs on; pass graph= as well"
        )
    path = [graph.require_node(n, "path node") for n in path] if path else []
    labels = boolean("labels", labels)
    ax = _check_axes("ax", ax)
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(6, 4.5))
    from matplotlib.patches import Polygon as PolygonPatch

    for poly in polys:
        ax.add_patch(PolygonPatch(poly, closed=True, facecolor="0.75", edgecolor="0.3", zorder=1))
    if graph is not None:
        pos = graph.positions
        for u, v, _ in graph.edges():
            (x0, y0), (x1, y1) = pos[u], pos[v]
            ax.plot([x0, x1], [y0, y1], color="0.6", linewidth=0.7, zorder=2)
        if len(path) > 1:
            xs, ys = zip(*(pos[n] for n in path))
            ax.plot(xs, ys, color="tab:red", linewidth=2.5, zorder=4, label="path")
        for n, (x, y) in pos.items():
            colour = "tab:green" if n == "S" else "tab:blue" if n == "G" else "k"
            ax.plot([x], [y], "o", color=colour, markersize=6 if n in ("S", "G") else 3, zorder=5)
            if labels:
                ax.annotate(n, (x, y), textcoords="offset points", xytext=(3, 3), fontsize=8)
    ax.set_aspect("equal")
    ax.autoscale_view()
    return ax
