"""Certified lower and upper bounds for the Hölder regularity of a subdivision scheme.

The quantity: ``alpha(S) = sup { s : phi in C^s }`` for the basic limit
function ``phi = S^inf delta`` (every limit ``sum_j f_j phi(. - j)`` is at least
as regular, and ``phi`` is one of them, so this is the regularity of the
scheme).  ``phi in C^s`` with ``s = r + beta``, ``r`` integer, ``0 < beta <= 1``,
means ``phi in C^r`` and ``phi^(r)`` is beta-Hölder.  Notation as everywhere:
``b_gamma = 2^gamma a / (1+z)^(gamma+1)``, ``N_l`` the class-sum norm
(:mod:`subdivcert.norms`).

Lower bound (Rioul 1992, *Simple regularity criteria for subdivision schemes*,
SIAM J. Math. Anal. 23:1544–1576, the sup-norm criterion; Dyn–Levin 2002,
*Subdivision schemes in geometric modelling*, Acta Numerica 11, §4, with
Cor. 4.11 for the C^gamma part as cited by DFH; Dyn 1992, Thm 3.4)
    If ``(1+z)^(gamma+1) | a`` and ``N_l(b_gamma) < 1`` then ``S`` is ``C^gamma``
    and ``alpha >= gamma + min(1, -log2(N_l(b_gamma)) / l)``.  (The scaled
    differences ``d^k = 2^(gamma k) Delta^(gamma+1) f^k`` obey
    ``d^{k+1} = S_{b_gamma} d^k``, so ``|d^k| <= C rho^k`` with
    ``rho = N_l^(1/l)``; the standard telescoping argument gives
    ``phi^(gamma)`` Hölder of order ``-log2 rho`` if that is ``< 1``,
    log-Lipschitz if it equals 1, Lipschitz if it exceeds 1; in the sup sense
    of ``alpha`` all three give the displayed bound.)  Only norms are used:
    no stability, no subspace.  We use a *proved upper bound* of ``N_l``
    (exact for short products, else the certified float enclosure of
    :func:`subdivcert.norms.norm_enclosure`), and report a rational
    ``lower = gamma + p/s`` with ``2^(p l) N^s <= 1`` checked in exact integer
    arithmetic, so ``lower`` is provably below the real number.

Upper bound (the argument of Daubechies–Lagarias 1992, *Two-scale difference
equations II. Local regularity, infinite products of matrices and fractals*,
SIAM J. Math. Anal. 23:1031–1079, and of Rioul 1992, made self-contained
here so that no stability assumption is imported: the one hypothesis the
argument needs is *checked exactly*, not assumed)
    Fix ``gamma`` with ``S`` certified ``C^gamma`` (a proved ``N_l(b_gamma) < 1``).  Let the mask be
    supported on ``[lo, hi]`` and take the interval ``[0, L]`` (``L = 2``).  The
    limit on ``[0, L]`` depends only on the data window ``W = {1-hi, ..., L-1-lo}``,
    and ``phi^(gamma)`` on ``[0, L]`` up to a constant only on the differences
    ``u = 2^(gamma k) Delta^(gamma+1) F`` of that data (generation of degree
    gamma).  One subdivision step and the sub-interval ``[e/2, e/2 + L/2]``
    (``e = 0..L``) give the *transition matrices* ``B_e``: ``u' = B_e u``, built
    exactly as ``2^gamma D A_e R`` (``D`` the difference matrix, ``R`` a right
    inverse, ``A_e`` the subdivision rows; the kernel condition
    ``D A_e ker D = 0`` is asserted).  For a word ``w`` the product ``B_w`` maps
    the window of ``[0, L]`` to that of a sub-interval of length ``2^-|w| L``;
    iterating shrinks to the fixed point ``x*`` of the word.

    *Injectivity hypothesis* (a form of local linear independence, checked
    exactly): the map ``u -> g_u^(gamma)`` (``g_u = sum_{j in W} F_j phi(y-j)``
    on ``[0, L]``) has no non-zero ``u`` with ``g_u^(gamma)`` constant.  We prove
    it by showing that the ``(gamma+1)``-th differences of ``g_u`` at the
    dyadic points ``p/2^M`` of ``[0, L]`` (exact phi values,
    :func:`subdivcert.limitfn.values_exact`) have full column rank in ``u``.
    Then ``osc_[0,L] g_u^(gamma)`` is a norm on ``u``.

    *Conclusion.* For every eigenvalue ``lambda`` of ``B_w`` (real or complex,
    start from the real part of an eigenvector):
    ``osc phi-data^(gamma)`` on the ``k``-th interval is ``>= c |lambda|^k`` while
    the interval has length ``2^(-k|w|) L``; so if ``|lambda| > 2^-|w|`` then
    ``alpha <= gamma - log2|lambda| / |w|``.  *Boundary case*
    ``lambda = +-2^-|w|`` (B-splines, Chaikin): ``alpha <= gamma + 1`` provided
    (for ``+``) the eigenvector's ``g_e`` is not a polynomial of degree
    ``<= gamma+1`` on ``[0, L]`` (checked exactly by ``(gamma+2)``-th
    differences), since ``C^(gamma+1)`` would force ``g_e^(gamma)`` to be linear;
    or ``lambda`` has a Jordan block (exact: ``nullity (B_w - lambda)^2 >
    nullity (B_w - lambda)``), since then the rescaled increments
    ``2^(k|w|) osc`` grow like ``k`` while ``C^(gamma+1)`` keeps them bounded
    (DD 4-point: the classical ``|x log x|`` behaviour).
    ``|lambda|`` is enclosed rigorously: exact characteristic polynomial of the
    rational ``B_w`` (FLINT) and arb root isolation (``fmpz_poly.complex_roots``);
    the bound uses ``abs_lower`` of the root, and ``upper = gamma + p/s`` with
    ``2^(p |w|) |lambda|_lo^s >= 1`` checked in exact integer arithmetic.
    The *search* for a good word is float (numpy) — a speed-up only.

Exact values from an invariant polytope (Guglielmi–Protasov polytope
algorithm; :func:`invariant_polytope`)
    When the upper bound comes from a *rational* eigenvalue ``lambda`` of a
    single transition matrix, we try to prove that ``rho = |lambda|`` is the
    joint spectral radius of the two-letter system on ``[0, 1]`` (``L = 1``):
    a polytope ``P = absconv(V)`` spanning R^dim with ``B_e V subset rho P``
    (every inclusion certified by exact coefficients ``mu``, ``sum |mu| <= 1``,
    from an exact simplex) makes the gauge of P an operator norm with
    ``||B_e|| <= rho``.  Every level-k window of ``d^k`` is ``B_w`` applied to a
    level-0 window, so ``|d^k| <= C rho^k`` and the lower-bound argument above
    gives ``alpha >= gamma + min(1, -log2 rho)``: with the upper bound, the
    exponent is exactly ``gamma - log2 rho`` (DFH eq. (1) and DD 6-point:
    ``2 - log2(9/16)``).

Where a hypothesis fails or is undecided the upper bound is ``None``
("unknown"), never a guess.  ``exact`` is a closed form when the two real
numbers behind ``lower`` and ``upper`` are provably equal (both ``gamma + 1``,
or ``N_l^|w| == |lambda|^l`` exactly with rational lambda).

Public API: :func:`holder_bounds` -> :class:`HolderResult` (``.lower``,
``.upper``, ``.exact``, ``.record()``); :func:`lower_bound`,
:func:`upper_bound`, :func:`transition_matrices`, :func:`injective`,
:func:`invariant_polytope`, :func:`arb_interval`.
"""
from __future__ import annotations

