"""Dyn, Floater, Hormann (2005), *A C^2 four-point subdivision scheme with fourth
order accuracy and its extensions* — every claim re-derived, certified, and
compared with the printed value.

Conventions are the project's (``(S f)_i = sum_j a_{i-2j} f_j``, the same as the
paper's §3 "following the notation of [7]").  Published values below are copied
from the paper as data, with their location; they are never inputs to a
computation, only compared with.

What is proved and how (per claim, see :func:`produce` and the ``claims``):

* §2: eq. (1)–(2) from the Lagrange cubic at 1/4, 3/4 (SymPy, exact).
* §3: the symbol, the factorisation, ``N_1, N_2`` exactly, ``b^[2]`` coefficient
  by coefficient, support, Lemma 2 (symbolic identity in i and the cubic's
  coefficients), Theorem 3 (order-4 convergence study — an ESTIMATE that
  illustrates the proved rate; the proof is Lemma 2 + locality), Hölder bounds
  (:mod:`subdivcert.holder`).
* §4: the family, ``b_w``, ``N_1(b_w) >= 1`` for all w and
  ``{w : N_2(b_w) < 1}`` by an exact piecewise-polynomial case analysis
  (:func:`piecewise_norm`), the C^2 range by the tension engine
  (:func:`subdivcert.tension.certify_range`), supports.
* Tightness: ``M_w``, its eigenvectors, ``phi_w(i - 1/2)`` and ``T(w)`` in SymPy;
  an independent symbolic computation of the same values from the integer
  eigenproblem ``v = A v`` plus one refinement step; ``w*`` as an algebraic
  number with a rational isolating interval refined by exact sign evaluations.
* §5: the 2n-point masks vs SymPy's ``interpolate``, reproduction degree,
  support, convergence studies, the Hölder table.

Norms are invariant under ``z -> 1/z`` and under shifts ``z^k`` (the residue
classes are permuted), so mirrored/shifted printed symbols give the same norms;
this is asserted where used.

Findings (ledger rows ``differs``/``improved``; details in ``errata.md``):

* §3 the printed symbol is ``a(1/z)`` (support [-3, 4]); eq. (1) itself gives
  support [-4, 3] under the paper's convention (the printed b and b_w are
  consistent with the mirrored symbol; all norms agree).
* §3 ``b^[2]``: the ``z^-3`` coefficient is ``+596/1024``, printed ``-596``
  (the printed coefficients would sum to -168, not 1024 b(1)^2 = 1024).
* §4 ``phi_w(1/2)``: the printed formula has the w^3 and w^2 coefficients
  swapped; ours is ``(-576w^3 + 448w^2 + 56w - 1)/(8(8w - 1))``, which the
  paper's own table (0.071391 at w = 1/128) supports.
* §4 the C^2 range extends beyond 1/48 (certified to 0.02090653 with l = 13);
  at w = 1/48, l = 12 is minimal (N_11 >= 1 > N_12), as printed.
* §5 R_H: n = 1 is exactly 2 (quadratic B-spline; the printed 1 is a weak
  lower bound), n = 2 exactly 2 - log2(9/16); n >= 7 our l <= 16 lower bounds
  exceed the printed ones; for n = 3..5 the printed values need l = 19
  (certified float enclosures);
  every n is exactly C^k and not C^(k+1) (certified upper bound < k+1).
* §3 Hölder of eq. (1): exactly ``2 - log2(9/16) = 6 - 2 log2 3 = 2.830075...``
  (upper: the eigenvalue 9/16 of one transition matrix; lower: an invariant
  polytope proving the joint spectral radius is 9/16); norms alone reach the
  printed 2.67 only at l = 21.
"""
from __future__ import annotations

import math
from fractions import Fraction
from typing import Optional

import flint
import mpmath
import sympy

from ..approximation import convergence_study
from ..certificates import FORMAT, family_record, fmt_decimal, fmt_rational, scheme_record
from ..families import chaikin, dfh_2n_point, dfh_four_point, dfh_tension, lagrange_weights
from ..holder import arb_interval, holder_bounds, lower_bound
from ..laurent import Laurent, to_fraction
from ..ledger import Claim
from .. import norms
from ..reproduction import parametrization_shift, reproduction_degree, step_identity_holds
from ..schemes import Scheme
from ..smoothness import HYPOTHESES as SMOOTH_HYP, certify as certify_smoothness

PAPER = "DFH2005"
CERT_DIR = "certificates/dfh2005"
W = sympy.Symbol("w")
Z = sympy.Symbol("z")

# ---------------------------------------------------------------- published data (copied from the paper)
R = sympy.Rational
#: §2 eq. (1)/(2), p. 2: weights of f_{i-1}, f_i, f_{i+1}, f_{i+2}
PUB_EQ1_EVEN = [R(-7, 128), R(105, 128), R(35, 128), R(-5, 128)]
PUB_EQ1_ODD = [R(-5, 128), R(35, 128), R(105, 128), R(-7, 128)]
#: §3, proof of Thm 1, p. 3: the printed symbol a(z) and b(z)
PUB_SYMBOL = (-5 * Z ** 4 - 7 * Z ** 3 + 35 * Z ** 2 + 105 * Z + 105 + 35 / Z - 7 / Z ** 2 - 5 / Z ** 3) / 128
PUB_B = (-5 * Z + 8 + 26 / Z + 8 / Z ** 2 - 5 / Z ** 3) / 32
#: §3, p. 3: b^[2](z) coefficients from z^3 down to z^-9 (times 1/1024)
PUB_B2 = [25, -40, -170, 24, 103, 272, -596, 272, 103, 24, -170, -40, 25]
PUB_N1, PUB_N2 = Fraction(9, 8), Fraction(117, 128)
PUB_HOLDER_EQ1 = "2.67"  # §3, p. 3, "at least 2.67"
#: §4 eq. (6), p. 5: weights of f_{i-1..i+2}
PUB_EQ6_EVEN = [-7 * W, R(3, 4) + 9 * W, R(1, 4) + 3 * W, -5 * W]
PUB_EQ6_ODD = [-5 * W, R(1, 4) + 3 * W, R(3, 4) + 9 * W, -7 * W]
#: §4, p. 5
PUB_BW = 1 / Z + 4 * W * (-5 * Z + 8 - 6 / Z + 8 / Z ** 2 - 5 / Z ** 3)
PUB_N1W_TERMS = [sympy.Abs(40 * W) + sympy.Abs(1 - 24 * W), sympy.Abs(64 * W)]  # printed as max{...}
PUB_N2W_TERMS = [sympy.Abs(40 * W + 320 * W ** 2) + sympy.Abs(1 - 48 * W - 704 * W ** 2),
                 1024 * W ** 2 + sympy.Abs(32 * W + 256 * W ** 2),
                 800 * W ** 2 + sympy.Abs(24 * W + 224 * W ** 2)]
PUB_N2W_END = (sympy.sqrt(6) - 1) / 80
PUB_C2_RANGE = (Fraction(0), Fraction(1, 48))  # "(0, 1/48]", "for l up to 12"
#: §4, p. 6: M_w and the eigenvectors
PUB_MW = sympy.Matrix([
    [-7 * W, R(3, 4) + 9 * W, R(1, 4) + 3 * W, -5 * W, 0, 0],
    [-5 * W, R(1, 4) + 3 * W, R(3, 4) + 9 * W, -7 * W, 0, 0],
    [0, -7 * W, R(3, 4) + 9 * W, R(1, 4) + 3 * W, -5 * W, 0],
    [0, -5 * W, R(1, 4) + 3 * W, R(3, 4) + 9 * W, -7 * W, 0],
    [0, 0, -7 * W, R(3, 4) + 9 * W, R(1, 4) + 3 * W, -5 * W],
    [0, 0, -5 * W, R(1, 4) + 3 * W, R(3, 4) + 9 * W, -7 * W]])
PUB_ALPHA = 40 * W ** 2 / (1 - 8 * W)
PUB_BETA = -8 * W * (7 * W + 1) / (1 - 8 * W)
PUB_GAMMA = (32 * W ** 2 + 8 * W + 1) / (2 * (1 - 8 * W))
PUB_PHI = {  # phi_w(i - 1/2), p. 6
    -1: (2432 * W ** 3 - 80 * W ** 2 - 44 * W - 3) / (4 * (8 * W - 1)),
    1: (448 * W ** 3 - 576 * W ** 2 + 56 * W - 1) / (8 * (8 * W - 1)),
    3: (-864 * W ** 3 - 92 * W ** 2 + 5 * W) / (2 * (8 * W - 1)),
    5: 200 * W ** 3 / (8 * W - 1),
}  # keys: 2x for x = -1/2, 1/2, 3/2, 5/2
PUB_WSTAR = "0.013723"
PUB_TABLE = {  # p. 6: w -> (phi(-1/2), phi(1/2), phi(3/2), phi(5/2), T)
    "0": ("0.750000", "0.125000", "0", "0", "0.093750"),
    "1/128": ("0.892660", "0.071391", "-0.017619", "-0.000102", "0.022336"),
    "w*": ("1.014525", "0.020871", "-0.027553", "-0.000581", "0.002601"),
}
#: §5, p. 7: R_H for n = 1..10 ("lower bounds for the Hölder regularity")
PUB_RH = {1: "1", 2: "2.67", 3: "3.51", 4: "4.11", 5: "4.56", 6: "5.27", 7: "5.62", 8: "6.17", 9: "6.49", 10: "7.15"}

HALF_ULP6 = Fraction(1, 2 * 10 ** 6)
EQ1_ELL_EXT = 21  # l for the extended eq. (1) lower bound (8.4M coefficients, ~3 s, ~350 MB)
EXT_ELL, EXT_MAX_LENGTH = 19, 8_000_000  # extended lower bounds of the §5 table where l <= 16 leaves the printed value undecided  # printed to 6 decimals: a correctly rounded value is within 1/2 unit


# ---------------------------------------------------------------- small helpers
def _sym(L: Laurent, var=Z):
    return L.to_sympy(var)


def _laurent_from_sympy(expr, var=Z) -> Laurent:
    """A rational Laurent polynomial given as a SymPy expression, as a :class:`Laurent`."""
    return Laurent.from_dict({e: Fraction(int(c.p), int(c.q)) for e, c in _coeff_dict(expr, var).items()})


def _fam_sym(fam):
    return sympy.expand(_sym(fam.a0) + W * _sym(fam.a1))


