"""Taylor stores: every coefficient of ``b(t)^[l]`` as a float polynomial in ``x = (t - m0)/sigma``,
with a proved entrywise error bound, and rigorous all-class bounds over sub-intervals.

A store holds ``D[n, k]`` (coefficient of ``x^k`` in ``c_n(m0 + sigma x)``) and ``E0`` with
``|D^ - D| <= E0`` entrywise.  Two ways to build it, both rigorous:

* :func:`split_store` — the split product (:mod:`subdivcert.splitprod`): exact FLINT partial
  products and one BLAS product; the error is proportional to the absolute values of the
  *exact* partial products, so it stays tiny where ``|b|^[l]`` is huge (CLLY S_L, L >= 12).
* :func:`float_store` — the float64 recursion with the a-priori bound ``theta A``
  (``A`` the non-negative envelope chain; Higham §3.1); cheaper for small problems.

:meth:`TaylorStore.bounds` re-centres at a representable centre ``m' = m0 + sigma x0`` with a
radius covering ``[lo, hi]`` (``d'_k = sum_i binom(i,k) x0^(i-k) D_i``, a float matrix
product whose error is bounded by ``2 gamma_64 (|D^| + E0) |T|`` plus the carried ``E0 |T|``);
the checker's Taylor bound at the true midpoint is never larger (monotonicity of the Taylor
bound under inclusion, proved in :mod:`subdivcert.checker.cover`).
What is only a speed-up: the choice of the builder.
"""
from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from .. import norms, splitprod
from .problem import Problem

U = norms.U


