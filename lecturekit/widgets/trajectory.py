"""Widgets for joint-space trajectories: a cubic/quintic explorer and an arm animator.

:class:`TrajectoryExplorer` lets a student change θ0, θf, tf, v0 and vf (or
type via points) and see θ, θ̇, θ̈, the coefficients and the peak velocity and
acceleration update at once. :class:`ArmAnimator` moves one time cursor over
the joint plots of a two-link arm and poses the arm at that time.

Both draw with :mod:`lecturekit.plotting.trajectory` into a matplotlib figure
built **once**; a change moves the existing lines (``set_data``) and renders
the figure to PNG bytes for an :class:`ipywidgets.Image`. The images and
tables are plain widget values, so a notebook saved with its widget state
shows them without a kernel. A bad value typed by a student shows the
library's message in the error area (class ``lk-error``), never a traceback,
and the widget keeps working (the rule of :mod:`lecturekit.widgets._controls`:
``apply``, ``apply_via``, ``go`` and ``set_time`` are actions, the sliders,
boxes and buttons call them through the message area's callbacks).  Values
the library accepts but no plot can show are refused with their range:
:data:`LIMITS` (e.g. a duration of 1e120 s or 1e-200 s).

Every computation is the library's: the widgets call
:func:`~lecturekit.trajectory.cubic`, :func:`~lecturekit.trajectory.quintic`,
:func:`~lecturekit.trajectory.via_points` and
:meth:`~lecturekit.arm.TwoLinkArm.plan_via` and only display what these return.
"""

from __future__ import annotations

import html
import math
from collections.abc import Mapping, Sequence
from typing import Any

import ipywidgets as widgets
import numpy as np

from lecturekit._format import number
from lecturekit._validate import integer, is_real, shown
from lecturekit.arm import TwoLinkArm
from lecturekit.errors import InvalidInputError
from lecturekit.plotting.trajectory import plot_arm, plot_trajectory
from lecturekit.trajectory import (
    MODES,
    Trajectory,
    cubic,
    quintic,
    via_points,
)
from lecturekit.trajectory.text import poly_text
from lecturekit.widgets._controls import (
    HasMessages,
    MessageArea,
    PngFigure,
    set_quietly,
    whole_number,
)
from lecturekit.widgets._entries import LIMITS, MAX_VIA_POINTS, check_limit, check_via, parse_numbers

__all__ = ["TrajectoryExplorer", "ArmAnimator", "parse_numbers", "DEFAULT_POINTS",
           "DEFAULT_TIMES", "LIMITS", "MAX_VIA_POINTS"]

KINDS = ("cubic", "quintic")

#: End-effector points of :class:`ArmAnimator`'s default scene, in the order
#: visited (P1 → P3 → P2). Illustrative: the lecture names the points but gives
#: no coordinates.
DEFAULT_POINTS = {"P1": (1.5, 0.5), "P3": (0.6, 1.4), "P2": (-0.5, 1.5)}
#: When the default scene reaches each point, in seconds.
DEFAULT_TIMES = (0.0, 2.0, 4.0)

def _peaks_html(traj: Trajectory) -> str:
    velocity, acceleration = traj.peak_velocity, traj.peak_acceleration
    return (
        '<p class="lk-peaks">'
        f"peak |θ̇| = {number(velocity.value)} deg/s at t = {number(velocity.t)} s; "
        f"peak |θ̈| = {number(acceleration.value)} deg/s² at t = {number(acceleration.t)} s</p>"
    )


def _title(traj: Trajectory) -> str:
    """One line that says what is plotted (also the figure's title)."""
    if hasattr(traj, "segments"):
        angles = ", ".join(number(a) for a in traj.angles)
        times = ", ".join(number(t) for t in traj.knots)
        return f"via points ({traj.mode}): {angles}° at {times} s"
    kind = "quintic" if len(traj.coefficients) == 6 else "cubic"
    return (f"{kind}: {number(traj.theta0)}° → {number(traj.thetaf)}° in {number(traj.duration)} s, "
            f"v0 = {number(traj.v0)}, vf = {number(traj.vf)} deg/s")


