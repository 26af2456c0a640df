"""Bad answers to the checkers: a catalogue, one line per case, and garbage to every checker.

A checker never raises because of an answer: a huge or non-finite number, a
value of the wrong kind, a student function that raises, returns garbage or
never returns all come back as feedback (invalid or wrong) with advice.
Student functions run under :func:`lecturekit.exercises.safety.call_with_limit`;
the time limits here are small to keep the file fast.
"""

import inspect
import math
import sys
import time

import numpy as np
import pytest

from lecturekit import GridMap, examples
from lecturekit.errors import InvalidInputError, LecturekitError
from lecturekit.exercises import safety
from lecturekit.exercises import search as search_checkers
from lecturekit.exercises import trajectory as trajectory_checkers
from lecturekit.exercises.base import Feedback
from lecturekit.exercises.safety import StudentCodeError, call_with_limit
from lecturekit.exercises.search import (
    check_admissible,
    check_bfs_order,
    check_boxed,
    check_dfs_order,
    check_dijkstra_row,
    check_distance,
    check_f_value,
    check_next_expansion,
    check_path,
    check_wavefront,
)
from lecturekit.exercises.trajectory import (
    check_cubic_coefficients,
    check_dstar_raise,
    check_grid_expansions,
    check_heuristic_admissible_on_grid,
    check_peak_velocity,
    check_replan_cost,
    check_roadmap_path,
    check_segment_test,
    check_trajectory_values,
    check_via_velocities,
)
from lecturekit.search import astar, dijkstra, dijkstra_table

INF, NAN, HUGE = math.inf, math.nan, 10**400
LIMIT = 0.2  # seconds for a student function here (the default is 2)

AF = examples.dijkstra_af()
TABLE = dijkstra_table(AF.graph, "A", goal="F")
R_AF = dijkstra(AF.graph, "A", "F", trace=True)
SG = examples.astar_sg()
R_SG = astar(SG.graph, "S", "G", trace=True)
GRID = GridMap.from_text("S..\n.#.\n..G")
R_GRID = astar(GRID, GRID.start, GRID.goal)
G8 = GridMap.from_text("S...\n.##.\n...G", connectivity=8)
SC = examples.dstar_grid()
AT, BLOCKED = SC.discoveries[0]["at"], SC.discoveries[0]["blocked"]
POLYS = [[(1, 1), (3, 1), (3, 3), (1, 3)]]
ROW_B = {"A": 0, "B": 2, "C": 1, "D": 4, "E": 5, "F": INF}   # the form of a row (values not checked)


def forever(*_args):
    while True:
        pass


def crosses_own(p, q, a, b):
    def side(u, v, w):
        return (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0])
    return side(a, b, p) * side(a, b, q) < 0 and side(p, q, a) * side(p, q, b) < 0


def crosses_divides(p, q, a, b):
    dx = q[0] - p[0]
    return (a[0] - p[0]) / (dx - dx) > 0


def h_keyerror(cell):
    r, c = cell
    return {"far": 1}[r]


def sleeps(*_args):
    time.sleep(5)


def heur(h, **kw):
    return check_heuristic_admissible_on_grid(G8, G8.goal, h, **kw)


def cubic4(answer):
    return check_cubic_coefficients(20, 68, 4, answer)


def count(answer):
    return check_grid_expansions(GRID, GRID.start, GRID.goal, answer)


def roadmap(answer):
    return check_roadmap_path(POLYS, (0, 2), (4, 2), answer)


def row_b(answer):
    return check_dijkstra_row(TABLE, "B", answer)


def wave(answer):
    return check_wavefront(GRID, GRID.goal, answer)


