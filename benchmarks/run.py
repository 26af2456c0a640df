"""Benchmark lecturekit's grid searches against networkx, python-pathfinding and pyastar2d.

Run from the repository root, in a venv that has ``environment.txt`` and
``benchmarks/requirements.txt`` installed::

    python benchmarks/run.py                      # every map family; all parts
    python benchmarks/run.py --quick              # a tiny smoke run (seconds)
    python benchmarks/run.py --sizes 300 --families random25 --parts grid,trace

Every path any planner returns is checked cell by cell (real moves, free
cells, start and goal right) and for optimality (its cost equals lecturekit
Dijkstra's and networkx Dijkstra's within 1e-9; BFS: the fewest moves of an
independent BFS).  One wrong path and the script exits with status 1.
Timings are medians of ``--repeats`` runs; they are figures for this
machine, not tests.
"""

from __future__ import annotations

import argparse
import gc
import importlib.metadata
import json
import math
import os
import platform
import subprocess
import sys
import time
import tracemalloc
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
from scenarios import (
    CLOCK,
    FAMILIES,
    SQRT2,
    Scenario,
    WrongPath,
    fewest_moves,
    make_family,
    now,
    path_cost,
    require_equal,
    timed,
    timed_pair,
)

from lecturekit import GridMap
from lecturekit.search import astar, bfs, dijkstra

HERE = Path(__file__).resolve().parent
PARTS = ("grid", "trace", "replay", "replan", "widgets")


@dataclass
class Row:
    """One planner on one map: times in seconds, the path it returned."""

    size: int
    connectivity: int
    impl: str
    search_s: float | None = None
    build_s: float | None = None  # building the planner's graph or grid (None: nothing to build)
    expansions: int | None = None
    cost: float | None = None
    note: str = ""
    path: list = field(default_factory=list, repr=False)
    optimal: bool = True  # must the cost equal the optimum? (BFS: fewest moves instead)
    reset_s: float | None = None  # a per-query reset the planner needs (not in search_s)
    family: str = "random25"  # the map family (scenarios.FAMILIES)

    @property
    def total_s(self) -> float | None:
        if self.search_s is None:
            return None
        return self.search_s + (self.build_s or 0.0)

    @property
    def rate(self) -> float | None:
        if self.expansions is None or not self.search_s:
            return None
        return self.expansions / self.search_s

    def as_dict(self) -> dict:
        d = asdict(self)
        d.pop("path")
        d.update(total_s=self.total_s, expansions_per_s=self.rate)
        return d


# ---------------------------------------------------------------------------- peers
def octile(dr: int, dc: int) -> float:
    return max(dr, dc) + (SQRT2 - 1.0) * min(dr, dc)


def lecturekit_rows(sc: Scenario, conn: int, repeats: int) -> list[Row]:
    build_s, grid = timed(lambda: GridMap(sc.occupancy, conn), repeats)
    rows = []
    for name, search in (("bfs", bfs), ("dijkstra", dijkstra), ("astar", astar)):
        t, r = timed(lambda search=search: search(grid, sc.start, sc.goal), repeats)
        rows.append(Row(sc.size, conn, f"lecturekit {name}", t, build_s, r.expansions, r.cost,
                        path=r.path, optimal=name != "bfs"))
    return rows


def networkx_graph(occ: np.ndarray, conn: int):
    """The free cells as a networkx graph, edges built with numpy (no lecturekit)."""
    import networkx as nx

    free = ~occ
    G = nx.Graph()
    G.add_nodes_from(zip(*(a.tolist() for a in np.nonzero(free))))
    # (mask over (r, c), first cell's offset, second cell's offset, weight)
    blocks = [(free[:, :-1] & free[:, 1:], (0, 0), (0, 1), 1.0),  # (r, c) - (r, c+1)
              (free[:-1, :] & free[1:, :], (0, 0), (1, 0), 1.0)]  # (r, c) - (r+1, c)
    if conn == 8:
        square = free[:-1, :-1] & free[:-1, 1:] & free[1:, :-1] & free[1:, 1:]
        # a diagonal needs all four cells of its 2x2 square free (no corner cutting)
        blocks += [(square, (0, 0), (1, 1), SQRT2),  # (r, c) - (r+1, c+1)
                   (square, (0, 1), (1, 0), SQRT2)]  # (r, c+1) - (r+1, c)
    for mask, (ar, ac), (br, bc), w in blocks:
        rr, cc = (a.tolist() for a in np.nonzero(mask))
        G.add_weighted_edges_from(((r + ar, c + ac), (r + br, c + bc), w) for r, c in zip(rr, cc))
    return G


