"""The LaTeX twin of every CSV in ``generated/``: one :class:`~.tables.Table` per CSV stem.

``TWINS[stem]`` is the list of tables printed from ``generated/<stem>.csv``; the
first is written to ``<stem>.tex``, a second (a long listing for the appendix)
to ``<stem>_all.tex``.  ``claims.csv`` is the one CSV without an entry here:
the report prints it as the per-paper ledgers (:mod:`subdivcert.report`).

Headings and captions are in words; every column has one number format
(:mod:`.tables`).  Exact data is printed as it is in the CSV (rationals as
``p/q``, certified decimals with their digits); a display rounding is said in
the caption.
"""
from __future__ import annotations

from fractions import Fraction

from . import math as M
from .tables import Alg, Col, Table, cell, degenerate_cell, pad, parse_root, render, root_cell, sig

P = r">{\raggedright\arraybackslash}p{%s}"


def _ival(lo: str, hi: str, conv) -> str:
    if lo == "" and hi == "":
        return ""
    if lo == hi:
        return rf"$\{{{conv(lo)}\}}$"
    return rf"$({conv(lo)},\allowbreak\ {conv(hi)})$"


# ------------------------------------------------------------------ CLLY 2006
def _t1_rows(rows):
    return rows


CLLY_TABLE1 = Table(
    "clly2006_table1", r"CLLY Table~1: maximal smoothness of $S_L$ and its $\omega$ range",
    r"CLLY 2006, Table~1 ($L\le10$): the maximal smoothness $C^\gamma$ of $S_L$ and the $\omega$ range where it holds, "
    r"as printed and as certified ($N_{13}(b_\gamma(\omega))<1$ on the whole open interval; ends to 8 significant digits; "
    r"a single value in braces is an isolated point, exact).",
    (Col("L", "$L$", "int", "r"), Col("gamma", r"$C^\gamma$", "gamma", "c"),
     Col("published", r"published $\omega$ range", align="l", cell=lambda r: _ival(r["published_lower"], r["published_upper"], M.number)),
     Col("certified", r"certified $\omega$ range", align="l", cell=lambda r: _ival(r["lower"], r["upper"], M.number)),
     Col("status", "status", "status")))

CLLY_TABLE2 = Table(
    "clly2006_table2", r"CLLY Table~2: smoothness of $S_L$ against the $L$-point Deslauriers--Dubuc scheme",
    r"CLLY 2006, Table~2 (even $L\le20$): the maximal certified smoothness ($\ell\le13$) of the $L$-point "
    r"Deslauriers--Dubuc scheme ($\omega=0$) and of $S_L$ over all $\omega$, as printed and as certified; the last "
    r"smoothness column is the highest $C^\gamma$ of our Table~4.",
    (Col("L", "$L$", "int", "r"), Col("DD_published", "DD, paper", "gamma", "c"), Col("DD_certified", "DD, ours", "gamma", "c"),
     Col("SL_published", "$S_L$, paper", "gamma", "c"), Col("SL_certified", "$S_L$, ours", "gamma", "c"),
     Col("SL_table4_max", "Table~4 max.", "gamma", "c"), Col("status", "status", "status"),
     Col("flag", "note", "prose", P % "4.2cm")))

CLLY_TABLE3 = Table(
    "clly2006_table3", r"CLLY Table~3: cubic B-spline, four-point DD and $S_4$",
    r"CLLY 2006, Table~3: support of $\varphi$, certified smoothness with the $\ell$ that proves it, degree of "
    r"polynomial reproduction and approximation order (reproduction degree $+1$).",
    (Col("scheme", "scheme", "prose"), Col("phi_support", r"support of $\varphi$", "math", "c"),
     Col("smoothness", "smoothness", "gamma", "c"), Col("ell", r"$\ell$", "int", "r"),
     Col("reproduction_degree", "reproduces degree", "int", "r"), Col("approximation_order", "approx.\\ order", "int", "r")))


def _t4_end(r: dict, side: str, digits: int = 8) -> str:
    ex = r[f"{side}_exact"]
    if ex.startswith("0 (") and "degenerate" in ex:
        return "0 (open)"
    return sig(r[side], digits)


