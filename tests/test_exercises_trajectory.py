"""The checkers of notebooks 05-08: right answers, typical wrong ones, garbage, no leaks."""

import math

import numpy as np
import pytest

from lecturekit import GridMap, examples
from lecturekit.exercises.base import Feedback
from lecturekit.exercises.trajectory import (
    _quoted_numbers,
    check_cubic_coefficients,
    check_dstar_raise,
    check_grid_expansions,
    check_heuristic_admissible_on_grid,
    check_peak_velocity,
    check_replan_cost,
    check_roadmap_path,
    check_segment_test,
    check_trajectory_values,
    check_via_velocities,
)
from lecturekit.roadmap import visibility_graph
from lecturekit.search import astar, dijkstra
from lecturekit.trajectory import cubic, via_points

GARBAGE = ["twenty", {1, 2}, object(), True, [None, None, None, None], np.zeros((2, 2))]


def leaks(fb: Feedback, secrets, allowed=()) -> list:
    """Values quoted in the message that equal a secret (and were not the student's own)."""
    out = []
    for token, value in _quoted_numbers(fb.message):
        if any(abs(value - a) < 1e-9 for a in allowed):
            continue
        if any(abs(s) > 1e-9 and abs(value - s) <= 0.5 * 10 ** -(len(token.split(".")[1]) if "." in token
                                                                  else 0) for s in secrets):
            out.append(token)
    return out


def assert_wrong(fb, *words, secrets=(), allowed=()):
    assert isinstance(fb, Feedback)
    assert fb.status == "wrong", fb
    for w in words:
        assert w in fb.message, (w, fb.message)
    assert not leaks(fb, secrets, allowed), fb.message


# ---------------------------------------------------------------------- cubic coefficients
LECTURE = (20, 68, 4)
RIGHT = cubic(*LECTURE).coefficients       # the library's own numbers, never typed in


@pytest.mark.parametrize("answer", [
    RIGHT, list(RIGHT), np.array(RIGHT), tuple(int(round(c)) if float(c).is_integer() else c for c in RIGHT),
    dict(zip(("a0", "a1", "a2", "a3"), RIGHT)), tuple(round(c, 2) for c in RIGHT),
])
def test_cubic_right_answers_in_any_form(answer):
    assert check_cubic_coefficients(*LECTURE, answer).correct


def test_cubic_rounded_answer_for_an_awkward_move_is_accepted():
    exact = cubic(15, 63, 3).coefficients   # a3 = -96/27 = -3.5555...
    assert check_cubic_coefficients(15, 63, 3, [round(c, 2) for c in exact]).correct


def _with(index, value, base=RIGHT):
    out = list(base)
    out[index] = value
    return out


@pytest.mark.parametrize("answer,words", [
    (_with(3, -2 * 48 / 4**2), ["a3", "tf²", "tf³"]),                    # T4: a3 with tf²
    (_with(3, -RIGHT[3]), ["wrong sign", "a3"]),                         # sign of a3
    (_with(1, 20), ["a1", "θ̇(0)", "at rest"]),                           # forgot a1 = 0 from θ̇(0) = 0
    (_with(1, 3), ["a1", "θ̇(0)"]),
    (_with(0, 68), ["a0", "start angle, not the goal"]),
    (_with(2, 3 * 48 / 4), ["a2", "tf², not tf"]),
    (_with(2, -RIGHT[2]), ["a2", "sign"]),
    ([20, 0, 6, -1], ["slipped", "16 a2 + 48 a3 = 48", "64 a3"]),       # T2: the second slide
    ([20, 0, 6, -12], ["slipped", "16 a2 + 4 a3 = 48"]),                 # T1: the first slide
    (list(reversed(RIGHT)), ["reverse order"]),
    ([RIGHT[0], RIGHT[1], RIGHT[3], RIGHT[2]], ["swapped"]),
])
def test_cubic_typical_mistakes_are_named(answer, words):
    fb = check_cubic_coefficients(*LECTURE, answer)
    assert_wrong(fb, *words, secrets=RIGHT, allowed=list(answer) + list(LECTURE))


def test_cubic_for_a_downward_move():
    right = cubic(30, -15, 3).coefficients
    assert check_cubic_coefficients(30, -15, 3, right).correct
    fb = check_cubic_coefficients(30, -15, 3, _with(3, -right[3], right))
    assert_wrong(fb, "wrong sign", "smaller angle", secrets=right, allowed=[30, -15, 3, -right[3]])
    fb = check_cubic_coefficients(30, -15, 3, _with(3, -2 * -45 / 9, right))
    assert_wrong(fb, "tf²", secrets=right)


