"""Parameter ranges of one-parameter families: whole-interval proofs and exact endpoints.

For a :class:`~subdivcert.schemes.Family` ``a_t = a0 + t a1`` and an order
gamma the set ``R = {t in window : (1+z)^(gamma+1) | a_t and N_l(b_gamma(t)) < 1}``
is computed as a list of connected components (there may be several; none
is assumed).  ``b_gamma(t) = b0 + t b1`` (:meth:`Family.difference`), so every
coefficient ``c_n(t)`` of ``b_gamma(t)^[l]`` is a polynomial in t of degree
<= l.  Theorem used: Dyn 1992 Thm 3.4 / Dyn-Levin 2002 Cor. 4.11
(``N_l(b_gamma) < 1`` implies C^gamma).

What is proved (each item re-checkable from the certificate, see
``docs/certificates.md`` kind ``range``):

* **cover**: closed rational intervals ``[lo, hi]`` with a rational ``bound < 1``
  such that ``N_l(b_gamma(t)) <= bound`` for every t of the interval.  Two
  rigorous bounds are used.  (a) A float64 *ball* bound over all classes
  (:func:`family_bound`): with midpoint ``m`` and radius ``r``, the envelope
  recursions ``E_l = (|b(m)| + r|b1|) E_{l-1}(z^2)`` and
  ``R_l = |b(m)| R_{l-1}(z^2) + r|b1| E_{l-1}(z^2)`` bound the Taylor tail
  ``sum_{k>=1} r^k |d_{n,k}| <= R_l,n`` (induction on l; all terms are
  non-negative), and ``|c_n(m)|`` is enclosed as in
  :func:`subdivcert.norms.norm_enclosure` (Higham §3.1 a-priori bound), so the
  bound is never below the checker's Taylor bound.  (b) For the few "hot"
  classes that are still undecided, the exact Taylor bound
  ``sum_n sum_k |d_{n,k}| r^k`` from the exact class polynomials
  (:func:`class_polynomials`).  A sub-interval inherits the ball bound of the
  other classes from an enclosing interval: the Taylor bound is monotone under
  inclusion of intervals (expand ``c_n(m' + s)`` around m, triangle inequality).
* **outside**: intervals with a class j and
  ``sum_{n in j} max(0, |d_{n,0}| - sum_{k>=1} |d_{n,k}| r^k) >= 1``.
* **ends**: a bracket ``[t_in, t_out]`` of width <= 1e-12 max(1, |t|), ``t_in``
  the last cover point and ``N_l(t_out) >= 1`` proved exactly (an exact class
  sum at the rational t_out is already >= 1).
* **exact end** (where it can be had): the classes reaching 1 on the bracket,
  fixed signs of their coefficients there (Taylor-proved), the exact polynomial
  ``P_j(t) - 1``, an irreducible factor over Q with the root, and a rational
  isolating interval (arb enclosures of all complex roots + a sign change:
  exactly one root in the interval), 20 significant digits.
* **degenerate ends**: where the bracket's outside point t0 has ``N_l(t0) = 1``
  exactly (e.g. Chaikin at w = 0 in the DFH family), the component is open at t0:
  the contract's one-sided argument (:func:`_degenerate_ok`) proves ``N_l < 1`` on
  the punctured side between t0 and the cover; the end is then ``degenerate``
  (t0 exact), otherwise it stays a bracket.

Precision tiers (each gives rigorous bounds; which one is used is a speed policy only):

1. the window-wide float64 Taylor store (:class:`_TaylorStore`);
2. local float64 stores, re-expanded around a node once it is ``SUB_RATIO`` times
   narrower than its store and the store's rounding term still exceeds ``SUB_ERR``
   (the a-priori term ``theta (|b(m)| + sigma |b1|)^[l]`` shrinks with sigma);
3. fixed-point FLINT stores (``prec`` fractional bits, :meth:`_TaylorStore._fixed_chain`),
   built once per store and shared below it, where float64 is hopeless (rounding
   term > 1: CLLY S_L for L >= 12, where ``|b|^[13]`` class sums reach 1e12-1e14) or
   at its floor with more than ``HOTMAX`` hot classes;
4. exact integer Taylor bounds for the few hot classes near an endpoint.

A deterministic budget ``max_evals`` (all-class bound evaluations) and ``max_stores``
still bound the work; when exhausted the result has kind ``unknown`` and nothing is
claimed beyond the components that were fully proved.

Only a speed-up, not a proof: the float search that orders the bisection, the
choice of "hot" classes and of the precision tier, the root approximations from arb.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Callable, Optional, Sequence

import flint
import numpy as np

from . import norms
from .certificates import FORMAT, family_record, fmt_decimal, fmt_rational
from .laurent import Laurent, to_fraction
from .schemes import Family, SchemeError

HYPOTHESES = [
    "Dyn 1992, Thm 3.4 / Dyn-Levin 2002, Cor. 4.11: N_l(b_gamma) < 1 for some l implies C^gamma",
    "every coefficient of b_gamma(t)^[l] is a polynomial in t of degree <= l (a_t affine in t)",
]

U = norms.U
U_F = float(U)
HOTMAX = 24  # classes handled exactly below a ball evaluation
SUB_ERR = 1e-9  # a store whose rounding term exceeds this may be re-expanded around a node ...
SUB_RATIO = 16  # ... once the node is this many times narrower than the store's scale
MAX_STORES = 48  # default budget of local stores per certify_range call (deterministic)
_SAFE = 1 + 2.0 ** -40  # float-evaluation safety factor on the final bound formula


def _tol(t: Fraction) -> Fraction:
    return Fraction(1, 10 ** 12) * max(Fraction(1), abs(t))


# ---------------------------------------------------------------- the data of a (family, gamma)
class _Problem:
    """``b_gamma(t) = (B0 + t B1) / D`` over a common exponent range ``[lo, hi]``."""

    def __init__(self, b0: Laurent, b1: Laurent, ell: int):
        if ell < 1:
            raise SchemeError("ell must be >= 1")
        self.ell = ell
        self.b0, self.b1 = b0, b1
        nz = [x for x in (b0, b1) if not x.is_zero()]
        if not nz:
            raise SchemeError("the family's difference symbol is identically zero")
        self.lo = min(x.support[0] for x in nz)
        self.hi = max(x.support[1] for x in nz)
        d0 = b0.as_dict()
        d1 = b1.as_dict()
        self.f0 = [d0.get(n, Fraction(0)) for n in range(self.lo, self.hi + 1)]
        self.f1 = [d1.get(n, Fraction(0)) for n in range(self.lo, self.hi + 1)]
        D = 1
        for c in self.f0 + self.f1:
            D = D * c.denominator // math.gcd(D, c.denominator)
        self.D = D
        self.B0 = [int(c * D) for c in self.f0]
        self.B1 = [int(c * D) for c in self.f1]
        self.m = len(self.f0)
        self.e = self.lo * (2 ** ell - 1)  # lowest exponent of b^[l]
        self.M = 2 ** ell
        self._cls: dict[int, "ClassPolys"] = {}
        self.store = None
        self.max_stores = MAX_STORES  # budget of local stores (set per call by certify_range)
        self._mats: dict = {}
        self.b1abs = np.abs(np.array([float(c) for c in self.f1]))
        # a-priori constants (exact), see the module docstring
        m = self.m
        theta = ((1 + U) * (1 + norms._gamma(m))) ** ell - 1
        K = -(-((self.m - 1) * (self.M - 1) + 1) // self.M) + 1
        gK = norms._gamma(K + 1)
        F2 = 1 / (1 - norms._gamma(2 * m + 2)) ** ell
        assert theta < Fraction(1, 2 ** 30) and gK < Fraction(1, 2 ** 30)
        self.c_theta = float(theta * F2 / (1 - gK) ** 2) * (1 + 2.0 ** -50)
        self.c_R = float(F2 / (1 - gK) ** 2) * (1 + 2.0 ** -50)
        self.c_S = float(1 / (1 - gK)) * (1 + 2.0 ** -50)
        self.c_Sl = float(1 / (1 + gK)) * (1 - 2.0 ** -50)
        self.slack = 2.0 ** -900 * ((m - 1) * self.M + 1)

    def at(self, t: Fraction) -> Laurent:
        return self.b0 + self.b1 * t

    # ---- float ball bound over an interval, all classes
    def ball(self, lo: Fraction, hi: Fraction):
        """Per-class rigorous ``(upper, lower)`` float arrays over ``[lo, hi]`` (see module docstring)."""
        mid = (lo + hi) / 2
        r = (hi - lo) / 2
        bm = np.array([float(a + mid * b) for a, b in zip(self.f0, self.f1)])
        a_up = np.abs(bm) * (1 + 2.0 ** -50)
        rho = self.b1abs * float(r) * (1 + 2.0 ** -50)
        ear = a_up + rho
        c = np.ones(1)
        E = np.ones(1)
        R = np.zeros(1)
        for _ in range(self.ell):
            n = 2 * len(c) - 1
            uc = np.zeros(n); uc[::2] = c
            uE = np.zeros(n); uE[::2] = E
            uR = np.zeros(n); uR[::2] = R
            c = np.convolve(uc, bm)
            R = np.convolve(uR, a_up) + np.convolve(uE, rho)
            E = np.convolve(uE, ear)
        if not (np.all(np.isfinite(E)) and np.all(np.isfinite(R))):
            raise OverflowError("float overflow in the ball bound")
        S = norms.class_sums_float(c, self.e, self.ell)
        Es = norms.class_sums_float(E, self.e, self.ell)
        Rs = norms.class_sums_float(R, self.e, self.ell)
        upper = (S * self.c_S + Es * self.c_theta + Rs * self.c_R) * _SAFE + self.slack
        lower = (S * self.c_Sl) * (1 - 2.0 ** -40) - (Es * self.c_theta + Rs * self.c_R) * _SAFE - self.slack
        self.last_mid_sums = S  # estimate only: float class sums at the midpoint
        return upper, lower

    # ---- float Taylor store: all coefficients as polynomials in x = (t - m0)/sigma
    def build_store(self, m0: Fraction, sigma: Fraction, prec: Optional[int] = None) -> "_TaylorStore":
        return _TaylorStore(self, m0, sigma, prec)

    def float_classes(self, t: Fraction) -> np.ndarray:
        """Estimate only: float class sums at t."""
        bf = np.array([float(a + t * b) for a, b in zip(self.f0, self.f1)])
        return norms.class_sums_float(norms.iterated_float(bf, self.ell), self.e, self.ell)

    def classes(self, j: int) -> "ClassPolys":
        cp = self._cls.get(j)
        if cp is None:
            cp = class_polynomials(self, j)
            self._cls[j] = cp
        return cp


class _TaylorStore:
    """Float Taylor coefficients ``D[n, k]`` of every ``c_n(m0 + sigma x)`` with an a-priori error bound.

    ``D`` is computed by ``c_l[k] = b(m0) c_{l-1}[k](z^2) + sigma b1 c_{l-1}[k-1](z^2)``;
    the non-negative envelope chain ``A`` (same recursion with |.|) bounds the
    rounding error: ``|D^ - D| <= theta A`` with ``1 + theta = ((1+u)(1+gamma_{2m+1}))^l``
    (Higham §3.1), and ``A <= A^ / (1 - theta)``.  Re-centring at ``x0``
    (``d'_k = sum_i binom(i,k) x0^(i-k) D_i``) is a float matrix product whose
    error is bounded by ``2 gamma_64 (|D^| + E0) |T|`` plus the carried ``E0 |T|``.
    The bound for ``[lo, hi]`` is the Taylor bound at a representable centre
    ``m' = m0 + sigma x0`` with a radius covering ``[lo, hi]``; the checker's
    Taylor bound at the true midpoint is never larger (monotonicity).
    """

    def __init__(self, prob: "_Problem", m0: Fraction, sigma: Fraction, prec: Optional[int] = None):
        self.prob, self.m0, self.sigma = prob, m0, sigma
        self.prec = prec
        self.D, self.E0, n = self._float_chain() if prec is None else self._fixed_chain(prec)
        self.g = float(norms._gamma(64)) * 2
        self.B = np.abs(self.D) * self.g + self.E0
        self.slack_rel = 1e-240 * float(np.abs(self.D).sum() + 1)
        self.ncls = prob.M
        K = -(-n // prob.M)
        self.gK = float(norms._gamma(K + 1))
        self.pad = (-n) % prob.M
        self.slack = 2.0 ** -900 * n
        # the store's precision floor (estimate only, it steers sub-store builds): the largest class sum
        # of the a-priori error E0 at |x| <= 1, which no re-centring inside this store can go below
        self.floor = float(self._class_sum(self.E0.sum(axis=1)).max())
        self.dsum = float(self._class_sum(np.abs(self.D).sum(axis=1)).max())  # estimate: Taylor-coefficient size
        self.final = False  # True: a sub-store would not be more precise (set by the store policy)
        self.upgrade = None  # the fixed-point version of this store, once built

    def _fixed_chain(self, prec: int):
        """The Taylor store in fixed-point integers (FLINT), ``prec`` fractional bits: the precision tier.

        With ``delta = 2^-prec``, ``a0 = b(m0)``, ``a1 = sigma b1`` (exact), ``A_i = floor(2^prec a_i)``,
        and ``X_l[k] = (A0 X_(l-1)[k](z^2) + A1 X_(l-1)[k-1](z^2)) / 2^prec`` rounded to integers
        with an error below one unit (checked by :func:`subdivcert.norms.scaled_down`; exact integer
        products), the represented ``c^_l[k] = X_l[k] delta`` satisfies ``|c^_l[k] - c_l[k]|_inf <= e_l[k]``,
        ``e_l[k] = m delta (H[k] + H[k-1]) + beta0 e_(l-1)[k] + beta1 e_(l-1)[k-1] + delta`` with
        ``H >= |c^_(l-1)|_inf`` (integer heights) and ``beta_i = sum |a_i|`` (the split
        ``A c^ - a c = (A - a) c^ + a (c^ - c)``).  The conversion to float adds ``u |D^| / (1 - u)``.
        The bound arithmetic is exact (Fractions); only the final float is rounded up.
        """
        prob = self.prob
        l, m = prob.ell, prob.m
        a0 = [f0 + self.m0 * f1 for f0, f1 in zip(prob.f0, prob.f1)]
        a1 = [self.sigma * f1 for f1 in prob.f1]
        P0 = flint.fmpz_poly([math.floor(c * 2 ** prec) for c in a0])
        P1 = flint.fmpz_poly([math.floor(c * 2 ** prec) for c in a1])
        beta0, beta1 = sum(abs(c) for c in a0), sum(abs(c) for c in a1)
        delta = Fraction(1, 2 ** prec)
        one = 1 << prec
        X = [flint.fmpz_poly([one])]
        e = [Fraction(0)]
        for lev in range(1, l + 1):
            H = [Fraction(2 ** x.height_bits(), 2 ** prec) for x in X]
            up = [x.inflate(2) for x in X]
            nX, ne = [], []
            for k in range(lev + 1):
                acc = None
                ek = delta
                if k < lev:
                    acc = P0 * up[k]
                    ek += m * delta * H[k] + beta0 * e[k]
                if k >= 1:
                    t = P1 * up[k - 1]
                    acc = t if acc is None else acc + t
                    ek += m * delta * H[k - 1] + beta1 * e[k - 1]
                nX.append(norms.scaled_down(acc, prec))
                ne.append(ek)
            X, e = nX, ne
        n = (m - 1) * (2 ** l - 1) + 1
        D = np.zeros((n, l + 1))
        for k, x in enumerate(X):
            cs = x.coeffs()
            if cs:
                D[:len(cs), k] = np.array([int(c) for c in cs], dtype=np.float64)
        D *= 2.0 ** -prec  # exact scaling (no underflow at these magnitudes; checked below)
        if not np.all(np.isfinite(D)):
            raise OverflowError("float overflow in the fixed-point Taylor store")
        ef = np.array([float(x) for x in e]) * (1 + 2.0 ** -50)
        E0 = np.abs(D) * float(2 * U) + ef[None, :] + 2.0 ** -1000
        return D, E0, n

    def _float_chain(self):
        prob = self.prob
        l = prob.ell
        m0, sigma = self.m0, self.sigma
        bm = np.array([float(a + m0 * b) for a, b in zip(prob.f0, prob.f1)])
        bs = np.array([float(sigma * b) for b in prob.f1])
        am = np.abs(bm) * (1 + 2.0 ** -50)
        asg = np.abs(bs) * (1 + 2.0 ** -50)
        D = [np.ones(1)] + [None] * l
        A = [np.ones(1)] + [None] * l
        n = 1
        m = len(bm)
        out_len = lambda n: 2 * n + m - 2  # noqa: E731  length of conv(upsample(x), ker), len(x) = n

        def upconv(x, ker):
            # conv(upsample_2(x), ker) == interleave(conv(x, ker[0::2]), conv(x, ker[1::2])): the same
            # dot products with the zero terms left out (so the same a-priori error bound), half the work
            out = np.zeros(out_len(len(x)))
            out[0::2] = np.convolve(x, ker[0::2])
            if m > 1:
                out[1::2] = np.convolve(x, ker[1::2])
            return out

        for lev in range(1, l + 1):
            newD, newA = [], []
            for k in range(lev + 1):
                acc = accA = None
                for src, ker, kerA in ((k, bm, am), (k - 1, bs, asg)):
                    if 0 <= src < lev and D[src] is not None:
                        c1, c2 = upconv(D[src], ker), upconv(A[src], kerA)
                        acc = c1 if acc is None else acc + c1
                        accA = c2 if accA is None else accA + c2
                newD.append(acc); newA.append(accA)
            D = newD + [None] * (l - lev)
            A = newA + [None] * (l - lev)
            n = len(newD[0])
        Dm = np.stack(D, axis=1)  # (n, l+1)
        Aa = np.stack(A, axis=1)
        if not (np.all(np.isfinite(Dm)) and np.all(np.isfinite(Aa))):
            raise OverflowError("float overflow in the Taylor store")
        m = prob.m
        theta = ((1 + U) * (1 + norms._gamma(2 * m + 1))) ** l - 1
        assert theta < Fraction(1, 2 ** 30)
        return Dm, Aa * (float(theta / (1 - theta)) * (1 + 2.0 ** -40)), n


    def _recentre(self, lo: Fraction, hi: Fraction):
        """``(d, T, rho)``: float Taylor coefficients at the representable centre, the shift matrix, the radius."""
        mid = (lo + hi) / 2
        x0 = float((mid - self.m0) / self.sigma)
        if abs(x0) < 1e-18:  # avoid subnormal powers (slow); the radius below covers the shift
            x0 = 0.0
        centre = self.m0 + self.sigma * Fraction(x0)
        rad = max(abs(hi - centre), abs(lo - centre)) / self.sigma
        rho = float(rad) * (1 + 2.0 ** -50)
        l = self.prob.ell
        T = np.zeros((l + 1, l + 1))
        for i in range(l + 1):
            for k in range(i + 1):
                T[i, k] = math.comb(i, k) * x0 ** (i - k)
        T[np.abs(T) < 1e-250] = 0.0  # dropped terms are < 1e-250 |D|: covered by the slack
        # BLAS (any summation order, FMA or not) is within the same a-priori bound gamma_(l+1) <= g
        d = self.D @ T
        return d, T, rho

    def _class_sum(self, v):
        if self.pad:
            v = np.concatenate([v, np.zeros(self.pad)])
        s = v.reshape(-1, self.ncls).sum(axis=0)
        return np.roll(s, self.prob.e % self.ncls)

    def bounds(self, lo: Fraction, hi: Fraction):
        """Per-class rigorous ``(upper, lower)`` float arrays over ``[lo, hi]``.

        With ``err = B |T| (1 + g)`` the bound on the re-centred coefficients' error, the
        weighted sums are taken in the other order, ``err rho^k = B (|T| rho^k) (1 + g)``
        (non-negative terms, exact identity; the two extra float roundings, relative
        ``gamma_(l+1)`` each, are covered by the ``1 + 2^-45`` factors).  All sums are of
        non-negative terms, so relative safety factors cover their rounding.
        """
        d, T, rho = self._recentre(lo, hi)
        l = self.prob.ell
        rv = np.array([max(rho ** k, 1e-250) if rho > 0 else (1.0 if k == 0 else 0.0) for k in range(l + 1)]) * (1 + 2.0 ** -45)
        rt = rv.copy(); rt[0] = 0.0
        aT = np.abs(T)
        W = np.stack([aT @ rv, aT[:, 0], aT @ rt], axis=1) * (1 + 2.0 ** -45)  # (l+1, 3)
        E = (self.B @ W) * ((1 + self.g) * (1 + 2.0 ** -45))  # err weighted: all, k=0, tail
        ad = np.abs(d)
        V = ad @ np.stack([rv, rt], axis=1)  # |d| weighted: all, tail
        upn = V[:, 0] + E[:, 0]
        tail = (V[:, 1] + E[:, 2]) * (1 + 2.0 ** -45)
        lown = np.maximum(0.0, ad[:, 0] - E[:, 1] - tail)
        up = self._class_sum(upn) * (1 + 2.0 ** -40) / (1 - self.gK) + self.slack + self.slack_rel
        lw = self._class_sum(lown) * (1 - 2.0 ** -40) / (1 + self.gK) - self.slack - self.slack_rel
        self.last_mid_sums = self._class_sum(ad[:, 0])
        self.last_err = float(self._class_sum(E[:, 0]).max())  # estimate only: rounding part of the bound
        return up, lw


@dataclass
class ClassPolys:
    """Class j of ``b(t)^[l]``: coefficient of ``z^(exps[i])`` is ``sum_k C[i][k] t^k / den``."""

    j: int
    exps: list[int]
    C: list[list[int]]
    den: int
    ell: int

    def taylor(self, m: Fraction) -> tuple[list[list[int]], int]:
        """Integer Taylor coefficients at m: ``d_{i,k} = X[i][k] / (den q^l)`` with m = p/q."""
        p, q = m.numerator, m.denominator
        l = self.ell
        # T[i][k] = binom(i,k) p^(i-k) q^(l-(i-k)) : d_k = sum_i C_i binom(i,k) m^(i-k)
        pw_p = [p ** a for a in range(l + 1)]
        pw_q = [q ** a for a in range(l + 1)]
        T = flint.fmpz_mat(l + 1, l + 1, [math.comb(i, k) * pw_p[i - k] * pw_q[l - (i - k)] if i >= k else 0
                                          for i in range(l + 1) for k in range(l + 1)])
        X = self._mat() * T
        rows = X.nrows()
        ent = [int(x) for x in X.entries()]
        return [ent[i * (l + 1):(i + 1) * (l + 1)] for i in range(rows)], self.den * q ** l

    def _mat(self):
        if not hasattr(self, "_fm"):
            self._fm = flint.fmpz_mat(len(self.C), self.ell + 1, [x for row in self.C for x in row])
        return self._fm

    def weighted(self, lo: Fraction, hi: Fraction):
        """``(X, w, D)``: integer Taylor rows at the midpoint, weights ``w_k = u^k v^(l-k)`` with
        ``r = u/v``, so that ``d_{n,k} r^k = X[n][k] w[k] / D``."""
        X, den = self.taylor((lo + hi) / 2)
        r = (hi - lo) / 2
        u, v = r.numerator, r.denominator
        l = self.ell
        return X, [u ** k * v ** (l - k) for k in range(l + 1)], den * v ** l

    def upper(self, lo: Fraction, hi: Fraction) -> Fraction:
        """Exact Taylor bound ``sum_n sum_k |d_{n,k}| r^k`` over [lo, hi]."""
        X, w, D = self.weighted(lo, hi)
        l = self.ell
        tot = 0
        for k in range(l + 1):
            s = sum(abs(row[k]) for row in X)
            tot += s * w[k]
        return Fraction(tot, D)

    def lower(self, lo: Fraction, hi: Fraction) -> Fraction:
        """Exact ``sum_n max(0, |d_{n,0}| - sum_{k>=1} |d_{n,k}| r^k)`` over [lo, hi]."""
        X, w, D = self.weighted(lo, hi)
        l = self.ell
        tot = 0
        for row in X:
            x = abs(row[0]) * w[0] - sum(abs(row[k]) * w[k] for k in range(1, l + 1))
            if x > 0:
                tot += x
        return Fraction(tot, D)

    def value_abs(self, t: Fraction) -> Fraction:
        """Exact ``sum_n |c_n(t)|`` at a rational t (a lower bound for N_l(t))."""
        return sum((abs(v) for v in self.values(t)), Fraction(0))

    def values(self, t: Fraction) -> list[Fraction]:
        out = []
        for row in self.C:
            v = 0
            for c in reversed(row):
                v = v * t + c
            out.append(v / self.den)
        return out

    def poly(self, i: int):
        return flint.fmpq_poly([flint.fmpq(c, self.den) for c in self.C[i]])


def class_polynomials(prob: _Problem, j: int) -> ClassPolys:
    """The class-j coefficients of ``b(t)^[l]`` as exact polynomials in t.

    Transition-matrix recursion: with ``v^l_n`` the coefficient of
    ``z^(j_l + 2^l n)`` (``j_l = j mod 2^l``), ``b^[l](z) = b^[l-1](z) b(z^(2^(l-1)))``
    gives ``v^l_n = sum_p b_{e + 2n - p} v^(l-1)_p`` with e the l-th binary digit
    of j.  Exact (integers over ``D^l``).  Checked against
    :func:`subdivcert.norms.class_sums_exact` in the tests.
    """
    l = prob.ell
    if not 0 <= j < prob.M:
        raise ValueError("class index out of range")
    ncol = l + 1
    v = flint.fmpz_mat(1, ncol, [1] + [0] * l)
    plo = phi = 0
    sh = flint.fmpz_mat(ncol, ncol, [1 if c == r + 1 else 0 for r in range(ncol) for c in range(ncol)])
    for lev in range(1, l + 1):
        e = (j >> (lev - 1)) & 1
        nlo = -((-(prob.lo - e + plo)) // 2)
        nhi = (prob.hi - e + phi) // 2
        key = (e, plo, phi)
        mats = prob._mats.get(key)
        if mats is None:
            rows, cols = nhi - nlo + 1, phi - plo + 1
            e0, e1 = [], []
            for n in range(nlo, nhi + 1):
                for p in range(plo, phi + 1):
                    k = e + 2 * n - p
                    if prob.lo <= k <= prob.hi:
                        e0.append(prob.B0[k - prob.lo]); e1.append(prob.B1[k - prob.lo])
                    else:
                        e0.append(0); e1.append(0)
            mats = (flint.fmpz_mat(rows, cols, e0), flint.fmpz_mat(rows, cols, e1))
            prob._mats[key] = mats
        A0, A1 = mats
        v = A0 * v + (A1 * v) * sh
        plo, phi = nlo, nhi
    ent = [int(x) for x in v.entries()]
    C = [ent[i * ncol:(i + 1) * ncol] for i in range(v.nrows())]
    exps = [j + prob.M * n for n in range(plo, phi + 1)]
    # drop identically-zero rows at the edges? keep all: order of exponent, zero rows have sign 0
    return ClassPolys(j, exps, C, prob.D ** l, l)


# ---------------------------------------------------------------- public data types
@dataclass
class ExactEndpoint:
    classes: list[int]
    signs: dict[int, list[int]]
    poly: list[Fraction]  # P_j(t) - 1, low degree first
    defining_poly: list[int]
    isolating: tuple[Fraction, Fraction]
    decimal: str
    cls: int

    def record(self) -> dict:
        return {
            "classes": list(self.classes),
            "signs": {str(j): s for j, s in sorted(self.signs.items())},
            "poly": [fmt_rational(c) for c in self.poly],
            "defining_poly": [str(c) for c in self.defining_poly],
            "isolating": [fmt_rational(self.isolating[0]), fmt_rational(self.isolating[1])],
            "decimal": self.decimal,
            "class": self.cls,
        }


@dataclass
class End:
    type: str  # 'bracket' | 'degenerate' (open at t0 = t_out, exact) | 'window' | 'unresolved' (internal: never recorded)
    t_in: Fraction
    t_out: Fraction
    out_reason: str = "norm"
    exact: Optional[ExactEndpoint] = None
    reason: str = ""  # why no exact endpoint (when exact is None)

    def record(self) -> dict:
        if self.type == "degenerate":  # open at t0 = t_out; the cover reaches t_in = t0 -/+ r
            side = "right" if self.t_in > self.t_out else "left"
            return {"type": "degenerate", "t0": fmt_rational(self.t_out), "r": fmt_rational(abs(self.t_in - self.t_out)), "side": side}
        d = {"type": self.type, "t_in": fmt_rational(self.t_in), "t_out": fmt_rational(self.t_out), "out_reason": self.out_reason}
        if self.exact is not None:
            d["exact"] = self.exact.record()
        if self.reason:
            d["note"] = self.reason
        return d

    def decimal(self, digits: int = 12) -> str:
        if self.type == "degenerate":
            return fmt_decimal(self.t_out, digits)
        if self.exact is not None:
            return fmt_decimal((self.exact.isolating[0] + self.exact.isolating[1]) / 2, digits)
        return fmt_decimal(self.t_in, digits)


@dataclass
class Component:
    cover: list[tuple[Fraction, Fraction, Fraction]]
    lower: End
    upper: End

    def record(self) -> dict:
        return {"cover": [[fmt_rational(a), fmt_rational(b), fmt_rational(c)] for a, b, c in self.cover],
                "lower": self.lower.record(), "upper": self.upper.record()}


@dataclass
class PointResult:
    t: Fraction
    ell: int
    norm: Fraction
    inside: bool


@dataclass
class RangeResult:
    family: dict  # family_record
    gamma: int
    ell: int
    kind: str  # 'interval' | 'point' | 'empty' (whole window proved outside) | 'unknown' (budget exhausted, or
    #            undecided pieces and no component: a range certificate claiming nothing inside)
    window: Optional[tuple[Fraction, Fraction]] = None
    components: list[Component] = field(default_factory=list)
    outside: list[tuple[Fraction, Fraction, Fraction]] = field(default_factory=list)
    points: list[PointResult] = field(default_factory=list)
    undecided: list[tuple[Fraction, Fraction]] = field(default_factory=list)
    reason: str = ""
    stats: dict = field(default_factory=dict)

    def record(self) -> dict:
        """The certificate dict (``docs/certificates.md``, kinds range/point/empty).

        For kind ``unknown`` the dict is a kind ``range`` certificate of the components found so
        far (each still fully proved) with the undecided pieces listed; the claim says so."""
        fam = self.family
        base = {"format": FORMAT, "family": fam, "gamma": self.gamma, "hypotheses": HYPOTHESES}
        if self.kind == "point":
            p = self.points[0]
            base.update({"kind": "point", "ell": p.ell, "t": fmt_rational(p.t), "norm": fmt_rational(p.norm), "inside": p.inside,
                         "claim": f"{fam['name']}: (1+z)^{self.gamma + 1} | a_t only at {fam['param']} = {p.t}; "
                                  f"N_{p.ell}(b_{self.gamma}) = {p.norm} {'<' if p.inside else '>='} 1"})
            return base
        if self.kind == "empty":
            base.update({"kind": "empty", "ell": self.ell, "reason": self.reason or "norm",
                         "outside": [[fmt_rational(a), fmt_rational(b), fmt_rational(c)] for a, b, c in self.outside],
                         "claim": f"{fam['name']}: no {fam['param']} in the window with N_{self.ell}(b_{self.gamma}) < 1"})
            if self.window is not None:
                base["window"] = [fmt_rational(self.window[0]), fmt_rational(self.window[1])]
            if self.undecided:
                base["undecided"] = [[fmt_rational(a), fmt_rational(b)] for a, b in self.undecided]
            return base
        comps = [c.record() for c in self.components]
        desc = "; ".join(f"({c.lower.decimal()}, {c.upper.decimal()})" for c in self.components)
        if self.kind == "unknown":
            desc = (desc + "; " if desc else "no proved component; ") + "INCOMPLETE: " + self.reason
        base.update({"kind": "range", "ell": self.ell, "window": [fmt_rational(self.window[0]), fmt_rational(self.window[1])],
                     "components": comps,
                     "outside": [[fmt_rational(a), fmt_rational(b), fmt_rational(c)] for a, b, c in self.outside],
                     "claim": f"{fam['name']}: N_{self.ell}(b_{self.gamma}) < 1 for {fam['param']} in {desc}"
                              + (" (several components)" if len(comps) > 1 else "")})
        if self.undecided:
            base["undecided"] = [[fmt_rational(a), fmt_rational(b)] for a, b in self.undecided]
        return base


# ---------------------------------------------------------------- public functions
def family_bound(b0: Laurent, b1: Laurent, lo, hi, ell: int):
    """Rigorous ``(upper, lower, per_class)`` of ``N_l(b0 + t b1)`` over ``t in [lo, hi]``.

    ``upper >= N_l(t)`` for every t in the interval; ``lower <= N_l(t)`` for
    every t (a lower bound >= 1 proves the interval outside).  ``per_class``
    is ``{"upper": array, "lower": array}`` (floats that are rigorous bounds).
    """
    lo, hi = to_fraction(lo), to_fraction(hi)
    if not lo <= hi:
        raise ValueError("need lo <= hi")
    prob = _Problem(b0, b1, ell)
    up, lw = prob.ball(lo, hi)
    return Fraction(float(up.max())), max(Fraction(0), Fraction(float(lw.max()))), {"upper": up, "lower": lw}


def _cauchy_R(coeffs: list[Fraction]) -> Optional[Fraction]:
    """Rational R with ``|p(t)| >= 1`` for all ``|t| >= R`` (p of degree l, coeffs low first)."""
    l = len(coeffs) - 1
    while l >= 0 and coeffs[l] == 0:
        l -= 1
    if l < 1:
        return None
    lead = abs(coeffs[l])
    lower = [abs(c) for c in coeffs[:l]]

    def q(x):  # |a_l| x^l - sum |a_k| x^k - 1 ; one sign change: one positive root
        return lead * x ** l - sum(c * x ** k for k, c in enumerate(lower)) - 1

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


def default_window(family: Family, gamma: int, ell: int) -> tuple[Fraction, Fraction]:
    """``(-R, R)`` such that ``N_l(b_gamma(t)) >= 1`` for every ``|t| >= R``.

    Proof: pick a coefficient ``c_n(t)`` of class j (degree l in t).  Since
    ``N_l(t) >= |c_n(t)| >= |a_l| |t|^l - sum_{k<l} |a_k| |t|^k``, and the Cauchy
    polynomial ``|a_l| x^l - sum_{k<l} |a_k| x^k - 1`` has exactly one positive root
    (Descartes), ``|c_n(t)| >= 1`` once ``|t| >= R`` with that polynomial positive
    at R.  The coefficient is chosen by the largest leading coefficient (from
    ``b1^[l]``): a speed-up only.
    """
    b0, b1 = family.difference(gamma)
    prob = _Problem(b0, b1, ell)
    if b1.is_zero():
        raise SchemeError("the family does not depend on its parameter")
    lead = norms.iterated_float(np.array([float(c) for c in prob.f1]), ell)
    order = np.argsort(-np.abs(lead))[:6]
    best = None
    for i in order:
        ex = prob.e + int(i)
        j = ex % prob.M
        cp = prob.classes(j)
        row = cp.exps.index(ex)
        R = _cauchy_R([Fraction(c, cp.den) for c in cp.C[row]])
        if R is not None and (best is None or R < best):
            best = R
    if best is None:
        raise SchemeError("no coefficient of degree >= 1 in the parameter")
    return -best, best


def _round_up(x: Fraction, digits: int = 15) -> Fraction:
    """A short rational >= x (for readable certificates)."""
    if x <= 0:
        return Fraction(0)
    e = math.floor(math.log10(x.numerator) - math.log10(x.denominator))
    scale = Fraction(10) ** (digits - 1 - e)
    return Fraction(math.ceil(x * scale)) / scale


def _short_bound(x: Fraction) -> Fraction:
    for d in (6, 10, 15, 20):
        y = _round_up(x, d)
        if y < 1:
            return y
    return x


class _Node:
    __slots__ = ("lo", "hi", "status", "bound", "hot", "nonhot", "oc", "store")

    def __init__(self, lo, hi, hot=None, nonhot=None, oc=None, store=None):
        self.lo, self.hi = lo, hi
        self.oc = oc
        self.store = store
        self.status = None  # 'in' | 'out' | 'undecided'
        self.bound = None
        self.hot = hot
        self.nonhot = nonhot


def _decide(prob: _Problem, node: _Node, stats: dict) -> list:
    """Decide one node; returns children to process (or [])."""
    lo, hi = node.lo, node.hi
    if node.hot is not None:
        stats["exact_evals"] = stats.get("exact_evals", 0) + 1
        best_low = None
        ups = []
        for j in node.hot:
            cp = prob.classes(j)
            ups.append(cp.upper(lo, hi))
        up = max([node.nonhot] + ups)
        if up < 1:
            node.status, node.bound = "in", max(Fraction(float(node.nonhot)), max(ups)) if ups else Fraction(float(node.nonhot))
            return []
        # outside: the hot class with the largest upper first
        for j, u in sorted(zip(node.hot, ups), key=lambda p: -p[1]):
            if u < 1:
                break
            lw = prob.classes(j).lower(lo, hi)
            if lw >= 1:
                node.status, node.bound = "out", lw
                return []
            break
        hot = [j for j, u in zip(node.hot, ups) if u >= 1]
        others = [u for j, u in zip(node.hot, ups) if u < 1]
        nonhot = max([Fraction(float(node.nonhot))] + others) if others else Fraction(float(node.nonhot))
        return _split(node, hot, nonhot)
    if node.oc is not None:  # cheap first try: the outside class of the parent, exactly
        lwj = prob.classes(node.oc).lower(lo, hi)
        if lwj >= 1:
            node.status, node.bound = "out", lwj
            return []
    stats["ball_evals"] = stats.get("ball_evals", 0) + 1
    st = node.store
    if st is not None:
        up, lw = st.bounds(lo, hi)
        S = st.last_mid_sums
    else:
        up, lw = prob.ball(lo, hi)
        S = prob.last_mid_sums
    umax = float(up.max())
    if umax < 1:
        node.status, node.bound = "in", Fraction(umax)
        return []
    lmax = float(lw.max())
    if lmax >= 1:
        node.status, node.bound = "out", Fraction(lmax)
        return []
    oc = None
    if float(S.max()) > 1:  # the midpoint looks outside: try the exact one-class lower bound
        for j in np.argsort(-S)[:2]:
            lwj = prob.classes(int(j)).lower(lo, hi)
            if lwj >= 1:
                node.status, node.bound = "out", lwj
                return []
        oc = int(np.argmax(S))
    hot_idx = np.nonzero(up >= 1)[0]
    # does the rounding term (not the Taylor tail, which bisection shrinks) block the decision?
    blocked = st is not None and st.last_err > SUB_ERR and (umax - st.last_err < 1 or lmax + st.last_err >= 1)
    if blocked and stats.get("stores", 0) < prob.max_stores:
        # the store's rounding term may be what stops the decision (speed policy only; every store is rigorous):
        # re-expand in float around a narrow node while that gains precision; where float64 is hopeless
        # (error > 1) or at its floor with too many hot classes, switch to a fixed-point store
        narrow = hi - lo <= 2 * st.sigma / SUB_RATIO
        new = None
        if narrow and not st.final:
            new = _sub_store(prob, st, lo, hi, stats)
        elif st.prec is None and st.last_err > 1:  # float64 is hopeless here: fixed point if it will be tight
            new = _fixed_version(prob, st, stats, 1e-9)
        elif st.prec is None and st.final and len(hot_idx) > HOTMAX:  # float64 at its floor, too many hot classes
            new = _fixed_version(prob, st, stats, min(st.floor / 16, 1e-3))
        if new is not None:
            node.store = new
            node.status = None
            return [node]
    if len(hot_idx) <= HOTMAX:
        rest = up.copy()
        rest[hot_idx] = 0
        return _split(node, [int(j) for j in hot_idx], Fraction(float(rest.max())))
    return _split(node, None, None, oc)


def _sub_store(prob: _Problem, parent: "_TaylorStore", lo: Fraction, hi: Fraction, stats: dict) -> "_TaylorStore":
    """A Taylor store centred on ``[lo, hi]`` (a short dyadic centre, sigma a power of 2 >= the half width).

    Only a speed-up: every store gives rigorous bounds; a local one has smaller Taylor
    coefficients and so a smaller a-priori rounding error."""
    half = (hi - lo) / 2
    sigma = Fraction(2) ** math.ceil(math.log2(half))
    q = sigma / 2 ** 8  # centre on a dyadic grid of sigma/256: short exact rationals
    mid = (lo + hi) / 2
    centre = Fraction(math.floor(mid / q)) * q
    sigma = sigma * 2 if max(hi - centre, centre - lo) > sigma else sigma
    stats["stores"] = stats.get("stores", 0) + 1
    if parent.prec is not None:  # never step down a precision tier
        st = _build_fixed(prob, centre, sigma, stats)
    else:
        st = prob.build_store(centre, sigma)
    if st.floor > parent.floor / 4:
        # no real gain in precision: the parent is as good as it gets; mark it final and keep it, so
        # that its other nodes share it (and its one fixed-point version, if that is needed)
        parent.final = True
        return parent
    return st


def _fixed_version(prob: _Problem, st: "_TaylorStore", stats: dict, target: float) -> Optional["_TaylorStore"]:
    """The fixed-point store at ``st``'s centre and scale (built once per store, then shared by
    every node below it), or None when its expected floor, about ``4u`` times the
    Taylor-coefficient size (``dsum``, estimated from ``st``), is not below ``target``."""
    if 4 * U_F * (st.dsum + st.floor) >= target:
        return None
    if st.upgrade is None:
        stats["stores"] = stats.get("stores", 0) + 1
        st.upgrade = _build_fixed(prob, st.m0, st.sigma, stats)
        st.upgrade.final = st.final
    return st.upgrade


def _build_fixed(prob: _Problem, centre: Fraction, sigma: Fraction, stats: dict) -> "_TaylorStore":
    stats["fixed_stores"] = stats.get("fixed_stores", 0) + 1
    return prob.build_store(centre, sigma, prec=_fixed_prec(prob, centre, sigma))


def _fixed_prec(prob: _Problem, centre: Fraction, sigma: Fraction) -> int:
    """Fractional bits for a fixed-point store: the error recursion grows like ``beta^l`` times the
    heights, so take 64 bits beyond ``l log2(beta)`` (a speed/precision choice, not part of a proof:
    the store's own error bound is what the bounds use)."""
    beta = sum(abs(f0 + centre * f1) + abs(sigma * f1) for f0, f1 in zip(prob.f0, prob.f1))
    return 64 + max(0, math.ceil(prob.ell * math.log2(max(float(beta), 1.0))))


def _split(node, hot, nonhot, oc=None):
    lo, hi = node.lo, node.hi
    w = hi - lo
    if w <= _tol(lo if abs(lo) > abs(hi) else hi) / 4:
        node.status = "undecided"
        node.hot, node.nonhot = hot, nonhot
        return []
    mid = (lo + hi) / 2
    # nicer split points: a short dyadic-decimal near the middle
    return [_Node(lo, mid, hot, nonhot, oc, node.store), _Node(mid, hi, hot, nonhot, oc, node.store)]


def certify_range(family: Family, gamma: int, ell: int, window=None, *, progress: Optional[Callable[[str], None]] = None,
                  exact_ends: bool = True, use_store: bool = True, max_evals: int = 600,
                  max_stores: int = MAX_STORES) -> RangeResult:
    """The set of t in ``window`` with ``(1+z)^(gamma+1) | a_t`` and ``N_l(b_gamma(t)) < 1``.

    Preconditions: ``family`` is a :class:`Family`, ``gamma >= 0``, ``ell >= 1``;
    ``window`` is ``None`` (then :func:`default_window`, proved to contain the
    whole set) or a pair of rationals ``lo < hi``.  See the module docstring
    for what is proved.  Undecided pieces (never expected) are listed in
    ``.undecided``; they are not claimed either way.
    """
    if not isinstance(family, Family):
        raise SchemeError("certify_range needs a one-parameter Family")
    if gamma < 0 or ell < 1:
        raise SchemeError("need gamma >= 0 and ell >= 1")
    prog = progress or (lambda msg: None)
    frec = family_record(family)
    pts = family.divisibility_points(gamma)
    if pts is not None:
        return _certify_points(family, frec, gamma, ell, pts)
    b0, b1 = family.difference(gamma)
    prob = _Problem(b0, b1, ell)
    if window is None:
        window = default_window(family, gamma, ell)
    wlo, whi = to_fraction(window[0]), to_fraction(window[1])
    if not wlo < whi:
        raise SchemeError("window must satisfy lo < hi")
    stats: dict = {}
    prob.max_stores = max_stores
    if use_store:
        half = (whi - wlo) / 2
        sigma = Fraction(2) ** math.ceil(math.log2(half))
        prob.store = prob.build_store((wlo + whi) / 2, sigma)
    todo = [_Node(wlo, whi, store=prob.store)]
    leaves = []
    while todo:
        if stats.get("ball_evals", 0) >= max_evals:
            # budget exhausted (deterministic: a count, not a time): nothing more is claimed
            for x in todo:
                x.status = "undecided"
            leaves.extend(todo)
            todo = []
            stats["budget_exhausted"] = True
            break
        node = todo.pop()
        kids = _decide(prob, node, stats)
        if kids:
            todo.extend(reversed(kids))
        else:
            leaves.append(node)
        if (stats.get("ball_evals", 0) + stats.get("exact_evals", 0)) % 500 == 0:
            prog(f"{frec['name']} C^{gamma}: {len(leaves)} leaves, {len(todo)} pending")
    leaves.sort(key=lambda n: n.lo)
    res = RangeResult(frec, gamma, ell, "interval", (wlo, whi))
    res.stats = stats
    # group
    i = 0
    n = len(leaves)
    while i < n:
        if leaves[i].status != "in":
            i += 1
            continue
        k = i
        while k + 1 < n and leaves[k + 1].status == "in":
            k += 1
        cover = [(x.lo, x.hi, _short_bound(x.bound)) for x in leaves[i:k + 1]]
        lower = _make_end(prob, leaves, i, -1, wlo, whi, exact_ends)
        upper = _make_end(prob, leaves, k, +1, wlo, whi, exact_ends)
        if "unresolved" in (lower.type, upper.type):
            # an end that cannot be bracketed within the rule: the run is not certified as a component
            for x in leaves[i:k + 1]:
                x.status = "undecided"
        else:
            res.components.append(Component(cover, lower, upper))
        i = k + 1
    # outside list: merge consecutive outside leaves (keep per-leaf bounds: min)
    for x in leaves:
        if x.status == "out":
            res.outside.append((x.lo, x.hi, _round_down(x.bound)))
    # undecided leaves that are not part of a bracket
    used = set()
    for c in res.components:
        for e in (c.lower, c.upper):
            used.add((min(e.t_in, e.t_out), max(e.t_in, e.t_out)))
    for x in leaves:
        if x.status == "undecided" and not any(a <= x.lo and x.hi <= b for a, b in used):
            res.undecided.append((x.lo, x.hi))
    if stats.get("budget_exhausted"):
        res.kind = "unknown"
        res.reason = (f"evaluation budget ({max_evals} all-class bounds) exhausted: the float enclosures are too coarse here "
                      "(cancellation in b_gamma^[l]); nothing is claimed about the undecided parts")
    elif any(x.status != "out" for x in leaves):
        # some piece is neither in a component nor proved outside: "empty" would be a false verdict
        if not res.components:
            res.kind = "unknown"
            res.reason = (f"{len(res.undecided)} undecided piece(s) and no component: the window is not proved outside "
                          "(nothing is claimed about the undecided pieces)")
    elif not res.components:
        res.kind = "empty"  # every leaf is proved outside: the outside list covers the window
        res.reason = "norm"
    return res


def _round_down(x: Fraction, digits: int = 15) -> Fraction:
    """A short rational <= x, still >= 1 if x >= 1."""
    if x <= 0:
        return Fraction(0)
    e = math.floor(math.log10(x.numerator) - math.log10(x.denominator))
    scale = Fraction(10) ** (digits - 1 - e)
    y = Fraction(math.floor(x * scale)) / scale
    return y if (y >= 1 or x < 1) else Fraction(1)


def _make_end(prob: _Problem, leaves, idx: int, direction: int, wlo, whi, exact_ends: bool) -> End:
    """End of the inside run at leaf idx, looking in ``direction`` (-1 lower, +1 upper)."""
    inner = leaves[idx]
    t_in = inner.lo if direction < 0 else inner.hi
    if (direction < 0 and t_in == wlo) or (direction > 0 and t_in == whi):
        return End("window", t_in, t_in, "window")
    # walk over undecided leaves
    k = idx + direction
    run = []
    while 0 <= k < len(leaves) and leaves[k].status == "undecided":
        run.append(leaves[k])
        k += direction
    if run:
        t_out = run[-1].lo if direction < 0 else run[-1].hi
    else:
        t_out = t_in
    hot = set()
    for x in run:
        if x.hot:
            hot.update(x.hot)
    if not hot:
        est = prob.float_classes(t_out)
        hot.update(int(j) for j in np.nonzero(est >= est.max() - 1e-6)[0][:HOTMAX])
    # a leaf boundary t0 of the undecided run with N_l(t0) = 1 exactly (the simplest rational of the run
    # first, then nearest first): try the one-sided argument, which makes the component open at t0 exactly
    # (e.g. Chaikin at w = 0 in the DFH family)
    t0s = [x.lo if direction < 0 else x.hi for x in run]
    if run:
        t0s = [_simplest_between(min(t_in, t_out), max(t_in, t_out))] + t0s
    for t0 in t0s:
        if t0 == t_in:
            continue
        if max(prob.classes(j).value_abs(t0) for j in hot) == 1 and norms.norm_exact(prob.at(t0), prob.ell) == 1:
            if _degenerate_ok(prob, t0, abs(t_in - t0), 1 if direction < 0 else -1):
                return End("degenerate", t_in, t0, "norm")
            if t0 != t0s[0] or not run:
                break
    # the outside point: by construction within the checker's width rule |t_out - t_in| <= 1e-12 max(1, |t_in|)
    # and inside the window, with N_l(t_out) >= 1 proved exactly; else the end is unresolved (no certificate)
    tol = _tol(t_in)
    cands = [t_out] + [x.lo if direction < 0 else x.hi for x in reversed(run)] + [t_in + direction * tol]
    cands = [t for t in dict.fromkeys(cands) if t != t_in and abs(t - t_in) <= tol and wlo <= t <= whi]
    t_out = next((t for t in cands if _proved_outside(prob, t, hot)), None)
    if t_out is None:
        return End("unresolved", t_in, t_in, "norm", None, reason="no point within 1e-12 max(1, |t|) of the cover "
                   "proved outside: end not resolved")
    end = End("bracket", t_in, t_out, "norm")
    if exact_ends:
        try:
            end.exact, why = _exact_endpoint(prob, t_in, t_out, sorted(hot), direction, run)
            if end.exact is None:
                end.reason = why
        except Exception as exc:  # a failure here only loses the exact layer
            end.reason = f"exact endpoint not found: {exc}"
    else:
        end.reason = "exact layer skipped on request"
    return end


def _proved_outside(prob: _Problem, t: Fraction, hot) -> bool:
    """``N_l(b_gamma(t)) >= 1`` proved exactly (a class sum at the rational t, the hot classes first)."""
    for j in sorted(hot, key=lambda j: -float(prob.classes(j).value_abs(t))):
        if prob.classes(j).value_abs(t) >= 1:
            return True
    return norms.norm_exact(prob.at(t), prob.ell) >= 1


def _simplest_between(a: Fraction, b: Fraction) -> Fraction:
    """The rational with the smallest denominator in ``[a, b]`` (``a <= b``; continued fractions)."""
    if a <= 0 <= b:
        return Fraction(0)
    if b < 0:
        return -_simplest_between(-b, -a)
    fl = math.floor(a)
    if fl == a or fl + 1 <= b:
        return Fraction(fl) if fl == a else Fraction(fl + 1)
    return fl + 1 / _simplest_between(1 / (b - fl), 1 / (a - fl))


def _degenerate_ok(prob: _Problem, t0: Fraction, r: Fraction, side: int, max_hot: int = 4 * HOTMAX) -> bool:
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
    half = r if r > 0 else Fraction(1)
    sigma = Fraction(2) ** math.ceil(math.log2(half))
    st = prob.build_store(t0, sigma)
    up, _ = st.bounds(t0 - r, t0 + r)
    hot = [int(j) for j in np.nonzero(up >= 1)[0]]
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


def _exact_endpoint(prob, t_in, t_out, hot, direction, run):
    a, b = min(t_in, t_out), max(t_in, t_out)
    # signs on the bracket
    info = {}
    for j in hot:
        cp = prob.classes(j)
        X, w, _ = cp.weighted(a, b)
        l = prob.ell
        signs = []
        ok = True
        for row in X:
            if all(x == 0 for x in row):
                signs.append(0)
                continue
            if abs(row[0]) * w[0] > sum(abs(row[k]) * w[k] for k in range(1, l + 1)):
                signs.append(1 if row[0] > 0 else -1)
            else:
                ok = False
                signs.append(None)
        info[j] = (signs, ok)
    # candidate deciding classes: upper bound on the bracket >= 1
    reach = [j for j in hot if prob.classes(j).upper(a, b) >= 1]
    if not reach:
        return None, "no class reaches 1 on the bracket"
    for j in reach:
        if not info[j][1]:
            return None, f"a coefficient of class {j} changes sign on the bracket (kink of the norm)"

    def Pminus1(j):
        cp = prob.classes(j)
        s = info[j][0]
        P = flint.fmpq_poly([0])
        for sg, i in zip(s, range(len(cp.C))):
            if sg:
                P += cp.poly(i) * sg
        return P - 1

    polys = {j: Pminus1(j) for j in reach}
    # deciding class: a root of P_j - 1 in the bracket
    for jd in reach:
        P = polys[jd]
        if P == 0:
            continue
        den = P.denom()
        Pz = flint.fmpz_poly([int(c * den) for c in P.coeffs()])
        _, facs = Pz.factor()
        for f, mult in facs:
            iso = _isolate(f, a, b)
            if iso is None:
                continue
            classes = [j for j in reach if polys[j] != 0 and _divides(f, polys[j])]
            # every other hot class must be < 1 on the bracket; non-hot are bounded by the leaf's inherited bound
            for j in hot:
                if j in classes:
                    continue
                if prob.classes(j).upper(a, b) >= 1:
                    return None, f"class {j} also reaches 1 on the bracket with another polynomial"
            lo_i, hi_i = _refine(f, iso[0], iso[1], direction)
            if f.degree() == 1:  # a rational root: print it exactly (it may lie on the 20-digit grid)
                cf = f.coeffs()
                dec = fmt_decimal(Fraction(-int(cf[0]), int(cf[1])), 20, "down" if direction > 0 else "up")
            else:  # irrational: never on the decimal grid, the refined interval fixes the truncation
                dec = fmt_decimal(lo_i if direction > 0 else hi_i, 20, "down" if direction > 0 else "up")
            return ExactEndpoint(sorted(classes), {j: info[j][0] for j in classes}, [to_fraction(c) for c in P.coeffs()],
                                 [int(c) for c in f.coeffs()], (lo_i, hi_i), dec, jd), ""
    return None, "no factor of P_j - 1 has a root in the bracket"


def _divides(f, P) -> bool:
    Pq = flint.fmpq_poly(P)
    fq = flint.fmpq_poly([flint.fmpq(int(c)) for c in f.coeffs()])
    return Pq % fq == 0


def _sgn_at(f, x: Fraction) -> int:
    v = 0
    for c in reversed([int(c) for c in f.coeffs()]):
        v = v * x + c
    return (v > 0) - (v < 0)


def _isolate(f, a: Fraction, b: Fraction):
    """``(a, b)`` if f has exactly one root in [a, b] (sign change + arb root count), else None."""
    if f.degree() < 1:
        return None
    sa, sb = _sgn_at(f, a), _sgn_at(f, b)
    if sa == 0:
        return (a, a) if _count_arb(f, a, a) == 1 else None
    if sb == 0:
        return (b, b) if _count_arb(f, b, b) == 1 else None
    if sa * sb > 0:
        return None
    if _count_arb(f, a, b) != 1:
        return None
    return (a, b)


def _count_arb(f, a: Fraction, b: Fraction) -> int:
    """Number of arb root enclosures of f meeting the real segment [a, b] (an upper bound on the roots there)."""
    cnt = 0
    for z, mult in f.complex_roots():
        ab = flint.arb(flint.fmpq(a.numerator, a.denominator)).union(flint.arb(flint.fmpq(b.numerator, b.denominator)))
        if z.real.overlaps(ab) and z.imag.overlaps(flint.arb(0)):
            cnt += mult
    return cnt


def _refine(f, lo: Fraction, hi: Fraction, direction: int, digits: int = 20):
    """Bisect ``[lo, hi]`` (one root of f, sign change) until the 20-digit truncation toward the inside is fixed."""
    if lo == hi:
        return lo, hi
    slo = _sgn_at(f, lo)
    rnd = "down" if direction > 0 else "up"
    for _ in range(400):
        if fmt_decimal(lo, digits, rnd) == fmt_decimal(hi, digits, rnd):
            break
        mid = (lo + hi) / 2
        sm = _sgn_at(f, mid)
        if sm == 0:
            return mid, mid
        if sm == slo:
            lo = mid
        else:
            hi = mid
    return lo, hi


def _certify_points(family, frec, gamma, ell, pts) -> RangeResult:
    if not pts:
        return RangeResult(frec, gamma, ell, "empty", reason="divisibility")
    res = RangeResult(frec, gamma, ell, "point")
    for t in pts:
        b = family.at(t).difference(gamma)
        best = None
        for l in range(1, ell + 1):
            v = norms.norm_exact(b, l)
            if v < 1:
                best = (l, v)
                break
        if best is None:
            best = (ell, norms.norm_exact(b, ell))
        res.points.append(PointResult(t, best[0], best[1], best[1] < 1))
    if not any(p.inside for p in res.points):
        pass
    return res


# ---------------------------------------------------------------- executors
def _range_task(args):
    """Top-level (picklable) task: ``(family_name, gamma, ell, window, exact_ends) -> RangeResult``."""
    from .families import lookup

    name, gamma, ell, window, exact_ends = args
    return certify_range(lookup(name), gamma, ell, window, exact_ends=exact_ends)


def run_tasks(tasks: Sequence[tuple], executor=None) -> list[RangeResult]:
    """Run ``(family_name, gamma, ell, window, exact_ends)`` tasks through a
    ``concurrent.futures.Executor`` (or in process when ``None``), in order."""
    tasks = list(tasks)
    if executor is None:
        return [_range_task(t) for t in tasks]
    return list(executor.map(_range_task, tasks))


class DaskExecutor:
    """A ``concurrent.futures.Executor``-compatible wrapper around a ``distributed.Client``."""

    def __init__(self, client, own: bool = False):
        self.client = client
        self._own = own

    def submit(self, fn, *args, **kwargs):
        return self.client.submit(fn, *args, pure=False, **kwargs)

    def map(self, fn, *iterables, timeout=None, chunksize=1):
        items = list(zip(*iterables))
        futs = [self.client.submit(fn, *it, pure=False) for it in items]
        return [f.result(timeout=timeout) for f in futs]

    def shutdown(self, wait: bool = True, **kw):
        if self._own:
            self.client.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.shutdown()
        return False


def dask_executor(address) -> DaskExecutor:
    """Connect to a Dask distributed scheduler at ``address`` (a string, or a cluster object).

    Dask is optional: imported lazily; a clear error if it is missing.
    """
    try:
        from distributed import Client
    except ImportError as exc:  # pragma: no cover
        raise RuntimeError("--dask needs the optional packages dask and distributed") from exc
    return DaskExecutor(Client(address), own=True)
