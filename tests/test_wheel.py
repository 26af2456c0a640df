"""A wheel built from this checkout works where the source tree is not.

The editable install (``-e .`` in environment.txt) reads everything straight
from the checkout, so it cannot show that a wheel forgot a file: issue 12's
wheel had no ``lecturekit/data/lecture_examples.json`` and
``examples.dijkstra_af()`` raised FileNotFoundError.  Here, without any
network:

1. a copy of the checkout (its top-level files and ``lecturekit/``) is built
   into a wheel with this environment's setuptools
   (``pip wheel --no-deps --no-build-isolation --no-index``);
2. the wheel must list every file of ``lecturekit/`` (the data file included);
3. a fresh virtual environment is made with ``venv --without-pip``; a ``.pth``
   file appends this environment's site-packages to its path, so numpy,
   ipykernel, nbclient ... import, but that directory's own ``.pth`` files,
   among them the editable install's finder, are not processed, so the source
   tree is not importable there; the wheel goes in with
   ``pip install --no-deps --no-index --target``;
4. from a working directory outside the checkout, the fresh interpreter calls
   every function of ``lecturekit.examples`` and checks the lecture's answers,
   then runs ``notebooks/00_start_here.ipynb`` (a copy) with nbclient on a
   kernel started from that same interpreter; an extra first cell checks that
   the kernel's lecturekit is the wheel's.

Every subprocess shares one time budget (``BUDGET_S``); a run takes 15 to 50 s (more on a loaded machine).
"""

import importlib.util
import json
import os
import pathlib
import shutil
import site
import subprocess
import sys
import sysconfig
import textwrap
import time
import zipfile

import nbformat
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "lecturekit"
NOTEBOOK = ROOT / "notebooks" / "00_start_here.ipynb"
DATA_FILES = ("lecturekit/data/lecture_examples.json",)
BUDGET_S = 240  # hard cap for the whole module (a guard against a hung kernel); a run takes 15 to 50 s

_CLOCK = {"start": None}  # set when the module fixture starts, not at collection


def _remaining():
    if _CLOCK["start"] is None:
        _CLOCK["start"] = time.monotonic()
    left = BUDGET_S - (time.monotonic() - _CLOCK["start"])
    if left <= 0:
        pytest.fail(f"tests/test_wheel.py ran over its {BUDGET_S} s budget")
    return left


def _run(cmd, *, cwd, env):
    try:
        done = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True,
                              text=True, timeout=_remaining())
    except subprocess.TimeoutExpired as exc:
        pytest.fail(f"timed out (budget {BUDGET_S} s): {cmd[:4]}\n{exc.stdout}\n{exc.stderr}")
    if done.returncode != 0:
        shown = " ".join("<script>" if "\n" in str(c) else str(c) for c in cmd)
        pytest.fail(f"exit {done.returncode}: {shown}\n"
                    f"--- stdout\n{done.stdout}\n--- stderr\n{done.stderr}")
    return done.stdout


def _package_files():
    """Every file of lecturekit/ that a wheel must carry (no caches, no hidden files)."""
    out = set()
    for p in PACKAGE.rglob("*"):
        rel = p.relative_to(ROOT)
        if (p.is_file() and p.suffix not in (".pyc", ".pyo")
                and not any(part == "__pycache__" or part.startswith(".") for part in rel.parts)):
            out.add(rel.as_posix())
    return out


def _bin(venv, name):
    return venv / ("Scripts" if os.name == "nt" else "bin") / (name + (".exe" if os.name == "nt" else ""))


