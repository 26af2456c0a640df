"""Drawing trajectories and the two-link arm with matplotlib.

Every function takes ``ax=None`` / ``axes=None``, draws onto what it is given
(or onto a new figure from :func:`matplotlib.pyplot.subplots` when nothing is
given), and returns the artists it made so that a widget can update them. No
function calls ``plt.show()`` or changes pyplot's state otherwise.
:func:`arm_animation_html` draws on a :class:`matplotlib.figure.Figure` that
pyplot never sees, so nothing is left open.
"""

from __future__ import annotations

import hashlib
import itertools
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import matplotlib
import numpy as np
from matplotlib.animation import FuncAnimation
from matplotlib.figure import Figure

from lecturekit._validate import boolean, finite, finite_array, integer, items, positive, shown
from lecturekit.arm import TwoLinkArm
from lecturekit.errors import InvalidInputError
from lecturekit.plotting.style import check_axes as _check_axes
from lecturekit.trajectory import Trajectory

__all__ = [
    "plot_trajectory",
    "plot_arm",
    "arm_animation_html",
    "TrajectoryArtists",
    "ArmArtists",
    "TRAJECTORY_LABELS",
]

#: y-axis labels of the three panels of :func:`plot_trajectory`, with units.
TRAJECTORY_LABELS = (
    r"$\theta$ (deg)",
    r"$\dot{\theta}$ (deg/s)",
    r"$\ddot{\theta}$ (deg/s²)",
)

#: Limits of :func:`arm_animation_html` (the HTML is committed with the notebook).
_FPS = (0.1, 100.0)
_DPI = (10.0, 300.0)
_FIGSIZE = (1.0, 20.0)


def _new_axes(count: int, figsize: tuple[float, float]) -> list:
    import matplotlib.pyplot as plt  # only when the caller gave no axes

    _, axes = plt.subplots(count, 1, sharex=True, figsize=figsize, squeeze=False)
    return list(axes[:, 0])


@dataclass
class TrajectoryArtists:
    """What :func:`plot_trajectory` drew.

    ``lines[panel][joint]`` is the curve of one joint in one panel (panel 0:
    θ, 1: θ̇, 2: θ̈); ``via`` the via-point markers, one per panel and joint;
    ``cursor`` the three vertical time lines (empty without a cursor).
    """

    figure: Any
    axes: tuple
    lines: tuple
    via: tuple = ()
    cursor: tuple = ()
    _t_range: tuple[float, float] = field(default=(0.0, 0.0), repr=False)

    def set_cursor(self, t: float) -> tuple:
        """Move the time cursor to ``t`` seconds (drawing it first if there is none).

        Returns the cursor lines.
        """
        t = _cursor_time(t, *self._t_range)
        if not self.cursor:
            self.cursor = tuple(
                ax.axvline(t, color="0.3", linestyle=":", linewidth=1) for ax in self.axes
            )
        for line in self.cursor:
            line.set_xdata([t, t])
        return self.cursor


def _cursor_time(t: Any, low: float, high: float) -> float:
    """``t`` checked as a time within [low, high] (up to rounding)."""
    t = finite("t", t, "give the cursor time in seconds")
    tolerance = 1e-9 * (high - low) + 4 * float(np.spacing(max(abs(low), abs(high))))
    if not low - tolerance <= t <= high + tolerance:
        raise InvalidInputError(
            f"cursor t = {t!r} s is outside the trajectory's time range "
            f"[{low:g}, {high:g}] s; give a time between t0 and tf"
        )
    return t


