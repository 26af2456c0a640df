"""The one answer reader: every checker reads a student's answer here, so all accept the same forms.

What an answer may be
---------------------
* **A number** (a cost, f, a count, a coefficient): an ``int``, a ``float``,
  a numpy number or 0-d array, a ``Fraction`` or ``Decimal``, or the text of
  one (``"2.5"``, ``" 7 "``, ``"1e3"``).  Infinity where the exercise allows it:
  ``math.inf``, ``"inf"``, ``"∞"``, ``"infinity"``, ``"math.inf"``.  A bool is
  *not* a number, nor ``nan``; an int too large for a float (``10**400``) is
  read as "too large to compute with".  None of these raises: each comes back
  as a reason the checker turns into advice.
* **A count** (cells expanded): a number that is whole and ≥ 0 (``3``, ``3.0``,
  ``"3"``, ``np.int64(3)``).
* **Node names** (a path, an order, a set): a list, tuple or 1-D numpy array of
  names, or one string with separators between the names: ``"A-C-D-F"``,
  ``"A, C, D, F"``, ``"A C D F"``, ``"A → C → D"``.  Names match in any case
  (``"a"`` is ``A``).  A string *without* separators is one name: ``"ACDF"`` is
  not split into letters (nor ``"inf"`` into I, N, F); if it is no node, the
  advice says to separate the names.  Grid cells are ``(row, col)`` pairs (a
  tuple, a list, an array, or the text ``"(2, 3)"``).
* **One node**: a name (any case) or, on a grid, one cell.
* **A few named numbers** (coefficients, θ/θ̇/θ̈, a peak and its time): a
  tuple, list or 1-D array in order, or a dict keyed by the names.  Keys match
  by name or symbol, in any case, with or without ``_``, spaces or combining
  dots: ``"theta"``/``"θ"``; ``"theta_dot"``, ``"thetadot"``, ``"θ̇"`` (θ with
  U+0307), ``"θ˙"``, ``"θ'"``, ``"omega"``, ``"velocity"``; ``"theta_ddot"``,
  ``"θ̈"``, ``"θ''"``, ``"alpha"``, ``"acceleration"``; ``"a0"``/``"a_0"``.
* **Quoting an answer** in a message: :func:`shown` (a repr cut short; a huge
  int by its number of digits).
* **The wrong type** (a bool where a list of nodes is asked, a string where a
  function is asked, a set where an order is asked) is never correct: it gets
  advice on the form the exercise wants.

>>> number("2.5"), number("∞"), number(True) is MISSING, number(10**400) is MISSING
(2.5, inf, True, True)
>>> split_names("A-C-D-F"), split_names("a, c d"), split_names("ACDF"), split_names(True)
(['A', 'C', 'D', 'F'], ['a', 'c', 'd'], ['ACDF'], None)
>>> angle_key("θ̇"), angle_key("theta_dot"), angle_key("Theta dot"), angle_key("θ̈")
('thetadot', 'thetadot', 'thetadot', 'thetaddot')
"""

from __future__ import annotations

import decimal
import math
import numbers
import re
import unicodedata
from collections.abc import Mapping, Sequence

import numpy as np

from lecturekit._format import number as num
from lecturekit.exercises.base import invalid, is_unanswered, not_answered, shown

__all__ = [
    "MISSING", "TOO_LARGE", "INF_WORDS", "MAX_ITEMS", "MAX_TEXT", "REL_TOL", "ABS_TOL",
    "read_number", "number", "why_not", "whole_value", "read_count", "same", "close",
    "split_names", "match_node", "node_list", "one_node", "read_cell", "grid_numbers",
    "angle_key", "read_numbers", "is_number", "shown",
]

#: What an answer is when it could not be read (a sentinel, never equal to a value).
MISSING = type("Missing", (), {"__repr__": lambda self: "MISSING", "__bool__": lambda self: False})()
#: The reason :func:`read_number` gives for an int too large for a float (``10**400``).
TOO_LARGE = "too large to compute with"
#: The words read as +∞ (case-insensitive, spaces ignored).
INF_WORDS = frozenset({"inf", "+inf", "infinity", "+infinity", "∞", "+∞", "oo", "math.inf",
                       "np.inf", "numpy.inf", "float('inf')", 'float("inf")'})
#: The longest list an answer may be (no search here expands more nodes).
MAX_ITEMS = 10_000
#: The longest text an answer may be.
MAX_TEXT = 10_000
#: Relative tolerance for numbers read off by hand: 0.5 % (three significant digits pass).
REL_TOL = 5e-3
#: Absolute tolerance, for values that should be 0.
ABS_TOL = 1e-3

