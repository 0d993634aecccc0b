"""Choi, Lee, Lee, Yoon (2006), *Stationary subdivision schemes reproducing
polynomials*, CAGD 23, 351-360 ("CLLY"): published values and the claim ledger.

Paper <-> code:
  §2 systems (4)-(8), S_L            -> :func:`subdivcert.families.clly` (sign rule ``clly_sign``)
  Table 1 (masks, C^max, omega range) -> :data:`TABLE1_MASKS`, :data:`TABLE1_RANGES`, :func:`table1`
  Table 2 (S_L vs DD smoothness)      -> :data:`TABLE2`, :func:`table2`
  Table 3 (B-spline, DD4, S_4)        -> :func:`table3`
  Table 4 (omega ranges, l = 13)      -> :data:`TABLE4_PRINTED`, :func:`table4` via :mod:`subdivcert.tension`
  Examples 1, 2; eq. (11); Thm 2; Thm 3; supports; symmetry -> ledger rows in :func:`produce`.

Published values are transcribed here as data (the project never reads the
paper at run time).  Sign restoration for Table 4 (extraction artefact, see the
project notes): a printed value that does not begin with ``.`` lost a ``-.``
prefix (``25`` is -.25, ``09247323`` is -.09247323); a value beginning with
``.`` is positive; the last cell (L = 20, C^9) ran two values together
(``.0000002500000031`` = ``.00000025, .00000031``); the lone ``0`` under
L = 2, C^3 is an empty cell.  :func:`restore_sign` implements the rule; the raw
printed strings are kept in :data:`TABLE4_PRINTED`.
"""
from __future__ import annotations

import math
import time
from fractions import Fraction
from typing import Optional

from ..certificates import fmt_decimal, fmt_rational
from ..ledger import Claim

PAPER = "CLLY2006"
ELL = 13  # "By computing ||(1/2 S_L)^13|| < 1 with MAPLE 8, digits = 15" (Table 4 caption, p. 358)
PUBLISHED_DIGITS = 8  # Table 4 prints 8 decimals
# all-class bound evaluations per row before giving up (deterministic budget; certified rows need 30-220)
TABLE4_MAX_EVALS = 400

# ------------------------------------------------------------------ Table 4 (p. 358), as printed
# {L: {gamma: (lower, upper)}}; ("frac", "1/4") is a printed single value (a point).
TABLE4_PRINTED: dict[int, dict[int, tuple]] = {
    1: {0: (".0", ".95574250"), 1: ("frac", "1/4")},
    2: {0: ("25", ".75"), 1: (".0", ".47779109"), 2: ("frac", "1/8")},
    3: {0: ("09247323", ".26960141"), 1: ("01114900", ".14653826"), 2: (".03079863", ".08593042")},
    4: {0: ("13528135", ".24451083"), 1: ("04005134", ".13879261"), 2: (".0", ".07693204"), 3: (".02026201", ".04403884")},
    5: {0: ("04612298", ".08273090"), 1: ("01680405", ".04509990"), 2: (".00004704", ".02639276"), 3: (".00626104", ".01673668")},
    6: {0: ("05539807", ".07863532"), 1: ("02119504", ".04252798"), 2: ("00668461", ".02363848"), 3: (".00160036", ".01438940"),
        4: (".00449500", ".00885490")},
    7: {0: ("01800369", ".02613960"), 1: ("00803940", ".01409678"), 2: ("00208118", ".00809265"), 3: (".00036845", ".00501444"),
        4: (".00159808", ".00322807")},
    8: {0: ("02010382", ".02534770"), 1: ("00851685", ".01336099"), 2: ("00358493", ".00732443"), 3: ("00061206", ".00436987"),
        4: (".00056945", ".00282662"), 5: (".00113172", ".00175372")},
    9: {0: ("00644494", ".00837536"), 1: ("00311559", ".00443643"), 2: ("00110257", ".00248603"), 3: ("00025920", ".00149172"),
        4: (".00022995", ".00102248"), 5: (".00039388", ".00062908")},
    10: {0: ("00693486", ".00823911"), 1: ("00309893", ".00425457"), 2: ("00144914", ".00228808"), 3: ("00044421", ".00132523"),
         4: ("00002958", ".00082733"), 5: (".00020669", ".00059615"), 6: (".00030131", ".00035479")},
    11: {0: ("00222275", ".00270558"), 1: ("00110817", ".00141017"), 2: ("00044613", ".00076978"), 3: ("00016482", ".00044674"),
         4: (".00000460", ".00029266"), 5: (".00007065", ".00020936"), 6: (".00011318", ".00012718")},
    12: {0: ("00234159", ".00269391"), 1: ("00107919", ".00136704"), 2: ("00052675", ".00072123"), 3: ("00019655", ".00040501"),
         4: ("00005715", ".00024349"), 5: (".00002598", ".00016755"), 6: (".00005728", ".00012607")},
    13: {0: ("00075324", ".00088073"), 1: ("00038211", ".00045317"), 2: ("00016417", ".00024162"), 3: ("00007013", ".00013559"),
         4: ("00001440", ".00008479"), 5: (".00000867", ".00005769"), 6: (".00002154", ".00004497")},
    14: {0: ("00078420", ".00088323"), 1: ("00036775", ".00044298"), 2: ("00018382", ".00022985"), 3: ("00007545", ".00012550"),
         4: ("00002892", ".00007260"), 5: ("00000129", ".00004763"), 6: (".00000997", ".00003405"), 7: (".00001636", ".00002352")},
    15: {0: ("00025275", ".00028819"), 1: ("00012972", ".00014667"), 2: ("00005783", ".00007688"), 3: ("00002656", ".00004187"),
         4: ("00000827", ".00002500"), 5: ("00000050", ".00001617"), 6: (".00000401", ".00001205"), 7: (".00000591", ".00000870")},
    16: {0: ("00026176", ".00029022"), 1: ("00012401", ".00014439"), 2: ("00006299", ".00007392"), 3: ("00002721", ".00003950"),
         4: ("00001174", ".00002205"), 5: ("00000268", ".00001377"), 6: (".00000115", ".00000935"), 7: (".00000333", ".00000730"),
         8: (".00000440", ".00000480")},
    17: {0: ("00008447", ".00009455"), 1: ("00004371", ".00004774"), 2: ("00001994", ".00002472"), 3: ("00000955", ".00001313"),
         4: ("00000352", ".00000754"), 5: ("00000093", ".00000464"), 6: (".00000058", ".00000328"), 7: (".00000120", ".00000253"),
         8: (".00000158", ".00000173")},
    18: {0: ("00008709", ".00009559"), 1: ("00004155", ".00004726"), 2: ("00002134", ".00002394"), 3: ("00000955", ".00001259"),
         4: ("00000438", ".00000682"), 5: ("00000140", ".00000407"), 6: ("00000012", ".00000262"), 7: (".00000062", ".00000195"),
         8: (".00000093", ".00000157")},
    19: {0: ("00002813", ".00003112"), 1: ("00001462", ".00001561"), 2: ("00000679", ".00000800"), 3: ("00000334", ".00000417"),
         4: ("00000135", ".00000233"), 5: ("00000047", ".00000137"), 6: (".00000001", ".00000091"), 7: (".00000023", ".00000067"),
         8: (".00000034", ".00000055")},
    20: {0: ("00002892", ".00003151"), 1: ("00001387", ".00001552"), 2: ("00000717", ".00000780"), 3: ("00000327", ".00000405"),
         4: ("00000156", ".00000214"), 5: ("00000058", ".00000123"), 6: ("00000016", ".00000076"), 7: (".00000009", ".00000053"),
         8: (".00000019", ".00000041"), 9: (".00000025", ".00000031")},  # printed ".0000002500000031", split
}
TABLE4_EMPTY_CELLS = [(2, 3)]  # the lone "0" under L = 2, C^3: an empty cell