def _t4_grid(rows: list) -> str:
    """The paper's layout: blocks of four L, one row per C^gamma."""
    by = {(int(r["L"]), int(r["gamma"])): r for r in rows}
    Ls = sorted({L for L, _ in by})
    out = []
    for blk in range(0, len(Ls), 4):
        Lb = Ls[blk:blk + 4]
        gmax = max(g for (L, g) in by if L in Lb)
        lines = [r"\begin{tabular}{@{}l" + "c" * len(Lb) + "@{}}", r"\toprule",
                 "$L$ & " + " & ".join(f"${L}$" for L in Lb) + r" \\", r"\midrule"]
        for g in range(gmax + 1):
            cells = [f"$C^{{{g}}}$"]
            for L in Lb:
                r = by.get((L, g))
                if r is None:
                    cells.append("")
                elif r["kind"] == "interval":
                    lo, hi = _t4_end(r, "lower"), _t4_end(r, "upper")
                    lo = r"$0$ (open)" if lo == "0 (open)" else f"${lo}$"
                    cells.append(f"{lo}, ${hi}$")
                elif r["kind"] == "point":
                    cells.append(rf"$\{{{M.rational(Fraction(r['lower']))}\}}$")
                else:
                    cells.append("--")
            lines.append(" & ".join(cells) + r" \\")
        lines += [r"\bottomrule", r"\end{tabular}"]
        out.append("\n".join(lines))
    return "\n\\par\\medskip\n".join(out)


def _t4_alg(rows: list) -> list:
    algs = []
    for r in rows:
        for side, sym in (("lower", "-"), ("upper", "+")):
            p = parse_root(r.get(f"{side}_exact", ""))
            if p:
                coeffs, lo, hi, dec = p
                src = (r"$P_{L,\gamma}^{\pm}$ of CLLY Table~4: \texttt{clly2006\_table4.csv}, columns \texttt{lower\_exact} "
                       r"($-$) and \texttt{upper\_exact} ($+$); and the certificates \texttt{certificates/clly2006/S$L$\_C$\gamma$.json}")
                algs.append(Alg(f"alg:t4:L{r['L']}:C{r['gamma']}:{side}", rf"P_{{{r['L']},{r['gamma']}}}^{{{sym}}}", coeffs, lo, hi,
                                dec, "omega", rf"Table~4, $L={r['L']}$, $C^{{{r['gamma']}}}$, {side} end", src))
    return algs


def _t4_end_long(r: dict, side: str) -> str:
    ex = r.get(f"{side}_exact", "")
    if r["kind"] == "point":
        return rf"the point $\{{{M.rational(Fraction(r['lower']))}\}}$" if side == "lower" else ""
    if r["kind"] == "point-not-inside":
        return (rf"none: divisibility only at ${M.rational(Fraction(r['lower']))}$, where $N_{{13}}\ge1$") if side == "lower" else ""
    if r["kind"] != "interval":
        return "none certified" if side == "lower" else ""
    if ex.startswith("0 (") and "degenerate" in ex:
        return degenerate_cell()
    p = parse_root(ex)
    if p:
        coeffs, lo, hi, dec = p
        a = Alg(f"alg:t4:L{r['L']}:C{r['gamma']}:{side}", rf"P_{{{r['L']},{r['gamma']}}}^{{{'-' if side == 'lower' else '+'}}}",
                coeffs, lo, hi, dec, "omega")
        return root_cell(a)
    if ex and M.is_number(ex):
        return f"${M.number(ex)}$ (exact)"
    return f"${M.decimal(r[side])}$ (bracket)"


def _t4_pub(r: dict) -> str:
    return _ival(r["published_lower"], r["published_upper"], M.number) if r["published_lower"] or r["published_upper"] else "--"


CLLY_TABLE4 = Table(
    "clly2006_table4", r"CLLY Table~4: the $\omega$ ranges of $C^\gamma$ smoothness of $S_L$",
    r"CLLY 2006, Table~4 regenerated: for each $L$ and $C^\gamma$ the $\omega$ range where $N_{13}(b_\gamma(\omega))<1$, "
    r"proved on the whole interval (tension engine, whole-interval cover). Ends rounded to 8 significant digits for "
    r"display (the exact ends, algebraic numbers, are listed in Table~\ref{tab:clly2006-table4-all} and the appendix); "
    r"``0 (open)'': a degenerate end, $N_{13}=1$ exactly at $\omega=0$, open there; a value in braces: an isolated "
    r"point; --: not certified for any $\omega$; the last row of each block is the order above the paper's maximum.",
    (), body=_t4_grid, algebraic=_t4_alg, fontsize=r"\footnotesize")