_SEPARATOR = re.compile(r"\s*(?:->|=>|→|⟶|[,;|\-–—>])\s*|\s+")
_CELL_TEXT = re.compile(r"\(?\s*(-?\d+)\s*,\s*(-?\d+)\s*\)?")


# ---------------------------------------------------------------------- numbers
def read_number(x, *, words=INF_WORDS) -> tuple[float | None, str]:
    """``(float, '')`` for a number an answer can hold, else ``(None, why)``; never raises.

    Ints, floats, numpy numbers (and 0-d arrays), fractions and decimals count,
    ``inf`` included; so do the strings of a number and ``words`` for infinity.
    A bool, ``nan``, other text and an int beyond float range (``why`` is
    :data:`TOO_LARGE`) do not.

    >>> read_number(3), read_number("2.5"), read_number(10**400)[1], read_number(float("nan"))[1]
    ((3.0, ''), (2.5, ''), 'too large to compute with', 'not a number (nan)')
    """
    if isinstance(x, str):
        s = x.strip().casefold().replace(" ", "")
        if s in words:
            return math.inf, ""
        if s.startswith("-") and s[1:] in words:
            return -math.inf, ""
        if not s or len(s) > 100:
            return None, "not a number"
        try:
            value = float(s)
        except ValueError:
            return None, "not a number"
        return (None, "not a number (nan)") if math.isnan(value) else (value, "")
    if isinstance(x, (bool, np.bool_)):
        return None, "True/False, not a number"
    if isinstance(x, np.ndarray):
        if x.ndim != 0 or x.dtype.kind not in "iuf":
            return None, "an array, not one number"
        x = x[()]
    if not isinstance(x, (numbers.Real, np.integer, np.floating, decimal.Decimal)):
        return None, "not a number"
    try:
        value = float(x)
    except OverflowError:
        return None, TOO_LARGE
    except Exception:  # a Real whose __float__ is broken
        return None, "not a number"
    return (None, "not a number (nan)") if math.isnan(value) else (value, "")


def number(x):
    """``x`` as a float (``inf`` included), or :data:`MISSING`; never raises."""
    value, _ = read_number(x)
    return MISSING if value is None else value


def is_number(x) -> bool:
    """True for a value of a number type (not text, not a bool), readable or not (``10**400``, ``nan``)."""
    if isinstance(x, (bool, np.bool_)):
        return False
    if isinstance(x, np.ndarray):
        return x.ndim == 0 and x.dtype.kind in "iuf"
    return isinstance(x, (numbers.Real, np.integer, np.floating, decimal.Decimal))


def why_not(name: str, x) -> str:
    """Why ``x`` is not a number, as the start of a message: ``"k = nan is not a number"``."""
    _, why = read_number(x)
    if why == TOO_LARGE:
        return f"{name} = {shown(x)} is too large to compute with"
    return f"{name} = {shown(x)} is not a number"


def whole_value(x, limit: int = 10**9) -> int | None:
    """``x`` as an int if it is a whole number (``3``, ``3.0``, ``"3"``, ``np.int64(3)``), |x| ≤ ``limit``."""
    value, _ = read_number(x, words=())
    if value is None or not math.isfinite(value) or not value.is_integer() or abs(value) > limit:
        return None
    return int(value)


def read_count(x) -> tuple[int | None, str]:
    """``(n, '')`` for a whole number ≥ 0, else ``(None, why)`` (a sentence part); never raises."""
    value, why = read_number(x)
    if value is None:
        if why == TOO_LARGE:
            return None, f"{shown(x)} is too large to compute with"
        if "nan" in why:
            return None, "nan is not a count"
        return None, f"{shown(x)} is not a number"
    if not math.isfinite(value) or not value.is_integer() or value < 0:
        return None, f"{num(value)} is not a count"
    return int(value), ""


def same(a: float, b: float, tol: float = 1e-6) -> bool:
    """Equal up to rounding (for values the student computes exactly)."""
    if a == b:
        return True
    if math.isinf(a) or math.isinf(b):
        return False
    return math.isclose(a, b, rel_tol=tol, abs_tol=tol)


def close(a: float, b: float) -> bool:
    """Equal within :data:`REL_TOL` (or :data:`ABS_TOL` near 0): for values read off by hand."""
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= max(ABS_TOL, REL_TOL * abs(b))