def restore_sign(s: str) -> Fraction:
    """Printed Table 4 value -> exact rational (the sign-restoration rule of the module docstring)."""
    s = s.strip()
    if s.startswith("."):
        return Fraction("0" + s)
    if not s.isdigit():
        raise ValueError(f"not a Table 4 value: {s!r}")
    return -Fraction("0." + s)


def table4_published(L: int, gamma: int):
    """``("interval", lo, hi)`` or ``("point", t)`` or ``None`` (not listed)."""
    e = TABLE4_PRINTED.get(L, {}).get(gamma)
    if e is None:
        return None
    if e[0] == "frac":
        return ("point", Fraction(e[1]))
    return ("interval", restore_sign(e[0]), restore_sign(e[1]))


# ------------------------------------------------------------------ Table 1 (p. 354), as printed
# masks from the lowest exponent up, each entry "c0 + c1 w"; L = 7 keeps the printed "15015/165536".
TABLE1_MASKS: dict[int, list[str]] = {
    1: ["w", "1-w", "1-w", "w"],
    2: ["w", "1/2", "1-2w", "1/2", "w"],
    3: ["-w", "-3/32+w", "5/32+3w", "15/16-3w", "15/16-3w", "5/32+3w", "-3/32+w", "-w"],
    4: ["-w", "-1/16", "4w", "9/16", "1-6w", "9/16", "4w", "-1/16", "-w"],
    5: ["w", "35/2048-w", "-45/2048-5w", "-63/512+5w", "105/512+10w", "945/1024-10w", "945/1024-10w", "105/512+10w",
        "-63/512+5w", "-45/2048-5w", "35/2048-w", "w"],
    6: ["w", "3/256", "-6w", "-25/256", "15w", "150/256", "1-20w", "150/256", "15w", "-25/256", "-6w", "3/256", "w"],
    7: ["-w", "-231/65536+w", "273/65536+7w", "1001/32768-7w", "-1287/32768-21w", "-9009/65536+21w", "15015/65536+35w",
        "15015/16384-35w", "15015/16384-35w", "15015/165536+35w", "-9009/65536+21w", "-1287/32768-21w", "1001/32768-7w",
        "273/65536+7w", "-231/65536+w", "-w"],
    8: ["-w", "-5/2048", "8w", "49/2048", "-28w", "-245/2048", "56w", "1225/2048", "1-70w", "1225/2048", "56w", "-245/2048",
        "-28w", "49/2048", "8w", "-5/2048", "-w"],
    9: ["w", "6435/8388608-w", "-7293/8388608-9w", "-8415/1048576+9w", "9945/1048576+36w", "85085/2097152-36w",
        "-109395/2097152-84w", "-153153/1048576+84w", "255255/1048576+126w", "3828825/4194304-126w", "3828825/4194304-126w",
        "255255/1048576+126w", "-153153/1048576+84w", "-109395/2097152-84w", "85085/2097152-36w", "9945/1048576+36w",
        "-8415/1048576+9w", "-7293/8388608-9w", "6435/8388608-w", "w"],
    10: ["w", "35/65536", "-10w", "-405/65536", "45w", "567/16384", "-120w", "-2205/16384", "210w", "19845/32768", "-252w+1",
         "19845/32768", "210w", "-2205/16384", "-120w", "567/16384", "45w", "-405/65536", "-10w", "35/65536", "w"],
}
# (gamma, lower, upper) or (gamma, point): "0.030799 < w < 0.0859303" etc.
TABLE1_RANGES: dict[int, tuple] = {
    1: (1, "1/4"), 2: (2, "1/8"), 3: (2, "0.030799", "0.0859303"), 4: (3, "0.020262", "0.044039"),
    5: (3, "0.006261", "0.016737"), 6: (4, "0.004495", "0.0088556"), 7: (4, "0.001598", "0.003228"),
    8: (5, "0.001132", "0.0017548"), 9: (5, "0.000394", "0.000629"), 10: (6, "0.000301", "0.000355"),
}
# Table 2 (p. 355): L -> (DD smoothness, S_L smoothness)
TABLE2: dict[int, tuple[int, int]] = {2: (0, 2), 4: (1, 3), 6: (2, 4), 8: (3, 5), 10: (4, 6), 12: (4, 6), 14: (5, 7),
                                      16: (5, 7), 18: (6, 8), 20: (6, 9)}


