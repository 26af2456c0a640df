"""Could a correct search have made this run?  The legality checker behind ``check_search``.

A student's run is the list of nodes it expanded (and, when it says so, the
nodes it put on OPEN with their g).  The checker replays that list against
the problem with a *model* of the correct search that makes the student's
own choices wherever the algorithm leaves a choice, and stops at the first
expansion no correct search could make.  It never compares with one fixed
order, so every legal tie order and neighbour order passes:

* **Dijkstra and A*** (:class:`BestFirstModel`): the model keeps the g values
  a correct search would have after the student's expansions so far (every
  edge relaxed, a g lowered when a cheaper way is found, a closed node
  reopened only when its g gets smaller).  The next expansion is legal when it
  is a node on OPEN with the smallest f = g + h (f = g for Dijkstra); every
  node within a relative 1e-9 of that f ties, in any order.
* **BFS** (:class:`BreadthModel`): legal is a node of the oldest discovery
  layer on the frontier, the one nearest the start in edges (any order within
  the layer: any neighbour order, a queue or a layer at a time).  When the
  student records pushes, their own discovery order must be kept too (first
  in, first out among the nodes they pushed).
* **DFS** (:class:`DepthModel`): legal is any node a correct DFS could take
  next, in either form: *recursive* (an unvisited neighbour of the deepest
  node on the current path that still has one; the same order as a stack that
  skips closed nodes when it pops them) or a *stack that marks nodes when it
  pushes them* (a node of the newest batch pushed).  Both forms are followed
  while they agree with the run.

Everything is tested when a node is expanded: the search stops once the goal
is expanded, or when OPEN is empty (the goal cannot be reached).  The model
also records what it did into a :class:`~lecturekit.search.trace.Trace`, the
reference side of the stepper.

>>> from lecturekit.exercises.problems import search_problems
>>> spec = search_problems("dijkstra")[0]                       # the lecture's A–F
>>> judge(spec, ["A", "C", "B", "D", "F", "E"], []).kind      # F and E tie at g = 5
'after goal'
>>> v = judge(spec, ["A", "C", "D"], [])
>>> v.step, v.kind, v.legal
(3, 'not smallest', ['B'])
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from lecturekit.search.bestfirst import BETTER
from lecturekit.search.trace import Trace

__all__ = ["judge", "check_path", "Verdict", "BestFirstModel", "BreadthModel", "DepthModel",
           "make_model", "tied", "TIE"]

INF = math.inf
#: Two f (or g) values within this relative difference are equal: a tie.
TIE = 1e-9


def tied(a: float, b: float) -> bool:
    """True if ``a`` and ``b`` are equal up to rounding (relative 1e-9); an infinity ties only itself.

    >>> tied(0.1 + 0.2, 0.3), tied(math.inf, math.inf), tied(math.inf, 5.0), tied(1e300, math.inf)
    (True, True, False, False)
    """
    if a == b:
        return True
    if math.isinf(a) or math.isinf(b):  # (the relative bound below would be inf: anything would tie)
        return False
    return abs(a - b) <= TIE * max(1.0, abs(a), abs(b))


@dataclass
class Verdict:
    """The checker's finding about one run.

    ``ok`` is False at the first fault; ``step`` is where it happened: the
    1-based number of the expansion (for a push, the expansion during which
    it was made; 0 before the first; for a run that stopped too early, the
    expansion that is missing).  ``kind`` names the fault, ``node`` is the
    student's node at fault, ``legal`` what a correct search could have
    expanded at that step, ``info`` the values a message may quote.
    """

    ok: bool
    step: int | None = None
    kind: str | None = None
    node: Any = None
    legal: list = field(default_factory=list)
    info: dict = field(default_factory=dict)
    model: Any = None

    @property
    def found(self) -> bool:
        return bool(self.model is not None and self.model.found)


class _Model:
    """What every model shares: the problem, CLOSED, the stop, the trace."""

    def __init__(self, spec) -> None:
        self.spec = spec
        self.adj = spec.adjacency
        self.start, self.goal = spec.start, spec.goal
        self.closed: dict = {}  # node -> step at which it was (last) expanded
        self.expanded: list = []
        self.done = False
        self.found = False
        self.trace = Trace(spec.algorithm, label=spec.label, start=spec.start, goal=spec.goal)

    def _stop(self, found: bool) -> None:
        self.done = True
        self.found = found
        self.trace.done(self.goal if found else None, self.g_goal if found else None)

    @property
    def g_goal(self):
        return None

    def close(self, u) -> bool:
        """``u`` is expanded: on CLOSED at this step and told to the trace; True if it is the
        goal (the search stops there)."""
        self.closed[u] = len(self.expanded) + 1
        self.expanded.append(u)
        self.trace.expand(u)
        if u == self.goal:
            self._stop(True)
            return True
        return False

    def explain_common(self, u, waiting):
        """The faults every search shares (``waiting``: the nodes it may expand next), or None."""
        if u not in self.adj:
            return "not a node", {}
        if self.found:
            return "after goal", {"goal_step": self.closed.get(self.goal)}
        if self.done:
            return "open empty", {}
        if u in self.closed:
            return "expanded again", {"closed_step": self.closed[u]}
        if u not in waiting:
            return "not on open", {}
        return None


class BestFirstModel(_Model):
    """Dijkstra (f = g) and A* (f = g + h), following the student's ties.

    ``priority``: ``"f"`` (g + h; on a Dijkstra problem h = 0), ``"g"`` or ``"h"``.
    """

    def __init__(self, spec, priority: str = "f") -> None:
        super().__init__(spec)
        self.h = spec.heuristic
        self.priority = priority
        self.g = {self.start: 0.0}
        self.parent = {self.start: None}
        self.open: dict = {self.start: 0}  # node -> insertion number (the reference's FIFO rule)
        self.count = 1
        self.trace.push(self.start, 0.0, self.h[self.start])

    def key(self, v) -> float:
        if self.priority == "g":
            return self.g[v]
        if self.priority == "h":
            return self.h[v]
        return self.g[v] + self.h[v]

    @property
    def g_goal(self):
        return self.g.get(self.goal)

    def legal(self, pushed=None) -> list:
        if self.done or not self.open:
            return []
        keys = {v: self.key(v) for v in self.open}
        best = min(keys.values())
        tie = [v for v in self.open if tied(keys[v], best)]
        return sorted(tie, key=lambda v: (-self.g[v], self.open[v]))  # the reference's order first

    def explain(self, u, pushed=None):
        return self.explain_common(u, self.open) or ("not smallest", {})

    def take(self, u) -> None:
        del self.open[u]
        if self.close(u):
            return
        g, h = self.g, self.h
        gu = g[u]
        for v, cost in self.adj[u]:
            new = gu + cost
            old = g.get(v, INF)
            if new < old * BETTER:
                g[v] = new
                self.parent[v] = u
                self.open.pop(v, None)
                self.open[v] = self.count
                self.count += 1
                if v in self.closed:  # only with an inconsistent heuristic
                    del self.closed[v]
                    self.trace.reopen(v, new, h[v], u, old)
                elif old == INF:
                    self.trace.push(v, new, h[v], u)
                else:
                    self.trace.update(v, new, h[v], u, old)
        if not self.open:
            self._stop(False)

    def check_push(self, v, g, parent, current):
        """A fault of the student's ``push(v, g)`` made while ``current`` was expanded, or None."""
        if current is None:
            if v != self.start:
                return "push before expand", {}
            if g is not None and not tied(g, 0.0):
                return "push start g", {"pushed": g}
            return None
        if not self.spec.has_edge(current, v):
            return "push not neighbour", {"current": current}
        if parent is not None and parent != current:
            return "push parent", {"current": current, "parent": parent}
        if g is None:
            return None
        cost = self.spec.cost(current, v)
        via = self.g[current] + cost
        if tied(g, via) or (v in self.g and tied(g, self.g[v])):
            return None
        info = {"current": current, "pushed": g, "cost": cost, "g_current": self.g[current]}
        if self.h[v] and tied(g, via + self.h[v]):
            return "push f", info
        if tied(g, cost):
            return "push edge only", info
        return "push g", info

    def path_fault(self, path, cost):
        g_goal = self.g[self.goal]
        if tied(cost, g_goal):
            return None
        if cost > g_goal:
            return "not cheapest", {"cost": cost, "best": g_goal}
        return "cost below g", {"cost": cost, "best": g_goal}


