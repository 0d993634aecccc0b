"""Certified lower and upper bounds of the Hölder exponent, and the theorems they rest on.

The quantity: ``alpha(S) = sup { s : phi in C^s }`` for the basic limit function
``phi = S^inf delta`` (every limit ``sum_j f_j phi(. - j)`` is at least as regular,
and ``phi`` is one of them).  ``phi in C^s`` with ``s = r + beta``, ``r`` integer,
``0 < beta <= 1``, means ``phi in C^r`` and ``phi^(r)`` is beta-Hölder.
``b_gamma = 2^gamma a / (1+z)^(gamma+1)``, ``N_l`` the class-sum norm, ``k`` the
factor order (``(1+z)^k | a``), ``T_e(b)`` the transition matrices (:mod:`.transitions`).

Lower bounds (the polytope's when it closes, else the norms': :func:`holder_bounds`):

* *Norms* (Rioul 1992, *Simple regularity criteria for subdivision schemes*, SIAM
  J. Math. Anal. 23:1544–1576, the sup-norm criterion; Dyn–Levin 2002, *Subdivision
  schemes in geometric modelling*, Acta Numerica 11, §4 and Cor. 4.11; Dyn 1992,
  Thm 3.4).  If ``N_l(b_gamma) < 1`` then ``S`` is ``C^gamma`` and
  ``alpha >= gamma + min(1, -log2(N_l(b_gamma)) / l)``: the scaled differences
  ``d^j = 2^(gamma j) Delta^(gamma+1) f^j`` obey ``d^(j+1) = S_(b_gamma) d^j``, so
  ``|d^j| <= C rho^j`` with ``rho = N_l^(1/l)``; the telescoping argument gives
  ``phi^(gamma)`` Hölder of order ``-log2 rho`` if that is ``< 1`` (log-Lipschitz at 1,
  Lipschitz above; in the sup sense of ``alpha`` all give the displayed bound).
  ``N_l`` is exact for short products, else a certified float enclosure
  (:func:`subdivcert.norms.norm_enclosure`); ``lower = gamma + p/DENOM`` with
  ``2^(p l) N^DENOM <= 1`` checked in integers.
* *Invariant polytope* (:mod:`.polytope`).  ``JSR{T_e(b_(k-1))} <= rho`` (an exact
  certificate) gives ``JSR_gamma = max(1/2, 2^(gamma+1-k) rho)`` on level ``gamma < k-1``
  (block triangular reduction) and the same telescoping argument with ``JSR + eps``
  for every ``eps > 0``: ``alpha >= min(k, k - 1 - log2 rho)``.  When the bound is an
  integer ``gamma + 1`` reached with ``JSR_gamma = 1/2`` exactly, it is a supremum:
  ``phi in C^(gamma+1-eps)`` for every ``eps > 0`` is proved, ``C^(gamma+1)`` is not.

Upper bound: :mod:`.spectral` (an eigenvalue of a product ``T_w(b_gamma)`` on the
window of ``[0, 2]``, under the exactly checked injectivity hypothesis).

Exact values.  The exponent is exact when the two real numbers behind ``lower``
and ``upper`` are provably equal: both ``gamma + 1`` (boundary case: B-splines,
DD 4-point), or ``rho^|w| == 2^((k-1-gamma)|w|) |lambda|`` exactly with rational
``rho`` (an exact-mode polytope at the candidate's radius: DFH eq. (1), DD 6-point,
the D4 stand-in), or ``N_l^|w| == |lambda|^l`` exactly (norms).  The closed form
is ``gamma - log2|lambda|/|w|``.  Where the leading eigenvalue is irrational the
polytope is proved at a rational ``rho`` a relative ``2e-7`` above it
(``relaxed``): a bracket, both ends certified, and ``exact`` stays ``None``.

Where a hypothesis fails or is undecided a bound is ``None`` ("unknown"), never a
guess; :attr:`HolderResult.polytope_reason` says why the polytope did not close.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Optional

import numpy as np

from .. import norms
from ..certificates import fmt_decimal, fmt_rational
from ..schemes import Scheme, SchemeError
from .polytope import THEOREM_LOWER as THEOREM_POLYTOPE_LOWER, PolytopeCertificate, find_polytope, reduced_system
from .rationals import rational_below_log_ratio, round_dyadic
from .rioul import THEOREM_RIOUL, rioul_lower
from .spectral import UpperBound, search_words, upper_bound

THEOREM_LOWER = ("Rioul 1992 / Dyn-Levin 2002 §4 (Cor. 4.11): N_l(b_gamma) < 1 implies C^gamma and "
                 "alpha >= gamma + min(1, -log2(N_l(b_gamma))/l)")
THEOREM_POLYTOPE = ("invariant polytope of the reduced system T_e(b_(k-1)) (Guglielmi-Protasov 2013): JSR <= rho, hence "
                    "JSR_gamma <= max(1/2, 2^(gamma+1-k) rho) and " + THEOREM_POLYTOPE_LOWER.split(": ", 1)[1]
                    + "; so alpha >= min(k, k-1-log2 rho)")


@dataclass(frozen=True)
class LowerBound:
    value: Fraction  # certified: alpha >= value
    gamma: int
    ell: int
    norm_bound: Fraction  # norms: proved N_ell(b_gamma) <= norm_bound < 1; polytope: JSR{T_e(b_gamma)} <= norm_bound (ell = 1)
    norm_exact: Optional[Fraction]  # the exact norm when computed
    capped: bool  # the bound is the integer gamma + 1 (a supremum: C^(gamma+1-eps) for every eps)
    method: str = "norm"  # "norm" | "polytope"
    polytope: Optional[PolytopeCertificate] = None

    def record(self) -> dict:
        d = {"value": fmt_rational(self.value), "value_decimal": fmt_decimal(self.value, 9, "down"), "gamma": self.gamma,
             "ell": self.ell, "norm_bound": fmt_rational(self.norm_bound),
             "norm_exact": None if self.norm_exact is None else fmt_rational(self.norm_exact), "capped": self.capped,
             "method": self.method, "theorem": {"norm": THEOREM_LOWER, "rioul": THEOREM_RIOUL}.get(self.method, THEOREM_POLYTOPE)}
        if self.polytope is not None:
            c = self.polytope
            d.update({"k": c.k, "rho": fmt_rational(c.rho), "mode": c.mode, "vertices": len(c.vertices), "dim": c.dim,
                      "candidates": ["".join(map(str, w)) for w in c.candidates]})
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
    return round_dyadic(norms.norm_enclosure(b, ell).hi, up=True, bits=64), None  # a short rational >= the proved bound


def lower_bound(scheme: Scheme, ell_max: int = 16, gammas=None, search_ell: int = 8) -> Optional[LowerBound]:
    """Best certified norm lower bound over ``gamma`` (all admissible, or ``gammas``) and ``l <= ell_max``.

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
        for _, ell in sorted(scores, key=lambda t: (-round(t[0], 9), t[1]))[:2]:  # estimates can tie within rounding
            nb, nex = _certified_norm(b, ell)
            if not nb < 1:
                continue
            beta = rational_below_log_ratio(nb, ell) if nb > 0 else Fraction(1)
            capped = beta >= 1
            val = g + min(Fraction(1), beta)
            if best is None or val > best.value:
                best = LowerBound(val, g, ell, nb, nex, capped)
    return best


