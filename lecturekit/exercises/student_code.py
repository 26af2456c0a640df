"""Write it yourself: a student's own BFS, DFS, Dijkstra, A* and cubic, checked step by step.

::

    from lecturekit.exercises import check_search, check_cubic

    def my_dijkstra(problem):
        # problem.start, problem.goal; problem.neighbors(u) -> [(v, cost), ...] in a fixed order;
        # problem.h(u) (0 for uninformed problems); problem.expand(u) records "u is expanded now"
        # (the one call a student must make); problem.push(v, g) may record "v put on the frontier
        # with g" (optional; when given, its g values are checked too)
        ...
        return path        # list of nodes from start to goal, or None when the goal is unreachable

    fb = check_search(my_dijkstra, "dijkstra")     # also "bfs", "dfs", "astar"
    fb.correct, fb.step, fb.misconception
    print(fb)                                      # where it went wrong, in the lecture's words
    fb.stepper()                                   # the student's run beside a correct one
    fb = check_cubic(my_cubic)                     # my_cubic(theta0, thetaf, tf) -> (a0, a1, a2, a3)

How a search is checked
-----------------------
1. **The problems.**  The student's function is called once per problem of
   :func:`~lecturekit.exercises.problems.search_problems`: the lecture's
   graphs first (A–F, S–G, A–N; for BFS and DFS with every cost 1), then
   seeded hidden variants the student never sees (many ties, very different
   costs, zero-cost edges, a goal that cannot be reached, 4- and 8-connected
   grids whose nodes are ``(row, col)`` cells).  Feedback is about the first
   problem that fails.
2. **The recorder.**  ``problem.expand(u)`` and ``problem.push(v, g)`` go to
   the recorder protocol of :mod:`lecturekit.search.trace` (``expand(u)``,
   ``push(v, g, h, parent)``; see :mod:`lecturekit.exercises.problems`), so
   the student's run is a :class:`~lecturekit.search.trace.Trace` that
   replays with ``state_at(k)`` like the library's own.
3. **Legality, not one order.**  :func:`lecturekit.exercises.legality.judge`
   replays the recorded expansions against the problem and stops at the
   first one no correct search could make, accepting every tie order (equal
   f within a relative 1e-9), every BFS order consistent with first in,
   first out, both forms of DFS, any neighbour order.  Then the returned
   path: a list from start to goal along edges (and the student's own
   back-pointers, when given), the cheapest for Dijkstra and A*, the fewest
   edges for BFS; None when the goal cannot be reached.
4. **The mistake's name.**  The wrong variants of
   :mod:`lecturekit.exercises.mutants` run on the same problem, steered
   through the student's own tie choices; the one whose run matches the
   student's up to and past the first illegal step names the misconception
   (several that match are told apart on the other problems).  When none
   matches, the message says what was legal at that step.
5. **Safety.**  Each call runs under
   :func:`~lecturekit.exercises.safety.call_with_limit`: an endless loop
   becomes feedback within the time limit, an exception is reported with the
   student's own line, and a run far longer than any correct one is stopped.

Feedback about a hidden problem names nodes and steps but never a value of
the search (no g, f, depth or cost) and never more of its order than the
nodes that were legal at the faulty step, so it cannot give the hidden answer
away; on the lecture's graphs, whose numbers are on the board, it quotes them.

>>> def my_bfs(problem):
...     frontier, parent = [problem.start], {problem.start: None}
...     while frontier:
...         u = frontier.pop(0)
...         problem.expand(u)
...         if u == problem.goal:
...             path = [u]
...             while parent[path[-1]] is not None:
...                 path.append(parent[path[-1]])
...             return path[::-1]
...         for v, _ in problem.neighbors(u):
...             if v not in parent:
...                 parent[v] = u
...                 frontier.append(v)
>>> check_search(my_bfs, "bfs").correct
True
>>> def my_dfs(problem):      # a queue where DFS needs a stack
...     return my_bfs(problem)
>>> fb = check_search(my_dfs, "dfs")
>>> fb.correct, fb.step, fb.misconception
(False, 3, 'FIFO instead of LIFO')
>>> print(fb)  # doctest: +ELLIPSIS
✘ your DFS: on the lecture's A–F graph (start A, goal F): at step 3 a depth-first search \
could take next only D or F ...; you expanded C. This is BFS: ...
"""

from __future__ import annotations