CLLY_TABLE4_ALL = Table(
    "clly2006_table4", r"CLLY Table~4 entry by entry: exact ends",
    r"CLLY 2006, Table~4, every entry: the certified $C^\gamma$ range of $S_L$ ($\ell=13$) with its exact ends (an "
    r"algebraic end is the root of the named polynomial near the given decimal; the polynomial and its isolating interval are "
    r"in Appendix~\ref{app:algebraic}), the printed range and the status of the comparison.",
    (Col("L", "$L$", "int", "r"), Col("gamma", r"$C^\gamma$", "gamma", "c"),
     Col("lower", "lower end", align=P % "4.2cm", cell=lambda r: _t4_end_long(r, "lower")),
     Col("upper", "upper end", align=P % "4.2cm", cell=lambda r: _t4_end_long(r, "upper")),
     Col("published", "printed", align=P % "3.1cm", cell=_t4_pub), Col("status", "status", "status")),
    long=True, appendix=True, fontsize=r"\footnotesize")

CLLY_TABLE4_DIFFS = Table(
    "clly2006_table4_diffs", r"CLLY Table~4: differences from the printed ends",
    r"CLLY 2006, Table~4: our certified end minus the printed end, for every printed interval (rounded to 4 significant "
    r"digits; a difference below $10^{-8}$, one printed unit, is within the printed digits).",
    (Col("L", "$L$", "int", "r"), Col("gamma", r"$C^\gamma$", "gamma", "c"),
     Col("diff_lower", r"lower: ours $-$ printed", "sci:4", "r"), Col("diff_upper", r"upper: ours $-$ printed", "sci:4", "r")),
    long=True, appendix=True)

CLLY_THEOREM3 = Table(
    "clly2006_theorem3", r"CLLY Theorem~3: convergence studies of the approximation order",
    r"CLLY 2006, Theorem~3 (approximation order $L$): maximal error of the limit from samples of $f=\cos$ at density "
    r"$2^{-k_0}$ (estimates, floating point; parameter shift $\tau$).",
    (Col("L", "$L$", "int", "r"), Col("omega", r"$\omega$", "rational", "r"), Col("tau", r"$\tau$", "rational", "r"),
     Col("k0", "$k_0$", "int", "r"), Col("levels", "levels", "int", "r"), Col("max_error_estimate", "max.\\ error (estimate)", "sci:3", "r")),
    long=True, appendix=True)


# ------------------------------------------------------------------ DFH 2005
def _item_rows(labels: dict):
    """Keep the rows of an item/value table in order, with their item names in words."""
    def f(rows):
        return [dict(r, item=labels.get(r["item"], r["item"])) for r in rows]
    return f


def _value_cell(r: dict) -> str:
    v = r["value"]
    f = M.formula(v) if ("*" in v or "/" in v) else None
    if f is not None and not M.is_number(v):
        return rf"$\displaystyle {f}$"
    if M.is_number(v):
        return f"${M.number(v)}$"
    if v in ("True", "False"):
        return cell("bool", v)
    if all(M.is_number(x) for x in v.split()):
        return "$" + r",\ ".join(M.number(x) for x in v.split()) + "$"
    if v.startswith(("even ", "odd ")) and "; odd " in v:
        ev, od = v[5:].split("; odd ")
        return (r"even: $" + r",\ ".join(M.number(x) for x in ev.split()) + r"$; odd: $"
                + r",\ ".join(M.number(x) for x in od.split()) + "$")
    return M.prose(v)


SEC3_LABELS = {"eq1": "the rules of eq.~(1), even; odd", "symbol": "symbol $a(z)$", "symbol_printed_is_mirror": "printed symbol is $a(1/z)$",
               "factorisation": r"$b_2(z) = 4a(z)/(1+z)^3$", "N1": r"$N_1(b_2)$", "N2": r"$N_2(b_2)$",
               "b2": r"$1024\,b^{[2]}$, coefficients", "support": r"support of $\varphi$", "lemma2": "Lemma~2 (cubic precision)",
               "holder_lower": r"H\"older exponent, lower bound", "holder_upper": r"H\"older exponent, upper bound"}

