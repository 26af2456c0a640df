"""Dijkstra's algorithm (1959), and the lecture's table method built from its trace.

Dijkstra always expands the open node with the smallest cost so far, g, and
so finds the cheapest path when no edge cost is negative.  It is the
best-first search of :mod:`lecturekit.search.bestfirst` with h = 0: f = g.

The *table method* writes one row per expanded node: the tentative cost of
every node (∞ until reached), the row's minimum boxed (the node expanded
next), values carried down unless a cheaper one is found, and the columns of
finished nodes closed.  :func:`dijkstra_table` builds that table by replaying
the trace of :func:`dijkstra` — the table is the algorithm's own record —
one step further for each row, so it costs rows × columns.

It is a method for graphs one can write out by hand: at most
:data:`MAX_TABLE_NODES` (60) columns and rows.  Sixty columns of at least
five characters are already some 300 characters, two screen widths, and
3 600 cells; a larger table is scrolled through, not read.  A larger graph
is stepped through instead: ``dijkstra(graph, start, goal, trace=True)`` and a
stepper (``lecturekit.widgets.SearchStepper``) show the same values one step
at a time.
"""

from __future__ import annotations

import html
import math
from dataclasses import dataclass, field

from lecturekit._format import number
from lecturekit._validate import integer, items, shown
from lecturekit.errors import InvalidInputError, NodeNotFoundError
from lecturekit.search.bestfirst import best_first
from lecturekit.search.result import SearchResult, ask

__all__ = ["dijkstra", "dijkstra_table", "DijkstraTable", "TableRow", "MAX_TABLE_NODES"]

#: the most columns (nodes) and rows (expansions) a table has: more do not fit a screen
MAX_TABLE_NODES = 60


def _too_big(what: str, n: int) -> InvalidInputError:
    """A table of ``n`` columns ("nodes") or rows ("expansions") is too big to show."""
    unit = "column per node" if what == "nodes" else "row per expansion"
    return InvalidInputError(
        f"the table method writes one {unit}, and this table would have {n} {what}; more "
        f"than {MAX_TABLE_NODES} do not fit on a screen.  For a graph this size use "
        "dijkstra(graph, start, goal, trace=True) and a stepper "
        "(lecturekit.widgets.SearchStepper): the same values, one step at a time"
    )


def dijkstra(space, start, goal=None, *, trace: bool = False) -> SearchResult:
    """Cheapest path from ``start`` to ``goal`` (every reachable node if ``goal=None``).

    Parameters
    ----------
    space : Graph or GridMap
        Edge costs must be finite and >= 0.
    start, goal : node
    trace : bool
        Record every step for replay.

    Examples
    --------
    >>> from lecturekit import examples
    >>> ex = examples.dijkstra_af()
    >>> r = dijkstra(ex.graph, "A", "F")
    >>> r.path, r.cost, r.expanded
    (['A', 'C', 'D', 'F'], 5.0, ['A', 'C', 'B', 'D', 'E', 'F'])
    """
    query = ask("dijkstra", space, start, goal, trace)  # h = 0: f = g
    found, g, parent, expanded = best_first(query, query.trace)
    return query.result(found, parent, expanded, g)


# ---------------------------------------------------------------------- the table method
@dataclass
class TableRow:
    """One row of the table: written after expanding ``expanded``."""

    expanded: object
    values: dict  # node -> tentative cost (math.inf: not reached yet)
    boxed: object  # the row's minimum among unfinished nodes: expanded next (None at the end)
    final: set  # finished nodes (their columns are closed)
    changed: set  # nodes whose value was lowered in this row
    tie_with: list = field(default_factory=list)  # other unfinished nodes equal to the boxed one


