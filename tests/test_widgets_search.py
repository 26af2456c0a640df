"""The search widgets, driven from Python: what they show at each step is the trace's.

Every assertion compares the widget with the algorithm's own record
(``result.trace``), never with a second implementation.
"""

import html
import math

import pytest
from widget_helpers import SMALL

from lecturekit import Graph, GridMap, examples
from lecturekit.errors import BlockedCellError, InvalidInputError
from lecturekit.plotting.style import statuses_for
from lecturekit.search import astar, bfs, dfs, dijkstra, dijkstra_table, wavefront
from lecturekit.widgets import (
    DijkstraTableStepper,
    GridStepper,
    ReplanStepper,
    SearchStepper,
    StepControls,
)
from lecturekit.widgets.search_stepper import open_rows


def classes(w):
    return set(w._dom_classes)


def expected_status(trace, k, result):
    st = trace.state_at(k)
    path = result.path if st.done and result.found else []
    return statuses_for(result._space.nodes, st, path)


def reopen_graph():
    """Admissible but inconsistent h: A is expanded, then reopened through B."""
    return Graph.from_edges([("S", "A", 5), ("S", "B", 3), ("A", "B", 1), ("A", "G", 1),
                             ("B", "G", 2)], heuristic={"S": 3, "A": 0, "B": 2, "G": 0})


# ============================================================================ StepControls
def test_controls_buttons_slider_play_and_speed():
    seen = []
    c = StepControls(4, seen.append, jumps={"next x": "x"}, find_next=lambda k, kinds: None)
    assert c.prev_button.disabled and c.first_button.disabled and not c.next_button.disabled
    c.next_button.click()
    c.last_button.click()
    assert c.step == 4 and c.next_button.disabled and c.last_button.disabled
    c.first_button.click()
    c.slider.value = 2
    c.play.value = 3  # the play widget drives the slider
    assert c.step == 3 and seen == [1, 4, 0, 2, 3]
    c.speed.value = 300
    assert c.play.interval == 300
    c.jump_buttons["next x"].click()
    assert c.step == 3 and "no further x after step 3" in c.notice.value
    for b, css in ((c.first_button, "lk-first"), (c.prev_button, "lk-prev"),
                   (c.next_button, "lk-next"), (c.last_button, "lk-last"),
                   (c.error, "lk-error")):
        assert css in classes(b)
    labels = [c.first_button.description, c.prev_button.description,
              c.next_button.description, c.last_button.description]
    assert labels == ["⇤ first", "◀ prev", "next ▶", "last ⇥"]


def test_controls_errors_show_a_message_and_clear():
    c = StepControls(2, lambda k: None)
    c.go(5)
    assert c.error_message == "step 5 is out of range: steps run from 0 to 2"
    assert "Traceback" not in c.error.value and "out of range" in c.error.value
    c.go("two")
    assert "not a whole number" in c.error_message
    c.next()
    assert c.step == 1 and c.error_message == "" and c.error.value == ""


# ============================================================================ SearchStepper
@pytest.mark.parametrize("make", [
    lambda: dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True),
    lambda: astar(examples.astar_sg().graph, "S", "G", trace=True),
    lambda: astar(examples.astar_an().graph, "A", "N", trace=True),
    lambda: bfs(examples.astar_an().graph, "A", "N", trace=True),
    lambda: dfs(examples.dijkstra_af().graph, "A", "F", trace=True),
    lambda: astar(reopen_graph(), "S", "G", trace=True),
], ids=["dijkstra_AF", "astar_SG", "astar_AN", "bfs_AN", "dfs_AF", "astar_reopen"])
def test_search_stepper_shows_the_trace_at_every_step(make):
    r = make()
    t = r.trace
    w = SearchStepper(r)
    informed = r.algorithm in ("dijkstra", "astar")
    assert w.n_steps == t.n_steps
    for k in range(t.n_steps + 1):
        if k:
            w.next_button.click()
        assert w.step == k
        st = t.state_at(k)
        assert w.sentence == t.sentence(k)
        assert html.escape(t.sentence(k)) in w.sentence_html.value
        assert w.open_rows == open_rows(st, informed)
        # the table lists the open nodes in pop order
        shown = [part.split('"')[0] for part in w.open_html.value.split('data-node="')[1:]]
        assert shown == [str(e.node) for e in st.open]
        assert w.closed == st.closed
        assert w.status == expected_status(t, k, r)
        if st.current is not None and not st.done:
            assert w.node_status(st.current) == "current"
        assert w.image.value[:4] == b"\x89PNG"
    # at the end the path is drawn
    assert all(w.node_status(n) == "path" for n in r.path)


