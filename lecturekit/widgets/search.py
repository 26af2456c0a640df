"""Widgets that step through a recorded search.

Every widget here *replays* a trace (``result.trace``, see
:mod:`lecturekit.search.trace`); none re-runs or re-implements a search to
take a step.  A widget calls the library's search once when the student
changes the problem (a new map, another algorithm or heuristic) and then steps
through that run's trace.

================================  ===============================================
:class:`SearchStepper`            a Graph (or grid) search result: drawing, OPEN
                                  table, CLOSED list, the step in words
:class:`DijkstraTableStepper`     the lecture's table growing row by row, then
                                  the back-tracking, one cell at a time
:class:`GridStepper`              BFS / DFS / wavefront / Dijkstra / A* on an
                                  editable grid, optionally two side by side
:class:`ReplanStepper`            D* / D* Lite: a robot walks, senses, replans
================================  ===============================================

Each is an :class:`ipywidgets.VBox` with ``.step``, ``go(k)``, ``next()``,
``prev()``, ``first()``, ``last()`` and CSS classes (``lk-…``) on its parts for
browser tests.  Figures are matplotlib figures rendered once per step to PNG
bytes into an :class:`ipywidgets.Image` (cached per step): the saved widget
state shows the current picture even without a kernel.
"""

from __future__ import annotations

import html
import math
from collections import OrderedDict

import ipywidgets as widgets
import numpy as np

from lecturekit._validate import boolean, integer, positive, shown
from lecturekit.errors import BlockedCellError, InvalidInputError, LecturekitError, NodeNotFoundError
from lecturekit.plotting.search import (
    _fmt,
    draw_graph,
    draw_grid,
    status_legend,
    statuses_for,
)
from lecturekit.widgets._controls import PngFigure, StepControls, StepperBase, part, whole_number

__all__ = ["SearchStepper", "DijkstraTableStepper", "GridStepper", "ReplanStepper", "drive",
           "ALGORITHMS", "ALGORITHM_NAMES"]

#: Algorithms the GridStepper offers, in lecture order.
ALGORITHMS = ("bfs", "dfs", "wavefront", "dijkstra", "astar")

#: How each algorithm is named on screen.
ALGORITHM_NAMES = {"bfs": "BFS", "dfs": "DFS", "wavefront": "wavefront", "dijkstra": "Dijkstra",
                   "astar": "A*", "dstar": "D*", "dstarlite": "D* Lite"}

_TH = "padding:1px 7px;border-bottom:1px solid #999;text-align:center"
_TD = "padding:1px 7px;text-align:center"


def _esc(x) -> str:
    return html.escape(str(x))


class _StateCache:
    """``trace.state_at`` with the last few states kept (stepping back and forth is free)."""

    def __init__(self, trace, size: int = 64) -> None:
        self.trace = trace
        self.size = size
        self._states: OrderedDict = OrderedDict()

    def __call__(self, k: int):
        if k in self._states:
            self._states.move_to_end(k)
            return self._states[k]
        st = self.trace.state_at(k)
        self._states[k] = st
        if len(self._states) > self.size:
            self._states.popitem(last=False)
        return st


def _informed(trace) -> bool:
    return trace.algorithm not in ("bfs", "dfs", "wavefront")