class _Trajectories:
    """A trajectory figure built once: three panels whose lines are moved, not redrawn.

    ``update(traj)`` sets the curve and the knot markers of every panel to
    ``traj`` (one joint or several, as many as the figure was built with)
    and rescales the axes.
    """

    def __init__(self, traj: Trajectory, figsize: tuple[float, float], dpi: int,
                 cursor: float | None = None, labels: Sequence[str] | None = None,
                 cache_size: int = 64) -> None:
        self.png = PngFigure(figsize, dpi=dpi, cache_size=cache_size)
        figure = self.png.figure
        axes = figure.subplots(3, 1, sharex=True)
        figure.subplots_adjust(left=0.16, right=0.97, top=0.92, bottom=0.09, hspace=0.12)
        self.artists = plot_trajectory(traj, axes=axes, cursor=cursor, labels=labels)
        self.title = figure.suptitle("", fontsize="small")
        self.traj = traj

    def update(self, traj: Trajectory) -> None:
        sample = traj.sample(traj.duration / 200)
        knots = traj.knots
        series = (sample.theta, sample.theta_dot, sample.theta_ddot)
        at = (traj.position, traj.velocity, traj.acceleration)
        markers = iter(self.artists.via)
        for ax, lines, values, evaluate in zip(self.artists.axes, self.artists.lines, series, at):
            values = values.reshape(len(sample.t), len(lines))
            at_knots = np.asarray(evaluate(knots)).reshape(len(knots), len(lines))
            for j, line in enumerate(lines):
                line.set_data(sample.t, values[:, j])
                marker = next(markers, None)
                if marker is not None:
                    marker.set_data(knots, at_knots[:, j])
            ax.relim(visible_only=True)
            ax.autoscale_view()
        self.artists._t_range = (traj.t0, traj.tf)
        self.traj = traj


