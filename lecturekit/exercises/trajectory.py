"""Checkers for notebooks 05-08: grids, replanning, cubic trajectories, roadmaps.

Every checker works out the right answer with the library itself (``cubic``,
``via_points``, ``astar``, ``check_heuristic``, ``visibility_graph``), never
from a typed-in number, and returns a :class:`~lecturekit.exercises.base.Feedback`:

- "not answered yet" while the answer is still ``None`` or ``...``;
- advice on the form expected when the answer has the wrong type or length;
- the first value that differs and, where it can tell, the likely
  misconception (a3 with tf² instead of tf³, the sign of a3, a1 not taken
  from θ̇(0) = 0, the peak at the wrong time, Manhattan with diagonal moves,
  the old cost kept after an obstacle appeared, ...);
- equivalent answers accepted: tuples, lists, numpy arrays, dicts keyed
  ``"a0"``…; ints or floats; rounded values (within 0.5 %, so three
  significant digits are enough);
- never the right answer: a message may quote the student's own numbers and
  the exercise's inputs, never the value asked for.

>>> check_cubic_coefficients(20, 68, 4, None).status
'not answered'
>>> print(check_cubic_coefficients(20, 68, 4, (20, 0, 9, -6)))
✘ cubic coefficients: a3 is wrong: it looks like -2(θf − θ0)/tf², with tf squared. \
The slide's a3 = −2(θf − θ0)/tf³ is right (the spoken line says tf², a slip): the cubic term \
needs tf cubed.
"""

from __future__ import annotations

import math
import numbers
import re
from collections.abc import Callable, Mapping, Sequence

import numpy as np

from lecturekit.exercises.base import (
    TOO_LARGE,
    Feedback,
    checker,
    correct,
    invalid,
    is_unanswered,
    not_answered,
    read_number,
    shown,
    whole_value,
    wrong,
)
from lecturekit.exercises.safety import StudentCodeError, call_with_limit
from lecturekit.exercises.safety import time_limit as _time_limit

__all__ = [
    "check_cubic_coefficients",
    "check_peak_velocity",
    "check_trajectory_values",
    "check_via_velocities",
    "check_grid_expansions",
    "check_heuristic_admissible_on_grid",
    "check_replan_cost",
    "check_dstar_raise",
    "check_roadmap_path",
    "check_segment_test",
]

#: Relative tolerance for numbers: 0.5 % (three significant digits pass).
REL_TOL = 5e-3
#: Absolute tolerance, for values that should be 0.
ABS_TOL = 1e-3


# ---------------------------------------------------------------------- shared helpers
def _close(a: float, b: float) -> bool:
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= max(ABS_TOL, REL_TOL * abs(b))


def _num(x: float) -> str:
    """A student's number as they would recognise it (4 significant digits)."""
    if math.isinf(x):
        return "∞" if x > 0 else "-∞"
    x = float(x)
    if abs(x) < 1e-12:
        return "0"
    return f"{x:.4g}"


def _is_number(x) -> bool:
    if isinstance(x, (bool, np.bool_)):
        return False
    if isinstance(x, np.ndarray):
        return x.ndim == 0 and x.dtype.kind in "iuf"
    return isinstance(x, numbers.Real)


_INF_WORDS = ("inf", "+inf", "infinity", "∞", "math.inf")


def _as_float(x):
    """``x`` as a float, or None if it is not a number (``"inf"`` and ``"∞"`` are numbers).

    Never raises: ``10**400`` (too large for a float) and ``nan`` are None,
    and so is any other text.
    """
    if isinstance(x, str):
        return math.inf if x.strip().casefold() in _INF_WORDS else None
    if not _is_number(x):
        return None
    value, _ = read_number(x)
    return value


def _not_a_number(name: str, item) -> str:
    """Why ``item`` is not a number, as the start of a message."""
    _, why = read_number(item)
    if why == TOO_LARGE:
        return f"{name} = {shown(item)} is too large to compute with"
    return f"{name} = {shown(item)} is not a number"


def _numbers(answer, names: Sequence[str], exercise: str, example: str):
    """The answer as a list of floats, one per name, or an ``invalid`` Feedback.

    Accepts a tuple, list or 1-D numpy array in order, or a dict keyed by the
    names (``{"a0": ..., "a1": ...}``).
    """
    count = len(names)
    form = (f"give {count} numbers ({', '.join(names)}), e.g. answer = {example}" if count != 1
            else f"give 1 number ({names[0]}) in a list, e.g. answer = {example}")
    if isinstance(answer, str):
        return invalid(exercise, f"you gave text ({shown(answer)}); {form} — numbers, not a string")
    if isinstance(answer, Mapping):
        missing = [n for n in names if n not in answer]
        if missing:
            return invalid(exercise, f"the dict has no key {missing[0]!r}; {form}")
        items = [answer[n] for n in names]
    elif isinstance(answer, np.ndarray):
        if answer.ndim != 1:
            return invalid(exercise, f"you gave an array of shape {answer.shape}; {form} (a flat list)")
        items = answer.tolist()
    elif isinstance(answer, (list, tuple)):
        items = list(answer)
    elif _is_number(answer):
        return invalid(exercise, f"you gave one number; {form}")
    elif hasattr(answer, "coefficients") or hasattr(answer, "position"):
        return invalid(exercise, "you gave a trajectory object; work the numbers out yourself "
                                 f"(that is what the checker does with the library) and {form}")
    else:
        return invalid(exercise, f"you gave a {type(answer).__name__}; {form}")
    if len(items) != count:
        extra = ""
        if names[0] == "a0" and len(items) == 6:
            extra = " (six numbers are a quintic's a0..a5; the cubic stops at a3)"
        elif names[0] == "a0" and len(items) == 3:
            extra = " (three numbers would be a quadratic: the cubic needs a3 as well)"
        return invalid(exercise, f"you gave {len(items)} values; {form}{extra}")
    out = []
    for name, item in zip(names, items):
        value = _as_float(item)
        if value is None:
            return invalid(exercise, f"{_not_a_number(name, item)}; {form}")
        if math.isinf(value):
            return invalid(exercise, f"{name} is infinite; every value here is a finite number")
        out.append(value)
    return out


