"""Joint-space trajectories: the cubic polynomial, the quintic and via points.

The lecture plans a move of one joint from ``theta0`` to ``thetaf`` in ``tf``
seconds with the cubic

    θ(t) = a0 + a1 t + a2 t² + a3 t³,

whose four coefficients are fixed by four conditions: θ(0) = θ0, θ̇(0) = v0,
θ(tf) = θf, θ̇(tf) = vf (v0 = vf = 0 for a move from rest to rest). A via point
splits a move into several cubics that meet at the via point; an arm with n
joints gets one polynomial per joint (independent joint control).

Units are the lecture's: angles in degrees, times in seconds, velocities in
deg/s, accelerations in deg/s². Time inside a polynomial is measured from the
start of its segment, ``t0``; the public methods take absolute time.

All polynomial arithmetic lives in one class, :class:`PolynomialSegment`;
the cubic, the quintic, every via-point segment and every joint of an arm are
built from it. Every trajectory offers the same interface:
``position(t)``, ``velocity(t)``, ``acceleration(t)`` (vectorised over numpy
arrays; a scalar in gives a float out), ``sample(dt)``, ``peak_velocity``,
``peak_acceleration``, ``coefficient_table()``, ``t0``, ``tf``, ``duration``
and ``knots``.

Several joints: :func:`joint_trajectory` takes one row of via angles per joint
and returns a :class:`JointTrajectory` whose values are shaped
``(len(t), n_joints)``. :func:`via_points` is for one joint and refuses a 2-D
array of angles (it names :func:`joint_trajectory` instead).

Examples
--------
>>> traj = cubic(20, 68, 4)
>>> traj.coefficients
(20.0, 0.0, 9.0, -1.5)
>>> traj.position(2), traj.velocity(2), traj.acceleration(4)
(44.0, 18.0, -18.0)
"""

from __future__ import annotations

import html
import math
import unicodedata
from collections.abc import Iterator, Sequence
from typing import Any, NamedTuple

import numpy as np
from numpy.polynomial import polynomial as npoly

from lecturekit._validate import choice as _choice
from lecturekit._validate import finite as _finite
from lecturekit._validate import finite_array as _finite_array
from lecturekit._validate import items as _items
from lecturekit._validate import positive as _positive
from lecturekit._validate import shown as _shown
from lecturekit.errors import InvalidInputError

__all__ = [
    "MODES",
    "Trajectory",
    "cubic",
    "quintic",
    "via_points",
    "joint_trajectory",
    "fit_report",
    "why_cubic",
    "PolynomialSegment",
    "CubicTrajectory",
    "QuinticTrajectory",
    "PiecewiseTrajectory",
    "JointTrajectory",
    "TrajectorySample",
    "Peak",
    "CoefficientRow",
    "CoefficientTable",
    "ConditionCheck",
    "FitReport",
    "FitComparison",
]

#: The via-point modes understood by :func:`via_points` and :func:`joint_trajectory`.
MODES = ("stop", "heuristic", "smooth")

_SYMBOLS = ("θ", "θ\u0307", "θ\u0308", "θ\u20db")  # θ, θ̇, θ̈, θ⃛
_SUPERSCRIPT = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")
_FIX_ANGLE = "give the angle in degrees as a finite number"
_FIX_VELOCITY = "give the joint velocity in deg/s as a finite number (0 for rest)"
_FIX_ACCELERATION = "give the joint acceleration in deg/s² as a finite number (0 for none)"
_FIX_DURATION = "give the duration of the move in seconds"
_FIX_T0 = "give the start time in seconds"

# The numbers this module computes with (see the Notes of cubic()).
#: Most samples :meth:`Trajectory.sample` makes (about 32 MB of floats per joint).
_MAX_SAMPLES = 1_000_000
#: Shortest and longest duration of a move or a segment, in seconds: a microsecond
#: to about 11.6 days.  A cubic's a3 scales like 1/tf³ (a quintic's a5 like 1/tf⁵),
#: so far outside this range the coefficients over- or underflow.
_MIN_DURATION = 1e-6
_MAX_DURATION = 1e6
#: A segment may start at most this many durations away from time 0; beyond
#: that, floats near t0 are too coarse to tell the times inside the move apart
#: (at the limit they are spaced 2.2e-10 durations apart).
_MAX_T0_RATIO = 1e6
#: Largest |θ|, |θ̇|, |θ̈| or |θ⃛| a polynomial may reach over its segment.
_MAX_VALUE = 1e300
#: Highest degree of a :class:`PolynomialSegment`.
_MAX_DEGREE = 20


# --------------------------------------------------------------------------
# input checks
# --------------------------------------------------------------------------
def _check_duration(name: str, value: Any, fix: str = _FIX_DURATION) -> float:
    """``value`` as a duration in seconds within [_MIN_DURATION, _MAX_DURATION]."""
    duration = _positive(name, value, "seconds", fix)
    if not _MIN_DURATION <= duration <= _MAX_DURATION:
        raise InvalidInputError(
            f"{name} = {duration!r} s is outside the durations lecturekit plans with, "
            f"{_MIN_DURATION:g} s to {_MAX_DURATION:g} s (a microsecond to about 11.6 days; "
            "far outside, the coefficients, which scale like 1/tf³, overflow); "
            f"{fix}, from {_MIN_DURATION:g} to {_MAX_DURATION:g}"
        )
    return duration


def _check_start(name: str, t0: float, duration: float, duration_name: str,
                 fix: str = "") -> float:
    """Refuse a start time so far from 0 that the times inside the move lose their precision."""
    limit = _MAX_T0_RATIO * duration
    if abs(t0) > limit:
        fix = fix or (f"measure time from the start of the move ({name} = 0) or from a nearer "
                      "origin")
        raise InvalidInputError(
            f"{name} = {t0!r} s is too far from time 0 for a move of {duration_name} = "
            f"{duration!r} s: floats near {name} are {float(np.spacing(abs(t0))):.3g} s apart, so "
            f"times inside the move lose their precision (the limit is |{name}| <= 1e6 × "
            f"{duration_name} = {limit:g} s); {fix}"
        )
    return t0


def _move(theta0: Any, thetaf: Any, tf: Any, v0: Any, vf: Any) -> tuple[float, ...]:
    """Check the arguments of a single move: angles, duration, end velocities."""
    return (
        _finite("theta0", theta0, "give the start angle in degrees"),
        _finite("thetaf", thetaf, "give the goal angle in degrees"),
        _check_duration("tf", tf),
        _finite("v0", v0, _FIX_VELOCITY),
        _finite("vf", vf, _FIX_VELOCITY),
    )


def _largest_value(coefficients: Any, duration: float) -> float:
    """A bound on |θ|, |θ̇|, |θ̈| and |θ⃛| of the polynomial over [0, duration] (inf or nan
    when it overflows).

    For every order: the sum over j of |a_j| j!/(j - order)! max(1, duration)^(j - order),
    which also bounds every intermediate value of Horner's scheme.
    """
    magnitudes = [abs(float(c)) for c in coefficients]
    span = max(1.0, float(duration))  # at most 1e6, so span ** 20 cannot overflow
    worst = 0.0
    for order in range(4):
        total = 0.0
        for j in range(order, len(magnitudes)):
            if magnitudes[j]:
                total += magnitudes[j] * math.perm(j, order) * span ** (j - order)
        if not total <= worst:  # larger, or nan
            worst = total
            if math.isnan(total):
                break
    return worst


