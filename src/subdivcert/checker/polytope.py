"""Kind ``polytope``: an invariant polytope of the reduced transition matrices (standard library only).

Re-proved from the mask alone (``docs/certificates.md``): ``a(1) = 2`` and
``(1+z)^k | a``; ``b = b_(k-1) = 2^(k-1) a / (1+z)^k``; ``T_0, T_1`` on the window
of ``[0, 1]``; the vertex basis ``V_B`` is invertible and ``K = ||V_B^-1||_1``
(exact inverse); for every vertex ``v_i`` and letter ``e`` exactly one witness
with ``sum_j |c_j| + K ||T_e v_i / rho - sum_j c_j v_j||_1 <= 1``.  Hence
``JSR{T_0, T_1} <= rho``, and the level ``gamma`` and bound ``lower`` follow by the
printed theorems, checked in integer arithmetic.
"""
from __future__ import annotations

from fractions import Fraction

from . import linalg, parse, symbol
from .result import CertificateFormatError, Reject

MAX_VERTICES = 20000

H_POLYTOPE = ("Guglielmi-Protasov 2013 Thm 3.3 / Jungers 2009 Prop 1.4: if V spans R^d and every T_e v_i / rho = sum c_j v_j + r "
              "with sum|c_j| + ||V_B^-1||_1 ||r||_1 <= 1 (so r = V_B mu, ||mu||_1 <= ||V_B^-1||_1 ||r||_1), the gauge of absconv(V) "
              "is a norm with ||T_e|| <= rho, so JSR{T_0, T_1} <= rho")
H_WINDOWS = ("Daubechies-Lagarias 1992 §2: every level-l window of d^l = S_b^l d^0 is T_w (|w| = l) of a level-0 window, so "
             "sup|d^l| <= C (JSR + eps)^l for every eps > 0 (d = 0: b = z^j and sup|d^l| = sup|d^0|)")
H_REDUCED = ("block triangular reduction (Jungers 2009 Prop 1.5): Delta^m T_e(b_gamma) = 2^-m T_e(b_(k-1)) Delta^m (m = k-1-gamma) and "
             "T_e(b_gamma) is triangular on ker Delta^m with diagonal 1/2..2^-m (generation of degree k-1), so "
             "JSR_gamma = max(1/2, 2^-m JSR(b_(k-1))) for m >= 1")
H_LOWER = ("Rioul 1992 (the sup-norm criterion) / Dyn-Levin 2002 §4: JSR_gamma < 1 implies C^gamma and "
           "alpha >= gamma + min(1, -log2 JSR_gamma) (alpha = sup{s : phi in C^s})")


def reduced_difference(a, k: int, out) -> tuple:
    """``b_(k-1) = 2^(k-1) a / (1+z)^k`` exactly, after checking ``a(1) = 2`` (Reject otherwise)."""
    a1 = symbol.value(a, Fraction(1))
    if a1 != 2:
        raise Reject(f"a(1) = {a1}, not 2")
    off, c = symbol.divide_one_plus_z(a, k)
    out.checked.append(f"a(1) = 2 and (1+z)^{k} divides a(z): b_{k - 1} = 2^{k - 1} a/(1+z)^{k} computed exactly")
    return off, [x * 2 ** (k - 1) for x in c]


MAX_EXP_DENOM = 10 ** 6  # a bound gamma + p/q with a larger q is refused (the integer test would be too large)


def pow2_le(J: Fraction, beta: Fraction) -> bool:
    """``2^beta * J <= 1`` exactly (``beta = p/q``, ``J > 0``): ``2^p J^q <= 1``.  Reject if q > MAX_EXP_DENOM."""
    p, q = beta.numerator, beta.denominator
    if q > MAX_EXP_DENOM:
        raise Reject(f"the bound's denominator {q} exceeds {MAX_EXP_DENOM}: not re-proved")
    u, v = J.numerator ** q, J.denominator ** q
    return (u << p) <= v if p >= 0 else u <= (v << (-p))


def level_bound(k: int, rho: Fraction, gamma: int, lower: Fraction, out) -> None:
    """Check ``C^gamma`` and ``alpha >= lower`` from ``JSR(b_(k-1)) <= rho`` (the printed theorems)."""
    if not 0 <= gamma <= k - 1:
        raise Reject(f"gamma = {gamma} outside 0..{k - 1}")
    m = k - 1 - gamma
    sigma = rho / 2 ** m
    J = max(Fraction(1, 2), sigma) if m >= 1 else sigma
    if not J < 1:
        raise Reject(f"JSR_{gamma} <= {J} is not < 1: C^{gamma} not proved")
    out.checked.append(f"JSR_{gamma} <= max(1/2, 2^-{m} rho) = {J} < 1: C^{gamma}" if m else f"JSR_{gamma} <= rho = {J} < 1: C^{gamma}")
    beta = lower - gamma
    if beta > 1 or not (J <= 0 or pow2_le(J, beta)):
        raise Reject(f"lower = {lower} exceeds gamma + min(1, -log2 {J})")
    out.checked.append(f"alpha >= {lower}: {beta} <= min(1, -log2({J})) (2^beta J <= 1 in integers)")


