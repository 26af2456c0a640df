"""SearchStepper: one recorded search on a Graph (or a grid), step by step.

The drawing with every node's status, OPEN as a table, CLOSED in expansion
order, the step in words and an inspect box; in predict mode
(``mode="predict"``) it asks for each expansion first (see
:mod:`lecturekit.widgets.predicting`).
"""

from __future__ import annotations

import ipywidgets as widgets

from lecturekit._format import number
from lecturekit._validate import boolean, integer, shown
from lecturekit.errors import InvalidInputError, LecturekitError
from lecturekit.plotting.graph import draw_graph
from lecturekit.plotting.grid import draw_grid
from lecturekit.plotting.style import status_legend, statuses_for
from lecturekit.widgets._controls import PngFigure, StepControls, part
from lecturekit.widgets.common import (
    OneTrace,
    StateCache,
    esc,
    informed,
    parse_cell,
    sentence_html,
    table_html,
    title,
)
from lecturekit.widgets.predicting import PredictingStepper

__all__ = ["SearchStepper", "open_table_html", "open_rows", "closed_html"]


def _cells(e, state, is_informed: bool, label) -> tuple:
    parent = "–" if e.parent is None else label(e.parent)
    if is_informed:
        return (label(e.node), number(e.g), number(e.h), number(e.f), parent)
    return (label(e.node), number(state.depth.get(e.node)), number(e.g), parent)


def open_table_html(trace, state, label=str, max_rows: int = 14, order=None) -> str:
    """OPEN at ``state`` as an HTML table, in the order the queue pops it.

    Informed searches (Dijkstra, A*) show node, g, h, f, parent; BFS, DFS and
    the wavefront show node, depth, g, parent.  The row popped next has class
    ``next``; rows this step pushed or improved have class ``changed``.

    ``order`` (predict mode): the nodes in the order to list them (the order
    they entered OPEN); then no row is marked as the next.
    """
    is_informed = informed(trace)
    changed = {ev.node for ev in state.events if ev.kind in ("push", "update", "reopen")}
    if order is not None:
        order_words = "in the order the nodes entered it, oldest first — which comes off next?"
    elif is_informed:
        order_words = "popped in this order: smallest f first; a tie goes to the larger g, " \
                      "then to the older entry"
        if trace.algorithm == "dijkstra":
            order_words = "popped in this order: smallest g first (f = g); a tie goes to the " \
                          "older entry"
    else:
        order_words = ("popped in this order: first in, first out (a queue)"
                       if trace.algorithm != "dfs" else
                       "popped in this order: last in, first out (a stack)")
    head = ("node", "g", "h", "f", "parent") if is_informed else ("node", "depth", "g", "parent")
    caption = (f'<b>{"OPEN" if is_informed else "frontier"}</b> '
               f'<span style="color:#555">— {esc(order_words)}</span>')
    entries = state.open
    if order is not None:
        by_node = {e.node: e for e in state.open}
        entries = [by_node[n] for n in order if n in by_node]
    rows = []
    for i, e in enumerate(entries):
        nxt = order is None and i == 0 and not state.done
        cls = (["next"] if nxt else []) + (["changed"] if e.node in changed else [])
        style = ("font-weight:bold;" if e.node in changed else "") + (
            "background:#FFF1D6;" if nxt else "")
        rows.append((_cells(e, state, is_informed, label), cls, style, label(e.node)))
    return table_html(caption, head, rows, max_rows)


def open_rows(state, informed: bool = True, label=str) -> list[tuple[str, ...]]:
    """The OPEN table's cells as text, row by row (what :func:`open_table_html` writes)."""
    return [_cells(e, state, informed, label) for e in state.open]


def closed_html(trace, state, label=str, max_items: int = 40) -> str:
    names = [label(n) for n in state.closed]
    more = ""
    if len(names) > max_items:
        more = f" … ({len(names)} in all)"
        names = names[:max_items]
    word = "CLOSED" if informed(trace) else "expanded"
    body = ", ".join(names) if names else "(empty)"
    reo = ""
    if state.reopened:
        reo = (f'<br><span style="color:#8B4500">reopened so far: '
               f'{esc(", ".join(label(n) for n in state.reopened))}</span>')
    return (f'<div class="lk-closed" style="font-size:12px;margin-top:4px"><b>{word}</b> '
            f'<span style="color:#555">(in expansion order)</span>: '
            f'<span style="font-family:monospace">{esc(body)}{esc(more)}</span>{reo}</div>')


