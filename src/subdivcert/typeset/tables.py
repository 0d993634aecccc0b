"""A generated CSV's LaTeX twin: typed columns, one number format per column, long tables.

A :class:`Table` says, for one CSV in ``generated/``, what its LaTeX twin looks
like: a heading in words, a caption, and one :class:`Col` per printed column.
Each column has one *kind*, and so one number format for all its cells:

``text``      escaped text;                ``prose``    ledger-style text with math (:func:`..math.prose`);
``tex``       trusted LaTeX (labels written in this package);
``int``       an integer, true minus sign; ``rational`` ``p/q``;
``decimal``   the CSV's digits, unchanged; ``sig:N``    rounded to N significant digits (display only);
``pad:N``     the CSV's digits, zeros appended to N decimals (exact);
``sci:N``     scientific, N significant digits (estimates);
``formula``   SymPy's ``latex()``;         ``gamma``    ``C^{k}``;
``bool``      yes / no;                    ``status``   a ledger status, in sans serif.

A column may instead give ``cell(row) -> LaTeX`` for cells built from several CSV
columns (an interval, an algebraic end).  Algebraic numbers are printed as
"the root of P_k near 0.0307742588541 (degree 13, App.)": the cell links to the
appendix entry, which :meth:`Table.algebraic` lists (polynomial and isolating
interval), so the report can print every polynomial once.

The twin is a pure function of the CSV text (:func:`render`), so it can be
rebuilt from committed data without recomputing anything.
"""
from __future__ import annotations

import csv
import io
import re
from dataclasses import dataclass, field
from decimal import ROUND_HALF_EVEN, Decimal, localcontext
from fractions import Fraction
from typing import Callable, Optional

from . import math as M


@dataclass(frozen=True)
class Col:
    key: str
    head: str
    kind: str = "text"
    align: str = "l"
    cell: Optional[Callable[[dict], str]] = None


@dataclass(frozen=True)
class Alg:
    """An algebraic number of a table: the real root of ``coeffs`` (integers, ascending powers of
    ``var``) in the rational interval ``[lo, hi]``, printed to ``digits``."""
    label: str
    name: str
    coeffs: tuple
    lo: Fraction
    hi: Fraction
    digits: str
    var: str = "t"
    where: str = ""
    source: str = ""  # where the coefficients are stored exactly (LaTeX)

    @property
    def degree(self) -> int:
        return len(self.coeffs) - 1


@dataclass(frozen=True)
class Table:
    stem: str
    title: str          # a heading in words (LaTeX)
    caption: str        # LaTeX
    cols: tuple
    long: bool = False  # longtable (breaks across pages)
    appendix: bool = False
    rows: Optional[Callable[[list], list]] = None  # select / reorder rows before printing
    algebraic: Callable[[list], list] = field(default=lambda rows: [])
    body: Optional[Callable[[list], str]] = None   # a custom body (e.g. the grid of CLLY Table 4)
    fontsize: str = r"\small"
    stretch: float = 1.0  # \arraystretch (taller rows for tables of fractions)


def read_csv(text: str) -> list[dict]:
    return [dict(r) for r in csv.DictReader(io.StringIO(text))]


# ------------------------------------------------------------------ cells
def sig(s: str, n: int) -> str:
    """The decimal string ``s`` rounded to ``n`` significant digits (half-even), trailing zeros kept."""
    d = Decimal(s.strip())
    if d == 0:
        return "0"
    with localcontext() as c:
        c.prec = n
        c.rounding = ROUND_HALF_EVEN
        r = +d
    e = r.adjusted()
    q = Decimal(1).scaleb(e - n + 1)
    out = format(r.quantize(q), "f")
    return out


def pad(s: str, decimals: int) -> str:
    """``s`` with trailing zeros up to ``decimals`` decimals (exact: digits are only added, never rounded)."""
    s = s.strip()
    if not re.fullmatch(r"[-+]?\d+(\.\d*)?", s):
        return M.decimal(s)
    intpart, _, frac = s.partition(".")
    return intpart + "." + frac.ljust(decimals, "0") if len(frac) < decimals else s