# ---------------------------------------------------------------- the catalogue
# (the checker called with a bad answer, the status it must give, a phrase of its message)
CASES = [
    (lambda: check_bfs_order(AF.graph, "A", HUGE), "invalid", "give the expansion order as a list"),
    (lambda: check_bfs_order(AF.graph, "A", INF), "invalid", "got float"),
    (lambda: check_bfs_order(AF.graph, "A", [HUGE, "B"]), "invalid", "item 1, an int of 401 digits, is not"),
    (lambda: check_bfs_order(AF.graph, "A", ["A", NAN]), "invalid", "item 2, nan, is not a node"),
    (lambda: check_bfs_order(AF.graph, "A", "A" * 100_000), "invalid", "long answer (100000 characters)"),
    (lambda: check_bfs_order(AF.graph, "A", list(range(20_000))), "invalid", "long answer (20000 items"),
    (lambda: check_bfs_order(AF.graph, "A", np.array(3.0)), "invalid", "got ndarray"),
    (lambda: check_dfs_order(AF.graph, "A", 10**5000), "invalid", "got int"),
    (lambda: check_dfs_order(AF.graph, "A", [10**5000]), "invalid", "an int of about 5001 digits"),
    (lambda: check_path(R_AF, [INF, "F"]), "invalid", "item 1, inf, is not a node"),
    (lambda: check_path(R_AF, {"A": 1}), "invalid", "give the path as a list of node names"),
    (lambda: check_path(R_GRID, [(0, 0), (INF, 1)]), "invalid", "item 2, (inf, 1), is not a node"),
    (lambda: check_path(R_GRID, [(0, 0), (HUGE, 0)]), "invalid", "item 2, (1000"),
    (lambda: check_path(R_GRID, [(0, 0), (0.5, 1)]), "invalid", "item 2, (0.5, 1), is not a node"),
    (lambda: check_path(R_GRID, np.zeros((2, 3))), "invalid", "is not a node"),
    (lambda: row_b({**ROW_B, "D": HUGE}), "invalid", "too large to compute with"),
    (lambda: row_b({**ROW_B, "D": NAN}), "invalid", "the value for D is nan"),
    (lambda: row_b({**ROW_B, "D": -INF}), "wrong", "-∞ is neither"),
    (lambda: row_b({HUGE: 1}), "invalid", "an int of 401 digits is not a column"),
    (lambda: row_b([0, 2, 1, HUGE, 5, INF]), "invalid", "the value for D is an int of"),
    (lambda: row_b(INF), "invalid", "give the row as a dict"),
    (lambda: check_boxed(TABLE, "D", HUGE), "invalid", "got an int of 401 digits"),
    (lambda: check_boxed(TABLE, "D", INF), "invalid", "give one node name, one of A, B, C, D, E, F; got inf"),
    (lambda: check_boxed(TABLE, "D", 10**5000), "invalid", "got an int of about 5001 digits"),
    (lambda: check_next_expansion(R_SG, 2, HUGE), "invalid", "an int of 401 digits is not a node"),
    (lambda: check_next_expansion(R_SG, 2, NAN), "invalid", "nan is not a node of this graph"),
    (lambda: check_f_value(R_SG, 3, "D", HUGE), "invalid", "give f as one number"),
    (lambda: check_f_value(R_SG, 3, "D", INF), "wrong", "∞ is not their sum"),
    (lambda: check_f_value(R_SG, 3, "D", NAN), "invalid", "got nan"),
    (lambda: check_f_value(R_SG, 3, "D", "1e400"), "wrong", "∞ is not their sum"),
    (lambda: check_f_value(R_SG, 3, "D", -1e308), "wrong", "-1e+308 is not their sum"),
    (lambda: check_admissible(SG.graph, "G", HUGE), "invalid", "give the overestimating nodes as a list"),
    (lambda: check_admissible(SG.graph, "G", [INF]), "invalid", "inf, is not a node of this graph"),
    (lambda: check_admissible(SG.graph, "G", {HUGE}), "invalid", "an int of 401 digits, is not a node"),
    (lambda: wave([[HUGE] * 3] * 3), "invalid", "cell (0, 0) holds an int of 401"),
    (lambda: wave([[INF] * 3] * 3), "invalid", "cell (0, 0) holds inf"),
    (lambda: wave([[1e300] * 3] * 3), "invalid", "cell (0, 0) holds 1e+300"),
    (lambda: wave([[NAN] * 3] * 3), "invalid", "cell (0, 0) holds nan"),
    (lambda: wave([[1, 2], [3]]), "invalid", "yours has 2 rows"),
    (lambda: wave([[1, 2], [3], [4]]), "invalid", "not all lists of the same length"),
    (lambda: wave(np.array(3.0)), "invalid", "got ndarray"),
    (lambda: check_distance((0, 0), (3, 4), HUGE), "invalid", "got an int of 401 digits"),
    (lambda: check_distance((0, 0), (3, 4), INF), "invalid", "give the distance as one number"),
    (lambda: check_distance((0, 0), (3, 4), NAN), "invalid", "got nan"),
    (lambda: check_distance((0, 0), (3, 4), -1e308), "wrong", "a distance is never negative"),
    (lambda: cubic4([HUGE, 0, 9, -1.5]), "invalid", "a0 = an int of 401 digits is too large"),
    (lambda: cubic4([20, 0, INF, -1.5]), "invalid", "a2 is infinite"),
    (lambda: cubic4([20, 0, NAN, -1.5]), "invalid", "a2 = nan is not a number"),
    (lambda: cubic4([1e308] * 4), "wrong", "a0 is wrong"),
    (lambda: cubic4({"a0": HUGE, "a1": 0, "a2": 9, "a3": -1.5}), "invalid", "too large"),
    (lambda: cubic4(HUGE), "invalid", "you gave one number"),
    (lambda: cubic4(np.array([[1, 2], [3, 4]])), "invalid", "array of shape (2, 2)"),
    (lambda: check_peak_velocity(20, 68, 4, (HUGE, 2)), "invalid", "peak velocity = an int of 401 digits"),
    (lambda: check_peak_velocity(20, 68, 4, (18, INF)), "invalid", "time is infinite"),
    (lambda: check_peak_velocity(20, 68, 4, {"value": NAN, "t": 2}), "invalid", "peak velocity = nan is not"),
    (lambda: check_peak_velocity(20, 68, 4, (1e308, 1e308)), "wrong", "the peak velocity is where"),
    (lambda: check_trajectory_values(20, 68, 4, 1, (27.5, 13.5, HUGE)), "invalid", "θ̈ = an int of 401"),
    (lambda: check_trajectory_values(20, 68, 4, 1, (-INF, 13.5, 9)), "invalid", "θ is infinite"),
    (lambda: check_via_velocities([20, 50, 68], [0, 2, 4], HUGE), "invalid", "v1 = an int of 401 digits"),
    (lambda: check_via_velocities([20, 50, 68], [0, 2, 4], [0, INF, 0]), "invalid", "v1 is infinite"),
    (lambda: check_via_velocities([20, 50, 68], [0, 2, 4], np.array(5.0)), "wrong", "at via point 1"),
    (lambda: count(INF), "invalid", "∞ is not a count"),
    (lambda: count(-INF), "invalid", "-∞ is not a count"),
    (lambda: count(NAN), "invalid", "nan is not a count"),
    (lambda: count(HUGE), "invalid", "too large to compute with"),
    (lambda: count(1e300), "wrong", "read it from the result"),
    (lambda: count(2.5), "invalid", "2.5 is not a count"),
    (lambda: count(-3), "invalid", "-3 is not a count"),
    (lambda: check_replan_cost(SC.grid, AT, SC.goal, BLOCKED, HUGE), "invalid", "got an int too large"),
    (lambda: check_replan_cost(SC.grid, AT, SC.goal, BLOCKED, NAN), "invalid", "got nan"),
    (lambda: check_replan_cost(SC.grid, AT, SC.goal, BLOCKED, -INF), "wrong", "too cheap"),
    (lambda: check_dstar_raise(SC, ((HUGE, 0), 3)), "invalid", "is not a (row, col) pair of whole numbers"),
    (lambda: check_dstar_raise(SC, ((INF, 0), 3)), "invalid", "the cell (inf, 0) is not a (row, col) pair"),
    (lambda: check_dstar_raise(SC, ((0, 0), HUGE)), "invalid", "k = an int of 401 digits is too large"),
    (lambda: check_dstar_raise(SC, ((0, 0), NAN)), "invalid", "k = nan is not a number"),
    (lambda: check_dstar_raise(SC, (np.array([[0, 0]]), 3)), "invalid", "is not a (row, col) pair"),
    (lambda: roadmap(["S", HUGE, "G"]), "invalid", "item 2, an int of 401 digits, is not a node"),
    (lambda: roadmap(["S", INF, "G"]), "invalid", "item 2, inf, is not a node"),
    (lambda: roadmap("S" * 20000), "invalid", "got a very long answer"),
    (lambda: heur(lambda c: HUGE), "invalid", "too large to compute with"),
    (lambda: heur(lambda c: INF), "invalid", "returned inf for the cell (0, 0)"),
    (lambda: heur(lambda c: NAN), "invalid", "returned nan"),
    (lambda: heur(lambda c: -1), "invalid", "returned -1 for the cell (0, 0) (negative)"),
    (lambda: heur(lambda c: "near"), "invalid", "returned 'near'"),
    (lambda: heur(lambda c: None), "invalid", "returned None"),
    (lambda: heur(lambda c: np.ones(2)), "invalid", "an array, not one number"),
    (lambda: heur(lambda c: True), "invalid", "True/False, not a number"),
    (lambda: heur(h_keyerror), "invalid", "raised KeyError: 0 at line"),
    (lambda: heur(forever, time_limit=LIMIT), "invalid", "did not return within 0.2 s"),
    (lambda: heur(lambda a, b: 0), "invalid", "missing 1 required positional"),
    (lambda: heur(lambda c: sys.exit()), "invalid", "called exit()"),
    (lambda: heur("bogus"), "invalid", "'bogus' is the name of a heuristic, not a function"),
    (lambda: check_segment_test(forever, time_limit=LIMIT), "invalid", "did not return within 0.2 s"),
    (lambda: check_segment_test(sleeps, time_limit=LIMIT), "invalid", "did not return within 0.2 s"),
    (lambda: check_segment_test(crosses_divides), "invalid", "raised ZeroDivisionError: division by zero"),
    (lambda: check_segment_test(lambda p, q, a, b: 1), "invalid", "your function returned 1"),
    (lambda: check_segment_test(lambda p, q, a, b: None), "invalid", "your function returned None"),
    (lambda: check_segment_test(lambda p, q: True), "invalid", "takes 2 positional arguments but 4"),
    (lambda: check_segment_test(lambda p, q, a, b: [][0]), "invalid", "raised IndexError"),
]


