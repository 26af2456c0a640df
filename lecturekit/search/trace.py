"""The step recorder: what a search did, as small events that replay.

A search given ``trace=True`` records one small tuple per thing it does:

=========  ==================================================================
kind       meaning
=========  ==================================================================
push       a node enters OPEN for the first time (g, h, parent)
update     a node already in OPEN gets a smaller g through a new parent
reopen     a node already expanded (CLOSED) gets a smaller g and goes back to OPEN
keep       an edge was looked at but gave no improvement (the lecture's
           "not updated"; for a CLOSED node, "skip")
stale      a heap entry superseded by a cheaper one was popped and skipped
expand     a node is taken from OPEN and expanded (its edges are relaxed next)
done       the search stopped: goal expanded, or OPEN empty
=========  ==================================================================

Nothing is drawn or copied while the search runs, so a trace costs memory in
proportion to its events only.  :meth:`Trace.state_at` replays the events of
the first ``k`` steps into what the algorithm held then: OPEN with g, h, f and
parents in the order the priority queue would pop them, CLOSED in expansion
order, every g and back-pointer, the path to the current node.  Widgets,
tables and exercise checkers read these states; none re-runs a search.

**The recorder.**  A search reports each moment to a recorder, by name, in
the lecture's words (:class:`Recorder`): ``push(v, g, h, parent)``,
``expand(u, moves)``, ``update(v, g, h, parent, g_old)``, ``reopen(...)``,
``skip(u, ...)`` and ``done(goal, cost)``.  The library's loops call them
behind one guard, ``if rec: rec.expand(u, moves)``, and a student's own
search can call the same methods.  A :class:`Trace` is the recorder that
keeps what it is told, as cheaply as it can, and replays it:

- ``expand(u, moves)`` keeps the tuple of moves u is about to look at (the
  move table's own, not a copy); afterwards the search reports only the moves
  that changed something.  Every other move it looked at was a ``keep``, and
  :attr:`Trace.events` writes those in, in the search's order, when the
  events are read.  So a keep costs the search nothing (on a grid most
  moves lead to a node already seen).
- BFS and DFS report a push during an expansion with the node alone; its g
  and depth are its parent's plus the move.

:attr:`Trace.raw` holds the records as made (:mod:`lecturekit.search.records`
says how they are read).  A ten-line search of one's own records the same way::

    from collections import deque
    from lecturekit.search import Trace

    def my_bfs(graph, start, goal, rec):
        frontier, parent = deque([start]), {start: None}
        rec.push(start)
        while frontier:
            u = frontier.popleft()
            rec.expand(u)
            if u == goal:
                return rec.done(u)
            for v, _ in graph.neighbors(u):
                if v not in parent:
                    parent[v] = u
                    frontier.append(v)
                    rec.push(v, parent=u)
        rec.done(None)

    rec = Trace("bfs")
    my_bfs(graph, "A", "F", rec)
    rec.state_at(2).open        # what OPEN held after the second expansion

A *step* is one expansion with everything it caused; step 0 is the start
before anything was expanded.

**Reading a large trace.**  The records are read as they are: the step
boundaries (:attr:`Trace.bounds`) and the number of events are counted from
them in one pass, and :attr:`Trace.events` is a sequence that decodes a step
when one of its events is read.  Replaying step ``k`` starts from the nearest
checkpoint (:mod:`lecturekit.search.replay`): ``state_at(k)``,
``step_events(k)`` and ``sentence(k)`` cost O(K + state size) wherever ``k``
lies, and reading the steps in order costs each step's events only.  A
stepper moves with a cursor, :meth:`Trace.replay`::

    cursor = trace.replay()
    state = cursor.goto(10)      # replays steps 0..10 (from a checkpoint)
    state = cursor.next()        # step 11: one step replayed
    state = cursor.prev()        # step 10 again: from the nearest checkpoint
"""

from __future__ import annotations

from bisect import bisect_right
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, NamedTuple

from lecturekit._format import number as num
from lecturekit._validate import function, integer, shown
from lecturekit.errors import InvalidInputError
from lecturekit.search.algorithms import Algorithm
from lecturekit.search.records import (
    Event,
    Held,
    Nodes,
    Step,
    apply,
    decode_step,
    index,
    nbytes,
)
from lecturekit.search.replay import Checkpoints, Events, Replay, Sources

