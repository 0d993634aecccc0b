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

*The search* (floats; a speed-up, never the proof: :mod:`.search`).  The invariant
polytope algorithm of Guglielmi–Protasov: start from the leading eigenvectors of the
candidate products (several candidates of the same radius: all of them, each
normalised to ``max |v| = 1``, the balancing used here), add ``T_e v / rho``
whenever the float gauge exceeds ``1 + 1e-9``, stop when every image is inside.
Where ``T_1 = J T_0 J`` exactly (a symmetric mask; ``J`` reverses the coordinates)
the vertex set is kept closed under ``J`` and only ``T_0`` images are searched and
proved: the witness of ``(v, 1)`` is the mirror of the witness of ``(J v, 0)``, exactly
(``T_1 v / rho = J (T_0 (J v) / rho)`` and ``||J r||_1 = ||r||_1``); the certificate
still lists every witness, and the checker re-proves each one without the symmetry.
Two modes:

* ``exact``: ``rho`` is the candidate's rational ``mu^(1/|w|)``; the start
  vertices are exact rational eigenvectors and every added vertex is the exact
  image ``T_e v_i / rho``, so a vertex image is a witness with ``c = 1, r = 0``;
  absorbed images get rationalised float coefficients and the residual bound,
  or, when that is too tight, exact coefficients on the float LP's basis.
* ``relaxed``: ``rho`` is a rational a relative ``2e-7`` above the float
  estimate (irrational or complex leading eigenvalue, or ``exact`` did not
  close): vertices are exact images at the search radius rounded to ``2^-60``
  and every witness uses the residual bound.  This proves a bracket, not the exact value.

An image whose exact proof fails becomes a vertex and the search goes on from there
(the vertex basis and ``K`` are fixed after the first pass, so every witness already
proved stays proved).

Budget (deterministic): at most ``max_vertices`` vertices; a vertex of float
sup-norm above ``1e6`` means a product grows faster than ``rho``: "candidate not
dominant".  Either ends the search with ``status = "unknown"`` and the reason.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Optional

import flint
import numpy as np

from ..certificates import FORMAT, fmt_rational, scheme_record
from ..laurent import to_fmpq, to_fraction
from ..schemes import Scheme, SchemeError
from . import lp
from .rationals import nullspace, round_dyadic, tight_below_log
from .search import ACCEPT, GROWTH, Search  # noqa: F401  (re-exported)
from .spectral import float_matrices, leading_eigenvalue, search_words
from .transitions import difference_transitions, word_product

MAX_VERTICES = 4000
# relaxed mode: search at rho_est (1 + RELAX), prove at (1 + RELAX)^2.  1e-9 gives brackets of ~3e-9 for the cost
# of 1e-7 (which gave ~2.9e-7); 1e-10 does not close dfh2n:9 and dfh2n:10 within the vertex budget.
RELAX = 1e-9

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


# ------------------------------------------------------------------ exact vectors (python-flint)
def _col(v) -> "flint.fmpq_mat":
    return flint.fmpq_mat(len(v), 1, [to_fmpq(x) for x in v])


def _fractions(v: "flint.fmpq_mat") -> tuple:
    return tuple(to_fraction(x) for x in v.entries())


def _mirror_col(v: "flint.fmpq_mat") -> "flint.fmpq_mat":
    e = v.entries()
    return flint.fmpq_mat(len(e), 1, e[::-1])


def _round_col(v: "flint.fmpq_mat", bits: int) -> "flint.fmpq_mat":
    """Every entry rounded to the nearest multiple of ``2^-bits`` (exact; any rounding is fine: residuals are checked)."""
    s = flint.fmpz(2) ** bits
    h = flint.fmpq(1, 2)
    return flint.fmpq_mat(v.nrows(), 1, [flint.fmpq((x * s + h).floor(), s) for x in v.entries()])


def is_mirror_symmetric(T) -> bool:
    """``T_1 = J T_0 J`` exactly (``J`` the reversal of coordinates): the symmetry the search uses."""
    if len(T) != 2:
        return False
    A, B = T
    d = A.nrows()
    return all(B[p, q] == A[d - 1 - p, d - 1 - q] for p in range(d) for q in range(d))


