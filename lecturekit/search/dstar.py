"""The old home of D* and D* Lite, kept for one release: they live in :mod:`lecturekit.search.replan`.

``from lecturekit.search.dstar import DStar, DStarLite`` still works; new code
imports from ``lecturekit.search`` or ``lecturekit.search.replan``.
"""

from lecturekit.search.replan import *  # noqa: F403
from lecturekit.search.replan import __all__  # noqa: F401
from lecturekit.search.replan.dstar_lite import DIGITS, QUANTUM, snap  # noqa: F401
