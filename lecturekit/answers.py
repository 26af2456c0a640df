"""The instructor's answer key: every exercise's answer for one student's variant.

Each exercise of the notebooks is listed once in :data:`EXERCISES`: where
its data comes from (a method of :class:`~lecturekit.exercises.Variant`),
how the library works out its answer, and how the notebook's check cell calls
its checker.  The key is computed, never typed in, so it always agrees with
the checkers (a test checks that every answer here passes its checker).

Usage (from anywhere; the answers depend only on the student id)::

    python -m lecturekit.answers --student alice          # alice's key
    python -m lecturekit.answers --student alice --student bob --exercise 02.1
    python -m lecturekit.answers                          # the default variant (no student)

The key gives away every answer: keep its output away from students.

>>> entry = answer_key("ada", ["07.2"])[0]
>>> entry.exercise.id, entry.check().correct
('07.2', True)
"""

from __future__ import annotations

import argparse
import math
import sys
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from heapq import heappop, heappush
from typing import Any

from lecturekit import examples
from lecturekit._format import number
from lecturekit.exercises import check_cubic, check_search, grid_problem, search_problems
from lecturekit.exercises import variant as make_variant
from lecturekit.exercises.grids import (
    check_distance,
    check_grid_expansions,
    check_heuristic_admissible_on_grid,
)
from lecturekit.exercises.replanning import check_dstar_raise, check_replan_cost, dstar_replan_events
from lecturekit.exercises.roadmap import check_roadmap_path, check_segment_test
from lecturekit.exercises.search import (
    check_admissible,
    check_bfs_order,
    check_boxed,
    check_dfs_order,
    check_dijkstra_row,
    check_f_value,
    check_next_expansion,
    check_path,
    check_wavefront,
)
from lecturekit.exercises.trajectory import (
    check_cubic_coefficients,
    check_peak_velocity,
    check_trajectory_values,
    check_via_velocities,
)
from lecturekit.exercises.variants import Variant
from lecturekit.roadmap import visibility_graph
from lecturekit.search import astar, bfs, check_heuristic, dfs, dijkstra, dijkstra_table, wavefront
from lecturekit.trajectory import cubic, via_points

__all__ = ["Exercise", "Entry", "EXERCISES", "answer_key", "format_answer", "main"]


@dataclass(frozen=True)
class Exercise:
    """One exercise: ``data(variant)``, ``answer(data)`` by the library, ``check(data, answer)``."""

    id: str
    title: str
    data: Callable[[Variant], Any]
    answer: Callable[[Any], Any]
    check: Callable[[Any, Any], Any]
    call: str  # the notebook's check call, in words


@dataclass(frozen=True)
class Entry:
    """An exercise with one student's data and its answer."""

    exercise: Exercise
    variant: Variant
    data: Any
    answer: Any

    def check(self, answer=None):
        """The checker's feedback on ``answer`` (default: the key's own answer)."""
        return self.exercise.check(self.data, self.answer if answer is None else answer)

    @property
    def note(self) -> str:
        return getattr(self.data, "note", "") or _describe(self.data)


# ---------------------------------------------------------------------- the answers, by the library
def _astar_run(ex):
    return astar(ex.graph, ex.start, ex.goal, heuristic=ex.heuristic, trace=True)


def _stepper_run():
    """The Dijkstra run on A..F that notebook 00's stepper shows."""
    return dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True)


def _table(ex):
    return dijkstra_table(ex.graph, ex.start, goal=ex.goal)


def _row(table, node):
    return next(r for r in table.rows if r.expanded == node)


def _f_after(result, step, node) -> float:
    """f(node) as the search holds it after ``step`` expansions (its last push, update or reopen)."""
    last = [ev for k in range(step + 1) for ev in result.trace.step_events(k)
            if ev.node == node and ev.kind in ("push", "update", "reopen")][-1]
    return last.g + (last.h or 0.0)


def _next_after(result, step):
    return result.trace.state_at(step + 1).current


def _overestimates(graph, goal, heuristic) -> set:
    return {n for n, *_ in check_heuristic(graph, goal, heuristic).overestimates}


def _octile(goal):
    def h(cell):
        dr, dc = abs(cell[0] - goal[0]), abs(cell[1] - goal[1])
        return max(dr, dc) + (math.sqrt(2) - 1) * min(dr, dc)

    h.text = f"the octile distance to {goal}: max(dr, dc) + (√2 − 1)·min(dr, dc)"
    return h


