"""Exact real roots on intervals, brackets, exact algebraic endpoints and degenerate (open) ends.

Root facts come from FLINT: ``fmpz_poly.complex_roots`` returns certified, isolated
enclosures of all complex roots, real roots with an exactly zero imaginary part
(arb_fmpz_poly_complex_roots).  "No real root in [lo, hi]" is claimed only when every
real-root enclosure misses a ball containing [lo, hi]; an enclosure that touches it makes
the answer "not proved" (never a false "yes").  Signs at rational points are exact.
Exact endpoints are re-proved by the checker with Sturm sequences (its own code).
"""
from __future__ import annotations

import math
from fractions import Fraction
from typing import Optional

import flint

from ..certificates import fmt_decimal
from ..laurent import to_fraction
from .problem import ClassPolys, Problem
from .results import ExactEndpoint


def tol(t: Fraction) -> Fraction:
    """The bracket-width rule of the contract: ``1e-12 max(1, |t|)``."""
    return Fraction(1, 10 ** 12) * max(Fraction(1), abs(t))


def _arb_bounds(x) -> tuple[Fraction, Fraction]:
    lo_m, lo_e = x.lower().man_exp()
    hi_m, hi_e = x.upper().man_exp()
    return Fraction(int(lo_m)) * Fraction(2) ** int(lo_e), Fraction(int(hi_m)) * Fraction(2) ** int(hi_e)


def real_root_boxes(f: flint.fmpz_poly) -> list[tuple[Fraction, Fraction]]:
    """Rational enclosures of the distinct real roots of ``f`` (f != 0), each containing one root."""
    if f.degree() < 1:
        return []
    out = []
    for z, _mult in f.complex_roots():
        if z.imag.is_exact() and z.imag == 0:
            out.append(_arb_bounds(z.real))
    return out


def sgn_at(f: flint.fmpz_poly, x: Fraction) -> int:
    """Exact sign of ``f(x)``."""
    p, q = x.numerator, x.denominator
    cs = [int(c) for c in f.coeffs()]
    d = len(cs) - 1
    v = 0
    for k in range(d, -1, -1):
        v = v * p + cs[k] * q ** (d - k)
    return (v > 0) - (v < 0)


def _root_in_closed(g: flint.fmpz_poly, box: tuple[Fraction, Fraction], lo: Fraction, hi: Fraction) -> bool:
    """Does the one (simple) root of irreducible ``g`` in the isolating ``box`` lie in ``[lo, hi]``?
    Exact, by signs: a simple root is a sign change of ``g``."""
    a, b = box
    if b < lo or a > hi:
        return False
    if lo <= a and b <= hi:
        return True
    sa, sb = sgn_at(g, a), sgn_at(g, b)
    if sa == 0:
        return lo <= a <= hi
    if sb == 0:
        return lo <= b <= hi
    # the root r is in (a, b), g changes sign there; [a, b] meets [lo, hi] in [max(a, lo), min(b, hi)]
    x, y = max(a, lo), min(b, hi)
    sx, sy = sgn_at(g, x), sgn_at(g, y)
    return sx == 0 or sy == 0 or sx != sy


def no_root_in(f: flint.fmpz_poly, lo: Fraction, hi: Fraction) -> bool:
    """True only if ``f`` is proved to have no real root in ``[lo, hi]`` (f not the zero polynomial).

    Each irreducible factor's real roots are isolated (FLINT); an enclosure that meets the
    interval's boundary is decided exactly by the signs at its ends and at lo, hi."""
    if f.is_zero():
        return False
    if f.degree() < 1:
        return True
    _, facs = f.factor()
    for g, _mult in facs:
        if g.degree() < 1:
            continue
        for box in real_root_boxes(g):
            if _root_in_closed(g, box, lo, hi):
                return False
    return True