def polytope_lower(scheme: Scheme, **kw) -> tuple[Optional[LowerBound], object]:
    """The polytope lower bound (or None) and the :class:`.polytope.PolytopeResult` (its status and reason)."""
    res = find_polytope(scheme, **kw)
    if res.status != "closed":
        return None, res
    c = res.certificate
    value, gamma, capped = c.lower()
    m = c.k - 1 - gamma
    J = max(Fraction(1, 2), c.rho / 2 ** m) if m >= 1 else c.rho  # the level-gamma JSR bound (block triangular)
    return LowerBound(value, gamma, 1, J, None, capped, "polytope", c), res


# ------------------------------------------------------------------ result
@dataclass(frozen=True)
class HolderResult:
    scheme: Scheme
    lower: Optional[LowerBound]
    upper: Optional[UpperBound]
    upper_reason: str
    exact: Optional[str]
    polytope_status: str = "not tried"
    polytope_reason: str = ""
    statements: tuple = ()  # what is proved on each side, in words
    norm_lower: Optional[LowerBound] = None
    rioul_lower: Optional[LowerBound] = None  # Rioul's estimate (:mod:`.rioul`), computed beside the norm bound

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
            "polytope": {"status": self.polytope_status, "reason": self.polytope_reason},
            "statements": list(self.statements),
            "definition": "alpha = sup{s : phi in C^s}",
        }


