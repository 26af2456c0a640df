"""The same smoke check in the Notebook 7 interface and in Voila (the instructor's dashboard view)."""

from __future__ import annotations

import pathlib
import subprocess
import sys

import pytest

from .servers import _free_port, _stop, _wait_http, server_env
from .test_lab import NOTEBOOKS, assert_rendered_cleanly, open_and_run_all

STEPPER_NB = next((n for n in NOTEBOOKS if n.startswith("02_")), None)
pytestmark = pytest.mark.skipif(STEPPER_NB is None, reason="notebook 02 is missing")


def _click_next_changes_the_table(page, root_selector: str) -> None:
    stepper = page.locator(f"{root_selector} .lk-dijkstra-stepper",  # the replay one, not predict mode's
                           has_not=page.locator(".lk-predict-candidate")).first
    stepper.wait_for()
    if stepper.locator(".lk-first").is_enabled():  # disabled when already at step 0
        stepper.locator(".lk-first").click()
    page.wait_for_function("(el) => el.querySelectorAll('.lk-dijkstra-table tr').length <= 2",
                           arg=stepper.element_handle())
    before = stepper.locator(".lk-dijkstra-table tr").count()
    stepper.locator(".lk-next").click()
    page.wait_for_function("([el, n]) => el.querySelectorAll('.lk-dijkstra-table tr').length > n",
                           arg=[stepper.element_handle(), before])


def test_notebook7_interface(page, lab, artifacts):
    open_and_run_all(page, f"{lab['base']}/notebooks/{STEPPER_NB}?token={lab['token']}")
    assert_rendered_cleanly(page, STEPPER_NB)
    _click_next_changes_the_table(page, ".jp-Notebook")
    page.screenshot(path=str(artifacts / "notebook7.png"))


@pytest.fixture
def voila(chromium_path, workdir):
    try:
        import voila  # noqa: F401
    except ImportError:
        pytest.skip("voila is not installed: pip install -r requirements-test.txt")
    port = _free_port()
    log = workdir / "voila.log"
    nb = workdir / "notebooks" / STEPPER_NB
    cmd = [sys.executable, "-m", "voila", str(nb), "--no-browser", f"--port={port}",
           "--Voila.ip=127.0.0.1", "--VoilaConfiguration.show_tracebacks=False"]
    with open(log, "w") as fh:
        proc = subprocess.Popen(cmd, stdout=fh, stderr=subprocess.STDOUT, env=server_env(workdir),
                                cwd=str(workdir / "notebooks"))
    base = f"http://127.0.0.1:{port}"
    try:
        _wait_http(f"{base}/", proc, log, timeout=90)
        yield base
    finally:
        _stop(proc)


def test_voila_dashboard(page, voila, artifacts):
    page.goto(voila)
    page.wait_for_selector(".lk-dijkstra-stepper", timeout=120_000)
    text = page.inner_text("body")
    for bad in ("Error displaying widget", "Traceback", "VBox(children="):
        assert bad not in text
    _click_next_changes_the_table(page, "body")
    page.screenshot(path=str(artifacts / f"voila_{pathlib.Path(STEPPER_NB).stem}.png"))
