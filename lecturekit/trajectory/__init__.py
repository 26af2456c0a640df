"""Joint-space trajectories: the cubic polynomial, the quintic and via points.

The lecture plans a move of one joint from ``theta0`` to ``thetaf`` in ``tf``
seconds with the cubic

    θ(t) = a0 + a1 t + a2 t² + a3 t³,

whose four coefficients are fixed by four conditions: θ(0) = θ0, θ̇(0) = v0,
θ(tf) = θf, θ̇(tf) = vf (v0 = vf = 0 for a move from rest to rest). A via point
splits a move into several cubics that meet at the via point; an arm with n
joints gets one polynomial per joint (independent joint control).

Units are the lecture's: angles in degrees, times in seconds, velocities in
deg/s, accelerations in deg/s². Time inside a polynomial is measured from the
start of its segment, ``t0``; the public methods take absolute time.

All polynomial arithmetic lives in one class, :class:`PolynomialSegment`;
the cubic, the quintic, every via-point segment and every joint of an arm are
built from it. Every trajectory offers the same interface:
``position(t)``, ``velocity(t)``, ``acceleration(t)`` (vectorised over numpy
arrays; a scalar in gives a float out), ``sample(dt)``, ``peak_velocity``,
``peak_acceleration``, ``coefficient_table()``, ``t0``, ``tf``, ``duration``
and ``knots``.

Several joints: :func:`joint_trajectory` takes one row of via angles per joint
and returns a :class:`JointTrajectory` whose values are shaped
``(len(t), n_joints)``. :func:`via_points` is for one joint and refuses a 2-D
array of angles (it names :func:`joint_trajectory` instead).

Examples
--------
>>> traj = cubic(20, 68, 4)
>>> traj.coefficients
(20.0, 0.0, 9.0, -1.5)
>>> traj.position(2), traj.velocity(2), traj.acceleration(4)
(44.0, 18.0, -18.0)

The package's rooms: :mod:`~lecturekit.trajectory.polynomial` (the one
polynomial, the cubic and the quintic), :mod:`~lecturekit.trajectory.via`
(via points, several joints), :mod:`~lecturekit.trajectory.fit` (why at least
a cubic), :mod:`~lecturekit.trajectory.base` (the shared interface),
:mod:`~lecturekit.trajectory.text` (equations and tables) and
:mod:`~lecturekit.trajectory.checks` (input checks and limits).
"""

from __future__ import annotations

from lecturekit.trajectory.base import CoefficientRow, CoefficientTable, Peak, Trajectory, TrajectorySample
from lecturekit.trajectory.checks import MODES
from lecturekit.trajectory.fit import ConditionCheck, FitComparison, FitReport, fit_report, why_cubic
from lecturekit.trajectory.polynomial import (
    CubicTrajectory,
    PolynomialSegment,
    QuinticTrajectory,
    cubic,
    quintic,
)
from lecturekit.trajectory.via import JointTrajectory, PiecewiseTrajectory, joint_trajectory, via_points

__all__ = [
    "MODES",
    "Trajectory",
    "cubic",
    "quintic",
    "via_points",
    "joint_trajectory",
    "fit_report",
    "why_cubic",
    "PolynomialSegment",
    "CubicTrajectory",
    "QuinticTrajectory",
    "PiecewiseTrajectory",
    "JointTrajectory",
    "TrajectorySample",
    "Peak",
    "CoefficientRow",
    "CoefficientTable",
    "ConditionCheck",
    "FitReport",
    "FitComparison",
]
