"""Jupyter widgets that replay what the library recorded.

Every widget is an :class:`ipywidgets.VBox`: display it by ending a cell with
it.  It steps through a recorded trace (``go(k)``, ``next()``, ``prev()``,
``first()``, ``last()``, ``.step``) and never re-runs an algorithm to take a
step.  Parts carry CSS classes (``lk-…``) for browser tests.

A bad value never ends in a traceback: every widget shows the lecturekit
error's message in its error area (class ``lk-error``) and keeps what it
showed; ``widget.raise_errors = True`` makes actions called from code raise
the error too (the rule is written once, in :mod:`lecturekit.widgets._controls`).

The four search steppers take ``mode="predict"`` as well: each expansion is
asked before it is shown (``stepper.guess(node)``, ``stepper.score``,
``stepper.reveal()``; see :mod:`lecturekit.widgets.predicting`).  They live
one to a module (``search_stepper``, ``table_stepper``, ``grid_stepper``,
``replan_stepper``); :mod:`lecturekit.widgets.search` re-exports them under
their old home for one release, and :func:`drive` (the robot simulation the
replanning stepper replays) lives in :mod:`lecturekit.search.replan.drive`.

>>> from lecturekit import examples
>>> from lecturekit.search import astar
>>> w = SearchStepper(astar(examples.astar_sg().graph, "S", "G", trace=True))
>>> w.last(); w.node_status("G"), w.step == w.n_steps
('path', True)
"""

from lecturekit.search.replan.drive import drive
from lecturekit.widgets._controls import PngFigure, StepControls, StepperBase
from lecturekit.widgets.common import ALGORITHMS
from lecturekit.widgets.envcheck import check_environment
from lecturekit.widgets.grid_stepper import GridStepper
from lecturekit.widgets.predicting import MODES
from lecturekit.widgets.replan_stepper import ReplanStepper
from lecturekit.widgets.search_stepper import SearchStepper
from lecturekit.widgets.table_stepper import DijkstraTableStepper
from lecturekit.widgets.trajectory import ArmAnimator, TrajectoryExplorer

__all__ = [
    "SearchStepper", "DijkstraTableStepper", "GridStepper", "ReplanStepper", "drive", "StepControls",
    "StepperBase", "PngFigure", "ALGORITHMS", "MODES", "TrajectoryExplorer", "ArmAnimator",
    "check_environment",
]
