"""Bad input to the widgets: a catalogue, one line per case.

The rule (``lecturekit/widgets/_controls.py``): an *action* (a public method
such as ``go(k)`` or ``set_start(cell)``) with a bad value shows the
lecturekit error's message in the widget's error area, keeps the state it
showed, returns normally, and raises the error too when ``raise_errors`` is
on; a *control* (button, slider, box, dropdown) shows the message and never
raises; a *query* (``node_status``, ``counters_at``) raises.  After each bad
value a good action must still work and clear the message.
"""

import contextlib
import logging
import math

import pytest
from widget_helpers import fast_pictures  # noqa: F401 (autouse: pictures as digests)

from lecturekit import GridMap, examples
from lecturekit.errors import BlockedCellError, InvalidInputError, LecturekitError, NodeNotFoundError
from lecturekit.search import astar, dijkstra, dijkstra_table
from lecturekit.widgets import (
    ArmAnimator,
    DijkstraTableStepper,
    GridStepper,
    PngFigure,
    ReplanStepper,
    SearchStepper,
    StepControls,
    TrajectoryExplorer,
    check_environment,
)

INF, NAN, HUGE = math.inf, math.nan, 10**400
MAP = "S..#\n.#..\n...G"   # 3x4: walls at (0, 3) and (1, 1)
IIE, NNF, BCE = InvalidInputError, NodeNotFoundError, BlockedCellError


# ---------------------------------------------------------------- the widgets, built once
def _make(kind):
    if kind == "controls":
        # a find_next that answers a step that does not exist: the jump button shows why
        return StepControls(4, lambda k: None, jumps={"next x": "x"}, find_next=lambda k, kinds: 99)
    if kind == "search":
        return SearchStepper(dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True))
    if kind == "gsearch":
        grid = GridMap.from_text(MAP)
        return SearchStepper(astar(grid, grid.start, grid.goal, trace=True))
    if kind == "table":
        return DijkstraTableStepper(dijkstra_table(examples.dijkstra_af().graph, "A", goal="F"),
                                    show_graph=False)
    if kind == "grid":
        return GridStepper(MAP, algorithm="astar", compare="bfs", fig_width=2.4, dpi=40)
    if kind == "replan":
        return ReplanStepper(examples.dstar_grid(), "dstarlite", fig_width=2.4, dpi=40)
    if kind == "explorer":
        return TrajectoryExplorer()
    if kind == "animator":
        return ArmAnimator(frames=5)
    raise AssertionError(kind)


@pytest.fixture(scope="module")
def widgets():
    cache = {}

    def get(kind):
        if kind not in cache:
            cache[kind] = _make(kind)
        return cache[kind]

    return get


def state(kind, w):
    """Everything a bad value must leave as it was."""
    if kind == "controls":
        return (w.step, w.n_steps)
    if kind == "explorer":
        boxes = tuple(getattr(w, f"{n}_{p}").value for n in ("theta0", "thetaf", "tf")
                      for p in ("slider", "text"))
        return (w.values, boxes, w.v0_text.value, w.vf_text.value, w.kind_toggle.value,
                bytes(w.plot.value), w.coefficients.value, w.via_table.value)
    if kind == "animator":
        return (w.index, w.label.value, bytes(w.arm_plot.value), bytes(w.joint_plot.value))
    base = (w.step, w.view())
    if kind == "grid":
        return base + (w.grid.to_text(), w.start, w.goal, w.algorithm, w.heuristic, w.compare,
                       w.grid.connectivity, w.algorithm_dropdown.value, w.compare_dropdown.value,
                       w.heuristic_dropdown.value, w.connectivity_toggle.value)
    if kind == "replan":
        return base + (w.algorithm, w.planner_dropdown.value)
    return base


def good_action(kind, w):
    """A good action after the bad one: it works, and the message goes."""
    before = state(kind, w)
    if kind == "controls":
        w.go((w.step + 1) % (w.n_steps + 1))
    elif kind == "explorer":
        assert w.apply(tf=w.values["tf"] + 0.5 if w.values["tf"] < 8 else 2.0) is True
    elif kind == "animator":
        w.go((w.index + 1) % len(w.times))
    else:
        w.next() if w.step < w.n_steps else w.prev()
    assert w.error_message == "" and w.last_error is None
    assert state(kind, w) != before


