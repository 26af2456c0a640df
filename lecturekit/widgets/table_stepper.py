"""DijkstraTableStepper: the lecture's Dijkstra table, one row per step, then the back-tracking.

In predict mode (``mode="predict"``) the box of the newest row -- the node
expanded next -- is left for the student to pick, after (optionally) typing
the values the next row will hold (see :mod:`lecturekit.widgets.predicting`).
"""

from __future__ import annotations

import copy
import dataclasses

import ipywidgets as widgets

from lecturekit._format import number
from lecturekit._validate import boolean
from lecturekit.errors import InvalidInputError
from lecturekit.plotting.graph import draw_graph
from lecturekit.plotting.style import statuses_for
from lecturekit.widgets._controls import PngFigure, StepControls, part
from lecturekit.widgets.common import StateCache, sentence_html
from lecturekit.widgets.predicting import PredictingStepper, css_name, parse_value

__all__ = ["DijkstraTableStepper"]


class DijkstraTableStepper(PredictingStepper):
    """The lecture's Dijkstra table, one row per step, then the back-tracking.

    Steps ``1..R`` add the table's rows (``table.to_html(upto=k)``), each
    with the expansion in words and the box.  The steps after that read the
    path off the table from the goal: each highlights one more cell, e.g.
    "F's 5 was written in row D → D", until the start.

    Parameters
    ----------
    table : DijkstraTable
        From :func:`lecturekit.search.dijkstra_table`.
    show_graph : bool
        Draw the graph beside the table, coloured for the step.
    step : int
        The step shown first.
    mode : {"replay", "predict"}
        ``"predict"``: the newest row's box is not drawn; the student boxes
        the node expanded next (and may type the next row's values first).

    Attributes
    ----------
    table, n_rows
    sentence : str
    highlight : set
        The cells ``(row index, node)`` highlighted now.
    table_html, sentence_html, image, controls, predict_panel
        Classes ``lk-dijkstra-table``, ``lk-step-sentence``, ``lk-search-figure``,
        ``lk-predict`` (the value boxes: ``lk-predict-value``).

    Examples
    --------
    >>> from lecturekit import examples
    >>> from lecturekit.search import dijkstra_table
    >>> w = DijkstraTableStepper(dijkstra_table(examples.dijkstra_af().graph, "A", "F"))
    >>> w.n_rows, w.n_steps
    (6, 10)
    >>> w.go(7); w.sentence
    "F's 5 was written in row D → D"
    >>> w.last(); w.sentence
    'A is the start: the path is A-C-D-F, length 5'
    >>> p = DijkstraTableStepper(w.table, show_graph=False, mode="predict")
    >>> p.guess("A", values={"B": 2, "C": 1}).correct, p.step
    (True, 1)
    >>> p.guess("C", values={"D": 3}).misconception
    'edge_only'
    """

    def __init__(self, table, *, show_graph: bool = True, step: int = 0,
                 figsize=(4.2, 3.2), dpi: int = 90, interval: int = 900,
                 mode: str = "replay") -> None:
        from lecturekit.search.dijkstra import DijkstraTable

        show_graph = boolean("show_graph", show_graph)
        if not isinstance(table, DijkstraTable):
            raise InvalidInputError(
                f"DijkstraTableStepper needs a DijkstraTable, got {type(table).__name__}; "
                "make one with dijkstra_table(graph, start, goal=...)")
        self.table = table
        self.result = table.result
        self.trace = table.result.trace
        self.graph = table.result.space
        self._label = self.graph.node_label
        self.n_rows = len(table.rows)
        self._row_of = {r.expanded: i for i, r in enumerate(table.rows)}
        self._back = list(table.backtrack) if self.result.found else []
        n_extra = len(self._back) if self.result.found else (1 if self.result.goal is not None else 0)
        self._states = StateCache(self.trace)

        self.table_html = part(widgets.HTML, "lk-dijkstra-table")
        self.sentence_html = part(widgets.HTML, "lk-step-sentence")
        self.image = part(widgets.Image, "lk-search-figure", format="png")
        self.figure = None
        parts = [self.table_html]
        if show_graph:
            self.figure = PngFigure(figsize, dpi)
            ax = self.figure.figure.add_axes((0.0, 0.0, 1.0, 1.0))
            self.artists = draw_graph(self.graph, ax=ax, show_h=False)
            parts = [self.image, self.table_html]
        self.controls = StepControls(self.n_rows + n_extra, self._show,
                                     jumps={"back-track ⤴": "backtrack"} if n_extra else None,
                                     find_next=self._find_next, interval=interval)
        self.value_boxes = {n: part(widgets.Text, "lk-predict-value",
                                    f"lk-value-{css_name(self._label(n))}", value="",
                                    placeholder="?", description=self._label(n),
                                    layout=widgets.Layout(width="96px"),
                                    style={"description_width": "22px"})
                            for n in table.columns}
        self._init_predict(mode)
        self.predict_panel.values.children = [widgets.HTML(
            "next row (optional):&nbsp;", layout=widgets.Layout(margin="0 4px 0 0")),
            *self.value_boxes.values()]
        top = widgets.HBox(parts, layout=widgets.Layout(flex_flow="row wrap", align_items="center"))
        super().__init__([top, self.sentence_html, self.predict_panel.box, self.controls])
        self.add_class("lk-dijkstra-stepper")
        self._show(0)
        if step:  # a bad first step is the notebook author's: it raises
            self._start_at(step)

    def _find_next(self, step, kinds):
        if "backtrack" in kinds and step < self.n_rows + 1 <= self.n_steps:
            return self.n_rows + 1
        return None

    # ---------------------------------------------------------------- reading
    def sentence_at(self, k: int) -> str:
        """What step ``k`` does, in words (``k`` from 0 to ``n_steps``; in predict mode
        without the box, which is the next step's)."""
        k = self._step_arg(k)
        L = self._label
        R = self.n_rows
        if k == 0:
            words = f"start: {L(self.result.start)}'s cost is 0 and every other node's is ∞"
            if self.predicting:
                return words
            return words + f"; {L(self.result.start)} is expanded first"
        if k <= R:
            row = self.table.rows[k - 1]
            words = f"row {L(row.expanded)}: " + self.trace.sentence(k)
            if row.boxed is not None and not self.predicting:
                words += (f"; the smallest unfinished value is {L(row.boxed)}'s "
                          f"{number(row.values[row.boxed])}: box it, it is expanded next")
                if row.tie_with:
                    words += (f" (tie with {', '.join(map(L, row.tie_with))}: "
                              f"{L(row.boxed)} entered OPEN first)")
            return words
        j = k - R - 1
        if not self.result.found:
            return (f"{L(self.result.goal)}'s column stays ∞: it cannot be reached "
                    f"from {L(self.result.start)}")
        node, row, value = self._back[j]
        if row is None:
            return (f"{L(node)} is the start: the path is {'-'.join(map(L, self.result.path))}, "
                    f"length {number(self.result.cost)}")
        return f"{L(node)}'s {number(value)} was written in row {L(row)} → {L(row)}"

    def highlight_at(self, k: int) -> set:
        """The cells ``(row index, node)`` highlighted at step ``k`` (0 to ``n_steps``)."""
        k = self._step_arg(k)
        cells = set()
        for node, row, _ in self._back[:max(0, k - self.n_rows)]:
            i = self._row_of[row] if row is not None else 0
            cells.add((i, node))
        return cells

    @property
    def sentence(self) -> str:
        return self.sentence_at(self.step)

    @property
    def highlight(self) -> set:
        return self.highlight_at(self.step)

    def node_status(self, node) -> str:
        """The node's status in the drawing at the step shown."""
        node = self.graph.require_node(node, "node")
        return self._statuses(self.step)[node]

    def _graph_state(self, k: int):
        st = self._states(min(k, self.n_rows))
        path: list = []
        if k > self.n_rows:
            trail = [n for n, _, _ in self._back[:k - self.n_rows]]
            last_row = self._back[k - self.n_rows - 1][1] if self._back else None
            if last_row is not None:
                trail.append(last_row)
            path = trail[::-1]
        return st, path

    def _statuses(self, k: int) -> dict:
        st, path = self._graph_state(k)
        return statuses_for(self.graph.nodes, st, path)

    def view(self) -> tuple:
        return (self.step, self.table_html.value, self.sentence_html.value, bytes(self.image.value))

    # ---------------------------------------------------------------- drawing
    def _rows_html(self, k: int) -> str:
        """Rows 1..k; in predict mode the newest row without its box (the next step's)."""
        if not self.predicting or k == 0 or k >= self.n_rows:
            return self.table.to_html(upto=k)
        shown = copy.copy(self.table)
        last = self.table.rows[k - 1]
        rows = self.table.rows  # (all of them: the path is written under the whole table only)
        shown.rows = rows[:k - 1] + [dataclasses.replace(last, boxed=None, tie_with=[])] + rows[k:]
        return shown.to_html(upto=k)

    def _render(self, k: int) -> None:
        R = self.n_rows
        if k <= R:
            self.table_html.value = self._rows_html(k)
            prefix = ""
        else:
            self.table_html.value = self.table.to_html(highlight=self.highlight_at(k))
            prefix = "back-track, "
        n = None if self.predicting else self.n_steps
        self.sentence_html.value = sentence_html(k, n, self.sentence_at(k), prefix)
        if self.figure is not None:
            st, path = self._graph_state(k)
            self.image.value = self.figure.frame(k, lambda: self.artists.update(st, path=path))
        if self.predicting:  # the boxes for the next row: empty for each new step
            finished = set(self._states(min(k, R)).closed)
            for n, box in self.value_boxes.items():
                box.disabled = n in finished
                if k != self._values_step:
                    box.value = ""
            self._values_step = k

    _values_step = 0  # the step the value boxes were typed for

    # ---------------------------------------------------------------- the student's row
    def _prompt(self, q) -> str:
        if q.step == 0:
            return "Which node is expanded first (the first row's)?"
        return ("Which node do you box in the newest row (it is expanded next)? You may type "
                "the values of its row first.")

    def _choice_from_text(self, text: str):
        text = text.strip()
        for n in self.graph.nodes:
            if self._label(n) == text or n == text:
                return n
        return self.graph.require_node(text, "node")

    def _check_choice(self, choice):
        if isinstance(choice, str):
            return self._choice_from_text(choice)
        return self.graph.require_node(choice, "node")

    def _guess(self, choice, state=None, values=None):
        if values is not None:
            if not isinstance(values, dict):
                raise InvalidInputError(
                    f"values must be a dict {{node: value}} for the next row, got {type(values).__name__}")
            values = {self._check_choice(n): (parse_value(self._label(n), v) if isinstance(v, str)
                                              else v) for n, v in values.items()}
        return super()._guess(choice, state, values)

    def _typed_values(self):
        typed = {n: box.value for n, box in self.value_boxes.items()
                 if box.value.strip() and not box.disabled}
        return {n: parse_value(self._label(n), v) for n, v in typed.items()} or None