@pytest.mark.parametrize(("call", "status", "phrase"), CASES, ids=[str(i) for i in range(len(CASES))])
def test_a_bad_answer_gets_feedback_never_an_exception(call, status, phrase):
    fb = call()
    assert isinstance(fb, Feedback)
    assert fb.status == status, fb
    assert phrase in fb.message, fb.message
    assert "Traceback" not in fb.message and str(fb) and fb._repr_html_()


# ---------------------------------------------------------------- student functions
def test_an_endless_student_function_gives_feedback_within_the_limit_and_the_kernel_goes_on():
    start = time.monotonic()
    fb = check_segment_test(forever, time_limit=LIMIT)
    took = time.monotonic() - start
    assert fb.status == "invalid" and "did not return within 0.2 s" in fb.message
    assert "of forever: while True:" in fb.message or "of forever: pass" in fb.message  # where it was
    assert took < LIMIT + 1.0
    assert sys.gettrace() is None  # the tracer is gone
    assert check_segment_test(crosses_own).correct  # a following call works
    assert call_with_limit(sum, [1, 2, 3]) == 6


def test_an_exception_in_a_student_function_names_the_students_own_line():
    fb = check_segment_test(crosses_divides)
    line = inspect.getsourcelines(crosses_divides)[1] + 2  # the line with the division
    assert f"at line {line} of crosses_divides" in fb.message
    assert "return (a[0] - p[0]) / (dx - dx) > 0" in fb.message
    fb = check_heuristic_admissible_on_grid(G8, G8.goal, h_keyerror)
    assert f"line {inspect.getsourcelines(h_keyerror)[1] + 2} of h_keyerror" in fb.message


