"""Kind ``two_sided``: a C^gamma range proved from both sides (standard library only).

Re-proved from the family's masks alone (``docs/certificates.md``, kind ``two_sided``):

* the ``range`` body (kind ``range``: ``N_l < 1`` on the covers) with :func:`.kinds.check_range`;
* every polytope neighbourhood: the ``polytope`` body for the scheme ``a_t0`` with ``k = gamma + 1``
  (:func:`.polytope.check_polytope`: ``JSR{T_e(b_gamma(t0))} <= rho``), every derivative witness
  ``sum |c_j| + K ||T_e(b1) v_i - sum c_j v_j||_1 <= M`` (``b1 = 2^gamma a1 / (1+z)^(gamma+1)`` on the
  window of ``b_gamma(t0)``), and ``rho + delta M < 1``: C^gamma on ``[t0 - delta, t0 + delta]``;
  the chain reaches back to the cover's end without a hole;
* every necessary piece: the polynomials ``P``, ``q``, ``D`` equal their definitions (values at the
  integer points ``0, 1, ...``: a polynomial of degree ``<= D`` is fixed by ``D + 1`` values), then by
  Sturm ``P < 0``, ``q != 0``, ``D != 0`` on the interval: not C^gamma there;
* the claimed ``c_gamma`` intervals and gaps are the ones the checker derives.
"""
from __future__ import annotations

from fractions import Fraction

from . import linalg, parse, symbol, tpoly
from .kinds import H_STURM, _family, _family_difference, check_range
from .limitvalues import refine
from .polytope import check_polytope
from .result import CertificateFormatError, CheckResult, Reject
from .spectral import _diff_rows, _right_inverse

MAX_LEVEL = 6
MAX_NEIGHBOURHOODS = 2000
MAX_WORD = 16

H_NBHD = ("polytope neighbourhood (subdivcert.regularity.neighbourhood): T_e(t) = T_e(t0) + (t - t0) T_e(b1) is affine; the gauge "
          "of the polytope is a norm with ||T_e(t0)|| <= rho and ||T_e(b1) v_i|| <= M on the vertices, so ||T_e(t)|| <= "
          "rho + |t - t0| M and JSR < 1 when rho + delta M < 1: C^gamma (Rioul 1992 / Dyn-Levin 2002 §4)")
H_NEC = ("subdivcert.regularity.necessary (Daubechies-Lagarias 1992 / Rioul 1992 for every t of an interval): a real eigenvalue "
         "lambda of T_w(b_(gamma-1)(t)) with |lambda| > 2^-|w| (P(t) < 0: Q_t monic, intermediate values), unique phi_t values "
         "(q(t) != 0) and injectivity (D(t) != 0) imply that phi_t is not C^gamma")
H_POLYID = "a polynomial of degree <= D is determined by its values at D + 1 distinct points (Lagrange)"


def _det(A) -> Fraction:
    """The determinant by Gaussian elimination (exact)."""
    M = [list(r) for r in A]
    n = len(M)
    det = Fraction(1)
    for j in range(n):
        i = next((i for i in range(j, n) if M[i][j] != 0), None)
        if i is None:
            return Fraction(0)
        if i != j:
            M[i], M[j] = M[j], M[i]
            det = -det
        det *= M[j][j]
        for r in range(j + 1, n):
            if M[r][j]:
                f = M[r][j] / M[j][j]
                M[r] = [x - f * y for x, y in zip(M[r], M[j])]
    return det


def _solve(A, b):
    """The unique solution of ``A x = b`` (A square, invertible; exact)."""
    n = len(A)
    R, piv = linalg.rref([list(A[i]) + [b[i]] for i in range(n)])
    if piv[:n] != list(range(n)):
        raise Reject("singular system")
    return [R[i][n] for i in range(n)]


def _support(*syms):
    nz = [symbol.trim(s) for s in syms if any(s[1])]
    return min(s[0] for s in nz), max(s[0] + len(s[1]) - 1 for s in nz)


def _coef(s, n):
    off, c = s
    i = n - off
    return c[i] if 0 <= i < len(c) else Fraction(0)


def _transitions_on(b, lo, hi, L):
    """``T_e[p][q] = b_((s+e+p) - 2(s+q))`` on the window of the support bound ``[lo, hi]`` (zeros allowed)."""
    s = 1 - hi
    d = L - 1 + hi - lo
    return [[[_coef(b, s + e + p - 2 * (s + q)) for q in range(d)] for p in range(d)] for e in range(L + 1)]


