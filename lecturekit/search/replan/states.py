"""What a replanner holds at one moment: :class:`DStarState`, :class:`DStarLiteState`."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from lecturekit.errors import InvalidInputError

__all__ = ["ReplanState", "DStarState", "DStarLiteState", "NEW", "OPEN", "CLOSED", "obstacles_of"]

INF = math.inf
NEW, OPEN, CLOSED = "NEW", "OPEN", "CLOSED"


def obstacles_of(grid) -> list:
    """A grid's obstacle cells as ``(row, col)``."""
    return [(int(r), int(c)) for r, c in zip(*np.nonzero(grid.occupancy))]


@dataclass
class ReplanState:
    """What a replanner held at one moment (a step of its trace, or ``planner.state()``).

    Attributes
    ----------
    step : int or None
        The trace step (``None`` for a live ``planner.state()``).
    calls : int
        How many ``plan()``/``replan()`` calls had begun.
    robot, goal : node
    path : list
        The current path from the robot to the goal read off the values held
        (``[]`` if they do not lead to the goal yet).  In the middle of a
        replan it may still be the old path.
    cost : float
        Its cost on the map as it is now (``inf``: no path, or it is blocked).
    current : node or None
        The node expanded in this step.
    done : bool
        The last ``plan()``/``replan()`` had finished.
    touched : list
        Nodes whose values changed since the last call finished (right after
        a call: in that call, with the cost changes that led to it).
    obstacles : set
        Grid cells that are obstacles now (empty for a Graph).
    changed_costs : dict
        ``(u, v) -> cost`` for every arc whose cost changed since the start.
    events : list of Event
        The events of this step.
    shape : tuple or None
        The grid's shape, for :meth:`array`.
    """

    step: int | None
    calls: int
    robot: Any
    goal: Any
    path: list
    cost: float
    current: Any
    done: bool
    touched: list
    obstacles: set
    changed_costs: dict
    events: list
    shape: tuple | None

    @property
    def found(self) -> bool:
        return bool(self.path) and self.cost < INF

    def array(self, name: str) -> np.ndarray:
        """A grid's per-cell values of ``name`` (e.g. ``"h"``, ``"k"``, ``"g"``, ``"rhs"``).

        Cells without a value are ``inf``.
        """
        if self.shape is None:
            raise InvalidInputError("array() draws a grid's values; this planner searches a Graph")
        if name not in self._value_names:
            raise InvalidInputError(
                f"{name!r} is not a per-node value of this state; use one of "
                f"{', '.join(self._value_names)}"
            )
        out = np.full(self.shape, INF)
        for (r, c), v in getattr(self, name).items():
            out[r, c] = v
        return out

    _value_names: ClassVar[tuple] = ()


@dataclass
class DStarState(ReplanState):
    """D*'s values: ``h`` (cost to the goal), ``k`` (OPEN key; the last key for
    CLOSED nodes), ``tag`` (``"OPEN"``/``"CLOSED"``; NEW nodes are absent),
    ``b`` (back-pointers), ``open`` (``(node, k, h)`` in the order PROCESS-STATE
    would take them) and ``k_min``."""

    h: dict
    k: dict
    tag: dict
    b: dict
    open: list
    k_min: float

    _value_names: ClassVar[tuple] = ("h", "k")

    def tag_of(self, node) -> str:
        return self.tag.get(node, NEW)

    @property
    def raise_states(self) -> list:
        """OPEN nodes with k < h: their cost went up."""
        return [n for n, k, h in self.open if k < h]

    @property
    def lower_states(self) -> list:
        """OPEN nodes with k = h."""
        return [n for n, k, h in self.open if k == h]


@dataclass
class DStarLiteState(ReplanState):
    """D* Lite's values: ``g``, ``rhs`` (finite values only; the rest are ∞),
    ``open`` (the queue U: ``(node, key)`` in pop order) and ``km``."""

    g: dict
    rhs: dict
    open: list
    km: float

    _value_names: ClassVar[tuple] = ("g", "rhs")

    @property
    def inconsistent(self) -> list:
        """The locally inconsistent nodes (g ≠ rhs): exactly the queue U."""
        return [n for n, _ in self.open]

    @property
    def keys(self) -> dict:
        return dict(self.open)
