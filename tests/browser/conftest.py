"""A real JupyterLab (and Voila) on 127.0.0.1, driven by Debian's Chromium through Playwright.

The servers run in a temporary copy of the notebooks (Lab autosaves; the
committed outputs must not be rewritten) with a random port and token, and
are stopped afterwards.  Without Chromium the tests skip and say how to
install it; Playwright never downloads a browser here.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import subprocess
import sys

import pytest

from .servers import (
    ARTIFACTS,
    CHROMIUM_ARGS,
    REPORT,
    ROOT,
    _chromium,
    _free_port,
    _stop,
    _wait_http,
    server_env,
)


@pytest.fixture(scope="session")
def chromium_path():
    path = _chromium()
    if path is None:
        pytest.skip("Chromium is not installed: run `apt-get install -y chromium` (Debian) "
                    "to run the browser tests")
    try:
        import playwright  # noqa: F401
    except ImportError:
        pytest.skip("playwright is not installed: pip install -r requirements-test.txt")
    return path


@pytest.fixture(scope="session")
def workdir(tmp_path_factory):
    """A temporary copy of the notebooks and a clean Jupyter settings folder."""
    root = tmp_path_factory.mktemp("lab")
    nbdir = root / "notebooks"
    shutil.copytree(ROOT / "notebooks", nbdir, ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
    settings = root / "settings" / "@jupyterlab" / "apputils-extension"
    settings.mkdir(parents=True)
    (settings / "notification.jupyterlab-settings").write_text(
        json.dumps({"checkForUpdates": False, "fetchNews": "false"}))
    # every cell in the DOM (no virtual scrolling), so the tests can see all outputs
    nb_settings = root / "settings" / "@jupyterlab" / "notebook-extension"
    nb_settings.mkdir(parents=True)
    (nb_settings / "tracker.jupyterlab-settings").write_text(json.dumps({"windowingMode": "none"}))
    return root


@pytest.fixture(scope="session")
def lab(chromium_path, workdir):
    """JupyterLab (which also serves the Notebook 7 interface) on a random port and token."""
    port, token = _free_port(), secrets.token_hex(16)
    log = workdir / "lab.log"
    cmd = [sys.executable, "-m", "jupyter", "lab", "--no-browser", "--ip=127.0.0.1",
           f"--port={port}", f"--IdentityProvider.token={token}",
           f"--ServerApp.root_dir={workdir / 'notebooks'}", "--ServerApp.open_browser=False",
           "--LabApp.news_url=", "--ServerApp.disable_check_xsrf=False"]
    if os.geteuid() == 0:
        cmd.append("--allow-root")
    with open(log, "w") as fh:
        proc = subprocess.Popen(cmd, stdout=fh, stderr=subprocess.STDOUT, env=server_env(workdir))
    base = f"http://127.0.0.1:{port}"
    try:
        _wait_http(f"{base}/api/status?token={token}", proc, log)
        yield {"base": base, "token": token, "root": workdir / "notebooks"}
    finally:
        _stop(proc)


@pytest.fixture(scope="session")
def browser(chromium_path):
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=chromium_path, args=CHROMIUM_ARGS, headless=True)
        yield b
        b.close()


@pytest.fixture
def page(browser):
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    pg = context.new_page()
    pg.set_default_timeout(60_000)
    yield pg
    context.close()


@pytest.fixture(scope="session")
def artifacts():
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    return ARTIFACTS


def pytest_terminal_summary(terminalreporter):
    """Show the measured latencies even when output is captured (the README's command)."""
    if REPORT:
        terminalreporter.section("browser timings")
        for line in REPORT:
            terminalreporter.write_line(line)