__all__ = ["Recorder", "Event", "Trace", "SearchState", "OpenEntry", "Replay"]

_STEPS_KEPT = 32  # decoded steps kept at hand (a stepper goes back and forth among a few)


class OpenEntry(NamedTuple):
    node: Any
    g: float
    h: float | None
    f: float | None
    parent: Any


@dataclass
class SearchState:
    """What the algorithm held after step ``step`` (see :meth:`Trace.state_at`)."""

    step: int
    current: Any
    open: list[OpenEntry]
    closed: list[Any]
    g: dict
    parent: dict
    depth: dict
    events: list[Event]
    done: bool = False
    found: bool = False
    reopened: list = field(default_factory=list)

    @property
    def path(self) -> list:
        """The path from the start to the current node along the back-pointers."""
        if self.current is None:
            return []
        out = [self.current]
        seen = {self.current}
        while self.parent.get(out[-1]) is not None:
            nxt = self.parent[out[-1]]
            if nxt in seen:  # cannot happen in a correct trace; never loop forever
                break
            seen.add(nxt)
            out.append(nxt)
        return out[::-1]

    @property
    def open_nodes(self) -> list:
        return [e.node for e in self.open]


def _algorithm(name) -> Algorithm:
    try:
        return Algorithm(name)
    except ValueError:
        names = ", ".join(repr(a.value) for a in Algorithm)
        raise InvalidInputError(
            f"algorithm must be the search's name, got {shown(name)}; pass one of {names}"
        ) from None


class Recorder:
    """The moments of a search, named once.  Every method here does nothing.

    A search calls them as things happen; a recorder keeps what it wants of
    them (:class:`Trace` keeps everything, for replay).  Nodes are whatever the
    search works with; ``g`` is the cost from the start, ``h`` the heuristic.
    """

    def push(self, v, g=0.0, h=None, parent=None) -> None:
        """``v`` is put on OPEN (the frontier) for the first time, reached from ``parent``."""

    def expand(self, u, moves=()) -> None:
        """``u`` is taken off OPEN and expanded.  ``moves``: the ``(d, cost)`` moves
        (to ``u + d``) it is about to look at, when the search reads a move table."""

    def update(self, v, g, h, parent, g_old) -> None:
        """``v``, still on OPEN, gets a smaller g through ``parent``."""

    def reopen(self, v, g, h, parent, g_old) -> None:
        """``v``, already expanded (CLOSED), gets a smaller g and goes back on OPEN."""

    def skip(self, u, g_entry=None, g_now=None) -> None:
        """An old entry of ``u`` came off OPEN (``u`` was pushed again since, or expanded)."""

    def done(self, goal=None, cost=None) -> None:
        """The search stopped: ``goal`` expanded (``None``: OPEN ran empty)."""

    def watch(self, **containers) -> None:
        """Called once with the search's own containers (g, parent, ...); a test
        recorder may compare them with the replay."""

    def __bool__(self) -> bool:  # a recorder is there, even before it holds anything:
        return True  # the searches' guard is ``if rec:``


