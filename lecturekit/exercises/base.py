"""What every exercise checker returns, and the rules they share.

A checker compares a student's answer with the library's own result (never a
typed-in answer), names the *first* cell, row or value that differs and the
likely misconception, and never prints the answer itself.  Untouched
exercises (the answer is still ``None`` or ``...``) get "not answered yet";
an answer of the wrong type gets advice on the form expected.

A checker never raises because of an *answer*: every public checker is
wrapped with :func:`checker`, which turns anything unforeseen into "invalid"
feedback (a bad *exercise* argument, the notebook author's, still raises its
lecturekit error).  Answers are read by :mod:`lecturekit.exercises.reader`
(the one answer reader, which never raises: ``10**400`` and ``nan`` included),
and a student's *function* is called through
:func:`lecturekit.exercises.safety.call_with_limit`.

For grading (nbgrader), a Feedback is true only when correct, and
:meth:`Feedback.assert_correct` raises ``AssertionError`` with the feedback's
message otherwise, so a test cell scores a wrong or missing answer zero::

    check_path(result, answer).assert_correct()

Keeping the answer out of a message (the values it may not quote, the tries
at one exercise) is :mod:`lecturekit.exercises.leaks`.
"""

from __future__ import annotations

import dis
import functools
import html
import inspect
import types
from dataclasses import dataclass

from lecturekit._validate import shown as _shown
from lecturekit.errors import LecturekitError

__all__ = ["Feedback", "CORRECT", "WRONG", "NOT_ANSWERED", "INVALID", "is_unanswered",
           "not_answered", "invalid", "wrong", "correct", "checker", "guard", "shown"]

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

    @property
    def score(self) -> float:
        """1.0 for a correct answer, else 0.0 (what an autograder adds up)."""
        return 1.0 if self.correct else 0.0

    def __bool__(self) -> bool:
        return self.correct

    def assert_correct(self) -> Feedback:
        """Return this feedback if the answer is correct, else raise ``AssertionError(str(self))``.

        For a grading cell: nbgrader gives its points only when the cell runs
        without an error, so a wrong, invalid or missing answer scores zero,
        and the error shows the checker's message.

        >>> correct("path").assert_correct().status
        'correct'
        >>> not_answered("path").assert_correct()
        Traceback (most recent call last):
        AssertionError: … path: not answered yet: replace None with your answer.
        """
        if not self.correct:
            raise AssertionError(str(self))
        return self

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
    """True for the placeholders a student copy starts with (``None``, ``...``).

    A function whose body is still the student copy's stub (only a docstring,
    comments, ``pass`` or ``...``: it returns None at once) is unanswered too,
    so a "write it yourself" skeleton gets "not answered yet", not a verdict.

    >>> def my_search(problem):
    ...     'Your search.'
    ...     # YOUR CODE HERE
    >>> is_unanswered(None), is_unanswered(my_search), is_unanswered(len)
    (True, True, False)
    """
    return value is None or value is Ellipsis or _is_stub(value)


def _is_stub(fn) -> bool:
    """True if ``fn`` is a ``def`` function whose body does nothing but return None.

    A lambda is never a skeleton: ``lambda a, b, c: None`` is an answer, and is judged.
    """
    if not isinstance(fn, types.FunctionType) or fn.__name__ == "<lambda>":
        return False
    code = fn.__code__
    if code.co_flags & (inspect.CO_GENERATOR | inspect.CO_COROUTINE | inspect.CO_ASYNC_GENERATOR):
        return False
    ops = [(i.opname, i.argval) for i in dis.get_instructions(code)
           if i.opname not in ("RESUME", "NOP", "CACHE")]
    return ops in ([("LOAD_CONST", None), ("RETURN_VALUE", None)], [("RETURN_CONST", None)])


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


def guard(fn, failed):
    """``fn`` wrapped so that an unforeseen error inside it returns ``failed(exc, args, kwargs)``.

    The one guard of every checker (:func:`checker` here, ``guarded`` for the
    checkers of a student's own code).  A lecturekit error still propagates:
    it is raised at the door for a bad exercise argument (a table row that
    does not exist), the notebook author's mistake.  ``KeyboardInterrupt``
    propagates too.
    """

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except LecturekitError:
            raise
        except Exception as exc:  # the checker's own failure must not look like the student's
            return failed(exc, args, kwargs)

    return wrapper


def checker(fn):
    """Make ``fn`` (a checker) return "invalid" feedback instead of raising on an answer it cannot read."""
    default = inspect.signature(fn).parameters.get("exercise")
    fallback = default.default if default is not None and isinstance(default.default, str) else None
    fallback = fallback or fn.__name__.removeprefix("check_").replace("_", " ")

    def failed(exc, args, kwargs):
        exercise = kwargs.get("exercise") if isinstance(kwargs.get("exercise"), str) else fallback
        return invalid(exercise, f"this answer could not be checked (reading it failed with "
                                 f"{type(exc).__name__}); give it in the form the exercise asks "
                                 "for, with plain numbers and names")

    return guard(fn, failed)


_MOVED = {"read_number", "whole_value", "TOO_LARGE"}


def __getattr__(name):  # the number readers moved to lecturekit.exercises.reader (kept one release)
    if name in _MOVED:
        from lecturekit.exercises import reader

        return getattr(reader, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
