"""The project's frame: the README's commands, CI, the requirement files, the metadata, lint."""

import pathlib
import re
import shutil
import subprocess
import sys

import pytest

try:
    import tomllib
except ImportError:  # Python 3.10: pytest itself needs tomli there
    import tomli as tomllib

ROOT = pathlib.Path(__file__).resolve().parents[1]

STUDENT = {"jupyterlab", "notebook", "ipywidgets", "ipykernel", "numpy", "matplotlib", "networkx",
           "nbformat"}
TEST_TOOLS = {"pytest", "hypothesis", "nbval", "nbformat", "nbclient", "nbconvert", "ruff",
              "playwright", "voila", "setuptools"}


def readme_commands():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    return re.findall(r"```(?:bash|sh)\n(.*?)\n```", text, flags=re.S)


def ci_script():
    return (ROOT / ".ci" / "run").read_text(encoding="utf-8")


def requirement_lines(name):
    """The requirement lines of a file, comments and blank lines dropped."""
    out = []
    for ln in (ROOT / name).read_text(encoding="utf-8").splitlines():
        ln = ln.split("#", 1)[0].strip()
        if ln:
            out.append(ln)
    return out


def norm(name):
    return re.sub(r"[-_.]+", "-", name).lower()


def floors(lines):
    """{name: floor} of every ``name>=floor`` line."""
    out = {}
    for ln in lines:
        m = re.fullmatch(r"([A-Za-z0-9_.\-]+)\s*>=\s*([0-9][0-9.]*)", ln)
        if m:
            out[norm(m.group(1))] = m.group(2)
    return out


def pins(name):
    out = {}
    for ln in requirement_lines(name):
        m = re.fullmatch(r"([A-Za-z0-9_.\-]+)==([^\s;]+)", ln)
        assert m, f"{name}: not an exact pin: {ln!r}"
        out[norm(m.group(1))] = m.group(2)
    return out


def release(version):
    """``"1.26"`` → ``(1, 26, 0, 0)``: versions compared as numbers, trailing zeros ignored."""
    parts = [int(re.match(r"\d+", p).group()) for p in version.split(".") if re.match(r"\d+", p)]
    return tuple(parts + [0] * (4 - len(parts)))


def pyproject():
    return tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))


def test_readme_has_the_two_commands_and_ci_runs_the_test_one_verbatim_and_last():
    blocks = readme_commands()
    run_nb = [b for b in blocks if "jupyter lab" in b and "python3 -m venv" in b]
    run_tests = [b for b in blocks if "pytest" in b and "python3 -m venv" in b]
    assert len(run_nb) == 1 and len(run_tests) == 1
    assert "-r environment.txt" in run_nb[0] and "requirements-test" not in run_nb[0]
    assert "-r requirements-test.txt" in run_tests[0]
    ci = ci_script()
    assert run_tests[0].strip() in ci
    # the README's command runs last, so its pytest summary is the last line CI prints
    last = [ln for ln in ci.splitlines() if ln.strip() and not ln.lstrip().startswith("#")][-1]
    assert last.strip() == run_tests[0].strip()


def test_the_student_environment_has_no_test_tools_and_installs_the_package():
    lines = requirement_lines("environment.txt")
    assert lines[-1] == "-e ."
    for ln in lines[:-1]:
        assert ">=" in ln, ln
    names = set(floors(lines))
    assert STUDENT <= names
    assert not {"pytest", "hypothesis", "nbval", "ruff", "playwright", "voila"} & names
    assert "repository root" in (ROOT / "environment.txt").read_text(encoding="utf-8")


def test_the_test_requirements_build_on_the_student_environment():
    lines = requirement_lines("requirements-test.txt")
    assert lines[0] == "-r environment.txt"
    for ln in lines[1:]:
        assert ">=" in ln, ln
    assert TEST_TOOLS <= set(floors(lines)) | set(floors(requirement_lines("environment.txt")))