def _too_large(bound: float) -> bool:
    return not bound <= _MAX_VALUE  # true for nan too


def _reach(bound: float) -> str:
    """How a too large bound is put in a message."""
    size = f"of about {bound:.3g}" if math.isfinite(bound) else "so large that they overflow"
    return f"{size}, beyond the {_MAX_VALUE:g} lecturekit computes with"


def _index(index: Any, size: int, what: str) -> Any:
    """``index`` if it picks an item (or a slice) of ``size`` items, else an error."""
    if isinstance(index, slice):
        return index
    if isinstance(index, (bool, np.bool_)) or not isinstance(index, (int, np.integer)):
        raise InvalidInputError(
            f"index must be a whole number (or a slice), got {_shown(index)}; e.g. [0] for the "
            f"first {what}"
        )
    if not -size <= index < size:
        raise InvalidInputError(
            f"index {int(index)} is out of range: there are {size} {what}s; give 0 to {size - 1} "
            "(or -1 for the last)"
        )
    return int(index)


def _width(text: str) -> int:
    """Printed width of ``text``: combining dots (θ̇, θ̈) take no column."""
    return sum(not unicodedata.combining(ch) for ch in text)


def _ljust(text: str, width: int) -> str:
    return text + " " * (width - _width(text))


def _text_table(rows: Sequence[Sequence[str]], right: bool) -> list[str]:
    """Lines of a plain-text table, columns two spaces apart."""
    widths = [max(_width(row[i]) for row in rows) for i in range(len(rows[0]))]
    lines = []
    for row in rows:
        cells = [
            " " * (w - _width(c)) + c if right else _ljust(c, w)
            for c, w in zip(row, widths, strict=True)
        ]
        lines.append("  ".join(cells).rstrip())
    return lines


def _html_table(head: Sequence[str], rows: Sequence[Sequence[str]], styles=None) -> str:
    """An HTML table; ``head`` is HTML already, the cells are escaped here."""
    styles = styles or [""] * len(rows)
    body = "".join(
        f"<tr{style}>" + "".join(f"<td>{html.escape(c)}</td>" for c in row) + "</tr>"
        for row, style in zip(rows, styles, strict=True)
    )
    header = "".join(f"<th>{h}</th>" for h in head)
    return f"<table><thead><tr>{header}</tr></thead><tbody>{body}</tbody></table>"


def _fmt(value: float) -> str:
    """Format a number the way the lecture writes it: 20, 9, -1.5, 0.333333."""
    value = float(value)
    if abs(value) < 1e-12:
        return "0"
    return f"{value:.6g}"


