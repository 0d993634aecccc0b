"""Exact rational helpers of the regularity engine: directed rounding, rational bounds of
``-log2(x)/m``, exact ends of arb balls, exact null spaces.

Nothing here proves a theorem; every function is an exact computation whose
result is a rational with the stated inequality checked in integer arithmetic.
"""
from __future__ import annotations

import math
from fractions import Fraction
from math import comb

import flint

from ..laurent import to_fmpq, to_fraction

DENOM = 10 ** 4  # the rational bounds of an exponent are gamma + p/DENOM


def round_dyadic(x: Fraction, up: bool, bits: int = 80) -> Fraction:
    """``x`` rounded to the grid ``2^-bits`` relative to its magnitude, up or down (exact)."""
    if x <= 0:
        return x
    e = x.numerator.bit_length() - x.denominator.bit_length()
    scale = Fraction(2) ** (bits - e)
    y = x * scale
    q = -((-y.numerator) // y.denominator) if up else y.numerator // y.denominator
    return Fraction(q) / scale


def rational_below_log_ratio(N: Fraction, ell: int, s: int = DENOM) -> Fraction:
    """Largest ``p/s`` with ``p/s <= -log2(N)/ell``, i.e. ``2^(p ell) N^s <= 1`` (exact integers).  N > 0."""
    N = round_dyadic(N, up=True)  # a simpler rational >= N keeps the integers small
    est = -math.log2(N) / ell
    p = math.floor(est * s) + 2
    u, v = N.numerator, N.denominator
    us, vs = u ** s, v ** s

    def ok(p):  # 2^(p ell) u^s <= v^s
        e = p * ell
        return (us << e) <= vs if e >= 0 else us <= (vs << (-e))

    while not ok(p):
        p -= 1
    while ok(p + 1):
        p += 1
    return Fraction(p, s)


def rational_above_log_ratio(lam: Fraction, m: int, s: int = DENOM) -> Fraction:
    """Smallest ``p/s`` with ``p/s >= -log2(lam)/m``, i.e. ``2^(p m) lam^s >= 1`` (exact integers).  lam > 0."""
    lam = round_dyadic(lam, up=False)  # a simpler rational <= lam
    if lam <= 0:
        raise ValueError("lambda bound too small")
    est = -math.log2(lam) / m
    p = math.ceil(est * s) - 2
    u, v = lam.numerator, lam.denominator
    us, vs = u ** s, v ** s

    def ok(p):  # 2^(p m) u^s >= v^s
        e = p * m
        return (us << e) >= vs if e >= 0 else us >= (vs << (-e))

    while not ok(p):
        p += 1
    while ok(p - 1):
        p -= 1
    return Fraction(p, s)


def arb_interval(x) -> tuple[Fraction, Fraction]:
    """Exact rationals ``(lo, hi)`` with every point of the arb ball ``x`` in ``[lo, hi]`` (mid -+ rad, exact dyadics)."""
    man, exp = x.mid().man_exp()
    mid = Fraction(int(man)) * (Fraction(2) ** int(exp))
    rman, rexp = flint.arb(x.rad()).mid().man_exp()
    rad = Fraction(int(rman)) * (Fraction(2) ** int(rexp))
    return mid - rad, mid + rad


def arb_lower(x) -> Fraction:
    """An exact rational ``<=`` every point of the arb ball ``x``."""
    return arb_interval(x)[0]


def mat(rows) -> "flint.fmpq_mat":
    """A python-flint rational matrix from rows of exact rationals."""
    r = len(rows)
    c = len(rows[0]) if r else 0
    return flint.fmpq_mat(r, c, [to_fmpq(x) for row in rows for x in row])


def mat_rows(M) -> list[list[Fraction]]:
    """The rows of a python-flint rational matrix as Fractions."""
    return [[to_fraction(M[i, j]) for j in range(M.ncols())] for i in range(M.nrows())]


def nullspace(M: "flint.fmpq_mat") -> list[list[Fraction]]:
    """Exact basis of the right null space of a rational matrix (via rref)."""
    R, rank = M.rref()
    n = M.ncols()
    piv = []
    for i in range(rank):
        piv.append(next(j for j in range(n) if R[i, j] != 0))
    free = [j for j in range(n) if j not in piv]
    out = []
    for f in free:
        v = [Fraction(0)] * n
        v[f] = Fraction(1)
        for i, pj in enumerate(piv):
            v[pj] = -to_fraction(R[i, f]) / to_fraction(R[i, pj])
        out.append(v)
    return out


def diff_rows(n: int, order: int) -> list[list[int]]:
    """``(n - order) x n`` matrix of ``order``-th backward differences of a length-n sequence."""
    return [[((-1) ** (order - (q - r)) * comb(order, q - r)) if 0 <= q - r <= order else 0 for q in range(n)] for r in range(n - order)]


def int_poly(coeffs) -> "flint.fmpz_poly":
    """The primitive integer polynomial (positive leading coefficient) proportional to rational ``coeffs`` (low first)."""
    cs = [to_fraction(c) for c in coeffs]
    D = 1
    for c in cs:
        D = D * c.denominator // math.gcd(D, c.denominator)
    ints = [int(c * D) for c in cs]
    g = 0
    for v in ints:
        g = math.gcd(g, v)
    if g == 0:
        return flint.fmpz_poly(0)
    while ints and ints[-1] == 0:
        ints.pop()
    sgn = 1 if ints[-1] > 0 else -1
    return flint.fmpz_poly([sgn * v // g for v in ints])


def best_lower_rational(x: Fraction, qmax: int) -> Fraction:
    """The largest ``p/q <= x`` with ``1 <= q <= qmax`` (Stern–Brocot descent with run lengths; exact)."""
    a_p, a_q = math.floor(x), 1  # a <= x
    if a_p == x:
        return Fraction(a_p)
    b_p, b_q = a_p + 1, 1  # b > x
    while True:
        # lower side: a + t b <= x, i.e. t <= (x a_q - a_p) / (b_p - x b_q)
        den = b_p - x * b_q
        t = math.floor((x * a_q - a_p) / den) if den > 0 else 0
        t = min(t, (qmax - a_q) // b_q)
        if t > 0:
            a_p, a_q = a_p + t * b_p, a_q + t * b_q
            if Fraction(a_p, a_q) == x:
                break
        # upper side: b + s a > x, i.e. s < (b_p - x b_q) / (x a_q - a_p)
        num = x * a_q - a_p
        if num <= 0:
            break
        s_ = (b_p - x * b_q) / num
        s = math.ceil(s_) - 1
        s = min(s, (qmax - b_q) // a_q)
        if s <= 0 and t <= 0:
            break
        if s > 0:
            b_p, b_q = b_p + s * a_p, b_q + s * a_q
        if a_q + b_q > qmax:
            break
    return Fraction(a_p, a_q)


def _tight(check, est: float, qmax: int, below: bool) -> Fraction:
    """A rational near ``est`` on the proved side (``check`` is the exact test), denominator <= qmax."""
    for slack in (1e-13, 1e-10, 1e-7, 1e-4):
        x = Fraction(est) - Fraction(slack) * max(1, abs(Fraction(est))) if below else -(Fraction(est) + Fraction(slack) * max(1, abs(Fraction(est))))
        q = best_lower_rational(x, qmax)
        q = q if below else -q
        if check(q):
            return q
    raise ArithmeticError("no certified rational found near the estimate")  # pragma: no cover


def log_sign(N: Fraction, p: int, q: int, m: int) -> int:
    """The sign of ``p m + q log2(N)`` (``N > 0``), i.e. of ``log2(2^(p m) N^q)``: proved.

    First a rigorous arb ball (python-flint, 256 bits): its sign when the ball excludes 0 (a proof, and
    a speed-up: ``N^q`` for ``q ~ 10^5`` has millions of digits); otherwise the exact integer comparison
    ``2^(p m) u^q`` against ``v^q`` (``N = u/v``)."""
    N = Fraction(N)
    u, v = N.numerator, N.denominator
    old = flint.ctx.prec
    flint.ctx.prec = 256
    try:
        x = flint.arb(p * m) + flint.arb(q) * (flint.arb(u).log() - flint.arb(v).log()) / flint.arb(2).log()
        if x > 0:
            return 1
        if x < 0:
            return -1
    finally:
        flint.ctx.prec = old
    e = p * m
    uq, vq = u ** q, v ** q
    lhs, rhs = (uq << e, vq) if e >= 0 else (uq, vq << (-e))
    return (lhs > rhs) - (lhs < rhs)


def tight_below_log(N: Fraction, m: int, qmax: int = 10 ** 5) -> Fraction:
    """A rational ``p/q <= -log2(N)/m`` (proved: ``2^(p m) N^q <= 1``, :func:`log_sign`) within about ``1e-9`` of it.  N > 0."""
    N = Fraction(N)
    return _tight(lambda r: log_sign(N, r.numerator, r.denominator, m) <= 0, -math.log2(N) / m, qmax, True)


def tight_above_log(lam: Fraction, m: int, qmax: int = 10 ** 5) -> Fraction:
    """A rational ``p/q >= -log2(lam)/m`` (proved: ``2^(p m) lam^q >= 1``, :func:`log_sign`) within about ``1e-9`` of it.  lam > 0."""
    lam = Fraction(lam)
    return _tight(lambda r: log_sign(lam, r.numerator, r.denominator, m) >= 0, -math.log2(lam) / m, qmax, False)