def check_polytope(obj, out) -> None:
    rec = parse.field(obj, "scheme")
    out.name = parse.name(rec, "scheme")
    a = parse.laurent(rec, "scheme")
    k = parse.integer(parse.field(obj, "k"), "k", 1, 64)
    rho = parse.rational(parse.field(obj, "rho"), "rho")
    if rho <= 0:
        raise Reject(f"rho = {rho} is not positive")
    gamma = parse.integer(parse.field(obj, "gamma"), "gamma", 0, 64)
    lower = parse.rational(parse.field(obj, "lower"), "lower")
    b = reduced_difference(a, k, out)
    T = linalg.transitions(b, 1)
    d = len(T[0])
    verts = parse.field(obj, "vertices")
    if not isinstance(verts, list) or len(verts) > MAX_VERTICES:
        raise CertificateFormatError(f"vertices: expected a list of at most {MAX_VERTICES}")
    V = [parse.rlist(v, f"vertices[{i}]", d) for i, v in enumerate(verts)]
    if d == 0:
        if V or rho < 1:
            raise Reject("d = 0 (b is a monomial): no vertices, and rho must be >= 1 (JSR = 1)")
        out.checked.append("d = 0: b_(k-1) is a monomial, sup|d^l| = sup|d^0|, JSR = 1 <= rho")
    else:
        basis = parse.field(obj, "basis")
        if not isinstance(basis, list) or len(basis) != d or len(set(basis)) != d:
            raise CertificateFormatError(f"basis: expected {d} distinct vertex indices")
        for j in basis:
            parse.integer(j, "basis[]", 0, len(V) - 1)
        inv = linalg.inverse([[V[j][p] for j in basis] for p in range(d)])
        K = max(sum(abs(inv[p][q]) for p in range(d)) for q in range(d))
        out.checked.append(f"the {d} basis vertices are independent (exact inverse): V spans R^{d}, ||V_B^-1||_1 = {float(K):.6g}")
        wits = parse.field(obj, "witnesses")
        if not isinstance(wits, list):
            raise CertificateFormatError("witnesses: expected a list")
        seen = set()
        worst = Fraction(0)
        for t, w in enumerate(wits):
            i = parse.integer(parse.field(w, "v", f"witnesses[{t}]"), f"witnesses[{t}].v", 0, len(V) - 1)
            e = parse.integer(parse.field(w, "e", f"witnesses[{t}]"), f"witnesses[{t}].e", 0, 1)
            if (i, e) in seen:
                raise CertificateFormatError(f"witnesses[{t}]: a second witness for vertex {i}, letter {e}")
            seen.add((i, e))
            cs = parse.field(w, "c", f"witnesses[{t}]")
            if not isinstance(cs, list):
                raise CertificateFormatError(f"witnesses[{t}].c: expected a list of [j, c_j]")
            r = [x / rho for x in linalg.apply(T[e], V[i])]
            tot = Fraction(0)
            for pair in cs:
                if not isinstance(pair, list) or len(pair) != 2:
                    raise CertificateFormatError(f"witnesses[{t}].c: expected [j, c_j] pairs")
                j = parse.integer(pair[0], f"witnesses[{t}].c[].j", 0, len(V) - 1)
                c = parse.rational(pair[1], f"witnesses[{t}].c[].c")
                tot += abs(c)
                vj = V[j]
                r = [x - c * y for x, y in zip(r, vj)]
            val = tot + K * sum(abs(x) for x in r)
            if val > 1:
                raise Reject(f"witness for T_{e} v_{i}: sum|c| + K ||r||_1 = {float(val):.12g} > 1")
            worst = max(worst, val)
        missing = [(i, e) for i in range(len(V)) for e in (0, 1) if (i, e) not in seen]
        if missing:
            raise Reject(f"no witness for {len(missing)} (vertex, letter) pairs, e.g. {missing[0]}")
        out.checked.append(f"{len(wits)} witnesses: T_e v_i / rho in absconv(V) for every vertex and letter "
                           f"(max sum|c| + K||r||_1 = {float(worst):.12g} <= 1): JSR{{T_0, T_1}} <= rho = {rho}")
    level_bound(k, rho, gamma, lower, out)
    out.hypotheses[:] = [H_POLYTOPE, H_WINDOWS, H_REDUCED, H_LOWER]
    out.claim = f"{out.name}: JSR(T_e(b_{k - 1})) <= {rho}, C^{gamma} and alpha >= {lower} (~{float(lower):.9g})"
