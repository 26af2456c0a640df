"""Call a student's function safely: under a time limit, with what went wrong in words.

A checker that calls code a student wrote (a heuristic, a segment test, a
whole search function) must come back with feedback whatever that code does:
return garbage, raise, or loop forever.  :func:`call_with_limit` is the one
place that does this::

    from lecturekit.exercises.safety import StudentCodeError, call_with_limit

    try:
        path = call_with_limit(student_search, problem, seconds=2.0)
    except StudentCodeError as err:      # err.kind: "timeout", "exception" or "exit"
        return invalid(exercise, str(err))   # "your function did not return within 2 s ..."

It returns what ``fn(*args, **kwargs)`` returns, or raises
:class:`StudentCodeError` (a :class:`~lecturekit.errors.InvalidInputError`)
that says what happened and where in the student's own code: ``.kind``,
``.exception`` (the original), ``.filename``, ``.line``, ``.source`` (the
line's text) and ``.function`` — from the deepest frame of the traceback
that is not lecturekit's (nor the standard library's or an installed
package's, when the student's own frame is there).

How the time limit works
------------------------
* **The clock starts with the student's code**: at the tracer's first event
  (the call of ``fn``), not when the limit is set up, so a busy machine
  cannot spend the limit on the set-up, and a time-out always stops inside
  the student's code, where it can name the line.
* **A tracer** (:func:`sys.settrace`) is installed for the call and checks the
  clock every :data:`CHECK_EVERY` trace events (function calls and lines).
  Once the deadline has passed it raises an internal exception derived from
  :class:`BaseException`, so a student's ``except Exception:`` cannot swallow
  it, at the line the student's code was running.  This is portable (any
  platform, any thread, a Jupyter kernel's main thread included) and stops
  pure-Python code.  The previous tracer is put back afterwards, so a
  debugger or coverage keeps working after the call (not during it: the
  call's own lines are not seen by them).
* **A watchdog thread** (a daemon, one per call) wakes at the deadline and
  marks it passed.  ``while True: pass`` makes no line events at all (one
  instruction jumping to itself), so the watchdog also switches on opcode
  events (``frame.f_trace_opcodes``) for the frames running inside the call:
  the tracer then sees the next instruction and raises.
* **An alarm** (:func:`signal.setitimer`) backs both up when the call runs on
  the main thread of a POSIX system and nobody else uses ``SIGALRM`` (say
  pytest-timeout): it also interrupts ``time.sleep``, ``input()`` and other
  waits that stop for signals, and fires again every :data:`ALARM_REPEAT` s.
* The kernel stays usable: the tracer and the alarm handler are removed and
  the timer disarmed in ``finally`` blocks, whatever happens, and a time-out
  that arrives as the call returns is ignored.

Limits
------
* A call into C that never returns (``sum(range(10**15))``, a numpy operation
  on a huge array, a blocking C library call) cannot be interrupted: Python
  code only gets control back between bytecodes.  The alarm stops waits that
  check for signals (``time.sleep``); pure C loops run to their end, and the
  call is then reported as a time-out.
* A bare ``except:`` (or ``except BaseException:``) in the student's code can
  catch the time-out.  CPython switches tracing off once a tracer has raised,
  so a loop that catches it and goes on runs until it ends by itself (on the
  main thread the alarm raises again every :data:`ALARM_REPEAT` s); when the
  function finally returns, :func:`call_with_limit` still reports a time-out.
* Only the calling thread is limited: threads the student starts are not.
* Tracing makes Python code run several times slower while the limit is on
  (about 6x for a tight loop); give ``seconds`` with that in mind.  Work a
  checker does *outside* ``call_with_limit`` is not slowed, so run only the
  student's code inside, once for a whole batch of calls rather than once per
  small call (each call starts a watchdog thread, about 0.1 ms).
* A ``KeyboardInterrupt`` (the notebook's stop button) is not turned into
  feedback: it stops the cell as usual.

Examples
--------
>>> def forever():
...     while True:
...         pass
>>> try:
...     call_with_limit(forever, seconds=0.05)
... except StudentCodeError as err:
...     print(err.kind, "-", str(err).split(" (")[0])
timeout - your function did not return within 0.05 s
>>> def h(cell):
...     r, c = cell
...     return 1 / (r - c)
>>> call_with_limit(h, (3, 1))
0.5
>>> try:
...     call_with_limit(h, (2, 2))
... except StudentCodeError as err:
...     print(err.kind, err.exception_name, err.line, err.source)
exception ZeroDivisionError 3 return 1 / (r - c)
"""

