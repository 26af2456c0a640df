"""Tests for lecturekit.trajectory: the lecture's numbers, closed forms, properties, errors."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from lecturekit.errors import InvalidInputError
from lecturekit.trajectory import (
    MODES,
    CoefficientTable,
    CubicTrajectory,
    JointTrajectory,
    PiecewiseTrajectory,
    PolynomialSegment,
    QuinticTrajectory,
    cubic,
    fit_report,
    joint_trajectory,
    quintic,
    via_points,
    why_cubic,
)

PROPERTY = settings(max_examples=300, deadline=None)

angles = st.floats(-360, 360, allow_nan=False)
durations = st.floats(0.1, 20, allow_nan=False)
velocities = st.floats(-100, 100, allow_nan=False)
starts = st.floats(-10, 10, allow_nan=False)


def close(a, b, scale=1.0, rel=1e-9):
    """|a - b| small compared with the size of the numbers involved."""
    return np.allclose(a, b, rtol=rel, atol=rel * scale)


# ---------------------------------------------------------------------------
# the lecture's worked example: 20° → 68° in 4 s
# ---------------------------------------------------------------------------
class TestLectureCubic:
    traj = cubic(20, 68, 4)

    def test_coefficients_exact(self):
        assert self.traj.coefficients == (20.0, 0.0, 9.0, -1.5)
        assert all(type(c) is float for c in self.traj.coefficients)

    def test_values(self):
        t = self.traj
        assert t.position(0) == 20.0
        assert t.position(2) == 44.0
        assert t.position(4) == 68.0
        assert t.velocity(2) == 18.0
        assert t.velocity(0) == 0.0
        assert t.velocity(4) == 0.0
        assert t.acceleration(0) == 18.0
        assert t.acceleration(4) == -18.0
        assert t.acceleration(2) == 0.0

    def test_scalar_in_float_out_array_in_array_out(self):
        assert type(self.traj.position(1)) is float
        assert type(self.traj.velocity(np.float64(1))) is float
        values = self.traj.position(np.array([[0, 2], [4, 1]]))
        assert values.shape == (2, 2)
        assert values.tolist() == [[20.0, 44.0], [68.0, 27.5]]

    def test_closed_form_polynomials(self):
        t = np.linspace(0, 4, 17)
        assert np.allclose(self.traj.position(t), 20 + 9 * t**2 - 1.5 * t**3)
        # erratum T5: the velocity is 18 t - 4.5 t², not 18 t - 4.5 t³
        assert np.allclose(self.traj.velocity(t), 18 * t - 4.5 * t**2)
        assert np.allclose(self.traj.acceleration(t), 18 - 9 * t)

    def test_sample_count_and_ends(self):
        s = self.traj.sample(0.1)
        assert len(s.t) == 41
        assert s.t[0] == 0.0 and s.t[-1] == 4.0
        assert s.theta.shape == s.theta_dot.shape == s.theta_ddot.shape == (41,)
        assert s.theta[0] == 20.0 and s.theta[-1] == 68.0
        assert np.allclose(np.diff(s.t), 0.1)
        t, theta, theta_dot, theta_ddot = s  # unpacks as a tuple
        assert theta_dot[20] == pytest.approx(18.0)
        assert s.t is t and s.theta is theta and s.theta_ddot is theta_ddot

    def test_sample_with_non_dividing_step_keeps_both_ends(self):
        s = self.traj.sample(0.3)
        assert s.t[0] == 0.0 and s.t[-1] == 4.0
        assert len(s.t) == round(4 / 0.3) + 1

    def test_peaks(self):
        assert self.traj.peak_velocity == (18.0, 2.0)
        assert self.traj.peak_velocity.value == 18.0 and self.traj.peak_velocity.t == 2.0
        assert self.traj.peak_acceleration == (18.0, 0.0)

    def test_equations_show_the_correct_lines(self):
        text = self.traj.equations
        assert "16 a2 + 64 a3 = 48" in text  # erratum T1/T2
        assert "8 a2 + 48 a3 = 0" in text
        assert "16 a2 + 4 a3" not in text and "16 a2 + 48 a3" not in text
        assert "a0 = 20, a1 = 0, a2 = 9, a3 = -1.5" in text
        assert "θ(t) = 20 + 9 t² - 1.5 t³" in text
        assert "18 t - 4.5 t²" in text
        assert "18 - 9 t" in text
        # the θ̇(4) = 0 line gives the second equation (erratum T3)
        line = next(li for li in text.splitlines() if "8 a2 + 48 a3" in li)
        assert "θ\u0307(4) = 0" in line

    def test_repr_duration_t0_tf(self):
        text = repr(self.traj)
        assert text.startswith("CubicTrajectory(theta0=20, thetaf=68, tf=4")
        assert "(20, 0, 9, -1.5)" in text
        assert (self.traj.t0, self.traj.tf, self.traj.duration) == (0.0, 4.0, 4.0)
        assert isinstance(self.traj, CubicTrajectory) and isinstance(self.traj, PolynomialSegment)

    def test_coefficient_table(self):
        table = self.traj.coefficient_table()
        assert table.as_lists() == [[1, 0.0, 4.0, 20.0, 0.0, 9.0, -1.5]]
        assert "<table>" in table._repr_html_()


def test_t0_shifts_time_but_not_coefficients():
    shifted = cubic(20, 68, 4, t0=10)
    assert shifted.coefficients == (20.0, 0.0, 9.0, -1.5)
    assert (shifted.t0, shifted.tf, shifted.duration) == (10.0, 14.0, 4.0)
    assert shifted.position(12) == 44.0
    assert shifted.peak_velocity == (18.0, 12.0)
    assert shifted.sample(0.1).t[[0, -1]].tolist() == [10.0, 14.0]
    assert "t0 = 10 s" in shifted.equations


def test_evaluation_outside_the_time_range_is_refused():
    with pytest.raises(InvalidInputError, match=r"t = 5\.0 s is outside"):
        cubic(20, 68, 4).position(5.0)
    with pytest.raises(InvalidInputError, match="nan"):
        cubic(20, 68, 4).velocity([1.0, float("nan")])


def test_quintic_lecture_move():
    q = quintic(20, 68, 4)
    assert isinstance(q, QuinticTrajectory)
    assert len(q.coefficients) == 6
    assert q.coefficients[:3] == (20.0, 0.0, 0.0)
    assert q.acceleration(0) == 0.0 and q.acceleration(4) == 0.0
    assert q.velocity(2) == pytest.approx(1.875 * 48 / 4)  # quintic peak: 15 Δθ / (8 tf)
    assert q.peak_velocity.t == pytest.approx(2.0)
    assert "6 conditions" in q.equations
    assert "64 a3 + 256 a4 + 1024 a5 = 48" in q.equations


# ---------------------------------------------------------------------------
# properties of single polynomials
# ---------------------------------------------------------------------------
@PROPERTY
@given(angles, angles, durations, velocities, velocities, starts)
def test_cubic_meets_its_four_conditions(theta0, thetaf, tf, v0, vf, t0):
    traj = cubic(theta0, thetaf, tf, v0=v0, vf=vf, t0=t0)
    scale = 1 + abs(theta0) + abs(thetaf) + (abs(v0) + abs(vf)) * tf
    assert traj.position(t0) == theta0
    assert traj.velocity(t0) == v0
    assert traj.position(traj.tf) == thetaf
    assert traj.velocity(traj.tf) == vf
    # the polynomial itself, not just the exact end values
    a = np.array(traj.coefficients)
    assert close(np.polynomial.polynomial.polyval(tf, a), thetaf, scale)
    assert close(np.polynomial.polynomial.polyval(tf, np.polynomial.polynomial.polyder(a)),
                 vf, scale / tf)


@PROPERTY
@given(angles, angles, durations, velocities, velocities, st.floats(-200, 200),
       st.floats(-200, 200), starts)
def test_quintic_meets_its_six_conditions(theta0, thetaf, tf, v0, vf, acc0, accf, t0):
    traj = quintic(theta0, thetaf, tf, v0=v0, vf=vf, acc0=acc0, accf=accf, t0=t0)
    a = np.array(traj.coefficients)
    P = np.polynomial.polynomial
    scale = 1 + abs(theta0) + abs(thetaf) + (abs(v0) + abs(vf)) * tf + (abs(acc0) + abs(accf)) * tf**2
    at_start = (traj.position(t0), traj.velocity(t0), traj.acceleration(t0))
    for order, (got, want) in enumerate(zip(at_start, (theta0, v0, acc0))):
        # not ==: acc0 / 2 loses a subnormal acc0 (hypothesis 6.100 draws 5e-324, which halves to 0.0)
        assert math.isclose(got, want, rel_tol=1e-12, abs_tol=1e-12 * scale / tf**order), (order, got, want)
    for order, want in enumerate((thetaf, vf, accf)):
        got = P.polyval(tf, P.polyder(a, order)) if order else P.polyval(tf, a)
        assert close(got, want, scale / tf**order, rel=1e-8)


@PROPERTY
@given(angles, angles, durations, starts)
def test_rest_to_rest_cubic_closed_form_and_peaks(theta0, thetaf, tf, t0):
    traj = cubic(theta0, thetaf, tf, t0=t0)
    change = thetaf - theta0
    a0, a1, a2, a3 = traj.coefficients
    assert (a0, a1) == (theta0, 0.0)
    assert close(a2, 3 * change / tf**2, abs(change) / tf**2)
    assert close(a3, -2 * change / tf**3, abs(change) / tf**3)
    peak_v, peak_a = traj.peak_velocity, traj.peak_acceleration
    assert close(peak_v.value, 1.5 * abs(change) / tf, 1 + abs(change) / tf)
    assert close(peak_a.value, 6 * abs(change) / tf**2, 1 + abs(change) / tf**2)
    assert peak_a.t in (traj.t0, traj.tf)
    if abs(change) > 1e-6:
        assert peak_v.t == pytest.approx(t0 + tf / 2, abs=1e-9 * (1 + abs(t0) + tf))
    # nothing on a fine grid exceeds the reported peaks
    s = traj.sample(tf / 100)
    assert np.abs(s.theta_dot).max() <= peak_v.value * (1 + 1e-12) + 1e-12
    assert np.abs(s.theta_ddot).max() <= peak_a.value * (1 + 1e-12) + 1e-12


def _finite_difference_check(traj, scale_position):
    duration = traj.duration
    h = 1e-4 * duration  # truncation ~ h², rounding ~ eps / h²: both ≲ 1e-6 relative
    t = np.linspace(traj.t0 + 2 * h, traj.tf - 2 * h, 25)
    position = traj.position
    dv = (position(t + h) - position(t - h)) / (2 * h)
    da = (position(t + h) - 2 * position(t) + position(t - h)) / h**2
    da_from_v = (traj.velocity(t + h) - traj.velocity(t - h)) / (2 * h)
    assert close(traj.velocity(t), dv, scale_position / duration, rel=1e-5)
    assert close(traj.acceleration(t), da, scale_position / duration**2, rel=1e-5)
    assert close(traj.acceleration(t), da_from_v, scale_position / duration**2, rel=1e-5)


@PROPERTY
@given(angles, angles, durations, velocities, velocities, starts)
def test_cubic_derivatives_match_finite_differences(theta0, thetaf, tf, v0, vf, t0):
    traj = cubic(theta0, thetaf, tf, v0=v0, vf=vf, t0=t0)
    _finite_difference_check(traj, 1 + abs(theta0) + abs(thetaf) + (abs(v0) + abs(vf)) * tf)


@PROPERTY
@given(angles, angles, durations, velocities, velocities, starts)
def test_quintic_derivatives_match_finite_differences(theta0, thetaf, tf, v0, vf, t0):
    traj = quintic(theta0, thetaf, tf, v0=v0, vf=vf, t0=t0)
    _finite_difference_check(traj, 1 + abs(theta0) + abs(thetaf) + (abs(v0) + abs(vf)) * tf)


@PROPERTY
@given(durations, st.floats(0.01, 5))
def test_sample_includes_both_ends_and_is_even(tf, dt):
    assume(tf / dt < 5000 and dt <= tf)  # a dt longer than the move is refused (issue 12)
    s = cubic(0, 90, tf, t0=1.0).sample(dt)
    assert s.t[0] == 1.0 and s.t[-1] == 1.0 + tf
    assert len(s.t) == max(1, round(tf / dt)) + 1
    steps = np.diff(s.t)
    assert np.allclose(steps, steps[0])


# ---------------------------------------------------------------------------
# via points
# ---------------------------------------------------------------------------
@st.composite
def via_problems(draw):
    count = draw(st.integers(2, 6))
    points = draw(st.lists(angles, min_size=count, max_size=count))
    steps = draw(st.lists(st.floats(0.2, 5), min_size=count - 1, max_size=count - 1))
    start = draw(starts)
    times = start + np.concatenate([[0.0], np.cumsum(steps)])
    v0, vf = draw(velocities), draw(velocities)
    return np.array(points), times, v0, vf


def _left_right(traj, order):
    """Values just before and after each interior knot, from the two segments."""
    segments = traj.segments
    left = [s._evaluate(np.array([s.tf]), order)[0] for s in segments[:-1]]
    right = [s._evaluate(np.array([s.t0]), order)[0] for s in segments[1:]]
    return np.array(left), np.array(right)


@PROPERTY
@given(via_problems(), st.sampled_from(MODES))
def test_via_points_hit_every_point_and_position_is_continuous(problem, mode):
    points, times, v0, vf = problem
    traj = via_points(points, times, mode=mode, v0=v0, vf=vf)
    assert isinstance(traj, PiecewiseTrajectory)
    assert len(traj.segments) == len(points) - 1
    scale = 1 + np.abs(points).max()
    # not ==: a segment evaluated at its far end can be a rounding off (1.0000000000000002 for 1.0)
    assert close(traj.position(times), points, scale)
    assert traj.angles.tolist() == points.tolist()
    v_scale = 1 + np.abs(points).max() / np.diff(times).min() + abs(v0) + abs(vf)
    assert traj.velocity(times[0]) == v0
    assert math.isclose(traj.velocity(times[-1]), vf, rel_tol=1e-9, abs_tol=1e-9 * v_scale)
    left, right = _left_right(traj, 0)
    assert close(left, right, scale)
    assert traj.t0 == times[0]
    assert math.isclose(traj.tf, times[-1], rel_tol=1e-12, abs_tol=1e-12)  # t0 + the durations: an ulp off


@PROPERTY
@given(via_problems(), st.sampled_from(("heuristic", "smooth")))
def test_via_velocity_is_continuous(problem, mode):
    points, times, v0, vf = problem
    traj = via_points(points, times, mode=mode, v0=v0, vf=vf)
    scale = 1 + np.abs(points).max() / np.diff(times).min() + abs(v0) + abs(vf)
    left, right = _left_right(traj, 1)
    assert close(left, right, scale)
    assert close(traj.via_velocities[1:-1], right, scale)


@PROPERTY
@given(via_problems())
def test_stop_mode_rests_at_every_via_point(problem):
    points, times, v0, vf = problem
    traj = via_points(points, times, mode="stop", v0=v0, vf=vf)
    assert traj.velocity(times[1:-1]).tolist() == [0.0] * (len(points) - 2)
    left, _ = _left_right(traj, 1)
    scale = 1 + np.abs(points).max() / np.diff(times).min()
    assert close(left, 0.0, scale)


@PROPERTY
@given(via_problems())
def test_smooth_mode_has_continuous_acceleration(problem):
    points, times, v0, vf = problem
    traj = via_points(points, times, mode="smooth", v0=v0, vf=vf)
    shortest = np.diff(times).min()
    scale = 1 + (np.abs(points).max() / shortest + abs(v0) + abs(vf)) / shortest
    left, right = _left_right(traj, 2)
    assert close(left, right, scale, rel=1e-8)


@PROPERTY
@given(via_problems())
def test_heuristic_rule(problem):
    points, times, v0, vf = problem
    traj = via_points(points, times, mode="heuristic", v0=v0, vf=vf)
    slopes = np.diff(points) / np.diff(times)
    for i, v in enumerate(traj.via_velocities[1:-1]):
        before, after = slopes[i], slopes[i + 1]
        if before == 0 or after == 0 or np.sign(before) != np.sign(after):
            assert v == 0.0
        else:
            assert v == pytest.approx((before + after) / 2)


def test_heuristic_is_zero_at_a_sign_change_and_averages_otherwise():
    up_down = via_points([0, 40, 10], [0, 1, 2])
    assert up_down.via_velocities.tolist() == [0.0, 0.0, 0.0]
    up_up = via_points([0, 40, 100], [0, 1, 3])
    assert up_up.via_velocities.tolist() == [0.0, 35.0, 0.0]  # (40 + 30) / 2
    flat = via_points([0, 40, 40], [0, 1, 2])
    assert flat.via_velocities[1] == 0.0


def test_smooth_differs_from_heuristic_and_stop():
    points, times = [20, 50, 40, 68], [0, 2, 3, 5]
    smooth = via_points(points, times, mode="smooth")
    heuristic = via_points(points, times, mode="heuristic")
    left, right = _left_right(heuristic, 2)
    assert not np.allclose(left, right)  # heuristic: acceleration jumps
    left, right = _left_right(smooth, 2)
    assert np.allclose(left, right)
    assert not np.allclose(smooth.via_velocities, heuristic.via_velocities)


def test_later_segment_is_used_at_interior_knots():
    traj = via_points([20, 50, 68], [0, 2, 4], mode="stop")
    # the two sides of t = 2 have different accelerations; the second segment wins
    assert traj.acceleration(2) == traj.segments[1].acceleration(2)
    assert traj.acceleration(2) != traj.segments[0].acceleration(2)
    assert traj.acceleration(4) == traj.segments[1].acceleration(4)


def test_two_points_give_the_plain_cubic():
    traj = via_points([20, 68], [0, 4])
    assert traj.segments[0].coefficients == cubic(20, 68, 4).coefficients
    assert traj.peak_velocity == (18.0, 2.0)


def test_coefficient_table_of_via_points():
    traj = via_points([20, 50, 68], [0, 2, 4], mode="heuristic")
    table = traj.coefficient_table()
    assert isinstance(table, CoefficientTable)
    assert len(table) == 2
    assert table.columns == ("segment", "t_start", "t_end", "a0", "a1", "a2", "a3")
    rows = table.as_lists()
    assert rows[0][:4] == [1, 0.0, 2.0, 20.0] and rows[1][:4] == [2, 2.0, 4.0, 50.0]
    for row, segment in zip(rows, traj.segments, strict=True):
        assert tuple(row[3:]) == segment.coefficients
    text = str(table)
    assert text.splitlines()[0].split() == list(table.columns)
    assert len(text.splitlines()) == 3
    assert table._repr_html_().count("<tr>") == 3


def test_piecewise_from_segments_must_be_contiguous():
    with pytest.raises(InvalidInputError, match="contiguous"):
        PiecewiseTrajectory([cubic(0, 10, 1), cubic(10, 20, 1, t0=2)])
    ok = PiecewiseTrajectory([cubic(0, 10, 1), cubic(10, 20, 1, t0=1)])
    assert ok.position(1.5) == cubic(10, 20, 1, t0=1).position(1.5)


# ---------------------------------------------------------------------------
# several joints
# ---------------------------------------------------------------------------
def test_joint_trajectory_shapes():
    traj = joint_trajectory([[0, 45, 90], [90, 60, 0], [10, 10, 10]], [0, 1, 3], mode="smooth")
    assert isinstance(traj, JointTrajectory) and traj.n_joints == 3
    assert traj.position(0.5).shape == (3,)
    t = np.linspace(0, 3, 7)
    for method in (traj.position, traj.velocity, traj.acceleration):
        assert method(t).shape == (7, 3)
    s = traj.sample(0.1)
    assert s.t.shape == (31,)
    assert s.theta.shape == s.theta_dot.shape == s.theta_ddot.shape == (31, 3)
    assert traj.angles.tolist() == [[0, 90, 10], [45, 60, 10], [90, 0, 10]]
    assert traj.via_velocities.shape == (3, 3)
    assert traj.peak_velocity.value.shape == (3,)
    assert traj.mode == "smooth"
    table = traj.coefficient_table()
    assert table.columns[0] == "joint" and len(table) == 6


def test_joint_trajectory_matches_one_joint_at_a_time():
    rows, times = [[0, 45, 90], [90, 60, 0]], [0, 1, 3]
    traj = joint_trajectory(rows, times, mode="heuristic", v0=[1, 2], vf=0)
    t = np.linspace(0, 3, 13)
    for j, row in enumerate(rows):
        single = via_points(row, times, mode="heuristic", v0=[1, 2][j])
        assert np.array_equal(traj.position(t)[:, j], single.position(t))
        assert np.array_equal(traj.acceleration(t)[:, j], single.acceleration(t))


def test_joint_trajectory_from_cubics():
    traj = JointTrajectory([cubic(0, 90, 2), cubic(30, -30, 2)])
    assert traj.position(2).tolist() == [90.0, -30.0]
    assert traj.peak_velocity.t.tolist() == [1.0, 1.0]
    with pytest.raises(InvalidInputError, match="same time"):
        JointTrajectory([cubic(0, 90, 2), cubic(30, -30, 3)])


# ---------------------------------------------------------------------------
# why at least cubic
# ---------------------------------------------------------------------------
def test_why_cubic_lecture_example():
    comparison = why_cubic(20, 68, 4)
    assert comparison.failing == {1: ["θ\u0307(0) = 0", "θ\u0307(4) = 0"],
                                  2: ["θ\u0307(4) = 0"], 3: []}
    linear, quadratic, cubic_fit = comparison
    assert linear.coefficients == pytest.approx((20, 12))
    assert [c.residual for c in linear.failing] == pytest.approx([12, 12])
    assert quadratic.failing[0].residual == pytest.approx(24)
    assert cubic_fit.all_hold and cubic_fit.coefficients == pytest.approx((20, 0, 9, -1.5))
    text = str(comparison)
    assert "NO" in text and "degree 3: all 4 conditions hold" in text
    assert comparison._repr_html_().count("<table>") == 3


@PROPERTY
@given(angles, angles, durations)
def test_fit_report_failing_conditions(theta0, thetaf, tf):
    assume(abs(thetaf - theta0) > 1e-3)
    names = [c.condition for c in fit_report(theta0, thetaf, tf, 1).conditions]
    assert len(names) == 4
    holds = {d: [c.holds for c in fit_report(theta0, thetaf, tf, d).conditions]
             for d in (1, 2, 3)}
    assert holds[1] == [True, True, False, False]  # positions only
    assert holds[2] == [True, True, True, False]  # cannot also stop at tf
    assert holds[3] == [True, True, True, True]
    linear = fit_report(theta0, thetaf, tf, 1)
    assert linear.failing[0].residual == pytest.approx((thetaf - theta0) / tf)
    assert fit_report(theta0, thetaf, tf, 5).all_hold


def test_fit_report_rejects_bad_degree():
    for bad in (-1, 10, 2.5, True, "3"):
        with pytest.raises(InvalidInputError, match="degree"):
            fit_report(20, 68, 4, bad)


# ---------------------------------------------------------------------------
# bad input
# ---------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("call", "fragment"),
    [
        (lambda: cubic(20, 68, -1.0), "tf must be > 0 seconds, got -1.0"),
        (lambda: cubic(20, 68, 0), "tf must be > 0 seconds, got 0.0"),
        (lambda: cubic(float("nan"), 68, 4), "theta0 must be a finite number, got nan"),
        (lambda: cubic(20, float("inf"), 4), "thetaf must be a finite number, got inf"),
        (lambda: cubic(20, 68, 4, v0=float("nan")), "v0 must be a finite number, got nan"),
        (lambda: cubic(20, 68, float("inf")), "tf must be a finite number, got inf"),
        (lambda: cubic("20", 68, 4), "theta0 must be a single finite number, got '20'"),
        (lambda: cubic([20, 30], 68, 4), "got [20, 30]"),
        (lambda: quintic(20, 68, 4, accf=float("-inf")), "accf must be a finite number, got -inf"),
        (lambda: quintic(20, 68, -2), "tf must be > 0 seconds, got -2"),
        (lambda: cubic(20, 68, 4).sample(0), "dt must be > 0 seconds, got 0"),
        (lambda: cubic(20, 68, 4).sample(-0.1), "dt must be > 0 seconds, got -0.1"),
        (lambda: via_points([20, 50, 68], [0, 2, 2]), "times[2] = 2.0"),
        (lambda: via_points([20, 50, 68], [0, 3, 2]), "strictly increasing"),
        (lambda: via_points([20, 50, 68], [0, 2]), "angles has 3 values but times has 2"),
        (lambda: via_points([20], [0]), "at least 2 points"),
        (lambda: via_points([20, 50], [0, 1], mode="fast"), "unknown mode 'fast'"),
        (lambda: via_points([20, 50], [0, 1], mode="fast"), "'stop', 'heuristic', 'smooth'"),
        (lambda: via_points([20, float("nan")], [0, 1]), "angles[1] = nan"),
        (lambda: via_points([20, 50], [0, float("inf")]), "times[1] = inf"),
        (lambda: via_points([20, 50], [0, 1], vf=float("nan")), "vf must be a finite number"),
        (lambda: via_points([[0, 1], [2, 3]], [0, 1]), "joint_trajectory"),
        (lambda: via_points(["a", "b"], [0, 1]), "['a', 'b']"),
        (lambda: joint_trajectory([0, 45, 90], [0, 1, 2]), "got shape (3,)"),
        (lambda: joint_trajectory([[0, 45], [1, 2]], [0, 1], mode="Smooth"), "'Smooth'"),
        (lambda: joint_trajectory([[0, 45], [1, 2]], [0, 1], v0=[1, 2, 3]), "[1, 2, 3]"),
        (lambda: joint_trajectory([[0, 45], [1, 2]], [1, 0]), "times[1] = 0.0"),
    ],
)
def test_bad_input_names_the_value(call, fragment):
    with pytest.raises(InvalidInputError) as info:
        call()
    assert fragment in str(info.value)
    assert isinstance(info.value, ValueError)
    assert ";" in str(info.value)  # the message goes on to say how to fix it


def test_unknown_keywords_are_refused():
    with pytest.raises(TypeError):
        cubic(20, 68, 4, vo=1)  # misspelt v0
    with pytest.raises(TypeError):
        via_points([20, 50], [0, 1], modes="stop")
    with pytest.raises(TypeError):
        quintic(20, 68, 4, a0=1)


def test_huge_sample_counts_are_refused():
    with pytest.raises(InvalidInputError, match="samples"):
        cubic(20, 68, 4).sample(1e-9)


def test_polynomial_segment_checks():
    with pytest.raises(InvalidInputError, match="duration must be > 0"):
        PolynomialSegment([1, 2], duration=0)
    with pytest.raises(InvalidInputError, match=r"coefficients\[1\] = nan"):
        PolynomialSegment([1, math.nan], duration=1)