def _lin(A, B, t):
    return [[[x + t * y for x, y in zip(ra, rb)] for ra, rb in zip(Ae, Be)] for Ae, Be in zip(A, B)]


def _points(n, avoid=None):
    out, t = [], 0
    while len(out) < n:
        if avoid is None or avoid(Fraction(t)) != 0:
            out.append(Fraction(t))
        t += 1
        if t > 100 * n + 1000:
            raise Reject("no evaluation points")
    return out


def _div_linear_power(p, root, r):
    """``p / (x - root)^r`` exactly (Reject if it does not divide)."""
    for _ in range(r):
        q, rem = tpoly.divmod_poly(p, [-root, Fraction(1)])
        if rem:
            raise Reject(f"(x - {root})^{r} does not divide the characteristic polynomial")
        p = q
    return p


def _nonzero_on(p, lo, hi, olo, ohi, what):
    p = tpoly.trim(p)
    if not p:
        raise Reject(f"{what} is the zero polynomial")
    n = tpoly.count_roots(p, lo, hi)
    if olo and tpoly.evaluate(p, lo) == 0:
        n -= 1
    if ohi and lo < hi and tpoly.evaluate(p, hi) == 0:
        n -= 1
    if n:
        raise Reject(f"{what} has a root in the interval")


# ------------------------------------------------------------------ phi and the injectivity minor
def _q_matrix(a0, a1, t, lo, hi):
    a = (lo, [_coef(a0, n) + t * _coef(a1, n) for n in range(lo, hi + 1)])
    idx = list(range(lo + 1, hi))
    rows = [[_coef(a, 2 * i - m) - (1 if i == m else 0) for m in idx] for i in idx[:-1]] + [[Fraction(1)] * len(idx)]
    return a, idx, rows


def _h_matrix(a0, a1, t, lo, hi, g0, level, L):
    a, idx, rows = _q_matrix(a0, a1, t, lo, hi)
    v = _solve(rows, [Fraction(0)] * (len(idx) - 1) + [Fraction(1)])
    vals = dict(zip(idx, v))
    vals[lo] = vals[hi] = Fraction(0)
    vals = refine(a, vals, level)
    W = list(range(1 - hi, L - lo))
    G = [[vals.get(p - j * 2 ** level, Fraction(0)) for j in W] for p in range(L * 2 ** level + 1)]
    order = g0 + 1
    return linalg.mul(linalg.mul(_diff_rows(len(G), order), G), _right_inverse(len(W), order))