import inspect
import numbers
from collections import deque
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from lecturekit._validate import shown
from lecturekit.exercises.base import CORRECT, INVALID, NOT_ANSWERED, is_unanswered
from lecturekit.exercises.code_feedback import CodeFeedback, guarded
from lecturekit.exercises.cubic_code import check_cubic, cubic_cases
from lecturekit.exercises.legality import Verdict, check_path, judge, tied
from lecturekit.exercises.mutants import Mutant, mutants_for, steer
from lecturekit.exercises.problems import (
    ALGORITHMS,
    ExpansionLimit,
    ProblemSpec,
    SearchProblem,
    search_problems,
)
from lecturekit.exercises.safety import StudentCodeError, call_with_limit, time_limit
from lecturekit.exercises.search_words import describe

__all__ = ["check_search", "check_cubic", "CodeFeedback", "SearchRun", "cubic_cases"]

#: How many expansions past the first illegal one a mutant's run must match too.
PAST = 2


@dataclass
class SearchRun:
    """One call of the student's search on one problem, and what the checker found."""

    spec: ProblemSpec
    problem: SearchProblem
    returned: Any = None
    error: StudentCodeError | None = None
    verdict: Verdict | None = None
    path: list | None = None  # the returned path, read (None if it could not be read)
    path_kind: str | None = None
    path_info: dict = field(default_factory=dict)

    @property
    def finished(self) -> bool:
        return self.error is None

    @property
    def capped(self) -> bool:
        return self.error is not None and isinstance(self.error.exception, ExpansionLimit)

    @property
    def expanded(self) -> list:
        return self.problem.expanded

    @property
    def trace(self):
        """The student's run as a :class:`~lecturekit.search.trace.Trace`."""
        return self.problem.trace

    @property
    def ok(self) -> bool:
        return self.finished and self.verdict.ok and self.path_kind is None


def _search_name(fn=None, algorithm=None, *args, **kwargs) -> str:
    """How the feedback of a checker that failed itself names the exercise."""
    if isinstance(kwargs.get("exercise"), str):
        return kwargs["exercise"]
    key = {"a*": "astar"}.get(str(algorithm).strip().lower(), str(algorithm).strip().lower())
    return f"your {ALGORITHMS.get(key, 'search')}"


# ---------------------------------------------------------------------- the search checker
def _algorithm(name) -> str:
    from lecturekit.errors import InvalidInputError

    spelled = {"a*": "astar", "a_star": "astar", "breadth": "bfs", "depth": "dfs"}
    key = name.strip().lower() if isinstance(name, str) else name
    key = spelled.get(key, key)
    if key not in ALGORITHMS:
        names = ", ".join(repr(a) for a in ALGORITHMS)
        raise InvalidInputError(f"algorithm must be one of {names}, got {shown(name)}")
    return key


def _one_argument(fn) -> bool:
    try:
        inspect.signature(fn).bind(None)
    except TypeError:
        return False
    except ValueError:  # no signature (a builtin): let the call tell
        return True
    return True


@guarded(_search_name)
def check_search(fn, algorithm: str, *, seconds: float | None = None, seed: int = 0,
                 problems=None, exercise: str | None = None) -> CodeFeedback:
    """Check a student's own search function step by step.

    Parameters
    ----------
    fn : callable
        ``fn(problem)`` (see the module's notes); returns the path or None.
    algorithm : {"bfs", "dfs", "dijkstra", "astar"}
    seconds : float, optional
        The time limit of each call (default
        :data:`~lecturekit.exercises.safety.DEFAULT_SECONDS`).
    seed : int
        Shifts the hidden variants (the same seed, the same problems).
    problems : list of ProblemSpec, optional
        Check on these only (e.g. ``search_problems("dijkstra")[:1]``, the
        lecture's A–F); a mistake is still named with the help of all of them.
    exercise : str, optional
        How the feedback names the exercise (default ``"your Dijkstra"`` ...).

    Returns
    -------
    CodeFeedback
    """
    algorithm = _algorithm(algorithm)
    seconds = time_limit(seconds)
    exercise = exercise or f"your {ALGORITHMS[algorithm]}"
    if is_unanswered(fn):
        return CodeFeedback(exercise, NOT_ANSWERED,
                            "not answered yet: write your function (its body goes where it says "
                            "# YOUR CODE HERE) and pass it by name, without brackets.")
    if not callable(fn):
        return CodeFeedback(exercise, INVALID,
                            f"check_search needs your function itself, got {shown(fn)}; pass it "
                            "by name without brackets, e.g. check_search(my_search, ...)")
    if not _one_argument(fn):
        return CodeFeedback(exercise, INVALID,
                            "your function must take one argument, the problem: "
                            "def my_search(problem): ... (then problem.start, problem.goal, "
                            "problem.neighbors(u), problem.h(u), problem.expand(u)).")
    everything = search_problems(algorithm, seed)
    specs = everything if problems is None else _chosen(problems, algorithm)
    runs: dict[int, SearchRun] = {}
    for i, spec in enumerate(specs):
        run = _run_student(fn, spec, seconds)
        runs[i] = run
        if not run.ok:
            others = [s for s in everything if s not in specs]
            return _wrong(fn, algorithm, exercise, specs + others, runs, i, seconds)
    where = _where(specs)
    return CodeFeedback(exercise, CORRECT,
                        f"correct: a legal expansion at every step and the right path {where}.",
                        run=runs[0])


