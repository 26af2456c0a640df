"""The replanners' recorder and its replay: one replay per planner.

:class:`ReplanTrace` holds what both planners record and replays the world's
events (moves, blocked cells, cost changes, calls); :class:`DStarTrace` and
:class:`DStarLiteTrace` each replay their own planner's values and say its
events in words.  A planner makes the one that fits it (``trace_class``).
"""

from __future__ import annotations

import math

from lecturekit._format import key
from lecturekit._format import number as num
from lecturekit.grids import GridMap
from lecturekit.search.replan.paths import descend, follow_pointers, path_cost
from lecturekit.search.replan.states import (
    CLOSED,
    OPEN,
    DStarLiteState,
    DStarState,
    ReplanState,
    obstacles_of,
)
from lecturekit.search.replay import Checkpoints
from lecturekit.search.trace import Event, Trace

__all__ = ["ReplanTrace", "DStarTrace", "DStarLiteTrace"]

INF = math.inf


def _set_finite(d: dict, key, value) -> None:
    if value == INF:
        d.pop(key, None)
    else:
        d[key] = value


def _ticket(values: dict) -> int:
    """The next insertion number of the replayed queue (its last tie-break)."""
    values["counter"] += 1
    return values["counter"]


def _copied(d: dict) -> dict:
    return {k: (v.copy() if isinstance(v, (dict, set, list)) else v) for k, v in d.items()}


class _Replayed:
    """A replanner's replay after the first ``at`` steps (``pos`` events): the
    world as it was then and the planner's values."""

    __slots__ = ("at", "pos", "version", "world", "values")

    def copy(self) -> _Replayed:
        out = _Replayed.__new__(_Replayed)
        out.at, out.pos, out.version = self.at, self.pos, self.version
        out.world, out.values = _copied(self.world), _copied(self.values)
        return out

    checkpoint = copy  # (a checkpoint is a copy; restoring one copies it again)

    def nbytes(self) -> int:
        """About how many bytes a copy holds: 60 an entry."""
        return 60 * sum(len(v) for part in (self.world, self.values) for v in part.values()
                        if isinstance(v, (dict, set, list)))


