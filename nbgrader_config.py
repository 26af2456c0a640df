"""nbgrader configuration for the lecturekit notebooks (nbgrader 0.9; tested with 0.9.6).

nbgrader is not part of the student or test environment (it adds its menus and
server extensions to every Jupyter window): install it in a separate
environment that also has lecturekit, e.g. ``python -m venv grader &&
grader/bin/pip install nbgrader==0.9.6 -e .``, and put that environment's
``bin/`` first on PATH (nbgrader runs ``alembic`` by name).

A course folder, with this file in it::

    course/nbgrader_config.py
    course/source/<assignment>/<notebook>.ipynb     # instructor notebooks, marked up:
                                                    # python -m lecturekit.student --mark-up --auto ...
    cd course
    nbgrader generate_assignment <assignment> --force    # -> release/<assignment>/ (student copies)
    nbgrader autograde <assignment> --force              # submitted/<student>/<assignment>/ -> gradebook.db

What it sets:

* the project's markers: ``### BEGIN SOLUTION`` / ``### END SOLUTION`` become
  ``# YOUR CODE HERE`` (no ``raise NotImplementedError()``, so a student copy
  still runs top to bottom and every checker says "not answered yet"), and
  ``### BEGIN HIDDEN TESTS`` / ``### END HIDDEN TESTS`` hold the assertions
  (``feedback.assert_correct()``) that only the autograder runs.  This is what
  ``python -m lecturekit.student`` produces without nbgrader.
* per-student variants: before a submission runs, ``LECTUREKIT_STUDENT`` is set
  to its student id, so ``lecturekit.exercises.variant()`` in the notebook gives
  that student's numbers (on JupyterHub the id is the hub user name, which
  ``variant()`` reads as ``JUPYTERHUB_USER`` while the student works).

otter-grader's format is not used.
"""

import os

c = get_config()  # noqa: F821 (nbgrader provides get_config when it loads this file)

c.ClearSolutions.code_stub = {"python": "# YOUR CODE HERE"}
c.ClearSolutions.text_stub = "YOUR ANSWER HERE"
c.ClearSolutions.begin_solution_delimeter = "### BEGIN SOLUTION"
c.ClearSolutions.end_solution_delimeter = "### END SOLUTION"
c.ClearHiddenTests.begin_test_delimeter = "### BEGIN HIDDEN TESTS"
c.ClearHiddenTests.end_test_delimeter = "### END HIDDEN TESTS"
c.Execute.timeout = 300  # seconds per cell: a notebook's widgets and plots take a while on a busy grader


def lecturekit_student(nb, resources):
    """A preprocessor: tell the notebook whose submission it is (the kernel inherits the variable)."""
    student = (resources.get("nbgrader") or {}).get("student")
    if student:
        os.environ["LECTUREKIT_STUDENT"] = str(student)
    else:
        os.environ.pop("LECTUREKIT_STUDENT", None)
    return nb, resources


try:
    from nbgrader.converters import Autograde
except ImportError:  # read by something other than nbgrader
    pass
else:
    _default = Autograde.class_traits()["autograde_preprocessors"].default()  # Execute, ...
    c.Autograde.autograde_preprocessors = [lecturekit_student, *_default]
