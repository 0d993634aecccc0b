"""Exact values of the basic limit function at dyadic points (standard library only).

``phi(x) = sum_j a_j phi(2x - j)`` with ``supp phi = supp a = [lo, hi]``.  At the
integers, ``v_i = phi(i)`` solves ``v_i = sum_m a_(2i-m) v_m`` (the eigenvector of
the matrix ``(a_(2i-m))`` for the eigenvalue 1, normalised by ``sum v = 1``; a
convergent scheme has a one-dimensional eigenspace, anything else is rejected);
then ``phi(p / 2^M) = sum_j a_j phi(p / 2^(M-1) - j)`` level by level (Dyn 1992,
§2; Micchelli–Prautzsch 1989).  Used by the ``spectral`` kind's injectivity check.
"""
from __future__ import annotations

from fractions import Fraction

from . import linalg
from .result import Reject


def dyadic_values(a, level: int) -> dict:
    """``{p: phi(p / 2^level)}`` for every ``p`` with ``p / 2^level`` in ``[lo, hi]`` (exact)."""
    off, c = a
    lo, hi = off, off + len(c) - 1

    def coef(n):
        i = n - off
        return c[i] if 0 <= i < len(c) else Fraction(0)

    idx = list(range(lo, hi + 1))
    A = [[coef(2 * i - m) - (1 if i == m else 0) for m in idx] for i in idx]
    ns = linalg.nullspace(A)
    if len(ns) != 1:
        raise Reject(f"phi at the integers is not determined: the eigenvalue 1 of (a_(2i-m)) has multiplicity {len(ns)}")
    v = ns[0]
    s = sum(v)
    if s == 0:
        raise Reject("phi at the integers sums to 0: not a convergent scheme")
    return refine(a, {i: x / s for i, x in zip(idx, v)}, level)


def refine(a, vals: dict, level: int) -> dict:
    """From ``vals = {i: phi(i)}`` at the integers of ``[lo, hi]`` to ``{p: phi(p / 2^level)}``, by
    ``phi(p/2^M) = sum_j a_j phi((p - j 2^(M-1)) / 2^(M-1))`` level by level (exact)."""
    off, c = a
    lo, hi = off, off + len(c) - 1
    for M in range(1, level + 1):
        new = {}
        for p in range(lo * 2 ** M, hi * 2 ** M + 1):
            tot = Fraction(0)
            for j in range(lo, hi + 1):
                q = p - j * 2 ** (M - 1)
                cj = c[j - off]
                if cj and q in vals:
                    tot += cj * vals[q]
            new[p] = tot
        vals = new
    return vals