class BreadthModel(_Model):
    """BFS: a node of the oldest layer, in any order; the student's own pushes first in, first out."""

    def __init__(self, spec) -> None:
        super().__init__(spec)
        self.depth = {self.start: 0}
        self.parent = {self.start: None}
        self.frontier: dict = {self.start: None}  # discovered, not expanded, in discovery order
        self.trace.push(self.start)

    def legal(self, pushed=None) -> list:
        if self.done or not self.frontier:
            return []
        depth = self.depth
        least = min(depth[v] for v in self.frontier)
        layer = [v for v in self.frontier if depth[v] == least]
        if pushed:
            ranked = [v for v in layer if v in pushed]
            if ranked:
                oldest = min(ranked, key=pushed.__getitem__)
                layer = [v for v in layer if v not in pushed or v == oldest]
        return layer

    def explain(self, u, pushed=None):
        common = self.explain_common(u, self.frontier)
        if common:
            return common
        least = min(self.depth[v] for v in self.frontier)
        if self.depth[u] > least:
            return "not oldest", {}
        return "not fifo", {}

    def take(self, u) -> None:
        del self.frontier[u]
        if self.close(u):
            return
        du = self.depth[u] + 1
        for v, _ in self.adj[u]:
            if v not in self.depth:
                self.depth[v] = du
                self.parent[v] = u
                self.frontier[v] = None
                self.trace.push(v, None, None, u)
        if not self.frontier:
            self._stop(False)

    def check_push(self, v, g, parent, current):
        if current is None:
            return None if v == self.start else ("push before expand", {})
        if not self.spec.has_edge(current, v):
            return "push not neighbour", {"current": current}
        if parent is not None and parent != current:
            return "push parent", {"current": current, "parent": parent}
        return None

    def path_fault(self, path, cost):
        if len(path) - 1 > self.depth[self.goal]:
            return "not fewest", {"edges": len(path) - 1, "best": self.depth[self.goal]}
        return None