DFH_SEC3 = Table(
    "dfh2005_sec3", r"DFH \S\S2--3: the scheme of eq.~(1), re-derived",
    r"DFH 2005, \S\S2--3: the scheme of eq.~(1) re-derived exactly (SymPy; rationals as $p/q$).",
    (Col("item", "quantity", "tex", P % "4.2cm"), Col("value", "value (exact)", align=P % "11.3cm", cell=_value_cell)),
    rows=_item_rows(SEC3_LABELS), stretch=1.5)


def _sec4_labels(rows):
    lab = {"family_w0_chaikin": r"$w=0$ gives Chaikin's scheme", "family_w1/128_eq1": r"$w=1/128$ gives eq.~(1)",
           "bw": r"$b_w = 4a_w/(1+z)^3$", "N1_min": r"$\min_w N_1(b_w)$", "N1_printed_equal": r"printed $N_1(b_w)$ formula equals ours",
           "N2_set": r"$\{w: N_2(b_w)<1\}$", "N2_end_minpoly": "its upper end is the root of", "N2_printed_equal": r"printed $N_2(b_w)$ formula equals ours",
           "N2_class_polys": r"$N_2(b_w)$, class sums", "support_w>0": r"support, $w\ne0$", "support_w=0": r"support, $w=0$"}
    out = []
    for r in rows:
        k = r["item"]
        if k.startswith("C2_range_l"):
            continue  # printed in full in the C^2-range table
        out.append(dict(r, item=lab.get(k, k)))
    return out


def _sec4_value(r: dict) -> str:
    v = r["value"]
    if v.startswith("0: |"):  # the four class sums of N_2(b_w)
        parts = [p.split(": ", 1) for p in v.split("; ")]
        return r"\begin{tabular}[t]{@{}l@{}}" + r"\\".join(f"$j={j}$: ${M.formula(e) or M.math_piece(e)}$" for j, e in parts) + r"\end{tabular}"
    if v.startswith("(") and "sqrt" in v:
        return "$" + M.math_piece(v) + "$"
    return _value_cell(r)


DFH_SEC4 = Table(
    "dfh2005_sec4", r"DFH \S4: the tension family, eq.~(6)",
    r"DFH 2005, \S4: the tension family $a_w$ of eq.~(6), exact (the certified $C^2$ ranges per $\ell$ are in "
    r"Table~\ref{tab:dfh2005-c2-range}).",
    (Col("item", "quantity", "tex", P % "4.2cm"), Col("value", "value (exact)", align=P % "11.3cm", cell=_sec4_value)),
    rows=_sec4_labels, stretch=1.5)


def _c2_lower(r: dict) -> str:
    if r.get("lower_end") == "degenerate":
        return rf"${M.rational(Fraction(r.get('lower_t_out') or '0'))}$ (open)"
    if r["lower_t_in"]:
        return f"${M.rational(Fraction(r['lower_t_in']))}$ (bracket)"
    return ""


def _c2_alg(rows: list) -> list:
    out = []
    for r in rows:
        if r["upper_end_defining_poly"]:
            out.append(Alg(f"alg:dfh:c2:l{r['ell']}", rf"Q_{{{r['ell']}}}", tuple(int(c) for c in r["upper_end_defining_poly"].split()),
                           Fraction(r["upper_end_lo"]), Fraction(r["upper_end_hi"]), r["upper_end_decimal"], "w",
                           rf"DFH eq.~(6), $C^2$ by $N_{{{r['ell']}}}(b_2(w))<1$, upper end"))
    return out


def _c2_upper(r: dict) -> str:
    a = next(iter(_c2_alg([r])), None)
    return root_cell(a) if a else (f"${M.decimal(r['upper_end_decimal'])}$ (bracket)" if r["upper_end_decimal"] else "")