def networkx_rows(sc: Scenario, conn: int, repeats: int) -> list[Row]:
    try:
        import networkx as nx
    except ImportError:
        return [Row(sc.size, conn, "networkx astar_path", note="networkx not installed: skipped")]
    t0 = now()
    G = networkx_graph(sc.occupancy, conn)
    build_s = now() - t0
    (gr, gc_) = sc.goal

    if conn == 4:
        def h(u, _goal):
            return abs(u[0] - gr) + abs(u[1] - gc_)
    else:
        def h(u, _goal):
            return octile(abs(u[0] - gr), abs(u[1] - gc_))

    def astar_path(w):
        return nx.astar_path(G, sc.start, sc.goal, heuristic=h, weight=w)

    t, path = timed(lambda: astar_path("weight"), repeats)
    # networkx does not report its expansions: count them in one more (untimed) run,
    # as the distinct nodes whose edges it weighed, plus the goal
    expanded = set()

    def counting(u, _v, d):
        expanded.add(u)
        return d["weight"]

    astar_path(counting)
    rows = [Row(sc.size, conn, "networkx astar_path", t, build_s, len(expanded) + 1, path=path,
                note="build: a networkx graph from numpy edge lists (timed once); expansions "
                     "counted in an extra untimed run")]

    def bfs_path():  # one-directional BFS (nx.shortest_path would search from both ends)
        parent = {sc.start: None}
        for u, v in nx.bfs_edges(G, sc.start):
            parent[v] = u
            if v == sc.goal:
                break
        path = [sc.goal] if sc.goal in parent else []
        while path and parent[path[-1]] is not None:
            path.append(parent[path[-1]])
        return path[::-1], len(set(parent.values()) - {None})

    t, (path, parents) = timed(bfs_path, repeats)
    rows.append(Row(sc.size, conn, "networkx bfs_edges", t, build_s, parents, path=path,
                    optimal=False, note="BFS: nx.bfs_edges from the start until the goal is "
                    "reached; expansions = the nodes whose edges it listed"))
    # the independent optimum (dijkstra_path would also copy a path list per relaxation)
    t, length = timed(lambda: nx.dijkstra_path_length(G, sc.start, sc.goal, weight="weight"),
                      min(repeats, 3))
    rows.append(Row(sc.size, conn, "networkx dijkstra_path_length", t, build_s, None, length,
                    note="the reference optimum (a cost, no path)"))
    return rows


def pathfinding_rows(sc: Scenario, conn: int, repeats: int) -> list[Row]:
    impl = "python-pathfinding A*"
    try:
        from pathfinding.core.diagonal_movement import DiagonalMovement
        from pathfinding.core.grid import Grid
        from pathfinding.finder.a_star import AStarFinder
        from pathfinding.finder.breadth_first import BreadthFirstFinder
    except ImportError:
        return [Row(sc.size, conn, impl, note="pathfinding not installed "
                    "(pip install -r benchmarks/requirements.txt): skipped")]
    t0 = now()
    grid = Grid(matrix=(~sc.occupancy).astype(np.int8).tolist())  # 1 walkable, 0 blocked
    build_s = now() - t0
    # only_when_no_obstacle: a diagonal needs both side cells free, as in lecturekit
    moves = DiagonalMovement.never if conn == 4 else DiagonalMovement.only_when_no_obstacle
    rows = []
    for name, finder in ((impl, AStarFinder(diagonal_movement=moves)),
                         ("python-pathfinding BFS", BreadthFirstFinder(diagonal_movement=moves))):
        times, reset = [], []
        for _ in range(max(1, repeats)):
            t0 = now()
            grid.cleanup()  # pathfinding keeps search state in its nodes: reset all of them
            grid.dirty = False
            reset.append(now() - t0)
            t0 = now()
            nodes, runs = finder.find_path(grid.node(sc.start[1], sc.start[0]),  # (x=col, y=row)
                                           grid.node(sc.goal[1], sc.goal[0]), grid)
            times.append(now() - t0)
        rows.append(Row(sc.size, conn, name, float(np.median(times)), build_s, runs,
                        path=[(n.y, n.x) for n in nodes], reset_s=float(np.median(reset)),
                        optimal=name == impl,
                        note="expansions = its heap pops; it must reset every node before each "
                             "query (grid.cleanup, O(cells)): that time is listed below, not "
                             "counted"))
    del grid
    return rows