def cell(kind: str, v) -> str:
    """One cell of a column of ``kind`` (see the module docstring)."""
    v = "" if v is None else str(v)
    if v.strip() == "":
        return ""
    base, _, arg = kind.partition(":")
    if base == "text":
        return M.tex_text_plain(v)
    if base == "tex":
        return v
    if base == "prose":
        return M.prose(v)
    if base == "int":
        return f"${int(v)}$"
    if base == "rational":
        return f"${M.rational(Fraction(v))}$"
    if base == "decimal":
        return f"${M.decimal(v)}$"
    if base == "pad":
        return f"${pad(v, int(arg))}$"
    if base == "sig":
        return f"${sig(v, int(arg))}$"
    if base == "sci":
        return f"${M.sci(float(v), int(arg or 3))}$"
    if base == "formula":
        f = M.formula(v)
        return rf"$\displaystyle {f}$" if f is not None else M.prose(v)
    if base == "gamma":
        return f"$C^{{{int(str(v).replace('C^', ''))}}}$"
    if base == "bool":
        return {"true": "yes", "false": "no"}.get(v.strip().lower(), M.tex_text_plain(v))
    if base == "status":
        return r"\textsf{" + M.tex_text_plain(v) + "}"
    if base == "math":
        return "$" + M.math_piece(v) + "$"
    raise ValueError(f"unknown column kind {kind!r}")


_ROOT = re.compile(r"^root of (?P<poly>.+?) in \[(?P<lo>[-0-9/]+), (?P<hi>[-0-9/]+)\] = (?P<dec>[-0-9.]+)")


def parse_root(s: str):
    """``(coeffs, lo, hi, decimal)`` of ``"root of (c0)*t^0+(c1)*t^1+... in [lo, hi] = d..."``, else None."""
    m = _ROOT.match(s.strip())
    if not m:
        return None
    terms = re.findall(r"\((-?\d+)\)\*t\^(\d+)", m.group("poly"))
    if not terms:
        return None
    deg = max(int(k) for _, k in terms)
    coeffs = [0] * (deg + 1)
    for c, k in terms:
        coeffs[int(k)] = int(c)
    return tuple(coeffs), Fraction(m.group("lo")), Fraction(m.group("hi")), m.group("dec")


def root_cell(alg: Alg, shown_digits: int = 13) -> str:
    """"root of P near 0.0307742588541 (degree 13)" with a link to the appendix entry; a root of a
    degree-1 polynomial is the rational it is."""
    if alg.degree == 1:
        c0, c1 = alg.coeffs
        return f"${M.rational(Fraction(-c0, c1))}$ (exact)"
    d = alg.digits.rstrip(".")
    neg = d.startswith("-")
    digits = d.lstrip("-")
    intpart, _, frac = digits.partition(".")
    short = (("-" if neg else "") + intpart + ("." + frac[:shown_digits] if frac else ""))
    return (r"root of \hyperref[%s]{$%s$} near $%s$ (degree %d)" % (alg.label, alg.name, short, alg.degree))


def degenerate_cell() -> str:
    return r"$0$ (open)"


# ------------------------------------------------------------------ rendering
def _header(t: Table) -> str:
    return " & ".join(c.head for c in t.cols) + r" \\"


def _rows_tex(t: Table, rows: list) -> list[str]:
    out = []
    for r in rows:
        cells = [(c.cell(r) if c.cell else cell(c.kind, r.get(c.key, ""))) for c in t.cols]
        out.append(" & ".join(cells) + r" \\")
    return out


def render(t: Table, csv_text: str, name: str | None = None) -> str:
    """The LaTeX twin of one CSV (a ``table`` float, or a ``longtable``), labelled ``tab:<name>``
    (``name`` defaults to the CSV stem; ``_`` becomes ``-``)."""
    rows = read_csv(csv_text)
    if t.rows is not None:
        rows = t.rows(rows)
    label = "tab:" + (name or t.stem).replace("_", "-")
    colspec = "@{}" + "".join(c.align for c in t.cols) + "@{}"
    head = [f"% LaTeX twin of generated/{t.stem}.csv, written by subdivcert.typeset (do not edit)"]
    stretch = r"\renewcommand{\arraystretch}{%s}" % t.stretch if t.stretch != 1.0 else ""
    if t.body is not None:
        return "\n".join(head + [r"\begin{table}[htbp]", r"\centering" + t.fontsize, r"\caption{" + t.caption + "}",
                                 r"\label{" + label + "}", t.body(rows), r"\end{table}"]) + "\n"
    if t.long:
        n = len(t.cols)
        lines = head + [r"\begingroup" + t.fontsize + stretch, r"\begin{longtable}{" + colspec + "}",
                        r"\caption{" + t.caption + r"}\label{" + label + r"}\\", r"\toprule", _header(t), r"\midrule",
                        r"\endfirsthead",
                        r"\multicolumn{%d}{@{}l}{\emph{(continued)}}\\" % n, r"\toprule", _header(t), r"\midrule", r"\endhead",
                        r"\midrule", r"\multicolumn{%d}{r@{}}{\emph{(continued on the next page)}}\\" % n, r"\endfoot",
                        r"\bottomrule", r"\endlastfoot"]
        lines += _rows_tex(t, rows)
        lines += [r"\end{longtable}", r"\endgroup"]
        return "\n".join(lines) + "\n"
    lines = head + [r"\begin{table}[htbp]", r"\centering" + t.fontsize + stretch, r"\caption{" + t.caption + "}", r"\label{" + label + "}",
                    r"\begin{tabular}{" + colspec + "}", r"\toprule", _header(t), r"\midrule"]
    lines += _rows_tex(t, rows)
    lines += [r"\bottomrule", r"\end{tabular}", r"\end{table}"]
    return "\n".join(lines) + "\n"


