"""Exercises an instructor can grade: one answer reader, per-student variants, an answer key, nbgrader.

- the variants differ between two students and are the same for one (in this
  process, in a fresh one with another hash seed);
- the answer key's answer passes each checker, for several students;
- the defects of issue 16, each with a test that failed before the fix;
- every checker accepts the same forms (the consistency test) and never
  calls the wrong *type* of answer correct;
- student copies as nbgrader makes them, and the mark-up helper;
- an nbgrader round trip (generate_assignment -> autograde) on a small
  notebook, in nbgrader's own virtual environment.
"""

import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import nbformat
import numpy as np
import pytest

from lecturekit import examples
from lecturekit.answers import EXERCISES, answer_key, format_answer
from lecturekit.errors import InvalidInputError
from lecturekit.exercises import Feedback, variant
from lecturekit.exercises import search as search_checkers
from lecturekit.exercises import trajectory as trajectory_checkers
from lecturekit.exercises.grids import check_grid_expansions, check_heuristic_admissible_on_grid
from lecturekit.exercises.leaks import reset_attempts
from lecturekit.exercises.reader import angle_key
from lecturekit.exercises.roadmap import check_segment_test
from lecturekit.exercises.search import check_admissible, check_boxed
from lecturekit.exercises.variants import ENVIRONMENT, Variant
from lecturekit.search import astar, dijkstra_table
from lecturekit.student import make_student_copy, mark_up

ROOT = Path(__file__).resolve().parents[1]
NO_ENV = {}  # variant(..., environ=NO_ENV): nothing read from this machine's environment
STUDENTS = ["ada", "grace", "s1234567"]


@pytest.fixture(autouse=True)
def _fresh_attempts():
    reset_attempts()
    yield
    reset_attempts()


@pytest.fixture(autouse=True)
def _no_student_in_the_environment(monkeypatch):
    for name in ENVIRONMENT:
        monkeypatch.delenv(name, raising=False)


def key_text(student) -> list[str]:
    return [f"{e.exercise.id} {e.note} {format_answer(e.answer)}" for e in answer_key(student)]


# ---------------------------------------------------------------------- variants
def test_two_students_get_different_numbers():
    a, b = answer_key("ada"), answer_key("grace")
    with_data = [(x, y) for x, y in zip(a, b) if not callable(x.answer)]  # not the student's own code
    differ = [x.exercise.id for x, y in with_data if format_answer(x.answer) != format_answer(y.answer)
              or x.note != y.note]
    assert len(differ) >= 2 * len(with_data) // 3, differ
    v, w = variant("ada"), variant("grace")
    assert v.cubic_move() != w.cubic_move()                                   # θ0, θf, tf
    assert v.dijkstra_graph().note != w.dijkstra_graph().note                 # a weight
    assert v.proposed_heuristic().heuristic != w.proposed_heuristic().heuristic  # heuristic values
    assert v.bracket_map().note != w.bracket_map().note                       # obstacles
    # over a few students every exercise with data varies (not those where the student writes a
    # function that is right for everybody: 08.1's crossing test, the write-it-yourself searches)
    keys = [answer_key(s) for s in ("ada", "grace", "bob", "carol", "dave")]
    for column in zip(*keys):
        if not callable(column[0].answer):
            seen = {(e.note, format_answer(e.answer)) for e in column}
            assert len(seen) >= 2, column[0].exercise.id


def test_a_student_gets_the_same_variant_every_time_and_everywhere():
    assert key_text("ada") == key_text("ada")
    assert variant("Ada ") == variant("ada")  # ids are stripped and case-folded
    out = []
    for seed in ("0", "12345"):
        env = {k: v for k, v in os.environ.items() if k not in ENVIRONMENT}
        env["PYTHONHASHSEED"] = seed
        run = subprocess.run([sys.executable, "-m", "lecturekit.answers", "--student", "ada",
                              "--exercise", "02.2", "--exercise", "07.2", "--exercise", "08.2"],
                             capture_output=True, text=True, env=env, cwd=ROOT, timeout=120)
        assert run.returncode == 0, run.stderr
        out.append(run.stdout)
    assert out[0] == out[1]
    assert "student 'ada'" in out[0] and "02.2" in out[0] and "07.2" in out[0]
    assert format_answer(answer_key("ada", ["07.2"])[0].answer) in out[0]


