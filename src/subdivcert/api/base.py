"""What every result object of the Python API shares: immutability, a readable
``__repr__``, ``text()`` (what the CLI prints), ``to_json()`` (what the CLI's
``--json`` prints), and Jupyter displays (``_repr_html_``, ``_repr_latex_``)."""
from __future__ import annotations

import html
from fractions import Fraction

from ..certificates import json_text


class Result:
    """Base of the API's result objects (frozen dataclasses).

    Subclasses implement ``text()``, ``to_json()``, ``summary()`` (one line) and
    optionally ``_rows()`` (label, value) for the HTML table and ``latex()``.
    """

    def text(self) -> str:  # pragma: no cover - abstract
        raise NotImplementedError

    def to_json(self) -> dict:  # pragma: no cover - abstract
        raise NotImplementedError

    def summary(self) -> str:  # pragma: no cover - abstract
        raise NotImplementedError

    def json_text(self) -> str:
        """``to_json()`` as the CLI writes it (sorted keys, one trailing newline)."""
        return json_text(self.to_json())

    def __str__(self) -> str:
        return self.text()

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.summary()})"

    def _rows(self) -> list[tuple[str, str]]:
        return []

    def _repr_html_(self) -> str:
        rows = "".join(f"<tr><th style='text-align:left'>{html.escape(k)}</th><td style='text-align:left'>{html.escape(v)}</td></tr>"
                       for k, v in self._rows())
        return (f"<div><b>{html.escape(type(self).__name__)}</b>: {html.escape(self.summary())}"
                + (f"<table>{rows}</table>" if rows else "") + "</div>")

    def latex(self) -> str:
        return r"\text{" + latex_text(self.summary()) + "}"

    def _repr_latex_(self) -> str:
        return "$" + self.latex() + "$"


def latex_rational(q) -> str:
    """``\\frac{p}{q}`` (or ``p``) for an exact rational."""
    q = Fraction(q)
    if q.denominator == 1:
        return str(q.numerator)
    sign = "-" if q < 0 else ""
    return rf"{sign}\frac{{{abs(q.numerator)}}}{{{q.denominator}}}"


def latex_text(s: str) -> str:
    """Escape plain text for ``\\text{...}``."""
    repl = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "#": r"\#", "_": r"\_", "{": r"\{", "}": r"\}",
            "^": r"\^{}", "~": r"\~{}", "…": r"\ldots{}"}
    return "".join(repl.get(ch, ch) for ch in s)