def open_table_html(trace, state, label=str, max_rows: int = 14) -> str:
    """OPEN at ``state`` as an HTML table, in the order the queue pops it.

    Informed searches (Dijkstra, A*) show node, g, h, f, parent; BFS, DFS and
    the wavefront show node, depth, g, parent.  The row popped next has class
    ``next``; rows this step pushed or improved have class ``changed``.
    """
    informed = _informed(trace)
    changed = {ev.node for ev in state.events if ev.kind in ("push", "update", "reopen")}
    if informed:
        head = ("node", "g", "h", "f", "parent")
        order = "smallest f first; a tie goes to the larger g, then to the older entry"
        if trace.algorithm == "dijkstra":
            order = "smallest g first (f = g); a tie goes to the older entry"
    else:
        head = ("node", "depth", "g", "parent")
        order = ("first in, first out (a queue)" if trace.algorithm != "dfs"
                 else "last in, first out (a stack)")
    title = "OPEN" if informed else "frontier"
    out = [f'<table class="lk-open" style="border-collapse:collapse;font-family:monospace;'
           f'font-size:12px"><caption style="caption-side:top;text-align:left;font-family:sans-serif">'
           f'<b>{title}</b> <span style="color:#555">— popped in this order: {_esc(order)}</span>'
           f'</caption><tr>' + "".join(f'<th style="{_TH}">{h}</th>' for h in head) + "</tr>"]
    if not state.open:
        out.append(f'<tr><td colspan="{len(head)}" style="{_TD};color:#555">(empty)</td></tr>')
    for i, e in enumerate(state.open[:max_rows]):
        cls = ["lk-open-row"] + (["next"] if i == 0 and not state.done else []) + (
            ["changed"] if e.node in changed else [])
        style = "font-weight:bold;" if e.node in changed else ""
        if i == 0 and not state.done:
            style += "background:#FFF1D6;"
        parent = "–" if e.parent is None else label(e.parent)
        if informed:
            cells = (label(e.node), _fmt(e.g), _fmt(e.h), _fmt(e.f), parent)
        else:
            cells = (label(e.node), _fmt(state.depth.get(e.node)), _fmt(e.g), parent)
        out.append(f'<tr class="{" ".join(cls)}" data-node="{_esc(label(e.node))}" style="{style}">'
                   + "".join(f'<td style="{_TD}">{_esc(c)}</td>' for c in cells) + "</tr>")
    if len(state.open) > max_rows:
        out.append(f'<tr><td colspan="{len(head)}" style="{_TD};color:#555">… and '
                   f'{len(state.open) - max_rows} more</td></tr>')
    out.append("</table>")
    return "".join(out)


def open_rows(state, informed: bool = True, label=str) -> list[tuple[str, ...]]:
    """The OPEN table's cells as text, row by row (what :func:`open_table_html` writes)."""
    rows = []
    for e in state.open:
        parent = "–" if e.parent is None else label(e.parent)
        if informed:
            rows.append((label(e.node), _fmt(e.g), _fmt(e.h), _fmt(e.f), parent))
        else:
            rows.append((label(e.node), _fmt(state.depth.get(e.node)), _fmt(e.g), parent))
    return rows


def closed_html(trace, state, label=str, max_items: int = 40) -> str:
    names = [label(n) for n in state.closed]
    more = ""
    if len(names) > max_items:
        more = f" … ({len(names)} in all)"
        names = names[:max_items]
    word = "CLOSED" if _informed(trace) else "expanded"
    body = ", ".join(names) if names else "(empty)"
    reo = ""
    if state.reopened:
        reo = (f'<br><span style="color:#8B4500">reopened so far: '
               f'{_esc(", ".join(label(n) for n in state.reopened))}</span>')
    return (f'<div class="lk-closed" style="font-size:12px;margin-top:4px"><b>{word}</b> '
            f'<span style="color:#555">(in expansion order)</span>: '
            f'<span style="font-family:monospace">{_esc(body)}{_esc(more)}</span>{reo}</div>')




def _sentence_html(step: int, n: int, sentence: str, prefix: str = "") -> str:
    return (f'<div style="font-size:13px;margin:3px 0"><b>{_esc(prefix)}step {step} of {n}</b>: '
            f'{_esc(sentence)}</div>')


