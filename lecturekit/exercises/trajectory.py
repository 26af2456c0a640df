"""Checkers for the trajectory exercises (notebook 07): cubic coefficients, peak velocity, values, via points.

Every checker works out the right answer with the library itself (``cubic``,
``via_points``), never from a typed-in number, reads the answer with
:mod:`lecturekit.exercises.reader`, and returns a
:class:`~lecturekit.exercises.base.Feedback`:

- "not answered yet" while the answer is still ``None`` or ``...``;
- advice on the form expected when the answer has the wrong type or length;
- the first value that differs and, where it can tell, the likely
  misconception (a3 with tf² instead of tf³, the sign of a3, a1 not taken
  from θ̇(0) = 0, the peak at the wrong time, ...);
- equivalent answers accepted: tuples, lists, numpy arrays, dicts keyed
  ``"a0"``… or ``"theta"``/``"θ"``, ``"theta_dot"``/``"θ̇"``, ``"theta_ddot"``/``"θ̈"``;
  ints, floats or numeric strings; rounded values (within 0.5 %, so three
  significant digits are enough);
- never the right answer: a message may quote the student's own numbers and
  the exercise's inputs, never the value asked for.

The grid, replanning and roadmap checkers that used to live here are in
:mod:`lecturekit.exercises.grids`, :mod:`lecturekit.exercises.replanning` and
:mod:`lecturekit.exercises.roadmap`; they are still importable from here for
one release.

>>> check_cubic_coefficients(20, 68, 4, None).status
'not answered'
>>> print(check_cubic_coefficients(20, 68, 4, (20, 0, 9, -6)))
✘ cubic coefficients: a3 is wrong: it looks like -2(θf − θ0)/tf², with tf squared. \
The slide's a3 = −2(θf − θ0)/tf³ is right (the spoken line says tf², a slip): the cubic term \
needs tf cubed.
"""

from __future__ import annotations

import math

import numpy as np

from lecturekit._format import number as num
from lecturekit.exercises.base import Feedback, checker, correct, invalid, is_unanswered, not_answered, wrong
from lecturekit.exercises.grids import check_grid_expansions, check_heuristic_admissible_on_grid
from lecturekit.exercises.leaks import hide_secrets
from lecturekit.exercises.leaks import quoted_numbers as _quoted_numbers  # noqa: F401 (old name)
from lecturekit.exercises.reader import MISSING, close, is_number, number, read_numbers
from lecturekit.exercises.replanning import check_dstar_raise, check_replan_cost
from lecturekit.exercises.roadmap import check_roadmap_path, check_segment_test

__all__ = [
    "check_cubic_coefficients",
    "check_peak_velocity",
    "check_trajectory_values",
    "check_via_velocities",
    # moved, re-exported for one release:
    "check_grid_expansions",
    "check_heuristic_admissible_on_grid",
    "check_replan_cost",
    "check_dstar_raise",
    "check_roadmap_path",
    "check_segment_test",
]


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
    got = read_numbers(answer, _CUBIC_NAMES, exercise, "(a0, a1, a2, a3)")
    if isinstance(got, Feedback):
        return got
    if all(close(g, r) for g, r in zip(got, right)):
        return correct(exercise, "correct: all four conditions hold with these coefficients.")
    # nor the peak velocity and its time, which the next exercise on the same move asks for
    peak = traj.peak_velocity
    secrets = [*right, peak.value, float(traj.velocity(peak.t)), peak.t]
    return hide_secrets(_cubic_feedback(exercise, got, right, float(theta0), float(thetaf), float(tf),
                                        float(v0), float(vf)), secrets, got + inputs)