def _coefficient_texts(coefficients: Sequence[float], duration: float) -> list[str]:
    """a0, a1, ... as :func:`_fmt` writes them, except that a coefficient below 1e-12 is
    written as itself, not 0, when its term a_k τ^k matters over the segment (above 1e-12
    of the largest term): rounding noise still reads 0, but the small a3 of a long move
    does not."""
    values = [float(c) for c in coefficients]
    terms = [abs(c) * float(duration) ** k if c else 0.0 for k, c in enumerate(values)]
    largest = max(terms, default=0.0)
    return [f"{c:.6g}" if c and abs(c) < 1e-12 and term > 1e-12 * largest else _fmt(c)
            for c, term in zip(values, terms, strict=True)]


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
            cells.append([str(v) if isinstance(v, int) else _fmt(v) for v in values[:head]]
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
                f"[{_fmt(self._t0)}, {_fmt(self._tf)}] s; evaluate between t0 and tf"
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


# --------------------------------------------------------------------------
# the one polynomial
# --------------------------------------------------------------------------
def _derivative_factors(order: int, tau: float, size: int) -> np.ndarray:
    """Row of d^order/dτ^order of (1, τ, τ², ...) at τ: j!/(j-order)! τ^(j-order)."""
    row = np.zeros(size)
    for j in range(order, size):
        row[j] = math.factorial(j) / math.factorial(j - order) * tau ** (j - order)
    return row


def _poly_text(coefficients: Sequence[float], name: str, duration: float | None = None) -> str:
    """``θ(t) = 20 + 9 t² - 1.5 t³``.

    With the segment's ``duration``, a tiny coefficient whose term matters over the
    segment is written out (see :func:`_coefficient_texts`); without, it reads 0.
    """
    if duration is None:
        texts = [_fmt(c) for c in coefficients]
    else:
        texts = _coefficient_texts(coefficients, duration)
    terms = []
    for power, (c, text) in enumerate(zip(coefficients, texts, strict=True)):
        if text == "0":
            continue
        magnitude = text.lstrip("-")
        variable = _power_text(power)
        if variable and magnitude == "1":
            magnitude = ""
        text = " ".join(p for p in (magnitude, variable) if p)
        terms.append(("-" if c < 0 else "+", text))
    if not terms:
        return f"{name}(t) = 0"
    first_sign, first = terms[0]
    body = ("-" if first_sign == "-" else "") + first
    body += "".join(f" {sign} {text}" for sign, text in terms[1:])
    return f"{name}(t) = {body}"


class PolynomialSegment(Trajectory):
    """θ(t) = a0 + a1 τ + a2 τ² + ... with τ = t - t0, for t0 ≤ t ≤ t0 + duration.

    The one place where polynomials are evaluated (numpy's Horner scheme) and
    differentiated; every other trajectory is made of these.

    Parameters
    ----------
    coefficients : sequence of float
        a0, a1, a2, ... (lowest power first), angles in degrees; at most 21
        (degree 20).
    duration : float
        Length of the segment in seconds, from 1e-6 to 1e6.
    t0 : float, optional
        Absolute start time in seconds, at most 1e6 durations from 0.

    The polynomial and its first three derivatives must stay below 1e300 in
    magnitude over the segment.

    Examples
    --------
    >>> seg = PolynomialSegment([20, 0, 9, -1.5], duration=4)
    >>> seg.degree, seg.position(4), seg.velocity(2)
    (3, 68.0, 18.0)
    >>> seg.peak_velocity
    Peak(value=18.0, t=2.0)
    """

    def __init__(self, coefficients: Sequence[float], duration: float, t0: float = 0.0):
        coefficients = _finite_array(
            "coefficients", coefficients, "give a0, a1, ... as finite numbers (lowest power first)"
        )
        if coefficients.ndim != 1:
            raise InvalidInputError(
                f"coefficients must be one flat list a0, a1, ..., got shape {coefficients.shape}; "
                "make one PolynomialSegment per joint"
            )
        if len(coefficients) > _MAX_DEGREE + 1:
            raise InvalidInputError(
                f"coefficients has {len(coefficients)} entries, a polynomial of degree "
                f"{len(coefficients) - 1}; give at most {_MAX_DEGREE + 1} (degree {_MAX_DEGREE})"
            )
        self._duration = _check_duration("duration", duration, "give the length of the segment "
                                         "in seconds")
        self._t0 = _check_start("t0", _finite("t0", t0, _FIX_T0), self._duration, "duration")
        self._tf = self._t0 + self._duration
        bound = _largest_value(coefficients, self._duration)
        if _too_large(bound):
            raise InvalidInputError(self._too_large_message(coefficients, bound))
        self._coefficients = coefficients
        self._derivatives = [coefficients] + [npoly.polyder(coefficients, k) for k in (1, 2, 3)]
        self._end_values: dict[int, float] = {}

    def _too_large_message(self, coefficients: np.ndarray, bound: float) -> str:
        return (
            f"the polynomial with coefficients {_shown(coefficients.tolist())} reaches values "
            f"(θ or a derivative) {_reach(bound)} within its {self._duration!r} s; give smaller "
            "coefficients or a shorter duration"
        )

    @property
    def coefficients(self) -> tuple[float, ...]:
        """(a0, a1, ...) as floats, for time measured from ``t0``."""
        return tuple(float(c) for c in self._coefficients)

    @property
    def degree(self) -> int:
        """Highest power of t."""
        return len(self._coefficients) - 1

    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:
        values = npoly.polyval(t - self._t0, self._derivatives[order])
        if order in self._end_values:
            # the boundary condition holds exactly at tf (the polynomial does up to rounding)
            values = np.where(t == self._tf, self._end_values[order], values)
        return values

    def _extreme(self, order: int) -> Peak:
        taus = [0.0, self._duration]
        slope = self._derivatives[order + 1]
        # leave out the highest powers whose terms are negligible over the segment
        # (they would only add roots far outside it, and overflow the companion matrix)
        with np.errstate(all="ignore"):
            terms = np.abs(slope) * self._duration ** np.arange(len(slope))
        largest = float(terms.max()) if terms.size else 0.0
        kept = np.flatnonzero(terms > 1e-15 * largest)
        slope = slope[: kept[-1] + 1] if kept.size else slope[:0]
        if slope.size > 1:
            roots = np.atleast_1d(npoly.polyroots(slope))
            real = roots[np.abs(np.imag(roots)) <= 1e-9 * np.maximum(1.0, np.abs(roots))].real
            taus.extend(r for r in real if 0.0 < r < self._duration)
        times = self._t0 + np.array(taus)
        times[1] = self._tf
        magnitudes = np.abs(self._evaluate(times, order))
        best = int(np.argmax(magnitudes))
        return Peak(float(magnitudes[best]), float(times[best]))

    def _rows(self) -> list[CoefficientRow]:
        return [CoefficientRow(1, 1, self._t0, self._tf, self.coefficients)]

    def __repr__(self) -> str:
        coefficients = ", ".join(_coefficient_texts(self._coefficients, self._duration))
        return (
            f"PolynomialSegment(coefficients=({coefficients}), duration={_fmt(self._duration)}, "
            f"t0={_fmt(self._t0)})"
        )


class _BoundaryValuePolynomial(PolynomialSegment):
    """A polynomial fixed by values of θ, θ̇, ... at the start and the end."""

    _kind = ""

    def __init__(
        self,
        coefficients: Sequence[float],
        duration: float,
        t0: float,
        start: Sequence[float],
        end: Sequence[float],
        arguments: dict[str, float],
    ):
        self._arguments = arguments
        coefficients = np.array(coefficients, dtype=float)
        bound = _largest_value(coefficients, duration)  # an overflow shows as inf or nan
        if _too_large(bound):
            raise InvalidInputError(self._too_large_message(coefficients, bound))
        super().__init__(coefficients, duration, t0)
        self._start = tuple(float(v) for v in start)
        self._end = tuple(float(v) for v in end)
        self._end_values = dict(enumerate(self._end))

    @property
    def theta0(self) -> float:
        """Start angle in degrees."""
        return self._start[0]

    @property
    def thetaf(self) -> float:
        """End angle in degrees."""
        return self._end[0]

    @property
    def v0(self) -> float:
        """Start velocity in deg/s."""
        return self._start[1]

    @property
    def vf(self) -> float:
        """End velocity in deg/s."""
        return self._end[1]

    @property
    def equations(self) -> str:
        """The conditions, the equations they give, and their solution, as printable text.

        Time is measured from ``t0``, as on the lecture's board. Conditions at
        t = 0 fix a0, a1, ... directly; those at t = tf, with these
        substituted, leave the linear equations for the rest.
        """
        size = len(self._coefficients)
        names = [f"a{k}" for k in range(size)]
        duration = self._duration
        known = range(len(self._start))  # fixed by the conditions at t = 0
        lines = [
            f"{self._kind} trajectory: {_fmt(self.theta0)}° → {_fmt(self.thetaf)}° "
            f"in {_fmt(duration)} s (t measured from t0 = {_fmt(self._t0)} s)",
        ]
        for order in range(3):
            terms = []
            for j in range(order, size):
                factor = math.factorial(j) // math.factorial(j - order)
                power = j - order
                parts = (str(factor) if factor > 1 else "", names[j], _power_text(power))
                terms.append(" ".join(p for p in parts if p))
            lines.append(f"  {_SYMBOLS[order]}(t) = " + " + ".join(terms))
        conditions = [(k, 0.0, v) for k, v in enumerate(self._start)]
        conditions += [(k, duration, v) for k, v in enumerate(self._end)]
        lines.append(f"{len(conditions)} conditions:")
        for order, tau, value in conditions:
            row = _derivative_factors(order, tau, size)
            if tau == 0.0:
                right = f"{names[order]} = {_fmt(value / row[order])}"
                if row[order] != 1:
                    right = f"{_fmt(row[order])} {names[order]} = {_fmt(value)}  ⇒  {right}"
            else:
                rest = value - sum(row[j] * self._coefficients[j] for j in known)
                terms = [(row[j], names[j]) for j in range(size) if j not in known and row[j]]
                right = f"{_linear_text(terms)} = {_fmt(rest)}"
            left = f"{_SYMBOLS[order]}({_fmt(tau)}) = {_fmt(value)}"
            lines.append(f"  {_ljust(left, 16)}⇒  {right}")
        texts = _coefficient_texts(self._coefficients, duration)
        solution = (f"{n} = {c}" for n, c in zip(names, texts, strict=True))
        lines.append("Solution: " + ", ".join(solution))
        lines += ["  " + _poly_text(self._derivatives[k], _SYMBOLS[k], duration) for k in range(3)]
        return _Text("\n".join(lines))

    def _too_large_message(self, coefficients: np.ndarray, bound: float) -> str:
        arguments = ", ".join(f"{k}={v!r}" for k, v in self._arguments.items())
        return (
            f"{self._kind.lower()}({arguments}) would reach angles, velocities or accelerations "
            f"{_reach(bound)}; give smaller angles and velocities, or a longer tf"
        )

    def __repr__(self) -> str:
        arguments = ", ".join(f"{k}={_fmt(v)}" for k, v in self._arguments.items())
        coefficients = ", ".join(_coefficient_texts(self._coefficients, self._duration))
        return f"{self._kind}Trajectory({arguments}; coefficients ({coefficients}))"


def _power_text(power: int) -> str:
    """'' for t⁰, 't', 't²', 't³', ..."""
    if power == 0:
        return ""
    return "t" if power == 1 else "t" + str(power).translate(_SUPERSCRIPT)


def _linear_text(terms: Sequence[tuple[float, str]]) -> str:
    """``16 a2 + 64 a3``; coefficient 1 is left out, negative ones are subtracted."""
    parts = []
    for i, (factor, name) in enumerate(terms):
        magnitude = _fmt(abs(factor))
        text = name if magnitude == "1" else f"{magnitude} {name}"
        if i == 0:
            parts.append(("-" if factor < 0 else "") + text)
        else:
            parts.append(("- " if factor < 0 else "+ ") + text)
    return " ".join(parts) if parts else "0"


class _Text(str):
    """A string that a notebook shows as text (not as a quoted repr)."""

    def __repr__(self) -> str:
        return str(self)


class CubicTrajectory(_BoundaryValuePolynomial):
    """The lecture's cubic θ(t) = a0 + a1 t + a2 t² + a3 t³; build it with :func:`cubic`."""

    _kind = "Cubic"

    def __init__(
        self,
        theta0: float,
        thetaf: float,
        tf: float,
        v0: float = 0.0,
        vf: float = 0.0,
        t0: float = 0.0,
    ):
        theta0, thetaf, duration, v0, vf = _move(theta0, thetaf, tf, v0, vf)
        t0 = _check_start("t0", _finite("t0", t0, _FIX_T0), duration, "tf")
        change = thetaf - theta0
        a2 = (3 * change - (2 * v0 + vf) * duration) / duration**2
        a3 = (-2 * change + (v0 + vf) * duration) / duration**3
        arguments = dict(theta0=theta0, thetaf=thetaf, tf=duration, v0=v0, vf=vf, t0=t0)
        super().__init__((theta0, v0, a2, a3), duration, t0, (theta0, v0), (thetaf, vf), arguments)


class QuinticTrajectory(_BoundaryValuePolynomial):
    """θ(t) = a0 + ... + a5 t⁵ with angle, velocity and acceleration set at both ends.

    Build it with :func:`quintic`.
    """

    _kind = "Quintic"

    def __init__(
        self,
        theta0: float,
        thetaf: float,
        tf: float,
        v0: float = 0.0,
        vf: float = 0.0,
        acc0: float = 0.0,
        accf: float = 0.0,
        t0: float = 0.0,
    ):
        theta0, thetaf, T, v0, vf = _move(theta0, thetaf, tf, v0, vf)
        acc0 = _finite("acc0", acc0, _FIX_ACCELERATION)
        accf = _finite("accf", accf, _FIX_ACCELERATION)
        t0 = _check_start("t0", _finite("t0", t0, _FIX_T0), T, "tf")
        h = thetaf - theta0
        a3 = (20 * h - (8 * vf + 12 * v0) * T - (3 * acc0 - accf) * T**2) / (2 * T**3)
        a4 = (-30 * h + (14 * vf + 16 * v0) * T + (3 * acc0 - 2 * accf) * T**2) / (2 * T**4)
        a5 = (12 * h - 6 * (vf + v0) * T + (accf - acc0) * T**2) / (2 * T**5)
        coefficients = (theta0, v0, acc0 / 2, a3, a4, a5)
        arguments = dict(theta0=theta0, thetaf=thetaf, tf=T, v0=v0, vf=vf, acc0=acc0, accf=accf,
                         t0=t0)
        super().__init__(coefficients, T, t0, (theta0, v0, acc0), (thetaf, vf, accf), arguments)

    @property
    def acc0(self) -> float:
        """Start acceleration in deg/s²."""
        return self._start[2]

    @property
    def accf(self) -> float:
        """End acceleration in deg/s²."""
        return self._end[2]


def cubic(
    theta0: float,
    thetaf: float,
    tf: float,
    v0: float = 0.0,
    vf: float = 0.0,
    t0: float = 0.0,
) -> CubicTrajectory:
    """The cubic that moves a joint from ``theta0`` to ``thetaf`` in ``tf`` seconds.

    Solves the lecture's four conditions θ(0) = θ0, θ̇(0) = v0, θ(tf) = θf,
    θ̇(tf) = vf in closed form: a0 = θ0, a1 = v0,
    a2 = 3Δθ/tf² - (2 v0 + vf)/tf, a3 = -2Δθ/tf³ + (v0 + vf)/tf²
    (from rest to rest: a2 = 3Δθ/tf², a3 = -2Δθ/tf³).

    Parameters
    ----------
    theta0, thetaf : float
        Start and goal angles in degrees.
    tf : float
        Duration of the move in seconds, > 0.
    v0, vf : float, optional
        Start and end velocities in deg/s (0: at rest).
    t0 : float, optional
        Absolute start time in seconds; the move ends at ``t0 + tf`` and the
        coefficients use time measured from ``t0``.

    Returns
    -------
    CubicTrajectory

    Raises
    ------
    InvalidInputError
        ``tf <= 0`` or a value that is not a finite number, or one outside
        the limits below.

    Notes
    -----
    The limits: ``tf`` from 1e-6 s to 1e6 s (a microsecond to about 11.6 days: far
    outside, the coefficients, which scale like 1/tf³, overflow);
    ``|t0| <= 1e6 × tf`` (further out, floats near ``t0`` are too coarse for
    the times inside the move); angles and velocities small enough that θ,
    θ̇, θ̈ stay below 1e300. Trajectories sample at most 1,000,000 steps, with
    ``dt`` no longer than the move. The same limits hold for :func:`quintic`,
    every segment of :func:`via_points` and :class:`PolynomialSegment`.

    Examples
    --------
    >>> traj = cubic(20, 68, 4)
    >>> traj
    CubicTrajectory(theta0=20, thetaf=68, tf=4, v0=0, vf=0, t0=0; coefficients (20, 0, 9, -1.5))
    >>> traj.peak_velocity
    Peak(value=18.0, t=2.0)
    >>> s = traj.sample(0.1)
    >>> len(s.t), float(s.t[0]), float(s.t[-1]), float(s.theta[-1])
    (41, 0.0, 4.0, 68.0)
    >>> print(traj.equations)
    Cubic trajectory: 20° → 68° in 4 s (t measured from t0 = 0 s)
      θ(t) = a0 + a1 t + a2 t² + a3 t³
      θ̇(t) = a1 + 2 a2 t + 3 a3 t²
      θ̈(t) = 2 a2 + 6 a3 t
    4 conditions:
      θ(0) = 20       ⇒  a0 = 20
      θ̇(0) = 0        ⇒  a1 = 0
      θ(4) = 68       ⇒  16 a2 + 64 a3 = 48
      θ̇(4) = 0        ⇒  8 a2 + 48 a3 = 0
    Solution: a0 = 20, a1 = 0, a2 = 9, a3 = -1.5
      θ(t) = 20 + 9 t² - 1.5 t³
      θ̇(t) = 18 t - 4.5 t²
      θ̈(t) = 18 - 9 t
    """
    return CubicTrajectory(theta0, thetaf, tf, v0=v0, vf=vf, t0=t0)


def quintic(
    theta0: float,
    thetaf: float,
    tf: float,
    v0: float = 0.0,
    vf: float = 0.0,
    acc0: float = 0.0,
    accf: float = 0.0,
    t0: float = 0.0,
) -> QuinticTrajectory:
    """The quintic that also sets the accelerations at both ends (six conditions).

    A cubic from rest jumps to θ̈ = ±6Δθ/tf² at the ends; the quintic can start
    and stop with zero acceleration.

    Parameters
    ----------
    theta0, thetaf : float
        Start and goal angles in degrees.
    tf : float
        Duration of the move in seconds, > 0.
    v0, vf : float, optional
        Start and end velocities in deg/s.
    acc0, accf : float, optional
        Start and end accelerations in deg/s².
    t0 : float, optional
        Absolute start time in seconds.

    Returns
    -------
    QuinticTrajectory

    Examples
    --------
    >>> q = quintic(20, 68, 4)
    >>> q.coefficients
    (20.0, 0.0, 0.0, 7.5, -2.8125, 0.28125)
    >>> q.position(4), q.velocity(4), q.acceleration(0), q.acceleration(4)
    (68.0, 0.0, 0.0, 0.0)
    """
    return QuinticTrajectory(theta0, thetaf, tf, v0=v0, vf=vf, acc0=acc0, accf=accf, t0=t0)


# --------------------------------------------------------------------------
# several segments, several joints
# --------------------------------------------------------------------------
class PiecewiseTrajectory(Trajectory):
    """Polynomial segments joined end to end, e.g. the cubics through via points.

    At an interior via point the later segment is used, at ``tf`` the last
    one. Build one with :func:`via_points`, or from contiguous
    :class:`PolynomialSegment` objects.

    Parameters
    ----------
    segments : sequence of PolynomialSegment
        Each one starts where the previous one ends.
    mode : str, optional
        How the via velocities were chosen (for display).
    """

    def __init__(self, segments: Sequence[PolynomialSegment], mode: str | None = None):
        fix = "build them with cubic(..., t0=...) or use via_points()"
        segments = tuple(_items("segments", segments, fix))
        if not segments or not all(isinstance(s, PolynomialSegment) for s in segments):
            raise InvalidInputError(
                f"segments must be a non-empty list of PolynomialSegment, got "
                f"{_shown(segments)}; {fix}"
            )
        if mode is not None and not isinstance(mode, str):
            raise InvalidInputError(
                f"mode must be a str naming how the via velocities were chosen (or None), got "
                f"{_shown(mode)}; e.g. mode='stop'"
            )
        for before, after in zip(segments, segments[1:], strict=False):
            gap = abs(before.tf - after.t0)
            tolerance = (1e-9 * min(before.duration, after.duration)
                         + 4 * float(np.spacing(max(abs(before.tf), abs(after.t0)))))
            if not gap <= tolerance:
                raise InvalidInputError(
                    f"segments must be contiguous, but one ends at t = {before.tf!r} s and the "
                    f"next starts at t = {after.t0!r} s; give each segment t0 = previous tf"
                )
        self.segments: tuple[PolynomialSegment, ...] = segments
        self.mode = mode
        self._t0 = segments[0].t0
        self._tf = segments[-1].tf
        self._duration = self._tf - self._t0
        self._knots = np.array([s.t0 for s in segments] + [self._tf])

    @property
    def knots(self) -> np.ndarray:
        """Times of the start, the via points and the end, in seconds."""
        return self._knots.copy()

    @property
    def times(self) -> np.ndarray:
        """Same as :attr:`knots`."""
        return self.knots

    def _boundary(self, order: int) -> np.ndarray:
        starts = [float(s._evaluate(np.array([s.t0]), order)[0]) for s in self.segments]
        last = self.segments[-1]
        return np.array(starts + [float(last._evaluate(np.array([last.tf]), order)[0])])

    @property
    def angles(self) -> np.ndarray:
        """θ at every knot in degrees (the via points)."""
        return self._boundary(0)

    @property
    def via_velocities(self) -> np.ndarray:
        """θ̇ at every knot in deg/s, the ends included."""
        return self._boundary(1)

    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:
        last = len(self.segments) - 1
        index = np.clip(np.searchsorted(self._knots, t, side="right") - 1, 0, last)
        out = np.empty(t.shape)
        for i, segment in enumerate(self.segments):
            mask = index == i
            if mask.any():
                out[mask] = segment._evaluate(t[mask], order)
        return out

    def _extreme(self, order: int) -> Peak:
        peaks = [segment._extreme(order) for segment in self.segments]
        return max(peaks, key=lambda p: p.value)  # max keeps the first of equals

    def _rows(self) -> list[CoefficientRow]:
        return [
            CoefficientRow(1, number, s.t0, s.tf, s.coefficients)
            for number, s in enumerate(self.segments, start=1)
        ]

    def __repr__(self) -> str:
        angles = ", ".join(_fmt(a) for a in self.angles)
        times = ", ".join(_fmt(t) for t in self._knots)
        mode = f", mode={self.mode!r}" if self.mode else ""
        return (
            f"PiecewiseTrajectory({len(self.segments)} segments through angles [{angles}] "
            f"at times [{times}]{mode})"
        )


class JointTrajectory(Trajectory):
    """One trajectory per joint over the same time span (independent joint control).

    ``position``, ``velocity`` and ``acceleration`` return arrays shaped
    ``(len(t), n_joints)`` (``(n_joints,)`` for a single time); so does
    :meth:`sample`. Peaks are arrays with one entry per joint.

    Parameters
    ----------
    joints : sequence of single-joint trajectories
        E.g. two :func:`cubic` moves with the same ``t0`` and ``tf``.

    Examples
    --------
    >>> arm_move = JointTrajectory([cubic(0, 90, 2), cubic(30, -30, 2)])
    >>> arm_move.n_joints, arm_move.position(2).tolist()
    (2, [90.0, -30.0])
    >>> arm_move.sample(0.5).theta.shape
    (5, 2)
    """

    def __init__(self, joints: Sequence[Trajectory]):
        fix = "give e.g. [cubic(...), cubic(...)] or use joint_trajectory()"
        joints = tuple(_items("joints", joints, fix))
        if not joints or not all(
            isinstance(j, Trajectory) and not isinstance(j, JointTrajectory) for j in joints
        ):
            raise InvalidInputError(
                f"joints must be a non-empty list of single-joint trajectories, got "
                f"{_shown(joints)}; {fix}"
            )
        first = joints[0]
        for number, joint in enumerate(joints[1:], start=2):
            tolerance = (1e-9 * min(first.duration, joint.duration)
                         + 4 * float(np.spacing(max(abs(first.t0), abs(first.tf)))))
            if not (abs(joint.t0 - first.t0) <= tolerance
                    and abs(joint.tf - first.tf) <= tolerance):
                raise InvalidInputError(
                    f"every joint must span the same time, but joint 1 runs "
                    f"{_fmt(first.t0)}..{_fmt(first.tf)} s and joint {number} runs "
                    f"{_fmt(joint.t0)}..{_fmt(joint.tf)} s; give all joints the same t0 and tf"
                )
        self.joints: tuple[Trajectory, ...] = joints
        self._t0, self._tf, self._duration = first.t0, first.tf, first.duration

    @property
    def n_joints(self) -> int:
        """Number of joints."""
        return len(self.joints)

    @property
    def mode(self) -> str | None:
        """The via-point mode shared by the joints (None if they differ or have none)."""
        modes = {getattr(j, "mode", None) for j in self.joints}
        return modes.pop() if len(modes) == 1 else None

    @property
    def knots(self) -> np.ndarray:
        """Times of the start, the via points and the end (of every joint), in seconds."""
        return np.unique(np.concatenate([j.knots for j in self.joints]))

    @property
    def angles(self) -> np.ndarray:
        """θ at every knot in degrees, shaped ``(len(knots), n_joints)``."""
        return self._evaluate(self.knots, 0)

    @property
    def via_velocities(self) -> np.ndarray:
        """θ̇ at every knot in deg/s, shaped ``(len(knots), n_joints)``."""
        return self._evaluate(self.knots, 1)

    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:
        return np.stack([joint._evaluate(t, order) for joint in self.joints], axis=-1)

    def _extreme(self, order: int) -> Peak:
        peaks = [joint._extreme(order) for joint in self.joints]
        return Peak(np.array([p.value for p in peaks]), np.array([p.t for p in peaks]))

    def _rows(self) -> list[CoefficientRow]:
        return [
            row._replace(joint=number)
            for number, joint in enumerate(self.joints, start=1)
            for row in joint._rows()
        ]

    def __repr__(self) -> str:
        inner = ", ".join(repr(j) for j in self.joints)
        return f"JointTrajectory({self.n_joints} joints: {inner})"


def _via_velocities(
    angles: np.ndarray, times: np.ndarray, mode: str, v0: float, vf: float
) -> np.ndarray:
    """Velocity at every knot (deg/s) for the given mode; the ends are v0 and vf."""
    velocities = np.empty(len(angles))
    velocities[0], velocities[-1] = v0, vf
    if len(angles) == 2:
        return velocities
    with np.errstate(all="ignore"):  # an overflow shows as inf or nan, refused below
        _interior_velocities(velocities, angles, times, mode, v0, vf)
    bad = np.flatnonzero(~np.isfinite(velocities))
    if bad.size:
        i = int(bad[0])
        raise InvalidInputError(
            f"the velocity at via point {i} (angles[{i}] = {float(angles[i])!r} at times[{i}] = "
            f"{float(times[i])!r} s) overflows: the angles change too much for the times between "
            "them; give smaller angles or times further apart"
        )
    return velocities


def _interior_velocities(
    velocities: np.ndarray, angles: np.ndarray, times: np.ndarray, mode: str, v0: float,
    vf: float,
) -> None:
    """Fill in the velocities at the interior knots (the ends are set)."""
    durations = np.diff(times)
    changes = np.diff(angles)
    if mode == "stop":
        velocities[1:-1] = 0.0
    elif mode == "heuristic":
        slopes = changes / durations
        before, after = slopes[:-1], slopes[1:]
        same_direction = (np.sign(before) == np.sign(after)) & (before != 0)
        velocities[1:-1] = np.where(same_direction, (before + after) / 2, 0.0)
    else:  # "smooth": θ̈ continuous at each interior knot i
        # T_i v_{i-1} + 2 (T_{i-1} + T_i) v_i + T_{i-1} v_{i+1}
        #     = 3 (Δ_{i-1} T_i / T_{i-1} + Δ_i T_{i-1} / T_i)
        before_t, after_t = durations[:-1], durations[1:]
        rhs = 3 * (changes[:-1] * after_t / before_t + changes[1:] * before_t / after_t)
        rhs[0] -= after_t[0] * v0
        rhs[-1] -= before_t[-1] * vf
        size = len(rhs)
        matrix = np.diag(2 * (before_t + after_t))
        matrix[np.arange(size - 1), np.arange(1, size)] = before_t[:-1]
        matrix[np.arange(1, size), np.arange(size - 1)] = after_t[1:]
        velocities[1:-1] = np.linalg.solve(matrix, rhs) if np.isfinite(rhs).all() else np.nan


def _check_times(times: Any, count: int, what: str) -> np.ndarray:
    times = _finite_array("times", times, "give one time in seconds per point")
    if times.ndim != 1:
        raise InvalidInputError(
            f"times must be a flat list of seconds, got shape {times.shape}; "
            "all joints share one list of times"
        )
    if len(times) != count:
        raise InvalidInputError(
            f"{what} has {count} values but times has {len(times)}; give one time per {what} value"
        )
    if count < 2:
        raise InvalidInputError(
            f"a trajectory needs at least 2 points (a start and a goal), got {count}; "
            "add the goal angle and its time"
        )
    if not (times[1:] > times[:-1]).all():
        i = int(np.flatnonzero(times[1:] <= times[:-1])[0]) + 1
        raise InvalidInputError(
            f"times must be strictly increasing, but times[{i}] = {float(times[i])!r} does not "
            f"come after times[{i - 1}] = {float(times[i - 1])!r}; list the times in order, "
            "in seconds"
        )
    with np.errstate(over="ignore"):
        steps = np.diff(times)
    for i, step in enumerate(steps.tolist()):
        what = f"times[{i + 1}] - times[{i}] = {step!r} s"
        if step < _MIN_DURATION:
            raise InvalidInputError(
                f"{what} is too short: each segment must last at least {_MIN_DURATION:g} s "
                f"(a shorter one makes the coefficients, which scale like 1/T³, overflow); "
                "space the times further apart"
            )
        if step > _MAX_DURATION:
            raise InvalidInputError(
                f"{what} is too long: each segment may last at most {_MAX_DURATION:g} s "
                "(about 11.6 days); give the times in seconds, closer together"
            )
        _check_start(f"times[{i}]", float(times[i]), step, f"times[{i + 1}] - times[{i}]",
                     "measure the times from the start of the move (times[0] = 0)")
    return times


def _one_joint(
    angles: np.ndarray, times: np.ndarray, mode: str, v0: float, vf: float
) -> PiecewiseTrajectory:
    velocities = _via_velocities(angles, times, mode, v0, vf)
    segments = []
    for i in range(len(angles) - 1):
        try:
            segments.append(CubicTrajectory(angles[i], angles[i + 1], times[i + 1] - times[i],
                                            velocities[i], velocities[i + 1], t0=times[i]))
        except InvalidInputError as error:
            raise InvalidInputError(
                f"segment {i + 1} (times[{i}] = {float(times[i])!r} s to times[{i + 1}] = "
                f"{float(times[i + 1])!r} s): {error}"
            ) from None
    return PiecewiseTrajectory(segments, mode=mode)


def via_points(
    angles: Sequence[float],
    times: Sequence[float],
    mode: str = "heuristic",
    v0: float = 0.0,
    vf: float = 0.0,
) -> PiecewiseTrajectory:
    """Cubics through every via point of one joint, one cubic per segment.

    Each segment is a :func:`cubic` from one via angle to the next. The modes
    choose the velocity at the interior via points:

    ``"stop"``
        the joint rests at every via point (θ̇ = 0).
    ``"heuristic"``
        Craig's rule: the average of the slopes of the two adjacent segments,
        or 0 where the slope changes sign or either slope is 0. θ̇ is
        continuous, θ̈ jumps.
    ``"smooth"``
        the velocities that make θ̈ continuous too (a tridiagonal linear
        system, solved with numpy), given ``v0`` and ``vf``.

    Parameters
    ----------
    angles : sequence of float
        Angles in degrees, start, via points, goal (at least 2).
    times : sequence of float
        When each angle is reached, in seconds, strictly increasing.
    mode : {"heuristic", "stop", "smooth"}
    v0, vf : float, optional
        Velocities at the start and the goal in deg/s.

    Returns
    -------
    PiecewiseTrajectory
        with ``.segments``, ``.via_velocities``, ``.coefficient_table()``.

    Raises
    ------
    InvalidInputError
        Unknown mode, mismatched lengths, fewer than 2 points, times not
        strictly increasing, non-finite values, or a 2-D ``angles`` (use
        :func:`joint_trajectory` for several joints).

    Examples
    --------
    >>> traj = via_points([20, 50, 68], [0, 2, 4], mode="heuristic")
    >>> traj.via_velocities.tolist()
    [0.0, 12.0, 0.0]
    >>> traj.position(2), traj.velocity(2)
    (50.0, 12.0)
    >>> via_points([20, 50, 20], [0, 2, 4]).via_velocities.tolist()  # slope changes sign
    [0.0, 0.0, 0.0]
    """
    mode = _choice("mode", mode, MODES)
    angles = _finite_array("angles", angles, _FIX_ANGLE)
    if angles.ndim != 1:
        raise InvalidInputError(
            f"angles must be one flat list of degrees for one joint, got shape {angles.shape}; "
            "for several joints use joint_trajectory(angles_per_joint, times)"
        )
    times = _check_times(times, len(angles), "angles")
    v0 = _finite("v0", v0, _FIX_VELOCITY)
    vf = _finite("vf", vf, _FIX_VELOCITY)
    return _one_joint(angles, times, mode, v0, vf)


def _per_joint(name: str, value: Any, count: int) -> np.ndarray:
    values = _finite_array(name, value, _FIX_VELOCITY)
    if values.ndim == 0:
        return np.full(count, float(values))
    if values.shape != (count,):
        raise InvalidInputError(
            f"{name} must be one number or one per joint ({count}), got {value!r}; "
            f"give {count} velocities in deg/s"
        )
    return values


def joint_trajectory(
    angles_per_joint: Sequence[Sequence[float]],
    times: Sequence[float],
    mode: str = "heuristic",
    v0: float | Sequence[float] = 0.0,
    vf: float | Sequence[float] = 0.0,
) -> JointTrajectory:
    """Via-point cubics for several joints that share the times.

    Parameters
    ----------
    angles_per_joint : 2-D array-like, shape (n_joints, n_points)
        One row of angles in degrees per joint: ``[[θ1 at each point], [θ2 ...]]``.
    times : sequence of float
        When the points are reached, in seconds, strictly increasing.
    mode : {"heuristic", "stop", "smooth"}
        See :func:`via_points`.
    v0, vf : float or sequence of float, optional
        Start and end velocities in deg/s, one for all joints or one per joint.

    Returns
    -------
    JointTrajectory
        ``position(t)`` etc. are shaped ``(len(t), n_joints)``.

    Examples
    --------
    >>> traj = joint_trajectory([[0, 45, 90], [90, 60, 0]], [0, 1, 3], mode="smooth")
    >>> traj.position([0, 1, 3]).tolist()
    [[0.0, 90.0], [45.0, 60.0], [90.0, 0.0]]
    >>> traj.sample(0.5).theta.shape
    (7, 2)
    """
    mode = _choice("mode", mode, MODES)
    angles = _finite_array("angles_per_joint", angles_per_joint, _FIX_ANGLE)
    if angles.ndim != 2:
        raise InvalidInputError(
            "angles_per_joint must be 2-D, one row of angles per joint, got shape "
            f"{angles.shape}; for one joint use via_points(angles, times)"
        )
    count = angles.shape[0]
    times = _check_times(times, angles.shape[1], "each row of angles_per_joint")
    v0s = _per_joint("v0", v0, count)
    vfs = _per_joint("vf", vf, count)
    return JointTrajectory(
        [_one_joint(angles[j], times, mode, v0s[j], vfs[j]) for j in range(count)]
    )


# --------------------------------------------------------------------------
# why at least a cubic
# --------------------------------------------------------------------------
class ConditionCheck(NamedTuple):
    """One boundary condition of a fitted polynomial: wanted, got, and whether it holds."""

    condition: str
    required: float
    achieved: float
    residual: float
    holds: bool
    imposed: bool


class FitReport:
    """Which of the four rest-to-rest conditions a polynomial of one degree meets.

    Build it with :func:`fit_report`. ``conditions`` holds one
    :class:`ConditionCheck` per condition; ``failing`` those that fail;
    ``polynomial`` the fitted :class:`PolynomialSegment` (to plot it).
    """

    def __init__(self, degree: int, polynomial: PolynomialSegment, conditions, imposed: int):
        fix = "build it with fit_report(theta0, thetaf, tf, degree)"
        if not isinstance(polynomial, PolynomialSegment):
            raise InvalidInputError(
                f"polynomial must be a PolynomialSegment, got {_shown(polynomial)}; {fix}"
            )
        conditions = _items("conditions", conditions, fix)
        if not conditions or not all(isinstance(c, ConditionCheck) for c in conditions):
            raise InvalidInputError(
                f"conditions must be a non-empty list of ConditionCheck, got "
                f"{_shown(conditions)}; {fix}"
            )
        for name, value in (("degree", degree), ("imposed", imposed)):
            if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)) \
                    or value < 0:
                raise InvalidInputError(
                    f"{name} must be a whole number >= 0, got {_shown(value)}; {fix}"
                )
        degree, imposed = int(degree), int(imposed)
        self.degree = degree
        self.polynomial = polynomial
        self.coefficients = polynomial.coefficients
        self.conditions: tuple[ConditionCheck, ...] = tuple(conditions)
        self._imposed = imposed

    @property
    def failing(self) -> tuple[ConditionCheck, ...]:
        """The conditions that do not hold."""
        return tuple(c for c in self.conditions if not c.holds)

    @property
    def all_hold(self) -> bool:
        """True when every condition holds."""
        return not self.failing

    @property
    def verdict(self) -> str:
        """One sentence saying what the degree can and cannot do."""
        size = self.degree + 1
        have = f"{size} coefficient" + ("s" if size > 1 else "")
        wanted = len(self.conditions)
        if self.all_hold:
            return f"degree {self.degree}: all {wanted} conditions hold ({have} for {wanted} conditions)"
        names = ", ".join(c.condition for c in self.failing)
        return f"degree {self.degree}: fails {names} — {have} cannot meet {wanted} conditions"

    def _cells(self) -> list[list[str]]:
        return [
            [c.condition, _fmt(c.required), _fmt(c.achieved), _fmt(c.residual),
             "yes" if c.holds else "NO", "imposed" if c.imposed else "not imposed"]
            for c in self.conditions
        ]

    _HEAD = ("condition", "required", "achieved", "residual", "holds", "")

    def __str__(self) -> str:
        lines = [
            f"{_poly_text(self.coefficients, 'θ', self.polynomial.duration)}  (degree {self.degree}, "
            f"fitted to the first {self._imposed} conditions)"
        ]
        lines += ["  " + line for line in _text_table([self._HEAD] + self._cells(), right=False)]
        lines.append(self.verdict)
        return "\n".join(lines)

    __repr__ = __str__

    def _repr_html_(self) -> str:
        styles = ["" if c.holds else ' style="color:#b00"' for c in self.conditions]
        title = html.escape(_poly_text(self.coefficients, "θ", self.polynomial.duration))
        table = _html_table(self._HEAD, self._cells(), styles)
        return (f"<div><p><b>{title}</b> (degree {self.degree})</p>{table}"
                f"<p>{html.escape(self.verdict)}</p></div>")