def test_cubic_with_start_and_end_velocities():
    right = cubic(0, 90, 2, v0=10, vf=-5).coefficients
    assert check_cubic_coefficients(0, 90, 2, right, v0=10, vf=-5).correct
    fb = check_cubic_coefficients(0, 90, 2, _with(1, 0, right), v0=10, vf=-5)
    assert_wrong(fb, "a1", "velocity v0")


@pytest.mark.parametrize("answer", [None, ...])
def test_cubic_not_answered(answer):
    fb = check_cubic_coefficients(*LECTURE, answer)
    assert fb.status == "not answered" and "not answered yet" in str(fb)


@pytest.mark.parametrize("answer,word", [
    ("1, 2, 3, 4", "text"), ([1, 2, 3], "quadratic"), ([1, 2, 3, 4, 5, 6], "quintic"),
    (5, "one number"), ([1, "x", 3, 4], "not a number"), ({"a0": 1}, "no key"),
    (cubic(*LECTURE), "trajectory object"), ([1, 2, math.inf, 4], "infinite"),
] + [(g, "") for g in GARBAGE])
def test_cubic_garbage_gets_advice(answer, word):
    fb = check_cubic_coefficients(*LECTURE, answer)
    assert fb.status == "invalid", fb
    assert word in fb.message
    assert not leaks(fb, RIGHT, [1, 2, 3, 4, 5, 6])


def test_cubic_no_message_ever_quotes_a_coefficient():
    rng = np.random.default_rng(3)
    for _ in range(200):
        guess = list(RIGHT)
        k = int(rng.integers(0, 4))
        guess[k] = float(rng.choice([-1, 1]) * rng.integers(0, 40) / 2)
        fb = check_cubic_coefficients(*LECTURE, guess)
        assert not leaks(fb, RIGHT, guess + list(LECTURE)), (guess, fb.message)


# ---------------------------------------------------------------------- peak velocity
PEAK = cubic(*LECTURE).peak_velocity


@pytest.mark.parametrize("answer", [
    (PEAK.value, PEAK.t), [PEAK.value, PEAK.t], np.array([PEAK.value, PEAK.t]), PEAK,
    {"value": PEAK.value, "t": PEAK.t}, (int(PEAK.value), int(PEAK.t)),
])
def test_peak_right(answer):
    assert check_peak_velocity(*LECTURE, answer).correct


def test_peak_signed_for_a_downward_move():
    traj = cubic(68, 20, 4)
    p = traj.peak_velocity
    assert check_peak_velocity(68, 20, 4, (traj.velocity(p.t), p.t)).correct
    assert check_peak_velocity(68, 20, 4, (p.value, p.t)).correct


@pytest.mark.parametrize("answer,words", [
    ((PEAK.value, 4), ["at rest", "end"]),                          # peak at the wrong time
    ((PEAK.value, 0), ["at rest"]),
    ((PEAK.value, 1), ["time is not"]),
    ((48 / 4, PEAK.t), ["average velocity"]),
    ((-PEAK.value, PEAK.t), ["sign"]),
    ((cubic(*LECTURE).velocity(1), 1), ["not the largest", "θ̈(t)"]),
    ((PEAK.value + 5, PEAK.t), ["time is right"]),
])
def test_peak_typical_mistakes(answer, words):
    fb = check_peak_velocity(*LECTURE, answer)
    assert_wrong(fb, *words, secrets=[PEAK.value, PEAK.t], allowed=list(answer) + list(LECTURE))


def test_peak_acceleration_given_instead_of_velocity():
    move = (10, 70, 5)                       # here θ̈(0) = 14.4 differs from the peak velocity
    p = cubic(*move).peak_velocity
    assert_wrong(check_peak_velocity(*move, (cubic(*move).acceleration(0), p.t)), "acceleration",
                 secrets=[p.value, p.t], allowed=[cubic(*move).acceleration(0)] + list(move))


def test_peak_from_the_slipped_velocity_t5():
    # θ̇ = 18t − 4.5t³ peaks where 18 = 13.5 t²
    t = math.sqrt(18 / 13.5)
    fb = check_peak_velocity(*LECTURE, (18 * t - 4.5 * t**3, t))
    assert_wrong(fb, "T5", "t²", secrets=[PEAK.value, PEAK.t])


@pytest.mark.parametrize("answer,status", [(None, "not answered"), (..., "not answered"),
                                           (18, "invalid"), ("18 at 2", "invalid"),
                                           ({"speed": 1}, "invalid"), ([1, 2, 3], "invalid")])
