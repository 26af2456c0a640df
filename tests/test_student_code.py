"""check_search and check_cubic: a student's own searches and cubic, checked step by step.

The "students" here are written the way students write them, each in its own
style, none sharing code with the library's reference loops or mutants:
correct ones in three styles (dict + heap, a list scanned with min(), a
recursive DFS) and with other legal tie and neighbour orders, wrong ones
with each known mistake, broken ones (an endless loop, an exception, garbage
returned).
"""

from __future__ import annotations

import heapq
import math
import re
import time
from collections import deque

import pytest

from lecturekit import examples
from lecturekit._format import number as num
from lecturekit.exercises import CodeFeedback, check_cubic, check_search
from lecturekit.exercises import mutants as M
from lecturekit.exercises.legality import judge
from lecturekit.exercises.problems import SearchProblem, reference_result, search_problems
from lecturekit.exercises.student_code import cubic_cases
from lecturekit.search import Trace, dijkstra
from lecturekit.trajectory import cubic

ALL = ("bfs", "dfs", "dijkstra", "astar")


def back(parent, node):
    path = [node]
    while parent[path[-1]] is not None:
        path.append(parent[path[-1]])
    return path[::-1]


# ====================================================================== correct students
def dijkstra_heap(problem):
    """Style 1: dicts and a heap with lazy deletion; ties: smallest f, then FIFO (no g rule)."""
    start, goal = problem.start, problem.goal
    g, parent, closed = {start: 0}, {start: None}, set()
    heap, n = [(problem.h(start), 0, start)], 1
    problem.push(start, 0)
    while heap:
        _, _, u = heapq.heappop(heap)
        if u in closed:
            continue
        closed.add(u)
        problem.expand(u)
        if u == goal:
            return back(parent, u)
        for v, cost in problem.neighbors(u):
            if v not in closed and g[u] + cost < g.get(v, math.inf):
                g[v] = g[u] + cost
                parent[v] = u
                heapq.heappush(heap, (g[v] + problem.h(v), n, v))
                n += 1
                problem.push(v, g[v], parent=u)
    return None


def dijkstra_heap_lifo_ties(problem):
    """The same, but among equal f the newest entry first (a legal tie order the reference never uses)."""
    start, goal = problem.start, problem.goal
    g, parent, closed = {start: 0}, {start: None}, set()
    heap, n = [(problem.h(start), 0, start)], 1
    while heap:
        _, _, u = heapq.heappop(heap)
        if u in closed:
            continue
        closed.add(u)
        problem.expand(u)
        if u == goal:
            return back(parent, u)
        for v, cost in problem.neighbors(u):
            if v not in closed and g[u] + cost < g.get(v, math.inf):
                g[v] = g[u] + cost
                parent[v] = u
                heapq.heappush(heap, (g[v] + problem.h(v), -n, v))
                n += 1
    return None


def dijkstra_list_scan(problem):
    """Style 2: OPEN as a list scanned with min(); ties by the node's name (reversed)."""
    open_list = [problem.start]
    g = {problem.start: 0}
    parent = {problem.start: None}
    closed = []
    while len(open_list) > 0:
        u = min(open_list, key=lambda n: (g[n] + problem.h(n), str(n)[::-1]))
        open_list.remove(u)
        closed.append(u)
        problem.expand(u)
        if u == problem.goal:
            path = [u]
            while parent[u] is not None:
                u = parent[u]
                path.insert(0, u)
            return path
        for v, cost in problem.neighbors(u):
            if v in closed:
                continue
            new_g = g[u] + cost
            if v not in open_list:
                open_list.append(v)
                g[v] = new_g
                parent[v] = u
                problem.push(v, new_g)
            elif new_g < g[v]:
                g[v] = new_g
                parent[v] = u
                problem.push(v, new_g)
    return None


def bfs_deque(problem):
    frontier = deque([problem.start])
    parent = {problem.start: None}
    problem.push(problem.start)
    while frontier:
        u = frontier.popleft()
        problem.expand(u)
        if u == problem.goal:
            return back(parent, u)
        for v, _ in problem.neighbors(u):
            if v not in parent:
                parent[v] = u
                frontier.append(v)
                problem.push(v, parent=u)
    return None


def bfs_reversed_neighbours(problem):
    """A legal BFS that looks at the neighbours last to first."""
    frontier = deque([problem.start])
    parent = {problem.start: None}
    while frontier:
        u = frontier.popleft()
        problem.expand(u)
        if u == problem.goal:
            return back(parent, u)
        for v, _ in reversed(problem.neighbors(u)):
            if v not in parent:
                parent[v] = u
                frontier.append(v)
    return None