def test_search_stepper_lecture_facts():
    # Dijkstra A..F: E is expanded before F at 5 (tie), F is first updated at step 4
    w = SearchStepper(dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True))
    w.go(4)
    assert w.open_rows[:2] == [("E", "5", "0", "5", "C"), ("F", "5", "0", "5", "D")]
    w.go(0)
    w.controls.jump("next update")
    assert w.step == 4 and "F: g 7 → 5 via D" in w.sentence
    # A* A..N: at f = 12, g = 10, J comes before M
    r = astar(examples.astar_an().graph, "A", "N", trace=True)
    w = SearchStepper(r)
    w.go(3)
    assert [row[0] for row in w.open_rows[:2]] == ["J", "M"]
    assert w.open_rows[0][1:4] == ("10", "2", "12")
    w.last()
    assert w.closed == r.expanded


def test_search_stepper_reopen_jump_and_notice():
    r = astar(reopen_graph(), "S", "G", trace=True)
    w = SearchStepper(r)
    w.jump_to = w.controls.jump_buttons["next reopen"]
    w.jump_to.click()
    assert w.step == r.trace.find_next(0, "reopen") == 3
    assert "reopened" in w.sentence and "reopened so far: A" in w.closed_html.value
    w.jump_to.click()
    assert w.step == 3 and "no further reopen after step 3" in w.controls.notice.value
    # without any reopen: a notice, not an error
    w2 = SearchStepper(dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True))
    w2.controls.jump_buttons["next reopen"].click()
    assert w2.step == 0 and w2.error_message == "" and "no further reopen" in w2.controls.notice.value


def test_search_stepper_round_trip_is_the_first_view():
    r = astar(examples.astar_an().graph, "A", "N", trace=True)
    w = SearchStepper(r)
    first = w.view()
    for _ in range(w.n_steps):
        w.next()
    assert w.step == w.n_steps and w.view() != first
    for _ in range(w.n_steps):
        w.prev_button.click()
    assert w.view() == first
    w.last()
    w.first_button.click()
    assert w.view() == first
    # not only the cached frame: redrawing step 0 after the last step gives the same bytes
    w.last()
    w.figure.clear()
    w.first()
    assert w.view() == first
    # and it is what a fresh widget shows
    assert SearchStepper(r).view() == first


def test_search_stepper_bad_values_show_messages():
    r = dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True)
    w = SearchStepper(r)
    w.inspect_text.value = "Q"
    assert w.error_message.startswith("node 'Q' is not a node of this graph")
    assert "lk-error" in classes(w.controls.error) and "Q" in w.controls.error.value
    w.next()  # still works; the message goes
    assert w.step == 1 and w.error_message == ""
    w.inspect_text.value = "D"
    assert "not reached yet" in w.inspect_html.value
    w.go(3)
    assert "g = 4 via C" in w.inspect_html.value and "expanded at step 4" in w.inspect_html.value
    w.go(42)
    assert w.step == 3 and "out of range" in w.error_message
    with pytest.raises(InvalidInputError, match="trace=True"):
        SearchStepper(dijkstra(examples.dijkstra_af().graph, "A", "F"))
    with pytest.raises(KeyError):
        w.node_status("nowhere")


def test_search_stepper_css_classes_and_static_view():
    w = SearchStepper(astar(examples.astar_sg().graph, "S", "G", trace=True), step=2)
    assert "lk-search-stepper" in classes(w)
    for part, css in ((w.sentence_html, "lk-step-sentence"), (w.open_html, "lk-open-table"),
                      (w.closed_html, "lk-closed-list"), (w.image, "lk-search-figure")):
        assert css in classes(part)
    # the saved state shows something meaningful: the picture and tables are filled in
    assert w.step == 2 and len(w.image.value) > 1000
    assert "step 2 of" in w.sentence_html.value and "<table" in w.open_html.value


