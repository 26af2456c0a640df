"""Predict mode (issue 15): the steppers ask before they show.

- Nothing from a later step is on screen: at every step k a predict-mode
  stepper shows no fact that the replay first shows at step k + 1 (its text,
  its table rows, its sentence), none of the known leaks (the "next" row, the
  box of the newest table row, "expanded at step j" ahead, the totals, the
  number of steps), and its picture is the replay's at k (the replanner's:
  no obstacle not sensed yet, no RAISE/LOWER marks).
- A right guess at each step walks the whole trace, for every stepper and
  every lecture example; any choice a tie allows is right.
- Each misconception has its own message (the library's verdicts, then the
  same through the widgets); a wrong guess leaves the step where it was.
- Score, "show this step", reveal, the limits on stepping, and bad input.

Every expected answer is read off the recorded trace (``step_events``), never
from a second search.
"""

from __future__ import annotations

import html
import math
import re

import numpy as np
import pytest
from widget_helpers import SMALL, fast_pictures  # noqa: F401 (autouse: pictures as digests)

from lecturekit import Graph, GridMap, examples
from lecturekit.errors import InvalidInputError, LecturekitError
from lecturekit.search import astar, bfs, dfs, dijkstra, dijkstra_table, wavefront
from lecturekit.search.predict import (
    MISCONCEPTIONS,
    STATE_WORDS,
    Predictor,
    check_row,
    classify,
    legal_choices,
    question_at,
)
from lecturekit.search.replan.drive import drive
from lecturekit.widgets import (
    DijkstraTableStepper,
    GridStepper,
    ReplanStepper,
    SearchStepper,
)

INF = math.inf


# ---------------------------------------------------------------- what is on screen
def on_screen(w) -> str:
    """The HTML and labels of every part of ``w`` that is displayed (hidden parts skipped)."""
    out = []

    def walk(x):
        layout = getattr(x, "layout", None)
        if layout is not None and layout.display == "none":
            return
        for attr in ("value", "description", "placeholder"):
            v = getattr(x, attr, None)
            if isinstance(v, str) and v:
                out.append(v)
        for c in getattr(x, "children", ()):
            walk(c)

    walk(w)
    return "\n".join(out)


def _text(fragment: str) -> str:
    return " ".join(html.unescape(re.sub(r"<[^>]+>", " ", fragment)).split())


def facts(fragment: str) -> set:
    """The pieces a student reads: each table row (its cells), each line of text."""
    out = set()
    for row in re.findall(r"<tr\b.*?</tr>", fragment, re.S):
        out.add(" | ".join(_text(c) for c in re.findall(r"<t[dh]\b.*?</t[dh]>", row, re.S)))
    rest = re.sub(r"<table\b.*?</table>", "\n", fragment, flags=re.S)
    for piece in re.split(r"<br\s*/?>|</?(?:div|p|caption)\b[^>]*>|\n", rest):
        t = _text(piece)
        if len(t) >= 3:
            out.add(t)
    return out


def replay_facts(r, k):
    r.go(k)
    return facts(on_screen(r))


def assert_nothing_later(p, r, k, n):
    """``p`` (predict mode, at step ``k``) shows nothing the replay ``r`` first shows after ``k``."""
    shown = on_screen(p)
    if k < n:
        new = replay_facts(r, k + 1) - replay_facts(r, k)
        leaked = {f for f in new if f in facts(shown) or (len(f) > 12 and f in _text(shown))}
        assert not leaked, (k, leaked)
    assert not re.search(r"step \d+ of \d+", _text(shown)), "the number of steps is a total"
    assert 'class="lk-open-row next' not in shown and "#FFF1D6" not in shown


