"""What every widget shares: the message area and its one rule, the step controls, PNG frames.

**Bad input, the one pattern.** Every widget owns a :class:`MessageArea` (an
``ipywidgets.HTML`` of class ``lk-error``) and runs everything a student can
set through it:

* an *action* (``go(k)``, ``next()``, ``set_start(cell)``, ``apply(tf=...)``,
  ...) is a public method that checks its input and runs inside
  :meth:`MessageArea.run`: a lecturekit error shows its message in the area,
  anything else shows ``unexpected error: ...``, and the widget keeps the last
  good state it showed (an action either happens completely or not at all);
  a good action clears the area.  Called from code it also *returns* normally
  (None, or False for the actions that return True on success), so a
  student's cell never ends in a traceback; set ``widget.raise_errors = True``
  (or :data:`RAISE_ERRORS` for every widget made afterwards) to have the
  lecturekit error raised as well (tests, notebook authors).
  ``widget.last_error`` holds the exception of the last failed action.
* a *control callback* (a button, slider, text box, dropdown) is wrapped with
  :meth:`MessageArea.callback`: the same, but it never raises, whatever
  ``raise_errors`` says (an exception in a callback would print a traceback
  into the log, or into the cell, and the front-end would not learn about it).
* an action run inside another (``next()`` calls ``go()``; ``go()`` moves the
  slider, whose callback draws) lets its error through to the outermost one,
  which reports it once.
* a *query* (``node_status(cell)``, ``counters_at(k)``, ``sentence_at(k)``)
  returns a value, so a bad argument raises a lecturekit error and shows
  nothing.

:class:`StepControls` is a row of buttons (``⇤ first``, ``◀ prev``,
``next ▶``, ``last ⇥``), a step slider, a :class:`ipywidgets.Play` with a
speed slider, optional "jump to the next …" buttons, and two message areas:
``error`` (class ``lk-error``) shows the message of a lecturekit error — never
a traceback — and ``notice`` (class ``lk-notice``) says things like "no
further update".  The widget stays usable after either.

:class:`StepperBase` is the :class:`ipywidgets.VBox` every stepper derives
from: ``.step``, ``.n_steps``, ``go(k)``, ``next()``, ``prev()``,
``first()``, ``last()``.

:class:`PngFigure` (:mod:`lecturekit.widgets.figure`) owns one matplotlib
figure that pyplot never sees and turns it into PNG bytes for an
:class:`ipywidgets.Image`, keeping the last frames in a small cache: stepping
back shows a frame already made.

Only plain ipywidgets 8 is used (no custom front-end) and button labels are
text with Unicode symbols, because Font Awesome icons need a network.  The
symbols are ones the common fonts have: ``⏮``/``⏭`` (U+23EE/U+23ED) are
missing from DejaVu and Liberation and show as empty boxes on many Linux
machines, so the end buttons use ``⇤``/``⇥``.
"""

from __future__ import annotations

import functools
import html
import math
import numbers
from collections.abc import Callable, Mapping, Sequence

import ipywidgets as widgets
import numpy as np

from lecturekit._validate import shown
from lecturekit.errors import InvalidInputError, LecturekitError
from lecturekit.widgets.figure import PngFigure  # (its home before: here)

__all__ = ["StepControls", "StepperBase", "PngFigure", "MessageArea", "HasMessages", "error_html",
           "notice_html", "error_text", "whole_number", "set_quietly", "RAISE_ERRORS"]

#: The default of every widget's ``raise_errors``: False, an action called from
#: code shows its error and returns (a student's cell never ends in a
#: traceback); True makes it raise the lecturekit error as well.  Controls never raise.
RAISE_ERRORS = False

_ERROR_STYLE = ("color:#8B0000;background:#FDECEA;border:1px solid #E0B4B4;"
                "padding:4px 8px;border-radius:3px;margin:2px 0")
_NOTICE_STYLE = "color:#333;background:#F4F4F4;padding:3px 8px;border-radius:3px;margin:2px 0"


