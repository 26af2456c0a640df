"""How a :class:`~lecturekit.search.trace.Trace` reads the records it keeps.

A search's records (:attr:`Trace.raw`) are as compact as recording allows:

- ``("expand", u, moves)``: ``u`` expanded, ``moves`` the ``(d, cost)`` moves
  (to ``u + d``) it looks at next (the move table's own tuple, not a copy);
- after it, one record per move that changed something, in the order of the
  moves: ``("push" | "update" | "reopen", v, g, h, u, g_old)`` or, for BFS and
  DFS, the bare number ``v`` (its g and depth are u's plus the move).  Every
  other move was a *keep*: it has no record;
- ``("push", v, g, h, parent, None)`` outside an expansion (the start),
  ``("stale", u, g_entry, None, None, g_now)`` and ``("done", goal, cost, ...)``.

Each record is one event, and each move of an ``expand`` record is one event
more (its record, or a keep).  So :func:`index` counts the events and finds
where each step begins from the records alone, one pass with no decoding, and
a step is decoded (:func:`decode_step`) only when it is read.  Decoding a step
needs what the search held just before it (the g a keep compares with, the g
of the node expanded): a :class:`Held`, which :func:`apply` brings forward
from the nearest checkpoint without making events.

A record *belongs to a move* when its node is the target of one of the moves
not yet used, in order (``u + d == v``); one that does not (a search of one's
own may push anything) is an event of its own, exactly as when the events
were decoded all at once.
"""

from __future__ import annotations

import math
from array import array
from typing import Any, NamedTuple

__all__ = ["Event", "Held", "Mark", "Nodes", "Step", "index", "nbytes", "decode_step", "apply"]

INF = math.inf
CHANGES = frozenset(("push", "update", "reopen"))  # the records that change a node's g
_NO_RECORD = object()  # what follows the last record of a step


class Event(NamedTuple):
    """One thing a search did.  ``old`` is the previous g (update, reopen, keep)
    or, for BFS/DFS pushes, the depth in edges."""

    kind: str
    node: Any
    g: float | None = None
    h: float | None = None
    parent: Any = None
    old: float | None = None


class Step(NamedTuple):
    """One decoded step: its events, for each the record it came from (a keep:
    the record before it), and for each keep whether its node counted as
    CLOSED for the sentence (closed before the step, or expanded in it)."""

    events: list
    sources: list
    closed: list


class Nodes(dict):
    """Each number a search used, decoded into its node once (``nodes[u]``): every
    replay shares the node objects, and a lookup is cheaper than a decode."""

    __slots__ = ("decode",)

    def __init__(self, decode) -> None:
        super().__init__()
        self.decode = decode

    def __missing__(self, u):
        node = self[u] = self.decode(u)
        return node


class Held:
    """What a search held after the first ``at`` steps, as the replay keeps it.

    ``open`` maps a node to ``(g, h, parent, insertion)``; ``closed`` maps a
    node to its h (so a later expansion of it can say its h).  ``g``,
    ``parent`` and ``depth`` share their keys' order, the order nodes were
    first reached.
    """

    __slots__ = ("at", "version", "g", "parent", "depth", "closed", "open", "reopened",
                 "counter", "current", "done", "found")

    def __init__(self) -> None:
        self.at = 0
        self.version = 0
        self.g: dict = {}
        self.parent: dict = {}
        self.depth: dict = {}
        self.closed: dict = {}
        self.open: dict = {}
        self.reopened: list = []
        self.counter = 0
        self.current = None
        self.done = self.found = False

    def checkpoint(self) -> Mark:
        return Mark(self)


