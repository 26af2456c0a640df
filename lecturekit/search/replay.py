"""Replay at any size: checkpoints, a stepping cursor, and events read on demand.

**Checkpoints.**  A trace's replay of step ``k`` starts from the nearest
checkpoint at or before it -- a copy of what the search held at a step
boundary -- instead of from the start.  Checkpoints are left by a replay as it
first passes each boundary due, so a trace that is never replayed costs
nothing more.  One is due every *K* events, K chosen from the trace's length
and the state's size: ``K = max(256, 1.25 × the checkpoint's bytes / the
trace's bytes per event)`` (``trace.checkpoint_every = K`` fixes it instead).
A checkpoint is lean (the state's values as plain lists, see
:class:`~lecturekit.search.records.Mark`) and the next one is due once the
trace has grown by a bit more than it costs, so all of them together stay
within the trace's own size.  A replay from one costs at most K events and
one rebuild of the state: O(K + state size) wherever ``k`` lies.

**The cursor.**  :class:`Replay` (``trace.replay()``) is what a stepper
holds: ``goto(k)`` returns the state after step ``k``, moving forward by
replaying only the steps in between (``next()`` costs one step and a copy of
the state), backward by starting again from the nearest checkpoint
(``prev()`` costs up to K events).  Each state it returns is the caller's:
later moves do not change it.

**Events on demand.**  :class:`Events` is ``trace.events``: ``len``, ``[i]``,
slices and iteration as for a list, decoding a step when one of its events is
read (a few recently read steps are kept decoded).
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from collections.abc import Sequence

from lecturekit._validate import shown
from lecturekit.errors import InvalidInputError

__all__ = ["Replay", "Checkpoints", "Events", "K_MIN"]

K_MIN = 256  # events: a replay this short takes well under a millisecond
SPACING = 1.25  # the trace grows by this many times a checkpoint's bytes before the next


class Checkpoints:
    """Copies of a replay's state at step boundaries, one every K events.

    ``owner`` (a trace) supplies ``_blank()`` (the state before step 0),
    ``_apply_to(held, k)`` (replay whole steps up to boundary ``k``),
    ``_boundaries()`` (the event index of each boundary) and
    ``_bytes_per_event()`` (what the trace costs).  A state has ``at`` (its
    boundary), ``version`` and ``checkpoint()``; a checkpoint has ``at``,
    ``copy()`` (a new state) and ``nbytes()``.
    """

    def __init__(self, owner, every: int | None = None) -> None:
        self._owner = owner
        self.every = every
        self.version = 0
        self.reset()

    def reset(self) -> None:
        """Forget every checkpoint but the first (the trace changed, or K did)."""
        self.version += 1
        blank = self._owner._blank()
        blank.version = self.version
        self.marks = [blank.checkpoint()]
        self.ats = [0]
        self._due_event = self._due(self.marks[0])

    def _due(self, mark) -> int:
        k = self.every
        if k is None:  # due once the trace has grown by a bit more than this checkpoint costs
            k = max(K_MIN, int(SPACING * mark.nbytes() / self._owner._bytes_per_event()))
        return self._owner._boundaries()[mark.at] + k

    def _due_step(self) -> int | None:
        """The first boundary at which the next checkpoint is due (None: past the end)."""
        bounds = self._owner._boundaries()
        step = bisect_left(bounds, self._due_event, self.ats[-1] + 1)
        return step if step < len(bounds) else None

    def seek(self, held, k: int):
        """``held`` brought forward to boundary ``k``: from where it is, or from a copy
        of the nearest checkpoint before ``k`` if that is nearer (or ``held`` is past ``k``)."""
        j = bisect_right(self.ats, k) - 1
        if held is None or held.version != self.version or not self.ats[j] <= held.at <= k:
            held = self.marks[j].copy()
            held.version = self.version
        self.forward(held, k)
        return held

    def keep_if(self, valid) -> None:
        """Keep only the checkpoints for which ``valid(mark)`` holds (and the first)."""
        self.marks = [self.marks[0]] + [m for m in self.marks[1:] if valid(m)]
        self.ats = [m.at for m in self.marks]
        self._due_event = self._due(self.marks[-1])

    def forward(self, held, k: int) -> None:
        """Replay ``held`` up to boundary ``k``, leaving the checkpoints due on the way."""
        owner = self._owner
        while held.at < k:
            frontier = self.ats[-1]
            if held.at < frontier:  # behind the last checkpoint: nothing is due
                owner._apply_to(held, min(k, frontier))
                continue
            due = self._due_step()
            if due is None or due > k:
                owner._apply_to(held, k)
            else:
                owner._apply_to(held, max(due, held.at))
                if not self.passed(held):  # (cannot happen; never loop on it)
                    owner._apply_to(held, k)

    def passed(self, held) -> bool:
        """Leave a checkpoint at ``held`` if one is due there; True if one was left."""
        if held.version != self.version or held.at <= self.ats[-1]:
            return False
        due = self._due_step()
        if due is None or held.at < due:
            return False
        mark = held.checkpoint()
        self.marks.append(mark)
        self.ats.append(mark.at)
        self._due_event = self._due(mark)
        return True

    def nbytes(self) -> int:
        """About how many bytes all checkpoints hold together."""
        return sum(m.nbytes() for m in self.marks)


class Replay:
    """A cursor over a trace's steps, for a stepper: ``goto(k)`` returns the state at step ``k``.

    Moving forward replays only the steps in between; moving backward starts
    from the nearest checkpoint (see :mod:`lecturekit.search.replay`), so
    every move costs O(K + state size) at most, wherever it lands.  Each
    state returned is the caller's to keep: later moves do not change it.

    >>> from lecturekit import examples
    >>> from lecturekit.search import dijkstra
    >>> cursor = dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True).trace.replay()
    >>> cursor.goto(2).closed, cursor.next().current, cursor.prev().step
    (['A', 'C'], 'B', 2)
    """

    def __init__(self, trace) -> None:
        self.trace = trace
        self.step: int | None = None  # the step of the last state returned
        self._held = None
        self._state = None
        self._state_key = None

    def goto(self, step: int):
        """The state after step ``step`` (0 to ``trace.n_steps``)."""
        tr = self.trace
        step = tr._check_step(step)
        key = (step, tr._replay_key())
        if self._state is not None and key == self._state_key:
            return self._state
        self._state, self._held = tr._replay_to(self._held, step)
        self.step, self._state_key = step, key
        return self._state

    def next(self):
        """The next step's state (the last step stays the last)."""
        return self.goto(0 if self.step is None else min(self.step + 1, self.trace.n_steps))

    def prev(self):
        """The previous step's state (step 0 stays step 0)."""
        return self.goto(0 if self.step is None else max(self.step - 1, 0))

    @property
    def state(self):
        """The last state returned (None before the first move)."""
        return self._state

    def __repr__(self) -> str:
        return f"Replay(at step {self.step} of {self.trace.n_steps}, {self.trace.algorithm})"


