"""Checkers for the roadmap exercises (notebook 08): a student's segment-crossing test and a roadmap path.

``check_segment_test`` runs the student's ``crosses(p, q, a, b)`` on cases
where the right answer comes from :func:`lecturekit.roadmap.segments_cross`,
and refuses that very function (or one that only calls the library's
orientation or crossing tests): the exercise is to write it.
``check_roadmap_path`` reads the path with :mod:`lecturekit.exercises.reader`
(node names in any case, a list, an array or ``"S-A1-G"``).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from lecturekit._format import number as num
from lecturekit.exercises.base import Feedback, checker, correct, invalid, is_unanswered, not_answered, wrong
from lecturekit.exercises.leaks import hide_secrets
from lecturekit.exercises.reader import close, node_list, shown
from lecturekit.exercises.safety import StudentCodeError, call_with_limit
from lecturekit.exercises.safety import time_limit as _time_limit

__all__ = ["check_roadmap_path", "check_segment_test"]

#: The functions of lecturekit.roadmap a student's segment test may not hand in or call.
LIBRARY_TESTS = ("segments_cross", "orientation", "visible")


def _library_function(function) -> str:
    """The name of the lecturekit.roadmap test ``function`` is, or calls ('' if none).

    Looks at the function itself, the names its code (and its inner functions'
    code) reads from its globals, and the variables it closes over.
    """
    import lecturekit.roadmap as library

    own = {id(getattr(library, name)): name + "()" for name in LIBRARY_TESTS}
    target = getattr(function, "func", function)  # functools.partial
    if id(target) in own:
        return own[id(target)]
    if getattr(target, "__module__", None) == library.__name__ and \
            getattr(target, "__qualname__", "") in LIBRARY_TESTS:
        return target.__qualname__ + "()"
    code = getattr(target, "__code__", None)
    codes, names = [code] if code is not None else [], set()
    while codes:
        c = codes.pop()
        names.update(c.co_names)
        codes.extend(k for k in c.co_consts if hasattr(k, "co_names"))
    scope = getattr(target, "__globals__", {})
    values = [scope[n] for n in names if n in scope]
    for cell in getattr(target, "__closure__", None) or ():
        try:
            values.append(cell.cell_contents)
        except ValueError:  # an empty cell
            pass
    for value in values:
        if id(value) in own:
            return own[id(value)]
        if value is library and names & set(LIBRARY_TESTS):
            return f"roadmap.{sorted(names & set(LIBRARY_TESTS))[0]}()"
    return ""


# ---------------------------------------------------------------------- roadmaps
@checker
def check_roadmap_path(polygons, start, goal, answer, *, exercise: str = "shortest roadmap path") -> Feedback:
    """Check a path on the visibility graph, given as node names from ``"S"`` to ``"G"``."""
    from lecturekit.roadmap import visibility_graph
    from lecturekit.search import astar

    g = visibility_graph(polygons, start, goal)
    best = astar(g, "S", "G")
    items, fb = node_list(g, answer, exercise, "the path",
                          hint="Give the path as a list of node names, e.g. ['S', ..., 'G'].")
    if fb is not None:
        return fb
    if not items or items[0] != "S" or items[-1] != "G":
        return wrong(exercise, "a path starts at 'S' and ends at 'G'.")
    for u, v in zip(items, items[1:]):
        if not g.has_edge(u, v):
            return wrong(exercise, f"{u} and {v} cannot see each other: the segment {u}–{v} passes "
                                   "through an obstacle.")
    cost = sum(g.cost(u, v) for u, v in zip(items, items[1:]))
    if close(cost, best.cost):
        return correct(exercise, f"correct: collision-free and as short as possible ({num(cost)}).")
    return hide_secrets(wrong(exercise, f"collision-free, length {num(cost)}, but there is a shorter way "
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
    if not callable(function) or isinstance(function, type):
        return invalid(exercise, f"give the function itself (answer = crosses, no brackets), got "
                                 f"{type(function).__name__}")
    borrowed = _library_function(function)
    if borrowed:
        return invalid(exercise, f"that is lecturekit's own {borrowed} (the notebook imports it to "
                                 "show how it works): write your own crosses(p, q, a, b), with the "
                                 "orientation test in your own code")
    deadline = time.monotonic() + seconds
    for name, (p, q, a, b) in _SEGMENT_CASES:
        want = segments_cross(p, q, a, b)
        try:
            got = call_with_limit(function, p, q, a, b,
                                  seconds=max(deadline - time.monotonic(), 1e-3))
        except StudentCodeError as err:
            if err.kind == "timeout":
                text = str(err).replace(f"within {err.seconds:g} s", f"within {num(seconds)} s")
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
