"""The polytope side: an invariant polytope of the transition matrices, found in floats and proved in rationals.

*The theorem* (Guglielmi–Protasov 2013, *Exact computation of joint spectral
characteristics of linear operators*, Found. Comput. Math. 13:37–97, Thm 3.3 and
§3; Jungers 2009, *The joint spectral radius*, Prop. 1.4 on extremal norms).  Let
``V = {v_1, ..., v_m}`` span ``R^d`` and ``P = absconv(V)``.  If for every letter
``e`` and vertex ``v_i``

    ``T_e v_i / rho = sum_j c_j v_j + r``  with  ``sum_j |c_j| + K ||r||_1 <= 1``,
    ``K = ||V_B^-1||_1`` for ``d`` linearly independent vertices ``V_B``,

then ``T_e v_i / rho in P`` (``r = V_B mu`` with ``||mu||_1 <= K ||r||_1``, so the
right side is an absolutely convex combination of vertices), the gauge of ``P`` is
a norm with ``||T_e|| <= rho``, and ``JSR{T_e} <= rho``.  With ``r = 0`` this is the
witness ``T_e v = rho sum c_k (+-v_k)``, ``sum |c_k| <= 1`` of issue 10: no LP is
needed to check it.

*What it gives* (:mod:`.holder`): on the reduced system ``T_e(b_(k-1))``,
``JSR <= rho`` implies ``alpha >= min(k, k - 1 - log2 rho)``.  Where ``rho`` equals
the spectral radius of a candidate product, ``rho = |mu(T_w)|^(1/|w|)``, the bound
meets the spectral upper bound and the exponent is exact.

*The search* (floats; a speed-up, never the proof).  The invariant polytope
algorithm of Guglielmi–Protasov: start from the leading eigenvectors of the
candidate products (several candidates of the same radius: all of them, each
normalised to ``max |v| = 1``, the balancing used here), add ``T_e v / rho``
whenever the float gauge exceeds ``1 + 1e-9``, stop when every image is inside.
Two modes:

* ``exact``: ``rho`` is the candidate's rational ``mu^(1/|w|)``; the start
  vertices are exact rational eigenvectors and every added vertex is the exact
  image ``T_e v_i / rho``, so a vertex image is a witness with ``c = 1, r = 0``;
  absorbed images get rationalised float coefficients and the residual bound,
  or, when that is too tight, exact coefficients from the float LP's basis.
* ``relaxed``: ``rho`` is a rational a relative ``2e-7`` above the float
  estimate (irrational or complex leading eigenvalue, or ``exact`` did not
  close): vertices are rounded floats and every witness uses the residual bound.
  This proves a bracket, not the exact value.

Budget (deterministic): at most ``max_vertices`` vertices; a vertex of float
sup-norm above ``1e6`` means a product grows faster than ``rho``: "candidate not
dominant".  Either ends the search with ``status = "unknown"`` and the reason.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Optional

import flint
import numpy as np

from ..certificates import FORMAT, fmt_decimal, fmt_rational, scheme_record
from ..laurent import to_fmpq, to_fraction
from ..schemes import Scheme, SchemeError
from . import lp
from .rationals import mat_rows, nullspace, round_dyadic, tight_below_log
from .spectral import float_matrices, leading_eigenvalue, search_words
from .transitions import difference_transitions, word_product

MAX_VERTICES = 1500
ACCEPT = 1e-9  # float gauge <= 1 + ACCEPT counts as inside (re-proved exactly)
RELAX = 1e-7  # relaxed mode: search at rho_est (1 + RELAX), prove at (1 + RELAX)^2
GROWTH = 1e6  # a vertex this large: a product grows faster than rho

THEOREM_POLYTOPE = ("Guglielmi-Protasov 2013 Thm 3.3 / Jungers 2009 Prop 1.4: V spans R^d and T_e v_i/rho = sum c_j v_j + r with "
                    "sum|c_j| + ||V_B^-1||_1 ||r||_1 <= 1 for every e, i (V_B: d independent vertices) imply that the gauge of "
                    "absconv(V) is a norm with ||T_e|| <= rho, so JSR{T_e} <= rho")
THEOREM_WINDOWS = ("Daubechies-Lagarias 1992 §2: every level-l window of d^l = S_b^l d^0 is T_w (|w| = l) of a level-0 window, "
                   "so sup|d^l| <= C (JSR + eps)^l for every eps > 0 (d >= 1; for d = 0, b = z^j and sup|d^l| = sup|d^0|)")
THEOREM_REDUCED = ("block triangular reduction (Jungers 2009 Prop 1.5): Delta^m T_e(b_gamma) = 2^-m T_e(b_(k-1)) Delta^m, m = k-1-gamma, "
                   "and T_e(b_gamma) is triangular on ker Delta^m with diagonal 1/2..2^-m, so JSR(b_gamma) = max(1/2, 2^-m JSR(b_(k-1)))")
THEOREM_LOWER = ("Rioul 1992 (the sup-norm criterion) / Dyn-Levin 2002 §4: if JSR_gamma := JSR{T_e(b_gamma)} < 1 then S is C^gamma and "
                 "alpha >= gamma + min(1, -log2 JSR_gamma)")


@dataclass(frozen=True)
class ReducedSystem:
    """``T_e(b_(k-1))``, ``e = 0, 1`` for the factor order ``k`` (:mod:`.transitions`, "the reduced system")."""

    scheme: Scheme
    k: int
    T: tuple  # fmpq_mat

    @property
    def dim(self) -> int:
        return self.T[0].nrows()


def reduced_system(scheme: Scheme, k: Optional[int] = None) -> ReducedSystem:
    """The reduced system of ``scheme`` (``k`` defaults to the factor order; ``1 <= k <= factor order``)."""
    kmax = scheme.factor_order()
    k = kmax if k is None else k
    if not 1 <= k <= kmax:
        raise SchemeError(f"difference order k = {k} outside 1..{kmax} (the factor order of {scheme.name})")
    return ReducedSystem(scheme, k, difference_transitions(scheme.difference(k - 1), 1))


@dataclass(frozen=True)
class PolytopeCertificate:
    """A checked invariant polytope: ``JSR{T_e(b_(k-1))} <= rho`` (module docstring)."""

    scheme: Scheme
    k: int
    rho: Fraction
    mode: str  # "exact" | "relaxed"
    vertices: tuple  # tuple of tuples of Fractions
    basis: tuple  # indices of d independent vertices
    witnesses: tuple  # ((i, e, ((j, c_j), ...)), ...)
    candidates: tuple  # the candidate words (their leading eigenvectors start the search)

    @property
    def dim(self) -> int:
        return len(self.vertices[0]) if self.vertices else 0

    def __len__(self) -> int:
        """The number of vertices."""
        return len(self.vertices)

    def lower(self) -> tuple[Fraction, int, bool]:
        """``(value, gamma, capped)``: certified ``alpha >= value`` (``value = min(k, k-1-log2 rho)`` rounded down)
        with ``C^gamma`` from ``JSR_gamma < 1``; ``capped`` when the bound is an integer reached exactly."""
        return lower_from_rho(self.k, self.rho)

    def record(self) -> dict:
        value, gamma, _ = self.lower()
        return {
            "format": FORMAT, "kind": "polytope",
            "claim": f"{self.scheme.name}: JSR of T_e(b_{self.k - 1}) <= {self.rho}, hence C^{gamma} and alpha >= {value} "
                     f"(alpha >= min({self.k}, {self.k - 1} - log2({self.rho})))",
            "hypotheses": [THEOREM_POLYTOPE, THEOREM_WINDOWS, THEOREM_REDUCED, THEOREM_LOWER],
            "scheme": scheme_record(self.scheme), "k": self.k, "rho": fmt_rational(self.rho), "mode": self.mode,
            "gamma": gamma, "lower": fmt_rational(value),
            "candidates": ["".join(map(str, w)) for w in self.candidates],
            "vertices": [[fmt_rational(x) for x in v] for v in self.vertices],
            "basis": list(self.basis),
            "witnesses": [{"v": i, "e": e, "c": [[j, fmt_rational(c)] for j, c in cs]} for i, e, cs in self.witnesses],
        }


def lower_from_rho(k: int, rho: Fraction) -> tuple[Fraction, int, bool]:
    """``(value, gamma, capped)`` of the bound ``alpha >= min(k, k-1-log2 rho)`` (module docstring of :mod:`.holder`).

    ``gamma`` is the largest level with ``JSR_gamma <= max(1/2, 2^(gamma+1-k) rho) < 1``.  Exact integer
    arithmetic; ``value`` is a rational ``<=`` the real bound within about 1e-9 (:func:`.rationals.tight_below_log`)."""
    if rho <= 0:
        raise ValueError("rho must be positive")
    if rho < 1:  # gamma = k-1 directly
        gamma = k - 1
        if rho <= Fraction(1, 2):
            return Fraction(k), gamma, True
        return gamma + min(Fraction(1), tight_below_log(rho, 1)), gamma, False
    # smallest m >= 1 with 2^-m rho < 1
    m = 1
    while Fraction(rho, 2 ** m) >= 1:
        m += 1
    gamma = k - 1 - m
    if gamma < 0:
        raise ValueError(f"rho = {rho} too large: no level gamma >= 0 with JSR_gamma < 1")
    sigma = Fraction(rho, 2 ** m)
    if sigma <= Fraction(1, 2):
        return Fraction(gamma + 1), gamma, True
    return gamma + min(Fraction(1), tight_below_log(sigma, 1)), gamma, False


@dataclass
class PolytopeResult:
    status: str  # "closed" | "unknown"
    reason: str
    certificate: Optional[PolytopeCertificate] = None
    rho_estimate: float = 0.0
    candidates: tuple = ()
    vertices_float: int = 0
    stats: dict = field(default_factory=dict)


# ------------------------------------------------------------------ float search
def _search(Tf, rho: float, starts: list, max_vertices: int, forced: dict):
    """Float GP search.  Returns (V, parents, wit, reason): V float vertices, parents[j] = (i, e) or ("start", s),
    wit[(i, e)] = (kind, data) with kind "vertex" (data j) or "lp" (c, basis)."""
    V, parents, wit = [], [], {}
    for s, v in enumerate(starts):
        if V:
            g = lp.gauge(np.array(V).T, v)
            if g is not None and g[0] <= 1 + ACCEPT:
                continue
        V.append(v)
        parents.append(("start", s))
    i = 0
    Vn = []  # unit vectors of the vertices (for the column pre-selection)
    start = None  # d independent vertices: a feasible start basis for every LP (no phase 1)
    while i < len(V):
        if start is None and len(V) >= len(V[0]):
            b = _choose_basis(np.array(V).T)
            start = b if len(b) == len(V[0]) else None
        x = V[i]
        while len(Vn) < len(V):
            v = V[len(Vn)]
            Vn.append(v / max(np.linalg.norm(v), 1e-300))
        for e, Tm in enumerate(Tf):
            y = Tm @ x / rho
            if (i, e) in forced:
                g = None
            else:
                g = _gauge_subset(V, Vn, y, start)
            if g is None or g[0] > 1 + ACCEPT:
                if float(np.abs(y).max()) > GROWTH:
                    return V, parents, wit, "candidate not dominant"
                V.append(y)
                parents.append((i, e))
                wit[(i, e)] = ("vertex", len(V) - 1)
                if len(V) > max_vertices:
                    return V, parents, wit, "budget"
            else:
                wit[(i, e)] = ("lp", g[1], g[2])
        i += 1
    return V, parents, wit, None


def _gauge_subset(V, Vn, y, start=None):
    """Float gauge of ``y`` over all vertices, phase 1 skipped with the ``start`` basis (a speed-up only).
    (A pre-selection of aligned columns was tried and dropped: about half of the images are new vertices,
    for which the full LP is needed anyway.)"""
    return lp.gauge(np.array(V).T, y, start=start)


def _choose_basis(Vf: np.ndarray) -> list[int]:
    """d column indices of ``Vf`` (d x m) that are well conditioned (greedy pivoted Gram-Schmidt, floats)."""
    d, m = Vf.shape
    R = Vf.copy()
    chosen = []
    for _ in range(d):
        norms_ = np.linalg.norm(R, axis=0)
        norms_[chosen] = -1
        j = int(np.argmax(norms_))
        if norms_[j] <= 1e-12:
            break
        chosen.append(j)
        q = R[:, j] / norms_[j]
        R = R - np.outer(q, q @ R)
    return chosen


def _inv_norm1(VB: list[list[Fraction]]) -> Optional[Fraction]:
    """``||VB^-1||_1`` (max column sum of |inverse|) exactly, for the d x d matrix with columns VB; None if singular."""
    d = len(VB)
    M = flint.fmpq_mat(d, d, [to_fmpq(VB[j][i]) for i in range(d) for j in range(d)])
    if M.rank() < d:
        return None
    Inv = mat_rows(M.inv())
    return max(sum(abs(Inv[i][j]) for i in range(d)) for j in range(d))


def _apply(T, v, rho) -> list[Fraction]:
    """``T v / rho`` exactly (python-flint arithmetic, Fractions out)."""
    n = len(v)
    Tm = T if isinstance(T, flint.fmpq_mat) else flint.fmpq_mat(n, n, [to_fmpq(x) for row in T for x in row])
    y = Tm * flint.fmpq_mat(n, 1, [to_fmpq(x) for x in v])
    r = to_fmpq(rho)
    return [to_fraction(y[i, 0] / r) for i in range(n)]


def _check_witness(y, V, cs, K) -> bool:
    """``sum |c_j| + K ||y - sum c_j V_j||_1 <= 1`` exactly (python-flint fmpq arithmetic)."""
    r = [to_fmpq(x) for x in y]
    tot = flint.fmpq(0)
    for j, c in cs:
        cq = to_fmpq(c)
        tot += abs(cq)
        vj = V[j]
        for t in range(len(r)):
            if vj[t]:
                r[t] -= cq * to_fmpq(vj[t])
    res = flint.fmpq(0)
    for x in r:
        res += abs(x)
    return tot + to_fmpq(K) * res <= 1


def _exact_solve(y, V, basis) -> Optional[list]:
    """Exact ``c`` on the float LP's basis columns with ``sum_j c_j V_j = y`` (None if singular or inconsistent)."""
    cols = sorted(set(j for j in basis if j >= 0))
    if not cols:
        return None
    d = len(y)
    A = flint.fmpq_mat(d, len(cols), [to_fmpq(V[j][i]) for i in range(d) for j in cols])
    aug = flint.fmpq_mat(d, len(cols) + 1, [to_fmpq(V[j][i]) if jj < len(cols) else to_fmpq(y[i])
                                            for i in range(d) for jj, j in enumerate(cols + [None])])
    if A.rank() != aug.rank() or A.rank() < len(cols):
        return None
    # least-squares free: solve the normal equations exactly (consistent system, full column rank)
    At = A.transpose()
    sol = (At * A).solve(At * flint.fmpq_mat(d, 1, [to_fmpq(x) for x in y]))
    return [(j, to_fraction(sol[t, 0])) for t, j in enumerate(cols) if sol[t, 0] != 0]


