"""Replanning benchmark: D*, D* Lite and repeated A* driving through an unknown map.

The navigation episode of the D* Lite papers: the robot does not know the
map, assumes every cell it has not seen is free, senses the cells within
``radius`` of itself after every move, and replans.

* **D\\*** and **D\\* Lite** are told each newly seen obstacle
  (``set_blocked``) and every move (``move_to``), and ``replan()`` whenever
  something new was seen.  Their first ``plan()`` is reported apart.
* **Repeated A\\*** keeps the same known map and runs A* from scratch from the
  robot's cell whenever the path it follows has become blocked.

Planning time is the time spent inside the planners' calls (for repeated A*
also the known map's ``set_blocked``).  Every path a planner returns is
checked: real moves over cells free in the known map, and as cheap as A* on
that map (within 1e-9); the route the robot drove must be real on the true
map.  A second benchmark makes a single local change: block one cell on the
path just ahead of the robot on a fully known map, and replan once.
"""

from __future__ import annotations

import math

import numpy as np
from scenarios import WrongPath, make_scenario, now, path_cost, require_equal

from lecturekit import GridMap
from lecturekit.search import astar

RADIUS = 2  # the robot sees every cell within this Euclidean distance


def _planners():
    try:
        from lecturekit.search.replan import DStar, DStarLite
    except ImportError as e:  # (an old checkout without the replanners)
        return None, str(e)
    return {"D*": DStar, "D* Lite": DStarLite}, ""


def sensor_offsets(radius: float) -> list[tuple[int, int]]:
    r = int(math.floor(radius))
    return [(dr, dc) for dr in range(-r, r + 1) for dc in range(-r, r + 1)
            if (dr or dc) and dr * dr + dc * dc <= radius * radius]


class Robot:
    """What the robot knows: the true map, the cells it has seen, where it is."""

    def __init__(self, true_occ: np.ndarray, start, radius: float = RADIUS) -> None:
        self.true = true_occ
        self.known = np.zeros_like(true_occ)
        self.at = start
        self.route = [start]
        self.offsets = sensor_offsets(radius)

    def sense(self) -> list[tuple[int, int]]:
        """Obstacles within range not known before (and now known)."""
        rows, cols = self.true.shape
        r0, c0 = self.at
        new = []
        for dr, dc in self.offsets:
            r, c = r0 + dr, c0 + dc
            if 0 <= r < rows and 0 <= c < cols and self.true[r, c] and not self.known[r, c]:
                self.known[r, c] = True
                new.append((r, c))
        return new

    def move(self, cell) -> None:
        self.at = cell
        self.route.append(cell)


def blocked(known: np.ndarray, conn: int, path) -> bool:
    """Has a cell on ``path`` (or a corner a diagonal step passes) become an obstacle?"""
    for k, (r, c) in enumerate(path):
        if known[r, c]:
            return True
        if k and conn == 8:
            pr, pc = path[k - 1]
            if pr != r and pc != c and (known[pr, c] or known[r, pc]):
                return True
    return False


def check_plan(known: np.ndarray, conn: int, path, robot, goal, who: str) -> float:
    """The path is real on the known map and as cheap as A* there; return its cost."""
    cost = path_cost(known, conn, path, robot, goal, who)
    best = astar(GridMap(known, conn), robot, goal).cost
    require_equal(cost, best, f"{who}: path cost from {robot}")
    return cost