@contextlib.contextmanager
def raising(w, on=True):
    old = w.raise_errors
    w.raise_errors = on
    try:
        yield
    finally:
        w.raise_errors = old


def boom(*_args, **_kwargs):
    raise RuntimeError("boom")


def patched(w, name, replacement, action):
    """Run ``action()`` with ``w.name`` replaced (an 'unexpected' failure inside the widget)."""
    missing = object()
    old = w.__dict__.get(name, missing)
    setattr(w, name, replacement)
    try:
        return action()
    finally:
        if old is missing:
            delattr(w, name)
        else:
            setattr(w, name, old)


def step_button(w):
    """A button that moves: next, or prev at the last step."""
    at_end = (w.index == len(w.times) - 1) if hasattr(w, "times") else w.step == w.n_steps
    return w.prev_button if at_end else w.next_button


def via(w, angles, times):
    w.via_angles.value, w.via_times.value = angles, times
    return w.apply_via()


def via_click(w, angles, times):
    w.via_angles.value, w.via_times.value = angles, times
    w.via_apply.click()


def cell_click(w, button, row, col):
    w.row_input.value, w.col_input.value = row, col
    getattr(w, f"{button}_button").click()


# ---------------------------------------------------------------- actions called from code
# (widget, the action, the lecturekit error, a phrase of its message)
CODE = [
    ("controls", lambda w: w.go(INF), IIE, "step inf is not a whole number; give 0 to 4"),
    ("controls", lambda w: w.go(-INF), IIE, "step -inf is not a whole number"),
    ("controls", lambda w: w.go(NAN), IIE, "step nan is not a whole number"),
    ("controls", lambda w: w.go(HUGE), IIE, "is out of range: steps run from 0 to 4"),
    ("controls", lambda w: w.go(1e300), IIE, "step 1e+300 is out of range"),
    ("controls", lambda w: w.go(99), IIE, "step 99 is out of range: steps run from 0 to 4"),
    ("controls", lambda w: w.go(-1), IIE, "step -1 is out of range"),
    ("controls", lambda w: w.go(2.5), IIE, "step 2.5 is not a whole number"),
    ("controls", lambda w: w.go("3"), IIE, "step '3' is not a whole number"),
    ("controls", lambda w: w.go(None), IIE, "step None is not a whole number"),
    ("controls", lambda w: w.go(True), IIE, "step True is not a whole number"),
    ("controls", lambda w: w.go([1]), IIE, "step [1] is not a whole number"),
    ("controls", lambda w: w.jump("nope"), IIE, "no jump button 'nope'; there are 'next x'"),
    ("controls", lambda w: w.jump([]), IIE, "no jump button []"),
    ("controls", lambda w: w.set_n_steps(-1), IIE, "n_steps must be >= 0"),
    ("controls", lambda w: w.set_n_steps(INF), IIE, "n_steps must be a whole number"),
    ("controls", lambda w: w.set_n_steps(4, step=9), IIE, "step 9 is out of range"),
    ("controls", lambda w: w.set_jumps(5, None), IIE, "jumps must be a dict"),
    ("search", lambda w: w.go(INF), IIE, "step inf is not a whole number; give 0 to 6"),
    ("search", lambda w: w.go(-INF), IIE, "step -inf is not a whole number"),
    ("search", lambda w: w.go(42), IIE, "step 42 is out of range: steps run from 0 to 6"),
    ("search", lambda w: w.inspect("Q"), NNF, "node 'Q' is not a node of this graph"),
    ("search", lambda w: w.inspect(None), NNF, "is not a node of this graph"),
    ("gsearch", lambda w: w.inspect("(9, 9)"), NNF, "is not a cell of this 3x4 grid"),
    ("gsearch", lambda w: w.inspect("((((" * 100), NNF, "is not a cell of this 3x4 grid"),
    ("table", lambda w: w.go(INF), IIE, "step inf is not a whole number; give 0 to 10"),
    ("table", lambda w: w.go(11), IIE, "step 11 is out of range"),
    ("grid", lambda w: w.go(INF), IIE, "step inf is not a whole number"),
    ("grid", lambda w: w.set_start(5), NNF, "start 5 is not a cell of this 3x4 grid"),
    ("grid", lambda w: w.set_start(None), NNF, "start None is not a cell"),
    ("grid", lambda w: w.set_start("x"), NNF, "start 'x' is not a cell"),
    ("grid", lambda w: w.set_start((0,)), NNF, "start (0,) is not a cell"),
    ("grid", lambda w: w.set_start((0, 0, 0)), NNF, "start (0, 0, 0) is not a cell"),
    ("grid", lambda w: w.set_start((1.5, 0)), NNF, "start (1.5, 0) is not a cell"),
    ("grid", lambda w: w.set_start((INF, 0)), NNF, "start (inf, 0) is not a cell"),
    ("grid", lambda w: w.set_start((HUGE, 0)), NNF, "is not a cell of this 3x4 grid"),
    ("grid", lambda w: w.set_start((True, False)), NNF, "start (True, False) is not a cell"),
    ("grid", lambda w: w.set_start((9, 9)), NNF, "start (9, 9) is not a cell of this 3x4 grid"),
    ("grid", lambda w: w.set_start((0, 3)), BCE, "start (0, 3) is inside an obstacle"),
    ("grid", lambda w: w.set_goal((1, 1)), BCE, "goal (1, 1) is inside an obstacle"),
    ("grid", lambda w: w.set_goal([-1, 0]), NNF, "goal [-1, 0] is not a cell"),
    ("grid", lambda w: w.toggle_wall(w.start), BCE, "is the start; a wall cannot go there"),
    ("grid", lambda w: w.toggle_wall(w.goal), BCE, "is the goal; a wall cannot go there"),
    ("grid", lambda w: w.toggle_wall(None), NNF, "cell None is not a cell"),
    ("grid", lambda w: w.set_heuristic("bogus"), IIE, "unknown grid heuristic 'bogus'"),
    ("grid", lambda w: w.set_heuristic(None), IIE, "unknown grid heuristic None"),
    ("grid", lambda w: w.set_heuristic(5), IIE, "unknown grid heuristic 5"),
    ("grid", lambda w: w.set_heuristic(lambda c: 0), IIE, "for your own h(cell) call astar"),
    ("grid", lambda w: w.set_heuristic({(0, 0): 1}), IIE, "unknown grid heuristic {(0, 0): 1}"),
    ("grid", lambda w: w.set_algorithm("greedy"), IIE, "unknown algorithm 'greedy'"),
    ("grid", lambda w: w.set_algorithm(None), IIE, "unknown algorithm None"),
    ("grid", lambda w: w.set_algorithm("bfs", compare="greedy"), IIE, "unknown comparison 'greedy'"),
    ("grid", lambda w: w.set_compare(5), IIE, "unknown comparison 5"),
    ("grid", lambda w: w.set_connectivity(6), IIE, "connectivity must be 4 or 8, got 6"),
    ("grid", lambda w: w.set_connectivity(None), IIE, "connectivity must be 4 or 8, got None"),
    ("grid", lambda w: w.set_connectivity(True), IIE, "connectivity must be 4 or 8, got True"),
    ("grid", lambda w: w.set_connectivity("8"), IIE, "connectivity must be 4 or 8, got '8'"),
    ("grid", lambda w: w.apply_map(None), IIE, "the map must be text"),
    ("grid", lambda w: w.apply_map(5), IIE, "the map must be text"),
    ("grid", lambda w: w.apply_map(""), IIE, "the map is empty"),
    ("grid", lambda w: w.apply_map("S.."), IIE, "the map has no G"),
    ("grid", lambda w: w.apply_map("S.X\n..G"), IIE, "unknown map character 'X'"),
    ("grid", lambda w: w.apply_map("S" + "." * 30000 + "G"), IIE, "the widget takes at most 20000"),
    ("replan", lambda w: w.go(INF), IIE, "step inf is not a whole number"),
    ("replan", lambda w: w.set_planner("astar"), IIE, "unknown planner 'astar'"),
    ("replan", lambda w: w.set_planner(None), IIE, "unknown planner None"),
    ("replan", lambda w: w.set_planner(5), IIE, "unknown planner 5"),
    ("explorer", lambda w: w.apply(tf=1e120), IIE, "tf = 1e+120 s is out of range"),
    ("explorer", lambda w: w.apply(tf=1e-200), IIE, "tf = 1e-200 s is out of range"),
    ("explorer", lambda w: w.apply(tf=1e308), IIE, "the explorer plots a duration from 0.001 to 10000 s"),
    ("explorer", lambda w: w.apply(tf=0), IIE, "tf must be > 0 seconds, got 0.0"),
    ("explorer", lambda w: w.apply(tf=-2), IIE, "tf must be > 0 seconds, got -2.0"),
    ("explorer", lambda w: w.apply(tf=INF), IIE, "tf must be a finite number, got inf"),
    ("explorer", lambda w: w.apply(tf=NAN), IIE, "tf must be a finite number"),
    ("explorer", lambda w: w.apply(tf=HUGE), IIE, "too large"),
    ("explorer", lambda w: w.apply(tf="x"), IIE, "tf must be a single finite number, got 'x'"),
    ("explorer", lambda w: w.apply(theta0=1e120), IIE, "theta0 = 1e+120 deg is out of range"),
    ("explorer", lambda w: w.apply(thetaf=-1e9), IIE, "thetaf = -1e+09 deg is out of range"),
    ("explorer", lambda w: w.apply(v0=1e120), IIE, "v0 = 1e+120 deg/s is out of range"),
    ("explorer", lambda w: w.apply(vf=NAN), IIE, "vf must be a finite number"),
    ("explorer", lambda w: w.apply(kind="septic"), IIE, "unknown kind 'septic'"),
    ("explorer", lambda w: w.apply(kind=[]), IIE, "unknown kind []"),
    ("explorer", lambda w: w.apply(tff=3), IIE, "unknown setting 'tff'"),
    ("explorer", lambda w: via(w, "20, x", "0, 2"), IIE, "angles: 'x' (entry 2) is not a number"),
    ("explorer", lambda w: via(w, "20, 50, 68", "0, 2"), IIE, "angles has 3 values but times has 2"),
    ("explorer", lambda w: via(w, "1, 2", "0, 1e-200"), IIE, "times: segment 1 lasts 1e-200 s"),
    ("explorer", lambda w: via(w, "1e300, 2", "0, 1"), IIE, "angles: 1e+300 (entry 1) is out of range"),
    ("explorer", lambda w: via(w, "1, 2", "0, 1e300"), IIE, "times: 1e+300 (entry 2) is out of range"),
    ("explorer", lambda w: via(w, ", ".join(["1"] * 101), ", ".join(map(str, range(101)))), IIE,
     "angles has 101 values; the editor plans at most 100"),
    ("animator", lambda w: w.go("x"), IIE, "frame 'x' is not a whole number; give 0 to 4"),
    ("animator", lambda w: w.go(INF), IIE, "frame inf is not a whole number"),
    ("animator", lambda w: w.go(2.5), IIE, "frame 2.5 is not a whole number"),
    ("animator", lambda w: w.go(None), IIE, "frame None is not a whole number"),
    ("animator", lambda w: w.go(True), IIE, "frame True is not a whole number"),
    ("animator", lambda w: w.go(-1), IIE, "frame -1 is out of range: frames run from 0 to 4"),
    ("animator", lambda w: w.go(99), IIE, "frame 99 is out of range"),
    ("animator", lambda w: w.set_time("x"), IIE, "t = 'x' is not a number"),
    ("animator", lambda w: w.set_time(None), IIE, "t = None is not a number"),
    ("animator", lambda w: w.set_time(INF), IIE, "t = inf s is outside the move [0, 4] s"),
    ("animator", lambda w: w.set_time(NAN), IIE, "t = nan s is outside the move"),
    ("animator", lambda w: w.set_time(-1), IIE, "t = -1.0 s is outside the move [0, 4] s"),
    ("animator", lambda w: w.set_time(HUGE), IIE, "is outside the move"),
]


