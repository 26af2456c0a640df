"""``fb.stepper()``: a student's run beside a correct one, at the same step.

:class:`RunStepper` (a :class:`~lecturekit.widgets._controls.StepperBase`)
shows two panes of text: on the left what the student's own trace held
after step k (``trace.state_at(k)``: the node expanded, OPEN as they pushed
it, CLOSED), on the right what a correct search held having made the same
choices (the legality checker's own trace).  At the first illegal step the
right pane lists the nodes a correct search could have expanded; past it,
the correct search is not shown, so the widget never gives the rest of the
answer away.  On a hidden problem neither pane shows a number.

:class:`CubicStepper` steps through the cases of ``check_cubic``: the inputs,
the student's coefficients and the four conditions they must meet.

Built only on demand (``ipywidgets`` is imported here, not by the checker).
"""

from __future__ import annotations

import html
import math

import ipywidgets as widgets

from lecturekit._format import number as num
from lecturekit.widgets import StepControls, StepperBase

__all__ = ["make_stepper", "RunStepper", "CubicStepper"]

_PANE = ("border:1px solid #ccc;border-radius:4px;padding:6px 10px;margin:4px;min-width:280px;"
         "font-family:monospace;font-size:13px;vertical-align:top")
_BAD = "color:#b2182b;font-weight:bold"


def make_stepper(feedback):
    """The widget for ``feedback.run`` (a search run or the cubic's cases)."""
    from lecturekit.exercises.cubic_code import CubicRun
    from lecturekit.exercises.student_code import SearchRun

    run = feedback.run
    if isinstance(run, SearchRun):
        return RunStepper(feedback)
    if isinstance(run, CubicRun) and (run.got or run.failing is not None):
        return CubicStepper(feedback)
    return widgets.HTML(f"<i>nothing to step through: {html.escape(str(feedback))}</i>")


class RunStepper(StepperBase):
    """The student's run (left) and a correct search's (right), step by step.

    Attributes
    ----------
    run : SearchRun
    divergence : int or None
        The first illegal step (None: every step shown was legal).
    mine, reference : ipywidgets.HTML
        The two panes (classes ``lk-run-mine`` and ``lk-run-reference``).
    """

    def __init__(self, feedback) -> None:
        run = feedback.run
        self.feedback = feedback
        self.run = run
        self.spec = run.spec
        v = run.verdict
        self.model = v.model
        late = (None, "stopped", "goal next", "nothing")  # faults after the last expansion
        self.divergence = v.step if (not v.ok and v.kind not in late) else None
        self._numbers = not self.spec.hidden
        n_mine = run.trace.n_steps
        n_ref = self.model.trace.n_steps
        n = max(n_mine, n_ref + (1 if self.divergence else 0), 1)
        self.title = widgets.HTML(
            f"<b>{html.escape(self.spec.title)}</b> — left: your run; right: a correct search that "
            "made the same choices as you")
        self.mine = widgets.HTML()
        self.mine.add_class("lk-run-mine")
        self.reference = widgets.HTML()
        self.reference.add_class("lk-run-reference")
        self.controls = StepControls(n, self._render)
        super().__init__([self.title, self.controls, widgets.HBox([self.mine, self.reference])])
        self.add_class("lk-run-stepper")
        self._render(0)

    # ---------------------------------------------------------------- panes
    def _entry(self, e, informed: bool) -> str:
        L = self.spec.label
        if not informed or not self._numbers:
            return html.escape(L(e.node))
        g = "?" if e.g is None or (isinstance(e.g, float) and math.isnan(e.g)) else num(e.g)
        if self.spec.algorithm == "astar" and e.f is not None and not math.isnan(e.f):
            return html.escape(f"{L(e.node)} (g={g}, f={num(e.f)})")
        return html.escape(f"{L(e.node)} (g={g})")

    def _state_html(self, state, head: str, note: str = "") -> str:
        L = self.spec.label
        informed = self.spec.informed
        front = "OPEN" if informed else "frontier"
        open_text = ", ".join(self._entry(e, informed) for e in state.open) or "(empty)"
        closed = ", ".join(html.escape(L(n)) for n in state.closed) or "(empty)"
        return (f'<div style="{_PANE}"><b>{head}</b>{note}<br>{front}: {open_text}<br>'
                f"CLOSED: {closed}</div>")

    def _render(self, step: int) -> None:
        self.mine.value = self._mine_html(step)
        self.reference.value = self._reference_html(step)

    def _mine_html(self, k: int) -> str:
        trace = self.run.trace
        L = self.spec.label
        n = trace.n_steps
        if k > n:
            return f'<div style="{_PANE}"><b>your run</b><br>(your run ended after step {n})</div>'
        state = trace.state_at(k)
        head = ("your run, start" if k == 0 else
                f"your run, step {k}: expanded {html.escape(L(state.current))}")
        note = ""
        if self.divergence is not None and k == self.divergence:
            note = f'<br><span style="{_BAD}">✘ no correct search expands this node here</span>'
        if not self.run.problem.pushes:
            note += "<br><i>(you recorded no pushes: call problem.push(v, g) to see your OPEN here)</i>"
        return self._state_html(state, head, note)

    def _reference_html(self, k: int) -> str:
        trace = self.model.trace
        L = self.spec.label
        n = trace.n_steps
        d = self.divergence
        if d is not None and k >= d:
            state = trace.state_at(d - 1)
            if k > d:
                return (f'<div style="{_PANE}"><b>correct search</b><br>(not shown past your first illegal '
                        f"step, {d})</div>")
            legal = ", ".join(html.escape(L(x)) for x in self.run.verdict.legal) or "nothing (it stops)"
            return self._state_html(state, f"correct search, step {k}",
                                    f"<br>could expand: <b>{legal}</b>")
        if k > n:
            return f'<div style="{_PANE}"><b>correct search</b><br>(it stopped after step {n})</div>'
        state = trace.state_at(k)
        head = ("correct search, start" if k == 0 else
                f"correct search, step {k}: expanded {html.escape(L(state.current))}")
        return self._state_html(state, head)


