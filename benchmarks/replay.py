"""Replay benchmark: what reading a large trace costs, at the first step and at the last.

Printed figures, not tests (``run.py --parts replay``, or on its own:
``python benchmarks/replay.py [--quick]``):

* **Stepping a 300² 8-connected Dijkstra** (the random 25 % map of the grid
  benchmark, corner to corner): ``state_at`` and ``sentence`` at steps near
  the first and near the last, in turns (each call lands far from the last
  one, and on a step not read recently: the cost of a jump); a cursor's
  ``next()``/``prev()`` near the end; ``sentence(k)`` for every k in order;
  what the checkpoints cost in memory against the trace itself.
* **A 1000² sweep** (4-connected Dijkstra over an empty 1000² map, no goal:
  a million expansions, five million events): the first read (``len``,
  ``bounds``, the first event, ``state_at(1)``, ``sentence(1)``) and the bytes
  per event of the trace (``tracemalloc``: the traced search against the
  untraced one, after the search and after the first read).
* **check_heuristic** on the 1000² random 25 % map, 4- and 8-connected.
"""

from __future__ import annotations

import gc
import statistics
import sys
import tracemalloc

import numpy as np
from scenarios import make_family, now

from lecturekit import GridMap
from lecturekit.search import check_heuristic, dijkstra

NEAR = 64  # steps near each end, visited in turn (more than a trace keeps decoded)


def _median_ms(fn, calls: int) -> float:
    times = []
    for i in range(calls):
        t0 = now()
        fn(i)
        times.append(now() - t0)
    return statistics.median(times) * 1e3