@pytest.mark.parametrize(("kind", "action", "error", "phrase"), CODE,
                         ids=[f"{c[0]}-{i}" for i, c in enumerate(CODE)])
def test_an_action_with_a_bad_value_shows_it_keeps_the_state_and_raises_when_asked(
        widgets, kind, action, error, phrase):
    w = widgets(kind)
    before = state(kind, w)
    out = action(w)  # default: no exception, the message in the widget
    assert out in (None, False)
    assert phrase in w.error_message, w.error_message
    assert isinstance(w.last_error, error) and isinstance(w.last_error, LecturekitError)
    assert "lk-error-message" in w.messages.html.value and "Traceback" not in w.messages.html.value
    assert state(kind, w) == before
    with raising(w), pytest.raises(error) as exc:  # raise_errors: raised as well as shown
        action(w)
    assert phrase in str(exc.value) and w.error_message == str(exc.value)
    assert state(kind, w) == before
    good_action(kind, w)


# ---------------------------------------------------------------- values from the controls
# (widget, the student's change on a control, the lecturekit error it shows, a phrase)
CONTROL = [
    ("explorer", lambda w: setattr(w.tf_text, "value", 1e120), IIE, "tf = 1e+120 s is out of range"),
    ("explorer", lambda w: setattr(w.tf_text, "value", 1e-200), IIE, "tf = 1e-200 s is out of range"),
    ("explorer", lambda w: setattr(w.tf_text, "value", 0), IIE, "tf must be > 0 seconds, got 0.0"),
    ("explorer", lambda w: setattr(w.tf_text, "value", -3), IIE, "tf must be > 0 seconds"),
    ("explorer", lambda w: setattr(w.tf_text, "value", INF), IIE, "tf must be a finite number"),
    ("explorer", lambda w: setattr(w.theta0_text, "value", 1e120), IIE, "theta0 = 1e+120 deg"),
    ("explorer", lambda w: setattr(w.thetaf_text, "value", -1e300), IIE, "thetaf = -1e+300 deg"),
    ("explorer", lambda w: setattr(w.v0_text, "value", 1e120), IIE, "v0 = 1e+120 deg/s is out of range"),
    ("explorer", lambda w: setattr(w.vf_text, "value", NAN), IIE, "vf must be a finite number"),
    ("explorer", lambda w: via_click(w, "20, x", "0, 2"), IIE, "angles: 'x' (entry 2) is not a number"),
    ("explorer", lambda w: via_click(w, "20, 50, 68", "0, 2, 2"), IIE, "times must be strictly increasing"),
    ("explorer", lambda w: via_click(w, "1, 2", "0, 1e-200"), IIE, "times: segment 1 lasts 1e-200 s"),
    ("explorer", lambda w: via_click(w, "", "0, 2"), IIE, "angles is empty"),
    ("explorer", lambda w: patched(w, "_show", boom, lambda: setattr(w.tf_text, "value", 3.3)),
     RuntimeError, "unexpected error: RuntimeError: boom"),
    ("grid", lambda w: cell_click(w, "start", 5, 5), NNF, "start (5, 5) is not a cell of this 3x4 grid"),
    ("grid", lambda w: cell_click(w, "start", 0, 3), BCE, "start (0, 3) is inside an obstacle"),
    ("grid", lambda w: cell_click(w, "goal", 1, 1), BCE, "goal (1, 1) is inside an obstacle"),
    ("grid", lambda w: cell_click(w, "goal", -1, 10**6), NNF, "is not a cell of this 3x4 grid"),
    ("grid", lambda w: cell_click(w, "toggle", *w.start), BCE, "is the start; a wall cannot go there"),
    ("grid", lambda w: (setattr(w.map_text, "value", "S.X\n..G"), w.apply_button.click()), IIE,
     "unknown map character 'X'"),
    ("grid", lambda w: (setattr(w.map_text, "value", "S..\n..."), w.apply_button.click()), IIE,
     "the map has no G"),
    ("grid", lambda w: patched(w, "_search", boom, lambda: setattr(w.algorithm_dropdown, "value", "dfs")),
     RuntimeError, "unexpected error: RuntimeError: boom"),
    ("grid", lambda w: patched(w, "_search", boom, lambda: setattr(w.connectivity_toggle, "value", 8)),
     RuntimeError, "unexpected error: RuntimeError: boom"),
    ("grid", lambda w: patched(w.controls, "_on_step", boom, lambda: step_button(w).click()),
     RuntimeError, "unexpected error: RuntimeError: boom"),
    ("search", lambda w: setattr(w.inspect_text, "value", "Q"), NNF, "node 'Q' is not a node of this graph"),
    ("gsearch", lambda w: setattr(w.inspect_text, "value", "(0, 9)"), NNF, "node (0, 9) is not a cell"),
    ("gsearch", lambda w: setattr(w.inspect_text, "value", "[" * 5000), NNF, "is not a cell"),
    ("search", lambda w: patched(w.controls, "_on_step", boom, lambda: step_button(w).click()),
     RuntimeError, "unexpected error: RuntimeError: boom"),
    ("table", lambda w: patched(w.controls, "_on_step", boom, lambda: setattr(w.controls.slider, "value",
                                                                              (w.step + 3) % w.n_steps)),
     RuntimeError, "unexpected error: RuntimeError: boom"),
    ("replan", lambda w: patched(w, "_setup", boom, lambda: setattr(w.planner_dropdown, "value", "dstar")),
     RuntimeError, "unexpected error: RuntimeError: boom"),
    ("animator", lambda w: patched(w, "_show", boom, lambda: step_button(w).click()),
     RuntimeError, "unexpected error: RuntimeError: boom"),
    ("controls", lambda w: w.jump_buttons["next x"].click(), IIE, "step 99 is out of range"),
    ("controls", lambda w: patched(w, "_on_step", boom, lambda: step_button(w).click()),
     RuntimeError, "unexpected error: RuntimeError: boom"),
]