def walk(p, r, extra_check=None):
    """Answer every question of ``p`` right, checking each step shown; the number asked."""
    n, asked = p.n_steps, 0
    while True:
        k = p.step
        assert_nothing_later(p, r, k, n)
        if extra_check is not None:
            extra_check(p, r, k)
        q = p.question
        if q is not None and q.step == k:
            assert q.legal <= set(q.candidates)
            fb = p.guess(q.answer)
            assert fb is not None and fb.correct and fb.message.startswith("Right"), fb
            if fb.pending == "state":
                assert p.step == k  # the state is asked before the step is shown
                fb = p.guess(q.state)
                assert fb.correct, fb
            assert p.step == k + 1 and p.error_message == ""
            asked += 1
        elif k < n:
            p.next()
            assert p.step == k + 1 and p.error_message == "", p.error_message
        else:
            break
    assert p.score == (asked, asked) and p.question is None and asked > 0
    return asked


def expansions(trace) -> int:
    return sum(any(ev.kind == "expand" for ev in trace.step_events(k))
               for k in range(1, trace.n_steps + 1))


# ---------------------------------------------------------------- every stepper, every example
GRAPH_RUNS = {
    "dijkstra_af": lambda: dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True),
    "astar_sg": lambda: astar(examples.astar_sg().graph, "S", "G", trace=True),
    "astar_an": lambda: astar(examples.astar_an().graph, "A", "N", trace=True),
    "bfs_an": lambda: bfs(examples.astar_an().graph, "A", "N", trace=True),
    "dfs_an": lambda: dfs(examples.astar_an().graph, "A", "N", trace=True),
    "astar_grid": lambda: astar(GridMap.from_text(SMALL), (0, 0), (4, 7), trace=True),
}


def search_checks(p, r, k):
    r.go(k)
    assert p.image.value == r.image.value  # the replay's picture at k: nothing drawn ahead
    if not p._is_grid:
        for node in p.graph.nodes:  # nothing said about an expansion still to come
            p.inspect_text.value = node
            ahead = [int(j) for j in re.findall(r"expanded at step (\d+)", p.inspect_html.value)]
            assert all(j <= k for j in ahead), (node, k, p.inspect_html.value)
        p.inspect_text.value = ""


@pytest.mark.parametrize("name", list(GRAPH_RUNS))
def test_search_stepper_predicts_every_step_and_shows_nothing_later(name):
    result = GRAPH_RUNS[name]()
    p, r = SearchStepper(result, mode="predict"), SearchStepper(result)
    assert walk(p, r, search_checks) == result.trace.n_steps == len(result.expanded)
    assert p.step == p.n_steps and all(p.node_status(n) == "path" for n in result.path)


def table_checks(p, r, k):
    shown = p.table_html.value  # the box of row j is the node of row j + 1
    rows = min(k, p.n_rows)
    boxes = shown.count('class="boxed"') + shown.count('class="boxed backtrack"')
    if k < p.n_rows:
        assert boxes == max(rows - 1, 0), (k, boxes)  # the newest row's box is the next step's
        assert "tie:" not in re.findall(r"<tr>.*?</tr>", shown, re.S)[-1]
        assert "box it" not in p.sentence_html.value and "expanded first" not in p.sentence_html.value
    r.go(k)
    assert p.image.value == r.image.value


def test_dijkstra_table_stepper_predicts_every_row_then_backtracks_freely():
    table = dijkstra_table(examples.dijkstra_af().graph, "A", goal="F")
    p, r = DijkstraTableStepper(table, mode="predict"), DijkstraTableStepper(table)
    assert walk(p, r, table_checks) == len(table.rows)
    assert p.step == p.n_steps and p.sentence == "A is the start: the path is A-C-D-F, length 5"


def grid_checks(p, r, k):
    r.go(k)
    done = p.state().done
    assert (" of " in p.panels[0].counters_html.value) == done
    assert (p.counters["expanded_total"] is None) == (not done)
    assert p.panels[0].image.value == r.panels[0].image.value


