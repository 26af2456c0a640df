"""Known wrong searches and cubics, written the way a student writes them.

``check_search`` names a student's mistake by running these on the same
problem and finding the one whose run matches the student's, up to and past
the first step no correct search could make.  Each is a small, complete
function with its mistake marked ``# ✘``; :data:`SEARCH_MUTANTS` lists them
with the misconception they stand for and how feedback explains it.

Ties.  A student's correct choices among ties need not be the ones a mutant
would make by itself, so the checker *steers* a mutant through the student's
choices: it is given the problem with every node's neighbours listed in the
order the student first expanded them, and the best-first mutants take the
node they expand with ``pick(open_, key=f.get)`` (``min`` by default), which
the checker replaces by :func:`steer` — among the nodes of equal key, the one
the student took.  The mistake itself is never steered away: a steered
mutant only ever chooses among the nodes its own rule allows.

>>> from lecturekit.exercises.problems import SearchProblem, search_problems
>>> af = SearchProblem(search_problems("dijkstra")[0])
>>> goal_tested_when_generated(af), af.expanded
(['A', 'B', 'F'], ['A', 'C', 'B'])
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass

__all__ = ["Mutant", "SEARCH_MUTANTS", "mutants_for", "steer", "CubicSlip", "CUBIC_SLIPS",
           "goal_tested_when_generated", "g_never_lowered", "path_from_first_parent",
           "greedy_f_is_h", "f_is_g_only", "no_closed_set", "costs_ignored",
           "bfs_goal_when_generated", "bfs_with_a_stack", "bfs_with_a_marking_stack",
           "bfs_no_visited_set", "dfs_with_a_queue", "dfs_goal_when_generated", "dfs_no_visited_set"]

inf = math.inf


def _path(parent, node):
    """Walk the back-pointers from ``node`` to the start (stops if they go round in a circle)."""
    path = []
    while node is not None and node not in path:
        path.append(node)
        node = parent.get(node)
    return path[::-1]


# ---------------------------------------------------------------------- Dijkstra and A*
# f = g + h; on a Dijkstra problem h is 0, so these are Dijkstra there.
def goal_tested_when_generated(problem, pick=min):
    start, goal = problem.start, problem.goal
    g, parent = {start: 0}, {start: None}
    open_ = {start: problem.h(start)}  # OPEN: node -> f
    closed = set()
    problem.push(start, 0)
    while open_:
        u = pick(open_, key=open_.get)
        del open_[u]
        closed.add(u)
        problem.expand(u)
        if u == goal:
            return _path(parent, u)
        for v, cost in problem.neighbors(u):
            if v in closed:
                continue
            if g[u] + cost < g.get(v, inf):
                g[v] = g[u] + cost
                parent[v] = u
                open_[v] = g[v] + problem.h(v)
                problem.push(v, g[v])
            if v == goal:  # ✘ the goal is tested when it is generated, not when it is expanded
                return _path(parent, v)
    return None


def g_never_lowered(problem, pick=min):
    start, goal = problem.start, problem.goal
    g, parent = {start: 0}, {start: None}
    open_ = {start: problem.h(start)}
    closed = set()
    problem.push(start, 0)
    while open_:
        u = pick(open_, key=open_.get)
        del open_[u]
        closed.add(u)
        problem.expand(u)
        if u == goal:
            return _path(parent, u)
        for v, cost in problem.neighbors(u):
            if v in closed or v in g:  # ✘ a g once set is never lowered
                continue
            g[v] = g[u] + cost
            parent[v] = u
            open_[v] = g[v] + problem.h(v)
            problem.push(v, g[v])
    return None


def path_from_first_parent(problem, pick=min):
    start, goal = problem.start, problem.goal
    g, parent = {start: 0}, {start: None}
    open_ = {start: problem.h(start)}
    closed = set()
    problem.push(start, 0)
    while open_:
        u = pick(open_, key=open_.get)
        del open_[u]
        closed.add(u)
        problem.expand(u)
        if u == goal:
            return _path(parent, u)
        for v, cost in problem.neighbors(u):
            if v in closed:
                continue
            if g[u] + cost < g.get(v, inf):
                g[v] = g[u] + cost
                if v not in parent:  # ✘ the first back-pointer is kept when g is lowered
                    parent[v] = u
                open_[v] = g[v] + problem.h(v)
                problem.push(v, g[v])
    return None


def greedy_f_is_h(problem, pick=min):
    start, goal = problem.start, problem.goal
    g, parent = {start: 0}, {start: None}
    open_ = {start: problem.h(start)}
    closed = set()
    problem.push(start, 0)
    while open_:
        u = pick(open_, key=open_.get)
        del open_[u]
        closed.add(u)
        problem.expand(u)
        if u == goal:
            return _path(parent, u)
        for v, cost in problem.neighbors(u):
            if v in closed:
                continue
            if g[u] + cost < g.get(v, inf):
                g[v] = g[u] + cost
                parent[v] = u
                open_[v] = problem.h(v)  # ✘ f = h: the cost so far is left out (greedy best-first)
                problem.push(v, g[v])
    return None


def f_is_g_only(problem, pick=min):
    start, goal = problem.start, problem.goal
    g, parent = {start: 0}, {start: None}
    open_ = {start: 0}
    closed = set()
    problem.push(start, 0)
    while open_:
        u = pick(open_, key=open_.get)
        del open_[u]
        closed.add(u)
        problem.expand(u)
        if u == goal:
            return _path(parent, u)
        for v, cost in problem.neighbors(u):
            if v in closed:
                continue
            if g[u] + cost < g.get(v, inf):
                g[v] = g[u] + cost
                parent[v] = u
                open_[v] = g[v]  # ✘ f = g: the heuristic is left out (this is Dijkstra)
                problem.push(v, g[v])
    return None


def no_closed_set(problem, pick=min):
    start, goal = problem.start, problem.goal
    g, parent = {start: 0}, {start: None}
    open_ = {start: problem.h(start)}
    problem.push(start, 0)
    while open_:
        u = pick(open_, key=open_.get)
        del open_[u]
        problem.expand(u)
        if u == goal:
            return _path(parent, u)
        for v, cost in problem.neighbors(u):
            if v not in open_ or g[u] + cost < g[v]:  # ✘ no CLOSED list: expanded nodes come back
                g[v] = g[u] + cost
                parent[v] = u
                open_[v] = g[v] + problem.h(v)
                problem.push(v, g[v])
    return None


def costs_ignored(problem):
    start, goal = problem.start, problem.goal
    frontier = deque([start])  # ✘ first in, first out: the edge costs never decide the order
    g, parent = {start: 0}, {start: None}
    problem.push(start, 0)
    while frontier:
        u = frontier.popleft()
        problem.expand(u)
        if u == goal:
            return _path(parent, u)
        for v, cost in problem.neighbors(u):
            if v not in parent:
                parent[v] = u
                g[v] = g[u] + cost
                frontier.append(v)
                problem.push(v, g[v])
    return None


# ---------------------------------------------------------------------- BFS
def bfs_goal_when_generated(problem):
    start, goal = problem.start, problem.goal
    frontier = deque([start])
    parent = {start: None}
    problem.push(start)
    while frontier:
        u = frontier.popleft()
        problem.expand(u)
        if u == goal:
            return _path(parent, u)
        for v, _ in problem.neighbors(u):
            if v not in parent:
                parent[v] = u
                frontier.append(v)
                problem.push(v)
                if v == goal:  # ✘ the goal is tested when it is generated
                    return _path(parent, v)
    return None


def bfs_with_a_stack(problem):
    start, goal = problem.start, problem.goal
    frontier = [start]
    closed = set()
    parent = {start: None}
    while frontier:
        u = frontier.pop()  # ✘ the newest node (a stack, LIFO): this is DFS
        if u in closed:
            continue
        closed.add(u)
        problem.expand(u)
        if u == goal:
            return _path(parent, u)
        for v, _ in reversed(problem.neighbors(u)):
            if v not in closed:
                parent[v] = u
                frontier.append(v)
    return None


def bfs_with_a_marking_stack(problem):
    start, goal = problem.start, problem.goal
    frontier = [start]
    parent = {start: None}
    while frontier:
        u = frontier.pop()  # ✘ the newest node (a stack, LIFO): this is DFS
        problem.expand(u)
        if u == goal:
            return _path(parent, u)
        for v, _ in reversed(problem.neighbors(u)):
            if v not in parent:
                parent[v] = u
                frontier.append(v)
    return None


def bfs_no_visited_set(problem):
    start, goal = problem.start, problem.goal
    frontier = deque([start])
    parent = {start: None}
    while frontier:
        u = frontier.popleft()
        problem.expand(u)
        if u == goal:
            return _path(parent, u)
        for v, _ in problem.neighbors(u):
            if v not in frontier:  # ✘ no visited set: nodes already expanded go back on the frontier
                if v not in parent:
                    parent[v] = u
                frontier.append(v)
    return None


# ---------------------------------------------------------------------- DFS
def dfs_with_a_queue(problem):
    start, goal = problem.start, problem.goal
    frontier = deque([start])
    parent = {start: None}
    while frontier:
        u = frontier.popleft()  # ✘ the oldest node (a queue, FIFO): this is BFS
        problem.expand(u)
        if u == goal:
            return _path(parent, u)
        for v, _ in problem.neighbors(u):
            if v not in parent:
                parent[v] = u
                frontier.append(v)
    return None


def dfs_goal_when_generated(problem):
    start, goal = problem.start, problem.goal
    parent = {start: None}
    closed = set()

    def visit(u):
        closed.add(u)
        problem.expand(u)
        if u == goal:
            return True
        for v, _ in problem.neighbors(u):
            if v not in closed:
                parent[v] = u
                if v == goal:  # ✘ the goal is tested when it is generated
                    return True
                if visit(v):
                    return True
        return False

    return _path(parent, goal) if visit(start) else None


def dfs_no_visited_set(problem):
    start, goal = problem.start, problem.goal
    stack = [start]
    parent = {start: None}
    while stack:
        u = stack.pop()
        problem.expand(u)
        if u == goal:
            return _path(parent, u)
        for v, _ in reversed(problem.neighbors(u)):
            if v != parent.get(u):  # ✘ no visited set: only the way back is left out
                parent[v] = u
                stack.append(v)
    return None


# ---------------------------------------------------------------------- the list
@dataclass(frozen=True)
class Mutant:
    """One wrong search: the misconception's short name, its explanation, where it applies."""

    name: str
    function: Callable
    algorithms: tuple
    explain: str
    steered: bool = False  # takes ``pick`` (best-first: ties steered through the student's choices)


