"""A small revised simplex for the gauge of an absolutely convex hull (search guidance only).

``gauge(V, y) = min { sum_k |c_k| : V c = y }``: the norm of ``y`` for the polytope
``absconv(columns of V)``.  As an LP over the signed columns ``+-v_k`` with cost 1: a basis is
``d`` linearly independent columns with signs, its dual vector ``pi = 1^T B^-1`` and the
reduced costs ``1 -+ pi.v_k`` (they do not depend on ``y``).  At the optimum
``|pi.v_k| <= 1`` for every ``k`` (``pi`` is a facet functional of the polytope) and
``gauge(y) = pi.y``.

Floats: the result only steers the polytope search; every inclusion that is claimed is
re-proved in exact rationals (:mod:`.polytope`).

*Why revised.*  Every basis of ``d`` independent columns is primal feasible after choosing
the signs from ``B^-1 y`` (so there is no phase 1), a warm start is just a list of column
indices, and a pivot costs one product ``V^T pi`` (``m d`` flops) plus a rank-one update
of the ``d x d`` inverse.  Dantzig's rule, then Bland's rule after ``d`` degenerate pivots in
a row (no cycling); the inverse is refactorised every :data:`REFACTOR` pivots and at the end.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

TOL = 1e-11
REFACTOR = 40


@dataclass
class LPResult:
    """ESTIMATE: ``value = sum |c|`` at the computed optimum, ``c`` on the ``basis`` columns
    (``y = sum c_t V[:, basis[t]]``), ``pi`` the dual vector (``max_k |pi.v_k| <= 1 + TOL``),
    ``Binv`` the inverse of the unsigned basis matrix."""

    value: float
    c: np.ndarray  # coefficients on basis columns (signed)
    basis: list  # column indices
    pi: np.ndarray
    Binv: np.ndarray
    pivots: int
    decided: Optional[str] = None  # early exit: "in" (value = a primal bound <= threshold) / "out" (a dual bound > threshold)


def solve_gauge(Vt: np.ndarray, y: np.ndarray, basis: list, max_iter: int = 2000, threshold: Optional[float] = None) -> Optional[LPResult]:
    """ESTIMATE of ``gauge(y)`` over the rows of ``Vt`` (``m x d``: the vertices as rows), started from
    ``basis`` (``d`` indices of linearly independent rows).  None when the start basis is singular or the
    iteration fails (numerically); the caller then treats ``y`` as outside (a new vertex), which is always safe.

    ``threshold``: stop as soon as the question ``gauge(y) <= threshold`` is decided: the primal value
    ``sum x`` of the current basis is an upper bound of the gauge, and ``pi.y / max_k |pi.v_k|`` a lower
    bound (``pi / max |pi.v_k|`` is dual feasible) -- weak duality, estimates in floats."""
    d = Vt.shape[1]
    basis = list(basis)
    if len(basis) != d:
        return None
    B = Vt[basis].T
    try:
        Binv = np.linalg.inv(B)
    except np.linalg.LinAlgError:
        return None
    c = Binv @ y
    sg = np.where(c >= 0, 1.0, -1.0)
    # signed basis: columns sg_t v_t; its inverse is diag(sg) Binv; x = |c|
    Sinv = Binv * sg[:, None]
    x = np.abs(c)
    degenerate = 0
    pivots = 0
    since = 0
    thr = np.inf if threshold is None else float(threshold)
    ratios = np.empty(d)
    for _ in range(max_iter):
        if x.sum() <= thr:
            return _result(Vt, y, basis, pivots, "in")
        pi = Sinv.sum(axis=0)  # 1^T S^-1
        s = Vt @ pi
        a = np.abs(s)
        j = int(a.argmax())
        amax = a[j]
        if amax > 0 and pi @ y > thr * amax:
            return _result(Vt, y, basis, pivots, "out", pi / amax)
        if amax <= 1 + TOL:
            break
        if degenerate > d:  # Bland: the first improving column
            j = int(np.flatnonzero(a > 1 + TOL)[0])
        col = Vt[j] if s[j] > 0 else -Vt[j]
        u = Sinv @ col
        pos = u > TOL
        if not pos.any():
            return None  # unbounded: impossible for a gauge (numerical trouble)
        ratios.fill(np.inf)
        np.divide(x, u, out=ratios, where=pos)
        r = int(ratios.argmin())
        theta = ratios[r]
        if not theta < np.inf:
            return None
        if theta < 0:
            theta = 0.0
        if degenerate > d:  # Bland: the smallest basis index among the ties
            ties = np.flatnonzero(ratios <= theta * (1 + 1e-12) + 1e-300)
            r = int(min(ties, key=lambda t: basis[t]))
        degenerate = degenerate + 1 if theta < TOL else 0
        x -= theta * u
        np.maximum(x, 0.0, out=x)
        x[r] = theta
        row = Sinv[r] / u[r]
        Sinv -= np.outer(u, row)
        Sinv[r] = row
        basis[r] = j
        sg[r] = 1.0 if s[j] > 0 else -1.0
        pivots += 1
        since += 1
        if since >= REFACTOR:
            since = 0
            try:
                Sinv = np.linalg.inv(Vt[basis].T * sg)
            except np.linalg.LinAlgError:
                return None
            x = np.maximum(Sinv @ y, 0.0)
    else:
        return None
    return _result(Vt, y, basis, pivots, None)


def _result(Vt, y, basis, pivots, decided, pi=None) -> Optional[LPResult]:
    """The result on ``basis``, refactorised (``c = B^-1 y`` afresh, for accuracy)."""
    try:
        Binv = np.linalg.inv(Vt[basis].T)
    except np.linalg.LinAlgError:
        return None
    c = Binv @ y
    if pi is None:
        pi = np.ones(len(basis)) @ (Binv * np.where(c >= 0, 1.0, -1.0)[:, None])
    value = float(pi @ y) if decided == "out" else float(np.abs(c).sum())
    return LPResult(value, c, list(basis), pi, Binv, pivots, decided)


def gauge(V: np.ndarray, y: np.ndarray, start: Optional[list] = None) -> Optional[tuple[float, np.ndarray, list]]:
    """ESTIMATE ``(value, c, basis)`` of ``min sum|c| s.t. V c = y`` (``V`` is ``d x m``; ``c`` has length ``m``).

    ``start``: ``d`` indices of linearly independent columns (default: a greedy independent set).
    None when ``y`` is not in the column span or the iteration fails (estimate)."""
    d, m = V.shape
    Vt = np.ascontiguousarray(V.T)
    if start is None:
        start = independent_rows(Vt)
        if len(start) < d:
            return None
    res = solve_gauge(Vt, y, start)
    if res is None or not np.allclose(Vt[res.basis].T @ res.c, y, rtol=1e-9, atol=1e-9 * max(1.0, float(np.abs(y).max()))):
        return None
    c = np.zeros(m)
    for t, j in enumerate(res.basis):
        c[j] += res.c[t]
    return res.value, c, list(res.basis)


def independent_rows(Vt: np.ndarray, tol: float = 1e-12) -> list[int]:
    """Up to ``d`` well-conditioned row indices of ``Vt`` (greedy pivoted Gram-Schmidt, floats)."""
    m, d = Vt.shape
    R = Vt.T.copy()
    chosen: list[int] = []
    for _ in range(d):
        norms_ = np.linalg.norm(R, axis=0)
        if chosen:
            norms_[chosen] = -1
        j = int(np.argmax(norms_))
        if norms_[j] <= tol:
            break
        chosen.append(j)
        q = R[:, j] / norms_[j]
        R = R - np.outer(q, q @ R)
    return chosen