_NUMBER = re.compile(r"-?\d+(?:\.\d+)?")
_FORMULA_AFTER = re.compile(r"\s?(?:a\d|tf?\b|t[²³]|\()")


def _quoted_numbers(message: str) -> list[tuple[str, float]]:
    """The numbers a message states as values, not the factors inside a formula.

    ``2`` in ``2 a2``, ``a2`` itself, ``18t``, ``√2`` or ``3(θf − θ0)`` is part of a
    formula and skipped; ``18`` in ``18 °/s`` or ``t = 2 s`` is a value.
    """
    out = []
    for m in _NUMBER.finditer(message):
        before = message[m.start() - 1] if m.start() else " "
        if before.isalnum() or before in "√_":
            continue
        if _FORMULA_AFTER.match(message, m.end()):
            continue
        out.append((m.group(), float(m.group())))
    return out


def _guard(feedback: Feedback, secrets, allowed=()) -> Feedback:
    """Make sure a message quotes no secret value (unless the student wrote it themselves).

    A value in the message that matches a secret to the digits shown makes
    the checker fall back to a generic hint: it must never give the answer
    away, even by accident.
    """
    if feedback.correct:
        return feedback
    allowed = [float(a) for a in allowed if a is not None and math.isfinite(float(a))]
    secrets = [float(s) for s in secrets if s is not None and math.isfinite(float(s))]
    for token, value in _quoted_numbers(feedback.message):
        digits = len(token.split(".")[1]) if "." in token else 0
        tol = 0.5 * 10 ** -digits + 1e-12
        for s in secrets:
            if abs(s) < 1e-9 or abs(value - s) > tol:
                continue
            if any(abs(value - a) <= tol for a in allowed):
                continue
            return Feedback(feedback.exercise, feedback.status,
                            "this value is not right yet; check your working step by step.")
    return feedback


# ---------------------------------------------------------------------- the cubic
_CUBIC_NAMES = ("a0", "a1", "a2", "a3")


def _solve2(m, rhs):
    try:
        return [float(v) for v in np.linalg.solve(np.array(m, float), np.array(rhs, float))]
    except np.linalg.LinAlgError:
        return None


@checker
def check_cubic_coefficients(theta0, thetaf, tf, answer, v0=0.0, vf=0.0, *,
                             exercise: str = "cubic coefficients") -> Feedback:
    """Check (a0, a1, a2, a3) of the cubic from ``theta0`` to ``thetaf`` in ``tf`` s.

    The right answer is :func:`lecturekit.trajectory.cubic` ``(theta0, thetaf,
    tf, v0, vf).coefficients``.

    >>> check_cubic_coefficients(20, 68, 4, [20, 0, 9, -1.5]).correct
    True
    >>> print(check_cubic_coefficients(20, 68, 4, (20, 0, 9, 1.5)).message.split(":")[0])
    a3 has the wrong sign
    """
    from lecturekit.trajectory import cubic

    traj = cubic(theta0, thetaf, tf, v0=v0, vf=vf)
    right = list(traj.coefficients)
    inputs = [theta0, thetaf, tf, v0, vf]
    if is_unanswered(answer):
        return not_answered(exercise, "Give the four numbers (a0, a1, a2, a3).")
    got = _numbers(answer, _CUBIC_NAMES, exercise, "(a0, a1, a2, a3)")
    if isinstance(got, Feedback):
        return got
    if all(_close(g, r) for g, r in zip(got, right)):
        return correct(exercise, "correct: all four conditions hold with these coefficients.")
    return _guard(_cubic_feedback(exercise, got, right, float(theta0), float(thetaf), float(tf),
                                  float(v0), float(vf)), right, got + inputs)


