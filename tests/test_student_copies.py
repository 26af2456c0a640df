"""Student copies: solutions gone, outputs gone, every copy runs and says "not answered yet", and
no copy shows a student the answer of their own variant before they answer.

Each copy is executed twice, as two students (``LECTUREKIT_STUDENT``), with widget state
saved.  An answer of student ADA's variant *leaks* when a form of it (a path, a set, a
row of the wavefront, a distinctive number) is in ada's outputs or widget state but not in
CONTROL's, whose variant has another answer: so the lecture's own worked examples, which
are the same for both, never count, and the answer's own variant data shows up only when
something on screen works it out.  Single node names and small whole numbers are too
common to search for; for those exercises the predict-mode tests show that no stepper
shows the next step (tests/test_predict_mode.py).
"""

import json
import math
import os
import pathlib
import re
import sys

import nbformat
import pytest
from jupyter_client.kernelspec import KernelSpecManager
from jupyter_client.manager import KernelManager
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError

from lecturekit.answers import answer_key
from lecturekit.errors import InvalidInputError
from lecturekit.student import BEGIN, END, make_student_copies, make_student_copy, strip_solutions

ROOT = pathlib.Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))


def test_strip_keeps_the_placeholder_and_indentation():
    src = ("answer = None\nif True:\n    ### BEGIN SOLUTION\n    answer = [1, 2]\n"
           "    ### END SOLUTION\nprint(1)")
    out, n = strip_solutions(src)
    assert n == 1
    assert out == "answer = None\nif True:\n    # YOUR CODE HERE\nprint(1)"


@pytest.mark.parametrize("src,msg", [
    (f"{BEGIN}\nx = 1", "never closed"),
    (f"x = 1\n{END}", "without a"),
    (f"{BEGIN}\n{BEGIN}\n{END}", "inside another"),
])
def test_malformed_markers_are_errors(src, msg):
    with pytest.raises(InvalidInputError, match=msg):
        strip_solutions(src)


def test_a_copy_has_no_solution_and_no_output(tmp_path):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# Exercise"),
                nbformat.v4.new_code_cell(f"answer = None\n{BEGIN}\nanswer = 'C'\n{END}"),
                nbformat.v4.new_code_cell("print(answer)")]
    nb.cells[2].outputs = [nbformat.v4.new_output("stream", text="C\n")]
    nb.cells[2].execution_count = 3
    nb.metadata["widgets"] = {"state": {}}
    src = tmp_path / "01_x.ipynb"
    nbformat.write(nb, src)
    copy = nbformat.read(make_student_copy(src, tmp_path / "student"), as_version=4)
    assert copy.cells[1].source == "answer = None\n# YOUR CODE HERE"
    assert copy.cells[2].outputs == [] and copy.cells[2].execution_count is None
    assert "widgets" not in copy.metadata


def _kernel_manager(tmp_path):
    """A kernel started from this test's own interpreter (what nbval's --nbval-current-env did)."""
    kernels = tmp_path / "kernels"
    (kernels / "python3").mkdir(parents=True, exist_ok=True)
    (kernels / "python3" / "kernel.json").write_text(json.dumps({
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "Python 3 (the test's interpreter)", "language": "python"}), encoding="utf-8")
    ksm = KernelSpecManager(kernel_dirs=[str(kernels)], ensure_native_kernel=False)
    return KernelManager(kernel_name="python3", kernel_spec_manager=ksm)


def _printed(cell):
    """Everything a code cell showed as text: streams, text/plain and text/html results."""
    text = []
    for out in cell.get("outputs", []):
        text.append(str(out.get("text", "")))
        data = out.get("data", {})
        text.append(str(data.get("text/plain", "")) + str(data.get("text/html", "")))
    return "".join(text)


STUDENT, CONTROL = "ada", "grace"


