"""What the search steppers share: names, the state cache, small HTML pieces, grid cells.

Every stepper *replays* a trace (``result.trace``, see
:mod:`lecturekit.search.trace`); none re-runs or re-implements a search to
take a step.  The steppers live one to a module:

================================  ==================================================
:mod:`.search_stepper`            :class:`SearchStepper`: a Graph (or grid) search
:mod:`.table_stepper`             :class:`DijkstraTableStepper`: the lecture's table
:mod:`.grid_stepper`              :class:`GridStepper`: searches on an editable grid
:mod:`.replan_stepper`            :class:`ReplanStepper`: D* / D* Lite replanning
:mod:`.predicting`                predict mode, shared by all four
================================  ==================================================
"""

from __future__ import annotations

import html
import re
from collections import OrderedDict

import numpy as np

from lecturekit._validate import shown
from lecturekit.errors import InvalidInputError, NodeNotFoundError
from lecturekit.search.algorithms import Algorithm
from lecturekit.widgets._controls import set_quietly, whole_number

__all__ = ["ALGORITHMS", "ALGORITHM_NAMES", "title", "esc", "sentence_html", "table_html",
           "StateCache", "OneTrace", "informed", "grid_cell", "parse_cell",
           "set_quietly"]  # (set_quietly: from _controls)

#: Algorithms the GridStepper offers, in lecture order.
ALGORITHMS = ("bfs", "dfs", "wavefront", "dijkstra", "astar")

#: How each algorithm is named on screen: derived from ``Algorithm(name).title`` (the one
#: table of names, :mod:`lecturekit.search.algorithms`), kept for code that reads it here;
#: "dstarlite" is the key before 0.2.
ALGORITHM_NAMES = {a.value: a.title for a in Algorithm} | {"dstarlite": Algorithm.DSTAR_LITE.title}

TH = "padding:1px 7px;border-bottom:1px solid #999;text-align:center"
TD = "padding:1px 7px;text-align:center"


def title(algorithm) -> str:
    """How the lecture writes ``algorithm``: ``"A*"``, ``"D* Lite"`` (an unknown name as it is)."""
    try:
        return Algorithm(algorithm).title
    except ValueError:
        return str(algorithm)


def esc(x) -> str:
    return html.escape(str(x))


def sentence_html(step: int, n: int | None, sentence: str, prefix: str = "",
                  style: str = "") -> str:
    """``step k of n: <sentence>`` as the steppers write it (``n=None``: ``step k: ...``,
    as predict mode does: the number of steps is a total the student has not reached)."""
    of = "" if n is None else f" of {n}"
    return (f'<div style="font-size:13px;margin:3px 0{";" + style if style else ""}"><b>'
            f'{esc(prefix)}step {step}{of}</b>: {esc(sentence)}</div>')


def table_html(caption: str, head, rows, max_rows: int) -> str:
    """A small monospace table (class ``lk-open``) with ``caption`` (HTML) above it.

    ``rows`` holds ``(cells, classes, style or None, node label)`` tuples; a row
    gets ``class="lk-open-row ..."`` and ``data-node``; "(empty)" when there is
    none, "… and n more" past ``max_rows``.
    """
    out = [f'<table class="lk-open" style="border-collapse:collapse;font-family:monospace;'
           f'font-size:12px"><caption style="caption-side:top;text-align:left;font-family:sans-serif">'
           f'{caption}</caption><tr>' + "".join(f'<th style="{TH}">{h}</th>' for h in head) + "</tr>"]
    if not rows:
        out.append(f'<tr><td colspan="{len(head)}" style="{TD};color:#555">(empty)</td></tr>')
    for cells, classes, style, node in rows[:max_rows]:
        cls = " ".join(["lk-open-row", *classes])
        style_attr = "" if style is None else f' style="{style}"'
        out.append(f'<tr class="{cls}" data-node="{esc(node)}"{style_attr}>'
                   + "".join(f'<td style="{TD}">{esc(c)}</td>' for c in cells) + "</tr>")
    if len(rows) > max_rows:
        out.append(f'<tr><td colspan="{len(head)}" style="{TD};color:#555">… and '
                   f'{len(rows) - max_rows} more</td></tr>')
    out.append("</table>")
    return "".join(out)


class StateCache:
    """The states of a trace read through one replay cursor (``trace.replay()``, which
    replays only the steps between two reads), the last few kept: stepping back and
    forth is free."""

    def __init__(self, trace, size: int = 64) -> None:
        self.trace = trace
        self.size = size
        self._cursor = trace.replay() if hasattr(trace, "replay") else None
        self._states: OrderedDict = OrderedDict()

    def __call__(self, k: int):
        if k in self._states:
            self._states.move_to_end(k)
            return self._states[k]
        st = self._cursor.goto(k) if self._cursor is not None else self.trace.state_at(k)
        self._states[k] = st
        if len(self._states) > self.size:
            self._states.popitem(last=False)
        return st


class OneTrace:
    """``state`` and ``sentence`` of a stepper whose steps are its trace's (``self._states``)."""

    @property
    def state(self):
        """What the search held at the step shown (``trace.state_at(step)``)."""
        return self._states(self.step)

    @property
    def sentence(self) -> str:
        """The step shown, in words (``trace.sentence(step)``)."""
        return self.trace.sentence(self.step)


def informed(trace) -> bool:
    """Dijkstra and A* (they keep g and order OPEN by it); not BFS, DFS, the wavefront."""
    return Algorithm(trace.algorithm).informed


def grid_cell(cell, shape, role: str = "cell") -> tuple[int, int]:
    """``cell`` as ``(row, col)`` of a grid of ``shape`` (whole numbers), or a NodeNotFoundError."""
    rows, cols = shape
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


def parse_cell(text: str, shape, role: str = "node") -> tuple[int, int]:
    """A typed ``"(row, col)"`` (or ``"row, col"``) as a cell of a grid of ``shape``."""
    m = re.fullmatch(r"\(?\s*(-?\d{1,9})\s*,\s*(-?\d{1,9})\s*\)?", text.strip())
    if not m:
        rows, cols = shape
        raise NodeNotFoundError(
            f"{role} {shown(text)} is not a cell of this {rows}x{cols} grid; type "
            f"(row, col) with 0 <= row < {rows} and 0 <= col < {cols}, e.g. (0, 1)")
    return grid_cell((int(m.group(1)), int(m.group(2))), shape, role)
