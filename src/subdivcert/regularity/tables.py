"""The ``regularity`` producer: Hölder exponents of the DD 2N-point schemes, the B-splines, the DFH 2n-point
schemes and the D4 stand-in, each exact or a bracket with both ends certified (``subdivcert reproduce --only regularity``).

Writes ``regularity_dd.csv`` / ``.tex`` (DD N = 2..10, B-splines degree 1..8, the D4 stand-in),
``regularity_dfh.csv`` / ``.tex`` (DFH §5 R_H, n = 1..10, against the printed table) and, for every
scheme, the certificates that ``subdivcert check`` re-proves: ``certificates/regularity/<name>_holder.json``
where both sides are certified (it holds the polytope and spectral bodies), else ``<name>_polytope.json`` /
``<name>_spectral.json`` for the side that is.  Ledger rows (paper ``REGULARITY``) compare with the values the
literature prints, each with its source; a proved value that differs is a finding, never a reason to tune.
"""
from __future__ import annotations

import re
from fractions import Fraction

from ..certificates import fmt_decimal, fmt_rational
from ..families import bspline, deslauriers_dubuc, dfh_2n_point
from ..ledger import Claim
from ..schemes import Scheme
from .holder import certificates, holder_bounds

PAPER = "REGULARITY"
CERT_DIR = "certificates/regularity"
D4_STANDIN = "2131/3120,3691/3120,989/3120,-571/3120"  # rational stand-in for Daubechies' D4 mask (issue 10)

# Published values, copied as data with their source (compared with, never used as inputs)
LITERATURE = {
    "dd:4": ("2", "Daubechies-Lagarias 1992, Two-scale difference equations II, §4: DD 4-point exponent 2 (phi' log-Lipschitz, not Lipschitz)"),
    "dd:6": ("2.830", "Deslauriers-Dubuc 1989 / Daubechies-Lagarias 1992: DD 6-point Hölder exponent about 2.830"),
}
PUB_RH = {1: "1", 2: "2.67", 3: "3.51", 4: "4.11", 5: "4.56", 6: "5.27", 7: "5.62", 8: "6.17", 9: "6.49", 10: "7.15"}  # DFH 2005 §5 table


def _schemes():
    out = [("dd", N, deslauriers_dubuc(N)) for N in range(2, 11)]
    out += [("bspline", d, bspline(d)) for d in range(1, 9)]
    out.append(("d4-standin", 0, Scheme.from_mask([Fraction(x) for x in D4_STANDIN.split(",")], 0, name="d4-standin")))
    out += [("dfh2n", n, dfh_2n_point(n)) for n in range(1, 11)]
    return out


def _task(item):
    fam, n, s = item
    res = holder_bounds(s)
    return fam, n, s, res, certificates(res)


def _stem(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name)


def _row(fam, n, s, res):
    lo, up = res.lower, res.upper
    reason = ""
    if res.exact is None:
        if lo is not None and lo.method == "polytope" and lo.polytope.mode == "relaxed":
            reason = "leading eigenvalue irrational: polytope proved at a rational rho just above it (bracket)"
        elif res.polytope_status != "closed":
            reason = f"polytope: {res.polytope_reason}"
    return [s.name, fmt_rational(lo.value) if lo else "", fmt_decimal(lo.value, 10, "down") if lo else "", lo.method if lo else "",
            fmt_rational(up.value) if up else "", fmt_decimal(up.value, 10, "up") if up else "",
            res.exact or "", (up.closed_form or "") if up else "", res.polytope_status, reason]


HEADER = ["scheme", "lower", "lower_decimal", "lower_method", "upper", "upper_decimal", "exact", "upper_closed_form", "polytope", "reason"]


# ------------------------------------------------------------------ CLLY S_L: two-sided C^gamma ranges
# Table 4 rows of L = 1..4.  L = 5..8 work too (``subdivcert range clly:L --gamma G --sides both``; docs/regularity.md has
# the measured table), but they cost 2-25 s of CPU and 2-70 MB of certificate per row (300 MB in all): not committed.
CLLY_LS = range(1, 5)
CLLY_RANGES = True  # part of this producer


def _clly_rows():
    from ..families import clly
    from ..papers.clly2006 import TABLE4_PRINTED

    out = []
    for L in CLLY_LS:
        fam = clly(L)
        for g in sorted(TABLE4_PRINTED.get(L, {})):
            if g >= 1 and fam.divisibility_points(g) is None:
                out.append((L, g))
    return out


def _clly_task(item):
    from ..families import clly
    from .ranges import two_sided

    L, g = item
    return L, g, two_sided(clly(L), g)


