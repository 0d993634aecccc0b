"""The data of one (family, gamma, l): ``b_gamma(t) = (B0 + t B1) / D`` and its class polynomials.

Every coefficient ``c_n(t)`` of ``b_gamma(t)^[l]`` is a polynomial in t of degree
<= l (the family is affine in t).  :class:`ClassPolys` holds the coefficients of
one residue class ``j`` (exponent mod ``2^l``) *exactly*, as integer polynomials
over one denominator; everything the engine proves about one class (Taylor
bounds, fixed signs, the signed polynomial of a cover entry, the sign-vector
polynomial of an outside entry, exact endpoints) is computed from them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Optional

import flint
import numpy as np

from .. import norms, splitprod
from ..laurent import Laurent
from ..schemes import SchemeError

U = norms.U


class Problem:
    """``b_gamma(t) = (B0 + t B1) / D`` over a common exponent range ``[lo, hi]``, for a fixed l."""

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
        self.nz = (self.m - 1) * (self.M - 1) + 1  # coefficients of b^[l]
        self._cls: dict[int, "ClassPolys"] = {}
        self._mats: dict = {}
        self._float_cache: dict = {}

    def at(self, t: Fraction) -> Laurent:
        return self.b0 + self.b1 * t

    # ------------------------------------------------------------ estimates (search only)
    def float_classes(self, t: Fraction) -> np.ndarray:
        """Estimate only: float class sums at t (cached)."""
        v = self._float_cache.get(t)
        if v is None:
            bf = np.array([float(a + t * b) for a, b in zip(self.f0, self.f1)])
            c = splitprod.float_product(bf, self.ell) if self.ell >= 8 else norms.iterated_float(bf, self.ell)
            v = norms.class_sums_float(c, self.e, self.ell)
            if len(self._float_cache) > 4096:
                self._float_cache.clear()
            self._float_cache[t] = v
        return v

    # ------------------------------------------------------------ rigorous, all classes
    def ball(self, lo: Fraction, hi: Fraction):
        """Per-class rigorous ``(upper, lower)`` float arrays over ``[lo, hi]`` from float64 envelope
        recursions (a cheap, coarse tier; :func:`subdivcert.tension.family_bound`).

        With midpoint ``m`` and radius ``r``, ``E_l = (|b(m)| + r|b1|) E_{l-1}(z^2)`` and
        ``R_l = |b(m)| R_{l-1}(z^2) + r|b1| E_{l-1}(z^2)`` bound the Taylor tail
        ``sum_{k>=1} r^k |d_{n,k}| <= R_l,n`` (induction on l; all terms non-negative), and
        ``|c_n(m)|`` is enclosed as in :func:`subdivcert.norms.norm_enclosure` (Higham §3.1)."""
        m_ = self.m
        ell = self.ell
        theta = ((1 + U) * (1 + norms._gamma(m_))) ** ell - 1
        K = -(-((m_ - 1) * (self.M - 1) + 1) // self.M) + 1
        gK = norms._gamma(K + 1)
        F2 = 1 / (1 - norms._gamma(2 * m_ + 2)) ** ell
        c_theta = float(theta * F2 / (1 - gK) ** 2) * (1 + 2.0 ** -50)
        c_R = float(F2 / (1 - gK) ** 2) * (1 + 2.0 ** -50)
        c_S = float(1 / (1 - gK)) * (1 + 2.0 ** -50)
        c_Sl = float(1 / (1 + gK)) * (1 - 2.0 ** -50)
        slack = 2.0 ** -900 * ((m_ - 1) * self.M + 1)
        mid = (lo + hi) / 2
        r = (hi - lo) / 2
        bm = np.array([float(a + mid * b) for a, b in zip(self.f0, self.f1)])
        a_up = np.abs(bm) * (1 + 2.0 ** -50)
        rho = np.abs(np.array([float(c) for c in self.f1])) * float(r) * (1 + 2.0 ** -50)
        ear = a_up + rho
        c = np.ones(1)
        E = np.ones(1)
        R = np.zeros(1)
        for _ in range(ell):
            n = 2 * len(c) - 1
            uc = np.zeros(n); uc[::2] = c
            uE = np.zeros(n); uE[::2] = E
            uR = np.zeros(n); uR[::2] = R
            c = np.convolve(uc, bm)
            R = np.convolve(uR, a_up) + np.convolve(uE, rho)
            E = np.convolve(uE, ear)
        if not (np.all(np.isfinite(E)) and np.all(np.isfinite(R))):
            raise OverflowError("float overflow in the ball bound")
        S = norms.class_sums_float(c, self.e, ell)
        Es = norms.class_sums_float(E, self.e, ell)
        Rs = norms.class_sums_float(R, self.e, ell)
        upper = (S * c_S + Es * c_theta + Rs * c_R) * (1 + 2.0 ** -40) + slack
        lower = (S * c_Sl) * (1 - 2.0 ** -40) - (Es * c_theta + Rs * c_R) * (1 + 2.0 ** -40) - slack
        return upper, lower

    # ------------------------------------------------------------ one class, exactly
    def classes(self, j: int) -> "ClassPolys":
        cp = self._cls.get(j)
        if cp is None:
            cp = class_polynomials(self, j)
            self._cls[j] = cp
        return cp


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
        tot = 0
        for k in range(self.ell + 1):
            tot += sum(abs(row[k]) for row in X) * w[k]
        return Fraction(tot, D)

    def lower(self, lo: Fraction, hi: Fraction) -> Fraction:
        """Exact ``sum_n max(0, |d_{n,0}| - sum_{k>=1} |d_{n,k}| r^k)`` over [lo, hi]."""
        X, w, D = self.weighted(lo, hi)
        tot = 0
        for row in X:
            x = abs(row[0]) * w[0] - sum(abs(row[k]) * w[k] for k in range(1, self.ell + 1))
            if x > 0:
                tot += x
        return Fraction(tot, D)

    def int_values(self, t: Fraction) -> tuple[list[int], int]:
        """``(V, S)``: ``c_n(t) = V[n] / S`` exactly for every row (``S = den q^l``, t = p/q)."""
        p, q = t.numerator, t.denominator
        l = self.ell
        qp = [q ** (l - k) for k in range(l + 1)]
        out = []
        for row in self.C:
            v = 0
            for k in range(l, -1, -1):  # sum_k row[k] p^k q^(l-k), Horner in p
                v = v * p + row[k] * qp[k]
            out.append(v)
        return out, self.den * q ** l

    def value_abs(self, t: Fraction) -> Fraction:
        """Exact ``sum_n |c_n(t)|`` at a rational t."""
        V, S = self.int_values(t)
        return Fraction(sum(abs(v) for v in V), S)

    def values(self, t: Fraction) -> list[Fraction]:
        V, S = self.int_values(t)
        return [Fraction(v, S) for v in V]

    def signs_at(self, t: Fraction) -> list[int]:
        V, _ = self.int_values(t)
        return [(v > 0) - (v < 0) for v in V]

    def combination(self, signs) -> flint.fmpz_poly:
        """``sum_n signs[n] * den * c_n(t)`` as an integer polynomial in t (low degree first)."""
        acc = [0] * (self.ell + 1)
        for s, row in zip(signs, self.C):
            if s:
                for k, x in enumerate(row):
                    acc[k] += s * x
        return flint.fmpz_poly(acc)

    def fixed_signs(self, lo: Fraction, hi: Fraction) -> tuple[list[Optional[int]], Fraction]:
        """Per row, the sign of ``c_n`` if the Taylor test fixes it on ``[lo, hi]`` (``|d_0| >
        sum_{k>=1} |d_k| r^k``; 0 for an identically zero row), else None; and ``U``, the exact
        Taylor bound of the rows whose sign is not fixed."""
        X, w, D = self.weighted(lo, hi)
        signs: list[Optional[int]] = []
        rest = 0
        for row in X:
            if not any(row):
                signs.append(0)
                continue
            tail = sum(abs(row[k]) * w[k] for k in range(1, self.ell + 1))
            if abs(row[0]) * w[0] > tail:
                signs.append(1 if row[0] > 0 else -1)
            else:
                signs.append(None)
                rest += abs(row[0]) * w[0] + tail
        return signs, Fraction(rest, D)

    def poly(self, i: int):
        return flint.fmpq_poly([flint.fmpq(c, self.den) for c in self.C[i]])


def class_polynomials(prob: Problem, j: int) -> ClassPolys:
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
    return ClassPolys(j, exps, C, prob.D ** l, l)