def test_call_with_limit_reports_kind_line_and_source():
    with pytest.raises(StudentCodeError) as exc:
        call_with_limit(crosses_divides, (0, 0), (1, 0), (0, 1), (1, 1), seconds=LIMIT)
    err = exc.value
    assert err.kind == "exception" and err.exception_name == "ZeroDivisionError"
    assert err.function == "crosses_divides" and err.filename == __file__
    assert err.line == inspect.getsourcelines(crosses_divides)[1] + 2
    assert isinstance(err, InvalidInputError) and isinstance(err, LecturekitError)
    with pytest.raises(StudentCodeError) as exc:
        call_with_limit(forever, seconds=LIMIT)
    first = inspect.getsourcelines(forever)[1]
    assert exc.value.kind == "timeout" and exc.value.line in (first + 1, first + 2)  # in the loop
    with pytest.raises(StudentCodeError) as exc:
        call_with_limit(sys.exit, 3)
    assert exc.value.kind == "exit"
    with pytest.raises(InvalidInputError, match="seconds must be > 0"):
        call_with_limit(forever, seconds=0)
    with pytest.raises(InvalidInputError, match="fn must be a function"):
        call_with_limit(5)


def _stall_before_the_call(monkeypatch, pause):
    """Make the set-up slow, as a loaded machine does: a pause after the limit is armed."""
    real = sys.settrace

    def settrace(tracer):
        real(tracer)
        if tracer is not None and getattr(tracer, "__name__", "") == "tracer":
            time.sleep(pause)  # (a builtin: not traced, so not the student's code)

    monkeypatch.setattr(safety.sys, "settrace", settrace)


