"""The split product: ``b^[l](z) = F(z) G(z^(2^l0))`` with ``F = b^[l0]``, ``G = b^[l - l0]``.

Why: the float64 recursion for ``b^[l]`` has the a-priori error ``theta |b|^[l]``
(:mod:`subdivcert.norms`), and ``|b|^[l]`` can exceed ``|b^[l]|`` by a factor 1e11
(CLLY S_20, gamma = 9: the enclosure is 8e-3 wide).  Here the two partial products
are computed *exactly* (FLINT integer polynomials: every cancellation inside them
is resolved), and only their one product is taken in float64, as a single BLAS
matrix product.  Its error is proportional to ``|G| * |F|`` (the absolute values
of the exact partial products), which is small: the enclosure of S_20 / gamma = 9
is about 1e-12 wide, in a few milliseconds.

Works for a polynomial in one more variable too: ``b(c + sigma x)`` with ``x``
of degree 1 gives the Taylor coefficients ``D[n, k]`` (coefficient of
``z^n x^k``) of every coefficient of ``b^[l]``, the "Taylor store" of
:mod:`subdivcert.tension`.

**What is proved** (:func:`taylor_split`): with ``D^`` the returned floats and
``E`` the returned error matrix, ``|D^[n, k] - D[n, k]| <= E[n, k]`` for every
entry, where ``D`` is the exact value.  Argument (Higham, *Accuracy and
Stability*, §2-§3, round-to-nearest binary64, ``u = 2^-53``): the exact integer
partial products are converted to floats and scaled by a float reciprocal of
their denominator: relative error ``<= (1+2u)(1+u)^2 - 1 <= 4.01u`` per entry (the
conversion of a FLINT integer to float is within ``2u``: FLINT rounds toward zero).  Each
``D^[n, k]`` is then a float sum of ``N = q (l - l0 + 1)`` products ``G^ F^``
(``q`` the inner dimension of the matrix product), evaluated in *some* order by
BLAS and by the summation over the x-degree splits: any order is covered by
``gamma_(N+1) sum |G^ F^|`` (one extra ``u`` for a product that is rounded
before it is added, FMA or not).  The input errors add ``8.1u sum |G^ F^|``.
``sum |G^ F^|`` itself is bounded by a float computation ``A^`` of non-negative terms
(for a store, with ``|F^|`` replaced by its maximum over the ``2^l0`` residues of a row, which
only enlarges it), so ``sum |G^ F^| <= A^ / (1 - gamma_(N+1))^2`` (one factor for the matrix
product, one for the sum over the x-degree splits).  So ``E = c A^ + slack`` with
``c = (gamma_(N+1) + 8.1u) / (1 - gamma_(N+1))^2`` rounded up, and ``slack`` an
absolute term for underflow (an underflowing conversion or product is off by
less than ``2^-1074`` times the other factor's magnitude).  Overflow is checked (every float finite).
Only a speed-up, not part of any proof: the choice of ``l0``.
"""
from __future__ import annotations

import math
from fractions import Fraction
from typing import Optional, Sequence

import flint
import numpy as np

U = Fraction(1, 2 ** 53)
G_SPLIT = 6  # levels in the second factor G (a speed/precision choice only)


def _gamma(n: int) -> Fraction:
    return n * U / (1 - n * U)


def chain(U_int: flint.fmpz_poly, V_int: Optional[flint.fmpz_poly], levels: int) -> list:
    """Exact ``prod_{i < levels} (U + x V)(z^(2^i))`` as fmpz_polys in z, one per power of x
    (``V = None``: the univariate product ``U^[levels]``, a one-element list).

    Recursion ``c_(i+1)(z) = (U + x V)(z) c_i(z^2)``."""
    X = [flint.fmpz_poly([1])]
    for _ in range(levels):
        up = [x.inflate(2) for x in X]
        new = []
        for k in range(len(X) + (V_int is not None)):
            acc = U_int * up[k] if k < len(X) else None
            if V_int is not None and k >= 1:
                t = V_int * up[k - 1]
                acc = t if acc is None else acc + t
            new.append(acc)
        X = new
    return X