def test_search_stepper_on_a_grid():
    grid = GridMap.from_text(SMALL)
    r = astar(grid, grid.start, grid.goal, trace=True)
    w = SearchStepper(r)
    w.go(3)
    st = r.trace.state_at(3)
    assert w.node_status(st.current) == "current" and w.node_status((0, 5)) == "wall"
    w.inspect_text.value = "(0, 1)"
    assert "(0,1)" in w.inspect_html.value
    w.last()
    assert all(w.node_status(c) == "path" for c in r.path)


# ============================================================================ DijkstraTableStepper
def test_dijkstra_table_stepper_rows_then_backtrack():
    table = dijkstra_table(examples.dijkstra_af().graph, "A", goal="F")
    w = DijkstraTableStepper(table)
    R = len(table.rows)
    assert "lk-dijkstra-stepper" in classes(w) and "lk-dijkstra-table" in classes(w.table_html)
    assert w.n_steps == R + len(table.backtrack) == 10
    for k in range(R + 1):
        w.go(k)
        assert w.table_html.value == table._repr_html_(upto=k)
        if k:
            assert w.sentence.startswith(f"row {table.rows[k - 1].expanded}: ")
            assert table.result.trace.sentence(k) in w.sentence
    w.go(4)
    assert "tie with F: E entered OPEN first" in w.sentence
    expected = ["F's 5 was written in row D → D", "D's 4 was written in row C → C",
                "C's 1 was written in row A → A", "A is the start: the path is A-C-D-F, length 5"]
    cells = [(3, "F"), (1, "D"), (0, "C"), (0, "A")]
    w.go(R)
    for j, words in enumerate(expected, start=1):
        w.next_button.click()
        assert w.step == R + j and w.sentence == words
        assert w.highlight == set(cells[:j])
        assert w.table_html.value == table._repr_html_(highlight=set(cells[:j]))
        assert w.table_html.value.count("backtrack") == j
    # the drawing follows: at the end the path is read off
    assert [n for n in "ABCDEF" if w.node_status(n) == "path"] == ["A", "C", "D", "F"]


def test_dijkstra_table_stepper_round_trip_jump_and_unreachable():
    table = dijkstra_table(examples.dijkstra_af().graph, "A", goal="F")
    w = DijkstraTableStepper(table)
    first = w.view()
    w.last()
    w.first()
    assert w.view() == first
    w.controls.jump("back-track ⤴")
    assert w.step == len(table.rows) + 1
    g = Graph.from_edges([("A", "B", 1)], nodes=["A", "B", "Z"])
    w = DijkstraTableStepper(dijkstra_table(g, "A", goal="Z"))
    w.last()
    assert w.sentence == "Z's column stays ∞: it cannot be reached from A"
    with pytest.raises(InvalidInputError, match="DijkstraTable"):
        DijkstraTableStepper(dijkstra(g, "A", trace=True))


# ============================================================================ GridStepper
def test_grid_stepper_steps_through_astar_and_compares_with_dijkstra():
    grid = GridMap.from_text(SMALL)
    w = GridStepper(grid, compare="dijkstra")
    ra = astar(grid, grid.start, grid.goal, trace=True)
    rd = dijkstra(grid, grid.start, grid.goal, trace=True)
    assert [r.algorithm for r in w.results] == ["astar", "dijkstra"]
    assert w.n_steps == max(ra.trace.n_steps, rd.trace.n_steps) == rd.trace.n_steps
    for k in (0, 1, 5, ra.trace.n_steps, rd.trace.n_steps):
        w.go(k)
        for i, r in enumerate((ra, rd)):
            kk = min(k, r.trace.n_steps)
            assert w.sentence_at(i) == r.trace.sentence(kk)
            st = r.trace.state_at(kk)
            for cell in st.closed[:-1]:
                expect = "path" if st.done and cell in r.path else "closed"
                assert w.node_status(cell, i) == expect
            for e in st.open:
                assert w.node_status(e.node, i) == ("path" if st.done and e.node in r.path
                                                    else "open")
            c = w.counters_at(i)
            assert c["expanded"] == kk and c["expanded_total"] == r.expansions
    # both done: the counters give the results
    assert w.counters_at(0)["path_moves"] == len(ra.path) - 1
    assert w.counters_at(1)["cost"] == rd.cost == ra.cost
    assert "(finished at step" in w.panels[0].sentence_html.value
    assert "lk-counters" in classes(w.panels[0].counters_html)
    assert f"expanded <b>{ra.expansions}</b>" in w.panels[0].counters_html.value


