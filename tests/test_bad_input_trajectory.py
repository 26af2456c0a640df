"""Bad input to the trajectory side of lecturekit (issue 12, "correct on every input").

Every public function and constructor of ``lecturekit.trajectory``, ``lecturekit.arm``,
``lecturekit.roadmap`` and ``lecturekit.plotting`` checks its input at the door:

* the catalogue below is one case per line, ``(call, error type, phrase of the message)``;
  every case must raise that lecturekit error, and its message must contain the phrase;
* ``test_garbage_in_every_argument`` puts each of a list of garbage values into each
  argument of each entry point in turn: the call either works (with finite results) or
  raises a lecturekit error, never another exception;
* the limits themselves are accepted (``test_the_limits_are_accepted``), and the roadmap
  gives the same graph at any scale (``test_the_roadmap_does_not_depend_on_the_unit``).
"""

# ruff: noqa: E501  (the catalogue is one line per case)
from __future__ import annotations

import math
import warnings

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from lecturekit import Graph, GridMap, examples  # noqa: E402
from lecturekit.arm import TwoLinkArm  # noqa: E402
from lecturekit.errors import (  # noqa: E402
    BlockedCellError,
    InvalidInputError,
    LecturekitError,
    NodeNotFoundError,
    UnreachablePointError,
)
from lecturekit.plotting import search as ps  # noqa: E402
from lecturekit.plotting import trajectory as pt  # noqa: E402
from lecturekit.roadmap import (  # noqa: E402
    orientation,
    plot_roadmap,
    point_in_polygon,
    polygon_names,
    segments_cross,
    visibility_graph,
    visible,
)
from lecturekit.search import DStarLite, astar, dijkstra  # noqa: E402
from lecturekit.trajectory import (  # noqa: E402
    CoefficientTable,
    FitComparison,
    FitReport,
    JointTrajectory,
    PiecewiseTrajectory,
    PolynomialSegment,
    Trajectory,
    cubic,
    fit_report,
    joint_trajectory,
    quintic,
    via_points,
    why_cubic,
)

E = InvalidInputError
NaN, INF = math.nan, math.inf
SQ = [(1, -1), (3, -1), (3, 1), (1, 1)]


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def ax():
    """Axes pyplot never sees (nothing is left open)."""
    return Figure().add_subplot()


# the objects the cases work on, built once
C = cubic(20, 68, 4)
ARM = TwoLinkArm(1.0, 1.0)
MOVE = ARM.plan_via([(1.5, 0.5), (-0.5, 1.5)], [0, 2])
TWO = joint_trajectory([[0, 1], [0, 1]], [0, 1])
ROADMAP = visibility_graph([SQ], (0, 0), (4, 0))
AF = examples.dijkstra_af().graph
AF_RUN = dijkstra(AF, "A", "F", trace=True)
GRID = GridMap.from_text("S..\n.#.\n..G")
GRID_RUN = astar(GRID, (0, 0), (2, 2), trace=True)
AF_STATE = AF_RUN.trace.state_at(AF_RUN.trace.n_steps)  # the last step: every list is filled
GRID_STATE = GRID_RUN.trace.state_at(GRID_RUN.trace.n_steps)
_planner = DStarLite(GRID, (0, 0), (2, 2))
_planner.plan()
REPLAN = _planner.state()
_other = DStarLite(GridMap.from_text("S...\n....\n...G"), (0, 0), (2, 3))
_other.plan()
OTHER_REPLAN = _other.state()


