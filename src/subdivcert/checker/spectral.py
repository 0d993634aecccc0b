"""Kind ``spectral``: a Hölder upper bound from an eigenvalue of a product of transition matrices (stdlib only).

Re-proved from the mask alone (``docs/certificates.md``):

* ``C^gamma``: ``N_ell(b_gamma) < 1`` exactly (``smoothness.ell``);
* injectivity: the ``(gamma+1)``-th differences of ``g_u = sum_(j in W) F_j phi(. - j)``
  (``Delta^(gamma+1) F = u``) at the points ``p / 2^M`` of ``[0, L]`` have full column
  rank (exact phi values, :mod:`.limitvalues`);
* the eigenvalue: ``defining_poly`` divides the exact characteristic polynomial of
  ``T_w(b_gamma)`` (window of ``[0, L]``); Sturm: exactly one root in ``isolating``,
  which excludes 0, so ``|lambda| >= abs_lower``; then ``2^(p |w|) abs_lower^q >= 1``
  for ``upper - gamma = p/q`` and ``abs_lower > 2^-|w|``;
* or, for ``boundary``: ``lambda = +-2^-|w|`` is an eigenvalue; a Jordan block
  (nullities of ``T_w - lambda`` and its square differ), or ``lambda < 0``, or an
  eigenvector whose ``g`` has a non-zero ``(gamma+2)``-th difference at level
  ``max(M, 2) + 1``; then ``upper == gamma + 1``.

A complex eigenvalue (``box``) is not re-proved by this version of the checker
(the certificate is rejected with that reason, never accepted unchecked).
"""
from __future__ import annotations

from fractions import Fraction
from math import comb

from . import linalg, parse, symbol, tpoly
from .expansion import DifferenceFamily
from .limitvalues import dyadic_values
from .polytope import MAX_EXP_DENOM
from .result import CertificateFormatError, Reject

MAX_WORD = 64
MAX_LEVEL = 8

H_UPPER = ("Daubechies-Lagarias 1992 / Rioul 1992, argument made explicit in subdivcert.regularity.spectral: if S is C^gamma and "
           "u -> g_u^(gamma) is injective mod constants on [0, L], then alpha <= gamma - log2|lambda|/|w| for every eigenvalue "
           "lambda of T_w with |lambda| > 2^-|w|, and alpha <= gamma + 1 at lambda = +-2^-|w| under the Jordan, sign or "
           "non-polynomial-eigenvector condition")
H_DYN = "Dyn 1992 Thm 3.4 / Dyn-Levin 2002 Cor. 4.11: N_l(b_gamma) < 1 implies C^gamma"
H_STURM = ("Sturm's theorem (Sturm 1829; Basu-Pollack-Roy Thm 2.50): sign variations of the Sturm sequence "
           "of a square-free polynomial count its distinct real roots")


def _diff_rows(n: int, order: int):
    return [[Fraction((-1) ** (order - (q - r)) * comb(order, q - r)) if 0 <= q - r <= order else Fraction(0) for q in range(n)]
            for r in range(n - order)]


def _right_inverse(n: int, order: int):
    """An ``n x (n - order)`` matrix R with ``D R = I`` for the ``order``-th backward differences D:
    F_0 = ... = F_(order-1) = 0 and forward substitution."""
    dim = n - order
    R = [[Fraction(0)] * dim for _ in range(n)]
    for col in range(dim):
        F = [Fraction(0)] * n
        for r in range(dim):  # row r: sum_t (-1)^(order-t) C(order,t) F_(r+t) = delta_(r,col)
            s = sum(((-1) ** (order - t)) * comb(order, t) * F[r + t] for t in range(order))
            F[r + order] = (Fraction(1) if r == col else Fraction(0)) - s
        for i in range(n):
            R[i][col] = F[i]
    return R


def _g_matrix(a, gamma: int, L: int, M: int, order: int):
    """``order``-th differences of ``g_u`` at the points ``p/2^M`` of ``[0, L]``, columns u (exact)."""
    off, c = a
    lo, hi = off, off + len(c) - 1
    W = list(range(1 - hi, L - lo))
    vals = dyadic_values(a, M)
    pts = range(0, L * 2 ** M + 1)
    G = [[vals.get(p - j * 2 ** M, Fraction(0)) for j in W] for p in pts]
    Dp = _diff_rows(len(G), order)
    R = _right_inverse(len(W), gamma + 1)
    return linalg.mul(linalg.mul(Dp, G), R)