def crosses(p, q, a, b) -> bool:
    """The key's segment test: each segment's ends strictly on opposite sides of the other's line."""
    def side(u, v, w):
        return (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0])

    return side(a, b, p) * side(a, b, q) < 0 and side(p, q, a) * side(p, q, b) < 0


crosses.text = ("side(a, b, p)·side(a, b, q) < 0 and side(p, q, a)·side(p, q, b) < 0 "
                "(strict: touching is not crossing)")


def _replan_cost(ex) -> float:
    known = ex.grid.copy()
    known.set_blocked(ex.blocked)
    return astar(known, ex.robot, ex.goal).cost


def _first_raise(ex):
    _, events = dstar_replan_events(ex.scenario)
    first = next(ev for ev in events if ev.kind == "raise")
    return (first.node, first.g)


def _values(m):
    traj = cubic(m.theta0, m.thetaf, m.tf)
    return tuple(float(f(m.t)) for f in (traj.position, traj.velocity, traj.acceleration))


def _coefficients(m):
    return tuple(float(c) for c in cubic(*m).coefficients)


def _peak(m):
    traj = cubic(*m)
    return (float(traj.velocity(traj.peak_velocity.t)), float(traj.peak_velocity.t))


def _via(via):
    return [float(v) for v in via_points(via.angles, via.times, mode="heuristic").via_velocities[1:-1]]


def _roadmap_path(ex):
    return astar(visibility_graph(ex.obstacles, ex.start, ex.goal), "S", "G").path


def _wave(grid):
    return wavefront(grid, grid.goal, grid.goal).numbers.tolist()


def _expansions(ex, heuristic):
    return astar(ex.grid, ex.start, ex.goal, heuristic=heuristic).expansions


# ---------------------------------------------------------------------- write it yourself: the key's own code
def _walk_back(parent, node) -> list:
    path = [node]
    while parent[path[-1]] is not None:
        path.append(parent[path[-1]])
    return path[::-1]


def key_bfs(problem):
    """BFS: a queue (first in, first out); the goal tested when it comes off the queue."""
    parent, frontier = {problem.start: None}, deque([problem.start])
    while frontier:
        u = frontier.popleft()
        problem.expand(u)
        if u == problem.goal:
            return _walk_back(parent, u)
        for v, _ in problem.neighbors(u):
            if v not in parent:
                parent[v] = u
                frontier.append(v)
    return None


def key_dfs(problem):
    """DFS, recursive: the first neighbour first, every node expanded once."""
    parent, closed = {problem.start: None}, set()

    def visit(u):
        closed.add(u)
        problem.expand(u)
        if u == problem.goal:
            return True
        for v, _ in problem.neighbors(u):
            if v not in closed:
                parent[v] = u
                if visit(v):
                    return True
        return False

    return _walk_back(parent, problem.goal) if visit(problem.start) else None


def key_best_first(problem):
    """Dijkstra and A* alike: OPEN a heap by f = g + h (h = 0 on a Dijkstra problem)."""
    g, parent, closed = {problem.start: 0.0}, {problem.start: None}, set()
    open_heap = [(problem.h(problem.start), 0.0, problem.start)]
    problem.push(problem.start, 0.0)
    while open_heap:
        _, g_u, u = heappop(open_heap)
        if u in closed:
            continue
        closed.add(u)
        problem.expand(u)
        if u == problem.goal:
            return _walk_back(parent, u)
        for v, cost in problem.neighbors(u):
            if v not in closed and g_u + cost < g.get(v, math.inf):
                g[v], parent[v] = g_u + cost, u
                heappush(open_heap, (g[v] + problem.h(v), g[v], v))
                problem.push(v, g[v])
    return None


def key_cubic(theta0, thetaf, tf):
    """The cubic at rest at both ends: a0 = θ0, a1 = 0, a2 = 3(θf − θ0)/tf², a3 = −2(θf − θ0)/tf³."""
    d = thetaf - theta0
    return (theta0, 0.0, 3 * d / tf**2, -2 * d / tf**3)


for _fn, _text in ((key_bfs, "a BFS (lecturekit.answers.key_bfs)"),
                   (key_dfs, "a recursive DFS (lecturekit.answers.key_dfs)"),
                   (key_best_first, "a heap A*/Dijkstra (lecturekit.answers.key_best_first)"),
                   (key_cubic, "the cubic's four coefficients (lecturekit.answers.key_cubic)")):
    _fn.text = _text