from __future__ import annotations

import linecache
import os
import signal
import sys
import sysconfig
import threading
import time
from collections.abc import Callable
from typing import Any

from lecturekit._validate import function as _function
from lecturekit._validate import positive as _positive
from lecturekit.errors import InvalidInputError

__all__ = ["call_with_limit", "StudentCodeError", "DEFAULT_SECONDS", "CHECK_EVERY", "ALARM_REPEAT",
           "GRACE",
           "student_frame", "time_limit"]

#: The time limit checkers use when they are not given one, in seconds.
DEFAULT_SECONDS = 2.0
#: The tracer looks at the clock once every this many trace events (a watchdog
#: thread also tells it when the deadline has passed).
CHECK_EVERY = 500
#: After the deadline the alarm fires again every this many seconds.
ALARM_REPEAT = 0.25
#: A callable the tracer never sees start (a builtin) gets this much longer, at least.
GRACE = 1.0

_LECTUREKIT = os.path.dirname(os.path.dirname(os.path.abspath(__file__))) + os.sep
_LIBRARY_DIRS = tuple(sorted({os.path.abspath(p) + os.sep for key in ("stdlib", "platstdlib",
                                                                       "purelib", "platlib")
                              if (p := sysconfig.get_paths().get(key))}, key=len, reverse=True))
_local = threading.local()


class _OutOfTime(BaseException):
    """Raised inside the student's code at the deadline (a BaseException: ``except Exception`` misses it)."""


class StudentCodeError(InvalidInputError):
    """A student's function did not return a value: it timed out, raised or called exit().

    Attributes
    ----------
    kind : {"timeout", "exception", "exit"}
    seconds : float
        The time limit of the call.
    exception : BaseException or None
        What the student's code raised (None for a time-out).
    exception_name : str
        Its class name ('' for a time-out).
    filename, line, source, function
        Where it happened in the student's code: the deepest frame of the
        traceback that is not lecturekit's (None when there is none, e.g. the
        function was called with the wrong number of arguments).
    """

    def __init__(self, message: str, *, kind: str, seconds: float,
                 exception: BaseException | None = None, filename: str | None = None,
                 line: int | None = None, source: str | None = None,
                 function: str | None = None) -> None:
        super().__init__(message)
        self.kind = kind
        self.seconds = seconds
        self.exception = exception
        self.exception_name = type(exception).__name__ if exception is not None else ""
        self.filename, self.line, self.source, self.function = filename, line, source, function

    @property
    def where(self) -> str:
        """``"line 3 (return 1 / x)"``, or '' when the line is not known."""
        if self.line is None:
            return ""
        text = f"line {self.line}"
        if self.function and self.function != "<module>":
            text += f" of {self.function}"
        return text + (f": {self.source}" if self.source else "")


def _is_lecturekit(filename: str) -> bool:
    return os.path.abspath(filename).startswith(_LECTUREKIT) if filename[:1] not in "<" else False


def _is_library(filename: str) -> bool:
    if filename[:1] == "<":
        return filename.startswith("<frozen ")
    path = os.path.abspath(filename)
    return path.startswith(_LIBRARY_DIRS) or f"{os.sep}site-packages{os.sep}" in path


def student_frame(tb) -> tuple[str, int, str, str] | None:
    """``(filename, line, source, function)`` of the student's frame in a traceback.

    The deepest frame that is neither lecturekit's nor the standard library's
    or an installed package's; failing that, the deepest frame that is not
    lecturekit's; None if every frame is lecturekit's.
    """
    frames = []
    while tb is not None:
        frames.append((tb.tb_frame.f_code.co_filename, tb.tb_lineno, tb.tb_frame.f_code.co_name))
        tb = tb.tb_next
    outside = [f for f in frames if not _is_lecturekit(f[0])]
    own = [f for f in outside if not _is_library(f[0])]
    pick = (own or outside or [None])[-1]
    if pick is None:
        return None
    filename, line, name = pick
    source = linecache.getline(filename, line).strip() if filename else ""
    if len(source) > 100:
        source = source[:96] + " ..."
    return filename, line, source, name


def _exception_text(exc: BaseException) -> str:
    try:
        text = str(exc)
    except Exception:  # a broken __str__ must not hide what happened
        text = ""
    if len(text) > 200:
        text = text[:196] + " ..."
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def _alarm_usable() -> bool:
    if not hasattr(signal, "setitimer") or threading.current_thread() is not threading.main_thread():
        return False
    try:
        if signal.getsignal(signal.SIGALRM) not in (signal.SIG_DFL, None):
            return False  # someone else's alarm (pytest-timeout, an outer limit): leave it alone
        return signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
    except (ValueError, OSError):
        return False