class TaylorStore:
    def __init__(self, prob: Problem, m0: Fraction, sigma: Fraction, D: np.ndarray, E0: np.ndarray, block: int = 1):
        """``E0`` is the error bound of ``D`` entrywise, or with ``block = K`` one row per K
        consecutive rows of ``D`` (row ``i`` of the error is ``E0[i // K]``)."""
        self.prob, self.m0, self.sigma = prob, m0, sigma
        self.D, self._E0c, self.block = D, E0, block
        n = D.shape[0]
        self.g = float(norms._gamma(64)) * 2
        self._B = None
        self._absD = None
        self.ncls = prob.M
        K = -(-n // prob.M)
        self.gK = float(norms._gamma(K + 1))
        self.pad = (-n) % prob.M
        self.slack = 2.0 ** -900 * n
        # underflow cover for the re-centring (terms dropped below 1e-250 relative): 1e-240 sum |D|,
        # with sum |D| <= n (l+1) max |D|
        self.slack_rel = 1e-240 * (float(np.abs(self.D).max()) * D.size + 1)

    @property
    def E0(self) -> np.ndarray:
        """The entrywise error bound (expanded from its block form on first use)."""
        if self.block == 1:
            return self._E0c
        if getattr(self, "_E0", None) is None:
            self._E0 = np.repeat(self._E0c, self.block, axis=0)[:self.D.shape[0]]
        return self._E0

    def E0_rows(self, idx) -> np.ndarray:
        return self._E0c[idx // self.block] if self.block > 1 else self._E0c[idx]

    def E0_dot(self, v: np.ndarray) -> np.ndarray:
        """``E0 @ v`` without expanding the block form."""
        if self.block == 1:
            return self._E0c @ v
        return np.repeat(self._E0c @ v, self.block)[:self.D.shape[0]]

    @property
    def B(self) -> np.ndarray:
        """``|D^| g + E0``: the error weight of a re-centring (computed on first use)."""
        if self._B is None:
            self._B = self.absD * self.g + self.E0
        return self._B

    @property
    def absD(self) -> np.ndarray:
        if self._absD is None:
            self._absD = np.abs(self.D)
        return self._absD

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
        self.last_mid_sums = self._class_sum(ad[:, 0])  # estimate only
        return up, lw


    # ------------------------------------------------------------ a cheaper filter
    def _centre(self, lo: Fraction, hi: Fraction):
        mid = (lo + hi) / 2
        x0 = float((mid - self.m0) / self.sigma)
        if abs(x0) < 1e-18:
            x0 = 0.0
        centre = self.m0 + self.sigma * Fraction(x0)
        rad = max(abs(hi - centre), abs(lo - centre)) / self.sigma
        return x0, float(rad) * (1 + 2.0 ** -50)

    def upper_fast(self, lo: Fraction, hi: Fraction) -> np.ndarray:
        """Per-class rigorous upper bounds over ``[lo, hi]`` without re-centring (cheaper, coarser).

        For ``x = x0 + s``, ``|s| <= rho`` (``x0`` the representable centre, exact):
        ``|c_n(x)| <= |c_n(x0)| + sum_i |D_i| ((|x0| + rho)^i - |x0|^i)`` (binomial expansion,
        triangle inequality).  ``c_n(x0)`` is the float sum ``D^ p`` (``p_i = x0^i``) with error
        ``<= E0 q + gamma_(l+2) |D^| q`` (``q_i = |x0|^i``); the tail uses ``|D^| + E0 >= |D|``.
        Powers and weights are computed in float and enlarged by ``1 + 2^-40`` (they are short
        products of non-negative numbers, relative error below ``16 u``)."""
        x0, rho = self._centre(lo, hi)
        l = self.prob.ell
        ax = abs(x0)
        p = np.array([x0 ** i for i in range(l + 1)])
        q = np.abs(p) * (1 + 2.0 ** -40)
        w = np.array([max(0.0, (ax + rho) ** i * (1 + 2.0 ** -40) - ax ** i * (1 - 2.0 ** -40)) if i else 0.0
                      for i in range(l + 1)])
        gl = float(norms._gamma(l + 2)) * (1 + 2.0 ** -40)
        val = np.abs(self.D @ p)
        rest = self.absD @ (gl * q + w) + self.E0_dot(q + w)
        upn = (val + rest) * (1 + 2.0 ** -45)
        return self._class_sum(upn) * (1 + 2.0 ** -40) / (1 - self.gK) + self.slack + self.slack_rel

    def rows_of(self, j: int) -> np.ndarray:
        """Row indices (positions from the lowest exponent) of class j."""
        r0 = (j - self.prob.e) % self.ncls
        return np.arange(r0, self.D.shape[0], self.ncls)

    def upper_classes(self, classes, lo: Fraction, hi: Fraction) -> dict:
        """The re-centred bound of :meth:`bounds` for the given classes only (their rows)."""
        if not classes:
            return {}
        rows = [self.rows_of(j) for j in classes]
        idx = np.concatenate(rows)
        d_, T, rho = self._recentre_rows(idx, lo, hi)
        l = self.prob.ell
        rv = np.array([max(rho ** k, 1e-250) if rho > 0 else (1.0 if k == 0 else 0.0) for k in range(l + 1)]) * (1 + 2.0 ** -45)
        aT = np.abs(T)
        Brows = self.absD[idx] * self.g + self.E0_rows(idx)
        err = (Brows @ (aT @ rv * (1 + 2.0 ** -45))) * ((1 + self.g) * (1 + 2.0 ** -45))
        upn = np.abs(d_) @ rv + err
        K = max(len(r) for r in rows)
        gK = float(norms._gamma(K + 1))
        out, pos = {}, 0
        for j, r in zip(classes, rows):
            out[j] = float(upn[pos:pos + len(r)].sum()) * (1 + 2.0 ** -40) / (1 - gK) + self.slack + self.slack_rel
            pos += len(r)
        return out

    def _recentre_rows(self, idx, lo, hi):
        x0, rho = self._centre(lo, hi)
        l = self.prob.ell
        T = np.zeros((l + 1, l + 1))
        for i in range(l + 1):
            for k in range(i + 1):
                T[i, k] = math.comb(i, k) * x0 ** (i - k)
        T[np.abs(T) < 1e-250] = 0.0
        return self.D[idx] @ T, T, rho


def float_store(prob: Problem, m0: Fraction, sigma: Fraction) -> TaylorStore:
    """The float64 recursion ``c_l[k] = b(m0) c_{l-1}[k](z^2) + sigma b1 c_{l-1}[k-1](z^2)``; the
    non-negative envelope chain ``A`` (same recursion with |.|) bounds the rounding error:
    ``|D^ - D| <= theta A`` with ``1 + theta = ((1+u)(1+gamma_{2m+1}))^l`` and ``A <= A^ / (1 - theta)``."""
    l = prob.ell
    bm = np.array([float(a + m0 * b) for a, b in zip(prob.f0, prob.f1)])
    bs = np.array([float(sigma * b) for b in prob.f1])
    am = np.abs(bm) * (1 + 2.0 ** -50)
    asg = np.abs(bs) * (1 + 2.0 ** -50)
    D = [np.ones(1)] + [None] * l
    A = [np.ones(1)] + [None] * l
    m = len(bm)

    def upconv(x, ker):
        # conv(upsample_2(x), ker) == interleave(conv(x, ker[0::2]), conv(x, ker[1::2])): the same
        # dot products with the zero terms left out (so the same a-priori error bound), half the work
        out = np.zeros(2 * len(x) + m - 2)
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
    Dm = np.stack(D, axis=1)
    Aa = np.stack(A, axis=1)
    if not (np.all(np.isfinite(Dm)) and np.all(np.isfinite(Aa))):
        raise OverflowError("float overflow in the Taylor store")
    theta = ((1 + U) * (1 + norms._gamma(2 * prob.m + 1))) ** l - 1
    assert theta < Fraction(1, 2 ** 30)
    return TaylorStore(prob, m0, sigma, Dm, Aa * (float(theta / (1 - theta)) * (1 + 2.0 ** -40)))


def split_store(prob: Problem, m0: Fraction, sigma: Fraction) -> TaylorStore:
    """The store from the split product (:func:`subdivcert.splitprod.taylor_split`)."""
    D, E, K = splitprod.taylor_split(prob.B0, prob.B1, prob.D, prob.ell, m0, sigma, compact_error=True)
    return TaylorStore(prob, m0, sigma, D, E, block=K)


def build_store(prob: Problem, lo: Fraction, hi: Fraction) -> TaylorStore:
    """A store covering ``[lo, hi]``: short dyadic centre, sigma a power of 2 >= the half width.

    Builder choice (speed only): the split product from l = 6 on (its error does not grow
    with the cancellation inside ``b^[l]``), the float recursion below."""
    half = (hi - lo) / 2
    sigma = Fraction(2) ** math.ceil(math.log2(half)) if half > 0 else Fraction(1, 2 ** 60)
    q = sigma / 2 ** 8
    mid = (lo + hi) / 2
    centre = Fraction(math.floor(mid / q)) * q
    if max(hi - centre, centre - lo) > sigma:
        sigma *= 2
    if prob.ell >= 6:
        return split_store(prob, centre, sigma)
    return float_store(prob, centre, sigma)