def _inv_norm1(VB: list) -> Optional[Fraction]:
    """``||VB^-1||_1`` (max column sum of |inverse|) exactly, for the d x d matrix with columns VB (fmpq columns); None if singular."""
    d = len(VB)
    M = flint.fmpq_mat(d, d, [VB[j][i, 0] for i in range(d) for j in range(d)])
    if M.rank() < d:
        return None
    Inv = M.inv()
    return max(sum((abs(Inv[i, j]) for i in range(d)), flint.fmpq(0)) for j in range(d))


def _witness_value(y, V, cs, K) -> tuple:
    """``(sum |c_j| + K ||r||_1, r)`` exactly, ``r = y - sum c_j V_j`` (``cs``: pairs ``(j, fmpq)``; ``V``: fmpq columns)."""
    r = y
    tot = flint.fmpq(0)
    for j, c in cs:
        tot += abs(c)
        r = r - V[j] * c
    return tot + K * sum((abs(x) for x in r.entries()), flint.fmpq(0)), r


def _prove_witness(y, V, Vf, w, scale, K) -> Optional[list]:
    """Exact coefficients ``[(j, c_j)]`` proving ``y in absconv(V)`` from the float witness ``w`` (:mod:`.search`), or None.

    The float coefficients (times ``scale``, rounded to ``2^-64``) are tried with the residual bound; then up
    to two steps of iterative refinement (the exact residual, solved in floats on the witness's basis: a
    speed-up, re-checked exactly); then the exact solution on that basis (``r = 0``)."""
    if w[0] == "vertex":
        cs = [(w[1], _short(1.0, scale))]
        return cs if _witness_value(y, V, cs, K)[0] <= 1 else None
    basis = list(w[1])
    c = np.array([float(x) for x in w[2]]) * float(scale)
    for _step in range(3):
        cq = [_short(float(x), flint.fmpq(1)) for x in c]
        cs = [(j, x) for j, x in zip(basis, cq) if x != 0]
        val, r = _witness_value(y, V, cs, K)
        if val <= 1:
            return cs
        try:
            c = np.array([float(x) for x in cq]) + np.linalg.solve(Vf[basis].T, np.array([float(x) for x in r.entries()]))
        except np.linalg.LinAlgError:
            break
    ex = _exact_solve(y, V, basis)
    if ex is not None and sum((abs(cq) for _j, cq in ex), flint.fmpq(0)) <= 1:
        return ex
    return None


