"""GridStepper: BFS, DFS, wavefront, Dijkstra and A* stepped on a grid the student can edit.

One panel, or two side by side (``compare=``); in predict mode
(``mode="predict"``) one search, asked cell by cell (see
:mod:`lecturekit.widgets.predicting`).
"""

from __future__ import annotations

import math

import ipywidgets as widgets
import numpy as np

from lecturekit._format import number
from lecturekit._validate import positive, shown
from lecturekit.errors import BlockedCellError, InvalidInputError
from lecturekit.plotting.grid import draw_grid
from lecturekit.plotting.style import status_legend, statuses_for
from lecturekit.widgets._controls import PngFigure, StepControls, part, set_quietly
from lecturekit.widgets.common import (
    ALGORITHMS,
    StateCache,
    esc,
    grid_cell,
    parse_cell,
    sentence_html,
    title,
)
from lecturekit.widgets.predicting import PredictingStepper

__all__ = ["GridStepper", "ALGORITHMS"]

#: The longest map text the GridStepper takes (a 100x100 grid with its newlines fits).
_MAX_MAP_CHARS = 20_000

_MAP_CSS = ("<style>.lk-map-text textarea{font-family:monospace;line-height:1.15;}"
            ".lk-grid-panel{margin-right:8px}</style>")


def _wave_numbers(grid, state) -> np.ndarray:
    """The wavefront's numbers at a step: 1 on walls, 2 + BFS depth from the goal, 0 unreached."""
    numbers = np.where(grid.occupancy, 1, 0).astype(int)
    for cell, d in state.depth.items():
        numbers[cell] = d + 2
    return numbers


class _GridPanel:
    """One grid drawing with its run: the figure, sentence and counters."""

    def __init__(self, css: str) -> None:
        self.image = part(widgets.Image, "lk-search-figure", format="png")
        self.image.add_class(f"lk-grid-figure-{css}")
        self.title = part(widgets.HTML, "lk-panel-title")
        self.sentence_html = part(widgets.HTML, "lk-step-sentence")
        self.counters_html = part(widgets.HTML, "lk-counters")
        self.box = widgets.VBox([self.title, self.image, self.counters_html, self.sentence_html],
                                layout=widgets.Layout(max_width="480px"))
        self.box.add_class("lk-grid-panel")
        self.box.add_class(f"lk-grid-panel-{css}")
        self.figure = None
        self.artists = None
        self.result = None
        self.states = None
        self.algorithm = None
        self.shape = None

    def rebuild(self, grid, start, goal, fig_width: float, dpi: int) -> None:
        rows, cols = grid.shape
        height = min(max(fig_width * rows / cols, 1.6), 5.5) + 0.45
        if self.figure is None or self.shape != grid.shape:
            self.figure = PngFigure((fig_width, height), dpi)
            self.shape = grid.shape
        fig = self.figure.figure
        fig.clear()
        self.figure.clear()
        leg = 0.45 / height
        ax = fig.add_axes((0.01, leg, 0.98, 1 - leg - 0.01))
        self.artists = draw_grid(grid, ax=ax, start=start, goal=goal)
        status_legend(ax, kind="grid", fontsize=6, ncol=6 if fig_width >= 6 else 3)