def bfs_layers(problem):
    """A legal BFS one layer at a time, each layer in sorted order (not FIFO within a layer)."""
    parent = {problem.start: None}
    layer = [problem.start]
    while layer:
        nxt = []
        for u in sorted(layer, key=str):
            problem.expand(u)
            if u == problem.goal:
                return back(parent, u)
            for v, _ in problem.neighbors(u):
                if v not in parent:
                    parent[v] = u
                    nxt.append(v)
        layer = nxt
    return None


def dfs_recursive(problem):
    """Style 3: recursive DFS."""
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


def dfs_stack_unreversed(problem):
    """The stack form, skipping closed nodes when popped; neighbours pushed in order (so the last
    neighbour is explored first: a legal neighbour order)."""
    stack = [problem.start]
    closed = set()
    parent = {problem.start: None}
    while stack:
        u = stack.pop()
        if u in closed:
            continue
        closed.add(u)
        problem.expand(u)
        if u == problem.goal:
            return back(parent, u)
        for v, _ in problem.neighbors(u):
            if v not in closed:
                parent[v] = u
                stack.append(v)
                problem.push(v)
    return None


def dfs_marking_stack(problem):
    """The stack form that marks a node when it pushes it (AIMA's depth-first graph search)."""
    stack = [problem.start]
    parent = {problem.start: None}
    while stack:
        u = stack.pop()
        problem.expand(u)
        if u == problem.goal:
            return back(parent, u)
        for v, _ in problem.neighbors(u):
            if v not in parent:
                parent[v] = u
                stack.append(v)
    return None


CORRECT_STUDENTS = [
    (dijkstra_heap, "dijkstra"), (dijkstra_heap, "astar"),
    (dijkstra_heap_lifo_ties, "dijkstra"), (dijkstra_heap_lifo_ties, "astar"),
    (dijkstra_list_scan, "dijkstra"), (dijkstra_list_scan, "astar"),
    (bfs_deque, "bfs"), (bfs_reversed_neighbours, "bfs"), (bfs_layers, "bfs"),
    (dfs_recursive, "dfs"), (dfs_stack_unreversed, "dfs"), (dfs_marking_stack, "dfs"),
]


@pytest.mark.parametrize("student, algorithm", CORRECT_STUDENTS,
                         ids=[f"{s.__name__}-{a}" for s, a in CORRECT_STUDENTS])
def test_correct_students_are_accepted_on_every_problem(student, algorithm):
    fb = check_search(student, algorithm)
    assert isinstance(fb, CodeFeedback)
    assert fb.correct, str(fb)
    assert fb.step is None and fb.misconception is None
    assert "hidden variants" in str(fb)


def test_the_legal_orders_really_differ_from_the_reference():
    # the tie-order and neighbour-order students are not the reference in disguise
    spec = search_problems("dijkstra")[0]
    p = SearchProblem(spec)
    dijkstra_heap_lifo_ties(p)
    assert p.expanded == ["A", "C", "B", "D", "F"] != examples.dijkstra_af().expected["expansion_order"]
    for student in (dfs_stack_unreversed, dfs_marking_stack):
        differs = 0
        for spec in search_problems("dfs"):
            p = SearchProblem(spec)
            student(p)
            differs += p.expanded != reference_result(spec).expanded
        assert differs >= 3, student.__name__
    spec = search_problems("bfs")[2]  # A–N
    p, q = SearchProblem(spec), SearchProblem(spec)
    bfs_reversed_neighbours(p)
    bfs_layers(q)
    assert p.expanded != reference_result(spec).expanded != q.expanded


def test_every_reference_run_is_legal():
    for algorithm in ALL:
        for spec in search_problems(algorithm):
            r = reference_result(spec)
            v = judge(spec, r.expanded, [])
            assert v.ok, (algorithm, spec.key, v)
            assert v.model.expanded == r.expanded


def test_judge_accepts_every_tie_on_the_lecture_af():
    spec = search_problems("dijkstra")[0]
    for order in (["A", "C", "B", "D", "E", "F"], ["A", "C", "B", "D", "F"]):
        assert judge(spec, order, []).ok
    v = judge(spec, ["A", "C", "B", "E"], [])
    assert (v.step, v.kind, v.legal) == (4, "not smallest", ["D"])


