"""Why at least a cubic: which boundary conditions a polynomial of each degree can meet."""

from __future__ import annotations

import html
from collections.abc import Iterator, Sequence
from typing import NamedTuple

import numpy as np

from lecturekit._validate import items as _items
from lecturekit._validate import shown as _shown
from lecturekit.errors import InvalidInputError
from lecturekit.trajectory.checks import _SYMBOLS, _index, _largest_value, _move, _reach, _too_large
from lecturekit.trajectory.polynomial import PolynomialSegment, _derivative_factors
from lecturekit.trajectory.text import _html_table, _text_table, fmt, poly_text


# --------------------------------------------------------------------------
# why at least a cubic
# --------------------------------------------------------------------------
class ConditionCheck(NamedTuple):
    """One boundary condition of a fitted polynomial: wanted, got, and whether it holds."""

    condition: str
    required: float
    achieved: float
    residual: float
    holds: bool
    imposed: bool


class FitReport:
    """Which of the four rest-to-rest conditions a polynomial of one degree meets.

    Build it with :func:`fit_report`. ``conditions`` holds one
    :class:`ConditionCheck` per condition; ``failing`` those that fail;
    ``polynomial`` the fitted :class:`PolynomialSegment` (to plot it).
    """

    def __init__(self, degree: int, polynomial: PolynomialSegment, conditions, imposed: int):
        fix = "build it with fit_report(theta0, thetaf, tf, degree)"
        if not isinstance(polynomial, PolynomialSegment):
            raise InvalidInputError(
                f"polynomial must be a PolynomialSegment, got {_shown(polynomial)}; {fix}"
            )
        conditions = _items("conditions", conditions, fix)
        if not conditions or not all(isinstance(c, ConditionCheck) for c in conditions):
            raise InvalidInputError(
                f"conditions must be a non-empty list of ConditionCheck, got "
                f"{_shown(conditions)}; {fix}"
            )
        for name, value in (("degree", degree), ("imposed", imposed)):
            if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)) \
                    or value < 0:
                raise InvalidInputError(
                    f"{name} must be a whole number >= 0, got {_shown(value)}; {fix}"
                )
        degree, imposed = int(degree), int(imposed)
        self.degree = degree
        self.polynomial = polynomial
        self.coefficients = polynomial.coefficients
        self.conditions: tuple[ConditionCheck, ...] = tuple(conditions)
        self._imposed = imposed

    @property
    def failing(self) -> tuple[ConditionCheck, ...]:
        """The conditions that do not hold."""
        return tuple(c for c in self.conditions if not c.holds)

    @property
    def all_hold(self) -> bool:
        """True when every condition holds."""
        return not self.failing

    @property
    def verdict(self) -> str:
        """One sentence saying what the degree can and cannot do."""
        size = self.degree + 1
        have = f"{size} coefficient" + ("s" if size > 1 else "")
        wanted = len(self.conditions)
        if self.all_hold:
            return f"degree {self.degree}: all {wanted} conditions hold ({have} for {wanted} conditions)"
        names = ", ".join(c.condition for c in self.failing)
        return f"degree {self.degree}: fails {names} — {have} cannot meet {wanted} conditions"

    def _cells(self) -> list[list[str]]:
        return [
            [c.condition, fmt(c.required), fmt(c.achieved), fmt(c.residual),
             "yes" if c.holds else "NO", "imposed" if c.imposed else "not imposed"]
            for c in self.conditions
        ]

    _HEAD = ("condition", "required", "achieved", "residual", "holds", "")

    def __str__(self) -> str:
        lines = [
            f"{poly_text(self.coefficients, 'θ', self.polynomial.duration)}  (degree {self.degree}, "
            f"fitted to the first {self._imposed} conditions)"
        ]
        lines += ["  " + line for line in _text_table([self._HEAD] + self._cells(), right=False)]
        lines.append(self.verdict)
        return "\n".join(lines)

    __repr__ = __str__

    def _repr_html_(self) -> str:
        styles = ["" if c.holds else ' style="color:#b00"' for c in self.conditions]
        title = html.escape(poly_text(self.coefficients, "θ", self.polynomial.duration))
        table = _html_table(self._HEAD, self._cells(), styles)
        return (f"<div><p><b>{title}</b> (degree {self.degree})</p>{table}"
                f"<p>{html.escape(self.verdict)}</p></div>")


class FitComparison:
    """Fit reports for several degrees, shown one after the other (see :func:`why_cubic`)."""

    def __init__(self, reports: Sequence[FitReport]):
        fix = "build it with why_cubic() or from fit_report() results"
        self.reports: tuple[FitReport, ...] = tuple(_items("reports", reports, fix))
        if not all(isinstance(r, FitReport) for r in self.reports):
            raise InvalidInputError(
                f"reports must be a list of FitReport, got {_shown(self.reports)}; {fix}"
            )

    def __iter__(self) -> Iterator[FitReport]:
        return iter(self.reports)

    def __len__(self) -> int:
        return len(self.reports)

    def __getitem__(self, index: int) -> FitReport:
        return self.reports[_index(index, len(self.reports), "report")]

    @property
    def failing(self) -> dict[int, list[str]]:
        """Degree → names of the conditions it fails."""
        return {r.degree: [c.condition for c in r.failing] for r in self.reports}

    def __str__(self) -> str:
        return "\n\n".join(str(r) for r in self.reports)

    __repr__ = __str__

    def _repr_html_(self) -> str:
        return "".join(r._repr_html_() for r in self.reports)


