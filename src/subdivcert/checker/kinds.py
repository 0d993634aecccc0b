"""One re-proof per certificate kind (``docs/certificates.md``); standard library only.

Each ``check_<kind>(obj, out)`` re-derives ``b_gamma`` from the mask, recomputes
every number it needs exactly, appends each re-proved sub-claim to
``out.checked`` and raises :class:`~.result.Reject` at the first sub-claim that
fails.  Structural problems raise :class:`~.result.CertificateFormatError`.
Nothing from the certificate is trusted except as the statement to prove.
"""
from __future__ import annotations

from decimal import Decimal, InvalidOperation
from fractions import Fraction

from . import names, parse, rootfree, symbol, tpoly
from .cover import CoverVerifier, dec
from .expansion import DifferenceFamily
from .result import CertificateFormatError, CheckResult, Reject

MAX_ELL = 24
MAX_GAMMA = 64

H_NORM = "definition (DFH 2005 §3, CLLY eq. (10)): N_l(b) = max_j sum_{n = j mod 2^l} |b^[l]_n|, b^[l](z) = b(z) b(z^2) ... b(z^(2^(l-1)))"
H_DYN = ("Dyn 1992 Thm 3.4 / Dyn-Levin 2002 Cor. 4.11: if a(1) = 2, (1+z)^(gamma+1) | a(z) and "
         "N_l(b_gamma) < 1 for some l >= 1, b_gamma = 2^gamma a/(1+z)^(gamma+1), then S_a is C^gamma")
H_TAYLOR = ("triangle inequality for polynomials in t (exact): with t = c + r x, |x| <= 1, "
            "|sum_k d_k x^k| <= sum_k |d_k| and >= |d_0| - sum_{k>=1} |d_k|")
H_MONO = ("monotonicity of the Taylor bound under inclusion of intervals (proved in subdivcert.checker.cover; "
          "used only to skip recomputing classes already bounded on an enclosing interval)")
H_CONT = "N_l(b_gamma(t)) is continuous in t (each coefficient of b_gamma(t)^[l] is a polynomial in t)"
H_ROOTS = ("Descartes' rule of signs after a Moebius map, with Sturm's theorem where it is inconclusive "
           "(subdivcert.checker.rootfree): a polynomial with no real root on a closed interval keeps its sign there")
H_STURM = ("Sturm's theorem (Sturm 1829; Basu-Pollack-Roy Thm 2.50): sign variations of the Sturm sequence "
           "of a square-free polynomial count its distinct real roots in (a, b]")


def _fmt(x: Fraction) -> str:
    return str(x)


def _dec(x: Fraction, digits: int = 12) -> str:
    """A short decimal *for display only* (never used in a proof; exact, so no float overflow)."""
    return dec(x, digits)


# --------------------------------------------------------------- reading
def _gamma_ell(obj) -> tuple[int, int]:
    g = parse.integer(parse.field(obj, "gamma"), "gamma", 0, MAX_GAMMA)
    ell = parse.integer(parse.field(obj, "ell"), "ell", 1, 10 ** 9)
    if ell > MAX_ELL:
        raise Reject(f"ell = {ell} exceeds this checker's limit {MAX_ELL}; not re-proved")
    return g, ell


def _scheme(obj, out: CheckResult):
    """``(display name, mask)``: a registry name is re-derived and must match the mask exactly
    (:mod:`.names`); any other name is not used, the claim shows the mask itself."""
    rec = parse.field(obj, "scheme")
    given, a = parse.name(rec, "scheme"), parse.laurent(rec, "scheme")
    nm = names.identify_scheme(given, a)
    if nm is None:
        nm = names.mask_text(a)
        out.checked.append(f"the name {given!r} is not a registry name: the claim names the mask")
    else:
        out.checked.append(f"the name {nm} re-derived from its construction: equal to the mask exactly")
    out.name = nm
    return nm, a


def _family(obj, out: CheckResult):
    """``(display name, param, a0, a1)``, the name checked as in :func:`_scheme`."""
    rec = parse.field(obj, "family")
    given = parse.name(rec, "family")
    prm = rec.get("param", "t") if isinstance(rec, dict) else "t"
    if not isinstance(prm, str) or not prm.isidentifier() or len(prm) > 20:
        raise CertificateFormatError("family.param: expected a short identifier")
    a0 = parse.laurent(parse.field(rec, "a0", "family"), "family.a0")
    a1 = parse.laurent(parse.field(rec, "a1", "family"), "family.a1")
    nm = names.identify_family(given, prm, a0, a1)
    if nm is None:
        nm = names.family_text(prm, a0, a1)
        out.checked.append(f"the name {given!r} is not a registry family name: the claim names the masks")
    else:
        out.checked.append(f"the name {nm} re-derived from its construction: a0 and a1 equal exactly")
    out.name = nm
    return nm, prm, a0, a1


