"""Several segments (via points) and several joints."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from lecturekit._validate import choice as _choice
from lecturekit._validate import finite as _finite
from lecturekit._validate import finite_array as _finite_array
from lecturekit._validate import items as _items
from lecturekit._validate import shown as _shown
from lecturekit.errors import InvalidInputError
from lecturekit.trajectory.base import CoefficientRow, Peak, Trajectory
from lecturekit.trajectory.checks import (
    _FIX_ANGLE,
    _FIX_VELOCITY,
    _MAX_DURATION,
    _MIN_DURATION,
    MODES,
    _check_start,
)
from lecturekit.trajectory.polynomial import CubicTrajectory, PolynomialSegment
from lecturekit.trajectory.text import fmt


# --------------------------------------------------------------------------
# several segments, several joints
# --------------------------------------------------------------------------
class PiecewiseTrajectory(Trajectory):
    """Polynomial segments joined end to end, e.g. the cubics through via points.

    At an interior via point the later segment is used, at ``tf`` the last
    one. Build one with :func:`via_points`, or from contiguous
    :class:`PolynomialSegment` objects.

    Parameters
    ----------
    segments : sequence of PolynomialSegment
        Each one starts where the previous one ends.
    mode : str, optional
        How the via velocities were chosen (for display).
    """

    def __init__(self, segments: Sequence[PolynomialSegment], mode: str | None = None):
        fix = "build them with cubic(..., t0=...) or use via_points()"
        segments = tuple(_items("segments", segments, fix))
        if not segments or not all(isinstance(s, PolynomialSegment) for s in segments):
            raise InvalidInputError(
                f"segments must be a non-empty list of PolynomialSegment, got "
                f"{_shown(segments)}; {fix}"
            )
        if mode is not None and not isinstance(mode, str):
            raise InvalidInputError(
                f"mode must be a str naming how the via velocities were chosen (or None), got "
                f"{_shown(mode)}; e.g. mode='stop'"
            )
        for before, after in zip(segments, segments[1:], strict=False):
            gap = abs(before.tf - after.t0)
            tolerance = (1e-9 * min(before.duration, after.duration)
                         + 4 * float(np.spacing(max(abs(before.tf), abs(after.t0)))))
            if not gap <= tolerance:
                raise InvalidInputError(
                    f"segments must be contiguous, but one ends at t = {before.tf!r} s and the "
                    f"next starts at t = {after.t0!r} s; give each segment t0 = previous tf"
                )
        self.segments: tuple[PolynomialSegment, ...] = segments
        self.mode = mode
        self._t0 = segments[0].t0
        self._tf = segments[-1].tf
        self._duration = self._tf - self._t0
        self._knots = np.array([s.t0 for s in segments] + [self._tf])

    @property
    def knots(self) -> np.ndarray:
        """Times of the start, the via points and the end, in seconds."""
        return self._knots.copy()

    @property
    def times(self) -> np.ndarray:
        """Same as :attr:`knots`."""
        return self.knots

    def _boundary(self, order: int) -> np.ndarray:
        starts = [float(s._evaluate(np.array([s.t0]), order)[0]) for s in self.segments]
        last = self.segments[-1]
        return np.array(starts + [float(last._evaluate(np.array([last.tf]), order)[0])])

    @property
    def angles(self) -> np.ndarray:
        """θ at every knot in degrees (the via points)."""
        return self._boundary(0)

    @property
    def via_velocities(self) -> np.ndarray:
        """θ̇ at every knot in deg/s, the ends included."""
        return self._boundary(1)

    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:
        last = len(self.segments) - 1
        index = np.clip(np.searchsorted(self._knots, t, side="right") - 1, 0, last)
        out = np.empty(t.shape)
        for i, segment in enumerate(self.segments):
            mask = index == i
            if mask.any():
                out[mask] = segment._evaluate(t[mask], order)
        return out

    def _extreme(self, order: int) -> Peak:
        peaks = [segment._extreme(order) for segment in self.segments]
        return max(peaks, key=lambda p: p.value)  # max keeps the first of equals

    def _rows(self) -> list[CoefficientRow]:
        return [
            CoefficientRow(1, number, s.t0, s.tf, s.coefficients)
            for number, s in enumerate(self.segments, start=1)
        ]

    def __repr__(self) -> str:
        angles = ", ".join(fmt(a) for a in self.angles)
        times = ", ".join(fmt(t) for t in self._knots)
        mode = f", mode={self.mode!r}" if self.mode else ""
        return (
            f"PiecewiseTrajectory({len(self.segments)} segments through angles [{angles}] "
            f"at times [{times}]{mode})"
        )


class JointTrajectory(Trajectory):
    """One trajectory per joint over the same time span (independent joint control).

    ``position``, ``velocity`` and ``acceleration`` return arrays shaped
    ``(len(t), n_joints)`` (``(n_joints,)`` for a single time); so does
    :meth:`sample`. Peaks are arrays with one entry per joint.

    Parameters
    ----------
    joints : sequence of single-joint trajectories
        E.g. two :func:`cubic` moves with the same ``t0`` and ``tf``.

    Examples
    --------
    >>> from lecturekit.trajectory import cubic
    >>> arm_move = JointTrajectory([cubic(0, 90, 2), cubic(30, -30, 2)])
    >>> arm_move.n_joints, arm_move.position(2).tolist()
    (2, [90.0, -30.0])
    >>> arm_move.sample(0.5).theta.shape
    (5, 2)
    """

    def __init__(self, joints: Sequence[Trajectory]):
        fix = "give e.g. [cubic(...), cubic(...)] or use joint_trajectory()"
        joints = tuple(_items("joints", joints, fix))
        if not joints or not all(
            isinstance(j, Trajectory) and not isinstance(j, JointTrajectory) for j in joints
        ):
            raise InvalidInputError(
                f"joints must be a non-empty list of single-joint trajectories, got "
                f"{_shown(joints)}; {fix}"
            )
        first = joints[0]
        for number, joint in enumerate(joints[1:], start=2):
            tolerance = (1e-9 * min(first.duration, joint.duration)
                         + 4 * float(np.spacing(max(abs(first.t0), abs(first.tf)))))
            if not (abs(joint.t0 - first.t0) <= tolerance
                    and abs(joint.tf - first.tf) <= tolerance):
                raise InvalidInputError(
                    f"every joint must span the same time, but joint 1 runs "
                    f"{fmt(first.t0)}..{fmt(first.tf)} s and joint {number} runs "
                    f"{fmt(joint.t0)}..{fmt(joint.tf)} s; give all joints the same t0 and tf"
                )
        self.joints: tuple[Trajectory, ...] = joints
        self._t0, self._tf, self._duration = first.t0, first.tf, first.duration

    @property
    def n_joints(self) -> int:
        """Number of joints."""
        return len(self.joints)

    @property
    def mode(self) -> str | None:
        """The via-point mode shared by the joints (None if they differ or have none)."""
        modes = {getattr(j, "mode", None) for j in self.joints}
        return modes.pop() if len(modes) == 1 else None

    @property
    def knots(self) -> np.ndarray:
        """Times of the start, the via points and the end (of every joint), in seconds."""
        return np.unique(np.concatenate([j.knots for j in self.joints]))

    @property
    def angles(self) -> np.ndarray:
        """θ at every knot in degrees, shaped ``(len(knots), n_joints)``."""
        return self._evaluate(self.knots, 0)

    @property
    def via_velocities(self) -> np.ndarray:
        """θ̇ at every knot in deg/s, shaped ``(len(knots), n_joints)``."""
        return self._evaluate(self.knots, 1)

    def _evaluate(self, t: np.ndarray, order: int) -> np.ndarray:
        return np.stack([joint._evaluate(t, order) for joint in self.joints], axis=-1)

    def _extreme(self, order: int) -> Peak:
        peaks = [joint._extreme(order) for joint in self.joints]
        return Peak(np.array([p.value for p in peaks]), np.array([p.t for p in peaks]))

    def _rows(self) -> list[CoefficientRow]:
        return [
            row._replace(joint=number)
            for number, joint in enumerate(self.joints, start=1)
            for row in joint._rows()
        ]

    def __repr__(self) -> str:
        inner = ", ".join(repr(j) for j in self.joints)
        return f"JointTrajectory({self.n_joints} joints: {inner})"


def _via_velocities(
    angles: np.ndarray, times: np.ndarray, mode: str, v0: float, vf: float
) -> np.ndarray:
    """Velocity at every knot (deg/s) for the given mode; the ends are v0 and vf."""
    velocities = np.empty(len(angles))
    velocities[0], velocities[-1] = v0, vf
    if len(angles) == 2:
        return velocities
    with np.errstate(all="ignore"):  # an overflow shows as inf or nan, refused below
        _interior_velocities(velocities, angles, times, mode, v0, vf)
    bad = np.flatnonzero(~np.isfinite(velocities))
    if bad.size:
        i = int(bad[0])
        raise InvalidInputError(
            f"the velocity at via point {i} (angles[{i}] = {float(angles[i])!r} at times[{i}] = "
            f"{float(times[i])!r} s) overflows: the angles change too much for the times between "
            "them; give smaller angles or times further apart"
        )
    return velocities


def _interior_velocities(
    velocities: np.ndarray, angles: np.ndarray, times: np.ndarray, mode: str, v0: float,
    vf: float,
) -> None:
    """Fill in the velocities at the interior knots (the ends are set)."""
    durations = np.diff(times)
    changes = np.diff(angles)
    if mode == "stop":
        velocities[1:-1] = 0.0
    elif mode == "heuristic":
        slopes = changes / durations
        before, after = slopes[:-1], slopes[1:]
        same_direction = (np.sign(before) == np.sign(after)) & (before != 0)
        velocities[1:-1] = np.where(same_direction, (before + after) / 2, 0.0)
    else:  # "smooth": θ̈ continuous at each interior knot i
        # T_i v_{i-1} + 2 (T_{i-1} + T_i) v_i + T_{i-1} v_{i+1}
        #     = 3 (Δ_{i-1} T_i / T_{i-1} + Δ_i T_{i-1} / T_i)
        before_t, after_t = durations[:-1], durations[1:]
        rhs = 3 * (changes[:-1] * after_t / before_t + changes[1:] * before_t / after_t)
        rhs[0] -= after_t[0] * v0
        rhs[-1] -= before_t[-1] * vf
        size = len(rhs)
        matrix = np.diag(2 * (before_t + after_t))
        matrix[np.arange(size - 1), np.arange(1, size)] = before_t[:-1]
        matrix[np.arange(1, size), np.arange(size - 1)] = after_t[1:]
        velocities[1:-1] = np.linalg.solve(matrix, rhs) if np.isfinite(rhs).all() else np.nan


def _check_times(times: Any, count: int, what: str) -> np.ndarray:
    times = _finite_array("times", times, "give one time in seconds per point")
    if times.ndim != 1:
        raise InvalidInputError(
            f"times must be a flat list of seconds, got shape {times.shape}; "
            "all joints share one list of times"
        )
    if len(times) != count:
        raise InvalidInputError(
            f"{what} has {count} values but times has {len(times)}; give one time per {what} value"
        )
    if count < 2:
        raise InvalidInputError(
            f"a trajectory needs at least 2 points (a start and a goal), got {count}; "
            "add the goal angle and its time"
        )
    if not (times[1:] > times[:-1]).all():
        i = int(np.flatnonzero(times[1:] <= times[:-1])[0]) + 1
        raise InvalidInputError(
            f"times must be strictly increasing, but times[{i}] = {float(times[i])!r} does not "
            f"come after times[{i - 1}] = {float(times[i - 1])!r}; list the times in order, "
            "in seconds"
        )
    with np.errstate(over="ignore"):
        steps = np.diff(times)
    for i, step in enumerate(steps.tolist()):
        what = f"times[{i + 1}] - times[{i}] = {step!r} s"
        if step < _MIN_DURATION:
            raise InvalidInputError(
                f"{what} is too short: each segment must last at least {_MIN_DURATION:g} s "
                f"(a shorter one makes the coefficients, which scale like 1/T³, overflow); "
                "space the times further apart"
            )
        if step > _MAX_DURATION:
            raise InvalidInputError(
                f"{what} is too long: each segment may last at most {_MAX_DURATION:g} s "
                "(about 11.6 days); give the times in seconds, closer together"
            )
        _check_start(f"times[{i}]", float(times[i]), step, f"times[{i + 1}] - times[{i}]",
                     "measure the times from the start of the move (times[0] = 0)")
    return times


def _one_joint(
    angles: np.ndarray, times: np.ndarray, mode: str, v0: float, vf: float
) -> PiecewiseTrajectory:
    velocities = _via_velocities(angles, times, mode, v0, vf)
    segments = []
    for i in range(len(angles) - 1):
        try:
            segments.append(CubicTrajectory(angles[i], angles[i + 1], times[i + 1] - times[i],
                                            velocities[i], velocities[i + 1], t0=times[i]))
        except InvalidInputError as error:
            raise InvalidInputError(
                f"segment {i + 1} (times[{i}] = {float(times[i])!r} s to times[{i + 1}] = "
                f"{float(times[i + 1])!r} s): {error}"
            ) from None
    return PiecewiseTrajectory(segments, mode=mode)


def via_points(
    angles: Sequence[float],
    times: Sequence[float],
    mode: str = "heuristic",
    v0: float = 0.0,
    vf: float = 0.0,
) -> PiecewiseTrajectory:
    """Cubics through every via point of one joint, one cubic per segment.

    Each segment is a :func:`cubic` from one via angle to the next. The modes
    choose the velocity at the interior via points:

    ``"stop"``
        the joint rests at every via point (θ̇ = 0).
    ``"heuristic"``
        Craig's rule: the average of the slopes of the two adjacent segments,
        or 0 where the slope changes sign or either slope is 0. θ̇ is
        continuous, θ̈ jumps.
    ``"smooth"``
        the velocities that make θ̈ continuous too (a tridiagonal linear
        system, solved with numpy), given ``v0`` and ``vf``.

    Parameters
    ----------
    angles : sequence of float
        Angles in degrees, start, via points, goal (at least 2).
    times : sequence of float
        When each angle is reached, in seconds, strictly increasing.
    mode : {"heuristic", "stop", "smooth"}
    v0, vf : float, optional
        Velocities at the start and the goal in deg/s.

    Returns
    -------
    PiecewiseTrajectory
        with ``.segments``, ``.via_velocities``, ``.coefficient_table()``.

    Raises
    ------
    InvalidInputError
        Unknown mode, mismatched lengths, fewer than 2 points, times not
        strictly increasing, non-finite values, or a 2-D ``angles`` (use
        :func:`joint_trajectory` for several joints).

    Examples
    --------
    >>> traj = via_points([20, 50, 68], [0, 2, 4], mode="heuristic")
    >>> traj.via_velocities.tolist()
    [0.0, 12.0, 0.0]
    >>> traj.position(2), traj.velocity(2)
    (50.0, 12.0)
    >>> via_points([20, 50, 20], [0, 2, 4]).via_velocities.tolist()  # slope changes sign
    [0.0, 0.0, 0.0]
    """
    mode = _choice("mode", mode, MODES)
    angles = _finite_array("angles", angles, _FIX_ANGLE)
    if angles.ndim != 1:
        raise InvalidInputError(
            f"angles must be one flat list of degrees for one joint, got shape {angles.shape}; "
            "for several joints use joint_trajectory(angles_per_joint, times)"
        )
    times = _check_times(times, len(angles), "angles")
    v0 = _finite("v0", v0, _FIX_VELOCITY)
    vf = _finite("vf", vf, _FIX_VELOCITY)
    return _one_joint(angles, times, mode, v0, vf)


def _per_joint(name: str, value: Any, count: int) -> np.ndarray:
    values = _finite_array(name, value, _FIX_VELOCITY)
    if values.ndim == 0:
        return np.full(count, float(values))
    if values.shape != (count,):
        raise InvalidInputError(
            f"{name} must be one number or one per joint ({count}), got {value!r}; "
            f"give {count} velocities in deg/s"
        )
    return values


def joint_trajectory(
    angles_per_joint: Sequence[Sequence[float]],
    times: Sequence[float],
    mode: str = "heuristic",
    v0: float | Sequence[float] = 0.0,
    vf: float | Sequence[float] = 0.0,
) -> JointTrajectory:
    """Via-point cubics for several joints that share the times.

    Parameters
    ----------
    angles_per_joint : 2-D array-like, shape (n_joints, n_points)
        One row of angles in degrees per joint: ``[[θ1 at each point], [θ2 ...]]``.
    times : sequence of float
        When the points are reached, in seconds, strictly increasing.
    mode : {"heuristic", "stop", "smooth"}
        See :func:`via_points`.
    v0, vf : float or sequence of float, optional
        Start and end velocities in deg/s, one for all joints or one per joint.

    Returns
    -------
    JointTrajectory
        ``position(t)`` etc. are shaped ``(len(t), n_joints)``.

    Examples
    --------
    >>> traj = joint_trajectory([[0, 45, 90], [90, 60, 0]], [0, 1, 3], mode="smooth")
    >>> traj.position([0, 1, 3]).tolist()
    [[0.0, 90.0], [45.0, 60.0], [90.0, 0.0]]
    >>> traj.sample(0.5).theta.shape
    (7, 2)
    """
    mode = _choice("mode", mode, MODES)
    angles = _finite_array("angles_per_joint", angles_per_joint, _FIX_ANGLE)
    if angles.ndim != 2:
        raise InvalidInputError(
            "angles_per_joint must be 2-D, one row of angles per joint, got shape "
            f"{angles.shape}; for one joint use via_points(angles, times)"
        )
    count = angles.shape[0]
    times = _check_times(times, angles.shape[1], "each row of angles_per_joint")
    v0s = _per_joint("v0", v0, count)
    vfs = _per_joint("vf", vf, count)
    return JointTrajectory(
        [_one_joint(angles[j], times, mode, v0s[j], vfs[j]) for j in range(count)]
    )