CATALOGUE = [
    # ---- cubic, quintic: durations, start times, sizes, types
    (lambda: cubic(20, 68, 1e-200), E, "tf = 1e-200 s is outside the durations lecturekit plans with"),
    (lambda: cubic(20, 68, 1e-7), E, "1e-06 s to 1e+06 s"),
    (lambda: cubic(20, 68, 1e120), E, "tf = 1e+120 s is outside the durations"),
    (lambda: cubic(20, 68, 0), E, "tf must be > 0 seconds, got 0.0"),
    (lambda: cubic(20, 68, -4), E, "tf must be > 0 seconds, got -4.0"),
    (lambda: cubic(20, 68, NaN), E, "tf must be a finite number, got nan"),
    (lambda: cubic(20, 68, INF), E, "tf must be a finite number, got inf"),
    (lambda: cubic(20, 68, "4"), E, "tf must be a single finite number, got '4'"),
    (lambda: cubic(20, 68, None), E, "tf must be a single finite number, got None"),
    (lambda: cubic(20, 68, True), E, "tf must be a single finite number, got True"),
    (lambda: cubic(20, 68, 10**400), E, "is too large to compute with"),
    (lambda: cubic(20, 68, np.array([4.0, 5.0])), E, "tf must be a single finite number, got array"),
    (lambda: cubic(None, 68, 4), E, "theta0 must be a single finite number, got None"),
    (lambda: cubic(20, INF, 4), E, "thetaf must be a finite number, got inf"),
    (lambda: cubic(20, 68, 4, v0=NaN), E, "v0 must be a finite number, got nan"),
    (lambda: cubic(20, 68, 4, vf="0"), E, "vf must be a single finite number, got '0'"),
    (lambda: cubic(20, 68, 4, t0=1e17), E, "t0 = 1e+17 s is too far from time 0 for a move of tf = 4.0 s"),
    (lambda: cubic(20, 68, 4, t0=1e17), E, "floats near t0 are 16 s apart"),
    (lambda: cubic(20, 68, 4, t0=-1e17), E, "t0 = -1e+17 s is too far from time 0"),
    (lambda: cubic(20, 68, 4, t0=4.1e6), E, "|t0| <= 1e6 × tf = 4e+06 s"),
    (lambda: cubic(20, 68, 4, t0=NaN), E, "t0 must be a finite number, got nan"),
    (lambda: cubic(1.7e308, -1.7e308, 4), E, "so large that they overflow"),
    (lambda: cubic(1e299, 0, 1e-6), E, "cubic(theta0=1e+299, thetaf=0.0, tf=1e-06"),
    (lambda: cubic(0, 0, 4, v0=1e300), E, "give smaller angles and velocities"),
    (lambda: quintic(20, 68, 1e-70), E, "tf = 1e-70 s is outside the durations"),
    (lambda: quintic(20, 68, 1e70), E, "tf = 1e+70 s is outside the durations"),
    (lambda: quintic(20, 68, 4, acc0=INF), E, "acc0 must be a finite number, got inf"),
    (lambda: quintic(20, 68, 4, accf=None), E, "accf must be a single finite number, got None"),
    (lambda: quintic(0, 1, 1e-6, acc0=1e300), E, "quintic(theta0=0.0, thetaf=1.0, tf=1e-06"),
    (lambda: quintic(20, 68, 4, t0=1e12), E, "t0 = 1000000000000.0 s is too far from time 0"),
    # ---- evaluating and sampling
    (lambda: C.position(NaN), E, "t must hold finite numbers"),
    (lambda: C.position("1"), E, "t must be a non-empty array of numbers, got '1'"),
    (lambda: C.position(None), E, "t must be a non-empty array of numbers, got None"),
    (lambda: C.position(True), E, "t must be a non-empty array of numbers, got True"),
    (lambda: C.position(5), E, "t = 5.0 s is outside this trajectory's time range [0, 4] s"),
    (lambda: C.position([0, 1, 9]), E, "t = 9.0 s is outside"),
    (lambda: C.velocity(-1), E, "t = -1.0 s is outside"),
    (lambda: C.acceleration([1, None]), E, "t must be a non-empty array of numbers"),
    (lambda: C.position([[1, 2], [3]]), E, "t must be a non-empty array of numbers"),
    (lambda: C.position(10**400), E, "t must be a non-empty array of numbers"),
    (lambda: cubic(0, 1, 1e-6).position(5e-6), E, "is outside this trajectory's time range"),
    (lambda: C.sample(0), E, "dt must be > 0 seconds, got 0.0"),
    (lambda: C.sample(-0.1), E, "dt must be > 0 seconds, got -0.1"),
    (lambda: C.sample(NaN), E, "dt must be a finite number, got nan"),
    (lambda: C.sample("0.1"), E, "dt must be a single finite number, got '0.1'"),
    (lambda: C.sample(100), E, "dt = 100.0 s is longer than the move, which lasts 4.0 s"),
    (lambda: C.sample(1e-300), E, "samples over 4.0 s, more than the 1,000,000 allowed"),
    (lambda: C.sample(1e-9), E, "use a dt of at least 4e-06 s"),
    (lambda: C.time_grid(None), E, "dt must be a single finite number, got None"),
    (lambda: C.time_grid(4.5), E, "give a dt of at most 4.0 s"),
    # ---- via points and several joints
    (lambda: via_points([0, 1, 2], [0, 1e-200, 2e-200]), E, "times[1] - times[0] = 1e-200 s is too short"),
    (lambda: via_points([0, 1, 2], [-1.7e308, 0, 1.7e308]), E, "times[1] - times[0] = 1.7e+308 s is too long"),
    (lambda: via_points([0, 1], [0, 1e7]), E, "each segment may last at most 1e+06 s"),
    (lambda: via_points([1, 2], [1e17, 1e17 + 16]), E, "times[0] = 1e+17 s is too far from time 0"),
    (lambda: via_points([1, 2, 3], [0, 5e5, 5e5 + 0.1]), E, "times[1] = 500000.0 s is too far from time 0"),
    (lambda: via_points([0, 1, 2], [0, 2, 1]), E, "times must be strictly increasing, but times[2] = 1.0"),
    (lambda: via_points([0, 1, 2], [0, 1, 1]), E, "times[2] = 1.0 does not come after times[1] = 1.0"),
    (lambda: via_points([1, 2, 3], [0, 1]), E, "angles has 3 values but times has 2"),
    (lambda: via_points([1], [0]), E, "a trajectory needs at least 2 points"),
    (lambda: via_points([[1, 2], [3, 4]], [0, 1]), E, "for several joints use joint_trajectory"),
    (lambda: via_points([1, 2], [0, 1], mode="fast"), E, "unknown mode 'fast'; choose one of 'stop', 'heuristic', 'smooth'"),
    (lambda: via_points([1, 2], [0, 1], mode=None), E, "unknown mode None"),
    (lambda: via_points([1, NaN], [0, 1]), E, "angles[1] = nan"),
    (lambda: via_points([1, 2], [0, INF]), E, "times[1] = inf"),
    (lambda: via_points(None, [0, 1]), E, "angles must be a non-empty array of numbers, got None"),
    (lambda: via_points("abc", [0, 1, 2]), E, "angles must be a non-empty array of numbers, got 'abc'"),
    (lambda: via_points([True, False], [0, 1]), E, "angles must be a non-empty array of numbers"),
    (lambda: via_points([1, 2], [[0, 1]]), E, "times must be a flat list of seconds"),
    (lambda: via_points([1, 2], [0, 1], v0=INF), E, "v0 must be a finite number, got inf"),
    (lambda: via_points([0, 1e308, -1e308], [0, 1e-6, 1]), E, "segment 1 (times[0] = 0.0 s to times[1] = 1e-06 s)"),
    (lambda: via_points([0, 1e300, -1e300], [0, 1e-6, 1], mode="smooth"), E, "overflow"),
    (lambda: joint_trajectory([0, 45, 90], [0, 1, 2]), E, "got shape (3,)"),
    (lambda: joint_trajectory([[0, 45], [1, 2]], [0, 1], v0=[1, 2, 3]), E, "v0 must be one number or one per joint (2)"),
    (lambda: joint_trajectory([[0, 45], [1, 2]], [0, 1e-9]), E, "is too short"),
    (lambda: joint_trajectory([[], []], [0, 1]), E, "angles_per_joint must be a non-empty array of numbers"),
    (lambda: joint_trajectory([[0, 45], [1, 2]], [0, 1], mode=3), E, "unknown mode 3"),
    (lambda: joint_trajectory([[0, 45], [1, 2]], [0, 1], vf=None), E, "vf must be a non-empty array of numbers"),
    # ---- why a cubic
    (lambda: fit_report(20, 68, 4, "3"), E, "degree must be a whole number from 0 to 9, got '3'"),
    (lambda: fit_report(20, 68, 4, 10), E, "degree must be a whole number from 0 to 9, got 10"),
    (lambda: fit_report(20, 68, 4, True), E, "got True"),
    (lambda: fit_report(20, 68, 4, 2.0), E, "got 2.0"),
    (lambda: fit_report(20, 68, 1e-200, 3), E, "tf = 1e-200 s is outside the durations"),
    (lambda: fit_report(1e308, -1e308, 4, 3), E, "fit_report(theta0=1e+308, thetaf=-1e+308"),
    (lambda: why_cubic(degrees=5), E, "degrees must be a list, got 5"),
    (lambda: why_cubic(degrees=[]), E, "degrees is empty"),
    (lambda: why_cubic(degrees="123"), E, "degrees must be a list, got '123'"),
    (lambda: why_cubic(tf=0), E, "tf must be > 0 seconds"),
    # ---- the building blocks
    (lambda: PolynomialSegment([1, 2], 0), E, "duration must be > 0 seconds, got 0.0"),
    (lambda: PolynomialSegment([1, 2], 1e-9), E, "duration = 1e-09 s is outside the durations"),
    (lambda: PolynomialSegment([], 1), E, "coefficients must be a non-empty array of numbers"),
    (lambda: PolynomialSegment([1, NaN], 1), E, "coefficients[1] = nan"),
    (lambda: PolynomialSegment([[1, 2]], 1), E, "coefficients must be one flat list"),
    (lambda: PolynomialSegment([1] * 30, 1), E, "coefficients has 30 entries"),
    (lambda: PolynomialSegment([0, 0, 0, 1e300], 1000), E, "reaches values (θ or a derivative) so large"),
    (lambda: PolynomialSegment([1, 2], 1, t0=1e10), E, "t0 = 10000000000.0 s is too far from time 0 for a move of duration = 1.0 s"),
    (lambda: PiecewiseTrajectory(None), E, "segments must be a list, got None"),
    (lambda: PiecewiseTrajectory([]), E, "segments must be a non-empty list of PolynomialSegment"),
    (lambda: PiecewiseTrajectory([1, 2]), E, "non-empty list of PolynomialSegment, got (1, 2)"),
    (lambda: PiecewiseTrajectory([cubic(0, 1, 1), cubic(1, 2, 1, t0=2)]), E, "segments must be contiguous"),
    (lambda: PiecewiseTrajectory([cubic(0, 1, 1)], mode=5), E, "mode must be a str"),
    (lambda: JointTrajectory(None), E, "joints must be a list, got None"),
    (lambda: JointTrajectory([]), E, "joints must be a non-empty list of single-joint trajectories"),
    (lambda: JointTrajectory([cubic(0, 1, 1), cubic(0, 1, 2)]), E, "every joint must span the same time"),
    (lambda: JointTrajectory([cubic(0, 1, 1e-6), cubic(0, 1, 2e-6)]), E, "every joint must span the same time"),
    (lambda: JointTrajectory([TWO]), E, "single-joint trajectories"),
    (lambda: CoefficientTable([]), E, "rows must be a non-empty list of CoefficientRow"),
    (lambda: CoefficientTable(5), E, "rows must be a list, got 5"),
    (lambda: C.coefficient_table()[5], E, "index 5 is out of range: there are 1 rows"),
    (lambda: C.coefficient_table()["a"], E, "index must be a whole number"),
    (lambda: why_cubic()[3], E, "index 3 is out of range: there are 3 reports"),
    (lambda: FitComparison([1]), E, "reports must be a list of FitReport"),
    (lambda: FitReport(3, "p", [], 2), E, "polynomial must be a PolynomialSegment"),
    (lambda: Trajectory(), E, "Trajectory is only the interface"),
    # ---- the two-link arm
    (lambda: TwoLinkArm(0, 1), E, "l1 must be > 0 length units, got 0.0"),
    (lambda: TwoLinkArm(1, -2), E, "l2 must be > 0 length units, got -2.0"),
    (lambda: TwoLinkArm(NaN, 1), E, "l1 must be a finite number, got nan"),
    (lambda: TwoLinkArm(1e308, 1e308), E, "l1 = 1e+308 is outside the link lengths lecturekit computes with"),
    (lambda: TwoLinkArm(1e-200, 1e-200), E, "l1 = 1e-200 is outside the link lengths"),
    (lambda: TwoLinkArm(1e20, 1), E, "differ by a factor of 1e+20, more than 1e+06"),
    (lambda: TwoLinkArm("1", 1), E, "l1 must be a single finite number, got '1'"),
    (lambda: TwoLinkArm(1, True), E, "l2 must be a single finite number, got True"),
    (lambda: ARM.inverse(3, 0), UnreachablePointError, "point (3, 0) is out of reach"),
    (lambda: TwoLinkArm(2, 1).inverse(0.1, 0), UnreachablePointError, "it is 0.1 from the base"),
    (lambda: ARM.inverse(1e308, 1e308), UnreachablePointError, "point (1e+308, 1e+308) is out of reach"),
    (lambda: ARM.inverse([1, 5], [1, 0]), UnreachablePointError, "point (5, 0) is out of reach"),
    (lambda: ARM.inverse(1.7e308, 1.7e308), UnreachablePointError, "it is ∞ from the base"),
    (lambda: ARM.inverse_both(3, 3), UnreachablePointError, "point (3, 3)"),
    (lambda: ARM.inverse(1, 1, elbow="left"), E, "unknown elbow 'left'; choose one of 'up', 'down'"),
    (lambda: ARM.inverse(1, 1, elbow=None), E, "unknown elbow None"),
    (lambda: ARM.inverse(INF, 0), E, "x must hold finite numbers"),
    (lambda: ARM.inverse([], []), E, "x must be a non-empty array of numbers, got []"),
    (lambda: ARM.forward([0, NaN], [0, 0]), E, "theta1[1] = nan"),
    (lambda: ARM.forward([1, 2], [1, 2, 3]), E, "must have the same shape"),
    (lambda: ARM.forward("30", 40), E, "theta1 must be a non-empty array of numbers, got '30'"),
    (lambda: ARM.joints(None, 0), E, "theta1 must be a non-empty array of numbers, got None"),
    (lambda: ARM.reachable(0, None), E, "y must be a non-empty array of numbers, got None"),
    (lambda: ARM.end_effector_path(cubic(0, 1, 1)), E, "needs a trajectory for 2 joints"),
    (lambda: ARM.end_effector_path(None), E, "got None"),
    (lambda: ARM.end_effector_path([]), E, "got []"),
    (lambda: ARM.end_effector_path(MOVE, dt=10), E, "dt = 10.0 s is longer than the move"),
    (lambda: ARM.end_effector_path(MOVE, dt=0), E, "dt must be > 0 seconds"),
    (lambda: ARM.end_effector_path(MOVE, dt=1e-9), E, "samples"),
    (lambda: ARM.plan_via([(1, 1)], [0]), E, "points_xy has 1 point; a move needs at least 2"),
    (lambda: ARM.plan_via([(1, 1), (3, 3)], [0, 1]), UnreachablePointError, "point (3, 3) is out of reach"),
    (lambda: ARM.plan_via([1, 1, 0], [0, 1, 2]), E, "got shape (3,)"),
    (lambda: ARM.plan_via([(1, 1), (1, 0.5)], [0, 1, 2]), E, "points_xy has 2 points but times has 3"),
    (lambda: ARM.plan_via([(1, 1), (1, 0.5)], [0, 1e-300]), E, "is too short"),
    (lambda: ARM.plan_via([(1, 1), (1, 0.5)], [0, 1], elbow="middle"), E, "unknown elbow 'middle'"),
    (lambda: ARM.plan_via([(1, 1), (1, 0.5)], [0, 1], mode="x"), E, "unknown mode 'x'"),
    (lambda: ARM.plan_via([(1, 1), (1, NaN)], [0, 1]), E, "points_xy[1, 1] = nan"),
    # ---- the roadmap
    (lambda: visibility_graph(None, (0, 0), (4, 0)), E, "polygons must be a list of polygons"),
    (lambda: visibility_graph("square", (0, 0), (4, 0)), E, "polygons must be a list of polygons"),
    (lambda: visibility_graph(SQ, (0, 0), (4, 0)), E, "looks like one polygon"),
    (lambda: visibility_graph([[(0, 0), (1, 1)]], (5, 5), (6, 6)), E, "give at least 3 (x, y) corners"),
    (lambda: visibility_graph([{1: 2, 3: 4, 5: 6}], (5, 5), (6, 6)), E, "polygon 0 is {1: 2, 3: 4, 5: 6}"),
    (lambda: visibility_graph([[(0, 0), (1, 1), (2, 2)]], (5, 5), (6, 6)), E, "polygon 0 has no area"),
    (lambda: visibility_graph([[(0, 0), (1, "x"), (2, 0)]], (5, 5), (6, 6)), E, "corner 1 of polygon 0 is (1, 'x')"),
    (lambda: visibility_graph([[(0, 0), (1, 0), (INF, 1)]], (5, 5), (6, 6)), E, "corner 2 of polygon 0 is (inf, 1); its coordinates must be finite"),
    (lambda: visibility_graph([[(0, 0), (1,), (1, 1)]], (5, 5), (6, 6)), E, "corner 1 of polygon 0 is (1,)"),
    (lambda: visibility_graph([[(0, 0), (1e200, 0), (1, 1)]], (5, 5), (6, 6)), E, "must be at most 1e+100 in size"),
    (lambda: visibility_graph([[(0, 0), (10**400, 0), (1, 1)]], (5, 5), (6, 6)), E, "too large to compute with"),
    (lambda: visibility_graph([[(0, 0), (1e-200, 0), (0, 1e-200)]], (5, 5), (6, 6)), E, "too small to compare with a tolerance"),
    (lambda: visibility_graph([[(0, 0), (0, 0), (1, 0), (1, 1)]], (5, 5), (6, 6)), E, "corner 1 of polygon 0 repeats corner 0"),
    (lambda: visibility_graph([[(0, 0), (1, 0), (1, 1), (0, 0)]], (5, 5), (6, 6)), E, "do not repeat the first corner at the end"),
    (lambda: visibility_graph([[(0, 0), (2, 2), (2, 0), (0, 2)]], (5, 5), (6, 6)), E, "polygon 0 is not a simple polygon"),
    (lambda: visibility_graph([[(0, 0), (2, 0), (1, 0), (1, 1)]], (5, 5), (6, 6)), E, "doubles back on itself at corner 1"),
    (lambda: visibility_graph([SQ], (2, 0), (5, 5)), BlockedCellError, "start (2.0, 0.0) lies inside polygon 0"),
    (lambda: visibility_graph([SQ], (0, 0), (2, 0.5)), BlockedCellError, "goal (2.0, 0.5) lies inside polygon 0"),
    (lambda: visibility_graph([SQ], 5, (6, 6)), E, "start is 5; give an (x, y) pair of numbers"),
    (lambda: visibility_graph([SQ], (0, 0, 0), (6, 6)), E, "start is (0, 0, 0)"),
    (lambda: visibility_graph([SQ], {1, 2}, (6, 6)), E, "start is {1, 2}"),
    (lambda: visibility_graph([SQ], (True, 0), (6, 6)), E, "start is (True, 0)"),
    (lambda: visibility_graph([SQ], (0, 0), (NaN, 0)), E, "goal is (nan, 0); its coordinates must be finite"),
    (lambda: visible((0, 0), (4, 0), None), E, "polygons must be a list of polygons"),
    (lambda: visible("ab", (4, 0), [SQ]), E, "p is 'ab'"),
    (lambda: segments_cross((0, 0), (1, 1), None, (1, 0)), E, "a is None"),
    (lambda: segments_cross((0, 0), (1e-200, 1e-200), (0, 1e-200), (1e-200, 0)), E, "too small to compare with a tolerance"),
    (lambda: segments_cross((0, 0), (1e308, 1e308), (0, 1), (1, 0)), E, "q is (1e+308, 1e+308)"),
    (lambda: point_in_polygon((0, 0), None), E, "polygon is None"),
    (lambda: point_in_polygon((0, 0), [(0, 0), (1, 1)]), E, "give at least 3 (x, y) corners"),
    (lambda: point_in_polygon((NaN, 0), SQ), E, "x is (nan, 0)"),
    (lambda: orientation((0, 0), (1, 1), None), E, "c is None"),
    (lambda: orientation("ab", "cd", "ef"), E, "a is 'ab'"),
    (lambda: polygon_names(-1), E, "count must be >= 0, got -1"),
    (lambda: polygon_names(1.5), E, "count must be a whole number, got 1.5"),
    (lambda: polygon_names(10**12), E, "count must be <= 100000"),
    (lambda: plot_roadmap([SQ], ax="x"), E, "ax must be a matplotlib Axes"),
    (lambda: plot_roadmap([SQ], graph="x", ax=ax()), E, "graph must be a lecturekit Graph"),
    (lambda: plot_roadmap([SQ], ROADMAP, path=["S", "Q"], ax=ax()), NodeNotFoundError, "path node 'Q' is not a node"),
    (lambda: plot_roadmap([SQ], path=["S", "G"], ax=ax()), E, "needs the graph it runs on"),
    (lambda: plot_roadmap([SQ], ROADMAP, path="SG", ax=ax()), E, "path must be a list of node names, got 'SG'"),
    (lambda: plot_roadmap([SQ], ROADMAP, labels="no", ax=ax()), E, "labels must be True or False, got 'no'"),
    (lambda: plot_roadmap([SQ], Graph.from_edges([("A", "B", 1)]), ax=ax()), E, "graph has no position for node 'A'"),
    # ---- plotting trajectories and the arm
    (lambda: pt.plot_trajectory(3), E, "traj must be a lecturekit trajectory, got 3"),
    (lambda: pt.plot_trajectory(C, axes=[ax(), ax()]), E, "axes must be 3 matplotlib Axes"),
    (lambda: pt.plot_trajectory(C, axes=["a", "b", "c"]), E, "axes[0] must be a matplotlib Axes, got 'a'"),
    (lambda: pt.plot_trajectory(C, axes=5), E, "axes must be a list, got 5"),
    (lambda: pt.plot_trajectory(C, dt=-1), E, "dt must be > 0 seconds, got -1"),
    (lambda: pt.plot_trajectory(C, dt=10), E, "dt = 10.0 s is longer than the move"),
    (lambda: pt.plot_trajectory(C, cursor=9), E, "cursor t = 9.0 s is outside"),
    (lambda: pt.plot_trajectory(C, cursor="2"), E, "cursor must be a single finite number, got '2'"),
    (lambda: pt.plot_trajectory(C, via="yes"), E, "via must be True or False"),
    (lambda: pt.plot_trajectory(TWO, labels=["a"]), E, "labels has 1 entries"),
    (lambda: pt.plot_trajectory(TWO, labels="ab"), E, "labels must be a list, got 'ab'"),
    (lambda: pt.plot_trajectory(C, labels=[1]), E, "labels must be strings"),
    (lambda: pt.plot_trajectory(C, axes=[ax(), ax(), ax()]).set_cursor(NaN), E, "t must be a finite number, got nan"),
    (lambda: pt.plot_trajectory(C, axes=[ax(), ax(), ax()]).set_cursor(-5), E, "cursor t = -5.0 s is outside"),
    (lambda: pt.plot_arm("arm", 0, 0), E, "arm must be a TwoLinkArm"),
    (lambda: pt.plot_arm(ARM, [0, 1], 0, ax=ax()), E, "theta1 must be a single finite number"),
    (lambda: pt.plot_arm(ARM, 0, NaN, ax=ax()), E, "theta2 must be a finite number, got nan"),
    (lambda: pt.plot_arm(ARM, 0, 0, ax=5), E, "ax must be a matplotlib Axes (or None for a new figure), got 5"),
    (lambda: pt.plot_arm(ARM, 0, 0, ax=ax(), path=[1, 2, 3]), E, "path must be an (m, 2) array"),
    (lambda: pt.plot_arm(ARM, 0, 0, ax=ax(), path=[[1, NaN]]), E, "path[0, 1] = nan"),
    (lambda: pt.plot_arm(ARM, 0, 0, ax=ax(), points=[(1, 1)]), E, "points must be a dict of label to (x, y)"),
    (lambda: pt.plot_arm(ARM, 0, 0, ax=ax(), points={"P": (1, 2, 3)}), E, "points['P'] must be one (x, y) pair"),
    (lambda: pt.plot_arm(ARM, 0, 0, ax=ax(), points={1: (1, 1)}), E, "points has the label 1, not a str"),
    (lambda: pt.plot_arm(ARM, 0, 0, ax=ax(), reach=None), E, "reach must be True or False"),
    (lambda: pt.plot_arm(ARM, 0, 0, ax=ax()).set_pose([1, 2], 0), E, "theta1 must be a single finite number"),
    (lambda: pt.arm_animation_html(ARM, MOVE, fps=0), E, "fps must be > 0 frames per second"),
    (lambda: pt.arm_animation_html(ARM, MOVE, fps=1e6), E, "fps must be from 0.1 to 100 frames per second"),
    (lambda: pt.arm_animation_html(ARM, MOVE, fps=10**400), E, "fps = 1000"),
    (lambda: pt.arm_animation_html(ARM, MOVE, dpi=1e-200), E, "dpi must be from 10 to 300 dots per inch"),
    (lambda: pt.arm_animation_html(ARM, MOVE, dpi=1e6), E, "dpi must be from 10 to 300"),
    (lambda: pt.arm_animation_html(ARM, MOVE, frames=1), E, "frames must be a whole number from 2 to 200, got 1"),
    (lambda: pt.arm_animation_html(ARM, MOVE, frames=2.5), E, "got 2.5"),
    (lambda: pt.arm_animation_html(ARM, MOVE, frames=True), E, "got True"),
    (lambda: pt.arm_animation_html(ARM, MOVE, figsize=(0, 0)), E, "figsize must be a (width, height) pair of 1 to 20 inches"),
    (lambda: pt.arm_animation_html(ARM, MOVE, figsize=1e6), E, "figsize must be a (width, height) pair"),
    (lambda: pt.arm_animation_html(ARM, cubic(0, 1, 1)), E, "needs a trajectory for 2 joints"),
    (lambda: pt.arm_animation_html("arm", MOVE), E, "arm must be a TwoLinkArm"),
    (lambda: pt.arm_animation_html(ARM, MOVE, points={"P": "x"}), E, "points['P'] must be a non-empty array of numbers"),
    # ---- plotting searches
    (lambda: ps.draw_graph(GRID), E, "draw_graph draws a lecturekit Graph, got GridMap"),
    (lambda: ps.draw_graph(AF, ax="x"), E, "ax must be a matplotlib Axes"),
    (lambda: ps.draw_graph(AF, ax=ax(), state=5), E, "state must be a SearchState (or None), got 5"),
    (lambda: ps.draw_graph(AF, ax=ax(), path=["A", "Z"]), NodeNotFoundError, "path node 'Z' is not a node"),
    (lambda: ps.draw_graph(AF, ax=ax(), path="AF"), E, "path must be a list, got 'AF'"),
    (lambda: ps.draw_graph(AF, ax=ax(), show_h="yes"), E, "show_h must be True or False"),
    (lambda: ps.draw_graph(AF, ax=ax(), legend=1), E, "legend must be True or False, got 1"),
    (lambda: ps.draw_graph(AF, ax=ax()).update(path=[["A"]]), E, "which cannot be a node"),
    (lambda: ps.draw_grid(AF), E, "draw_grid draws a lecturekit GridMap, got Graph"),
    (lambda: ps.draw_grid(GRID, ax=ax(), path=[(0, 0), (9, 9)]), NodeNotFoundError, "path: cell (9, 9) is not a cell of this 3x3 grid"),
    (lambda: ps.draw_grid(GRID, ax=ax(), numbers=np.zeros(4)), E, "numbers must be an array of numbers shaped like the grid, (3, 3), got shape (4,)"),
    (lambda: ps.draw_grid(GRID, ax=ax(), numbers="x"), E, "numbers must be an array of numbers"),
    (lambda: ps.draw_grid(GRID, ax=ax(), start=(5, 5)), NodeNotFoundError, "start (5, 5) is not a cell of this 3x3 grid"),
    (lambda: ps.draw_grid(GRID, ax=ax(), state=AF_STATE), E, "the state's closed holds 'A', which is not a cell of this 3x3 grid"),
    (lambda: ps.draw_grid(GRID, ax=ax(), legend="no"), E, "legend must be True or False"),
    (lambda: ps.grid_rgba(AF), E, "grid_rgba draws a lecturekit GridMap"),
    (lambda: ps.grid_rgba(GRID, path=[(-1, 0)]), NodeNotFoundError, "path: cell (-1, 0) is not a cell"),
    (lambda: ps.draw_grid(GRID, ax=ax()).cell_status((5, 5)), NodeNotFoundError, "cell (5, 5) is not a cell"),
    (lambda: ps.draw_grid(GRID, ax=ax()).cell_status("A"), NodeNotFoundError, "cell 'A' is not a cell"),
    (lambda: ps.draw_grid(GRID, ax=ax()).update(numbers=[[1]]), E, "got shape (1, 1)"),
    (lambda: ps.status_legend(None), E, "ax must be a matplotlib Axes, got None"),
    (lambda: ps.status_legend(ax(), kind="map"), E, "unknown kind 'map'; choose one of 'graph', 'grid'"),
    (lambda: ps.status_legend(ax(), statuses=["open", "lost"]), E, "unknown status 'lost'"),
    (lambda: ps.status_legend(ax(), statuses="open"), E, "statuses must be a list, got 'open'"),
    (lambda: ps.status_legend(ax(), statuses=[]), E, "statuses is empty"),
    (lambda: ps.status_legend(ax(), kind="graph", statuses=["wall"]), E, "unknown status 'wall'"),
    (lambda: ps.status_legend(ax(), loc="top"), E, "unknown loc 'top'"),
    (lambda: ps.status_legend(ax(), ncol=0), E, "ncol must be >= 1, got 0"),
    (lambda: ps.status_legend(ax(), fontsize=-1), E, "fontsize must be a number of points above 0"),
    (lambda: ps.status_legend(ax(), fontsize="huge"), E, "unknown fontsize 'huge'"),
    (lambda: ps.status_legend(ax(), labels={"open": 5}), E, "labels must be a dict from status to text"),
    (lambda: ps.node_status(5, "A"), E, "state must be a SearchState"),
    (lambda: ps.node_status(None, ["A"]), E, "which cannot be a node"),
    (lambda: ps.statuses_for(5, None), E, "nodes must be a list, got 5"),
    (lambda: ps.statuses_for(["A"], None, path="AB"), E, "path must be a list, got 'AB'"),
    (lambda: ps.graph_layout(GRID), E, "graph_layout draws a lecturekit Graph"),
    (lambda: ps.graph_layout(AF, seed=-1), E, "seed must be >= 0, got -1"),
    (lambda: ps.graph_layout(AF, seed=1.5), E, "seed must be a whole number, got 1.5"),
    (lambda: ps.replan_flags(None), E, "state must be a ReplanState, got None"),
    (lambda: ps.replan_values(AF_STATE), E, "state must be a ReplanState"),
    (lambda: ps.draw_replan(AF), E, "draw_replan draws a replanner on a GridMap, got Graph"),
    (lambda: ps.draw_replan(GRID, ax=ax(), algorithm="astar"), E, "unknown algorithm 'astar'"),
    (lambda: ps.draw_replan(GRID, ax=ax(), state=OTHER_REPLAN), E, "state comes from a planner on a 3x4 grid, but this drawing is of a 3x3 grid"),
    (lambda: ps.draw_replan(GRID, ax=ax(), true_grid=GridMap.from_text("S.\n.G")), E, "true_grid must be a GridMap of the drawing's shape"),
    (lambda: ps.draw_replan(GRID, ax=ax(), trail=[(7, 7)]), NodeNotFoundError, "trail: cell (7, 7) is not a cell"),
    (lambda: ps.draw_replan(GRID, ax=ax()).update(None), E, "state must be a ReplanState, got None"),
    (lambda: ps.draw_replan(GRID, ax=ax()).update(REPLAN, show_values="yes"), E, "show_values must be True or False"),
]