def plot_trajectory(
    traj: Trajectory,
    axes: Sequence | None = None,
    cursor: float | None = None,
    via: bool = True,
    dt: float | None = None,
    labels: Sequence[str] | None = None,
) -> TrajectoryArtists:
    """Plot θ, θ̇ and θ̈ of a trajectory in three stacked panels (deg, deg/s, deg/s²).

    Parameters
    ----------
    traj : trajectory
        From :func:`~lecturekit.trajectory.cubic`, ``quintic``, ``via_points``
        or ``joint_trajectory`` (one line per joint).
    axes : sequence of 3 matplotlib Axes, optional
        Where to draw; a new figure with three panels if omitted.
    cursor : float, optional
        Draw a vertical time cursor at this time (seconds); move it later with
        :meth:`TrajectoryArtists.set_cursor` or ``line.set_xdata([t, t])``.
    via : bool
        Mark the start, via points and goal.
    dt : float, optional
        Sampling step in seconds (default: duration / 200).
    labels : sequence of str, optional
        Legend labels, one per joint (default "θ1", "θ2", ... for several joints).

    Returns
    -------
    TrajectoryArtists

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from lecturekit.trajectory import cubic
    >>> art = plot_trajectory(cubic(20, 68, 4), cursor=2.0)
    >>> [ax.get_ylabel().split()[-1] for ax in art.axes]
    ['(deg)', '(deg/s)', '(deg/s²)']
    >>> art.set_cursor(3.0)[0].get_xdata()
    [3.0, 3.0]
    """
    if not isinstance(traj, Trajectory):
        raise InvalidInputError(
            f"traj must be a lecturekit trajectory, got {shown(traj)}; "
            "build one with cubic(), quintic(), via_points() or joint_trajectory()"
        )
    if dt is None:
        dt = traj.duration / 200
    via = boolean("via", via)
    if cursor is not None:
        cursor = finite("cursor", cursor, "give the cursor time in seconds (or None)")
    sample = traj.sample(dt)  # checks dt
    columns = 1 if sample.theta.ndim == 1 else sample.theta.shape[1]
    if labels is None:
        labels = [None] if columns == 1 else [f"θ{j + 1}" for j in range(columns)]
    else:
        labels = items("labels", labels, "give one label (a str) per joint, e.g. ['θ1', 'θ2']")
        if not all(isinstance(label, str) for label in labels):
            raise InvalidInputError(
                f"labels must be strings, got {shown(labels)}; give one label per joint, "
                "e.g. ['θ1', 'θ2']"
            )
    if len(labels) != columns:
        raise InvalidInputError(
            f"labels has {len(labels)} entries but the trajectory has {columns} joints; "
            "give one label per joint"
        )
    if axes is None:
        axes = _new_axes(3, (6.0, 6.5))
    fix = "pass plt.subplots(3, 1)[1] or leave axes out"
    axes = tuple(items("axes", axes, fix))
    if len(axes) != 3:
        raise InvalidInputError(
            f"axes must be 3 matplotlib Axes (θ, θ̇, θ̈), got {len(axes)}; {fix}"
        )
    axes = tuple(_check_axes(f"axes[{i}]", ax, required=True) for i, ax in enumerate(axes))
    if cursor is not None:
        _cursor_time(cursor, traj.t0, traj.tf)
    series = (sample.theta, sample.theta_dot, sample.theta_ddot)
    lines, markers = [], []
    knots = traj.knots
    evaluate = (traj.position, traj.velocity, traj.acceleration)
    for ax, values, name, at in zip(axes, series, TRAJECTORY_LABELS, evaluate, strict=True):
        values = values.reshape(len(sample.t), columns)
        at_knots = np.asarray(at(knots)).reshape(len(knots), columns)
        panel = []
        for j in range(columns):
            (line,) = ax.plot(sample.t, values[:, j], label=labels[j])
            panel.append(line)
            if via:
                (marker,) = ax.plot(knots, at_knots[:, j], "o", color=line.get_color(),
                                    markersize=4, label="_via")
                markers.append(marker)
        lines.append(tuple(panel))
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("t (s)")
    if columns > 1 or labels[0] is not None:
        axes[0].legend(loc="best", fontsize="small")
    artists = TrajectoryArtists(axes[0].figure, axes, tuple(lines), tuple(markers),
                                _t_range=(traj.t0, traj.tf))
    if cursor is not None:
        artists.set_cursor(cursor)
    return artists


def _check_arm(arm: Any) -> None:
    if not isinstance(arm, TwoLinkArm):
        raise InvalidInputError(
            f"arm must be a TwoLinkArm, got {arm!r}; make one with TwoLinkArm(l1, l2)"
        )


def _path_points(arm: TwoLinkArm, path: Any) -> np.ndarray:
    """End-effector points from an (m, 2) array or a two-joint trajectory."""
    is_pair = isinstance(path, (list, tuple)) and all(isinstance(p, Trajectory) for p in path)
    if isinstance(path, Trajectory) or (is_pair and path):
        traj = arm._two_joints(path)
        # 0.05 s steps, or 20 steps for a move shorter than a second
        return arm.end_effector_path(traj, dt=min(0.05, traj.duration / 20))
    xy = finite_array("path", path, "give (x, y) end-effector points")
    if xy.ndim != 2 or xy.shape[1] != 2:
        raise InvalidInputError(
            f"path must be an (m, 2) array of end-effector points, got shape {xy.shape}; "
            "use arm.end_effector_path(traj)"
        )
    return xy


@dataclass
class ArmArtists:
    """What :func:`plot_arm` drew; :meth:`set_pose` moves the arm."""

    figure: Any
    ax: Any
    arm: TwoLinkArm
    links: Any
    path: Any = None
    points: tuple = ()
    reach: tuple = ()

    def set_pose(self, theta1: float, theta2: float) -> Any:
        """Redraw the links at new joint angles (degrees); returns the links line."""
        joints = self.arm.joints(finite("theta1", theta1, "give one joint angle in degrees"),
                                 finite("theta2", theta2, "give one joint angle in degrees"))
        self.links.set_data(joints[:, 0], joints[:, 1])
        return self.links