def pyastar2d_rows(sc: Scenario, conn: int, repeats: int) -> list[Row]:
    impl = "pyastar2d (C++)"
    try:
        import pyastar2d
    except ImportError:
        return [Row(sc.size, conn, impl, note="pyastar2d not installed: skipped")]
    if conn == 8:
        return [Row(sc.size, conn, impl, note="skipped: its diagonal moves cost the cell's weight "
                    "(1, not √2) and cut corners, and neither can be changed (4-connected only)")]
    build_s, weights = timed(lambda: np.where(sc.occupancy, np.inf, 1.0).astype(np.float32), repeats)
    t, path = timed(lambda: pyastar2d.astar_path(weights, sc.start, sc.goal, allow_diagonal=False),
                    repeats)
    return [Row(sc.size, conn, impl, t, build_s, None, path=[] if path is None else path.tolist(),
                note="build: the float32 weight array; expansions not reported")]


# ---------------------------------------------------------------------------- checks
def check_rows(sc: Scenario, conn: int, rows: list[Row]) -> float:
    """Every path real and optimal; return the optimum.  Raises :class:`WrongPath`."""
    by = {r.impl: r for r in rows}
    ref = by["lecturekit dijkstra"]
    optimum = path_cost(sc.occupancy, conn, ref.path, sc.start, sc.goal, ref.impl)
    nxd = by.get("networkx dijkstra_path_length")
    if nxd is not None and nxd.search_s is not None:
        require_equal(optimum, nxd.cost, "lecturekit dijkstra's cost vs networkx dijkstra's")
    moves = sc.moves4 if conn == 4 else fewest_moves(sc.occupancy, 8, sc.start, sc.goal)
    for r in rows:
        if r.search_s is None or r is nxd:
            continue
        cost = path_cost(sc.occupancy, conn, r.path, sc.start, sc.goal, f"{r.impl} ({conn}-conn)")
        if r.cost is not None:
            require_equal(r.cost, cost, f"{r.impl}: reported cost vs its path's cost")
        r.cost = cost
        if r.optimal:
            require_equal(cost, optimum, f"{r.impl} ({conn}-conn) path cost")
        elif len(r.path) - 1 != moves:
            raise WrongPath(f"{r.impl} ({conn}-conn): {len(r.path) - 1} moves, "
                            f"the fewest are {moves}")
    return optimum


# ---------------------------------------------------------------------------- trace cost
def trace_rows(sc: Scenario, conn: int, repeats: int, algorithms) -> list[dict]:
    grid = GridMap(sc.occupancy, conn)
    out = []
    for name, search in (("bfs", bfs), ("dijkstra", dijkstra), ("astar", astar)):
        if name not in algorithms:
            continue
        t_off, t_on, plain, traced = timed_pair(
            lambda search=search: search(grid, sc.start, sc.goal),
            lambda search=search: search(grid, sc.start, sc.goal, trace=True), repeats)
        if traced.path != plain.path or traced.expanded != plain.expanded:
            raise WrongPath(f"{name} with trace=True took a different path or expansion order")
        events, records = len(traced.trace), len(traced.trace.raw)  # (keeps are not recorded)
        del traced
        gc.collect()
        # memory: peak of the same search without and with the recorder
        tracemalloc.start()
        search(grid, sc.start, sc.goal)
        peak_off = tracemalloc.get_traced_memory()[1]
        tracemalloc.reset_peak()
        r = search(grid, sc.start, sc.goal, trace=True)
        peak_on = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        del r
        out.append(dict(size=sc.size, connectivity=conn, algorithm=name, off_s=t_off, on_s=t_on,
                        ratio=t_on / t_off, events=events, records=records,
                        peak_off_b=peak_off, peak_on_b=peak_on,
                        bytes_per_event=(peak_on - peak_off) / max(events, 1)))
    return out