def no_root_in_open(f: flint.fmpz_poly, lo: Fraction, hi: Fraction) -> bool:
    """True only if ``f`` is proved to have no real root in the open interval ``(lo, hi)``
    (roots exactly at ``lo`` or ``hi`` are divided out exactly first)."""
    if f.is_zero():
        return False
    for t in (lo, hi):
        lin = flint.fmpz_poly([-t.numerator, t.denominator])
        while f.degree() >= 1 and sgn_at(f, t) == 0:
            q, r = divmod(f, lin)
            assert r.is_zero()
            f = q
    return no_root_in(f, lo, hi)


def rat_poly_int(P: flint.fmpz_poly, den: int, c: Fraction) -> flint.fmpz_poly:
    """An integer polynomial with the sign of ``P/den - c`` (``c`` rational)."""
    return P * c.denominator - flint.fmpz_poly([den * c.numerator])


def refine(f: flint.fmpz_poly, lo: Fraction, hi: Fraction, width: Fraction) -> tuple[Fraction, Fraction]:
    """Bisect an interval with a sign change of ``f`` (one root inside) down to ``width`` (exact signs)."""
    slo = sgn_at(f, lo)
    assert slo != 0 and sgn_at(f, hi) == -slo
    while hi - lo > width:
        mid = (lo + hi) / 2
        sm = sgn_at(f, mid)
        if sm == 0:
            return mid, mid
        if sm == slo:
            lo = mid
        else:
            hi = mid
    return lo, hi


def dyadic_box(f: flint.fmpz_poly, box: tuple[Fraction, Fraction], width: Fraction) -> tuple[Fraction, Fraction]:
    """A dyadic interval ``[a, b]`` with ``b - a <= width`` containing the one root of irreducible ``f``
    (degree >= 2) that lies in ``box``; ``f`` changes sign on it.  Exact."""
    a, b = box
    # widen to a dyadic grid (the box isolates the root; stay inside the isolating neighbourhood by
    # shrinking to the sign-change interval first)
    step = Fraction(1, 2 ** max(0, math.ceil(-math.log2(max(float(b - a), 1e-300))) + 2))
    lo = Fraction(math.floor(a / step)) * step
    hi = Fraction(math.ceil(b / step)) * step
    # the widened interval may contain another root only if roots are closer than ~(b - a): check
    if len([1 for x, y in real_root_boxes(f) if not (y < lo or x > hi)]) != 1:
        lo, hi = a, b
    if sgn_at(f, lo) == 0 or sgn_at(f, hi) == 0 or sgn_at(f, lo) == sgn_at(f, hi):
        raise ArithmeticError("root enclosure without a sign change")
    return refine(f, lo, hi, width)


def decimal_of_root(f: flint.fmpz_poly, lo: Fraction, hi: Fraction, direction: int, digits: int = 20):
    """``(isolating interval, decimal)``: the root's ``digits``-digit truncation toward the inside
    (``direction`` +1: upper end, truncate down; -1: lower end, truncate up), and an isolating
    interval small enough to fix it.  A degree-1 ``f`` gives its rational root exactly."""
    rnd = "down" if direction > 0 else "up"
    if f.degree() == 1:
        cf = f.coeffs()
        t = Fraction(-int(cf[0]), int(cf[1]))
        return (t, t), fmt_decimal(t, digits, rnd)
    slo = sgn_at(f, lo)
    for _ in range(400):
        if fmt_decimal(lo, digits, rnd) == fmt_decimal(hi, digits, rnd):
            break
        mid = (lo + hi) / 2
        sm = sgn_at(f, mid)
        if sm == 0:
            lo = hi = mid
            break
        if sm == slo:
            lo = mid
        else:
            hi = mid
    return (lo, hi), fmt_decimal(lo if direction > 0 else hi, digits, rnd)


def rational_root(f: flint.fmpz_poly) -> Optional[Fraction]:
    if f.degree() != 1:
        return None
    cf = f.coeffs()
    return Fraction(-int(cf[0]), int(cf[1]))


