"""The names that changed in 0.2 still work for one release (README, "Names changed in 0.2"),
and each gives what the new name gives."""

import warnings

from lecturekit import GridMap, examples
from lecturekit.search import Algorithm, dijkstra, dijkstra_table


def test_result_space_and_its_old_name_are_the_same_object():
    r = dijkstra(examples.dijkstra_af().graph, "A", "F")
    assert r._space is r.space is not None


def test_the_table_renders_the_same_by_either_name():
    t = dijkstra_table(examples.dijkstra_af().graph, "A", goal="F")
    assert t._repr_html_(upto=2, highlight={"C"}) == t.to_html(upto=2, highlight={"C"})
    assert t.to_html(upto=2) != t.to_html()  # upto= is honoured, not ignored


def test_grid_neighbors_take_a_cell_and_the_old_name_agrees():
    g = GridMap.from_text("S..\n.#.\n..G", connectivity=8)
    assert g.neighbors((0, 0)) == g.neighbors_of((0, 0)) == [((0, 1), 1.0), ((1, 0), 1.0)]
    i = g.index((0, 0))
    assert [(g.node(j), c) for j, c in g.index_neighbors(i)] == g.neighbors((0, 0))


def test_the_old_modules_reexport_the_new_objects():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from lecturekit.plotting import search as old_plotting
        from lecturekit.search import dstar as old_dstar
        from lecturekit.widgets import search as old_widgets
    import lecturekit.plotting as plotting
    import lecturekit.search.replan as replan
    import lecturekit.widgets as widgets
    from lecturekit.search.replan.drive import drive

    assert old_dstar.DStarLite is replan.DStarLite and old_dstar.DStar is replan.DStar
    assert old_widgets.SearchStepper is widgets.SearchStepper and old_widgets.drive is drive
    assert old_plotting.draw_graph is plotting.draw_graph


def test_the_old_spelling_of_dstar_lite_is_read():
    assert Algorithm("dstarlite") is Algorithm.DSTAR_LITE == "dstar_lite"