def _coeff_dict(expr, var=Z) -> dict:
    """``{exponent: coefficient}`` of a Laurent polynomial in ``var`` (coefficients may contain w)."""
    d: dict = {}
    for term in sympy.Add.make_args(sympy.expand(expr)):
        c, e = term.as_coeff_exponent(var)
        assert not c.has(var) and e.is_integer, f"not a Laurent monomial: {term}"
        d[int(e)] = sympy.expand(d.get(int(e), 0) + c)
    return {k: v for k, v in d.items() if v != 0}


def _cert_path(name: str) -> str:
    return f"{CERT_DIR}/{name}.json"


def _norm_cert(scheme: Scheme, gamma: int, ell: int, value: Fraction, claim: str) -> dict:
    return {"format": FORMAT, "kind": "norm", "claim": claim, "hypotheses": [], "scheme": scheme_record(scheme),
            "gamma": gamma, "ell": ell, "norm": fmt_rational(value)}


def _smooth_cert(scheme: Scheme, gamma: int, ell: int, value: Fraction, claim: str) -> dict:
    return {"format": FORMAT, "kind": "smoothness", "claim": claim, "hypotheses": SMOOTH_HYP, "scheme": scheme_record(scheme),
            "gamma": gamma, "ell": ell, "norm": fmt_rational(value)}


def _write_table(ctx, stem: str, header, rows, caption: str, tex_header=None, tex_rows=None):
    """``<stem>.csv`` and its LaTeX twin, which :mod:`subdivcert.typeset.specs` derives from the CSV
    (heading, caption and column formats live there; ``caption``, ``tex_header`` and ``tex_rows``
    are no longer used and stay only so that the call sites need not change)."""
    ctx.write_table(stem, header, rows)


# ---------------------------------------------------------------- §2: eq. (1)-(2)
def derive_eq2() -> tuple[list, list]:
    """p_3(1/4), p_3(3/4) for the cubic through (j, f_j), j = -1..2, as weights (SymPy ``interpolate``)."""
    t = sympy.Symbol("t")
    fs = sympy.symbols("f_m1 f_0 f_1 f_2")
    p = sympy.interpolate(list(zip([-1, 0, 1, 2], fs)), t)
    out = []
    for x in (R(1, 4), R(3, 4)):
        e = sympy.expand(p.subs(t, x))
        out.append([e.coeff(f) for f in fs])
    return out[0], out[1]


def rules_of(scheme_sym, var=Z) -> tuple[list, list]:
    """Weights of f_{i-1..i+2} in the even and odd rule of a symbol (a_{e-2n}, n = -1..2)."""
    d = _coeff_dict(scheme_sym, var)
    ev = [d.get(-2 * n, 0) for n in (-1, 0, 1, 2)]
    od = [d.get(1 - 2 * n, 0) for n in (-1, 0, 1, 2)]
    return ev, od


# ---------------------------------------------------------------- piecewise-polynomial norms of a family
def class_polys(b_expr, ell: int) -> dict[int, list]:
    """The coefficients of ``b^[ell]`` (SymPy, polynomials in w) grouped by exponent class mod 2^ell."""
    prod = sympy.Integer(1)
    for k in range(ell):
        prod *= b_expr.subs(Z, Z ** (2 ** k))
    d = _coeff_dict(sympy.expand(prod))
    M = 2 ** ell
    out: dict[int, list] = {}
    for e, c in sorted(d.items()):
        out.setdefault(e % M, []).append(sympy.expand(c))
    return out


def _real_roots(p) -> list:
    p = sympy.Poly(sympy.expand(p), W)
    if p.is_zero or p.degree() <= 0:
        return []
    return sorted(set(sympy.real_roots(p)), key=lambda r: sympy.N(r, 50))


def _sample_between(a, b):
    """A rational strictly between algebraic a < b (None = infinity)."""
    if a is None and b is None:
        return R(0)
    if a is None:
        return sympy.floor(b) - 1
    if b is None:
        return sympy.ceiling(a) + 1
    lo, hi = sympy.N(a, 60), sympy.N(b, 60)
    q = sympy.nsimplify((lo + hi) / 2, rational=True, tolerance=(hi - lo) / 8)
    assert a < q < b
    return q


def piecewise_norm(b_expr, ell: int) -> list[dict]:
    """Exact piecewise description of ``N_ell(b_w)`` on the real line.

    Breakpoints: the real roots of every coefficient polynomial.  On each open
    piece every coefficient has a fixed sign (sampled at a rational point), so
    every class sum is a polynomial ``S_j``; ``N = max_j S_j`` there.
    Returns pieces ``{"lo", "hi" (algebraic or None), "sample", "classes": {j: S_j}}``.
    """
    cp = class_polys(b_expr, ell)
    bps = sorted({r for cs in cp.values() for c in cs for r in _real_roots(c)}, key=lambda r: sympy.N(r, 50))
    ends = [None] + bps + [None]
    pieces = []
    for a, b in zip(ends, ends[1:]):
        s = _sample_between(a, b)
        cl = {}
        for j, cs in cp.items():
            cl[j] = sympy.expand(sum(sympy.sign(c.subs(W, s)) * c for c in cs))
        pieces.append({"lo": a, "hi": b, "sample": s, "classes": cl})
    return pieces, bps, cp


def norm_at(cp: dict, w) -> sympy.Expr:
    """Exact ``N_ell(b_w)`` at a (rational or algebraic) w from the class polynomials."""
    return max(sum(sympy.Abs(sympy.nsimplify(c.subs(W, w))) for c in cs) for cs in cp.values())


def set_below_one(pieces, bps, cp) -> list[tuple]:
    """The exact set ``{w : N < 1}`` as a list of ``(lo, hi)`` (algebraic ends, None = infinite).

    The critical points are the breakpoints and, on every piece, the real roots
    of ``S_j - 1``; between two consecutive critical points ``N < 1`` is
    constant (decided at a rational sample), and each critical point is decided
    exactly.  Components are maximal runs; an end is open unless stated by the
    caller (here every end is a point with ``N = 1`` or a breakpoint, reported as given).
    """
    crit = set(bps)
    for pc in pieces:
        for S in pc["classes"].values():
            for r in _real_roots(S - 1):
                if (pc["lo"] is None or r > pc["lo"]) and (pc["hi"] is None or r < pc["hi"]):
                    crit.add(r)
    pts = sorted(crit, key=lambda r: sympy.N(r, 50))
    ends = [None] + pts + [None]
    # the line as the sequence: gap_0, pt_0, gap_1, pt_1, ..., gap_n
    seq = []
    for k, (a, b) in enumerate(zip(ends, ends[1:])):
        seq.append((a, b, bool(norm_at(cp, _sample_between(a, b)) < 1)))
        if k < len(pts):
            seq.append((pts[k], pts[k], bool(norm_at(cp, pts[k]) < 1)))
    out, cur = [], None
    for a, b, inside in seq:
        if inside:
            cur = [a, b] if cur is None else [cur[0], b]
        elif cur is not None:
            out.append(tuple(cur))
            cur = None
    if cur is not None:
        out.append(tuple(cur))
    return out


def max_function_equal(terms_a: list, terms_b: list, pieces_bps: list) -> bool:
    """Exact: ``max(terms_a) == max(terms_b)`` as functions of real w (terms may contain Abs of polynomials).

    Refine the line by every root of every Abs argument, of every pairwise
    difference of the resulting polynomials; on each open piece both maxima
    are fixed polynomials: they must be identical.  Continuity gives the points.
    """
    args = set()
    for t in terms_a + terms_b:
        for ab in t.atoms(sympy.Abs):
            args.add(sympy.expand(ab.args[0]))
    bps = set(pieces_bps)
    for g in args:
        bps.update(_real_roots(g))
    bps = sorted(bps, key=lambda r: sympy.N(r, 50))

    def polys_at(terms, s):
        return [sympy.expand(t.replace(sympy.Abs, lambda x: sympy.sign(x.subs(W, s)) * x)) for t in terms]

    ends = [None] + bps + [None]
    for a, b in zip(ends, ends[1:]):
        s = _sample_between(a, b)
        pa, pb = polys_at(terms_a, s), polys_at(terms_b, s)
        cross = set()
        allp = pa + pb
        for i in range(len(allp)):
            for j in range(i + 1, len(allp)):
                for r in _real_roots(allp[i] - allp[j]):
                    if (a is None or r > a) and (b is None or r < b):
                        cross.add(r)
        sub = [a] + sorted(cross, key=lambda r: sympy.N(r, 50)) + [b]
        for c, d in zip(sub, sub[1:]):
            s2 = _sample_between(c, d)
            ma = max(pa, key=lambda p: p.subs(W, s2))
            mb = max(pb, key=lambda p: p.subs(W, s2))
            if sympy.expand(ma - mb) != 0:
                return False
    return True


# ---------------------------------------------------------------- algebraic numbers
def isolate_root(poly_int: list[int], lo: Fraction, hi: Fraction, width: Fraction) -> tuple[Fraction, Fraction]:
    """Refine a rational isolating interval of a simple root by exact bisection until ``hi - lo <= width``.

    Precondition (asserted): the polynomial (integer coefficients, low first)
    changes sign strictly between ``lo`` and ``hi``.  Exact Fraction evaluation.
    """
    def ev(x: Fraction) -> Fraction:
        v = Fraction(0)
        for c in reversed(poly_int):
            v = v * x + c
        return v

    slo, shi = ev(lo), ev(hi)
    assert slo != 0 and shi != 0 and (slo > 0) != (shi > 0), "no sign change"
    while hi - lo > width:
        m = (lo + hi) / 2
        sm = ev(m)
        if sm == 0:
            return m, m
        if (sm > 0) == (slo > 0):
            lo, slo = m, sm
        else:
            hi = m
    return lo, hi


def _decimal_digits_common(lo: Fraction, hi: Fraction, digits: int) -> Optional[str]:
    a = fmt_decimal(lo, digits, "down")
    b = fmt_decimal(hi, digits, "down")
    return a if a == b else None


# ---------------------------------------------------------------- the producer
def produce(ctx) -> list[Claim]:
    claims: list[Claim] = []
    add = claims.append
    shared: dict = {}
    ctx.progress("[dfh2005] §2-3")
    _sec23(ctx, add, shared)
    ctx.progress("[dfh2005] §4 norms")
    _sec4(ctx, add, shared)
    ctx.progress("[dfh2005] §4 tightness")
    _tightness(ctx, add, shared)
    ctx.progress("[dfh2005] §5")
    _sec5(ctx, add, shared)
    _comparisons(ctx, add)
    return claims