class SearchStepper(OneTrace, PredictingStepper):
    """Step through one recorded search on a Graph (or a GridMap).

    Shows the drawing with every node's status at the step, OPEN as a table in
    the order the queue pops it (node, g, h, f, parent), CLOSED in expansion
    order and the step in words (``trace.sentence(k)``).  Buttons jump to the
    next ``update`` or ``reopen``; a text box inspects one node.

    Parameters
    ----------
    result : SearchResult
        From a search run with ``trace=True``.
    step : int
        The step shown first (the saved notebook shows it without a kernel).
    show_h : bool
        Write h beside the nodes.
    jumps : dict, optional
        ``{button label: event kinds}``; default "next update" and
        "next reopen" for Dijkstra and A*.
    mode : {"replay", "predict"}
        ``"predict"``: ask for each expansion before showing it (OPEN listed
        in the order the nodes entered it, no "next" row, nothing ahead); see
        :mod:`lecturekit.widgets.predicting`.
    figsize, dpi
        Size of the drawing; small keeps a step fast.

    Attributes
    ----------
    result, trace, graph
    state : SearchState
        What the search held at the step shown.
    sentence : str
        ``trace.sentence(step)``.
    status : dict
        node -> ``"unvisited"``, ``"open"``, ``"closed"``, ``"current"`` or ``"path"``.
    image, sentence_html, open_html, closed_html, inspect_text, inspect_html, controls
        The parts (classes ``lk-search-figure``, ``lk-step-sentence``,
        ``lk-open-table``, ``lk-closed-list``, ``lk-inspect``, ``lk-inspect-result``).
    predict_panel
        The predict mode's part (class ``lk-predict``; hidden in replay mode).

    Examples
    --------
    >>> from lecturekit import examples
    >>> from lecturekit.search import dijkstra
    >>> r = dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True)
    >>> w = SearchStepper(r)
    >>> w.next(); w.next()
    >>> w.step, w.sentence
    (2, 'expand C (g=1); A: closed, skip; D: g ∞ → 4 via C; E: g ∞ → 5 via C')
    >>> w.open_rows[0], w.node_status("C"), w.node_status("F")
    (('B', '2', '0', '2', 'A'), 'current', 'unvisited')
    >>> w.last(); w.node_status("D")
    'path'
    >>> p = SearchStepper(r, mode="predict")
    >>> p.guess("A").correct, p.guess("B").misconception, p.step, p.score
    (True, 'fifo', 1, (1, 2))
    """

    def __init__(self, result, *, step: int = 0, show_h: bool = True, jumps=None,
                 figsize=(4.8, 3.6), dpi: int = 90, max_rows: int = 14,
                 interval: int = 700, mode: str = "replay") -> None:
        trace = getattr(result, "trace", None)
        if trace is None:
            raise InvalidInputError(
                "this result has no trace; run the search with trace=True, "
                "e.g. astar(graph, 'S', 'G', trace=True)")
        from lecturekit.grids import GridMap

        show_h = boolean("show_h", show_h)
        max_rows = integer("max_rows", max_rows, "give how many OPEN rows to show, e.g. 14",
                           minimum=1)
        self.result = result
        self.trace = trace
        self.graph = result.space
        self._is_grid = isinstance(self.graph, GridMap)
        self._label = self.graph.node_label
        self._states = StateCache(trace)
        self.max_rows = max_rows
        if jumps is None:
            jumps = ({"next update": "update", "next reopen": "reopen"} if informed(trace)
                     else {"next skip": "keep"})
        goal = "" if result.goal is None else f" to {self._label(result.goal)}"
        self.title_html = widgets.HTML(
            f'<div style="font-size:14px"><b>{esc(title(trace.algorithm))}</b> from '
            f'{esc(self._label(result.start))}{esc(goal)}</div>')
        self.title_html.add_class("lk-title")

        self.figure = PngFigure(figsize, dpi)
        ax = self.figure.figure.add_axes((0.0, 0.14, 1.0, 0.86))
        if self._is_grid:
            self.artists = draw_grid(self.graph, ax=ax, start=result.start, goal=result.goal)
            status_legend(ax, kind="grid", fontsize=6.5)
        else:
            self.artists = draw_graph(self.graph, ax=ax, show_h=show_h)
            status_legend(ax, kind="graph", fontsize=6.5)
        self.image = part(widgets.Image, "lk-search-figure", format="png")
        self.sentence_html = part(widgets.HTML, "lk-step-sentence")
        self.open_html = part(widgets.HTML, "lk-open-table")
        self.closed_html = part(widgets.HTML, "lk-closed-list")
        self.inspect_text = widgets.Text(value="", placeholder="a node, e.g. "
                                         + self._label(result.start),
                                         description="inspect", continuous_update=False,
                                         layout=widgets.Layout(width="220px"))
        self.inspect_text.add_class("lk-inspect")
        self.inspect_html = part(widgets.HTML, "lk-inspect-result")
        self.controls = StepControls(trace.n_steps, self._show, jumps=jumps,
                                     find_next=trace.find_next, interval=interval)
        self._init_predict(mode, "(row, col)" if self._is_grid else "a node")
        self.inspect_text.observe(self.controls.callback(lambda _c: self._update_inspect()),
                                  names="value")
        side = widgets.VBox([self.open_html, self.closed_html, self.inspect_text,
                             self.inspect_html],
                            layout=widgets.Layout(margin="0 0 0 10px", min_width="260px"))
        top = widgets.HBox([self.image, side], layout=widgets.Layout(flex_flow="row wrap"))
        super().__init__([self.title_html, top, self.sentence_html, self.predict_panel.box,
                          self.controls])
        self.add_class("lk-search-stepper")
        self._show(0)
        if step:  # a bad first step is the notebook author's: it raises
            self._start_at(step)

    # ---------------------------------------------------------------- reading
    def _final_path(self, state) -> list:
        if state.done and self.result.found:
            return list(self.result.path)
        return []

    @property
    def status(self) -> dict:
        """node -> status at the step shown (the colours of the drawing)."""
        st = self.state
        if self._is_grid:
            d = statuses_for(st.closed + st.open_nodes + self._final_path(st), st,
                             self._final_path(st))
            return {k: v for k, v in d.items() if v != "unvisited"}
        return statuses_for(self.graph.nodes, st, self._final_path(st))

    def node_status(self, node) -> str:
        """The status of ``node`` at the step shown; an unknown node raises NodeNotFoundError."""
        if self._is_grid:
            if not self.graph.in_bounds(node):
                self.graph.require_node(node, "node")  # raises: not a cell of this grid
            node = (int(node[0]), int(node[1]))
            if self.graph.occupancy[node]:
                return "wall"
        else:
            node = self.graph.require_node(node, "node")
        st = self.state
        return statuses_for([node], st, self._final_path(st))[node]

    @property
    def open_rows(self) -> list[tuple[str, ...]]:
        """The OPEN table's cells as text, in pop order."""
        return open_rows(self.state, informed(self.trace), self._label)

    @property
    def closed(self) -> list:
        return list(self.state.closed)

    @property
    def png(self) -> bytes:
        return self.image.value

    def view(self) -> tuple:
        """Everything the widget shows now (for comparing two views)."""
        return (self.step, self.sentence_html.value, self.open_html.value,
                self.closed_html.value, self.inspect_html.value, bytes(self.image.value))

    # ---------------------------------------------------------------- drawing
    def _render(self, k: int) -> None:
        st = self._states(k)
        path = self._final_path(st)
        self.image.value = self.figure.frame(
            k, lambda: self.artists.update(st, path=path) if not self._is_grid
            else self.artists.update(st, path=path, start=self.result.start, goal=self.result.goal))
        n = None if self.predicting else self.trace.n_steps
        self.sentence_html.value = sentence_html(k, n, self.trace.sentence(k))
        order = self._predictor.entered(k) if self.predicting else None
        self.open_html.value = open_table_html(self.trace, st, self._label, self.max_rows, order)
        self.closed_html.value = closed_html(self.trace, st, self._label)
        self._update_inspect(quiet=True)

    def _find_node(self, text: str):
        if self._is_grid:
            return parse_cell(text, self.graph.shape)  # a wall too: it is described as one
        for n in self.graph.nodes:
            if self._label(n) == text or n == text:
                return n
        return self.graph.require_node(text, "node")

    def _choice_from_text(self, text: str):
        return self._find_node(text.strip())

    def _check_choice(self, choice):
        if isinstance(choice, str):
            return self._find_node(choice.strip())
        if self._is_grid:
            from lecturekit.widgets.common import grid_cell

            return grid_cell(choice, self.graph.shape, "node")
        return self.graph.require_node(choice, "node")

    def inspect(self, node) -> None:
        """Type ``node`` into the inspect box (its name, or ``"(row, col)"`` on a grid)."""
        self.controls.run(self._inspect, node)

    def _inspect(self, node) -> None:
        text = node if isinstance(node, str) else shown(node)
        self._find_node(text.strip())  # an unknown node raises before the box changes
        self.inspect_text.value = text

    def _update_inspect(self, quiet: bool = False) -> None:
        """Describe the node typed in the inspect box; ``quiet``: an unknown one is left blank.

        The message for an unknown node is shown once, when it is typed;
        stepping on with it still in the box just leaves the description empty.
        In predict mode only what has happened so far is said.
        """
        text = self.inspect_text.value.strip()
        if not text:
            self.inspect_html.value = ""
            return
        try:
            node = self._find_node(text)
        except LecturekitError:
            self.inspect_html.value = ""
            if quiet:
                return
            raise
        st = self.state
        L = self._label
        status = self.node_status(node)
        parts = [f"<b>{esc(L(node))}</b>: {status}"]
        if status == "wall":
            pass
        elif node in st.g:
            via = st.parent.get(node)
            parts.append(f"g = {number(st.g[node])}" + (f" via {esc(L(via))}" if via is not None
                                                        else " (the start)"))
        else:
            parts.append("not reached yet (g = ∞)")
        last = self.step if self.predicting else self.trace.n_steps
        first = next((k for k in range(1, last + 1)
                      if any(ev.kind == "expand" and ev.node == node
                             for ev in self.trace.step_events(k))), None)
        if first is not None:
            parts.append(f"expanded at step {first}")
        self.inspect_html.value = ('<div style="font-size:12px">' + "; ".join(parts) + "</div>")