# ============================================================================ SearchStepper
class SearchStepper(StepperBase):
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
    """

    def __init__(self, result, *, step: int = 0, show_h: bool = True, jumps=None,
                 figsize=(4.8, 3.6), dpi: int = 90, max_rows: int = 14,
                 interval: int = 700) -> None:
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
        self.graph = result._space
        self._is_grid = isinstance(self.graph, GridMap)
        self._label = self.graph.node_label
        self._states = _StateCache(trace)
        self.max_rows = max_rows
        informed = _informed(trace)
        if jumps is None:
            jumps = ({"next update": "update", "next reopen": "reopen"} if informed
                     else {"next skip": "keep"})
        name = ALGORITHM_NAMES.get(trace.algorithm, trace.algorithm)
        goal = "" if result.goal is None else f" to {self._label(result.goal)}"
        self.title_html = widgets.HTML(
            f'<div style="font-size:14px"><b>{_esc(name)}</b> from '
            f'{_esc(self._label(result.start))}{_esc(goal)}</div>')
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
        self.controls = StepControls(trace.n_steps, self._render, jumps=jumps,
                                     find_next=trace.find_next, interval=interval)
        self.inspect_text.observe(self.controls.callback(lambda _c: self._update_inspect()),
                                  names="value")
        side = widgets.VBox([self.open_html, self.closed_html, self.inspect_text,
                             self.inspect_html],
                            layout=widgets.Layout(margin="0 0 0 10px", min_width="260px"))
        top = widgets.HBox([self.image, side], layout=widgets.Layout(flex_flow="row wrap"))
        super().__init__([self.title_html, top, self.sentence_html, self.controls])
        self.add_class("lk-search-stepper")
        self._render(0)
        if step:  # a bad first step is the notebook author's: it raises
            self.go(whole_number("step", step, 0, self.n_steps))

    # ---------------------------------------------------------------- reading
    @property
    def state(self):
        return self._states(self.step)

    @property
    def sentence(self) -> str:
        return self.trace.sentence(self.step)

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
        return open_rows(self.state, _informed(self.trace), self._label)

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
        self.sentence_html.value = _sentence_html(k, self.trace.n_steps, self.trace.sentence(k))
        self.open_html.value = open_table_html(self.trace, st, self._label, self.max_rows)
        self.closed_html.value = closed_html(self.trace, st, self._label)
        self._update_inspect(quiet=True)

    def _find_node(self, text: str):
        for n in (self.graph.nodes if not self._is_grid else ()):
            if self._label(n) == text or n == text:
                return n
        if self._is_grid:
            import re

            m = re.fullmatch(r"\(?\s*(-?\d{1,9})\s*,\s*(-?\d{1,9})\s*\)?", text)
            if not m:
                rows, cols = self.graph.shape
                raise NodeNotFoundError(
                    f"node {shown(text)} is not a cell of this {rows}x{cols} grid; type "
                    f"(row, col) with 0 <= row < {rows} and 0 <= col < {cols}, e.g. (0, 1)")
            cell = (int(m.group(1)), int(m.group(2)))
            if self.graph.in_bounds(cell):
                return cell  # a wall too: it is described as one
            return self.graph.require_node(cell, "node")
        return self.graph.require_node(text, "node")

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
        parts = [f"<b>{_esc(L(node))}</b>: {status}"]
        if status == "wall":
            pass
        elif node in st.g:
            via = st.parent.get(node)
            parts.append(f"g = {_fmt(st.g[node])}" + (f" via {_esc(L(via))}" if via is not None
                                                      else " (the start)"))
        else:
            parts.append("not reached yet (g = ∞)")
        first = next((k for k in range(1, self.trace.n_steps + 1)
                      if any(ev.kind == "expand" and ev.node == node
                             for ev in self.trace.step_events(k))), None)
        if first is not None:
            parts.append(f"expanded at step {first}")
        self.inspect_html.value = ('<div style="font-size:12px">' + "; ".join(parts) + "</div>")


# ============================================================================ Dijkstra's table
class DijkstraTableStepper(StepperBase):
    """The lecture's Dijkstra table, one row per step, then the back-tracking.

    Steps ``1..R`` add the table's rows (``table._repr_html_(upto=k)``), each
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

    Attributes
    ----------
    table, n_rows
    sentence : str
    highlight : set
        The cells ``(row index, node)`` highlighted now.
    table_html, sentence_html, image, controls
        Classes ``lk-dijkstra-table``, ``lk-step-sentence``, ``lk-search-figure``.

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
    """

    def __init__(self, table, *, show_graph: bool = True, step: int = 0,
                 figsize=(4.2, 3.2), dpi: int = 90, interval: int = 900) -> None:
        from lecturekit.search.dijkstra import DijkstraTable

        show_graph = boolean("show_graph", show_graph)
        if not isinstance(table, DijkstraTable):
            raise InvalidInputError(
                f"DijkstraTableStepper needs a DijkstraTable, got {type(table).__name__}; "
                "make one with dijkstra_table(graph, start, goal=...)")
        self.table = table
        self.result = table.result
        self.trace = table.result.trace
        self.graph = table.result._space
        self._label = self.graph.node_label
        self.n_rows = len(table.rows)
        self._row_of = {r.expanded: i for i, r in enumerate(table.rows)}
        self._back = list(table.backtrack) if self.result.found else []
        n_extra = len(self._back) if self.result.found else (1 if self.result.goal is not None else 0)
        self._states = _StateCache(self.trace)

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
        self.controls = StepControls(self.n_rows + n_extra, self._render,
                                     jumps={"back-track ⤴": "backtrack"} if n_extra else None,
                                     find_next=self._find_next, interval=interval)
        top = widgets.HBox(parts, layout=widgets.Layout(flex_flow="row wrap", align_items="center"))
        super().__init__([top, self.sentence_html, self.controls])
        self.add_class("lk-dijkstra-stepper")
        self._render(0)
        if step:  # a bad first step is the notebook author's: it raises
            self.go(whole_number("step", step, 0, self.n_steps))

    def _find_next(self, step, kinds):
        if "backtrack" in kinds and step < self.n_rows + 1 <= self.n_steps:
            return self.n_rows + 1
        return None

    # ---------------------------------------------------------------- reading
    def sentence_at(self, k: int) -> str:
        """What step ``k`` does, in words (``k`` from 0 to ``n_steps``)."""
        k = self._step_arg(k)
        L, fmt = self._label, self.table._fmt
        R = self.n_rows
        if k == 0:
            return (f"start: {L(self.result.start)}'s cost is 0 and every other node's is ∞; "
                    f"{L(self.result.start)} is expanded first")
        if k <= R:
            row = self.table.rows[k - 1]
            words = f"row {L(row.expanded)}: " + self.trace.sentence(k)
            if row.boxed is not None:
                words += (f"; the smallest unfinished value is {L(row.boxed)}'s "
                          f"{fmt(row.values[row.boxed])}: box it, it is expanded next")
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
                    f"length {fmt(self.result.cost)}")
        return f"{L(node)}'s {fmt(value)} was written in row {L(row)} → {L(row)}"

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
    def _render(self, k: int) -> None:
        R = self.n_rows
        if k <= R:
            self.table_html.value = self.table._repr_html_(upto=k)
            prefix = "row " if k else ""
        else:
            self.table_html.value = self.table._repr_html_(highlight=self.highlight_at(k))
            prefix = "back-track, "
        self.sentence_html.value = _sentence_html(k, self.n_steps, self.sentence_at(k),
                                                  prefix="" if prefix == "row " else prefix)
        if self.figure is not None:
            st, path = self._graph_state(k)
            self.image.value = self.figure.frame(k, lambda: self.artists.update(st, path=path))


# ============================================================================ GridStepper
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


class GridStepper(StepperBase):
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
        (None until the search has finished).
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
    """

    def __init__(self, grid, start=None, goal=None, algorithm: str = "astar", heuristic=None,
                 compare=None, *, connectivity=None, step: int = 0, fig_width: float = 4.4,
                 dpi: int = 80, interval: int = 300) -> None:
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
            options=[(ALGORITHM_NAMES[a], a) for a in ALGORITHMS], value=algorithm,
            description="algorithm", layout=widgets.Layout(width="210px"))
        self.algorithm_dropdown.add_class("lk-algorithm")
        self.compare_dropdown = widgets.Dropdown(
            options=[("—", None)] + [(ALGORITHM_NAMES[a], a) for a in ALGORITHMS],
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

        self.controls = StepControls(0, self._render, interval=interval)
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
                          self.panel_box, self.controls, editors])
        self.add_class("lk-grid-stepper")
        if step:  # a bad first step is the notebook author's: it raises
            self.go(whole_number("step", step, 0, self.n_steps))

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
                panel.states = _StateCache(results[i].trace)
                panel.algorithm = results[i].algorithm
                panel.rebuild(grid, grid.start, grid.goal, self.fig_width, self.dpi)
        self.panels[1].box.layout.display = None if compare is not None else "none"
        self._sync_inputs()  # the inputs show the problem (without firing their observers)
        self._quiet_set(self.map_text, grid.to_text())
        if shape_changed:
            self.map_text.rows = min(max(grid.shape[0], 3), 14)
        self.heuristic_dropdown.disabled = "astar" not in (algorithm, compare)
        warn = grid.heuristic_warning(heuristic) if "astar" in (algorithm, compare) else None
        self.warning = warn or ""
        self.warning_html.value = (
            f'<div style="color:#7A4B00;background:#FFF4D6;border:1px solid #E6C16B;'
            f'padding:4px 8px;border-radius:3px">⚠ {_esc(warn)}</div>' if warn else "")
        for i, panel in enumerate(self.panels[:len(results)]):
            r = results[i]
            extra = f" (h = {heuristic})" if r.algorithm == "astar" else ""
            panel.title.value = (f'<b>{_esc(ALGORITHM_NAMES[r.algorithm])}</b>{_esc(extra)}, '
                                 f'{grid.connectivity}-connected')
        n = max(r.trace.n_steps for r in results)
        self.controls.set_n_steps(n, min(step, n))

    def _quiet_set(self, w, value) -> None:
        """Show ``value`` in an input without treating it as the student's change."""
        if w.value != value:
            self._quiet = True
            try:
                w.value = value
            finally:
                self._quiet = False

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
        rows, cols = self.grid.shape
        ok = isinstance(cell, (tuple, list, np.ndarray)) and len(cell) == 2
        if ok:
            try:
                row = whole_number("row", cell[0], 0, rows - 1)
                col = whole_number("col", cell[1], 0, cols - 1)
            except InvalidInputError:
                ok = False
        if not ok:
            raise NodeNotFoundError(
                f"{role} {shown(cell if not isinstance(cell, np.ndarray) else cell.tolist())} is "
                f"not a cell of this {rows}x{cols} grid; give (row, col) with 0 <= row < {rows} "
                f"and 0 <= col < {cols}")
        return (row, col)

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
            "expanded": k, "expanded_total": r.expansions,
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
            panel.sentence_html.value = _sentence_html(kk, r.trace.n_steps,
                                                       r.trace.sentence(kk), prefix=prefix)
            c = self.counters_at(i)
            bits = [f"expanded <b>{c['expanded']}</b> of {c['expanded_total']}"]
            if c["found"] is None:
                bits.append("path: not found yet")
            elif c["found"]:
                bits.append(f"path <b>{c['path_moves']}</b> moves, cost <b>{_fmt(c['cost'])}</b>")
            else:
                bits.append("the goal cannot be reached")
            panel.counters_html.value = ('<div style="font-size:12px">' + " · ".join(bits)
                                         + "</div>")


