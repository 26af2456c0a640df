"""How lecturekit writes a number for a student: one rule, everywhere.

A sentence, a table cell, a plot label and a checker's feedback all write a
value with :func:`number`, so one value always reads the same: 9.414 in the
replanning widget's sentence is 9.414 in its table too.

>>> [number(x) for x in (5, 5.0, 2 ** 0.5 + 8, 12.8284271, -1.5, -2.8125, 1 / 3, 0.1 + 0.2)]
['5', '5', '9.414', '12.828', '-1.5', '-2.8125', '0.333', '0.3']
>>> number(float("inf")), number(None), key((9.4142135, 5.0))
('∞', '?', '[9.414; 5]')
"""

from __future__ import annotations

import math

__all__ = ["number", "key", "DECIMALS"]

DECIMALS = 3  # the lecture writes √2 as 1.414


def number(x) -> str:
    """``x`` as the lecture would write it.

    A value with a short exact decimal form is written exactly (20, -1.5, 2.8125,
    0.28125: the lecture's coefficients and costs); any other is rounded to 3
    decimals with trailing zeros dropped (√2 + 8 is 9.414, 1/3 is 0.333; 3
    significant digits below 0.001, and 0 below 1e-12).  ``∞`` for infinity,
    ``?`` for no value.
    """
    if x is None:
        return "?"
    try:
        x = float(x)
    except OverflowError:  # an int beyond float range
        return "∞" if x > 0 else "-∞"
    except (TypeError, ValueError):
        return str(x)
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "∞" if x > 0 else "-∞"
    if abs(x) < 1e-12:  # rounding noise (a coefficient that is 0 on paper)
        return "0"
    exact = f"{x:.6g}"
    if float(exact) == x or abs(x) >= 1e15:  # short and exact, or too big to read digit by digit
        return exact
    if abs(x) < 10 ** -DECIMALS:
        return f"{x:.3g}"
    text = f"{x:.{DECIMALS}f}".rstrip("0").rstrip(".")
    return "0" if text == "-0" else text


def key(k) -> str:
    """A D* Lite key ``[k1; k2]``."""
    return f"[{number(k[0])}; {number(k[1])}]"