def error_html(message: str) -> str:
    """The error area's HTML for ``message`` (escaped)."""
    return f'<div class="lk-error-message" style="{_ERROR_STYLE}">⚠ {html.escape(message)}</div>'


def notice_html(message: str) -> str:
    return f'<div class="lk-notice-message" style="{_NOTICE_STYLE}">{html.escape(message)}</div>'


def error_text(exc) -> str:
    """The message area's text for ``exc``: a lecturekit error's message, else "unexpected error: ..."."""
    if isinstance(exc, str):
        return exc
    if isinstance(exc, LecturekitError):
        return str(exc)
    try:
        detail = str(exc)
    except Exception:  # a broken __str__ must not break the message area
        detail = ""
    detail = f"{type(exc).__name__}: {detail}" if detail else type(exc).__name__
    if len(detail) > 300:
        detail = detail[:296] + " ..."
    return f"unexpected error: {detail} (the widget keeps what it showed before)"


def whole_number(name: str, value, low: int, high: int, what: str | None = None) -> int:
    """``value`` as an int in ``low..high``, or an InvalidInputError naming it and the range.

    Accepts ints, numpy ints and floats with a whole value (``2.0``); never a
    bool, ``inf``, ``nan`` or a string.

    >>> whole_number("step", 3.0, 0, 5)
    3
    >>> whole_number("step", float("inf"), 0, 5)
    Traceback (most recent call last):
    ...
    lecturekit.errors.InvalidInputError: step inf is not a whole number; give 0 to 5
    """
    what = what or f"{name}s"
    ok = not isinstance(value, (bool, np.bool_))
    if ok and not isinstance(value, (numbers.Integral, np.integer)):
        try:
            ok = isinstance(value, (numbers.Real, np.floating)) and math.isfinite(value) and \
                float(value).is_integer()
        except (TypeError, ValueError, OverflowError):
            ok = False
    if not ok:
        raise InvalidInputError(f"{name} {shown(value)} is not a whole number; give {low} to {high}")
    number = int(value)
    if not low <= number <= high:
        raise InvalidInputError(
            f"{name} {shown(value)} is out of range: {what} run from {low} to {high}")
    return number


class MessageArea:
    """A widget's error area (class ``lk-error``) and the one way its actions and callbacks run.

    Attributes
    ----------
    html : ipywidgets.HTML
        The area; ``''`` when there is nothing to say.
    message : str
        Its text ('' when there is none).
    last_error : Exception or None
        The exception of the last failed action (None after a good one).
    raise_errors : bool
        Actions called from code raise their error too (callbacks never do).

    Examples
    --------
    >>> area = MessageArea()
    >>> def half(x):
    ...     if x % 2:
    ...         raise InvalidInputError(f"{x} is odd")
    ...     return x // 2
    >>> area.run(half, 3), area.message
    (None, '3 is odd')
    >>> area.run(half, 4), area.message
    (2, '')
    >>> area.callback(lambda: 1 / 0)(), area.message.split(" (")[0]
    (None, 'unexpected error: ZeroDivisionError: division by zero')
    """

    def __init__(self, html_widget: widgets.HTML | None = None) -> None:
        self.html = html_widget if html_widget is not None else widgets.HTML("")
        self.html.add_class("lk-error")
        self.message = ""
        self.last_error: BaseException | None = None
        self.raise_errors = RAISE_ERRORS
        self._depth = 0

    def show(self, exc) -> None:
        """Show ``exc`` (an exception or a string) in the area."""
        self.message = error_text(exc)
        if isinstance(exc, BaseException):
            self.last_error = exc
        self.html.value = error_html(self.message)

    def clear(self) -> None:
        self.last_error = None
        if self.message or self.html.value:
            self.message = ""
            self.html.value = ""

    def run(self, fn: Callable, *args, **kwargs):
        """Run the action ``fn``: its result, or None after an error (shown; raised if ``raise_errors``)."""
        return self._call(fn, args, kwargs, control=False)

    def callback(self, fn: Callable) -> Callable:
        """``fn`` as a control callback: errors are shown, never raised."""
        @functools.wraps(fn)
        def wrapper(*args, **kwargs):
            return self._call(fn, args, kwargs, control=True)

        return wrapper

    def _call(self, fn, args, kwargs, control: bool):
        if self._depth:  # inside another action: the outermost one reports the error
            return fn(*args, **kwargs)
        self._depth = 1
        try:
            out = fn(*args, **kwargs)
        except Exception as exc:
            self._depth = 0
            self.show(exc)
            if self.raise_errors and not control:
                raise
            return None
        finally:
            self._depth = 0
        self.clear()
        return out