@pytest.fixture(scope="module")
def fresh(tmp_path_factory):
    """(wheel, fresh interpreter, its site-packages, env, an empty working directory)."""
    _CLOCK["start"] = time.monotonic()
    tmp = tmp_path_factory.mktemp("wheel")
    assert not tmp.resolve().is_relative_to(ROOT)
    if (importlib.util.find_spec("setuptools.command.bdist_wheel") is None
            and importlib.util.find_spec("wheel") is None):
        pytest.fail("building a wheel offline needs setuptools>=70.1 (or the wheel package) in the "
                    "test environment: requirements-test.txt must install it")

    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("PYTHON", "VIRTUAL_ENV", "PIP_", "JUPYTER", "IPYTHON"))}
    env.update(PYTHONNOUSERSITE="1", PYTHONDONTWRITEBYTECODE="1", PIP_NO_INDEX="1",
               PIP_DISABLE_PIP_VERSION_CHECK="1", PIP_NO_INPUT="1", JUPYTER_PLATFORM_DIRS="1",
               IPYTHONDIR=str(tmp / "ipython"), JUPYTER_CONFIG_DIR=str(tmp / "jupyter-config"),
               JUPYTER_DATA_DIR=str(tmp / "jupyter-data"),
               JUPYTER_RUNTIME_DIR=str(tmp / "jupyter-runtime"))

    # 1. build from a copy, so the checkout gets no build/ or stale build/lib files
    src = tmp / "src"
    src.mkdir()
    for p in ROOT.iterdir():
        if p.is_file():
            shutil.copy2(p, src / p.name)
    shutil.copytree(PACKAGE, src / "lecturekit",
                    ignore=shutil.ignore_patterns("__pycache__", "*.pyc", ".*"))
    dist = tmp / "dist"
    _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index",
          "-q", "-w", dist, src], cwd=tmp, env=env)
    wheels = sorted(dist.glob("lecturekit-*.whl"))
    assert len(wheels) == 1, wheels

    # 3. a fresh environment that sees this one's third-party packages but not the source tree
    venv = tmp / "fresh"
    _run([sys.executable, "-m", "venv", "--without-pip", venv], cwd=tmp, env=env)
    python = _bin(venv, "python")
    purelib = "import sysconfig; print(sysconfig.get_paths()['purelib'])"
    fresh_site = pathlib.Path(_run([python, "-c", purelib], cwd=tmp, env=env).strip())
    ours = dict.fromkeys(site.getsitepackages() + [sysconfig.get_paths()["purelib"],
                                                    sysconfig.get_paths()["platlib"]])
    (fresh_site / "zz_test_environment.pth").write_text(
        "".join(p + "\n" for p in ours if pathlib.Path(p).is_dir()), encoding="utf-8")
    probe = _run([python, "-c", "import importlib.util, numpy, nbclient, ipykernel; "
                  "print(importlib.util.find_spec('lecturekit'))"], cwd=tmp, env=env)
    assert probe.strip() == "None", f"the source tree leaks into the fresh environment: {probe}"

    _run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-index", "-q", "--target", fresh_site,
          wheels[0]], cwd=tmp, env=env)
    work = tmp / "work"
    work.mkdir()
    return {"wheel": wheels[0], "venv": venv, "python": python, "site": fresh_site, "env": env,
            "work": work, "tmp": tmp}


def test_wheel_carries_every_package_file(fresh):
    names = set(zipfile.ZipFile(fresh["wheel"]).namelist())
    for data in DATA_FILES:
        assert data in names
    missing = _package_files() - names
    assert not missing, f"in lecturekit/ but not in the wheel (pyproject's package-data?): {sorted(missing)}"


EXAMPLES_SCRIPT = textwrap.dedent("""
    import inspect, json, os, sys
    from importlib import resources

    import lecturekit
    from lecturekit import examples
    from lecturekit.search import astar, dijkstra
    from lecturekit.trajectory import cubic

    out = {"file": lecturekit.__file__, "prefix": sys.prefix, "cwd": os.getcwd(),
           "data": str(resources.files("lecturekit").joinpath("data/lecture_examples.json")),
           "called": [], "searched": {}}
    for name in examples.__all__:   # every function, known or added later, must run from the wheel
        obj = getattr(examples, name)
        if callable(obj) and not inspect.isclass(obj):
            obj()
            out["called"].append(name)
    for name, ex in [("dijkstra_af", examples.dijkstra_af()), ("astar_sg", examples.astar_sg()),
                     ("astar_sg_admissible", examples.astar_sg(admissible=True)),
                     ("astar_sg_overestimate", examples.astar_sg_overestimate()),
                     ("astar_an", examples.astar_an())]:
        r = (dijkstra if ex.algorithm == "dijkstra" else astar)(ex.graph, ex.start, ex.goal)
        out["searched"][name] = {"expected": [ex.expected["path"], ex.expected["cost"]],
                                 "found": [r.path, r.cost], "expanded": r.expanded}
    c = examples.cubic_20_68()
    out["cubic"] = [c.theta0, c.thetaf, c.tf, list(cubic(c.theta0, c.thetaf, c.tf).coefficients)]
    sc = examples.dstar_grid()
    out["dstar"] = [list(sc.start), list(sc.goal), sc.true_grid().to_text().splitlines()]
    out["json_keys"] = sorted(examples.load_json())
    print(json.dumps(out))
""")


def _under(path, root):
    return pathlib.Path(path).resolve().is_relative_to(pathlib.Path(root).resolve())