DFH_C2_RANGE = Table(
    "dfh2005_c2_range", r"DFH eq.~(6): the certified $C^2$ range for each $\ell$",
    r"DFH 2005, eq.~(6): the set $\{w: N_\ell(b_2(w))<1\}$ for $\ell=2,\dots,13$ (tension engine, whole-interval cover). "
    r"Lower end: ``0 (open)'' is a degenerate end ($N_\ell(b_2(0))=1$ exactly: $w=0$ is Chaikin's scheme; the interval is "
    r"open there); upper end: the exact algebraic number, root of $Q_\ell$ (Appendix~\ref{app:algebraic}).",
    (Col("ell", r"$\ell$", "int", "r"), Col("lower", "lower end", cell=_c2_lower),
     Col("upper", "upper end (exact)", cell=_c2_upper)), algebraic=_c2_alg)


def _need_from(r: dict) -> str:
    return degenerate_cell() if Fraction(r["from_w"]) == 0 else f"${M.decimal(r['from_w'])}$"


DFH_C2_ELL = Table(
    "dfh2005_c2_ell_needed", r"DFH eq.~(6): the smallest $\ell$ that proves $C^2$ on each piece",
    r"DFH 2005, eq.~(6): the smallest $\ell$ that certifies $C^2$ on each sub-interval of $w$ (the $\ell$-ranges are "
    r"nested; ends to 12 digits, the upper end rounded down).",
    (Col("ell", r"$\ell$", "int", "r"), Col("from", "from $w$", align="r", cell=_need_from),
     Col("to_w_certified", "to $w$ (certified)", "decimal", "r")))

DFH_W148 = Table(
    "dfh2005_w1_48_norms", r"DFH eq.~(6) at $w=1/48$: the norms $N_\ell(b_2)$",
    r"DFH 2005, \S4: the exact norms $N_\ell(b_2)$ of the tension scheme at $w=1/48$ for $\ell=1,\dots,13$; the first "
    r"$\ell$ with $N_\ell<1$ proves $C^2$ (12 significant digits of the exact rational).",
    (Col("ell", r"$\ell$", "int", "r"), Col("N_ell_decimal", r"$N_\ell(b_2(1/48))$", "decimal", "r"),
     Col("less_than_one", r"$<1$", "bool", "c")))

TIGHT_LABELS = {"phi(-1/2)": r"$\varphi_w(-1/2)$", "phi(1/2)": r"$\varphi_w(1/2)$", "phi(3/2)": r"$\varphi_w(3/2)$",
                "phi(5/2)": r"$\varphi_w(5/2)$", "M_ok": r"the $6\times6$ block $M_w$ as printed", "alpha": r"$\alpha$", "beta": r"$\beta$",
                "gamma": r"$\gamma$", "T": "$T(w)$", "wstar_poly": r"$w^*$ is a root of", "wstar_isolating": r"isolating interval of $w^*$",
                "wstar_30": r"$w^*$, 30 digits", "T": "$T(w)$"}


def _formula_or(v: str) -> str:
    if not v:
        return ""
    if v in ("True", "False"):
        return cell("bool", v)
    if v.startswith("["):
        lo, hi = v.strip("[]").split(", ")
        a, b = Fraction(lo), Fraction(hi)
        return rf"width ${M.sci(float(b - a), 2)}$"
    if M.is_number(v):
        return f"${M.number(v)}$"
    f = M.formula(v)
    return rf"$\displaystyle {f}$" if f is not None else M.prose(v)


DFH_TIGHTNESS = Table(
    "dfh2005_tightness", r"DFH \S4: the values $\varphi_w(i-\frac12)$ and the tightness $T(w)$",
    r"DFH 2005, \S4: $\varphi_w$ at the half-integers, the left eigenvector $(\alpha,\beta,\gamma,\gamma,\beta,\alpha)$ "
    r"and the tightness functional $T(w)$, symbolic in $w$ (ours and, where printed, the paper's; SymPy).",
    (Col("item", "quantity", "tex", P % "2.6cm"), Col("ours", "ours", align=P % "7.0cm", cell=lambda r: _formula_or(r["ours"])),
     Col("published", "printed", align=P % "4.8cm", cell=lambda r: _formula_or(r["published"])), Col("equal", "equal", "bool", "c")),
    rows=_item_rows(TIGHT_LABELS), stretch=1.8)


