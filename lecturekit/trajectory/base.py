"""What every trajectory offers (:class:`Trajectory`), and the small containers it returns."""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from typing import Any, NamedTuple

import numpy as np

from lecturekit._validate import finite_array as _finite_array
from lecturekit._validate import items as _items
from lecturekit._validate import positive as _positive
from lecturekit._validate import shown as _shown
from lecturekit.errors import InvalidInputError
from lecturekit.trajectory.checks import _MAX_SAMPLES, _index
from lecturekit.trajectory.text import _coefficient_texts, _html_table, _text_table, fmt


# --------------------------------------------------------------------------
# small result containers
# --------------------------------------------------------------------------
class TrajectorySample(NamedTuple):
    """A trajectory sampled on a time grid (both ends included).

    For several joints ``theta``, ``theta_dot`` and ``theta_ddot`` are shaped
    ``(len(t), n_joints)``.
    """

    t: np.ndarray
    """Times in seconds."""
    theta: np.ndarray
    """Angles in degrees."""
    theta_dot: np.ndarray
    """Velocities in deg/s."""
    theta_ddot: np.ndarray
    """Accelerations in deg/s²."""


class Peak(NamedTuple):
    """The largest magnitude of a velocity or acceleration and where it occurs.

    ``value`` is the magnitude (≥ 0); evaluate the trajectory at ``t`` for its
    sign. The earliest time wins a tie. For several joints both are arrays
    with one entry per joint.
    """

    value: Any
    t: Any


class CoefficientRow(NamedTuple):
    """One polynomial of a trajectory: which joint, which segment, when, and a0, a1, ..."""

    joint: int
    segment: int
    t_start: float
    t_end: float
    coefficients: tuple[float, ...]


class CoefficientTable:
    """The coefficients of every segment, as rows, text and HTML.

    Segments and joints are numbered from 1, as in the lecture ("trajectory
    one, trajectory two"). Each polynomial uses time measured from its own
    ``t_start``.

    Examples
    --------
    >>> from lecturekit.trajectory import via_points
    >>> table = via_points([20, 50, 68], [0, 2, 4], mode="stop").coefficient_table()
    >>> print(table)
    segment  t_start  t_end  a0  a1     a2     a3
          1        0      2  20   0   22.5  -7.5
          2        2      4  50   0   13.5  -4.5
    >>> table.as_lists()[0]
    [1, 0.0, 2.0, 20.0, 0.0, 22.5, -7.5]
    """

    def __init__(self, rows: Sequence[CoefficientRow]):
        fix = "build the table with trajectory.coefficient_table()"
        self.rows: tuple[CoefficientRow, ...] = tuple(_items("rows", rows, fix))
        if not self.rows or not all(isinstance(row, CoefficientRow) for row in self.rows):
            raise InvalidInputError(
                f"rows must be a non-empty list of CoefficientRow, got {_shown(self.rows)}; {fix}"
            )
        self._joints = len({row.joint for row in self.rows}) > 1
        self._width = max(len(row.coefficients) for row in self.rows)

    @property
    def columns(self) -> tuple[str, ...]:
        """Column names: segment, t_start, t_end, a0, ...; "joint" first if several joints."""
        head = ("joint",) if self._joints else ()
        return head + ("segment", "t_start", "t_end") + tuple(f"a{k}" for k in range(self._width))

    def as_lists(self) -> list[list]:
        """The table as plain lists of numbers, one per row, in :attr:`columns` order."""
        out = []
        for row in self.rows:
            head = [row.joint] if self._joints else []
            padded = list(row.coefficients) + [0.0] * (self._width - len(row.coefficients))
            out.append(head + [row.segment, row.t_start, row.t_end] + padded)
        return out

    def _cells(self) -> list[list[str]]:
        cells = []
        for row, values in zip(self.rows, self.as_lists(), strict=True):
            head = len(values) - self._width
            cells.append([str(v) if isinstance(v, int) else fmt(v) for v in values[:head]]
                         + _coefficient_texts(values[head:], row.t_end - row.t_start))
        return cells

    def __len__(self) -> int:
        return len(self.rows)

    def __iter__(self) -> Iterator[CoefficientRow]:
        return iter(self.rows)

    def __getitem__(self, index: int) -> CoefficientRow:
        return self.rows[_index(index, len(self.rows), "row")]

    def __str__(self) -> str:
        return "\n".join(_text_table([list(self.columns)] + self._cells(), right=True))

    __repr__ = __str__

    def _repr_html_(self) -> str:
        head = [f"a<sub>{c[1:]}</sub>" if c.startswith("a") else c for c in self.columns]
        return _html_table(head, self._cells())


