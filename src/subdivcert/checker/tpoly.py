"""Univariate polynomials over Q in the family parameter t (standard library only).

Lists of Fractions, lowest degree first, trimmed (the zero polynomial is
``[]``).  Evaluation, Taylor shift, exact division, square-free part, and
Sturm root counting on closed rational intervals.

Sturm's theorem (Sturm 1829; e.g. Basu–Pollack–Roy, *Algorithms in Real
Algebraic Geometry*, Thm 2.50): for square-free ``p`` with Sturm sequence
``p, p', -rem, ...`` and ``V(x)`` the number of sign changes (zeros dropped),
``V(a) - V(b)`` is the number of distinct roots in ``(a, b]`` (``V`` is
right-continuous at a simple root: at a root ``c``, ``p(c) = 0`` is dropped and
``p, p'`` have equal signs just right of ``c``).
"""
from __future__ import annotations

from fractions import Fraction

Poly = list[Fraction]


def trim(p) -> Poly:
    p = [Fraction(x) for x in p]
    while p and p[-1] == 0:
        p.pop()
    return p


def evaluate(p: Poly, x: Fraction) -> Fraction:
    v = Fraction(0)
    for c in reversed(p):
        v = v * x + c
    return v


def sub(p: Poly, q: Poly) -> Poly:
    n = max(len(p), len(q))
    return trim([(p[i] if i < len(p) else 0) - (q[i] if i < len(q) else 0) for i in range(n)])


def taylor_shift(p: Poly, m: Fraction) -> Poly:
    """Coefficients of ``p(m + s)`` in ``s`` (Horner with polynomials)."""
    out: list[Fraction] = []
    for c in reversed(p):
        # out = out * (m + s) + c
        new = [Fraction(0)] * (len(out) + 1)
        for i, x in enumerate(out):
            new[i] += x * m
            new[i + 1] += x
        new[0] += c
        out = new
    return trim(out)


def divmod_poly(p: Poly, d: Poly) -> tuple[Poly, Poly]:
    p, d = trim(p), trim(d)
    if not d:
        raise ZeroDivisionError("division by the zero polynomial")
    r = list(p)
    q = [Fraction(0)] * max(len(p) - len(d) + 1, 0)
    lead = d[-1]
    for i in range(len(p) - len(d), -1, -1):
        f = r[i + len(d) - 1] / lead
        q[i] = f
        if f:
            for j, c in enumerate(d):
                r[i + j] -= f * c
    return trim(q), trim(r[: len(d) - 1])


def derivative(p: Poly) -> Poly:
    return trim([i * c for i, c in enumerate(p)][1:])


def gcd(p: Poly, q: Poly) -> Poly:
    p, q = trim(p), trim(q)
    while q:
        p, q = q, divmod_poly(p, q)[1]
    if not p:
        return []
    return [c / p[-1] for c in p]


def squarefree(p: Poly) -> Poly:
    g = gcd(p, derivative(p))
    return divmod_poly(p, g)[0] if len(g) > 1 else trim(p)


def sturm_sequence(p: Poly) -> list[Poly]:
    seq = [trim(p), derivative(p)]
    while seq[-1]:
        r = divmod_poly(seq[-2], seq[-1])[1]
        seq.append([-c for c in r])
    seq.pop()
    return seq


def _variations(seq: list[Poly], x: Fraction) -> int:
    signs = [v for v in (evaluate(q, x) for q in seq) if v != 0]
    return sum(1 for a, b in zip(signs, signs[1:]) if (a > 0) != (b > 0))


def count_roots(p: Poly, a: Fraction, b: Fraction) -> int:
    """Number of distinct real roots of ``p`` in the closed interval ``[a, b]``.

    Precondition: ``p`` is not the zero polynomial and ``a <= b``."""
    p = trim(p)
    assert p, "count_roots of the zero polynomial"
    assert a <= b
    if len(p) == 1:
        return 0
    sq = squarefree(p)
    seq = sturm_sequence(sq)
    n = _variations(seq, a) - _variations(seq, b)
    return n + (1 if evaluate(sq, a) == 0 else 0)
