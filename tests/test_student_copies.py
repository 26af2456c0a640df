"""Student copies: solutions gone, outputs gone, and every copy runs and says "not answered yet"."""

import json
import pathlib
import sys

import nbformat
import pytest
from jupyter_client.kernelspec import KernelSpecManager
from jupyter_client.manager import KernelManager
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError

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
    (kernels / "python3").mkdir(parents=True)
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


@pytest.fixture(scope="module")
def student_copies(tmp_path_factory):
    copies = make_student_copies(NOTEBOOKS, tmp_path_factory.mktemp("student"))
    assert [c.name for c in copies] == [nb.name for nb in NOTEBOOKS]
    return {c.name: c for c in copies}


@pytest.mark.skipif(not NOTEBOOKS, reason="no notebooks yet")
@pytest.mark.parametrize("name", [nb.name for nb in NOTEBOOKS])
def test_every_student_copy_runs_and_every_checker_says_not_answered(student_copies, name, tmp_path):
    """Each copy runs top to bottom without error (nbclient); every checker says "not answered yet"."""
    copy = student_copies[name]
    nb = nbformat.read(copy, as_version=4)
    text = "\n".join(c.source for c in nb.cells)
    assert BEGIN not in text and END not in text, name
    client = NotebookClient(nb, km=_kernel_manager(tmp_path), kernel_name="python3", timeout=300,
                            allow_errors=False, resources={"metadata": {"path": str(copy.parent)}})
    error = None
    try:
        client.execute()
    except CellExecutionError as exc:
        error = str(exc)
    if error is not None:
        pytest.fail(f"{name} (student copy) stopped with an error:\n{error}")
    cells = [c for c in nb.cells if c.cell_type == "code"]
    exercises = sum("# YOUR CODE HERE" in c.source for c in cells)
    said = sum("not answered yet" in _printed(c) for c in cells)
    assert exercises == 0 or said >= exercises, (
        f"{name}: {exercises} exercises but {said} cells say 'not answered yet'")
    assert exercises > 0 or name.startswith("00_"), f"{name} has no exercise"