def test_grid_stepper_dropdowns_rerun_and_warn():
    grid = GridMap.from_text(SMALL)
    w = GridStepper(grid, algorithm="bfs")
    w.go(3)
    assert w.heuristic_dropdown.disabled and w.warning == ""
    w.algorithm_dropdown.value = "astar"
    assert w.result.algorithm == "astar" and w.step == 0
    w.connectivity_toggle.value = 8
    assert w.grid.connectivity == 8 and w.heuristic == "manhattan"
    assert w.warning == w.grid.heuristic_warning("manhattan")
    assert "not admissible" in w.warning_html.value
    assert "lk-heuristic-warning" in classes(w.warning_html)
    w.heuristic_dropdown.value = "octile"
    assert w.warning == "" and w.warning_html.value == ""
    g8 = grid.with_connectivity(8)
    assert w.result.expanded == astar(g8, grid.start, grid.goal, heuristic="octile").expanded
    w.compare_dropdown.value = "bfs"
    assert len(w.results) == 2 and w.panels[1].box.layout.display is None
    w.compare_dropdown.value = None
    assert len(w.results) == 1 and w.panels[1].box.layout.display == "none"


def test_grid_stepper_wavefront_numbers():
    grid = GridMap.from_text(SMALL)
    w = GridStepper(grid, algorithm="wavefront")
    r = wavefront(grid, grid.start, grid.goal)
    w.last()
    texts = w.panels[0].artists.numbers
    for (row, col), t in texts.items():
        v = r.numbers[row, col]
        assert t.get_text() == ("" if v == 0 else str(v))
    assert w.counters["path_moves"] == len(r.path) - 1
    assert all(w.node_status(c) == "path" for c in r.path)
    # the wave's last BFS step empties OPEN: that is the numbering done, not "unreachable"
    assert w.sentence.endswith("the wave has numbered every cell it can reach")
    assert "cannot be reached" not in w.panels[0].sentence_html.value
    w.go(4)
    st = w.state()
    shown = {cell: t.get_text() for cell, t in texts.items() if t.get_text()}
    assert shown == {cell: str(d + 2) for cell, d in st.depth.items()} | {
        (int(r_), int(c_)): "1" for r_, c_ in zip(*grid.occupancy.nonzero())}


def test_grid_stepper_edits_and_bad_values():
    grid = GridMap.from_text(SMALL)
    w = GridStepper(grid, algorithm="astar")
    before = w.result.path
    # a bad map: the library's message, and the old map stays
    bad = "S..\n.#.\n..X"
    with pytest.raises(InvalidInputError) as exc:
        GridMap.from_text(bad)
    w.map_text.value = bad
    w.apply_button.click()
    assert w.error_message == str(exc.value) and "Traceback" not in w.controls.error.value
    assert w.result.path == before
    w.next()
    assert w.step == 1 and w.error_message == ""
    w.apply_map("S..\n...")
    assert w.error_message == "the map has no G; mark the start cell S and the goal cell G"
    # goal into a wall
    w.row_input.value, w.col_input.value = 0, 5
    w.goal_button.click()
    with pytest.raises(BlockedCellError) as exc:
        GridMap(grid.occupancy, start=(0, 0), goal=(0, 5))
    assert w.error_message == str(exc.value)
    assert w.goal == grid.goal
    # off the grid
    w.set_start((9, 9))
    assert "is not a cell of this 5x8 grid" in w.error_message
    # a wall on the start
    w.toggle_wall(w.start)
    assert w.error_message.startswith("cell (0, 0) is the start")
    # good edits work after all of that
    w.row_input.value, w.col_input.value = 0, 1
    w.toggle_button.click()
    assert w.error_message == "" and w.grid.occupancy[0, 1]
    assert w.result.path == astar(w.grid, w.start, w.goal).path != before
    assert w.map_text.value.splitlines()[0] == "S#...#.."
    w.row_input.value, w.col_input.value = 4, 0
    w.goal_button.click()
    assert w.goal == (4, 0) and w.result.path[-1] == (4, 0)
    w.apply_map("S.#\n..G")
    assert w.grid.shape == (2, 3) and w.result.cost == 3 and w.step == 0
    w.last()
    assert w.node_status((1, 2)) == "path"