@pytest.mark.parametrize(("kind", "action", "error", "phrase"), CONTROL,
                         ids=[f"{c[0]}-{i}" for i, c in enumerate(CONTROL)])
def test_a_bad_value_from_a_control_is_shown_never_raised_and_the_widget_goes_on(
        widgets, kind, action, error, phrase, caplog):
    w = widgets(kind)
    before = state(kind, w)
    with raising(w), caplog.at_level(logging.WARNING):  # even with raise_errors on
        action(w)
    assert phrase in w.error_message, w.error_message
    assert isinstance(w.last_error, error)
    assert "Traceback" not in w.messages.html.value and not caplog.records  # nothing logged
    assert state(kind, w) == before  # the box or dropdown shows the value in use again
    good_action(kind, w)


# ---------------------------------------------------------------- queries and constructors raise
# (widget or None, the call, the lecturekit error, a phrase)
RAISES = [
    ("search", lambda w: w.node_status("Q"), NNF, "node 'Q' is not a node"),
    ("gsearch", lambda w: w.node_status((1, 5)), NNF, "is not a cell of this 3x4 grid"),
    ("table", lambda w: w.sentence_at(INF), IIE, "step inf is not a whole number; give 0 to 10"),
    ("table", lambda w: w.highlight_at(99), IIE, "step 99 is out of range"),
    ("table", lambda w: w.node_status(None), NNF, "is not a node"),
    ("grid", lambda w: w.node_status(5), NNF, "cell 5 is not a cell of this 3x4 grid"),
    ("grid", lambda w: w.node_status((0, 0), panel=2), IIE, "panel 2 is not a panel"),
    ("grid", lambda w: w.counters_at("x"), IIE, "panel 'x' is not a panel"),
    ("grid", lambda w: w.sentence_at(INF), IIE, "panel inf is not a panel"),
    ("replan", lambda w: w.counters_at(INF), IIE, "step inf is not a whole number"),
    ("replan", lambda w: w.node_status(None), NNF, "cell None is not a cell of this 5x8 grid"),
    (None, lambda w: SearchStepper(dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True), step=INF),
     IIE, "step inf is not a whole number"),
    (None, lambda w: SearchStepper(dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True),
                                   max_rows=0), IIE, "max_rows must be >= 1"),
    (None, lambda w: GridStepper(MAP, heuristic="bogus"), IIE, "unknown heuristic 'bogus'"),
    (None, lambda w: GridStepper(MAP, fig_width=-1), IIE, "fig_width must be > 0"),
    (None, lambda w: StepControls(INF, print), IIE, "n_steps must be a whole number"),
    (None, lambda w: StepControls(3, 5), IIE, "on_step must be a function"),
    (None, lambda w: StepControls(3, print, interval=0), IIE, "interval must be >= 1"),
    (None, lambda w: PngFigure((0, 1)), IIE, "figsize must be (width, height)"),
    (None, lambda w: PngFigure(dpi=NAN), IIE, "dpi must be a finite number"),
    (None, lambda w: TrajectoryExplorer(tf=1e120), IIE, "tf = 1e+120 s is out of range"),
    (None, lambda w: ArmAnimator(frames=1.5), IIE, "frames must be a whole number from 2 to 401"),
    (None, lambda w: ArmAnimator(points=5), IIE, "points must be a dict"),
    (None, lambda w: ArmAnimator(interval="x"), IIE, "interval must be a whole number"),
    (None, lambda w: ReplanStepper(None), IIE, "needs a scenario with grid, start, goal"),
    (None, lambda w: check_environment(5), IIE, "version_of must be a function"),
]