def test_the_student_id_comes_from_the_argument_then_the_environment(monkeypatch):
    assert variant().is_default and variant(environ=NO_ENV).is_default
    assert variant(environ={"JUPYTERHUB_USER": "grace"}) == variant("grace")
    assert variant(environ={"JUPYTERHUB_USER": "grace", "LECTUREKIT_STUDENT": "ada"}) == variant("ada")
    assert variant("bob", environ={"LECTUREKIT_STUDENT": "ada"}) == variant("bob")
    monkeypatch.setenv("JUPYTERHUB_USER", "grace")
    assert variant() == variant("grace")


def test_the_default_variant_is_the_notebooks_own_numbers():
    v = variant(environ=NO_ENV)
    ex = v.dijkstra_graph()
    assert ex.graph.cost("B", "D") == 1 and ex.note == "B-D costs 1 instead of 3"
    assert v.cubic_move() == (30, -15, 3) and v.via_points() == ([10, 40, 100, 90], [0, 1, 3, 4])
    assert v.astar_sg_graph().graph.cost("C", "G") == 7
    assert v.astar_an_graph().graph.cost("I", "J") == 5  # not the lecture's h(J): its answers were on screen
    # not notebook 05's own map, whose table shows the counts
    assert "wall in column 14, rows 3 to 11; S at (7, 2), G at (7, 22)" not in v.bracket_map().note
    assert v.empty_grid().grid.shape == (50, 50)
    # the lecture's own numbers stay in the worked examples
    assert examples.dijkstra_af().graph.cost("B", "D") == 3


@pytest.mark.parametrize("student", [None, *STUDENTS])
def test_the_answer_key_passes_every_checker(student):
    for entry in answer_key(student if student else Variant()):
        fb = entry.check()
        assert fb.correct, (student, entry.exercise.id, format_answer(entry.answer), fb)


def test_a_students_key_answers_do_not_pass_another_students_checks():
    """(A function the student writes is right for everybody: those exercises are left out.)"""
    mine, theirs = answer_key("ada"), answer_key("grace")
    data = [(m, t) for m, t in zip(mine, theirs) if not callable(m.answer)]
    passed = [m.exercise.id for m, t in data if t.check(m.answer).correct]
    assert len(passed) <= len(data) // 3, passed


def test_the_key_lists_every_exercise_of_every_notebook_and_no_other():
    import re

    headings = []
    for path in sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            if cell.cell_type == "markdown":
                headings += [f"{path.name[:2]}.{int(m.group(1))}"
                             for m in re.finditer(r"^#+\s*Exercise\s+(\d+)", cell.source, re.MULTILINE)]
    assert headings == [e.id for e in EXERCISES]


def test_the_keys_own_code_is_checked_like_a_students():
    from lecturekit.answers import key_best_first, key_bfs, key_cubic, key_dfs
    from lecturekit.exercises import check_cubic, check_search

    for fn, algorithm in ((key_bfs, "bfs"), (key_dfs, "dfs"), (key_best_first, "dijkstra"),
                          (key_best_first, "astar")):
        assert check_search(fn, algorithm).correct, (fn.__name__, algorithm)
    assert not check_search(key_bfs, "dijkstra").correct   # the right code for the wrong question fails
    assert check_cubic(key_cubic).correct


def test_the_answer_key_command_prints_every_exercise(capsys):
    from lecturekit.answers import main

    assert main(["--student", "ada"]) == 0
    text = capsys.readouterr().out
    assert all(ex.id in text for ex in EXERCISES)
    assert main(["--exercise", "99.9"]) == 2


# ---------------------------------------------------------------------- the defects of issue 16
def test_check_admissible_never_calls_a_bool_correct():
    g = examples.astar_sg().graph                    # exercises 03.3 and 08.3 ask for a list of nodes
    ga = examples.astar_an().graph                   # admissible: False used to be "correct"
    for graph, goal in ((g, "G"), (ga, "N")):
        for answer in (True, False, np.bool_(False)):
            fb = check_admissible(graph, goal, answer)
            assert not fb.correct and fb.status == "invalid", fb
            assert "which nodes" in fb.message