def _named_points(points: Any) -> dict:
    """``points`` (None: none) checked as a mapping of label to an (x, y) pair of numbers."""
    if points is None:
        return {}
    fix = "give e.g. {'P1': (1.5, 0.5), 'P2': (-0.5, 1.5)}"
    if not isinstance(points, Mapping):
        raise InvalidInputError(f"points must be a dict of label to (x, y), got {shown(points)}; {fix}")
    out = {}
    for label, xy in points.items():
        if not isinstance(label, str):
            raise InvalidInputError(f"points has the label {shown(label)}, not a str; {fix}")
        pair = finite_array(f"points[{label!r}]", xy, fix)
        if pair.shape != (2,):
            raise InvalidInputError(
                f"points[{label!r}] must be one (x, y) pair, got {shown(xy)}; {fix}"
            )
        out[label] = (float(pair[0]), float(pair[1]))
    return out


def _bounded(name: str, value: Any, limits: tuple[float, float], unit: str, fix: str) -> float:
    number = finite(name, value, fix)
    if not limits[0] <= number <= limits[1]:
        raise InvalidInputError(
            f"{name} must be from {limits[0]:g} to {limits[1]:g} {unit}, got {number!r}; {fix}"
        )
    return number


def plot_arm(
    arm: TwoLinkArm,
    theta1: float,
    theta2: float,
    ax: Any = None,
    path: Any = None,
    points: Mapping[str, Sequence[float]] | None = None,
    reach: bool = True,
) -> ArmArtists:
    """Draw the two-link arm at joint angles (degrees), optionally with a path.

    Parameters
    ----------
    arm : TwoLinkArm
    theta1, theta2 : float
        Joint angles in degrees.
    ax : matplotlib Axes, optional
        Where to draw; a new figure if omitted.
    path : array of shape (m, 2) or a two-joint trajectory, optional
        End-effector points to draw as a dashed curve (a trajectory is turned
        into its end-effector path first).
    points : mapping of label to (x, y), optional
        Named points to mark, e.g. ``{"P1": (1.5, 0.5), "P2": (-0.5, 1.5)}``.
    reach : bool
        Draw the workspace boundary circles.

    Returns
    -------
    ArmArtists

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> art = plot_arm(TwoLinkArm(1.0, 1.0), 45, 45, points={"P2": (0, 2)})
    >>> art.links.get_xydata().round(3).tolist()
    [[0.0, 0.0], [0.707, 0.707], [0.707, 1.707]]
    """
    _check_arm(arm)
    theta1 = finite("theta1", theta1, "give one joint angle in degrees")
    theta2 = finite("theta2", theta2, "give one joint angle in degrees")
    ax = _check_axes("ax", ax)
    xy = None if path is None else _path_points(arm, path)
    points = _named_points(points)
    reach = boolean("reach", reach)
    if ax is None:
        ax = _new_axes(1, (4.5, 4.5))[0]
    inner, outer = arm.reach
    rings = []
    if reach:
        angle = np.linspace(0, 2 * np.pi, 181)
        for radius in (outer, inner) if inner > 0 else (outer,):
            (ring,) = ax.plot(radius * np.cos(angle), radius * np.sin(angle), color="0.8",
                              linewidth=0.8, linestyle="--", label="_reach")
            rings.append(ring)
    path_line = None
    if xy is not None:
        (path_line,) = ax.plot(xy[:, 0], xy[:, 1], color="tab:orange", linestyle="--",
                               linewidth=1.2, label="end-effector path")
    marks = []
    for label, (px, py) in points.items():
        (mark,) = ax.plot([px], [py], "s", color="tab:green", markersize=5, label="_point")
        marks.append(mark)
        marks.append(ax.annotate(label, (px, py), textcoords="offset points", xytext=(5, 5)))
    joints = arm.joints(theta1, theta2)
    (links,) = ax.plot(joints[:, 0], joints[:, 1], "o-", color="tab:blue", linewidth=3,
                       markersize=6, label="arm")
    margin = 1.1 * outer
    ax.set_xlim(-margin, margin)
    ax.set_ylim(-margin, margin)
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    return ArmArtists(ax.figure, ax, arm, links, path_line, tuple(marks), tuple(rings))


