"""Transition matrices ``T_e`` of a difference scheme on a window, and the injectivity hypothesis.

Notation (DESIGN.md): ``(S_b d)_i = sum_j b_{i-2j} d_j``.  For ``b`` supported on
``[lo_b, hi_b]`` and an integer ``L >= 1`` put ``s = 1 - hi_b`` and
``d = L - 1 + hi_b - lo_b``.  The window ``V = {s, ..., s+d-1}`` is the set of
indices of a sequence that the values of ``S_b`` at ``e + V`` depend on, for every
letter ``e = 0..L`` (checked by the index algebra: ``ceil((s+e+p-hi_b)/2) >= s`` and
``floor((s+e+p-lo_b)/2) <= s+d-1``).  So

    ``T_e[p][q] = b_{(s+e+p) - 2(s+q)}``,   ``(S_b d)|_(e+V) = T_e (d|_V)``,

and ``(S_b^k d)`` on the window of the dyadic interval ``2^-k([0, L] + n)`` (n an
integer combination of the letters) is a product ``T_w d|_V`` with ``|w| = k``
(Daubechies–Lagarias 1992, *Two-scale difference equations II*, SIAM J. Math.
Anal. 23, §2; Charina–Conti–Jetter–Zimmermann 2011, §2).  A letter ``e`` is the map
``x -> (x + e)/2`` of ``[0, L]`` onto ``[e/2, e/2 + L/2]``; a word over ``{0, 1}``
means the same map for every ``L``, and the ``L = 1`` window is a sub-window of the
``L = 2`` one that the letters 0, 1 map into itself, so
``spec T_w^(L=1) ⊂ spec T_w^(L=2)`` (block triangular).

With ``b = b_gamma`` these are the matrices of the scaled differences
``d^k = 2^(gamma k) Delta^(gamma+1) f^k`` (backward differences; ``Delta S_a = S_(a/(1+z)) Delta``),
identical to ``2^gamma D A_e R`` on the data window ``W`` of ``[0, L]``
(``tests/test_regularity.py`` checks ``T_e D = 2^gamma D A_e`` exactly).

*The reduced system.*  With ``k`` the factor order ((1+z)^k | a) take ``b = b_(k-1)``:
``Delta^m T_e(b_gamma) = 2^-m T_e(b_(k-1)) Delta^m`` for ``m = k-1-gamma`` (as matrices,
exact), and ``ker Delta^m`` (polynomial sequences of degree < m on the window) is invariant
with ``T_e`` upper triangular there, diagonal ``1/2, ..., 2^-m`` (generation of degree
``k-1``).  So ``JSR(T(b_gamma)) = max(1/2, 2^-m JSR(T(b_(k-1))))`` for ``m >= 1`` (block
triangular families: Jungers 2009, Prop. 1.5).  The polytope search works on the small
reduced system.

Injectivity (the hypothesis of the upper bound, :mod:`.spectral`): the map
``u -> g_u^(gamma) mod constants`` on ``[0, L]``, ``g_u = sum_(j in W) F_j phi(. - j)``
with ``Delta^(gamma+1) F = u``, is proved injective by the full column rank of the
``(gamma+1)``-th differences of ``g_u`` at the points ``p/2^M`` (exact phi values,
:func:`subdivcert.limitfn.values_exact`).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass
from fractions import Fraction
from typing import Optional

import flint

from ..laurent import Laurent, to_fmpq
from ..schemes import Scheme, SchemeError
from .rationals import diff_rows, mat


def difference_transitions(b: Laurent, L: int = 1) -> tuple:
    """The exact ``T_0, ..., T_L`` of the symbol ``b`` (module docstring); ``d x d`` python-flint matrices.

    ``d = 0`` (a monomial ``b``) gives ``0 x 0`` matrices.  Precondition: ``b != 0``, ``L >= 1``.
    """
    if b.is_zero():
        raise SchemeError("the difference symbol is zero")
    return transitions_on(b, *b.support, L)


def transitions_on(b: Laurent, lo: int, hi: int, L: int = 1) -> tuple:
    """``T_0, ..., T_L`` of ``b`` on the window of a support bound ``[lo, hi]`` containing the support of ``b``
    (zero coefficients allowed: the index algebra of the module docstring only needs ``b_n = 0`` outside
    ``[lo, hi]``).  A family ``b0 + t b1`` uses one window for every ``t``, so ``T_e(t) = T_e(b0) + t T_e(b1)``."""
    if L < 1:
        raise SchemeError("L must be >= 1")
    if not b.is_zero() and not (lo <= b.support[0] and b.support[1] <= hi):
        raise SchemeError(f"support bound [{lo}, {hi}] does not contain the support {b.support}")
    s = 1 - hi
    d = L - 1 + hi - lo
    return tuple(flint.fmpq_mat(d, d, [to_fmpq(b.coeff(s + e + p - 2 * (s + q))) for p in range(d) for q in range(d)])
                 for e in range(L + 1))


def window_start(b: Laurent) -> int:
    """``s = 1 - hi_b``: the first index of the window ``V``."""
    return 1 - b.support[1]


@dataclass(frozen=True)
class Transition:
    """``T_e`` (exact, e = 0..L) of ``b_gamma`` acting on ``u = 2^(gamma k) Delta^(gamma+1) F`` of the window of ``[0, L]``.

    ``window`` is the data window ``W`` of ``[0, L]`` and ``R`` a right inverse of the difference
    matrix ``D`` on it (``F = R u`` has differences ``u``): used by the injectivity proof only.
    """

    scheme: Scheme
    gamma: int
    L: int
    window: tuple  # data indices W
    R: Optional["flint.fmpq_mat"]  # right inverse of D (n x dim)
    B: tuple  # fmpq_mat, one per e

    @property
    def dim(self) -> int:
        return self.B[0].nrows()


def transition_matrices(scheme: Scheme, gamma: int, L: int = 2) -> Transition:
    """The exact transition matrices of ``b_gamma`` on the window of ``[0, L]``.  Raises SchemeError if gamma is not admissible."""
    if L < 1:
        raise SchemeError("L must be >= 1")
    b = scheme.difference(gamma)  # admissibility (raises SchemeError)
    lo, hi = scheme.support
    W = list(range(1 - hi, L - lo))
    n = len(W)
    dim = n - gamma - 1
    if dim < 0:
        raise SchemeError("window too small")
    R = None
    if dim:
        D = diff_rows(n, gamma + 1)
        Dext = [list(map(Fraction, r)) for r in D] + [[Fraction(1 if q == n - gamma - 1 + t else 0) for q in range(n)] for t in range(gamma + 1)]
        Dinv = mat(Dext).inv()
        R = flint.fmpq_mat(n, dim, [Dinv[i, j] for i in range(n) for j in range(dim)])
    Bs = difference_transitions(b, L)
    assert Bs[0].nrows() == dim, "window algebra"
    return Transition(scheme, gamma, L, tuple(W), R, Bs)


def word_product(B, w: tuple):
    """``T_w = T_(w_last) ... T_(w_first)`` (the first letter acts first)."""
    P = None
    for e in w:
        P = B[e] if P is None else B[e] * P
    if P is None:
        n = B[0].nrows()
        P = flint.fmpq_mat(n, n, [1 if i == j else 0 for i in range(n) for j in range(n)])
    return P


@functools.lru_cache(maxsize=64)
def _phi_window_matrix(scheme: Scheme, window: tuple, L: int, M: int) -> "flint.fmpq_mat":
    """Exact ``phi(p/2^M - j)`` for the points of ``[0, L]`` (rows) and ``j`` in the window (columns)."""
    from ..limitfn import values_exact

    grid = values_exact(scheme, M)
    pts = [Fraction(p, 2 ** M) for p in range(L * 2 ** M + 1)]
    return mat([[grid.at(y - j) for j in window] for y in pts])


def g_matrix(tr: Transition, M: int, order: int):
    """Exact matrix of the ``order``-th differences of ``g_u`` at the points ``p/2^M`` of ``[0, L]`` (columns: u)."""
    G = _phi_window_matrix(tr.scheme, tr.window, tr.L, M)
    Dp = mat(diff_rows(G.nrows(), order))
    return Dp * G * tr.R


def injective(tr: Transition, levels=(1, 2, 3, 4, 5)) -> Optional[int]:
    """The dyadic level M at which ``u -> g_u^(gamma) mod constants`` is proved injective, or None (unknown).

    Precondition: the scheme converges (phi values exact).  Proof: full column
    rank of the ``(gamma+1)``-th differences of ``g_u`` on the level-M grid.
    """
    if tr.dim == 0:
        return None
    for M in levels:
        if tr.L * 2 ** M + 1 - (tr.gamma + 1) < tr.dim:
            continue  # too few points for full rank
        H = g_matrix(tr, M, tr.gamma + 1)
        if H.rank() == tr.dim:
            return M
    return None