PRINT_DIGITS = 40  # polynomials whose coefficients have at most this many digits are printed in full


def algebraic_tex(algs: list, max_digits: int = PRINT_DIGITS) -> str:
    """The appendix of algebraic numbers: one longtable row per number (name, where it is printed,
    degree, size of the coefficients, certified digits), then every polynomial small enough to print.

    A polynomial whose largest coefficient has more than ``max_digits`` digits (CLLY Table 4 has
    coefficients of up to ~260 digits: 400,000 digits in all) is not printed: its row says where the
    CSV and the certificate hold it exactly, with its isolating interval."""
    algs = [a for a in algs if a.degree > 1]  # a root of a linear polynomial is printed as the rational it is
    if not algs:
        return r"\emph{No algebraic numbers in the tables of this build.}" + "\n"
    out = [r"\begingroup\footnotesize",
           r"\begin{longtable}{@{}l>{\raggedright\arraybackslash}p{4.6cm}rr>{\raggedright\arraybackslash}p{5.2cm}@{}}",
           r"\toprule number & printed in & degree & digits & its root (certified digits) \\ \midrule \endhead",
           r"\bottomrule \endfoot"]
    small = []
    for a in algs:
        width = max(len(str(abs(c))) for c in a.coeffs)
        if width <= max_digits:
            small.append(a)
            target = r"\hyperlink{%s:poly}{$%s$}" % (a.label, a.name)
        else:
            target = f"${a.name}$"
        out.append(r"\phantomsection\label{%s}%s & %s & %d & %d & $%s\ldots$ \\"
                   % (a.label, target, a.where, a.degree, width, _brk(a.digits.rstrip("."))))
    out += [r"\end{longtable}", r"\endgroup"]
    out.append(r"\par The coefficients of the polynomials with more than %d-digit coefficients, and their isolating "
               r"intervals, are in the CSV columns and certificates named below the list of printed polynomials." % max_digits)
    out.append(r"\subsection*{Polynomials printed in full}")
    for a in small:
        out.append(r"\par\smallskip\noindent\hypertarget{%s:poly}{}{\raggedright\small $%s$;\par}\noindent{\small the root in $[%s,\ %s]$.}"
                   % (a.label, _poly_inline(a), _brk(M.rational(a.lo)), _brk(M.rational(a.hi))))
    sources = sorted({a.source for a in algs if a.source and a not in small})
    if sources:
        out.append(r"\subsection*{Where the other polynomials are stored}")
        out.append(r"\begin{itemize}\footnotesize" + "".join(r"\item " + s for s in sources) + r"\end{itemize}")
    return "\n".join(out) + "\n"


def _brk(q: str) -> str:
    """A long rational with break points after every 20 digits (inline math)."""
    return re.sub(r"(\d{20})(?=\d)", r"\1\\allowbreak ", q)


def _poly_inline(a: Alg) -> str:
    """``P(x) = c_d x^d + ... + c_0``, highest degree first; inline math breaks after each + or -."""
    var = M.GREEK.get(a.var, a.var)
    terms = []
    for k in range(a.degree, -1, -1):
        c = a.coeffs[k]
        if c == 0:
            continue
        mon = "" if k == 0 else (var if k == 1 else f"{var}^{{{k}}}")
        mag = "" if (mon and abs(c) == 1) else str(abs(c))
        terms.append(("-" if c < 0 else "+", mag + (r"\," if mag and mon else "") + mon))
    body = " ".join(f"{sg} {t}" for sg, t in terms)
    body = body[2:] if body.startswith("+ ") else body
    return f"{a.name}({var}) = {body} = 0"