def _where(specs) -> str:
    """Where a correct search was checked, in words: "on all 8 problems (the lecture's 2 graphs ...)"."""
    if len(specs) == 1:
        return f"on {specs[0].title}"
    lecture = sum(s.family == "lecture" for s in specs)
    visible = sum(not s.hidden for s in specs) - lecture
    hidden = len(specs) - lecture - visible
    if lecture == len(specs):
        return f"on all {len(specs)} of the lecture's graphs"
    parts = [f"the lecture's {lecture} graph{'s' * (lecture != 1)}"] if lecture else []
    parts += [("your map" if visible == 1 else f"{visible} maps you can see")] if visible else []
    parts += [f"{hidden} hidden variant{'s' * (hidden != 1)}"] if hidden else []
    said = parts[0] if len(parts) == 1 else ", ".join(parts[:-1]) + " and " + parts[-1]
    return f"on all {len(specs)} problems ({said})"


def _chosen(problems, algorithm) -> list:
    from lecturekit.errors import InvalidInputError

    if isinstance(problems, ProblemSpec):
        problems = [problems]
    problems = list(problems)
    if not problems or not all(isinstance(p, ProblemSpec) and p.algorithm == algorithm
                               for p in problems):
        raise InvalidInputError(
            f"problems must be a list of {algorithm} problems from search_problems({algorithm!r}), "
            f"got {shown(problems)}")
    return problems


def _run_student(fn, spec: ProblemSpec, seconds: float) -> SearchRun:
    problem = SearchProblem(spec)
    try:
        returned = call_with_limit(fn, problem, seconds=seconds)
        run = SearchRun(spec, problem, returned)
    except StudentCodeError as err:
        run = SearchRun(spec, problem, None, err)
    _judge(run)
    return run


def _judge(run: SearchRun) -> None:
    p = run.problem
    run.verdict = judge(run.spec, p.expanded, p.pushes, finished=run.finished)
    if not (run.finished and run.verdict.ok):
        return
    path, fault = _read_path(run.returned, run.spec)
    run.path = path
    if fault:
        run.path_kind, run.path_info = fault
        return
    parents = {v: parent for _, v, _, parent in p.pushes if parent is not None}
    fault = check_path(run.verdict, path, parents)
    if fault:
        run.path_kind, run.path_info = fault


def _read_path(value, spec: ProblemSpec):
    """``(path, None)`` with the path as a list of nodes (or None), or ``(None, (kind, info))``."""
    if value is None:
        return None, None
    if isinstance(value, (str, bytes)):
        return None, ("type str", {"value": value})
    if isinstance(value, (bool, np.bool_)):
        return None, ("type bool", {"value": value})
    if isinstance(value, (numbers.Number, np.number)):
        return None, ("type number", {"value": value})
    if isinstance(value, Mapping):
        return None, ("type dict", {})
    if isinstance(value, (set, frozenset)):
        return None, ("type set", {})
    if isinstance(value, Iterator):
        return None, ("type iterator", {})
    if isinstance(value, tuple) and len(value) == 2 and isinstance(value[0], (list, tuple, deque)) \
            and isinstance(value[1], (numbers.Number, np.number)) and not (spec.grid and _cell(value)):
        return None, ("type pair", {})
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if not isinstance(value, (list, tuple, deque)):
        return None, ("type other", {"type": type(value).__name__})
    if spec.grid and _cell(value) is not None:
        return None, ("type cell", {})
    path = []
    for x in value:
        node = _cell(x) if spec.grid else x
        try:
            known = node in spec.adjacency
        except TypeError:
            known = False
        if not known:
            return None, ("type item", {"item": x})
        path.append(node)
    return path, None


def _cell(x):
    """``x`` as a ``(row, col)`` tuple of ints, or None."""
    if isinstance(x, np.ndarray):
        x = x.tolist()
    if isinstance(x, (list, tuple)) and len(x) == 2 and all(
            isinstance(c, (numbers.Integral, np.integer)) and not isinstance(c, (bool, np.bool_))
            for c in x):
        return (int(x[0]), int(x[1]))
    return None