def test_check_boxed_gives_a_true_reason_in_row_c():
    g2 = examples.dijkstra_af().graph.copy()
    g2.set_cost("B", "D", 1)
    table = dijkstra_table(g2, "A", goal="F")        # row C: B 2 (carried), D 4 and E 5 (written)
    fb = check_boxed(table, "C", "E")
    assert fb.status == "wrong"
    assert "smallest of the values written in this row" not in fb.message   # E's 5 is not: D's 4 is
    assert "not even the smallest" in fb.message
    fb = check_boxed(table, "C", "D")                # D is the smallest written; carried B is smaller
    assert "carried down from the row above is smaller" in fb.message


def test_check_grid_expansions_one_off_gives_no_wrong_direction():
    grid = examples.dstar_grid().grid
    n = astar(grid, grid.start, grid.goal).expansions
    for answer in (n + 1, n - 1):
        fb = check_grid_expansions(grid, grid.start, grid.goal, answer)
        assert fb.status == "wrong"
        assert "count the start and the goal too" not in fb.message
        assert "too many" not in fb.message and "too few" not in fb.message  # no direction: no answer


def test_the_grid_heuristic_exercise_wants_a_function_not_a_name():
    ex = variant(environ=NO_ENV).bracket_map()
    for name in ("octile", "euclidean", "zero"):
        fb = check_heuristic_admissible_on_grid(ex.grid, ex.goal, name, better_than="euclidean",
                                                start=ex.start)
        assert fb.status == "invalid" and "not a function" in fb.message, fb


def test_check_segment_test_refuses_the_librarys_own_function():
    import functools

    import lecturekit.roadmap as roadmap
    from lecturekit.roadmap import orientation, segments_cross

    def calls_it(p, q, a, b):
        return segments_cross(p, q, a, b)

    def uses_orientation(p, q, a, b):
        o = orientation
        return o(a, b, p) * o(a, b, q) < 0 and o(p, q, a) * o(p, q, b) < 0

    def via_module(p, q, a, b):
        return roadmap.segments_cross(p, q, a, b)

    for fn in (segments_cross, roadmap.segments_cross, calls_it, uses_orientation, via_module,
               functools.partial(segments_cross)):
        fb = check_segment_test(fn)
        assert fb.status == "invalid" and "write your own" in fb.message, (fn, fb)
    assert check_segment_test(answer_key(None, ["08.1"])[0].answer).correct   # one of one's own passes


def _names_in(message, graph) -> set:
    import re

    words = set(re.findall(r"[A-Za-z]+\d*", message))
    return {n for n in graph.nodes if n in words}


def test_check_admissible_cannot_be_played_by_elimination():
    ex = variant(environ=NO_ENV).roadmap_heuristic()     # notebook 08: 14 nodes overestimate
    g, h = ex.graph, ex.heuristic
    over = set(answer_key(None, ["08.3"])[0].answer)
    assert len(over) > 3
    worked = next(n for n in g.nodes if n != "G")         # the fixed worked example (after 3 tries)
    # the old attack: list every node, drop the one the feedback names, repeat
    answer = [n for n in g.nodes if n != "G"]
    messages = []
    for _ in range(len(g)):
        fb = check_admissible(g, "G", answer, heuristic=h)
        if fb.correct:
            break
        messages.append(fb.message)
        named = _names_in(fb.message, g) - {worked}
        assert not named, fb.message                          # no node of the answer is named
        assert not any(ch.isdigit() for ch in fb.message.split("A worked example")[0]), fb.message
        answer = answer[1:]
    assert not fb.correct
    # singletons: member or not, the feedback is one of the same few sentences (it never tells them apart)
    by_membership = {True: set(), False: set()}
    for n in g.nodes:
        if n == "G":
            continue
        reset_attempts()                               # the same tries for each node
        for _ in range(4):
            by_membership[n in over].add(check_admissible(g, "G", [n], heuristic=h).message)
    assert by_membership[True] == by_membership[False]