def _tt_ours(r: dict) -> str:
    v = r["ours_exact_or_enclosure"]
    if v.startswith("["):
        lo, hi = v.strip("[]").split(", ")
        return rf"$[{lo},\allowbreak\ {hi}]$"
    return f"${M.rational(Fraction(v))}$"


DFH_TIGHTNESS_TABLE = Table(
    "dfh2005_tightness_table", r"DFH \S4: the table of $\varphi_w(i-\frac12)$ and $T(w)$",
    r"DFH 2005, \S4, the table on p.~6: printed values (6 decimals), ours rounded to 6 decimals, and ours exact (rational "
    r"$w$) or as a certified enclosure ($w=w^*$, algebraic).",
    (Col("w", "$w$", align="l", cell=lambda r: "$w^*$" if r["w"] == "w*" else f"${M.rational(Fraction(r['w']))}$"),
     Col("quantity", "quantity", align="l", cell=lambda r: TIGHT_LABELS.get(r["quantity"], "$" + M.math_piece(r["quantity"]) + "$")),
     Col("published", "printed", "decimal", "r"), Col("ours_6dp", "ours, 6 decimals", "decimal", "r"),
     Col("exact", "ours, exact or enclosure", align=P % "5.8cm", cell=_tt_ours), Col("within_half_ulp", "agree", "bool", "c")),
    fontsize=r"\footnotesize")


def _conv_scheme(r: dict) -> str:
    s = r["scheme"]
    if s.startswith("dfh-tension@w="):
        return r"tight ($w\approx" + f"{float(Fraction(s.split('=')[1])):.10f}" + "$)"
    if s.startswith("dfh2n:"):
        return f"${2 * int(s.split(':')[1])}$-point"
    return {"dfh": "eq.~(1)"}.get(s, M.tex_text_plain(s))


def _conv_table(stem, title, caption, long=False):
    return Table(stem, title, caption,
                 (Col("scheme", "scheme", cell=_conv_scheme), Col("function", "$g$", align="l", cell=lambda r: f"$\\{r['function']}$"),
                  Col("h", "$h$", "rational", "r"), Col("max_error_estimate", "max.\\ error (estimate)", "sci:3", "r"),
                  Col("local_order_estimate", "local order (estimate)", "decimal", "r")), long=long, appendix=long)


DFH_CONV = _conv_table("dfh2005_convergence", r"DFH Theorem~3: approximation order of eq.~(1)",
                       r"DFH 2005, Theorem~3: maximal error of the limit of eq.~(1) from data $g((i-\frac12)h)$ and the local order "
                       r"$\log_2(e_{h}/e_{h/2})$ (estimates: mpmath, 60 digits, exact $\varphi$).")
DFH_TIGHT_CONV = _conv_table("dfh2005_tight_convergence", r"DFH \S4: approximation order of the tight scheme",
                             r"DFH 2005, \S4: the tight scheme has approximation order only 2 (estimates, as in "
                             r"Table~\ref{tab:dfh2005-convergence}).")
DFH_SEC5_CONV = _conv_table("dfh2005_sec5_convergence", r"DFH \S5: approximation order of the $2n$-point schemes",
                            r"DFH 2005, \S5: convergence studies of the $2n$-point schemes, $n=1,\dots,10$ (estimates).", long=True)

DFH_SEC5 = Table(
    "dfh2005_sec5", r"DFH \S5: the $2n$-point schemes",
    r"DFH 2005, \S5: for $n=1,\dots,10$ the support of $\varphi$, the degree of polynomial reproduction with parameter "
    r"shift $\tau$, the Lagrange construction, the fitted approximation order (an estimate), the certified smoothness and "
    r"the proof that the next order fails.",
    (Col("n", "$n$", "int", "r"), Col("support", r"support of $\varphi$", align="c", cell=lambda r: f"$[{r['support_lo']},\\ {r['support_hi']}]$"),
     Col("reproduction_degree", "reproduces degree", "int", "r"), Col("tau", r"$\tau$", "rational", "r"),
     Col("mask_is_lagrange", "Lagrange", "bool", "c"), Col("fitted_order_estimate", "order (estimate)", "decimal", "r"),
     Col("C_k", "certified", align="c", cell=lambda r: f"$C^{{{r['C_k']}}}$"),
     Col("not_C_k+1", r"not $C^{k+1}$", "bool", "c")))


