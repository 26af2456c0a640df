"""A* (Hart, Nilsson & Raphael, 1968): f(n) = g(n) + h(n).

g is the cost of the best way to n found so far, h an estimate of the cost
from n to the goal.  A* expands the open node with the smallest f.  If h never
overestimates (it is *admissible*) the first time the goal is expanded its
path is the cheapest.  If h is also *consistent* (h(u) <= c(u, v) + h(v) on
every edge) no node is ever expanded twice; if it is not, A* here still stays
optimal by *reopening* a closed node whose g improves (the trace records a
``reopen`` event).

A* is the best-first search of :mod:`lecturekit.search.bestfirst` with this h.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping
from dataclasses import dataclass

from lecturekit._validate import accepts, boolean, shown
from lecturekit.errors import HeuristicError
from lecturekit.search.bestfirst import best_first
from lecturekit.search.dijkstra import dijkstra
from lecturekit.search.heuristics import grid_checks
from lecturekit.search.result import SearchResult, ask, check_space

__all__ = ["astar", "check_heuristic", "HeuristicReport", "HeuristicWarning"]


class HeuristicWarning(UserWarning):
    """A heuristic overestimates or is inconsistent (``astar(..., check=True)``)."""


def _heuristic_for(space, goal, heuristic):
    """``h`` on the space's internal indices, from whatever the caller gave.

    Every table is checked here, once (each node's value a finite number >= 0);
    a function's values are checked as it returns them.
    """
    from lecturekit.graphs import Graph, checked_heuristic
    from lecturekit.grids import HEURISTICS

    if not isinstance(space, Graph):
        if heuristic is None:
            heuristic = "default"
        return space.heuristic_function(goal, heuristic)
    if heuristic is None or isinstance(heuristic, str) and heuristic == "default":
        if not space.heuristic:
            raise HeuristicError(
                "this graph has no heuristic table; pass heuristic={node: h, ...} "
                "or a function h(node), or use dijkstra"
            )
        return space.heuristic_function(goal)
    if isinstance(heuristic, str):
        if heuristic == "zero":
            return lambda n: 0.0
        if heuristic in HEURISTICS:
            raise HeuristicError(
                f"heuristic {heuristic!r} is a grid heuristic; on a Graph pass a table "
                "{node: h} or a function h(node) (or 'zero')"
            )
        raise HeuristicError(
            f"unknown heuristic {shown(heuristic)}; on a Graph pass a table {{node: h}}, "
            "a function h(node), or 'zero'"
        )
    if isinstance(heuristic, Mapping):
        return space.heuristic_function(goal, heuristic)
    if callable(heuristic):
        accepts("the heuristic", heuristic, 1, "write it as def h(node): return ...",
                error=HeuristicError)
        return checked_heuristic(heuristic, space.node)
    raise HeuristicError(
        f"heuristic {shown(heuristic)} is not a table or function; pass {{node: h}} or h(node)"
    )


def astar(space, start, goal, heuristic=None, *, trace: bool = False,
          check: bool = False) -> SearchResult:
    """Cheapest path from ``start`` to ``goal`` guided by a heuristic.

    Parameters
    ----------
    space : Graph or GridMap
    start, goal : node
    heuristic : None, dict, callable or str
        None: the graph's own table (a GridMap: Manhattan when 4-connected,
        octile when 8-connected).  A dict ``{node: h}``, a function
        ``h(node)``, or for a grid one of ``"manhattan"``, ``"euclidean"``,
        ``"octile"``, ``"chebyshev"``, ``"zero"``.
    trace : bool
        Record every step for replay.
    check : bool
        First run :func:`check_heuristic` and warn (:class:`HeuristicWarning`)
        if the heuristic overestimates or is inconsistent.

    Examples
    --------
    >>> from lecturekit import examples
    >>> ex = examples.astar_sg()
    >>> r = astar(ex.graph, "S", "G")
    >>> r.path, r.cost, r.expanded
    (['S', 'A', 'C', 'G'], 6.0, ['S', 'A', 'C', 'G'])
    """
    check = boolean("check", check, "pass check=True to test the heuristic first, or False")
    query = ask("astar", space, start, goal, trace)
    goal = query.goal_node
    h = _heuristic_for(space, goal, heuristic)
    if check:
        report = check_heuristic(space, goal, heuristic)
        if not report.admissible or not report.consistent:
            warnings.warn(HeuristicWarning(report.summary()), stacklevel=2)
    query = query.with_heuristic(h)
    found, g, parent, expanded = best_first(query, query.trace)
    return query.result(found, parent, expanded, g)


@dataclass
class HeuristicReport:
    """Which nodes a heuristic overestimates and which edges it is inconsistent on."""

    goal: object
    h: dict  # node -> h(node)
    true_cost: dict  # node -> cheapest cost to the goal (inf: cannot reach it)
    overestimates: list  # (node, h, true cost)
    inconsistent: list  # (u, v, c(u,v), h(u), h(v)) with h(u) > c(u, v) + h(v)
    label: object = str

    @property
    def admissible(self) -> bool:
        return not self.overestimates

    @property
    def consistent(self) -> bool:
        return not self.inconsistent

    def summary(self) -> str:
        L = self.label
        parts = []
        if self.overestimates:
            over = ", ".join(f"h({L(n)}) = {h:g} > {t:g}" for n, h, t in self.overestimates[:6])
            parts.append(f"not admissible: {over} (true cost to {L(self.goal)})")
        else:
            parts.append("admissible: h never overestimates the true cost to the goal")
        if self.inconsistent:
            bad = ", ".join(f"h({L(u)}) = {hu:g} > c({L(u)},{L(v)}) + h({L(v)}) = {c:g} + {hv:g}"
                            for u, v, c, hu, hv in self.inconsistent[:6])
            more = f" and {len(self.inconsistent) - 6} more" if len(self.inconsistent) > 6 else ""
            parts.append(f"not consistent: {bad}{more}")
        else:
            parts.append("consistent: h(u) <= c(u,v) + h(v) on every edge")
        return "; ".join(parts)

    def __str__(self) -> str:
        L = self.label
        lines = ["node     h    true cost  admissible"]
        for n, hv in self.h.items():
            t = self.true_cost.get(n, math.inf)
            ok = "yes" if hv <= t + 1e-9 else "NO  <-- overestimates"
            tt = "∞" if t == math.inf else f"{t:g}"
            lines.append(f"{L(n):<6} {hv:>4g} {tt:>10}  {ok}")
        lines.append(self.summary())
        return "\n".join(lines)

    def _repr_html_(self) -> str:
        import html

        L = self.label
        rows = "".join(
            f"<tr><td>{html.escape(L(n))}</td><td>{hv:g}</td>"
            f"<td>{'∞' if self.true_cost.get(n, math.inf) == math.inf else f'{self.true_cost[n]:g}'}</td>"
            f"<td>{'yes' if hv <= self.true_cost.get(n, math.inf) + 1e-9 else '<b>no</b>'}</td></tr>"
            for n, hv in self.h.items()
        )
        return ("<table><tr><th>node</th><th>h</th><th>true cost h*</th><th>admissible</th></tr>"
                f"{rows}</table><p>{html.escape(self.summary())}</p>")


def check_heuristic(space, goal, heuristic=None) -> HeuristicReport:
    """Compare a heuristic with the true costs to ``goal``.

    A node *overestimates* when h(n) is larger than the cheapest cost from n
    to the goal (found by Dijkstra backwards from the goal).  An edge u→v is
    *inconsistent* when h(u) > c(u, v) + h(v).  On a grid every cell is
    checked at once, with numpy (:mod:`lecturekit.search.heuristics`): about
    a second for a million cells.

    >>> from lecturekit import examples
    >>> report = check_heuristic(examples.astar_sg().graph, "G")
    >>> report.admissible, [n for n, h, t in report.overestimates]
    (False, ['D'])
    >>> report.summary().split(";")[0]
    'not admissible: h(D) = 6 > 2 (true cost to G)'
    """
    from lecturekit.graphs import Graph

    check_space(space, "check_heuristic")
    goal = space.require_node(goal, "goal")
    space.check_costs("check_heuristic")
    h = _heuristic_for(space, goal, heuristic)
    if not isinstance(space, Graph):  # a grid: every cell at once, with numpy
        hv, true, over, bad = grid_checks(space, goal, heuristic, h)
        return HeuristicReport(goal, hv, true, over, bad, space.node_label)
    back = space
    if space.directed:  # costs *to* the goal: search the reversed graph
        back = Graph(directed=True)
        for n in space.nodes:
            back.add_node(n)
        for u, v, w in space.edges():
            back.add_edge(v, u, w)
    dist = dijkstra(back, goal).g
    nodes = space.nodes
    edges = [(u, v, w) for u in nodes for v, w in space.neighbors(u)]
    hv = {n: h(space.index(n)) for n in nodes}
    true = {n: dist.get(n, math.inf) for n in nodes}
    over = [(n, hv[n], true[n]) for n in nodes if hv[n] > true[n] + 1e-9 and true[n] < math.inf]
    bad = [(u, v, w, hv[u], hv[v]) for u, v, w in edges if hv[u] > w + hv[v] + 1e-9]
    return HeuristicReport(goal, hv, true, over, bad, space.node_label)