# ---------------------------------------------------------------- §2-3
def _sec23(ctx, add, shared):
    s = dfh_four_point()
    a_sym = _sym(s.symbol)
    # eq. (1)-(2)
    ev, od = derive_eq2()
    ok = ev == PUB_EQ1_EVEN and od == PUB_EQ1_ODD
    rev, rod = rules_of(a_sym)
    ok_mask = rev == ev and rod == od
    add(Claim(PAPER, "eq1-lagrange", "§2, eq. (1)-(2)", "the rules of eq. (1) are the cubic Lagrange interpolant at 1/4 and 3/4",
              "-7/128, 105/128, 35/128, -5/128 | -5/128, 35/128, 105/128, -7/128",
              " ".join(map(str, ev)) + " | " + " ".join(map(str, od)),
              "reproduced" if ok and ok_mask else "differs", "dfh2005_sec3.csv#eq1",
              "SymPy interpolate through (j, f_j), j=-1..2, evaluated at 1/4 and 3/4; equals families.dfh_four_point"))
    # symbol: printed vs ours
    mirror = sympy.expand(a_sym.subs(Z, 1 / Z))
    printed_is_mirror = sympy.expand(PUB_SYMBOL - mirror) == 0
    printed_is_ours = sympy.expand(PUB_SYMBOL - a_sym) == 0
    pub_L = _laurent_from_sympy(PUB_SYMBOL)
    add(Claim(PAPER, "symbol", "§3, proof of Thm 1", "the symbol a(z) of eq. (1) under (S f)_i = sum a_{i-2j} f_j",
              "1/128(-5z^4 - 7z^3 + 35z^2 + 105z + 105 + 35z^-1 - 7z^-2 - 5z^-3) (support [-3, 4])",
              f"{a_sym} (support [{s.support[0]}, {s.support[1]}])",
              "reproduced" if printed_is_ours else "differs", "dfh2005_sec3.csv#symbol",
              ("the printed symbol is a(1/z), the mirror image of the symbol eq. (1) defines under the paper's own convention "
               "(support [-3, 4] instead of [-4, 3]); norms, smoothness and Hölder exponents are invariant under z -> 1/z, "
               "so nothing downstream changes" if printed_is_mirror else "printed symbol is neither ours nor its mirror")))
    # factorisation a = (1+z)^3 b / 4 with b as printed
    b_ours = s.difference(2)  # = 4 a /(1+z)^3
    b_pub_L = _laurent_from_sympy(PUB_B)
    fact_pub = sympy.expand((1 + Z) ** 3 * PUB_B / 4 - PUB_SYMBOL) == 0
    shift = b_pub_L.offset - b_ours.offset
    b_match = b_pub_L == b_ours.shift(shift) or b_pub_L == b_ours.reflect().shift(b_pub_L.offset - b_ours.reflect().offset)
    add(Claim(PAPER, "factorisation", "§3, proof of Thm 1", "a(z) = (1+z)^3 b(z)/4 with b as printed",
              "b(z) = 1/32(-5z + 8 + 26z^-1 + 8z^-2 - 5z^-3)", f"b_2 = 4a/(1+z)^3 = {_sym(b_ours)}",
              "reproduced" if fact_pub and b_match else "differs", "dfh2005_sec3.csv#factorisation",
              f"(1+z)^3 b_printed/4 == a_printed exactly: {fact_pub}; our b_2 (from eq. (1)) equals the printed b times z^{-shift} "
              f"(symmetric, so also its mirror): {b_match}; N_l is shift- and mirror-invariant"))
    # N_1, N_2 exactly
    n1, n2 = norms.norm_exact(b_ours, 1), norms.norm_exact(b_ours, 2)
    assert norms.norm_exact(b_ours.reflect(), 2) == n2 and norms.norm_exact(b_pub_L, 2) == n2  # invariance, asserted
    ctx.write_json(_cert_path("eq1_N1"), _norm_cert(s, 2, 1, n1, f"DFH eq. (1): N_1(b_2) = {n1}"))
    ctx.write_json(_cert_path("eq1_C2_N2"), _smooth_cert(s, 2, 2, n2, f"DFH eq. (1) is C^2: N_2(b_2) = {n2} < 1"))
    add(Claim(PAPER, "N1", "§3, proof of Thm 1", "||S_b^[1]|| for eq. (1)", "9/8", str(n1),
              "reproduced" if n1 == PUB_N1 else "differs", _cert_path("eq1_N1")))
    add(Claim(PAPER, "N2", "§3, proof of Thm 1", "||S_b^[2]|| for eq. (1) (C^2 by Dyn-Levin Cor. 4.11)", "117/128", str(n2),
              "reproduced" if n2 == PUB_N2 else "differs", _cert_path("eq1_C2_N2")))
    # b^[2] coefficient by coefficient (printed b, exponents 3 .. -9)
    b2 = sympy.expand(PUB_B * PUB_B.subs(Z, Z ** 2))
    d = _coeff_dict(b2)
    ours_list = [d.get(e, 0) * 1024 for e in range(3, -10, -1)]
    mism = [(e, int(o), p) for e, o, p in zip(range(3, -10, -1), ours_list, PUB_B2) if o != p]
    add(Claim(PAPER, "b2-expansion", "§3, proof of Thm 1", "the 13 coefficients of b^[2](z) = b(z)b(z^2) (times 1024, z^3..z^-9)",
              " ".join(map(str, PUB_B2)), " ".join(str(int(x)) for x in ours_list),
              "reproduced" if not mism else "differs", "dfh2005_sec3.csv#b2",
              "" if not mism else (f"mismatches (exponent, ours, printed): {mism}; the coefficients must sum to 1024 b(1)^2 = 1024: ours sum to "
                                   f"{int(sum(ours_list))}, the printed ones to {sum(PUB_B2)}; the norm uses |coefficients| so N_2 = 117/128 is unaffected")))
    # support
    add(Claim(PAPER, "support-eq1", "§3", "the basic limit function of eq. (1) has support [-4, 3]", "[-4, 3]",
              f"[{s.support[0]}, {s.support[1]}]", "reproduced" if s.support == (-4, 3) else "differs", "dfh2005_sec3.csv#support",
              "mask support [-4, 3] under the paper's convention, so phi supp = [-4, 3] (Dyn-Levin 2002 §2.2); the printed (mirrored) symbol would give [-3, 4]"))
    # Lemma 2: symbolic
    lem = lemma2_symbolic(s)
    tau = parametrization_shift(s)
    rd = reproduction_degree(s)
    add(Claim(PAPER, "lemma2", "§3, Lemma 2", "data g(i - 1/2), g cubic, has limit g (shifted cubic precision)", "cubic precision, shift -1/2",
              f"tau = {tau}, reproduction degree {rd}; symbolic identity {lem}", "reproduced" if lem and tau == Fraction(-1, 2) and rd == 3 else "differs",
              "dfh2005_sec3.csv#lemma2", "SymPy: one step maps g(i - 1/2) to g(i/2 - 1/4) identically in i and the 4 coefficients of g; degree 4 fails"))
    # Theorem 3: convergence study
    st = convergence_study(s, "sin", ks=(1, 2, 3, 4, 5, 6), tau=Fraction(-1, 2), expected_order=4)
    st2 = convergence_study(s, "exp", ks=(1, 2, 3, 4, 5, 6), tau=Fraction(-1, 2), expected_order=4)
    ctx.write_table("dfh2005_convergence", st.csv_header, st.rows() + st2.rows())
    fo = min(st.fitted_order, st2.fitted_order)
    add(Claim(PAPER, "thm3-order", "§3, Thm 3", "approximation order 4 from data g((i - 1/2)h)", "4",
              f"fitted order {st.fitted_order:.3f} (sin), {st2.fitted_order:.3f} (exp) [estimate]; proof: cubic reproduction (Lemma 2) + locality",
              "reproduced" if abs(fo - 4) < 0.05 else "differs", "dfh2005_convergence.csv"))
    # Hölder of eq. (1)
    hb = holder_bounds(s)
    lb16 = lower_bound(s, 16)  # the norm-only bound of the §5 table
    ext = lower_bound(s, ell_max=EQ1_ELL_EXT, gammas=[2])  # norms beyond l = 16: b is short
    ctx.write_json("certificates/dfh2005/holder_eq1_lower.json",
                   _smooth_or_bound_cert(s, lb16, f"DFH eq. (1) Hölder lower bound {lb16.value} from N_{lb16.ell}"))
    rec = hb.record()
    rec["lower_norm_l16"] = lb16.record()
    rec["lower_norm_extended"] = ext.record() if ext is not None else None
    ctx.write_text("dfh2005_holder_eq1.json", _json(rec))
    lo, hi = hb.lower.value, hb.upper.value
    shared["eq1_ext"] = ext
    pub = Fraction(PUB_HOLDER_EQ1)
    exact_txt = (f"exact: alpha = {hb.exact} = 6 - 2 log2(3) = {closed_form_decimal(hb.upper, 15)}..." if hb.exact else
                 f"certified {fmt_decimal(lo, 5, 'down')} <= alpha <= {fmt_decimal(hi, 5, 'up')}")
    if hb.exact is not None and hi >= pub:
        status = "improved"
    elif lo >= pub or (ext is not None and ext.value >= pub):
        status = "reproduced"
    elif hi < pub:
        status = "differs"
    else:
        status = "unverifiable"
    add(Claim(PAPER, "holder-eq1", "§3, after Thm 1", "Hölder regularity of eq. (1) is at least 2.67", "at least 2.67",
              exact_txt + f"; norms alone: {fmt_decimal(lb16.value, 5, 'down')} (l = {lb16.ell}), "
              + (f"{fmt_decimal(ext.value, 5, 'down')} (l = {ext.ell})" if ext is not None else ""),
              status, "dfh2005_holder_eq1.json",
              f"upper: the transition matrix B_0 (window [0, 2], gamma = 2) has the exact eigenvalue {hb.upper.lam_exact}, and "
              f"u -> g_u'' is injective (exact, dyadic level {hb.upper.injective_level}), so alpha <= {hb.upper.closed_form}; "
              + (f"lower: an invariant polytope with {len(hb.lower.polytope)} rational vertices (exact LP certificates) proves that the joint "
                 f"spectral radius of B_0, B_1 (window [0, 1]) is {hb.lower.norm_bound}, so alpha >= the same number. "
                 if hb.lower.method == "polytope" else "")
              + (f"The printed 2.67 is reached by norms only at l = {ext.ell} (N_{ext.ell}(b_2) <= {fmt_decimal(ext.norm_bound, 10, 'up')}, "
                 f"certified float enclosure, {norms.iterated_length(s.difference(2), ext.ell)} coefficients)" if ext is not None else "")))
    rows = [["eq1", "even " + " ".join(map(str, ev)) + "; odd " + " ".join(map(str, od))],
            ["symbol", str(a_sym)], ["symbol_printed_is_mirror", str(printed_is_mirror)], ["factorisation", str(_sym(b_ours))],
            ["N1", str(n1)], ["N2", str(n2)], ["b2", " ".join(str(int(x)) for x in ours_list)], ["support", str(s.support)],
            ["lemma2", str(lem)], ["holder_lower", fmt_rational(lo)], ["holder_upper", fmt_rational(hi)]]
    _write_table(ctx, "dfh2005_sec3", ["item", "value"], rows, "DFH 2005 §2-3 re-derived (exact).")