def test_grid_stepper_round_trip_is_the_first_view():
    w = GridStepper(GridMap.from_text(SMALL), algorithm="dijkstra", compare="astar")
    first = w.view()
    for _ in range(w.n_steps):
        w.next()
    for _ in range(w.n_steps):
        w.prev()
    assert w.view() == first
    w.last()
    for p in w.panels:
        p.figure.clear()
    w.first()
    assert w.view() == first
    assert "lk-grid-stepper" in classes(w)
    with pytest.raises(InvalidInputError, match="unknown algorithm"):
        GridStepper(SMALL, algorithm="greedy")
    with pytest.raises(InvalidInputError, match="needs a start and a goal"):
        GridStepper(GridMap.from_text("...\n.#."))


# ============================================================================ ReplanStepper
@pytest.mark.parametrize("planner", ["dstar", "dstarlite"])
def test_replan_stepper_replays_the_planner(planner):
    sc = examples.dstar_grid()
    w = ReplanStepper(sc, planner)
    t = w.trace
    assert "lk-replan-stepper" in classes(w) and w.n_steps == t.n_steps
    # the wall is not known at the start, and known once sensed
    assert w.node_status((1, 4)) == "unknown"
    for k in range(0, t.n_steps + 1, 3):
        w.go(k)
        assert w.sentence == t.sentence(k)
        st = t.state_at(k)
        assert w.state.robot == st.robot and w.state.path == st.path
        assert w.counters["robot"] == st.robot
    sensed = w.calls[1]
    assert sensed["changed"] and sensed["sensed"] == [(0, 4), (1, 4), (2, 4)]
    # the counter compares with a fresh A* from the robot on the changed map
    assert sensed["fresh_astar"] == astar(sc.true_grid(), sensed["robot"], sc.goal).expansions
    end_of_call_1 = t.replan_steps[2] - 1
    w.go(end_of_call_1)
    c = w.counters
    assert c["call"] == 1 and c["done"] and c["call_expansions"] == sensed["expansions"]
    assert f"<b>{sensed['expansions']}</b>" in w.counters_html.value
    assert w.node_status((1, 4)) == "wall"
    assert all(w.node_status(cell) in ("path", "robot") for cell in w.state.path)
    w.last()
    assert w.state.robot == sc.goal and w.trail[-1] == sc.goal and w.trail[0] == sc.start


def test_replan_stepper_dstar_raise_and_values():
    w = ReplanStepper(examples.dstar_grid(), "dstar")
    w.controls.jump("next RAISE")
    assert w.step == w.trace.find_next(0, "raise")
    assert "RAISE" in w.sentence and "RAISE" in w.open_html.value
    png = w.image.value
    w.values_checkbox.value = True
    assert w.image.value != png
    assert w.values_checkbox.description == "show h and k per cell"
    w.values_checkbox.value = False
    assert w.image.value == png
    w.planner_dropdown.value = "dstar_lite"
    assert w.trace.algorithm == "dstar_lite" and w.step == 0
    assert w.values_checkbox.description == "show g and rhs per cell"
    assert "next RAISE" not in w.controls.jump_buttons


def test_replan_stepper_round_trip_and_bad_values():
    w = ReplanStepper(examples.dstar_grid(), "dstarlite")
    first = w.view()
    w.last()
    w.figure.clear()
    w.first()
    assert w.view() == first
    w.set_planner("astar")
    assert "unknown planner 'astar'" in w.error_message
    w.next()
    assert w.step == 1 and w.error_message == ""
    with pytest.raises(InvalidInputError, match="unknown planner"):
        ReplanStepper(examples.dstar_grid(), "greedy")
    with pytest.raises(InvalidInputError, match="scenario"):
        ReplanStepper(GridMap.from_text("S.G"))
    with pytest.raises(KeyError):
        w.node_status((9, 9))


def test_replan_counts_beat_astar_from_scratch_after_the_change():
    w = ReplanStepper(examples.dstar_grid(), "dstarlite")
    call = w.calls[1]
    assert call["expansions"] < call["fresh_astar"]
    assert all(c["expansions"] == 0 for c in w.calls[2:])  # nothing changed: no work
    assert math.isfinite(w.calls[-1]["cost"])