def _exact_form(lb: LowerBound, ub: UpperBound) -> Optional[str]:
    """A closed form when the real numbers behind ``lb`` and ``ub`` are provably equal (exact arithmetic), else None."""
    if ub.boundary:
        if lb.capped and lb.value == ub.value:
            return str(ub.value)
        if lb.method == "norm" and lb.norm_exact is not None and lb.gamma + 1 == ub.value and lb.norm_exact <= Fraction(1, 2 ** lb.ell):
            return str(ub.value)
        return None
    if ub.lam_exact is None:
        return None
    m = len(ub.word)
    lam = abs(ub.lam_exact)
    if lb.method == "polytope" and not lb.capped:
        c = lb.polytope
        if c.rho ** m == Fraction(2) ** ((c.k - 1 - ub.gamma) * m) * lam:
            return ub.closed_form
    if lb.method == "norm" and lb.norm_exact is not None and lb.gamma == ub.gamma and not lb.capped:
        if lb.norm_exact ** m == lam ** lb.ell:
            return ub.closed_form
    return None


def _statements(lb: Optional[LowerBound], ub: Optional[UpperBound], exact: Optional[str]) -> tuple:
    """What is proved on each side, in words (never more than the theorems give)."""
    out = []
    if lb is not None:
        if lb.capped:
            out.append(f"lower: phi in C^({lb.value}-eps) for every eps > 0, so alpha >= {lb.value} (the supremum; "
                       f"that phi^({lb.value - 1}) is Lipschitz is not claimed)")
        else:
            out.append(f"lower: phi in C^{lb.gamma}, alpha >= {lb.value} ({lb.method})")
    if ub is not None:
        if ub.boundary and ub.jordan:
            out.append(f"upper: phi^({ub.gamma}) is not Lipschitz (a Jordan block of T_{''.join(map(str, ub.word))} at lambda = "
                       f"{ub.lam_exact}: increments grow like j 2^-j|w|), so alpha <= {ub.value} and C^{ub.value} is not attained")
        elif ub.boundary:
            out.append(f"upper: phi has no continuous derivative of order {ub.gamma + 1} (eigenvalue {ub.lam_exact} of "
                       f"T_{''.join(map(str, ub.word))} with a non-polynomial eigenvector), so alpha <= {ub.value}")
        else:
            out.append(f"upper: phi not in C^s for any s > {ub.closed_form}; alpha <= {ub.value}")
    if exact is not None and ub is not None and ub.boundary:
        att = "not attained (phi^(%d) not Lipschitz)" % ub.gamma if ub.jordan else "attained or not: not decided by these bounds"
        out.append(f"exact: alpha = {exact}; {att}")
    elif exact is not None:
        out.append(f"exact: alpha = {exact}")
    return tuple(out)


