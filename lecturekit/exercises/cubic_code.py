"""``check_cubic``: a student's own rest-to-rest cubic, checked case by case.

``fn(theta0, thetaf, tf) -> (a0, a1, a2, a3)`` is called (under the time
limit of :func:`~lecturekit.exercises.safety.call_with_limit`) on the
lecture's 20° → 68° in 4 s, then on cases with the goal below the start,
other durations and negative angles, some seeded (:func:`cubic_cases`), and
compared with :func:`lecturekit.trajectory.cubic`.  A wrong answer is
matched against the board's slips (:data:`~lecturekit.exercises.mutants.CUBIC_SLIPS`:
tf² for tf³, the slipped equations, a sign, swapped angles, ...), told apart
on the other cases when several fit.  Feedback quotes the inputs and the
student's own values, never the right coefficients.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterator, Mapping
from dataclasses import dataclass

import numpy as np

from lecturekit._format import number as num
from lecturekit._validate import shown
from lecturekit.exercises.base import CORRECT, INVALID, NOT_ANSWERED, WRONG, is_unanswered
from lecturekit.exercises.code_feedback import CodeFeedback, guarded
from lecturekit.exercises.mutants import CUBIC_SLIPS
from lecturekit.exercises.safety import StudentCodeError, call_with_limit, time_limit

__all__ = ["check_cubic", "cubic_cases", "CubicRun"]


#: The lecture's case first, then cases with the goal below the start, tf ≠ 4, negative angles.
_FIXED_CASES = ((20.0, 68.0, 4.0), (-30.0, 45.0, 2.5), (90.0, -45.0, 3.0), (-120.0, -50.0, 6.0),
                (10.0, -75.0, 1.5))


def cubic_cases(seed: int = 0, n_random: int = 5) -> list[tuple[float, float, float]]:
    """The ``(theta0, thetaf, tf)`` cases ``check_cubic`` tries: the lecture's, fixed ones, seeded ones.

    >>> cubic_cases()[0], len(cubic_cases())
    ((20.0, 68.0, 4.0), 10)
    """
    rng = np.random.default_rng(1000 + int(seed))
    out = list(_FIXED_CASES)
    while len(out) < len(_FIXED_CASES) + n_random:
        t0, tf_angle = (float(x) for x in rng.integers(-180, 181, size=2))
        # not 1 (tf² = tf³), 2 (the board's slipped lines cannot be solved), 3 (where the slip
        # 16 a2 + 48 a3 = 48 happens to give the right answer) or the lecture's 4
        tf = float(rng.choice([0.5, 2.5, 5.0, 6.0, 7.5, 8.0, 10.0]))
        if abs(tf_angle - t0) >= 5:
            out.append((t0, tf_angle, tf))
    return out


def _close(a: float, b: float, scale: float) -> bool:
    return math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-9 * max(1.0, scale))


def _read_coefficients(value):
    """``(4 floats, None)`` or ``(None, message)``."""
    if value is None:
        return None, "your function returned None; return the four coefficients (a0, a1, a2, a3)."
    if hasattr(value, "coefficients") and not isinstance(value, (list, tuple, np.ndarray)):
        return None, ("your function returned a trajectory object (lecturekit's cubic?); write the "
                      "formulas yourself and return the four numbers (a0, a1, a2, a3).")
    if isinstance(value, Mapping):
        return None, "your function returned a dict; return the tuple (a0, a1, a2, a3)."
    if isinstance(value, (str, bytes)):
        return None, (f"your function returned a string ({shown(value)}); return four numbers "
                      "(a0, a1, a2, a3).")
    if isinstance(value, (numbers.Number, np.number)):
        return None, "your function returned one number; return all four (a0, a1, a2, a3)."
    if isinstance(value, np.ndarray):
        value = value.ravel().tolist() if value.ndim == 1 else value
    if isinstance(value, Iterator):
        return None, "your function returned an iterator; return a tuple (a0, a1, a2, a3)."
    if not isinstance(value, (list, tuple)):
        return None, (f"your function returned a {type(value).__name__}; return a tuple of four numbers "
                      "(a0, a1, a2, a3).")
    if len(value) != 4:
        return None, (f"your function returned {len(value)} value{'s' * (len(value) != 1)}; return four: "
                      "(a0, a1, a2, a3).")
    out = []
    for name, x in zip(("a0", "a1", "a2", "a3"), value):
        if isinstance(x, (bool, np.bool_)) or not isinstance(x, (numbers.Real, np.integer, np.floating)):
            return None, f"{name} is {shown(x)}, not a number."
        x = float(x)
        if not math.isfinite(x):
            return None, f"{name} is {num(x)}: check for a division by zero or an overflow."
        out.append(x)
    return out, None


def _case_words(case) -> str:
    t0, tf_angle, tf = case
    return f"θ0 = {num(t0)}°, θf = {num(tf_angle)}°, tf = {num(tf)} s"


@guarded(lambda *a, **k: k.get("exercise") or "your cubic")
def check_cubic(fn, *, seconds: float | None = None, seed: int = 0, cases=None,
                exercise: str = "your cubic") -> CodeFeedback:
    """Check ``fn(theta0, thetaf, tf) -> (a0, a1, a2, a3)``, the rest-to-rest cubic, on many cases.

    The cases (:func:`cubic_cases`) are the lecture's 20° → 68° in 4 s, then
    goals below the start, durations other than 4 s and negative angles,
    some seeded.  The right coefficients are
    :func:`lecturekit.trajectory.cubic`'s.  A mistake the board makes (tf²
    for tf³, the slipped equations, a sign, swapped angles, ...) is named
    as the misconception; the feedback quotes the inputs and the student's
    own values, never the right coefficients.  ``cases``: a list of
    ``(theta0, thetaf, tf)`` to check instead.

    >>> def my_cubic(theta0, thetaf, tf):
    ...     d = thetaf - theta0
    ...     return theta0, 0, 3 * d / tf**2, -2 * d / tf**2
    >>> fb = check_cubic(my_cubic)
    >>> fb.correct, fb.step, fb.misconception
    (False, 1, 'tf² for tf³ in a3')
    """
    from lecturekit.trajectory import cubic

    seconds = time_limit(seconds)
    if is_unanswered(fn):
        return CodeFeedback(exercise, NOT_ANSWERED,
                            "not answered yet: write your function and pass it (without brackets).")
    if not callable(fn):
        return CodeFeedback(exercise, INVALID, f"check_cubic needs your function itself, got {shown(fn)}; "
                                               "pass it by name without brackets.")
    cases = cubic_cases(seed) if cases is None else _chosen_cases(cases)
    got_all: list = []
    for i, case in enumerate(cases):
        try:
            value = call_with_limit(fn, *case, seconds=seconds)
        except StudentCodeError as err:
            return CodeFeedback(exercise, INVALID, f"for {_case_words(case)}: {err}.", step=i + 1,
                                run=CubicRun(cases, got_all, i))
        got, why = _read_coefficients(value)
        if why:
            return CodeFeedback(exercise, INVALID, f"for {_case_words(case)}: {why}", step=i + 1,
                                run=CubicRun(cases, got_all, i))
        got_all.append(got)
        right = cubic(*case).coefficients
        scale = abs(case[1] - case[0]) + abs(case[0])
        if not all(_close(a, b, scale) for a, b in zip(got, right)):
            return _cubic_wrong(fn, exercise, cases, got_all, i, seconds)
    return CodeFeedback(exercise, CORRECT,
                        f"correct: the right coefficients for all {len(cases)} cases (the lecture's "
                        "20° → 68° in 4 s, goals below the start, other durations, negative angles).",
                        run=CubicRun(cases, got_all, None))


def _chosen_cases(cases) -> list:
    from lecturekit.errors import InvalidInputError

    out = []
    for case in cases:
        if not (isinstance(case, (tuple, list)) and len(case) == 3):
            raise InvalidInputError(f"each case must be (theta0, thetaf, tf), got {shown(case)}")
        cubic_inputs = tuple(float(x) for x in case)
        if not cubic_inputs[2] > 0:
            raise InvalidInputError(f"tf must be > 0 in every case, got {shown(case)}")
        out.append(cubic_inputs)
    if not out:
        raise InvalidInputError("cases must hold at least one (theta0, thetaf, tf)")
    return out


@dataclass
class CubicRun:
    cases: list
    got: list
    failing: int | None


def _slip_matches(slip, case, got) -> bool:
    try:
        want = slip.function(*case)
    except (ZeroDivisionError, OverflowError):
        return False
    scale = abs(case[1] - case[0]) + abs(case[0])
    return all(_close(a, float(b), scale) for a, b in zip(got, want))


def _cubic_wrong(fn, exercise, cases, got_all, i, seconds) -> CodeFeedback:
    case, got = cases[i], got_all[i]
    candidates = [s for s in CUBIC_SLIPS if _slip_matches(s, case, got)]
    if len(candidates) > 1:  # told apart on the other cases
        for j, other in enumerate(cases):
            if j >= len(got_all):
                try:
                    value = call_with_limit(fn, *other, seconds=seconds)
                except StudentCodeError:
                    break
                more, why = _read_coefficients(value)
                if why:
                    break
                got_all.append(more)
            left = [s for s in candidates if _slip_matches(s, other, got_all[j])]
            if left:
                candidates = left
            if len(candidates) == 1:
                break
        del got_all[i + 1:]
    t0, tf_angle, tf = case
    names = ("a0", "a1", "a2", "a3")
    from lecturekit.trajectory import cubic

    right = cubic(*case).coefficients
    scale = abs(tf_angle - t0) + abs(t0)
    first = next(k for k in range(4) if not _close(got[k], right[k], scale))
    end = got[0] + got[1] * tf + got[2] * tf**2 + got[3] * tf**3
    speed = got[1] + 2 * got[2] * tf + 3 * got[3] * tf**2
    where = "the lecture's case, " if cases[i] == _FIXED_CASES[0] else ""
    lead = f"for {where}{_case_words(case)}: {names[first]} is not right (yours: {num(got[first])})."
    conditions = (f" With your coefficients θ(tf) = {num(end)}° (it must be θf = {num(tf_angle)}°) and "
                  f"θ̇(tf) = {num(speed)} °/s (it must be 0).")
    if candidates:
        slip = candidates[0]
        return CodeFeedback(exercise, WRONG, f"{lead} It looks like this: {slip.explain}{conditions}",
                            step=i + 1, misconception=slip.name, run=CubicRun(cases, got_all, i))
    hints = {0: "θ(0) = a0 is the start angle θ0.", 1: "θ̇(0) = a1, and the joint starts at rest.",
             2: "solve θ(tf) = θf and θ̇(tf) = 0 for a2 and a3 together.",
             3: "solve θ(tf) = θf and θ̇(tf) = 0 for a2 and a3 together."}
    return CodeFeedback(exercise, WRONG, f"{lead} {hints[first]}{conditions}", step=i + 1,
                        run=CubicRun(cases, got_all, i))