# ---------------------------------------------------------------------------- output
def fmt_ms(s) -> str:
    return "—" if s is None else f"{s * 1e3:,.1f}"


def fmt_int(x) -> str:
    return "—" if x is None else f"{x:,.0f}"


def fmt_x(x) -> str:
    return "—" if x is None or not math.isfinite(x) else f"{x:.1f}×"


def grid_table(rows: list[Row]) -> list[str]:
    """One family's rows: every planner on every map size and move rule."""
    notes: dict[str, int] = {}
    lines = ["| map | conn | planner | search ms | build ms | search+build ms | expansions "
             "| expansions/s | search vs lk A* | search+build vs lk A* |",
             "|---|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lk = next(x for x in rows if x.size == r.size and x.connectivity == r.connectivity
                  and x.impl == "lecturekit astar")
        rs = None if r.search_s is None else r.search_s / lk.search_s
        rt = None if r.search_s is None else r.total_s / lk.total_s
        name = r.impl
        if r.note:
            name += f" [{notes.setdefault(r.note, len(notes) + 1)}]"
        lines.append(f"| {r.size}² | {r.connectivity} | {name} | {fmt_ms(r.search_s)} | "
                     f"{fmt_ms(r.build_s)} | {fmt_ms(r.total_s)} | {fmt_int(r.expansions)} | "
                     f"{fmt_int(r.rate)} | {fmt_x(rs)} | {fmt_x(rt)} |")
    lines.append("")
    lines += [f"[{k}] {note}  " for note, k in notes.items()]
    resets = [r for r in rows if r.reset_s is not None]
    if resets:
        lines.append("Per-query resets: " + ", ".join(
            f"{r.impl} {r.size}² {r.connectivity}-conn {fmt_ms(r.reset_s)} ms" for r in resets)
            + ".  ")
    lines.append("lecturekit's build is `GridMap(occupancy, connectivity)`; its searches take "
                 "the same grid each time (nothing to reset between queries).")
    return lines


def family_summary(rows: list[Row]) -> list[str]:
    """Each family at its largest map: A* against the peers, and the rates."""
    lines = ["| family | map | A* 4-conn exp/s | × networkx | × pyastar2d (slower) | "
             "A* 8-conn exp/s | × networkx | BFS 4 / 8-conn nodes/s | expansions A* 4 / 8 "
             "(lk, networkx) |", "|---|---|---:|---:|---:|---:|---:|---:|---|"]
    for family in dict.fromkeys(r.family for r in rows):
        here = [r for r in rows if r.family == family]
        n = max(r.size for r in here)

        def get(impl, conn, n=n, here=here):
            return next((r for r in here if r.size == n and r.connectivity == conn
                         and r.impl == impl and r.search_s is not None), None)

        cells = []
        for conn in (4, 8):
            a, nx_a = get("lecturekit astar", conn), get("networkx astar_path", conn)
            cells.append(fmt_int(a.rate) if a else "—")
            cells.append(fmt_x(nx_a.search_s / a.search_s) if a and nx_a else "—")
            if conn == 4:
                pa = get("pyastar2d (C++)", 4)
                cells.append(fmt_x(a.search_s / pa.search_s) if a and pa else "—")
        b4, b8 = get("lecturekit bfs", 4), get("lecturekit bfs", 8)
        cells.append(f"{fmt_int(b4.rate if b4 else None)} / {fmt_int(b8.rate if b8 else None)}")
        exp = []
        for conn in (4, 8):
            a, nx_a = get("lecturekit astar", conn), get("networkx astar_path", conn)
            exp.append(f"{fmt_int(a.expansions if a else None)}, "
                       f"{fmt_int(nx_a.expansions if nx_a else None)}")
        cells.append(" / ".join(exp))
        lines.append(f"| {family} | {n}² | " + " | ".join(cells) + " |")
    return lines


