"""Check that this kernel can run the course's notebooks and show their widgets.

:func:`check_environment` looks at the packages the notebooks need (their
versions come from :mod:`importlib.metadata`, so nothing heavy is imported),
at the matplotlib backend, and at the widget front-end: the
``jupyterlab_widgets`` package that JupyterLab 4 and Notebook 7 load (and
``widgetsnbextension`` for the classic notebook), whose major version must
match ``ipywidgets`` (ipywidgets 8 ↔ jupyterlab_widgets 3). Each problem comes
with its fix. A notebook shows the report as a table; ``str(report)`` is the
same as text.

**The server, not only the kernel.** The widget front-end is loaded by the
Jupyter *server* (JupyterLab or Notebook 7), which may run from another
environment than the kernel's (a hub's image, a kernel registered from a
course venv). The server that starts a kernel tells it its process id
(``JPY_PARENT_PID``); on Linux its interpreter is then read from
``/proc/<pid>/cmdline`` and asked for its own package versions, so the
front-end is checked where it is loaded. Where that cannot be found (another
operating system, a kernel started by hand), the report says so and checks
the kernel's packages instead.

The versions differ between machines, so a notebook cell showing the report
is marked ``NBVAL_IGNORE_OUTPUT``; :attr:`EnvironmentReport.summary` is the
deterministic part.
"""

from __future__ import annotations

import html
import importlib.metadata as metadata
import json
import os
import re
import subprocess
import sys
from collections.abc import Callable
from typing import NamedTuple

__all__ = ["check_environment", "EnvironmentReport", "CheckItem", "ServerEnvironment", "server_environment",
           "FIX_INSTALL", "FIX_RESTART"]

#: How to install what is missing (from the repository root).
FIX_INSTALL = "run `pip install -r environment.txt` from the repository root"
#: What to do after installing into a running kernel.
FIX_RESTART = "then restart the kernel (Kernel → Restart Kernel) and reload the browser page"

_MINIMUM = {  # the floors of environment.txt / pyproject.toml
    "lecturekit": (0, 1),
    "ipywidgets": (8, 1),
    "jupyterlab": (4, 2),
    "ipykernel": (6, 29),
    "matplotlib": (3, 8),
    "numpy": (1, 26),
    "networkx": (3, 2),
}
_PYTHON_MINIMUM = (3, 10)


class CheckItem(NamedTuple):
    """One line of the report: what was checked, what was found, whether it is fine, the fix."""

    name: str
    found: str
    ok: bool
    fix: str = ""
    required: bool = True


def _version_tuple(version: str) -> tuple[int, ...]:
    """``"8.1.9"`` → ``(8, 1, 9)``; stops at the first part that is not a number."""
    numbers = []
    for part in version.split("."):
        digits = re.match(r"\d+", part)
        if not digits:
            break
        numbers.append(int(digits.group()))
        if digits.group() != part:
            break
    return tuple(numbers)


def _installed(distribution: str) -> str | None:
    try:
        return metadata.version(distribution)
    except metadata.PackageNotFoundError:
        return None


def _readable(version_of: Callable) -> Callable[[str], str | None]:
    """``version_of`` made safe: a version that is not a string, or an error, reads as 'unreadable'."""
    def read(name: str) -> str | None:
        try:
            version = version_of(name)
        except Exception as exc:
            return f"unreadable ({type(exc).__name__})"
        if version is None or isinstance(version, str):
            return version
        return f"unreadable ({type(version).__name__})"

    return read


def _package(name: str, required: bool = True,
             version_of: Callable[[str], str | None] = _installed) -> CheckItem:
    version = version_of(name)
    floor = _MINIMUM.get(name)
    wanted = f"{name} >= {'.'.join(map(str, floor))}" if floor else name
    if version is None:
        if required:
            return CheckItem(name, "not installed", False, f"{wanted} is needed: {FIX_INSTALL}, "
                             f"{FIX_RESTART}")
        return CheckItem(name, "not installed", True, "optional here", required=False)
    if floor and _version_tuple(version) < floor:
        # too old counts even for an optional package: it is there, so it gets used
        return CheckItem(name, version, False, f"{wanted} is needed: {FIX_INSTALL}, {FIX_RESTART}")
    return CheckItem(name, version, True, "", required)