def test_feedback_never_quotes_another_exercises_answer():
    ex = variant(environ=NO_ENV).bracket_map()
    count_05_1 = answer_key(None, ["05.1"])[0].answer      # A*'s expansions with Euclidean
    octile = answer_key(None, ["05.2"])[0].answer

    def euclid(cell):
        return math.dist(cell, ex.goal)

    for h in (euclid, lambda c: 0, octile):
        fb = check_heuristic_admissible_on_grid(ex.grid, ex.goal, h, better_than="euclidean",
                                                start=ex.start)
        assert str(count_05_1) not in fb.message, fb


# ---------------------------------------------------------------------- one reader: the consistency test
CHECKERS = sorted(set(search_checkers.__all__) | set(trajectory_checkers.__all__))
FIRST_USE = {}
for _ex in EXERCISES:
    FIRST_USE.setdefault(_ex.call.split("(")[0], _ex.id)
EXTRA = {"check_distance": "01.4"}


def _forms(answer) -> list:
    """Equivalent ways of writing ``answer`` that every checker must accept."""
    if callable(answer):
        return [answer]
    if isinstance(answer, (set, frozenset)):
        names = sorted(answer)
        return [names, tuple(names), set(names), np.array(names), [n.lower() for n in names],
                ", ".join(names) or "none"]
    if isinstance(answer, dict):
        return [answer, {k.lower(): v for k, v in answer.items()},
                {k: ("∞" if v == math.inf else str(v)) for k, v in answer.items()},
                list(answer.values()), np.array(list(answer.values()))]
    if isinstance(answer, list) and answer and isinstance(answer[0], list):   # a grid of numbers
        return [answer, np.array(answer), np.array(answer, dtype=float),
                [[str(x) for x in row] for row in answer]]
    if isinstance(answer, list) and answer and all(isinstance(x, str) for x in answer):   # node names
        return [answer, tuple(answer), np.array(answer), "-".join(answer), ", ".join(answer),
                " ".join(answer), " → ".join(answer), [x.lower() for x in answer], "-".join(answer).lower()]
    if isinstance(answer, str):                                                 # one node name
        return [answer, answer.lower(), np.str_(answer), f" {answer} "]
    if isinstance(answer, tuple) and len(answer) == 2 and isinstance(answer[0], tuple):   # (cell, k)
        cell, k = answer
        return [answer, [list(cell), k], (np.array(cell), np.float64(k)), (f"{cell}", str(k)),
                {"cell": cell, "k": k}, {"State": cell, "key": str(k)}]
    if isinstance(answer, (tuple, list)):                                       # a few numbers
        return [tuple(answer), list(answer), np.array(answer), [str(x) for x in answer],
                [np.float64(x) for x in answer]]
    value = float(answer)
    forms = [answer, value, np.float64(value), np.array(value), str(answer)]
    if value == math.inf:
        forms += ["inf", "∞", "math.inf", "Infinity"]
    elif value.is_integer():
        forms += [int(value), np.int64(int(value)), f"{int(value)}.0"]
    return forms


@pytest.mark.parametrize("name", CHECKERS)
def test_every_checker_reads_the_same_forms(name):
    exercise_id = EXTRA.get(name) or FIRST_USE[name]
    entry = answer_key(Variant(), [exercise_id])[0]
    for form in _forms(entry.answer):
        fb = entry.check(form)
        assert fb.correct, (name, exercise_id, form, fb)
    # the wrong type of answer is never correct, and it gets advice, never an exception
    for wrong_type in (True, False, np.bool_(True), "inf", b"AB", {1, 2, 3}, 3 + 4j, None):
        fb = entry.check(wrong_type) if wrong_type is not None else entry.exercise.check(entry.data, None)
        assert isinstance(fb, Feedback) and not fb.correct, (name, wrong_type, fb)
        if wrong_type is None:
            assert fb.status == "not answered"


@pytest.mark.parametrize("exercise_id", ["00.1", "01.1", "02.3", "04.3", "08.2"])
def test_a_string_without_separators_is_one_name(exercise_id):
    entry = answer_key(Variant(), [exercise_id])[0]
    glued = "".join(entry.answer)
    fb = entry.check(glued)
    assert fb.status == "invalid" and "separate them" in fb.message, fb
    fb = entry.check("inf")
    assert fb.status == "invalid" and "'inf'" in fb.message and "is not a node" in fb.message, fb