def trace_table(rows: list[dict]) -> list[str]:
    lines = ["| map | conn | search | trace=False ms | trace=True ms | ratio | events "
             "| records | extra bytes/event |", "|---|---|---|---:|---:|---:|---:|---:|---:|"]
    for t in rows:
        lines.append(f"| {t['size']}² | {t['connectivity']} | {t['algorithm']} | {fmt_ms(t['off_s'])} | "
                     f"{fmt_ms(t['on_s'])} | {t['ratio']:.2f} | {fmt_int(t['events'])} | "
                     f"{fmt_int(t.get('records'))} | {t['bytes_per_event']:.0f} |")
    lines.append("")
    lines.append("*events* are what `Trace.events` replays; *records* what the search stored "
                 "while it ran (a move that changes nothing, a keep, is written in when the "
                 "events are read, not recorded).  Memory is the `tracemalloc` peak of the "
                 "traced search minus the untraced one.")
    return lines


def targets(rows: list[Row], trace: list[dict], replan: dict | None, builds: dict,
            replay: dict | None = None) -> list[dict]:
    """Each target: what it asks, the measured value, met or not (per map family for
    the searches' speed, at the family's largest map)."""
    out = []

    def add(what, value, ok, unit=""):
        out.append(dict(target=what, measured=value, unit=unit,
                        met=None if ok is None else bool(ok)))

    for family in dict.fromkeys(r.family for r in rows):
        here = [r for r in rows if r.family == family]
        sizes = sorted({r.size for r in here})
        n = 1000 if 1000 in sizes else sizes[-1]
        at = f"{family} {n}²"

        def get(impl, conn, n=n, here=here):
            return next((r for r in here if r.size == n and r.connectivity == conn
                         and r.impl == impl and r.search_s is not None), None)

        for conn in (4, 8):
            a = get("lecturekit astar", conn)
            if a is None:
                continue
            nxa = get("networkx astar_path", conn)
            if nxa:
                want = 5 if conn == 4 else 2.5
                add(f"{at}: A* {conn}-conn ≥ {want}× networkx astar_path, search only",
                    nxa.search_s / a.search_s, nxa.search_s / a.search_s >= want, "×")
                if conn == 4 and family == "random25":
                    add(f"{at}: A* 4-conn ≥ 20× networkx counting its graph build",
                        nxa.total_s / a.total_s, nxa.total_s / a.total_s >= 20, "×")
            pf = get("python-pathfinding A*", conn)
            if pf and family == "random25":
                add(f"{at}: A* {conn}-conn ahead of python-pathfinding (search)",
                    pf.search_s / a.search_s, pf.search_s > a.search_s, "×")
            pa = get("pyastar2d (C++)", conn)
            if pa:
                add(f"{at}: A* 4-conn within 15× of pyastar2d", a.search_s / pa.search_s,
                    a.search_s / pa.search_s <= 15, "× slower")
            add(f"{at}: A* {conn}-conn ≥ 300 000 expansions/s", a.rate, a.rate >= 300_000, "/s")
            d = get("lecturekit dijkstra", conn)
            if d and family == "random25":
                add(f"{at}: Dijkstra {conn}-conn ≥ 500 000 expansions/s", d.rate,
                    d.rate >= 500_000, "/s")
            b = get("lecturekit bfs", conn)
            if b:
                add(f"{at}: BFS {conn}-conn ≥ 1 500 000 nodes/s", b.rate, b.rate >= 1_500_000,
                    "/s")
    for (size, conn), s in sorted(builds.items()):
        if size == 1000:
            add(f"GridMap 1000² {conn}-conn build ≤ 50 ms", s * 1e3, s <= 0.050, "ms")
    if trace:
        worst = max(trace, key=lambda t: t["ratio"])
        add(f"trace=True ≤ 2× trace=False (worst: {worst['algorithm']} {worst['size']}² "
            f"{worst['connectivity']}-conn)", worst["ratio"], worst["ratio"] <= 2, "×")
        # linear: for each search and move rule, bytes per event stay the same as the map grows
        per: dict = {}
        for t in trace:
            if t["events"] > 1000:
                per.setdefault((t["algorithm"], t["connectivity"]), []).append(t["bytes_per_event"])
        spreads = [max(v) / min(v) for v in per.values() if len(v) > 1]
        if spreads:
            spread = max(spreads)
            add("trace memory linear in events (bytes/event, max/min over map sizes)", spread,
                spread <= 1.5, "×")
    if replay:
        out.extend(replay.get("targets", []))
    if replan:
        out.extend(replan.get("targets", []))
    return out