def test_the_clock_starts_with_the_students_code_not_with_the_set_up(monkeypatch):
    # a set-up slower than the limit (the CI machine under load) must not eat the limit:
    # a quick function still returns, and a time-out still stops in the student's loop
    _stall_before_the_call(monkeypatch, 2.5 * LIMIT)
    assert call_with_limit(lambda x: x + 1, 1, seconds=LIMIT) == 2
    with pytest.raises(StudentCodeError) as exc:
        call_with_limit(forever, seconds=LIMIT)
    first = inspect.getsourcelines(forever)[1]
    assert exc.value.kind == "timeout" and exc.value.line in (first + 1, first + 2)


def test_a_builtin_that_never_returns_is_stopped_after_the_grace():
    # the tracer never sees a builtin start, so its clock runs from the set-up, plus GRACE
    if not safety._alarm_usable():
        pytest.skip("only the alarm (POSIX, main thread, SIGALRM free) interrupts a sleep")
    began = time.monotonic()
    with pytest.raises(StudentCodeError) as exc:
        call_with_limit(time.sleep, 30, seconds=LIMIT)
    assert exc.value.kind == "timeout"
    took = time.monotonic() - began
    assert LIMIT + safety.GRACE <= took + 1e-3 and took < 10  # stopped, long before 30 s


def test_a_student_function_that_swallows_exceptions_is_still_stopped():
    def swallows():
        while True:
            try:
                while True:
                    pass
            except Exception:  # the time-out is not an Exception
                pass

    def catches_everything():
        try:
            forever()
        except BaseException:
            return 42

    for fn in (swallows, catches_everything):
        start = time.monotonic()
        with pytest.raises(StudentCodeError) as exc:
            call_with_limit(fn, seconds=LIMIT)
        assert exc.value.kind == "timeout" and time.monotonic() - start < LIMIT + 1.0
    assert sys.gettrace() is None