def _ends(res):
    """The exact ends t*_lo, t*_hi of the necessary pieces next to the (first) component, as ``(value_lo, value_hi, text)``
    (a rational or the isolating interval's inner end), or None for a side without one."""
    lo = hi = None
    for _c, sd in res.sides:
        if sd.piece is None or sd.piece.end is None:
            continue
        e = sd.piece.end
        v = Fraction(e["rational"]) if "rational" in e else Fraction(e["isolating"][0 if sd.direction > 0 else 1])
        if sd.direction > 0:
            hi = (v, e)
        else:
            lo = (v, e)
    return lo, hi


CLLY_HEADER = ["L", "gamma", "l13_lower", "l13_upper", "l13_length", "proved_lower", "proved_upper", "proved_length",
               "end_lower", "end_upper", "end_length", "gain_at_least", "gain_at_most", "gap_max", "certificate"]


def _clly_outputs(ctx, results) -> list[Claim]:
    rows, claims = [], []
    for L, g, res in results:
        cert = f"{CERT_DIR}/clly_S{L}_C{g}_two_sided.json"
        ctx.write_json(cert, res.record())
        comps = res.range_result.components
        if not comps:
            continue
        l13_lo, l13_hi = comps[0].cover[0][0], comps[-1].cover[-1][1]
        (p_lo, p_hi, _o1, _o2) = res.c_gamma()[0]
        e_lo, e_hi = _ends(res)
        end_len = (e_hi[0] - e_lo[0]) if (e_lo and e_hi) else None
        l13_len, p_len = l13_hi - l13_lo, p_hi - p_lo
        gap = res.gap_width()
        rows.append([L, g, fmt_decimal(l13_lo, 12), fmt_decimal(l13_hi, 12), fmt_decimal(l13_len, 12, "down"),
                     fmt_decimal(p_lo, 12), fmt_decimal(p_hi, 12), fmt_decimal(p_len, 12, "down"),
                     e_lo[1]["decimal"] if e_lo else "", e_hi[1]["decimal"] if e_hi else "",
                     fmt_decimal(end_len, 12, "up") if end_len is not None else "",
                     fmt_decimal(p_len - l13_len, 12, "down"), fmt_decimal(end_len - l13_len, 12, "up") if end_len is not None else "",
                     fmt_decimal(gap, 3, "up") if gap is not None else "", cert])
        if end_len is None:
            continue
        _lo, _hi, olo, ohi = res.c_gamma()[0]

        def _iv(a, b, oa, ob, inner: bool):
            """``A < omega <= B``: each end truncated toward the inside of the proved set."""
            ra, rb = ("up", "down") if inner else ("down", "up")
            return f"{fmt_decimal(a, 10, ra) if a else '0'} {'<' if oa else '<='} omega {'<' if ob else '<='} {fmt_decimal(b, 10, rb) if b else '0'}"

        pieces = [f"not C^{g} for {_iv(pc.lo, pc.hi, pc.open_lo, pc.open_hi, True)}" for pc in res.not_c_gamma()]
        claims.append(Claim(PAPER, f"clly-S{L}-C{g}-true-range", "CLLY 2006 Table 4 (l = 13), both sides",
                            f"S_{L} is C^{g} exactly on an interval longer than the l = 13 one (omega)",
                            f"[{fmt_decimal(l13_lo, 8)}, {fmt_decimal(l13_hi, 8)}] (l = 13, sufficient only)",
                            "; ".join([f"C^{g} for {_iv(p_lo, p_hi, olo, ohi, True)}"] + pieces),
                            "improved", cert,
                            f"the exact ends {e_lo[1]['decimal']} and {e_hi[1]['decimal']} lie in the undecided gaps (at most "
                            f"{fmt_decimal(gap, 3, 'up')} wide): the true C^{g} interval is longer than the l = 13 one by between "
                            f"{fmt_decimal(p_len - l13_len, 8, 'down')} and {fmt_decimal(end_len - l13_len, 8, 'up')}; "
                            "sufficient: the N_13 cover extended by polytope neighbourhoods (JSR < 1); necessary: a real eigenvalue of "
                            "T_w(b_(gamma-1)) beyond 2^-|w| with exact injectivity on whole omega-intervals (kind two_sided)"))
    ctx.write_table("regularity_clly_ranges", CLLY_HEADER, rows)
    return claims


