"""Every notebook in a real JupyterLab in a real browser: runs, renders its widgets, and steps.

nbval proves the Python runs; these tests prove what a student *sees*: no
error output, no "Error displaying widget" / "Loading widget…" / bare
``VBox(children=…)`` text, every widget area rendered, and clicking a stepper
changes the page to exactly what the algorithm's trace says.
"""

from __future__ import annotations

import json
import pathlib
import re
import statistics
import uuid

import pytest

from lecturekit import examples
from lecturekit._format import number
from lecturekit.search import astar, dijkstra_table

from .servers import REPORT

ROOT = pathlib.Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted(p.name for p in (ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
WIDGET_MIME = "application/vnd.jupyter.widget-view+json"
# a rendered widget: an output area whose child is a widget view (a failed one shows text instead)
WIDGET_VIEW = ".jp-OutputArea-output:has(> .jupyter-widgets)"
BAD_TEXT = ("Error displaying widget", "Loading widget", "model not found", "VBox(children=",
            "Traceback (most recent call last)")

CLICK_AND_WAIT_FOR_ROW = """async (root) => {
    const rows = () => root.querySelectorAll('.lk-dijkstra-table tr:has(td)').length;
    const before = rows();
    const t0 = performance.now();
    root.querySelector('.lk-next').click();
    await new Promise((done, fail) => {
        const check = () => {
            if (rows() > before) done();
            else if (performance.now() - t0 > 15000) fail(new Error("clicking next changed nothing in 15 s"));
            else requestAnimationFrame(check);
        };
        check();
    });
    return performance.now() - t0;
}"""

pytestmark = pytest.mark.skipif(not NOTEBOOKS, reason="no notebooks to open")


def widget_outputs_in(name: str) -> int:
    nb = json.loads((ROOT / "notebooks" / name).read_text(encoding="utf-8"))
    return sum(WIDGET_MIME in out.get("data", {}) for c in nb["cells"] if c["cell_type"] == "code"
               for out in c.get("outputs", []))


def lab_url(lab, name: str) -> str:
    """A fresh, empty workspace each time, so only this notebook's tab is open."""
    return f"{lab['base']}/lab/workspaces/t{uuid.uuid4().hex[:8]}/tree/{name}?reset&token={lab['token']}"


CONSOLE: dict = {}  # page -> console error messages


def open_and_run_all(page, url: str) -> None:
    if page not in CONSOLE:
        CONSOLE[page] = []
        page.on("console", lambda m: m.type == "error" and CONSOLE[page].append(m.text))
    page.goto(url)
    page.wait_for_selector(".jp-Notebook .jp-Cell", state="attached")
    # the indicator says idle before a kernel exists; wait for a real one (RECIPES.md)
    page.wait_for_function(
        """() => {
            const k = document.querySelector('.jp-KernelName, .jp-Toolbar-kernelName');
            const idle = document.querySelector('.jp-Notebook-ExecutionIndicator[data-status=idle]');
            return idle && (!k || !/No Kernel/.test(k.textContent));
        }""", timeout=90_000)
    page.get_by_role("menuitem", name="Run", exact=True).click()
    page.click(".lm-Menu-item[data-command='runmenu:run-all']")
    page.wait_for_function(
        """() => {
            const prompts = [...document.querySelectorAll('.jp-CodeCell .jp-InputPrompt')];
            const idle = document.querySelector('.jp-Notebook-ExecutionIndicator[data-status=idle]');
            return prompts.length > 0 && idle && prompts.every(p => /\\[\\d+\\]/.test(p.textContent));
        }""", timeout=180_000)


def assert_rendered_cleanly(page, name: str) -> None:
    text = page.inner_text(".jp-Notebook")
    for bad in BAD_TEXT:
        assert bad not in text, f"{name}: the page shows {bad!r}"
    errors = page.locator(".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr']")
    for i in range(errors.count()):
        assert "Error" not in errors.nth(i).inner_text(), f"{name}: {errors.nth(i).inner_text()[:300]}"
    # a widget (or a part of one) whose view failed shows only an icon, and says why in the console
    broken = page.locator(".jupyter-widgets-error-widget")
    assert broken.count() == 0, f"{name}: {broken.count()} widget views failed to render"
    errors = [m for m in CONSOLE.get(page, []) if "widget" in m.lower() or "not found in module" in m]
    assert not errors, f"{name}: widget errors in the browser console: {errors[:3]}"
    expected = widget_outputs_in(name)
    views = page.locator(WIDGET_VIEW)
    assert views.count() >= expected, f"{name}: {views.count()} widgets rendered, expected {expected}"
    for i in range(views.count()):
        box = views.nth(i).bounding_box()
        assert box is not None and box["height"] > 10, f"{name}: widget {i} rendered empty"


@pytest.fixture(scope="session")
def executed(browser, lab):
    """Open a notebook in Lab and run all cells, once per session; later tests reuse the page."""
    pages: dict = {}

    def get(name: str):
        if name not in pages:
            context = browser.new_context(viewport={"width": 1280, "height": 900})
            page = context.new_page()
            page.set_default_timeout(60_000)
            open_and_run_all(page, lab_url(lab, name))
            pages[name] = page
        return pages[name]

    yield get
    for page in pages.values():
        page.context.close()


def parse_sentence(text: str) -> tuple[int, int, str]:
    """'step 3 of 4: expand C (f=4); ...' -> (3, 4, 'expand C (f=4); ...')."""
    m = re.match(r"step (\d+) of (\d+): (.*)$", text, flags=re.S)
    assert m, f"not a step sentence: {text!r}"
    return int(m.group(1)), int(m.group(2)), m.group(3).strip()


def notebook(prefix: str) -> str:
    return next(n for n in NOTEBOOKS if n.startswith(prefix))


def replay_stepper(page, css: str):
    """The first stepper of this kind in replay mode: a notebook may show a predict-mode one
    (with candidate buttons to press) before it (tests/browser/test_predict.py drives those)."""
    return page.locator(css, has_not=page.locator(".lk-predict-candidate")).first


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_notebook_runs_and_renders_in_jupyterlab(executed, artifacts, name):
    page = executed(name)
    assert_rendered_cleanly(page, name)
    views = page.locator(WIDGET_VIEW)
    if views.count():
        views.first.scroll_into_view_if_needed()
    page.screenshot(path=str(artifacts / f"{pathlib.Path(name).stem}.png"))


def test_search_stepper_next_and_previous_show_the_trace(executed, artifacts):
    page = executed(notebook("03_"))
    trace = astar(examples.astar_sg().graph, "S", "G", trace=True).trace
    stepper = replay_stepper(page, ".lk-search-stepper")
    stepper.scroll_into_view_if_needed()
    sentence = stepper.locator(".lk-step-sentence")
    first = sentence.inner_text().strip()
    k, n, words = parse_sentence(first)
    assert n == trace.n_steps and words == trace.sentence(k)
    if k == trace.n_steps:
        stepper.locator(".lk-first").click()
        page.wait_for_function("([el, old]) => el.innerText.trim() !== old",
                               arg=[sentence.element_handle(), first])
        first = sentence.inner_text().strip()
        k, n, words = parse_sentence(first)
    stepper.locator(".lk-next").click()
    page.wait_for_function("([el, old]) => el.innerText.trim() !== old",
                           arg=[sentence.element_handle(), first])
    assert parse_sentence(sentence.inner_text().strip()) == (k + 1, n, trace.sentence(k + 1))
    # the OPEN table lists what the trace holds at that step, in heap order
    cells = stepper.locator(".lk-open-table tr td:first-child").all_inner_texts()
    assert [c.strip() for c in cells] == [e.node for e in trace.state_at(k + 1).open]
    stepper.locator(".lk-prev").click()
    page.wait_for_function("([el, old]) => el.innerText.trim() === old",
                           arg=[sentence.element_handle(), first])
    stepper.screenshot(path=str(artifacts / "search_stepper.png"))


def test_dijkstra_table_stepper_grows_row_by_row_and_is_fast(executed, artifacts):
    page = executed(notebook("02_"))
    table = dijkstra_table(examples.dijkstra_af().graph, "A", goal="F")
    stepper = replay_stepper(page, ".lk-dijkstra-stepper")
    stepper.scroll_into_view_if_needed()
    if stepper.locator(".lk-first").is_enabled():  # disabled when already at step 0
        stepper.locator(".lk-first").click()
    rows = stepper.locator(".lk-dijkstra-table tr:has(td)")  # data rows (the header has th only)
    latencies = []
    for _ in range(3):  # three passes through the table for a steadier median
        if stepper.locator(".lk-first").is_enabled():
            stepper.locator(".lk-first").click()
        page.wait_for_function("(el) => el.querySelectorAll('.lk-dijkstra-table tr:has(td)').length <= 1",
                               arg=stepper.element_handle())
        while rows.count() < len(table.rows):
            # click -> kernel -> DOM update, timed inside the page (no Playwright overhead)
            latencies.append(page.evaluate(CLICK_AND_WAIT_FOR_ROW, stepper.element_handle()))
            # the newest row shows exactly the values of that row of the library's table
            k = rows.count() - 1
            shown = [c.strip() for c in rows.nth(k).locator("td").all_inner_texts()]
            want = [number(table.rows[k].values[n]) for n in table.columns]
            assert shown[:len(want)] == want, (k, shown, want)
    median = statistics.median(latencies)
    REPORT.append(f"DijkstraTableStepper click-to-update latency in JupyterLab: median {median:.0f} ms "
                  f"over {len(latencies)} clicks (min {min(latencies):.0f}, max {max(latencies):.0f})")
    stepper.screenshot(path=str(artifacts / "dijkstra_table_stepper.png"))
    assert median < 1000  # a sanity bound only; the figure itself is printed above


def test_trajectory_slider_changes_the_plot(executed, artifacts):
    page = executed(notebook("07_"))
    explorer = page.locator(".lk-trajectory-explorer").first
    explorer.scroll_into_view_if_needed()
    img = explorer.locator("img").first
    before = img.get_attribute("src")
    handle = explorer.locator(".lk-tf .noUi-handle, .lk-tf .ui-slider-handle").first
    handle.focus()
    handle.press("ArrowRight")
    page.wait_for_function("([el, old]) => el.getAttribute('src') !== old",
                           arg=[img.element_handle(), before])
    explorer.screenshot(path=str(artifacts / "trajectory_explorer.png"))


def test_a_bad_value_shows_the_message_not_a_traceback(executed):
    page = executed(notebook("05_"))
    grid = replay_stepper(page, ".lk-grid-stepper")
    grid.scroll_into_view_if_needed()
    grid.locator(".lk-map-text textarea").fill("S.x\n..G")
    grid.locator(".lk-apply-map").click()
    error = grid.locator(".lk-error")
    error.filter(has_text="unknown map character 'x'").wait_for()
    assert "Traceback" not in page.inner_text(".jp-Notebook")
