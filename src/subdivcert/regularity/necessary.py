"""The necessary side of a C^gamma range: parameter intervals where ``a_t = a0 + t a1`` is proved *not* C^gamma.

*The theorem* (the upper-bound argument of :mod:`.spectral` -- Daubechies–Lagarias 1992, Rioul
1992 -- applied to every ``t`` of an interval at once).  Put ``g0 = gamma - 1 >= 0`` and assume
``(1+z)^gamma | a_t`` for every ``t`` (so ``b_g0(t) = b0 + t b1``).  On the window of ``[0, L]``
(``L = 2``) and a fixed support bound of the family, the transition matrices are affine in ``t``:
``T_e(t) = T_e(b0) + t T_e(b1)``.  Fix a word ``w``, ``c = 2^-|w|`` and a sign ``s``.  Suppose, for
every ``t`` in an interval ``I``:

1. ``T_w(t)`` has a real eigenvalue ``lambda`` with ``s lambda > c``;
2. ``q(t) != 0``: the values ``phi_t(j)`` at the interior integers of the support are the unique
   solution of ``v_i = sum_m a_(2i-m)(t) v_m`` (all rows but the last) and ``sum v = 1`` (the last row),
   and ``q(t)`` is the determinant of that system;
3. ``u -> g_u^(g0)`` mod constants is injective on ``[0, L]``: the ``(g0+1)``-th differences of
   ``g_u = sum_(j in W) F_j phi_t(. - j)`` (``F = R u``, ``R`` the right inverse of the ``(g0+1)``-th
   difference matrix with ``F_0 = ... = F_g0 = 0``) at the points ``p / 2^M`` of ``[0, L]`` have full
   column rank ``d``, shown by one ``d x d`` minor (rows ``rows``).

Then ``S_t`` is not C^gamma for any ``t`` in ``I``.  Proof: if ``phi_t`` were C^gamma it would be
C^g0, and the nested-interval argument of :mod:`.spectral` gives, for the (real) eigenvector ``u`` of
``lambda`` (not in the kernel by 3), ``osc f^(g0) >= c' |lambda|^j`` on intervals of length
``2^(-j|w|) L``, while ``f^(g0)`` in C^1 keeps it ``<= C 2^(-j|w|)``: impossible when
``|lambda| > 2^-|w|``.  (So "not C^gamma" includes "the scheme does not converge to a C^gamma limit".)

*Exact certificates of 1-3 on a whole interval* (polynomials in ``t``, each given by its coefficients
and re-derived by the checker from its values at fixed integer points -- two polynomials of degree
``<= D`` that agree at ``D + 1`` points are equal):

* ``chi_t(x) = det(x I - T_w(t))`` has the factor ``(x - s c)^r`` for every ``t`` (checked at the
  ``D + 1 = |w| d + 1`` points), and ``P(t) = sigma Q_t(s c)`` with ``Q_t = chi_t / (x - s c)^r`` and
  ``sigma = 1`` (``s = 1``) or ``(-1)^(d - r)`` (``s = -1``).  ``Q_t`` is monic, so ``P(t) < 0`` gives a
  real root of ``Q_t`` beyond ``s c`` (intermediate values): condition 1.  (The factor is needed:
  ``c`` itself is always an eigenvalue, from the polynomials of degree ``g0 + 1``.)
* ``q(t)``: degree ``<= n - 1`` (``n`` interior integers); ``D(t) = q(t)^d det H_rows(t)``: a polynomial
  of degree ``<= d (n - 1 + M)`` (Cramer, then one factor ``a_j(t)`` per dyadic level).
* ``P < 0``, ``q != 0``, ``D != 0`` on ``I``: Sturm root counts (open ends: a root exactly at the end
  is allowed), and the sign of ``P`` at one point.

The end of the range is where ``P`` vanishes: an exact algebraic ``t*`` (irreducible factor and
isolating interval), or a rational.  Nothing is claimed at ``t*`` itself (the boundary case
``|lambda| = 2^-|w|`` is not decided here).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass
from fractions import Fraction
from math import comb
from typing import Optional

import flint

from ..certificates import fmt_decimal, fmt_rational
from ..laurent import Laurent, to_fmpq, to_fraction
from ..schemes import Family, SchemeError
from .transitions import transitions_on, word_product

L_WINDOW = 2
MAX_LEVEL = 5

THEOREM_NECESSARY = ("Daubechies-Lagarias 1992 / Rioul 1992, as in subdivcert.regularity.spectral, for every t of an interval: "
                     "if T_w(b_(gamma-1)(t)) has a real eigenvalue lambda with |lambda| > 2^-|w| and u -> g_u^(gamma-1) is "
                     "injective mod constants on [0, L], then phi_t is not C^gamma (osc of phi^(gamma-1) on the nested intervals "
                     "of length 2^(-j|w|) L is >= c |lambda|^j, while C^gamma keeps it <= C 2^(-j|w|))")


# ------------------------------------------------------------------ polynomials in t
def interpolate(points: list, values: list) -> list:
    """Coefficients (low first, Fractions) of the polynomial of degree < len(points) through the values
    (Newton's divided differences, exact)."""
    xs = [to_fmpq(Fraction(t)) for t in points]
    c = [to_fmpq(Fraction(v)) for v in values]
    n = len(xs)
    for k in range(1, n):
        for i in range(n - 1, k - 1, -1):
            c[i] = (c[i] - c[i - 1]) / (xs[i] - xs[i - k])
    P = flint.fmpq_poly([c[n - 1]])
    for i in range(n - 2, -1, -1):
        P = P * flint.fmpq_poly([-xs[i], 1]) + c[i]
    return [to_fraction(x) for x in P.coeffs()]


def eval_points(n: int, avoid=None) -> list:
    """The evaluation points of the certificates: ``0, 1, 2, ...`` skipping those where ``avoid(t) == 0``."""
    out, t = [], 0
    while len(out) < n:
        if avoid is None or avoid(Fraction(t)) != 0:
            out.append(Fraction(t))
        t += 1
        if t > 100 * n + 1000:
            raise ArithmeticError("no evaluation points")
    return out


# ------------------------------------------------------------------ the family's matrices
def support_bound(*ls: Laurent) -> tuple[int, int]:
    nz = [x for x in ls if not x.is_zero()]
    return min(x.support[0] for x in nz), max(x.support[1] for x in nz)


@dataclass(frozen=True)
class FamilyMatrices:
    """``T_e(t)`` of ``b_g0(t) = b0 + t b1`` on the window of ``[0, L]`` of the support bound ``[lo, hi]``."""

    T0: tuple
    T1: tuple

    @property
    def dim(self) -> int:
        return self.T0[0].nrows()

    def at(self, t: Fraction) -> tuple:
        tq = to_fmpq(t)
        return tuple(A + B * tq for A, B in zip(self.T0, self.T1))


def family_matrices(family: Family, g0: int, L: int = L_WINDOW) -> FamilyMatrices:
    b0, b1 = family.difference(g0)
    lo, hi = support_bound(b0, b1)
    return FamilyMatrices(transitions_on(b0, lo, hi, L), transitions_on(b1, lo, hi, L))


def eigen_factor(chi: "flint.fmpq_poly", root: Fraction) -> int:
    """The multiplicity of ``x - root`` in ``chi``."""
    lin = flint.fmpq_poly([-to_fmpq(root), 1])
    r = 0
    while chi.degree() >= 1 and chi(to_fmpq(root)) == 0:
        chi = chi // lin
        r += 1
    return r


def eigen_polynomial(fm: FamilyMatrices, word: tuple, sign: int) -> tuple[list, int]:
    """``(P coefficients, r)`` of condition 1 (module docstring)."""
    d = fm.dim
    m = len(word)
    c = Fraction(sign, 2 ** m)
    deg = m * d
    pts = eval_points(deg + 1)
    chis = [word_product(fm.at(t), word).charpoly() for t in pts]
    r = min(eigen_factor(ch, c) for ch in chis)
    lin = flint.fmpq_poly([-to_fmpq(c), 1]) ** r
    sigma = 1 if sign > 0 else (-1) ** (d - r)
    vals = []
    for ch in chis:
        Q, rem = divmod(ch, lin)
        assert rem == 0
        vals.append(sigma * to_fraction(Q(to_fmpq(c))))
    return interpolate(pts, vals), r


# ------------------------------------------------------------------ phi values and injectivity
def _mask(family: Family, t: Fraction) -> tuple[int, list]:
    a = family.a0 + family.a1 * t
    lo, hi = support_bound(family.a0, family.a1)
    return lo, [a.coeff(n) for n in range(lo, hi + 1)]


def q_system(family: Family, t: Fraction) -> "flint.fmpq_mat":
    """The matrix of condition 2 (rows: ``v_i - sum_m a_(2i-m) v_m`` for the interior integers but the last; then ones)."""
    lo, c = _mask(family, t)
    hi = lo + len(c) - 1
    idx = list(range(lo + 1, hi))
    n = len(idx)

    def coef(k):
        i = k - lo
        return c[i] if 0 <= i < len(c) else Fraction(0)

    rows = [[coef(2 * i - m) - (1 if i == m else 0) for m in idx] for i in idx[:-1]] + [[Fraction(1)] * n]
    return flint.fmpq_mat(n, n, [to_fmpq(x) for r in rows for x in r])


def phi_dyadic(family: Family, t: Fraction, level: int) -> Optional[dict]:
    """``{p: phi_t(p / 2^level)}`` from the system of condition 2 (None if ``q(t) = 0``); the dyadic levels by
    ``phi(p/2^M) = sum_j a_j phi((p - j 2^(M-1)) / 2^(M-1))`` as exact matrix products (FLINT)."""
    lo, c = _mask(family, t)
    hi = lo + len(c) - 1
    Mq = q_system(family, t)
    n = Mq.nrows()
    if Mq.det() == 0:
        return None
    sol = Mq.solve(flint.fmpq_mat(n, 1, [0] * (n - 1) + [1]))
    v = flint.fmpq_mat(hi - lo + 1, 1, [0] + [sol[k, 0] for k in range(n)] + [0])  # phi(lo) = phi(hi) = 0
    cq = [to_fmpq(x) for x in c]
    for M in range(1, level + 1):
        s_prev, s_new = 2 ** (M - 1), 2 ** M
        rows, cols = (hi - lo) * s_new + 1, (hi - lo) * s_prev + 1
        A = flint.fmpq_mat(rows, cols)
        for pi in range(rows):
            p = lo * s_new + pi
            for j in range(lo, hi + 1):
                qi = p - j * s_prev - lo * s_prev
                if 0 <= qi < cols and cq[j - lo] != 0:
                    A[pi, qi] = cq[j - lo]
        v = A * v
    s_l = 2 ** level
    return {lo * s_l + i: to_fraction(v[i, 0]) for i in range(v.nrows())}


@functools.lru_cache(maxsize=64)
def _diff_rows(n: int, order: int) -> list:
    return [[Fraction((-1) ** (order - (q - r)) * comb(order, q - r)) if 0 <= q - r <= order else Fraction(0) for q in range(n)]
            for r in range(n - order)]


@functools.lru_cache(maxsize=64)
def _right_inverse(n: int, order: int) -> list:
    """``n x (n - order)``: ``F_0 = ... = F_(order-1) = 0``, then forward substitution (``D R = I``)."""
    dim = n - order
    R = [[Fraction(0)] * dim for _ in range(n)]
    for col in range(dim):
        F = [Fraction(0)] * n
        for r in range(dim):
            s = sum(((-1) ** (order - t)) * comb(order, t) * F[r + t] for t in range(order))
            F[r + order] = (Fraction(1) if r == col else Fraction(0)) - s
        for i in range(n):
            R[i][col] = F[i]
    return R


def h_matrix(family: Family, g0: int, t: Fraction, level: int, L: int = L_WINDOW) -> Optional["flint.fmpq_mat"]:
    """The ``(g0+1)``-th differences of ``g_u`` at ``p / 2^level`` (rows) for ``u`` (columns), exact; None if ``q(t) = 0``
    or if the level has too few points for differences of that order."""
    lo, hi = support_bound(family.a0, family.a1)
    W = list(range(1 - hi, L - lo))
    if L * 2 ** level + 1 <= g0 + 1 or len(W) <= g0 + 1:
        return None  # too few points at this level for differences of order g0 + 1 (a finer level is needed)
    vals = phi_dyadic(family, t, level)
    if vals is None:
        return None
    G = [[vals.get(p - j * 2 ** level, Fraction(0)) for j in W] for p in range(L * 2 ** level + 1)]
    return _fmat(_diff_rows(len(G), g0 + 1)) * _mat(G) * _fmat(_right_inverse(len(W), g0 + 1))


def _mat(rows) -> "flint.fmpq_mat":
    return flint.fmpq_mat(len(rows), len(rows[0]), [to_fmpq(x) for r in rows for x in r])


@functools.lru_cache(maxsize=64)
def _fmat_cached(rows: tuple) -> "flint.fmpq_mat":
    return _mat(rows)


def _fmat(rows) -> "flint.fmpq_mat":
    return _fmat_cached(tuple(tuple(r) for r in rows))


def injectivity_rows(family: Family, g0: int, t: Fraction, d: int) -> Optional[tuple[int, list]]:
    """``(level, rows)``: the smallest dyadic level with ``rank H = d`` at ``t``, and ``d`` rows of a non-zero minor."""
    for M in range(1, MAX_LEVEL + 1):
        H = h_matrix(family, g0, t, M)
        if H is None or H.nrows() < d or H.rank() < d:
            continue
        Ht = H.transpose()
        R, rank = Ht.rref()
        rows = []
        for i in range(rank):
            rows.append(next(j for j in range(Ht.ncols()) if R[i, j] != 0))
        return M, rows
    return None


def q_polynomial(family: Family) -> list:
    n = q_system(family, Fraction(0)).nrows()
    pts = eval_points(n)
    return interpolate(pts, [to_fraction(q_system(family, t).det()) for t in pts])


def minor_polynomial(family: Family, g0: int, level: int, rows: list, d: int, qpoly: list) -> list:
    """``D(t) = q(t)^d det H_rows(t)`` (module docstring), by interpolation at the certificate's points."""
    n = q_system(family, Fraction(0)).nrows()
    deg = d * (n - 1 + level)
    qf = flint.fmpq_poly([to_fmpq(c) for c in qpoly]) if qpoly else flint.fmpq_poly(0)
    pts = eval_points(deg + 1, lambda t: qf(to_fmpq(t)))
    vals = []
    for t in pts:
        H = h_matrix(family, g0, t, level)
        sub = flint.fmpq_mat(d, d, [H[i, j] for i in rows for j in range(d)])
        vals.append(to_fraction(qf(to_fmpq(t)) ** d * sub.det()))
    return interpolate(pts, vals)


# ------------------------------------------------------------------ intervals
def _poly(coeffs) -> "flint.fmpz_poly":
    """A positive integer multiple of the rational polynomial (same signs everywhere)."""
    import math

    cs = [Fraction(c) for c in coeffs]
    den = 1
    for c in cs:
        den = den * c.denominator // math.gcd(den, c.denominator)
    return flint.fmpz_poly([int(c * den) for c in cs])


def nonzero_on(coeffs: list, lo: Fraction, hi: Fraction, open_lo: bool, open_hi: bool) -> bool:
    """Proved: the polynomial has no root in the interval (exact; open ends may be roots)."""
    from ..tension.ends import no_root_in, no_root_in_open, sgn_at

    f = _poly(coeffs)
    if f.is_zero():
        return False
    if open_lo or open_hi:
        if open_lo and open_hi:
            return no_root_in_open(f, lo, hi)
        # one open end: divide out a root exactly there, then the closed test
        t = lo if open_lo else hi
        lin = flint.fmpz_poly([-t.numerator, t.denominator])
        while f.degree() >= 1 and sgn_at(f, t) == 0:
            f = divmod(f, lin)[0]
    return no_root_in(f, lo, hi)


@dataclass
class NecessaryPiece:
    """Not C^gamma for every t in ``[lo, hi]`` (ends open where flagged); the data of the module docstring."""

    lo: Fraction
    hi: Fraction
    open_lo: bool
    open_hi: bool
    word: tuple
    sign: int
    r: int
    P: list
    level: int
    rows: list
    D: list
    q: list
    end: Optional[dict]  # the exact t* where P vanishes at the inner end: defining poly, isolating interval, decimal
    g0: int

    def interval_text(self) -> str:
        return (("(" if self.open_lo else "[") + fmt_decimal(self.lo, 15) + ", " + fmt_decimal(self.hi, 15)
                + (")" if self.open_hi else "]"))

    def record(self) -> dict:
        return {"interval": [fmt_rational(self.lo), fmt_rational(self.hi)], "open": [self.open_lo, self.open_hi],
                "word": list(self.word), "sign": self.sign, "multiplicity": self.r, "L": L_WINDOW, "gamma0": self.g0,
                "P": [fmt_rational(c) for c in self.P], "injective_level": self.level, "rows": list(self.rows),
                "D": [fmt_rational(c) for c in self.D], "q": [fmt_rational(c) for c in self.q], "end": self.end}


def prove_piece(family: Family, gamma: int, word: tuple, sign: int, lo: Fraction, hi: Fraction, open_lo: bool,
                open_hi: bool, end: Optional[dict], fm: Optional[FamilyMatrices] = None, P=None, r=None) -> Optional[NecessaryPiece]:
    """The certificate data that the interval is not C^gamma, or None when a condition is not proved on it."""
    from ..tension.ends import sgn_at

    g0 = gamma - 1
    if g0 < 0:
        raise SchemeError("the necessary side needs gamma >= 1")
    fm = fm or family_matrices(family, g0)
    if P is None:
        P, r = eigen_polynomial(fm, word, sign)
    if not nonzero_on(P, lo, hi, open_lo, open_hi):
        return None
    probe = hi if not open_hi else (lo if not open_lo else (lo + hi) / 2)
    if sgn_at(_poly(P), probe) >= 0:
        return None
    qp = q_polynomial(family)
    if not nonzero_on(qp, lo, hi, open_lo, open_hi):
        return None
    d = fm.dim
    mid = (lo + hi) / 2
    inj = injectivity_rows(family, g0, mid, d)
    if inj is None:
        return None
    level, rows = inj
    D = minor_polynomial(family, g0, level, rows, d, qp)
    if not nonzero_on(D, lo, hi, open_lo, open_hi):
        return None
    return NecessaryPiece(lo, hi, open_lo, open_hi, tuple(word), sign, r, P, level, rows, D, qp, end, g0)


def exact_root_record(f: "flint.fmpz_poly", lo: Fraction, hi: Fraction) -> dict:
    """The exact t* in ``[lo, hi]``: a rational, or an irreducible factor and its isolating interval."""
    from ..tension.ends import sgn_at

    _c, facs = f.factor()
    for g, _e in facs:
        if g.degree() == 1:
            cf = g.coeffs()
            t = Fraction(-int(cf[0]), int(cf[1]))
            if lo <= t <= hi:
                return {"rational": fmt_rational(t), "decimal": fmt_decimal(t, 20)}
            continue
        a, b = sgn_at(g, lo), sgn_at(g, hi)
        if a != 0 and b != 0 and a != b:
            return {"defining_poly": [str(int(c)) for c in g.coeffs()], "isolating": [fmt_rational(lo), fmt_rational(hi)],
                    "decimal": fmt_decimal(lo, 15)}
    return {"isolating": [fmt_rational(lo), fmt_rational(hi)], "decimal": fmt_decimal(lo, 15)}