def _grid_checks(ex) -> list:
    """Notebook 05's exercise 4: the student's bracket map, then the hidden grids."""
    return [grid_problem(ex.grid, ex.start, ex.goal)] + [p for p in search_problems("astar") if p.grid]


E = Exercise
#: Every exercise of the notebooks, in notebook order.
EXERCISES: tuple[Exercise, ...] = (
    E("00.1", "run A* on S to G: the path", Variant.first_search,
      lambda ex: astar(ex.graph, ex.start, ex.goal).path,
      lambda ex, a: check_path(astar(ex.graph, ex.start, ex.goal), a),
      "check_path(astar(ex.graph, ex.start, ex.goal), answer)"),
    E("00.2", "read a step off the Dijkstra A..F stepper: the node expanded at step k",
      Variant.stepper_step, lambda k: _stepper_run().expanded[k - 1],
      lambda k, a: check_next_expansion(_stepper_run(), k - 1, a),
      "check_next_expansion(r, k - 1, answer)   # k = v.stepper_step()"),
    E("01.1", "the BFS order of the whole graph", Variant.bfs_sweep,
      lambda ex: _search_order("bfs", ex), lambda ex, a: check_bfs_order(ex.graph, ex.start, a),
      "check_bfs_order(ex.graph, ex.start, answer)"),
    E("01.2", "the DFS order of the whole graph", Variant.dfs_sweep,
      lambda ex: _search_order("dfs", ex), lambda ex, a: check_dfs_order(ex.graph, ex.start, a),
      "check_dfs_order(ex.graph, ex.start, answer)"),
    E("01.3", "number a wavefront", Variant.wavefront_grid, _wave,
      lambda grid, a: check_wavefront(grid, grid.goal, a), "check_wavefront(grid, grid.goal, answer)"),
    E("01.4", "the Euclidean distance", Variant.distance_points,
      lambda pq: round(math.dist(pq.p, pq.q), 2),
      lambda pq, a: check_distance(pq.p, pq.q, a, "euclidean"),
      'check_distance(pts.p, pts.q, answer, "euclidean")'),
    E("01.5", "write it yourself: your BFS", lambda v: None, lambda _: key_bfs,
      lambda _, a: check_search(a, "bfs"), 'check_search(my_bfs, "bfs")'),
    E("01.6", "write it yourself: your DFS", lambda v: None, lambda _: key_dfs,
      lambda _, a: check_search(a, "dfs"), 'check_search(my_dfs, "dfs")'),
    E("02.1", "which value is boxed in the row", Variant.dijkstra_graph,
      lambda ex: _row(_table(ex), ex.boxed_row).boxed,
      lambda ex, a: check_boxed(_table(ex), ex.boxed_row, a), "check_boxed(t2, ex.boxed_row, answer)"),
    E("02.2", "fill in a row of the table", Variant.dijkstra_graph,
      lambda ex: {n: v for n, v in _row(_table(ex), ex.row).values.items()},
      lambda ex, a: check_dijkstra_row(_table(ex), ex.row, a), "check_dijkstra_row(t2, ex.row, answer)"),
    E("02.3", "read the path back", Variant.dijkstra_graph, lambda ex: _table(ex).result.path,
      lambda ex, a: check_path(_table(ex).result, a), "check_path(t2.result, answer)"),
    E("02.4", "write it yourself: your Dijkstra", lambda v: None, lambda _: key_best_first,
      lambda _, a: check_search(a, "dijkstra"), 'check_search(my_dijkstra, "dijkstra")'),
    E("03.1", "an f value after step 3", Variant.astar_sg_graph,
      lambda ex: _f_after(_astar_run(ex), ex.step, ex.node),
      lambda ex, a: check_f_value(_astar_run(ex), ex.step, ex.node, a),
      "check_f_value(r_var, ex.step, ex.node, answer)"),
    E("03.2", "the next expansion after step 3", Variant.astar_sg_graph,
      lambda ex: _next_after(_astar_run(ex), ex.step),
      lambda ex, a: check_next_expansion(_astar_run(ex), ex.step, a),
      "check_next_expansion(r_var, ex.step, answer)"),
    E("03.3", "which nodes does the proposed h overestimate", Variant.proposed_heuristic,
      lambda ex: _overestimates(ex.graph, ex.goal, ex.heuristic),
      lambda ex, a: check_admissible(ex.graph, ex.goal, a, heuristic=ex.heuristic, start=ex.start),
      "check_admissible(ex.graph, ex.goal, answer, heuristic=ex.heuristic, start=ex.start)"),
    E("03.4", "f on A to F with h = edges to F", Variant.af_f_value,
      lambda ex: _f_after(_astar_run(ex), ex.step, ex.node),
      lambda ex, a: check_f_value(_astar_run(ex), ex.step, ex.node, a),
      "check_f_value(astar(ex.graph, ex.start, ex.goal, heuristic=ex.heuristic, trace=True), "
      "ex.step, ex.node, answer)"),
    E("03.5", "write it yourself: your A*", lambda v: None, lambda _: key_best_first,
      lambda _, a: check_search(a, "astar"), 'check_search(my_astar, "astar")'),
    E("04.1", "which node next after step 3", Variant.astar_an_graph,
      lambda ex: _next_after(_astar_run(ex), 3), lambda ex, a: check_next_expansion(_astar_run(ex), 3, a),
      "check_next_expansion(r_changed, 3, answer)"),
    E("04.2", "f of the goal after step 5", Variant.astar_an_graph,
      lambda ex: _f_after(_astar_run(ex), ex.step, ex.node),
      lambda ex, a: check_f_value(_astar_run(ex), ex.step, ex.node, a),
      "check_f_value(r_changed, ex.step, ex.node, answer)   # step 5, N"),
    E("04.3", "the path by the back-pointers", Variant.astar_an_graph, lambda ex: _astar_run(ex).path,
      lambda ex, a: check_path(_astar_run(ex), a), "check_path(r_changed, answer)"),
    E("05.1", "count A*'s work (Euclidean, 8-connected)", Variant.bracket_map,
      lambda ex: _expansions(ex, "euclidean"),
      lambda ex, a: check_grid_expansions(ex.grid, ex.start, ex.goal, a, heuristic="euclidean"),
      'check_grid_expansions(ex.grid, ex.start, ex.goal, answer, heuristic="euclidean")'),
    E("05.2", "a heuristic better than Euclidean", Variant.bracket_map, lambda ex: _octile(ex.goal),
      lambda ex, a: check_heuristic_admissible_on_grid(ex.grid, ex.goal, a, better_than="euclidean",
                                                       start=ex.start),
      'check_heuristic_admissible_on_grid(ex.grid, ex.goal, answer, better_than="euclidean", '
      "start=ex.start)"),
    E("05.3", "predict the work on an empty grid", Variant.empty_grid,
      lambda ex: _expansions(ex, "manhattan"),
      lambda ex, a: check_grid_expansions(ex.grid, ex.start, ex.goal, a, heuristic="manhattan"),
      'check_grid_expansions(ex.grid, ex.start, ex.goal, answer, heuristic="manhattan")'),
    E("05.4", "write it yourself: your A* on grids", Variant.bracket_map, lambda _: key_best_first,
      lambda ex, a: check_search(a, "astar", problems=_grid_checks(ex)),
      'check_search(my_grid_astar, "astar", problems=grid_checks)'),
    E("06.1", "the cost after a repair", Variant.replan_practice, _replan_cost,
      lambda ex, a: check_replan_cost(ex.grid, ex.robot, ex.goal, ex.blocked, a),
      "check_replan_cost(ex.grid, ex.robot, ex.goal, ex.blocked, answer)"),
    E("06.2", "the first RAISE state and its k", Variant.replan_practice, _first_raise,
      lambda ex, a: check_dstar_raise(ex.scenario, a), "check_dstar_raise(ex.scenario, answer)"),
    E("06.3", "when there is no way through", Variant.replan_cut_off, _replan_cost,
      lambda ex, a: check_replan_cost(ex.grid, ex.robot, ex.goal, ex.blocked, a),
      "check_replan_cost(ex.grid, ex.robot, ex.goal, ex.blocked, answer)"),
    E("07.1", "θ, θ̇, θ̈ at t", Variant.cubic_time, _values,
      lambda m, a: check_trajectory_values(*m, a), "check_trajectory_values(*m, answer)"),
    E("07.2", "the coefficients of a new move", Variant.cubic_move, _coefficients,
      lambda m, a: check_cubic_coefficients(*m, a), "check_cubic_coefficients(*move, answer)"),
    E("07.3", "its peak velocity", Variant.cubic_move, _peak,
      lambda m, a: check_peak_velocity(*m, a), "check_peak_velocity(*move, answer)"),
    E("07.4", "via velocities by the heuristic", Variant.via_points, _via,
      lambda via, a: check_via_velocities(*via, a, mode="heuristic"),
      'check_via_velocities(*via, answer, mode="heuristic")'),
    E("07.5", "write it yourself: your cubic", lambda v: None, lambda _: key_cubic,
      lambda _, a: check_cubic(a), "check_cubic(my_cubic)"),
    E("08.1", "your own crossing test", lambda v: None, lambda _: crosses,
      lambda _, a: check_segment_test(a), "check_segment_test(answer)"),
    E("08.2", "the shortest path round a fifth obstacle", Variant.roadmap_box, _roadmap_path,
      lambda ex, a: check_roadmap_path(ex.obstacles, ex.start, ex.goal, a),
      "check_roadmap_path(ex.obstacles, ex.start, ex.goal, answer)"),
    E("08.3", "which nodes a Manhattan-type h overestimates", Variant.roadmap_heuristic,
      lambda ex: _overestimates(ex.graph, "G", ex.heuristic),
      lambda ex, a: check_admissible(ex.graph, "G", a, heuristic=ex.heuristic),
      'check_admissible(ex.graph, "G", answer, heuristic=ex.heuristic)'),
)
del E