def _check_piece(a0, a1, gamma, piece, out, prm):
    lo, hi = parse.rlist(parse.field(piece, "interval", "necessary"), "necessary.interval", 2)
    op = parse.field(piece, "open", "necessary")
    if not (isinstance(op, list) and len(op) == 2 and all(isinstance(x, bool) for x in op)):
        raise CertificateFormatError("necessary.open: expected [bool, bool]")
    olo, ohi = op
    if not lo < hi:
        raise Reject(f"necessary interval [{lo}, {hi}] is empty")
    word = parse.field(piece, "word", "necessary")
    L = parse.integer(parse.field(piece, "L", "necessary"), "necessary.L", 1, 4)
    if not isinstance(word, list) or not word or len(word) > MAX_WORD:
        raise CertificateFormatError(f"necessary.word: expected 1..{MAX_WORD} letters")
    word = [parse.integer(e, "necessary.word[]", 0, L) for e in word]
    sign = parse.integer(parse.field(piece, "sign", "necessary"), "necessary.sign", -1, 1)
    if sign == 0:
        raise CertificateFormatError("necessary.sign: +1 or -1")
    r = parse.integer(parse.field(piece, "multiplicity", "necessary"), "necessary.multiplicity", 0, 64)
    g0 = parse.integer(parse.field(piece, "gamma0", "necessary"), "necessary.gamma0", 0, 64)
    if g0 != gamma - 1:
        raise Reject(f"gamma0 = {g0} is not gamma - 1 = {gamma - 1}")
    P = tpoly.trim(parse.rlist(parse.field(piece, "P", "necessary"), "necessary.P"))
    q = tpoly.trim(parse.rlist(parse.field(piece, "q", "necessary"), "necessary.q"))
    D = tpoly.trim(parse.rlist(parse.field(piece, "D", "necessary"), "necessary.D"))
    level = parse.integer(parse.field(piece, "injective_level", "necessary"), "necessary.injective_level", 1, MAX_LEVEL)
    rows = parse.field(piece, "rows", "necessary")
    # condition 1: P(t) = sigma Q_t(s c) at |w| d + 1 points
    b0, b1 = _family_difference(a0, a1, g0)
    blo, bhi = _support(b0, b1)
    T0, T1 = _transitions_on(b0, blo, bhi, L), _transitions_on(b1, blo, bhi, L)
    d = len(T0[0])
    m = len(word)
    c = Fraction(sign, 2 ** m)
    sigma = 1 if sign > 0 else (-1) ** (d - r)
    for t in _points(m * d + 1):
        chi = linalg.charpoly(linalg.word_product(_lin(T0, T1, t), word))
        Q = _div_linear_power(chi, c, r)
        if sigma * tpoly.evaluate(Q, c) != tpoly.evaluate(P, t):
            raise Reject(f"P({prm} = {t}) is not sigma det-quotient of T_w at {c}")
    if len(P) - 1 > m * d:
        raise Reject("P has a degree above |w| d")
    out.checked.append(f"P({prm}) = sigma [det(x I - T_w) / (x - {c})^{r}] at x = {c}, word {''.join(map(str, word))} "
                       f"(values at {m * d + 1} points, degree <= {m * d})")
    # condition 2: q(t) = det of the phi system
    alo, ahi = _support(a0, a1)
    n = ahi - alo - 1
    for t in _points(n):
        if _det(_q_matrix(a0, a1, t, alo, ahi)[2]) != tpoly.evaluate(q, t):
            raise Reject(f"q({prm} = {t}) is not the determinant of the phi system")
    if len(q) > n:
        raise Reject("q has a degree above n - 1")
    # condition 3: D(t) = q(t)^d det H_rows(t)
    if not isinstance(rows, list) or len(rows) != d or len(set(rows)) != d:
        raise CertificateFormatError(f"necessary.rows: expected {d} distinct row indices")
    nrow = L * 2 ** level + 1 - (g0 + 1)
    rows = [parse.integer(x, "necessary.rows[]", 0, nrow - 1) for x in rows]
    degD = d * (n - 1 + level)
    if len(D) - 1 > degD:
        raise Reject("D has a degree above d (n - 1 + M)")
    for t in _points(degD + 1, lambda t: tpoly.evaluate(q, t)):
        H = _h_matrix(a0, a1, t, alo, ahi, g0, level, L)
        if len(H[0]) != d:
            raise Reject("the injectivity matrix has the wrong number of columns")
        if tpoly.evaluate(q, t) ** d * _det([H[i] for i in rows]) != tpoly.evaluate(D, t):
            raise Reject(f"D({prm} = {t}) is not q^d det H_rows")
    out.checked.append(f"q and D = q^d det H_rows (level {level}) equal their definitions (values at {n} and {degD + 1} points)")
    _nonzero_on(P, lo, hi, olo, ohi, "P")
    probe = hi if not ohi else (lo if not olo else (lo + hi) / 2)
    if not tpoly.evaluate(P, probe) < 0:
        raise Reject("P is not negative on the interval")
    _nonzero_on(q, lo, hi, olo, ohi, "q")
    _nonzero_on(D, lo, hi, olo, ohi, "D")
    txt = f"{'(' if olo else '['}{lo}, {hi}{')' if ohi else ']'}"
    out.checked.append(f"on {prm} in {txt}: P < 0 (a real eigenvalue beyond {c}), q != 0, D != 0 (Sturm): not C^{gamma}")
    end = piece.get("end")
    if isinstance(end, dict) and "defining_poly" in end:
        g = tpoly.trim(parse.rlist(end["defining_poly"], "necessary.end.defining_poly"))
        ilo, ihi = parse.rlist(parse.field(end, "isolating", "necessary.end"), "necessary.end.isolating", 2)
        if len(g) < 2 or tpoly.divmod_poly(P, g)[1]:
            raise Reject("the end's defining polynomial does not divide P")
        if tpoly.count_roots(g, ilo, ihi) != 1 or not (ihi == lo or ilo == hi):
            raise Reject("the end's isolating interval does not hold one root next to the interval")
        out.checked.append(f"the end: the one root of {len(g) - 1}-degree factor of P in [{float(ilo):.15g}, {float(ihi):.15g}]")
    elif isinstance(end, dict) and "rational" in end:
        ts = parse.rational(end["rational"], "necessary.end.rational")
        if tpoly.evaluate(P, ts) != 0 or not ((ts == lo and olo) or (ts == hi and ohi)):
            raise Reject("the rational end is not an (open) end of the interval where P vanishes")
        out.checked.append(f"the end: P({ts}) = 0 exactly")
    return lo, hi, olo, ohi