# ---------------------------------------------------------------------- node names
def split_names(answer) -> list | None:
    """The items of an answer that lists nodes, or None if it is no list of any kind.

    A string is split at its separators (``,`` ``;`` ``-`` ``→`` ``->`` ``|``
    spaces); a string without one is a single item.  Lists, tuples and 1-D
    numpy arrays give their items (a 2-D array its rows, for grid cells).
    """
    if isinstance(answer, str):
        s = answer.strip()
        if not s:
            return []
        if s.startswith("(") and _CELL_TEXT.search(s):  # grid cells written out: "(0, 0) (0, 1)"
            return [(int(r), int(c)) for r, c in re.findall(r"\(\s*(-?\d+)\s*,\s*(-?\d+)\s*\)", s)]
        return [p for p in _SEPARATOR.split(s) if p]
    if isinstance(answer, (list, tuple)):
        return list(answer)
    if isinstance(answer, np.ndarray) and answer.ndim in (1, 2):
        return [tuple(a.tolist()) if answer.ndim == 2 else a.item() for a in answer]
    return None


def _labels(space) -> dict:
    return {space.node_label(n): n for n in space.nodes} if hasattr(space, "nodes") else {}


def match_node(space, x):
    """The node of ``space`` that ``x`` names, or :data:`MISSING`.

    Accepts the node itself, its label in any case (``"a"`` for ``A``), and
    for grids a ``(row, col)`` pair as a tuple, list, array or text.
    """
    from lecturekit.graphs import Graph

    if isinstance(space, Graph):
        try:
            if not isinstance(x, (bool, np.bool_)) and x in space:
                return x
        except TypeError:
            pass
        labels = _labels(space)
        if isinstance(x, (np.str_, str)):
            s = str(x).strip()
            if s in labels:
                return labels[s]
            folded = [n for lab, n in labels.items() if lab.casefold() == s.casefold()]
            return folded[0] if len(folded) == 1 else MISSING
        if isinstance(x, (int, np.integer)) and not isinstance(x, (bool, np.bool_)) and abs(int(x)) < 10**18:
            return labels.get(str(int(x)), MISSING)
        return MISSING
    cell = read_cell(x)
    return cell if cell is not None and space.is_free(cell) else MISSING


def _list_form(space) -> str:
    """How to write a list of nodes (with no real node in it: it could give the answer away)."""
    from lecturekit.graphs import Graph

    if isinstance(space, Graph):
        return "a list of node names, e.g. ['P', 'Q', 'R'], or one string such as 'P-Q-R' or 'P, Q, R'"
    return "a list of (row, col) cells, e.g. [(r0, c0), (r1, c1), ...]"


def _not_a_node(space, x, where: str) -> str:
    """Why ``x`` is no node of ``space``: its names, and "separate them" for 'ACDF'."""
    nodes = list(space.nodes) if hasattr(space, "nodes") else list(space.free_cells)
    names = ", ".join(space.node_label(m) for m in nodes[:14]) + (", ..." if len(nodes) > 14 else "")
    text = f"{where}{shown(x)}{', ' if where else ' '}is not a node of this graph (the nodes are {names})"
    pieces = _pieces(space, x) if isinstance(x, str) and 1 < len(x.strip()) <= 60 else None
    if pieces:
        text += (f"; if you mean the nodes one after another, separate them: '{'-'.join(pieces)}' or "
                 "a list of names (a string without separators is read as one name)")
    return text


def _pieces(space, text: str) -> list | None:
    """``text`` cut into two or more node labels (any case), e.g. 'SA1G' -> ['S', 'A1', 'G']; else None."""
    labels = {space.node_label(n).casefold(): space.node_label(n) for n in space.nodes} \
        if hasattr(space, "nodes") else {}
    s = text.strip().casefold()
    best: list[list | None] = [[]] + [None] * len(s)   # best[i]: a cut of s[:i] into labels
    for i in range(1, len(s) + 1):
        for lab in labels:
            j = i - len(lab)
            if j >= 0 and best[j] is not None and s[j:i] == lab:
                best[i] = best[j] + [labels[lab]]
                break
    return best[-1] if best[-1] and len(best[-1]) > 1 else None