def episode(name: str, sc, conn: int, check: bool, radius: float = RADIUS) -> dict:
    """Drive from start to goal with one planner; the figures of that drive."""
    planners, _ = _planners()
    robot = Robot(sc.occupancy, sc.start, radius)
    robot.sense()
    goal = sc.goal
    first_s = replan_s = 0.0
    first_exp = replan_exp = replans = 0
    if name == "repeated A*":
        known = GridMap(robot.known, conn)
        t0 = now()
        r = astar(known, robot.at, goal)
        first_s = now() - t0
        first_exp = r.expansions
        path = r.path
        if check:
            check_plan(robot.known, conn, path, robot.at, goal, "repeated A* first plan")
        while robot.at != goal:
            robot.move(path[1])
            path = path[1:]
            new = robot.sense()
            if not new:
                continue
            t0 = now()
            known.set_blocked(new)
            if blocked(robot.known, conn, path):
                r = astar(known, robot.at, goal)
                replans += 1
                replan_exp += r.expansions
                path = r.path
            replan_s += now() - t0
    else:
        t0 = now()
        planner = planners[name](GridMap(robot.known, conn), sc.start, goal)
        r = planner.plan()
        first_s = now() - t0
        first_exp = r.expansions
        path = r.path
        if check:
            check_plan(robot.known, conn, path, robot.at, goal, f"{name} first plan")
        while robot.at != goal:
            t0 = now()
            planner.move_to(path[1])
            replan_s += now() - t0
            robot.move(path[1])
            path = path[1:]
            new = robot.sense()
            if not new:
                continue
            t0 = now()
            planner.set_blocked(new)
            r = planner.replan()
            replan_s += now() - t0
            replans += 1
            replan_exp += r.expansions
            path = r.path
            if check:
                check_plan(robot.known, conn, path, robot.at, goal, f"{name} replan {replans}")
        if planner.expansions != first_exp + replan_exp:
            raise WrongPath(f"{name}: planner.expansions = {planner.expansions} but its calls "
                            f"reported {first_exp + replan_exp}")
    driven = path_cost(sc.occupancy, conn, robot.route, sc.start, goal, f"{name}'s drive")
    return dict(size=sc.size, connectivity=conn, planner=name, moves=len(robot.route) - 1,
                driven=driven, first_s=first_s, first_exp=first_exp, replans=replans,
                replan_s=replan_s, replan_exp=replan_exp, total_s=first_s + replan_s,
                total_exp=first_exp + replan_exp)


def local_change(name: str, sc, conn: int, ahead: int = 3, moves: int = 5) -> dict:
    """Known map; the robot drives ``moves`` steps; one cell ``ahead`` on its path is blocked."""
    planners, _ = _planners()
    known = sc.occupancy.copy()
    grid = GridMap(known, conn)
    path = astar(grid, sc.start, sc.goal).path
    k = min(moves, len(path) - 1)
    robot = path[k]
    # the first cell from `ahead` cells in front of the robot whose loss leaves a way round
    for block in path[k + ahead:-1]:
        after = known.copy()
        after[block] = True
        best = astar(GridMap(after, conn), robot, sc.goal)
        if best.found:
            break
    else:
        return dict(size=sc.size, connectivity=conn, planner=name,
                    skipped="no cell on the path can be blocked without cutting the map")
    if name == "repeated A*":
        g = GridMap(known, conn)
        t0 = now()
        g.set_blocked([block])
        r = astar(g, robot, sc.goal)
        dt = now() - t0
        first_exp = first_s = None
    else:
        t0 = now()
        planner = planners[name](GridMap(known, conn), sc.start, sc.goal)
        planner.plan()
        first_s = now() - t0
        first_exp = planner.expansions
        for cell in path[1:k + 1]:
            planner.move_to(cell)
        t0 = now()
        planner.set_blocked([block])
        r = planner.replan()
        dt = now() - t0
    cost = path_cost(after, conn, r.path, robot, sc.goal, f"{name} after the local change")
    require_equal(cost, best.cost, f"{name} after the local change: cost")
    return dict(size=sc.size, connectivity=conn, planner=name, blocked=block, robot=robot,
                first_s=first_s, first_exp=first_exp, replan_s=dt, replan_exp=r.expansions)


NAMES = ("repeated A*", "D*", "D* Lite")