def test_a_limit_in_another_thread_and_a_nested_limit():
    import threading

    found = []
    t = threading.Thread(target=lambda: found.append(
        pytest.raises(StudentCodeError, call_with_limit, forever, seconds=LIMIT).value.kind))
    t.start()
    t.join(5)
    assert found == ["timeout"]

    def outer():
        return call_with_limit(forever, seconds=10)  # the outer deadline still counts

    start = time.monotonic()
    with pytest.raises(StudentCodeError):
        call_with_limit(outer, seconds=LIMIT)
    assert time.monotonic() - start < LIMIT + 1.0


# ---------------------------------------------------------------- garbage to every checker
class BrokenRepr:
    def __repr__(self):
        raise RuntimeError("no repr")

    __str__ = __repr__


GARBAGE = ["x", "", 10**400, -10**400, INF, -INF, NAN, [], {}, set(), (), object(), lambda *a: None,
           np.array([1.0, 2.0]), np.array(3.0), np.zeros((2, 2)), True, False, b"AB", 3 + 4j,
           [NAN, NAN, NAN, NAN], [10**400] * 4, ["x"] * 4, [[1, 2], [3]], BrokenRepr(), [BrokenRepr()],
           {"a0": 10**400}, range(3), "∞", "9" * 5000, forever]

ARGS = {  # how to call each checker with a good exercise and a given answer
    "check_bfs_order": lambda a: check_bfs_order(AF.graph, "A", a),
    "check_dfs_order": lambda a: check_dfs_order(AF.graph, "A", a),
    "check_path": lambda a: check_path(R_AF, a),
    "check_dijkstra_row": lambda a: check_dijkstra_row(TABLE, "B", a),
    "check_boxed": lambda a: check_boxed(TABLE, "D", a),
    "check_next_expansion": lambda a: check_next_expansion(R_SG, 2, a),
    "check_f_value": lambda a: check_f_value(R_SG, 3, "D", a),
    "check_admissible": lambda a: check_admissible(SG.graph, "G", a),
    "check_wavefront": lambda a: check_wavefront(GRID, GRID.goal, a),
    "check_distance": lambda a: check_distance((0, 0), (3, 4), a),
    "check_cubic_coefficients": lambda a: check_cubic_coefficients(20, 68, 4, a),
    "check_peak_velocity": lambda a: check_peak_velocity(20, 68, 4, a),
    "check_trajectory_values": lambda a: check_trajectory_values(20, 68, 4, 1, a),
    "check_via_velocities": lambda a: check_via_velocities([20, 50, 68], [0, 2, 4], a),
    "check_grid_expansions": lambda a: check_grid_expansions(GRID, GRID.start, GRID.goal, a),
    "check_heuristic_admissible_on_grid": lambda a: check_heuristic_admissible_on_grid(
        GRID, GRID.goal, a, time_limit=LIMIT),
    "check_replan_cost": lambda a: check_replan_cost(SC.grid, AT, SC.goal, BLOCKED, a),
    "check_dstar_raise": lambda a: check_dstar_raise(SC, a),
    "check_roadmap_path": lambda a: check_roadmap_path(POLYS, (0, 2), (4, 2), a),
    "check_segment_test": lambda a: check_segment_test(a, time_limit=LIMIT),
}
CHECKERS = sorted(set(search_checkers.__all__) | set(trajectory_checkers.__all__))


def test_every_checker_is_in_the_garbage_test():
    assert set(ARGS) == set(CHECKERS)


@pytest.mark.parametrize("name", CHECKERS)
def test_every_checker_answers_garbage_with_feedback(name):
    call = ARGS[name]
    fb = call(None)
    assert fb.status == "not answered", fb
    for answer in GARBAGE:
        fb = call(answer)
        assert isinstance(fb, Feedback), (name, answer)
        assert fb.status in ("invalid", "wrong", "correct"), fb
        assert fb.status != "correct" or answer is True or answer is False, fb
        assert "could not be checked" not in fb.message, (name, fb)  # each case is read, not caught
        assert str(fb) and fb._repr_html_()