@pytest.mark.parametrize("call,error,phrase", CATALOGUE)
def test_bad_input_is_refused_with_a_message(call, error, phrase):
    with pytest.raises(error) as info:
        call()
    assert type(info.value) is error, f"raised {type(info.value).__name__}, not {error.__name__}"
    assert isinstance(info.value, LecturekitError)
    assert phrase in str(info.value), str(info.value)


def test_the_catalogue_is_big_enough():
    assert len(CATALOGUE) >= 100


# ---------------------------------------------------------------------- garbage
GARBAGE = [None, "x", "nan", -1, 0, 1e-200, -1e-300, 1e120, 1e308, NaN, INF, -INF, 10**400, True,
           [], (), {}, np.array([]), np.float64("nan"), np.int64(5), np.array([NaN]), [1, 2, 3],
           [[1, 2], [3]], np.array([[1.0, 2.0], [3.0, 4.0]]), 1j, object(), lambda: 0]


def _entry_points():
    """name -> (callable, positional arguments, keyword arguments) that work."""
    table = C.coefficient_table()
    comparison = why_cubic()
    poly = PolynomialSegment([1, 2], 1)
    conditions = list(fit_report(0, 1, 1, 1).conditions)
    return {
        "cubic": (cubic, [20, 68, 4, 0, 0, 0], {}),
        "quintic": (quintic, [20, 68, 4, 0, 0, 0, 0, 0], {}),
        "via_points": (via_points, [[20, 50, 68], [0, 2, 4], "heuristic", 0, 0], {}),
        "joint_trajectory": (joint_trajectory, [[[0, 45, 90], [90, 60, 0]], [0, 1, 3], "smooth", 0, 0], {}),
        "fit_report": (fit_report, [20, 68, 4, 3, 0, 0], {}),
        "why_cubic": (why_cubic, [20, 68, 4, (1, 2, 3)], {}),
        "PolynomialSegment": (PolynomialSegment, [[20, 0, 9, -1.5], 4, 0], {}),
        "PiecewiseTrajectory": (PiecewiseTrajectory, [[cubic(0, 1, 1), cubic(1, 2, 1, t0=1)], "stop"], {}),
        "JointTrajectory": (JointTrajectory, [[cubic(0, 1, 1), cubic(1, 2, 1)]], {}),
        "CoefficientTable": (CoefficientTable, [table.rows], {}),
        "CoefficientTable[]": (table.__getitem__, [0], {}),
        "FitComparison": (FitComparison, [list(comparison)], {}),
        "FitComparison[]": (comparison.__getitem__, [0], {}),
        "FitReport": (FitReport, [1, poly, conditions, 2], {}),
        "position": (C.position, [2], {}),
        "velocity": (C.velocity, [2], {}),
        "acceleration": (C.acceleration, [2], {}),
        "sample": (C.sample, [0.1], {}),
        "time_grid": (C.time_grid, [0.1], {}),
        "joint position": (TWO.position, [0.5], {}),
        "joint sample": (TWO.sample, [0.1], {}),
        "TwoLinkArm": (TwoLinkArm, [1.0, 1.0], {}),
        "forward": (ARM.forward, [30, 40], {}),
        "joints": (ARM.joints, [30, 40], {}),
        "reachable": (ARM.reachable, [1, 1], {}),
        "inverse": (ARM.inverse, [1, 1, "up"], {}),
        "inverse_both": (ARM.inverse_both, [1, 1], {}),
        "end_effector_path": (ARM.end_effector_path, [MOVE, 0.5], {}),
        "plan_via": (ARM.plan_via, [[(1.5, 0.5), (-0.5, 1.5)], [0, 2], "up", "heuristic", 0, 0], {}),
        "visibility_graph": (visibility_graph, [[SQ], (0, 0), (4, 0)], {}),
        "visible": (visible, [(0, 0), (4, 0), [SQ]], {}),
        "segments_cross": (segments_cross, [(0, 0), (2, 2), (0, 2), (2, 0)], {}),
        "point_in_polygon": (point_in_polygon, [(2, 0), SQ], {}),
        "orientation": (orientation, [(0, 0), (1, 0), (0, 1)], {}),
        "polygon_names": (polygon_names, [3], {}),
        "plot_roadmap": (plot_roadmap, [[SQ], ROADMAP, ["S", "A1", "G"], ax(), True], {}),
        "plot_trajectory": (pt.plot_trajectory, [C, [ax(), ax(), ax()], 2.0, True, 0.1, None], {}),
        "set_cursor": (pt.plot_trajectory(C, axes=[ax(), ax(), ax()]).set_cursor, [1.0], {}),
        "plot_arm": (pt.plot_arm, [ARM, 30, 40, ax(), np.array([[1.0, 1.0], [0.0, 2.0]]),
                                   {"P": (1, 1)}, True], {}),
        "set_pose": (pt.plot_arm(ARM, 0, 0, ax=ax()).set_pose, [30, 40], {}),
        "arm_animation_html": (pt.arm_animation_html, [ARM, MOVE, 8, 2, 20, (2, 2), None], {}),
        "node_status": (ps.node_status, [AF_STATE, "A", ()], {}),
        "statuses_for": (ps.statuses_for, [["A", "B"], AF_STATE, ["A"]], {}),
        "graph_layout": (ps.graph_layout, [AF, 1], {}),
        "draw_graph": (ps.draw_graph, [AF, ax(), AF_STATE, AF_RUN.path, True,
                                       True, False], {}),
        "GraphArtists.update": (ps.draw_graph(AF, ax=ax()).update,
                                [AF_STATE, AF_RUN.path], {}),
        "grid_rgba": (ps.grid_rgba, [GRID, GRID_STATE, GRID_RUN.path], {}),
        "draw_grid": (ps.draw_grid, [GRID, ax(), GRID_STATE, None, GRID_RUN.path],
                      {"start": (0, 0), "goal": (2, 2), "legend": False}),
        "GridArtists.update": (ps.draw_grid(GRID, ax=ax()).update,
                               [GRID_STATE, np.zeros((3, 3)), GRID_RUN.path,
                                (0, 0), (2, 2)], {}),
        "cell_status": (ps.draw_grid(GRID, ax=ax()).cell_status, [(0, 1)], {}),
        "status_legend": (ps.status_legend, [ax(), "graph", None, "upper center", None, 7, None], {}),
        "replan_flags": (ps.replan_flags, [REPLAN], {}),
        "replan_values": (ps.replan_values, [REPLAN], {}),
        "draw_replan": (ps.draw_replan, [GRID, ax(), REPLAN],
                        {"true_grid": GRID, "trail": [(0, 0)], "show_values": True,
                         "legend": False, "algorithm": "dstar_lite"}),
        "ReplanArtists.update": (ps.draw_replan(GRID, ax=ax()).update,
                                 [REPLAN, None, [(0, 0)], False], {}),
    }