def test_angle_keys_by_name_or_symbol():
    for key in ("theta_dot", "thetadot", "θ̇", "θ\u0307", "θ˙", "θ'", "Theta dot", "omega", "velocity"):
        assert angle_key(key) == "thetadot", key
    for key in ("theta_ddot", "θ̈", "θ''", "theta dot dot", "alpha", "acceleration"):
        assert angle_key(key) == "thetaddot", key
    assert angle_key("θ") == angle_key("THETA") == "theta"
    entry = answer_key(Variant(), ["07.1"])[0]
    th, thd, thdd = entry.answer
    for keys in (("theta", "theta_dot", "theta_ddot"), ("θ", "θ̇", "θ̈"), ("θ", "θ˙", "θ¨"),
                 ("angle", "velocity", "acceleration")):
        assert entry.check(dict(zip(keys, (th, thd, thdd)))).correct, keys


def test_huge_and_non_finite_numbers_are_feedback_not_exceptions():
    for exercise_id in ("03.1", "05.1", "06.1", "07.2"):
        entry = answer_key(Variant(), [exercise_id])[0]
        for bad in (10**400, -10**400, math.nan, "1e400", "nan", [10**400] * 4, -math.inf):
            fb = entry.check(bad)
            assert isinstance(fb, Feedback) and not fb.correct and "could not be checked" not in fb.message


# ---------------------------------------------------------------------- grading: Feedback
def test_a_feedback_can_be_asserted():
    entry = answer_key(Variant(), ["02.1"])[0]
    right, wrong, missing = entry.check(), entry.check("A"), entry.exercise.check(entry.data, None)
    assert right.assert_correct() is right and right.score == 1.0 and bool(right)
    for fb in (wrong, missing):
        assert not fb and fb.score == 0.0
        with pytest.raises(AssertionError) as err:
            fb.assert_correct()
        assert fb.message in str(err.value)


# ---------------------------------------------------------------------- student copies and mark-up
def _exercise_notebook():
    """A small instructor notebook: three exercises on lecturekit, each checked in a grading cell."""
    cell, md = nbformat.v4.new_code_cell, nbformat.v4.new_markdown_cell
    check = ("feedback = {call}\n### BEGIN HIDDEN TESTS\nfeedback.assert_correct()\n"
             "### END HIDDEN TESTS\nfeedback")
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.cells = [
        md("# A small assignment\n\nEach student gets their own numbers."),
        cell("from lecturekit.exercises import variant\n"
             "from lecturekit.exercises.search import check_boxed, check_path\n"
             "from lecturekit.exercises.trajectory import check_cubic_coefficients\n"
             "from lecturekit.search import dijkstra_table\n\n"
             "v = variant()\nex = v.dijkstra_graph()\nt2 = dijkstra_table(ex.graph, ex.start, goal=ex.goal)\n"
             "move = v.cubic_move()\nprint(ex.note, move)"),
        md("### Exercise 1: which value is boxed?\n\nWhich node is boxed in row `ex.boxed_row`?"),
        cell("answer = None\n### BEGIN SOLUTION\n"
             "answer = next(r for r in t2.rows if r.expanded == ex.boxed_row).boxed\n### END SOLUTION"),
        cell(check.format(call="check_boxed(t2, ex.boxed_row, answer)")),
        md("### Exercise 2: the path"),
        cell("answer = None\n### BEGIN SOLUTION\nanswer = t2.result.path\n### END SOLUTION"),
        cell(check.format(call="check_path(t2.result, answer)")),
        md("### Exercise 3: the cubic's coefficients"),
        cell("answer = None\n### BEGIN SOLUTION\ntheta0, thetaf, tf = move\nd = thetaf - theta0\n"
             "answer = (theta0, 0, 3 * d / tf**2, -2 * d / tf**3)\n### END SOLUTION"),
        cell("# TEST 2 points\n" + check.format(call="check_cubic_coefficients(*move, answer)")),
    ]
    return nb