# --------------------------------------------------------------------------
# the shared interface
# --------------------------------------------------------------------------
class Trajectory:
    """What every trajectory offers; subclasses supply ``_evaluate`` and ``_extreme``."""

    _t0: float
    _tf: float
    _duration: float

    def __init__(self, *args: Any, **kwargs: Any):
        raise InvalidInputError(
            "Trajectory is only the interface the trajectories share, not a trajectory; "
            "build one with cubic(), quintic(), via_points() or joint_trajectory()"
        )

    @property
    def t0(self) -> float:
        """Start time in seconds."""
        return self._t0

    @property
    def tf(self) -> float:
        """End time in seconds (``t0 + duration``)."""
        return self._tf

    @property
    def duration(self) -> float:
        """Length of the move in seconds."""
        return self._duration

    @property
    def knots(self) -> np.ndarray:
        """Segment boundaries in seconds: start, via points, end."""
        return np.array([self._t0, self._tf])

    # subclasses -----------------------------------------------------------
    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError

    def _extreme(self, order: int) -> Peak:  # pragma: no cover
        raise NotImplementedError

    def _rows(self) -> list[CoefficientRow]:  # pragma: no cover
        raise NotImplementedError

    # public ---------------------------------------------------------------
    def _at(self, t: Any, order: int) -> Any:
        times = _finite_array(
            "t", t, f"give times in seconds between {self._t0} and {self._tf}", empty_ok=True
        )
        tolerance = self._tolerance()
        outside = (times < self._t0 - tolerance) | (times > self._tf + tolerance)
        if outside.any():
            bad = float(times[outside].flat[0])
            raise InvalidInputError(
                f"t = {bad!r} s is outside this trajectory's time range "
                f"[{fmt(self._t0)}, {fmt(self._tf)}] s; evaluate between t0 and tf"
            )
        flat = np.clip(times.ravel(), self._t0, self._tf)
        values = self._evaluate(flat, order)
        values = values.reshape(times.shape + values.shape[1:])
        return float(values) if values.ndim == 0 else values

    def _tolerance(self) -> float:
        """How far outside [t0, tf] a time may lie (rounding): 1e-9 of the duration."""
        return 1e-9 * self._duration + 4 * float(np.spacing(max(abs(self._t0), abs(self._tf))))

    def position(self, t: Any) -> Any:
        """Angle θ(t) in degrees; ``t`` in seconds, a number or an array."""
        return self._at(t, 0)

    def velocity(self, t: Any) -> Any:
        """Velocity θ̇(t) in deg/s; ``t`` in seconds, a number or an array."""
        return self._at(t, 1)

    def acceleration(self, t: Any) -> Any:
        """Acceleration θ̈(t) in deg/s²; ``t`` in seconds, a number or an array."""
        return self._at(t, 2)

    def time_grid(self, dt: float = 0.1) -> np.ndarray:
        """Evenly spaced times from ``t0`` to ``tf``, both included.

        The number of steps is ``round(duration / dt)`` (at least 1), so the
        step is exactly ``dt`` whenever ``dt`` divides the duration, and
        otherwise the nearest step that does. ``dt`` may not exceed the
        duration, nor be so small that the grid would hold more than
        1,000,000 steps.
        """
        fix = "give the sampling step in seconds, e.g. 0.1"
        step = _positive("dt", dt, "seconds", fix)
        duration = self._duration
        if step > duration * (1 + 1e-9):
            raise InvalidInputError(
                f"dt = {step!r} s is longer than the move, which lasts {duration!r} s; "
                f"give a dt of at most {duration!r} s, e.g. {duration / 40:.3g}"
            )
        if step * _MAX_SAMPLES < duration:
            raise InvalidInputError(
                f"dt = {step!r} s gives {duration / step:.3g} samples over {duration!r} s, more "
                f"than the {_MAX_SAMPLES:,} allowed; use a dt of at least "
                f"{duration / _MAX_SAMPLES:.3g} s"
            )
        count = max(1, round(duration / step))
        return np.linspace(self._t0, self._tf, count + 1)

    def sample(self, dt: float = 0.1) -> TrajectorySample:
        """Sample θ, θ̇, θ̈ every ``dt`` seconds, both ends included.

        Returns a :class:`TrajectorySample` ``(t, theta, theta_dot, theta_ddot)``.
        See :meth:`time_grid` for how the grid is built.
        """
        t = self.time_grid(dt)
        return TrajectorySample(t, *(self._evaluate(t, order) for order in range(3)))

    @property
    def peak_velocity(self) -> Peak:
        """Largest |θ̇| in deg/s and its time, found exactly (at an end or where θ̈ = 0)."""
        return self._extreme(1)

    @property
    def peak_acceleration(self) -> Peak:
        """Largest |θ̈| in deg/s² and its time (one-sided values at via points count)."""
        return self._extreme(2)

    def coefficient_table(self) -> CoefficientTable:
        """The coefficients of every polynomial as a :class:`CoefficientTable`."""
        return CoefficientTable(self._rows())