@pytest.mark.parametrize("algorithm", ["bfs", "dfs", "wavefront", "dijkstra", "astar"])
def test_grid_stepper_predicts_every_cell(algorithm):
    p = GridStepper(SMALL, algorithm=algorithm, mode="predict")
    r = GridStepper(SMALL, algorithm=algorithm)
    assert walk(p, r, grid_checks) == p.result.trace.n_steps
    assert p.counters["expanded_total"] == p.result.expansions


def replan_checks(p, r, k):
    for marks in (p.artists.unknown_marks, p.artists.raise_marks, p.artists.lower_marks):
        assert len(marks.get_data()[0]) == 0
    counters, table = p.counters_html.value, p.open_html.value
    assert "whole run" not in counters and "so far (of" not in counters
    for word in ("RAISE", "LOWER", "g &lt; rhs", "g &gt; rhs", "k_min"):
        assert word not in table
    assert all(p.node_status(c) != "unknown" for c in [(0, 4), (1, 4), (2, 4)])


@pytest.mark.parametrize("planner", ["dstar", "dstar_lite"])
def test_replan_stepper_predicts_cell_and_state(planner):
    p = ReplanStepper(examples.dstar_grid(), planner, mode="predict")
    r = ReplanStepper(examples.dstar_grid(), planner)
    assert walk(p, r, replan_checks) == expansions(p.trace)
    assert p.state.robot == p.scenario.goal
    p.reveal()  # replay mode again: the whole run's totals are back
    assert "whole run" in p.counters_html.value


# ---------------------------------------------------------------- ties
def test_every_choice_a_tie_allows_is_right():
    t = dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True).trace
    assert legal_choices(t, 4) == ["E", "F"]  # E and F at 5: the lecture takes E
    t_an = astar(examples.astar_an().graph, "A", "N", trace=True).trace
    assert legal_choices(t_an, 3) == ["J", "M"]  # f = 12, g = 10 both
    for trace, step, other, first in ((t, 4, "F", "E"), (t_an, 3, "M", "J")):
        fb = classify(trace, step, other)
        assert fb.correct and "either is a correct choice" in fb.message and first in fb.message
    # equal f but a smaller g is not a tie the rule allows
    g = Graph.from_edges([("S", "A", 1), ("S", "B", 3), ("A", "G", 10), ("B", "G", 1)],
                         heuristic={"S": 4, "A": 3, "B": 1, "G": 0})
    tg = astar(g, "S", "G", trace=True).trace
    assert legal_choices(tg, 1) == ["B"] and classify(tg, 1, "A").misconception == "tie_rule"
    # equal keys in D*: any of them
    planner, _ = drive(examples.dstar_grid(), "dstar")
    p = Predictor(planner.trace)
    tied = [q for q in map(p.question, range(planner.trace.n_steps)) if q and len(q.legal) > 1]
    assert tied
    q = tied[0]
    other = next(iter(q.legal - {q.answer}))
    assert q.judge(other).correct and q.judge(other, state=q.state).correct
    # through the widget: the tie alternative advances, counted right first time
    w = SearchStepper(dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True), mode="predict")
    for node in "ACBD":
        w.guess(node)
    fb = w.guess("F")
    assert fb.correct and w.step == 5 and w.score == (5, 5) and w.sentence.startswith("expand E")


def test_bfs_takes_the_oldest_and_dfs_the_newest_only():
    t = bfs(examples.astar_an().graph, "A", "N", trace=True).trace
    for k in range(t.n_steps):
        q = question_at(t, k)
        assert q.legal == {q.candidates[0]}  # listed oldest first
    t = dfs(examples.astar_an().graph, "A", "N", trace=True).trace
    for k in range(t.n_steps):
        q = question_at(t, k)
        assert q.legal == {q.candidates[-1]}