def check_spectral(obj, out) -> None:
    rec = parse.field(obj, "scheme")
    out.name = parse.name(rec, "scheme")
    a = parse.laurent(rec, "scheme")
    off, c = a
    while c and c[-1] == 0:
        c = c[:-1]
    while c and c[0] == 0:
        c, off = c[1:], off + 1
    a = (off, c)
    gamma = parse.integer(parse.field(obj, "gamma"), "gamma", 0, 64)
    L = parse.integer(parse.field(obj, "L"), "L", 1, 8)
    word = parse.field(obj, "word")
    if not isinstance(word, list) or not word or len(word) > MAX_WORD:
        raise CertificateFormatError(f"word: expected a non-empty list of at most {MAX_WORD} letters")
    word = [parse.integer(e, "word[]", 0, L) for e in word]
    upper = parse.rational(parse.field(obj, "upper"), "upper")
    M = parse.integer(parse.field(obj, "injective_level"), "injective_level", 0, MAX_LEVEL)
    ell = parse.integer(parse.field(parse.field(obj, "smoothness"), "ell", "smoothness"), "smoothness.ell", 1, 24)
    a1 = symbol.value(a, Fraction(1))
    if a1 != 2:
        raise Reject(f"a(1) = {a1}, not 2")
    boff, bc = symbol.divide_one_plus_z(a, gamma + 1)
    b = (boff, [x * 2 ** gamma for x in bc])
    out.checked.append(f"a(1) = 2; (1+z)^{gamma + 1} divides a(z): b_{gamma} computed exactly")
    N = DifferenceFamily(b, (0, []), ell).norm_at(Fraction(0))
    if not N < 1:
        raise Reject(f"N_{ell}(b_{gamma}) = {N} is not < 1: C^{gamma} not proved")
    out.checked.append(f"N_{ell}(b_{gamma}) = {N} < 1: C^{gamma}")
    T = linalg.transitions(b, L)
    d = len(T[0])
    if d == 0:
        raise Reject("no differences on the window (dimension 0)")
    H = _g_matrix(a, gamma, L, M, gamma + 1)
    if linalg.rank(H) != d:
        raise Reject(f"injectivity not proved: rank of the {gamma + 1}-th differences of g_u at level {M} is below {d}")
    out.checked.append(f"u -> g_u^({gamma}) mod constants is injective on [0, {L}] (rank {d} at level {M}, exact phi values)")
    P = linalg.word_product(T, word)
    m = len(word)
    wname = "".join(map(str, word))
    if "boundary" in obj:
        bd = parse.field(obj, "boundary")
        lam = parse.rational(parse.field(bd, "lambda", "boundary"), "boundary.lambda")
        if abs(lam) != Fraction(1, 2 ** m):
            raise Reject(f"boundary lambda = {lam} is not +-2^-{m}")
        E = linalg.sub_scalar(P, lam)
        ker = linalg.nullspace(E)
        if not ker:
            raise Reject(f"{lam} is not an eigenvalue of T_{wname}")
        if len(linalg.nullspace(linalg.mul(E, E))) > len(ker):
            why = "a Jordan block"
        elif lam < 0:
            why = "a negative eigenvalue (sign flip)"
        else:
            H2 = _g_matrix(a, gamma, L, max(M, 2) + 1, gamma + 2)
            if not any(any(x != 0 for x in linalg.apply(H2, v)) for v in ker):
                raise Reject("boundary case: every eigenvector gives a polynomial g of degree <= gamma+1 and no Jordan block")
            why = "an eigenvector whose g is not a polynomial of degree <= gamma+1"
        if upper != gamma + 1:
            raise Reject(f"boundary case gives alpha <= {gamma + 1}, not {upper}")
        out.checked.append(f"lambda = {lam} is an eigenvalue of T_{wname} with {why}: alpha <= {gamma + 1}")
    else:
        ev = parse.field(obj, "eigenvalue")
        if "box" in ev:
            raise Reject("a complex eigenvalue (box) is not re-proved by this checker version")
        q = parse.rlist(parse.field(ev, "defining_poly", "eigenvalue"), "eigenvalue.defining_poly")
        lo, hi = parse.rlist(parse.field(ev, "isolating", "eigenvalue"), "eigenvalue.isolating", 2)
        lam_lo = parse.rational(parse.field(obj, "abs_lower"), "abs_lower")
        q = tpoly.trim(q)
        if len(q) < 2:
            raise Reject("defining polynomial of degree < 1")
        cp = linalg.charpoly(P)
        _quo, rem = tpoly.divmod_poly(cp, q)
        if tpoly.trim(rem):
            raise Reject(f"the defining polynomial does not divide the characteristic polynomial of T_{wname}")
        out.checked.append(f"the defining polynomial (degree {len(q) - 1}) divides det(x I - T_{wname}) (exact, dimension {d})")
        if not lo <= hi or lo <= 0 <= hi:
            raise Reject("isolating interval must not contain 0")
        if tpoly.count_roots(q, lo, hi) != 1:
            raise Reject("the isolating interval does not hold exactly one root (Sturm)")
        if lam_lo > min(abs(lo), abs(hi)):
            raise Reject(f"abs_lower = {lam_lo} exceeds the isolating interval's |end|")
        if not lam_lo > Fraction(1, 2 ** m):
            raise Reject(f"|lambda| >= {lam_lo} is not above 2^-{m}")
        beta = upper - gamma
        p_, q_ = beta.numerator, beta.denominator
        if q_ > MAX_EXP_DENOM:
            raise Reject(f"the bound's denominator {q_} exceeds {MAX_EXP_DENOM}: not re-proved")
        u, v = lam_lo.numerator ** q_, lam_lo.denominator ** q_
        e = p_ * m
        if not ((u << e) >= v if e >= 0 else u >= (v << (-e))):
            raise Reject(f"upper = {upper} is below gamma - log2(abs_lower)/|w|")
        out.checked.append(f"an eigenvalue lambda of T_{wname} in [{float(lo):.15g}, {float(hi):.15g}] (Sturm: one root), "
                           f"|lambda| >= {float(lam_lo):.15g} > 2^-{m}; alpha <= {gamma} - log2|lambda|/{m} <= {upper}")
    out.hypotheses[:] = [H_DYN, H_UPPER, H_STURM]
    out.claim = f"{out.name}: alpha <= {upper} (~{float(upper):.9g}), eigenvalue of T_{wname} at gamma = {gamma}"
