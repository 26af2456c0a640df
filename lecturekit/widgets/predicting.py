"""Predict mode: steppers that ask before they show.

Every search stepper takes ``mode="replay"`` (the default: step freely) or
``mode="predict"``.  In predict mode nothing from a later step is on screen
(no highlight of the node popped next, no totals, no "expanded at step k"
ahead, no next row, no path before it is found), and at each expansion the
stepper asks which node comes off OPEN next:

* a button per node on OPEN (class ``lk-predict-candidate`` and
  ``lk-candidate-<label>``; Tab reaches them, Enter or Space presses), or type
  a node (a grid cell as ``(row, col)``) and press "pick";
  ``stepper.guess(node)`` does the same from code and returns the
  :class:`~lecturekit.search.predict.Feedback`;
* a right choice (any the rule allows at a tie) advances one step and says
  why; a wrong one names the likely misconception and stays, to try again or
  "show this step" (:meth:`PredictingStepper.reveal_step`);
* ``stepper.score`` is ``(right first time, asked)``; "reveal: replay from
  here" (:meth:`PredictingStepper.reveal`) switches to replay mode at the step shown.

The verdicts are the library's (:mod:`lecturekit.search.predict`), read off
the recorded trace; this module is only their front-end.  A wrong guess is
not an error: the error area (``lk-error``) stays for bad input, such as a
node the graph does not have.
"""

from __future__ import annotations

import html
import math
import re

import ipywidgets as widgets

from lecturekit._validate import shown
from lecturekit.errors import InvalidInputError
from lecturekit.search.predict import STATE_WORDS, Feedback, Predictor
from lecturekit.widgets._controls import StepperBase, part, whole_number

__all__ = ["MODES", "check_mode", "PredictPanel", "PredictingStepper", "MAX_BUTTONS"]

MODES = ("replay", "predict")

#: More candidates than this are not given a button each (type the node instead).
MAX_BUTTONS = 30

_RIGHT_STYLE = ("color:#0B5D1E;background:#E8F5E9;border:1px solid #A5D6A7;padding:4px 8px;"
                "border-radius:3px;margin:2px 0")
_WRONG_STYLE = ("color:#6B3A00;background:#FFF3E0;border:1px solid #FFCC80;padding:4px 8px;"
                "border-radius:3px;margin:2px 0")


def check_mode(mode) -> str:
    if not isinstance(mode, str) or mode not in MODES:
        raise InvalidInputError(
            f"mode must be 'replay' (step freely) or 'predict' (guess each step first), got "
            f"{shown(mode)}")
    return mode


def css_name(text: str) -> str:
    """``text`` as a CSS class suffix: ``(1,2)`` -> ``1-2``."""
    return re.sub(r"[^A-Za-z0-9_-]+", "-", str(text)).strip("-") or "x"


def feedback_html(fb: Feedback | None) -> str:
    if fb is None:
        return ""
    kind = "right" if fb.correct else "wrong"
    tag = f' data-misconception="{fb.misconception}"' if fb.misconception else ""
    return (f'<div class="lk-feedback lk-feedback-{kind}"{tag} style="'
            f'{_RIGHT_STYLE if fb.correct else _WRONG_STYLE}">{html.escape(fb.message)}</div>')


def parse_value(node_label: str, text: str) -> float:
    """A value typed in a table cell: a number, or ∞ (``inf``)."""
    t = text.strip().lower()
    if t in ("∞", "inf", "infinity", "oo"):
        return math.inf
    try:
        value = float(t)
    except ValueError:
        raise InvalidInputError(
            f"the value typed for {node_label}, {shown(text)}, is not a number; type a number "
            "or ∞ (inf), or leave the cell empty") from None
    if math.isnan(value):
        raise InvalidInputError(f"the value typed for {node_label} is nan; type a number or ∞")
    return value


def _button(label: str, css: tuple, tooltip: str) -> widgets.Button:
    b = widgets.Button(description=label, tooltip=tooltip,
                       layout=widgets.Layout(width="auto", min_width="44px"))
    for c in css:
        b.add_class(c)
    return b