# ====================================================================== the recorder
def test_the_students_run_is_a_trace_that_replays_like_the_librarys():
    fb = check_search(dijkstra_heap, "dijkstra", problems=search_problems("dijkstra")[:1])
    trace = fb.run.trace
    assert isinstance(trace, Trace)
    ref = dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True).trace
    assert trace.n_steps == ref.n_steps == 6
    for k in range(trace.n_steps + 1):
        mine, theirs = trace.state_at(k), ref.state_at(k)
        assert mine.closed == theirs.closed
        assert {(e.node, e.g) for e in mine.open} == {(e.node, e.g) for e in theirs.open}
    assert trace.state_at(1).open_nodes == ["C", "B"]


def test_push_without_g_and_expand_record_through_the_trace():
    p = SearchProblem(search_problems("bfs")[0])
    p.expand("A")
    p.push("B")
    p.push("C", parent="A")
    assert p.trace.state_at(1).open_nodes == ["B", "C"]
    assert p.pushes == [(1, "B", None, None), (1, "C", None, "A")]
    grid = SearchProblem(search_problems("bfs")[-1])
    grid.expand([0, 0])  # a cell as a list becomes a tuple
    assert grid.expanded == [(0, 0)]
    assert all(isinstance(v, tuple) for v, _ in grid.neighbors((0, 0)))


# ====================================================================== wrong students
def wrong_goal_when_generated(problem):
    g, parent, closed = {problem.start: 0}, {problem.start: None}, set()
    heap = [(0, problem.start)]
    while heap:
        _, u = heapq.heappop(heap)
        if u in closed:
            continue
        closed.add(u)
        problem.expand(u)
        for v, cost in problem.neighbors(u):
            if v not in closed and g[u] + cost < g.get(v, math.inf):
                g[v] = g[u] + cost
                parent[v] = u
                if v == problem.goal:
                    return back(parent, v)
                heapq.heappush(heap, (g[v] + problem.h(v), v))
    return None


def wrong_g_never_lowered(problem):
    open_list, g, parent, closed = [problem.start], {problem.start: 0}, {problem.start: None}, []
    while open_list:
        u = min(open_list, key=lambda n: g[n] + problem.h(n))
        open_list.remove(u)
        closed.append(u)
        problem.expand(u)
        if u == problem.goal:
            return back(parent, u)
        for v, cost in problem.neighbors(u):
            if v not in g:
                g[v] = g[u] + cost
                parent[v] = u
                open_list.append(v)
    return None


def wrong_greedy(problem):
    heap, parent, closed = [(problem.h(problem.start), problem.start)], {problem.start: None}, set()
    while heap:
        _, u = heapq.heappop(heap)
        if u in closed:
            continue
        closed.add(u)
        problem.expand(u)
        if u == problem.goal:
            return back(parent, u)
        for v, _ in problem.neighbors(u):
            if v not in closed and v not in parent:
                parent[v] = u
                heapq.heappush(heap, (problem.h(v), v))
    return None


def wrong_f_is_g(problem):
    g, parent, done = {problem.start: 0}, {problem.start: None}, set()
    heap = [(0, 0, problem.start)]
    k = 0
    while heap:
        gu, _, u = heapq.heappop(heap)
        if u in done:
            continue
        done.add(u)
        problem.expand(u)
        if u == problem.goal:
            return back(parent, u)
        for v, cost in problem.neighbors(u):
            if v not in done and gu + cost < g.get(v, math.inf):
                g[v] = gu + cost
                parent[v] = u
                k += 1
                heapq.heappush(heap, (g[v], k, v))
    return None


def wrong_no_closed_set(problem):
    # a heap without a CLOSED set: an old entry popped again is expanded again
    g, parent = {problem.start: 0}, {problem.start: None}
    heap = [(problem.h(problem.start), 0, problem.start)]
    k = 0
    while heap:
        _, _, u = heapq.heappop(heap)
        problem.expand(u)
        if u == problem.goal:
            return back(parent, u)
        for v, cost in problem.neighbors(u):
            if g[u] + cost < g.get(v, math.inf):
                g[v] = g[u] + cost
                parent[v] = u
                k += 1
                heapq.heappush(heap, (g[v] + problem.h(v), k, v))
                heapq.heappush(heap, (g[v] + problem.h(v) + 1, k, v))  # and a spare copy
    return None


def wrong_first_parent(problem):
    g, parent, closed = {problem.start: 0}, {problem.start: None}, set()
    heap, k = [(problem.h(problem.start), 0, problem.start)], 0
    while heap:
        _, _, u = heapq.heappop(heap)
        if u in closed:
            continue
        closed.add(u)
        problem.expand(u)
        if u == problem.goal:
            return back(parent, u)
        for v, cost in problem.neighbors(u):
            if v not in closed and g[u] + cost < g.get(v, math.inf):
                g[v] = g[u] + cost
                parent.setdefault(v, u)
                k += 1
                heapq.heappush(heap, (g[v] + problem.h(v), k, v))
    return None