def _cubic_feedback(exercise, got, right, theta0, thetaf, tf, v0, vf) -> Feedback:
    d = thetaf - theta0
    rest = v0 == 0 and vf == 0
    if all(_close(g, r) for g, r in zip(got, reversed(right))):
        return wrong(exercise, "these are the right numbers in reverse order: give a0 (the constant "
                               "term) first and a3 (the t³ term) last.")
    if _close(got[2], right[3]) and _close(got[3], right[2]) and not _close(right[2], right[3]):
        return wrong(exercise, "a2 and a3 are swapped: a2 belongs to t², a3 to t³.")
    reached = got[0] + got[1] * tf + got[2] * tf**2 + got[3] * tf**3
    speed_end = got[1] + 2 * got[2] * tf + 3 * got[3] * tf**2
    check_line = (f" With your coefficients θ({_num(tf)}) = {_num(reached)}° and "
                  f"θ̇({_num(tf)}) = {_num(speed_end)} °/s; compare them with the conditions at the end.")
    first = next(i for i in range(4) if not _close(got[i], right[i]))
    g = got[first]
    if first == 0:
        if _close(g, thetaf) and theta0 != thetaf:
            why = "a0 is the angle at t = 0, the start angle, not the goal angle."
        elif _close(g, d):
            why = "a0 is the start angle itself, not the change of angle θf − θ0."
        else:
            why = ("put t = 0 into θ(t) = a0 + a1 t + a2 t² + a3 t³: only a0 is left, and θ(0) is "
                   "the start angle.")
        return wrong(exercise, f"a0 is wrong: {why}")
    if first == 1:
        at_rest = "the joint starts at rest" if v0 == 0 else "the joint starts with velocity v0"
        return wrong(exercise, "a1 is wrong: it comes from θ̇(0), not from the position. Put t = 0 into "
                               f"θ̇(t) = a1 + 2 a2 t + 3 a3 t²: only a1 is left, and {at_rest}.")
    if rest:
        slip_t2 = _solve2([[tf**2, 3 * tf**2], [2 * tf, 3 * tf**2]], [d, 0])  # T2: 16a2 + 48a3
        slip_t1 = _solve2([[tf**2, tf], [2 * tf, tf]], [d, 0])                # T1: 16a2 + 4a3
        for slip, line in ((slip_t2, "16 a2 + 48 a3 = 48"), (slip_t1, "16 a2 + 4 a3 = 48")):
            if slip and _close(got[2], slip[0]) and _close(got[3], slip[1]):
                return wrong(exercise, "a2 and a3 solve the board's slipped equation (the lecture's "
                                       f"{line}): in θ(tf) = θf the factor of a3 is tf³, so for "
                                       "tf = 4 the line reads 16 a2 + 64 a3 = 48." + check_line)
    if first == 2:
        if rest and _close(g, 3 * d / tf) and not _close(tf, 1):
            why = "it looks like 3(θf − θ0)/tf: the denominator is tf², not tf."
        elif rest and _close(g, -3 * d / tf**2):
            why = "its sign is flipped: use θf − θ0 (goal minus start), not θ0 − θf."
        elif rest and _close(g, 3 * thetaf / tf**2) and theta0 != 0:
            why = "it looks like 3 θf/tf²: use the change of angle θf − θ0, not the goal angle."
        elif rest and _close(g, 2 * d / tf**2):
            why = "it looks like 2(θf − θ0)/tf²: solve the two end conditions together again."
        else:
            why = ("solve the two equations from θ(tf) = θf and θ̇(tf) = 0 together "
                   "(a0 and a1 already substituted).")
        return wrong(exercise, f"a2 is wrong: {why}" + check_line)
    # a3 (a0, a1, a2 right)
    if rest and _close(g, -2 * d / tf**2) and not _close(tf, 1):
        why = ("it looks like -2(θf − θ0)/tf², with tf squared. The slide's a3 = −2(θf − θ0)/tf³ is right "
               "(the spoken line says tf², a slip): the cubic term needs tf cubed.")
        return wrong(exercise, f"a3 is wrong: {why}")
    if _close(-g, right[3]):
        direction = "larger" if d > 0 else "smaller"
        return wrong(exercise, f"a3 has the wrong sign: for a move to a {direction} angle the t³ term "
                               "must brake the joint so that it arrives at rest." + check_line)
    if rest and _close(g, -2 * thetaf / tf**3) and theta0 != 0:
        why = "it looks like −2 θf/tf³: use the change of angle θf − θ0, not the goal angle."
    else:
        why = "with your a2, solve θ̇(tf) = 2 a2 tf + 3 a3 tf² = 0 (or θ(tf) = θf) for a3."
    return wrong(exercise, f"a3 is wrong: {why}" + check_line)