_GOAL = ("This is what a search does that tests the goal when it is generated (put on OPEN). "
         "The lecture tests it when it is expanded (taken off OPEN): only then is its g final, "
         "since a cheaper way to it may still turn up.")
_CLOSED = ("This is what a search does that puts nodes it has already expanded back on OPEN (no "
           "CLOSED list). Once expanded, a node is done: skip the neighbours that are on CLOSED.")

SEARCH_MUTANTS: tuple[Mutant, ...] = (
    Mutant("goal tested when generated", goal_tested_when_generated, ("dijkstra", "astar"), _GOAL, True),
    Mutant("g never lowered", g_never_lowered, ("dijkstra", "astar"),
           "This is what a search does that never lowers a g once it is set. When a cheaper way to a "
           "node on OPEN is found, its g must be lowered and its back-pointer moved (the table's "
           "rule: carry the smaller value down).", True),
    Mutant("f = h (greedy)", greedy_f_is_h, ("astar",),
           "This is what a greedy best-first search does: it orders OPEN by h alone. A* orders it "
           "by f = g + h, the cost so far plus the estimate still to go.", True),
    Mutant("f = g (heuristic left out)", f_is_g_only, ("astar",),
           "This is Dijkstra's order (f = g): the heuristic is left out. A* orders OPEN by "
           "f = g + h.", True),
    Mutant("closed nodes expanded again", no_closed_set, ("dijkstra", "astar"), _CLOSED, True),
    Mutant("path from the first parent", path_from_first_parent, ("dijkstra", "astar"),
           "This is what a search does that keeps the first back-pointer it set. When g is lowered, "
           "the back-pointer must move to the new parent too, so that the path read back from the "
           "goal is the cheapest one.", True),
    Mutant("edge costs ignored", costs_ignored, ("dijkstra",),
           "This is BFS's order: first in, first out, so the edge costs never decide what comes "
           "next; in Dijkstra g, the sum of the costs, decides.", False),
    Mutant("goal tested when generated", bfs_goal_when_generated, ("bfs",),
           "This is what a BFS does that tests the goal when it is generated. It still finds the "
           "fewest edges, but the lecture's searches test the goal when it is expanded (taken off "
           "the frontier), the rule that Dijkstra and A* need.", False),
    Mutant("LIFO instead of FIFO", bfs_with_a_stack, ("bfs",),
           "This is DFS: the frontier is a stack (last in, first out). BFS takes the oldest node, "
           "first in, first out: a queue (collections.deque with popleft).", False),
    Mutant("LIFO instead of FIFO", bfs_with_a_marking_stack, ("bfs",),
           "This is DFS: the frontier is a stack (last in, first out). BFS takes the oldest node, "
           "first in, first out: a queue (collections.deque with popleft).", False),
    Mutant("closed nodes expanded again", bfs_no_visited_set, ("bfs",),
           "This is what a BFS does without a visited set: nodes already expanded go back on the "
           "frontier. Put a node on the frontier only the first time it is seen.", False),
    Mutant("FIFO instead of LIFO", dfs_with_a_queue, ("dfs",),
           "This is BFS: the frontier is a queue (first in, first out). DFS takes the newest node, "
           "last in, first out: a stack (list.append and list.pop), or a recursive call.", False),
    Mutant("goal tested when generated", dfs_goal_when_generated, ("dfs",),
           "This is what a DFS does that tests the goal when it is generated; the lecture's "
           "searches test it when it is expanded (taken off the frontier).", False),
    Mutant("closed nodes expanded again", dfs_no_visited_set, ("dfs",),
           "This is what a DFS does without a visited set: it goes round the same nodes again. "
           "Expand each node once: skip the ones already expanded.", False),
)


