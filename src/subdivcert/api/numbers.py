"""Exact algebraic numbers as the toolkit prints them: an irreducible integer
polynomial and a rational isolating interval.

:class:`AlgebraicNumber` is what an exact end of a parameter range is
(``omega_range``).  It reads as its decimal, then ``algebraic, degree d``, then
a short id (the same id in the CLI, ``--json`` and the API), and converts to
SymPy (``CRootOf``) and to flint (an ``arb`` ball, or ``fmpq`` when rational).

What is exact here: every digit printed by :meth:`AlgebraicNumber.decimal` is
proved by bisection with exact rational sign evaluations inside the isolating
interval (the polynomial changes sign there and has exactly one root in it, a
fact the engine proved and the checker re-proves with Sturm sequences).
"""
from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from functools import cached_property
from decimal import Decimal, ROUND_FLOOR, localcontext
from fractions import Fraction

COEFFICIENT_ORDER = "ascending"  # poly[k] is the coefficient of t^k (constant term first)


def _eval(poly, x: Fraction) -> Fraction:
    v = Fraction(0)
    for c in reversed(poly):
        v = v * x + c
    return v


def _sign(x) -> int:
    return (x > 0) - (x < 0)


def truncated_decimal(x: Fraction, digits: int) -> str:
    """``x`` cut (toward zero) to ``digits`` significant digits, no exponent for
    moderate magnitudes; ``"0"`` for 0."""
    if x == 0:
        return "0"
    with localcontext() as ctx:
        ctx.prec = digits
        ctx.rounding = ROUND_FLOOR
        d = Decimal(abs(x.numerator)) / Decimal(x.denominator)
    s = format(d, "e") if (d < Decimal("1e-6") or d >= Decimal("1e12")) else format(d, "f")
    return ("-" if x < 0 else "") + s