class Trace(Recorder):
    """The events one search recorded, and their replay.

    Parameters
    ----------
    algorithm : str
        ``"bfs"``, ``"dfs"``, ``"dijkstra"``, ``"astar"`` (and ``"wavefront"``).
    decode : callable
        Turns the search's internal node index into the node (a grid's flat
        index into ``(row, col)``); events are decoded only when read.

    Attributes
    ----------
    checkpoint_every : int or None
        K, the events between two checkpoints of the replay; None (the
        default) chooses it from the state's size (:mod:`lecturekit.search.replay`).
    """

    def __init__(self, algorithm: str, decode: Callable[[Any], Any] = lambda n: n,
                 label: Callable[[Any], str] = str, start=None, goal=None) -> None:
        self.algorithm = _algorithm(algorithm)
        function("decode", decode, "pass a function from the search's numbers to nodes")
        function("label", label, "pass a function that writes a node, e.g. str")
        self._decode = decode
        self.label = label
        self.start = start
        self.goal = goal
        self.raw: list = []
        self._bare = not self.algorithm.informed  # BFS, DFS: pushes need no costs
        self._listing = False  # an expansion that listed its moves is under way
        self._every: int | None = None
        self._indexed = -1  # len(raw) when the index below was made
        self._bounds = self._starts = None
        self._n_events = self._n_bare = 0
        self._checkpoints: Checkpoints | None = None
        self._reader: Held | None = None  # the replay that decodes steps as they are read
        self._steps: OrderedDict = OrderedDict()  # step -> Step, the last few decoded
        self._nodes = Nodes(decode)  # numbers decoded into nodes, once each

    # ---------------------------------------------------------------- recording
    def _record(self, record) -> None:
        """Keep one record (a test recorder may also copy the search's state here)."""
        self.raw.append(record)

    def push(self, v, g=0.0, h=None, parent=None) -> None:
        if self._listing and self._bare:  # BFS/DFS, during an expansion: the node says it all
            self._record(v)
        else:
            self._record(("push", v, g, h, parent, None))

    def expand(self, u, moves=()) -> None:
        self._listing = bool(moves)
        self._record(("expand", u, moves))

    def update(self, v, g, h, parent, g_old) -> None:
        self._record(("update", v, g, h, parent, g_old))

    def reopen(self, v, g, h, parent, g_old) -> None:
        self._record(("reopen", v, g, h, parent, g_old))

    def skip(self, u, g_entry=None, g_now=None) -> None:
        self._listing = False
        self._record(("stale", u, g_entry, None, None, g_now))

    def done(self, goal=None, cost=None) -> None:
        self._listing = False
        self._record(("done", goal, cost, None, None, None))

    # ---------------------------------------------------------------- the index
    def _sync(self) -> None:
        """Count the events and find the step boundaries, if records came since."""
        if self._indexed == len(self.raw):
            return
        self._bounds, self._starts, self._n_events, self._n_bare = index(self.raw, not self._bare)
        self._indexed = len(self.raw)
        self._steps.clear()
        self._reader = None
        if self._checkpoints is None:
            self._checkpoints = Checkpoints(self, self._every)
        else:
            self._checkpoints.reset()

    @property
    def checkpoint_every(self) -> int | None:
        return self._every

    @checkpoint_every.setter
    def checkpoint_every(self, k) -> None:
        if k is not None:
            k = integer("checkpoint_every", k, "pass the events between two checkpoints, "
                        "e.g. 1000, or None to let the trace choose", minimum=1)
        self._every = k
        if self._checkpoints is not None:
            self._checkpoints.every = k
            self._checkpoints.reset()
            self._reader = None

    # (what Checkpoints, Replay and Events ask of a trace)
    def _boundaries(self):
        return self._bounds

    def _count(self) -> int:
        self._sync()
        return self._n_events

    def _blank(self) -> Held:
        return Held()

    def _bytes_per_event(self) -> float:
        size = nbytes(len(self.raw), len(self._bounds) - 2, self._n_bare)
        return max(size / max(self._n_events, 1), 1.0)

    def _apply_to(self, held: Held, k: int) -> None:
        apply(held, self.raw, self._starts[held.at], self._starts[k], self._nodes,
              not self._bare)
        held.at = k

    def _replay_key(self):
        self._sync()
        return self._checkpoints.version

    def _decoded(self, held: Held) -> Step:
        """Decode the step ``held`` is at (replaying it); keep it at hand."""
        k = held.at
        step = decode_step(held, self.raw, self._starts[k], self._starts[k + 1], self._nodes,
                           not self._bare)
        held.at = k + 1
        self._checkpoints.passed(held)
        self._steps[k] = step
        if len(self._steps) > _STEPS_KEPT:
            self._steps.popitem(last=False)
        return step

    def _step(self, k: int) -> Step:
        """Step ``k`` decoded (from the steps at hand, or replayed to)."""
        self._sync()
        step = self._steps.get(k)
        if step is not None:
            self._steps.move_to_end(k)
            return step
        self._reader = held = self._checkpoints.seek(self._reader, k)
        return self._decoded(held)

    def _walk(self, first: int, stop: int):
        """Steps ``first .. stop - 1`` decoded in turn, by a replay of their own."""
        self._sync()
        checkpoints = self._checkpoints
        held = checkpoints.seek(None, first)
        for k in range(first, stop):
            step = decode_step(held, self.raw, self._starts[k], self._starts[k + 1],
                               self._nodes, not self._bare)
            held.at = k + 1
            checkpoints.passed(held)
            yield step

    def _events_between(self, start: int, stop: int) -> list[Event]:
        b = self._bounds
        first = bisect_right(b, start) - 1
        last = bisect_right(b, stop - 1) - 1
        out: list[Event] = []
        for step in self._walk(first, last + 1):
            out += step.events
        return out[start - b[first]:stop - b[first]]

    def _replay_to(self, held: Held | None, k: int):
        """``(state after step k, the replay left just after it)``."""
        self._sync()
        step = self._steps.get(k)
        if step is None:
            held = self._checkpoints.seek(held, k)
            step = self._decoded(held)
        else:
            held = self._checkpoints.seek(held, k + 1)
        return self._state_of(held, k, step.events), held

    # ---------------------------------------------------------------- reading
    @property
    def events(self) -> Events:
        """Every event, nodes as the space names them, keeps written in: a sequence
        (``len``, ``[i]``, slices, iteration) that decodes a step when it is read."""
        return Events(self)

    @property
    def _source(self) -> Sources:
        """For each event, the raw record it came from (a keep: the record before it)."""
        return Sources(self)

    def __len__(self) -> int:
        """The number of events (keeps included)."""
        return self._count()

    @property
    def bounds(self):
        """Event index where each step starts; step k is ``events[b[k]:b[k+1]]``
        (a sequence of ints, counted from the records without decoding them)."""
        self._sync()
        return self._bounds

    @property
    def n_steps(self) -> int:
        """Number of steps after the start (one per expansion)."""
        return len(self.bounds) - 2

    def step_events(self, step: int) -> list[Event]:
        """The events of step ``step`` (0 to :attr:`n_steps`)."""
        step = self._check_step(step)
        return list(self._step(step).events)

    def _check_step(self, step: int) -> int:
        """``step`` as an int if it is a step of this trace (numpy integers too), else raise."""
        n = self.n_steps
        step = integer("step", step, f"pass a whole number from 0 to {n}")
        if not 0 <= step <= n:
            raise InvalidInputError(
                f"step {step!r} is out of range; this trace has steps 0 to {n}"
            )
        return step

    def find_next(self, step: int, kinds) -> int | None:
        """The first step after ``step`` holding an event of one of ``kinds``
        (an event kind such as ``"update"``, or a list of them); None if none does."""
        step = self._check_step(step)
        fix = "pass an event kind such as 'update', or a list of kinds such as ['push', 'update']"
        if isinstance(kinds, str):
            kinds = {kinds}
        else:
            try:
                kinds = set(kinds)
            except TypeError:
                raise InvalidInputError(f"kinds must be an event kind or a list of them, "
                                        f"got {shown(kinds)}; {fix}") from None
            if not kinds or not all(isinstance(k, str) for k in kinds):
                raise InvalidInputError(f"kinds must be an event kind or a list of them, "
                                        f"got {shown(kinds)}; {fix}")
        for s in range(step + 1, self.n_steps + 1):
            if self._has_kind(s, kinds):
                return s
        return None

    def _has_kind(self, s: int, kinds: set) -> bool:
        """Whether step ``s`` holds an event of one of ``kinds``, read off its records:
        each record is one event of its own kind (a bare node: a push), and the
        events a step has beyond its records are its keeps."""
        b, starts, raw = self._bounds, self._starts, self.raw
        if "keep" in kinds and b[s + 1] - b[s] > starts[s + 1] - starts[s]:
            return True
        for i in range(starts[s], starts[s + 1]):
            rec = raw[i]
            if (rec[0] if rec.__class__ is tuple else "push") in kinds:
                return True
        return False

    # ---------------------------------------------------------------- replay
    def replay(self) -> Replay:
        """A cursor for stepping through this trace: ``goto(k)``, ``next()``, ``prev()``
        (see :class:`~lecturekit.search.replay.Replay`)."""
        return Replay(self)

    def state_at(self, step: int) -> SearchState:
        """The state the search held after steps ``0..step``, replayed from the
        nearest checkpoint (O(K + state size), wherever the step lies)."""
        step = self._check_step(step)
        state, self._reader = self._replay_to(self._reader, step)
        return state

    def _state_of(self, held: Held, step: int, events: list[Event]) -> SearchState:
        """A :class:`SearchState` of ``held`` (just after ``step``), with copies of its values."""
        if self.algorithm.informed:
            order = sorted(held.open.items(),
                           key=lambda kv: (kv[1][0] + kv[1][1], -kv[1][0], kv[1][3]))
            entries = [OpenEntry(n, gg, hh, gg + hh, p) for n, (gg, hh, p, _) in order]
        else:
            order = sorted(held.open.items(), key=lambda kv: kv[1][3],
                           reverse=self.algorithm == Algorithm.DFS)
            entries = [OpenEntry(n, gg, None, None, p) for n, (gg, hh, p, _) in order]
        return SearchState(
            step=step, current=held.current, open=entries, closed=list(held.closed),
            g=held.g.copy(), parent=held.parent.copy(), depth=held.depth.copy(),
            events=list(events), done=held.done, found=held.found,
            reopened=list(held.reopened),
        )

    def states(self):
        """Every state, from step 0 to the last."""
        cursor = self.replay()
        for k in range(self.n_steps + 1):
            yield cursor.goto(k)

    # ---------------------------------------------------------------- words
    def describe(self, ev: Event, closed=frozenset()) -> str:
        """One event in words, as the lecture would say it.

        ``closed``: the nodes closed at that moment (it tells "closed, skip" from
        "not updated").
        """
        if not isinstance(ev, Event):
            raise InvalidInputError(
                f"describe needs an Event (one of trace.events), got {shown(ev)}; "
                "pass e.g. trace.events[0]"
            )
        if isinstance(closed, (str, bytes)) or not hasattr(closed, "__contains__"):
            raise InvalidInputError(
                f"closed must be a set of nodes, got {shown(closed)}; pass e.g. set(state.closed)"
            )
        L = self.label
        informed = self.algorithm.informed
        f_part = ""
        if self.algorithm == Algorithm.ASTAR and ev.h is not None and ev.g is not None:
            f_part = f" (f = {num(ev.g)} + {num(ev.h)} = {num(ev.g + ev.h)})"
        if ev.kind == "expand":
            if self.algorithm == Algorithm.ASTAR:
                return f"expand {L(ev.node)} (f={num(ev.g + ev.h)})"
            if informed:
                return f"expand {L(ev.node)} (g={num(ev.g)})"
            return f"expand {L(ev.node)}"
        if ev.kind == "push":
            if not informed:
                return f"{L(ev.node)}: add to the frontier via {L(ev.parent)}"
            via = f" via {L(ev.parent)}" if ev.parent is not None else ""
            return f"{L(ev.node)}: g ∞ → {num(ev.g)}{via}{f_part}"
        if ev.kind == "update":
            return f"{L(ev.node)}: g {num(ev.old)} → {num(ev.g)} via {L(ev.parent)}{f_part}"
        if ev.kind == "reopen":
            return (f"{L(ev.node)}: reopened (was closed), g {num(ev.old)} → {num(ev.g)} "
                    f"via {L(ev.parent)}{f_part}")
        if ev.kind == "keep":
            if not informed:
                return f"{L(ev.node)}: already seen, skip"
            if ev.node in closed:
                return f"{L(ev.node)}: closed, skip"
            return (f"{L(ev.node)}: g via {L(ev.parent)} = {num(ev.g)} ≥ {num(ev.old)}, "
                    f"not updated (keeps its back-pointer)")
        if ev.kind == "stale":
            if informed:
                return (f"pop an old entry of {L(ev.node)} (g={num(ev.g)}; now {num(ev.old)}): "
                        "skip it")
            return f"pop {L(ev.node)} again: already expanded, skip"
        if ev.kind == "done":
            if ev.node is None and self.algorithm == Algorithm.WAVEFRONT:
                return "the wave has numbered every cell it can reach"
            if ev.node is None and self.goal is None:
                return "OPEN is empty: every node that can be reached has been expanded"
            if ev.node is None:
                return "OPEN is empty: the goal cannot be reached"
            return f"goal {L(ev.node)} expanded: done, cost {num(ev.g)}"
        return f"{ev.kind} {L(ev.node)}"

    def sentence(self, step: int) -> str:
        """The events of one step as one sentence, e.g. ``"expand C (g=1); D: g ∞ → 4 via C"``.

        A keep of a node that was CLOSED (before this step, or expanded in it)
        reads "closed, skip".  Reading the steps in order costs each step's
        events only.
        """
        step = self._check_step(step)
        if step == 0:
            if self.start is None:
                return "start"
            return f"start: put {self.label(self.start)} on OPEN"
        decoded = self._step(step)
        return "; ".join(self.describe(ev, (ev.node,) if was_closed else ())
                         for ev, was_closed in zip(decoded.events, decoded.closed))