def time_limit(seconds: Any) -> float:
    """``seconds`` as a time limit (``None``: :data:`DEFAULT_SECONDS`), or an error."""
    if seconds is None:
        return float(DEFAULT_SECONDS)
    return _positive("seconds", seconds, "s", "give the time limit in seconds, e.g. seconds=2.0")


def call_with_limit(fn: Callable, *args: Any, seconds: float | None = DEFAULT_SECONDS,
                    **kwargs: Any) -> Any:
    """``fn(*args, **kwargs)``, stopped after ``seconds``; what goes wrong becomes a StudentCodeError.

    Parameters
    ----------
    fn : callable
        The student's function.
    *args, **kwargs
        Passed to ``fn`` (``seconds`` is this function's own keyword).
    seconds : float
        The time limit (> 0); ``None`` means :data:`DEFAULT_SECONDS`.

    Returns
    -------
    What ``fn`` returns.

    Raises
    ------
    StudentCodeError
        ``kind="timeout"``: ``fn`` ran longer than ``seconds`` (also when it
        caught the time-out and returned late); ``kind="exception"``: ``fn``
        raised (``.exception``, ``.line``); ``kind="exit"``: ``fn`` raised
        ``SystemExit`` (called ``exit()``).  A StudentCodeError from a
        ``call_with_limit`` nested inside ``fn`` passes through unchanged.
    InvalidInputError
        ``fn`` is not callable or ``seconds`` is not a number > 0.

    Notes
    -----
    Wrap a whole computation in one call rather than each of many small
    calls: every call starts a watchdog thread (about 0.1 ms).  See the
    module's notes for how the limit works and what it cannot stop (a C call
    that never returns).  A nested call keeps the earlier of the two deadlines.
    """
    _function("fn", fn, "pass the function itself (no brackets)")
    seconds = time_limit(seconds)
    outer = getattr(_local, "deadline", None)
    limit = _Limit(seconds, outer)
    previous_trace = sys.gettrace()
    alarm = _alarm_usable()
    previous_handler = None
    _local.deadline = limit.deadline
    try:
        try:
            limit.start_watchdog(sys._getframe())
            if alarm:
                previous_handler = signal.signal(signal.SIGALRM, limit.on_alarm)
                signal.setitimer(signal.ITIMER_REAL, seconds, ALARM_REPEAT)
            sys.settrace(limit.tracer)
            try:
                value = fn(*args, **kwargs)
            finally:
                limit.stop()
                sys.settrace(previous_trace)
                if alarm:
                    signal.setitimer(signal.ITIMER_REAL, 0)
        finally:
            limit.stop()
            sys.settrace(previous_trace)
            if alarm:
                signal.setitimer(signal.ITIMER_REAL, 0)
                signal.signal(signal.SIGALRM, previous_handler or signal.SIG_DFL)
            _local.deadline = outer
    except _OutOfTime as exc:
        raise _timeout(exc, seconds) from None
    except (StudentCodeError, KeyboardInterrupt):
        raise
    except SystemExit as exc:
        raise _failure(exc, seconds, "exit") from None
    except BaseException as exc:  # Exception, and GeneratorExit and the like from the student
        if limit.expired:  # the time-out surfaced as something else (e.g. while handling it)
            raise _timeout(exc, seconds) from None
        raise _failure(exc, seconds, "exception") from None
    if limit.expired:  # the student's code caught the time-out and returned late
        raise StudentCodeError(
            f"your function did not return within {seconds:g} s (it caught the time-out and went "
            "on); look for a loop that never ends, and do not catch every exception with a bare "
            "except:", kind="timeout", seconds=seconds)
    return value