def round_dyadic_abs(x: Fraction, bits: int) -> Fraction:
    """``x`` rounded to the nearest multiple of ``2^-bits`` (exact; any rounding is fine: the residual is checked)."""
    y = x * (1 << bits)
    return Fraction((2 * y.numerator + y.denominator) // (2 * y.denominator), 1 << bits)


def _short(x: float, scale: "flint.fmpq", bits: int = 64) -> "flint.fmpq":
    """About ``x * scale``, a multiple of ``2^-bits`` rounded towards 0 (a short exact rational; any value is
    fine: the residual is checked exactly)."""
    s = 1 << bits
    return flint.fmpq(int(float(x) * float(scale) * s), s)


def _exact_solve(y, V, basis) -> Optional[list]:
    """Exact ``c`` with ``sum_t c_t V_(basis_t) = y`` on ``d`` independent basis columns (None if singular)."""
    d = y.nrows()
    cols = list(dict.fromkeys(basis))
    if len(cols) != d:
        return None
    A = flint.fmpq_mat(d, d, [V[j][i, 0] for i in range(d) for j in cols])
    if A.rank() < d:
        return None
    sol = A.solve(y)
    return [(j, sol[t, 0]) for t, j in enumerate(cols) if sol[t, 0] != 0]


def _rationalise(v: np.ndarray, bits: int = 40) -> tuple:
    s = 2 ** bits
    return tuple(Fraction(int(round(float(x) * s)), s) for x in v)


# ------------------------------------------------------------------ the search and its proof
def find_polytope(scheme: Scheme, k: Optional[int] = None, max_vertices: int = MAX_VERTICES, max_word: int = 10,
                  rho_hint=None, mode: Optional[str] = None, relax: Optional[float] = None) -> PolytopeResult:
    """Search and prove an invariant polytope of the reduced system (module docstring).

    ``mode`` None tries ``exact`` when the best candidate's radius is rational, then ``relaxed``
    (``relax``: the relative distance of the search radius above the estimate, default :data:`RELAX`).
    Deterministic (fixed order, fixed budgets).  Never raises for a search that fails: the result then has
    ``status = "unknown"`` and the reason ("budget", "candidate not dominant", "complex leading eigenvalue", ...).
    """
    rs = reduced_system(scheme, k)
    if rs.dim == 0:
        return PolytopeResult("unknown", "dimension 0: b_(k-1) is a monomial (sup-norm preserved, JSR = 1); no polytope needed")
    Tf = float_matrices(rs.T)
    cands = search_words(rs.T, max_word, top=6, ties=True)
    if not cands or cands[0][0] <= 0:
        return PolytopeResult("unknown", "nilpotent family (all products have spectral radius 0)")
    r0 = cands[0][0]
    top = [w for r, w in cands if r >= r0 * (1 - 1e-9)]
    mirror = is_mirror_symmetric(rs.T)
    stats = {"dim": rs.dim, "candidates": ["".join(map(str, w)) for w in top], "mirror": mirror}
    # exact candidate radius when rational (|w| = 1) -- exact mode
    exact_rho = None
    lead = leading_eigenvalue(word_product(rs.T, top[0]))
    if len(top[0]) == 1 and lead is not None and lead.rational is not None and lead.rational != 0:
        exact_rho = abs(lead.rational)
    modes = [mode] if mode else (["exact", "relaxed"] if exact_rho is not None else ["relaxed"])
    last = PolytopeResult("unknown", "no mode tried", None, r0, tuple(top), 0, stats)
    for md in modes:
        if md == "exact" and exact_rho is None:
            last = PolytopeResult("unknown", "candidate radius is not rational: exact mode not available", None, r0, tuple(top), 0, stats)
            continue
        res = _run_mode(rs, Tf, top, md, exact_rho, r0, max_vertices, stats, mirror, RELAX if relax is None else relax)
        stats[f"{md}_reason"] = res.reason
        if res.status == "closed":
            return res
        last = res
    return last


def _starts(rs, top, md, exact_rho):
    """Start vectors: (float, exact fmpq column) leading (real) eigenvectors of the candidates, max |v| = 1."""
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
                    out.append((np.array([float(x) for x in v]), _col(v)))
        else:
            Pf = np.array([[float(P[i, j]) for j in range(P.ncols())] for i in range(P.nrows())])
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
                q = _rationalise(v, 60)
                out.append((np.array([float(x) for x in q]), _col(q)))
    return out


class _Exact:
    """The exact side of one mode: exact vertices (fmpq columns) parallel to the float search, and the witnesses."""

    def __init__(self, rs, md, rho, rho_s):
        self.T = rs.T
        self.md = md
        self.rho_inv = 1 / to_fmpq(rho)
        self.rho_s_inv = 1 / to_fmpq(Fraction(rho_s))
        self.V: list = []

    def extend(self, search, starts) -> None:
        """Exact vertices for the float vertices not yet seen (parents come first: breadth-first order)."""
        for j in range(len(self.V), search.m):
            par = search.parents[j]
            if par[0] == "start":
                v = starts[par[1]][1]
            elif par[0] == "mirror":
                v = _mirror_col(self.V[par[1]])
            elif self.md == "exact":
                i, e = par
                v = self.T[e] * self.V[i] * self.rho_inv
            else:  # the image at the search radius, rounded to 2^-60: short rationals, residual ~1e-18
                i, e = par
                v = _round_col(self.T[e] * self.V[i] * self.rho_s_inv, 60)
            self.V.append(v)

    def image(self, i: int, e: int):
        return self.T[e] * self.V[i] * self.rho_inv


def _run_mode(rs, Tf, top, md, exact_rho, r0, max_vertices, stats, mirror, relax) -> PolytopeResult:
    d = rs.dim
    if md == "exact":
        rho_s = float(exact_rho)
        rho = exact_rho
    else:
        rho_s = r0 * (1 + relax)
        rho = round_dyadic(Fraction(rho_s * (1 + relax)), up=True, bits=40)
    starts = _starts(rs, top, md, exact_rho)
    S = Search(Tf, rho_s, max_vertices, mirror)
    for s, (vf, _vx) in enumerate(starts):
        S.add_start(vf, s)
    X = _Exact(rs, md, rho, rho_s)
    scale = flint.fmpq(1) if md == "exact" else to_fmpq(Fraction(rho_s) / rho)  # images at the proved rho vs the search rho
    letters = S.letters
    proved: dict = {}
    K = None
    basis: list = []
    for _round in range(12):  # an exact proof that fails makes that image a vertex; the search goes on from there
        reason = S.run()
        stats[f"{md}_vertices"] = S.m
        stats[f"{md}_search"] = dict(S.stats)
        if reason is not None:
            return PolytopeResult("unknown", reason, None, r0, tuple(top), S.m, stats)
        X.extend(S, starts)
        if K is None:
            if np.linalg.matrix_rank(S.V) < d:
                return PolytopeResult("unknown", "the vertices do not span R^d (a common invariant subspace: not reduced)",
                                      None, r0, tuple(top), S.m, stats)
            basis = lp.independent_rows(S.original())
            K = _inv_norm1([X.V[j] for j in basis]) if len(basis) == d else None
            if K is None:
                return PolytopeResult("unknown", "no invertible vertex basis", None, r0, tuple(top), S.m, stats)
        bad = []
        Vf = S.original()
        for i in range(S.m):
            for e in letters:
                if (i, e) in proved:
                    continue
                cs = _prove_witness(X.image(i, e), X.V, Vf, S.wit[(i, e)], scale, K)
                if cs is not None:
                    proved[(i, e)] = cs
                    continue
                bad.append((i, e))
        stats[f"{md}_forced"] = stats.get(f"{md}_forced", 0) + len(bad)
        if not bad:
            witnesses = []
            for i in range(S.m):
                for e in range(len(rs.T)):
                    if (i, e) in proved:
                        cs = proved[(i, e)]
                    else:  # mirror mode, e = 1: T_1 v_i = J T_0 (J v_i)
                        cs = [(S.mirror_of[j], c) for j, c in proved[(S.mirror_of[i], 0)]]
                    witnesses.append((i, e, tuple((j, to_fraction(c)) for j, c in cs)))
            cert = PolytopeCertificate(rs.scheme, rs.k, rho, md, tuple(_fractions(v) for v in X.V), tuple(basis),
                                       tuple(witnesses), tuple(top))
            stats[f"{md}_witnesses"] = len(witnesses)
            return PolytopeResult("closed", "ok", cert, r0, tuple(top), S.m, stats)
        for i, e in bad:
            S.force(i, e)
            if S.reason is not None:
                return PolytopeResult("unknown", S.reason, None, r0, tuple(top), S.m, stats)
    return PolytopeResult("unknown", "budget (exact re-proof rounds)", None, r0, tuple(top), S.m, stats)


def verify(cert: PolytopeCertificate) -> bool:
    """Re-prove a certificate in the fast path (same arithmetic as the checker, from the mask)."""
    rs = reduced_system(cert.scheme, cert.k)
    V = [_col(v) for v in cert.vertices]
    if len(cert.basis) != rs.dim:
        return False
    K = _inv_norm1([V[j] for j in cert.basis])
    if K is None:
        return False
    rinv = 1 / to_fmpq(cert.rho)
    seen = set()
    for i, e, cs in cert.witnesses:
        seen.add((i, e))
        y = rs.T[e] * V[i] * rinv
        if _witness_value(y, V, [(j, to_fmpq(c)) for j, c in cs], K)[0] > 1:
            return False
    return seen == {(i, e) for i in range(len(V)) for e in range(len(rs.T))}