def _difference(a: symbol.Sym, gamma: int) -> symbol.Sym:
    """``2^gamma a / (1+z)^(gamma+1)`` exactly (Reject if it does not divide)."""
    off, c = symbol.divide_one_plus_z(a, gamma + 1)
    return off, [x * 2 ** gamma for x in c]


def _family_difference(a0, a1, gamma):
    """``(b0, b1)`` with ``b_gamma(t) = b0 + t b1``, valid for every t (both parts divide)."""
    lo, (c0, c1) = symbol.align(a0, a1)
    out = []
    for c, nm in ((c0, "a0"), (c1, "a1")):
        if any(c):
            try:
                out.append(_difference((lo, c), gamma))
            except Reject as e:
                raise Reject(f"{nm}: {e} (divisibility must hold for every t)") from None
        else:
            out.append((0, []))
    return out[0], out[1]


def _sum_rule_family(a0, a1, out: CheckResult) -> None:
    if symbol.value(a0, Fraction(1)) != 2 or symbol.value(a1, Fraction(1)) != 0:
        raise Reject(f"a_t(1) != 2: a0(1) = {symbol.value(a0, Fraction(1))}, a1(1) = {symbol.value(a1, Fraction(1))}")
    out.checked.append("a_t(1) = 2 for every t (a0(1) = 2, a1(1) = 0)")


# ------------------------------------------------------------ norm-like
def _norm_of_scheme(obj, out: CheckResult, smooth: bool) -> None:
    nm, a = _scheme(obj, out)
    gamma, ell = _gamma_ell(obj)
    norm = parse.rational(obj["norm"], "norm") if "norm" in obj or not smooth else None
    bound = parse.rational(obj["bound"], "bound") if smooth and "bound" in obj else None
    if smooth and norm is None and bound is None:
        raise CertificateFormatError("smoothness certificate needs 'norm' or 'bound'")
    b = _difference(a, gamma)
    out.checked.append(f"(1+z)^{gamma + 1} divides a(z): b_{gamma} = 2^{gamma} a/(1+z)^{gamma + 1} computed exactly ({len(b[1])} taps)")
    if smooth:
        a1 = symbol.value(a, Fraction(1))
        if a1 != 2:
            raise Reject(f"a(1) = {a1}, not 2: the scheme does not satisfy the sum rule the theorem needs")
        out.checked.append("a(1) = 2")
    if smooth and norm is None:  # "bound" only: N_l <= bound < 1, class by class (no exact N needed)
        _bound_only(nm, b, gamma, ell, bound, out)
        return
    N = DifferenceFamily(b, (0, []), ell).norm_at(Fraction(0))
    if norm is not None and N != norm:
        raise Reject(f"N_{ell}(b_{gamma}) = {N} exactly, not {norm}")
    out.checked.append(f"N_{ell}(b_{gamma}) = {N} exactly (~{_dec(N)})")
    if not smooth:
        out.hypotheses[:] = [H_NORM]
        out.claim = f"{nm}: N_{ell}(b_{gamma}) = {N}"
        return
    if bound is not None:
        if not bound < 1:
            raise Reject(f"bound {bound} is not < 1")
        if not N <= bound:
            raise Reject(f"N_{ell}(b_{gamma}) = {N} exceeds the claimed bound {bound}")
        out.checked.append(f"N_{ell}(b_{gamma}) <= bound = {bound} < 1")
    if not N < 1:
        raise Reject(f"N_{ell}(b_{gamma}) = {N} is not < 1: C^{gamma} not certified")
    out.hypotheses[:] = [H_NORM, H_DYN]
    out.claim = f"{nm} is C^{gamma}: N_{ell}(b_{gamma}) = {N} < 1"


def _bound_only(nm, b, gamma, ell, bound, out) -> None:
    """``N_l(b_gamma) <= bound < 1``: every class sum is ``<= bound``, each proved exactly or by a
    rigorous fixed-point upper bound (:meth:`CoverVerifier.class_sum_above`)."""
    if not bound < 1:
        raise Reject(f"bound {bound} is not < 1")
    bad = CoverVerifier(DifferenceFamily(b, (0, []), ell)).class_sum_above(Fraction(0), bound)
    if bad is not None:
        raise Reject(f"N_{ell}(b_{gamma}) exceeds the claimed bound {bound}: class {bad[0]} sums to {_dec(bad[1])}")
    out.checked.append(f"N_{ell}(b_{gamma}) <= bound = {bound} < 1 (every class sum, exactly or by a rigorous "
                       f"fixed-point bound)")
    out.hypotheses[:] = [H_NORM, H_DYN]
    out.claim = f"{nm} is C^{gamma}: N_{ell}(b_{gamma}) <= {bound} < 1"


