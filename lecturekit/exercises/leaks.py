"""Keeping answers out of feedback: no secret value quoted in a message, no set found by elimination.

:func:`hide_secrets` makes sure a wrong answer's message quotes no value it
must not show (the exercise's answer, or another exercise's on the same data);
:func:`attempt` counts the tries at one exercise, so that a checker that could
be played by elimination says more only after several.
"""

from __future__ import annotations

import math
import re

from lecturekit.exercises.base import Feedback

__all__ = ["quoted_numbers", "hide_secrets", "attempt", "reset_attempts"]


_NUMBER = re.compile(r"-?\d+(?:\.\d+)?")
_FORMULA_AFTER = re.compile(r"\s?(?:a\d|tf?\b|t[²³]|\()")


def quoted_numbers(message: str) -> list[tuple[str, float]]:
    """The numbers a message states as values, not the factors inside a formula.

    ``2`` in ``2 a2``, ``a2`` itself, ``18t``, ``√2`` or ``3(θf − θ0)`` is part of a
    formula and skipped; ``18`` in ``18 °/s`` or ``t = 2 s`` is a value.

    >>> quoted_numbers("θ̇(2) = 18 °/s; use 2 a2 t")
    [('2', 2.0), ('18', 18.0)]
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


def hide_secrets(feedback: Feedback, secrets, allowed=()) -> Feedback:
    """``feedback``, unless its message quotes a secret value the student did not write themselves.

    A value in the message that matches a secret to the digits shown makes
    the checker fall back to a generic hint: it must never give the answer
    away, even by accident.
    """
    if feedback.correct:
        return feedback
    allowed = [float(a) for a in allowed if a is not None and math.isfinite(float(a))]
    secrets = [float(s) for s in secrets if s is not None and math.isfinite(float(s))]
    for token, value in quoted_numbers(feedback.message):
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


# ---------------------------------------------------------------------- tries
_ATTEMPTS: dict = {}


def attempt(key) -> int:
    """Count one more try at the exercise ``key`` (any hashable); return its number, from 1.

    The count lives as long as the kernel: a restart starts again from 1.
    """
    _ATTEMPTS[key] = _ATTEMPTS.get(key, 0) + 1
    return _ATTEMPTS[key]


def reset_attempts() -> None:
    """Forget every count of tries (for tests, or a fresh start)."""
    _ATTEMPTS.clear()