def round_dyadic_abs(x: Fraction, bits: int) -> Fraction:
    """``x`` rounded to the nearest multiple of ``2^-bits`` (exact; any rounding is fine: the residual is checked)."""
    y = x * (1 << bits)
    return Fraction((2 * y.numerator + y.denominator) // (2 * y.denominator), 1 << bits)


def _rationalise(v: np.ndarray, bits: int = 40) -> tuple:
    s = 2 ** bits
    return tuple(Fraction(int(round(float(x) * s)), s) for x in v)


def find_polytope(scheme: Scheme, k: Optional[int] = None, max_vertices: int = MAX_VERTICES, max_word: int = 10,
                  rho_hint=None, mode: Optional[str] = None) -> PolytopeResult:
    """Search and prove an invariant polytope of the reduced system (module docstring).

    ``mode`` None tries ``exact`` when the best candidate's radius is rational, then ``relaxed``.
    Deterministic (fixed order, fixed budgets).  Never raises for a search that fails: the result then has
    ``status = "unknown"`` and the reason ("budget", "candidate not dominant", "complex leading eigenvalue", ...).
    """
    rs = reduced_system(scheme, k)
    if rs.dim == 0:
        return PolytopeResult("unknown", "dimension 0: b_(k-1) is a monomial (sup-norm preserved, JSR = 1); no polytope needed")
    Tq = [mat_rows(M) for M in rs.T]
    Tf = float_matrices(rs.T)
    cands = search_words(rs.T, max_word, top=6, ties=True)
    if not cands or cands[0][0] <= 0:
        return PolytopeResult("unknown", "nilpotent family (all products have spectral radius 0)")
    r0 = cands[0][0]
    top = [w for r, w in cands if r >= r0 * (1 - 1e-9)]
    stats = {"dim": rs.dim, "candidates": ["".join(map(str, w)) for w in top]}
    # exact candidate radius when rational (|w| = 1) -- exact mode
    exact_rho = None
    lead = leading_eigenvalue(word_product(rs.T, top[0]))
    if len(top[0]) == 1 and lead is not None and lead.rational is not None and lead.rational > 0:
        exact_rho = lead.rational
    elif len(top[0]) == 1 and lead is not None and lead.rational is not None and lead.rational < 0:
        exact_rho = -lead.rational
    modes = [mode] if mode else (["exact", "relaxed"] if exact_rho is not None else ["relaxed"])
    last = PolytopeResult("unknown", "no mode tried", None, r0, tuple(top), 0, stats)
    for md in modes:
        if md == "exact" and exact_rho is None:
            last = PolytopeResult("unknown", "candidate radius is not rational: exact mode not available", None, r0, tuple(top), 0, stats)
            continue
        res = _run_mode(rs, Tq, Tf, top, md, exact_rho, r0, max_vertices, stats)
        stats[f"{md}_reason"] = res.reason
        if res.status == "closed":
            return res
        last = res
    return last


def _starts(rs, top, md, exact_rho):
    """Start vectors: (float, exact-or-None) leading (real) eigenvectors of the candidates, max |v| = 1."""
    out = []
    for w in top:
        P = word_product(rs.T, w)
        if md == "exact":
            lam = exact_rho ** len(w)
            n = rs.dim
            for sgn in (1, -1):
                E = P - flint.fmpq_mat(n, n, [to_fmpq(sgn * lam if i == j else 0) for i in range(n) for j in range(n)])
                for v in nullspace(E):
                    mx = max(abs(x) for x in v)
                    v = [x / mx for x in v]
                    if next(x for x in v if x != 0) < 0:
                        v = [-x for x in v]
                    out.append((np.array([float(x) for x in v]), tuple(v)))
        else:
            Pf = np.array([[float(to_fraction(P[i, j])) for j in range(P.ncols())] for i in range(P.nrows())])
            ev, vec = np.linalg.eig(Pf)
            i = int(np.argmax(abs(ev)))
            vs = [vec[:, i].real, vec[:, i].imag] if abs(ev[i].imag) > 1e-12 else [vec[:, i].real]
            for v in vs:
                if np.abs(v).max() < 1e-12:
                    continue
                v = v / np.abs(v).max()
                j = int(np.argmax(np.abs(v) > 1e-12))
                if v[j] < 0:
                    v = -v
                out.append((v, None))
    return out


def _run_mode(rs, Tq, Tf, top, md, exact_rho, r0, max_vertices, stats) -> PolytopeResult:
    d = rs.dim
    if md == "exact":
        rho_s = float(exact_rho)
        rho = exact_rho
    else:
        rho_s = r0 * (1 + RELAX)
        rho = round_dyadic(Fraction(rho_s * (1 + RELAX)), up=True, bits=40)
    starts = _starts(rs, top, md, exact_rho)
    forced: dict = {}
    for _round in range(8):  # exact re-proof may force vertices; re-run the float search with them
        V, parents, wit, reason = _search(Tf, rho_s, [s[0] for s in starts], max_vertices, forced)
        stats[f"{md}_vertices"] = len(V)
        if reason is not None:
            return PolytopeResult("unknown", reason, None, r0, tuple(top), len(V), stats)
        Vf = np.array(V).T
        if np.linalg.matrix_rank(Vf) < d:
            return PolytopeResult("unknown", "the vertices do not span R^d (a common invariant subspace: not reduced)", None, r0, tuple(top), len(V), stats)
        # exact vertices: the exact image of the parent (exact mode), or that image at the search radius
        # rounded to 2^-60 (relaxed mode: short rationals, residual ~1e-18)
        Vq: list = []
        start_exact = {s: ex for s, (_f, ex) in enumerate(starts)}
        rho_sq = Fraction(rho_s)
        for j, par in enumerate(parents):
            if par[0] == "start":
                Vq.append(start_exact[par[1]] if md == "exact" else _rationalise(V[j], 60))
            elif md == "exact":
                i, e = par
                Vq.append(tuple(_apply(Tq[e], Vq[i], rho)))
            else:
                i, e = par
                Vq.append(tuple(round_dyadic_abs(x, 60) for x in _apply(Tq[e], Vq[i], rho_sq)))
        basis = _choose_basis(Vf)
        K = _inv_norm1([Vq[j] for j in basis]) if len(basis) == d else None
        if K is None:
            return PolytopeResult("unknown", "no invertible vertex basis", None, r0, tuple(top), len(V), stats)
        scale = Fraction(1) if md == "exact" else Fraction(rho_s) / rho  # images at the proved rho vs the search rho
        witnesses, bad = [], []
        for i in range(len(Vq)):
            for e in range(len(Tq)):
                y = _apply(Tq[e], Vq[i], rho)
                kind, *data = wit[(i, e)]
                if kind == "vertex":
                    cs = [(data[0], scale)]
                else:
                    c, lpb = data
                    cs = [(j, Fraction(float(c[j])) * scale) for j in range(len(c)) if c[j] != 0]
                if _check_witness(y, Vq, cs, K):
                    witnesses.append((i, e, tuple(cs)))
                    continue
                if kind == "lp":
                    ex = _exact_solve(y, Vq, lpb)
                    if ex is not None:
                        if _check_witness(y, Vq, ex, Fraction(0)):  # exact coefficients, r = 0
                            witnesses.append((i, e, tuple(ex)))
                            continue
                        short = [(j, round_dyadic_abs(x, 60)) for j, x in ex]  # shorter rationals, residual bound
                        if _check_witness(y, Vq, short, K):
                            witnesses.append((i, e, tuple(short)))
                            continue
                bad.append((i, e))
        if not bad:
            cert = PolytopeCertificate(rs.scheme, rs.k, rho, md, tuple(tuple(v) for v in Vq), tuple(basis), tuple(witnesses), tuple(top))
            stats[f"{md}_witnesses"] = len(witnesses)
            return PolytopeResult("closed", "ok", cert, r0, tuple(top), len(V), stats)
        for b in bad:  # make those images vertices and search again (deterministic)
            forced[b] = True
    return PolytopeResult("unknown", "budget (exact re-proof rounds)", None, r0, tuple(top), len(V), stats)


def verify(cert: PolytopeCertificate) -> bool:
    """Re-prove a certificate in the fast path (same arithmetic as the checker, from the mask)."""
    rs = reduced_system(cert.scheme, cert.k)
    Tq = [mat_rows(M) for M in rs.T]
    V = [list(v) for v in cert.vertices]
    K = _inv_norm1([V[j] for j in cert.basis])
    if K is None or len(cert.basis) != rs.dim:
        return False
    seen = set()
    for i, e, cs in cert.witnesses:
        seen.add((i, e))
        if not _check_witness(_apply(Tq[e], V[i], cert.rho), V, cs, K):
            return False
    return seen == {(i, e) for i in range(len(V)) for e in range(len(Tq))}