def _cubic_feedback(exercise, got, right, theta0, thetaf, tf, v0, vf) -> Feedback:
    d = thetaf - theta0
    rest = v0 == 0 and vf == 0
    if all(close(g, r) for g, r in zip(got, reversed(right))):
        return wrong(exercise, "these are the right numbers in reverse order: give a0 (the constant "
                               "term) first and a3 (the t³ term) last.")
    if close(got[2], right[3]) and close(got[3], right[2]) and not close(right[2], right[3]):
        return wrong(exercise, "a2 and a3 are swapped: a2 belongs to t², a3 to t³.")
    reached = got[0] + got[1] * tf + got[2] * tf**2 + got[3] * tf**3
    speed_end = got[1] + 2 * got[2] * tf + 3 * got[3] * tf**2
    check_line = (f" With your coefficients θ({num(tf)}) = {num(reached)}° and "
                  f"θ̇({num(tf)}) = {num(speed_end)} °/s; compare them with the conditions at the end.")
    first = next(i for i in range(4) if not close(got[i], right[i]))
    g = got[first]
    if first == 0:
        if close(g, thetaf) and theta0 != thetaf:
            why = "a0 is the angle at t = 0, the start angle, not the goal angle."
        elif close(g, d):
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
            if slip and close(got[2], slip[0]) and close(got[3], slip[1]):
                return wrong(exercise, "a2 and a3 solve the board's slipped equation (the lecture's "
                                       f"{line}): in θ(tf) = θf the factor of a3 is tf³, so for "
                                       "tf = 4 the line reads 16 a2 + 64 a3 = 48." + check_line)
    if first == 2:
        if rest and close(g, 3 * d / tf) and not close(tf, 1):
            why = "it looks like 3(θf − θ0)/tf: the denominator is tf², not tf."
        elif rest and close(g, -3 * d / tf**2):
            why = "its sign is flipped: use θf − θ0 (goal minus start), not θ0 − θf."
        elif rest and close(g, 3 * thetaf / tf**2) and theta0 != 0:
            why = "it looks like 3 θf/tf²: use the change of angle θf − θ0, not the goal angle."
        elif rest and close(g, 2 * d / tf**2):
            why = "it looks like 2(θf − θ0)/tf²: solve the two end conditions together again."
        else:
            why = ("solve the two equations from θ(tf) = θf and θ̇(tf) = 0 together "
                   "(a0 and a1 already substituted).")
        return wrong(exercise, f"a2 is wrong: {why}" + check_line)
    # a3 (a0, a1, a2 right)
    if rest and close(g, -2 * d / tf**2) and not close(tf, 1):
        why = ("it looks like -2(θf − θ0)/tf², with tf squared. The slide's a3 = −2(θf − θ0)/tf³ is right "
               "(the spoken line says tf², a slip): the cubic term needs tf cubed.")
        return wrong(exercise, f"a3 is wrong: {why}")
    if close(-g, right[3]):
        direction = "larger" if d > 0 else "smaller"
        return wrong(exercise, f"a3 has the wrong sign: for a move to a {direction} angle the t³ term "
                               "must brake the joint so that it arrives at rest." + check_line)
    if rest and close(g, -2 * thetaf / tf**3) and theta0 != 0:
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
    got = read_numbers(answer, ("peak velocity", "time"), exercise, "(v_peak, t_peak)", keys=_PEAK_KEYS)
    if isinstance(got, Feedback):
        if is_number(answer):
            return invalid(exercise, "you gave one number; give both the peak velocity (°/s) and "
                                     "when it happens (s), as a pair (v_peak, t_peak)")
        return got
    v, t = got
    value_ok = close(v, peak.value) or close(v, signed)
    time_ok = close(t, peak.t)
    if value_ok and time_ok:
        return correct(exercise, "correct: θ̈ = 0 there, so θ̇ is largest in the middle of the move.")
    secrets = [peak.value, signed, peak.t, *traj.coefficients]  # the coefficients: another exercise
    allowed = [v, t, theta0, thetaf, tf]
    d = float(thetaf) - float(theta0)
    tf = float(tf)
    a2, a3 = traj.coefficients[2], traj.coefficients[3]
    if not value_ok:
        if close(abs(v), abs(d) / tf):
            msg = (f"{num(v)} °/s is the average velocity (θf − θ0)/tf: the cubic starts and ends at "
                   "rest, so in the middle it must move faster than the average.")
        elif close(v, -signed):
            msg = "the size is right but the sign is not: the joint moves towards θf the whole time."
        elif close(abs(v), 6 * abs(d) / tf**2):
            msg = (f"{num(v)} is the size of θ̈ at the ends (°/s²), an acceleration: the peak "
                   "velocity is a value of θ̇.")
        elif a3 < 0 and close(abs(v), _t5_peak(a2, a3)):
            msg = ("that is the peak of the board's slipped θ̇(t) = 18t − 4.5t³ (T5). Differentiate "
                   "θ(t) = a0 + a2 t² + a3 t³ again: θ̇(t) = 2 a2 t + 3 a3 t², with t², not t³.")
        elif time_ok:
            msg = "the time is right; evaluate θ̇(t) = 2 a2 t + 3 a3 t² at that time again."
        elif close(v, float(traj.velocity(min(max(t, 0.0), tf)))) and 0 <= t <= tf:
            msg = (f"θ̇({num(t)}) is indeed {num(v)} °/s, but it is not the largest value: θ̇ is "
                   "largest where θ̈(t) = 2 a2 + 6 a3 t is 0.")
        else:
            msg = ("the peak velocity is where θ̈(t) = 0; solve 2 a2 + 6 a3 t = 0 for t, then put "
                   "that t into θ̇(t).")
        return hide_secrets(wrong(exercise, msg), secrets, allowed)
    if close(t, 0) or close(t, tf):
        msg = ("at t = 0 and t = tf the joint is at rest (θ̇ = 0): the peak cannot be at an end. "
               "Find where θ̈(t) = 0.")
    elif t < 0 or t > tf:
        msg = f"t = {num(t)} s lies outside the move (0 to {num(tf)} s)."
    else:
        msg = ("the value is right but the time is not: θ̇ is largest where θ̈(t) = 2 a2 + 6 a3 t "
               "= 0 (for a rest-to-rest cubic θ̇ is a parabola, symmetric about that time).")
    return hide_secrets(wrong(exercise, msg), secrets, allowed)