class DijkstraTable:
    """The lecture's table for Dijkstra's algorithm, one row per expansion.

    ``str(table)`` writes ``[x]`` for the boxed value and ``(x)`` for a finished
    one; in a notebook the HTML form draws a box and greys finished columns.
    """

    def __init__(self, result: SearchResult, columns: list) -> None:
        if (not isinstance(result, SearchResult) or result.algorithm != "dijkstra"
                or result.trace is None):
            raise InvalidInputError(
                f"DijkstraTable needs the result of dijkstra(..., trace=True), got {shown(result)}; "
                "use dijkstra_table(graph, start, goal) to make the table"
            )
        columns = items("columns", columns, "pass the nodes to show, e.g. graph.nodes")
        if len(columns) > MAX_TABLE_NODES:
            raise _too_big("nodes", len(columns))
        if result.expansions > MAX_TABLE_NODES:
            raise _too_big("expansions", result.expansions)
        space = result.space
        columns = [space.require_node(n, "column") for n in columns]
        self.result = result
        self.columns = columns
        self._column_set = set(columns)
        self.rows: list[TableRow] = []
        trace = result.trace
        prev: dict = {}
        self._set_in: dict = {}  # node -> row (expanded node) where its final value was written
        steps = trace.replay()  # each row one step on from the last: rows × columns in all
        for k in range(1, trace.n_steps + 1):
            state = steps.goto(k)
            values = {n: state.g.get(n, math.inf) for n in columns}
            changed = {n for n in columns if values[n] < prev.get(n, math.inf)}
            for n in changed:
                if n != trace.start:  # the start's 0 is written before the first row
                    self._set_in[n] = state.current
            final = set(state.closed)
            boxed = None
            ties: list = []
            if not state.done and state.open:
                boxed = state.open[0].node
                ties = [e.node for e in state.open[1:] if e.f == state.open[0].f]
            self.rows.append(TableRow(state.current, values, boxed, final, changed, ties))
            prev = values

    @property
    def boxed_order(self) -> list:
        """The order nodes were boxed (= expanded): the start, then each row's box."""
        return [r.expanded for r in self.rows]

    @property
    def path(self) -> list:
        return self.result.path

    @property
    def cost(self) -> float:
        return self.result.cost

    @property
    def backtrack(self) -> list[tuple]:
        """How the path is read off the table, from the goal back to the start.

        Each item is ``(node, row, value)``: go up the node's column to the row
        where its final value was written; that row's node is the previous node.
        """
        steps = []
        for node in reversed(self.result.path):
            steps.append((node, self._set_in.get(node), self.rows[-1].values[node]))
        return steps

    # ------------------------------------------------------------------ display
    def cell_text(self, row: TableRow, node) -> str:
        """How ``node``'s value is written in ``row``: ``(x)`` finished, ``[x]`` boxed."""
        if not isinstance(row, TableRow):
            raise InvalidInputError(f"row must be one of table.rows, got {shown(row)}")
        try:
            known = node in self._column_set
        except TypeError:  # unhashable: never a column
            known = False
        if not known:
            raise NodeNotFoundError(
                f"node {shown(node)} is not a column of this table; the columns are "
                f"{', '.join(map(shown, self.columns))}"
            )
        return self._cell(row, node)

    def _cell(self, row: TableRow, node) -> str:
        v = number(row.values[node])
        if node in row.final:
            return f"({v})"
        if node == row.boxed:
            return f"[{v}]"
        return v

    def __str__(self) -> str:
        label = self.result.space.node_label
        width = max(5, *(len(self._cell(r, n)) + 1 for r in self.rows for n in self.columns))
        head = " " * 8 + "".join(label(n).rjust(width) for n in self.columns)
        lines = [head]
        for r in self.rows:
            cells = "".join(self._cell(r, n).rjust(width) for n in self.columns)
            tie = f"   tie with {', '.join(map(label, r.tie_with))}" if r.tie_with else ""
            lines.append(f"row {label(r.expanded):<4}" + cells + tie)
        lines.append("(x) finished   [x] boxed: the smallest unfinished value, expanded next")
        lines.append("boxed order: " + ", ".join(map(label, self.boxed_order)))
        if self.result.found:
            back = " ← ".join(
                f"{label(n)} ({number(v)}, row {label(r)})" if r is not None else label(n)
                for n, r, v in self.backtrack
            )
            lines.append("back-track: " + back)
            lines.append(f"path {'-'.join(map(label, self.path))}, length {number(self.cost)}")
        elif self.result.goal is not None:
            lines.append(f"{label(self.result.goal)} cannot be reached: its value stays ∞")
        return "\n".join(lines)

    _fmt = staticmethod(number)  # the name before 0.2 (widgets read it); kept for one release

    def _repr_html_(self, upto: int | None = None, highlight: set | None = None) -> str:
        return self.to_html(upto, highlight)  # (the keywords: the form before 0.2)

    def to_html(self, upto: int | None = None, highlight: set | None = None) -> str:
        """The table as HTML; ``upto`` rows only, ``highlight`` = cells ``(row_index, node)``."""
        label = self.result.space.node_label
        if upto is not None:
            upto = integer("upto", upto, f"pass how many rows to show, 0 to {len(self.rows)}",
                           minimum=0)
        rows = self.rows if upto is None else self.rows[:upto]
        if highlight is None:
            highlight = set()
        else:
            highlight = items("highlight", highlight,
                              "pass a set of (row index, node) cells, e.g. {(0, 'A')}")
            try:
                highlight = set(highlight)
            except TypeError:
                raise InvalidInputError(
                    f"highlight must hold (row index, node) pairs, got {shown(highlight)}; "
                    "pass e.g. {(0, 'A')}"
                ) from None
        esc = html.escape
        out = ['<table class="lk-dijkstra-table" style="border-collapse:collapse;'
               'font-family:monospace;text-align:center">',
               '<tr><th style="padding:2px 8px">row</th>'
               + "".join(f'<th style="padding:2px 8px">{esc(label(n))}</th>' for n in self.columns)
               + "</tr>"]
        for i, r in enumerate(rows):
            tds = []
            for n in self.columns:
                style = "padding:2px 8px;"
                text = number(r.values[n])
                cls = []
                if n in r.final:
                    style += "background:#e6e6e6;color:#555;"
                    cls.append("final")
                elif n == r.boxed:
                    style += "outline:2px solid #000;outline-offset:-3px;font-weight:bold;"
                    cls.append("boxed")
                elif n in r.changed:
                    style += "font-weight:bold;"
                    cls.append("new")
                elif r.values[n] != math.inf:
                    style += "color:#666;"
                    cls.append("carried")
                if (i, n) in highlight:
                    style += "background:#ffe08a;"
                    cls.append("backtrack")
                tds.append(f'<td class="{" ".join(cls)}" data-node="{esc(label(n))}" '
                           f'style="{style}">{esc(text)}</td>')
            tie = ""
            if r.tie_with:
                tie = f'<td style="padding:2px 8px;text-align:left">tie: {esc(label(r.boxed))} ' \
                      f'taken before {esc(", ".join(map(label, r.tie_with)))}</td>'
            out.append(f'<tr><th style="padding:2px 8px">{esc(label(r.expanded))}</th>'
                       + "".join(tds) + tie + "</tr>")
        out.append("</table>")
        if upto is None or upto >= len(self.rows):
            if self.result.found:
                out.append(f"<p>path {esc('-'.join(map(label, self.path)))}, "
                           f"length {number(self.cost)}</p>")
        return "".join(out)

    def __repr__(self) -> str:
        return str(self)


