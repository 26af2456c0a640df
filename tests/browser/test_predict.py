"""Predict mode in a real JupyterLab: click a wrong candidate, then the right one; Tab and Enter.

First in notebook 00 as a student opens it (its predict-mode stepper on A* S..G,
after the notebook's own two guesses), then on a small notebook the test writes
into the server's temporary root, which steps a whole trace by mouse and by
keyboard.  A wrong candidate shows its message and leaves the step; the right
one advances it; both within the latency target of the other browser tests.
The candidates are stock ipywidgets Buttons: Tab reaches them, Enter and Space
press them.
"""

from __future__ import annotations

import json
import statistics

import pytest

from lecturekit import examples
from lecturekit.search import astar, dijkstra
from lecturekit.search.predict import Predictor

from .servers import REPORT
from .test_lab import BAD_TEXT, lab_url, open_and_run_all

NAME = "predict_mode_test.ipynb"
CELLS = [
    "from lecturekit import examples\n"
    "from lecturekit.search import astar, dijkstra\n"
    "from lecturekit.widgets import SearchStepper",
    "SearchStepper(dijkstra(examples.dijkstra_af().graph, 'A', 'F', trace=True), mode='predict',\n"
    "              figsize=(3.6, 2.7), dpi=60).add_class('lk-test-mouse')",
    "SearchStepper(astar(examples.astar_sg().graph, 'S', 'G', trace=True), mode='predict',\n"
    "              figsize=(3.6, 2.7), dpi=60).add_class('lk-test-keys')",
    "SearchStepper(dijkstra(examples.dijkstra_af().graph, 'A', 'F', trace=True),\n"
    "              figsize=(3.6, 2.7), dpi=60).add_class('lk-test-replay')",
]

# the same stepper in replay mode: "next ▶" -> kernel -> DOM, the baseline a right guess compares with
NEXT_AND_WAIT = """async (root) => {
    const text = () => root.querySelector('.lk-step-sentence').innerText.trim();
    const before = text();
    const t0 = performance.now();
    root.querySelector('.lk-next').click();
    await new Promise((done, fail) => {
        const check = () => {
            if (text() !== before) done();
            else if (performance.now() - t0 > 15000) fail(new Error('next changed nothing in 15 s'));
            else requestAnimationFrame(check);
        };
        check();
    });
    return performance.now() - t0;
}"""

# click the candidate labelled `label`; wait until the step sentence (kind "step") and the
# candidate buttons (`expect`, the next question's) or the feedback (kind "feedback") have
# changed; the time from click to DOM update, measured in the page
CLICK_AND_WAIT = """async ([root, label, kind, expect]) => {
    const text = (sel) => (root.querySelector(sel) || {innerText: ''}).innerText.trim();
    const before = [text('.lk-step-sentence'), text('.lk-predict-feedback')];
    const button = [...root.querySelectorAll('.lk-predict-candidate')]
        .find(b => b.innerText.trim() === label);
    if (!button) throw new Error('no candidate button ' + label);
    const t0 = performance.now();
    button.click();
    await new Promise((done, fail) => {
        const check = () => {
            const now = [text('.lk-step-sentence'), text('.lk-predict-feedback')];
            const buttons = [...root.querySelectorAll('.lk-predict-candidate')]
                .filter(b => b.offsetParent !== null).map(b => b.innerText.trim()).join(' ');
            const changed = kind === 'step' ? now[0] !== before[0] && buttons === expect
                                            : now[1] !== before[1] && now[1] !== '';
            if (changed) done();
            else if (performance.now() - t0 > 15000) fail(new Error(label + ' changed nothing in 15 s'));
            else requestAnimationFrame(check);
        };
        check();
    });
    return performance.now() - t0;
}"""


def notebook_json() -> str:
    cell = lambda src: {"cell_type": "code", "execution_count": None, "metadata": {},  # noqa: E731
                        "outputs": [], "source": src}
    return json.dumps({"cells": [cell(c) for c in CELLS], "metadata": {
        "kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"}},
        "nbformat": 4, "nbformat_minor": 5})


@pytest.fixture(scope="module")
def predict_page(browser, lab):
    (lab["root"] / NAME).write_text(notebook_json(), encoding="utf-8")
    context = browser.new_context(viewport={"width": 1280, "height": 1000})
    page = context.new_page()
    page.set_default_timeout(60_000)
    open_and_run_all(page, lab_url(lab, NAME))
    page.wait_for_selector(".lk-test-mouse .lk-predict-candidate")
    yield page
    context.close()


def sentence_step(stepper) -> int:
    text = stepper.locator(".lk-step-sentence").inner_text().strip()
    assert text.startswith("step ") and " of " not in text.split(":")[0], text
    return int(text.split(":")[0].split()[1])