def run(sizes, seed: int, repeats: int, *, quick: bool = False, say=print,
        radius: float = RADIUS, connectivities=(8, 4)) -> dict:
    """All replanning figures, a Markdown section and the targets."""
    planners, why = _planners()
    if planners is None:
        say(f"\nreplanning: skipped, lecturekit.search.dstar is not available ({why})")
        return dict(episodes=[], local=[], targets=[], markdown=[f"Skipped: {why}"])
    episodes, local = [], []
    for n in sizes:
        sc = make_scenario(n, seed)
        for conn in connectivities:
            say(f"\nreplanning {sc.label} {conn}-conn (seed {sc.seed}, sensor radius {radius}):")
            for name in NAMES:
                runs = [episode(name, sc, conn, check=(k == 0), radius=radius)
                        for k in range(max(1, repeats if quick else min(repeats, 3)))]
                e = dict(runs[0])
                for key in ("first_s", "replan_s", "total_s"):
                    e[key] = float(np.median([x[key] for x in runs]))
                episodes.append(e)
                say(f"  {name:12s} moves {e['moves']:4d}  first plan {e['first_exp']:7,d} exp "
                    f"{e['first_s'] * 1e3:8.1f} ms  replans {e['replans']:4d}: "
                    f"{e['replan_exp']:8,d} exp {e['replan_s'] * 1e3:8.1f} ms  total "
                    f"{e['total_exp']:8,d} exp {e['total_s'] * 1e3:8.1f} ms")
            for name in NAMES:
                lc = local_change(name, sc, conn)
                local.append(lc)
                if "skipped" not in lc:
                    say(f"  local change {name:12s} replan {lc['replan_exp']:7,d} exp "
                        f"{lc['replan_s'] * 1e3:8.2f} ms")
    return dict(episodes=episodes, local=local, radius=radius,
                targets=_targets(episodes), markdown=_markdown(episodes, local, radius))


def _targets(episodes) -> list[dict]:
    out = []
    sizes = sorted({e["size"] for e in episodes})
    if not sizes:
        return out
    n = 300 if 300 in sizes else sizes[-1]
    at = "" if n == 300 else f" (measured at {n}², not 300²)"
    by = {e["planner"]: e for e in episodes if e["size"] == n and e["connectivity"] == 8}
    if not {"repeated A*", "D*", "D* Lite"} <= by.keys():
        return out
    a, d, lite = by["repeated A*"], by["D*"], by["D* Lite"]

    def add(what, value, ok, unit):
        out.append(dict(target=what, measured=value, unit=unit, met=bool(ok)))

    add(f"episode 8-conn: D* Lite ≤ 1/5 of repeated A*'s expansions{at}",
        lite["total_exp"] / a["total_exp"], lite["total_exp"] * 5 <= a["total_exp"], "× of A*'s")
    add(f"episode 8-conn: D* Lite less total planning time than repeated A*{at}",
        lite["total_s"] / a["total_s"], lite["total_s"] < a["total_s"], "× of A*'s")
    add(f"episode 8-conn: ≤ 30 µs per D* Lite expansion{at}",
        lite["total_s"] / lite["total_exp"] * 1e6, lite["total_s"] / lite["total_exp"] <= 30e-6, "µs")
    ratio = d["replan_exp"] / max(lite["replan_exp"], 1)
    add(f"episode 8-conn: D* replans ≤ 2× D* Lite's replans in expansions{at}", ratio, ratio <= 2,
        "×")
    out.append(dict(target=f"episode 8-conn: D*'s first plan (full backward sweep), reported{at}",
                    measured=d["first_exp"], unit=" expansions", met=None))
    return out


def _markdown(episodes, local, radius) -> list[str]:
    lines = [f"Navigation episode (unknown map, free-space assumption, sensor radius {radius}):",
             "", "| map | conn | planner | moves | first plan exp | first plan ms | replans "
             "| replan exp | replan ms | total exp | total ms | µs/exp |",
             "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for e in episodes:
        lines.append(f"| {e['size']}² | {e['connectivity']} | {e['planner']} | {e['moves']} | "
                     f"{e['first_exp']:,} | {e['first_s'] * 1e3:.1f} | {e['replans']} | "
                     f"{e['replan_exp']:,} | {e['replan_s'] * 1e3:.1f} | {e['total_exp']:,} | "
                     f"{e['total_s'] * 1e3:.1f} | {e['total_s'] / max(e['total_exp'], 1) * 1e6:.1f} |")
    lines += ["", "A single local change (known map; the robot 5 moves along its path; a cell "
              "3 or more ahead of it blocked, the first whose loss leaves a way round; one "
              "replan):", "",
              "| map | conn | planner | replan exp | replan ms |", "|---|---|---|---:|---:|"]
    for lc in local:
        if "skipped" in lc:
            lines.append(f"| {lc['size']}² | {lc['connectivity']} | {lc['planner']} | "
                         f"{lc['skipped']} | |")
            continue
        lines.append(f"| {lc['size']}² | {lc['connectivity']} | {lc['planner']} | "
                     f"{lc['replan_exp']:,} | {lc['replan_s'] * 1e3:.2f} |")
    return lines
