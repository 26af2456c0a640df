"""ReplanStepper: a robot walks, senses obstacles, and D* or D* Lite repairs its plan.

The run is :func:`lecturekit.search.replan.drive.drive`'s, replayed; in
predict mode (``mode="predict"``) each expansion is asked first: which cell
comes off OPEN (U), and is it a RAISE or a LOWER state (D* Lite:
overconsistent or underconsistent)?  See :mod:`lecturekit.widgets.predicting`.
"""

from __future__ import annotations

import math

import ipywidgets as widgets

from lecturekit._format import key as key_text
from lecturekit._format import number
from lecturekit._validate import boolean, positive
from lecturekit.plotting.replan import draw_replan, replan_flags
from lecturekit.search.replan.drive import check_scenario, drive, planner_name
from lecturekit.widgets._controls import PngFigure, StepControls, part, set_quietly
from lecturekit.widgets.common import (
    OneTrace,
    StateCache,
    esc,
    grid_cell,
    parse_cell,
    sentence_html,
    table_html,
)
from lecturekit.widgets.predicting import PredictingStepper

__all__ = ["ReplanStepper", "drive"]


class ReplanStepper(OneTrace, PredictingStepper):
    """A robot walks, senses obstacles, and D* or D* Lite repairs its plan.

    The scenario is run once (:func:`~lecturekit.search.replan.drive.drive`) and the
    planner's trace replayed:
    a step is one expansion, or the moves and map changes between two calls.
    The drawing shows the robot and its trail, the planned path, the cells the
    current (re)plan touched, OPEN with RAISE/LOWER marks (D*: k < h / k = h;
    D* Lite: the queue U of inconsistent cells, g < rhs / g > rhs), the
    obstacles not sensed yet, and on demand the two values per cell (D*: h and
    k; D* Lite: g and rhs).  The counters compare each call's expansions with
    a fresh A* from the robot on the changed map.

    Parameters
    ----------
    scenario : DStarScenario
        E.g. :func:`lecturekit.examples.dstar_grid`.
    planner : {"dstarlite", "dstar"} or the class
    show_values : bool
        Write h/k (D*) or g/rhs (D* Lite) in the cells.
    step : int
    mode : {"replay", "predict"}
        ``"predict"``: ask for each expansion (the cell, then RAISE/LOWER or
        over/underconsistent) before showing it; OPEN is listed by cell
        without its RAISE/LOWER column, and the obstacles not sensed yet and
        the whole run's totals are not shown.

    Attributes
    ----------
    planner
        The planner after the run (``planner.trace``).
    calls : list of dict
        Per call: ``robot``, ``expansions``, ``fresh_astar``, ``changed``,
        ``sensed``, ``cost``, ``found``.
    state : ReplanState
        ``planner.trace.state_at(step)``.
    sentence : str
    counters : dict
        ``call`` (0 = the first plan), ``call_expansions`` (so far in this
        call), ``fresh_astar``, ``total_expansions``, ``robot``, ``cost``.

    Examples
    --------
    >>> from lecturekit import examples
    >>> w = ReplanStepper(examples.dstar_grid(), "dstarlite")
    >>> w.calls[1]["sensed"], w.calls[1]["expansions"] < w.calls[1]["fresh_astar"]
    ([(0, 4), (1, 4), (2, 4)], True)
    >>> w.last(); w.state.robot == w.state.goal
    True
    >>> p = ReplanStepper(examples.dstar_grid(), "dstar", mode="predict")
    >>> p.guess((1, 6)).pending, p.guess("RAISE").misconception, p.guess("LOWER").correct
    ('state', 'wrong_state', True)
    """

    def __init__(self, scenario, planner="dstarlite", *, show_values: bool = False,
                 step: int = 0, fig_width: float = 4.8, dpi: int = 90,
                 interval: int = 500, mode: str = "replay") -> None:
        check_scenario(scenario)
        show_values = boolean("show_values", show_values)
        self.scenario = scenario
        self.true_grid = scenario.true_grid()
        self.fig_width = positive("fig_width", fig_width, "inches", "e.g. fig_width=4.8")
        self.dpi = dpi
        name = planner_name(planner)
        self.planner_dropdown = widgets.Dropdown(options=[("D* Lite", "dstar_lite"), ("D*", "dstar")],
                                                 value=name, description="planner",
                                                 layout=widgets.Layout(width="200px"))
        self.planner_dropdown.add_class("lk-planner")
        self.values_checkbox = widgets.Checkbox(value=bool(show_values), indent=False,
                                                layout=widgets.Layout(width="260px"))
        self.values_checkbox.add_class("lk-show-values")
        self.title_html = part(widgets.HTML, "lk-title")
        self.image = part(widgets.Image, "lk-search-figure", "lk-replan-figure", format="png")
        self.sentence_html = part(widgets.HTML, "lk-step-sentence")
        self.counters_html = part(widgets.HTML, "lk-counters")
        self.open_html = part(widgets.HTML, "lk-open-table")
        self.controls = StepControls(0, self._show, interval=interval)
        self._init_predict(mode, "(row, col)", reset=False)
        self._quiet = False
        self.figure = None
        self._setup(name)
        cb = self.controls.callback  # controls never raise: a bad value is shown (see _controls)
        self.planner_dropdown.observe(cb(self._planner_chosen), "value")
        self.values_checkbox.observe(cb(lambda _c: self._render(self.step)), "value")
        side = widgets.VBox([self.counters_html, self.open_html],
                            layout=widgets.Layout(margin="0 0 0 10px", min_width="260px"))
        top = widgets.HBox([self.image, side], layout=widgets.Layout(flex_flow="row wrap"))
        super().__init__([self.title_html,
                          widgets.HBox([self.planner_dropdown, self.values_checkbox]),
                          top, self.sentence_html, self.predict_panel.box, self.controls])
        self.add_class("lk-replan-stepper")
        if step:  # a bad first step is the notebook author's: it raises
            self._start_at(step)

    # ---------------------------------------------------------------- the run
    def _setup(self, name: str) -> None:
        name = planner_name(name)
        planner, calls = drive(self.scenario, name)
        self.algorithm = name
        self.planner, self.calls, self.trace = planner, calls, planner.trace
        self._states = StateCache(self.trace)
        # per step: which call, its expansions so far, where the robot has been
        self._call_of, self._exp_of, self._trail_of = [], [], []
        call, exp = -1, 0
        trail = [tuple(self.scenario.start)]
        for k in range(self.trace.n_steps + 1):
            for ev in self.trace.step_events(k):
                if ev.kind == "replan":
                    call, exp = call + 1, 0
                elif ev.kind == "expand":
                    exp += 1
                elif ev.kind == "move":
                    trail.append(ev.node)
            self._call_of.append(max(call, 0))
            self._exp_of.append(exp)
            self._trail_of.append(len(trail))
        self._trail = trail
        if self.figure is None:
            rows, cols = self.scenario.grid.shape
            height = min(max(self.fig_width * rows / cols, 1.6), 5.5) + 0.62
            self.figure = PngFigure((self.fig_width, height), self.dpi)
            self._legend_frac = 0.62 / height
        fig = self.figure.figure
        fig.clear()
        self.figure.clear()
        ax = fig.add_axes((0.01, self._legend_frac, 0.98, 1 - self._legend_frac - 0.01))
        self.artists = draw_replan(self.scenario.grid, ax=ax, algorithm=name)
        lite = name == "dstar_lite"
        self.values_checkbox.description = ("show g and rhs per cell" if lite
                                            else "show h and k per cell")
        self.title_html.value = (
            f'<div style="font-size:14px"><b>{"D* Lite" if lite else "D*"}</b>: the robot walks '
            f'from {esc(self.scenario.start)} to {esc(self.scenario.goal)}, senses obstacles '
            f'and replans</div>')
        jumps = {"next map change": ("block", "free", "cost"), "next replan": "replan"}
        if not lite:
            jumps["next RAISE"] = "raise"
        self.controls.set_jumps(jumps, self.trace.find_next)
        set_quietly(self, self.planner_dropdown, name)
        self._reset_predict()  # a new run: predict it from its start
        self.controls.set_n_steps(self.trace.n_steps, 0)

    def set_planner(self, planner) -> None:
        """Run the scenario again with ``"dstar"`` or ``"dstarlite"``."""
        self.controls.run(self._change_planner, planner)

    def _change_planner(self, planner) -> None:
        name = planner_name(planner)  # a bad name raises before anything changes
        old = self.algorithm
        try:
            self._setup(name)
        except BaseException:
            self._setup(old)
            raise

    def _planner_chosen(self, change) -> None:
        if self._quiet:
            return
        try:
            self._change_planner(change["new"])
        except BaseException:
            set_quietly(self, self.planner_dropdown, self.algorithm)
            raise

    # ---------------------------------------------------------------- reading
    @property
    def trail(self) -> list:
        """The cells the robot has stood on up to the step shown."""
        return self._trail[:self._trail_of[self.step]]

    @property
    def counters(self) -> dict:
        return self.counters_at(self.step)

    def counters_at(self, k: int) -> dict:
        """The counters at step ``k`` (0 to ``n_steps``); see :attr:`counters`."""
        k = self._step_arg(k)
        call = self._call_of[k]
        info = self.calls[call]
        total = sum(c["expansions"] for c in self.calls[:call]) + self._exp_of[k]
        st = self._states(k)
        return {"call": call, "call_expansions": self._exp_of[k],
                "call_total": info["expansions"], "fresh_astar": info["fresh_astar"],
                "changed": info["changed"], "total_expansions": total, "robot": st.robot,
                "cost": st.cost, "done": st.done}

    def node_status(self, cell) -> str:
        """``"wall"``, ``"unknown"`` (an obstacle not sensed yet), ``"touched"``, ``"open"``,
        ``"current"``, ``"path"``, ``"robot"``, ``"free"`` at the step shown."""
        cell = grid_cell(cell, self.scenario.grid.shape, "cell")
        st = self.state
        if cell == st.robot:
            return "robot"
        if cell in st.obstacles:
            return "wall"
        if self.true_grid.occupancy[cell]:
            return "free" if self.predicting else "unknown"  # predict mode: as the robot knows it
        if cell in st.path:
            return "path"
        if cell == st.current:
            return "current"
        if cell in {e[0] for e in st.open}:
            return "open"
        if cell in set(st.touched):
            return "touched"
        return "free"

    def view(self) -> tuple:
        return (self.step, self.sentence_html.value, self.counters_html.value,
                self.open_html.value, bytes(self.image.value))

    # ---------------------------------------------------------------- drawing
    def _render(self, k: int) -> None:
        st = self._states(k)
        show = bool(self.values_checkbox.value)
        trail = self._trail[:self._trail_of[k]]
        predicting = self.predicting

        def update():
            # predict mode: the map as the robot knows it, and no RAISE/LOWER marks to read off
            self.artists.update(st, None if predicting else self.true_grid, trail, show)
            if predicting:
                for marks in (self.artists.raise_marks, self.artists.lower_marks):
                    marks.set_data([], [])

        self.image.value = self.figure.frame((k, show, predicting), update)
        self.sentence_html.value = sentence_html(
            k, None if predicting else self.trace.n_steps, self.trace.sentence(k),
            style="max-height:7.5em;overflow-y:auto")
        c = self.counters_at(k)
        lite = self.algorithm == "dstar_lite"
        name = "D* Lite" if lite else "D*"
        what = "first plan" if c["call"] == 0 else f"replan #{c['call']}"
        info = self.calls[c["call"]]
        sensed = ""
        if info["sensed"]:
            sensed = (f'<br>sensed before it: {esc(", ".join(map(str, info["sensed"])))} '
                      "now blocked")
        status = "done" if c["done"] else "running"
        so_far = "" if c["done"] or predicting else f" so far (of {c['call_total']})"
        changed = [cc for i, cc in enumerate(self.calls) if cc["changed"] or i == 0]
        whole = "" if predicting else (
            f'<br><span style="color:#555">whole run: {name} '
            f'{sum(cc["expansions"] for cc in self.calls)} expansions in {len(self.calls)} calls; '
            f'A* from scratch at the first plan and after each change: '
            f'{sum(cc["fresh_astar"] for cc in changed)}</span>')
        self.counters_html.value = (
            '<div style="font-size:12px;line-height:1.45">'
            f'<b>{what}</b> ({status}), robot at {esc(c["robot"])}{sensed}<br>'
            f'{name} expansions in this call: <b>{c["call_expansions"]}</b>{so_far}<br>'
            f'a fresh A* from the robot on this map: <b>{c["fresh_astar"]}</b><br>'
            f'{name} expansions so far, all calls: {c["total_expansions"]}<br>'
            f'path cost now: {number(st.cost)}{whole}</div>')
        self.open_html.value = replan_open_html(st, lite, predict=predicting)

    # ---------------------------------------------------------------- predict mode
    def _choice_label(self, cell) -> str:
        return self.scenario.grid.node_label(cell)

    def _choice_from_text(self, text: str):
        return parse_cell(text, self.scenario.grid.shape, "cell")

    def _check_choice(self, choice):
        if isinstance(choice, str):
            return self._choice_from_text(choice)
        return grid_cell(choice, self.scenario.grid.shape, "cell")