# ------------------------------------------------------------------ neighbourhoods
def _check_neighbourhood(a0, a1, gamma, nb, out):
    t0 = parse.rational(parse.field(nb, "t0", "neighbourhood"), "neighbourhood.t0")
    delta = parse.rational(parse.field(nb, "delta", "neighbourhood"), "neighbourhood.delta")
    M = parse.rational(parse.field(nb, "bound", "neighbourhood"), "neighbourhood.bound")
    body = parse.field(nb, "polytope", "neighbourhood")
    if not isinstance(body, dict):
        raise CertificateFormatError("neighbourhood.polytope: expected an object")
    if not delta > 0:
        raise Reject("delta must be positive")
    at = symbol.trim(symbol.combine(a0, a1, t0))
    mine = symbol.trim(parse.laurent(parse.field(body, "scheme", "neighbourhood.polytope"), "neighbourhood.polytope.scheme"))
    if mine != at:
        raise Reject(f"the polytope is not about a_t at t0 = {t0}")
    if parse.integer(parse.field(body, "k", "polytope"), "polytope.k", 1, 64) != gamma + 1:
        raise Reject("the polytope's k is not gamma + 1")
    sub = CheckResult(False, "")
    check_polytope(body, sub)
    rho = parse.rational(body["rho"], "polytope.rho")
    off, c = symbol.divide_one_plus_z(at, gamma + 1)
    bt = symbol.trim((off, [x * 2 ** gamma for x in c]))
    lo, hi = bt[0], bt[0] + len(bt[1]) - 1
    _b0, b1 = _family_difference(a0, a1, gamma)
    if any(b1[1]):
        b1t = symbol.trim(b1)
        if b1t[0] < lo or b1t[0] + len(b1t[1]) - 1 > hi:
            raise Reject("the support of b1 is not inside the window of b_gamma(t0)")
    T1 = _transitions_on(b1, lo, hi, 1)
    d = len(T1[0])
    V = [parse.rlist(v, "vertices[]", d) for v in body["vertices"]]
    inv = linalg.inverse([[V[j][p] for j in body["basis"]] for p in range(d)])
    K = max(sum(abs(inv[p][q]) for p in range(d)) for q in range(d))
    seen = set()
    for w in parse.field(nb, "derivative_witnesses", "neighbourhood"):
        i = parse.integer(parse.field(w, "v"), "derivative.v", 0, len(V) - 1)
        e = parse.integer(parse.field(w, "e"), "derivative.e", 0, 1)
        if (i, e) in seen:
            raise CertificateFormatError("a second derivative witness for one vertex and letter")
        seen.add((i, e))
        r = linalg.apply(T1[e], V[i])
        tot = Fraction(0)
        for pair in parse.field(w, "c"):
            j = parse.integer(pair[0], "derivative.c[].j", 0, len(V) - 1)
            cj = parse.rational(pair[1], "derivative.c[].c")
            tot += abs(cj)
            r = [x - cj * y for x, y in zip(r, V[j])]
        if tot + K * sum(abs(x) for x in r) > M:
            raise Reject(f"derivative witness for T_{e}(b1) v_{i} exceeds the bound {M}")
    if seen != {(i, e) for i in range(len(V)) for e in (0, 1)}:
        raise Reject("derivative witnesses missing for some (vertex, letter)")
    if not rho + delta * M < 1:
        raise Reject(f"rho + delta M = {rho + delta * M} is not < 1")
    return t0 - delta, t0 + delta


# ------------------------------------------------------------------ the kind
def _component_interval(comp):
    cover = comp["cover"]
    lo, hi = Fraction(cover[0][0]), Fraction(cover[-1][1])
    olo = ohi = False
    if comp["lower"].get("type") == "degenerate":
        lo, olo = Fraction(comp["lower"]["t0"]), True
    if comp["upper"].get("type") == "degenerate":
        hi, ohi = Fraction(comp["upper"]["t0"]), True
    return [lo, hi, olo, ohi]