def wrong_costs_ignored(problem):
    queue, parent = deque([problem.start]), {problem.start: None}
    while queue:
        u = queue.popleft()
        problem.expand(u)
        if u == problem.goal:
            return back(parent, u)
        for v, _ in problem.neighbors(u):
            if v not in parent:
                parent[v] = u
                queue.append(v)
    return None


def wrong_bfs_lifo(problem):
    frontier, parent = [problem.start], {problem.start: None}
    while frontier:
        u = frontier.pop()  # the newest: this is DFS
        problem.expand(u)
        if u == problem.goal:
            return back(parent, u)
        for v, _ in problem.neighbors(u):
            if v not in parent:
                parent[v] = u
                frontier.append(v)
    return None


def wrong_dfs_fifo(problem):
    frontier, seen, parent = [problem.start], {problem.start}, {problem.start: None}
    while frontier:
        u = frontier.pop(0)  # the oldest: this is BFS
        problem.expand(u)
        if u == problem.goal:
            return back(parent, u)
        for v, _ in reversed(problem.neighbors(u)):
            if v not in seen:
                seen.add(v)
                parent[v] = u
                frontier.append(v)
    return None


def wrong_bfs_goal_when_generated(problem):
    queue, parent = deque([problem.start]), {problem.start: None}
    while queue:
        u = queue.popleft()
        problem.expand(u)
        for v, _ in problem.neighbors(u):
            if v not in parent:
                parent[v] = u
                if v == problem.goal:
                    return back(parent, v)
                queue.append(v)
    return None


def wrong_bfs_no_visited(problem):
    queue, parent = deque([problem.start]), {problem.start: None}
    while queue:
        u = queue.popleft()
        problem.expand(u)
        if u == problem.goal:
            return back(parent, u)
        for v, _ in problem.neighbors(u):
            parent.setdefault(v, u)
            queue.append(v)
    return None


WRONG_STUDENTS = [
    (wrong_goal_when_generated, "dijkstra", "goal tested when generated"),
    (wrong_goal_when_generated, "astar", "goal tested when generated"),
    (wrong_g_never_lowered, "dijkstra", "g never lowered"),
    (wrong_g_never_lowered, "astar", "g never lowered"),
    (wrong_greedy, "astar", "f = h (greedy)"),
    (wrong_f_is_g, "astar", "f = g (heuristic left out)"),
    (wrong_no_closed_set, "dijkstra", "closed nodes expanded again"),
    (wrong_no_closed_set, "astar", "closed nodes expanded again"),
    (wrong_first_parent, "dijkstra", "path from the first parent"),
    (wrong_first_parent, "astar", "path from the first parent"),
    (wrong_costs_ignored, "dijkstra", "edge costs ignored"),
    (wrong_bfs_lifo, "bfs", "LIFO instead of FIFO"),
    (wrong_dfs_fifo, "dfs", "FIFO instead of LIFO"),
    (wrong_bfs_goal_when_generated, "bfs", "goal tested when generated"),
    (wrong_bfs_no_visited, "bfs", "closed nodes expanded again"),
]


@pytest.mark.parametrize("student, algorithm, misconception", WRONG_STUDENTS,
                         ids=[f"{s.__name__}-{a}" for s, a, _ in WRONG_STUDENTS])
def test_each_mistake_is_rejected_and_named(student, algorithm, misconception):
    fb = check_search(student, algorithm)
    assert not fb.correct
    assert fb.misconception == misconception, str(fb)
    assert str(fb).startswith("✘ ")


@pytest.mark.parametrize("mutant", M.SEARCH_MUTANTS, ids=lambda m: m.function.__name__)
def test_the_librarys_own_mutants_are_named_on_every_problem_they_fail(mutant):
    for seed in (0, 2, 3):  # other seeds, other hidden variants (2 and 3 once showed gaps)
        for algorithm in mutant.algorithms:
            failed = 0
            for spec in search_problems(algorithm, seed):
                fb = check_search(mutant.function, algorithm, problems=[spec], seed=seed)
                if not fb.correct:
                    failed += 1
                    assert fb.misconception == mutant.name, (seed, spec.key, str(fb))
            assert failed


@pytest.mark.parametrize("seed", [1, 3, 7])
def test_other_seeds_other_variants_same_verdicts(seed):
    assert [s.key for s in search_problems("astar", seed)] == [s.key for s in search_problems("astar")]
    assert search_problems("astar", seed)[2].adjacency != search_problems("astar")[2].adjacency
    for student, algorithm in CORRECT_STUDENTS:
        assert check_search(student, algorithm, seed=seed).correct
    for student, algorithm, misconception in WRONG_STUDENTS:
        assert check_search(student, algorithm, seed=seed).misconception == misconception