def replan_open_html(state, lite: bool, max_rows: int = 10, predict: bool = False) -> str:
    """OPEN of D* (cell, k, h, RAISE/LOWER) or U of D* Lite (cell, key, g, rhs, g < rhs or
    g > rhs) as an HTML table in pop order; ``predict``: by cell, without the last column."""
    flags = replan_flags(state)
    inf = math.inf
    if lite:
        head = ("cell", "key", "g", "rhs", "")
        rows = [(n, key_text(key), number(state.g.get(n, inf)), number(state.rhs.get(n, inf)),
                 "g < rhs" if flags[n] == "raise" else "g > rhs") for n, key in state.open]
        words = "U — the inconsistent cells, in pop order"
    else:
        head = ("cell", "k", "h", "")
        rows = [(n, number(k), number(h), "RAISE" if flags[n] == "raise" else "LOWER")
                for n, k, h in state.open]
        words = f"OPEN, in pop order (k_min = {number(state.k_min)})"
    if predict:
        head = head[:-1]
        rows = sorted((r[:-1] for r in rows), key=lambda r: r[0])
        words = ("U — the inconsistent cells, by cell: which comes off next?" if lite
                 else "OPEN, by cell: which comes off next?")
    return table_html(f"<b>{esc(words)}</b>", head, [(r, (), None, r[0]) for r in rows], max_rows)