def _to_float(polys: Sequence, length: int, log_scale_inv: float, inv: float) -> np.ndarray:
    """``(length, len(polys))`` float array of ``coeff * inv`` (``inv`` ~ 1/scale, relative error u).

    ``float(fmpz)`` is not documented to round to nearest (FLINT's ``fmpz_get_d`` rounds toward
    zero), so the error analysis allows a relative error ``2u`` for it; a coefficient too large
    for a float raises OverflowError."""
    out = np.zeros((length, len(polys)))
    for k, p in enumerate(polys):
        cs = p.coeffs()
        if cs:
            out[:len(cs), k] = np.array([float(c) for c in cs], dtype=np.float64)
    out *= inv
    if not np.all(np.isfinite(out)):
        raise OverflowError("float overflow converting an exact partial product")
    return out


def taylor_split(B0: Sequence[int], B1: Sequence[int], D: int, ell: int, centre: Fraction,
                 sigma: Optional[Fraction] = None, g_levels: int = G_SPLIT, compact_error: bool = False):
    """Float Taylor coefficients of ``b(centre + sigma x)^[ell]`` with a proved error bound.

    ``b(t) = (B0 + t B1) / D`` (integer coefficient lists of equal length, lowest
    exponent first).  ``sigma = None``: the univariate product at ``t = centre``.
    Returns ``(Dm, E)``, arrays of shape ``(n, deg + 1)`` with
    ``n = (len(B0) - 1)(2^ell - 1) + 1`` and ``deg = ell`` (0 without sigma):
    ``|Dm - D_exact| <= E`` entrywise (see the module docstring).  With ``compact_error`` (and
    ``sigma``), ``E`` has one row per block of ``K = 2^l0`` consecutive rows of ``Dm`` (the bound
    is constant on a block) and ``(Dm, E, K)`` is returned.
    """
    m = len(B0)
    assert m == len(B1) and m >= 1 and ell >= 1
    centre = Fraction(centre)
    p, q = centre.numerator, centre.denominator
    if sigma is None:
        a, d = 0, 1
    else:
        sigma = Fraction(sigma)
        a, d = sigma.numerator, sigma.denominator
    # b(centre + sigma x) = (U + x V) / scale with integers
    scale = D * q * d
    Ui = flint.fmpz_poly([d * (q * x + p * y) for x, y in zip(B0, B1)])
    Vi = flint.fmpz_poly([a * q * y for y in B1]) if sigma is not None else None
    if sigma is not None and Vi.is_zero():
        Vi = None
    deg = ell if Vi is not None else 0
    l1 = min(g_levels, ell // 2)
    l0 = ell - l1
    nz = (m - 1) * ((1 << ell) - 1) + 1
    K = 1 << l0
    nF = (m - 1) * (K - 1) + 1
    Fp = chain(Ui, Vi, l0)
    Gp = chain(Ui, Vi, l1)
    # scale each factor by a float reciprocal of scale^levels (keep magnitudes moderate)
    invF = 1.0 / float(Fraction(scale) ** l0) if l0 else 1.0
    invG = 1.0 / float(Fraction(scale) ** l1) if l1 else 1.0
    if invF == 0.0 or invG == 0.0 or not (math.isfinite(invF) and math.isfinite(invG)):
        raise OverflowError("denominator too large for the split product")
    F = _to_float(Fp, nF, 0.0, invF)  # (nF, l0+1 or 1)
    G = _to_float(Gp, (m - 1) * ((1 << l1) - 1) + 1, 0.0, invG)
    Fmax, Gmax = float(np.abs(F).max()), float(np.abs(G).max())
    qF = -(-nF // K)
    nG = G.shape[0]
    nQ = qF + nG - 1
    kF, kG = F.shape[1], G.shape[1]
    # A: (qF, kF * K), A[s, a*K + r] = F[K s + r, a]
    Fpad = np.zeros((qF * K, kF))
    Fpad[:nF] = F
    A = Fpad.reshape(qF, K, kF).transpose(0, 2, 1).reshape(qF, kF * K)
    univariate = deg == 0
    # the error weights: exact |T| |A| for a point; for a store, |A| is replaced by its row maxima
    # over the K residues (an upper bound, so the bound stays rigorous; it saves half the work)
    Aabs = np.abs(A) if univariate else np.abs(A).reshape(qF, kF, K).max(axis=2)
    out = np.zeros((deg + 1, nQ, K))
    outA = np.zeros((nQ, K)) if univariate else np.zeros((nQ, deg + 1))
    for b in range(kG):
        T = np.zeros((nQ, qF))
        g = G[:, b]
        for s_ in range(qF):
            T[s_:s_ + nG, s_] = g
        P = (T @ A).reshape(nQ, kF, K)
        for a_ in range(kF):
            out[a_ + b] += P[:, a_, :]
        if univariate:
            outA += np.abs(T) @ Aabs
        else:
            outA[:, b:b + kF] += np.abs(T) @ Aabs
    Dm = out.transpose(1, 2, 0).reshape(nQ * K, deg + 1)[:nz]
    compact = compact_error and not univariate
    Am = outA.reshape(nQ * K, 1)[:nz] if univariate else (outA if compact else np.repeat(outA, K, axis=0)[:nz])
    if not (np.all(np.isfinite(Dm)) and np.all(np.isfinite(Am))):
        raise OverflowError("float overflow in the split product")
    N = qF * kG
    gN = _gamma(N + 1)
    c = (gN + Fraction(81, 10) * U) / (1 - gN)
    cf = float(c) * (1 + 2.0 ** -50)
    # underflow: a conversion or product below 2^-1022 is off by < 2^-1074 (times the other factor)
    slack = float(N) * 2.0 ** -1070 * (1.0 + Fmax + Gmax + Fmax * Gmax)
    E = Am * (cf / (1 - float(gN)) * (1 + 2.0 ** -48)) + slack
    return (Dm, E, K) if compact else (Dm, E)


def float_product(bf: np.ndarray, ell: int, g_levels: int = G_SPLIT) -> np.ndarray:
    """An *estimate* (no bound): float coefficients of ``b^[l]`` by the same split, both factors in
    float64 (``norms.iterated_float``) and one matrix product; several times faster than the plain
    recursion for long products.  For search guidance only."""
    from .norms import iterated_float

    m = len(bf)
    l1 = min(g_levels, ell // 2)
    l0 = ell - l1
    K = 1 << l0
    F = iterated_float(bf, l0)
    G = iterated_float(bf, l1)
    nF = len(F)
    qF = -(-nF // K)
    nG = len(G)
    Fpad = np.zeros(qF * K)
    Fpad[:nF] = F
    A = Fpad.reshape(qF, K)
    T = np.zeros((qF + nG - 1, qF))
    for s_ in range(qF):
        T[s_:s_ + nG, s_] = G
    return (T @ A).reshape(-1)[:(m - 1) * ((1 << ell) - 1) + 1]


def class_sums_bounds(Dm: np.ndarray, E: np.ndarray, e: int, ell: int):
    """Per class ``j`` (exponent ``(e + i) mod 2^l``), rational ``(lo_j, hi_j)`` floats-as-bounds
    of ``sum_{n in j} |c_n|`` from a univariate split product (``Dm``, ``E`` of shape (n, 1)).

    Returns two float arrays ``lo, hi`` with ``lo_j <= S_j <= hi_j`` exactly (the float
    class sums of non-negative terms are covered by ``gamma_K`` factors, K terms per class,
    applied in float with a safety margin)."""
    M = 1 << ell
    d = np.abs(Dm[:, 0])
    err = E[:, 0]
    n = len(d)
    pad = (-n) % M
    if pad:
        d = np.concatenate([d, np.zeros(pad)])
        err = np.concatenate([err, np.zeros(pad)])
    K = len(d) // M
    sd = np.roll(d.reshape(-1, M).sum(axis=0), e % M)
    se = np.roll(err.reshape(-1, M).sum(axis=0), e % M)
    gK = float(_gamma(K + 1)) * (1 + 2.0 ** -40)
    hi = (sd + se) * (1 + 2.0 ** -50) / (1 - gK) * (1 + 2.0 ** -50)
    lo = sd / (1 + gK) * (1 - 2.0 ** -50) - se / (1 - gK) * (1 + 2.0 ** -50)
    return np.maximum(lo, 0.0), hi