# ============================================================================ ReplanStepper
_PLANNERS = {"dstar": "dstar", "d*": "dstar", "dstarlite": "dstar_lite", "dstar_lite": "dstar_lite",
             "dstar lite": "dstar_lite", "d* lite": "dstar_lite", "d*lite": "dstar_lite"}


def _planner_name(planner) -> str:
    from lecturekit.search import dstar

    if isinstance(planner, type) and issubclass(planner, (dstar.DStar, dstar.DStarLite)):
        return planner.algorithm
    key = planner.lower().strip() if isinstance(planner, str) else None
    if key not in _PLANNERS:
        raise InvalidInputError(
            f"unknown planner {shown(planner)}; use 'dstar' (Stentz's D*) or 'dstarlite' (D* Lite)")
    return _PLANNERS[key]


def _check_scenario(scenario) -> None:
    for attr in ("grid", "start", "goal", "discoveries", "true_grid"):
        if not hasattr(scenario, attr):
            raise InvalidInputError(
                f"ReplanStepper needs a scenario with grid, start, goal and discoveries "
                f"(e.g. examples.dstar_grid()), got {type(scenario).__name__}")


def drive(scenario, planner: str = "dstar_lite"):
    """Run a replanning scenario once: plan, walk, sense, replan; return what happened.

    The robot plans, then moves one cell along its path at a time and calls
    ``replan()`` after every move (with nothing changed that costs D*/D* Lite
    no expansions).  It senses a discovery when it stands on the discovery's
    ``at`` cell, or just before it would drive into an obstacle it does not
    know of.  After each call a fresh :func:`~lecturekit.search.astar` from
    the robot on the map the planner knows then gives the work a planner
    without memory would do.

    Returns
    -------
    planner : DStar or DStarLite
        With ``trace`` holding every event of the run.
    calls : list of dict
        One per ``plan()``/``replan()``: ``robot``, ``expansions``,
        ``fresh_astar`` (A*'s expansions from scratch), ``changed`` (the map
        changed just before), ``sensed`` (cells that became obstacles),
        ``cost``, ``found``.
    """
    from lecturekit.search import astar
    from lecturekit.search.dstar import DStar, DStarLite

    name = _planner_name(planner)
    _check_scenario(scenario)
    cls = DStar if name == "dstar" else DStarLite
    true = scenario.true_grid()
    p = cls(scenario.grid, scenario.start, scenario.goal, trace=True)
    calls = []

    def record(result, changed, sensed):
        fresh = astar(p.map, p.robot, p.goal)
        calls.append(dict(robot=p.robot, expansions=result.expansions,
                          fresh_astar=fresh.expansions, changed=changed, sensed=sensed,
                          cost=result.cost, found=result.found))
        return result

    pending = list(range(len(scenario.discoveries)))

    def sense(robot, next_cell=None) -> list:
        hit = []
        for i in list(pending):
            d = scenario.discoveries[i]
            if tuple(d["at"]) == robot or (next_cell is not None and next_cell in
                                           {tuple(c) for c in d["blocked"]}):
                pending.remove(i)
                hit += p.set_blocked([tuple(c) for c in d["blocked"]])
        if next_cell is not None and true.occupancy[next_cell] and not p.map.occupancy[next_cell]:
            hit += p.set_blocked([next_cell])  # bumped into an obstacle nobody announced
        return hit

    sensed = sense(p.robot)
    result = record(p.plan(), bool(sensed), sensed)
    limit = 4 * true.shape[0] * true.shape[1]
    while result.found and p.robot != p.goal and len(calls) < limit:
        nxt = result.path[1]
        sensed = sense(p.robot, nxt)
        if sensed:  # the next cell (or one on the way) is blocked: replan before moving
            result = record(p.replan(), True, sensed)
            continue
        p.move_to(nxt)
        sensed = sense(p.robot)
        result = record(p.replan(), bool(sensed), sensed)
    return p, calls