def test_predict_wrong_then_right_in_jupyterlab(predict_page, artifacts):
    page = predict_page
    text = page.inner_text(".jp-Notebook")
    for bad in BAD_TEXT:
        assert bad not in text
    stepper = page.locator(".lk-test-mouse").first
    stepper.scroll_into_view_if_needed()
    trace = dijkstra(examples.dijkstra_af().graph, "A", "F", trace=True).trace
    predictor = Predictor(trace)
    handle = stepper.element_handle()
    wrong_ms, right_ms = [], []
    for k in range(trace.n_steps):
        assert sentence_step(stepper) == k
        q = predictor.question(k)
        shown = [b.strip() for b in stepper.locator(".lk-predict-candidate").all_inner_texts()]
        assert shown == list(q.candidates)  # the buttons: OPEN in the order it was entered
        wrong = next((n for n in q.candidates if n not in q.legal), None)
        if wrong is not None:
            wrong_ms.append(page.evaluate(CLICK_AND_WAIT, [handle, wrong, "feedback", ""]))
            feedback = stepper.locator(".lk-predict-feedback .lk-feedback-wrong")
            assert q.judge(wrong).message in feedback.inner_text()
            assert sentence_step(stepper) == k  # the step stays
            assert stepper.locator(".lk-error").inner_text().strip() == ""
        after = predictor.question(k + 1)
        expect = " ".join(after.candidates) if after is not None else ""
        right_ms.append(page.evaluate(CLICK_AND_WAIT, [handle, q.answer, "step", expect]))
        assert sentence_step(stepper) == k + 1
        stepper.locator(".lk-predict-feedback .lk-feedback-right").wait_for()
    stepper.locator(".lk-predict-prompt").filter(has_text="Every expansion is predicted").wait_for()
    right = sum(1 for k in range(trace.n_steps)
                if all(n in predictor.question(k).legal for n in predictor.question(k).candidates))
    stepper.locator(".lk-predict-score").filter(
        has_text=f"{right} right first time of {trace.n_steps} asked").wait_for()
    stepper.screenshot(path=str(artifacts / "predict_stepper.png"))
    replay = page.locator(".lk-test-replay").first
    replay.scroll_into_view_if_needed()
    next_ms = [page.evaluate(NEXT_AND_WAIT, replay.element_handle()) for _ in range(trace.n_steps)]
    clicks = wrong_ms + right_ms
    REPORT.append(f"predict mode click-to-update latency in JupyterLab: median "
                  f"{statistics.median(clicks):.0f} ms over {len(clicks)} clicks (a wrong guess: "
                  f"median {statistics.median(wrong_ms):.0f} ms; a right one, which draws the next "
                  f"step: median {statistics.median(right_ms):.0f} ms, max {max(right_ms):.0f}); "
                  f"the same stepper's next ▶ in replay mode: median {statistics.median(next_ms):.0f} ms")
    assert statistics.median(clicks) < 1000  # the bound of the other browser tests


def test_predict_candidates_by_keyboard(predict_page):
    page = predict_page
    stepper = page.locator(".lk-test-keys").first
    stepper.scroll_into_view_if_needed()
    trace = astar(examples.astar_sg().graph, "S", "G", trace=True).trace
    predictor = Predictor(trace)
    for k, key in zip(range(trace.n_steps), ("Enter", " ", "Enter", " ")):
        assert sentence_step(stepper) == k
        answer = predictor.question(k).answer
        stepper.locator(".lk-inspect input").focus()  # the field just before the candidates
        for _ in range(12):  # Tab until the right candidate has the focus
            page.keyboard.press("Tab")
            focused = page.evaluate(
                "(root) => { const a = document.activeElement;"
                " return root.contains(a) && a.classList.contains('lk-predict-candidate')"
                " ? a.innerText.trim() : null; }", stepper.element_handle())
            if focused == answer:
                break
        else:
            pytest.fail(f"Tab never reached the candidate {answer} at step {k}")
        page.keyboard.press(key)
        page.wait_for_function(
            "([root, k]) => root.querySelector('.lk-step-sentence').innerText.trim()"
            ".startsWith('step ' + k + ':')", arg=[stepper.element_handle(), k + 1])
    stepper.locator(".lk-predict-score").filter(has_text="4 right first time of 4 asked").wait_for()


def test_predict_in_notebook_00_as_shipped(browser, lab):
    """Notebook 00's predict-mode stepper: a wrong candidate (message, same step), then the right one."""
    context = browser.new_context(viewport={"width": 1280, "height": 1000})
    page = context.new_page()
    page.set_default_timeout(60_000)
    try:
        open_and_run_all(page, lab_url(lab, "00_start_here.ipynb"))
        page.wait_for_selector(".lk-search-stepper .lk-predict-candidate")
        stepper = page.locator(".lk-search-stepper", has=page.locator(".lk-predict-candidate")).first
        stepper.scroll_into_view_if_needed()
        sg = examples.astar_sg()
        predictor = Predictor(astar(sg.graph, sg.start, sg.goal, trace=True).trace)
        k = sentence_step(stepper)
        assert k == 1  # the notebook's own cells guessed S (right) and G (wrong) already
        handle = stepper.element_handle()
        q = predictor.question(k)  # its only wrong candidate is G, whose message is on screen: go on
        after = predictor.question(k + 1)
        page.evaluate(CLICK_AND_WAIT, [handle, q.answer, "step", " ".join(after.candidates)])
        k += 1
        assert sentence_step(stepper) == k
        q = predictor.question(k)
        wrong = next(n for n in q.candidates if n not in q.legal)
        ms = [page.evaluate(CLICK_AND_WAIT, [handle, wrong, "feedback", ""])]
        assert q.judge(wrong).message in stepper.locator(".lk-predict-feedback").inner_text()
        assert sentence_step(stepper) == k
        after = predictor.question(k + 1)
        ms.append(page.evaluate(CLICK_AND_WAIT, [handle, q.answer, "step",
                                                 " ".join(after.candidates) if after else ""]))
        assert sentence_step(stepper) == k + 1
        stepper.locator(".lk-predict-feedback .lk-feedback-right").wait_for()
        REPORT.append(f"predict mode in notebook 00: wrong {ms[0]:.0f} ms, right {ms[1]:.0f} ms")
        assert max(ms) < 1000
    finally:
        context.close()