class GridStepper(PredictingStepper):
    """BFS, DFS, wavefront, Dijkstra and A* stepped on a grid the student can edit.

    Parameters
    ----------
    grid : GridMap or str
        The map (a string is parsed with :meth:`GridMap.from_text`).
    start, goal : (row, col), optional
        Default: the grid's own ``S`` and ``G``.
    algorithm : {"bfs", "dfs", "wavefront", "dijkstra", "astar"}
    heuristic : str, optional
        For A*: ``"manhattan"``, ``"euclidean"``, ``"octile"``, ``"chebyshev"``
        or ``"zero"``; default Manhattan on 4-connected grids, octile on 8.
    compare : str, optional
        A second algorithm drawn beside the first on the same map; both step
        together (one that finishes earlier stays on its last step).
    connectivity : {4, 8}, optional
        Default: the grid's.
    step : int
        The step shown first.
    mode : {"replay", "predict"}
        ``"predict"``: ask for each expansion of the search before showing it
        (no totals until it has finished; no ``compare``).

    Notes
    -----
    ipywidgets has no click-on-image event (and ipympl is not used, so the
    widget works in Voila and in a saved notebook alike), so walls are not
    toggled by clicking the picture.  Instead the map is edited as text (``#``
    wall, ``.`` free, ``S``, ``G``) with "apply map", or cell by cell: type a
    row and column and press "toggle wall", "set start" or "set goal".  Every
    change runs the chosen search(es) once, with ``trace=True``, and steps
    restart at 0.  A bad map or cell shows the library's message in the error
    area; the last good map stays.

    Attributes
    ----------
    grid, start, goal, algorithm, heuristic, compare
        The problem shown now.
    result, results
        The run(s) being replayed (``results[1]`` is the comparison).
    sentence : str
        The first panel's step in words.
    counters : dict
        ``expanded`` (so far), ``expanded_total``, ``path_moves``, ``cost``
        (None until the search has finished; in predict mode ``expanded_total``
        too).
    warning : str
        Why the heuristic may overestimate with these moves ('' if it cannot).

    Examples
    --------
    >>> w = GridStepper("S..#\\n.#..\\n...G", algorithm="bfs", compare="astar")
    >>> w.last(); w.counters["path_moves"], w.results[1].algorithm == "astar"
    (5, True)
    >>> w.apply_map("S.#\\n#..\\n..X")
    >>> w.error_message.startswith("unknown map character 'X'")
    True
    >>> w.set_start(5); w.start, w.error_message.split(";")[0]
    ((0, 0), 'start 5 is not a cell of this 3x4 grid')
    >>> p = GridStepper("S..#\\n.#..\\n...G", algorithm="bfs", mode="predict")
    >>> p.candidates, p.guess((0, 0)).correct, p.guess("(1, 0)").misconception, p.counters["expanded_total"]
    (((0, 0),), True, 'lifo', None)
    """

    def __init__(self, grid, start=None, goal=None, algorithm: str = "astar", heuristic=None,
                 compare=None, *, connectivity=None, step: int = 0, fig_width: float = 4.4,
                 dpi: int = 80, interval: int = 300, mode: str = "replay") -> None:
        from lecturekit.grids import HEURISTICS, GridMap

        if isinstance(grid, str):
            grid = GridMap.from_text(grid, connectivity or 4)
        if not isinstance(grid, GridMap):
            raise InvalidInputError(
                f"GridStepper needs a GridMap or a text map, got {type(grid).__name__}")
        connectivity = grid.connectivity if connectivity is None else connectivity
        self._check_algorithm(algorithm)
        if compare is not None:
            self._check_algorithm(compare)
            if mode == "predict":
                raise InvalidInputError(
                    "predict mode asks about one search: leave out compare= (compare after "
                    "reveal(), or in a second GridStepper)")
        start = grid.start if start is None else start
        goal = grid.goal if goal is None else goal
        if start is None or goal is None:
            raise InvalidInputError(
                "GridStepper needs a start and a goal: pass start=(row, col), goal=(row, col) "
                "or mark S and G in the map")
        if heuristic is None:
            heuristic = "manhattan" if connectivity == 4 else "octile"
        if heuristic not in HEURISTICS:
            raise InvalidInputError(
                f"unknown heuristic {heuristic!r}; choose one of {', '.join(HEURISTICS)}")
        self.fig_width = positive("fig_width", fig_width, "inches", "e.g. fig_width=4.4")
        self.dpi = dpi
        self.panels = [_GridPanel("main"), _GridPanel("compare")]

        # --- problem controls
        self.algorithm_dropdown = widgets.Dropdown(
            options=[(title(a), a) for a in ALGORITHMS], value=algorithm,
            description="algorithm", layout=widgets.Layout(width="210px"))
        self.algorithm_dropdown.add_class("lk-algorithm")
        self.compare_dropdown = widgets.Dropdown(
            options=[("—", None)] + [(title(a), a) for a in ALGORITHMS],
            value=compare, description="compare", layout=widgets.Layout(width="210px"))
        self.compare_dropdown.add_class("lk-compare")
        self.heuristic_dropdown = widgets.Dropdown(options=list(HEURISTICS), value=heuristic,
                                                   description="heuristic",
                                                   layout=widgets.Layout(width="210px"))
        self.heuristic_dropdown.add_class("lk-heuristic")
        self.connectivity_toggle = widgets.ToggleButtons(
            options=[("4-connected", 4), ("8-connected", 8)], value=connectivity,
            tooltips=["N, E, S, W moves (cost 1)", "also diagonal moves (cost √2)"],
            style={"button_width": "96px"})
        self.connectivity_toggle.add_class("lk-connectivity")
        self.warning_html = part(widgets.HTML, "lk-heuristic-warning")
        self.numbers_checkbox = widgets.Checkbox(value=True, description="numbers in cells",
                                                 tooltip="wavefront numbers, or g", indent=False,
                                                 layout=widgets.Layout(width="150px"))
        self.numbers_checkbox.add_class("lk-show-numbers")

        # --- map editing
        self.map_text = widgets.Textarea(rows=min(max(grid.shape[0], 3), 14),
                                         layout=widgets.Layout(width="260px"))
        self.map_text.add_class("lk-map-text")
        self.apply_button = widgets.Button(description="apply map", tooltip="search the map above",
                                           layout=widgets.Layout(width="auto"))
        self.apply_button.add_class("lk-apply-map")
        self.row_input = widgets.IntText(value=0, description="row",
                                         layout=widgets.Layout(width="130px"))
        self.row_input.add_class("lk-cell-row")
        self.col_input = widgets.IntText(value=0, description="col",
                                         layout=widgets.Layout(width="130px"))
        self.col_input.add_class("lk-cell-col")
        self.toggle_button = widgets.Button(description="toggle wall",
                                            layout=widgets.Layout(width="auto"))
        self.toggle_button.add_class("lk-toggle-wall")
        self.start_button = widgets.Button(description="set start",
                                           layout=widgets.Layout(width="auto"))
        self.start_button.add_class("lk-set-start")
        self.goal_button = widgets.Button(description="set goal",
                                          layout=widgets.Layout(width="auto"))
        self.goal_button.add_class("lk-set-goal")

        self.controls = StepControls(0, self._show, interval=interval)
        self._init_predict(mode, "(row, col)", reset=False)
        self._quiet = False
        cb = self.controls.callback  # controls never raise: a bad value is shown (see _controls)
        self.apply_button.on_click(cb(lambda _b: self.apply_map(self.map_text.value)))
        self.toggle_button.on_click(cb(lambda _b: self.toggle_wall(self._cell_input())))
        self.start_button.on_click(cb(lambda _b: self.set_start(self._cell_input())))
        self.goal_button.on_click(cb(lambda _b: self.set_goal(self._cell_input())))
        for w, key in ((self.algorithm_dropdown, "algorithm"), (self.compare_dropdown, "compare"),
                       (self.heuristic_dropdown, "heuristic"),
                       (self.connectivity_toggle, "connectivity")):
            w.observe(cb(lambda c, key=key: self._input_changed(key, c["new"])), "value")
        self.numbers_checkbox.observe(cb(lambda _c: self._redraw()), "value")

        # the first problem: errors here are the notebook author's, so they raise
        grid = GridMap(grid.occupancy, connectivity, start=start, goal=goal)
        self._set_problem(grid, algorithm, heuristic, compare, redraw=True)

        row1 = widgets.HBox([self.algorithm_dropdown, self.heuristic_dropdown,
                             self.compare_dropdown],
                            layout=widgets.Layout(flex_flow="row wrap"))
        row2 = widgets.HBox([self.connectivity_toggle, self.numbers_checkbox],
                            layout=widgets.Layout(flex_flow="row wrap", align_items="center"))
        self.panel_box = widgets.HBox([p.box for p in self.panels],
                                      layout=widgets.Layout(flex_flow="row wrap"))
        map_box = widgets.VBox([widgets.HTML("<b>map</b> (<code>#</code> wall, <code>.</code> "
                                             "free, <code>S</code>, <code>G</code>)"),
                                self.map_text, self.apply_button])
        map_box.add_class("lk-map-editor")
        cell_box = widgets.VBox([widgets.HTML("<b>edit one cell</b>"), self.row_input,
                                 self.col_input,
                                 widgets.HBox([self.toggle_button, self.start_button,
                                               self.goal_button])])
        cell_box.add_class("lk-cell-editor")
        editors = widgets.HBox([map_box, cell_box], layout=widgets.Layout(flex_flow="row wrap"))
        super().__init__([widgets.HTML(_MAP_CSS), row1, row2, self.warning_html,
                          self.panel_box, self.predict_panel.box, self.controls, editors])
        self.add_class("lk-grid-stepper")
        if step:  # a bad first step is the notebook author's: it raises
            self._start_at(step)

    # ---------------------------------------------------------------- problem
    @staticmethod
    def _check_algorithm(name, role: str = "algorithm") -> str:
        if not isinstance(name, str) or name not in ALGORITHMS:
            raise InvalidInputError(
                f"unknown {role} {shown(name)}; choose one of {', '.join(ALGORITHMS)}")
        return name

    @staticmethod
    def _check_heuristic(name) -> str:
        from lecturekit.grids import HEURISTICS

        if not isinstance(name, str) or name not in HEURISTICS:
            raise InvalidInputError(
                f"unknown grid heuristic {shown(name)}; choose one of {', '.join(HEURISTICS)} "
                "(the widget steps a named heuristic; for your own h(cell) call "
                "astar(grid, start, goal, heuristic=h, trace=True) and show it in a SearchStepper)")
        return name

    @staticmethod
    def _check_connectivity(value) -> int:
        if isinstance(value, (bool, np.bool_)) or value not in (4, 8):
            raise InvalidInputError(f"connectivity must be 4 or 8, got {shown(value)}")
        return int(value)

    def _search(self, grid, algorithm, heuristic):
        from lecturekit.search import astar, bfs, dfs, dijkstra, wavefront

        s, g = grid.start, grid.goal
        if algorithm == "astar":
            return astar(grid, s, g, heuristic=heuristic, trace=True)
        fn = {"bfs": bfs, "dfs": dfs, "wavefront": wavefront, "dijkstra": dijkstra}[algorithm]
        return fn(grid, s, g, trace=True)

    def _set_problem(self, grid, algorithm, heuristic, compare, redraw: bool = False) -> None:
        """Run the search(es) on ``grid``; the widget switches only when everything succeeds.

        Every value is checked and both searches run before anything changes;
        should drawing the new problem fail all the same, the old one is put
        back.
        """
        algorithm = self._check_algorithm(algorithm)
        if compare is not None:
            compare = self._check_algorithm(compare, "comparison")
            if self.predicting:
                raise InvalidInputError(
                    "predict mode asks about one search: press “reveal” (or call reveal()) to "
                    "replay, then compare")
        heuristic = self._check_heuristic(heuristic)
        results = [self._search(grid, algorithm, heuristic)]
        if compare is not None:
            results.append(self._search(grid, compare, heuristic))
        old = None
        if getattr(self, "grid", None) is not None:
            old = (self.grid, self.algorithm, self.heuristic, self.compare, self.results, self.step)
        try:
            self._install(grid, algorithm, heuristic, compare, results, 0)
        except BaseException:
            if old is not None:
                self._install(*old)
            raise

    def _install(self, grid, algorithm, heuristic, compare, results, step) -> None:
        shape_changed = getattr(self, "grid", None) is None or self.grid.shape != grid.shape
        self.grid, self.algorithm, self.heuristic, self.compare = grid, algorithm, heuristic, compare
        self.start, self.goal = grid.start, grid.goal
        self.results = results
        for i, panel in enumerate(self.panels):
            if i < len(results):
                panel.result = results[i]
                panel.states = StateCache(results[i].trace)
                panel.algorithm = results[i].algorithm
                panel.rebuild(grid, grid.start, grid.goal, self.fig_width, self.dpi)
        self.panels[1].box.layout.display = None if compare is not None else "none"
        self._sync_inputs()  # the inputs show the problem (without firing their observers)
        self._quiet_set(self.map_text, grid.to_text())
        if shape_changed:
            self.map_text.rows = min(max(grid.shape[0], 3), 14)
        self.heuristic_dropdown.disabled = "astar" not in (algorithm, compare)
        self.compare_dropdown.disabled = self.predicting
        warn = grid.heuristic_warning(heuristic) if "astar" in (algorithm, compare) else None
        self.warning = warn or ""
        self.warning_html.value = (
            f'<div style="color:#7A4B00;background:#FFF4D6;border:1px solid #E6C16B;'
            f'padding:4px 8px;border-radius:3px">⚠ {esc(warn)}</div>' if warn else "")
        for i, panel in enumerate(self.panels[:len(results)]):
            r = results[i]
            extra = f" (h = {heuristic})" if r.algorithm == "astar" else ""
            panel.title.value = (f'<b>{esc(title(r.algorithm))}</b>{esc(extra)}, '
                                 f'{grid.connectivity}-connected')
        n = max(r.trace.n_steps for r in results)
        self._reset_predict()  # a new search: predict it from its start
        self.controls.set_n_steps(n, min(step, n))

    def _quiet_set(self, w, value) -> None:
        """Show ``value`` in an input without treating it as the student's change."""
        set_quietly(self, w, value)

    def _input_changed(self, key: str, value) -> None:
        """A dropdown or the toggle changed: search again, or put the inputs back and say why."""
        if self._quiet:
            return
        try:
            self._change(**{key: value})
        except BaseException:
            self._sync_inputs()  # the inputs show the problem still shown
            raise

    def _sync_inputs(self) -> None:
        self._quiet_set(self.algorithm_dropdown, self.algorithm)
        self._quiet_set(self.compare_dropdown, self.compare)
        self._quiet_set(self.heuristic_dropdown, self.heuristic)
        self._quiet_set(self.connectivity_toggle, self.grid.connectivity)

    _KEEP = object()

    def _change(self, *, algorithm=_KEEP, compare=_KEEP, heuristic=_KEEP,
                connectivity=_KEEP) -> bool:
        keep = GridStepper._KEEP
        algorithm = self.algorithm if algorithm is keep else self._check_algorithm(algorithm)
        if compare is keep:
            compare = self.compare
        elif compare is not None:
            compare = self._check_algorithm(compare, "comparison")
        heuristic = self.heuristic if heuristic is keep else self._check_heuristic(heuristic)
        grid = self.grid
        if connectivity is not keep:
            connectivity = self._check_connectivity(connectivity)
            if connectivity != grid.connectivity:
                grid = grid.with_connectivity(connectivity)
        self._set_problem(grid, algorithm, heuristic, compare)
        return True

    def set_algorithm(self, algorithm: str, compare=False) -> None:
        """Choose the algorithm (and the comparison: a name; ``None`` removes it, ``False`` keeps it)."""
        keep = GridStepper._KEEP
        self.controls.run(self._change, algorithm=algorithm,
                          compare=keep if compare is False else compare)

    def set_compare(self, compare) -> None:
        """Choose the algorithm drawn beside the first (``None``: none)."""
        self.controls.run(self._change, compare=compare)

    def set_heuristic(self, heuristic: str) -> None:
        """Choose A*'s heuristic: one of :data:`lecturekit.grids.HEURISTICS`.

        A bad name shows its message and the widget keeps the heuristic (and
        the run) it showed.
        """
        self.controls.run(self._change, heuristic=heuristic)

    def set_connectivity(self, connectivity: int) -> None:
        """4 or 8 moves per cell; the searches run again."""
        self.controls.run(self._change, connectivity=connectivity)

    def apply_map(self, text: str) -> None:
        """Parse ``text`` as the new map and search it; a bad map shows its message."""
        self.controls.run(self._apply_map, text)

    def _apply_map(self, text: str) -> None:
        from lecturekit.grids import GridMap

        if not isinstance(text, str):
            raise InvalidInputError(
                f"the map must be text (rows of '#', '.', 'S', 'G'), got {shown(text)}")
        if len(text) > _MAX_MAP_CHARS:
            raise InvalidInputError(
                f"the map has {len(text)} characters; the widget takes at most {_MAX_MAP_CHARS} "
                "(a map that large could not be drawn cell by cell)")
        grid = GridMap.from_text(text, self.grid.connectivity)
        if grid.start is None or grid.goal is None:
            missing = " and ".join(ch for ch, c in (("S", grid.start), ("G", grid.goal)) if c is None)
            raise InvalidInputError(
                f"the map has no {missing}; mark the start cell S and the goal cell G")
        self._set_problem(grid, self.algorithm, self.heuristic, self.compare)

    def _cell_arg(self, cell, role: str) -> tuple[int, int]:
        """``cell`` as ``(row, col)`` of this grid (whole numbers), or the library's error."""
        return grid_cell(cell, self.grid.shape, role)

    def _cell_input(self) -> tuple:
        return (self.row_input.value, self.col_input.value)

    def _with(self, occupancy=None, start=None, goal=None):
        from lecturekit.grids import GridMap

        occ = self.grid.occupancy if occupancy is None else occupancy
        return GridMap(occ, self.grid.connectivity, start=start or self.start,
                       goal=goal or self.goal)

    def toggle_wall(self, cell) -> None:
        """Make a free cell a wall or a wall free (not the start or the goal)."""
        self.controls.run(self._toggle_wall, cell)

    def _toggle_wall(self, cell) -> None:
        cell = self._cell_arg(cell, "cell")
        if cell in (self.start, self.goal):
            role = "start" if cell == self.start else "goal"
            raise BlockedCellError(
                f"cell {cell} is the {role}; a wall cannot go there — move the {role} first")
        occ = self.grid.occupancy.copy()
        occ[cell] = not occ[cell]
        self._set_problem(self._with(occupancy=occ), self.algorithm, self.heuristic, self.compare)

    def set_start(self, cell) -> None:
        """Move the start to ``cell`` (a free cell)."""
        self.controls.run(lambda: self._set_problem(self._with(start=self._cell_arg(cell, "start")),
                                                    self.algorithm, self.heuristic, self.compare))

    def set_goal(self, cell) -> None:
        """Move the goal to ``cell`` (a free cell)."""
        self.controls.run(lambda: self._set_problem(self._with(goal=self._cell_arg(cell, "goal")),
                                                    self.algorithm, self.heuristic, self.compare))

    # ---------------------------------------------------------------- reading
    @property
    def result(self):
        return self.results[0]

    def _panel_arg(self, panel) -> int:
        last = len(self.results) - 1
        what = "0 (the algorithm) or 1 (the comparison)" if last else "0 (there is no comparison)"
        if isinstance(panel, (bool, np.bool_)) or panel not in range(last + 1):
            raise InvalidInputError(f"panel {shown(panel)} is not a panel of this widget; use {what}")
        return int(panel)

    def panel_step(self, panel: int = 0) -> int:
        """The step panel ``panel`` shows (it stops at its own last step)."""
        panel = self._panel_arg(panel)
        return min(self.step, self.results[panel].trace.n_steps)

    def state(self, panel: int = 0):
        panel = self._panel_arg(panel)
        return self.panels[panel].states(self.panel_step(panel))

    def _final_path(self, panel: int, state) -> list:
        r = self.results[panel]
        if state.done and r.found:
            return list(r.path)
        return []

    @property
    def sentence(self) -> str:
        return self.sentence_at(0)

    def sentence_at(self, panel: int = 0) -> str:
        panel = self._panel_arg(panel)
        return self.results[panel].trace.sentence(self.panel_step(panel))

    def node_status(self, cell, panel: int = 0) -> str:
        """``"wall"``, ``"unvisited"``, ``"open"``, ``"closed"``, ``"current"`` or ``"path"``."""
        cell = self._cell_arg(cell, "cell")
        panel = self._panel_arg(panel)
        if self.grid.occupancy[cell]:
            return "wall"
        st = self.state(panel)
        return statuses_for([cell], st, self._final_path(panel, st))[cell]

    cell_status = node_status

    def counters_at(self, panel: int = 0) -> dict:
        panel = self._panel_arg(panel)
        r = self.results[panel]
        k = self.panel_step(panel)
        st = self.state(panel)
        done = st.done or k == r.trace.n_steps
        return {
            "expanded": k, "expanded_total": None if self.predicting and not done else r.expansions,
            "path_moves": (len(r.path) - 1 if r.found else None) if done else None,
            "cost": (r.cost if r.found else math.inf) if done else None,
            "found": r.found if done else None,
        }

    @property
    def counters(self) -> dict:
        return self.counters_at(0)

    @property
    def warning_text(self) -> str:
        return self.warning

    def view(self) -> tuple:
        parts = [self.step, self.warning_html.value]
        for p in self.panels[:len(self.results)]:
            parts += [p.sentence_html.value, p.counters_html.value, bytes(p.image.value)]
        return tuple(parts)

    # ---------------------------------------------------------------- drawing
    def _redraw(self) -> None:
        for p in self.panels:
            if p.figure is not None:
                p.figure.clear()
        self._render(self.step)

    def _render(self, k: int) -> None:
        for i, panel in enumerate(self.panels[:len(self.results)]):
            r = self.results[i]
            kk = min(k, r.trace.n_steps)
            st = panel.states(kk)
            path = self._final_path(i, st)
            numbers = None
            if self.numbers_checkbox.value and panel.artists.numbers:
                if r.algorithm == "wavefront":
                    numbers = r.numbers if st.done or kk == r.trace.n_steps else _wave_numbers(
                        self.grid, st)
                else:
                    numbers = np.zeros(self.grid.shape)
                    for cell, gv in st.g.items():
                        numbers[cell] = gv
            key = (kk, bool(numbers is not None))

            def update(st=st, path=path, numbers=numbers, panel=panel):
                panel.artists.update(st, numbers=numbers, path=path, start=self.start,
                                     goal=self.goal)

            panel.image.value = panel.figure.frame(key, update)
            prefix = ""
            if kk < k:
                prefix = f"(finished at step {kk}) "
            n = None if self.predicting else r.trace.n_steps
            panel.sentence_html.value = sentence_html(kk, n, r.trace.sentence(kk), prefix=prefix)
            c = self.counters_at(i)
            total = "" if c["expanded_total"] is None else f" of {c['expanded_total']}"
            bits = [f"expanded <b>{c['expanded']}</b>{total}"]
            if c["found"] is None:
                bits.append("path: not found yet")
            elif c["found"]:
                bits.append(f"path <b>{c['path_moves']}</b> moves, cost <b>{number(c['cost'])}</b>")
            else:
                bits.append("the goal cannot be reached")
            panel.counters_html.value = ('<div style="font-size:12px">' + " · ".join(bits)
                                         + "</div>")

    # ---------------------------------------------------------------- predict mode
    def _predict_trace(self):
        return self.results[0].trace

    def _choice_label(self, cell) -> str:
        return self.grid.node_label(cell)

    def _choice_from_text(self, text: str):
        return parse_cell(text, self.grid.shape, "cell")

    def _check_choice(self, choice):
        if isinstance(choice, str):
            return self._choice_from_text(choice)
        return grid_cell(choice, self.grid.shape, "cell")