def closed_form_decimal(ub, digits: int = 15) -> str:
    """DISPLAY: ``gamma - log2|lambda|/|w|`` of a rational eigenvalue to ``digits`` digits (mpmath, 50 digits)."""
    with mpmath.workdps(50):
        lam = abs(ub.lam_exact)
        x = ub.gamma - mpmath.log(mpmath.mpf(lam.numerator) / lam.denominator, 2) / len(ub.word)
        return mpmath.nstr(x, digits)


def _json(obj) -> str:
    from ..certificates import json_text

    return json_text(obj)


def _smooth_or_bound_cert(s: Scheme, lb, claim: str) -> dict:
    d = {"format": FORMAT, "kind": "smoothness", "claim": claim + f" (C^{lb.gamma}: N_{lb.ell}(b_{lb.gamma}) <= {lb.norm_bound} < 1)",
         "hypotheses": SMOOTH_HYP, "scheme": scheme_record(s), "gamma": lb.gamma, "ell": lb.ell}
    if lb.norm_exact is not None:
        d["norm"] = fmt_rational(lb.norm_exact)
    else:
        d["bound"] = fmt_rational(lb.norm_bound)
    return d


def lemma2_symbolic(s: Scheme) -> bool:
    """SymPy proof of Lemma 2: for a generic cubic g, ``sum_n a_{e-2n} g(i + n - 1/2) == g((2i + e)/2 - 1/4)``
    identically in ``i`` and g's coefficients (e = 0, 1); and the same fails for ``x^4``."""
    i = sympy.Symbol("i")
    x = sympy.Symbol("x")
    cs = sympy.symbols("c0:4")
    g = sum(c * x ** k for k, c in enumerate(cs))
    a = _coeff_dict(_sym(s.symbol))
    ok = True
    for e in (0, 1):
        lhs = sum(v * g.subs(x, i + sympy.Rational(e - m, 2) - R(1, 2)) for m, v in a.items() if (e - m) % 2 == 0)
        rhs = g.subs(x, (2 * i + e) / sympy.Integer(2) - R(1, 4))
        ok = ok and sympy.expand(lhs - rhs) == 0
    g4 = x ** 4
    lhs4 = sum(v * g4.subs(x, i + sympy.Rational(0 - m, 2) - R(1, 2)) for m, v in a.items() if m % 2 == 0)
    fails4 = sympy.expand(lhs4 - g4.subs(x, i - R(1, 4))) != 0
    return ok and fails4


# ---------------------------------------------------------------- §4: the tension family
def _alg_str(x) -> str:
    if x is None:
        return "inf"
    return str(sympy.nsimplify(x)) if x.is_rational else f"{sympy.simplify(x)}"


def _tension_available():
    try:
        from .. import tension  # noqa: F401

        return tension
    except ImportError:
        return None


def _sec4(ctx, add, shared=None):
    fam = dfh_tension()
    a_w = _fam_sym(fam)
    # the family: w = 0 Chaikin, w = 1/128 eq. (1)
    ok0 = fam.at(0).symbol == chaikin().symbol
    ok128 = fam.at(Fraction(1, 128)).symbol == dfh_four_point().symbol
    ev, od = rules_of(a_w)
    ok6 = all(sympy.expand(x - y) == 0 for x, y in zip(ev + od, PUB_EQ6_EVEN + PUB_EQ6_ODD))
    add(Claim(PAPER, "eq6-family", "§4, eq. (6)", "eq. (6) as a family in w; w = 0 is Chaikin and w = 1/128 is eq. (1)",
              "-7w, 3/4+9w, 1/4+3w, -5w | -5w, 1/4+3w, 3/4+9w, -7w", " ".join(map(str, ev)) + " | " + " ".join(map(str, od)),
              "reproduced" if ok0 and ok128 and ok6 else "differs", "dfh2005_sec4.csv#family",
              f"family = (1-128w) Chaikin + 128w eq.(1) (families.dfh_tension); w=0 Chaikin: {ok0}; w=1/128 eq. (1): {ok128}"))
    # b_w as printed
    b0, b1 = fam.difference(2)
    bw = sympy.expand(_sym(b0) + W * _sym(b1))
    shifted = sympy.expand(bw * Z)  # ours has support [-4, 0]; the printed one [-3, 1]
    ok_b = sympy.expand(shifted - PUB_BW) == 0
    fact = sympy.expand((1 + Z) ** 3 * PUB_BW / 4 - a_w * Z) == 0
    add(Claim(PAPER, "bw", "§4", "a_w = (1+z)^3 b_w / 4 with b_w as printed", str(PUB_BW), f"4 a_w/(1+z)^3 = {bw}",
              "reproduced" if ok_b else "differs", "dfh2005_sec4.csv#bw",
              f"the printed b_w is z times ours (a shift; norms are shift-invariant): {ok_b}; (1+z)^3 b_printed/4 = z a_w: {fact} — "
              "consistent with the mirrored printed symbol of §3 (a_w is symmetric about -1/2, so mirror = shift by z)"))
    # N_1 >= 1 for all w (exact piecewise-linear analysis)
    pieces1, bps1, cp1 = piecewise_norm(bw, 1)
    vals = [norm_at(cp1, p) for p in bps1]
    # N_1 is convex (max of sums of |affine|): its minimum over R is at a breakpoint
    n1min = min(vals)
    slopes_ok = all(any(sympy.diff(S, W) != 0 for S in pc["classes"].values()) for pc in pieces1)
    n1_terms = [sum(sympy.Abs(c) for c in cs) for cs in cp1.values()]
    eq1 = max_function_equal(n1_terms, PUB_N1W_TERMS, bps1)
    add(Claim(PAPER, "N1w", "§4", "||S_{b_w}^[1]|| >= 1 for all w, with the printed formula max{|40w| + |1-24w|, |64w|}",
              ">= 1 for all w; max{|40w| + |1-24w|, |64w|}", f"min over w = {n1min} (at w = {bps1[vals.index(n1min)]}); printed formula equals ours: {eq1}",
              "reproduced" if n1min >= 1 and eq1 else "differs", "dfh2005_sec4.csv#N1w",
              "exact: N_1 is a max of sums of |affine functions| (convex, piecewise linear), so its infimum is attained at a breakpoint; all breakpoints evaluated exactly"))
    # N_2 < 1 exactly on (0, (sqrt 6 - 1)/80)
    pieces2, bps2, cp2 = piecewise_norm(bw, 2)
    S2 = set_below_one(pieces2, bps2, cp2)
    n2_terms = [sum(sympy.Abs(c) for c in cs) for cs in cp2.values()]
    eq2 = max_function_equal(n2_terms, PUB_N2W_TERMS, bps2)
    ok_set = len(S2) == 1 and S2[0][0] == 0 and S2[0][1] is not None and sympy.simplify(S2[0][1] - PUB_N2W_END) == 0
    end = S2[0][1] if S2 else None
    minpoly = sympy.minimal_polynomial(end, W) if end is not None else None
    add(Claim(PAPER, "N2w", "§4", "||S_{b_w}^[2]|| < 1 exactly for 0 < w < (sqrt(6)-1)/80, with the printed three-term formula",
              "0 < w < (sqrt(6)-1)/80; max{|40w+320w^2| + |1-48w-704w^2|, 1024w^2 + |32w+256w^2|, 800w^2 + |24w+224w^2|}",
              f"set = {[(str(a), str(b)) for a, b in S2]}; end root of {minpoly} = {sympy.N(end, 20) if end is not None else ''}; printed formula equals ours: {eq2}",
              "reproduced" if ok_set and eq2 else "differs", "dfh2005_sec4.csv#N2w",
              "exact piecewise-polynomial case analysis: breakpoints = real roots of every coefficient of b_w^[2]; on each piece every class sum is a fixed polynomial; "
              "the set {max_j S_j < 1} is decided between all roots of S_j - 1 (SymPy exact real roots)"))
    rows = [["family_w0_chaikin", ok0], ["family_w1/128_eq1", ok128], ["bw", str(bw)], ["N1_min", str(n1min)],
            ["N1_printed_equal", eq1], ["N2_set", "; ".join(f"({a}, {b})" for a, b in S2)], ["N2_end_minpoly", str(minpoly)],
            ["N2_printed_equal", eq2], ["N2_class_polys", "; ".join(f"{j}: {' + '.join(f'|{c}|' for c in cs)}" for j, cs in sorted(cp2.items()))]]
    # supports
    sup_pos = fam.at(Fraction(1, 1000)).support
    sup0 = fam.at(0).support
    sym_outer = [sympy.expand(x) for x in (ev[0], ev[3], od[0], od[3])]
    ok_sup = sup0 == (-2, 1) and sup_pos == (-4, 3) and all(sympy.Poly(x, W).degree() == 1 and x.subs(W, 0) == 0 for x in sym_outer)
    add(Claim(PAPER, "support-w", "§4", "phi_w has support [-4, 3] for w > 0 and [-2, 1] for w = 0", "[-4, 3] (w > 0); [-2, 1] (w = 0)",
              f"[-4, 3] for every w != 0 (outer mask entries -7w, -5w vanish only at w = 0); {list(sup0)} at w = 0", "reproduced" if ok_sup else "differs",
              "dfh2005_sec4.csv#support", "phi support = mask support (Dyn-Levin 2002 §2.2)"))
    rows.append(["support_w>0", "[-4, 3]"])
    rows.append(["support_w=0", str(list(sup0))])
    _c2_range(ctx, add, fam, rows, end, shared if shared is not None else {})
    _write_table(ctx, "dfh2005_sec4", ["item", "value"], rows, "DFH 2005 §4: the tension family (exact).")


