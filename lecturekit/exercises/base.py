"""What every exercise checker returns, and the rules they share.

A checker compares a student's answer with the library's own result (never a
typed-in answer), names the *first* cell, row or value that differs and the
likely misconception, and never prints the answer itself.  Untouched
exercises (the answer is still ``None`` or ``...``) get "not answered yet";
an answer of the wrong type gets advice on the form expected.

A checker never raises because of an *answer*: every public checker is
wrapped with :func:`checker`, which turns anything unforeseen into "invalid"
feedback (a bad *exercise* argument, the notebook author's, still raises its
lecturekit error).  :func:`read_number` reads a number without ever raising
(``10**400`` and ``nan`` included), and a student's *function* is called
through :func:`lecturekit.exercises.safety.call_with_limit`.
"""

from __future__ import annotations

import functools
import html
import inspect
import math
import numbers
from dataclasses import dataclass

import numpy as np

from lecturekit._validate import shown as _shown
from lecturekit.errors import LecturekitError

__all__ = ["Feedback", "CORRECT", "WRONG", "NOT_ANSWERED", "INVALID", "is_unanswered",
           "not_answered", "invalid", "wrong", "correct", "checker", "read_number", "TOO_LARGE",
           "whole_value", "shown"]

CORRECT, WRONG, NOT_ANSWERED, INVALID = "correct", "wrong", "not answered", "invalid"

_ICON = {CORRECT: "✔", WRONG: "✘", NOT_ANSWERED: "…", INVALID: "?"}
_COLOUR = {CORRECT: "#1b7837", WRONG: "#b2182b", NOT_ANSWERED: "#555555", INVALID: "#8c510a"}


@dataclass(frozen=True)
class Feedback:
    """A checker's verdict: ``status`` is one of correct / wrong / not answered / invalid."""

    exercise: str
    status: str
    message: str

    @property
    def correct(self) -> bool:
        return self.status == CORRECT

    def __bool__(self) -> bool:
        return self.correct

    def __str__(self) -> str:
        return f"{_ICON[self.status]} {self.exercise}: {self.message}"

    def __repr__(self) -> str:
        return str(self)

    def _repr_html_(self) -> str:
        colour = _COLOUR[self.status]
        return (f'<div class="lk-feedback lk-{self.status.replace(" ", "-")}" '
                f'style="border-left:4px solid {colour};padding:4px 8px;margin:4px 0">'
                f'<b style="color:{colour}">{_ICON[self.status]} {html.escape(self.exercise)}</b>: '
                f"{html.escape(self.message)}</div>")


def is_unanswered(value) -> bool:
    """True for the placeholders a student copy starts with (``None``, ``...``)."""
    return value is None or value is Ellipsis


def not_answered(exercise: str, hint: str = "") -> Feedback:
    tail = f" {hint}" if hint else ""
    return Feedback(exercise, NOT_ANSWERED, f"not answered yet: replace None with your answer.{tail}")


def invalid(exercise: str, message: str) -> Feedback:
    return Feedback(exercise, INVALID, message)


def wrong(exercise: str, message: str) -> Feedback:
    return Feedback(exercise, WRONG, message)


def correct(exercise: str, message: str = "correct.") -> Feedback:
    return Feedback(exercise, CORRECT, message)


def shown(value) -> str:
    """An answer as a message quotes it: its repr cut short; a huge int by its number of digits.

    >>> shown(10**400), shown([1, 2])
    ('an int of 401 digits', '[1, 2]')
    """
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) >= 10**30:
        digits = len(str(abs(value))) if value.bit_length() < 10_000 else None
        if digits is None:
            return f"an int of about {int(value.bit_length() * 0.30103) + 1} digits"
        return f"an int of {digits} digits"
    return _shown(value)


#: What :func:`read_number` says about an int too large for a float (e.g. ``10**400``).
TOO_LARGE = "too large to compute with"


def read_number(x, *, words=()) -> tuple[float | None, str]:
    """``(float, '')`` for a number an answer can hold, else ``(None, why)``; never raises.

    Ints, floats and numpy numbers (and 0-d arrays) count, ``inf`` included;
    so do the strings of a number and, when given, the ``words`` for infinity
    (``"inf"``, ``"∞"``).  A bool, ``nan``, text and an int beyond float range
    (``10**400``: ``why`` is :data:`TOO_LARGE`) do not.

    >>> read_number(3), read_number("2.5"), read_number(10**400)[1], read_number(float("nan"))[1]
    ((3.0, ''), (2.5, ''), 'too large to compute with', 'not a number (nan)')
    """
    if isinstance(x, str):
        s = x.strip().casefold()
        if s in words:
            return math.inf, ""
        if len(s) > 100:
            return None, "not a number"
        try:
            value = float(s)
        except ValueError:
            return None, "not a number"
        return (None, "not a number (nan)") if math.isnan(value) else (value, "")
    if isinstance(x, (bool, np.bool_)):
        return None, "True/False, not a number"
    if isinstance(x, np.ndarray):
        if x.ndim != 0 or x.dtype.kind not in "iuf":
            return None, "an array, not one number"
        x = x[()]
    if not isinstance(x, (numbers.Real, np.integer, np.floating)):
        return None, "not a number"
    try:
        value = float(x)
    except OverflowError:
        return None, TOO_LARGE
    except Exception:  # a Real whose __float__ is broken
        return None, "not a number"
    return (None, "not a number (nan)") if math.isnan(value) else (value, "")


def whole_value(x, limit: int = 10**9) -> int | None:
    """``x`` as an int if it is a whole number (``3``, ``3.0``, ``np.int64(3)``) within ±``limit``."""
    value, _ = read_number(x)
    if value is None or not math.isfinite(value) or not value.is_integer() or abs(value) > limit:
        return None
    return int(value)


def checker(fn):
    """Make ``fn`` (a checker) return "invalid" feedback instead of raising on an answer it cannot read.

    A lecturekit error still propagates: it is raised at the door for a bad
    exercise argument (a table row that does not exist), the notebook
    author's mistake.  ``KeyboardInterrupt`` propagates too.
    """
    default = inspect.signature(fn).parameters.get("exercise")
    fallback = default.default if default is not None and isinstance(default.default, str) else None
    fallback = fallback or fn.__name__.removeprefix("check_").replace("_", " ")

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except LecturekitError:
            raise
        except Exception as exc:
            exercise = kwargs.get("exercise") if isinstance(kwargs.get("exercise"), str) else fallback
            return invalid(exercise, f"this answer could not be checked (reading it failed with "
                                     f"{type(exc).__name__}); give it in the form the exercise asks "
                                     "for, with plain numbers and names")

    return wrapper