def _norm_certificate(s, lo) -> dict:
    """Kind ``smoothness`` (docs/certificates.md): ``N_l(b_gamma) == norm`` (or ``<= bound``) ``< 1``."""
    from ..certificates import FORMAT, scheme_record

    rec = {"format": FORMAT, "kind": "smoothness", "scheme": scheme_record(s), "gamma": lo.gamma, "ell": lo.ell,
           "hypotheses": ["Dyn 1992 Thm 3.4 / Dyn-Levin 2002 Cor. 4.11: N_l(b_gamma) < 1 implies C^gamma",
                          "Rioul 1992 / Dyn-Levin 2002 §4: then alpha >= gamma + min(1, -log2(N_l(b_gamma))/l)"]}
    if lo.norm_exact is not None:
        rec["norm"] = fmt_rational(lo.norm_exact)
        rec["claim"] = f"{s.name} is C^{lo.gamma}: N_{lo.ell}(b_{lo.gamma}) = {lo.norm_exact} < 1"
    else:
        rec["bound"] = fmt_rational(lo.norm_bound)
        rec["claim"] = f"{s.name} is C^{lo.gamma}: N_{lo.ell}(b_{lo.gamma}) <= {lo.norm_bound} < 1"
    return rec


def _any_task(item):
    kind, x = item
    return kind, (_task(x) if kind == "scheme" else _clly_task(x))


def _schedule() -> list:
    """Every task of the producer, the costliest first (CLLY two-sided rows by descending L: a speed-up only,
    so that two workers finish together; the outputs are written in a fixed order whatever the schedule)."""
    clly_items = sorted(_clly_rows(), key=lambda it: (-it[0], -it[1])) if CLLY_RANGES else []
    return [("clly", it) for it in clly_items] + [("scheme", it) for it in _schemes()]


def produce(ctx) -> list[Claim]:
    done = ctx.map(_any_task, _schedule(), label="regularity")
    results = [r for kind, r in done if kind == "scheme"]  # _schemes() order
    clly_results = sorted((r for kind, r in done if kind == "clly"), key=lambda r: (r[0], r[1]))
    claims = []
    rows_dd, rows_dfh = [], []
    for fam, n, s, res, certs in results:
        for kind, rec in certs.items():
            if kind != "holder" and "holder" in certs:
                continue  # the holder certificate holds both bodies (and the checker re-proves both): no copies
            ctx.write_json(f"{CERT_DIR}/{_stem(s.name)}_{kind}.json", rec)
        row = _row(fam, n, s, res)
        (rows_dfh if fam == "dfh2n" else rows_dd).append(row)
        cert = next((f"{CERT_DIR}/{_stem(s.name)}_{k}.json" for k in ("holder", "spectral", "polytope") if k in certs), "")
        lo, up = res.lower, res.upper
        if lo is not None and lo.method == "norm" and "holder" not in certs:
            # the lower bound is a norm's (alpha >= gamma + min(1, -log2 N_l / l)): its smoothness certificate, so that
            # the ledger row can be tied to both of its numbers (check --claims)
            ncert = f"{CERT_DIR}/{_stem(s.name)}_norm_C{lo.gamma}.json"
            ctx.write_json(ncert, _norm_certificate(s, lo))
            cert = "; ".join([ncert] + ([cert] if cert else []))
        ours = (f"exactly {res.exact}" if res.exact else f"[{fmt_decimal(lo.value, 10, 'down')}, {fmt_decimal(up.value, 10, 'up')}]"
                if lo and up else "unknown")
        if s.name in LITERATURE:
            pub, src = LITERATURE[s.name]
            pv = Fraction(pub)
            tol = Fraction(1, 2 * 10 ** (len(pub.split(".")[1]) if "." in pub else 0)) if "." in pub else Fraction(0)
            ok = lo is not None and up is not None and lo.value <= pv + tol and up.value >= pv - tol
            claims.append(Claim(PAPER, f"holder-{s.name}", src.split(":")[0], f"Hölder exponent of the {s.name} scheme", pub, ours,
                                "reproduced" if ok else "differs", cert, src + ("; ours: " + "; ".join(res.statements))))
        if fam == "dfh2n" and lo is not None and up is not None:
            pub = PUB_RH[n]
            pv = Fraction(pub)
            status = "improved" if lo.value > pv + Fraction(1, 200) or res.exact else ("reproduced" if lo.value >= pv - Fraction(1, 200) else "unverifiable")
            claims.append(Claim(PAPER, f"dfh-RH-n{n}", "DFH 2005 §5, table R_H", f"Hölder regularity of the DFH {2 * n}-point scheme (printed: a lower bound)",
                                pub, ours, status, cert,
                                f"lower: {lo.method}" + (f" ({lo.polytope.mode}, rho = {lo.polytope.rho})" if lo.method == "polytope" else "")
                                + f"; upper: eigenvalue of T_{''.join(map(str, up.word))} at gamma = {up.gamma}"
                                + ("" if res.polytope_status == "closed" else f"; polytope {res.polytope_status}: {res.polytope_reason}")))
    ctx.write_table("regularity_dd", HEADER, rows_dd)
    ctx.write_table("regularity_dfh", ["published_RH"] + HEADER, [[PUB_RH[i + 1]] + r for i, r in enumerate(rows_dfh)])
    if CLLY_RANGES:
        claims += _clly_outputs(ctx, clly_results)
    return claims
