"""Student copies of the notebooks, the way nbgrader makes them; and nbgrader mark-up from simple markers.

Student copies (no nbgrader needed)
-----------------------------------
The instructor notebooks mark solutions with nbgrader's markers::

    answer = None
    ### BEGIN SOLUTION
    answer = ["A", "C", "B"]
    ### END SOLUTION

A student copy keeps everything but the lines from ``### BEGIN SOLUTION`` to
``### END SOLUTION``, which become ``# YOUR CODE HERE`` (Markdown: ``YOUR
ANSWER HERE``), indented like the marker.  Because the answer starts as
``None`` the copy runs top to bottom without error and each checker says "not
answered yet".  It also does what the rest of nbgrader's ``generate_assignment``
does with the repository's ``nbgrader_config.py``, so the two give the same
student copy (a test runs both on one notebook and compares them):

* ``### BEGIN HIDDEN TESTS`` ... ``### END HIDDEN TESTS`` regions are removed
  (nbgrader puts them back when it autogrades);
* a cell with nbgrader metadata ``solution: true`` and no marked region is
  replaced as a whole by the stub; ``### BEGIN MARK SCHEME`` regions of task
  cells are removed;
* solution cells become undeletable, grade (test) cells and read-only cells
  undeletable and uneditable (nbgrader's ``LockCells``);
* outputs, execution counts and saved widget state are cleared, so no answer
  survives in an output either.

Marking notebooks up for nbgrader
---------------------------------
:func:`mark_up` adds nbgrader's cell metadata from markers a notebook author
can type (a cell tag, or a comment on the cell's first line):

================================  ===========================================================
marker                            the cell becomes
================================  ===========================================================
a ``### BEGIN SOLUTION`` region,  a solution cell (autograded answer): ``solution: true``
or the tag ``solution``
first line ``# TEST``,            an autograded test cell with 1 point (``grade: true``,
``# TEST 2 points``, the tag      ``points``, ``locked``); a ``### BEGIN HIDDEN TESTS``
``test`` (``points-2`` for 2),    region makes a test cell too.  It must raise on a wrong
or a hidden-tests region          answer (``feedback.assert_correct()``), or it scores 1/1
first line ``# READONLY``         a read-only cell (``locked: true``)
(Markdown ``<!-- READONLY -->``),
or the tag ``readonly``
================================  ===========================================================

``auto=True`` also marks, without markers, the usual exercise pattern: the
code cell right after a solution cell that calls a ``check_...`` function is
a 1-point test cell, and a Markdown cell whose heading names an exercise
(``### Exercise 2 · ...``) is read-only.  Grade ids come from the exercise
number of the nearest heading above (``ex2-answer``, ``ex2-test``,
``ex2-text``), else from the cell's position; existing nbgrader metadata is
kept.  A test cell that cannot fail (no ``assert`` in it) is an error.

A grading check cell looks like this (the hidden lines are not in the student
copy, so it runs through there; the autograder runs them)::

    feedback = check_boxed(t2, ex.boxed_row, answer)
    ### BEGIN HIDDEN TESTS
    feedback.assert_correct()
    ### END HIDDEN TESTS
    feedback

Usage (from the repository root)::

    python -m lecturekit.student                  # notebooks/*.ipynb -> student/
    python -m lecturekit.student notebooks/03_astar_s_to_g.ipynb --out handout/
    python -m lecturekit.student --mark-up --auto notebooks/0*.ipynb   # add nbgrader metadata in place
    python -m lecturekit.student --course ../course   # the whole course as students get it

The course as students get it
-----------------------------
:func:`make_course` (``--course DIR``) writes what a student repository or
branch holds, for Binder and nbgitpuller links that must not open the
instructor notebooks: the student copies in ``notebooks/`` (with the
content licence), the library without the answer key
(``lecturekit/answers.py`` stays behind), the student environment
(``environment.txt``, ``constraints.txt``, ``binder/``), ``pyproject.toml``,
``LICENSE`` and a short README for students.  No tests, no benchmarks, no
``nbgrader_config.py``.
"""

from __future__ import annotations

import argparse
import pathlib
import re
import sys

import nbformat

from lecturekit.errors import InvalidInputError