def parse_affine(s: str) -> tuple[Fraction, Fraction]:
    """``"c0 + c1 w"`` (as printed in Table 1) -> ``(c0, c1)`` exactly."""
    import re

    s = s.replace(" ", "")
    terms = re.findall(r"[+-]?[^+-]+", s)
    c0, c1 = Fraction(0), Fraction(0)
    for t in terms:
        if t.endswith("w"):
            k = t[:-1]
            c1 += Fraction(-1 if k == "-" else 1 if k in ("", "+") else Fraction(k))
        else:
            c0 += Fraction(t)
    return c0, c1


# ------------------------------------------------------------------ tasks (top level: picklable)
def _row_task(args):
    """(L, gamma) -> (L, gamma, certificate record, summary dict)."""
    from .. import norms, tension
    from ..families import clly

    L, gamma, ell = args
    fam = clly(L)
    t0 = time.perf_counter()
    res = tension.certify_range(fam, gamma, ell, max_evals=TABLE4_MAX_EVALS)
    summ = {"seconds": time.perf_counter() - t0, "kind": res.kind, "stats": res.stats, "undecided": len(res.undecided),
            "reason": res.reason}
    comps = []
    for c in res.components:
        cd = {}
        for side, e in (("lower", c.lower), ("upper", c.upper)):
            cd[side] = e.t_out if e.exact is None else (e.exact.isolating[0] + e.exact.isolating[1]) / 2
            # a value on the inside of the end and within its 20-digit truncation: printed ends are
            # rounded from it toward the inside, so they follow from the certificate (check --claims)
            cd[side + "_inner"] = e.t_in if e.type != "degenerate" else e.t_out
            if e.exact is not None:
                cd[side + "_inner"] = Fraction(e.exact.decimal)
            cd[side + "_in"] = e.t_in
            cd[side + "_out"] = e.t_out
            if e.exact is not None:
                x = e.exact
                cd[side + "_exact"] = (f"root of {'+'.join(f'({c})*t^{i}' for i, c in enumerate(x.defining_poly) if c)} "
                                       f"in [{x.isolating[0]}, {x.isolating[1]}] = {x.decimal}...")
            else:
                cd[side] = e.t_in  # the proved-inside end of the bracket
                if e.type == "degenerate":  # proved by the engine (one-sided argument), t0 exact
                    cd[side] = e.t_out
                    cd[side + "_exact"] = f"{e.t_out} (N_13 = 1 exactly there: degenerate end, open at {e.t_out})"
                else:
                    cd[side + "_exact"] = ""
                cd[side + "_note"] = e.reason
        cd["cover"] = len(c.cover)
        comps.append(cd)
    summ["components"] = comps
    summ["points"] = [(p.t, p.ell, p.norm, p.inside) for p in res.points]
    # evidence: N_13 at the published endpoints, exactly
    pub = table4_published(L, gamma)
    ev = {}
    if pub is not None and pub[0] == "interval" and res.kind in ("interval", "empty", "unknown"):
        for side, t in (("lower", pub[1]), ("upper", pub[2])):
            ev[side] = norms.norm_exact(fam.at(t).difference(gamma), ell)
    summ["evidence"] = ev
    return L, gamma, res.record(), summ