def _h_lower(r: dict) -> str:
    s = f"${pad(r['lower_decimal'], 4)}$"
    if r["lower_extended_decimal"]:
        s += rf" (${pad(r['lower_extended_decimal'], 4)}$ with $\ell={r['lower_extended_ell']}$)"
    return s


DFH_HOLDER = Table(
    "dfh2005_holder", r"DFH \S5: H\"older regularity $R_H$ of the $2n$-point schemes",
    r"DFH 2005, \S5: the printed H\"older regularity $R_H$ (a lower bound) against our certified lower bound (norms, "
    r"$\ell\le16$; in parentheses a longer $\ell$, certified float enclosure) and certified upper bound (spectral radius), "
    r"4 decimals, rounded toward the inside; exact where they meet.",
    (Col("n", "$n$", "int", "r"), Col("published_RH", "printed $R_H$", "decimal", "r"),
     Col("lower", "certified lower bound", align="l", cell=_h_lower), Col("upper_decimal", "certified upper bound", "pad:4", "r"),
     Col("upper_closed_form", "exact value", "math", "l"), Col("status", "status", "status")))

# ------------------------------------------------------------------ the named schemes
SCHEME_NAMES = {"chaikin": "Chaikin"}


def _scheme_name(r: dict) -> str:
    n = r["name"]
    if ":" in n:
        fam, k = n.split(":")
        return {"bspline": f"B-spline, degree ${k}$", "dd": f"DD ${k}$-point", "dfh2n": f"DFH ${2 * int(k)}$-point"}.get(fam, M.tex_text_plain(n))
    return {"chaikin": "Chaikin", "dfh": "DFH eq.~(1)"}.get(n, M.tex_text_plain(n))


SCHEMES = Table(
    "schemes", "The named schemes",
    r"The named schemes: mask support, the order $k$ of the factor $(1+z)^k$ of the symbol, the degree of polynomial "
    r"reproduction, and the certified smoothness $C^\gamma$ with the minimal $\ell\le16$ and the exact $N_\ell(b_\gamma)<1$ "
    r"(12 significant digits; the exact rational is in the CSV and the certificate).",
    (Col("name", "scheme", cell=_scheme_name), Col("mask", "mask support", align="c", cell=lambda r: f"$[{r['mask_lo']},\\ {r['mask_hi']}]$"),
     Col("factor_order", "$k$", "int", "r"), Col("reproduction_degree", "reproduces degree", "int", "r"),
     Col("gamma", "certified", align="c", cell=lambda r: f"$C^{{{r['gamma']}}}$" if r["gamma"] else "--"),
     Col("ell", r"$\ell$", "int", "r"),
     Col("norm_decimal", r"$N_\ell(b_\gamma)$", align="r", cell=lambda r: f"${sig(r['norm_decimal'], 12)}$" if r["norm_decimal"] else "")),
    long=True)

# ------------------------------------------------------------------ regularity (issue 10)
def _reg_scheme(r: dict) -> str:
    return _scheme_name({"name": r["scheme"]}) if r["scheme"] != "d4-standin" else r"D4 stand-in (rational)"


_REG_COLS = (Col("lower_decimal", "certified lower bound", "pad:10", "r"), Col("upper_decimal", "certified upper bound", "pad:10", "r"),
             Col("exact", "exact value", "math", "l"), Col("reason", "why not exact", align="l", cell=lambda r: M.tex_text_plain(r["reason"])))

REGULARITY_DD = Table(
    "regularity_dd", r"H\"older exponents of the DD $2N$-point schemes and the B-splines",
    r"H\"older exponents $\alpha=\sup\{s:\varphi\in C^s\}$: certified lower bound (invariant polytope or norms) and upper "
    r"bound (an exact eigenvalue of a product of transition matrices), 10 decimals rounded toward the outside; exact where "
    r"they provably meet (\texttt{subdivcert.regularity}).",
    (Col("scheme", "scheme", cell=_reg_scheme),) + _REG_COLS)