class ReplanTrace(Trace):
    """Every event of a replanner's life, and their replay.

    Events are 6-tuples ``(kind, node, a, b, other, old)``:

    ==========  ===============================  =========================================
    kind        fields                           meaning
    ==========  ===============================  =========================================
    replan      robot, cost now, -, -, call      a ``plan()`` (call 0) or ``replan()`` begins
    block/free  cell                             a grid cell became an obstacle / free
    cost        u, new, -, v, old                the arc u → v now costs ``new``
    move        robot, km, -, previous, old km   the robot moved (D* Lite: km grows)
    insert      X, k, h, b(X), old h             D*: INSERT(X, h) puts X on OPEN
    expand      X, k, h, b(X), -                 D*: PROCESS-STATE takes X off OPEN
    raise       X, k, h, b(X), -                 D*: X is a RAISE state (k < h)
    improve     X, h, -, Y, old h                D*: RAISE state X lowered via Y (h(Y) ≤ k)
    lower       X, k, h, b(X), -                 D*: X is (now) a LOWER state (k = h)
    update      u, g, rhs, -, key or None        D* Lite: UpdateVertex(u) (None: left U)
    expand      u, new g, rhs, -, old g          D* Lite: u expanded (g ← rhs, or g ← ∞)
    requeue     u, -, -, -, new key              D* Lite: u's key was out of date
    done        robot, cost, k_min/top k1, -, n  the call finished after n expansions
    ==========  ===============================  =========================================

    A *step* begins at every expansion, as in :class:`Trace`; in addition the
    events that follow a finished call (moves, cost changes and the repairs
    they start, the next ``replan``) open a step of their own, so the state of
    that step shows the changed world before the replan's first expansion.
    :attr:`replan_steps` lists these steps (the first is step 0).
    """

    def __init__(self, algorithm: str, space, start, goal) -> None:
        super().__init__(algorithm, space.node, space.node_label, start, goal)
        self.space = space.copy()  # the map as the planner first knew it
        self._events = []
        self._bounds_for = -1
        self._replayed_for = -1  # len(raw) when the checkpoints were last checked

    # ---------------------------------------------------------------- recording
    # What both planners report (each kept as one small tuple, see the table above).
    def _record(self, record: tuple) -> None:
        self.raw.append(record)

    def replan(self, robot, cost, call) -> None:
        """A ``plan()`` (call 0) or ``replan()`` begins with the robot at ``robot``."""
        self._record(("replan", robot, cost, None, None, call))

    def block(self, cell) -> None:
        self._record(("block", cell, None, None, None, None))

    def free(self, cell) -> None:
        self._record(("free", cell, None, None, None, None))

    def cost_change(self, u, v, new, old) -> None:
        """The arc u → v now costs ``new`` (it cost ``old``)."""
        self._record(("cost", u, new, None, v, old))

    def move(self, robot, previous, km=None, km_old=None) -> None:
        """The robot moved from ``previous`` to ``robot`` (D* Lite: km grew)."""
        self._record(("move", robot, km, None, previous, km_old))

    def done(self, robot, cost, k_min, expansions) -> None:
        """The call finished after ``expansions`` expansions, path cost ``cost``."""
        self._record(("done", robot, cost, k_min, None, expansions))

    @property
    def events(self) -> list[Event]:
        d = self._decode
        if self._events is None:
            self._events = []
        for k, n, a, b, p, o in self.raw[len(self._events):]:
            self._events.append(Event(k, d(n), a, b, None if p is None else d(p), o))
        return self._events

    @property
    def bounds(self) -> list[int]:
        if self._bounds_for != len(self.raw) or self._bounds is None:
            b = [0]
            after_done = False
            for i, ev in enumerate(self.raw):
                if i > 0 and (ev[0] == "expand" or after_done):
                    b.append(i)
                after_done = ev[0] == "done"
            b.append(len(self.raw))
            self._bounds = b
            self._bounds_for = len(self.raw)
        return self._bounds

    @property
    def replan_steps(self) -> list[int]:
        """The step in which each ``plan()``/``replan()`` call begins (before it expands)."""
        b = self.bounds
        out = []
        step = 0
        for i, ev in enumerate(self.raw):
            while b[step + 1] <= i:
                step += 1
            if ev[0] == "replan":
                out.append(step)
        return out

    # ---------------------------------------------------------------- replay
    def _succ_now(self, changed: dict):
        """Arcs out of a node on the map as replayed: the first map plus the changed costs."""
        space = self.space
        if isinstance(space, GridMap):
            index, node = space.index, space.node

            def succ(u):
                return [(node(j), changed.get((u, node(j)), c)) for j, c in space.adjacent(index(u))]
        else:
            def succ(u):
                return [(v, changed.get((u, v), c)) for v, c in space.adjacent(u)]
        return succ

    # ---------------------------------------------------------------- replay
    # Replayed from the nearest checkpoint (lecturekit.search.replay), as a
    # search's trace is; the planner may record more after a step was read, so
    # a checkpoint or a replay holds only while its step boundary stays put.
    def _boundaries(self):
        return self.bounds

    def _count(self) -> int:
        return len(self.events)

    def _bytes_per_event(self) -> float:
        return 200.0  # a record and its Event, about 100 bytes each

    def step_events(self, step: int) -> list[Event]:
        """The events of step ``step`` (0 to :attr:`n_steps`)."""
        step = self._check_step(step)
        b = self.bounds
        return self.events[b[step]:b[step + 1]]

    def _has_kind(self, s: int, kinds: set) -> bool:
        b = self.bounds
        return any(self.raw[i][0] in kinds for i in range(b[s], b[s + 1]))

    def _blank(self) -> _Replayed:
        space = self.space
        out = _Replayed()
        out.at = out.pos = out.version = 0
        out.world = {"obstacles": set(obstacles_of(space)) if isinstance(space, GridMap) else set(),
                     "robot": self.start, "calls": 0, "done": False, "touched": {}, "changed": {}}
        out.values = self._fresh_values()
        return out

    def _held_now(self, held: _Replayed) -> bool:
        """Whether ``held`` still stands at its step boundary (records since may have moved it)."""
        return held.pos == self.bounds[held.at]

    def _checkpoints_now(self) -> Checkpoints:
        if self._checkpoints is None:
            self._checkpoints = Checkpoints(self, self._every)
        elif self._replayed_for != len(self.raw):
            self._checkpoints.keep_if(self._held_now)
        self._replayed_for = len(self.raw)
        return self._checkpoints

    def _replay_key(self):
        return self._checkpoints_now().version, len(self.raw)

    def _apply_to(self, held: _Replayed, k: int) -> None:
        stop = self.bounds[k]
        world, values = held.world, held.values
        for ev in self.events[held.pos:stop]:
            kind = ev.kind
            if world["done"] and kind != "done":  # the first event after a finished call
                world["done"] = False
                world["touched"] = {}
            if kind == "replan":
                world["calls"] += 1
            elif kind == "done":
                world["done"] = True
            elif kind == "block":
                world["obstacles"].add(ev.node)
            elif kind == "free":
                world["obstacles"].discard(ev.node)
            elif kind == "cost":
                world["changed"][(ev.node, ev.parent)] = ev.g
            else:
                if kind == "move":
                    world["robot"] = ev.node
                self._apply(values, ev, world["touched"])
        held.at, held.pos = k, stop

    def _replay_to(self, held, k: int):
        checkpoints = self._checkpoints_now()
        if held is not None and not self._held_now(held):
            held = None
        held = checkpoints.seek(held, k + 1)
        return self._state_of(held, k), held

    def state_at(self, step: int) -> ReplanState:
        """The planner's values after steps ``0..step``, replayed from the nearest
        checkpoint (O(K + state size), wherever the step lies)."""
        step = self._check_step(step)
        state, self._reader = self._replay_to(self._reader, step)
        return state

    def _state_of(self, held: _Replayed, step: int) -> ReplanState:
        space = self.space
        grid = isinstance(space, GridMap)
        world = _copied(held.world)
        here = self.step_events(step)
        limit = (space.shape[0] * space.shape[1] if grid else len(space)) + 1
        common = dict(
            step=step, calls=world["calls"], robot=world["robot"], goal=self.goal,
            current=next((ev.node for ev in here if ev.kind == "expand"), None),
            done=world["done"], touched=list(world["touched"]), obstacles=world["obstacles"],
            changed_costs=world["changed"], events=here, shape=space.shape if grid else None,
        )
        return self._state(_copied(held.values), self._succ_now(world["changed"]), limit, common)

    # a planner's replay: its values, one event applied to them, the state they make
    def _fresh_values(self) -> dict:
        raise NotImplementedError

    def _apply(self, values: dict, ev: Event, touched: dict) -> None:
        raise NotImplementedError

    def _state(self, values: dict, succ, limit: int, common: dict) -> ReplanState:
        raise NotImplementedError

    # ---------------------------------------------------------------- words
    def describe(self, ev: Event, closed=frozenset()) -> str:
        """One event in words."""
        L = self.label
        kind, n = ev.kind, ev.node
        if kind == "replan":
            if ev.old == 0:
                return f"plan: {self._plan_words} (robot at {L(n)})"
            return f"replan #{ev.old} from {L(n)} (its cost to the goal was {num(ev.g)})"
        if kind == "block":
            return f"{L(n)} is blocked"
        if kind == "free":
            return f"{L(n)} is free again"
        if kind == "cost":
            return f"c({L(n)} → {L(ev.parent)}): {num(ev.old)} → {num(ev.g)}"
        if kind == "done":
            if ev.g == INF:
                return f"done after {ev.old} expansions: the goal cannot be reached from {L(n)}"
            return f"done after {ev.old} expansions: path cost {num(ev.g)} from {L(n)}"
        return self._describe(ev) or f"{kind} {L(n)}"

    _plan_words = "search backwards from the goal towards the robot"

    def _describe(self, ev: Event) -> str | None:
        return None

    def sentence(self, step: int) -> str:
        """The events of one step as one sentence."""
        return "; ".join(self.describe(ev) for ev in self.step_events(step))


