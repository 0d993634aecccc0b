"""A small batched revised simplex for the gauge of an absolutely convex hull (search guidance only).

``gauge(V, y) = min { sum_k |c_k| : V c = y }``: the norm of ``y`` for the polytope
``absconv(columns of V)``.  As an LP over the signed columns ``+-v_k`` with cost 1: a basis is
``d`` linearly independent columns with signs, its dual vector ``pi = 1^T B^-1`` and the
reduced costs ``1 -+ pi.v_k`` (they do not depend on ``y``).  At the optimum
``|pi.v_k| <= 1`` for every ``k`` (``pi`` is a facet functional of the polytope) and
``gauge(y) = pi.y``.

Floats: the result only steers the polytope search; every inclusion that is claimed is
re-proved in exact rationals (:mod:`.polytope`).

*Why revised, and why batched.*  Every basis of ``d`` independent columns is primal feasible
after choosing the signs from ``B^-1 y`` (so there is no phase 1), a warm start is just a list
of column indices, and a pivot costs one product ``V^T pi`` plus a rank-one update of the
``d x d`` inverse.  With ``d <= 20`` the cost of a pivot is the interpreter, not the
arithmetic, so :func:`solve_batch` runs many LPs (one per image ``y``) in lock step: one
matrix product prices all of them.  Dantzig's rule, with Bland's rule for an LP after ``d``
degenerate pivots in a row (no cycling); the inverses are refactorised every
:data:`REFACTOR` pivots and at the end.

*Early exit* (``threshold``): the question the search asks is only whether
``gauge(y) <= threshold``.  The primal value ``sum x`` of the current basis is an upper bound
of the gauge, and ``pi.y / max_k |pi.v_k|`` a lower bound (``pi / max_k |pi.v_k|`` is dual
feasible): an LP stops as soon as one of them decides (weak duality; estimates in floats).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

TOL = 1e-11
REFACTOR = 40


@dataclass
class LPResult:
    """ESTIMATE: ``value`` (``sum |c|`` on the final basis, or the dual bound when ``decided == "out"``), ``c``
    on the ``basis`` rows (``y = sum_t c_t V[basis_t]``), ``pi`` a dual vector (``max_k |pi.v_k| <= 1 + TOL``
    after normalisation), ``Binv`` the inverse of the unsigned basis matrix."""

    value: float
    c: np.ndarray
    basis: list
    pi: np.ndarray
    Binv: np.ndarray
    pivots: int
    decided: Optional[str] = None  # early exit: "in" (a primal bound <= threshold) / "out" (a dual bound > threshold)


def solve_batch(Vt: np.ndarray, Y: np.ndarray, bases: list, threshold: Optional[float] = None,
                max_iter: int = 2000) -> list:
    """ESTIMATES of ``gauge(y)`` for every row ``y`` of ``Y`` over the rows of ``Vt`` (``m x d``: vertices as rows),
    LP ``b`` started from ``bases[b]`` (``d`` indices of linearly independent rows).  Returns one
    :class:`LPResult` or None per LP (None: a singular start basis or a numerical failure; the caller then
    treats ``y`` as outside, a new vertex, which is always safe)."""
    n, d = Y.shape
    out: list = [None] * n
    if n == 0:
        return out
    basis = np.array([list(b) for b in bases], dtype=np.int64)
    if basis.shape != (n, d):
        return out
    B = np.transpose(Vt[basis], (0, 2, 1))  # (n, d, d): columns are the basis vertices
    ok = np.abs(np.linalg.det(B)) > 0
    Binv = np.zeros_like(B)
    if ok.any():
        Binv[ok] = np.linalg.inv(B[ok])
    c = np.einsum("bij,bj->bi", Binv, Y)
    sg = np.where(c >= 0, 1.0, -1.0)
    Sinv = Binv * sg[:, :, None]  # inverse of the signed basis diag(sg)
    x = np.abs(c)
    thr_in = -np.inf if threshold is None else float(threshold)  # no early exit without a threshold
    thr = np.inf if threshold is None else float(threshold)
    active = ok.copy()
    degenerate = np.zeros(n, dtype=np.int64)
    pivots = np.zeros(n, dtype=np.int64)
    decided: list = [None] * n
    since = 0
    for _ in range(max_iter):
        idx = np.flatnonzero(active)
        if not len(idx):
            break
        xs = x[idx].sum(axis=1)
        done_in = xs <= thr_in
        for b in idx[done_in]:
            decided[b] = "in"
            active[b] = False
        idx = idx[~done_in]
        if not len(idx):
            break
        pi = Sinv[idx].sum(axis=1)  # (k, d)
        S = pi @ Vt.T  # (k, m): all reduced costs at once
        A = np.abs(S)
        j = A.argmax(axis=1)
        amax = A[np.arange(len(idx)), j]
        lb_num = np.einsum("bi,bi->b", pi, Y[idx])
        done_out = (amax > 0) & (lb_num > thr * amax)
        opt = (amax <= 1 + TOL) & ~done_out
        for t in np.flatnonzero(done_out):
            b = idx[t]
            decided[b] = ("out", pi[t] / amax[t])
            active[b] = False
        for t in np.flatnonzero(opt):
            b = idx[t]
            decided[b] = "opt"
            active[b] = False
        go = ~(done_out | opt)
        idx, j, S, amax = idx[go], j[go], S[go], amax[go]
        if not len(idx):
            break
        bland = degenerate[idx] > d
        for t in np.flatnonzero(bland):  # Bland: the first improving column
            j[t] = int(np.flatnonzero(np.abs(S[t]) > 1 + TOL)[0])
        sgn = np.where(S[np.arange(len(idx)), j] > 0, 1.0, -1.0)
        col = Vt[j] * sgn[:, None]  # (k, d)
        u = np.einsum("bij,bj->bi", Sinv[idx], col)
        pos = u > TOL
        bad = ~pos.any(axis=1)
        for t in np.flatnonzero(bad):  # unbounded: impossible for a gauge (numerical trouble)
            active[idx[t]] = False
        keep = ~bad
        idx, j, u, pos, sgn, bland = idx[keep], j[keep], u[keep], pos[keep], sgn[keep], bland[keep]
        if not len(idx):
            continue
        xk = x[idx]
        ratios = np.full(u.shape, np.inf)
        np.divide(xk, u, out=ratios, where=pos)
        r = ratios.argmin(axis=1)
        k = np.arange(len(idx))
        theta = np.maximum(ratios[k, r], 0.0)
        for t in np.flatnonzero(bland):  # Bland: the smallest basis index among the ties
            ties = np.flatnonzero(ratios[t] <= theta[t] * (1 + 1e-12) + 1e-300)
            b = idx[t]
            r[t] = int(min(ties, key=lambda q: basis[b, q]))
        degenerate[idx] = np.where(theta < TOL, degenerate[idx] + 1, 0)
        xk = np.maximum(xk - theta[:, None] * u, 0.0)
        xk[k, r] = theta
        x[idx] = xk
        Sk = Sinv[idx]
        row = Sk[k, r, :] / u[k, r][:, None]  # (k, d)
        Sk -= u[:, :, None] * row[:, None, :]
        Sk[k, r, :] = row
        Sinv[idx] = Sk
        basis[idx, r] = j
        sg[idx, r] = sgn
        pivots[idx] += 1
        since += 1
        if since >= REFACTOR:
            since = 0
            a_idx = np.flatnonzero(active)
            Bs = np.transpose(Vt[basis[a_idx]], (0, 2, 1)) * sg[a_idx][:, None, :]
            good = np.abs(np.linalg.det(Bs)) > 0
            for t in np.flatnonzero(~good):
                active[a_idx[t]] = False
            g_idx = a_idx[good]
            if len(g_idx):
                Sinv[g_idx] = np.linalg.inv(Bs[good])
                x[g_idx] = np.maximum(np.einsum("bij,bj->bi", Sinv[g_idx], Y[g_idx]), 0.0)
    for b in range(n):
        if decided[b] is None:
            continue  # failed or out of iterations: None
        out[b] = _result(Vt, Y[b], list(int(q) for q in basis[b]), int(pivots[b]), decided[b])
    return out


def _result(Vt, y, basis, pivots, how) -> Optional[LPResult]:
    """The result on ``basis``, refactorised (``c = B^-1 y`` afresh, for accuracy)."""
    try:
        Binv = np.linalg.inv(Vt[basis].T)
    except np.linalg.LinAlgError:
        return None
    c = Binv @ y
    if isinstance(how, tuple):  # ("out", normalised dual vector)
        pi = how[1]
        return LPResult(float(pi @ y), c, basis, pi, Binv, pivots, "out")
    pi = np.ones(len(basis)) @ (Binv * np.where(c >= 0, 1.0, -1.0)[:, None])
    return LPResult(float(np.abs(c).sum()), c, basis, pi, Binv, pivots, "in" if how == "in" else None)


def solve_gauge(Vt: np.ndarray, y: np.ndarray, basis: list, max_iter: int = 2000, threshold: Optional[float] = None) -> Optional[LPResult]:
    """One LP of :func:`solve_batch`."""
    return solve_batch(Vt, y[None, :], [basis], threshold, max_iter)[0]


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