def test_lecture_examples_run_from_the_wheel(fresh):
    out = json.loads(_run([fresh["python"], "-c", EXAMPLES_SCRIPT], cwd=fresh["work"], env=fresh["env"]))
    assert _under(out["file"], fresh["site"]) and not _under(out["file"], ROOT), out["file"]
    assert _under(out["data"], fresh["site"]), out["data"]
    assert _under(out["prefix"], fresh["venv"]) and not _under(out["cwd"], ROOT)
    assert {"dijkstra_af", "astar_sg", "astar_sg_overestimate", "astar_an", "dstar_grid",
            "cubic_20_68", "load_json"} <= set(out["called"])
    s = out["searched"]
    assert s["dijkstra_af"]["expected"] == s["dijkstra_af"]["found"] == [["A", "C", "D", "F"], 5]
    assert s["dijkstra_af"]["expanded"] == ["A", "C", "B", "D", "E", "F"]
    assert s["astar_sg"]["expected"] == s["astar_sg"]["found"] == [["S", "A", "C", "G"], 6]
    assert s["astar_sg_admissible"]["found"] == [["S", "A", "C", "G"], 6]
    assert s["astar_sg_overestimate"]["expected"] == s["astar_sg_overestimate"]["found"] == [["S", "G"], 12]
    assert s["astar_an"]["expected"] == s["astar_an"]["found"] == [["A", "E", "I", "J", "N"], 14]
    assert out["cubic"] == [20, 68, 4, [20.0, 0.0, 9.0, -1.5]]
    assert out["dstar"] == [[1, 1], [1, 6], ["....#...", ".S..#.G.", "....#...", "...##...", "........"]]
    assert {"examples", "cubic_example"} <= set(out["json_keys"])


NOTEBOOK_SCRIPT = textwrap.dedent("""
    import sys

    import nbformat
    from jupyter_client.kernelspec import KernelSpecManager
    from jupyter_client.manager import KernelManager
    from nbclient import NotebookClient

    src, kernels, out = sys.argv[1:4]
    nb = nbformat.read(src, as_version=4)
    # "python3" resolves only to the kernel.json written by the test: this interpreter
    ksm = KernelSpecManager(kernel_dirs=[kernels], ensure_native_kernel=False)
    km = KernelManager(kernel_name="python3", kernel_spec_manager=ksm)
    client = NotebookClient(nb, km=km, kernel_name="python3", timeout=60, allow_errors=False,
                            resources={"metadata": {"path": sys.argv[4]}})
    client.execute()
    nbformat.write(nb, out)
""")

FIRST_CELL = """\
import os, pathlib, sys
import lecturekit
here = pathlib.Path(sys.prefix).resolve()
assert here == pathlib.Path({venv!r}).resolve(), sys.prefix
assert pathlib.Path(lecturekit.__file__).resolve().is_relative_to(here), lecturekit.__file__
assert not pathlib.Path(lecturekit.__file__).resolve().is_relative_to({root!r}), lecturekit.__file__
assert not pathlib.Path.cwd().resolve().is_relative_to({root!r}), os.getcwd()
print("KERNEL-LECTUREKIT", lecturekit.__file__)
"""


def _text(cell):
    return "".join(o.get("text", "") for o in cell.get("outputs", []) if o.get("output_type") == "stream")


def test_start_here_notebook_runs_against_the_wheel(fresh):
    work, venv = fresh["work"], fresh["venv"]
    kernels = fresh["tmp"] / "kernels"
    (kernels / "python3").mkdir(parents=True)
    (kernels / "python3" / "kernel.json").write_text(json.dumps({
        "argv": [str(fresh["python"]), "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "Python 3 (lecturekit wheel)", "language": "python"}), encoding="utf-8")
    nb = nbformat.read(NOTEBOOK, as_version=4)
    nb.cells.insert(0, nbformat.v4.new_code_cell(FIRST_CELL.format(venv=str(venv), root=str(ROOT))))
    src, out = work / NOTEBOOK.name, work / ("executed-" + NOTEBOOK.name)
    nbformat.write(nb, src)

    _run([fresh["python"], "-c", NOTEBOOK_SCRIPT, src, kernels, out, work], cwd=work, env=fresh["env"])

    done = nbformat.read(out, as_version=4)
    errors = [(i, o.get("ename"), o.get("evalue")) for i, c in enumerate(done.cells)
              for o in c.get("outputs", []) if o.get("output_type") == "error"]
    assert not errors, errors
    first = _text(done.cells[0])
    assert "KERNEL-LECTUREKIT" in first and _under(first.split()[-1], fresh["site"]), first
    printed = "\n".join(_text(c) for c in done.cells)
    assert "path A-C-D-F" in printed and "cost 5" in printed, printed[:2000]