class FitComparison:
    """Fit reports for several degrees, shown one after the other (see :func:`why_cubic`)."""

    def __init__(self, reports: Sequence[FitReport]):
        fix = "build it with why_cubic() or from fit_report() results"
        self.reports: tuple[FitReport, ...] = tuple(_items("reports", reports, fix))
        if not all(isinstance(r, FitReport) for r in self.reports):
            raise InvalidInputError(
                f"reports must be a list of FitReport, got {_shown(self.reports)}; {fix}"
            )

    def __iter__(self) -> Iterator[FitReport]:
        return iter(self.reports)

    def __len__(self) -> int:
        return len(self.reports)

    def __getitem__(self, index: int) -> FitReport:
        return self.reports[_index(index, len(self.reports), "report")]

    @property
    def failing(self) -> dict[int, list[str]]:
        """Degree → names of the conditions it fails."""
        return {r.degree: [c.condition for c in r.failing] for r in self.reports}

    def __str__(self) -> str:
        return "\n\n".join(str(r) for r in self.reports)

    __repr__ = __str__

    def _repr_html_(self) -> str:
        return "".join(r._repr_html_() for r in self.reports)


def fit_report(
    theta0: float,
    thetaf: float,
    tf: float,
    degree: int,
    v0: float = 0.0,
    vf: float = 0.0,
) -> FitReport:
    """Fit a polynomial of one degree to the move and report which conditions hold.

    The conditions, in order of priority, are θ(0) = θ0, θ(tf) = θf,
    θ̇(0) = v0, θ̇(tf) = vf. A polynomial of degree d has d + 1 coefficients;
    it is fitted exactly to the first d + 1 conditions (all four, by minimum-
    norm least squares, when d > 3) and checked against all four. So a line
    meets the positions but not the velocities, a quadratic misses
    θ̇(tf), and the cubic meets all four: the lecture's "at least cubic".

    Parameters
    ----------
    theta0, thetaf : float
        Start and goal angles in degrees.
    tf : float
        Duration in seconds, > 0.
    degree : int
        0 to 9.
    v0, vf : float, optional
        Required start and end velocities in deg/s.

    Returns
    -------
    FitReport

    Examples
    --------
    >>> report = fit_report(20, 68, 4, degree=1)
    >>> [c.condition for c in report.failing]
    ['θ̇(0) = 0', 'θ̇(4) = 0']
    >>> report.failing[0].residual
    12.0
    >>> fit_report(20, 68, 4, degree=3).all_hold
    True
    """
    theta0, thetaf, duration, v0, vf = _move(theta0, thetaf, tf, v0, vf)
    whole = isinstance(degree, (int, np.integer)) and not isinstance(degree, bool)
    if not whole or not 0 <= degree <= 9:
        raise InvalidInputError(
            f"degree must be a whole number from 0 to 9, got {degree!r}; try 1, 2 or 3"
        )
    degree = int(degree)
    wanted = [(0, 0.0, theta0), (0, duration, thetaf), (1, 0.0, v0), (1, duration, vf)]
    size = degree + 1
    # solve in s = t / tf (well conditioned), then a_j = b_j / tf**j
    rows = np.array([_derivative_factors(order, tau / duration, size) for order, tau, _ in wanted])
    targets = np.array([value * duration**order for order, _, value in wanted])
    imposed = min(size, len(wanted))
    if size <= len(wanted):
        scaled = np.linalg.solve(rows[:size], targets[:size])
    else:
        scaled = np.linalg.lstsq(rows, targets, rcond=None)[0]
    with np.errstate(all="ignore"):
        coefficients = scaled / duration ** np.arange(size)
    bound = _largest_value(coefficients, duration)
    if _too_large(bound):
        raise InvalidInputError(
            f"fit_report(theta0={theta0!r}, thetaf={thetaf!r}, tf={duration!r}, degree={degree}, "
            f"v0={v0!r}, vf={vf!r}) would reach values {_reach(bound)}; give smaller angles and "
            "velocities"
        )
    polynomial = PolynomialSegment(coefficients, duration)
    scale = 1.0 + max(abs(theta0), abs(thetaf), abs(v0) * duration, abs(vf) * duration)
    checks = []
    for i, (order, tau, value) in enumerate(wanted):
        achieved = float(polynomial._evaluate(np.array([tau]), order)[0])
        residual = achieved - value
        tolerance = 1e-9 * scale / (duration if order else 1.0)
        checks.append(ConditionCheck(
            f"{_SYMBOLS[order]}({_fmt(tau)}) = {_fmt(value)}", value, achieved, residual,
            abs(residual) <= tolerance, i < imposed,
        ))
    return FitReport(degree, polynomial, checks, imposed)


def why_cubic(
    theta0: float = 20.0, thetaf: float = 68.0, tf: float = 4.0, degrees: Sequence[int] = (1, 2, 3)
) -> FitComparison:
    """The lecture's argument for a cubic: fit degrees 1, 2, 3 and compare.

    Parameters
    ----------
    theta0, thetaf, tf : float, optional
        The move (default: the lecture's 20° → 68° in 4 s), from rest to rest.
    degrees : sequence of int, optional
        Degrees to compare.

    Returns
    -------
    FitComparison

    Examples
    --------
    >>> why_cubic().failing
    {1: ['θ̇(0) = 0', 'θ̇(4) = 0'], 2: ['θ̇(4) = 0'], 3: []}
    """
    fix = "give a list of degrees from 0 to 9, e.g. (1, 2, 3)"
    degrees = _items("degrees", degrees, fix)
    if not degrees:
        raise InvalidInputError(f"degrees is empty; {fix}")
    return FitComparison([fit_report(theta0, thetaf, tf, d) for d in degrees])