def check_norm(obj, out):
    _norm_of_scheme(obj, out, smooth=False)


def check_smoothness(obj, out):
    _norm_of_scheme(obj, out, smooth=True)


# ------------------------------------------------------------------ point
def _divisibility(a0, a1, gamma):
    """``(R0, R1)``: remainder vectors of ``a0, a1`` mod ``(1+z)^(gamma+1)`` on a common shift,
    so that ``a_t`` is divisible iff ``R0 + t R1 = 0`` (the remainder map is linear)."""
    lo, (c0, c1) = symbol.align(a0, a1)
    k = gamma + 1
    return symbol.remainders((lo, c0), k), symbol.remainders((lo, c1), k)


def _unique_divisibility_point(R0, R1):
    """The t with ``R0 + t R1 = 0``: None if none, 'all' if every t."""
    if not any(R1):
        return "all" if not any(R0) else None
    i = next(i for i, y in enumerate(R1) if y != 0)
    t = -R0[i] / R1[i]
    if all(x + t * y == 0 for x, y in zip(R0, R1)):
        return t
    return None


def check_point(obj, out):
    nm, prm, a0, a1 = _family(obj, out)
    gamma, ell = _gamma_ell(obj)
    t = parse.rational(parse.field(obj, "t"), "t")
    norm = parse.rational(parse.field(obj, "norm"), "norm")
    inside = obj.get("inside", None)
    if inside is not None and not isinstance(inside, bool):
        raise CertificateFormatError("inside: expected true or false")
    R0, R1 = _divisibility(a0, a1, gamma)
    tp = _unique_divisibility_point(R0, R1)
    if tp == "all":
        raise Reject(f"(1+z)^{gamma + 1} divides a_t for every {prm}: not a point certificate")
    if tp is None:
        raise Reject(f"(1+z)^{gamma + 1} divides a_t for no {prm}")
    if tp != t:
        raise Reject(f"(1+z)^{gamma + 1} divides a_t only at {prm} = {tp}, not {t}")
    out.checked.append(f"remainders mod (1+z)^{gamma + 1} are affine in {prm} and vanish only at {prm} = {t}")
    a = symbol.combine(a0, a1, t)
    b = _difference(a, gamma)
    N = DifferenceFamily(b, (0, []), ell).norm_at(Fraction(0))
    if N != norm:
        raise Reject(f"N_{ell}(b_{gamma}({prm} = {t})) = {N} exactly, not {norm}")
    out.checked.append(f"N_{ell}(b_{gamma}) at {prm} = {t} is {N} exactly (~{_dec(N)})")
    if inside is None:
        inside = N < 1
    if inside:
        if not N < 1:
            raise Reject(f"claimed inside but N_{ell} = {N} >= 1")
        if symbol.value(a, Fraction(1)) != 2:
            raise Reject(f"a_t(1) = {symbol.value(a, Fraction(1))}, not 2")
        out.checked.append("a_t(1) = 2")
        out.hypotheses[:] = [H_NORM, H_DYN]
        out.claim = f"{nm}: (1+z)^{gamma + 1} | a_t only at {prm} = {t}, where N_{ell}(b_{gamma}) = {N} < 1: C^{gamma} there"
    else:
        if N < 1:
            raise Reject(f"claimed outside but N_{ell} = {N} < 1")
        out.hypotheses[:] = [H_NORM]
        out.claim = (f"{nm}: (1+z)^{gamma + 1} | a_t only at {prm} = {t}, where N_{ell}(b_{gamma}) = {N} >= 1: "
                     f"no {prm} is certified C^{gamma} at l = {ell}")