class TrajectoryExplorer(HasMessages, widgets.VBox):
    """Change a joint move and watch θ, θ̇, θ̈ and the coefficients follow.

    Sliders (each with a text box for exact values) set θ0, θf and tf; boxes
    set v0 and vf; a toggle picks the cubic (4 coefficients) or the quintic
    (6, with zero acceleration at both ends). Below, a via-point editor plans
    :func:`~lecturekit.trajectory.via_points` from typed angles and times in
    one of the modes ``stop``, ``heuristic``, ``smooth``; the plot then shows
    that trajectory until a slider moves again.

    Parameters
    ----------
    theta0, thetaf : float
        Start and goal angles in degrees.
    tf : float
        Duration in seconds (> 0).
    v0, vf : float
        Start and end velocities in deg/s.
    kind : {"cubic", "quintic"}

    Attributes
    ----------
    traj : Trajectory
        What is plotted now.
    theta0_slider, thetaf_slider, tf_slider : ipywidgets.FloatSlider
    theta0_text, thetaf_text, tf_text, v0_text, vf_text : ipywidgets.FloatText
    kind_toggle : ipywidgets.ToggleButtons
    plot : ipywidgets.Image
        θ, θ̇, θ̈ as PNG.
    coefficients : ipywidgets.HTML
        The formula, the coefficient table and the peaks of :attr:`traj`.
    error : ipywidgets.HTML
        The message of the last bad value ('' after a good one): the area of
        :attr:`messages`.
    error_message : str
        Its text.
    messages : MessageArea
        ``raise_errors = True`` makes ``apply``/``apply_via`` raise a bad value's
        error as well as show it (the controls never raise).
    via_angles, via_times : ipywidgets.Text
    via_mode : ipywidgets.Dropdown
    via_apply : ipywidgets.Button
    via_table : ipywidgets.HTML
        The via trajectory's coefficient table, one row per segment.

    Examples
    --------
    >>> ex = TrajectoryExplorer()
    >>> ex.traj.coefficients
    (20.0, 0.0, 9.0, -1.5)
    >>> ex.tf_slider.value = 2
    >>> ex.traj.coefficients
    (20.0, 0.0, 36.0, -12.0)
    >>> ex.tf_text.value = 0
    >>> ex.error_message
    'tf must be > 0 seconds, got 0.0; give the duration of the move in seconds'
    >>> ex.tf_slider.value, ex.traj.duration
    (2.0, 2.0)
    >>> ex.tf_text.value = 1e120
    >>> ex.error_message.split(";")[0]
    'tf = 1e+120 s is out of range: the explorer plots a duration from 0.001 to 10000 s'
    """

    def __init__(self, theta0: float = 20, thetaf: float = 68, tf: float = 4, v0: float = 0,
                 vf: float = 0, kind: str = "cubic") -> None:
        # bad arguments are the notebook author's: they raise here
        traj = self._build(kind, theta0, thetaf, tf, v0, vf)
        self._values = dict(theta0=traj.theta0, thetaf=traj.thetaf, tf=traj.duration,
                            v0=traj.v0, vf=traj.vf, kind=kind)
        self._quiet = False
        self.messages = MessageArea()
        cb = self.messages.callback

        def slider(name, label, low, high, step, css):
            value = self._values[name]
            s = widgets.FloatSlider(value=value, min=min(low, value), max=max(high, value),
                                    step=step, description=label, continuous_update=True,
                                    readout=False, layout=widgets.Layout(width="320px"))
            t = widgets.FloatText(value=value, step=step, layout=widgets.Layout(width="90px"))
            s.add_class(css)
            t.add_class(f"{css}-text")
            s.observe(cb(lambda change: self._control_changed(name, change["new"])), names="value")
            t.observe(cb(lambda change: self._control_changed(name, change["new"])), names="value")
            row = widgets.HBox([s, t])
            row.add_class(f"{css}-row")
            return s, t, row

        self.theta0_slider, self.theta0_text, row0 = slider("theta0", "θ0 (deg)", -180, 180,
                                                            1, "lk-theta0")
        self.thetaf_slider, self.thetaf_text, rowf = slider("thetaf", "θf (deg)", -180, 180,
                                                            1, "lk-thetaf")
        self.tf_slider, self.tf_text, rowt = slider("tf", "tf (s)", 0.1, 10, 0.1, "lk-tf")
        self.v0_text = widgets.FloatText(value=traj.v0, step=1, description="v0 (deg/s)",
                                         layout=widgets.Layout(width="180px"))
        self.vf_text = widgets.FloatText(value=traj.vf, step=1, description="vf (deg/s)",
                                         layout=widgets.Layout(width="180px"))
        self.v0_text.add_class("lk-v0")
        self.vf_text.add_class("lk-vf")
        for name, box in (("v0", self.v0_text), ("vf", self.vf_text)):
            box.observe(cb(lambda change, name=name: self._control_changed(name, change["new"])),
                        names="value")
        self.kind_toggle = widgets.ToggleButtons(options=list(KINDS), value=kind,
                                                 description="polynomial")
        self.kind_toggle.add_class("lk-kind")
        self.kind_toggle.observe(cb(lambda change: self._control_changed("kind", change["new"])),
                                 names="value")

        self._figure = _Trajectories(traj, figsize=(5.6, 5.0), dpi=80)
        self.plot = widgets.Image(format="png", layout=widgets.Layout(max_width="100%"))
        self.plot.add_class("lk-trajectory-plot")
        self.coefficients = widgets.HTML()
        self.coefficients.add_class("lk-coefficients")
        self.error = self.messages.html

        self.via_angles = widgets.Text(value="20, 50, 68", description="angles (deg)",
                                       continuous_update=False)
        self.via_times = widgets.Text(value="0, 2, 4", description="times (s)",
                                      continuous_update=False)
        self.via_mode = widgets.Dropdown(options=list(MODES), value="heuristic",
                                         description="mode")
        self.via_apply = widgets.Button(description="apply ▶", tooltip="plan the via points",
                                        layout=widgets.Layout(width="auto"))
        self.via_table = widgets.HTML("")
        self.via_angles.add_class("lk-via-angles")
        self.via_times.add_class("lk-via-times")
        self.via_mode.add_class("lk-via-mode")
        self.via_apply.add_class("lk-via-apply")
        self.via_table.add_class("lk-via-table")
        self.via_apply.on_click(cb(lambda _button: self._apply_via()))
        self.via_mode.observe(cb(self._mode_changed), names="value")
        via_box = widgets.VBox([
            widgets.HTML("<b>Via points</b> — type angles and times, pick a mode, "
                         "press apply"),
            widgets.HBox([self.via_angles, self.via_times],
                         layout=widgets.Layout(flex_flow="row wrap")),
            widgets.HBox([self.via_mode, self.via_apply]),
            self.via_table,
        ])
        via_box.add_class("lk-via")
        self.via_box = via_box

        controls = widgets.VBox([row0, rowf, rowt, widgets.HBox([self.v0_text, self.vf_text]),
                                 self.kind_toggle])
        super().__init__([controls, self.error, self.plot, self.coefficients, via_box])
        self.add_class("lk-trajectory-explorer")
        self._show(traj)

    # ------------------------------------------------------------------ model
    @staticmethod
    def _build(kind, theta0, thetaf, tf, v0, vf) -> Trajectory:
        if not isinstance(kind, str) or kind not in KINDS:
            raise InvalidInputError(f"unknown kind {shown(kind)}; choose 'cubic' or 'quintic'")
        for name, value in (("theta0", theta0), ("thetaf", thetaf), ("tf", tf), ("v0", v0),
                            ("vf", vf)):
            check_limit(name, value)
        make = cubic if kind == "cubic" else quintic
        return make(theta0, thetaf, tf, v0=v0, vf=vf)

    @property
    def traj(self) -> Trajectory:
        """The trajectory plotted now."""
        return self._figure.traj

    @property
    def values(self) -> dict:
        """The single move's settings: theta0, thetaf, tf, v0, vf, kind."""
        return dict(self._values)

    def apply(self, **values: Any) -> bool:
        """Set some of theta0, thetaf, tf, v0, vf, kind and show the new move.

        A bad value leaves everything as it was and shows the library's
        message in the error area (with ``raise_errors`` it raises too).
        Returns True when the move was shown.

        Examples
        --------
        >>> ex = TrajectoryExplorer()
        >>> ex.apply(tf=-1), ex.error_message.split(";")[0]
        (False, 'tf must be > 0 seconds, got -1.0')
        >>> ex.apply(thetaf=50), ex.error_message
        (True, '')
        """
        return self.messages.run(self._apply, values) is True

    def _apply(self, values: Mapping[str, Any]) -> bool:
        unknown = [k for k in values if k not in self._values]
        if unknown:
            raise InvalidInputError(
                f"unknown setting {shown(unknown[0])}; use theta0, thetaf, tf, v0, vf or kind")
        wanted = {**self._values, **values}
        traj = self._build(wanted["kind"], *(wanted[k] for k in ("theta0", "thetaf", "tf",
                                                                  "v0", "vf")))
        wanted = dict(theta0=traj.theta0, thetaf=traj.thetaf, tf=traj.duration, v0=traj.v0,
                      vf=traj.vf, kind=wanted["kind"])
        self._switch(traj, wanted)
        return True

    def _switch(self, traj: Trajectory, values: dict) -> None:
        """Show ``traj`` with the settings ``values``; if that fails, what was shown stays."""
        old_traj, old_values, old_table = self.traj, self._values, self.via_table.value
        try:
            self._values = values
            self._sync_controls()
            self._show(traj)
        except BaseException:
            self._values = old_values
            self._sync_controls()
            self.via_table.value = old_table
            self._show(old_traj)
            raise

    def apply_via(self) -> bool:
        """Plan via points from the editor's angles, times and mode, and show them.

        Returns True when the trajectory was shown; a bad entry shows its
        message in the error area instead (with ``raise_errors`` it raises too).

        Examples
        --------
        >>> ex = TrajectoryExplorer()
        >>> ex.via_angles.value, ex.via_times.value = "20, 50, 68", "0, 2, 4"
        >>> ex.apply_via(), len(ex.traj.segments)
        (True, 2)
        >>> ex.via_times.value = "0, 2"
        >>> ex.apply_via(), ex.error_message.split(";")[0]
        (False, 'angles has 3 values but times has 2')
        """
        return self.messages.run(self._apply_via) is True

    def _apply_via(self) -> bool:
        angles = parse_numbers(self.via_angles.value, "angles")
        times = parse_numbers(self.via_times.value, "times")
        check_via(angles, times)
        traj = via_points(angles, times, mode=self.via_mode.value)
        table = traj.coefficient_table()._repr_html_()
        old_table = self.via_table.value
        self.via_table.value = table
        try:
            self._switch(traj, self._values)
        except BaseException:
            self.via_table.value = old_table
            raise
        return True

    # -------------------------------------------------------------- callbacks
    def _control_changed(self, name: str, value) -> None:
        """A slider, box or the kind toggle changed: apply it, or show the values in use again."""
        if self._quiet:
            return
        try:
            self._apply({name: value})
        except BaseException:
            self._sync_controls()  # the control shows the value in use again
            raise

    def _mode_changed(self, _change) -> None:
        if hasattr(self.traj, "segments"):
            self._apply_via()

    def _sync_controls(self) -> None:
        """Make every slider and box show :attr:`values` without re-triggering updates."""
        self._quiet = True
        try:
            for name in ("theta0", "thetaf", "tf"):
                value = self._values[name]
                s = getattr(self, f"{name}_slider")
                if value > s.max:
                    s.max = value
                if value < s.min:
                    s.min = value
                s.value = value
                getattr(self, f"{name}_text").value = value
            self.v0_text.value = self._values["v0"]
            self.vf_text.value = self._values["vf"]
            self.kind_toggle.value = self._values["kind"]
        finally:
            self._quiet = False

    def _show(self, traj: Trajectory) -> None:
        self._figure.update(traj)
        title = _title(traj)
        self._figure.title.set_text(title)
        self.plot.value = self._figure.png.render()
        if hasattr(traj, "segments"):
            formula = ""
        else:
            formula = f"<p><b>{html.escape(poly_text(traj.coefficients, 'θ'))}</b></p>"
        self.coefficients.value = (
            f'<div><p>{html.escape(title)}</p>{formula}'
            f"{traj.coefficient_table()._repr_html_()}{_peaks_html(traj)}</div>"
        )