__all__ = ["strip_solutions", "strip_region", "make_student_copy", "make_student_copies", "make_course",
           "mark_up", "mark_up_file", "main", "BEGIN", "END", "BEGIN_HIDDEN", "END_HIDDEN", "CODE_STUB",
           "TEXT_STUB"]

BEGIN = "### BEGIN SOLUTION"
END = "### END SOLUTION"
BEGIN_HIDDEN = "### BEGIN HIDDEN TESTS"
END_HIDDEN = "### END HIDDEN TESTS"
BEGIN_MARK_SCHEME = "### BEGIN MARK SCHEME"
END_MARK_SCHEME = "### END MARK SCHEME"
#: What a solution region becomes (the same as nbgrader_config.py's ``ClearSolutions`` stubs).
CODE_STUB = "# YOUR CODE HERE"
TEXT_STUB = "YOUR ANSWER HERE"
SCHEMA_VERSION = 3


def strip_region(source: str, begin: str, end: str, stub: str | None = None) -> tuple[str, int]:
    """Replace each region from a line containing ``begin`` to one containing ``end`` by ``stub``.

    As nbgrader does: a line that *contains* the marker starts or ends a
    region; the stub's lines are indented like the ``begin`` line; ``stub``
    None removes the region.  Returns the new source and how many regions
    were found.
    """
    out: list[str] = []
    inside = False
    regions = 0
    for number, line in enumerate(source.split("\n"), start=1):
        if begin in line:
            if inside:
                raise InvalidInputError(f"line {number}: '{begin}' inside another region; close it "
                                        f"with '{end}'")
            inside = True
            regions += 1
            if stub is not None:
                indent = re.match(r"\s*", line).group(0)
                out.extend(indent + s for s in stub.split("\n"))
        elif end in line:
            if not inside:
                raise InvalidInputError(f"line {number}: '{end}' without a '{begin}' before it")
            inside = False
        elif not inside:
            out.append(line)
    if inside:
        raise InvalidInputError(f"a '{begin}' region is never closed; add a line '{end}'")
    return "\n".join(out), regions


def strip_solutions(source: str, stub: str = CODE_STUB) -> tuple[str, int]:
    """Replace each solution region of one cell's source by ``stub``.

    Returns the new source and how many regions were removed.

    >>> strip_solutions("answer = None\\n### BEGIN SOLUTION\\nanswer = 5\\n### END SOLUTION")
    ('answer = None\\n# YOUR CODE HERE', 1)
    """
    return strip_region(source, BEGIN, END, stub)


def _grading(cell) -> dict:
    return cell.get("metadata", {}).get("nbgrader", {}) or {}


def _student_cell(cell) -> None:
    """Turn one instructor cell into the student's, in place (solutions, hidden tests, locks, outputs)."""
    meta = _grading(cell)
    code = cell.cell_type == "code"
    cell.source, regions = strip_solutions(cell.source, CODE_STUB if code else TEXT_STUB)
    if meta.get("solution") and not regions:
        cell.source = CODE_STUB if code else TEXT_STUB
    cell.source, _ = strip_region(cell.source, BEGIN_HIDDEN, END_HIDDEN)
    if meta.get("task"):
        cell.source, _ = strip_region(cell.source, BEGIN_MARK_SCHEME, END_MARK_SCHEME)
    if meta.get("solution"):
        cell.metadata["deletable"] = False
    elif meta.get("grade") or meta.get("locked"):
        cell.metadata["deletable"] = False
        cell.metadata["editable"] = False
    if code:
        cell.outputs = []
        cell.execution_count = None
        for key in ("collapsed", "scrolled"):
            cell.metadata.pop(key, None)


def make_student_copy(path, out_dir) -> pathlib.Path:
    """Write the student copy of one notebook into ``out_dir``; return its path."""
    path = pathlib.Path(path)
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        try:
            _student_cell(cell)
        except InvalidInputError as err:
            raise InvalidInputError(f"{path.name}: {err}") from None
    nb.metadata.pop("widgets", None)
    nb.metadata.pop("celltoolbar", None)
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    target = out_dir / path.name
    nbformat.write(nb, target)
    return target


def make_student_copies(paths, out_dir) -> list[pathlib.Path]:
    """Student copies of several notebooks (solutions and outputs cleared)."""
    return [make_student_copy(p, out_dir) for p in paths]