def test_peak_garbage(answer, status):
    assert check_peak_velocity(*LECTURE, answer).status == status


# ---------------------------------------------------------------------- θ, θ̇, θ̈ at t
def test_values_right_and_wrong():
    traj = cubic(*LECTURE)
    right = (traj.position(1), traj.velocity(1), traj.acceleration(1))
    assert check_trajectory_values(*LECTURE, 1, right).correct
    assert check_trajectory_values(*LECTURE, 1, list(np.round(right, 3))).correct
    a0, a1, a2, a3 = traj.coefficients
    t5 = (right[0], 2 * a2 * 3 + 3 * a3 * 27, right[2])      # at t = 3 with t³
    right3 = (traj.position(3), traj.velocity(3), traj.acceleration(3))
    assert_wrong(check_trajectory_values(*LECTURE, 3, (right3[0], t5[1], right3[2])), "T5",
                 secrets=right3, allowed=[t5[1], right3[0], right3[2], 3])
    assert_wrong(check_trajectory_values(*LECTURE, 1, (right[0], right[1], -right[2])), "sign",
                 secrets=right)
    assert_wrong(check_trajectory_values(*LECTURE, 1, (math.radians(right[0]), 0, 0)), "radians",
                 secrets=right)
    assert check_trajectory_values(*LECTURE, 1, None).status == "not answered"
    assert check_trajectory_values(*LECTURE, 1, "27.5").status == "invalid"


# ---------------------------------------------------------------------- via points
ANGLES, TIMES = [20, 50, 68], [0, 2, 4]


def test_via_right():
    v = via_points(ANGLES, TIMES).via_velocities
    assert check_via_velocities(ANGLES, TIMES, [v[1]]).correct
    assert check_via_velocities(ANGLES, TIMES, v[1]).correct           # one via point: a number
    assert check_via_velocities(ANGLES, TIMES, list(v)).correct        # every knot
    assert check_via_velocities(ANGLES, TIMES, [0], mode="stop").correct


@pytest.mark.parametrize("answer,words", [
    ([0], ["mode 'stop'"]),
    ([15], ["one segment"]),
    ([9], ["one segment"]),
    ([24], ["added the two slopes"]),
])
def test_via_typical_mistakes(answer, words):
    secret = via_points(ANGLES, TIMES).via_velocities[1:-1]
    assert_wrong(check_via_velocities(ANGLES, TIMES, answer), *words, secrets=secret,
                 allowed=answer + ANGLES + TIMES)


def test_via_angle_changes_not_divided_by_durations():
    angles, times = [0, 30, 90], [0, 3, 5]       # slopes 10 and 30
    secret = via_points(angles, times).via_velocities[1:-1]
    assert_wrong(check_via_velocities(angles, times, [45]), "divide", secrets=secret,
                 allowed=[45] + angles + times)


def test_via_direction_change_stops_the_joint():
    assert_wrong(check_via_velocities([20, 50, 20], [0, 2, 4], [0.5]), "changes direction")


def test_via_garbage():
    assert check_via_velocities(ANGLES, TIMES, None).status == "not answered"
    assert check_via_velocities(ANGLES, TIMES, "twelve").status == "invalid"
    assert check_via_velocities(ANGLES, TIMES, [1, 2]).status == "invalid"


# ---------------------------------------------------------------------- grids
GRID = GridMap.from_text("""
..........
.######...
......#...
.####.#.G.
......#...
S.........""", connectivity=8)


def test_expansions_right_and_wrong():
    r = astar(GRID, GRID.start, GRID.goal)
    assert check_grid_expansions(GRID, GRID.start, GRID.goal, r.expansions).correct
    assert check_grid_expansions(GRID, GRID.start, GRID.goal, float(r.expansions)).correct
    assert check_grid_expansions(GRID, GRID.start, GRID.goal, np.int64(r.expansions)).correct
    d = dijkstra(GRID, GRID.start, GRID.goal).expansions
    if d != r.expansions:
        assert_wrong(check_grid_expansions(GRID, GRID.start, GRID.goal, d), "Dijkstra",
                     secrets=[r.expansions], allowed=[d])
    assert_wrong(check_grid_expansions(GRID, GRID.start, GRID.goal, len(GRID)), "every free cell",
                 secrets=[r.expansions], allowed=[len(GRID)])
    assert_wrong(check_grid_expansions(GRID, GRID.start, GRID.goal, len(r.path)), "on the path",
                 secrets=[r.expansions], allowed=[len(r.path)])
    assert check_grid_expansions(GRID, GRID.start, GRID.goal, None).status == "not answered"
    for g in ("many", 2.5, -1, [3]):
        assert check_grid_expansions(GRID, GRID.start, GRID.goal, g).status == "invalid"