# ------------------------------------------------------------- intervals
def _triples(x, what, hint_key=None, M=None):
    """Entries ``[lo, hi, v]`` or (contract v1.1) ``[lo, hi, v, hints]``: ``(entries, hints)``.

    Hints are untrusted (speed only) but must be well formed: an object whose ``hint_key``
    ("hot": a list of classes, "class": one class) holds class indices ``0 <= j < 2^l``."""
    if not isinstance(x, list):
        raise CertificateFormatError(f"{what}: expected a list")
    out, hints = [], []
    for i, e in enumerate(x):
        h = None
        if isinstance(e, list) and len(e) == 4:
            e, hd = e[:3], e[3]
            if not isinstance(hd, dict):
                raise CertificateFormatError(f"{what}[{i}][3]: hints must be an object")
            if hint_key in hd:
                v = hd[hint_key]
                if hint_key == "hot":
                    if not isinstance(v, list):
                        raise CertificateFormatError(f"{what}[{i}][3].hot: expected a list of classes")
                    h = [parse.integer(j, f"{what}[{i}][3].hot[]", 0, M - 1) for j in v]
                else:
                    h = parse.integer(v, f"{what}[{i}][3].class", 0, M - 1)
        lo, hi, v = parse.rlist(e, f"{what}[{i}]", 3)
        if not lo < hi:
            raise Reject(f"{what}[{i}]: empty interval [{lo}, {hi}]")
        out.append((lo, hi, v))
        hints.append(h)
    return out, hints


def _check_outside(ver: CoverVerifier, outside, window, out, prm, hints=None):
    for i, (lo, hi, lb) in enumerate(outside):
        if not lb >= 1:
            raise Reject(f"outside[{i}]: lower bound {lb} is not >= 1")
        if window is not None and not (window[0] <= lo and hi <= window[1]):
            raise Reject(f"outside[{i}] = [{lo}, {hi}] is not inside the window")
    i = ver.verify_outside_all(outside, hints)
    if i is not None:
        lo, hi, lb = outside[i]
        raise Reject(f"outside[{i}] = [{lo}, {hi}]: no class passes the Taylor lower bound test or the "
                     f"sign-vector test with the claimed {lb}")
    if outside:
        out.checked.append(f"{len(outside)} outside intervals: N_l >= lbound >= 1 on each (Taylor lower bound "
                           f"or sign-vector test of one class)")


def _window(obj):
    w = parse.rlist(parse.field(obj, "window"), "window", 2)
    if not w[0] < w[1]:
        raise Reject(f"window [{w[0]}, {w[1]}] is empty")
    return w


def _decimal_cell(text, what):
    """``(d, u)``: the decimal's exact value and its last-digit unit."""
    if not isinstance(text, str) or len(text) > 200:
        raise CertificateFormatError(f"{what}: expected a decimal string")
    try:
        d = Decimal(text)
    except InvalidOperation:
        raise CertificateFormatError(f"{what}: malformed decimal {text!r}") from None
    if not d.is_finite():
        raise CertificateFormatError(f"{what}: not a finite decimal")
    sign, digits, exp = d.as_tuple()
    return Fraction(d), Fraction(10) ** exp, len(digits)


def _count_half_open(p, a, b, include_a, include_b):
    n = rootfree.count_roots(p, a, b) if a <= b else 0
    if a <= b and not include_a and tpoly.evaluate(p, a) == 0:
        n -= 1
    if a < b and not include_b and tpoly.evaluate(p, b) == 0:
        n -= 1
    return n


