"""Exact exclusion of real roots of an integer polynomial on a closed rational interval
(standard library only).

:func:`no_root_in` decides "p has no real root in [a, b]" exactly:

1. the end points: ``p(a) != 0`` and ``p(b) != 0`` (exact rationals);
2. Descartes' rule of signs after the Moebius map ``x = (a + b y) / (1 + y)``, which sends
   ``y in (0, oo)`` onto ``x in (a, b)``: the number of roots of ``p`` in ``(a, b)``
   (with multiplicity) is at most, and of the same parity as, the number of sign
   variations of the coefficients of ``(1 + y)^d p((a + b y) / (1 + y))``
   (Descartes' rule of signs).  No variation: no root; an odd number: a root;
3. otherwise bisection (the scheme of Collins and Akritas 1976, after Vincent) a bounded
   number of times, and finally Sturm's theorem (:func:`subdivcert.checker.tpoly.count_roots`),
   which counts the distinct roots in a closed interval exactly.

:func:`count_roots` counts the distinct real roots in ``[a, b]`` the same way: an interval
with one sign variation holds exactly one (simple) root, one with none holds none, and
Sturm's theorem decides whatever the bounded bisection leaves open (e.g. a multiple root).

Every step is exact integer/rational arithmetic; the bisection depth is speed only.
"""
from __future__ import annotations

from fractions import Fraction
from math import comb, lcm

from . import tpoly

MAX_DEPTH = 6
COUNT_DEPTH = 40  # bisections before count_roots falls back to Sturm


def _trim(p: list[int]) -> list[int]:
    p = list(p)
    while p and p[-1] == 0:
        p.pop()
    return p


def evaluate(p: list[int], x: Fraction) -> Fraction:
    v = Fraction(0)
    for c in reversed(p):
        v = v * x + c
    return v


def _poly_mul(a: list[int], b: list[int]) -> list[int]:
    out = [0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        if x:
            for j, y in enumerate(b):
                out[i + j] += x * y
    return out


def moebius(p: list[int], a: Fraction, b: Fraction) -> list[int]:
    """Integer coefficients (in y) of ``c (1 + y)^d p((a + b y) / (1 + y))`` for a positive
    integer c (the common denominator of a and b to the power d)."""
    d = len(p) - 1
    Q = lcm(a.denominator, b.denominator)
    A, B = a.numerator * (Q // a.denominator), b.numerator * (Q // b.denominator)
    # sum_k p_k (A + B y)^k (Q + Q y)^(d - k)
    powAB = [[1]]
    for _ in range(d):
        powAB.append(_poly_mul(powAB[-1], [A, B]))
    out = [0] * (d + 1)
    for k, c in enumerate(p):
        if not c:
            continue
        m = d - k
        qq = Q ** m
        one_y = [comb(m, i) * qq for i in range(m + 1)]
        term = _poly_mul(powAB[k], one_y)
        for i, x in enumerate(term):
            out[i] += c * x
    return out


def variations(c: list[int]) -> int:
    s = [x > 0 for x in c if x]
    return sum(1 for u, v in zip(s, s[1:]) if u != v)


def no_root_in(p: list[int], a: Fraction, b: Fraction) -> bool:
    """True iff the integer polynomial ``p`` (low degree first) has no real root in ``[a, b]``.

    Precondition: ``a <= b``; ``p`` not identically zero (a zero polynomial has roots: False)."""
    p = _trim(p)
    if not p:
        return False
    if len(p) == 1:
        return True
    a, b = Fraction(a), Fraction(b)
    if evaluate(p, a) == 0 or evaluate(p, b) == 0:
        return False
    if a == b:
        return True
    # p(a) != 0 and p(b) != 0: the closed and the open question agree, and the open test's stripping of
    # end-point zeros never strips anything (every end of a bisection piece is a or b or a checked non-root)
    return no_root_in_open(p, a, b)


def _strip(c: list[int]) -> list[int]:
    """Drop zero coefficients at both ends (factors ``y`` and a lowered degree: after the Moebius map
    these are the roots exactly at the interval's ends, ``y = 0`` and ``y = oo``)."""
    i, j = 0, len(c)
    while i < j and c[i] == 0:
        i += 1
    while j > i and c[j - 1] == 0:
        j -= 1
    return c[i:j]


def no_root_in_open(p: list[int], a: Fraction, b: Fraction) -> bool:
    """True iff the integer polynomial ``p`` has no real root in the OPEN interval ``(a, b)``
    (roots exactly at ``a`` or ``b`` are allowed).  Precondition ``a < b``, ``p`` not zero.

    Descartes after the Moebius map ``x = (a + b y)/(1 + y)`` counts the roots in ``(a, b)``
    (``y in (0, oo)``); a root at ``a`` or ``b`` only makes the transformed coefficients start or
    end with zeros, which are stripped.  Bisection at interior points that are not roots, and
    Sturm's count minus the end-point roots as the last resort (:func:`no_root_in` is this test after
    its end points are checked)."""
    p = _trim(p)
    if not p:
        return False
    if len(p) == 1:
        return True
    a, b = Fraction(a), Fraction(b)
    todo = [(a, b, 0)]
    while todo:
        lo, hi, depth = todo.pop()
        v = variations(_strip(moebius(p, lo, hi)))
        if v == 0:
            continue
        if v % 2 == 1:
            return False
        if depth >= MAX_DEPTH:
            n = tpoly.count_roots([Fraction(x) for x in p], lo, hi)
            n -= int(evaluate(p, lo) == 0) + int(evaluate(p, hi) == 0)
            if n > 0:
                return False
            continue
        mid = (lo + hi) / 2
        if evaluate(p, mid) == 0:
            return False
        todo.append((lo, mid, depth + 1))
        todo.append((mid, hi, depth + 1))
    return True


def integer_poly(p) -> list[int]:
    """A positive multiple of a rational polynomial with integer coefficients (same roots)."""
    p = [Fraction(c) for c in p]
    d = 1
    for c in p:
        d = lcm(d, c.denominator)
    return _trim([int(c * d) for c in p])


def count_roots(p, a: Fraction, b: Fraction) -> int:
    """Number of distinct real roots of the non-zero polynomial ``p`` (rational or integer
    coefficients, low degree first) in the closed interval ``[a, b]``, ``a <= b``."""
    q = integer_poly(p)
    if not q:
        raise ValueError("count_roots of the zero polynomial")
    a, b = Fraction(a), Fraction(b)
    if len(q) == 1:
        return 0
    n = int(evaluate(q, a) == 0) + int(b != a and evaluate(q, b) == 0)
    todo = [(a, b, 0)] if a < b else []
    while todo:
        lo, hi, depth = todo.pop()
        v = variations(moebius(q, lo, hi))
        if v == 0:
            continue
        if v == 1:
            n += 1
            continue
        if depth >= COUNT_DEPTH:
            return tpoly.count_roots([Fraction(x) for x in q], a, b)
        mid = (lo + hi) / 2
        n += evaluate(q, mid) == 0
        todo.append((lo, mid, depth + 1))
        todo.append((mid, hi, depth + 1))
    return n