def test_the_first_illegal_step_and_what_was_legal_are_told():
    fb = check_search(wrong_costs_ignored, "dijkstra")
    assert fb.step == 2
    assert "at step 2 OPEN held C (g = 1) with the smallest g; you expanded B (g = 2)" in str(fb)
    fb = check_search(wrong_greedy, "astar")
    assert fb.step == 2 and "OPEN held A (f = 1 + 3 = 4)" in str(fb)


def test_an_unnamed_mistake_says_what_was_legal_without_later_steps():
    def alphabetical(problem):  # expands in alphabetical order of names
        seen = [problem.start]
        for u in sorted(problem.neighbors(problem.start)):
            seen.append(u[0])
        for u in seen:
            problem.expand(u)
        return None

    fb = check_search(alphabetical, "dijkstra")
    assert fb.misconception is None and fb.step == 2
    assert str(fb).endswith("among equal values any may go first.")
    assert "at step 2 OPEN held C (g = 1) with the smallest g; you expanded B (g = 2)." in str(fb)


def test_a_hard_coded_lecture_answer_fails_on_a_hidden_variant():
    answers = {}
    for spec in search_problems("dijkstra"):
        if not spec.hidden:
            r = reference_result(spec)
            answers[(spec.start, spec.goal)] = (r.expanded, r.path)

    def memorised(problem):
        order, path = answers.get((problem.start, problem.goal), ([problem.start], [problem.start]))
        for u in order:
            problem.expand(u)
        return list(path)

    lecture = [s for s in search_problems("dijkstra") if not s.hidden]
    assert check_search(memorised, "dijkstra", problems=lecture).correct
    fb = check_search(memorised, "dijkstra")
    assert not fb.correct and fb.problem.startswith("hidden problem")


# ====================================================================== safety
def test_an_endless_loop_is_feedback_within_the_limit_and_the_next_call_works():
    def forever(problem):
        problem.expand(problem.start)
        while True:
            pass

    t = time.perf_counter()
    fb = check_search(forever, "bfs", seconds=0.3)
    assert time.perf_counter() - t < 3
    assert fb.status == "invalid" and not fb.correct
    assert "did not return within 0.3 s" in str(fb)
    assert check_search(bfs_deque, "bfs").correct


def test_an_exception_names_the_students_line():
    def crashes(problem):
        problem.expand(problem.start)
        costs = {}
        return costs[problem.goal] + 1

    fb = check_search(crashes, "dijkstra")
    assert not fb.correct
    assert "KeyError" in str(fb) and "return costs[problem.goal] + 1" in str(fb)
    assert re.search(r"line \d+ of crashes", str(fb))


def test_a_bad_node_given_to_the_problem_is_the_students_line():
    def typo(problem):
        problem.expand(problem.start)
        return problem.neighbors("no such node")

    fb = check_search(typo, "bfs")
    assert "'no such node' is not a node of this problem" in str(fb)
    assert 'return problem.neighbors("no such node")' in str(fb)


def test_a_run_far_too_long_is_stopped_and_its_first_fault_told():
    def again_and_again(problem):
        while True:
            problem.expand(problem.start)

    fb = check_search(again_and_again, "dfs")
    assert fb.step == 2 and "expanded A again" in str(fb) and "stopped" in str(fb)
    assert fb.misconception == "closed nodes expanded again"


def test_wrong_arguments_and_no_function():
    assert check_search(None, "bfs").status == "not answered"
    assert check_search("bfs", "bfs").status == "invalid"
    fb = check_search(lambda graph, start, goal: None, "bfs")
    assert "one argument, the problem" in str(fb)


def test_a_failure_of_the_checker_itself_is_invalid_feedback(monkeypatch):
    import lecturekit.exercises.student_code as student_code

    def broken(*args, **kwargs):
        raise RuntimeError("the checker's own bug")

    monkeypatch.setattr(student_code, "judge", broken)
    fb = check_search(bfs_deque, "A*")
    assert isinstance(fb, CodeFeedback) and fb.status == "invalid"
    assert fb.exercise == "your A*" and "could not be checked" in str(fb)
    with pytest.raises(ValueError, match="algorithm must be one of"):
        check_search(bfs_deque, "greedy")


def _with_return(search, value_of):
    def student(problem):
        path = search(problem)
        return value_of(path, problem)

    return student