def dijkstra_table(graph, start, goal=None) -> DijkstraTable:
    """The lecture's table method for Dijkstra, one row per expanded node.

    A graph of more than :data:`MAX_TABLE_NODES` (60) nodes is refused: its
    table would not fit on a screen (use ``dijkstra(graph, start, goal,
    trace=True)`` and a stepper).

    Examples
    --------
    >>> from lecturekit import examples
    >>> t = dijkstra_table(examples.dijkstra_af().graph, "A", goal="F")
    >>> print(t)
                A    B    C    D    E    F
    row A     (0)    2  [1]    ∞    ∞    ∞
    row C     (0)  [2]  (1)    4    5    ∞
    row B     (0)  (2)  (1)  [4]    5    7
    row D     (0)  (2)  (1)  (4)  [5]    5   tie with F
    row E     (0)  (2)  (1)  (4)  (5)  [5]
    row F     (0)  (2)  (1)  (4)  (5)  (5)
    (x) finished   [x] boxed: the smallest unfinished value, expanded next
    boxed order: A, C, B, D, E, F
    back-track: F (5, row D) ← D (4, row C) ← C (1, row A) ← A
    path A-C-D-F, length 5
    """
    from lecturekit.graphs import Graph

    if not isinstance(graph, Graph):
        raise InvalidInputError(
            f"the table method writes one column per node of a Graph, got {type(graph).__name__}; "
            "for a grid use dijkstra(grid, ...) and the GridStepper"
        )
    if len(graph) > MAX_TABLE_NODES:
        raise _too_big("nodes", len(graph))
    result = dijkstra(graph, start, goal, trace=True)
    return DijkstraTable(result, graph.nodes)
