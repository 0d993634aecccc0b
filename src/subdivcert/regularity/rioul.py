"""Rioul's sup-norm estimate: a Hölder lower bound from norms that uses every factor ``(1+z)`` of the mask.

*The statement* (Rioul 1992, *Simple regularity criteria for subdivision schemes*, SIAM J. Math.
Anal. 23:1544–1576, the sup-norm estimate; in the notation of this project).  Let ``a(1) = 2`` and
``(1+z)^k | a`` (``k`` the factor order), so ``a(z) = 2 ((1+z)/2)^k F(z)`` with ``F = b_(k-1)``
(``b_(k-1) = 2^(k-1) a / (1+z)^k``).  Then for every ``l >= 1``

    ``alpha >= min(k, k - 1 - log2(N_l(b_(k-1))) / l)``,

and ``S`` is C^gamma at the level ``gamma = k - 1 - m`` with ``m >= 0`` the smallest integer with
``N_l(b_(k-1)) < 2^(m l)`` (if ``gamma < 0`` the estimate says nothing).  *Hypotheses, as used here:*
only ``a(1) = 2`` and ``(1+z)^k | a``; no stability of the shifts of ``phi`` is needed for a *lower*
bound, and ``N_l(b_(k-1))`` may exceed 1 (that is what makes it sharper than the plain norm bound,
which needs ``N_l(b_gamma) < 1`` at the level it uses and so can only use ``gamma + 1`` factors).

*Proof, from theorems already used in this package* (so nothing is imported unchecked):
``N_l(b) = ||S_b^l||_inf`` and every row of a product ``T_w(b)`` (``|w| = l``) is a row of ``S_b^l``
restricted to the window, so ``||T_w||_inf <= N_l(b)`` and ``JSR{T_e(b_(k-1))} <= rho := N_l(b_(k-1))^(1/l)``;
then the block-triangular reduction (:data:`.polytope.THEOREM_REDUCED`: ``JSR_gamma =
max(1/2, 2^-m JSR(b_(k-1)))``) and the sup-norm criterion (:data:`.polytope.THEOREM_LOWER`:
``JSR_gamma < 1`` gives C^gamma and ``alpha >= gamma + min(1, -log2 JSR_gamma)``) give the display,
exactly as for a polytope bound with ``rho`` replaced by ``N_l^(1/l)``.

The value is a rational below the real bound, checked in integers (:func:`.rationals.tight_below_log`);
``N_l`` is exact for short products and a certified enclosure otherwise.  This is a *second* lower
bound beside :func:`.holder.lower_bound`; :func:`.holder.holder_bounds` keeps both and reports the
larger.  It has no checker kind of its own yet (the certificate kinds cover the polytope and
``N_l < 1`` bounds).
"""
from __future__ import annotations

import math
from fractions import Fraction
from typing import Optional

from ..schemes import Scheme
from .rationals import tight_below_log

THEOREM_RIOUL = ("Rioul 1992 (the sup-norm estimate): a(1) = 2, (1+z)^k | a imply alpha >= min(k, k - 1 - log2(N_l(b_(k-1)))/l) "
                 "for every l (proof: JSR{T_e(b_(k-1))} <= N_l^(1/l), the block-triangular reduction, the sup-norm criterion)")


def lower_from_norm(k: int, N: Fraction, ell: int) -> Optional[tuple[Fraction, int, bool]]:
    """``(value, gamma, capped)`` of ``alpha >= min(k, k - 1 - log2(N)/ell)`` (module docstring), or None when
    no level ``gamma >= 0`` has ``JSR_gamma < 1``.  Exact: ``value`` is a rational ``<=`` the real bound."""
    if N <= 0:
        return Fraction(k), k - 1, True
    m = 0
    while N >= Fraction(2) ** (m * ell):
        m += 1
    gamma = k - 1 - m
    if gamma < 0:
        return None
    sigma_l = N / Fraction(2) ** (m * ell)  # (rho / 2^m)^ell < 1
    if sigma_l <= Fraction(1, 2 ** ell):
        return Fraction(gamma + 1), gamma, True
    return gamma + min(Fraction(1), tight_below_log(sigma_l, ell)), gamma, False


def rioul_lower(scheme: Scheme, ell_max: int = 14):
    """The best certified Rioul estimate over ``l <= ell_max`` (float estimates choose the ``l``; the value is
    proved), as a :class:`.holder.LowerBound` with ``method = "rioul"``; None if none applies."""
    from .holder import LowerBound, _certified_norm, _norm_estimates

    k = scheme.factor_order()
    if k < 1:
        return None
    b = scheme.difference(k - 1)
    est = _norm_estimates(b, ell_max)
    scores = [(min(k, k - 1 - math.log2(v) / (i + 1)), i + 1) for i, v in enumerate(est) if v > 0]
    best = None
    for _s, ell in sorted(scores, key=lambda t: (-round(t[0], 9), t[1]))[:2]:
        nb, nex = _certified_norm(b, ell)
        got = lower_from_norm(k, nb, ell)
        if got is None:
            continue
        value, gamma, capped = got
        if best is None or value > best.value:
            best = LowerBound(value, gamma, ell, nb, nex, capped, "rioul")
    return best