@pytest.mark.parametrize("value_of, words", [
    (lambda path, p: None, "returned None"),
    (lambda path, p: "".join(path), "returned a string"),
    (lambda path, p: {v: None for v in path}, "returned a dict"),
    (lambda path, p: path[::-1], "from the goal back to the start"),
    (lambda path, p: path[1:], "not at the start"),
    (lambda path, p: path[:-1], "not at the goal"),
    (lambda path, p: [path[0], path[-1]], "there is no edge"),
    (lambda path, p: (path, 5), "a pair"),
    (lambda path, p: iter(path), "an iterator"),
    (lambda path, p: len(path), "a number"),
], ids=["None", "str", "dict", "reversed", "start", "end", "non-edge", "pair", "iterator", "number"])
def test_garbage_returns_get_specific_messages(value_of, words):
    fb = check_search(_with_return(dijkstra_heap, value_of), "dijkstra")
    assert not fb.correct
    assert words in str(fb), str(fb)
    assert fb.problem.startswith("the lecture's A–F")


def test_nothing_recorded_and_a_node_recorded_twice():
    fb = check_search(lambda problem: [problem.start, problem.goal], "dijkstra")
    assert "recorded no expansion" in str(fb) and fb.step == 1

    def twice(problem):
        path = bfs_deque(problem)
        problem.expand(problem.goal)
        return path

    fb = check_search(twice, "bfs")
    assert "the goal F was expanded at step 5: the search stops there" in str(fb)


def test_a_path_must_follow_the_students_own_back_pointers():
    def liar(problem):
        path = dijkstra_heap(problem)  # pushes with parent=...
        if problem.goal == "F":
            return ["A", "B", "D", "F"] if path == ["A", "C", "D", "F"] else path
        return path

    fb = check_search(liar, "dijkstra")
    assert "your path steps B → D, but you put D on OPEN with parent C" in str(fb)
    assert fb.step is None and not fb.correct


def test_a_goal_taken_off_open_but_not_recorded_is_told_so():
    def tests_before_recording(problem):
        g, parent, closed = {problem.start: 0}, {problem.start: None}, set()
        heap = [(0, 0, problem.start)]
        k = 0
        while heap:
            _, _, u = heapq.heappop(heap)
            if u in closed:
                continue
            if u == problem.goal:  # right test, but the goal's expansion is never recorded
                return back(parent, u)
            closed.add(u)
            problem.expand(u)
            for v, cost in problem.neighbors(u):
                if v not in closed and g[u] + cost < g.get(v, math.inf):
                    g[v] = g[u] + cost
                    parent[v] = u
                    k += 1
                    heapq.heappush(heap, (g[v] + problem.h(v), k, v))
        return None

    fb = check_search(tests_before_recording, "dijkstra")
    assert fb.step == 6 and fb.misconception is None
    assert "stopped with the goal F next in line" in str(fb)


def test_unreachable_goal_needs_none():
    spec = next(s for s in search_problems("bfs") if s.family == "unreachable")
    fb = check_search(_with_return(bfs_deque, lambda path, p: [p.start]), "bfs", problems=[spec])
    assert "cannot be reached" in str(fb)
    assert check_search(_with_return(bfs_deque, lambda path, p: []), "bfs", problems=[spec]).correct


def test_wrong_pushed_g_values_are_caught():
    def pushes_f(problem):
        path = None
        g, parent, closed = {problem.start: 0}, {problem.start: None}, set()
        heap = [(problem.h(problem.start), 0, problem.start)]
        k = 0
        while heap:
            _, _, u = heapq.heappop(heap)
            if u in closed:
                continue
            closed.add(u)
            problem.expand(u)
            if u == problem.goal:
                return back(parent, u)
            for v, cost in problem.neighbors(u):
                if v not in closed and g[u] + cost < g.get(v, math.inf):
                    g[v] = g[u] + cost
                    parent[v] = u
                    k += 1
                    heapq.heappush(heap, (g[v] + problem.h(v), k, v))
                    problem.push(v, g[v] + problem.h(v))  # f where g belongs
        return path

    fb = check_search(pushes_f, "astar")
    assert fb.step == 1 and fb.misconception == "f recorded as g"
    assert "during step 1 you put A on OPEN with 4 f = g + h where push takes g" in str(fb)


# ====================================================================== no leaks
def _secrets(spec):
    r = reference_result(spec)
    L = spec.label
    texts = []
    for nodes in (r.expanded, r.path):
        if len(nodes) >= 2:
            labels = [L(n) for n in nodes]
            texts += [sep.join(labels) for sep in (", ", " ", "", "-", " → ", ",")]
            texts.append(str(list(nodes)))
    return texts