class ReplanStepper(StepperBase):
    """A robot walks, senses obstacles, and D* or D* Lite repairs its plan.

    The scenario is run once (:func:`drive`) and the planner's trace replayed:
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
    """

    def __init__(self, scenario, planner="dstarlite", *, show_values: bool = False,
                 step: int = 0, fig_width: float = 4.8, dpi: int = 90,
                 interval: int = 500) -> None:
        _check_scenario(scenario)
        show_values = boolean("show_values", show_values)
        self.scenario = scenario
        self.true_grid = scenario.true_grid()
        self.fig_width = positive("fig_width", fig_width, "inches", "e.g. fig_width=4.8")
        self.dpi = dpi
        name = _planner_name(planner)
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
        self.controls = StepControls(0, self._render, interval=interval)
        self._jump_sets: dict = {}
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
                          top, self.sentence_html, self.controls])
        self.add_class("lk-replan-stepper")
        if step:  # a bad first step is the notebook author's: it raises
            self.go(whole_number("step", step, 0, self.n_steps))

    # ---------------------------------------------------------------- the run
    def _setup(self, name: str) -> None:
        name = _planner_name(name)
        planner, calls = drive(self.scenario, name)
        self.algorithm = name
        self.planner, self.calls, self.trace = planner, calls, planner.trace
        self._states = _StateCache(self.trace)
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
        self.artists = _draw_replan(self.scenario.grid, ax, name)
        lite = name == "dstar_lite"
        self.values_checkbox.description = ("show g and rhs per cell" if lite
                                            else "show h and k per cell")
        self.title_html.value = (
            f'<div style="font-size:14px"><b>{"D* Lite" if lite else "D*"}</b>: the robot walks '
            f'from {_esc(self.scenario.start)} to {_esc(self.scenario.goal)}, senses obstacles '
            f'and replans</div>')
        jumps = {"next map change": ("block", "free", "cost"), "next replan": "replan"}
        if not lite:
            jumps["next RAISE"] = "raise"
        self.controls.set_jumps(jumps, self.trace.find_next)
        self._quiet = True
        try:
            self.planner_dropdown.value = name
        finally:
            self._quiet = False
        self.controls.set_n_steps(self.trace.n_steps, 0)

    def set_planner(self, planner) -> None:
        """Run the scenario again with ``"dstar"`` or ``"dstarlite"``."""
        self.controls.run(self._change_planner, planner)

    def _change_planner(self, planner) -> None:
        name = _planner_name(planner)  # a bad name raises before anything changes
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
            self._quiet = True
            try:
                self.planner_dropdown.value = self.algorithm
            finally:
                self._quiet = False
            raise

    # ---------------------------------------------------------------- reading
    @property
    def state(self):
        return self._states(self.step)

    @property
    def sentence(self) -> str:
        return self.trace.sentence(self.step)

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
        grid = self.scenario.grid
        rows, cols = grid.shape
        ok = isinstance(cell, (tuple, list, np.ndarray)) and len(cell) == 2
        if ok:
            try:
                cell = (whole_number("row", cell[0], 0, rows - 1),
                        whole_number("col", cell[1], 0, cols - 1))
            except InvalidInputError:
                ok = False
        if not ok:
            raise NodeNotFoundError(
                f"cell {shown(cell)} is not a cell of this {rows}x{cols} grid; give (row, col) "
                f"with 0 <= row < {rows} and 0 <= col < {cols}")
        st = self.state
        if cell == st.robot:
            return "robot"
        if cell in st.obstacles:
            return "wall"
        if self.true_grid.occupancy[cell]:
            return "unknown"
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
        self.image.value = self.figure.frame(
            (k, show), lambda: self.artists.update(st, self.true_grid, trail, show))
        sentence = self.trace.sentence(k)
        self.sentence_html.value = (
            f'<div style="font-size:13px;margin:3px 0;max-height:7.5em;overflow-y:auto">'
            f'<b>step {k} of {self.trace.n_steps}</b>: {_esc(sentence)}</div>')
        c = self.counters_at(k)
        lite = self.algorithm == "dstar_lite"
        name = "D* Lite" if lite else "D*"
        what = "first plan" if c["call"] == 0 else f"replan #{c['call']}"
        info = self.calls[c["call"]]
        sensed = ""
        if info["sensed"]:
            sensed = (f'<br>sensed before it: {_esc(", ".join(map(str, info["sensed"])))} '
                      "now blocked")
        status = "done" if c["done"] else "running"
        so_far = "" if c["done"] else f" so far (of {c['call_total']})"
        changed = [cc for i, cc in enumerate(self.calls) if cc["changed"] or i == 0]
        self.counters_html.value = (
            '<div style="font-size:12px;line-height:1.45">'
            f'<b>{what}</b> ({status}), robot at {_esc(c["robot"])}{sensed}<br>'
            f'{name} expansions in this call: <b>{c["call_expansions"]}</b>{so_far}<br>'
            f'a fresh A* from the robot on this map: <b>{c["fresh_astar"]}</b><br>'
            f'{name} expansions so far, all calls: {c["total_expansions"]}<br>'
            f'path cost now: {_fmt(st.cost)}<br>'
            f'<span style="color:#555">whole run: {name} '
            f'{sum(cc["expansions"] for cc in self.calls)} expansions in {len(self.calls)} calls; '
            f'A* from scratch at the first plan and after each change: '
            f'{sum(cc["fresh_astar"] for cc in changed)}</span></div>')
        self.open_html.value = _replan_open_html(st, lite)


