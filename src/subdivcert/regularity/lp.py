"""A small dense float simplex for the gauge of an absolutely convex hull (search guidance only).

``gauge(V, y) = min { sum_k |c_k| : V c = y }``: the norm of ``y`` for the polytope
``absconv(columns of V)``.  Floats: the result only steers the polytope search; every
inclusion that is claimed is re-proved in exact rationals (:mod:`.polytope`).
"""
from __future__ import annotations

from typing import Optional

import numpy as np

TOL = 1e-11


def gauge(V: np.ndarray, y: np.ndarray, max_iter: int = 4000, start: Optional[list] = None) -> Optional[tuple[float, np.ndarray, list]]:
    """ESTIMATE ``(value, c, basis)`` of ``min sum|c| s.t. V c = y`` (two-phase tableau simplex, Dantzig's rule
    with Bland's rule after ``d`` degenerate pivots).  None when ``y`` is not in the column span (estimate).

    ``start``: ``d`` indices of linearly independent columns; then phase 1 is skipped (the signed columns
    ``+-v_j`` with ``c = V_start^-1 y`` form a feasible basis)."""
    d, m = V.shape
    n = 2 * m
    if start is not None and len(start) == d:
        B = V[:, start]
        try:
            cB = np.linalg.solve(B, y)
        except np.linalg.LinAlgError:
            cB = None
        if cB is not None and np.all(np.isfinite(cB)):
            sg = np.where(cB >= 0, 1.0, -1.0)
            Bs = B * sg
            A = np.hstack([V, -V])
            try:
                T = np.linalg.solve(Bs, np.hstack([A, y[:, None]]))
            except np.linalg.LinAlgError:
                T = None
            if T is not None:
                basis = [int(j) if sgn > 0 else int(j) + m for j, sgn in zip(start, sg)]
                return _phase2(T, basis, d, m, max_iter)
    return _two_phase(V, y, d, m, max_iter)


def _phase2(T, basis, d, m, max_iter):
    n = 2 * m
    cost = np.ones(n)
    degenerate = 0
    for _ in range(max_iter):
        red = cost - cost[basis] @ T[:, :n]
        if degenerate > d:
            cand = np.nonzero(red < -TOL)[0]
            if not len(cand):
                break
            j = int(cand[0])
        else:
            j = int(np.argmin(red))
            if red[j] >= -TOL:
                break
        col = T[:, j]
        pos = col > TOL
        if not pos.any():
            return None
        ratios = np.full(d, np.inf)
        ratios[pos] = T[pos, -1] / col[pos]
        r = int(np.argmin(ratios))
        degenerate = degenerate + 1 if ratios[r] < TOL else 0
        T[r] /= T[r, j]
        cc = T[:, j].copy()
        cc[r] = 0.0
        T -= np.outer(cc, T[r])
        basis[r] = j
    else:
        return None
    x = np.zeros(n)
    for r in range(d):
        x[basis[r]] = T[r, -1]
    c = x[:m] - x[m:]
    return float(np.abs(c).sum()), c, [b % m for b in basis]


def _two_phase(V, y, d, m, max_iter):
    n = 2 * m
    T = np.zeros((d, n + d + 1))
    T[:, :m] = V
    T[:, m:n] = -V
    T[:, n:n + d] = np.eye(d)
    T[:, -1] = y
    neg = T[:, -1] < 0
    T[neg, :n] *= -1
    T[neg, -1] *= -1
    T[:, n:n + d] = np.eye(d)
    basis = list(range(n, n + d))
    scale = max(1.0, float(np.abs(y).max()) if d else 1.0)

    def pivot(r, j):
        T[r] /= T[r, j]
        col = T[:, j].copy()
        col[r] = 0.0
        T[...] -= np.outer(col, T[r])
        basis[r] = j

    def run(cost, allowed):
        degenerate = 0
        for _ in range(max_iter):
            cb = cost[basis]
            red = cost[:allowed] - cb @ T[:, :allowed]
            if degenerate > d:  # Bland: the first improving column
                cand = np.nonzero(red < -TOL)[0]
                if not len(cand):
                    return True
                j = int(cand[0])
            else:
                j = int(np.argmin(red))
                if red[j] >= -TOL:
                    return True
            col = T[:, j]
            pos = col > TOL
            if not pos.any():
                return False
            ratios = np.full(d, np.inf)
            ratios[pos] = T[pos, -1] / col[pos]
            r = int(np.argmin(ratios))
            degenerate = degenerate + 1 if ratios[r] < TOL else 0
            pivot(r, j)
        return False

    c1 = np.zeros(n + d)
    c1[n:] = 1.0
    run(c1, n + d)
    art = [r for r in range(d) if basis[r] >= n]
    if any(T[r, -1] > 1e-9 * scale for r in art):
        return None
    for r in art:
        nz = np.nonzero(np.abs(T[r, :n]) > 1e-9)[0]
        if len(nz):
            pivot(r, int(nz[0]))
    c2 = np.zeros(n + d)
    c2[:n] = 1.0
    if not run(c2, n):
        return None
    x = np.zeros(n + d)
    for r in range(d):
        x[basis[r]] = T[r, -1]
    c = x[:m] - x[m:n]
    return float(np.abs(c).sum()), c, [b % m if b < n else -1 for b in basis]