class PredictPanel:
    """The question, the candidates, the verdict and the score (class ``lk-predict``)."""

    def __init__(self, stepper: PredictingStepper, placeholder: str) -> None:
        cb = stepper.controls.callback  # controls never raise: a bad value is shown
        self._stepper = stepper
        self.prompt = part(widgets.HTML, "lk-predict-prompt")
        self.candidates = part(widgets.HBox, "lk-predict-candidates",
                               layout=widgets.Layout(flex_flow="row wrap"))
        self.entry = part(widgets.Text, "lk-predict-entry", value="", placeholder=placeholder,
                          description="or type", continuous_update=False,
                          layout=widgets.Layout(width="230px"))
        self.pick_button = _button("pick", ("lk-predict-pick",), "pick the node typed")
        self.states = part(widgets.HBox, "lk-predict-states")
        self.values = part(widgets.HBox, "lk-predict-values",
                           layout=widgets.Layout(flex_flow="row wrap"))
        self.feedback = part(widgets.HTML, "lk-predict-feedback")
        self.score = part(widgets.HTML, "lk-predict-score")
        self.show_button = _button("show this step", ("lk-predict-show",),
                                   "show the answer and go on (it counts as not right)")
        self.reveal_button = _button("reveal: replay from here", ("lk-predict-reveal",),
                                     "stop predicting and step freely from the step shown")
        self.pick_button.on_click(cb(lambda _b: stepper._pick_typed()))
        self.show_button.on_click(cb(lambda _b: stepper._reveal_step()))
        self.reveal_button.on_click(cb(lambda _b: stepper._reveal()))
        self._entry_row = widgets.HBox([self.entry, self.pick_button])
        self._actions = widgets.HBox([self.show_button, self.reveal_button, self.score],
                                     layout=widgets.Layout(flex_flow="row wrap",
                                                           align_items="center"))
        self.box = part(widgets.VBox, "lk-predict",
                        children=[self.prompt, self.values, self.candidates, self._entry_row,
                                  self.states, self.feedback, self._actions])
        self._shown_for: dict = {}  # css -> the question its buttons show
        self._pools: dict = {}  # css -> (buttons, the choice of each)
        self._entry_for = None

    def _set_buttons(self, box, key, choices, label, css: str, pick) -> None:
        """Show a button per choice in ``box`` (class ``css`` and ``lk-<kind>-<label>``).

        The buttons are kept and relabelled from question to question: making
        ipywidgets afresh costs a comm message each (and the front-end a view).
        """
        if self._shown_for.get(css) == key:
            return
        pool, picked = self._pools.setdefault(css, ([], []))
        cb = self._stepper.controls.callback
        while len(pool) < len(choices):
            i = len(pool)
            b = _button("", (css,), "")
            b.on_click(cb(lambda _b, i=i: pick(picked[i])))
            pool.append(b)
        picked[:] = list(choices)
        kind = css.split("-")[-1]
        for b, c in zip(pool, choices):
            text = label(c)
            b.description = text
            b.tooltip = f"{'pick' if kind == 'candidate' else 'say'} {text}"
            b._dom_classes = (css, f"lk-{kind}-{css_name(text)}")
        box.children = pool[:len(choices)]
        self._shown_for[css] = key

    def show(self, stepper: PredictingStepper, k: int) -> None:
        """Fill the panel for step ``k`` of ``stepper`` (hidden in replay mode)."""
        if not stepper.predicting:
            self.box.layout.display = "none"
            return
        self.box.layout.display = None
        q = stepper.question
        asking = q is not None and k == q.step
        stage = stepper._stage
        right, asked = stepper.score
        self.score.value = (f'<span style="font-size:12px;margin-left:8px">score: <b>{right}</b> '
                            f'right first time of {asked} asked</span>')
        self.feedback.value = feedback_html(stepper.feedback)
        if q is None:
            self.prompt.value = ('<div style="font-size:13px"><b>Every expansion is predicted.</b> '
                                 'Step through the rest freely.</div>')
        elif not asking:
            self.prompt.value = (f'<div style="font-size:13px">The next question waits at step '
                                 f'{q.step} (press last ⇥).</div>')
        else:
            words = stepper._prompt(q) if stage == "node" else q.state_prompt
            self.prompt.value = f'<div style="font-size:13px"><b>Predict:</b> {html.escape(words)}</div>'
        node_stage = asking and stage == "node"
        for w in (self.candidates, self._entry_row):
            w.layout.display = None if node_stage else "none"
        self.values.layout.display = None if node_stage and self.values.children else "none"
        self.states.layout.display = None if asking and stage == "state" else "none"
        self.show_button.disabled = not asking
        self.reveal_button.disabled = False
        if node_stage:
            if len(q.candidates) > MAX_BUTTONS:
                self._shown_for.pop("lk-predict-candidate", None)
                self.candidates.children = [widgets.HTML(
                    f"<i>{len(q.candidates)} nodes on OPEN: type one below</i>")]
            else:
                self._set_buttons(self.candidates, (q.trace, q.step), q.candidates,
                                  stepper._choice_label, "lk-predict-candidate", stepper._pick)
            if self._entry_for != (q.trace, q.step):  # a new question: an empty box
                self._entry_for = (q.trace, q.step)
                self.entry.value = ""
        elif asking:
            self._set_buttons(self.states, q.family, STATE_WORDS[q.family], str,
                              "lk-predict-state", stepper._pick_state)