# ---------------------------------------------------------------------- peak velocity
@checker
def check_peak_velocity(theta0, thetaf, tf, answer, *, exercise: str = "peak velocity") -> Feedback:
    """Check ``(peak velocity in °/s, time in s)`` of the rest-to-rest cubic.

    A signed peak (negative for a move to a smaller angle) and its magnitude
    are both accepted.

    >>> check_peak_velocity(20, 68, 4, (18, 2)).correct
    True
    >>> print(check_peak_velocity(20, 68, 4, (12, 2)).message.split(":")[0])
    12 °/s is the average velocity (θf − θ0)/tf
    """
    from lecturekit.trajectory import cubic

    traj = cubic(theta0, thetaf, tf)
    peak = traj.peak_velocity
    signed = float(traj.velocity(peak.t))
    if is_unanswered(answer):
        return not_answered(exercise, "Give a pair (peak velocity in °/s, time in s).")
    if isinstance(answer, tuple) and hasattr(answer, "_asdict") and {"value", "t"} <= set(answer._fields):
        answer = (answer.value, answer.t)
    if isinstance(answer, Mapping):
        keys = {k.casefold(): k for k in answer if isinstance(k, str)}
        vk = next((keys[k] for k in ("value", "velocity", "v", "peak") if k in keys), None)
        tk = next((keys[k] for k in ("t", "time") if k in keys), None)
        if vk is None or tk is None:
            return invalid(exercise, "give a pair (peak velocity, time), or a dict with keys 'value' and 't'")
        answer = (answer[vk], answer[tk])
    got = _numbers(answer, ("peak velocity", "time"), exercise, "(v_peak, t_peak)")
    if isinstance(got, Feedback):
        if _is_number(answer):
            return invalid(exercise, "you gave one number; give both the peak velocity (°/s) and "
                                     "when it happens (s), as a pair (v_peak, t_peak)")
        return got
    v, t = got
    value_ok = _close(v, peak.value) or _close(v, signed)
    time_ok = _close(t, peak.t)
    if value_ok and time_ok:
        return correct(exercise, "correct: θ̈ = 0 there, so θ̇ is largest in the middle of the move.")
    secrets = [peak.value, signed, peak.t]
    allowed = [v, t, theta0, thetaf, tf]
    d = float(thetaf) - float(theta0)
    tf = float(tf)
    a2, a3 = traj.coefficients[2], traj.coefficients[3]
    if not value_ok:
        if _close(abs(v), abs(d) / tf):
            msg = (f"{_num(v)} °/s is the average velocity (θf − θ0)/tf: the cubic starts and ends at "
                   "rest, so in the middle it must move faster than the average.")
        elif _close(v, -signed):
            msg = "the size is right but the sign is not: the joint moves towards θf the whole time."
        elif _close(abs(v), 6 * abs(d) / tf**2):
            msg = (f"{_num(v)} is the size of θ̈ at the ends (°/s²), an acceleration: the peak "
                   "velocity is a value of θ̇.")
        elif a3 < 0 and _close(abs(v), _t5_peak(a2, a3)):
            msg = ("that is the peak of the board's slipped θ̇(t) = 18t − 4.5t³ (T5). Differentiate "
                   "θ(t) = a0 + a2 t² + a3 t³ again: θ̇(t) = 2 a2 t + 3 a3 t², with t², not t³.")
        elif time_ok:
            msg = "the time is right; evaluate θ̇(t) = 2 a2 t + 3 a3 t² at that time again."
        elif _close(v, float(traj.velocity(min(max(t, 0.0), tf)))) and 0 <= t <= tf:
            msg = (f"θ̇({_num(t)}) is indeed {_num(v)} °/s, but it is not the largest value: θ̇ is "
                   "largest where θ̈(t) = 2 a2 + 6 a3 t is 0.")
        else:
            msg = ("the peak velocity is where θ̈(t) = 0; solve 2 a2 + 6 a3 t = 0 for t, then put "
                   "that t into θ̇(t).")
        return _guard(wrong(exercise, msg), secrets, allowed)
    if _close(t, 0) or _close(t, tf):
        msg = ("at t = 0 and t = tf the joint is at rest (θ̇ = 0): the peak cannot be at an end. "
               "Find where θ̈(t) = 0.")
    elif t < 0 or t > tf:
        msg = f"t = {_num(t)} s lies outside the move (0 to {_num(tf)} s)."
    else:
        msg = ("the value is right but the time is not: θ̇ is largest where θ̈(t) = 2 a2 + 6 a3 t "
               "= 0 (for a rest-to-rest cubic θ̇ is a parabola, symmetric about that time).")
    return _guard(wrong(exercise, msg), secrets, allowed)


def _t5_peak(a2: float, a3: float) -> float:
    """Peak of the slipped velocity 2 a2 t + 3 a3 t³ (its θ̈ would be 2 a2 + 9 a3 t²)."""
    t = math.sqrt(-2 * a2 / (9 * a3))
    return abs(2 * a2 * t + 3 * a3 * t**3)


# ---------------------------------------------------------------------- values at a time
@checker
def check_trajectory_values(theta0, thetaf, tf, t, answer, *,
                            exercise: str = "θ, θ̇, θ̈ at t") -> Feedback:
    """Check ``(θ, θ̇, θ̈)`` at time ``t`` of the rest-to-rest cubic (degrees, °/s, °/s²).

    >>> check_trajectory_values(20, 68, 4, 1, (27.5, 13.5, 9)).correct
    True
    """
    from lecturekit.trajectory import cubic

    traj = cubic(theta0, thetaf, tf)
    t = float(t)
    right = [traj.position(t), traj.velocity(t), traj.acceleration(t)]
    if is_unanswered(answer):
        return not_answered(exercise, "Give three numbers (θ, θ̇, θ̈) at that time.")
    names = ("θ", "θ̇", "θ̈")
    got = _numbers(answer, names, exercise, "(theta, theta_dot, theta_ddot)")
    if isinstance(got, Feedback):
        return got
    if all(_close(g, r) for g, r in zip(got, right)):
        return correct(exercise, "correct.")
    a0, a1, a2, a3 = traj.coefficients
    first = next(i for i in range(3) if not _close(got[i], right[i]))
    g = got[first]
    if _close(g, math.radians(right[first])) and not _close(right[first], 0):
        msg = f"{names[first]} looks like it is in radians; the lecture works in degrees."
    elif first == 0:
        msg = "θ is wrong: put t into θ(t) = a0 + a1 t + a2 t² + a3 t³."
    elif first == 1:
        if _close(g, a1 + 2 * a2 * t + 3 * a3 * t**3):
            msg = ("θ̇ is wrong: it matches the board's slip θ̇(t) = 18t − 4.5t³ (T5). The derivative "
                   "of a3 t³ is 3 a3 t², so the velocity has t², not t³.")
        else:
            msg = "θ̇ is wrong: differentiate θ(t) once, θ̇(t) = a1 + 2 a2 t + 3 a3 t², and put t in."
    else:
        if _close(g, -right[2]):
            msg = "θ̈ has the wrong sign: θ̈(t) = 2 a2 + 6 a3 t; watch the sign of a3."
        else:
            msg = "θ̈ is wrong: differentiate twice, θ̈(t) = 2 a2 + 6 a3 t."
    return _guard(wrong(exercise, msg), right, got + [theta0, thetaf, tf, t])


