"""Exact real algebraic numbers as the certificates write them, and exact comparison of two.

A certificate names an exact endpoint by a defining polynomial ``p`` (rational
coefficients, lowest degree first) and a rational isolating interval
``[lo, hi]`` that holds exactly one real root of ``p``.  Two such records may
name the same number with different polynomials (a multiple, another factor
order, a non-monic scaling) or different intervals (a refinement): the diff
calls that a *representation* change, not a value change.  Everything here is
exact (``Fraction`` and Sturm sequences); no float decides anything.

**Same number** (:func:`same_number`).  Let ``a`` be the root of ``p`` in
``I = [lo, hi]`` and ``b`` the root of ``q`` in ``J``.  Then ``a == b`` iff
``K = I ∩ J`` is not empty and ``g = gcd(p, q)`` has a root in ``K``.
Proof: a root ``c`` of ``g`` in ``K`` is a root of ``p`` in ``I``, so ``c = a``
(``I`` isolates), and likewise ``c = b``; conversely ``a = b`` is a common root,
so a root of ``g``, and lies in ``I ∩ J``.  Precondition (checked when an
:class:`AlgebraicNumber` is built, by Sturm counting): each interval isolates
exactly one root of its polynomial.

**Order and distance** (:func:`difference`).  Two different numbers are
separated by bisecting their isolating intervals (a sign change of the
square-free part, which has a simple root there) until they are disjoint and
the enclosure ``b - a ∈ [J.lo - I.hi, J.hi - I.lo]`` is relatively narrow.
The enclosure is proved; its width only decides how many digits are printed.

Polynomial arithmetic is exact ``flint.fmpq_poly`` (gcd, square-free part, the Sturm
sequence; Sturm 1829, e.g. Basu-Pollack-Roy, *Algorithms in Real Algebraic Geometry*,
Thm 2.50).  The checker has its own standard-library Sturm counting (``checker.tpoly``);
this module is on the toolkit side and uses FLINT because a diff may meet hundreds of
degree-13 endpoints with 150-digit coefficients (Fraction Euclid: 0.2 s each; FLINT: 7 ms).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Optional, Sequence

import flint

MAX_BISECTIONS = 4000  # per number; two different algebraic numbers separate long before (a hang guard)


class NotIsolated(ValueError):
    """The interval does not hold exactly one root of the polynomial (a malformed record)."""


def _fq(x: Fraction) -> "flint.fmpq":
    return flint.fmpq(x.numerator, x.denominator)


def _qpoly(p: Sequence[Fraction]) -> "flint.fmpq_poly":
    return flint.fmpq_poly([_fq(Fraction(c)) for c in p])


def _squarefree(f: "flint.fmpq_poly") -> "flint.fmpq_poly":
    g = f.gcd(f.derivative())
    return f if g.degree() < 1 else f // g


def _sign(f: "flint.fmpq_poly", x: Fraction) -> int:
    v = f(_fq(x))
    return (v > 0) - (v < 0)


def _sturm(sq: "flint.fmpq_poly") -> list:
    """The Sturm sequence ``sq, sq', -rem, ...`` of a square-free polynomial of degree >= 1."""
    seq = [sq, sq.derivative()]
    while seq[-1].degree() > 0:
        seq.append(-(seq[-2] % seq[-1]))
    return seq


def _variations(seq: list, x: Fraction) -> int:
    s = [v for v in (_sign(q, x) for q in seq) if v]
    return sum(1 for a, b in zip(s, s[1:]) if a != b)


def count_roots(f: "flint.fmpq_poly", a: Fraction, b: Fraction) -> int:
    """Exactly: the number of distinct real roots of ``f`` (not zero) in the closed ``[a, b]``, ``a <= b``.

    For square-free ``sq`` with Sturm sequence ``seq``, ``V(a) - V(b)`` counts the roots in
    ``(a, b]`` (V is right-continuous at a simple root), plus one if ``a`` is a root."""
    assert f != 0 and a <= b
    if f.degree() < 1:
        return 0
    sq = _squarefree(f)
    seq = _sturm(sq)
    return _variations(seq, a) - _variations(seq, b) + (1 if _sign(sq, a) == 0 else 0)


