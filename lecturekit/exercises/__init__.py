"""Exercise checkers: compare a student's answer with the library's own result.

Each checker returns a :class:`~lecturekit.exercises.base.Feedback` that names
the first value that differs and the likely misconception, answers "not
answered yet" to an untouched exercise, and never shows the answer.

The checkers, by topic (each reads answers with the one answer reader,
:mod:`lecturekit.exercises.reader`, so all accept the same forms):

- :mod:`lecturekit.exercises.search` (graph search, notebooks 00-04 and 08):
  BFS/DFS orders, paths, Dijkstra table rows and boxes, the next expansion (the
  OPEN list), f values, admissibility.
- :mod:`lecturekit.exercises.grids` (notebooks 01, 05): wavefront numbers,
  distances, grid expansions, a student's grid heuristic.
- :mod:`lecturekit.exercises.replanning` (notebook 06): the cost after a
  repair, D*'s first RAISE state.
- :mod:`lecturekit.exercises.trajectory` (notebook 07): cubic coefficients, peak
  velocity, θ/θ̇/θ̈ at a time, via velocities.  (The grid, replanning and roadmap
  checkers that lived here are still importable from it for one release.)
- :mod:`lecturekit.exercises.roadmap` (notebook 08): a student's segment test,
  the shortest roadmap path.
- :mod:`lecturekit.exercises.variants`: :func:`variant` gives each student their
  own exercise data from a seed (``python -m lecturekit.answers --student ID``
  prints the key).

For grading, ``Feedback.correct`` is a bool and ``Feedback.assert_correct()``
raises ``AssertionError`` with the message unless the answer is correct, so an
nbgrader test cell scores a wrong or missing answer zero.
- :mod:`lecturekit.exercises.safety`: :func:`call_with_limit` runs a student's
  function under a time limit and turns an exception, ``exit()`` or an endless
  loop into a :class:`StudentCodeError` that names the student's line.
- :mod:`lecturekit.exercises.student_code`: a student's own BFS, DFS, Dijkstra
  and A* checked step by step by legality (:func:`check_search`), and their
  own cubic (:func:`check_cubic`).

No checker raises because of an answer (``10**400``, ``nan``, a function that
never returns): it answers with feedback.  A bad *exercise* argument (a row
the table does not have) is the notebook author's and raises a lecturekit error.
"""

from lecturekit.exercises.base import Feedback, is_unanswered
from lecturekit.exercises.problems import grid_problem, search_problems
from lecturekit.exercises.safety import StudentCodeError, call_with_limit
from lecturekit.exercises.student_code import CodeFeedback, check_cubic, check_search
from lecturekit.exercises.variants import Variant, variant

__all__ = ["Feedback", "is_unanswered", "call_with_limit", "StudentCodeError", "check_search",
           "check_cubic", "CodeFeedback", "variant", "Variant", "grid_problem", "search_problems"]