def _backend() -> CheckItem:
    """The matplotlib backend, read without choosing one (no pyplot import)."""
    import matplotlib

    getter = getattr(matplotlib.rcParams, "_get_backend_or_none", None)  # matplotlib >= 3.7
    if getter is not None:
        backend = getter()
    else:  # pragma: no cover - older matplotlib
        from matplotlib import rcsetup

        backend = dict.__getitem__(matplotlib.rcParams, "backend")
        if backend is getattr(rcsetup, "_auto_backend_sentinel", None):
            backend = None
    if backend is None:
        found = "not chosen yet (pyplot picks one when first used)"
    else:
        found = backend
    return CheckItem("matplotlib backend", found, True, "", required=False)


#: The packages whose versions are asked of the server's interpreter.
SERVER_PACKAGES = ("jupyterlab", "notebook", "jupyter_server", "ipywidgets", "jupyterlab_widgets",
                   "widgetsnbextension")

_ASK = ("import importlib.metadata as m, json, sys\n"
        "def v(n):\n"
        "    try:\n"
        "        return m.version(n)\n"
        "    except m.PackageNotFoundError:\n"
        "        return None\n"
        "print(json.dumps({'prefix': sys.prefix, 'versions': {n: v(n) for n in sys.argv[1:]}}))")


class ServerEnvironment(NamedTuple):
    """Where the Jupyter server that started this kernel runs, and its front-end packages."""

    prefix: str  # its sys.prefix
    versions: dict  # package -> version (None: not installed there)

    def version_of(self, name: str) -> str | None:
        return self.versions.get(name)


def server_environment(pid: int | None = None, timeout: float = 15.0) -> ServerEnvironment | None:
    """The environment of the process ``pid`` (default: the Jupyter server that started this
    kernel, ``JPY_PARENT_PID``), asked of its own interpreter; None where it cannot be found
    (no such variable, not Linux, not a Python process, or it does not answer in time)."""
    if pid is None:
        pid = os.environ.get("JPY_PARENT_PID", "")
        if not str(pid).isdigit():
            return None
    try:
        argv = open(f"/proc/{int(pid)}/cmdline", "rb").read().split(b"\0")
    except (OSError, ValueError):
        return None
    python = os.fsdecode(argv[0]) if argv and argv[0] else ""
    if not re.match(r"python[\d.]*(\.exe)?$", os.path.basename(python)):
        return None  # the server was not started as "python ...": its interpreter is unknown
    if not os.path.isabs(python):
        cwd = f"/proc/{int(pid)}/cwd"
        python = os.path.join(os.path.realpath(cwd), python) if os.sep in python else python
    try:
        done = subprocess.run([python, "-I", "-c", _ASK, *SERVER_PACKAGES], capture_output=True,
                              text=True, timeout=timeout)
        found = json.loads(done.stdout)
        return ServerEnvironment(str(found["prefix"]), dict(found["versions"]))
    except (OSError, subprocess.SubprocessError, ValueError, KeyError, TypeError):
        return None


def _server_item(server: ServerEnvironment | None) -> CheckItem:
    if server is None:
        return CheckItem("Jupyter server", "not found from the kernel: its front-end is checked "
                         "with the kernel's packages below", True, "", required=False)
    if os.path.realpath(server.prefix) == os.path.realpath(sys.prefix):
        return CheckItem("Jupyter server", "runs in the kernel's environment", True)
    return CheckItem("Jupyter server", f"another environment ({server.prefix}): its front-end "
                     "is checked there", True, "", required=False)