def _search_order(kind, ex):
    return (bfs if kind == "bfs" else dfs)(ex.graph, ex.start).expanded


def answer_key(student=None, exercises: Sequence[str] | None = None) -> list[Entry]:
    """The key for ``student`` (an id; None: from the environment, else the default variant)."""
    v = student if isinstance(student, Variant) else make_variant(student)
    wanted = set(exercises) if exercises else None
    out = []
    for ex in EXERCISES:
        if wanted is not None and ex.id not in wanted:
            continue
        data = ex.data(v)
        out.append(Entry(ex, v, data, ex.answer(data)))
    return out


# ---------------------------------------------------------------------- printing
def format_answer(answer) -> str:
    """An answer as the key prints it: paths ``A-C-D-F``, numbers by :func:`lecturekit._format.number`."""
    if callable(answer):
        return getattr(answer, "text", getattr(answer, "__name__", "a function"))
    if isinstance(answer, (set, frozenset)):
        return "{" + ", ".join(sorted(map(str, answer))) + "}" if answer else "{} (none)"
    if isinstance(answer, dict):
        return "{" + ", ".join(f"{k!r}: {format_answer(v)}" for k, v in answer.items()) + "}"
    if isinstance(answer, (list, tuple)):
        if answer and all(isinstance(x, list) for x in answer):  # a grid of numbers, a row a line
            rows = ["    " + " ".join(f"{x:3d}" for x in row) for row in answer]
            return "\n" + "\n".join(rows)
        if answer and all(isinstance(x, str) for x in answer):
            return "-".join(answer)
        inner = ", ".join(format_answer(x) for x in answer)
        return f"[{inner}]" if isinstance(answer, list) else f"({inner})"
    if isinstance(answer, (int, float)) and not isinstance(answer, bool):
        return "math.inf" if answer == math.inf else number(answer)
    return str(answer)