class CubicStepper(StepperBase):
    """The cases of ``check_cubic``: inputs, the student's coefficients, the four conditions."""

    def __init__(self, feedback) -> None:
        run = feedback.run
        self.feedback = feedback
        self.run = run
        n = max(len(run.got), (run.failing or 0) + 1)
        self.pane = widgets.HTML()
        self.pane.add_class("lk-cubic-case")
        self.controls = StepControls(max(n - 1, 0), self._render)
        super().__init__([widgets.HTML("<b>your cubic, case by case</b>"), self.controls, self.pane])
        self._render(0)

    def _render(self, k: int) -> None:
        t0, t1, tf = self.run.cases[k]
        head = f"case {k + 1}: θ0 = {num(t0)}°, θf = {num(t1)}°, tf = {num(tf)} s"
        if k >= len(self.run.got):
            self.pane.value = f'<div style="{_PANE}"><b>{html.escape(head)}</b><br>(no coefficients)</div>'
            return
        a0, a1, a2, a3 = self.run.got[k]
        rows = [("θ(0)", a0, t0), ("θ̇(0)", a1, 0.0),
                ("θ(tf)", a0 + a1 * tf + a2 * tf**2 + a3 * tf**3, t1),
                ("θ̇(tf)", a1 + 2 * a2 * tf + 3 * a3 * tf**2, 0.0)]
        lines = []
        for name, got, want in rows:
            ok = math.isclose(got, want, rel_tol=1e-6, abs_tol=1e-6)
            mark = "✔" if ok else f'<span style="{_BAD}">✘</span>'
            lines.append(f"{mark} {html.escape(name)} = {num(got)} (must be {num(want)})")
        coefficients = ", ".join(num(a) for a in (a0, a1, a2, a3))
        self.pane.value = (f'<div style="{_PANE}"><b>{html.escape(head)}</b><br>your (a0, a1, a2, a3) = '
                           f"({coefficients})<br>" + "<br>".join(lines) + "</div>")
