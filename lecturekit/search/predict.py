"""Predict the next step of a recorded search: the legal choices, and what a wrong one shows.

A stepper in *predict mode* asks, before it shows step k + 1, which node
comes off OPEN next (and, for D*, whether it is a RAISE or a LOWER state;
for D* Lite, whether it is overconsistent or underconsistent).  This module
answers from the recorded trace alone (``state_at(k)`` and
``step_events(k + 1)``); it never runs or re-implements a search.

**What counts as right.**  The node the search expanded, and every node the
search could equally have expanded: the queue's order is fixed by the
algorithm's rule, and only its last tie-break (the older entry first) is a
convention.

=================  ===========================================================
search             legal next choices
=================  ===========================================================
Dijkstra, A*       smallest f (Dijkstra: f = g); on a tie of f the larger g;
                   every node with that f and that g (equal within 1e-9,
                   relatively) is legal
BFS, wavefront     the oldest entry of the frontier (first in, first out)
DFS                the newest entry of the frontier (last in, first out)
D*                 smallest k (equal keys: any of them)
D* Lite            smallest key [k1; k2], compared on k1, then k2
=================  ===========================================================

**What a wrong choice shows.**  Each wrong choice is named by the first
misconception that explains it (:data:`MISCONCEPTIONS`): a node already
CLOSED, one not on OPEN yet, the tie rule, greedy on h, a value not carried
down, FIFO (or LIFO) instead of the search's own order, ...  The message
states the rule and the chosen node's values, never which node is right.

>>> from lecturekit import examples
>>> from lecturekit.search import astar, dijkstra
>>> trace = dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True).trace
>>> q = question_at(trace, 4)
>>> sorted(q.legal), q.answer
(['E', 'F'], 'E')
>>> verdict = q.judge("F")
>>> verdict.correct, verdict.message.split(";")[0]
(True, 'Right: F ties with E on g = 5, so either is a correct choice')
>>> q.judge("A").misconception
'closed'
>>> trace = astar(examples.astar_sg().graph, "S", "G", trace=True).trace
>>> [classify(trace, k, n).misconception for k, n in ((1, "G"), (0, "G"))]
['greedy', 'not_open']
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from lecturekit._format import key as key_text
from lecturekit._format import number as num
from lecturekit._validate import integer, shown
from lecturekit.errors import InvalidInputError
from lecturekit.search.algorithms import Algorithm

__all__ = ["Feedback", "Question", "Predictor", "question_at", "legal_choices", "classify",
           "check_row", "MISCONCEPTIONS", "STATE_WORDS", "same"]

INF = math.inf
REL_TOL = 1e-9

#: The misconceptions a wrong answer is named by: code -> what it is.
MISCONCEPTIONS = {
    "closed": "a node already expanded (CLOSED; for D* Lite: consistent, not in U)",
    "not_open": "a node not on OPEN (not reached yet)",
    "tie_rule": "the tie rule (larger g first, then first in; D* Lite: k1, then k2)",
    "greedy": "greedy on h: the smallest h instead of the smallest f = g + h",
    "not_carried": "a value not carried down: only the values just written were compared",
    "ignores_h": "the smallest g alone, leaving out h (Dijkstra's rule, not A*'s)",
    "fifo": "first in, first out (a queue) instead of the search's own order",
    "lifo": "last in, first out (a stack) instead of the search's own order",
    "not_smallest": "not the smallest value on OPEN",
    "order": "not the end of the frontier the search takes from",
    "by_h": "D*: OPEN taken by h instead of by k",
    "by_g": "D* Lite: U taken by min(g, rhs) instead of by the key",
    "wrong_state": "RAISE and LOWER (overconsistent and underconsistent) mixed up",
    "not_smaller": "a value replaced by a larger one (keep the smaller)",
    "edge_only": "the edge cost alone, without the cost of reaching the expanded node",
    "unreached": "a value written for a node no expanded node leads to yet",
    "final": "a finished node's value changed",
    "wrong_value": "not the value of this row",
}

#: The two answers of the state question, per replanner.
STATE_WORDS = {"dstar": ("RAISE", "LOWER"), "dstar_lite": ("overconsistent", "underconsistent")}
_STATE_SYNONYMS = {"raise": "RAISE", "lower": "LOWER", "over": "overconsistent",
                   "overconsistent": "overconsistent", "under": "underconsistent",
                   "underconsistent": "underconsistent"}


def same(a, b) -> bool:
    """Equal up to rounding, relatively 1e-9 (how two costs tie, as ``check_search`` ties
    them); ``None`` only equals ``None``.

    >>> same(2 ** 0.5 * 3, 3 * 2 ** 0.5 + 1e-12), same(5, 5.001), same(math.inf, math.inf)
    (True, False, True)
    >>> same(math.inf, 5)
    False
    """
    if a is None or b is None:
        return a is None and b is None
    if a == b:
        return True
    if math.isinf(a) or math.isinf(b):
        return False
    return abs(a - b) <= REL_TOL * max(1.0, abs(a), abs(b))


@dataclass(frozen=True)
class Feedback:
    """The verdict on one guess; ``str(feedback)`` is its message.

    Attributes
    ----------
    correct : bool
    message : str
        One sentence or two: why it is right, or the misconception and the rule.
    step : int
        The step shown when the question was asked (the guess is about ``step + 1``).
    choice
        What was guessed.
    misconception : str or None
        A key of :data:`MISCONCEPTIONS` (None when right).
    part : str
        ``"node"``, ``"state"`` (RAISE/LOWER) or ``"values"`` (a table row).
    pending : str or None
        ``"state"`` when the node was right and its RAISE/LOWER is asked next.
    """

    correct: bool
    message: str
    step: int
    choice: Any = None
    misconception: str | None = None
    part: str = "node"
    pending: str | None = None

    def __str__(self) -> str:
        return self.message


def _label(trace):  # how the trace writes a node
    return getattr(trace, "label", str)


def _sorted(nodes) -> list:
    try:
        return sorted(nodes)
    except TypeError:
        return sorted(nodes, key=str)


def _hashable(choice):
    if isinstance(choice, list):
        return tuple(choice)
    try:
        hash(choice)
    except TypeError:
        return shown(choice)
    return choice


def _expansion(trace, step: int):
    """The expand event of ``step`` (None if the step expands nothing)."""
    return next((ev for ev in trace.step_events(step) if ev.kind == "expand"), None)


def _names(trace, nodes) -> str:
    return ", ".join(map(_label(trace), nodes))


# ============================================================================ the question
@dataclass(frozen=True)
class Question:
    """What comes off OPEN after ``step``: the candidates, the legal choices, the verdicts.

    Attributes
    ----------
    trace, step
    family : str
        ``"search"`` (BFS, DFS, wavefront, Dijkstra, A*), ``"dstar"`` or ``"dstar_lite"``.
    candidates : tuple
        The nodes on OPEN, in the order a stepper lists them: the order they
        entered OPEN (oldest first) for a search, by node for a replanner --
        never the order they come off.
    legal : frozenset
        Every choice that is right.
    answer
        The node the recorded search expanded.
    state : str or None
        The answer's state: ``"RAISE"``/``"LOWER"`` (D*),
        ``"overconsistent"``/``"underconsistent"`` (D* Lite).
    """

    trace: Any
    step: int
    family: str
    candidates: tuple
    legal: frozenset
    answer: Any
    state: str | None = None
    _state: Any = field(default=None, repr=False, compare=False)

    @property
    def algorithm(self) -> Algorithm:
        return self.trace.algorithm

    @property
    def prompt(self) -> str:
        """The question in words."""
        if self.family == "search":
            where = "OPEN" if self.algorithm.informed else "the frontier"
            return f"Which node comes off {where} next?"
        where = "U" if self.family == "dstar_lite" else "OPEN"
        return f"Which cell is taken off {where} next?"

    @property
    def state_prompt(self) -> str | None:
        """The second question of a replanner (None for a search)."""
        X = _label(self.trace)(self.answer)
        return {"dstar": f"Is {X} a RAISE or a LOWER state?",
                "dstar_lite": f"Is {X} overconsistent or underconsistent?"}.get(self.family)

    # ---------------------------------------------------------------- verdicts
    def judge(self, choice, values: Mapping | None = None, state: str | None = None) -> Feedback:
        """The verdict on ``choice`` (and, for a table, the ``values`` typed for the next
        row; for a replanner, its ``state`` word if given)."""
        choice = _hashable(choice)
        if choice not in self.legal:
            return self._wrong(choice)
        right = self._right(choice)
        if self.family != "search":
            if state is None:
                return Feedback(True, right + " " + self.state_prompt, self.step, choice,
                                pending="state")
            verdict = self.judge_state(state)
            if not verdict.correct:
                return Feedback(False, verdict.message, self.step, choice, verdict.misconception,
                                "state", pending="state")
            return Feedback(True, right + " " + verdict.message, self.step, choice, part="state")
        if values:
            if choice != self.answer:
                right += (f" (The values you typed are not checked: the table goes on with "
                          f"{_label(self.trace)(self.answer)}'s row.)")
            else:
                verdict = check_row(self.trace, self.step, values)
                if not verdict.correct:
                    return Feedback(False, verdict.message, self.step, choice,
                                    verdict.misconception, "values")
                right += " " + verdict.message
        return Feedback(True, right, self.step, choice)

    def judge_state(self, word) -> Feedback:
        """The verdict on the answer's state: ``"RAISE"``/``"LOWER"`` (D*), or
        ``"overconsistent"``/``"underconsistent"`` (D* Lite)."""
        if self.family == "search":
            raise InvalidInputError("a search's step has no RAISE/LOWER state; guess a node")
        words = STATE_WORDS[self.family]
        said = _STATE_SYNONYMS.get(word.strip().lower()) if isinstance(word, str) else None
        if said is not None and said not in words:  # the other planner's word: drawn alike
            said = dict(zip(STATE_WORDS["dstar"] + STATE_WORDS["dstar_lite"],
                            ("underconsistent", "overconsistent", "LOWER", "RAISE")))[said]
        if said not in words:
            raise InvalidInputError(
                f"the state must be {words[0]!r} or {words[1]!r}, got {shown(word)}")
        X, st = _label(self.trace)(self.answer), self._state
        if self.family == "dstar":
            k, h = st.k.get(self.answer, INF), st.h.get(self.answer, INF)
            if said != self.state:
                return Feedback(False, f"Not quite: look at k and h of {X}: k = {num(k)}, h = "
                                f"{num(h)}. A state is RAISE when k < h (its cost went up) and "
                                "LOWER when k = h.", self.step, said, "wrong_state", "state")
            if said == "RAISE":
                why = (f"Right: k = {num(k)} < h = {num(h)}: {X} is a RAISE state (its cost went "
                       "up), so it first looks for a cheaper way through its neighbours.")
            else:
                why = (f"Right: k = h = {num(h)}: {X} is a LOWER state, so it passes its cost "
                       "on to its neighbours.")
            return Feedback(True, why, self.step, said, part="state")
        g, rhs = st.g.get(self.answer, INF), st.rhs.get(self.answer, INF)
        if said != self.state:
            return Feedback(False, f"Not quite: compare g and rhs of {X}: g = {num(g)}, rhs = "
                            f"{num(rhs)}. Overconsistent means g > rhs, underconsistent g < rhs "
                            "(its cost went up).", self.step, said, "wrong_state", "state")
        if said == "overconsistent":
            why = (f"Right: g = {num(g)} > rhs = {num(rhs)}: {X} is overconsistent, so g ← rhs "
                   "and the change is passed on to its neighbours.")
        else:
            why = (f"Right: g = {num(g)} < rhs = {num(rhs)}: {X} is underconsistent (its cost "
                   "went up), so g ← ∞ and it and its neighbours are updated.")
        return Feedback(True, why, self.step, said, part="state")

    def explain(self) -> Feedback:
        """The answer with its reason (what "show this step" says)."""
        right = self._right(self.answer).replace("Right: ", "", 1)
        msg = f"The search takes {_label(self.trace)(self.answer)}: {right}"
        if self.family != "search":
            msg += " " + self.judge_state(self.state).message.replace("Right: ", "", 1)
        return Feedback(True, msg, self.step, self.answer, part="reveal")

    # ---------------------------------------------------------------- words
    def _right(self, choice) -> str:
        if self.family == "search":
            return _search_right(self, choice)
        return _replan_right(self, choice)

    def _wrong(self, choice) -> Feedback:
        if self.family == "search":
            code, message = _search_wrong(self, choice)
        else:
            code, message = _replan_wrong(self, choice)
        return Feedback(False, message, self.step, choice, code)


# ---------------------------------------------------------------------- a search's words
def _value_name(algorithm) -> str:
    return "f" if algorithm == Algorithm.ASTAR else "g"


def _value(entry, algorithm):
    return entry.f if algorithm == Algorithm.ASTAR else entry.g


def _search_right(q: Question, choice) -> str:
    L, alg, st = _label(q.trace), q.algorithm, q._state
    X = L(choice)
    if not alg.informed:
        if alg == Algorithm.DFS:
            return (f"Right: {X} is the newest entry on the frontier, and DFS takes it last in, "
                    "first out (a stack).")
        who = "the wave (a BFS from the goal)" if alg == Algorithm.WAVEFRONT else "BFS"
        return (f"Right: {X} is the oldest entry on the frontier, and {who} takes the frontier "
                "first in, first out (a queue).")
    v = _value_name(alg)
    entry = {e.node: e for e in st.open}
    a = entry[q.answer]
    if choice != q.answer:
        on = f"{v} = {num(_value(a, alg))}" + (f" and g = {num(a.g)}" if v == "f" else "")
        return (f"Right: {X} ties with {L(q.answer)} on {on}, so either is a correct choice; the "
                f"steps go on with {L(q.answer)}, whose entry is older (the tie rule: larger g "
                "first, then first in).")
    words = f"Right: {X} has the smallest {v} on OPEN ({v} = {num(_value(a, alg))})"
    deeper = [e.node for e in st.open if same(e.f, a.f) and not same(e.g, a.g)]
    if deeper:
        words += (f", and of the nodes tied at that f ({_names(q.trace, deeper)}) it has the "
                  f"larger g ({num(a.g)}): on a tie the larger g goes first")
    others = sorted(q.legal - {choice}, key=str)
    if others:
        words += (f"; {_names(q.trace, others)} {'ties' if len(others) == 1 else 'tie'} with it, "
                  "and its entry is the older (first in, first out)")
    return words + "."


def _search_wrong(q: Question, choice) -> tuple[str, str]:
    L, alg, st = _label(q.trace), q.algorithm, q._state
    X = L(choice)
    entry = {e.node: e for e in st.open}
    where = "OPEN" if alg.informed else "the frontier"
    if choice not in entry:
        if choice in set(st.closed):
            extra = (" (A* reopens one only when a cheaper g is found, and that puts it back on "
                     "OPEN)" if alg == Algorithm.ASTAR else "")
            return "closed", (f"Not this one: {X} is already CLOSED (it has been expanded); a "
                              f"closed node is not expanded again{extra}.")
        return "not_open", (f"Not this one: {X} is not on {where}: it has not been reached yet"
                            f"{' (g = ∞)' if alg.informed else ''}; only a node on {where} can be "
                            "expanded next.")
    e, a = entry[choice], entry[q.answer]
    entered = list(q.candidates)
    oldest = entered[0] if len(entered) > 1 else None
    newest = entered[-1] if len(entered) > 1 else None
    if not alg.informed:
        return _uninformed_wrong(q, choice, oldest, newest)
    v = _value_name(alg)
    fx, fa = _value(e, alg), _value(a, alg)
    tail = f"{X}'s {v} is {num(fx)} and the smallest {v} on OPEN is {num(fa)}"
    if same(e.f, a.f):
        return "tie_rule", (f"Close: {X} ties on f = {num(e.f)}, but another node on OPEN with that "
                            f"f has the larger g ({num(a.g)} > {num(e.g)}): on a tie the larger g "
                            "goes first (the deeper node), then the older entry.")
    hs = [x.h for x in st.open]
    if alg == Algorithm.ASTAR and len(set(hs)) > 1 and same(e.h, min(hs)):
        return "greedy", (f"Not yet: {X} has the smallest h on OPEN (h = {num(e.h)}), but A* takes "
                          f"the smallest f = g + h, not the smallest h (that is greedy best-first "
                          f"search); {tail}.")
    written = [x for x in st.open if x.node in {ev.node for ev in st.events
                                                 if ev.kind in ("push", "update", "reopen")}]
    if written and len(written) < len(st.open) and choice in {x.node for x in written} and \
            same(_value(e, alg), min(_value(x, alg) for x in written)):
        return "not_carried", (f"Not yet: {X} has the smallest of the values just written in this "
                               f"step ({v} = {num(fx)}), but a smaller value written earlier is "
                               "still on OPEN: values are carried down, and the smallest of all of "
                               f"OPEN goes next (the smallest {v} is {num(fa)}).")
    gs = [x.g for x in st.open]
    if alg == Algorithm.ASTAR and len(set(gs)) > 1 and same(e.g, min(gs)):
        return "ignores_h", (f"Not yet: {X} has the smallest g on OPEN (g = {num(e.g)}), but A* "
                             f"adds the heuristic, f = g + h (the smallest g alone is Dijkstra's "
                             f"rule); {tail}.")
    name = alg.title
    if choice == oldest:
        return "fifo", (f"Not yet: {X} is the oldest entry on OPEN, but OPEN is not a queue: "
                        f"{name} takes the smallest {v} (first in, first out is BFS's rule); "
                        f"{tail}.")
    if choice == newest:
        return "lifo", (f"Not yet: {X} is the newest entry on OPEN, but OPEN is not a stack: "
                        f"{name} takes the smallest {v} (last in, first out is DFS's rule); "
                        f"{tail}.")
    return "not_smallest", (f"Not yet: {X} has {v} = {num(fx)}, but the smallest {v} on OPEN is "
                            f"{num(fa)}: {name} always expands the node with the smallest {v}.")


def _uninformed_wrong(q: Question, choice, oldest, newest) -> tuple[str, str]:
    L, alg, st = _label(q.trace), q.algorithm, q._state
    X = L(choice)
    if alg == Algorithm.DFS:
        if choice == oldest:
            return "fifo", (f"Not yet: {X} is the oldest entry on the frontier: that is BFS's rule "
                            "(first in, first out); DFS takes the newest (last in, first out).")
        if st.parent.get(choice) == st.parent.get(q.answer):
            return "tie_rule", (f"Close: {X} was put on the frontier by the same expansion as the "
                                "node DFS takes next, but the frontier is a stack: the one pushed "
                                "last comes off first (DFS pushes the neighbours in reverse, so "
                                "the first neighbour is on top).")
        return "order", (f"Not yet: DFS takes the newest entry of the frontier (last in, first "
                         f"out), and {X} is not the newest.")
    who = "the wave" if alg == Algorithm.WAVEFRONT else "BFS"
    if choice == newest:
        return "lifo", (f"Not yet: {X} is the newest entry on the frontier: that is DFS's rule "
                        f"(last in, first out); {who} takes the oldest (first in, first out).")
    if st.depth.get(choice) == st.depth.get(q.answer):
        return "tie_rule", (f"Close: {X} is as deep as the node {who} takes next (depth "
                            f"{num(st.depth.get(choice))}), but the frontier is a queue: of the "
                            "nodes at one depth, the one that entered first goes first.")
    return "order", (f"Not yet: {who} takes the oldest entry of the frontier (first in, first "
                     f"out), and {X} is not the oldest (it is at depth {num(st.depth.get(choice))}).")


# ---------------------------------------------------------------------- a replanner's words
def _replan_right(q: Question, choice) -> str:
    L, st = _label(q.trace), q._state
    X = L(choice)
    lite = q.family == "dstar_lite"
    keys = dict((e[0], e[1]) for e in st.open)
    shown_key = key_text(keys[q.answer]) if lite else num(keys[q.answer])
    if choice != q.answer:
        return (f"Right: {X} ties with {L(q.answer)} on the key ({shown_key}), so either is a "
                f"correct choice; the steps go on with {L(q.answer)}, the older entry.")
    if lite:
        words = f"Right: {X} has the smallest key in U ({shown_key}): keys compare on k1, then on k2"
    else:
        words = f"Right: {X} has the smallest k on OPEN (k = {shown_key})"
    others = sorted(q.legal - {choice}, key=str)
    if others:
        words += (f"; {_names(q.trace, others)} {'ties' if len(others) == 1 else 'tie'} with it, "
                  "and equal keys are taken first in, first out")
    return words + "."


def _replan_wrong(q: Question, choice) -> tuple[str, str]:
    L, st = _label(q.trace), q._state
    X = L(choice)
    lite = q.family == "dstar_lite"
    keys = dict((e[0], e[1]) for e in st.open)
    if choice not in keys:
        if lite:
            g, rhs = st.g.get(choice, INF), st.rhs.get(choice, INF)
            if g < INF or rhs < INF:
                return "closed", (f"Not this one: {X} is not in U: it is locally consistent (g = "
                                  f"rhs = {num(g)}), so there is nothing to repair there.")
            return "not_open", (f"Not this one: {X} is not in U and has no value yet (g = rhs = "
                                "∞): the search has not reached it.")
        tag = st.tag.get(choice)
        if tag == "CLOSED":
            return "closed", (f"Not this one: {X} is not on OPEN (it is CLOSED); PROCESS-STATE "
                              "takes only a state on OPEN.")
        return "not_open", (f"Not this one: {X} is NEW: it has never been on OPEN, so "
                            "PROCESS-STATE cannot take it.")
    kx, ka = keys[choice], keys[q.answer]
    if lite:
        if same(kx[0], ka[0]):
            return "tie_rule", (f"Close: {X} ties on k1 = {num(kx[0])}, but another cell in U has "
                                "a smaller k2: keys compare on k1 first, then on k2 (the smaller "
                                "first).")
        low = [min(st.g.get(n, INF), st.rhs.get(n, INF)) for n in keys]
        mine = min(st.g.get(choice, INF), st.rhs.get(choice, INF))
        if len(set(low)) > 1 and same(mine, min(low)):
            return "by_g", (f"Not yet: {X} has the smallest min(g, rhs) in U ({num(mine)}), but U "
                            "is ordered by the key [min(g, rhs) + h + km; min(g, rhs)]: the first "
                            f"part, with the heuristic, counts first; {X}'s key is {key_text(kx)} "
                            f"and the smallest is {key_text(ka)}.")
        return "not_smallest", (f"Not yet: {X}'s key is {key_text(kx)}, but the smallest key in U "
                                f"is {key_text(ka)}: D* Lite expands the cell with the smallest key.")
    hs = [e[2] for e in st.open]
    if len(set(hs)) > 1 and same(st.h.get(choice), min(hs)):
        return "by_h", (f"Not yet: {X} has the smallest h on OPEN (h = {num(st.h.get(choice))}), "
                        "but OPEN is ordered by k = min(h_old, h_new), not by h; "
                        f"{X}'s k is {num(kx)} and the smallest k on OPEN is {num(ka)}.")
    return "not_smallest", (f"Not yet: {X} has k = {num(kx)}, but the smallest k on OPEN is "
                            f"{num(ka)}: PROCESS-STATE takes the state with the smallest k.")


# ============================================================================ a table's row
def check_row(trace, step: int, values: Mapping) -> Feedback:
    """The values typed for the row written at ``step + 1`` (the lecture's table), checked.

    ``values`` maps nodes to numbers (``math.inf`` for ∞).  The verdict names
    the first wrong cell and its misconception: a value not carried down, a
    larger value that should not replace a smaller one, the edge cost alone,
    a value for a node not reached yet, a finished value changed.
    """
    if not isinstance(values, Mapping):
        raise InvalidInputError(f"values must be a dict {{node: value}}, got {shown(values)}")
    step = _step(trace, step)
    before, after = trace.state_at(step), trace.state_at(step + 1)
    events = trace.step_events(step + 1)
    L = _label(trace)
    expanded = next((ev.node for ev in events if ev.kind == "expand"), None)
    base = after.g.get(expanded, INF)
    tried = {ev.node: ev.g for ev in events if ev.kind == "keep" and ev.g is not None}
    written = {ev.node for ev in events if ev.kind in ("push", "update", "reopen")}
    for node, typed in values.items():
        try:
            typed = float(typed)
        except (TypeError, ValueError, OverflowError):
            raise InvalidInputError(
                f"the value for {L(node)}, {shown(typed)}, is not a number; type a number or ∞"
            ) from None
        want, was = after.g.get(node, INF), before.g.get(node, INF)
        if same(typed, want):
            continue
        X = L(node)
        if node in set(before.closed):
            code, msg = "final", (f"{X} is finished (its value is final): it stays {num(was)} in "
                                  "every later row.")
        elif node in tried and same(typed, tried[node]) and was <= typed:
            code, msg = "not_smaller", (f"{X}: through {L(expanded)} it would cost {num(typed)}, but "
                                        "the value above it is smaller: keep the smaller value (it is "
                                        "carried down).")
        elif want == was and was < INF:
            code, msg = "not_carried", (f"{X}: no cheaper way to {X} was found in this row, so the "
                                        "value above it is carried down: write it again.")
        elif typed == INF and was == INF:
            code, msg = "wrong_value", (f"{X} is reached in this row, through {L(expanded)}: "
                                        f"write its new value, g({L(expanded)}) + "
                                        f"c({L(expanded)}, {X}).")
        elif want == INF:
            code, msg = "unreached", (f"{X} is not reached in this row (no expanded node leads to "
                                      "it yet): its value stays ∞.")
        elif node in written and same(typed, want - base) and base > 0:
            code, msg = "edge_only", (f"{X}: that is the edge cost alone; the new value adds it to "
                                      f"{L(expanded)}'s value, g({L(expanded)}) + "
                                      f"c({L(expanded)}, {X}).")
        else:
            code, msg = "wrong_value", (f"{X}: not the value of this row: a new value is the "
                                        "expanded node's value plus the edge cost, written only "
                                        "when it is smaller than the value above.")
        return Feedback(False, msg, step, node, code, "values")
    return Feedback(True, "Every value you typed is the row's.", step, None, part="values")


# ============================================================================ the predictor
def _step(trace, step) -> int:
    n = trace.n_steps
    step = integer("step", step, f"pass a whole number from 0 to {n - 1}")
    if not 0 <= step < n:
        raise InvalidInputError(
            f"step {step} has no next step to predict; this trace's steps run from 0 to {n}")
    return step


class Predictor:
    """The questions of one trace, made as they are asked (from ``state_at`` and
    ``step_events`` only) and kept for a while.

    >>> from lecturekit import examples
    >>> from lecturekit.search import bfs
    >>> p = Predictor(bfs(examples.astar_an().graph, "A", "N", trace=True).trace)
    >>> q = p.question(1)
    >>> q.candidates[0] == q.answer, p.next_question(0), p.question(p.trace.n_steps)
    (True, 0, None)
    """

    def __init__(self, trace) -> None:
        for attr in ("state_at", "step_events", "n_steps", "algorithm", "find_next"):
            if not hasattr(trace, attr):
                raise InvalidInputError(
                    f"a Predictor reads a recorded trace (result.trace), got {shown(trace)}")
        self.trace = trace
        alg = Algorithm(trace.algorithm)
        self.family = ("dstar" if alg == Algorithm.DSTAR else
                       "dstar_lite" if alg == Algorithm.DSTAR_LITE else "search")
        self._questions: OrderedDict = OrderedDict()
        self._order_at = -1  # the step _order describes
        self._order: dict = {}
        self._ticket = 0

    def next_question(self, step: int) -> int | None:
        """The first step at or after ``step`` that asks a question (None: none is left)."""
        if step >= self.trace.n_steps:
            return None
        nxt = self.trace.find_next(step, "expand")
        return None if nxt is None else nxt - 1

    def question(self, step: int) -> Question | None:
        """The question asked at ``step`` (None when step + 1 expands nothing, or at the end)."""
        if step in self._questions:
            self._questions.move_to_end(step)
            return self._questions[step]
        q = None
        if 0 <= step < self.trace.n_steps:
            q = self._make(step)
        self._questions[step] = q
        if len(self._questions) > 64:
            self._questions.popitem(last=False)
        return q

    def entered(self, step: int) -> list:
        """The nodes on OPEN after ``step`` in the order they entered it, oldest first
        (a search's trace; a replanner's: by node)."""
        st = self.trace.state_at(step)
        if self.family != "search":
            return _sorted(e[0] for e in st.open)
        alg = Algorithm(self.trace.algorithm)
        if not alg.informed:  # the trace lists the frontier in pop order
            nodes = [e.node for e in st.open]
            return nodes[::-1] if alg == Algorithm.DFS else nodes
        order = self._entry_order(step)
        return sorted((e.node for e in st.open), key=lambda n: order.get(n, math.inf))

    def _entry_order(self, step: int) -> dict:
        """node -> when it (last) entered OPEN, from the events of steps 0..step."""
        if step < self._order_at:
            self._order_at, self._order, self._ticket = -1, {}, 0
        for k in range(self._order_at + 1, step + 1):
            for ev in self.trace.step_events(k):
                if ev.kind in ("push", "reopen"):
                    self._ticket += 1
                    self._order[ev.node] = self._ticket
                elif ev.kind == "expand":
                    self._order.pop(ev.node, None)
        self._order_at = step
        return self._order

    def _make(self, step: int) -> Question | None:
        trace = self.trace
        ev = _expansion(trace, step + 1)
        if ev is None:
            return None
        st = trace.state_at(step)
        answer = ev.node
        entered = tuple(self.entered(step))
        if self.family == "search":
            a = next((e for e in st.open if e.node == answer), None)
            legal = {answer}
            if a is not None and Algorithm(trace.algorithm).informed:
                legal |= {e.node for e in st.open if same(e.f, a.f) and same(e.g, a.g)}
            return Question(trace, step, "search", entered, frozenset(legal), answer, None, st)
        keys = {e[0]: e[1] for e in st.open}
        ka = keys.get(answer)
        if self.family == "dstar_lite":
            legal = {n for n, k in keys.items() if ka is not None and same(k[0], ka[0])
                     and same(k[1], ka[1])}
            state = "underconsistent" if ev.g == INF else "overconsistent"
        else:
            legal = {n for n, k in keys.items() if ka is not None and same(k, ka)}
            raised = any(e.kind == "raise" and e.node == answer for e in trace.step_events(step + 1))
            state = "RAISE" if raised else "LOWER"
        return Question(trace, step, self.family, entered, frozenset(legal | {answer}), answer,
                        state, st)


def question_at(trace, step: int) -> Question | None:
    """The question a stepper asks at ``step``: what comes off OPEN at ``step + 1``."""
    return Predictor(trace).question(_step(trace, step))


def legal_choices(trace, step: int) -> list:
    """Every node that is right as the next expansion after ``step`` ([] if none is asked)."""
    q = question_at(trace, step)
    return [] if q is None else _sorted(q.legal)


def classify(trace, step: int, choice, **answers) -> Feedback:
    """The verdict on ``choice`` as the node expanded after ``step`` (see :meth:`Question.judge`)."""
    q = question_at(trace, step)
    if q is None:
        raise InvalidInputError(f"step {step + 1} of this trace expands nothing; there is "
                                "nothing to predict there")
    return q.judge(choice, **answers)