@dataclass(frozen=True)
class AlgebraicNumber:
    """The unique real root of ``poly`` (integer coefficients, constant term
    first, irreducible over Q) in the closed rational interval ``[lo, hi]``.

    >>> r = AlgebraicNumber((-1, 32, 1280), Fraction(1, 64), Fraction(1, 32))  # 1280 w^2 + 32 w - 1: DFH §4
    >>> r
    AlgebraicNumber(0.01811862178478…, algebraic, degree 2, id 39eec13d)
    >>> r.to_sympy()
    -1/80 + sqrt(6)/80
    >>> r.decimal(25)
    '0.01811862178478972622746605…'
    """

    poly: tuple
    lo: Fraction
    hi: Fraction
    variable: str = field(default="t", compare=False)

    def __post_init__(self):
        poly = tuple(int(c) for c in self.poly)
        while len(poly) > 1 and poly[-1] == 0:
            poly = poly[:-1]
        object.__setattr__(self, "poly", poly)
        object.__setattr__(self, "lo", Fraction(self.lo))
        object.__setattr__(self, "hi", Fraction(self.hi))
        if len(poly) < 2:
            raise ValueError("an algebraic number needs a polynomial of degree >= 1")
        if not self.lo <= self.hi:
            raise ValueError("isolating interval needs lo <= hi")
        a, b = _sign(_eval(poly, self.lo)), _sign(_eval(poly, self.hi))
        if not (a * b < 0 or (self.lo == self.hi and a == 0)):
            raise ValueError("the polynomial does not change sign on the isolating interval")

    # ------------------------------------------------------------ identity
    @property
    def degree(self) -> int:
        return len(self.poly) - 1

    @cached_property
    def index(self) -> int:
        """The root's place among the real roots of ``poly`` in increasing order
        (0-based; SymPy's ``CRootOf`` index), by an exact Sturm count below ``lo``."""
        below = sturm_count_below(self.poly, self.lo)  # distinct real roots < lo
        return below

    @property
    def id(self) -> str:
        """A short id: the first 8 hex digits of sha256 of the canonical polynomial
        and the root's index.  The same number has the same id wherever it is printed."""
        return short_id(self.poly, self.index)

    # ------------------------------------------------------------ numbers
    def enclosure(self, digits: int = 20) -> tuple[Fraction, Fraction]:
        """A rational interval ``[a, b]`` containing the root, of relative width
        below ``10**-digits`` (exact bisection)."""
        lo, hi = self.lo, self.hi
        if lo == hi:
            return lo, hi
        slo = _sign(_eval(self.poly, lo))
        scale = max(abs(lo), abs(hi))
        tol = (scale if scale else Fraction(1)) / Fraction(10) ** (digits + 1)
        while hi - lo > tol:
            mid = (lo + hi) / 2
            s = _sign(_eval(self.poly, mid))
            if s == 0:
                return mid, mid
            if s == slo:
                lo = mid
            else:
                hi = mid
        return lo, hi

    def decimal(self, digits: int = 15) -> str:
        """The root truncated toward zero to ``digits`` significant digits, every
        digit proved; ``…`` marks the truncation (absent when the root is that decimal)."""
        for extra in (3, 10, 30):
            a, b = self.enclosure(digits + extra)
            da, db = truncated_decimal(a, digits), truncated_decimal(b, digits)
            if a == b:  # a rational root hit exactly
                return da if Fraction(da) == a else da + "…"
            if da == db:
                return da + "…"
        return truncated_decimal(a, digits) + "…"  # pragma: no cover - a digit boundary at 10^-45

    def __float__(self) -> float:
        """A float near the root (an estimate, for plotting)."""
        a, b = self.enclosure(18)
        return float((a + b) / 2)

    # ------------------------------------------------------------ conversions
    def to_sympy(self):
        """``sympy.CRootOf(p, index)``; a ``sympy.Rational`` for degree 1, radicals
        for degree 2."""
        import sympy

        if self.degree == 1:
            return sympy.Rational(-self.poly[0], self.poly[1])
        t = sympy.Symbol(self.variable)
        expr = sum(sympy.Integer(c) * t ** k for k, c in enumerate(self.poly))
        if self.degree == 2:
            return sympy.rootof(expr, self.index, radicals=True)
        return sympy.CRootOf(expr, self.index)

    def to_flint(self):
        """``flint.fmpq`` when rational (degree 1); otherwise a ``flint.arb`` ball
        that contains the root, as narrow as flint's working precision allows
        (python-flint 0.9 has no exact real-algebraic type)."""
        import flint

        if self.degree == 1:
            return flint.fmpq(-self.poly[0], self.poly[1])
        digits = int(flint.ctx.prec * 0.30103) + 2
        a, b = self.enclosure(digits)
        return flint.arb(flint.fmpq(a.numerator, a.denominator)).union(flint.arb(flint.fmpq(b.numerator, b.denominator)))

    def minimal_polynomial(self):
        """The defining polynomial as a ``flint.fmpz_poly`` (irreducible over Q)."""
        import flint

        return flint.fmpz_poly(list(self.poly))

    # ------------------------------------------------------------ display
    def text(self, digits: int = 15) -> str:
        return f"{self.decimal(digits)} (algebraic, degree {self.degree}, id {self.id})"

    def __repr__(self) -> str:
        return f"AlgebraicNumber({self.text(13).replace(' (', ', ', 1).rstrip(')')})"

    def _repr_latex_(self) -> str:
        d = self.decimal(15).replace("…", r"\ldots")
        return f"${d}$ (algebraic, degree {self.degree}, id {self.id})"

    def to_json(self, decimal: str | None = None) -> dict:
        """The ``exact`` object of an END in ``subdivcert-range/2`` (``docs/json.md``);
        ``decimal`` defaults to 20 proved digits (truncated toward zero)."""
        return {"defining_poly": [str(c) for c in self.poly], "coefficient_order": COEFFICIENT_ORDER,
                "degree": self.degree, "id": self.id, "isolating": [str(self.lo), str(self.hi)],
                "decimal": decimal if decimal is not None else self.decimal(20).rstrip("…")}


def sturm_count_below(poly, x: Fraction) -> int:
    """The number of distinct real roots of ``poly`` (ascending integer
    coefficients) that are ``< x``: Sturm's theorem, exact over Q (flint)."""
    import flint

    p = flint.fmpq_poly([int(c) for c in poly])
    chain = [p, p.derivative()]
    while chain[-1].degree() > 0:
        r = chain[-2] % chain[-1]
        if r == 0:
            break
        chain.append(-r)

    def changes(signs):
        signs = [s for s in signs if s != 0]
        return sum(1 for a, b in zip(signs, signs[1:]) if a != b)

    xq = flint.fmpq(x.numerator, x.denominator)
    at_x = [_sign(Fraction(int(v.p), int(v.q))) for v in (q(xq) for q in chain)]
    at_minus_inf = [_sign(int(q.coeffs()[-1].p)) * (-1) ** q.degree() if q.degree() >= 0 else 0 for q in chain]
    return changes(at_minus_inf) - changes(at_x)


def short_id(poly, index: int) -> str:
    """8 hex digits naming the ``index``-th real root of ``poly`` (ascending integer coefficients)."""
    text = ",".join(str(int(c)) for c in poly) + f"#{index}"
    return hashlib.sha256(text.encode()).hexdigest()[:8]