class Mark:
    """A checkpoint of a :class:`Held`, as lean as a copy can be: the nodes once,
    in the order first reached, and beside them their g, parent (and depth)
    as plain lists; CLOSED as its nodes in order and their h.  (A dict copy
    would take about five times the memory.)"""

    __slots__ = ("at", "version", "counter", "current", "done", "found", "nodes", "g",
                 "parent", "depth", "closed", "closed_h", "open", "reopened")

    def __init__(self, held: Held) -> None:
        self.at, self.version, self.counter = held.at, held.version, held.counter
        self.current, self.done, self.found = held.current, held.done, held.found
        self.nodes = list(held.g)
        self.g = list(held.g.values())
        self.parent = list(held.parent.values())
        self.depth = list(held.depth.values()) if held.depth else None
        self.closed = list(held.closed)
        self.closed_h = _same_or_list(held.closed.values())
        self.open = held.open.copy()
        self.reopened = held.reopened.copy()

    def copy(self) -> Held:
        """The :class:`Held` this checkpoint was taken of (a new one, the caller's)."""
        out = Held.__new__(Held)
        out.at, out.version, out.counter = self.at, self.version, self.counter
        out.current, out.done, out.found = self.current, self.done, self.found
        out.g = dict(zip(self.nodes, self.g))
        out.parent = dict(zip(self.nodes, self.parent))
        out.depth = {} if self.depth is None else dict(zip(self.nodes, self.depth))
        if isinstance(self.closed_h, list):
            out.closed = dict(zip(self.closed, self.closed_h))
        else:  # every closed node has the same h (Dijkstra's 0, BFS's None)
            out.closed = dict.fromkeys(self.closed, self.closed_h.value)
        out.open = self.open.copy()
        out.reopened = self.reopened.copy()
        return out

    def nbytes(self) -> int:
        """About how many bytes it holds: 8 a list slot, 100 an OPEN entry."""
        slots = (len(self.nodes) * (3 if self.depth is None else 4) + len(self.closed)
                 + (len(self.closed_h) if isinstance(self.closed_h, list) else 0)
                 + len(self.reopened))
        return 8 * slots + 100 * len(self.open) + 400


class _Same(NamedTuple):
    """The one value every entry has."""

    value: Any


def _same_or_list(values):
    """``values`` as a list, or as :class:`_Same` if they are all one object."""
    values = list(values)
    if values and all(v is values[0] for v in values):
        return _Same(values[0])
    return values


# ---------------------------------------------------------------------- index
def _move_to(v, u, moves, p: int, last: int) -> int:
    """The first of ``u``'s moves from ``p`` on that leads to ``v`` (``last`` if none).

    A record that comes after an expansion belongs to one of its moves, in the
    moves' order, or to none (a push after the moves); :func:`index` and
    :func:`apply` both match records to moves with it.
    """
    while p < last and u + moves[p][0] != v:
        p += 1
    return p


def index(raw: list, informed: bool) -> tuple[array, array, int, int]:
    """``(bounds, starts, n_events, n_bare)`` from the records alone: the event
    index and the record index where each step begins (the last entry of each:
    the end), the number of events and of bare-node records (BFS/DFS pushes).

    A step begins at an ``expand`` or ``stale`` event that does not follow a
    ``stale`` (old heap entries popped before an expansion belong to it); stale
    pops and ``done`` after the last expansion belong to the last step.  An
    expansion's moves are one event each (the record that belongs to the move,
    or a keep); a bare node left over after its moves is an event of its own.
    (One pass, written for speed: a million records take well under a second.)
    """
    bounds, starts = array("q", [0]), array("q", [0])
    add_bound, add_start = bounds.append, starts.append
    changes, tuple_ = CHANGES, tuple
    e = bare = 0
    after_stale = have_expand = False
    u = moves = None  # the expansion whose moves the next records may belong to
    p = last = 0  # its moves used so far, and all of them
    for i, rec in enumerate(raw):
        if rec.__class__ is not tuple_:  # a bare node: BFS/DFS pushed it
            bare += 1
            if moves is not None:
                p = _move_to(rec, u, moves, p, last)
                if p < last:
                    p += 1
                    continue  # a move's: counted with the moves
            e += 1  # pushed after the moves, or outside an expansion: an event of its own
            after_stale = False
            continue
        kind = rec[0]
        if moves is not None:
            if informed and kind in changes:
                p = _move_to(rec[1], u, moves, p, last)
                if p < last:
                    p += 1
                    continue  # a move's: counted with the moves
            moves = None  # no later record belongs to its moves
        e += 1
        if kind == "expand":
            if e > 1 and not after_stale:
                add_bound(e - 1)
                add_start(i)
            after_stale, have_expand = False, True
            if rec[2]:
                u, moves, p, last = rec[1], rec[2], 0, len(rec[2])
                e += last
        elif kind == "stale":
            if e > 1 and not after_stale:
                add_bound(e - 1)
                add_start(i)
                have_expand = False
            after_stale = True
        else:
            after_stale = False
    if len(bounds) > 1 and not have_expand:
        bounds.pop()  # trailing stale pops and "done" belong to the last step
        starts.pop()
    add_bound(e)
    add_start(len(raw))
    return bounds, starts, e, bare