class DStarTrace(ReplanTrace):
    """D*'s trace: its replay keeps h, k, the tags, the back-pointers and OPEN."""

    _plan_words = "search backwards from the goal until the robot's node is CLOSED"

    # ---------------------------------------------------------------- recording
    def insert(self, X, k, h, b, h_old) -> None:
        """INSERT(X, h): X on OPEN with key k (``h_old`` None: X was NEW)."""
        self._record(("insert", X, k, h, b, h_old))

    def expand(self, X, k, h, b) -> None:
        """PROCESS-STATE takes X off OPEN."""
        self._record(("expand", X, k, h, b, None))

    def raise_state(self, X, k, h, b) -> None:
        """X is a RAISE state (k < h)."""
        self._record(("raise", X, k, h, b, None))

    def improve(self, X, h, Y, h_old) -> None:
        """RAISE state X lowered to h through Y."""
        self._record(("improve", X, h, None, Y, h_old))

    def lower_state(self, X, k, h, b) -> None:
        """X is (now) a LOWER state (k = h)."""
        self._record(("lower", X, k, h, b, None))

    def _fresh_values(self) -> dict:
        return {"h": {}, "k": {}, "tag": {}, "b": {}, "queue": {}, "counter": 0}

    def _apply(self, values: dict, ev: Event, touched: dict) -> None:
        h, k, tag, b, queue = (values[name] for name in ("h", "k", "tag", "b", "queue"))
        kind, n = ev.kind, ev.node
        if kind == "insert":
            old_key = queue.get(n)
            if tag.get(n) != OPEN or old_key is None or old_key[0] != ev.g:
                queue[n] = (ev.g, _ticket(values))
            tag[n] = OPEN
            k[n] = ev.g
            h[n] = ev.h
            if ev.parent is not None:  # the goal has no back-pointer
                b[n] = ev.parent
            touched[n] = None
        elif kind == "expand":
            tag[n] = CLOSED
            queue.pop(n, None)
            touched[n] = None
        elif kind == "improve":
            h[n] = ev.g
            b[n] = ev.parent
            touched[n] = None

    def _state(self, values: dict, succ, limit: int, common: dict) -> DStarState:
        h, k = values["h"], values["k"]
        order = sorted(values["queue"].items(), key=lambda kv: kv[1])
        path = follow_pointers(values["b"], common["robot"], self.goal, h, limit)
        open_ = [(n, k[n], h[n]) for n, _ in order]
        return DStarState(path=path, cost=path_cost(succ, path), h=h, k=k, tag=values["tag"],
                          b=values["b"], open=open_, k_min=open_[0][1] if open_ else INF,
                          **common)

    def _describe(self, ev: Event) -> str | None:
        L, kind, n = self.label, ev.kind, ev.node
        if kind == "move":
            return f"robot moves {L(ev.parent)} → {L(n)}"
        if kind == "insert":
            state = "RAISE" if ev.g < ev.h else "LOWER"
            via = f", b = {L(ev.parent)}" if ev.parent is not None else ""
            old = "NEW" if ev.old is None else f"h {num(ev.old)}"
            return f"{L(n)} on OPEN ({old} → h = {num(ev.h)}, k = {num(ev.g)}: {state}{via})"
        if kind == "expand":
            return f"take {L(n)} off OPEN (k = {num(ev.g)}, h = {num(ev.h)})"
        if kind == "raise":
            return f"{L(n)} is a RAISE state (k = {num(ev.g)} < h = {num(ev.h)}): its cost went up"
        if kind == "improve":
            return f"{L(n)}: h {num(ev.old)} → {num(ev.g)} through {L(ev.parent)}"
        if kind == "lower":
            return f"{L(n)} is a LOWER state (k = h = {num(ev.h)}): pass it on to the neighbours"
        return None