# ---------------------------------------------------------------- misconceptions
PHRASE = {
    "greedy": "greedy best-first", "fifo": "is the oldest entry", "lifo": "is the newest entry",
    "closed": ("already CLOSED", "(it is CLOSED)", "locally consistent"),
    "not_open": ("has not been reached yet", "is NEW", "has not reached it"),
    "tie_rule": ("on a tie the larger g goes first", "as deep as", "by the same expansion",
                 "ties on k1"),
    "not_carried": ("values are carried down", "is carried down: write it again"),
    "ignores_h": "Dijkstra's rule",
    "order": "of the frontier (", "by_h": "not by h", "by_g": "with the heuristic, counts first",
    "wrong_state": ("A state is RAISE when", "Overconsistent means"),
    "edge_only": "the edge cost alone", "not_smaller": "keep the smaller value",
    "unreached": "its value stays ∞", "final": "its value is final",
    "wrong_value": ("not the value of this row", "is reached in this row"),
}
PHRASE["not_smallest"] = ("always expands the node with the smallest",
                          "PROCESS-STATE takes the state with the smallest k",
                          "D* Lite expands the cell with the smallest key")


def phrases(code):
    p = PHRASE[code]
    return (p,) if isinstance(p, str) else p


def assert_its_own_message(fb):
    assert not fb.correct and fb.misconception in MISCONCEPTIONS
    assert any(ph in fb.message for ph in phrases(fb.misconception)), fb
    others = [c for c in PHRASE if c != fb.misconception]
    assert not [c for c in others if any(ph in fb.message for ph in phrases(c))], fb


def search_verdicts():
    """(code, feedback) for wrong choices on the lecture's graphs."""
    af = dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True).trace
    sg = astar(examples.astar_sg().graph, "S", "G", trace=True).trace
    an = astar(examples.astar_an().graph, "A", "N", trace=True).trace
    b = bfs(examples.astar_an().graph, "A", "N", trace=True).trace
    d = dfs(examples.astar_an().graph, "A", "N", trace=True).trace
    tie = astar(Graph.from_edges([("S", "A", 1), ("S", "B", 3), ("A", "G", 10), ("B", "G", 1)],
                                 heuristic={"S": 4, "A": 3, "B": 1, "G": 0}), "S", "G",
                trace=True).trace
    cases = [(sg, 1, "G", "greedy"), (af, 1, "B", "fifo"), (d, 1, "H", "fifo"),
             (sg, 3, "D", "lifo"), (b, 1, "H", "lifo"), (af, 2, "A", "closed"),
             (b, 3, "A", "closed"), (sg, 0, "G", "not_open"), (tie, 1, "A", "tie_rule"),
             (b, 1, "B", "tie_rule"), (d, 1, "B", "tie_rule"), (af, 2, "D", "not_carried"),
             (sg, 3, "B", "ignores_h"), (an, 1, "B", "not_smallest"), (af, 3, "E", "not_smallest"),
             (b, 2, "F", "order"), (d, 3, "I", "order")]
    return [(code, classify(t, k, n)) for t, k, n, code in cases]


def table_verdicts():
    t = dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True).trace
    keep = next((k - 1, ev) for k in range(1, t.n_steps + 1) for ev in t.step_events(k)
                if ev.kind == "keep" and ev.node not in t.state_at(k - 1).closed
                and ev.g > t.state_at(k - 1).g.get(ev.node, INF) > 0)
    cases = [(1, {"D": 3}, "edge_only"), (2, {"E": INF}, "not_carried"), (2, {"E": 6}, "not_carried"),
             (keep[0], {keep[1].node: keep[1].g}, "not_smaller"), (0, {"D": 4}, "unreached"),
             (2, {"A": 1}, "final"), (1, {"D": 9}, "wrong_value"), (1, {"D": INF}, "wrong_value")]
    return [(code, check_row(t, k, v)) for k, v, code in cases]