class DepthModel(_Model):
    """DFS in its two forms (recursive, and a stack that marks nodes when it pushes them)."""

    def __init__(self, spec) -> None:
        super().__init__(spec)
        self.path = []  # the recursive form's current path
        self.batches = [[self.start]]  # the marking stack's batches, newest last
        self.seen = {self.start}  # what the marking stack has pushed
        self.forms = {"recursive", "stack"}
        self.discovered = {self.start: None}
        self.trace.push(self.start)

    def _recursive(self) -> list:
        if not self.path:
            return [] if self.start in self.closed else [self.start]
        for w in reversed(self.path):
            nxt = [v for v, _ in self.adj[w] if v not in self.closed]
            if nxt:
                return list(dict.fromkeys(nxt))
        return []

    def _stack(self) -> list:
        for batch in reversed(self.batches):
            rest = [v for v in batch if v not in self.closed]
            if rest:
                return rest
        return []

    def legal(self, pushed=None) -> list:
        if self.done:
            return []
        out = []
        if "recursive" in self.forms:
            out += self._recursive()
        if "stack" in self.forms:
            out += [v for v in self._stack() if v not in out]
        return out

    def explain(self, u, pushed=None):
        return self.explain_common(u, self.discovered) or ("not deepest", {})

    def take(self, u) -> None:
        forms = set()
        if "recursive" in self.forms and u in self._recursive():
            forms.add("recursive")
            deepest = next((i for i in range(len(self.path) - 1, -1, -1)
                            if any(v not in self.closed for v, _ in self.adj[self.path[i]])), -1)
            self.path = self.path[:deepest + 1] + [u]
        if "stack" in self.forms and u in self._stack():
            forms.add("stack")
            for batch in reversed(self.batches):
                if u in batch:
                    batch.remove(u)
                    break
            new = [v for v, _ in self.adj[u] if v not in self.seen]
            self.seen.update(new)
            self.batches.append(new)
        self.forms = forms
        if self.close(u):
            return
        for v, _ in self.adj[u]:
            if v not in self.discovered:
                self.discovered[v] = u
                self.trace.push(v, None, None, u)
        if not self.legal():
            self._stop(False)

    check_push = BreadthModel.check_push

    def path_fault(self, path, cost):
        missing = [v for v in path if v not in self.closed]
        if missing:
            return "not expanded", {"missing": missing[0]}
        return None


