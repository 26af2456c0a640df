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
  events are first read.  So a keep costs the search nothing (on a grid most
  moves lead to a node already seen).
- BFS and DFS report a push during an expansion with the node alone; its g
  and depth are its parent's plus the move.

:attr:`Trace.raw` holds the records as made.  A ten-line search of one's own
records the same way::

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
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, NamedTuple

from lecturekit._format import number as num
from lecturekit._validate import function, integer, shown
from lecturekit.errors import InvalidInputError
from lecturekit.search.algorithms import Algorithm

__all__ = ["Recorder", "Event", "Trace", "SearchState", "OpenEntry"]

INF = math.inf
_CHANGES = frozenset(("push", "update", "reopen"))  # the records that change a node's g


class Event(NamedTuple):
    """One thing a search did.  ``old`` is the previous g (update, reopen, keep)
    or, for BFS/DFS pushes, the depth in edges."""

    kind: str
    node: Any
    g: float | None = None
    h: float | None = None
    parent: Any = None
    old: float | None = None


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
    """

    #: open-list order: best-first searches sort by (f, -g, insertion); BFS is
    #: first-in first-out and DFS last-in first-out.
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
        self._events: list[Event] | None = None
        self._bounds: list[int] | None = None
        self._source: list[int] | None = None

    # ---------------------------------------------------------------- recording
    def _record(self, record) -> None:
        """Keep one record (a test recorder may also copy the search's state here)."""
        self.raw.append(record)

    def _changed(self) -> None:
        self._events = self._bounds = self._source = None

    def push(self, v, g=0.0, h=None, parent=None) -> None:
        if self._listing and self._bare:  # BFS/DFS, during an expansion: the node says it all
            self._record(v)
        else:
            self._changed()
            self._record(("push", v, g, h, parent, None))

    def expand(self, u, moves=()) -> None:
        self._changed()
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
        self._changed()
        self._listing = False
        self._record(("done", goal, cost, None, None, None))

    # ---------------------------------------------------------------- reading
    @property
    def events(self) -> list[Event]:
        """Every event, decoded: nodes as the space names them, keeps written in."""
        if self._events is None:
            self._events, self._source = self._decode_raw()
        return self._events

    def _decode_raw(self) -> tuple[list[Event], list[int]]:
        """The events of :attr:`raw`, and for each the raw record it came from
        (for a keep, the record before it).

        An ``expand`` record holds the expanded node and the moves it looked
        at; its g, h and parent are the ones the records so far gave it.  After
        it come the records of the moves that changed something, in the order
        of its moves; each other move is a keep: ``v`` seen already (BFS, DFS),
        or a g through ``u`` no better than the one ``v`` had.  BFS and DFS
        record such a push as the bare node, and no costs at all: a node's g
        and depth are its parent's plus the move (as
        :func:`~lecturekit.search.result.tree_sums` works them out).
        """
        d = self._decode
        informed = not self._bare
        raw = self.raw
        events: list[Event] = []
        source: list[int] = []
        g: dict = {}  # each node's g, h, parent and depth, as the records so far set them
        h: dict = {}
        parent: dict = {}
        depth: dict = {}

        def node(n):
            return None if n is None else d(n)

        i = 0
        while i < len(raw):
            rec = raw[i]
            kind, u = rec[0], rec[1]
            if kind == "expand":
                g_u, p, old = g.get(u), parent.get(u), (None if informed else depth.get(u))
                events.append(Event("expand", d(u), g_u, h.get(u), node(p), old))
            elif kind in _CHANGES:
                _, u, g_u, h_u, p, old = rec
                if not informed:
                    old = 0 if p is None else depth.get(p, -1) + 1
                    if g_u is None and p is None:
                        g_u = 0.0
                elif kind == "push" and p is not None:
                    old = INF  # the g it had: none
                g[u], h[u], parent[u], depth[u] = g_u, h_u, p, old
                events.append(Event(kind, d(u), g_u, h_u, node(p), old))
            else:  # stale, done
                _, u, g_u, h_u, p, old = rec
                if not informed and u is not None:  # read off the tree
                    g_u = g.get(u)
                events.append(Event(kind, node(u), g_u, h_u, node(p), old))
            source.append(i)
            i += 1
            if kind != "expand":
                continue
            g_u = g.get(u)
            for step, cost in rec[2]:  # the moves u looked at, in its order
                v = u + step
                nxt = raw[i] if i < len(raw) else None
                if not informed and nxt == v and not isinstance(nxt, tuple):  # BFS/DFS pushed v
                    g[v] = None if g_u is None else g_u + cost
                    parent[v], depth[v] = u, depth.get(u, 0) + 1
                    events.append(Event("push", d(v), g[v], None, d(u), depth[v]))
                elif (informed and isinstance(nxt, tuple) and nxt[0] in _CHANGES
                      and nxt[1] == v):
                    k_v, _, g[v], h[v], _, old_v = nxt
                    parent[v] = u
                    if k_v == "push":
                        old_v = INF
                    events.append(Event(k_v, d(v), g[v], h[v], d(u), old_v))
                else:
                    g_keep, old_keep = (g_u + cost, g.get(v, INF)) if informed else (None, None)
                    events.append(Event("keep", d(v), g_keep, None, d(u), old_keep))
                    source.append(i - 1)
                    continue
                source.append(i)
                i += 1
            # a search of one's own may push without listing its moves: bare nodes
            while not informed and i < len(raw) and not isinstance(raw[i], tuple):
                v = raw[i]
                parent[v], depth[v] = u, depth.get(u, 0) + 1
                g[v] = None
                events.append(Event("push", d(v), None, None, d(u), depth[v]))
                source.append(i)
                i += 1
        return events, source

    def __len__(self) -> int:
        """The number of events (keeps included)."""
        return len(self.events)

    @property
    def bounds(self) -> list[int]:
        """Event index where each step starts; step k is ``events[b[k]:b[k+1]]``."""
        if self._bounds is None:
            b = [0]
            events = self.events
            have_expand = False
            for i, ev in enumerate(events):
                k = ev.kind
                if k in ("stale", "expand") and i > 0 and events[i - 1].kind != "stale":
                    b.append(i)
                    have_expand = False
                if k == "expand":
                    have_expand = True
            if len(b) > 1 and not have_expand:
                b.pop()  # trailing stale pops and "done" belong to the last step
            b.append(len(events))
            self._bounds = b
        return self._bounds

    @property
    def n_steps(self) -> int:
        """Number of steps after the start (one per expansion)."""
        return len(self.bounds) - 2

    def step_events(self, step: int) -> list[Event]:
        """The events of step ``step`` (0 to :attr:`n_steps`)."""
        step = self._check_step(step)
        b = self.bounds
        return self.events[b[step]:b[step + 1]]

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
        b = self.bounds
        events = self.events
        for s in range(step + 1, self.n_steps + 1):
            if any(events[i].kind in kinds for i in range(b[s], b[s + 1])):
                return s
        return None

    # ---------------------------------------------------------------- replay
    def state_at(self, step: int) -> SearchState:
        """Replay the events of steps ``0..step`` into the state the search held."""
        step = self._check_step(step)
        events = self.events
        stop = self.bounds[step + 1]
        open_: dict[Any, tuple] = {}
        closed: dict[Any, None] = {}
        g: dict = {}
        parent: dict = {}
        depth: dict = {}
        current = None
        done = found = False
        reopened = []
        counter = 0
        informed = self.algorithm.informed
        for ev in events[:stop]:
            kind, n = ev.kind, ev.node
            if kind in ("push", "update", "reopen"):
                open_.pop(n, None)
                open_[n] = (ev.g, ev.h, ev.parent, counter)
                counter += 1
                g[n] = ev.g
                parent[n] = ev.parent
                if not informed:
                    depth[n] = ev.old
                if kind == "reopen":
                    closed.pop(n, None)
                    reopened.append(n)
            elif kind == "expand":
                open_.pop(n, None)
                closed[n] = None
                current = n
            elif kind == "done":
                done = True
                found = n is not None
        if informed:
            order = sorted(open_.items(), key=lambda kv: (kv[1][0] + kv[1][1], -kv[1][0], kv[1][3]))
            entries = [OpenEntry(n, gg, hh, gg + hh, p) for n, (gg, hh, p, _) in order]
        else:
            order = sorted(open_.items(), key=lambda kv: kv[1][3],
                           reverse=self.algorithm == Algorithm.DFS)
            entries = [OpenEntry(n, gg, None, None, p) for n, (gg, hh, p, _) in order]
        return SearchState(
            step=step, current=current, open=entries, closed=list(closed), g=g,
            parent=parent, depth=depth, events=self.step_events(step), done=done,
            found=found, reopened=reopened,
        )

    def states(self):
        """Every state, from step 0 to the last."""
        for k in range(self.n_steps + 1):
            yield self.state_at(k)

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
        """The events of one step as one sentence, e.g. ``"expand C (g=1); D: g ∞ → 4 via C"``."""
        step = self._check_step(step)
        if step == 0:
            if self.start is None:
                return "start"
            return f"start: put {self.label(self.start)} on OPEN"
        state_before = self.state_at(step - 1)
        closed = set(state_before.closed)
        parts = []
        for ev in self.step_events(step):
            if ev.kind == "expand":
                closed.add(ev.node)
            parts.append(self.describe(ev, closed))
        return "; ".join(parts)
