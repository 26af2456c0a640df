"""The one polynomial (:class:`PolynomialSegment`), and the cubic and quintic built from it."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.polynomial import polynomial as npoly

from lecturekit._validate import finite as _finite
from lecturekit._validate import finite_array as _finite_array
from lecturekit._validate import shown as _shown
from lecturekit.errors import InvalidInputError
from lecturekit.trajectory.base import CoefficientRow, Peak, Trajectory
from lecturekit.trajectory.checks import (
    _FIX_ACCELERATION,
    _FIX_T0,
    _MAX_DEGREE,
    _SYMBOLS,
    _check_duration,
    _check_start,
    _largest_value,
    _move,
    _reach,
    _too_large,
)
from lecturekit.trajectory.text import (
    _coefficient_texts,
    _linear_text,
    _ljust,
    _power_text,
    _Text,
    fmt,
    poly_text,
)


# --------------------------------------------------------------------------
# the one polynomial
# --------------------------------------------------------------------------
def _derivative_factors(order: int, tau: float, size: int) -> np.ndarray:
    """Row of d^order/dτ^order of (1, τ, τ², ...) at τ: j!/(j-order)! τ^(j-order)."""
    row = np.zeros(size)
    for j in range(order, size):
        row[j] = math.factorial(j) / math.factorial(j - order) * tau ** (j - order)
    return row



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
            f"PolynomialSegment(coefficients=({coefficients}), duration={fmt(self._duration)}, "
            f"t0={fmt(self._t0)})"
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
            f"{self._kind} trajectory: {fmt(self.theta0)}° → {fmt(self.thetaf)}° "
            f"in {fmt(duration)} s (t measured from t0 = {fmt(self._t0)} s)",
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
                right = f"{names[order]} = {fmt(value / row[order])}"
                if row[order] != 1:
                    right = f"{fmt(row[order])} {names[order]} = {fmt(value)}  ⇒  {right}"
            else:
                rest = value - sum(row[j] * self._coefficients[j] for j in known)
                terms = [(row[j], names[j]) for j in range(size) if j not in known and row[j]]
                right = f"{_linear_text(terms)} = {fmt(rest)}"
            left = f"{_SYMBOLS[order]}({fmt(tau)}) = {fmt(value)}"
            lines.append(f"  {_ljust(left, 16)}⇒  {right}")
        texts = _coefficient_texts(self._coefficients, duration)
        solution = (f"{n} = {c}" for n, c in zip(names, texts, strict=True))
        lines.append("Solution: " + ", ".join(solution))
        lines += ["  " + poly_text(self._derivatives[k], _SYMBOLS[k], duration) for k in range(3)]
        return _Text("\n".join(lines))

    def _too_large_message(self, coefficients: np.ndarray, bound: float) -> str:
        arguments = ", ".join(f"{k}={v!r}" for k, v in self._arguments.items())
        return (
            f"{self._kind.lower()}({arguments}) would reach angles, velocities or accelerations "
            f"{_reach(bound)}; give smaller angles and velocities, or a longer tf"
        )

    def __repr__(self) -> str:
        arguments = ", ".join(f"{k}={fmt(v)}" for k, v in self._arguments.items())
        coefficients = ", ".join(_coefficient_texts(self._coefficients, self._duration))
        return f"{self._kind}Trajectory({arguments}; coefficients ({coefficients}))"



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