def stepping(size: int, repeats: int, say=print) -> dict:
    """``state_at``, ``sentence`` and a cursor at the first and the last steps."""
    sc = make_family("random25", size)
    grid = GridMap(sc.occupancy, 8)
    trace = dijkstra(grid, sc.start, sc.goal, trace=True).trace
    n = trace.n_steps
    t0 = now()
    len(trace), trace.bounds, trace.events[0], trace.state_at(1), trace.sentence(1)
    first_read = now() - t0
    t0 = now()
    trace.state_at(n)
    first_to_end = now() - t0
    near = min(NEAR, max(1, n // 4))
    calls = max(2 * near, 20 * repeats)

    def first(i):
        return 1 + (i // 2) % near

    def last(i):
        return n - (i // 2) % near

    def at(i):  # in turns: a step near the first, then one near the last
        return first(i) if i % 2 == 0 else last(i)

    state_times = {"first": [], "last": []}
    sentence_times = {"first": [], "last": []}
    for i in range(calls):
        k, end = at(i), ("first" if i % 2 == 0 else "last")
        t0 = now()
        trace.state_at(k)
        state_times[end].append(now() - t0)
    for i in range(calls):
        k, end = at(i), ("first" if i % 2 == 0 else "last")
        t0 = now()
        trace.sentence(k)
        sentence_times[end].append(now() - t0)
    cursor = trace.replay()
    cursor.goto(n - near)
    step_next = _median_ms(lambda i: cursor.next(), near - 1)
    step_prev = _median_ms(lambda i: cursor.prev(), near - 1)
    t0 = now()
    for k in range(n + 1):
        trace.sentence(k)
    every_sentence = now() - t0
    out = dict(size=size, steps=n, events=len(trace), first_read_s=first_read,
               first_replay_to_end_s=first_to_end,
               state_first_ms=statistics.median(state_times["first"]) * 1e3,
               state_last_ms=statistics.median(state_times["last"]) * 1e3,
               sentence_first_ms=statistics.median(sentence_times["first"]) * 1e3,
               sentence_last_ms=statistics.median(sentence_times["last"]) * 1e3,
               cursor_next_ms=step_next, cursor_prev_ms=step_prev,
               every_sentence_s=every_sentence, checkpoints=len(trace._checkpoints.marks))
    out.update(memory(grid, sc.start, sc.goal))
    say(f"  stepping {size}² 8-conn Dijkstra ({n:,} steps, {out['events']:,} events): "
        f"state_at first {out['state_first_ms']:.2f} ms, last {out['state_last_ms']:.2f} ms; "
        f"sentence first {out['sentence_first_ms']:.2f} ms, last {out['sentence_last_ms']:.2f} ms; "
        f"cursor next {step_next:.2f} ms, prev {step_prev:.2f} ms; every sentence "
        f"{every_sentence:.2f} s; {out['checkpoints']} checkpoints "
        f"{out['checkpoint_mb']:.1f} MB vs trace {out['trace_mb']:.1f} MB")
    return out


def _now_bytes() -> int:
    gc.collect()
    return tracemalloc.get_traced_memory()[0]


def _traced_bytes(search):
    """``(bytes of search(trace=True)'s result beyond search()'s, the traced result)``,
    with tracemalloc running (the caller stops it)."""
    tracemalloc.start()
    m0 = _now_bytes()
    plain = search(False)
    plain_bytes = _now_bytes() - m0
    del plain
    m1 = _now_bytes()
    traced = search(True)
    return _now_bytes() - m1 - plain_bytes, traced, m1 + plain_bytes


def memory(grid, start, goal) -> dict:
    """The trace's bytes, and those of the checkpoints once every step was replayed."""
    size, traced, _ = _traced_bytes(lambda t: dijkstra(grid, start, goal, trace=t))
    trace = traced.trace
    before = _now_bytes()
    len(trace)
    indexed = _now_bytes()
    trace.state_at(trace.n_steps)
    trace._reader = None  # (the replay's own state is the last state's, not a checkpoint's)
    replayed = _now_bytes()
    tracemalloc.stop()
    nodes = len(trace._nodes) * 110  # the decoded nodes: a tuple and a dict entry each, about
    checkpoints = replayed - indexed - nodes
    return dict(trace_mb=size / 1e6, index_mb=(indexed - before) / 1e6,
                checkpoint_mb=checkpoints / 1e6, nodes_mb=nodes / 1e6,
                checkpoints_vs_trace=checkpoints / size)


def sweep(size: int, say=print) -> dict:
    """The first read and the bytes per event of a full sweep's trace (a million
    expansions at 1000²)."""
    grid = GridMap(np.zeros((size, size), dtype=bool), 4)
    t0 = now()
    r = dijkstra(grid, (0, 0), trace=True)
    search_s = now() - t0
    trace = r.trace
    t0 = now()
    events = len(trace)
    trace.bounds, trace.events[0], trace.state_at(1), trace.sentence(1)
    first_read = now() - t0
    expansions, records = r.expansions, len(trace.raw)
    del r, trace
    size_b, traced, start = _traced_bytes(lambda t: dijkstra(grid, (0, 0), trace=t))
    trace = traced.trace
    len(trace), trace.bounds, trace.events[0], trace.state_at(1), trace.sentence(1)
    read_b = _now_bytes() - start
    tracemalloc.stop()
    out = dict(size=size, expansions=expansions, events=events, records=records,
               search_s=search_s, first_read_s=first_read,
               bytes_per_event_search=size_b / events, bytes_per_event_read=read_b / events)
    say(f"  sweep {size}² 4-conn Dijkstra: {expansions:,} expansions, {events:,} events; "
        f"first read {first_read:.2f} s; {out['bytes_per_event_search']:.0f} bytes/event after "
        f"the search, {out['bytes_per_event_read']:.0f} after the first read")
    return out


def heuristic_check(size: int, repeats: int, say=print) -> list[dict]:
    sc = make_family("random25", size)
    out = []
    for conn in (4, 8):
        grid = GridMap(sc.occupancy, conn)
        times = []
        for _ in range(max(1, min(repeats, 3))):
            gc.collect()
            t0 = now()
            report = check_heuristic(grid, sc.goal)
            times.append(now() - t0)
        out.append(dict(size=size, connectivity=conn, seconds=statistics.median(times),
                        cells=len(report.h), admissible=report.admissible,
                        consistent=report.consistent))
        say(f"  check_heuristic {size}² {conn}-conn: {out[-1]['seconds']:.2f} s "
            f"({len(report.h):,} cells)")
    return out


def run(repeats: int, *, quick: bool = False, say=print) -> dict:
    say("\nreplay:")
    step = stepping(40 if quick else 300, repeats, say)
    big = sweep(60 if quick else 1000, say)
    checks = heuristic_check(60 if quick else 1000, repeats, say)
    return dict(stepping=step, sweep=big, check_heuristic=checks,
                targets=_targets(step, big, checks, quick),
                markdown=_markdown(step, big, checks))


def _targets(step: dict, big: dict, checks: list, quick: bool) -> list[dict]:
    def add(what, value, ok, unit):
        out.append(dict(target=what, measured=value, unit=unit, met=bool(ok)))

    out: list[dict] = []
    at = "" if not quick else f" (measured at {step['size']}², {big['size']}²)"
    for name in ("state", "sentence"):
        first, last = step[f"{name}_first_ms"], step[f"{name}_last_ms"]
        word = "state_at" if name == "state" else "sentence"
        add(f"{word} at the last step of a 300² 8-conn Dijkstra ≤ 100 ms{at}", last,
            last <= 100, "ms")
        add(f"{word}: last step within 3× of the first{at}", last / max(first, 1e-9),
            last <= 3 * first, "×")
    add(f"checkpoints ≤ the trace's own size{at}", step["checkpoints_vs_trace"],
        step["checkpoints_vs_trace"] <= 1, "× the trace")
    add(f"1000² sweep: first read ≤ 2 s{at}", big["first_read_s"] * 1e3,
        big["first_read_s"] <= 2, "ms")
    add(f"1000² sweep: ≤ 150 bytes per event after the first read{at}",
        big["bytes_per_event_read"], big["bytes_per_event_read"] <= 150, " B")
    for c in checks:
        add(f"check_heuristic 1000² {c['connectivity']}-conn ≤ 1 s{at}", c["seconds"] * 1e3,
            c["seconds"] <= 1, "ms")
    return out


def _markdown(step: dict, big: dict, checks: list) -> list[str]:
    s = step
    lines = [
        f"Stepping the trace of a {s['size']}² 8-connected Dijkstra (random 25 % map, corner to "
        f"corner: {s['steps']:,} steps, {s['events']:,} events).  Each `state_at`/`sentence` "
        "call jumps between a step near the first and one near the last, never one read "
        "recently: the cost of a jump.",
        "",
        "| | near the first step | near the last step |",
        "|---|---:|---:|",
        f"| `state_at(k)` | {s['state_first_ms']:.2f} ms | {s['state_last_ms']:.2f} ms |",
        f"| `sentence(k)` | {s['sentence_first_ms']:.2f} ms | {s['sentence_last_ms']:.2f} ms |",
        f"| cursor `next()` / `prev()` | | {s['cursor_next_ms']:.2f} / "
        f"{s['cursor_prev_ms']:.2f} ms |",
        "",
        f"First read (`len`, `bounds`, `events[0]`, `state_at(1)`, `sentence(1)`): "
        f"{s['first_read_s'] * 1e3:.1f} ms; the first `state_at` of the last step (replaying "
        f"all, leaving {s['checkpoints']} checkpoints): {s['first_replay_to_end_s'] * 1e3:.0f} ms; "
        f"`sentence(k)` for every k in order: {s['every_sentence_s']:.2f} s.  Memory: the trace "
        f"{s['trace_mb']:.1f} MB (+ {s['index_mb']:.1f} MB index), the checkpoints "
        f"{s['checkpoint_mb']:.1f} MB ({s['checkpoints_vs_trace']:.2f}× the trace), the decoded "
        f"nodes every state shares about {s['nodes_mb']:.1f} MB.",
        "",
        f"A {big['size']}² sweep (4-connected Dijkstra, empty map, no goal): "
        f"{big['expansions']:,} expansions, {big['events']:,} events, {big['records']:,} records; "
        f"search {big['search_s']:.1f} s; first read {big['first_read_s']:.2f} s; "
        f"{big['bytes_per_event_search']:.0f} bytes per event after the search, "
        f"{big['bytes_per_event_read']:.0f} after the first read.",
        "",
        "`check_heuristic` (default heuristic, goal in the far corner): " + "; ".join(
            f"{c['size']}² {c['connectivity']}-conn {c['seconds']:.2f} s ({c['cells']:,} cells)"
            for c in checks) + ".",
    ]
    return lines


if __name__ == "__main__":
    quick = "--quick" in sys.argv
    result = run(1 if quick else 5, quick=quick)
    print("\n".join(result["markdown"]))
