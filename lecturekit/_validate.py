"""Checks at the door: the one place where lecturekit turns bad input into an error.

Every public constructor and function checks its arguments with these before it
does any work.  Each check returns the value in the form the code wants (a
``float``, an ``int``, a ``bool``, a float array) or raises an
:class:`~lecturekit.errors.InvalidInputError` whose message names the
argument, shows the value and says how to fix it::

    tf = positive("tf", tf, "seconds", "give the duration of the move in seconds")

``fix`` is the advice, written as an instruction ("give ...", "pass ...").
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from typing import Any

import numpy as np

from lecturekit.errors import InvalidInputError

__all__ = [
    "is_real", "finite", "positive", "nonnegative", "finite_array", "choice",
    "integer", "boolean", "function", "shown",
]

#: the longest repr of a bad value put in a message
_SHOWN = 80


def shown(value: Any) -> str:
    """``repr(value)``, cut short for a message (a whole array would drown it)."""
    try:
        text = repr(value)
    except Exception:  # a broken __repr__ must not hide the real error
        text = f"<{type(value).__name__}>"
    return text if len(text) <= _SHOWN else text[: _SHOWN - 4] + " ..."


def is_real(value: Any) -> bool:
    """True for a real number (int, float, numpy scalar); False for a bool, a string, an array."""
    if isinstance(value, (bool, np.bool_)):
        return False
    if isinstance(value, numbers.Real):
        return True
    return isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf"


def _as_float(name: str, value: Any, fix: str) -> float:
    if not is_real(value):
        raise InvalidInputError(f"{name} must be a single finite number, got {shown(value)}; {fix}")
    try:
        return float(value)
    except OverflowError:  # an int beyond float range, e.g. 10**400
        raise InvalidInputError(
            f"{name} = {shown(value)} is too large to compute with; {fix}"
        ) from None


def finite(name: str, value: Any, fix: str) -> float:
    """``value`` as a finite float, or an error that names it."""
    number = _as_float(name, value, fix)
    if not math.isfinite(number):
        raise InvalidInputError(f"{name} must be a finite number, got {number!r}; {fix}")
    return number


def positive(name: str, value: Any, unit: str, fix: str) -> float:
    """``value`` as a finite float > 0, or an error that names it."""
    number = finite(name, value, fix)
    if number <= 0:
        raise InvalidInputError(f"{name} must be > 0 {unit}, got {number!r}; {fix}".replace("  ", " "))
    return number


def nonnegative(name: str, value: Any, fix: str, *, allow_inf: bool = False) -> float:
    """``value`` as a float >= 0 (``inf`` too when ``allow_inf``), or an error."""
    number = _as_float(name, value, fix)
    if math.isnan(number) or number < 0 or (number == math.inf and not allow_inf):
        allowed = "a number >= 0 (or inf)" if allow_inf else "a finite number >= 0"
        raise InvalidInputError(f"{name} must be {allowed}, got {number!r}; {fix}")
    return number


def finite_array(name: str, values: Any, fix: str, empty_ok: bool = False) -> np.ndarray:
    """``values`` as a float array of finite numbers, or an error naming the bad entry."""
    try:
        raw = np.asarray(values)
    except (TypeError, ValueError, OverflowError):
        raw = None
    if raw is not None and raw.size == 0 and empty_ok:
        return raw.astype(float)
    if raw is None or raw.dtype.kind not in "iuf" or raw.size == 0:
        raise InvalidInputError(
            f"{name} must be a non-empty array of numbers, got {shown(values)}; {fix}"
        )
    array = raw.astype(float)
    bad = np.flatnonzero(~np.isfinite(array))
    if bad.size:
        index = np.unravel_index(bad[0], array.shape)
        where = ", ".join(str(int(i)) for i in index)
        entry = f"{name}[{where}]" if array.ndim else name
        raise InvalidInputError(
            f"{name} must hold finite numbers, but {entry} = {float(array[index])!r}; {fix}"
        )
    return array


def choice(name: str, value: Any, choices: Sequence[str]) -> str:
    """``value`` if it is one of the strings ``choices``, else an error listing them."""
    if not isinstance(value, str) or value not in choices:
        valid = ", ".join(repr(c) for c in choices)
        raise InvalidInputError(f"unknown {name} {shown(value)}; choose one of {valid}")
    return value


def integer(name: str, value: Any, fix: str, *, minimum: int | None = None,
            maximum: int | None = None) -> int:
    """``value`` as an int (numpy integers too; never a bool or a float), within bounds."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Integral, np.integer)):
        raise InvalidInputError(f"{name} must be a whole number, got {shown(value)}; {fix}")
    number = int(value)
    if minimum is not None and number < minimum:
        raise InvalidInputError(f"{name} must be >= {minimum}, got {number}; {fix}")
    if maximum is not None and number > maximum:
        raise InvalidInputError(f"{name} must be <= {maximum}, got {number}; {fix}")
    return number


def boolean(name: str, value: Any, fix: str = "pass True or False") -> bool:
    """``value`` as a bool: only True/False (and numpy's) are accepted, never ``"no"`` or 0."""
    if not isinstance(value, (bool, np.bool_)):
        raise InvalidInputError(f"{name} must be True or False, got {shown(value)}; {fix}")
    return bool(value)


def function(name: str, value: Any, fix: str) -> Any:
    """``value`` if it can be called, else an error."""
    if not callable(value):
        raise InvalidInputError(f"{name} must be a function, got {shown(value)}; {fix}")
    return value


# ---------------------------------------------------------------------- added for the spaces and searches
def mapping(name: str, value: Any, fix: str, *, error: type = InvalidInputError) -> Any:
    """``value`` if it is a mapping (a dict), else an ``error`` that names it."""
    from collections.abc import Mapping

    if not isinstance(value, Mapping):
        raise error(f"{name} must be a dict, got {shown(value)}; {fix}")
    return value


def items(name: str, value: Any, fix: str, *, error: type = InvalidInputError) -> list:
    """``value`` -- a list, tuple, set, generator or array, never a string, a dict or a
    single number -- as a list, else an ``error`` that names it."""
    from collections.abc import Iterable, Mapping

    if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, Iterable) or (
            isinstance(value, np.ndarray) and value.ndim == 0):
        raise error(f"{name} must be a list, got {shown(value)}; {fix}")
    try:
        return list(value)
    except TypeError:  # an object that claims to be iterable but is not
        raise error(f"{name} must be a list, got {shown(value)}; {fix}") from None


def accepts(name: str, value: Any, n_args: int, fix: str, *,
            error: type = InvalidInputError) -> Any:
    """``value`` if it is a function that can be called with ``n_args`` positional
    arguments (checked on its signature, once), else an ``error``."""
    import inspect

    if not callable(value):
        raise error(f"{name} must be a function, got {shown(value)}; {fix}")
    try:
        signature = inspect.signature(value)
    except (TypeError, ValueError):  # a builtin without a signature: cannot tell, so trust it
        return value
    try:
        signature.bind(*([None] * n_args))
    except TypeError:
        args = "one argument" if n_args == 1 else f"{n_args} arguments"
        raise error(
            f"{name} must be a function of {args}, but {shown(value)} takes {signature}; {fix}"
        ) from None
    return value
