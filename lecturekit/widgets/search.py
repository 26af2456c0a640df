"""The old home of the search steppers, kept for one release: each has a module of its own now.

``from lecturekit.widgets.search import SearchStepper, drive, ...`` still
works; new code imports from :mod:`lecturekit.widgets` (or the stepper's
module).

========================================  =============================================
:mod:`lecturekit.widgets.search_stepper`  :class:`SearchStepper`, ``open_table_html``,
                                          ``open_rows``, ``closed_html``
:mod:`lecturekit.widgets.table_stepper`   :class:`DijkstraTableStepper`
:mod:`lecturekit.widgets.grid_stepper`    :class:`GridStepper`
:mod:`lecturekit.widgets.replan_stepper`  :class:`ReplanStepper`
:mod:`lecturekit.widgets.predicting`      predict mode (``mode="predict"``)
:mod:`lecturekit.widgets.common`          ``ALGORITHMS``, ``ALGORITHM_NAMES``, shared pieces
:mod:`lecturekit.search.replan.drive`     :func:`drive`, the robot simulation
========================================  =============================================
"""

from lecturekit.search.replan.drive import drive
from lecturekit.widgets.common import ALGORITHM_NAMES, ALGORITHMS
from lecturekit.widgets.grid_stepper import GridStepper
from lecturekit.widgets.replan_stepper import ReplanStepper
from lecturekit.widgets.search_stepper import SearchStepper, closed_html, open_rows, open_table_html
from lecturekit.widgets.table_stepper import DijkstraTableStepper

__all__ = ["SearchStepper", "DijkstraTableStepper", "GridStepper", "ReplanStepper", "drive",
           "ALGORITHMS", "ALGORITHM_NAMES", "open_table_html", "open_rows", "closed_html"]