def _c2_range(ctx, add, fam, rows, end2, shared):
    """The claim "C^2 for w in (0, 1/48], by l up to 12" for every w of the interval."""
    wq = Fraction(1, 48)
    # minimal l at w = 1/48, exact norms
    s48 = fam.at(wq)
    b48 = s48.difference(2)
    nl = [(ell, norms.norm_exact(b48, ell)) for ell in range(1, 14)]
    lmin = next((ell for ell, v in nl if v < 1), None)
    if lmin is not None:
        ctx.write_json(_cert_path("tension_w1_48_C2"), _smooth_cert(s48, 2, lmin, dict(nl)[lmin],
                                                                  f"DFH eq. (6) at w = 1/48 is C^2: N_{lmin}(b_2) = {dict(nl)[lmin]} < 1"))
    if lmin is not None and lmin > 1:  # the ledger row also says N_(lmin-1) >= 1: its own certificate
        ctx.write_json(_cert_path(f"tension_w1_48_N{lmin - 1}"), _norm_cert(s48, 2, lmin - 1, dict(nl)[lmin - 1],
                                                                         f"DFH eq. (6) at w = 1/48: N_{lmin - 1}(b_2) = {dict(nl)[lmin - 1]}"))
    _write_table(ctx, "dfh2005_w1_48_norms", ["ell", "N_ell_exact", "N_ell_decimal", "less_than_one"],
                 [[ell, fmt_rational(v), fmt_decimal(v, 12), v < 1] for ell, v in nl],
                 "DFH eq. (6) at w = 1/48: exact N_l(b_2), l = 1..13.",
                 tex_header=["l", "N_l (12 digits)", "< 1"], tex_rows=[[ell, fmt_decimal(v, 12), "yes" if v < 1 else "no"] for ell, v in nl])
    add(Claim(PAPER, "w1_48-min-ell", "§4", "at w = 1/48 the C^2 proof needs l = 12 (\"l up to 12\")", "l up to 12",
              f"minimal l = {lmin}: N_{lmin} = {fmt_decimal(dict(nl)[lmin], 12)} < 1; N_{lmin - 1} = {fmt_decimal(dict(nl)[lmin - 1], 12)} >= 1" if lmin else "not certified with l <= 13",
              "reproduced" if lmin == 12 else ("improved" if lmin is not None and lmin < 12 else "differs"),
              (_cert_path("tension_w1_48_C2") + (f"; {_cert_path(f'tension_w1_48_N{lmin - 1}')}" if lmin > 1 else "")) if lmin else "dfh2005_w1_48_norms.csv",
              "every N_l for l < 12: dfh2005_w1_48_norms.csv (exact rationals)" if lmin else ""))
    tension = _tension_available()
    if tension is None:
        add(Claim(PAPER, "C2-range", "§4", "C^2 for every w in (0, 1/48], by l up to 12", "(0, 1/48]", "tension engine not available in this build",
                  "unverifiable", "", "subdivcert.tension missing: the whole-interval proof was skipped"))
        return
    window = (Fraction(0), Fraction(1, 32))
    res = {}
    table = []
    for ell in range(2, 14):
        r = tension.certify_range(fam, 2, ell, window)
        res[ell] = r
        rec = r.record()  # the engine closes the w = 0 end itself (degenerate: N_l(b_2(0)) = 1, Chaikin)
        ctx.write_json(_cert_path(f"tension_C2_l{ell}"), rec)
        comps = r.components
        if len(comps) != 1:
            table.append([ell, r.kind, len(comps), "", "", "", "", "", "", ""])
            continue
        c = comps[0]
        up = c.upper
        ex = up.exact
        lo_e, hi_e = (ex.isolating if ex is not None else (up.t_in, up.t_out))
        table.append([ell, r.kind, 1, fmt_rational(c.lower.t_in), fmt_rational(min(lo_e, hi_e)), fmt_rational(max(lo_e, hi_e)),
                      ex.decimal if ex is not None else fmt_decimal(up.t_in, 15, "down"),
                      "" if ex is None else " ".join(map(str, ex.defining_poly)), c.lower.type, fmt_rational(c.lower.t_out)])
    header = ["ell", "kind", "components", "lower_t_in", "upper_end_lo", "upper_end_hi", "upper_end_decimal", "upper_end_defining_poly",
              "lower_end", "lower_t_out"]
    _write_table(ctx, "dfh2005_c2_range", header, table,
                 "DFH eq. (6): the certified C^2 range for each l (tension engine; upper end as rational enclosure or exact algebraic number).",
                 tex_header=["l", "lower t_in", "upper end (certified)"], tex_rows=[[t[0], fmt_decimal(Fraction(t[3]), 3) if t[3] else "", t[6]] for t in table])
    # cover of (0, 1/48]: (0, end2) exactly from the l = 2 analysis, and the l-ranges
    ups = {}
    for ell, r in res.items():
        if len(r.components) == 1:
            c = r.components[0]
            ups[ell] = (c.lower.t_in, c.upper.t_in)  # proved: N_l < 1 on [lower.t_in, upper.t_in]
            if c.upper.exact is not None:  # the exact end's 20-digit decimal, truncated toward the inside
                ups[ell] = (c.lower.t_in, max(c.upper.t_in, Fraction(c.upper.exact.decimal)))
    need = []
    prev = None
    for ell in sorted(ups):
        lo_t, hi_t = ups[ell]
        need.append([ell, fmt_decimal(prev if prev is not None else 0, 12), fmt_decimal(hi_t, 12, "down")])
        prev = hi_t
    _write_table(ctx, "dfh2005_c2_ell_needed", ["ell", "from_w", "to_w_certified"], need,
                 "DFH eq. (6): the smallest l that certifies C^2 on each sub-interval of w (l-ranges are nested here).")
    e2f = Fraction(sympy.nsimplify(sympy.floor(end2 * 10 ** 15)) / 10 ** 15) if end2 is not None else Fraction(0)
    covering = [ell for ell in sorted(ups) if ell <= 12 and ups[ell][0] < e2f and ups[ell][1] >= wq]
    nested = all(ups[a][1] <= ups[b][1] for a, b in zip(sorted(ups), sorted(ups)[1:]))
    add(Claim(PAPER, "C2-range", "§4", "C^2 for every w in (0, 1/48], by l up to 12", "(0, 1/48], l <= 12",
              f"proved: C^2 for w in (0, {fmt_decimal(ups[covering[0]][1], 12, 'down')}] (l = {covering[0]})" if covering else "not covered",
              "reproduced" if covering and covering[0] == 12 else ("improved" if covering else "differs"),
              _cert_path(f"tension_C2_l{covering[0]}") if covering else "dfh2005_c2_range.csv",
              (f"by l = {covering[0]} alone: a cover certificate from {fmt_decimal(ups[covering[0]][0], 3)} with a degenerate end at 0 "
               f"(N_l(b_2(0)) = 1 and the class sums decrease); independently (0, (sqrt 6-1)/80) by l = 2 (exact analysis and "
               f"certificate); the ranges are nested in l: {nested}; " if covering else "")
              + "whole-interval proof: rigorous Taylor/ball bounds of N_l on every cover interval (checker re-proves); near w -> 0 the exact l = 2 analysis"))
    for ell in sorted(ups):
        rows.append([f"C2_range_l{ell}_upper", fmt_decimal(ups[ell][1], 15, "down")])
    best = max(ups[ell][1] for ell in ups)
    shared["c2_certified_upper"] = best
    add(Claim(PAPER, "C2-largest-w", "§4", "the largest w certified C^2 with l <= 13 (the paper's range ends at 1/48)", "1/48",
              f"{fmt_decimal(best, 12, 'down')} (l = 13)", "improved" if best > wq else "reproduced", "dfh2005_c2_range.csv",
              "the C^2 range extends beyond 1/48 (certified upper ends per l in dfh2005_c2_range.csv)"))


# ---------------------------------------------------------------- tightness
def tightness_symbolic() -> dict:
    """M_w, its eigenvectors, phi_w(i - 1/2) (i = -3..3) and T(w), symbolically (SymPy), with an independent check.

    Eigenvector path: the fine indices -2..3 depend only on the coarse -2..3
    (the invariant neighbourhood of 0); with the left eigenvector ``x~``
    (``x~ M = x~``, ``x~ . 1 = 1``) the limit at 0 is ``x~ . f^k_{-2..3}`` at any
    level k, so ``phi(i - 1/2) = x~ . (S delta)_{2i-3..2i+2} = sum_r x~_r a_{2i-3+r}``.
    Independent path: the integer values ``v = A v, sum v = 1`` (``A_{jk} = a_{2j-k}``)
    solved symbolically in w, then one refinement step ``phi(i-1/2) = sum_n a_n phi(2i-1-n)``.
    """
    fam = dfh_tension()
    a = _coeff_dict(_fam_sym(fam))
    idx = list(range(-2, 4))
    M = sympy.Matrix([[a.get(k - 2 * j, 0) for j in idx] for k in idx])
    ones = sympy.ones(6, 1)
    right_ok = sympy.simplify(M * ones - ones) == sympy.zeros(6, 1)
    ns = (M.T - sympy.eye(6)).nullspace()
    assert len(ns) == 1, "eigenvalue 1 of M_w^T not simple for generic w"
    v = ns[0]
    v = sympy.simplify(v / sum(v))
    phi_eig = {}
    for i in range(-3, 4):
        phi_eig[i] = sympy.factor(sympy.simplify(sum(v[r] * a.get(2 * i - 3 + r, 0) for r in range(6))))
    # independent
    lo, hi = -4, 3
    js = list(range(lo, hi + 1))
    vs = sympy.symbols(f"v0:{len(js)}")
    eqs = [sum(a.get(2 * j - k, 0) * vs[kk] for kk, k in enumerate(js)) - vs[jj] for jj, j in enumerate(js)] + [sum(vs) - 1]
    sol = sympy.solve(eqs, vs, dict=True)
    assert len(sol) == 1
    ival = {j: sympy.simplify(sol[0][vs[jj]]) for jj, j in enumerate(js)}
    phi_ind = {}
    for i in range(-3, 4):
        phi_ind[i] = sympy.factor(sympy.simplify(sum(c * ival.get(2 * i - 1 - n, 0) for n, c in a.items())))
    agree = all(sympy.simplify(phi_eig[i] - phi_ind[i]) == 0 for i in phi_eig)
    T_full = sum((phi_eig[i] - (1 if i == 0 else 0)) ** 2 for i in range(-3, 4))
    T_folded = (phi_eig[0] - 1) ** 2 + 2 * sum(phi_eig[i] ** 2 for i in (1, 2, 3))
    T = sympy.factor(sympy.simplify(T_full))
    return {"M": M, "M_ok": sympy.simplify(M - PUB_MW) == sympy.zeros(6, 6), "right_ok": right_ok, "left": v,
            "phi": phi_eig, "phi_independent": phi_ind, "agree": agree, "integer_values": ival, "phi0": ival[0],
            "T": T, "T_folded_ok": sympy.simplify(T_full - T_folded) == 0}


