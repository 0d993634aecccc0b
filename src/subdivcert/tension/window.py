"""The default window: a proved ``R`` with ``N_l(b_gamma(t)) >= 1`` for every ``|t| >= R``."""
from __future__ import annotations

import math
from fractions import Fraction
from typing import Optional

import flint
import numpy as np

from .. import norms
from ..laurent import to_fmpq
from ..schemes import Family, SchemeError
from .problem import Problem


def cauchy_R(coeffs: list[Fraction]) -> Optional[Fraction]:
    """Rational R with ``|p(t)| >= 1`` for all ``|t| >= R`` (p of degree l, coeffs low first)."""
    l = len(coeffs) - 1
    while l >= 0 and coeffs[l] == 0:
        l -= 1
    if l < 1:
        return None
    lead = abs(coeffs[l])
    lower = [abs(c) for c in coeffs[:l]]
    # |a_l| x^l - sum |a_k| x^k - 1 ; one sign change: one positive root.  Exact (FLINT), as the Fraction sum was,
    # so R is the same number; only faster (3.5 s -> 0.27 s over Table 4's 852 window polynomials).
    qc = [-c for c in lower] + [lead]
    qc[0] -= 1
    qp = flint.fmpq_poly([to_fmpq(c) for c in qc])

    def q(x):  # an exact fmpq: only its sign is used
        return qp(to_fmpq(x))

    x = Fraction(1, 10 ** 12)
    while q(x) <= 0:
        x *= 2
    # round to 2 significant digits upward
    e = math.floor(math.log10(float(x)))
    for mant in range(10, 100):
        cand = Fraction(mant) * Fraction(10) ** (e - 1)
        if cand >= x / 2 and q(cand) > 0:
            return cand
    return x


def default_window(family: Family, gamma: int, ell: int, prob: Optional[Problem] = None) -> tuple[Fraction, Fraction]:
    """``(-R, R)`` such that ``N_l(b_gamma(t)) >= 1`` for every ``|t| >= R``.

    Proof: pick a coefficient ``c_n(t)`` of class j (degree l in t).  Since
    ``N_l(t) >= |c_n(t)| >= |a_l| |t|^l - sum_{k<l} |a_k| |t|^k``, and the Cauchy
    polynomial ``|a_l| x^l - sum_{k<l} |a_k| x^k - 1`` has exactly one positive root
    (Descartes), ``|c_n(t)| >= 1`` once ``|t| >= R`` with that polynomial positive
    at R.  The coefficient is chosen by the largest leading coefficient (from
    ``b1^[l]``): a speed-up only.
    """
    if prob is None:
        b0, b1 = family.difference(gamma)
        prob = Problem(b0, b1, ell)
    if prob.b1.is_zero():
        raise SchemeError("the family does not depend on its parameter")
    lead = norms.iterated_float(np.array([float(c) for c in prob.f1]), ell)
    order = np.argsort(-np.abs(lead), kind="stable")[:6]
    best = None
    for i in order:
        ex = prob.e + int(i)
        j = ex % prob.M
        cp = prob.classes(j)
        row = cp.exps.index(ex)
        R = cauchy_R([Fraction(c, cp.den) for c in cp.C[row]])
        if R is not None and (best is None or R < best):
            best = R
    if best is None:
        raise SchemeError("no coefficient of degree >= 1 in the parameter")
    return -best, best