def test_binder_installs_only_the_student_environment():
    lines = requirement_lines("binder/requirements.txt")
    assert "-r ../environment.txt" in lines
    assert not any("requirements-test" in ln or "pytest" in ln for ln in lines)


def test_every_floor_is_pinned_exactly_in_constraints_floor():
    """constraints-floor.txt holds each lower bound, exactly; CI installs it and runs the unit tests."""
    declared = {}
    sources = [("environment.txt", floors(requirement_lines("environment.txt"))),
               ("requirements-test.txt", floors(requirement_lines("requirements-test.txt"))),
               ("pyproject.toml", floors(pyproject()["project"]["dependencies"]))]
    for source, found in sources:
        for name, floor in found.items():
            assert declared.setdefault(name, floor) == floor, f"{name}: two floors ({source})"
    pinned = pins("constraints-floor.txt")
    assert set(pinned) == set(declared)
    for name, floor in declared.items():
        assert release(pinned[name]) == release(floor), f"{name}: floor {floor}, pinned {pinned[name]}"
    assert "constraints-floor.txt" in ci_script()


def test_the_semester_constraints_pin_every_requirement_above_its_floor():
    pinned = pins("constraints.txt")
    assert "lecturekit" not in pinned
    wanted = floors(requirement_lines("environment.txt")) | floors(requirement_lines("requirements-test.txt"))
    for name, floor in wanted.items():
        assert name in pinned, f"constraints.txt does not pin {name}"
        assert release(pinned[name]) >= release(floor), f"{name}: {pinned[name]} is below {floor}"


def test_pyproject_declares_the_python_versions_ci_tests():
    project = pyproject()["project"]
    versions = sorted(tuple(map(int, m.groups())) for c in project["classifiers"]
                      if (m := re.fullmatch(r"Programming Language :: Python :: (\d+)\.(\d+)", c)))
    assert versions, "no Programming Language :: Python :: 3.x classifier"
    lowest = ".".join(map(str, versions[0]))
    assert project["requires-python"] == f">={lowest}"
    ci = ci_script()
    for major, minor in versions[1:]:
        if (major, minor) != (3, 11):  # 3.11 is the main run's Python
            assert f"{major}.{minor}" in ci, f"CI does not test Python {major}.{minor}"
    assert lowest in ci


def test_the_files_an_instructor_or_packager_looks_for():
    project = pyproject()["project"]
    assert project["license"] == "MIT" and project["license-files"] == ["LICENSE"]
    assert "MIT License" in (ROOT / "LICENSE").read_text(encoding="utf-8")
    assert "CC BY 4.0" in (ROOT / "notebooks" / "LICENSE.md").read_text(encoding="utf-8")
    assert (ROOT / "lecturekit" / "py.typed").exists()
    assert "py.typed" in pyproject()["tool"]["setuptools"]["package-data"]["lecturekit"]
    version = project["version"]
    changelog = (ROOT / "CHANGELOG.md").read_text(encoding="utf-8")
    assert "## [Unreleased]" in changelog and f"## [{version}]" in changelog
    cff = (ROOT / "CITATION.cff").read_text(encoding="utf-8")
    assert "cff-version: 1.2.0" in cff and re.search(rf"^version: {re.escape(version)}$", cff, re.M)


def _ruff():
    """This environment's ruff (the version requirements-test.txt installed), else one on PATH."""
    scripts = pathlib.Path(sys.prefix) / ("Scripts" if sys.platform == "win32" else "bin")
    own = scripts / ("ruff.exe" if sys.platform == "win32" else "ruff")
    return str(own) if own.exists() else shutil.which("ruff")


@pytest.mark.skipif(_ruff() is None, reason="ruff is not installed: pip install -r requirements-test.txt")
def test_ruff_check_passes():
    ruff = _ruff()
    done = subprocess.run([ruff, "check", "lecturekit", "tests", "benchmarks"], cwd=ROOT,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