def _check_exact(fam: DifferenceFamily, ver: CoverVerifier, ex, t_in, t_out, which, out, prm) -> str:
    """The exact-endpoint block of a bracket end; returns a description of the endpoint."""
    a, b = min(t_in, t_out), max(t_in, t_out)
    c, r = (a + b) / 2, (b - a) / 2
    M, L1 = fam.M, fam.ell + 1
    jd = parse.integer(parse.field(ex, "class", "exact"), "exact.class", 0, M - 1)
    cl = parse.field(ex, "classes", "exact")
    if not isinstance(cl, list):
        raise CertificateFormatError("exact.classes: expected a list")
    classes = [parse.integer(j, "exact.classes[]", 0, M - 1) for j in cl]
    if jd not in classes or len(set(classes)) != len(classes):
        raise Reject(f"exact.classes {classes} must list the deciding class {jd} once")
    signs = parse.field(ex, "signs", "exact")
    if not isinstance(signs, dict):
        raise CertificateFormatError("exact.signs: expected an object")
    poly = tpoly.trim(parse.rlist(parse.field(ex, "poly", "exact"), "exact.poly"))
    if len(poly) < 2:
        raise Reject("exact.poly is constant")
    # target: N_j(c + r x) = poly(c + r x) + 1, coefficients in x times scale
    P = tpoly.taylor_shift(poly, c)
    P = [x * r ** k for k, x in enumerate(P)]
    if len(P) > L1:
        raise Reject(f"exact.poly has degree {len(poly) - 1} > l")
    P = P + [Fraction(0)] * (L1 - len(P))
    P[0] += 1
    for j in classes:
        sg = signs.get(str(j))
        if not isinstance(sg, list) or any(isinstance(s, bool) or s not in (-1, 0, 1) for s in sg):
            raise CertificateFormatError(f"exact.signs[{j}]: expected a list of -1/0/1")
        rows, scale = ver.cp.rows_at(j, c, r)  # the class-j coefficients on the bracket, t = c + r x
        target = [x * scale for x in P]
        r0 = (j - fam.lowest) % M
        idx = list(range(r0, fam.nz, M))  # ascending exponent
        if len(sg) != len(idx):
            raise Reject(f"exact.signs[{j}] has {len(sg)} entries; class {j} has {len(idx)} coefficients")
        acc = [0] * L1
        zero = [0] * L1
        for i, s in zip(idx, sg):
            row = rows.get(fam.lowest + i, zero)
            if s == 0:
                if any(row):
                    raise Reject(f"class {j}: coefficient of z^{fam.lowest + i} is not identically zero (sign 0 claimed)")
                continue
            if not abs(row[0]) > sum(map(abs, row[1:])):
                raise Reject(f"class {j}: the sign of the coefficient of z^{fam.lowest + i} is not fixed on the bracket")
            if (row[0] > 0) != (s > 0):
                raise Reject(f"class {j}: the coefficient of z^{fam.lowest + i} has sign {-s}, not {s}, on the bracket")
            for k in range(L1):
                acc[k] += s * row[k]
        if acc != target:
            raise Reject(f"class {j}: sum of signed coefficients minus 1 is not exact.poly")
    out.checked.append(f"{which} end: signs of the coefficients of classes {classes} fixed on the bracket; "
                       f"N_j - 1 == exact.poly (degree {len(poly) - 1}) exactly")
    okb, jbad, vbad = ver.others_below_one(a, b, set(classes))
    if not okb:
        raise Reject(f"{which} end: class {jbad} is not proved < 1 on the bracket (Taylor bound {_dec(vbad)})")
    out.checked.append(f"{which} end: every other class < 1 on the bracket (Taylor bound)")
    if not tpoly.evaluate(poly, t_in) < 0:
        raise Reject(f"{which} end: exact.poly is not < 0 at t_in")
    nroots = rootfree.count_roots(poly, a, b)
    if nroots != 1:
        raise Reject(f"{which} end: exact.poly has {nroots} roots in the bracket (Sturm), need exactly 1")
    iso = parse.rlist(parse.field(ex, "isolating", "exact"), "exact.isolating", 2)
    if not (a <= iso[0] <= iso[1] <= b):
        raise Reject(f"{which} end: isolating interval is not inside the bracket")
    dpr = parse.field(ex, "defining_poly", "exact")
    if not isinstance(dpr, list):
        raise CertificateFormatError("exact.defining_poly: expected a list")
    dp = []
    for v in dpr:
        if isinstance(v, int) and not isinstance(v, bool):
            dp.append(Fraction(v))
        else:
            x = parse.rational(v, "exact.defining_poly[]")
            if x.denominator != 1:
                raise CertificateFormatError("exact.defining_poly: coefficients must be integers")
            dp.append(x)
    dp = tpoly.trim(dp)
    if len(dp) < 2:
        raise Reject(f"{which} end: defining_poly is constant")
    if tpoly.divmod_poly(poly, dp)[1]:
        raise Reject(f"{which} end: defining_poly does not divide exact.poly")
    if rootfree.count_roots(dp, iso[0], iso[1]) != 1:
        raise Reject(f"{which} end: defining_poly does not have exactly one root in the isolating interval (Sturm)")
    out.checked.append(f"{which} end: defining_poly | exact.poly; Sturm: one root of exact.poly in the bracket, "
                       f"one root of defining_poly in the isolating interval")
    d, u, nd = _decimal_cell(parse.field(ex, "decimal", "exact"), "exact.decimal")
    # truncated toward the inside: lower end (inside above) d - u < x <= d; upper end d <= x < d + u
    if which == "lower":
        lo_c, hi_c, inc_lo, inc_hi = max(iso[0], d - u), min(iso[1], d), iso[0] > d - u, True
    else:
        lo_c, hi_c, inc_lo, inc_hi = max(iso[0], d), min(iso[1], d + u), True, iso[1] < d + u
    if _count_half_open(dp, lo_c, hi_c, inc_lo, inc_hi) != 1:
        raise Reject(f"{which} end: the decimal {ex['decimal']} is not the root truncated toward the inside")
    out.checked.append(f"{which} end: decimal {ex['decimal']} ({nd} digits) is the root truncated toward the inside")
    deg = len(dp) - 1
    return f"the root of a degree-{deg} polynomial in [{_dec(iso[0], 15)}, {_dec(iso[1], 15)}] ({ex['decimal']})"