def replan_verdicts():
    out = []
    for name in ("dstar", "dstar_lite"):
        planner, _ = drive(examples.dstar_grid(), name)
        p = Predictor(planner.trace)
        rows, cols = planner.trace.space.shape
        seen = {}
        for k in range(planner.trace.n_steps):
            q = p.question(k)
            if q is None:
                continue
            for cell in [(r, c) for r in range(rows) for c in range(cols)]:
                fb = q.judge(cell)
                if not fb.correct:
                    seen.setdefault(fb.misconception, fb)
            fb = q.judge_state(next(w for w in STATE_WORDS[name] if w != q.state))
            assert not fb.correct
            seen.setdefault("wrong_state", fb)
        want = ({"closed", "not_open", "by_h", "not_smallest", "wrong_state"} if name == "dstar"
                else {"not_open", "by_g", "tie_rule", "not_smallest", "wrong_state"})
        assert want <= set(seen), (name, set(seen))
        out += [(code, fb) for code, fb in seen.items()]
    return out


def test_each_misconception_has_its_own_message():
    verdicts = search_verdicts() + table_verdicts() + replan_verdicts()
    for code, fb in verdicts:
        assert fb.misconception == code, (code, fb)
        assert_its_own_message(fb)
    named = {code for code, _ in verdicts}
    assert {"greedy", "fifo", "closed", "tie_rule", "not_carried"} <= named  # the list
    assert named == set(MISCONCEPTIONS)  # and every other one the library names
    # a wrong message names the chosen node and the rule, never the answer
    fb = classify(astar(examples.astar_sg().graph, "S", "G", trace=True).trace, 1, "G")
    assert "G" in fb.message and " A " not in f" {fb.message} " and "A's" not in fb.message


def test_a_wrong_guess_stays_says_why_and_counts():
    w = SearchStepper(astar(examples.astar_sg().graph, "S", "G", trace=True), mode="predict")
    w.guess("S")
    assert w.step == 1 and w.score == (1, 1)
    before = (w.step, w.open_html.value, w.sentence_html.value)
    fb = w.guess("G")  # smallest h
    assert fb.misconception == "greedy" and (w.step, w.open_html.value, w.sentence_html.value) == before
    assert 'data-misconception="greedy"' in w.predict_panel.feedback.value
    assert w.error_message == "" and w.score == (1, 2)
    w.guess("S")  # closed now
    assert w.feedback.misconception == "closed" and w.step == 1
    fb = w.guess("A")
    assert fb.correct and w.step == 2 and w.score == (1, 2)  # right, but not the first time
    # the buttons: one per node on OPEN, in the order they entered it, CSS hooks on each
    buttons = w.predict_panel.candidates.children
    assert [b.description for b in buttons] == [str(n) for n in w.candidates]
    assert all({"lk-predict-candidate", f"lk-candidate-{b.description}"} <= set(b._dom_classes)
               for b in buttons)
    c = next(b for b in buttons if b.description == "B")
    c.click()  # B: f = 7 > 4
    assert w.step == 2 and w.feedback.misconception == "not_smallest"
    next(b for b in buttons if b.description == "C").click()
    assert w.step == 3 and w.feedback.correct
    # typing a node and "pick"
    w.predict_panel.entry.value = "G"
    w.predict_panel.pick_button.click()
    assert w.step == 4 and w.feedback.correct and w.question is None
    assert "Every expansion is predicted" in w.predict_panel.prompt.value