def _shown(nb) -> str:
    """Everything a notebook shows after a run: its cells' outputs and its widgets' state."""
    shown = [_printed(c) for c in nb.cells if c.cell_type == "code"]
    shown.append(json.dumps(nb.metadata.get("widgets", {}), ensure_ascii=False))
    return re.sub(r"[0-9a-f]{32}", "", "\n".join(shown))  # the widgets' model ids are random


@pytest.fixture(scope="module")
def student_copies(tmp_path_factory):
    copies = make_student_copies(NOTEBOOKS, tmp_path_factory.mktemp("student"))
    assert [c.name for c in copies] == [nb.name for nb in NOTEBOOKS]
    return {c.name: c for c in copies}


_RUNS = {}


def _run(copy, student, tmp_path):
    """Execute a student copy as ``student``: (the notebook, the first error or None)."""
    if (copy.name, student) not in _RUNS:
        nb = nbformat.read(copy, as_version=4)
        km = _kernel_manager(tmp_path)
        client = NotebookClient(nb, km=km, kernel_name="python3", timeout=300, allow_errors=False,
                                store_widget_state=True,
                                resources={"metadata": {"path": str(copy.parent)}})
        error = None
        saved = os.environ.get("LECTUREKIT_STUDENT")
        os.environ["LECTUREKIT_STUDENT"] = student  # the kernel inherits it
        try:
            client.execute()
        except CellExecutionError as exc:
            error = str(exc)
        finally:
            if saved is None:
                del os.environ["LECTUREKIT_STUDENT"]
            else:
                os.environ["LECTUREKIT_STUDENT"] = saved
        _RUNS[copy.name, student] = (nb, error)
    return _RUNS[copy.name, student]


@pytest.mark.skipif(not NOTEBOOKS, reason="no notebooks yet")
@pytest.mark.parametrize("name", [nb.name for nb in NOTEBOOKS])
def test_every_student_copy_runs_and_every_checker_says_not_answered(student_copies, name, tmp_path):
    """Each copy runs top to bottom without error (nbclient); every checker says "not answered yet"."""
    copy = student_copies[name]
    text = "\n".join(c.source for c in nbformat.read(copy, as_version=4).cells)
    assert BEGIN not in text and END not in text, name
    nb, error = _run(copy, STUDENT, tmp_path)
    if error is not None:
        pytest.fail(f"{name} (student copy, as {STUDENT}) stopped with an error:\n{error}")
    cells = [c for c in nb.cells if c.cell_type == "code"]
    exercises = sum("# YOUR CODE HERE" in c.source for c in cells)
    said = sum("not answered yet" in _printed(c) for c in cells)
    assert exercises == 0 or said >= exercises, (
        f"{name}: {exercises} exercises but {said} cells say 'not answered yet'")
    assert exercises > 0 or name.startswith("00_"), f"{name} has no exercise"


# ---------------------------------------------------------------------- what an answer looks like
def _flat(text: str) -> str:
    """Quotes, spaces and the arrows or commas between nodes taken out: a path reads A-C-D-F."""
    text = re.sub(r"&#x27;|&quot;|['\"\s]|\\n", "", text)
    return re.sub(r"→|->|–|—|,", "-", text)


def _numbers(x) -> list[str]:
    """The ways a distinctive number is printed (whole numbers under 10 are not distinctive)."""
    x = float(x)
    if not math.isfinite(x):
        return []
    if x == round(x):
        return [str(int(round(x)))] if abs(x) >= 10 else []
    forms = {f"{x:.{d}f}".rstrip("0") for d in (1, 2, 3, 4)}
    return sorted(f for f in forms if len(f.lstrip("-").replace(".", "")) >= 3)


def _is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _found_number(forms, text) -> bool:
    """A whole number as a token; a decimal also as the start of a longer one (7.07 in 7.0711)."""
    return any(re.search(rf"(?<![\w.]){re.escape(f)}" + (r"" if "." in f else r"(?!\w|\.\d)"), text)
               for f in forms)