def _check_end(fam, ver, end, which, t_edge, window, out, prm, ell):
    """One END of a component; returns ``(outer point, description)``."""
    if not isinstance(end, dict):
        raise CertificateFormatError(f"{which}: expected an object")
    typ = parse.field(end, "type", which)
    sgn = -1 if which == "lower" else 1
    wend = window[0] if which == "lower" else window[1]
    if typ in ("bracket", "window"):
        t_in = parse.rational(parse.field(end, "t_in", which), f"{which}.t_in")
        t_out = parse.rational(parse.field(end, "t_out", which), f"{which}.t_out")
        reason = end.get("out_reason", "window" if typ == "window" else "norm")
        if t_in != t_edge:
            raise Reject(f"{which}.t_in = {t_in} is not the {'first' if which == 'lower' else 'last'} cover point {t_edge}")
        if typ == "window" or reason == "window":
            if not (t_in == t_out == wend):
                raise Reject(f"{which}: a window cut needs t_in == t_out == the window end {wend}")
            if "exact" in end:
                raise Reject(f"{which}: an exact endpoint given for a window cut")
            out.checked.append(f"{which} end: cut by the window at {prm} = {wend}")
            return t_in, f"{'[' if which == 'lower' else ']'}{wend} (window)"
        if reason != "norm":
            raise CertificateFormatError(f"{which}.out_reason: unknown {reason!r}")
        if not sgn * (t_out - t_in) > 0:
            raise Reject(f"{which}: t_out = {t_out} is not outside t_in = {t_in}")
        if not window[0] <= t_out <= window[1]:
            raise Reject(f"{which}: t_out = {t_out} is outside the window")
        if abs(t_out - t_in) > Fraction(1, 10 ** 12) * max(Fraction(1), abs(t_in)):
            raise Reject(f"{which}: bracket width {_dec(abs(t_out - t_in), 3)} exceeds 1e-12 max(1, |t|)")
        cands = []
        ex = end.get("exact")
        if isinstance(ex, dict) and isinstance(ex.get("classes"), list):
            cands = [j for j in ex["classes"] if isinstance(j, int) and not isinstance(j, bool) and 0 <= j < fam.M]
        okout, Nout = ver.at_least_one_at(t_out, cands)
        if not okout:
            raise Reject(f"{which}: N_{ell} at t_out = {t_out} is {_dec(Nout)} < 1: t_out is not outside")
        out.checked.append(f"{which} end: bracket width <= 1e-12 max(1, |t|); N_{ell}(t_out) >= {_dec(Nout)} >= 1 exactly")
        desc = f"in [{_dec(min(t_in, t_out), 15)}, {_dec(max(t_in, t_out), 15)}] (bracket)"
        if "exact" in end:
            desc = _check_exact(fam, ver, end["exact"], t_in, t_out, which, out, prm) + " (exact)"
        return t_out, desc
    if typ == "degenerate":
        t0 = parse.rational(parse.field(end, "t0", which), f"{which}.t0")
        r = parse.rational(parse.field(end, "r", which), f"{which}.r")
        side = parse.field(end, "side", which)
        want = "right" if which == "lower" else "left"
        if side != want:
            raise Reject(f"{which}: a degenerate {which} end must have side {want!r}")
        if not r > 0:
            raise Reject(f"{which}: r must be > 0")
        if t0 - sgn * r != t_edge:
            raise Reject(f"{which}: t0 {'+' if sgn < 0 else '-'} r is not the cover's {which} end {t_edge}")
        if not window[0] <= t0 <= window[1]:
            raise Reject(f"{which}: t0 = {t0} is outside the window")
        _check_degenerate(fam, ver, t0, r, -sgn, which, out, ell)
        return t0, f"{'(' if which == 'lower' else ')'}{t0} (degenerate, exact)"
    raise CertificateFormatError(f"{which}.type: unknown {typ!r}")