def wstar_exact(T, window=(Fraction(0), Fraction(1, 48))) -> dict:
    """The minimiser of T on the window: exact critical points, endpoint comparison, rigorous enclosures.

    Proof: T is a rational function without poles on the window (denominator
    ``(8w-1)^2``, zero only at 1/8); a minimum on the compact window is at an
    endpoint or at a real root of the numerator of T'.  Each such root is
    isolated in a rational interval (exact sign change + arb root count of the
    irreducible factor), T is enclosed there with arb balls, and compared with
    the exact endpoint values.
    """
    num, den = sympy.fraction(sympy.together(sympy.diff(T, W)))
    num = sympy.Poly(sympy.expand(num), W)
    wlo, whi = window
    cands = []
    for fac, _m in sympy.factor_list(num)[1]:
        fp = sympy.Poly(fac, W)
        if fp.degree() < 1:
            continue
        ints = [int(c) for c in reversed(fp.all_coeffs())]
        fz = flint.fmpz_poly(ints)
        for r, _mult in fz.complex_roots():
            if not r.imag.is_zero():
                continue
            x = r.real
            rlo, rhi = _arb_ball(x)
            if rhi < wlo or rlo > whi:
                continue
            cands.append((fp, ints, rlo, rhi))
    crit = []
    for fp, ints, rlo, rhi in cands:
        ilo, ihi = isolate_root(ints, rlo, rhi, Fraction(1, 10 ** 36))
        if not (wlo < ilo and ihi < whi):
            continue
        crit.append({"poly": fp, "ints": ints, "isolating": (ilo, ihi)})
    ends = {str(wlo): sympy.Rational(T.subs(W, sympy.Rational(wlo.numerator, wlo.denominator))),
            str(whi): sympy.Rational(T.subs(W, sympy.Rational(whi.numerator, whi.denominator)))}
    best = None
    for c in crit:
        tb = _enclose(T, *c["isolating"])
        c["T_ball"] = tb
        if best is None or tb.upper() < best["T_ball"].lower():
            best = c
    proved = best is not None
    if proved:
        ub = best["T_ball"]
        for val in ends.values():
            proved = proved and bool(ub < flint.arb(flint.fmpq(int(val.p), int(val.q))))
        for c in crit:
            if c is not best:
                proved = proved and bool(ub < c["T_ball"])
    return {"critical": crit, "best": best, "endpoints": ends, "proved_global_min": proved}


def _arb_ball(x) -> tuple[Fraction, Fraction]:
    """The arb ball widened (x2 + 1e-40): a search interval for the exact sign-change test."""
    lo, hi = arb_interval(x)
    rad = (hi - lo) + Fraction(1, 10 ** 40)
    return lo - rad / 2, hi + rad / 2


def _enclose(expr, lo: Fraction, hi: Fraction):
    """Rigorous arb enclosure of a rational function of w over [lo, hi] (Horner in arb, 300 bits)."""
    num, den = sympy.fraction(sympy.together(expr))
    old = flint.ctx.prec
    flint.ctx.prec = 300
    try:
        x = flint.arb(flint.fmpq(lo.numerator, lo.denominator)).union(flint.arb(flint.fmpq(hi.numerator, hi.denominator)))

        def ev(p):
            p = sympy.Poly(sympy.expand(p), W)
            v = flint.arb(0)
            for c in p.all_coeffs():
                c = sympy.Rational(c)
                v = v * x + flint.fmpq(int(c.p), int(c.q))
            return v

        return ev(num) / ev(den)
    finally:
        flint.ctx.prec = old


def _ball_fraction(b) -> tuple[Fraction, Fraction]:
    return arb_interval(b)


def _tightness(ctx, add, shared=None):
    ts = tightness_symbolic()
    add(Claim(PAPER, "Mw", "§4, p. 6", "the 6x6 block M_w of the subdivision matrix", "as printed (rows: even/odd rules, shifted)",
              "rows = fine indices -2..3, columns = coarse -2..3 of our subdivision matrix", "reproduced" if ts["M_ok"] else "differs",
              "dfh2005_tightness.csv#Mw"))
    v = ts["left"]
    al, be, ga = v[0], v[1], v[2]
    ok_ev = (ts["right_ok"] and sympy.simplify(al - PUB_ALPHA) == 0 and sympy.simplify(be - PUB_BETA) == 0 and sympy.simplify(ga - PUB_GAMMA) == 0
             and sympy.simplify(v[5] - al) == 0 and sympy.simplify(v[4] - be) == 0 and sympy.simplify(v[3] - ga) == 0)
    add(Claim(PAPER, "eigvec", "§4, p. 6", "eigenvalue-1 eigenvectors: right (1,...,1), left (alpha, beta, gamma, gamma, beta, alpha)",
              f"alpha = {PUB_ALPHA}, beta = {PUB_BETA}, gamma = {PUB_GAMMA}",
              f"alpha = {sympy.factor(al)}, beta = {sympy.factor(be)}, gamma = {sympy.factor(ga)} (normalised x~ . 1 = 1)",
              "reproduced" if ok_ev else "differs", "dfh2005_tightness.csv#eigvec", f"also phi_w(0) = gamma from the integer eigenproblem: {sympy.simplify(ts['phi0'] - ga) == 0}"))
    phi = ts["phi"]
    # a third computation: the core's exact dyadic values (limitfn) at rational w
    from ..limitfn import values_exact

    fam = dfh_tension()
    core_ok = True
    for wq in (Fraction(1, 128), Fraction(1, 100), Fraction(1, 48), Fraction(1, 60)):
        g = values_exact(fam.at(wq), 1)
        for i in range(-3, 4):
            core_ok = core_ok and g.at(Fraction(2 * i - 1, 2)) == Fraction(str(sympy.Rational(phi[i].subs(W, sympy.Rational(wq.numerator, wq.denominator)))))
    ts["agree_core"] = core_ok
    names = {-1: "phi(-1/2)", 1: "phi(1/2)", 3: "phi(3/2)", 5: "phi(5/2)"}
    keys = {-1: 0, 1: 1, 3: 2, 5: 3}
    rows = []
    for k2, i in keys.items():
        ours = phi[i]
        pub = PUB_PHI[k2]
        same = sympy.simplify(ours - pub) == 0
        ev_note = ""
        if not same:
            # which form do the numbers support?  compare both with the independent exact values at w = 1/128
            w0 = R(1, 128)
            ind = ts["phi_independent"][i].subs(W, w0)
            pv = pub.subs(W, w0)
            printed_table = PUB_TABLE["1/128"][list(keys).index(k2)]
            ev_note = (f"at w = 1/128 ours = {ind} = {sympy.N(ind, 10)} (independent integer-eigenproblem value), printed formula gives {pv} = {sympy.N(pv, 10)}; "
                       f"the paper's own table prints {printed_table}: the numbers support ours; printed - ours = {sympy.factor(sympy.simplify(pub - ours))}")
        add(Claim(PAPER, f"phi-formula-{names[k2]}", "§4, p. 6", f"{names[k2].replace('phi', 'phi_w')} as a rational function of w",
                  str(pub), str(ours), "reproduced" if same else "differs", "dfh2005_tightness.csv#phi",
                  ("eigenvector formula and the independent integer-eigenproblem computation agree symbolically: " + str(ts["agree"])
                   + f"; and equal limitfn.values_exact at w = 1/128, 1/100, 1/60, 1/48: {ts['agree_core']}") + ("; " + ev_note if ev_note else "")))
        rows.append([names[k2], str(ours), str(pub), same])
    T = ts["T"]
    add(Claim(PAPER, "T-def", "§4, p. 6", "T(w) = sum (phi(i-1/2) - delta)^2 = (phi(-1/2)-1)^2 + 2 sum_{i=1..3} phi(i-1/2)^2",
              "the folded form", f"T(w) = {T}", "reproduced" if ts["T_folded_ok"] else "differs", "dfh2005_tightness.csv#T",
              "the folded form uses the symmetry phi(-1/2-k) = phi(-1/2+k) (mask symmetric about -1/2); checked against the full 7-term sum"))
    # w*
    ws = wstar_exact(T)
    _tight_scheme_claims(ctx, add, ws)
    best = ws["best"]
    ilo, ihi = best["isolating"]
    mp = best["poly"].as_expr()
    digits30 = _decimal_digits_common(ilo, ihi, 30)
    with mpmath.workdps(60):
        f = sympy.lambdify(W, mp, "mpmath")
        wdisp = mpmath.findroot(f, mpmath.mpf(ilo.numerator) / ilo.denominator)
    ok_w = abs(ilo - Fraction(PUB_WSTAR)) <= HALF_ULP6
    # the same minimiser on our whole certified C^2 range [0, w_13] (beyond the paper's 1/48)
    wbig = (shared or {}).get("c2_certified_upper")
    ws_big = wstar_exact(T, (Fraction(0), wbig)) if wbig is not None else None
    big_ok = ws_big is not None and ws_big["proved_global_min"] and ws_big["best"]["isolating"][0] <= ihi and ilo <= ws_big["best"]["isolating"][1]
    add(Claim(PAPER, "wstar", "§4, p. 6", "the global minimum of T is at w* ~ 0.013723", "0.013723",
              f"w* = {digits30}... (30 correct digits), the root of {sympy.factor(mp)} in a rational isolating interval of width < 1e-36 "
              f"(dfh2005_wstar.json); global minimum of T on [0, 1/48] proved: {ws['proved_global_min']}"
              + (f"; also on our certified C^2 range [0, {fmt_decimal(wbig, 8, 'down')}]: {big_ok}" if wbig is not None else ""),
              "reproduced" if ok_w and ws["proved_global_min"] else "differs", "dfh2005_wstar.json",
              "exact: T' numerator factored over Q; real roots in the window isolated (sign change, exact bisection to 1e-36); "
              "T enclosed on each isolating interval (arb, 300 bits) and compared with T(0), T(1/48) exactly"))
    ctx.write_text("dfh2005_wstar.json", _json({
        "claim": "w* minimises T on [0, 1/48] (the certified C^2 range closure)",
        "minimal_polynomial": [str(c) for c in reversed(best["poly"].all_coeffs())],
        "isolating": [fmt_rational(ilo), fmt_rational(ihi)], "decimal_30": digits30, "decimal_estimate": mpmath.nstr(wdisp, 40),
        "T_at_wstar_ball": str(best["T_ball"]), "T_endpoints": {k: str(v) for k, v in ws["endpoints"].items()},
        "other_critical_points": [[fmt_rational(c["isolating"][0]), fmt_rational(c["isolating"][1])] for c in ws["critical"] if c is not best],
        "proved_global_min": ws["proved_global_min"]}))
    # the table
    trows, tex = [], []
    for label, wv in (("0", (Fraction(0), Fraction(0))), ("1/128", (Fraction(1, 128), Fraction(1, 128))), ("w*", (ilo, ihi))):
        exprs = [phi[0], phi[1], phi[2], phi[3], T]
        pub = PUB_TABLE[label]
        cells, statuses = [], []
        for e, p in zip(exprs, pub):
            if wv[0] == wv[1]:
                x = Fraction(str(sympy.Rational(e.subs(W, sympy.Rational(wv[0].numerator, wv[0].denominator)))))
                lo_v = hi_v = x
            else:
                lo_v, hi_v = _ball_fraction(_enclose(e, *wv))
            pv = Fraction(p)
            ok = pv - HALF_ULP6 <= lo_v and hi_v <= pv + HALF_ULP6
            # the printed 6-decimal rounding of our value (exact for rationals, certified when the ball decides it)
            r_lo, r_hi = fmt_decimal(lo_v, 6, "nearest") if lo_v else "0", fmt_decimal(hi_v, 6, "nearest") if hi_v else "0"
            ours6 = _six(lo_v) if _six(lo_v) == _six(hi_v) else f"[{_six(lo_v)}, {_six(hi_v)}]"
            cells.append(ours6)
            statuses.append(ok)
            trows.append([label, ["phi(-1/2)", "phi(1/2)", "phi(3/2)", "phi(5/2)", "T"][len(cells) - 1], p, ours6,
                          fmt_rational(lo_v) if lo_v == hi_v else f"[{fmt_decimal(lo_v, 20, 'down')}, {fmt_decimal(hi_v, 20, 'up')}]", ok])
        tex.append([label] + [f"{c} ({p})" if c != _norm6(p) else c for c, p in zip(cells, pub)])
        bad = [n for n, s in zip(["phi(-1/2)", "phi(1/2)", "phi(3/2)", "phi(5/2)", "T"], statuses) if not s]
        add(Claim(PAPER, f"table-w={label}", "§4, table p. 6", f"phi_w at half-integers and T(w) for w = {label}", ", ".join(pub), ", ".join(cells),
                  "reproduced" if not bad else "differs", f"dfh2005_tightness_table.csv#w={label}",
                  "tolerance: half a unit in the printed 6th decimal (a correctly rounded 6-decimal value is within 5e-7); "
                  + ("all entries within" if not bad else f"outside tolerance: {bad}")))
    _write_table(ctx, "dfh2005_tightness_table", ["w", "quantity", "published", "ours_6dp", "ours_exact_or_enclosure", "within_half_ulp"], trows,
                 "DFH §4 table regenerated: phi_w at half-integers and T(w) (exact rationals; certified enclosures at w*).",
                 tex_header=["w", "phi(-1/2)", "phi(1/2)", "phi(3/2)", "phi(5/2)", "T(w)"], tex_rows=tex)
    rows += [["M_ok", ts["M_ok"]], ["alpha", str(sympy.factor(al))], ["beta", str(sympy.factor(be))], ["gamma", str(sympy.factor(ga))],
             ["T", str(T)], ["wstar_poly", str(mp)], ["wstar_isolating", f"[{ilo}, {ihi}]"], ["wstar_30", digits30]]
    _write_table(ctx, "dfh2005_tightness", ["item", "ours", "published", "equal"], [r + [""] * (4 - len(r)) for r in rows],
                 "DFH §4 tightness: symbolic eigen-analysis and w*.")