# ---------------------------------------------------------------------------- widget steps
WIDGET_SCRIPTS = ("widget_steps.py", "widget_steps_trajectory.py")


def widget_report(say=print) -> dict:
    """The widget step timings: the two widget scripts, each in a fresh interpreter
    (matplotlib's Agg backend, no browser), their tables as printed."""
    out = {}
    for script in WIDGET_SCRIPTS:
        say(f"\nwidgets: {script}")
        p = subprocess.run([sys.executable, str(HERE / script)], capture_output=True, text=True,
                           check=False, cwd=HERE.parent)
        if p.returncode != 0:
            raise RuntimeError(f"{script} failed (exit {p.returncode}):\n{p.stderr}")
        say(p.stdout.rstrip())
        out[script] = p.stdout.rstrip()
    text = "\n".join(out.values())
    out["met"] = "all within target" in text and "target < 200 ms: met" in text
    return out


def widget_markdown(report: dict) -> list[str]:
    body = "\n".join(report[s] for s in WIDGET_SCRIPTS)
    return ["Kernel-side time per step: a \"next\" click on a step not shown before and on one "
            "seen before (`benchmarks/widget_steps.py`), a slider change of the trajectory "
            "widgets (`benchmarks/widget_steps_trajectory.py`); each script runs in a fresh "
            "interpreter, wall-clock time.  Targets: 100 ms per step on the lecture graphs, "
            "200 ms on a 50×50 grid and for the arm.  The browser round trip comes on top: "
            "the browser tests measure the Dijkstra table stepper's click-to-DOM latency in "
            "JupyterLab (`tests/browser`).", "", "```", body, "```"]


def targets_table(tgts: list[dict]) -> list[str]:
    lines = ["| target | measured | met |", "|---|---:|---|"]
    for t in tgts:
        v = t["measured"]
        if v is None:
            val = "—"
        elif t["unit"] == "/s":
            val = f"{v:,.0f}/s"
        elif t["unit"] == "ms":
            val = f"{v:.1f} ms"
        elif t["unit"] == "µs":
            val = f"{v:.1f} µs"
        elif t["unit"] == " B":
            val = f"{v:.0f} B"
        else:
            val = f"{v:.2f}{t['unit']}"
        met = "—" if t["met"] is None else ("yes" if t["met"] else "**no**")
        lines.append(f"| {t['target']} | {val} | {met} |")
    return lines