def mutants_for(algorithm: str) -> list[Mutant]:
    """The mutants that stand for a mistake in ``algorithm`` (in the order feedback prefers them)."""
    return [m for m in SEARCH_MUTANTS if algorithm in m.algorithms]


def steer(sequence: list, is_tie: Callable[[float, float], bool]) -> Callable:
    """A ``pick(open_, key)`` that takes, among the nodes of smallest key, the one ``sequence``
    took at that expansion (the first of them if it took none of them)."""
    state = {"i": 0}

    def pick(candidates, key):
        i = state["i"]
        state["i"] = i + 1
        want = sequence[i] if i < len(sequence) else None
        nodes = list(candidates)
        keys = [key(n) for n in nodes]
        least = min(keys)
        tie = [n for n, k in zip(nodes, keys) if is_tie(k, least)]
        return want if want is not None and want in tie else tie[0]

    return pick


# ---------------------------------------------------------------------- the cubic's slips
@dataclass(frozen=True)
class CubicSlip:
    """A wrong cubic as a student (or the board) writes it: ``function(theta0, thetaf, tf)``."""

    name: str
    function: Callable
    explain: str


def _tf2_for_tf3(theta0, thetaf, tf):
    d = thetaf - theta0
    return theta0, 0.0, 3 * d / tf**2, -2 * d / tf**2  # ✘ tf² where a3 needs tf³


