"""What the trajectory widgets accept from their boxes: numbers typed as text, and their ranges.

:func:`parse_numbers` reads ``"20, 50, 68"``; :func:`check_limit` and
:func:`check_via` refuse values the library would take but no plot can show
(:data:`LIMITS`), each with a message that names the value and the range.
"""

from __future__ import annotations

import math
import re
from typing import Any

from lecturekit._validate import is_real, shown
from lecturekit.errors import InvalidInputError

__all__ = ["parse_numbers", "check_limit", "check_via", "LIMITS", "MAX_VIA_POINTS"]

_NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?")

#: What the explorer plots: ``{setting: (lowest, highest, unit)}``.  The library
#: takes any finite value, but a move of 1e120 s or 1e-200 s has coefficients
#: no float holds and no plot can show; a value outside is refused with this range.
LIMITS = {
    "theta0": (-36000.0, 36000.0, "deg"),
    "thetaf": (-36000.0, 36000.0, "deg"),
    "tf": (0.001, 10000.0, "s"),
    "v0": (-1e6, 1e6, "deg/s"),
    "vf": (-1e6, 1e6, "deg/s"),
}
#: The most via points the editor plans (each is a row of the table).
MAX_VIA_POINTS = 100
_WHAT = {"theta0": "start angle", "thetaf": "goal angle", "tf": "duration", "v0": "start velocity",
         "vf": "end velocity"}


def check_limit(name: str, value: Any) -> None:
    """Refuse a finite ``value`` outside :data:`LIMITS`; anything else is left to the library.

    (The library's own message says what is wrong with a string, NaN, inf or
    ``tf <= 0``.)
    """
    if name not in LIMITS or not is_real(value):
        return
    try:
        number = float(value)
    except OverflowError:
        return
    low, high, unit = LIMITS[name]
    if not math.isfinite(number) or (name == "tf" and number <= 0) or low <= number <= high:
        return
    raise InvalidInputError(
        f"{name} = {number:g} {unit} is out of range: the explorer plots a {_WHAT[name]} from "
        f"{low:g} to {high:g} {unit}; type a value in that range")


def check_via(angles: list[float], times: list[float]) -> None:
    """Refuse via points the plot cannot show (too many, out of :data:`LIMITS`, too close in time)."""
    for name, values in (("angles", angles), ("times", times)):
        if len(values) > MAX_VIA_POINTS:
            raise InvalidInputError(
                f"{name} has {len(values)} values; the editor plans at most {MAX_VIA_POINTS} "
                "via points")
    low, high, unit = LIMITS["theta0"]
    for i, a in enumerate(angles, start=1):
        if math.isfinite(a) and not low <= a <= high:
            raise InvalidInputError(
                f"angles: {a:g} (entry {i}) is out of range: the explorer plots angles from "
                f"{low:g} to {high:g} {unit}")
    shortest, longest, _ = LIMITS["tf"]
    for i, t in enumerate(times, start=1):
        if math.isfinite(t) and abs(t) > longest:
            raise InvalidInputError(
                f"times: {t:g} (entry {i}) is out of range: the explorer plots times from "
                f"{-longest:g} to {longest:g} s")
    steps = [b - a for a, b in zip(times, times[1:])]
    if all(math.isfinite(d) and d > 0 for d in steps):  # otherwise the library explains
        for i, d in enumerate(steps, start=1):
            if d < shortest:
                raise InvalidInputError(
                    f"times: segment {i} lasts {d:g} s; the explorer plots segments of at least "
                    f"{shortest:g} s")


def parse_numbers(text: str, name: str) -> list[float]:
    """Numbers from a comma- (or space-) separated text box.

    Parameters
    ----------
    text : str
        E.g. ``"20, 50, 68"``.
    name : str
        What the numbers are, for the message (``"angles"``, ``"times"``).

    Returns
    -------
    list of float

    Raises
    ------
    InvalidInputError
        An entry that is not a number, or no numbers at all.

    Examples
    --------
    >>> parse_numbers("20, 50, 68", "angles")
    [20.0, 50.0, 68.0]
    >>> parse_numbers("0 2 4.5", "times")
    [0.0, 2.0, 4.5]
    >>> parse_numbers("20, x", "angles")
    Traceback (most recent call last):
    ...
    lecturekit.errors.InvalidInputError: angles: 'x' (entry 2) is not a number; ...
    """
    if not isinstance(text, str):
        raise InvalidInputError(f"{name} must be text such as '20, 50, 68', got {shown(text)}")
    if len(text) > 20 * MAX_VIA_POINTS:
        raise InvalidInputError(
            f"{name} is {len(text)} characters long; type at most {MAX_VIA_POINTS} numbers")
    parts = [p for p in re.split(r"[,;\s]+", text.strip()) if p]
    if not parts:
        raise InvalidInputError(
            f"{name} is empty; type numbers separated by commas, e.g. '20, 50, 68'")
    numbers = []
    for index, part in enumerate(parts, start=1):
        if not _NUMBER.fullmatch(part):
            raise InvalidInputError(
                f"{name}: {part!r} (entry {index}) is not a number; "
                "type numbers separated by commas, e.g. '20, 50, 68'")
        numbers.append(float(part))
    return numbers