def _front_end(version_of: Callable[[str], str | None] = _installed) -> list[CheckItem]:
    """The widget front-end packages and whether they match ipywidgets."""
    widgets_version = version_of("ipywidgets")
    lab_widgets = version_of("jupyterlab_widgets")
    nbextension = version_of("widgetsnbextension")
    lab = version_of("jupyterlab")
    items = []
    if lab_widgets is None:
        items.append(CheckItem(
            "widget front-end (jupyterlab_widgets)", "not installed", False,
            "JupyterLab and Notebook 7 show widgets only with jupyterlab_widgets: "
            f"{FIX_INSTALL}, {FIX_RESTART} (if the Jupyter server runs from another "
            "environment, install jupyterlab_widgets there too)"))
    else:
        wmajor = (_version_tuple(widgets_version) or (0,))[0] if widgets_version else None
        lmajor = (_version_tuple(lab_widgets) or (0,))[0]
        expected = {8: 3, 7: 1}.get(wmajor) if wmajor is not None else None
        if expected is not None and lmajor != expected:
            items.append(CheckItem(
                "widget front-end (jupyterlab_widgets)", lab_widgets, False,
                f"ipywidgets {widgets_version} needs jupyterlab_widgets {expected}.x, "
                f"found {lab_widgets}: {FIX_INSTALL}, {FIX_RESTART}"))
        else:
            items.append(CheckItem("widget front-end (jupyterlab_widgets)", lab_widgets, True))
    lab_major = (_version_tuple(lab) or (0,))[0] if lab else None
    if lab_major is not None and lab_major >= 4 and widgets_version:
        wmajor = (_version_tuple(widgets_version) or (0,))[0]
        if wmajor < 8:
            items.append(CheckItem(
                "JupyterLab 4 and ipywidgets", f"jupyterlab {lab}, ipywidgets {widgets_version}",
                False, f"JupyterLab 4 needs ipywidgets >= 8: {FIX_INSTALL}, {FIX_RESTART}"))
    items.append(CheckItem(
        "classic notebook front-end (widgetsnbextension)",
        nbextension if nbextension else "not installed", True,
        "" if nbextension else "only needed for the classic Notebook 6", required=False))
    return items


class EnvironmentReport:
    """The result of :func:`check_environment`.

    Attributes
    ----------
    items : tuple of CheckItem
        One per check, in a fixed order.
    ok : bool
        True when every required check passed.
    """

    def __init__(self, items):
        self.items: tuple[CheckItem, ...] = tuple(items)
        self.ok: bool = all(item.ok for item in self.items if item.required)

    @property
    def problems(self) -> tuple[CheckItem, ...]:
        """The checks that failed."""
        return tuple(item for item in self.items if not item.ok)

    @property
    def names(self) -> tuple[str, ...]:
        """What was checked, in order."""
        return tuple(item.name for item in self.items)

    @property
    def summary(self) -> str:
        """One deterministic sentence: all fine, or how many problems and where to look."""
        if self.ok:
            return "Environment OK: the notebooks and their widgets should work."
        names = ", ".join(item.name for item in self.problems)
        return f"{len(self.problems)} problem(s): {names}. See the fixes above."

    def __getitem__(self, name: str) -> CheckItem:
        for item in self.items:
            if item.name == name:
                return item
        raise KeyError(name)

    def __str__(self) -> str:
        width = max(len(item.name) for item in self.items)
        lines = []
        for item in self.items:
            mark = "ok  " if item.ok else "FAIL"
            line = f"{mark}  {item.name.ljust(width)}  {item.found}"
            if item.fix:
                line += f"  ({item.fix})"
            lines.append(line)
        lines.append(self.summary)
        return "\n".join(lines)

    __repr__ = __str__

    def _repr_html_(self) -> str:
        rows = []
        for item in self.items:
            style = "" if item.ok else ' style="color:#8B0000;background:#FDECEA"'
            mark = "✔" if item.ok else "✘"
            rows.append(f"<tr{style}><td>{mark}</td><td>{html.escape(item.name)}</td>"
                        f"<td>{html.escape(item.found)}</td><td>{html.escape(item.fix)}</td></tr>")
        head = "<tr><th></th><th>check</th><th>found</th><th>fix / note</th></tr>"
        return (f'<div class="lk-envcheck"><table><thead>{head}</thead>'
                f"<tbody>{''.join(rows)}</tbody></table>"
                f"<p><b>{html.escape(self.summary)}</b></p></div>")