class HasMessages:
    """``raise_errors``, ``last_error`` and ``error_message`` of a widget with ``self.messages``."""

    messages: MessageArea

    @property
    def raise_errors(self) -> bool:
        """True: an action called from code raises its lecturekit error (and shows it)."""
        return self.messages.raise_errors

    @raise_errors.setter
    def raise_errors(self, value: bool) -> None:
        from lecturekit._validate import boolean

        self.messages.raise_errors = boolean("raise_errors", value)

    @property
    def last_error(self) -> BaseException | None:
        """The exception of the last failed action (None after a good one)."""
        return self.messages.last_error

    @property
    def error_message(self) -> str:
        """The message in the error area ('' when there is none)."""
        return self.messages.message


def set_quietly(owner, widget, value, name: str = "value") -> None:
    """Set ``widget.<name>`` without ``owner``'s observers taking it as the student's
    change: they return early while ``owner._quiet`` is True (how a widget puts a
    control back after a bad value, or shows the value in use)."""
    if getattr(widget, name) == value:
        return
    owner._quiet = True
    try:
        setattr(widget, name, value)
    finally:
        owner._quiet = False


def part(kind, *css: str, **kwargs):
    """A widget of ``kind`` (e.g. ``widgets.HTML``) carrying the CSS classes ``css``."""
    w = kind(**kwargs)
    for c in css:
        w.add_class(c)
    return w


def _button(label: str, css: str, tooltip: str = "") -> widgets.Button:
    b = widgets.Button(description=label, tooltip=tooltip or label,
                       layout=widgets.Layout(width="auto", min_width="64px"))
    b.add_class(css)
    return b