import functools
import itertools
import math
import sys
from dataclasses import dataclass, field
from fractions import Fraction
from math import comb
from typing import Optional

import flint
import numpy as np

from . import norms
from .certificates import fmt_decimal, fmt_rational
from .laurent import to_fmpq, to_fraction
from .schemes import Scheme, SchemeError

DENOM = 10 ** 4  # the rational bounds are gamma + p/DENOM

THEOREM_LOWER = ("Rioul 1992 / Dyn-Levin 2002 §4 (Cor. 4.11): N_l(b_gamma) < 1 implies C^gamma and "
                 "alpha >= gamma + min(1, -log2(N_l(b_gamma))/l)")
THEOREM_POLYTOPE = ("lower bound from the joint spectral radius of the transition matrices B_0, B_1 on [0, 1] "
                    "(every level-k window of d^k = 2^(gamma k) Delta^(gamma+1) f^k is B_w of a level-0 window): an invariant "
                    "polytope P = absconv(V) with B_e V subset rho P (exact LP certificates) gives |d^k| <= C rho^k, hence "
                    "alpha >= gamma + min(1, -log2 rho) by the same telescoping argument as the norm bound")
THEOREM_UPPER = ("Daubechies-Lagarias 1992 / Rioul 1992, argument made explicit in subdivcert.holder: "
                 "if S is C^gamma and u -> g_u^(gamma) is injective mod constants on [0,L] (checked exactly), then "
                 "alpha <= gamma - log2|lambda|/|w| for every eigenvalue lambda of a product B_w of transition matrices "
                 "with |lambda| > 2^-|w|; alpha <= gamma+1 at |lambda| = 2^-|w| under the non-polynomial check")


