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
import statistics
import time

from lecturekit.answers import key_best_first as student_best_first  # the key's own code, written
from lecturekit.answers import key_bfs as student_bfs  # as a student writes it
from lecturekit.answers import key_cubic as student_cubic
from lecturekit.answers import key_dfs as student_dfs
from lecturekit.exercises import check_cubic, check_search, mutants
from lecturekit.exercises.problems import search_problems

TARGET = 2.0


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