@pytest.mark.parametrize(("kind", "call", "error", "phrase"), RAISES,
                         ids=[f"{c[0]}-{i}" for i, c in enumerate(RAISES)])
def test_a_query_or_constructor_with_a_bad_value_raises_the_lecturekit_error(
        widgets, kind, call, error, phrase):
    w = widgets(kind) if kind else None
    shown_before = w.error_message if w is not None else None
    with pytest.raises(error) as exc:
        call(w)
    assert isinstance(exc.value, LecturekitError) and phrase in str(exc.value), str(exc.value)
    if w is not None:  # a query shows nothing
        assert w.error_message == shown_before


# ---------------------------------------------------------------- the pattern itself
def test_the_known_cases_of_issue_12(widgets):
    ex = widgets("explorer")
    for value in (1e120, 1e-200):
        ex.tf_text.value = value  # was OverflowError / ZeroDivisionError
        assert "out of range" in ex.error_message and ex.tf_text.value == ex.values["tf"]
    for kind in ("controls", "search", "table", "grid", "replan"):
        w = widgets(kind)
        w.go(INF)  # was OverflowError
        assert "step inf is not a whole number" in w.error_message
    g = widgets("grid")
    g.set_start(5)  # was TypeError
    assert "start 5 is not a cell" in g.error_message
    g.set_algorithm("bfs")
    g.set_heuristic("bogus")  # was: the widget kept 'bogus' and every later change failed
    assert g.heuristic in ("manhattan", "euclidean") and g.heuristic_dropdown.value == g.heuristic
    g.set_algorithm("astar", compare=None)
    assert g.error_message == "" and g.algorithm == "astar" and g.compare is None
    anim = widgets("animator")
    anim.go("x")  # was TypeError
    assert "frame 'x'" in anim.error_message


def test_actions_inside_actions_report_once_and_a_good_action_clears():
    w = _make("controls")
    w.go(2)
    w.next_button.click()
    w.next_button.click()
    w.next_button.click()  # at the end: nothing happens, no message
    assert w.step == 4 and w.error_message == ""
    w.go(-1)
    assert "out of range" in w.error_message
    w.prev()
    assert w.step == 3 and w.error_message == ""


def test_raise_errors_takes_only_a_bool():
    w = _make("controls")
    with pytest.raises(InvalidInputError, match="raise_errors must be True or False"):
        w.raise_errors = "yes"
    assert w.raise_errors is False
