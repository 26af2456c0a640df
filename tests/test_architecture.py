"""The house rules of lecturekit/, checked on its source.

- No module imports a private name (``_x``) from another package of lecturekit:
  what crosses a package boundary is public.
- No module is over 700 lines: a room that outgrows that holds more than its name.
- The loops a notebook prints as "the algorithm" read as pseudocode: no tuple
  literal of event fields, no local aliases for speed, no scaling arithmetic.
"""

import ast
import inspect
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