def _looks(answer, text: str) -> list[str]:
    """The forms of ``answer`` that ``text`` shows (empty: none, or the answer is not searchable)."""
    flat = _flat(text)
    if isinstance(answer, (list, tuple)) and len(answer) >= 3 and all(isinstance(a, str) for a in answer):
        path = "-".join(answer)
        hit = re.search(rf"(?<![-\w]){re.escape(path)}(?![-\w])", flat)
        return [path] if hit else []
    if isinstance(answer, (set, frozenset)) and len(answer) >= 2:
        groups = re.findall(r"\{([^{}]*)\}", re.sub(r"['\"\s]|&#x27;", "", text))
        hits = [g for g in groups if set(g.split(",")) == {str(a) for a in answer}]
        return [f"{{{hits[0]}}}"] if hits else []
    if isinstance(answer, list) and answer and all(isinstance(r, list) for r in answer):  # a grid
        rows = [" ".join(str(v) for v in r) for r in answer if len(r) >= 4]
        spaced = re.sub(r"[\[\],]|\\n", " ", text)
        spaced = re.sub(r"\s+", " ", spaced)
        hits = [r for r in rows if re.search(rf"(?<![\d]){re.escape(r)}(?![\d])", spaced)]
        return hits if len(hits) >= 2 else []
    if _is_number(answer):
        forms = _numbers(answer)
        return forms if forms and _found_number(forms, text) else []
    if isinstance(answer, (list, tuple)) and all(_is_number(a) for a in answer):
        distinctive = [f for f in (_numbers(a) for a in answer) if f]
        hits = [f[0] for f in distinctive if _found_number(f, text)]
        return hits if hits and len(hits) >= min(2, len(distinctive)) else []
    return []


def _same(a, b) -> bool:
    try:
        return bool(a == b)
    except Exception:  # arrays and the like
        return False


@pytest.mark.skipif(not NOTEBOOKS, reason="no notebooks yet")
@pytest.mark.parametrize("name", [nb.name for nb in NOTEBOOKS])
def test_no_student_copy_shows_the_answer_of_its_variant(student_copies, name, tmp_path):
    number = name[:2]
    mine = {e.exercise.id: e.answer for e in answer_key(STUDENT) if e.exercise.id.startswith(number + ".")}
    theirs = {e.exercise.id: e.answer for e in answer_key(CONTROL) if e.exercise.id in mine}
    if not mine:
        pytest.skip(f"{name} has no exercise in the answer key")
    nb, error = _run(student_copies[name], STUDENT, tmp_path)
    other, other_error = _run(student_copies[name], CONTROL, tmp_path)
    assert error is None and other_error is None, f"{name}: a student copy stopped with an error"
    shown, control = _shown(nb), _shown(other)
    leaks = []
    for exercise, answer in mine.items():
        if callable(answer) or _same(answer, theirs[exercise]):
            continue
        seen = _looks(answer, shown)
        if seen and not _looks(answer, control):
            leaks.append(f"{exercise}: {STUDENT}'s answer {answer!r} is on screen as {seen}")
    assert not leaks, f"{name} (student copy):\n" + "\n".join(leaks)