def holder_bounds(scheme: Scheme, ell_max: int = 16, max_word: int = 6, L: int = 2, polytope: bool = True,
                  max_vertices: Optional[int] = None, progress=None) -> HolderResult:
    """Certified ``lower <= alpha <= upper`` (module docstring for the theorems and conditions).

    The lower bound is the polytope's when it closes, else the norms' (a closed polytope is within its
    relaxation of ``k - 1 - log2 JSR``, which no norm bound exceeds since ``N_l^(1/l) >= JSR``).  The upper
    bound is tried at the lower bound's gamma (where ``C^gamma`` is certified) with the best candidate
    words of the reduced system's search (ties: the mirror word), and at ``gamma - 1`` only when that gives
    nothing.  ``None`` fields are "unknown".  ``progress(stage)`` (optional, display only) is called at
    each stage.
    """
    if not isinstance(scheme, Scheme):
        raise SchemeError("holder_bounds needs a Scheme (for a family use family.at(t))")
    scheme.check_convergence_conditions()
    tick = progress or (lambda stage: None)
    lb = lb_norm = None
    pstatus, preason = "not tried", ""
    if polytope:
        tick("invariant polytope")
        kw = {} if max_vertices is None else {"max_vertices": max_vertices}
        lb, pres = polytope_lower(scheme, **kw)
        pstatus, preason = pres.status, pres.reason
    lb_rioul = None
    if lb is None:  # a closed polytope needs no norm bound: N_l(b_gamma)^(1/l) >= JSR_gamma, so none is larger
        tick("lower bound (norms)")
        lb = lb_norm = lower_bound(scheme, ell_max)
        lb_rioul = rioul_lower(scheme, min(ell_max, 14))
        if lb_rioul is not None and (lb is None or lb_rioul.value > lb.value):
            lb = lb_rioul
    if lb is None:
        return HolderResult(scheme, None, None, "no C^0 certificate: nothing is certified", None, pstatus, preason)
    words = None
    rs = reduced_system(scheme)
    if rs.dim:
        found = search_words(rs.T, top=4, ties=True)
        words = [w for r, w in found if r >= found[0][0] * (1 - 1e-9)]  # the best radius (and its mirror): the smallest bound
    ub, reason = None, ""
    for g in (lb.gamma, lb.gamma - 1):  # gamma - 1 only when gamma gives nothing (a bound there is <= gamma < lower)
        if g < 0:
            continue
        tick(f"upper bound at gamma = {g} (spectral radii)")
        ub, reason = upper_bound(scheme, g, max_word, L, certified_C_gamma=(g <= lb.gamma), words=words)
        if ub is not None:
            break
    if ub is not None and lb.value > ub.value:  # pragma: no cover - would be a bug in a theorem's implementation
        raise AssertionError(f"{scheme.name}: certified lower {lb.value} > certified upper {ub.value}")
    exact = _exact_form(lb, ub) if ub is not None else None
    if exact is None and ub is not None and lb is not lb_norm and lb_norm is not None:
        exact = _exact_form(lb_norm, ub)
    return HolderResult(scheme, lb, ub, reason, exact, pstatus, preason, _statements(lb, ub, exact), lb_norm, lb_rioul)


def certificates(res: HolderResult) -> dict:
    """The checkable certificates of a result: ``{"polytope": ..., "spectral": ..., "holder": ...}`` (the ones that exist).

    ``holder`` (both sides, kind ``holder`` of docs/certificates.md) needs a polytope lower bound and a
    spectral upper bound; its ``exact`` field is the closed form the checker must re-derive (or None).
    """
    from ..certificates import FORMAT, scheme_record

    out = {}
    s = res.scheme
    if res.lower is not None and res.lower.polytope is not None:
        out["polytope"] = res.lower.polytope.record()
    if res.upper is not None and (res.upper.boundary or res.upper.eigen is not None) and res.upper.smooth_ell is not None:
        out["spectral"] = res.upper.certificate(s)
    if "polytope" in out and "spectral" in out:
        exact = res.exact if (res.exact is not None and (res.upper.boundary or res.upper.lam_exact is not None)) else None
        out["holder"] = {"format": FORMAT, "kind": "holder", "scheme": scheme_record(s),
                         "claim": (f"{s.name}: alpha = {exact}" if exact else f"{s.name}: {res.lower.value} <= alpha <= {res.upper.value}"),
                         "hypotheses": out["polytope"]["hypotheses"] + out["spectral"]["hypotheses"],
                         "exact": exact, "lower": {k: v for k, v in out["polytope"].items() if k not in ("format", "kind", "claim", "hypotheses")},
                         "upper": {k: v for k, v in out["spectral"].items() if k not in ("format", "kind", "claim", "hypotheses")}}
    return out