def reproduction_in_w() -> dict:
    """Exact, symbolic in w: the degrees j for which one step of eq. (6) maps ``p(i - 1/2)`` to
    ``p(i/2 - 1/4)`` for ``p = x^j``, as the set of w where it holds (SymPy: the defect is a polynomial in w and i)."""
    fam = dfh_tension()
    a = _coeff_dict(_fam_sym(fam))
    tau = sympy.expand(sum(n * c for n, c in a.items()) / 2)
    i, x = sympy.symbols("i x")
    out = {"tau": tau}
    for j in range(0, 5):
        defect = []
        for e in (0, 1):
            lhs = sum(v * (i + sympy.Rational(e - m, 2) - R(1, 2)) ** j for m, v in a.items() if (e - m) % 2 == 0)
            rhs = ((2 * i + e) / sympy.Integer(2) - R(1, 4)) ** j
            defect += sympy.Poly(sympy.expand(lhs - rhs), i).all_coeffs()
        defect = [sympy.expand(d) for d in defect if sympy.expand(d) != 0]
        if not defect:
            out[j] = "all w"
        else:
            sols = sympy.solve(defect, W, dict=True)
            out[j] = [sympy.nsimplify(sd[W]) for sd in sols] if sols else []
    return out


def _tight_scheme_claims(ctx, add, ws):
    """§4: 'Like the scheme (1), it has support size 7, but its accuracy is only O(h^2) as for Chaikin's scheme.'"""
    rep = reproduction_in_w()
    ok = rep["tau"] == R(-1, 2) and rep[0] == "all w" and rep[1] == "all w" and rep[2] == [R(1, 128)] and rep[3] == [R(1, 128)] and rep[4] == []
    wq = Fraction(1372292920876826, 10 ** 17)  # a rational next to w* for the illustration (w* itself is irrational)
    st = convergence_study(dfh_tension().at(wq), "sin", ks=(2, 3, 4, 5, 6), tau=Fraction(-1, 2), expected_order=2)
    ctx.write_table("dfh2005_tight_convergence", st.csv_header, st.rows())
    add(Claim(PAPER, "tight-order", "§4, p. 6", "the tight scheme has support size 7 and accuracy only O(h^2)", "support size 7; O(h^2)",
              f"support [-4, 3] (size 7) for every w != 0; reproduction (tau = -1/2) of x^0, x^1 for all w, of x^2 and x^3 only at w = {rep[2]}, of x^4 never: "
              f"so order 2 at w* (irrational, != 1/128); fitted order {st.fitted_order:.3f} at w = {wq} [estimate]",
              "reproduced" if ok and abs(st.fitted_order - 2) < 0.05 else "differs", "dfh2005_tight_convergence.csv",
              "exact: the step-identity defect for x^j is a polynomial in (i, w); its coefficients vanish simultaneously only at the listed w"))


def _comparisons(ctx, add):
    """§1/§6: the statements about the classical (DD) four-point scheme, Chaikin, and the DD 2n-point supports."""
    from ..families import deslauriers_dubuc

    dd4 = deslauriers_dubuc(2)
    c1 = certify_smoothness(dd4, 1, 8)
    hb = holder_bounds(dd4, ell_max=8)
    not_c2 = hb.upper is not None and hb.upper.boundary and hb.upper.gamma == 1
    rd = reproduction_degree(dd4)
    if c1 is not None:
        ctx.write_json(_cert_path("dd4_C1"), c1.record())
    add(Claim(PAPER, "dd4-classical", "§1", "the classical four-point scheme (DGL w = 1/16) is C^1, has approximation order 4 and support [-3, 3]",
              "C^1; order 4; support [-3, 3]",
              f"C^1 (N_{c1.ell}(b_1) = {c1.norm})" if c1 else "C^1 not certified",
              "reproduced" if c1 is not None and rd == 3 and dd4.support == (-3, 3) and not_c2 else "differs", _cert_path("dd4_C1"),
              f"not C^2 (Hölder upper bound 2, boundary eigenvalue argument); reproduction degree {rd}; "
              f"support [{dd4.support[0]}, {dd4.support[1]}] (subdivcert.holder, reproduction; not part of the certificate)"))
    ch = chaikin()
    cc = certify_smoothness(ch, 1, 4)
    if cc is not None:
        ctx.write_json(_cert_path("chaikin_C1"), cc.record())
    add(Claim(PAPER, "chaikin-C1", "§4", "Chaikin's scheme generates a C^1 quadratic spline", "C^1",
              f"C^1 (N_{cc.ell}(b_1) = {cc.norm})" if cc else "not certified",
              "reproduced" if cc is not None and ch.symbol == Laurent.one_plus_z(3).shift(-2) * Fraction(1, 4) else "differs", _cert_path("chaikin_C1"),
              "the mask is (1+z)^3/4 shifted: the quadratic B-spline (exact equality of symbols)"))
    sizes = [(n, dfh_2n_point(n).support, deslauriers_dubuc(n).support) for n in range(1, 11)]
    ok = all(a[1] - a[0] == 4 * n - 1 and b[1] - b[0] == 4 * n - 2 for n, a, b in sizes)
    add(Claim(PAPER, "support-sizes", "§6", "support size 4n - 1 (DFH 2n-point) vs 4n - 2 (DD 2n-point)", "4n-1 vs 4n-2",
              "; ".join(f"n={n}: {a[1] - a[0]} vs {b[1] - b[0]}" for n, a, b in sizes), "reproduced" if ok else "differs", "dfh2005_sec5.csv"))


def _six(x: Fraction) -> str:
    if x == 0:
        return "0"
    with_sign = "-" if x < 0 else ""
    y = abs(x)
    q = (y * 10 ** 6 * 2 + 1) // 2  # round half up at 6 decimals
    q = int(q)
    s = f"{q // 10 ** 6}.{q % 10 ** 6:06d}"
    return (with_sign + s) if q else "0.000000"


def _norm6(p: str) -> str:
    return p if p == "0" else _six(Fraction(p))