# ---------------------------------------------------------------------- via points
@checker
def check_via_velocities(angles, times, answer, mode: str = "heuristic", *,
                         exercise: str = "via-point velocities") -> Feedback:
    """Check the velocities at the interior via points (°/s), as :func:`via_points` chooses them.

    The answer lists the interior via points only, or every knot (start and
    goal included, both 0).

    >>> check_via_velocities([20, 50, 68], [0, 2, 4], [12]).correct
    True
    """
    from lecturekit.trajectory import via_points

    traj = via_points(angles, times, mode=mode)
    full = [float(v) for v in traj.via_velocities]
    inner = full[1:-1]
    if is_unanswered(answer):
        return not_answered(exercise, f"Give the velocity at each of the {len(inner)} via point(s).")
    if _is_number(answer) and len(inner) == 1:
        answer = [answer]
    names = [f"v{i}" for i in range(1, len(inner) + 1)]
    if (isinstance(answer, (list, tuple)) or (isinstance(answer, np.ndarray) and answer.ndim == 1)) \
            and len(answer) == len(full) and len(full) != len(inner):
        got = _numbers(answer, [f"v{i}" for i in range(len(full))], exercise, "[v1, v2, ...]")
        if isinstance(got, Feedback):
            return got
        got = got[1:-1]
    else:
        got = _numbers(answer, names, exercise, "[v1, ...]" if len(names) > 1 else "[v1]")
        if isinstance(got, Feedback):
            return got
    if all(_close(g, r) for g, r in zip(got, inner)):
        return correct(exercise, "correct.")
    angles = [float(a) for a in angles]
    times = [float(t) for t in times]
    i = next(k for k in range(len(inner)) if not _close(got[k], inner[k]))
    g = got[i]
    k = i + 1  # knot index
    before = (angles[k] - angles[k - 1]) / (times[k] - times[k - 1])
    after = (angles[k + 1] - angles[k]) / (times[k + 1] - times[k])
    where = f"at via point {k} (t = {_num(times[k])} s)"
    if mode == "heuristic":
        if _close(g, 0) and before * after > 0:
            msg = (f"{where} you stopped the joint: that is mode 'stop'. The heuristic keeps moving "
                   "when both neighbouring segments go the same way: average their slopes.")
        elif before * after <= 0 and not _close(g, 0):
            msg = (f"{where} the motion changes direction (or one segment does not move): the "
                   "heuristic then stops the joint instead of averaging.")
        elif _close(g, before) or _close(g, after):
            msg = (f"{where} you used the slope of one segment only; the heuristic averages the "
                   "slopes of the segment before and the segment after.")
        elif _close(g, before + after):
            msg = f"{where} you added the two slopes; the heuristic takes their average."
        elif _close(g, (angles[k + 1] - angles[k - 1]) / 2):
            msg = f"{where} you averaged the angle changes; divide each by its segment's duration first."
        else:
            msg = f"{where}: the slope of a segment is its change of angle divided by its duration."
    elif mode == "stop":
        msg = f"{where}: in mode 'stop' the joint rests at every via point."
    else:
        msg = (f"{where}: in mode 'smooth' the velocities make θ̈ continuous, which couples all via "
               "points in one linear system; solve it (or compare your equations with the library's).")
    return _guard(wrong(exercise, msg), inner, got + angles + times)


# ---------------------------------------------------------------------- grids
@checker
def check_grid_expansions(grid, start, goal, answer, heuristic="default", *,
                          exercise: str = "expansions") -> Feedback:
    """Check how many cells A* (``heuristic="zero"``: Dijkstra) expands, the goal included.

    >>> from lecturekit import GridMap
    >>> grid = GridMap.from_text("S...\\n.##.\\n...G")
    >>> check_grid_expansions(grid, grid.start, grid.goal, 1).status
    'wrong'
    """
    from lecturekit.search import astar, dijkstra

    result = astar(grid, start, goal, heuristic=heuristic)
    n = result.expansions
    if is_unanswered(answer):
        return not_answered(exercise, "Give the number of expanded cells (an int).")
    value = _as_float(answer)
    if value is None:
        why = read_number(answer)[1]
        if why == TOO_LARGE:
            return invalid(exercise, f"{shown(answer)} is too large to compute with; a count of "
                                     "expanded cells is a whole number no larger than the grid")
        if "nan" in why:
            return invalid(exercise, "nan is not a count; a number of cells is a whole number ≥ 0")
        return invalid(exercise, f"give one whole number (the count of expanded cells), got "
                                 f"{type(answer).__name__}; e.g. answer = r.expansions")
    if not math.isfinite(value) or not value.is_integer() or value < 0:
        return invalid(exercise, f"{_num(value)} is not a count; a number of cells is a whole number ≥ 0")
    value = int(value)
    if value == n:
        return correct(exercise, "correct.")
    allowed = [value]
    if heuristic not in ("zero",) and value == dijkstra(grid, start, goal).expansions:
        msg = ("that is how many cells Dijkstra expands (h = 0): the heuristic should have "
               "steered the search towards the goal.")
    elif value == len(grid):
        msg = "that is every free cell: the search stops as soon as the goal is expanded."
    elif value == len(result.path) or value == len(result.path) - 1:
        msg = ("that counts the cells on the path; the search also expands cells it later "
               "abandons (look at the blue CLOSED cells in the picture).")
    elif abs(value - n) == 1:
        msg = "off by one: count the start and the goal too (the goal is expanded last)."
    else:
        msg = "read it from the result: len(r.expanded), or r.expansions."
    return _guard(wrong(exercise, msg), [n], allowed)