#: The keys a dict answer may use for the peak and its time (besides the names themselves).
_PEAK_KEYS = {"peak velocity": ("value", "velocity", "v", "peak", "v_peak", "vmax", "theta_dot", "max"),
              "time": ("t", "time", "t_peak", "at", "when")}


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
    got = read_numbers(answer, names, exercise, "(theta, theta_dot, theta_ddot)")
    if isinstance(got, Feedback):
        return got
    if all(close(g, r) for g, r in zip(got, right)):
        return correct(exercise, "correct.")
    a0, a1, a2, a3 = traj.coefficients
    first = next(i for i in range(3) if not close(got[i], right[i]))
    g = got[first]
    if close(g, math.radians(right[first])) and not close(right[first], 0):
        msg = f"{names[first]} looks like it is in radians; the lecture works in degrees."
    elif first == 0:
        msg = "θ is wrong: put t into θ(t) = a0 + a1 t + a2 t² + a3 t³."
    elif first == 1:
        if close(g, a1 + 2 * a2 * t + 3 * a3 * t**3):
            msg = ("θ̇ is wrong: it matches the board's slip θ̇(t) = 18t − 4.5t³ (T5). The derivative "
                   "of a3 t³ is 3 a3 t², so the velocity has t², not t³.")
        else:
            msg = "θ̇ is wrong: differentiate θ(t) once, θ̇(t) = a1 + 2 a2 t + 3 a3 t², and put t in."
    else:
        if close(g, -right[2]):
            msg = "θ̈ has the wrong sign: θ̈(t) = 2 a2 + 6 a3 t; watch the sign of a3."
        else:
            msg = "θ̈ is wrong: differentiate twice, θ̈(t) = 2 a2 + 6 a3 t."
    return hide_secrets(wrong(exercise, msg), right, got + [theta0, thetaf, tf, t])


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
    if len(inner) == 1 and (is_number(answer) or isinstance(answer, str) and number(answer) is not MISSING):
        answer = [answer]
    names = [f"v{i}" for i in range(1, len(inner) + 1)]
    if (isinstance(answer, (list, tuple)) or (isinstance(answer, np.ndarray) and answer.ndim == 1)) \
            and len(answer) == len(full) and len(full) != len(inner):
        got = read_numbers(answer, [f"v{i}" for i in range(len(full))], exercise, "[v1, v2, ...]")
        if isinstance(got, Feedback):
            return got
        got = got[1:-1]
    else:
        got = read_numbers(answer, names, exercise, "[v1, ...]" if len(names) > 1 else "[v1]")
        if isinstance(got, Feedback):
            return got
    if all(close(g, r) for g, r in zip(got, inner)):
        return correct(exercise, "correct.")
    angles = [float(a) for a in angles]
    times = [float(t) for t in times]
    i = next(k for k in range(len(inner)) if not close(got[k], inner[k]))
    g = got[i]
    k = i + 1  # knot index
    before = (angles[k] - angles[k - 1]) / (times[k] - times[k - 1])
    after = (angles[k + 1] - angles[k]) / (times[k + 1] - times[k])
    where = f"at via point {k} (t = {num(times[k])} s)"
    if mode == "heuristic":
        if close(g, 0) and before * after > 0:
            msg = (f"{where} you stopped the joint: that is mode 'stop'. The heuristic keeps moving "
                   "when both neighbouring segments go the same way: average their slopes.")
        elif before * after <= 0 and not close(g, 0):
            msg = (f"{where} the motion changes direction (or one segment does not move): the "
                   "heuristic then stops the joint instead of averaging.")
        elif close(g, before) or close(g, after):
            msg = (f"{where} you used the slope of one segment only; the heuristic averages the "
                   "slopes of the segment before and the segment after.")
        elif close(g, before + after):
            msg = f"{where} you added the two slopes; the heuristic takes their average."
        elif close(g, (angles[k + 1] - angles[k - 1]) / 2):
            msg = f"{where} you averaged the angle changes; divide each by its segment's duration first."
        else:
            msg = f"{where}: the slope of a segment is its change of angle divided by its duration."
    elif mode == "stop":
        msg = f"{where}: in mode 'stop' the joint rests at every via point."
    else:
        msg = (f"{where}: in mode 'smooth' the velocities make θ̈ continuous, which couples all via "
               "points in one linear system; solve it (or compare your equations with the library's).")
    return hide_secrets(wrong(exercise, msg), inner, got + angles + times)