def test_the_misconceptions_through_each_stepper():
    t = DijkstraTableStepper(dijkstra_table(examples.dijkstra_af().graph, "A", "F"),
                             show_graph=False, mode="predict")
    t.guess("A")
    t.value_boxes["D"].value = "3"  # the edge cost alone
    next(b for b in t.predict_panel.candidates.children if b.description == "C").click()
    assert t.step == 1 and t.feedback.misconception == "edge_only" and t.feedback.part == "values"
    t.value_boxes["D"].value = "4"
    t.value_boxes["E"].value = "∞"  # E is reached in this row
    t.guess("C", values=t._typed_values())
    assert t.step == 1 and t.feedback.misconception == "wrong_value"
    t.value_boxes["E"].value = "5"
    t.predict_panel.entry.value = "C"
    t.predict_panel.pick_button.click()
    assert t.step == 2 and t.feedback.correct and "Every value you typed" in t.feedback.message
    assert all(b.value == "" for b in t.value_boxes.values())  # empty for the next row
    assert t.value_boxes["A"].disabled and t.value_boxes["C"].disabled  # finished columns
    assert t.guess("D").misconception == "not_carried"  # the smallest of the new values only
    g = GridStepper(SMALL, algorithm="astar", mode="predict")
    g.guess((0, 0))
    assert g.guess("(0, 0)").misconception == "closed"
    assert g.guess((4, 7)).misconception == "not_open" and g.step == 1
    d = ReplanStepper(examples.dstar_grid(), "dstar", mode="predict")
    fb = d.guess(d.question.answer)
    assert fb.pending == "state" and d.step == 0
    assert "RAISE" in d.predict_panel.prompt.value and d.predict_panel.states.layout.display is None
    wrong = "RAISE" if d.question.state == "LOWER" else "LOWER"
    next(b for b in d.predict_panel.states.children if b.description == wrong).click()
    assert d.feedback.misconception == "wrong_state" and d.step == 0
    d.guess(d.question.state)
    assert d.step == 1 and d.score == (0, 1)


# ---------------------------------------------------------------- score, reveal, limits
def test_show_this_step_reveal_and_the_limits():
    r = dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True)
    w = SearchStepper(r, mode="predict")
    assert w.mode == "predict" and w.controls._row2.layout.display == "none"
    assert all(b.layout.display == "none" for b in w.controls.jump_buttons.values())
    assert w.next_button.disabled and w.last_button.disabled
    w.next()  # not before predicting
    assert w.step == 0 and "predict first" in w.error_message
    w.go(3)
    assert w.step == 0 and "step 3 is not shown yet" in w.error_message
    w.controls.slider.value = 2
    assert w.step == 0 and w.controls.slider.value == 0 and "not shown yet" in w.error_message
    fb = w.reveal_step()
    assert fb.correct and w.step == 1 and w.score == (0, 1) and "The search takes A" in fb.message
    w.guess("C")
    w.prev()
    assert w.step == 1 and not w.next_button.disabled  # back over what is predicted: free
    assert "The next question waits at step 2" in w.predict_panel.prompt.value
    fb = w.guess("B")  # from an earlier step: the question waiting is answered
    assert fb.correct and w.step == 3 and w.score == (2, 3)
    w.last()
    assert w.step == 3
    w.reveal()
    assert w.mode == "replay" and w.predict_panel.box.layout.display == "none"
    assert w.controls._row2.layout.display is None and not w.next_button.disabled
    w.last()
    assert w.step == w.n_steps and w.score == (2, 3)
    assert "of 6" in w.sentence_html.value
    w.guess("A")
    assert "make it with mode='predict'" in w.error_message


def test_predict_mode_from_a_given_step_and_after_a_new_problem():
    w = SearchStepper(astar(examples.astar_an().graph, "A", "N", trace=True), step=3,
                      mode="predict")
    assert w.step == 3 and w.question.step == 3 and w.first_button.disabled is False
    w.first()
    assert w.step == 0 and w.question.step == 3  # steps up to 3 were given
    g = GridStepper(SMALL, algorithm="bfs", mode="predict")
    g.guess((0, 0))
    g.set_algorithm("astar")
    assert g.step == 0 and g.question.step == 0 and g.score == (1, 1)  # the score runs on
    g.set_compare("dijkstra")
    assert "predict mode asks about one search" in g.error_message and g.compare is None
    assert g.compare_dropdown.disabled