def _finite(result, depth=0) -> bool:
    """Numbers in a result (floats, arrays, tuples of them) are finite."""
    if depth > 3 or isinstance(result, (bool, np.bool_, str)):
        return True
    if isinstance(result, (int, float, np.number)):
        return bool(np.isfinite(result))
    if isinstance(result, np.ndarray):
        return result.dtype.kind not in "fc" or bool(np.isfinite(result).all())
    if isinstance(result, tuple):
        return all(_finite(x, depth + 1) for x in result)
    return True


def test_garbage_in_every_argument():
    """Each garbage value in each argument: a finite result or a lecturekit error, nothing else."""
    wrong = []
    for name, (function, args, kwargs) in _entry_points().items():
        function(*args, **kwargs)  # the base call works
        slots = [(i, None) for i in range(len(args))] + [(None, k) for k in kwargs]
        for index, key in slots:
            for garbage in GARBAGE:
                call_args, call_kwargs = list(args), dict(kwargs)
                if key is None:
                    call_args[index] = garbage
                else:
                    call_kwargs[key] = garbage
                where = f"{name}: argument {key or index} = {garbage!r:.40}"
                try:
                    with warnings.catch_warnings():
                        warnings.simplefilter("error")  # no overflow warnings either
                        result = function(*call_args, **call_kwargs)
                except LecturekitError:
                    continue
                except Exception as error:  # noqa: BLE001 - that is what this test looks for
                    wrong.append(f"{where}: {type(error).__name__}: {error}")
                else:
                    if not _finite(result):
                        wrong.append(f"{where}: returned non-finite {result!r:.80}")
                finally:
                    plt.close("all")
    assert not wrong, "\n".join(wrong)


