"""The trajectories' input checks and limits (durations, start times, sizes)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from lecturekit._validate import finite as _finite
from lecturekit._validate import positive as _positive
from lecturekit._validate import shown as _shown
from lecturekit.errors import InvalidInputError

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
