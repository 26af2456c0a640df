"""Exercise checkers: compare a student's answer with the library's own result.

Each checker returns a :class:`~lecturekit.exercises.base.Feedback` that names
the first value that differs and the likely misconception, answers "not
answered yet" to an untouched exercise, and never shows the answer.

- :mod:`lecturekit.exercises.search` (notebooks 00-04): BFS/DFS orders, paths, Dijkstra
  table rows and boxes, the next A* expansion, f values, admissibility, wavefront
  numbers, distances.
- :mod:`lecturekit.exercises.trajectory` (notebooks 05-08): grid expansions and
  admissible grid heuristics, the cost of a replanned path and D*'s first RAISE state,
  cubic coefficients, peak velocity, trajectory values, via velocities, and the
  roadmap notebook's segment test and path.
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
from lecturekit.exercises.safety import StudentCodeError, call_with_limit
from lecturekit.exercises.student_code import CodeFeedback, check_cubic, check_search

__all__ = ["Feedback", "is_unanswered", "call_with_limit", "StudentCodeError", "check_search",
           "check_cubic", "CodeFeedback"]