@dataclass(frozen=True)
class AlgebraicNumber:
    """The unique real root of ``poly`` in the closed interval ``[lo, hi]``.

    ``poly`` is the polynomial as recorded (lowest degree first).  A rational
    ``q`` is ``AlgebraicNumber.rational(q)`` (``poly = t - q``, ``lo = hi = q``).
    Build with :meth:`from_record` or :meth:`rational`: they check the
    precondition (exactly one root of ``poly`` in ``[lo, hi]``).
    """

    poly: tuple[Fraction, ...]
    lo: Fraction
    hi: Fraction
    sq: object = field(default=None, compare=False, repr=False)  # square-free part of poly (fmpq_poly, cached)

    @staticmethod
    def rational(q) -> "AlgebraicNumber":
        q = Fraction(q)
        return AlgebraicNumber((-q, Fraction(1)), q, q, _qpoly([-q, Fraction(1)]))

    @staticmethod
    def from_record(poly: Sequence, lo, hi) -> "AlgebraicNumber":
        """Check and build; raises :class:`NotIsolated` unless ``[lo, hi]`` isolates one root."""
        p = [Fraction(c) for c in poly]
        while p and p[-1] == 0:
            p.pop()
        lo, hi = Fraction(lo), Fraction(hi)
        if len(p) < 2:
            raise NotIsolated("the defining polynomial is constant")
        if lo > hi:
            raise NotIsolated(f"empty isolating interval [{lo}, {hi}]")
        sq = _squarefree(_qpoly(p))
        n = count_roots(sq, lo, hi)
        if n != 1:
            raise NotIsolated(f"the isolating interval holds {n} roots of the defining polynomial, not 1")
        return AlgebraicNumber(tuple(p), lo, hi, sq)

    def exact_rational(self) -> Optional[Fraction]:
        """The number itself when it is rational and already pinned down (``lo == hi``, a linear
        polynomial, or a recorded end that is the root); else ``None`` (it may still be rational)."""
        if self.lo == self.hi:
            return self.lo
        if len(self.poly) == 2:
            return -self.poly[0] / self.poly[1]
        for x in (self.lo, self.hi):
            if _sign(self.sq, x) == 0:
                return x
        return None

    def refined(self, steps: int = 1) -> "AlgebraicNumber":
        """The same number with its interval halved ``steps`` times (exact bisection)."""
        q = self.exact_rational()
        if q is not None:
            return AlgebraicNumber.rational(q) if (self.lo, self.hi) != (q, q) else self
        lo, hi = self.lo, self.hi
        s_lo = _sign(self.sq, lo)  # the root is simple in sq and interior: sq changes sign on [lo, hi]
        for _ in range(steps):
            m = (lo + hi) / 2
            v = _sign(self.sq, m)
            if v == 0:
                return AlgebraicNumber(self.poly, m, m, self.sq)
            if v == s_lo:
                lo = m
            else:
                hi = m
        return AlgebraicNumber(self.poly, lo, hi, self.sq)

    def narrowed(self, rel: Fraction) -> "AlgebraicNumber":
        """Refined until ``hi - lo <= rel * max(|lo|, |hi|)`` (or exact); a hang guard caps the bisections."""
        x = self
        for _ in range(MAX_BISECTIONS):
            if x.hi - x.lo <= rel * max(abs(x.lo), abs(x.hi)) or x.lo == x.hi:
                return x
            x = x.refined(8)
        return x


def same_number(a: AlgebraicNumber, b: AlgebraicNumber) -> bool:
    """Exactly: do the two records name the same real number?  (Proof in the module docstring.)"""
    lo, hi = max(a.lo, b.lo), min(a.hi, b.hi)
    if lo > hi:
        return False
    g = _qpoly(a.poly).gcd(_qpoly(b.poly))
    return g.degree() >= 1 and count_roots(g, lo, hi) >= 1


def difference(a: AlgebraicNumber, b: AlgebraicNumber, rel: Fraction = Fraction(1, 1000)) -> tuple[Fraction, Fraction]:
    """A proved enclosure ``[d_lo, d_hi]`` of ``b - a`` for two numbers that are **not** equal
    (precondition: ``not same_number(a, b)``); it excludes 0, so its sign is the order.

    Bisects both intervals until they are disjoint and the enclosure has relative width
    ``<= rel``.  Raises ``ArithmeticError`` if the hang guard is reached (it cannot be for
    different numbers)."""
    for _ in range(MAX_BISECTIONS):
        d_lo, d_hi = b.lo - a.hi, b.hi - a.lo
        if (d_lo > 0 or d_hi < 0) and d_hi - d_lo <= rel * min(abs(d_lo), abs(d_hi)):
            return d_lo, d_hi
        # refine the wider of the two (both when equally wide)
        wa, wb = a.hi - a.lo, b.hi - b.lo
        if wa >= wb:
            a = a.refined(4)
        if wb >= wa:
            b = b.refined(4)
        if a.lo == a.hi and b.lo == b.hi:
            d = b.lo - a.lo
            if d == 0:
                raise ArithmeticError("difference() of equal numbers")
            return d, d
    raise ArithmeticError("difference(): the numbers did not separate (hang guard)")
