"""Jupyter widgets that replay what the library recorded.

Every widget is an :class:`ipywidgets.VBox`: display it by ending a cell with
it.  It steps through a recorded trace (``go(k)``, ``next()``, ``prev()``,
``first()``, ``last()``, ``.step``) and never re-runs an algorithm to take a
step.  Parts carry CSS classes (``lk-…``) for browser tests.

A bad value never ends in a traceback: every widget shows the lecturekit
error's message in its error area (class ``lk-error``) and keeps what it
showed; ``widget.raise_errors = True`` makes actions called from code raise
the error too (the rule is written once, in :mod:`lecturekit.widgets._controls`).

>>> from lecturekit import examples
>>> from lecturekit.search import astar
>>> w = SearchStepper(astar(examples.astar_sg().graph, "S", "G", trace=True))
>>> w.last(); w.node_status("G"), w.step == w.n_steps
('path', True)
"""

from lecturekit.widgets._controls import PngFigure, StepControls, StepperBase
from lecturekit.widgets.envcheck import check_environment
from lecturekit.widgets.search import (
    ALGORITHMS,
    DijkstraTableStepper,
    GridStepper,
    ReplanStepper,
    SearchStepper,
    drive,
)
from lecturekit.widgets.trajectory import ArmAnimator, TrajectoryExplorer

__all__ = [
    "SearchStepper", "DijkstraTableStepper", "GridStepper", "ReplanStepper", "drive", "StepControls",
    "StepperBase", "PngFigure", "ALGORITHMS", "TrajectoryExplorer", "ArmAnimator", "check_environment",
]