BAD = [
    (lambda: SearchStepper(dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True),
                           mode="guess"), "mode must be 'replay'"),
    (lambda: GridStepper(SMALL, compare="bfs", mode="predict"), "leave out compare="),
    (lambda: ReplanStepper(examples.dstar_grid(), mode=None), "mode must be"),
    (lambda: check_row(dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True).trace, 1,
                       [1, 2]), "values must be a dict"),
    (lambda: question_at(dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True).trace, 6),
     "has no next step to predict"),
    (lambda: Predictor("trace"), "a Predictor reads a recorded trace"),
]


@pytest.mark.parametrize(("make", "phrase"), BAD, ids=range(len(BAD)))
def test_bad_arguments_raise_a_lecturekit_error(make, phrase):
    with pytest.raises(LecturekitError, match=re.escape(phrase)):
        make()


def test_bad_guesses_show_a_message_and_change_nothing():
    w = SearchStepper(dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True), mode="predict")
    for bad, phrase in (("Q", "node 'Q' is not a node"), (None, "is not a node"),
                        ([1, 2], "is not a node")):
        assert w.guess(bad) is None
        assert phrase in w.error_message and w.score == (0, 0) and w.step == 0
    w.predict_panel.pick_button.click()
    assert "type a node first" in w.error_message
    w.raise_errors = True
    with pytest.raises(LecturekitError):
        w.guess("Q")
    w.raise_errors = False
    assert w.guess("A").correct and w.error_message == ""
    t = DijkstraTableStepper(dijkstra_table(examples.dijkstra_af().graph, "A", "F"),
                             show_graph=False, mode="predict")
    t.value_boxes["B"].value = "two"
    t.predict_panel.candidates.children[0].click()
    assert "the value typed for B, 'two', is not a number" in t.error_message and t.step == 0
    assert t.guess("A", values={"Z": 1}) is None and "not a node" in t.error_message
    g = GridStepper(SMALL, mode="predict")
    assert g.guess((9, 9)) is None and "is not a cell of this 5x8 grid" in g.error_message
    d = ReplanStepper(examples.dstar_grid(), "dstar", mode="predict")
    d.guess(d.question.answer)
    assert d.guess("sideways") is None and "the state must be 'RAISE' or 'LOWER'" in d.error_message
    for _ in range(200):  # to the end: then nothing is left to ask
        if d.question is None:
            break
        d.reveal_step() if d.step == d.question.step else d.next()
    assert d.question is None and d.guess((0, 0)) is None
    assert "nothing is left to predict" in d.error_message
    with pytest.raises(InvalidInputError):
        question_at(d.trace, 0).judge_state(None)


# ---------------------------------------------------------------- replay mode unchanged
def test_replay_mode_is_the_default_and_shows_no_predict_panel():
    r = astar(examples.astar_an().graph, "A", "N", trace=True)
    w = SearchStepper(r)
    assert w.mode == "replay" and w.predict_panel.box.layout.display == "none"
    assert w.question is None and w.score == (0, 0)
    assert w.view() == SearchStepper(r, mode="replay").view()
    w.go(3)
    assert 'class="lk-open-row next' in w.open_html.value and "of 6" in w.sentence_html.value
    g = GridStepper(SMALL)
    assert " of " in g.panels[0].counters_html.value and g.counters["expanded_total"] > 0
    np.testing.assert_array_equal(wavefront(GridMap.from_text(SMALL), (0, 0), (4, 7)).numbers,
                                  GridStepper(SMALL, algorithm="wavefront").result.numbers)


def test_a_step_that_cannot_be_drawn_leaves_the_question_waiting():
    w = SearchStepper(dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True), mode="predict")
    w.guess("A")
    before = (w.step, w.score, w.view(), w.question.step)

    def boom(_k):
        raise RuntimeError("boom")

    w._render = boom
    try:
        assert w.guess("C") is None
    finally:
        del w._render
    assert "unexpected error: RuntimeError: boom" in w.error_message
    assert (w.step, w.score, w.view(), w.question.step) == before
    assert "Predict:" in w.predict_panel.prompt.value
    assert w.guess("C").correct and w.step == 2 and w.score == (2, 2)