def nbytes(n_records: int, n_steps: int, n_bare: int) -> int:
    """About how many bytes a trace's records and index hold: an ``expand``
    record 72 (one a step), another 96, a bare node 8 (the numbers and costs
    in them are the search's own objects), and 16 a step for the index."""
    return 88 * n_steps + 96 * max(n_records - n_steps - n_bare, 0) + 8 * n_bare


# ---------------------------------------------------------------------- replay
def _change(held: Held, kind: str, n, g, h, parent, depth, informed: bool) -> None:
    """A push, update or reopen of node ``n``, replayed."""
    held.open.pop(n, None)
    held.open[n] = (g, h, parent, held.counter)
    held.counter += 1
    held.g[n] = g
    held.parent[n] = parent
    if not informed:
        held.depth[n] = depth
    if kind == "reopen":
        held.closed.pop(n, None)
        held.reopened.append(n)


def _expanded(held: Held, n):
    """``n`` expanded, replayed; returns the h it had."""
    entry = held.open.pop(n, None)
    h = entry[1] if entry is not None else held.closed.get(n)
    held.closed[n] = h
    held.current = n
    return h


def apply(held: Held, raw: list, start: int, stop: int, nodes: Nodes, informed: bool) -> None:
    """Replay ``raw[start:stop]`` (whole steps) into ``held`` without making events.

    The same replay as :func:`decode_step`'s, record by record, written for
    speed (it is what a replay from a checkpoint spends its time on); keeps
    change nothing, so they are skipped.
    """
    d = nodes
    g, parent, depth, closed, open_ = held.g, held.parent, held.depth, held.closed, held.open
    pop = open_.pop
    counter = held.counter
    changes, tuple_ = CHANGES, tuple
    u = moves = n = g_u = None  # the expansion whose moves the next records may belong to
    p = last = 0
    for rec in raw[start:stop]:
        if rec.__class__ is not tuple_:  # a bare node: BFS/DFS pushed it
            m = d[rec]
            if moves is None:  # outside an expansion: a push from nowhere
                g_v, parent_v, depth_v = 0.0, None, 0
            else:
                p = _move_to(rec, u, moves, p, last)
                if p < last:
                    g_v = None if g_u is None else g_u + moves[p][1]
                    p += 1
                else:
                    g_v = None
                parent_v, depth_v = n, depth.get(n, 0) + 1
            pop(m, None)
            open_[m] = (g_v, None, parent_v, counter)
            counter += 1
            g[m] = g_v
            parent[m] = parent_v
            depth[m] = depth_v
            continue
        kind = rec[0]
        if moves is not None:
            if informed and kind in changes:
                v = rec[1]
                p = _move_to(v, u, moves, p, last)
                if p < last:  # a move's: a change through n
                    p += 1
                    m = d[v]
                    pop(m, None)
                    open_[m] = (rec[2], rec[3], n, counter)
                    counter += 1
                    g[m] = rec[2]
                    parent[m] = n
                    if kind == "reopen":
                        closed.pop(m, None)
                        held.reopened.append(m)
                    continue
            moves = None
        if kind == "expand":
            n = d[rec[1]]
            entry = pop(n, None)
            closed[n] = entry[1] if entry is not None else closed.get(n)
            held.current = n
            if rec[2]:
                u, moves, p, last = rec[1], rec[2], 0, len(rec[2])
                g_u = g.get(n)
        elif kind in changes:
            _, v, g_v, h_v, p_v, _old = rec
            pn = None if p_v is None else d[p_v]
            depth_v = None
            if not informed:
                depth_v = 0 if p_v is None else depth.get(pn, -1) + 1
                if g_v is None and p_v is None:
                    g_v = 0.0
            held.counter = counter
            _change(held, kind, d[v], g_v, h_v, pn, depth_v, informed)
            counter = held.counter
        elif kind == "done":
            held.done = True
            held.found = rec[1] is not None
    held.counter = counter