def _check_degenerate(fam, ver, t0, r, sigma, which, out, ell):
    """``N(t0) == 1`` and ``N < 1`` on the punctured one-sided neighbourhood (contract, 'degenerate').

    Per class j the contract forms ``Q_j`` from the expansion at t0 (x = s/r, the side is
    ``sigma x in [0, 1]``).  A class whose two-sided Taylor bound ``sum_n sum_k |D_{n,k}|`` on
    ``[t0 - r, t0 + r]`` (which is ``>= q_0 + sum max(q'_k, 0)``) is proved < 1 by a fixed-point
    store passes the contract's first alternative; the others are formed exactly, one class at a time.
    """
    N0 = fam.norm_at(t0)
    if N0 != 1:
        raise Reject(f"{which}: N_{ell}(t0) = {N0}, not exactly 1")
    L1 = fam.ell + 1
    for j in ver.degenerate_open(t0, r):
        rows, S = ver.cp.rows_at(j, t0, r)
        Q = [0] * L1
        for row in rows.values():
            if abs(row[0]) > sum(map(abs, row[1:])):
                sg = 1 if row[0] > 0 else -1
                Q[0] += abs(row[0])
                for k in range(1, L1):
                    Q[k] += sg * row[k] * (sigma ** k)
            else:
                for k in range(L1):
                    Q[k] += abs(row[k])
        if Q[0] + sum(max(x, 0) for x in Q[1:]) < S:
            continue
        if Q[0] == S and Q[1] + sum(max(x, 0) for x in Q[2:]) < 0:
            continue
        raise Reject(f"{which}: class {j} is not proved < 1 on the punctured side of t0 = {t0}")
    out.checked.append(f"{which} end: degenerate at t0 = {t0}: N_{ell}(t0) = 1 exactly and N_{ell} < 1 on the one-sided "
                       f"punctured neighbourhood of radius {r}")


def _component_hull(comp, cover):
    """The interval a component's checks look at: its cover, the brackets' outer points and the
    degenerate ends' two-sided neighbourhoods (read leniently: only used to size a store)."""
    lo, hi = cover[0][0], cover[-1][1]
    for which in ("lower", "upper"):
        end = comp.get(which)
        if not isinstance(end, dict):
            continue
        try:
            if end.get("type") == "degenerate":
                t0, r = parse.rational(end["t0"], "t0"), parse.rational(end["r"], "r")
                pts = [t0 - abs(r), t0 + abs(r)]
            else:
                pts = [parse.rational(end["t_out"], "t_out")]
        except (KeyError, TypeError, CertificateFormatError):
            continue
        lo, hi = min([lo] + pts), max([hi] + pts)
    return lo, hi


def check_range(obj, out):
    nm, prm, a0, a1 = _family(obj, out)
    gamma, ell = _gamma_ell(obj)
    window = _window(obj)
    b0, b1 = _family_difference(a0, a1, gamma)
    out.checked.append(f"(1+z)^{gamma + 1} divides a0 and a1: b_{gamma}({prm}) = b0 + {prm} b1 for every {prm}")
    _sum_rule_family(a0, a1, out)
    fam = DifferenceFamily(b0, b1, ell)
    ver = CoverVerifier(fam)
    comps = parse.field(obj, "components")
    if not isinstance(comps, list):
        raise CertificateFormatError("components: expected a list")
    descs = []
    prev_outer = None
    ncov = 0
    for ci, comp in enumerate(comps):
        if not isinstance(comp, dict):
            raise CertificateFormatError(f"components[{ci}]: expected an object")
        cover, chints = _triples(parse.field(comp, "cover", f"components[{ci}]"), f"components[{ci}].cover", "hot", fam.M)
        if not cover:
            raise Reject(f"components[{ci}]: empty cover")
        for k, (lo, hi, bd) in enumerate(cover):
            if k and cover[k - 1][1] != lo:
                raise Reject(f"components[{ci}].cover[{k}]: not consecutive (gap or overlap at {lo})")
            if not bd < 1:
                raise Reject(f"components[{ci}].cover[{k}]: bound {bd} is not < 1")
            if not (window[0] <= lo and hi <= window[1]):
                raise Reject(f"components[{ci}].cover[{k}] = [{lo}, {hi}] is not inside the window")
        ver.store_for(*_component_hull(comp, cover))  # one fixed-point store for the component and its ends (speed)
        ver.verify_cover(cover, f"components[{ci}].cover", chints)
        ncov += len(cover)
        out.checked.append(f"component {ci + 1}: {len(cover)} consecutive cover intervals on [{_dec(cover[0][0], 15)}, "
                           f"{_dec(cover[-1][1], 15)}], each class with Taylor bound <= bound < 1 or the signed test")
        lo_out, lo_desc = _check_end(fam, ver, parse.field(comp, "lower", f"components[{ci}]"), "lower", cover[0][0], window, out, prm, ell)
        hi_out, hi_desc = _check_end(fam, ver, parse.field(comp, "upper", f"components[{ci}]"), "upper", cover[-1][1], window, out, prm, ell)
        if prev_outer is not None and not prev_outer <= lo_out:
            raise Reject(f"components[{ci}] is not after components[{ci - 1}] (unsorted or overlapping)")
        prev_outer = hi_out
        descs.append((lo_desc, hi_desc))
    outside, ohints = _triples(obj.get("outside", []), "outside", "class", fam.M)
    _check_outside(ver, outside, window, out, prm, ohints)
    has_exact = any(isinstance(c, dict) and any(isinstance(c.get(w), dict) and "exact" in c[w] for w in ("lower", "upper"))
                    for c in comps)
    out.hypotheses[:] = ([H_NORM, H_DYN, H_TAYLOR, H_MONO, H_CONT] + ([H_STURM] if has_exact else [])
                         + ([H_ROOTS] if ver.stats["roots"] or has_exact else []))
    if not comps:
        out.claim = f"{nm}, C^{gamma} at l = {ell}: a range certificate with no component (nothing claimed inside)"
        return
    und = obj.get("undecided") or []
    n_cut = sum(d.endswith("(window)") for c in descs for d in c)
    n_end = 2 * len(descs)
    if n_cut == 0:
        ends = f"the ends are maximal (just outside, N_{ell} >= 1)"
    elif n_cut == n_end:
        ends = "every end is a cut by the window (not claimed maximal: the set may continue beyond the window)"
    else:
        ends = (f"the {n_end - n_cut} end(s) not marked (window) are maximal (just outside, N_{ell} >= 1); "
                f"the {n_cut} marked (window) are cuts by the window, not claimed maximal")
    out.claim = (f"{nm}: N_{ell}(b_{gamma}({prm})) < 1, hence C^{gamma}, for {prm} in each of {len(comps)} component(s) "
                 f"inside the window [{window[0]}, {window[1]}]: " + "; ".join(f"from {a} to {b}" for a, b in descs)
                 + f" ({ncov} cover intervals); {ends}"
                 + (f"; {len(und) if isinstance(und, list) else '?'} undecided pieces are not claimed" if und else ""))