def _event_index(i, n: int) -> int:
    """``i`` as an index into ``n`` events (negative counts from the end), or an error naming it."""
    try:
        j = i.__index__()
    except (AttributeError, TypeError):
        raise InvalidInputError(
            f"an event index must be a whole number or a slice, got {shown(i)}; "
            "pass e.g. trace.events[0] or trace.events[2:5]") from None
    if j < 0:
        j += n
    if not 0 <= j < n:
        raise IndexError(f"event index {i} is out of range; this trace has {n} events")
    return j


def _locate(trace, i: int):
    """The decoded step that holds event ``i`` of ``trace``, and the event's place in it."""
    bounds = trace._boundaries()
    k = bisect_right(bounds, i) - 1
    return trace._step(k), i - bounds[k]


class _PerEvent(Sequence):
    """One value for each event of a trace, read off the decoded step that holds it."""

    __slots__ = ("_trace",)

    def __init__(self, trace) -> None:
        self._trace = trace

    def __len__(self) -> int:
        return self._trace._count()

    def _at(self, i):
        step, at = _locate(self._trace, _event_index(i, len(self)))
        return self._of(step, at)


class Events(_PerEvent):
    """A trace's events, decoded a step at a time as they are read.

    ``len``, indexing, slicing (a list) and iteration as for a list; a step
    read recently is kept decoded, so reading a step's events one by one
    decodes it once.
    """

    __slots__ = ()

    @staticmethod
    def _of(step, at: int):
        return step.events[at]

    def __getitem__(self, i):
        if isinstance(i, slice):
            start, stop, stride = i.indices(len(self))
            if stride != 1 or stop - start <= 64:
                return [self[j] for j in range(start, stop, stride)]
            return self._trace._events_between(start, stop)
        return self._at(i)

    def __iter__(self):
        for step in self._trace._walk(0, self._trace.n_steps + 1):
            yield from step.events

    def __reversed__(self):
        return reversed(list(self))

    def __eq__(self, other) -> bool:
        if isinstance(other, (Events, list, tuple)):
            return len(self) == len(other) and all(a == b for a, b in zip(self, other))
        return NotImplemented

    __hash__ = None

    def __repr__(self) -> str:
        return f"<{len(self)} events of a {self._trace.algorithm} trace>"


class Sources(_PerEvent):
    """For each event, the index of the record it came from (a keep: the record before it)."""

    __slots__ = ()

    @staticmethod
    def _of(step, at: int):
        return step.sources[at]

    def __getitem__(self, i):
        if isinstance(i, slice):
            return [self[j] for j in range(*i.indices(len(self)))]
        return self._at(i)