REGULARITY_DFH = Table(
    "regularity_dfh", r"DFH \S5: $R_H$ of the $2n$-point schemes, both sides",
    r"DFH 2005, \S5: the printed H\"older regularity $R_H$ (a lower bound) against certified lower and upper bounds "
    r"(\texttt{subdivcert.regularity}), 10 decimals rounded toward the outside; exact where they provably meet.",
    (Col("scheme", "scheme", cell=_reg_scheme), Col("published_RH", "printed $R_H$", "decimal", "r")) + _REG_COLS)

REGULARITY_CLLY = Table(
    "regularity_clly_ranges", r"CLLY $S_L$: the true $C^\gamma$ intervals, proved from both sides",
    r"CLLY $S_L$, $L\le4$: the $\ell=13$ interval of Table~4 (sufficient only) against the interval proved $C^\gamma$ "
    r"(the $N_{13}$ cover extended by invariant-polytope neighbourhoods) and the exact ends of the pieces proved not "
    r"$C^\gamma$ (\texttt{two\_sided} certificates); 12 digits.",
    (Col("L", "$L$", "int", "r"), Col("gamma", r"$\gamma$", "int", "r"),
     Col("l13_lower", r"$\ell=13$ lower", "pad:12", "r"), Col("l13_upper", r"$\ell=13$ upper", "pad:12", "r"),
     Col("proved_lower", "proved lower", "pad:12", "r"), Col("proved_upper", "proved upper", "pad:12", "r"),
     Col("end_lower", "exact end (lower)", align="r", cell=lambda r: f"${r['end_lower']}$" if r["end_lower"] else ""),
     Col("end_upper", "exact end (upper)", align="r", cell=lambda r: f"${r['end_upper']}$" if r["end_upper"] else ""),
     Col("gap_max", "largest gap", align="r", cell=lambda r: f"${r['gap_max']}$" if r["gap_max"] else "")))

# stem -> tables (the first is <stem>.tex, the second <stem>_all.tex)
TWINS: dict[str, list[Table]] = {  # in the order of the papers
    "dfh2005_sec3": [DFH_SEC3], "dfh2005_convergence": [DFH_CONV], "dfh2005_sec4": [DFH_SEC4],
    "dfh2005_w1_48_norms": [DFH_W148], "dfh2005_c2_range": [DFH_C2_RANGE], "dfh2005_c2_ell_needed": [DFH_C2_ELL],
    "dfh2005_tightness": [DFH_TIGHTNESS], "dfh2005_tightness_table": [DFH_TIGHTNESS_TABLE],
    "dfh2005_tight_convergence": [DFH_TIGHT_CONV], "dfh2005_sec5": [DFH_SEC5], "dfh2005_holder": [DFH_HOLDER],
    "dfh2005_sec5_convergence": [DFH_SEC5_CONV],
    "clly2006_table1": [CLLY_TABLE1], "clly2006_table2": [CLLY_TABLE2], "clly2006_table3": [CLLY_TABLE3],
    "clly2006_table4": [CLLY_TABLE4, CLLY_TABLE4_ALL], "clly2006_table4_diffs": [CLLY_TABLE4_DIFFS],
    "clly2006_theorem3": [CLLY_THEOREM3],
    "schemes": [SCHEMES],
    "regularity_dd": [REGULARITY_DD], "regularity_dfh": [REGULARITY_DFH], "regularity_clly_ranges": [REGULARITY_CLLY],
}
NOT_TWINNED = {"claims": "printed by the report as the per-paper ledgers (subdivcert.report)"}


def twin_files(stem: str, csv_text: str) -> dict[str, str]:
    """``{file name: LaTeX}`` of the twin(s) of ``<stem>.csv``: ``<stem>.tex`` and, for a second table, ``<stem>_all.tex``."""
    if stem not in TWINS:
        raise KeyError(f"no LaTeX twin is defined for {stem}.csv (add one to subdivcert.typeset.specs.TWINS)")
    out = {}
    for k, t in enumerate(TWINS[stem]):
        name = stem if k == 0 else f"{stem}_all"
        out[f"{name}.tex"] = render(t, csv_text, name)
    return out


def tables_of(name: str) -> Table:
    """The :class:`Table` printed in ``name`` (``<stem>.tex`` or ``<stem>_all.tex``)."""
    stem = name[:-4] if name.endswith(".tex") else name
    if stem.endswith("_all") and stem[:-4] in TWINS:
        return TWINS[stem[:-4]][1]
    return TWINS[stem][0]