def fit_report(
    theta0: float,
    thetaf: float,
    tf: float,
    degree: int,
    v0: float = 0.0,
    vf: float = 0.0,
) -> FitReport:
    """Fit a polynomial of one degree to the move and report which conditions hold.

    The conditions, in order of priority, are θ(0) = θ0, θ(tf) = θf,
    θ̇(0) = v0, θ̇(tf) = vf. A polynomial of degree d has d + 1 coefficients;
    it is fitted exactly to the first d + 1 conditions (all four, by minimum-
    norm least squares, when d > 3) and checked against all four. So a line
    meets the positions but not the velocities, a quadratic misses
    θ̇(tf), and the cubic meets all four: the lecture's "at least cubic".

    Parameters
    ----------
    theta0, thetaf : float
        Start and goal angles in degrees.
    tf : float
        Duration in seconds, > 0.
    degree : int
        0 to 9.
    v0, vf : float, optional
        Required start and end velocities in deg/s.

    Returns
    -------
    FitReport

    Examples
    --------
    >>> report = fit_report(20, 68, 4, degree=1)
    >>> [c.condition for c in report.failing]
    ['θ̇(0) = 0', 'θ̇(4) = 0']
    >>> report.failing[0].residual
    12.0
    >>> fit_report(20, 68, 4, degree=3).all_hold
    True
    """
    theta0, thetaf, duration, v0, vf = _move(theta0, thetaf, tf, v0, vf)
    whole = isinstance(degree, (int, np.integer)) and not isinstance(degree, bool)
    if not whole or not 0 <= degree <= 9:
        raise InvalidInputError(
            f"degree must be a whole number from 0 to 9, got {degree!r}; try 1, 2 or 3"
        )
    degree = int(degree)
    wanted = [(0, 0.0, theta0), (0, duration, thetaf), (1, 0.0, v0), (1, duration, vf)]
    size = degree + 1
    # solve in s = t / tf (well conditioned), then a_j = b_j / tf**j
    rows = np.array([_derivative_factors(order, tau / duration, size) for order, tau, _ in wanted])
    targets = np.array([value * duration**order for order, _, value in wanted])
    imposed = min(size, len(wanted))
    if size <= len(wanted):
        scaled = np.linalg.solve(rows[:size], targets[:size])
    else:
        scaled = np.linalg.lstsq(rows, targets, rcond=None)[0]
    with np.errstate(all="ignore"):
        coefficients = scaled / duration ** np.arange(size)
    bound = _largest_value(coefficients, duration)
    if _too_large(bound):
        raise InvalidInputError(
            f"fit_report(theta0={theta0!r}, thetaf={thetaf!r}, tf={duration!r}, degree={degree}, "
            f"v0={v0!r}, vf={vf!r}) would reach values {_reach(bound)}; give smaller angles and "
            "velocities"
        )
    polynomial = PolynomialSegment(coefficients, duration)
    scale = 1.0 + max(abs(theta0), abs(thetaf), abs(v0) * duration, abs(vf) * duration)
    checks = []
    for i, (order, tau, value) in enumerate(wanted):
        achieved = float(polynomial._evaluate(np.array([tau]), order)[0])
        residual = achieved - value
        tolerance = 1e-9 * scale / (duration if order else 1.0)
        checks.append(ConditionCheck(
            f"{_SYMBOLS[order]}({fmt(tau)}) = {fmt(value)}", value, achieved, residual,
            abs(residual) <= tolerance, i < imposed,
        ))
    return FitReport(degree, polynomial, checks, imposed)


def why_cubic(
    theta0: float = 20.0, thetaf: float = 68.0, tf: float = 4.0, degrees: Sequence[int] = (1, 2, 3)
) -> FitComparison:
    """The lecture's argument for a cubic: fit degrees 1, 2, 3 and compare.

    Parameters
    ----------
    theta0, thetaf, tf : float, optional
        The move (default: the lecture's 20° → 68° in 4 s), from rest to rest.
    degrees : sequence of int, optional
        Degrees to compare.

    Returns
    -------
    FitComparison

    Examples
    --------
    >>> why_cubic().failing
    {1: ['θ̇(0) = 0', 'θ̇(4) = 0'], 2: ['θ̇(4) = 0'], 3: []}
    """
    fix = "give a list of degrees from 0 to 9, e.g. (1, 2, 3)"
    degrees = _items("degrees", degrees, fix)
    if not degrees:
        raise InvalidInputError(f"degrees is empty; {fix}")
    return FitComparison([fit_report(theta0, thetaf, tf, d) for d in degrees])
