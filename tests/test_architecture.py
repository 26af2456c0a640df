"""The house rules of lecturekit/, checked on its source.

- No module imports a private name (``_x``) from another package of lecturekit:
  what crosses a package boundary is public.
- No module is over 700 lines: a room that outgrows that holds more than its name.
- The loops a notebook prints as "the algorithm" read as pseudocode: no tuple
  literal of event fields, no local aliases for speed, no scaling arithmetic.
- Nothing the project ships (library, notebooks, benchmarks) imports from a
  module kept only for its old name (the README's "Names changed" table): the
  shims are for users' code, for one release.
"""

import ast
import inspect
import json
import re
from pathlib import Path

import pytest

import lecturekit
from lecturekit.search import bestfirst, uninformed
from lecturekit.search.replan import DStar, DStarLite

ROOT = Path(lecturekit.__file__).parent
MODULES = sorted(p for p in ROOT.rglob("*.py") if "__pycache__" not in p.parts)

def package_of(module: str) -> str:
    """``lecturekit.search.replan.dstar`` -> ``lecturekit.search.replan``; a top-level
    module (``lecturekit.graphs``) belongs to the package ``lecturekit``."""
    return module.rsplit(".", 1)[0]


def dotted(path: Path) -> str:
    parts = path.relative_to(ROOT.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def private_imports(path: Path):
    here = dotted(path)
    home = here if path.name == "__init__.py" else package_of(here)
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("lecturekit"):
            is_package = (ROOT.parent / node.module.replace(".", "/") / "__init__.py").exists()
            source_pkg = node.module if is_package else package_of(node.module)
            for alias in node.names:
                private = alias.name.startswith("_") and not alias.name.startswith("__")
                private_module = any(part.startswith("_") and part != "__init__"
                                     for part in node.module.split(".")[1:-1])
                if (private or private_module) and source_pkg != home \
                        and not home.startswith(source_pkg + ".") and not source_pkg.startswith(home + "."):
                    where = f"{path.relative_to(ROOT.parent)}:{node.lineno}"
                    yield f"{where} imports {alias.name} from {node.module}"


def test_no_module_imports_a_private_name_from_another_package():
    found = [line for p in MODULES for line in private_imports(p)]
    assert not found, "\n".join(found)


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(ROOT)))
def test_no_module_is_over_700_lines(path):
    assert len(path.read_text().splitlines()) <= 700


LISTINGS = [bestfirst.best_first, uninformed.uninformed, DStar.insert, DStar.process_state,
            DStarLite.calculate_key]


@pytest.mark.parametrize("function", LISTINGS, ids=lambda f: f.__qualname__)
def test_the_printed_listings_read_as_pseudocode(function):
    source = inspect.getsource(function)
    assert "emit((" not in source and "emit(" not in source  # events are named calls now
    assert "_SCALE" not in source and "* 1e9" not in source  # rounding sits in a named helper
    tree = ast.parse(source.strip() if not source.startswith(" ") else "if 1:\n" + source)
    for node in ast.walk(tree):
        if isinstance(node, ast.Assign) and isinstance(node.value, ast.Tuple):
            names = [getattr(e, "id", None) or getattr(e, "attr", None) for e in node.value.elts]
            assert not {"heappush", "heappop"} & set(names), "a local alias for speed"


OLD_HOMES = ("lecturekit.plotting.search", "lecturekit.widgets.search", "lecturekit.search.dstar")
SHIMS = {ROOT / "plotting" / "search.py", ROOT / "widgets" / "search.py", ROOT / "search" / "dstar.py"}


def _old_home_imports(text: str):
    homes = "|".join(map(re.escape, OLD_HOMES))
    pattern = (rf"from\s+({homes})\s+import|import\s+({homes})\b"
               r"|from\s+lecturekit\.(plotting|widgets|search)\s+import\s+[^\n]*\b(search|dstar)\b")
    return [m.group(0) for m in re.finditer(pattern, text)]


def test_nothing_shipped_imports_an_old_home():
    project = ROOT.parent
    found = []
    for path in [*MODULES, *sorted((project / "benchmarks").glob("*.py"))]:
        if path not in SHIMS:
            found += [f"{path.relative_to(project)}: {hit}" for hit in _old_home_imports(path.read_text())]
    for nb in sorted((project / "notebooks").glob("*.ipynb")):
        for cell in json.loads(nb.read_text())["cells"]:
            if cell["cell_type"] == "code":
                found += [f"{nb.name}: {hit}" for hit in _old_home_imports("".join(cell["source"]))]
    assert not found, "\n".join(found)


def test_the_old_home_check_sees_each_form():
    assert _old_home_imports("from lecturekit.plotting.search import draw_grid")
    assert _old_home_imports("from lecturekit.search import dstar")
    assert _old_home_imports("import lecturekit.widgets.search")
    assert not _old_home_imports("from lecturekit.search import dijkstra, search_space")
    assert not _old_home_imports("from lecturekit.search.replan import DStar")