class ArmAnimator(HasMessages, widgets.VBox):
    """One time cursor over a two-link arm's joint plots and the arm itself.

    A time slider (class ``lk-time``) and a play button drive a vertical line
    on the θ, θ̇, θ̈ plots of both joints and pose the arm, drawn with its
    end-effector path, the named points and the tip's trace so far. The play
    button is linked to the slider in the browser (``jslink``), and each
    frame is rendered once and cached, so playing or stepping back is instant
    after the first pass.

    By default it shows the lecture's scene: an arm with links 1 and 1 moving
    in joint space P1 → P3 (via) → P2 in 4 s (:meth:`TwoLinkArm.plan_via`,
    heuristic via velocities). The coordinates of P1, P3, P2 are illustrative
    (:data:`DEFAULT_POINTS`): the lecture names the points but gives none.

    Parameters
    ----------
    arm : TwoLinkArm, optional
        Default ``TwoLinkArm(1.0, 1.0)``.
    traj : two-joint trajectory, optional
        E.g. ``arm.plan_via(...)`` or ``joint_trajectory(...)``. Default: the
        move through ``points`` at :data:`DEFAULT_TIMES` (2 s per segment if
        there are more or fewer points).
    points : mapping of label to (x, y), optional
        Points to mark on the arm plot (and to plan through when ``traj`` is
        not given). Default :data:`DEFAULT_POINTS` when ``traj`` is not given.
    frames : int
        Number of time steps from ``traj.t0`` to ``traj.tf`` (2 to 401).
    interval : int
        Milliseconds per frame when playing.

    Attributes
    ----------
    arm, traj, points, times
        The scene; ``times`` holds the time of every frame in seconds.
    slider : ipywidgets.IntSlider
        The frame index; ``t`` is ``times[slider.value]``.
    play : ipywidgets.Play
    arm_plot, joint_plot : ipywidgets.Image
    label : ipywidgets.HTML
        "t = … s" and both joint angles.
    error : ipywidgets.HTML
        The area of :attr:`messages`: ``go``, ``next``, ``prev`` and
        ``set_time`` show a bad value's message there (with ``raise_errors``
        they raise it too; the slider and buttons never raise).

    Examples
    --------
    >>> anim = ArmAnimator(frames=9)
    >>> anim.times.tolist()
    [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0]
    >>> anim.slider.value = 4
    >>> anim.t, anim.joint_artists.cursor[0].get_xdata()
    (2.0, [2.0, 2.0])
    >>> anim.go("x"); anim.index, anim.error_message
    (4, "frame 'x' is not a whole number; give 0 to 8")
    """

    def __init__(self, arm: TwoLinkArm | None = None, traj: Any = None,
                 points: Mapping[str, Sequence[float]] | None = None, *, frames: int = 41,
                 interval: int = 100) -> None:
        arm = TwoLinkArm(1.0, 1.0) if arm is None else arm
        if not isinstance(arm, TwoLinkArm):
            raise InvalidInputError(
                f"arm must be a TwoLinkArm, got {shown(arm)}; make one with TwoLinkArm(l1, l2)")
        if points is not None and not isinstance(points, Mapping):
            raise InvalidInputError(
                f"points must be a dict {{label: (x, y)}}, got {shown(points)}; "
                "e.g. points={'P1': (1.5, 0.5)}")
        interval = integer("interval", interval, "give milliseconds per frame, e.g. 100", minimum=1)
        if traj is None:
            points = dict(DEFAULT_POINTS if points is None else points)
            count = len(points)
            times = DEFAULT_TIMES if count == len(DEFAULT_TIMES) else [2.0 * i
                                                                       for i in range(count)]
            traj = arm.plan_via(list(points.values()), times)
        traj = arm._two_joints(traj)
        whole = isinstance(frames, (int, np.integer)) and not isinstance(frames, bool)
        if not whole or not 2 <= frames <= 401:
            raise InvalidInputError(
                f"frames must be a whole number from 2 to 401, got {shown(frames)}; e.g. 41")
        self.arm, self.traj = arm, traj
        self.points = dict(points or {})
        self.times = np.linspace(traj.t0, traj.tf, int(frames))
        self._angles = traj.position(self.times)
        self._tips = arm.joints(self._angles[:, 0], self._angles[:, 1])[:, 2, :]
        self.messages = MessageArea()
        cb = self.messages.callback

        cache = int(frames) + 1
        self._joints = _Trajectories(traj, figsize=(5.0, 4.6), dpi=80, cursor=traj.t0,
                                     labels=("θ1", "θ2"), cache_size=cache)
        self._joints.title.set_text("joint space: both joints, one time cursor")
        self.joint_artists = self._joints.artists
        self._arm_png = PngFigure((3.6, 3.6), dpi=80, cache_size=cache)
        ax = self._arm_png.figure.add_subplot()
        self._arm_png.figure.subplots_adjust(left=0.16, right=0.96, top=0.9, bottom=0.12)
        theta1, theta2 = self._angles[0]
        self.arm_artists = plot_arm(arm, theta1, theta2, ax=ax, path=traj, points=self.points)
        (self._trace,) = ax.plot([], [], color="tab:red", linewidth=1.5, label="_trace")
        self._arm_title = ax.set_title("", fontsize="small")

        last = len(self.times) - 1
        self.slider = widgets.IntSlider(value=0, min=0, max=last, step=1, description="frame",
                                        continuous_update=True, readout=False,
                                        layout=widgets.Layout(width="320px"))
        self.slider.add_class("lk-time")
        self.play = widgets.Play(value=0, min=0, max=last, step=1, interval=int(interval),
                                 description="play", show_repeat=False)
        self.play.add_class("lk-play")
        self._link = widgets.jslink((self.play, "value"), (self.slider, "value"))
        self.prev_button = widgets.Button(description="◀ prev", layout=widgets.Layout(width="auto"))
        self.next_button = widgets.Button(description="next ▶", layout=widgets.Layout(width="auto"))
        self.prev_button.add_class("lk-prev")
        self.next_button.add_class("lk-next")
        self.prev_button.on_click(cb(lambda _b: self.prev()))
        self.next_button.on_click(cb(lambda _b: self.next()))
        self.label = widgets.HTML()
        self.label.add_class("lk-time-label")
        self.error = self.messages.html
        self.arm_plot = widgets.Image(format="png", layout=widgets.Layout(max_width="100%"))
        self.arm_plot.add_class("lk-arm-plot")
        self.joint_plot = widgets.Image(format="png", layout=widgets.Layout(max_width="100%"))
        self.joint_plot.add_class("lk-joint-plot")
        self._quiet = False
        self.slider.observe(cb(self._slider_moved), names="value")

        controls = widgets.HBox([self.play, self.prev_button, self.slider, self.next_button,
                                 self.label], layout=widgets.Layout(flex_flow="row wrap",
                                                                    align_items="center"))
        pictures = widgets.HBox([self.arm_plot, self.joint_plot],
                                layout=widgets.Layout(flex_flow="row wrap"))
        super().__init__([controls, self.error, pictures])
        self.add_class("lk-arm-animator")
        self._show(0)

    # ------------------------------------------------------------------ state
    @property
    def index(self) -> int:
        """The frame shown now."""
        return int(self.slider.value)

    @property
    def t(self) -> float:
        """The time shown now, in seconds."""
        return float(self.times[self.index])

    def go(self, index: int) -> None:
        """Show frame ``index`` (0 to ``len(times) - 1``); a bad index shows its message."""
        self.messages.run(self._go, index)

    def _go(self, index) -> None:
        index = whole_number("frame", index, 0, len(self.times) - 1)
        if index != self.index:
            self.slider.value = index  # -> _slider_moved draws it (or puts the slider back)

    def _slider_moved(self, change) -> None:
        if self._quiet:
            return
        try:
            self._show(int(change["new"]))
        except BaseException:
            set_quietly(self, self.slider, change["old"])  # the frame could not be drawn
            raise

    def next(self) -> None:
        """One frame forward (nothing at the last frame)."""
        self.messages.run(lambda: self._go(self.index + 1) if self.index < len(self.times) - 1
                          else None)

    def prev(self) -> None:
        """One frame back (nothing at frame 0)."""
        self.messages.run(lambda: self._go(self.index - 1) if self.index > 0 else None)

    def set_time(self, t: float) -> bool:
        """Show the frame nearest to ``t`` seconds; a time outside the move shows a message.

        Examples
        --------
        >>> anim = ArmAnimator(frames=5)
        >>> anim.set_time(3.1), anim.t
        (True, 3.0)
        >>> anim.set_time(9), anim.error_message.split(";")[0]
        (False, 't = 9.0 s is outside the move [0, 4] s')
        """
        return self.messages.run(self._set_time, t) is True

    def _set_time(self, t) -> bool:
        start, end = number(self.times[0]), number(self.times[-1])
        if not is_real(t):
            raise InvalidInputError(
                f"t = {shown(t)} is not a number; give a time in seconds from {start} to {end}")
        try:
            value = float(t)
        except OverflowError:
            value = math.inf if t > 0 else -math.inf
        if not np.isfinite(value) or not self.times[0] - 1e-9 <= value <= self.times[-1] + 1e-9:
            raise InvalidInputError(
                f"t = {value!r} s is outside the move [{start}, {end}] s; give a time between "
                "the start and the end")
        self._go(int(np.argmin(np.abs(self.times - value))))
        return True

    # ---------------------------------------------------------------- drawing
    def _pose(self, index: int) -> None:
        """Move every artist to frame ``index`` (cheap; rendering is separate)."""
        t = float(self.times[index])
        theta1, theta2 = self._angles[index]
        self.joint_artists.set_cursor(t)
        self.arm_artists.set_pose(theta1, theta2)
        self._trace.set_data(self._tips[: index + 1, 0], self._tips[: index + 1, 1])
        self._arm_title.set_text(f"t = {t:.2f} s")

    def _show(self, index: int) -> None:
        self._pose(index)
        self.arm_plot.value = self._arm_png.frame(index, _nothing)
        self.joint_plot.value = self._joints.png.frame(index, _nothing)
        theta1, theta2 = self._angles[index]
        self.label.value = (f"t = {self.times[index]:.2f} s &nbsp; θ1 = {theta1:.1f}° &nbsp; "
                            f"θ2 = {theta2:.1f}°")
        self.prev_button.disabled = index <= 0
        self.next_button.disabled = index >= len(self.times) - 1


def _nothing() -> None:
    """The ``update`` for :meth:`PngFigure.frame`: the artists are posed before rendering."""
