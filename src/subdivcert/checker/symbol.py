"""Laurent polynomials as ``(offset, [c_0, c_1, ...])`` with Fraction coefficients.

``c_i`` belongs to ``z^(offset+i)``.  Only what the checker needs, written
from scratch (standard library only): trimming, sums, exact division by
``(1+z)^k`` by synthetic division, the remainder modulo ``(1+z)^k``, and the
integer form ``D * b`` with a common denominator ``D``.
"""
from __future__ import annotations

from fractions import Fraction
from math import lcm

from .result import Reject

Sym = tuple[int, list[Fraction]]


def trim(s: Sym) -> Sym:
    off, c = s
    lo, hi = 0, len(c)
    while lo < hi and c[lo] == 0:
        lo += 1
    while hi > lo and c[hi - 1] == 0:
        hi -= 1
    if lo == hi:
        return 0, []
    return off + lo, list(c[lo:hi])


def align(*syms: Sym) -> tuple[int, list[list[Fraction]]]:
    """Common offset and equal-length coefficient lists (zero padded)."""
    nz = [trim(s) for s in syms]
    live = [s for s in nz if s[1]]
    if not live:
        return 0, [[] for _ in syms]
    lo = min(s[0] for s in live)
    hi = max(s[0] + len(s[1]) for s in live)
    out = []
    for off, c in nz:
        row = [Fraction(0)] * (hi - lo)
        for i, x in enumerate(c):
            row[off - lo + i] = x
        out.append(row)
    return lo, out


def combine(a: Sym, b: Sym, t: Fraction) -> Sym:
    """``a + t b``."""
    lo, (ca, cb) = align(a, b)
    return trim((lo, [x + t * y for x, y in zip(ca, cb)]))


def value(s: Sym, z: Fraction) -> Fraction:
    off, c = s
    v = Fraction(0)
    for x in reversed(c):
        v = v * z + x
    return v * Fraction(z) ** off if c else Fraction(0)


def synthetic_div(c: list[Fraction]) -> tuple[list[Fraction], Fraction]:
    """``p(z) = (1+z) q(z) + r``: returns ``(q, r)`` (``r = p(-1)``)."""
    if not c:
        return [], Fraction(0)
    n = len(c) - 1
    if n == 0:
        return [], c[0]
    q = [Fraction(0)] * n
    q[n - 1] = c[n]
    for i in range(n - 1, 0, -1):
        q[i - 1] = c[i] - q[i]
    return q, c[0] - q[0]


def remainders(s: Sym, k: int) -> list[Fraction]:
    """``(r_0, ..., r_{k-1})`` with ``p = sum_i r_i (1+z)^i + (1+z)^k q``.

    A linear, injective image of ``p mod (1+z)^k`` (shifting by ``z^m`` does
    not change divisibility, so the offset is ignored)."""
    c = list(s[1])  # no trimming: callers align several symbols on one shift
    out = []
    for _ in range(k):
        c, r = synthetic_div(c)
        out.append(r)
    return out


def divide_one_plus_z(s: Sym, k: int) -> Sym:
    """``s / (1+z)^k`` exactly; raises :class:`Reject` on a non-zero remainder."""
    off, c = trim(s)
    if not c:
        return 0, []
    if k > len(c) - 1:
        raise Reject(f"(1+z)^{k} cannot divide a Laurent polynomial with {len(c)} coefficients")
    for i in range(k):
        c, r = synthetic_div(c)
        if r != 0:
            raise Reject(f"(1+z)^{k} does not divide the mask: remainder after {i} exact divisions is {r}")
    return off, c


def integer_form(c: list[Fraction]) -> tuple[int, list[int]]:
    """``(D, ints)`` with ``c = ints / D``, D the lcm of the denominators."""
    D = 1
    for x in c:
        D = lcm(D, x.denominator)
    return D, [int(x * D) for x in c]