def manhattan(cell, goal=GRID.goal):
    return abs(cell[0] - goal[0]) + abs(cell[1] - goal[1])


def test_heuristic_on_grid():
    def octile(cell, goal=GRID.goal):
        dr, dc = abs(cell[0] - goal[0]), abs(cell[1] - goal[1])
        return max(dr, dc) + (math.sqrt(2) - 1) * min(dr, dc)

    assert check_heuristic_admissible_on_grid(GRID, GRID.goal, octile).correct
    assert check_heuristic_admissible_on_grid(GRID, GRID.goal, "euclidean").status == "invalid"  # a name
    fb = check_heuristic_admissible_on_grid(GRID, GRID.goal, manhattan)
    assert_wrong(fb, "Manhattan", "diagonal")
    fb = check_heuristic_admissible_on_grid(GRID, GRID.goal, lambda c: 3 * manhattan(c))
    assert_wrong(fb, "not admissible")
    fb = check_heuristic_admissible_on_grid(GRID, GRID.goal, lambda c: 0, better_than="euclidean",
                                            start=GRID.start)
    assert_wrong(fb, "admissible, but")
    assert check_heuristic_admissible_on_grid(GRID, GRID.goal, octile, better_than="zero",
                                              start=GRID.start).correct
    assert check_heuristic_admissible_on_grid(GRID, GRID.goal, None).status == "not answered"
    assert check_heuristic_admissible_on_grid(GRID, GRID.goal, 5).status == "invalid"
    assert check_heuristic_admissible_on_grid(GRID, GRID.goal, "nonsense").status == "invalid"
    assert check_heuristic_admissible_on_grid(GRID, GRID.goal, lambda c: c[5]).status == "invalid"
    assert check_heuristic_admissible_on_grid(GRID, GRID.goal, lambda c: -1).status == "invalid"


# ---------------------------------------------------------------------- replanning
SC = examples.dstar_grid()
AT, BLOCKED = SC.discoveries[0]["at"], SC.discoveries[0]["blocked"]


def _new_cost():
    g = SC.grid.copy()
    g.set_blocked(BLOCKED)
    return g, astar(g, AT, SC.goal)


def test_replan_right_and_wrong():
    g, new = _new_cost()
    assert check_replan_cost(SC.grid, AT, SC.goal, BLOCKED, new.cost).correct
    assert check_replan_cost(SC.grid, AT, SC.goal, BLOCKED, round(new.cost, 2)).correct
    old = astar(SC.grid, AT, SC.goal).cost
    assert_wrong(check_replan_cost(SC.grid, AT, SC.goal, BLOCKED, old), "before the discovery",
                 secrets=[new.cost], allowed=[old])
    from_start = astar(g, SC.start, SC.goal).cost
    if not math.isclose(from_start, new.cost):
        assert_wrong(check_replan_cost(SC.grid, AT, SC.goal, BLOCKED, from_start), "original start",
                     secrets=[new.cost], allowed=[from_start])
    steps = len(new.path) - 1
    if not math.isclose(steps, new.cost):
        assert_wrong(check_replan_cost(SC.grid, AT, SC.goal, BLOCKED, steps), "√2",
                     secrets=[new.cost], allowed=[steps])
    assert check_replan_cost(SC.grid, AT, SC.goal, BLOCKED, None).status == "not answered"
    assert check_replan_cost(SC.grid, AT, SC.goal, BLOCKED, "far").status == "invalid"
    assert SC.grid.is_free(BLOCKED[0])  # the checker did not change the scenario's map


def test_replan_unreachable_goal_is_infinite():
    grid = GridMap.from_text("S.#.G", connectivity=4)
    assert check_replan_cost(grid, (0, 0), (0, 4), [], math.inf).correct
    assert check_replan_cost(grid, (0, 0), (0, 4), [], "inf").correct
    walled = GridMap.from_text("S...G")
    assert_wrong(check_replan_cost(walled, (0, 0), (0, 4), [(0, 2)], 4), "math.inf if none")


# ---------------------------------------------------------------------- roadmaps
POLYS = [[(1, 1), (3, 1), (3, 3), (1, 3)]]