def test_mark_up_adds_nbgrader_metadata_from_markers():
    nb = mark_up(_exercise_notebook(), auto=True)
    meta = [c.metadata.get("nbgrader") for c in nb.cells]
    assert meta[0] is None and meta[1] is None
    assert meta[2]["locked"] and meta[2]["grade_id"] == "ex1-text" and not meta[2]["grade"]
    assert meta[3]["solution"] and meta[3]["grade_id"] == "ex1-answer" and not meta[3]["locked"]
    assert meta[4]["grade"] and meta[4]["points"] == 1 and meta[4]["grade_id"] == "ex1-test"
    assert meta[10]["points"] == 2 and meta[10]["grade_id"] == "ex3-test"
    assert len({m["grade_id"] for m in meta if m}) == sum(1 for m in meta if m)
    again = mark_up(nbformat.from_dict(json.loads(json.dumps(nb))), auto=True)   # idempotent
    assert [c.metadata.get("nbgrader") for c in again.cells] == meta
    # markers without auto: a tag, a first line
    plain = _exercise_notebook()
    plain.cells[2].metadata["tags"] = ["readonly"]
    plain.cells[7].metadata["tags"] = ["points-3"]
    plain = mark_up(plain)
    assert plain.cells[2].metadata.nbgrader["locked"] and plain.cells[7].metadata.nbgrader["points"] == 3
    assert plain.cells[4].metadata.nbgrader["grade"]          # a hidden-tests region makes a test cell


def test_mark_up_refuses_a_test_cell_that_cannot_fail():
    nb = _exercise_notebook()
    nb.cells[4].source = "check_boxed(t2, ex.boxed_row, answer)"
    nb.cells[4].metadata["tags"] = ["test"]
    with pytest.raises(InvalidInputError, match="cannot fail"):
        mark_up(nb)


def test_a_student_copy_is_what_nbgrader_releases(tmp_path):
    src = tmp_path / "ex.ipynb"
    nbformat.write(mark_up(_exercise_notebook(), auto=True), src)
    copy = nbformat.read(make_student_copy(src, tmp_path / "student"), as_version=4)
    assert copy.cells[3].source == "answer = None\n# YOUR CODE HERE"
    assert copy.cells[4].source == "feedback = check_boxed(t2, ex.boxed_row, answer)\nfeedback"
    assert "assert_correct" not in json.dumps(copy)
    assert copy.cells[3].metadata.deletable is False and "editable" not in copy.cells[3].metadata
    assert copy.cells[4].metadata.editable is False and copy.cells[2].metadata.editable is False
    # a solution cell without a region is replaced as a whole
    nb = _exercise_notebook()
    nb.cells[5].metadata["nbgrader"] = {"solution": True, "grade": False, "locked": False,
                                        "grade_id": "ex2-text", "schema_version": 3}
    nbformat.write(nb, src)
    assert nbformat.read(make_student_copy(src, tmp_path / "s2"), as_version=4).cells[5].source == \
        "YOUR ANSWER HERE"


# ---------------------------------------------------------------------- the nbgrader round trip
NBGRADER = "nbgrader==0.9.6"


def _nbgrader_venv() -> Path:
    """nbgrader's own environment (never the test environment), made once and cached."""
    venv = Path(os.environ.get("LECTUREKIT_NBGRADER_VENV")
                or Path(tempfile.gettempdir()) / "lecturekit-venv-nbgrader")
    nbgrader = venv / "bin" / "nbgrader"
    if nbgrader.exists():
        return venv
    if os.environ.get("LECTUREKIT_NO_NETWORK"):
        pytest.skip("LECTUREKIT_NO_NETWORK is set: nbgrader cannot be installed")
    try:
        subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, capture_output=True,
                       timeout=300)
        run = subprocess.run([str(venv / "bin" / "pip"), "install", "-q", NBGRADER],
                             capture_output=True, text=True, timeout=900)
    except (subprocess.SubprocessError, OSError) as exc:
        shutil.rmtree(venv, ignore_errors=True)
        pytest.skip(f"could not make nbgrader's virtual environment ({exc}); offline?")
    if run.returncode != 0 or not nbgrader.exists():
        shutil.rmtree(venv, ignore_errors=True)
        pytest.skip(f"pip could not install {NBGRADER} (offline, or no package index reachable): "
                    f"{run.stderr.strip().splitlines()[-1:] or run.stdout[-300:]}")
    return venv