def _tf_for_tf2(theta0, thetaf, tf):
    d = thetaf - theta0
    return theta0, 0.0, 3 * d / tf, -2 * d / tf**3  # ✘ tf where a2 needs tf²


def _swapped_ends(theta0, thetaf, tf):
    theta0, thetaf = thetaf, theta0  # ✘ start and goal swapped
    d = thetaf - theta0
    return theta0, 0.0, 3 * d / tf**2, -2 * d / tf**3


def _a3_sign(theta0, thetaf, tf):
    d = thetaf - theta0
    return theta0, 0.0, 3 * d / tf**2, 2 * d / tf**3  # ✘ a3 without its minus sign


def _difference_reversed(theta0, thetaf, tf):
    d = theta0 - thetaf  # ✘ θ0 − θf for θf − θ0
    return theta0, 0.0, 3 * d / tf**2, -2 * d / tf**3


def _goal_not_change(theta0, thetaf, tf):
    d = thetaf  # ✘ θf for the change θf − θ0
    return theta0, 0.0, 3 * d / tf**2, -2 * d / tf**3


def _factors_swapped(theta0, thetaf, tf):
    d = thetaf - theta0
    return theta0, 0.0, 2 * d / tf**2, -3 * d / tf**3  # ✘ the 3 and the 2 swapped