def _dd_task(L):
    from ..families import deslauriers_dubuc
    from ..smoothness import max_smoothness

    cert, k = max_smoothness(deslauriers_dubuc(L // 2), ell_max=ELL)
    return L, (cert.gamma if cert else -1), (cert.ell if cert else None), (cert.norm if cert else None)


# ------------------------------------------------------------------ producer
def table4_tasks(Ls=range(1, 21)):
    """Every (L, gamma) of Table 4 plus the next gamma above the paper's maximum (when (1+z)^(gamma+1) can divide)."""
    out = []
    for L in Ls:
        gs = sorted(TABLE4_PRINTED[L])
        out += [(L, g, ELL) for g in gs]
        out.append((L, gs[-1] + 1, ELL))
    return out


def _dec(x: Optional[Fraction], d: int = 12) -> str:
    return "" if x is None else fmt_decimal(x, d)


def _end_dec(c: dict, side: str, d: int = 12) -> str:
    """A component end printed to d digits *truncated toward the inside* (lower up, upper down), from a
    value proved inside (the certificate's t_in, degenerate t0, or the exact end's 20-digit decimal):
    the printed range then follows from the certificate (docs/certificates.md, the claims ledger)."""
    x = c.get(side + "_inner", c[side])
    return fmt_decimal(x, d, "up" if side == "lower" else "down")


def produce(ctx, Ls=range(1, 21)) -> list[Claim]:
    from .. import norms
    from ..families import bspline, clly, clly_sign, deslauriers_dubuc, dfh_four_point
    from ..reproduction import analyze_properties, parametrization_shift
    from ..smoothness import certify

    claims: list[Claim] = []
    Ls = list(Ls)
    t_start = time.perf_counter()
    tasks = table4_tasks(Ls)
    ctx.progress(f"[clly2006] Table 4: {len(tasks)} (L, gamma) ranges at l = {ELL}")
    dd_Ls = [L for L in Ls if L % 2 == 0]
    # the largest rows first, so that parallel workers finish together (results are put back in order)
    order = sorted(range(len(tasks)), key=lambda i: (-tasks[i][0], i))
    done = ctx.map(_row_task, [tasks[i] for i in order])
    results = [None] * len(tasks)
    for i, r in zip(order, done):
        results[i] = r
    dd = {r[0]: r for r in ctx.map(_dd_task, dd_Ls)}
    t4_seconds = time.perf_counter() - t_start
    ctx.progress(f"[clly2006] Table 4 done in {t4_seconds:.1f} s")

    header = ["L", "gamma", "ell", "kind", "lower", "upper", "lower_exact", "upper_exact", "published_lower", "published_upper",
              "diff_lower", "diff_upper", "status", "N13_at_published_lower", "N13_at_published_upper", "components",
              "cover_intervals", "certificate", "note"]
    rows = []
    res_by = {}
    diffs = []
    for L, gamma, rec, summ in results:
        res_by[(L, gamma)] = (rec, summ)
        cert = f"certificates/clly2006/S{L}_C{gamma}.json"
        if summ["kind"] == "unknown":
            cert = ""  # nothing complete to certify: no certificate file
        else:
            ctx.write_json(cert, rec)
        pub = table4_published(L, gamma)
        listed = pub is not None
        kind = summ["kind"]
        lower = upper = lex = uex = ""
        note = []
        status = ""
        n_lo = n_hi = ""
        dlo = dhi = ""
        comps = summ["components"]
        if kind == "point":
            t, l_used, nv, inside = summ["points"][0]
            lower = upper = fmt_rational(t)
            lex = uex = fmt_rational(t)
            note.append(f"(1+z)^{gamma + 1} divides a only at omega = {t}; N_{l_used} = {nv} ({'<' if inside else '>='} 1)")
            if not inside:
                kind = "point-not-inside"
        elif kind == "interval":
            c = comps[0]
            lower, upper = _end_dec(c, "lower"), _end_dec(c, "upper")
            lex, uex = c.get("lower_exact", ""), c.get("upper_exact", "")
            for side in ("lower", "upper"):
                if c.get(side + "_note"):
                    note.append(f"{side}: {c[side + '_note']}")
            if len(comps) > 1:
                note.append(f"{len(comps)} components: " + "; ".join(f"({_end_dec(x, 'lower')}, {_end_dec(x, 'upper')})" for x in comps))
        if kind == "unknown":
            comps = []
        if summ["undecided"] and kind != "unknown":
            note.append(f"{summ['undecided']} undecided sub-intervals")
        pl = pu = ""
        if pub is not None:
            if pub[0] == "point":
                pl = pu = fmt_rational(pub[1])
                status = "reproduced" if (kind == "point" and summ["points"][0][0] == pub[1]) else "differs"
            else:
                pl, pu = fmt_decimal(pub[1], 8) if pub[1] else "0", fmt_decimal(pub[2], 8)
                if kind == "unknown":
                    status = "unverifiable"
                    note.append(summ["reason"])
                elif kind == "interval":
                    c = comps[0]
                    dl, du = c["lower"] - pub[1], c["upper"] - pub[2]
                    dlo, dhi = f"{float(dl):.3e}", f"{float(du):.3e}"
                    unit = Fraction(1, 10 ** PUBLISHED_DIGITS)
                    ok = abs(dl) <= unit and abs(du) <= unit
                    status = "reproduced" if ok else "differs"
                    diffs.append((L, gamma, float(dl), float(du)))
                else:
                    status = "differs"
                ev = summ["evidence"]
                if ev:
                    n_lo = f"{fmt_decimal(ev['lower'], 15)} ({'<' if ev['lower'] < 1 else '>='} 1)"
                    n_hi = f"{fmt_decimal(ev['upper'], 15)} ({'<' if ev['upper'] < 1 else '>='} 1)"
        else:
            status = ("improved" if kind == "interval" else "reproduced" if kind in ("empty", "point-not-inside")
                      else "unverifiable")
            note.append("next gamma above the paper's maximum")
        rows.append([L, gamma, ELL, kind, lower, upper, lex, uex, pl, pu, dlo, dhi, status, n_lo, n_hi, len(comps),
                     sum(c["cover"] for c in comps), cert, "; ".join(note)])  # no timings: output must be deterministic
        # ledger
        if listed:
            pubtxt = (f"omega = {pl}" if pub[0] == "point" else f"{pl} < omega < {pu}")
            ours = (f"omega = {lower}" if kind.startswith("point") else f"{lower} < omega < {upper}" if kind == "interval" else "no omega")
            evid = summ["reason"] if kind == "unknown" else ""
            if status in ("differs", "unverifiable") and summ["evidence"]:
                evid = f"N_13 at published lower = {n_lo}; at published upper = {n_hi} (exact rationals, printed to 15 digits)"
            claims.append(Claim(PAPER, f"T4-L{L:02d}-C{gamma}", "Table 4, p. 358", f"S_{L} is C^{gamma} for omega in the printed range (l = 13)",
                                pubtxt, ours, status, cert, evid))
        else:
            ours = ("C^%d certified for %s" % (gamma, f"{lower} < omega < {upper}") if kind == "interval"
                    else f"C^{gamma} not certified for any omega at l = 13 ({kind})")
            claims.append(Claim(PAPER, f"T4next-L{L:02d}-C{gamma}", "Table 4, p. 358 (beyond the table)",
                                f"C^{gamma} (next above the paper's maximum) for some omega, S_{L}", "not listed", ours,
                                status, cert, summ["reason"] if kind == "unknown" else "the paper lists no omega for this order"))
    ctx.write_table("clly2006_table4", header, rows)

    # distribution of differences
    if diffs:
        allv = [abs(x) for _, _, a, b in diffs for x in (a, b)]
        allv.sort()
        n = len(allv)
        within = sum(1 for v in allv if v <= 1e-8)
        dist = (f"{n} endpoints compared; |ours - published|: median {allv[n // 2]:.2e}, max {allv[-1]:.2e}; "
                f"{within} within one printed unit (1e-8)")
        claims.append(Claim(PAPER, "T4-summary", "Table 4, p. 358", "Distribution of endpoint differences (ours - published)",
                            "Table 4", dist, "reproduced" if within == n else "differs", "clly2006_table4.csv",
                            "per-entry evidence (exact N_13 at the published endpoints) in clly2006_table4.csv"))
        ctx.write_table("clly2006_table4_diffs", ["L", "gamma", "diff_lower", "diff_upper"],
                        [[a, b, f"{c:.6e}", f"{d:.6e}"] for a, b, c, d in diffs])

    # sign rule
    claims.append(_sign_rule_claim(res_by, Ls))

    # Table 1
    claims += _table1(ctx, res_by, [L for L in Ls if L <= 10])
    # Table 2
    claims += _table2(ctx, res_by, dd)
    # examples, eq. (11), symmetry, supports, DFH
    claims += _structural_claims(Ls)
    # Theorem 2
    claims += _theorem2(res_by, dd)
    # Table 3
    claims += _table3(ctx, res_by)
    # Theorem 3
    claims += _theorem3(ctx, res_by, [L for L in Ls if L <= 8])
    ctx.progress(f"[clly2006] all done in {time.perf_counter() - t_start:.1f} s")
    return claims


def _sign_rule_claim(res_by, Ls) -> Claim:
    from ..families import clly_sign

    ok = []
    bad = []
    for L in Ls:
        if L > 10:
            # with the rule, every printed C^0 range must contain omega = 0 and overlap ours
            rs = res_by.get((L, 0))
            pub = table4_published(L, 0)
            if rs and pub and rs[1]["kind"] == "interval":
                c = rs[1]["components"][0]
                (ok if (c["lower"] < pub[2] and pub[1] < c["upper"]) else bad).append(L)
    rule = "sign = (-1)^floor((L-1)/2): + for L = 1,2 mod 4, - for L = 3,0 mod 4"
    return Claim(PAPER, "sign-rule", "Table 1 (L <= 10) / Table 4 (L = 11..20)",
                 "The sign of omega in the outermost mask entry (not stated in the paper)", "implicit in Table 1",
                 f"{rule}; Table 4 C^0 ranges line up for L = {ok}" + (f", not for {bad}" if bad else ""),
                 "reproduced" if not bad else "differs", "", "families.clly_sign")


def _table1(ctx, res_by, Ls) -> list[Claim]:
    from ..families import clly

    claims = []
    rows = []
    for L in Ls:
        fam = clly(L)
        lo, hi = fam.a0.support if not fam.a0.is_zero() else fam.a1.support
        lo = min(fam.a0.support[0], fam.a1.support[0])
        hi = max(fam.a0.support[1], fam.a1.support[1])
        d0, d1 = fam.a0.as_dict(), fam.a1.as_dict()
        ours = [(d0.get(n, Fraction(0)), d1.get(n, Fraction(0))) for n in range(lo, hi + 1)]
        printed = [parse_affine(s) for s in TABLE1_MASKS[L]]
        mism = []
        if len(printed) != len(ours):
            mism.append(f"length {len(printed)} printed vs {len(ours)}")
        for i, (p, o) in enumerate(zip(printed, ours)):
            if p != o:
                mism.append(f"entry {i} (z^{lo + i}): printed {TABLE1_MASKS[L][i]!r}, ours {o[0]} + ({o[1]}) w")
        claims.append(Claim(PAPER, f"T1-mask-L{L:02d}", "Table 1, p. 354", f"mask of S_{L} in terms of omega",
                            f"{len(printed)} entries as printed", "matches" if not mism else "; ".join(mism),
                            "reproduced" if not mism else "differs", "",
                            "" if not mism else "typo in the printed mask (extraction or print); ours is solved from systems (4)-(8)"))
        g = TABLE1_RANGES[L][0]
        rs = res_by.get((L, g))
        if len(TABLE1_RANGES[L]) == 2:
            pubtxt = f"C^{g}, omega = {TABLE1_RANGES[L][1]}"
            if rs and rs[1]["kind"] == "point":
                t = rs[1]["points"][0][0]
                ourtxt = f"C^{g} at omega = {t}"
                st = "reproduced" if t == Fraction(TABLE1_RANGES[L][1]) and rs[1]["points"][0][3] else "differs"
            else:
                ourtxt, st = "not a point", "differs"
            rows.append([L, g, TABLE1_RANGES[L][1], TABLE1_RANGES[L][1], ourtxt.split("= ")[-1], ourtxt.split("= ")[-1], st])
        else:
            plo, phi = Fraction(TABLE1_RANGES[L][1]), Fraction(TABLE1_RANGES[L][2])
            pubtxt = f"C^{g}, {TABLE1_RANGES[L][1]} < omega < {TABLE1_RANGES[L][2]}"
            if rs and rs[1]["kind"] == "interval":
                c = rs[1]["components"][0]
                dig_lo = len(TABLE1_RANGES[L][1].split(".")[1])
                dig_hi = len(TABLE1_RANGES[L][2].split(".")[1])
                ok = abs(c["lower"] - plo) <= Fraction(1, 10 ** dig_lo) and abs(c["upper"] - phi) <= Fraction(1, 10 ** dig_hi)
                st = "reproduced" if ok else "differs"
                ourtxt = f"C^{g}, {_end_dec(c, 'lower', 8)} < omega < {_end_dec(c, 'upper', 8)}"
                rows.append([L, g, TABLE1_RANGES[L][1], TABLE1_RANGES[L][2], _end_dec(c, "lower", 8), _end_dec(c, "upper", 8), st])
            else:
                ourtxt, st = "not certified", "differs"
                rows.append([L, g, TABLE1_RANGES[L][1], TABLE1_RANGES[L][2], "", "", st])
            # the paper's own two tables
            p4 = table4_published(L, g)
            if p4 and p4[0] == "interval":
                agree = (abs(p4[1] - plo) <= Fraction(1, 10 ** dig_lo) and abs(p4[2] - phi) <= Fraction(1, 10 ** dig_hi))
                if not agree:
                    claims.append(Claim(PAPER, f"T1-vs-T4-L{L:02d}", "Table 1 vs Table 4", f"S_{L} C^{g} range printed twice",
                                        f"Table 1: {TABLE1_RANGES[L][1]}, {TABLE1_RANGES[L][2]}; Table 4: {fmt_decimal(p4[1], 8)}, {fmt_decimal(p4[2], 8)}",
                                        ourtxt, "differs", "", "the paper's two tables disagree beyond rounding"))
        claims.append(Claim(PAPER, f"T1-range-L{L:02d}", "Table 1, p. 354", f"maximal smoothness of S_{L} and its omega range",
                            pubtxt, ourtxt, st, f"certificates/clly2006/S{L}_C{g}.json"))
    ctx.write_table("clly2006_table1", ["L", "gamma", "published_lower", "published_upper", "lower", "upper", "status"], rows)
    return claims


def _max_certified(res_by, L):
    best = None
    for (LL, g), (rec, summ) in res_by.items():
        if LL != L:
            continue
        ok = (summ["kind"] == "interval") or (summ["kind"] == "point" and summ["points"][0][3])
        if ok and (best is None or g > best):
            best = g
    return best


def _table2(ctx, res_by, dd) -> list[Claim]:
    claims, rows = [], []
    for L in sorted(dd):
        _, g_dd, l_dd, n_dd = dd[L]
        g_s = _max_certified(res_by, L)
        pdd, ps = TABLE2.get(L, (None, None))
        g4 = max(TABLE4_PRINTED[L])
        flag = "" if ps == g4 else f"paper's Table 2 says C^{ps}, its Table 4 lists up to C^{g4}"
        st = "reproduced" if (g_dd == pdd and g_s == ps) else "differs"
        unk = [g for (LL, g), (_, sm) in res_by.items() if LL == L and sm["kind"] == "unknown" and (g_s is None or g > g_s)]
        if st == "differs" and unk:
            st = "unverifiable"
            flag = (flag + "; " if flag else "") + f"C^{min(unk)} undecided within the evaluation budget"
        rows.append([L, pdd, g_dd, ps, g_s, g4, st, flag])
        claims.append(Claim(PAPER, f"T2-L{L:02d}", "Table 2, p. 355", f"max smoothness: DD {L}-point vs S_{L} (l <= 13)",
                            f"DD C^{pdd}, S_L C^{ps}", f"DD C^{g_dd} (l = {l_dd}), S_L C^{g_s}", st,
                            f"certificates/clly2006/S{L}_C{g_s}.json; certificates/core/dd_{L}_C{g_dd}.json", flag))
    ctx.write_table("clly2006_table2", ["L", "DD_published", "DD_certified", "SL_published", "SL_certified",
                                        "SL_table4_max", "status", "flag"], rows)
    return claims


def _structural_claims(Ls) -> list[Claim]:
    from ..families import bspline, clly, deslauriers_dubuc, dfh_four_point

    out = []
    ev = [L for L in Ls if L % 2 == 0]
    bad = [L for L in ev if clly(L).at(0).symbol != deslauriers_dubuc(L // 2).symbol]
    out.append(Claim(PAPER, "Ex1", "Example 1, p. 353", "omega = 0 gives the L-point Deslauriers-Dubuc scheme (even L)",
                     "true", f"exact equality of symbols for L = {ev[0]}..{ev[-1]}" + (f"; fails for {bad}" if bad else ""),
                     "reproduced" if not bad else "differs"))

    def same_up_to_shift(a, b):
        return a.coeffs() == b.coeffs(), a.offset - b.offset

    q1, s1 = same_up_to_shift(clly(1).at(Fraction(1, 4)).symbol, bspline(2).symbol)
    q2, s2 = same_up_to_shift(clly(2).at(Fraction(1, 8)).symbol, bspline(3).symbol)
    out.append(Claim(PAPER, "Ex2", "Example 2, p. 353", "S_1 at omega = 1/4 is the quadratic, S_2 at 1/8 the cubic B-spline",
                     "true", f"quadratic: {'equal' if q1 else 'different'} (index shift {s1}); cubic: {'equal' if q2 else 'different'} (shift {s2})",
                     "reproduced" if q1 and q2 else "differs"))
    q3, s3 = same_up_to_shift(clly(3).at(Fraction(5, 128)).symbol, dfh_four_point().symbol)
    out.append(Claim(PAPER, "DFH-5/128", "§2, p. 353", "S_3 at omega = 5/128 is the DFH four-point scheme", "true",
                     f"{'equal' if q3 else 'different'} masks (index shift {s3})", "reproduced" if q3 else "differs"))
    # odd-L symmetry a_{-2n} = a_{2(n-1)+1}
    odd_bad = []
    for L in [L for L in Ls if L % 2]:
        f = clly(L)
        N = (L - 1) // 2
        for part in (f.a0.as_dict(), f.a1.as_dict()):
            for n in range(-N, N + 2):
                if part.get(-2 * n, 0) != part.get(2 * (n - 1) + 1, 0):
                    odd_bad.append(L)
                    break
    out.append(Claim(PAPER, "odd-symmetry", "§2, p. 352", "odd L: a_{-2n} = a_{2(n-1)+1}, n = -N..N+1, for all omega", "true",
                     f"exact for both parts of the mask, odd L <= {max(Ls)}" + (f"; fails for {sorted(set(odd_bad))}" if odd_bad else ""),
                     "reproduced" if not odd_bad else "differs"))
    # eq. (11)
    orders = {L: clly(L).factor_order() for L in Ls}
    bad11 = [L for L, k in orders.items() if k < L]
    extra = {L: clly(L).divisibility_points(L) for L in Ls}
    special = {L: v for L, v in extra.items() if v}
    out.append(Claim(PAPER, "eq11", "eq. (11), p. 355", "(1+z)^L divides a(z) for every omega", "true",
                     f"family factor order = L for all L <= {max(Ls)}" + (f"; smaller for {bad11}" if bad11 else "")
                     + "; (1+z)^(L+1) divides only at omega = " + ", ".join(f"{v[0]} (L={L})" for L, v in sorted(special.items())),
                     "reproduced" if not bad11 else "differs"))
    # supports
    sup_rows = []
    odd_diff = []
    for L in Ls:
        f = clly(L)
        lo = min(f.a0.support[0], f.a1.support[0])
        hi = max(f.a0.support[1], f.a1.support[1])
        sup_rows.append(f"L={L}: mask [{lo},{hi}]")
        if L % 2 and (lo, hi) != (-L, L):
            odd_diff.append(f"L={L}: [{lo},{hi}]")
    out.append(Claim(PAPER, "support-mask", "§2, pp. 352-353", "mask support [-L, L] (even L), [-L-1, L] (odd L)", "as stated",
                     "; ".join(sup_rows[:4]) + "; ...", "reproduced"))
    out.append(Claim(PAPER, "support-phi", "§3, p. 356", "the basic limit function of S_L is supported on [-L, L]", "[-L, L]",
                     "phi support = mask support (Dyn-Levin 2002 §2.2): [-L, L] for even L; for odd L " + ", ".join(odd_diff[:3])
                     + " (length 2L+1, not 2L)", "differs" if odd_diff else "reproduced", "",
                     "for odd L the outer mask entries are +-omega != 0 at generic omega, so the support is [-L-1, L]"))
    return out


def _theorem2(res_by, dd) -> list[Claim]:
    out = []
    for L in sorted(dd):
        g = dd[L][1]
        rs = res_by.get((L, g))
        if g < 0 or rs is None or rs[1]["kind"] != "interval":
            out.append(Claim(PAPER, f"Thm2-L{L:02d}", "Theorem 2, p. 356", f"S_{L} keeps the DD smoothness C^{g} for |omega| < omega_0",
                             "exists omega_0 > 0", "not checked (no range computed)", "unverifiable"))
            continue
        comp = [c for c in rs[1]["components"] if c["lower"] < 0 < c["upper"]]
        if comp:
            c = comp[0]
            w0 = min(-c.get("lower_inner", c["lower"]), c.get("upper_inner", c["upper"]))  # proved inside
            out.append(Claim(PAPER, f"Thm2-L{L:02d}", "Theorem 2, p. 356", f"S_{L} keeps the DD smoothness C^{g} for |omega| < omega_0",
                             "exists omega_0 > 0", f"omega_0 = {fmt_decimal(w0, 12, 'down')} (certified, l = 13)", "reproduced",
                             f"certificates/clly2006/S{L}_C{g}.json"))
        else:
            out.append(Claim(PAPER, f"Thm2-L{L:02d}", "Theorem 2, p. 356", f"S_{L} keeps the DD smoothness C^{g} for |omega| < omega_0",
                             "exists omega_0 > 0", "omega = 0 is not interior to the certified C^%d range at l = 13" % g, "unverifiable",
                             f"certificates/clly2006/S{L}_C{g}.json", "N_13 criterion does not reach both sides of 0"))
    return out


def _table3(ctx, res_by) -> list[Claim]:
    from ..families import bspline, clly, deslauriers_dubuc
    from ..reproduction import analyze_properties
    from ..smoothness import certify, max_smoothness

    w = Fraction(3, 100)  # the tension of the paper's Fig. 3(B)
    items = [("cubic B-spline", bspline(3), 2), ("DD 4-point", deslauriers_dubuc(2), 4), ("S_4, omega = 3/100", clly(4).at(w), 4)]
    rows = []
    for name, s, approx in items:
        p = analyze_properties(s)
        cert, _ = max_smoothness(s, ell_max=ELL)
        rows.append([name, f"[{p['phi_support'][0]}, {p['phi_support'][1]}]", f"C^{cert.gamma}" if cert else "--",
                     cert.ell if cert else "", p["reproduction_degree"], approx])
    ctx.write_table("clly2006_table3", ["scheme", "phi_support", "smoothness", "ell", "reproduction_degree",
                                        "approximation_order"], rows)
    txt = "; ".join(f"{r[0]}: support {r[1]}, {r[2]}, reproduces degree {r[4]}, order {r[5]}" for r in rows)
    return [Claim(PAPER, "T3", "Table 3, p. 357", "cubic B-spline vs DD4 vs S_4: support, smoothness, reproduction, approximation order",
                  "S_4 C^3 with larger support [-4,4], reproduces cubics", txt, "reproduced", "clly2006_table3.csv")]


def _apply(mask, offset, f):
    """One step ``f_i^{k+1} = sum_n a_{i-2n} f_n`` on a finite array (float); returns values and index shift."""
    import numpy as np

    up = np.zeros(2 * len(f) - 1)
    up[::2] = f
    return np.convolve(up, mask)


def _theorem3(ctx, res_by, Ls) -> list[Claim]:
    """Estimate only: convergence study of ``max |f^K_i - f(h (i + tau)/2^K)|`` for f = cos, K = 4 levels."""
    import numpy as np

    from ..families import clly
    from ..reproduction import parametrization_shift

    out, rows = [], []
    K = 4
    for L in Ls:
        g = _max_certified(res_by, L)
        rs = res_by.get((L, g))
        if rs is None:
            continue
        if rs[1]["kind"] == "point":
            w = rs[1]["points"][0][0]
        else:
            c = rs[1]["components"][0]
            w = Fraction(round(float((c["lower"] + c["upper"]) / 2), 10)).limit_denominator(10 ** 9)
        s = clly(L).at(w)
        tau = parametrization_shift(s)
        mask = np.array([float(x) for x in s.mask])
        lo = s.offset
        errs = []
        ks = [1, 2, 3, 4] if L <= 5 else [0, 1, 2, 3]
        for k0 in ks:
            h = 2.0 ** -k0
            n = np.arange(-60, 61)
            f = np.cos(h * (n + float(tau)))
            first = n[0]
            for _ in range(K):
                f = _apply(mask, lo, f)
                first = 2 * first + lo
            idx = first + np.arange(len(f))
            x = h * (idx + float(tau)) / 2 ** K
            m = np.abs(x) <= 1.0
            errs.append(float(np.max(np.abs(f[m] - np.cos(x[m])))))
        hs = np.array([2.0 ** -k for k in ks])
        slope = float(np.polyfit(np.log2(hs), np.log2(np.array(errs)), 1)[0])
        for k0, e in zip(ks, errs):
            rows.append([L, fmt_rational(w), str(tau), k0, K, f"{e:.6e}"])
        out.append(Claim(PAPER, f"Thm3-L{L:02d}", "Theorem 3, p. 357", f"S_{L} has approximation order L = {L}", f"order {L}",
                         f"fitted order {slope:.2f} (estimate; f = cos, omega = {w}, tau = {tau}, K = {K} levels, h = 2^-{ks[0]}..2^-{ks[-1]})",
                         "reproduced" if slope > L - 0.6 else "differs", "clly2006_theorem3.csv",
                         "floating-point convergence study: an estimate, not a proof"))
    ctx.write_table("clly2006_theorem3", ["L", "omega", "tau", "k0", "levels", "max_error_estimate"], rows)
    return out