def _digits_outside_titles(message, spec):
    text = message.replace(spec.title, "")
    text = re.sub(r"step \d+", "", text)
    text = re.sub(r"\(\d+, \d+\)", "", text)  # grid cells
    return re.findall(r"\d", text)


def test_no_feedback_on_a_hidden_variant_leaks_its_answer():
    checked = 0
    for mutant in M.SEARCH_MUTANTS:
        for algorithm in mutant.algorithms:
            for spec in search_problems(algorithm):
                if not spec.hidden:
                    continue
                message = str(check_search(mutant.function, algorithm, problems=[spec]))
                for secret in _secrets(spec):
                    assert secret not in message, (mutant.function.__name__, spec.key, message)
                assert not _digits_outside_titles(message, spec), (spec.key, message)
                checked += 1
    assert checked > 60


def test_feedback_on_the_lecture_graphs_never_prints_the_full_answer():
    for mutant in M.SEARCH_MUTANTS:
        for algorithm in mutant.algorithms:
            for spec in search_problems(algorithm):
                if spec.hidden:
                    continue
                message = str(check_search(mutant.function, algorithm, problems=[spec]))
                for secret in _secrets(spec):
                    assert secret not in message, (mutant.function.__name__, spec.key, message)


# ====================================================================== the stepper
def test_the_stepper_shows_both_runs_and_nothing_past_the_first_illegal_step():
    fb = check_search(wrong_costs_ignored, "dijkstra")
    w = fb.stepper()
    assert w.divergence == 2 and w.n_steps >= 5
    w.go(1)
    assert "expanded A" in w.mine.value and "expanded A" in w.reference.value
    w.go(2)
    assert "no correct search expands" in w.mine.value
    assert "could expand: <b>C</b>" in w.reference.value
    w.go(3)
    assert "not shown past your first illegal step" in w.reference.value
    assert check_search(dfs_recursive, "dfs").stepper().n_steps == 6  # A, B, D, C, E, F


def test_the_stepper_of_a_hidden_problem_shows_no_numbers():
    spec = next(s for s in search_problems("dijkstra") if s.family == "spread")
    fb = check_search(M.g_never_lowered, "dijkstra", problems=[spec])
    w = fb.stepper()
    for k in range(w.n_steps + 1):
        w.go(k)
        for pane in (w.mine.value, w.reference.value):
            text = re.sub(r"<[^>]+>|step \d+|after step \d+|:\d+px|#\w+|\d+px", "", pane)
            assert not re.search(r"g=|f=", text), text


# ====================================================================== the cubic
def right_cubic(theta0, thetaf, tf):
    d = thetaf - theta0
    return theta0, 0.0, 3 * d / tf**2, -2 * d / tf**3


def test_the_right_cubic_passes_every_case():
    fb = check_cubic(right_cubic)
    assert fb.correct and fb.step is None
    cases = cubic_cases()
    assert any(t1 < t0 for t0, t1, _ in cases)
    assert any(tf != 4 for *_, tf in cases)
    assert any(t0 < 0 or t1 < 0 for t0, t1, _ in cases)
    assert cubic_cases(seed=3) != cases and cubic_cases() == cases


@pytest.mark.parametrize("slip", M.CUBIC_SLIPS, ids=lambda s: s.name)
def test_each_slip_is_named(slip):
    fb = check_cubic(slip.function)
    assert not fb.correct and fb.misconception == slip.name, str(fb)


def _same_on(a, b, case) -> bool:
    try:
        return all(math.isclose(x, y, rel_tol=1e-9, abs_tol=1e-9) for x, y in zip(a(*case), b(*case)))
    except ZeroDivisionError:
        return False


@pytest.mark.parametrize("slip", M.CUBIC_SLIPS, ids=lambda s: s.name)
def test_each_slip_is_named_on_every_case_without_the_right_coefficients(slip):
    by_name = {s.name: s for s in M.CUBIC_SLIPS}
    named = 0
    for case in cubic_cases():
        fb = check_cubic(slip.function, cases=[case])
        if fb.correct:
            continue
        # on one case two slips may give the same numbers (tf = 1.5 makes two of them agree)
        assert fb.misconception in by_name, str(fb)
        assert _same_on(by_name[fb.misconception].function, slip.function, case), (case, str(fb))
        named += fb.misconception == slip.name
        text = str(fb).replace(by_name[fb.misconception].explain, "")
        quoted = {float(x) for x in re.findall(r"-?\d+(?:\.\d+)?", text.split(":", 1)[1])}
        allowed = set(case) | {float(num(x)) for x in slip.function(*case)} | {0.0}
        for value in cubic(*case).coefficients[2:]:
            assert float(num(value)) in allowed or float(num(value)) not in quoted, (case, str(fb))
    # the fixed cases hold tf = 1.5 and tf = 3, where a slipped board line agrees with another
    # slip or with the right answer: there the other name (or "correct") is the honest reply
    assert named >= len(cubic_cases()) - 2