def _scores(gradebook: Path, assignment: str) -> dict:
    """Each student's score, as nbgrader's ``Gradebook.find_submission(a, s).score`` adds it up.

    Read with sqlite3 from nbgrader 0.9's tables (a grade's score is its manual
    score if given, else its auto score, plus any extra credit), so that no
    third nbgrader process has to start.
    """
    import sqlite3

    query = """
        SELECT sa.student_id, SUM(CASE
            WHEN g.manual_score IS NOT NULL THEN g.manual_score + COALESCE(g.extra_credit, 0)
            WHEN g.auto_score IS NOT NULL THEN g.auto_score + COALESCE(g.extra_credit, 0)
            ELSE 0 END)
        FROM submitted_assignment sa
        JOIN assignment a ON a.id = sa.assignment_id
        JOIN submitted_notebook sn ON sn.assignment_id = sa.id
        JOIN grade g ON g.notebook_id = sn.id
        WHERE a.name = ? GROUP BY sa.student_id"""
    with sqlite3.connect(gradebook) as db:
        return {student: score for student, score in db.execute(query, (assignment,))}


def _nbgrader(venv: Path, course: Path, *args, env) -> subprocess.CompletedProcess:
    run = subprocess.run([str(venv / "bin" / "nbgrader"), *args], cwd=course, env=env,
                         capture_output=True, text=True, timeout=900)
    assert run.returncode == 0, f"nbgrader {' '.join(args)} failed:\n{run.stdout}\n{run.stderr}"
    return run


def _submit(release: Path, course: Path, student: str, answers: dict) -> None:
    """Copy the released notebook to submitted/<student>/, with ``answers`` {cell index: source}."""
    nb = nbformat.read(release, as_version=4)
    for index, source in answers.items():
        nb.cells[index].source = source
    target = course / "submitted" / student / "ex" / "ex.ipynb"
    target.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, target)


def _grading_env(tmp_path: Path, venv: Path) -> dict:
    """The environment nbgrader runs in: its own venv on PATH, this test's interpreter as the kernel."""
    # the kernel nbgrader starts is this test's interpreter (lecturekit installed); nbgrader stays apart
    kernels = tmp_path / "jupyter" / "kernels" / "python3"
    kernels.mkdir(parents=True)
    (kernels / "kernel.json").write_text(json.dumps({
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "Python 3 (lecturekit)", "language": "python"}))
    # rfc3987_syntax compiles a grammar when imported (through nbformat -> jsonschema), 1.5 to 10 s
    # in every nbgrader process; jsonschema uses it only for "iri" formats, which nbgrader never
    # checks, and skips it when it cannot be imported: a stub that cannot be imported saves that time
    stubs = tmp_path / "stubs"
    stubs.mkdir()
    (stubs / "rfc3987_syntax.py").write_text('raise ImportError("not needed to grade")\n')
    env = {k: v for k, v in os.environ.items() if k not in ENVIRONMENT}
    env.update(PATH=f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}",   # nbgrader runs alembic by name
               PYTHONPATH=str(stubs),
               JUPYTER_PATH=str(tmp_path / "jupyter"), JUPYTER_CONFIG_DIR=str(tmp_path / "config"),
               JUPYTER_DATA_DIR=str(tmp_path / "data"), JUPYTER_RUNTIME_DIR=str(tmp_path / "runtime"))
    return env