class _Limit:
    """One call's deadline: the tracer, the watchdog thread and the alarm handler.

    The clock starts when the student's code does: at the tracer's first event
    (the call of ``fn``), not when the limit is set up.  On a busy machine the
    set-up (a thread to start, a signal handler to install) can take longer
    than a short limit, and the student's code must get all of it; a time-out
    then always stops *in* the student's code, where it can name the line.
    Until that first event the deadline is provisional (set-up time plus the
    limit); a callable that is never traced (a builtin such as ``time.sleep``)
    is stopped at the provisional deadline plus the limit again (at least
    :data:`GRACE` s).
    """

    def __init__(self, seconds: float, outer: float | None) -> None:
        self.seconds = seconds
        self.outer = outer
        self.deadline = self._cap(time.monotonic() + seconds)
        # for code the tracer never sees (a builtin): the limit again, and at least GRACE s
        self.grace = self._cap(self.deadline + max(seconds, GRACE))
        self.started = False
        self.active = True
        self.expired = False
        self.thread = threading.get_ident()
        self.base = None
        self.lock = threading.Lock()
        self.stopped = threading.Event()
        self.running = threading.Event()
        self.tracer = self._make_tracer()

    def _cap(self, deadline: float) -> float:
        return deadline if self.outer is None else min(deadline, self.outer)

    def begin(self) -> None:
        """The student's code has started: the limit counts from now."""
        self.deadline = self._cap(time.monotonic() + self.seconds)
        self.started = True
        _local.deadline = self.deadline  # a call_with_limit nested inside keeps the earlier one
        self.running.set()

    def due(self, now: float) -> bool:
        """True once the limit has passed for code that has started (or the grace for code that has not)."""
        return now >= (self.deadline if self.started else self.grace)

    def _make_tracer(self):
        limit = self
        every = CHECK_EVERY
        count = every
        monotonic = time.monotonic
        here = _Limit.on_alarm.__code__.co_filename  # this module

        def tracer(frame, event, arg):
            nonlocal count
            if limit.expired:
                if limit.active:
                    raise _OutOfTime
                return None
            if not limit.started:
                if frame.f_code.co_filename == here:  # the alarm handler and its calls, not the student
                    return None
                limit.begin()
                return tracer
            count -= 1
            if count <= 0:
                count = every
                if limit.active and monotonic() >= limit.deadline:
                    limit.expired = True
                    raise _OutOfTime
            return tracer

        return tracer

    def start_watchdog(self, base) -> None:
        """A daemon thread that wakes the tracer at the deadline, even in a loop with no line events.

        ``while True: pass`` makes no line events (one instruction jumping to
        itself), so at the deadline the watchdog switches on opcode events for
        the frames running inside the call (those above ``base``).
        """
        self.base = base
        if not hasattr(sys, "_current_frames"):
            return
        watchdog = threading.Thread(target=self._watch, name="lecturekit-time-limit", daemon=True)
        watchdog.start()

    def _watch(self) -> None:
        # first the student's code must start (or the grace pass), then the limit must pass;
        # the deadline moves once, when the code starts, so it is read again on every turn
        self.running.wait(max(self.grace - time.monotonic(), 0.0))
        while not self.stopped.is_set():
            now = time.monotonic()
            if self.due(now):
                break
            if self.stopped.wait(max((self.deadline if self.started else self.grace) - now, 0.0)):
                return
        else:
            return
        with self.lock:
            if not self.active:
                return
            self.expired = True
            frame = sys._current_frames().get(self.thread)
            while frame is not None and frame is not self.base:
                try:
                    frame.f_trace_opcodes = True
                    if frame.f_trace is None:
                        frame.f_trace = self.tracer
                except (AttributeError, ValueError):  # not CPython: the clock check still works
                    pass
                frame = frame.f_back

    def on_alarm(self, signum, frame) -> None:
        if self.active and self.due(time.monotonic()):
            self.expired = True
            raise _OutOfTime

    def stop(self) -> None:
        # a plain store first: from here on neither the tracer nor the alarm raises,
        # even if the alarm interrupts what follows
        self.active = False
        self.stopped.set()
        self.running.set()  # (wakes a watchdog still waiting for the start)


def _located(exc: BaseException) -> dict:
    found = student_frame(exc.__traceback__)
    if found is None:
        return {}
    filename, line, source, name = found
    return {"filename": filename, "line": line, "source": source, "function": name}


def _timeout(exc: BaseException, seconds: float) -> StudentCodeError:
    where = _located(exc)
    err = StudentCodeError("", kind="timeout", seconds=seconds, **where)
    at = f" (it was running {err.where})" if err.where else ""
    err.args = (f"your function did not return within {seconds:g} s{at}; look for a loop that "
                "never ends (a missing update, a condition that stays true), or make it faster",)
    return err


def _failure(exc: BaseException, seconds: float, kind: str) -> StudentCodeError:
    where = _located(exc)
    err = StudentCodeError("", kind=kind, seconds=seconds, exception=exc, **where)
    at = f" at {err.where}" if err.where else ""
    if kind == "exit":
        text = (f"your function called exit() or raised SystemExit{at}; return a value instead "
                "(exit would stop the whole notebook)")
    else:
        text = f"your function raised {_exception_text(exc)}{at}"
    err.args = (text,)
    return err