class StepControls(HasMessages, widgets.VBox):
    """Buttons, slider, play and messages for stepping ``0..n_steps``.

    Parameters
    ----------
    n_steps : int
        The last step (steps are ``0..n_steps``).
    on_step : callable
        Called with the new step whenever it changes.
    jumps : mapping, optional
        ``{button label: kinds}``: a button per entry that jumps to the next
        step for which ``find_next(step, kinds)`` returns a step.
    find_next : callable, optional
        ``find_next(step, kinds) -> step or None`` (e.g. :meth:`Trace.find_next`).
    step : int
        The first step shown.
    interval : int
        Milliseconds per step when playing.

    Attributes
    ----------
    messages : MessageArea
        The error area (``error`` is its HTML widget) and the rule every
        action and callback of the stepper runs by (see the module's notes).

    Examples
    --------
    >>> seen = []
    >>> c = StepControls(3, seen.append)
    >>> c.next_button.click(); c.next_button.click(); c.prev_button.click()
    >>> c.step, seen
    (1, [1, 2, 1])
    >>> c.go(7)
    >>> c.step, c.error_message
    (1, 'step 7 is out of range: steps run from 0 to 3')
    >>> c.go(float("inf")); c.error_message
    'step inf is not a whole number; give 0 to 3'
    """

    def __init__(self, n_steps: int, on_step: Callable[[int], None], *,
                 jumps: Mapping[str, Sequence[str] | str] | None = None,
                 find_next: Callable | None = None, step: int = 0,
                 interval: int = 700) -> None:
        from lecturekit._validate import function, integer

        n_steps = integer("n_steps", n_steps, "give the last step, a whole number >= 0", minimum=0)
        interval = integer("interval", interval, "give milliseconds per step, e.g. 700", minimum=1)
        function("on_step", on_step, "pass a function of the step")
        if find_next is not None:
            function("find_next", find_next, "pass find_next(step, kinds) or None")
        self._on_step = on_step
        self._find_next = find_next
        self._quiet = False
        self.limit: int | None = None  # the last step that may be shown (predict mode)
        self._limit_reason = ""
        self.messages = MessageArea()
        cb = self.messages.callback
        self.first_button = _button("⇤ first", "lk-first", "back to step 0")
        self.prev_button = _button("◀ prev", "lk-prev", "one step back")
        self.next_button = _button("next ▶", "lk-next", "one step forward")
        self.last_button = _button("last ⇥", "lk-last", "to the last step")
        self.slider = widgets.IntSlider(value=0, min=0, max=n_steps, step=1,
                                        description="step", continuous_update=True,
                                        layout=widgets.Layout(width="300px"))
        self.slider.add_class("lk-step-slider")
        self.play = widgets.Play(value=0, min=0, max=n_steps, step=1,
                                 interval=interval, description="play",
                                 show_repeat=False)
        self.play.add_class("lk-play")
        self.speed = widgets.IntSlider(value=min(max(interval, 100), 2000), min=100, max=2000,
                                       step=100, description="ms/step", continuous_update=False,
                                       layout=widgets.Layout(width="240px"))
        self.speed.add_class("lk-speed")
        self._links = [widgets.link((self.play, "value"), (self.slider, "value")),
                       widgets.link((self.speed, "value"), (self.play, "interval"))]
        self.jump_buttons: dict[str, widgets.Button] = {}
        self._jump_kinds: dict[str, tuple] = {}
        self._make_jumps(jumps)
        self.error = self.messages.html
        self.notice = widgets.HTML("")
        self.notice.add_class("lk-notice")

        self.first_button.on_click(cb(lambda _b: self.first()))
        self.prev_button.on_click(cb(lambda _b: self.prev()))
        self.next_button.on_click(cb(lambda _b: self.next()))
        self.last_button.on_click(cb(lambda _b: self.last()))
        self.slider.observe(cb(self._slider_moved), names="value")

        self._row1 = row1 = widgets.HBox([self.first_button, self.prev_button, self.next_button,
                                          self.last_button, *self.jump_buttons.values()],
                                         layout=widgets.Layout(flex_flow="row wrap"))
        self._row2 = row2 = widgets.HBox([self.slider, self.play, self.speed],
                                         layout=widgets.Layout(flex_flow="row wrap",
                                                               align_items="center"))
        super().__init__([row1, row2, self.notice, self.error])
        self.add_class("lk-step-controls")
        self._sync()
        if step:
            step = whole_number("step", step, 0, n_steps)
            self.go(step)

    def _make_jumps(self, jumps) -> None:
        if jumps is not None and not isinstance(jumps, Mapping):
            raise InvalidInputError(
                f"jumps must be a dict {{button label: event kinds}}, got {shown(jumps)}")
        made: dict[str, widgets.Button] = {}
        kinds_of: dict[str, tuple] = {}
        for label, kinds in (jumps or {}).items():
            kinds = (kinds,) if isinstance(kinds, str) else tuple(kinds)
            if not isinstance(label, str) or not all(isinstance(k, str) for k in kinds):
                raise InvalidInputError(
                    f"jumps must map a button label to event kinds (strings), got "
                    f"{shown(label)}: {shown(kinds)}")
            b = _button(label, "lk-jump", f"jump to the next step with: {', '.join(kinds)}")
            for k in kinds:
                b.add_class(f"lk-jump-{k}")
            b.on_click(self.messages.callback(functools.partial(self._jump_clicked, label)))
            made[label] = b
            kinds_of[label] = kinds
        self.jump_buttons.clear()
        self._jump_kinds.clear()
        self.jump_buttons.update(made)
        self._jump_kinds.update(kinds_of)

    def set_jumps(self, jumps: Mapping | None, find_next: Callable | None) -> None:
        """Replace the jump buttons (a new problem may offer other event kinds)."""
        self.run(self._set_jumps, jumps, find_next)

    def _set_jumps(self, jumps, find_next) -> None:
        if find_next is not None and not callable(find_next):
            raise InvalidInputError(f"find_next must be a function or None, got {shown(find_next)}")
        if jumps is not None and not isinstance(jumps, Mapping):
            raise InvalidInputError(
                f"jumps must be a dict {{button label: event kinds}}, got {shown(jumps)}")
        self._find_next = find_next
        if list(jumps or {}) == list(self._jump_kinds) and all(
                self._jump_kinds[k] == ((v,) if isinstance(v, str) else tuple(v))
                for k, v in (jumps or {}).items()):
            return
        self._make_jumps(jumps)
        for b in self.jump_buttons.values():  # hidden while a limit holds
            b.layout.display = "none" if self.limit is not None else None
        self._row1.children = [self.first_button, self.prev_button, self.next_button,
                               self.last_button, *self.jump_buttons.values()]
        self._sync()

    # ---------------------------------------------------------------- state
    @property
    def step(self) -> int:
        return int(self.slider.value)

    @property
    def n_steps(self) -> int:
        return int(self.slider.max)

    def set_n_steps(self, n_steps: int, step: int = 0) -> None:
        """A new problem: steps now run ``0..n_steps``; show ``step`` (calls ``on_step``)."""
        self.run(self._set_n_steps, n_steps, step)

    def _set_n_steps(self, n_steps, step) -> None:
        from lecturekit._validate import integer

        n_steps = integer("n_steps", n_steps, "give the last step, a whole number >= 0", minimum=0)
        step = whole_number("step", step, 0, n_steps)
        self._quiet = True
        try:
            self.play.playing = False
            if n_steps >= self.slider.max:
                self.slider.max = self.play.max = n_steps
                self.slider.value = step
            else:
                self.slider.value = step
                self.slider.max = self.play.max = n_steps
            self.play.value = step
        finally:
            self._quiet = False
        # dragging the slider over a long run would queue hundreds of renders
        self.slider.continuous_update = n_steps <= 300
        self.notice.value = ""
        self._sync()
        self._on_step(step)

    def _sync(self) -> None:
        k, n = self.step, self.top
        self.first_button.disabled = self.prev_button.disabled = k <= 0
        self.next_button.disabled = self.last_button.disabled = k >= n
        for b in self.jump_buttons.values():
            b.disabled = k >= n

    @property
    def top(self) -> int:
        """The last step that may be shown now: :attr:`limit`, or the last step."""
        return self.n_steps if self.limit is None else min(self.limit, self.n_steps)

    def set_limit(self, limit: int | None, reason: str = "") -> None:
        """Allow steps ``0..limit`` only (None: every step), e.g. in predict mode.

        Going further shows ``reason`` (``{step}`` is filled in) in the error
        area; the slider, the play button, the speed and the jump buttons are
        hidden while a limit holds.
        """
        from lecturekit._validate import integer

        self._limit_reason = reason
        self.limit = None if limit is None else integer(
            "limit", limit, "give the last step that may be shown, or None", minimum=0)
        hidden = "none" if limit is not None else None
        for w in (self._row2, *self.jump_buttons.values()):  # the slider shows how many steps
            w.layout.display = hidden
        self.play.playing = False
        self._sync()

    def _check_limit(self, step: int) -> None:
        if self.limit is not None and step > self.limit:
            raise InvalidInputError(
                (self._limit_reason or "step {step} is not shown yet").format(step=step))

    # ---------------------------------------------------------------- moving
    def go(self, step) -> None:
        """Show ``step``; a bad step shows its message in the error area."""
        self.run(self._go, step)

    def _go(self, step) -> None:
        step = whole_number("step", step, 0, self.n_steps)
        self._check_limit(step)
        self.notice.value = ""
        if step == self.step:
            return
        self.slider.value = step  # -> _slider_moved -> on_step (which puts it back if that fails)

    def next(self) -> None:
        """One step forward (nothing at the last step; at the :attr:`limit`, its message)."""
        self.run(lambda: self._go(self.step + 1) if self.step < self.n_steps else None)

    def prev(self) -> None:
        """One step back (nothing at step 0)."""
        self.run(lambda: self._go(self.step - 1) if self.step > 0 else None)

    def first(self) -> None:
        self.go(0)

    def last(self) -> None:
        """The last step (with a :attr:`limit`: the limit)."""
        self.go(self.top)

    def jump(self, label: str) -> int | None:
        """Press the jump button ``label``: go to the next step with its event kinds."""
        return self.run(self._jump, label)

    def _jump(self, label):
        if not isinstance(label, str) or label not in self._jump_kinds:
            there = ", ".join(map(repr, self._jump_kinds)) or "none"
            raise InvalidInputError(f"no jump button {shown(label)}; there are {there}")
        kinds = self._jump_kinds[label]
        target = self._find_next(self.step, kinds) if self._find_next else None
        if target is None:
            words = " or ".join(kinds)
            self.notice.value = notice_html(f"no further {words} after step {self.step}")
            return None
        self._go(target)
        self.notice.value = notice_html(f"jumped to step {target}: the next {' or '.join(kinds)}")
        return target

    def _jump_clicked(self, label, _button) -> None:
        self._jump(label)

    def _slider_moved(self, change) -> None:
        self._sync()
        if self._quiet:
            return
        try:
            self._check_limit(int(change["new"]))
            self._on_step(int(change["new"]))
        except BaseException:
            # the step could not be drawn (or may not be shown yet): back to the one shown
            set_quietly(self, self.slider, change["old"])
            self._sync()
            raise

    # ---------------------------------------------------------------- errors
    def run(self, fn: Callable, *args, **kwargs):
        """Run the action ``fn`` through :attr:`messages` (see :meth:`MessageArea.run`).

        A lecturekit error (or any other) shows its message instead of a
        traceback and the result is None; the error area is cleared when
        ``fn`` succeeds.  With ``raise_errors`` the error is raised as well.
        """
        return self.messages.run(fn, *args, **kwargs)

    def callback(self, fn: Callable) -> Callable:
        """``fn`` wrapped for a control (a button, a slider): errors shown, never raised."""
        return self.messages.callback(fn)

    guard = callback

    def show_error(self, exc) -> None:
        """Show the message of ``exc`` (an exception or a string) in the error area."""
        self.messages.show(exc)

    def clear_error(self) -> None:
        self.messages.clear()