# ---------------------------------------------------------------------- the limits hold
def test_the_limits_are_accepted():
    for tf in (1e-6, 1e6):
        for traj in (cubic(20, 68, tf), quintic(20, 68, tf)):
            assert traj.position(tf) == 68.0 and traj.velocity(tf) == 0.0
            assert math.isfinite(traj.peak_acceleration.value)
    late = cubic(20, 68, 4, t0=4e6)  # |t0| = 1e6 tf exactly
    assert late.position(4e6 + 4) == 68.0 and late.position(4e6) == 20.0
    assert late.position(4e6 + 2) == pytest.approx(44.0)
    assert len(C.time_grid(4 / 1_000_000)) == 1_000_001
    assert len(C.time_grid(4.0)) == 2  # dt equal to the duration: the two ends
    assert via_points([0, 1, 2], [0, 1e-6, 2e-6]).position(1e-6) == 1.0
    slow = cubic(0, 1, 1e5)  # a3 = -2e-15 matters over 1e5 s: it is not written as 0
    assert "-2e-15" in str(slow.coefficient_table()) and "2e-15 t³" in slow.equations
    arm = TwoLinkArm(1e6, 1.0)
    t1, t2 = arm.inverse(1e6, 0.5)
    assert np.allclose(arm.forward(t1, t2), (1e6, 0.5), rtol=0, atol=1e-6)
    tiny = TwoLinkArm(1e-100, 1e-100)
    assert np.allclose(tiny.forward(*tiny.inverse(1e-100, 1e-100)), (1e-100, 1e-100), rtol=1e-9)


@pytest.mark.parametrize("scale", [1e-6, 1e-3, 1.0, 1e3, 1e9])
def test_the_roadmap_does_not_depend_on_the_unit(scale):
    obstacles = [[(2, 1), (4, 1.5), (3, 4)], [(5, 0.5), (6.5, 0.5), (6.5, 3.5), (5, 3.5)]]
    start, goal = (0.5, 3.0), (9.8, 3.2)

    def scaled(points):
        return [(x * scale, y * scale) for x, y in points]

    reference = visibility_graph(obstacles, start, goal)
    g = visibility_graph([scaled(p) for p in obstacles], scaled([start])[0], scaled([goal])[0])
    assert sorted((u, v) for u, v, _ in g.edges()) == sorted((u, v) for u, v, _ in reference.edges())
    assert astar(g, "S", "G").path == astar(reference, "S", "G").path


def test_numpy_input_is_accepted():
    polygons = np.array([SQ], dtype=float)
    g = visibility_graph(polygons, np.array([0.0, 0.0]), np.array([4.0, 0.0]))
    assert g.nodes == ROADMAP.nodes
    assert cubic(np.float32(20), np.int64(68), np.array(4.0)).coefficients == (20.0, 0.0, 9.0, -1.5)
