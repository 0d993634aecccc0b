"""The baseline a user would otherwise write: ``N_l(b)`` with plain SymPy.

Same formula as :func:`subdivcert.norms.norm_exact` (DFH §3, CLLY eq. (10)):
``b^[l](z) = b(z) b(z^2) ... b(z^(2^(l-1)))`` as a product of SymPy ``Poly``
objects over QQ, then ``max_j sum_{n = j mod 2^l} |b^[l]_n|``, the class of a
coefficient being its exponent mod ``2^l``.  Exact (rational) but slow; used
only by ``benchmarks/run.py`` (``make bench``) for the speed ratio, and checked
there to give the same value as the core at a small ``l``.
"""
from __future__ import annotations

from fractions import Fraction

import sympy


def norm_sympy(coeffs, offset: int, ell: int) -> Fraction:
    """``N_l`` of ``b(z) = sum_i coeffs[i] z^(offset+i)`` (coeffs exact rationals)."""
    z = sympy.Symbol("z")
    b = sum(sympy.Rational(str(c)) * z ** i for i, c in enumerate(coeffs))  # z^-offset b(z), a polynomial
    prod = sympy.Poly(1, z, domain="QQ")
    for k in range(ell):
        prod = prod * sympy.Poly(b.subs(z, z ** (2 ** k)), z, domain="QQ")
    # the product is z^(-offset (2^l - 1)) b^[l](z); coefficient of z^d has exponent d + offset (2^l - 1)
    M = 2 ** ell
    shift = offset * (M - 1)
    sums = [sympy.Rational(0)] * M
    for (d,), c in prod.terms():
        sums[(d + shift) % M] += abs(c)
    best = max(sums)
    return Fraction(int(best.p), int(best.q))