def _a2_a3_swapped(theta0, thetaf, tf):
    d = thetaf - theta0
    return theta0, 0.0, -2 * d / tf**3, 3 * d / tf**2  # ✘ a2 and a3 swapped


def _reversed_order(theta0, thetaf, tf):
    d = thetaf - theta0
    return -2 * d / tf**3, 3 * d / tf**2, 0.0, theta0  # ✘ returned a3 first


def _board_t2(theta0, thetaf, tf):
    # ✘ the board's 16 a2 + 48 a3 = 48: θ(tf) = θf written with 3 tf² for tf³
    #   tf² a2 + 3 tf² a3 = d  and  2 tf a2 + 3 tf² a3 = 0
    d = thetaf - theta0
    a2 = d / (tf**2 - 2 * tf)
    return theta0, 0.0, a2, -2 * tf * a2 / (3 * tf**2)


def _board_t1(theta0, thetaf, tf):
    # ✘ the board's first slide: 16 a2 + 4 a3 = 48 and 8 a2 + 4 a3 = 0
    #   tf² a2 + tf a3 = d  and  2 tf a2 + tf a3 = 0
    d = thetaf - theta0
    a2 = d / (tf**2 - 2 * tf)
    return theta0, 0.0, a2, -2 * a2


def _radians(theta0, thetaf, tf):
    k = math.pi / 180  # ✘ the angles turned into radians
    d = (thetaf - theta0) * k
    return theta0 * k, 0.0, 3 * d / tf**2, -2 * d / tf**3


_CHECK = " Check: your coefficients must give θ(0) = θ0, θ̇(0) = 0, θ(tf) = θf and θ̇(tf) = 0."

CUBIC_SLIPS: tuple[CubicSlip, ...] = (
    CubicSlip("tf² for tf³ in a3", _tf2_for_tf3,
              "a3 has tf² in its denominator where the slide has tf³ (the spoken line says tf², a "
              "slip; the slide is right)."),
    CubicSlip("tf for tf² in a2", _tf_for_tf2,
              "a2 has tf in its denominator where it needs tf squared."),
    CubicSlip("θ0 and θf swapped", _swapped_ends,
              "start and goal are swapped: a0 is the start angle θ0, and the change is θf − θ0."),
    CubicSlip("sign of a3", _a3_sign,
              "a3 has the wrong sign: the t³ term must brake the joint so that it arrives at rest."),
    CubicSlip("θ0 − θf for θf − θ0", _difference_reversed,
              "a2 and a3 use θ0 − θf: the change of angle is θf − θ0, goal minus start."),
    CubicSlip("θf for θf − θ0", _goal_not_change,
              "a2 and a3 use the goal angle θf: they need the change of angle θf − θ0."),
    CubicSlip("factors 3 and 2 swapped", _factors_swapped,
              "the factors 3 and 2 are swapped between a2 and a3."),
    CubicSlip("a2 and a3 swapped", _a2_a3_swapped, "a2 and a3 are swapped: a2 belongs to t², a3 to t³."),
    CubicSlip("coefficients in reverse order", _reversed_order,
              "the coefficients come in reverse order: return (a0, a1, a2, a3), a0 the constant term."),
    CubicSlip("the board's 16 a2 + 48 a3 = 48", _board_t2,
              "a2 and a3 solve the board's slipped line 16 a2 + 48 a3 = 48: in θ(tf) = θf the factor of "
              "a3 is tf³, so for tf = 4 the line reads 16 a2 + 64 a3 = 48."),
    CubicSlip("the board's 16 a2 + 4 a3 = 48", _board_t1,
              "a2 and a3 solve the first slide's slipped lines 16 a2 + 4 a3 = 48 and 8 a2 + 4 a3 = 0: "
              "they are 16 a2 + 64 a3 = 48 (from θ(tf) = θf) and 8 a2 + 48 a3 = 0 (from θ̇(tf) = 0)."),
    CubicSlip("degrees turned into radians", _radians,
              "the coefficients are in radians: the exercise gives and expects degrees (and seconds)."),
)