def test_roadmap_path():
    best = astar(visibility_graph(POLYS, (0, 2), (4, 2)), "S", "G")
    assert check_roadmap_path(POLYS, (0, 2), (4, 2), best.path).correct
    assert check_roadmap_path(POLYS, (0, 2), (4, 2), "-".join(best.path)).correct
    assert_wrong(check_roadmap_path(POLYS, (0, 2), (4, 2), ["S", "G"]), "cannot see")
    assert_wrong(check_roadmap_path(POLYS, (0, 2), (4, 2), ["S", "A1", "A3", "G"]), "A1 and A3")
    assert_wrong(check_roadmap_path(POLYS, (0, 2), (4, 2), ["A1", "G"]), "starts at 'S'")
    longer = ["S", "A1", "A2", "A3", "G"]
    assert_wrong(check_roadmap_path(POLYS, (0, 2), (4, 2), longer), "shorter", secrets=[best.cost])
    assert check_roadmap_path(POLYS, (0, 2), (4, 2), None).status == "not answered"
    assert check_roadmap_path(POLYS, (0, 2), (4, 2), ["S", "Q9", "G"]).status == "invalid"
    assert check_roadmap_path(POLYS, (0, 2), (4, 2), 7).status == "invalid"


def crosses(p, q, a, b):                       # a student's own, right test
    def side(u, v, w):
        return (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0])
    return side(a, b, p) * side(a, b, q) < 0 and side(p, q, a) * side(p, q, b) < 0


def test_segment_test_checker():
    assert check_segment_test(crosses).correct

    def touching_counts(p, q, a, b):           # uses <= 0: touching counted as crossing
        def o(u, v, w):
            return (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0])
        return o(a, b, p) * o(a, b, q) <= 0 and o(p, q, a) * o(p, q, b) <= 0

    def one_side_only(p, q, a, b):             # tests only one segment against the other
        def o(u, v, w):
            return (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0])
        return o(a, b, p) * o(a, b, q) < 0

    assert_wrong(check_segment_test(touching_counts), "touching")
    assert_wrong(check_segment_test(one_side_only), "both segments")
    assert_wrong(check_segment_test(lambda p, q, a, b: False), "opposite sides")
    assert check_segment_test(None).status == "not answered"
    assert check_segment_test(3).status == "invalid"
    assert check_segment_test(lambda p, q: True).status == "invalid"
    assert check_segment_test(lambda p, q, a, b: 1).status == "invalid"


# ---------------------------------------------------------------------- D*: the first RAISE state
def _first_raise():
    from lecturekit.search.dstar import DStar

    p = DStar(SC.grid, SC.start, SC.goal, trace=True)
    p.plan()
    p.move_to(AT)
    p.set_blocked(BLOCKED)
    begin = len(p.trace.raw)
    p.replan()
    events = p.trace.events[begin:]
    first = next(ev for ev in events if ev.kind == "raise")
    lower_first = next(ev for ev in events if ev.kind == "expand")
    others = [ev.node for ev in events if ev.kind == "raise"][1:]
    return first, lower_first, others


def test_dstar_raise_right_and_wrong():
    first, lower_first, others = _first_raise()
    assert first.g < first.h == math.inf                 # k = min(h_old, h_new) = h_old
    assert check_dstar_raise(SC, (first.node, first.g)).correct
    assert check_dstar_raise(SC, [list(first.node), round(first.g, 2)]).correct
    assert check_dstar_raise(SC, {"cell": first.node, "k": first.g}).correct
    secret = [first.g]
    assert_wrong(check_dstar_raise(SC, (first.node, math.inf)), "min(h_old, h_new)", secrets=secret)
    assert_wrong(check_dstar_raise(SC, (lower_first.node, lower_first.g)), "LOWER", secrets=secret,
                 allowed=[lower_first.g, *lower_first.node])
    assert_wrong(check_dstar_raise(SC, (others[0], 1)), "not the first", secrets=secret,
                 allowed=[1, *others[0]])
    far = (4, 7)
    assert_wrong(check_dstar_raise(SC, (far, 1)), "never becomes a RAISE", secrets=secret,
                 allowed=[1, *far])
    for msg_cell in ((lower_first.node, 1), (others[0], 1), (far, 1)):
        assert str(first.node) not in check_dstar_raise(SC, msg_cell).message


@pytest.mark.parametrize("answer,status", [
    (None, "not answered"), (..., "not answered"), ("(1,4)", "invalid"), ((1, 4), "invalid"),
    (((1, 4), "two"), "invalid"), (((1.5, 4), 2), "invalid"), ([1, 2, 3], "invalid"),
])
def test_dstar_raise_garbage(answer, status):
    assert check_dstar_raise(SC, answer).status == status