def check_two_sided(obj, out) -> None:
    nm, prm, a0, a1 = _family(obj, out)
    out.name = nm
    gamma = parse.integer(parse.field(obj, "gamma"), "gamma", 1, 64)
    rng = parse.field(obj, "range")
    if not isinstance(rng, dict) or rng.get("family") != obj["family"] or rng.get("gamma") != gamma or rng.get("kind") != "range":
        raise Reject("the range body is not a range certificate of this family and gamma")
    sub = CheckResult(False, "")
    check_range(rng, sub)
    out.checked.append(f"range body: {len(rng['components'])} component(s) with N_l < 1 on their covers (kind range re-proved)")
    comps = [_component_interval(c) for c in rng["components"]]
    sides = parse.field(obj, "sides")
    if not isinstance(sides, list):
        raise CertificateFormatError("sides: expected a list")
    nots, gaps, nb_count = [], [], 0
    for k, sd in enumerate(sides):
        ci = parse.integer(parse.field(sd, "component", f"sides[{k}]"), f"sides[{k}].component", 0, len(comps) - 1)
        side = parse.field(sd, "side", f"sides[{k}]")
        if side not in ("upper", "lower"):
            raise CertificateFormatError(f"sides[{k}].side: 'upper' or 'lower'")
        up = side == "upper"
        iv = comps[ci]
        f = iv[1] if up else iv[0]
        nbs = parse.field(sd, "neighbourhoods", f"sides[{k}]")
        if not isinstance(nbs, list) or len(nbs) > MAX_NEIGHBOURHOODS:
            raise CertificateFormatError(f"sides[{k}].neighbourhoods: expected a list of at most {MAX_NEIGHBOURHOODS}")
        for nb in nbs:
            if (iv[3] if up else iv[2]):
                raise Reject("a neighbourhood beyond an open (degenerate) end")
            lo, hi = _check_neighbourhood(a0, a1, gamma, nb, out)
            if up:
                if lo > f:
                    raise Reject(f"neighbourhood [{lo}, {hi}] leaves a hole after {f}")
                f = max(f, hi)
            else:
                if hi < f:
                    raise Reject(f"neighbourhood [{lo}, {hi}] leaves a hole before {f}")
                f = min(f, lo)
            nb_count += 1
        if up:
            iv[1] = f
        else:
            iv[0] = f
        piece = sd.get("necessary")
        if piece is not None:
            plo, phi, polo, pohi = _check_piece(a0, a1, gamma, piece, out, prm)
            nots.append((plo, phi, polo, pohi))
            if up:
                if not phi_after(f, plo):
                    raise Reject("the necessary piece overlaps the proved C^gamma set")
                gaps.append((f, plo))
            else:
                if not phi_after(phi, f):
                    raise Reject("the necessary piece overlaps the proved C^gamma set")
                gaps.append((phi, f))
    if nb_count:
        out.checked.append(f"{nb_count} polytope neighbourhoods re-proved (JSR <= rho + delta M < 1 on each) and chained without holes")
    claimed = parse.field(obj, "c_gamma")
    mine = [{"interval": [str(a), str(b)], "open": [o1, o2]} for a, b, o1, o2 in comps]
    if claimed != mine:
        raise Reject(f"claimed c_gamma intervals {claimed} are not the re-proved ones {mine}")
    if parse.field(obj, "gaps") != [[str(a), str(b)] for a, b in gaps]:
        raise Reject("claimed gaps are not the re-derived ones")
    out.hypotheses[:] = list(dict.fromkeys(sub.hypotheses + [H_NBHD, H_NEC, H_POLYID, H_STURM]))
    txt = lambda a, b, o1, o2: f"{'(' if o1 else '['}{float(a):.12g}, {float(b):.12g}{')' if o2 else ']'}"  # noqa: E731
    out.claim = (f"{nm}: C^{gamma} for {prm} in " + "; ".join(txt(*x) for x in comps)
                 + f"; not C^{gamma} for {prm} in " + ("; ".join(txt(*x) for x in nots) or "nothing")
                 + "; undecided: " + ("; ".join(f"[{float(a):.15g}, {float(b):.15g}] (width {float(b - a):.3g})" for a, b in gaps) or "nothing"))


def phi_after(a, b) -> bool:
    """``a <= b`` (the sets meet at most in a point that one of them leaves open)."""
    return a <= b