class DStarLiteTrace(ReplanTrace):
    """D* Lite's trace: its replay keeps g, rhs, the queue U and km."""

    # ---------------------------------------------------------------- recording
    def update(self, u, g, rhs, key) -> None:
        """UpdateVertex(u): u's g and rhs, and its key in U (None: u left U)."""
        self._record(("update", u, g, rhs, None, key))

    def expand(self, u, g, rhs, g_old) -> None:
        """u expanded: g ← rhs (overconsistent) or g ← ∞ (underconsistent)."""
        self._record(("expand", u, g, rhs, None, g_old))

    def requeue(self, u, key) -> None:
        """u's key was out of date: queued again with ``key``."""
        self._record(("requeue", u, None, None, None, key))

    def _fresh_values(self) -> dict:
        return {"g": {}, "rhs": {}, "queue": {}, "km": 0.0, "counter": 0}

    def _apply(self, values: dict, ev: Event, touched: dict) -> None:
        g, rhs, queue = values["g"], values["rhs"], values["queue"]
        kind, n = ev.kind, ev.node
        if kind == "move":
            values["km"] = ev.g
        elif kind == "update":
            if ev.h != rhs.get(n, INF):
                touched[n] = None
            _set_finite(g, n, ev.g)
            _set_finite(rhs, n, ev.h)
            if ev.old is None:
                queue.pop(n, None)
            elif n not in queue or queue[n][0] != ev.old:
                queue[n] = (ev.old, _ticket(values))
        elif kind == "expand":
            _set_finite(g, n, ev.g)
            if ev.g != INF:  # overconsistent: U.Remove(u); underconsistent u stays in U
                queue.pop(n, None)
            touched[n] = None
        elif kind == "requeue":
            queue[n] = (ev.old, _ticket(values))

    def _state(self, values: dict, succ, limit: int, common: dict) -> DStarLiteState:
        g = values["g"]
        order = sorted(values["queue"].items(), key=lambda kv: kv[1])
        path, cost = descend(succ, g, common["robot"], self.goal, limit)
        return DStarLiteState(path=path, cost=cost, g=g, rhs=values["rhs"],
                              open=[(n, key) for n, (key, _) in order], km=values["km"],
                              **common)

    def _describe(self, ev: Event) -> str | None:
        L, kind, n = self.label, ev.kind, ev.node
        if kind == "move":
            return f"robot moves {L(ev.parent)} → {L(n)} (km {num(ev.old)} → {num(ev.g)})"
        if kind == "update":
            queued = "consistent, not queued" if ev.old is None else f"key {key(ev.old)}"
            return f"UpdateVertex({L(n)}): g = {num(ev.g)}, rhs = {num(ev.h)}, {queued}"
        if kind == "expand":
            if ev.g == INF:
                return (f"expand {L(n)}: underconsistent (g = {num(ev.old)} < rhs = {num(ev.h)}): "
                        "g ← ∞")
            return f"expand {L(n)}: overconsistent (g = {num(ev.old)} > rhs): g ← {num(ev.g)}"
        if kind == "requeue":
            return f"{L(n)}: its key is out of date, queued again with {key(ev.old)}"
        return None
