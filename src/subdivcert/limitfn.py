"""Basic limit functions ``phi = S^inf delta``: values at dyadic points, derivatives, limit curves.

Conventions are those of :mod:`subdivcert.schemes`: ``(S f)_i = sum_j a_{i-2j} f_j``.
If the mask is supported on ``[lo, hi]`` then ``phi`` is supported on
``[lo, hi]`` (Dyn–Levin 2002, §2.2) and satisfies the refinement equation
``phi(x) = sum_n a_n phi(2x - n)``.

Exact path (:func:`values_exact`)
    *Integer values.*  Restricted to the integers the refinement equation reads
    ``v = A v`` with ``A_{jk} = a_{2j-k}`` (``j, k`` in ``[lo, hi]``), and a
    convergent scheme has ``sum_j phi(j) = 1`` (partition of unity).  We solve
    ``(A - I) v = 0, sum v = 1`` exactly (FLINT ``fmpq_mat.rref``) and require
    the solution to be unique; otherwise :class:`LimitError` is raised (the
    eigenvalue 1 is not simple, so the integer values are not determined).
    *Dyadic refinement.*  With ``G_k(z) = sum_m phi(m/2^k) z^m`` the
    refinement equation gives ``G_{k+1}(z) = a(z^{2^k}) G_k(z)``, hence
    ``G_k = G_0 a^[k]`` with ``a^[k] = a(z) a(z^2) ... a(z^{2^{k-1}})``: exact
    rationals at every point ``m/2^k``.

    What is proved: *if the scheme converges* (a precondition; certify it with
    :func:`subdivcert.smoothness.certify` at ``gamma = 0``, or pass
    ``check=True`` to the derivative functions, which certify ``C^k``), the
    returned rationals are exactly ``phi(m/2^k)``.  Nothing is rounded.

Fast path (:func:`values_float`) — an ESTIMATE
    The same cascade in float64: integer values from a float least-squares
    solve of the same system, then ``level`` float subdivision steps
    (:func:`subdivcert.norms.iterated_float`).  Rounding errors only, but no
    bound is carried: use it for plots.  ``tests/test_limitfn.py`` checks it
    against the exact path at every dyadic point (tolerance ``1e-12``).

Derivatives (:func:`derivative_exact`, :func:`derivative_float`)
    The k-th *divided differences* ``d^k f^j = 2^{jk} Delta^k f^j`` (backward
    differences ``(Delta f)_i = f_i - f_{i-1}``, symbol ``1 - z``) satisfy
    ``d^k f^{j+1} = S_{a_k} d^k f^j`` with the k-th derived scheme
    ``a_k(z) = 2^k a(z) / (1+z)^k``; the factor ``2^k`` is the per-level
    scaling ``2^{(j+1)k} / 2^{jk}`` of the divided differences.  In the
    project's notation ``a_k = (1+z) b_k`` where ``b_k = 2^k a/(1+z)^(k+1)``
    (:meth:`Scheme.difference`) is the difference scheme whose contractivity
    ``N_l(b_k) < 1`` proves that ``S_{a_k}`` converges, i.e. that ``S`` is
    ``C^k`` (Dyn 1992, Thm 3.4; Dyn–Levin 2002, Cor. 4.11).  If ``psi_k`` is the
    basic limit function of ``a_k``, then since ``d^k f^0 = Delta^k delta``,

        ``phi^(k)(x) = sum_{i=0}^{k} (-1)^i C(k, i) psi_k(x - i)``,

    exact at dyadic points by the exact path applied to ``a_k``.  Precondition
    ``S`` is ``C^k``; with ``check=True`` (default) this is *certified* first
    (exact ``N_l(b_k) < 1`` for some ``l <= ell_max``) and :class:`LimitError`
    is raised when it cannot be certified.

Limit curves (:func:`limit_curve`, :func:`curvature`)
    ``c(x) = sum_i P_i phi(x - i)`` sampled at ``x = m/2^k``; the phi values are
    exact rationals rounded once to float64 (``method="exact"``) or the float
    cascade (``method="float"``); the sum over the points is float64.  So a
    curve is an *estimate for plotting* (rounding errors only).

    * closed polygon ``P_0..P_{n-1}``: periodic, ``P_{i+n} = P_i``; parameter
      ``x`` in ``[0, n)``.
    * open polygon: no phantom points are added.  Only the part of the limit
      curve that the given points determine is returned: ``c(x)`` needs every
      ``P_i`` with ``phi(x - i) != 0``, i.e. ``i`` in ``(x - hi, x - lo)``, so
      ``x`` runs over ``[hi - 1, n + lo]``.  This needs ``n >= hi - lo - 1``
      points (e.g. 6 for the DFH four-point scheme, support [-4, 3]);
      fewer raise :class:`LimitError`.

    Curvature ``kappa = (x' y'' - y' x'') / (x'^2 + y'^2)^{3/2}`` from the
    exact derivative values (so the scheme must be ``C^2``).  For ``C^1``
    schemes (Chaikin, DGL) :func:`discrete_curvature` gives the three-point
    (Menger) curvature of a fine sample, an estimate that need not converge.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from math import comb
from typing import Optional, Sequence

import flint
import numpy as np

from . import norms
from .laurent import Laurent, to_fraction, to_fmpq
from .schemes import Scheme, SchemeError


class LimitError(SchemeError):
    """The requested limit values are not determined (or not certified) for this scheme."""


@dataclass(frozen=True)
class DyadicGrid:
    """Values ``phi(m / 2^level)`` for ``m = first, first+1, ...``.

    ``values`` are Fractions (exact) or floats (estimate); ``exact`` says which.
    """

    level: int
    first: int
    values: tuple
    exact: bool

    @property
    def x(self) -> list[Fraction]:
        d = 2 ** self.level
        return [Fraction(self.first + i, d) for i in range(len(self.values))]

    def x_float(self) -> np.ndarray:
        return (self.first + np.arange(len(self.values))) / float(2 ** self.level)

    def floats(self) -> np.ndarray:
        return np.array([float(v) for v in self.values], dtype=np.float64)

    def at(self, x):
        """The value at the dyadic point ``x`` (0 outside the stored range); ``x`` exact."""
        xq = to_fraction(x) * 2 ** self.level
        if xq.denominator != 1:
            raise ValueError(f"{x} is not on the level-{self.level} dyadic grid")
        i = int(xq) - self.first
        if 0 <= i < len(self.values):
            return self.values[i]
        return Fraction(0) if self.exact else 0.0


# ------------------------------------------------------------------ integer values
def _eigen_system(scheme: Scheme):
    lo, hi = scheme.support
    a = scheme.symbol
    idx = list(range(lo, hi + 1))
    rows = [[a.coeff(2 * j - k) - (1 if j == k else 0) for k in idx] for j in idx]
    return idx, rows


def integer_values(scheme: Scheme) -> dict[int, Fraction]:
    """Exact ``phi(j)`` for the integers ``j`` of the support ``[lo, hi]``.

    Precondition: the scheme converges (not checked here).  Proved: the unique
    solution of ``v = A v, sum v = 1``; raises :class:`LimitError` if it is not
    unique or does not exist.
    """
    if not isinstance(scheme, Scheme):
        raise SchemeError(f"need a Scheme, got {type(scheme).__name__} (for a family use family.at(t))")
    scheme.check_convergence_conditions()
    idx, rows = _eigen_system(scheme)
    n = len(idx)
    aug = [r + [0] for r in rows] + [[1] * n + [1]]
    M = flint.fmpq_mat(n + 1, n + 1, [to_fmpq(c) for r in aug for c in r])
    R, rank = M.rref()
    # consistent and unique iff rank == n and no pivot in the last column
    if rank != n or any(R[i, n] != 0 and all(R[i, j] == 0 for j in range(n)) for i in range(n + 1)):
        raise LimitError(f"{scheme.name}: the eigenvalue 1 of the subdivision matrix is not simple; phi(j) is not determined")
    out = {}
    for i in range(n):
        piv = next(j for j in range(n) if R[i, j] != 0)
        out[idx[piv]] = to_fraction(R[i, n]) / to_fraction(R[i, piv])
    return {j: out.get(j, Fraction(0)) for j in idx}


def _integer_values_float(scheme: Scheme) -> np.ndarray:
    idx, rows = _eigen_system(scheme)
    A = np.array([[float(c) for c in r] for r in rows] + [[1.0] * len(idx)])
    rhs = np.zeros(len(idx) + 1)
    rhs[-1] = 1.0
    v, *_ = np.linalg.lstsq(A, rhs, rcond=None)
    return v


# ------------------------------------------------------------------ dyadic values
def values_exact(scheme: Scheme, level: int) -> DyadicGrid:
    """Exact ``phi(m/2^level)`` on the whole support (see module docstring).

    Precondition: the scheme converges.  ``level >= 0``.
    """
    if level < 0:
        raise ValueError("level must be >= 0")
    iv = integer_values(scheme)
    lo = min(iv)
    G = Laurent.from_coeffs([iv[j] for j in sorted(iv)], lo)
    for i in range(level):
        G = G * scheme.symbol.upsample(i)
    if G.is_zero():  # pragma: no cover - excluded by sum v = 1
        raise LimitError("phi vanishes on the grid")
    lo_s, hi_s = scheme.support
    first = lo_s * 2 ** level
    vals = [G.coeff(m) for m in range(first, hi_s * 2 ** level + 1)]
    return DyadicGrid(level, first, tuple(vals), True)


def values_float(scheme: Scheme, level: int) -> DyadicGrid:
    """ESTIMATE of ``phi(m/2^level)``: the float64 cascade (same grid as :func:`values_exact`)."""
    if level < 0:
        raise ValueError("level must be >= 0")
    v = _integer_values_float(scheme)
    af = np.array([float(c) for c in scheme.mask])
    c = np.convolve(v, norms.iterated_float(af, level))
    lo, hi = scheme.support
    # G0 starts at exponent lo, a^[level] at lo*(2^level - 1): product starts at lo*2^level
    n = (hi - lo) * 2 ** level + 1
    return DyadicGrid(level, lo * 2 ** level, tuple(float(x) for x in c[:n]), False)


# ------------------------------------------------------------------ derivatives
def derived_scheme(scheme: Scheme, k: int) -> Scheme:
    """``a_k(z) = 2^k a(z) / (1+z)^k = (1+z) b_k(z)``, the scheme of the k-th divided differences."""
    if k == 0:
        return scheme
    b = scheme.difference(k)  # raises SchemeError when (1+z)^(k+1) does not divide
    return Scheme(f"{scheme.name}^({k})", b * Laurent.one_plus_z(1), f"{k}-th derived scheme of {scheme.name}")


def certify_derivative(scheme: Scheme, k: int, ell_max: int = 12):
    """The smoothness certificate that ``scheme`` is ``C^k`` (exact), or raise :class:`LimitError`."""
    from .smoothness import certify

    cert = certify(scheme, k, ell_max)
    if cert is None:
        raise LimitError(f"{scheme.name}: C^{k} not certified with l <= {ell_max}; phi^({k}) may not exist (pass check=False to compute the formal values)")
    return cert


def _combine(psi_vals: Sequence, first: int, level: int, k: int, zero):
    """``sum_i (-1)^i C(k,i) psi(x - i)`` on the level grid."""
    s = 2 ** level
    n = len(psi_vals) + k * s
    out = [zero] * n
    for i in range(k + 1):
        c = (-1) ** i * comb(k, i)
        off = i * s
        for m, v in enumerate(psi_vals):
            out[m + off] += c * v
    return out


def derivative_exact(scheme: Scheme, k: int, level: int, check: bool = True, ell_max: int = 12) -> DyadicGrid:
    """Exact ``phi^(k)(m/2^level)`` on the support of phi.

    ``check=True``: first certify ``C^k`` (exact norm, ``l <= ell_max``); the
    values are then proved.  ``check=False``: the formal values of the
    construction (meaningful only if the scheme is ``C^k``).
    """
    if k < 0:
        raise ValueError("derivative order must be >= 0")
    if check:
        certify_derivative(scheme, k, ell_max)
    if k == 0:
        return values_exact(scheme, level)
    g = values_exact(derived_scheme(scheme, k), level)
    out = _combine(g.values, g.first, level, k, Fraction(0))
    return DyadicGrid(level, g.first, tuple(out), True)


def derivative_float(scheme: Scheme, k: int, level: int) -> DyadicGrid:
    """ESTIMATE of ``phi^(k)(m/2^level)`` (float cascade of the derived scheme; no check)."""
    if k == 0:
        return values_float(scheme, level)
    g = values_float(derived_scheme(scheme, k), level)
    out = _combine(np.array(g.values), g.first, level, k, 0.0)
    return DyadicGrid(level, g.first, tuple(float(x) for x in out), False)


def graph_curvature_max(scheme: Scheme, level: int, check: bool = True, ell_max: int = 12) -> tuple[float, float]:
    """ESTIMATE ``(max_x kappa(x), argmax)`` of the graph curvature
    ``|phi''| / (1 + phi'^2)^{3/2}`` over the level grid (exact values, float formula)."""
    d1 = derivative_exact(scheme, 1, level, check=check, ell_max=ell_max).floats()
    d2g = derivative_exact(scheme, 2, level, check=check, ell_max=ell_max)
    d2 = d2g.floats()
    kap = np.abs(d2) / (1 + d1 ** 2) ** 1.5
    i = int(np.argmax(kap))
    return float(kap[i]), float(d2g.x_float()[i])


# ------------------------------------------------------------------ curves
def _grid(scheme: Scheme, k: int, level: int, method: str, check: bool) -> DyadicGrid:
    if method == "exact":
        return derivative_exact(scheme, k, level, check=check) if k else values_exact(scheme, level)
    if method == "float":
        return derivative_float(scheme, k, level)
    raise ValueError("method must be 'exact' or 'float'")


def _points(points) -> np.ndarray:
    P = np.asarray(points, dtype=np.float64)
    if P.ndim == 1:
        P = P[:, None]
    if P.ndim != 2 or len(P) == 0:
        raise LimitError("control points must be a non-empty sequence of points")
    return P


def _curve_from_grid(g: DyadicGrid, P: np.ndarray, closed: bool, support) -> tuple[np.ndarray, np.ndarray]:
    s = 2 ** g.level
    vals = g.floats()
    n, dim = P.shape
    lo, hi = support
    if closed:
        N = n * s
        wrapped = np.zeros(N)
        np.add.at(wrapped, (g.first + np.arange(len(vals))) % N, vals)
        out = np.zeros((N, dim))
        for i in range(n):
            out += np.outer(np.roll(wrapped, i * s), P[i])
        return np.arange(N) / s, out
    if n < hi - lo - 1:
        raise LimitError(f"an open polygon needs at least {hi - lo - 1} points for this scheme (support [{lo}, {hi}]); got {n}")
    up = np.zeros(((n - 1) * s + 1, dim))
    up[::s] = P
    full = np.stack([np.convolve(up[:, d], vals) for d in range(dim)], axis=1)
    # full[r] is at x = (g.first + r)/s; keep x in [hi - 1, n + lo]
    r0 = (hi - 1) * s - g.first
    r1 = (n + lo) * s - g.first
    return (g.first + np.arange(r0, r1 + 1)) / s, full[r0:r1 + 1]


def limit_curve(scheme: Scheme, points, level: int = 7, closed: bool = True, derivative: int = 0,
                method: str = "exact", check: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Samples ``(x, c^(derivative)(x))`` of the limit curve at ``x = m/2^level``.

    ``points``: ``n x dim`` array-like.  Boundary handling: see the module
    docstring (closed = periodic; open = only the determined part, no phantom
    points).  Float output (an estimate for plotting; rounding errors only).
    """
    P = _points(points)
    g = _grid(scheme, derivative, level, method, check)
    return _curve_from_grid(g, P, closed, scheme.support)


def curvature(scheme: Scheme, points, level: int = 7, closed: bool = True, method: str = "exact",
              check: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Signed curvature ``(x, kappa(x))`` of the planar limit curve (needs a C^2 scheme)."""
    P = _points(points)
    if P.shape[1] != 2:
        raise LimitError("curvature needs planar (2-D) control points")
    x, d1 = limit_curve(scheme, P, level, closed, 1, method, check)
    _, d2 = limit_curve(scheme, P, level, closed, 2, method, check)
    num = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
    return x, num / np.hypot(d1[:, 0], d1[:, 1]) ** 3


def discrete_curvature(samples, closed: bool = True) -> np.ndarray:
    """ESTIMATE: signed Menger curvature ``4 Area / (|ab| |bc| |ca|)`` of consecutive
    sample triples (end points of an open sample get NaN)."""
    Q = np.asarray(samples, dtype=np.float64)
    A = np.roll(Q, 1, axis=0)
    C = np.roll(Q, -1, axis=0)
    ab, bc, ca = Q - A, C - Q, A - C
    cross = ab[:, 0] * bc[:, 1] - ab[:, 1] * bc[:, 0]
    den = np.linalg.norm(ab, axis=1) * np.linalg.norm(bc, axis=1) * np.linalg.norm(ca, axis=1)
    k = 2 * cross / den
    if not closed:
        k[0] = k[-1] = np.nan
    return k


def subdivide(scheme: Scheme, points, steps: int, closed: bool = True) -> np.ndarray:
    """ESTIMATE: ``steps`` float subdivision steps of a control polygon (the refined polygon
    itself, not limit points).  Open polygons keep only the determined refined points."""
    P = _points(points)
    a = {n: float(c) for n, c in scheme.symbol.as_dict().items()}
    lo, hi = scheme.support
    for _ in range(steps):
        n = len(P)
        if closed:
            Q = np.zeros((2 * n, P.shape[1]))
            for i in range(2 * n):
                for m, c in a.items():
                    if (i - m) % 2 == 0:
                        Q[i] += c * P[((i - m) // 2) % n]
        else:
            # (SP)_i needs P_j for j in [(i-hi)/2, (i-lo)/2]: keep i in [hi, 2(n-1)+lo]
            rows = []
            for i in range(hi, 2 * (n - 1) + lo + 1):
                rows.append(sum(c * P[(i - m) // 2] for m, c in a.items() if (i - m) % 2 == 0))
            if not rows:
                raise LimitError("too few points for an open subdivision step")
            Q = np.array(rows)
        P = Q
    return P
