"""How long ``check_search`` and ``check_cubic`` take on a student's own function.

Not a test: run ``python benchmarks/student_code.py`` and read the table.
Target: checking one correct pure-Python search on all of its problems (the
lecture's graphs and the hidden variants) in at most 2 s.  The time includes
the time limit's tracer, which slows the student's code while it runs
(:mod:`lecturekit.exercises.safety`).  Wrong functions cost more: the
checker then also runs its wrong variants to name the mistake.
"""

from __future__ import annotations

import argparse
import heapq
import math
import statistics
import time
from collections import deque

from lecturekit.exercises import check_cubic, check_search, mutants
from lecturekit.exercises.problems import search_problems

TARGET = 2.0


def _back(parent, node):
    path = [node]
    while parent[path[-1]] is not None:
        path.append(parent[path[-1]])
    return path[::-1]


def student_best_first(problem):
    """Dijkstra / A* as a student writes it: dicts and a heap, pushes recorded."""
    start, goal = problem.start, problem.goal
    g, parent, closed = {start: 0.0}, {start: None}, set()
    heap, n = [(problem.h(start), 0, start)], 1
    problem.push(start, 0.0)
    while heap:
        _, _, u = heapq.heappop(heap)
        if u in closed:
            continue
        closed.add(u)
        problem.expand(u)
        if u == goal:
            return _back(parent, u)
        for v, cost in problem.neighbors(u):
            if v not in closed and g[u] + cost < g.get(v, math.inf):
                g[v] = g[u] + cost
                parent[v] = u
                heapq.heappush(heap, (g[v] + problem.h(v), n, v))
                n += 1
                problem.push(v, g[v])
    return None


def student_bfs(problem):
    frontier, parent = deque([problem.start]), {problem.start: None}
    while frontier:
        u = frontier.popleft()
        problem.expand(u)
        if u == problem.goal:
            return _back(parent, u)
        for v, _ in problem.neighbors(u):
            if v not in parent:
                parent[v] = u
                frontier.append(v)
                problem.push(v)
    return None


def student_dfs(problem):
    visited = set()

    def go(u):
        visited.add(u)
        problem.expand(u)
        if u == problem.goal:
            return [u]
        for v, _ in problem.neighbors(u):
            if v not in visited:
                rest = go(v)
                if rest:
                    return [u] + rest
        return None

    return go(problem.start)


def student_cubic(theta0, thetaf, tf):
    d = thetaf - theta0
    return theta0, 0.0, 3 * d / tf**2, -2 * d / tf**3


def timed(fn, repeats: int) -> tuple[float, object]:
    times, out = [], None
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5, help="timed runs per figure (median)")
    args = parser.parse_args(argv)
    check_search(student_bfs, "bfs")  # build the problems once (cached), import everything
    rows = []
    for name, fn, algorithm in (("BFS", student_bfs, "bfs"), ("DFS (recursive)", student_dfs, "dfs"),
                                ("Dijkstra", student_best_first, "dijkstra"),
                                ("A*", student_best_first, "astar")):
        seconds, fb = timed(lambda fn=fn, a=algorithm: check_search(fn, a), args.repeats)
        assert fb.correct, str(fb)
        rows.append((f"correct {name}", len(search_problems(algorithm)), seconds))
    seconds, fb = timed(lambda: check_cubic(student_cubic), args.repeats)
    assert fb.correct, str(fb)
    rows.append(("correct cubic", 10, seconds))
    for m in (mutants.g_never_lowered, mutants.costs_ignored):
        seconds, fb = timed(lambda m=m: check_search(m, "dijkstra"), args.repeats)
        rows.append((f"wrong Dijkstra ({fb.misconception})", len(search_problems("dijkstra")), seconds))
    print(f"{'function checked':45s} {'problems':>8s} {'median s':>9s}")
    for label, n, seconds in rows:
        print(f"{label:45s} {n:8d} {seconds:9.3f}")
    worst = max(s for label, _, s in rows if label.startswith("correct"))
    verdict = "within" if worst <= TARGET else "OVER"
    print(f"slowest correct check: {worst:.3f} s ({verdict} the {TARGET:g} s target)")
    return 0 if worst <= TARGET else 1


if __name__ == "__main__":
    raise SystemExit(main())