def exact_end(prob: Problem, hot: list[int], signs: dict[int, list[int]], jd: int, f: flint.fmpz_poly,
              t_in: Fraction, t_out: Fraction, direction: int, others_ok) -> tuple[Optional[ExactEndpoint], str]:
    """The exact-endpoint block of a bracket ``[t_in, t_out]`` (contract: END ``bracket``, ``exact``).

    ``signs[jd]`` are the signs of class ``jd`` (fixed on the bracket: checked here), ``f`` an
    irreducible factor of ``P_jd - 1`` with its root in the bracket.  The classes listed are
    those of ``hot`` whose signed polynomial equals ``P_jd`` (ties); every other class must be
    < 1 on the bracket: ``others_ok(a, b, skip)`` proves it (rigorous store + exact bounds)."""
    a, b = min(t_in, t_out), max(t_in, t_out)
    cpd = prob.classes(jd)
    fs, rest = cpd.fixed_signs(a, b)
    if any(s is None for s in fs):
        return None, f"a coefficient of class {jd} changes sign on the bracket (kink of the norm)"
    Pd = cpd.combination(fs)
    R = rat_poly_int(Pd, cpd.den, Fraction(1))
    if Pd.degree() < 1 or not (R % f).is_zero():
        return None, f"the root's factor does not divide P_{jd} - 1 with the signs on the bracket"
    if not no_root_in(R // f, a, b):  # the checker's Sturm count needs exactly one root of P_jd - 1 there
        return None, f"P_{jd} - 1 has another root (or a multiple root) in the bracket"
    classes = [jd]
    for j in hot:
        if j == jd:
            continue
        cp = prob.classes(j)
        s, _ = cp.fixed_signs(a, b)
        if all(x is not None for x in s) and cp.den == cpd.den and cp.combination(s) == Pd:
            classes.append(j)
            signs[j] = s
    signs[jd] = fs
    if not others_ok(a, b, set(classes)):
        return None, "another class is not proved < 1 on the bracket"
    Pm1 = [Fraction(int(c), cpd.den) for c in Pd.coeffs()]
    Pm1 = Pm1 + [Fraction(0)] * max(0, 1 - len(Pm1))
    Pm1[0] -= 1
    while len(Pm1) > 1 and Pm1[-1] == 0:
        Pm1.pop()
    iso, dec = decimal_of_root(f, a, b, direction)
    return ExactEndpoint(sorted(classes), {j: signs[j] for j in classes}, Pm1, [int(c) for c in f.coeffs()],
                         iso, dec, jd), ""


def degenerate_ok(prob: Problem, store, t0: Fraction, r: Fraction, side: int, max_hot: int = 96) -> bool:
    """The contract's one-sided argument (``docs/certificates.md``, END ``degenerate``):
    ``N_l < 1`` on ``(t0, t0 + r]`` (side +1) or ``[t0 - r, t0)`` (side -1), given ``N_l(t0) = 1``.

    Classes whose rigorous store bound on ``[t0 - r, t0 + r]`` is < 1 pass (that bound is
    >= the Taylor bound, which is >= the contract's ``q_0 + sum max(q'_k, 0) r^k``).
    For the others (at most ``max_hot``, else False: a speed limit, not a disproof) the
    contract's ``Q_j`` is formed exactly from the integer Taylor rows at ``t0``:
    rows with ``|d_0| > sum_{k>=1} |d_k| r^k`` keep their sign, the rest are bounded by
    absolute values; accept iff ``q_0 + sum max(q'_k, 0) r^k < 1``, or ``q_0 = 1`` and
    ``q'_1 + sum_{k>=2} max(q'_k, 0) r^(k-1) < 0``.  Returns False when not proved.
    """
    up, _ = store.bounds(t0 - r, t0 + r)
    hot = [j for j in range(prob.M) if not up[j] < 1]
    if len(hot) > max_hot:
        return False
    l = prob.ell
    u, v = r.numerator, r.denominator
    w = [u ** k * v ** (l - k) for k in range(l + 1)]
    for j in hot:
        X, den = prob.classes(j).taylor(t0)
        S = den * v ** l  # Q below is scaled by S: d_{n,k} r^k = X[n][k] w[k] / S
        Q = [0] * (l + 1)
        for row in X:
            sc = [row[k] * w[k] for k in range(l + 1)]
            if abs(sc[0]) > sum(abs(x) for x in sc[1:]):
                sg = 1 if sc[0] > 0 else -1
                Q[0] += abs(sc[0])
                for k in range(1, l + 1):
                    Q[k] += sg * sc[k] * side ** k
            else:
                for k in range(l + 1):
                    Q[k] += abs(sc[k])
        if Q[0] + sum(max(x, 0) for x in Q[1:]) < S:
            continue
        if Q[0] == S and Q[1] + sum(max(x, 0) for x in Q[2:]) < 0:
            continue
        return False
    return True


def signed_bound(cp: ClassPolys, lo: Fraction, hi: Fraction) -> Optional[Fraction]:
    """A rational ``B < 1`` with ``sum_{n in j} |c_n(t)| <= P_j(t) + U_j < B`` on ``[lo, hi]``
    (contract v1.1, cover test (b)), or None.  ``P_j`` is the signed sum of the rows whose sign
    the Taylor test fixes, ``U_j`` the exact Taylor bound of the others; ``B`` is proved by
    "``P_j - (B - U_j)`` has no real root in the open (lo, hi) and is negative at the midpoint"
    (so ``P_j <= B - U_j`` on the closed interval, by continuity)."""
    signs, rest = cp.fixed_signs(lo, hi)
    if rest >= 1:
        return None
    P = cp.combination([0 if s is None else s for s in signs])
    cands = [lo, hi]
    dP = P.derivative()
    if not dP.is_zero() and dP.degree() >= 1:
        for a, b in real_root_boxes(dP):
            c = (a + b) / 2
            if lo < c < hi:
                cands.append(c)
    den = cp.den
    v = max(_eval(P, c) for c in cands) / den
    gap = 1 - v - rest
    if gap <= 0:
        return None
    for shrink in (1024, 64, 4):
        B = _short_up(v + rest + gap / shrink, v + rest)
        if not B < 1:
            continue
        Q = rat_poly_int(P, den, B - rest)
        if sgn_at(Q, (lo + hi) / 2) < 0 and no_root_in_open(Q, lo, hi):
            return B
    return None


def _eval(P: flint.fmpz_poly, x: Fraction) -> Fraction:
    v = Fraction(0)
    for c in reversed([int(c) for c in P.coeffs()]):
        v = v * x + c
    return v


def _short_up(x: Fraction, floor_: Fraction) -> Fraction:
    """A short decimal >= x (and > floor_) for readable certificates; x itself if none is short."""
    for d in (6, 10, 15, 20, 30):
        y = _round_up(x, d)
        if y >= x and y > floor_ and y < 1:
            return y
    return x


def _round_up(x: Fraction, digits: int) -> Fraction:
    if x <= 0:
        return Fraction(0)
    e = math.floor(math.log10(x.numerator) - math.log10(x.denominator))
    scale = Fraction(10) ** (digits - 1 - e)
    return Fraction(math.ceil(x * scale)) / scale


def _round_down(x: Fraction, digits: int = 15) -> Fraction:
    """A short rational <= x, still >= 1 if x >= 1."""
    if x <= 0:
        return Fraction(0)
    e = math.floor(math.log10(x.numerator) - math.log10(x.denominator))
    scale = Fraction(10) ** (digits - 1 - e)
    y = Fraction(math.floor(x * scale)) / scale
    return y if (y >= 1 or x < 1) else Fraction(1)


def short_bound(x: Fraction) -> Fraction:
    """A short rational >= x that is still < 1 (x < 1)."""
    for d in (6, 10, 15, 20):
        y = _round_up(x, d)
        if y < 1:
            return y
    return x


__all__ = ["tol", "real_root_boxes", "sgn_at", "no_root_in", "rat_poly_int", "refine", "dyadic_box", "decimal_of_root",
           "rational_root", "exact_end", "degenerate_ok", "signed_bound", "short_bound", "to_fraction"]