def test_cubic_slips_the_student_writes():
    def spoken_line(theta0, thetaf, tf):  # the lecturer's spoken a3 = −2/tf² (θf − θ0)
        a2 = 3 * (thetaf - theta0) / tf**2
        a3 = -2 / tf**2 * (thetaf - theta0)
        return [theta0, 0, a2, a3]

    fb = check_cubic(spoken_line)
    assert (fb.step, fb.misconception) == (1, "tf² for tf³ in a3")
    assert "the lecture's case" in str(fb)

    def only_works_on_the_board(theta0, thetaf, tf):
        return (theta0, 0, 3 * (thetaf - theta0) / 16, -2 * (thetaf - theta0) / 64)

    fb = check_cubic(only_works_on_the_board)
    assert not fb.correct and fb.step == 2 and fb.misconception is None


def test_cubic_garbage_and_safety():
    assert "returned None" in str(check_cubic(lambda a, b, c: None))
    assert "return four" in str(check_cubic(lambda a, b, c: (a, 0, 1)))
    assert "a dict" in str(check_cubic(lambda a, b, c: {"a0": a}))
    assert "trajectory object" in str(check_cubic(lambda a, b, c: cubic(a, b, c)))
    assert "not a number" in str(check_cubic(lambda a, b, c: (a, 0, "x", 1)))
    assert check_cubic(None).status == "not answered"

    def zero_division(theta0, thetaf, tf):
        return theta0, 0, 3 * (thetaf - theta0) / (tf - tf), 0

    fb = check_cubic(zero_division)
    assert "ZeroDivisionError" in str(fb) and "(tf - tf)" in str(fb)

    def slow(theta0, thetaf, tf):
        while True:
            pass

    fb = check_cubic(slow, seconds=0.2)
    assert "did not return within 0.2 s" in str(fb)
    assert check_cubic(right_cubic).correct
    assert check_cubic(M._a3_sign).stepper().n_steps == 0


# ====================================================================== a grid the student can see
GRID8 = """S...#...
.##.#.#.
....#.#.
.#....#G"""


def test_a_visible_grid_problem_accepts_a_correct_astar_and_quotes_its_values_on_a_wrong_one():
    from lecturekit import GridMap
    from lecturekit.exercises import grid_problem

    visible = grid_problem(GridMap.from_text(GRID8, connectivity=8))
    assert (visible.start, visible.goal, visible.hidden, visible.grid) == ((0, 0), (3, 7), False, True)
    problems = [visible] + [p for p in search_problems("astar") if p.grid]
    fb = check_search(dijkstra_heap, "astar", problems=problems, exercise="your A* on grids")
    assert fb.correct, str(fb)
    assert "your map and 2 hidden variants" in str(fb)
    fb = check_search(wrong_greedy, "astar", problems=problems, exercise="your A* on grids")
    assert not fb.correct and fb.misconception == "f = h (greedy)"
    assert "your 4 x 8 map (8-connected" in str(fb) and "f = " in str(fb)  # its values: the map is seen


@pytest.mark.parametrize("grid, kwargs, message", [
    ("not a grid", {}, "needs a GridMap"),
    (None, {"start": (0, 4)}, "inside an obstacle"),
    (None, {"algorithm": "best"}, "algorithm must be one of"),
])
def test_grid_problem_refuses_bad_input_by_name(grid, kwargs, message):
    from lecturekit import GridMap
    from lecturekit.errors import InvalidInputError
    from lecturekit.exercises import grid_problem

    with pytest.raises(InvalidInputError, match=message):
        grid_problem(GridMap.from_text(GRID8) if grid is None else grid, **kwargs)


def test_an_infinite_value_ties_only_itself():
    """A g or a path cost of inf must never pass for a finite one (the relative tolerance was inf)."""
    from lecturekit.exercises.legality import tied

    assert tied(math.inf, math.inf) and not tied(math.inf, 5.0) and not tied(5.0, math.inf)
    assert not tied(-math.inf, math.inf) and not tied(math.nan, math.nan)
    assert tied(0.1 + 0.2, 0.3) and not tied(1.0, 1.0 + 1e-6)