def arm_animation_html(
    arm: TwoLinkArm,
    traj: Any,
    fps: float = 8,
    frames: int = 24,
    dpi: float = 50,
    figsize: tuple[float, float] = (3.2, 3.2),
    points: Mapping[str, Sequence[float]] | None = None,
) -> str:
    """An HTML animation of the arm following a two-joint trajectory.

    Uses :meth:`matplotlib.animation.Animation.to_jshtml`: the frames are
    embedded as PNG images with JavaScript controls, so it plays in a saved
    notebook without a kernel. Keep ``frames`` and ``dpi`` small: the string
    is committed with the notebook (about 11 kB per frame at the defaults,
    some 270 kB in all). The element ids are derived from the content, so
    re-running a notebook gives the same HTML.

    Parameters
    ----------
    arm : TwoLinkArm
    traj : two-joint trajectory
        E.g. from :meth:`TwoLinkArm.plan_via`.
    fps : float
        Frames per second when playing, 0.1 to 100.
    frames : int
        Number of frames, 2 to 200, evenly spaced from ``t0`` to ``tf``.
    dpi, figsize :
        Size of each frame: dpi from 10 to 300, figsize a (width, height) pair
        of 1 to 20 inches each.
    points : mapping of label to (x, y), optional
        Points to mark (P1, P3, P2, ...).

    Returns
    -------
    str
        HTML; show it with ``IPython.display.HTML(...)``.

    Examples
    --------
    >>> arm = TwoLinkArm(1.0, 1.0)
    >>> move = arm.plan_via([(1.5, 0.5), (-0.5, 1.5)], [0, 2])
    >>> page = arm_animation_html(arm, move, frames=3)
    >>> "<script" in page and "animation" in page
    True
    """
    _check_arm(arm)
    traj = arm._two_joints(traj)
    fps = positive("fps", fps, "frames per second", "give e.g. fps=10")
    fps = _bounded("fps", fps, _FPS, "frames per second", "give e.g. fps=10")
    dpi = _bounded("dpi", dpi, _DPI, "dots per inch", "give e.g. dpi=60")
    whole = isinstance(frames, (int, np.integer)) and not isinstance(frames, bool)
    if not whole or not 2 <= frames <= 200:
        raise InvalidInputError(
            f"frames must be a whole number from 2 to 200, got {shown(frames)}; "
            "about 30 keeps the notebook small"
        )
    frames = integer("frames", frames, "about 30 keeps the notebook small")
    size = finite_array("figsize", figsize, "give (width, height) in inches, e.g. (3.2, 3.2)")
    if size.shape != (2,) or not ((size >= _FIGSIZE[0]) & (size <= _FIGSIZE[1])).all():
        raise InvalidInputError(
            f"figsize must be a (width, height) pair of {_FIGSIZE[0]:g} to {_FIGSIZE[1]:g} inches, "
            f"got {shown(figsize)}; give e.g. (3.2, 3.2)"
        )
    figsize = (float(size[0]), float(size[1]))
    points = _named_points(points)
    times = np.linspace(traj.t0, traj.tf, int(frames))
    angles = traj.position(times)
    figure = Figure(figsize=figsize, dpi=dpi)
    ax = figure.add_subplot()
    art = plot_arm(arm, angles[0, 0], angles[0, 1], ax=ax, path=traj, points=points)
    (trace,) = ax.plot([], [], color="tab:red", linewidth=1.5, label="_trace")
    label = ax.set_title(f"t = {times[0]:.2f} s", fontsize="small")
    tips = arm.joints(angles[:, 0], angles[:, 1])[:, 2, :]

    def update(frame: int) -> tuple:
        art.set_pose(angles[frame, 0], angles[frame, 1])
        trace.set_data(tips[: frame + 1, 0], tips[: frame + 1, 1])
        label.set_text(f"t = {times[frame]:.2f} s")
        return art.links, trace, label

    animation = FuncAnimation(figure, update, frames=len(times), interval=1000 / fps)
    # to_jshtml saves each frame at rcParams["savefig.dpi"]; make it honour ``dpi``
    with matplotlib.rc_context({"savefig.dpi": "figure"}):
        html = animation.to_jshtml(fps=fps, default_mode="once")
    return _stable_ids(html)


_ANIMATION_COUNT = itertools.count()


def _stable_ids(page: str) -> str:
    """Replace matplotlib's random element id by one derived from the frames.

    The running count keeps two identical animations in one notebook apart.
    """
    found = re.search(r"_anim_img([0-9a-f]{32})", page)
    if found is None:  # pragma: no cover - matplotlib changed its template
        return page
    random_id = found.group(1)
    content = f"{next(_ANIMATION_COUNT)}:{page.replace(random_id, '')}"
    return page.replace(random_id, hashlib.sha1(content.encode()).hexdigest()[:32])