# ---------------------------------------------------------------- §5
def _sec5_task(n: int) -> dict:
    s = dfh_2n_point(n)
    t = sympy.Symbol("t")
    nodes = list(range(-n + 1, n + 1))
    fs = sympy.symbols(f"f0:{2 * n}")
    p = sympy.interpolate(list(zip(nodes, fs)), t)
    mask_ok = True
    for x, e in ((R(1, 4), 0), (R(3, 4), 1)):
        ex = sympy.expand(p.subs(t, x))
        for node, f in zip(nodes, fs):
            c = ex.coeff(f)
            mask_ok = mask_ok and Fraction(str(c)) == s.symbol.coeff(e - 2 * node)
    rd = reproduction_degree(s)
    tau = parametrization_shift(s)
    st = convergence_study(s, "sin", ks=(2, 3, 4, 5), tau=tau, expected_order=2 * n, dps=max(60, 4 * n + 40))
    hb = holder_bounds(s)
    lb16 = hb.lower if hb.lower is None or hb.lower.method == "norm" else lower_bound(s, 16)
    ext = None
    pv = Fraction(PUB_RH[n])
    if n >= 3 and hb.lower is not None and hb.lower.value < pv - Fraction(1, 200):
        b = s.difference(hb.lower.gamma)
        ell = max(e for e in range(16, EXT_ELL + 1) if norms.iterated_length(b, e) <= EXT_MAX_LENGTH)
        if ell > 16:
            ext = lower_bound(s, ell_max=ell, gammas=[hb.lower.gamma])
    return {"n": n, "scheme": s, "mask_ok": mask_ok, "rd": rd, "tau": tau, "support": s.support, "study": st, "holder": hb, "ext": ext, "lb16": lb16}


def _sec5(ctx, add, shared=None):
    results = ctx.map(_sec5_task, list(range(1, 11)))
    rows, hrows, tex, conv = [], [], [], []
    for r in results:
        n, s, hb = r["n"], r["scheme"], r["holder"]
        st = r["study"]
        conv += st.rows()
        add(Claim(PAPER, f"2n-mask-n{n}", "§5", f"the {2 * n}-point mask is degree-{2 * n - 1} Lagrange interpolation at 1/4 and 3/4",
                  "construction", f"SymPy interpolate == families.dfh_2n_point({n}): {r['mask_ok']}", "reproduced" if r["mask_ok"] else "differs",
                  "dfh2005_sec5.csv"))
        add(Claim(PAPER, f"2n-repro-n{n}", "§5", f"reproduction of polynomials of degree {2 * n - 1}", str(2 * n - 1),
                  f"{r['rd']} (tau = {r['tau']})", "reproduced" if r["rd"] == 2 * n - 1 else "differs", "dfh2005_sec5.csv",
                  "exact step identity for x^j, j <= 2n-1 (Conti-Hormann 2011)"))
        add(Claim(PAPER, f"2n-support-n{n}", "§5", "support of phi is [-2n, 2n-1]", f"[{-2 * n}, {2 * n - 1}]", f"[{s.support[0]}, {s.support[1]}]",
                  "reproduced" if s.support == (-2 * n, 2 * n - 1) else "differs", "dfh2005_sec5.csv"))
        fo = st.fitted_order
        add(Claim(PAPER, f"2n-order-n{n}", "§5", f"approximation order {2 * n}", str(2 * n), f"fitted {fo:.3f} [estimate]",
                  "reproduced" if abs(fo - 2 * n) < 0.1 else "differs", "dfh2005_sec5_convergence.csv"))
        lo = hb.lower
        up = hb.upper
        pub = PUB_RH[n]
        pv = Fraction(pub)
        half = Fraction(1, 200)  # printed to 2 decimals
        ext = (shared or {}).get("eq1_ext") if n == 2 else r.get("ext")
        if hb.exact is not None:  # an exact value (lower == upper as real numbers) is more than a lower bound
            status = "improved" if up.value >= pv - half else "differs"
        elif ext is not None and ext.value >= pv - half:
            status = "reproduced" if ext.value <= pv + half or n == 2 else "improved"
        elif lo.value >= pv - half:
            status = "reproduced" if lo.value <= pv + half else "improved"
        elif up is not None and up.value < pv - half:
            status = "differs"
        else:
            status = "unverifiable"
        certname = f"holder_2n_n{n}_lower"
        l16 = r["lb16"]  # the norm bound (l <= 16): its certificate is checkable; a polytope bound is recorded in dfh2005_holder.csv
        ctx.write_json(_cert_path(certname), _smooth_or_bound_cert(s, l16, f"DFH {2 * n}-point Hölder lower bound {l16.value} from N_{l16.ell}"))
        ours = (f"[{fmt_decimal(lo.value, 4 + len(str(int(lo.value))), 'down')}, {fmt_decimal(up.value, 4 + len(str(int(up.value))), 'up') if up else '?'}]"
                + (f", exact {hb.exact}" if hb.exact else "")
                + (f"; lower {fmt_decimal(ext.value, 5, 'down')} with l = {ext.ell}" if ext is not None else ""))
        ev = {"reproduced": ("our certified lower bound rounds to the printed value (tolerance: half a unit in the 2nd decimal)" if ext is None else
                             f"with l <= 16 our lower bound is {fmt_decimal(lo.value, 5, 'down')} < {pub}; with l = {ext.ell} "
                             f"(certified float enclosure N_{ext.ell}(b_{ext.gamma}) <= {fmt_decimal(ext.norm_bound, 8, 'up')}; no stdlib-checker certificate: "
                             f"too many coefficients) alpha >= {fmt_decimal(ext.value, 5, 'down')}, which rounds to (or exceeds) the printed {pub}"),
              "improved": (f"exact value {hb.exact}" + (f" = {closed_form_decimal(up, 12)}" if up.lam_exact is not None and not up.boundary else "")
                           + " (lower bound: " + ("invariant polytope of the transition matrices" if lo.method == "polytope" else "norms") + "; upper: spectral radius)"
                           if hb.exact else "our certified lower bound is larger than the printed one" if ext is None else
                           f"with l = {ext.ell} (certified float enclosure) our lower bound {fmt_decimal(ext.value, 5, 'down')} exceeds the printed one") + (
                  "; the printed 1 is a valid but weak lower bound: the quadratic B-spline is C^1 with Lipschitz derivative, exponent exactly 2" if n == 1 else ""),
              "unverifiable": "printed value lies strictly inside our certified interval [lower, upper]: consistent, not proved by norms with l <= 16",
              "differs": "printed lower bound exceeds our certified upper bound"}[status]
        # the Hölder interval comes from the norms *and* spectral radii (subdivcert.holder): the row cites the table;
        # the norm lower bound's certificate is named in the evidence
        add(Claim(PAPER, f"RH-n{n}", "§5, table", f"Hölder regularity lower bound R_H of the {2 * n}-point scheme", pub, ours, status,
                  f"dfh2005_holder.csv#n={n}", ev + f"; norm certificate {_cert_path(certname)}; lower ({lo.method}): gamma={lo.gamma}, l={lo.ell}; norms l<=16: {fmt_decimal(l16.value, 5, 'down')}; upper: "
                  + (f"gamma={up.gamma}, word {''.join(map(str, up.word))}" if up else hb.upper_reason)))
        k = lo.gamma
        # not C^(k+1): a certified upper bound below k+1, or the boundary argument at k+1 (which excludes C^(k+1) itself)
        exact_class = up is not None and (up.value < k + 1 or (up.boundary and up.gamma == k))
        add(Claim(PAPER, f"2n-class-n{n}", "§5", f"smoothness class of the {2 * n}-point scheme (implied by R_H)", f"C^{int(pv) if pv != int(pv) else int(pv)} (floor of R_H)" if n > 1 else "C^1",
                  f"C^{k}" + ((f" and not C^{k + 1} (upper bound {fmt_decimal(up.value, 6, 'up')} < {k + 1})" if up.value < k + 1 else
                              f" and not C^{k + 1} (boundary eigenvalue argument: phi^({k}) is not C^1)") if exact_class else ""),
                  ("improved" if exact_class else "reproduced") if k == int(pv) or (n == 1 and k == 1) else ("improved" if k > int(pv) else "differs"),
                  f"dfh2005_holder.csv#n={n}", f"C^k: N_l(b_k) < 1 ({_cert_path(certname)}); not C^(k+1): the certified Hölder upper bound is below k+1 — beyond the paper, which gives lower bounds only"
                  if exact_class else f"C^k: N_l(b_k) < 1 ({_cert_path(certname)})"))
        rows.append([n, s.support[0], s.support[1], r["rd"], str(r["tau"]), r["mask_ok"], f"{fo:.4f}", k, exact_class])
        hrows.append([n, pub, fmt_rational(lo.value), fmt_decimal(lo.value, 6, "down"), lo.method, fmt_decimal(l16.value, 6, "down"), l16.gamma, l16.ell, fmt_rational(l16.norm_bound),
                      fmt_decimal(ext.value, 6, "down") if ext else "", ext.ell if ext else "",
                      fmt_rational(up.value) if up else "", fmt_decimal(up.value, 6, "up") if up else "", "".join(map(str, up.word)) if up else "",
                      hb.exact or "", (up.closed_form or "") if up else "", status])
        tex.append([n, pub, fmt_decimal(lo.value, 6, "down") + (f" ({fmt_decimal(ext.value, 6, 'down')}, l={ext.ell})" if ext else ""),
                    fmt_decimal(up.value, 6, "up") if up else "?", hb.exact or (up.closed_form if up and up.closed_form else ""), f"C^{k}"])
    _write_table(ctx, "dfh2005_sec5", ["n", "support_lo", "support_hi", "reproduction_degree", "tau", "mask_is_lagrange", "fitted_order_estimate", "C_k", "not_C_k+1"],
                 rows, "DFH §5: the 2n-point schemes (exact properties; fitted order is an estimate).")
    _write_table(ctx, "dfh2005_holder", ["n", "published_RH", "lower", "lower_decimal", "lower_method", "lower_norm_l16_decimal", "lower_norm_gamma", "lower_norm_ell", "lower_norm_bound",
                                         "lower_extended_decimal", "lower_extended_ell",
                                         "upper", "upper_decimal", "upper_word", "exact", "upper_closed_form", "status"], hrows,
                 "DFH §5: Hölder regularity of the 2n-point schemes, certified lower/upper bounds vs the published R_H.",
                 tex_header=["n", "published", "lower (certified, l<=16; extended)", "upper (certified)", "exact / upper closed form", "class"], tex_rows=tex)
    ctx.write_table("dfh2005_sec5_convergence", results[0]["study"].csv_header, conv)
