"""A "write it yourself" skeleton whose body is still the stub is "not answered yet", not a verdict.

The student copy keeps the function's ``def`` line and docstring and replaces the body by
``# YOUR CODE HERE``; the checkers must then say "not answered yet" (as they do for ``None``),
while a body that does anything at all is judged.
"""

from lecturekit.exercises import check_cubic, check_search, is_unanswered
from lecturekit.exercises.grids import check_heuristic_admissible_on_grid
from lecturekit.exercises.variants import variant


def skeleton(problem):
    """A* on ``problem``: return the path from problem.start to problem.goal, or None."""
    # YOUR CODE HERE


def dots(problem):
    ...


def passes(theta0, thetaf, tf):
    pass


def returns_none_after_work(problem):
    """Expands the start and gives up: a real (wrong) attempt, not a stub."""
    problem.expand(problem.start)
    return None


def generator(problem):
    yield from ()


def test_stub_functions_are_unanswered():
    assert is_unanswered(skeleton) and is_unanswered(dots) and is_unanswered(passes)
    assert not is_unanswered(lambda problem: None)  # a lambda is an answer, never a skeleton
    assert not is_unanswered(returns_none_after_work)
    assert not is_unanswered(generator)
    assert not is_unanswered(len) and not is_unanswered(0) and not is_unanswered([])


def test_check_search_says_not_answered_for_a_skeleton():
    fb = check_search(skeleton, "astar")
    assert fb.status == "not answered" and "not answered yet" in str(fb), fb
    assert "YOUR CODE HERE" in fb.message
    assert not fb.correct
    fb = check_search(returns_none_after_work, "astar")
    assert fb.status == "wrong", fb


def test_check_cubic_and_a_grid_heuristic_say_not_answered_for_a_stub():
    assert check_cubic(passes).status == "not answered"
    ex = variant(environ={}).bracket_map()

    def h(cell):
        """Your heuristic."""

    fb = check_heuristic_admissible_on_grid(ex.grid, ex.goal, h, better_than="euclidean", start=ex.start)
    assert fb.status == "not answered", fb