def check_environment(version_of: Callable[[str], str | None] | None = None,
                      server: ServerEnvironment | None | str = "find") -> EnvironmentReport:
    """Check the kernel's Python, the course packages and the widget front-end.

    Parameters
    ----------
    version_of : callable, optional
        ``version_of(distribution) -> version string or None``; default
        :func:`importlib.metadata.version` (None when not installed). Tests
        pass a fake one to see the report of a broken environment.
    server : ServerEnvironment, None or "find"
        The Jupyter server's environment, whose packages the front-end rows
        check; ``"find"`` (the default) asks the server that started this
        kernel (:func:`server_environment`), None checks the kernel's own.

    Returns
    -------
    EnvironmentReport
        ``.ok``, ``.items``, ``.summary``; shown as a table in a notebook.

    Examples
    --------
    >>> report = check_environment()
    >>> report.ok, report.summary
    (True, 'Environment OK: the notebooks and their widgets should work.')
    >>> broken = check_environment(lambda name: {"ipywidgets": "7.8.1"}.get(name))
    >>> broken.ok, broken["ipywidgets"].fix.split(":")[0]
    (False, 'ipywidgets >= 8.1 is needed')
    """
    if version_of is None:
        version_of = _installed
    elif not callable(version_of):
        from lecturekit.errors import InvalidInputError

        raise InvalidInputError(
            f"version_of must be a function name -> version string or None, got "
            f"{type(version_of).__name__}; call check_environment() without it")
    else:
        version_of = _readable(version_of)
    python = ".".join(map(str, sys.version_info[:3]))
    python_ok = sys.version_info[:2] >= _PYTHON_MINIMUM
    items = [CheckItem("Python", python, python_ok,
                       "" if python_ok else "Python >= 3.10 is needed: make the course "
                       "environment with a newer Python, then pick its kernel")]
    items.append(_package("lecturekit", version_of=version_of))
    items.append(_package("ipywidgets", version_of=version_of))
    items.append(_package("jupyterlab", required=False, version_of=version_of))
    items.append(_package("ipykernel", version_of=version_of))
    items.append(_package("matplotlib", version_of=version_of))
    items.append(_backend())
    items.append(_package("numpy", version_of=version_of))
    items.append(_package("networkx", version_of=version_of))
    if isinstance(server, str):
        if server != "find":
            from lecturekit.errors import InvalidInputError

            raise InvalidInputError(f"server must be a ServerEnvironment, None or 'find', got {server!r}")
        server = server_environment()
    items.append(_server_item(server))
    elsewhere = server is not None and os.path.realpath(server.prefix) != os.path.realpath(sys.prefix)
    front = _front_end(_readable(server.version_of) if elsewhere else version_of)
    if elsewhere:  # the fix is made in the server's environment, not in the kernel's
        there = f"install it in {server.prefix} (the server's environment)"
        front = [item._replace(name=f"{item.name}, in the server's environment",
                               fix=item.fix.replace(FIX_INSTALL, there)
                               .replace(FIX_RESTART, "then restart the Jupyter server and reload the "
                                        "browser page")
                               .replace(" (if the Jupyter server runs from another environment, "
                                        "install jupyterlab_widgets there too)", ""))
                 for item in front]
    items.extend(front)
    return EnvironmentReport(items)