def node_list(space, answer, exercise: str, what: str, *, ordered: bool = True, hint: str = ""):
    """``(nodes, None)`` if every item names a node, else ``(None, Feedback)`` with advice.

    ``ordered=False`` also accepts a set (and an empty answer, or ``"none"``).
    An untouched answer (``None``, ``...``) gets "not answered yet" and ``hint``.
    """
    if is_unanswered(answer):
        return None, not_answered(exercise, hint)
    form = _list_form(space)
    if not ordered and isinstance(answer, (set, frozenset)):
        answer = list(answer)
    if not ordered and isinstance(answer, str) and answer.strip().casefold() in ("none", "[]", "{}", "set()"):
        answer = []
    if isinstance(answer, (set, frozenset)):
        return None, invalid(exercise, f"a set has no order; give {what} as {form}")
    if isinstance(answer, str) and len(answer) > MAX_TEXT:
        return None, invalid(exercise, f"give {what} as {form}; got a very long answer "
                                       f"({len(answer)} characters)")
    if isinstance(answer, (list, tuple)) or isinstance(answer, np.ndarray) and answer.ndim >= 1:
        too_long = len(answer) > MAX_ITEMS
    else:
        too_long = False
    if too_long:
        return None, invalid(exercise, f"give {what} as {form}; got a very long answer "
                                       f"({len(answer)} items, more than any search here expands)")
    items = split_names(answer)
    if items is None:
        got = "True/False" if isinstance(answer, (bool, np.bool_)) else type(answer).__name__
        none = "" if ordered else " ([] if there is none)"
        return None, invalid(exercise, f"give {what} as {form}{none}; got {got}")
    if not items and ordered:
        return None, invalid(exercise, f"your list is empty; give {what} as {form}")
    out = []
    for i, x in enumerate(items):
        n = match_node(space, x)
        if n is MISSING:
            where = f"item {i + 1}, " if len(items) > 1 or not isinstance(answer, str) else ""
            return None, invalid(exercise, _not_a_node(space, x, where))
        out.append(n)
    return out, None


def one_node(space, answer, exercise: str, choices=None):
    """``(node, None)`` for one node name (any case) or cell, else ``(None, Feedback)``."""
    n = match_node(space, answer) if not isinstance(answer, (list, set, frozenset, dict)) else MISSING
    if n is not MISSING and (choices is None or n in choices):
        return n, None
    nodes = list(choices) if choices is not None else (
        list(space.nodes) if hasattr(space, "nodes") else [])
    names = ", ".join(space.node_label(m) for m in nodes[:14])
    one_of = f", one of {names}" if names else " (a (row, col) cell)"
    return None, invalid(exercise, f"give one node name{one_of}; got {shown(answer)}")


def read_cell(value) -> tuple[int, int] | None:
    """``(row, col)`` from a pair of whole numbers (tuple, list, array, ``"(2, 3)"``), or None."""
    if isinstance(value, str):
        m = _CELL_TEXT.fullmatch(value.strip())
        return (int(m.group(1)), int(m.group(2))) if m else None
    if isinstance(value, np.ndarray):
        if value.ndim != 1:
            return None
        value = value.tolist()
    if isinstance(value, (tuple, list)) and len(value) == 2 and all(is_number(v) for v in value):
        cell = (whole_value(value[0]), whole_value(value[1]))
        return None if None in cell else cell
    return None


def grid_numbers(grid, answer, exercise: str):
    """``(int array, None)`` for a rows x cols grid of whole numbers, else ``(None, Feedback)``."""
    rows, cols = grid.shape
    form = (f"give the numbers as a {rows}x{cols} list of rows of ints (or a numpy array), like "
            f"[[...], [...]] with {rows} rows of {cols}")
    if isinstance(answer, (str, bytes, Mapping)) or not isinstance(answer, (list, tuple, np.ndarray)) \
            or (isinstance(answer, np.ndarray) and answer.ndim == 0):
        return None, invalid(exercise, form + f"; got {type(answer).__name__}")
    if len(answer) != rows or any(not isinstance(row, (list, tuple, np.ndarray))
                                  or (isinstance(row, np.ndarray) and row.ndim != 1)
                                  or len(row) != cols for row in answer):
        got = (f"{len(answer)} rows" if len(answer) != rows else
               "rows that are not all lists of the same length")
        return None, invalid(exercise, form + f"; yours has {got}")
    out = np.zeros((rows, cols), dtype=int)
    for r, row in enumerate(answer):
        for c, v in enumerate(row):
            val = whole_value(v)
            if val is None:
                return None, invalid(exercise, f"cell ({r}, {c}) holds {shown(v)}; every cell needs "
                                               "a whole number (1 for obstacles, 0 for a cell the "
                                               "wave never reaches)")
            out[r, c] = val
    return out, None


