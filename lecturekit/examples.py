"""The lecture's worked examples, ready to search, with their expected answers.

The data is ``lecturekit/data/lecture_examples.json``: the edges with the
evidence for each cost, the neighbour order the reference traces used, the
heuristic, positions for drawing, and the expected answers checked against
the transcript.  Where edges are reconstructed, ``note`` says so.  The OPEN
lists of ``expected`` are in the order lecturekit's searches pop them: the
smallest f, then the larger g, then first in (so they match every trace and
widget, e.g. H before B at f = 15 after A..N's first step).

>>> ex = dijkstra_af()
>>> ex.start, ex.goal, ex.expected["path"], ex.expected["cost"]
('A', 'F', ['A', 'C', 'D', 'F'], 5)
>>> astar_an().edges_status
'reconstructed'
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import cache
from importlib import resources
from typing import Any

from lecturekit._validate import boolean
from lecturekit.graphs import Graph
from lecturekit.grids import GridMap

__all__ = [
    "Example", "dijkstra_af", "astar_sg", "astar_sg_overestimate", "astar_an",
    "DStarScenario", "dstar_grid", "CubicExample", "cubic_20_68", "load_json",
]


@cache
def load_json() -> dict:
    """The raw example data shipped with the package."""
    text = resources.files("lecturekit").joinpath("data/lecture_examples.json").read_text("utf-8")
    return json.loads(text)


@dataclass
class Example:
    """One worked example: a graph, where to go, and what the lecture found."""

    id: str
    title: str
    algorithm: str
    graph: Graph
    start: Any
    goal: Any
    expected: dict
    note: str
    edges_status: str
    evidence: dict = field(default_factory=dict)  # (u, v) -> why this cost
    heuristic_check: dict | None = None

    @property
    def heuristic(self) -> dict:
        return dict(self.graph.heuristic)


def _example(idx: str, heuristic_overrides: dict | None = None) -> Example:
    data = next(e for e in load_json()["examples"] if e["id"] == idx)
    cost = {}
    for e in data["edges"]:
        cost[(e["u"], e["v"])] = cost[(e["v"], e["u"])] = e["w"]
    adjacency = {u: [(v, cost[(u, v)]) for v in nbrs] for u, nbrs in data["adjacency_order"].items()}
    h = dict(data["heuristic"] or {})
    h.update(heuristic_overrides or {})
    graph = Graph.from_adjacency(adjacency, heuristic=h or None,
                                 positions={n: tuple(p) for n, p in data["positions"].items()},
                                 directed=data["directed"])
    return Example(
        id=data["id"], title=data["title"], algorithm=data["algorithm"], graph=graph,
        start=data["start"], goal=data["goal"], expected=data["expected"],
        note=data["edges_status_note"], edges_status=data["edges_status"],
        evidence={(e["u"], e["v"]): e["evidence"] for e in data["edges"]},
        heuristic_check=data.get("heuristic_check"),
    )


def dijkstra_af() -> Example:
    """Dijkstra's table method on A..F (all 8 costs follow from the lecture)."""
    return _example("ex1_dijkstra_table")


def astar_sg(admissible: bool = False) -> Example:
    """A* on S..G as the lecture gives it (h(D) = 6 overestimates the true 2).

    ``admissible=True`` uses h(D) = 2 instead: the same expansions and the same
    path, but not the same trace (f(D) = 5 + 2 = 7 ties B's 7, and D, the larger
    g, stands ahead of B on OPEN from step 3 on).
    """
    admissible = boolean("admissible", admissible,
                         "pass admissible=True for h(D) = 2, or False for the lecture's h(D) = 6")
    return _example("ex2_astar_SG", {"D": 2} if admissible else None)


def astar_sg_overestimate() -> Example:
    """S..G with h(C) = 11 (true cost 4): now the overestimate makes A* return S-G, cost 12.

    Not in the lecture: built to show what admissibility protects against.
    """
    ex = _example("ex2_astar_SG", {"C": 11})
    ex.id = "ex2_astar_SG_overestimate"
    ex.title = "A* on S..G with h(C) = 11: an overestimate that changes the answer"
    ex.note = ("Not from the lecture. h(C) is raised from 2 to 11, above C's true cost to G (4); "
               "A* then expands G through the direct edge S-G before C and returns cost 12.")
    ex.expected = {"path": ["S", "G"], "cost": 12, "optimal_cost": 6}
    return ex


def astar_an() -> Example:
    """A* on A..N; the edge costs are a reconstruction consistent with the lecture."""
    return _example("ex3_astar_AN")


@dataclass
class DStarScenario:
    """A robot on a grid that discovers obstacles on its path and replans.

    ``grid`` is the map the robot knows at the start; each discovery says
    where the robot stands when it senses new obstacle cells.
    """

    grid: GridMap
    start: tuple
    goal: tuple
    discoveries: list  # [{"at": cell, "blocked": [cells]}, ...]
    note: str

    def true_grid(self) -> GridMap:
        """The map as it really is (every discovery applied)."""
        g = self.grid.copy()
        for d in self.discoveries:
            g.set_blocked(d["blocked"])
        return g


def dstar_grid(connectivity: int = 8) -> DStarScenario:
    """A small D* scenario: the straight way to G is walled off as the robot approaches.

    >>> sc = dstar_grid()
    >>> sc.grid.to_text().splitlines()
    ['........', '.S....G.', '........', '...##...', '........']
    >>> sc.discoveries[0]["at"], sc.discoveries[0]["blocked"]
    ((1, 2), [(0, 4), (1, 4), (2, 4)])
    """
    grid = GridMap.from_text("""
        ........
        .S....G.
        ........
        ...##...
        ........""", connectivity=connectivity)
    return DStarScenario(
        grid=grid, start=grid.start, goal=grid.goal,
        discoveries=[{"at": (1, 2), "blocked": [(0, 4), (1, 4), (2, 4)]}],
        note=("Not from the lecture, which shows D* only on slides: a wall across the robot's "
              "straight path is sensed when the robot is two cells from it; the arc costs into "
              "those cells rise to infinity and D* repairs the path around the wall."),
    )


@dataclass
class CubicExample:
    theta0: float
    thetaf: float
    tf: float
    expected: dict


def cubic_20_68() -> CubicExample:
    """The lecture's cubic: 20° to 68° in 4 s, at rest at both ends."""
    d = load_json()["cubic_example"]
    return CubicExample(d["theta0_deg"], d["thetaf_deg"], d["tf_s"], d)