def make_model(spec, priority: str = "f"):
    """The model of the correct search for ``spec.algorithm``."""
    if spec.algorithm in ("dijkstra", "astar"):
        return BestFirstModel(spec, priority)
    if spec.algorithm == "bfs":
        return BreadthModel(spec)
    return DepthModel(spec)


def judge(spec, expanded, pushes, finished: bool = True, model=None) -> Verdict:
    """Replay a run's ``expanded`` nodes and ``pushes`` ``(k, v, g, parent)`` against ``spec``.

    ``finished``: the student's function returned (a run stopped by the time
    limit is judged only on what it did).  Returns the first fault, or an
    ``ok`` verdict whose model holds the correct search's state at the end.
    """
    model = model or make_model(spec)
    by_step: dict = {}
    for push in pushes:
        by_step.setdefault(push[0], []).append(push)
    pushed: dict = {}  # the student's first push of each node, in order

    def pushes_of(k, current):
        for _, v, g, parent in by_step.get(k, ()):
            fault = model.check_push(v, g, parent, current)
            if fault:
                kind, info = fault
                return Verdict(False, k, kind, v, [], info, model)
            pushed.setdefault(v, len(pushed))
        return None

    bad = pushes_of(0, None)
    if bad:
        return bad
    for k, u in enumerate(expanded):
        legal = model.legal(pushed)
        if u not in legal:
            kind, info = model.explain(u, pushed)
            return Verdict(False, k + 1, kind, u, legal, info, model)
        model.take(u)
        bad = pushes_of(k + 1, u)
        if bad:
            return bad
    if not finished:
        return Verdict(True, None, None, None, model.legal(pushed), {}, model)
    if not expanded:
        return Verdict(False, 1, "nothing", None, model.legal(pushed), {}, model)
    if not model.done:
        legal = model.legal(pushed)
        kind = "goal next" if model.goal in legal else "stopped"  # goal popped, but not recorded?
        return Verdict(False, len(expanded) + 1, kind, None, legal,
                       {"goal_open": _goal_waiting(model)}, model)
    return Verdict(True, None, None, None, [], {}, model)


def _goal_waiting(model) -> bool:
    """True if the goal had been reached (was on OPEN / the frontier) but not expanded."""
    goal = model.goal
    if isinstance(model, BestFirstModel):
        return goal in model.open
    if isinstance(model, BreadthModel):
        return goal in model.frontier
    return goal in model.discovered and goal not in model.closed


def check_path(verdict: Verdict, path, parents: dict) -> tuple[str, dict] | None:
    """The first fault of the returned ``path`` (a list of nodes, or None), given a legal run.

    ``parents``: the back-pointers the student recorded themselves (push's
    ``parent``), which the path must follow.
    """
    model = verdict.model
    spec = model.spec
    if path is None or len(path) == 0:
        if model.found:
            return ("no path" if path is None else "empty path"), {}
        return None
    if not model.found:
        return "path when unreachable", {}
    start, goal = spec.start, spec.goal
    if path[0] != start:
        if path[-1] == start and path[0] == goal:
            return "reversed", {}
        return "start", {"first": path[0]}
    if path[-1] != goal:
        return "end", {"last": path[-1]}
    seen = set()
    cost = 0.0
    for a, b in zip(path, path[1:]):
        if not spec.has_edge(a, b):
            return "edge", {"a": a, "b": b}
        cost += spec.cost(a, b)
    for v in path:
        if v in seen:
            return "repeat", {"node": v}
        seen.add(v)
    for a, b in zip(path, path[1:]):
        p = parents.get(b)
        if p is not None and p != a:
            return "own parent", {"a": a, "b": b, "parent": p}
    return model.path_fault(path, cost)
