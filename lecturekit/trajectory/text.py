"""How trajectories write themselves: numbers, polynomials, equations and tables."""

from __future__ import annotations

import html
import unicodedata
from collections.abc import Sequence

from lecturekit._format import number
from lecturekit.trajectory.checks import _SUPERSCRIPT


def _width(text: str) -> int:
    """Printed width of ``text``: combining dots (θ̇, θ̈) take no column."""
    return sum(not unicodedata.combining(ch) for ch in text)


def _ljust(text: str, width: int) -> str:
    return text + " " * (width - _width(text))


def _text_table(rows: Sequence[Sequence[str]], right: bool) -> list[str]:
    """Lines of a plain-text table, columns two spaces apart."""
    widths = [max(_width(row[i]) for row in rows) for i in range(len(rows[0]))]
    lines = []
    for row in rows:
        cells = [
            " " * (w - _width(c)) + c if right else _ljust(c, w)
            for c, w in zip(row, widths, strict=True)
        ]
        lines.append("  ".join(cells).rstrip())
    return lines


def _html_table(head: Sequence[str], rows: Sequence[Sequence[str]], styles=None) -> str:
    """An HTML table; ``head`` is HTML already, the cells are escaped here."""
    styles = styles or [""] * len(rows)
    body = "".join(
        f"<tr{style}>" + "".join(f"<td>{html.escape(c)}</td>" for c in row) + "</tr>"
        for row, style in zip(rows, styles, strict=True)
    )
    header = "".join(f"<th>{h}</th>" for h in head)
    return f"<table><thead><tr>{header}</tr></thead><tbody>{body}</tbody></table>"


def fmt(value: float) -> str:
    """A number as every part of lecturekit writes it (:func:`lecturekit._format.number`)."""
    return number(value)


def _coefficient_texts(coefficients: Sequence[float], duration: float) -> list[str]:
    """a0, a1, ... as :func:`fmt` writes them, except that a coefficient below 1e-12 is
    written as itself, not 0, when its term a_k τ^k matters over the segment (above 1e-12
    of the largest term): rounding noise still reads 0, but the small a3 of a long move
    does not."""
    values = [float(c) for c in coefficients]
    terms = [abs(c) * float(duration) ** k if c else 0.0 for k, c in enumerate(values)]
    largest = max(terms, default=0.0)
    return [f"{c:.6g}" if c and abs(c) < 1e-12 and term > 1e-12 * largest else fmt(c)
            for c, term in zip(values, terms, strict=True)]


def poly_text(coefficients: Sequence[float], name: str, duration: float | None = None) -> str:
    """``θ(t) = 20 + 9 t² - 1.5 t³``.

    With the segment's ``duration``, a tiny coefficient whose term matters over the
    segment is written out (see :func:`_coefficient_texts`); without, it reads 0.
    """
    if duration is None:
        texts = [fmt(c) for c in coefficients]
    else:
        texts = _coefficient_texts(coefficients, duration)
    terms = []
    for power, (c, text) in enumerate(zip(coefficients, texts, strict=True)):
        if text == "0":
            continue
        magnitude = text.lstrip("-")
        variable = _power_text(power)
        if variable and magnitude == "1":
            magnitude = ""
        text = " ".join(p for p in (magnitude, variable) if p)
        terms.append(("-" if c < 0 else "+", text))
    if not terms:
        return f"{name}(t) = 0"
    first_sign, first = terms[0]
    body = ("-" if first_sign == "-" else "") + first
    body += "".join(f" {sign} {text}" for sign, text in terms[1:])
    return f"{name}(t) = {body}"



def _power_text(power: int) -> str:
    """'' for t⁰, 't', 't²', 't³', ..."""
    if power == 0:
        return ""
    return "t" if power == 1 else "t" + str(power).translate(_SUPERSCRIPT)


def _linear_text(terms: Sequence[tuple[float, str]]) -> str:
    """``16 a2 + 64 a3``; coefficient 1 is left out, negative ones are subtracted."""
    parts = []
    for i, (factor, name) in enumerate(terms):
        magnitude = fmt(abs(factor))
        text = name if magnitude == "1" else f"{magnitude} {name}"
        if i == 0:
            parts.append(("-" if factor < 0 else "") + text)
        else:
            parts.append(("- " if factor < 0 else "+ ") + text)
    return " ".join(parts) if parts else "0"


class _Text(str):
    """A string that a notebook shows as text (not as a quoted repr)."""

    def __repr__(self) -> str:
        return str(self)