def machine() -> dict:
    def version(p):
        try:
            return importlib.metadata.version(p)
        except importlib.metadata.PackageNotFoundError:
            return None

    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(ln.split(":", 1)[1].strip() for ln in f if ln.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return dict(python=platform.python_version(), platform=platform.platform(), cpu=cpu,
                cores=os.cpu_count(),
                versions={p: version(p) for p in ("lecturekit", "numpy", "networkx", "pathfinding",
                                                  "pyastar2d")})


# ---------------------------------------------------------------------------- main
def parse(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sizes", default="100,300,1000",
                   help="square map sides of the first family, comma-separated "
                        "(default 100,300,1000)")
    p.add_argument("--families", default=",".join(FAMILIES),
                   help=f"map families, comma-separated from {','.join(FAMILIES)} (default: all)")
    p.add_argument("--family-sizes", default="1000",
                   help="map sides of the other families (default 1000)")
    p.add_argument("--seed", type=int, default=0,
                   help="added to each family's first seed (default 0)")
    p.add_argument("--repeats", type=int, default=5, help="timed runs per figure, median (default 5)")
    p.add_argument("--json", metavar="OUT", help="write every figure as JSON")
    p.add_argument("--markdown", metavar="OUT", help="write the summary as Markdown")
    p.add_argument("--quick", action="store_true",
                   help="smoke run: sizes 20,40 (other families 20), one repeat, small maps")
    p.add_argument("--parts", default=None,
                   help=f"which parts to run, comma-separated from {','.join(PARTS)} "
                        "(default: all; with --quick all but widgets)")
    p.add_argument("--replan-sizes", default="100,300", help="navigation episode map sides")
    p.add_argument("--trace-max", type=int, default=300,
                   help="largest map side for the BFS/Dijkstra trace runs (A* runs on all)")
    p.add_argument("--clock", choices=("cpu", "wall"), default="cpu",
                   help="cpu: time.process_time, immune to other load (default); wall: perf_counter")
    p.add_argument("--self-test", action="store_true",
                   help="corrupt one returned path to prove the checks catch it (exits 1)")
    a = p.parse_args(argv)
    if a.quick:
        a.sizes, a.family_sizes, a.repeats, a.replan_sizes = "20,40", "20", 1, "20,40"
    a.sizes = [int(s) for s in a.sizes.split(",") if s.strip()]
    a.family_sizes = [int(s) for s in a.family_sizes.split(",") if s.strip()]
    a.replan_sizes = [int(s) for s in a.replan_sizes.split(",") if s.strip()]
    a.families = [s.strip() for s in a.families.split(",") if s.strip()]
    bad = [f for f in a.families if f not in FAMILIES]
    if bad:
        p.error(f"unknown famil(ies) {bad}; choose from {', '.join(FAMILIES)}")
    if a.parts is None:
        a.parts = ",".join(p for p in PARTS if not (a.quick and p == "widgets"))
    a.parts = [s.strip() for s in a.parts.split(",") if s.strip()]
    bad = [s for s in a.parts if s not in PARTS]
    if bad:
        p.error(f"unknown part(s) {bad}; choose from {', '.join(PARTS)}")
    return a


def maps(a) -> list[tuple[str, int]]:
    """``(family, size)`` of every map to run: the first family at ``--sizes``, the
    others at ``--family-sizes``."""
    out = []
    for k, family in enumerate(a.families):
        out += [(family, n) for n in (a.sizes if k == 0 else a.family_sizes)]
    return out


def main(argv=None) -> int:
    a = parse(argv)
    CLOCK["clock"] = time.process_time if a.clock == "cpu" else time.perf_counter
    say = print
    say(f"lecturekit benchmarks: families {a.families}, sizes {a.sizes} (others "
        f"{a.family_sizes}), seed +{a.seed}, {a.repeats} repeat(s), parts {a.parts}")
    info = machine()
    say(f"machine: {info['cpu']}, {info['cores']} cores, Python {info['python']}; "
        f"versions {info['versions']}; load average {load()}")
    rows: list[Row] = []
    trace: list[dict] = []
    scen: list[dict] = []
    builds: dict = {}
    replan = replay = None
    try:
        for family, n in maps(a) if {"grid", "trace"} & set(a.parts) else ():
            sc = make_family(family, n, FAMILIES[family][3] + a.seed)
            scen.append(dict(family=family, size=n, seed=sc.seed, tries=sc.tries,
                             obstacles=int(sc.occupancy.sum()), fewest_moves_4=sc.moves4))
            say(f"\n{family} {sc.label}: seed {sc.seed} ({sc.tries} tried), "
                f"{int(sc.occupancy.sum()):,} obstacles, {sc.moves4} moves (4-conn)")
            for conn in (4, 8):
                if "grid" in a.parts:
                    here = lecturekit_rows(sc, conn, a.repeats)
                    if family == a.families[0]:
                        builds[(n, conn)] = here[0].build_s
                    for peer in (networkx_rows, pathfinding_rows, pyastar2d_rows):
                        here += peer(sc, conn, a.repeats)
                    for r in here:
                        r.family = family
                    if a.self_test:
                        bad = next(r for r in here if r.impl == "lecturekit astar")
                        say("--self-test: dropping one cell from lecturekit astar's path")
                        del bad.path[len(bad.path) // 2]
                    optimum = check_rows(sc, conn, here)
                    say(f"  {conn}-conn: all {sum(r.search_s is not None for r in here)} paths "
                        f"real and optimal (cost {optimum:.6f})")
                    for r in here:
                        rate = "" if r.rate is None else f", {r.rate:,.0f} exp/s"
                        if r.reset_s is not None:
                            rate += f", reset {fmt_ms(r.reset_s)} ms"
                        say(f"    {r.impl:30s} {fmt_ms(r.search_s):>10s} ms  build "
                            f"{fmt_ms(r.build_s):>9s} ms{rate}{'  ' + r.note if r.note else ''}")
                    rows += here
                if "trace" in a.parts and family == a.families[0]:
                    algos = ("astar",) if n > a.trace_max else ("bfs", "dijkstra", "astar")
                    trace += trace_rows(sc, conn, a.repeats, algos)
            gc.collect()
        if "replay" in a.parts:
            import replay as replay_benchmark

            replay = replay_benchmark.run(a.repeats, quick=a.quick, say=say)
        if "replan" in a.parts:
            import replanning

            replan = replanning.run(a.replan_sizes, a.seed, a.repeats, quick=a.quick, say=say)
        widgets = widget_report(say) if "widgets" in a.parts else None
    except WrongPath as e:
        print(f"\nFAILED: wrong path: {e}", file=sys.stderr)
        return 1

    tgts = targets(rows, trace, replan, builds, replay)
    if widgets:
        tgts.append(dict(target="widget steps within their targets (see Widget step times)",
                         measured=None, unit="", met=widgets["met"]))
    md = ["# lecturekit benchmarks\n",
          f"{time.strftime('%Y-%m-%d')}; {info['cpu']}, {info['cores']} cores (load average "
          f"{load()} at the end), Python {info['python']}; {info['versions']}.  Maps: "
          + "; ".join(f"{s['family']} {s['size']}²: seed {s['seed']}" for s in scen)
          + f"; medians of ≥ {a.repeats} runs, {a.clock} time.  Every path checked real and "
          "optimal (BFS: the fewest moves).\n"]
    md += ["## Targets\n"] + targets_table(tgts)
    if rows:
        md += ["\n## Map families\n"]
        md += [f"- **{f}**: {FAMILIES[f][0]}; start (0, 0), goal in the far corner, free and "
               "connected." for f in dict.fromkeys(r.family for r in rows)]
        md += ["", "Each family at its largest map (A*: search time against the peers'; "
               "\"× pyastar2d\" is how many times slower lecturekit is):", ""]
        md += family_summary(rows)
        for family in dict.fromkeys(r.family for r in rows):
            md += [f"\n## Grid searches: {family}\n"] + grid_table(
                [r for r in rows if r.family == family])
    if trace:
        md += ["\n## Trace cost\n"] + trace_table(trace)
    if replay:
        md += ["\n## Replay\n"] + replay["markdown"]
    if replan:
        md += ["\n## Replanning\n"] + replan["markdown"]
    if widgets:
        md += ["\n## Widget step times\n"] + widget_markdown(widgets)
    text = "\n".join(md) + "\n"
    say("\n" + text)
    if a.markdown:
        Path(a.markdown).parent.mkdir(parents=True, exist_ok=True)
        Path(a.markdown).write_text(text)
    if a.json:
        Path(a.json).parent.mkdir(parents=True, exist_ok=True)
        Path(a.json).write_text(json.dumps(dict(
            args={k: v for k, v in vars(a).items()}, machine=info, scenarios=scen,
            grid=[r.as_dict() for r in rows], trace=trace,
            replay=None if replay is None else {k: v for k, v in replay.items() if k != "markdown"},
            replanning=None if replan is None else {k: v for k, v in replan.items() if k != "markdown"},
            widgets=widgets, targets=tgts), indent=1, default=str))
    say("all paths real and optimal")
    return 0


def load() -> str:
    try:
        return " ".join(f"{x:.1f}" for x in os.getloadavg())
    except OSError:
        return "?"


if __name__ == "__main__":
    sys.exit(main())