@checker
def check_heuristic_admissible_on_grid(grid, goal, answer, *, better_than: str | None = None,
                                       start=None, exercise: str = "admissible heuristic",
                                       time_limit: float | None = None) -> Feedback:
    """Check a heuristic for ``grid`` (a function of a (row, col) cell, or a name).

    It must never overestimate the cheapest cost to ``goal``
    (:func:`~lecturekit.search.check_heuristic`).  With ``better_than`` (a
    heuristic name) and ``start`` it must also expand fewer cells than that one.

    A function is called once per free cell, all calls together under
    ``time_limit`` seconds (default
    :data:`lecturekit.exercises.safety.DEFAULT_SECONDS`): one that loops
    forever, raises or returns something that is not a number ≥ 0 gets
    feedback that says so (and the line of the student's code), never an
    exception or a hung kernel.
    """
    from lecturekit.errors import HeuristicError
    from lecturekit.search import astar, check_heuristic

    seconds = _time_limit(time_limit)
    if is_unanswered(answer):
        return not_answered(exercise, "Give a function h(cell) -> number (or a heuristic name).")
    if not (callable(answer) or isinstance(answer, str)):
        return invalid(exercise, f"give a function of a cell, def h(cell): r, c = cell; ...; "
                                 f"answer = h (got a {type(answer).__name__})")
    heuristic = answer
    if callable(answer):
        cells = grid.free_cells
        try:
            values = call_with_limit(_evaluate_each, answer, cells, seconds=seconds)
        except StudentCodeError as err:
            return invalid(exercise, f"{err}. Your heuristic is called with one (row, col) tuple "
                                     "and must return a number ≥ 0.")
        heuristic = {}
        for cell, value in zip(cells, values):
            number, why = read_number(value)
            if number is None or not math.isfinite(number) or number < 0:
                what = ("too large to compute with" if why == TOO_LARGE else
                        "negative" if number is not None and number < 0 else
                        "not finite" if number is not None else why)
                return invalid(exercise, f"your heuristic returned {shown(value)} for the cell "
                                         f"{cell} ({what}); h must return a finite number ≥ 0 "
                                         "for every cell")
            heuristic[cell] = number
    try:
        report = check_heuristic(grid, goal, heuristic)
    except HeuristicError as err:
        return invalid(exercise, str(err))
    if report.overestimates:
        cell, h, true = report.overestimates[0]
        manhattan = all(
            abs(report.h[c] - (abs(c[0] - goal[0]) + abs(c[1] - goal[1]))) < 1e-9 for c in report.h)
        if manhattan and grid.connectivity == 8:
            return wrong(exercise, "this is the Manhattan distance, which overestimates once diagonal "
                                   f"moves are allowed: at {cell} it says {_num(h)}, but the cheapest "
                                   f"way to the goal costs {_num(true)}. One diagonal step (√2) covers "
                                   "a row and a column, which Manhattan counts as 2.")
        return wrong(exercise, f"not admissible: at {cell} h = {_num(h)}, but the cheapest way to the "
                               f"goal costs only {_num(true)}; A* may then return a longer path.")
    if better_than is not None and start is not None:
        mine = astar(grid, start, goal, heuristic=heuristic).expansions
        theirs = astar(grid, start, goal, heuristic=better_than).expansions
        if mine >= theirs:
            return wrong(exercise, f"admissible, but A* expands {mine} cells with it and {theirs} with "
                                   f"{better_than}: make h larger where you can without ever "
                                   "exceeding the true cost.")
        return correct(exercise, f"correct: admissible, and A* expands {mine} cells with it "
                                 f"({theirs} with {better_than}).")
    return correct(exercise, "correct: h never overestimates, so A* returns a cheapest path.")


def _evaluate_each(h, cells) -> list:
    """``[h(cell) for cell in cells]`` (what the time limit runs: only the student's code inside)."""
    return [h(cell) for cell in cells]


# ---------------------------------------------------------------------- replanning
@checker
def check_replan_cost(grid, robot, goal, blocked, answer, *, exercise: str = "replanned cost") -> Feedback:
    """Check the cost of the cheapest path from ``robot`` to ``goal`` once ``blocked`` cells are walls.

    ``grid`` is the map the robot knew before the discovery (it is not
    changed).  The right answer comes from A* on the updated map, which is
    what D* and D* Lite must return too.
    """
    from lecturekit.search import astar

    known = grid.copy()
    known.set_blocked(blocked)
    after = astar(known, robot, goal)
    if is_unanswered(answer):
        return not_answered(exercise, "Give the cost of the new path from the robot's cell (a number).")
    value = _as_float(answer)
    if value is None:
        reason = read_number(answer)[1]
        why = ("an int too large to compute with" if reason == TOO_LARGE
               else "nan" if "nan" in reason else type(answer).__name__)
        return invalid(exercise, f"give one number (the path cost; math.inf if the goal cannot "
                                 f"be reached), got {why}")
    if _close(value, after.cost):
        return correct(exercise, "correct: the replanned path is a cheapest path on the new map.")
    before = astar(grid, robot, goal)
    allowed = [value]
    if after.found and _close(value, before.cost):
        msg = ("that is the cost before the discovery: the blocked cells raise the cost of every "
               "arc into them, so the old path is no longer available.")
    elif not after.found:
        msg = "once those cells are walls the goal cannot be reached at all (cost ∞)."
    elif grid.start is not None and tuple(robot) != tuple(grid.start) and (
            _close(value, astar(known, grid.start, goal).cost)):
        msg = ("that is the cost from the original start; the robot has already moved, so D* "
               "replans from the cell where it stands.")
    elif grid.start is not None and _close(value, astar(grid, grid.start, robot).cost + after.cost):
        msg = "that adds the part already driven; give the cost still to go from the robot's cell."
    elif _close(value, len(after.path) - 1) and grid.connectivity == 8:
        msg = "that counts steps; a diagonal step costs √2, not 1."
    elif value < after.cost:
        msg = "too cheap: does your path pass through a blocked cell or cut an obstacle's corner?"
    else:
        msg = "there is a cheaper way round the new obstacle."
    return _guard(wrong(exercise, msg), [after.cost], allowed)