# ------------------------------------------------------------------ exact rational helpers
def _round_dyadic(x: Fraction, up: bool, bits: int = 80) -> Fraction:
    """``x`` rounded to the grid ``2^-bits`` relative to its magnitude, up or down (exact)."""
    if x <= 0:
        return x
    e = x.numerator.bit_length() - x.denominator.bit_length()
    scale = Fraction(2) ** (bits - e)
    y = x * scale
    q = -((-y.numerator) // y.denominator) if up else y.numerator // y.denominator
    return Fraction(q) / scale


def _rational_below_log_ratio(N: Fraction, ell: int, s: int = DENOM) -> Fraction:
    """Largest ``p/s`` with ``p/s <= -log2(N)/ell``, i.e. ``2^(p ell) N^s <= 1`` (exact integers).  N > 0."""
    N = _round_dyadic(N, up=True)  # a simpler rational >= N keeps the integers small
    est = -math.log2(N) / ell
    p = math.floor(est * s) + 2
    u, v = N.numerator, N.denominator
    us, vs = u ** s, v ** s

    def ok(p):  # 2^(p ell) u^s <= v^s
        e = p * ell
        return (us << e) <= vs if e >= 0 else us <= (vs << (-e))

    while not ok(p):
        p -= 1
    while ok(p + 1):
        p += 1
    return Fraction(p, s)


def _rational_above_log_ratio(lam: Fraction, m: int, s: int = DENOM) -> Fraction:
    """Smallest ``p/s`` with ``p/s >= -log2(lam)/m``, i.e. ``2^(p m) lam^s >= 1`` (exact integers).  lam > 0."""
    lam = _round_dyadic(lam, up=False)  # a simpler rational <= lam
    if lam <= 0:
        raise ValueError("lambda bound too small")
    est = -math.log2(lam) / m
    p = math.ceil(est * s) - 2
    u, v = lam.numerator, lam.denominator
    us, vs = u ** s, v ** s

    def ok(p):  # 2^(p m) u^s >= v^s
        e = p * m
        return (us << e) >= vs if e >= 0 else us >= (vs << (-e))

    while not ok(p):
        p += 1
    while ok(p - 1):
        p -= 1
    return Fraction(p, s)


def arb_interval(x) -> tuple[Fraction, Fraction]:
    """Exact rationals ``(lo, hi)`` with every point of the arb ball ``x`` in ``[lo, hi]`` (mid -+ rad, exact dyadics)."""
    man, exp = x.mid().man_exp()
    mid = Fraction(int(man)) * (Fraction(2) ** int(exp))
    rman, rexp = flint.arb(x.rad()).mid().man_exp()
    rad = Fraction(int(rman)) * (Fraction(2) ** int(rexp))
    return mid - rad, mid + rad


def _arb_to_fraction_lower(x) -> Fraction:
    """An exact rational ``<=`` every point of the arb ball ``x``."""
    return arb_interval(x)[0]


def _nullspace(M: "flint.fmpq_mat") -> list[list[Fraction]]:
    """Exact basis of the right null space of a rational matrix (via rref)."""
    R, rank = M.rref()
    n = M.ncols()
    piv = []
    for i in range(rank):
        piv.append(next(j for j in range(n) if R[i, j] != 0))
    free = [j for j in range(n) if j not in piv]
    out = []
    for f in free:
        v = [Fraction(0)] * n
        v[f] = Fraction(1)
        for i, pj in enumerate(piv):
            v[pj] = -to_fraction(R[i, f]) / to_fraction(R[i, pj])
        out.append(v)
    return out


def _mat(rows) -> "flint.fmpq_mat":
    r = len(rows)
    c = len(rows[0]) if r else 0
    return flint.fmpq_mat(r, c, [to_fmpq(x) for row in rows for x in row])


def _diff_rows(n: int, order: int) -> list[list[int]]:
    """``(n - order) x n`` matrix of ``order``-th backward differences of a length-n sequence."""
    return [[((-1) ** (order - (q - r)) * comb(order, q - r)) if 0 <= q - r <= order else 0 for q in range(n)] for r in range(n - order)]


# ------------------------------------------------------------------ lower bound
@dataclass(frozen=True)
class LowerBound:
    value: Fraction  # certified: alpha >= value
    gamma: int
    ell: int
    norm_bound: Fraction  # proved N_ell(b_gamma) <= norm_bound < 1
    norm_exact: Optional[Fraction]  # the exact norm when computed
    capped: bool  # -log2(N)/ell >= 1 so the bound is gamma + 1
    method: str = "norm"  # "norm": N_ell(b_gamma); "polytope": an invariant polytope norm of the transition matrices (ell = 1, norm_bound = rho)
    polytope: Optional[tuple] = None  # the vertices (rational vectors) when method == "polytope"

    def record(self) -> dict:
        d = {"value": fmt_rational(self.value), "value_decimal": fmt_decimal(self.value, 6, "down"), "gamma": self.gamma,
             "ell": self.ell, "norm_bound": fmt_rational(self.norm_bound),
             "norm_exact": None if self.norm_exact is None else fmt_rational(self.norm_exact), "capped": self.capped,
             "method": self.method, "theorem": THEOREM_LOWER if self.method == "norm" else THEOREM_POLYTOPE}
        if self.polytope is not None:
            d["polytope_vertices"] = [[fmt_rational(x) for x in v] for v in self.polytope]
        return d


def _norm_estimates(b, ell_max: int) -> list[float]:
    """ESTIMATES of N_1..N_ell_max (one float cascade; search guidance only)."""
    bf = np.array([float(c) for c in b.coeffs()])
    c = np.ones(1)
    out = []
    for ell in range(1, ell_max + 1):
        up = np.zeros(2 * len(c) - 1)
        up[::2] = c
        c = np.convolve(up, bf)
        out.append(float(norms.class_sums_float(c, norms.iterated_offset(b, ell), ell).max()))
    return out


EXACT_LENGTH_LIMIT = 200_000  # use the exact norm when b^[l] has at most this many coefficients


def _certified_norm(b, ell: int) -> tuple[Fraction, Optional[Fraction]]:
    """(proved upper bound, exact or None) of N_ell(b)."""
    if norms.iterated_length(b, ell) <= EXACT_LENGTH_LIMIT:
        v = norms.norm_exact(b, ell)
        return v, v
    return _round_dyadic(norms.norm_enclosure(b, ell).hi, up=True, bits=64), None  # a short rational >= the proved bound


def lower_bound(scheme: Scheme, ell_max: int = 16, gammas=None, search_ell: int = 8) -> Optional[LowerBound]:
    """Best certified lower bound over ``gamma`` (all admissible, or ``gammas``) and ``l <= ell_max``.

    Search (float estimates, a speed-up): every gamma at ``l <= search_ell``;
    the best gamma and its neighbours at ``l <= ell_max``.  Every reported
    value is then proved (exact norm or certified enclosure).  ``None`` when no
    ``N_l(b_gamma) < 1`` is found ("unknown", not "not convergent").
    Precondition, checked: ``a(1) = 2``, ``a(-1) = 0`` (:class:`SchemeError`).
    """
    scheme.check_convergence_conditions()
    k = scheme.factor_order()
    gl = list(range(0, k)) if gammas is None else [g for g in gammas if 0 <= g < k]
    if not gl:
        return None
    est = {}
    for g in gl:
        b = scheme.difference(g)
        # an explicit gamma list is searched at full depth (contraction may start only beyond search_ell)
        e = _norm_estimates(b, min(search_ell, ell_max) if gammas is None else ell_max)
        est[g] = max((g + min(1.0, -math.log2(v) / (i + 1)) for i, v in enumerate(e) if 0 < v < 1), default=None)
    cand = [g for g in gl if est[g] is not None]
    if not cand:
        return None
    gbest = max(cand, key=lambda g: est[g])
    refine = [g for g in (gbest - 1, gbest, gbest + 1) if g in gl]
    best: Optional[LowerBound] = None
    for g in refine:
        b = scheme.difference(g)
        e = _norm_estimates(b, ell_max)
        scores = [(g + min(1.0, -math.log2(v) / (i + 1)), i + 1) for i, v in enumerate(e) if 0 < v < 1]
        if not scores:
            continue
        # certify the two best ell (estimates can tie within rounding)
        for _, ell in sorted(scores, key=lambda t: (-round(t[0], 9), t[1]))[:2]:
            nb, nex = _certified_norm(b, ell)
            if not nb < 1:
                continue
            beta = _rational_below_log_ratio(nb, ell) if nb > 0 else Fraction(1)
            capped = beta >= 1
            val = g + min(Fraction(1), beta)
            if best is None or val > best.value:
                best = LowerBound(val, g, ell, nb, nex, capped)
    return best


# ------------------------------------------------------------------ transition matrices
@dataclass(frozen=True)
class Transition:
    """``B_e`` (exact, e = 0..L) acting on ``u = 2^(gamma k) Delta^(gamma+1) F`` of the window of ``[0, L]``."""

    scheme: Scheme
    gamma: int
    L: int
    window: tuple  # data indices W
    R: "flint.fmpq_mat"  # right inverse of D (n x dim)
    B: tuple  # fmpq_mat, one per e

    @property
    def dim(self) -> int:
        return self.B[0].nrows()


def transition_matrices(scheme: Scheme, gamma: int, L: int = 2) -> Transition:
    """The exact transition matrices (see module docstring).  Raises SchemeError if gamma is not admissible."""
    if L < 1:
        raise SchemeError("L must be >= 1")
    scheme.difference(gamma)  # admissibility (raises SchemeError)
    lo, hi = scheme.support
    W = list(range(1 - hi, L - lo))
    n = len(W)
    dim = n - gamma - 1
    if dim < 0:
        raise SchemeError("window too small")
    a = scheme.symbol
    D = _diff_rows(n, gamma + 1)
    Dext = [list(map(Fraction, r)) for r in D] + [[Fraction(1 if q == n - gamma - 1 + t else 0) for q in range(n)] for t in range(gamma + 1)]
    Dinv = _mat(Dext).inv()
    R = flint.fmpq_mat(n, max(dim, 0), [Dinv[i, j] for i in range(n) for j in range(dim)]) if dim else None
    Dm = _mat(D) if dim else None
    P = _mat([[Fraction(W[q]) ** j for j in range(gamma + 1)] for q in range(n)])
    Bs = []
    for e in range(L + 1):
        We = [j + e for j in W]
        A = _mat([[a.coeff(We[p] - 2 * W[q]) for q in range(n)] for p in range(n)])
        if dim == 0:
            Bs.append(flint.fmpq_mat(0, 0, []))
            continue
        K = Dm * A * P
        if any(K[i, j] != 0 for i in range(K.nrows()) for j in range(K.ncols())):
            raise SchemeError(f"{scheme.name}: D A ker(D) != 0 at gamma={gamma}; the scheme does not generate degree {gamma}")
        Bs.append(Dm * A * R * (2 ** gamma))
    return Transition(scheme, gamma, L, tuple(W), R, tuple(Bs))


@functools.lru_cache(maxsize=64)
def _phi_window_matrix(scheme: Scheme, window: tuple, L: int, M: int) -> "flint.fmpq_mat":
    """Exact ``phi(p/2^M - j)`` for the points of ``[0, L]`` (rows) and ``j`` in the window (columns)."""
    from .limitfn import values_exact

    grid = values_exact(scheme, M)
    pts = [Fraction(p, 2 ** M) for p in range(L * 2 ** M + 1)]
    return _mat([[grid.at(y - j) for j in window] for y in pts])


def _g_matrix(tr: Transition, M: int, order: int):
    """Exact matrix of the ``order``-th differences of ``g_u`` at the points ``p/2^M`` of ``[0, L]`` (columns: u)."""
    G = _phi_window_matrix(tr.scheme, tr.window, tr.L, M)
    Dp = _mat(_diff_rows(G.nrows(), order))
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
        H = _g_matrix(tr, M, tr.gamma + 1)
        if H.rank() == tr.dim:
            return M
    return None


# ------------------------------------------------------------------ upper bound
@dataclass(frozen=True)
class UpperBound:
    value: Fraction  # certified: alpha <= value
    gamma: int
    word: tuple
    lam_abs_lower: Fraction  # proved |lambda| >= this
    lam_estimate: complex
    charpoly: list  # integer coefficients (low first) of the characteristic polynomial (scaled)
    injective_level: int
    boundary: bool
    lam_exact: Optional[Fraction] = None  # when lambda is rational

    @property
    def closed_form(self) -> Optional[str]:
        """The exact real number behind ``value`` when lambda is rational: ``gamma - log2|lambda|/|w|``."""
        if self.boundary:
            return str(self.gamma + 1)
        if self.lam_exact is None:
            return None
        m = len(self.word)
        return f"{self.gamma} - log2({abs(self.lam_exact)})" + (f"/{m}" if m > 1 else "")

    def record(self) -> dict:
        return {"value": fmt_rational(self.value), "value_decimal": fmt_decimal(self.value, 6, "up"), "gamma": self.gamma,
                "closed_form": self.closed_form,
                "word": "".join(map(str, self.word)), "word_length": len(self.word),
                "lambda_abs_lower": fmt_rational(self.lam_abs_lower), "lambda_estimate": str(self.lam_estimate),
                "lambda_exact": None if self.lam_exact is None else fmt_rational(self.lam_exact),
                "charpoly": [str(c) for c in self.charpoly], "injective_level": self.injective_level,
                "boundary_case": self.boundary, "theorem": THEOREM_UPPER}


def _float_mats(tr: Transition) -> list[np.ndarray]:
    return [np.array([[float(to_fraction(B[i, j])) for j in range(B.ncols())] for i in range(B.nrows())]) for B in tr.B]


def search_words(tr: Transition, max_word: int, top: int = 3) -> list[tuple[float, tuple]]:
    """ESTIMATE: the words (length <= max_word) with the largest ``rho(B_w)^(1/|w|)`` (numpy eigvals)."""
    mats = _float_mats(tr)
    best: list[tuple[float, tuple]] = []
    prods = {(): np.eye(tr.dim)}
    for m in range(1, max_word + 1):
        new = {}
        for w, P in prods.items():
            if len(w) != m - 1:
                continue
            for e, B in enumerate(mats):
                Q = B @ P  # B_w for w = (..., e): apply earlier letters first
                ww = w + (e,)
                new[ww] = Q
                r = max(abs(np.linalg.eigvals(Q))) if tr.dim else 0.0
                best.append((r ** (1.0 / m), ww))
        prods.update(new)
    best.sort(key=lambda t: (-round(t[0], 10), len(t[1]), t[1]))
    out, seen = [], set()
    for r, w in best:
        if round(r, 10) in seen:
            continue
        seen.add(round(r, 10))
        out.append((r, w))
        if len(out) >= top:
            break
    return out


def _word_product(tr: Transition, w: tuple):
    P = None
    for e in w:
        P = tr.B[e] if P is None else tr.B[e] * P
    return P


def _int_charpoly(P) -> "flint.fmpz_poly":
    cp = P.charpoly()
    cs = [to_fraction(c) for c in cp.coeffs()]
    D = 1
    for c in cs:
        D = D * c.denominator // math.gcd(D, c.denominator)
    return flint.fmpz_poly([int(c * D) for c in cs])


def _certify_word(tr: Transition, w: tuple, inj_level: int) -> Optional[UpperBound]:
    m = len(w)
    P = _word_product(tr, w)
    cp = _int_charpoly(P)
    roots = cp.complex_roots()
    best = None
    for r, _mult in roots:
        lo_abs = _arb_to_fraction_lower(r.abs_lower())
        if best is None or lo_abs > best[0]:
            best = (lo_abs, r)
    if best is None or best[0] <= 0:
        return None
    lam_lo, r = best
    thr = Fraction(1, 2 ** m)
    est = complex(float(r.real.mid()), float(r.imag.mid()))
    if lam_lo > thr:
        beta = _rational_above_log_ratio(lam_lo, m)
        return UpperBound(tr.gamma + beta, tr.gamma, w, lam_lo, est, [int(c) for c in cp.coeffs()], inj_level, False,
                          _rational_root_in(cp, r))
    return None


def _rational_root_in(cp: "flint.fmpz_poly", r) -> Optional[Fraction]:
    """The rational root of ``cp`` inside the (isolating) ball ``r``, if there is one (exact: linear factors)."""
    if not r.imag.is_zero():
        return None
    _c, facs = cp.factor()
    for f, _e in facs:
        if f.degree() == 1:
            c = f.coeffs()
            root = Fraction(-int(c[0]), int(c[1]))
            if r.real.contains(flint.fmpq(root.numerator, root.denominator)):
                return root
    return None


def _boundary_bound(tr: Transition, inj_level: int, max_word: int = 2) -> Optional[UpperBound]:
    """``alpha <= gamma + 1`` from an exact eigenvalue ``+-2^-|w|`` (see module docstring)."""
    for m in range(1, max_word + 1):
        for w in itertools.product(range(tr.L + 1), repeat=m):
            P = _word_product(tr, w)
            cp = P.charpoly()
            for lam in (Fraction(1, 2 ** m), Fraction(-1, 2 ** m)):
                if cp(to_fmpq(lam)) != 0:
                    continue
                n = tr.dim
                E = P - flint.fmpq_mat(n, n, [to_fmpq(lam if i == j else 0) for i in range(n) for j in range(n)])
                basis = _nullspace(E)
                jordan = len(_nullspace(E * E)) > len(basis)
                if jordan or lam < 0:
                    ok = bool(basis)  # injectivity suffices (sign flip, or a Jordan chain: unbounded h_k)
                else:
                    H = _g_matrix(tr, max(inj_level, 2) + 1, tr.gamma + 2)
                    ok = False
                    for v in basis:
                        hv = H * _mat([[x] for x in v])
                        if any(hv[i, 0] != 0 for i in range(hv.nrows())):
                            ok = True
                            break
                if ok:
                    return UpperBound(Fraction(tr.gamma + 1), tr.gamma, w, abs(lam), complex(float(lam)),
                                      [int(c) for c in _int_charpoly(P).coeffs()], inj_level, True, lam)
    return None


def upper_bound(scheme: Scheme, gamma: int, max_word: int = 6, L: int = 2, certified_C_gamma: bool = False) -> tuple[Optional[UpperBound], str]:
    """Certified upper bound at this gamma, or (None, reason).

    Preconditions checked: ``C^gamma`` certified (exact norm, l <= 16) unless
    ``certified_C_gamma``; injectivity (exact, dyadic levels 1..4).
    """
    from .smoothness import certify

    if not certified_C_gamma and certify(scheme, gamma, 16) is None:
        return None, f"C^{gamma} not certified (l <= 16)"
    tr = transition_matrices(scheme, gamma, L)
    if tr.dim == 0:
        return None, "no differences on the window (dim 0)"
    M = injective(tr)
    if M is None:
        return None, "injectivity of u -> g_u^(gamma) not proved (levels 1..4): unknown"
    best = None
    for r, w in search_words(tr, max_word):
        if r <= 0.5 + 1e-12:
            continue
        ub = _certify_word(tr, w, M)
        if ub is not None and (best is None or ub.value < best.value):
            best = ub
    if best is None:
        ub = _boundary_bound(tr, M)
        if ub is not None:
            return ub, "boundary case"
        return None, "no word with |lambda| > 2^-|w| and no boundary eigenvector"
    return best, "ok"


# ------------------------------------------------------------------ invariant polytope (exact)
def _simplex_min(A, b, c):
    """``min c.y`` s.t. ``A y = b``, ``y >= 0`` in exact Fractions (two-phase simplex, Bland's rule).

    Returns ``(value, y)`` or None when infeasible.  Small dense problems only.
    """
    m, n = len(A), len(A[0])
    A = [[Fraction(x) for x in row] for row in A]
    b = [Fraction(x) for x in b]
    for i in range(m):
        if b[i] < 0:
            A[i] = [-x for x in A[i]]
            b[i] = -b[i]
    T = [A[i] + [Fraction(int(j == i)) for j in range(m)] + [b[i]] for i in range(m)]
    basis = [n + i for i in range(m)]
    N = n + m

    def pivot(r, col):
        pv = T[r][col]
        T[r] = [x / pv for x in T[r]]
        for i in range(m):
            if i != r and T[i][col] != 0:
                f = T[i][col]
                T[i] = [a - f * bb for a, bb in zip(T[i], T[r])]
        basis[r] = col

    def run(cost, ncols):
        while True:
            cb = [cost[basis[i]] for i in range(m)]
            enter = next((j for j in range(ncols) if j not in basis
                          and cost[j] - sum(cb[i] * T[i][j] for i in range(m)) < 0), None)
            if enter is None:
                return
            best = None
            for i in range(m):
                if T[i][enter] > 0:
                    ratio = T[i][-1] / T[i][enter]
                    if best is None or ratio < best[0] or (ratio == best[0] and basis[i] < basis[best[1]]):
                        best = (ratio, i)
            if best is None:  # pragma: no cover - the gauge LP is bounded below by 0
                raise ValueError("unbounded LP")
            pivot(best[1], enter)

    run([Fraction(0)] * n + [Fraction(1)] * m, N)
    if any(basis[i] >= n and T[i][-1] != 0 for i in range(m)):
        return None
    for i in range(m):
        if basis[i] >= n:
            j = next((j for j in range(n) if T[i][j] != 0), None)
            if j is not None:
                pivot(i, j)
    run([Fraction(x) for x in c] + [Fraction(0)] * m, n)
    y = [Fraction(0)] * n
    for i in range(m):
        if basis[i] < n:
            y[basis[i]] = T[i][-1]
    return sum(ci * yi for ci, yi in zip(c, y)), y


def _gauge_certificate(V: list, x: list) -> Optional[list]:
    """Exact ``mu`` with ``x = sum mu_j V_j`` and minimal ``sum |mu_j|`` (None if x is not in the span)."""
    d, k = len(x), len(V)
    A = [[V[j][i] for j in range(k)] + [-V[j][i] for j in range(k)] for i in range(d)]
    r = _simplex_min(A, x, [1] * (2 * k))
    if r is None:
        return None
    y = r[1]
    return [y[j] - y[k + j] for j in range(k)]


def invariant_polytope(tr: Transition, rho: Fraction, max_vertices: int = 40, progress=None) -> Optional[list]:
    """Vertices V of a polytope ``P = absconv(V)`` spanning R^dim with ``B_e v in rho P`` for all e, v (exact), or None.

    The polytope algorithm (Guglielmi–Protasov): start from the eigenvectors
    of the letters for the eigenvalue ``rho`` (rational, exact null spaces),
    add ``B_e v / rho`` whenever it is outside the current polytope (exact LP).
    Termination proves ``JSR({B_e}) <= rho`` (the gauge of P is an operator
    norm with ``||B_e|| <= rho``).  Every inclusion is re-verified from its
    exact coefficients before returning.  None ("unknown") if no invariant
    polytope is found within ``max_vertices``.  ``progress(stage)`` (optional,
    display only) is called before every exact LP.
    """
    tick = progress or (lambda stage: None)
    n = tr.dim
    Bs = [[[to_fraction(B[i, j]) for j in range(n)] for i in range(n)] for B in tr.B]
    lamI = flint.fmpq_mat(n, n, [to_fmpq(rho if i == j else 0) for i in range(n) for j in range(n)])
    V: list = []
    for B in tr.B:
        for v in _nullspace(B - lamI):
            if not V or _gauge_certificate(V, v) is None:
                V.append(v)
    for B in tr.B:  # -rho eigenvectors too
        for v in _nullspace(B + lamI):
            if not V or _gauge_certificate(V, v) is None:
                V.append(v)
    if not V:
        return None
    todo = list(V)
    while todo:
        v = todo.pop(0)
        for B in Bs:
            x = [sum(B[i][j] * v[j] for j in range(n)) / rho for i in range(n)]
            tick(f"invariant polytope: {len(V)} vertices")
            mu = _gauge_certificate(V, x)
            if mu is None or sum(abs(t) for t in mu) > 1:
                V.append(x)
                todo.append(x)
                if len(V) > max_vertices:
                    return None
    if _mat(V).rank() != n:
        return None  # the gauge is not a norm on R^n
    for v in V:  # re-verify every inclusion exactly
        for B in Bs:
            x = [sum(B[i][j] * v[j] for j in range(n)) / rho for i in range(n)]
            tick(f"invariant polytope: re-verifying {len(V)} vertices")
            mu = _gauge_certificate(V, x)
            if mu is None or sum(abs(t) for t in mu) > 1 or any(sum(mu[j] * V[j][i] for j in range(len(V))) != x[i] for i in range(n)):
                return None
    return V


def _polytope_lower(scheme: Scheme, ub: "UpperBound", progress=None) -> Optional[LowerBound]:
    """When the upper bound comes from a rational eigenvalue of a single letter, try to prove JSR = |lambda| (L = 1 system)."""
    if ub is None or ub.boundary or ub.lam_exact is None or len(ub.word) != 1:
        return None
    rho = abs(ub.lam_exact)
    tr1 = transition_matrices(scheme, ub.gamma, 1)
    if tr1.dim == 0:
        return None
    V = invariant_polytope(tr1, rho, progress=progress)
    if V is None:
        return None
    beta = _rational_below_log_ratio(rho, 1)
    return LowerBound(ub.gamma + min(Fraction(1), beta), ub.gamma, 1, rho, None, beta >= 1, "polytope", tuple(tuple(v) for v in V))


# ------------------------------------------------------------------ result
@dataclass(frozen=True)
class HolderResult:
    scheme: Scheme
    lower: Optional[LowerBound]
    upper: Optional[UpperBound]
    upper_reason: str
    exact: Optional[str]

    @property
    def gap(self) -> Optional[Fraction]:
        if self.lower is None or self.upper is None:
            return None
        return self.upper.value - self.lower.value

    def record(self) -> dict:
        return {
            "scheme": self.scheme.name,
            "lower": None if self.lower is None else fmt_rational(self.lower.value),
            "upper": None if self.upper is None else fmt_rational(self.upper.value),
            "exact": self.exact,
            "lower_details": None if self.lower is None else self.lower.record(),
            "upper_details": None if self.upper is None else self.upper.record(),
            "upper_reason": self.upper_reason,
            "definition": "alpha = sup{s : phi in C^s}",
        }


def _exact_form(lb: LowerBound, ub: UpperBound) -> Optional[str]:
    lb_real_capped = lb.capped or (lb.norm_exact is not None and lb.norm_exact <= Fraction(1, 2 ** lb.ell))
    if lb_real_capped and lb.gamma + 1 == ub.value and ub.boundary:
        return str(lb.gamma + 1)
    if ub.lam_exact is not None and lb.norm_exact is not None and lb.gamma == ub.gamma:
        m = len(ub.word)
        if lb.norm_exact ** m == abs(ub.lam_exact) ** lb.ell:
            return f"{lb.gamma} - log2({lb.norm_exact})/{lb.ell}"
    return None


def holder_bounds(scheme: Scheme, ell_max: int = 16, max_word: int = 6, L: int = 2, progress=None) -> HolderResult:
    """Certified ``lower <= alpha <= upper`` (see module docstring for the theorems and conditions).

    The upper bound is tried at the lower bound's gamma (where ``C^gamma`` is
    already certified by the same norm) and at ``gamma - 1``; the smaller
    certified value is kept.  ``None`` fields are "unknown".  ``progress(stage)``
    (optional, display only) is called at each stage and before each exact LP
    of the invariant-polytope search.
    """
    tick = progress or (lambda stage: None)
    if not isinstance(scheme, Scheme):
        raise SchemeError("holder_bounds needs a Scheme (for a family use family.at(t))")
    scheme.check_convergence_conditions()
    tick("lower bound (norms)")
    lb = lower_bound(scheme, ell_max)
    if lb is None:
        return HolderResult(scheme, None, None, "no C^0 certificate: nothing is certified", None)
    ub, reason = None, ""
    for g in (lb.gamma, lb.gamma - 1):
        if g < 0:
            continue
        tick(f"upper bound at gamma = {g} (spectral radii)")
        u, why = upper_bound(scheme, g, max_word, L, certified_C_gamma=(g <= lb.gamma))
        if u is not None and (ub is None or u.value < ub.value):
            ub, reason = u, why
        elif ub is None:
            reason = why
    if ub is not None and lb.value > ub.value:  # pragma: no cover - would be a bug in a theorem's implementation
        raise AssertionError(f"{scheme.name}: certified lower {lb.value} > certified upper {ub.value}")
    exact = _exact_form(lb, ub) if ub is not None else None
    if exact is None and ub is not None:
        pl = _polytope_lower(scheme, ub, progress=tick)
        if pl is not None and pl.value >= lb.value:
            lb = pl
            exact = ub.closed_form  # both bounds are the real number gamma - log2|lambda|
    return HolderResult(scheme, lb, ub, reason, exact)


# ------------------------------------------------------------------ the API name
class _CallableModule(type(sys.modules[__name__])):
    """``subdivcert.holder`` is both this module and the API function
    :func:`subdivcert.api.holder` (``sc.holder("dfh")``): the package attribute
    ``subdivcert.holder`` is always this module once it is imported, so the
    module itself is made callable instead of shadowing one with the other."""

    def __call__(self, scheme, progress=False):
        from .api import holder

        return holder(scheme, progress=progress)


sys.modules[__name__].__class__ = _CallableModule