# ---------------------------------------------------------------------- the course as students get it
#: What a student tree takes from the repository as it is (the notebooks are made, not copied).
COURSE_FILES = ("pyproject.toml", "environment.txt", "constraints.txt", "LICENSE",
                "binder/requirements.txt", "notebooks/LICENSE.md")
#: Left out of the student tree's lecturekit/: the answer key.
NOT_FOR_STUDENTS = ("answers.py",)

STUDENT_README = """# {title}: the course notebooks

Your copies of the course notebooks: every exercise is open, and each checker
tells you what is right or wrong when you answer (it never gives the answer).

Work through `notebooks/` in order, starting with `00_start_here.ipynb`.

On your own computer (Python 3.10 to 3.13), from this folder:

```bash
python3 -m venv .venv && .venv/bin/pip install -r environment.txt && .venv/bin/jupyter lab notebooks/
```

(On Windows: `py -m venv .venv`, then `.venv\\Scripts\\python -m pip install -r environment.txt`
and `.venv\\Scripts\\python -m jupyter lab notebooks`.)

The code is under the MIT licence (`LICENSE`), the notebooks' text and exercises under
CC BY 4.0 (`notebooks/LICENSE.md`).
"""


def make_course(root, out_dir) -> pathlib.Path:
    """Write the course as students get it into ``out_dir`` (see the module's notes); return it.

    ``root`` is the repository (the folder with ``notebooks/`` and ``lecturekit/``).
    ``out_dir`` must not be inside ``root``'s ``notebooks/`` or ``lecturekit/``.
    """
    import shutil

    root, out = pathlib.Path(root).resolve(), pathlib.Path(out_dir).resolve()
    notebooks = sorted((root / "notebooks").glob("[0-9][0-9]_*.ipynb"))
    if not notebooks or not (root / "lecturekit").is_dir():
        raise InvalidInputError(f"make_course: {root} has no notebooks/NN_*.ipynb or lecturekit/; "
                                "pass the repository's root folder")
    for inside in ("notebooks", "lecturekit"):
        if out == root / inside or (root / inside) in out.parents:
            raise InvalidInputError(f"make_course: {out} is inside {root / inside}; "
                                    "write the course somewhere else (e.g. ../course)")
    make_student_copies(notebooks, out / "notebooks")
    for name in COURSE_FILES:
        if (root / name).exists():
            (out / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(root / name, out / name)
    if (out / "lecturekit").exists():
        shutil.rmtree(out / "lecturekit")
    shutil.copytree(root / "lecturekit", out / "lecturekit",
                    ignore=shutil.ignore_patterns("__pycache__", "*.pyc", *NOT_FOR_STUDENTS))
    (out / "README.md").write_text(STUDENT_README.format(title="lecturekit"), encoding="utf-8")
    return out


# ---------------------------------------------------------------------- nbgrader mark-up
_TEST_LINE = re.compile(r"^\s*#\s*TEST\b(?:\D*?(\d+(?:\.\d+)?)\s*points?)?", re.IGNORECASE)
_READONLY_LINE = re.compile(r"^\s*(?:#\s*READONLY\b|<!--\s*READONLY\s*-->)", re.IGNORECASE)
_EXERCISE = re.compile(r"^\s*#+\s*Exercise\s+(\d+)", re.IGNORECASE | re.MULTILINE)
_POINTS_TAG = re.compile(r"^points[-_:=]?(\d+(?:\.\d+)?)$")


def _first_line(cell) -> str:
    return cell.source.split("\n", 1)[0] if cell.source else ""


def _tags(cell) -> set:
    return set(cell.get("metadata", {}).get("tags", []) or [])


def _role(cell, previous, auto: bool) -> tuple[str | None, float]:
    """``(role, points)``: role "solution", "test", "readonly" or None."""
    tags = _tags(cell)
    source = cell.source or ""
    points = next((float(m.group(1)) for t in tags if (m := _POINTS_TAG.match(t))), None)
    test_line = _TEST_LINE.match(_first_line(cell)) if cell.cell_type == "code" else None
    if BEGIN in source or "solution" in tags:
        return "solution", 0
    if test_line or "test" in tags or points is not None or BEGIN_HIDDEN in source:
        if test_line and test_line.group(1):
            points = float(test_line.group(1))
        return "test", points if points is not None else 1.0
    if _READONLY_LINE.match(_first_line(cell)) or "readonly" in tags:
        return "readonly", 0
    if auto:
        if cell.cell_type == "code" and previous == "solution" and re.search(r"\bcheck_\w+\(", source):
            return "test", 1.0
        if cell.cell_type == "markdown" and _EXERCISE.search(source):
            return "readonly", 0
    return None, 0


def _points(value: float):
    return int(value) if float(value).is_integer() else value


def mark_up(nb, *, auto: bool = False):
    """Add nbgrader cell metadata to ``nb`` (a notebook node) from the markers; return ``nb``.

    See the module's docstring for the markers.  Cells that already carry
    nbgrader metadata keep it.  Raises :class:`~lecturekit.errors.InvalidInputError`
    for a test cell with no ``assert`` (it could never score zero) or two
    cells given the same grade id.
    """
    exercise, previous, used = None, None, set()
    for index, cell in enumerate(nb.cells):
        if cell.cell_type == "markdown" and (m := _EXERCISE.search(cell.source or "")):
            exercise = m.group(1)
        if _grading(cell):
            role = ("solution" if _grading(cell).get("solution") else
                    "test" if _grading(cell).get("grade") else "readonly")
            used.add(_grading(cell).get("grade_id"))
            previous = role
            continue
        role, points = _role(cell, previous, auto)
        previous = role
        if role is None:
            continue
        suffix = {"solution": "answer", "test": "test", "readonly": "text"}[role]
        grade_id = f"ex{exercise}-{suffix}" if exercise else f"cell-{index}"
        while grade_id in used:
            grade_id = f"{grade_id}-{index}"
        used.add(grade_id)
        if role == "test" and "assert" not in cell.source:
            raise InvalidInputError(
                f"cell {index} ({grade_id}) is a test cell but cannot fail: nbgrader gives its points "
                "unless it raises; add a hidden test, e.g. feedback.assert_correct() between "
                f"'{BEGIN_HIDDEN}' and '{END_HIDDEN}'")
        meta = {"grade": role == "test", "grade_id": grade_id, "locked": role != "solution",
                "schema_version": SCHEMA_VERSION, "solution": role == "solution", "task": False}
        if role == "test":
            meta["points"] = _points(points)
        cell.metadata["nbgrader"] = meta
    return nb


def mark_up_file(path, out=None, *, auto: bool = False) -> pathlib.Path:
    """:func:`mark_up` one notebook file; write it to ``out`` (default: in place)."""
    path = pathlib.Path(path)
    nb = mark_up(nbformat.read(path, as_version=4), auto=auto)
    target = pathlib.Path(out) / path.name if out else path
    target.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, target)
    return target


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m lecturekit.student",
        description="Write student copies of the course notebooks (solutions and outputs cleared), "
                    "or add nbgrader metadata to them (--mark-up).",
    )
    parser.add_argument("notebooks", nargs="*", help="notebooks (default: notebooks/*.ipynb)")
    parser.add_argument("--out", default=None,
                        help="folder to write to (default: student/; with --mark-up: in place)")
    parser.add_argument("--course", metavar="DIR", default=None,
                        help="write the whole course as students get it (student copies, the library "
                             "without the answer key, the student environment, Binder) into DIR")
    parser.add_argument("--mark-up", action="store_true",
                        help="add nbgrader cell metadata from the markers instead of writing copies")
    parser.add_argument("--auto", action="store_true",
                        help="with --mark-up: also mark check cells after solutions as tests and "
                             "exercise headings as read-only")
    args = parser.parse_args(argv)
    if args.course:
        print(f"wrote the student course to {make_course('.', args.course)}")
        return 0
    paths = [pathlib.Path(p) for p in args.notebooks] or sorted(pathlib.Path("notebooks").glob("*.ipynb"))
    if not paths:
        print("no notebooks found: run from the repository root or name them", file=sys.stderr)
        return 2
    if args.mark_up:
        for path in paths:
            print(f"marked up {mark_up_file(path, args.out, auto=args.auto)}")
        return 0
    for target in make_student_copies(paths, args.out or "student"):
        print(f"wrote {target}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