def decode_step(held: Held, raw: list, start: int, stop: int, nodes: Nodes,
                informed: bool) -> Step:
    """The events of the step in ``raw[start:stop]``, replayed into ``held`` as they come.

    An ``expand`` event carries the g, h and parent the records so far gave
    the node; after it come its moves, each the record that belongs to it or
    a keep: ``v`` seen already (BFS, DFS), or a g through ``u`` no better
    than the one ``v`` had.  BFS and DFS record a push as the bare node: its
    g and depth are its parent's plus the move (as
    :func:`~lecturekit.search.result.tree_sums` works them out).
    """
    d = nodes
    g, parent, depth, closed = held.g, held.parent, held.depth, held.closed
    events: list[Event] = []
    sources: list[int] = []
    flags: list = []
    left: set = set()  # taken out of CLOSED by a reopen in this step: the sentence counts them closed

    def add(ev: Event, source: int, flag=None) -> None:
        events.append(ev)
        sources.append(source)
        flags.append(flag)

    def change(ev: Event) -> None:
        if ev.kind == "reopen" and ev.node in closed:
            left.add(ev.node)
        _change(held, ev.kind, ev.node, ev.g, ev.h, ev.parent, ev.old, informed)

    i = start
    while i < stop:
        rec = raw[i]
        if rec.__class__ is not tuple:
            rec = ("push", rec, None, None, None, None)
        kind = rec[0]
        if kind == "expand":
            u, moves = rec[1], rec[2]
            n = d[u]
            entry = held.open.get(n)
            h_u = entry[1] if entry is not None else closed.get(n)
            ev = Event("expand", n, g.get(n), h_u, parent.get(n),
                       None if informed else depth.get(n))
            _expanded(held, n)
            add(ev, i)
            i += 1
            i = _decode_moves(held, raw, i, stop, u, n, ev.g, moves, d, informed, add, change,
                              left)
            continue
        _, u, g_u, h_u, p, old = rec
        pn = None if p is None else d[p]
        if kind in CHANGES:
            if not informed:
                old = 0 if p is None else depth.get(pn, -1) + 1
                if g_u is None and p is None:
                    g_u = 0.0
            elif kind == "push" and p is not None:
                old = INF  # the g it had: none
            ev = Event(kind, d[u], g_u, h_u, pn, old)
            change(ev)
        else:  # stale, done
            n = None if u is None else d[u]
            if not informed and n is not None:  # read off the tree
                g_u = g.get(n)
            ev = Event(kind, n, g_u, h_u, pn, old)
            if kind == "done":
                held.done = True
                held.found = n is not None
        add(ev, i)
        i += 1
    return Step(events, sources, flags)


def _decode_moves(held: Held, raw: list, i: int, stop: int, u, n, g_u, moves, d: Nodes,
                  informed: bool, add, change, left: set) -> int:
    """The events of the moves of ``u`` (decoded: ``n``), from record ``i``; the next record."""
    g, depth, closed = held.g, held.depth, held.closed
    for step, cost in moves:  # the moves u looked at, in its order
        v = u + step
        nxt = raw[i] if i < stop else _NO_RECORD
        if not informed and nxt.__class__ is not tuple and nxt is not _NO_RECORD and nxt == v:
            m = d[v]  # BFS/DFS pushed v
            ev = Event("push", m, None if g_u is None else g_u + cost, None, n,
                       depth.get(n, 0) + 1)
        elif (informed and nxt.__class__ is tuple and nxt[0] in CHANGES and nxt[1] == v):
            kind = nxt[0]
            ev = Event(kind, d[v], nxt[2], nxt[3], n, INF if kind == "push" else nxt[5])
        else:
            m = d[v]
            if informed:
                ev = Event("keep", m, g_u + cost, None, n, g.get(m, INF))
            else:
                ev = Event("keep", m, None, None, n, None)
            add(ev, i - 1, m in closed or m in left)
            continue
        change(ev)
        add(ev, i)
        i += 1
    # a search of one's own may push without listing its moves: bare nodes
    while not informed and i < stop and raw[i].__class__ is not tuple:
        ev = Event("push", d(raw[i]), None, None, n, depth.get(n, 0) + 1)
        change(ev)
        add(ev, i)
        i += 1
    return i