# ---------------------------------------------------------------------- named numbers
_ANGLE_WORDS = {
    "theta": {"theta", "th", "q", "angle", "position", "pos"},
    "thetadot": {"thetadot", "dtheta", "thetad", "omega", "w", "velocity", "vel", "v", "speed",
                 "qd", "qdot"},
    "thetaddot": {"thetaddot", "ddtheta", "thetadd", "alpha", "acceleration", "acc", "accel",
                  "qdd", "qddot"},
}
_ALIAS = {word: name for name, words in _ANGLE_WORDS.items() for word in words}


def angle_key(key) -> str:
    """A dict key as a plain word: ``"θ̇"``, ``"theta_dot"`` and ``"Theta dot"`` are all ``"thetadot"``.

    Other keys (``"A0"``, ``"a_0"``, ``"t_peak"``) come back lower-case without
    ``_``, spaces or hyphens (``"a0"``, ``"tpeak"``).
    """
    s = unicodedata.normalize("NFD", str(key)).casefold()
    s = (s.replace("\u0308", "ddot").replace("\u00a8", "ddot")       # θ̈, θ¨
          .replace("\u0307", "dot").replace("\u02d9", "dot")          # θ̇, θ˙
          .replace("''", "ddot").replace("\u2033", "ddot").replace("'", "dot").replace("\u2032", "dot")
          .replace("θ", "theta").replace("ϑ", "theta").replace("ω", "omega").replace("α", "alpha"))
    s = re.sub(r"[\s_\-().]", "", s)
    s = s.replace("dotdot", "ddot")
    return _ALIAS.get(s, s)


def read_numbers(answer, names: Sequence[str], exercise: str, example: str, *,
                 keys: Mapping[str, Sequence[str]] | None = None):
    """The answer as one float per name, or an ``invalid`` :class:`Feedback`.

    Accepts a tuple, list or 1-D numpy array in order, or a dict keyed by the
    names (matched by :func:`angle_key`; ``keys`` adds other accepted keys per
    name).  Each value is read by :func:`read_number` (numeric strings too);
    infinite values are refused (every value here is finite).
    """
    count = len(names)
    form = (f"give {count} numbers ({', '.join(names)}), e.g. answer = {example}" if count != 1
            else f"give 1 number ({names[0]}) in a list, e.g. answer = {example}")
    if isinstance(answer, str):
        return invalid(exercise, f"you gave text ({shown(answer)}); {form} — numbers, not a string")
    if isinstance(answer, tuple) and hasattr(answer, "_asdict"):
        answer = answer._asdict()
    if isinstance(answer, Mapping):
        wanted = {name: {angle_key(name), *(angle_key(k) for k in (keys or {}).get(name, ()))}
                  for name in names}
        given = {}
        for k, v in answer.items():
            given.setdefault(angle_key(k), v)
        items = []
        for name in names:
            found = [given[k] for k in wanted[name] if k in given]
            if not found:
                return invalid(exercise, f"the dict has no key {name!r}; {form}")
            items.append(found[0])
    elif isinstance(answer, np.ndarray):
        if answer.ndim != 1:
            return invalid(exercise, f"you gave an array of shape {answer.shape}; {form} (a flat list)")
        items = answer.tolist()
    elif isinstance(answer, (list, tuple)):
        items = list(answer)
    elif is_number(answer):
        return invalid(exercise, f"you gave one number; {form}")
    elif hasattr(answer, "coefficients") or hasattr(answer, "position"):
        return invalid(exercise, "you gave a trajectory object; work the numbers out yourself "
                                 f"(that is what the checker does with the library) and {form}")
    else:
        got = "True/False" if isinstance(answer, (bool, np.bool_)) else f"a {type(answer).__name__}"
        return invalid(exercise, f"you gave {got}; {form}")
    if len(items) != count:
        extra = ""
        if names[0] == "a0" and len(items) == 6:
            extra = " (six numbers are a quintic's a0..a5; the cubic stops at a3)"
        elif names[0] == "a0" and len(items) == 3:
            extra = " (three numbers would be a quadratic: the cubic needs a3 as well)"
        return invalid(exercise, f"you gave {len(items)} values; {form}{extra}")
    out = []
    for name, item in zip(names, items):
        value, _ = read_number(item)
        if value is None:
            return invalid(exercise, f"{why_not(name, item)}; {form}")
        if math.isinf(value):
            return invalid(exercise, f"{name} is infinite; every value here is a finite number")
        out.append(value)
    return out