def check_empty(obj, out):
    nm, prm, a0, a1 = _family(obj, out)
    gamma, ell = _gamma_ell(obj)
    reason = obj.get("reason", "norm")
    if reason == "divisibility":
        R0, R1 = _divisibility(a0, a1, gamma)
        tp = _unique_divisibility_point(R0, R1)
        if tp is not None:
            raise Reject(f"(1+z)^{gamma + 1} divides a_t for {prm} = {tp}" if tp != "all" else
                         f"(1+z)^{gamma + 1} divides a_t for every {prm}")
        out.checked.append(f"no {prm} makes (1+z)^{gamma + 1} divide a_t (remainders affine in {prm}, no common zero)")
        out.hypotheses[:] = [H_NORM]
        out.claim = f"{nm}: (1+z)^{gamma + 1} divides a_t for no {prm}: C^{gamma} cannot be certified this way"
        return
    if reason != "norm":
        raise CertificateFormatError(f"reason: unknown {reason!r}")
    window = _window(obj)
    b0, b1 = _family_difference(a0, a1, gamma)
    fam = DifferenceFamily(b0, b1, ell)
    ver = CoverVerifier(fam)
    outside, ohints = _triples(parse.field(obj, "outside"), "outside", "class", fam.M)
    pos = window[0]
    for lo, hi, _ in sorted(outside):
        if lo > pos:
            break
        pos = max(pos, hi)
    if pos < window[1]:
        raise Reject(f"the outside intervals do not cover the window (first gap at {prm} = {pos})")
    out.checked.append(f"the outside intervals cover the window [{window[0]}, {window[1]}]")
    _check_outside(ver, outside, window, out, prm, ohints)
    out.hypotheses[:] = [H_NORM, H_TAYLOR] + ([H_ROOTS] if ver.stats["roots"] else [])
    out.claim = f"{nm}: N_{ell}(b_{gamma}({prm})) >= 1 for every {prm} in [{window[0]}, {window[1]}]"


from .polytope import check_polytope  # noqa: E402  (regularity kinds, one module each)
from .spectral import check_spectral  # noqa: E402
from .holderexact import check_holder  # noqa: E402
from .twosided import check_two_sided  # noqa: E402

KINDS = {"norm": check_norm, "smoothness": check_smoothness, "point": check_point, "range": check_range, "empty": check_empty,
         "polytope": check_polytope, "spectral": check_spectral, "holder": check_holder, "two_sided": check_two_sided}