class PredictingStepper(StepperBase):
    """A stepper with a predict mode (see the module's notes).

    A subclass builds ``self.controls`` with ``on_step=self._show``, calls
    :meth:`_init_predict` before its first :meth:`_show`, renders in
    ``_render(k)`` (hiding what is later than ``k`` while :attr:`predicting`),
    and says how its nodes are read: ``_choice_label(node)``,
    ``_choice_from_text(text)`` and ``_check_choice(node)``.
    """

    _mode = "replay"
    _stage = "node"

    # ---------------------------------------------------------------- set-up
    def _init_predict(self, mode, placeholder: str = "a node", reset: bool = True) -> None:
        """Make the predict panel; ``reset=False``: the trace comes later (the subclass
        calls :meth:`_reset_predict` for each new one, before showing it)."""
        self._mode = check_mode(mode)
        self._score = [0, 0]
        self._feedback: Feedback | None = None
        self._pending_step = None
        self.predict_panel = PredictPanel(self, placeholder)
        if reset:
            self._reset_predict()

    def _predict_trace(self):
        """The trace the questions are asked of."""
        return self.trace

    def _reset_predict(self) -> None:
        """A new trace (a new problem): predict from its step 0 (the score runs on)."""
        self._predictor = Predictor(self._predict_trace())
        self._frontier = 0
        self._stage = "node"
        self._attempts = 0
        self._counted = False
        self._feedback = None
        self._apply_limit()

    def _apply_limit(self) -> None:
        self._pending_step = None
        if self.predicting:
            self._pending_step = self._predictor.next_question(self._frontier)
        self.controls.set_limit(
            self._pending_step,
            "step {step} is not shown yet: predict first which node comes off OPEN next "
            "(or press “show this step”)")

    def _show(self, k: int) -> None:
        """Draw step ``k`` and the predict panel (the controls' ``on_step``).

        The panel first: its verdict and next question reach the page while
        the kernel is still drawing the picture.
        """
        self.predict_panel.show(self, k)
        self._render(k)

    def _start_at(self, step) -> None:
        """The first step shown; in predict mode the steps before it count as given."""
        step = whole_number("step", step, 0, self.n_steps)
        if self.predicting and step:
            self._frontier = step
            self._apply_limit()
        self.go(step)

    # ---------------------------------------------------------------- reading
    @property
    def mode(self) -> str:
        """``"replay"`` or ``"predict"``."""
        return self._mode

    @property
    def predicting(self) -> bool:
        return self._mode == "predict"

    @property
    def score(self) -> tuple[int, int]:
        """``(right first time, asked)`` over the predictions so far."""
        return (self._score[0], self._score[1])

    @property
    def feedback(self) -> Feedback | None:
        """The verdict on the last guess (None before one)."""
        return self._feedback

    @property
    def question(self):
        """The question waiting (:class:`~lecturekit.search.predict.Question`), or None."""
        if not self.predicting or self._pending_step is None:
            return None
        return self._predictor.question(self._pending_step)

    @property
    def candidates(self) -> tuple:
        """The nodes offered for the waiting question (in the order OPEN is listed)."""
        q = self.question
        return () if q is None else tuple(q.candidates)

    # ---------------------------------------------------------------- guessing
    def guess(self, choice, state=None, values=None) -> Feedback | None:
        """Predict the next node (for D*/D* Lite also its ``state``; for the table the
        next row's ``values``); returns the verdict, or None after a bad value (shown)."""
        return self.controls.run(self._guess, choice, state, values)

    def _waiting(self):
        if not self.predicting:
            raise InvalidInputError(
                "this stepper replays; make it with mode='predict' to guess the steps")
        q = self.question
        if q is None:
            raise InvalidInputError("nothing is left to predict: every expansion has been "
                                    "reached; step through the rest with next ▶")
        if self.step != q.step:
            self.controls.go(q.step)
        return q

    def _guess(self, choice, state=None, values=None) -> Feedback:
        q = self._waiting()
        before = self._progress()
        if self._stage == "state":
            verdict = q.judge_state(choice if state is None else state)
        else:
            verdict = q.judge(self._check_choice(choice), values=values, state=state)
        if not self._counted:
            self._counted = True
            self._score[1] += 1
        if not verdict.correct:
            self._attempts += 1
        self._feedback = verdict
        if verdict.correct and verdict.pending == "state":
            self._stage = "state"
        elif verdict.correct:
            self._score[0] += self._attempts == 0
            self._advance(q, before)
            return verdict
        self.predict_panel.show(self, self.step)
        return verdict

    def _progress(self) -> tuple:
        return (self._frontier, self._stage, self._attempts, self._counted, list(self._score),
                self._feedback)

    def _advance(self, q, before: tuple) -> None:
        """On to the step after ``q``'s; if it cannot be drawn, back to ``before``."""
        self._frontier = q.step + 1
        self._stage = "node"
        self._attempts = 0
        self._counted = False
        self._apply_limit()
        try:
            self.controls.go(self._frontier)
        except BaseException:  # the step could not be drawn: the question waits again
            (self._frontier, self._stage, self._attempts, self._counted, self._score,
             self._feedback) = before
            self._apply_limit()
            self.predict_panel.show(self, self.step)
            raise

    def reveal_step(self) -> Feedback | None:
        """Show the waiting step's answer and why, and go on (counted as asked, not right)."""
        return self.controls.run(self._reveal_step)

    def _reveal_step(self) -> Feedback:
        q = self._waiting()
        before = self._progress()
        if not self._counted:
            self._score[1] += 1
        self._feedback = q.explain()
        self._advance(q, before)
        return self._feedback

    def reveal(self) -> None:
        """Stop predicting: replay mode from the step shown (the score stays)."""
        self.controls.run(self._reveal)

    def _reveal(self) -> None:
        self._mode = "replay"
        self._apply_limit()
        self._show(self.step)

    # the panel's controls
    def _pick(self, node) -> None:
        self._guess(node, values=self._typed_values())

    def _pick_state(self, word) -> None:
        self._guess(word)

    def _pick_typed(self) -> None:
        text = self.predict_panel.entry.value
        if not text.strip():
            raise InvalidInputError("type a node first (or press one of the buttons)")
        self._guess(self._choice_from_text(text), values=self._typed_values())

    # ---------------------------------------------------------------- a subclass's nodes
    def _prompt(self, q) -> str:
        """The question in words."""
        return q.prompt

    def _choice_label(self, node) -> str:
        return self._label(node)

    def _choice_from_text(self, text: str):
        raise NotImplementedError

    def _check_choice(self, choice):
        return choice

    def _typed_values(self):
        return None