def _dstar_replan_events(scenario, discovery: int):
    """Run D* through the scenario up to ``discovery``; the events of that discovery's replan."""
    from lecturekit.search.dstar import DStar

    planner = DStar(scenario.grid, scenario.start, scenario.goal, trace=True)
    planner.plan()
    for i, d in enumerate(scenario.discoveries[:discovery + 1]):
        planner.move_to(tuple(d["at"]))
        planner.set_blocked([tuple(c) for c in d["blocked"]])
        if i < discovery:
            planner.replan()
    begin = len(planner.trace.raw)
    planner.replan()
    return planner, planner.trace.events[begin:]


def _cell(value):
    """``(row, col)`` from an answer's cell (a pair of whole numbers), or None; never raises."""
    if isinstance(value, np.ndarray):
        if value.ndim != 1:
            return None
        value = value.tolist()
    if isinstance(value, (tuple, list)) and len(value) == 2 and all(_is_number(v) for v in value):
        cell = (whole_value(value[0]), whole_value(value[1]))
        return None if None in cell else cell
    return None


@checker
def check_dstar_raise(scenario, answer, discovery: int = 0, *,
                      exercise: str = "first RAISE state") -> Feedback:
    """Check ``(cell, k)``: the first RAISE state D*'s replan takes off OPEN, and its key k.

    The scenario is replayed with :class:`~lecturekit.search.dstar.DStar`:
    plan, move to the discovery's cell, block its cells, replan; the answer is
    read from that replan's trace (its first ``raise`` event).
    """
    _, events = _dstar_replan_events(scenario, discovery)
    raises = [ev for ev in events if ev.kind == "raise"]
    expanded = [ev for ev in events if ev.kind == "expand"]
    if is_unanswered(answer):
        return not_answered(exercise, "Give a pair (cell, k), e.g. ((row, col), k).")
    if isinstance(answer, Mapping):
        answer = (answer.get("cell"), answer.get("k"))
    if not isinstance(answer, (tuple, list)) or len(answer) != 2:
        return invalid(exercise, "give a pair (cell, k): the cell as (row, col) and its key k as a number")
    cell, k = _cell(answer[0]), _as_float(answer[1])
    if cell is None:
        return invalid(exercise, f"the cell {shown(answer[0])} is not a (row, col) pair of whole numbers")
    if k is None:
        return invalid(exercise, f"{_not_a_number('k', answer[1])} (∞ may be written math.inf)")
    if not raises:
        return invalid(exercise, "this discovery raises no state; the exercise needs another scenario")
    first = raises[0]
    allowed = [k, *cell]
    if cell == first.node:
        if _close(k, first.g):
            return correct(exercise, "correct: its key is its old cost, k = min(h_old, h_new) < h = ∞.")
        if math.isinf(k) or _close(k, first.h):
            msg = ("the state is right, but k is not its new h: OPEN holds a raised state with "
                   "k = min(h_old, h_new), the smaller of its cost before and after the change.")
        else:
            msg = "the state is right; its k is the smaller of its h before and after the change."
        return _guard(wrong(exercise, msg), [first.g], allowed)
    if expanded and cell == expanded[0].node:
        msg = (f"{cell} is taken off OPEN first, but as a LOWER state (k = h): the changed arcs led "
               "into it, its own cost did not rise. It passes the change on to the states whose "
               "back-pointers point to it.")
    elif any(ev.node == cell for ev in raises):
        msg = (f"{cell} does become a RAISE state, but not the first one taken off OPEN: OPEN is "
               "sorted by k, smallest first.")
    elif any(ev.node == cell for ev in events if ev.kind == "lower"):
        msg = f"{cell} is processed only as a LOWER state (k = h) in this replan: its cost never rose."
    elif cell in {tuple(c) for c in scenario.discoveries[discovery]["blocked"]}:
        msg = (f"{cell} is blocked, but it is not the first RAISE state: which raised state has the "
               "smallest k?")
    else:
        msg = (f"{cell} never becomes a RAISE state in this replan. A RAISE state is one whose cost "
               "to the goal went up: look along the old back-pointers into the new wall.")
    return _guard(wrong(exercise, msg), [first.g], allowed)