def test_nbgrader_generate_assignment_and_autograde_score_full_zero_and_partial(tmp_path):
    venv = _nbgrader_venv()
    course = tmp_path / "course"
    (course / "source" / "ex").mkdir(parents=True)
    shutil.copy(ROOT / "nbgrader_config.py", course / "nbgrader_config.py")
    source = mark_up(_exercise_notebook(), auto=True)
    nbformat.write(source, course / "source" / "ex" / "ex.ipynb")

    env = _grading_env(tmp_path, venv)

    _nbgrader(venv, course, "generate_assignment", "ex", "--force", env=env)
    release = course / "release" / "ex" / "ex.ipynb"
    released = nbformat.read(release, as_version=4)
    ours = nbformat.read(make_student_copy(course / "source" / "ex" / "ex.ipynb", tmp_path / "copy"),
                         as_version=4)
    assert [c.source for c in released.cells] == [c.source for c in ours.cells]   # the same student copy
    for theirs, mine in zip(released.cells, ours.cells):
        for key in ("deletable", "editable"):
            assert theirs.metadata.get(key) == mine.metadata.get(key), (key, theirs.source[:40])
        if "nbgrader" in mine.metadata:
            for key in ("grade", "solution", "locked", "grade_id", "points"):
                assert theirs.metadata.nbgrader.get(key) == mine.metadata.nbgrader.get(key), key

    solutions = {i: c.source for i, c in enumerate(source.cells) if "BEGIN SOLUTION" in c.source}
    key = {e.exercise.id: e.answer for e in answer_key("carol", ["02.1", "02.3"])}
    _submit(release, course, "alice", solutions)                                  # the solutions
    _submit(release, course, "bob", {})                                           # the empty copy
    _submit(release, course, "carol", {                                           # typical answers
        3: f"answer = {key['02.1']!r}",                                           # right (1 point)
        6: f"answer = {list(reversed(key['02.3']))!r}",                           # goal to start
        9: "theta0, thetaf, tf = move\nd = thetaf - theta0\n"
           "answer = (theta0, 0, 3 * d / tf**2, -2 * d / tf**2)"})                # a3 with tf²
    alice_key = {e.exercise.id: e.answer for e in answer_key("alice", ["02.1", "02.3", "07.2"])}
    _submit(release, course, "dave", {                                            # alice's numbers, typed
        3: f"answer = {alice_key['02.1']!r}", 6: f"answer = {alice_key['02.3']!r}",
        9: f"answer = {alice_key['07.2']!r}"})
    dave = {e.exercise.id: e for e in answer_key("dave", ["02.1", "02.3", "07.2"])}
    dave_expected = sum(points for exercise_id, points in (("02.1", 1), ("02.3", 1), ("07.2", 2))
                        if dave[exercise_id].check(alice_key[exercise_id]).correct)

    _nbgrader(venv, course, "autograde", "ex", "--force", env=env)
    scores = _scores(course / "gradebook.db", "ex")
    assert scores == {"alice": 4, "bob": 0, "carol": 1, "dave": dave_expected}, scores
    assert dave_expected < 4


def test_nbgrader_grades_a_course_notebook_as_shipped(tmp_path):
    """The round trip on notebook 02 itself, with the metadata it is committed with: the solutions
    score full marks, the released copy zero, and a copy with two exercises solved (one of them the
    student's own Dijkstra) exactly those exercises' points, each graded on the student's variant."""
    venv = _nbgrader_venv()
    shipped = ROOT / "notebooks" / "02_dijkstra_table_method.ipynb"
    course = tmp_path / "course"
    (course / "source" / "w2").mkdir(parents=True)
    shutil.copy(ROOT / "nbgrader_config.py", course / "nbgrader_config.py")
    shutil.copy(shipped, course / "source" / "w2" / "w2.ipynb")
    source = nbformat.read(shipped, as_version=4)
    grading = {i: c.metadata["nbgrader"] for i, c in enumerate(source.cells) if "nbgrader" in c.metadata}
    tests = {m["grade_id"]: m["points"] for m in grading.values() if m.get("grade")}
    answers = {m["grade_id"]: i for i, m in grading.items() if m.get("solution")}
    assert len(tests) >= 4 and all(g.replace("-test", "-answer") in answers for g in tests), tests

    env = _grading_env(tmp_path, venv)
    _nbgrader(venv, course, "generate_assignment", "w2", "--force", env=env)
    release = course / "release" / "w2" / "w2.ipynb"

    def submit(student, solved):
        nb = nbformat.read(release, as_version=4)
        for grade_id in solved:
            nb.cells[answers[grade_id]].source = source.cells[answers[grade_id]].source
        target = course / "submitted" / student / "w2" / "w2.ipynb"
        target.parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(nb, target)

    submit("alice", list(answers))                    # every solution: full marks
    submit("bob", [])                                 # the released copy: zero
    submit("carol", ["ex1-answer", "ex4-answer"])     # two of them, on carol's own variant
    _nbgrader(venv, course, "autograde", "w2", "--force", env=env)
    scores = _scores(course / "gradebook.db", "w2")
    assert scores == {"alice": sum(tests.values()), "bob": 0,
                      "carol": tests["ex1-test"] + tests["ex4-test"]}, (scores, tests)