def test_the_leak_search_finds_each_form_of_an_answer():
    assert _looks(["A", "C", "D", "F"], "path: ['A', 'C', 'D', 'F']") == ["A-C-D-F"]
    assert _looks(["A", "C", "D", "F"], "A → C → D → F") == ["A-C-D-F"]
    assert _looks(["A", "C", "D", "F"], "S-A-C-D-F-G") == []          # part of another path
    assert _looks({"A", "C"}, "overestimates {'C', 'A'}") == ["{C,A}"]
    assert _looks({"A", "C"}, "{'A', 'B', 'C'}") == []
    assert _looks(148, "A* expanded 148 cells") == ["148"]
    assert _looks(148, "1148 cells, 14.8 s") == []
    assert _looks(148, "IPY_MODEL_9fc148a2, x148") == []                # inside a name or an id
    assert _looks(7.07, "d = 7.071") and not _looks(7.07, "d = 17.07")
    assert _looks(5.0, "f = 5") == []                                  # too common to search for
    assert len(_looks((52.8125, 16.875, -4.5), "θ = 52.81°, θ̇ = 16.875°/s")) == 2
    assert _looks((52.8125, 16.875, -4.5), "θ = 52.81°") == []        # one of three is chance
    grid = [[9, 8, 7, 1, 5], [8, 7, 6, 5, 4], [1, 1, 5, 1, 3]]
    assert len(_looks(grid, "[[9 8 7 1 5]\n [8 7 6 5 4]\n [1 1 5 1 3]]")) == 3
    assert _looks(grid, "9 8 7 1 5") == []


@pytest.mark.skipif(not NOTEBOOKS, reason="no notebooks yet")
@pytest.mark.parametrize("name", [nb.name for nb in NOTEBOOKS])
def test_every_student_copy_works_on_the_students_own_variant(student_copies, name, tmp_path):
    """Each exercise shows the student which variant they have (its note, where the data has one),
    and two students' copies do not show the same thing: the leak test above means something."""
    number = name[:2]
    mine = {e.exercise.id: e for e in answer_key(STUDENT) if e.exercise.id.startswith(number + ".")}
    theirs = {e.exercise.id: e for e in answer_key(CONTROL) if e.exercise.id in mine}
    if not mine:
        pytest.skip(f"{name} has no exercise in the answer key")
    nb, error = _run(student_copies[name], STUDENT, tmp_path)
    other, _ = _run(student_copies[name], CONTROL, tmp_path)
    assert error is None, f"{name}: the student copy stopped with an error"
    shown = re.sub(r"\s+", " ", _shown(nb))
    missing = [f"{i}: '{e.data.note}'" for i, e in mine.items()
               if getattr(e.data, "note", None) and e.data.note != getattr(theirs[i].data, "note", None)
               and e.data.note not in shown]
    assert not missing, f"{name} (as {STUDENT}) never shows the variant of: " + "; ".join(missing)
    assert _shown(nb) != _shown(other), f"{name}: {STUDENT} and {CONTROL} see the same notebook"


def test_the_course_as_students_get_it(tmp_path):
    """``python -m lecturekit.student --course DIR``: student copies, the library without the
    answer key, the student environment and Binder; no tests, no solutions, no outputs."""
    import subprocess

    from lecturekit.student import make_course

    out = make_course(ROOT, tmp_path / "course")
    names = {p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file()}
    for must in ("README.md", "LICENSE", "pyproject.toml", "environment.txt", "binder/requirements.txt",
                 "notebooks/LICENSE.md", "lecturekit/__init__.py", "lecturekit/data/lecture_examples.json"):
        assert must in names, must
    assert {f"notebooks/{nb.name}" for nb in NOTEBOOKS} <= names
    assert "lecturekit/answers.py" not in names
    assert not any(n.startswith(("tests/", "benchmarks/", ".ci/")) or "__pycache__" in n for n in names)
    assert "nbgrader_config.py" not in names
    for nb in NOTEBOOKS:
        copy = nbformat.read(out / "notebooks" / nb.name, as_version=4)
        text = "\n".join(c.source for c in copy.cells)
        assert BEGIN not in text and "BEGIN HIDDEN TESTS" not in text, nb.name
        assert all(not c.get("outputs") for c in copy.cells if c.cell_type == "code"), nb.name
    where = "import lecturekit.exercises, lecturekit; print(lecturekit.__file__)"
    run = subprocess.run([sys.executable, "-c", where], cwd=out, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0 and str(out) in run.stdout, run.stderr
    with pytest.raises(InvalidInputError, match="inside"):
        make_course(ROOT, ROOT / "notebooks" / "course")