# ---------------------------------------------------------------------- diagnosis
def _run_mutant(mutant: Mutant, spec: ProblemSpec, sequence: list | None):
    """The mutant's run on ``spec``: ``(expanded, path, pushes)``, or ``(None, None, None)``.

    With a ``sequence`` (the student's expansions) the mutant is steered through the student's
    choices: neighbours listed in the order the student first expanded them, and among equal
    keys the node the student took; without, it runs as written.
    """
    problem = SearchProblem(spec)
    kwargs = {}
    if sequence is not None:
        order: dict = {}
        for i, u in enumerate(sequence):
            order.setdefault(u, i)
        problem = SearchProblem(spec, order=order)
        if mutant.steered:
            kwargs["pick"] = steer(sequence, tied)
    try:
        returned = mutant.function(problem, **kwargs)
    except (ExpansionLimit, RecursionError):
        returned = None
    except Exception:  # a variant that cannot run on this problem explains nothing here
        return None, None, None
    path, _ = _read_path(returned, spec)
    return problem.expanded, path, problem.pushes


def _divergence(run: SearchRun) -> int | None:
    """The 1-based step of the first fault in the run, or None (the fault is in the returned path)."""
    v = run.verdict
    if v is None or v.ok or v.kind is None:
        return None
    return v.step


def _same_pushes(mine: list, theirs: list, upto: int) -> bool:
    """The pushes of steps ``0..upto`` are the same nodes with the same g."""
    a = [p for p in mine if p[0] <= upto]
    b = [p for p in theirs if p[0] <= upto]
    return len(a) == len(b) and all(
        x[0] == y[0] and x[1] == y[1] and (x[2] is None) == (y[2] is None)
        and (x[2] is None or tied(x[2], y[2])) for x, y in zip(a, b))


def _agrees(run: SearchRun, mutant: Mutant) -> bool:
    """True if the mutant, steered through the student's choices or as written, does what the
    student's run did, up to and past its first fault (and the same path, for a fault in the path)."""
    return any(_agrees_once(run, *_run_mutant(mutant, run.spec, seq))
               for seq in (run.expanded, None))


def _agrees_once(run: SearchRun, m, path, pushes) -> bool:
    if m is None:
        return False
    s = run.expanded
    d = _divergence(run)
    if d is None:  # every expansion was legal: the whole run, and the path returned
        return s == m and (not run.finished or path == run.path)
    if run.verdict.kind.startswith("push") and not _same_pushes(run.problem.pushes, pushes, d):
        return False
    horizon = d + PAST
    if not run.finished:
        horizon = min(horizon, len(s))
    if s[:horizon] != m[:horizon]:
        return False
    if run.finished and len(s) < horizon and run.path is not None:
        return path == run.path
    return True


def _diagnose(fn, algorithm, specs, runs, failing: int, seconds) -> Mutant | None:
    run = runs[failing]
    if not run.expanded or (not run.finished and not run.capped and run.verdict.ok):
        return None
    if run.path_kind is not None and run.path_kind.startswith("type"):
        return None
    candidates = [m for m in mutants_for(algorithm) if _agrees(run, m)]
    if len({m.name for m in candidates}) > 1:  # told apart on the other problems
        def score(m):
            total = 0
            for i, spec in enumerate(specs):
                if i == failing:
                    continue
                if i not in runs:
                    runs[i] = _run_student(fn, spec, seconds)
                if runs[i].expanded and _agrees(runs[i], m):
                    total += 1
            return total

        scores = [score(m) for m in candidates]
        best = max(scores)
        candidates = [m for m, s in zip(candidates, scores) if s == best]
    if candidates:
        return candidates[0]
    # no variant matches: name the mistake when the fault itself is one
    named = {"expanded again": "closed nodes expanded again"}
    if run.verdict.kind == "stopped" and run.verdict.info.get("goal_open"):
        named["stopped"] = "goal tested when generated"
    name = named.get(run.verdict.kind) if not run.verdict.ok else None
    return next((m for m in mutants_for(algorithm) if m.name == name), None)


def _wrong(fn, algorithm, exercise, specs, runs, failing, seconds) -> CodeFeedback:
    run = runs[failing]
    spec = run.spec
    mutant = _diagnose(fn, algorithm, specs, runs, failing, seconds)
    text, step, status, named = describe(run, algorithm)
    misconception = named
    if mutant is not None:
        misconception = mutant.name
        text = f"{text} {mutant.explain}"
    if spec.hidden:
        passed = sum(1 for s in specs[:failing] if not s.hidden)
        if passed:
            text += " (Your search passed the lecture's graphs: test it on other graphs too, " \
                    "with ties and dead ends.)"
    return CodeFeedback(exercise, status, f"on {spec.title}: {text}", step=step,
                        misconception=misconception, problem=spec.title, run=run)
