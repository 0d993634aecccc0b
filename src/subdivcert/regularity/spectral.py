"""The spectral side: products of transition matrices, exact leading eigenvalues, Hölder upper bounds.

*Search (a speed-up, floats).*  :func:`search_words` ranks the simple words
(Lyndon words: primitive and lexicographically least among their rotations, so
no power or rotation of a shorter word is tried twice) of length at most
``max_word`` (default :data:`MAX_WORD` = 10, at least 8 as issue 10 asks) by the
estimate ``rho(T_w)^(1/|w|)`` (numpy).  It runs on the reduced system
``T_e(b_(k-1))`` (:mod:`.transitions`), whose dimension is ``k`` smaller than the
level-gamma one; the spectra correspond by ``lambda = 2^(-m|w|) mu``.

*Exact eigenvalues.*  :func:`exact_eigenvalues` factors the exact characteristic
polynomial of a rational matrix over Q (FLINT) and isolates every root of every
irreducible factor with arb (``fmpz_poly.complex_roots``, rigorous): a rational
isolating interval for a real root, a rational box for a complex one.  A root of
a linear factor is the rational itself (compared with the ball's exact ends:
:func:`rational_root_in`).

*The upper bound* (the argument of Daubechies–Lagarias 1992, *Two-scale difference
equations II*, SIAM J. Math. Anal. 23:1031–1079, and Rioul 1992, *Simple regularity
criteria for subdivision schemes*, SIAM J. Math. Anal. 23:1544–1576, made
self-contained so that no stability assumption is imported; the one hypothesis the
argument needs, injectivity, is *checked exactly*):
    Fix ``gamma`` with ``S`` certified ``C^gamma``.  On the window of ``[0, L]``
    (``L = 2``) the transition matrices ``T_e`` of ``b_gamma`` map the scaled
    differences ``u = 2^(gamma k) Delta^(gamma+1) F`` of one level to the next.
    *Injectivity* (:func:`.transitions.injective`): ``u -> g_u^(gamma)`` mod constants
    is injective on ``[0, L]``, so ``osc_[0,L] g_u^(gamma)`` is a norm on ``u``.
    *Conclusion.*  For every eigenvalue ``lambda`` of ``T_w`` (real or complex: start
    from the real part of an eigenvector) ``osc phi-data^(gamma)`` on the ``j``-th
    nested interval is ``>= c |lambda|^j`` while its length is ``2^(-j|w|) L``; so if
    ``|lambda| > 2^-|w|`` then ``alpha <= gamma - log2|lambda| / |w|``.
    *Boundary case* ``lambda = +-2^-|w|`` (B-splines, Chaikin, DD 4-point):
    ``alpha <= gamma + 1`` provided (for ``+``) the eigenvector's ``g`` is not a
    polynomial of degree ``<= gamma+1`` on ``[0, L]`` (exact ``(gamma+2)``-th
    differences), since ``C^(gamma+1)`` would force ``g^(gamma)`` to be linear; or
    ``lambda`` has a Jordan block (``nullity (T_w - lambda)^2 > nullity (T_w - lambda)``),
    since then ``2^(j|w|) osc`` grows like ``j`` while ``C^(gamma+1)`` keeps it bounded
    (DD 4-point: the classical ``|x log x|`` behaviour).  Only ``alpha <= gamma+1`` is
    claimed there; whether ``gamma + 1`` is attained is a separate statement
    (:mod:`.holder`).
    The bound uses a proved lower end of ``|lambda|``, and ``upper = gamma + p/q``
    with ``2^(p |w|) |lambda|_lo^q >= 1`` checked in exact integer arithmetic
    (``q <= 10^5``, within about 1e-9 of the real bound: :func:`.rationals.tight_above_log`).
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Optional

import flint
import numpy as np

from ..certificates import FORMAT, fmt_decimal, fmt_rational, scheme_record
from ..laurent import to_fmpq, to_fraction
from ..schemes import Scheme
from .rationals import arb_interval, arb_lower, int_poly, mat, nullspace, round_dyadic, tight_above_log
from .transitions import Transition, g_matrix, injective, transition_matrices, word_product

MAX_WORD = 10  # longest word of the float search (simple words only)
ISOLATE_PREC = 212  # arb precision (bits) of the isolating intervals

THEOREM_UPPER = ("Daubechies-Lagarias 1992 / Rioul 1992, argument made explicit in subdivcert.regularity.spectral: "
                 "if S is C^gamma and u -> g_u^(gamma) is injective mod constants on [0,L] (checked exactly), then "
                 "alpha <= gamma - log2|lambda|/|w| for every eigenvalue lambda of a product T_w of transition matrices "
                 "with |lambda| > 2^-|w|; alpha <= gamma+1 at |lambda| = 2^-|w| under the non-polynomial or Jordan check")


# ------------------------------------------------------------------ words (float search)
def simple_words(max_len: int, letters: int = 2):
    """Lyndon words over ``range(letters)`` of length ``1..max_len`` (Duval's algorithm), shortest first."""
    out = []
    w = [-1]
    while w:
        w[-1] += 1
        if len(w) <= max_len:
            out.append(tuple(w))
        m = len(w)
        while len(w) < max_len:
            w.append(w[len(w) - m])
        while w and w[-1] == letters - 1:
            w.pop()
    out.sort(key=lambda t: (len(t), t))
    return out


def float_matrices(B) -> list[np.ndarray]:
    return [np.array([[float(M[i, j]) for j in range(M.ncols())] for i in range(M.nrows())]) for M in B]


def search_words(B, max_word: int = MAX_WORD, top: int = 3, letters: Optional[int] = None, ties: bool = False) -> list[tuple[float, tuple]]:
    """ESTIMATE: the simple words with the largest ``rho(T_w)^(1/|w|)`` (numpy eigvals), best first, distinct values
    (``ties``: also every other word within a relative 1e-9 of the best one, e.g. the mirror image ``1`` of ``0``)."""
    mats = float_matrices(B)
    n = mats[0].shape[0] if mats else 0
    if n == 0:
        return []
    letters = len(mats) if letters is None else letters
    cache = {(): np.eye(n)}
    best = []
    for w in simple_words(max_word, letters):
        P = mats[w[-1]] @ cache[w[:-1]] if w[:-1] in cache else _fprod(mats, w)
        cache[w] = P
        r = float(max(abs(np.linalg.eigvals(P))))
        best.append((r ** (1.0 / len(w)), w))
    best.sort(key=lambda t: (-round(t[0], 10), len(t[1]), t[1]))
    out, seen = [], set()
    for r, w in best:
        if ties and best and r >= best[0][0] * (1 - 1e-9):
            out.append((r, w))
            seen.add(round(r, 10))
            continue
        if round(r, 10) in seen:
            continue
        seen.add(round(r, 10))
        out.append((r, w))
        if len(out) >= top:
            break
    return out


def _fprod(mats, w):
    P = np.eye(mats[0].shape[0])
    for e in w:
        P = mats[e] @ P
    return P


def float_spectral_radius(B, max_word: int = MAX_WORD) -> tuple[float, tuple]:
    """ESTIMATE (the brute-force baseline): ``max_w rho(T_w)^(1/|w|)`` over the simple words, and the word."""
    r = search_words(B, max_word, top=1)
    return r[0] if r else (0.0, ())


# ------------------------------------------------------------------ exact eigenvalues
@dataclass(frozen=True)
class ExactEigenvalue:
    """An eigenvalue given exactly: a root of the irreducible ``poly`` (integer coefficients, low first),
    isolated by the rational ``interval`` (real root) or ``box`` (complex root, ``im > 0`` or its conjugate)."""

    poly: tuple  # ints, low first, primitive, irreducible over Q
    multiplicity: int  # of the factor in the characteristic polynomial
    interval: Optional[tuple]  # (lo, hi) rationals: the only root of poly in [lo, hi] (real root)
    box: Optional[tuple]  # ((re_lo, re_hi), (im_lo, im_hi)) rationals (complex root)
    abs_lower: Fraction  # proved |lambda| >= abs_lower
    abs_upper: Fraction  # proved |lambda| <= abs_upper
    estimate: complex

    @property
    def is_real(self) -> bool:
        return self.interval is not None

    @property
    def rational(self) -> Optional[Fraction]:
        if len(self.poly) == 2:
            return Fraction(-self.poly[0], self.poly[1])
        return None

    def describe(self) -> str:
        """A short text: the rational, or the defining polynomial with a decimal of the root (the exact
        isolating interval or box is in :meth:`record`)."""
        q = self.rational
        if q is not None:
            return str(q)
        if self.is_real:
            return f"the root {fmt_decimal(self.interval[0], 16, 'down')}... of {list(self.poly)}"
        return f"the complex root {self.estimate.real:.12g}{self.estimate.imag:+.12g}i of {list(self.poly)} (estimate; exact box in the record)"

    def record(self) -> dict:
        d = {"defining_poly": [str(c) for c in self.poly], "multiplicity": self.multiplicity,
             "abs_lower": fmt_rational(self.abs_lower), "abs_upper": fmt_rational(self.abs_upper),
             "abs_decimal": fmt_decimal(self.abs_lower, 15, "down"), "estimate": str(self.estimate)}
        if self.rational is not None:
            d["rational"] = fmt_rational(self.rational)
        if self.is_real:
            d["isolating"] = [fmt_rational(x) for x in self.interval]
        else:
            d["box"] = [[fmt_rational(x) for x in r] for r in self.box]
        return d


def rational_root_in(cp: "flint.fmpz_poly", r) -> Optional[Fraction]:
    """The rational root of ``cp`` inside the (isolating) ball ``r``, if there is one (exact: linear factors).

    Exact: every rational root ``q`` of ``cp`` is the root of a linear factor; ``q`` is compared with the
    ball's exact dyadic end points (:func:`arb_interval`) in rational arithmetic.  The ball isolates one
    root of ``cp`` (``fmpz_poly.complex_roots``), so a root ``q`` inside it is that root.  (Converting
    ``q`` to an arb ball instead fails for every non-dyadic ``q``: its ~1e-16 wide ball never fits inside
    the root's narrower one.)
    """
    if not r.imag.is_zero():
        return None
    lo, hi = arb_interval(r.real)
    _c, facs = cp.factor()
    for f, _e in facs:
        if f.degree() == 1:
            c = f.coeffs()
            root = Fraction(-int(c[0]), int(c[1]))
            if lo <= root <= hi:
                return root
    return None


def charpoly_int(P) -> "flint.fmpz_poly":
    """The primitive integer multiple of the exact characteristic polynomial of the rational matrix ``P``."""
    return int_poly([to_fraction(c) for c in P.charpoly().coeffs()])


def exact_eigenvalues(P) -> list[ExactEigenvalue]:
    """Every distinct eigenvalue of the rational matrix ``P`` exactly (module docstring), by decreasing modulus
    (one entry per conjugate pair: the root with positive imaginary part)."""
    cp = charpoly_int(P)
    out = []
    if cp.degree() <= 0:
        return out
    _c, facs = cp.factor()
    old = flint.ctx.prec
    flint.ctx.prec = ISOLATE_PREC
    try:
        for f, e in facs:
            poly = tuple(int(c) for c in f.coeffs())
            if poly[-1] < 0:
                poly = tuple(-c for c in poly)
            if f.degree() == 1:
                q = Fraction(-poly[0], poly[1])
                out.append(ExactEigenvalue(poly, e, (q, q), None, abs(q), abs(q), complex(float(q))))
                continue
            for r, _m in f.complex_roots():
                est = complex(float(r.real.mid()), float(r.imag.mid()))
                if r.imag.is_zero():
                    lo, hi = arb_interval(r.real)
                    if lo <= 0 <= hi:  # pragma: no cover - an irreducible f of degree > 1 has no root 0
                        raise AssertionError("isolating interval contains 0")
                    out.append(ExactEigenvalue(poly, e, (lo, hi), None, min(abs(lo), abs(hi)), max(abs(lo), abs(hi)), est))
                else:
                    if est.imag < 0:
                        continue
                    box = (arb_interval(r.real), arb_interval(r.imag))
                    out.append(ExactEigenvalue(poly, e, None, box, arb_lower(r.abs_lower()), arb_interval(r.abs_upper())[1], est))
    finally:
        flint.ctx.prec = old
    out.sort(key=lambda x: (-x.abs_lower, x.poly))
    return out


def leading_eigenvalue(P) -> Optional[ExactEigenvalue]:
    """The eigenvalue of largest proved lower modulus (None for a 0 x 0 or nilpotent matrix)."""
    ev = [x for x in exact_eigenvalues(P) if x.abs_upper > 0]
    return ev[0] if ev else None


# ------------------------------------------------------------------ upper bound
@dataclass(frozen=True)
class UpperBound:
    value: Fraction  # certified: alpha <= value
    gamma: int
    word: tuple
    lam_abs_lower: Fraction  # proved |lambda| >= this
    lam_estimate: complex
    charpoly: list  # integer coefficients (low first) of the characteristic polynomial (primitive)
    injective_level: int
    boundary: bool
    lam_exact: Optional[Fraction] = None  # when lambda is rational
    eigen: Optional[ExactEigenvalue] = None
    jordan: bool = False  # boundary case: proved by a Jordan block (else: sign or non-polynomial eigenvector)
    smooth_ell: Optional[int] = None  # C^gamma hypothesis: N_ell(b_gamma) < 1 (exact)

    @property
    def closed_form(self) -> Optional[str]:
        """The exact real number behind ``value``: ``gamma - log2|lambda|/|w|`` (lambda rational or algebraic)."""
        if self.boundary:
            return str(self.gamma + 1)
        m = len(self.word)
        if self.lam_exact is not None:
            return f"{self.gamma} - log2({abs(self.lam_exact)})" + (f"/{m}" if m > 1 else "")
        if self.eigen is not None:
            return f"{self.gamma} - log2|lambda|" + (f"/{m}" if m > 1 else "") + f", lambda = {self.eigen.describe()}"
        return None

    def record(self) -> dict:
        return {"value": fmt_rational(self.value), "value_decimal": fmt_decimal(self.value, 6, "up"), "gamma": self.gamma,
                "closed_form": self.closed_form,
                "word": "".join(map(str, self.word)), "word_length": len(self.word),
                "lambda_abs_lower": fmt_rational(self.lam_abs_lower), "lambda_estimate": str(self.lam_estimate),
                "lambda_exact": None if self.lam_exact is None else fmt_rational(self.lam_exact),
                "eigenvalue": None if self.eigen is None else self.eigen.record(),
                "charpoly": [str(c) for c in self.charpoly], "injective_level": self.injective_level,
                "boundary_case": self.boundary, "jordan_block": self.jordan, "theorem": THEOREM_UPPER}

    def certificate(self, scheme: Scheme) -> dict:
        """A ``spectral`` certificate (docs/certificates.md) for the stdlib checker."""
        rec = {"format": FORMAT, "kind": "spectral", "scheme": scheme_record(scheme), "gamma": self.gamma, "L": 2,
               "word": list(self.word), "injective_level": self.injective_level, "upper": fmt_rational(self.value),
               "smoothness": {"ell": self.smooth_ell},
               "claim": f"{scheme.name}: alpha <= {self.value} (= {self.closed_form}), from an eigenvalue of T_{''.join(map(str, self.word))} at gamma = {self.gamma}",
               "hypotheses": [THEOREM_UPPER]}
        if self.boundary:
            rec["boundary"] = {"lambda": fmt_rational(self.lam_exact), "jordan": self.jordan}
        else:
            e = self.eigen
            ev = {"defining_poly": [str(c) for c in e.poly]}
            if e.is_real:
                ev["isolating"] = [fmt_rational(x) for x in e.interval]
            else:
                ev["box"] = [[fmt_rational(x) for x in r] for r in e.box]
            rec["eigenvalue"] = ev
            rec["abs_lower"] = fmt_rational(self.lam_abs_lower)
        return rec


def certify_word(tr: Transition, w: tuple, inj_level: int) -> Optional[UpperBound]:
    """The upper bound from the eigenvalue of ``T_w`` of largest modulus, if ``|lambda| > 2^-|w|`` (else None)."""
    m = len(w)
    P = word_product(tr.B, w)
    lead = leading_eigenvalue(P)
    if lead is None:
        return None
    thr = Fraction(1, 2 ** m)
    lam_lo = lead.abs_lower
    if lam_lo <= thr:
        return None
    lam_lo_short = round_dyadic(lam_lo, up=False, bits=64)  # a shorter rational <= the proved bound
    beta = tight_above_log(lam_lo_short, m)
    return UpperBound(tr.gamma + beta, tr.gamma, tuple(w), lam_lo_short, lead.estimate, [int(c) for c in charpoly_int(P).coeffs()],
                      inj_level, False, lead.rational, lead)


def boundary_bound(tr: Transition, inj_level: int, max_word: int = 2) -> Optional[UpperBound]:
    """``alpha <= gamma + 1`` from an exact eigenvalue ``+-2^-|w|`` (see module docstring)."""
    for m in range(1, max_word + 1):
        for w in itertools.product(range(tr.L + 1), repeat=m):
            P = word_product(tr.B, w)
            cp = P.charpoly()
            for lam in (Fraction(1, 2 ** m), Fraction(-1, 2 ** m)):
                if cp(to_fmpq(lam)) != 0:
                    continue
                n = tr.dim
                E = P - flint.fmpq_mat(n, n, [to_fmpq(lam if i == j else 0) for i in range(n) for j in range(n)])
                basis = nullspace(E)
                jordan = len(nullspace(E * E)) > len(basis)
                if jordan or lam < 0:
                    ok = bool(basis)  # injectivity suffices (sign flip, or a Jordan chain: unbounded increments)
                else:
                    H = g_matrix(tr, max(inj_level, 2) + 1, tr.gamma + 2)
                    ok = False
                    for v in basis:
                        hv = H * mat([[x] for x in v])
                        if any(hv[i, 0] != 0 for i in range(hv.nrows())):
                            ok = True
                            break
                if ok:
                    return UpperBound(Fraction(tr.gamma + 1), tr.gamma, w, abs(lam), complex(float(lam)),
                                      [int(c) for c in charpoly_int(P).coeffs()], inj_level, True, lam, None, jordan)
    return None


def upper_bound(scheme: Scheme, gamma: int, max_word: int = 6, L: int = 2, certified_C_gamma: bool = False,
                words=None) -> tuple[Optional[UpperBound], str]:
    """Certified upper bound at this gamma, or (None, reason).

    Preconditions checked: ``C^gamma`` certified (exact norm, l <= 16; the ell is recorded for the
    certificate); injectivity (exact, dyadic levels 1..5).  ``words``: candidate words over ``{0, 1}``
    (from the reduced-system search); otherwise the simple words over the ``L + 1`` letters up to
    ``max_word`` are searched in floats.
    """
    from ..smoothness import certify

    sc = certify(scheme, gamma, 16)
    if sc is None and not certified_C_gamma:
        return None, f"C^{gamma} not certified (l <= 16)"
    tr = transition_matrices(scheme, gamma, L)
    if tr.dim == 0:
        return None, "no differences on the window (dim 0)"
    M = injective(tr)
    if M is None:
        return None, "injectivity of u -> g_u^(gamma) not proved (levels 1..5): unknown"
    cands = [w for w in words] if words is not None else [w for r, w in search_words(tr.B, max_word) if r > 0.5 + 1e-12]
    best = None
    seen = set()
    for w in cands:
        key = tuple(word_product(tr.B, w).charpoly().coeffs())
        if key in seen:  # same spectrum (e.g. the mirror word of a symmetric mask): same bound
            continue
        seen.add(key)
        ub = certify_word(tr, w, M)
        if ub is not None and (best is None or ub.value < best.value):
            best = ub
    if best is None:
        best = boundary_bound(tr, M)
        if best is None:
            return None, "no word with |lambda| > 2^-|w| and no boundary eigenvector"
        why = "boundary case"
    else:
        why = "ok"
    import dataclasses
    return dataclasses.replace(best, smooth_ell=None if sc is None else sc.ell), why
