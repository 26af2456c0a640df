"""What ``check_search`` and ``check_cubic`` return, and the guard every such checker wears.

:class:`CodeFeedback` is a :class:`~lecturekit.exercises.base.Feedback` with
the first faulty step, the misconception's name, the problem it is about and
the run behind it, which ``stepper()`` shows.  :func:`guarded` turns a
failure of the checker itself into "invalid" feedback, never a traceback.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from lecturekit.exercises.base import INVALID, Feedback, guard

__all__ = ["CodeFeedback", "guarded"]


@dataclass(frozen=True, repr=False)
class CodeFeedback(Feedback):
    """A :class:`~lecturekit.exercises.base.Feedback` about a student's function.

    Attributes
    ----------
    step : int or None
        Search: the first expansion (1-based, as ``Trace.state_at``
        counts) that no correct search could make; for a wrong push, the
        expansion during which it was made (0: before the first); for a run
        that stopped too early or ran out of time, the missing expansion.
        None when the run is correct or every expansion was legal and the
        fault is in the returned path.  Cubic: the number of the first case
        that fails (1 is the lecture's 20° → 68° in 4 s).
    misconception : str or None
        The short name of the mistake when a known wrong variant explains it.
    problem : str or None
        The problem the feedback is about (``"the lecture's A–F graph ..."``).
    """

    step: int | None = None
    misconception: str | None = None
    problem: str | None = None
    run: Any = field(default=None, compare=False)

    def stepper(self):
        """An ipywidgets widget: the student's run and a correct one side by side, step by step."""
        from lecturekit.exercises.run_stepper import make_stepper

        return make_stepper(self)


def guarded(exercise_of):
    """Turn an unforeseen error inside a checker into "invalid" feedback (a lecturekit error still raises)."""

    def failed(exc, args, kwargs):
        return CodeFeedback(exercise_of(*args, **kwargs), INVALID,
                            f"this function could not be checked (the checker failed with "
                            f"{type(exc).__name__}); check that it takes the arguments the "
                            "exercise gives and returns the form asked for")

    return lambda fn: guard(fn, failed)