def _draw_replan(grid, ax, algorithm):
    from lecturekit.plotting.search import draw_replan

    return draw_replan(grid, ax=ax, algorithm=algorithm)


def _replan_open_html(state, lite: bool, max_rows: int = 10) -> str:
    from lecturekit.plotting.search import replan_flags

    flags = replan_flags(state)
    inf = math.inf
    if lite:
        head = ("cell", "key", "g", "rhs", "")
        rows = [(n, f"[{_fmt(key[0])}; {_fmt(key[1])}]", _fmt(state.g.get(n, inf)),
                 _fmt(state.rhs.get(n, inf)),
                 "g < rhs" if flags[n] == "raise" else "g > rhs") for n, key in state.open]
        title = "U — the inconsistent cells, in pop order"
    else:
        head = ("cell", "k", "h", "")
        rows = [(n, _fmt(k), _fmt(h), "RAISE" if flags[n] == "raise" else "LOWER")
                for n, k, h in state.open]
        title = f"OPEN, in pop order (k_min = {_fmt(state.k_min)})"
    out = [f'<table class="lk-open" style="border-collapse:collapse;font-family:monospace;'
           f'font-size:12px"><caption style="caption-side:top;text-align:left;'
           f'font-family:sans-serif"><b>{_esc(title)}</b></caption><tr>'
           + "".join(f'<th style="{_TH}">{h}</th>' for h in head) + "</tr>"]
    if not rows:
        out.append(f'<tr><td colspan="{len(head)}" style="{_TD};color:#555">(empty)</td></tr>')
    for r in rows[:max_rows]:
        out.append(f'<tr class="lk-open-row" data-node="{_esc(r[0])}">'
                   + "".join(f'<td style="{_TD}">{_esc(x)}</td>' for x in r) + "</tr>")
    if len(rows) > max_rows:
        out.append(f'<tr><td colspan="{len(head)}" style="{_TD};color:#555">… and '
                   f'{len(rows) - max_rows} more</td></tr>')
    out.append("</table>")
    return "".join(out)