# ---------------------------------------------------------------------- roadmaps
@checker
def check_roadmap_path(polygons, start, goal, answer, *, exercise: str = "shortest roadmap path") -> Feedback:
    """Check a path on the visibility graph, given as node names from ``"S"`` to ``"G"``."""
    from lecturekit.roadmap import visibility_graph
    from lecturekit.search import astar

    g = visibility_graph(polygons, start, goal)
    best = astar(g, "S", "G")
    if is_unanswered(answer):
        return not_answered(exercise, "Give the path as a list of node names, e.g. ['S', ..., 'G'].")
    form = "give a list of node names like ['S', 'A1', 'G']"
    if isinstance(answer, str) and len(answer) <= 10_000:
        items = [p for p in re.split(r"[\s,\-–>→]+", answer.strip()) if p]
    elif isinstance(answer, (list, tuple)) and len(answer) <= 10_000:
        items = list(answer)
    else:
        got = "a very long answer" if isinstance(answer, (str, list, tuple)) else type(answer).__name__
        return invalid(exercise, f"{form}, got {got}")
    names = []
    for x in items:
        if not isinstance(x, (str, numbers.Integral)) or isinstance(x, bool) or (
                not isinstance(x, str) and abs(x) > 10**6):
            return invalid(exercise, f"{shown(x)} is not a node name; {form}")
        names.append(str(x).strip())
    items = names
    unknown = [x for x in items if x not in g]
    if unknown:
        return invalid(exercise, f"{shown(unknown[0])} is not a node; the nodes are {', '.join(g.nodes)}")
    if not items or items[0] != "S" or items[-1] != "G":
        return wrong(exercise, "a path starts at 'S' and ends at 'G'.")
    for u, v in zip(items, items[1:]):
        if not g.has_edge(u, v):
            return wrong(exercise, f"{u} and {v} cannot see each other: the segment {u}–{v} passes "
                                   "through an obstacle.")
    cost = sum(g.cost(u, v) for u, v in zip(items, items[1:]))
    if _close(cost, best.cost):
        return correct(exercise, f"correct: collision-free and as short as possible ({_num(cost)}).")
    return _guard(wrong(exercise, f"collision-free, length {_num(cost)}, but there is a shorter way "
                                  "round the obstacles."), [best.cost], [cost])


_SEGMENT_CASES = (
    ("an X", ((0, 0), (2, 2), (0, 2), (2, 0))),
    ("two segments far apart", ((0, 0), (1, 0), (0, 3), (1, 3))),
    ("parallel segments", ((0, 0), (2, 0), (0, 1), (2, 1))),
    ("the lines cross, but beyond the end of the first segment", ((0, 0), (1, 0), (2, -1), (2, 1))),
    ("the lines cross, but beyond the end of the second segment", ((2, -1), (2, 1), (0, 0), (1, 0))),
    ("a V: they share an end point", ((0, 0), (1, 1), (1, 1), (2, 0))),
    ("a T: one ends on the other", ((0, 0), (2, 0), (1, 0), (1, 2))),
    ("overlapping pieces of one line", ((0, 0), (2, 0), (1, 0), (3, 0))),
    ("a steep X", ((0, 0), (0.2, 5), (-1, 3), (1, 2))),
    ("a near miss", ((0, 0), (4, 4), (3, 2.9), (5, 0))),
)


@checker
def check_segment_test(function: Callable, *, exercise: str = "segment crossing test",
                       time_limit: float | None = None) -> Feedback:
    """Check a student's ``crosses(p, q, a, b)`` against :func:`lecturekit.roadmap.segments_cross`.

    Names the first case where the two disagree (touching counts as *not*
    crossing: the robot may graze an obstacle's corner).  The function gets
    ``time_limit`` seconds for all cases together (default
    :data:`lecturekit.exercises.safety.DEFAULT_SECONDS`); one that loops
    forever or raises gets feedback naming the case and the line of its code.
    """
    import time

    from lecturekit.roadmap import segments_cross

    seconds = _time_limit(time_limit)
    if is_unanswered(function):
        return not_answered(exercise, "Give your function: answer = crosses.")
    if not callable(function):
        return invalid(exercise, f"give the function itself (answer = crosses, no brackets), got "
                                 f"{type(function).__name__}")
    deadline = time.monotonic() + seconds
    for name, (p, q, a, b) in _SEGMENT_CASES:
        want = segments_cross(p, q, a, b)
        try:
            got = call_with_limit(function, p, q, a, b,
                                  seconds=max(deadline - time.monotonic(), 1e-3))
        except StudentCodeError as err:
            if err.kind == "timeout":
                text = str(err).replace(f"within {err.seconds:g} s", f"within {seconds:g} s")
                return invalid(exercise, f"{text} (on {name}: {p}–{q} and {a}–{b})")
            return invalid(exercise, f"{err} on {name} {p}–{q} and {a}–{b}; it gets four (x, y) "
                                     "tuples")
        if not isinstance(got, (bool, np.bool_)):
            return invalid(exercise, f"your function returned {shown(got)}; it should return True "
                                     "or False")
        if bool(got) != want:
            if got:
                if "beyond" in name:
                    hint = "both segments must separate each other's end points, not only one of them"
                else:
                    hint = ("touching or overlapping is not crossing: require strictly opposite "
                            "sides (products of orientations < 0, not ≤ 0)")
            else:
                hint = "each segment's end points must lie on opposite sides of the other segment's line"
            return wrong(exercise, f"wrong on {name}: {p}–{q} and {a}–{b}. Hint: {hint}.")
    return correct(exercise, f"correct on all {len(_SEGMENT_CASES)} cases.")
