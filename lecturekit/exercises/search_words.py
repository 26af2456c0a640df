"""The sentences of ``check_search``'s feedback, in the lecture's words.

:func:`describe` turns a run the checker found wrong into ``(message, step,
status, misconception)``: the first illegal expansion and what was legal
there ("at step 4 OPEN held D (f = 5) and E (f = 5) with the smallest f; you
expanded F (f = 7)"), a wrong push, a search that stopped too soon, a
returned value that is not a path, a path that is not the right one.

On a hidden problem a sentence names nodes and steps but never a value of
the search (no g, f, depth or cost) and lists at most the nodes that were
legal at the faulty step, so it cannot give the hidden answer away.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from lecturekit._format import number as num
from lecturekit._validate import shown
from lecturekit.exercises.base import INVALID, WRONG

if TYPE_CHECKING:
    from lecturekit.exercises.student_code import SearchRun

__all__ = ["describe", "names"]

#: The most nodes a message lists.
LIST_MAX = 6


def names(spec, nodes, joint: str = "or") -> str:
    nodes = list(nodes)
    shown_nodes = [spec.label(n) for n in nodes[:LIST_MAX]]
    if len(nodes) > LIST_MAX:
        return ", ".join(shown_nodes) + " and others"
    if len(shown_nodes) == 1:
        return shown_nodes[0]
    return ", ".join(shown_nodes[:-1]) + f" {joint} " + shown_nodes[-1]


def _waiting(model) -> list:
    """The nodes on OPEN (the frontier) of the correct search now."""
    if hasattr(model, "open"):
        return list(model.open)
    if hasattr(model, "frontier"):
        return list(model.frontier)
    return [v for v in model.discovered if v not in model.closed]


def _value(spec, model, v) -> str:
    """``g = 4`` (Dijkstra) or ``f = 3 + 8 = 11`` (A*), as the correct search has it now."""
    g = model.g[v]
    if spec.algorithm == "astar":
        h = model.h[v]
        return f"f = {num(g)} + {num(h)} = {num(g + h)}"
    return f"g = {num(g)}"


def describe(run: SearchRun, algorithm: str):
    """``(message, step, status, misconception)`` for a run that is not right."""
    spec, v = run.spec, run.verdict
    L = spec.label
    S, G = L(spec.start), L(spec.goal)
    err = run.error
    n = len(run.expanded)
    if err is not None and not run.capped and (v.ok or v.kind is None):
        if err.kind == "timeout":
            done = " (every expansion it had recorded was legal)" if n else ""
            return f"{err}{done}.", n + 1, INVALID, None
        return f"{err}.", n + 1 if v.ok else v.step, INVALID, None
    if not v.ok:
        text = _step_words(run, algorithm)
        if run.capped:
            text += (" (Your function was stopped: it made far more expansions than a correct "
                     "search makes here.)")
        elif err is not None:
            text += f" (Then {err}.)"
        return text, v.step, WRONG, ("f recorded as g" if v.kind == "push f" else None)
    # every expansion legal: the returned value
    kind, info = run.path_kind, run.path_info
    if kind.startswith("type"):
        return _type_words(kind, info, spec), None, INVALID, None
    return _path_words(run, kind, info, S, G), None, WRONG, None


def _step_words(run: SearchRun, algorithm: str) -> str:
    spec, v = run.spec, run.verdict
    model = v.model
    L = spec.label
    S, G = L(spec.start), L(spec.goal)
    k, u, kind = v.step, v.node, v.kind
    U = L(u) if u is not None else "?"
    hidden = spec.hidden
    informed = spec.informed
    front = "OPEN" if informed else "the frontier"
    fname = "f" if algorithm == "astar" else "g"
    if kind == "nothing":
        return ("your function recorded no expansion: call problem.expand(u) each time you take a "
                "node u off OPEN, before looking at its neighbours (the checker follows your search "
                "through these calls).")
    if kind == "goal next":
        return (f"after step {k - 1} your search stopped with the goal {G} next in line: a correct "
                f"search expands {G} now, and stops then. Record that expansion too: call "
                "problem.expand(u) for the goal as well, before testing u == problem.goal.")
    if kind == "stopped":
        waiting = _waiting(model)
        left = f"{front} still held nodes"
        if not hidden:
            left = f"{front} still held {names(spec, waiting, 'and')}"
        text = (f"after step {k - 1} your search stopped, but the goal {G} had not been expanded and "
                f"{left}: the search goes on until the goal is expanded (or {front} is empty).")
        if v.info.get("goal_open"):
            text += f" ({G} was already on {front}.)"
        return text
    if kind in ("push before expand", "push not neighbour", "push parent", "push start g", "push f",
                "push edge only", "push g"):
        return _push_words(run, kind, v.info, front)
    if k == 1 and u != spec.start and kind in ("not on open", "not smallest", "not oldest", "not deepest"):
        return (f"the first expansion must be the start {S}, the only node on {front} at first; "
                f"you expanded {U}.")
    if kind == "after goal":
        return (f"the goal {G} was expanded at step {v.info.get('goal_step')}: the search stops there, "
                f"but you went on and expanded {U} at step {k}.")
    if kind == "open empty":
        return (f"after step {k - 1} {front} was empty: every node that can be reached from the start "
                f"had been expanded, so the goal cannot be reached and the search stops; you expanded "
                f"{U} at step {k}.")
    if kind == "expanded again":
        why = (" and no cheaper way to it had been found" if informed else "")
        return (f"at step {k} you expanded {U} again: it has been on CLOSED since step "
                f"{v.info['closed_step']}{why}. A node is expanded once.")
    if kind == "not a node":
        return f"at step {k} you expanded {U}, which is not a node of this problem."
    if kind == "not on open":
        return (f"at step {k} you expanded {U}, which was not on {front}: no node expanded before it "
                f"leads to it (a node goes on {front} when a neighbour of it is expanded). "
                + _legal_words(run))
    if kind == "not smallest":
        rule = ("Dijkstra expands the node on OPEN with the smallest g (the boxed minimum of the "
                "table's row); among equal values any may go first." if algorithm == "dijkstra" else
                "A* expands the node on OPEN with the smallest f = g + h; among equal f any may go "
                "first.")
        if hidden:
            return (f"at step {k} the smallest {fname} on OPEN was held by {names(spec, v.legal)}; "
                    f"you expanded {U}, whose {fname} is larger. {rule}")
        held = " and ".join(f"{L(x)} ({_value(spec, model, x)})" for x in v.legal[:LIST_MAX])
        return (f"at step {k} OPEN held {held} with the smallest {fname}; you expanded {U} "
                f"({_value(spec, model, u)}). {rule}")
    if kind == "not oldest":
        rule = ("BFS takes the frontier first in, first out: every node one edge from the start, "
                "then every node two edges away, and so on.")
        if hidden:
            return (f"at step {k} the oldest layer of the frontier (the nodes nearest the start) held "
                    f"{names(spec, v.legal)}; you expanded {U}, which is farther from the start. {rule}")
        d = model.depth[v.legal[0]]
        return (f"at step {k} the oldest layer of the frontier ({d} edge{'s' * (d != 1)} from the start) "
                f"held {names(spec, v.legal)}; you expanded {U}, {model.depth[u]} edges away. {rule}")
    if kind == "not fifo":
        return (f"at step {k} you expanded {U}, but you had put {names(spec, v.legal)} on the frontier "
                "before it: BFS takes the frontier first in, first out, in the order you put nodes on.")
    if kind == "not deepest":
        return (f"at step {k} a depth-first search could take next only {names(spec, v.legal)} (an "
                "unvisited neighbour of the node it reached last, backing up only when that one has "
                f"none); you expanded {U}.")
    return f"at step {k} you expanded {U}, which no correct search expands there."


def _legal_words(run) -> str:
    v = run.verdict
    if not v.legal:
        return ""
    return f"A correct search expands {names(run.spec, v.legal)} at this step."


def _push_words(run, kind, info, front) -> str:
    spec, v = run.spec, run.verdict
    L = spec.label
    k, V = v.step, L(v.node)
    order = (" Call problem.expand(u) as soon as you take u off OPEN, before putting its neighbours "
             "on.")
    if kind == "push before expand":
        return (f"before your first expansion you put {V} on {front}: at the start only the start "
                f"{L(spec.start)} is on it.{order}")
    C = L(info.get("current")) if info.get("current") is not None else "?"
    if kind == "push not neighbour":
        return (f"during step {k} (expanding {C}) you put {V} on {front}, but {V} is not a neighbour "
                f"of {C}.{order}")
    if kind == "push parent":
        return (f"during step {k} you put {V} on {front} with parent {L(info['parent'])}, but the node "
                f"being expanded was {C}: a node's parent is the node it was reached from.")
    if kind == "push start g":
        return "you put the start on OPEN with a g that is not 0: the start's g is 0."
    given = "" if spec.hidden else f" {num(info['pushed'])}"
    if kind == "push f":
        return (f"during step {k} you put {V} on OPEN with{given} f = g + h where push takes g, the "
                "cost from the start (A* orders OPEN by f, but g is what each node carries).")
    if kind == "push edge only":
        return (f"during step {k} you put {V} on OPEN with{given} the cost of the edge {C}–{V} alone: "
                f"g({V}) = g({C}) + cost({C}, {V}), the whole way from the start.")
    if spec.hidden:
        return (f"during step {k} you put {V} on OPEN with a g that is not g({C}) + cost({C}, {V}), "
                "its cost through the node being expanded.")
    return (f"during step {k} you put {V} on OPEN with g = {num(info['pushed'])}, but through {C} its g "
            f"is g({C}) + cost({C}, {V}) = {num(info['g_current'])} + {num(info['cost'])}.")


def _type_words(kind, info, spec) -> str:
    example = "[problem.start, ..., problem.goal]"
    if kind == "type str":
        return (f"your function returned a string ({shown(info['value'])}); return the path as a list "
                f"of nodes, e.g. {example}.")
    if kind == "type bool":
        return f"your function returned {info['value']}; return the path as a list of nodes, {example}."
    if kind == "type number":
        return ("your function returned a number (the cost?); return the path itself, a list of nodes "
                f"{example}.")
    if kind == "type dict":
        return ("your function returned a dict (your back-pointers?); return the path itself: walk the "
                "back-pointers from the goal to the start, then reverse the list.")
    if kind == "type set":
        return "your function returned a set, which has no order; return the path as a list."
    if kind == "type iterator":
        return ("your function returned an iterator (reversed(...) or a generator); return a list, "
                "e.g. list(reversed(path)).")
    if kind == "type pair":
        return "your function returned a pair (path, cost?); return the path alone."
    if kind == "type cell":
        return "your function returned one cell; return the path, a list of (row, col) cells."
    if kind == "type item":
        what = "a free (row, col) cell of this grid" if spec.grid else "a node of this problem"
        return f"your path holds {shown(info['item'])}, which is not {what}."
    return f"your function returned a {info.get('type', '?')}; return the path as a list of nodes."


def _path_words(run, kind, info, S, G) -> str:
    spec = run.spec
    L = spec.label
    if kind == "no path":
        return (f"your search expanded the goal {G} but returned None: return the path from {S} to "
                f"{G}, read back along the back-pointers from {G} and reversed.")
    if kind == "empty path":
        return f"your search expanded the goal {G} but returned an empty path; return the path to {G}."
    if kind == "path when unreachable":
        return (f"the goal {G} cannot be reached from {S} here (your search rightly expanded every "
                "node it could reach): return None.")
    if kind == "reversed":
        return "your path runs from the goal back to the start: reverse it, e.g. path[::-1]."
    if kind == "start":
        return f"your path starts at {L(info['first'])}, not at the start {S}."
    if kind == "end":
        return f"your path ends at {L(info['last'])}, not at the goal {G}."
    if kind == "edge":
        a, b = L(info["a"]), L(info["b"])
        return (f"your path steps from {a} to {b}, but there is no edge {a}–{b} "
                f"(neighbors({a}) does not list {b}).")
    if kind == "repeat":
        return (f"your path visits {L(info['node'])} twice; a path read back along back-pointers "
                "visits each node once.")
    if kind == "own parent":
        a, b, p = L(info["a"]), L(info["b"]), L(info["parent"])
        return (f"your path steps {a} → {b}, but you put {b} on OPEN with parent {p}: read the path back "
                "along your own back-pointers.")
    if kind == "not cheapest":
        rule = ("Read the path back along the back-pointers, and move a node's back-pointer whenever "
                "its g is lowered.")
        if spec.hidden:
            return ("your path is not the cheapest: it costs more than the goal's g when it was "
                    f"expanded. {rule}")
        return (f"your path costs {num(info['cost'])}, but the goal's g when it was expanded was "
                f"{num(info['best'])}: a cheaper path exists. {rule}")
    if kind == "cost below g":
        return ("your path costs less than the g your search reached the goal with: return the path "
                "along the back-pointers, the one the search found.")
    if kind == "not fewest":
        if spec.hidden:
            return (f"your path is not one with the fewest edges, which is what BFS finds; read it back "
                    f"along the back-pointers from {G} (each node's parent is the node that first found it).")
        return (f"your path has {info['edges']} edges, but BFS reaches {G} in {info['best']}; read it back "
                f"along the back-pointers from {G} (each node's parent is the node that first found it).")
    if kind == "not expanded":
        return (f"your path passes {L(info['missing'])}, which your search never expanded: a DFS path "
                "runs along the nodes it went down.")
    return "your path is not right."