class StepperBase(HasMessages, widgets.VBox):
    """A VBox with :class:`StepControls`: ``.step``, ``go``, ``next``, ``prev``, ``first``, ``last``.

    Subclasses build ``self.controls`` and implement ``_render(step)``.  Bad
    input follows the module's rule: ``go(k)`` with a bad ``k`` shows
    ``step ... is out of range`` (or ``... is not a whole number``) and stays
    on the step it showed; ``raise_errors = True`` makes it raise too.
    """

    controls: StepControls

    @property
    def messages(self) -> MessageArea:
        return self.controls.messages

    @property
    def step(self) -> int:
        """The step shown now."""
        return self.controls.step

    @property
    def n_steps(self) -> int:
        """The last step."""
        return self.controls.n_steps

    @property
    def next_button(self):
        return self.controls.next_button

    @property
    def prev_button(self):
        return self.controls.prev_button

    @property
    def first_button(self):
        return self.controls.first_button

    @property
    def last_button(self):
        return self.controls.last_button

    def go(self, step: int) -> None:
        """Show ``step`` (``0..n_steps``); a bad step shows a message in the error area."""
        self.controls.go(step)

    def next(self) -> None:
        """One step forward (nothing at the last step)."""
        self.controls.next()

    def prev(self) -> None:
        """One step back (nothing at step 0)."""
        self.controls.prev()

    def first(self) -> None:
        self.controls.first()

    def last(self) -> None:
        self.controls.last()

    def _step_arg(self, k, name: str = "step") -> int:
        """``k`` as a step of this widget (``0..n_steps``), for the queries ``..._at(k)``."""
        return whole_number(name, k, 0, self.n_steps)

    def _render(self, step: int) -> None:  # pragma: no cover - abstract
        raise NotImplementedError
