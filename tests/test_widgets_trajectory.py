"""The trajectory widgets and the environment check, driven from Python as a student would.

Values are set on the sliders and text boxes, buttons are pressed with
``.click()``, and the assertions read what the widgets show: the HTML of the
coefficient and error areas, the PNG bytes of the images, and the artists
behind them.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from lecturekit.arm import TwoLinkArm
from lecturekit.trajectory import cubic, joint_trajectory, via_points
from lecturekit.widgets.envcheck import check_environment
from lecturekit.widgets.trajectory import (
    DEFAULT_POINTS,
    ArmAnimator,
    TrajectoryExplorer,
    parse_numbers,
)

PNG = b"\x89PNG"


def cells(table_html: str) -> list[list[str]]:
    """The body rows of the first HTML table, as lists of cell texts."""
    body = table_html.split("<tbody>", 1)[1].split("</tbody>", 1)[0]
    return [re.findall(r"<td>(.*?)</td>", row) for row in body.split("</tr>") if "<td>" in row]


@pytest.fixture(scope="module")
def explorer():
    return TrajectoryExplorer()


@pytest.fixture(scope="module")
def animator():
    return ArmAnimator(frames=21)


# ---------------------------------------------------------------- explorer
def test_explorer_has_the_css_hooks(explorer):
    assert "lk-trajectory-explorer" in explorer._dom_classes
    assert "lk-tf" in explorer.tf_slider._dom_classes
    assert "lk-theta0" in explorer.theta0_slider._dom_classes
    assert "lk-thetaf" in explorer.thetaf_slider._dom_classes
    assert "lk-trajectory-plot" in explorer.plot._dom_classes
    assert "lk-coefficients" in explorer.coefficients._dom_classes
    assert "lk-error" in explorer.error._dom_classes
    assert "lk-via" in explorer.via_box._dom_classes


def test_initial_view_is_saved_in_the_widget_values():
    ex = TrajectoryExplorer()
    assert bytes(ex.plot.value).startswith(PNG)
    assert cells(ex.coefficients.value) == [["1", "0", "4", "20", "0", "9", "-1.5"]]
    assert "peak |θ̇| = 18 deg/s at t = 2 s" in ex.coefficients.value
    assert ex.error.value == ""


def test_sliders_give_the_lectures_coefficients(explorer):
    explorer.theta0_slider.value = 10
    explorer.thetaf_slider.value = 90
    explorer.tf_slider.value = 3
    assert explorer.traj.coefficients != (20.0, 0.0, 9.0, -1.5)
    explorer.theta0_slider.value = 20
    explorer.thetaf_slider.value = 68
    explorer.tf_slider.value = 4
    assert explorer.traj.coefficients == (20.0, 0.0, 9.0, -1.5)
    html = explorer.coefficients.value
    assert "<td>9</td>" in html and "<td>-1.5</td>" in html
    assert "θ(t) = 20 + 9 t² - 1.5 t³" in html
    # the text boxes follow the sliders
    assert (explorer.theta0_text.value, explorer.thetaf_text.value, explorer.tf_text.value) == (
        20, 68, 4)


def test_changing_tf_changes_the_picture_and_the_coefficients(explorer):
    explorer.tf_slider.value = 4
    before_png, before_html = explorer.plot.value, explorer.coefficients.value
    explorer.tf_slider.value = 2
    assert explorer.plot.value != before_png
    assert explorer.coefficients.value != before_html
    assert cells(explorer.coefficients.value)[0][3:] == ["20", "0", "36", "-12"]
    # the axes follow the data: the x range ends at the new tf
    assert explorer._figure.artists.axes[0].get_xlim()[1] == pytest.approx(2, abs=0.15)
    explorer.tf_slider.value = 4
    assert explorer.plot.value == before_png  # same figure, same drawing, same bytes


def test_text_box_and_velocities(explorer):
    explorer.tf_text.value = 5
    assert explorer.tf_slider.value == 5 and explorer.traj.duration == 5
    explorer.v0_text.value = 10
    assert explorer.traj.coefficients[1] == 10
    assert explorer.traj.coefficients == cubic(20, 68, 5, v0=10).coefficients
    explorer.v0_text.value = 0
    explorer.tf_text.value = 4


def test_a_text_value_beyond_the_slider_widens_it(explorer):
    explorer.thetaf_text.value = 250
    assert explorer.thetaf_slider.value == 250 and explorer.traj.thetaf == 250
    explorer.thetaf_text.value = 68
    assert explorer.traj.coefficients == (20.0, 0.0, 9.0, -1.5)


def test_quintic_toggle_shows_six_coefficients(explorer):
    explorer.kind_toggle.value = "quintic"
    row = cells(explorer.coefficients.value)[0]
    assert row[3:] == ["20", "0", "0", "7.5", "-2.8125", "0.28125"]
    assert "a<sub>5</sub>" in explorer.coefficients.value
    explorer.tf_slider.value = 2  # sliders keep working in quintic mode
    assert len(explorer.traj.coefficients) == 6 and explorer.traj.duration == 2
    explorer.kind_toggle.value = "cubic"
    explorer.tf_slider.value = 4
    assert explorer.traj.coefficients == (20.0, 0.0, 9.0, -1.5)


def test_via_editor_applies_and_shows_two_segments():
    ex = TrajectoryExplorer()
    ex.via_angles.value = "20, 50, 68"
    ex.via_times.value = "0, 2, 4"
    ex.via_mode.value = "stop"
    before = ex.plot.value
    ex.via_apply.click()
    expected = via_points([20, 50, 68], [0, 2, 4], mode="stop").coefficient_table().as_lists()
    rows = cells(ex.via_table.value)
    assert len(rows) == 2
    assert rows == cells(ex.coefficients.value)
    assert [float(v) for v in rows[0]] == expected[0]
    assert ex.plot.value != before and ex.error.value == ""
    # changing the mode while the via points are shown re-plans them
    ex.via_mode.value = "heuristic"
    assert ex.traj.via_velocities.tolist() == [0.0, 12.0, 0.0]
    assert cells(ex.via_table.value)[1][3:5] == ["50", "12"]
    # a slider brings the single move back
    ex.tf_slider.value = 4.5
    assert not hasattr(ex.traj, "segments") and ex.traj.duration == 4.5


@pytest.mark.parametrize(
    ("angles", "times", "message"),
    [
        ("20, x", "0, 2", "angles: 'x' (entry 2) is not a number"),
        ("20, 50, 68", "0, 2", "angles has 3 values but times has 2"),
        ("20, 50, 68", "0, 2, 2", "times must be strictly increasing"),
        ("", "0, 2", "angles is empty"),
        ("20", "0", "at least 2 points"),
    ],
)
def test_bad_via_entries_show_the_message_and_the_widget_keeps_working(angles, times, message):
    ex = TrajectoryExplorer()
    shown = ex.plot.value
    ex.via_angles.value, ex.via_times.value = angles, times
    ex.via_apply.click()
    assert message in ex.error_message
    assert "lk-error-message" in ex.error.value and "Traceback" not in ex.error.value
    assert ex.plot.value == shown  # the picture did not change
    ex.via_angles.value, ex.via_times.value = "20, 50, 68", "0, 2, 4"
    ex.via_apply.click()
    assert ex.error.value == "" and len(cells(ex.via_table.value)) == 2


def test_tf_zero_shows_the_librarys_message_and_a_later_value_works():
    ex = TrajectoryExplorer()
    assert ex.tf_slider.min > 0  # the slider cannot reach 0
    shown = ex.coefficients.value
    ex.tf_text.value = 0
    try:
        cubic(20, 68, 0)
    except ValueError as exc:
        expected = str(exc)
    assert ex.error_message == expected
    assert "tf must be &gt; 0 seconds" in ex.error.value
    assert ex.coefficients.value == shown and ex.traj.duration == 4
    assert ex.tf_text.value == 4  # the box shows the value in use again
    assert ex.apply(tf=-2) is False and "got -2.0" in ex.error_message
    ex.tf_slider.value = 2
    assert ex.error.value == "" and ex.traj.duration == 2
    assert cells(ex.coefficients.value)[0][3:] == ["20", "0", "36", "-12"]


def test_apply_rejects_unknown_settings_and_non_numbers():
    ex = TrajectoryExplorer()
    assert ex.apply(tff=3) is False and "unknown setting 'tff'" in ex.error_message
    assert ex.apply(thetaf="x") is False and "thetaf must be a single finite number" in ex.error_message
    assert ex.apply(v0=float("nan")) is False and "v0 must be a finite number" in ex.error_message
    assert ex.apply(thetaf=50) is True and ex.error_message == ""


def test_bad_constructor_arguments_raise_the_librarys_error():
    with pytest.raises(ValueError, match="tf must be > 0"):
        TrajectoryExplorer(tf=0)
    with pytest.raises(ValueError, match="unknown kind"):
        TrajectoryExplorer(kind="septic")


def test_parse_numbers():
    assert parse_numbers(" 1.5; -2 3e1 ", "angles") == [1.5, -2.0, 30.0]
    with pytest.raises(ValueError, match="entry 1"):
        parse_numbers("nan", "times")


# ---------------------------------------------------------------- animator
def test_animator_css_hooks_and_first_view(animator):
    assert "lk-arm-animator" in animator._dom_classes
    assert "lk-time" in animator.slider._dom_classes
    assert "lk-arm-plot" in animator.arm_plot._dom_classes
    assert "lk-joint-plot" in animator.joint_plot._dom_classes
    assert bytes(animator.arm_plot.value).startswith(PNG)
    assert bytes(animator.joint_plot.value).startswith(PNG)
    assert animator.points == DEFAULT_POINTS
    assert "t = 0.00 s" in animator.label.value


def test_play_is_linked_to_the_slider_in_the_browser(animator):
    link = animator._link
    assert (link.source[0], link.source[1]) == (animator.play, "value")
    assert (link.target[0], link.target[1]) == (animator.slider, "value")
    assert (animator.play.min, animator.play.max) == (animator.slider.min, animator.slider.max)


def test_time_slider_moves_the_cursor_and_poses_the_arm(animator):
    for index in (0, 7, 13, 20):
        animator.slider.value = index
        t = animator.times[index]
        assert animator.t == t
        for line in animator.joint_artists.cursor:
            assert list(line.get_xdata()) == [t, t]
        theta1, theta2 = animator.traj.position(t)
        tip = animator.arm_artists.links.get_xydata()[-1]
        assert tip == pytest.approx(animator.arm.forward(theta1, theta2))


def test_the_move_goes_p1_p3_p2(animator):
    tips = []
    for t in (0.0, 2.0, 4.0):
        assert animator.set_time(t)
        tips.append(tuple(animator.arm_artists.links.get_xydata()[-1]))
    assert tips == [pytest.approx(p) for p in DEFAULT_POINTS.values()]


def test_end_and_back_gives_the_first_view_again(animator):
    animator.go(0)
    first = (animator.arm_plot.value, animator.joint_plot.value)
    animator.go(animator.slider.max)
    last = (animator.arm_plot.value, animator.joint_plot.value)
    assert last != first
    animator.go(0)
    assert (animator.arm_plot.value, animator.joint_plot.value) == first
    # not only the cache: drawing frame 0 afresh gives the same bytes
    animator._pose(0)
    assert animator._arm_png.render() == first[0]
    assert animator._joints.png.render() == first[1]


def test_buttons_step_and_stop_at_the_ends(animator):
    animator.go(0)
    assert animator.prev_button.disabled
    animator.next_button.click()
    animator.next_button.click()
    assert animator.slider.value == 2
    animator.prev_button.click()
    assert animator.slider.value == 1
    animator.go(animator.slider.max)
    assert animator.next_button.disabled


def test_set_time_outside_shows_a_message(animator):
    assert animator.set_time(-1) is False
    assert "outside the move [0, 4] s" in animator.error_message
    assert "lk-error-message" in animator.error.value
    assert animator.set_time(1.0) is True and animator.error.value == ""
    assert animator.t == pytest.approx(1.0)


def test_animator_takes_a_given_arm_and_trajectory():
    arm = TwoLinkArm(2.0, 1.0)
    move = joint_trajectory([[0, 90], [0, -45]], [0, 3])
    anim = ArmAnimator(arm, move, points={"A": (3, 0)}, frames=4)
    assert anim.times.tolist() == [0.0, 1.0, 2.0, 3.0]
    anim.slider.value = 3
    assert anim.arm_artists.links.get_xydata()[-1] == pytest.approx(arm.forward(90, -45))
    with pytest.raises(ValueError, match="2 joints"):
        ArmAnimator(arm, cubic(0, 90, 2))
    with pytest.raises(ValueError, match="frames"):
        ArmAnimator(frames=1)


# ---------------------------------------------------------------- envcheck
def test_check_environment_is_ok_here_and_names_each_package():
    report = check_environment()
    assert report.ok, str(report)
    names = report.names
    for name in ("Python", "lecturekit", "ipywidgets", "jupyterlab", "ipykernel", "matplotlib",
                 "matplotlib backend", "numpy", "networkx",
                 "widget front-end (jupyterlab_widgets)"):
        assert name in names
        assert name in str(report) and name in report._repr_html_()
    assert str(report).splitlines()[-1] == report.summary
    assert report["numpy"].found == np.__version__


def test_check_environment_reports_a_broken_front_end_with_its_fix():
    fake = {"lecturekit": "0.1.0", "ipywidgets": "8.1.9", "jupyterlab": "4.6.7",
            "ipykernel": "7.4.0", "matplotlib": "3.11.2", "numpy": "2.4.6", "networkx": "3.6.1",
            "jupyterlab_widgets": "1.1.11"}
    report = check_environment(fake.get)
    assert not report.ok
    [problem] = report.problems
    assert problem.name == "widget front-end (jupyterlab_widgets)"
    assert "needs jupyterlab_widgets 3.x" in problem.fix
    assert "pip install -r environment.txt" in problem.fix and "restart the kernel" in problem.fix
    assert "FAIL" in str(report) and "✘" in report._repr_html_()
    del fake["jupyterlab_widgets"]
    assert "not installed" in check_environment(fake.get)["widget front-end (jupyterlab_widgets)"].found
    fake["jupyterlab_widgets"], fake["ipywidgets"] = "3.0.17", "7.8.5"
    names = [p.name for p in check_environment(fake.get).problems]
    assert "ipywidgets" in names and "JupyterLab 4 and ipywidgets" in names


# ---------------------------------------------------------------------- the server, not only the kernel
def test_the_server_environment_is_read_from_its_process():
    import subprocess
    import sys
    import time

    from lecturekit.widgets.envcheck import server_environment

    here = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(30)"])
    try:
        time.sleep(0.3)
        found = server_environment(here.pid)
        assert found is not None and found.prefix == sys.prefix
        assert found.version_of("ipywidgets") is not None  # this environment has it
    finally:
        here.kill()
    assert server_environment(10**9) is None          # no such process
    assert server_environment(1) is None or server_environment(1).prefix  # init is not Python: None


def test_a_server_in_another_environment_is_checked_there():
    from lecturekit.widgets.envcheck import ServerEnvironment, check_environment

    hub = ServerEnvironment("/opt/hub", {"jupyterlab": "4.2.0", "ipywidgets": "8.1.5"})
    report = check_environment(server=hub)
    assert not report.ok  # the kernel's own jupyterlab_widgets does not help a server without one
    bad = [i for i in report.items if not i.ok]
    assert [i.name for i in bad] == ["widget front-end (jupyterlab_widgets), in the server's environment"]
    assert "install it in /opt/hub" in bad[0].fix and "restart the Jupyter server" in bad[0].fix
    fine = ServerEnvironment("/opt/hub", {"jupyterlab": "4.2.0", "ipywidgets": "8.1.5",
                                          "jupyterlab_widgets": "3.0.13"})
    assert check_environment(server=fine).ok
    assert check_environment(server=None)["Jupyter server"].found.startswith("not found")
