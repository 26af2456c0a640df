"""The lecture's two-link planar arm: forward and inverse kinematics, joint-space moves.

The base is at the origin, link 1 (length ``l1``) turns by θ1 from the x axis
and link 2 (length ``l2``) by θ2 relative to link 1::

    x = l1 cos θ1 + l2 cos(θ1 + θ2)
    y = l1 sin θ1 + l2 sin(θ1 + θ2)

Angles are in **degrees**, as in the lecture. The end effector reaches the
annulus ``|l1 - l2| <= r <= l1 + l2`` around the base.

The lecture plans the move P1 → P2 (or P1 → P3 → P2) in *joint space*: each
joint follows its own cubic, and the end effector then traces a curve, not
the straight segment between the points. :meth:`TwoLinkArm.plan_via` builds
that move, :meth:`TwoLinkArm.end_effector_path` shows the curve.

Examples
--------
>>> arm = TwoLinkArm(1.0, 1.0)
>>> [round(v, 12) for v in arm.forward(90, -90)]
[1.0, 1.0]
>>> [round(v, 9) for v in arm.inverse(1.0, 1.0, elbow="down")]
[0.0, 90.0]
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, NamedTuple

import numpy as np

from lecturekit._format import number as _fmt
from lecturekit._validate import choice, finite_array, positive
from lecturekit.errors import InvalidInputError, UnreachablePointError
from lecturekit.trajectory import JointTrajectory, Trajectory, joint_trajectory

__all__ = ["TwoLinkArm", "IKSolutions", "ELBOWS"]

#: The two inverse-kinematics branches.
ELBOWS = ("up", "down")

_FIX_JOINT = "give the joint angle in degrees as a finite number"
_FIX_POINT = "give the point's coordinates as finite numbers, in the units of the link lengths"

#: Link lengths lie between these (in any one unit): far outside, the squares in
#: the inverse kinematics over- or underflow.
_MIN_LENGTH, _MAX_LENGTH = 1e-100, 1e100
#: The longer link may be at most this many times the shorter one: the inverse
#: kinematics loses about log10(ratio) of its 16 digits to cancellation.
_MAX_RATIO = 1e6


class IKSolutions(NamedTuple):
    """Both inverse-kinematics solutions, each a pair (theta1, theta2) in degrees."""

    up: tuple[Any, Any]
    down: tuple[Any, Any]


def _scalar_or_array(value: np.ndarray) -> Any:
    return float(value) if value.ndim == 0 else value


class TwoLinkArm:
    """A planar arm with two revolute joints.

    Parameters
    ----------
    l1, l2 : float
        Link lengths, > 0 (any length unit; points use the same unit), from
        1e-100 to 1e100, the longer at most 1e6 times the shorter (beyond
        that the inverse kinematics loses its precision to cancellation).

    Examples
    --------
    >>> arm = TwoLinkArm(2.0, 1.0)
    >>> arm.reach
    (1.0, 3.0)
    >>> arm.joints(0, 90).tolist()
    [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0]]
    """

    def __init__(self, l1: float, l2: float):
        lengths = []
        for name, value in (("l1", l1), ("l2", l2)):
            fix = f"give the length of link {name[1]}, e.g. 1.0"
            length = positive(name, value, "length units", fix)
            if not _MIN_LENGTH <= length <= _MAX_LENGTH:
                raise InvalidInputError(
                    f"{name} = {length!r} is outside the link lengths lecturekit computes with, "
                    f"{_MIN_LENGTH:g} to {_MAX_LENGTH:g} (their squares would over- or "
                    f"underflow); {fix} (choose a unit that keeps the lengths near 1)"
                )
            lengths.append(length)
        self._l1, self._l2 = lengths
        ratio = max(lengths) / min(lengths)
        if ratio > _MAX_RATIO:
            raise InvalidInputError(
                f"l1 = {self._l1!r} and l2 = {self._l2!r} differ by a factor of {ratio:.3g}, more "
                f"than {_MAX_RATIO:g}: next to the longer link the shorter one is lost in rounding "
                "and the inverse kinematics would be wrong; give links of comparable length"
            )

    @property
    def l1(self) -> float:
        """Length of link 1."""
        return self._l1

    @property
    def l2(self) -> float:
        """Length of link 2."""
        return self._l2

    @property
    def reach(self) -> tuple[float, float]:
        """(inner, outer) radius of the workspace annulus: |l1 - l2| and l1 + l2."""
        return abs(self._l1 - self._l2), self._l1 + self._l2

    def __repr__(self) -> str:
        return f"TwoLinkArm(l1={_fmt(self._l1)}, l2={_fmt(self._l2)})"

    # kinematics -----------------------------------------------------------
    @staticmethod
    def _pair(names: tuple[str, str], first: Any, second: Any, fix: str) -> list[np.ndarray]:
        """Two checked arrays of one shape (theta1/theta2 or x/y)."""
        a = finite_array(names[0], first, fix)
        b = finite_array(names[1], second, fix)
        try:
            return np.broadcast_arrays(a, b)
        except ValueError:
            raise InvalidInputError(
                f"{names[0]} (shape {a.shape}) and {names[1]} (shape {b.shape}) must have the "
                f"same shape; give one {names[1]} per {names[0]}"
            ) from None

    def _angles(self, theta1: Any, theta2: Any) -> list[np.ndarray]:
        return [np.deg2rad(a) for a in self._pair(("theta1", "theta2"), theta1, theta2,
                                                   _FIX_JOINT)]

    def forward(self, theta1: Any, theta2: Any) -> tuple[Any, Any]:
        """End-effector position (x, y) for joint angles in degrees.

        Vectorised: arrays of angles give arrays of x and y.

        Examples
        --------
        >>> arm = TwoLinkArm(1.0, 1.0)
        >>> arm.forward(0, 0)
        (2.0, 0.0)
        >>> x, y = arm.forward([0, 180], [0, 0])
        >>> x.round(12).tolist()
        [2.0, -2.0]
        """
        first, second = self._angles(theta1, theta2)
        x = self._l1 * np.cos(first) + self._l2 * np.cos(first + second)
        y = self._l1 * np.sin(first) + self._l2 * np.sin(first + second)
        return _scalar_or_array(x), _scalar_or_array(y)

    def joints(self, theta1: Any, theta2: Any) -> np.ndarray:
        """Base, elbow and end-effector points, shaped ``(..., 3, 2)``, for drawing.

        ``points[..., 0, :]`` is the base (0, 0), ``[..., 1, :]`` the elbow,
        ``[..., 2, :]`` the end effector.
        """
        first, second = self._angles(theta1, theta2)
        elbow = self._l1 * np.stack([np.cos(first), np.sin(first)], axis=-1)
        tip = elbow + self._l2 * np.stack([np.cos(first + second), np.sin(first + second)], -1)
        return np.stack([np.zeros_like(elbow), elbow, tip], axis=-2)

    def _points(self, x: Any, y: Any) -> list[np.ndarray]:
        return self._pair(("x", "y"), x, y, _FIX_POINT)

    def reachable(self, x: Any, y: Any) -> Any:
        """True where the point lies in the workspace annulus (bool or bool array)."""
        xs, ys = self._points(x, y)
        inner, outer = self.reach
        tolerance = 1e-9 * outer
        with np.errstate(over="ignore"):  # beyond float range: inf, out of reach
            distance = np.hypot(xs, ys)
        inside = (distance >= inner - tolerance) & (distance <= outer + tolerance)
        return bool(inside) if inside.ndim == 0 else inside

    def inverse(self, x: Any, y: Any, elbow: str = "up") -> tuple[Any, Any]:
        """Joint angles (theta1, theta2) in degrees that put the end effector at (x, y).

        Parameters
        ----------
        x, y : float or array-like
            The point(s).
        elbow : {"up", "down"}
            Which of the two solutions: ``"up"`` has θ2 ≤ 0 (the elbow lies to
            the left of the line from the base to the point, i.e. above it for a
            point to the right of the base), ``"down"`` has θ2 ≥ 0.

        Returns
        -------
        (theta1, theta2)
            Floats, or arrays for array input; theta1 in (-180, 180],
            theta2 in [-180, 180].

        Raises
        ------
        UnreachablePointError
            If a point lies outside the annulus ``|l1 - l2| <= r <= l1 + l2``.

        Examples
        --------
        >>> arm = TwoLinkArm(1.0, 1.0)
        >>> t1, t2 = arm.inverse(1.2, 0.8, elbow="up")
        >>> [round(v, 9) for v in arm.forward(t1, t2)]
        [1.2, 0.8]
        >>> arm.inverse(3, 0)
        Traceback (most recent call last):
        ...
        lecturekit.errors.UnreachablePointError: point (3, 0) is out of reach: ...
        """
        elbow = choice("elbow", elbow, ELBOWS)
        xs, ys = self._points(x, y)
        inner, outer = self.reach
        with np.errstate(over="ignore"):  # beyond float range: inf, out of reach
            distance = np.hypot(xs, ys)
        tolerance = 1e-9 * outer
        outside = (distance < inner - tolerance) | (distance > outer + tolerance)
        if outside.any():
            i = np.flatnonzero(outside.ravel())[0]
            px, py, r = xs.ravel()[i], ys.ravel()[i], distance.ravel()[i]
            raise UnreachablePointError(
                f"point ({_fmt(px)}, {_fmt(py)}) is out of reach: it is {_fmt(r)} from the base, "
                f"but {self!r} reaches only distances from |l1 - l2| = {_fmt(inner)} to "
                f"l1 + l2 = {_fmt(outer)}; choose a point inside that annulus"
            )
        cosine = (distance**2 - self._l1**2 - self._l2**2) / (2 * self._l1 * self._l2)
        cosine = np.clip(cosine, -1.0, 1.0)
        sine = np.sqrt(1.0 - cosine**2) * (1.0 if elbow == "down" else -1.0)
        second = np.arctan2(sine, cosine)
        first = np.arctan2(ys, xs) - np.arctan2(self._l2 * sine, self._l1 + self._l2 * cosine)
        first = np.rad2deg(first)
        first = np.where(first <= -180.0, first + 360.0, np.where(first > 180.0, first - 360.0,
                                                                   first))
        return _scalar_or_array(first), _scalar_or_array(np.rad2deg(second))

    def inverse_both(self, x: Any, y: Any) -> IKSolutions:
        """Both solutions, ``IKSolutions(up=(theta1, theta2), down=(theta1, theta2))``.

        Examples
        --------
        >>> sols = TwoLinkArm(1.0, 1.0).inverse_both(1.0, 1.0)
        >>> [round(v, 9) for v in sols.up], [round(v, 9) for v in sols.down]
        ([90.0, -90.0], [0.0, 90.0])
        """
        return IKSolutions(self.inverse(x, y, elbow="up"), self.inverse(x, y, elbow="down"))

    # moves ----------------------------------------------------------------
    def end_effector_path(self, traj: Any, dt: float = 0.05) -> np.ndarray:
        """End-effector points ``(x, y)`` along a two-joint trajectory, shaped ``(m, 2)``.

        Parameters
        ----------
        traj : JointTrajectory or pair of single-joint trajectories
            θ1 and θ2 in degrees over time, e.g. from :meth:`plan_via` or
            :func:`lecturekit.trajectory.joint_trajectory`.
        dt : float
            Sampling step in seconds; the times are ``traj.time_grid(dt)``
            (both ends included).

        Examples
        --------
        >>> from lecturekit.trajectory import cubic
        >>> arm = TwoLinkArm(1.0, 1.0)
        >>> path = arm.end_effector_path([cubic(0, 90, 2), cubic(90, 0, 2)], dt=1.0)
        >>> path.round(6).tolist()  # the straight line would pass (0.5, 1.5)
        [[1.0, 1.0], [0.707107, 1.707107], [0.0, 2.0]]
        """
        traj = self._two_joints(traj)
        angles = traj.position(traj.time_grid(dt))
        x, y = self.forward(angles[:, 0], angles[:, 1])
        return np.column_stack([x, y])

    @staticmethod
    def _two_joints(traj: Any) -> JointTrajectory:
        if isinstance(traj, (list, tuple)) and traj and all(isinstance(j, Trajectory)
                                                            for j in traj):
            traj = JointTrajectory(traj)
        if not isinstance(traj, JointTrajectory) or traj.n_joints != 2:
            joints = getattr(traj, "n_joints", None)
            got = f"{joints} joints" if joints is not None else repr(traj)
            raise InvalidInputError(
                f"a two-link arm needs a trajectory for 2 joints (theta1, theta2), got {got}; "
                "build one with joint_trajectory([theta1_angles, theta2_angles], times) or "
                "arm.plan_via(points, times)"
            )
        return traj

    def plan_via(
        self,
        points_xy: Sequence[Sequence[float]],
        times: Sequence[float],
        elbow: str = "up",
        mode: str = "heuristic",
        v0: float | Sequence[float] = 0.0,
        vf: float | Sequence[float] = 0.0,
    ) -> JointTrajectory:
        """Plan the lecture's joint-space move through end-effector points, e.g. P1 → P3 → P2.

        Each point is turned into joint angles (inverse kinematics, one elbow
        branch for all points; θ1 is unwrapped so the arm never spins the long
        way round), then each joint gets via-point cubics through its angles.

        Parameters
        ----------
        points_xy : sequence of (x, y)
            Start, via points, goal; at least 2.
        times : sequence of float
            When each point is reached, in seconds, strictly increasing.
        elbow : {"up", "down"}
            The inverse-kinematics branch (see :meth:`inverse`).
        mode : {"heuristic", "stop", "smooth"}
            How via velocities are chosen (see
            :func:`lecturekit.trajectory.via_points`).
        v0, vf : float or pair of float
            Joint velocities at the start and the goal, in deg/s.

        Returns
        -------
        JointTrajectory
            Two joints; pass it to :meth:`end_effector_path` to see the path.

        Examples
        --------
        >>> arm = TwoLinkArm(1.0, 1.0)
        >>> move = arm.plan_via([(1.5, 0.5), (0.6, 1.4), (-0.5, 1.5)], [0, 2, 4])
        >>> move.n_joints, move.knots.tolist()
        (2, [0.0, 2.0, 4.0])
        >>> end = arm.end_effector_path(move, dt=0.1)[-1]
        >>> [round(float(v), 9) for v in end]
        [-0.5, 1.5]
        """
        elbow = choice("elbow", elbow, ELBOWS)
        points = finite_array("points_xy", points_xy, _FIX_POINT)
        if points.ndim != 2 or points.shape[1] != 2:
            raise InvalidInputError(
                f"points_xy must be a list of (x, y) pairs, got shape {points.shape}; "
                "give e.g. [(1.5, 0.5), (0.6, 1.4), (-0.5, 1.5)]"
            )
        if len(points) < 2:
            raise InvalidInputError(
                f"points_xy has {len(points)} point; a move needs at least 2 (a start and a "
                "goal), e.g. [(1.5, 0.5), (-0.5, 1.5)]"
            )
        stamps = finite_array("times", times, "give one time in seconds per point")
        if stamps.ndim == 1 and len(stamps) != len(points):
            raise InvalidInputError(
                f"points_xy has {len(points)} points but times has {len(stamps)}; "
                "give one time per point"
            )
        first, second = self.inverse(points[:, 0], points[:, 1], elbow=elbow)
        first = np.unwrap(first, period=360.0)
        second = np.unwrap(second, period=360.0)
        return joint_trajectory([first, second], times, mode=mode, v0=v0, vf=vf)
