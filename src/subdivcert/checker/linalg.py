"""Exact rational matrices for the regularity kinds (standard library only).

Matrices are lists of rows of Fractions.  What is here: the transition matrices
``T_e(b)`` of a difference symbol on the window of ``[0, L]``
(``T_e[p][q] = b_((s+e+p) - 2(s+q))``, ``s = 1 - hi_b``, ``d = L - 1 + hi_b - lo_b``;
``docs/certificates.md``, kinds ``polytope`` and ``spectral``), products, rank,
inverse and null space by Gauss–Jordan elimination, and the characteristic
polynomial by reduction to Hessenberg form (Cohen, *A Course in Computational
Algebraic Number Theory*, Alg. 2.2.9), all in exact rationals.
"""
from __future__ import annotations

from fractions import Fraction

from .result import Reject

Matrix = list[list[Fraction]]
MAX_DIM = 400


def transitions(b, L: int) -> list[Matrix]:
    """``[T_0, ..., T_L]`` of the symbol ``b = (offset, coefficients)`` (trimmed, not zero)."""
    off, c = b
    while c and c[-1] == 0:
        c = c[:-1]
    k0 = 0
    while k0 < len(c) and c[k0] == 0:
        k0 += 1
    if k0 == len(c):
        raise Reject("the difference symbol is zero")
    lo, hi = off + k0, off + len(c) - 1
    s = 1 - hi
    d = L - 1 + hi - lo
    if d > MAX_DIM:
        raise Reject(f"window dimension {d} exceeds this checker's limit {MAX_DIM}; not re-proved")

    def coef(n):
        i = n - off
        return c[i] if 0 <= i < len(c) else Fraction(0)

    return [[[coef(s + e + p - 2 * (s + q)) for q in range(d)] for p in range(d)] for e in range(L + 1)]


def mul(A: Matrix, B: Matrix) -> Matrix:
    n, m = len(A), len(B[0]) if B else 0
    Bt = list(zip(*B)) if B else []
    return [[sum((a * b for a, b in zip(row, col) if a and b), Fraction(0)) for col in Bt] for row in A] if m else [[] for _ in range(n)]


def apply(A: Matrix, v: list) -> list:
    return [sum((a * x for a, x in zip(row, v) if a and x), Fraction(0)) for row in A]


def identity(n: int) -> Matrix:
    return [[Fraction(int(i == j)) for j in range(n)] for i in range(n)]


def word_product(T: list[Matrix], word: list[int]) -> Matrix:
    """``T_w = T_(w_last) ... T_(w_first)`` (the first letter acts first)."""
    P = identity(len(T[0]))
    for e in word:
        P = mul(T[e], P)
    return P


def rref(A: Matrix) -> tuple[Matrix, list[int]]:
    """Reduced row echelon form and the pivot columns (exact)."""
    M = [list(r) for r in A]
    piv = []
    r = 0
    ncols = len(M[0]) if M else 0
    for j in range(ncols):
        i = next((i for i in range(r, len(M)) if M[i][j] != 0), None)
        if i is None:
            continue
        M[r], M[i] = M[i], M[r]
        pv = M[r][j]
        M[r] = [x / pv for x in M[r]]
        for t in range(len(M)):
            if t != r and M[t][j] != 0:
                f = M[t][j]
                M[t] = [x - f * y for x, y in zip(M[t], M[r])]
        piv.append(j)
        r += 1
        if r == len(M):
            break
    return M, piv


def rank(A: Matrix) -> int:
    return len(rref(A)[1]) if A and A[0] else 0


def nullspace(A: Matrix) -> list[list[Fraction]]:
    """A basis of ``{x : A x = 0}``."""
    n = len(A[0])
    R, piv = rref(A)
    free = [j for j in range(n) if j not in piv]
    out = []
    for f in free:
        v = [Fraction(0)] * n
        v[f] = Fraction(1)
        for i, pj in enumerate(piv):
            v[pj] = -R[i][f]
        out.append(v)
    return out


def inverse(A: Matrix) -> Matrix:
    """The exact inverse; Reject if singular."""
    n = len(A)
    aug = [list(A[i]) + [Fraction(int(i == j)) for j in range(n)] for i in range(n)]
    R, piv = rref(aug)
    if piv[:n] != list(range(n)):
        raise Reject("the vertex basis is singular")
    return [row[n:] for row in R]


def sub_scalar(A: Matrix, lam: Fraction) -> Matrix:
    return [[x - (lam if i == j else 0) for j, x in enumerate(row)] for i, row in enumerate(A)]


def charpoly(A: Matrix) -> list[Fraction]:
    """``det(x I - A)``, coefficients lowest degree first (Hessenberg reduction, exact)."""
    n = len(A)
    H = [list(r) for r in A]
    for m in range(1, n - 1):
        i = next((i for i in range(m, n) if H[i][m - 1] != 0), None)
        if i is None:
            continue
        if i != m:
            H[i], H[m] = H[m], H[i]
            for row in H:
                row[i], row[m] = row[m], row[i]
        t = H[m][m - 1]
        for i in range(m + 1, n):
            u = H[i][m - 1] / t
            if u == 0:
                continue
            H[i] = [x - u * y for x, y in zip(H[i], H[m])]
            for row in H:
                row[m] += u * row[i]
    polys = [[Fraction(1)]]  # p_0
    for m in range(1, n + 1):  # 1-based m
        # (x - h_mm) p_(m-1)
        prev = polys[m - 1]
        p = [Fraction(0)] + prev
        hmm = H[m - 1][m - 1]
        for t in range(len(prev)):
            p[t] -= hmm * prev[t]
        prod = Fraction(1)
        for i in range(m - 1, 0, -1):  # i = m-1 .. 1
            prod *= H[i][i - 1]  # h_(i+1, i) in 1-based = H[i][i-1]
            coef = H[i - 1][m - 1] * prod
            if coef:
                for t, x in enumerate(polys[i - 1]):
                    p[t] -= coef * x
        polys.append(p)
    return polys[n]