def _describe(data) -> str:
    if data is None:
        return ""
    if isinstance(data, int):
        return f"step {data}"
    if hasattr(data, "to_text"):
        return "the map " + " / ".join(data.to_text().splitlines())
    return repr(data)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m lecturekit.answers",
        description="Print the answer key of the exercises for a student's variant (instructors only).")
    parser.add_argument("--student", action="append", default=[],
                        help="the student id (repeat for several); default: LECTUREKIT_STUDENT or "
                             "JUPYTERHUB_USER, else the default variant")
    parser.add_argument("--exercise", action="append", default=[],
                        help="only these exercises, e.g. --exercise 02.1 (repeatable)")
    args = parser.parse_args(argv)
    known = {ex.id for ex in EXERCISES}
    unknown = [e for e in args.exercise if e not in known]
    if unknown:
        print(f"unknown exercise {unknown[0]!r}; the exercises are {', '.join(sorted(known))}",
              file=sys.stderr)
        return 2
    for student in args.student or [None]:
        v = make_variant(student)
        who = "the default variant (no student id)" if v.is_default else f"student {v.student!r}"
        print(f"Answer key for {who}")
        for entry in answer_key(v, args.exercise):
            note = f"  [{entry.note}]" if entry.note else ""
            print(f"{entry.exercise.id}  {entry.exercise.title}{note}")
            print(f"      answer: {format_answer(entry.answer)}")
        print()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
